"""Feedback (glRenderMode(GL_FEEDBACK), feedback.py) compared with Mesa's,
value by value: the whole feedback buffer, the count, PyOpenGL's parsed
tokens, the errors and the glGet values."""
import numpy as np
import pytest

from fixedfunc import testing
from test_select import PENTAGON, QUAD, TRI, _frustum, _prim, primitives, polygon_modes

SIZE = 32


def _colored(gl, mode, verts, tex=True):
    gl.glBegin(mode)
    for k, v in enumerate(verts):
        gl.glColor4f(k / 4, 1 - k / 5, 0.5, 0.25 + k / 8)
        if tex:
            gl.glTexCoord4f(k, -k, 0.5 * k, 1.0)
        gl.glVertex3f(*v)
    gl.glEnd()


def colors(gl, glu):
    """Every primitive with per-vertex colors (one out of range: clamped)
    and texture coordinates, clipped ones interpolated; a pass-through."""
    _frustum(gl)
    gl.glTexCoord2f(0.25, 0.75)
    gl.glColor3f(2.0, -1.0, 0.5)
    _prim(gl, gl.GL_TRIANGLES, TRI)  # (the current color and coordinates)
    gl.glPassThrough(7.5)
    for mode, verts in ((gl.GL_POINTS, [(0, 0, 0.25), (5, 0, 0), (0.5, 0.5, -0.9)]),
                        (gl.GL_LINES, [(-3, 0, 1.5), (0.3, 0.2, -4), (0, 0, 0), (0.2, 0.1, 0.3)]),
                        (gl.GL_LINE_LOOP, [(-0.5, -0.5, 0), (0.5, -0.5, 0.4), (3, 0.5, -0.7)]),
                        (gl.GL_TRIANGLE_STRIP, [(-1, -1, 0), (1, -1, 0.3), (-1, 1, -0.3),
                                                (1, 1, 1.7)]),
                        (gl.GL_QUADS, QUAD), (gl.GL_POLYGON, PENTAGON)):
        _colored(gl, mode, verts)
    gl.glPassThrough(-2)
    gl.glColor4f(0.1, 0.2, 0.3, 0.4)
    _colored(gl, gl.GL_QUAD_STRIP, [(-1, -1, 0), (-1, 1, 0.5), (1, -1, 2.5), (1, 1, -0.5)],
             tex=False)


def lit(gl, glu):
    """Lit colors (two lights, a spot, local viewer, separate specular) as
    the vertex program computes them, clipped too."""
    _frustum(gl)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (0.5, 1.0, 2.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.3, 0.9, 0.2, 1.0))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 60.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)
    gl.glBegin(gl.GL_QUADS)
    for k, v in enumerate(QUAD):
        gl.glNormal3f(0.2 * k, 0.3, 1.0)
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glNormal3f(0.0, 2.0, 1.0)
    _prim(gl, gl.GL_TRIANGLES, TRI)


def textured(gl, glu):
    """Unit 0 textured: the texture matrix and texgen applied."""
    _frustum(gl)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    bytes(range(16)))
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glRotatef(30, 0.2, 0.3, 1.0)
    gl.glScalef(2.0, 0.5, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _colored(gl, gl.GL_POLYGON, PENTAGON)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.5, 0.25, 0.1, 0.3))
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    _colored(gl, gl.GL_TRIANGLES, TRI)


def unfilled(gl, glu):
    """Outlines and corners (line resets where the unfilled stage resets
    the stipple), culling, user planes, a display list, arrays."""
    polygon_modes(gl, glu, edge_flags=False)  # (test_edge_flags_deviation)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.3, 0.2, 0.1))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glEnable(gl.GL_CULL_FACE)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glPassThrough(3)
    _colored(gl, gl.GL_QUADS, QUAD)
    gl.glPassThrough(4)  # (one primitive per vertex list: test_list_primitives_deviation)
    _colored(gl, gl.GL_TRIANGLE_FAN, [(0, 0, 0.1), (1, 0, 0.2), (1, 1, -0.6), (0, 1, 0.4),
                                      (-1, 1, 0)])
    gl.glEndList()
    gl.glCallList(lst)
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glCallList(lst)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    pts = np.array(QUAD + TRI, np.float32)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pts)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, np.linspace(0, 1, 28, dtype=np.float32))
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 7)
    gl.glDrawElements(gl.GL_LINES, 4, gl.GL_UNSIGNED_INT, np.array([0, 4, 1, 5], np.uint32))
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def color_sum(gl, glu):
    """GL_COLOR_SUM on from the first draw (the key's secondary color, current
    or varying: a fixedfunc program's inputs, no feedback value): the current
    secondary color, then one per vertex; the primary colors as Mesa's."""
    _frustum(gl)
    gl.glEnable(gl.GL_COLOR_SUM)
    gl.glSecondaryColor3f(0.5, 0.25, 0.125)
    _prim(gl, gl.GL_TRIANGLES, TRI)
    gl.glBegin(gl.GL_QUADS)
    for k, v in enumerate(QUAD):
        gl.glSecondaryColor3f(k / 4, 0.5, 1 - k / 4)
        gl.glColor3f(0.25, k / 5, 0.75)
        gl.glVertex3f(*v)
    gl.glEnd()


