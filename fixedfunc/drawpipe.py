"""The draw module's pipeline on the CPU, for GL_SELECT and GL_FEEDBACK.

In those modes Mesa 22.3's state tracker (st_cb_feedback.c) draws through
its own draw module with a last stage of its own in place of the
rasterizer; what reaches that stage is what :func:`run_pipeline` yields,
in the same order: the primitives as draw_decompose_tmp.h makes them
(provoking last: primitives.decompose(..., True)), then

* the clip stage (draw_pipe_clip.c): points outside a plane dropped; lines
  cut (do_clip_line); triangles cut plane by plane (do_clip_tri, the
  volume's six planes then the user planes, in clip-mask bit order) and
  emitted as a fan (emit_poly), every attribute LINTERP'd;
* the cull stage (draw_pipe_cull.c): the window determinant, a zero area
  counted as back facing;
* the unfilled stage (draw_pipe_unfilled.c): a triangle in GL_LINE or
  GL_POINT gives the edges (2-0, 0-1, 1-2) or corners its header's edge
  flags and its vertices' edge flags keep; the header's reset flag resets
  the line stipple (the feedback stage's GL_LINE_RESET_TOKEN).

Positions are vertexdata.clip_coordinates's (the vertex stage's u_mvp
product, bit for bit); window coordinates are the post-vertex-shader
stage's ``fma(c * (1/w), scale, translate)`` (y down, as Mesa draws a
window) for shaded vertices and the clipper's ``c * (1/w) * scale +
translate`` for the vertices it makes.
"""
import struct

import numpy as np

from .primitives import LINE_CLASS, POINT_CLASS, decompose
from .constants import (
    GL_BACK, GL_CCW, GL_CULL_FACE, GL_FILL, GL_FRONT, GL_FRONT_AND_BACK, GL_LIGHTING, GL_LINE,
    GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_POINT, GL_POINTS, GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_QUADS, GL_QUAD_STRIP, GL_TRIANGLES,
    GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP,
)

_F = np.float32


class Vertex:
    """A vertex_header: clip-space position, window position (x, y, z, 1/w),
    the other attributes (float32 4-vectors) and the edge flag."""
    __slots__ = ("clip", "win", "attrs", "edge")

    def __init__(self, clip, win, attrs, edge):
        self.clip, self.win, self.attrs, self.edge = clip, win, attrs, edge


def _fma32(a, b, c):
    """float32 a * b + c rounded once (nearly always): the exact float64
    product plus c, then to float32 (as vertexdata.window_positions)."""
    return (a.astype(np.float64) * float(b) + float(c)).astype(_F)


def _clipmasks(c, planes):
    """generate_clipmask's bits per vertex: the volume's six planes (bits
    0-5), then the user planes (6 + i)."""
    from .vertexdata import outside_user_planes
    x, y, z, w = c
    with np.errstate(invalid="ignore", over="ignore"):
        bits = [(x > w), (_F(0) > x + w), (y > w), (_F(0) > y + w), (_F(0) > z + w), (z > w)]
        bits += [outside_user_planes(c.astype(np.float64), (p,)) for p in planes]
    mask = np.zeros(c.shape[1], np.int64)
    for k, b in enumerate(bits):
        mask |= b.astype(np.int64) << k
    return mask


def _dist(v, k, planes):
    """getclipdist: dot4 of the vertex with plane k, in C (each step rounded)."""
    x, y, z, w = v
    if k < 6:
        return (w - x, x + w, w - y, y + w, z + w, w - z)[k]
    a, b, cc, d = (_F(p) for p in planes[k - 6])
    return _F(_F(_F(_F(x * a) + _F(y * b)) + _F(z * cc)) + _F(w * d))


def _lerp(t, out, inside):
    return tuple(_F(o + _F(t * _F(i - o))) for o, i in zip(out, inside))


