"""Per-fragment tests and operations (GL 2.1 section 4.1) against Mesa, exact:
the alpha test, scissor, stencil (every function and operation, separate
front and back), blending (separate factors, every equation, the constant
color), logic ops, dithering, multisample coverage, glDrawBuffer and
glReadBuffer; their queries, errors, attribute groups and display lists."""
import numpy as np
import pytest

from fixedfunc import testing

import geometry

EXACT = dict(off_threshold=0, max_off_fraction=0.0)
FUNCS = ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
         "GL_GEQUAL", "GL_ALWAYS"]
OPS = ["GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT", "GL_INCR_WRAP",
       "GL_DECR_WRAP"]


def _exact(check, scene, w=64, h=64, **kw):
    expected, _ = check(scene, w, h, **EXACT, **kw)
    # (a test that cannot fail is a defect: Mesa's frame shows something)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 1
    return expected


def _show_stencil(gl):
    """The stencil values as the red channel: one additive pass per bit,
    each drawn where that bit is set (GL_EQUAL under a one-bit mask)."""
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glDisable(gl.GL_ALPHA_TEST)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    for bit in range(8):
        gl.glStencilFunc(gl.GL_EQUAL, 1 << bit, 1 << bit)
        gl.glColor4ub(1 << bit, 0, 0, 0)
        gl.glRectf(-1, -1, 1, 1)
    gl.glDisable(gl.GL_BLEND)
    gl.glDisable(gl.GL_STENCIL_TEST)


def _three_triangles(gl):
    """Overlapping triangles at three depths (front one drawn last)."""
    gl.glBegin(gl.GL_TRIANGLES)
    for z, (x0, y0) in ((0.2, (-0.9, -0.9)), (0.6, (-0.5, -0.6)), (-0.3, (-0.7, -0.2))):
        gl.glVertex3f(x0, y0, z)
        gl.glVertex3f(x0 + 1.6, y0 + 0.1, z)
        gl.glVertex3f(x0 + 0.5, y0 + 1.5, z)
    gl.glEnd()


# -- stencil ------------------------------------------------------------------------
@pytest.mark.parametrize("which", ["sfail", "zfail", "zpass"])
@pytest.mark.parametrize("op", OPS)
def test_stencil_op(check, op, which):
    def scene(gl, glu):
        gl.glClearStencil(254)  # INCR saturates and INCR_WRAP wraps after two
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glRectf(-0.2, -1, 1, 0.3)  # depth 0.5 where later triangles fail or pass
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)  # a region of 1 (DECR and DECR_WRAP to 0, -1)
        gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
        gl.glDepthMask(gl.GL_FALSE)
        gl.glRectf(-1, 0.2, 0.1, 1)
        gl.glDepthMask(gl.GL_TRUE)
        gl.glStencilFunc(gl.GL_LEQUAL, 1, 0xFF)  # fails nowhere; sfail: GL_GREATER below
        ops = ["GL_KEEP"] * 3
        ops[["sfail", "zfail", "zpass"].index(which)] = op
        gl.glStencilOp(*(getattr(gl, o) for o in ops))
        if which == "sfail":
            gl.glStencilFunc(gl.GL_GREATER, 1, 0xFF)  # fails everywhere but at 0
        _three_triangles(gl)
        gl.glTranslatef(0.3, 0.3, 0)
        _three_triangles(gl)
        _show_stencil(gl)
    _exact(check, scene)


@pytest.mark.parametrize("func", FUNCS)
def test_stencil_func_with_ref_and_mask(check, func):
    def scene(gl, glu):
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
        for i in range(8):  # bands of stencil values 0..7 (and 0x85 over a corner)
            gl.glColor3f(0.1 * i, 0.1, 0.1)
            gl.glStencilFunc(gl.GL_ALWAYS, i, 0xFF)
            gl.glRectf(-1 + i * 0.25, -1, -0.75 + i * 0.25, 1)
        gl.glStencilFunc(gl.GL_ALWAYS, 0x85, 0xFF)
        gl.glRectf(0.5, 0.5, 1, 1)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
        gl.glStencilFunc(getattr(gl, func), 0x105, 0x07)  # ref above 255: clamped, then masked
        gl.glColor3f(0.2, 0.9, 0.4)
        gl.glRectf(-1, -0.5, 1, 0.8)
        gl.glDisable(gl.GL_STENCIL_TEST)
    _exact(check, scene)


def test_stencil_write_mask_and_masked_clear(check):
    def scene(gl, glu):
        gl.glClearStencil(0xFF)
        gl.glStencilMask(0x0F)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)  # only the low bits
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilMask(0x3C)
        gl.glStencilFunc(gl.GL_ALWAYS, 0xA5, 0xFF)
        gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
        gl.glRectf(-0.8, -0.8, 0.3, 0.5)
        gl.glStencilMask(0xFFFFFFFF)
        gl.glStencilOp(gl.GL_INVERT, gl.GL_INVERT, gl.GL_INVERT)
        gl.glRectf(-0.2, -0.4, 0.9, 0.9)
        _show_stencil(gl)
    _exact(check, scene)


def _two_facings(gl):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-0.9, -0.8)  # counterclockwise: front
    gl.glVertex2f(0.3, -0.8)
    gl.glVertex2f(-0.3, 0.7)
    gl.glVertex2f(-0.1, -0.6)  # clockwise: back
    gl.glVertex2f(0.3, 0.9)
    gl.glVertex2f(0.9, -0.7)
    gl.glEnd()


