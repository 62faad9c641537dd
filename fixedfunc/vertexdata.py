"""Vertex data: where a draw's vertices come from (vertex *sources*; the GLSL
source text is program.py's), and the table of vertex columns.

A source holds per-vertex columns (``a_position``, ``a_color``, ...) and the
primitive segments to draw from them, and knows how to put them in front of
a program.  Two kinds:

* :class:`StreamSource` - built for one draw (an immediate-mode batch, a
  glDrawArrays call) and uploaded into the renderer's streaming buffers.
* :class:`StaticSource` - built once (a display list's geometry) into its
  own GPU buffers, so drawing it again costs no per-vertex work at all.

Both decompose their segments with :func:`primitives.decompose` for the
provoking-vertex order in force at draw time, and de-index for the
unfilled-polygon pass, which needs per-corner edge flags.

How a smooth-shaded, filled quad is split follows llvmpipe, which draws a
vertex chunk either directly (lp_setup_vbuf.c) or, when the draw module's
clip test finds one of its vertices outside the clip volume, through its
draw pipeline (draw_pt_fetch_shade_pipeline_llvm.c: ``if (clipped) opt |=
PT_PIPELINE``), which decomposes as draw_decompose_tmp.h does:

* GL_QUADS: the pipeline splits provoking-last; the direct path does too
  for indexed draws (glDrawElements, display lists, which Mesa compiles into
  indexed draws) but as a fan for non-indexed ones (immediate mode,
  glDrawArrays).  So only non-indexed quads depend on the clip test.
* GL_QUAD_STRIP: the same triangles either way, in another order, which
  shows where a strip overlaps itself: the direct order for every kind of
  draw unless the chunk is clipped.

:func:`mesa_quad_splits` reproduces the decision; see it for the rule.
"""
import struct

import numpy as np

from . import matrix
from .constants import GL_QUAD_STRIP, GL_QUADS, GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP
from .primitives import decompose

# Every column a program may read, with its width, in packing order.  The
# static layout always holds the first four; materials only when present.
COLUMNS = (("a_position", 4), ("a_color", 4), ("a_normal", 3), ("a_texcoord", 4),
           ("a_slot", 1), ("a_edge", 1)) + tuple((f"a_mat{i}", 4) for i in range(10)) \
    + tuple((f"a_generic{i}", 4) for i in range(1, 16)) \
    + tuple((f"a_texcoord{i}", 4) for i in range(1, 8)) \
    + (("a_fogcoord", 1), ("a_secondary", 4))  # (generic arrays, texture units 1-7,
#                                                the fog coordinate, the secondary color)
WIDTH = dict(COLUMNS)
#: The columns the generated programs read (program.ATTRIBUTES): all but the
#: generic arrays, which only GLSL programs declare (glsl.py).
ATTRIBUTES = tuple(c for c in COLUMNS if not c[0].startswith("a_generic"))
#: Each texture unit's column: a_texcoord, a_texcoord1 ... a_texcoord7.
TEXCOORD_COLUMNS = ("a_texcoord",) + tuple(f"a_texcoord{u}" for u in range(1, 8))


# llvmpipe's draw module shades and clip-tests a draw a chunk at a time
# (draw_pt_vsplit.c, draw_split_tmp.h): a non-indexed draw 4096 vertices at a
# time (llvm_middle_end_prepare's max_vertices), an indexed one 1024 indices
# at a time (SEGMENT_SIZE); a quad strip's chunks overlap by two vertices.
LINEAR_CHUNK = 4096
INDEXED_CHUNK = 1024
_QUAD_MODES = frozenset((GL_QUADS, GL_QUAD_STRIP))


#: The ``provoking_last`` of a flat, filled draw on llvmpipe's direct path:
#: GL_QUADS split provoking-last (lp_setup_vbuf.c, with constant inputs),
#: quad strips as under smooth shading, (1, 2, 4) then (3, 1, 4), unless
#: the clip test sends the chunk down the pipeline: both orders end each
#: triangle with the provoking vertex, and which half of a quad is drawn
#: last shows where texture coordinates are interpolated over a strip that
#: overlaps itself.  Truthy: every other consumer takes it as True.
STRIPS_DIRECT = 2


def strips_direct_splits(segments, splits):
    """STRIPS_DIRECT's splits from mesa_quad_splits' (None: none clipped):
    a quad strip's as decided (the direct split where undecided), None for
    every other segment (provoking-last)."""
    out = []
    for i, segment in enumerate(segments):
        split = None
        if segment[0] == GL_QUAD_STRIP:
            split = False if splits is None or splits[i] is None else splits[i]
        out.append(split)
    return out


def has_quad_strips(segments):
    for segment in segments:
        if segment[0] == GL_QUAD_STRIP:
            return True
    return False


def needs_clip_test(segments, indexed):
    """Whether a smooth, filled draw of ``segments`` has quads whose split
    depends on the clip test."""
    for segment in segments:
        mode = segment[0]
        if mode == GL_QUAD_STRIP or (mode == GL_QUADS and not indexed):
            return True
    return False


def _mvp_transposed(modelview, projection):
    """(P M)^T as float64, from P M rounded to float32 (the u_mvp uniform).

    A flat column-major matrix read row-major is its transpose, and
    clip^T = v^T (P M)^T.  Cached by the matrices (read-only): a batch's
    clip tests ask for the same one several times, frame after frame."""
    key = _MVP_KEY(*modelview, *projection)  # (bytes: -0.0 and 0.0 differ)
    found = _MVP_CACHE.get(key)
    if found is None:
        if len(_MVP_CACHE) >= 64:
            _MVP_CACHE.clear()
        mvp = np.array(matrix.multiply(projection, modelview), np.float32)
        found = _MVP_CACHE[key] = mvp.astype(np.float64).reshape(4, 4)
        found.flags.writeable = False
    return found


_MVP_CACHE = {}
_MVP_KEY = struct.Struct("32d").pack


