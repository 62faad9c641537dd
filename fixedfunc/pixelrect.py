"""Pixel rectangles (GL 2.1 sections 3.6, 4.3) and the accumulation buffer (4.2.4).

The state side is :class:`PixelState` (``state.pixel``): glPixelZoom,
glPixelTransfer, glPixelMap, glAccum / glClearAccum, glReadPixels,
glDrawPixels and glCopyPixels, validated as Mesa 22.3 validates them
(main/pixel.c, accum.c, readpix.c, drawpix.c).  The values glPushAttrib
saves live on the State as immutable tuples (``pixel_zoom``,
``pixel_transfer``, ``clear_accum``), so GL_PIXEL_MODE_BIT and
GL_ACCUM_BUFFER_BIT are plain attribute groups.

The accumulation buffer is what Mesa's is (accum.c, used by the gallium
state tracker as by swrast): RGBA of signed 16-bit integers, every
operation done on the CPU with C's truncating casts, so its precision and
its rounding are Mesa's to the bit.  fixedfunc keeps it in a numpy int16
array of the frame's size; GL_RETURN writes the frame through a blit.

glReadPixels reads the frame (stored upside down: rows flipped) in the
client's format and type where the core profile reads that pair itself,
which on Mesa is the same conversion code; GL_ALPHA, GL_LUMINANCE and
GL_LUMINANCE_ALPHA and reads under pixel transfer go through RGBA float as
Mesa's _mesa_readpixels does (L = R + G + B, clamped), and the PACK store
lays the rows out (pixels.py's layout).

glDrawPixels and glCopyPixels draw as Mesa's state tracker draws them
(st_cb_drawpixels.c): the image in a texture of the internal format Mesa
picks, one quad over the zoomed rectangle with Mesa's clip coordinates and
triangle fan, the texel (scaled, biased, mapped) as the fragment's color
through ff_fragment (shaders/drawpixels_*.glsl); depth from the texel under
depth formats; stencil one pass per bit (core GL exports no stencil from a
shader).  glTexImage's pixel transfer goes through :meth:`PixelState.
texture_unpack` (texture.py's hook).

At the bottom, the gl functions with PyOpenGL's names, signatures and
results, re-exported by fixedfunc.gl.
"""
import ctypes
import functools
import math

import numpy as np

from . import fragment
from . import pixels as P
from . import queries
from .constants import (
    GL_ABGR_EXT, GL_ACCUM, GL_ADD, GL_ALPHA, GL_ALPHA_BIAS, GL_ALPHA_SCALE, GL_ALPHA_TEST,
    GL_ALWAYS, GL_BGR, GL_BGRA, GL_BITMAP, GL_BLEND, GL_BLUE, GL_BLUE_BIAS, GL_BLUE_SCALE, GL_BYTE,
    GL_CLAMP_TO_EDGE, GL_COLOR, GL_COLOR_INDEX, GL_COLOR_LOGIC_OP, GL_COPY, GL_CW, GL_DEPTH,
    GL_DEPTH24_STENCIL8, GL_DEPTH32F_STENCIL8, GL_DEPTH_BIAS, GL_DEPTH_COMPONENT,
    GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32, GL_DEPTH_COMPONENT32F,
    GL_DEPTH_SCALE, GL_DEPTH_STENCIL, GL_DEPTH_TEST, GL_DOUBLE, GL_FLOAT, GL_FOG,
    GL_FRONT_AND_BACK, GL_GREEN, GL_GREEN_BIAS, GL_GREEN_SCALE, GL_HALF_FLOAT, GL_INDEX_OFFSET,
    GL_INDEX_SHIFT, GL_INT, GL_KEEP, GL_LOAD, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
    GL_LUMINANCE_ALPHA_INTEGER_EXT, GL_MAP_COLOR, GL_MAP_STENCIL, GL_MULT, GL_NEAREST,
    GL_PIXEL_MAP_A_TO_A, GL_PIXEL_MAP_I_TO_A, GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_I_TO_I_SIZE,
    GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_S_TO_S, GL_PIXEL_PACK_BUFFER, GL_R3_G3_B2, GL_R8, GL_RED,
    GL_RED_BIAS, GL_RED_INTEGER, GL_RED_SCALE, GL_RENDER, GL_REPLACE, GL_RETURN, GL_RG, GL_RGB,
    GL_RGB10_A2, GL_RGB565, GL_RGB5_A1, GL_RGBA, GL_RGBA16, GL_RGBA16F, GL_RGBA16_SNORM,
    GL_RGBA32F, GL_RGBA4, GL_RGBA8, GL_RGBA8_SNORM, GL_RG_INTEGER, GL_SCISSOR_TEST, GL_SHORT,
    GL_STENCIL, GL_STENCIL_BITS, GL_STENCIL_INDEX, GL_STENCIL_TEST, GL_TEXTURE0, GL_TEXTURE_1D,
    GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_WRAP_R,
    GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TRIANGLES, GL_UNPACK_ALIGNMENT, GL_UNSIGNED_BYTE,
    GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_INT,
    GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_24_8, GL_UNSIGNED_INT_2_10_10_10_REV,
    GL_UNSIGNED_SHORT, GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_SHORT_4_4_4_4,
    GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_SHORT_5_6_5,
    GL_UNSIGNED_SHORT_5_6_5_REV, GL_ZOOM_X, GL_ZOOM_Y,
)
from .buffers import PixelBufferError
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE

# -- enums ---------------------------------------------------------------------------
PIXEL_MAPS = tuple(range(GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_A_TO_A + 1))  # I_TO_I .. A_TO_A
MAX_PIXEL_MAP_TABLE = 256

# glPixelTransfer: pname -> index into State.pixel_transfer, and its default.
# (MAP_COLOR, MAP_STENCIL are flags, INDEX_SHIFT / OFFSET ints, the rest floats.)
TRANSFER = (GL_MAP_COLOR, GL_MAP_STENCIL, GL_INDEX_SHIFT, GL_INDEX_OFFSET,
            GL_RED_SCALE, GL_RED_BIAS, GL_GREEN_SCALE, GL_GREEN_BIAS,
            GL_BLUE_SCALE, GL_BLUE_BIAS, GL_ALPHA_SCALE, GL_ALPHA_BIAS,
            GL_DEPTH_SCALE, GL_DEPTH_BIAS)
TRANSFER_DEFAULTS = (False, False, 0, 0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0)
_T = {pname: i for i, pname in enumerate(TRANSFER)}

F32 = np.float32


def _f32(x):
    return float(F32(x))


