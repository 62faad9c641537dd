"""Fixed-function texturing (GL 2.1 sections 2.11.4, 3.8, 3.9): the state side.

Texture objects, their images and parameters, and the per-unit state (the
enables, the environment and combiner, coordinate generation) live here in
Python, validated as Mesa validates them (src/mesa/main/teximage.c,
texparam.c, texenv.c, texgen.c, texobj.c).  The images themselves live in
core-profile textures, one per object, uploaded through fixedfunc/pixels.py
(which maps the legacy base formats onto core storage plus a swizzle).

At draw time :meth:`TextureState.key` gives what changes the shape of the
generated code (per enabled unit: the target, the combiner Mesa derives
from the environment mode and base format, texgen modes, shadow
comparison, GL_CLAMP's emulation); :meth:`TextureState.bind` puts the
textures and samplers in front of the program and
:meth:`TextureState.uniforms` gives the values (environment colors, texgen
planes, texture matrices).  Contents, parameters, colors and matrices are
values: changing them compiles nothing.
"""
import ctypes
import math
from collections import namedtuple

import numpy as np

from .buffers import PixelBufferError
from .constants import (
    CONSTANTS as C, GL_ADD, GL_ADD_SIGNED, GL_ALPHA, GL_ALPHA_SCALE, GL_ALWAYS, GL_BGR, GL_BGRA,
    GL_BLEND, GL_BLUE, GL_BYTE, GL_CLAMP, GL_CLAMP_TO_BORDER, GL_CLAMP_TO_EDGE, GL_COMBINE,
    GL_COMBINE_ALPHA, GL_COMBINE_RGB, GL_COMPARE_R_TO_TEXTURE, GL_COMPRESSED_ALPHA,
    GL_COMPRESSED_INTENSITY, GL_COMPRESSED_LUMINANCE, GL_COMPRESSED_LUMINANCE_ALPHA,
    GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT, GL_COMPRESSED_LUMINANCE_LATC1_EXT,
    GL_COMPRESSED_R11_EAC, GL_COMPRESSED_RED, GL_COMPRESSED_RED_RGTC1, GL_COMPRESSED_RG,
    GL_COMPRESSED_RG11_EAC, GL_COMPRESSED_RGB, GL_COMPRESSED_RGB8_ETC2,
    GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2, GL_COMPRESSED_RGBA, GL_COMPRESSED_RGBA8_ETC2_EAC,
    GL_COMPRESSED_RGBA_ASTC_4x4_KHR, GL_COMPRESSED_RGBA_BPTC_UNORM, GL_COMPRESSED_RGBA_FXT1_3DFX,
    GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT,
    GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, GL_COMPRESSED_RGB_BPTC_SIGNED_FLOAT,
    GL_COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT, GL_COMPRESSED_RGB_FXT1_3DFX,
    GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RG_RGTC2, GL_COMPRESSED_SIGNED_R11_EAC,
    GL_COMPRESSED_SIGNED_RED_RGTC1, GL_COMPRESSED_SIGNED_RG11_EAC, GL_COMPRESSED_SIGNED_RG_RGTC2,
    GL_COMPRESSED_SLUMINANCE, GL_COMPRESSED_SLUMINANCE_ALPHA, GL_COMPRESSED_SRGB,
    GL_COMPRESSED_SRGB8_ALPHA8_ASTC_12x12_KHR, GL_COMPRESSED_SRGB8_ALPHA8_ASTC_4x4_KHR,
    GL_COMPRESSED_SRGB8_ALPHA8_ETC2_EAC, GL_COMPRESSED_SRGB8_ETC2,
    GL_COMPRESSED_SRGB8_PUNCHTHROUGH_ALPHA1_ETC2, GL_COMPRESSED_SRGB_ALPHA,
    GL_COMPRESSED_SRGB_ALPHA_BPTC_UNORM, GL_CONSTANT, GL_COORD_REPLACE, GL_DECAL,
    GL_DEPTH24_STENCIL8, GL_DEPTH32F_STENCIL8, GL_DEPTH_COMPONENT, GL_DEPTH_STENCIL,
    GL_DEPTH_TEXTURE_MODE, GL_DONT_CARE, GL_DOT3_RGB, GL_DOT3_RGBA, GL_EYE_LINEAR, GL_EYE_PLANE,
    GL_FLOAT, GL_GENERATE_MIPMAP, GL_GREEN, GL_HALF_FLOAT, GL_INT, GL_INTENSITY, GL_INTERPOLATE,
    GL_LEQUAL, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_NEAREST, GL_LUMINANCE,
    GL_LUMINANCE_ALPHA, GL_MIRRORED_REPEAT, GL_MIRROR_CLAMP_EXT, GL_MODULATE, GL_NEAREST,
    GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_NEVER, GL_NONE, GL_NORMAL_MAP,
    GL_OBJECT_LINEAR, GL_OBJECT_PLANE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE_MINUS_SRC_COLOR,
    GL_OPERAND0_ALPHA, GL_OPERAND0_RGB, GL_PACK_ALIGNMENT, GL_POINT_SPRITE, GL_PREVIOUS,
    GL_PRIMARY_COLOR, GL_PROXY_TEXTURE_1D, GL_PROXY_TEXTURE_2D, GL_PROXY_TEXTURE_3D,
    GL_PROXY_TEXTURE_CUBE_MAP, GL_Q, GL_R, GL_RED, GL_REFLECTION_MAP, GL_REPEAT, GL_REPLACE,
    GL_REPLACE_EXT, GL_RG, GL_RGB, GL_RGBA, GL_RGB_SCALE, GL_S, GL_SHORT, GL_SOURCE0_ALPHA,
    GL_SOURCE0_RGB, GL_SPHERE_MAP, GL_SRC_ALPHA, GL_SRC_COLOR, GL_SUBTRACT, GL_T, GL_TEXTURE,
    GL_TEXTURE0, GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_ALPHA_SIZE,
    GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_BORDER, GL_TEXTURE_BORDER_COLOR,
    GL_TEXTURE_COMPARE_FUNC, GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPRESSED,
    GL_TEXTURE_COMPRESSED_IMAGE_SIZE, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z,
    GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_SEAMLESS, GL_TEXTURE_DEPTH,
    GL_TEXTURE_DEPTH_SIZE, GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, GL_TEXTURE_ENV_MODE,
    GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_GEN_MODE, GL_TEXTURE_GEN_Q, GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_HEIGHT,
    GL_TEXTURE_INTENSITY_SIZE, GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_LOD_BIAS,
    GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_MAX_LOD,
    GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MIN_LOD, GL_TEXTURE_PRIORITY, GL_TEXTURE_RED_SIZE,
    GL_TEXTURE_RESIDENT, GL_TEXTURE_STENCIL_SIZE, GL_TEXTURE_SWIZZLE_RGBA, GL_TEXTURE_WIDTH,
    GL_TEXTURE_WRAP_R, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_UNPACK_ALIGNMENT, GL_UNSIGNED_BYTE,
    GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_INT, GL_UNSIGNED_INT_8_8_8_8,
    GL_UNSIGNED_SHORT, GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_SHORT_4_4_4_4_REV,
    GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV,
)
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from .matrix import f32


def _e(name):
    return int(C[name])


MAX_TEXTURE_UNITS = 8  # Mesa's MAX_TEXTURE_COORD_UNITS: fixed-function units
MAX_TEXTURE_IMAGE_UNITS = 16
# glActiveTexture's range (GL 2.1 section 2.7: the larger of
# MAX_TEXTURE_COORDS and MAX_COMBINED_TEXTURE_IMAGE_UNITS, Mesa's 192);
# units past the fixed-function ones hold bindings and a LOD bias only.
MAX_COMBINED_TEXTURE_IMAGE_UNITS = 192

CUBE_FACES = tuple(range(GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z + 1))
# Target indices in Mesa's priority order (TEXTURE_CUBE_INDEX < 3D < 2D < 1D:
# a unit with several enabled uses the first, section 3.8.15).
TARGETS = (GL_TEXTURE_CUBE_MAP, GL_TEXTURE_3D, GL_TEXTURE_2D, GL_TEXTURE_1D)
TARGET_INDEX = {t: i for i, t in enumerate(TARGETS)}
PROXY_OF = {GL_PROXY_TEXTURE_1D: GL_TEXTURE_1D, GL_PROXY_TEXTURE_2D: GL_TEXTURE_2D,
            GL_PROXY_TEXTURE_3D: GL_TEXTURE_3D, GL_PROXY_TEXTURE_CUBE_MAP: GL_TEXTURE_CUBE_MAP}
DIMS = {GL_TEXTURE_1D: 1, GL_TEXTURE_2D: 2, GL_TEXTURE_3D: 3, GL_TEXTURE_CUBE_MAP: 2}

MIN_FILTERS = (GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
               GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR)
WRAPS = (GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT)

COMPARE_FUNCS = tuple(range(GL_NEVER, GL_ALWAYS + 1))

# glTexEnv (GL 2.1 section 3.13, ARB_texture_env_combine / crossbar / dot3)
ENV_MODES = (GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD, GL_COMBINE)
COMBINE_RGB_MODES = (GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE,
                     GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA)
COMBINE_ALPHA_MODES = COMBINE_RGB_MODES[:6]
SOURCES = (GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS) + \
    tuple(range(GL_TEXTURE0, GL_TEXTURE0 + MAX_TEXTURE_UNITS))
NUM_ARGS = {GL_REPLACE: 1, GL_MODULATE: 2, GL_ADD: 2, GL_ADD_SIGNED: 2, GL_INTERPOLATE: 3,
            GL_SUBTRACT: 2, GL_DOT3_RGB: 2, GL_DOT3_RGBA: 2}

# glTexGen
GEN_CAPS = (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q)
# Texgen modes as the program key numbers them (0: off).
TEXGEN_CODES = {GL_OBJECT_LINEAR: 1, GL_EYE_LINEAR: 2, GL_SPHERE_MAP: 3, GL_NORMAL_MAP: 4,
                GL_REFLECTION_MAP: 5}
TEXTURE_CAPS = (GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP) + GEN_CAPS

# Parameters of one unit's key (program.py reads them).
# target: index in TARGETS; combine: (mode_rgb, mode_a, shift_rgb, shift_a,
# args_rgb, args_a) with args as ((source, operand), ...) as Mesa's
# _CurrentCombine holds them after calculate_derived_texenv; shadow: 0 or
# the depth texture mode of a compared depth texture; clamp: bits of the
# coordinates whose GL_CLAMP needs the shader, plus 8 when the lookup needs
# a level of detail (explicit gradients), plus 16 when GL_CLAMP samples as
# GL_MIRROR_CLAMP_EXT (TextureState._clamp_bits); texgen: four
# TEXGEN_CODES (S, T, R, Q).
UnitKey = namedtuple("UnitKey", "target combine shadow clamp texgen")
# flat: every enabled unit's coordinates are the current value (renderer.
# texcoords_constant): not interpolated, as Mesa reads them as a constant.
# slots: unit 0 samples one of TEXTURE_SLOTS textures by the primitive's
# matrix slot (a batch across glBindTexture calls: renderer.texture_rebound).
TexturingKey = namedtuple("TexturingKey", "units normals flat slots", defaults=(0, 0))
TEXTURE_SLOTS = 8
SLOT_UNIT0 = 16  # the core texture units of the slots' textures: 16 .. 23


class TexImage:
    __slots__ = ("width", "height", "depth", "border", "internal", "base", "core_internal")

    def __init__(self, width, height, depth, border, internal, base, core_internal):
        self.width, self.height, self.depth = width, height, depth
        self.border, self.internal, self.base = border, internal, base
        self.core_internal = core_internal


