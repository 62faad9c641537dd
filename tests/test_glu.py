"""GLU against the real libGLU: matrices, projection, quadrics, error strings."""

import numpy as np
import pytest

import fixedfunc
from fixedfunc import glu as ffglu, glu_quadrics as _quadrics, testing


STYLES = ["GLU_FILL", "GLU_LINE", "GLU_SILHOUETTE", "GLU_POINT"]
NORMALS = ["GLU_SMOOTH", "GLU_FLAT", "GLU_NONE"]
ORIENTATIONS = ["GLU_OUTSIDE", "GLU_INSIDE"]
QUADRICS = {
    "sphere": lambda glu, q: glu.gluSphere(q, 0.9, 13, 9),
    "cylinder": lambda glu, q: glu.gluCylinder(q, 0.8, 0.45, 0.9, 11, 4),
    "cone": lambda glu, q: glu.gluCylinder(q, 0.7, 0.0, 0.9, 10, 3),
    "disk": lambda glu, q: glu.gluDisk(q, 0.3, 0.9, 12, 3),
    "full_disk": lambda glu, q: glu.gluDisk(q, 0.0, 0.9, 10, 2),
    "partial_disk": lambda glu, q: glu.gluPartialDisk(q, 0.2, 0.9, 9, 3, 30.0, 250.0),
    "partial_disk_negative": lambda glu, q: glu.gluPartialDisk(q, 0.0, 0.8, 8, 2, 90.0, -120.0),
}


def _quadric(glu, style, normals, orientation, texture):
    q = glu.gluNewQuadric()
    glu.gluQuadricDrawStyle(q, getattr(glu, style))
    glu.gluQuadricNormals(q, getattr(glu, normals))
    glu.gluQuadricOrientation(q, getattr(glu, orientation))
    glu.gluQuadricTexture(q, texture)
    return q


# -- vertex for vertex ------------------------------------------------------------
class _Recorder:
    """Stands in for fixedfunc.gl under fixedfunc's GLU: keeps the vertices."""

    def __init__(self):
        self.vertices = []
        self.tex = (0.0, 0.0)
        self.primitives = []

    def glBegin(self, mode):
        self.primitives.append(mode)

    def glEnd(self):
        pass

    def glNormal3f(self, *v):
        pass

    def glTexCoord2f(self, s, t):
        self.tex = (np.float32(s), np.float32(t))

    def glVertex3f(self, x, y, z):
        self.vertices.append((np.float32(x), np.float32(y), np.float32(z)) + self.tex)


# Column-major modelviews that move x, y or z into window x, exactly.
_INTO_X = ([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
           [0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
           [0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1])


def _libglu_vertices(draw):
    """Every vertex libGLU sends, through Mesa's feedback mode.  Only window
    x comes back exactly (an identity transform onto a [-1, 1] viewport), so
    the quadric is drawn three times with x, y and z swapped into x."""
    def fn(gl, glu):
        out = []
        for matrix in _INTO_X:
            gl.glViewport(-1, -1, 2, 2)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadMatrixf(matrix)
            gl.glFeedbackBuffer(1 << 20, gl.GL_4D_COLOR_TEXTURE)
            gl.glRenderMode(gl.GL_FEEDBACK)
            draw(gl, glu)
            items = gl.glRenderMode(gl.GL_RENDER)
            # PyOpenGL parses the buffer: (token, vertex, ...) per primitive.
            out.append([(v.vertex[0], v.texture[0], v.texture[1])
                        for item in items for v in item[1:]])
        return out
    xs, ys, zs = testing.run_mesa(fn)
    assert len(xs) == len(ys) == len(zs)
    return np.array([(x[0], y[0], z[0], x[1], x[2]) for x, y, z in zip(xs, ys, zs)],
                    np.float32)


@pytest.mark.parametrize("texture", [False, True], ids=["plain", "textured"])
@pytest.mark.parametrize("orientation", ORIENTATIONS)
@pytest.mark.parametrize("style", STYLES)
@pytest.mark.parametrize("name", sorted(QUADRICS))
def test_quadrics_emit_libglus_vertices(monkeypatch, name, style, orientation, texture):
    def draw(gl, glu):
        QUADRICS[name](glu, _quadric(glu, style, "GLU_SMOOTH", orientation, texture))

    theirs = _libglu_vertices(draw)
    recorder = _Recorder()
    monkeypatch.setattr(_quadrics, "gl", recorder)
    for attr in ("GL_QUAD_STRIP", "GL_TRIANGLE_FAN", "GL_POINTS", "GL_LINE_STRIP"):
        setattr(recorder, attr, getattr(fixedfunc.gl, attr))
    draw(None, ffglu)
    ours = np.array(recorder.vertices, np.float32)
    assert len(theirs) and len(ours)
    # Mesa's feedback repeats shared vertices per primitive: compare the sets.
    theirs_set = {tuple(r) for r in theirs.tolist()}
    ours_set = {tuple(r) for r in ours.tolist()}
    if not texture:
        theirs_set = {r[:3] for r in theirs_set}
        ours_set = {r[:3] for r in ours_set}
    assert ours_set == theirs_set


# -- pictures ----------------------------------------------------------------------
def _lit_quadric(name, style, normals, orientation, flat=False):
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, 0.0, -2.6)
        gl.glRotatef(-60, 1, 0, 0)
        gl.glRotatef(20, 0, 0, 1)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, [0.2, 0.8, 0.4, 1.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.8, 0.8, 0.8, 1.0])
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)
        gl.glPointSize(2)
        if flat:
            gl.glShadeModel(gl.GL_FLAT)
        QUADRICS[name](glu, _quadric(glu, style, normals, orientation, False))
    return scene


