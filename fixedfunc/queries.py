"""glGet*: state values converted and shaped the way Mesa and PyOpenGL do.

Each pname maps to a getter and a *kind* that decides the conversions of
GL 2.1 section 6.1.2, as Mesa implements them (src/mesa/main/get.c):

``b``  boolean            ``i``  integer            ``e``  enum
``f``  float (to int: rounded half away from zero, Mesa's IROUND)
``n``  normalized float, colors and depths (to int: x * (2^31 - 1),
       truncated, Mesa's FLOAT_TO_INT; out of range gives INT_MIN as x86
       does); Mesa treats matrices this way too.  GL stores these as
       float32, and the conversion starts from that.
``N``  the same for state Mesa keeps in double precision (the clear depth).

PyOpenGL returns a numpy scalar for one value, a (4, 4) array for a matrix
and a 1-D array otherwise; so does this module.
"""
import math

import numpy as np

from .constants import (
    CONSTANTS as C, GL_COLOR_ARRAY, GL_DONT_CARE, GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY,
    GL_NORMAL_ARRAY, GL_TEXTURE0, GL_TEXTURE_COORD_ARRAY, GL_VERTEX_ARRAY,
)
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION


def _float32s(values):
    return tuple(float(v) for v in np.asarray(values, np.float32))
from .immediate import COLOR, NORMAL
from .lighting import LIGHT_COLORS, MATERIAL_COLORS
from .capabilities import (HELD_CAPS, MAX_ATTRIB_STACK_DEPTH, MAX_CLIENT_ATTRIB_STACK_DEPTH,
                           MAX_LIGHTS, MAX_LIST_NESTING,
                           MAX_MODELVIEW_STACK_DEPTH,
                           MAX_PROJECTION_STACK_DEPTH, MAX_TEXTURE_STACK_DEPTH,
                           RENDERED_CAPS)

INT_MIN = -2147483648


def _float_to_int_normalized(x):
    v = float(x) * 2147483647.0
    if not -2147483649.0 < v < 2147483648.0 or math.isnan(v):
        return INT_MIN
    return int(v)  # truncates toward zero, like a C cast


def _iround(x):
    """Mesa's lroundf (half away from zero) into a GLint: a long, its low 32
    bits kept; out of a long's range (or NaN) x86 gives LONG_MIN, whose low
    bits are 0 (glFogf(GL_FOG_END, 1e30) reads back 0)."""
    x = float(x)
    if not abs(x) < 9.223372036854775808e18:
        return 0
    r = int(x + 0.5) if x >= 0.0 else int(x - 0.5)
    return (r + 0x80000000) % 0x100000000 - 0x80000000


