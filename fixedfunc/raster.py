"""The current raster position, glBitmap and glPixelStore (GL 2.1 sections 2.13, 3.6.1, 3.7).

Two halves, as elsewhere in fixedfunc: the *state* side (:class:`Raster`,
whose methods the :class:`~fixedfunc.state.State` exposes as its own, so
display lists record them and glBegin/glEnd refuses them like any other
state call) and, at the bottom, the thin *gl* functions with PyOpenGL's
names and argument forms, re-exported by ``fixedfunc.gl``.

The arithmetic is Mesa's (src/mesa/main/rastpos.c, which gallium uses for
glRasterPos under the fixed-function pipeline): GLfloat throughout, every
product and sum rounded to float32 in the order the C code forms it, so the
raster position and its color read back with glGet as Mesa's do.  Two
places follow the spec where Mesa does not, see ``_shade``: the vertex
lit is the eye-space position (Mesa passes the object-space one), and
GL_NORMALIZE / GL_RESCALE_NORMAL apply to the normal (Mesa ignores them).

glBitmap unpacks its bits with the GL_UNPACK_* state into one canonical
form (rows bottom first, each ceil(width / 8) bytes, most significant bit
first: what freeglut's font tables hold), which is what display lists keep
and what the renderer caches its glyph textures by.
"""
import ctypes as _ctypes
import math
from array import array

import numpy as np

from . import queries
from .clip import raster_clipped
from .constants import (
    CONSTANTS as C, GL_FOG_COORD, GL_LIGHT0, GL_LIGHTING, GL_NORMALIZE, GL_RENDER,
    GL_RESCALE_NORMAL, GL_SELECT, GL_SEPARATE_SPECULAR_COLOR,
)
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from .immediate import COLOR, NORMAL, TEXCOORD
from .matrix import f32


def _round(values):
    """float32 rounding of a few doubles (array('f') converts in C)."""
    return array("f", values).tolist()


# -- glPixelStore ----------------------------------------------------------------
def _pname(name):
    return int(C[name])


# pname -> (attribute index, kind): b boolean, n non-negative, a alignment.
_STORE_FIELDS = ("swap_bytes", "lsb_first", "row_length", "image_height", "skip_pixels",
                 "skip_rows", "skip_images", "alignment")
_STORE_KINDS = ("b", "b", "n", "n", "n", "n", "n", "a")
PIXEL_STORE = {}
for _side, _prefix in ((0, "GL_PACK_"), (1, "GL_UNPACK_")):
    for _i, (_field, _kind) in enumerate(zip(_STORE_FIELDS, _STORE_KINDS)):
        PIXEL_STORE[_pname(_prefix + _field.upper())] = (_side, _i, _kind)
del _side, _prefix, _i, _field, _kind
PIXEL_STORE_DEFAULTS = (0, 0, 0, 0, 0, 0, 0, 4)


