"""Display-list triangle strips and fans drawn natively (StaticSource.
bind_native), exact against Mesa, and the states where they must not be.

Mesa keeps a list's strips (joined into one by degenerate triangles) and
fans; fixedfunc draws a list made only of strips, or of one fan, as core
strips (joined the same way) or a core fan, where the pass is filled and has
no geometry stage, and decomposes it into triangles otherwise.  Each scene
is drawn under a perspective with a color per vertex, so a triangle in
another order, winding or provoking vertex shows."""
import math

import pytest

from fixedfunc import vertexdata

from test_primitives import QUAD_COLOURS, check_exact


def _view(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 6.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.0, 0.0, -2.0)
    gl.glRotatef(-40.0, 1.0, 0.2, 0.0)


def _strips(gl, rows=(9, 8, 2, 13), fold=False, edge=False):
    """Strips of ``rows`` vertices (odd and even triangle counts, one too
    short to draw); ``fold``: the strips turn over, showing both faces."""
    k = 0
    y = -0.9
    for n in rows:
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for i in range(n):
            x = -0.9 + 1.8 * (i // 2) / max((n - 1) // 2, 1)
            dy = 0.0 if i % 2 else 0.35
            z = 0.4 * math.sin(3.0 * x) if fold else 0.1 * x
            if edge:
                gl.glEdgeFlag(k % 3 != 0)
            gl.glColor3f(*QUAD_COLOURS[k % 8])
            gl.glNormal3f(-0.3 * x, 0.2, 1.0)
            gl.glVertex3f(x if not fold or dy else -x * 0.9, y + dy, z)
            k += 1
        gl.glEnd()
        y += 0.45


def _fan(gl):
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glColor3f(1, 1, 1)
    gl.glVertex3f(0.0, 0.0, 0.2)
    for k in range(9):
        a = math.radians(20 + 37 * k)
        gl.glColor3f(*QUAD_COLOURS[k % 8])
        gl.glVertex3f(0.9 * math.cos(a), 0.9 * math.sin(a), 0.1 * k)
    gl.glEnd()


def _lit(gl, two_side=False):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [0.5, -0.5, 1.0, 1.0])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, [0.8, 0.8, 0.8, 1.0])
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 12.0)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, [0.2, 0.9, 0.3, 1.0])
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
    if two_side:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)


STIPPLE = [0xAA, 0x55, 0xF0, 0x0F] * 32


def _state(gl, name):
    if name == "flat":
        gl.glShadeModel(gl.GL_FLAT)
    elif name == "lit_two_side":
        _lit(gl, True)
    elif name == "lit_flat":
        _lit(gl)
        gl.glShadeModel(gl.GL_FLAT)
    elif name == "cull_back":
        gl.glEnable(gl.GL_CULL_FACE)
    elif name == "cull_front_cw":
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(gl.GL_FRONT)
        gl.glFrontFace(gl.GL_CW)
    elif name == "stipple":
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glPolygonStipple(bytes(STIPPLE))
    elif name == "offset":
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(1.0, 2.0)
    elif name == "back_line_culled":  # (the fill pass alone, back faces culled)
        gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
        gl.glEnable(gl.GL_CULL_FACE)
    elif name == "front_line":  # (in order, per face: decomposed)
        gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    elif name == "line":
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)


# (state, geometry, drawn natively)
CASES = [
    ("smooth", "strips", True), ("flat", "strips", True), ("lit_two_side", "folded", True),
    ("lit_flat", "folded", True), ("cull_back", "folded", True),
    ("cull_front_cw", "folded", True), ("stipple", "strips", True), ("offset", "strips", True),
    ("back_line_culled", "folded", True), ("front_line", "folded", False),
    ("line", "edge_flags", False), ("smooth", "fan", True), ("flat", "fan", True),
    ("smooth", "fan_and_strips", False), ("smooth", "clipped", True),
    ("smooth", "arrays", True), ("lit_two_side", "two_calls", True),
]


