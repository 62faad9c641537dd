"""PyOpenGL's surface beyond the C functions: type names, polymorphic aliases,
helpers, argument forms, and the remaining GL 1.x state calls, each against
PyOpenGL + Mesa's compatibility profile."""
import ctypes
import importlib
import types

import numpy as np
import pytest

from fixedfunc import gl, testing
from fixedfunc.queries import LIMITS
from test_queries import assert_same_values

# What OpenGL.GL exports beyond GL_ constants and gl functions, left out on
# purpose: PyOpenGL's modules and internals, and types of GL 3.2+ features.
NOT_EXPORTED = {
    "ARB", "KHR", "VERSION", "OpenGL", "arrays", "constant", "constants", "contextdata",
    "converters", "error", "exceptional", "extensions", "images", "imaging", "platform",
    "pointers", "vboimplementation", "wrapper", "ARRAY_TYPE_TO_CONSTANT", "ArrayDatatype",
    "Constant", "GLenumArray", "GLintArray", "buffer_offset", "GLUError", "GLUTError",
    "GLUTerror", "GLUerror", "GLDEBUGPROC", "GLDEBUGPROCAMD", "GLDEBUGPROCARB",
    "GLDEBUGPROCKHR", "GLVULKANPROCNV", "GLsync", "GLeglClientBufferEXT", "GLeglImageOES",
}
# The polymorphic names OpenGL.GL defines over the C functions.
ALIASES = ["glVertex", "glColor", "glNormal", "glTexCoord", "glRotate", "glTranslate",
           "glScale", "glLight", "glMaterial", "glGetBoolean", "glGetDouble", "glGetFloat",
           "glGetInteger"]
# Later issues: these may still be missing (the test prints them).
LATER = ("glTex", "glGetTex", "glBindTexture", "glGenTextures", "glDeleteTextures",
         "glIsTexture", "glAreTexturesResident", "glPrioritizeTextures", "glCopyTex",
         "glCompressedTex", "glGetCompressedTex", "glActiveTexture", "glClientActiveTexture",
         "glMultiTexCoord", "glFog", "glAlphaFunc", "glStencil", "glLogicOp", "glScissor",
         "glBlend", "glClipPlane", "glGetClipPlane", "glLineStipple", "glPolygonStipple",
         "glGetPolygonStipple", "glPolygonOffset", "glMap", "glGetMap", "glEval", "glMapGrid",
         "glPixel", "glGetPixel", "glDrawPixels", "glCopyPixels", "glBitmap", "glRasterPos",
         "glWindowPos", "glAccum", "glClearAccum", "glDrawBuffer", "glReadBuffer",
         "glSampleCoverage", "glFogCoord",
         "glSecondaryColor", "glPointParameter", "glEdgeFlagPointer", "glIndexPointer",
         "glIndexPointerb", "glSecondaryColorPointer", "glFogCoordPointer",
         "glDrawRangeElements", "glMultiDrawElements", "glGetPointerv", "glColorTable",
         "glIndex", "glGetString")


def _pygl():
    import OpenGL.GL as pygl
    return pygl


def _core_names():
    """The GL 1.0-2.1 function names PyOpenGL's raw modules declare."""
    names = set()
    for v in ("1_0", "1_1", "1_2", "1_3", "1_4", "1_5", "2_0"):
        mod = importlib.import_module("OpenGL.raw.GL.VERSION.GL_" + v)
        names |= {n for n in dir(mod) if n.startswith("gl")}
    return names


# -- names -------------------------------------------------------------------------
def test_type_names_are_pyopengls_objects():
    pygl = _pygl()
    types = [n for n in dir(pygl) if n.startswith("GL") and not n.startswith("GL_")
             and (n.endswith(("_2", "_3", "_4")) or getattr(pygl, n) is None
                  or isinstance(getattr(pygl, n), type) and issubclass(
                      getattr(pygl, n), (ctypes._SimpleCData, ctypes.Array)))]
    assert {"GLfloat", "GLfloat_3", "GLdouble_4", "GLubyte_3", "GLsizei", "GLvoid"} <= set(types)
    missing = [n for n in types if n not in NOT_EXPORTED and not hasattr(gl, n)]
    assert missing == []
    for name in types:
        if name not in NOT_EXPORTED:
            assert getattr(gl, name) is getattr(pygl, name), name
    assert ctypes.sizeof(gl.GLfloat_4) == 16 and ctypes.sizeof(gl.GLdouble_3) == 24


def test_helpers_are_pyopengls():
    pygl = _pygl()
    # Submodules are PyOpenGL's own (and appear as other tests import them).
    extras = [n for n in dir(pygl) if not n.startswith(("gl", "GL_", "_"))
              and not isinstance(getattr(pygl, n), types.ModuleType)]
    missing = [n for n in extras if n not in NOT_EXPORTED and not hasattr(gl, n)]
    assert missing == []
    for value in (b"abc", "abc", "h\u00e9", 12, None):
        assert gl.as_8_bit(value) == pygl.as_8_bit(value)
    for value in (3, [4, 5], np.array([6]), ctypes.c_int(7), 8.9):
        assert gl.as_int(value) == pygl.as_int(value)
    assert gl.sizeof(gl.GLdouble) == 8 and gl.GLerror is gl.GLError
    ns = {}
    exec("from fixedfunc.gl import *", ns)
    assert ns["GLfloat_3"] is gl.GLfloat_3 and ns["GLError"] is gl.GLError
    assert ns["sizeof"] is ctypes.sizeof and "GLvoid" in ns


