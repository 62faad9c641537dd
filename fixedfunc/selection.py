"""Selection (GL 2.1 section 5.2): glRenderMode, glSelectBuffer and the
name stack, as Mesa 22.3 (gallium) implements them.

State (``state.select``, a :class:`Selection`) and its commands follow
src/mesa/main/feedback.c: a hit record (the name-stack depth, the hit's
min and max window z as ``(GLuint)(4294967296.0f * z)``, the names) is
written when the name stack changes (glInitNames, glLoadName,
glPushName, glPopName) or the mode leaves GL_SELECT, and only if a
primitive hit since the last record; values past the buffer's size are
counted, not written, and glRenderMode then returns -1.  glLoadName,
glPushName and glPopName do nothing outside GL_SELECT; glInitNames,
glLoadName, glPushName, glPopName compile into display lists; glRenderMode
and glSelectBuffer run at once.

Drawing in GL_SELECT (the renderer hands each draw to :func:`select_draw`
instead of drawing) is st_cb_feedback.c's select stage at the end of the
draw module's pipeline: the clip stage (draw_pipe_clip.c, the volume's six
planes and the user planes), the cull stage (draw_pipe_cull.c), the
unfilled stage (draw_pipe_unfilled.c: the edges or corners it keeps), then
every vertex of every point, line and triangle that reaches the end
updates the hit (_mesa_update_hitflag) with its window z.  The clip-space
positions are sources.clip_coordinates's (the vertex stage's u_mvp product,
bit for bit); window z is the post-vertex-shader stage's
``fma(z * (1/w), scale, translate)`` for shaded vertices and the clipper's
``z * (1/w) * scale + translate`` for the vertices it makes.
"""
import numpy as np

from .errors import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE,
                     GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW)
from .primitives import LINE_CLASS, POINT_CLASS

GL_RENDER, GL_FEEDBACK, GL_SELECT = 0x1C00, 0x1C01, 0x1C02
GL_FRONT, GL_BACK, GL_FRONT_AND_BACK = 0x0404, 0x0405, 0x0408
GL_CCW, GL_CULL_FACE = 0x0901, 0x0B44
GL_POINT, GL_LINE, GL_FILL = 0x1B00, 0x1B01, 0x1B02
MAX_NAME_STACK_DEPTH = 64
_F = np.float32
_ZSCALE = _F(4294967295.0)  # ((GLfloat) ~0u: 2^32)


def _z_to_uint(z):
    """write_hit_record's (GLuint) ((GLfloat) zscale * z): the product in
    GLfloat, truncated through a 64-bit conversion (x86-64's cvttss2si),
    its low 32 bits kept (so z = 1.0 gives 0)."""
    v = float(_F(_ZSCALE * _F(z)))
    if not abs(v) < 9.223372036854775808e18:
        return 0
    return int(v) & 0xFFFFFFFF


class Selection:
    """ctx->Select and ctx->RenderMode."""

    def __init__(self):
        self.mode = GL_RENDER
        self.buffer = None      # what glSelectBuffer was given (GL_SELECTION_BUFFER_POINTER)
        self.view = None        # a uint32 view of it that values are written through
        self.size = 0
        self.count = 0
        self.hits = 0
        self.names = []
        self.hit_flag = False
        self.min_z = 1.0
        self.max_z = 0.0

    def update_hit(self, zmin, zmax):
        """_mesa_update_hitflag for z values whose extremes are zmin, zmax."""
        self.hit_flag = True
        if zmin < self.min_z:
            self.min_z = zmin
        if zmax > self.max_z:
            self.max_z = zmax

    def _write(self, value):
        if self.count < self.size and self.view is not None and self.count < self.view.size:
            self.view[self.count] = value
        self.count += 1

    def write_hit_record(self):
        zmin, zmax = _z_to_uint(self.min_z), _z_to_uint(self.max_z)
        self._write(len(self.names))
        self._write(zmin)
        self._write(zmax)
        for name in self.names:
            self._write(name)
        self.hits += 1
        self.hit_flag = False
        self.min_z = 1.0
        self.max_z = -1.0


def _uint32_view(buffer):
    """A writable uint32 view of what PyOpenGL would hand Mesa (None when it
    would hand a temporary copy: a list, a tuple)."""
    if isinstance(buffer, np.ndarray):
        if buffer.dtype.itemsize == 4 and buffer.flags.c_contiguous and buffer.flags.writeable:
            return buffer.reshape(-1).view(np.uint32)
        return None
    try:
        import ctypes
        if isinstance(buffer, ctypes.Array):
            return np.ctypeslib.as_array(buffer).reshape(-1).view(np.uint32)
    except (TypeError, ValueError):
        return None
    return None


