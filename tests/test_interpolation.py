"""Colors under a perspective projection, exact against Mesa.

Mesa's fixed-function fragment program interpolates the primary color only
when it is a *varying* input of the draw (ff_fragment_shader.c
filter_fp_input_mask): with lighting on, with a color array enabled, or in
immediate mode when glColor put the color into vbo_exec's vertex format (a
glColor between glBegin and glEnd, or before a glBegin that follows a
primitive with no state change between them).  Otherwise it reads the
current color as a constant (get_gl_Color -> STATE_CURRENT_ATTRIB_MAYBE_
VP_CLAMPED), and a perspective-correct interpolation of that same color at
every vertex can land an ulp off it: 0.5 * 255 = 127.5 is then 127 or 128.

Every scene here has a 0.5 component and a frustum, so the two ways differ
visibly (test_scenes_sit_on_the_rounding_boundary shows that they do).
"""
import math
import warnings

import numpy as np
import pytest

from fixedfunc import testing
from fixedfunc.state import NotEmulatedWarning

COLOR = (0.981, 0.5, 0.876)
TRIANGLE = [(-0.539, -0.509), (-0.539, 0.471), (-0.174, -0.642)]


def _frustum(gl, angle=-61.0):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-0.402, 0.402, -0.402, 0.402, 1.0, 7.057)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.0, 0.0, -2.5)
    gl.glRotatef(angle, -0.391, 0.196, 0.289)


def _strip(n=10):
    return [(-0.8 + 0.18 * (i // 2), -0.6 if i % 2 else 0.6) for i in range(n)]


def _fan():
    return [(0.0, 0.0)] + [(0.8 * math.cos(math.radians(15 + 40 * k)),
                            0.8 * math.sin(math.radians(15 + 40 * k))) for k in range(7)]


SHAPES = {
    "GL_TRIANGLES": TRIANGLE + [(0.2, -0.5), (0.7, -0.4), (0.4, 0.6)],
    "GL_TRIANGLE_STRIP": _strip(),
    "GL_TRIANGLE_FAN": _fan(),
    "GL_QUADS": [(-0.8, -0.8), (-0.1, -0.7), (-0.2, -0.1), (-0.7, -0.2),
                 (0.1, 0.1), (0.8, 0.2), (0.7, 0.8), (0.2, 0.7)],
    "GL_QUAD_STRIP": _strip(),
    "GL_POLYGON": [(0.7 * math.cos(math.radians(90 + 60 * k)),
                    0.7 * math.sin(math.radians(90 + 60 * k))) for k in range(6)],
    "GL_LINE_LOOP": _fan()[1:],
    "GL_POINTS": [(x * 0.13 - 0.8, y * 0.13 - 0.8) for x in range(13) for y in range(13)],
}


def _shape(gl, mode, color_inside=False):
    gl.glBegin(getattr(gl, mode))
    if color_inside:
        gl.glColor3d(*COLOR)
    for v in SHAPES[mode]:
        gl.glVertex2f(*v)
    gl.glEnd()


@pytest.fixture
def exact(backend, request):
    """exact(scene): Mesa's frame and fixedfunc's, every channel equal."""
    def run(scene, size=48):
        name = request.node.name.replace("/", "_")
        testing.check_scene(scene, size, size, backend, name=name,
                            off_threshold=0, max_off_fraction=0.0)
    return run


def _colors(img):
    return {tuple(int(c) for c in px) for px in img.reshape(-1, 4) if px[:3].any()}


def test_scenes_sit_on_the_rounding_boundary():
    """The same triangle, its color given inside and outside glBegin: Mesa
    interpolates the one (127 and 128 in green) and not the other (128)."""
    def outside(gl, glu):
        _frustum(gl)
        gl.glColor3d(*COLOR)
        _shape(gl, "GL_TRIANGLES")

    def inside(gl, glu):
        _frustum(gl)
        _shape(gl, "GL_TRIANGLES", color_inside=True)

    assert _colors(testing.render_mesa(outside, 48, 48)) == {(250, 128, 223, 255)}
    assert {c[1] for c in _colors(testing.render_mesa(inside, 48, 48))} == {127, 128}


@pytest.mark.parametrize("mode", sorted(SHAPES))
def test_current_color_is_not_interpolated(exact, mode):
    def scene(gl, glu):
        _frustum(gl)
        gl.glColor3d(*COLOR)
        _shape(gl, mode)
    exact(scene)


@pytest.mark.parametrize("mode", sorted(SHAPES))
def test_color_inside_begin_is_interpolated(exact, mode):
    def scene(gl, glu):
        _frustum(gl)
        _shape(gl, mode, color_inside=True)
    exact(scene)


def test_color_stays_varying_until_a_flush(exact):
    """glColor after a primitive, with no state change before the next
    glBegin, keeps the color in vbo_exec's vertex format: interpolated."""
    def scene(gl, glu):
        _frustum(gl)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(5.0, 5.0)
        gl.glEnd()
        gl.glColor3d(*COLOR)
        _shape(gl, "GL_TRIANGLES")
    exact(scene)


def test_color_inside_a_primitive_of_another_class_stays_varying(exact):
    """glColor inside glBegin(GL_POINTS)/glEnd, then triangles with no
    state change between: the points are drawn first (another primitive
    class), but vbo_exec's format still holds the color and the position,
    so the triangles' color is interpolated (fuzz seed 1232: the model lost
    the points' last vertex at the end of the stream, took the format for
    one without a position and reset it at the next glBegin)."""
    def scene(gl, glu):
        _frustum(gl)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3d(*COLOR)
        gl.glVertex2f(5.0, 5.0)
        gl.glEnd()
        _shape(gl, "GL_TRIANGLES")
    exact(scene)


def test_color_after_a_state_change_is_current(exact):
    """A matrix call flushes vbo_exec and resets its vertex format: the
    color set inside the first primitive is current for the second."""
    def scene(gl, glu):
        _frustum(gl)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3d(*COLOR)
        gl.glVertex2f(5.0, 5.0)
        gl.glEnd()
        gl.glRotatef(3.0, 0.0, 0.0, 1.0)
        _shape(gl, "GL_QUADS")
    exact(scene)


def test_smooth_colors(exact):
    def scene(gl, glu):
        _frustum(gl, -48.0)
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for i, v in enumerate(_strip()):
            gl.glColor4f(0.5, 0.25 + 0.05 * i, 1.0 - 0.1 * i, 0.5)
            gl.glVertex2f(*v)
        gl.glEnd()
    exact(scene)


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
def test_lit_colors_are_interpolated(exact, shade):
    """With lighting the color is computed per vertex: always varying."""
    def scene(gl, glu):
        _frustum(gl)
        gl.glShadeModel(getattr(gl, shade))
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.5, 0.5, 0.5, 1.0])
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, [1.0, 1.0, 1.0, 1.0])
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, [0.0, 0.0, 0.0, 1.0])
        gl.glNormal3f(0.0, 0.0, 1.0)
        _shape(gl, "GL_QUAD_STRIP")
        q = glu.gluNewQuadric()
        gl.glTranslatef(0.3, 0.2, 0.0)
        glu.gluSphere(q, 0.35, 12, 8)
        glu.gluDeleteQuadric(q)
    exact(scene)