@pytest.mark.parametrize("front_face", ["GL_CCW", "GL_CW"])
@pytest.mark.parametrize("mode", ["GL_FILL", "GL_LINE", "GL_POINT"])
def test_stencil_separate_front_and_back(check, front_face, mode):
    def scene(gl, glu):
        gl.glFrontFace(getattr(gl, front_face))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, mode))
        gl.glPointSize(3)
        gl.glClearStencil(0x10)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFuncSeparate(gl.GL_FRONT, gl.GL_ALWAYS, 0x21, 0xFF)
        gl.glStencilFuncSeparate(gl.GL_BACK, gl.GL_EQUAL, 0x10, 0xFF)
        gl.glStencilOpSeparate(gl.GL_FRONT, gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
        gl.glStencilOpSeparate(gl.GL_BACK, gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glStencilMaskSeparate(gl.GL_BACK, 0x03)
        _two_facings(gl)
        gl.glBegin(gl.GL_LINES)  # lines and points are front facing
        gl.glVertex2f(-1, 0.95)
        gl.glVertex2f(1, 0.85)
        gl.glEnd()
        _show_stencil(gl)
    _exact(check, scene)


def test_stencil_masked_scene_with_lighting_and_texture(check):
    """The Red Book's stencil.c idea: a diamond written into the stencil, a
    lit sphere inside it, a textured square outside."""
    def scene(gl, glu):
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        texels = np.array([[(255, 40, 40, 255) if (i + j) % 2 else (40, 40, 255, 255)
                            for i in range(4)] for j in range(4)], np.uint8)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, texels)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glClearStencil(0)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 0x1, 0x1)
        gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
        gl.glColorMask(0, 0, 0, 0)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-0.6, 0), (0, -0.6), (0.6, 0), (0, 0.6)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glColorMask(1, 1, 1, 1)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
        gl.glStencilFunc(gl.GL_NOTEQUAL, 0x1, 0x1)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(1.8 * s - 0.9, 1.8 * t - 0.9)
        gl.glEnd()
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glStencilFunc(gl.GL_EQUAL, 0x1, 0x1)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 1, 0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2, 0.8, 0.3, 1))
        glu.gluSphere(glu.gluNewQuadric(), 0.55, 16, 12)
    _exact(check, scene)


def test_stencil_masked_scene_outlined_with_polygon_offset(check):
    """The issue's combination: a stencil mask, a lit filled object pushed
    back with polygon offset, its outline drawn over it as lines."""
    def scene(gl, glu):
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 2, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
        gl.glColorMask(0, 0, 0, 0)
        gl.glRectf(-0.7, -0.9, 0.5, 0.6)
        gl.glColorMask(1, 1, 1, 1)
        gl.glStencilFunc(gl.GL_EQUAL, 2, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(40, 1, 1, 10)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0, 0, -4)
        gl.glRotatef(30, 1, 1, 0)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(1.0, 1.0)
        quad = glu.gluNewQuadric()
        glu.gluCylinder(quad, 0.8, 0.4, 1.0, 12, 3)
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glColor3f(1, 1, 1)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        glu.gluCylinder(quad, 0.8, 0.4, 1.0, 12, 3)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    _exact(check, scene)


# -- scissor --------------------------------------------------------------------------
def test_scissored_draws_and_clears(check):
    def scene(gl, glu):
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(4, 9, 30, 20)
        gl.glClearColor(0.9, 0.3, 0.1, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glScissor(20, 3, 40, 50)
        gl.glColor3f(0.1, 0.7, 0.9)
        gl.glRectf(-1, -1, 1, 1)
        gl.glScissor(-10, 40, 30, 100)  # partly outside the frame
        gl.glClearColor(0.4, 0.4, 0.0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glScissor(0, 0, 64, 64)
        gl.glDisable(gl.GL_SCISSOR_TEST)
        gl.glViewport(8, 8, 40, 20)  # the scissor box is not the viewport
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(0, 0, 24, 64)
        gl.glColor3f(0.9, 0.9, 0.9)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(-1, -1)
        gl.glVertex2f(1, -1)
        gl.glVertex2f(0, 1)
        gl.glEnd()
    _exact(check, scene)


@pytest.mark.parametrize("height", [12, 1])
@pytest.mark.parametrize("kind", ["plain", "attenuated", "polygon_point", "smooth", "sprite"])
def test_scissored_points_stop_at_the_box(check, kind, height):
    """Points on the rows around the scissor box's edges (fuzz seed 3031):
    fixedfunc's legacy points are sprites, which llvmpipe lets through one
    row below the box where Mesa's legacy points stop (its sprites pass
    there too: the "sprite" case)."""
    def scene(gl, glu):
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(10, 20, 30, height)
        gl.glPointSize(3.0)
        if kind == "attenuated":
            gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, [1.0, 0.5, 0.0])
        elif kind == "smooth":
            gl.glEnable(gl.GL_POINT_SMOOTH)
        elif kind == "sprite":
            gl.glEnable(gl.GL_POINT_SPRITE)
        gl.glColor3f(1.0, 0.8, 0.2)
        geometry.points_around_scissor_rows(gl, polygons=kind == "polygon_point")
    check(scene)


def test_scissored_glbitmap_and_stencil_clear(check):
    def scene(gl, glu):
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(10, 12, 30, 30)
        gl.glClearStencil(0x40)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glColor3f(1, 1, 0)
        gl.glRasterPos2f(-0.9, -0.2)
        gl.glBitmap(32, 8, 0, 0, 0, 0, bytes([0xAA, 0x55, 0xF0, 0x0F] * 8))
        gl.glRasterPos2f(-0.2, -0.2)
        gl.glBitmap(32, 8, 0, 0, 0, 0, bytes([0xFF, 0x0F, 0x3C, 0x81] * 8))
        gl.glDisable(gl.GL_SCISSOR_TEST)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_EQUAL, 0x40, 0xFF)
        gl.glColor3f(0.2, 0.3, 0.9)
        gl.glRectf(-1, -1, 1, -0.5)
    _exact(check, scene)


