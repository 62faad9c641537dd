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
