"""Bad input gets the error Mesa gives, and changes nothing."""
import ctypes

import numpy as np
import pytest

import fixedfunc
from fixedfunc import testing

from test_queries import _snapshot, assert_same_values

BAD = 0x1234  # no GL enum has this value

# Each case is (setup steps, bad steps), a step being (function, args); the
# error is the first one any bad step raises.  PyOpenGL does not check errors
# between glBegin and glEnd, so an error made there surfaces at glEnd, on Mesa
# and on fixedfunc alike (test_semantics.py pins which call raises).  Functions named "raw:..." are called on Mesa through PyOpenGL's raw
# entry points, because PyOpenGL's wrappers refuse those arguments themselves.
CASES = {
    # 10-13 are GL 3.2's adjacency modes, which Mesa's 4.5 compatibility
    # profile accepts; fixedfunc emulates 2.1 and rejects them (see README).
    "begin_bad_mode": ([], [("glBegin", (15,)), ("glEnd", ())]),
    "begin_inside_begin": ([], [("glBegin", ("GL_POINTS",)), ("glBegin", ("GL_LINES",)), ("glEnd", ())]),
    "end_without_begin": ([], [("glEnd", ())]),
    "matrix_mode_bad": ([], [("glMatrixMode", ("GL_LIGHT0",))]),
    "pop_modelview_underflow": ([], [("glPopMatrix", ())]),
    "pop_projection_underflow": ([("glMatrixMode", ("GL_PROJECTION",))], [("glPopMatrix", ())]),
    "pop_texture_underflow": ([("glMatrixMode", ("GL_TEXTURE",))], [("glPopMatrix", ())]),
    "frustum_near_zero": ([], [("glFrustum", (-1, 1, -1, 1, 0, 10))]),
    "frustum_far_negative": ([], [("glFrustum", (-1, 1, -1, 1, 1, -10))]),
    "frustum_left_eq_right": ([], [("glFrustum", (1, 1, -1, 1, 1, 10))]),
    "frustum_bottom_eq_top": ([], [("glFrustum", (-1, 1, 2, 2, 1, 10))]),
    "frustum_near_eq_far": ([], [("glFrustum", (-1, 1, -1, 1, 3, 3))]),
    "ortho_left_eq_right": ([], [("glOrtho", (1, 1, -1, 1, -1, 1))]),
    "ortho_bottom_eq_top": ([], [("glOrtho", (-1, 1, 0, 0, -1, 1))]),
    "ortho_near_eq_far": ([], [("glOrtho", (-1, 1, -1, 1, 2, 2))]),
    "enable_bad": ([], [("glEnable", (BAD,))]),
    "disable_bad": ([], [("glDisable", (BAD,))]),
    "enable_primitive_enum": ([], [("glEnable", ("GL_TRIANGLES",))]),
    "is_enabled_bad": ([], [("glIsEnabled", (BAD,))]),
    "viewport_negative_width": ([], [("glViewport", (0, 0, -1, 10))]),
    "viewport_negative_height": ([], [("glViewport", (0, 0, 10, -5))]),
    "depth_func_bad": ([], [("glDepthFunc", ("GL_LINES",))]),
    "blend_src_bad": ([], [("glBlendFunc", (BAD, "GL_ONE"))]),
    "blend_dst_bad": ([], [("glBlendFunc", ("GL_ONE", BAD))]),
    "cull_face_bad": ([], [("glCullFace", ("GL_CW",))]),
    "front_face_bad": ([], [("glFrontFace", ("GL_FRONT",))]),
    "shade_model_bad": ([], [("glShadeModel", ("GL_FILL",))]),
    "polygon_mode_bad_face": ([], [("glPolygonMode", ("GL_LEFT", "GL_LINE"))]),
    "polygon_mode_bad_mode": ([], [("glPolygonMode", ("GL_FRONT_AND_BACK", "GL_FLAT"))]),
    "point_size_zero": ([], [("glPointSize", (0.0,))]),
    "point_size_negative": ([], [("glPointSize", (-2.0,))]),
    "line_width_zero": ([], [("glLineWidth", (0.0,))]),
    "clear_bad_bits": ([], [("glClear", (0x4000 | 0x0001,))]),
    "get_float_bad": ([], [("raw:glGetFloatv", (BAD,))]),
    "get_integer_bad": ([], [("raw:glGetIntegerv", (BAD,))]),
    "get_boolean_bad": ([], [("raw:glGetBooleanv", (BAD,))]),
    "get_double_bad": ([], [("raw:glGetDoublev", (BAD,))]),
    "read_pixels_bad_format": ([], [("raw:glReadPixels", (0, 0, 2, 2, BAD, "GL_UNSIGNED_BYTE"))]),
    "read_pixels_bad_type": ([], [("raw:glReadPixels", (0, 0, 2, 2, "GL_RGBA", BAD))]),
    "read_pixels_bad_format_and_type": ([], [("raw:glReadPixels", (0, 0, 2, 2, BAD, BAD))]),
    "read_pixels_bitmap_rgba": ([], [("raw:glReadPixels", (0, 0, 2, 2, "GL_RGBA", "GL_BITMAP"))]),
    "read_pixels_color_index": ([], [("raw:glReadPixels", (0, 0, 2, 2, "GL_COLOR_INDEX", "GL_UNSIGNED_BYTE"))]),
    "read_pixels_negative_size": ([], [("raw:glReadPixels", (0, 0, -2, 2, "GL_RGBA", "GL_UNSIGNED_BYTE"))]),
}
# Calls that are not allowed between glBegin and glEnd.
INSIDE = {
    "enable": ("glEnable", ("GL_DEPTH_TEST",)),
    "disable": ("glDisable", ("GL_DITHER",)),
    "matrix_mode": ("glMatrixMode", ("GL_PROJECTION",)),
    "load_identity": ("glLoadIdentity", ()),
    "translate": ("glTranslatef", (1, 0, 0)),
    "rotate": ("glRotatef", (10, 0, 0, 1)),
    "scale": ("glScalef", (2, 2, 2)),
    "load_matrix": ("glLoadMatrixf", (list(range(16)),)),
    "mult_matrix": ("glMultMatrixd", (list(range(16)),)),
    "push_matrix": ("glPushMatrix", ()),
    "pop_matrix": ("glPopMatrix", ()),
    "frustum": ("glFrustum", (-1, 1, -1, 1, 1, 2)),
    "ortho": ("glOrtho", (-1, 1, -1, 1, 1, 2)),
    "viewport": ("glViewport", (0, 0, 5, 5)),
    "clear": ("glClear", (0x4000,)),
    "clear_color": ("glClearColor", (1, 0, 0, 1)),
    "depth_func": ("glDepthFunc", ("GL_ALWAYS",)),
    "depth_mask": ("glDepthMask", (0,)),
    "blend_func": ("glBlendFunc", ("GL_ONE", "GL_ONE")),
    "cull_face": ("glCullFace", ("GL_FRONT",)),
    "front_face": ("glFrontFace", ("GL_CW",)),
    "point_size": ("glPointSize", (3.0,)),
    "line_width": ("glLineWidth", (3.0,)),
    "polygon_mode": ("glPolygonMode", ("GL_FRONT_AND_BACK", "GL_LINE")),
    "color_mask": ("glColorMask", (0, 0, 0, 0)),
    "shade_model": ("glShadeModel", ("GL_FLAT",)),
    "get_float": ("glGetFloatv", ("GL_CURRENT_COLOR",)),
    "is_enabled": ("glIsEnabled", ("GL_DEPTH_TEST",)),
    "finish": ("glFinish", ()),
    "flush": ("glFlush", ()),
    "depth_range": ("glDepthRange", (0.2, 0.8)),
}
for _name, _step in INSIDE.items():
    CASES["inside_begin_" + _name] = ([], [("glBegin", ("GL_TRIANGLES",)), _step, ("glEnd", ())])


