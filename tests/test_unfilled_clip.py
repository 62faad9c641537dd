"""glPolygonMode(GL_LINE / GL_POINT) on polygons that cross the clip volume:
llvmpipe's draw pipeline clips the triangle first (draw_pipe_clip.c) and
its unfilled stage then outlines the clipped polygon, so the edges end on
the clip planes, come in the clipper's order (which decides the pixels
where edges meet), carry the colors the clipper interpolates, and
GL_POINT mode puts points at the vertices the clipper makes.  Every scene
here crosses the planes it names, and must come out of fixedfunc as it
comes out of Mesa, to the bit."""
import numpy as np
import pytest

from fixedfunc import testing

from geometry import draw_by

# Per vertex: position (x, y, z, w) and color; the planes are x = +-w,
# y = +-w (the viewport's: llvmpipe has no guard band for triangles) and
# z = +-w (near, far).
SIDES = [((-1.4, -0.5, 0.1, 1), (1, 0.2, 0.1)), ((0.6, -1.3, -0.2, 1), (0.1, 1, 0.3)),
         ((0.9, 1.5, 0.3, 1), (0.2, 0.3, 1)), ((-0.8, 0.7, 0.0, 1), (1, 1, 0.2))]
NEAR_FAR = [((-0.8, -0.7, -1.6, 1), (1, 0.3, 0.2)), ((0.7, -0.6, 1.7, 1), (0.2, 1, 0.4)),
            ((0.5, 0.8, -0.4, 1), (0.3, 0.4, 1)), ((-0.6, 0.5, 1.3, 1), (1, 0.9, 0.3))]
CORNER = [((-0.5, -0.4, 0.0, 1), (1, 0.4, 0.1)), ((1.6, -0.2, 0.9, 1), (0.1, 1, 0.5)),
          ((1.3, 1.7, -1.5, 1), (0.4, 0.1, 1)), ((-0.3, 1.4, 0.2, 1), (0.9, 0.9, 0.9))]
SHAPES = {"sides": SIDES, "near-far": NEAR_FAR, "corner": CORNER}
MODES = ["GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP",
         "GL_POLYGON"]


def _exact(scene, backend, name, size=48, off_threshold=0, max_off_fraction=0.0):
    expected = testing.render_mesa(scene, size, size)
    actual = testing.render_fixedfunc(scene, size, size, backend)
    testing.assert_images_match(expected, actual, f"{name}-{backend}",
                                max_off_fraction=max_off_fraction, off_threshold=off_threshold,
                                max_mean=1.0)


def _order(mode, verts):
    """The vertices in an order that makes ``mode`` draw the shape."""
    if mode == "GL_TRIANGLES":
        return [verts[0], verts[1], verts[2], verts[0], verts[2], verts[3]]
    if mode in ("GL_TRIANGLE_STRIP", "GL_QUAD_STRIP"):
        return [verts[0], verts[1], verts[3], verts[2]]
    return list(verts)


def _draw(gl, mode, verts, edge_flags=None):
    gl.glBegin(getattr(gl, mode))
    for i, (pos, color) in enumerate(verts):
        if edge_flags is not None:
            gl.glEdgeFlag(edge_flags[i])
        gl.glColor3f(*color)
        gl.glVertex4f(*pos)
    gl.glEnd()


@pytest.mark.parametrize("shape", sorted(SHAPES))
@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("fill", ["GL_LINE", "GL_POINT"])
def test_clipped_outline(backend, fill, mode, shape):
    verts = _order(mode, SHAPES[shape])

    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, fill))
        gl.glPointSize(3.0)
        _draw(gl, mode, verts)
    _exact(scene, backend, f"uclip-{fill}-{mode}-{shape}")


@pytest.mark.parametrize("shade", ["GL_FLAT", "GL_SMOOTH"])
@pytest.mark.parametrize("modes", [("GL_LINE", "GL_FILL"), ("GL_FILL", "GL_LINE"),
                                   ("GL_POINT", "GL_LINE"), ("GL_LINE", "GL_POINT")])
def test_front_and_back(backend, modes, shade):
    """A strip folding over itself across the planes: front and back faces
    in their own modes, in primitive order.

    Smooth, two things land 1/255 off on a few pixels, neither of them the
    clipper's (flat, the same scenes match exactly): the filled faces'
    colors where they are clipped (as in test_polygon_mode_order's
    triangles crossing w = 0), and smooth lines that end exactly on the
    viewport's edge, which llvmpipe rasterizes differently in Mesa's
    y-flipped pbuffer than in fixedfunc's framebuffer: GL_LINES drawn from
    the clipped polygon's vertices differ from Mesa on the same pixels as
    the outline does."""
    def scene(gl, glu):
        gl.glShadeModel(getattr(gl, shade))
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, modes[0]))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, modes[1]))
        gl.glPointSize(2.0)
        gl.glLineWidth(2.0)
        pts = [(-1.5, -0.6, 0.2, 1), (-0.9, 0.9, -1.4, 1), (0.2, -1.2, 0.5, 1),
               (0.1, 1.3, 1.6, 1), (1.4, -0.3, -0.3, 1), (-0.4, 0.2, 1.2, 1),
               (1.2, 1.1, 0.1, 1)]
        colors = [(1, 0.2, 0.2), (0.2, 1, 0.2), (0.2, 0.3, 1), (1, 1, 0.1), (1, 0.1, 1),
                  (0.1, 1, 1), (0.9, 0.6, 0.3)]
        _draw(gl, "GL_TRIANGLE_STRIP", list(zip(pts, colors)))
    smooth = shade == "GL_SMOOTH"
    _exact(scene, backend, f"uclip-faces-{modes[0]}-{modes[1]}-{shade}")