def unpack_bitmap(width, height, data, store, name="glBitmap"):
    """glBitmap's bits in canonical form (see the module doc) as bytes.

    ``store`` is the GL_UNPACK_* tuple (swap bytes, LSB first, row length,
    image height, skip pixels, skip rows, skip images, alignment), applied
    as Mesa's _mesa_unpack_bitmap does: rows of ceil(row length / 8) bytes
    padded to the alignment, skipped rows and pixels counted in bits.  Data
    shorter than that is ``name``'s ValueError (C would read past the
    buffer); a ctypes pointer is read as far as GL would read it.
    """
    _, lsb_first, row_length, _, skip_pixels, skip_rows, _, alignment = store
    if width <= 0 or height <= 0:
        return b""
    pixels_per_row = row_length if row_length > 0 else width
    stride = alignment * -(-pixels_per_row // (8 * alignment))
    first_bit = skip_pixels
    span = (first_bit % 8 + width + 7) // 8  # bytes a row's bits touch
    starts = (skip_rows + np.arange(height)) * stride + first_bit // 8
    need = int(starts[-1]) + span
    raw = _bytes_of(data, need)
    if len(raw) < need:
        raise ValueError(f"{name}: the bitmap holds {len(raw)} bytes, but it needs {need} "
                         f"bytes with this size and unpack store")
    rows = raw[starts[:, None] + np.arange(span)]
    bits = np.unpackbits(rows, axis=1, bitorder="little" if lsb_first else "big")
    bits = bits[:, first_bit % 8:first_bit % 8 + width]
    return np.packbits(bits, axis=1).tobytes()


def _bytes_of(data, need):
    """The bitmap's bytes as a flat uint8 array, from any of PyOpenGL's forms."""
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(data, np.uint8)
    if hasattr(data, "contents"):  # a ctypes pointer: read what GL would read
        import ctypes
        return np.frombuffer(ctypes.string_at(data, need), np.uint8)
    if hasattr(data, "_length_"):  # a ctypes array
        return np.frombuffer(bytes(memoryview(data).cast("B")), np.uint8)
    raw = np.asarray(data)
    return (raw if raw.dtype == np.uint8 else raw.astype(np.uint8)).reshape(-1)


# -- the raster position ------------------------------------------------------------
class Raster:
    """The current raster position and what goes with it (GL 2.1 table 6.5)."""

    FIELDS = ("position", "valid", "color", "secondary", "texcoord", "texcoords", "distance",
              "index")

    def __init__(self, state):
        self.state = state
        self.position = (0.0, 0.0, 0.0, 1.0)
        self.valid = True
        self.color = (1.0, 1.0, 1.0, 1.0)
        self.secondary = (0.0, 0.0, 0.0, 1.0)
        self.texcoord = (0.0, 0.0, 0.0, 1.0)
        self.texcoords = ((0.0, 0.0, 0.0, 1.0),) * 8  # per texture unit
        self.distance = 0.0
        self.index = 1.0
        # glPixelStore: [pack, unpack], each a tuple in _STORE_FIELDS order.
        self.pixel_store = [PIXEL_STORE_DEFAULTS, PIXEL_STORE_DEFAULTS]

    # -- glPushAttrib(GL_CURRENT_BIT) -----------------------------------------
    def snapshot(self):
        return tuple(getattr(self, name) for name in self.FIELDS)

    def restore(self, saved):
        for name, value in zip(self.FIELDS, saved):
            setattr(self, name, value)

    # -- glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT) ------------------------------
    def snapshot_pixel_store(self):
        return tuple(self.pixel_store)

    def restore_pixel_store(self, saved):
        self.pixel_store = list(saved)

    # -- glRasterPos ----------------------------------------------------------
    def raster_pos(self, x, y, z, w):
        """glRasterPos4f: the point goes through the vertex pipeline
        (rastpos.c, _mesa_RasterPos)."""
        s = self.state
        # _mesa_update_state analyses the modelview and texture matrices first
        # (their type and inverse; Mesa 22 leaves the projection alone).
        s.modelview.analyse()
        s.texture.analyse()
        obj = _round((x, y, z, w))
        eye = _transform(s.modelview.top, obj)
        clip = _transform(s.projection.top, eye)
        cx, cy, cz, cw = clip
        # Outside the clip volume (x, y and both z planes): invalid, and
        # nothing else changes.  (Mesa has no depth clamp here by default.)
        if cz < -cw or cz > cw or cx > cw or cx < -cw or cy > cw or cy < -cw:
            self.valid = False
            return
        if raster_clipped(s, clip):  # (the user clip planes: clip.py)
            self.valid = False
            return
        d = 1.0 if cw == 0.0 else f32(1.0 / cw)
        ndc = _round((cx * d, cy * d, cz * d))
        self.position = self._window(ndc) + (cw,)
        self.distance = f32(math.sqrt(f32(f32(f32(eye[0] * eye[0]) + f32(eye[1] * eye[1]))
                                          + f32(eye[2] * eye[2]))))
        if s.fog.source == GL_FOG_COORD:  # (rastpos.c: the current fog coordinate then)
            self.distance = s.asm.current_fog()
        asm = s.asm
        if s.caps[GL_LIGHTING]:
            self.color, self.secondary = self._shade(eye)
        else:
            self.color = tuple(_round(asm.current(COLOR)))
            self.secondary = tuple(_round(asm.current_secondary()))  # (as is, as rastpos.c copies it)
        # Each unit's coordinates times its texture matrix (rastpos.c); the
        # query reads unit 0's.
        stacks = s.texture_stacks
        self.texcoords = tuple(
            tuple(_transform(stacks[u].top, _round(asm.current_texcoord(u)))) for u in range(8))
        self.texcoord = self.texcoords[0]
        self.valid = True
        if s.select.mode == GL_SELECT:  # rastpos.c's _mesa_update_hitflag
            s.select.update_hit(self.position[2], self.position[2])

    def _window(self, ndc):
        """Mesa's viewport transform (_mesa_get_viewport_xform), in GLfloat."""
        vx, vy, vw, vh = self.state.viewport
        near, far = self.state.depth_range
        half_w, half_h = f32(vw / 2.0), f32(vh / 2.0)
        scale = (half_w, half_h, f32((far - near) / 2.0))
        translate = (f32(half_w + vx), f32(half_h + vy), f32(f32(far + near) / 2.0))
        return tuple(f32(f32(n * k) + t) for n, k, t in zip(ndc, scale, translate))

    def window_pos(self, x, y, z):
        """glWindowPos3f (GL 1.4): window coordinates as given, always valid,
        the current color unlit (rastpos.c, window_pos3f)."""
        s = self.state
        near, far = s.depth_range
        z = min(max(f32(z), 0.0), 1.0)
        z2 = f32(f32(z * f32(far - near)) + near)
        self.position = (f32(x), f32(y), z2, 1.0)
        self.valid = True
        # (the current fog coordinate under GL_FOG_COORD_SRC GL_FOG_COORD, as rastpos.c)
        self.distance = s.asm.current_fog() if s.fog.source == GL_FOG_COORD else 0.0
        self.color = tuple(min(max(v, 0.0), 1.0) for v in _round(s.asm.current(COLOR)))
        self.secondary = tuple(min(max(v, 0.0), 1.0) for v in _round(s.asm.current_secondary()))
        self.texcoords = tuple(tuple(_round(s.asm.current_texcoord(u))) for u in range(8))
        self.texcoord = self.texcoords[0]
        if s.select.mode == GL_SELECT:  # rastpos.c's _mesa_update_hitflag
            s.select.update_hit(z2, z2)

    # -- lighting the raster position ------------------------------------------------
    def _normal(self):
        """The eye-space normal: the inverse transpose of the modelview."""
        s = self.state
        nx, ny, nz = _round(s.asm.current(NORMAL)[:3])
        inv = s.modelview.inverse()  # Mesa's inverse, analysed in raster_pos
        # TRANSFORM_NORMAL: n times the inverse's rows.
        n = [f32(f32(f32(nx * inv[4 * r]) + f32(ny * inv[4 * r + 1])) + f32(nz * inv[4 * r + 2]))
             for r in range(3)]
        if s.caps[GL_NORMALIZE]:
            n = _normalize(n)
        elif s.caps[GL_RESCALE_NORMAL]:
            f = f32(f32(f32(inv[2] * inv[2]) + f32(inv[6] * inv[6])) + f32(inv[10] * inv[10]))
            scale = f32(1.0 / f32(math.sqrt(f))) if f >= 1e-12 else 1.0
            n = [f32(v * scale) for v in n]
        return n

    def _shade(self, eye):
        """The front color and secondary color of the raster position,
        as Mesa's shade_rastpos forms them (GLfloat, in its order)."""
        s = self.state
        lt = s.lighting
        lt.sync_color_material()
        front = lt.materials[0].props
        emission, ambient, diffuse, specular = front[0], front[1], front[2], front[3]
        shine = front[4][0]
        model = lt.model_ambient
        normal = self._normal()
        vertex = eye[:3]
        separate = lt.color_control == GL_SEPARATE_SPECULAR_COLOR
        # _BaseColor: emission + material ambient * scene ambient.
        color = [f32(emission[i] + f32(ambient[i] * model[i])) for i in range(3)]
        alpha = min(max(diffuse[3], 0.0), 1.0)
        spec = [0.0, 0.0, 0.0]
        for i, light in enumerate(lt.lights):
            if not s.caps[GL_LIGHT0 + i]:
                continue
            mat_ambient = _round(light.ambient[k] * ambient[k] for k in range(3))
            mat_diffuse = _round(light.diffuse[k] * diffuse[k] for k in range(3))
            mat_specular = _round(light.specular[k] * specular[k] for k in range(3))
            position = light.position
            # Mesa normalizes the spot direction twice (compute_light_positions).
            spot_dir = _normalize(_normalize(light.spot_direction)) if light.spot else None
            cos_cutoff = max(f32(math.cos(light.spot_cutoff * math.pi / 180.0)), 0.0)
            attenuation = 1.0
            if position[3] == 0.0:
                vp = _normalize(position[:3])
                if spot_dir is not None:
                    pv_dot_dir = -_dot(vp, spot_dir)
                    attenuation = _powf(pv_dot_dir, light.spot_exponent) \
                        if pv_dot_dir > cos_cutoff else 0.0
            else:
                w_inv = f32(1.0 / position[3])
                pos = _round(position[k] * w_inv for k in range(3))
                vp = _round(pos[k] - vertex[k] for k in range(3))
                dist = f32(math.sqrt(_dot(vp, vp)))
                if dist > 1.0e-6:
                    inv_d = f32(1.0 / dist)
                    vp = _round(v * inv_d for v in vp)
                k0, k1, k2 = light.attenuation
                attenuation = f32(1.0 / f32(k0 + f32(dist * f32(k1 + f32(dist * k2)))))
                if spot_dir is not None:
                    pv_dot_dir = -_dot(vp, spot_dir)
                    if pv_dot_dir < cos_cutoff:
                        continue
                    attenuation = f32(attenuation * _powf(pv_dot_dir, light.spot_exponent))
            if attenuation < 1e-3:
                continue
            n_dot_vp = _dot(normal, vp)
            if n_dot_vp < 0.0:
                color = _round(color[k] + f32(attenuation * mat_ambient[k]) for k in range(3))
                continue
            contrib = _round(mat_ambient[k] + f32(n_dot_vp * mat_diffuse[k]) for k in range(3))
            spec_contrib = [0.0, 0.0, 0.0]
            if lt.local_viewer:
                v = _normalize(vertex)
                h = _normalize(_round(vp[k] - v[k] for k in range(3)))
            else:  # the eye direction (0, 0, 1)
                h = _normalize(_round((vp[0], vp[1], vp[2] + 1.0)))
            n_dot_h = _dot(normal, h)
            if n_dot_h > 0.0:
                coef = _powf(n_dot_h, shine)
                if coef > 1.0e-10:
                    if separate:
                        spec_contrib = _round(spec_contrib[k] + f32(coef * mat_specular[k])
                                              for k in range(3))
                    else:
                        contrib = _round(contrib[k] + f32(coef * mat_specular[k])
                                         for k in range(3))
            color = _round(color[k] + f32(attenuation * contrib[k]) for k in range(3))
            spec = _round(spec[k] + f32(attenuation * spec_contrib[k]) for k in range(3))
        primary = tuple(min(max(c, 0.0), 1.0) for c in color) + (alpha,)
        secondary = tuple(min(max(c, 0.0), 1.0) for c in spec) + (1.0,)
        return primary, secondary

    # -- glBitmap ---------------------------------------------------------------
    def bitmap(self, width, height, xorig, yorig, xmove, ymove, bits):
        """glBitmap with its bits already unpacked (canonical form)."""
        if width < 0 or height < 0:
            return self.state.error(GL_INVALID_VALUE)
        if not self.valid:
            return  # draws nothing and does not move (drawpix.c)
        self.state.modelview.analyse()  # _mesa_valid_to_render validates state
        self.state.texture.analyse()
        x, y = self.position[0], self.position[1]
        if self.state.select.mode != GL_RENDER:  # (drawpix.c: feedback's token, or nothing)
            from .constants import GL_BITMAP_TOKEN
            from .feedback import raster_token
            raster_token(self.state, GL_BITMAP_TOKEN)
        elif width > 0 and height > 0:
            if not isinstance(bits, (bytes, bytearray)):  # (buffers.PixelBufferError)
                return self.state.error(GL_INVALID_OPERATION)  # (and the position stays)
            # Mesa's pixel rounding: floor(raster + 0.0001 - origin), in GLfloat.
            wx = math.floor(f32(f32(x + f32(0.0001)) - xorig))
            wy = math.floor(f32(f32(y + f32(0.0001)) - yorig))
            self.state.driver.bitmap(wx, wy, int(width), int(height), bits, self.color,
                                     self.position[2], self.texcoords, self.secondary)
        self.position = (f32(x + xmove), f32(y + ymove)) + self.position[2:]

    # -- glPixelStore ---------------------------------------------------------------
    def set_pixel_store(self, pname, value):
        entry = PIXEL_STORE.get(pname)
        if entry is None:
            return self.state.error(GL_INVALID_ENUM)
        side, index, kind = entry
        if kind == "b":
            value = 1 if value else 0
        elif kind == "n" and value < 0:
            return self.state.error(GL_INVALID_VALUE)
        elif kind == "a" and value not in (1, 2, 4, 8):
            return self.state.error(GL_INVALID_VALUE)
        values = list(self.pixel_store[side])
        values[index] = int(value)
        self.pixel_store[side] = tuple(values)


def _transform(m, p):
    """TRANSFORM_POINT: m @ p in GLfloat, ((m0 p0 + m4 p1) + m8 p2) + m12 p3."""
    m = _round(m)
    x, y, z, w = p
    out = []
    for r in range(4):
        acc = f32(f32(m[r] * x) + f32(m[4 + r] * y))
        acc = f32(acc + f32(m[8 + r] * z))
        out.append(f32(acc + f32(m[12 + r] * w)))
    return out


def _libm_powf():
    import ctypes

    from .clibs import find
    try:
        powf = ctypes.CDLL(find("m", "libm.so.6") or "libm.so.6").powf
    except (OSError, AttributeError):
        return None
    powf.restype, powf.argtypes = ctypes.c_float, [ctypes.c_float, ctypes.c_float]
    return powf


_POWF = _libm_powf()


def _powf(x, y):
    """C's powf, as shade_rastpos calls it: the C library's own (numpy's
    float32 power has its own, differently rounded, implementation)."""
    if _POWF is not None:
        return _POWF(x, y)
    return f32(f32(x) ** f32(y))


def _dot(a, b):
    return f32(f32(f32(a[0] * b[0]) + f32(a[1] * b[1])) + f32(a[2] * b[2]))


def _normalize(v):
    """NORMALIZE_3FV: v times 1 / sqrt(v . v), unless that is zero."""
    length = _dot(v, v)
    if not length:
        return list(v)
    inv = f32(1.0 / f32(math.sqrt(length)))
    return _round(c * inv for c in v)


def _register_queries():
    queries.register({
        "GL_CURRENT_RASTER_POSITION": ("f", lambda s: s.raster.position),
        "GL_CURRENT_RASTER_POSITION_VALID": ("b", lambda s: (s.raster.valid,)),
        "GL_CURRENT_RASTER_COLOR": ("n", lambda s: s.raster.color),
        "GL_CURRENT_RASTER_SECONDARY_COLOR": ("n", lambda s: s.raster.secondary),
        # (the active unit's, as Mesa's get_hash_params.py reads them)
        "GL_CURRENT_RASTER_TEXTURE_COORDS": ("f", lambda s: s.raster.texcoords[
            s.textures.active] if s.textures.active < 8 else s.raster.texcoord),
        "GL_CURRENT_RASTER_DISTANCE": ("f", lambda s: (s.raster.distance,)),
        "GL_CURRENT_RASTER_INDEX": ("f", lambda s: (s.raster.index,)),
    })
    for pname, (side, index, kind) in PIXEL_STORE.items():
        queries.register({pname: ("b" if kind == "b" else "i",
                                  lambda s, side=side, index=index:
                                  (s.raster.pixel_store[side][index],))})


_register_queries()


# -- the gl functions ---------------------------------------------------------------
# Each converts its arguments to GLfloat as Mesa's entry points do and calls
# the state through fixedfunc.gl's current dispatch target (``_gl._s``: the
# state, what glBegin/glEnd allows, or the list recorder).  Errors are raised
# after the call, the way the rest of fixedfunc.gl raises them.
_ITEM = {"f": (4, np.float32), "d": (8, np.float64), "i": (4, np.int32), "h": (2, np.int16)}


def _vector(v, n, code):
    """A GLtype[n] argument as PyOpenGL's array handlers take it: a list or
    tuple converted element by element as fixedfunc.gl converts list
    elements (ctypes' conversion: a TypeError for a string, a float for an
    integer type...), a numpy array of any shape converted to the type, a
    ctypes array as it is; then PyOpenGL's size check, a ValueError for
    other than n values."""
    size, dtype = _ITEM[code]
    if type(v) is list or type(v) is tuple:
        if any(type(x) is list or type(x) is tuple for x in v):    # nested: flattened
            v = [x for row in v for x in (row if type(row) in (list, tuple) else (row,))]
        values = _gl._numbers(v, code)
    elif isinstance(v, np.ndarray):
        values = np.asarray(v, dtype).reshape(-1).tolist()
    elif isinstance(v, _ctypes.Array):
        if _ctypes.sizeof(v) != n * size:
            raise ValueError(f"Expected {n * size} byte array, got {_ctypes.sizeof(v)} byte array")
        values = np.frombuffer(bytes(v), dtype).tolist()    # its bytes, as PyOpenGL passes them
    elif v is None:
        values = []
    elif isinstance(v, (str, bytes)):     # PyOpenGL's string handler: its bytes
        got = len(v.encode("utf-8") if isinstance(v, str) else v)
        if got != n * size:
            raise ValueError(f"Expected {n * size} byte array, got {got} byte array")
        values = np.frombuffer(v.encode("utf-8") if isinstance(v, str) else v, dtype).tolist()
    else:
        return v
    if len(values) != n:
        raise ValueError(f"Expected {n * size} byte array, got {len(values) * size} byte array")
    return values


def glRasterPos4f(x, y, z, w):
    _gl._s.raster_pos(float(x), float(y), float(z), float(w))


def glRasterPos3f(x, y, z):
    _gl._s.raster_pos(float(x), float(y), float(z), 1.0)


def glRasterPos2f(x, y):
    _gl._s.raster_pos(float(x), float(y), 0.0, 1.0)


def glRasterPos4fv(v):
    v = _vector(v, 4, "f")
    _gl._s.raster_pos(float(v[0]), float(v[1]), float(v[2]), float(v[3]))


def glRasterPos3fv(v):
    v = _vector(v, 3, "f")
    _gl._s.raster_pos(float(v[0]), float(v[1]), float(v[2]), 1.0)


def glRasterPos2fv(v):
    v = _vector(v, 2, "f")
    _gl._s.raster_pos(float(v[0]), float(v[1]), 0.0, 1.0)


def glWindowPos3f(x, y, z):
    _gl._s.window_pos(float(x), float(y), float(z))


def glWindowPos2f(x, y):
    _gl._s.window_pos(float(x), float(y), 0.0)


def glWindowPos3fv(v):
    v = _vector(v, 3, "f")
    _gl._s.window_pos(float(v[0]), float(v[1]), float(v[2]))


def glWindowPos2fv(v):
    v = _vector(v, 2, "f")
    _gl._s.window_pos(float(v[0]), float(v[1]), 0.0)


def glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap):
    """glBitmap; ``bitmap`` as PyOpenGL takes it (bytes, a numpy or ctypes
    array, a list of byte values), or None with nothing to draw.  It is
    unpacked now, with the current GL_UNPACK_* state (also when compiling a
    list: GL 2.1 section 5.4)."""
    bits = b""
    state = _gl._ctx.state
    from .constants import GL_PIXEL_UNPACK_BUFFER
    from .buffers import PixelBufferError
    buf = state.buffers.bound[GL_PIXEL_UNPACK_BUFFER]
    if buf is not None and (bitmap is None or isinstance(bitmap, _ctypes.c_void_p)):
        # An offset into the pixel unpack buffer; past its end or mapped, the
        # draw's GL_INVALID_OPERATION (Mesa's _mesa_Bitmap, in GL_RENDER).
        offset = (bitmap.value or 0) if bitmap is not None else 0
        bits = PixelBufferError("glBitmap")
        if width > 0 and height > 0 and not buf.mapped:
            try:
                bits = unpack_bitmap(int(width), int(height), bytes(buf.data[offset:]),
                                     state.raster.pixel_store[1])
            except ValueError:
                pass
        elif width <= 0 or height <= 0:
            bits = b""
    elif bitmap is not None and width > 0 and height > 0:
        try:
            bits = unpack_bitmap(int(width), int(height), bitmap, state.raster.pixel_store[1])
        except ValueError:
            if state.asm.mode is None:
                raise
            # (between glBegin and glEnd the call is GL_INVALID_OPERATION and
            # Mesa reads nothing)
    _gl._s.bitmap(int(width), int(height), f32(xorig), f32(yorig), f32(xmove), f32(ymove), bits)


