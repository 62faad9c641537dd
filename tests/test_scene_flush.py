"""When fixedfunc hands its work to the GL below: the scene-flush policy
(renderer.SCENE_WORK: a glFlush once so many vertices were issued, where the
rasterizer is llvmpipe's or softpipe's) and the bounded immediate-mode batch
(a draw of triangles past the limit made in pieces, a scene each).  Neither
may change a pixel: frames drawn in several scenes, or in several batches,
are Mesa's.  The limits are made small here, so that a 64x64 frame crosses
them several times, and each test asserts that it did."""
import contextlib

import numpy as np
import pytest

from fixedfunc import context, renderer as renderer_module


@contextlib.contextmanager
def _headless(size):
    import fixedfunc
    ctx = fixedfunc.headless(size, size, backend="egl")
    try:
        yield ctx
    finally:
        ctx.release()


def _renderer(gl):
    """The fixedfunc renderer drawing ``gl``'s calls, or None on Mesa."""
    return context.current().renderer if gl.__name__ == "fixedfunc.gl" else None


def _lit(gl):
    gl.glClearColor(0.1, 0.1, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 0.0))


def _strips(gl, rows, x0, x1, y0, y1, z=0.0, quad=False, columns=8):
    """``rows`` strips over [x0, x1] x [y0, y1], each normal tilted its own way."""
    for i in range(rows):
        ya, yb = y0 + (y1 - y0) * i / rows, y0 + (y1 - y0) * (i + 1) / rows
        gl.glBegin(gl.GL_QUAD_STRIP if quad else gl.GL_TRIANGLE_STRIP)
        for j in range(columns + 1):
            x = x0 + (x1 - x0) * j / columns
            for y in (yb, ya):
                gl.glNormal3f(0.4 * np.sin(3 * x + y), 0.3 * np.cos(2 * y), 1.0)
                gl.glVertex3f(x, y, z + 0.2 * np.sin(4 * x) * np.cos(3 * y))
        gl.glEnd()


def _cube(gl, s):
    gl.glBegin(gl.GL_QUADS)
    for normal, corners in (((0, 0, 1), ((-s, -s, s), (s, -s, s), (s, s, s), (-s, s, s))),
                            ((1, 0, 0), ((s, -s, -s), (s, s, -s), (s, s, s), (s, -s, s))),
                            ((0, 1, 0), ((-s, s, -s), (-s, s, s), (s, s, s), (s, s, -s)))):
        gl.glNormal3f(*normal)
        for corner in corners:
            gl.glVertex3f(*corner)
    gl.glEnd()


