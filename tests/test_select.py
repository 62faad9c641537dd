"""Selection (glRenderMode(GL_SELECT), selection.py) compared with Mesa's,
value by value: the whole selection buffer, the count glRenderMode
returns, PyOpenGL's hit records, the errors and the glGet values."""
import numpy as np
import pytest

from fixedfunc import testing

SIZE = 32


def _frustum(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -1, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0, 0, -3)


def _prim(gl, mode, verts):
    gl.glBegin(mode)
    for v in verts:
        gl.glVertex3f(*v)
    gl.glEnd()


QUAD = [(-3, -3, 1), (3, -3, 1.9), (3, 3, 1), (-3, 3, -8)]  # crosses near, far and sides
TRI = [(-1, -1, 0.5), (1, -1, 0), (0, 1, -0.5)]
PENTAGON = QUAD + [(-4, 0, 0)]


def primitives(gl, glu):
    """Every primitive type, each under a name of its own, some inside,
    some clipped, one wholly outside."""
    _frustum(gl)
    gl.glInitNames()
    gl.glPushName(0)
    shapes = [
        (gl.GL_POINTS, [(0, 0, 0.25), (5, 0, 0), (0.5, 0.5, -0.9)]),
        (gl.GL_POINTS, [(9, 9, 0)]),                      # outside: no hit
        (gl.GL_LINES, [(-3, 0, 1.5), (0.3, 0.2, -4), (0, 0, 0), (0.2, 0.1, 0.3)]),
        (gl.GL_LINE_STRIP, [(-0.5, -0.5, 0), (0.5, 0.7, 0.9), (2, 0, -20)]),
        (gl.GL_LINE_LOOP, [(-0.5, -0.5, 0), (0.5, -0.5, 0.4), (0, 0.5, -0.7)]),
        (gl.GL_TRIANGLES, TRI),
        (gl.GL_TRIANGLE_STRIP, [(-1, -1, 0), (1, -1, 0.3), (-1, 1, -0.3), (1, 1, 1.7)]),
        (gl.GL_TRIANGLE_FAN, [(0, 0, 0.1), (1, 0, 0.2), (1, 1, -0.6), (0, 1, 0.4)]),
        (gl.GL_QUADS, QUAD),
        (gl.GL_QUAD_STRIP, [(-1, -1, 0), (-1, 1, 0.5), (1, -1, 2.5), (1, 1, -0.5)]),
        (gl.GL_POLYGON, PENTAGON),
        (gl.GL_TRIANGLES, [(5, 5, 0), (6, 5, 0), (5, 6, 0)]),  # outside: no hit
    ]
    for name, (mode, verts) in enumerate(shapes, 1):
        gl.glLoadName(name)
        _prim(gl, mode, verts)


def nested(gl, glu):
    """Names pushed and popped around hits; a hit under an empty stack."""
    _frustum(gl)
    gl.glInitNames()
    _prim(gl, gl.GL_TRIANGLES, TRI)      # hit with no names
    gl.glPushName(10)
    gl.glPushName(0xFFFFFFFF)
    _prim(gl, gl.GL_POINTS, [(0, 0, 0)])
    gl.glPushName(12)
    gl.glPopName()
    _prim(gl, gl.GL_LINES, [(0, 0, 0.9), (0.5, 0.5, -0.9)])
    gl.glPopName()
    gl.glPopName()
    gl.glPushName(3)
    _prim(gl, gl.GL_POINTS, [(0, 0, 0.1)])
    gl.glInitNames()                     # writes the record too
    gl.glPushName(4)
    _prim(gl, gl.GL_POINTS, [(0, 0, -0.1)])


