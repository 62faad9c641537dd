"""glPushAttrib / glPopAttrib: the server attribute stack (GL 2.1 section 6.1.14).

Each attribute group is a pair of functions, one taking a snapshot of the
group's state and one putting it back; a pushed entry is the list of
snapshots for the groups in the mask.  Which state belongs to which group
follows GL 2.1 tables 6.5 - 6.32.
"""
from .capabilities import CLIP_PLANES, MAX_ATTRIB_STACK_DEPTH
from .constants import (
    CONSTANTS as C, GL_ACCUM_BUFFER_BIT, GL_COLOR_BUFFER_BIT, GL_CURRENT_BIT, GL_DEPTH_BUFFER_BIT,
    GL_ENABLE_BIT, GL_EVAL_BIT, GL_FOG_BIT, GL_HINT_BIT, GL_LIGHTING_BIT, GL_LINE_BIT,
    GL_MULTISAMPLE_BIT, GL_PIXEL_MODE_BIT, GL_POINT_BIT, GL_POLYGON_BIT, GL_POLYGON_STIPPLE_BIT,
    GL_SCISSOR_BIT, GL_STENCIL_BUFFER_BIT, GL_TEXTURE_BIT, GL_TRANSFORM_BIT, GL_VIEWPORT_BIT,
)
from .errors import GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW
from .immediate import ATTRIBUTE_TAGS, EDGE, FOGCOORD, SECONDARY, TEXCOORD_TAGS
from .queries import HINT_TARGETS


def _caps(*names):
    return tuple(int(C[n]) for n in names)


# The enables each group saves besides ENABLE_BIT (which saves them all).
GROUP_CAPS = {
    GL_POINT_BIT: _caps("GL_POINT_SMOOTH", "GL_POINT_SPRITE"),
    GL_LINE_BIT: _caps("GL_LINE_SMOOTH", "GL_LINE_STIPPLE"),
    GL_POLYGON_BIT: _caps("GL_CULL_FACE", "GL_POLYGON_SMOOTH", "GL_POLYGON_STIPPLE",
                          "GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE",
                          "GL_POLYGON_OFFSET_POINT"),
    GL_LIGHTING_BIT: _caps("GL_LIGHTING", "GL_COLOR_MATERIAL",
                           *[f"GL_LIGHT{i}" for i in range(8)]),
    # (GL_COLOR_SUM is in the fog group, GL 2.1 table 6.20; Mesa's attrib.c
    # saves it in neither group: see README's deviations)
    GL_FOG_BIT: _caps("GL_FOG", "GL_COLOR_SUM"),
    GL_DEPTH_BUFFER_BIT: _caps("GL_DEPTH_TEST"),
    GL_STENCIL_BUFFER_BIT: _caps("GL_STENCIL_TEST"),
    GL_TRANSFORM_BIT: _caps("GL_NORMALIZE", "GL_RESCALE_NORMAL") + CLIP_PLANES,
    GL_COLOR_BUFFER_BIT: _caps("GL_ALPHA_TEST", "GL_BLEND", "GL_DITHER", "GL_COLOR_LOGIC_OP",
                               "GL_INDEX_LOGIC_OP"),
    GL_SCISSOR_BIT: _caps("GL_SCISSOR_TEST"),
    GL_EVAL_BIT: _caps("GL_AUTO_NORMAL", *[f"GL_MAP{d}_{kind}" for d in (1, 2) for kind in (
        "COLOR_4", "INDEX", "NORMAL", "TEXTURE_COORD_1", "TEXTURE_COORD_2", "TEXTURE_COORD_3",
        "TEXTURE_COORD_4", "VERTEX_3", "VERTEX_4")]),
    # (GL_TEXTURE_BIT's enables are per unit: texture.snapshot)
    GL_MULTISAMPLE_BIT: _caps("GL_MULTISAMPLE", "GL_SAMPLE_ALPHA_TO_COVERAGE",
                              "GL_SAMPLE_ALPHA_TO_ONE", "GL_SAMPLE_COVERAGE"),
}

# group bit -> (state attributes saved as they are).  The held state of
# queries.py goes where Mesa's attrib.c keeps it: the color index with the
# current values, the index clear value and mask with the color buffer.
GROUP_FIELDS = {
    GL_CURRENT_BIT: ("current_index",),
    GL_POINT_BIT: ("point_size", "point_size_int", "point_size_min", "point_size_max",
                   "point_fade_threshold", "point_attenuation", "point_sprite_origin"),
    GL_LINE_BIT: ("line_width", "line_stipple"),
    GL_POLYGON_BIT: ("cull_face_mode", "front_face", "polygon_mode", "polygon_offset"),
    GL_POLYGON_STIPPLE_BIT: ("polygon_stipple",),
    GL_LIGHTING_BIT: ("shade_model", "shade_model_flat"),
    GL_DEPTH_BUFFER_BIT: ("depth_func", "clear_depth", "depth_mask"),
    GL_STENCIL_BUFFER_BIT: ("clear_stencil",),
    GL_VIEWPORT_BIT: ("viewport", "depth_range"),
    GL_TRANSFORM_BIT: ("matrix_mode_value",),
    GL_EVAL_BIT: ("eval_grid1", "eval_grid2"),  # (the maps are no attribute state: evaluators.py)
    GL_COLOR_BUFFER_BIT: ("blend_func", "color_mask", "clear_color", "clear_index", "index_mask"),
    GL_PIXEL_MODE_BIT: ("pixel_zoom", "pixel_transfer"),  # (pixelrect.py)
    GL_ACCUM_BUFFER_BIT: ("clear_accum",),  # (pixelrect.py)
}

