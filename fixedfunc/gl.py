"""The GL surface: PyOpenGL-compatible names over fixedfunc's state.

``from fixedfunc.gl import *`` gives the GL_ constants (Khronos values) and
the functions with PyOpenGL's signatures.  This module is deliberately thin:
each function checks and converts its arguments and calls into the current
context's :class:`~fixedfunc.state.State`; nothing here renders.

The vertex calls are the hot path of immediate mode.  They reach the current
context's assembler through a module global that :func:`_bind` rebinds when a
context becomes current, so a glVertex3f or a glColor3f is one five-float
record tuple and one list.extend (see immediate.py for the record format).
"""
from .constants import CONSTANTS as _CONSTANTS
from .constants import GLenum as _GLenum
from .errors import NoCurrentContextError as _NoCurrentContextError
from numpy import float32 as _f32
from .pytypes import *  # noqa: F401,F403  PyOpenGL's GLfloat, GLfloat_3, sizeof, as_8_bit...
from .pytypes import __all__ as _PYTYPES
from .errors import Error, GLError  # noqa: F401  (OpenGL.GL exports both, and GLerror)
from . import matrix as _matrix

globals().update(_CONSTANTS)
GLerror = GLError

# -- the current context ---------------------------------------------------
class _NoContext:
    """Stands in for the state and the assembler lists while none is current."""

    def __getattr__(self, name):
        raise _NoCurrentContextError("fixedfunc.gl")

    def __len__(self):
        raise _NoCurrentContextError("fixedfunc.gl")


def _no_context(*args):
    raise _NoCurrentContextError("fixedfunc.gl")


_NONE = _NoContext()
_ctx = _NONE
_s = _NONE
_emit = _no_context


def _bind(ctx):
    """Point the gl functions at ``ctx`` (None: no current context)."""
    global _ctx, _s, _emit
    if ctx is None:
        _ctx = _s = _NONE
        _emit = _no_context
        return
    _ctx = ctx
    _s, _emit = ctx.state.dispatch()
    global _pending
    _pending = ctx.state.error_flag != 0


def _rebind():
    """After a call that may change who gl calls talk to (display lists)."""
    global _s, _emit
    _s, _emit = _ctx.state.dispatch()


def _alias(func, name):
    """The same function under another GL name (glVertex3d is glVertex3f)."""
    code = func.__code__.replace(co_name=name)
    clone = type(func)(code, func.__globals__, name, func.__defaults__, func.__closure__)
    clone.__qualname__ = name
    clone.__doc__ = func.__doc__
    return clone


def _matrix16(m, name):
    """16 numbers from a flat or 4x4 sequence, in GL (column-major) order."""
    if type(m) in (list, tuple) and not any(hasattr(v, "__len__") and
                                            not isinstance(v, (str, bytes)) for v in m):
        flat = _numbers(m, "f")  # PyOpenGL's list handler: a TypeError for a bad element
    else:
        import numpy as np
        try:
            flat = np.ravel(np.asarray(m, np.float64)).tolist()
        except (TypeError, ValueError):
            raise TypeError(f"{name} needs 16 numbers") from None
    if len(flat) != 16:
        raise ValueError(f"{name} needs 16 numbers, got {len(flat)}")
    return flat


# -- vector arguments, read as PyOpenGL reads them ---------------------------------
# PyOpenGL turns a vector argument into a C array of the function's type:
# lists, tuples, numpy arrays of any shape (flattened) and ctypes arrays or
# scalars all work, and a count other than the function's is a ValueError.
# The vector calls try a plain unpack first (no cheaper way to read three
# numbers) and come here only for the other forms.
def _flat_any(v, code="d"):
    """Every number in ``v``, flattened (a ctypes scalar is its value); the
    elements of a list as PyOpenGL's list handler takes them for ``code``."""
    if hasattr(v, "__len__"):
        if type(v) in (tuple, list) and not any(hasattr(x, "__len__") and
                                                not isinstance(x, (str, bytes)) for x in v):
            return _numbers(v, code)
        import numpy as np
        return np.ravel(np.asarray(v)).tolist()
    return [_array_scalar(v, code)]


def _array_scalar(v, code):
    """A scalar given for an array parameter, as PyOpenGL passes it: a number
    as a one-element array, a ctypes scalar by reference (Mesa reads its
    bytes as the array's type: GLint 1 given to glMaterialfv is 1e-45)."""
    import numpy as np
    if type(v) in (int, float, bool) or isinstance(v, np.number) or \
            isinstance(v, np.ndarray) and v.ndim == 0 and v.dtype.kind in "iuf":
        return v
    if isinstance(v, _ctypes._SimpleCData) and _ctypes.sizeof(v) >= 4 and code in "fi":
        return _CTYPE[code].from_buffer_copy(bytes(v)[:4]).value
    raise TypeError(f"No array-type handler for type {type(v).__module__}.{type(v).__name__} "
                    f"(value: {v!r:.50}) registered")


def _flat(v, n):
    """The ``n`` numbers of a vector argument; another count is PyOpenGL's ValueError."""
    values = _flat_any(v)
    if len(values) != n:
        raise ValueError(f"Expected {n} values, got {len(values)}: {v!r}")
    return values


def _flat3(v):
    try:
        x, y, z = v
        return x, y, z
    except (TypeError, ValueError):
        return _flat(v, 3)


# -- scalar arguments, converted as ctypes converts them for PyOpenGL ----------------
# PyOpenGL passes a number argument to a C parameter through ctypes: an int,
# a float, a numpy scalar or anything with __float__ (or __index__) for a
# GLfloat or GLdouble; only __index__ for the integer types, whose values
# wrap to the type's width; and an instance of the parameter's very ctypes
# type (a GLfloat for a GLfloat, not a GLdouble).  Anything else is a
# ctypes.ArgumentError at the call.  An element of a list given for an
# array parameter goes through the ctypes constructor instead (no instance
# passes there): a TypeError.
#
# The fast check is a ``struct`` pack of the arguments in the C types'
# formats, one call for all of them: the same conversions, refusing also
# what ctypes would wrap (out of range integers, GLfloat instances).  Those
# come to :func:`_scalar_args`, which converts as ctypes does or raises as it
# does.  Codes: f GLfloat, d GLdouble, i GLint, I GLenum/GLuint/GLbitfield,
# z GLsizei (a c_uint in PyOpenGL, a signed int in Mesa), h GLshort,
# H GLushort, b GLbyte, B GLubyte/GLboolean; * an array or other object, as
# the function takes it.
import ctypes as _ctypes  # noqa: E402
import sys as _sys  # noqa: E402
from struct import Struct as _Struct  # noqa: E402
from struct import error as _StructError  # noqa: E402

from .immediate import pack_record as _rec  # noqa: E402
from .immediate import pack_normal as _rec_n  # noqa: E402
from .immediate import pack_vertex2 as _rec_v2, pack_vertex3 as _rec_v3  # noqa: E402
from . import codecache as _codecache  # noqa: E402

# The code of the functions generated below, kept between processes (~30 ms
# of CPU compiling them, ~3 ms loading them back: codecache.py).
_CODE = _codecache.CodeCache("gl")

_CTYPE = {"f": _ctypes.c_float, "d": _ctypes.c_double, "i": _ctypes.c_int,
          "I": _ctypes.c_uint, "z": _ctypes.c_uint, "h": _ctypes.c_short,
          "H": _ctypes.c_ushort, "b": _ctypes.c_byte, "B": _ctypes.c_ubyte}
_FORMAT = {"f": "f", "d": "d", "i": "i", "I": "I", "z": "i", "h": "h", "H": "H", "b": "b",
           "B": "B"}
# PyOpenGL's suffix letters -> codes (glColor3ub: B).
_SUFFIX = {"f": "f", "d": "d", "i": "i", "s": "h", "b": "b", "ub": "B", "us": "H", "ui": "I"}
# (numpy raises TypeError itself for a float array given as an integer)
_BAD = (_StructError, OverflowError, TypeError)


def _packer(codes):
    """struct pack that checks scalars of these codes (see above)."""
    return _Struct("".join(_FORMAT[c] for c in codes)).pack


def _scalar(value, code, position):
    """One scalar as ctypes passes it to a parameter of type ``code``."""
    ctype = _CTYPE[code]
    if isinstance(value, ctype):
        value = value.value
    else:
        try:
            value = ctype(value).value
        except Exception:  # noqa: BLE001  ctypes' from_param refuses it, whatever the reason
            raise _ctypes.ArgumentError(f"argument {position}: TypeError: wrong type") from None
    if code == "z" and value >= 0x80000000:
        value -= 1 << 32  # GLsizei is signed in Mesa
    return value


def _scalar_args(codes, values, first=1):
    """The arguments as the C function receives them, or ctypes.ArgumentError."""
    return [_scalar(v, c, first + i) for i, (c, v) in enumerate(zip(codes, values))]


def _numbers(values, code):
    """A list argument's elements as PyOpenGL's list handler converts them
    (one struct pack checks them all; a TypeError for a bad one)."""
    try:
        try:
            pack = _LIST_PACKS[len(values), code]
        except KeyError:
            if len(_LIST_PACKS) > 64:
                _LIST_PACKS.clear()
            pack = _LIST_PACKS[len(values), code] = _Struct(f"{len(values)}{_FORMAT[code]}").pack
        pack(*values)
        return list(values)
    except _BAD:
        return [_element(v, code) for v in values]


_LIST_PACKS = {}  # (length, code): its Struct's pack (glMaterialfv's 4 floats, per object)


def _element(value, code):
    """One element of a list argument, as PyOpenGL's list handler converts it."""
    return _CTYPE[code](value).value  # a TypeError as PyOpenGL's otherwise


def _suffix_code(name):
    """The argument code of a vertex-style function from its name (glColor3ubv: B)."""
    name = name[:-1] if name.endswith("v") else name
    return _SUFFIX.get(name[-2:]) or _SUFFIX.get(name[-1:], "d")


def _reals(values):
    """The slow path of the vertex calls: their scalar arguments converted as
    ctypes converts them for the calling function (glVertex3f, glVertex3d...:
    its name says the type), or ctypes.ArgumentError."""
    return _scalar_args(_suffix_code(_sys._getframe(1).f_code.co_name) * len(values), values)


def _elements(values):
    """The slow path of the vertex vector calls: the elements converted as
    PyOpenGL's list handler converts them, or its TypeError."""
    code = _suffix_code(_sys._getframe(1).f_code.co_name)
    return [_element(v, code) for v in values]


# -- errors, raised the way PyOpenGL raises them ------------------------------
# The state only records errors (first one sticks, as in Mesa).  Like
# PyOpenGL's glCheckError, the gl functions read the error after the call has
# run and raise it then.  Between glBegin and glEnd PyOpenGL checks nothing
# (its onBegin/onEnd), so an error made there surfaces at glEnd; GLU
# functions are not checked either, so theirs surface at the next gl call.
_pending = False  # an error was recorded since the last check
_suspended = False  # from glBegin (even a failing one) to glEnd, as PyOpenGL


def _mark_pending():
    """Every state's error sink (State's on_error, given by context.py)."""
    global _pending
    _pending = True


def _check(func, args, result=None):
    """Raise the recorded error, if any, as PyOpenGL's check after a call."""
    global _pending
    if _suspended:
        return
    import fixedfunc
    if not fixedfunc.ERROR_CHECKING:
        _pending = False  # kept for glGetError
        return
    state = _ctx.state
    if state.asm.mode is not None:
        # A display list opened a glBegin that PyOpenGL does not know about:
        # its glGetError there is itself GL_INVALID_OPERATION (and reads 0).
        state.error(GL_INVALID_OPERATION)
        return
    code = state.get_error()
    _pending = False
    if code:
        from .errors import GLError
        raise GLError(code, baseOperation=func, pyArgs=args, result=result)


