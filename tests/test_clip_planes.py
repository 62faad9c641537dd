"""User clip planes (GL 2.1 section 2.12) against Mesa, to the bit.

glClipPlane transforms the plane by the inverse modelview at the call;
llvmpipe's draw module clips the clip-space position against the plane
times the inverse projection (fixedfunc/clip.py).  Each scene crosses the
planes it enables with filled polygons, lines and points (and outlines,
and lit, textured and listed geometry), and must come out of fixedfunc as
it comes out of Mesa, on both backends; every Mesa frame is checked to be
clipped (it differs from the same scene with the planes left off), so a
scene the planes miss cannot pass."""
import math

import numpy as np
import pytest

from fixedfunc import capabilities, testing
from test_pyopengl_surface import _outcome, _same_outcomes

import geometry

SIZE = 64
# Planes in object coordinates (a, b, c, d): a x + b y + c z + d >= 0 is kept.
PLANES = [(1.0, 0.3, 0.0, 0.15), (-0.4, 1.0, 0.2, 0.2), (0.3, -0.2, 1.0, 0.1),
          (-1.0, -0.5, 0.3, 0.45), (0.6, 0.9, -0.4, 0.3), (0.1, -1.0, -0.3, 0.35),
          (-0.7, 0.4, 0.8, 0.25), (0.5, 0.5, 0.5, 0.2)]


def _exact(scene, backend, name, size=SIZE, unclipped=None, colors=3):
    """``scene`` on Mesa and fixedfunc, the same to the bit; the Mesa frame
    shows ``colors`` colors at least, and differs from ``unclipped`` (the
    scene without its planes) where given."""
    expected = testing.render_mesa(scene, size, size)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) >= colors, "Mesa's frame is blank"
    if unclipped is not None:
        assert (testing.render_mesa(unclipped, size, size) != expected).any(), \
            "the planes clip nothing in this scene"
    actual = testing.render_fixedfunc(scene, size, size, backend)
    testing.assert_images_match(expected, actual, f"{name}-{backend}", off_threshold=0,
                                max_off_fraction=0.0)


