"""Pixel transfer for textures: glTexImage*'s unpacking and glGetTexImage's packing.

fixedfunc keeps each texture image in a core-profile texture.  Core has no
ALPHA, LUMINANCE, LUMINANCE_ALPHA or INTENSITY, so those are stored in a
RED- or RG-family texture and read through GL_TEXTURE_SWIZZLE_* (see
:func:`swizzle`).  This module hands core the data that puts into those
channels what Mesa's compatibility profile stores for the legacy format:

- the client's pixels are rearranged in their *raw* type (numpy indexing on
  the component axis, the constants 0 and 1 as that type spells them), and
  core converts the type itself, so rounding stays Mesa's own
  (_mesa_format_convert / _mesa_swizzle_and_convert, format_utils.c);
- client formats core accepts pass through as they are where core's reading
  of them gives the storage's channels (core extracts R from RGBA data);
- packed types whose alpha an ALPHA or LUMINANCE_ALPHA storage needs are
  unpacked on the CPU to what Mesa's own intermediate holds: ubyte
  (_mesa_unpack_ubyte_rgba_row) for storage of 8 bits or less, float
  (_mesa_unpack_rgba_row) for wider storage -- _mesa_format_convert's choice.

glPixelStore's state comes as raster.py keeps it: (swap_bytes, lsb_first,
row_length, image_height, skip_pixels, skip_rows, skip_images, alignment),
applied as Mesa's _mesa_image_offset / _mesa_image_row_stride /
_mesa_image_image_stride do (image.c).

Validation follows texture_error_check (teximage.c): first
:func:`check_format_type` (_mesa_error_check_format_and_type, glformats.c),
then :func:`base_internal_format` (None: GL_INVALID_VALUE), then
:func:`check_internal_with_format` (texture_formats_agree).
"""
import ctypes

import numpy as np

from .constants import (
    GL_ABGR_EXT, GL_ALPHA, GL_ALPHA12, GL_ALPHA16, GL_ALPHA16F_ARB, GL_ALPHA32F_ARB, GL_ALPHA4,
    GL_ALPHA8, GL_BGR, GL_BGRA, GL_BITMAP, GL_BLUE, GL_BYTE, GL_COLOR_INDEX, GL_COMPRESSED_ALPHA,
    GL_COMPRESSED_INTENSITY, GL_COMPRESSED_LUMINANCE, GL_COMPRESSED_LUMINANCE_ALPHA,
    GL_COMPRESSED_RED, GL_COMPRESSED_RED_RGTC1, GL_COMPRESSED_RG, GL_COMPRESSED_RGB,
    GL_COMPRESSED_RGBA, GL_COMPRESSED_RGBA_BPTC_UNORM, GL_COMPRESSED_RGBA_FXT1_3DFX,
    GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT,
    GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, GL_COMPRESSED_RGB_BPTC_SIGNED_FLOAT,
    GL_COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT, GL_COMPRESSED_RGB_FXT1_3DFX,
    GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RG_RGTC2, GL_COMPRESSED_SIGNED_RED_RGTC1,
    GL_COMPRESSED_SIGNED_RG_RGTC2, GL_COMPRESSED_SLUMINANCE, GL_COMPRESSED_SLUMINANCE_ALPHA,
    GL_COMPRESSED_SRGB, GL_COMPRESSED_SRGB_ALPHA, GL_COMPRESSED_SRGB_ALPHA_BPTC_UNORM,
    GL_DEPTH24_STENCIL8, GL_DEPTH32F_STENCIL8, GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16,
    GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32, GL_DEPTH_STENCIL, GL_FLOAT,
    GL_FLOAT_32_UNSIGNED_INT_24_8_REV, GL_GREEN, GL_HALF_FLOAT, GL_HALF_FLOAT_OES, GL_INT,
    GL_INTENSITY, GL_INTENSITY12, GL_INTENSITY16, GL_INTENSITY16F_ARB, GL_INTENSITY32F_ARB,
    GL_INTENSITY4, GL_INTENSITY8, GL_LUMINANCE, GL_LUMINANCE12, GL_LUMINANCE12_ALPHA12,
    GL_LUMINANCE12_ALPHA4, GL_LUMINANCE16, GL_LUMINANCE16F_ARB, GL_LUMINANCE16_ALPHA16,
    GL_LUMINANCE32F_ARB, GL_LUMINANCE4, GL_LUMINANCE4_ALPHA4, GL_LUMINANCE6_ALPHA2, GL_LUMINANCE8,
    GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA16F_ARB, GL_LUMINANCE_ALPHA32F_ARB,
    GL_ONE, GL_R16, GL_R16F, GL_R32F, GL_R3_G3_B2, GL_R8, GL_RED, GL_RG, GL_RG16, GL_RG16F,
    GL_RG32F, GL_RG8, GL_RGB, GL_RGB10, GL_RGB10_A2, GL_RGB12, GL_RGB16, GL_RGB16F, GL_RGB32F,
    GL_RGB4, GL_RGB5, GL_RGB565, GL_RGB5_A1, GL_RGB8, GL_RGBA, GL_RGBA12, GL_RGBA16, GL_RGBA16F,
    GL_RGBA2, GL_RGBA32F, GL_RGBA4, GL_RGBA8, GL_SHORT, GL_SLUMINANCE, GL_SLUMINANCE8,
    GL_SLUMINANCE8_ALPHA8, GL_SLUMINANCE_ALPHA, GL_SR8_EXT, GL_SRG8_EXT, GL_SRGB, GL_SRGB8,
    GL_SRGB8_ALPHA8, GL_SRGB_ALPHA, GL_STENCIL_INDEX, GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_BLUE_SIZE,
    GL_TEXTURE_DEPTH_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_INTENSITY_SIZE,
    GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_RED_SIZE, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE_2_3_3_REV,
    GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_INT, GL_UNSIGNED_INT_10F_11F_11F_REV,
    GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_24_8, GL_UNSIGNED_INT_2_10_10_10_REV,
    GL_UNSIGNED_INT_5_9_9_9_REV, GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV,
    GL_UNSIGNED_SHORT, GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_SHORT_4_4_4_4,
    GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_SHORT_5_6_5,
    GL_UNSIGNED_SHORT_5_6_5_REV, GL_ZERO,
)
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_NO_ERROR

# -- enums (Khronos values) ------------------------------------------------------

