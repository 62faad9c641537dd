"""GLU's image functions: gluScaleImage and the gluBuild*Mipmap* family.

Written from SGI's libGLU 9.0 (src/libutil/mipmap.c, the one Debian's
libglu1-mesa 9.0.2 ships), so that the images and the texture levels are
libGLU's to the bit, its quirks included:

- gluScaleImage and the 1D builders widen the image to GLushort per
  component (``_fill``), box-filter it with fractional weights in float
  (``_scale_ushort``, which wraps around the image's edges) and narrow it
  back (``_empty``); 1D levels are uploaded as GL_UNSIGNED_SHORT.
- The 2D and 3D builders keep the user's type: exact halves by the
  ``halveImage*`` routines (``_halve_2d``, ``_halve_3d``; a one-pixel side
  halves along the other only), non-power-of-two bases by the typed box
  filters (``_box_typed``, which read one pixel past a row's end, and in
  the packed types one row past the image, with weights that are zero or
  almost), the packed types through their extract/shove functions.
- The base size (gluBuild*Mipmaps) is ``closestFit``'s: the nearest power
  of two of each side, halved while the proxy texture of level 1 does not
  fit (GL_PROXY_TEXTURE_*, glGetTexLevelParameteriv(GL_TEXTURE_WIDTH)).
- GL_UNPACK_SWAP_BYTES: libGLU's swap macro reads little-endian, so on x86
  only _fill (and _empty's pack swapping) really swap; the typed paths read
  the bytes as they are, and a swapped float image's 1-pixel halves convert
  the bits' integer value to float.

The arithmetic is the C code's: float32 where it stores to or computes in
GLfloat, double where it uses double, conversions to integers as x86-64's
cvtt* instructions do them (out-of-range 32-bit results are INT_MIN), sums
accumulated in the C code's order (numpy float32 operations, one step per
term).  The GL calls -- the glPixelStorei settings libGLU makes, its
glGetIntegerv reads, the glTexImage* calls with the same arguments and
data -- are made in libGLU's order, through fixedfunc.gl without PyOpenGL's
checks (libGLU's C calls are not checked either).

Memory: libGLU reads some bytes past its buffers (see above; and its 3D
slice halving walks past the image).  Here such bytes read as zero, as do
the pad bytes of the rows it uploads; C reads whatever the heap holds.
"""
import ctypes
import math
import re

import numpy as np

from . import gl as _gl
from .glu_quadrics import (GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE,
                        GLU_OUT_OF_MEMORY)
from .matrix import f32 as _f

__all__ = ["gluScaleImage", "gluBuild1DMipmaps", "gluBuild2DMipmaps", "gluBuild3DMipmaps",
           "gluBuild1DMipmapLevels", "gluBuild2DMipmapLevels", "gluBuild3DMipmapLevels"]

_c = _gl  # the GL_* constants
UBYTE, BYTE, USHORT, SHORT = (_c.GL_UNSIGNED_BYTE, _c.GL_BYTE, _c.GL_UNSIGNED_SHORT,
                              _c.GL_SHORT)
UINT, INT, FLOAT, BITMAP = _c.GL_UNSIGNED_INT, _c.GL_INT, _c.GL_FLOAT, _c.GL_BITMAP
_F32 = np.float32


# -- types and formats (legalFormat, legalType, elements_per_group, ...) --------------
_FORMATS = {int(getattr(_c, "GL_" + n)) for n in (
    "COLOR_INDEX", "STENCIL_INDEX", "DEPTH_COMPONENT", "RED", "GREEN", "BLUE", "ALPHA",
    "RGB", "RGBA", "LUMINANCE", "LUMINANCE_ALPHA", "BGR", "BGRA")}
_ELEMENT = {UBYTE: "u1", BYTE: "i1", USHORT: "<u2", SHORT: "<i2", UINT: "<u4", INT: "<i4",
            FLOAT: "<f4"}


# type: (bytes, extract fields, shove (multiplier, in double?, shift, mask) per component).
# The multipliers are the C code's: ``c * 7`` is a float product, ``c * 7.0`` a double
# one; None is ``c + 0.5`` alone (the 1-bit alphas).
_PACKED = {
    _c.GL_UNSIGNED_BYTE_3_3_2: (1, ((0xE0, 5, 7.0), (0x1C, 2, 7.0), (0x03, 0, 3.0)),
                                ((7, False, 5, 0xE0), (7, False, 2, 0x1C), (3, False, 0, 0x03))),
    _c.GL_UNSIGNED_BYTE_2_3_3_REV: (1, ((0x07, 0, 7.0), (0x38, 3, 7.0), (0xC0, 6, 3.0)),
                                    ((7, True, 0, 0x07), (7, True, 3, 0x38),
                                     (3, True, 6, 0xC0))),
    _c.GL_UNSIGNED_SHORT_5_6_5: (2, ((0xF800, 11, 31.0), (0x07E0, 5, 63.0), (0x001F, 0, 31.0)),
                                 ((31, False, 11, 0xF800), (63, False, 5, 0x07E0),
                                  (31, False, 0, 0x001F))),
    _c.GL_UNSIGNED_SHORT_5_6_5_REV: (2, ((0x001F, 0, 31.0), (0x07E0, 5, 63.0),
                                         (0xF800, 11, 31.0)),
                                     ((31, True, 0, 0x001F), (63, True, 5, 0x07E0),
                                      (31, True, 11, 0xF800))),
    _c.GL_UNSIGNED_SHORT_4_4_4_4: (2, ((0xF000, 12, 15.0), (0x0F00, 8, 15.0), (0x00F0, 4, 15.0),
                                       (0x000F, 0, 15.0)),
                                   ((15, False, 12, 0xF000), (15, False, 8, 0x0F00),
                                    (15, False, 4, 0x00F0), (15, False, 0, 0x000F))),
    _c.GL_UNSIGNED_SHORT_4_4_4_4_REV: (2, ((0x000F, 0, 15.0), (0x00F0, 4, 15.0),
                                           (0x0F00, 8, 15.0), (0xF000, 12, 15.0)),
                                       ((15, False, 0, 0x000F), (15, False, 4, 0x00F0),
                                        (15, False, 8, 0x0F00), (15, False, 12, 0xF000))),
    _c.GL_UNSIGNED_SHORT_5_5_5_1: (2, ((0xF800, 11, 31.0), (0x07C0, 6, 31.0), (0x003E, 1, 31.0),
                                       (0x0001, 0, None)),
                                   ((31, False, 11, 0xF800), (31, False, 6, 0x07C0),
                                    (31, False, 1, 0x003E), (None, False, 0, 0x0001))),
    _c.GL_UNSIGNED_SHORT_1_5_5_5_REV: (2, ((0x001F, 0, 31.0), (0x03E0, 5, 31.0),
                                           (0x7C00, 10, 31.0), (0x8000, 15, None)),
                                       ((31, False, 0, 0x001F), (31, False, 5, 0x03E0),
                                        (31, False, 10, 0x7C00), (None, False, 15, 0x8000))),
    _c.GL_UNSIGNED_INT_8_8_8_8: (4, ((0xFF000000, 24, 255.0), (0x00FF0000, 16, 255.0),
                                     (0x0000FF00, 8, 255.0), (0x000000FF, 0, 255.0)),
                                 ((255, False, 24, 0xFF000000), (255, False, 16, 0x00FF0000),
                                  (255, False, 8, 0x0000FF00), (255, False, 0, 0x000000FF))),
    _c.GL_UNSIGNED_INT_8_8_8_8_REV: (4, ((0x000000FF, 0, 255.0), (0x0000FF00, 8, 255.0),
                                         (0x00FF0000, 16, 255.0), (0xFF000000, 24, 255.0)),
                                     ((255, False, 0, 0x000000FF), (255, False, 8, 0x0000FF00),
                                      (255, False, 16, 0x00FF0000),
                                      (255, False, 24, 0xFF000000))),
    _c.GL_UNSIGNED_INT_10_10_10_2: (4, ((0xFFC00000, 22, 1023.0), (0x003FF000, 12, 1023.0),
                                        (0x00000FFC, 2, 1023.0), (0x00000003, 0, 3.0)),
                                    ((1023, False, 22, 0xFFC00000), (1023, False, 12, 0x003FF000),
                                     (1023, False, 2, 0x00000FFC), (3, False, 0, 0x00000003))),
    _c.GL_UNSIGNED_INT_2_10_10_10_REV: (4, ((0x000003FF, 0, 1023.0), (0x000FFC00, 10, 1023.0),
                                            (0x3FF00000, 20, 1023.0), (0xC0000000, 30, 3.0)),
                                        ((1023, False, 0, 0x000003FF),
                                         (1023, False, 10, 0x000FFC00),
                                         (1023, False, 20, 0x3FF00000),
                                         (3, False, 30, 0xC0000000))),
}
_PACKED_DTYPE = {1: "u1", 2: "<u2", 4: "<u4"}
_RGB_ONLY = {_c.GL_UNSIGNED_BYTE_3_3_2, _c.GL_UNSIGNED_BYTE_2_3_3_REV,
             _c.GL_UNSIGNED_SHORT_5_6_5, _c.GL_UNSIGNED_SHORT_5_6_5_REV}