class SelectCommands:
    """The State methods (state.py installs them)."""

    def render_mode(self, mode):
        """glRenderMode: the hits (or -1) of the mode being left."""
        sel = self.select
        self.renderer.flush()
        old = sel.mode
        if old == GL_SELECT:
            if sel.hit_flag:
                sel.write_hit_record()
            result = -1 if sel.count > sel.size else sel.hits
            sel.count = sel.hits = 0
            sel.names = []
        elif old == GL_FEEDBACK:
            result = 0
        else:
            result = 0
        if mode == GL_SELECT:
            if sel.size == 0:
                self.error(GL_INVALID_OPERATION)  # (no glSelectBuffer yet: the mode is set anyway)
        elif mode == GL_FEEDBACK:
            raise NotImplementedError("glRenderMode(GL_FEEDBACK): feedback is not emulated yet")
        elif mode != GL_RENDER:
            self.error(GL_INVALID_ENUM)
            return 0
        sel.mode = int(mode)
        self.renderer.capture = None if mode == GL_RENDER else select_draw
        return result

    def select_buffer(self, size, buffer):
        sel = self.select
        if size < 0:
            return self.error(GL_INVALID_VALUE)
        if sel.mode == GL_SELECT:
            return self.error(GL_INVALID_OPERATION)
        self.renderer.flush()
        sel.buffer, sel.view, sel.size = buffer, _uint32_view(buffer), int(size)
        sel.count = 0
        sel.hit_flag = False
        sel.min_z, sel.max_z = 1.0, 0.0

    def init_names(self):
        sel = self.select
        self.renderer.flush()
        if sel.mode == GL_SELECT and sel.hit_flag:
            sel.write_hit_record()
        sel.names = []
        sel.hit_flag = False
        sel.min_z, sel.max_z = 1.0, 0.0

    def load_name(self, name):
        sel = self.select
        if sel.mode != GL_SELECT:
            return
        if not sel.names:
            return self.error(GL_INVALID_OPERATION)
        self.renderer.flush()
        if sel.hit_flag:
            sel.write_hit_record()
        sel.names[-1] = int(name) & 0xFFFFFFFF

    def push_name(self, name):
        sel = self.select
        if sel.mode != GL_SELECT:
            return
        self.renderer.flush()
        if sel.hit_flag:
            sel.write_hit_record()
        if len(sel.names) >= MAX_NAME_STACK_DEPTH:
            return self.error(GL_STACK_OVERFLOW)
        sel.names.append(int(name) & 0xFFFFFFFF)

    def pop_name(self):
        sel = self.select
        if sel.mode != GL_SELECT:
            return
        self.renderer.flush()
        if sel.hit_flag:
            sel.write_hit_record()
        if not sel.names:
            return self.error(GL_STACK_UNDERFLOW)
        sel.names.pop()


def install(state_cls):
    for name, value in vars(SelectCommands).items():
        if callable(value) and not name.startswith("__"):
            setattr(state_cls, name, value)


# -- the draw module's pipeline, up to the select stage ---------------------------------
def _fma32(a, b, c):
    """float32 a * b + c rounded (nearly always) once: the exact float64
    product plus c, then to float32 (as sources.window_positions)."""
    return (a.astype(np.float64) * float(b) + float(c)).astype(_F)


def _clipmasks(c, planes):
    """generate_clipmask's bits per vertex: the volume's six planes (bits
    0-5), then the user planes (6 + i)."""
    from .sources import outside_user_planes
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


class _Vertex:
    __slots__ = ("clip", "win", "edge")

    def __init__(self, clip, win, edge):
        self.clip, self.win, self.edge = clip, win, edge


def _interp(t, out, inside, xform):
    """draw_pipe_clip.c interp: LINTERP in clip space, then the clipper's
    window transform (each operation rounded)."""
    p = tuple(_F(o + _F(t * _F(i - o))) for o, i in zip(out.clip, inside.clip))
    oow = _F(_F(1.0) / p[3])
    win = tuple(_F(_F(_F(p[j] * oow) * xform[2 * j]) + xform[2 * j + 1]) for j in range(3))
    return _Vertex(p, win, True)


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
        for i in range(1, n + 1):
            v = verts[i]
            dp = _dist(v.clip, k, planes)
            if dp_prev >= 0:
                out_e.append(prev_e)
                out_v.append(prev)
                different = dp < 0
            else:
                different = not dp < 0
            if different:
                if dp < 0:
                    t = _F(dp / _F(dp - dp_prev))
                    new = _interp(t, v, prev, xform)
                    if user:
                        new.edge, new_e = True, True
                    else:
                        new.edge, new_e = False, prev_e
                else:
                    t = _F(dp_prev / _F(dp_prev - dp))
                    new = _interp(t, prev, v, xform)
                    new.edge, new_e = prev.edge, prev_e
                out_v.append(new)
                out_e.append(new_e)
            prev, prev_e, dp_prev = v, edges[i], dp
        verts, edges, n = out_v, out_e, len(out_v)
    return (verts, edges) if n >= 3 else None