class PixelState:
    """glPixelZoom/Transfer/Map, the accumulation buffer and the pixel
    rectangle commands of one context (``state.pixel``)."""

    def __init__(self, state):
        self.state = state
        state.pixel_zoom = (1.0, 1.0)
        state.pixel_transfer = TRANSFER_DEFAULTS
        state.clear_accum = (0.0, 0.0, 0.0, 0.0)
        # the maps: I_TO_I and S_TO_S hold indices (S_TO_S integers), the
        # others [0, 1] floats; each starts as one entry, 0.
        self.maps = {m: (0.0,) for m in PIXEL_MAPS}
        self.accum = None  # int16 (height, width, 4), rows bottom first; made on first use
        # The visual: 16 accumulation bits a channel (Mesa's RGBA16_SNORM), and
        # whether glAccum sees the color buffer as sRGB-encoded, as Mesa's GLX
        # windows' sRGB-capable visuals make it (configure_window).
        self.accum_bits = 16
        self.srgb = False

    # -- glPixelZoom / glPixelTransfer ------------------------------------------
    def pixel_zoom(self, xfactor, yfactor):
        zoom = (_f32(xfactor), _f32(yfactor))
        if zoom != self.state.pixel_zoom:
            self.state._touch()
            self.state.pixel_zoom = zoom

    def pixel_transfer(self, pname, param):
        """glPixelTransferf (glPixelTransferi converts to GLfloat first)."""
        index = _T.get(pname)
        if index is None:
            return self.state.error(GL_INVALID_ENUM)
        param = _f32(param)
        if index < 2:
            value = param != 0.0
        elif index < 4:
            value = int(param) if math.isfinite(param) else -2147483648  # (GLint) param
        else:
            value = param
        values = self.state.pixel_transfer
        if values[index] == value:
            return
        self.state._touch()
        self.state.pixel_transfer = values[:index] + (value,) + values[index + 1:]

    def transfer(self, pname):
        return self.state.pixel_transfer[_T[pname]]

    # -- glPixelMap -------------------------------------------------------------------
    def pixel_map(self, map, values):
        """glPixelMapfv with the values already GLfloat (the uiv and usv forms
        convert as Mesa's: UINT_TO_FLOAT / USHORT_TO_FLOAT, or plain casts for
        the index maps)."""
        size = len(values)
        if size < 1 or size > MAX_PIXEL_MAP_TABLE:
            return self.state.error(GL_INVALID_VALUE)
        # (Mesa tests S_TO_S .. I_TO_A for a power of two, not I_TO_I)
        if GL_PIXEL_MAP_S_TO_S <= map <= GL_PIXEL_MAP_I_TO_A and size & (size - 1):
            return self.state.error(GL_INVALID_VALUE)
        self.state._touch()
        if map not in self.maps:
            return self.state.error(GL_INVALID_ENUM)
        values = np.asarray(values, np.float32)
        if map == GL_PIXEL_MAP_S_TO_S:
            stored = np.round(values)  # roundf: halves away from zero
            stored = np.where(np.abs(values - np.trunc(values)) == 0.5,
                              np.trunc(values) + np.sign(values), stored)
            stored = tuple(float(v) for v in stored.astype(np.float32))
        elif map == GL_PIXEL_MAP_I_TO_I:
            stored = tuple(float(v) for v in values)
        else:
            stored = tuple(float(v) for v in np.clip(values, F32(0.0), F32(1.0)))
        self.maps[map] = stored

    def get_pixel_map(self, map, kind):
        """glGetPixelMap{fv,uiv,usv}: the map's values as Mesa converts them."""
        values = self.maps.get(map)
        if values is None:
            return self.state.error(GL_INVALID_ENUM)
        index = map in (GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S)
        if kind == "f":
            return np.array(values, np.float32)
        if kind == "ui":
            if map == GL_PIXEL_MAP_S_TO_S:
                # Mesa memcpys its GLfloat table into the GLuint output
                return np.array(values, np.float32).view(np.uint32)
            out = [_float_to_uint(v) for v in values]
            return np.array(out, np.uint32)
        if index:
            return np.array([int(min(max(v, 0.0), 65535.0)) for v in values], np.uint16)
        return np.array([int(np.rint(F32(v) * F32(65535.0))) for v in values], np.uint16)

    # -- the accumulation buffer --------------------------------------------------------
    def set_clear_accum(self, r, g, b, a):
        self.state.clear_accum = tuple(_f32(min(max(-1.0, _f32(v)), 1.0)) for v in (r, g, b, a))

    def _accum_buffer(self):
        driver = self.state.driver
        shape = (driver.frame_height, driver.frame_width, 4)
        if self.accum is None or self.accum.shape != shape:
            # (a new or resized frame: undefined in GL; zero here, as Mesa's
            # renderbuffer starts)
            self.accum = np.zeros(shape, np.int16)
        return self.accum

    def _bounds(self):
        """The draw buffer's bounds with the scissor (_mesa_update_draw_buffer_bounds)."""
        driver = self.state.driver
        x0, y0, x1, y1 = 0, 0, driver.frame_width, driver.frame_height
        s = self.state
        if s.caps.get(GL_SCISSOR_TEST) and hasattr(s, "scissor_box"):  # (fragment.py)
            sx, sy, sw, sh = s.scissor_box
            x0, y0 = max(x0, sx), max(y0, sy)
            x1, y1 = min(x1, sx + sw), min(y1, sy + sh)
        return x0, y0, max(x0, x1), max(y0, y1)

    def clear_accum_buffer(self):
        """glClear(GL_ACCUM_BUFFER_BIT): FLOAT_TO_SHORT of the clear color."""
        if not self.accum_bits:
            return  # (a missing accum buffer is not an error)
        acc = self._accum_buffer()
        x0, y0, x1, y1 = self._bounds()
        value = [_float_to_short(v) for v in self.state.clear_accum]
        acc[y0:y1, x0:x1] = np.array(value, np.int16)

    def accum_op(self, op, value):
        s = self.state
        if op not in (GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD):
            return s.error(GL_INVALID_ENUM)
        if not self.accum_bits:
            return s.error(GL_INVALID_OPERATION)  # (no accum buffer)
        s.asm.mesa_flush()
        value = F32(value)
        acc = self._accum_buffer()
        x0, y0, x1, y1 = self._bounds()
        if x1 <= x0 or y1 <= y0:
            return
        region = acc[y0:y1, x0:x1]
        with np.errstate(over="ignore", invalid="ignore"):
            if op == GL_ADD:
                if value != 0.0:
                    incr = _to_short(value * F32(32767.0))
                    region[...] = (region.astype(np.int32) + int(incr)).astype(np.int16)
            elif op == GL_MULT:
                if value != 1.0:
                    region[...] = _to_short(region.astype(np.float32) * value)
            elif op in (GL_ACCUM, GL_LOAD):
                if op == GL_ACCUM and value == 0.0:
                    return
                scale = F32(value * F32(32767.0))
                rgba = self._read_frame_float(x0, y0, x1 - x0, y1 - y0)
                add = _to_short(rgba * scale)
                if op == GL_LOAD:
                    region[...] = add
                else:
                    region[...] = (region.astype(np.int32) + add.astype(np.int32)).astype(np.int16)
            else:
                self._accum_return(region, value, x0, y0)

    def _accum_return(self, region, value, x0, y0):
        scale = F32(value / F32(32767.0))
        rgba = region.astype(np.float32) * scale
        mask = self.state.color_mask
        if not all(mask):
            dest = self._read_frame_float(x0, y0, region.shape[1], region.shape[0])
            for c in range(4):
                if not mask[c]:
                    rgba[..., c] = dest[..., c]
        # _mesa_pack_float_rgba_row into RGBA8: clamp, round half to even
        out = np.rint(np.clip(rgba, 0.0, 1.0) * F32(255.0)).astype(np.uint8)
        if self.srgb:  # (B8G8R8A8_SRGB: util_format_linear_float_to_srgb_8unorm)
            out[..., :3] = _linear_to_srgb8(rgba[..., :3])
        self._write_frame(x0, y0, out)

    # -- the frame ----------------------------------------------------------------------
    def _read_frame_float(self, x, y, width, height):
        """The frame's RGBA as Mesa's _mesa_unpack_rgba_row gives it: x / 255
        in float32, (height, width, 4), rows bottom first."""
        raw = self.state.driver.read_pixels(x, y, width, height)
        ub = np.frombuffer(raw, np.uint8).reshape(height, width, 4)
        rgba = ub.astype(np.float32) * F32(1.0 / 255.0)
        if self.srgb:  # (util_format_srgb_8unorm_to_linear_float_table)
            rgba[..., :3] = _srgb_tables()[0][ub[..., :3]]
        return rgba

    def _write_frame(self, x, y, rgba8):
        """Put (height, width, 4) uint8 rows (bottom first) into the frame at
        window (x, y), bypassing every fragment operation (a blit)."""
        self.state.driver.write_frame(x, y, rgba8)

    # -- glDrawPixels / glCopyPixels --------------------------------------------------
    def draw_pixels(self, width, height, format, type, data):
        """glDrawPixels with ``data`` as texgl._pixels read it at the call
        (bytes and the UNPACK store, None, or a too-short buffer's error)."""
        s = self.state
        s.asm.mesa_flush()
        if width < 0 or height < 0:
            return s.error(GL_INVALID_VALUE)
        if format in _INTEGER_FORMATS:
            return s.error(GL_INVALID_OPERATION)
        err = P.check_format_type(format, type)
        if err:
            return s.error(err)
        if (format == GL_STENCIL_INDEX and not self.has_stencil()) or \
                format == GL_DEPTH_STENCIL and not self.has_stencil():
            return s.error(GL_INVALID_OPERATION)  # (missing dest buffer)
        if isinstance(data, tuple) and isinstance(data[0], PixelBufferError):
            return s.error(GL_INVALID_OPERATION)  # (the unpack buffer's bounds)
        if isinstance(data, tuple) and isinstance(data[0], Exception):
            raise data[0]
        if s.select.mode != GL_RENDER:  # (drawpix.c: drawn in GL_RENDER only)
            from .constants import GL_DRAW_PIXEL_TOKEN
            from .feedback import raster_token
            return raster_token(s, GL_DRAW_PIXEL_TOKEN)
        if not s.raster.valid or width == 0 or height == 0 or data is None:
            return
        raw, store = data
        x, y = _lroundf(s.raster.position[0]), _lroundf(s.raster.position[1])
        if format == GL_DEPTH_COMPONENT:
            t = s.pixel_transfer
            intformat = _DEPTH_INTERNAL.get(type, GL_DEPTH_COMPONENT24)
            core = P.unpack(raw, width, height, 1, format, type, store, GL_DEPTH_COMPONENT,
                            "glDrawPixels", dims=2)
            if t[12] != 1.0 or t[13] != 0.0:
                # _mesa_unpack_depth_span: to GLfloat with Mesa's macros, then
                # scaled, biased and clamped; core stores the floats as Mesa's
                # texstore stores them (the same function, from GL_FLOAT)
                d = _depth_to_float(np.frombuffer(core[0], np.uint8), type)
                core = (self._scale_bias_depth(d).tobytes(), GL_DEPTH_COMPONENT, GL_FLOAT)
            return self._draw_image(x, y, width, height, intformat, core, depth=True)
        if format == GL_STENCIL_INDEX:
            index = self._stencil_indices(raw, width, height, type, store)
            return self._draw_image(x, y, width, height, GL_R8,
                                    (index.tobytes(), GL_RED, GL_UNSIGNED_BYTE),
                                    stencil=True)
        if format == GL_DEPTH_STENCIL:
            data = P.unpack(raw, width, height, 1, format, type, store, GL_DEPTH_COMPONENT,
                            "glDrawPixels", dims=2)[0]
            data, stencil = self._depth_stencil_texels(np.frombuffer(data, np.uint32), type,
                                                       bool(store[0]))
            return self._draw_depth_stencil(x, y, width, height, data, type, stencil,
                                            invert=False)
        intformat = _drawpix_internal_format(type)
        core = P.unpack(raw, width, height, 1, format, type, store, GL_RGBA, "glDrawPixels",
                        internalformat=intformat, dims=2)
        if s.pixel_transfer[0] and s.pixel_zoom == (1.0, 1.0):
            # st_DrawPixels clips an unzoomed image to the draw bounds first
            # (_mesa_clip_drawpixels): its texture holds the part inside
            # only, which GL_MAP_COLOR's (B, A) lookup reads (drawpixels_
            # fragment.glsl; fuzz seeds 80681, 95218).  (Elsewhere the
            # crop shows nowhere: each pixel takes the texel it had.)
            clipped = self._clipped_image(x, y, width, height, core)
            if clipped is None:
                return
            x, y, width, height, core = clipped
        self._draw_image(x, y, width, height, intformat, core)

    def _clipped_image(self, x, y, width, height, core):
        """_mesa_clip_drawpixels: (x, y, width, height, core) of the part of
        the image inside the frame and the scissor box where it is on, or
        None where nothing is; ``core`` as P.unpack gives it (tight rows,
        bottom first)."""
        s = self.state
        driver = s.driver
        bx0, by0, bx1, by1 = 0, 0, driver.frame_width, driver.frame_height
        if s.caps[GL_SCISSOR_TEST]:
            sx, sy, sw, sh = s.scissor_box
            bx0, by0, bx1, by1 = max(bx0, sx), max(by0, sy), min(bx1, sx + sw), min(by1, sy + sh)
        x0, y0 = max(x, bx0), max(y, by0)
        x1, y1 = min(x + width, bx1), min(y + height, by1)
        if x1 <= x0 or y1 <= y0:
            return None
        if (x0, y0, x1, y1) == (x, y, x + width, y + height) or core is None:
            return x, y, width, height, core
        data, fmt, typ = core
        bpp, rest = divmod(len(data), width * height)
        if rest or not bpp:
            return x, y, width, height, core
        image = np.frombuffer(data, np.uint8).reshape(height, width, bpp)
        part = image[y0 - y:y1 - y, x0 - x:x1 - x]
        return x0, y0, x1 - x0, y1 - y0, (part.tobytes(), fmt, typ)

    def copy_pixels(self, x, y, width, height, type):
        s = self.state
        s.asm.mesa_flush()
        if width < 0 or height < 0:
            return s.error(GL_INVALID_VALUE)
        if type not in (GL_COLOR, GL_DEPTH, GL_STENCIL, GL_DEPTH_STENCIL):
            return s.error(GL_INVALID_ENUM)
        if type in (GL_STENCIL, GL_DEPTH_STENCIL) and not self.has_stencil():
            return s.error(GL_INVALID_OPERATION)  # (missing source or dest buffer)
        if s.select.mode != GL_RENDER:  # (drawpix.c: copied in GL_RENDER only)
            from .constants import GL_COPY_PIXEL_TOKEN
            from .feedback import raster_token
            return raster_token(s, GL_COPY_PIXEL_TOKEN)
        if not s.raster.valid or width == 0 or height == 0:
            return
        driver = s.driver
        if x >= driver.frame_width or y >= driver.frame_height or x + width <= 0 or y + height <= 0:
            return  # (st_CopyPixels: _mesa_clip_readpixels left none of the source, "Do nothing")
        dx, dy = _lroundf(s.raster.position[0]), _lroundf(s.raster.position[1])
        if type == GL_COLOR:
            if self._blit_copy(x, y, width, height, dx, dy):
                return
        elif (s.pixel_zoom == (1.0, 1.0) and s.query_objects.current is None
              and self._blit_regions(x, y, width, height, dx, dy) is None):
            return  # (blit_copy_pixels clipped it away, then found it cannot blit)
        if type == GL_DEPTH_STENCIL:
            return self._copy_depth_stencil(x, y, width, height, dx, dy)
        # st_CopyPixels: the source region blitted into a texture of its size
        # as the frame stores it (first row at the top; what lies outside the
        # frame is undefined in GL, zero here), drawn as glDrawPixels draws with
        # the texture's t running the other way (invertTex)
        top = driver.frame_height - y - height  # (the region in the frame's rows)
        x0, t0 = max(x, 0), max(top, 0)
        x1, t1 = min(x + width, driver.frame_width), min(top + height, driver.frame_height)
        depth, stencil = type == GL_DEPTH, type == GL_STENCIL
        shape, fmt, typ, dtype = (((height, width), GL_DEPTH_COMPONENT, GL_UNSIGNED_INT,
                                   np.uint32) if depth else
                                  ((height, width), GL_STENCIL_INDEX, GL_UNSIGNED_BYTE,
                                   np.uint8) if stencil else
                                  ((height, width, 4), GL_RGBA, GL_UNSIGNED_BYTE, np.uint8))
        image = np.zeros(shape, dtype)
        if x1 > x0 and t1 > t0:
            rows = driver.read_core(x0, driver.frame_height - t1, x1 - x0, t1 - t0, fmt, typ,
                                    dtype)
            rows = rows.reshape((t1 - t0, x1 - x0) + shape[2:])
            image[t0 - top:t1 - top, x0 - x:x1 - x] = rows[::-1]
        if stencil:
            fmt = GL_RED
        self._draw_image(dx, dy, width, height,
                         GL_DEPTH_COMPONENT24 if depth else GL_R8 if stencil else GL_RGBA8,
                         (image.tobytes(), fmt, typ), invert=True, depth=depth, stencil=stencil)

    def _blit_copy(self, x, y, width, height, dx, dy):
        """st_CopyPixels' blit_copy_pixels for GL_COLOR: with no zoom, no
        image transfer, no fragment operation its conditions name and the
        source and destination apart, the pixels are copied as they are,
        untextured, under no color mask, and the stencil test, when its
        front ops are all GL_KEEP, not applied (GL 2.1 section 4.3.3 sends
        them through the fragment stage).  Whether it did the copy (a
        region clipped away counts, drawing nothing)."""
        s = self.state
        on = s.enabled
        t = s.pixel_transfer
        glsl = s.__dict__.get("glsl")
        if (s.pixel_zoom != (1.0, 1.0) or self._transfer_active() or t[2] or t[3]
                or on(GL_BLEND) or on(GL_ALPHA_TEST)
                or (on(GL_COLOR_LOGIC_OP) and s.logic_op != GL_COPY)
                or (on(GL_DEPTH_TEST) and (s.depth_func != GL_ALWAYS or s.depth_mask))
                or on(GL_FOG)
                or (on(GL_STENCIL_TEST) and s.stencil_ops[0] != (GL_KEEP,) * 3)
                or (glsl is not None and glsl.current is not None)
                or s.query_objects.current is not None
                or fragment.num_color_draw_buffers(s) != 1):
            return False
        regions = self._blit_regions(x, y, width, height, dx, dy)
        if regions is None:
            return True
        sx, sy, x0, y0, w, h = regions
        if sx < x0 + w and x0 < sx + w and sy < y0 + h and y0 < sy + h:
            return False  # (_mesa_regions_overlap: drawn as a textured quad)
        driver = s.driver
        driver.flush()
        rows = np.frombuffer(driver.read_pixels(sx, sy, w, h), np.uint8).reshape(h, w, 4)
        self._write_frame(x0, y0, rows)
        return True

    def _blit_regions(self, x, y, width, height, dx, dy):
        """blit_copy_pixels' clipping: the source to the frame
        (_mesa_clip_readpixels), then that part's destination to the draw
        bounds, the scissor box's where it is on (_mesa_clip_drawpixels);
        (sx, sy, x0, y0, w, h), source and destination corners and the size,
        or None where nothing is left."""
        s = self.state
        driver = s.driver
        rx0, ry0 = max(x, 0), max(y, 0)
        rx1, ry1 = min(x + width, driver.frame_width), min(y + height, driver.frame_height)
        if rx1 <= rx0 or ry1 <= ry0:
            return None
        bx0, by0, bx1, by1 = 0, 0, driver.frame_width, driver.frame_height
        if s.caps[GL_SCISSOR_TEST]:
            sx, sy, sw, sh = s.scissor_box
            bx0, by0, bx1, by1 = max(bx0, sx), max(by0, sy), min(bx1, sx + sw), min(by1, sy + sh)
        ox, oy = dx + rx0 - x, dy + ry0 - y
        x0, y0 = max(ox, bx0), max(oy, by0)
        w, h = min(ox + rx1 - rx0, bx1) - x0, min(oy + ry1 - ry0, by1) - y0
        if w <= 0 or h <= 0:
            return None
        return rx0 + x0 - ox, ry0 + y0 - oy, x0, y0, w, h

    def _copy_depth_stencil(self, x, y, width, height, dx, dy):
        driver = self.state.driver
        top = driver.frame_height - y - height
        x0, t0 = max(x, 0), max(top, 0)
        x1, t1 = min(x + width, driver.frame_width), min(top + height, driver.frame_height)
        words = np.zeros((height, width), np.uint32)
        if x1 > x0 and t1 > t0:
            rows = driver.read_core(x0, driver.frame_height - t1, x1 - x0, t1 - t0,
                                    GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8,
                                    np.uint32).reshape(t1 - t0, x1 - x0)
            words[t0 - top:t1 - top, x0 - x:x1 - x] = rows[::-1]
        stencil = (words & 0xFF).astype(np.uint8)
        self._draw_depth_stencil(dx, dy, width, height, words.tobytes(), GL_UNSIGNED_INT_24_8,
                                 stencil, invert=True)

    def _stencil_indices(self, raw, width, height, type, store):
        """The image's stencil indices as Mesa's state tracker stores them:
        through GL_PIXEL_MAP_S_TO_S under GL_MAP_STENCIL, then 8 bits
        (GL_INDEX_SHIFT and GL_INDEX_OFFSET, which GL 2.1 applies first, Mesa
        leaves out: make_texture clears the transfer state); a
        GL_UNSIGNED_BYTE image is memcpy'd into its S8 texture, unmapped
        (_mesa_texstore_can_use_memcpy); (height, width) uint8, rows bottom
        first."""
        n = width * height
        if type == GL_BITMAP:
            from .raster import unpack_bitmap
            bits = unpack_bitmap(width, height, raw, store)
            rows = np.frombuffer(bits, np.uint8).reshape(height, -1)
            values = np.unpackbits(rows, axis=1)[:, :width].astype(np.int64).reshape(-1)
        else:
            tight = np.frombuffer(P.unpack(raw, width, height, 1, GL_STENCIL_INDEX, type,
                                           store, GL_DEPTH_COMPONENT, "glDrawPixels",
                                           dims=2)[0], np.uint8)
            dtype = P._DTYPES[type][0] if type != GL_HALF_FLOAT else np.float16
            vals = tight.view(dtype)[:n]
            if np.issubdtype(vals.dtype, np.floating):
                vals = np.nan_to_num(vals.astype(np.float64)).clip(-2**31, 2**32 - 1)
            values = vals.astype(np.int64)
            if type == GL_UNSIGNED_BYTE:
                return vals.astype(np.uint8).reshape(height, width)
        return self._map_stencil(values).reshape(height, width)

    def _depth_stencil_texels(self, words, type, swapped=False):
        """The DEPTH_STENCIL image (uint32 words, tight, bytes in order) as
        make_texture stores it (pixel transfer off there, so no
        INDEX_SHIFT/OFFSET): for GL_UNSIGNED_INT_24_8 without depth scale or
        bias or GL_UNPACK_SWAP_BYTES a memcpy (so no GL_MAP_STENCIL either); else _mesa_texstore_z24_s8 / z32f_x24s8, the
        depth through _mesa_unpack_depth_span (scaled, biased, clamped) and
        the stencil through GL_PIXEL_MAP_S_TO_S.  (bytes, uint8 stencil)."""
        t = self.state.pixel_transfer
        scaled = t[12] != 1.0 or t[13] != 0.0
        if type == GL_UNSIGNED_INT_24_8:
            stencil = (words & 0xFF).astype(np.int64)
            if not scaled and not swapped:
                return words.tobytes(), stencil.astype(np.uint8)
            stencil = self._map_stencil(stencil)
            z = words >> np.uint32(8)
            if scaled:
                d = z.astype(np.float32) * (F32(1.0) / F32(0xFFFFFF))
                d = np.clip(d * F32(t[12]) + F32(t[13]), F32(0.0), F32(1.0)).astype(np.float32)
                z = (d * F32(0xFFFFFF)).astype(np.uint32)  # (GLuint) (d * (GLfloat) 0xffffff)
            # (swapped, unscaled: Mesa's _mesa_unpack_depth_span takes its
            # shortcut src >> 8 without the swap; the spec's swap is kept here)
            return ((z << np.uint32(8)) | stencil.astype(np.uint32)).tobytes(), stencil
        pairs = words.reshape(-1, 2).copy()
        stencil = self._map_stencil((pairs[:, 1] & 0xFF).astype(np.int64))
        d = pairs[:, 0].view(np.float32)
        if scaled:
            d = d * F32(t[12]) + F32(t[13])
        pairs[:, 0] = np.clip(d, F32(0.0), F32(1.0)).astype(np.float32).view(np.uint32)
        pairs[:, 1] = stencil
        return pairs.tobytes(), stencil

    def _stencil_ops(self, v):
        """_mesa_apply_stencil_transfer_ops on int64 indices in [0, 255]:
        shift, offset and GL_PIXEL_MAP_S_TO_S in a GLubyte array."""
        t = self.state.pixel_transfer
        shift, offset = t[2], t[3]
        v = (((v << shift) if shift > 0 else (v >> -shift)) + offset) & 0xFF
        if t[1]:
            table = np.array(self.maps[GL_PIXEL_MAP_S_TO_S], np.float64)
            v = table[v & (len(table) - 1)].astype(np.int64) & 0xFF
        return v

    def _map_stencil(self, values):
        """GL_MAP_STENCIL's table on int64 indices, then 8 bits (uint8)."""
        if self.state.pixel_transfer[1]:
            table = np.array(self.maps[GL_PIXEL_MAP_S_TO_S], np.float64)
            values = table[values & (len(table) - 1)].astype(np.int64)
        return (values & 0xFF).astype(np.uint8)

    def _draw_depth_stencil(self, x, y, width, height, data, type, stencil, invert):
        """Depth and stencil written together, as Mesa's drawpix ZS program:
        depth ALWAYS under the depth write mask, stencil REPLACE, no color."""
        s = self.state
        s.driver.flush()
        drawer = s.driver.pixel_drawer()
        zx, zy = s.pixel_zoom
        x1, y1 = float(F32(x + F32(width * F32(zx)))), float(F32(y + F32(height * F32(zy))))
        intformat = GL_DEPTH24_STENCIL8 if type == GL_UNSIGNED_INT_24_8 else GL_DEPTH32F_STENCIL8
        drawer.draw_depth_stencil(float(x), float(y), x1, y1, s.raster.position[2], width,
                                  height, (data, GL_DEPTH_STENCIL, type), intformat,
                                  (stencil.tobytes(), GL_RED, GL_UNSIGNED_BYTE), invert)

    def _draw_image(self, x, y, width, height, intformat, core, invert=False, depth=False,
                    stencil=False):
        """Draw a (width, height) image at window (x, y) zoomed, as Mesa's
        draw_textured_quad: ``core`` = (bytes, format, type) for a core
        texture of ``intformat``."""
        s = self.state
        s.driver.flush()
        drawer = s.driver.pixel_drawer()
        zx, zy = s.pixel_zoom
        x1, y1 = float(F32(x + F32(width * F32(zx)))), float(F32(y + F32(height * F32(zy))))
        t = s.pixel_transfer
        scale = (t[4], t[6], t[8], t[10])
        bias = (t[5], t[7], t[9], t[11])
        if depth or stencil:
            scale, bias = (1.0,) * 4, (0.0,) * 4
        if stencil:
            return drawer.draw_stencil(float(x), float(y), x1, y1, width, height, core, invert)
        maps = self.color_map_texels() if t[0] and not depth else None
        drawer.draw(float(x), float(y), x1, y1, s.raster.position[2], width, height,
                    intformat, core, scale, bias, invert, depth, maps)

    # -- glReadPixels -------------------------------------------------------------------
    def has_stencil(self):
        return int(queries.get(self.state, GL_STENCIL_BITS, "i")) > 0

    def read_pixels(self, x, y, width, height, format, type, into=None, limit=False):
        """glReadPixels' bytes laid out with the PACK store (None after an
        error); ``into``: the client buffer's bytes, kept where nothing is
        read (outside the frame, skipped by the layout).  ``limit``: the
        bytes a pack buffer holds from the offset (None: it is mapped; False:
        no pack buffer); an image
        whose part inside the frame ends past it is GL_INVALID_OPERATION
        (Mesa checks the clipped region: _mesa_validate_pbo_access)."""
        s = self.state
        s.asm.mesa_flush()
        if width < 0 or height < 0:
            return s.error(GL_INVALID_VALUE)
        color = format in _COLOR_FORMATS
        if not color and format != GL_DEPTH_COMPONENT and not self.has_stencil():
            return s.error(GL_INVALID_OPERATION)  # no buffer to read for the format
        err = P.check_format_type(format, type)
        if err:
            return s.error(err)
        if format == GL_COLOR_INDEX:
            return s.error(GL_INVALID_OPERATION)  # (no color index buffer)
        store = s.raster.pixel_store[0]
        size = P.image_size(width, height, 1, format, type, store, 2)
        out = np.zeros(size, np.uint8)
        if into is not None:
            prior = np.frombuffer(bytes(into), np.uint8)[:size]
            out[:len(prior)] = prior
        driver = s.driver
        # _mesa_clip_readpixels: only the part inside the frame is written
        cx0, cy0 = max(x, 0), max(y, 0)
        cx1, cy1 = min(x + width, driver.frame_width), min(y + height, driver.frame_height)
        if size == 0 or cx1 <= cx0 or cy1 <= cy0:
            return out.tobytes()
        w, h = cx1 - cx0, cy1 - cy0
        pixels = self._read_converted(cx0, cy0, w, h, format, type)
        if store[0] and P._swap_size(type) > 1:
            pixels = pixels.view(P._DTYPES[type][0]).byteswap().view(np.uint8)
        offset, row, _, span = P._layout(width, height, 1, format, type, store, 2)
        bpp = P._bytes_per_pixel(format, type)
        offset += (cy0 - y) * row + (cx0 - x) * bpp
        starts = offset + np.arange(h) * row
        if limit is not False and (limit is None or int(starts[-1]) + w * bpp > limit):
            return s.error(GL_INVALID_OPERATION)
        out[starts[:, None] + np.arange(w * bpp)] = pixels.reshape(h, w * bpp)
        return out.tobytes()

    def color_map_texels(self):
        """st_atom_pixeltransfer.c's 256 x 256 RGBA8 color map texture: R and
        B maps along S, G and A along T (util_pack_color rounding)."""
        size = 256
        idx = np.arange(size)
        r, g, b, a = (np.array(self.maps[GL_PIXEL_MAP_R_TO_R + c], np.float32) for c in range(4))
        out = np.empty((size, size, 4), np.float32)
        out[..., 0] = r[idx * len(r) // size][None, :]
        out[..., 1] = g[idx * len(g) // size][:, None]
        out[..., 2] = b[idx * len(b) // size][None, :]
        out[..., 3] = a[idx * len(a) // size][:, None]
        return np.rint(out * F32(255.0)).astype(np.uint8)

    def _transfer_active(self):
        t = self.state.pixel_transfer
        return bool(t[0]) or t[4:12] != TRANSFER_DEFAULTS[4:12]

    def _read_converted(self, x, y, width, height, format, type):
        """The rows (bottom first, tight) of the frame's pixels in the client's
        format and type, as flat uint8."""
        driver = self.state.driver
        if format == GL_DEPTH_COMPONENT:
            t = self.state.pixel_transfer
            if t[12] == 1.0 and t[13] == 0.0:
                return driver.read_core(x, y, width, height, format, type, np.uint8)
            depth = driver.read_core(x, y, width, height, format, GL_FLOAT, np.float32)
            depth = np.clip(depth * F32(t[12]) + F32(t[13]), F32(0.0), F32(1.0))
            return _pack_depth(depth, type).view(np.uint8)
        if format == GL_DEPTH_STENCIL:
            t = self.state.pixel_transfer
            scaled = t[12] != 1.0 or t[13] != 0.0
            if not (scaled or t[1] or t[2] or t[3]):
                return driver.read_core(x, y, width, height, format, type, np.uint8)
            # slow_read_depth_stencil_pixels_separate: the depth as float
            # (z24_unorm_to_z32_float, in double), the stencil as GLubyte, then
            # _mesa_pack_depth_stencil_span's scale and bias and stencil ops
            words = driver.read_core(x, y, width, height, format, GL_UNSIGNED_INT_24_8,
                                     np.uint32)
            d = ((words >> 8).astype(np.float64) * (1.0 / 0xFFFFFF)).astype(np.float32)
            if scaled:
                d = np.clip(d * F32(t[12]) + F32(t[13]), F32(0.0), F32(1.0))
            stencil = self._stencil_ops((words & 0xFF).astype(np.int64)).astype(np.uint32)
            if type == GL_UNSIGNED_INT_24_8:
                z = (d.astype(np.float32) * F32(0xFFFFFF)).astype(np.uint32)
                return ((z << np.uint32(8)) | stencil).view(np.uint8)
            pairs = np.empty((len(words), 2), np.uint32)
            pairs[:, 0] = d.astype(np.float32).view(np.uint32)
            pairs[:, 1] = stencil
            return pairs.reshape(-1).view(np.uint8)
        if format == GL_STENCIL_INDEX:
            t = self.state.pixel_transfer
            if not (t[1] or t[2] or t[3]):
                return driver.read_core(x, y, width, height, format, type, np.uint8)
            # _mesa_pack_stencil_span: shift, offset, GL_PIXEL_MAP_S_TO_S, then
            # the type's C cast
            v = self._stencil_ops(driver.read_core(x, y, width, height, format,
                                                   GL_UNSIGNED_BYTE, np.uint8).astype(np.int64))
            if type == GL_BYTE:
                v = v & 0x7F  # ((GLbyte) (s & 0x7f))
            if type in (GL_FLOAT, GL_HALF_FLOAT):
                out = v.astype(np.float32 if type == GL_FLOAT else np.float16)
            else:
                out = v.astype(P._DTYPES[type][0])
            return np.ascontiguousarray(out).view(np.uint8)
        if format in _CORE_READ and not self._transfer_active() and type not in _VIA_FLOAT:
            return driver.read_core(x, y, width, height, format, type, np.uint8)
        if format == GL_ALPHA and not self._transfer_active():
            dtype = P._DTYPES[type][0]
            rgba = driver.read_core(x, y, width, height, GL_RGBA, type, dtype)
            return np.ascontiguousarray(rgba.reshape(-1, 4)[:, 3]).view(np.uint8)
        # through RGBA float (read_rgba_pixels): transfer ops, luminance, clamping
        ub = driver.read_core(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, np.uint8)
        rgba = ub.reshape(-1, 4).astype(np.float32) * F32(1.0 / 255.0)
        if self._transfer_active():
            rgba = self.apply_transfer(rgba)
        if format in (GL_LUMINANCE, GL_LUMINANCE_ALPHA):
            # IMAGE_CLAMP (the RGB to luminance conversion of an unorm buffer)
            rgba = np.clip(rgba, F32(0.0), F32(1.0))
            lum = np.clip(rgba[:, 0] + rgba[:, 1] + rgba[:, 2], F32(0.0), F32(1.0))
            rgba = np.stack([lum, lum, lum, rgba[:, 3]], axis=1).astype(np.float32)
        return _pack_rgba_float(rgba, format, type)

    def depth_transfer_active(self):
        t = self.state.pixel_transfer
        return t[12] != 1.0 or t[13] != 0.0

    def _scale_bias_depth(self, d):
        """_mesa_scale_and_bias_depth on float32 depth values."""
        t = self.state.pixel_transfer
        return np.clip(d * F32(t[12]) + F32(t[13]), F32(0.0), F32(1.0)).astype(np.float32)

    def texture_unpack(self, blob, width, height, depth, format, type, store, base, name,
                       internal, dims):
        """pixels.unpack for glTexImage / glTexSubImage, with the pixel
        transfer Mesa's texstore applies: where scale and bias or the color
        maps are on, the image goes to RGBA float (_mesa_format_convert),
        through _mesa_apply_rgba_transfer_ops, and is stored from that
        float RGBA image as any other; a depth image under depth scale or
        bias goes to float through _mesa_unpack_depth_span, which core's
        texstore then stores as Mesa's does (the same function, from
        GL_FLOAT); texture.py's hook."""
        if base == GL_DEPTH_COMPONENT and format == GL_DEPTH_COMPONENT and \
                self.depth_transfer_active():
            core = P.unpack(blob, width, height, depth, format, type, store, base, name,
                            internal, dims)
            if core is None or not core[0]:
                return core
            d = self._scale_bias_depth(_depth_to_float(np.frombuffer(core[0], np.uint8), type))
            return d.tobytes(), GL_DEPTH_COMPONENT, GL_FLOAT
        if (not self._transfer_active() or format in (GL_COLOR_INDEX, GL_STENCIL_INDEX,
                                                       GL_DEPTH_COMPONENT, GL_DEPTH_STENCIL)
                or base in (GL_DEPTH_COMPONENT,) or blob is None):
            return P.unpack(blob, width, height, depth, format, type, store, base, name,
                            internal, dims)
        need = P.image_size(width, height, depth, format, type, store, dims)
        raw = P._client_bytes(blob, need, type, name)
        if raw is None:
            return None
        if need == 0:
            return P.unpack(blob, width, height, depth, format, type, store, base, name,
                            internal, dims)
        raw = P._gather(raw, width, height, depth, format, type, store, dims)
        rgba = _client_rgba_float(raw, width * height * depth, format, type, store[0])
        rgba = self.apply_transfer(rgba)
        tight = (0, 0, 0, 0, 0, 0, 0, 1)
        return P.unpack(np.ascontiguousarray(rgba, np.float32).tobytes(), width, height, depth,
                        GL_RGBA, GL_FLOAT, tight, base, name, internal, dims)

    def apply_transfer(self, rgba):
        """_mesa_apply_rgba_transfer_ops on (n, 4) float32: scale and bias,
        then the color maps (IMAGE_MAP_COLOR_BIT)."""
        t = self.state.pixel_transfer
        rgba = np.array(rgba, np.float32)
        if t[4:12] != TRANSFER_DEFAULTS[4:12]:
            for c in range(4):
                rgba[:, c] = rgba[:, c] * F32(t[4 + 2 * c]) + F32(t[5 + 2 * c])
        if t[0]:
            for c in range(4):
                table = np.array(self.maps[GL_PIXEL_MAP_R_TO_R + c], np.float32)
                scale = F32(len(table) - 1)
                v = np.clip(rgba[:, c], F32(0.0), F32(1.0))
                index = np.rint(v * scale).astype(np.int64)  # _mesa_lroundevenf
                rgba[:, c] = table[index]
        return rgba


# st_cb_drawpixels.c internal_format() for GL_DEPTH_COMPONENT
_DEPTH_INTERNAL = {GL_UNSIGNED_SHORT: GL_DEPTH_COMPONENT16,
                   GL_UNSIGNED_INT: GL_DEPTH_COMPONENT32, GL_FLOAT: GL_DEPTH_COMPONENT32F}
_INTEGER_FORMATS = frozenset(range(GL_RED_INTEGER, GL_LUMINANCE_ALPHA_INTEGER_EXT + 1)) | {
    GL_RG_INTEGER}


def _lroundf(v):
    """C's lroundf: halves away from zero."""
    v = float(v)
    return int(math.floor(v + 0.5)) if v >= 0 else -int(math.floor(-v + 0.5))


def _drawpix_internal_format(type):
    """st_cb_drawpixels.c internal_format(): the texture Mesa stores the image in."""
    return {GL_UNSIGNED_BYTE_3_3_2: GL_R3_G3_B2, GL_UNSIGNED_BYTE_2_3_3_REV: GL_R3_G3_B2,
            GL_UNSIGNED_SHORT_4_4_4_4: GL_RGBA4, GL_UNSIGNED_SHORT_4_4_4_4_REV: GL_RGBA4,
            GL_UNSIGNED_SHORT_5_6_5: GL_RGB565, GL_UNSIGNED_SHORT_5_6_5_REV: GL_RGB565,
            GL_UNSIGNED_SHORT_5_5_5_1: GL_RGB5_A1, GL_UNSIGNED_SHORT_1_5_5_5_REV: GL_RGB5_A1,
            GL_UNSIGNED_INT_10_10_10_2: GL_RGB10_A2,
            GL_UNSIGNED_INT_2_10_10_10_REV: GL_RGB10_A2,
            GL_UNSIGNED_SHORT: GL_RGBA16, GL_UNSIGNED_INT: GL_RGBA16,
            GL_BYTE: GL_RGBA8_SNORM, GL_SHORT: GL_RGBA16_SNORM, GL_INT: GL_RGBA16_SNORM,
            GL_HALF_FLOAT: GL_RGBA16F, GL_FLOAT: GL_RGBA32F,
            }.get(type, GL_RGBA8)


MAP_LINES = ("#define FF_PIXEL_MAPS 1",)


def _sampler0_unit(units):
    """The unit whose texture is sampler 0 of Mesa's fixed-function fragment
    program: the highest enabled (ff_fragment_shader.cpp declares each
    unit's sampler at the head of its IR, and the linker numbers them in
    that order; measured with one, two and three units)."""
    return max(i for i, u in enumerate(units) if u is not None)
_TEX0_LINES = {GL_TEXTURE_2D: "#define FF_PIXEL_MAP_TEX0_2D 1",
               GL_TEXTURE_1D: "#define FF_PIXEL_MAP_TEX0_1D 1"}


class PixelDrawer:
    """The program and buffers glDrawPixels draws with (one per renderer):
    shaders/drawpixels_vertex.glsl and drawpixels_fragment.glsl, the latter
    ff_fragment with the pixel's colour; a program per texturing key and
    scale-and-bias flag, as the glyph atlas keeps them for glBitmap."""

    UNIT = 14  # a texture unit of its own
    MAP_UNIT = 13  # GL_MAP_COLOR's table
    TEX0_UNIT = 12  # sampler 0's texture again, for GL_MAP_COLOR's second lookup

    def __init__(self, renderer):
        self.renderer = renderer
        self.mgl = renderer.mgl
        self.vbo = self.mgl.buffer(reserve=6 * 5 * 4, dynamic=True)
        self.tex_vbo = self.mgl.buffer(reserve=6 * 32 * 4, dynamic=True)
        self.programs = {}
        self.texture = None
        self.map_texture = None
        self.tex0_sampler = None

    def program_for(self, tex, scale_bias, lines=()):
        made = self.programs.get((tex, scale_bias, lines))
        if made is not None:
            return made
        from .program import resolve_includes
        from .texture_program import fragment_defines
        head = "#version 330 core\n"
        if scale_bias:
            head += "#define FF_PIXEL_SCALE_BIAS 1\n"
        head += "".join(line + "\n" for line in lines)
        if tex is not None:
            n = len(tex.units)
            head += "\n".join(fragment_defines(tex) + [
                "#define FF_TEXCOORD_FLAT 1",
                "#define FF_BITMAP_TEXCOORDS " + " ".join(
                    f"ff_out.texcoord[{i}] = a_btex{i};" for i in range(n)),
                "#define FF_BITMAP_TEXCOORD_INPUTS " + " ".join(
                    f"in vec4 a_btex{i};" for i in range(n))]) + "\n"
        program = self.mgl.program(vertex_shader=head + resolve_includes("drawpixels_vertex"),
                                   fragment_shader=head + resolve_includes("drawpixels_fragment"))
        if "u_pixels" in program:  # (not where GL_REPLACE makes the texel the colour)
            program["u_pixels"].value = self.UNIT
        content = [(self.vbo, "3f 2f", "a_clip", "a_uv")]
        if tex is not None:
            for name in program:
                if name.startswith("u_sampler"):
                    program[name].value = int(name[9:])
            fmt = " ".join("4f" if f"a_btex{i}" in program else "16x" for i in range(n))
            names = [f"a_btex{i}" for i in range(n) if f"a_btex{i}" in program]
            if names:  # (none where no unit samples: GL_DECAL of GL_LUMINANCE_ALPHA...)
                content.append((self.tex_vbo, fmt, *names))
        vao = self.mgl.vertex_array(program, content, skip_errors=True)
        made = self.programs[(tex, scale_bias, lines)] = (program, vao)
        return made

    def _quad(self, x0, y0, x1, y1, z, invert):
        """draw_textured_quad's vertices (see draw)."""
        renderer = self.renderer
        t_bot, t_top = (0.0, 1.0) if invert else (1.0, 0.0)
        fw, fh = F32(renderer.frame_width), F32(renderer.frame_height)
        two, one = F32(2.0), F32(1.0)
        cx0, cx1 = (F32(F32(F32(x0) / fw) * two) - one), (F32(F32(F32(x1) / fw) * two) - one)
        cy0, cy1 = (F32(F32(F32(y0) / fh) * two) - one), (F32(F32(F32(y1) / fh) * two) - one)
        cz = F32(F32(z) * two) - one
        v = [(cx0, cy1, cz, 0.0, t_bot), (cx1, cy1, cz, 1.0, t_bot),
             (cx1, cy0, cz, 1.0, t_top), (cx0, cy0, cz, 0.0, t_top)]
        return np.array([v[0], v[1], v[2], v[0], v[2], v[3]], np.float32)

    def draw_stencil(self, x0, y0, x1, y1, width, height, core, invert):
        """The stencil indices written where the quad covers, as Mesa's
        draw_textured_quad with write_stencil: stencil ALWAYS / REPLACE under
        the front write mask, no depth test, no color; the scissor applies."""
        renderer, raw = self.renderer, self.renderer.raw
        state = renderer.state
        program, vao = self.stencil_program()
        self.vbo.write(self._quad(x0, y0, x1, y1, 0.0, invert).tobytes())
        self._upload(width, height, GL_R8, core)
        renderer.sync_window_quad(depth_range=False)  # (no depth test)
        mask = state.stencil_writemasks[0] & 0xFF
        raw.glColorMask(0, 0, 0, 0)
        raw.glDisable(GL_DEPTH_TEST)
        raw.glEnable(GL_STENCIL_TEST)
        raw.glStencilOpSeparate(GL_FRONT_AND_BACK, GL_KEEP, GL_KEEP, GL_REPLACE)
        for bit in (0, 1, 2, 4, 8, 16, 32, 64, 128):
            write = mask if bit == 0 else mask & bit
            if bit and not write:
                continue
            raw.glStencilFuncSeparate(GL_FRONT_AND_BACK, GL_ALWAYS, 0 if bit == 0 else 0xFF, 0xFF)
            raw.glStencilMaskSeparate(GL_FRONT_AND_BACK, write)
            program["u_bit"].value = bit
            vao.render(GL_TRIANGLES, vertices=6)
        renderer.count_draw()
        renderer.invalidate()  # (the raster state is set again at the next draw)

    def draw_depth_stencil(self, x0, y0, x1, y1, z, width, height, depth_core, intformat,
                           stencil_core, invert):
        renderer, raw = self.renderer, self.renderer.raw
        state = renderer.state
        quad = self._quad(x0, y0, x1, y1, z, invert).tobytes()
        renderer.sync_window_quad()
        mask = state.stencil_writemasks[0] & 0xFF
        raw.glColorMask(0, 0, 0, 0)
        raw.glEnable(GL_DEPTH_TEST)  # (always passing, the depth write mask as it is)
        raw.glDepthFunc(GL_ALWAYS)
        raw.glEnable(GL_STENCIL_TEST)
        raw.glStencilOpSeparate(GL_FRONT_AND_BACK, GL_KEEP, GL_KEEP, GL_REPLACE)
        # the depth, and the stencil cleared where the quad covers
        program, vao = self.depth_program()
        program["u_raster_color"].value = (0.0, 0.0, 0.0, 0.0)
        self.vbo.write(quad)
        self._upload(width, height, intformat, depth_core)
        raw.glStencilFuncSeparate(GL_FRONT_AND_BACK, GL_ALWAYS, 0, 0xFF)
        raw.glStencilMaskSeparate(GL_FRONT_AND_BACK, mask)
        vao.render(GL_TRIANGLES, vertices=6)
        # then each bit of the stencil
        raw.glDepthMask(0)
        program, vao = self.stencil_program()
        self._upload(width, height, GL_R8, stencil_core)
        for bit in (1, 2, 4, 8, 16, 32, 64, 128):
            if not mask & bit:
                continue
            raw.glStencilFuncSeparate(GL_FRONT_AND_BACK, GL_ALWAYS, 0xFF, 0xFF)
            raw.glStencilMaskSeparate(GL_FRONT_AND_BACK, mask & bit)
            program["u_bit"].value = bit
            vao.render(GL_TRIANGLES, vertices=6)
        renderer.count_draw()
        renderer.invalidate()

    def stencil_program(self):
        return self._plain_program("drawpixels_stencil_fragment")

    def depth_program(self, lines=()):
        return self._plain_program("drawpixels_depth_fragment", lines)

    def _plain_program(self, fragment_chunk, lines=()):
        """The fixed program (no colour path) that writes stencil or depth;
        ``lines``: #defines (the depth one's alpha test)."""
        made = self.programs.get((fragment_chunk, lines))
        if made is None:
            from .program import resolve_includes
            head = "#version 330 core\n" + "".join(line + "\n" for line in lines)
            program = self.mgl.program(
                vertex_shader=head + resolve_includes("drawpixels_vertex"),
                fragment_shader=head + resolve_includes(fragment_chunk))
            program["u_pixels"].value = self.UNIT
            vao = self.mgl.vertex_array(program, [(self.vbo, "3f 2f", "a_clip", "a_uv")],
                                        skip_errors=True)
            made = self.programs[(fragment_chunk, lines)] = (program, vao)
        return made

    def _upload_maps(self, texels):
        raw = self.renderer.raw
        if self.map_texture is None:
            ids = (ctypes.c_uint * 1)()
            raw.glGenTextures(1, ids)
            self.map_texture = ids[0]
        raw.glActiveTexture(GL_TEXTURE0 + self.MAP_UNIT)
        raw.glBindTexture(GL_TEXTURE_2D, self.map_texture)
        raw.glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        buf = (ctypes.c_ubyte * texels.size).from_buffer_copy(texels.tobytes())
        raw.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 256, 256, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf)
        for pname in (GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER):
            raw.glTexParameteri(GL_TEXTURE_2D, pname, GL_NEAREST)
        for pname in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T):
            raw.glTexParameteri(GL_TEXTURE_2D, pname, GL_CLAMP_TO_EDGE)
        raw.glBindSampler(self.MAP_UNIT, 0)

    def _bind_tex0(self, obj):
        """Sampler 0's core texture (its levels and swizzle as bind_for_draw
        set them) on TEX0_UNIT with draw_textured_quad's sampler: nearest,
        no mipmap, clamped, no comparison."""
        raw = self.renderer.raw
        if self.tex0_sampler is None:
            ids = (ctypes.c_uint * 1)()
            raw.glGenSamplers(1, ids)
            self.tex0_sampler = ids[0]
            for pname in (GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER):
                raw.glSamplerParameteri(self.tex0_sampler, pname, GL_NEAREST)
            for pname in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R):
                raw.glSamplerParameteri(self.tex0_sampler, pname, GL_CLAMP_TO_EDGE)
        raw.glActiveTexture(GL_TEXTURE0 + self.TEX0_UNIT)
        raw.glBindTexture(obj.target, obj.core)
        raw.glBindSampler(self.TEX0_UNIT, self.tex0_sampler)

    def _upload(self, width, height, intformat, core):
        data, cformat, ctype = core
        raw = self.renderer.raw
        if self.texture is None:
            ids = (ctypes.c_uint * 1)()
            raw.glGenTextures(1, ids)
            self.texture = ids[0]
        raw.glActiveTexture(GL_TEXTURE0 + self.UNIT)
        raw.glBindTexture(GL_TEXTURE_2D, self.texture)
        raw.glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        buf = (ctypes.c_ubyte * max(len(data), 1)).from_buffer_copy(data or b"\0")
        raw.glTexImage2D(GL_TEXTURE_2D, 0, intformat, width, height, 0, cformat, ctype, buf)
        for pname in (GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER):
            raw.glTexParameteri(GL_TEXTURE_2D, pname, GL_NEAREST)
        for pname in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T):
            raw.glTexParameteri(GL_TEXTURE_2D, pname, GL_CLAMP_TO_EDGE)
        raw.glBindSampler(self.UNIT, 0)

    def draw(self, x0, y0, x1, y1, z, width, height, intformat, core, scale, bias,
             invert=False, depth=False, maps=None):
        renderer = self.renderer
        state = renderer.state
        from .texture import TexturingKey
        units = () if depth else state.textures.key()
        tex = TexturingKey(units, 0, 1) if units else None
        scale_bias = scale != (1.0, 1.0, 1.0, 1.0) or bias != (0.0, 0.0, 0.0, 0.0)
        from . import fog, fragment
        fog_lines = () if depth else fog.bitmap_defines(state)  # (as glBitmap's: fog.py)
        # the alpha test, depth images too: their fragments keep the raster
        # color's alpha, and draw_textured_quad leaves llvmpipe's depth-stencil-
        # alpha state as it is unless it writes stencil (fuzz seed 71028)
        alpha_lines = fragment.bitmap_defines(state)
        if depth:
            program, vao = self.depth_program(alpha_lines)
            program["u_raster_color"].value = tuple(state.raster.color)
        else:
            map_lines = () if maps is None else MAP_LINES
            tex0 = None
            if maps is not None and units:
                tex0 = state.textures.units[_sampler0_unit(units)].current()
                if tex0.target not in _TEX0_LINES:
                    raise NotImplementedError(
                        "fixedfunc's glDrawPixels: GL_MAP_COLOR with a 3D or cube map texture "
                        "on the highest enabled unit (Mesa's second map lookup reads it with "
                        "an undefined r)")
                map_lines += (_TEX0_LINES[tex0.target],)
            program, vao = self.program_for(tex, scale_bias, fog_lines + alpha_lines + map_lines)
            if maps is not None and "u_pixelmap" in program:
                self._upload_maps(maps)
                program["u_pixelmap"].value = self.MAP_UNIT
            if tex0 is not None and "u_pixelmap_tex0" in program:
                program["u_pixelmap_tex0"].value = self.TEX0_UNIT
        if alpha_lines and "u_alpha_ref" in program:  # (GL_NEVER tests no reference)
            program["u_alpha_ref"].value = fragment.alpha_ref_8bit(state.alpha_func[1])
        if fog_lines:
            fog.bitmap_upload(state, program)
        # draw_textured_quad: t from tBot at y1 to tTop at y0, inverted for
        # glCopyPixels (its texture holds the frame's rows, top first)
        t_bot, t_top = (0.0, 1.0) if invert else (1.0, 0.0)
        # clip coordinates as it forms them, in GLfloat
        fw, fh = F32(renderer.frame_width), F32(renderer.frame_height)
        two, one = F32(2.0), F32(1.0)
        cx0, cx1 = (F32(F32(F32(x0) / fw) * two) - one), (F32(F32(F32(x1) / fw) * two) - one)
        cy0, cy1 = (F32(F32(F32(y0) / fh) * two) - one), (F32(F32(F32(y1) / fh) * two) - one)
        cz = F32(F32(z) * two) - one
        # st_draw_quad's triangle fan: lower-left, lower-right, upper-right,
        # upper-left (its y0/y1 named for gallium's top-down window)
        v = [(cx0, cy1, cz, 0.0, t_bot), (cx1, cy1, cz, 1.0, t_bot),
             (cx1, cy0, cz, 1.0, t_top), (cx0, cy0, cz, 0.0, t_top)]
        quad = np.array([v[0], v[1], v[2], v[0], v[2], v[3]], np.float32)
        self.vbo.write(quad.tobytes())
        if tex is not None:
            # unit 0 reads the current texture coordinates (Mesa's drawpixels
            # lowering replaces TEX0 by gl_MultiTexCoord0); the others read
            # (0, 0, 0, 0), q = 0 included: their TEX1..7 inputs are varyings
            # that st_make_passthrough_vertex_shader's POS, COL0, TEX0 leave
            # unwritten, which llvmpipe's draw module fills with zeros
            # (draw_emit_vertex_attr's DRAW_ATTR_NONEXIST; fuzz seed 6116)
            n = len(units)
            coords = [tuple(state.asm.current_texcoord(0))] + [(0.0, 0.0, 0.0, 0.0)] * (n - 1)
            tdata = np.tile(np.array(coords, np.float32).reshape(1, 4 * n), (6, 1))
            if self.tex_vbo.size < tdata.nbytes:
                self.tex_vbo.orphan(tdata.nbytes)
            self.tex_vbo.write(tdata.tobytes())
            textures = state.textures
            textures.bind_for_draw(units)
            if "u_env_color" in program:
                env = program["u_env_color"]  # (as long as the program kept it: the
                # units up to the last whose environment reads its color)
                env.write(textures.uniforms(units)["u_env_color"][:16 * env.array_length])
            if maps is not None:
                self._bind_tex0(textures.units[_sampler0_unit(units)].current())
        if scale_bias and "u_pt_scale" in program:
            program["u_pt_scale"].value = tuple(scale)
            program["u_pt_bias"].value = tuple(bias)
        self._upload(width, height, intformat, core)
        # Their fragments face front whatever glFrontFace says, as in Mesa
        # (two-sided stencil; draw_textured_quad's rasterizer state is its
        # own): st_draw_quad's fan winds clockwise here (fuzz seed 88).
        renderer.sync_window_quad(GL_CW)
        vao.render(GL_TRIANGLES, vertices=6)
        renderer.count_draw()