def _view(gl, glu, perspective=True):
    gl.glClearColor(0.1, 0.1, 0.15, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if perspective:
        glu.gluPerspective(50.0, 1.0, 0.5, 10.0)
    else:
        gl.glOrtho(-1.3, 1.3, -1.3, 1.3, -3.0, 3.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    if perspective:
        gl.glTranslatef(0.0, 0.0, -3.0)


def _mixed(gl):
    """A smooth triangle, a quad, crossing lines and a grid of points."""
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex3f(-1.0, -1.0, 0.0)
    gl.glColor3f(0, 1, 0)
    gl.glVertex3f(1.0, -0.8, 0.2)
    gl.glColor3f(0, 0, 1)
    gl.glVertex3f(0.1, 1.0, -0.3)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    for i in range(10):
        gl.glColor3f(1, i / 10, 0.5)
        gl.glVertex3f(-1.2, -1.0 + i * 0.2, 0.3)
        gl.glColor3f(0, 1, i / 10)
        gl.glVertex3f(1.2, -0.9 + i * 0.18, -0.2)
    gl.glEnd()
    gl.glPointSize(2.0)
    gl.glBegin(gl.GL_POINTS)
    for i in range(12):
        for j in range(12):
            gl.glColor3f(i / 12, j / 12, 1)
            gl.glVertex3f(-1.1 + i * 0.2, -1.1 + j * 0.2, 0.4)
    gl.glEnd()


def _planes(gl, indices, enable=True):
    for i in indices:
        gl.glClipPlane(gl.GL_CLIP_PLANE0 + i, PLANES[i])
        if enable:
            gl.glEnable(gl.GL_CLIP_PLANE0 + i)


@pytest.mark.parametrize("plane", range(8))
def test_each_plane_alone(backend, plane):
    """GL_CLIP_PLANE0 .. 5 and GL_CLIP_PLANE0 + 6, + 7 (Mesa has eight)."""
    def scene(gl, glu, on=True):
        _view(gl, glu)
        gl.glRotatef(25.0, 0.3, 1.0, 0.2)
        _planes(gl, [plane], on)
        _mixed(gl)
    _exact(scene, backend, f"plane{plane}", unclipped=lambda gl, glu: scene(gl, glu, False))


@pytest.mark.parametrize("perspective", [True, False], ids=["frustum", "ortho"])
def test_several_planes(backend, perspective):
    def scene(gl, glu, on=True):
        _view(gl, glu, perspective)
        _planes(gl, [0, 2, 4, 7], on)
        gl.glRotatef(-30.0, 1.0, 0.2, 0.0)
        _mixed(gl)
    _exact(scene, backend, "several", unclipped=lambda gl, glu: scene(gl, glu, False))


def test_planes_set_under_different_modelviews(backend):
    """Each plane keeps the modelview of its glClipPlane; the geometry is
    drawn under others, in one frame, also after a projection change (the
    clip-space planes are formed again)."""
    def scene(gl, glu):
        _view(gl, glu)
        gl.glPushMatrix()
        gl.glRotatef(40.0, 0.0, 0.0, 1.0)
        gl.glTranslatef(0.2, -0.1, 0.3)
        gl.glClipPlane(gl.GL_CLIP_PLANE1, (1.0, 0.0, 0.0, 0.0))
        gl.glPopMatrix()
        gl.glPushMatrix()
        gl.glScalef(1.5, 0.7, 2.0)
        gl.glRotatef(-70.0, 1.0, 1.0, 0.0)
        gl.glClipPlane(gl.GL_CLIP_PLANE3, (0.0, 1.0, 0.2, 0.1))
        gl.glPopMatrix()
        gl.glEnable(gl.GL_CLIP_PLANE1)
        gl.glEnable(gl.GL_CLIP_PLANE3)
        for angle in (0.0, 35.0, 80.0):
            gl.glPushMatrix()
            gl.glRotatef(angle, 0.2, 1.0, 0.4)
            gl.glScalef(0.7, 0.7, 0.7)
            _mixed(gl)
            gl.glPopMatrix()
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-0.4, 0.5, -0.5, 0.4, 1.0, 8.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.3, 0.0, 0.0)
        _mixed(gl)
    _exact(scene, backend, "modelviews")


def test_projection_change_inside_a_batch(backend):
    """Draws under two projections in one batch: each is clipped by the
    plane formed with its own projection."""
    def scene(gl, glu):
        _view(gl, glu)
        _planes(gl, [0, 5])
        for k in range(3):
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            glu.gluPerspective(40.0 + 15.0 * k, 1.0, 0.5, 10.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glColor3f(1, 0.2 * k, 0)
            gl.glVertex3f(-1.0 + 0.4 * k, -1.0, 0.0)
            gl.glColor3f(0, 1, 0.3 * k)
            gl.glVertex3f(0.2 + 0.4 * k, -0.6, 0.0)
            gl.glColor3f(0.3, 0, 1)
            gl.glVertex3f(-0.3 + 0.4 * k, 0.9, 0.0)
            gl.glEnd()
    _exact(scene, backend, "projections")


def test_two_sided_lighting(backend):
    """A lit sphere cut open by two planes: the inside (back faces) shows
    through the cut with the back material (GL_LIGHT_MODEL_TWO_SIDE)."""
    def scene(gl, glu, on=True):
        _view(gl, glu)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.5, 2.0, 0.0))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.5, 0.2, 1.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.5, 0.9, 1.0))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30.0)
        gl.glRotatef(30.0, 1.0, 0.4, 0.0)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (0.0, -1.0, 0.3, 0.2))
        gl.glClipPlane(gl.GL_CLIP_PLANE2, (-1.0, 0.2, -0.4, 0.3))
        if on:
            gl.glEnable(gl.GL_CLIP_PLANE0)
            gl.glEnable(gl.GL_CLIP_PLANE2)
        geometry.sphere(gl, radius=1.0)
    _exact(scene, backend, "two-sided", unclipped=lambda gl, glu: scene(gl, glu, False))


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT", "GL_LINE/GL_FILL"])
def test_two_sided_lighting_unfilled(backend, mode):
    """The same cut sphere outlined: the unfilled pass clips each polygon
    against the user planes after the volume's, and draws the edges along
    them (also with the back faces filled: the passes in Mesa's order)."""
    def scene(gl, glu):
        _view(gl, glu)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.5, 0.9, 1.0))
        front, _, back = mode.partition("/")
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, front))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, back or front))
        gl.glRotatef(30.0, 1.0, 0.4, 0.0)
        _planes(gl, [0, 6])
        geometry.sphere(gl, radius=1.0, stacks=8, slices=10)
    _exact(scene, backend, f"two-sided-{mode}")


def _checker(gl):
    tex = np.zeros((8, 8, 3), np.uint8)
    tex[(np.indices((8, 8)).sum(axis=0) % 2) == 0] = (230, 200, 40)
    tex[(np.indices((8, 8)).sum(axis=0) % 2) == 1] = (40, 90, 210)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    tex)
    gl.glEnable(gl.GL_TEXTURE_2D)


