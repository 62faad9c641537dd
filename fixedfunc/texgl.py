"""The texturing gl functions, with PyOpenGL's names, signatures and results.

Thin, as the rest of the gl surface: arguments converted as PyOpenGL
converts them, then one call into the context's TextureState
(``state.textures``, texture.py) through the dispatch target, so display
lists record what GL 2.1 section 5.4 compiles (glBindTexture, glTexImage
with its pixels read at compile time, glTexParameter, glTexEnv, glTexGen,
glActiveTexture) and glGenTextures, glDeleteTextures, glIsTexture,
glAreTexturesResident and glGetTexImage run at once.  fixedfunc.gl
re-exports these names, checked like its own.
"""
import ctypes

import numpy as np

from .errors import GL_INVALID_OPERATION
from .constants import (
    GL_ALPHA, GL_ALPHA_INTEGER, GL_BGR, GL_BGRA, GL_BGRA_INTEGER, GL_BGR_INTEGER, GL_BITMAP,
    GL_BLUE, GL_BLUE_INTEGER, GL_BYTE, GL_COLOR_INDEX, GL_DEPTH_COMPONENT, GL_DOUBLE, GL_FLOAT,
    GL_GREEN, GL_GREEN_INTEGER, GL_HALF_FLOAT, GL_INT, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RED,
    GL_RED_INTEGER, GL_RG, GL_RGB, GL_RGB16F, GL_RGB16I, GL_RGB16UI, GL_RGB32F, GL_RGB32I,
    GL_RGB32UI, GL_RGB8I, GL_RGB8UI, GL_RGB9_E5, GL_RGBA, GL_RGBA16F, GL_RGBA16I, GL_RGBA16UI,
    GL_RGBA32F, GL_RGBA32I, GL_RGBA32UI, GL_RGBA8I, GL_RGBA8UI, GL_RGBA_INTEGER, GL_RGB_INTEGER,
    GL_RG_INTEGER, GL_SHORT, GL_STENCIL_INDEX, GL_TEXTURE0, GL_TEXTURE_1D, GL_TEXTURE_2D,
    GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_DEPTH,
    GL_TEXTURE_ENV_COLOR, GL_TEXTURE_HEIGHT, GL_TEXTURE_LOD_BIAS, GL_TEXTURE_MAX_LOD,
    GL_TEXTURE_MIN_LOD, GL_TEXTURE_PRIORITY, GL_TEXTURE_WIDTH, GL_UNSIGNED_BYTE,
    GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_INT,
    GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV, GL_UNSIGNED_INT_8_8_8_8,
    GL_UNSIGNED_INT_8_8_8_8_REV, GL_UNSIGNED_SHORT, GL_UNSIGNED_SHORT_1_5_5_5_REV,
    GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1,
    GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV,
)

__all__ = []


def _export(func):
    __all__.append(func.__name__)
    return func


def _now():
    """The TextureState for a command that is not compiled (None inside
    glBegin/glEnd, after recording GL_INVALID_OPERATION)."""
    state = _gl._ctx.state
    if state.asm.mode is not None:
        state.error(GL_INVALID_OPERATION)
        return None
    return state.textures


def _names(values):
    if isinstance(values, (int, np.integer)):
        return [int(values)]
    return [int(v) for v in np.ravel(np.asarray(values))]


def _values(params, n=4):
    if isinstance(params, (int, float, np.number)):
        return (float(params),)
    if isinstance(params, ctypes.Array):
        return tuple(float(v) for v in params)
    return tuple(float(v) for v in np.ravel(np.asarray(params, np.float64)))


def _int_color(v):
    """INT_TO_FLOAT (macros.h): a GLint color component as Mesa normalizes it.
    ((2.0F * I + 1.0F) * (1.0F / 4294967294.0)): the sum in GLfloat, which
    rounds it once |I| passes 2^23 (fuzz seed 6023), the product in double."""
    f = np.float32(np.float32(2.0) * np.float32(v) + np.float32(1.0))
    return float(np.float32(float(f) * (1.0 / 4294967294.0)))


def _shaped(values, dtype):
    out = np.array(values, dtype)
    return out[0] if len(out) == 1 else out


# -- objects ------------------------------------------------------------------------
@_export
def glGenTextures(n, textures=None):
    if int(n) < 0:
        raise ValueError("negative dimensions are not allowed")  # PyOpenGL's output array
    t = _now()
    if t is None:
        return None
    names = t.gen(int(n))
    if textures is not None:
        np.asarray(textures).reshape(-1)[:len(names)] = names
    if n == 1 and names:
        return np.uint32(names[0])
    return np.array(names, np.uint32)