# -- alpha test -----------------------------------------------------------------------
@pytest.mark.parametrize("func", FUNCS)
def test_alpha_func_at_the_boundaries(check, func):
    """Columns of alpha 120..135 (as glColor4ub gives them), and 0, 1, 254,
    255, against references on and between those values, one band each:
    equality is exact; references outside [0, 1] are clamped."""
    refs = [128 / 255, 0.5, 0.0, 1.0, 1.5, -0.25]

    def scene(gl, glu):
        gl.glClearColor(0.3, 0.3, 0.3, 0.3)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColor4f(0.1, 0.2, 0.9, 0.0)
        gl.glRectf(-1, -1, -0.8, -0.8)  # (before the test: a frame that is never blank)
        gl.glEnable(gl.GL_ALPHA_TEST)
        for band, ref in enumerate(refs):
            gl.glAlphaFunc(getattr(gl, func), ref)
            y0 = -1 + band / 3
            gl.glBegin(gl.GL_QUADS)
            for i in range(16):
                a = 120 + i if ref not in (0.0, 1.0) else (0, 1, 254, 255)[i % 4]
                gl.glColor4ub(40 + 12 * i, 200 - 20 * band, 255 - 10 * i, a)
                x0 = -1 + i / 8
                for x, y in ((x0, y0), (x0 + 1 / 8, y0), (x0 + 1 / 8, y0 + 0.25), (x0, y0 + 0.25)):
                    gl.glVertex2f(x, y)
            gl.glEnd()
            gl.glBegin(gl.GL_TRIANGLES)  # a smooth alpha ramp
            gl.glColor4f(1, 1, 1, 0.0)
            gl.glVertex2f(-1, y0 + 0.25)
            gl.glColor4f(1, 0, 1, 1.0)
            gl.glVertex2f(1, y0 + 0.25)
            gl.glColor4f(0, 1, 1, 0.6)
            gl.glVertex2f(0, y0 + 1 / 3)
            gl.glEnd()
    _exact(check, scene)


def test_alpha_test_with_texture_lighting_and_blending(check):
    def scene(gl, glu):
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        texels = np.array([[(255, 255, 255, (i * 16 + j * 4) % 256) for i in range(16)]
                           for j in range(16)], np.uint8)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, texels)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.6, 0.3, 0.8))
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(gl.GL_GEQUAL, 0.3)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glBegin(gl.GL_QUADS)
        gl.glNormal3f(0.3, 0.2, 1)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(1.8 * s - 0.9, 1.8 * t - 0.9)
        gl.glEnd()
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glAlphaFunc(gl.GL_LESS, 0.5)  # a value change: no new program, the uniform
        glu.gluSphere(glu.gluNewQuadric(), 0.4, 12, 8)
    _exact(check, scene)


# -- blending -------------------------------------------------------------------------
EQUATIONS = ["GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN", "GL_MAX"]


def _blend_background(gl):
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(0.9, 0.2, 0.4, 0.3)
    gl.glVertex2f(-1, -1)
    gl.glColor4f(0.1, 0.8, 0.2, 0.9)
    gl.glVertex2f(1, -1)
    gl.glColor4f(0.5, 0.5, 0.9, 0.6)
    gl.glVertex2f(1, 1)
    gl.glColor4f(0.3, 0.1, 0.7, 0.1)
    gl.glVertex2f(-1, 1)
    gl.glEnd()


@pytest.mark.parametrize("rgb_eq", EQUATIONS)
def test_blend_equation_separate(check, rgb_eq):
    """Each RGB equation with each alpha equation, a band each."""
    def scene(gl, glu):
        _blend_background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFuncSeparate(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_ONE,
                               gl.GL_DST_ALPHA)
        for band, alpha_eq in enumerate(EQUATIONS):
            gl.glBlendEquationSeparate(getattr(gl, rgb_eq), getattr(gl, alpha_eq))
            y0 = -1 + band * 0.4
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glColor4f(0.8, 0.7, 0.1, 0.7)
            gl.glVertex2f(-0.9, y0)
            gl.glColor4f(0.2, 0.3, 0.9, 0.4)
            gl.glVertex2f(0.9, y0 + 0.05)
            gl.glColor4f(0.6, 0.9, 0.5, 1.0)
            gl.glVertex2f(0.0, y0 + 0.4)
            gl.glEnd()
    expected = _exact(check, scene, 32, 32)
    assert expected[..., 3].std() > 0  # (alpha shows the alpha equation)