def _interp(t, out, inside, xform):
    """draw_pipe_clip.c interp: LINTERP in clip space (and of every
    attribute), then the clipper's window transform (each step rounded)."""
    p = _lerp(t, out.clip, inside.clip)
    oow = _F(_F(1.0) / p[3])
    win = tuple(_F(_F(_F(p[j] * oow) * xform[2 * j]) + xform[2 * j + 1]) for j in range(3))
    attrs = tuple(_lerp(t, a, b) for a, b in zip(out.attrs, inside.attrs))
    return Vertex(p, win + (oow,), attrs, True)


def _det(a, b, c):
    ex, ey = _F(a.win[0] - c.win[0]), _F(a.win[1] - c.win[1])
    fx, fy = _F(b.win[0] - c.win[0]), _F(b.win[1] - c.win[1])
    return _F(_F(ex * fy) - _F(ey * fx))


def _clip_polygon(verts, edges, clipmask, planes, xform):
    """do_clip_tri's loop: the polygon and its edge flags after the planes
    of ``clipmask``, or None when fewer than 3 vertices are left."""
    n = 3
    while clipmask and n >= 3:
        k = (clipmask & -clipmask).bit_length() - 1
        clipmask &= ~(1 << k)
        user = k >= 6
        verts = verts + [verts[0]]
        edges = edges + [edges[0]]
        out_v, out_e = [], []
        prev, prev_e = verts[0], edges[0]
        dp_prev = _dist(prev.clip, k, planes)
        if not np.isfinite(dp_prev):
            return None
        for i in range(1, n + 1):
            v = verts[i]
            dp = _dist(v.clip, k, planes)
            if not np.isfinite(dp):
                return None
            if dp_prev >= 0:
                out_e.append(prev_e)
                out_v.append(prev)
                different = dp < 0
            else:
                different = not dp < 0
            if different:
                # (interpolated from the end nearer the plane)
                denom = _F(dp - dp_prev)
                if dp < 0:  # going out
                    if -dp < dp_prev:
                        new = _interp(_F(dp / denom), v, prev, xform)
                    else:
                        new = _interp(_F(-dp_prev / denom), prev, v, xform)
                    if user:  # (an edge along a user plane is drawn: NVIDIA's way)
                        new.edge, new_e = True, True
                    else:
                        new.edge, new_e = False, prev_e
                else:  # coming back in
                    if -dp_prev < dp:
                        new = _interp(_F(-dp_prev / denom), prev, v, xform)
                    else:
                        new = _interp(_F(dp / denom), v, prev, xform)
                    new.edge, new_e = prev.edge, prev_e
                out_v.append(new)
                out_e.append(new_e)
            prev, prev_e, dp_prev = v, edges[i], dp
        verts, edges, n = out_v, out_e, len(out_v)
    return (verts, edges) if n >= 3 else None


def _flat_clipped(clipped, original):
    """do_clip_tri under flat shading: the polygon's first vertex takes the
    provoking vertex's colors (copy_flat); so do the clipper's new
    vertices, which Mesa 22.3 leaves unset (README's deviations)."""
    verts, edges = clipped
    prov = original[2]
    out = []
    for k, v in enumerate(verts):
        if v is prov or (k and any(v is o for o in original)):
            out.append(v)
        else:
            out.append(Vertex(v.clip, v.win, (prov.attrs[0],) + v.attrs[1:2] + (prov.attrs[2],)
                              + v.attrs[3:], v.edge))
    return out, edges


def _fan(verts, edges):
    """emit_poly (provoking last): (v0, v1, v2, header flags) per triangle;
    flag bit j is DRAW_PIPE_EDGE_FLAG_j (the edge from v_j), bit 3 the
    reset of the stipple (on the first)."""
    n = len(verts)
    out = []
    first = 4 if edges[0] else 0
    for i in range(2, n):
        flags = (8 | first | 1) if i == 2 else 1
        if not edges[i - 1]:
            flags &= ~1
        if i == n - 1 and edges[i]:
            flags |= 2
        out.append((verts[i - 1], verts[i], verts[0], flags))
    return out


