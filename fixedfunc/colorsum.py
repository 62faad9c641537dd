"""The color sum and the secondary color (GL 2.1 sections 2.7, 3.9), as Mesa 22.3 draws them.

glSecondaryColor* (secondarygl.py) are vertex attribute calls whose records
(immediate.SECONDARY) travel like glFogCoord's; GL_SECONDARY_COLOR_ARRAY is
the color array's twin (arrays.py).  GL_COLOR_SUM is a capability.

Drawing follows Mesa's fixed-function programs.  ff_fragment_shader.cpp adds
the secondary color's RGB (its alpha replaced by 0) to the textured color,
before fog, whenever texenv_doing_secondary_color() holds: lighting with
GL_SEPARATE_SPECULAR_COLOR, or GL_COLOR_SUM.  With lighting that is the
separate specular color where the lighting key asks for it
(FF_SEPARATE_SPECULAR); lit with GL_SINGLE_COLOR, ffvertex_prog.c's
build_lighting writes no secondary color and the fragment program reads 0
(measured: the sum changes nothing), so lighting zeroes this field.
Without lighting ffvertex_prog.c passes the secondary color attribute
through (emit_passthrough) and the vertex color clamp applies; where it is
no varying input of the draw (filter_fp_input_mask: no secondary color
array, not in vbo_exec's vertex format) the fragment program reads the
current value as a constant (STATE_CURRENT_ATTRIB_MAYBE_VP_CLAMPED), as it
reads the primary color: the key then says FF_SECONDARY_CURRENT and the
value is handed on flat.  The key holds (kind,) only: 1 varying, 2 the
current value.
"""
from . import program, queries
from .constants import (
    GL_COLOR_SUM, GL_LIGHTING, GL_SECONDARY_COLOR_ARRAY, GL_SEPARATE_SPECULAR_COLOR,
)
from .immediate import SECONDARY  # noqa: F401  (the record tag, for readers)

VARYING, CURRENT = 1, 2


def _key(state, cls, renderer):
    caps = state.caps
    if not caps[GL_COLOR_SUM] or caps[GL_LIGHTING]:
        return None
    return CURRENT if renderer.secondary_current else VARYING


def _defines(value, key):
    lines = ["#define FF_COLOR_SUM 1"]
    if value == CURRENT:
        lines.append("#define FF_SECONDARY_CURRENT 1")
    return lines


def _attributes(value, key):
    return ("a_secondary",)


program.register_feature(program.Feature("color_sum", _key, _defines, _attributes))


# -- glBitmap ------------------------------------------------------------------------


def bitmap_defines(state):
    """The bitmap program's color sum (renderer.GlyphAtlas.program_for): a
    bitmap's fragments carry the raster secondary color (GL 2.1 section
    3.7), summed under GL_COLOR_SUM or lit with the separate specular color
    (section 3.9).  Mesa's bitmap quad adds the current secondary color at
    its flush when unlit, and nothing when lit (README's deviations)."""
    caps = state.caps
    if caps[GL_COLOR_SUM] or (caps[GL_LIGHTING]
                              and state.lighting.color_control == GL_SEPARATE_SPECULAR_COLOR):
        return ("#define FF_COLOR_SUM 1",)
    return ()


# -- glGet ----------------------------------------------------------------------------
_float32s = queries._float32s  # (current values are GLfloat state)

queries.register({
    "GL_CURRENT_SECONDARY_COLOR": ("n", lambda s: _float32s(s.asm.current_secondary())),
    "GL_SECONDARY_COLOR_ARRAY": ("b", lambda s: (s.client.enabled[GL_SECONDARY_COLOR_ARRAY],)),
    "GL_SECONDARY_COLOR_ARRAY_SIZE": ("i", lambda s: (
        s.client.size_of(GL_SECONDARY_COLOR_ARRAY),)),
    "GL_SECONDARY_COLOR_ARRAY_TYPE": ("e", lambda s: (
        s.client.arrays[GL_SECONDARY_COLOR_ARRAY].type,)),
    "GL_SECONDARY_COLOR_ARRAY_STRIDE": ("i", lambda s: (
        s.client.arrays[GL_SECONDARY_COLOR_ARRAY].stride,)),
})
