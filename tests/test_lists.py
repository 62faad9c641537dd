"""Display lists against Mesa: state in order, nesting, arrays, errors."""
import math

import numpy as np
import pytest

import fixedfunc
from fixedfunc import testing

from geometry import lights_on, nearest_texture, sphere, textured_quad
from test_queries import _snapshot, assert_same_values


def _triangle(gl, x=0.0, y=0.0, s=0.4, colored=True):
    gl.glBegin(gl.GL_TRIANGLES)
    for k, (dx, dy) in enumerate(((-1, -1), (1, -1), (0, 1))):
        if colored:
            gl.glColor3f(*[(1.0 if j == k else 0.2) for j in range(3)])
        gl.glVertex2f(x + s * dx, y + s * dy)
    gl.glEnd()


def test_state_changes_replay_in_order(check):
    def scene(gl, glu):
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glPushMatrix()
        gl.glTranslatef(-0.5, 0.4, 0)
        _triangle(gl)
        gl.glRotatef(30, 0, 0, 1)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glTranslatef(0.6, -0.3, 0)
        _triangle(gl)
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.9, 0.5, 0.1, 1.0])
        gl.glTranslatef(-0.4, -0.6, 0)
        sphere(gl, radius=0.3, stacks=6, slices=8)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glPopMatrix()
        gl.glEndList()
        gl.glColor3f(1, 1, 1)
        gl.glCallList(lst)
        gl.glScalef(0.5, 0.5, 1)
        gl.glCallList(lst)
    check(scene)


def test_compile_only_draws_nothing_until_called(check):
    def scene(gl, glu):
        gl.glNewList(5, gl.GL_COMPILE)
        _triangle(gl, -0.5)
        gl.glEndList()
        _triangle(gl, 0.5, 0.5, 0.3)  # only this until the call below
        gl.glTranslatef(0, -0.3, 0)
        gl.glCallList(5)
    check(scene)


def test_compile_and_execute(check):
    def scene(gl, glu):
        gl.glNewList(7, gl.GL_COMPILE_AND_EXECUTE)
        gl.glTranslatef(0.2, 0.1, 0)
        _triangle(gl, -0.4)
        gl.glEndList()
        gl.glCallList(7)
    check(scene)


def test_nested_lists_resolve_names_when_called(check):
    def scene(gl, glu):
        gl.glNewList(1, gl.GL_COMPILE)
        _triangle(gl, -0.5, 0.5, 0.3)
        gl.glEndList()
        gl.glNewList(2, gl.GL_COMPILE)
        gl.glCallList(1)
        gl.glTranslatef(0.5, -0.5, 0)
        gl.glCallList(3)  # not defined yet
        gl.glEndList()
        gl.glNewList(3, gl.GL_COMPILE)
        gl.glColor3f(0.9, 0.9, 0.1)
        _triangle(gl, 0, 0, 0.3, colored=False)
        gl.glEndList()
        gl.glCallList(2)
        gl.glNewList(1, gl.GL_COMPILE)  # redefining list 1 changes list 2
        gl.glColor3f(0.2, 0.9, 0.9)
        _triangle(gl, 0.6, 0.6, 0.2, colored=False)
        gl.glEndList()
        gl.glCallList(2)
    check(scene)