class _Faces:
    """The cull and unfilled stages' decisions from a triangle's det."""

    def __init__(self, state, colored):
        self.cull = state.cull_face_mode if state.caps[GL_CULL_FACE] else None
        self.front_ccw = state.front_face == GL_CCW
        self.modes = state.polygon_mode
        # The color stages, when the vertices carry (color, texcoord, back
        # color): the twoside stage (two-sided lighting) and the flatshade
        # stage (flat shading with a face unfilled: precalc_flat).
        self.twoside = colored and state.caps[GL_LIGHTING] and state.lighting.two_side
        # The offset stage (draw_pipe_offset.c): on for the modes whose
        # GL_POLYGON_OFFSET_* is enabled; its units times the draw
        # context's minimum resolvable depth, which the state tracker never
        # sets for its feedback draw module (0: the units do nothing).
        caps = state.caps
        self.offset_modes = {GL_FILL: caps.get(GL_POLYGON_OFFSET_FILL, False),
                             GL_LINE: caps.get(GL_POLYGON_OFFSET_LINE, False),
                             GL_POINT: caps.get(GL_POLYGON_OFFSET_POINT, False)}
        self.offset_on = any(self.offset_modes.values())
        self.offset_scale = _F(state.polygon_offset[0])
        self.offset_latched = None  # (offset_first_tri: decided by a draw's first triangle)
        self.flat = colored and state.shade_model_flat
        self.flatshade = self.flat and self.modes != (GL_FILL, GL_FILL)

    def culled(self, det):
        if self.cull is None:
            return False
        if det != 0:  # (a NaN too: clockwise then)
            front = bool(det < 0) == self.front_ccw
            return self.cull == GL_FRONT_AND_BACK or self.cull == (GL_FRONT if front else GL_BACK)
        return self.cull in (GL_BACK, GL_FRONT_AND_BACK)

    def mode(self, det):
        front = (not det >= 0) == self.front_ccw
        return self.modes[0] if front else self.modes[1]


def _offset(faces, v, det):
    """The offset stage: whether it offsets is decided by the draw's first
    triangle's mode (offset_first_tri), then every triangle's corners
    (copies) move by max(|dz/dx|, |dz/dy|) * factor, saturated."""
    if faces.offset_latched is None:
        modes = faces.modes
        mode = modes[0]
        if modes[1] != modes[0] and bool(det < 0) != faces.front_ccw:
            mode = modes[1]
        faces.offset_latched = bool(faces.offset_modes[mode])
    if not faces.offset_latched:
        return v
    v0, v1, v2 = (u.win for u in v)
    inv_det = _F(_F(1.0) / det)
    ex, ey, ez = _F(v0[0] - v2[0]), _F(v0[1] - v2[1]), _F(v0[2] - v2[2])
    fx, fy, fz = _F(v1[0] - v2[0]), _F(v1[1] - v2[1]), _F(v1[2] - v2[2])
    a = _F(_F(ey * fz) - _F(ez * fy))
    b = _F(_F(ez * fx) - _F(ex * fz))
    dzdx, dzdy = abs(_F(a * inv_det)), abs(_F(b * inv_det))
    zoffset = _F(_F(0.0) + _F(max(dzdx, dzdy) * faces.offset_scale))
    out = []
    for u in v:
        z = _F(u.win[2] + zoffset)
        z = _F(min(max(z, _F(0.0)), _F(1.0))) if z == z else z
        out.append(Vertex(u.clip, (u.win[0], u.win[1], z, u.win[3]), u.attrs, u.edge))
    return tuple(out)


def _with_color(v, color):
    return Vertex(v.clip, v.win, (color,) + v.attrs[1:], v.edge)


