"""Matrix calls: rendered and queried against Mesa."""
import numpy as np
import pytest

from fixedfunc import testing

from test_queries import assert_same_values


def _grid(gl):
    """A few coloured quads in a ring, so any transform shows."""
    gl.glBegin(gl.GL_QUADS)
    for k in range(6):
        x = -0.9 + 0.3 * k
        gl.glColor3f(0.2 + 0.13 * k, 0.9 - 0.12 * k, 0.5)
        gl.glVertex3f(x, -0.5, -0.2 * k)
        gl.glVertex3f(x + 0.25, -0.5, -0.2 * k)
        gl.glColor3f(0.9, 0.3 + 0.1 * k, 0.8 - 0.1 * k)
        gl.glVertex3f(x + 0.25, 0.5, 0.2 * k)
        gl.glVertex3f(x, 0.5, 0.2 * k)
    gl.glEnd()


M = [0.9, 0.1, 0.0, 0.0,
     -0.2, 0.8, 0.1, 0.0,
     0.0, 0.0, 1.0, 0.0,
     0.1, -0.15, 0.0, 1.0]
M4x4 = np.array(M, np.float64).reshape(4, 4)

SEQUENCES = {
    "identity": lambda gl, glu: gl.glLoadIdentity(),
    "load_matrixf": lambda gl, glu: gl.glLoadMatrixf(M),
    "load_matrixd_numpy": lambda gl, glu: gl.glLoadMatrixd(M4x4),
    "mult_matrixf": lambda gl, glu: (gl.glRotatef(10, 0, 0, 1), gl.glMultMatrixf(M)),
    "mult_matrixd": lambda gl, glu: (gl.glScalef(0.5, 0.7, 1), gl.glMultMatrixd(M4x4)),
    "load_transpose": lambda gl, glu: gl.glLoadTransposeMatrixf(M4x4.T.copy()),
    "mult_transpose": lambda gl, glu: (gl.glTranslatef(0.1, 0, 0), gl.glMultTransposeMatrixd(M4x4.T.copy())),
    "translatef": lambda gl, glu: gl.glTranslatef(0.3, -0.2, 0.1),
    "translated": lambda gl, glu: gl.glTranslated(-0.3, 0.25, 0.0),
    "rotatef": lambda gl, glu: gl.glRotatef(35.0, 0.0, 0.0, 1.0),
    "rotated_unnormalized_axis": lambda gl, glu: gl.glRotated(50.0, 1.0, 2.0, 3.0),
    "rotate_zero_axis": lambda gl, glu: (gl.glRotatef(20, 0, 0, 1), gl.glRotatef(45, 0, 0, 0)),
    "scalef": lambda gl, glu: gl.glScalef(0.5, 1.5, 1.0),
    "scaled_negative": lambda gl, glu: gl.glScaled(-0.8, 0.6, 1.0),
    "composed": lambda gl, glu: (gl.glTranslatef(0.2, 0, 0), gl.glRotatef(30, 0, 0, 1),
                                 gl.glScalef(0.6, 0.8, 1), gl.glTranslatef(-0.1, 0.1, 0)),
}


def _projected(gl, glu, projection, modelview):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    projection(gl, glu)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    modelview(gl, glu)


@pytest.mark.parametrize("name", sorted(SEQUENCES))
def test_modelview_calls(check, name):
    check(lambda gl, glu: (_projected(gl, glu, lambda gl, glu: None, SEQUENCES[name]), _grid(gl)))


PROJECTIONS = {
    "frustum": (lambda gl, glu: gl.glFrustum(-1, 1, -1, 1, 1.5, 10),
                lambda gl, glu: gl.glTranslatef(0, 0, -3)),
    "frustum_off_centre": (lambda gl, glu: gl.glFrustum(-0.5, 1.5, -1, 0.8, 2, 20),
                           lambda gl, glu: (gl.glTranslatef(0, 0, -4), gl.glRotatef(25, 0, 1, 0))),
    "ortho": (lambda gl, glu: gl.glOrtho(-2, 2, -1.5, 1.5, -5, 5),
              lambda gl, glu: gl.glRotatef(30, 1, 1, 0)),
    "ortho_flipped": (lambda gl, glu: gl.glOrtho(1, -1, 1, -1, 1, -1), lambda gl, glu: None),
    "glu_perspective": (lambda gl, glu: glu.gluPerspective(60, 1.25, 0.5, 30),
                        lambda gl, glu: glu.gluLookAt(1, 1.5, 3, 0, 0, 0, 0, 1, 0)),
    "glu_ortho2d": (lambda gl, glu: glu.gluOrtho2D(-1.5, 1.0, -1.2, 1.3), lambda gl, glu: None),
}


