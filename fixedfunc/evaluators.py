"""Evaluators (GL 2.1 section 5.1), as Mesa 22.3 implements them.

The maps and their validation follow Mesa's eval.c; evaluation follows
vbo_exec_eval.c and vbo_exec_api.c (glEvalCoord, glEvalPoint) and
glEvalMesh's loops, in GLfloat (evalmath.py holds m_eval.c's arithmetic).
An evaluated vertex is what Mesa makes of it: its attributes and then the
vertex go into the command stream as glNormal/glColor/glTexCoord/glVertex
records would, and after it the attributes it set are put back (Mesa
restores vbo_exec's vertex after each glEvalCoord: evaluation changes no
current value, GL 2.1 section 5.1), so meshes go through the same assembler,
batches and programs as any glBegin/glEnd.  glEvalMesh draws what Mesa's
does: GL_POINTS, a GL_LINE_STRIP per row and per column, or a
GL_TRIANGLE_STRIP per row, with the grid parameters accumulated in GLfloat
(u += du) as its loops do; a whole mesh is evaluated at once.

The map enables are capabilities (state.caps); the grid is
``state.eval_grid1`` / ``state.eval_grid2`` (GL_EVAL_BIT, attribs.py).  In a
display list glMap copies its control points when compiled (dlist.c
save_Map1f: packed, with the stride of the target's components); the other
commands are compiled as they are and evaluate with the state of when the
list runs.
"""
import numpy as np

from . import queries
from .constants import (
    CONSTANTS as C, GL_AUTO_NORMAL, GL_COEFF, GL_DOMAIN, GL_FILL, GL_LINE, GL_LINE_STRIP,
    GL_MAP1_COLOR_4, GL_MAP2_COLOR_4, GL_ORDER, GL_POINT, GL_POINTS, GL_TRIANGLE_STRIP,
)
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from .evalmath import (MAX_EVAL_ORDER, auto_normal, auto_normal1, de_casteljau_surface,
                       de_casteljau_surface1, horner_curve, horner_curve1, horner_surface,
                       horner_surface1, scalar_rows)
from .immediate import COLOR, NORMAL, RECORD, STREAM_DTYPE, TEXCOORD, VERTEX

f32 = np.float32
_KINDS = ("COLOR_4", "INDEX", "NORMAL", "TEXTURE_COORD_1", "TEXTURE_COORD_2",
          "TEXTURE_COORD_3", "TEXTURE_COORD_4", "VERTEX_3", "VERTEX_4")
_SIZES = (4, 1, 3, 1, 2, 3, 4, 3, 4)
MAP1 = {int(C[f"GL_MAP1_{kind}"]): size for kind, size in zip(_KINDS, _SIZES)}
MAP2 = {int(C[f"GL_MAP2_{kind}"]): size for kind, size in zip(_KINDS, _SIZES)}
#: Mesa's _mesa_evaluator_components (both kinds of target).
COMPONENTS = {**MAP1, **MAP2}
#: The map enables (capabilities.py renders them).
CAPS = tuple(f"GL_MAP{d}_{kind}" for d in (1, 2) for kind in _KINDS)
# Mesa's init_1d_map/init_2d_map values.
_DEFAULT = {"COLOR_4": (1.0, 1.0, 1.0, 1.0), "INDEX": (1.0,), "NORMAL": (0.0, 0.0, 1.0),
            "VERTEX_3": (0.0, 0.0, 0.0), "VERTEX_4": (0.0, 0.0, 0.0, 1.0)}


_TARGETS = {(kind, d): int(C[f"GL_MAP{d}_{kind}"]) for kind in _KINDS for d in (1, 2)}


def _c(kind, d):
    return _TARGETS[kind, d]


class Map:
    """One map (gl_1d_map / gl_2d_map): orders, domain, 1/(u2-u1) and the
    packed control points, float32 (uorder, vorder, k) (vorder 1 for a curve)."""

    __slots__ = ("orders", "domain", "inverse", "points", "_rows")

    def __init__(self, orders, domain, inverse, points):
        self.orders, self.domain, self.inverse, self.points = orders, domain, inverse, points
        self._rows = None

    @property
    def rows(self):
        """The points as numpy scalars, for one-point evaluation (made once)."""
        if self._rows is None:
            self._rows = scalar_rows(self.points)
        return self._rows


def _default_map(target, dims):
    kind = _KINDS[(target - (GL_MAP1_COLOR_4 if dims == 1 else GL_MAP2_COLOR_4))]
    values = _DEFAULT.get(kind, (0.0, 0.0, 0.0, 1.0)[:COMPONENTS[target]])
    points = np.array(values, np.float32).reshape(1, 1, -1)
    # (Mesa never sets du/dv for the initial maps: its context is zeroed.)
    return Map((1, 1), (0.0, 1.0, 0.0, 1.0), (f32(0), f32(0)), points)


