"""Lines, points and polygons the GL 1.x way (GL 2.1 sections 3.3-3.5).

The state of glLineStipple, glPolygonStipple, glPolygonOffset and
glPointParameter lives on the State as plain fields (``line_stipple``,
``polygon_stipple``, ``polygon_offset``, ``point_size_min``...), so that
glPushAttrib saves them with their groups (attribs.py GROUP_FIELDS); the
setters validate as Mesa's lines.c, polygon.c and points.c do.

What core GL still has is mirrored natively (renderer._sync_draw):
GL_LINE_SMOOTH and wide lines go to the same llvmpipe stages in Mesa's core
profile as in its compatibility profile (the aaline stage, lp_setup_line),
and glPolygonOffset with GL_POLYGON_OFFSET_FILL is llvmpipe's own triangle
offset in both.  What core refuses is emulated in the generated program,
under the ProgramKey field ``raster``: the polygon stipple as Mesa's
pstipple does it, a discard by a 32x32 window-aligned pattern (a uniform);
the line stipple as Mesa's draw module does it, a geometry stage cutting
each line into its stippled pieces (shaders/stipple_geometry.glsl), the
counter at each line's start computed here from the draw's window
positions (draw_pipe_stipple.c's arithmetic).
"""
import struct

import numpy as np

from . import program
from .constants import (
    CONSTANTS as C, GL_BACK, GL_CCW, GL_CULL_FACE, GL_FRONT, GL_FRONT_AND_BACK, GL_LIGHTING,
    GL_LINE, GL_LINES, GL_LINE_LOOP, GL_LINE_SMOOTH, GL_LINE_STIPPLE, GL_LINE_STRIP, GL_LOWER_LEFT,
    GL_MULTISAMPLE, GL_NEAREST, GL_POINT, GL_POINTS, GL_POINT_DISTANCE_ATTENUATION,
    GL_POINT_FADE_THRESHOLD_SIZE, GL_POINT_SIZE_MAX, GL_POINT_SIZE_MIN, GL_POINT_SMOOTH,
    GL_POINT_SPRITE, GL_POINT_SPRITE_COORD_ORIGIN, GL_POLYGON, GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_POLYGON_STIPPLE, GL_QUADS, GL_QUAD_STRIP,
    GL_SCISSOR_TEST, GL_TRIANGLES, GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP, GL_UPPER_LEFT,
)
from .errors import GL_INVALID_ENUM, GL_INVALID_VALUE

POINT_CLASS = GL_POINTS  # (primitives.POINT_CLASS)
LINE_CLASS = GL_LINES  # (primitives.LINE_CLASS)
COUNTER_UNIT = 24  # the texture unit of the line stipple's counters (16-23: texture slots)
# The minimum resolvable difference of the frame's 24-bit depth
# (util_get_depth_format_mrd), a double as the draw module keeps it.
DEPTH_MRD = 1.0 / ((1 << 24) - 1)
TRIANGLE_CLASS = GL_TRIANGLES  # (primitives.TRIANGLE_CLASS)

_f32 = np.float32
SOLID_STIPPLE = b"\xff" * 128  # 32 rows of 4 bytes, bottom row first, MSB = leftmost


def init_state(state):
    """The defaults (_mesa_init_line, _mesa_init_polygon, _mesa_init_point)."""
    state.line_stipple = (1, 0xFFFF)  # (factor, pattern)
    state.polygon_stipple = SOLID_STIPPLE
    state.polygon_offset = (0.0, 0.0)  # (factor, units)
    state.point_size_min = 0.0
    state.point_size_max = 255.0  # MAX2(MaxPointSize, MaxPointSizeAA), set by the context
    state.point_fade_threshold = 1.0
    state.point_attenuation = (1.0, 0.0, 0.0)
    state.point_sprite_origin = GL_UPPER_LEFT


def _assign(state, name, value):
    if getattr(state, name) != value:
        state._touch()
        setattr(state, name, value)


# -- the commands (State.rasterization dispatches here) ----------------------------
def line_stipple(state, factor, pattern):
    """_mesa_LineStipple: the factor clamped to [1, 256], no error."""
    _assign(state, "line_stipple", (min(max(int(factor), 1), 256), int(pattern) & 0xFFFF))


def polygon_stipple(state, bits):
    """_mesa_PolygonStipple with the pattern already unpacked (canonical bytes)."""
    _assign(state, "polygon_stipple", bytes(bits))


def polygon_offset(state, factor, units):
    _assign(state, "polygon_offset", (float(_f32(factor)), float(_f32(units))))


_POINT_FIELDS = {GL_POINT_SIZE_MIN: "point_size_min", GL_POINT_SIZE_MAX: "point_size_max",
                 GL_POINT_FADE_THRESHOLD_SIZE: "point_fade_threshold"}


def point_parameter(state, pname, params):
    """_mesa_PointParameterfv: ``params`` the floats (the i forms converted)."""
    point_parameter_value(state, pname, params)
    update_point_size(state)


def update_point_size(state):
    """The legacy integer width, from the size clamped to [min, max]."""
    from .state import legacy_point_size
    state.point_size_int = legacy_point_size(clamped_point_size(state), state.point_size_range[1])