FACTORS = ["GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
           "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
           "GL_ONE_MINUS_DST_ALPHA", "GL_CONSTANT_COLOR", "GL_ONE_MINUS_CONSTANT_COLOR",
           "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA", "GL_SRC_ALPHA_SATURATE"]


@pytest.mark.parametrize("factor", FACTORS)
def test_blend_func_separate_and_color(check, factor):
    def scene(gl, glu):
        _blend_background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendColor(0.25, 0.6, 1.5, 0.4)  # (1.5: clamped for a fixed-point frame)
        f = getattr(gl, factor)
        gl.glBlendFuncSeparate(f, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_ONE_MINUS_DST_ALPHA, f)
        gl.glColor4f(0.7, 0.4, 0.2, 0.6)
        gl.glRectf(-0.8, -0.8, 0.6, 0.7)
        gl.glBlendEquation(gl.GL_FUNC_REVERSE_SUBTRACT)
        gl.glBlendFunc(gl.GL_ONE, f)
        gl.glColor4f(0.1, 0.2, 0.1, 0.5)
        gl.glRectf(-0.2, -0.5, 0.9, 0.9)
    _exact(check, scene, 32, 32)


# -- logic op and dithering -----------------------------------------------------------------
LOGIC_OPS = ["GL_CLEAR", "GL_AND", "GL_AND_REVERSE", "GL_COPY", "GL_AND_INVERTED", "GL_NOOP",
             "GL_XOR", "GL_OR", "GL_NOR", "GL_EQUIV", "GL_INVERT", "GL_OR_REVERSE",
             "GL_COPY_INVERTED", "GL_OR_INVERTED", "GL_NAND", "GL_SET"]