@pytest.mark.parametrize("orientation", ORIENTATIONS)
@pytest.mark.parametrize("normals", NORMALS)
@pytest.mark.parametrize("style", STYLES)
@pytest.mark.parametrize("name", ["sphere", "cylinder", "partial_disk"])
def test_quadric_pictures(check, name, style, normals, orientation):
    # libGLU reads caches it never filled for flat normals in some styles
    # (see fixedfunc/glu_quadrics.py): those draw garbage normals there.
    if normals == "GLU_FLAT" and style in ("GLU_POINT", "GLU_SILHOUETTE") and name != "partial_disk":
        pytest.skip("libGLU's normals are uninitialized memory here")
    check(_lit_quadric(name, style, normals, orientation))


@pytest.mark.parametrize("name", sorted(QUADRICS))
def test_flat_shaded_quadrics(check, name):
    check(_lit_quadric(name, "GLU_FILL", "GLU_FLAT", "GLU_OUTSIDE", flat=True))


def test_quadrics_in_a_display_list(check):
    def scene(gl, glu):
        q = glu.gluNewQuadric()
        gl.glNewList(1, gl.GL_COMPILE)
        glu.gluSphere(q, 0.5, 16, 12)
        gl.glTranslatef(0.0, 0.0, -0.6)
        glu.gluCylinder(q, 0.3, 0.1, 0.5, 12, 2)
        gl.glEndList()
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glRotatef(-50, 1, 0, 0)
        gl.glCallList(1)
    check(scene)