# Mesa 22.3's implementation-dependent values (GL 2.1 tables 6.46-6.50, as
# llvmpipe reports them through its compatibility profile), for the limits
# that capabilities.py does not already hold.  ``kind`` as below; each is
# one value unless it is a tuple.
LIMITS = {
    "GL_MAX_CLIP_PLANES": ("i", 8), "GL_SUBPIXEL_BITS": ("i", 8),
    "GL_MAX_TEXTURE_SIZE": ("i", 16384), "GL_MAX_3D_TEXTURE_SIZE": ("i", 2048),
    "GL_MAX_CUBE_MAP_TEXTURE_SIZE": ("i", 16384), "GL_MAX_TEXTURE_LOD_BIAS": ("f", 16.0),
    "GL_MAX_PIXEL_MAP_TABLE": ("i", 256), "GL_MAX_NAME_STACK_DEPTH": ("i", 64),
    "GL_MAX_EVAL_ORDER": ("i", 30), "GL_AUX_BUFFERS": ("i", 0),
    "GL_RGBA_MODE": ("b", 1), "GL_INDEX_MODE": ("b", 0), "GL_DOUBLEBUFFER": ("b", 0),
    "GL_STEREO": ("b", 0),
    "GL_POINT_SIZE_GRANULARITY": ("f", float(np.float32(0.1))),
    "GL_LINE_WIDTH_GRANULARITY": ("f", float(np.float32(0.1))),
    "GL_MAX_ELEMENTS_INDICES": ("i", 3000), "GL_MAX_ELEMENTS_VERTICES": ("i", 3000),
    "GL_MAX_TEXTURE_UNITS": ("i", 8), "GL_MAX_TEXTURE_COORDS": ("i", 8),
    "GL_MAX_TEXTURE_IMAGE_UNITS": ("i", 32), "GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS": ("i", 32),
    "GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS": ("i", 192), "GL_MAX_VERTEX_ATTRIBS": ("i", 16),
    "GL_MAX_VERTEX_UNIFORM_COMPONENTS": ("i", 16384),
    "GL_MAX_FRAGMENT_UNIFORM_COMPONENTS": ("i", 16384), "GL_MAX_VARYING_FLOATS": ("i", 128),
    "GL_MAX_DRAW_BUFFERS": ("i", 8),
    # fixedfunc's framebuffer: RGBA8 and depth24, nothing else.
    "GL_RED_BITS": ("i", 8), "GL_GREEN_BITS": ("i", 8), "GL_BLUE_BITS": ("i", 8),
    "GL_ALPHA_BITS": ("i", 8), "GL_DEPTH_BITS": ("i", 24), "GL_STENCIL_BITS": ("i", 0),
    "GL_INDEX_BITS": ("i", 0), "GL_ACCUM_RED_BITS": ("i", 0), "GL_ACCUM_GREEN_BITS": ("i", 0),
    "GL_ACCUM_BLUE_BITS": ("i", 0), "GL_ACCUM_ALPHA_BITS": ("i", 0),
}

# -- state only glGet reads --------------------------------------------------------
# Hints, the stencil clear value and the color-index state are kept (and
# compiled into lists) so that programs that set them run and read them
# back as on Mesa; nothing draws with them.  They live on the state as
# immutable values, so glPushAttrib can save them as they are.
HINT_TARGETS = tuple(int(C[n]) for n in (
    "GL_PERSPECTIVE_CORRECTION_HINT", "GL_POINT_SMOOTH_HINT", "GL_LINE_SMOOTH_HINT",
    "GL_POLYGON_SMOOTH_HINT", "GL_FOG_HINT", "GL_GENERATE_MIPMAP_HINT",
    "GL_TEXTURE_COMPRESSION_HINT", "GL_FRAGMENT_SHADER_DERIVATIVE_HINT",
    "GL_PHONG_HINT_WIN"))  # GL_WIN_phong_shading (Mesa lacks it: GL_INVALID_ENUM there)
HINT_MODES = frozenset(int(C[n]) for n in ("GL_FASTEST", "GL_NICEST", "GL_DONT_CARE"))


def init_held(state):
    state.hints = (GL_DONT_CARE,) * len(HINT_TARGETS)
    state.clear_stencil = 0
    state.current_index = 1.0
    state.clear_index = 0
    state.index_mask = 0xFFFFFFFF


def _hint(state, target, mode):
    # Mesa's _mesa_Hint: a bad mode or target are both GL_INVALID_ENUM.
    if mode not in HINT_MODES or target not in HINT_TARGETS:
        return state.error(GL_INVALID_ENUM)
    hints = list(state.hints)
    hints[HINT_TARGETS.index(target)] = int(mode)
    state.hints = tuple(hints)


def _clear_stencil(state, s):
    state.clear_stencil = int(s) & 0xFFFFFFFF  # Mesa keeps a GLuint


def _index(state, c):
    state.current_index = float(np.float32(c))


def _clear_index(state, c):
    state.clear_index = int(c) & 0xFFFFFFFF  # Mesa keeps a GLuint, truncated


def _index_mask(state, mask):
    state.index_mask = int(mask) & 0xFFFFFFFF


_HELD = {"hint": _hint, "clear_stencil": _clear_stencil, "index": _index,
         "clear_index": _clear_index, "index_mask": _index_mask}


def set_held(state, name, args):
    """The glHint / glClearStencil / glIndex / glClearIndex / glIndexMask call ``name``."""
    _HELD[name](state, *args)