# The clip-space user clip planes of the draw being made (clip.prepare sets
# them): a vertex outside one also sends its chunk through the pipeline.
USER_PLANES = ()


def outside_user_planes(clip, planes):
    """Per vertex: outside one of ``planes`` by generate_clipmask's sum (a
    product, then fused multiply-adds; each step rounded to float32 here
    from its exact float64 value)."""
    f32 = np.float32
    out = np.zeros(clip.shape[1], bool)
    with np.errstate(over="ignore", invalid="ignore"):
        for a, b, c, d in planes:
            s = (a * clip[0]).astype(f32).astype(np.float64)
            for k, coef in ((1, b), (2, c), (3, d)):
                s = (coef * clip[k] + s).astype(f32).astype(np.float64)
            out |= ~(s >= 0.0)
    return out


def outside_clip_volume(positions, vertex_slots, modelviews, projections):
    """Per vertex: True where the clip-space position lies outside the clip
    volume, by the draw module's clip test (draw_llvm.c generate_clipmask:
    x > w or 0 > x + w, the same for y and z; no guard band), which is
    max(|x|, |y|, |z|) > w; or outside a user clip plane (USER_PLANES).

    ``modelviews``/``projections`` are the matrices of each slot (flat
    column-major lists) and ``vertex_slots`` each vertex's slot (None: all 0).
    """
    clip = clip_coordinates(positions, vertex_slots, modelviews, projections)
    outside = np.abs(clip[:3]).max(axis=0) > clip[3]
    if USER_PLANES:
        outside |= outside_user_planes(clip, USER_PLANES)
    return outside


def surely_inside(positions, modelviews, projections, ranges=None):
    """True when every vertex is inside the clip volume by
    :func:`outside_clip_volume`'s test, shown without transforming them:
    the exact clip coordinates of the corners of the positions' bounding box
    bound the vertices' (the transform is linear), and they are inside with
    a margin larger than the float32 rounding of any vertex's four products
    and three sums (at most ~5 ulps of the sum of the terms' magnitudes).
    False when that does not show it (say a draw near the volume's sides):
    the vertices must be tested one by one then.  With ``ranges``, (first,
    count) pairs in order, not overlapping: the answer for each range's
    vertices, a bool array (or False for all when no bound applies); the
    pairs may be an (n, 2) array."""
    if USER_PLANES or len(modelviews) != 1 or not len(positions):
        return False
    pos = np.ascontiguousarray(np.asarray(positions).T)  # (a reduction along rows of 4 is slow)
    if ranges is None:
        lo, hi = pos.min(axis=1)[None], pos.max(axis=1)[None]
    else:
        pairs = np.asarray(ranges, np.intp).reshape(-1, 2)
        bounds = np.empty(2 * len(pairs), np.intp)
        bounds[0::2] = pairs[:, 0]
        bounds[1::2] = pairs[:, 0] + np.maximum(pairs[:, 1], 1)
        if bounds[-1] >= pos.shape[1]:
            bounds = bounds[:-1]  # (the last range reduces to the end)
        at = np.minimum(bounds, pos.shape[1] - 1)
        lo = np.minimum.reduceat(pos, at, axis=1)[:, ::2].T  # (ranges, 4)
        hi = np.maximum.reduceat(pos, at, axis=1)[:, ::2].T
    lo, hi = lo.astype(np.float64), hi.astype(np.float64)
    m = _mvp_transposed(modelviews[0], projections[0])
    with np.errstate(over="ignore", invalid="ignore"):
        # A corner is inside when |c| + err_c < w - err_w for c = x, y, z:
        # w - c and w + c exceed err_c + err_w.  These six are linear, so
        # their least values over a box are at its corners: each one's
        # positive coefficients times lo, its negative ones times hi.  (A
        # NaN or an infinite bound makes a NaN or -inf: not inside.)
        w, c = m[:, 3:], m[:, :3]
        planes = np.concatenate((w - c, w + c), axis=1)  # (4, 6)
        least = lo @ np.maximum(planes, 0.0) + hi @ np.minimum(planes, 0.0)  # (ranges, 6)
        err = 1e-6 * (np.maximum(np.abs(lo), np.abs(hi)) @ np.abs(m))  # (ranges, 4)
        margin = err[:, :3] + err[:, 3:]
        inside = ((least[:, :3] > margin) & (least[:, 3:] > margin)).all(axis=1)
    return bool(inside[0]) if ranges is None else inside


def clip_coordinates(positions, vertex_slots, modelviews, projections):
    """(4, n) clip-space positions as the vertex stage computes them, from
    each slot's float32 MVP (the u_mvp uniform); arguments as for
    :func:`outside_clip_volume`.

    The values are float32's, held in float64, bit for bit those of the
    shader (tests/test_unfilled_facing.py reads them back by transform
    feedback): llvmpipe computes ``u_mvp * a_position`` as x times the first
    column, then adds y, z and w times the others in turn, each product and
    sum rounded to float32.
    """
    pos = np.asarray(positions, np.float32).astype(np.float64)
    if len(modelviews) == 1 or vertex_slots is None:
        m = _mvp_transposed(modelviews[0], projections[0])  # row c: column c of P M
        cols = [m[c][:, None] for c in range(4)]            # (4, 1) each
    else:
        mvp_t = np.array([_mvp_transposed(mv, pr) for mv, pr in zip(modelviews, projections)])
        slots = np.asarray(vertex_slots).reshape(-1).astype(np.intp)
        per_vertex = mvp_t[slots]                           # (n, 4, 4)
        cols = [per_vertex[:, c, :].T for c in range(4)]    # (4, n) each
    f32 = np.float32
    with np.errstate(over="ignore", invalid="ignore"):  # (inf and NaN as the shader has them)
        acc = (pos[:, 0] * cols[0]).astype(f32)
        for c in (1, 2, 3):
            acc = acc + (pos[:, c] * cols[c]).astype(f32)
    return acc.astype(np.float64)