def test_aliases_are_pyopengls():
    pygl = _pygl()
    for name in ALIASES:
        assert hasattr(gl, name), name
    # The same identities: glLight is glLightfv in both, glColor is its own.
    for name in ALIASES:
        for target in ("glNormal3d", "glTexCoord2d", "glRotated", "glTranslated", "glScaled",
                       "glLightfv", "glGetBooleanv", "glGetDoublev", "glGetFloatv",
                       "glGetIntegerv"):
            assert (getattr(gl, name) is getattr(gl, target)) == \
                (getattr(pygl, name) is getattr(pygl, target)), (name, target)


def test_dir_against_pyopengl():
    """dir(OpenGL.GL) restricted to GL 1.0-2.1: what fixedfunc.gl still lacks.

    Functions of later issues are only printed; type names, aliases and the
    calls of this issue must be there."""
    pygl = _pygl()
    core = _core_names() & set(dir(pygl))
    missing = sorted(n for n in core if not hasattr(gl, n))
    later = [n for n in missing if n.startswith(LATER)]
    print(f"\nfixedfunc.gl lacks {len(missing)} of PyOpenGL's {len(core)} GL 1.0-2.1 "
          f"functions; {len(missing) - len(later)} outside texturing, fragment ops, "
          f"evaluators, pixels, selection and GL 1.5/2.0 objects:")
    print(" ".join(n for n in missing if n not in later))
    print("later issues:", " ".join(later))
    required = ["glHint", "glClearStencil", "glClearIndex", "glIndexMask"] + \
        [f"glRect{t}{v}" for t in "sifd" for v in ("", "v")] + \
        [f"glIndex{t}{v}" for t in ("s", "i", "f", "d", "ub") for v in ("", "v")]
    assert [n for n in required if not hasattr(gl, n)] == []
    assert all(hasattr(pygl, n) for n in required)


# -- argument forms ------------------------------------------------------------------
def _outcome(fn):
    """What a call did: its result, or the kind of exception it raised."""
    try:
        return fn()
    except Exception as e:  # noqa: BLE001 the exception type is the observation
        code = getattr(e, "err", None)
        return ("raised", "GLError" if code is not None else type(e).__name__,
                None if code is None else int(code))


def _arg_forms(gl):
    f3 = gl.GLfloat_3(0.25, 0.5, 0.75)
    f4 = gl.GLfloat_4(0.25, 0.5, 0.75, 0.5)
    return {
        "list3": [0.25, 0.5, 0.75], "tuple3": (1, 0, 1), "np3": np.array([0.25, 0.5, 0.75]),
        "np3f": np.array([0.25, 0.5, 0.75], np.float32), "npint3": np.array([1, 0, 1]),
        "np1x3": np.array([[0.25, 0.5, 0.75]]), "ctypes3": f3, "list4": [0.25, 0.5, 0.75, 0.5],
        "np4": np.array([0.25, 0.5, 0.75, 0.5]), "ctypes4": f4, "list2": [0.25, 0.5],
        "np2": np.array([0.25, 0.5]), "list5": [0.1, 0.2, 0.3, 0.4, 0.5],
    }


VECTOR_CALLS = ["glColor3fv", "glColor4fv", "glColor3dv", "glColor4dv", "glColor", "glNormal3fv",
                "glNormal3dv", "glTexCoord2fv", "glTexCoord3dv", "glTexCoord4fv", "glVertex"]


def test_vector_calls_take_every_form_pyopengl_takes(backend):
    """Each vector call with lists, tuples, numpy arrays (any shape) and
    ctypes arrays: the current values, or the exception, as PyOpenGL + Mesa."""
    def fn(gl, glu):
        out = {}
        for label, arg in _arg_forms(gl).items():
            for name in VECTOR_CALLS:
                if label.startswith("ctypes") and name[-2:] == "dv":
                    # PyOpenGL refuses a GLfloat array where it wants
                    # doubles (the byte counts differ); fixedfunc reads its
                    # values.  Accepting more is the one difference here.
                    continue
                # alpha 1 first, so Mesa's sticky alpha after glColor3 (see
                # test_deviations) cannot show in the readback
                gl.glColor4f(0, 0, 0, 1)
                gl.glNormal3f(0, 0, 1)
                gl.glTexCoord4f(0, 0, 0, 1)
                if name == "glVertex":
                    gl.glBegin(gl.GL_POINTS)
                    out[(label, name)] = _outcome(lambda: getattr(gl, name)(arg))
                    gl.glEnd()
                    continue
                out[(label, name)] = _outcome(lambda: getattr(gl, name)(arg))
                out[(label, name, "color")] = gl.glGetFloatv(gl.GL_CURRENT_COLOR)
                out[(label, name, "normal")] = gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
                out[(label, name, "texcoord")] = gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    _same_outcomes(expected, actual)