def test_texturing(backend):
    """A textured, lit grid crossing two planes: the clipper's new vertices
    carry interpolated texture coordinates."""
    def scene(gl, glu):
        _view(gl, glu)
        _checker(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glRotatef(-35.0, 1.0, 0.0, 0.0)
        _planes(gl, [1, 3])
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for i in range(7):
            x = -1.2 + 0.4 * i
            gl.glNormal3f(0.0, 0.0, 1.0)
            gl.glTexCoord2f(i / 3.0, 0.0)
            gl.glVertex3f(x, -1.0, 0.0)
            gl.glTexCoord2f(i / 3.0, 2.0)
            gl.glVertex3f(x, 1.0, 0.0)
        gl.glEnd()
    _exact(scene, backend, "textured")


def test_texgen_and_unfilled_texturing(backend):
    """Eye-linear texgen on clipped geometry, filled and outlined."""
    def scene(gl, glu):
        _view(gl, glu)
        _checker(gl)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
        gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        _planes(gl, [2, 4])
        gl.glRotatef(20.0, 0.0, 1.0, 0.0)
        geometry.plane(gl, n=4, size=1.1)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glTranslatef(0.0, 0.0, 0.4)
        geometry.plane(gl, n=3, size=1.0)
    _exact(scene, backend, "texgen")


PRIMITIVES = ["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
              "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]


@pytest.mark.parametrize("mode", ["GL_FILL", "GL_LINE", "GL_POINT"])
def test_every_primitive(backend, mode):
    """Every primitive, each polygon mode, flat and smooth, crossing two
    planes; one smooth ring of each primitive."""
    def scene(gl, glu):
        rng = np.random.default_rng(11)
        _view(gl, glu, perspective=False)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glPointSize(3.0)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 0.75))
        gl.glClipPlane(gl.GL_CLIP_PLANE1, (-0.4, 1.0, 0.2, 0.7))
        gl.glEnable(gl.GL_CLIP_PLANE0)
        gl.glEnable(gl.GL_CLIP_PLANE1)
        for k, prim in enumerate(PRIMITIVES):
            gl.glShadeModel(gl.GL_FLAT if k % 3 == 2 else gl.GL_SMOOTH)
            gl.glBegin(getattr(gl, prim))
            cx, cy = -0.9 + 0.6 * (k % 4), -0.9 + 0.6 * (k // 4)
            for j in range(8):
                a = 2 * math.pi * j / 8
                gl.glColor3f(*rng.uniform(0.2, 1.0, 3))
                gl.glVertex3f(cx + 0.45 * math.cos(a), cy + 0.45 * math.sin(a), 0.2 * (j % 3))
            gl.glEnd()
    _exact(scene, backend, f"primitives-{mode}")


@pytest.mark.parametrize("how", ["immediate", "glDrawArrays", "list"])
@pytest.mark.parametrize("prim", ["GL_QUADS", "GL_QUAD_STRIP"])
def test_quads_crossing_only_a_user_plane(backend, prim, how):
    """A vertex outside a user plane sends its chunk through llvmpipe's
    draw pipeline, which splits smooth quads provoking-last, as one outside
    the clip volume does (vertexdata.py): the diagonal shows in the colors."""
    quad = [(-1.0, -1.0), (1.0, -0.9), (0.9, 1.0), (-1.1, 0.8)]
    strip = [(-1.0, -1.0), (-1.1, 0.9), (0.2, -0.9), (0.1, 1.0), (1.1, -1.0), (1.0, 1.1)]
    points = np.array(quad if prim == "GL_QUADS" else strip, np.float32)
    colors = np.array([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1), (1, 0, 1), (0, 1, 1)],
                      np.float32)[:len(points)]

    def scene(gl, glu, on=True):
        _view(gl, glu, perspective=False)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.2, 0.0, 0.3))
        if on:
            gl.glEnable(gl.GL_CLIP_PLANE0)
        mode = getattr(gl, prim)
        if how == "glDrawArrays":
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_COLOR_ARRAY)
            gl.glVertexPointer(2, gl.GL_FLOAT, 0, points)
            gl.glColorPointer(3, gl.GL_FLOAT, 0, colors)
            gl.glDrawArrays(mode, 0, len(points))
            return
        if how == "list":
            gl.glNewList(1, gl.GL_COMPILE)
        gl.glBegin(mode)
        for c, p in zip(colors, points):
            gl.glColor3f(*c)
            gl.glVertex2f(*p)
        gl.glEnd()
        if how == "list":
            gl.glEndList()
            gl.glCallList(1)
    _exact(scene, backend, f"quads-{prim}-{how}", unclipped=lambda gl, glu: scene(gl, glu, False))


@pytest.mark.skipif("GL_POINT_SPRITE" in capabilities.HELD_CAPS,
                    reason="point sprites are not rendered yet (rasterization.py)")