def test_logic_ops(check):
    def scene(gl, glu):
        _blend_background(gl)
        gl.glEnable(gl.GL_COLOR_LOGIC_OP)
        gl.glEnable(gl.GL_BLEND)  # (ignored while the logic op is on)
        for i, op in enumerate(LOGIC_OPS):
            gl.glLogicOp(getattr(gl, op))
            gl.glColor4ub(0x5A, 0xC3, 0x0F, 0x99)
            x, y = -1 + (i % 4) / 2, -1 + (i // 4) / 2
            gl.glRectf(x + 0.05, y + 0.05, x + 0.45, y + 0.45)
    _exact(check, scene)


def test_dither_changes_nothing_on_either(check):
    def scene(gl, glu):
        gl.glDisable(gl.GL_DITHER)
        _blend_background(gl)
        gl.glEnable(gl.GL_DITHER)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glColor4f(0.33, 0.51, 0.77, 0.37)
        gl.glRectf(-0.7, -0.7, 0.7, 0.7)
    _exact(check, scene)


# -- multisampling --------------------------------------------------------------------------
@pytest.mark.parametrize("setup", ["alpha_to_coverage", "alpha_to_one", "coverage",
                                   "coverage_invert", "multisample_off"])
def test_multisample_coverage(check, setup):
    def scene(gl, glu):
        if setup == "multisample_off":
            gl.glDisable(gl.GL_MULTISAMPLE)
        elif setup == "alpha_to_coverage":
            gl.glEnable(gl.GL_SAMPLE_ALPHA_TO_COVERAGE)
        elif setup == "alpha_to_one":
            gl.glEnable(gl.GL_SAMPLE_ALPHA_TO_ONE)
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        else:
            gl.glEnable(gl.GL_SAMPLE_COVERAGE)
            gl.glSampleCoverage(0.5, setup == "coverage_invert")
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor4f(0.9, 0.5, 0.1, 0.0)
        gl.glVertex2f(-0.9, -0.8)
        gl.glColor4f(0.2, 0.9, 0.3, 1.0)
        gl.glVertex2f(0.8, -0.6)
        gl.glColor4f(0.3, 0.4, 0.9, 0.5)
        gl.glVertex2f(-0.2, 0.9)
        gl.glEnd()
    _exact(check, scene, 32, 32, samples=4)


# -- buffers --------------------------------------------------------------------------------
def test_draw_buffer_none_and_back(check):
    def scene(gl, glu):
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDrawBuffer(gl.GL_NONE)  # depth and stencil only
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
        gl.glStencilFunc(gl.GL_ALWAYS, 7, 0xFF)
        gl.glRectf(-0.5, -0.5, 0.5, 0.5)
        gl.glClearColor(1, 0, 0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)  # clears nothing
        gl.glDrawBuffer(gl.GL_FRONT_AND_BACK)
        gl.glDisable(gl.GL_STENCIL_TEST)
        gl.glColor3f(0.3, 0.8, 0.2)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex3f(-1, -1, 0.5)
        gl.glVertex3f(1, -1, -0.5)
        gl.glVertex3f(0, 1, 0.5)
        gl.glEnd()
        gl.glDrawBuffer(gl.GL_BACK)
        gl.glReadBuffer(gl.GL_BACK)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_EQUAL, 7, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glColor3f(0.9, 0.9, 0.1)
        gl.glRectf(-0.3, -1, 0.3, 1)
    _exact(check, scene)


# -- queries, errors, attributes, lists ---------------------------------------------------------
PNAMES = [
    "GL_ALPHA_TEST", "GL_ALPHA_TEST_FUNC", "GL_ALPHA_TEST_REF", "GL_SCISSOR_TEST",
    "GL_SCISSOR_BOX", "GL_STENCIL_TEST", "GL_STENCIL_BITS", "GL_STENCIL_CLEAR_VALUE",
    "GL_STENCIL_FUNC", "GL_STENCIL_REF", "GL_STENCIL_VALUE_MASK", "GL_STENCIL_WRITEMASK",
    "GL_STENCIL_FAIL", "GL_STENCIL_PASS_DEPTH_FAIL", "GL_STENCIL_PASS_DEPTH_PASS",
    "GL_STENCIL_BACK_FUNC", "GL_STENCIL_BACK_REF", "GL_STENCIL_BACK_VALUE_MASK",
    "GL_STENCIL_BACK_WRITEMASK", "GL_STENCIL_BACK_FAIL", "GL_STENCIL_BACK_PASS_DEPTH_FAIL",
    "GL_STENCIL_BACK_PASS_DEPTH_PASS", "GL_BLEND", "GL_BLEND_SRC", "GL_BLEND_DST",
    "GL_BLEND_SRC_RGB", "GL_BLEND_DST_RGB", "GL_BLEND_SRC_ALPHA", "GL_BLEND_DST_ALPHA",
    "GL_BLEND_EQUATION_RGB", "GL_BLEND_EQUATION_ALPHA", "GL_BLEND_COLOR", "GL_COLOR_LOGIC_OP",
    "GL_INDEX_LOGIC_OP", "GL_LOGIC_OP_MODE", "GL_DITHER", "GL_MULTISAMPLE",
    "GL_SAMPLE_ALPHA_TO_COVERAGE", "GL_SAMPLE_ALPHA_TO_ONE", "GL_SAMPLE_COVERAGE",
    "GL_SAMPLE_COVERAGE_VALUE", "GL_SAMPLE_COVERAGE_INVERT", "GL_DRAW_BUFFER",
    "GL_READ_BUFFER", "GL_DOUBLEBUFFER", "GL_COLOR_WRITEMASK",
]
GETTERS = ["glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev"]


def _snapshot(gl):
    return {(n, g): getattr(gl, g)(getattr(gl, n)) for n in PNAMES for g in GETTERS}


def _assert_same(expected, actual):
    assert expected.keys() == actual.keys()
    for key in expected:
        e, a = expected[key], actual[key]
        assert np.shape(e) == np.shape(a), (key, e, a)
        assert np.asarray(e).dtype == np.asarray(a).dtype, (key, e, a)
        np.testing.assert_array_equal(a, e, err_msg=str(key))


def _set_everything(gl):
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GEQUAL, 1.25)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(-3, 5, 7, 9)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glClearStencil(0x1FF)
    gl.glStencilFunc(gl.GL_GREATER, 300, 0xFFFFFFFF)
    gl.glStencilFuncSeparate(gl.GL_BACK, gl.GL_LEQUAL, -4, 0x1234)
    gl.glStencilOp(gl.GL_INCR_WRAP, gl.GL_DECR, gl.GL_INVERT)
    gl.glStencilOpSeparate(gl.GL_FRONT, gl.GL_ZERO, gl.GL_DECR_WRAP, gl.GL_REPLACE)
    gl.glStencilMask(0x7F)
    gl.glStencilMaskSeparate(gl.GL_BACK, 0xFFFFFFF0)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFuncSeparate(gl.GL_DST_COLOR, gl.GL_SRC_ALPHA_SATURATE, gl.GL_CONSTANT_ALPHA,
                           gl.GL_ONE_MINUS_SRC_COLOR)
    gl.glBlendEquationSeparate(gl.GL_MIN, gl.GL_FUNC_REVERSE_SUBTRACT)
    gl.glBlendColor(-0.5, 0.3, 1.7, 0.9)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    gl.glEnable(gl.GL_INDEX_LOGIC_OP)
    gl.glLogicOp(gl.GL_NAND)
    gl.glDisable(gl.GL_DITHER)
    gl.glDisable(gl.GL_MULTISAMPLE)
    gl.glEnable(gl.GL_SAMPLE_ALPHA_TO_COVERAGE)
    gl.glEnable(gl.GL_SAMPLE_ALPHA_TO_ONE)
    gl.glEnable(gl.GL_SAMPLE_COVERAGE)
    gl.glSampleCoverage(1.3, gl.GL_TRUE)
    gl.glDrawBuffer(gl.GL_FRONT)
    gl.glReadBuffer(gl.GL_BACK)


def test_defaults_and_set_values_read_back_as_on_mesa(backend):
    def fn(gl, glu):
        before = _snapshot(gl)
        _set_everything(gl)
        after = _snapshot(gl)
        gl.glSampleCoverage(-2, gl.GL_FALSE)
        gl.glAlphaFunc(gl.GL_LESS, 0.375)
        gl.glBlendEquation(gl.GL_MAX)
        gl.glDrawBuffer(gl.GL_NONE)
        gl.glReadBuffer(gl.GL_NONE)
        return before, after, _snapshot(gl)
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    for e, a in zip(expected, actual):
        _assert_same(e, a)