def _args(gl, args):
    return tuple(getattr(gl, a) if isinstance(a, str) else a for a in args)


def _errors():
    from OpenGL.error import GLError as PyGLError
    return (PyGLError, fixedfunc.GLError)


def _call(gl, func, args):
    """One step; returns the GL error it raised, or None."""
    raw = func.startswith("raw:")
    func = func[4:] if raw else func
    args = _args(gl, args)
    try:
        if raw and gl.__name__.startswith("OpenGL"):
            import ctypes
            from OpenGL import raw as pyraw
            fn = getattr(pyraw.GL.VERSION.GL_1_0, func)
            if func == "glReadPixels":
                fn(*args, (ctypes.c_ubyte * 64)())
            else:
                fn(args[0], (ctypes.c_double * 16)())
            code = gl.glGetError()
            return code or None
        if raw and func == "glReadPixels":
            # The C call: PyOpenGL's wrapper (fixedfunc's glReadPixels) refuses
            # an unknown format or type in Python before GL sees it.
            from fixedfunc import context
            context.current().state.pixel.read_pixels(*[int(a) for a in args])
            return gl.glGetError() or None
        getattr(gl, func)(*args)
    except _errors() as exc:
        return int(exc.err)
    return None


def _run_case(case):
    setup, bad = case

    def fn(gl, glu):
        for func, args in setup:
            assert _call(gl, func, args) is None
        before = _snapshot(gl)
        first = None
        for func, args in bad:
            code = _call(gl, func, args)
            first = code if first is None else first
        return {"error": first, "after": gl.glGetError(), "before": before, "state": _snapshot(gl)}
    return fn