_PACKED_TYPES = (GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5,
                 GL_UNSIGNED_SHORT_5_6_5_REV, GL_UNSIGNED_SHORT_4_4_4_4,
                 GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1,
                 GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8,
                 GL_UNSIGNED_INT_8_8_8_8_REV, GL_UNSIGNED_INT_10_10_10_2,
                 GL_UNSIGNED_INT_2_10_10_10_REV)
_BASIC = (GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT,
          GL_FLOAT, GL_HALF_FLOAT)


# -- validation: _mesa_error_check_format_and_type (glformats.c), desktop GL --------
def check_format_type(format, type, dims=2):
    """0 or the GL error glTexImage{dims}D gives for this client format/type pair.

    ``dims`` only matters for OpenGL ES in Mesa; kept for the caller's symmetry."""
    if format == GL_DEPTH_STENCIL and type not in (GL_UNSIGNED_INT_24_8,
                                                   GL_FLOAT_32_UNSIGNED_INT_24_8_REV):
        return GL_INVALID_ENUM
    # the special type-based checks come first, as in Mesa
    if type == GL_BITMAP:
        if format not in (GL_COLOR_INDEX, GL_STENCIL_INDEX):
            return GL_INVALID_ENUM
    elif type in (GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV,
                  GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV):
        return GL_NO_ERROR if format == GL_RGB else GL_INVALID_OPERATION
    elif type in (GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV,
                  GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV):
        return GL_NO_ERROR if format in (GL_RGBA, GL_BGRA, GL_ABGR_EXT) else GL_INVALID_OPERATION
    elif type in (GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_SHORT_1_5_5_5_REV,
                  GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV):
        return GL_NO_ERROR if format in (GL_RGBA, GL_BGRA) else GL_INVALID_OPERATION
    elif type == GL_UNSIGNED_INT_24_8:
        return GL_NO_ERROR if format == GL_DEPTH_STENCIL else GL_INVALID_OPERATION
    elif type == GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
        return GL_NO_ERROR if format == GL_DEPTH_STENCIL else GL_INVALID_OPERATION
    elif type == GL_UNSIGNED_INT_10F_11F_11F_REV:
        return GL_NO_ERROR if format == GL_RGB else GL_INVALID_OPERATION
    elif type == GL_HALF_FLOAT_OES:  # the OES enum; desktop GL_HALF_FLOAT is a basic type
        if format in (GL_RGBA, GL_RGB, GL_LUMINANCE_ALPHA, GL_LUMINANCE, GL_ALPHA, GL_RG, GL_RED):
            return GL_NO_ERROR
        return GL_INVALID_OPERATION
    # then each format's types
    if format in (GL_COLOR_INDEX, GL_STENCIL_INDEX):
        return GL_NO_ERROR if type in _BASIC + (GL_BITMAP,) else GL_INVALID_ENUM
    if format in (GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                  GL_DEPTH_COMPONENT, GL_RG, GL_BGR):
        return GL_NO_ERROR if type in _BASIC else GL_INVALID_ENUM
    if format == GL_RGB:
        ok = _BASIC + _PACKED_TYPES[:4] + (GL_UNSIGNED_INT_5_9_9_9_REV,)
        return GL_NO_ERROR if type in ok else GL_INVALID_ENUM
    if format in (GL_RGBA, GL_BGRA):
        return GL_NO_ERROR if type in _BASIC + _PACKED_TYPES[4:] else GL_INVALID_ENUM
    if format == GL_ABGR_EXT:
        ok = _BASIC + (GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV,
                       GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV)
        return GL_NO_ERROR if type in ok else GL_INVALID_ENUM
    if format == GL_DEPTH_STENCIL:
        return GL_NO_ERROR
    # integer and YCbCr client formats are not supported here (no integer textures)
    return GL_INVALID_ENUM


# -- internal formats: _mesa_base_tex_format (glformats.c) -----------------------------
# internal format -> (base, core internal format); None core: decided by format/type.
_INTERNAL = {}


def _add(base, core, *names):
    for n in names:
        _INTERNAL[n] = (base, core)


_add(GL_ALPHA, None, GL_ALPHA)
_add(GL_ALPHA, GL_R8, GL_ALPHA4, GL_ALPHA8, GL_COMPRESSED_ALPHA)
_add(GL_ALPHA, GL_R16, GL_ALPHA12, GL_ALPHA16)
_add(GL_LUMINANCE, None, GL_LUMINANCE)
_add(GL_LUMINANCE, GL_R8, 1, GL_LUMINANCE4, GL_LUMINANCE8)
_add(GL_LUMINANCE, GL_COMPRESSED_RED, GL_COMPRESSED_LUMINANCE)  # (LATC1 / RGTC1)
_add(GL_LUMINANCE, GL_R16, GL_LUMINANCE12, GL_LUMINANCE16)
_add(GL_LUMINANCE_ALPHA, None, GL_LUMINANCE_ALPHA)
_add(GL_LUMINANCE_ALPHA, GL_RG8, 2, GL_LUMINANCE6_ALPHA2, GL_LUMINANCE8_ALPHA8)
_add(GL_LUMINANCE_ALPHA, GL_RGBA4, GL_LUMINANCE4_ALPHA4)  # (Mesa stores L4A4)
_add(GL_LUMINANCE_ALPHA, GL_COMPRESSED_RG, GL_COMPRESSED_LUMINANCE_ALPHA)
_add(GL_LUMINANCE_ALPHA, GL_RG16, GL_LUMINANCE12_ALPHA4, GL_LUMINANCE12_ALPHA12,
     GL_LUMINANCE16_ALPHA16)
_add(GL_INTENSITY, GL_R8, GL_INTENSITY, GL_INTENSITY4, GL_INTENSITY8, GL_COMPRESSED_INTENSITY)
_add(GL_INTENSITY, GL_R16, GL_INTENSITY12, GL_INTENSITY16)
_add(GL_RGB, GL_RGB8, 3)
_add(GL_RGB, None, GL_RGB)
_add(GL_RGB, "same", GL_R3_G3_B2, GL_RGB4, GL_RGB5, GL_RGB8, GL_RGB10, GL_RGB12, GL_RGB16,
     GL_RGB565, GL_COMPRESSED_RGB, GL_SRGB, GL_SRGB8, GL_COMPRESSED_SRGB, GL_RGB16F, GL_RGB32F)
_add(GL_RGBA, GL_RGBA8, 4)
_add(GL_RGBA, None, GL_RGBA)
_add(GL_RGBA, "same", GL_RGBA2, GL_RGBA4, GL_RGB5_A1, GL_RGBA8, GL_RGB10_A2, GL_RGBA12, GL_RGBA16,
     GL_COMPRESSED_RGBA, GL_SRGB_ALPHA, GL_SRGB8_ALPHA8, GL_COMPRESSED_SRGB_ALPHA, GL_RGBA16F,
     GL_RGBA32F)