def set_held_inside(state, name, args):
    """The same between glBegin and glEnd, where only glIndex is allowed."""
    if name != "index":
        return state.error(GL_INVALID_OPERATION)
    _index(state, *args)


def _as_signed(u):
    return u - (1 << 32) if u & 0x80000000 else u


def _current_texture_coords(state):
    """The current coordinates of the *server* active texture unit
    (glActiveTexture); Mesa refuses a unit past GL_MAX_TEXTURE_COORDS with
    GL_INVALID_OPERATION."""
    textures = getattr(state, "textures", None)
    unit = textures.active if textures is not None else 0
    if unit >= 8:
        state.error(GL_INVALID_OPERATION)
        return ()
    return _float32s(state.asm.current_texcoord(unit))


def _table():
    t = {}

    def add(name, kind, getter):
        t[int(C[name])] = (kind, getter)

    add("GL_MODELVIEW_MATRIX", "m", lambda s: s.modelview.top)
    add("GL_PROJECTION_MATRIX", "m", lambda s: s.projection.top)
    add("GL_TEXTURE_MATRIX", "m", lambda s: s.texture.top)
    add("GL_MODELVIEW_STACK_DEPTH", "i", lambda s: (s.modelview.depth,))
    add("GL_PROJECTION_STACK_DEPTH", "i", lambda s: (s.projection.depth,))
    add("GL_TEXTURE_STACK_DEPTH", "i", lambda s: (s.texture.depth,))
    add("GL_MAX_MODELVIEW_STACK_DEPTH", "i", lambda s: (MAX_MODELVIEW_STACK_DEPTH,))
    add("GL_MAX_PROJECTION_STACK_DEPTH", "i", lambda s: (MAX_PROJECTION_STACK_DEPTH,))
    add("GL_MAX_TEXTURE_STACK_DEPTH", "i", lambda s: (MAX_TEXTURE_STACK_DEPTH,))
    add("GL_MAX_LIGHTS", "i", lambda s: (MAX_LIGHTS,))
    add("GL_MATRIX_MODE", "e", lambda s: (s.matrix_mode_value,))
    # Current values are GLfloat state: the stream may hold them unrounded.
    add("GL_CURRENT_COLOR", "n", lambda s: _float32s(s.asm.current(COLOR)))
    add("GL_CURRENT_NORMAL", "n", lambda s: _float32s(s.asm.current(NORMAL)[:3]))
    add("GL_CURRENT_TEXTURE_COORDS", "f", _current_texture_coords)
    add("GL_SHADE_MODEL", "e", lambda s: (s.shade_model,))
    add("GL_EDGE_FLAG", "b", lambda s: (s.asm.current_edge_flag(),))
    add("GL_VIEWPORT", "i", lambda s: s.viewport)
    add("GL_MAX_VIEWPORT_DIMS", "i", lambda s: s.max_viewport)
    add("GL_DEPTH_RANGE", "n", lambda s: s.depth_range)
    # Stored unclamped, reported clamped: the framebuffer is fixed-point
    # (Mesa clamps on query whenever fragment color clamping applies).
    add("GL_COLOR_CLEAR_VALUE", "n", lambda s: [min(max(0.0, v), 1.0) for v in s.clear_color])
    add("GL_DEPTH_CLEAR_VALUE", "N", lambda s: (s.clear_depth,))
    add("GL_DEPTH_FUNC", "e", lambda s: (s.depth_func,))
    add("GL_DEPTH_WRITEMASK", "b", lambda s: (s.depth_mask,))
    add("GL_COLOR_WRITEMASK", "b", lambda s: s.color_mask)
    add("GL_BLEND_SRC", "e", lambda s: (s.blend_func[0],))
    add("GL_BLEND_DST", "e", lambda s: (s.blend_func[1],))
    add("GL_BLEND_SRC_RGB", "e", lambda s: (s.blend_func[0],))
    add("GL_BLEND_DST_RGB", "e", lambda s: (s.blend_func[1],))
    add("GL_BLEND_SRC_ALPHA", "e", lambda s: (s.blend_func[0],))
    add("GL_BLEND_DST_ALPHA", "e", lambda s: (s.blend_func[1],))
    add("GL_CULL_FACE_MODE", "e", lambda s: (s.cull_face_mode,))
    add("GL_FRONT_FACE", "e", lambda s: (s.front_face,))
    add("GL_POINT_SIZE", "f", lambda s: (s.point_size,))
    add("GL_LINE_WIDTH", "f", lambda s: (s.line_width,))
    add("GL_POINT_SIZE_RANGE", "f", lambda s: s.point_size_range)
    add("GL_LINE_WIDTH_RANGE", "f", lambda s: s.line_width_range)
    add("GL_ALIASED_POINT_SIZE_RANGE", "f", lambda s: s.point_size_range)
    add("GL_ALIASED_LINE_WIDTH_RANGE", "f", lambda s: s.line_width_range)
    add("GL_POLYGON_MODE", "e", lambda s: s.polygon_mode)
    add("GL_LIGHT_MODEL_AMBIENT", "n", lambda s: s.lighting.model_ambient)
    add("GL_LIGHT_MODEL_LOCAL_VIEWER", "b", lambda s: (s.lighting.local_viewer,))
    add("GL_LIGHT_MODEL_TWO_SIDE", "b", lambda s: (s.lighting.two_side,))
    add("GL_LIGHT_MODEL_COLOR_CONTROL", "e", lambda s: (s.lighting.color_control,))
    add("GL_COLOR_MATERIAL_FACE", "e", lambda s: (s.lighting.color_material_face,))
    add("GL_COLOR_MATERIAL_PARAMETER", "e", lambda s: (s.lighting.color_material_mode,))
    add("GL_MAX_ATTRIB_STACK_DEPTH", "i", lambda s: (MAX_ATTRIB_STACK_DEPTH,))
    add("GL_ATTRIB_STACK_DEPTH", "i", lambda s: (len(s.attrib_stack),))
    for cap, prefix in ((GL_VERTEX_ARRAY, "GL_VERTEX_ARRAY"), (GL_NORMAL_ARRAY, "GL_NORMAL_ARRAY"),
                        (GL_COLOR_ARRAY, "GL_COLOR_ARRAY"),
                        (GL_TEXTURE_COORD_ARRAY, "GL_TEXTURE_COORD_ARRAY")):
        add(prefix, "b", lambda s, cap=cap: (s.client.enabled[cap],))
        if cap != GL_NORMAL_ARRAY:
            add(prefix + "_SIZE", "i", lambda s, cap=cap: (s.client.size_of(cap),))
        add(prefix + "_TYPE", "e", lambda s, cap=cap: (s.client.arrays[cap].type,))
        add(prefix + "_STRIDE", "i", lambda s, cap=cap: (s.client.arrays[cap].stride,))
    add("GL_INDEX_ARRAY", "b", lambda s: (s.client.enabled[GL_INDEX_ARRAY],))
    add("GL_INDEX_ARRAY_TYPE", "e", lambda s: (s.client.arrays[GL_INDEX_ARRAY].type,))
    add("GL_INDEX_ARRAY_STRIDE", "i", lambda s: (s.client.arrays[GL_INDEX_ARRAY].stride,))
    add("GL_EDGE_FLAG_ARRAY", "b", lambda s: (s.client.enabled[GL_EDGE_FLAG_ARRAY],))
    add("GL_EDGE_FLAG_ARRAY_STRIDE", "i", lambda s: (s.client.arrays[GL_EDGE_FLAG_ARRAY].stride,))
    add("GL_LIST_BASE", "i", lambda s: (s.lists.base,))
    add("GL_LIST_INDEX", "i", lambda s: (s.lists.recorder.name if s.lists.recorder else 0,))
    add("GL_LIST_MODE", "e", lambda s: (s.lists.recorder.mode if s.lists.recorder else 0,))
    add("GL_MAX_LIST_NESTING", "i", lambda s: (MAX_LIST_NESTING,))
    add("GL_CLIENT_ATTRIB_STACK_DEPTH", "i", lambda s: (len(s.client.stack),))
    add("GL_CLIENT_ACTIVE_TEXTURE", "e", lambda s: (GL_TEXTURE0 + s.client.active_texture,))
    add("GL_MAX_CLIENT_ATTRIB_STACK_DEPTH", "i", lambda s: (MAX_CLIENT_ATTRIB_STACK_DEPTH,))
    for name, (kind, value) in LIMITS.items():
        add(name, kind, lambda s, v=value: v if isinstance(v, tuple) else (v,))
    add("GL_SAMPLE_BUFFERS", "i", lambda s: (1 if s.driver.samples else 0,))
    add("GL_SAMPLES", "i", lambda s: (s.driver.samples,))
    for i, target in enumerate(HINT_TARGETS):
        t[target] = ("e", lambda s, i=i: (s.hints[i],))
    add("GL_STENCIL_CLEAR_VALUE", "i", lambda s: (_as_signed(s.clear_stencil),))
    add("GL_CURRENT_INDEX", "f", lambda s: (s.current_index,))
    add("GL_INDEX_CLEAR_VALUE", "i", lambda s: (_as_signed(s.clear_index),))
    add("GL_INDEX_WRITEMASK", "i", lambda s: (_as_signed(s.index_mask),))
    for name in list(RENDERED_CAPS) + HELD_CAPS:
        cap = int(C[name])
        add(name, "b", lambda s, cap=cap: (s.caps[cap],))
    return t


