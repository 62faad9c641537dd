"""ctx.stats (issue 13): the program cache's compiles and hits, uniform
uploads and the redundant ones skipped, draws and batches.  Value changes
(materials, lights, matrices, colors) never compile; a steady frame
compiles nothing; a uniform is written only when its bytes change."""
import pytest

import fixedfunc
from fixedfunc import gl


def _cube_list(gl=gl):
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUADS)
    for n, corners in (((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
                       ((1, 0, 0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1))),
                       ((0, 1, 0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)))):
        gl.glNormal3f(*n)
        for v in corners:
            gl.glVertex3f(*v)
    gl.glEnd()
    gl.glEndList()
    return name


def _scene(GL, cube, k, objects=6, light_green=None):
    """Lists, glMaterial, matrices, a moving light and immediate-mode
    colors: values that change with ``k``, a shape that does not."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-1, 1, -1, 1, -2 - k % 3, 2)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.2 * (k % 5), 0.5, 1.0, 0.0))
    green = 1.0 - 0.05 * (k % 4) if light_green is None else light_green
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (1.0, green, 0.8, 1.0))
    GL.glRotatef(20.0 + 7 * k, 1.0, 1.0, 0.0)
    for i in range(objects):
        GL.glPushMatrix()
        GL.glTranslatef(-0.6 + 0.25 * i, 0.3 * (i % 2), 0.0)
        GL.glScalef(0.1, 0.1, 0.1)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (i / objects, 0.5, (k % 7) / 7.0, 1.0))
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 10.0 + k % 3)
        GL.glCallList(cube)
        GL.glPopMatrix()
    GL.glDisable(GL.GL_LIGHTING)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(0.1 * (k % 10), 0.4, 0.9)
    GL.glVertex2f(-0.9, -0.9)
    GL.glColor3f(0.9, 0.1 * (k % 10), 0.4)
    GL.glVertex2f(-0.5, -0.9)
    GL.glVertex2f(-0.7, -0.5)
    GL.glEnd()
    GL.glFinish()


@pytest.fixture(params=["egl", "osmesa"])
def ctx(request):
    c = fixedfunc.headless(32, 32, backend=request.param)
    yield c
    c.release()


def test_value_changes_never_compile(ctx):
    cube = _cube_list()
    _scene(gl, cube, 0)
    s0 = ctx.stats
    assert s0["compiles"] == s0["programs"] >= 2  # lit lists, unlit triangles
    for k in range(1, 12):
        _scene(gl, cube, k)
    s1 = ctx.stats
    assert s1["compiles"] == s0["compiles"], "a value change compiled a program"
    assert s1["hits"] > s0["hits"] and s1["draws"] > s0["draws"]
    assert s1["batches"] > s0["batches"] and s1["uploads"] > s0["uploads"]
    assert "misses" not in s1  # (was compiles under another name)
    assert ctx.read_array()[..., :3].any()


def test_steady_frames_upload_nothing(ctx):
    """A frame drawn again with the same values: every uniform's new serial
    brings the bytes it holds, so nothing is written, all counted as
    redundant; then one value changes and exactly its uniform is written.
    (One object: with several, each object's values are written anew.)"""
    cube = _cube_list()
    _scene(gl, cube, 0, objects=1)
    before = ctx.stats
    _scene(gl, cube, 0, objects=1)
    after = ctx.stats
    assert after["compiles"] == before["compiles"]
    assert after["uploads"] == before["uploads"], "a uniform was written with what it held"
    assert after["redundant_uploads"] > before["redundant_uploads"]
    # Only the light's diffuse color changes: exactly u_light_diffuse is
    # written, once (the unlit program has no lights).
    _scene(gl, cube, 0, objects=1, light_green=0.5)
    changed = ctx.stats
    assert changed["uploads"] - after["uploads"] == 1
    assert changed["compiles"] == after["compiles"]
    assert ctx.read_array()[..., :3].any()


def test_skipped_uploads_draw_as_mesa(check):
    """Frames whose uniforms are partly skipped (the same bytes again) and
    partly written draw what Mesa draws."""
    def scene(GL, GLU):
        cube = _cube_list(GL)
        for k in (0, 0, 3, 1, 3):
            _scene(GL, cube, k)
    check(scene)


def test_light_and_material_uploads_skipped_whole(ctx):
    """Renderer._upload skips the lights' (and materials') set() loop where
    the loop's last name holds the serial: pinned to what each set() would
    find, every name of the group holding that serial in every program
    drawn, through light, material and program changes (a test of the
    premise: only that loop sets those names, and whole)."""
    cube = _cube_list()
    r = ctx.renderer
    for k, green in ((0, None), (0, 0.5), (1, None), (1, None), (2, 0.3)):
        _scene(gl, cube, k, objects=2, light_green=green)
        lit = [p for p in r.programs._programs.values() if "u_light_diffuse" in p.uploaded]
        assert lit
        for p in lit:
            for group in (r._lights, r._materials):
                serials = {p.uploaded.get(name) for name in group}
                assert len(serials) == 1, (k, serials)
        assert r._lights_for == ctx.state.lighting.serial
        assert ctx.read_array()[..., :3].any()
