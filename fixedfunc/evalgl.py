"""The evaluator gl functions (GL 2.1 section 5.1), with PyOpenGL's names and forms.

PyOpenGL's glMap1f(target, u1, u2, points) and glMap2f(target, u1, u2, v1,
v2, points) take the control points as an array and derive the orders and
strides from its shape (OpenGL/GL/exceptional.py: a curve's (order, stride),
a surface's (uorder, vorder, vstride) with ustride = vstride * vorder); the
C forms with explicit strides are not theirs.  glGetMap{f,d,i}v(target,
query, v) are PyOpenGL's plain wrappers: they fill ``v`` and return None.
The commands reach the state through the dispatch target, so display lists
compile them and glBegin/glEnd allows only glEvalCoord and glEvalPoint
(evaluators.py).  fixedfunc.gl re-exports these names.
"""
import ctypes

import numpy as np
from .errors import GL_INVALID_OPERATION

__all__ = []


def _export(func):
    __all__.append(func.__name__)
    return func


def _points(points, dtype):
    """PyOpenGL's arrayType.asArray: the numbers as one C array of ``dtype``."""
    if isinstance(points, ctypes.Array):
        arr = np.ctypeslib.as_array(points)
    else:
        arr = np.asarray(points)
    return np.ascontiguousarray(arr, dtype)


def _map1(target, u1, u2, points, dtype):
    arr = _points(points, dtype)
    dims = arr.shape
    order, stride = dims[0], dims[1]  # (PyOpenGL: an IndexError for a flat array)
    _gl._s.map1(int(target), u1, u2, int(stride), int(order), arr.ravel())


def _map2(target, u1, u2, v1, v2, points, dtype):
    arr = _points(points, dtype)
    uorder, vorder, vstride = arr.shape  # (PyOpenGL: a ValueError for another rank)
    _gl._s.map2(int(target), u1, u2, int(vstride * vorder), int(uorder), v1, v2,
                int(vstride), int(vorder), arr.ravel())


@_export
def glMap1f(target, u1, u2, points):
    _map1(target, u1, u2, points, np.float32)


@_export
def glMap1d(target, u1, u2, points):
    _map1(target, u1, u2, points, np.float64)


@_export
def glMap2f(target, u1, u2, v1, v2, points):
    _map2(target, u1, u2, v1, v2, points, np.float32)


@_export
def glMap2d(target, u1, u2, v1, v2, points):
    _map2(target, u1, u2, v1, v2, points, np.float64)


@_export
def glMapGrid1f(un, u1, u2):
    _gl._s.map_grid1(un, u1, u2)


@_export
def glMapGrid2f(un, u1, u2, vn, v1, v2):
    _gl._s.map_grid2(un, u1, u2, vn, v1, v2)


@_export
def glEvalCoord1f(u):
    _gl._s.eval_coord1(u)


@_export
def glEvalCoord2f(u, v):
    _gl._s.eval_coord2(u, v)


@_export
def glEvalCoord1fv(u):
    value, = _gl._flat(u, 1)
    _gl._s.eval_coord1(float(np.float32(value)))


@_export
def glEvalCoord2fv(u):
    a, b = _gl._flat(u, 2)
    _gl._s.eval_coord2(float(np.float32(a)), float(np.float32(b)))


@_export
def glEvalPoint1(i):
    _gl._s.eval_point1(i)


@_export
def glEvalPoint2(i, j):
    _gl._s.eval_point2(i, j)


@_export
def glEvalMesh1(mode, i1, i2):
    _gl._s.eval_mesh1(int(mode), i1, i2)


@_export
def glEvalMesh2(mode, i1, i2, j1, j2):
    _gl._s.eval_mesh2(int(mode), i1, i2, j1, j2)


def _get_map(target, query, v, dtype):
    """Mesa's glGetMap*v into ``v`` (a numpy or ctypes array; what does not
    fit is not written).  Queries run at once, also while compiling a list."""
    state = _gl._ctx.state
    if state.asm.mode is not None:
        state.error(GL_INVALID_OPERATION)  # (inside glBegin/glEnd)
        return None
    values = state.get_map(int(target), int(query))
    if values is None:
        return None
    if dtype is np.int32:
        # lroundf for the coefficients and the domain; orders as they are.
        out = np.array([int(np.sign(x) * np.floor(abs(x) + 0.5)) for x in values], np.int64)
        out = out.astype(np.int32)
    else:
        out = np.array(values, dtype)
    if isinstance(v, np.ndarray):
        flat = v.reshape(-1)
        n = min(flat.size, out.size)
        flat[:n] = out[:n]
    elif isinstance(v, ctypes.Array):
        n = min(len(v), out.size)
        for i in range(n):
            v[i] = out[i].item()
    return None


@_export
def glGetMapfv(target, query, v):
    return _get_map(target, query, v, np.float32)


@_export
def glGetMapdv(target, query, v):
    return _get_map(target, query, v, np.float64)