_COLOR_FORMATS = frozenset((GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB, GL_RGBA,
                            GL_BGR, GL_BGRA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                            GL_ABGR_EXT, GL_RG, GL_COLOR_INDEX))
# formats the core profile reads itself, with every type Mesa takes for them
_CORE_READ = frozenset((GL_RED, GL_GREEN, GL_BLUE, GL_RGB, GL_RGBA, GL_BGR,
                        GL_BGRA, GL_RG))


# types whose conversion from the RGBA8 frame compat Mesa does on the CPU through
# float (the core profile's reading of them rounds differently)
_VIA_FLOAT = frozenset((GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV))


@functools.lru_cache(maxsize=None)
def _srgb_tables():
    """Mesa's sRGB tables, as src/util/format_srgb.py generates them: made
    at first use (3.4 million pow calls: seconds, not at import)."""
    def to_linear(x):
        return x / 12.92 if x <= 0.04045 else math.pow((x + 0.055) / 1.055, 2.4)

    def to_srgb(x):
        return 1.055 * math.pow(x, 0.41666666) - 0.055 if x >= 0.0031308 else 12.92 * x
    linear = np.array([float("%.7e" % to_linear(i / 255.0)) for i in range(256)], np.float32)
    numexp, mantissa_msb, stepshift, mantshift = 13, 3, 5, 12
    nbuckets = numexp << mantissa_msb
    bucketsize = (1 << (23 - mantissa_msb)) >> stepshift
    js = [(i << stepshift) >> mantshift for i in range(bucketsize)]
    sum_aa, sum_ab, sum_bb = float(bucketsize), float(sum(js)), float(sum(j * j for j in js))
    inv_det = 1.0 / (sum_aa * sum_bb - sum_ab * sum_ab)
    table = []
    for bucket in range(nbuckets):
        start = ((127 - numexp) << 23) + bucket * (bucketsize << stepshift)
        ints = start + (np.arange(bucketsize, dtype=np.int64) << stepshift)
        floats = ints.astype(np.uint32).view(np.float32).astype(np.float64)
        vals = [to_srgb(f) * 255.0 + 0.5 for f in floats.tolist()]
        sum_a = sum(vals)
        sum_b = sum(j * v for j, v in zip(js, vals))
        a = inv_det * (sum_bb * sum_a - sum_ab * sum_b)
        b = inv_det * (sum_aa * sum_b - sum_ab * sum_a)
        table.append((int(a * 65536.0 / 512.0 + 0.5) << 16) + int(b * 65536.0 + 0.5))
    return linear, np.array(table, np.uint64)


