"""PyOpenGL's type names and helpers, as ``from OpenGL.GL import *`` brings them.

The GL types are plain ctypes types in PyOpenGL (OpenGL/raw/GL/_types.py:
``GLfloat`` *is* ``ctypes.c_float``), and ctypes caches array types, so the
names here are the very objects PyOpenGL exports: ``GLfloat_3`` is
``OpenGL.GL.GLfloat_3``, and a program may build ``GLfloat_4(1, 1, 1, 1)``
or ``(GLfloat * 16)()`` with either.  PyOpenGL generates only the array forms
listed here (2, 3 and 4 of GLfloat and GLdouble, and GLubyte_3); a program
that wants others multiplies, as it would with PyOpenGL.

The helpers are the ones PyOpenGL's star import carries that era programs
call: ``sizeof``, ``as_8_bit``, ``as_int``, the ctypes names, and Python 2
spellings (``long``, ``unicode``).  Nothing here imports PyOpenGL.
"""
import ctypes
from ctypes import ArgumentError, c_char_p, c_int, sizeof

# -- the GL scalar types (PyOpenGL's OpenGL.raw.GL._types) -------------------------
GLvoid = None
void = None
GLboolean = ctypes.c_ubyte
GLenum = ctypes.c_uint
GLbitfield = ctypes.c_uint
GLbyte = ctypes.c_byte
GLubyte = ctypes.c_ubyte
GLshort = ctypes.c_short
GLushort = ctypes.c_ushort
GLint = ctypes.c_int
GLuint = ctypes.c_uint
GLulong = ctypes.c_ulong
GLfixed = ctypes.c_int32
GLclampx = ctypes.c_int32
GLsizei = ctypes.c_uint  # unsigned in PyOpenGL ("explicitly called out as equivalent to a uint")
GLintptr = GLintptrARB = GLvdpauSurfaceNV = ctypes.c_ssize_t
GLsizeiptr = GLsizeiptrARB = ctypes.c_size_t
GLfloat = ctypes.c_float
GLclampf = ctypes.c_float
GLdouble = ctypes.c_double
GLclampd = ctypes.c_double
GLchar = GLcharARB = ctypes.c_char
GLhandle = GLhandleARB = ctypes.c_uint
GLint64 = GLint64EXT = ctypes.c_int64
GLuint64 = GLuint64EXT = ctypes.c_uint64
GLhalfARB = GLhalfNV = ctypes.c_ushort  # PyOpenGL's stand-in: ctypes has no half float
GLvoidp = ctypes.c_void_p
size_t = ctypes.c_size_t
int32_t = ctypes.c_int32
int64_t = ctypes.c_int64

# -- the array forms PyOpenGL generates ------------------------------------------
GLfloat_2 = GLfloat * 2
GLfloat_3 = GLfloat * 3
GLfloat_4 = GLfloat * 4
GLdouble_2 = GLdouble * 2
GLdouble_3 = GLdouble * 3
GLdouble_4 = GLdouble * 4
GLubyte_3 = GLubyte * 3

# -- Python 2 spellings and helpers (OpenGL._bytes, OpenGL._scalar) ----------------
bytes = bytes  # noqa: PLW0127 (exported, as PyOpenGL exports it)
unicode = str
long = int
integer_types = (int,)


def as_8_bit(x, encoding="utf-8"):
    """``x`` as bytes: text is encoded, bytes kept, anything else str()'d first."""
    if isinstance(x, str):
        return x.encode(encoding)
    if isinstance(x, bytes):
        return x
    return str(x).encode(encoding)


def as_int(value):
    """``value`` as an int, whether or not a size-1 result was unpacked: the
    first element of a sequence, the ``.value`` of a ctypes scalar."""
    try:
        len(value)
    except TypeError:
        pass
    else:
        value = value[0]
    return int(getattr(value, "value", value))


#: The names ``from fixedfunc.gl import *`` gives from this module.
__all__ = [
    "GLvoid", "void", "GLboolean", "GLenum", "GLbitfield", "GLbyte", "GLubyte", "GLshort",
    "GLushort", "GLint", "GLuint", "GLulong", "GLfixed", "GLclampx", "GLsizei", "GLintptr",
    "GLintptrARB", "GLvdpauSurfaceNV", "GLsizeiptr", "GLsizeiptrARB", "GLfloat", "GLclampf",
    "GLdouble", "GLclampd", "GLchar", "GLcharARB", "GLhandle", "GLhandleARB", "GLint64",
    "GLint64EXT", "GLuint64", "GLuint64EXT", "GLhalfARB", "GLhalfNV", "GLvoidp", "size_t",
    "int32_t", "int64_t",
    "GLfloat_2", "GLfloat_3", "GLfloat_4", "GLdouble_2", "GLdouble_3", "GLdouble_4",
    "GLubyte_3",
    "ctypes", "ArgumentError", "c_char_p", "c_int", "sizeof",
    "bytes", "unicode", "long", "integer_types", "as_8_bit", "as_int",
]