# -- immediate mode --------------------------------------------------------
def _begin(mode):
    global _s
    if _s.begin(mode):
        _s = _s.inside  # until glEnd, only what GL allows there gets through


def _end():
    global _s
    if _s.end():
        _s = _s.outside


def glBegin(mode):
    global _suspended, _s
    _suspended = True  # PyOpenGL's onBegin, whether or not glBegin succeeds
    if _s.begin(mode):  # (_begin's body: one call fewer a primitive)
        _s = _s.inside


def glEnd():
    global _suspended, _s
    if _s.end():  # (_end's)
        _s = _s.outside
    _suspended = False
    if _pending:
        _check(glEnd, ())


# Each call packs its record with one struct call (immediate.pack_record),
# which is also the argument check: a value ctypes would refuse, or one it
# would convert differently (a GLfloat instance, an integer out of range),
# fails there before anything is stored and takes the slow path, _reals for
# scalars (ctypes.ArgumentError, as PyOpenGL) and _elements for the elements
# of a vector (TypeError, as PyOpenGL's list handler).  Plain numbers pay
# nothing for it: packing the record is cheaper than the conversion the
# batch build made of a list of Python floats.  (The hottest pack their
# zeros as pad bytes: _rec_v2, _rec_v3, _rec_n.)
def glVertex2f(x, y):
    try:
        _emit(_rec_v2(x, y, 1.0))
    except _BAD:
        _emit(_rec(0.0, *_reals((x, y)), 0.0, 1.0))


def glVertex3f(x, y, z):
    try:
        _emit(_rec_v3(x, y, z, 1.0))
    except _BAD:
        _emit(_rec(0.0, *_reals((x, y, z)), 1.0))


def glVertex4f(x, y, z, w):
    try:
        _emit(_rec(0.0, x, y, z, w))
    except _BAD:
        _emit(_rec(0.0, *_reals((x, y, z, w))))


def glVertex2fv(v):
    try:
        x, y = v
    except (TypeError, ValueError):
        x, y = _flat(v, 2)
    try:
        _emit(_rec_v2(x, y, 1.0))
    except _BAD:
        _emit(_rec(0.0, *_elements((x, y)), 0.0, 1.0))


def glVertex3fv(v):
    try:
        x, y, z = v
    except (TypeError, ValueError):
        x, y, z = _flat(v, 3)
    try:
        _emit(_rec_v3(x, y, z, 1.0))
    except _BAD:
        _emit(_rec(0.0, *_elements((x, y, z)), 1.0))


def glVertex4fv(v):
    try:
        x, y, z, w = v
    except (TypeError, ValueError):
        x, y, z, w = _flat(v, 4)
    try:
        _emit(_rec(0.0, x, y, z, w))
    except _BAD:
        _emit(_rec(0.0, *_elements((x, y, z, w))))


def glNormal3f(nx, ny, nz):
    try:
        _emit(_rec_n(2.0, nx, ny, nz))
    except _BAD:
        _emit(_rec(2.0, *_reals((nx, ny, nz)), 0.0))


def glNormal3fv(v):
    try:
        x, y, z = v
    except (TypeError, ValueError):
        x, y, z = _flat(v, 3)
    try:
        _emit(_rec_n(2.0, x, y, z))
    except _BAD:
        _emit(_rec(2.0, *_elements((x, y, z)), 0.0))


# Integer normals and colors are normalized with Mesa's conversions
# (main/macros.h), which are GL 2.1 table 2.9: c / (2^b - 1) unsigned, (2c + 1)
# / (2^b - 1) signed, computed operation for operation: in GLfloat for bytes
# and shorts -- a product with the GLfloat reciprocal, exact in a Python
# float and rounded to float32 where the call packs its record -- and in double
# for 32-bit integers.  (arrays._CPU_CONVERSIONS are the same macros over
# whole arrays; these stay scalar, since numpy per call would cost more.)
# (GLubyte colors are a division, (float) u / 255.0F, as Mesa's table has it.)
_SIGNED_BYTE_SCALE = float(_f32(1.0) / _f32(255.0))
_SHORT_SCALE = float(_f32(1.0) / _f32(65535.0))
_INT_SCALE = 1.0 / 4294967295.0


def _int_to_float(i):
    """INT_TO_FLOAT: (2.0F * i + 1.0F) in GLfloat, times a double."""
    if -0x400000 < i < 0x400000:
        return (2 * i + 1) * _INT_SCALE  # 2i + 1 is exact in a float
    return float(_f32(2.0 * float(_f32(i)) + 1.0)) * _INT_SCALE


def _integers(codes):
    """(pack, unpack) of ``codes``: unpack(pack(*values)) are the checked values
    as Python ints, fit for the arithmetic of the conversions below."""
    packer = _Struct("".join(_FORMAT[c] for c in codes))
    return packer.pack, packer.unpack


(_p_bbb, _u_bbb), (_p_hhh, _u_hhh), (_p_iii, _u_iii) = map(_integers, ("bbb", "hhh", "iii"))


def glNormal3b(nx, ny, nz):
    try:
        nx, ny, nz = _u_bbb(_p_bbb(nx, ny, nz))
    except _BAD:
        nx, ny, nz = _reals((nx, ny, nz))
    _emit(_rec(2.0, (2 * nx + 1) * _SIGNED_BYTE_SCALE, (2 * ny + 1) * _SIGNED_BYTE_SCALE,
               (2 * nz + 1) * _SIGNED_BYTE_SCALE, 0.0))


def glNormal3s(nx, ny, nz):
    try:
        nx, ny, nz = _u_hhh(_p_hhh(nx, ny, nz))
    except _BAD:
        nx, ny, nz = _reals((nx, ny, nz))
    _emit(_rec(2.0, (2 * nx + 1) * _SHORT_SCALE, (2 * ny + 1) * _SHORT_SCALE,
               (2 * nz + 1) * _SHORT_SCALE, 0.0))


def glNormal3i(nx, ny, nz):
    try:
        nx, ny, nz = _u_iii(_p_iii(nx, ny, nz))
    except _BAD:
        nx, ny, nz = _reals((nx, ny, nz))
    _emit(_rec(2.0, _int_to_float(nx), _int_to_float(ny), _int_to_float(nz), 0.0))


def glColor3f(red, green, blue):
    try:
        _emit(_rec(1.0, red, green, blue, 1.0))
    except _BAD:
        _emit(_rec(1.0, *_reals((red, green, blue)), 1.0))


def glColor4f(red, green, blue, alpha):
    try:
        _emit(_rec(1.0, red, green, blue, alpha))
    except _BAD:
        _emit(_rec(1.0, *_reals((red, green, blue, alpha))))


def glColor3fv(v):
    try:
        r, g, b = v
    except (TypeError, ValueError):
        r, g, b = _flat(v, 3)
    try:
        _emit(_rec(1.0, r, g, b, 1.0))
    except _BAD:
        _emit(_rec(1.0, *_elements((r, g, b)), 1.0))


def glColor4fv(v):
    try:
        r, g, b, a = v
    except (TypeError, ValueError):
        r, g, b, a = _flat(v, 4)
    try:
        _emit(_rec(1.0, r, g, b, a))
    except _BAD:
        _emit(_rec(1.0, *_elements((r, g, b, a))))


(_p_ub3, _u_ub3), (_p_ub4, _u_ub4) = _integers("BBB"), _integers("BBBB")


def glColor3ub(red, green, blue):
    try:
        red, green, blue = _u_ub3(_p_ub3(red, green, blue))
    except _BAD:
        red, green, blue = _reals((red, green, blue))
    _emit(_rec(1.0, red / 255.0, green / 255.0, blue / 255.0, 1.0))


def glColor4ub(red, green, blue, alpha):
    try:
        red, green, blue, alpha = _u_ub4(_p_ub4(red, green, blue, alpha))
    except _BAD:
        red, green, blue, alpha = _reals((red, green, blue, alpha))
    _emit(_rec(1.0, red / 255.0, green / 255.0, blue / 255.0, alpha / 255.0))


def _color_normalized(unsigned, signed, unsigned_code, signed_code):
    """glColor for one integer type, from its two conversions."""
    (p_u3, u_u3), (p_u4, u_u4) = _integers(unsigned_code * 3), _integers(unsigned_code * 4)
    (p_s3, u_s3), (p_s4, u_s4) = _integers(signed_code * 3), _integers(signed_code * 4)

    def unsigned3(red, green, blue):
        try:
            red, green, blue = u_u3(p_u3(red, green, blue))
        except _BAD:
            red, green, blue = _reals((red, green, blue))
        _emit(_rec(1.0, unsigned(red), unsigned(green), unsigned(blue), 1.0))

    def unsigned4(red, green, blue, alpha):
        try:
            red, green, blue, alpha = u_u4(p_u4(red, green, blue, alpha))
        except _BAD:
            red, green, blue, alpha = _reals((red, green, blue, alpha))
        _emit(_rec(1.0, unsigned(red), unsigned(green), unsigned(blue), unsigned(alpha)))

    def signed3(red, green, blue):
        try:
            red, green, blue = u_s3(p_s3(red, green, blue))
        except _BAD:
            red, green, blue = _reals((red, green, blue))
        _emit(_rec(1.0, signed(red), signed(green), signed(blue), 1.0))

    def signed4(red, green, blue, alpha):
        try:
            red, green, blue, alpha = u_s4(p_s4(red, green, blue, alpha))
        except _BAD:
            red, green, blue, alpha = _reals((red, green, blue, alpha))
        _emit(_rec(1.0, signed(red), signed(green), signed(blue), signed(alpha)))

    return unsigned3, unsigned4, signed3, signed4


glColor3us, glColor4us, glColor3s, glColor4s = _color_normalized(
    lambda c: c * _SHORT_SCALE, lambda c: (2 * c + 1) * _SHORT_SCALE, "H", "h")
glColor3ui, glColor4ui, glColor3i, glColor4i = _color_normalized(
    lambda c: c * _INT_SCALE, _int_to_float, "I", "i")
glColor3b, glColor4b = _color_normalized(
    None, lambda c: (2 * c + 1) * _SIGNED_BYTE_SCALE, "B", "b")[2:]


def _vector_form(func, n, name):
    """glXxxNtv(v) in terms of glXxxNt(*v[:n]), its elements converted as
    PyOpenGL's list handler converts them (a TypeError for a bad one)."""
    code = _suffix_code(name)

    def vector(v):
        values = v if type(v) in (tuple, list) and len(v) == n else _flat(v, n)
        func(*[_element(x, code) for x in values])
    return _alias(vector, name)


def glTexCoord1f(s):
    try:
        _emit(_rec(3.0, s, 0.0, 0.0, 1.0))
    except _BAD:
        _emit(_rec(3.0, *_reals((s,)), 0.0, 0.0, 1.0))


def glTexCoord2f(s, t):
    try:
        _emit(_rec(3.0, s, t, 0.0, 1.0))
    except _BAD:
        _emit(_rec(3.0, *_reals((s, t)), 0.0, 1.0))


def glTexCoord3f(s, t, r):
    try:
        _emit(_rec(3.0, s, t, r, 1.0))
    except _BAD:
        _emit(_rec(3.0, *_reals((s, t, r)), 1.0))


def glTexCoord4f(s, t, r, q):
    try:
        _emit(_rec(3.0, s, t, r, q))
    except _BAD:
        _emit(_rec(3.0, *_reals((s, t, r, q))))