class TextureObject:
    """A texture object (or a default texture, name 0)."""

    def __init__(self, name, target=0):
        self.name = name
        self.target = target
        self.images = [[None] * 16 for _ in range(6)]  # [face][level]
        self.min_filter = GL_NEAREST_MIPMAP_LINEAR
        self.mag_filter = GL_LINEAR
        self.wrap = [GL_REPEAT, GL_REPEAT, GL_REPEAT]
        self.border_color = (0.0, 0.0, 0.0, 0.0)
        self.min_lod, self.max_lod = -1000.0, 1000.0
        self.base_level, self.max_level = 0, 1000
        self.lod_bias = 0.0
        self.priority = 1.0
        self.generate_mipmap = False
        self.depth_mode = GL_LUMINANCE
        self.compare_mode = GL_NONE
        self.compare_func = GL_LEQUAL
        self.core = 0  # the core texture's name (0: not made yet)
        self.serial = 0  # bumped by every change
        self._complete = None  # (serial, base complete, mipmap complete)
        self._applied = None  # texture-object state last set on the core texture

    def faces(self):
        return 6 if self.target == GL_TEXTURE_CUBE_MAP else 1

    def touch(self):
        self.serial += 1

    # -- completeness (texobj.c _mesa_test_texobj_completeness) -------------------
    def completeness(self):
        if self._complete is not None and self._complete[0] == self.serial:
            return self._complete[1:]
        result = self._test_completeness()
        self._complete = (self.serial,) + result
        return result

    def _test_completeness(self):
        base_level = self.base_level
        if not 0 <= base_level < 16:
            return False, False
        if self.max_level < base_level:
            return True, False
        base = self.images[0][base_level]
        if base is None or not (base.width and base.height and base.depth):
            return False, False
        inner = [d - 2 * base.border for d in (base.width, base.height, base.depth)]
        if self.target == GL_TEXTURE_1D:
            inner[1] = inner[2] = 1
        elif self.target != GL_TEXTURE_3D:
            inner[2] = 1
        levels = max(inner).bit_length()
        max_levels = 16 if self.target != GL_TEXTURE_3D else 12
        top = min(self.max_level, base_level + levels - 1, max_levels - 1)
        # (Sizes without the border: Mesa's state tracker strips borders on
        # upload (StripTextureBorder), so its images have none and a bordered
        # level completes a chain of unbordered ones.)
        if self.target == GL_TEXTURE_CUBE_MAP:
            for face in range(1, 6):
                img = self.images[face][base_level]
                if img is None or img.width - 2 * img.border != inner[0] or \
                        img.internal != base.internal:
                    return False, False
        w, h, d = inner
        for level in range(base_level + 1, top + 1):
            w, h, d = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1)
            for face in range(self.faces()):
                img = self.images[face][level]
                if img is None or img.internal != base.internal:
                    return True, False
                size = [img.width - 2 * img.border, img.height - 2 * img.border,
                        img.depth - 2 * img.border]
                if self.target == GL_TEXTURE_1D:
                    size[1:] = [1, 1]
                elif self.target != GL_TEXTURE_3D:
                    size[2] = 1
                if size != [w, h, d]:
                    return True, False
            if w == h == d == 1:
                break
        return True, True

    def complete(self):
        base, mipmap = self.completeness()
        if self.min_filter in (GL_NEAREST, GL_LINEAR):
            return base
        return base and mipmap

    def base_image(self):
        if 0 <= self.base_level < 16:
            return self.images[0][self.base_level]
        return None

    def top_level(self):
        """The last level sampled (Mesa's _MaxLevel)."""
        base = self.base_image()
        inner = [base.width - 2 * base.border, base.height - 2 * base.border,
                 base.depth - 2 * base.border]
        if self.target == GL_TEXTURE_1D:
            inner[1:] = [1, 1]
        elif self.target != GL_TEXTURE_3D:
            inner[2] = 1
        return min(self.max_level, self.base_level + max(inner).bit_length() - 1, 15)


class ImageUnit:
    """A texture image unit past the fixed-function ones (Mesa's
    gl_texture_unit without a gl_fixedfunc_texture_unit): its bindings and
    GL_TEXTURE_FILTER_CONTROL's bias."""
    fixed = False

    def __init__(self, defaults):
        self.bound = dict(defaults)
        self.lod_bias = 0.0


class TexUnit:
    """The fixed-function state of one texture unit."""
    fixed = True

    def __init__(self, defaults):
        self.enabled = 0  # bits by TARGET_INDEX
        self.bound = dict(defaults)  # target -> TextureObject
        self.env_mode = GL_MODULATE
        self.env_color = (0.0, 0.0, 0.0, 0.0)
        self.combine_rgb = GL_MODULATE
        self.combine_alpha = GL_MODULATE
        self.source_rgb = [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT]
        self.source_alpha = [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT]
        self.operand_rgb = [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA]
        self.operand_alpha = [GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA]
        self.rgb_scale = 1.0
        self.alpha_scale = 1.0
        self.lod_bias = 0.0
        self.gen_enabled = 0  # bits S, T, R, Q
        self.gen_mode = [GL_EYE_LINEAR] * 4
        self.object_plane = [(1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0),
                             (0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0)]
        self.eye_plane = list(self.object_plane)

    ENV_FIELDS = ("env_mode", "env_color", "combine_rgb", "combine_alpha", "source_rgb",
                  "source_alpha", "operand_rgb", "operand_alpha", "rgb_scale", "alpha_scale",
                  "lod_bias", "gen_enabled", "gen_mode", "object_plane", "eye_plane", "enabled")

    def snapshot(self):
        out = {}
        for name in self.ENV_FIELDS:
            v = getattr(self, name)
            out[name] = list(v) if isinstance(v, list) else v
        out["bound"] = dict(self.bound)
        return out

    def restore(self, saved):
        for name, v in saved.items():
            setattr(self, name, list(v) if isinstance(v, list) else (dict(v) if name == "bound"
                                                                     else v))

    def current(self):
        """The texture this unit samples, or None (Mesa's _Current): the first
        enabled target in priority order whose texture is complete."""
        mask = self.enabled
        for index, target in enumerate(TARGETS):
            if mask & (1 << index):
                obj = self.bound[target]
                if obj.complete():
                    return obj
        return None


def _base_env_format(obj):
    base = obj.base_image().base
    if base == GL_DEPTH_COMPONENT:
        return obj.depth_mode
    return base


def derived_combine(unit, base):
    """Mesa's combiner for a legacy environment mode (texstate.c
    calculate_derived_texenv), or the unit's own for GL_COMBINE:
    (mode_rgb, mode_a, shift_rgb, shift_a, args_rgb, args_a)."""
    if unit.env_mode == GL_COMBINE:
        mode_rgb, mode_a = unit.combine_rgb, unit.combine_alpha
        src_rgb, src_a = list(unit.source_rgb), list(unit.source_alpha)
        op_rgb, op_a = list(unit.operand_rgb), list(unit.operand_alpha)
        shift_rgb = {1.0: 0, 2.0: 1, 4.0: 2}[unit.rgb_scale]
        shift_a = {1.0: 0, 2.0: 1, 4.0: 2}[unit.alpha_scale]
    else:
        src_rgb = [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT]
        src_a = [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT]
        op_rgb = [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA]
        op_a = [GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA]
        shift_rgb = shift_a = 0
        if base == GL_ALPHA:
            src_rgb[0] = GL_PREVIOUS
        elif base in (GL_LUMINANCE, GL_RED, GL_RG, GL_RGB):
            src_a[0] = GL_PREVIOUS
        mode = unit.env_mode
        if mode in (GL_REPLACE, GL_MODULATE):
            mode_rgb = GL_REPLACE if base == GL_ALPHA else mode
            mode_a = mode
        elif mode == GL_DECAL:
            mode_rgb, mode_a = GL_INTERPOLATE, GL_REPLACE
            src_a[0] = GL_PREVIOUS
            if base in (GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY):
                src_rgb[0] = GL_PREVIOUS
            elif base in (GL_RED, GL_RG, GL_RGB):
                mode_rgb = GL_REPLACE
            elif base == GL_RGBA:
                src_rgb[2] = GL_TEXTURE
        elif mode == GL_BLEND:
            mode_rgb, mode_a = GL_INTERPOLATE, GL_MODULATE
            if base == GL_ALPHA:
                mode_rgb = GL_REPLACE
            else:
                if base == GL_INTENSITY:
                    mode_a = GL_INTERPOLATE
                    src_a[0] = GL_CONSTANT
                    op_a[2] = GL_SRC_ALPHA
                src_rgb[2] = GL_TEXTURE
                src_a[2] = GL_TEXTURE
                src_rgb[0] = GL_CONSTANT
                op_rgb[2] = GL_SRC_COLOR
        else:  # GL_ADD
            mode_rgb = GL_REPLACE if base == GL_ALPHA else GL_ADD
            mode_a = GL_ADD if base == GL_INTENSITY else GL_MODULATE
        if src_rgb[0] == GL_PREVIOUS:
            mode_rgb = GL_REPLACE
        if src_a[0] == GL_PREVIOUS:
            mode_a = GL_REPLACE
    n_rgb, n_a = NUM_ARGS[mode_rgb], NUM_ARGS[mode_a]
    args_rgb = tuple(zip(src_rgb[:n_rgb], op_rgb[:n_rgb]))
    args_a = tuple(zip(src_a[:n_a], op_a[:n_a]))
    return (mode_rgb, mode_a, shift_rgb, shift_a, args_rgb, args_a)


def _mesa_int(v):
    """An enum parameter as Mesa takes it from a float: (GLint) param[0]."""
    v = float(v)
    return int(v) if -2.0 ** 31 < v < 2.0 ** 31 else -2 ** 31  # (NaN too)


def _clamp01(values):
    return tuple(f32(min(max(float(v), 0.0), 1.0)) for v in values)


def _linear(obj):
    return obj.mag_filter == GL_LINEAR or obj.min_filter in (
        GL_LINEAR, GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR)


def _core_border(color, base):
    """The core sampler's border color for a texture of base format
    ``base`` stored as pixels.py stores it (a core format plus a swizzle).

    Mesa's state tracker gives the border color of the base format
    (st_translate_color: (0, 0, 0, a) for GL_ALPHA, (l, l, l, 1) for
    GL_LUMINANCE...), which llvmpipe puts in the stored channels before the
    view's swizzle; here each stored channel takes the value the swizzle
    hands on to the channel that reads it."""
    from . import pixels
    r, g, b, a = color
    translated = {GL_ALPHA: (0.0, 0.0, 0.0, a), GL_LUMINANCE: (r, r, r, 1.0),
                  GL_LUMINANCE_ALPHA: (r, r, r, a), GL_INTENSITY: (r, r, r, r),
                  GL_RED: (r, 0.0, 0.0, 1.0), GL_RG: (r, g, 0.0, 1.0),
                  GL_RGB: (r, g, b, 1.0)}.get(base, color)
    out = [0.0, 0.0, 0.0, 0.0]
    channels = (GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA)
    for k, source in enumerate(pixels.swizzle(base)):
        if source in channels:
            out[channels.index(source)] = translated[k]
    return tuple(out)


def _quantize_bias(bias):
    """util_quantize_lod_bias: clamped to [-16, 16], rounded to 1/256."""
    b = min(max(float(bias), -16.0), 16.0) * 256.0
    return (math.floor(b + 0.5) if b >= 0 else -math.floor(-b + 0.5)) / 256.0


def transform_plane(plane, inv):
    """_mesa_transform_vector(u, v, inv): the eye plane times the inverse
    modelview, row vector times matrix, in GLfloat (texgen.c)."""
    v0, v1, v2, v3 = plane
    out = []
    for col in range(4):
        m = inv[col * 4:col * 4 + 4]
        s = f32(f32(v0 * m[0]) + f32(v1 * m[1]))
        s = f32(s + f32(v2 * m[2]))
        out.append(f32(s + f32(v3 * m[3])))
    return tuple(out)