BAD_CALLS = [
    ("glAlphaFunc", ("GL_ZERO", 0.5)), ("glAlphaFunc", ("GL_KEEP", 0.5)),
    ("glScissor", (0, 0, -1, 4)), ("glScissor", (0, 0, 4, -1)),
    ("glStencilFunc", ("GL_KEEP", 0, 1)), ("glStencilFuncSeparate", ("GL_LEFT", "GL_LESS", 0, 1)),
    ("glStencilFuncSeparate", ("GL_FRONT", "GL_INVERT", 0, 1)),
    ("glStencilOp", ("GL_LESS", "GL_KEEP", "GL_KEEP")),
    ("glStencilOp", ("GL_KEEP", "GL_KEEP", "GL_ONE")),
    ("glStencilOpSeparate", ("GL_LEFT", "GL_KEEP", "GL_KEEP", "GL_KEEP")),
    ("glStencilOpSeparate", ("GL_FRONT", "GL_KEEP", "GL_NEVER", "GL_KEEP")),
    ("glStencilMaskSeparate", ("GL_FRONT_LEFT", 3)),
    ("glBlendFuncSeparate", ("GL_ONE", "GL_ONE", "GL_ONE", "GL_LESS")),
    ("glBlendFuncSeparate", ("GL_KEEP", "GL_ONE", "GL_ONE", "GL_ONE")),
    ("glBlendEquation", ("GL_ONE",)), ("glBlendEquation", ("GL_LOGIC_OP",)),
    ("glBlendEquationSeparate", ("GL_FUNC_ADD", "GL_ONE")),
    ("glLogicOp", ("GL_ONE",)), ("glLogicOp", ("GL_FUNC_ADD",)),
    ("glDrawBuffer", ("GL_FRONT_RIGHT",)), ("glDrawBuffer", ("GL_RIGHT",)),
    ("glDrawBuffer", ("GL_AUX0",)), ("glDrawBuffer", (0x8CE0,)),
    ("glDrawBuffer", ("GL_DEPTH",)), ("glDrawBuffer", ("GL_BACK_RIGHT",)),
    ("glReadBuffer", ("GL_RIGHT",)), ("glReadBuffer", ("GL_AUX1",)),
    ("glReadBuffer", ("GL_STENCIL",)), ("glReadBuffer", (0x8CE1,)),
]


def test_errors_are_mesas_and_change_nothing(backend):
    def fn(gl, glu):
        _set_everything(gl)
        out = []
        for name, args in BAD_CALLS:
            args = [getattr(gl, a) if isinstance(a, str) else a for a in args]
            try:
                getattr(gl, name)(*args)
                out.append((name, 0))
            except gl.GLError as e:
                out.append((name, int(e.err)))
        # inside glBegin/glEnd: GL_INVALID_OPERATION
        for name, args in (("glAlphaFunc", (gl.GL_LESS, 0.5)), ("glScissor", (0, 0, 2, 2)),
                           ("glStencilFunc", (gl.GL_LESS, 1, 1)), ("glLogicOp", (gl.GL_OR,)),
                           ("glBlendColor", (0, 0, 0, 0)), ("glDrawBuffer", (gl.GL_BACK,))):
            try:  # (PyOpenGL raises it at glEnd)
                gl.glBegin(gl.GL_POINTS)
                getattr(gl, name)(*args)
                gl.glEnd()
                code = 0
            except gl.GLError as e:
                code = int(e.err)
            out.append((name, code))
        return out, _snapshot(gl)
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    assert expected[0] == actual[0]
    assert all(code for _, code in expected[0])
    _assert_same(expected[1], actual[1])


@pytest.mark.parametrize("mask", ["GL_COLOR_BUFFER_BIT", "GL_STENCIL_BUFFER_BIT",
                                  "GL_SCISSOR_BIT", "GL_ENABLE_BIT", "GL_MULTISAMPLE_BIT",
                                  "GL_PIXEL_MODE_BIT", "GL_ALL_ATTRIB_BITS"])
def test_push_and_pop_attrib(backend, mask):
    def fn(gl, glu):
        gl.glPushAttrib(getattr(gl, mask))
        _set_everything(gl)
        gl.glPopAttrib()
        restored = _snapshot(gl)
        _set_everything(gl)
        gl.glPushAttrib(getattr(gl, mask))
        gl.glDisable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(gl.GL_NEVER, 0.1)
        gl.glStencilFunc(gl.GL_ALWAYS, 1, 2)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
        gl.glStencilMask(1)
        gl.glBlendFunc(gl.GL_ONE, gl.GL_ZERO)
        gl.glBlendEquation(gl.GL_FUNC_ADD)
        gl.glBlendColor(0, 0, 0, 0)
        gl.glScissor(1, 1, 1, 1)
        gl.glLogicOp(gl.GL_COPY)
        gl.glSampleCoverage(1, 0)
        gl.glDrawBuffer(gl.GL_BACK)
        gl.glReadBuffer(gl.GL_FRONT)
        gl.glPopAttrib()
        return restored, _snapshot(gl)
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    for e, a in zip(expected, actual):
        _assert_same(e, a)


def test_display_lists_compile_every_call(backend):
    def fn(gl, glu):
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        _set_everything(gl)
        gl.glEndList()
        before = _snapshot(gl)
        gl.glCallList(lst)
        return before, _snapshot(gl)
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    for e, a in zip(expected, actual):
        _assert_same(e, a)


