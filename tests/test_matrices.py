"""Matrix calls: rendered and queried against Mesa."""
import numpy as np
import pytest

import fixedfunc
from fixedfunc import testing

from geometry import lights_on, sphere
from test_queries import assert_same_values

EXACT = dict(max_off_fraction=0.0, off_threshold=0, max_mean=1e-9)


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
        assert actual[key].dtype == expected[key].dtype and actual[key].shape == (4, 4)
        assert actual[key].tobytes() == expected[key].tobytes(), (key, expected[key], actual[key])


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


# -- random programs, bit for bit -----------------------------------------------------
# Mesa keeps the stacks in GLfloat and forms every call in float arithmetic,
# choosing matmul34 or matmul4 by flags it updates when a draw, glRasterPos,
# glBitmap or glPushMatrix analyses a matrix; all of that shows in the bits
# glGetFloatv returns (the signs of zeros included).
MODES = ("GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE")
GETS = ("GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_TEXTURE_MATRIX")


def _random_program(rng, n=60):
    """``n`` random matrix calls (name, args) in all three modes."""
    depth = dict.fromkeys(MODES, 0)
    mode = "GL_MODELVIEW"
    calls = []

    def val():
        r = rng.random()
        if r < 0.1:
            return rng.choice([0.0, -0.0])
        if r < 0.2:
            return rng.choice([1.0, -1.0, 0.5, 2.0, 0.1, 1.0 / 3.0])
        if r < 0.3:
            return rng.uniform(-1e-6, 1e-6)
        if r < 0.35:
            return rng.uniform(-1e4, 1e4)
        return rng.uniform(-3, 3)

    def axis():
        r = rng.random()
        a = [0.0, 0.0, 0.0]
        if r < 0.3:  # about x, y or z (Mesa's exact cases), either sign
            a[rng.randrange(3)] = rng.choice([1.0, -1.0, 0.3, -2.5])
        elif r < 0.4:  # shorter than 1e-4 (or zero): no rotation
            a = [rng.uniform(-5e-5, 5e-5) for _ in range(3)]
        elif r < 0.5:  # in a coordinate plane
            i, j = rng.sample(range(3), 2)
            a[i], a[j] = val(), val()
        else:
            a = [rng.uniform(-2, 2) for _ in range(3)]
        return a

    def matrix16():
        if rng.random() < 0.3:  # the identity, some zeros negative
            m = [rng.choice([0.0, -0.0]) for _ in range(16)]
            m[0] = m[5] = m[10] = m[15] = 1.0
            return m
        m = [val() for _ in range(16)]
        if rng.random() < 0.5:
            m[3] = m[7] = m[11] = 0.0
            m[15] = 1.0
        return m

    for _ in range(n):
        r = rng.random()
        t = rng.choice("fd")
        if r < 0.14:
            x, y, z = val(), val(), val()
            if rng.random() < 0.4:  # 2D programs: (x, y, 0) and (x, 0, 0)
                z = 0.0
                y = 0.0 if rng.random() < 0.5 else y
            calls.append((f"glTranslate{t}", (x, y, z)))
        elif r < 0.26:
            s = val()
            calls.append((f"glScale{t}", (s, s, s if rng.random() < 0.7 else val())
                          if rng.random() < 0.5 else (val(), val(), val())))
        elif r < 0.44:
            angle = rng.choice([0.0, 90.0, 180.0, -90.0, 45.0, 1e-7, rng.uniform(-720, 720),
                                rng.uniform(-720, 720)])
            calls.append((f"glRotate{t}", (angle, *axis())))
        elif r < 0.51:
            calls.append((rng.choice(["glMultMatrixd", "glMultMatrixf", "glLoadMatrixf",
                                      "glLoadMatrixd", "glMultTransposeMatrixd",
                                      "glLoadTransposeMatrixf"]), (matrix16(),)))
        elif r < 0.54:
            calls.append(("glLoadIdentity", ()))
        elif r < 0.58:
            left, bottom, near = rng.uniform(-3, 0), rng.uniform(-3, 0), rng.uniform(0.01, 2)
            calls.append(("glFrustum", (left, left + rng.uniform(0.1, 4), bottom,
                                        bottom + rng.uniform(0.1, 4), near,
                                        near + rng.uniform(0.1, 100))))
        elif r < 0.62:
            calls.append(("glOrtho", (val(), val() + 1.5, val(), val() - 2.5, val(), val() + 3.3)))
        elif r < 0.65:
            calls.append(rng.choice([
                ("gluPerspective", (rng.uniform(10, 120), rng.uniform(0.5, 2), 0.1, 50.0)),
                ("gluLookAt", tuple(rng.uniform(-3, 3) for _ in range(6)) + (0.0, 1.0, 0.0)),
                ("gluOrtho2D", (val(), val() + 1.5, val(), val() - 2.5)),
                ("gluPickMatrix", (rng.uniform(0, 16), rng.uniform(0, 16), 3.0, 5.0,
                                   (0, 0, 16, 16)))]))
        elif r < 0.72 and depth[mode] < 8:
            calls.append(("glPushMatrix", ()))
            depth[mode] += 1
        elif r < 0.79 and depth[mode] > 0:
            calls.append(("glPopMatrix", ()))
            depth[mode] -= 1
        elif r < 0.86:
            mode = rng.choice(MODES)
            calls.append(("glMatrixMode", (mode,)))
        else:
            calls.append((rng.choice(["draw", "draw", "raster", "bitmap"]), ()))
    return calls