class TextureState:
    """All texturing state of a context (``state.textures``)."""

    def __init__(self, state):
        self.state = state
        self.defaults = {t: TextureObject(0, t) for t in TARGETS}
        self.units = [TexUnit(self.defaults) for _ in range(MAX_TEXTURE_UNITS)]
        self.active = 0
        self.objects = {}  # name -> TextureObject (generated or bound)
        self.serial = 0  # bumped by any change that can change the key
        self._key_for = None
        self._key = None
        self._samplers = None  # core sampler objects, one per unit
        self._sampler_applied = [None] * MAX_TEXTURE_UNITS
        self._bound_core = [None] * MAX_TEXTURE_UNITS
        self.hint_generate_mipmap = GL_DONT_CARE
        self._seamless_off = False
        # units 8..191 (made when first made active), the highest name
        # ever used (Mesa's MaxKey: glGenTextures goes on after it), the
        # point sprite's GL_COORD_REPLACE bits (held)
        self.image_units = {}
        self.max_name = 0
        self.coord_replace = 0

    def forget_core_bindings(self):
        """The GL below's texture bindings and seamless-cube setting are no
        longer the ones recorded (moderngl code ran: Context._resync): bind
        and set them again at the next draw."""
        self._bound_core = [None] * len(self._bound_core)
        self._seamless_off = False

    # -- helpers ----------------------------------------------------------------
    def _changed(self):
        """A change that may change the draw's key or values: the pending batch first."""
        self.state._touch()
        self.serial += 1

    @property
    def unit(self):
        if self.active < MAX_TEXTURE_UNITS:
            return self.units[self.active]
        return self.image_units[self.active]

    def all_units(self):
        """The fixed-function units and the image units made so far."""
        return self.units + list(self.image_units.values())

    def _raw(self):
        return self.state.driver.gl()

    # -- glActiveTexture ------------------------------------------------------------
    def active_texture(self, texture):
        """Any unit below GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, as Mesa
        (texstate.c active_texture); past the fixed-function units the
        texture matrix calls act on stacks of their own, as on Mesa, which
        nothing reads (glGet refuses them)."""
        unit = texture - GL_TEXTURE0
        if not 0 <= unit < MAX_COMBINED_TEXTURE_IMAGE_UNITS:
            return self.state.error(GL_INVALID_ENUM)
        if unit != self.active:
            self.state.asm.mesa_flush()
            if unit >= MAX_TEXTURE_UNITS and unit not in self.image_units:
                self.image_units[unit] = ImageUnit(self.defaults)
            stacks = self.state.texture_stacks
            while len(stacks) <= unit:
                stacks.append(type(stacks[0])(stacks[0].max_depth, self.state.error))
            self.active = unit
            self.state.select_texture_stack(unit)

    # -- enables ------------------------------------------------------------------
    def set_enabled(self, cap, on):
        unit = self.unit
        if not unit.fixed:  # Mesa: a target ignored, texgen refused
            if cap in GEN_CAPS:
                self.state.error(GL_INVALID_OPERATION)
            return
        if cap in GEN_CAPS:
            bit = 1 << GEN_CAPS.index(cap)
            new = unit.gen_enabled | bit if on else unit.gen_enabled & ~bit
            if new != unit.gen_enabled:
                self._changed()
                unit.gen_enabled = new
            return
        bit = 1 << TARGET_INDEX[cap]
        new = unit.enabled | bit if on else unit.enabled & ~bit
        if new != unit.enabled:
            self._changed()
            unit.enabled = new

    def is_enabled(self, cap, query="glIsEnabled"):
        unit = self.unit
        if not unit.fixed:  # as set_enabled; glGet says GL_INVALID_VALUE
            if cap in GEN_CAPS:
                self.state.error(GL_INVALID_OPERATION if query == "glIsEnabled"
                                 else GL_INVALID_VALUE)
            return False
        if cap in GEN_CAPS:
            return bool(unit.gen_enabled & (1 << GEN_CAPS.index(cap)))
        return bool(unit.enabled & (1 << TARGET_INDEX[cap]))

    # -- objects ------------------------------------------------------------------
    def gen(self, n):
        if n < 0:
            self.state.error(GL_INVALID_VALUE)
            return []
        # Mesa's _mesa_HashFindFreeKeyBlock: after the highest name
        # ever used (deleting it does not lower it).
        first = self.max_name + 1
        names = list(range(first, first + n))
        for name in names:
            self.objects[name] = TextureObject(name)
        self.max_name = max(self.max_name, first + n - 1)
        return names

    def delete(self, names, n=0):
        if n < 0:  # (the count; names are GLuint)
            return self.state.error(GL_INVALID_VALUE)
        for name in names:
            obj = self.objects.get(name)
            if obj is None or name == 0:
                continue
            self._changed()
            for unit in self.all_units():  # every unit's binding goes to 0
                for target, bound in list(unit.bound.items()):
                    if bound is obj:
                        unit.bound[target] = self.defaults[target]
            self._release(obj)
            del self.objects[name]

    def _release(self, obj):
        if obj.core:
            raw = self._raw()
            ids = (ctypes.c_uint * 1)(obj.core)
            raw.glDeleteTextures(1, ids)
            obj.core = 0
            for i, core in enumerate(self._bound_core):
                if core is not None and core[1] == ids[0]:
                    self._bound_core[i] = None

    def is_texture(self, name):
        obj = self.objects.get(name)
        return bool(obj is not None and obj.target)

    def bind(self, target, name):
        if target not in TARGET_INDEX:
            return self.state.error(GL_INVALID_ENUM)
        if name == 0:
            obj = self.defaults[target]
        else:
            obj = self.objects.get(name)
            if obj is None:
                obj = self.objects[name] = TextureObject(name)
                self.max_name = max(self.max_name, name)
            if obj.target == 0:
                obj.target = target
                obj.depth_mode = GL_LUMINANCE
            elif obj.target != target:
                return self.state.error(GL_INVALID_OPERATION)
        if self.unit.bound[target] is not obj:
            if not self._rebind_in_batch(target, obj):
                self._changed()
            self.unit.bound[target] = obj

    def bound(self, target):
        return self.unit.bound[target]

    def prioritize(self, names, priorities):
        if names is None:  # a negative count (texgl.py)
            return self.state.error(GL_INVALID_VALUE)
        for name, p in zip(names, priorities):
            obj = self.objects.get(name)
            if obj is not None and name:
                obj.priority = f32(min(max(float(p), 0.0), 1.0))

    def are_resident(self, names):
        """(all resident, per-name residences): every texture is resident in
        Mesa; an unknown name is GL_INVALID_VALUE."""
        if len(names) < 0:
            self.state.error(GL_INVALID_VALUE)
            return False, []
        for name in names:
            if name == 0 or name not in self.objects:  # (generated ones too)
                self.state.error(GL_INVALID_VALUE)
                return False, []
        return True, [True] * len(names)

    # -- the core texture ---------------------------------------------------------
    def core_texture(self, obj):
        """The core texture of ``obj``, made on first use, bound to its
        target on a scratch unit."""
        raw = self._raw()
        if not obj.core:
            ids = (ctypes.c_uint * 1)()
            raw.glGenTextures(1, ids)
            obj.core = ids[0]
            obj._applied = None
        raw.glActiveTexture(GL_TEXTURE0 + MAX_TEXTURE_IMAGE_UNITS - 2)
        raw.glBindTexture(obj.target, obj.core)
        return obj.core

    # -- draw time ------------------------------------------------------------------
    def key(self):
        """Per enabled unit (up to the last one) its UnitKey, None where
        disabled; () when no unit is enabled.  Cached until a change."""
        serial = (self.serial, self._objects_serial())
        if self._key_for == serial:
            return self._key
        units = []
        for unit in self.units:
            obj = unit.current()
            units.append(None if obj is None else self._unit_key(unit, obj))
        while units and units[-1] is None:
            units.pop()
        self._key = tuple(units)
        self._key_for = serial
        return self._key

    def _unit_key(self, unit, obj):
        """The UnitKey of ``unit`` sampling ``obj``."""
        base = _base_env_format(obj)
        combine = derived_combine(unit, base)
        shadow = 0
        if obj.compare_mode == GL_COMPARE_R_TO_TEXTURE and \
                obj.base_image().base == GL_DEPTH_COMPONENT:
            shadow = obj.depth_mode
        clamp = self._clamp_bits(obj)
        texgen = tuple(TEXGEN_CODES[unit.gen_mode[j]] if unit.gen_enabled & (1 << j) else 0
                       for j in range(4))
        return UnitKey(TARGET_INDEX[obj.target], combine, shadow, clamp, texgen)

    def _objects_serial(self):
        """What of the bound objects the key depends on (which they are, their serials)."""
        return tuple((id(unit.bound[t]), unit.bound[t].serial) for unit in self.units
                     if unit.enabled for t in TARGETS)

    def _rebind_in_batch(self, target, obj):
        """glBindTexture on unit 0 of a texture that gives the program the
        same shape: the pending batch goes on, the primitives after this
        call sampling ``obj`` (renderer.texture_rebound: texture slots).
        Mesa's FLUSH_VERTICES still happens for the vertex format model."""
        if self.active != 0:
            return False
        unit = self.units[0]
        old = unit.current()
        if old is None or old.target != target or old.target == GL_TEXTURE_CUBE_MAP \
                or not obj.target or not obj.complete():
            return False
        old_key = self._unit_key(unit, old)
        if old_key.shadow or old_key.clamp or self._unit_key(unit, obj) != old_key:
            return False
        if not self.state.driver.texture_rebound(obj):
            return False
        self.state.asm.mesa_flush()
        return True

    def needs_eye(self, key):
        """Whether texgen needs eye coordinates (Mesa's TEXGEN_NEED_EYE_COORD)."""
        return any(u is not None and any(m >= 2 for m in u.texgen) for u in key)

    def _mirror_clamp(self):
        """Whether the core context takes GL_MIRROR_CLAMP_EXT (Mesa's core
        profiles do: EXT_texture_mirror_clamp)."""
        have = self.__dict__.get("_have_mirror_clamp")
        if have is None:
            have = "GL_EXT_texture_mirror_clamp" in self.state.driver.mgl.extensions
            self._have_mirror_clamp = have
        return have

    def _clamp_bits(self, obj):
        """UnitKey.clamp: the coordinates (bits S, T, R) whose GL_CLAMP the
        shader completes, plus 8 when the lookup needs a level of detail.

        Mesa's llvmpipe samples GL_CLAMP natively (PIPE_TEX_WRAP_CLAMP: the
        coordinate times the size clamped to [0, size], then the border
        under linear filtering and the edge under nearest), which core
        profiles lack.  GL_MIRROR_CLAMP_EXT is the same for coordinates
        >= 0, so the shader only takes negative ones to 0; the level of
        detail must still come from the unclamped coordinate's derivatives
        (texture_program._sample).  Without the extension: CLAMP_TO_BORDER
        on coordinates clamped to [0, 1] under linear filtering, the edge
        under nearest (the edge texel differs at exactly 1.0 there)."""
        if obj.target == GL_TEXTURE_CUBE_MAP or GL_CLAMP not in obj.wrap:
            return 0
        mirror = self._mirror_clamp()
        if not mirror and not _linear(obj):
            return 0
        clamp = 0
        for j in range(DIMS[obj.target]):
            if obj.wrap[j] == GL_CLAMP:
                clamp |= 1 << j
        if not clamp:
            return 0  # (GL_CLAMP on a coordinate the target lacks: T of a 1D texture)
        # llvmpipe computes a level of detail for mipmaps and wherever the
        # minification and magnification filters differ.
        if obj.min_filter not in (GL_NEAREST, GL_LINEAR) or \
                (obj.min_filter == GL_LINEAR) != (obj.mag_filter == GL_LINEAR):
            clamp |= 8
        return clamp | (16 if mirror else 0)

    def sampler_params(self, obj, unit_index):
        unit = self.units[unit_index]
        mip = obj.min_filter not in (GL_NEAREST, GL_LINEAR)
        wraps = []
        for w in obj.wrap:
            if w == GL_CLAMP:
                # GL_CLAMP (see _clamp_bits): GL_MIRROR_CLAMP_EXT, else the
                # border texels under linear filtering, the edge under nearest.
                if self._mirror_clamp():
                    w = GL_MIRROR_CLAMP_EXT
                else:
                    w = GL_CLAMP_TO_BORDER if _linear(obj) else GL_CLAMP_TO_EDGE
            wraps.append(w)
        # Mesa quantizes the texture's and the unit's bias to 1/256 each
        # (util_quantize_lod_bias) and adds them (st_convert_sampler); the
        # core sampler quantizes the sum again, which keeps it.
        bias = f32(_quantize_bias(obj.lod_bias) + _quantize_bias(unit.lod_bias))
        compare = obj.compare_mode == GL_COMPARE_R_TO_TEXTURE and \
            obj.base_image().base == GL_DEPTH_COMPONENT
        border = obj.border_color
        if any(border) and obj.base_image().base != GL_DEPTH_COMPONENT:
            border = _core_border(border, obj.base_image().base)
        return (obj.min_filter, obj.mag_filter, tuple(wraps), border, obj.min_lod,
                obj.max_lod, bias, GL_COMPARE_R_TO_TEXTURE if compare else 0, obj.compare_func,
                mip)

    def bind_for_draw(self, key, objects=None):
        """Bind each enabled unit's core texture and sampler (``objects``:
        the texture per unit instead of the units' current ones, for a user
        program's samplers)."""
        raw = self._raw()
        if self._samplers is None:
            ids = (ctypes.c_uint * MAX_TEXTURE_UNITS)()
            raw.glGenSamplers(MAX_TEXTURE_UNITS, ids)
            self._samplers = list(ids)
        for i, ukey in enumerate(key):
            if ukey is None:
                continue
            if ukey.target == 0 and not self._seamless_off:
                # GL 2.1 cube maps filter each face on its own (Mesa's
                # CubeMapSeamless is off); moderngl turns seamless filtering on.
                raw.glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS)
                self._seamless_off = True
            obj = self.units[i].current() if objects is None else objects[i]
            self._apply_texture_state(obj)
            params = self.sampler_params(obj, i)
            sampler = self._samplers[i]
            if self._sampler_applied[i] != params:
                self._sampler_applied[i] = params
                self._set_sampler(sampler, params)
            core = (obj.target, obj.core)
            raw.glActiveTexture(GL_TEXTURE0 + i)
            if self._bound_core[i] != core:
                raw.glBindTexture(*core)
                self._bound_core[i] = core
            raw.glBindSampler(i, sampler)

    def bind_slots(self, objects):
        """The textures of a batch's texture slots on core units SLOT_UNIT0..,
        each with its own sampler object (unit 0's parameters and LOD bias)."""
        raw = self._raw()
        samplers = self.__dict__.get("_slot_samplers")
        if samplers is None:
            ids = (ctypes.c_uint * TEXTURE_SLOTS)()
            raw.glGenSamplers(TEXTURE_SLOTS, ids)
            samplers = self._slot_samplers = list(ids)
            self._slot_applied = [None] * TEXTURE_SLOTS
        for k, obj in enumerate(objects):
            self._apply_texture_state(obj)
            params = self.sampler_params(obj, 0)
            if self._slot_applied[k] != params:
                self._slot_applied[k] = params
                self._set_sampler(samplers[k], params)
            raw.glActiveTexture(GL_TEXTURE0 + SLOT_UNIT0 + k)
            raw.glBindTexture(obj.target, obj.core)
            raw.glBindSampler(SLOT_UNIT0 + k, samplers[k])

    def bind_for_program(self, samplers):
        """A user program's samplers: ``samplers`` maps a unit to the target
        its sampler uniforms read; each unit gets its bound texture of that
        target, or, where that is incomplete, Mesa's fallback texture
        (_mesa_get_fallback_texture: one texel (0, 0, 0, 1))."""
        if not samplers:
            return
        n = max(samplers) + 1
        if n > MAX_TEXTURE_UNITS:
            n = MAX_TEXTURE_UNITS
        key, objects = [None] * n, [None] * n
        for unit, target in samplers.items():
            if unit >= n:
                continue
            obj = self.units[unit].bound[target]
            if not (obj.target and obj.complete()):
                obj = self._fallback(target)
            objects[unit] = obj
            key[unit] = UnitKey(TARGET_INDEX[target], None, 0, 0, (0, 0, 0, 0))
        self.bind_for_draw(key, objects)

    def _fallback(self, target):
        fallbacks = self.__dict__.setdefault("_fallbacks", {})
        obj = fallbacks.get(target)
        if obj is None:
            from . import pixels
            obj = fallbacks[target] = TextureObject(0, target)
            obj.min_filter = GL_NEAREST
            obj.mag_filter = GL_NEAREST
            # (uploaded directly: this happens in the middle of a draw, which
            # a state change would flush)
            raw = self._raw()
            self.core_texture(obj)
            raw.glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
            texel = (ctypes.c_ubyte * 4)(0, 0, 0, 255)
            core = pixels.core_internal_format(GL_RGBA, GL_RGBA, GL_UNSIGNED_BYTE)
            for face in range(6 if target == GL_TEXTURE_CUBE_MAP else 1):
                if target == GL_TEXTURE_1D:
                    raw.glTexImage1D(target, 0, core, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel)
                elif target == GL_TEXTURE_3D:
                    raw.glTexImage3D(target, 0, core, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel)
                else:
                    t = target if target != GL_TEXTURE_CUBE_MAP else CUBE_FACES[face]
                    raw.glTexImage2D(t, 0, core, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel)
                obj.images[face][0] = TexImage(1, 1, 1, 0, GL_RGBA, GL_RGBA, core)
        return obj

    def _set_sampler(self, sampler, params):
        raw = self._raw()
        (min_f, mag_f, wraps, border, min_lod, max_lod, bias, cmp_mode, cmp_func, _) = params
        raw.glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, min_f)
        raw.glSamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, mag_f)
        for pname, w in zip((GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R), wraps):
            raw.glSamplerParameteri(sampler, pname, w)
        raw.glSamplerParameterfv(sampler, GL_TEXTURE_BORDER_COLOR, (ctypes.c_float * 4)(*border))
        raw.glSamplerParameterf(sampler, GL_TEXTURE_MIN_LOD, min_lod)
        raw.glSamplerParameterf(sampler, GL_TEXTURE_MAX_LOD, max_lod)
        raw.glSamplerParameterf(sampler, GL_TEXTURE_LOD_BIAS, bias)
        raw.glSamplerParameteri(sampler, GL_TEXTURE_COMPARE_MODE, cmp_mode)
        raw.glSamplerParameteri(sampler, GL_TEXTURE_COMPARE_FUNC, cmp_func)

    def _apply_texture_state(self, obj):
        """Base/max level and swizzle on the core texture object."""
        base = obj.base_image()
        compare = obj.compare_mode == GL_COMPARE_R_TO_TEXTURE and base.base == GL_DEPTH_COMPONENT
        wanted = (obj.base_level, obj.top_level(), base.base, obj.depth_mode, compare)
        if obj._applied == wanted:
            return
        from . import pixels
        raw = self._raw()
        self.core_texture(obj)
        self._bound_core[MAX_TEXTURE_IMAGE_UNITS - 2:] = []  # (scratch unit: not tracked)
        raw.glTexParameteri(obj.target, GL_TEXTURE_BASE_LEVEL, obj.base_level)
        raw.glTexParameteri(obj.target, GL_TEXTURE_MAX_LEVEL, wanted[1])
        fmt = base.base if base.base != GL_DEPTH_COMPONENT else obj.depth_mode
        swizzle = pixels.swizzle(fmt) if base.base != GL_DEPTH_COMPONENT else \
            _DEPTH_SWIZZLE[obj.depth_mode]
        if compare:
            # A shadow sampler's float result is the swizzled first channel;
            # the program applies the depth texture mode itself
            # (texture_program._sample; st/mesa's XXXX for GLSL 1.30 alike).
            swizzle = (GL_RED, GL_RED, GL_RED, GL_RED)
        raw.glTexParameteriv(obj.target, GL_TEXTURE_SWIZZLE_RGBA, (ctypes.c_int * 4)(*swizzle))
        obj._applied = wanted

    def uniforms(self, key):
        """u_texmat, u_env_color and u_texgen as bytes."""
        n = len(key)
        s = self.state
        mats = np.zeros((n, 16), np.float32)
        colors = np.zeros((n, 4), np.float32)
        planes = np.zeros((n * 8, 4), np.float32)
        for i, ukey in enumerate(key):
            unit = self.units[i]
            mats[i] = s.texture_stacks[i].top
            colors[i] = unit.env_color
            planes[i * 8:i * 8 + 4] = unit.object_plane
            planes[i * 8 + 4:i * 8 + 8] = unit.eye_plane
        return {"u_texmat": mats.tobytes(), "u_env_color": colors.tobytes(),
                "u_texgen": planes.tobytes()}

    def values_serial(self):
        s = self.state
        return (self.serial, tuple(st.serial for st in s.texture_stacks))

    def release(self):
        for obj in list(self.objects.values()) + list(self.defaults.values()):
            self._release(obj)
        if self._samplers:
            self._raw().glDeleteSamplers(len(self._samplers),
                                         (ctypes.c_uint * len(self._samplers))(*self._samplers))
            self._samplers = None

    # -- glTexEnv -----------------------------------------------------------------
    def tex_env(self, target, pname, params):
        """glTexEnv{f,i}[v]: ``params`` a tuple of numbers (4 for the color)."""
        unit = self.unit
        if target == GL_TEXTURE_FILTER_CONTROL:
            if pname != GL_TEXTURE_LOD_BIAS:
                return self.state.error(GL_INVALID_ENUM)
            value = f32(params[0])
            if value != unit.lod_bias:
                self._changed()
                unit.lod_bias = value
            return
        if target == GL_POINT_SPRITE:  # GL_COORD_REPLACE: held (texenv.c)
            if pname != GL_COORD_REPLACE:
                return self.state.error(GL_INVALID_ENUM)
            if not unit.fixed:
                return self.state.error(GL_INVALID_OPERATION)
            value = _mesa_int(params[0])
            if value not in (0, 1):
                return self.state.error(GL_INVALID_VALUE)
            bit = 1 << self.active
            if bool(self.coord_replace & bit) != bool(value):
                self.state._touch()  # (a point sprite's program changes: rasterization.py)
            self.coord_replace = self.coord_replace | bit if value else \
                self.coord_replace & ~bit
            return
        if target != GL_TEXTURE_ENV:
            return self.state.error(GL_INVALID_ENUM)
        if not unit.fixed:
            return None  # Mesa ignores GL_TEXTURE_ENV past the fixed units
        p = params[0]
        if pname == GL_TEXTURE_ENV_MODE:
            mode = _mesa_int(p)
            if mode == GL_REPLACE_EXT:
                mode = GL_REPLACE  # (set_env_mode)
            if mode not in ENV_MODES:
                return self.state.error(GL_INVALID_ENUM)
            self._set(unit, "env_mode", mode)
        elif pname == GL_TEXTURE_ENV_COLOR:
            self._set(unit, "env_color", _clamp01(params[:4]))
        elif pname == GL_COMBINE_RGB:
            if _mesa_int(p) not in COMBINE_RGB_MODES:
                return self.state.error(GL_INVALID_ENUM)
            self._set(unit, "combine_rgb", _mesa_int(p))
        elif pname == GL_COMBINE_ALPHA:
            if _mesa_int(p) not in COMBINE_ALPHA_MODES:
                return self.state.error(GL_INVALID_ENUM)
            self._set(unit, "combine_alpha", _mesa_int(p))
        elif GL_SOURCE0_RGB <= pname <= GL_SOURCE0_RGB + 2 or \
                GL_SOURCE0_ALPHA <= pname <= GL_SOURCE0_ALPHA + 2:
            if _mesa_int(p) not in SOURCES:
                return self.state.error(GL_INVALID_ENUM)
            alpha = pname >= GL_SOURCE0_ALPHA
            index = pname - (GL_SOURCE0_ALPHA if alpha else GL_SOURCE0_RGB)
            self._set_item(unit, "source_alpha" if alpha else "source_rgb", index, _mesa_int(p))
        elif GL_OPERAND0_RGB <= pname <= GL_OPERAND0_RGB + 2:
            if _mesa_int(p) not in (GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA,
                              GL_ONE_MINUS_SRC_ALPHA):
                return self.state.error(GL_INVALID_ENUM)
            self._set_item(unit, "operand_rgb", pname - GL_OPERAND0_RGB, _mesa_int(p))
        elif GL_OPERAND0_ALPHA <= pname <= GL_OPERAND0_ALPHA + 2:
            if _mesa_int(p) not in (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA):
                return self.state.error(GL_INVALID_ENUM)
            self._set_item(unit, "operand_alpha", pname - GL_OPERAND0_ALPHA, _mesa_int(p))
        elif pname in (GL_RGB_SCALE, GL_ALPHA_SCALE):
            value = float(p)
            if value not in (1.0, 2.0, 4.0):
                return self.state.error(GL_INVALID_VALUE)
            self._set(unit, "rgb_scale" if pname == GL_RGB_SCALE else "alpha_scale", value)
        else:
            return self.state.error(GL_INVALID_ENUM)

    def _set(self, unit, name, value):
        if getattr(unit, name) != value:
            self._changed()
            setattr(unit, name, value)

    def _set_item(self, unit, name, index, value):
        values = getattr(unit, name)
        if values[index] != value:
            self._changed()
            values = list(values)
            values[index] = value
            setattr(unit, name, values)

    def get_tex_env(self, target, pname):
        unit = self.unit
        if target == GL_TEXTURE_FILTER_CONTROL:
            if pname != GL_TEXTURE_LOD_BIAS:
                return self.state.error(GL_INVALID_ENUM)
            return (unit.lod_bias,)
        if target == GL_POINT_SPRITE:
            if pname != GL_COORD_REPLACE:
                return self.state.error(GL_INVALID_ENUM)
            if not unit.fixed:
                return self.state.error(GL_INVALID_OPERATION)
            return (int(bool(self.coord_replace & (1 << self.active))),)
        if target != GL_TEXTURE_ENV:
            return self.state.error(GL_INVALID_ENUM)
        if not unit.fixed:  # Mesa answers nothing there, and no error:
            return (0.0,) * (4 if pname == GL_TEXTURE_ENV_COLOR else 1)  # PyOpenGL's zeros
        simple = {GL_TEXTURE_ENV_MODE: unit.env_mode, GL_COMBINE_RGB: unit.combine_rgb,
                  GL_COMBINE_ALPHA: unit.combine_alpha, GL_RGB_SCALE: unit.rgb_scale,
                  GL_ALPHA_SCALE: unit.alpha_scale}
        if pname == GL_TEXTURE_ENV_COLOR:
            return unit.env_color
        if pname in simple:
            return (simple[pname],)
        for base, name in ((GL_SOURCE0_RGB, "source_rgb"), (GL_SOURCE0_ALPHA, "source_alpha"),
                           (GL_OPERAND0_RGB, "operand_rgb"),
                           (GL_OPERAND0_ALPHA, "operand_alpha")):
            if base <= pname <= base + 2:
                return (getattr(unit, name)[pname - base],)
        return self.state.error(GL_INVALID_ENUM)

    # -- glTexGen ---------------------------------------------------------------
    def tex_gen(self, coord, pname, params):
        unit = self.unit
        if not unit.fixed:  # texgen.c get_texgen
            return self.state.error(GL_INVALID_OPERATION)
        if coord not in (GL_S, GL_T, GL_R, GL_Q):
            return self.state.error(GL_INVALID_ENUM)
        j = coord - GL_S
        if pname == GL_TEXTURE_GEN_MODE:
            mode = _mesa_int(params[0])  # (GLenum) (GLint) params[0]
            allowed = {GL_OBJECT_LINEAR, GL_EYE_LINEAR}
            if j < 2:
                allowed |= {GL_SPHERE_MAP, GL_NORMAL_MAP, GL_REFLECTION_MAP}
            elif j == 2:
                allowed |= {GL_NORMAL_MAP, GL_REFLECTION_MAP}
            if mode not in allowed:
                return self.state.error(GL_INVALID_ENUM)
            self._set_item(unit, "gen_mode", j, mode)
        elif pname == GL_OBJECT_PLANE:
            self._set_item(unit, "object_plane", j, tuple(f32(v) for v in params[:4]))
        elif pname == GL_EYE_PLANE:
            mv = self.state.modelview
            mv.analyse()  # (texgen.c: _math_matrix_analyse when dirty, then its inverse)
            inv = mv.inverse()
            self._set_item(unit, "eye_plane", j,
                           transform_plane(tuple(f32(v) for v in params[:4]), inv))
        else:
            return self.state.error(GL_INVALID_ENUM)

    def get_tex_gen(self, coord, pname):
        unit = self.unit
        if not unit.fixed:
            return self.state.error(GL_INVALID_OPERATION)
        if coord not in (GL_S, GL_T, GL_R, GL_Q):
            return self.state.error(GL_INVALID_ENUM)
        j = coord - GL_S
        if pname == GL_TEXTURE_GEN_MODE:
            return (unit.gen_mode[j],)
        if pname == GL_OBJECT_PLANE:
            return unit.object_plane[j]
        if pname == GL_EYE_PLANE:
            return unit.eye_plane[j]
        return self.state.error(GL_INVALID_ENUM)


