"""The rasterization gl functions (GL 2.1 sections 3.3-3.5) with PyOpenGL's
names and signatures: glLineStipple, glPolygonStipple, glGetPolygonStipple,
glPolygonOffset, glPointParameter{f,i}[v].

Thin: arguments converted as PyOpenGL converts them, then one call into
the state through the dispatch target (``State.rasterization``, see
rasterization.py), so display lists compile them (the stipple unpacked at
compile time, GL 2.1 section 5.4); glGetPolygonStipple runs at once.
fixedfunc.gl re-exports these names, checked like its own.
"""
import ctypes

import numpy as np

from .errors import GL_INVALID_OPERATION

__all__ = []


def _export(func):
    __all__.append(func.__name__)
    return func


def _floats(params):
    if isinstance(params, (int, float, np.number)):
        return (float(params),)
    if isinstance(params, ctypes.Array):
        return tuple(float(v) for v in params)
    return tuple(float(v) for v in np.ravel(np.asarray(params, np.float64)))


@_export
def glLineStipple(factor, pattern):
    _gl._s.rasterization("line_stipple", int(factor), int(pattern))


@_export
def glPolygonOffset(factor, units):
    _gl._s.rasterization("polygon_offset", float(factor), float(units))


def _stipple_bytes(store):
    """The bytes Mesa's _mesa_unpack_polygon_stipple reads under the unpack
    ``store`` (unpack_bitmap's rows, skips and alignment)."""
    _, _, row_length, _, skip_pixels, skip_rows, _, alignment = store
    stride = alignment * -(-(row_length or 32) // (8 * alignment))
    return (skip_rows + 31) * stride + skip_pixels // 8 + (skip_pixels % 8 + 39) // 8


def _sized(data):
    """How many bytes ``data`` holds (unpack_bitmap's reading), None for a pointer."""
    if isinstance(data, (bytes, bytearray, memoryview)):
        return len(data)
    if isinstance(data, ctypes.Array):
        return ctypes.sizeof(data)
    if hasattr(data, "contents") or isinstance(data, (int, ctypes.c_void_p)):
        return None
    return int(np.asarray(data).size)


@_export
def glPolygonStipple(mask):
    """The 32x32 pattern, unpacked now with the GL_UNPACK_* state (also
    when compiling a list), as Mesa's _mesa_unpack_polygon_stipple.  A
    pattern shorter than the store makes Mesa read is a ValueError, before
    anything is read or stored."""
    from .raster import unpack_bitmap
    from .constants import GL_PIXEL_UNPACK_BUFFER
    state = _gl._ctx.state
    store = state.raster.pixel_store[1]
    buf = state.buffers.bound[GL_PIXEL_UNPACK_BUFFER]
    if buf is not None and (mask is None or isinstance(mask, ctypes.c_void_p)):
        # An offset into the pixel unpack buffer: past its end or mapped,
        # GL_INVALID_OPERATION and nothing stored or compiled (Mesa's
        # _mesa_map_validate_pbo_source, at a list's compile too).
        offset = (mask.value or 0) if mask is not None else 0
        if buf.mapped or offset + _stipple_bytes(store) > len(buf.data):
            if state.asm.mode is not None:  # (refused there anyway)
                return _gl._s.rasterization("polygon_stipple", None)
            return state.error(GL_INVALID_OPERATION)
        mask = bytes(buf.data[offset:])
    need, size = _stipple_bytes(store), _sized(mask)
    if size is not None and size < need:
        raise ValueError(f"glPolygonStipple: the pattern holds {size} bytes, but 32 x 32 bits "
                         f"need {need} bytes with this unpack store")
    bits = unpack_bitmap(32, 32, mask, store, "glPolygonStipple")
    _gl._s.rasterization("polygon_stipple", bits)


@_export
def glGetPolygonStipple(mask=None):
    """The pattern packed with the GL_PACK_* state: into ``mask`` when given
    (and returned, as PyOpenGL does), else a new array of 128 bytes."""
    from .rasterization import pack_stipple
    state = _gl._ctx.state
    if state.asm.mode is not None:
        state.error(GL_INVALID_OPERATION)
        return None
    data = pack_stipple(state.polygon_stipple, state.raster.pixel_store[0])
    from .constants import GL_PIXEL_PACK_BUFFER
    buf = state.buffers.bound[GL_PIXEL_PACK_BUFFER]
    if buf is not None and mask is None:
        # PyOpenGL passes its new array's address: an offset far past the end
        state.error(GL_INVALID_OPERATION)
        return np.zeros(128, np.uint8)
    if buf is not None and isinstance(mask, (int, ctypes.c_void_p)):
        # An offset into the pixel pack buffer: past its end or mapped,
        # GL_INVALID_OPERATION (Mesa's _mesa_map_validate_pbo_dest); the bytes
        # the rows skip keep the buffer's (_mesa_pack_bitmap writes each row's
        # bytes whole, from the one its first bit is in).
        offset = (mask.value or 0) if isinstance(mask, ctypes.c_void_p) else int(mask)
        if buf.mapped or offset + len(data) > len(buf.data):
            state.error(GL_INVALID_OPERATION)
            return mask
        _, _, row_length, _, skip_pixels, skip_rows, _, alignment = state.raster.pixel_store[0]
        stride = alignment * -(-(row_length or 32) // (8 * alignment))
        written = np.zeros(len(data), bool)
        for r in range(32):
            first = (skip_rows + r) * stride * 8 + skip_pixels
            written[first // 8:(first + 31) // 8 + 1] = True
        store = buf.data[offset:offset + len(data)]
        store[written] = np.frombuffer(data, np.uint8)[written]
        return mask
    if mask is None:
        out = np.zeros(128, np.uint8)  # (PyOpenGL's output array, whatever the pack store)
        _check_room("glGetPolygonStipple: PyOpenGL's array", 128, len(data))
        out[:] = np.frombuffer(data, np.uint8)[:128]
        return out
    if isinstance(mask, int):  # an address: as GL, the room is the caller's
        ctypes.memmove(mask, data, len(data))
        return mask
    if isinstance(mask, ctypes.Array):
        _check_room("glGetPolygonStipple: the array", ctypes.sizeof(mask), len(data))
        ctypes.memmove(mask, data, len(data))
        return mask
    if isinstance(mask, (bytes, str)):
        raise TypeError("glGetPolygonStipple: cannot write the pattern into an immutable "
                        f"{type(mask).__name__}")
    out = mask if isinstance(mask, np.ndarray) else np.ascontiguousarray(mask, np.uint8)
    flat = out.reshape(-1).view(np.uint8)  # (a bytearray: its own memory)
    _check_room("glGetPolygonStipple: the array", flat.size, len(data))
    flat[:len(data)] = np.frombuffer(data, np.uint8)
    return mask if isinstance(mask, bytearray) else out


def _check_room(what, room, need):
    if room < need:
        raise ValueError(f"{what} holds {room} bytes, but the pattern needs {need} bytes "
                         f"with this pack store")


@_export
def glPointParameterf(pname, param):
    _gl._s.rasterization("point_parameter", int(pname), (float(param),))


@_export
def glPointParameteri(pname, param):
    _gl._s.rasterization("point_parameter", int(pname), (float(int(param)),))


@_export
def glPointParameterfv(pname, params):
    _gl._s.rasterization("point_parameter", int(pname), _floats(params))


@_export
def glPointParameteriv(pname, params):
    # (a list as PyOpenGL's GLint list handler takes it: a float is a TypeError)
    values = _gl._flat_any(params, "i") if type(params) in (tuple, list) else _floats(params)
    _gl._s.rasterization("point_parameter", int(pname), tuple(float(int(v)) for v in values))


from . import gl as _gl  # noqa: E402  (the current context's dispatch target)
