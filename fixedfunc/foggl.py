"""The fog gl functions (GL 2.1 sections 2.7, 2.8, 3.10), with PyOpenGL's names.

glFog* convert their parameters to GLfloat as Mesa's entry points do (fog.c:
glFogiv's color through INT_TO_FLOAT) and call the state through the dispatch
target, so that display lists compile them.  glFogCoord* are vertex
attribute calls: a record in the command stream, as glTexCoord's
(immediate.FOGCOORD).  fixedfunc.gl re-exports these names.
"""
import ctypes

import numpy as np

from .immediate import FOGCOORD, pack_record as _rec
from .constants import (
    GL_FOG_COLOR as _GL_FOG_COLOR, GL_FOG_COORD_ARRAY as _GL_FOG_COORD_ARRAY, GL_FOG_DENSITY,
    GL_FOG_COORD_SRC, GL_FOG_DISTANCE_MODE_NV, GL_FOG_END, GL_FOG_INDEX, GL_FOG_MODE, GL_FOG_START,
)

__all__ = []


def _export(func):
    __all__.append(func.__name__)
    return func


def _values(params):
    if isinstance(params, (int, float, np.number)):
        return (float(params),)
    if isinstance(params, ctypes.Array):
        return tuple(float(v) for v in params)
    return tuple(float(v) for v in np.ravel(np.asarray(params, np.float64)))


def _ints(params):
    """An integer vector as PyOpenGL's GLint array holds it: a list's
    elements converted as its list handler does (a float is a TypeError, a
    large int wraps as in C)."""
    if type(params) in (tuple, list):
        return tuple(int(v) for v in _gl._flat_any(params, "i"))
    return tuple(int(v) for v in _values(params))


def _int_color(v):
    """INT_TO_FLOAT (macros.h).
    ((2.0F * I + 1.0F) * (1.0F / 4294967294.0)): the sum in GLfloat, which
    rounds it once |I| passes 2^23 (fuzz seed 6023), the product in double."""
    f = np.float32(np.float32(2.0) * np.float32(v) + np.float32(1.0))
    return float(np.float32(float(f) * (1.0 / 4294967294.0)))


_SCALAR_PNAMES = frozenset((GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_INDEX,
                            GL_FOG_COORD_SRC, GL_FOG_DISTANCE_MODE_NV))


@_export
def glFogf(pname, param):
    _gl._s.fog_param(int(pname), (float(np.float32(param)),))


@_export
def glFogi(pname, param):
    _gl._s.fog_param(int(pname), (float(np.float32(int(param))),))


@_export
def glFogfv(pname, params):
    values = _values(params)
    if int(pname) != _GL_FOG_COLOR:
        values = values[:1]
    _gl._s.fog_param(int(pname), tuple(float(np.float32(v)) for v in values))


@_export
def glFogiv(pname, params):
    """Mesa's _mesa_Fogiv: the scalar pnames as (GLfloat) of the integer, the
    color through INT_TO_FLOAT, anything else as zeros (then refused)."""
    pname = int(pname)
    values = _ints(params)
    if pname == _GL_FOG_COLOR:
        values = tuple(_int_color(v) for v in values[:4])
    elif pname in _SCALAR_PNAMES:
        values = (float(np.float32(values[0])),)
    else:
        values = ()
    _gl._s.fog_param(pname, values)


# -- glFogCoord: a vertex attribute -------------------------------------------------
@_export
def glFogCoordf(coord):
    try:
        _gl._emit(_rec(FOGCOORD, coord, 0.0, 0.0, 1.0))
    except _gl._BAD:
        _gl._emit(_rec(FOGCOORD, *_gl._reals((coord,)), 0.0, 0.0, 1.0))


@_export
def glFogCoordfv(coord):
    try:
        c, = coord
    except (TypeError, ValueError):
        c, = _gl._flat(coord, 1)
    try:
        _gl._emit(_rec(FOGCOORD, c, 0.0, 0.0, 1.0))
    except _gl._BAD:
        _gl._emit(_rec(FOGCOORD, *_gl._elements((c,)), 0.0, 0.0, 1.0))


@_export
def glFogCoordPointer(type, stride, pointer):
    """None, as PyOpenGL's (its glFogCoordPointer is the bare C entry point,
    not one of the glVertexPointer wrappers that hand the array back)."""
    _gl._s.array_pointer(_GL_FOG_COORD_ARRAY, 1, int(type), int(stride), pointer)


def _alias(func, name):
    code = func.__code__.replace(co_name=name)
    clone = type(func)(code, func.__globals__, name, func.__defaults__, func.__closure__)
    clone.__qualname__ = name
    return clone


glFogCoordd = _alias(glFogCoordf, "glFogCoordd")
glFogCoorddv = _alias(glFogCoordfv, "glFogCoorddv")
__all__ += ["glFogCoordd", "glFogCoorddv"]
#: OpenGL.GL.EXT.fog_coord's names (not OpenGL.GL's: ``fixedfunc run`` puts
#: them in that module); fixedfunc.gl puts its check on the pointer's.
EXT_NAMES = {"glFogCoordfEXT": _alias(glFogCoordf, "glFogCoordfEXT"),
             "glFogCoordfvEXT": _alias(glFogCoordfv, "glFogCoordfvEXT"),
             "glFogCoorddEXT": _alias(glFogCoordf, "glFogCoorddEXT"),
             "glFogCoorddvEXT": _alias(glFogCoordfv, "glFogCoorddvEXT"),
             "glFogCoordPointerEXT": _alias(glFogCoordPointer, "glFogCoordPointerEXT")}

from . import gl as _gl  # noqa: E402  (at the bottom: gl re-exports this module)
