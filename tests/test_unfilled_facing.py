"""The facing of polygons drawn in glPolygonMode(GL_LINE / GL_POINT).

Mesa's draw pipeline faces each triangle by the float32 determinant of its
corners' window positions (draw_pipe_cull.c), computed from the positions
its vertex stage wrote; its unfilled stage then counts det >= 0 as
clockwise, its cull stage counts a zero area as back facing, and its
two-side stage a zero area as front facing.  For a triangle whose corners
are (nearly) collinear the sign is decided by rounding, so fixedfunc
computes the same floats: in the geometry stage (unfilled_geometry.glsl,
window_pars.glsl) and, where front and back faces are drawn in different
modes in primitive order, in Python (vertexdata.facing_runs), from
clip-space positions that must equal the shader's to the bit.
"""
import numpy as np
import pytest

from fixedfunc import testing, vertexdata

SIZE = 48

# Collinear in object space (fuzz seed 90151): under this rotation the
# window-space determinant of (1, 0), (-1, 0), (0, 0) is +-1 ulp, and its sign
# depends on the corner order.
LINE = {"a": (1.0, 0.0), "b": (-1.0, 0.0), "c": (0.0, 0.0)}


def _setup(gl):
    gl.glScalef(0.673, 0.673, 0.673)
    gl.glTranslated(-0.156, -0.088, 0.288)
    gl.glRotatef(29.8, 0.158, -0.824, 0.633)


def _exact(scene, backend, name):
    expected = testing.render_mesa(scene, SIZE, SIZE)
    assert not testing.image_is_blank(expected), "the scene must draw something on Mesa"
    actual = testing.render_fixedfunc(scene, SIZE, SIZE, backend)
    testing.assert_images_match(expected, actual, f"{name}-{backend}", max_off_fraction=0.0,
                                off_threshold=0, max_mean=1.0)


# One triangle of the six corner orders is drawn in each frame, plus a
# reference triangle so that no frame is blank.
@pytest.mark.parametrize("order", ["bac", "abc", "acb", "cab", "bca", "cba"])
@pytest.mark.parametrize("front_face", ["GL_CCW", "GL_CW"])
@pytest.mark.parametrize("faces", ["front line, back fill", "front line, back culled",
                                   "both line, two-sided colors"])
def test_collinear_corners_face_as_mesa(backend, order, front_face, faces):
    def scene(gl, glu):
        _setup(gl)
        gl.glFrontFace(getattr(gl, front_face))
        if faces == "front line, back fill":
            gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
        elif faces == "front line, back culled":
            gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
            gl.glEnable(gl.GL_CULL_FACE)
        else:
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
            gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (1.0, 0.2, 0.1, 1.0))
            gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, (0.1, 0.3, 1.0, 1.0))
        gl.glColor3f(0.9, 0.8, 0.2)
        gl.glBegin(gl.GL_TRIANGLES)
        for k in order:
            gl.glVertex2f(*LINE[k])
        gl.glVertex2f(-1.0, -1.0)
        gl.glVertex2f(0.0, -0.4)
        gl.glVertex2f(-1.0, -0.3)
        gl.glVertex2f(-1.0, -1.0)
        gl.glVertex2f(-1.0, -0.3)
        gl.glVertex2f(0.0, -0.4)
        gl.glEnd()
    _exact(scene, backend, f"collinear-{order}-{front_face}-{faces.replace(' ', '')}")


@pytest.mark.parametrize("fill", ["GL_LINE", "GL_POINT"])
@pytest.mark.parametrize("front_face", ["GL_CCW", "GL_CW"])
def test_zero_area_triangles(backend, fill, front_face):
    """Exactly zero area: clockwise for the unfilled stage, so front for
    GL_CW, yet back for the cull stage, which drops it under
    glCullFace(GL_BACK) whichever way is front."""
    def scene(gl, glu):
        gl.glFrontFace(getattr(gl, front_face))
        gl.glPointSize(3.0)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, fill))
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1.0, 0.5, 0.2)
        for v in ((-0.8, -0.6), (0.7, 0.5), (-0.8, -0.6)):  # two corners coincide
            gl.glVertex2f(*v)
        gl.glColor3f(0.2, 0.5, 1.0)
        for v in ((-0.9, 0.2), (-0.1, 0.3), (-0.5, 0.9)):  # counter-clockwise
            gl.glVertex2f(*v)
        for v in ((0.2, -0.9), (0.5, -0.1), (0.9, -0.8)):  # clockwise
            gl.glVertex2f(*v)
        gl.glEnd()
        gl.glCullFace(gl.GL_FRONT)
        gl.glTranslatef(0.05, 0.1, 0.0)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(0.3, 1.0, 0.3)
        for v in ((-0.7, -0.8), (0.8, 0.7), (-0.7, -0.8)):
            gl.glVertex2f(*v)
        gl.glEnd()
    _exact(scene, backend, f"zero-area-{fill}-{front_face}")