def glTexCoord1fv(v):
    try:
        s, = v
    except (TypeError, ValueError):
        s, = _flat(v, 1)
    try:
        _emit(_rec(3.0, s, 0.0, 0.0, 1.0))
    except _BAD:
        _emit(_rec(3.0, *_elements((s,)), 0.0, 0.0, 1.0))


def glTexCoord2fv(v):
    try:
        s, t = v
    except (TypeError, ValueError):
        s, t = _flat(v, 2)
    try:
        _emit(_rec(3.0, s, t, 0.0, 1.0))
    except _BAD:
        _emit(_rec(3.0, *_elements((s, t)), 0.0, 1.0))


def glTexCoord3fv(v):
    try:
        s, t, r = v
    except (TypeError, ValueError):
        s, t, r = _flat(v, 3)
    try:
        _emit(_rec(3.0, s, t, r, 1.0))
    except _BAD:
        _emit(_rec(3.0, *_elements((s, t, r)), 1.0))


def glTexCoord4fv(v):
    try:
        s, t, r, q = v
    except (TypeError, ValueError):
        s, t, r, q = _flat(v, 4)
    try:
        _emit(_rec(3.0, s, t, r, q))
    except _BAD:
        _emit(_rec(3.0, *_elements((s, t, r, q))))


def _integer_forms(base, tag, n, fill, t):
    """glVertexNi/s and glTexCoordNi/s (and their v forms): the integers
    checked as integers of their type, then stored like the float form."""
    names = "xyzw"[:n] if base == "glVertex" else "strq"[:n]
    args = ", ".join(names)
    record = ", ".join((repr(tag),) + tuple(names) + tuple(repr(f) for f in fill))
    source = (
        f"def _make(_check):\n"
        f"    def {base}{n}{t}({args}):\n"
        f"        try:\n"
        f"            _check({args})\n"
        f"        except _BAD:\n"
        f"            {args}, = _reals(({args},))\n"
        f"        _emit(_rec({record}))\n"
        f"    def {base}{n}{t}v(v):\n"
        f"        try:\n"
        f"            {args}, = v\n"
        f"        except (TypeError, ValueError):\n"
        f"            {args}, = _flat(v, {n})\n"
        f"        try:\n"
        f"            _check({args})\n"
        f"        except _BAD:\n"
        f"            {args}, = _elements(({args},))\n"
        f"        _emit(_rec({record}))\n"
        f"    return {base}{n}{t}, {base}{n}{t}v\n")
    scope = {}
    exec(_CODE.compile(source, f"<{base}{n}{t}>"), globals(), scope)  # noqa: S102
    return scope["_make"](_packer(_SUFFIX[t] * n))


def _register_variants():
    g = globals()
    # The d forms are the f functions (the record is GLfloats either way, a
    # double rounded at the call as Mesa's glVertex3d casts it to GLfloat;
    # only the slow path, by the name, tells a GLfloat from a GLdouble).
    for base, tag in (("glVertex", 0.0), ("glTexCoord", 3.0)):
        for n in ((2, 3, 4) if base == "glVertex" else (1, 2, 3, 4)):
            g[f"{base}{n}d"] = _alias(g[f"{base}{n}f"], f"{base}{n}d")
            g[f"{base}{n}dv"] = _alias(g[f"{base}{n}fv"], f"{base}{n}dv")
            fill = (0.0, 0.0, 0.0, 1.0)[n:] if base == "glTexCoord" else (0.0, 1.0)[n - 2:]
            for t in ("i", "s"):
                g[f"{base}{n}{t}"], g[f"{base}{n}{t}v"] = _integer_forms(base, tag, n, fill, t)
    g["glNormal3d"] = _alias(glNormal3f, "glNormal3d")
    g["glNormal3dv"] = _alias(glNormal3fv, "glNormal3dv")
    for t in ("b", "s", "i"):
        g[f"glNormal3{t}"] = _alias(g[f"glNormal3{t}"], f"glNormal3{t}")
        g[f"glNormal3{t}v"] = _vector_form(g[f"glNormal3{t}"], 3, f"glNormal3{t}v")
    for n in (3, 4):
        g[f"glColor{n}d"] = _alias(g[f"glColor{n}f"], f"glColor{n}d")
        g[f"glColor{n}dv"] = _alias(g[f"glColor{n}fv"], f"glColor{n}dv")
        for t in ("b", "s", "us", "i", "ui"):
            g[f"glColor{n}{t}"] = _alias(g[f"glColor{n}{t}"], f"glColor{n}{t}")
            g[f"glColor{n}{t}v"] = _vector_form(g[f"glColor{n}{t}"], n, f"glColor{n}{t}v")
        g[f"glColor{n}ubv"] = _vector_form(g[f"glColor{n}ub"], n, f"glColor{n}ubv")


_register_variants()


# glMultiTexCoord (GL 1.3): glTexCoord for texture unit ``target``.  Mesa
# (vbo_attrib_tmp.h, dlist.c save_MultiTexCoord*) takes the unit as
# ``target & 0x7`` and never checks the enum: GL_TEXTURE0 + 9 is unit 1, and 0
# is unit 0.  Units 1-7 have record tags of their own (immediate.TEXCOORD_TAGS).
# The argument codes are spelled out in each function (not read from its
# name), so the ARB names can be the same code.
from .immediate import TEXCOORD_TAGS as _UNIT_TAGS  # noqa: E402


def _multi_texcoord_forms(n, t):
    """glMultiTexCoord<n><t>(target, ...) and glMultiTexCoord<n><t>v(target, v)."""
    code = _SUFFIX[t]
    names = "strq"[:n]
    args = ", ".join(names)
    record = ", ".join(("_UNIT_TAGS[target & 7]",) + tuple(names)
                       + tuple(repr(f) for f in (0.0, 0.0, 0.0, 1.0)[n:]))
    # Integer forms check their integers as ctypes does (a wrapped value takes
    # the slow path); the float ones need no check but the record's packing.
    check = "" if t in "fd" else f"            _check(target, {args})\n"
    source = (
        f"def _make(_check):\n"
        f"    def glMultiTexCoord{n}{t}(target, {args}):\n"
        f"        try:\n"
        f"{check}"
        f"            _emit(_rec({record}))\n"
        f"            return\n"
        f"        except _BAD:\n"
        f"            target, {args}, = _scalar_args({'I' + code * n!r}, (target, {args}))\n"
        f"        _emit(_rec({record}))\n"
        f"    def glMultiTexCoord{n}{t}v(target, v):\n"
        f"        try:\n"
        f"            {args}, = v\n"
        f"        except (TypeError, ValueError):\n"
        f"            {args}, = _flat(v, {n})\n"
        f"        try:\n"
        f"{check}"
        f"            _emit(_rec({record}))\n"
        f"            return\n"
        f"        except _BAD:\n"
        f"            target = _scalar(target, 'I', 1)\n"
        f"            {args}, = [_element(x, {code!r}) for x in ({args},)]\n"
        f"        _emit(_rec({record}))\n"
        f"    return glMultiTexCoord{n}{t}, glMultiTexCoord{n}{t}v\n")
    scope = {}
    exec(_CODE.compile(source, f"<glMultiTexCoord{n}{t}>"), globals(), scope)  # noqa: S102
    return scope["_make"](_packer("I" + code * n))


def _register_multi_texcoord():
    g = globals()
    for n in (1, 2, 3, 4):
        for t in ("s", "i", "f", "d"):
            g[f"glMultiTexCoord{n}{t}"], g[f"glMultiTexCoord{n}{t}v"] = _multi_texcoord_forms(n, t)


_register_multi_texcoord()


def glClientActiveTexture(texture):
    """The texture unit glTexCoordPointer and GL_TEXTURE_COORD_ARRAY act on."""
    _s.client_active_texture(texture)


_check_boolean = _packer("B")


def glEdgeFlag(flag):
    try:
        _check_boolean(flag)
    except _BAD:
        flag = _scalar(flag, "B", 1)
    _emit(_rec(4.0, 1.0 if flag else 0.0, 0.0, 0.0, 0.0))


def glEdgeFlagv(flag):
    flag = _element(_flat(flag, 1)[0], "B")
    _emit(_rec(4.0, 1.0 if flag else 0.0, 0.0, 0.0, 0.0))


def glShadeModel(mode):
    _s.set_shade_model(mode)


# -- matrices --------------------------------------------------------------
def glMatrixMode(mode):
    _s.matrix_mode(mode)


def glLoadIdentity():
    _s.load_identity()


def glLoadMatrixf(m):
    _s.load_matrix(_matrix16(m, "glLoadMatrix"))


def glMultMatrixf(m):
    _s.mult_matrix(_matrix16(m, "glMultMatrix"))


def glLoadTransposeMatrixf(m):
    _s.load_matrix(_matrix.transpose(_matrix16(m, "glLoadTransposeMatrix")))


def glMultTransposeMatrixf(m):
    _s.mult_matrix(_matrix.transpose(_matrix16(m, "glMultTransposeMatrix")))


def glTranslatef(x, y, z):
    _s.translate_f32(x, y, z)  # (its checked wrapper converted them to GLfloat)


def glTranslated(x, y, z):
    _s.translate(x, y, z)


def glScalef(x, y, z):
    _s.scale(float(x), float(y), float(z))


def glRotatef(angle, x, y, z):
    _s.rotate(angle, x, y, z)


def glFrustum(left, right, bottom, top, zNear, zFar):
    _s.frustum(float(left), float(right), float(bottom), float(top), float(zNear), float(zFar))


def glOrtho(left, right, bottom, top, zNear, zFar):
    _s.ortho(float(left), float(right), float(bottom), float(top), float(zNear), float(zFar))


def glPushMatrix():
    _s.push_matrix()


def glPopMatrix():
    _s.pop_matrix()


for _f in ("glLoadMatrix", "glMultMatrix", "glLoadTransposeMatrix", "glMultTransposeMatrix",
           "glScale", "glRotate"):
    globals()[_f + "d"] = _alias(globals()[_f + "f"], _f + "d")
del _f


# -- lighting ----------------------------------------------------------------
# Integer forms convert colors as normalized integers ((2i + 1) / (2^32 - 1),
# Mesa's INT_TO_FLOAT) and everything else as plain numbers.  The scalar
# forms pass (param, 0, 0, 0), as Mesa's glLightf does, so a vector pname
# given one value is accepted there too.  (Mesa's glMaterialf reads three
# floats of uninitialized memory past its one: see the README.)
from .lighting import LIGHT_COLORS as _LIGHT_COLOR_PNAMES  # noqa: E402
from .lighting import MATERIAL_COLORS as _MATERIAL_COLOR_PNAMES  # noqa: E402


def _ints(params, colors, pname):
    if pname in colors:
        return [_int_to_float(v) for v in params]
    return [float(v) for v in params]


def _seq(params, code="f"):
    """A glLight/glLightModel/glMaterial vector as Mesa receives it through
    PyOpenGL: flattened, and at least four values.  PyOpenGL passes a short
    array as it is and Mesa reads four values for a color or a position; the
    memory after a small array reads zero there (GL_DIFFUSE given three
    values stores alpha 0), so fixedfunc pads with zeros."""
    if type(params) in (tuple, list) and len(params) >= 4:
        return _numbers(params, code)
    values = _flat_any(params, code)
    return values + [0] * (4 - len(values)) if len(values) < 4 else values


def glLightf(light, pname, param):
    _s.light(light, pname, (param, 0.0, 0.0, 0.0))


def glLighti(light, pname, param):
    _s.light(light, pname, _ints((param, 0, 0, 0), _LIGHT_COLOR_PNAMES, pname))