@pytest.mark.parametrize("style", ["GLU_FILL", "GLU_LINE", "GLU_POINT"])
def test_partial_disk(exact, style):
    """gluPartialDisk sets no color: the current one (fuzz seed 50087)."""
    def scene(gl, glu):
        _frustum(gl, 79.7)
        gl.glColor4dv([0.207, 0.5, 0.9, 0.735])
        q = glu.gluNewQuadric()
        glu.gluQuadricDrawStyle(q, getattr(glu, style))
        glu.gluPartialDisk(q, 0.021, 0.643, 9, 4, -111.0, -142.7)
        glu.gluDeleteQuadric(q)
    exact(scene)


def _arrays(gl, color_array):
    vs = np.array(SHAPES["GL_QUADS"], np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, vs)
    if color_array:
        cs = np.array([COLOR] * len(vs), np.float32)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, cs)
    gl.glDrawArrays(gl.GL_QUADS, 0, len(vs))
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)


def test_color_array_is_interpolated(exact):
    def scene(gl, glu):
        _frustum(gl)
        _arrays(gl, True)
    exact(scene)


def test_arrays_without_color_array_take_the_current_color(exact):
    def scene(gl, glu):
        _frustum(gl)
        gl.glColor3d(*COLOR)
        _arrays(gl, False)
    exact(scene)


def test_list_color_outside_begin_is_current(exact):
    """In a display list glColor outside glBegin/glEnd is a state command,
    not part of the list's vertices."""
    def scene(gl, glu):
        _frustum(gl)
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glColor3d(*COLOR)
        _shape(gl, "GL_TRIANGLE_FAN")
        gl.glEndList()
        gl.glCallList(1)
    exact(scene)


def test_list_color_inside_begin_is_interpolated(exact):
    def scene(gl, glu):
        _frustum(gl)
        gl.glNewList(1, gl.GL_COMPILE)
        _shape(gl, "GL_TRIANGLE_FAN", color_inside=True)
        gl.glEndList()
        gl.glCallList(1)
    exact(scene)


def test_nan_current_color_is_clamped_to_zero(exact):
    """Mesa clamps the current color on the CPU (SATURATE): NaN is 0.0,
    where the vertex stage's clamp of an interpolated NaN gives 1.0."""
    def scene(gl, glu):
        _frustum(gl)
        gl.glColor4f(float("nan"), 0.5, 1.0, 1.0)
        _shape(gl, "GL_TRIANGLES")
    exact(scene)


def test_nan_interpolated_color_is_clamped_to_one(exact):
    def scene(gl, glu):
        _frustum(gl)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor4f(float("nan"), 0.5, 1.0, 1.0)
        for v in SHAPES["GL_TRIANGLES"]:
            gl.glVertex2f(*v)
        gl.glEnd()
    exact(scene)


