"""The raster position, glWindowPos, glBitmap and glPixelStore against Mesa."""
import numpy as np
import pytest

from fixedfunc import testing

RASTER_PNAMES = ("GL_CURRENT_RASTER_POSITION", "GL_CURRENT_RASTER_POSITION_VALID",
                 "GL_CURRENT_RASTER_COLOR", "GL_CURRENT_RASTER_DISTANCE",
                 "GL_CURRENT_RASTER_TEXTURE_COORDS", "GL_CURRENT_RASTER_INDEX")
STORE_PNAMES = ("GL_UNPACK_ALIGNMENT", "GL_UNPACK_LSB_FIRST", "GL_UNPACK_ROW_LENGTH",
                "GL_UNPACK_SKIP_ROWS", "GL_UNPACK_SKIP_PIXELS", "GL_UNPACK_SWAP_BYTES",
                "GL_PACK_ALIGNMENT", "GL_PACK_ROW_LENGTH")
RNG = np.random.default_rng(7)
EXACT = {"max_off_fraction": 0.0, "off_threshold": 0}  # bitmaps match Mesa pixel for pixel
BITS = bytes(RNG.integers(0, 256, 512, dtype=np.uint8))


def raster_state(gl):
    """Every raster query in every glGet form, as PyOpenGL returns them."""
    out = []
    for name in RASTER_PNAMES:
        p = getattr(gl, name)
        for get in (gl.glGetFloatv, gl.glGetIntegerv, gl.glGetBooleanv, gl.glGetDoublev):
            value = get(p)
            out.append((name, get.__name__, np.asarray(value).dtype.str, np.shape(value),
                        np.asarray(value).tolist()))
    return out


def both(fn, width=64, height=48):
    """``fn(gl)``'s result on Mesa and on fixedfunc (EGL), which must be equal."""
    expected = testing.run_mesa(lambda gl, glu: fn(gl), width, height)
    actual = testing.run_fixedfunc(lambda gl, glu: fn(gl), "egl", width, height)
    assert actual == expected
    return expected


# -- where the raster position goes ---------------------------------------------------
# Projections and modelviews given as matrices: glFrustum, glRotate and
# friends compose in double on fixedfunc's matrix stack and in GLfloat in
# Mesa, so their matrices can differ in the last bit (glGet shows it); loaded
# matrices are the same float32 numbers in both, so these tests see the
# raster arithmetic alone.
_FRUSTUM = (1.25, 0.0, 0.0, 0.0, 0.0, 1.8181818, 0.0, 0.0, 0.125, -0.09090909, -1.1052631, -1.0,
            0.0, 0.0, -2.1052632, 0.0)
_ROTATED = (0.85019410, 0.45972976, -0.25655121, 0.0, -0.36940187, 0.87215394, 0.32081372, 0.0,
            0.37102473, -0.16709459, 0.91339141, 0.0, 0.3, -0.2, -5.0, 1.0)
_SCALED = (0.3, 0.0, 0.0, 0.0, 0.0, 1.7, 0.0, 0.0, 0.0, 0.0, -0.5, 0.0, 0.03, 0.34, -0.15, 1.0)
MATRICES = {
    "identity": lambda gl: None,
    "ortho": lambda gl: gl.glOrtho(-3.0, 5.0, -2.0, 7.0, -4.0, 9.0),
    "perspective": lambda gl: (gl.glLoadMatrixf(_FRUSTUM), gl.glMatrixMode(gl.GL_MODELVIEW),
                               gl.glLoadMatrixf(_ROTATED)),
    "scaled": lambda gl: (gl.glMatrixMode(gl.GL_MODELVIEW), gl.glLoadMatrixf(_SCALED)),
}
POINTS = [(0.0, 0.0, 0.0, 1.0), (0.31, -0.77, 0.4, 1.0), (1.2, 0.5, 0.0, 1.0),
          (0.2, 0.3, -1.5, 1.0), (0.2, 0.1, 0.3, 2.5), (0.2, 0.1, 0.3, -1.0),
          (0.1, 0.2, 0.3, 0.0), (0.0, 0.0, 0.0, 0.0), (1.0, -1.0, 1.0, 1.0),
          (-2.5, 3.25, 0.5, 1.7), (0.999, 0.5, -0.999, 1.0)]