def window_positions(clip, xform):
    """(2, n) window positions of clip-space vertices as Mesa's draw module
    computes them for shaded vertices (window_pars.glsl ff_window): x * (1/w),
    then a fused multiply-add with the viewport's scale and translation (the
    y-down ``xform`` of renderer.window_xform, as four floats)."""
    f32 = np.float32
    sx, tx, sy, ty = (float(v) for v in xform)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        inv_w = (1.0 / clip[3].astype(f32)).astype(f32)
        nx = (clip[0].astype(f32) * inv_w).astype(np.float64)
        ny = (clip[1].astype(f32) * inv_w).astype(np.float64)
        return np.array([(nx * sx + tx).astype(f32), (ny * sy + ty).astype(f32)])


def facing_runs(indices, clip, front_ccw, xform):
    """Maximal runs of consecutive triangles of one facing, in order, as
    (first index, index count, front, clipped) - for drawing front and back
    faces in different polygon modes in primitive order.

    The facing is decided as Mesa's draw pipeline decides it (and
    unfilled_geometry.glsl after it): for a triangle inside the clip volume,
    the sign of the float32 determinant of its corners' window positions
    (draw_pipe_cull.c, with e = v0 - v2, f = v1 - v2; clockwise when
    det >= 0, so a zero area counts as clockwise; y down, so a triangle
    counter-clockwise on screen has det < 0).  A triangle the clipper cuts
    takes the sign of the homogeneous determinant of its clip-space
    (x, y, w), which is the winding of the visible, clipped part even across
    w = 0; but Mesa faces each triangle the clipper makes of it on its own,
    which for a nearly degenerate one can come out either way, so runs of
    clipped triangles are runs of their own (``clipped``), which the
    renderer draws in both passes (the geometry stage faces each clipped
    triangle as Mesa does).
    """
    tri = np.asarray(indices, np.intp).reshape(-1, 3)
    x, y, w = clip[0][tri], clip[1][tri], clip[3][tri]  # (t, 3) each
    f32 = np.float32
    with np.errstate(invalid="ignore", over="ignore"):
        det = (x[:, 0] * (y[:, 1] * w[:, 2] - w[:, 1] * y[:, 2])
               - y[:, 0] * (x[:, 1] * w[:, 2] - w[:, 1] * x[:, 2])
               + w[:, 0] * (x[:, 1] * y[:, 2] - y[:, 1] * x[:, 2]))
        ccw = det > 0
        inside = (np.abs(clip[:3]).max(axis=0) <= clip[3])[tri].all(axis=1)
        if inside.any():
            win = window_positions(clip, xform)
            wx, wy = win[0][tri[inside]], win[1][tri[inside]]
            ex, ey = (wx[:, 0] - wx[:, 2]).astype(f32), (wy[:, 0] - wy[:, 2]).astype(f32)
            fx, fy = (wx[:, 1] - wx[:, 2]).astype(f32), (wy[:, 1] - wy[:, 2]).astype(f32)
            wdet = (ex * fy).astype(f32) - (ey * fx).astype(f32)
            ccw[inside] = ~(wdet >= 0)
    front = ccw == bool(front_ccw)
    kind = front + 2 * ~inside
    starts = np.concatenate(([0], np.flatnonzero(kind[1:] != kind[:-1]) + 1))
    ends = np.append(starts[1:], len(front))
    return [(3 * int(a), 3 * int(b - a), bool(front[a]), not bool(inside[a]))
            for a, b in zip(starts, ends)]


def mesa_quad_splits(segments, segment_slots, outside, indexed=False, table=None, draws=None):
    """How Mesa splits the quads of a smooth, filled batch.

    Per segment: None (not quads, or indexed GL_QUADS: decompose as usual),
    True (the pipeline's split), False (the direct path's) or, for a segment
    spanning several chunks, a bool per quad.  The rule, as Mesa 22.3 does it:

    * Mesa's draws: each glDrawArrays/glDrawElements is one, and so is each
      glBegin/glEnd pair, except that consecutive GL_QUADS pairs merge into
      one draw when contiguous and the earlier holds a multiple of 4 vertices
      (vbo_merge_draws).  A matrix change flushes, so segments of different
      matrix slots never merge, and so does whatever drew vbo_exec's
      vertices between two pairs (``draws``, per segment: Assembler.
      segment_draw; an attribute new to its format, say).  A display list's
      glBegin/glEnd pairs are draws of their own.
    * A draw's complete primitives (draw_pt_trim_count) are cut into chunks
      from its first vertex: LINEAR_CHUNK vertices, or INDEXED_CHUNK indices,
      a quad strip's chunks overlapping the previous by two vertices.
    * A chunk with any vertex outside the clip volume (``outside``, per
      vertex of the batch) goes through the pipeline; one wholly inside is
      drawn directly.
    """
    chunk = INDEXED_CHUNK if indexed else LINEAR_CHUNK
    if table is None:  # (``table``: ``segments`` as an (n, 3) integer array, if at hand)
        table = np.array(segments, np.int64).reshape(-1, 3)
    if segments and (indexed or not (table[:, 0] == GL_QUADS).any()):
        # No GL_QUADS to merge: each quad strip is a draw of its own; when
        # each fits one chunk, its split is whether it has a vertex outside.
        strip = table[:, 0] == GL_QUAD_STRIP
        count = table[:, 2]
        n = np.where(count >= 4, count - count % 2, 0)
        if not (n[strip] > chunk).any():
            first = table[:, 1]
            hits = np.flatnonzero(outside)  # (an outside vertex in [first, first + n))
            flags = (np.searchsorted(hits, first + n) > np.searchsorted(hits, first)).tolist()
            return [flag if s else None for flag, s in zip(flags, strip.tolist())]
    cumulative = np.concatenate(([0], np.cumsum(outside, dtype=np.int64)))
    return _merged_quad_splits(segments, segment_slots, cumulative, chunk, indexed, draws)