def glLightfv(light, pname, params):
    _s.light(light, pname, _seq(params))


def glLightiv(light, pname, params):
    _s.light(light, pname, _ints(_seq(params, "i"), _LIGHT_COLOR_PNAMES, pname))


def glLightModelf(pname, param):
    _s.light_model(pname, (param, 0.0, 0.0, 0.0))


def glLightModeli(pname, param):
    _s.light_model(pname, _ints((param, 0, 0, 0), (GL_LIGHT_MODEL_AMBIENT,), pname))


def glLightModelfv(pname, params):
    _s.light_model(pname, _seq(params))


def glLightModeliv(pname, params):
    _s.light_model(pname, _ints(_seq(params, "i"), (GL_LIGHT_MODEL_AMBIENT,), pname))


def glMaterialf(face, pname, param):
    _s.material(face, pname, (param, 0.0, 0.0, 0.0))


def glMateriali(face, pname, param):
    _s.material(face, pname, _ints((param, 0, 0, 0), _MATERIAL_COLOR_PNAMES, pname))


def _material_vector(face, pname, params):
    _s.material(face, pname, _seq(params))


def glMaterialfv(face, pname, params):
    # (a color, outside glBegin/glEnd, not compiling: in one step, State's;
    # InsideBeginEnd's and ListRecorder's material_color decline)
    if not _s.material_color(face, pname, params):
        _material_vector(face, pname, params)


def glMaterialiv(face, pname, params):
    _s.material(face, pname, _ints(_seq(params, "i"), _MATERIAL_COLOR_PNAMES, pname))


def glColorMaterial(face, mode):
    _s.color_material(face, mode)


def glGetLightfv(light, pname, params=None):
    return _fill(params, _s.get_light_values(light, pname, False))


def glGetLightiv(light, pname, params=None):
    return _fill(params, _s.get_light_values(light, pname, True))


def glGetMaterialfv(face, pname, params=None):
    return _fill(params, _s.get_material_values(face, pname, False))


def glGetMaterialiv(face, pname, params=None):
    return _fill(params, _s.get_material_values(face, pname, True))


def glPushAttrib(mask):
    _s.push_attrib(mask)


def glPopAttrib():
    _s.pop_attrib()


# -- client vertex arrays ------------------------------------------------------
def glVertexPointer(size, type, stride, pointer):
    return _s.array_pointer(GL_VERTEX_ARRAY, size, type, stride, pointer)


def glNormalPointer(type, stride, pointer):
    return _s.array_pointer(GL_NORMAL_ARRAY, 3, type, stride, pointer)


def glColorPointer(size, type, stride, pointer):
    return _s.array_pointer(GL_COLOR_ARRAY, size, type, stride, pointer)


def glTexCoordPointer(size, type, stride, pointer):
    return _s.array_pointer(GL_TEXTURE_COORD_ARRAY, size, type, stride, pointer)


def glIndexPointer(type, stride, pointer):
    return _s.array_pointer(GL_INDEX_ARRAY, 1, type, stride, pointer)


def glEdgeFlagPointer(stride, pointer):
    """GLboolean flags (PyOpenGL converts the caller's to unsigned bytes).
    An int offset is PyOpenGL's ctypes.ArgumentError (it makes a GLboolean
    of it); a buffer offset is a c_void_p or None."""
    import ctypes
    import numpy as np
    if isinstance(pointer, (int, np.integer)):
        raise ctypes.ArgumentError(
            f"argument 2: TypeError: No array-type handler for type ctypes.c_ubyte "
            f"(value: c_ubyte({int(pointer) & 0xFF})) registered")
    return _s.array_pointer(GL_EDGE_FLAG_ARRAY, 1, GL_UNSIGNED_BYTE, stride, pointer)


def glEdgeFlagPointerb(pointer):
    """PyOpenGL's: signed bytes, read as GLboolean."""
    import numpy as np
    data = np.ascontiguousarray(pointer, np.int8)
    _s.array_pointer(GL_EDGE_FLAG_ARRAY, 1, GL_UNSIGNED_BYTE, 0, data.view(np.uint8))
    return data


def glGetPointerv(pname):
    return _s.get_pointer(pname)


def _pointer_helper(array, gl_type, name):
    """PyOpenGL's glXxxPointer<t>(array): the type is fixed, the size is the
    array's last dimension, the stride 0."""
    import numpy as np

    def helper(pointer):
        data = np.asarray(pointer, dtype=_DTYPES[gl_type])
        size = data.shape[-1] if data.ndim else 1
        size = {GL_NORMAL_ARRAY: 3, GL_INDEX_ARRAY: 1}.get(array, size)
        return _s.array_pointer(array, size, gl_type, 0, data)
    return _alias(helper, name)


def _register_pointer_helpers():
    g = globals()
    # PyOpenGL's table (OpenGL/GL/pointers.py), quirks included: the b forms
    # of glVertexPointer and glTexCoordPointer use GL_INT and GL_BYTE.
    table = {
        "glVertexPointer": (GL_VERTEX_ARRAY, {"d": GL_DOUBLE, "f": GL_FLOAT, "i": GL_INT,
                                              "b": GL_INT, "s": GL_SHORT}),
        "glNormalPointer": (GL_NORMAL_ARRAY, {"d": GL_DOUBLE, "f": GL_FLOAT, "i": GL_INT,
                                              "b": GL_BYTE, "s": GL_SHORT}),
        "glColorPointer": (GL_COLOR_ARRAY, {"d": GL_DOUBLE, "f": GL_FLOAT, "i": GL_INT,
                                            "s": GL_SHORT, "ub": GL_UNSIGNED_BYTE, "b": GL_BYTE,
                                            "ui": GL_UNSIGNED_INT, "us": GL_UNSIGNED_SHORT}),
        "glIndexPointer": (GL_INDEX_ARRAY, {"b": GL_INT, "d": GL_DOUBLE, "f": GL_FLOAT,
                                            "i": GL_INT, "s": GL_SHORT, "ub": GL_UNSIGNED_BYTE}),
        "glTexCoordPointer": (GL_TEXTURE_COORD_ARRAY, {"d": GL_DOUBLE, "f": GL_FLOAT,
                                                       "i": GL_INT, "b": GL_BYTE,
                                                       "s": GL_SHORT}),
    }
    for base, (array, types) in table.items():
        for suffix, gl_type in types.items():
            g[base + suffix] = _pointer_helper(array, gl_type, base + suffix)


def glEnableClientState(cap):
    _s.enable_client_state(cap, True)


def glDisableClientState(cap):
    _s.enable_client_state(cap, False)


def glDrawArrays(mode, first, count):
    _s.draw_arrays(mode, first, count)


def glMultiDrawArrays(mode, first, count, drawcount):
    _s.multi_draw_arrays(mode, list(first)[:drawcount], list(count)[:drawcount])


def glDrawElements(mode, count, type, indices):
    _s.draw_elements(mode, count, type, indices)
    return _element_return(type, indices)


def _element_return(type, indices):
    """What PyOpenGL's glDrawElements hands back: the index array, or for an
    offset into the element array buffer a ctypes.c_void_p (None for None)."""
    import ctypes
    if indices is None:
        return None
    if isinstance(indices, (int, ctypes.c_void_p)):
        return ctypes.c_void_p(int(indices.value or 0) if isinstance(indices, ctypes.c_void_p)
                               else int(indices) or None)
    if type in _DTYPES and not isinstance(indices, (bytes, bytearray, memoryview)):
        import numpy as np
        return np.ascontiguousarray(indices, _DTYPES[type])  # as PyOpenGL returns it
    return None


def _elements_helper(gl_type, name):
    import numpy as np

    def helper(mode, indices):
        data = np.asarray(indices, dtype=_DTYPES[gl_type]).reshape(-1)
        _s.draw_elements(mode, len(data), gl_type, data)
    return _alias(helper, name)


def glArrayElement(i):
    _s.array_element(i)


def glInterleavedArrays(format, stride, pointer):
    _s.interleaved_arrays(format, stride, pointer)


def glPushClientAttrib(mask):
    _s.push_client_attrib(mask)


def glPopClientAttrib():
    _s.pop_client_attrib()


def _dtypes():
    from .arrays import DTYPES
    return DTYPES


_DTYPES = _dtypes()
_register_pointer_helpers()
glDrawElementsub = _elements_helper(GL_UNSIGNED_BYTE, "glDrawElementsub")
glDrawElementsus = _elements_helper(GL_UNSIGNED_SHORT, "glDrawElementsus")
glDrawElementsui = _elements_helper(GL_UNSIGNED_INT, "glDrawElementsui")


# -- display lists -----------------------------------------------------------
def glNewList(list, mode):
    if _s.new_list(list, mode):
        _rebind()  # from now on the gl calls are recorded


def glEndList():
    if _s.end_list():
        _rebind()


def _list_ran():
    """After a glCallList that ran the list's commands (not one prebuilt
    object drawn): a list may open or close a glBegin; then checked even
    with no error recorded (a glBegin the list left open makes PyOpenGL's own
    glGetError an error, see _check)."""
    _rebind()
    _mark_pending()


def glCallList(list):
    if not _s.call_list(list):  # (True: one prebuilt object drawn, see DisplayLists.call)
        _list_ran()


def glCallLists(*args):
    """glCallLists(lists) as PyOpenGL takes it (a sequence, or bytes), or the
    C form glCallLists(n, type, lists)."""
    import numpy as np
    if len(args) == 1:
        lists = args[0]
        names = np.frombuffer(lists, np.uint8) if isinstance(lists, (bytes, bytearray)) \
            else np.asarray(lists, np.int64).reshape(-1)
    elif len(args) == 3:
        n, type_, lists = args
        names = _call_lists_names(n, type_, lists)
        if names is None:
            return
    else:
        raise TypeError("glCallLists(lists) or glCallLists(n, type, lists)")
    _s.call_lists([int(v) for v in names])
    _rebind()


def _call_lists_names(n, type_, lists):
    import numpy as np
    if n < 0:
        return _s.error(GL_INVALID_VALUE)
    raw = np.frombuffer(lists, np.uint8) if isinstance(lists, (bytes, bytearray)) else None
    if type_ in _DTYPES and type_ != GL_DOUBLE:
        data = raw.view(_DTYPES[type_]) if raw is not None else np.asarray(lists, _DTYPES[type_])
        return data.reshape(-1)[:n].astype(np.int64)
    widths = {int(GL_2_BYTES): 2, int(GL_3_BYTES): 3, int(GL_4_BYTES): 4}
    if type_ in widths:
        w = widths[int(type_)]
        b = raw if raw is not None else np.asarray(lists, np.uint8).reshape(-1)
        b = b[: n * w].reshape(n, w).astype(np.int64)
        return sum(b[:, k] << (8 * (w - 1 - k)) for k in range(w))
    return _s.error(GL_INVALID_ENUM)


def glGenLists(range):
    return _s.gen_lists(range)


def glDeleteLists(list, range):
    _s.delete_lists(list, range)


def glIsList(list):
    return _s.is_list(list)


def glListBase(base):
    _s.list_base(base)


# -- enables ---------------------------------------------------------------
def glEnable(cap):
    _s.set_capability(cap, True)


def glDisable(cap):
    _s.set_capability(cap, False)


def glIsEnabled(cap):
    return _s.is_enabled(cap)


# -- raster and framebuffer state -------------------------------------------
def glViewport(x, y, width, height):
    _s.set_viewport(x, y, width, height)


def glDepthRange(near_val, far_val):
    _s.set_depth_range(near_val, far_val)


def glClearColor(red, green, blue, alpha):
    _s.set_clear_color(red, green, blue, alpha)