_LEGAL_TYPES = set(_ELEMENT) | set(_PACKED) | {BITMAP}


def _legal_packed_format(format, type_):
    """isLegalFormatForPackedPixelType."""
    if type_ not in _PACKED:
        return True
    if type_ in _RGB_ONLY:
        return format == _c.GL_RGB
    return format in (_c.GL_RGBA, _c.GL_BGRA)


def _check_mipmap_args(format, type_):
    """checkMipmapArgs (it ignores the internal format)."""
    if format not in _FORMATS or type_ not in _LEGAL_TYPES:
        return GLU_INVALID_ENUM
    if format == _c.GL_STENCIL_INDEX:
        return GLU_INVALID_ENUM
    if not _legal_packed_format(format, type_):
        return GLU_INVALID_OPERATION
    return 0


def _groups(format, type_):
    """elements_per_group: 1 for a packed type, whatever the format."""
    if type_ in _PACKED:
        return 1
    if format in (_c.GL_RGB, _c.GL_BGR):
        return 3
    if format == _c.GL_LUMINANCE_ALPHA:
        return 2
    if format in (_c.GL_RGBA, _c.GL_BGRA):
        return 4
    return 1


def _element_size(type_):
    """bytes_per_element, as the int the C code stores it in (GL_BITMAP: 0)."""
    if type_ in _ELEMENT:
        return np.dtype(_ELEMENT[type_]).itemsize
    if type_ in _PACKED:
        return _PACKED[type_][0]
    return 0 if type_ == BITMAP else 4


def _is_index(format):
    return format in (_c.GL_COLOR_INDEX, _c.GL_STENCIL_INDEX)


def _image_size(width, height, format, type_, depth=1):
    """image_size / imageSize3D: the bytes libGLU allocates for an image."""
    if type_ == BITMAP:
        row = (width + 7) // 8
    else:
        row = int(_element_size(type_) * width)
    return row * height * depth * _groups(format, type_)


def _compute_log(value):
    """computeLog: log2 of a power of two, else -1."""
    if value <= 0 or value & (value - 1):
        return -1
    return value.bit_length() - 1


def _nearest_power(value):
    """nearestPower: libGLU's "a little strange" rounding to a power of two."""
    if value <= 0:
        return -1
    i = 1
    while True:
        if value == 1:
            return i
        if value == 3:
            return i * 4
        value >>= 1
        i *= 2


def _pad(size, alignment):
    padding = size % alignment
    return size + alignment - padding if padding else size


# -- conversions as x86-64 does them -----------------------------------------------
def _to_i32(x):
    """(int) of a float or double array: cvtt*2si, INT_MIN when out of range or NaN."""
    x = np.asarray(x, np.float64)
    bad = ~((x > -2147483649.0) & (x < 2147483648.0))
    out = np.trunc(np.where(bad, 0.0, x)).astype(np.int64)
    out[bad] = -2147483648
    return out


def _to_u32(x):
    """(unsigned) of a float or double: the 64-bit cvtt*2si, its low 32 bits."""
    x = np.asarray(x, np.float64)
    bad = ~((x > -9.3e18) & (x < 9.2e18))
    out = np.trunc(np.where(bad, 0.0, x)).astype(np.int64)
    out[bad] = -(2 ** 63)
    return out & 0xFFFFFFFF


def _store(values, type_):
    """Values (float32 or double) stored to the C type of ``type_`` (as int64/float)."""
    if type_ == FLOAT:
        return np.asarray(values).astype(np.float32)
    if type_ == UINT:
        return _to_u32(values)
    v = _to_i32(values)
    if type_ == INT:
        return v
    bits = 8 * np.dtype(_ELEMENT[type_]).itemsize
    v = v & ((1 << bits) - 1)
    if type_ in (BYTE, SHORT):
        v = np.where(v >= 1 << (bits - 1), v - (1 << bits), v)
    return v