@pytest.mark.parametrize("fill", ["GL_LINE", "GL_POINT"])
@pytest.mark.parametrize("shade", ["GL_FLAT", "GL_SMOOTH"])
def test_lit_two_sided_perspective(backend, shade, fill):
    """A lit, two-sided fan seen in perspective from inside it: its
    triangles cross the near plane and the sides, in the front and the back
    color of each face."""
    def scene(gl, glu):
        gl.glShadeModel(getattr(gl, shade))
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, fill))
        gl.glPointSize(3.0)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.8, 1.0, 0.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.1, 0.9, 0.3, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 12.0)
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(60.0, 1.0, 0.5, 6.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, -0.2, -1.5)
        gl.glRotatef(70.0, 1.0, 0.3, 0.0)
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glVertex3f(0.0, 0.0, 0.3)
        for k in range(9):
            a = 2.0 * np.pi * k / 8
            gl.glNormal3f(float(np.cos(a)) * 0.5, float(np.sin(a)) * 0.5, 0.8)
            gl.glVertex3f(1.6 * float(np.cos(a)), 1.6 * float(np.sin(a)), -0.2)
        gl.glEnd()
    _exact(scene, backend, f"uclip-lit-{shade}-{fill}", 64)


@pytest.mark.parametrize("fill", ["GL_LINE", "GL_POINT"])
@pytest.mark.parametrize("mode", ["GL_POLYGON", "GL_TRIANGLES", "GL_QUADS"])
def test_edge_flags(backend, mode, fill):
    """glEdgeFlag(GL_FALSE) on some corners of clipped polygons: the part
    of a hidden edge inside the volume stays hidden, and so do the points
    the clipper makes on it."""
    shape = [((-1.3, -0.4, 0.3, 1), (1, 0.3, 0.1)), ((0.2, -1.4, -1.5, 1), (0.2, 1, 0.2)),
             ((1.5, 0.1, 0.4, 1), (0.3, 0.2, 1)), ((0.3, 1.6, 1.4, 1), (1, 1, 0.3)),
             ((-0.9, 0.9, -0.2, 1), (0.8, 0.3, 0.9))]
    flags = [1, 0, 1, 0, 1, 1]
    if mode == "GL_POLYGON":
        verts = shape
    elif mode == "GL_QUADS":
        verts = shape[:4]
    else:
        verts = [shape[0], shape[1], shape[2], shape[2], shape[3], shape[4]]

    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, fill))
        gl.glPointSize(3.0)
        _draw(gl, mode, verts, flags)
    _exact(scene, backend, f"uclip-edges-{mode}-{fill}")


@pytest.mark.parametrize("how", ["immediate", "elements", "list"])
@pytest.mark.parametrize("fill", ["GL_LINE", "GL_POINT"])
def test_many_crossing_triangles(backend, fill, how):
    """Sixty random smooth triangles around the volume's faces, drawn
    overlapping: every corner case of the clipper's planes and order (a
    vertex past two planes, edges meeting on a plane, nearly parallel
    edges), through immediate mode, glDrawElements and a display list."""
    rng = np.random.default_rng(7)
    pos = rng.uniform(-1.7, 1.7, (180, 4)).astype(np.float32)
    pos[:, 3] = rng.uniform(0.8, 1.3, 180)
    col = rng.uniform(0.0, 1.0, (180, 3)).astype(np.float32)

    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, fill))
        gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
        gl.glPointSize(2.0)
        if how == "elements":
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_COLOR_ARRAY)
            gl.glVertexPointer(4, gl.GL_FLOAT, 0, pos)
            gl.glColorPointer(3, gl.GL_FLOAT, 0, col)
            gl.glDrawElements(gl.GL_TRIANGLES, 180, gl.GL_UNSIGNED_INT,
                              np.arange(180, dtype=np.uint32))
            gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
            gl.glDisableClientState(gl.GL_COLOR_ARRAY)
            return

        def draw():
            gl.glBegin(gl.GL_TRIANGLES)
            for p, c in zip(pos, col):
                gl.glColor3f(*map(float, c))
                gl.glVertex4f(*map(float, p))
            gl.glEnd()
        draw_by(gl, how, draw)
    _exact(scene, backend, f"uclip-many-{fill}-{how}", 64)