def _every_kind_of_draw(gl, flushes):
    """A list of strips called once (ranged draws), immediate-mode strips,
    a list called again and again (instanced draws) and an array draw."""
    _lit(gl)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.8, 0.6, 0.3, 1.0))
    strips = gl.glGenLists(2)
    gl.glNewList(strips, gl.GL_COMPILE)
    _strips(gl, 24, -0.9, 0.0, -0.9, 0.0, columns=96)  # (4656 vertices: 2 ranged draws)
    gl.glEndList()
    gl.glNewList(strips + 1, gl.GL_COMPILE)
    _cube(gl, 0.06)
    gl.glEndList()
    gl.glCallList(strips)
    _strips(gl, 4, 0.1, 0.9, -0.9, 0.0, quad=True)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glRotatef(20.0, 1.0, 1.0, 0.0)
    for k in range(12):
        gl.glPushMatrix()
        gl.glTranslatef(-0.8 + 0.3 * (k % 6), 0.2 + 0.3 * (k // 6), 0.0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (k / 12, 0.5, 1.0 - k / 12, 1.0))
        gl.glCallList(strips + 1)
        gl.glPopMatrix()
    gl.glLoadIdentity()
    gl.glDisable(gl.GL_LIGHTING)
    points = np.array([(-0.2, 0.9, -0.5), (0.9, 0.7, -0.5), (0.3, 0.1, -0.5)], np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, points)
    gl.glColor3f(0.2, 0.9, 0.4)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDeleteLists(strips, 2)
    renderer = _renderer(gl)
    if renderer is not None:
        flushes.append(renderer.scene_flushes)


def test_a_frame_in_several_scenes_is_mesas(check, monkeypatch):
    """Every kind of draw counts towards the limit and flushes past it
    (ranged draws between two of their own), and the frame is Mesa's."""
    monkeypatch.setattr(renderer_module, "SCENE_WORK", 40)
    flushes = []
    check(lambda gl, glu: _every_kind_of_draw(gl, flushes))
    # (the list's two ranged draws, the batch, the instances: each crosses
    # 40 vertices)
    assert flushes[0] >= 4


def _tris(gl, n):
    gl.glBegin(gl.GL_TRIANGLES)
    for i in range(n):
        x = -0.9 + 1.8 * i / n
        gl.glColor3f(i / n, 1.0 - i / n, 0.5)
        for dx, dy in ((0.0, -0.5), (0.15, -0.5), (0.05, 0.5)):
            gl.glVertex2f(x + dx, dy)
    gl.glEnd()


def _triangles(gl, n):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    _tris(gl, n)


@pytest.mark.parametrize("limit,expected", [(None, 0), (13, 0), (12, 1)])
def test_nothing_is_flushed_below_the_limit(monkeypatch, limit, expected):
    """The policy counts the vertices issued (4 triangles: 12) and flushes
    only once they reach the limit; glFinish starts the count again; None
    turns it off.  With the default limit a small frame is not flushed."""
    from fixedfunc import gl
    if limit is not None:
        monkeypatch.setattr(renderer_module, "SCENE_WORK", limit)
    with _headless(32) as ctx:
        _triangles(gl, 4)
        gl.glFinish()
        assert ctx.stats["scene_flushes"] == expected
        assert ctx.renderer.scene_work == 0  # (glFinish flushed)
        _triangles(gl, 3)
        gl.glFinish()
        assert ctx.stats["scene_flushes"] == expected
    if limit is None:
        with _headless(64) as ctx:
            _every_kind_of_draw(gl, [])
            gl.glFinish()
            assert ctx.stats["scene_flushes"] == 0  # (SCENE_WORK: 32768)
            assert ctx.info["GL_RENDERER"].startswith("llvmpipe")
            assert ctx.renderer.scene_limit == renderer_module.SCENE_WORK


def test_readbacks_and_clears_count_afresh(monkeypatch):
    """glFlush, glFinish, a readback and a whole-frame clear (its fence)
    flush the GL below: the count starts again after each, so that 12
    vertices before one and 12 after make no flush at a limit of 20."""
    from fixedfunc import gl
    monkeypatch.setattr(renderer_module, "SCENE_WORK", 20)
    with _headless(32) as ctx:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        _tris(gl, 4)
        gl.glFinish()
        _tris(gl, 4)
        gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        _tris(gl, 4)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        _tris(gl, 4)
        gl.glFlush()
        _tris(gl, 4)
        gl.glFinish()
        assert ctx.stats["scene_flushes"] == 0
        _tris(gl, 4)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)  # (no fence: drawn, and counted on)
        _tris(gl, 4)
        gl.glFinish()
        assert ctx.stats["scene_flushes"] == 1


def _quad_strip_frame(gl, flushes):
    """Lit quad strips, some reaching outside the view volume (their
    quads split as Mesa's pipeline splits them), a color and a matrix
    change between some, flat shading in the second half."""
    _lit(gl)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glRotatef(-25.0, 1.0, 0.0, 0.0)
    for k in range(6):
        if k == 3:
            gl.glShadeModel(gl.GL_FLAT)
        gl.glColor3f(0.3 + 0.1 * k, 0.8 - 0.1 * k, 0.4)
        _strips(gl, 2, -1.2, 1.1, -1.0 + 0.33 * k, -0.7 + 0.33 * k, quad=True)
        gl.glTranslatef(0.0, 0.0, 0.01)
    renderer = _renderer(gl)
    if renderer is not None:
        gl.glFinish()
        flushes.append(renderer.scene_flushes)


def test_a_batch_drawn_in_pieces_is_mesas(check, monkeypatch):
    """A draw of triangles that crosses the limit is made in pieces, each
    filling the scene up to it (Renderer._render_in_scenes): quad strips in
    and partly outside the view volume (their quads split as Mesa's
    pipeline splits them), colors, matrices and flat shading changing
    between them, are Mesa's."""
    monkeypatch.setattr(renderer_module, "SCENE_WORK", 30)
    flushes = []
    check(lambda gl, glu: _quad_strip_frame(gl, flushes), 64, 64)
    # (two batches, the shade model's change between them, of 3 x 2 strips
    # of 8 quads: 288 indices each, the scenes filled to 30 across them)
    assert flushes == [2 * 288 // 30]


@pytest.mark.parametrize("unfilled", [False, True])
def test_pieces_only_for_filled_triangles(monkeypatch, unfilled):
    """An unfilled pass, lines and instanced draws are drawn whole (a piece
    would restart what counts their primitives: the outline stipple's
    u_prim_base, gl_InstanceID), then flushed once past the limit."""
    from fixedfunc import gl
    monkeypatch.setattr(renderer_module, "SCENE_WORK", 5)
    with _headless(32) as ctx:
        if unfilled:
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        _tris(gl, 4)
        gl.glFinish()
        assert ctx.stats["scene_flushes"] == (1 if unfilled else 2)