def _triangle(tri, faces):
    """What the cull and unfilled stages make of one triangle
    (v0, v1, v2, header flags)."""
    v = tri[:3]
    det = _det(*v)
    if faces.culled(det):
        return
    if faces.twoside and det * (-1 if faces.front_ccw else 1) < 0:  # (back facing)
        v = tuple(_with_color(u, u.attrs[2]) for u in v)
    if faces.offset_on:
        v = _offset(faces, v, det)
    if faces.flatshade:  # (draw_pipe_flatshade.c: the provoking (last) vertex's color)
        v = (_with_color(v[0], v[2].attrs[0]), _with_color(v[1], v[2].attrs[0]), v[2])
    mode = faces.mode(det)
    if mode == GL_FILL:
        yield "tri", v, False
        return
    flags = tri[3]
    if mode == GL_LINE:
        if flags & 8:  # (the stipple reset: the feedback stage's next line token)
            yield "reset", (), True
        for j in (2, 0, 1):
            if flags >> j & 1 and v[j].edge:
                yield "line", (v[j], v[(j + 1) % 3]), False
        return
    for j in (0, 1, 2):
        if flags >> j & 1 and v[j].edge:
            yield "point", (v[j],), False


# Which decomposed primitives carry DRAW_PIPE_RESET_STIPPLE
# (draw_decompose_tmp.h): each line of GL_LINES, the first of a strip or a
# loop; each triangle of the triangle modes, the first of each quad, the
# first of a polygon.
def _resets(segments):
    out = []
    for mode, _, count in segments:
        idx, _ = decompose(mode, count, True)
        k = len(idx) // (2 if mode in (GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP) else 3)
        if mode == GL_POINTS:
            k = len(idx)
            out += [False] * k
        elif mode in (GL_LINES, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN):
            out += [True] * k
        elif mode in (GL_QUADS, GL_QUAD_STRIP):
            out += [i % 2 == 0 for i in range(k)]
        else:  # strips, loops, polygons
            out += [i == 0 for i in range(k)]
    return out


def run_pipeline(renderer, cls, source, slots, attributes=(), fast_z=None):
    """Yield (kind, vertices, reset) for what reaches the last stage of the
    draw module in a draw of ``source``: kind "point", "line" or "tri", or
    "reset" (no vertices) where the unfilled stage resets the stipple;
    ``attributes``: per-vertex (n, 4) float32 arrays the vertices carry.

    ``fast_z`` (a list, selection): the window z of the primitives the
    clipper leaves alone, filled, are appended to it as arrays, at once,
    and only the others are yielded."""
    s = renderer.state
    indices, edges = source.indices(True, slots)
    if indices is None:
        return
    from .renderer import depth_xform, window_xform
    planes = ()
    mask = s.clip.mask()
    if mask:
        s.clip.refresh(slots[1][0])
        planes = tuple(s.clip.clip[p] for p in range(8) if mask & (1 << p))
    c = source.clip_coordinates(slots).astype(_F)
    sx, tx, sy, ty = struct.unpack("4f", window_xform(s.viewport, renderer.frame_height))
    sz, tz = struct.unpack("2f", depth_xform(s.depth_range))
    xform = tuple(_F(v) for v in (sx, tx, sy, ty, sz, tz))
    cm = _clipmasks(c, planes)
    flags = getattr(source, "edge_flags", None)
    static_flag = bool(getattr(source, "edge_flag", 1.0))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        inv_w = (_F(1) / c[3]).astype(_F)
        wx = _fma32((c[0] * inv_w).astype(_F), sx, tx)
        wy = _fma32((c[1] * inv_w).astype(_F), sy, ty)
        wz = _fma32((c[2] * inv_w).astype(_F), sz, tz)
        cache = {}

        def vertex(i):
            v = cache.get(i)
            if v is None:
                v = cache[i] = Vertex(tuple(c[:, i]), (wx[i], wy[i], wz[i], inv_w[i]),
                                      tuple(tuple(a[i]) for a in attributes),
                                      static_flag if flags is None else bool(flags[i]))
            return v
        idx = np.asarray(indices, np.intp)
        resets = _resets(source.segments)
        if fast_z is not None and cls == POINT_CLASS:
            fast_z.append(wz[idx[cm[idx] == 0]])
            return
        if cls == POINT_CLASS:
            for i in idx:
                if cm[i] == 0:
                    yield "point", (vertex(int(i)),), False
            return
        faces = _Faces(s, bool(attributes))
        if cls == LINE_CLASS:
            pairs = idx.reshape(-1, 2)
            todo = range(len(pairs))
            if fast_z is not None:
                alone = (cm[pairs[:, 0]] | cm[pairs[:, 1]]) == 0
                fast_z.append(wz[pairs[alone].ravel()])
                todo = np.flatnonzero(~alone)
            for n in todo:
                a, b = pairs[n]
                va, vb = vertex(int(a)), vertex(int(b))
                line = _clip_line(va, vb, int(cm[a]), int(cm[b]), planes, xform)
                if line is None:
                    continue
                if faces.flat:  # (copy_flat to a moved end; the flatshade stage to v0)
                    line = tuple(u if u is va or u is vb else _with_color(u, vb.attrs[0])
                                 for u in line)
                    if faces.flatshade:
                        line = (_with_color(line[0], line[1].attrs[0]), line[1])
                yield "line", line, False  # (its own reset stays in the stipple stage)
            return
        tri = idx.reshape(-1, 3)
        tri_edges = (np.asarray(edges).reshape(-1, 3) if edges is not None
                     else np.ones(tri.shape, np.uint8))
        todo = range(len(tri))
        if fast_z is not None and faces.modes == (GL_FILL, GL_FILL) and not faces.offset_on:
            alone = (cm[tri[:, 0]] | cm[tri[:, 1]] | cm[tri[:, 2]]) == 0
            t3 = tri[alone]
            kept = ~_culled(faces, _dets(wx, wy, t3))
            fast_z.append(wz[t3[kept].ravel()])
            todo = np.flatnonzero(~alone)
        for t in todo:
            a, b, d = (int(i) for i in tri[t])
            ma, mb, md = cm[a], cm[b], cm[d]
            if ma & mb & md:
                continue
            verts = [vertex(a), vertex(b), vertex(d)]
            e = [bool(f) for f in tri_edges[t]]
            if not (ma | mb | md):
                yield from _triangle(verts + [e[0] | e[1] << 1 | e[2] << 2 | resets[t] << 3],
                                     faces)
                continue
            clipped = _clip_polygon(verts, e, int(ma | mb | md), planes, xform)
            if clipped is not None:
                if faces.flat:
                    clipped = _flat_clipped(clipped, verts)
                for piece in _fan(*clipped):
                    yield from _triangle(piece, faces)