def _fan(verts, edges):
    """emit_poly (provoking last): (v0, v1, v2, header flags) per triangle;
    flag bit j is DRAW_PIPE_EDGE_FLAG_j, the edge from v_j."""
    n = len(verts)
    out = []
    first = 4 if edges[0] else 0
    for i in range(2, n):
        flags = (first | 1) if i == 2 else 1
        if not edges[i - 1]:
            flags &= ~1
        if i == n - 1 and edges[i]:
            flags |= 2
        out.append((verts[i - 1], verts[i], verts[0], flags))
    return out


class _Faces:
    """The cull and unfilled stages' decisions from a triangle's det."""

    def __init__(self, state):
        self.cull = None
        if state.caps[GL_CULL_FACE]:
            self.cull = state.cull_face_mode
        self.front_ccw = state.front_face == GL_CCW
        self.modes = state.polygon_mode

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


def _triangle_z(tri, faces):
    """The window z of what the select stage gets of one triangle
    (v0, v1, v2, header flags) after the cull and unfilled stages."""
    v = tri[:3]
    det = _det(*v)
    if faces.culled(det):
        return ()
    mode = faces.mode(det)
    if mode == GL_FILL:
        return [u.win[2] for u in v]
    flags = tri[3]
    zs = []
    for j in range(3):
        if flags >> j & 1 and v[j].edge:
            zs.append(v[j].win[2])
            if mode == GL_LINE:
                zs.append(v[(j + 1) % 3].win[2])
    return zs


def select_draw(renderer, cls, source, slots):
    """One draw in GL_SELECT: the hit it makes, nothing drawn."""
    from .renderer import depth_xform, window_xform
    import struct
    s = renderer.state
    if renderer.user_program is not None:
        raise NotImplementedError("glRenderMode(GL_SELECT) with a GLSL program: its clip-space "
                          "positions are not known to fixedfunc")
    indices, edges = source.indices(True, slots)
    if indices is None:
        return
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
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        inv_w = (_F(1) / c[3]).astype(_F)
        wz = _fma32((c[2] * inv_w).astype(_F), sz, tz)
        zs = []
        idx = np.asarray(indices, np.intp)
        if cls == POINT_CLASS:
            zs.append(wz[idx[cm[idx] == 0]])
        elif cls == LINE_CLASS:
            zs.extend(_lines_z(c, cm, wz, idx.reshape(-1, 2), planes, xform))
        else:
            wx = _fma32((c[0] * inv_w).astype(_F), sx, tx)
            wy = _fma32((c[1] * inv_w).astype(_F), sy, ty)
            flags = getattr(source, "edge_flags", None)
            faces = _Faces(s)
            tri = idx.reshape(-1, 3)
            tri_edges = (np.asarray(edges).reshape(-1, 3) if edges is not None
                         else np.ones(tri.shape, np.uint8))
            for t in range(len(tri)):
                a, b, d = (int(i) for i in tri[t])
                ma, mb, md = cm[a], cm[b], cm[d]
                if ma & mb & md:
                    continue
                verts = [_Vertex(tuple(c[:, i]), (wx[i], wy[i], wz[i]),
                                 True if flags is None else bool(flags[i])) for i in (a, b, d)]
                e = [bool(f) for f in tri_edges[t]]
                if not (ma | mb | md):
                    zs.append(np.array(_triangle_z(verts + [e[0] | e[1] << 1 | e[2] << 2],
                                                   faces), _F))
                    continue
                clipped = _clip_polygon(verts, e, int(ma | mb | md), planes, xform)
                if clipped is None:
                    continue
                for piece in _fan(*clipped):
                    zs.append(np.array(_triangle_z(piece, faces), _F))
    zs = [z for z in zs if len(z)]
    if zs:
        allz = np.concatenate(zs)
        s.select.update_hit(float(allz.min()), float(allz.max()))