def _merged_quad_splits(segments, segment_slots, cumulative, chunk, indexed, draws=None):
    """mesa_quad_splits' general case: GL_QUADS draws merged, long draws cut
    into chunks (``cumulative``: the count of outside vertices before each)."""
    splits = [None] * len(segments)
    runs = []
    run = None
    last_count = 0
    for i, (mode, first, count) in enumerate(segments):
        if mode not in _QUAD_MODES or (indexed and mode == GL_QUADS):
            run = None
            continue
        slot = segment_slots[i] if segment_slots is not None else 0
        if (run is not None and not indexed and mode == GL_QUADS and run[0] == GL_QUADS
                and run[4] == slot and run[1] + run[2] == first and last_count % 4 == 0
                and (draws is None or draws[i] == draws[i - 1])):
            run[2] += count
            run[3].append(i)
        else:
            run = [mode, first, count, [i], slot]
            runs.append(run)
        last_count = count
    for mode, start, total, members, _ in runs:
        if mode == GL_QUADS:
            n = total - total % 4
        else:
            n = total - total % 2 if total >= 4 else 0
        if n <= chunk:
            flag = bool(cumulative[start + n] > cumulative[start])
            for i in members:
                splits[i] = flag
            continue
        step = chunk if mode == GL_QUADS else chunk - 2
        for i in members:
            _, first, count = segments[i]
            if mode == GL_QUADS:
                quads = first + 4 * np.arange(count // 4)
            else:
                quads = first + 2 * np.arange(max((count - count % 2 - 2) // 2, 0))
            begin = start + (quads - start) // step * step
            end = np.minimum(begin + chunk, start + n)
            flags = cumulative[end] > cumulative[begin]
            splits[i] = bool(flags[0]) if len(flags) and (flags == flags[0]).all() else flags
    return splits


def _mixed_split(mode, count, per_quad):
    """Decompose a quad segment whose quads split differently, quad by quad."""
    fan, fan_edges = decompose(mode, count, False)
    last, last_edges = decompose(mode, count, True)
    pick = np.repeat(per_quad, 6)
    return np.where(pick, last, fan), np.where(pick, last_edges, fan_edges)


def decompose_segments(segments, provoking_last, quad_splits=None, indexed=False):
    """(indices, edge flags or None) for a list of (mode, first, count).

    ``indexed``: the draw is indexed in Mesa, so its GL_QUADS split
    provoking-last whatever ``provoking_last`` says.  ``quad_splits`` (from
    :func:`mesa_quad_splits`), when given, overrides both for the segments it
    decides.

    The result is cached by the segments and splits (read-only arrays): an
    application draws the same strips frame after frame, and the index list
    of a batch is then a fixed pattern.
    """
    if quad_splits is None or not any(isinstance(s, np.ndarray) for s in quad_splits):
        key = (tuple(segments), bool(provoking_last), bool(indexed),
               None if quad_splits is None else tuple(quad_splits))
        try:
            found = _DECOMPOSED.get(key)
        except TypeError:  # (segments given as lists)
            return _decompose_segments(segments, provoking_last, quad_splits, indexed)
        if found is None:
            found = _decompose_segments(segments, provoking_last, quad_splits, indexed)
            if found[0] is not None and len(found[0]) <= _DECOMPOSED_LARGEST:
                if len(_DECOMPOSED) >= _DECOMPOSED_MAX:
                    _DECOMPOSED.clear()
                for array in found:
                    if array is not None:
                        array.flags.writeable = False
                _DECOMPOSED[key] = found
        return found
    return _decompose_segments(segments, provoking_last, quad_splits, indexed)


_DECOMPOSED = {}  # decompose_segments' cache
_DECOMPOSED_MAX = 16
_DECOMPOSED_LARGEST = 1 << 18  # indices (larger lists are a static source's, kept there)


def _decompose_segments(segments, provoking_last, quad_splits, indexed):
    parts, edge_parts = [], []
    for i, (mode, first, count) in enumerate(segments):
        split = quad_splits[i] if quad_splits is not None else None
        if split is None:
            idx, edges = decompose(mode, count,
                                   provoking_last or (indexed and mode == GL_QUADS))
        elif split is True or split is False:
            idx, edges = decompose(mode, count, split)
        else:
            idx, edges = _mixed_split(mode, count, split)
        if not len(idx):
            continue
        parts.append(idx + np.uint32(first) if first else idx)
        if edges is not None:
            edge_parts.append(edges)
    if not parts:
        return None, None
    indices = np.concatenate(parts) if len(parts) > 1 else parts[0]
    edges = None
    if edge_parts:
        edges = np.concatenate(edge_parts) if len(edge_parts) > 1 else edge_parts[0]
    return indices, edges


def interleave(columns, layout, n, scratch=False):
    """One float32 array holding ``columns`` side by side, in ``layout``.

    ``scratch``: the array may be a module-owned buffer reused by the next
    such call (for data uploaded at once): a batch's upload then writes
    memory already mapped instead of pages fresh from the system."""
    stride = sum(w for _, w in layout)
    size = n * stride
    if scratch and size <= _SCRATCH_LARGEST:
        if _SCRATCH[0].size < size:
            _SCRATCH[0] = np.empty(max(size, 2 * _SCRATCH[0].size), np.float32)
        data = _SCRATCH[0][:size].reshape(n, stride)
    else:
        data = np.empty((n, stride), np.float32)
    col = 0
    for name, width in layout:
        values = columns[name]
        item = _ROW_ITEMS.get(width)
        if item is not None and isinstance(values, np.ndarray) and values.dtype == np.float32 \
                and values.ndim == 2 and values.shape[1] == width and values.strides[1] == 4:
            # A row of the column as one item: a copy loop over rows, not
            # one of ``width`` floats per row (the bytes are the same).
            data[:, col:col + width].view(item)[:, 0] = values.view(item)[:, 0]
        else:
            data[:, col:col + width] = values
        col += width
    return data


_ROW_ITEMS = {w: np.dtype((np.void, 4 * w)) for w in range(2, 5)}


_SCRATCH = [np.empty(0, np.float32)]  # interleave's reused buffer
_SCRATCH_LARGEST = 1 << 22  # floats (a larger batch gets an array of its own)


class StreamSource:
    """Columns for one draw, uploaded into the renderer's streaming buffers.

    Columns left out (say a_color when no color array is enabled) are not
    vertex arrays at all: the renderer gives the program the current value.
    """

    # Whether the draw's primary color is the current color: Mesa reads it as
    # a constant then, not interpolated (program.make_key's color_current).
    color_current = False
    # Whether the colors come from an enabled color array: then color
    # material tracks them whatever glPopAttrib restored (statekey.lighting_key).
    array_colors = False
    # Columns that, when one value throughout (a broadcast array), bind()
    # leaves to the renderer's current values (Renderer._constants reads the
    # same value from the stream): an immediate batch's seeded attributes.
    constant_columns = ()

    def __init__(self, columns, segments, vertex_material_mask=0, quads_split_last=False,
                 edge_flags=None, segment_slots=None):
        self.columns = columns
        self.edge_flags = edge_flags  # per vertex, from glEdgeFlag (None: all boundary)
        self.segments = segments
        self.segment_slots = segment_slots  # each segment's matrix slot (None: all 0)
        self.segment_draws = None  # each segment's vbo_exec draw (None: no flush between)
        self.vertex_material_mask = vertex_material_mask
        self.present = frozenset(columns)
        # Indexed in Mesa (glDrawElements): GL_QUADS always split
        # provoking-last (see the module docstring).
        self.quads_split_last = quads_split_last
        self._decomposed = {}
        # ``segments`` as an (n, 3) intp array, when the maker has it at hand
        # (an immediate batch's: Assembler.build), else made when needed.
        self.segment_table = None

    def _segment_table(self):
        table = self.segment_table
        if table is None:
            table = self.segment_table = np.array(self.segments, np.intp).reshape(-1, 3)
        return table

    def indices(self, provoking_last, slots=None):
        """(indices, edges) for the split in force; ``slots`` holds the
        (modelviews, projections) of the matrix slots the draw uses, for the
        clip test that decides a smooth quad's split."""
        if provoking_last == STRIPS_DIRECT and not has_quad_strips(self.segments):
            provoking_last = True
        if provoking_last not in self._decomposed:
            indexed = self.quads_split_last
            splits = None
            if provoking_last is not True and slots is not None \
                    and needs_clip_test(self.segments, indexed):
                outside = self._outside(slots)
                if outside is not None and outside.any():
                    splits = mesa_quad_splits(self.segments, self.segment_slots, outside,
                                              indexed, self._segment_table(),
                                              self.segment_draws)
            if provoking_last == STRIPS_DIRECT:
                splits = strips_direct_splits(self.segments, splits)
            self._decomposed[provoking_last] = decompose_segments(
                self.segments, bool(provoking_last), splits, indexed)
        return self._decomposed[provoking_last]

    def _outside(self, slots):
        """outside_clip_volume for the segments' vertices (others False), or
        None when all are inside: only the segments whose bounding box does
        not show it inside (surely_inside) are tested vertex by vertex."""
        positions = self.columns["a_position"]
        ranges = self._segment_table()[:, 1:]
        sure = surely_inside(positions, *slots, ranges)
        if sure is False:
            return outside_clip_volume(positions, self.columns.get("a_slot"), *slots)
        if sure.all():
            return None
        outside = np.zeros(len(positions), bool)
        unsure = ranges[~sure]
        # (their vertices tested in one call: the test is vertex by vertex)
        at = np.concatenate([np.arange(first, first + count, dtype=np.intp)
                             for first, count in unsure.tolist()] or [np.empty(0, np.intp)])
        if len(at):
            outside[at] = outside_clip_volume(positions[at], None, *slots)
        return outside

    def clip_coordinates(self, slots):
        """(4, n) clip-space positions of the vertices under ``slots``."""
        return clip_coordinates(self.columns["a_position"], self.columns.get("a_slot"), *slots)

    def bind(self, renderer, program, provoking_last, unfilled):
        """A vertex array for ``program``, the vertex count to draw and the
        columns it holds.

        For the unfilled pass the columns are de-indexed and carry per-corner
        edge flags, in a buffer of their own (so that a draw's filled and
        unfilled passes can take turns without uploading again); otherwise
        the index list is used.
        """
        indices, edges = self.indices(provoking_last)
        columns = self.columns
        if self.constant_columns:
            columns = {name: col for name, col in columns.items()
                       if name not in self.constant_columns or col.strides[0] != 0}
        if unfilled:
            columns = {name: np.asarray(col)[indices] for name, col in columns.items()}
            flags = edges.astype(np.float32)
            if self.edge_flags is not None:
                # An edge is drawn when the polygon has it and the vertex it
                # starts at was flagged (GL 2.1 section 2.6.2).
                flags *= self.edge_flags[indices]
            columns["a_edge"] = flags.reshape(-1, 1)
        layout = [(n, w) for n, w in program.attributes if n in columns]
        n = len(columns["a_position"])
        rows = None if unfilled else _shared_rows(columns, layout, n)
        if rows is not None:
            data, layout = rows
        else:
            data = interleave(columns, layout, n, scratch=True)
        vbo = renderer.unfilled_vbo if unfilled else renderer.vbo
        renderer.stream_upload(vbo, data)
        key = (tuple(layout), not unfilled)
        vao = program.vaos.get(key)
        if vao is None:
            vao = renderer.make_vao(program, vbo, layout, None if unfilled else renderer.ibo)
            program.vaos[key] = vao
        if unfilled:
            return vao, n, columns.keys()
        renderer.upload_indices(indices)
        return vao, len(indices), columns.keys()


def _root(array):
    while isinstance(array.base, np.ndarray):
        array = array.base
    return array


def _shared_rows(columns, layout, n):
    """(bytes to upload, layout with padding) when every column of
    ``layout`` is a strided view of one float32 array with one row stride
    (an immediate batch's records in one repeating pattern: build's
    views): its rows are already interleaved, so they are uploaded as they
    are, no copy made first.  None otherwise."""
    if n < 2 or not layout:
        return None
    cols = [columns[name] for name, _ in layout]
    first = cols[0]
    if not isinstance(first, np.ndarray) or first.dtype != np.float32 or first.ndim != 2:
        return None
    stride = first.strides[0]
    root = _root(first)
    if not root.flags.c_contiguous or root.dtype != np.float32 or stride <= 0 or stride % 4:
        return None
    # (the addresses by .ctypes.data: ~15% cheaper than __array_interface__,
    # whose reads make numpy 2.4 replace a ~940 KB block every few tens of
    # thousands of them, RSS moving by a megabyte where it lands)
    base = root.ctypes.data
    placed = []
    for (name, width), col in zip(layout, cols):
        if not isinstance(col, np.ndarray) or col.dtype != np.float32 or col.ndim != 2 \
                or col.shape != (n, width) or col.strides != (stride, 4) or _root(col) is not root:
            return None
        placed.append((col.ctypes.data - base, name, width))
    placed.sort()
    origin = placed[0][0]
    used = placed[-1][0] + 4 * placed[-1][2] - origin  # (bytes of a row the columns span)
    size = (n - 1) * stride + used  # (the last row ends with its last column)
    if used > stride or origin + size > root.nbytes:
        return None
    padded, at = [], origin
    for offset, name, width in placed:
        if offset < at:
            return None  # (overlapping columns)
        if offset > at:
            padded.append(("", (offset - at) // 4))
        padded.append((name, width))
        at = offset + 4 * width
    if origin + stride > at:
        padded.append(("", (origin + stride - at) // 4))
    return memoryview(root).cast("B")[origin:origin + size], padded


def _native_indices(segments):
    """(core mode, indices) drawing ``segments`` natively: triangle strips
    joined as Mesa joins a list's strips, or one triangle fan; None for
    anything else."""
    drawn = [(mode, first, count) for mode, first, count in segments if count >= 3]
    if not drawn:
        return None
    modes = {mode for mode, _, _ in drawn}
    if modes == {GL_TRIANGLE_FAN} and len(drawn) == 1:
        _, first, count = drawn[0]
        return GL_TRIANGLE_FAN, np.arange(first, first + count, dtype=np.uint32)
    if modes != {GL_TRIANGLE_STRIP}:
        return None
    return GL_TRIANGLE_STRIP, _joined_strips(drawn)


def _joined_strips(strips):
    """The indices of triangle strips ((mode, first, count) each) as one
    strip, joined as vbo_save joins a list's strips: the last index again,
    the next strip's first (twice after an odd count of triangles, to keep
    the winding)."""
    parts = []
    length = 0
    for _, first, count in strips:
        if parts:
            join = [parts[-1][-1], first] + ([first] if (length - 2) % 2 else [])
            parts.append(np.array(join, np.uint32))
            length += len(join)
        parts.append(np.arange(first, first + count, dtype=np.uint32))
        length += count
    return np.concatenate(parts)


# llvmpipe's draw module shades an indexed draw's vertices once each, in one
# run over its index range (draw_pt_vsplit_tmp.h, vsplit_primitive: the
# middle end's run_linear_elts), when the draw names that range
# (glDrawRangeElements: st/mesa's index_bounds_valid; without it draw_vbo
# takes 0 to ~0), its indices are GL_UNSIGNED_SHORT from 0 (the base vertex
# adds the rest), there are at most max_vertices of them (4096,
# llvm_middle_end_prepare), the range holds no more vertices than that,
# the draw ends before the index buffer does (end < eltMax) and no attribute
# is per instance.  Any other indexed draw shades each miss of a 256-entry
# cache cleared every 1024 indices (vsplit_segment_cache): a vertex two
# neighbouring strips share comes back ~2 strips' length later and is
# shaded again.
RANGE_LIMIT = 4096


def ranged_strips(strips, rows):
    """A strips-only geometry as draws that llvmpipe shades vertex by vertex
    (RANGE_LIMIT): (rows, indices, draws) or None where a strip alone is
    longer than a draw may be.  ``strips``: (mode, first, count) each, all
    GL_TRIANGLE_STRIP with 3 vertices or more; ``rows``: (n, stride)
    float32, a vertex a row.

    Consecutive strips go into one draw as long as their joined indices
    (_joined_strips, the parity counted from the draw's first strip, which
    begins an even triangle as each strip does) fit; a draw keeps each of
    its distinct vertices once (identical bytes, as vbo_save's add_vertex:
    -0.0 and 0.0 apart), numbered in the order of first use, its indices
    uint16 from its base vertex.  The same triangles in the same order, of
    vertices with the same inputs: the pixels of the joined strip drawn at
    once (no shader reads gl_VertexID).  ``draws``: (lowest index, highest
    index, count, byte offset of its first index, base vertex) each; the
    index list ends with two spare indices (end < eltMax)."""
    groups, group, length = [], [], 0
    for strip in strips:
        count = strip[2]
        if count > RANGE_LIMIT:
            return None
        extra = count + (3 if group else 0)  # (a join takes 2 or 3 indices)
        if group and length + extra > RANGE_LIMIT:
            groups.append(group)
            group, length = [], 0
            extra = count
        group.append(strip)
        length += extra
    groups.append(group)
    out_rows, out_indices, draws = [], [], []
    base = at = 0
    void = np.dtype((np.void, rows.shape[1] * rows.itemsize))
    for group in groups:
        joined = _joined_strips(group)
        keys = np.ascontiguousarray(rows[joined]).view(void).ravel()
        _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
        order = np.argsort(first, kind="stable")  # (the order of first use)
        rank = np.empty(len(first), np.uint16)
        rank[order] = np.arange(len(first), dtype=np.uint16)
        out_rows.append(rows[joined[first[order]]])
        out_indices.append(rank[inverse.ravel()])
        draws.append((0, len(first) - 1, len(joined), 2 * at, base))
        base += len(first)
        at += len(joined)
    out_indices.append(np.zeros(2, np.uint16))
    return np.concatenate(out_rows), np.concatenate(out_indices), tuple(draws)


class StaticSource:
    """Geometry kept on the GPU: vertex data and index lists made once.

    Drawing it again uploads nothing.  Columns the geometry never set (a
    display list that draws with whatever color is current) are left out,
    and the renderer supplies the current value when it draws.

    Display lists are indexed draws in Mesa, so their GL_QUADS always split
    provoking-last; their smooth quad strips split the direct way unless a
    chunk crosses the clip volume, which depends on the matrices of each call.
    For that test the bounding box of each quad strip is kept: when its
    corners are inside the clip volume, so is the strip (the volume is
    convex), and only strips whose box is not are tested vertex by vertex.
    """

    # Whether the draw's primary color is the current color: Mesa reads it as
    # a constant then, not interpolated (program.make_key's color_current).
    color_current = False

    MAX_PATTERNS = 8  # index lists kept for clipped quad strip patterns

    def __init__(self, mgl, columns, segments, vertex_material_mask=0, quads_split_last=True):
        self.mgl = mgl
        self.quads_split_last = quads_split_last
        self.segments = segments
        self.vertex_material_mask = vertex_material_mask
        self.present = frozenset(columns)
        self.layout = [(name, w) for name, w in COLUMNS if name in columns]
        self.n = len(columns["a_position"])
        self.vbo = mgl.buffer(interleave(columns, self.layout, self.n).tobytes())
        self._columns = columns  # for the unfilled pass, made on first use
        self._indices = {}  # split key -> (indices, edges, index buffer)
        self._unfilled = {}  # provoking_last -> (vertex buffer, layout, count)
        self._vaos = {}
        self._key = None  # the split key of the last indices() call, for bind()
        self._strips = [i for i, (mode, _, count) in enumerate(segments)
                        if mode == GL_QUAD_STRIP and count >= 4]
        self._corners = None
        self._split_for = None  # (modelview, projection, splits) of the last call
        # A compiled glDrawArrays/glDrawElements has no edge flags of its own:
        # every vertex takes the edge flag current when the list runs.
        self.edge_flag = 1.0
        # ... unless it was compiled with the edge flag array on: then each
        # vertex has the flag the array gave it, (n,) float32.
        self.vertex_edge_flags = None
        self._native = None  # (mode, indices) for bind_native, False: not drawable so
        self._native_ibo = None
        self._ranged = None  # (vbo, ibo, draws) for bind_ranged, False: not drawable so
        if self._strips:
            pos = np.asarray(columns["a_position"], np.float64)
            lo = np.array([pos[f:f + c].min(axis=0) for _, f, c in
                           (segments[i] for i in self._strips)])
            hi = np.array([pos[f:f + c].max(axis=0) for _, f, c in
                           (segments[i] for i in self._strips)])
            pick = ((np.arange(16)[:, None] >> np.arange(4)) & 1).astype(bool)  # (16, 4)
            self._corners = np.where(pick[None], hi[:, None, :], lo[:, None, :]).reshape(-1, 4)

    @property
    def edge_flag_culls(self):
        """A false current edge flag culls the faces drawn unfilled whole, as
        for an immediate-mode batch (Renderer.draw): Mesa's list holds no
        edge flag of its own (vbo_save_draw.c: the node's enabled attribs
        decide _PerVertexEdgeFlagsEnabled), so st's edgeflag_culls_prims
        applies, the clipper's edges along a user plane going too (fuzz seed
        91060).  Not with the edge flag array compiled in."""
        return self.edge_flag == 0.0 and self.vertex_edge_flags is None

    def _strip_splits(self, slots):
        """mesa_quad_splits for this call's matrices, or None when no quad
        strip crosses the clip volume.  Lists are called with the same
        matrices frame after frame: the last answer is kept."""
        modelviews, projections = slots
        if self._split_for is not None and self._split_for[0] == modelviews[0] \
                and self._split_for[1] == projections[0] and self._split_for[3] == USER_PLANES:
            return self._split_for[2]
        splits = self._find_strip_splits(modelviews, projections)
        self._split_for = (list(modelviews[0]), list(projections[0]), splits, USER_PLANES)
        return splits

    def _find_strip_splits(self, modelviews, projections):
        corners_out = outside_clip_volume(self._corners, None, modelviews[:1], projections[:1])
        crossing = corners_out.reshape(-1, 16).any(axis=1)
        if not crossing.any():
            return None
        outside = np.zeros(self.n, bool)
        positions = self._columns["a_position"]
        for k in np.flatnonzero(crossing):
            _, first, count = self.segments[self._strips[k]]
            outside[first:first + count] = outside_clip_volume(
                positions[first:first + count], None, modelviews[:1], projections[:1])
        if not outside.any():
            return None
        return mesa_quad_splits(self.segments, None, outside, indexed=True)

    def indices(self, provoking_last, slots=None):
        if provoking_last == STRIPS_DIRECT and not self._strips:
            provoking_last = True
        key = provoking_last
        splits = None
        if provoking_last is not True and self._strips:
            if slots is not None:
                splits = self._strip_splits(slots)
            if provoking_last == STRIPS_DIRECT:
                splits = strips_direct_splits(self.segments, splits)
            if splits is not None:
                key = tuple(None if v is None else v if isinstance(v, bool) else v.tobytes()
                            for v in splits)
                if provoking_last == STRIPS_DIRECT:
                    key = (STRIPS_DIRECT,) + key
        entry = self._indices.get(key)
        if entry is None:
            if not isinstance(key, bool) and len(self._indices) >= self.MAX_PATTERNS + 2:
                self._forget_patterns()
            indices, edges = decompose_segments(self.segments, bool(provoking_last), splits,
                                                self.quads_split_last)
            ibo = self.mgl.buffer(indices.tobytes()) if indices is not None else None
            entry = self._indices[key] = (indices, edges, ibo)
        self._key = key
        return entry[0], entry[1]

    def clip_coordinates(self, slots):
        """(4, n) clip-space positions of the vertices under ``slots``."""
        return clip_coordinates(self._columns["a_position"], None, slots[0][:1], slots[1][:1])

    def _forget_patterns(self):
        for key in [k for k in self._indices if not isinstance(k, bool)]:
            ibo = self._indices.pop(key)[2]
            if ibo is not None:
                ibo.release()
            for vao_key in [v for v in self._vaos if v[1] == key]:
                self._vaos.pop(vao_key).release()

    def bind(self, renderer, program, provoking_last, unfilled):
        split_key = self._key if self._key in self._indices else provoking_last
        indices, edges, ibo = self._indices[split_key]
        key = (program.key, split_key, unfilled and self.edge_flag)
        if not unfilled:
            vao = self._vaos.get(key)
            if vao is None:
                vao = self._vaos[key] = renderer.make_vao(program, self.vbo, self.layout, ibo)
            return vao, len(indices), self.present
        unfilled_key = (provoking_last, split_key, self.edge_flag)
        entry = self._unfilled.get(unfilled_key)
        if entry is None:
            columns = {name: np.asarray(col)[indices] for name, col in self._columns.items()}
            flags = np.float32(self.edge_flag) if self.vertex_edge_flags is None \
                else self.vertex_edge_flags[indices]
            columns["a_edge"] = (edges.astype(np.float32) * flags).reshape(-1, 1)
            layout = [(n, w) for n, w in COLUMNS if n in columns]
            vbo = self.mgl.buffer(interleave(columns, layout, len(indices)).tobytes())
            entry = self._unfilled[unfilled_key] = (vbo, layout, len(indices))
        vbo, layout, count = entry
        vao = self._vaos.get(key)
        if vao is None:
            vao = self._vaos[key] = renderer.make_vao(program, vbo, layout, None)
        return vao, count, self.present | {"a_edge"}

    def bind_instanced(self, renderer, program, provoking_last, instance_layout):
        """bind() for an instanced draw (renderer.draw_list): the instance
        columns ``instance_layout`` come from the renderer's instance buffer."""
        split_key = self._key if self._key in self._indices else provoking_last
        indices, _, ibo = self._indices[split_key]
        key = (program.key, split_key, instance_layout)
        vao = self._vaos.get(key)
        if vao is None:
            vao = self._vaos[key] = renderer.make_vao(
                program, self.vbo, self.layout, ibo, (renderer.instance_vbo, instance_layout))
        return vao, len(indices), self.present

    def bind_native(self, renderer, program, instance_layout=None):
        """(vertex array, index count, columns, mode) drawing the geometry as
        native triangle strips or a fan, or None when it has other modes.

        Mesa keeps a display list's strips and fans (llvmpipe draws every
        mode) and draws its consecutive strips as one, joined by degenerate
        triangles, each strip starting at an even triangle so its triangles
        keep their order and winding (vbo_save_api.c compile_vertex_list);
        llvmpipe sets up a strip's or fan's triangles as
        primitives.decompose orders them, so drawing them natively gives the
        pixels of the decomposed index list with a third of its indices.
        For filled passes without a geometry stage only (the renderer's
        _draw): the unfilled pass needs per-triangle edge flags.
        ``instance_layout``: as for bind_instanced."""
        native = self._native
        if native is None:
            native = self._native = _native_indices(self.segments) or False
        if native is False:
            return None
        mode, indices = native
        key = (program.key, "native", instance_layout)
        vao = self._vaos.get(key)
        if vao is None:
            if self._native_ibo is None:
                self._native_ibo = self.mgl.buffer(indices.tobytes())
            instances = None if instance_layout is None else (renderer.instance_vbo,
                                                              instance_layout)
            vao = self._vaos[key] = renderer.make_vao(program, self.vbo, self.layout,
                                                      self._native_ibo, instances)
        return vao, len(indices), self.present, mode

    def bind_ranged(self, renderer, program, instance_layout=None):
        """(vertex array, draws, columns) drawing a strips-only geometry as
        ranged draws (ranged_strips: each vertex shaded once a draw, where the
        joined strip of bind_native shades most twice), or None for other
        geometry.  For what bind_native draws, one instance at a time: the
        renderer's _draw (an instance attribute would put llvmpipe back on
        its cached path: the same pixels, no gain)."""
        ranged = self._ranged
        if ranged is None:
            ranged = False
            if self.bind_native(renderer, program, instance_layout) is not None \
                    and self._native[0] == GL_TRIANGLE_STRIP:
                strips = [seg for seg in self.segments if seg[2] >= 3]
                made = ranged_strips(strips, interleave(self._columns, self.layout, self.n))
                if made is not None:
                    rows, indices, draws = made
                    ranged = (self.mgl.buffer(rows.tobytes()),
                              self.mgl.buffer(indices.tobytes()), draws)
            self._ranged = ranged
        if ranged is False:
            return None
        vbo, ibo, draws = ranged
        key = (program.key, "ranged", instance_layout)
        vao = self._vaos.get(key)
        if vao is None:
            instances = None if instance_layout is None else (renderer.instance_vbo,
                                                              instance_layout)
            vao = self._vaos[key] = renderer.make_vao(program, vbo, self.layout, ibo,
                                                      instances, index_size=2)
        return vao, draws, self.present

    def release(self):
        for vao in self._vaos.values():
            vao.release()
        if self._native_ibo is not None:
            self._native_ibo.release()
            self._native_ibo = None
        if self._ranged:
            self._ranged[0].release()
            self._ranged[1].release()
        self._ranged = None
        for _, _, ibo in self._indices.values():
            if ibo is not None:
                ibo.release()
        for vbo, _, _ in self._unfilled.values():
            vbo.release()
        self.vbo.release()
        self._vaos.clear()