def test_point_sprites(backend):
    """Points core GL rasterizes itself (GL_POINT_SPRITE) are culled whole
    by the clip mask's sign, as the legacy points are: the vertex stage
    hands the core clipper the mask's sum (a fused multiply-add chain),
    not the clipper's distance; a point on the boundary shows which."""
    def scene(gl, glu, on=True):
        _view(gl, glu)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 0.15))
        gl.glClipPlane(gl.GL_CLIP_PLANE1, (-0.4, 1.0, 0.2, 0.2))
        if on:
            gl.glEnable(gl.GL_CLIP_PLANE0)
            gl.glEnable(gl.GL_CLIP_PLANE1)
        gl.glPointSize(6.0)
        gl.glEnable(gl.GL_POINT_SPRITE)
        gl.glBegin(gl.GL_POINTS)
        for i in range(12):
            for j in range(12):
                gl.glColor3f(i / 12, j / 12, 1)
                gl.glVertex3f(-1.1 + i * 0.2, -1.1 + j * 0.2, 0.4)
        gl.glEnd()
    _exact(scene, backend, "sprites", unclipped=lambda gl, glu: scene(gl, glu, False))


def test_smooth_points(backend):
    """Smooth points (the aapoint geometry stage) are culled whole by the
    user planes' bits of the clip mask too (fixedfunc drew them all: fuzz
    seed 1014), with an unnamed plane (GL_CLIP_PLANE0 + 6) among them."""
    def scene(gl, glu, on=True):
        _view(gl, glu)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 0.15))
        gl.glClipPlane(gl.GL_CLIP_PLANE0 + 6, (-0.4, 1.0, 0.2, 0.2))
        if on:
            gl.glEnable(gl.GL_CLIP_PLANE0)
            gl.glEnable(gl.GL_CLIP_PLANE0 + 6)
        gl.glPointSize(3.0)
        gl.glEnable(gl.GL_POINT_SMOOTH)
        gl.glBegin(gl.GL_POINTS)
        for i in range(12):
            for j in range(12):
                gl.glColor3f(i / 12, j / 12, 1)
                gl.glVertex3f(-1.1 + i * 0.2, -1.1 + j * 0.2, 0.4)
        gl.glEnd()
    _exact(scene, backend, "smooth-points", unclipped=lambda gl, glu: scene(gl, glu, False))


def test_stippled_lines_crossing_a_plane(backend):
    """Mesa clips the line first (draw_pipe_clip.c do_clip_line), then
    stipples what is left from its new start (stipple_geometry.glsl)."""
    def scene(gl, glu):
        _view(gl, glu)
        _planes(gl, [0, 1])
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x3F07)
        gl.glBegin(gl.GL_LINES)
        for i in range(10):
            gl.glColor3f(1, i / 10, 0.5)
            gl.glVertex3f(-1.2, -1.0 + i * 0.2, 0.3)
            gl.glColor3f(0, 1, i / 10)
            gl.glVertex3f(1.2, -0.9 + i * 0.18, -0.2)
        gl.glEnd()
    _exact(scene, backend, "stippled")


def test_display_lists(backend):
    """glClipPlane and the enables compiled into lists (the plane is
    transformed by the modelview in force when the list runs)."""
    def scene(gl, glu):
        _view(gl, glu)
        planes = gl.glGenLists(2)
        gl.glNewList(planes, gl.GL_COMPILE)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, PLANES[0])
        gl.glClipPlane(gl.GL_CLIP_PLANE0 + 7, PLANES[7])
        gl.glEnable(gl.GL_CLIP_PLANE0)
        gl.glEnable(gl.GL_CLIP_PLANE0 + 7)
        gl.glEndList()
        gl.glNewList(planes + 1, gl.GL_COMPILE_AND_EXECUTE)
        _mixed(gl)
        gl.glEndList()
        gl.glRotatef(50.0, 0.0, 0.0, 1.0)
        gl.glCallList(planes)
        gl.glRotatef(-80.0, 0.0, 0.0, 1.0)
        gl.glTranslatef(0.2, 0.1, -0.5)
        gl.glCallList(planes + 1)
    _exact(scene, backend, "lists")


@pytest.mark.parametrize("draw", ["glDrawArrays", "glDrawElements"])
def test_vertex_arrays(backend, draw):
    rng = np.random.default_rng(5)
    vertices = rng.uniform(-1.2, 1.2, (24, 3)).astype(np.float32)
    colors = rng.uniform(0.2, 1.0, (24, 3)).astype(np.float32)

    def scene(gl, glu):
        _view(gl, glu)
        _planes(gl, [3, 6])
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, colors)
        for prim, first, count in (("GL_TRIANGLES", 0, 12), ("GL_LINE_STRIP", 12, 8),
                                   ("GL_POINTS", 16, 8)):
            if draw == "glDrawArrays":
                gl.glDrawArrays(getattr(gl, prim), first, count)
            else:
                indices = np.arange(first, first + count, dtype=np.uint32)[::-1].copy()
                gl.glDrawElements(getattr(gl, prim), count, gl.GL_UNSIGNED_INT, indices)
    _exact(scene, backend, f"arrays-{draw}")


