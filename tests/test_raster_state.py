"""Depth, blending, masks, viewport and clearing against Mesa."""
import pytest


def _overlap(gl, z_front=-0.5, alpha=0.6):
    """Two overlapping coloured quads at different depths, drawn far first."""
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(0.9, 0.2, 0.1, 1.0)
    for x, y in ((-0.8, -0.8), (0.4, -0.8), (0.4, 0.4), (-0.8, 0.4)):
        gl.glVertex3f(x, y, 0.5)
    gl.glColor4f(0.1, 0.3, 0.9, alpha)
    for x, y in ((-0.4, -0.4), (0.8, -0.4), (0.8, 0.8), (-0.4, 0.8)):
        gl.glVertex3f(x, y, z_front)
    gl.glEnd()


@pytest.mark.parametrize("func", ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER",
                                  "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS"])
def test_depth_func(check, func):
    def scene(gl, glu):
        gl.glEnable(gl.GL_DEPTH_TEST)
        _overlap(gl)                        # fills depth with LESS
        gl.glDepthFunc(getattr(gl, func))
        gl.glBegin(gl.GL_TRIANGLES)         # then a triangle at mid depth
        gl.glColor3f(0.2, 0.9, 0.3)
        gl.glVertex3f(-1.0, -1.0, 0.0)
        gl.glVertex3f(1.0, -1.0, 0.0)
        gl.glVertex3f(0.0, 1.0, 0.0)
        gl.glEnd()
    check(scene)


def test_depth_mask_and_range(check):
    def scene(gl, glu):
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthRange(0.2, 0.7)
        gl.glDepthMask(gl.GL_FALSE)
        _overlap(gl)            # not written to depth: the next quad shows
        gl.glDepthMask(gl.GL_TRUE)
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(0.9, 0.9, 0.2)
        for x, y in ((-0.2, -0.2), (0.2, -0.2), (0.2, 0.2), (-0.2, 0.2)):
            gl.glVertex3f(x, y, 0.9)
        gl.glEnd()
    check(scene)


def test_depth_values_read_back(backend):
    import numpy as np
    from fixedfunc import testing

    def fn(gl, glu):
        gl.glClearDepth(0.75)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthRange(0.1, 0.9)
        _overlap(gl)
        return gl.glReadPixels(0, 0, 16, 16, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    expected = testing.run_mesa(fn)
    actual = testing.run_fixedfunc(fn, backend)
    assert len(np.unique(expected)) >= 3  # cleared, back quad, front quad
    np.testing.assert_allclose(actual, expected, atol=1e-6)


BLENDS = [("GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"), ("GL_ONE", "GL_ONE"),
          ("GL_DST_COLOR", "GL_ZERO"), ("GL_ONE_MINUS_DST_COLOR", "GL_SRC_COLOR"),
          ("GL_SRC_ALPHA_SATURATE", "GL_ONE"), ("GL_ZERO", "GL_ONE_MINUS_SRC_ALPHA"),
          ("GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA")]


@pytest.mark.parametrize("src,dst", BLENDS)
def test_blend_func(check, src, dst):
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.2, 0.3, 0.5)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(getattr(gl, src), getattr(gl, dst))
        _overlap(gl, alpha=0.35)
    check(scene)


@pytest.mark.parametrize("mask", [(1, 0, 1, 1), (0, 1, 0, 1), (1, 1, 1, 0)])
def test_color_mask(check, mask):
    def scene(gl, glu):
        gl.glClearColor(0.3, 0.3, 0.3, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColorMask(*mask)
        _overlap(gl, alpha=0.2)
        gl.glClearColor(0.8, 0.1, 0.6, 0.4)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)  # the clear honours the mask too
        gl.glColorMask(1, 1, 1, 1)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0, 0)
        gl.glEnd()
    check(scene)


def test_viewports_and_clears(check):
    def scene(gl, glu):
        gl.glClearColor(0.2, 0.1, 0.4, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        for x, y, w, h in [(0, 0, 32, 32), (32, 0, 32, 16), (8, 36, 20, 28), (40, 30, 60, 60)]:
            gl.glViewport(x, y, w, h)
            gl.glRotatef(15, 0, 0, 1)
            _overlap(gl)
    check(scene)


def test_clear_color_and_depth(check):
    def scene(gl, glu):
        gl.glClearColor(0.7, 0.25, 0.1, 0.6)
        gl.glClearDepth(0.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        _overlap(gl)          # nothing passes LESS against depth 0 ...
        gl.glDepthFunc(gl.GL_GREATER)
        gl.glBegin(gl.GL_TRIANGLES)  # ... but this does
        gl.glColor3f(0.1, 0.9, 0.9)
        gl.glVertex3f(-0.9, -0.9, 0.3)
        gl.glVertex3f(0.9, -0.9, 0.3)
        gl.glVertex3f(0.0, 0.9, 0.3)
        gl.glEnd()
    check(scene)


def test_out_of_range_colors_are_clamped_before_interpolation(check):
    def scene(gl, glu):
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(3.0, -1.0, 0.5)
        gl.glVertex2f(-1, -1)
        gl.glColor3f(-2.0, 2.0, 0.5)
        gl.glVertex2f(1, -1)
        gl.glColor3f(0.5, 0.5, 4.0)
        gl.glVertex2f(0, 1)
        gl.glEnd()
    check(scene)


def test_color_types_render(check):
    def scene(gl, glu):
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3ub(255, 128, 0)
        gl.glVertex2f(-1, -1)
        gl.glColor4b(127, -128, 60, 127)
        gl.glVertex2f(1, -1)
        gl.glColor3us(0, 40000, 65535)
        gl.glVertex2f(1, 1)
        gl.glColor4dv((0.2, 0.9, 0.4, 1.0))
        gl.glVertex2f(-1, 1)
        gl.glEnd()
    check(scene)


def test_state_changes_between_pairs_keep_order(check):
    """A batch is drawn before any state it depends on changes."""
    def scene(gl, glu):
        gl.glEnable(gl.GL_DEPTH_TEST)
        _overlap(gl)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glPointSize(6)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3f(1, 1, 0)
        gl.glVertex3f(0.0, 0.0, 0.9)
        gl.glEnd()
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glBegin(gl.GL_LINES)
        gl.glColor3f(0, 1, 1)
        gl.glVertex3f(-1, 0.5, -0.9)
        gl.glColor3f(1, 0, 1)
        gl.glVertex3f(1, -0.5, 0.9)
        gl.glEnd()
    check(scene)


@pytest.mark.parametrize("samples", [4])
def test_multisampling(backend, samples):
    from fixedfunc import testing

    def scene(gl, glu):
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0.5, 0.2)
        gl.glVertex2f(-0.9, -0.7)
        gl.glVertex2f(0.8, -0.9)
        gl.glVertex2f(-0.1, 0.9)
        gl.glEnd()
    expected, actual = testing.check_scene(scene, 64, 64, backend, name=f"msaa-{backend}",
                                           samples=samples)
    # Antialiased: edge pixels take in-between values.
    levels = {tuple(p) for p in actual.reshape(-1, 4)[:, :3]}
    assert len(levels) > 3