def _linear_to_srgb8(x):
    """util_format_linear_float_to_srgb_8unorm, elementwise."""
    x = np.asarray(x, np.float32)
    almostone = np.uint32(0x3F7FFFFF).view(np.float32)
    minval = np.uint32((127 - 13) << 23).view(np.float32)
    x = np.where(x > minval, x, minval)
    x = np.where(x > almostone, almostone, x).astype(np.float32)
    bits = x.view(np.uint32).astype(np.uint64)
    tab = _srgb_tables()[1][(bits - np.uint64((127 - 13) << 23)) >> np.uint64(20)]
    bias = (tab >> np.uint64(16)) << np.uint64(9)
    scale = tab & np.uint64(0xFFFF)
    t = (bits >> np.uint64(12)) & np.uint64(0xFF)
    return ((bias + scale * t) >> np.uint64(16)).astype(np.uint8)


def configure_window(ctx, accum):
    """A GLUT window's visual as freeglut gets it from Mesa's GLX: an
    accumulation buffer only with GLUT_ACCUM, and a color buffer glAccum
    reads and writes as sRGB (the visual is sRGB-capable: Mesa's accum.c
    converts through the renderbuffer's B8G8R8A8_SRGB format)."""
    pixel = ctx.state.pixel
    pixel.accum_bits = 16 if accum else 0
    pixel.srgb = True


