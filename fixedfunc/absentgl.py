"""PyOpenGL's availability checks for GL 1.0-2.1, as Mesa 22.3's
compatibility context answers them: every version to 2.1 is there,
ARB_imaging is not.  Its functions (color tables, convolution, histogram,
minmax) are null functions, as PyOpenGL gives them on Mesa 22.3: false
under ``bool()``, a NullFunctionError when called, with PyOpenGL's words."""
from .errors import NullFunctionError

VERSIONS = ("10", "11", "12", "13", "14", "15", "20", "21")


def _version_check():
    """glInitGl<NN>VERSION(): True, as on Mesa."""
    return True


def _imaging_check():
    """glInitImagingARB(): False, as on Mesa 22.3 (no GL_ARB_imaging)."""
    return False


IMAGING = (
    "glColorSubTable glColorTable glColorTableParameterfv glColorTableParameteriv "
    "glConvolutionFilter1D glConvolutionFilter2D glConvolutionParameterf "
    "glConvolutionParameterfv glConvolutionParameteri glConvolutionParameteriv "
    "glCopyColorSubTable glCopyColorTable glCopyConvolutionFilter1D glCopyConvolutionFilter2D "
    "glGetColorTable glGetColorTableParameterfv glGetColorTableParameteriv "
    "glGetConvolutionFilter glGetConvolutionParameterfv glGetConvolutionParameteriv "
    "glGetHistogram glGetHistogramParameterfv glGetHistogramParameteriv glGetMinmax "
    "glGetMinmaxParameterfv glGetMinmaxParameteriv glGetSeparableFilter glHistogram "
    "glMinmax glResetHistogram glResetMinmax glSeparableFilter2D").split()


class NullFunction:
    """A GL entry point the context lacks, as PyOpenGL presents one."""

    __slots__ = ("__name__",)

    def __init__(self, name):
        self.__name__ = name

    def __bool__(self):
        return False

    def __call__(self, *args, **kwargs):
        name = self.__name__
        raise NullFunctionError(
            f"Attempt to call an undefined function {name}: the library it belongs to does "
            "not export it, which is a driver too old for it or an extension this machine "
            f"does not have, rather than a missing install. Check bool({name}) before calling.")

    def __repr__(self):
        return f"<null function {self.__name__}>"


NAMES = {f"glInitGl{v}VERSION": _version_check for v in VERSIONS}
NAMES.update((name, NullFunction(name)) for name in IMAGING)
NAMES["glInitImagingARB"] = _imaging_check
__all__ = sorted(NAMES)
globals().update(NAMES)