# -- values ---------------------------------------------------------------------
def test_project_and_unproject_match_libglu(backend):
    points = [(0.1, 0.2, -0.3), (1.5, -2.0, 0.7), (-0.4, 0.9, 2.0)]

    def fn(gl, glu):
        gl.glViewport(10, 20, 300, 200)
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(50.0, 1.5, 0.5, 40.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        glu.gluLookAt(1.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        gl.glRotatef(25.0, 0.3, 1.0, 0.2)
        out = {}
        for k, p in enumerate(points):
            out[("project", k)] = np.array(glu.gluProject(*p))
            win = glu.gluProject(*p)
            out[("unproject", k)] = np.array(glu.gluUnProject(*win))
            out[("unproject_z", k)] = np.array(glu.gluUnProject(50.0, 60.0, 0.25 * k))
        model = np.eye(4)
        model[3, :3] = (1.0, 2.0, 3.0)
        out["explicit"] = np.array(glu.gluProject(0.5, 0.5, 0.5, model, np.eye(4), [0, 0, 100, 100]))
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    assert expected.keys() == actual.keys()
    for key in expected:
        # Both in double precision from float32 matrices: equal to 1e-9.
        np.testing.assert_allclose(actual[key], expected[key], rtol=1e-6, atol=1e-6, err_msg=str(key))


def test_projection_failures_raise_like_pyopengl(backend):
    def fn(gl, glu):
        out = []
        for call in (lambda: glu.gluProject(1, 1, 1, np.eye(4), np.zeros((4, 4)), [0, 0, 1, 1]),
                     lambda: glu.gluUnProject(1, 1, 1, np.zeros((4, 4)), np.eye(4), [0, 0, 1, 1])):
            try:
                call()
                out.append(None)
            except ValueError as exc:
                out.append(str(exc))
        return out
    assert testing.run_mesa(fn) == testing.run_fixedfunc(fn, backend) == ["Projection failed!"] * 2


@pytest.mark.parametrize("region", [(32, 32, 8, 8), (5, 50, 20, 4), (10, 10, 0, 5)])
def test_pick_matrix(backend, region):
    def fn(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPickMatrix(*region, [0, 0, 64, 48])
        glu.gluPerspective(45.0, 64 / 48, 1.0, 10.0)
        return {"m": gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)}
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    np.testing.assert_allclose(actual["m"], expected["m"], rtol=1e-6, atol=1e-6)


def test_glu_matrix_helpers_match_libglu(backend):
    def fn(gl, glu):
        out = {}
        gl.glMatrixMode(gl.GL_PROJECTION)
        for k, args in enumerate([(30, 1.0, 0.1, 100), (90, 0.5, 1, 2), (170, 2.0, 0.01, 1e4)]):
            gl.glLoadIdentity()
            glu.gluPerspective(*args)
            out[("perspective", k)] = gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
        gl.glLoadIdentity()
        glu.gluOrtho2D(-3, 5, -1, 7)
        out["ortho2d"] = gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        for k, args in enumerate([(0, 0, 5, 0, 0, 0, 0, 1, 0), (3, -2, 1, 0.5, 0.5, 0, 0.2, 0.1, 1),
                                  (-1, 7, 2, 3, 0, -4, 1, 1, 1)]):
            gl.glLoadIdentity()
            glu.gluLookAt(*args)
            out[("lookat", k)] = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    for key in expected:
        np.testing.assert_allclose(actual[key], expected[key], rtol=2e-7, atol=1e-7, err_msg=str(key))


def test_error_strings_match_libglu():
    from OpenGL import GLU
    codes = [0] + list(range(0x500, 0x508)) + list(range(100900, 100906)) + \
        list(range(100150, 100158)) + list(range(100250, 100290)) + [7, 123456]
    for code in codes:
        assert ffglu.gluErrorString(code) == GLU.gluErrorString(code), code


def test_quadric_errors_reach_the_callback():
    errors = []
    q = ffglu.gluNewQuadric()
    ffglu.gluQuadricCallback(q, ffglu.GLU_ERROR, errors.append)
    ffglu.gluQuadricDrawStyle(q, 12345)
    ffglu.gluQuadricNormals(q, 12345)
    ffglu.gluQuadricOrientation(q, 12345)
    ffglu.gluSphere(q, -1.0, 10, 10)
    ffglu.gluCylinder(q, 1.0, 1.0, 1.0, 1, 1)
    ffglu.gluCylinder(q, 0.0, 0.0, 0.0, 8, 1)  # zero length
    ffglu.gluPartialDisk(q, 2.0, 1.0, 8, 1, 0, 90)
    assert errors == [ffglu.GLU_INVALID_ENUM] * 3 + [ffglu.GLU_INVALID_VALUE] * 4
    assert (q.draw_style, q.normals, q.orientation) == (ffglu.GLU_FILL, ffglu.GLU_SMOOTH,
                                                        ffglu.GLU_OUTSIDE)


def test_glu_constants_match_pyopengl():
    from OpenGL import GLU
    for name in dir(ffglu):
        if name.startswith("GLU_"):
            assert getattr(ffglu, name) == getattr(GLU, name), name


def test_look_at_is_bit_identical_to_libglu_on_mesa(backend):
    """gluLookAt on top of a random current matrix (either stack) leaves
    exactly what libGLU + Mesa leave: libGLU computes the rotation in floats
    and Mesa multiplies and translates in floats, in their order.  Eyes on a
    view axis give translations that are exactly 0.0 there, and here."""
    rng = np.random.default_rng(7)
    cases = []
    for k in range(120):
        top = (rng.normal(0, 2, 16) if k % 3 else np.eye(4).reshape(-1)).astype(np.float32)
        if k % 4 == 0:  # looking at the origin
            args = list(rng.normal(0, 5, 3)) + [0.0, 0.0, 0.0] + list(rng.normal(0, 1, 3))
        elif k % 4 == 1:  # on the grid, up the y axis
            args = list(rng.integers(-5, 5, 3).astype(float)) + [0.0, 0.0, 0.0, 0.0, 1.0, 0.0]
        else:
            args = list(rng.normal(0, 5, 9))
        cases.append((top, [float(a) for a in args], k % 5 == 2))

    def fn(gl, glu):
        out = []
        for top, args, projection in cases:
            gl.glMatrixMode(gl.GL_PROJECTION if projection else gl.GL_MODELVIEW)
            gl.glLoadMatrixf(top)
            glu.gluLookAt(*args)
            out.append(np.array(gl.glGetDoublev(
                gl.GL_PROJECTION_MATRIX if projection else gl.GL_MODELVIEW_MATRIX)).reshape(-1))
        return np.array(out)
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    assert (expected[:, 12:15] == 0.0).sum() >= 10  # the exact zeros are exercised
    np.testing.assert_array_equal(actual, expected)


def test_look_at_in_a_display_list_applies_when_called(backend):
    """Compiled, gluLookAt is libGLU's glMultMatrixf + glTranslated: the list
    applies them to whatever matrix is current when it is called."""
    def fn(gl, glu):
        n = gl.glGenLists(1)
        gl.glNewList(n, gl.GL_COMPILE)
        glu.gluLookAt(3, -2, 1, 0.5, 0.5, 0, 0.2, 0.1, 1)
        gl.glEndList()
        unchanged = np.array(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX))
        gl.glTranslatef(1, 2, 3)
        gl.glCallList(n)
        return unchanged, np.array(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX))
    (e_unchanged, expected), (a_unchanged, actual) = (testing.run_mesa(fn),
                                                      testing.run_fixedfunc(fn, backend))
    np.testing.assert_array_equal(a_unchanged, e_unchanged)
    # Replayed by fixedfunc's double-precision stack, not Mesa's float one.
    np.testing.assert_allclose(actual, expected, rtol=1e-6, atol=1e-6)