def test_nesting_stops_at_the_limit(check):
    def scene(gl, glu):
        gl.glNewList(9, gl.GL_COMPILE)
        gl.glTranslatef(0.02, 0.0, 0.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(-0.95, 0.0)
        gl.glEnd()
        gl.glCallList(9)  # itself: stops at GL_MAX_LIST_NESTING
        gl.glEndList()
        gl.glPointSize(2)
        gl.glCallList(9)
    check(scene)


def test_current_values_flow_through_lists(backend):
    def fn(gl, glu):
        gl.glNewList(4, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(0, 0)  # takes the color current at the call
        gl.glVertex2f(1, 0)
        gl.glNormal3f(0.0, 1.0, 0.0)
        gl.glColor3f(0.25, 0.5, 0.75)
        gl.glVertex2f(0, 1)
        gl.glEnd()
        gl.glEndList()
        out = {"after_compile": _snapshot(gl, pnames=["GL_CURRENT_COLOR", "GL_CURRENT_NORMAL"])}
        gl.glColor3f(0.9, 0.1, 0.1)
        gl.glCallList(4)
        out["after_call"] = _snapshot(gl, pnames=["GL_CURRENT_COLOR", "GL_CURRENT_NORMAL"])
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    for key in expected:
        assert_same_values(expected[key], actual[key])


@pytest.mark.parametrize("set_color_first", [False, True])
def test_list_geometry_takes_the_current_color_when_called(check, set_color_first):
    def scene(gl, glu):
        gl.glNewList(3, gl.GL_COMPILE)
        if set_color_first:
            gl.glColor3f(0.1, 0.8, 0.3)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glEndList()
        gl.glColor3f(0.9, 0.4, 0.2)
        gl.glScalef(0.5, 0.5, 1)
        gl.glCallList(3)
        gl.glColor3f(0.2, 0.4, 0.9)
        gl.glTranslatef(0.9, 0.9, 0)
        gl.glCallList(3)
    check(scene)


def test_color_set_after_some_vertices(check):
    """The first vertices take the call-time color, the rest the list's.

    Independent triangles: Mesa 22.3 drops a triangle from a strip when a
    list brings in a new attribute in the middle of it (its vbo_save wraps
    the primitive); fixedfunc keeps the strip whole.
    """
    def scene(gl, glu):
        gl.glNewList(2, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLES)
        for k in range(9):
            if k == 4:
                gl.glColor3f(0.1, 0.9, 0.5)
            gl.glVertex2f(-0.8 + 0.2 * k, 0.3 if k % 2 else -0.3)
        gl.glEnd()
        gl.glEndList()
        gl.glColor3f(0.9, 0.2, 0.2)
        gl.glCallList(2)
        gl.glColor3f(0.3, 0.3, 0.9)
        gl.glTranslatef(0.0, 0.5, 0.0)
        gl.glCallList(2)
    check(scene)


@pytest.mark.parametrize("flat", [False, True])
@pytest.mark.parametrize("polygon_mode", ["GL_FILL", "GL_LINE"])
def test_list_geometry_uses_state_at_call_time(check, flat, polygon_mode):
    def scene(gl, glu):
        gl.glNewList(6, gl.GL_COMPILE)
        gl.glBegin(gl.GL_QUADS)
        for k, (x, y) in enumerate(((-0.8, -0.8), (0.7, -0.9), (0.8, 0.8), (-0.9, 0.6))):
            gl.glColor3f(*[(1.0 if j == k % 3 else 0.1) for j in range(3)])
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glBegin(gl.GL_POLYGON)
        for k in range(6):
            a = math.radians(60 * k)
            gl.glColor3f(0.5 + 0.5 * math.cos(a), 0.5, 0.5 + 0.5 * math.sin(a))
            gl.glVertex2f(0.3 * math.cos(a), 0.3 * math.sin(a))
        gl.glEnd()
        gl.glEndList()
        gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, polygon_mode))
        gl.glCallList(6)
    check(scene)


def test_lit_list(check):
    def scene(gl, glu):
        gl.glNewList(1, gl.GL_COMPILE)
        sphere(gl, radius=0.5)
        gl.glEndList()
        lights_on(gl, 0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1, 1, 1, 1])
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20)
        gl.glTranslatef(-0.4, 0, 0)
        gl.glCallList(1)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(0.2, 0.5, 0.9)
        gl.glTranslatef(0.8, 0, 0)
        gl.glCallList(1)
    check(scene)


def test_material_between_begin_and_end_in_a_list(check):
    def scene(gl, glu):
        gl.glNewList(2, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for k in range(10):
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [k / 9, 0.4, 1 - k / 9, 1])
            gl.glNormal3f(0, 0, 1)
            gl.glVertex2f(-0.9 + 0.2 * k, 0.2 if k % 2 else -0.2)
        gl.glEnd()
        gl.glEndList()
        lights_on(gl, 0)
        gl.glCallList(2)
        gl.glTranslatef(0, 0.5, 0)
        gl.glCallList(2)
    check(scene)