TABLE = _table()
MATRIX_PNAMES = frozenset(p for p, (k, _) in TABLE.items() if k == "m")


def _convert(kind, values, target):
    if target == "b":
        return np.array([1 if v else 0 for v in values], np.uint8)
    if target in ("f", "d"):
        dtype = np.float32 if target == "f" else np.float64
        return np.array([float(v) for v in values], dtype)
    # integers
    if kind in ("n", "m"):
        return np.array([_float_to_int_normalized(np.float32(v)) for v in values], np.int32)
    if kind == "N":
        return np.array([_float_to_int_normalized(v) for v in values], np.int32)
    if kind == "f":
        return np.array([_iround(v) for v in values], np.int32)
    if kind == "u":  # GLuint state (Mesa's TYPE_UINT: clamped to INT_MAX as an integer)
        return np.array([min(int(v), 0x7FFFFFFF) for v in values], np.int32)
    return np.array([int(v) for v in values], np.int32)


def _shaped(out):
    return out[0] if len(out) == 1 else out




def get_light(state, light, pname, integer):
    """glGetLightfv / glGetLightiv (Mesa's light.c: colors as normalized
    integers, everything else truncated towards zero)."""
    values = state.get_light(light, pname)
    if values is None:
        return None
    if not integer:
        return _shaped(np.array(values, np.float32))
    if pname in LIGHT_COLORS:
        return _shaped(_convert("n", values, "i"))
    return _shaped(np.array([int(v) for v in values], np.int32))


def get_material(state, face, pname, integer):
    """glGetMaterialfv / glGetMaterialiv (colors as normalized integers,
    shininess and color indexes rounded)."""
    values = state.get_material(face, pname)
    if values is None:
        return None
    if not integer:
        return _shaped(np.array(values, np.float32))
    return _shaped(_convert("n" if pname in MATERIAL_COLORS else "f", values, "i"))


def get(state, pname, target):
    """glGet{Boolean,Integer,Float,Double}v; ``target`` is b, i, f or d."""
    entry = TABLE.get(pname)
    if entry is None:
        return state.error(GL_INVALID_ENUM)
    kind, getter = entry
    out = _convert(kind, getter(state), target)
    if pname in MATRIX_PNAMES:
        return out.reshape(4, 4)
    if len(out) == 1:
        return out[0]
    return out


def register(entries):
    """Add pnames kept by another module: {name: (kind, getter)} (raster.py)."""
    for name, entry in entries.items():
        TABLE[int(C[name]) if isinstance(name, str) else int(name)] = entry