def test_push_pop_transform_bit(backend):
    """glPopAttrib(GL_TRANSFORM_BIT) brings the eye planes and the enables
    back.  Mesa does not form the clip-space plane of a plane that stays
    enabled again (attrib.c copies the eye plane only): it keeps clipping
    with the plane set inside the push until the projection changes."""
    def scene(gl, glu):
        _view(gl, glu)
        _planes(gl, [0, 1])
        gl.glPushAttrib(gl.GL_TRANSFORM_BIT)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (-1.0, 0.2, 0.0, 0.3))
        gl.glDisable(gl.GL_CLIP_PLANE1)
        gl.glClipPlane(gl.GL_CLIP_PLANE1, (0.0, -1.0, 0.0, 0.0))
        _planes(gl, [5])
        _mixed(gl)
        gl.glPopAttrib()
        gl.glTranslatef(0.3, 0.2, -0.4)
        _mixed(gl)  # plane 0 still the one set inside; plane 1 restored; no plane 5
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glTranslatef(0.05, 0.0, 0.0)  # (now plane 0 is formed from its eye plane again)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glRotatef(30.0, 0.0, 0.0, 1.0)
        _mixed(gl)
    _exact(scene, backend, "push-pop")


def test_raster_position(backend):
    """glRasterPos outside an enabled plane is invalid: its bitmap is not
    drawn (rastpos.c userclip_point); inside, it is."""
    bits = np.full(16 * 4, 0xFF, np.uint8)  # (rows of 2 bytes, padded to 4)

    def scene(gl, glu, on=True):
        _view(gl, glu, perspective=False)
        gl.glClipPlane(gl.GL_CLIP_PLANE4, (1.0, 0.0, 0.0, 0.0))
        if on:
            gl.glEnable(gl.GL_CLIP_PLANE4)
        gl.glColor3f(1.0, 0.8, 0.2)
        for x in (-0.8, -0.3, -0.01, 0.01, 0.4, 0.9):
            gl.glRasterPos2f(x, 0.1 * (x + 1))
            gl.glBitmap(16, 16, 0, 0, 0, 0, bits)
    _exact(scene, backend, "rasterpos", colors=2,
           unclipped=lambda gl, glu: scene(gl, glu, False))


# -- the calls: values, queries and errors ---------------------------------------------
def test_get_clip_plane_and_queries(backend):
    def fn(gl, glu):
        out = {"max": gl.glGetIntegerv(gl.GL_MAX_CLIP_PLANES),
               "default": gl.glGetClipPlane(gl.GL_CLIP_PLANE3)}
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glRotatef(33.0, 0.2, 1.0, 0.5)
        gl.glTranslatef(0.3, -1.25, 2.0)
        gl.glScalef(1.0, 3.0, 0.5)
        for i in range(8):
            gl.glClipPlane(gl.GL_CLIP_PLANE0 + i, PLANES[i])
        gl.glClipPlane(gl.GL_CLIP_PLANE2, np.array([1e-3, 2.5, -7.25, 1.0 / 3.0]))
        gl.glClipPlane(gl.GL_CLIP_PLANE5, [0, 0, 1, 1])  # (integers)
        gl.glLoadIdentity()
        gl.glFrustum(-1, 1, -1, 1, 1, 3)  # (singular-free, perspective: not read back)
        for i in range(8):
            value = gl.glGetClipPlane(gl.GL_CLIP_PLANE0 + i)
            out[i] = (value, value.dtype, value.shape)
            out[i, "enabled"] = (gl.glIsEnabled(gl.GL_CLIP_PLANE0 + i),
                                 gl.glGetBooleanv(gl.GL_CLIP_PLANE0 + i))
        gl.glEnable(gl.GL_CLIP_PLANE2)
        gl.glEnable(gl.GL_CLIP_PLANE0 + 7)
        out["on"] = [(gl.glIsEnabled(gl.GL_CLIP_PLANE0 + i),
                      gl.glGetIntegerv(gl.GL_CLIP_PLANE0 + i)) for i in range(8)]
        into = np.zeros(4, np.float64)
        gl.glGetClipPlane(gl.GL_CLIP_PLANE2, into)
        out["into"] = into
        return out
    expected = testing.run_mesa(fn)
    actual = testing.run_fixedfunc(fn, backend)
    for key in expected:
        e, a = expected[key], actual[key]
        if isinstance(e, tuple) and len(e) == 3 and isinstance(e[0], np.ndarray):
            assert e[1] == a[1] and e[2] == a[2], key
            np.testing.assert_array_equal(e[0], a[0], err_msg=str(key))
        elif isinstance(e, np.ndarray):
            assert e.dtype == a.dtype, key
            np.testing.assert_array_equal(e, a, err_msg=str(key))
        else:
            assert str(e) == str(a), key
    assert not (expected[2][0] == 0).all()