def test_list_called_between_begin_and_end(check):
    def scene(gl, glu):
        gl.glNewList(8, gl.GL_COMPILE)  # vertices only: part of the caller's primitive
        gl.glColor3f(0.9, 0.6, 0.1)
        gl.glVertex2f(0.8, -0.6)
        gl.glVertex2f(0.7, 0.7)
        gl.glEndList()
        gl.glBegin(gl.GL_POLYGON)
        gl.glColor3f(0.1, 0.3, 0.9)
        gl.glVertex2f(-0.8, -0.7)
        gl.glCallList(8)
        gl.glVertex2f(-0.6, 0.8)
        gl.glEnd()
    check(scene)


def test_list_opening_a_primitive_the_caller_closes(check):
    def scene(gl, glu):
        gl.glNewList(3, gl.GL_COMPILE)
        gl.glBegin(gl.GL_LINE_STRIP)
        gl.glColor3f(1, 0.3, 0.3)
        gl.glVertex2f(-0.9, -0.9)
        gl.glVertex2f(-0.3, 0.8)
        gl.glEndList()
        gl.glLineWidth(3)
        gl.glCallList(3)
        gl.glVertex2f(0.3, -0.8)
        gl.glVertex2f(0.9, 0.9)
        gl.glEnd()
    check(scene)


def test_call_list_wrapper_does_what_gl_call_list_does():
    """The checked glCallList makes gl.glCallList's body itself (gl._direct's
    second shape: ``if not _s.call_list(list): _list_ran()``; glMaterialfv
    its third, the parameters passed on) and returns None, as PyOpenGL's
    does, for a prebuilt object and for a list that runs its commands (one
    leaving a glBegin open, which the next calls are in)."""
    from fixedfunc import gl
    assert gl._direct(gl._unchecked.glCallList) == ("call_list", "_list_ran", False)
    assert gl._direct(gl._unchecked.glMaterialfv) == ("material_color", "_material_vector", True)
    with fixedfunc.headless(16, 16) as ctx:
        gl.glNewList(1, gl.GL_COMPILE)
        _triangle(gl, 0.0, 0.0, 0.5)
        gl.glEndList()
        gl.glNewList(2, gl.GL_COMPILE)
        gl.glBegin(gl.GL_POINTS)
        gl.glEndList()
        assert gl.glCallList(1) is None
        assert gl.glCallList(2) is None
        assert ctx.state.asm.mode is not None  # (the list's glBegin is open)
        gl.glVertex2f(0.0, 0.0)
        gl.glEnd()
        assert gl.glGetError() == gl.GL_NO_ERROR
    ctx.release()


@pytest.mark.parametrize("type_", ["GL_BYTE", "GL_UNSIGNED_BYTE", "GL_SHORT", "GL_UNSIGNED_SHORT",
                                   "GL_INT", "GL_UNSIGNED_INT", "GL_FLOAT", "GL_2_BYTES",
                                   "GL_3_BYTES", "GL_4_BYTES"])