def _c_div(a, b):
    """C's integer division (toward zero) of an int64 array by a positive int."""
    return np.where(a >= 0, a // b, -((-a) // b))


# -- memory --------------------------------------------------------------------------
class _Mem:
    """A C buffer as bytes; reads past its end give zeros (C reads what is there)."""

    def __init__(self, raw):
        self.b = raw

    def read(self, offsets, dtype):
        dtype = np.dtype(dtype)
        offsets = np.asarray(offsets, np.int64)
        size, n = dtype.itemsize, len(self.b)
        if offsets.size == 0:
            return np.zeros(offsets.shape, dtype)
        if offsets.min() >= 0 and offsets.max() + size <= n and not (offsets % size).any():
            usable = n - n % size
            return self.b[:usable].view(dtype)[offsets // size]
        idx = offsets[..., None] + np.arange(size)
        ok = (idx >= 0) & (idx < n)
        b = np.where(ok, self.b[np.clip(idx, 0, max(n - 1, 0))] if n else 0, 0).astype(np.uint8)
        return np.ascontiguousarray(b).view(dtype)[..., 0]


def _user_bytes(data, argument):
    """The caller's image as bytes, for the forms PyOpenGL's c_void_p arguments take."""
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(data, np.uint8)
    if isinstance(data, ctypes.Array) or isinstance(data, ctypes._SimpleCData):
        return np.frombuffer((ctypes.c_ubyte * ctypes.sizeof(data)).from_buffer(data), np.uint8)
    if isinstance(data, (list, tuple)):
        raise ctypes.ArgumentError(f"argument {argument}: NotImplementedError: Haven't "
                                   "implemented type-inference for lists yet")
    if data is None:
        raise ValueError(f"argument {argument}: NULL image data (libGLU would crash)")
    raise ctypes.ArgumentError(f"argument {argument}: TypeError: cannot use a "
                               f"{type(data).__name__} as image data")


def _output_bytes(data, argument):
    """gluScaleImage's dataOut as a writable uint8 array sharing its memory."""
    if isinstance(data, np.ndarray):
        if not data.flags.c_contiguous:
            data = np.ascontiguousarray(data)  # PyOpenGL passes a copy, too
        return data.reshape(-1).view(np.uint8)
    if isinstance(data, bytes):  # PyOpenGL hands C the bytes' own buffer
        buf = (ctypes.c_ubyte * len(data)).from_address(
            ctypes.cast(ctypes.c_char_p(data), ctypes.c_void_p).value or 0)
        return np.frombuffer(buf, np.uint8)
    if isinstance(data, (bytearray, memoryview, ctypes.Array, ctypes._SimpleCData)):
        if isinstance(data, (bytearray, memoryview)):
            return np.frombuffer(data, np.uint8)
        return np.frombuffer((ctypes.c_ubyte * ctypes.sizeof(data)).from_buffer(data), np.uint8)
    return _user_bytes(data, argument)


# -- pixel store ------------------------------------------------------------------------
_STORE_NAMES = ("ALIGNMENT", "ROW_LENGTH", "SKIP_ROWS", "SKIP_PIXELS", "LSB_FIRST",
                "SWAP_BYTES", "SKIP_IMAGES", "IMAGE_HEIGHT")


def _get_int(g, pname):
    value = g.glGetIntegerv(pname)
    return int(np.asarray(value).reshape(-1)[0])


def _store_modes(g, three_d=False):
    """retrieveStoreModes[3D]: {("unpack"|"pack", NAME): value}."""
    names = _STORE_NAMES if three_d else _STORE_NAMES[:6]
    psm = {}
    for side in ("UNPACK", "PACK"):
        for name in names:
            psm[side.lower(), name] = _get_int(g, getattr(_c, f"GL_{side}_{name}"))
    if not three_d:
        for side in ("unpack", "pack"):
            psm[side, "SKIP_IMAGES"] = psm[side, "IMAGE_HEIGHT"] = 0
    return psm


def _restore(g, psm, three_d=False):
    g.glPixelStorei(_c.GL_UNPACK_ALIGNMENT, psm["unpack", "ALIGNMENT"])
    g.glPixelStorei(_c.GL_UNPACK_SKIP_ROWS, psm["unpack", "SKIP_ROWS"])
    g.glPixelStorei(_c.GL_UNPACK_SKIP_PIXELS, psm["unpack", "SKIP_PIXELS"])
    g.glPixelStorei(_c.GL_UNPACK_ROW_LENGTH, psm["unpack", "ROW_LENGTH"])
    g.glPixelStorei(_c.GL_UNPACK_SWAP_BYTES, psm["unpack", "SWAP_BYTES"])
    if three_d:
        g.glPixelStorei(_c.GL_UNPACK_SKIP_IMAGES, psm["unpack", "SKIP_IMAGES"])
        g.glPixelStorei(_c.GL_UNPACK_IMAGE_HEIGHT, psm["unpack", "IMAGE_HEIGHT"])


def _layout(psm, side, width, height, format, type_):
    """(element size, group size, row size, image size, start offset, swap) of an
    image under the GL_{UN,}PACK_* modes, as fill_image/empty_image compute them."""
    comps = _groups(format, type_)
    per_line = psm[side, "ROW_LENGTH"] if psm[side, "ROW_LENGTH"] > 0 else width
    es = _element_size(type_)
    gs = es * comps
    swap = psm[side, "SWAP_BYTES"] if es != 1 else 0
    row = _pad(per_line * gs, psm[side, "ALIGNMENT"])
    rows = psm[side, "IMAGE_HEIGHT"] if psm[side, "IMAGE_HEIGHT"] > 0 else height
    image = rows * row
    start = (psm[side, "SKIP_ROWS"] * row + psm[side, "SKIP_PIXELS"] * gs
             + psm[side, "SKIP_IMAGES"] * image)
    return es, gs, row, image, start, swap


# -- packed pixels: extract* / shove* ------------------------------------------------------
def _extract(type_, raw):
    """extractXXX of packed values (int array): float32 components, last axis."""
    raw = np.asarray(raw, np.int64)
    out = []
    for mask, shift, div in _PACKED[type_][1]:
        field = ((raw & mask) >> shift).astype(np.float64)
        out.append(field if div is None else field / div)
    return np.stack(out, axis=-1).astype(np.float32)


def _shove(type_, comps):
    """shoveXXX of float32 components (last axis): the packed values (int64)."""
    comps = np.asarray(comps, np.float32)
    value = np.zeros(comps.shape[:-1], np.int64)
    for k, (mult, double, shift, mask) in enumerate(_PACKED[type_][2]):
        c = comps[..., k]
        if mult is None:
            x = c.astype(np.float64) + 0.5
        elif double:
            x = c.astype(np.float64) * float(mult) + 0.5
        else:
            x = (c * _F32(mult)).astype(np.float64) + 0.5
        value |= ((_to_u32(x) if _PACKED[type_][0] == 4 else _to_i32(x)) << shift) & mask
    return value


def _packed_bytes(type_, values):
    values = np.asarray(values, np.int64).astype(_PACKED_DTYPE[_PACKED[type_][0]])
    return values.view(np.uint8).reshape(-1)


# -- fill_image / empty_image: the user's image to and from GLushort components -------------
def _fill(psm, width, height, depth, format, type_, mem):
    """fill_image / fillImage3D: the image's components as GLushort, (d, h, w * n)."""
    index = _is_index(format)
    comps = _groups(format, type_)
    if type_ == BITMAP:
        return _fill_bitmap(psm, width, height, comps, index, mem)
    es, gs, row, image, start, swap = _layout(psm, "unpack", width, height, format, type_)
    offsets = (start + (np.arange(depth) * image)[:, None, None]
               + (np.arange(height) * row)[None, :, None]
               + (np.arange(width * comps) * es)[None, None, :])
    if type_ in _PACKED:
        raw = mem.read(offsets, _PACKED_DTYPE[es])  # the swap macro reads as stored
        parts = _extract(type_, raw) * _F32(65535)
        return (_to_i32(parts) & 0xFFFF).reshape(depth, height, -1).astype(np.uint16)
    dtype = np.dtype(_ELEMENT[type_])
    v = mem.read(offsets, dtype.newbyteorder(">") if swap else dtype)
    if type_ == FLOAT:
        v = v.astype(np.float32)
        out = _to_i32(v if index else _F32(65535) * v)
    else:
        v = v.astype(np.int64)
        if index:
            out = v
        elif type_ == UBYTE:
            out = v * 257
        elif type_ == BYTE:
            out = v * 516
        elif type_ == SHORT:
            out = v * 2
        elif type_ == UINT:
            out = v >> 16
        elif type_ == INT:
            out = v >> 15
        else:
            out = v
    return (out & 0xFFFF).astype(np.uint16)


def _fill_bitmap(psm, width, height, comps, index, mem):
    per_line = psm["unpack", "ROW_LENGTH"] if psm["unpack", "ROW_LENGTH"] > 0 else width
    row = _pad((per_line * comps + 7) // 8, psm["unpack", "ALIGNMENT"])
    skip = psm["unpack", "SKIP_PIXELS"] * comps
    start = psm["unpack", "SKIP_ROWS"] * row + skip // 8
    bit = skip % 8 + np.arange(width * comps)
    byte = start + (np.arange(height) * row)[:, None] + (bit // 8)[None, :]
    shift = bit % 8 if psm["unpack", "LSB_FIRST"] else 7 - bit % 8
    on = (mem.read(byte, "u1").astype(np.int64) >> shift) & 1
    return (on * (1 if index else 65535)).astype(np.uint16)[None]


def _empty(psm, width, height, depth, format, type_, image, out):
    """empty_image / emptyImage3D: GLushort components into ``out`` (uint8, written in
    place) under the GL_PACK_* modes; bytes outside ``out`` are dropped."""
    index = _is_index(format)
    comps = _groups(format, type_)
    image = np.asarray(image, np.int64).reshape(depth, height, -1)
    if type_ == BITMAP:
        return _empty_bitmap(psm, width, height, comps, index, image[0], out)
    es, gs, row, size, start, swap = _layout(psm, "pack", width, height, format, type_)
    offsets = (start + (np.arange(depth) * size)[:, None, None]
               + (np.arange(height) * row)[None, :, None]
               + (np.arange(width * comps) * es)[None, None, :])
    if type_ in _PACKED:
        n = len(_PACKED[type_][1])
        parts = (image.reshape(depth, height, width, n) / 65535.0).astype(np.float32)
        data = _packed_bytes(type_, _shove(type_, parts)).reshape(offsets.shape + (es,))
    else:
        if type_ == FLOAT:
            values = (image.astype(np.float32) if index
                      else image.astype(np.float32) / _F32(65535.0))
        elif index:
            values = image
        elif type_ == UBYTE:
            values = image >> 8
        elif type_ == BYTE:
            values = image >> 9
        elif type_ == SHORT:
            values = image >> 1
        elif type_ == UINT:
            values = image * 65537
        elif type_ == INT:
            values = (image * 65537) // 2
        else:
            values = image
        dtype = np.dtype(_ELEMENT[type_])
        if dtype.kind != "f":
            bits = 8 * dtype.itemsize
            values = values & ((1 << bits) - 1)
            dtype = np.dtype(dtype.str.replace("i", "u"))
        data = values.astype(dtype).view(np.uint8).reshape(offsets.shape + (es,))
    if swap:
        data = data[..., ::-1]
    where = (offsets[..., None] + np.arange(es)).reshape(-1)
    data = data.reshape(-1)
    keep = (where >= 0) & (where < len(out))
    where, data = where[keep], data[keep]
    if 0 < psm["pack", "ROW_LENGTH"] < width or 0 < psm["pack", "IMAGE_HEIGHT"] < height:
        where, data = _last_writes(where, where, data)  # rows overlap: C's last write wins
    out[where] = data


def _last_writes(keys, *arrays):
    """The entries of ``arrays`` at the last occurrence of each key, in key order."""
    reverse = keys[::-1]
    _, first = np.unique(reverse, return_index=True)
    pick = len(keys) - 1 - first
    return tuple(a[pick] for a in arrays)


def _empty_bitmap(psm, width, height, comps, index, image, out):
    per_line = psm["pack", "ROW_LENGTH"] if psm["pack", "ROW_LENGTH"] > 0 else width
    row = _pad((per_line * comps + 7) // 8, psm["pack", "ALIGNMENT"])
    skip = psm["pack", "SKIP_PIXELS"] * comps
    start = psm["pack", "SKIP_ROWS"] * row + skip // 8
    bit = skip % 8 + np.arange(width * comps)
    byte = (start + (np.arange(height) * row)[:, None] + (bit // 8)[None, :]).reshape(-1)
    shift = np.broadcast_to(bit % 8 if psm["pack", "LSB_FIRST"] else 7 - bit % 8,
                            (height, width * comps)).reshape(-1)
    on = ((image & 1) if index else (image > 32767)).reshape(-1).astype(bool)
    keep = (byte >= 0) & (byte < len(out))
    byte, shift, on = byte[keep], shift[keep], on[keep]
    byte, shift, on = _last_writes(byte * 8 + shift, byte, shift, on)
    # Each bit is now written once: set the ones, then clear the zeros.
    np.bitwise_or.at(out, byte[on], (1 << shift[on]).astype(np.uint8))
    np.bitwise_and.at(out, byte[~on], (~(1 << shift[~on]) & 0xFF).astype(np.uint8))


def _blocks(row_groups, col_groups, per_pixel):
    """(row key, row indices), (column key, column indices) blocks of the output, the
    rows of a block cut so that a block's arrays stay around a million elements."""
    for ny, ri in row_groups.items():
        for nx, cj in col_groups.items():
            cost = per_pixel * len(cj) * (abs(nx) + 2) * (abs(ny) + 2)
            step = max(1, (1 << 20) // max(cost, 1))
            for r0 in range(0, len(ri), step):
                yield (ny, np.array(ri[r0:r0 + step])), (nx, np.array(cj))


# -- sequential float sums -----------------------------------------------------------
def _seq_sum(terms):
    """0.0 + t[0] + t[1] + ... in float32, left to right (terms: (T, ...))."""
    total = _F32(0.0) + terms[0]
    if len(terms) > 64:
        rest = np.concatenate([total[None], terms[1:]])
        return np.add.accumulate(rest, axis=0, dtype=np.float32)[-1]
    for t in terms[1:]:
        total = total + t
    return total


# -- scale_internal / scaleInternal3D: the GLushort box filter ---------------------------------
def _box_steps(size_in, size_out):
    """Per output index, the (input index, percent) steps of scale_internal's loop over
    one axis (the same for x, y and z), computed in its float arithmetic."""
    conv = _f(float(size_in) / size_out)
    half = _f(conv / 2)
    steps = []
    for o in range(size_out):
        centre = _f(conv * (o + 0.5))
        if size_in > size_out:
            high, low = _f(centre + half), _f(centre - half)
        else:
            high, low = _f(centre + 0.5), _f(centre - 0.5)
        pos = low
        i = math.floor(pos)
        these = []
        while pos < high:
            index = (i + size_in) % size_in
            if high < i + 1:
                percent = _f(high - pos)
            else:
                percent = _f(float(i + 1) - pos)
            these.append((index, percent))
            i += 1
            pos = float(i)
        steps.append(these)
    return steps


def _groups_by_count(steps):
    """{step count: (output indices, index array (n, count), percent array (n, count))}."""
    out = {}
    for o, s in enumerate(steps):
        out.setdefault(len(s), []).append(o)
    return {n: (np.array(os_), np.array([[i for i, _ in steps[o]] for o in os_], np.int64),
                np.array([[p for _, p in steps[o]] for o in os_], np.float32))
            for n, os_ in out.items()}


def _halve_ushort(comps, width, height, image):
    """halveImage on the GLushort image: (a + b + c + d + 2) / 4."""
    a = image[: height * width * comps].reshape(height, width, comps).astype(np.int64)
    s = a[0::2, 0::2] + a[0::2, 1::2] + a[1::2, 0::2] + a[1::2, 1::2] + 2
    return (s[: height // 2, : width // 2] // 4).astype(np.uint16).reshape(-1)


def _scale_ushort(comps, width_in, height_in, image, width_out, height_out, depth_in=1,
                  depth_out=1, three_d=False):
    """scale_internal (2D, with halveImage for exact halves) and scaleInternal3D."""
    image = np.asarray(image).reshape(-1)
    if (not three_d and width_in == width_out * 2 and height_in == height_out * 2):
        return _halve_ushort(comps, width_in, height_in, image)
    data = image[: width_in * height_in * depth_in * comps].astype(np.float32).reshape(
        depth_in, height_in, width_in, comps)
    out = np.zeros((depth_out, height_out, width_out, comps), np.uint16)
    zs = _groups_by_count(_box_steps(depth_in, depth_out))
    ys = _groups_by_count(_box_steps(height_in, height_out))
    xs = _groups_by_count(_box_steps(width_in, width_out))
    ys_steps = {o: (v[1][n], v[2][n]) for v in ys.values() for n, o in enumerate(v[0])}
    xs_steps = {o: (v[1][n], v[2][n]) for v in xs.values() for n, o in enumerate(v[0])}
    for zo, zi, zp in zs.values():
        for (_, yo), (_, xo) in _blocks({k: v[0] for k, v in ys.items()},
                                        {k: v[0] for k, v in xs.items()},
                                        comps * zi.shape[1]):
            yi = np.stack([ys_steps[o][0] for o in yo])
            yp = np.stack([ys_steps[o][1] for o in yo])
            xi = np.stack([xs_steps[o][0] for o in xo])
            xp = np.stack([xs_steps[o][1] for o in xo])
            # percent = xpercent * ypercent (* zpercent), z outer, x inner
            p = xp[None, None, :, None, None, :] * yp[None, :, None, None, :, None]
            if three_d:
                p = p * zp[:, None, None, :, None, None]
            else:
                p = np.broadcast_to(p, (len(zo),) + p.shape[1:])
            p = p.astype(np.float32)
            shape = (len(zo), len(yo), len(xo))
            p = p.reshape(shape + (-1,))
            values = data[zi[:, None, None, :, None, None], yi[None, :, None, None, :, None],
                          xi[None, None, :, None, None, :]]
            values = values.reshape(shape + (-1, comps))
            terms = np.moveaxis(values * p[..., None], 3, 0)
            totals = _seq_sum(terms)
            area = _seq_sum(np.moveaxis(p, 3, 0))
            result = (totals.astype(np.float64) + 0.5) / area.astype(np.float64)[..., None]
            out[np.ix_(zo, yo, xo)] = (_to_i32(result) & 0xFFFF).astype(np.uint16)
    return out.reshape(-1)


# -- the typed halvings (halveImage_*, halve1Dimage_*, halveImagePackedPixel) ------------------
def _halve_offsets(width, height, es, row, gs, comps):
    """Offsets of the first of the four (two) values each output element averages, and
    the offsets of the others relative to it, as halveImage_* / halve1Dimage_* walk."""
    k = np.arange(comps) * es
    if width == 1 or height == 1:
        if height == 1:  # halve1Dimage's row (also 1x1: nothing)
            t = (np.arange(width // 2) * 2 * gs)[:, None] + k
            return t.reshape(-1), (0, gs)
        t = (np.arange(height // 2) * 2 * row)[:, None] + k
        return t.reshape(-1), (0, row)
    nw, nh = width // 2, height // 2
    step = 2 * row + (2 * nw - width) * gs  # the row walk of an odd width included
    t = ((np.arange(nh) * step)[:, None, None] + (np.arange(nw) * 2 * gs)[None, :, None]
         + k[None, None, :])
    return t.reshape(-1), (0, gs, row, row + gs)


def _halve_2d(type_, comps, width, height, mem, base, es, row, gs, swap):
    """halveImage_<type> / halveImagePackedPixel of the image at ``base``: bytes."""
    if type_ in _PACKED:
        t, rel = _halve_offsets(width, height, es, row, es, 1)
        parts = [_extract(type_, mem.read(base + t + r, _PACKED_DTYPE[es])) for r in rel]
        total = _F32(0.0) + parts[0]
        for p in parts[1:]:
            total = total + p
        total = total / _F32(len(parts))
        return _packed_bytes(type_, _shove(type_, total))
    t, rel = _halve_offsets(width, height, es, row, gs, comps)
    one_d = len(rel) == 2
    dtype = _ELEMENT[type_]
    if type_ == FLOAT and one_d and swap:
        # halve1Dimage_float with swapped bytes: the bits' unsigned value, as a float
        vals = [mem.read(base + t + r, "<u4").astype(np.float32) for r in rel]
    elif type_ == INT and one_d:
        vals = [mem.read(base + t + r, "<u4").astype(np.float32) for r in rel]
    else:
        vals = [mem.read(base + t + r, dtype) for r in rel]
    if type_ in (UBYTE, BYTE, USHORT, SHORT):
        s = sum(v.astype(np.int64) for v in vals)
        result = _c_div(s, 2) if one_d else _c_div(s + 2, 4)
    elif type_ == UINT:
        s = vals[0].astype(np.float64)
        for v in vals[1:]:
            s = s + v.astype(np.float64)
        result = _to_u32(s / 2.0 if one_d else s / 4 + 0.5)
    elif type_ == INT:
        s = vals[0].astype(np.float32)
        for v in vals[1:]:
            s = s + v.astype(np.float32)
        result = _to_i32(s.astype(np.float64) / 2.0 if one_d
                         else (s / _F32(4)).astype(np.float64) + 0.5)
    else:
        s = vals[0].astype(np.float32)
        for v in vals[1:]:
            s = s + v.astype(np.float32)
        result = ((s.astype(np.float64) / 2.0).astype(np.float32) if one_d else s / _F32(4))
    return _typed_bytes(type_, result)


def _typed_bytes(type_, values):
    dtype = np.dtype(_ELEMENT[type_])
    if dtype.kind == "f":
        return np.asarray(values, np.float32).view(np.uint8).reshape(-1)
    bits = 8 * dtype.itemsize
    values = np.asarray(values, np.int64) & ((1 << bits) - 1)
    return values.astype(dtype.str.replace("i", "u")).view(np.uint8).reshape(-1)


# -- the typed box filters (scale_internal_<type>, scaleInternalPackedPixel) ---------------
def _box_axis(size_in, size_out, clamp):
    """The (low int, low float, high int, high float) of each output row or column,
    stepped in float as the typed scale functions step them."""
    conv = _f(float(size_in) / size_out)
    conv_int = math.floor(conv)
    conv_float = _f(conv - conv_int)
    low_i, low_f, high_i, high_f = 0, 0.0, conv_int, conv_float
    out = []
    for _ in range(size_out):
        if clamp and high_i >= size_in:
            high_i = size_in - 1
        out.append((low_i, low_f, high_i, high_f))
        low_i, low_f = high_i, high_f
        high_i += conv_int
        high_f = _f(high_f + conv_float)
        if high_f > 1:
            high_f = _f(high_f - 1.0)
            high_i += 1
    return conv, out


def _box_typed(read, comps, width_in, height_in, width_out, height_out, packed, split_edges):
    """scale_internal_<type> (``packed``: scaleInternalPackedPixel): float32 totals / area
    per output pixel, (height_out, width_out, comps).  ``read(rows, cols)`` gives the
    float32 values at those pixel positions (the C code's addressing: a position past a
    row's end is the next row's start).  ``split_edges``: the swapped short/int/float
    variants add a middle row's two edge pixels to the total one at a time."""
    convy, rows = _box_axis(height_in, height_out, clamp=not packed)
    convx, cols = _box_axis(width_in, width_out, clamp=False)
    area = _F32(_f(convx * convy))
    out = np.zeros((height_out, width_out, comps), np.float32)
    row_groups, col_groups = {}, {}
    for i, (ly, lyf, hy, hyf) in enumerate(rows):
        row_groups.setdefault(hy - ly, []).append(i)
    for j, (lx, lxf, hx, hxf) in enumerate(cols):
        col_groups.setdefault(hx - lx, []).append(j)
    for (ny, ri), (nx, cj) in _blocks(row_groups, col_groups, comps):
        ly = np.array([rows[i][0] for i in ri], np.int64)[:, None]
        lyf = np.array([rows[i][1] for i in ri], np.float32)[:, None]
        hyf = np.array([rows[i][3] for i in ri], np.float32)[:, None]
        lx = np.array([cols[j][0] for j in cj], np.int64)[None, :]
        lxf = np.array([cols[j][1] for j in cj], np.float32)[None, :]
        hxf = np.array([cols[j][3] for j in cj], np.float32)[None, :]

        def value(dy, dx):
            return read(ly + dy, lx + dx)

        terms = []
        one = _F32(1.0)
        if ny > 0 and nx > 0:
            for dy, yp in ((0, one - lyf), (ny, hyf)):
                terms.append(value(dy, 0) * (yp * (one - lxf))[..., None])
                for dx in range(1, nx):
                    terms.append(value(dy, dx) * yp[..., None])
                terms.append(value(dy, nx) * (yp * hxf)[..., None])
            for dy in range(1, ny):
                left = value(dy, 0) * (one - lxf)[..., None]
                right = value(dy, nx) * hxf[..., None]
                if split_edges:
                    terms += [left, right]
                else:
                    terms.append(left + right)
        elif ny > 0:
            xp = hxf - lxf
            terms.append(value(0, 0) * ((one - lyf) * xp)[..., None])
            for dy in range(1, ny):
                terms.append(value(dy, 0) * xp[..., None])
            terms.append(value(ny, 0) * (xp * hyf)[..., None])
        elif nx > 0:
            yp = hyf - lyf
            terms.append(value(0, 0) * ((one - lxf) * yp)[..., None])
            for dx in range(1, nx):
                terms.append(value(0, dx) * yp[..., None])
            terms.append(value(0, nx) * (yp * hxf)[..., None])
        else:
            terms.append(value(0, 0) * ((hyf - lyf) * (hxf - lxf))[..., None])
        for dy in range(1, ny):  # the body, unweighted
            for dx in range(1, nx):
                terms.append(value(dy, dx))
        total = _F32(0.0) + np.broadcast_to(terms[0], (len(ri), len(cj), comps))
        for t in terms[1:]:
            total = total + t
        out[np.ix_(ri, cj)] = total / area
    return out


def _scale_typed(type_, comps, width_in, height_in, mem, base, width_out, height_out, es,
                 row, gs, swap):
    """The 2D builders' scaling of the user's image to the power-of-two base: bytes."""
    if width_in == width_out * 2 and height_in == height_out * 2:
        return _halve_2d(type_, comps, width_in, height_in, mem, base, es, row, gs, swap)
    if type_ in _PACKED:
        n = len(_PACKED[type_][1])

        def read(r, c):
            return _extract(type_, mem.read(base + r * row + c * es, _PACKED_DTYPE[es]))

        totals = _box_typed(read, n, width_in, height_in, width_out, height_out, True, False)
        return _packed_bytes(type_, _shove(type_, totals))
    dtype = _ELEMENT[type_]
    k = np.arange(comps) * es

    def read(r, c):  # noqa: F811
        return mem.read((base + r * row + c * gs)[..., None] + k, dtype).astype(np.float32)

    split = bool(swap) and type_ in (SHORT, INT, FLOAT)
    values = _box_typed(read, comps, width_in, height_in, width_out, height_out, False, split)
    if type_ == UINT:
        big = values >= _F32(4294967295.0)
        return _typed_bytes(type_, np.where(big, 0xFFFFFFFF, _to_u32(values)))
    return _typed_bytes(type_, _store(values, type_))


# -- the 3D halvings (halveImage3D, halveImageSlice, halveImagePackedPixel3D/Slice) ----------
def _halve_3d(type_, comps, width, height, depth, mem, base, es, gs, row, image, swap):
    """One 3D halving (depth > 1, or packed with any depth): bytes."""
    nw, nh, nd = width // 2, height // 2, depth // 2
    packed = type_ in _PACKED
    if packed and depth == 1:
        return _halve_2d(type_, comps, width, height, mem, base, es, row, es, swap)
    if packed:
        ps = es
        if width == 1 or height == 1:  # halveImagePackedPixelSlice (its walk kept)
            if width == height:
                t, rel = np.arange(nd) * 2 * image, (0, image)
            elif height == 1:
                t = np.arange(nd * nw) * 2 * image
                rel = (0, ps, image, image + ps)
            else:
                t = np.arange(nd * nh) * 2 * image
                rel = (0, row, image, image + row)
        else:
            step = nw * 2 * ps + (row - width * ps) + row
            t = ((np.arange(nd) * (nh * step + image))[:, None, None]
                 + (np.arange(nh) * step)[None, :, None] + (np.arange(nw) * 2 * ps)[None, None, :])
            rel = (0, ps, row, row + ps, image, ps + image, row + image, row + ps + image)
        t = np.asarray(t).reshape(-1)
        parts = [_extract(type_, mem.read(base + t + r, _PACKED_DTYPE[es])) for r in rel]
        total = _F32(0.0) + parts[0]
        for p in parts[1:]:
            total = total + p
        return _packed_bytes(type_, _shove(type_, total / _F32(len(rel))))
    k = np.arange(comps) * es
    row_pad = row - width * gs
    image_pad = image - width * height * gs
    if width == 1 or height == 1:  # halveImageSlice
        if width == height:
            t = (np.arange(nd) * (gs + row))[:, None] + k
            rel = (0, image)
        elif height == 1:
            t = ((np.arange(nd) * (nw * 2 * gs + row_pad + row))[:, None, None]
                 + (np.arange(nw) * 2 * gs)[None, :, None] + k)
            rel = (0, gs, image, image + gs)
        else:
            jstep = gs + row_pad + row
            t = ((np.arange(nd) * (nh * jstep + image_pad + image))[:, None, None]
                 + (np.arange(nh) * jstep)[None, :, None] + k)
            rel = (0, row, image, image + row)
    else:
        step = nw * 2 * gs + row_pad + row
        t = ((np.arange(nd) * (nh * step + image_pad + image))[:, None, None, None]
             + (np.arange(nh) * step)[None, :, None, None]
             + (np.arange(nw) * 2 * gs)[None, None, :, None] + k)
        rel = (0, gs, row, row + gs, image, gs + image, row + image, row + gs + image)
    t = np.asarray(t).reshape(-1)
    if type_ == FLOAT and swap:  # extractFloat with swapped bytes: the bits' value
        vals = [mem.read(base + t + r, "<u4").astype(np.float32).astype(np.float64)
                for r in rel]
    else:
        vals = [mem.read(base + t + r, _ELEMENT[type_]).astype(np.float64) for r in rel]
    total = 0.0 + vals[0]
    for v in vals[1:]:
        total = total + v
    total = total / float(len(rel))
    return _typed_bytes(type_, _store(total, type_))


# -- the GL functions libGLU calls ---------------------------------------------------------
class _FixedfuncGL:
    """fixedfunc's GL functions without PyOpenGL's checks, looked up when first used
    (texgl.py and raster.py keep their unchecked originals; gl._unchecked the rest).

    glTexImage*: fixedfunc's, like PyOpenGL's Python wrappers, reset the GL_PACK_*
    state before reading the image (images.setupDefaultTransferMode); libGLU's C
    calls go to GL directly, so the pack state is put back after each."""

    _PACK = tuple(getattr(_c, "GL_PACK_" + n) for n in _STORE_NAMES)

    def __getattr__(self, name):
        import importlib
        func = getattr(_gl._unchecked, name, None)
        for module in ("texgl", "raster"):
            if func is not None:
                break
            try:
                func = getattr(importlib.import_module(f"{__package__}.{module}"), name, None)
            except ImportError:
                func = None
        if func is None:
            func = getattr(_gl, name)
        if name.startswith("glTexImage"):
            func = self._keeping_pack(func)
        setattr(self, name, func)  # found once
        return func

    def _keeping_pack(self, tex_image):
        def call(*args):
            pack = [_get_int(self, p) for p in self._PACK]
            tex_image(*args)
            for p, value in zip(self._PACK, pack):
                self.glPixelStorei(p, value)
        return call


_GL = _FixedfuncGL()


def _gl_version(g):
    version = g.glGetString(_c.GL_VERSION)
    if isinstance(version, bytes):
        version = version.decode("latin-1")
    match = re.match(r"\s*[+-]?(\d+\.?\d*|\.\d+)", version or "")
    return float(match.group(1)) if match else 0.0


def _proxy_width(g, target, level):
    value = g.glGetTexLevelParameteriv(target, level, _c.GL_TEXTURE_WIDTH)
    return int(np.asarray(value).reshape(-1)[0])


_CUBE_FACES = {int(getattr(_c, f"GL_TEXTURE_CUBE_MAP_{s}_{a}"))
               for s in ("POSITIVE", "NEGATIVE") for a in "XYZ"}


def _closest_fit(g, target, width, height, internal, format, type_):
    """closestFit: the power-of-two base size that the proxy texture accepts."""
    if _gl_version(g) >= 1.1:
        w, h = _nearest_power(width), _nearest_power(height)
        while True:
            w1 = w >> 1 if w > 1 else w
            h1 = h >> 1 if h > 1 else h
            if target in (_c.GL_TEXTURE_2D, _c.GL_PROXY_TEXTURE_2D):
                proxy = _c.GL_PROXY_TEXTURE_2D
                g.glTexImage2D(proxy, 1, internal, w1, h1, 0, format, type_, None)
            elif target in _CUBE_FACES:
                proxy = _c.GL_PROXY_TEXTURE_CUBE_MAP
                g.glTexImage2D(proxy, 1, internal, w1, h1, 0, format, type_, None)
            else:
                proxy = _c.GL_PROXY_TEXTURE_1D
                g.glTexImage1D(proxy, 1, internal, w1, 0, format, type_, None)
            if _proxy_width(g, proxy, 1) != 0:
                return w, h
            if w == 1 and h == 1:
                break  # "This should never happen": the GL_MAX_TEXTURE_SIZE way
            w, h = w1, h1
    size = _get_int(g, _c.GL_MAX_TEXTURE_SIZE)
    return min(_nearest_power(width), size), min(_nearest_power(height), size)


def _closest_fit_3d(g, width, height, depth, internal, format, type_):
    w, h, d = _nearest_power(width), _nearest_power(height), _nearest_power(depth)
    while True:
        w1, h1, d1 = (w >> 1 if w > 1 else w), (h >> 1 if h > 1 else h), (d >> 1 if d > 1 else d)
        g.glTexImage3D(_c.GL_PROXY_TEXTURE_3D, 1, internal, w1, h1, d1, 0, format, type_, None)
        if _proxy_width(g, _c.GL_PROXY_TEXTURE_3D, 1) != 0:
            return w, h, d
        if w == 1 and h == 1 and d == 1:
            return 1, 1, 1
        w, h, d = w1, h1, d1


def _upload_bytes(buf, width, height, depth, format, type_, alignment):
    """The buffer handed to glTexImage*, with zeros past libGLU's buffer end where GL's
    row alignment makes it read there (C reads the heap)."""
    comps = _groups(format, type_)
    es = _element_size(type_)
    row = _pad(width * es * comps, alignment)
    need = row * (height * depth - 1) + width * es * comps
    raw = np.asarray(buf, np.uint8).reshape(-1)
    if len(raw) < need:
        raw = np.concatenate([raw, np.zeros(need - len(raw), np.uint8)])
    return raw.tobytes()


def _quiet(func):
    """Run with numpy's floating-point warnings off: NaNs and overflows are data here,
    converted as the C code converts them."""
    import functools

    @functools.wraps(func)
    def run(*args):
        with np.errstate(all="ignore"):
            return func(*args)
    return run


# -- gluScaleImage ---------------------------------------------------------------------------
@_quiet
def _scale_image(g, format, width_in, height_in, type_in, data_in, width_out, height_out,
                 type_out, data_out):
    if width_in == 0 or height_in == 0 or width_out == 0 or height_out == 0:
        return 0
    if width_in < 0 or height_in < 0 or width_out < 0 or height_out < 0:
        return GLU_INVALID_VALUE
    if format not in _FORMATS or type_in not in _LEGAL_TYPES or type_out not in _LEGAL_TYPES:
        return GLU_INVALID_ENUM
    if not _legal_packed_format(format, type_in) or not _legal_packed_format(format, type_out):
        return GLU_INVALID_OPERATION
    src = _Mem(_user_bytes(data_in, 5))
    out = _output_bytes(data_out, 9)
    psm = _store_modes(g)
    before = _fill(psm, width_in, height_in, 1, format, type_in, src)
    comps = _groups(format, 0)
    after = _scale_ushort(comps, width_in, height_in, before, width_out, height_out)
    _empty(psm, width_out, height_out, 1, format, type_out, after, out)
    return 0


# -- 1D, and 2D GL_BITMAP: the GLushort path ---------------------------------------------------
def _set_unpack_for_ushort(g):
    g.glPixelStorei(_c.GL_UNPACK_ALIGNMENT, 2)
    g.glPixelStorei(_c.GL_UNPACK_SKIP_ROWS, 0)
    g.glPixelStorei(_c.GL_UNPACK_SKIP_PIXELS, 0)
    g.glPixelStorei(_c.GL_UNPACK_ROW_LENGTH, 0)
    g.glPixelStorei(_c.GL_UNPACK_SWAP_BYTES, 0)


def _ushort_levels(g, dims, target, internal, width, height, new_w, new_h, format, type_,
                   levels, first, base, top, data):
    """gluBuild1DMipmapLevelsCore (dims 1) and bitmapBuild2DMipmaps (dims 2): the image
    filled to GLushort, scaled with scale_internal, each level uploaded as
    GL_UNSIGNED_SHORT.  The two buffers are kept as libGLU keeps them: scale_internal
    writes only as many components as ``cmpts`` (1 for a packed type) says."""
    psm = _store_modes(g)
    new_image = _fill(psm, width, height, 1, format, type_, _Mem(_user_bytes(data, 9 if dims == 1
                                                                               else 7)))
    new_image = new_image.reshape(-1).copy()
    img_w, img_h = width, height
    other = None
    cmpts = _groups(format, type_)
    size_comps = _groups(format, USHORT)
    _set_unpack_for_ushort(g)
    for level in range(first, levels + 1):
        if not (img_w == new_w and img_h == new_h):
            if other is None:  # malloc'd: its unwritten part reads as zero here
                other = np.zeros(new_w * new_h * size_comps, np.uint16)
            scaled = _scale_ushort(cmpts, img_w, img_h, new_image, new_w, new_h)
            other[: len(scaled)] = scaled[: len(other)]
            new_image, other = other, new_image
            img_w, img_h = new_w, new_h
        if dims == 1:
            if base <= level <= top:
                g.glTexImage1D(target, level, internal, img_w, 0, format, USHORT,
                               _upload_bytes(new_image.view(np.uint8), img_w, 1, 1, format,
                                             USHORT, 2))
        else:
            g.glTexImage2D(target, level, internal, img_w, img_h, 0, format, USHORT,
                           _upload_bytes(new_image.view(np.uint8), img_w, img_h, 1, format,
                                         USHORT, 2))
        if new_w > 1:
            new_w //= 2
        if dims == 2 and new_h > 1:
            new_h //= 2
    _restore(g, psm)
    return 0


def _build_1d_levels_core(g, target, internal, width, width_pow2, format, type_, first, base,
                          top, data):
    levels = _compute_log(width_pow2) + first
    return _ushort_levels(g, 1, target, internal, width, 1, width_pow2, 1, format, type_,
                          levels, first, base, top, data)


def _legal_levels(first, base, top, total):
    return not (base < 0 or base < first or top < base or total < top)


@_quiet
def _build_1d_mipmap_levels(g, target, internal, width, format, type_, first, base, top,
                            data):
    rc = _check_mipmap_args(format, type_)
    if rc:
        return rc
    if width < 1:
        return GLU_INVALID_VALUE
    if not _legal_levels(first, base, top, _compute_log(width) + first):
        return GLU_INVALID_VALUE
    return _build_1d_levels_core(g, target, internal, width, width, format, type_, first,
                                 base, top, data)


@_quiet
def _build_1d_mipmaps(g, target, internal, width, format, type_, data):
    rc = _check_mipmap_args(format, type_)
    if rc:
        return rc
    if width < 1:
        return GLU_INVALID_VALUE
    w, _ = _closest_fit(g, target, width, 1, internal, format, type_)
    return _build_1d_levels_core(g, target, internal, width, w, format, type_, 0, 0,
                                 _compute_log(w), data)


def _bitmap_2d(g, target, internal, width, height, format, type_, data):
    psm_w, psm_h = _closest_fit(g, target, width, height, internal, format, type_)
    levels = max(_compute_log(psm_w), _compute_log(psm_h))
    return _ushort_levels(g, 2, target, internal, width, height, psm_w, psm_h, format, type_,
                          levels, 0, 0, levels, data)


# -- 2D ------------------------------------------------------------------------------------
def _build_2d_levels_core(g, target, internal, width, height, width_pow2, height_pow2, format,
                          type_, first, base, top, data):
    """gluBuild2DMipmapLevelsCore."""
    if type_ == BITMAP:
        return _bitmap_2d(g, target, internal, width, height, format, type_, data)
    new_w, new_h = width_pow2, height_pow2
    levels = max(_compute_log(new_w), _compute_log(new_h)) + first
    psm = _store_modes(g)
    swap = psm["unpack", "SWAP_BYTES"]
    cmpts = _groups(format, type_)
    per_line = psm["unpack", "ROW_LENGTH"] if psm["unpack", "ROW_LENGTH"] > 0 else width
    es = _element_size(type_)
    gs = es * cmpts
    if es == 1:
        swap = 0
    alignment = psm["unpack", "ALIGNMENT"]
    row = _pad(per_line * gs, alignment)
    user = _Mem(_user_bytes(data, 7))
    start = psm["unpack", "SKIP_ROWS"] * row + psm["unpack", "SKIP_PIXELS"] * gs
    g.glPixelStorei(_c.GL_UNPACK_SKIP_ROWS, 0)
    g.glPixelStorei(_c.GL_UNPACK_SKIP_PIXELS, 0)
    g.glPixelStorei(_c.GL_UNPACK_ROW_LENGTH, 0)
    level = first
    if width == new_w and height == new_h:
        if base <= level <= top:
            g.glPixelStorei(_c.GL_UNPACK_ROW_LENGTH, psm["unpack", "ROW_LENGTH"])
            g.glTexImage2D(target, level, internal, width, height, 0, format, type_,
                           _user_slice(user, start))
        g.glPixelStorei(_c.GL_UNPACK_ROW_LENGTH, 0)
        if levels == 0:
            _restore(g, psm)
            return 0
        src = _halve_2d(type_, cmpts, width, height, user, start, es, row, gs, swap)
        new_w, new_h = max(width // 2, 1), max(height // 2, 1)
        level = first + 1
    else:
        src = _scale_typed(type_, cmpts, width, height, user, start, new_w, new_h, es, row, gs,
                           swap)
    swap = 0
    row = new_w * gs
    g.glPixelStorei(_c.GL_UNPACK_SWAP_BYTES, 0)
    if base <= level <= top:  # uploaded unpadded, whatever the alignment (libGLU does)
        g.glTexImage2D(target, level, internal, new_w, new_h, 0, format, type_,
                       _upload_bytes(src, new_w, new_h, 1, format, type_, alignment))
    for level in range(level + 1, levels + 1):
        src = _halve_2d(type_, cmpts, new_w, new_h, _Mem(src), 0, es, row, gs, swap)
        if new_w > 1:
            new_w //= 2
            row //= 2
        if new_h > 1:
            new_h //= 2
        pad = row % alignment
        if pad == 0:
            pixels = _upload_bytes(src, new_w, new_h, 1, format, type_, alignment)
        else:  # copied row by row into rows padded to the alignment
            padded = np.zeros((new_h, row + alignment - pad), np.uint8)
            rows = np.zeros(new_h * row, np.uint8)
            rows[: min(len(src), len(rows))] = src[: len(rows)]
            padded[:, :row] = rows.reshape(new_h, row)
            pixels = _upload_bytes(padded, new_w, new_h, 1, format, type_, alignment)
        if base <= level <= top:
            g.glTexImage2D(target, level, internal, new_w, new_h, 0, format, type_, pixels)
    _restore(g, psm)
    return 0


def _user_slice(user, start):
    """The user's image from its first pixel (libGLU passes a pointer into it)."""
    return user.b[start:].tobytes()


@_quiet
def _build_2d_mipmap_levels(g, target, internal, width, height, format, type_, first, base,
                            top, data):
    rc = _check_mipmap_args(format, type_)
    if rc:
        return rc
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    levels = max(_compute_log(width), _compute_log(height)) + first
    if not _legal_levels(first, base, top, levels):
        return GLU_INVALID_VALUE
    return _build_2d_levels_core(g, target, internal, width, height, width, height, format,
                                 type_, first, base, top, data)


@_quiet
def _build_2d_mipmaps(g, target, internal, width, height, format, type_, data):
    rc = _check_mipmap_args(format, type_)
    if rc:
        return rc
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    w, h = _closest_fit(g, target, width, height, internal, format, type_)
    levels = max(_compute_log(w), _compute_log(h))
    return _build_2d_levels_core(g, target, internal, width, height, w, h, format, type_, 0,
                                 0, levels, data)


# -- 3D ------------------------------------------------------------------------------------
def _scale_image_3d(g, format, w_in, h_in, d_in, type_, user, start, w_out, h_out, d_out):
    """gluScaleImage3D as gluBuild3DMipmapLevelsCore calls it: the pixel store read
    again (skips and lengths now zero), the result laid out by the GL_PACK_* modes."""
    psm = _store_modes(g, three_d=True)
    before = _fill(psm, w_in, h_in, d_in, format, type_, _Mem(user.b[start:]))
    after = _scale_ushort(_groups(format, 0), w_in, h_in, before, w_out, h_out, d_in, d_out,
                          three_d=True)
    es, gs, row, image, first, _ = _layout(psm, "pack", w_out, h_out, format, type_)
    size = max(_image_size(w_out, h_out, format, type_, d_out), first + image * d_out)
    out = np.zeros(size, np.uint8)
    _empty(psm, w_out, h_out, d_out, format, type_, after, out)
    return out


def _build_3d_levels_core(g, target, internal, width, height, depth, w_pow2, h_pow2, d_pow2,
                          format, type_, first, base, top, data):
    """gluBuild3DMipmapLevelsCore."""
    new_w, new_h, new_d = w_pow2, h_pow2, d_pow2
    levels = max(_compute_log(new_w), _compute_log(new_h), _compute_log(new_d)) + first
    psm = _store_modes(g, three_d=True)
    swap = psm["unpack", "SWAP_BYTES"]
    cmpts = _groups(format, type_)
    per_line = psm["unpack", "ROW_LENGTH"] if psm["unpack", "ROW_LENGTH"] > 0 else width
    es = _element_size(type_)
    gs = es * cmpts
    if es == 1:
        swap = 0
    rows_per_image = (psm["unpack", "IMAGE_HEIGHT"] if psm["unpack", "IMAGE_HEIGHT"] > 0
                      else height)
    alignment = psm["unpack", "ALIGNMENT"]
    row = _pad(per_line * gs, alignment)
    image = rows_per_image * row
    user = _Mem(_user_bytes(data, 8))
    start = (psm["unpack", "SKIP_ROWS"] * row + psm["unpack", "SKIP_PIXELS"] * gs
             + psm["unpack", "SKIP_IMAGES"] * image)
    for pname in ("SKIP_ROWS", "SKIP_PIXELS", "ROW_LENGTH", "SKIP_IMAGES", "IMAGE_HEIGHT"):
        g.glPixelStorei(getattr(_c, "GL_UNPACK_" + pname), 0)
    level = first
    if width == new_w and height == new_h and depth == new_d:
        if base <= level <= top:
            g.glTexImage3D(target, level, internal, width, height, depth, 0, format, type_,
                           _user_slice(user, start))
        if levels == 0:
            _restore(g, psm, three_d=True)
            return 0
        src = _halve_level_3d(type_, cmpts, width, height, depth, user, start, es, gs, row,
                              image, swap)
        new_w, new_h, new_d = max(width // 2, 1), max(height // 2, 1), max(depth // 2, 1)
        level = first + 1
    else:
        src = _scale_image_3d(g, format, width, height, depth, type_, user, start, new_w,
                              new_h, new_d)
    row = new_w * gs
    image = row * new_h
    g.glPixelStorei(_c.GL_UNPACK_SWAP_BYTES, 0)
    if base <= level <= top:
        g.glTexImage3D(target, level, internal, new_w, new_h, new_d, 0, format, type_,
                       _upload_bytes(src, new_w, new_h, new_d, format, type_, alignment))
    for level in range(level + 1, levels + 1):
        src = _halve_level_3d(type_, cmpts, new_w, new_h, new_d, _Mem(src), 0, es, gs, row,
                              image, 0)
        if new_w > 1:
            new_w //= 2
            row //= 2
        if new_h > 1:
            new_h //= 2
            image = row * new_h
        if new_d > 1:
            new_d //= 2
        if base <= level <= top:  # not padded to the alignment: libGLU does not
            g.glTexImage3D(target, level, internal, new_w, new_h, new_d, 0, format, type_,
                           _upload_bytes(src, new_w, new_h, new_d, format, type_, alignment))
    _restore(g, psm, three_d=True)
    return 0


def _halve_level_3d(type_, cmpts, width, height, depth, mem, start, es, gs, row, image, swap):
    if type_ in _PACKED or depth > 1:
        return _halve_3d(type_, cmpts, width, height, depth, mem, start, es, gs, row, image,
                         swap)
    return _halve_2d(type_, cmpts, width, height, mem, start, es, row, gs, swap)


@_quiet
def _build_3d_mipmap_levels(g, target, internal, width, height, depth, format, type_, first,
                            base, top, data):
    rc = _check_mipmap_args(format, type_)
    if rc:
        return rc
    if width < 1 or height < 1 or depth < 1:
        return GLU_INVALID_VALUE
    if type_ == BITMAP:
        return GLU_INVALID_ENUM
    levels = max(_compute_log(width), _compute_log(height), _compute_log(depth)) + first
    if not _legal_levels(first, base, top, levels):
        return GLU_INVALID_VALUE
    return _build_3d_levels_core(g, target, internal, width, height, depth, width, height,
                                 depth, format, type_, first, base, top, data)


@_quiet
def _build_3d_mipmaps(g, target, internal, width, height, depth, format, type_, data):
    rc = _check_mipmap_args(format, type_)
    if rc:
        return rc
    if width < 1 or height < 1 or depth < 1:
        return GLU_INVALID_VALUE
    if type_ == BITMAP:
        return GLU_INVALID_ENUM
    w, h, d = _closest_fit_3d(g, width, height, depth, internal, format, type_)
    levels = max(_compute_log(w), _compute_log(h), _compute_log(d))
    return _build_3d_levels_core(g, target, internal, width, height, depth, w, h, d, format,
                                 type_, 0, 0, levels, data)


# -- the public functions, PyOpenGL's signatures (OpenGL/raw/GLU) ----------------------------
def _int(value, argument, bits=32, signed=True):
    """A scalar argument as ctypes converts it for PyOpenGL (wrapped to the C width)."""
    if not isinstance(value, (int, np.integer)):
        raise ctypes.ArgumentError(f"argument {argument}: TypeError: wrong type")
    value = int(value) & ((1 << bits) - 1)
    if signed and value >= 1 << (bits - 1):
        value -= 1 << bits
    return value


def _args(values, signed):
    return [_int(v, i + 1, signed=s) for i, (v, s) in enumerate(zip(values, signed))]


def gluScaleImage(format, wIn, hIn, typeIn, dataIn, wOut, hOut, typeOut, dataOut):
    """Scale an image (libGLU's box filter through GLushort): writes ``dataOut`` (under
    the GL_PACK_* modes), returns 0 or a GLU error code."""
    format, wIn, hIn, typeIn = _args((format, wIn, hIn, typeIn), (False, True, True, False))
    wOut, hOut, typeOut = _args((wOut, hOut, typeOut), (True, True, False))
    return _scale_image(_GL, format, wIn, hIn, typeIn, dataIn, wOut, hOut, typeOut, dataOut)


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data):
    target, internalFormat, width, format, type = _args(
        (target, internalFormat, width, format, type), (False, True, True, False, False))
    return _build_1d_mipmaps(_GL, target, internalFormat, width, format, type, data)


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    target, internalFormat, width, height, format, type = _args(
        (target, internalFormat, width, height, format, type),
        (False, True, True, True, False, False))
    return _build_2d_mipmaps(_GL, target, internalFormat, width, height, format, type, data)


def gluBuild3DMipmaps(target, internalFormat, width, height, depth, format, type, data):
    target, internalFormat, width, height, depth, format, type = _args(
        (target, internalFormat, width, height, depth, format, type),
        (False, True, True, True, True, False, False))
    return _build_3d_mipmaps(_GL, target, internalFormat, width, height, depth, format, type,
                             data)


def gluBuild1DMipmapLevels(target, internalFormat, width, format, type, level, base, max,
                           data):
    target, internalFormat, width, format, type, level, base, max = _args(
        (target, internalFormat, width, format, type, level, base, max),
        (False, True, True, False, False, True, True, True))
    return _build_1d_mipmap_levels(_GL, target, internalFormat, width, format, type, level,
                                   base, max, data)


def gluBuild2DMipmapLevels(target, internalFormat, width, height, format, type, level, base,
                           max, data):
    target, internalFormat, width, height, format, type, level, base, max = _args(
        (target, internalFormat, width, height, format, type, level, base, max),
        (False, True, True, True, False, False, True, True, True))
    return _build_2d_mipmap_levels(_GL, target, internalFormat, width, height, format, type,
                                   level, base, max, data)


def gluBuild3DMipmapLevels(target, internalFormat, width, height, depth, format, type, level,
                           base, max, data):
    target, internalFormat, width, height, depth, format, type, level, base, max = _args(
        (target, internalFormat, width, height, depth, format, type, level, base, max),
        (False, True, True, True, True, False, False, True, True, True))
    return _build_3d_mipmap_levels(_GL, target, internalFormat, width, height, depth, format,
                                   type, level, base, max, data)