def glClearDepth(depth):
    _s.set_clear_depth(depth)


def glClear(mask):
    _s.clear(int(mask))


def glDepthFunc(func):
    _s.set_depth_func(func)


def glDepthMask(flag):
    _s.set_depth_mask(flag)


def glBlendFunc(sfactor, dfactor):
    _s.set_blend_func(sfactor, dfactor)


def glCullFace(mode):
    _s.set_cull_face(mode)


def glFrontFace(mode):
    _s.set_front_face(mode)


def glPointSize(size):
    _s.set_point_size(float(size))


def glLineWidth(width):
    _s.set_line_width(float(width))


def glPolygonMode(face, mode):
    _s.set_polygon_mode(face, mode)


def glColorMask(red, green, blue, alpha):
    _s.set_color_mask(red, green, blue, alpha)


def glFinish():
    _s.finish()


def glFlush():
    _s.flush()


glClearDepthf = _alias(glClearDepth, "glClearDepthf")
glDepthRangef = _alias(glDepthRange, "glDepthRangef")


# -- hints, the stencil clear value, color index: state only glGet reads ---------
def glHint(target, mode):
    _s.set_held("hint", target, mode)


def glClearStencil(s):
    _s.set_held("clear_stencil", s)


def glClearIndex(c):
    _s.set_held("clear_index", c)


def glIndexMask(mask):
    _s.set_held("index_mask", mask)


def glIndexf(c):
    """The current color index: kept for glGet (an RGBA frame ignores it, as Mesa's does)."""
    _s.set_held("index", c)


def glIndexfv(c):
    _s.set_held("index", *_flat(c, 1))


for _t in ("d", "i", "s", "ub"):
    globals()["glIndex" + _t] = _alias(glIndexf, "glIndex" + _t)
    globals()["glIndex" + _t + "v"] = _alias(glIndexfv, "glIndex" + _t + "v")
del _t


# -- glRect ------------------------------------------------------------------------
from .dlist import ListRecorder as _ListRecorder  # noqa: E402
from .state import InsideBeginEnd as _InsideBeginEnd  # noqa: E402
from .state import ATTRIBUTE_COMMANDS as _ATTRIBUTE_COMMANDS  # noqa: E402


def glRectf(x1, y1, x2, y2):
    """GL 2.1 section 2.10: the four corners as one polygon.  Mesa draws them
    as a GL_QUADS (vbo_exec_api.c), which fills the same pixels; so does this."""
    if isinstance(_s, _InsideBeginEnd):
        return _s.rect()  # refused there: GL_INVALID_OPERATION
    if isinstance(_s, _ListRecorder) and _s.chunk.open is not None:
        return _s._compile_error(GL_INVALID_OPERATION)  # Mesa's list reports it when run
    _begin(GL_QUADS)
    _emit(_rec(0.0, x1, y1, 0.0, 1.0))
    _emit(_rec(0.0, x2, y1, 0.0, 1.0))
    _emit(_rec(0.0, x2, y2, 0.0, 1.0))
    _emit(_rec(0.0, x1, y2, 0.0, 1.0))
    _end()


def glRectfv(v1, v2):
    try:
        x1, y1 = v1
        x2, y2 = v2
    except (TypeError, ValueError):
        (x1, y1), (x2, y2) = _flat(v1, 2), _flat(v2, 2)
    glRectf(x1, y1, x2, y2)


for _t in ("d", "i", "s"):
    globals()["glRect" + _t] = _alias(glRectf, "glRect" + _t)
    globals()["glRect" + _t + "v"] = _alias(glRectfv, "glRect" + _t + "v")
del _t


# -- reading back ------------------------------------------------------------
def glReadPixels(x, y, width, height, format, type, array=None, outputType=bytes):
    """Pixels from the frame, bottom row first, packed tightly (PyOpenGL's
    default transfer mode).  GL_UNSIGNED_BYTE gives bytes (an array when
    ``outputType`` is not bytes); GL_FLOAT a numpy array shaped
    (width, height[, components]), as PyOpenGL shapes it."""
    pixels = _s.read_pixels(x, y, width, height, format, type)
    if pixels is None or (pixels.dtype.kind == "u" and outputType is bytes):
        return None if pixels is None else pixels.tobytes()
    n = pixels.shape[-1]
    return pixels.reshape((width, height, n) if n > 1 else (width, height))


# -- queries -----------------------------------------------------------------
_CTYPE_OF = {"f4": _ctypes.c_float, "f8": _ctypes.c_double, "i4": _ctypes.c_int,
             "u4": _ctypes.c_uint, "u1": _ctypes.c_ubyte, "i2": _ctypes.c_short,
             "u2": _ctypes.c_ushort}


def _fill(params, value, name="params"):
    """PyOpenGL's optional output array (converters.Output.orInput): a ctypes
    array, or a numpy array of the value's dtype, is filled and handed back
    itself; another numpy array is converted first (the copy is filled and
    returned, the given one left alone) unless the copy would be smaller,
    PyOpenGL's TypeError; a list becomes a ctypes array.  A one-value result
    comes back as its element, as PyOpenGL's returns it."""
    if params is None or value is None:
        return value
    import numpy as np
    dtype = np.asarray(value).dtype
    if isinstance(params, _ctypes.Array) or (isinstance(params, np.ndarray)
                                             and params.dtype == dtype):
        out = params
    elif isinstance(params, np.ndarray):
        out = np.array(params, dtype)
        if out.nbytes < params.nbytes:
            raise TypeError(f"{name}: pass-in output array was coerced to a smaller buffer "
                            f"({out.nbytes} < {params.nbytes} bytes), so the GL result cannot "
                            f"be written back into your array. Pass a correctly-typed array, "
                            f"or None to have one allocated.")
    else:
        flat = np.ravel(np.asarray(params, dtype))
        out = (_CTYPE_OF[dtype.str[1:]] * len(flat))(*flat.tolist())
    np.asarray(out).reshape(-1)[: np.size(value)] = np.ravel(value)[: np.asarray(out).size]
    return out[0] if np.size(value) == 1 else out


def _get(pname, params, target):
    return _fill(params, _s.get(pname, target), "data")


def glGetBooleanv(pname, params=None):
    return _get(pname, params, "b")


def glGetIntegerv(pname, params=None):
    return _get(pname, params, "i")


def glGetFloatv(pname, params=None):
    return _get(pname, params, "f")


def glGetDoublev(pname, params=None):
    return _get(pname, params, "d")


def glGetError():
    return _s.get_error()


def glGetString(name):
    """GL_VERSION reports the emulated 2.1 and the core context beneath."""
    from . import __version__
    return _s.get_string(name, __version__)


# -- the checks ------------------------------------------------------------------
# The vertex attribute calls never fail (and are the hot path): unchecked.
# Everything else is checked after the call; list calls always, since a list
# may leave a glBegin open behind PyOpenGL's back.
import re as _re  # noqa: E402
import types as _types  # noqa: E402

_UNCHECKED = _re.compile(r"gl(Vertex[234]|Normal3|Color[34]|TexCoord[1-4]|MultiTexCoord[1-4]|FogCoord"
                         r"|SecondaryColor3)"
                         r"[a-z]*$|glEdgeFlagv?$"
                         r"|glBegin$|glEnd$|glGetError$")
_ALWAYS_CHECKED = ("glCallLists", "glEndList")  # (glCallList: see there)


# The C parameter types of the checked functions (codes as for _scalar_args),
# those of PyOpenGL's raw functions (OpenGL.raw.GL.VERSION.*, argtypes; GLsizei,
# a c_uint there, written z): tests/test_pyopengl_surface.py compares them.
_SIGNATURES_BY_CODE = {code: names.split() for code, names in {
    "B": "glDepthMask glIndexub",
    "I": "glCallList glClear glClientActiveTexture glCullFace glDepthFunc glDisable "
         "glDisableClientState glEnable "
         "glEnableClientState glFrontFace glGetString glIndexMask glIsEnabled glIsList "
         "glListBase glMatrixMode glPushAttrib glPushClientAttrib glShadeModel",
    "d": "glClearDepth glIndexd",
    "f": "glClearIndex glIndexf glLineWidth glPointSize",
    "h": "glIndexs",
    "i": "glArrayElement glClearStencil glIndexi",
    "z": "glGenLists",
    "I*": "glGetBooleanv glGetDoublev glGetFloatv glGetIntegerv glGetPointerv glLightModelfv "
          "glLightModeliv",
    "z*": "glEdgeFlagPointer",
    "II": "glBlendFunc glColorMaterial glHint glNewList glPolygonMode",
    "If": "glLightModelf glPixelStoref",
    "Ii": "glLightModeli glPixelStorei",
    "Iz": "glDeleteLists",
    "dd": "glDepthRange glRasterPos2d glWindowPos2d",
    "ff": "glRasterPos2f glWindowPos2f",
    "hh": "glRasterPos2s glWindowPos2s",
    "ii": "glRasterPos2i glWindowPos2i",
    "II*": "glGetLightfv glGetLightiv glGetMaterialfv glGetMaterialiv glLightfv glLightiv "
           "glMaterialfv glMaterialiv",
    "IIf": "glLightf glMaterialf",
    "IIi": "glLighti glMateriali",
    "Iiz": "glDrawArrays",
    "Iz*": "glIndexPointer glInterleavedArrays glNormalPointer",
    "ddd": "glRasterPos3d glScaled glTranslated glWindowPos3d",
    "fff": "glRasterPos3f glScalef glTranslatef glWindowPos3f",
    "hhh": "glRasterPos3s glWindowPos3s",
    "iii": "glRasterPos3i glWindowPos3i",
    "BBBB": "glColorMask",
    "I**z": "glMultiDrawArrays",
    "IzI*": "glDrawElements",
    "dddd": "glRasterPos4d glRectd glRotated",
    "ffff": "glClearColor glRasterPos4f glRectf glRotatef",
    "hhhh": "glRasterPos4s glRects",
    "iIz*": "glColorPointer glTexCoordPointer glVertexPointer",
    "iiii": "glRasterPos4i glRecti",
    "iizz": "glViewport",
    "dddddd": "glFrustum glOrtho",
    "iizzII*": "glReadPixels",
    "zzffff*": "glBitmap",
}.items()}
_SIGNATURES = {name: code for code, names in _SIGNATURES_BY_CODE.items() for name in names}
del _SIGNATURES_BY_CODE


_NAME = "_checked_function_"  # the generated function's name in its source
_METHOD = "_state_method_"  # the State method a direct wrapper calls, in its source
_TAIL = "_tail_function_"  # the function it calls where that method returns false
_TEMPLATES = {}  # source with _NAME for the name -> its code object


def _renamed(code, name, method=None):
    """``code`` (of a source naming the function _NAME) with ``name`` in
    _NAME's place wherever a name is kept (the function's, its closure
    cell's), from the file ``<checked name>``; ``method`` (a name, or the
    (name, tail) _direct gives) in _METHOD's and _TAIL's."""
    swap = lambda names: tuple(name if n == _NAME else n for n in names)  # noqa: E731
    consts = tuple(_renamed(c, name, method) if isinstance(c, _types.CodeType) else c
                   for c in code.co_consts)
    method, tail = method[:2] if isinstance(method, tuple) else (method, None)
    attrs = code.co_names if method is None else \
        tuple(method if n == _METHOD else tail if n == _TAIL else n for n in code.co_names)
    return code.replace(co_consts=consts, co_names=swap(attrs),
                        co_varnames=swap(code.co_varnames),
                        co_cellvars=swap(code.co_cellvars),
                        co_freevars=swap(code.co_freevars),
                        co_name=name if code.co_name == _NAME else code.co_name,
                        co_qualname=code.co_qualname.replace(_NAME, name),
                        co_filename=f"<checked {name}>")