def test_call_lists_with_base_and_types(check, type_):
    names = [0, 2, 3, 1]
    raw = {"GL_2_BYTES": bytes(b for n in names for b in (0, n)),
           "GL_3_BYTES": bytes(b for n in names for b in (0, 0, n)),
           "GL_4_BYTES": bytes(b for n in names for b in (0, 0, 0, n))}

    def scene(gl, glu):
        base = gl.glGenLists(4)
        for i in range(4):
            gl.glNewList(base + i, gl.GL_COMPILE)
            gl.glColor3f(0.2 + 0.2 * i, 0.9 - 0.2 * i, 0.5)
            _triangle(gl, -0.6 + 0.4 * i, -0.5 + 0.3 * i, 0.15, colored=False)
            gl.glTranslatef(0.05, 0.1, 0)
            gl.glEndList()
        gl.glListBase(base)
        if type_ in raw:
            gl.glCallLists(len(names), getattr(gl, type_), raw[type_])
        elif type_ == "GL_FLOAT":
            gl.glCallLists(len(names), gl.GL_FLOAT, np.array(names, np.float32))
        else:
            dtype = {"GL_BYTE": np.int8, "GL_UNSIGNED_BYTE": np.uint8, "GL_SHORT": np.int16,
                     "GL_UNSIGNED_SHORT": np.uint16, "GL_INT": np.int32,
                     "GL_UNSIGNED_INT": np.uint32}[type_]
            gl.glCallLists(len(names), getattr(gl, type_), np.array(names, dtype))
    check(scene)


def test_call_lists_pyopengl_forms(check):
    def scene(gl, glu):
        for i in range(3):
            gl.glNewList(65 + i, gl.GL_COMPILE)  # "A", "B", "C"
            _triangle(gl, -0.6 + 0.6 * i, 0.0, 0.2)
            gl.glEndList()
        gl.glCallLists(b"ACB")
        gl.glTranslatef(0, 0.5, 0)
        gl.glCallLists([65, 67])
    check(scene)


def test_arrays_are_read_when_the_list_is_compiled(check):
    def scene(gl, glu):
        verts = np.array([[-0.8, -0.8], [0.0, -0.8], [-0.4, 0.0], [0.2, 0.2], [0.9, 0.2],
                          [0.5, 0.9]], np.float32)
        colors = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1], [1, 0, 1]],
                          np.float32)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)   # not compiled: happens now
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, verts)
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)    # not compiled either
        gl.glColorPointer(3, gl.GL_FLOAT, 0, colors)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, np.array([3, 4, 5], np.uint32))
        gl.glBegin(gl.GL_POINTS)
        gl.glArrayElement(4)
        gl.glEnd()
        gl.glEndList()
        verts[:] = 0  # later changes do not reach the list
        colors[:] = 0
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glPointSize(5)
        gl.glCallList(1)
    check(scene)


def test_list_queries_and_immediate_commands(backend):
    def fn(gl, glu):
        out = {"idle": _snapshot(gl, pnames=["GL_LIST_INDEX", "GL_LIST_MODE", "GL_LIST_BASE",
                                              "GL_MAX_LIST_NESTING"])}
        first = gl.glGenLists(3)
        out["first"] = np.int32(first)
        out["is"] = np.array([gl.glIsList(n) for n in range(6)], np.uint8)
        gl.glListBase(17)
        gl.glNewList(first + 1, gl.GL_COMPILE)
        gl.glTranslatef(1, 2, 3)  # compiled: the matrix does not change yet
        out["compiling"] = _snapshot(gl, pnames=["GL_LIST_INDEX", "GL_LIST_MODE",
                                                  "GL_MODELVIEW_MATRIX", "GL_LIST_BASE"])
        gl.glEndList()
        out["compiled"] = _snapshot(gl, pnames=["GL_LIST_INDEX", "GL_MODELVIEW_MATRIX"])
        gl.glCallList(first + 1)
        out["called"] = _snapshot(gl, pnames=["GL_MODELVIEW_MATRIX"])
        gl.glDeleteLists(first, 2)
        out["deleted"] = np.array([gl.glIsList(n) for n in range(6)], np.uint8)
        out["next"] = np.int32(gl.glGenLists(2))
        out["zero"] = np.int32(gl.glGenLists(0))
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    for key in expected:
        if isinstance(expected[key], dict):
            assert_same_values(expected[key], actual[key])
        else:
            assert_same_values({key: expected[key]}, {key: actual[key]})