@pytest.mark.parametrize("name", sorted(CASES))
def test_error_code_matches_mesa(backend, name):
    fn = _run_case(CASES[name])
    expected = testing.run_mesa(fn)
    actual = testing.run_fixedfunc(fn, backend)
    assert expected["error"] is not None, "the case is not an error on Mesa"
    assert actual["error"] == expected["error"]
    assert actual["after"] == expected["after"] == 0
    # The erroneous call changed nothing...
    assert_same_values(actual["before"], actual["state"])
    # ...and the state is Mesa's.
    assert_same_values(expected["state"], actual["state"])


@pytest.mark.parametrize("name", ["pop_modelview_underflow", "frustum_near_zero", "enable_bad",
                                  "inside_begin_translate", "get_float_bad",
                                  "pop_projection_underflow", "begin_inside_begin"])
def test_error_recorded_for_glGetError_when_checking_is_off(backend, name):
    expected = testing.run_mesa(_run_case(CASES[name]))["error"]

    def fn(gl, glu):
        setup, bad = CASES[name]
        for func, args in setup:
            _call(gl, func, args)
        before = _snapshot(gl)
        fixedfunc.ERROR_CHECKING = False
        try:
            for func, args in bad:
                getattr(gl, func.replace("raw:", ""))(*_args(gl, args))
            first = gl.glGetError()
            second = gl.glGetError()
        finally:
            fixedfunc.ERROR_CHECKING = True
        return first, second, before, _snapshot(gl)

    first, second, before, after = testing.run_fixedfunc(fn, backend)
    assert first == expected and second == 0
    assert_same_values(before, after)


def test_first_error_sticks_until_read(backend):
    """Mesa keeps the first error; later ones are dropped until glGetError."""
    def unchecked(gl, glu):
        fixedfunc.ERROR_CHECKING = False
        try:
            gl.glPopMatrix()
            gl.glEnable(BAD)
            gl.glPointSize(-1)
            return gl.glGetError(), gl.glGetError()
        finally:
            fixedfunc.ERROR_CHECKING = True

    assert testing.run_fixedfunc(unchecked, backend) == (0x0504, 0)


def test_glerror_is_shaped_like_pyopengl(backend):
    def fn(gl, glu):
        try:
            gl.glFrustum(-1, 1, -1, 1, 0, 10)
        except _errors() as exc:
            return exc
    mesa_exc = testing.run_mesa(fn)
    exc = testing.run_fixedfunc(fn, backend)
    assert isinstance(exc, fixedfunc.GLError)
    assert exc.err == mesa_exc.err == 0x0501
    assert repr(exc.err) == "GL_INVALID_VALUE"
    assert exc.baseOperation.__name__ == "glFrustum"
    assert exc.pyArgs == (-1, 1, -1, 1, 0, 10)
    assert exc.description == b"invalid value"
    assert "glFrustum" in str(exc)


def test_no_current_context():
    from fixedfunc import gl
    for call in (lambda: gl.glVertex3f(0, 0, 0), lambda: gl.glColor3f(1, 0, 0),
                 lambda: gl.glEnable(gl.GL_DEPTH_TEST), lambda: gl.glGetFloatv(gl.GL_CURRENT_COLOR),
                 lambda: gl.glNormal3f(0, 0, 1)):
        with pytest.raises(fixedfunc.NoCurrentContextError, match="fixedfunc.headless"):
            call()


def test_bad_python_values_raise_clear_errors(backend):
    from fixedfunc import gl
    with fixedfunc.headless(8, 8, backend=backend) as ctx:
        with pytest.raises(ValueError, match="16 numbers"):
            gl.glLoadMatrixf([1, 2, 3])
        # Not numbers: ctypes refuses them at the call, as for PyOpenGL.
        with pytest.raises(ctypes.ArgumentError, match="argument 1"):
            gl.glTranslatef("a", 0, 0)
        with pytest.raises(ctypes.ArgumentError, match="argument 2"):
            gl.glScalef(1, "b", 1)
        np.testing.assert_array_equal(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), np.eye(4))
        gl.glBegin(gl.GL_TRIANGLES)
        with pytest.raises(ctypes.ArgumentError):
            gl.glVertex3f("x", 0, 0)
        gl.glVertex3f(1, 0, 0)
        gl.glVertex3f(0, 1, 0)
        gl.glEnd()
        gl.glFinish()
        # The refused vertex stored nothing (two vertices: no triangle) and
        # drawing goes on.
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3f(0, 0, 0)
        gl.glEnd()
        gl.glFinish()
        assert (ctx.read_array() == 255).all(axis=-1).sum() == 1
    ctx.release()