def test_argument_forms(backend):
    """glClipPlane takes what PyOpenGL's GLdouble array takes."""
    def fn(gl, glu):
        import ctypes
        forms = [[1, 2, 3, 4], (0.1, 0.2, 0.3, 0.4), np.array([0.5, -1.5, 2.25, 1e-7], np.float32),
                 np.array([[1.0, 2.0], [3.0, 4.0]]), (ctypes.c_double * 4)(0.3, 0.6, 0.9, 1.2),
                 np.array([3, 2, 1, 0], np.int32)]
        out = {}
        for k, form in enumerate(forms):
            gl.glClipPlane(gl.GL_CLIP_PLANE2, form)
            out[k] = tuple(float(v) for v in gl.glGetClipPlane(gl.GL_CLIP_PLANE2))
        return out
    _same_outcomes(testing.run_mesa(fn), testing.run_fixedfunc(fn, backend))


def test_errors(backend):
    def fn(gl, glu):
        out = {}
        for p in (gl.GL_CLIP_PLANE0 - 1, gl.GL_CLIP_PLANE0 + 8, gl.GL_LIGHT0, 0):
            out[p, "set"] = _outcome(lambda: gl.glClipPlane(p, (1.0, 2.0, 3.0, 4.0)))
            out[p, "get"] = _outcome(lambda: gl.glGetClipPlane(p))
            out[p, "enable"] = _outcome(lambda: gl.glEnable(p))
            out[p, "is"] = _outcome(lambda: gl.glIsEnabled(p))
        gl.glBegin(gl.GL_TRIANGLES)
        out["inside-set"] = _outcome(lambda: gl.glClipPlane(gl.GL_CLIP_PLANE1, (1, 0, 0, 0)))
        out["inside-set-end"] = _outcome(gl.glEnd)
        out["after-inside"] = _outcome(lambda: gl.glGetClipPlane(gl.GL_CLIP_PLANE1))
        gl.glBegin(gl.GL_TRIANGLES)
        out["inside-get"] = _outcome(lambda: gl.glGetClipPlane(gl.GL_CLIP_PLANE1))
        out["inside-get-end"] = _outcome(gl.glEnd)
        out["after"] = _outcome(lambda: gl.glGetError())
        return out
    _same_outcomes(testing.run_mesa(fn), testing.run_fixedfunc(fn, backend))


def test_attribs_and_lists_state(backend):
    """glPushAttrib(GL_TRANSFORM_BIT) saves the planes and their enables,
    GL_ENABLE_BIT only the enables; a list records glClipPlane with its
    plane as GLfloat and runs it under the modelview in force then."""
    def fn(gl, glu):
        out = {}
        gl.glClipPlane(gl.GL_CLIP_PLANE1, (1.0, 2.0, 3.0, 4.0))
        gl.glEnable(gl.GL_CLIP_PLANE1)
        for bit in ("GL_TRANSFORM_BIT", "GL_ENABLE_BIT", "GL_LIGHTING_BIT"):
            gl.glPushAttrib(getattr(gl, bit))
            gl.glRotatef(90.0, 0.0, 0.0, 1.0)
            gl.glClipPlane(gl.GL_CLIP_PLANE1, (0.5, 0.25, 0.125, 0.1))
            gl.glClipPlane(gl.GL_CLIP_PLANE0 + 6, (0.5, -0.25, 0.0, 1.0))
            gl.glDisable(gl.GL_CLIP_PLANE1)
            gl.glEnable(gl.GL_CLIP_PLANE0 + 6)
            gl.glPopAttrib()
            gl.glLoadIdentity()
            for i in (1, 6):
                out[bit, i] = tuple(float(v) for v in gl.glGetClipPlane(gl.GL_CLIP_PLANE0 + i))
                out[bit, i, "on"] = gl.glIsEnabled(gl.GL_CLIP_PLANE0 + i)
            gl.glClipPlane(gl.GL_CLIP_PLANE1, (1.0, 2.0, 3.0, 4.0))
            gl.glClipPlane(gl.GL_CLIP_PLANE0 + 6, (0.0, 0.0, 0.0, 0.0))
            gl.glEnable(gl.GL_CLIP_PLANE1)
            gl.glDisable(gl.GL_CLIP_PLANE0 + 6)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glClipPlane(gl.GL_CLIP_PLANE3, (0.1, 1.0 / 3.0, -2.0 / 7.0, 1e-9))
        gl.glEndList()
        out["compiled"] = tuple(float(v) for v in gl.glGetClipPlane(gl.GL_CLIP_PLANE3))
        gl.glScalef(2.0, 4.0, 0.5)
        gl.glCallList(name)
        out["called"] = tuple(float(v) for v in gl.glGetClipPlane(gl.GL_CLIP_PLANE3))
        gl.glLoadIdentity()
        gl.glNewList(name, gl.GL_COMPILE_AND_EXECUTE)
        gl.glClipPlane(gl.GL_CLIP_PLANE4, (0.1, 1.0 / 3.0, -2.0 / 7.0, 1e-9))
        gl.glEndList()
        out["executed"] = tuple(float(v) for v in gl.glGetClipPlane(gl.GL_CLIP_PLANE4))
        return out
    expected = testing.run_mesa(fn)
    _same_outcomes(expected, testing.run_fixedfunc(fn, backend))
    assert expected["GL_TRANSFORM_BIT", 1] == (1.0, 2.0, 3.0, 4.0)
    assert expected["GL_ENABLE_BIT", 1, "on"] == 1
    assert expected["GL_ENABLE_BIT", 1] != (1.0, 2.0, 3.0, 4.0)