LIST_ERRORS = {
    "new_list_zero": [("glNewList", (0, "GL_COMPILE"))],
    "new_list_bad_mode": [("glNewList", (1, "GL_FRONT"))],
    "new_list_inside_new_list": [("glNewList", (1, "GL_COMPILE")), ("glNewList", (2, "GL_COMPILE")),
                                 ("glEndList", ())],
    "end_list_without_new_list": [("glEndList", ())],
    "gen_lists_negative": [("glGenLists", (-1,))],
    "delete_lists_negative": [("glDeleteLists", (1, -1))],
    "new_list_inside_begin_end": [("glBegin", ("GL_POINTS",)), ("glNewList", (1, "GL_COMPILE")),
                                  ("glEnd", ())],
    "error_at_call_not_compile": [("glNewList", (1, "GL_COMPILE")), ("glPopMatrix", ()),
                                  ("glEndList", ()), ("glCallList", (1,))],
    "call_lists_bad_type": [("glCallLists", (2, "GL_DOUBLE", b"\x00" * 16))],
    "call_lists_negative": [("glCallLists", (-2, "GL_UNSIGNED_BYTE", b"\x00\x00"))],
}


@pytest.mark.parametrize("name", sorted(LIST_ERRORS))
def test_list_errors_match_mesa(backend, name):
    def fn(gl, glu):
        from OpenGL.error import GLError as PyGLError
        errors = []
        for func, args in LIST_ERRORS[name]:
            args = [getattr(gl, a) if isinstance(a, str) else a for a in args]
            try:
                if func == "glCallLists" and gl.__name__.startswith("OpenGL"):
                    import ctypes
                    from OpenGL.raw.GL.VERSION.GL_1_0 import glCallLists
                    glCallLists(args[0], args[1], ctypes.c_char_p(args[2]))
                else:
                    getattr(gl, func)(*args)
                errors.append(None)
            except (PyGLError, fixedfunc.GLError) as exc:
                errors.append(int(exc.err))
        return {"errors": errors, "index": gl.glGetIntegerv(gl.GL_LIST_INDEX),
                "matrix": gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)}
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    assert any(e is not None for e in expected["errors"]), "no error on Mesa"
    if "begin_end" in name:
        # PyOpenGL reports an error made inside glBegin/glEnd at glEnd.
        first = [next(e for e in r["errors"] if e is not None) for r in (expected, actual)]
        assert first[0] == first[1]
    else:
        assert actual["errors"] == expected["errors"]
    assert_same_values({k: v for k, v in expected.items() if k != "errors"},
                       {k: v for k, v in actual.items() if k != "errors"})


def test_calling_a_200k_triangle_list_runs_no_python_per_vertex(backend):
    """The geometry is on the GPU: the call's Python work does not grow with it."""
    import cProfile
    import gc
    import pstats
    from fixedfunc import gl
    n = 100_000  # quads: 200k triangles
    xs = np.linspace(-1, 1, n, dtype=np.float32)
    with fixedfunc.headless(64, 64, backend=backend) as ctx:
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glColor3f(0.4, 0.8, 0.2)
        gl.glBegin(gl.GL_QUADS)
        for x in xs:
            gl.glVertex2f(x, -0.5)
            gl.glVertex2f(x + 0.001, -0.5)
            gl.glVertex2f(x + 0.001, 0.5)
            gl.glVertex2f(x, 0.5)
        gl.glEnd()
        gl.glEndList()
        gl.glCallList(1)  # the first call makes the index list and program
        gl.glFinish()
        # (no collection inside: a finalizer run by the collector is not the
        # call's work; one run counted 503 calls, unexplained, not reproduced)
        gc.collect()
        gc.disable()
        try:
            profile = cProfile.Profile()
            profile.enable()
            gl.glCallList(1)
            gl.glFinish()
            profile.disable()
        finally:
            gc.enable()
        stats = pstats.Stats(profile)
        calls = stats.total_calls
        # (the most called functions, for the message)
        most = sorted(((n, f"{f[0].rsplit('/', 1)[-1]}:{f[1]} {f[2]}")
                       for f, (_, n, *_) in stats.stats.items()), reverse=True)[:12]
        frame = ctx.read_array()
    ctx.release()
    assert calls < 300, f"{calls} Python function calls for one glCallList: {most}"
    assert not testing.image_is_blank(frame)