_add(GL_DEPTH_COMPONENT, None, GL_DEPTH_COMPONENT)
_add(GL_DEPTH_COMPONENT, "same", GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24,
     GL_DEPTH_COMPONENT32)
# The depth-stencil ones (GL 3.0, EXT_packed_depth_stencil, ARB_depth_buffer_float):
# sampled, compared and read back as their depth (Mesa's DEPTH_STENCIL_TEXTURE_MODE
# is GL_DEPTH_COMPONENT); the stencil is stored, never read
_add(GL_DEPTH_COMPONENT, GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_DEPTH24_STENCIL8)
_add(GL_DEPTH_COMPONENT, GL_DEPTH32F_STENCIL8, GL_DEPTH32F_STENCIL8)
# The specific compressed formats glTexImage takes with uncompressed data
# (Mesa's compat profile compresses them with the same encoders core Mesa
# uses): S3TC, RGTC, BPTC, FXT1.  (ETC2, EAC and ASTC are glCompressedTexImage
# only: texture.py.)
_add(GL_RGB, "same", GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RGB_BPTC_SIGNED_FLOAT,
     GL_COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT, GL_COMPRESSED_RGB_FXT1_3DFX)
_add(GL_RGBA, "same", GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT,
     GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, GL_COMPRESSED_RGBA_BPTC_UNORM,
     GL_COMPRESSED_SRGB_ALPHA_BPTC_UNORM, GL_COMPRESSED_RGBA_FXT1_3DFX)
_add(GL_RED, "same", GL_COMPRESSED_RED_RGTC1, GL_COMPRESSED_SIGNED_RED_RGTC1)
_add(GL_RG, "same", GL_COMPRESSED_RG_RGTC2, GL_COMPRESSED_SIGNED_RG_RGTC2)
_add(GL_RED, None, GL_RED)
_add(GL_RED, "same", GL_R8, GL_R16, GL_R16F, GL_R32F, GL_COMPRESSED_RED)
_add(GL_RG, None, GL_RG)
_add(GL_RG, "same", GL_RG8, GL_RG16, GL_RG16F, GL_RG32F, GL_COMPRESSED_RG)
# ARB_texture_float's legacy bases
_add(GL_ALPHA, GL_R16F, GL_ALPHA16F_ARB)
_add(GL_INTENSITY, GL_R16F, GL_INTENSITY16F_ARB)
_add(GL_LUMINANCE, GL_R16F, GL_LUMINANCE16F_ARB)
_add(GL_LUMINANCE_ALPHA, GL_RG16F, GL_LUMINANCE_ALPHA16F_ARB)
_add(GL_ALPHA, GL_R32F, GL_ALPHA32F_ARB)
_add(GL_INTENSITY, GL_R32F, GL_INTENSITY32F_ARB)
_add(GL_LUMINANCE, GL_R32F, GL_LUMINANCE32F_ARB)
_add(GL_LUMINANCE_ALPHA, GL_RG32F, GL_LUMINANCE_ALPHA32F_ARB)
# EXT_texture_sRGB's luminance formats: core's single- and two-channel sRGB formats
_add(GL_LUMINANCE, GL_SR8_EXT, GL_SLUMINANCE, GL_SLUMINANCE8, GL_COMPRESSED_SLUMINANCE)
_add(GL_LUMINANCE_ALPHA, GL_SRG8_EXT, GL_SLUMINANCE_ALPHA, GL_SLUMINANCE8_ALPHA8,
     GL_COMPRESSED_SLUMINANCE_ALPHA)

# sized formats whose storage has more than 8 bits, or is signed or float, per channel
# (decides Mesa's intermediate for packed data, _mesa_format_convert)
_WIDE = {GL_R16, GL_RG16, GL_R16F, GL_R32F, GL_RG16F, GL_RG32F, GL_RGB16, GL_RGBA16, GL_RGB10,
         GL_RGB12, GL_RGBA12, GL_RGB10_A2, GL_RGB16F, GL_RGB32F, GL_RGBA16F, GL_RGBA32F}


def base_internal_format(internalformat):
    """The base internal format (GL_RGBA for GL_RGBA8, GL_LUMINANCE for 1...), or
    None where Mesa's glTexImage answers GL_INVALID_VALUE.  Integer, snorm,
    S3TC/FXT1 and other extension formats are not covered (None)."""
    entry = _INTERNAL.get(int(internalformat))
    return entry[0] if entry else None


def check_internal_with_format(base_internal, format, type):
    """texture_formats_agree (teximage.c): GL_INVALID_OPERATION for a color
    internal format with non-color data, depth against non-depth; else 0."""
    is_depth_internal = base_internal in (GL_DEPTH_COMPONENT, GL_DEPTH_STENCIL)
    is_depth_format = format in (GL_DEPTH_COMPONENT, GL_DEPTH_STENCIL)
    color_format = format in (GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE,
                              GL_LUMINANCE_ALPHA, GL_RG, GL_RGB, GL_BGR, GL_RGBA, GL_BGRA,
                              GL_ABGR_EXT)
    if not is_depth_internal and not color_format and format != GL_COLOR_INDEX:
        return GL_INVALID_OPERATION
    if is_depth_internal != is_depth_format:
        return GL_INVALID_OPERATION
    return GL_NO_ERROR