SCENES = [colors, lit, textured, unfilled, primitives, color_sum]
TYPES = ["GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE"]


def _plain(item):
    """A parsed item as plain values: (token, vertex values...)."""
    out = [int(item[0])]
    for v in item[1:]:
        if hasattr(v, "vertex"):
            out.append(tuple(None if a is None else np.asarray(a).tolist()
                             for a in (v.vertex, v.color, v.texture)))
        else:
            out.append(float(v))
    return tuple(out)


def _feedback(scene, kind, size=4096):
    def run(gl, glu):
        buf = gl.glFeedbackBuffer(size, getattr(gl, kind))
        first = gl.glRenderMode(gl.GL_FEEDBACK)
        mode = int(gl.glGetIntegerv(gl.GL_RENDER_MODE))
        fb = (int(gl.glGetIntegerv(gl.GL_FEEDBACK_BUFFER_SIZE)),
              int(gl.glGetIntegerv(gl.GL_FEEDBACK_BUFFER_TYPE)))
        scene(gl, glu)
        items = gl.glRenderMode(gl.GL_RENDER)
        return (int(first), mode, fb, [_plain(i) for i in items], np.array(buf).tolist(),
                [type(i[1]).__name__ for i in items if len(i) == 2], int(gl.glGetError()))
    return run


@pytest.fixture(scope="module")
def mesa_results():
    return {}


@pytest.mark.parametrize("scene", SCENES, ids=lambda s: s.__name__)
def test_buffer_as_mesa(scene, backend, mesa_results):
    key = scene.__name__
    if key not in mesa_results:
        mesa_results[key] = testing.run_mesa(_feedback(scene, "GL_4D_COLOR_TEXTURE"), SIZE, SIZE)
    expected = mesa_results[key]
    actual = testing.run_fixedfunc(_feedback(scene, "GL_4D_COLOR_TEXTURE"), backend, SIZE, SIZE)
    assert len(expected[3]) >= 3, "the scene gives too few tokens to test anything"
    assert actual[4] == expected[4]  # the buffer, value by value
    assert actual == expected


@pytest.mark.parametrize("kind", TYPES)
def test_types(kind, backend):
    expected = testing.run_mesa(_feedback(colors, kind), SIZE, SIZE)
    assert testing.run_fixedfunc(_feedback(colors, kind), backend, SIZE, SIZE) == expected


@pytest.mark.parametrize("size", [0, 1, 9, 40])
def test_overflow(size, backend):
    """A buffer too small: filled as far as it goes, then PyOpenGL's
    GLError(GL_STACK_OVERFLOW); size 0: glRenderMode's GL_INVALID_OPERATION."""
    def run(gl, glu):
        buf = gl.glFeedbackBuffer(size, gl.GL_3D_COLOR)
        try:
            gl.glRenderMode(gl.GL_FEEDBACK)
            colors(gl, glu)
            items = gl.glRenderMode(gl.GL_RENDER)
            outcome = [_plain(i) for i in items]
        except Exception as exc:
            outcome = (type(exc).__name__, int(exc.err), exc.result)
        return outcome, np.array(buf).tolist(), int(gl.glGetIntegerv(gl.GL_RENDER_MODE))
    expected = testing.run_mesa(run, SIZE, SIZE)
    assert testing.run_fixedfunc(run, backend, SIZE, SIZE) == expected