# The bodies that are one call of the current state's method with the
# parameters as they are (glTranslatef's ``_s.translate_f32(x, y, z)``), or
# that and a call of a module function where it returns false (glCallList's
# ``if not _s.call_list(list): _list_ran()``, glMaterialfv's
# ``if not _s.material_color(...): _material_vector(...)``, the parameters
# again), by count of parameters: their
# checked wrappers do that themselves, one Python call fewer (matrix calls
# and list calls are frequent).
_DIRECT_SHAPES = {}


def _direct(func):
    """The method ``func``'s body calls as ``_s.NAME(its parameters)`` and
    does nothing else (no docstring, no defaults): NAME; or (NAME, TAIL, passed)
    where the body is ``if not _s.NAME(its parameters): TAIL()`` (passed
    False) or ``TAIL(its parameters)`` (True); or None."""
    code = func.__code__
    n = code.co_argcount
    if n > 6 or func.__globals__ is not globals() or func.__closure__ or func.__defaults__ \
            or code.co_flags & 0x0C or code.co_kwonlyargcount or len(code.co_names) not in (2, 3) \
            or code.co_names[0] != "_s" or code.co_consts != (None,):
        return None
    tail = len(code.co_names) == 3
    for passed in (False, True) if tail else (None,):
        shape = _DIRECT_SHAPES.get((n, passed))
        if shape is None:
            params = ", ".join(f"a{i}" for i in range(n))
            body = (f"    _s.m({params})\n" if passed is None else
                    f"    if not _s.m({params}):\n        _t({params if passed else ''})\n")
            scope = {}
            exec(_CODE.compile(f"def f({params}):\n{body}", "<direct>"), {}, scope)  # noqa: S102
            shape = _DIRECT_SHAPES[n, passed] = scope["f"].__code__.co_code
        if code.co_code == shape:
            return (*code.co_names[1:], passed) if tail else code.co_names[1]
    return None


def _checked(func, always, codes="", check=True, method=None):
    """``func`` with PyOpenGL's check after it, under the same signature, its
    scalar arguments (``codes``, see :data:`_SIGNATURES`) converted first as
    ctypes converts them: the function gets what Mesa's C function gets.
    ``method``: what ``func`` does is ``_s.method(its parameters)``, or with
    (method, tail, passed) ``if not _s.method(its parameters): tail()`` (or
    ``tail(its parameters)``, see _direct),
    which the wrapper then does itself (returning None, as ``func`` does).

    Generated with the parameters spelled out, because packing ``*args``
    costs about as much as glTranslatef itself.
    """
    import functools
    import inspect

    params = list(inspect.signature(func).parameters.values())
    convert = ""
    if all(p.kind == p.POSITIONAL_OR_KEYWORD for p in params):
        signature = ", ".join(p.name if p.default is p.empty else f"{p.name}=_d[{i}]"
                              for i, p in enumerate(params))
        args = "".join(f"{p.name}, " for p in params)
        call, packed = args, f"({args})"
        scalars = [(i, p.name, c) for i, (p, c) in enumerate(zip(params, codes)) if c != "*"]
        if scalars:
            names = "".join(f"{n}, " for _, n, _ in scalars)
            targets = "".join(f"_{i}, " for i, _, _ in scalars)
            slow = "".join(f"_scalar({n}, {c!r}, {i + 1}), " for i, n, c in scalars)
            convert = (f"        try:\n"
                       f"            {targets}= _unpack(_pack({names}))\n"
                       f"        except _BAD:\n"
                       f"            {targets}= {slow}\n")
            if all(c == "I" for _, _, c in scalars):
                # (GLenum, GLuint: a Python int in range is what ctypes
                # passes, no struct round trip; the rest go through it)
                # (all of them in range: their bitwise or is, as none is negative)
                in_range = "not (" + " | ".join(n for _, n, _ in scalars) + ") >> 32"
                fast = "".join(f"{n}.__class__ is int and " for _, n, _ in scalars) + in_range
                # GL constants (GLenum, an int subclass) pass as their plain
                # ints, the struct's: +x is int(x) without a call.  (No range
                # test: a GLenum is in range, constants.GLenum checks; an int
                # | or >> is a generic call in Python 3.11, ~190 instructions.)
                enums = " and ".join(f"{n}.__class__ is _GLenum" for _, n, _ in scalars)
                plain = "".join(f"+{n}, " for _, n, _ in scalars)
                convert = (f"        if {fast}:\n"
                           f"            {targets}= {names}\n"
                           f"        elif {enums}:\n"
                           f"            {targets}= {plain}\n"
                           f"        else:\n"
                           + "".join("    " + line + "\n" for line in convert.splitlines()))
            converted = {i for i, _, _ in scalars}
            call = "".join(f"_{i}, " if i in converted else f"{p.name}, "
                           for i, p in enumerate(params))
    else:
        signature, call, packed = "*args", "*args", "args"
    name = func.__name__
    test = "" if always else "if _pending:\n            "
    checking = f"        {test}_check({_NAME}, {packed}, result)\n" if check else ""
    # (a command the state holds only as an attribute is loaded as one, then
    # called: see state.ATTRIBUTE_COMMANDS)
    bound = method is not None and (method[0] if isinstance(method, tuple) else method) \
        in _ATTRIBUTE_COMMANDS
    load = f"        _m = _s.{_METHOD}\n" if bound else ""
    target = "_m" if bound else f"_s.{_METHOD}"
    if isinstance(method, tuple):  # (if not _s.method(...): tail(...), see _direct)
        calling = (f"        result = None\n{load}"
                   f"        if not {target}({call}):\n"
                   f"            {_TAIL}({call if method[2] else ''})\n")
    else:
        calling = f"{load}        result = {'_func' if method is None else target}({call})\n"
    source = (f"def _make(_func, _d, _pack, _unpack):\n"
              f"    def {_NAME}({signature}):\n"
              f"{convert}"
              f"{calling}"
              f"{checking}"
              f"        return result\n"
              f"    return {_NAME}\n")
    # Functions of one shape share the compiled source, renamed: 210
    # compiles instead of 621, ~20 ms less CPU before a process's first frame.
    code = _TEMPLATES.get(source)
    if code is None:
        code = _TEMPLATES[source] = _CODE.compile(source, "<checked>")
    scope = {}
    # The module's globals, so that _pending and _check are read at each call.
    exec(_renamed(code, name, method), globals(), scope)  # noqa: S102
    defaults = [p.default for p in params]
    scalar_format = _Struct("".join(_FORMAT[c] for c in codes if c != "*"))
    return functools.wraps(func)(scope["_make"](func, defaults, scalar_format.pack,
                                                scalar_format.unpack))


def _install_checks():
    g = globals()
    plain = {}
    for name, value in list(g.items()):
        if not name.startswith("gl") or not callable(value) or isinstance(value, type):
            continue
        plain[name] = value
        if not _UNCHECKED.match(name):
            g[name] = _checked(value, name in _ALWAYS_CHECKED, _SIGNATURES.get(name, ""),
                               method=_direct(value))
    plain.update(glBegin=_begin, glEnd=_end)
    return _types.SimpleNamespace(**_CONSTANTS, **plain)


#: The gl functions without PyOpenGL's checks, for GLU (whose C functions
#: PyOpenGL does not check either).
_unchecked = _install_checks()
# (GLU's and GLUT's glTranslatef passes doubles, as their C code does before
# the C call converts them: without the wrapper's conversion, translate's)
_unchecked.glTranslatef = _alias(_unchecked.glTranslated, "glTranslatef")


# -- PyOpenGL's polymorphic names (OpenGL/GL/__init__.py, exceptional.py) ----------
# Plain Python, unchecked themselves, as in PyOpenGL: they call the checked
# functions (the vertex ones are never checked), and the plain aliases are
# the very same function objects, glLight is glLightfv.
def glVertex(*args):
    """glVertex(x, y[, z[, w]]) or glVertex(v): glVertex2/3/4d by the count
    (with v's values as the arguments, so a bad one is an ArgumentError, as
    in PyOpenGL)."""
    if len(args) == 1:
        args = args[0]
    n = len(args)
    if n == 3:
        x, y, z = args
        record = (0.0, x, y, z, 1.0)
    elif n == 2:
        x, y = args
        record = (0.0, x, y, 0.0, 1.0)
    elif n == 4:
        x, y, z, w = args
        record = (0.0, x, y, z, w)
    else:
        raise KeyError(n)  # PyOpenGL's lookup in its table of 2, 3 and 4
    try:
        _emit(_rec(*record))
    except _BAD:
        _emit(_rec(*(record[:1] + tuple(_reals(args)) + record[1 + n:])))


def glColor(*args):
    """glColor(r, g, b[, a]), or glColor(v) with three or four values (any
    array shape, flattened: glColor3fv or glColor4fv)."""
    n = len(args)
    if n == 1:
        v = args[0]
        if type(v) not in (tuple, list) or len(v) not in (3, 4):
            v = _flat_any(v)
        if len(v) not in (3, 4):
            raise KeyError(len(v))
        try:
            _emit(_rec(1.0, *v, 1.0) if len(v) == 3 else _rec(1.0, *v))
        except _BAD:
            values = _elements(v)
            _emit(_rec(1.0, *values, 1.0) if len(v) == 3 else _rec(1.0, *values))
    elif n == 3 or n == 4:
        try:
            _emit(_rec(1.0, *args, 1.0) if n == 3 else _rec(1.0, *args))
        except _BAD:
            values = _reals(args)
            _emit(_rec(1.0, *values, 1.0) if n == 3 else _rec(1.0, *values))
    elif n == 2:
        # PyOpenGL dispatches two numbers to a glColor2d GL does not have.
        raise AttributeError("glColor takes 3 or 4 values: GL has no glColor2d")
    else:
        raise ValueError("Don't know how to handle arguments: %s" % (args,))


def glMaterial(faces, constant, *args):
    """glMaterialfv(faces, constant, v) for one argument, else glMaterialf."""
    if len(args) == 1:
        if args[0] is None:
            raise ValueError("Null value in glMaterial: %s" % (args,))
        return glMaterialfv(faces, constant, args[0])
    return glMaterialf(faces, constant, *args)


glNormal = glNormal3d
glTexCoord = glTexCoord2d
glRotate = glRotated
glTranslate = glTranslated
glScale = glScaled
glLight = glLightfv
glGetBoolean = glGetBooleanv
glGetDouble = glGetDoublev
glGetFloat = glGetFloatv
glGetInteger = glGetIntegerv

__all__ = sorted(set(list(_CONSTANTS) + _PYTYPES + ["GLError", "GLerror", "Error"] + [
    _n for _n, _v in list(globals().items())
    if _n.startswith(("gl", "GL")) and callable(_v) and not _n.startswith("GL_")]))
from .raster import *  # noqa: E402,F401,F403  glRasterPos*, glWindowPos*, glBitmap, glPixelStore* (raster.py adds them to __all__)
from . import raster as _raster  # noqa: E402


def _export_checked(module, signatures=None, *, strict=True, plain=(), skip=()):
    """``module``'s gl functions into this namespace and ``__all__``, checked
    like the others: PyOpenGL's argtypes from _SIGNATURES (``strict``: every
    function has them), none for the ``plain`` ones (PyOpenGL's Pythonic
    forms that convert nothing), the ``skip`` ones left as they are."""
    if signatures:
        _SIGNATURES.update(signatures)
    g = globals()
    for name in module.__all__:
        if name in skip:
            continue
        codes = "" if name in plain else _SIGNATURES[name] if strict else _SIGNATURES.get(name, "")
        g[name] = _checked(getattr(module, name), False, codes)
    known = set(__all__)
    __all__.extend(n for n in module.__all__ if n not in known)