def _geometry(gl, name):
    if name in ("strips", "clipped", "two_calls"):
        _strips(gl)
    elif name == "folded":
        _strips(gl, fold=True)
    elif name == "edge_flags":  # (one strip: README's deviations, Mesa outlines the joins)
        _strips(gl, rows=(12,), edge=True)
    elif name == "fan":
        _fan(gl)
    elif name == "fan_and_strips":
        _fan(gl)
        _strips(gl)
    elif name == "arrays":
        import numpy as np
        verts = [(-0.9 + 0.2 * (i // 2), -0.5 + 0.8 * (i % 2), 0.05 * i) for i in range(14)]
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.array(verts, np.float32))
        gl.glColorPointer(3, gl.GL_FLOAT, 0,
                          np.array([QUAD_COLOURS[i % 8] for i in range(14)], np.float32))
        gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 0, 14)


@pytest.mark.parametrize("state,geometry,native", CASES)
def test_list_strips(backend, monkeypatch, state, geometry, native):
    answers = []
    bind_native = vertexdata.StaticSource.bind_native

    def spy(self, *args):
        out = bind_native(self, *args)
        answers.append(out is not None)
        return out
    monkeypatch.setattr(vertexdata.StaticSource, "bind_native", spy)

    def scene(gl, glu):
        _view(gl)
        _state(gl, state)
        if state == "offset":  # (a surface the offset strips sit on)
            gl.glColor3f(0.3, 0.3, 0.3)
            _strips(gl, rows=(12, 12, 12, 12))
        n = gl.glGenLists(1)
        gl.glNewList(n, gl.GL_COMPILE)
        _geometry(gl, geometry)
        gl.glEndList()
        if geometry == "clipped":
            gl.glScalef(1.6, 1.6, 1.0)
        gl.glCallList(n)
        if geometry == "two_calls":
            gl.glTranslatef(0.2, 0.1, -0.3)
            gl.glCallList(n)
    check_exact(scene, backend, f"native-{state}-{geometry}", 48, 48)
    assert any(answers) == native


def _grid(gl, cols=(5, 6, 4, 6, 6, 3, 5)):
    """A lit height field's strips, a strip a row of quads: each strip's
    upper vertices are the next one's lower (the same calls: the same
    bytes), some strips one vertex short (an odd count of triangles)."""
    y = [-0.9 + 1.8 * i / len(cols) for i in range(len(cols) + 1)]
    for i, n in enumerate(cols):
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for k in range(2 * (n + 1) - (i % 2)):
            x = -0.9 + 1.8 * (k // 2) / 6
            yy = y[i + 1] if k % 2 == 0 else y[i]
            z = 0.2 * math.sin(4.0 * x) * math.cos(3.0 * yy)
            gl.glColor3f(0.5 + 0.5 * x, 0.5 + 0.5 * yy, 0.6)
            gl.glNormal3f(-0.8 * math.cos(4.0 * x), 0.6 * math.sin(3.0 * yy), 1.0)
            gl.glVertex3f(x, yy, z)
        gl.glEnd()


@pytest.mark.parametrize("limit,ranged", [(30, True), (12, False)])
def test_ranged_strips(backend, monkeypatch, limit, ranged):
    """A strips-only list drawn as ranged draws (StaticSource.bind_ranged,
    vertexdata.ranged_strips), several a call under a lowered RANGE_LIMIT
    (so that strips of ~12 vertices fill several draws, each keeping the
    vertices it shares with the strip after once), exact against Mesa's one
    indexed draw of the joined strips; a strip longer than a draw may be
    (limit 12) draws the joined strip instead."""
    monkeypatch.setattr(vertexdata, "RANGE_LIMIT", limit)
    draws = []
    bind_ranged = vertexdata.StaticSource.bind_ranged

    def spy(self, *args):
        out = bind_ranged(self, *args)
        draws.append(None if out is None else len(out[1]))
        return out
    monkeypatch.setattr(vertexdata.StaticSource, "bind_ranged", spy)

    def scene(gl, glu):
        _view(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        _lit(gl)
        n = gl.glGenLists(1)
        gl.glNewList(n, gl.GL_COMPILE)
        _grid(gl)
        gl.glEndList()
        gl.glCallList(n)
    check_exact(scene, backend, f"ranged-{limit}", 48, 48)
    assert draws and all((d is not None and d > 2) if ranged else d is None for d in draws)


def _triangles(rows, strip):
    """The triangles of one strip of indices into ``rows``, as GL orders
    each one's vertices (the odd ones' first two swapped), as bytes; those
    with two equal vertices (no pixel: a join's or a repeated vertex) left
    out."""
    out = []
    for k in range(len(strip) - 2):
        a, b, c = strip[k:k + 3]
        if k % 2:
            a, b = b, a
        tri = tuple(rows[v].tobytes() for v in (a, b, c))
        if len(set(tri)) == 3:
            out.append(tri)
    return out


def test_ranged_strips_same_triangles():
    """ranged_strips pinned to the joined strip bind_native draws: the same
    triangles, in the same order and winding, of vertices with the same
    bytes; each draw within the limit, its indices naming its own vertices
    only, each of them once; -0.0 and 0.0 kept apart."""
    import numpy as np
    rng = np.random.default_rng(7)
    pool = rng.integers(0, 4, (40, 7)).astype(np.float32) * 0.5
    pool[5, 1] = -0.0  # (pool[4] may equal it but for the sign)
    pool[4] = pool[5]
    pool[4, 1] = 0.0
    rows = pool[rng.integers(0, 40, 400)]
    counts = [9, 8, 2, 13, 7, 40, 11, 12, 3, 6]
    strips, first = [], 0
    for c in counts:
        strips.append((vertexdata.GL_TRIANGLE_STRIP, first, c))
        first += c
    drawn = [s for s in strips if s[2] >= 3]
    expected = _triangles(rows, vertexdata._joined_strips(drawn))
    for limit in (45, 60, 4096):
        out_rows, indices, draws = vertexdata.ranged_strips(drawn, rows) if limit == 4096 else \
            _with_limit(limit, drawn, rows)
        got = []
        for low, high, n, offset, base in draws:
            assert n <= limit and low == 0
            local = indices[offset // 2:offset // 2 + n].astype(np.int64)
            assert local.max() == high and len(set(local.tolist())) == high + 1
            part = out_rows[base:base + high + 1]
            assert len({r.tobytes() for r in part}) == len(part)  # (each vertex once)
            got += _triangles(part, local)
        assert got == expected
        assert len(draws) > 1 or limit == 4096
        end = draws[-1][3] // 2 + draws[-1][2]
        assert len(indices) == end + 2  # (end < eltMax)
    assert _with_limit(12, drawn, rows) is None  # (the 40-vertex strip)


def _with_limit(limit, drawn, rows):
    saved = vertexdata.RANGE_LIMIT
    vertexdata.RANGE_LIMIT = limit
    try:
        return vertexdata.ranged_strips(drawn, rows)
    finally:
        vertexdata.RANGE_LIMIT = saved