def _same_outcomes(expected, actual):
    assert expected.keys() == actual.keys()
    values_e = {k: v for k, v in expected.items() if not isinstance(v, tuple) and v is not None}
    values_a = {k: actual[k] for k in values_e}
    wrong = [(key, expected[key], actual[key]) for key in expected
             if (isinstance(expected[key], tuple) or expected[key] is None)
             and actual[key] != expected[key]]
    assert wrong == []
    assert_same_values(values_e, values_a)


def test_polymorphic_aliases(backend):
    def fn(gl, glu):
        out = {}
        calls = [
            ("color3", lambda: gl.glColor(0.25, 0.5, 1)),
            ("color4", lambda: gl.glColor(0.25, 0.5, 1, 0.5)),
            ("color np scalars", lambda: gl.glColor(np.float32(0.25), np.float64(0.5), np.int32(1))),
            ("color list2", lambda: gl.glColor([0.25, 0.5])),
            ("color 5", lambda: gl.glColor(1, 2, 3, 4, 5)),
            ("color 2", lambda: gl.glColor(1, 2)),
            ("normal", lambda: gl.glNormal(0.5, -1, 2)),
            ("texcoord", lambda: gl.glTexCoord(0.5, 0.75)),
            ("rotate", lambda: gl.glRotate(30, 1, 2, 3)),
            ("translate", lambda: gl.glTranslate(1, -2, 3)),
            ("scale", lambda: gl.glScale(2, 3, 0.5)),
            ("light vec", lambda: gl.glLight(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.5, 0.25, 1, 0.5))),
            ("light scalar", lambda: gl.glLight(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 45)),
            ("light bad", lambda: gl.glLight(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 100)),
            ("material vec", lambda: gl.glMaterial(gl.GL_FRONT, gl.GL_DIFFUSE, [0.5, 0.25, 1, 0.5])),
            ("material np", lambda: gl.glMaterial(gl.GL_BACK, gl.GL_SPECULAR, np.ones((2, 2)) / 4)),
            ("material scalar", lambda: gl.glMaterial(gl.GL_FRONT, gl.GL_SHININESS, 20)),
            ("material bad", lambda: gl.glMaterial(gl.GL_FRONT, gl.GL_SHININESS, 200)),
            ("material none", lambda: gl.glMaterial(gl.GL_FRONT, gl.GL_SHININESS, None)),
        ]
        for label, call in calls:
            out[label] = _outcome(call)
            out[label, "color"] = gl.glGetFloat(gl.GL_CURRENT_COLOR)
        out["normal value"] = gl.glGetDouble(gl.GL_CURRENT_NORMAL)
        out["texcoord value"] = gl.glGetFloat(gl.GL_CURRENT_TEXTURE_COORDS)
        out["matrix"] = gl.glGetFloat(gl.GL_MODELVIEW_MATRIX)
        out["GL_MODELVIEW_MATRIX", "i"] = gl.glGetInteger(gl.GL_MODELVIEW_MATRIX)
        out["light"] = gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE)
        out["cutoff"] = gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF)
        out["front"] = gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)
        out["back"] = gl.glGetMaterialfv(gl.GL_BACK, gl.GL_SPECULAR)
        out["shininess"] = gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS)
        out["boolean"] = gl.glGetBoolean(gl.GL_DEPTH_WRITEMASK)
        out["viewport"] = gl.glGetInteger(gl.GL_VIEWPORT)
        gl.glBegin(gl.GL_POINTS)
        for label, arg in (("vertex 1", (1,)), ("vertex 5", [1, 2, 3, 4, 5]), ("vertex x", 3.0)):
            out[label] = _outcome(lambda: gl.glVertex(arg))
        gl.glEnd()
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    _same_outcomes(expected, actual)


def test_aliases_draw_like_pyopengl(check):
    def scene(gl, glu):
        gl.glRotate(20, 0, 0, 1)
        gl.glScale(0.8, 0.8, 1)
        gl.glTranslate(0.1, 0, 0)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor(1, 0, 0)
        gl.glVertex(-0.9, -0.9)
        gl.glColor([0, 1, 0, 1])
        gl.glVertex(np.array([0.9, -0.9, 0.0]))
        gl.glColor(gl.GLfloat_3(0, 0, 1))
        gl.glVertex((0.0, 0.9, 0.0, 1.0))
        gl.glEnd()
    check(scene)