_export_checked(_raster, strict=False)


def _register_unnamed_caps():
    """glGet of GL_CLIP_PLANE6 and 7, which the query table (by name) lacks."""
    from . import queries
    from .capabilities import UNNAMED_CAPS
    queries.register({cap: ("b", lambda s, cap=cap: (s.caps[cap],)) for cap in UNNAMED_CAPS})


_register_unnamed_caps()


# -- GLSL shader and program objects (glsl.py), checked like the others ---------------
from .glsl import *  # noqa: E402,F401,F403  glCreateShader, glUniform*... (glsl.py adds them to __all__)
from . import glsl as _glsl  # noqa: E402

_GLSL_SIGNATURES = {"glCreateShader": "I", "glCompileShader": "I", "glCreateProgram": "",
                    "glAttachShader": "II", "glDetachShader": "II", "glLinkProgram": "I",
                    "glValidateProgram": "I", "glUseProgram": "I", "glDeleteShader": "I",
                    "glDeleteProgram": "I", "glIsShader": "I", "glIsProgram": "I",
                    "glBindAttribLocation": "II*"}


def _check_glsl_functions():
    from . import queries
    g = globals()
    for name in _glsl.__all__:
        g[name] = _checked(getattr(_glsl, name), False, _GLSL_SIGNATURES.get(name, ""))
    _glsl.ARB.update({name: _checked(getattr(_glsl, name), False,
                                     _GLSL_SIGNATURES.get(name[:-3], ""))
                      for name in _glsl.ARB_FUNCTIONS})
    _glsl.ARB.update(_glsl.ARB_CONSTANTS)
    _glsl.shaders.__dict__.update(_glsl.shaders_namespace())
    _glsl.shaders.__all__ = sorted(n for n in vars(_glsl.shaders) if not n.startswith("_"))
    queries.register({"GL_CURRENT_PROGRAM": ("i", lambda s: (
        s.glsl.current.name if "glsl" in vars(s) and s.glsl.current is not None else 0,))})


_check_glsl_functions()


def _register_arb_multitexture():
    """ARB_multitexture's names (OpenGL.GL.ARB.multitexture): the same
    functions, served like ARB_shader_objects' (not in the star import)."""
    g = globals()
    names = [f"glMultiTexCoord{n}{t}{v}" for n in (1, 2, 3, 4) for t in "sifd" for v in ("", "v")]
    _glsl.ARB.update({name + "ARB": _alias(g[name], name + "ARB") for name in names})
    _glsl.ARB["glClientActiveTextureARB"] = _checked(
        _alias(_unchecked.glClientActiveTexture, "glClientActiveTextureARB"), False, "I")
    from .constants import GLenum
    _glsl.ARB.update({f"GL_TEXTURE{i}_ARB": GLenum(f"GL_TEXTURE{i}_ARB", GL_TEXTURE0 + i)
                      for i in range(32)})
    _glsl.ARB.update({name + "_ARB": GLenum(name + "_ARB", g[name]) for name in (
        "GL_ACTIVE_TEXTURE", "GL_CLIENT_ACTIVE_TEXTURE", "GL_MAX_TEXTURE_UNITS")})


_register_arb_multitexture()


# -- texturing (texgl.py), checked like the others ----------------------------------------
from .texgl import *  # noqa: E402,F401,F403  glBindTexture, glTexImage2D, glTexEnvf...
from . import texgl as _texgl  # noqa: E402

# (PyOpenGL's argtypes, as _SIGNATURES; the three whose first argument may be
# the names array itself, PyOpenGL's Pythonic form, convert nothing.)
_SIGNATURES.update({
    "glGenTextures": "z*", "glDeleteTextures": "z*", "glIsTexture": "I",
    "glAreTexturesResident": "z**", "glPrioritizeTextures": "z**", "glBindTexture": "II",
    "glActiveTexture": "I", "glTexImage1D": "IiiziII*", "glTexImage2D": "IiizziII*",
    "glTexImage3D": "IiizzziII*", "glTexSubImage1D": "IiizII*", "glTexSubImage2D": "IiiizzII*",
    "glTexSubImage3D": "IiiiizzzII*", "glCopyTexImage1D": "IiIiizi",
    "glCopyTexImage2D": "IiIiizzi", "glCopyTexSubImage1D": "Iiiiiz",
    "glCopyTexSubImage2D": "Iiiiiizz", "glCopyTexSubImage3D": "Iiiiiiizz",
    "glGetTexImage": "IiII*", "glGetTexLevelParameteriv": "IiI*",
    "glGetCompressedTexImage": "Ii*",
    "glGetTexLevelParameterfv": "IiI*", "glTexParameterf": "IIf", "glTexParameteri": "IIi",
    "glTexParameterfv": "II*", "glTexParameteriv": "II*", "glGetTexParameterfv": "II*",
    "glGetTexParameteriv": "II*", "glTexEnvf": "IIf", "glTexEnvi": "IIi", "glTexEnvfv": "II*",
    "glTexEnviv": "II*", "glGetTexEnvfv": "II*", "glGetTexEnviv": "II*", "glTexGenf": "IIf",
    "glTexGeni": "IIi", "glTexGenfv": "II*", "glTexGeniv": "II*", "glGetTexGenfv": "II*",
    "glGetTexGeniv": "II*", "glGetTexGendv": "II*", "glTexGend": "IId", "glTexGendv": "II*",
})
_NAMES_FIRST = ("glDeleteTextures", "glAreTexturesResident", "glPrioritizeTextures")


_export_checked(_texgl, strict=False, plain=_NAMES_FIRST)


# -- user clip planes (clip.py), checked like the others ------------------------------------
from .clip import *  # noqa: E402,F401,F403  glClipPlane, glGetClipPlane
from . import clip as _clip  # noqa: E402

_SIGNATURES.update({"glClipPlane": "I*", "glGetClipPlane": "I*"})

_export_checked(_clip)


# -- pixel rectangles and the accumulation buffer (pixelrect.py) ---------------------------
from .pixelrect import *  # noqa: E402,F401,F403  glDrawPixels, glReadPixels, glAccum...
from . import pixelrect as _pixelrect  # noqa: E402

_SIGNATURES.update({
    "glPixelZoom": "ff", "glPixelTransferf": "If", "glPixelTransferi": "Ii",
    "glPixelMapfv": "Iz*", "glPixelMapuiv": "Iz*", "glPixelMapusv": "Iz*",
    "glGetPixelMapfv": "I*", "glGetPixelMapuiv": "I*", "glGetPixelMapusv": "I*",
    "glAccum": "If", "glClearAccum": "ffff", "glDrawPixels": "zzII*",
    "glCopyPixels": "iizzI",
})

_export_checked(_pixelrect, strict=False)


# -- fog (foggl.py): glFog checked like the others; glFogCoord is a vertex call ------------
from .foggl import *  # noqa: E402,F401,F403  glFogf, glFogCoordf, glFogCoordPointer...
from . import foggl as _foggl  # noqa: E402

_SIGNATURES.update({"glFogf": "If", "glFogi": "Ii", "glFogfv": "I*", "glFogiv": "I*",
                    "glFogCoordPointer": "Iz*"})


def _check_fog_functions():
    _export_checked(_foggl, skip=[n for n in _foggl.__all__  # (vertex calls: unchecked)
                                  if n.startswith("glFogCoord") and "Pointer" not in n])
    pointer = _foggl.EXT_NAMES["glFogCoordPointerEXT"]
    _foggl.EXT_NAMES[pointer.__name__] = _checked(pointer, False, _SIGNATURES["glFogCoordPointer"])


_check_fog_functions()


# -- evaluators (evalgl.py, evaluators.py), checked like the others ---------------------------
from .evalgl import *  # noqa: E402,F401,F403  glMap1f, glMapGrid2f, glEvalMesh2, glGetMapfv...
from . import evalgl as _evalgl  # noqa: E402

_export_checked(_evalgl, _evalgl.SIGNATURES, plain=_evalgl.PLAIN)


# -- the secondary color (secondarygl.py): vertex calls like glColor3's; the pointer checked ----
from . import secondarygl as _secondarygl  # noqa: E402

_SECONDARY_FUNCTIONS = _secondarygl.make(globals())
globals().update(_SECONDARY_FUNCTIONS)
_SIGNATURES["glSecondaryColorPointer"] = "iIz*"
glSecondaryColorPointer = _checked(_secondarygl.glSecondaryColorPointer, False, "iIz*")
__all__.extend(_secondarygl.__all__)

from .absentgl import *  # noqa: E402,F401,F403  glInitGl<NN>VERSION, glInitImagingARB
from . import absentgl as _absentgl  # noqa: E402
__all__.extend(_absentgl.__all__)


# -- lines, points and polygons (rastgl.py), checked like the others --------------------
from .rastgl import *  # noqa: E402,F401,F403  glLineStipple, glPolygonStipple, glPointParameterf...
from . import rastgl as _rastgl  # noqa: E402

_SIGNATURES.update({
    "glLineStipple": "iH", "glPolygonOffset": "ff", "glPolygonStipple": "*",
    "glGetPolygonStipple": "*", "glPointParameterf": "If", "glPointParameteri": "Ii",
    "glPointParameterfv": "I*", "glPointParameteriv": "I*",
})

_export_checked(_rastgl, strict=False)


# -- per-fragment operations (fragmentgl.py, fragment.py), checked like the others ---------
from .fragmentgl import *  # noqa: E402,F401,F403  glAlphaFunc, glScissor, glStencil*, glBlend*...
from . import fragmentgl as _fragmentgl  # noqa: E402

# (glDrawBuffers: PyOpenGL's glDrawBuffers(bufs) form converts nothing)
_export_checked(_fragmentgl, _fragmentgl.SIGNATURES, plain=("glDrawBuffers",))


# -- selection (selection.py), checked like the others ---------------------------------
from .selection import *  # noqa: E402,F401,F403  glRenderMode, glSelectBuffer, glPushName...
from . import selection as _selection  # noqa: E402

_export_checked(_selection, _selection.SIGNATURES)

from .feedback import *  # noqa: E402,F401,F403  glFeedbackBuffer, glPassThrough
from . import feedback as _feedback  # noqa: E402

_export_checked(_feedback, _feedback.SIGNATURES)


# -- buffer objects, glDrawRangeElements, glMultiDrawElements (buffergl.py) ----------------
from .buffergl import *  # noqa: E402,F401,F403  glGenBuffers, glBindBuffer, glMapBuffer...
from . import buffergl as _buffergl  # noqa: E402

_SIGNATURES.update({
    "glGenBuffers": "z*", "glDeleteBuffers": "z*", "glIsBuffer": "I", "glBindBuffer": "II",
    "glBufferData": "", "glBufferSubData": "", "glGetBufferSubData": "I***",
    "glMapBuffer": "II", "glUnmapBuffer": "I", "glGetBufferParameteriv": "II*",
    "glGetBufferPointerv": "II*", "glDrawRangeElements": "IIIzI*", "glMultiDrawElements": "I*I*z",
})