@_export
def glDeleteTextures(size, array=None):
    t = _now()
    if t is None:
        return
    names = _names(size if array is None else array)
    count = len(names) if array is None else int(size)
    t.delete(names[:max(count, 0)], count)


@_export
def glIsTexture(texture):
    t = _now()
    if t is None:
        return 0
    return 1 if t.is_texture(int(texture)) else 0


@_export
def glAreTexturesResident(*args):
    """PyOpenGL's forms (GL/exceptional.py): (textures), (n, textures),
    (textures, residences) or (n, textures, residences); the residences
    array comes back.  Mesa leaves it untouched and answers GL_TRUE (every
    texture is resident), and PyOpenGL then sets it to ones -- for two
    textures or more: for one, PyOpenGL's result comes back zero."""
    output = None
    if len(args) == 1:
        names = _names(args[0])
    elif len(args) == 2:
        if isinstance(args[0], (int, np.integer)):
            names = _names(args[1])[:int(args[0])]
        else:
            names, output = _names(args[0]), args[1]
    elif len(args) == 3:
        names, output = _names(args[1])[:int(args[0])], args[2]
    else:
        raise TypeError("Expected 1 to 3 arguments to glAreTexturesResident")
    if output is None:
        output = np.zeros(len(names), np.uint8)
    else:
        output = np.ascontiguousarray(output, np.uint8)
    t = _now()
    if t is None:
        return output
    ok, _ = t.are_resident(names)
    if ok and len(names) > 1:
        output[:] = 1
    return output


@_export
def glPrioritizeTextures(n, textures, priorities=None):
    if priorities is None:  # glPrioritizeTextures(textures, priorities)
        textures, priorities = n, textures
        names = _names(textures)
    else:
        names = _names(textures)[:int(n)] if int(n) >= 0 else None  # (None: an error)
    _gl._s.prioritize_textures(None if names is None else tuple(names),
                               _values(priorities)[:len(names or ())])


@_export
def glBindTexture(target, texture):
    _gl._s.bind_texture(int(target), int(texture))


@_export
def glActiveTexture(texture):
    _gl._s.active_texture(int(texture))


# -- images ------------------------------------------------------------------------------
def _pyopengl_transfer_mode(rank):
    """What PyOpenGL's image converters do to the PACK state before every
    image call (images.setupDefaultTransferMode, rankPacking): see
    _setup_pixel_read.  Not inside glBegin/glEnd, where Mesa refuses
    glPixelStorei."""
    state = _gl._ctx.state
    if state.asm.mode is None:
        _setup_pixel_read(state.raster, rank)


def _pixels(data, width, height, depth, format, type_, dims, name):
    """The image read now (as GL reads it at the call: a display list keeps
    these bytes), with the unpack state in force."""
    from . import pixels
    state = _gl._ctx.state
    _pyopengl_transfer_mode(dims + 1)
    # PyOpenGL's ImageInputConverter sizes the pixels from the type before
    # GL sees the call: a type it does not know is its KeyError.
    _IMAGE_DTYPES[int(type_)]
    from .constants import GL_PIXEL_UNPACK_BUFFER
    from .buffers import PixelBufferError
    buf = state.buffers.bound[GL_PIXEL_UNPACK_BUFFER]
    if data is None and buf is None:
        return None
    store = state.raster.pixel_store[1]
    try:
        need = pixels.image_size(width, height, depth, format, type_, store, dims)
    except (KeyError, ValueError):
        return None  # an invalid format or type: the state reports it, reading nothing
    if buf is not None and (data is None or isinstance(data, ctypes.c_void_p)):
        # An offset into the pixel unpack buffer (None or a ctypes.c_void_p:
        # PyOpenGL's image converter takes an int as pixel data).  Past its
        # end, or mapped: GL_INVALID_OPERATION once the call is known valid
        # (Mesa's _mesa_validate_pbo_access).
        offset = (data.value or 0) if data is not None else 0
        if buf.mapped or offset + need > len(buf.data):
            return PixelBufferError(name), store
        return bytes(buf.data[offset:offset + need]), store
    try:
        raw = pixels._client_bytes(data, need, type_, name)
    except ValueError as short:
        # Too few bytes for the image: raised once the call is known valid
        # (texture.py), as Mesa checks the call before it reads the pixels.
        return short, store
    if raw is None:
        return None
    return bytes(raw[:need]), store


@_export
def glTexImage1D(target, level, internalformat, width, border, format, type, pixels):
    data = _pixels(pixels, width, 1, 1, format, type, 1, "glTexImage1D")
    _gl._s.tex_image(1, int(target), int(level), int(internalformat), int(width), 1, 1,
                     int(border), int(format), int(type), data)


@_export
def glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels):
    data = _pixels(pixels, width, height, 1, format, type, 2, "glTexImage2D")
    _gl._s.tex_image(2, int(target), int(level), int(internalformat), int(width), int(height),
                     1, int(border), int(format), int(type), data)