@pytest.mark.parametrize("matrices", list(MATRICES))
def test_raster_position_under_matrices(matrices):
    def fn(gl):
        gl.glViewport(3, -5, 50, 40)
        gl.glDepthRange(0.25, 0.875)
        gl.glMatrixMode(gl.GL_PROJECTION)
        MATRICES[matrices](gl)
        gl.glColor4f(0.25, 0.5, 2.0, -0.5)  # unclamped, as the raster color keeps it
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glLoadMatrixf((0.5, 0.25, 0.0, 0.0, -0.25, 0.5, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0,
                          0.125, 0.0, 0.0, 1.0))
        gl.glTexCoord4f(0.5, 0.25, 2.0, 1.5)
        out = [raster_state(gl)]
        for i, p in enumerate(POINTS):
            gl.glColor3f(0.1 * i, 0.5, 1.0 - 0.05 * i)
            gl.glRasterPos4f(*p)  # a clipped one leaves everything as it was
            out.append(raster_state(gl))
        return out
    states = both(fn)
    valid = [s[4][4] for s in states[1:]]
    assert True in valid and False in valid, valid  # the points cover both cases


def test_raster_position_argument_forms():
    def fn(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0, 64, 0, 48, -1, 1)
        out = []
        calls = [("glRasterPos2i", (3, 4)), ("glRasterPos2s", (5, 6)),
                 ("glRasterPos2d", (7.25, 8.5)), ("glRasterPos2f", (9.125, 1.0)),
                 ("glRasterPos3i", (1, 2, 0)), ("glRasterPos3d", (1.1, 2.2, 0.3)),
                 ("glRasterPos4s", (10, 20, 0, 2)), ("glRasterPos4d", (3.3, 4.4, 0.1, 1.0)),
                 ("glRasterPos2iv", ([11, 12],)), ("glRasterPos2fv", (np.array([1.5, 2.5]),)),
                 ("glRasterPos3dv", ((4.0, 5.0, 0.5),)), ("glRasterPos4fv", ([1, 2, 0, 1],)),
                 ("glRasterPos3sv", ([7, 8, 0],)), ("glRasterPos4iv", ((8, 8, 0, 2),)),
                 ("glWindowPos2i", (5, -7)), ("glWindowPos2f", (10.75, 20.25)),
                 ("glWindowPos3d", (1.5, 2.5, 0.75)), ("glWindowPos3f", (1.0, 2.0, 1.5)),
                 ("glWindowPos2sv", ([3, 4],)), ("glWindowPos3fv", ((9.0, 8.0, -0.5),)),
                 ("glWindowPos2dv", (np.array([6.5, 7.5]),)), ("glWindowPos3iv", ([1, 1, 1],))]
        for name, args in calls:
            getattr(gl, name)(*args)
            out.append((name, gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION).tolist()))
        return out
    both(fn)


def test_window_pos_is_valid_unlit_and_clamps_color_and_depth():
    def fn(gl):
        gl.glDepthRange(0.2, 0.6)
        gl.glRasterPos3f(3.0, 0.0, 0.0)  # invalid first
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glColor4f(2.0, -0.5, 0.25, 0.75)
        gl.glTexCoord2f(0.5, 0.25)
        gl.glWindowPos3f(-5.5, 100.25, 0.5)
        return raster_state(gl)
    both(fn)


# -- the raster color: lit ---------------------------------------------------------------
LIGHTING = {
    "directional": lambda gl: None,
    "positional": lambda gl: (
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 1.0, 2.0, 1.0)),
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.3),
        gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, 0.1)),
    "spot": lambda gl: (
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.2, 0.1, 2.0, 1.0)),
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.0, 0.1, -1.0)),
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 40.0),
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 3.5)),
    "directional spot": lambda gl: (
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.1, 0.2, 1.0, 0.0)),
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.0, -0.1, -1.0)),
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 60.0)),
    "local viewer, two lights": lambda gl: (
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1),
        gl.glEnable(gl.GL_LIGHT1),
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.3, 0.9, 0.2, 1.0)),
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (0.6, 0.6, 0.9, 1.0)),
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-1.0, 0.5, 1.0, 1.0))),
    "separate specular": lambda gl: (
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR),
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.4, 1.0, 0.0))),
    "color material": lambda gl: (
        gl.glEnable(gl.GL_COLOR_MATERIAL), gl.glColor4f(0.9, 0.2, 0.4, 0.6)),
    "back side": lambda gl: gl.glNormal3f(0.0, 0.3, -1.0),
}