def _gather(data, index):
    """data[index], reading zeros past the end (a list compiled with a stride
    that reads past the array: Mesa reads whatever lies there)."""
    flat = np.ravel(data)
    inside = (index >= 0) & (index < flat.size)
    out = np.zeros(index.shape, np.float32)
    out[inside] = flat[index[inside]].astype(np.float32)
    return out


def copy_points1(data, stride, order, k):
    """_mesa_copy_map_points1f/d: ``order`` points of ``k`` floats, ``stride`` apart."""
    if order < 1:
        return np.zeros((0, 1, k), np.float32)
    index = np.arange(order)[:, None] * stride + np.arange(k)[None, :]
    return _gather(data, index).reshape(order, 1, k)


def copy_points2(data, ustride, uorder, vstride, vorder, k):
    """_mesa_copy_map_points2f/d: point (i, j) at i * ustride + j * vstride."""
    if uorder < 1 or vorder < 1:
        return np.zeros((0, 0, k), np.float32)
    index = (np.arange(uorder)[:, None, None] * ustride +
             np.arange(vorder)[None, :, None] * vstride + np.arange(k)[None, None, :])
    return _gather(data, index)


def init(state):
    """The initial maps and grids (Mesa's _mesa_init_eval)."""
    state.eval_maps = {t: _default_map(t, 1) for t in MAP1}
    state.eval_maps.update({t: _default_map(t, 2) for t in MAP2})
    # (un, u1, u2, du) and (un, u1, u2, du, vn, v1, v2, dv): GLfloat values.
    # Mesa's initial du and dv are 0 (never set), so an initial glEvalMesh
    # evaluates every point at u1 (glEvalPoint divides afresh).
    state.eval_grid1 = (1, 0.0, 1.0, 0.0)
    state.eval_grid2 = (1, 0.0, 1.0, 0.0, 1, 0.0, 1.0, 0.0)


# -- which maps are active (vbo_exec_eval_update) -------------------------------------
def _active(state, dims):
    """[(record tag, map, size)] for the attributes, and (map, size) or None
    for the vertex, in Mesa's priority (4 components before 3 ...)."""
    caps = state.caps
    maps = state.eval_maps
    attrs = []
    normal = _c("NORMAL", dims)
    if caps[normal]:
        attrs.append((NORMAL, maps[normal], 3))
    color = _c("COLOR_4", dims)
    if caps[color]:
        attrs.append((COLOR, maps[color], 4))
    for size in (4, 3, 2, 1):
        target = _c(f"TEXTURE_COORD_{size}", dims)
        if caps[target]:
            attrs.append((TEXCOORD, maps[target], size))
            break
    vertex = None
    for size in (4, 3):
        target = _c(f"VERTEX_{size}", dims)
        if caps[target]:
            vertex = (maps[target], size)
            break
    return attrs, vertex


def _param(values, m, axis):
    """(u - map->u1) * map->du, per point."""
    lo = f32(m.domain[2 * axis])
    return ((values - lo) * m.inverse[axis]).astype(np.float32)


def _pad(values, tag):
    n, size = values.shape
    out = np.empty((n, 4), np.float32)
    out[:] = (0.0, 0.0, 0.0, 0.0) if tag == NORMAL else (0.0, 0.0, 0.0, 1.0)
    out[:, :size] = values
    return out


def _evaluate1(state, u):
    """{tag: (n, 4)} for the points at ``u`` (n,), the vertex under VERTEX
    (vbo_exec_do_EvalCoord1f)."""
    attrs, vertex = _active(state, 1)
    out = {}
    for tag, m, size in attrs + ([(VERTEX,) + vertex] if vertex else []):
        uu = _param(u, m, 0)[:, None]
        out[tag] = _pad(horner_curve(m.points[:, 0, :size], uu, m.orders[0]), tag)
    return out


def _evaluate2(state, u, v):
    """vbo_exec_do_EvalCoord2f for the points (u, v) (each (n,))."""
    attrs, vertex = _active(state, 2)
    out = {}
    for tag, m, size in attrs:
        uu, vv = _param(u, m, 0)[:, None], _param(v, m, 1)[:, None]
        out[tag] = _pad(horner_surface(m.points[:, :, :size], uu, vv), tag)
    if vertex is not None:
        m, size = vertex
        uu, vv = _param(u, m, 0), _param(v, m, 1)
        if state.caps[GL_AUTO_NORMAL]:
            position, du, dv = de_casteljau_surface(m.points[:, :, :size], uu, vv)
            out[NORMAL] = _pad(auto_normal(position, du, dv), NORMAL)
        else:
            position = horner_surface(m.points[:, :, :size], uu[:, None], vv[:, None])
        out[VERTEX] = _pad(position, VERTEX)
    return out