@_export
def glTexImage3D(target, level, internalformat, width, height, depth, border, format, type,
                 pixels):
    data = _pixels(pixels, width, height, depth, format, type, 3, "glTexImage3D")
    _gl._s.tex_image(3, int(target), int(level), int(internalformat), int(width), int(height),
                     int(depth), int(border), int(format), int(type), data)


@_export
def glTexSubImage1D(target, level, xoffset, width, format, type, pixels):
    data = _pixels(pixels, width, 1, 1, format, type, 1, "glTexSubImage1D")
    _gl._s.tex_sub_image(1, int(target), int(level), (int(xoffset),), (int(width),),
                         int(format), int(type), data)


@_export
def glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels):
    data = _pixels(pixels, width, height, 1, format, type, 2, "glTexSubImage2D")
    _gl._s.tex_sub_image(2, int(target), int(level), (int(xoffset), int(yoffset)),
                         (int(width), int(height)), int(format), int(type), data)


@_export
def glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format,
                    type, pixels):
    data = _pixels(pixels, width, height, depth, format, type, 3, "glTexSubImage3D")
    _gl._s.tex_sub_image(3, int(target), int(level), (int(xoffset), int(yoffset), int(zoffset)),
                         (int(width), int(height), int(depth)), int(format), int(type), data)


@_export
def glCopyTexImage1D(target, level, internalformat, x, y, width, border):
    _gl._s.copy_tex_image(1, int(target), int(level), int(internalformat), int(x), int(y),
                          int(width), 1, int(border))


@_export
def glCopyTexImage2D(target, level, internalformat, x, y, width, height, border):
    _gl._s.copy_tex_image(2, int(target), int(level), int(internalformat), int(x), int(y),
                          int(width), int(height), int(border))


@_export
def glCopyTexSubImage1D(target, level, xoffset, x, y, width):
    _gl._s.copy_tex_sub_image(1, int(target), int(level), (int(xoffset),), int(x), int(y),
                              int(width), 1)


@_export
def glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height):
    _gl._s.copy_tex_sub_image(2, int(target), int(level), (int(xoffset), int(yoffset)), int(x),
                              int(y), int(width), int(height))


@_export
def glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height):
    _gl._s.copy_tex_sub_image(3, int(target), int(level),
                              (int(xoffset), int(yoffset), int(zoffset)), int(x), int(y),
                              int(width), int(height))


# PyOpenGL's image tables (OpenGL/GL/images.py, as OpenGL.GL loads them): the
# components of each format, the array dtype of each type, and the packed
# types whose pixel is one element (with the components they hold).
_COMPONENTS = {GL_COLOR_INDEX: 1, GL_STENCIL_INDEX: 1, GL_DEPTH_COMPONENT: 1, GL_RED: 1,
               GL_GREEN: 1, GL_BLUE: 1, GL_ALPHA: 1, GL_RGB: 3, GL_RGBA: 4, GL_LUMINANCE: 1,
               GL_LUMINANCE_ALPHA: 2, GL_BITMAP: 1, GL_BGR: 3, GL_BGRA: 4, GL_RG: 2,
               GL_RG_INTEGER: 2, GL_RGBA32F: 4, GL_RGB32F: 3, GL_RGBA16F: 4, GL_RGB16F: 3,
               GL_RGB9_E5: 3, GL_RGBA32UI: 4, GL_RGB32UI: 3, GL_RGBA16UI: 4, GL_RGB16UI: 3,
               GL_RGBA8UI: 4, GL_RGB8UI: 3, GL_RGBA32I: 4, GL_RGB32I: 3, GL_RGBA16I: 4,
               GL_RGB16I: 3, GL_RGBA8I: 4, GL_RGB8I: 3, GL_RED_INTEGER: 1, GL_GREEN_INTEGER: 1,
               GL_BLUE_INTEGER: 1, GL_ALPHA_INTEGER: 1, GL_RGB_INTEGER: 3, GL_RGBA_INTEGER: 4,
               GL_BGR_INTEGER: 3, GL_BGRA_INTEGER: 4}