# -- short light and material vectors ---------------------------------------------------
def test_short_vectors_set_the_values_they_give(backend):
    """glLightfv(GL_DIFFUSE, GLfloat_3(...)) and friends, as legacy programs
    write them: PyOpenGL passes the short array as it is and Mesa reads a
    fourth value from the memory after it (undefined: zero after a fresh
    list conversion, anything after a caller's float32 array), so only the
    given values are compared; fixedfunc stores zero for the rest."""
    def fn(gl, glu):
        out = {}

        def given(arg, value):
            n = np.size(np.asarray(arg))
            return value[:n] if np.ndim(value) and np.size(value) > n else value

        for label, arg in _arg_forms(gl).items():
            if label in ("list5", "list4", "np4", "ctypes4"):
                continue
            for pname in (gl.GL_DIFFUSE, gl.GL_POSITION, gl.GL_SPOT_DIRECTION, gl.GL_AMBIENT):
                out[label, "light", int(pname)] = _outcome(
                    lambda: gl.glLightfv(gl.GL_LIGHT2, pname, arg))
                out[label, "light value", int(pname)] = given(
                    arg, gl.glGetLightfv(gl.GL_LIGHT2, pname))
            out[label, "material"] = _outcome(
                lambda: gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, arg))
            out[label, "material value"] = given(
                arg, gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_EMISSION))
            out[label, "model"] = _outcome(
                lambda: gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, arg))
            out[label, "model value"] = given(arg, gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT))
        for label, arg in (("ints", [100, 2 ** 30, 2 ** 31 - 1]), ("int", 7)):
            out[label, "lightiv"] = _outcome(lambda: gl.glLightiv(gl.GL_LIGHT3, gl.GL_SPECULAR, arg))
            out[label, "lightiv value"] = given(arg, gl.glGetLightfv(gl.GL_LIGHT3, gl.GL_SPECULAR))
        out["scalar"] = _outcome(lambda: gl.glLightfv(gl.GL_LIGHT2, gl.GL_SPOT_EXPONENT, 3.0))
        out["scalar value"] = gl.glGetLightfv(gl.GL_LIGHT2, gl.GL_SPOT_EXPONENT)
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    _same_outcomes(expected, actual)


def test_short_vectors_pad_with_zero(backend):
    def fn(gl, glu):
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, gl.GLfloat_3(1, 0.5, 0.25))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, np.array([0.5, 0.5]))
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, 0.75)
        return (gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE),
                gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR),
                gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT))
    light, specular, ambient = testing.run_fixedfunc(fn, backend)
    np.testing.assert_array_equal(light, [1, 0.5, 0.25, 0])
    np.testing.assert_array_equal(specular, [0.5, 0.5, 0, 0])
    np.testing.assert_array_equal(ambient, [0.75, 0, 0, 0])


def test_three_value_vectors_light_like_mesa(check):
    """The colors whose alpha the lit result does not use, given as three
    values in every form: the scene renders as on Mesa."""
    def scene(gl, glu):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, gl.GLfloat_3(0.9, 0.8, 0.7))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, [1, 1, 1])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, gl.GLfloat_4(0.5, 0.5, 1, 0))
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, np.array([0.3, 0.1, 0.1]))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.5, 0.5, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1.0, 0.5, 0.0, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, np.array([0.5, 0.5, 0.5], np.float32))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10)
        gl.glNormal3f(0, 0, 1)
        gl.glRectf(-0.9, -0.9, 0.0, 0.9)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, [0.0, 0.3, 0.0])
        gl.glNormal3fv(np.array([[0.3, 0.3, 0.9]]))
        gl.glRectf(0.1, -0.9, 0.9, 0.9)
    check(scene)


# -- glHint, glClearStencil, glIndex ---------------------------------------------------------
HINTS = ["GL_PERSPECTIVE_CORRECTION_HINT", "GL_POINT_SMOOTH_HINT", "GL_LINE_SMOOTH_HINT",
         "GL_POLYGON_SMOOTH_HINT", "GL_FOG_HINT", "GL_GENERATE_MIPMAP_HINT",
         "GL_TEXTURE_COMPRESSION_HINT", "GL_FRAGMENT_SHADER_DERIVATIVE_HINT"]
HELD_PNAMES = HINTS + ["GL_STENCIL_CLEAR_VALUE", "GL_CURRENT_INDEX", "GL_INDEX_CLEAR_VALUE",
                       "GL_INDEX_WRITEMASK"]
GETTERS = ["glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev"]


def _held(gl):
    return {(n, g): getattr(gl, g)(getattr(gl, n)) for n in HELD_PNAMES for g in GETTERS}


