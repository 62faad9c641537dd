"""glGet*, glIsEnabled and friends against Mesa: values, dtypes and shapes."""
import warnings

import numpy as np
import pytest

from fixedfunc import testing
from fixedfunc.capabilities import HELD_CAPS, RENDERED_CAPS

PNAMES = [
    "GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_TEXTURE_MATRIX",
    "GL_MODELVIEW_STACK_DEPTH", "GL_PROJECTION_STACK_DEPTH", "GL_TEXTURE_STACK_DEPTH",
    "GL_MAX_MODELVIEW_STACK_DEPTH", "GL_MAX_PROJECTION_STACK_DEPTH", "GL_MAX_TEXTURE_STACK_DEPTH",
    "GL_MATRIX_MODE", "GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS",
    "GL_SHADE_MODEL", "GL_VIEWPORT", "GL_MAX_VIEWPORT_DIMS", "GL_DEPTH_RANGE",
    "GL_COLOR_CLEAR_VALUE", "GL_DEPTH_CLEAR_VALUE", "GL_DEPTH_FUNC", "GL_DEPTH_WRITEMASK",
    "GL_COLOR_WRITEMASK", "GL_BLEND_SRC", "GL_BLEND_DST", "GL_BLEND_SRC_RGB", "GL_BLEND_DST_RGB",
    "GL_BLEND_SRC_ALPHA", "GL_BLEND_DST_ALPHA", "GL_CULL_FACE_MODE", "GL_FRONT_FACE",
    "GL_POINT_SIZE", "GL_LINE_WIDTH", "GL_POLYGON_MODE", "GL_MAX_LIGHTS",
    "GL_ALIASED_POINT_SIZE_RANGE", "GL_ALIASED_LINE_WIDTH_RANGE",
    "GL_DEPTH_TEST", "GL_BLEND", "GL_CULL_FACE", "GL_DITHER",
]
GETTERS = ["glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev"]


def _snapshot(gl, glu=None, pnames=PNAMES):
    out = {}
    for name in pnames:
        for getter in GETTERS:
            out[(name, getter)] = getattr(gl, getter)(getattr(gl, name))
    return out


def assert_same_values(expected, actual, exact_ints=True):
    """Values, dtypes and shapes equal, to the bit: fixedfunc stores and
    forms what Mesa does in GLfloat as Mesa does (matrices, light positions
    and directions), so no query needs a tolerance."""
    assert expected.keys() == actual.keys()
    for key in expected:
        e, a = expected[key], actual[key]
        assert np.shape(e) == np.shape(a), (key, e, a)
        assert np.asarray(e).dtype == np.asarray(a).dtype, (key, np.asarray(e).dtype, np.asarray(a).dtype)
        np.testing.assert_array_equal(a, e, err_msg=str(key))


def _both(fn, backend):
    expected = testing.run_mesa(fn)
    actual = testing.run_fixedfunc(fn, backend)
    return expected, actual


def test_defaults(backend):
    assert_same_values(*_both(_snapshot, backend))


def _set_everything(gl, glu):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-1, 1.5, -0.75, 1, 1.5, 20)
    gl.glPushMatrix()
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glScalef(2, 3, 4)
    gl.glPushMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(1, 2, 3)
    gl.glRotatef(33, 1, 2, 3)
    gl.glPushMatrix()
    gl.glPushMatrix()
    gl.glColor4f(2.0, -1.0, 0.5, 0.1)  # out of range: stored unclamped
    gl.glNormal3f(0.3, -4.0, 0.25)
    gl.glTexCoord3f(0.5, 0.25, -2)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glViewport(3, 4, 50, 60)
    gl.glDepthRange(0.3, 1.5)  # clamped to [0, 1]
    gl.glClearColor(0.5, 0.25, 1.0, 0.1)
    gl.glClearDepth(0.3)
    gl.glDepthFunc(gl.GL_GEQUAL)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glColorMask(1, 0, 1, 0)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glCullFace(gl.GL_FRONT_AND_BACK)
    gl.glFrontFace(gl.GL_CW)
    gl.glPointSize(2.5)
    gl.glLineWidth(3.75)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glDisable(gl.GL_DITHER)


def test_values_after_setting_state(backend):
    def fn(gl, glu):
        _set_everything(gl, glu)
        return _snapshot(gl)
    assert_same_values(*_both(fn, backend))


@pytest.mark.parametrize("color", [(0.0, 1.0, 0.5, 1.0), (1e-3, 0.999, 0.25, 0.75),
                                   (3.0, -2.0, -0.5, 0.0), (0.1, 0.2, 0.3, 0.4)])
def test_normalized_integer_conversion(backend, color):
    def fn(gl, glu):
        gl.glColor4f(*color)
        gl.glClearColor(*color)
        return _snapshot(gl, pnames=["GL_CURRENT_COLOR", "GL_COLOR_CLEAR_VALUE"])
    assert_same_values(*_both(fn, backend))