_IMAGE_DTYPES = {GL_BYTE: "i1", GL_UNSIGNED_BYTE: "u1", GL_SHORT: "<i2", GL_UNSIGNED_SHORT: "<u2",
                 GL_INT: "<i4", GL_UNSIGNED_INT: "<u4", GL_FLOAT: "<f4", GL_DOUBLE: "<f8",
                 GL_HALF_FLOAT: "<f2", GL_BITMAP: "u1", GL_UNSIGNED_BYTE_3_3_2: "u1",
                 GL_UNSIGNED_SHORT_4_4_4_4: "<u2", GL_UNSIGNED_SHORT_5_5_5_1: "<u2",
                 GL_UNSIGNED_INT_8_8_8_8: "<u4", GL_UNSIGNED_INT_10_10_10_2: "<u4",
                 GL_UNSIGNED_BYTE_2_3_3_REV: "u1", GL_UNSIGNED_SHORT_5_6_5: "<u2",
                 GL_UNSIGNED_SHORT_5_6_5_REV: "<u2", GL_UNSIGNED_SHORT_4_4_4_4_REV: "<u2",
                 GL_UNSIGNED_SHORT_1_5_5_5_REV: "<u2", GL_UNSIGNED_INT_8_8_8_8_REV: "<u4",
                 GL_UNSIGNED_INT_2_10_10_10_REV: "<u4"}
_TIGHT_PACK = {GL_UNSIGNED_BYTE_3_3_2: 3, GL_UNSIGNED_BYTE_2_3_3_REV: 3,
               GL_UNSIGNED_SHORT_4_4_4_4: 4, GL_UNSIGNED_SHORT_4_4_4_4_REV: 4,
               GL_UNSIGNED_SHORT_5_5_5_1: 4, GL_UNSIGNED_SHORT_1_5_5_5_REV: 4,
               GL_UNSIGNED_SHORT_5_6_5: 3, GL_UNSIGNED_SHORT_5_6_5_REV: 3,
               GL_UNSIGNED_INT_8_8_8_8: 4, GL_UNSIGNED_INT_8_8_8_8_REV: 4,
               GL_UNSIGNED_INT_10_10_10_2: 4, GL_UNSIGNED_INT_2_10_10_10_REV: 4, GL_BITMAP: 8}
_RANK_PACKING = {4: (7,), 3: (6, 3, 7), 2: (2, 5, 7), 1: (4, 7)}  # pack store slots reset


def _setup_pixel_read(store, rank):
    """images.SetupPixelRead's glPixelStorei calls: SWAP_BYTES and LSB_FIRST
    off, then rankPacking(rank) (each rank resets its own entries only)."""
    pack = list(store.pixel_store[0])
    pack[0] = pack[1] = 0
    for slot in _RANK_PACKING[rank]:
        pack[slot] = 1 if slot == 7 else 0
    store.pixel_store[0] = tuple(pack)


@_export
def glGetTexImage(target, level, format, type, array=None, outputType=bytes):
    """PyOpenGL's (OpenGL/GL/images.py): without ``array``, the level's size
    read with glGetTexLevelParameteriv (width; height unless the target is
    GL_TEXTURE_1D; depth unless it is GL_TEXTURE_2D), the PACK store set as
    SetupPixelRead sets it and a zero array of shape (width[, height[,
    depth]][, components]) (PyOpenGL's dimension order) filled with the
    pixels GL writes; with ``array``, that array (a converted copy when its
    dtype differs) with the store as it is.  GL_UNSIGNED_BYTE gives the
    bytes unless ``outputType`` is not bytes."""
    dtype = np.dtype(_IMAGE_DTYPES[type])  # (PyOpenGL's KeyError for other types)
    t = _now()
    if t is None:
        return None
    state = _gl._ctx.state
    target, level, format, type = int(target), int(level), int(format), int(type)
    from .constants import GL_PIXEL_PACK_BUFFER
    buffer = state.buffers.bound[GL_PIXEL_PACK_BUFFER]
    if buffer is not None and isinstance(array, (int, ctypes.c_void_p)):
        # An offset into the pixel pack buffer (returned, as PyOpenGL does).
        offset = array.value or 0 if isinstance(array, ctypes.c_void_p) else int(array)
        store = buffer.data[offset:]
        data = t.get_tex_image(target, level, format, type, into=store.tobytes(),
                               limit=None if buffer.mapped else len(store))
        if data:
            n = min(len(data), len(store))
            store[:n] = np.frombuffer(data, np.uint8, n)
        return array
    if array is None:
        dims = []
        for pname, skip in ((GL_TEXTURE_WIDTH, None), (GL_TEXTURE_HEIGHT, GL_TEXTURE_1D),
                            (GL_TEXTURE_DEPTH, GL_TEXTURE_2D)):
            if skip is not None and target == skip:
                break
            value = t.level_parameter(target, level, pname)
            if value is None:
                if fixedfunc_checking():
                    return None  # PyOpenGL's raw call raised here
                value = (0,)
            dims.append(int(value[0]) & 0xFFFFFFFF)
        _setup_pixel_read(state.raster, len(dims) + 1)
        count = _COMPONENTS.get(format)
        if count is None:
            raise ValueError(f"Unrecognised image format: {format!r}")
        if count > 1:
            if type not in _TIGHT_PACK:
                dims.append(count)
            elif _TIGHT_PACK[type] < count:
                raise ValueError(f"Image type: {type} supports {_TIGHT_PACK[type]} "
                                 f"components, but format {format} requires {count} components")
        array = np.zeros(dims, dtype)
    elif isinstance(array, int):
        data = t.get_tex_image(target, level, format, type)
        if data:
            ctypes.memmove(array, data, len(data))
        return array
    else:
        from .pixelrect import _output_array
        array = _output_array(array, dtype, "glGetTexImage")
    buf = array.reshape(-1).view(np.uint8)
    data = t.get_tex_image(target, level, format, type, into=buf.tobytes())
    if data:
        if len(data) > buf.size:  # (nothing written: GL would write past the array)
            raise ValueError(f"glGetTexImage: the array holds {buf.size} bytes, but the image "
                             f"needs {len(data)} bytes with this level, format, type and pack "
                             f"store")
        buf[:len(data)] = np.frombuffer(data, np.uint8)
    if outputType is bytes and type == GL_UNSIGNED_BYTE:
        return array.tobytes()
    return array