def _dets(wx, wy, tri):
    """_det for many triangles at once (float32 operations)."""
    x0, x1, x2 = wx[tri[:, 0]], wx[tri[:, 1]], wx[tri[:, 2]]
    y0, y1, y2 = wy[tri[:, 0]], wy[tri[:, 1]], wy[tri[:, 2]]
    return (x0 - x2) * (y1 - y2) - (y0 - y2) * (x1 - x2)


def _culled(faces, det):
    """_Faces.culled for many dets at once."""
    if faces.cull is None:
        return np.zeros(det.shape, bool)
    front = (det < 0) == faces.front_ccw
    if faces.cull == GL_FRONT_AND_BACK:
        nonzero = np.ones(det.shape, bool)
    else:
        nonzero = front if faces.cull == GL_FRONT else ~front
    zero = faces.cull in (GL_BACK, GL_FRONT_AND_BACK)
    return np.where(det != 0, nonzero, zero)


def _clip_line(va, vb, ma, mb, planes, xform):
    """clip_line / do_clip_line: the line's two ends, or None when dropped."""
    if not (ma | mb):
        return va, vb
    if ma & mb:
        return None
    t0 = t1 = _F(0)
    mask = ma | mb
    while mask:
        k = (mask & -mask).bit_length() - 1
        mask &= ~(1 << k)
        dp0, dp1 = _dist(va.clip, k, planes), _dist(vb.clip, k, planes)
        if not (np.isfinite(dp0) and np.isfinite(dp1)):
            return None
        if dp1 < 0:
            t1 = max(t1, _F(dp1 / _F(dp1 - dp0)))
        if dp0 < 0:
            t0 = max(t0, _F(dp0 / _F(dp0 - dp1)))
        if _F(t0 + t1) >= 1:
            return None
    return (_interp(t0, va, vb, xform) if ma else va,
            _interp(t1, vb, va, xform) if mb else vb)
