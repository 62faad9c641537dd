"""The per-fragment gl functions (fragment.py), with PyOpenGL's names and
signatures: each one call into the dispatch target, so display lists
compile them (GL 2.1 section 5.4 compiles all of these) and glBegin/glEnd
refuses them.  fixedfunc.gl re-exports these names, checked like its own.
"""
import numpy as np

__all__ = ["glAlphaFunc", "glScissor", "glStencilFunc", "glStencilFuncSeparate",
           "glStencilOp", "glStencilOpSeparate", "glStencilMask", "glStencilMaskSeparate",
           "glBlendFuncSeparate", "glBlendEquation", "glBlendEquationSeparate",
           "glBlendColor", "glLogicOp", "glSampleCoverage", "glDrawBuffer", "glReadBuffer",
           "glDrawBuffers"]

# PyOpenGL's raw argtypes (fixedfunc.gl's codes).
SIGNATURES = {
    "glAlphaFunc": "If", "glScissor": "iizz", "glStencilFunc": "IiI",
    "glStencilFuncSeparate": "IIiI", "glStencilOp": "III", "glStencilOpSeparate": "IIII",
    "glStencilMask": "I", "glStencilMaskSeparate": "II", "glBlendFuncSeparate": "IIII",
    "glBlendEquation": "I", "glBlendEquationSeparate": "II", "glBlendColor": "ffff",
    "glLogicOp": "I", "glSampleCoverage": "fB", "glDrawBuffer": "I", "glReadBuffer": "I",
}


def glAlphaFunc(func, ref):
    _gl._s.set_alpha_func(func, ref)


def glScissor(x, y, width, height):
    _gl._s.set_scissor(x, y, width, height)


def glStencilFunc(func, ref, mask):
    _gl._s.set_stencil_func(func, ref, mask)


def glStencilFuncSeparate(face, func, ref, mask):
    _gl._s.set_stencil_func_separate(face, func, ref, mask)


def glStencilOp(fail, zfail, zpass):
    _gl._s.set_stencil_op(fail, zfail, zpass)


def glStencilOpSeparate(face, sfail, dpfail, dppass):
    _gl._s.set_stencil_op_separate(face, sfail, dpfail, dppass)


def glStencilMask(mask):
    _gl._s.set_stencil_mask(mask)


def glStencilMaskSeparate(face, mask):
    _gl._s.set_stencil_mask_separate(face, mask)


def glBlendFuncSeparate(sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha):
    _gl._s.set_blend_func_separate(sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha)


def glBlendEquation(mode):
    _gl._s.set_blend_equation(mode)


def glBlendEquationSeparate(modeRGB, modeAlpha):
    _gl._s.set_blend_equation_separate(modeRGB, modeAlpha)


def glBlendColor(red, green, blue, alpha):
    _gl._s.set_blend_color(red, green, blue, alpha)


def glLogicOp(opcode):
    _gl._s.set_logic_op(opcode)


def glSampleCoverage(value, invert):
    _gl._s.set_sample_coverage(value, invert)


def glDrawBuffer(buf):
    _gl._s.set_draw_buffer(buf)


def glDrawBuffers(n, bufs=None):
    """glDrawBuffers(n, bufs), or glDrawBuffers(bufs) with n its length, as
    PyOpenGL's wrapper (any GLenum array form).  A bufs shorter than n is a
    ValueError (PyOpenGL would read past it)."""
    if bufs is None:
        bufs, n = n, None
    values = np.asarray(bufs).ravel()
    if n is None:
        n = values.size
    n = int(np.int32(n))  # (GLsizei)
    if 0 <= n <= 8 and values.size < n:  # (Mesa reads them only then)
        raise ValueError(f"glDrawBuffers: n is {n} but bufs holds {values.size} values")
    _gl._s.set_draw_buffers(n, tuple(int(v) & 0xFFFFFFFF for v in values[:max(n, 0)]))


def glReadBuffer(src):
    _gl._s.set_read_buffer(src)


from . import gl as _gl  # noqa: E402  (at the bottom: gl imports this module)