def fixedfunc_checking():
    import fixedfunc
    return fixedfunc.ERROR_CHECKING


@_export
def glGetTexLevelParameteriv(target, level, pname, params=None):
    t = _now()
    if t is None:
        return None
    values = t.level_parameter(int(target), int(level), int(pname))
    return None if values is None else _gl._fill(params, _shaped(values, np.int32))


@_export
def glGetTexLevelParameterfv(target, level, pname, params=None):
    t = _now()
    if t is None:
        return None
    values = t.level_parameter(int(target), int(level), int(pname))
    return None if values is None else _gl._fill(params, _shaped(values, np.float32))


# -- compressed images (GL 1.3) --------------------------------------------------------------
def _compressed_data(data):
    """The data's bytes and PyOpenGL's imageSize (ArrayDatatype.arrayByteCount).
    With a pixel unpack buffer bound, None is its offset 0 (PyOpenGL's
    imageSize 0): b"", or a PixelBufferError when the buffer is mapped."""
    if data is None:
        from .constants import GL_PIXEL_UNPACK_BUFFER
        from .buffers import PixelBufferError
        buf = _gl._ctx.state.buffers.bound[GL_PIXEL_UNPACK_BUFFER]
        if buf is not None:
            return (PixelBufferError("glCompressedTexImage") if buf.mapped else b""), 0
        return None, 0
    if isinstance(data, (bytes, bytearray, memoryview)):
        raw = bytes(data)
    elif isinstance(data, ctypes.Array):
        raw = ctypes.string_at(ctypes.addressof(data), ctypes.sizeof(data))
    else:
        raw = np.ascontiguousarray(data).tobytes()
    return raw, len(raw)


@_export
def glCompressedTexImage1D(target, level, internalformat, width, border, data):
    raw, size = _compressed_data(data)
    _gl._s.compressed_tex_image(1, int(target), int(level), int(internalformat), int(width), 1,
                                1, int(border), size, raw)


@_export
def glCompressedTexImage2D(target, level, internalformat, width, height, border, data):
    raw, size = _compressed_data(data)
    _gl._s.compressed_tex_image(2, int(target), int(level), int(internalformat), int(width),
                                int(height), 1, int(border), size, raw)


@_export
def glCompressedTexImage3D(target, level, internalformat, width, height, depth, border, data):
    raw, size = _compressed_data(data)
    _gl._s.compressed_tex_image(3, int(target), int(level), int(internalformat), int(width),
                                int(height), int(depth), int(border), size, raw)


@_export
def glCompressedTexSubImage1D(target, level, xoffset, width, format, data):
    raw, size = _compressed_data(data)
    _gl._s.compressed_tex_sub_image(1, int(target), int(level), (int(xoffset), 0, 0),
                                    (int(width), 1, 1), int(format), size, raw)


@_export
def glCompressedTexSubImage2D(target, level, xoffset, yoffset, width, height, format, data):
    raw, size = _compressed_data(data)
    _gl._s.compressed_tex_sub_image(2, int(target), int(level), (int(xoffset), int(yoffset), 0),
                                    (int(width), int(height), 1), int(format), size, raw)


@_export
def glCompressedTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth,
                              format, data):
    raw, size = _compressed_data(data)
    _gl._s.compressed_tex_sub_image(3, int(target), int(level),
                                    (int(xoffset), int(yoffset), int(zoffset)),
                                    (int(width), int(height), int(depth)), int(format), size, raw)