def test_edge_flags_in_a_list(check):
    def scene(gl, glu):
        gl.glNewList(4, gl.GL_COMPILE)
        gl.glBegin(gl.GL_POLYGON)
        for k in range(6):
            a = math.radians(60 * k)
            gl.glEdgeFlag(k % 2 == 0)
            gl.glColor3f(0.5 + 0.5 * math.cos(a), 0.5, 0.5 + 0.5 * math.sin(a))
            gl.glVertex2f(0.8 * math.cos(a), 0.8 * math.sin(a))
        gl.glEnd()
        gl.glEdgeFlag(True)
        gl.glEndList()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glLineWidth(3)
        gl.glCallList(4)
    check(scene)


@pytest.mark.parametrize("lit", [False, True], ids=["unlit", "lit"])
def test_replayed_quads_split_as_list_draws(check, lit):
    """A list primitive fixedfunc cannot prebuild (here: materials between
    its vertices) is replayed, but Mesa still draws it as the indexed draw
    its list compiler made: GL_QUADS split (0, 1, 3), (1, 2, 3), not as the
    fan immediate mode uses.  Found by the fuzzer (seed 1014).  Lit, a few
    interpolated colors land 1/255 apart: Mesa's reference is a pbuffer,
    which llvmpipe rasterizes y-flipped (tests/test_fuzz.py, cause 1); the
    wrong split is off by up to 255 on a third of the quad."""
    corners = ((-0.6, -0.6), (0.6, -0.5), (0.5, 0.6), (-0.6, 0.5))
    colors = ((1, 0, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1), (1, 1, 1, 1))

    def scene(gl, glu):
        if lit:
            lights_on(gl)
        gl.glNewList(5, gl.GL_COMPILE)
        gl.glBegin(gl.GL_QUADS)
        for (x, y), c in zip(corners, colors):
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, c)
            gl.glColor4fv(c)
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glEndList()
        gl.glCallList(5)

    check(scene, 48, 48)


def test_compiled_primitives_take_the_edge_flag_current_at_the_call(check):
    """A list primitive that sets no edge flag gets the current one when the
    list runs, as its glVertex calls would (fuzz seed 40201): with
    glEdgeFlag(GL_FALSE) its outline is not drawn."""
    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        gl.glVertex2f(-0.04, -0.61)
        gl.glVertex2f(0.41, 0.65)
        gl.glVertex2f(-0.63, 0.3)
        gl.glEnd()
        gl.glEndList()
        gl.glEdgeFlag(gl.GL_FALSE)
        gl.glCallList(1)
        gl.glEdgeFlag(gl.GL_TRUE)
        gl.glTranslatef(0.3, 0.1, 0)
        gl.glCallList(1)

    check(scene, 48, 48, off_threshold=0, max_off_fraction=0)


def test_compile_and_execute_runs_commands_with_the_callers_values():
    """Mesa's save_* functions keep GLfloat copies but run the command with the
    caller's arguments: glClearDepth(0.8) in GL_COMPILE_AND_EXECUTE reads back
    as 0.8; calling the list later gives the float copy (fuzz seed 60379)."""
    def fn(gl, glu):
        gl.glNewList(1, gl.GL_COMPILE_AND_EXECUTE)
        gl.glClearDepth(0.8)
        gl.glDepthRange(0.1, 0.7)
        gl.glEndList()
        now = (int(gl.glGetIntegerv(gl.GL_DEPTH_CLEAR_VALUE)),
               [int(v) for v in gl.glGetIntegerv(gl.GL_DEPTH_RANGE)])
        gl.glClearDepth(1.0)
        gl.glDepthRange(0.0, 1.0)
        gl.glCallList(1)
        later = (int(gl.glGetIntegerv(gl.GL_DEPTH_CLEAR_VALUE)),
                 [int(v) for v in gl.glGetIntegerv(gl.GL_DEPTH_RANGE)])
        return now, later
    expected = testing.run_mesa(fn)
    assert expected[0] != expected[1]  # the executed values are not the compiled ones
    for backend in ("egl", "osmesa"):
        assert testing.run_fixedfunc(fn, backend) == expected


