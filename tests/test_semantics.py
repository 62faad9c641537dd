"""Exact semantics under call sequences real programs make (issue [4]).

Each test runs the same calls through Mesa's compatibility profile and
through fixedfunc and compares what GL reports or draws.
"""
import numpy as np
import pytest

from fixedfunc import testing



def ortho(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.2, 1.2, -1.2, 1.2, -2, 2)
    gl.glMatrixMode(gl.GL_MODELVIEW)


def _array_quad(gl):
    verts = np.array([[-0.9, -0.9, 0], [-0.3, -0.9, 0], [-0.3, -0.3, 0], [-0.9, -0.3, 0]],
                     np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def _triangle(gl):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0.5, 0)
    gl.glVertex2f(-0.5, -0.5)
    gl.glVertex2f(0.5, -0.5)
    gl.glVertex2f(0.0, 0.5)
    gl.glEnd()


def test_immediate_after_array_draw_takes_the_new_matrices(check):
    """glDrawArrays, glTranslatef, then glBegin/glEnd: the triangle moves."""
    def scene(gl, glu):
        ortho(gl)
        _array_quad(gl)
        gl.glTranslatef(0.5, 0.2, 0)
        _triangle(gl)
    check(scene)


def test_immediate_after_list_call_takes_the_new_matrices(check):
    def scene(gl, glu):
        ortho(gl)
        quad = gl.glGenLists(1)
        gl.glNewList(quad, gl.GL_COMPILE)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-0.9, -0.9), (-0.3, -0.9), (-0.3, -0.3), (-0.9, -0.3)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glEndList()
        gl.glCallList(quad)
        gl.glRotatef(30, 0, 0, 1)
        _triangle(gl)
        gl.glTranslatef(0.2, 0.2, 0)
        gl.glCallList(quad)
        gl.glTranslatef(-0.4, 0.1, 0)
        _triangle(gl)
    check(scene)


def test_quadric_after_array_draw_takes_the_new_matrices(check):
    def scene(gl, glu):
        ortho(gl)
        _array_quad(gl)
        gl.glTranslatef(0.4, 0.4, 0)
        q = glu.gluNewQuadric()
        glu.gluDisk(q, 0.0, 0.3, 12, 2)
        glu.gluDeleteQuadric(q)
    check(scene)


# -- error timing: which call raises, with which code -------------------------
# A step is (function, args); "L0".."L3" in args name lists from glGenLists,
# "GL_..." strings are enums, "glu." functions are GLU's.  The timeline is,
# for every step, None or (GL error code, the function that raised it), and
# then the state at the end.  PyOpenGL reads glGetError after each call, does
# not check between glBegin and glEnd (the error surfaces at glEnd, even when
# glBegin itself failed) and does not check GLU calls.
BAD = 0x1234