def test_enable_renders_without_a_warning(backend):
    import warnings

    def fn(gl, glu):
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            for i in range(8):
                gl.glEnable(gl.GL_CLIP_PLANE0 + i)
        return True
    assert testing.run_fixedfunc(fn, backend)


# -- user GLSL programs ---------------------------------------------------------------------
_VS = """
varying vec4 v_color;
void main() {
    gl_Position = ftransform();
    v_color = gl_Color;
%s
}
"""
_FS = """
varying vec4 v_color;
void main() { gl_FragColor = v_color; }
"""


@pytest.mark.parametrize("clip_vertex", [
    "    gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex;",
    "    gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex + vec4(0.3, 0.0, 0.0, 0.0);",
    ""], ids=["eye", "moved", "none"])
@pytest.mark.parametrize("mode", ["GL_FILL", "GL_LINE", "GL_POINT"])
def test_glsl_clip_vertex(backend, clip_vertex, mode):
    """A GLSL 1.10 program: Mesa tests the eye-space planes against its
    gl_ClipVertex, or against gl_Position where it writes none (the planes
    are then in eye space, the position in clip space); outlined polygons
    too (the unfilled pass's clipper interpolates gl_ClipVertex)."""

    def scene(gl, glu):
        _view(gl, glu)
        _planes(gl, [0, 6])
        program = gl.glCreateProgram()
        for kind, src in ((gl.GL_VERTEX_SHADER, _VS % clip_vertex), (gl.GL_FRAGMENT_SHADER, _FS)):
            shader = gl.glCreateShader(kind)
            gl.glShaderSource(shader, src)
            gl.glCompileShader(shader)
            gl.glAttachShader(program, shader)
        gl.glLinkProgram(program)
        gl.glUseProgram(program)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glRotatef(20.0, 0.0, 1.0, 0.3)
        _mixed(gl)
        gl.glUseProgram(0)
    _exact(scene, backend, "glsl")


def test_glsl_clip_plane_uniform(backend):
    """gl_ClipPlane[i] reads the eye-space plane (EyeUserPlane)."""
    def scene(gl, glu):
        _view(gl, glu)
        gl.glRotatef(30.0, 1.0, 0.0, 0.0)
        _planes(gl, [2, 7], enable=False)
        vs = ("varying vec4 v_color;\nvoid main() {\n    gl_Position = ftransform();\n"
              "    v_color = abs(vec4(gl_ClipPlane[2].xyz, 1.0)) * 0.5 + "
              "abs(gl_ClipPlane[7]) * 0.25;\n}\n")
        program = gl.glCreateProgram()
        for kind, src in ((gl.GL_VERTEX_SHADER, vs), (gl.GL_FRAGMENT_SHADER, _FS)):
            shader = gl.glCreateShader(kind)
            gl.glShaderSource(shader, src)
            gl.glCompileShader(shader)
            gl.glAttachShader(program, shader)
        gl.glLinkProgram(program)
        gl.glUseProgram(program)
        _mixed(gl)
        gl.glUseProgram(0)
    _exact(scene, backend, "glsl-uniform", colors=2)


def _depths(scene, size=48):
    """``scene`` run on a fresh context; its depth buffer, read as GLuint."""
    def run(gl, glu):
        if gl.__name__.startswith("OpenGL"):
            testing._prepare_mesa(gl, size, size)
        scene(gl, glu)
        return np.asarray(gl.glReadPixels(0, 0, size, size, gl.GL_DEPTH_COMPONENT,
                                          gl.GL_UNSIGNED_INT)).reshape(size, size)
    return run


