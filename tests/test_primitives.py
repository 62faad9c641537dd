"""Every glBegin mode, flat and smooth, against Mesa's fixed-function pipeline."""
import math

import pytest

MODES = ["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
         "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]

# A different colour at every vertex, so the provoking vertex shows.
PALETTE = [(1.0, 0.1, 0.1), (0.1, 1.0, 0.1), (0.1, 0.2, 1.0), (1.0, 1.0, 0.1),
           (1.0, 0.1, 1.0), (0.1, 1.0, 1.0), (0.9, 0.6, 0.2), (0.4, 0.2, 0.8),
           (0.6, 0.9, 0.5), (0.95, 0.95, 0.95)]


def _vertices(mode):
    """Vertices laid out so each mode draws something well-formed."""
    if mode in ("GL_TRIANGLE_STRIP", "GL_QUAD_STRIP"):
        return [(-0.9 + 0.45 * (i // 2), -0.6 if i % 2 else 0.6) for i in range(10)]
    if mode == "GL_TRIANGLE_FAN":
        pts = [(0.0, -0.2)]
        pts += [(0.8 * math.cos(a), -0.2 + 0.8 * math.sin(a))
                for a in [math.radians(10 + 32 * k) for k in range(6)]]
        return pts
    if mode in ("GL_POLYGON",):
        return [(0.8 * math.cos(math.radians(90 + 60 * k)), 0.8 * math.sin(math.radians(90 + 60 * k)))
                for k in range(6)]
    if mode == "GL_QUADS":
        return [(-0.9, -0.9), (-0.1, -0.8), (-0.2, -0.1), (-0.8, -0.2),
                (0.1, 0.1), (0.9, 0.2), (0.8, 0.9), (0.2, 0.8)]
    if mode == "GL_TRIANGLES":
        return [(-0.9, -0.9), (0.0, -0.8), (-0.5, 0.0), (0.1, 0.0), (0.9, 0.1), (0.5, 0.9)]
    # points and lines: a zig-zag over the frame
    return [(-0.8 + 0.2 * i, -0.7 if i % 3 == 0 else (0.7 if i % 3 == 1 else 0.0)) for i in range(9)]


def _draw(gl, mode, flat, extra=0):
    vs = _vertices(mode)
    gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)
    gl.glPointSize(5.0)
    gl.glLineWidth(3.0)
    gl.glBegin(getattr(gl, mode))
    for i, (x, y) in enumerate(vs + vs[:extra]):
        gl.glColor3f(*PALETTE[i % len(PALETTE)])
        gl.glVertex2f(x, y)
    gl.glEnd()


@pytest.mark.parametrize("flat", [False, True], ids=["smooth", "flat"])
@pytest.mark.parametrize("mode", MODES)
def test_mode(check, mode, flat):
    check(lambda gl, glu: _draw(gl, mode, flat))


INCOMPLETE = {"GL_LINES": 1, "GL_TRIANGLES": 2, "GL_QUADS": 3, "GL_QUAD_STRIP": 1}


@pytest.mark.parametrize("mode", sorted(INCOMPLETE))
def test_leftover_vertices_are_dropped(check, mode):
    # The extra vertices would make a visible primitive if they were kept.
    check(lambda gl, glu: _draw(gl, mode, True, extra=INCOMPLETE[mode]))


@pytest.mark.parametrize("mode,count", [("GL_LINES", 1), ("GL_TRIANGLES", 2), ("GL_QUADS", 3),
                                        ("GL_POLYGON", 2), ("GL_LINE_STRIP", 1)])
def test_too_few_vertices_draw_nothing_but_keep_state(check, mode, count):
    def scene(gl, glu):
        gl.glBegin(getattr(gl, mode))
        for i in range(count):
            gl.glColor3f(0.2 * i, 0.5, 0.9)
            gl.glVertex2f(0.1 * i, 0.2)
        gl.glEnd()
        # The colour set inside the empty primitive is still current.
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(-1, -1)
        gl.glVertex2f(1, -1)
        gl.glVertex2f(0, 1)
        gl.glEnd()
    check(scene)


def test_many_pairs_batch_into_one_draw(backend):
    """Consecutive glBegin/glEnd pairs with equal state are one draw call,
    even when the program sets that state again between them."""
    import fixedfunc
    from fixedfunc import gl, testing

    def scene(gl_, glu):
        for k in range(50):
            gl_.glViewport(0, 0, 64, 64)
            gl_.glDepthMask(gl_.GL_TRUE)
            gl_.glPolygonMode(gl_.GL_FRONT_AND_BACK, gl_.GL_FILL)
            gl_.glShadeModel(gl_.GL_SMOOTH)
            gl_.glTranslatef(0.0, 0.0, 0.0)  # matrices never end a batch
            x = -1 + 0.04 * k
            gl_.glBegin(gl_.GL_QUADS)
            gl_.glColor3f(k / 50.0, 0.5, 1 - k / 50.0)
            gl_.glVertex2f(x, -0.5)
            gl_.glVertex2f(x + 0.03, -0.5)
            gl_.glVertex2f(x + 0.03, 0.5)
            gl_.glVertex2f(x, 0.5)
            gl_.glEnd()

    expected = testing.render_mesa(scene, 64, 64)
    with fixedfunc.headless(64, 64, backend=backend) as ctx:
        scene(gl, None)
        actual = ctx.read_array()
        assert ctx.stats["draws"] == 1
    ctx.release()
    testing.assert_images_match(expected, actual, f"batched-{backend}")


@pytest.mark.parametrize("front,back", [("GL_LINE", "GL_LINE"), ("GL_POINT", "GL_POINT"),
                                        ("GL_FILL", "GL_LINE"), ("GL_LINE", "GL_FILL"),
                                        ("GL_POINT", "GL_LINE"), ("GL_FILL", "GL_POINT")])
@pytest.mark.parametrize("mode", ["GL_QUADS", "GL_POLYGON", "GL_TRIANGLE_STRIP", "GL_QUAD_STRIP"])
def test_polygon_mode(check, mode, front, back):
    """Unfilled polygons outline the polygon, not its triangles; front and
    back faces each take their own mode."""
    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, front))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, back))
        # Left half as given, right half mirrored, so both facings show.
        for sx in (1.0, -1.0):
            gl.glPushMatrix()
            gl.glTranslatef(-0.5 * sx, 0.0, 0.0)
            gl.glScalef(0.5 * sx, 1.0, 1.0)
            _draw(gl, mode, False)
            gl.glPopMatrix()
    check(scene)


