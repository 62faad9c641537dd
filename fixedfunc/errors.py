"""Errors: GL error codes the way PyOpenGL reports them, and fixedfunc's own.

GL records an error and ignores the call that caused it.  PyOpenGL checks
glGetError after each call and raises ``OpenGL.error.GLError``.  fixedfunc does
the same by default (``fixedfunc.ERROR_CHECKING = True``): the state records the
error, and the gl function raises :class:`GLError` once the call has run (at
glEnd for errors made between glBegin and glEnd, as PyOpenGL); with checking
off the code stays recorded for glGetError.  Either way the call changes no
state: every state method validates fully before it writes anything.
"""
from . import constants
from .constants import CONSTANTS

# The codes as plain ints, constants' values: what the state records and
# glGetError returns (PyOpenGL's glGetError returns an int too; GLError.err is
# the named GLenum, CONSTANTS_BY_CODE).
GL_NO_ERROR = int(constants.GL_NO_ERROR)
GL_INVALID_ENUM = int(constants.GL_INVALID_ENUM)
GL_INVALID_VALUE = int(constants.GL_INVALID_VALUE)
GL_INVALID_OPERATION = int(constants.GL_INVALID_OPERATION)
GL_STACK_OVERFLOW = int(constants.GL_STACK_OVERFLOW)
GL_STACK_UNDERFLOW = int(constants.GL_STACK_UNDERFLOW)
GL_OUT_OF_MEMORY = int(constants.GL_OUT_OF_MEMORY)

# gluErrorString's wording, which PyOpenGL puts in GLError.description.
DESCRIPTIONS = {
    GL_NO_ERROR: b"no error",
    GL_INVALID_ENUM: b"invalid enumerant",
    GL_INVALID_VALUE: b"invalid value",
    GL_INVALID_OPERATION: b"invalid operation",
    GL_STACK_OVERFLOW: b"stack overflow",
    GL_STACK_UNDERFLOW: b"stack underflow",
    GL_OUT_OF_MEMORY: b"out of memory",
}


class Error(Exception):
    """Base class of fixedfunc's own errors."""


class GLError(Error):
    """A GL error raised by a call, shaped like PyOpenGL's ``GLError``.

    ``err`` is the GL code, ``baseOperation`` the gl function, ``pyArgs`` the
    arguments it was given and ``description`` gluErrorString's text.
    """

    def __init__(self, err, baseOperation=None, pyArgs=(), cArguments=None, description=None, result=None):
        self.err = CONSTANTS_BY_CODE.get(err, err)
        self.baseOperation = baseOperation
        self.pyArgs = tuple(pyArgs)
        self.cArguments = self.pyArgs if cArguments is None else tuple(cArguments)
        self.description = DESCRIPTIONS.get(err, b"unknown error") if description is None else description
        self.result = result
        super().__init__(err)

    def __str__(self):
        name = getattr(self.baseOperation, "__name__", self.baseOperation)
        lines = [
            f"\terr = {int(self.err)} ({self.err!r})",
            f"\tdescription = {self.description!r}",
            f"\tbaseOperation = {name}",
            f"\tpyArgs = {self.pyArgs!r}",
        ]
        return "GLError(\n" + ",\n".join(lines) + "\n)"

    __repr__ = __str__


CONSTANTS_BY_CODE = {
    int(CONSTANTS[n]): CONSTANTS[n]
    for n in ("GL_INVALID_ENUM", "GL_INVALID_VALUE", "GL_INVALID_OPERATION",
              "GL_STACK_OVERFLOW", "GL_STACK_UNDERFLOW", "GL_OUT_OF_MEMORY")
}


class NullFunctionError(Error):
    """Calling a GL function the context does not provide (PyOpenGL's
    OpenGL.error.NullFunctionError; ``fixedfunc run`` gives it that name)."""


class NoCurrentContextError(Error):
    """A gl function was called while no fixedfunc context is current."""

    def __init__(self, what="this call"):
        super().__init__(
            f"{what} needs a current fixedfunc context: create one with "
            "fixedfunc.headless(width, height) (it becomes current), or enter "
            "an existing one with `with ctx:`"
        )


class BackendUnavailable(Error):
    """No headless backend could be started; the message names the fix."""


class ShaderCompileError(Error):
    """A generated program failed to compile or link (a fixedfunc bug)."""