@pytest.mark.parametrize("draw", ["disk", "sphere", "cylinder"])
def test_point_style_quadrics_exactly(backend, draw):
    """GLU_POINT quadrics are GL_POINTS: each lands on llvmpipe's pixel
    (found by the fuzzer: whole points one pixel off)."""
    from fixedfunc import testing

    def scene(gl, glu):
        q = glu.gluNewQuadric()
        glu.gluQuadricDrawStyle(q, glu.GLU_POINT)
        if draw == "disk":
            glu.gluDisk(q, 0.033, 0.565, 12, 6)
            glu.gluDisk(q, 0.197, 0.794, 12, 6)
        elif draw == "sphere":
            glu.gluSphere(q, 0.772, 6, 6)
        else:
            glu.gluCylinder(q, 0.483, 0.358, 0.584, 12, 6)
        glu.gluDeleteQuadric(q)
    testing.check_scene(scene, 48, 48, backend, name=f"glu-points-{draw}", max_off_fraction=0.0,
                        off_threshold=0, max_mean=1.0)


# -- argument forms, as PyOpenGL's GLU functions take them ----------------------------------
def _number_kinds():
    import ctypes
    import decimal
    import fractions
    return {"int": 2, "float": 0.5, "bool": True, "str": "1", "bytes": b"1", "None": None,
            "complex": 1j, "np.float32": np.float32(0.5), "np.int64": np.int64(2),
            "GLdouble": ctypes.c_double(0.5), "GLfloat": ctypes.c_float(0.5),
            "GLint": ctypes.c_int(1), "Fraction": fractions.Fraction(1, 2),
            "Decimal": decimal.Decimal("0.5"), "huge": 10 ** 400}