@_export
def glGetCompressedTexImage(target, level, img=None):
    """PyOpenGL's: the image goes into ``img`` (when given); the result is
    the C function's, None."""
    t = _now()
    if t is None:
        return None
    from .constants import GL_PIXEL_PACK_BUFFER
    buf = _gl._ctx.state.buffers.bound[GL_PIXEL_PACK_BUFFER]
    if buf is not None:
        # Into the pixel pack buffer at a ctypes.c_void_p offset; anything
        # else is an array whose address is past its end (Mesa's
        # getcompressedteximage_error_check: GL_INVALID_OPERATION, as mapped).
        data = t.get_compressed_tex_image(int(target), int(level))
        if data is None:
            return None
        offset = (img.value or 0) if isinstance(img, ctypes.c_void_p) else None
        if offset is None or buf.mapped or offset + len(data) > len(buf.data):
            _gl._ctx.state.error(GL_INVALID_OPERATION)
            return None
        buf.data[offset:offset + len(data)] = np.frombuffer(data, np.uint8)
        return None
    data = t.get_compressed_tex_image(int(target), int(level))
    if data is not None and img is not None:
        buf = np.asarray(img).reshape(-1).view(np.uint8)
        buf[:len(data)] = np.frombuffer(data, np.uint8)[:buf.size]
    return None


# -- parameters ------------------------------------------------------------------------
_COLOR_PNAMES = (GL_TEXTURE_BORDER_COLOR,)


def _int_pnames():
    from .texture import _INT_PNAMES
    return _INT_PNAMES


def _round_half_away(v):
    """_mesa_TexParameterf's float to int: (GLint) (param +/- 0.5), clamped."""
    v = float(v)
    if v != v:
        return -2 ** 31
    if v > 0:
        return 2 ** 31 - 1 if v > 2147483647.0 else int(v + 0.5)
    return -2 ** 31 if v < -2147483648.0 else int(v - 0.5)


def _padded(values, n=4):
    return tuple(values[:n]) + (0.0,) * (n - len(values))


@_export
def glTexParameterf(target, pname, param):
    if pname in _COLOR_PNAMES:
        params = ()  # Mesa: GL_INVALID_ENUM (a non-scalar pname)
    elif pname in _int_pnames():
        params = (_round_half_away(param),)
    else:
        params = (float(param),)
    _gl._s.tex_parameter(int(target), int(pname), params)


@_export
def glTexParameteri(target, pname, param):
    params = () if pname in _COLOR_PNAMES else (int(param),)
    _gl._s.tex_parameter(int(target), int(pname), params)


@_export
def glTexParameterfv(target, pname, params):
    values = _values(params)
    if pname in _COLOR_PNAMES:
        values = _padded(values)
    _gl._s.tex_parameter(int(target), int(pname), values)


@_export
def glTexParameteriv(target, pname, params):
    values = tuple(int(v) for v in _values(params))
    if pname in _COLOR_PNAMES:
        _gl._s.tex_parameter(int(target), int(pname),
                             tuple(_int_color(v) for v in _padded(values)))
    else:
        _gl._s.tex_parameter(int(target), int(pname), values)


@_export
def glTexParameter(target, pname, parameter):
    """PyOpenGL's (GL/exceptional.py): glTexParameterf for a float,
    glTexParameteri for an int, glTexParameterfv otherwise."""
    if isinstance(parameter, float):
        return glTexParameterf(target, pname, parameter)
    if isinstance(parameter, int):
        return glTexParameteri(target, pname, parameter)
    return glTexParameterfv(target, pname, parameter)


def _float_to_int(v):
    """FLOAT_TO_INT (macros.h): a color component as a normalized GLint."""
    return int(2147483647.0 * float(v))


def _lclampf(v):
    """texparam.c's LCLAMPF: lroundf within the GLint range."""
    v = float(np.float32(v))
    if not v > -2147483648.0:
        return -2 ** 31
    if v >= 2147483647.0:
        return 2 ** 31 - 1
    return int(v + 0.5) if v >= 0 else -int(-v + 0.5)


# glGetTexParameteriv's conversions of the float state (get_tex_parameteriv)
_GET_INT = {GL_TEXTURE_BORDER_COLOR: _float_to_int, GL_TEXTURE_PRIORITY: _float_to_int,
            GL_TEXTURE_MIN_LOD: _lclampf, GL_TEXTURE_MAX_LOD: _lclampf,
            GL_TEXTURE_LOD_BIAS: _lclampf}


@_export
def glGetTexParameterfv(target, pname, params=None):
    t = _now()
    if t is None:
        return None
    values = t.get_tex_parameter(int(target), int(pname))
    return None if values is None else _gl._fill(params, _shaped(values, np.float32))