def _replay(calls):
    def fn(gl, glu):
        out = []
        for name, args in calls:
            if name == "draw":
                gl.glBegin(gl.GL_POINTS)
                gl.glVertex3f(0.1, 0.2, 0.3)
                gl.glEnd()
            elif name == "raster":
                gl.glRasterPos3f(0.1, 0.2, 0.3)
            elif name == "bitmap":
                gl.glWindowPos2i(3, 4)
                gl.glBitmap(1, 1, 0, 0, 0, 0, b"\x80\x00\x00\x00")
            else:
                module = glu if name.startswith("glu") else gl
                getattr(module, name)(*(getattr(gl, a) if isinstance(a, str) else a
                                        for a in args))
            out.append(tuple(gl.glGetFloatv(getattr(gl, g)).tobytes() for g in GETS))
        return out
    return fn


@pytest.mark.parametrize("chunk", range(6))
def test_random_programs_bit_for_bit(backend, chunk):
    """Each call of 10 random programs, every matrix read back after it."""
    import random
    fixedfunc.ERROR_CHECKING = False  # some random glOrtho/glFrustum are invalid
    for seed in range(chunk * 10, chunk * 10 + 10):
        calls = _random_program(random.Random(seed))
        expected = testing.run_mesa(_replay(calls))
        actual = testing.run_fixedfunc(_replay(calls), backend)
        for step, (e, a) in enumerate(zip(expected, actual)):
            for k in range(3):
                assert e[k] == a[k], (
                    f"seed {seed}, after call {step} {calls[step]}: {GETS[k]}\n"
                    f"  Mesa      {np.frombuffer(e[k], np.float32).tolist()}\n"
                    f"  fixedfunc {np.frombuffer(a[k], np.float32).tolist()}\n"
                    f"  calls before: {calls[max(0, step - 5):step]}")