def culling(gl, glu):
    """Front, back and both culled, under glFrontFace(GL_CW) too."""
    _frustum(gl)
    gl.glInitNames()
    gl.glPushName(0)
    ccw, cw = TRI, TRI[::-1]
    name = 0
    for front in (gl.GL_CCW, gl.GL_CW):
        gl.glFrontFace(front)
        for face in (None, gl.GL_FRONT, gl.GL_BACK, gl.GL_FRONT_AND_BACK):
            if face is None:
                gl.glDisable(gl.GL_CULL_FACE)
            else:
                gl.glEnable(gl.GL_CULL_FACE)
                gl.glCullFace(face)
            for verts in (ccw, cw, QUAD, [(0, 0, 0), (1, 1, 0), (2, 2, 0)]):  # (zero area)
                name += 1
                gl.glLoadName(name)
                _prim(gl, gl.GL_TRIANGLES if len(verts) == 3 else gl.GL_QUADS, verts)


def polygon_modes(gl, glu, edge_flags=True):
    """GL_POINT and GL_LINE outlines: only the corners and edges kept (edge
    flags), the clipper's new edges dropped; front and back modes differ."""
    _frustum(gl)
    gl.glInitNames()
    gl.glPushName(0)
    name = 0
    for front, back in ((gl.GL_LINE, gl.GL_LINE), (gl.GL_POINT, gl.GL_POINT),
                        (gl.GL_POINT, gl.GL_FILL), (gl.GL_FILL, gl.GL_LINE)):
        gl.glPolygonMode(gl.GL_FRONT, front)
        gl.glPolygonMode(gl.GL_BACK, back)
        for verts in (TRI, TRI[::-1], QUAD, PENTAGON):
            name += 1
            gl.glLoadName(name)
            _prim(gl, gl.GL_TRIANGLES if len(verts) == 3 else gl.GL_POLYGON, verts)
        if gl.GL_FILL not in (front, back) or not edge_flags:
            continue  # (Mesa drops these whole: test_edge_flags_unfilled_deviation)
        name += 1
        gl.glLoadName(name)
        gl.glBegin(gl.GL_POLYGON)  # edge flags off on the far corners
        for k, v in enumerate(PENTAGON):
            gl.glEdgeFlag(k % 2 == 0)
            gl.glVertex3f(*v)
        gl.glEnd()
        gl.glEdgeFlag(True)


def user_planes(gl, glu):
    """User clip planes cut lines and polygons and drop points."""
    _frustum(gl)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.3, 0.2, 0.1))
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (-0.2, 1.0, -0.5, 0.4))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glEnable(gl.GL_CLIP_PLANE1)
    gl.glInitNames()
    gl.glPushName(0)
    for name, (mode, verts) in enumerate([
            (gl.GL_POINTS, [(-0.5, 0, 0), (0.5, 0, 0.3)]),
            (gl.GL_LINES, [(-1, -1, 0.7), (1, 1, -0.7)]),
            (gl.GL_TRIANGLES, TRI), (gl.GL_POLYGON, PENTAGON)], 1):
        gl.glLoadName(name)
        _prim(gl, mode, verts)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glLoadName(9)
    _prim(gl, gl.GL_POLYGON, PENTAGON)