def test_wholly_outside_one_plane_is_dropped(backend):
    """A triangle past one plane at all three corners is rejected whole:
    not even the points of its corners (drawn big, reaching into the
    frame) are drawn; a second triangle makes the frame non-blank."""
    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
        gl.glPointSize(9.0)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1.0, 0.3, 0.2)
        for v in ((1.02, -0.5), (1.05, 0.4), (1.3, 0.0)):
            gl.glVertex2f(*v)
        gl.glColor3f(0.2, 1.0, 0.4)
        for v in ((-0.5, -0.5), (0.5, -0.4), (0.0, 0.5)):
            gl.glVertex2f(*v)
        gl.glEnd()
    _exact(scene, backend, "uclip-rejected")


@pytest.mark.parametrize("order", [(1, 0, 1), (1, 1, 0), (0, 1, 1)])
@pytest.mark.parametrize("face", ["GL_FRONT", "GL_BACK"])
def test_degenerate_triangles_face_as_in_mesa(backend, order, face):
    """A triangle with two corners in one place has zero area in Mesa's
    window coordinates and counts as clockwise there (draw_pipe_unfilled.c):
    its outline is drawn in the back faces' mode.  The homogeneous
    determinant can round to either side of zero under a perspective
    projection, so the window area decides (fuzz seed 70171)."""
    import numpy as np
    from fixedfunc import testing
    v = np.array([[0.188, 0.214, -0.362, 1.0], [0.629, -0.162, -0.362, 1.0]], np.float32)

    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.449, 0.449, -0.449, 0.449, 1.0, 6.887)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -2.5)
        gl.glPolygonMode(getattr(gl, face), gl.GL_LINE)
        gl.glVertexPointer(4, gl.GL_FLOAT, 0, v)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_SHORT, np.array(order, np.uint16))
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        gl.glBegin(gl.GL_TRIANGLES)  # something in the frame either way
        gl.glVertex2f(-0.9, -0.9)
        gl.glVertex2f(-0.5, -0.9)
        gl.glVertex2f(-0.7, -0.5)
        gl.glEnd()

    expected = testing.render_mesa(scene, 48, 48)
    testing.assert_images_match(expected, testing.render_fixedfunc(scene, 48, 48, backend),
                                f"degenerate-{face}-{''.join(map(str, order))}-{backend}",
                                max_off_fraction=0, off_threshold=0, max_mean=1e-9)


@pytest.mark.parametrize("fill,cap", [("GL_LINE", "GL_POLYGON_OFFSET_LINE"),
                                      ("GL_POINT", "GL_POLYGON_OFFSET_POINT")])
@pytest.mark.parametrize("factor,units", [(-1.0, -1.0), (-2.0, 0.0)])
def test_offset_outlines_clipped(backend, fill, cap, factor, units):
    """Offset outlines of a polygon crossing the near plane, the sides and a
    user plane, over the same polygon filled (GL_LESS): Mesa's offset stage
    follows its clip and cull stages, so each triangle of the fan the
    clipper emits is offset by its own depth slope (draw_pipe_offset.c)."""
    def scene(gl, glu):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 9.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -2.2)
        gl.glRotatef(62.0, 1.0, 0.3, 0.0)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (0.8, -0.5, 0.1, 0.9))
        gl.glEnable(gl.GL_CLIP_PLANE0)
        gl.glPointSize(3.0)
        hexagon = [(1.7 * np.cos(a), 1.5 * np.sin(a), 0.1 * np.cos(2 * a))
                   for a in np.linspace(0.3, 0.3 + 2 * np.pi, 6, endpoint=False)]
        for on, color in ((False, (0.2, 0.4, 0.85)), (True, (0.85, 0.8, 0.1))):
            if on:
                gl.glEnable(getattr(gl, cap))
                gl.glPolygonOffset(factor, units)
                gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, fill))
            gl.glColor3f(*color)
            gl.glBegin(gl.GL_POLYGON)
            for v in hexagon:
                gl.glVertex3f(*v)
            gl.glEnd()
    _exact(scene, backend, f"uclip-offset-{fill}-{factor}-{units}", size=64)


@pytest.mark.parametrize("shape", ["corner", "near-far"])
@pytest.mark.parametrize("mode", ["GL_QUADS", "GL_POLYGON", "GL_TRIANGLE_STRIP"])
def test_stippled_clipped_outline(backend, mode, shape):
    """The line stipple on outlines of polygons crossing the clip volume:
    each clipped triangle's outline starts the counter afresh (emit_poly's
    DRAW_PIPE_RESET_STIPPLE) and what it draws counts on into the next
    triangle of its quad or polygon."""
    verts = _order(mode, SHAPES[shape])

    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(1, 0x0F3F)
        _draw(gl, mode, verts)
    _exact(scene, backend, f"uclip-stipple-{mode}-{shape}")