def test_hints_and_held_state(backend):
    def fn(gl, glu):
        out = {"defaults": _held(gl)}
        calls = [("glHint", (gl.GL_PERSPECTIVE_CORRECTION_HINT, gl.GL_NICEST)),
                 ("glHint", (gl.GL_FOG_HINT, gl.GL_FASTEST)),
                 ("glHint", (gl.GL_GENERATE_MIPMAP_HINT, gl.GL_NICEST)),
                 ("glHint", (gl.GL_LINE_SMOOTH_HINT, gl.GL_LINE_SMOOTH)),  # bad mode
                 ("glHint", (gl.GL_LINE_SMOOTH, gl.GL_NICEST)),  # bad target
                 ("glHint", (0x80EA, gl.GL_NICEST)),  # GL_PHONG_WIN: no hint target
                 # (GL_PHONG_HINT_WIN is one on fixedfunc only: test_phong.py)
                 ("glClearStencil", (300,)), ("glClearStencil", (-1,)),
                 ("glIndexf", (2.5,)), ("glIndexi", (-7,)), ("glIndexubv", ([200],)),
                 ("glIndexdv", ((3.25,),)), ("glClearIndex", (4.75,)), ("glIndexMask", (0x0F,))]
        for i, (name, args) in enumerate(calls):
            out[i, name] = _outcome(lambda: getattr(gl, name)(*args))
            out[i, "state"] = _held(gl)
        gl.glBegin(gl.GL_POINTS)
        gl.glIndexs(9)  # allowed between glBegin and glEnd
        gl.glEnd()
        gl.glBegin(gl.GL_POINTS)
        gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST)  # not allowed there: raised by glEnd
        out["end"] = _outcome(gl.glEnd)
        out["after begin"] = _held(gl)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glHint(gl.GL_POINT_SMOOTH_HINT, gl.GL_NICEST)
        gl.glClearStencil(5)
        gl.glIndexf(11)
        gl.glEndList()
        out["compiled"] = _held(gl)
        gl.glCallList(lst)
        out["called"] = _held(gl)
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    flat_e, flat_a = {}, {}
    for key in expected:
        if isinstance(expected[key], dict):
            flat_e.update({(key,) + k: v for k, v in expected[key].items()})
            flat_a.update({(key,) + k: v for k, v in actual[key].items()})
        else:
            assert actual[key] == expected[key], key
    assert_same_values(flat_e, flat_a)


# -- glRect ------------------------------------------------------------------------------------
def test_rects_draw_like_mesa(check):
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0, 64, 0, 64, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glColor3f(1, 0.5, 0)
        gl.glRectf(2.5, 3.5, 20.25, 30)
        gl.glColor3f(0, 1, 0.5)
        gl.glRecti(40, 60, 22, 34)  # corners in either order
        gl.glColor3f(0.5, 0, 1)
        gl.glRectdv((4, 40), np.array([18.0, 60.0]))
        gl.glColor3f(1, 1, 1)
        gl.glRectsv([44, 4], (60, 30))
        gl.glColor3f(0.25, 0.25, 1)
        gl.glRectfv(gl.GLfloat_2(24, 2), gl.GLfloat_2(38, 12))
        gl.glPushMatrix()
        gl.glTranslatef(50, 48, 0)
        gl.glRotatef(30, 0, 0, 1)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glColor3f(1, 1, 0)
        gl.glRectf(-8, -8, 8, 8)
        gl.glPopMatrix()
    check(scene)


def test_rect_in_lists_and_errors(backend):
    def fn(gl, glu):
        out = {}
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glRectf(0, 0, 1, 1)  # not allowed between glBegin and glEnd
        out["inside"] = _outcome(gl.glEnd)
        out["wrong length"] = _outcome(lambda: gl.glRectfv([0, 0, 1], [1, 1]))
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glColor3f(0.25, 0.5, 0.75)
        gl.glRectf(-0.5, -0.5, 0.5, 0.5)
        gl.glEndList()
        gl.glCallList(lst)
        out["color"] = gl.glGetFloatv(gl.GL_CURRENT_COLOR)
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    assert expected["inside"] == actual["inside"] == ("raised", "GLError", 0x0502)
    assert expected["wrong length"] == actual["wrong length"]
    np.testing.assert_array_equal(expected["color"], actual["color"])


def test_rect_in_a_list_draws_like_mesa(check):
    def scene(gl, glu):
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glColor3f(0.25, 0.5, 0.75)
        gl.glRectf(-0.5, -0.5, 0.5, 0.25)
        gl.glRecti(0, 0, 1, 1)
        gl.glEndList()
        gl.glCallList(lst)
        gl.glTranslatef(-0.4, -0.4, 0)
        gl.glCallList(lst)
    check(scene)


# -- implementation limits --------------------------------------------------------------------
# (the accumulation buffer's bits: the EGL pbuffer has none, fixedfunc's is
# OSMesa's, compared in test_accum.py)
LIMIT_PNAMES = sorted(n for n in LIMITS if not n.startswith("GL_ACCUM_")) + [
    "GL_MAX_LIGHTS", "GL_MAX_MODELVIEW_STACK_DEPTH", "GL_MAX_PROJECTION_STACK_DEPTH",
    "GL_MAX_TEXTURE_STACK_DEPTH", "GL_MAX_LIST_NESTING", "GL_MAX_VIEWPORT_DIMS",
    "GL_MAX_ATTRIB_STACK_DEPTH", "GL_MAX_CLIENT_ATTRIB_STACK_DEPTH", "GL_SAMPLE_BUFFERS",
    "GL_SAMPLES", "GL_ALIASED_POINT_SIZE_RANGE", "GL_ALIASED_LINE_WIDTH_RANGE",
    "GL_SMOOTH_POINT_SIZE_RANGE", "GL_SMOOTH_LINE_WIDTH_RANGE", "GL_SMOOTH_POINT_SIZE_GRANULARITY",
    "GL_SMOOTH_LINE_WIDTH_GRANULARITY", "GL_POINT_SIZE_RANGE", "GL_LINE_WIDTH_RANGE"]