def _lines_z(c, cm, wz, lines, planes, xform):
    """clip_line / do_clip_line: the window z of the ends of the lines that
    survive (a moved end is the clipper's interpolation)."""
    out = []
    for a, b in lines:
        ma, mb = int(cm[a]), int(cm[b])
        if not (ma | mb):
            out.append(np.array((wz[a], wz[b]), _F))
            continue
        if ma & mb:
            continue
        va, vb = tuple(c[:, a]), tuple(c[:, b])
        t0 = t1 = _F(0)
        dropped = False
        mask = ma | mb
        while mask:
            k = (mask & -mask).bit_length() - 1
            mask &= ~(1 << k)
            dp0, dp1 = _dist(va, k, planes), _dist(vb, k, planes)
            if not (np.isfinite(dp0) and np.isfinite(dp1)):
                dropped = True
                break
            if dp1 < 0:
                t1 = max(t1, _F(dp1 / _F(dp1 - dp0)))
            if dp0 < 0:
                t0 = max(t0, _F(dp0 / _F(dp0 - dp1)))
            if _F(t0 + t1) >= 1:
                dropped = True
                break
        if dropped:
            continue
        A, B = _Vertex(va, None, True), _Vertex(vb, None, True)
        za = _interp(t0, A, B, xform).win[2] if ma else wz[a]
        zb = _interp(t1, B, A, xform).win[2] if mb else wz[b]
        out.append(np.array((za, zb), _F))
    return out


# -- the gl functions, with PyOpenGL's forms (OpenGL/GL/pointers.py, selection.py) ------
__all__ = []


def _export(func):
    __all__.append(func.__name__)
    return func


def _uint_to_long(value):
    if value < 0:
        value = (value & 0x7fffffff) + 0x80000000
    return value


class GLSelectRecord:
    """PyOpenGL's hit record (OpenGL/GL/selection.py): ``near`` and ``far``
    as the buffer's values / (2**32 - 1) (numpy float64 for PyOpenGL's own
    uint32 buffer), ``names`` the buffer's values; also a 3-sequence."""
    DISTANCE_DIVISOR = float((2 ** 32) - 1)
    __slots__ = ("near", "far", "names")

    @classmethod
    def fromArray(cls, array, total):
        result = []
        index = 0
        length = len(array)
        for _ in range(total):
            if index + 2 >= length:
                break
            count = array[index]
            result.append(cls(array[index + 1], array[index + 2],
                              [_uint_to_long(v) for v in array[index + 3:index + 3 + count]]))
            index += 3 + count
        return result

    def __init__(self, near, far, names):
        self.near = self.convertDistance(near)
        self.far = self.convertDistance(far)
        self.names = names

    def convertDistance(self, value):
        return _uint_to_long(value) / self.DISTANCE_DIVISOR

    def __getitem__(self, key):
        if isinstance(key, int):
            return (self.near, self.far, self.names)[key]
        if key in self.__slots__:
            return getattr(self, key)
        return None

    def __len__(self):
        return 3


@_export
def glRenderMode(mode):
    """PyOpenGL's glRenderMode: the count leaving GL_RENDER; leaving
    GL_SELECT, the list of :class:`GLSelectRecord` read from the buffer
    glSelectBuffer was given, or its GLError(GL_STACK_OVERFLOW) when the
    buffer overflowed (glRenderMode returned -1)."""
    from . import gl as _gl
    state = _gl._ctx.state
    current = state.select.mode
    result = _gl._s.render_mode(int(mode))
    if current == GL_RENDER:
        return result
    if _gl._pending:
        _gl._check(glRenderMode, (mode,), result)
    result = int(result)
    if result < 0:
        from .errors import GLError
        raise GLError(GL_STACK_OVERFLOW, description=b"stack overflow",
                      result="glSelectBuffer too small to hold selection results")
    return GLSelectRecord.fromArray(state.select.buffer, result)


@_export
def glSelectBuffer(size, buffer=None):
    """PyOpenGL's: a new uint32 array of ``size`` when ``buffer`` is None;
    the buffer is returned and kept (GL_SELECTION_BUFFER_POINTER)."""
    from . import gl as _gl
    if buffer is None:
        buffer = np.zeros((size,), np.uint32)
    size = (int(size) + 0x80000000) % 0x100000000 - 0x80000000  # (GLsizei, as Mesa reads it)
    _gl._s.select_buffer(size, buffer)
    return buffer


@_export
def glInitNames():
    from . import gl as _gl
    _gl._s.init_names()


@_export
def glLoadName(name):
    from . import gl as _gl
    _gl._s.load_name(name)


@_export
def glPushName(name):
    from . import gl as _gl
    _gl._s.push_name(name)


@_export
def glPopName():
    from . import gl as _gl
    _gl._s.pop_name()


SIGNATURES = {"glRenderMode": "I", "glSelectBuffer": "I*", "glInitNames": "",
              "glLoadName": "I", "glPushName": "I", "glPopName": ""}


# -- glGet --------------------------------------------------------------------------------
def _register_queries():
    from . import queries
    queries.register({
        "GL_RENDER_MODE": ("e", lambda s: (s.select.mode,)),
        "GL_NAME_STACK_DEPTH": ("i", lambda s: (len(s.select.names),)),
        "GL_SELECTION_BUFFER_SIZE": ("i", lambda s: (s.select.size,)),
    })


_register_queries()