def _errors(gl, glu):
    out = []

    def call(f, *args):
        try:
            f(*args)
            out.append((f.__name__, 0))
        except Exception as exc:
            out.append((f.__name__, int(getattr(exc, "err", -1))))
    call(gl.glFeedbackBuffer, 10, 0x1234)            # a bad type
    call(gl.glFeedbackBuffer, -1, gl.GL_2D, np.zeros(4, np.float32))
    call(gl.glPassThrough, 1.0)                      # outside GL_FEEDBACK: ignored
    out.append(int(gl.glGetIntegerv(gl.GL_FEEDBACK_BUFFER_SIZE)))
    gl.glFeedbackBuffer(64, gl.GL_3D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    call(gl.glFeedbackBuffer, 10, gl.GL_2D)          # in GL_FEEDBACK
    gl.glPassThrough(4)
    items = gl.glRenderMode(gl.GL_RENDER)
    out.append([_plain(i) for i in items])
    out.append(int(gl.glGetIntegerv(gl.GL_FEEDBACK_BUFFER_TYPE)))
    return out


def test_errors(backend):
    expected = testing.run_mesa(_errors, SIZE, SIZE)
    assert testing.run_fixedfunc(_errors, backend, SIZE, SIZE) == expected


def _two_in_a_list(use_list):
    def scene(gl, glu):
        _frustum(gl)
        if use_list:
            lst = gl.glGenLists(1)
            gl.glNewList(lst, gl.GL_COMPILE)
        _colored(gl, gl.GL_TRIANGLE_FAN, TRI)
        _colored(gl, gl.GL_TRIANGLES, [(0, 0, 0.9), (1, 0, 0.9), (0, 1, 0.9)])
        if use_list:
            gl.glEndList()
            gl.glCallList(lst)
    return scene


def test_list_primitives_deviation(backend):
    """A Mesa 22.3 bug (README's deviations): of a display list's vertex
    list holding several primitives, GL_FEEDBACK (and GL_SELECT) sees only
    the first; fixedfunc gives them all, as drawn outside a list."""
    expected = testing.run_mesa(_feedback(_two_in_a_list(True), "GL_3D_COLOR"), SIZE, SIZE)
    spec = testing.run_mesa(_feedback(_two_in_a_list(False), "GL_3D_COLOR"), SIZE, SIZE)
    assert len(expected[3]) == 1 and len(spec[3]) == 2  # (the bug, as pinned)
    actual = testing.run_fixedfunc(_feedback(_two_in_a_list(True), "GL_3D_COLOR"), backend,
                                   SIZE, SIZE)
    assert actual == spec


def _flagged_outline(flags):
    def scene(gl, glu):
        _frustum(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_POLYGON)
        for v in PENTAGON:
            if flags:
                gl.glEdgeFlag(True)
            gl.glVertex3f(*v)
        gl.glEnd()
    return scene


def test_edge_flags_deviation(backend):
    """A Mesa 22.3 bug (README's deviations): per-vertex glEdgeFlag reads
    as 0 in GL_FEEDBACK and GL_SELECT, so outlines and corners vanish;
    fixedfunc gives what the flags say (here all set: as without them)."""
    expected = testing.run_mesa(_feedback(_flagged_outline(True), "GL_3D"), SIZE, SIZE)
    spec = testing.run_mesa(_feedback(_flagged_outline(False), "GL_3D"), SIZE, SIZE)
    assert expected[3] == [] and len(spec[3]) >= 2  # (the bug, as pinned)
    actual = testing.run_fixedfunc(_feedback(_flagged_outline(True), "GL_3D"), backend,
                                   SIZE, SIZE)
    assert actual == spec


def raster(gl, glu):
    """glBitmap, glDrawPixels and glCopyPixels: their tokens at the raster
    position (lit, textured coordinates), none when it is invalid."""
    _frustum(gl)
    gl.glColor4f(0.3, 0.6, 0.9, 0.5)
    gl.glTexCoord4f(0.5, 0.25, 2.0, 1.0)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glScalef(2.0, 3.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glRasterPos3f(0.1, 0.2, 0.3)
    gl.glBitmap(8, 1, 0, 0, 2.5, 1, b"\xff")
    gl.glBitmap(0, 0, 0, 0, 2.5, 1, None)
    gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff\xff\xff\xff")
    gl.glCopyPixels(0, 0, 2, 2, gl.GL_COLOR)
    gl.glPassThrough(1)
    gl.glRasterPos3f(9, 0.2, 0.3)  # invalid
    gl.glBitmap(8, 1, 0, 0, 2, 0, b"\xff")
    gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff\xff\xff\xff")
    gl.glWindowPos3f(3, 4, 0.25)
    gl.glCopyPixels(0, 0, 2, 2, gl.GL_COLOR)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glRasterPos3f(-0.4, 0.2, -0.9)
    gl.glDrawPixels(0, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"")


SCENES.append(raster)


def two_sided(gl, glu):
    """Two-sided lighting: back faces (the clipper's pieces each faced on
    their own) give their back colors (the twoside stage)."""
    _frustum(gl)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.1, 0.9, 0.1, 1.0))
    gl.glNormal3f(0, 0, 1)
    _prim(gl, gl.GL_TRIANGLES, TRI + TRI[::-1])
    gl.glFrontFace(gl.GL_CW)
    _prim(gl, gl.GL_QUADS, QUAD)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _prim(gl, gl.GL_TRIANGLES, TRI + TRI[::-1])
    _prim(gl, gl.GL_POLYGON, PENTAGON)