def test_implementation_limits_are_mesas(backend):
    def fn(gl, glu):
        return {(n, g): getattr(gl, g)(getattr(gl, n)) for n in LIMIT_PNAMES for g in GETTERS}
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    assert_same_values(expected, actual)


# -- scalar arguments: what ctypes takes for PyOpenGL -------------------------------------------
class _Float:
    def __float__(self):
        return 0.5


class _Index:
    def __index__(self):
        return 1


def _scalar_kinds():
    from decimal import Decimal
    from fractions import Fraction
    return {
        "int": 1, "float": 0.5, "bool": True, "c_float": ctypes.c_float(0.5),
        "c_double": ctypes.c_double(0.5), "c_int": ctypes.c_int(1), "c_uint": ctypes.c_uint(1),
        "c_ubyte": ctypes.c_ubyte(1), "c_short": ctypes.c_short(1), "np_f32": np.float32(0.5),
        "np_f64": np.float64(0.5), "np_i32": np.int32(1), "np_bool": np.bool_(True),
        "str": "1", "bytes": b"1", "None": None, "__float__": _Float(), "__index__": _Index(),
        "Decimal": Decimal("0.5"), "Fraction": Fraction(1, 2), "np0d": np.array(0.5),
        "np1": np.array([0.5]), "list1": [0.5], "complex": 1j, "wrap": 2 ** 32 + 3,
        "negative": -1, "big": 300, "huge": 2 ** 2000, "inf": float("inf"),
    }


# (call, arguments with the probed value as v), each probed with every kind.
# Mesa's validation of NaN differs from fixedfunc's in places (glPointSize,
# glLightf...: comparisons that NaN passes), so NaN is left out here.
SCALAR_CALLS = {
    "glVertex3f": lambda gl, v: (v, 0.25, 0.0), "glVertex3d": lambda gl, v: (0.0, v, 0.0),
    "glVertex2i": lambda gl, v: (v, 0), "glVertex4s": lambda gl, v: (0, 0, v, 1),
    "glColor3f": lambda gl, v: (v, 0.25, 0.5), "glColor4d": lambda gl, v: (0.5, v, 0.5, 1.0),
    "glColor3ub": lambda gl, v: (v, 0, 128), "glColor4b": lambda gl, v: (v, 0, 0, 127),
    "glColor3us": lambda gl, v: (v, 0, 0), "glColor4i": lambda gl, v: (v, 0, 0, 1),
    "glColor3ui": lambda gl, v: (0, v, 0),
    "glNormal3f": lambda gl, v: (v, 0.0, 1.0), "glNormal3s": lambda gl, v: (v, 0, 1),
    "glNormal3b": lambda gl, v: (0, v, 1), "glNormal3i": lambda gl, v: (0, 0, v),
    "glTexCoord2f": lambda gl, v: (v, 0.5), "glTexCoord1i": lambda gl, v: (v,),
    "glEdgeFlag": lambda gl, v: (v,),
    "glVertex": lambda gl, v: (v, 0.0, 0.0), "glColor": lambda gl, v: (v, 0.0, 0.0),
    "glTranslatef": lambda gl, v: (v, 0.0, 0.0), "glTranslated": lambda gl, v: (0.0, v, 0.0),
    "glRotatef": lambda gl, v: (v, 0.0, 0.0, 1.0), "glScaled": lambda gl, v: (v, 1.0, 1.0),
    "glRotate": lambda gl, v: (v, 1.0, 0.0, 0.0),
    "glLightf": lambda gl, v: (gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, v),
    "glLighti": lambda gl, v: (gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, v),
    "glMaterialf": lambda gl, v: (gl.GL_FRONT, gl.GL_SHININESS, v),
    "glMaterial": lambda gl, v: (gl.GL_FRONT, gl.GL_SHININESS, v),
    "glLightfv": lambda gl, v: (gl.GL_LIGHT0, gl.GL_DIFFUSE, [v, 0.0, 0.0, 1.0]),
    "glLightModeli": lambda gl, v: (gl.GL_LIGHT_MODEL_TWO_SIDE, v),
    "glClearColor": lambda gl, v: (v, 0.0, 0.0, 0.0), "glPointSize": lambda gl, v: (v,),
    "glViewport": lambda gl, v: (v, 0, 16, 16), "glEnable": lambda gl, v: (v,),
    "glHint": lambda gl, v: (gl.GL_FOG_HINT, v), "glClearStencil": lambda gl, v: (v,),
    "glDepthRange": lambda gl, v: (v, 1.0), "glOrtho": lambda gl, v: (v, 1.0, 0.0, 1.0, -1.0, 1.0),
    "glRectf": lambda gl, v: (v, 0.0, 1.0, 1.0), "glRecti": lambda gl, v: (v, 0, 1, 1),
    "glIndexi": lambda gl, v: (v,), "glIndexf": lambda gl, v: (v,),
    "glDepthMask": lambda gl, v: (v,), "glColorMask": lambda gl, v: (1, v, 1, 1),
    "glLoadMatrixf": lambda gl, v: ([v] + [0.0] * 4 + [1.0] + [0.0] * 4 + [1.0] + [0.0] * 4 + [1.0],),
    "glVertex3fv": lambda gl, v: ([v, 0.0, 0.0],), "glColor3ubv": lambda gl, v: ([v, 0, 0],),
    "glNormal3sv": lambda gl, v: ((v, 0, 0),), "glTexCoord2iv": lambda gl, v: ([v, 0],),
    "glRasterPos2f": lambda gl, v: (v, 0.0), "glWindowPos2i": lambda gl, v: (v, 0),
    "glPixelStorei": lambda gl, v: (gl.GL_UNPACK_ALIGNMENT, v),
}
SCALAR_STATE = ["GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS",
                "GL_MODELVIEW_MATRIX", "GL_COLOR_CLEAR_VALUE", "GL_POINT_SIZE", "GL_VIEWPORT",
                "GL_FOG_HINT", "GL_STENCIL_CLEAR_VALUE", "GL_DEPTH_RANGE", "GL_CURRENT_INDEX",
                "GL_DEPTH_WRITEMASK", "GL_COLOR_WRITEMASK", "GL_LIGHT_MODEL_TWO_SIDE",
                "GL_UNPACK_ALIGNMENT", "GL_CURRENT_RASTER_POSITION", "GL_EDGE_FLAG"]