@_export
def glGetTexParameteriv(target, pname, params=None):
    t = _now()
    if t is None:
        return None
    values = t.get_tex_parameter(int(target), int(pname))
    if values is None:
        return None
    convert = _GET_INT.get(int(pname), int)
    return _gl._fill(params, _shaped([convert(v) for v in values], np.int32))


# -- environments --------------------------------------------------------------------
@_export
def glTexEnvf(target, pname, param):
    _gl._s.tex_env(int(target), int(pname), (float(param),))


@_export
def glTexEnvi(target, pname, param):
    _gl._s.tex_env(int(target), int(pname), (float(int(param)),))


@_export
def glTexEnvfv(target, pname, params):
    _gl._s.tex_env(int(target), int(pname), _values(params))


@_export
def glTexEnviv(target, pname, params):
    values = tuple(int(v) for v in _values(params))
    if pname == GL_TEXTURE_ENV_COLOR:
        _gl._s.tex_env(int(target), int(pname), tuple(_int_color(v) for v in values))
    else:
        _gl._s.tex_env(int(target), int(pname), tuple(float(v) for v in values))


@_export
def glGetTexEnvfv(target, pname, params=None):
    t = _now()
    if t is None:
        return None
    values = t.get_tex_env(int(target), int(pname))
    return None if values is None else _gl._fill(params, _shaped(values, np.float32))


@_export
def glGetTexEnviv(target, pname, params=None):
    t = _now()
    if t is None:
        return None
    values = t.get_tex_env(int(target), int(pname))
    if values is None:
        return None
    if pname == GL_TEXTURE_ENV_COLOR:
        values = [_float_to_int(v) for v in values]
    else:
        values = [int(v) for v in values]
    return _gl._fill(params, _shaped(values, np.int32))


# -- coordinate generation -------------------------------------------------------------
@_export
def glTexGenf(coord, pname, param):
    _gl._s.tex_gen(int(coord), int(pname), (float(param),))


@_export
def glTexGeni(coord, pname, param):
    _gl._s.tex_gen(int(coord), int(pname), (float(int(param)),))


@_export
def glTexGenfv(coord, pname, params):
    _gl._s.tex_gen(int(coord), int(pname), _values(params))


@_export
def glTexGeniv(coord, pname, params):
    _gl._s.tex_gen(int(coord), int(pname), tuple(float(int(v)) for v in _values(params)))


@_export
def glGetTexGenfv(coord, pname, params=None):
    t = _now()
    if t is None:
        return None
    values = t.get_tex_gen(int(coord), int(pname))
    return None if values is None else _gl._fill(params, _shaped(values, np.float32))


@_export
def glGetTexGeniv(coord, pname, params=None):
    t = _now()
    if t is None:
        return None
    values = t.get_tex_gen(int(coord), int(pname))
    return None if values is None else _gl._fill(params, _shaped([int(v) for v in values],
                                                                 np.int32))


@_export
def glGetTexGendv(coord, pname, params=None):
    t = _now()
    if t is None:
        return None
    values = t.get_tex_gen(int(coord), int(pname))
    return None if values is None else _gl._fill(params, _shaped(values, np.float64))


def _named(func, name):
    """``func`` under another GL name (gl._alias, which this module cannot
    reach at import: fixedfunc.gl imports it)."""
    clone = type(func)(func.__code__.replace(co_name=name), func.__globals__, name,
                       func.__defaults__, func.__closure__)
    clone.__qualname__ = name
    clone.__doc__ = func.__doc__
    return clone


glTexGend = _named(glTexGenf, "glTexGend")
glTexGendv = _named(glTexGenfv, "glTexGendv")
__all__ += ["glTexGend", "glTexGendv"]


# -- glGet ------------------------------------------------------------------------------
def _register_queries():
    """The texture state glGet reads (Mesa's get_hash_params.py): the
    active unit's bindings and enables, GL_ACTIVE_TEXTURE."""
    from . import queries, texture as T

    def binding(target):
        return lambda s: (s.textures.unit.bound[target].name,)

    def enabled(cap):
        return lambda s: (s.textures.is_enabled(cap, "glGet"),)
    entries = {"GL_ACTIVE_TEXTURE": ("e", lambda s: (GL_TEXTURE0 + s.textures.active,))}
    for name, target in (("GL_TEXTURE_BINDING_1D", GL_TEXTURE_1D),
                         ("GL_TEXTURE_BINDING_2D", GL_TEXTURE_2D),
                         ("GL_TEXTURE_BINDING_3D", GL_TEXTURE_3D),
                         ("GL_TEXTURE_BINDING_CUBE_MAP", GL_TEXTURE_CUBE_MAP)):
        entries[name] = ("i", binding(target))
    for cap in T.TEXTURE_CAPS:
        entries[cap] = ("b", enabled(cap))

    def fixed_only(getter, zeros):
        """EXTRA_VALID_TEXTURE_UNIT: GL_INVALID_OPERATION past the
        fixed-function units (PyOpenGL's output then stays zero)."""
        def get(s):
            if s.textures.active >= T.MAX_TEXTURE_UNITS:
                s.error(GL_INVALID_OPERATION)
                return zeros
            return getter(s)
        return get
    entries["GL_NUM_COMPRESSED_TEXTURE_FORMATS"] = ("i", lambda s: (len(T.COMPRESSED_FORMATS),))
    entries["GL_COMPRESSED_TEXTURE_FORMATS"] = ("i", lambda s: T.COMPRESSED_FORMATS)
    entries["GL_TEXTURE_MATRIX"] = ("m", fixed_only(lambda s: s.texture.top, (0.0,) * 16))
    entries["GL_TEXTURE_STACK_DEPTH"] = ("i", fixed_only(lambda s: (s.texture.depth,), (0,)))
    queries.register(entries)