@pytest.mark.parametrize("path", ["in order", "geometry stage"])
def test_many_nearly_collinear_triangles(backend, path):
    """Seeded triangles with one corner on (or a rounding error off) the
    line through the other two, under a rotation and a perspective: the
    facing of each is a coin toss of rounding, and each must land as on
    Mesa."""
    rng = np.random.default_rng(90151)
    tris = []
    for _ in range(60):
        a, b = rng.uniform(-1, 1, 2), rng.uniform(-1, 1, 2)
        c = a + rng.choice([0.25, 0.5, 0.75, 2.0, -1.0]) * (b - a)
        tris.append(np.array([a, b, c], np.float32))

    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -2.0)
        gl.glRotatef(37.0, 0.3, 0.8, -0.2)
        gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
        if path == "geometry stage":
            gl.glEnable(gl.GL_CULL_FACE)
        gl.glBegin(gl.GL_TRIANGLES)
        for i, t in enumerate(tris):
            # Not 0.3: 76.5/255 is a tie that an ulp of interpolation decides,
            # and outlines under a perspective differ there by 1/255 (an open
            # finding of issue 7, whatever the facing).
            gl.glColor3f(0.31 + 0.62 * (i % 3 == 0), 0.31 + 0.62 * (i % 3 == 1),
                         0.31 + 0.62 * (i % 3 == 2))
            for v in t:
                gl.glVertex2f(*v)
        gl.glEnd()
    _exact(scene, backend, f"nearly-collinear-{path.replace(' ', '')}")


def test_clip_coordinates_are_the_shaders(backend):
    """vertexdata.clip_coordinates reproduces ``u_mvp * a_position`` of the
    vertex stage bit for bit (read back by transform feedback), so the
    facing computed from it is the one the geometry stage computes."""
    import moderngl

    import fixedfunc
    from fixedfunc import matrix
    rng = np.random.default_rng(7)
    ctx = fixedfunc.Context(16, 16, backend=backend)
    try:
        mgl = ctx._mgl
        prog = mgl.program(vertex_shader="""#version 330 core
            uniform mat4 u_mvp; in vec4 a_position; out vec4 o;
            void main() { gl_Position = u_mvp * a_position; o = gl_Position; }""",
                           varyings=["o"])
        differ = 0
        for _ in range(20):
            mv = list(rng.normal(size=16).astype(np.float32))
            pr = list(rng.normal(size=16).astype(np.float32))
            pos = rng.normal(size=(500, 4)).astype(np.float32)
            prog["u_mvp"].write(np.array(matrix.multiply(pr, mv), np.float32).tobytes())
            vbo, out = mgl.buffer(pos.tobytes()), mgl.buffer(reserve=500 * 16)
            mgl.vertex_array(prog, [(vbo, "4f", "a_position")]).transform(
                out, moderngl.POINTS, vertices=500)
            shader = np.frombuffer(out.read(), np.float32).reshape(500, 4).T
            python = vertexdata.clip_coordinates(pos, None, [mv], [pr]).astype(np.float32)
            # A fused multiply-add, or another order, differs in ~1% of these.
            differ += int((shader != python).sum())
        assert differ == 0
    finally:
        ctx.release()


@pytest.mark.parametrize("mode", ["GL_TRIANGLE_STRIP", "GL_TRIANGLES"])
def test_outline_depth_ties_under_flat_shading(backend, mode):
    """Under flat shading the edge two triangles share is drawn in each
    one's color, and with GL_LESS the depth test breaks the tie by the last
    bit of the two lines' depths (fuzz seed 131389): the geometry stage must
    emit the corners where Mesa's shading put them in the window (its fused
    viewport transform; the draw module maps emitted vertices in C), and the
    second triangle here is clipped (one corner lies past the viewport), so
    its own corners must keep those positions too."""
    corners = [(-0.191, 0.077, 0.754), (-0.578, -0.114, 0.0), (-0.325, -0.795, 0.199),
               (0.718, -0.219, -0.428)]
    colors = [(1.0, 1.0, 1.0), (1.0, 1.0, 1.0), (1.0, 1.0, 1.0), (0.94, 0.86, 0.4)]
    order = [0, 1, 2, 3] if mode == "GL_TRIANGLE_STRIP" else [0, 1, 2, 2, 1, 3]

    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glScalef(1.162, 1.162, 1.162)
        gl.glRotated(-113.4, 0.995, -0.404, 0.273)
        gl.glTranslated(0.175, 0.08, -0.191)
        gl.glBegin(getattr(gl, mode))
        for i in order:
            gl.glColor3f(*colors[i])
            gl.glVertex3f(*corners[i])
        gl.glEnd()
    _exact(scene, backend, f"outline-depth-ties-{mode}")