def core_internal_format(internalformat, format=None, type=None, swap_bytes=False):
    """What core glTexImage gets for ``internalformat``, so that core Mesa picks a
    storage of the precision compat Mesa picks (st_ChooseTextureFormat).

    For unsized formats that depends on the data: st_choose_format takes the
    pipe format that matches (format, type) exactly when its base is the
    internal format ("matching format for unsized internal formats with
    unsigned types"; never with byte swapping of multi-byte types), so
    GL_LUMINANCE + GL_UNSIGNED_SHORT is stored 16-bit, GL_RGBA +
    GL_UNSIGNED_SHORT_4_4_4_4 4-bit.  llvmpipe has no RGB16 or 32-bit unorm
    color formats, so GL_RGB + GL_UNSIGNED_SHORT stays 8-bit.
    """
    internalformat = int(internalformat)
    base, core = _INTERNAL[internalformat]
    if core == "same":
        return internalformat
    if core is not None:
        return core
    multi = type not in (GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV)
    match = not (swap_bytes and multi)
    # the explicit rules of st_choose_format come before the matching
    if type == GL_UNSIGNED_SHORT_5_5_5_1 and base in (GL_RGB, GL_RGBA):
        return GL_RGB5_A1 if base == GL_RGBA else GL_RGB5
    if type == GL_UNSIGNED_INT_2_10_10_10_REV and base in (GL_RGB, GL_RGBA):
        return GL_RGB10_A2 if base == GL_RGBA else GL_RGB10
    short = match and type == GL_UNSIGNED_SHORT and format == base
    if base in (GL_ALPHA, GL_LUMINANCE, GL_RED):
        return GL_R16 if short else GL_R8
    if base in (GL_LUMINANCE_ALPHA, GL_RG):
        return GL_RG16 if short else GL_RG8
    if base == GL_RGB:
        if match and format == GL_RGB:
            if type in (GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV):
                return GL_R3_G3_B2
            if type in (GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV):
                return GL_RGB565
        return GL_RGB8
    if base == GL_RGBA:
        if match and format in (GL_RGBA, GL_BGRA, GL_ABGR_EXT):
            if type in (GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV):
                return GL_RGBA4
            if type == GL_UNSIGNED_SHORT_1_5_5_5_REV and format != GL_ABGR_EXT:
                return GL_RGB5_A1
            if type == GL_UNSIGNED_INT_10_10_10_2 and format != GL_ABGR_EXT:
                return GL_RGB10_A2
        return GL_RGBA16 if short else GL_RGBA8
    if base == GL_DEPTH_COMPONENT:
        if match and format == GL_DEPTH_COMPONENT and type == GL_UNSIGNED_SHORT:
            return GL_DEPTH_COMPONENT16
        if match and format == GL_DEPTH_COMPONENT and type == GL_UNSIGNED_INT:
            return GL_DEPTH_COMPONENT32
        return GL_DEPTH_COMPONENT24
    raise ValueError(f"no core storage for internal format {internalformat:#x}")


def _storage_is_wide(internalformat, format, type, swap_bytes):
    """Whether Mesa converts packed data through float for this storage."""
    if internalformat is None:
        return False
    return core_internal_format(internalformat, format, type, swap_bytes) in _WIDE


def swizzle(base_internal):
    """GL_TEXTURE_SWIZZLE_RGBA of the core texture holding a base format."""
    return {GL_ALPHA: (GL_ZERO, GL_ZERO, GL_ZERO, GL_RED),
            GL_LUMINANCE: (GL_RED, GL_RED, GL_RED, GL_ONE),
            GL_LUMINANCE_ALPHA: (GL_RED, GL_RED, GL_RED, GL_GREEN),
            GL_INTENSITY: (GL_RED, GL_RED, GL_RED, GL_RED),
            GL_RED: (GL_RED, GL_ZERO, GL_ZERO, GL_ONE),
            GL_RG: (GL_RED, GL_GREEN, GL_ZERO, GL_ONE),
            GL_RGB: (GL_RED, GL_GREEN, GL_BLUE, GL_ONE),
            }.get(base_internal, (GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA))


# -- formats and types -------------------------------------------------------------------
# client format -> where R, G, B, A come from: a component index, "0" or "1".
_TO_RGBA = {
    GL_RED: (0, "0", "0", "1"), GL_GREEN: ("0", 0, "0", "1"), GL_BLUE: ("0", "0", 0, "1"),
    GL_ALPHA: ("0", "0", "0", 0), GL_LUMINANCE: (0, 0, 0, "1"),
    GL_LUMINANCE_ALPHA: (0, 0, 0, 1), GL_RG: (0, 1, "0", "1"), GL_RGB: (0, 1, 2, "1"),
    GL_BGR: (2, 1, 0, "1"), GL_RGBA: (0, 1, 2, 3), GL_BGRA: (2, 1, 0, 3),
    GL_ABGR_EXT: (3, 2, 1, 0),
}
# client format -> which of R, G, B, A it holds, in memory order (glGetTexImage)
_FROM_RGBA = {GL_RED: (0,), GL_GREEN: (1,), GL_BLUE: (2,), GL_ALPHA: (3,),
              GL_LUMINANCE: (0,), GL_LUMINANCE_ALPHA: (0, 3), GL_RG: (0, 1),
              GL_RGB: (0, 1, 2), GL_BGR: (2, 1, 0), GL_RGBA: (0, 1, 2, 3),
              GL_BGRA: (2, 1, 0, 3), GL_ABGR_EXT: (3, 2, 1, 0)}
# UNSIGNED_INT_8_8_8_8(_REV) data are bytes, which Mesa reads as an array
# format (_mesa_format_from_format_and_type, little-endian): the byte order
# as a client format; _ARGB is the one without a GL enum.
_ARGB = -1
_TO_RGBA[_ARGB] = (1, 2, 3, 0)
_FROM_RGBA[_ARGB] = (3, 0, 1, 2)
_BYTE_ORDER = {(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8): GL_ABGR_EXT,
               (GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV): GL_RGBA,
               (GL_BGRA, GL_UNSIGNED_INT_8_8_8_8): _ARGB,
               (GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV): GL_BGRA,
               (GL_ABGR_EXT, GL_UNSIGNED_INT_8_8_8_8): GL_RGBA,
               (GL_ABGR_EXT, GL_UNSIGNED_INT_8_8_8_8_REV): GL_ABGR_EXT}
_COMPONENTS = {f: len(v) for f, v in _FROM_RGBA.items()}
_COMPONENTS.update({GL_COLOR_INDEX: 1, GL_STENCIL_INDEX: 1, GL_DEPTH_COMPONENT: 1,
                    GL_DEPTH_STENCIL: 2})
# the storage channels of each base format, as R, G, B, A slots of the compat image
_STORAGE_SLOTS = {GL_ALPHA: (3,), GL_LUMINANCE: (0,), GL_INTENSITY: (0,),
                  GL_LUMINANCE_ALPHA: (0, 3), GL_RED: (0,), GL_RG: (0, 1),
                  GL_RGB: (0, 1, 2), GL_RGBA: (0, 1, 2, 3)}
_CORE_FORMATS = (GL_RED, GL_RG, GL_RGB, GL_BGR, GL_RGBA, GL_BGRA, GL_GREEN, GL_BLUE)
_BY_COUNT = {1: GL_RED, 2: GL_RG, 3: GL_RGB, 4: GL_RGBA}