def test_matrix_commands_act_on_the_stack_current_when_the_list_runs(check):
    """A list's matrix commands, resolved when it is compiled (in
    GL_MODELVIEW), act on the stack current when it runs: the texture
    matrix (the quad drawn before it keeps the matrix it was drawn with),
    the projection, and the one a glMatrixMode inside the list picks."""
    image = np.random.default_rng(14).integers(0, 256, (4, 4, 4), dtype=np.uint8)

    def scene(gl, glu):
        nearest_texture(gl, 1, image)
        move = gl.glGenLists(2)
        gl.glNewList(move, gl.GL_COMPILE)
        gl.glTranslatef(0.25, 0.1, 0)
        gl.glRotatef(20, 0, 0, 1)
        gl.glScalef(1.5, 1.2, 1)
        gl.glEndList()
        gl.glNewList(move + 1, gl.GL_COMPILE)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glScalef(0.5, 2.0, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0, -0.5, 0)
        gl.glEndList()

        def quad(x, y):
            textured_quad(gl, x, y)
        quad(-0.9, 0.5)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glCallList(move)
        quad(-0.4, 0.5)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glCallList(move)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        quad(0.1, 0.5)
        gl.glCallList(move + 1)
        quad(-0.4, 0.0)
    check(scene)


def test_list_called_is_the_reset_and_the_reissue(backend, monkeypatch):
    """Assembler.list_called (a list's call drawn, its final values issued)
    leaves the format model as reset_format() then append_current() do:
    list calls with glColor, glMaterial, glNormal, a glBegin/glEnd and
    glColorMaterial between them, the model's state after each call
    compared with the two-step path's."""
    import fixedfunc
    from fixedfunc import gl, immediate

    fields = ("fmt", "fmt_count", "fmt_need", "_fmt_pending", "_fmt_record", "flushed",
              "material_color", "_color_before", "_fmt_segment", "color_frozen_at")

    def run():
        seen = []
        with fixedfunc.headless(32, 32, backend=backend) as ctx:
            asm = ctx.state.asm
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
            lst = gl.glGenLists(2)
            for name, color in ((lst, True), (lst + 1, False)):
                gl.glNewList(name, gl.GL_COMPILE)
                gl.glBegin(gl.GL_TRIANGLES)
                if color:
                    gl.glColor3f(0.2, 0.7, 0.4)
                for x, y in ((-1, -1), (1, -1), (0, 1)):
                    gl.glNormal3f(0.1 * x, 0.2 * y, 1.0)
                    gl.glVertex2f(0.1 * x, 0.1 * y)
                gl.glEnd()
                gl.glEndList()
            between = [lambda k: None, lambda k: gl.glColor3f(k / 40, 0.5, 0.5),
                       lambda k: gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (k / 40, 1, 0, 1)),
                       lambda k: gl.glNormal3f(0, k / 40, 1),
                       lambda k: (gl.glBegin(gl.GL_POINTS), gl.glVertex2f(0.5, k / 40),
                                  gl.glEnd()),
                       lambda k: gl.glEnable(gl.GL_COLOR_MATERIAL) if k == 20 else None]
            for k in range(40):
                between[k % len(between)](k)
                gl.glTranslatef(0.01, 0.0, 0.0)
                gl.glCallList(lst + (k // 7) % 2)
                seen.append(tuple(getattr(asm, f) for f in fields) + (asm.stream.tobytes(),))
            gl.glFinish()
            frame = ctx.read_array()
        ctx.release()
        return seen, frame

    fused, frame = run()
    assert not (frame == frame[0, 0]).all()

    def two_steps(self, records, ends=False):
        self.reset_format()
        self.append_current(records)
    monkeypatch.setattr(immediate.Assembler, "list_called", two_steps)
    steps, frame2 = run()
    assert fused == steps
    assert (frame == frame2).all()