TIMELINES = {
    "inside_begin_surfaces_at_end": [
        ("glBegin", ("GL_TRIANGLES",)), ("glEnable", ("GL_DEPTH_TEST",)),
        ("glVertex3f", (0, 0, 0)), ("glTranslatef", (1, 0, 0)), ("glEnd", ()),
        ("glIsEnabled", ("GL_DEPTH_TEST",))],
    "failed_begin_suspends_checks_until_end": [
        ("glBegin", (15,)), ("glPopMatrix", ()), ("glEnable", ("GL_DEPTH_TEST",)),
        ("glTranslatef", (0.25, 0, 0)), ("glEnd", ()), ("glPopMatrix", ())],
    "nested_begin": [
        ("glBegin", ("GL_POINTS",)), ("glBegin", ("GL_LINES",)), ("glEnd", ()), ("glEnd", ())],
    "list_leaves_begin_open": [
        ("glNewList", ("L0", "GL_COMPILE")), ("glBegin", ("GL_TRIANGLES",)), ("glEndList", ()),
        ("glNewList", ("L1", "GL_COMPILE")), ("glEnd", ()), ("glEndList", ()),
        ("glCallList", ("L0",)), ("glVertex3f", (0, 0, 0)), ("glColor3f", (1, 0, 0)),
        ("glMaterialf", ("GL_FRONT", "GL_SHININESS", 500.0)),
        ("glCallList", ("L1",)), ("glIsEnabled", ("GL_LIGHTING",))],
    "error_in_a_list_skips_only_that_command": [
        ("glNewList", ("L0", "GL_COMPILE")), ("glPopMatrix", ()), ("glEnable", (BAD,)),
        ("glTranslatef", (0.5, 0, 0)), ("glEnable", ("GL_CULL_FACE",)), ("glEndList", ()),
        ("glNewList", ("L1", "GL_COMPILE")), ("glRotatef", (30, 0, 0, 1)), ("glEndList", ()),
        ("glCallList", ("L0",)), ("glCallLists", (["L0", "L1"],)), ("glIsEnabled", ("GL_CULL_FACE",))],
    "error_in_a_list_inside_a_primitive": [
        ("glNewList", ("L0", "GL_COMPILE")), ("glBegin", ("GL_TRIANGLES",)),
        ("glEnable", ("GL_DEPTH_TEST",)), ("glVertex3f", (0, 0, 0)), ("glEnd", ()),
        ("glScalef", (2, 2, 2)), ("glEndList", ()), ("glCallList", ("L0",)),
        ("glIsEnabled", ("GL_DEPTH_TEST",))],
    "errors_while_compiling_come_when_called": [
        ("glNewList", ("L0", "GL_COMPILE")), ("glPopMatrix", ()), ("glEnable", (BAD,)),
        ("glDrawArrays", ("GL_TRIANGLES", 0, -1)), ("glBegin", ("GL_TRIANGLES",)),
        ("glBegin", ("GL_TRIANGLES",)), ("glEnd", ()), ("glEnd", ()),
        ("glNewList", ("L1", "GL_COMPILE")), ("glEndList", ()), ("glCallList", ("L0",)),
        ("glGetError", ())],
    "compile_and_execute_errors_at_the_call": [
        ("glNewList", ("L0", "GL_COMPILE_AND_EXECUTE")), ("glTranslatef", (0.5, 0, 0)),
        ("glPopMatrix", ()), ("glEnable", (BAD,)), ("glScalef", (2, 1, 1)), ("glEndList", ()),
        ("glCallList", ("L0",))],
    "glu_inside_begin_surfaces_at_end": [
        ("glBegin", ("GL_POINTS",)), ("glu.gluOrtho2D", (-1, 1, -1, 1)), ("glEnd", ())],
    "glu_error_surfaces_at_the_next_gl_call": [
        ("glNewList", ("L0", "GL_COMPILE")), ("glBegin", ("GL_POINTS",)), ("glEndList", ()),
        ("glNewList", ("L1", "GL_COMPILE")), ("glEnd", ()), ("glEndList", ()),
        ("glCallList", ("L0",)), ("glu.gluPerspective", (40, 1, 1, 10)), ("glCallList", ("L1",)),
        ("glLoadIdentity", ())],
}
TIMELINE_STATE = ["GL_MODELVIEW_MATRIX", "GL_MODELVIEW_STACK_DEPTH", "GL_CURRENT_COLOR",
                  "GL_DEPTH_TEST", "GL_CULL_FACE", "GL_LIST_INDEX", "GL_LIST_MODE"]