def _records(values, order):
    """The stream records of the evaluated points ``order`` (indices into the
    values): per point its attributes, then its vertex. (m, RECORD), the
    stream's float32."""
    tags = [t for t in (NORMAL, COLOR, TEXCOORD, VERTEX) if t in values]
    n = len(order)
    rec = np.empty((n, len(tags), RECORD), STREAM_DTYPE)
    for a, tag in enumerate(tags):
        rec[:, a, 0] = tag
        rec[:, a, 1:] = values[tag][order]
    return rec.reshape(-1, RECORD)


def _restore(state, values):
    """The attributes an evaluation sets, put back as they were (records)."""
    asm = state.asm
    return np.array([(tag,) + asm.current(tag) for tag in (NORMAL, COLOR, TEXCOORD)
                     if tag in values], STREAM_DTYPE).reshape(-1, RECORD)


def _emit(state, values, order, restore):
    stream = state.asm.stream
    stream.frombytes(_records(values, order).tobytes())
    stream.frombytes(restore.tobytes())


def _steps(start, step, count):
    """start, start + step, ... accumulated in GLfloat (Mesa's u += du)."""
    if count <= 0:
        return np.zeros(0, np.float32)
    terms = np.full(count, step, np.float32)
    terms[0] = start
    return np.add.accumulate(terms, dtype=np.float32)