_register_queries()


# -- PyOpenGL's typed image functions (OpenGL/GL/images.py typedImageFunction) -------------
# glTexImage2Dub(target, level, internalformat, border, format, pixels): the
# pixels converted to the suffix's array type, the sizes taken from the
# array's dimensions as PyOpenGL's array handlers give them (width first:
# an (a, b, c) numpy array is a wide, b high), the type implied.
_TYPED = (("b", GL_BYTE, np.int8), ("f", GL_FLOAT, np.float32), ("i", GL_INT, np.int32),
          ("s", GL_SHORT, np.int16), ("ub", GL_UNSIGNED_BYTE, np.uint8),
          ("ui", GL_UNSIGNED_INT, np.uint32), ("us", GL_UNSIGNED_SHORT, np.uint16))


def _typed_array(pixels, dtype):
    return np.ascontiguousarray(np.asarray(pixels, dtype))


def _typed_functions():
    made = {}
    for suffix, gltype, dtype in _TYPED:
        def tex_image_1d(target, level, internalformat, border, format, pixels,
                         _t=gltype, _d=dtype):
            a = _typed_array(pixels, _d)
            return glTexImage1D(target, level, internalformat, a.shape[0], border, format, _t, a)

        def tex_image_2d(target, level, internalformat, border, format, pixels,
                         _t=gltype, _d=dtype):
            a = _typed_array(pixels, _d)
            return glTexImage2D(target, level, internalformat, a.shape[0], a.shape[1], border,
                                format, _t, a)

        def tex_image_3d(target, level, internalformat, border, format, pixels,
                         _t=gltype, _d=dtype):
            a = _typed_array(pixels, _d)
            return glTexImage3D(target, level, internalformat, a.shape[0], a.shape[1],
                                a.shape[2], border, format, _t, a)

        def sub_image_1d(target, level, xoffset, format, pixels, _t=gltype, _d=dtype):
            a = _typed_array(pixels, _d)
            return glTexSubImage1D(target, level, xoffset, a.shape[0], format, _t, a)

        def sub_image_2d(target, level, xoffset, yoffset, format, pixels, _t=gltype, _d=dtype):
            a = _typed_array(pixels, _d)
            return glTexSubImage2D(target, level, xoffset, yoffset, a.shape[0], a.shape[1],
                                   format, _t, a)

        def sub_image_3d(target, level, xoffset, yoffset, zoffset, format, pixels, _t=gltype,
                         _d=dtype):
            a = _typed_array(pixels, _d)
            return glTexSubImage3D(target, level, xoffset, yoffset, zoffset, a.shape[0],
                                   a.shape[1], a.shape[2], format, _t, a)

        def get_image(target, level, format, type=gltype, array=None, outputType=bytes):
            return glGetTexImage(target, level, format, type, array, outputType)

        for base, func in (("glTexImage1D", tex_image_1d), ("glTexImage2D", tex_image_2d),
                           ("glTexImage3D", tex_image_3d), ("glTexSubImage1D", sub_image_1d),
                           ("glTexSubImage2D", sub_image_2d), ("glTexSubImage3D", sub_image_3d),
                           ("glGetTexImage", get_image)):
            name = base + suffix
            made[name] = _named(func, name)
    for name in ("glGetTexImaged",):  # (PyOpenGL also has a GLdouble read-back)
        def get_image_d(target, level, format, type=GL_DOUBLE, array=None, outputType=bytes):
            return glGetTexImage(target, level, format, type, array, outputType)
        made[name] = _named(get_image_d, name)
    return made


_TYPED_FUNCTIONS = _typed_functions()
globals().update(_TYPED_FUNCTIONS)
__all__ += sorted(_TYPED_FUNCTIONS)


from . import gl as _gl  # noqa: E402  (at the bottom: gl re-exports this module)