@_export
def glGetMapiv(target, query, v):
    return _get_map(target, query, v, np.int32)


def _get_n_map(target, query, buf_size, v, dtype, allocate):
    """ARB_robustness's glGetnMap*v as Mesa's _mesa_GetnMap*vARB: glGetMap's
    errors first, then GL_INVALID_OPERATION (nothing written) where the
    answer needs more than ``buf_size`` bytes.  ``allocate``: PyOpenGL's
    OpenGL.GL.ARB.robustness form, whose ``v`` may be None (an array of
    bufSize // 8 doubles, or of bufSize floats or ints, zeroed), is
    converted to the type (a copy) and checked to hold that many, and whose
    result is that array, or its only element."""
    state = _gl._ctx.state
    buf_size = int(np.int32(int(buf_size) & 0xFFFFFFFF)) if not isinstance(buf_size, float) \
        else int(buf_size)  # (GLsizei)
    count = buf_size // 8 if dtype is np.float64 else buf_size
    out = v
    if allocate:
        if v is None:
            out = np.zeros(count, dtype)
        else:
            out = v if isinstance(v, np.ndarray) and v.dtype == dtype else np.array(v, dtype)
            if out.nbytes < count * out.itemsize:
                raise ValueError(f"v: output array holds {out.nbytes} byte(s), but the call "
                                 f"will write {count * out.itemsize}. Pass a larger array, or "
                                 f"None to have one allocated.")
    if state.asm.mode is not None:
        state.error(GL_INVALID_OPERATION)  # (inside glBegin/glEnd)
    else:
        values = state.get_map(int(target), int(query))
        if values is not None:
            if len(values) * np.dtype(dtype).itemsize > buf_size:
                state.error(GL_INVALID_OPERATION)  # (out of bounds: bufSize)
            else:
                _get_map(target, query, out, dtype)
    if not allocate:
        return None
    return out[0] if count == 1 else out


@_export
def glGetnMapdv(target, query, bufSize, v):
    return _get_n_map(target, query, bufSize, v, np.float64, False)


@_export
def glGetnMapfv(target, query, bufSize, v):
    return _get_n_map(target, query, bufSize, v, np.float32, False)


@_export
def glGetnMapiv(target, query, bufSize, v):
    return _get_n_map(target, query, bufSize, v, np.int32, False)


def glGetnMapdvARB(target, query, bufSize, v=None):
    return _get_n_map(target, query, bufSize, v, np.float64, True)


def glGetnMapfvARB(target, query, bufSize, v=None):
    return _get_n_map(target, query, bufSize, v, np.float32, True)


def glGetnMapivARB(target, query, bufSize, v=None):
    return _get_n_map(target, query, bufSize, v, np.int32, True)


#: The names without SIGNATURES (not PyOpenGL's GL 1.x): converted here.
PLAIN = ("glGetnMapdv", "glGetnMapfv", "glGetnMapiv")


def _alias(func, name):
    code = func.__code__.replace(co_name=name)
    clone = type(func)(code, func.__globals__, name, func.__defaults__, func.__closure__)
    clone.__qualname__ = name
    return clone


# The d forms: the same calls (the scalar conversion differs: fixedfunc.gl's
# signatures; Mesa casts the doubles to GLfloat).
glMapGrid1d = _alias(glMapGrid1f, "glMapGrid1d")
glMapGrid2d = _alias(glMapGrid2f, "glMapGrid2d")
glEvalCoord1d = _alias(glEvalCoord1f, "glEvalCoord1d")
glEvalCoord2d = _alias(glEvalCoord2f, "glEvalCoord2d")
glEvalCoord1dv = _alias(glEvalCoord1fv, "glEvalCoord1dv")
glEvalCoord2dv = _alias(glEvalCoord2fv, "glEvalCoord2dv")
__all__ += ["glMapGrid1d", "glMapGrid2d", "glEvalCoord1d", "glEvalCoord2d", "glEvalCoord1dv",
            "glEvalCoord2dv"]

SIGNATURES = {
    "glMap1f": "Iff*", "glMap1d": "Idd*", "glMap2f": "Iffff*", "glMap2d": "Idddd*",
    "glMapGrid1f": "iff", "glMapGrid1d": "idd", "glMapGrid2f": "iffiff", "glMapGrid2d": "iddidd",
    "glEvalCoord1f": "f", "glEvalCoord1d": "d", "glEvalCoord2f": "ff", "glEvalCoord2d": "dd",
    "glEvalCoord1fv": "*", "glEvalCoord1dv": "*", "glEvalCoord2fv": "*", "glEvalCoord2dv": "*",
    "glEvalPoint1": "i", "glEvalPoint2": "ii", "glEvalMesh1": "Iii", "glEvalMesh2": "Iiiii",
    "glGetMapfv": "II*", "glGetMapdv": "II*", "glGetMapiv": "II*",
}

from . import gl as _gl  # noqa: E402  (at the bottom: gl re-exports this module)