def _points(gl, n):
    gl.glBegin(gl.GL_POINTS)
    for i in range(n):
        gl.glVertex2f(5.0 + i, 5.0)  # (outside the frame)
    gl.glEnd()


@pytest.mark.parametrize("held", [8, 9])
def test_color_after_more_than_8_vertices_is_current(exact, held):
    """vbo_exec_wrap_upgrade_vertex's heuristic: a glColor outside glBegin
    that adds the color to a format holding more than 8 vertices resets the
    format, and the next glBegin takes the color as current."""
    def scene(gl, glu):
        _frustum(gl)
        _points(gl, held)
        gl.glColor3d(*COLOR)
        _shape(gl, "GL_TRIANGLES")
    exact(scene)


def test_runs_of_one_batch_take_their_own_kind(exact):
    """One batch, the first primitive's color varying, the second's current
    (a matrix call that changes nothing still flushes vbo_exec), the third's
    varying again: each run is drawn as Mesa draws it."""
    def scene(gl, glu):
        _frustum(gl)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3d(*COLOR)
        for v in TRIANGLE:
            gl.glVertex2f(*v)
        gl.glEnd()
        gl.glRotatef(0.0, 0.0, 0.0, 1.0)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in SHAPES["GL_TRIANGLES"][3:]:
            gl.glVertex2f(*v)
        gl.glEnd()
        gl.glColor3d(*COLOR)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in TRIANGLE:
            gl.glVertex2f(x + 0.2, y + 0.9)
        gl.glEnd()
    exact(scene)


BETWEEN = {  # call -> whether Mesa flushes vbo_exec (checked by the test's reference)
    "glEnable(GL_LINE_STIPPLE)": lambda gl: gl.glEnable(gl.GL_LINE_STIPPLE),
    "glClearColor": lambda gl: gl.glClearColor(0.0, 0.0, 0.1, 0.0),
    "glClearDepth": lambda gl: gl.glClearDepth(0.5),
    "glClearStencil": lambda gl: gl.glClearStencil(3),
    "glClearIndex": lambda gl: gl.glClearIndex(3),
    "glIndexMask": lambda gl: gl.glIndexMask(3),
    "glHint": lambda gl: gl.glHint(gl.GL_LINE_SMOOTH_HINT, gl.GL_NICEST),
    "glIndexf": lambda gl: gl.glIndexf(2.0),
    "glPointSize": lambda gl: gl.glPointSize(2.0),
    "glShadeModel (unchanged)": lambda gl: gl.glShadeModel(gl.GL_SMOOTH),
    "glViewport (unchanged)": lambda gl: gl.glViewport(0, 0, 48, 48),
    "glMaterialfv": lambda gl: gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [0.3, 0.3, 0.3, 1.0]),
    "glLightfv": lambda gl: gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.3, 0.3, 0.3, 1.0]),
    "glPushAttrib": lambda gl: gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS),
    "glGetFloatv": lambda gl: gl.glGetFloatv(gl.GL_CURRENT_COLOR),
    "glRasterPos2f": lambda gl: gl.glRasterPos2f(0.0, 0.0),
    "glFlush": lambda gl: gl.glFlush(),
    "glMatrixMode": lambda gl: (gl.glMatrixMode(gl.GL_PROJECTION),
                                gl.glMatrixMode(gl.GL_MODELVIEW)),
    "glPushMatrix": lambda gl: gl.glPushMatrix(),
    "glRotatef(0)": lambda gl: gl.glRotatef(0.0, 0.0, 0.0, 1.0),
}


@pytest.mark.parametrize("call", sorted(BETWEEN))
def test_calls_between_primitives(exact, call):
    """A glColor after a primitive of 3 vertices stays in vbo_exec's format
    (interpolated) unless the call between it and the next glBegin is a
    FLUSH_VERTICES: most state changes, even ones fixedfunc draws no batch
    for (a capability it does not render, glHint, glIndexMask) and matrix
    calls that change nothing; not the clear values, glMatrixMode,
    glPushMatrix, glPushAttrib, queries, or glMaterial and glIndex, which
    are vbo_exec attributes themselves."""
    def scene(gl, glu):
        _frustum(gl)
        _points(gl, 3)
        gl.glColor3d(*COLOR)
        BETWEEN[call](gl)
        _shape(gl, "GL_TRIANGLES")
    with warnings.catch_warnings():
        # (fixedfunc records but does not render line stipple: it warns so)
        warnings.simplefilter("ignore", NotEmulatedWarning)
        exact(scene)


def test_list_nodes_take_their_own_kind(exact):
    """In a list, a glColor inside the second of two primitives grows the
    vertex format, which vbo_save starts a new node for: the first
    primitive's color is current, the second's varying."""
    def scene(gl, glu):
        _frustum(gl)
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glColor3d(*COLOR)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in TRIANGLE:
            gl.glVertex2f(*v)
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3d(*COLOR)
        for v in SHAPES["GL_TRIANGLES"][3:]:
            gl.glVertex2f(*v)
        gl.glEnd()
        gl.glEndList()
        gl.glCallList(1)
    exact(scene)