def _timeline(steps, checking=True, pixels=False):
    def fn(gl, glu):
        import fixedfunc
        from OpenGL.error import GLError as PyGLError
        lists = gl.glGenLists(4)
        names = {f"L{i}": lists + i for i in range(4)}

        def arg(a):
            if isinstance(a, list):
                return [arg(x) for x in a]
            if isinstance(a, str):
                return names[a] if a in names else getattr(gl, a)
            if isinstance(a, np.ndarray):
                return a
            return a
        out = []
        if pixels:
            gl.glClearColor(0.0, 0.0, 0.25, 1.0)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        if not checking:
            fixedfunc.ERROR_CHECKING = False
        try:
            for func, args in steps:
                target = getattr(glu, func[4:]) if func.startswith("glu.") else getattr(gl, func)
                try:
                    result = target(*[arg(a) for a in args])
                    out.append(("ok", None if result is None else np.asarray(result).tolist()))
                except (PyGLError, fixedfunc.GLError) as exc:
                    out.append((int(exc.err), getattr(exc.baseOperation, "__name__", None)))
        finally:
            fixedfunc.ERROR_CHECKING = True
        gl.glGetError()
        state = {n: np.asarray(gl.glGetFloatv(getattr(gl, n))).tolist() for n in TIMELINE_STATE}
        if pixels:
            gl.glFinish()
            data = gl.glReadPixels(0, 0, 32, 32, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
            return out, state, np.frombuffer(data, np.uint8).reshape(32, 32, 4)[::-1].copy()
        return out, state
    return fn


@pytest.mark.parametrize("name", sorted(TIMELINES))
def test_errors_are_raised_when_pyopengl_raises_them(backend, name):
    fn = _timeline(TIMELINES[name])
    expected = testing.run_mesa(fn)
    assert any(isinstance(step[0], int) for step in expected[0]), "no error on Mesa"
    actual = testing.run_fixedfunc(fn, backend)
    assert actual[0] == expected[0]
    assert actual[1] == expected[1]


# Where a list leaves a glBegin open, PyOpenGL's own glGetError is an error
# (that only happens with checking on), so those timelines differ by design.
UNCHECKED_TIMELINES = sorted(set(TIMELINES) - {"list_leaves_begin_open",
                                               "glu_error_surfaces_at_the_next_gl_call"})


@pytest.mark.parametrize("name", UNCHECKED_TIMELINES)
def test_errors_are_recorded_when_checking_is_off(backend, name):
    """With checking off nothing raises; each glGetError returns the first
    error recorded since the last one, and the state ends up the same."""
    # glGetError after every call outside glBegin/glEnd, where PyOpenGL
    # would have read it.
    steps, depth = [], 0
    for step in TIMELINES[name]:
        steps.append(step)
        depth = max(depth + {"glBegin": 1, "glEnd": -1}.get(step[0], 0), 0)
        if depth == 0 and not step[0].startswith("glu.") and step[0] != "glGetError":
            steps.append(("glGetError", ()))
    expected = testing.run_mesa(_timeline(steps))
    actual = testing.run_fixedfunc(_timeline(steps, checking=False), backend)
    assert all(status == "ok" for status, _ in actual[0])
    got = [value for (func, _), (_, value) in zip(steps, actual[0]) if func == "glGetError"]
    # What Mesa raised through PyOpenGL is what fixedfunc must record: the
    # first error since the last glGetError.
    want, first = [], 0
    for (func, _), (status, _) in zip(steps, expected[0]):
        code = status if isinstance(status, int) else 0
        if func == "glGetError":
            want.append(first)
            first = 0
        elif not first:
            first = code
    assert any(want)
    assert got == want
    assert actual[1] == expected[1]


# -- display lists: what Mesa's list compiler does with bad nesting ------------
TRIANGLE = [("glVertex3f", (-0.5, -0.5, 0)), ("glVertex3f", (0.5, -0.5, 0)),
            ("glVertex3f", (0.0, 0.5, 0))]
LIST_TIMELINES = {
    # A stray glEnd is compiled; when the list runs outside glBegin/glEnd it
    # is GL_INVALID_OPERATION, and the rest of the list still draws.
    "stray_end_then_primitive": [("glNewList", ("L0", "GL_COMPILE")), ("glEnd", ()),
                                 ("glColor3f", (1, 0, 0)), ("glBegin", ("GL_TRIANGLES",))]
    + TRIANGLE + [("glEnd", ()), ("glEndList", ()), ("glCallList", ("L0",))],
    "primitive_then_stray_end": [("glNewList", ("L0", "GL_COMPILE")),
                                 ("glBegin", ("GL_TRIANGLES",))] + TRIANGLE
    + [("glEnd", ()), ("glEnd", ()), ("glEndList", ()), ("glCallList", ("L0",))],
    # A glBegin inside a compiled primitive: GL_INVALID_OPERATION when the
    # list runs, and the primitive goes on in its first mode.
    "nested_begin_same_mode": [("glNewList", ("L0", "GL_COMPILE")),
                               ("glBegin", ("GL_TRIANGLES",)), ("glBegin", ("GL_TRIANGLES",))]
    + TRIANGLE + [("glEnd", ()), ("glEndList", ()), ("glCallList", ("L0",))],
    "nested_begin_other_mode": [("glNewList", ("L0", "GL_COMPILE")),
                                ("glBegin", ("GL_LINES",)), ("glBegin", ("GL_TRIANGLES",))]
    + TRIANGLE + [("glEnd", ()), ("glTranslatef", (0.1, 0, 0)), ("glEndList", ()),
                  ("glCallList", ("L0",))],
    "nested_begin_after_a_vertex": [("glNewList", ("L0", "GL_COMPILE")),
                                    ("glBegin", ("GL_QUADS",)), TRIANGLE[0],
                                    ("glBegin", ("GL_TRIANGLES",))]
    + TRIANGLE + [("glEnd", ()), ("glEndList", ()), ("glCallList", ("L0",))],
    "bad_begin_mode": [("glNewList", ("L0", "GL_COMPILE")), ("glBegin", (15,))] + TRIANGLE
    + [("glEnd", ()), ("glScalef", (0.5, 0.5, 1)), ("glBegin", ("GL_TRIANGLES",))] + TRIANGLE
    + [("glEnd", ()), ("glEndList", ()), ("glCallList", ("L0",))],
    # A list whose primitive runs inside the caller's glBegin/glEnd: Mesa
    # skips its whole vertex list with GL_INVALID_OPERATION.
    "list_primitive_inside_begin": [("glNewList", ("L0", "GL_COMPILE")),
                                    ("glBegin", ("GL_TRIANGLES",))] + TRIANGLE
    + [("glEnd", ()), ("glEndList", ()), ("glBegin", ("GL_POINTS",)), ("glCallList", ("L0",)),
       ("glEnd", ())],
    # Vertices without a glBegin join the caller's primitive.
    "list_vertices_inside_begin": [("glNewList", ("L0", "GL_COMPILE"))] + TRIANGLE
    + [("glEndList", ()), ("glBegin", ("GL_TRIANGLES",)), ("glCallList", ("L0",)), ("glEnd", ())],
    "list_opens_caller_closes": [("glNewList", ("L0", "GL_COMPILE")),
                                 ("glBegin", ("GL_TRIANGLES",))] + TRIANGLE[:2]
    + [("glEndList", ()), ("glCallList", ("L0",))] + TRIANGLE[2:] + [("glEnd", ())],
    # Arrays compiled into a list are checked as Mesa's compiler checks them.
    "arrays_checked_when_called": [
        ("glEnableClientState", ("GL_VERTEX_ARRAY",)),
        ("glVertexPointer", (3, "GL_FLOAT", 0, np.array([v[1] for v in TRIANGLE], np.float32))),
        ("glNewList", ("L0", "GL_COMPILE")),
        ("glDrawElements", ("GL_TRIANGLES", 3, "GL_FLOAT", np.arange(3, dtype=np.uint32))),
        ("glDrawArrays", (77, 0, 3)), ("glDrawElements", ("GL_TRIANGLES", -1, "GL_UNSIGNED_INT",
                                                          np.arange(3, dtype=np.uint32))),
        ("glDrawArrays", ("GL_TRIANGLES", 0, 3)), ("glEndList", ()),
        ("glCallList", ("L0",)), ("glNewList", ("L1", "GL_COMPILE")),
        ("glDrawArrays", (77, 0, 3)), ("glEndList", ()), ("glCallList", ("L1",))],
    # Inside a compiled primitive, glDrawArrays gets a primitive of its own,
    # and the open one is lost: the list's glEnd is then a stray one.
    "arrays_inside_a_compiled_primitive": [
        ("glEnableClientState", ("GL_VERTEX_ARRAY",)),
        ("glVertexPointer", (3, "GL_FLOAT", 0, np.array([v[1] for v in TRIANGLE], np.float32))),
        ("glNewList", ("L0", "GL_COMPILE")), ("glBegin", ("GL_POINTS",)),
        ("glVertex3f", (0.7, 0.7, 0)), ("glDrawArrays", ("GL_TRIANGLES", 0, 3)),
        ("glVertex3f", (0.8, 0.1, 0)), ("glEnd", ()), ("glEndList", ()), ("glCallList", ("L0",))],
    "arrays_compile_and_execute": [
        ("glEnableClientState", ("GL_VERTEX_ARRAY",)),
        ("glVertexPointer", (3, "GL_FLOAT", 0, np.array([v[1] for v in TRIANGLE], np.float32))),
        ("glNewList", ("L0", "GL_COMPILE_AND_EXECUTE")),
        ("glDrawArrays", ("GL_TRIANGLES", 0, -1)),
        ("glDrawElements", ("GL_TRIANGLES", 3, "GL_FLOAT", np.arange(3, dtype=np.uint32))),
        ("glTranslatef", (0.2, 0, 0)), ("glDrawArrays", ("GL_TRIANGLES", 0, 3)), ("glEndList", ()),
        ("glCallList", ("L0",))],
    # GL_COMPILE_AND_EXECUTE runs each command as it is compiled: queries in
    # the middle see the state of then.
    "compile_and_execute_queries_in_between": [
        ("glNewList", ("L0", "GL_COMPILE_AND_EXECUTE")), ("glTranslatef", (0.5, 0, 0)),
        ("glGetFloatv", ("GL_MODELVIEW_MATRIX",)), ("glColor3f", (0, 1, 0)),
        ("glGetFloatv", ("GL_CURRENT_COLOR",)), ("glBegin", ("GL_TRIANGLES",))] + TRIANGLE
    + [("glEnd", ()), ("glEnable", ("GL_CULL_FACE",)), ("glIsEnabled", ("GL_CULL_FACE",)),
       ("glPopMatrix", ()), ("glEndList", ()), ("glGetFloatv", ("GL_MODELVIEW_MATRIX",))],
}


@pytest.mark.parametrize("name", sorted(LIST_TIMELINES))
def test_list_nesting_and_errors_match_mesa(backend, name):
    fn = _timeline(LIST_TIMELINES[name], pixels=True)
    expected = testing.run_mesa(fn, 32, 32)
    actual = testing.run_fixedfunc(fn, backend, 32, 32)
    assert actual[0] == expected[0]
    assert actual[1] == expected[1]
    testing.assert_images_match(expected[2], actual[2], f"{name}-{backend}",
                                allow_blank=name == "list_primitive_inside_begin",
                                max_off_fraction=0, off_threshold=0, max_mean=1e-9)


# -- normalized integers: Mesa's conversions, bit for bit --------------------------
INTEGER_FORMS = [("glColor4b", "GL_CURRENT_COLOR", -128, 128, 4),
                 ("glColor4s", "GL_CURRENT_COLOR", -32768, 32768, 4),
                 ("glColor4i", "GL_CURRENT_COLOR", -2**31, 2**31, 4),
                 ("glColor4ub", "GL_CURRENT_COLOR", 0, 256, 4),
                 ("glColor4us", "GL_CURRENT_COLOR", 0, 65536, 4),
                 ("glColor4ui", "GL_CURRENT_COLOR", 0, 2**32, 4),
                 ("glColor3b", "GL_CURRENT_COLOR", -128, 128, 3),
                 ("glNormal3b", "GL_CURRENT_NORMAL", -128, 128, 3),
                 ("glNormal3s", "GL_CURRENT_NORMAL", -32768, 32768, 3),
                 ("glNormal3i", "GL_CURRENT_NORMAL", -2**31, 2**31, 3)]


@pytest.mark.parametrize("func,pname,low,high,n", INTEGER_FORMS)
def test_integer_colors_and_normals_convert_as_mesa_does(backend, func, pname, low, high, n):
    """GL 2.1 table 2.9, in Mesa's float arithmetic: the current value read
    back as float and as double is Mesa's to the last bit."""
    values = np.random.default_rng(7).integers(low, high, (40, n)).tolist()
    values += [[low] * n, [high - 1] * n, [0] * n, [-1 if low else 1] * n]

    def fn(gl, glu):
        out = []
        for v in values:
            getattr(gl, func)(*v)
            out.append((gl.glGetFloatv(getattr(gl, pname)).tolist(),
                        gl.glGetDoublev(getattr(gl, pname)).tolist()))
        return out
    assert testing.run_fixedfunc(fn, backend) == testing.run_mesa(fn)


def test_integer_light_and_material_colors_convert_as_mesa_does(backend):
    values = np.random.default_rng(8).integers(-2**31, 2**31, (30, 4)).tolist()

    def fn(gl, glu):
        out = []
        for v in values:
            gl.glLightiv(gl.GL_LIGHT0, gl.GL_DIFFUSE, v)
            gl.glMaterialiv(gl.GL_FRONT, gl.GL_AMBIENT, v)
            gl.glLightModeliv(gl.GL_LIGHT_MODEL_AMBIENT, v)
            out.append((gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE).tolist(),
                        gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT).tolist(),
                        gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT).tolist()))
        return out
    assert testing.run_fixedfunc(fn, backend) == testing.run_mesa(fn)