class EvalCommands:
    """The evaluator commands, as State methods (install)."""

    # -- the maps ---------------------------------------------------------------
    def map1(self, target, u1, u2, stride, order, data):
        """glMap1 (eval.c map1): ``data`` the caller's numbers, or None (a
        list compiled with a bad target: Mesa copied no points)."""
        u1, u2 = f32(u1), f32(u2)  # (glMap1d: Mesa compares the GLfloat casts)
        if u1 == u2 or order < 1 or order > MAX_EVAL_ORDER or data is None:
            return self.error(GL_INVALID_VALUE)
        k = COMPONENTS.get(target, 0)
        if k == 0:
            return self.error(GL_INVALID_ENUM)
        if stride < k:
            return self.error(GL_INVALID_VALUE)
        if self.textures.active != 0:
            return self.error(GL_INVALID_OPERATION)  # (GL 1.2.1 section F.2.13)
        if target not in MAP1:
            return self.error(GL_INVALID_ENUM)
        points = copy_points1(data, stride, order, k)
        self._touch()
        self.eval_maps[target] = Map((order, 1), (float(u1), float(u2), 0.0, 1.0),
                                     (f32(1.0) / (u2 - u1), f32(0)), points)

    def map2(self, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, data):
        """glMap2 (eval.c map2)."""
        u1, u2, v1, v2 = f32(u1), f32(u2), f32(v1), f32(v2)
        if u1 == u2 or v1 == v2:
            return self.error(GL_INVALID_VALUE)
        if not 1 <= uorder <= MAX_EVAL_ORDER or not 1 <= vorder <= MAX_EVAL_ORDER:
            return self.error(GL_INVALID_VALUE)
        k = COMPONENTS.get(target, 0)
        if k == 0:
            return self.error(GL_INVALID_ENUM)
        if ustride < k or vstride < k:
            return self.error(GL_INVALID_VALUE)
        if self.textures.active != 0:
            return self.error(GL_INVALID_OPERATION)
        if target not in MAP2:
            return self.error(GL_INVALID_ENUM)
        points = copy_points2(data, ustride, uorder, vstride, vorder, k)
        self._touch()
        self.eval_maps[target] = Map((uorder, vorder), tuple(float(x) for x in (u1, u2, v1, v2)),
                                     (f32(1.0) / (u2 - u1), f32(1.0) / (v2 - v1)), points)

    def map_grid1(self, un, u1, u2):
        if un < 1:
            return self.error(GL_INVALID_VALUE)
        self._touch()
        u1, u2 = f32(u1), f32(u2)
        self.eval_grid1 = (int(un), float(u1), float(u2), float((u2 - u1) / f32(un)))

    def map_grid2(self, un, u1, u2, vn, v1, v2):
        if un < 1 or vn < 1:
            return self.error(GL_INVALID_VALUE)
        self._touch()
        u1, u2, v1, v2 = f32(u1), f32(u2), f32(v1), f32(v2)
        self.eval_grid2 = (int(un), float(u1), float(u2), float((u2 - u1) / f32(un)),
                           int(vn), float(v1), float(v2), float((v2 - v1) / f32(vn)))

    # -- evaluation -------------------------------------------------------------
    def eval_coord1(self, u):
        _coord1(self, np.array([u], np.float32))

    def eval_coord2(self, u, v):
        _coord2(self, np.array([u], np.float32), np.array([v], np.float32))

    def eval_point1(self, i):
        _point1(self, i)

    def eval_point2(self, i, j):
        _point2(self, i, j)

    def eval_mesh1(self, mode, i1, i2):
        """Mesa's _mesa_EvalMesh1."""
        prim = {GL_POINT: GL_POINTS, GL_LINE: GL_LINE_STRIP}.get(mode)
        if prim is None:
            return self.error(GL_INVALID_ENUM)
        if not self.caps[_c("VERTEX_4", 1)] and not self.caps[_c("VERTEX_3", 1)]:
            return None
        _, u1, _, du = self.eval_grid1
        du = f32(du)
        u = _steps(f32(u1) + f32(i1) * du, du, i2 - i1 + 1)
        values = _evaluate1(self, u)
        restore = _restore(self, values)
        self.begin(prim)
        _emit(self, values, np.arange(len(u)), restore)
        self.inside.end()

    def eval_mesh2(self, mode, i1, i2, j1, j2):
        """Mesa's _mesa_EvalMesh2: the whole grid evaluated once, then drawn
        as its loops draw it."""
        if mode not in (GL_POINT, GL_LINE, GL_FILL):
            return self.error(GL_INVALID_ENUM)
        if not self.caps[_c("VERTEX_4", 2)] and not self.caps[_c("VERTEX_3", 2)]:
            return None
        _, gu1, _, du, _, gv1, _, dv = self.eval_grid2
        du, dv = f32(du), f32(dv)
        nu, nv = i2 - i1 + 1, j2 - j1 + 1
        us = _steps(f32(gu1) + f32(i1) * du, du, nu)
        # FILL's rows reach v + dv of the last row: one more v.
        vs = _steps(f32(gv1) + f32(j1) * dv, dv, max(nv, 0) + 1)
        mu, mv = max(nu, 0), len(vs)
        grid_u = np.tile(us, mv)
        grid_v = np.repeat(vs, mu)
        values = _evaluate2(self, grid_u, grid_v)
        restore = _restore(self, values)

        def at(i, j):  # index of grid point (i, j)
            return j * mu + i
        if mode == GL_POINT:
            i, j = np.meshgrid(np.arange(mu), np.arange(max(nv, 0)))
            prims = [(GL_POINTS, at(i.ravel(), j.ravel()))]
        elif mode == GL_LINE:
            prims = [(GL_LINE_STRIP, at(np.arange(mu), j)) for j in range(max(nv, 0))]
            prims += [(GL_LINE_STRIP, at(i, np.arange(max(nv, 0)))) for i in range(mu)]
        else:
            prims = []
            for j in range(j2 - j1):
                order = np.empty(2 * mu, np.intp)
                order[0::2] = at(np.arange(mu), j)
                order[1::2] = at(np.arange(mu), j + 1)
                prims.append((GL_TRIANGLE_STRIP, order))
        for prim, order in prims:
            self.begin(prim)
            _emit(self, values, order, restore)
            self.inside.end()

    # -- glGetMap ---------------------------------------------------------------
    def get_map(self, target, query):
        """glGetMap{f,d,i}v's values as GLfloat/int (eval.c): a list, or None
        after an error."""
        if target not in COMPONENTS:
            return self.error(GL_INVALID_ENUM)
        m = self.eval_maps[target]
        if query == GL_COEFF:
            return [float(x) for x in m.points.ravel()]
        if query == GL_ORDER:
            return [m.orders[0]] if target in MAP1 else list(m.orders)
        if query == GL_DOMAIN:
            return list(m.domain[:2] if target in MAP1 else m.domain)
        return self.error(GL_INVALID_ENUM)


def _coord1(state, u):
    """glEvalCoord1 of one u (a float32 array of one)."""
    attrs, vertex = _active(state, 1)
    u = u[0]
    values = []
    for tag, m, size in attrs + ([(VERTEX,) + vertex] if vertex else []):
        uu = (u - f32(m.domain[0])) * m.inverse[0]
        rows = m.rows
        values.append((tag, horner_curve1([r[0] for r in rows], uu, m.orders[0], size)))
    _emit1(state, values)