# Values the conversion passes on as Mesa gets them but whose handling past
# it differs (state.py, not the argument conversion tested here).
KNOWN = {("glPointSize", "inf"): "set_point_size rounds the size to an int: OverflowError"}


def test_scalar_arguments_as_pyopengl(backend):
    """Every kind of scalar PyOpenGL programs pass, to calls of every C type:
    the same values reach GL (read back with glGet), and what ctypes refuses
    is refused at the call with the same exception type (ArgumentError for a
    scalar, TypeError for a list element), storing nothing."""
    def fn(gl, glu):
        out = {}
        for name, make in SCALAR_CALLS.items():
            for label, v in _scalar_kinds().items():
                if (name, label) in KNOWN:
                    continue
                gl.glMatrixMode(gl.GL_MODELVIEW)
                gl.glLoadIdentity()
                args = make(gl, v)
                vertex = name.startswith(("glVertex", "glRect")) or name == "glEdgeFlag"
                if vertex and name != "glRectf" and name != "glRecti":
                    gl.glBegin(gl.GL_POINTS)
                out[name, label] = _outcome(lambda: getattr(gl, name)(*args))
                if vertex and name != "glRectf" and name != "glRecti":
                    out[name, label, "end"] = _outcome(gl.glEnd)
                if name in ("glVertex3f", "glVertex3d", "glVertex2i", "glVertex4s",
                            "glVertex", "glVertex3fv", "glEdgeFlag"):
                    continue  # (the vertex is drawn below: see the frames test)
                for pname in SCALAR_STATE:
                    out[name, label, pname] = gl.glGetFloatv(getattr(gl, pname))
                gl.glGetError()
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    _same_outcomes(expected, actual)


def test_enum_constants_reach_the_state_as_plain_ints(monkeypatch):
    """A checked wrapper's GLenum fast path (GL constants, an int subclass)
    hands the state what its struct path does for the same values: plain
    ints.  No GLenum is out of GLenum's range (its constructor refuses one,
    so the fast path tests none), and a plain int out of it is refused."""
    import fixedfunc
    from fixedfunc import state as state_module
    from fixedfunc.constants import GLenum
    seen = []
    real = state_module.State.material_color

    def material_color(self, face, pname, params):
        seen.append((type(face), face, type(pname), pname))
        return real(self, face, pname, params)
    monkeypatch.setattr(state_module.State, "material_color", material_color)
    with fixedfunc.headless(8, 8) as ctx:
        color = (0.25, 0.5, 0.75, 1.0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, color)  # (both GLenum: the fast path)
        gl.glMaterialfv(int(gl.GL_FRONT), gl.GL_DIFFUSE, color)  # (mixed: the struct's)
        gl.glMaterialfv(np.uint32(gl.GL_FRONT), np.int64(gl.GL_DIFFUSE), color)
        assert seen == [(int, int(gl.GL_FRONT), int, int(gl.GL_DIFFUSE))] * 3
        for value in (2 ** 32, -1):
            with pytest.raises(ValueError):
                GLenum("BIG", value)
        assert _outcome(lambda: gl.glEnable(2 ** 32))[0] == "raised"
    ctx.release()


# PyOpenGL's wrappers of these take no imageSize (it counts the data's
# bytes), so their Python parameters are not the C function's.
_SIZE_FROM_DATA = {"glCompressedTexImage1D", "glCompressedTexImage2D",
                   "glCompressedTexImage3D", "glCompressedTexSubImage1D",
                   "glCompressedTexSubImage2D", "glCompressedTexSubImage3D"}
# PyOpenGL's glMap wrappers (GL/exceptional.py) take the orders and strides
# from the points' shape: (target, u1, u2, points) and (target, u1, u2, v1, v2, points).
# glBufferData and glBufferSubData (GL/VERSION/GL_1_5.py) take the size from
# the data when it is left out: (target, data, usage), (target, offset, data).
_PYOPENGL_FORMS = {"glMap1f": "Iff*", "glMap1d": "Idd*", "glMap2f": "Iffff*", "glMap2d": "Idddd*",
                   "glBufferData": "", "glBufferSubData": ""}