def test_listed_fragment_state_draws_like_mesa(check):
    def scene(gl, glu):
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(5, 5, 40, 50)
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(gl.GL_GREATER, 0.4)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFuncSeparate(gl.GL_SRC_ALPHA, gl.GL_ONE, gl.GL_ZERO, gl.GL_ONE)
        gl.glBlendEquation(gl.GL_FUNC_SUBTRACT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_NOTEQUAL, 1, 1)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_INCR)
        _blend_background(gl)
        gl.glEndList()
        gl.glClearColor(0.8, 0.8, 0.8, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glCallList(lst)
        gl.glTranslatef(0.2, 0.3, 0)
        gl.glCallList(lst)  # (the second pass fails the stencil where the first drew)
    _exact(check, scene)


def test_glbitmap_is_alpha_tested(check):
    """Mesa's glBitmap fragments are alpha tested with the raster color's
    alpha (llvmpipe's test is depth-stencil-alpha state, for every draw).
    (Mesa's bitmap cache draws with the state at its flush; the alpha state
    here stays the same while bitmaps wait.)"""
    def scene(gl, glu):
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(gl.GL_GREATER, 0.5)
        gl.glColor4f(1, 1, 0, 0.2)
        gl.glRasterPos2f(-0.9, -0.2)
        gl.glBitmap(32, 8, 0, 0, 0, 0, bytes([0xAA, 0x55, 0xF0, 0x0F] * 8))  # fails
        gl.glColor4f(0, 1, 1, 128 / 255)
        gl.glRasterPos2f(-0.9, 0.3)
        gl.glBitmap(32, 8, 0, 0, 0, 0, bytes([0xFF, 0x55, 0xF0, 0x0F] * 8))  # passes
        gl.glColor4f(0.2, 0.5, 1.0, 0.2)
        gl.glRectf(-1, -1, 1, -0.5)  # fails
        gl.glColor4f(0.9, 0.5, 0.2, 0.9)
        gl.glRectf(-1, 0.8, 1, 1)  # passes
    _exact(check, scene)


@pytest.mark.parametrize("func", ["GL_NEVER", "GL_ALWAYS"])
def test_pixel_paths_under_an_alpha_test_with_no_reference(check, func):
    """glBitmap, glDrawPixels and glCopyPixels under GL_NEVER / GL_ALWAYS
    (fuzz seeds 20044, 20080): their programs test no reference value, so
    it has no uniform to set (a KeyError before); what draws matches Mesa."""
    def scene(gl, glu):
        gl.glColor4f(0.9, 0.5, 0.2, 0.9)
        gl.glRectf(-1, -1, 0, 0)  # (something for glCopyPixels to copy)
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(getattr(gl, func), 0.5)
        gl.glColor4f(0.2, 1, 1, 0.7)
        gl.glRasterPos2f(0.1, 0.1)
        gl.glBitmap(32, 8, 0, 0, 0, 0, bytes([0xAA, 0x55, 0xF0, 0x0F] * 8))
        gl.glRasterPos2f(0.1, -0.6)
        gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(64)))
        gl.glRasterPos2f(-0.9, 0.3)
        gl.glCopyPixels(8, 8, 12, 12, gl.GL_COLOR)
        gl.glDisable(gl.GL_ALPHA_TEST)
        gl.glColor3f(0.3, 0.3, 0.9)
        gl.glRectf(0.5, 0.5, 0.9, 0.9)  # (the frame is never blank)
    _exact(check, scene)


GLUT_QUERY = '''
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *
glutInit(sys.argv)
for mode in (GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH, GLUT_DOUBLE | GLUT_RGB | GLUT_STENCIL):
    glutInitDisplayMode(mode)
    glutInitWindowSize(32, 32)
    win = glutCreateWindow(b"q")
    print([int(glGetIntegerv(p)) for p in (GL_DRAW_BUFFER, GL_READ_BUFFER, GL_DOUBLEBUFFER,
                                           GL_STENCIL_BITS)])
    glStencilFunc(GL_LESS, 7, 1)
    print(int(glGetIntegerv(GL_STENCIL_REF)))
    glDrawBuffer(GL_BACK_LEFT)
    print(glGetError())
    glutDestroyWindow(win)
'''


def test_glut_windows_buffers_as_freeglut_on_mesa(xdisplay, tmp_path):
    """GLUT_SINGLE draws and reads GL_FRONT, GLUT_DOUBLE GL_BACK; stencil
    bits only with GLUT_STENCIL: the same script through fixedfunc run and
    through PyOpenGL + freeglut on Mesa's GLX."""
    import os
    import subprocess
    import sys
    script = tmp_path / "q.py"
    script.write_text(GLUT_QUERY)
    env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
    ref = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                         env=dict(env, PYOPENGL_PLATFORM="glx", DISPLAY=xdisplay), timeout=60)
    ours = subprocess.run([sys.executable, "-m", "fixedfunc", "run", "--headless", str(script)],
                          capture_output=True, text=True, env=dict(env, DISPLAY=""), timeout=60)
    assert ref.returncode == 0, ref.stderr
    assert ours.returncode == 0, ours.stderr
    assert "1029" in ref.stdout and "1028" in ref.stdout
    assert ours.stdout == ref.stdout