def _check_buffer_functions():
    from . import buffers, queries
    _export_checked(_buffergl)
    # The bindings (glGetIntegerv): the targets', and each array's buffer.
    entries = {pname: ("i", lambda s, t=target: (s.buffers.binding(t),))
               for pname, target in buffers.BINDINGS.items()}

    def array_binding(s, cap):
        buf = s.client.arrays[cap].buffer
        return (0 if buf is None else buf.name,)
    for pname, cap in ((GL_VERTEX_ARRAY_BUFFER_BINDING, GL_VERTEX_ARRAY),
                       (GL_NORMAL_ARRAY_BUFFER_BINDING, GL_NORMAL_ARRAY),
                       (GL_COLOR_ARRAY_BUFFER_BINDING, GL_COLOR_ARRAY),
                       (GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, GL_TEXTURE_COORD_ARRAY),
                       (GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, GL_SECONDARY_COLOR_ARRAY),
                       (GL_FOG_COORD_ARRAY_BUFFER_BINDING, GL_FOG_COORD_ARRAY),
                       (GL_INDEX_ARRAY_BUFFER_BINDING, GL_INDEX_ARRAY),
                       (GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, GL_EDGE_FLAG_ARRAY)):
        entries[pname] = ("i", lambda s, c=cap: array_binding(s, c))
    queries.register(entries)


_check_buffer_functions()


# -- occlusion queries (queryobj.py), checked like the others ---------------------------
from .queryobj import *  # noqa: E402,F401,F403  glGenQueries, glBeginQuery, glGetQueryObjectiv...
from . import queryobj as _queryobj  # noqa: E402

_SIGNATURES.update({
    "glGenQueries": "z*", "glDeleteQueries": "z*", "glIsQuery": "I", "glBeginQuery": "II",
    "glEndQuery": "I", "glGetQueryiv": "II*", "glGetQueryObjectiv": "II*",
    "glGetQueryObjectuiv": "II*",
})

# (glDeleteQueries(ids), PyOpenGL's one-argument form, converts nothing)
_export_checked(_queryobj, plain=("glDeleteQueries",))


def _extension_names():
    """The names PyOpenGL's extension modules add to OpenGL.GL's, for the
    extensions a GL 2.1 program of the era imports (``fixedfunc run`` serves
    them in OpenGL.GL.<VENDOR>.<name>): the core functions and enums under
    their suffixed names."""
    from .constants import GLenum
    g = globals()
    tables = {
        ("EXT", "fog_coord"): ({}, {
            "GL_FOG_COORDINATE_SOURCE_EXT": "GL_FOG_COORDINATE_SOURCE",
            "GL_FOG_COORDINATE_EXT": "GL_FOG_COORDINATE",
            "GL_FRAGMENT_DEPTH_EXT": "GL_FRAGMENT_DEPTH",
            "GL_CURRENT_FOG_COORDINATE_EXT": "GL_CURRENT_FOG_COORDINATE",
            "GL_FOG_COORDINATE_ARRAY_EXT": "GL_FOG_COORDINATE_ARRAY",
            "GL_FOG_COORDINATE_ARRAY_TYPE_EXT": "GL_FOG_COORDINATE_ARRAY_TYPE",
            "GL_FOG_COORDINATE_ARRAY_STRIDE_EXT": "GL_FOG_COORDINATE_ARRAY_STRIDE",
            "GL_FOG_COORDINATE_ARRAY_POINTER_EXT": "GL_FOG_COORDINATE_ARRAY_POINTER"}),
        ("EXT", "point_parameters"): ({
            "glPointParameterfEXT": (_rastgl.glPointParameterf, "glPointParameterf"),
            "glPointParameterfvEXT": (_rastgl.glPointParameterfv, "glPointParameterfv")}, {
            "GL_POINT_SIZE_MIN_EXT": "GL_POINT_SIZE_MIN",
            "GL_POINT_SIZE_MAX_EXT": "GL_POINT_SIZE_MAX",
            "GL_POINT_FADE_THRESHOLD_SIZE_EXT": "GL_POINT_FADE_THRESHOLD_SIZE",
            "GL_DISTANCE_ATTENUATION_EXT": "GL_POINT_DISTANCE_ATTENUATION"}),
        ("ARB", "vertex_buffer_object"): ({
            name + "ARB": (getattr(_buffergl, name), name) for name in (
                "glBindBuffer", "glBufferData", "glBufferSubData", "glDeleteBuffers",
                "glGenBuffers", "glGetBufferParameteriv", "glGetBufferPointerv",
                "glGetBufferSubData", "glIsBuffer", "glMapBuffer", "glUnmapBuffer")}, {
            name + "_ARB": name for name in (
                "GL_ARRAY_BUFFER", "GL_ARRAY_BUFFER_BINDING", "GL_BUFFER_ACCESS",
                "GL_BUFFER_MAPPED", "GL_BUFFER_MAP_POINTER", "GL_BUFFER_SIZE", "GL_BUFFER_USAGE",
                "GL_COLOR_ARRAY_BUFFER_BINDING", "GL_DYNAMIC_COPY", "GL_DYNAMIC_DRAW",
                "GL_DYNAMIC_READ", "GL_EDGE_FLAG_ARRAY_BUFFER_BINDING", "GL_ELEMENT_ARRAY_BUFFER",
                "GL_ELEMENT_ARRAY_BUFFER_BINDING", "GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING",
                "GL_INDEX_ARRAY_BUFFER_BINDING", "GL_NORMAL_ARRAY_BUFFER_BINDING",
                "GL_READ_ONLY", "GL_READ_WRITE", "GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING",
                "GL_STATIC_COPY", "GL_STATIC_DRAW", "GL_STATIC_READ", "GL_STREAM_COPY",
                "GL_STREAM_DRAW", "GL_STREAM_READ", "GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING",
                "GL_VERTEX_ARRAY_BUFFER_BINDING", "GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING",
                "GL_WEIGHT_ARRAY_BUFFER_BINDING", "GL_WRITE_ONLY")}),
        ("ARB", "occlusion_query"): ({
            name + "ARB": (getattr(_queryobj, name), name) for name in (
                "glBeginQuery", "glDeleteQueries", "glEndQuery", "glGenQueries", "glGetQueryiv",
                "glGetQueryObjectiv", "glGetQueryObjectuiv", "glIsQuery")}, {
            name + "_ARB": name for name in (
                "GL_CURRENT_QUERY", "GL_QUERY_COUNTER_BITS", "GL_QUERY_RESULT",
                "GL_QUERY_RESULT_AVAILABLE", "GL_SAMPLES_PASSED")}),
        ("ARB", "draw_buffers"): ({
            "glDrawBuffersARB": (_fragmentgl.glDrawBuffers, "glDrawBuffers")}, {
            **{f"GL_DRAW_BUFFER{i}_ARB": f"GL_DRAW_BUFFER{i}" for i in range(16)},
            "GL_MAX_DRAW_BUFFERS_ARB": "GL_MAX_DRAW_BUFFERS"}),
        ("ATI", "draw_buffers"): ({
            "glDrawBuffersATI": (_fragmentgl.glDrawBuffers, "glDrawBuffers")}, {
            **{f"GL_DRAW_BUFFER{i}_ATI": f"GL_DRAW_BUFFER{i}" for i in range(16)},
            "GL_MAX_DRAW_BUFFERS_ATI": "GL_MAX_DRAW_BUFFERS"}),
        ("ARB", "texture_compression"): ({
            name + "ARB": (getattr(_texgl, name), name) for name in (
                "glCompressedTexImage1D", "glCompressedTexImage2D", "glCompressedTexImage3D",
                "glCompressedTexSubImage1D", "glCompressedTexSubImage2D",
                "glCompressedTexSubImage3D", "glGetCompressedTexImage")}, {
            name + "_ARB": name for name in (
                "GL_COMPRESSED_ALPHA", "GL_COMPRESSED_INTENSITY", "GL_COMPRESSED_LUMINANCE",
                "GL_COMPRESSED_LUMINANCE_ALPHA", "GL_COMPRESSED_RGB", "GL_COMPRESSED_RGBA",
                "GL_COMPRESSED_TEXTURE_FORMATS", "GL_NUM_COMPRESSED_TEXTURE_FORMATS",
                "GL_TEXTURE_COMPRESSED", "GL_TEXTURE_COMPRESSED_IMAGE_SIZE",
                "GL_TEXTURE_COMPRESSION_HINT")}),
        ("ARB", "robustness"): ({
            name + "ARB": (getattr(_evalgl, name + "ARB"), name) for name in (
                "glGetnMapdv", "glGetnMapfv", "glGetnMapiv")}, {}),
        ("ARB", "multisample"): ({
            "glSampleCoverageARB": (_fragmentgl.glSampleCoverage, "glSampleCoverage")}, {
            name + "_ARB": name for name in (
                "GL_MULTISAMPLE", "GL_SAMPLE_ALPHA_TO_COVERAGE", "GL_SAMPLE_ALPHA_TO_ONE",
                "GL_SAMPLE_COVERAGE", "GL_MULTISAMPLE_BIT", "GL_SAMPLE_BUFFERS", "GL_SAMPLES",
                "GL_SAMPLE_COVERAGE_VALUE", "GL_SAMPLE_COVERAGE_INVERT")}),
    }
    names = {}
    for key, (functions, enums) in tables.items():
        names[key] = {name: _checked(_alias(func, name), False, _SIGNATURES.get(core, ""))
                      for name, (func, core) in functions.items()}
        names[key].update({name: GLenum(name, g[core]) for name, core in enums.items()})
    # (PyOpenGL's availability checks: Mesa has both extensions)
    names[("ARB", "vertex_buffer_object")]["glInitVertexBufferObjectARB"] = _available
    names[("ARB", "occlusion_query")]["glInitOcclusionQueryARB"] = _available
    names[("ARB", "draw_buffers")]["glInitDrawBuffersARB"] = _available
    names[("ARB", "texture_compression")]["glInitTextureCompressionARB"] = _available
    names[("ATI", "draw_buffers")]["glInitDrawBuffersATI"] = _available
    return names


def _available():
    """glInit<Extension>ARB(): whether the extension is there (it is)."""
    return True


#: (vendor, extension) -> the names its PyOpenGL module adds (run.py serves them).
_EXTENSION_NAMES = _extension_names()


def _secondary_color_names():
    """OpenGL.GL.EXT.secondary_color's: the vertex calls unchecked (as the
    core ones), the pointer checked, the enums under their EXT names."""
    from .constants import GLenum
    names = _secondarygl.ext_names(_SECONDARY_FUNCTIONS)
    names["glSecondaryColorPointerEXT"] = _checked(
        _alias(_secondarygl.glSecondaryColorPointer, "glSecondaryColorPointerEXT"), False,
        _SIGNATURES["glSecondaryColorPointer"])
    for core in ("GL_COLOR_SUM", "GL_CURRENT_SECONDARY_COLOR", "GL_SECONDARY_COLOR_ARRAY",
                 "GL_SECONDARY_COLOR_ARRAY_POINTER", "GL_SECONDARY_COLOR_ARRAY_SIZE",
                 "GL_SECONDARY_COLOR_ARRAY_STRIDE", "GL_SECONDARY_COLOR_ARRAY_TYPE"):
        names[core + "_EXT"] = GLenum(core + "_EXT", globals()[core])
    return names


_EXTENSION_NAMES[("EXT", "secondary_color")] = _secondary_color_names()


def __getattr__(name):
    """``from fixedfunc.gl import shaders``: PyOpenGL's OpenGL.GL.shaders
    (a module attribute, not part of the star import)."""
    if name == "shaders":
        return _glsl.shaders
    if name in _glsl.ARB:  # ARB_shader_objects (OpenGL.GL.ARB.shader_objects' names)
        return _glsl.ARB[name]
    raise AttributeError(f"module 'fixedfunc.gl' has no attribute {name!r}")


_CODE.save()  # (after the last function generated at import)
