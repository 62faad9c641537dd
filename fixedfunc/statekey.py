"""The program key of a draw, built in one place (Mesa's make_state_key,
src/mesa/main/ffvertex_prog.c).

:func:`build_key` reads the state the renderer draws with and returns the
canonical :class:`program.ProgramKey`: the core parts (shading, lighting,
texturing, the draw's shape) are gathered here, the per-fragment and
rasterization features through the registry of ``program.FEATURES`` (each
module registers its ``key`` there), and :func:`program.make_key` zeroes
what cannot matter.  Fields that give the same code are dropped: the
local viewer with no specular exponent (``shininess_zero``), where no half
vector is computed (shaders/lighting_pars.glsl); whether the lights need eye
coordinates still counts it (Mesa's _NeedEyeCoords), so ``object_space`` is
decided before the drop.  ``flat`` stays for points, though a point has one
vertex: llvmpipe's perspective-correct interpolation of a point's color is
not always its value (0.5 can come out 127, where flat gives Mesa's 128;
tests/test_program.py test_flat_points_keep_their_key).
"""
from .constants import (GL_LIGHT0, GL_LIGHTING, GL_NORMALIZE, GL_RESCALE_NORMAL,
                        GL_SEPARATE_SPECULAR_COLOR)
from . import rasterization
from .primitives import POINT_CLASS, TRIANGLE_CLASS
from .program import FEATURES, LightingKey, make_key
from .texture import TexturingKey
from .texture_program import needs_eye as _texgen_needs_eye


def _normals(caps):
    """0 as given, 1 GL_RESCALE_NORMAL, 2 GL_NORMALIZE (which wins)."""
    return 2 if caps[GL_NORMALIZE] else 1 if caps[GL_RESCALE_NORMAL] else 0


def texture_key(renderer):
    """The texturing part: None without texturing, else a TexturingKey."""
    units = renderer.state.textures.key()
    if not units:
        return None
    return TexturingKey(units, _normals(renderer.state.caps),
                        int(renderer.texcoords_constant(units)),
                        int(renderer._texture_slots is not None and units[0] is not None))


def lighting_key(renderer, cls, vertex_material, texture):
    """The lighting part: None with GL_LIGHTING off, else a LightingKey.

    Per enabled light (in GL_LIGHTi order): its number and whether it is
    directional, a spot, and attenuated (directional lights are never
    distance-attenuated, though they can be spots, so that bit is zeroed for
    them); then local viewer, two-sided (only for polygons: points and lines
    always show the front color), separate specular, the color-material and
    per-vertex material bitmasks, the normal mode, whether no exponent is
    lit, and whether Mesa lights in object space.
    """
    s = renderer.state
    caps = s.caps
    if not caps[GL_LIGHTING]:
        return None
    lt = s.lighting
    lights = []
    for i, light in enumerate(lt.lights):
        if caps[GL_LIGHT0 + i]:
            directional = light.directional
            lights.append((i, int(directional), int(light.spot),
                           int(light.attenuated and not directional)))
    lights = tuple(lights)
    cm = 0
    # Colors a glPopAttrib restored reach the tracked material only at the
    # next glColor (see attribs._restore_current); a color array's colors
    # are each vertex's own and are tracked (fuzz seed 210007).
    if renderer._array_colors or s.asm.color_set_since_freeze:
        for face, prop in lt.tracked():
            cm |= 1 << (face * 5 + prop)
    vm = vertex_material & ~cm
    local_viewer = int(lt.local_viewer)
    two_side = int(lt.two_side and cls == TRIANGLE_CLASS)
    separate = int(lt.color_control == GL_SEPARATE_SPECULAR_COLOR)
    # Mesa lights in object space where it needs no eye coordinates
    # (light.c _mesa_update_lighting / _mesa_update_tnl_spaces; texgen
    # needing eye coordinates sets _NeedEyeCoords too).
    object_space = not (local_viewer or separate or s.shade_model_phong
                        or any(not d or sp for _, d, sp, _ in lights)
                        or _texgen_needs_eye(texture))
    shininess_zero = int(lt.shininess_is_zero(two_side, vm))
    if shininess_zero:
        local_viewer = 0  # (no half vector: the same code)
    return LightingKey(lights, local_viewer, two_side, separate, cm, vm, _normals(caps),
                       shininess_zero, int(object_space))


def build_key(renderer, cls, vertex_material=0, unfilled=0, palette=False):
    """The canonical program key for drawing primitive class ``cls`` now
    (``unfilled``: the glPolygonMode of a pass drawing polygons unfilled)."""
    s = renderer.state
    texture = texture_key(renderer)
    lighting = lighting_key(renderer, cls, vertex_material, texture)
    features = {field: f.key(s, cls, renderer) for field, f in FEATURES.items()}
    points = cls == POINT_CLASS and not rasterization.native_points(s)  # (rasterization.py)
    return make_key(s.shade_model_flat, unfilled, points, lighting, palette, renderer._color_current,
                    s.shade_model_phong, texture, **features)