# Mesa's glPopAttrib(GL_HINT_BIT) sets these hints back and leaves the others
# (GL_GENERATE_MIPMAP_HINT, GL_FRAGMENT_SHADER_DERIVATIVE_HINT) as they are.
# GL_PHONG_HINT_WIN (Mesa lacks GL_WIN_phong_shading) is in the hint group,
# as the extension's state table says.
_RESTORED_HINTS = frozenset(HINT_TARGETS.index(int(C[n])) for n in (
    "GL_PERSPECTIVE_CORRECTION_HINT", "GL_POINT_SMOOTH_HINT", "GL_LINE_SMOOTH_HINT",
    "GL_POLYGON_SMOOTH_HINT", "GL_FOG_HINT", "GL_TEXTURE_COMPRESSION_HINT",
    "GL_PHONG_HINT_WIN"))


def _restore_hints(state, saved):
    state.hints = tuple(saved[i] if i in _RESTORED_HINTS else value
                        for i, value in enumerate(state.hints))


def _save_current(state):
    state.lighting.sync_color_material()
    asm = state.asm
    return ([(tag,) + asm.current(tag) for tag in ATTRIBUTE_TAGS] +
            [(EDGE, asm.current_edge_flag(), 0.0, 0.0, 0.0)],
            asm.current_texcoords()[1:], asm.current_fog(),  # texture units 1-7, glFogCoord
            asm.current_secondary())  # glSecondaryColor


def _restore_current(state, saved):
    # Mesa restores the current values without color material seeing them:
    # the tracked material keeps its last color until glColor is called.
    state.lighting.sync_color_material()
    records, texcoords, fogcoord, secondary = saved
    asm = state.asm
    for record in records:
        asm.stream.extend(record)
    # Units 1-7 get a record only where the value changed: a program that
    # never uses them keeps batches without their columns.
    for unit, (now, value) in enumerate(zip(asm.current_texcoords()[1:], texcoords), 1):
        if now != value:
            asm.stream.extend((TEXCOORD_TAGS[unit],) + tuple(value))
    if asm.current_fog() != fogcoord:  # (the same for the fog coordinate)
        asm.stream.extend((FOGCOORD, fogcoord, 0.0, 0.0, 1.0))
    if asm.current_secondary() != secondary:  # (and the secondary color)
        asm.stream.extend((SECONDARY,) + tuple(secondary))
    asm.color_frozen_at = len(asm.stream)


def push(state, mask):
    if len(state.attrib_stack) >= MAX_ATTRIB_STACK_DEPTH:
        return state.error(GL_STACK_OVERFLOW)
    entry = []
    caps = set()
    if mask & GL_ENABLE_BIT:
        caps.update(state.caps)
    for bit, group in GROUP_CAPS.items():
        if mask & bit:
            caps.update(group)
    if caps:
        entry.append(("caps", {c: state.caps[c] for c in caps}))
    for bit, fields in GROUP_FIELDS.items():
        if mask & bit:
            entry.append(("fields", {f: getattr(state, f) for f in fields}))
    if mask & GL_CURRENT_BIT:
        entry.append(("current", _save_current(state)))
        entry.append(("raster", state.raster.snapshot()))
    if mask & GL_LIGHTING_BIT:
        entry.append(("lighting", state.lighting.snapshot()))
    if mask & GL_HINT_BIT:
        entry.append(("hints", state.hints))
    if mask & GL_POINT_BIT:  # (Mesa's gl_point_attrib holds every unit's COORD_REPLACE)
        entry.append(("coord_replace", state.textures.coord_replace))
    if mask & GL_TRANSFORM_BIT:
        entry.append(("clip", state.clip.snapshot()))  # (the eye planes: clip.py)
    if mask & GL_FOG_BIT:
        entry.append(("fog", state.fog.snapshot()))
    if mask & GL_POINT_BIT:  # (every unit's GL_COORD_REPLACE: Mesa's Point.CoordReplace)
        entry.append(("coord_replace", state.textures.coord_replace))
    if mask & (GL_TEXTURE_BIT | GL_ENABLE_BIT):
        from . import texture
        entry.append(("textures", texture.snapshot(state.textures, mask & GL_TEXTURE_BIT,
                                                   mask & (GL_TEXTURE_BIT | GL_ENABLE_BIT))))
    state.attrib_stack.append(entry)


def pop(state):
    if not state.attrib_stack:
        return state.error(GL_STACK_UNDERFLOW)
    state._touch()
    # What color material tracked so far is material state now; a restored
    # GL_COLOR_MATERIAL enable then copies the current color, as glEnable does.
    state.lighting.sync_color_material()
    entry = state.attrib_stack.pop()
    for kind, saved in entry:
        if kind == "caps":
            state.caps.update(saved)
            state.lighting.sync_color_material()
        elif kind == "fields":
            for name, value in saved.items():
                setattr(state, name, value)
            if "matrix_mode_value" in saved:
                state.matrix_mode(saved["matrix_mode_value"])
        elif kind == "current":
            _restore_current(state, saved)
        elif kind == "raster":
            state.raster.restore(saved)
        elif kind == "lighting":
            state.lighting.restore(saved)
        elif kind == "hints":
            _restore_hints(state, saved)
        elif kind == "coord_replace":
            state.textures.coord_replace = saved
        elif kind == "clip":
            state.clip.restore(saved)
        elif kind == "fog":
            state.fog.restore(saved)
        elif kind == "textures":
            from . import texture
            texture.restore(state.textures, saved)
    state.lighting.serial += 1
    state.lighting.material_serial += 1