@pytest.mark.parametrize("setup", list(LIGHTING))
def test_lit_raster_color(setup):
    """shade_rastpos's arithmetic, to the bit (identity modelview: there
    Mesa's object-space and eye-space lighting are the same)."""
    def fn(gl):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.8, 0.7, 0.6, 1.0))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 17.0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.05, 0.1, 0.0, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.7, 0.5, 0.3, 0.8))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.1, 0.2, 0.3, 1.0))
        gl.glNormal3f(0.2, 0.3, 0.9)
        LIGHTING[setup](gl)
        out = []
        for p in ((0.0, 0.0, 0.0), (0.3, -0.4, 0.5), (-0.8, 0.7, -0.2)):
            gl.glRasterPos3f(*p)
            out.append(gl.glGetFloatv(gl.GL_CURRENT_RASTER_COLOR).tolist())
            out.append(gl.glGetIntegerv(gl.GL_CURRENT_RASTER_COLOR).tolist())
        return out
    colors = both(fn)
    assert any(c != [1.0, 1.0, 1.0, 1.0] for c in colors[::2])


def test_lit_raster_color_under_a_rotation_draws_like_mesa(check):
    """Under a rotation Mesa lights directional lights in object space;
    the bitmap's pixels are the same."""
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glRotatef(25.0, 0.3, 1.0, 0.2)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.8, 0.7, 0.6, 1.0))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 9.0)
        for i in range(6):
            gl.glNormal3f(0.2 * i - 0.5, 0.3, 0.9)
            gl.glRasterPos2f(-0.8 + 0.25 * i, -0.3)
            gl.glBitmap(16, 16, 0, 0, 0, 0, b"\xff" * 64)  # rows padded to 4 bytes
    check(scene, name="lit-bitmaps", **EXACT)


# -- glBitmap -----------------------------------------------------------------------------
def _bitmaps(gl):
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColor3f(1.0, 0.5, 0.25)
    gl.glRasterPos2f(-0.9, -0.9)
    for i, (xo, yo) in enumerate([(0, 0), (2.5, -1.5), (-3.25, 0.75), (0.49999, 0.50001),
                                  (7.0, 9.9999), (-0.0001, 0.0001)]):
        gl.glBitmap(13, 7, xo, yo, 9.3, 4.6 + 0.1 * i, BITS)


@pytest.mark.parametrize("store", [
    {},
    {"GL_UNPACK_ALIGNMENT": 1},
    {"GL_UNPACK_ALIGNMENT": 8, "GL_UNPACK_LSB_FIRST": 1},
    {"GL_UNPACK_ROW_LENGTH": 29, "GL_UNPACK_SKIP_PIXELS": 3, "GL_UNPACK_SKIP_ROWS": 2},
    {"GL_UNPACK_SKIP_PIXELS": 13, "GL_UNPACK_LSB_FIRST": 1, "GL_UNPACK_ALIGNMENT": 2},
])
def test_bitmap_pixels(check, store):
    def scene(gl, glu):
        for name, value in store.items():
            gl.glPixelStorei(getattr(gl, name), value)
        _bitmaps(gl)
        gl.glWindowPos2f(-4.5, 50.25)  # partly off the frame
        gl.glBitmap(20, 12, 0.0, 0.0, 0.0, 0.0, np.frombuffer(BITS, np.uint8))
    name = "bitmaps-" + "-".join(f"{k[10:]}{v}" for k, v in store.items())
    check(scene, name=name, **EXACT)