# Each call with one argument replaced by the value under test.
GLU_NUMBER_CALLS = {
    "gluPerspective": lambda glu, v: glu.gluPerspective(v, 1.0, 1.0, 10.0),
    "gluPerspective.zFar": lambda glu, v: glu.gluPerspective(40.0, 1.0, 1.0, v),
    "gluLookAt": lambda glu, v: glu.gluLookAt(v, 0, 5, 0, 0, 0, 0, 1, 0),
    "gluLookAt.up": lambda glu, v: glu.gluLookAt(0, 0, 5, 0, 0, 0, 0, v, 0),
    "gluOrtho2D": lambda glu, v: glu.gluOrtho2D(-1, v, -1, 1),
    "gluPickMatrix": lambda glu, v: glu.gluPickMatrix(v, 1, 2, 2, [0, 0, 16, 16]),
    "gluPickMatrix.viewport": lambda glu, v: glu.gluPickMatrix(8, 8, 2, 2, [v, 0, 16, 16]),
    "gluProject": lambda glu, v: glu.gluProject(v, 0.25, 0.0),
    "gluUnProject": lambda glu, v: glu.gluUnProject(8, v, 0.5),
}


def _outcome(call):
    try:
        result = call()
    except Exception as exc:  # noqa: BLE001  the exception's type is what is compared
        return ("raised", type(exc).__name__)
    return ("ok", None if result is None else np.round(np.asarray(result, float), 4).tolist())


def test_number_arguments_as_pyopengl(backend):
    """Every kind of number a program passes to GLU's scalar and array
    parameters: accepted where PyOpenGL's ctypes functions accept it (with
    the same matrix resulting), refused at the call with the same exception
    type (ArgumentError for a GLdouble, TypeError for a list element)."""
    def fn(gl, glu):
        out = {}
        for name, call in GLU_NUMBER_CALLS.items():
            for label, value in _number_kinds().items():
                gl.glMatrixMode(gl.GL_MODELVIEW)
                gl.glLoadIdentity()
                out[name, label] = _outcome(lambda: call(glu, value))
                out[name, label, "matrix"] = np.asarray(
                    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)).round(5).tolist()
                out[name, label, "error"] = int(gl.glGetError())
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    wrong = {key: (expected[key], actual.get(key)) for key in expected
             if expected[key] != actual.get(key)}
    assert wrong == {}
    refused = {key for key, value in expected.items() if len(key) == 2 and value[0] == "raised"}
    taken = {key for key, value in expected.items() if len(key) == 2 and value[0] == "ok"}
    assert ("gluPerspective", "str") in refused and ("gluPerspective", "GLdouble") in taken
    assert ("gluPickMatrix.viewport", "float") in refused and len(taken) > 40


# raster.py's v-forms take the same kinds of arrays (their test lives here, with
# the other argument forms this change covers; tests/test_raster.py tests the state).
def _vector_kinds():
    import ctypes
    kinds = {f"[{label}, 0]": [v, 0] for label, v in _number_kinds().items()}
    kinds.update({"list": [1.0, 2.0], "tuple": (1, 2), "short": [1], "long": [1, 2, 3],
                  "nested": [[1.0, 2.0]], "np": np.array([1.0, 2.0]), "np2d": np.array([[1.0, 2.0]]),
                  "np.int": np.array([1, 2]), "np.short": np.array([1.0]), "str": "ab",
                  "GLfloat_2": (ctypes.c_float * 2)(1, 2), "GLdouble_2": (ctypes.c_double * 2)(1, 2),
                  "GLint_2": (ctypes.c_int * 2)(1, 2), "None": None})
    return kinds


RASTER_V = ["glRasterPos2fv", "glRasterPos2dv", "glRasterPos2iv", "glRasterPos2sv",
            "glWindowPos2fv", "glWindowPos2dv", "glWindowPos2iv", "glWindowPos2sv"]


def test_raster_v_forms_take_arrays_as_pyopengl(backend):
    def fn(gl, glu):
        out = {}
        for name in RASTER_V:
            for label, value in _vector_kinds().items():
                gl.glRasterPos4f(0.5, 0.5, 0.0, 1.0)
                out[name, label] = _outcome(lambda: getattr(gl, name)(value))
                out[name, label, "pos"] = np.asarray(
                    gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)).round(4).tolist()
                out[name, label, "error"] = int(gl.glGetError())
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    wrong = {key: (expected[key], actual.get(key)) for key in expected
             if expected[key] != actual.get(key)}
    assert wrong == {}
    assert expected["glRasterPos2fv", "[str, 0]"] == ("raised", "TypeError")
    assert expected["glRasterPos2iv", "[float, 0]"] == ("raised", "TypeError")
    assert expected["glRasterPos2fv", "np2d"][0] == "ok"