_DEPTH_SWIZZLE = {GL_LUMINANCE: (GL_RED, GL_RED, GL_RED, 1),
                  GL_INTENSITY: (GL_RED, GL_RED, GL_RED, GL_RED),
                  GL_ALPHA: (0, 0, 0, GL_RED),
                  GL_RED: (GL_RED, 0, 0, 1)}


# -- images ----------------------------------------------------------------------
LEVEL_SIZE_PNAMES = (GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE,
                     GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE,
                     GL_TEXTURE_DEPTH_SIZE)
_MAX_LEVELS = {GL_TEXTURE_1D: 15, GL_TEXTURE_2D: 15, GL_TEXTURE_3D: 12, GL_TEXTURE_CUBE_MAP: 15}
_MAX_SIZE = {GL_TEXTURE_1D: 16384, GL_TEXTURE_2D: 16384, GL_TEXTURE_3D: 2048,
             GL_TEXTURE_CUBE_MAP: 16384}
_TARGETS_BY_DIMS = {
    1: {GL_TEXTURE_1D: GL_TEXTURE_1D, GL_PROXY_TEXTURE_1D: GL_PROXY_TEXTURE_1D},
    2: {GL_TEXTURE_2D: GL_TEXTURE_2D, GL_PROXY_TEXTURE_2D: GL_PROXY_TEXTURE_2D,
        GL_PROXY_TEXTURE_CUBE_MAP: GL_PROXY_TEXTURE_CUBE_MAP,
        **{f: GL_TEXTURE_CUBE_MAP for f in CUBE_FACES}},
    3: {GL_TEXTURE_3D: GL_TEXTURE_3D, GL_PROXY_TEXTURE_3D: GL_PROXY_TEXTURE_3D},
}