# -- the inverse that lights normals ------------------------------------------------
# Mesa inverts the modelview with a routine chosen by its type (a rotation by
# its transpose, a scaled one by its 3x3 adjugate, a loaded one by Gaussian
# elimination, all in float) and scales by GL_RESCALE_NORMAL's factor only
# when the matrix is not length preserving.  Lit pixels show the last bit.
MODELVIEWS = {
    "rotation": lambda gl: (gl.glRotatef(33.0, 0.3, 1.0, 0.2), gl.glTranslatef(0.05, 0, 0)),
    "rotation_axis": lambda gl: (gl.glRotatef(-47.0, 0.0, 1.0, 0.0), gl.glRotatef(21, 1, 0, 0)),
    "uniform_scale": lambda gl: (gl.glRotatef(-61.0, 1.0, 0.4, -0.3), gl.glScalef(0.7, 0.7, 0.7)),
    "scale_2d": lambda gl: (gl.glTranslatef(0.1, -0.05, 0), gl.glScalef(1.3, 0.8, 1.0)),
    "scale_3d": lambda gl: gl.glScalef(1.1, 0.9, 0.6),
    "general_3d": lambda gl: (gl.glRotatef(70.0, -0.2, 1.0, 0.5), gl.glScalef(1.2, 0.7, 0.9),
                              gl.glRotatef(-25.0, 1.0, 0.3, 0.0)),
    "loaded": lambda gl: gl.glLoadMatrixf([0.8, 0.15, -0.2, 0.0, -0.1, 0.9, 0.3, 0.0,
                                           0.25, -0.3, 0.85, 0.0, 0.02, -0.03, 0.0, 1.0]),
    "projective": lambda gl: gl.glMultMatrixf([0.9, 0.0, 0.1, 0.05, 0.0, 0.9, 0.0, 0.0,
                                               0.1, 0.0, 0.9, 0.02, 0.0, 0.0, 0.0, 1.0]),
    "after_push": lambda gl: (gl.glLoadMatrixf([0.0, 0.0, -0.9, 0.0, 0.0, 0.9, 0.0, 0.0,
                                                0.9, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]),
                              gl.glPushMatrix(), gl.glRotatef(15.0, 0.0, 0.0, 1.0)),
}


def _lit(gl, normals):
    lights_on(gl, 0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.5, 0.8, 1.0, 0.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)
    if normals:
        gl.glEnable(getattr(gl, normals))


@pytest.mark.parametrize("normals", [None, "GL_RESCALE_NORMAL", "GL_NORMALIZE"])
@pytest.mark.parametrize("name", sorted(MODELVIEWS))
def test_lit_normals_by_matrix_type(check, name, normals):
    def scene(gl, glu):
        _lit(gl, normals)
        MODELVIEWS[name](gl)
        sphere(gl)
    check(scene, **EXACT)