@pytest.mark.parametrize("projective", [False, True], ids=["affine", "projective"])
def test_depth_of_a_polygon_cut_only_by_a_user_plane(backend, projective):
    """A triangle inside the clip volume that a user plane cuts: the
    vertices the draw module's clipper makes (draw_pipe_clip.c interp: the
    clip position at t, its window z in C) take Mesa's depths to the bit,
    with w varying over the triangle or not (fuzz seed 5, reduced).  Where
    a clip-volume plane cuts the same triangle first they do not yet
    (README)."""
    def scene(gl, glu, on=True):
        gl.glClipPlane(gl.GL_CLIP_PLANE5, [-0.161, 0.768, -0.55, 0.421])
        if on:
            gl.glEnable(gl.GL_CLIP_PLANE5)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glScalef(0.967, 0.8, 1.4)
        gl.glScalef(1.119, 1.1, 0.712)
        gl.glRotatef(-8.3, -0.6, -0.734, 0.182)
        if projective:
            gl.glMultMatrixf([0.953, -0.07, 0.167, 0.016, -0.07, 1.151, 0.026, -0.028,
                              0.191, -0.003, 0.992, 0.083, 0.096, -0.08, -0.1, 1.0])
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1.0, 0.5, 0.25)
        gl.glVertex3f(-0.046, -0.834, -0.018)
        gl.glVertex3f(-0.26, 0.212, -0.074)
        gl.glVertex3f(-0.1, -0.3, -0.1)
        gl.glEnd()
    expected = testing.run_mesa(_depths(scene), 48, 48)
    unclipped = testing.run_mesa(_depths(lambda gl, glu: scene(gl, glu, False)), 48, 48)
    assert (expected != 0xFFFFFFFF).sum() >= 8, "Mesa drew nothing"
    assert (expected != unclipped).any(), "the plane cuts nothing"
    assert (expected[expected != 0xFFFFFFFF] >> 8 != 0xFFFFFF).all()
    actual = testing.run_fixedfunc(_depths(scene), backend, 48, 48)
    np.testing.assert_array_equal(actual, expected)


@pytest.mark.parametrize("mode", ["GL_POINT", "GL_LINE"])
@pytest.mark.parametrize("how", ["current", "per_vertex", "list", "list_flag_array",
                                 "stray_vertex", "after_primitive"])
def test_false_edge_flag_and_a_user_plane(backend, mode, how):
    """A triangle drawn unfilled with its edge flags false, cut by a user
    plane: the clipper's vertex where an edge leaves the plane starts an
    edge along it, drawn (a point, a line) when the flag is per vertex (set
    inside glBegin/glEnd, or by an edge flag array compiled into a list); a
    false flag that is only the current value culls the unfilled faces
    whole in Mesa (st edgeflag_culls_prims), the clipper's edge with them
    (fuzz seed 6139), for a display list's triangle too (its vertex store
    holds no edge flag: fuzz seed 91060).  vbo_exec's vertex format decides
    "per vertex": a glEdgeFlag outside glBegin/glEnd enters it, and glBegin
    drops it only from a format without a position, so a glVertex outside
    glBegin/glEnd after it (fuzz seed 81360), or a primitive before it with
    no state change between, makes the flag vertex data.  A filled quad in
    a corner keeps the frame from being blank."""
    def scene(gl, glu, cut=True):
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-1.0, -1.0), (-0.6, -1.0), (-0.6, -0.6), (-1.0, -0.6)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, mode))
        if how not in ("per_vertex", "after_primitive"):
            gl.glEdgeFlag(0)
        if how == "stray_vertex":
            gl.glVertex3f(0.5, 0.5, 0.0)  # (outside glBegin/glEnd: draws nothing)
        gl.glClipPlane(gl.GL_CLIP_PLANE4, [-0.172, 0.508, 0.043, -0.115])
        if cut:
            gl.glEnable(gl.GL_CLIP_PLANE4)
        if how == "after_primitive":
            gl.glBegin(gl.GL_POINTS)
            gl.glVertex3f(3.0, 3.0, 0.0)  # (outside the view)
            gl.glEnd()
            gl.glEdgeFlag(0)
        corners = [(-0.084, -0.515, 0.536), (0.247, 0.55, -0.033), (-0.097, -0.059, -0.257)]
        if how.startswith("list"):
            gl.glNewList(1, gl.GL_COMPILE)
        if how == "list_flag_array":
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
            gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.array(corners, np.float32))
            gl.glEdgeFlagPointer(0, np.zeros(3, np.uint8))
            gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        else:
            gl.glBegin(gl.GL_TRIANGLES)
            if how == "per_vertex":
                gl.glEdgeFlag(0)
            for corner in corners:
                gl.glVertex3f(*corner)
            gl.glEnd()
        if how.startswith("list"):
            gl.glEndList()
            gl.glCallList(1)
    expected = testing.render_mesa(scene, 48, 48)
    corner = testing.render_mesa(lambda gl, glu: scene(gl, glu, False), 48, 48)
    drawn = how in ("per_vertex", "list_flag_array", "stray_vertex", "after_primitive")
    assert (expected != corner).any() == drawn, "the clipper's edge is drawn where expected"
    assert expected.any(), "Mesa's frame is blank"
    actual = testing.render_fixedfunc(scene, 48, 48, backend)
    testing.assert_images_match(expected, actual, f"edge-flag-{mode}-{how}-{backend}",
                                off_threshold=0, max_off_fraction=0.0)