# type -> (numpy dtype, the raw value of 1.0)
_DTYPES = {GL_UNSIGNED_BYTE: (np.uint8, 0xFF), GL_BYTE: (np.int8, 0x7F),
           GL_UNSIGNED_SHORT: (np.uint16, 0xFFFF), GL_SHORT: (np.int16, 0x7FFF),
           GL_UNSIGNED_INT: (np.uint32, 0xFFFFFFFF), GL_INT: (np.int32, 0x7FFFFFFF),
           GL_FLOAT: (np.float32, 1.0), GL_HALF_FLOAT: (np.uint16, 0x3C00),
           GL_HALF_FLOAT_OES: (np.uint16, 0x3C00),
           GL_BITMAP: (np.uint8, None)}
for _t in _PACKED_TYPES[:2]:
    _DTYPES[_t] = (np.uint8, None)
for _t in _PACKED_TYPES[2:8]:
    _DTYPES[_t] = (np.uint16, None)
for _t in _PACKED_TYPES[8:] + (GL_UNSIGNED_INT_24_8, GL_UNSIGNED_INT_10F_11F_11F_REV,
                               GL_UNSIGNED_INT_5_9_9_9_REV):
    _DTYPES[_t] = (np.uint32, None)
_DTYPES[GL_FLOAT_32_UNSIGNED_INT_24_8_REV] = (np.uint32, None)
del _t
# PyOpenGL's array type for each GL type (OpenGL/GL/images.py TYPE_TO_ARRAYTYPE)
_PYOPENGL_DTYPE = {t: (np.float16 if t in (GL_HALF_FLOAT, GL_HALF_FLOAT_OES) else d) for t, (d, _) in _DTYPES.items()}
_CTYPES = {np.uint8: ctypes.c_ubyte, np.int8: ctypes.c_byte, np.uint16: ctypes.c_ushort,
           np.int16: ctypes.c_short, np.uint32: ctypes.c_uint, np.int32: ctypes.c_int,
           np.float32: ctypes.c_float}

# packed type -> fields from the most significant bit down: (RGBA slot, bits)
_FIELDS = {
    GL_UNSIGNED_BYTE_3_3_2: ((0, 3), (1, 3), (2, 2)),
    GL_UNSIGNED_BYTE_2_3_3_REV: ((2, 2), (1, 3), (0, 3)),
    GL_UNSIGNED_SHORT_5_6_5: ((0, 5), (1, 6), (2, 5)),
    GL_UNSIGNED_SHORT_5_6_5_REV: ((2, 5), (1, 6), (0, 5)),
    GL_UNSIGNED_SHORT_4_4_4_4: ((0, 4), (1, 4), (2, 4), (3, 4)),
    GL_UNSIGNED_SHORT_4_4_4_4_REV: ((3, 4), (2, 4), (1, 4), (0, 4)),
    GL_UNSIGNED_SHORT_5_5_5_1: ((0, 5), (1, 5), (2, 5), (3, 1)),
    GL_UNSIGNED_SHORT_1_5_5_5_REV: ((3, 1), (2, 5), (1, 5), (0, 5)),
    GL_UNSIGNED_INT_8_8_8_8: ((0, 8), (1, 8), (2, 8), (3, 8)),
    GL_UNSIGNED_INT_8_8_8_8_REV: ((3, 8), (2, 8), (1, 8), (0, 8)),
    GL_UNSIGNED_INT_10_10_10_2: ((0, 10), (1, 10), (2, 10), (3, 2)),
    GL_UNSIGNED_INT_2_10_10_10_REV: ((3, 2), (2, 10), (1, 10), (0, 10)),
}
# the same bits read with the components reversed: ABGR data as RGBA data
_REVERSED = {GL_UNSIGNED_SHORT_4_4_4_4: GL_UNSIGNED_SHORT_4_4_4_4_REV,
             GL_UNSIGNED_SHORT_4_4_4_4_REV: GL_UNSIGNED_SHORT_4_4_4_4,
             GL_UNSIGNED_INT_8_8_8_8: GL_UNSIGNED_INT_8_8_8_8_REV,
             GL_UNSIGNED_INT_8_8_8_8_REV: GL_UNSIGNED_INT_8_8_8_8}


def _bytes_per_pixel(format, type):
    """_mesa_bytes_per_pixel (glformats.c); 0 for GL_BITMAP."""
    if type == GL_BITMAP:
        return 0
    if type in _PACKED_TYPES or type in (GL_UNSIGNED_INT_24_8, GL_UNSIGNED_INT_10F_11F_11F_REV,
                                         GL_UNSIGNED_INT_5_9_9_9_REV):
        return np.dtype(_DTYPES[type][0]).itemsize
    if type == GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
        return 8
    return _COMPONENTS[format] * np.dtype(_DTYPES[type][0]).itemsize