def _legal_dimensions(target, level, width, height, depth, border):
    """teximage.c _mesa_legal_texture_dimensions (non-power-of-two allowed)."""
    base = PROXY_OF.get(target, target)
    if base in CUBE_FACES:
        base = GL_TEXTURE_CUBE_MAP
    max_size = (_MAX_SIZE[base] >> level) + 2 * border
    dims = DIMS[base]
    sizes = (width, height, depth)[:dims if base != GL_TEXTURE_CUBE_MAP else 2]
    for size in sizes:
        if size < 2 * border or size > max_size:
            return False
    if base == GL_TEXTURE_CUBE_MAP and width != height:
        return False
    return True


class _Images:
    """The image commands of TextureState (mixed in below)."""

    def _image_target(self, target, dims):
        """(object, face, is_proxy) for a glTexImage target, or None."""
        table = _TARGETS_BY_DIMS[dims]
        if target not in table:
            return None
        if target in PROXY_OF:
            proxies = self.__dict__.setdefault("proxies", {})
            obj = proxies.get(target)
            if obj is None:
                obj = proxies[target] = TextureObject(0, PROXY_OF[target])
            return obj, 0, True
        face = target - GL_TEXTURE_CUBE_MAP_POSITIVE_X if target in CUBE_FACES else 0
        return self.unit.bound[table[target]], face, False

    def _level_target(self, target, dims, level):
        """(object, face) for the (non-proxy) target of a sub-image or copy
        command and a legal level; None after Mesa's error (the target
        first, then the level)."""
        found = self._image_target(target, dims)
        if found is None or found[2]:
            return self.state.error(GL_INVALID_ENUM)
        obj, face, _ = found
        if not 0 <= level < _MAX_LEVELS[obj.target]:
            return self.state.error(GL_INVALID_VALUE)
        return obj, face

    def tex_image(self, dims, target, level, internal, width, height, depth, border,
                  format, type_, data):
        from . import pixels
        err = self.state.error
        found = self._image_target(target, dims)
        if found is None:
            return err(GL_INVALID_ENUM)
        obj, face, proxy = found
        if not 0 <= level < _MAX_LEVELS[obj.target]:
            return err(GL_INVALID_VALUE)
        if border not in (0, 1):
            return err(GL_INVALID_VALUE)
        if width < 0 or height < 0 or depth < 0:
            return err(GL_INVALID_VALUE)
        code = pixels.check_format_type(format, type_, dims)
        if code:
            return err(code)
        base = pixels.base_internal_format(internal)
        if base is None and internal in COMPRESSED_ONLY:
            base = COMPRESSED[internal][0]
        if base is None:
            return err(GL_INVALID_VALUE)
        code = pixels.check_internal_with_format(base, format, type_)
        if code:
            return err(code)
        if base == GL_DEPTH_COMPONENT and obj.target == GL_TEXTURE_3D:
            return err(GL_INVALID_OPERATION)
        if internal in COMPRESSED or internal in COMPRESSED_ONLY:  # (texture_error_check)
            if dims == 1 or (dims == 3 and internal not in COMPRESSED_3D):
                return err(GL_INVALID_ENUM)  # (_mesa_target_can_be_compressed)
            if internal in COMPRESSED_ONLY:
                return err(GL_INVALID_OPERATION)  # (compressedteximage_only_format)
        ok = _legal_dimensions(target, level, width, height, depth, border)
        if proxy:
            obj.images[face][level] = TexImage(width, height, depth, border, internal, base,
                                               0) if ok else None
            return
        if not ok:
            return err(GL_INVALID_VALUE)
        unpacked = None
        if data is not None:
            blob, store = data
            if isinstance(blob, PixelBufferError):
                return err(GL_INVALID_OPERATION)  # (the unpack buffer's bounds)
            if isinstance(blob, Exception):
                raise blob  # (pixel data too short: texgl._pixels)
            unpacked = self.state.pixel.texture_unpack(  # (pixel transfer: pixelrect.py)
                blob, width, height, depth, format, type_, store, base, f"glTexImage{dims}D",
                internal, dims)
        self.state._touch()
        core_internal = pixels.core_internal_format(internal, format, type_,
                                                    bool(data and data[1][0]))
        self._store_image(obj, face, level, dims, internal, base, width, height, depth, border,
                          unpacked, core_internal)

    def _store_image(self, obj, face, level, dims, internal, base, width, height, depth,
                     border, unpacked, core_internal):
        """Upload an image (unpacked by pixels.unpack, or None) as level
        ``level`` of ``face``; a border is stripped, as Mesa's state tracker
        strips it (ctx->Const.StripTextureBorder)."""
        if dims < 3:
            depth = 1
        if dims < 2:
            height = 1
        img = TexImage(width, height, depth, border, internal, base, core_internal)
        w, h, d = width - 2 * border, height - 2 * border, depth - 2 * border
        if dims < 3:
            d = 1
        if dims < 2:
            h = 1
        raw = self._raw()
        self.core_texture(obj)
        raw.glPixelStorei(GL_UNPACK_ALIGNMENT, 1)  # (core side: tightly packed)
        if unpacked is None:
            data, cfmt, ctype = None, _core_null_format(base), GL_UNSIGNED_BYTE
        else:
            data, cfmt, ctype = unpacked
            if border:
                data = _strip_border(data, width, height, depth, dims, cfmt, ctype)
        target = obj.target if obj.target != GL_TEXTURE_CUBE_MAP else CUBE_FACES[face]
        if dims == 1:
            raw.glTexImage1D(target, level, core_internal, w, 0, cfmt, ctype, data)
        elif dims == 2:
            raw.glTexImage2D(target, level, core_internal, w, h, 0, cfmt, ctype, data)
        else:
            raw.glTexImage3D(target, level, core_internal, w, h, d, 0, cfmt, ctype, data)
        obj.images[face][level] = img
        obj._applied = None
        obj.touch()
        self._changed()
        if obj.generate_mipmap and level == obj.base_level:
            self._generate_mipmap(obj)

    def compressed_tex_image(self, dims, target, level, internal, width, height, depth,
                             border, image_size, data):
        """glCompressedTexImage{1,2,3}D, checked as teximage.c's
        compressed_texture_error_check; 2D and cube map images of the
        formats in COMPRESSED, and 3D ones of BPTC's and ASTC's (Mesa 22.3's
        _mesa_target_can_be_compressed: no 1D, no other 3D), handed to core
        as they are.  ``data`` is bytes, or a PixelBufferError."""
        err = self.state.error
        found = self._image_target(target, dims)
        if found is None:
            return err(GL_INVALID_ENUM)
        obj, face, proxy = found
        if dims == 1 or (dims == 3 and (target != GL_TEXTURE_3D or
                                        internal not in COMPRESSED_3D)):
            return err(GL_INVALID_ENUM)
        if internal not in COMPRESSED:
            return err(GL_INVALID_ENUM)
        if isinstance(data, PixelBufferError):
            return err(GL_INVALID_OPERATION)  # (_mesa_validate_pbo_source_compressed)
        if not 0 <= level < _MAX_LEVELS[obj.target]:
            return err(GL_INVALID_VALUE)
        if border != 0:
            return err(GL_INVALID_OPERATION)  # (desktop GL)
        if image_size != compressed_size(internal, width, height, depth):
            return err(GL_INVALID_VALUE)
        ok = width >= 0 and height >= 0 and depth >= 0 and \
            _legal_dimensions(target, level, width, height, depth, 0)
        base = COMPRESSED[internal][0]
        if dims == 2:
            depth = 1
        if proxy:
            obj.images[face][level] = TexImage(width, height, depth, 0, internal, base,
                                               internal) if ok else None
            return
        if not ok:
            return err(GL_INVALID_VALUE)
        if data is not None and len(data) < image_size:
            raise ValueError(f"glCompressedTexImage{dims}D: the data holds {len(data)} bytes, "
                             f"but imageSize is {image_size}")
        self.state._touch()
        raw = self._raw()
        self.core_texture(obj)
        t = obj.target if obj.target != GL_TEXTURE_CUBE_MAP else CUBE_FACES[face]
        blob = None if data is None else bytes(data[:image_size])
        if dims == 3:
            raw.glCompressedTexImage3D(t, level, internal, width, height, depth, 0,
                                       image_size, blob)
        else:
            raw.glCompressedTexImage2D(t, level, internal, width, height, 0, image_size, blob)
        obj.images[face][level] = TexImage(width, height, depth, 0, internal, base, internal)
        obj._applied = None
        obj.touch()
        self._changed()

    def compressed_tex_sub_image(self, dims, target, level, offsets, sizes, format,
                                 image_size, data):
        """glCompressedTexSubImage{1,2,3}D in the order of Mesa 22.3's
        compressed_subtexture_target_check and compressed_subtexture_error_check.
        ``offsets`` and ``sizes`` are (x, y, z) and (w, h, d)."""
        err = self.state.error
        if dims == 1:
            return err(GL_INVALID_ENUM)  # (no 1D compressed textures)
        if dims == 2 and target not in (GL_TEXTURE_2D,) + CUBE_FACES:
            return err(GL_INVALID_ENUM)
        if dims == 3:
            if target != GL_TEXTURE_3D:
                return err(GL_INVALID_ENUM)
            if format not in COMPRESSED_3D:
                return err(GL_INVALID_OPERATION)  # (no other 3D compressed format)
        if format not in COMPRESSED:
            return err(GL_INVALID_ENUM if format in GENERIC_COMPRESSED else GL_INVALID_OPERATION)
        obj = self.unit.bound[GL_TEXTURE_CUBE_MAP if target in CUBE_FACES else target]
        face = target - GL_TEXTURE_CUBE_MAP_POSITIVE_X if target in CUBE_FACES else 0
        if not 0 <= level < _MAX_LEVELS[obj.target]:
            return err(GL_INVALID_VALUE)
        if isinstance(data, PixelBufferError):
            return err(GL_INVALID_OPERATION)  # (_mesa_validate_pbo_source_compressed)
        (x, y, z), (w, h, d) = offsets, sizes
        if image_size != _c_compressed_size(format, w, h, d):
            return err(GL_INVALID_VALUE)
        img = obj.images[face][level]
        if img is None or format != img.internal:
            return err(GL_INVALID_OPERATION)
        if w < 0 or h < 0 or d < 0:
            return err(GL_INVALID_VALUE)
        _, bw, bh, _ = COMPRESSED[format]
        if x < 0 or x + w > img.width or y < 0 or y + h > img.height or \
                z < 0 or z + d > img.depth:
            return err(GL_INVALID_VALUE)
        if x % bw or y % bh or (w % bw and x + w != img.width) or \
                (h % bh and y + h != img.height):
            return err(GL_INVALID_OPERATION)
        if data is None or not w or not h or not d:
            return None
        self.state._touch()
        raw = self._raw()
        self.core_texture(obj)
        t = obj.target if obj.target != GL_TEXTURE_CUBE_MAP else CUBE_FACES[face]
        if dims == 3:
            raw.glCompressedTexSubImage3D(t, level, x, y, z, w, h, d, format, image_size,
                                          bytes(data[:image_size]))
        else:
            raw.glCompressedTexSubImage2D(t, level, x, y, w, h, format, image_size,
                                          bytes(data[:image_size]))
        obj.touch()
        self._changed()

    def get_compressed_tex_image(self, target, level):
        """glGetCompressedTexImage: the image's bytes, or None after an error."""
        err = self.state.error
        if not (target in (GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D) or target in CUBE_FACES):
            return err(GL_INVALID_ENUM)
        obj = self.unit.bound[GL_TEXTURE_CUBE_MAP if target in CUBE_FACES else target]
        face = target - GL_TEXTURE_CUBE_MAP_POSITIVE_X if target in CUBE_FACES else 0
        if not 0 <= level < _MAX_LEVELS[obj.target]:
            return err(GL_INVALID_VALUE)
        img = obj.images[face][level]
        if img is None:  # (Mesa's dimensions_error_check of a 0x0x0 image)
            return err(GL_INVALID_VALUE) if obj.target in (GL_TEXTURE_1D, GL_TEXTURE_2D) else b""
        size = None
        if img.internal in COMPRESSED:
            size = compressed_size(img.internal, img.width, img.height, img.depth)
        elif img.internal in CORE_COMPRESSED_GENERIC:  # (what core chose, as compat)
            size = self.level_parameter(target, level, GL_TEXTURE_COMPRESSED_IMAGE_SIZE) \
                if self.level_parameter(target, level, GL_TEXTURE_COMPRESSED) == (1,) else None
            size = None if size is None else size[0]
        if size is None:
            return err(GL_INVALID_OPERATION)
        self.state.driver.flush()
        buf = (ctypes.c_ubyte * size)()
        raw = self._raw()
        self.core_texture(obj)
        raw.glGetCompressedTexImage(target, level, buf)
        return bytes(buf)

    def _generate_mipmap(self, obj):
        """GL_GENERATE_MIPMAP: core glGenerateMipmap (Mesa's st_generate_mipmap
        either way); the levels' images as Mesa allocates them."""
        base = obj.base_image()
        if base is None or not base.width:
            return
        raw = self._raw()
        self.core_texture(obj)
        raw.glTexParameteri(obj.target, GL_TEXTURE_BASE_LEVEL, obj.base_level)
        raw.glTexParameteri(obj.target, GL_TEXTURE_MAX_LEVEL, 1000)
        obj._applied = None
        raw.glGenerateMipmap(obj.target)
        w, h, d = (base.width - 2 * base.border, base.height - 2 * base.border,
                   base.depth - 2 * base.border)
        level = obj.base_level
        while (w > 1 or h > 1 or d > 1) and level < min(obj.max_level, 15):
            level += 1
            w, h = max(w // 2, 1), max(h // 2, 1)
            d = max(d // 2, 1) if obj.target == GL_TEXTURE_3D else 1
            for face in range(obj.faces()):
                obj.images[face][level] = TexImage(w, h, d, 0, base.internal, base.base,
                                                   base.core_internal)
        obj.touch()

    def tex_sub_image(self, dims, target, level, offsets, sizes, format, type_, data):
        from . import pixels
        err = self.state.error
        found = self._level_target(target, dims, level)
        if found is None:
            return None
        obj, face = found
        code = pixels.check_format_type(format, type_, dims)
        if code:
            return err(code)
        img = obj.images[face][level]
        if img is None:
            return err(GL_INVALID_OPERATION)
        code = pixels.check_internal_with_format(img.base, format, type_)
        if code:
            return err(code)
        full = (img.width, img.height, img.depth)[:dims]
        b = img.border
        for off, size, extent in zip(offsets, sizes, full):
            if size < 0:
                return err(GL_INVALID_VALUE)
            if off < -b or off + size > extent - b:
                return err(GL_INVALID_VALUE)
        if any(s == 0 for s in sizes):
            return
        if data is None:
            return
        blob, store = data
        if isinstance(blob, PixelBufferError):
            return err(GL_INVALID_OPERATION)  # (the unpack buffer's bounds)
        if isinstance(blob, Exception):
            raise blob  # (pixel data too short: texgl._pixels)
        w, h, d = (tuple(sizes) + (1, 1))[:3]
        unpacked = self.state.pixel.texture_unpack(  # (pixel transfer: pixelrect.py)
            blob, w, h, d, format, type_, store, img.base, f"glTexSubImage{dims}D",
            img.internal, dims)
        if unpacked is None:
            return
        self.state._touch()
        blob, cfmt, ctype = unpacked
        raw = self._raw()
        self.core_texture(obj)
        raw.glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        # (offsets in the stripped image: the border is gone)
        x, y, z = (tuple(o + b for o in offsets) + (0, 0))[:3]
        x -= b
        if dims >= 2:
            y -= b
        if dims == 3:
            z -= b
        # clip what falls on the stripped border
        tgt = obj.target if obj.target != GL_TEXTURE_CUBE_MAP else CUBE_FACES[face]
        if dims == 1:
            raw.glTexSubImage1D(tgt, level, x, w, cfmt, ctype, blob)
        elif dims == 2:
            raw.glTexSubImage2D(tgt, level, x, y, w, h, cfmt, ctype, blob)
        else:
            raw.glTexSubImage3D(tgt, level, x, y, z, w, h, d, cfmt, ctype, blob)
        obj.touch()
        self._changed()
        if obj.generate_mipmap and level == obj.base_level:
            self._generate_mipmap(obj)

    def copy_tex_image(self, dims, target, level, internal, x, y, width, height, border):
        """glCopyTexImage1D/2D: the frame's pixels read back (rows flipped:
        the frame is stored top row first) and uploaded as GL_RGBA floats."""
        from . import pixels
        err = self.state.error
        found = self._level_target(target, dims, level)
        if found is None:
            return None
        obj, face = found
        if border not in (0, 1):
            return err(GL_INVALID_VALUE)
        base = pixels.base_internal_format(internal)
        if base is None or internal in (1, 2, 3, 4):
            return err(GL_INVALID_ENUM)  # (copytexture_error_check)
        if base == GL_DEPTH_COMPONENT:
            return err(GL_INVALID_OPERATION)
        h = height if dims == 2 else 1
        if width < 0 or h < 0 or not _legal_dimensions(target, level, width, h, 1, border):
            return err(GL_INVALID_VALUE)
        self.state.driver.flush()
        rgba = self._read_frame(x, y, width, h)
        self.state._touch()
        # (Mesa's fallback_copy_texsubimage: the frame as RGBA float through
        # _mesa_texstore, with the pixel transfer; pixelrect.py's hook)
        self._store_image(obj, face, level, dims, internal, base, width, h, 1, border,
                          self.state.pixel.texture_unpack(rgba, width, h, 1, GL_RGBA,
                                                          GL_UNSIGNED_BYTE, _TIGHT, base,
                                                          "glCopyTexImage",
                                                          internal, dims),
                          pixels.core_internal_format(internal, GL_RGBA, GL_UNSIGNED_BYTE))

    def _read_frame(self, x, y, width, height):
        """uint8 RGBA of the frame's window rectangle, bottom row first;
        outside the frame reads as zero (undefined in GL)."""
        frame = self.state.driver.read_frame()[::-1]  # bottom row first
        out = np.zeros((height, width, 4), np.uint8)
        fh, fw = frame.shape[:2]
        x0, y0 = max(x, 0), max(y, 0)
        x1, y1 = min(x + width, fw), min(y + height, fh)
        if x1 > x0 and y1 > y0:
            out[y0 - y:y1 - y, x0 - x:x1 - x] = frame[y0:y1, x0:x1]
        return out.tobytes()

    def copy_tex_sub_image(self, dims, target, level, offsets, x, y, width, height):
        err = self.state.error
        found = self._level_target(target, dims, level)
        if found is None:
            return None
        obj, face = found
        img = obj.images[face][level]
        if img is None:
            return err(GL_INVALID_OPERATION)
        h = height if dims >= 2 else 1
        sizes = (width, h, 1)[:dims]
        full = (img.width, img.height, img.depth)[:dims]
        for off, size, extent in zip(offsets, sizes, full):
            if size < 0 or off < -img.border or off + size > extent - img.border:
                return err(GL_INVALID_VALUE)
        if width == 0 or h == 0:
            return
        self.state.driver.flush()
        rgba = self._read_frame(x, y, width, h)
        self.tex_sub_image(dims, target, level, offsets, (width, h, 1)[:dims], GL_RGBA,
                           GL_UNSIGNED_BYTE, (rgba, _TIGHT))

    def get_tex_image(self, target, level, format, type_, into=None, limit=False):
        """glGetTexImage: the image packed with the GL_PACK_* state, or None.
        ``limit``: the bytes a pack buffer holds from the offset (None: it is
        mapped; False: no pack buffer), GL_INVALID_OPERATION past it."""
        from . import pixels
        err = self.state.error
        if target in PROXY_OF or not (target in TARGET_INDEX and target != GL_TEXTURE_CUBE_MAP
                                      or target in CUBE_FACES):
            return err(GL_INVALID_ENUM)
        obj = self.unit.bound[GL_TEXTURE_CUBE_MAP if target in CUBE_FACES else target]
        face = target - GL_TEXTURE_CUBE_MAP_POSITIVE_X if target in CUBE_FACES else 0
        if not 0 <= level < _MAX_LEVELS[obj.target]:
            return err(GL_INVALID_VALUE)
        code = pixels.check_format_type(format, type_, DIMS[obj.target])
        if code:
            return err(code)
        img = obj.images[face][level]
        if img is None:
            return b""
        code = pixels.check_internal_with_format(img.base, format, type_)
        if code:
            return err(code)
        w = img.width - 2 * img.border
        h = img.height - 2 * img.border if DIMS[obj.target] >= 2 else 1
        d = img.depth - 2 * img.border if obj.target == GL_TEXTURE_3D else 1
        if limit is not False and (limit is None or pixels.image_size(
                w, h, d, format, type_, self.state.raster.pixel_store[0], DIMS[obj.target]) > limit):
            return err(GL_INVALID_OPERATION)  # (Mesa's pbo_error_check)
        self.state.driver.flush()
        core_type = pixels.readback_type(format, type_)
        raw = self._raw()
        self.core_texture(obj)
        size = w * h * d * 4 * (4 if core_type == GL_FLOAT else {
            GL_UNSIGNED_BYTE: 1, GL_UNSIGNED_SHORT: 2, GL_UNSIGNED_INT: 4}.get(core_type, 4))
        buf = (ctypes.c_ubyte * size)()
        raw.glPixelStorei(GL_PACK_ALIGNMENT, 1)
        tgt = obj.target if obj.target != GL_TEXTURE_CUBE_MAP else CUBE_FACES[face]
        fmt = GL_RGBA if img.base != GL_DEPTH_COMPONENT else GL_DEPTH_COMPONENT
        raw.glGetTexImage(tgt, level, fmt, core_type, buf)
        return pixels.pack(bytes(buf), w, h, d, format, type_, self.state.raster.pixel_store[0],
                           img.base, core_type, into=into)  # (the skipped bytes kept)

    def level_parameter(self, target, level, pname):
        """glGetTexLevelParameter: a tuple, or None after an error."""
        err = self.state.error
        if target in PROXY_OF:
            proxies = self.__dict__.setdefault("proxies", {})
            obj = proxies.get(target) or TextureObject(0, PROXY_OF[target])
            face = 0
        elif target in CUBE_FACES or (target in TARGET_INDEX and target != GL_TEXTURE_CUBE_MAP):
            obj = self.unit.bound[GL_TEXTURE_CUBE_MAP if target in CUBE_FACES else target]
            face = target - GL_TEXTURE_CUBE_MAP_POSITIVE_X if target in CUBE_FACES else 0
        else:
            return err(GL_INVALID_ENUM)
        if not 0 <= level < _MAX_LEVELS[obj.target]:
            return err(GL_INVALID_VALUE)
        img = obj.images[face][level]
        # Mesa's images have their border stripped (teximage.c
        # strip_texture_border, StripTextureBorder): the sizes without it and
        # no border; proxies keep what was asked.
        b = img.border if img is not None and target not in PROXY_OF else 0
        dims = DIMS[obj.target]
        if pname == GL_TEXTURE_WIDTH:
            return (img.width - 2 * b if img else 0,)
        # (a height or depth under 3 keeps its border rows there)
        if pname == GL_TEXTURE_HEIGHT:
            return (img.height - (2 * b if dims >= 2 and img.height >= 3 else 0) if img else 0,)
        if pname == GL_TEXTURE_DEPTH:
            return (img.depth - (2 * b if dims == 3 and img.depth >= 3 else 0) if img else 0,)
        if img is not None and target not in PROXY_OF and pname in (
                GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_COMPRESSED,
                GL_TEXTURE_COMPRESSED_IMAGE_SIZE) and (
                    img.internal in COMPRESSED or img.internal in CORE_COMPRESSED_GENERIC):
            # (stored compressed, or maybe: core chose as compat chooses, and
            # reports the compressed format it picked, or the base one)
            self.core_texture(obj)
            out = (ctypes.c_int * 1)()
            t = obj.target if obj.target != GL_TEXTURE_CUBE_MAP else CUBE_FACES[face]
            raw = self._raw()
            raw.glGetTexLevelParameteriv(t, level, GL_TEXTURE_COMPRESSED, out)
            if pname == GL_TEXTURE_COMPRESSED:
                return (out[0],)
            if pname == GL_TEXTURE_COMPRESSED_IMAGE_SIZE and not out[0]:
                return err(GL_INVALID_OPERATION)
            raw.glGetTexLevelParameteriv(t, level, pname, out)
            if pname == GL_TEXTURE_INTERNAL_FORMAT:
                if img.internal in COMPRESSED:
                    return (img.internal,)
                return (CORE_TO_COMPAT_COMPRESSED.get(img.internal, {}).get(out[0], out[0]),)
            return (out[0],)
        if pname == GL_TEXTURE_INTERNAL_FORMAT:  # (a missing image: GL_RGBA, GL 4.0's default)
            if img is not None and img.internal in (GL_COMPRESSED_ALPHA, GL_COMPRESSED_INTENSITY) \
                    and target not in PROXY_OF:
                return (img.base,)  # (COMPRESSED_ALPHA/INTENSITY: stored uncompressed)
            return (img.internal if img else GL_RGBA,)
        if pname == GL_TEXTURE_BORDER:
            return (img.border - b if img else 0,)
        compressed = img is not None and img.internal in COMPRESSED
        if pname == GL_TEXTURE_COMPRESSED:
            return (int(compressed),)
        if pname == GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
            if not compressed:
                return err(GL_INVALID_OPERATION)
            return (compressed_size(img.internal, img.width, img.height, img.depth),)
        if pname == GL_TEXTURE_STENCIL_SIZE:  # (the depth-stencil formats' 8 bits)
            return (8 if img is not None and img.internal in (
                GL_DEPTH_STENCIL, GL_DEPTH24_STENCIL8, GL_DEPTH32F_STENCIL8) else 0,)
        if pname in LEVEL_SIZE_PNAMES:
            if img is None:
                return (0,)
            if compressed:  # (core stores it as compat does: its own answer)
                if target in PROXY_OF:
                    return (0,)
                self.core_texture(obj)
                out = (ctypes.c_int * 1)()
                t = obj.target if obj.target != GL_TEXTURE_CUBE_MAP else CUBE_FACES[face]
                self._raw().glGetTexLevelParameteriv(t, level, pname, out)
                return (out[0],)
            from . import pixels
            return (pixels.component_size(img.internal, img.base, pname, img.core_internal),)
        return err(GL_INVALID_ENUM)


_TIGHT = (0, 0, 0, 0, 0, 0, 0, 1)  # a pixel store with nothing to skip or pad


# Compressed formats (glCompressedTexImage2D, GL 1.3 / ARB_texture_compression):
# those Mesa's compatibility profile takes for 2D and cube map images and its
# core profile stores the same way, with their base format and block
# (width, height, bytes).  S3TC, RGTC, BPTC and FXT1.
COMPRESSED = {
    GL_COMPRESSED_RGB_S3TC_DXT1_EXT: (GL_RGB, 4, 4, 8),
    GL_COMPRESSED_RGBA_S3TC_DXT1_EXT: (GL_RGBA, 4, 4, 8),
    GL_COMPRESSED_RGBA_S3TC_DXT3_EXT: (GL_RGBA, 4, 4, 16),
    GL_COMPRESSED_RGBA_S3TC_DXT5_EXT: (GL_RGBA, 4, 4, 16),
    GL_COMPRESSED_RED_RGTC1: (GL_RED, 4, 4, 8),
    GL_COMPRESSED_SIGNED_RED_RGTC1: (GL_RED, 4, 4, 8),
    GL_COMPRESSED_RG_RGTC2: (GL_RG, 4, 4, 16),
    GL_COMPRESSED_SIGNED_RG_RGTC2: (GL_RG, 4, 4, 16),
    GL_COMPRESSED_RGBA_BPTC_UNORM: (GL_RGBA, 4, 4, 16),
    GL_COMPRESSED_SRGB_ALPHA_BPTC_UNORM: (GL_RGBA, 4, 4, 16),
    GL_COMPRESSED_RGB_BPTC_SIGNED_FLOAT: (GL_RGB, 4, 4, 16),
    GL_COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT: (GL_RGB, 4, 4, 16),
    GL_COMPRESSED_RGB_FXT1_3DFX: (GL_RGB, 8, 4, 16),
    GL_COMPRESSED_RGBA_FXT1_3DFX: (GL_RGBA, 8, 4, 16),
    GL_COMPRESSED_RGB8_ETC2: (GL_RGB, 4, 4, 8),
    GL_COMPRESSED_SRGB8_ETC2: (GL_RGB, 4, 4, 8),
    GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2: (GL_RGBA, 4, 4, 8),
    GL_COMPRESSED_SRGB8_PUNCHTHROUGH_ALPHA1_ETC2: (GL_RGBA, 4, 4, 8),
    GL_COMPRESSED_RGBA8_ETC2_EAC: (GL_RGBA, 4, 4, 16),
    GL_COMPRESSED_SRGB8_ALPHA8_ETC2_EAC: (GL_RGBA, 4, 4, 16),
    GL_COMPRESSED_R11_EAC: (GL_RED, 4, 4, 8),
    GL_COMPRESSED_SIGNED_R11_EAC: (GL_RED, 4, 4, 8),
    GL_COMPRESSED_RG11_EAC: (GL_RG, 4, 4, 16),
    GL_COMPRESSED_SIGNED_RG11_EAC: (GL_RG, 4, 4, 16),
}
# ASTC (llvmpipe has KHR_texture_compression_astc_ldr and _sliced_3d): RGBA and
# SRGB8_ALPHA8, 16 bytes a block of 4x4 ... 12x12
_ASTC_BLOCKS = ((4, 4), (5, 4), (5, 5), (6, 5), (6, 6), (8, 5), (8, 6), (8, 8), (10, 5),
                (10, 6), (10, 8), (10, 10), (12, 10), (12, 12))
COMPRESSED.update({first + i: (GL_RGBA, bw, bh, 16)
                   for first in (GL_COMPRESSED_RGBA_ASTC_4x4_KHR,
                                 GL_COMPRESSED_SRGB8_ALPHA8_ASTC_4x4_KHR)
                   for i, (bw, bh) in enumerate(_ASTC_BLOCKS)})
# GL_COMPRESSED_TEXTURE_FORMATS as Mesa's compatibility profile lists them
# (_mesa_get_compressed_formats on llvmpipe).
COMPRESSED_FORMATS = (GL_COMPRESSED_RGB_FXT1_3DFX, GL_COMPRESSED_RGBA_FXT1_3DFX,
                      GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT,
                      GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, GL_COMPRESSED_RGB8_ETC2,
                      GL_COMPRESSED_RGBA8_ETC2_EAC, GL_COMPRESSED_R11_EAC, GL_COMPRESSED_RG11_EAC,
                      GL_COMPRESSED_SIGNED_R11_EAC, GL_COMPRESSED_SIGNED_RG11_EAC,
                      GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2)


def _s3tc_names():
    from .constants import INTERNAL_CONSTANTS
    return {name: INTERNAL_CONSTANTS[name] for name in (
        "GL_COMPRESSED_RGB_S3TC_DXT1_EXT", "GL_COMPRESSED_RGBA_S3TC_DXT1_EXT",
        "GL_COMPRESSED_RGBA_S3TC_DXT3_EXT", "GL_COMPRESSED_RGBA_S3TC_DXT5_EXT")}


#: OpenGL.GL.EXT.texture_compression_s3tc's constants (fixedfunc run serves them).
S3TC_NAMES = _s3tc_names()


# glCompressedTexImage only (compressedteximage_only_format, and llvmpipe has
# no encoder for ASTC): glTexImage with them is GL_INVALID_OPERATION.
COMPRESSED_ONLY = frozenset(
    f for f in COMPRESSED if GL_COMPRESSED_R11_EAC <= f <= GL_COMPRESSED_SRGB8_ALPHA8_ETC2_EAC
    or GL_COMPRESSED_RGBA_ASTC_4x4_KHR <= f <= GL_COMPRESSED_SRGB8_ALPHA8_ASTC_12x12_KHR)
# The generic compressed formats core stores as given (pixels._INTERNAL
# "same"): core picks the block format compat picks; GL_COMPRESSED_LUMINANCE
# and _ALPHA are stored as RGTC (compat: LATC, the README), reported as LATC.
CORE_COMPRESSED_GENERIC = frozenset((GL_COMPRESSED_RGB, GL_COMPRESSED_RGBA, GL_COMPRESSED_SRGB,
                                     GL_COMPRESSED_SRGB_ALPHA, GL_COMPRESSED_RED, GL_COMPRESSED_RG,
                                     GL_COMPRESSED_LUMINANCE, GL_COMPRESSED_LUMINANCE_ALPHA))
CORE_TO_COMPAT_COMPRESSED = {
    GL_COMPRESSED_LUMINANCE: {GL_COMPRESSED_RED_RGTC1: GL_COMPRESSED_LUMINANCE_LATC1_EXT,
                              GL_RED: GL_LUMINANCE},
    GL_COMPRESSED_LUMINANCE_ALPHA: {GL_COMPRESSED_RG_RGTC2: GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT,
                                    GL_RG: GL_LUMINANCE_ALPHA}}
# The formats Mesa 22.3 takes for 3D images (_mesa_target_can_be_compressed):
# BPTC and ASTC.
COMPRESSED_3D = frozenset((GL_COMPRESSED_RGBA_BPTC_UNORM, GL_COMPRESSED_SRGB_ALPHA_BPTC_UNORM,
                           GL_COMPRESSED_RGB_BPTC_SIGNED_FLOAT,
                           GL_COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT)) | frozenset(
    f for f in COMPRESSED
    if GL_COMPRESSED_RGBA_ASTC_4x4_KHR <= f <= GL_COMPRESSED_SRGB8_ALPHA8_ASTC_12x12_KHR)
# glCompressedTexSubImage's GL_INVALID_ENUM formats (_mesa_generic_compressed_format_to_
# uncompressed_format): COMPRESSED_ALPHA .. RGBA, RED, RG, SRGB(_ALPHA), SLUMINANCE(_ALPHA)
GENERIC_COMPRESSED = frozenset((GL_COMPRESSED_ALPHA, GL_COMPRESSED_LUMINANCE,
                                GL_COMPRESSED_LUMINANCE_ALPHA, GL_COMPRESSED_INTENSITY,
                                GL_COMPRESSED_RGB, GL_COMPRESSED_RGBA, GL_COMPRESSED_RED,
                                GL_COMPRESSED_RG, GL_COMPRESSED_SRGB, GL_COMPRESSED_SRGB_ALPHA,
                                GL_COMPRESSED_SLUMINANCE, GL_COMPRESSED_SLUMINANCE_ALPHA))


def compressed_size(internal, width, height, depth=1):
    """The bytes of a compressed image (teximage.c compressed_tex_size)."""
    _, bw, bh, size = COMPRESSED[internal]
    return -(-width // bw) * -(-height // bh) * max(depth, 0) * size


def _c_compressed_size(internal, width, height, depth):
    """compressed_tex_size as C computes it, for any sizes: _mesa_format_image_size's
    uint32 block counts and product, as a GLint."""
    _, bw, bh, size = COMPRESSED[internal]
    m = 1 << 32
    n = ((width + bw - 1) % m) // bw * (((height + bh - 1) % m) // bh) * (depth % m) * size % m
    return n - m if n >= 1 << 31 else n


def _core_null_format(base):
    return {GL_DEPTH_COMPONENT: GL_DEPTH_COMPONENT, GL_LUMINANCE: GL_RED, GL_ALPHA: GL_RED,
            GL_INTENSITY: GL_RED, GL_LUMINANCE_ALPHA: GL_RG}.get(base, GL_RGBA)


def _strip_border(data, width, height, depth, dims, cfmt, ctype):
    """The image without its one-texel border (tightly packed rows)."""
    comps = {GL_RED: 1, GL_RG: 2, GL_RGB: 3, GL_BGR: 3, GL_RGBA: 4, GL_BGRA: 4,
             GL_DEPTH_COMPONENT: 1, GL_GREEN: 1, GL_BLUE: 1}.get(cfmt, 4)
    size = {GL_BYTE: 1, GL_UNSIGNED_BYTE: 1, GL_SHORT: 2, GL_UNSIGNED_SHORT: 2, GL_INT: 4,
            GL_UNSIGNED_INT: 4, GL_FLOAT: 4, GL_HALF_FLOAT: 2}.get(ctype)
    if size is None:  # a packed type: one value per pixel
        size, comps = (1 if ctype in (GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV)
                       else 2 if ctype < GL_UNSIGNED_INT_8_8_8_8 or ctype in (
                           GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV,
                           GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_1_5_5_5_REV)
                       else 4), 1
    pixel = size * comps
    a = np.frombuffer(data, np.uint8)
    shape = [depth if dims == 3 else 1, height if dims >= 2 else 1, width * pixel]
    a = a[:shape[0] * shape[1] * shape[2]].reshape(shape)
    z = slice(1, -1) if dims == 3 else slice(None)
    yy = slice(1, -1) if dims >= 2 else slice(None)
    return np.ascontiguousarray(a[z, yy, pixel:-pixel]).tobytes()


# -- parameters -------------------------------------------------------------------
class _Parameters:
    def _param_object(self, target):
        if target not in TARGET_INDEX:
            self.state.error(GL_INVALID_ENUM)
            return None
        return self.unit.bound[target]

    def tex_parameter(self, target, pname, params):
        """glTexParameter{f,i}[v] (texparam.c set_tex_parameteri/f).
        ``params`` come converted as Mesa's entry point converts them
        (texgl.py): an int for the integer pnames, floats for the others, an
        empty tuple for GL_TEXTURE_BORDER_COLOR from a scalar form (an error)."""
        obj = self._param_object(target)
        if obj is None:
            return
        err = self.state.error
        if pname == GL_TEXTURE_BORDER_COLOR:
            if len(params) < 4:
                return err(GL_INVALID_ENUM)  # (glTexParameter{f,i}: non-scalar pname)
            return self._param(obj, "border_color", tuple(f32(v) for v in params[:4]))
        if pname not in _PARAM_PNAMES:
            return err(GL_INVALID_ENUM)
        p = params[0]
        if pname in _INT_PNAMES:
            p = _mesa_int(p)
        if pname == GL_TEXTURE_MIN_FILTER:
            if p not in MIN_FILTERS:
                return err(GL_INVALID_ENUM)
            self._param(obj, "min_filter", p)
        elif pname == GL_TEXTURE_MAG_FILTER:
            if p not in (GL_NEAREST, GL_LINEAR):
                return err(GL_INVALID_ENUM)
            self._param(obj, "mag_filter", p)
        elif pname in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R):
            if p not in WRAPS:
                return err(GL_INVALID_ENUM)
            wrap = list(obj.wrap)
            wrap[(GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R).index(pname)] = p
            self._param(obj, "wrap", wrap)
        elif pname == GL_TEXTURE_PRIORITY:
            self._param(obj, "priority", f32(min(max(float(p), 0.0), 1.0)))
        elif pname in (GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD):
            self._param(obj, "min_lod" if pname == GL_TEXTURE_MIN_LOD else "max_lod", f32(p))
        elif pname in (GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL):
            if p < 0:
                return err(GL_INVALID_VALUE)
            self._param(obj, "base_level" if pname == GL_TEXTURE_BASE_LEVEL else "max_level", p)
        elif pname == GL_TEXTURE_LOD_BIAS:
            self._param(obj, "lod_bias", f32(p))
        elif pname == GL_GENERATE_MIPMAP:
            self._param(obj, "generate_mipmap", bool(p))
        elif pname == GL_DEPTH_TEXTURE_MODE:
            if p not in (GL_LUMINANCE, GL_INTENSITY, GL_ALPHA, GL_RED):
                return err(GL_INVALID_ENUM)
            self._param(obj, "depth_mode", p)
        elif pname == GL_TEXTURE_COMPARE_MODE:
            if p not in (GL_NONE, GL_COMPARE_R_TO_TEXTURE):
                return err(GL_INVALID_ENUM)
            self._param(obj, "compare_mode", p)
        elif pname == GL_TEXTURE_COMPARE_FUNC:
            if p not in COMPARE_FUNCS:
                return err(GL_INVALID_ENUM)
            self._param(obj, "compare_func", p)

    def _param(self, obj, name, value):
        if getattr(obj, name) != value:
            self.state._touch()
            setattr(obj, name, value)
            obj.touch()
            self.serial += 1

    def get_tex_parameter(self, target, pname):
        obj = self._param_object(target)
        if obj is None:
            return None
        values = {
            GL_TEXTURE_MIN_FILTER: (obj.min_filter,), GL_TEXTURE_MAG_FILTER: (obj.mag_filter,),
            GL_TEXTURE_WRAP_S: (obj.wrap[0],), GL_TEXTURE_WRAP_T: (obj.wrap[1],),
            GL_TEXTURE_WRAP_R: (obj.wrap[2],),
            # reported clamped (the framebuffer is fixed-point), as Mesa
            GL_TEXTURE_BORDER_COLOR: _clamp01(obj.border_color),
            GL_TEXTURE_PRIORITY: (obj.priority,), GL_TEXTURE_RESIDENT: (1,),
            GL_TEXTURE_MIN_LOD: (obj.min_lod,), GL_TEXTURE_MAX_LOD: (obj.max_lod,),
            GL_TEXTURE_BASE_LEVEL: (obj.base_level,), GL_TEXTURE_MAX_LEVEL: (obj.max_level,),
            GL_TEXTURE_LOD_BIAS: (obj.lod_bias,), GL_GENERATE_MIPMAP: (int(obj.generate_mipmap),),
            GL_DEPTH_TEXTURE_MODE: (obj.depth_mode,),
            GL_TEXTURE_COMPARE_MODE: (obj.compare_mode,),
            GL_TEXTURE_COMPARE_FUNC: (obj.compare_func,),
        }
        if pname not in values:
            return self.state.error(GL_INVALID_ENUM)
        return values[pname]


# glTexParameter's pnames: those taking an integer (Mesa converts a
# float to one) and the rest, floats (GL_TEXTURE_BORDER_COLOR apart)
_INT_PNAMES = frozenset((GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S,
                         GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R, GL_TEXTURE_BASE_LEVEL,
                         GL_TEXTURE_MAX_LEVEL, GL_GENERATE_MIPMAP, GL_DEPTH_TEXTURE_MODE,
                         GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPARE_FUNC))
_PARAM_PNAMES = _INT_PNAMES | {GL_TEXTURE_PRIORITY, GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD,
                               GL_TEXTURE_LOD_BIAS}


class Textures(_Images, _Parameters, TextureState):
    """``state.textures``."""


# -- glPushAttrib ------------------------------------------------------------------
_OBJECT_FIELDS = ("min_filter", "mag_filter", "wrap", "border_color", "min_lod", "max_lod",
                  "base_level", "max_level", "lod_bias", "priority", "generate_mipmap",
                  "depth_mode", "compare_mode", "compare_func")


def snapshot(textures, texture_bit, enable_bit):
    """What glPushAttrib saves of texturing: with GL_TEXTURE_BIT every
    unit's state, its bindings and the bound objects' parameters (attrib.c
    save_texture_state); with GL_ENABLE_BIT the units' enables."""
    out = {"active": textures.active}
    if texture_bit:
        out["units"] = [u.snapshot() for u in textures.units]
        objects = {id(o): o for u in textures.units for o in u.bound.values()}
        out["objects"] = [(o, {f: (list(getattr(o, f)) if isinstance(getattr(o, f), list)
                                   else getattr(o, f)) for f in _OBJECT_FIELDS})
                          for o in objects.values()]
    if enable_bit:
        out["enables"] = [(u.enabled, u.gen_enabled) for u in textures.units]
    return out


def restore(textures, saved):
    textures.state._touch()
    if "units" in saved:
        for unit, s in zip(textures.units, saved["units"]):
            bound = s["bound"]
            # (a texture deleted since the push is bound as the default)
            bound = {t: (o if o.name == 0 or textures.objects.get(o.name) is o
                         else textures.defaults[t]) for t, o in bound.items()}
            unit.restore(dict(s, bound=bound))
        for obj, fields in saved["objects"]:
            for f, v in fields.items():
                setattr(obj, f, list(v) if isinstance(v, list) else v)
            obj.touch()
    if "enables" in saved:
        for unit, (enabled, gen) in zip(textures.units, saved["enables"]):
            unit.enabled, unit.gen_enabled = enabled, gen
    if "units" in saved:
        textures.active_texture(GL_TEXTURE0 + saved["active"])
    textures.serial += 1