def bitmap_packed(width, height, xorig, yorig, xmove, ymove, bits):
    """glBitmap with ``bits`` in canonical form, whatever GL_UNPACK_* says:
    what freeglut's glutBitmapCharacter amounts to (it sets the unpack
    state to the canonical one around its glBitmap)."""
    _gl._s.bitmap(width, height, xorig, yorig, xmove, ymove, bits)
    if _gl._pending:
        _gl._check(glBitmap, (width, height, xorig, yorig, xmove, ymove, bits))


def glPixelStorei(pname, param):
    _gl._s.pixel_store(pname, int(param))


def glPixelStoref(pname, param):
    # Mesa: glPixelStorei(pname, IROUND(param)).
    param = float(param)
    _gl._s.pixel_store(pname, int(param + 0.5) if param >= 0.0 else int(param - 0.5))


def _variants():
    """The s, i and d forms: Mesa converts them all to GLfloat."""
    g = globals()
    for base in ("glRasterPos2", "glRasterPos3", "glRasterPos4", "glWindowPos2", "glWindowPos3"):
        for t in ("d", "i", "s"):
            for v in ("", "v"):
                func = g[base + "f" + v]
                code = func.__code__.replace(co_name=base + t + v)
                if v:   # _vector(v, n, "f") -> the variant's element type
                    consts = tuple({"d": "d", "i": "i", "s": "h"}[t] if c == "f" else c
                                   for c in code.co_consts)
                    code = code.replace(co_consts=consts)
                clone = type(func)(code, func.__globals__, base + t + v)
                clone.__qualname__ = clone.__name__
                clone.__doc__ = func.__doc__
                g[base + t + v] = clone


_variants()


__all__ = sorted(n for n in list(globals()) if n.startswith("gl") and callable(globals()[n]))

from . import gl as _gl  # noqa: E402  (at the bottom: gl re-exports this module)

_gl.__all__ = sorted(set(_gl.__all__).union(__all__))