def test_scalar_signatures_are_pyopengls():
    """The C types fixedfunc converts each checked function's scalars to are
    PyOpenGL's argtypes (GLsizei, a c_uint there, is fixedfunc's z: the same
    conversion, read back signed as Mesa's GLsizei)."""
    from OpenGL.raw.GL import _types
    codes = {ctypes.c_float: "f", ctypes.c_double: "d", ctypes.c_int: "i", ctypes.c_uint: "I",
             ctypes.c_short: "h", ctypes.c_ushort: "H", ctypes.c_byte: "b", ctypes.c_ubyte: "B"}
    assert _types.GLsizei is ctypes.c_uint or _types.GLsizei is ctypes.c_int
    raws = {}
    for v in ("1_0", "1_1", "1_2", "1_3", "1_4", "1_5"):
        mod = importlib.import_module("OpenGL.raw.GL.VERSION.GL_" + v)
        raws.update({n: getattr(mod, n) for n in dir(mod) if n.startswith("gl")})
    mod = importlib.import_module("OpenGL.raw.GL.VERSION.GL_2_0")  # (the separate stencil calls)
    raws.update({n: getattr(mod, n) for n in ("glStencilFuncSeparate", "glStencilOpSeparate",
                                              "glStencilMaskSeparate", "glBlendEquationSeparate")})
    wrong = {}
    for name, sig in gl._SIGNATURES.items():
        theirs = _PYOPENGL_FORMS[name] if name in _PYOPENGL_FORMS else \
            "".join(codes.get(t, "*") for t in raws[name].argtypes)
        if sig.replace("z", codes[_types.GLsizei]) != theirs:
            wrong[name] = (sig, theirs)
    assert wrong == {}
    # Every checked function with a scalar parameter has its signature.
    missing = [n for n, f in raws.items() if hasattr(gl, n) and n in gl.__all__
               and any(t in codes for t in f.argtypes) and n not in gl._SIGNATURES
               and not gl._UNCHECKED.match(n) and n != "glCallLists"
               and n not in _SIZE_FROM_DATA]
    assert missing == []


def test_ctypes_and_numpy_scalars_draw_like_mesa(check):
    """A scene written with GLfloat(...), numpy scalars and wrapping GLubytes,
    as legacy programs write them, and with refused calls caught: the frame
    is Mesa's."""
    def scene(gl, glu):
        f, d = gl.GLfloat, gl.GLdouble
        gl.glTranslatef(f(0.1), np.float32(-0.05), 0)
        gl.glRotated(d(15), 0, 0, np.int32(1))
        gl.glScalef(f(0.9), 0.9, 1)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(f(1), np.float64(0.5), 0)
        gl.glVertex3f(f(-0.9), f(-0.9), f(0))
        try:
            gl.glVertex3f("0.9", -0.9, 0)  # refused at the call: nothing stored
        except ctypes.ArgumentError:
            pass
        gl.glColor3ub(300, 0, np.uint8(255))  # 300 wraps to 44, as ctypes passes it
        gl.glVertex2d(d(0.9), -0.9)
        gl.glColor4ub(0, 255, 0, 255)
        gl.glVertex2i(np.int64(0), True)
        gl.glEnd()
        gl.glBegin(gl.GL_QUADS)
        gl.glColor(0.25, 0.5, d(1))
        gl.glVertex(np.float32(-0.5), 0.5)
        gl.glVertex([-0.25, 0.5])
        try:
            gl.glVertex([-0.25, "x"])  # glVertex2d(*v) in PyOpenGL: an ArgumentError
        except ctypes.ArgumentError:
            pass
        try:
            gl.glColor([0.5, "x", 0])  # a list element: TypeError, as PyOpenGL's
        except TypeError:
            pass
        gl.glVertex2fv(np.array([-0.25, 0.75]))
        gl.glVertex3dv((d(-0.5).value, 0.75, 0))
        gl.glEnd()
    check(scene)


def test_refused_arguments_in_a_list_are_refused_at_the_call(backend):
    def fn(gl, glu):
        out = {}
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLES)
        out["vertex"] = _outcome(lambda: gl.glVertex3f(None, 0, 0))
        out["color"] = _outcome(lambda: gl.glColor3fv(["a", 0, 0]))
        gl.glColor3f(0.25, 0.5, 0.75)
        gl.glVertex2f(0, 0)
        gl.glEnd()
        out["translate"] = _outcome(lambda: gl.glTranslatef(ctypes.c_double(1), 0, 0))
        gl.glEndList()
        gl.glCallList(lst)
        out["color after"] = gl.glGetFloatv(gl.GL_CURRENT_COLOR)
        out["matrix"] = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    _same_outcomes(expected, actual)
    assert expected["vertex"] == ("raised", "ArgumentError", None)
    assert expected["color"] == ("raised", "TypeError", None)