def test_bitmap_argument_forms_and_moves(check):
    def scene(gl, glu):
        import ctypes
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glWindowPos2i(3, 5)
        gl.glColor4f(0.2, 1.0, 0.4, 1.0)
        gl.glBitmap(8, 4, 0, 0, 10, 0, [0xF0, 0x0F, 0xAA, 0x55])
        gl.glBitmap(8, 4, 0, 0, 10, 0, (ctypes.c_ubyte * 4)(0x81, 0x42, 0x24, 0x18))
        gl.glBitmap(8, 2, 0, 0, 10, 0, ctypes.cast((ctypes.c_ubyte * 2)(0xC3, 0x3C),
                                                   ctypes.POINTER(ctypes.c_ubyte)))
        gl.glBitmap(8, 4, 0, 0, 10, 0, np.array([[0xFF], [0x00], [0xFF], [0x3C]], np.uint8))
        gl.glBitmap(0, 0, 0, 0, -30.5, 12.25, None)  # a pure move
        gl.glBitmap(9, 3, 0, 0, 0, 0, bytearray(b"\xff\x80\x81\x80\xc3\x00"))
        gl.glRasterPos3f(0.0, 0.0, 2.0)  # clipped: invalid, nothing drawn, no move
        gl.glBitmap(8, 4, 0, 0, -50, -50, b"\xff" * 4)
        gl.glWindowPos2i(40, 30)
        gl.glBitmap(8, 4, 0, 0, 0, 0, b"\xff" * 4)
    check(scene, name="bitmap-forms", **EXACT)


def test_bitmap_raster_state_after_moves():
    def fn(gl):
        gl.glWindowPos2f(1.5, 2.25)
        gl.glBitmap(0, 0, 0, 0, 0.1, 0.2, None)
        gl.glBitmap(3, 3, 0, 0, 1e-3, -7.75, b"\xff" * 12)
        a = gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION).tolist()
        gl.glRasterPos2f(5.0, 0.0)
        gl.glBitmap(0, 0, 0, 0, 3.0, 3.0, None)
        return a, raster_state(gl)
    both(fn)


@pytest.mark.parametrize("func", ["GL_LESS", "GL_GREATER", "GL_ALWAYS"])
def test_bitmap_depth_test_blend_and_mask(check, func):
    def scene(gl, glu):
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glBegin(gl.GL_QUADS)  # a slanted quad in depth
        gl.glColor3f(0.3, 0.3, 0.9)
        gl.glVertex3f(-1, -1, -0.8)
        gl.glVertex3f(0.7, -1, 0.8)
        gl.glVertex3f(0.7, 0.8, 0.8)
        gl.glVertex3f(-1, 0.8, -0.8)
        gl.glEnd()
        gl.glDepthFunc(getattr(gl, func))
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glColorMask(1, 1, 1, 0)
        gl.glColor4f(1.0, 0.8, 0.1, 0.7)
        for i in range(8):
            gl.glRasterPos3f(-0.95 + 0.24 * i, -0.5 + 0.1 * i, -0.6 + 0.2 * i)
            gl.glBitmap(16, 16, 0, 0, 0, 0, BITS)
        gl.glBegin(gl.GL_TRIANGLES)  # drawn after the bitmaps, over them
        gl.glColor3f(0.1, 0.9, 0.2)
        gl.glVertex3f(-0.2, -0.2, -0.9)
        gl.glVertex3f(0.2, -0.2, -0.9)
        gl.glVertex3f(0.0, 0.3, -0.9)
        gl.glEnd()
    check(scene, name=f"bitmap-depth-{func}", **EXACT)