def _layout(width, height, depth, format, type, store, dims):
    """(offset of the first pixel, row stride, image stride, bytes per row read)."""
    _, _, row_length, image_height, skip_pixels, skip_rows, skip_images, alignment = store
    if dims is None:
        dims = 3 if depth > 1 else 2
    pixels_per_row = row_length if row_length > 0 else width
    rows_per_image = image_height if image_height > 0 else height
    skip_images = skip_images if dims == 3 else 0
    if type == GL_BITMAP:
        row = alignment * -(-pixels_per_row // (8 * alignment))
        first = skip_pixels // 8
        span = (skip_pixels % 8 + width + 7) // 8
    else:
        bpp = _bytes_per_pixel(format, type)
        row = pixels_per_row * bpp
        row += -row % alignment
        first = skip_pixels * bpp
        span = width * bpp
    image = row * rows_per_image
    return skip_images * image + skip_rows * row + first, row, image, span


def image_size(width, height, depth, format, type, store, dims=None):
    """Bytes GL reads (or writes) for an image with this pixel store: the end of
    its last pixel, as _mesa_image_offset places it.  ``dims`` (1, 2, 3) decides
    whether SKIP_IMAGES applies; by default 3 when depth > 1."""
    if width <= 0 or height <= 0 or depth <= 0:
        return 0
    offset, row, image, span = _layout(width, height, depth, format, type, store, dims)
    return offset + (depth - 1) * image + (height - 1) * row + span


# -- the client's data in PyOpenGL's forms --------------------------------------------------
def _flatten(values):
    for v in values:
        if isinstance(v, (list, tuple)):
            yield from _flatten(v)
        else:
            yield v


def _client_bytes(data, need, type, name):
    """The client's buffer as a flat uint8 array of at least ``need`` bytes."""
    if isinstance(data, (bytes, bytearray)):
        raw = np.frombuffer(data, np.uint8)
    elif isinstance(data, memoryview):
        raw = np.frombuffer(data.tobytes() if not data.c_contiguous else data.cast("B"), np.uint8)
    elif isinstance(data, (np.ndarray, np.generic)):
        # PyOpenGL's numpy handler: a contiguous array of the type's dtype (a cast,
        # not a reinterpretation: float32 data for GL_UNSIGNED_BYTE becomes bytes)
        raw = np.ascontiguousarray(data, _PYOPENGL_DTYPE[type]).reshape(-1).view(np.uint8)
    elif isinstance(data, (list, tuple)):
        # PyOpenGL's list handler: a ctypes array of the type's ctype (ints wrap,
        # floats for an integer type are ctypes' TypeError)
        dtype = _PYOPENGL_DTYPE[type]
        if dtype is np.float16:
            raise TypeError(f"{name}: PyOpenGL has no list conversion for GL_HALF_FLOAT")
        flat = list(_flatten(data))
        arr = (_CTYPES[dtype] * len(flat))(*flat)
        raw = np.frombuffer(bytes(arr), np.uint8)
    elif isinstance(data, ctypes.Array):
        raw = np.frombuffer(ctypes.string_at(ctypes.addressof(data), ctypes.sizeof(data)),
                            np.uint8)
    elif isinstance(data, (ctypes.c_void_p, ctypes._Pointer)):
        address = ctypes.cast(data, ctypes.c_void_p).value
        if not address:
            return None
        raw = np.frombuffer(ctypes.string_at(address, need), np.uint8)  # what GL would read
    else:
        raise TypeError(f"{name}: cannot read pixels from {data.__class__.__name__}")
    if raw.size < need:
        raise ValueError(f"{name}: the pixel data holds {raw.size} bytes, but the image "
                         f"needs {need} bytes with this size, format, type and pixel store")
    return raw


def _gather(raw, width, height, depth, format, type, store, dims):
    """The bytes of the image's rows, tightly packed, rows bottom first."""
    offset, row, image, span = _layout(width, height, depth, format, type, store, dims)
    starts = (offset + np.arange(depth)[:, None] * image + np.arange(height)[None, :] * row)
    rows = raw[starts.reshape(-1, 1) + np.arange(span)]
    return rows.reshape(-1)


def _swap_size(type):
    """_mesa_sizeof_packed_type: the unit SWAP_BYTES reverses (2 and 4 only)."""
    size = np.dtype(_DTYPES[type][0]).itemsize
    return size if size in (2, 4) and type != GL_FLOAT_32_UNSIGNED_INT_24_8_REV else 1


def _constants(dtype, one):
    return np.zeros(1, dtype), np.full(1, one, dtype)


def _select(pixels, sources, dtype, one):
    """Columns of ``pixels`` (N, n) picked by index, "0" or "1", raw type kept."""
    zero, unit = _constants(dtype, one)
    n = pixels.shape[1]
    ext = np.concatenate([pixels, np.broadcast_to(zero, (len(pixels), 1)),
                          np.broadcast_to(unit, (len(pixels), 1))], axis=1)
    index = [n if s == "0" else n + 1 if s == "1" else s for s in sources]
    return ext[:, index]


def _unpack_fields(words, type):
    """The packed words' fields as integers, (N, 4) by RGBA slot (missing: -1)."""
    fields = np.full((len(words), 4), -1, np.int64)
    bits_of = [0, 0, 0, 0]
    shift = np.dtype(_DTYPES[type][0]).itemsize * 8
    w = words.astype(np.int64)
    for slot, bits in _FIELDS[type]:
        shift -= bits
        fields[:, slot] = (w >> shift) & ((1 << bits) - 1)
        bits_of[slot] = bits
    return fields, bits_of


def _packed_to_rgba(words, type, wide):
    """Packed pixels as Mesa's intermediate RGBA holds them in _mesa_format_convert:
    float32 (util_format's unpack: x * (1.0f / max)) for wide storage, else ubyte
    (_mesa_unpack_ubyte_rgba_row: narrower fields bit-replicated, wider ones
    rounded as _mesa_unorm_to_unorm)."""
    fields, bits_of = _unpack_fields(words, type)
    out = np.empty((len(words), 4), np.float32 if wide else np.uint8)
    for slot in range(4):
        x, bits = fields[:, slot], bits_of[slot]
        if bits == 0:  # no such field: RGB data has alpha 1
            out[:, slot] = 1.0 if wide else 255
            continue
        m = (1 << bits) - 1
        if wide:
            out[:, slot] = x.astype(np.float32) * np.float32(1.0 / m)
        elif bits < 8:
            acc, pos = np.zeros_like(x), 8
            while pos > 0:
                pos -= bits
                acc |= (x << pos) if pos >= 0 else (x >> -pos)
            out[:, slot] = acc
        else:
            out[:, slot] = (x * 255 + (1 << (bits - 1)) - 1) // m
    return out


def unpack(data, width, height, depth, format, type, store, base_internal, name,
           internalformat=None, dims=None):
    """glTexImage's pixels for core: None for no data, else (bytes, core_format,
    core_type) to hand core glTexImage with GL_UNPACK_ALIGNMENT 1 and no other
    pixel store state; rows bottom first as GL reads them.

    ``internalformat`` (the application's) decides how packed data an ALPHA
    or LUMINANCE_ALPHA storage needs the alpha of is converted (ubyte for 8-bit
    storage, float for wider); ``dims`` as for :func:`image_size`.  Format and
    type must have passed :func:`check_format_type` and
    :func:`check_internal_with_format`.
    """
    if data is None:
        return None
    need = image_size(width, height, depth, format, type, store, dims)
    raw = _client_bytes(data, need, type, name)
    if raw is None:
        return None
    if need == 0:
        return b"", GL_RGBA if base_internal != GL_DEPTH_COMPONENT else format, type
    raw = _gather(raw, width, height, depth, format, type, store, dims)
    count = width * height * depth
    if format == GL_COLOR_INDEX:
        # Indices go through GL_PIXEL_MAP_I_TO_R/G/B/A, whose default single
        # entries are 0 (_mesa_unpack_color_index_to_rgba_ubyte): all zero.
        slots = _STORAGE_SLOTS[base_internal]
        return bytes(count * len(slots)), _BY_COUNT[len(slots)], GL_UNSIGNED_BYTE
    swap = _swap_size(type) if store[0] else 1
    dtype, one = _DTYPES[type]
    if swap > 1:
        raw = raw.view(dtype).byteswap().view(np.uint8)
    if base_internal == GL_DEPTH_COMPONENT or format == GL_DEPTH_STENCIL:
        return raw.tobytes(), format, type
    slots = _STORAGE_SLOTS[base_internal]
    if (format, type) in _BYTE_ORDER:
        format, type = _BYTE_ORDER[format, type], GL_UNSIGNED_BYTE
        dtype, one = _DTYPES[type]
        if format == _ARGB and base_internal not in (GL_ALPHA, GL_LUMINANCE_ALPHA):
            return raw.tobytes(), GL_BGRA, GL_UNSIGNED_INT_8_8_8_8  # as given
    if type in _FIELDS:
        if format == GL_ABGR_EXT:  # the same bits, read as RGBA with the reversed type
            format, type = GL_RGBA, _REVERSED[type]
        if base_internal not in (GL_ALPHA, GL_LUMINANCE_ALPHA):
            return raw.tobytes(), format, type  # core reads R (and G, B, A) itself
        rgba = _packed_to_rgba(raw.view(dtype), type,
                               _storage_is_wide(internalformat, format, type, store[0]))
        if format == GL_BGRA:
            rgba = rgba[:, [2, 1, 0, 3]]
        # Mesa packs that intermediate into the storage with util_format's pack
        # (_mesa_pack_float/ubyte_rgba_row); core does the same from RGBA data of
        # that type, so the storage's channels go first in an RGBA image.
        out = rgba[:, list(slots) + [3] * (4 - len(slots))]
        return (np.ascontiguousarray(out).tobytes(), GL_RGBA,
                GL_FLOAT if out.dtype == np.float32 else GL_UNSIGNED_BYTE)
    if type in (GL_UNSIGNED_INT_10F_11F_11F_REV, GL_UNSIGNED_INT_5_9_9_9_REV):
        if base_internal in (GL_ALPHA, GL_LUMINANCE_ALPHA):
            raise NotImplementedError(f"{name}: packed float RGB data for an alpha texture")
        return raw.tobytes(), format, type
    to_rgba = _TO_RGBA[format]
    if format in _CORE_FORMATS and base_internal not in (GL_ALPHA, GL_LUMINANCE_ALPHA):
        return raw.tobytes(), format, type  # core's reading of it is compat's
    pixels = raw.view(dtype).reshape(count, _COMPONENTS[format])
    direct = type in (GL_UNSIGNED_BYTE, GL_FLOAT)
    if direct and format == GL_RGBA:
        # _mesa_format_convert packs RGBA ubyte / float data straight into the
        # storage with util_format's own rounding (_mesa_pack_*_rgba_row): the
        # core data stays RGBA of that type, the storage's channels first.
        sources = list(slots) + [3] * (4 - len(slots))
        return _select(pixels, sources, dtype, one).tobytes(), GL_RGBA, type
    if direct and len(slots) == 4:
        # Any other data goes through _mesa_swizzle_and_convert: so must core's,
        # which BGRA of the same type does (RGBA would take the direct path).
        out = _select(pixels, [to_rgba[s] for s in (2, 1, 0, 3)], dtype, one)
        return out.tobytes(), GL_BGRA, type
    out = _select(pixels, [to_rgba[s] for s in slots], dtype, one)
    return out.tobytes(), _BY_COUNT[len(slots)], type


# -- glGetTexImage -----------------------------------------------------------------------
def readback_type(format, type):
    """The type to read the core texture with, glGetTexImage(GL_RGBA, that type),
    for :func:`pack`: the client's own where Mesa converts the storage straight
    to it, GL_FLOAT where Mesa goes through float (LUMINANCE formats with
    unsigned types, whose IMAGE_CLAMP makes get_tex_rgba_uncompressed convert
    via RGBA float; packed types)."""
    if format == GL_DEPTH_COMPONENT:
        return type
    if (format, type) in _BYTE_ORDER:
        return GL_UNSIGNED_BYTE
    if type in _FIELDS:
        return GL_FLOAT
    if format in (GL_LUMINANCE, GL_LUMINANCE_ALPHA) and type in (
            GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT):
        return GL_FLOAT
    return type


def _float_to_unorm(x, bits):
    """_mesa_float_to_unorm (format_utils.h): clamp, then round-half-even of the
    float32 product x * max; 32 bits wraps 1.0 to 0 as the C code does."""
    x = np.asarray(x, np.float32)
    m = (1 << bits) - 1
    prod = np.rint(x * np.float32(m)).astype(np.float64)
    out = np.where(x < 0, 0, np.where(x > 1, m, prod)).astype(np.uint64)
    return out & np.uint64(m) if bits == 32 else out


def _compat_rgba(raw, base_internal, dtype, one):
    """The image compat Mesa's glGetTexImage converts from (GL 2.1 table 6.1):
    L and I (L, 0, 0, 1), LA (L, 0, 0, A), A (0, 0, 0, A); from core's reading
    of the RED/RG storage, (R, 0, 0, 1) or (R, G, 0, 1)."""
    if base_internal == GL_LUMINANCE_ALPHA:
        return _select(raw, (0, "0", "0", 1), dtype, one)
    if base_internal == GL_ALPHA:
        return _select(raw, ("0", "0", "0", 0), dtype, one)
    return raw


def pack(raw_rgba, width, height, depth, format, type, store, base_internal, core_type,
         dims=None, into=None):
    """glGetTexImage's bytes for the client: ``raw_rgba`` is what core
    glGetTexImage(GL_RGBA, core_type) gave for the storage (core_type from
    :func:`readback_type`; for a depth texture, glGetTexImage(GL_DEPTH_COMPONENT,
    type)), laid out with the PACK store.  Bytes the layout skips are zero, or
    kept from ``into`` (a bytes-like object of the client's buffer)."""
    size = image_size(width, height, depth, format, type, store, dims)
    out = np.zeros(size, np.uint8)
    if into is not None:
        prior = np.frombuffer(bytes(into), np.uint8)[:size]
        out[:len(prior)] = prior
    if size == 0:
        return out.tobytes()
    count = width * height * depth
    dtype, one = _DTYPES[core_type]
    if base_internal == GL_DEPTH_COMPONENT:
        pixels = np.frombuffer(bytes(raw_rgba), np.uint8)[:count * _bytes_per_pixel(format, type)]
    else:
        rgba = np.frombuffer(bytes(raw_rgba), dtype)[:count * 4].reshape(count, 4)
        rgba = _compat_rgba(rgba, base_internal, dtype, one)
        if (format, type) in _BYTE_ORDER:
            format = _BYTE_ORDER[format, type]
        if type in _FIELDS and core_type == GL_FLOAT:
            if format == GL_ABGR_EXT:
                format, type = GL_RGBA, _REVERSED[type]
            if format == GL_BGRA:
                rgba = rgba[:, [2, 1, 0, 3]]
            word = np.zeros(count, np.uint64)
            shift = np.dtype(_DTYPES[type][0]).itemsize * 8
            for slot, bits in _FIELDS[type]:
                shift -= bits
                word |= _float_to_unorm(rgba[:, slot], bits) << np.uint64(shift)
            pixels = word.astype(_DTYPES[type][0]).view(np.uint8)
        else:
            picked = rgba[:, list(_FROM_RGBA[format])]
            if core_type == GL_FLOAT and type != GL_FLOAT:  # IMAGE_CLAMP, _mesa_float_to_unorm
                bits = np.dtype(_DTYPES[type][0]).itemsize * 8
                picked = _float_to_unorm(picked, bits).astype(_DTYPES[type][0])
            pixels = np.ascontiguousarray(picked).view(np.uint8).reshape(-1)
    if store[0] and _swap_size(type) > 1:
        pixels = pixels.view(_DTYPES[type][0]).byteswap().view(np.uint8)
    offset, row, image, span = _layout(width, height, depth, format, type, store, dims)
    starts = (offset + np.arange(depth)[:, None] * image + np.arange(height)[None, :] * row)
    out[starts.reshape(-1, 1) + np.arange(span)] = pixels.reshape(-1, span)
    return out.tobytes()


# -- glGetTexLevelParameter(GL_TEXTURE_*_SIZE) ------------------------------------------------
# core storage -> (red, green, blue, alpha, depth) bits as llvmpipe stores it
_BITS = {GL_R8: (8, 0, 0, 0, 0), GL_R16: (16, 0, 0, 0, 0), GL_RG8: (8, 8, 0, 0, 0),
         GL_RG16: (16, 16, 0, 0, 0), GL_R16F: (16, 0, 0, 0, 0), GL_R32F: (32, 0, 0, 0, 0),
         GL_RG16F: (16, 16, 0, 0, 0), GL_RG32F: (32, 32, 0, 0, 0),
         GL_COMPRESSED_RED: (8, 0, 0, 0, 0), GL_COMPRESSED_RG: (8, 8, 0, 0, 0),
         GL_SR8_EXT: (8, 0, 0, 0, 0), GL_SRG8_EXT: (8, 8, 0, 0, 0), GL_R3_G3_B2: (3, 3, 2, 0, 0),
         GL_RGB4: (4, 4, 4, 0, 0), GL_RGB5: (5, 5, 5, 0, 0), GL_RGB8: (8, 8, 8, 0, 0),
         GL_RGB10: (10, 10, 10, 0, 0), GL_RGB12: (16, 16, 16, 0, 0), GL_RGB16: (16, 16, 16, 0, 0),
         GL_RGB565: (5, 6, 5, 0, 0), GL_COMPRESSED_RGB: (4, 4, 4, 0, 0), GL_SRGB: (8, 8, 8, 0, 0),
         GL_SRGB8: (8, 8, 8, 0, 0), GL_COMPRESSED_SRGB: (8, 8, 8, 0, 0),
         GL_RGB16F: (16, 16, 16, 0, 0), GL_RGB32F: (32, 32, 32, 0, 0), GL_RGBA2: (4, 4, 4, 4, 0),
         GL_RGBA4: (4, 4, 4, 4, 0), GL_RGB5_A1: (5, 5, 5, 1, 0), GL_RGBA8: (8, 8, 8, 8, 0),
         GL_RGB10_A2: (10, 10, 10, 2, 0), GL_RGBA12: (16, 16, 16, 16, 0),
         GL_RGBA16: (16, 16, 16, 16, 0), GL_COMPRESSED_RGBA: (4, 4, 4, 4, 0),
         GL_SRGB_ALPHA: (8, 8, 8, 8, 0), GL_SRGB8_ALPHA8: (8, 8, 8, 8, 0),
         GL_COMPRESSED_SRGB_ALPHA: (8, 8, 8, 8, 0), GL_RGBA16F: (16, 16, 16, 16, 0),
         GL_RGBA32F: (32, 32, 32, 32, 0), GL_DEPTH_COMPONENT16: (0, 0, 0, 0, 16),
         GL_DEPTH_COMPONENT24: (0, 0, 0, 0, 24), GL_DEPTH_COMPONENT32: (0, 0, 0, 0, 32),
         GL_DEPTH24_STENCIL8: (0, 0, 0, 0, 24), GL_DEPTH32F_STENCIL8: (0, 0, 0, 0, 32)}
_SIZE_PNAMES = {GL_TEXTURE_RED_SIZE: 0, GL_TEXTURE_GREEN_SIZE: 1, GL_TEXTURE_BLUE_SIZE: 2,
                GL_TEXTURE_ALPHA_SIZE: 3, GL_TEXTURE_LUMINANCE_SIZE: 4,
                GL_TEXTURE_INTENSITY_SIZE: 5, GL_TEXTURE_DEPTH_SIZE: 6}


def component_size(internalformat, base_internal, pname, core_internal=None):
    """What compat Mesa's glGetTexLevelParameteriv(GL_TEXTURE_{RED,GREEN,BLUE,
    ALPHA,LUMINANCE,INTENSITY,DEPTH}_SIZE) reports for the image: the bits of the
    storage (``core_internal``, the format core got; by default the one
    :func:`core_internal_format` picks without data), under the legacy names
    (a LUMINANCE texture reports LUMINANCE_SIZE, no RED_SIZE)."""
    if core_internal is None:
        core_internal = core_internal_format(internalformat)
    r, g, b, a, depth = _BITS.get(core_internal, (8, 8, 8, 8, 0))
    sizes = {GL_ALPHA: (0, 0, 0, r, 0, 0, 0), GL_LUMINANCE: (0, 0, 0, 0, r, 0, 0),
             GL_INTENSITY: (0, 0, 0, 0, 0, r, 0), GL_LUMINANCE_ALPHA: (0, 0, 0, g, r, 0, 0),
             GL_RED: (r, 0, 0, 0, 0, 0, 0), GL_RG: (r, g, 0, 0, 0, 0, 0),
             GL_RGB: (r, g, b, 0, 0, 0, 0), GL_RGBA: (r, g, b, a, 0, 0, 0),
             GL_DEPTH_COMPONENT: (0, 0, 0, 0, 0, 0, depth)}[base_internal]
    return sizes[_SIZE_PNAMES[pname]]