def test_float_defaults_are_float32_state(backend):
    """0.2 and 0.8 defaults are GLfloat values: glGetDoublev shows 0.2000000029."""
    def fn(gl, glu):
        return [gl.glGetDoublev(gl.GL_LIGHT_MODEL_AMBIENT).tolist(),
                gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT).tolist(),
                gl.glGetMaterialiv(gl.GL_BACK, gl.GL_DIFFUSE).tolist(),
                gl.glGetIntegerv(gl.GL_LIGHT_MODEL_AMBIENT).tolist()]
    assert testing.run_fixedfunc(fn, backend) == testing.run_mesa(fn)


@pytest.mark.parametrize("restored", [(1.0, 1.0, 1.0, 1.0), (0.3, 0.6, 0.9, 0.5)])
def test_enabling_color_material_copies_a_restored_color(backend, restored):
    """glEnable(GL_COLOR_MATERIAL) copies the current color, even one that
    glPopAttrib(GL_CURRENT_BIT) restored (found by the fuzzer)."""
    def fn(gl, glu):
        gl.glColor4f(*restored)
        gl.glPushAttrib(gl.GL_CURRENT_BIT)
        gl.glColor4f(0.1, 0.2, 0.3, 1.0)
        gl.glPopAttrib()
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        return [gl.glGetMaterialfv(face, pname).tolist() for face in (gl.GL_FRONT, gl.GL_BACK)
                for pname in (gl.GL_AMBIENT, gl.GL_DIFFUSE)]
    assert testing.run_fixedfunc(fn, backend) == testing.run_mesa(fn)


def test_list_arguments_are_kept_as_floats(backend):
    """Mesa's list nodes hold GLfloat: a double argument compiled into a list
    comes back rounded to float32 (found by the fuzzer with glClearDepth)."""
    def fn(gl, glu):
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glClearDepth(0.7)
        gl.glDepthRange(0.1, 0.9)
        gl.glClearColor(0.3, 0.6, 0.9, 0.2)
        gl.glEndList()
        gl.glCallList(1)
        return [gl.glGetDoublev(getattr(gl, n)).tolist() for n in
                ("GL_DEPTH_CLEAR_VALUE", "GL_DEPTH_RANGE", "GL_COLOR_CLEAR_VALUE")]
    assert testing.run_fixedfunc(fn, backend) == testing.run_mesa(fn)