def _coord2(state, u, v):
    """glEvalCoord2 of one (u, v): vbo_exec_do_EvalCoord2f."""
    attrs, vertex = _active(state, 2)
    u, v = u[0], v[0]
    values = []
    for tag, m, size in attrs:
        uu, vv = (u - f32(m.domain[0])) * m.inverse[0], (v - f32(m.domain[2])) * m.inverse[1]
        values.append((tag, horner_surface1(m.rows, uu, vv, *m.orders, size)))
    if vertex is not None:
        m, size = vertex
        uu, vv = (u - f32(m.domain[0])) * m.inverse[0], (v - f32(m.domain[2])) * m.inverse[1]
        if state.caps[GL_AUTO_NORMAL]:
            position, du, dv = de_casteljau_surface1(m.rows, uu, vv, *m.orders, size)
            values = [x for x in values if x[0] != NORMAL]
            values.append((NORMAL, auto_normal1(position, du, dv)))
        else:
            position = horner_surface1(m.rows, uu, vv, *m.orders, size)
        values.append((VERTEX, position))
    _emit1(state, values)


_PADDING = {NORMAL: (0.0, 0.0, 0.0, 0.0)}
_ONE_W = (0.0, 0.0, 0.0, 1.0)
_ORDER = {NORMAL: 0, COLOR: 1, TEXCOORD: 2, VERTEX: 3}


def _emit1(state, values):
    """One evaluated vertex's records, then its attributes put back."""
    asm = state.asm
    restore = [(tag,) + asm.current(tag) for tag, _ in values if tag != VERTEX]
    extend = asm.stream.extend
    for tag, comps in sorted(values, key=lambda x: _ORDER[x[0]]):
        pad = _PADDING.get(tag, _ONE_W)
        extend((tag,) + tuple(float(x) for x in comps) + pad[len(comps):])
    for record in restore:
        extend(record)


def _point1(state, i):
    """_mesa_EvalPoint1: du formed afresh, u = i * du + u1."""
    un, u1, u2, _ = state.eval_grid1
    du = (f32(u2) - f32(u1)) / f32(un)
    _coord1(state, np.array([f32(i) * du + f32(u1)], np.float32))


def _point2(state, i, j):
    un, u1, u2, _, vn, v1, v2, _ = state.eval_grid2
    du = (f32(u2) - f32(u1)) / f32(un)
    dv = (f32(v2) - f32(v1)) / f32(vn)
    _coord2(state, np.array([f32(i) * du + f32(u1)], np.float32),
            np.array([f32(j) * dv + f32(v1)], np.float32))


class InsideCommands:
    """What GL allows of them between glBegin and glEnd."""

    def eval_coord1(self, u):
        _coord1(self.outside, np.array([u], np.float32))

    def eval_coord2(self, u, v):
        _coord2(self.outside, np.array([u], np.float32), np.array([v], np.float32))

    def eval_point1(self, i):
        _point1(self.outside, i)

    def eval_point2(self, i, j):
        _point2(self.outside, i, j)


class RecorderCommands:
    """glMap compiled into a list: the control points copied now, packed
    (dlist.c save_Map1f/save_Map2f), run later with the target's stride."""

    def map1(self, target, u1, u2, stride, order, data):
        k = COMPONENTS.get(target, 0)
        points = copy_points1(data, stride, order, k).ravel() if k else None
        self._record("map1", (target, u1, u2, k, order, points),
                     (target, u1, u2, stride, order, data))

    def map2(self, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, data):
        k = COMPONENTS.get(target, 0)
        points = copy_points2(data, ustride, uorder, vstride, vorder, k).ravel() if k else None
        self._record("map2", (target, u1, u2, k * vorder, uorder, v1, v2, k, vorder, points),
                     (target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, data))


def install(state_cls, inside_cls, recorder_cls):
    """Give the state, the inside-glBegin view and the list recorder their
    evaluator methods (state.py calls it)."""
    for cls, commands in ((state_cls, EvalCommands), (inside_cls, InsideCommands),
                          (recorder_cls, RecorderCommands)):
        for name, value in vars(commands).items():
            if callable(value) and not name.startswith("__"):
                setattr(cls, name, value)


# -- glGet --------------------------------------------------------------------------------
queries.register({
    "GL_MAP1_GRID_DOMAIN": ("f", lambda s: s.eval_grid1[1:3]),
    "GL_MAP1_GRID_SEGMENTS": ("i", lambda s: s.eval_grid1[:1]),
    "GL_MAP2_GRID_DOMAIN": ("f", lambda s: s.eval_grid2[1:3] + s.eval_grid2[5:7]),
    "GL_MAP2_GRID_SEGMENTS": ("i", lambda s: (s.eval_grid2[0], s.eval_grid2[4])),
})