def lists_and_arrays(gl, glu):
    """Names and geometry in a display list, arrays, a depth range."""
    _frustum(gl)
    gl.glDepthRange(0.2, 0.7)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glPushName(5)
    _prim(gl, gl.GL_QUADS, QUAD)
    gl.glLoadName(6)
    _prim(gl, gl.GL_LINE_STRIP, [(-0.5, -0.5, 0), (0.5, 0.7, 0.9), (2, 0, -20)])
    gl.glPopName()
    gl.glEndList()
    gl.glInitNames()
    gl.glCallList(lst)
    gl.glPushName(7)
    gl.glTranslatef(0.3, 0.1, -0.5)
    gl.glCallList(lst)
    gl.glLoadName(8)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.array(QUAD + TRI[:1] + TRI[1:], np.float32))
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 6)
    gl.glDrawElements(gl.GL_LINES, 4, gl.GL_UNSIGNED_INT, np.array([0, 4, 1, 5], np.uint32))
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def picking(gl, glu):
    """gluPickMatrix around a window point, over a grid of squares (the Red
    Book's picksquare), with a perspective."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    vp = gl.glGetIntegerv(gl.GL_VIEWPORT)
    glu.gluPickMatrix(13.0, float(vp[3] - 17), 5.0, 5.0, vp)
    glu.gluPerspective(60.0, 1.0, 0.5, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0.3, 0.5, 4, 0, 0, 0, 0, 1, 0)
    gl.glInitNames()
    gl.glPushName(0)
    for i in range(5):
        gl.glLoadName(i)
        for j in range(5):
            gl.glPushName(j)
            x, y = (i - 2.5) * 0.9, (j - 2.5) * 0.9
            _prim(gl, gl.GL_QUADS, [(x, y, 0.1 * i), (x + 0.9, y, 0.1 * j),
                                    (x + 0.9, y + 0.9, -0.2), (x, y + 0.9, 0)])
            gl.glPopName()


SCENES = [primitives, nested, culling, polygon_modes, user_planes, lists_and_arrays, picking]


def _select(scene, size=512):
    def run(gl, glu):
        buf = gl.glSelectBuffer(size)
        first = gl.glRenderMode(gl.GL_SELECT)
        mode = int(gl.glGetIntegerv(gl.GL_RENDER_MODE))
        scene(gl, glu)
        depth = int(gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH))
        hits = gl.glRenderMode(gl.GL_RENDER)
        records = [(h.near, h.far, h.names, type(h.near), [type(n) for n in h.names])
                   for h in hits]
        return (int(first), mode, depth, int(gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)),
                records, np.array(buf).tolist(), int(gl.glGetError()))
    return run


@pytest.fixture(scope="module")
def mesa_results():
    return {s.__name__: testing.run_mesa(_select(s), SIZE, SIZE) for s in SCENES}


@pytest.mark.parametrize("scene", SCENES, ids=lambda s: s.__name__)
def test_buffer_as_mesa(scene, backend, mesa_results):
    expected = mesa_results[scene.__name__]
    actual = testing.run_fixedfunc(_select(scene), backend, SIZE, SIZE)
    assert len(expected[4]) >= 2, "the scene makes too few hits to test anything"
    assert actual[5] == expected[5]      # the selection buffer, value by value
    assert actual == expected            # counts, modes, records and their types


def _overflow(size):
    def run(gl, glu):
        buf = gl.glSelectBuffer(size)
        gl.glRenderMode(gl.GL_SELECT)
        primitives(gl, glu)
        try:
            result = gl.glRenderMode(gl.GL_RENDER)
            outcome = [(h.near, h.far, h.names) for h in result]
        except Exception as exc:  # PyOpenGL's GLError(GL_STACK_OVERFLOW)
            outcome = (type(exc).__name__, int(exc.err), exc.result)
        return outcome, np.array(buf).tolist(), int(gl.glGetIntegerv(gl.GL_RENDER_MODE))
    return run


@pytest.mark.parametrize("size", [0, 1, 7, 13, 49])
def test_overflow(size, backend):
    """A buffer too small: filled as far as it goes, glRenderMode's -1 made
    PyOpenGL's GLError(GL_STACK_OVERFLOW); size 0 is refused by
    glRenderMode(GL_SELECT) with GL_INVALID_OPERATION (yet sets the mode)."""
    def run(gl, glu):
        try:
            return _overflow(size)(gl, glu)
        except Exception as exc:
            return type(exc).__name__, int(exc.err)
    expected = testing.run_mesa(run, SIZE, SIZE)
    assert testing.run_fixedfunc(run, backend, SIZE, SIZE) == expected


def _errors(gl, glu):
    """The name-stack errors, outside and inside GL_SELECT, and between
    glBegin and glEnd."""
    out = []

    def call(f, *args):
        try:
            f(*args)
            out.append((f.__name__, 0))
        except Exception as exc:
            out.append((f.__name__, int(getattr(exc, "err", -1))))
    gl.glSelectBuffer(200)
    for f, args in ((gl.glLoadName, (1,)), (gl.glPopName, ()), (gl.glPushName, (1,)),
                    (gl.glInitNames, ())):
        call(f, *args)  # outside GL_SELECT: ignored
    out.append(int(gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)))
    gl.glRenderMode(gl.GL_SELECT)
    call(gl.glLoadName, 1)          # empty stack
    call(gl.glPopName)              # underflow
    for i in range(64):
        gl.glPushName(i)
    call(gl.glPushName, 99)         # overflow
    out.append(int(gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)))
    call(gl.glLoadName, 7)
    call(gl.glSelectBuffer, 10)     # in GL_SELECT
    call(gl.glRenderMode, 0x1234)   # a bad mode
    out.append(int(gl.glGetIntegerv(gl.GL_RENDER_MODE)))
    gl.glBegin(gl.GL_POINTS)
    gl.glPushName(3)
    try:
        gl.glEnd()
        out.append("end")
    except Exception as exc:
        out.append(("glEnd", int(exc.err)))
    _frustum(gl)
    _prim(gl, gl.GL_POINTS, [(0, 0, 0)])
    out.append(int(gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)))
    hits = gl.glRenderMode(gl.GL_RENDER)
    out.append([(h.near, h.far, h.names) for h in hits])
    call(gl.glSelectBuffer, -1, np.zeros(4, np.uint32))
    out.append(int(gl.glGetIntegerv(gl.GL_SELECTION_BUFFER_SIZE)))
    return out


def test_name_stack_errors(backend):
    expected = testing.run_mesa(_errors, SIZE, SIZE)
    assert testing.run_fixedfunc(_errors, backend, SIZE, SIZE) == expected


def test_nothing_drawn_in_select(backend):
    """GL_SELECT draws and clears nothing."""
    def run(gl, glu):
        gl.glClearColor(1, 0, 0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glSelectBuffer(64)
        gl.glRenderMode(gl.GL_SELECT)
        gl.glClearColor(0, 1, 0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        _prim(gl, gl.GL_TRIANGLES, [(-1, -1, 0), (1, -1, 0), (0, 1, 0)])
        gl.glRenderMode(gl.GL_RENDER)
        return np.asarray(gl.glReadPixels(0, 0, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)).tobytes()
    expected = testing.run_mesa(run, SIZE, SIZE)
    assert expected[:4] == b"\xff\x00\x00\xff"
    assert testing.run_fixedfunc(run, backend, SIZE, SIZE) == expected


def _edge_flagged(mode):
    def scene(gl, glu):
        _frustum(gl)
        gl.glInitNames()
        gl.glPushName(1)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, mode)
        gl.glBegin(gl.GL_POLYGON)
        for v in PENTAGON:
            gl.glEdgeFlag(True)
            gl.glVertex3f(*v)
        gl.glEnd()
    return scene


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_edge_flags_unfilled_deviation(mode, backend):
    """A Mesa 22.3 bug (README's deviations): with both faces unfilled, a
    polygon given per-vertex glEdgeFlag (even all GL_TRUE) makes no hit in
    GL_SELECT, its edge flags read as 0 on that path; fixedfunc follows
    the spec and makes the hit its outline makes."""
    import OpenGL.GL as GL
    expected = testing.run_mesa(_select(_edge_flagged(getattr(GL, mode))), SIZE, SIZE)
    assert expected[4] == []  # (the bug, as pinned: if Mesa is fixed, compare instead)
    from fixedfunc import gl
    actual = testing.run_fixedfunc(_select(_edge_flagged(getattr(gl, mode))), backend,
                                   SIZE, SIZE)
    spec = testing.run_mesa(_select(_unflagged(getattr(GL, mode))), SIZE, SIZE)
    assert len(actual[4]) == 1 and actual[5] == spec[5]  # (as without glEdgeFlag)


def _unflagged(mode):
    def scene(gl, glu):
        _frustum(gl)
        gl.glInitNames()
        gl.glPushName(1)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, mode)
        _prim(gl, gl.GL_POLYGON, PENTAGON)
    return scene


def raster(gl, glu):
    """glRasterPos makes a hit at its window z when valid; glWindowPos,
    glBitmap, glDrawPixels and glCopyPixels make none and draw nothing."""
    _frustum(gl)
    gl.glInitNames()
    gl.glPushName(1)
    gl.glRasterPos3f(0.1, 0.2, 0.3)
    gl.glLoadName(2)
    gl.glRasterPos3f(9, 0.2, 0.3)  # invalid: no hit
    gl.glLoadName(3)
    gl.glWindowPos3f(3, 4, 0.25)
    gl.glBitmap(8, 1, 0, 0, 2, 0, b"\xff")
    gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff\xff\xff\xff")
    gl.glCopyPixels(0, 0, 2, 2, gl.GL_COLOR)
    gl.glLoadName(4)
    gl.glRasterPos3f(-0.4, 0.2, -0.9)
    gl.glBitmap(8, 1, 0, 0, 2, 0, b"\xff")
    gl.glRasterPos3f(0.4, 0.2, 0.5)


SCENES.append(raster)


def offset(gl, glu):
    """glPolygonOffset moves the hits' depths (the offset stage)."""
    from test_feedback import offset as scene
    gl.glInitNames()
    gl.glPushName(1)
    scene(gl, glu)
    gl.glLoadName(2)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    _prim(gl, gl.GL_TRIANGLES, TRI)  # (offset)
    gl.glLoadName(3)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    _prim(gl, gl.GL_TRIANGLES, TRI)  # (not)


SCENES.append(offset)


def test_raster_draws_nothing_in_select(backend):
    def run(gl, glu):
        gl.glClearColor(0, 0, 1, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glSelectBuffer(64)
        gl.glRenderMode(gl.GL_SELECT)
        raster(gl, glu)
        gl.glRenderMode(gl.GL_RENDER)
        return np.asarray(gl.glReadPixels(0, 0, SIZE, SIZE, gl.GL_RGBA,
                                          gl.GL_UNSIGNED_BYTE)).tobytes()
    expected = testing.run_mesa(run, SIZE, SIZE)
    assert expected == b"\x00\x00\xff\xff" * SIZE * SIZE
    assert testing.run_fixedfunc(run, backend, SIZE, SIZE) == expected


@pytest.mark.parametrize("kind", ["ctypes", "numpy"])
def test_callers_buffer(kind, backend):
    """glSelectBuffer(size, buffer) writes into the caller's array (a
    ctypes GLuint array, a numpy uint32 array) and returns it, as PyOpenGL
    hands it to Mesa; records still come from it."""
    import ctypes

    def run(gl, glu):
        buf = (ctypes.c_uint * 40)() if kind == "ctypes" else np.zeros(40, np.uint32)
        given = gl.glSelectBuffer(40, buf)
        gl.glRenderMode(gl.GL_SELECT)
        nested(gl, glu)
        hits = gl.glRenderMode(gl.GL_RENDER)
        return (given is buf, [(h.near, h.far, [int(n) for n in h.names]) for h in hits],
                list(buf))
    expected = testing.run_mesa(run, SIZE, SIZE)
    assert expected[0] and len(expected[1]) >= 3
    assert testing.run_fixedfunc(run, backend, SIZE, SIZE) == expected


def test_errors_recorded_without_checking(backend):
    """With error checking off, the name-stack errors wait for glGetError
    (the codes PyOpenGL raises from Mesa for the same calls)."""
    import fixedfunc

    def calls(gl, after):
        gl.glSelectBuffer(16)
        gl.glRenderMode(gl.GL_SELECT)
        codes = []
        for f, args in ((gl.glPopName, ()), (gl.glLoadName, (2,)), (gl.glPushName, (1,))):
            try:
                f(*args)
            except Exception as exc:  # (PyOpenGL, on Mesa)
                codes.append(int(exc.err))
            codes += after(gl)
        gl.glRenderMode(gl.GL_RENDER)
        return codes

    def read(gl):
        code = int(gl.glGetError())
        return [code] if code else []
    expected = testing.run_mesa(lambda gl, glu: calls(gl, lambda gl: []), SIZE, SIZE)
    assert len(expected) == 2
    fixedfunc.ERROR_CHECKING = False
    try:
        assert testing.run_fixedfunc(lambda gl, glu: calls(gl, read), backend,
                                     SIZE, SIZE) == expected
    finally:
        fixedfunc.ERROR_CHECKING = True