def test_color_and_normal_type_conversions(backend):
    calls = [("glColor3b", (-128, 0, 127)), ("glColor4b", (-5, 5, 100, -100)),
             ("glColor3ub", (255, 128, 1)), ("glColor4ub", (0, 64, 200, 17)),
             ("glColor3s", (-32768, 1000, 32767)), ("glColor4us", (65535, 0, 1234, 40000)),
             ("glColor3i", (-2 ** 31, 0, 2 ** 31 - 1)), ("glColor3ui", (2 ** 32 - 1, 5, 2 ** 31)),
             ("glColor3d", (0.25, 0.5, 0.75)), ("glColor4fv", ([0.1, 0.2, 0.3, 0.4],)),
             ("glColor3ubv", ((9, 99, 199),)), ("glColor4sv", ((1, -1, 30000, -30000),)),
             ("glNormal3b", (-128, 0, 127)), ("glNormal3s", (-32768, 12, 32767)),
             ("glNormal3i", (7, -7, 2 ** 30)), ("glNormal3dv", ((0.5, -0.5, 2.0),))]

    def fn(gl, glu):
        out = {}
        for name, args in calls:
            getattr(gl, name)(*args)
            out[(name, "color")] = gl.glGetFloatv(gl.GL_CURRENT_COLOR)
            out[(name, "normal")] = gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
        return out
    assert_same_values(*_both(fn, backend))


def test_texcoord_forms(backend):
    calls = [("glTexCoord1f", (0.5,)), ("glTexCoord2d", (1, 2)), ("glTexCoord3i", (1, 2, 3)),
             ("glTexCoord4s", (1, 2, 3, 4)), ("glTexCoord2fv", ([0.25, 0.75],)),
             ("glTexCoord4dv", ((1.5, 2.5, 3.5, 4.5),))]

    def fn(gl, glu):
        out = {}
        for name, args in calls:
            getattr(gl, name)(*args)
            out[name] = gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)
        return out
    assert_same_values(*_both(fn, backend))


def test_current_values_set_inside_begin_end_persist(backend):
    def fn(gl, glu):
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(0.25, 0.5, 0.75)
        gl.glVertex2f(0, 0)
        gl.glNormal3f(1, 0, 0)
        gl.glVertex2f(1, 0)
        gl.glColor3f(0.75, 0.5, 0.25)
        gl.glVertex2f(1, 1)
        gl.glEnd()
        return _snapshot(gl, pnames=["GL_CURRENT_COLOR", "GL_CURRENT_NORMAL"])
    assert_same_values(*_both(fn, backend))


CAPS = sorted(RENDERED_CAPS) + HELD_CAPS


def test_every_capability_enable_disable(backend):
    def fn(gl, glu):
        out = {}
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for name in CAPS:
                cap = getattr(gl, name)
                out[(name, "default")] = gl.glIsEnabled(cap)
                gl.glEnable(cap)
                out[(name, "enabled")] = gl.glIsEnabled(cap)
                out[(name, "getv")] = gl.glGetBooleanv(cap)
                gl.glDisable(cap)
                out[(name, "disabled")] = gl.glIsEnabled(cap)
        return out
    expected, actual = _both(fn, backend)
    assert {k: int(v) for k, v in expected.items()} == {k: int(v) for k, v in actual.items()}


@pytest.mark.skipif(not HELD_CAPS, reason="every capability is rendered")
def test_held_capability_warns_once(backend):
    import fixedfunc
    from fixedfunc import gl
    name = HELD_CAPS[0]
    cap = getattr(gl, name)
    with fixedfunc.headless(8, 8, backend=backend) as ctx:
        with pytest.warns(fixedfunc.NotEmulatedWarning, match=name):
            gl.glEnable(cap)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            gl.glEnable(cap)  # no second warning
            gl.glEnable(gl.GL_FOG)  # (rendered: fog.py)
            gl.glEnable(gl.GL_AUTO_NORMAL)  # (rendered: evaluators.py)
        assert gl.glIsEnabled(cap) == 1
    ctx.release()


def test_get_fills_output_array(backend):
    def fn(gl, glu):
        gl.glTranslatef(1, 2, 3)
        out = np.zeros((4, 4), np.float32)
        ret = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX, out)
        return {"out": out, "ret": np.asarray(ret)}
    actual = testing.run_fixedfunc(fn, backend)
    np.testing.assert_array_equal(actual["out"], actual["ret"])
    assert actual["out"][3, 0] == 1 and actual["out"][3, 2] == 3


def test_read_pixels_forms(backend):
    def fn(gl, glu):
        gl.glClearColor(0.2, 0.4, 0.6, 0.8)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0.5, 0.25)
        gl.glVertex3f(-1, -1, 0.5)
        gl.glVertex3f(1, -1, 0.5)
        gl.glVertex3f(-1, 1, -0.5)
        gl.glEnd()
        out = {}
        for fmt in ("GL_RGBA", "GL_RGB", "GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA"):
            for typ in ("GL_UNSIGNED_BYTE", "GL_FLOAT"):
                out[(fmt, typ)] = gl.glReadPixels(1, 2, 7, 5, getattr(gl, fmt), getattr(gl, typ))
        out["depth"] = gl.glReadPixels(0, 0, 6, 4, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
        return out
    expected, actual = _both(fn, backend)
    assert expected.keys() == actual.keys()
    for key in expected:
        e, a = expected[key], actual[key]
        assert type(e) is type(a), key
        if isinstance(e, bytes):
            assert e == a, key
        else:
            assert e.shape == a.shape and e.dtype == a.dtype, (key, e.shape, a.shape)
            np.testing.assert_allclose(a, e, atol=1e-6, err_msg=str(key))
