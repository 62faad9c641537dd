"""fixedfunc: the OpenGL fixed-function pipeline on core-profile GL.

    import fixedfunc
    from fixedfunc.gl import *

    with fixedfunc.headless(256, 256) as ctx:
        glBegin(GL_TRIANGLES)
        glColor3f(1, 0, 0); glVertex2f(-1, -1)
        glColor3f(0, 1, 0); glVertex2f(1, -1)
        glColor3f(0, 0, 1); glVertex2f(0, 1)
        glEnd()
        ctx.save("triangle.png")
"""
__version__ = "0.1.0"

#: Raise GLError from the failing call (True, PyOpenGL's default) or record
#: the error for glGetError (False).
ERROR_CHECKING = True

from .backends import available as available_backends  # noqa: E402
from .context import Context, headless  # noqa: E402
from .errors import (BackendUnavailable, Error, GLError,  # noqa: E402
                     NoCurrentContextError, ShaderCompileError)
from .state import NotEmulatedWarning  # noqa: E402
from .window import Window, window  # noqa: E402

__all__ = [
    "ERROR_CHECKING", "Context", "headless", "Window", "window", "available_backends", "GLError", "Error",
    "BackendUnavailable", "NoCurrentContextError", "ShaderCompileError",
    "NotEmulatedWarning", "__version__",
]