@pytest.mark.parametrize("func", ["GL_LESS", "GL_EQUAL", "GL_GEQUAL"])
def test_alpha_test_on_a_glsl_program(check, func):
    """llvmpipe tests the color output of a glUseProgram program too."""
    def scene(gl, glu):
        vs = gl.glCreateShader(gl.GL_VERTEX_SHADER)
        gl.glShaderSource(vs, "void main() { gl_FrontColor = gl_Color; "
                              "gl_Position = ftransform(); }")
        gl.glCompileShader(vs)
        fs = gl.glCreateShader(gl.GL_FRAGMENT_SHADER)
        gl.glShaderSource(fs, "void main() { gl_FragColor = vec4(gl_Color.rgb, "
                              "gl_Color.a * 0.5 + 0.25); }")
        gl.glCompileShader(fs)
        prog = gl.glCreateProgram()
        gl.glAttachShader(prog, vs)
        gl.glAttachShader(prog, fs)
        gl.glLinkProgram(prog)
        gl.glUseProgram(prog)
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(getattr(gl, func), 0.5)
        gl.glBegin(gl.GL_QUADS)
        for i in range(16):
            gl.glColor4ub(40 + 12 * i, 200, 255 - 10 * i, 120 + i)
            x0 = -1 + i / 8
            for x, y in ((x0, -1), (x0 + 1 / 8, -1), (x0 + 1 / 8, 1), (x0, 1)):
                gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glUseProgram(0)
        gl.glDisable(gl.GL_ALPHA_TEST)
        gl.glColor3f(1, 0, 0)
        gl.glRectf(-1, -1, -0.9, -0.9)
    _exact(check, scene)


FRONT_PROGRAM = '''
import os
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *
frames = []


def display():
    glClearColor(0.2, 0.2, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1, 0, 0)
    glRectf(-1, -1, 0, 0)             # the back buffer
    glDrawBuffer(GL_FRONT)
    glColor3f(0, 1, 0)
    glRectf(-0.5, -0.5, 1, 1)         # the front buffer only
    glDrawBuffer(GL_BACK)
    glReadBuffer(GL_BACK)
    pixels = glReadPixels(0, 0, 32, 32, GL_RGB, GL_UNSIGNED_BYTE)
    print(sum(bytearray(pixels)), bytes(pixels)[3 * (24 * 32 + 24):][:3].hex())
    glReadBuffer(GL_FRONT)  # (the previous frame, then the green rectangle)
    pixels = glReadPixels(0, 0, 32, 32, GL_RGB, GL_UNSIGNED_BYTE)
    print(sum(bytearray(pixels)), bytes(pixels)[3 * (4 * 32 + 4):][:3].hex())
    glutSwapBuffers()
    frames.append(1)
    if len(frames) == 2:
        sys.stdout.flush()
        os._exit(0)  # (PyOpenGL's callbacks swallow SystemExit)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(32, 32)
glutCreateWindow(b"front")
glutDisplayFunc(display)
glutMainLoop()
'''


def test_drawing_to_the_front_buffer_of_a_double_buffered_window(xdisplay, tmp_path):
    """glDrawBuffer(GL_FRONT) in a GLUT_DOUBLE window draws into the front
    buffer: the back buffer (what GL_BACK reads, what is swapped) lacks it,
    and glReadBuffer(GL_FRONT) reads it, a swap leaving it as it was (Mesa's
    GLX under Xvfb), as on freeglut + Mesa (the same script both ways)."""
    import os
    import subprocess
    import sys
    script = tmp_path / "front.py"
    script.write_text(FRONT_PROGRAM)
    env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
    ref = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                         env=dict(env, PYOPENGL_PLATFORM="glx", DISPLAY=xdisplay), timeout=60)
    ours = subprocess.run([sys.executable, "-m", "fixedfunc", "run", "--headless", "--frames",
                           "2", str(script)],
                          capture_output=True, text=True, env=dict(env, DISPLAY=""), timeout=60)
    assert ref.stdout.count("\n") == 4, ref.stderr
    assert ours.stdout == ref.stdout, ours.stderr
    assert "333333" in ref.stdout  # (the back buffer's clear color where only the front drew)


@pytest.mark.parametrize("front", ["GL_CCW", "GL_CW"])
def test_pixel_rectangles_and_bitmaps_face_front(backend, front):
    """glDrawPixels (color and depth) and glBitmap fragments take the front
    stencil state whatever glFrontFace says, as in Mesa (fixedfunc's
    rectangles were back-facing under GL_CCW, its bitmaps under GL_CW:
    fuzz seed 88).  Each writes its own reference through GL_REPLACE."""
    def run(gl, glu):
        gl.glFrontFace(getattr(gl, front))
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        draws = [lambda: gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                         np.zeros(64, np.uint8)),
                 lambda: gl.glDrawPixels(4, 4, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT,
                                         np.zeros(16, np.float32)),
                 lambda: gl.glBitmap(8, 4, 0, 0, 0, 0, np.full(4, 255, np.uint8))]
        for k, draw in enumerate(draws):
            gl.glStencilFuncSeparate(gl.GL_FRONT, gl.GL_ALWAYS, 10 + k, 255)
            gl.glStencilFuncSeparate(gl.GL_BACK, gl.GL_ALWAYS, 20 + k, 255)
            gl.glWindowPos2i(2 + 10 * k, 2)
            draw()
            gl.glFlush()  # (Mesa's bitmap cache: drawn before the state changes)
        data = gl.glReadPixels(0, 0, 32, 8, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)
        return np.frombuffer(data, np.uint8).reshape(8, 32)[3, [3, 13, 23]].tolist()
    expected = testing.run_mesa(run, 32, 8)
    assert expected == [10, 11, 12]
    assert testing.run_fixedfunc(run, backend, 32, 8) == expected