@pytest.mark.parametrize("flat", [False, True], ids=["smooth", "flat"])
def test_polygon_mode_line_takes_polygon_colour_when_flat(check, flat):
    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        _draw(gl, "GL_POLYGON", flat)
    check(scene)


@pytest.mark.parametrize("cull", ["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"])
@pytest.mark.parametrize("front_face", ["GL_CCW", "GL_CW"])
@pytest.mark.parametrize("fill", ["GL_FILL", "GL_LINE"])
def test_culling(check, cull, front_face, fill):
    def scene(gl, glu):
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(getattr(gl, cull))
        gl.glFrontFace(getattr(gl, front_face))
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, fill))
        # A counter-clockwise quad on the left, a clockwise one on the right,
        # and a point that is never culled so the frame is never blank.
        gl.glBegin(gl.GL_QUADS)
        for (x, y) in [(-0.9, -0.5), (-0.1, -0.5), (-0.1, 0.5), (-0.9, 0.5),
                       (0.1, -0.5), (0.1, 0.5), (0.9, 0.5), (0.9, -0.5)]:
            gl.glColor3f(0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.7)
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glPointSize(4)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0.0, 0.9)
        gl.glEnd()
    check(scene)


def test_wide_lines_and_large_points(check):
    def scene(gl, glu):
        for size, y in ((1.0, -0.6), (2.0, -0.2), (7.0, 0.2), (12.5, 0.6)):
            gl.glPointSize(size)
            gl.glLineWidth(size)
            gl.glBegin(gl.GL_POINTS)
            gl.glColor3f(1, size / 13.0, 0)
            gl.glVertex2f(-0.6, y)
            gl.glEnd()
            gl.glBegin(gl.GL_LINES)
            gl.glColor3f(0, size / 13.0, 1)
            gl.glVertex2f(-0.2, y)
            gl.glVertex2f(0.8, y + 0.1)
            gl.glEnd()
    check(scene)


def test_vertex_forms_2_3_4(check):
    def scene(gl, glu):
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0, 0)
        gl.glVertex2f(-0.9, -0.9)
        gl.glVertex3f(-0.1, -0.9, 0.5)
        gl.glVertex4f(-0.25, -0.05, 0.0, 0.5)  # w = 0.5 doubles x and y
        gl.glColor3f(0, 1, 0)
        gl.glVertex2i(0, 0)
        gl.glVertex3d(0.9, 0.0, 0.0)
        gl.glVertex4s(1, 2, 0, 2)
        gl.glColor3f(0, 0, 1)
        gl.glVertex2fv([-0.9, 0.1])
        gl.glVertex3dv((-0.2, 0.1, 0.0))
        gl.glVertex4iv([-1, 2, 0, 2])
        gl.glEnd()
    check(scene)


@pytest.mark.parametrize("mode", ["GL_POLYGON", "GL_QUADS", "GL_TRIANGLES", "GL_TRIANGLE_FAN",
                                  "GL_TRIANGLE_STRIP", "GL_QUAD_STRIP"])
@pytest.mark.parametrize("polygon_mode", ["GL_LINE", "GL_POINT"])
def test_edge_flags(check, mode, polygon_mode):
    """glEdgeFlag hides the edges that start at unflagged vertices (the spec
    says strips and fans ignore it; Mesa applies it to them as well)."""
    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, polygon_mode))
        gl.glPointSize(4)
        gl.glLineWidth(2)
        vs = _vertices(mode)
        gl.glBegin(getattr(gl, mode))
        for i, (x, y) in enumerate(vs):
            gl.glEdgeFlag(gl.GL_FALSE if i % 3 == 1 else gl.GL_TRUE)
            gl.glColor3f(*PALETTE[i % len(PALETTE)])
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glEdgeFlag(gl.GL_TRUE)
    check(scene)


def test_edge_flag_state(backend):
    from fixedfunc import testing

    def fn(gl, glu):
        out = [gl.glGetBooleanv(gl.GL_EDGE_FLAG)]
        gl.glEdgeFlag(gl.GL_FALSE)
        out.append(gl.glGetBooleanv(gl.GL_EDGE_FLAG))
        gl.glPushAttrib(gl.GL_CURRENT_BIT)
        gl.glEdgeFlagv([1])
        out.append(gl.glGetBooleanv(gl.GL_EDGE_FLAG))
        gl.glPopAttrib()
        out.append(gl.glGetBooleanv(gl.GL_EDGE_FLAG))
        return [int(v) for v in out]
    assert testing.run_mesa(fn) == testing.run_fixedfunc(fn, backend) == [1, 0, 1, 0]