def test_lit_normals_many_slots(check):
    """One batch, a matrix per object (the slots' uniforms formed together)."""
    def scene(gl, glu):
        _lit(gl, "GL_RESCALE_NORMAL")
        for k, name in enumerate(sorted(MODELVIEWS)):
            gl.glPushMatrix()
            gl.glTranslatef(-0.65 + 0.45 * (k % 4), -0.6 + 0.6 * (k // 4), 0.0)
            gl.glScalef(0.5, 0.5, 0.5)
            MODELVIEWS[name](gl)
            sphere(gl, radius=0.4, stacks=6, slices=8)
            gl.glPopMatrix()
    check(scene, **EXACT)


@pytest.mark.parametrize("name", sorted(MODELVIEWS))
def test_raster_position(backend, name):
    """glRasterPos transforms by the same float32 matrices (rastpos.c).
    (Its lit color is raster.py's: it lights the eye-space vertex where Mesa
    passes the object-space one, a known deviation.)"""
    def fn(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.6, 0.5, -0.45, 0.55, 1.0, 10.0)
        gl.glTranslatef(0.0, 0.0, -2.5)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        MODELVIEWS[name](gl)
        out = []
        for p in ((0.1, -0.2, 0.3), (-0.7, 0.6, 0.2), (1.0 / 3.0, 0.1, -0.45)):
            gl.glRasterPos3f(*p)
            out += [gl.glGetFloatv(getattr(gl, q)).tobytes()
                    for q in ("GL_CURRENT_RASTER_POSITION", "GL_CURRENT_RASTER_DISTANCE")]
        return out
    assert testing.run_fixedfunc(fn, backend) == testing.run_mesa(fn)


# -- Mesa's inverse and MVP, read back ------------------------------------------------
# An ARB vertex program reads state.matrix.modelview.inverse (Mesa's
# GLmatrix::inv, from the routine of the matrix's type) and state.matrix.mvp
# (_ModelProjectMatrix) into a texcoord; a fragment program writes it to a
# float32 renderbuffer, a point per row.  The rasterizer's interpolation
# turns -0.0 into +0.0, so zeros are compared without their signs.  Row 3
# of the inverse is left out: Mesa's 3D inverters leave it as an earlier
# inversion of the same GLmatrix left it, and nothing fixed-function reads it.
_ROWS = [("modelview.inverse", k) for k in range(3)] + [("mvp", k) for k in range(4)]


def _mesa_rows(setup):
    def fn(GL, GLU):
        import OpenGL.GL.ARB.fragment_program as fp
        import OpenGL.GL.ARB.vertex_program as vp
        fbo, rb = GL.glGenFramebuffers(1), GL.glGenRenderbuffers(1)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA32F, 16, 16)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0,
                                     GL.GL_RENDERBUFFER, rb)
        GL.glViewport(0, 0, 16, 16)
        setup(GL)

        def program(target, src):
            vp.glBindProgramARB(target, vp.glGenProgramsARB(1))
            vp.glProgramStringARB(target, vp.GL_PROGRAM_FORMAT_ASCII_ARB, len(src), src)
            GL.glEnable(target)
        program(fp.GL_FRAGMENT_PROGRAM_ARB,
                b"!!ARBfp1.0\nMOV result.color, fragment.texcoord[0];\nEND\n")
        for i, (m, k) in enumerate(_ROWS):
            program(vp.GL_VERTEX_PROGRAM_ARB,
                    f"!!ARBvp1.0\nMOV result.position, vertex.position;\n"
                    f"MOV result.texcoord[0], state.matrix.{m}.row[{k}];\nEND\n".encode())
            GL.glBegin(GL.GL_POINTS)
            GL.glVertex2f((i + 0.5) / 8 - 1, -1 + 1 / 16)
            GL.glEnd()
        GL.glFinish()
        data = GL.glReadPixels(0, 0, len(_ROWS), 1, GL.GL_RGBA, GL.GL_FLOAT)
        return np.frombuffer(data, np.float32).reshape(len(_ROWS), 4) + np.float32(0.0)
    return testing.run_mesa(fn)


def _fixedfunc_rows(setup, backend):
    """The inverse and MVP fixedfunc uploads (u_normal's rows, u_mvp)."""
    def fn(gl, glu):
        from fixedfunc import context, matrix
        setup(gl)
        gl.glBegin(gl.GL_POINTS)  # a draw: Mesa's state validation
        gl.glVertex2f(0.0, 0.0)
        gl.glEnd()
        st = context.current().state
        mv, p = st.modelview.snapshot(), st.projection.snapshot(False)
        inv, mvp = mv.inv, matrix.mul_matrix(p, mv)
        return np.array([[m[k], m[4 + k], m[8 + k], m[12 + k]]
                         for m, rows in ((inv, 3), (mvp, 4)) for k in range(rows)],
                        np.float32) + np.float32(0.0)
    return testing.run_fixedfunc(fn, backend)