def _to_short(x):
    """C's (GLshort) of a float: truncation toward zero, wrapping past 16 bits
    as gcc's conversion through int does."""
    t = np.trunc(np.asarray(x, np.float32)).astype(np.float64)
    t = np.nan_to_num(t, nan=0.0, posinf=2147483647.0, neginf=-2147483648.0)
    return np.clip(t, -2147483648.0, 2147483647.0).astype(np.int64).astype(np.int16)


def _float_to_short(x):
    """FLOAT_TO_SHORT (macros.h): ((GLint) (x * 65535.0f) - 1) / 2."""
    i = int(F32(F32(x) * F32(65535.0)))
    return int(np.int16((i - 1) // 2 if i - 1 >= 0 else -((1 - i) // 2)))


def _float_to_uint(x):
    """FLOAT_TO_UINT: (GLuint) (x * 4294967295.0), in double."""
    v = float(F32(x)) * 4294967295.0
    return int(v) & 0xFFFFFFFF  # (x86-64: through a 64-bit integer, wrapped)


def _client_rgba_float(raw, count, format, type, swap):
    """Client pixels (tight rows, flat uint8) as (count, 4) float32 RGBA, as
    _mesa_format_convert makes RGBA32_FLOAT of them (unorm x * (1 / max),
    snorm clamped at -1, half and float as they are; missing R, G, B are 0,
    a missing A 1; luminance fills R, G and B)."""
    if swap and P._swap_size(type) > 1:
        raw = raw.view(P._DTYPES[type][0]).byteswap().view(np.uint8)
    if (format, type) in P._BYTE_ORDER:
        format, type = P._BYTE_ORDER[format, type], GL_UNSIGNED_BYTE
    if type in P._FIELDS:
        words = raw.view(P._DTYPES[type][0])
        fields, bits = P._unpack_fields(words, type)
        rgba = np.ones((count, 4), np.float32)
        for slot in range(4):
            if bits[slot]:
                rgba[:, slot] = fields[:, slot].astype(np.float32) * F32(1.0 / ((1 << bits[slot]) - 1))
        if format == GL_BGRA:
            rgba = rgba[:, [2, 1, 0, 3]]
        elif format == GL_ABGR_EXT:
            rgba = rgba[:, [3, 2, 1, 0]]
        return rgba
    if type == GL_FLOAT:
        values = raw.view(np.float32).astype(np.float32)
    elif type == GL_HALF_FLOAT:
        values = raw.view(np.float16).astype(np.float32)
    else:
        dtype = P._DTYPES[type][0]
        v = raw.view(dtype)
        m = float(np.iinfo(dtype).max)
        values = v.astype(np.float32) * F32(1.0 / m)
        if np.issubdtype(dtype, np.signedinteger):
            values = np.maximum(values, F32(-1.0))
    values = values.reshape(count, P._COMPONENTS[format])
    rgba = np.zeros((count, 4), np.float32)
    rgba[:, 3] = 1.0
    for slot, src in enumerate(P._TO_RGBA[format]):
        if src == "1":
            rgba[:, slot] = 1.0
        elif src != "0":
            rgba[:, slot] = values[:, src]
    return rgba


def _depth_to_float(raw, type):
    """_mesa_unpack_depth_span's conversion of depth values to GLfloat
    (UBYTE_TO_FLOAT, BYTE_TO_FLOATZ, USHORT_TO_FLOAT, SHORT_TO_FLOATZ,
    INT_TO_FLOAT, UINT_TO_FLOAT), flat float32."""
    if type == GL_FLOAT:
        return raw.view(np.float32).astype(np.float32)
    if type == GL_HALF_FLOAT:
        return raw.view(np.float16).astype(np.float32)
    v = raw.view(P._DTYPES[type][0])
    if type == GL_UNSIGNED_BYTE:
        return (v.astype(np.float32) / F32(255.0)).astype(np.float32)
    if type == GL_UNSIGNED_SHORT:
        return v.astype(np.float32) * F32(F32(1.0) / F32(65535.0))
    if type in (GL_BYTE, GL_SHORT):
        m = F32(F32(1.0) / F32(255.0 if type == GL_BYTE else 65535.0))
        f = (F32(2.0) * v.astype(np.float32) + F32(1.0)) * m
        return np.where(v == 0, F32(0.0), f).astype(np.float32)
    if type == GL_UNSIGNED_INT:
        return (v.astype(np.float64) * (1.0 / 4294967295.0)).astype(np.float32)
    # GL_INT: ((2.0F * I + 1.0F) * (1.0F / 4294967294.0)), the product in double
    f = (F32(2.0) * v.astype(np.float32) + F32(1.0)).astype(np.float64)
    return (f * (float(F32(1.0)) / 4294967294.0)).astype(np.float32)


def _float_to_unorm(x, bits):
    """_mesa_float_to_unorm: 0 below 0, the maximum above 1, else round half
    even of the float32 x * max (1.0 itself wraps at 32 bits, as in C)."""
    x = np.asarray(x, np.float32)
    m = (1 << bits) - 1
    prod = np.rint(x * F32(m)).astype(np.float64)
    out = np.where(x < 0, 0.0, np.where(x > 1, float(m), prod)).astype(np.uint64)
    return out & np.uint64((1 << bits) - 1)


def _float_to_snorm(x, bits):
    """_mesa_float_to_snorm: -max below -1, max above 1, else round half even
    of x * max (1.0 wrapping at 32 bits)."""
    m = (1 << (bits - 1)) - 1
    x = np.asarray(x, np.float32)
    prod = np.rint(x * F32(m)).astype(np.float64)
    out = np.where(x < -1, -float(m), np.where(x > 1, float(m), prod)).astype(np.int64)
    return ((out + (1 << (bits - 1))) & ((1 << bits) - 1)) - (1 << (bits - 1))


def _float_to_type(values, type):
    """(n, k) float32 as the type's (n, k) array (_mesa_format_convert from
    float, basic types)."""
    if type == GL_FLOAT:
        return np.ascontiguousarray(values, np.float32)
    if type == GL_HALF_FLOAT:
        return np.ascontiguousarray(values, np.float16).view(np.uint16)
    dtype = P._DTYPES[type][0]
    bits = np.dtype(dtype).itemsize * 8
    if np.issubdtype(dtype, np.signedinteger):
        return _float_to_snorm(values, bits).astype(dtype)
    return _float_to_unorm(values, bits).astype(dtype)


def _pack_depth(depth, type):
    """_mesa_pack_depth_span: the depth values (float32) in ``type``, with
    Mesa's macros (FLOAT_TO_UBYTE truncates, FLOAT_TO_BYTE ...)."""
    d = np.asarray(depth, np.float32)
    if type == GL_UNSIGNED_BYTE:
        return np.trunc(d * F32(255.0)).astype(np.int64).astype(np.uint8)
    if type == GL_BYTE:
        i = np.trunc(F32(255.0) * d).astype(np.int64) - 1
        return (np.sign(i) * (np.abs(i) // 2)).astype(np.int8)
    if type == GL_UNSIGNED_SHORT:
        return np.rint(d * F32(65535.0)).astype(np.int64).astype(np.uint16)
    if type == GL_SHORT:
        i = np.trunc(F32(65535.0) * d).astype(np.int64) - 1
        return (np.sign(i) * (np.abs(i) // 2)).astype(np.int16)
    if type == GL_INT:
        return np.trunc(2147483647.0 * d.astype(np.float64)).astype(np.int64).astype(np.int32)
    if type == GL_UNSIGNED_INT:
        return np.trunc(d.astype(np.float64) * 4294967295.0).astype(np.uint64).astype(np.uint32)
    if type == GL_HALF_FLOAT:
        return d.astype(np.float16).view(np.uint16)
    return d


def _pack_fields(rgba, format, type):
    """Packed-type pixels from RGBA float as util_format packs them: each
    field clamped and rounded half away from zero (util_iround)."""
    if format == GL_BGRA:
        rgba = rgba[:, [2, 1, 0, 3]]
    elif format == GL_ABGR_EXT:
        rgba = rgba[:, [3, 2, 1, 0]]
    dtype = P._DTYPES[type][0]
    shift = np.dtype(dtype).itemsize * 8
    word = np.zeros(len(rgba), np.uint64)
    for slot, bits in P._FIELDS[type]:
        shift -= bits
        m = (1 << bits) - 1
        v = np.clip(rgba[:, slot], F32(0.0), F32(1.0)) * F32(m)
        word |= np.floor(v + F32(0.5)).astype(np.uint64) << np.uint64(shift)
    return word.astype(dtype)


def _pack_rgba_float(rgba, format, type):
    """(n, 4) float32 RGBA as the client's format and type, tight, flat uint8."""
    if (format, type) in P._BYTE_ORDER:  # arrays of bytes to Mesa
        format, type = P._BYTE_ORDER[format, type], GL_UNSIGNED_BYTE
    if type in P._FIELDS:
        return _pack_fields(rgba, format, type).view(np.uint8)
    if format == GL_ABGR_EXT:
        picked = rgba[:, [3, 2, 1, 0]]
    else:
        picked = rgba[:, list(P._FROM_RGBA[format])]
    return np.ascontiguousarray(_float_to_type(picked, type)).view(np.uint8).reshape(-1)


def install(state):
    """Hang the pixel state on a new State (state.py's hook), and its commands
    as State methods, so display lists record them and glBegin/glEnd
    refuses them like any other state call."""
    state.pixel = ps = PixelState(state)
    state.set_pixel_zoom = ps.pixel_zoom
    state.set_pixel_transfer = ps.pixel_transfer
    state.set_pixel_map = ps.pixel_map
    state.set_clear_accum = ps.set_clear_accum
    state.accum = ps.accum_op
    state.draw_pixels = ps.draw_pixels
    state.copy_pixels = ps.copy_pixels


# -- glGet ----------------------------------------------------------------------------------
def _register_queries():
    entries = {
        "GL_ZOOM_X": ("f", lambda s: (s.pixel_zoom[0],)),
        "GL_ZOOM_Y": ("f", lambda s: (s.pixel_zoom[1],)),
        "GL_MAP_COLOR": ("b", lambda s: (s.pixel_transfer[0],)),
        "GL_MAP_STENCIL": ("b", lambda s: (s.pixel_transfer[1],)),
        "GL_INDEX_SHIFT": ("i", lambda s: (s.pixel_transfer[2],)),
        "GL_INDEX_OFFSET": ("i", lambda s: (s.pixel_transfer[3],)),
        "GL_ACCUM_CLEAR_VALUE": ("n", lambda s: s.clear_accum),
        "GL_MAX_PIXEL_MAP_TABLE": ("i", lambda s: (MAX_PIXEL_MAP_TABLE,)),
    }
    for i, name in enumerate(("RED_SCALE", "RED_BIAS", "GREEN_SCALE", "GREEN_BIAS",
                              "BLUE_SCALE", "BLUE_BIAS", "ALPHA_SCALE", "ALPHA_BIAS",
                              "DEPTH_SCALE", "DEPTH_BIAS")):
        entries["GL_" + name] = ("f", lambda s, i=i: (s.pixel_transfer[4 + i],))
    for i, m in enumerate(PIXEL_MAPS):
        entries[GL_PIXEL_MAP_I_TO_I_SIZE + i] = ("i", lambda s, m=m: (len(s.pixel.maps[m]),))
    # Mesa's visual with an accumulation buffer (RGBA16_SNORM): 16 bits a channel
    for c in ("RED", "GREEN", "BLUE", "ALPHA"):
        entries[f"GL_ACCUM_{c}_BITS"] = ("i", lambda s: (s.pixel.accum_bits,))
    queries.register(entries)


_register_queries()


# -- the gl functions ---------------------------------------------------------------------
# Compiled into display lists (GL 2.1 section 5.4): glPixelZoom, glPixelTransfer,
# glPixelMap, glAccum, glClearAccum, glDrawPixels (its pixels read at the call),
# glCopyPixels.  Executed at once: glReadPixels, glGetPixelMap.
__all__ = []


def _export(func):
    __all__.append(func.__name__)
    return func


def _now():
    """The PixelState for a command that is not compiled (None inside
    glBegin/glEnd, after recording GL_INVALID_OPERATION)."""
    state = _gl._ctx.state
    if state.asm.mode is not None:
        state.error(GL_INVALID_OPERATION)
        return None
    return state.pixel


@_export
def glPixelZoom(xfactor, yfactor):
    _gl._s.set_pixel_zoom(float(xfactor), float(yfactor))


@_export
def glPixelTransferf(pname, param):
    _gl._s.set_pixel_transfer(int(pname), float(param))


@_export
def glPixelTransferi(pname, param):
    _gl._s.set_pixel_transfer(int(pname), float(F32(int(param))))


def _ushort_pointer_check(values, dtype, argument):
    """PyOpenGL's GLushort array handler takes no plain int (ctypes' error)."""
    if dtype is np.uint16 and type(values) is int:
        raise ctypes.ArgumentError(
            f"argument {argument}: TypeError: No array-type handler for type ctypes.c_ushort "
            f"(value: c_ushort({values})) registered")


def _map_values(mapsize, values, dtype, map=None):
    mapsize = int(mapsize)
    _ushort_pointer_check(values, dtype, 3)
    from .constants import GL_PIXEL_UNPACK_BUFFER
    state = _gl._ctx.state
    buf = state.buffers.bound[GL_PIXEL_UNPACK_BUFFER]
    if buf is not None:
        # The values are at an offset into the pixel unpack buffer (None: 0,
        # a ctypes.c_void_p; anything else is PyOpenGL's array, whose address
        # is past the buffer's end): Mesa's size checks, then
        # validate_pbo_access's GL_INVALID_OPERATION, then the map's enum.
        size_ok = 1 <= mapsize <= MAX_PIXEL_MAP_TABLE and not (
            GL_PIXEL_MAP_S_TO_S <= int(map) <= GL_PIXEL_MAP_I_TO_A and mapsize & (mapsize - 1))
        if not size_ok:
            return np.zeros(max(mapsize, 0) if mapsize <= MAX_PIXEL_MAP_TABLE else 0, dtype)
        offset = 0 if values is None else (values.value or 0) \
            if isinstance(values, ctypes.c_void_p) else None
        n = mapsize * np.dtype(dtype).itemsize
        if offset is None or offset + n > len(buf.data):
            state.error(GL_INVALID_OPERATION)
            return _PBO_ERROR
        return np.frombuffer(buf.data[offset:offset + n].tobytes(), dtype)
    if values is None:
        return None
    if isinstance(values, ctypes.Array):
        arr = np.frombuffer(bytes(values), dtype)
    elif type(values) in (tuple, list) and np.dtype(dtype).kind == "u":
        # PyOpenGL's list handler: a float is a TypeError, ints wrap as in C
        arr = np.array(_gl._flat_any(values, "I" if np.dtype(dtype).itemsize == 4 else "H"),
                       np.int64).astype(dtype)
    elif isinstance(values, (bytes, bytearray, memoryview)):  # (raw data, as PyOpenGL passes it)
        raw = bytes(values)
        arr = np.frombuffer(raw[:len(raw) - len(raw) % np.dtype(dtype).itemsize], dtype)
    else:
        arr = np.ravel(np.asarray(values, dtype))
    if mapsize > 0 and arr.size < mapsize:
        raise ValueError(f"glPixelMap: {arr.size} values given for a map of {mapsize}")
    return arr[:max(mapsize, 0)]


_PBO_ERROR = np.zeros(0, np.float32)  # (_map_values: the pixel unpack buffer's error)


def _pixel_map(map, mapsize, values):
    if values is _PBO_ERROR:
        return
    map, mapsize = int(map), int(mapsize)
    if mapsize < 1 or mapsize > MAX_PIXEL_MAP_TABLE:
        values = [0.0] * (0 if mapsize < 1 else MAX_PIXEL_MAP_TABLE + 1)  # (the size error)
    _gl._s.set_pixel_map(map, tuple(float(v) for v in values))


@_export
def glPixelMapfv(map, mapsize, values=None):
    vals = _map_values(mapsize, values, np.float32, map)
    _pixel_map(map, mapsize, [] if vals is None else vals)


@_export
def glPixelMapuiv(map, mapsize, values=None):
    vals = _map_values(mapsize, values, np.uint32, map)
    if vals is _PBO_ERROR:
        return
    vals = [] if vals is None else vals
    if int(map) in (GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S):
        floats = [float(F32(int(v))) for v in vals]
    else:   # UINT_TO_FLOAT: (GLfloat) (u * (1.0F / 4294967295.0)), in double
        floats = [float(F32(int(v) * (float(F32(1.0)) / 4294967295.0))) for v in vals]
    _pixel_map(map, mapsize, floats)


@_export
def glPixelMapusv(map, mapsize, values=None):
    vals = _map_values(mapsize, values, np.uint16, map)
    if vals is _PBO_ERROR:
        return
    vals = [] if vals is None else vals
    if int(map) in (GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S):
        floats = [float(F32(int(v))) for v in vals]
    else:   # USHORT_TO_FLOAT: (GLfloat) u * (1.0F / 65535.0F)
        floats = [float(F32(F32(int(v)) * F32(F32(1.0) / F32(65535.0)))) for v in vals]
    _pixel_map(map, mapsize, floats)


def _get_pixel_map(map, values, kind, dtype):
    _ushort_pointer_check(values, dtype, 2)
    from .constants import GL_PIXEL_PACK_BUFFER
    buf = _gl._ctx.state.buffers.bound[GL_PIXEL_PACK_BUFFER]
    if values is None and int(map) not in PIXEL_MAPS:
        # PyOpenGL sizes its output from GL_PIXEL_MAP_*_SIZE: no such pname
        raise KeyError(f"Unknown specifier {int(map)}")
    p = _now()
    if p is None:
        return None
    out = p.get_pixel_map(int(map), kind)
    if out is None:
        return None
    if buf is not None:
        # Into the pixel pack buffer at an offset (a ctypes.c_void_p, returned
        # as PyOpenGL returns it); anything else is PyOpenGL's array, at an
        # address past its end: validate_pbo_access's GL_INVALID_OPERATION.
        offset = values.value or 0 if isinstance(values, ctypes.c_void_p) else None
        if offset is None or offset + out.nbytes > len(buf.data):
            _gl._ctx.state.error(GL_INVALID_OPERATION)
            return None
        buf.data[offset:offset + out.nbytes] = out.view(np.uint8)
        return values
    if values is not None:
        if isinstance(values, (bytes, str)):
            raise TypeError(f"glGetPixelMap: cannot write the map into an immutable "
                            f"{type(values).__name__}")
        if isinstance(values, (list, tuple)):
            values = np.array(values, out.dtype)  # (PyOpenGL's converted array comes back)
        flat = np.frombuffer(values, np.uint8) if isinstance(values, bytearray) else \
            np.asarray(values).reshape(-1)
        if flat.nbytes < out.nbytes:
            raise ValueError(f"glGetPixelMap: the array holds {flat.nbytes} bytes, but the map "
                             f"needs {out.nbytes} bytes ({out.size} values)")
        flat.view(np.uint8)[:out.nbytes] = out.view(np.uint8)
        return values
    return out[0] if out.size == 1 else out


@_export
def glGetPixelMapfv(map, values=None):
    return _get_pixel_map(map, values, "f", np.float32)


@_export
def glGetPixelMapuiv(map, values=None):
    return _get_pixel_map(map, values, "ui", np.uint32)


@_export
def glGetPixelMapusv(map, values=None):
    return _get_pixel_map(map, values, "us", np.uint16)


@_export
def glAccum(op, value):
    _gl._s.accum(int(op), float(value))


@_export
def glClearAccum(red, green, blue, alpha):
    _gl._s.set_clear_accum(float(red), float(green), float(blue), float(alpha))


# -- glReadPixels ---------------------------------------------------------------------------
@_export
def glReadPixels(x, y, width, height, format, type, array=None, outputType=bytes):
    """PyOpenGL's (OpenGL/GL/images.py): without ``array``, the PACK store set
    as SetupPixelRead sets it and a zero array of shape (width, height[,
    components]) filled with what GL writes, GL_UNSIGNED_BYTE as bytes unless
    ``outputType`` is not bytes; with ``array``, that array (converted to the
    type's dtype) with the store as it is; an integer is an address."""
    from .texgl import _COMPONENTS, _IMAGE_DTYPES, _TIGHT_PACK, _setup_pixel_read
    x, y, width, height = int(x), int(y), int(width), int(height)
    format, type = int(format), int(type)
    dtype = np.dtype(_IMAGE_DTYPES[type])  # (PyOpenGL's KeyError for other types)
    p = _now()
    if p is None:
        return None
    state = _gl._ctx.state
    buffer = state.buffers.bound[GL_PIXEL_PACK_BUFFER]
    if buffer is not None and isinstance(array, (int, ctypes.c_void_p)):
        # An offset into the pixel pack buffer (PyOpenGL passes an int or a
        # c_void_p as the pointer, and returns it).
        offset = array.value or 0 if isinstance(array, ctypes.c_void_p) else int(array)
        store = buffer.data[offset:]
        data = p.read_pixels(x, y, width, height, format, type, into=store.tobytes(),
                             limit=None if buffer.mapped else len(store))
        if data:
            n = min(len(data), len(store))
            store[:n] = np.frombuffer(data, np.uint8, n)
        return array
    owned = array is None
    if owned:
        _setup_pixel_read(state.raster, 3)
        count = _COMPONENTS.get(format)
        if count is None:
            raise ValueError(f"Unrecognised image format: {format!r}")
        dims = [width, height]
        if count > 1:
            if type not in _TIGHT_PACK:
                dims.append(count)
            elif _TIGHT_PACK[type] < count:
                raise ValueError(f"Image type: {type} supports {_TIGHT_PACK[type]} "
                                 f"components, but format {format} requires {count} components")
        array = np.zeros(dims, dtype)
    elif isinstance(array, int):
        data = p.read_pixels(x, y, width, height, format, type)
        if data:
            ctypes.memmove(array, data, len(data))
        return array
    else:
        array = _output_array(array, dtype, "glReadPixels")
    buf = array.reshape(-1).view(np.uint8)
    if width >= 0 and height >= 0 and format in P._COMPONENTS:
        try:
            need = P.image_size(width, height, 1, format, type, state.raster.pixel_store[0], 2)
        except KeyError:
            need = 0
        if need > buf.size:
            raise ValueError(f"glReadPixels: the array holds {buf.size} bytes, but the image "
                             f"needs {need} bytes with this size, format, type and pack store")
    data = p.read_pixels(x, y, width, height, format, type, into=buf.tobytes())
    if data:
        n = min(len(data), buf.size)
        buf[:n] = np.frombuffer(data, np.uint8, n)
    if owned and outputType is bytes and type == GL_UNSIGNED_BYTE:
        return array.tobytes()
    return array


def _output_array(array, dtype, name):
    """A client's output buffer as PyOpenGL's array handlers give it to GL:
    a numpy array of the type's dtype (a converted copy otherwise), a ctypes
    array or bytearray in place; immutable bytes are refused (PyOpenGL would
    let GL write into them)."""
    if isinstance(array, (bytes, str)):
        raise TypeError(f"{name}: cannot write pixels into an immutable {type(array).__name__}")
    if isinstance(array, (ctypes.Array, bytearray)):
        return np.frombuffer(memoryview(array).cast("B"), np.uint8).view(dtype) \
            if memoryview(array).nbytes % dtype.itemsize == 0 else \
            np.frombuffer(memoryview(array).cast("B"), np.uint8)
    return np.ascontiguousarray(array, dtype)


# -- glDrawPixels / glCopyPixels ----------------------------------------------------------
@_export
def glDrawPixels(width, height, format, type, pixels):
    """The pixels are read now, with the UNPACK store in force (a display list
    keeps them: GL 2.1 section 5.4)."""
    from .texgl import _pixels
    width, height, format, type = int(width), int(height), int(format), int(type)
    data = _pixels(pixels, width, height, 1, format, type, 2, "glDrawPixels")
    _gl._s.draw_pixels(width, height, format, type, data)


@_export
def glCopyPixels(x, y, width, height, type):
    _gl._s.copy_pixels(int(x), int(y), int(width), int(height), int(type))


_TYPED = (("b", GL_BYTE, np.int8), ("d", GL_DOUBLE, np.float64), ("f", GL_FLOAT, np.float32),
          ("i", GL_INT, np.int32), ("s", GL_SHORT, np.int16), ("ub", GL_UNSIGNED_BYTE, np.uint8),
          ("ui", GL_UNSIGNED_INT, np.uint32), ("us", GL_UNSIGNED_SHORT, np.uint16))


def _typed_functions():
    out = {}
    for suffix, gltype, dtype in _TYPED:
        def read(x, y, width, height, format, type=gltype, array=None, outputType=bytes):
            return glReadPixels(x, y, width, height, format, type, array, outputType)
        read.__name__ = read.__qualname__ = "glReadPixels" + suffix
        out[read.__name__] = read
        if suffix == "d":
            continue

        def draw(format, pixels, _t=gltype, _d=dtype):
            # PyOpenGL's typed image input: the array's dimensions give the
            # size, width first (an (a, b, c) array is a wide and b high)
            a = np.ascontiguousarray(np.asarray(pixels, _d))
            width = a.shape[0] if a.ndim > 0 else 1
            height = a.shape[1] if a.ndim > 1 else 1
            return glDrawPixels(width, height, format, _t, a)
        draw.__name__ = draw.__qualname__ = "glDrawPixels" + suffix
        out[draw.__name__] = draw
    return out


_TYPED_FUNCTIONS = _typed_functions()
globals().update(_TYPED_FUNCTIONS)
__all__ += sorted(_TYPED_FUNCTIONS)

from . import gl as _gl  # noqa: E402  (at the bottom: gl re-exports this module)