def flat(gl, glu):
    """Flat shading: filled primitives keep their vertices' colors, lines
    the clipper moves take the provoking vertex's, unfilled faces the
    provoking vertex's throughout (the flatshade stage)."""
    _frustum(gl)
    gl.glShadeModel(gl.GL_FLAT)
    _colored(gl, gl.GL_TRIANGLES, TRI)
    _colored(gl, gl.GL_LINE_STRIP, [(-3, 0, 1.5), (0.3, 0.2, -4), (0, 0, 0)])
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _colored(gl, gl.GL_POLYGON, PENTAGON)
    _colored(gl, gl.GL_QUADS, QUAD)
    _colored(gl, gl.GL_LINES, [(-3, 0, 1.5), (0.3, 0.2, -4)])
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_POINT)
    _colored(gl, gl.GL_TRIANGLES, TRI + TRI[::-1])


SCENES += [two_sided, flat]


def _flat_clipped(gl, glu):
    _frustum(gl)
    gl.glShadeModel(gl.GL_FLAT)
    _colored(gl, gl.GL_QUADS, QUAD)


def test_flat_clipped_deviation(backend):
    """A Mesa 22.3 bug (README's deviations): under flat shading the
    clipper leaves the colors of the vertices it makes unset (garbage in
    GL_FEEDBACK); fixedfunc gives them the provoking vertex's color."""
    def colors(result):
        return [v[1] for item in result[3] for v in item[1:]]
    expected = testing.run_mesa(_feedback(_flat_clipped, "GL_3D_COLOR"), SIZE, SIZE)
    actual = testing.run_fixedfunc(_feedback(_flat_clipped, "GL_3D_COLOR"), backend, SIZE, SIZE)
    provoking = [0.75, 0.4000000059604645, 0.5, 0.625]  # (the quad's fourth vertex)
    assert len(colors(expected)) >= 9 and any(c != provoking for c in colors(expected))
    assert colors(actual) == [provoking] * len(colors(expected))
    assert [[v[0] for v in item[1:]] for item in actual[3]] == \
        [[v[0] for v in item[1:]] for item in expected[3]]  # (the positions are Mesa's)


def offset(gl, glu):
    """glPolygonOffset: the offset stage moves the corners' z by the slope
    times the factor (the units do nothing on this path), per mode; clipped
    pieces each by their own slope."""
    _frustum(gl)
    gl.glPolygonOffset(2.5, 4.0)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    _colored(gl, gl.GL_TRIANGLES, TRI)
    _colored(gl, gl.GL_QUADS, QUAD)
    gl.glPolygonOffset(-1.5, 1.0)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _colored(gl, gl.GL_POLYGON, PENTAGON)  # (no GL_POLYGON_OFFSET_LINE: not offset)
    gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
    _colored(gl, gl.GL_POLYGON, PENTAGON)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glEnable(gl.GL_POLYGON_OFFSET_POINT)
    _colored(gl, gl.GL_TRIANGLE_STRIP, [(-1, -1, 0), (1, -1, 0.3), (-1, 1, -0.3), (1, 1, 0.7)])
    _colored(gl, gl.GL_LINES, [(-0.5, 0, 0.5), (0.5, 0.2, -0.3)])  # (lines: never offset)


SCENES.append(offset)