def _with_frustum(modelview):
    def setup(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.6, 0.5, -0.45, 0.55, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        modelview(gl)
    return setup


@pytest.mark.parametrize("name", sorted(MODELVIEWS))
def test_inverse_and_mvp_are_mesas(backend, name):
    setup = _with_frustum(MODELVIEWS[name])
    expected, actual = _mesa_rows(setup), _fixedfunc_rows(setup, backend)
    assert expected.tobytes() == actual.tobytes(), (expected, actual)


@pytest.mark.parametrize("seed", range(12))
def test_inverse_and_mvp_after_random_programs(backend, seed):
    """Random programs, mostly of rotations, scales and loads (each inverse
    routine, singular matrices included)."""
    import random
    fixedfunc.ERROR_CHECKING = False
    calls = [c for c in _random_program(random.Random(1000 + seed), 40)
             if c[0] not in ("glMatrixMode", "raster", "bitmap", "draw")]

    def setup(gl):
        glu = __import__("OpenGL.GLU" if gl.__name__.startswith("OpenGL") else "fixedfunc.glu",
                         fromlist=["_"])
        for name, args in calls:
            getattr(glu if name.startswith("glu") else gl, name)(*args)
    expected, actual = _mesa_rows(setup), _fixedfunc_rows(setup, backend)
    assert expected.tobytes() == actual.tobytes(), (calls, expected, actual)


def test_slot_products_are_mesas_products():
    """uniforms._products (P x MV for many slots at once, numpy) gives the
    bits matrix.mul_matrix gives slot by slot (matmul34 where both are 3D,
    else matmul4): one P for all slots or one a slot, all slots affine,
    some, or none; an infinite entry where matmul34 leaves its term out."""
    from fixedfunc import matrix, uniforms
    rng = np.random.default_rng(13)

    def analysed(flags):
        values = rng.standard_normal(16)
        if not flags & matrix.NOT_3D:
            values[[3, 7, 11]], values[15] = 0.0, 1.0
        m = matrix.Analysed(np.float32(values).tolist())
        m.flags, m.type, m._inv, m._inv_flags = flags, matrix.MATRIX_GENERAL, None, None
        return m

    kinds = (matrix.FLAG_ROTATION | matrix.FLAG_TRANSLATION, matrix.FLAG_GENERAL,
             matrix.FLAG_PERSPECTIVE)
    for trial in range(24):
        k = 2 + trial % 7
        pick = [kinds[0]] * k if trial % 3 == 0 else [kinds[i % 3] for i in rng.permutation(k)]
        mvs = [analysed(f) for f in pick]
        ps = [analysed(kinds[trial % 2 * 2] if trial % 4 else kinds[0])
              for _ in range(1 if trial % 2 else k)]
        # Infinite entries, whose products with a 0 are NaN: matmul34 leaves
        # out P's A(i,3) B(3,j) terms in columns 0-2 and forms no row 3.
        inf = trial // 3 % 3
        for m in ps if inf == 1 else mvs if inf == 2 else ():
            m[12 if m in ps else 0] = float("inf")
        mv_bytes = b"".join(matrix._S16.pack(*m) for m in mvs)
        with np.errstate(invalid="ignore"):
            got = uniforms._products(ps, mvs, mv_bytes).tobytes()
        want = b"".join(matrix._S16.pack(*matrix.mul_matrix(ps[i % len(ps)], mv))
                        for i, mv in enumerate(mvs))
        assert got == want, trial


def test_slot_normals_shared_or_not():
    """uniforms._normals_bytes forms u_normal[] once for all slots where
    _alike finds every modelview analysed alike (objects placed by
    glTranslate under one rotation) and their upper 3x3 bits are one: the
    bytes slot by slot's _normal_uniform gives, there and where one slot
    differs (scaled, rotated, its inverse formed)."""
    from fixedfunc import matrix, uniforms
    stack = matrix.MatrixStack(32, lambda code: None)
    stack.rotate(30.0, 1.0, 1.0, 0.0)
    stack.analyse()

    def placed(k, odd=None):
        out = []
        for i in range(k):
            stack.push()
            stack.translate(0.1 * i - 0.3, 0.05 * i, 0.0)
            if i == odd:
                (stack.scale(1.0, 2.0, 1.0) if k % 2 else stack.rotate(10.0, 0.0, 0.0, 1.0))
            out.append(stack.snapshot())
            stack.pop()
        return out

    # (a rotated slot is analysed alike: its upper 3x3 bits differ)
    cases = [(placed(6), True), (placed(5, odd=3), False), (placed(6, odd=0), True)]
    inverted = placed(4)
    inverted[2].inv  # (its inverse formed: normal_bytes takes it)
    cases.append((inverted, False))
    for mvs, alike in cases:
        assert uniforms._alike(mvs) is alike
        mv_bytes = b"".join(matrix._S16.pack(*m) for m in mvs)
        want = b"".join(matrix._S16.pack(*uniforms._normal_uniform(m)) for m in mvs)
        assert uniforms._normals_bytes(mvs, mv_bytes, alike) == want
        assert uniforms._normals_bytes(mvs, mv_bytes) == want


def test_snapshot_shortcut_is_analysed():
    """MatrixStack.snapshot's shortcut (a rotation, maybe translated, stale in
    type and inverse only: matrix._STEADY_ANALYSED) gives what analysed()
    gives for the same matrix and flags: the flags, the type, the inverse
    flags and, formed from them, the inverse, bit for bit; the other flags
    take analysed() itself."""
    from fixedfunc import matrix
    taken = packed = 0
    for axis in ((0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.0)):
        for move in ((0.25, -0.5, 0.0), (0.1, 0.2, 0.3), (0.0, 0.0, 0.0)):
            for analyse_first in (True, False):
                stack = matrix.MatrixStack(32, lambda code: None)
                stack.rotate(33.0, *axis)
                if analyse_first:
                    stack.analyse()
                stack.push()
                stack.translate(*move)
                before = (list(stack.top), stack.flags, stack.type, stack.inv, stack.inv_flags)
                taken += before[1] in matrix._STEADY_ANALYSED
                flags, mtype, inv, inv_flags = matrix.analysed(*before)
                out = stack.snapshot()
                assert out == before[0]
                assert out.packed in (None, matrix._S16.pack(*out))
                packed += out.packed is not None
                assert (out.flags, out.type, out._inv_flags) == (flags, mtype, inv_flags)
                assert (stack.flags, stack.type) == (flags, mtype)
                want = matrix.inverse_of(before[0], mtype, inv, inv_flags)
                assert matrix._S16.pack(*out.inv) == matrix._S16.pack(*want)
    assert taken >= 6 and packed == taken  # (the shortcut's cases are among them)


def test_attribute_commands_in_every_mode_and_in_lists(backend):
    """glPushMatrix, glTranslatef, glPopMatrix (and glCallList) are a
    State's instance attributes only (state.ATTRIBUTE_COMMANDS: the gl
    wrappers load them as attributes), in every matrix mode; a list compiled
    in one mode and called in another acts on the stack current then, with
    the same matrices and depths as Mesa's."""
    from fixedfunc import state as state_module

    def fn(gl, glu):
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glTranslatef(0.125, -0.5, 0.0)
        gl.glPushMatrix()
        gl.glTranslatef(0.25, 0.75, 1.5)
        gl.glEndList()
        out = {}
        for mode in ("GL_MODELVIEW", "GL_TEXTURE", "GL_PROJECTION"):
            gl.glMatrixMode(getattr(gl, mode))
            if hasattr(gl, "_ctx"):  # (fixedfunc: what the wrappers find on the state)
                st = gl._ctx.state
                for name in state_module.ATTRIBUTE_COMMANDS:
                    assert name in vars(st) and not hasattr(type(st), name), (mode, name)
            gl.glRotatef(30.0, 0.0, 0.0, 1.0)
            gl.glCallList(lst)
            gl.glTranslatef(-0.5, 0.0, 0.25)
            out[mode] = gl.glGetFloatv(getattr(gl, mode + "_MATRIX"))
            out[mode + " depth"] = gl.glGetIntegerv(getattr(gl, mode + "_STACK_DEPTH"))
            gl.glPopMatrix()
            out[mode + " popped"] = gl.glGetFloatv(getattr(gl, mode + "_MATRIX"))
        return out
    expected = testing.run_mesa(fn)
    actual = testing.run_fixedfunc(fn, backend)
    for key in expected:
        np.testing.assert_array_equal(actual[key], expected[key], err_msg=key)