@pytest.mark.parametrize("name", sorted(PROJECTIONS))
def test_projection_calls(check, name):
    projection, modelview = PROJECTIONS[name]

    def scene(gl, glu):
        gl.glEnable(gl.GL_DEPTH_TEST)
        _projected(gl, glu, projection, modelview)
        _grid(gl)
    check(scene)


def test_push_pop_restores(check):
    def scene(gl, glu):
        gl.glTranslatef(-0.4, 0, 0)
        gl.glPushMatrix()
        gl.glRotatef(40, 0, 0, 1)
        gl.glScalef(0.5, 0.5, 1)
        _grid(gl)
        gl.glPopMatrix()
        gl.glPushMatrix()
        gl.glTranslatef(0.8, 0.3, 0)
        gl.glScalef(0.3, 0.3, 1)
        _grid(gl)
        gl.glPopMatrix()
        gl.glScalef(0.2, 0.2, 1)
        _grid(gl)
    check(scene)


def test_matrix_values(backend):
    def fn(gl, glu):
        out = {}
        for name in sorted(SEQUENCES):
            gl.glLoadIdentity()
            SEQUENCES[name](gl, glu)
            out[name] = gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)
        gl.glMatrixMode(gl.GL_PROJECTION)
        for name in sorted(PROJECTIONS):
            gl.glLoadIdentity()
            PROJECTIONS[name][0](gl, glu)
            out[name] = gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        glu.gluLookAt(1, 1.5, 3, 0, 0.5, 0, 0, 1, 0)
        out["lookat"] = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
        return out
    expected = testing.run_mesa(fn)
    actual = testing.run_fixedfunc(fn, backend)
    for key in expected:
        # Mesa keeps matrices in float32.
        np.testing.assert_allclose(actual[key], expected[key], rtol=1e-6, atol=1e-6, err_msg=key)
        assert actual[key].dtype == expected[key].dtype and actual[key].shape == (4, 4)


def test_texture_matrix_stack_is_separate(backend):
    def fn(gl, glu):
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glTranslatef(0.5, 0.25, 0)
        gl.glPushMatrix()
        gl.glScalef(2, 2, 2)
        out = {"tex": gl.glGetFloatv(gl.GL_TEXTURE_MATRIX),
               "mv": gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX),
               "depth": gl.glGetIntegerv(gl.GL_TEXTURE_STACK_DEPTH),
               "mode": gl.glGetIntegerv(gl.GL_MATRIX_MODE)}
        gl.glPopMatrix()
        out["tex_popped"] = gl.glGetFloatv(gl.GL_TEXTURE_MATRIX)
        return out
    expected = testing.run_mesa(fn)
    actual = testing.run_fixedfunc(fn, backend)
    for key in expected:
        np.testing.assert_array_equal(actual[key], expected[key], err_msg=key)


@pytest.mark.parametrize("mode", ["GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE"])
def test_stack_depth_limits(backend, mode):
    """Push until GL_STACK_OVERFLOW and pop until GL_STACK_UNDERFLOW, as Mesa."""
    def fn(gl, glu):
        from OpenGL.error import GLError as PyGLError
        import fixedfunc
        errors = (PyGLError, fixedfunc.GLError)
        gl.glMatrixMode(getattr(gl, mode))
        out = {"max": gl.glGetIntegerv(getattr(gl, "GL_MAX_" + mode[3:] + "_STACK_DEPTH"))}
        pushes = 0
        for _ in range(100):
            gl.glTranslatef(1, 0, 0)
            try:
                gl.glPushMatrix()
            except errors as exc:
                out["overflow"] = int(exc.err)
                break
            pushes += 1
        out["pushes"] = pushes
        out["top_after_overflow"] = gl.glGetFloatv(getattr(gl, mode[3:] and "GL_" + mode[3:] + "_MATRIX"))
        out["depth"] = gl.glGetIntegerv(getattr(gl, "GL_" + mode[3:] + "_STACK_DEPTH"))
        pops = 0
        for _ in range(100):
            try:
                gl.glPopMatrix()
            except errors as exc:
                out["underflow"] = int(exc.err)
                break
            pops += 1
        out["pops"] = pops
        out["top_after_underflow"] = gl.glGetFloatv(getattr(gl, "GL_" + mode[3:] + "_MATRIX"))
        return out
    expected = testing.run_mesa(fn)
    actual = testing.run_fixedfunc(fn, backend)
    assert expected["overflow"] == 0x0503 and expected["underflow"] == 0x0504
    assert_same_values(expected, actual)