def point_parameter_value(state, pname, params):
    if pname == GL_POINT_DISTANCE_ATTENUATION:
        if len(params) < 3:
            params = tuple(params) + (0.0,) * (3 - len(params))
        return _assign(state, "point_attenuation", tuple(float(_f32(v)) for v in params[:3]))
    field = _POINT_FIELDS.get(pname)
    if field is not None:
        if params[0] < 0.0:
            return state.error(GL_INVALID_VALUE)
        return _assign(state, field, float(_f32(params[0])))
    if pname == GL_POINT_SPRITE_COORD_ORIGIN:
        value = int(params[0]) if np.isfinite(params[0]) else -1
        if value not in (GL_LOWER_LEFT, GL_UPPER_LEFT):
            return state.error(GL_INVALID_VALUE)
        return _assign(state, "point_sprite_origin", value)
    return state.error(GL_INVALID_ENUM)


COMMANDS = {"line_stipple": line_stipple, "polygon_stipple": polygon_stipple,
            "polygon_offset": polygon_offset, "point_parameter": point_parameter}


def pack_stipple(bits, store):
    """_mesa_pack_polygon_stipple: the 32x32 pattern into a client buffer's
    bytes under the GL_PACK_* state (LSB first, row length, skips,
    alignment), as _mesa_pack_bitmap writes it: each row's bytes whole, the
    bits before GL_PACK_SKIP_PIXELS in its first byte zero, so that a row
    sharing a byte with the row before overwrites it; the bytes it does not
    write stay zero."""
    _, lsb_first, row_length, _, skip_pixels, skip_rows, _, alignment = store
    pixels_per_row = row_length if row_length > 0 else 32
    stride = alignment * -(-pixels_per_row // (8 * alignment))
    rows = np.unpackbits(np.frombuffer(bits, np.uint8).reshape(32, 4), axis=1)
    size = (skip_rows + 31) * stride + (skip_pixels + 32 + 7) // 8
    out = np.zeros(size, np.uint8)
    order = "little" if lsb_first else "big"
    shift = skip_pixels % 8
    span = np.zeros((32, (shift + 32 + 7) // 8 * 8), np.uint8)
    span[:, shift:shift + 32] = rows
    spans = np.packbits(span, axis=1, bitorder=order)
    for r in range(32):  # (in order: a later row's first byte wins)
        start = (skip_rows + r) * stride + skip_pixels // 8
        out[start:start + spans.shape[1]] = spans[r]
    return out.tobytes()


# -- queries --------------------------------------------------------------------
def _register_queries():
    from . import queries
    queries.register({
        "GL_LINE_STIPPLE_PATTERN": ("i", lambda s: (s.line_stipple[1],)),
        "GL_LINE_STIPPLE_REPEAT": ("i", lambda s: (s.line_stipple[0],)),
        "GL_POLYGON_OFFSET_FACTOR": ("f", lambda s: (s.polygon_offset[0],)),
        "GL_POLYGON_OFFSET_UNITS": ("f", lambda s: (s.polygon_offset[1],)),
        "GL_POINT_SIZE_MIN": ("f", lambda s: (s.point_size_min,)),
        "GL_POINT_SIZE_MAX": ("f", lambda s: (s.point_size_max,)),
        "GL_POINT_FADE_THRESHOLD_SIZE": ("f", lambda s: (s.point_fade_threshold,)),
        "GL_POINT_DISTANCE_ATTENUATION": ("f", lambda s: s.point_attenuation),
        "GL_POINT_SPRITE_COORD_ORIGIN": ("e", lambda s: (s.point_sprite_origin,)),
    })


_register_queries()


# -- drawing --------------------------------------------------------------------
def uses_pipeline(state, cls):
    """Whether llvmpipe's draw pipeline takes this primitive class's draws
    for a rasterization state of ours.  It splits quads provoking-last then
    (see renderer.draw).  For filled triangles (unfilled ones the renderer
    knows): the polygon stipple (draw_pipe_validate.c draw_need_pipeline);
    and, when smooth points or lines make llvmpipe leave its rasterizer state
    to the draw module (lp_state_rasterizer.c: need_pipeline keeps
    offset_tri/line/point and light_twoside in the draw state instead of
    clearing them), any polygon offset enable or two-sided lighting, each of
    which draw_need_pipeline then answers with the pipeline.  (Measured with
    a quad whose (1, 2, 3) and (1, 3, 4) halves have no area: Mesa draws its
    (1, 2, 4) half exactly under these states.)"""
    if cls != TRIANGLE_CLASS:
        return False
    caps = state.caps
    if caps[GL_POLYGON_STIPPLE]:
        return True
    if not (caps[GL_POINT_SMOOTH] or caps[GL_LINE_SMOOTH]):
        return False
    return bool(caps[GL_POLYGON_OFFSET_FILL] or caps[GL_POLYGON_OFFSET_LINE]
                or caps[GL_POLYGON_OFFSET_POINT]
                or (caps[GL_LIGHTING] and state.lighting.two_side))


def line_stipple_on(state):
    """st_atom_rasterizer.c: the stipple is off for an all-ones pattern."""
    return state.caps[GL_LINE_STIPPLE] and state.line_stipple[1] != 0xFFFF


def outline_stipple_on(state, renderer=None):
    """The line stipple on glPolygonMode(GL_LINE) outlines: the generated
    program's unfilled pass stipples them (a user program's does not)."""
    if not line_stipple_on(state) or GL_LINE not in state.polygon_mode:
        return False
    return renderer is None or renderer.user_program is None


def outline_stipple_pass(key):
    """Whether the pass of ``key`` stipples its lines (the unfilled pass of
    GL_LINE under outline_stipple_on)."""
    return bool(key.raster) and "outline_stipple" in key.raster and \
        key.unfilled == GL_LINE


def smooth_line_geometry(key, state):
    """Whether the pass of ``key`` draws smooth lines out of a geometry
    stage (stipple_geometry.glsl; unfilled_geometry.glsl's GL_LINE
    outlines): llvmpipe draws those right only on a program object's first
    smooth draw (the renderer relinks it before each later one; README)."""
    return state.caps[GL_LINE_SMOOTH] and (
        key.unfilled == GL_LINE or bool(key.raster) and "line_stipple" in key.raster)


def smooth_point_pass(key):
    """Whether the pass of ``key`` draws GL_POINT polygons' points smooth
    (unfilled_aapoint.glsl), under the stipple's native viewport."""
    return bool(key.raster) and "point_smooth_unfilled" in key.raster and \
        key.unfilled == GL_POINT


def sprites_on(state):
    """GL_POINT_SPRITE: points rasterize as core GL's do (no legacy snapping)."""
    return state.caps[GL_POINT_SPRITE]


def multisampling(state):
    """_mesa_is_multisample_enabled: GL_MULTISAMPLE on a multisampled frame."""
    return state.caps[GL_MULTISAMPLE] and state.driver.samples > 0


def smooth_points_on(state):
    """st_atom_rasterizer.c: point_smooth = !PointSprite && SmoothFlag &&
    !multisample (multisampled points ignore GL_POINT_SMOOTH)."""
    return (state.caps[GL_POINT_SMOOTH] and not state.caps[GL_POINT_SPRITE]
            and not multisampling(state))


def native_points(state):
    """Whether points are drawn without the legacy snapping of the vertex
    stage: sprites (core's own points), smooth points (aapoint_geometry) and
    multisampled points (lp_setup.c: legacy_points = !point_quad_rasterization
    && !multisample, so llvmpipe draws float-sized squares)."""
    return state.caps[GL_POINT_SPRITE] or state.caps[GL_POINT_SMOOTH] or multisampling(state)


def clamped_point_size(state):
    """glPointSize clamped to GL_POINT_SIZE_MIN/MAX, as st_atom_rasterizer.c
    does when the size is not per vertex."""
    size, lo, hi = state.point_size, state.point_size_min, state.point_size_max
    return lo if size < lo else hi if size > hi else size  # (Mesa's CLAMP: min wins below)


def native_point_size(state):
    """The size core GL draws points at: a sprite's float size (llvmpipe
    clamps to its range), or the legacy integer width (state.point_size_int)."""
    if sprites_on(state) or multisampling(state):
        lo, hi = state.point_size_range
        size = clamped_point_size(state)
        return float(_f32(lo if size < lo else hi if size > hi else size))
    return state.point_size_int


def _key(state, cls, renderer):
    """The shape-changing enables (a tuple of names), or None."""
    if cls == POINT_CLASS:
        # (ffvertex_prog.c: the size per vertex when the attenuation is not 1, 0, 0)
        atten = ("point_atten",) if state.point_attenuation != (1.0, 0.0, 0.0) else ()
        if smooth_points_on(state):
            return ("point_smooth",) + atten
        if sprites_on(state):
            units = state.textures.key()
            mask = state.textures.coord_replace & ((1 << len(units)) - 1)
            return ("point_sprite", f"replace{mask}") + atten
        return atten + _point_scissor(state) or None
    if cls == TRIANGLE_CLASS:
        # (the offsets of the unfilled passes: their geometry stage offsets
        # the lines and points of a polygon as Mesa's offset stage does)
        flags = tuple(name for name, cap in (("polygon_stipple", GL_POLYGON_STIPPLE),
                                             ("offset_line", GL_POLYGON_OFFSET_LINE),
                                             ("offset_point", GL_POLYGON_OFFSET_POINT))
                      if state.caps[cap])
        if sprites_on(state) and GL_POINT in state.polygon_mode and (
                renderer is None or renderer.user_program is None):
            # (glPolygonMode(GL_POINT) polygons' points as sprites: unfilled_geometry.glsl)
            units = state.textures.key()
            mask = state.textures.coord_replace & ((1 << len(units)) - 1)
            flags += ("point_sprite_unfilled", f"replace{mask}")
        if smooth_points_on(state) and GL_POINT in state.polygon_mode and (
                renderer is None or renderer.user_program is None):
            flags += ("point_smooth_unfilled",)  # (unfilled_aapoint.glsl)
        if state.point_attenuation != (1.0, 0.0, 0.0) and GL_POINT in state.polygon_mode:
            flags += ("point_atten",)  # (the points of GL_POINT polygons: per-vertex sizes)
        if GL_POINT in state.polygon_mode:
            flags += _point_scissor(state)
        if outline_stipple_on(state, renderer):
            # (the outlines' stipple: unfilled_geometry.glsl with
            # outline_stipple_geometry.glsl)
            flags += ("outline_stipple",) + (
                ("rectangular",) if state.caps[GL_LINE_SMOOTH] else ())
        return flags or None
    if cls == LINE_CLASS and line_stipple_on(state):
        # (the length of a line is euclidean for smooth lines: line_rectangular)
        return ("line_stipple", "rectangular") if state.caps[GL_LINE_SMOOTH] \
            else ("line_stipple",)
    return None


def _point_scissor(state):
    """("point_scissor",) when GL 1.x points (snapped squares drawn as
    sprites) are scissored: point_scissor_pars_fragment.glsl."""
    return ("point_scissor",) if state.caps[GL_SCISSOR_TEST] and \
        not native_points(state) else ()


def _defines(value, key):
    lines = []
    if "point_scissor" in value and (key.points or key.unfilled == GL_POINT):
        lines.append(("#define FF_POINT_SCISSOR 1", (program.FRAGMENT,)))
    # (only filled polygons are stippled: not the unfilled pass's lines and points)
    if "polygon_stipple" in value and not key.unfilled:
        lines.append(("#define FF_POLYGON_STIPPLE 1", (program.FRAGMENT,)))
    if "point_smooth" in value:
        lines.append("#define FF_POINT_SMOOTH 1")
    if "point_smooth_unfilled" in value and key.unfilled == GL_POINT:
        lines.append("#define FF_UNFILLED_SMOOTH 1")
        lines.append("#define FF_POINT_SMOOTH 1")
    if "point_atten" in value and key.unfilled == GL_POINT:
        lines.append("#define FF_UNFILLED_ATTEN 1")
    if "point_atten" in value and key.unfilled in (0, GL_POINT):
        # (its fused multiply-adds are exact arithmetic: `precise`, as the
        # point and unfilled stages have it from program.compose)
        lines.append("#extension GL_ARB_gpu_shader5 : enable")
        lines.append("#define FF_POINT_ATTENUATION 1")
    if ("offset_line" in value and key.unfilled == GL_LINE) or \
            ("offset_point" in value and key.unfilled == GL_POINT):
        lines.append("#define FF_POLYGON_OFFSET 1")
    if "point_sprite_unfilled" in value and key.unfilled == GL_POINT:
        lines.append("#define FF_UNFILLED_SPRITE 1")
        mask = next(int(v[7:]) for v in value if v.startswith("replace"))
        if mask and key.texture is not None:
            lines.append(f"#define FF_COORD_REPLACE {mask}")
            lines.append("#define FF_TEXCOORD(i) ff_sprite_texcoord(i)")
    if "point_sprite" in value:
        mask = int(value[1][7:])
        if mask and key.texture is not None:
            lines.append(f"#define FF_COORD_REPLACE {mask}")
            lines.append("#define FF_TEXCOORD(i) ff_sprite_texcoord(i)")
    if "outline_stipple" in value and key.unfilled == GL_LINE:
        lines.append("#define FF_OUTLINE_STIPPLE 1")
        lines.append(f"#define FF_STIPPLE_MAX_VERTICES {_max_vertices(key)}")
        lines.append(MANUAL_PERSPECTIVE)
        if "rectangular" in value:
            lines.append("#define FF_LINE_RECTANGULAR 1")
    if "line_stipple" in value:
        lines.append(f"#define FF_STIPPLE_MAX_VERTICES {_max_vertices(key)}")
        lines.append(MANUAL_PERSPECTIVE)
        if "rectangular" in value:
            lines.append("#define FF_LINE_RECTANGULAR 1")
    return lines


# (the pieces' values premultiplied by their 1/w and divided in the
# fragment stage: common.glsl; glsl.py drops it for a user fragment shader)
MANUAL_PERSPECTIVE = "#define FF_MANUAL_PERSPECTIVE 1"


def _max_vertices(key):
    """As many vertices as one geometry invocation may emit: llvmpipe's
    1024 output components over what a vertex carries (its position, the
    four colors, texture coordinates, Phong varyings, a fog coordinate,
    with a margin), an even number."""
    per = 4 + 16 + 8
    if key.texture is not None:
        per += 4 * len(key.texture.units) + 1
    if key.phong and key.lighting is not None:
        per += 4 * (3 + bin(key.lighting.vertex_material).count("1"))
    n = min(1024 // per, 256)
    return max(2, n - n % 2)


def per_vertex_size(key):
    """Whether the draw's points take their size from gl_PointSize (the
    attenuation): core GL's GL_PROGRAM_POINT_SIZE then (renderer._render)."""
    return bool(key.raster) and "point_atten" in key.raster and \
        key.unfilled in (0, GL_POINT)


def _geometry(value, key):
    if "point_smooth" in value:
        return "aapoint_geometry"
    return "stipple_geometry" if "line_stipple" in value else None


def _stipple_rows(bits):
    """The pattern as 32 uints, row y's bit 31 - x set where (x, y) is drawn."""
    return struct.pack("32I", *struct.unpack(">32I", bits))


def stipple_viewport(renderer):
    """The native viewport of a stippled line draw: its centre at the
    window origin, its half sizes the powers of two at or above the
    frame's.  The geometry stage places each piece's ends at Mesa's window
    positions, and core GL's viewport transform (c * (1/w) * scale +
    translate) can reach any window position only with a zero translation
    (near a window edge, a translation of half the frame leaves steps of
    several ulps) and, under w = 1, a power-of-two scale (a product with
    another one skips values: a smooth stippled line's piece an ulp off,
    fuzz seed 95124).  (llvmpipe clips lines by the frame, not the
    viewport: draw_set_driver_clipping's guard band.)"""
    w, h = renderer.frame_width, renderer.frame_height
    pw, ph = 1 << max(w - 1, 0).bit_length(), 1 << max(h - 1, 0).bit_length()
    return (-pw, h - ph, 2 * pw, 2 * ph)


def _upload(renderer, prog, key):
    s = renderer.state
    if "point_scissor" in key.raster and (key.points or key.unfilled == GL_POINT):
        end = float(renderer.frame_height - s.scissor_box[1])
        prog.set("u_point_scissor_end", end, struct.pack("f", end))
    if "polygon_stipple" in key.raster and not key.unfilled:
        bits = s.polygon_stipple
        prog.set("u_polygon_stipple", bits, _stipple_rows(bits))
        height = renderer.frame_height
        prog.set("u_raster_frame", ("frame", height), struct.pack("f", float(height)))
    if key.unfilled and ("offset_line" in key.raster or "offset_point" in key.raster):
        # do_offset_tri's scale and units (draw_pipe_offset.c: units * mrd * 2,
        # in double, to float)
        factor, units = s.polygon_offset
        value = struct.pack("2f", factor, float(_f32(units * DEPTH_MRD * 2)))
        prog.set("u_polygon_offset", value, value)
    if "point_sprite" in key.raster or (
            "point_sprite_unfilled" in key.raster and key.unfilled == GL_POINT):
        # Mesa's sprite origin in its y-down window (st_atom_rasterizer.c:
        # UPPER_LEFT ^ Y_0_BOTTOM); the frame here is drawn the same way up.
        flip = 1 if s.point_sprite_origin == GL_LOWER_LEFT else 0
        prog.set("u_sprite_lower_left", flip, struct.pack("i", flip))
    if "point_atten" in key.raster:
        serial = ("ptmv", renderer._slots_serial)
        if prog.uploaded.get("u_point_eye_z") != serial:
            data = b"".join(struct.pack("4f", m[2], m[6], m[10], m[14])
                            for m in renderer._slots[0])
            prog.set("u_point_eye_z", serial, data)
        atten = struct.pack("4f", *s.point_attenuation, 1.0)
        prog.set("u_point_atten", atten, atten)
        lo, hi = s.point_size_range
        clamped = struct.pack("3f", s.point_size, max(s.point_size_min, lo),
                              min(s.point_size_max, hi))
        prog.set("u_point_clamped", clamped, clamped)
    if "point_smooth" in key.raster or smooth_point_pass(key):
        from .renderer import depth_xform, window_xform
        serial = ("aapoint", s.viewport, s.depth_range, renderer.frame_height)
        prog.set("u_window_xform", serial, window_xform(s.viewport, renderer.frame_height))
        prog.set("u_depth_xform", serial, depth_xform(s.depth_range))
        prog.set("u_stipple_xform", serial,
                 window_xform(stipple_viewport(renderer), renderer.frame_height))
        size = _f32(clamped_point_size(s))  # (aapoint_first_point: a radius of 1 up to size 2)
        radius = 1.0 if size <= 2.0 else float(_f32(_f32(0.5) * size))
        prog.set("u_aa_radius", radius, struct.pack("f", radius))
    if "line_stipple" in key.raster or outline_stipple_pass(key):
        from .renderer import depth_xform, window_xform
        serial = ("stipple", s.viewport, s.depth_range, renderer.frame_height)
        prog.set("u_window_xform", serial, window_xform(s.viewport, renderer.frame_height))
        prog.set("u_depth_xform", serial, depth_xform(s.depth_range))
        prog.set("u_stipple_xform", serial,
                 window_xform(stipple_viewport(renderer), renderer.frame_height))
        prog.set("u_line_stipple", s.line_stipple, struct.pack("2i", *s.line_stipple))
        prog.set("u_stipple_counters", COUNTER_UNIT, struct.pack("i", COUNTER_UNIT))


def prepare_outlines(renderer, source, slots, indices, edges):
    """Before a draw of polygons outlined under the line stipple: the
    counter at each triangle's start, by its number in the draw, into the
    counters texture (read by outline_stipple_geometry.glsl).

    As Mesa's unfilled and stipple stages count: the lines of a triangle
    drawn in GL_LINE (its flagged edges 2-0, 0-1, 1-2) add ceil(length)
    each; the counter restarts at a triangle that carries
    DRAW_PIPE_RESET_STIPPLE (draw_decompose_tmp.h: each one of GL_TRIANGLES,
    strips and fans, the first of a quad, of a polygon) and reaches the
    unfilled stage (not culled), and at one drawn in another mode
    (stipple_reset_tri/point).  A triangle crossing the clip volume starts
    at 0 (emit_poly's reset) and adds its clipped outline's lengths
    (_clipped_outline_steps)."""
    from . import vertexdata
    from .renderer import window_xform
    s = renderer.state
    n = len(indices) // 3
    resets = []
    for mode, _, count in source.segments:
        if mode in (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN):
            k = count // 3 if mode == GL_TRIANGLES else max(count - 2, 0)
            resets += [True] * k
        elif mode in (GL_QUADS, GL_QUAD_STRIP):
            k = count // 4 if mode == GL_QUADS else max((count - 2) // 2, 0)
            resets += [True, False] * k
        elif mode == GL_POLYGON and count >= 3:
            resets += [True] + [False] * (count - 3)
    if len(resets) != n:
        resets = [True] * n
    resets = np.array(resets, bool)
    idx = np.asarray(indices).reshape(-1, 3)
    clip = source.clip_coordinates(slots)
    xform = struct.unpack("4f", window_xform(s.viewport, renderer.frame_height))
    win = vertexdata.window_positions(clip, xform).astype(np.float32)
    outside = np.abs(clip[:3]).max(axis=0) > clip[3]
    if vertexdata.USER_PLANES:
        outside |= vertexdata.outside_user_planes(clip, vertexdata.USER_PLANES)
    clipped = outside[idx].any(axis=1)
    flags = np.asarray(edges, np.float32).reshape(-1)
    if getattr(source, "edge_flags", None) is not None:
        flags = flags * np.asarray(source.edge_flags, np.float32).reshape(-1)[indices]
    flags = (flags * np.float32(getattr(source, "edge_flag", 1.0))).reshape(-1, 3) > 0.5
    x, y = win[0][idx], win[1][idx]  # (n, 3) each
    with np.errstate(invalid="ignore", over="ignore"):
        ex, ey = x[:, 0] - x[:, 2], y[:, 0] - y[:, 2]
        fx, fy = x[:, 1] - x[:, 2], y[:, 1] - y[:, 2]
        det = ex * fy - ey * fx
        ccw = ~(det >= 0)
        front = ccw == (s.front_face == GL_CCW)
        zero = det == 0
        cw_mode = s.polygon_mode[0] if s.front_face != GL_CCW else s.polygon_mode[1]
        mode = np.where(front, s.polygon_mode[0], s.polygon_mode[1])
        mode = np.where(zero, cw_mode, mode)
        culled = np.zeros(n, bool)
        if s.enabled(GL_CULL_FACE):
            cull = s.cull_face_mode
            back = ~front | zero
            culled = ((cull in (GL_FRONT, GL_FRONT_AND_BACK)) & ~back) | \
                ((cull in (GL_BACK, GL_FRONT_AND_BACK)) & back)
        total = np.zeros(n, np.int64)
        for a, b, corner in ((2, 0, 2), (0, 1, 0), (1, 2, 1)):
            dx, dy = x[:, b] - x[:, a], y[:, b] - y[:, a]
            if s.caps[GL_LINE_SMOOTH]:
                length = np.sqrt(dx * dx + dy * dy)
            else:
                length = np.maximum(np.abs(dx), np.abs(dy))
            steps = np.where(np.isfinite(length), np.ceil(length), 0).astype(np.int64)
            total += np.where(flags[:, corner], steps, 0)
    line = (mode == GL_LINE) & ~culled & ~clipped
    total = np.where(line, total, 0)
    if clipped.any():
        planes = vertexdata.USER_PLANES
        faces = (s.polygon_mode, s.front_face == GL_CCW,
                 s.cull_face_mode if s.enabled(GL_CULL_FACE) else None)
        for t in np.flatnonzero(clipped):
            total[t] = _clipped_outline_steps(clip[:, idx[t]], flags[t], planes, xform, faces,
                                              bool(s.caps[GL_LINE_SMOOTH]))
    restart = (resets & ~culled & ~clipped) | (~culled & ~clipped & (mode != GL_LINE)) \
        | clipped
    before = np.cumsum(total) - total
    starts = np.maximum.accumulate(np.where(restart, before, 0))
    _upload_counters(renderer, (before - starts).astype(np.float32))


def _fan_mode(a, b, c, faces):
    """The polygon mode Mesa's cull and unfilled stages draw a triangle of
    window positions a, b, c in (None: culled); as ff_pass_draws."""
    (front_mode, back_mode), front_ccw, cull = faces
    f32 = np.float32
    ex, ey = f32(a[0] - c[0]), f32(a[1] - c[1])
    fx, fy = f32(b[0] - c[0]), f32(b[1] - c[1])
    det = f32(f32(ex * fy) - f32(ey * fx))
    if det == 0:
        back = True
        mode = front_mode if not front_ccw else back_mode
    else:
        front = (not det >= 0) == front_ccw
        back = not front
        mode = front_mode if front else back_mode
    if cull is not None and (cull == GL_FRONT_AND_BACK or (cull == GL_BACK) == back):
        return None
    return mode


def _clipped_outline_steps(corners, edge_flags, planes, xform, faces, smooth):
    """What the outline of one triangle crossing the clip volume adds to
    the stipple counter: the clipper's polygon (unfilled_clip.glsl
    ff_clip_polygon, its arithmetic in float32), each flagged edge whose
    fan triangle is drawn in GL_LINE adding ceil(length)."""
    f32 = np.float32
    with np.errstate(all="ignore"):
        pos = [np.asarray(corners[:, i], np.float64).astype(f32) for i in range(3)]
        edge = [bool(e) for e in edge_flags]
        new = [False] * 3

        def dist(p, plane):
            x, y, z, w = p
            if plane < 6:
                return (w - x, x + w, w - y, y + w, z + w, w - z)[plane]
            a, b, c, d = (f32(v) for v in planes[plane - 6])
            return f32(f32(f32(f32(x * a) + f32(y * b)) + f32(z * c)) + f32(w * d))

        def outside(p):
            x, y, z, w = p
            m = [x > w, f32(0) > x + w, y > w, f32(0) > y + w, f32(0) > z + w, z > w]
            if planes:
                col = np.asarray(p, np.float64).reshape(4, 1)
                from .vertexdata import outside_user_planes
                m += [bool(outside_user_planes(col, (pl,))[0]) for pl in planes]
            return m

        masks = [outside(p) for p in pos]
        mask = [any(m[k] for m in masks) for k in range(len(masks[0]))]
        for plane, on in enumerate(mask):
            if not on:
                continue
            if len(pos) < 3:
                break
            out_pos, out_edge, out_new = [], [], []
            n = len(pos)
            dp_prev = dist(pos[0], plane)
            if not np.isfinite(dp_prev):
                return 0
            prev = 0
            for i in range(1, n + 1):
                cur = 0 if i == n else i
                dp = dist(pos[cur], plane)
                if not np.isfinite(dp):
                    return 0
                if dp_prev >= 0:
                    out_pos.append(pos[prev])
                    out_edge.append(edge[prev])
                    out_new.append(new[prev])
                    different = dp < 0
                else:
                    different = not dp < 0
                if different:
                    denom = f32(dp - dp_prev)
                    if dp < 0:
                        if -dp < dp_prev:
                            t, a, b = f32(dp / denom), cur, prev
                        else:
                            t, a, b = f32(-dp_prev / denom), prev, cur
                        flag = plane >= 6
                    else:
                        if -dp_prev < dp:
                            t, a, b = f32(-dp_prev / denom), prev, cur
                        else:
                            t, a, b = f32(dp / denom), cur, prev
                        flag = edge[prev]
                    out_pos.append((pos[a] + t * (pos[b] - pos[a])).astype(f32))
                    out_edge.append(flag)
                    out_new.append(True)
                prev, dp_prev = cur, dp
            pos, edge, new = out_pos, out_edge, out_new
        n = len(pos)
        if n < 3:
            return 0
        sx, tx, sy, ty = (f32(v) for v in xform)
        win = []
        for p, made in zip(pos, new):
            if made:
                oow = f32(f32(1) / p[3])
                win.append((f32(f32(f32(p[0] * oow) * sx) + tx),
                            f32(f32(f32(p[1] * oow) * sy) + ty)))
            else:
                from .vertexdata import window_positions
                wp = window_positions(np.asarray(p, np.float64).reshape(4, 1), xform)
                win.append((f32(wp[0][0]), f32(wp[1][0])))
        steps = 0
        for k in range(n):
            if not edge[k]:
                continue
            i = min(max(k + 1, 2), n - 1)
            if _fan_mode(win[i - 1], win[i], win[0], faces) != GL_LINE:
                continue
            a, b = win[k], win[(k + 1) % n]
            dx, dy = f32(b[0] - a[0]), f32(b[1] - a[1])
            length = f32(np.sqrt(f32(f32(dx * dx) + f32(dy * dy)))) if smooth \
                else max(abs(dx), abs(dy))
            if np.isfinite(length):
                steps += int(np.ceil(length))
        return steps



def prepare(renderer, cls, source, slots, indices, edges=None):
    """Before a draw: for a stippled line draw, the counter at each line's
    start, by the line's number in the draw, into the counters texture
    (read by the geometry stage through gl_PrimitiveIDIn).

    As draw_pipe_stipple.c counts: the counter restarts at every line of
    GL_LINES and at the first line of a strip or loop (DRAW_PIPE_RESET_
    STIPPLE), and grows by ceil(length) per line, the length max(|dx|,
    |dy|) of its window positions (euclidean for smooth lines), in float."""
    s = renderer.state
    if cls == TRIANGLE_CLASS and edges is not None and outline_stipple_on(s, renderer):
        return prepare_outlines(renderer, source, slots, indices, edges)
    if cls != LINE_CLASS or not line_stipple_on(s):
        return
    from . import vertexdata
    from .renderer import window_xform
    clip = source.clip_coordinates(slots)
    xform = struct.unpack("4f", window_xform(s.viewport, renderer.frame_height))
    i0, i1 = np.asarray(indices[0::2]), np.asarray(indices[1::2])
    drawn, (x0, y0), (x1, y1) = clipped_lines(clip, i0, i1, vertexdata.USER_PLANES, xform)
    f32 = np.float32
    with np.errstate(invalid="ignore", over="ignore"):
        dx, dy = x1 - x0, y1 - y0
        if s.caps[GL_LINE_SMOOTH]:
            length = np.sqrt(dx * dx + dy * dy)
        else:
            length = np.maximum(np.abs(dx), np.abs(dy))
        steps = np.where(np.isfinite(length) & drawn, np.ceil(length), 0).astype(np.int64)
    resets = []
    # (and at the lines of a strip or loop where vbo_exec starts a draw of
    # its own: a new attribute mid-strip, immediate.Batch.line_resets; fuzz
    # seed 95124)
    strip_resets = getattr(source, "line_resets", None)
    for k, (mode, _, count) in enumerate(source.segments):
        if mode == GL_LINES:
            resets += [True] * (count // 2)
        elif mode in (GL_LINE_STRIP, GL_LINE_LOOP) and count >= 2:
            lines = count - 1 + (mode == GL_LINE_LOOP)
            flags = [True] + [False] * (lines - 1)
            if strip_resets is not None and strip_resets[k]:
                for i in strip_resets[k]:
                    if i < lines:
                        flags[i] = True
            resets += flags
    # (a line the clipper drops takes its DRAW_PIPE_RESET_STIPPLE flag with it)
    resets = np.array(resets[:len(steps)], bool) & drawn
    total = np.cumsum(steps) - steps  # exclusive prefix sums...
    starts = np.maximum.accumulate(np.where(resets, total, 0))
    counters = (total - starts).astype(np.float32)  # ...restarted at each reset
    _upload_counters(renderer, counters)


def clipped_lines(clip, i0, i1, planes, xform):
    """The lines (i0[k], i1[k]) of clip-space vertices ``clip`` ((4, n)
    float32 values) as the draw module's clip stage hands them to its
    stipple stage (draw_pipe_clip.c clip_line, do_clip_line; mirrored by
    stipple_geometry.glsl ff_clip_line): (drawn, (x0, y0), (x1, y1)), the
    ends' window positions as float32 arrays.

    The clip mask of generate_clipmask (the volume's six planes, then the
    user ``planes``, clip-space); a line with an end outside is cut to
    factors t0 and t1 from the distances to each plane its ends' masks
    name (dot4, each step rounded), dropped where both ends are outside one
    plane, a distance is not finite, or t0 + t1 >= 1.  A moved end is
    LINTERP'd in clip space and mapped to the window by interp's C
    arithmetic (x * (1/w) * scale + translate, each step rounded); the
    others by the post-vertex-shader stage's (vertexdata.window_positions)."""
    from .vertexdata import outside_user_planes, window_positions
    f32 = np.float32
    c = np.asarray(clip).astype(f32)
    win = window_positions(clip, xform)
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        x, y, z, w = c
        volume = [(x > w), (f32(0) > x + w), (y > w), (f32(0) > y + w), (f32(0) > z + w),
                  (z > w)]
        outside = volume + [outside_user_planes(clip, (plane,)) for plane in planes]

        def dist(v, k):
            px, py, pz, pw = (c[j][v] for j in range(4))
            if k < 6:
                return (pw - px, px + pw, pw - py, py + pw, pz + pw, pw - pz)[k]
            a, b, cc, d = (f32(v_) for v_ in planes[k - 6])
            return ((px * a + py * b) + pz * cc) + pw * d

        m0 = np.zeros(len(i0), bool)
        m1 = np.zeros(len(i0), bool)
        drawn = np.ones(len(i0), bool)
        t0 = np.zeros(len(i0), f32)
        t1 = np.zeros(len(i0), f32)
        for k, out in enumerate(outside):
            o0, o1 = out[i0], out[i1]
            m0 |= o0
            m1 |= o1
            drawn &= ~(o0 & o1)
            act = o0 | o1
            if not act.any():
                continue
            dp0, dp1 = dist(i0, k), dist(i1, k)
            drawn &= ~(act & ~(np.isfinite(dp0) & np.isfinite(dp1)))
            ta = np.where(act & (dp1 < 0), dp1 / (dp1 - dp0), f32(0)).astype(f32)
            tb = np.where(act & (dp0 < 0), dp0 / (dp0 - dp1), f32(0)).astype(f32)
            t1 = np.maximum(t1, ta)
            t0 = np.maximum(t0, tb)
            drawn &= ~(act & (t0 + t1 >= f32(1)))
        ends = []
        sx, tx, sy, ty = (f32(v) for v in xform)
        for moved, t, a, b in ((m0, t0, i0, i1), (m1, t1, i1, i0)):
            ex, ey = win[0][a].astype(f32), win[1][a].astype(f32)
            if moved.any():
                ca, cb = c[:, a], c[:, b]
                p = ca + t * (cb - ca)
                oow = f32(1) / p[3]
                ex = np.where(moved, (p[0] * oow) * sx + tx, ex).astype(f32)
                ey = np.where(moved, (p[1] * oow) * sy + ty, ey).astype(f32)
            ends.append((ex, ey))
    return drawn, ends[0], ends[1]


class StippleCounters:
    """A renderer's texture of the line stipple's counters (renderer.
    stipple_counters), made on first use and grown as needed."""

    def __init__(self, mgl):
        self.mgl = mgl
        self.tex = None

    def upload(self, counters):
        """``counters`` into the texture, bound on COUNTER_UNIT."""
        width = 1024
        rows = max(1, -(-len(counters) // width))
        data = np.zeros(width * rows, np.float32)
        data[:len(counters)] = counters
        tex = self.tex
        if tex is None or tex.size[1] < rows:
            if tex is not None:
                tex.release()
            tex = self.mgl.texture((width, max(rows, 4)), 1, dtype="f4")
            tex.filter = (GL_NEAREST, GL_NEAREST)  # (texelFetch anyway)
            self.tex = tex
        tex.write(data.tobytes(), viewport=(0, 0, width, rows))
        tex.use(COUNTER_UNIT)


def _upload_counters(renderer, counters):
    renderer.stipple_counters.upload(counters)


program.register_feature(program.Feature("raster", key=_key, defines=_defines, upload=_upload,
                                         geometry=_geometry))