def test_many_glyphs_and_a_large_bitmap(check):
    big = bytes(RNG.integers(0, 256, 1200 * 9, dtype=np.uint8))

    def scene(gl, glu):
        for i in range(300):  # 300 distinct glyphs in rows of 25, colors changing
            if i % 25 == 0:
                gl.glColor3f((i % 7) / 7.0, (i % 5) / 5.0, 1.0)
                gl.glWindowPos2i(1, 7 * (i // 25))
            gl.glBitmap(5, 6, 0, 0, 5, 0, BITS[i:i + 24])  # rows padded to 4 bytes
        gl.glWindowPos2i(-1100, 70)
        gl.glBitmap(1200, 9, 0, 0, 0, 0, big)  # wider than the glyph atlas
    check(scene, width=128, height=96, name="bitmap-many", **EXACT)


# -- display lists, the attribute stacks, errors --------------------------------------------
def test_display_lists_unpack_at_compile_time(check):
    def scene(gl, glu):
        gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
        lst = gl.glGenLists(2)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glColor3f(0.9, 0.9, 0.1)
        gl.glRasterPos2f(-0.5, 0.3)
        gl.glBitmap(16, 8, 0.5, 0.5, 17.0, -3.0, BITS)
        gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 0)  # runs now, not when called
        gl.glBitmap(16, 8, 0.5, 0.5, 17.0, -3.0, BITS)
        gl.glWindowPos2f(2.0, 3.0)
        gl.glBitmap(16, 8, 0, 0, 0, 0, BITS)
        gl.glEndList()
        gl.glNewList(lst + 1, gl.GL_COMPILE_AND_EXECUTE)
        gl.glRasterPos2f(-0.9, -0.9)
        gl.glBitmap(16, 8, 0, 0, 5.0, 5.0, BITS[32:])
        gl.glEndList()
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
        gl.glCallList(lst)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glTranslatef(0.4, 0.4, 0.0)
        gl.glCallList(lst + 1)
        gl.glCallList(lst)
    check(scene, name="bitmap-lists", **EXACT)


def test_push_pop_attrib_restores_the_raster_state():
    def fn(gl):
        gl.glColor3f(0.2, 0.4, 0.6)
        gl.glRasterPos2f(0.5, 0.5)
        gl.glPushAttrib(gl.GL_CURRENT_BIT)
        gl.glColor3f(1.0, 0.0, 0.0)
        gl.glRasterPos2f(3.0, 0.5)  # invalid
        inside = raster_state(gl)
        gl.glPopAttrib()
        gl.glPushAttrib(gl.GL_LIGHTING_BIT)  # does not hold the raster position
        gl.glWindowPos2f(1, 2)
        gl.glPopAttrib()
        return inside, raster_state(gl)
    both(fn)


def test_pixel_store_state_and_client_attrib_stack():
    def fn(gl):
        def stores():
            return [(n, gl.glGetIntegerv(getattr(gl, n)).tolist(),
                     gl.glGetBooleanv(getattr(gl, n)).tolist()) for n in STORE_PNAMES]
        out = [stores()]
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
        gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
        gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 5)
        gl.glPixelStoref(gl.GL_UNPACK_ROW_LENGTH, 6.5)
        gl.glPixelStoref(gl.GL_PACK_ROW_LENGTH, 2.4)
        gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, 1)
        out.append(stores())
        gl.glPopClientAttrib()
        out.append(stores())
        return out
    both(fn)


@pytest.mark.parametrize("call", [
    ("glPixelStorei", ("GL_UNPACK_ALIGNMENT", 3)),
    ("glPixelStorei", ("GL_UNPACK_ROW_LENGTH", -1)),
    ("glPixelStorei", ("GL_UNPACK_SKIP_ROWS", -2)),
    ("glPixelStorei", ("GL_LIGHTING", 1)),
    ("glBitmap", (-1, 2, 0, 0, 5, 5, b"\x00\x00")),
    ("glBitmap", (2, -1, 0, 0, 5, 5, b"\x00\x00")),
])
def test_errors_like_mesa(call):
    name, args = call

    def fn(gl):
        import fixedfunc
        import OpenGL
        args_ = tuple(getattr(gl, a) if isinstance(a, str) else a for a in args)
        gl.glWindowPos2f(1.0, 1.0)
        try:
            getattr(gl, name)(*args_)
            code = 0
        except (OpenGL.error.GLError, fixedfunc.GLError) as exc:
            code = int(exc.err)
        return code, gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION).tolist(), \
            int(gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT))
    code = both(fn)[0]
    assert code != 0


def test_inside_begin_end_is_invalid_operation():
    def fn(gl):
        import fixedfunc
        import OpenGL
        out = []
        for name, args in (("glRasterPos2f", (0.5, 0.5)), ("glWindowPos2f", (1, 1)),
                           ("glBitmap", (1, 1, 0, 0, 1, 1, b"\x80")),
                           ("glPixelStorei", (gl.GL_UNPACK_ALIGNMENT, 1))):
            gl.glBegin(gl.GL_POINTS)
            getattr(gl, name)(*args)
            try:
                gl.glEnd()
                out.append(0)
            except (OpenGL.error.GLError, fixedfunc.GLError) as exc:
                out.append(int(exc.err))
        return out, raster_state(gl)
    codes = both(fn)[0]
    assert codes == [0x0502] * 4
