"""Issue 11's API surface against Mesa, table-driven: every gl call of fog,
the per-fragment tests and operations, clip planes, lines/points/polygons,
pixel rectangles, the accumulation buffer, multisampling and the draw/read
buffers (foggl.py, fragmentgl.py, rastgl.py, clip.py, pixelrect.py and the
gl.py calls of that state; test_the_tables_cover_every_call_of_issue_11).

Each test runs one call sequence on Mesa (through PyOpenGL) and on
fixedfunc and compares *every* query fixedfunc answers (queries.TABLE, all
four glGet types, plus glIsEnabled, glGetClipPlane, glGetPolygonStipple,
glGetPixelMap and COORD_REPLACE), so what a call must leave alone is
checked as much as what it sets:
- defaults, and after GROUPS' A then B values (every piece of that state
  non-default), also on a multisampled context;
- glPushAttrib of each group, B over A, glPopAttrib (immediate and
  compiled): what Mesa's attrib.c restores and what it leaves;
- each call compiled (GL_COMPILE: nothing changes unless dlist.c executes it
  at once), then called, and under GL_COMPILE_AND_EXECUTE; the drawing
  calls the same, reading the frame;
- every valid enum of each call, edge values, NaN and infinities;
- a grid of invalid arguments per call, with ERROR_CHECKING on and off,
  inside glBegin/glEnd, and inside a display list;
- PyOpenGL's argument forms, and the getters' output arrays.
Where Mesa is wrong, a test pins both sides (README's deviations).  The
feature files (test_fog.py, test_fragment_ops.py, ...) render; this one
queries.  Mesa's results are computed once for both backends.
"""
import warnings

import numpy as np
import pytest

import fixedfunc
from fixedfunc import clip, foggl, fragmentgl, pixelrect, queries, rastgl, testing

BAD = 0x1234  # no GL enum has this value
GETTERS = ("glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev")

# Answered by fixedfunc but not comparable through PyOpenGL, each with its cause.
NOT_COMPARED = {
    # PyOpenGL has no output size for these pnames: its glGet raises KeyError.
    "GL_PHONG_HINT_WIN", "GL_CURRENT_RASTER_SECONDARY_COLOR",
}
CAPS = ("GL_FOG", "GL_ALPHA_TEST", "GL_BLEND", "GL_COLOR_LOGIC_OP", "GL_INDEX_LOGIC_OP",
        "GL_DITHER", "GL_SCISSOR_TEST", "GL_STENCIL_TEST", "GL_DEPTH_TEST", "GL_LINE_SMOOTH",
        "GL_LINE_STIPPLE", "GL_POINT_SMOOTH", "GL_POINT_SPRITE", "GL_POLYGON_SMOOTH",
        "GL_POLYGON_STIPPLE", "GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE",
        "GL_POLYGON_OFFSET_POINT", "GL_MULTISAMPLE", "GL_SAMPLE_ALPHA_TO_COVERAGE",
        "GL_SAMPLE_ALPHA_TO_ONE", "GL_SAMPLE_COVERAGE", "GL_NORMALIZE", "GL_RESCALE_NORMAL",
        "GL_FOG_COORD_ARRAY", "GL_VERTEX_PROGRAM_POINT_SIZE", "GL_CLIP_PLANE0", "GL_CLIP_PLANE1",
        "GL_CLIP_PLANE2", "GL_CLIP_PLANE3", "GL_CLIP_PLANE4", "GL_CLIP_PLANE5", "GL_CLIP_PLANE6",
        "GL_CLIP_PLANE7")
PIXEL_MAPS = ("GL_PIXEL_MAP_I_TO_I", "GL_PIXEL_MAP_S_TO_S", "GL_PIXEL_MAP_I_TO_R",
              "GL_PIXEL_MAP_I_TO_G", "GL_PIXEL_MAP_I_TO_B", "GL_PIXEL_MAP_I_TO_A",
              "GL_PIXEL_MAP_R_TO_R", "GL_PIXEL_MAP_G_TO_G", "GL_PIXEL_MAP_B_TO_B",
              "GL_PIXEL_MAP_A_TO_A")


def _pnames():
    """Every pname fixedfunc answers, by PyOpenGL's name."""
    import OpenGL.GL as pygl
    from fixedfunc import gl
    names = {}
    for name in sorted(dir(pygl)):
        value = getattr(pygl, name)
        if (name.startswith("GL_") and isinstance(value, int) and int(value) in queries.TABLE
                and hasattr(gl, name)):
            names.setdefault(int(value), name)
    for name, value in NV.items():
        if value in queries.TABLE:
            names.setdefault(value, name)
    names.setdefault(0x80EB, "GL_PHONG_HINT_WIN")
    assert names.keys() == queries.TABLE.keys()
    return sorted(n for n in names.values() if n not in NOT_COMPARED)


# Enums fixedfunc.gl or OpenGL.GL do not name: GL_NV_fog_distance's (Mesa
# has it) and the clip planes past GL_CLIP_PLANE5 (GL_MAX_CLIP_PLANES is 8).
NV = {"GL_FOG_DISTANCE_MODE_NV": 0x855A, "GL_EYE_RADIAL_NV": 0x855B,
      "GL_EYE_PLANE_ABSOLUTE_NV": 0x855C, "GL_CLIP_PLANE6": 0x3006, "GL_CLIP_PLANE7": 0x3007}
GL_FOG_DISTANCE_MODE_NV = NV["GL_FOG_DISTANCE_MODE_NV"]
PNAMES = _pnames()


def _arg(gl, a):
    if isinstance(a, str) and a.startswith("GL_"):
        return NV[a] if a in NV else getattr(gl, a)
    if isinstance(a, tuple) and any(isinstance(v, str) for v in a):
        return tuple(_arg(gl, v) for v in a)
    return a


def _do(gl, step):
    func, args = step
    return getattr(gl, func)(*[_arg(gl, a) for a in args])


def snapshot(gl, getters=GETTERS):
    """Every query of the state, as values (dtype and shape kept)."""
    out = {}
    for name in PNAMES:
        pname = _arg(gl, name)
        for g in getters:
            out[name, g] = getattr(gl, g)(pname)
    for name in CAPS:
        out[name, "glIsEnabled"] = int(gl.glIsEnabled(_arg(gl, name)))
    for i in range(8):
        out["clip", i] = gl.glGetClipPlane(gl.GL_CLIP_PLANE0 + i)
    out["stipple"] = gl.glGetPolygonStipple()
    for name in PIXEL_MAPS:
        for g in ("glGetPixelMapfv", "glGetPixelMapuiv", "glGetPixelMapusv"):
            out[name, g] = getattr(gl, g)(getattr(gl, name))
    for unit in (0, 1):
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        out["coord_replace", unit] = (
            gl.glGetTexEnviv(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE),
            gl.glGetTexEnvfv(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE))
    gl.glActiveTexture(gl.GL_TEXTURE0)
    return out


def assert_same(expected, actual, what=""):
    assert expected.keys() == actual.keys()
    bad = []
    for key in expected:
        e, a = expected[key], actual[key]
        if isinstance(e, tuple):
            pairs = list(zip(e, a)) if isinstance(a, tuple) and len(a) == len(e) else [(e, a)]
        else:
            pairs = [(e, a)]
        for x, y in pairs:
            x, y = np.asarray(x), np.asarray(y)
            if x.shape != y.shape or x.dtype != y.dtype or not np.array_equal(
                    x, y, equal_nan=x.dtype.kind in "fc"):
                bad.append(f"{key}: Mesa {x!r}, fixedfunc {y!r}")
                break
    assert not bad, f"{what}: {len(bad)} differ:\n" + "\n".join(bad[:40])


# -- the two sides ---------------------------------------------------------------------------
_MESA = {}


def _mirror_pbuffer():
    """The Mesa reference is an EGL pbuffer, which has no accumulation buffer:
    fixedfunc's context is given none either (glAccum is then
    GL_INVALID_OPERATION on both; test_accum.py compares it with one)."""
    from fixedfunc import context
    context.current().state.pixel.accum_bits = 0


def both(fn, backend):
    """``fn(gl)`` on Mesa (once per test file) and on fixedfunc."""
    key = fn.__qualname__
    if key not in _MESA:
        _MESA[key] = testing.run_mesa(lambda gl, glu: fn(gl))
    def ff(gl, glu):
        _mirror_pbuffer()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", fixedfunc.NotEmulatedWarning)
            return fn(gl)
    return _MESA[key], testing.run_fixedfunc(ff, backend)


# -- the state of issue 11, by attribute group -------------------------------------------------
FOG_COORDS = np.linspace(0.0, 1.0, 16)  # (pointers the array calls keep)
FOG_COORDS_32 = FOG_COORDS.astype(np.float32)
STIPPLE_A = bytes((i * 37 + 11) & 0xFF for i in range(128))
STIPPLE_B = bytes((i * 91 + 200) & 0xFF for i in range(128))
# group -> (steps to non-default values A, steps to other values B).
GROUPS = {
    "GL_FOG_BIT": (
        [("glEnable", ("GL_FOG",)), ("glFogi", ("GL_FOG_MODE", "GL_EXP2")),
         ("glFogf", ("GL_FOG_DENSITY", 0.37)), ("glFogf", ("GL_FOG_START", -1.5)),
         ("glFogf", ("GL_FOG_END", 7.25)), ("glFogf", ("GL_FOG_INDEX", 3.5)),
         ("glFogfv", ("GL_FOG_COLOR", (0.2, 0.4, 1.6, -0.8))),
         ("glFogi", ("GL_FOG_COORD_SRC", "GL_FOG_COORD")),
         ("glFogi", ("GL_FOG_DISTANCE_MODE_NV", "GL_EYE_RADIAL_NV"))],
        [("glDisable", ("GL_FOG",)), ("glFogf", ("GL_FOG_MODE", "GL_LINEAR")),
         ("glFogi", ("GL_FOG_DENSITY", 2)), ("glFogiv", ("GL_FOG_START", (3,))),
         ("glFogfv", ("GL_FOG_END", (0.5,))), ("glFogi", ("GL_FOG_INDEX", 9)),
         ("glFogiv", ("GL_FOG_COLOR", (2 ** 30, -2 ** 29, 2 ** 31 - 1, 0))),
         ("glFogf", ("GL_FOG_COORD_SRC", "GL_FRAGMENT_DEPTH")),
         ("glFogiv", ("GL_FOG_DISTANCE_MODE_NV", ("GL_EYE_PLANE",)))]),
    "GL_COLOR_BUFFER_BIT": (
        [("glEnable", ("GL_ALPHA_TEST",)), ("glAlphaFunc", ("GL_GEQUAL", 0.3)),
         ("glEnable", ("GL_BLEND",)),
         ("glBlendFuncSeparate", ("GL_DST_COLOR", "GL_SRC_ALPHA_SATURATE", "GL_CONSTANT_ALPHA",
                                  "GL_ONE_MINUS_SRC_COLOR")),
         ("glBlendEquationSeparate", ("GL_MIN", "GL_FUNC_REVERSE_SUBTRACT")),
         ("glBlendColor", (-0.5, 0.3, 1.7, 0.9)), ("glDisable", ("GL_DITHER",)),
         ("glEnable", ("GL_COLOR_LOGIC_OP",)), ("glEnable", ("GL_INDEX_LOGIC_OP",)),
         ("glLogicOp", ("GL_NAND",)), ("glDrawBuffer", ("GL_FRONT",)),
         ("glDrawBuffers", (3, ("GL_NONE", "GL_FRONT_LEFT", "GL_NONE"))),
         ("glColorMask", (1, 0, 1, 0)), ("glClearColor", (0.25, 0.5, 0.75, 1.5)),
         ("glClearIndex", (5.0,)), ("glIndexMask", (0x3C,))],
        [("glDisable", ("GL_ALPHA_TEST",)), ("glAlphaFunc", ("GL_NEVER", -0.5)),
         ("glDisable", ("GL_BLEND",)), ("glBlendFunc", ("GL_ONE_MINUS_DST_ALPHA", "GL_SRC_COLOR")),
         ("glBlendEquation", ("GL_MAX",)), ("glBlendColor", (0.125, 0.0, 1.0, 0.5)),
         ("glEnable", ("GL_DITHER",)), ("glDisable", ("GL_COLOR_LOGIC_OP",)),
         ("glDisable", ("GL_INDEX_LOGIC_OP",)), ("glLogicOp", ("GL_OR_REVERSE",)),
         ("glDrawBuffer", ("GL_NONE",)), ("glColorMask", (0, 1, 0, 1)),
         ("glClearColor", (-1.0, 0.125, 0.0, 0.5)), ("glClearIndex", (2.5,)),
         ("glIndexMask", (0xF0F,))]),
    "GL_STENCIL_BUFFER_BIT": (
        [("glEnable", ("GL_STENCIL_TEST",)), ("glStencilFunc", ("GL_GREATER", 300, 0xFFFFFFFF)),
         ("glStencilFuncSeparate", ("GL_BACK", "GL_LEQUAL", -4, 0x1234)),
         ("glStencilOp", ("GL_INCR_WRAP", "GL_DECR", "GL_INVERT")),
         ("glStencilOpSeparate", ("GL_FRONT", "GL_ZERO", "GL_DECR_WRAP", "GL_REPLACE")),
         ("glStencilMask", (0x7F,)), ("glStencilMaskSeparate", ("GL_BACK", 0xFFFFFFF0)),
         ("glClearStencil", (0x1FF,))],
        [("glDisable", ("GL_STENCIL_TEST",)),
         ("glStencilFuncSeparate", ("GL_FRONT_AND_BACK", "GL_NOTEQUAL", 7, 0x0F)),
         ("glStencilOpSeparate", ("GL_BACK", "GL_INCR", "GL_KEEP", "GL_ZERO")),
         ("glStencilMaskSeparate", ("GL_FRONT", 3)), ("glClearStencil", (-2,))]),
    "GL_SCISSOR_BIT": (
        [("glEnable", ("GL_SCISSOR_TEST",)), ("glScissor", (-3, 5, 7, 9))],
        [("glDisable", ("GL_SCISSOR_TEST",)), ("glScissor", (1, 2, 0, 300))]),
    "GL_TRANSFORM_BIT": (
        [("glMatrixMode", ("GL_TEXTURE",)),
         ("glClipPlane", ("GL_CLIP_PLANE1", (1.0, -2.0, 0.5, 3.0))),
         ("glClipPlane", ("GL_CLIP_PLANE6", (0.0, 0.0, 1.0, -0.25))),
         ("glEnable", ("GL_CLIP_PLANE1",)), ("glEnable", ("GL_CLIP_PLANE6",)),
         ("glEnable", ("GL_NORMALIZE",)), ("glEnable", ("GL_RESCALE_NORMAL",))],
        [("glMatrixMode", ("GL_PROJECTION",)),
         ("glClipPlane", ("GL_CLIP_PLANE1", (0.0, 1.0, 0.0, 0.0))),
         ("glClipPlane", ("GL_CLIP_PLANE5", (2.0, 2.0, 2.0, 2.0))),
         ("glDisable", ("GL_CLIP_PLANE1",)), ("glEnable", ("GL_CLIP_PLANE5",)),
         ("glDisable", ("GL_NORMALIZE",)), ("glDisable", ("GL_RESCALE_NORMAL",))]),
    "GL_POLYGON_STIPPLE_BIT": (
        [("glPolygonStipple", (STIPPLE_A,))], [("glPolygonStipple", (STIPPLE_B,))]),
    "GL_POLYGON_BIT": (
        [("glEnable", ("GL_POLYGON_STIPPLE",)), ("glEnable", ("GL_POLYGON_SMOOTH",)),
         ("glEnable", ("GL_POLYGON_OFFSET_LINE",)), ("glPolygonOffset", (1.5, -2.0)),
         ("glPolygonMode", ("GL_FRONT", "GL_LINE"))],
        [("glDisable", ("GL_POLYGON_STIPPLE",)), ("glEnable", ("GL_POLYGON_OFFSET_POINT",)),
         ("glPolygonOffset", (-0.25, 4.0)), ("glPolygonMode", ("GL_BACK", "GL_POINT"))]),
    "GL_LINE_BIT": (
        [("glEnable", ("GL_LINE_SMOOTH",)), ("glEnable", ("GL_LINE_STIPPLE",)),
         ("glLineStipple", (3, 0xA5C3)), ("glLineWidth", (2.5,))],
        [("glDisable", ("GL_LINE_SMOOTH",)), ("glDisable", ("GL_LINE_STIPPLE",)),
         ("glLineStipple", (300, 0x1FFFF)), ("glLineWidth", (0.25,)),
         ("glLineStipple", (0, 0x8001))]),
    "GL_POINT_BIT": (
        [("glEnable", ("GL_POINT_SMOOTH",)), ("glEnable", ("GL_POINT_SPRITE",)),
         ("glPointSize", (4.5,)), ("glPointParameterf", ("GL_POINT_SIZE_MIN", 1.5)),
         ("glPointParameterf", ("GL_POINT_SIZE_MAX", 20.0)),
         ("glPointParameterf", ("GL_POINT_FADE_THRESHOLD_SIZE", 2.5)),
         ("glPointParameterfv", ("GL_POINT_DISTANCE_ATTENUATION", (1.0, 0.5, 0.25))),
         ("glPointParameteri", ("GL_POINT_SPRITE_COORD_ORIGIN", "GL_LOWER_LEFT")),
         ("glTexEnvi", ("GL_POINT_SPRITE", "GL_COORD_REPLACE", 1)),
         ("glActiveTexture", ("GL_TEXTURE1",)),
         ("glTexEnviv", ("GL_POINT_SPRITE", "GL_COORD_REPLACE", (1,))),
         ("glActiveTexture", ("GL_TEXTURE0",))],
        [("glDisable", ("GL_POINT_SMOOTH",)), ("glDisable", ("GL_POINT_SPRITE",)),
         ("glPointSize", (0.5,)), ("glPointParameteri", ("GL_POINT_SIZE_MIN", 3)),
         ("glPointParameteriv", ("GL_POINT_SIZE_MAX", (7,))),
         ("glPointParameterfv", ("GL_POINT_FADE_THRESHOLD_SIZE", (0.0,))),
         ("glPointParameteriv", ("GL_POINT_DISTANCE_ATTENUATION", (2, 0, 1))),
         ("glPointParameteriv", ("GL_POINT_SPRITE_COORD_ORIGIN", ("GL_UPPER_LEFT",))),
         ("glTexEnvf", ("GL_POINT_SPRITE", "GL_COORD_REPLACE", 0.0))]),
    "GL_PIXEL_MODE_BIT": (
        [("glReadBuffer", ("GL_FRONT",)), ("glPixelZoom", (2.0, -1.5)),
         ("glPixelTransferi", ("GL_MAP_COLOR", 1)), ("glPixelTransferf", ("GL_MAP_STENCIL", 1.0)),
         ("glPixelTransferi", ("GL_INDEX_SHIFT", 2)), ("glPixelTransferi", ("GL_INDEX_OFFSET", -3)),
         ("glPixelTransferf", ("GL_RED_SCALE", 0.5)), ("glPixelTransferf", ("GL_RED_BIAS", 0.125)),
         ("glPixelTransferf", ("GL_GREEN_SCALE", 2.0)), ("glPixelTransferf", ("GL_GREEN_BIAS", -0.25)),
         ("glPixelTransferf", ("GL_BLUE_SCALE", -1.0)), ("glPixelTransferf", ("GL_BLUE_BIAS", 1.0)),
         ("glPixelTransferf", ("GL_ALPHA_SCALE", 0.75)), ("glPixelTransferf", ("GL_ALPHA_BIAS", 0.5)),
         ("glPixelTransferf", ("GL_DEPTH_SCALE", 1.25)), ("glPixelTransferf", ("GL_DEPTH_BIAS", -0.1))],
        [("glReadBuffer", ("GL_BACK",)), ("glPixelZoom", (-0.5, 3.0)),
         ("glPixelTransferi", ("GL_MAP_COLOR", 0)), ("glPixelTransferi", ("GL_MAP_STENCIL", 0)),
         ("glPixelTransferf", ("GL_INDEX_SHIFT", -1.6)), ("glPixelTransferf", ("GL_INDEX_OFFSET", 2.5)),
         ("glPixelTransferi", ("GL_RED_SCALE", 3)), ("glPixelTransferi", ("GL_GREEN_BIAS", 1)),
         ("glPixelTransferf", ("GL_DEPTH_BIAS", 0.3))]),
    "GL_ACCUM_BUFFER_BIT": (
        [("glClearAccum", (-0.5, 0.25, 1.5, 0.75))], [("glClearAccum", (0.125, -2.0, 0.0, 1.0))]),
    "GL_MULTISAMPLE_BIT": (
        [("glDisable", ("GL_MULTISAMPLE",)), ("glEnable", ("GL_SAMPLE_ALPHA_TO_COVERAGE",)),
         ("glEnable", ("GL_SAMPLE_ALPHA_TO_ONE",)), ("glEnable", ("GL_SAMPLE_COVERAGE",)),
         ("glSampleCoverage", (1.3, 1))],
        [("glEnable", ("GL_MULTISAMPLE",)), ("glDisable", ("GL_SAMPLE_COVERAGE",)),
         ("glSampleCoverage", (0.25, 0))]),
    "GL_DEPTH_BUFFER_BIT": (
        [("glEnable", ("GL_DEPTH_TEST",)), ("glDepthFunc", ("GL_GEQUAL",)),
         ("glDepthMask", (0,)), ("glClearDepth", (0.3,))],
        [("glDisable", ("GL_DEPTH_TEST",)), ("glDepthFunc", ("GL_NEVER",)),
         ("glDepthMask", (1,)), ("glClearDepth", (-2.0,))]),
    "GL_HINT_BIT": (
        [("glHint", ("GL_FOG_HINT", "GL_NICEST")), ("glHint", ("GL_POINT_SMOOTH_HINT", "GL_FASTEST")),
         ("glHint", ("GL_LINE_SMOOTH_HINT", "GL_NICEST")),
         ("glHint", ("GL_POLYGON_SMOOTH_HINT", "GL_FASTEST"))],
        [("glHint", ("GL_FOG_HINT", "GL_FASTEST")), ("glHint", ("GL_LINE_SMOOTH_HINT", "GL_DONT_CARE"))]),
    "GL_VIEWPORT_BIT": (
        [("glDepthRange", (0.25, 0.75))], [("glDepthRange", (1.0, -0.5))]),
    # The raster position (clipped by the enabled planes or not), with the
    # fog coordinate and color current then.
    "GL_CURRENT_BIT": (
        [("glColor4f", (0.25, 0.5, 0.75, 0.125)), ("glFogCoordf", (0.75,)),
         ("glRasterPos3f", (0.25, -0.5, 0.125)), ("glRasterPos4f", (0.0, 0.0, -9.0, 1.0))],
        [("glColor4f", (1.0, 0.0, 0.5, 1.0)), ("glFogCoordd", (-2.0,)),
         ("glRasterPos2f", (0.5, 0.5)), ("glWindowPos3f", (3.5, 4.25, 0.75))]),
    # State in no attribute group (client state, the pixel maps, the current fog coordinate).
    "none": (
        [("glPixelMapfv", ("GL_PIXEL_MAP_I_TO_R", 4, (0.0, 0.25, 1.5, -1.0))),
         ("glPixelMapuiv", ("GL_PIXEL_MAP_I_TO_I", 3, (7, 2 ** 32 - 1, 0))),
         ("glPixelMapusv", ("GL_PIXEL_MAP_A_TO_A", 2, (65535, 1000))),
         ("glPixelMapuiv", ("GL_PIXEL_MAP_G_TO_G", 2, (2 ** 31, 12345678))),
         ("glPixelMapusv", ("GL_PIXEL_MAP_S_TO_S", 1, (5,))),
         ("glFogCoordf", (2.5,)),
         ("glPixelStorei", ("GL_UNPACK_LSB_FIRST", 1)),
         ("glPixelStorei", ("GL_PACK_ALIGNMENT", 2)),
         ("glFogCoordPointer", ("GL_DOUBLE", 16, FOG_COORDS)),
         ("glEnableClientState", ("GL_FOG_COORD_ARRAY",))],
        [("glPixelMapfv", ("GL_PIXEL_MAP_I_TO_R", 2, (0.5, 0.75))),
         ("glPixelMapusv", ("GL_PIXEL_MAP_I_TO_I", 1, (3,))),
         ("glFogCoordd", (-1.25,)), ("glPixelStoref", ("GL_UNPACK_LSB_FIRST", 0.0)),
         ("glFogCoordPointer", ("GL_FLOAT", 4, FOG_COORDS_32)),
         ("glDisableClientState", ("GL_FOG_COORD_ARRAY",))]),
}
# The enables Mesa's attrib.c saves outside GL_ENABLE_BIT are pushed with their group.
PUSHED = ["GL_CURRENT_BIT", "GL_FOG_BIT", "GL_COLOR_BUFFER_BIT", "GL_STENCIL_BUFFER_BIT", "GL_SCISSOR_BIT",
          "GL_TRANSFORM_BIT", "GL_POLYGON_STIPPLE_BIT", "GL_LINE_BIT", "GL_POINT_BIT",
          "GL_PIXEL_MODE_BIT", "GL_ACCUM_BUFFER_BIT", "GL_POLYGON_BIT", "GL_MULTISAMPLE_BIT",
          "GL_DEPTH_BUFFER_BIT", "GL_HINT_BIT", "GL_VIEWPORT_BIT", "GL_ENABLE_BIT",
          "GL_TEXTURE_BIT", "GL_LIGHTING_BIT", "GL_EVAL_BIT", "GL_LIST_BIT",
          "GL_ALL_ATTRIB_BITS", "GL_CLIENT_PIXEL_STORE_BIT", "GL_CLIENT_VERTEX_ARRAY_BIT",
          "GL_CLIENT_ALL_ATTRIB_BITS"]


# Calls a list does not hold (dlist.c executes them at once): client state.
DLIST_IMMEDIATE = {"glPixelStorei", "glPixelStoref", "glFogCoordPointer", "glEnableClientState",
                   "glDisableClientState"}


def _prologue(gl):
    """The frame cleared (a pbuffer starts undefined); a modelview that is
    not the identity, so that clip planes are transformed."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glTranslatef(0.5, -1.0, 2.0)
    gl.glRotatef(30, 1, 2, 3)
    gl.glScalef(1.0, 2.0, 0.5)


def _apply(gl, which):
    for steps in GROUPS.values():
        for step in steps[which]:
            _do(gl, step)


# -- queries -------------------------------------------------------------------------------
def test_every_query_at_defaults_and_after_setting_everything(backend):
    def queries_set(gl):
        out = {"default": snapshot(gl)}
        _prologue(gl)
        _apply(gl, 0)
        out["A"] = snapshot(gl)
        _apply(gl, 1)
        out["B"] = snapshot(gl)
        return out
    expected, actual = both(queries_set, backend)
    for key in expected:
        assert_same(expected[key], actual[key], key)
    assert not all(np.array_equal(expected["default"][k], expected["A"][k])
                   for k in expected["A"] if not isinstance(expected["A"][k], tuple))


# -- glPushAttrib / glPopAttrib --------------------------------------------------------------
def test_push_attrib_restores_what_mesa_restores(backend):
    def push_pop(gl):
        _prologue(gl)
        out = {}
        for bit in PUSHED:
            _apply(gl, 0)
            client = bit.startswith("GL_CLIENT")
            (gl.glPushClientAttrib if client else gl.glPushAttrib)(getattr(gl, bit))
            _apply(gl, 1)
            (gl.glPopClientAttrib if client else gl.glPopAttrib)()
            out[bit] = snapshot(gl, ("glGetFloatv", "glGetIntegerv"))
            if not client:  # the same compiled: glPush/PopAttrib are list commands
                _apply(gl, 0)
                gl.glNewList(1, gl.GL_COMPILE)
                gl.glPushAttrib(getattr(gl, bit))
                for steps in GROUPS.values():
                    for step in _listed(steps[1]):
                        if step[0] not in DLIST_IMMEDIATE:
                            _do(gl, step)
                gl.glPopAttrib()
                gl.glEndList()
                gl.glCallList(1)
                out[bit, "listed"] = snapshot(gl, ("glGetFloatv",))
        return out
    expected, actual = both(push_pop, backend)
    assert expected.keys() == actual.keys()
    for key in expected:
        assert_same(expected[key], actual[key], key)


# -- display lists -----------------------------------------------------------------------------
# Calls without state of their own, each with what it hands back or leaves:
# dlist.c executes the client-state calls and the reads at once.
IMMEDIATE = [
    ("glFogCoordPointer", ("GL_DOUBLE", 16, FOG_COORDS)), ("glEnableClientState", ("GL_FOG_COORD_ARRAY",)),
    ("glFogCoordPointer", ("GL_FLOAT", 0, FOG_COORDS_32)),
    ("glDisableClientState", ("GL_FOG_COORD_ARRAY",)),
    ("glPixelStoref", ("GL_PACK_IMAGE_HEIGHT", 3.0)), ("glPixelStorei", ("GL_UNPACK_SKIP_IMAGES", 2)),
    ("glGetClipPlane", ("GL_CLIP_PLANE1",)), ("glGetPolygonStipple", ()),
    ("glGetPixelMapfv", ("GL_PIXEL_MAP_I_TO_R",)), ("glGetPixelMapuiv", ("GL_PIXEL_MAP_I_TO_I",)),
    ("glGetPixelMapusv", ("GL_PIXEL_MAP_A_TO_A",)),
    ("glReadPixels", (1, 2, 3, 2, "GL_RGBA", "GL_FLOAT")),
    ("glReadPixelsub", (0, 0, 2, 2, "GL_RGB")), ("glReadPixelsf", (0, 0, 2, 1, "GL_DEPTH_COMPONENT")),
    ("glReadPixelsb", (0, 0, 2, 2, "GL_RED")),
    ("glReadPixelsi", (0, 0, 1, 2, "GL_LUMINANCE")), ("glReadPixelss", (0, 0, 2, 2, "GL_ALPHA")),
    ("glReadPixelsui", (2, 0, 2, 2, "GL_STENCIL_INDEX")),
    ("glReadPixelsus", (0, 0, 2, 2, "GL_LUMINANCE_ALPHA")),
    ("glIsEnabled", ("GL_FOG",)), ("glGetFloatv", ("GL_FOG_COLOR",)),
    ("glFogCoordfv", ((0.75,),)), ("glFogCoorddv", ((-3.0,),)),
]


# Mesa 22.3 bugs in dlist.c; fixedfunc compiles what was given (README's
# deviations; the tests at the end of this file):
# - save_Fogiv knows no GL_FOG_DISTANCE_MODE_NV: it compiles the integer
#   forms with a parameter of 0, GL_INVALID_ENUM when the list runs;
# - OPCODE_CLEAR_INDEX replays the GLfloat it saved as a GLuint's bits
#   (a compiled glClearIndex(5.0) clears to index 1084227584);
# - save_PointParameteriv keeps the first value only: a compiled
#   GL_POINT_DISTANCE_ATTENUATION (a, b, c) is (a, 0, 0).
MESA_LIST_BUGS = {("glFogi", "GL_FOG_DISTANCE_MODE_NV"), ("glFogiv", "GL_FOG_DISTANCE_MODE_NV"),
                  ("glClearIndex",), ("glPointParameteriv", "GL_POINT_DISTANCE_ATTENUATION")}


def _listed(steps):
    return [step for step in steps
            if (step[0],) not in MESA_LIST_BUGS and step[:1] + step[1][:1] not in MESA_LIST_BUGS]


def _result(value):
    """What a call hands back, comparable (bytes as an array)."""
    if isinstance(value, bytes):
        return np.frombuffer(value, np.uint8)
    return value if value is None else np.asarray(value)


def test_each_call_compiled_called_and_compiled_and_executed(backend):
    """GL_COMPILE changes nothing but what dlist.c executes at once (the
    immediate calls hand back their values at the compile); glCallList then
    sets the state; GL_COMPILE_AND_EXECUTE does both.  One list a group."""
    def lists(gl):
        _prologue(gl)
        light = ("glGetFloatv", "glGetIntegerv")
        out = {}
        first = gl.glGenLists(len(GROUPS) + 1)
        for n, group in enumerate(GROUPS, first):
            gl.glNewList(n, gl.GL_COMPILE)
            for step in _listed(GROUPS[group][0]):
                _do(gl, step)
            gl.glEndList()
            out[group, "compiled"] = snapshot(gl, light)
            gl.glCallList(n)
            out[group, "called"] = snapshot(gl, light)
        gl.glNewList(first + len(GROUPS), gl.GL_COMPILE)
        for i, step in enumerate(IMMEDIATE):
            out["immediate", i] = _result(_do(gl, step))
        gl.glEndList()
        out["immediate", "compiled"] = snapshot(gl, light)
        gl.glCallList(first + len(GROUPS))
        out["immediate", "called"] = snapshot(gl, light)
        for group, (_, steps) in GROUPS.items():
            gl.glNewList(first, gl.GL_COMPILE_AND_EXECUTE)
            for step in _listed(steps):
                _do(gl, step)
            gl.glEndList()
            out[group, "compiled and executed"] = snapshot(gl, light)
        gl.glCallLists(list(range(first + 1, first + len(GROUPS))))
        out["all again"] = snapshot(gl)
        return out
    expected, actual = both(lists, backend)
    assert expected.keys() == actual.keys()
    for key in expected:
        if isinstance(expected[key], dict):
            assert_same(expected[key], actual[key], key)
        else:
            assert_same({key: expected[key]}, {key: actual[key]}, key)
    # (the test can fail: compiling changes nothing, calling does)
    assert_same(expected["GL_FOG_BIT", "compiled"], snapshot_of(expected, "GL_FOG_BIT"))
    assert expected["GL_FOG_BIT", "called"]["GL_FOG_MODE", "glGetIntegerv"] == 0x0801


def snapshot_of(results, group):
    """The snapshot before ``group``'s list was compiled (the call of the group before it)."""
    keys = list(GROUPS)
    i = keys.index(group)
    return results[keys[i - 1], "called"] if i else results[group, "compiled"]


# name -> (the compiled call Mesa gets wrong, a compiled form of it Mesa gets
# right, the pname that shows it)
LIST_DEVIATIONS = {
    "fog_distance_mode": (("glFogi", ("GL_FOG_DISTANCE_MODE_NV", "GL_EYE_RADIAL_NV")),
                          ("glFogf", ("GL_FOG_DISTANCE_MODE_NV", "GL_EYE_RADIAL_NV")),
                          "GL_FOG_DISTANCE_MODE_NV"),
    "fog_distance_mode_iv": (("glFogiv", ("GL_FOG_DISTANCE_MODE_NV", ("GL_EYE_RADIAL_NV",))),
                             ("glFogfv", ("GL_FOG_DISTANCE_MODE_NV", ("GL_EYE_RADIAL_NV",))),
                             "GL_FOG_DISTANCE_MODE_NV"),
    "clear_index": (("glClearIndex", (5.0,)), ("glClearIndex", (5,)), "GL_INDEX_CLEAR_VALUE"),
    "point_attenuation": (("glPointParameteriv", ("GL_POINT_DISTANCE_ATTENUATION", (2, 0, 1))),
                          ("glPointParameterfv", ("GL_POINT_DISTANCE_ATTENUATION", (2, 0, 1))),
                          "GL_POINT_DISTANCE_ATTENUATION"),
}


@pytest.mark.parametrize("name", sorted(LIST_DEVIATIONS))
def test_calls_mesa_compiles_wrong(backend, name):
    """Deviations (MESA_LIST_BUGS): Mesa's list replays these calls wrong;
    fixedfunc's replays them as Mesa's compiled reference form does."""
    wrong, right, pname = LIST_DEVIATIONS[name]

    def compiled(gl, step, immediate=False):
        if immediate:
            _do(gl, step)
        else:
            gl.glNewList(1, gl.GL_COMPILE)
            _do(gl, step)
            gl.glEndList()
        try:
            gl.glCallList(1)
            error = 0
        except gl.GLError as exc:
            error = int(exc.err)
        return error, np.asarray(gl.glGetFloatv(_arg(gl, pname))).tolist()
    reference = testing.run_mesa(lambda gl, glu: compiled(gl, right, name == "clear_index"))
    assert testing.run_mesa(lambda gl, glu: compiled(gl, wrong)) != reference
    assert reference[0] == 0
    assert testing.run_fixedfunc(lambda gl, glu: compiled(gl, wrong), backend) == reference


# -- bad input ---------------------------------------------------------------------------------
IMAGE = bytes(range(64))  # 4 x 4 RGBA bytes
# func -> the invalid argument tuples of that call (each one GL error on Mesa).
BAD_ARGS = {
    "glFogf": [(BAD, 1.0), ("GL_FOG_MODE", float(BAD)), ("GL_FOG_MODE", "GL_FOG_COORD"),
               ("GL_FOG_DENSITY", -0.5), ("GL_FOG_COORD_SRC", "GL_LINEAR"),
               ("GL_FOG_DISTANCE_MODE_NV", "GL_FOG_COORD")],
    "glFogi": [(BAD, 1), ("GL_FOG_MODE", "GL_LINE"), ("GL_FOG_DENSITY", -1),
               ("GL_FOG_COORD_SRC", "GL_EXP")],
    "glFogfv": [(BAD, (1.0,)), ("GL_FOG_MODE", (0.0,)), ("GL_FOG_DENSITY", (-2.0,))],
    "glFogiv": [(BAD, (1,)), ("GL_FOG_COORD_SRC", (0,)), ("GL_FOG_DISTANCE_MODE_NV", ("GL_EXP",))],
    "glHint": [("GL_FOG_HINT", BAD), (BAD, "GL_NICEST"), ("GL_LINE_SMOOTH_HINT", "GL_FOG"),
               ("GL_POINT_SMOOTH_HINT", 0)],
    "glAlphaFunc": [(BAD, 0.5), ("GL_ZERO", 0.5), ("GL_KEEP", 1.0)],
    "glScissor": [(0, 0, -1, 4), (0, 0, 4, -1)],
    "glStencilFunc": [(BAD, 0, 1), ("GL_KEEP", 0, 1)],
    "glStencilFuncSeparate": [(BAD, "GL_LESS", 0, 1), ("GL_FRONT_LEFT", "GL_LESS", 0, 1),
                              ("GL_BACK", BAD, 0, 1)],
    "glStencilOp": [(BAD, "GL_KEEP", "GL_KEEP"), ("GL_KEEP", BAD, "GL_KEEP"),
                    ("GL_KEEP", "GL_KEEP", "GL_ONE")],
    "glStencilOpSeparate": [(BAD, "GL_KEEP", "GL_KEEP", "GL_KEEP"),
                            ("GL_FRONT", "GL_KEEP", "GL_NEVER", "GL_KEEP"),
                            ("GL_BACK", "GL_INCR", "GL_KEEP", BAD)],
    "glStencilMaskSeparate": [(BAD, 1), ("GL_LEFT", 1)],
    "glBlendFunc": [(BAD, "GL_ONE"), ("GL_ONE", BAD)],
    "glBlendFuncSeparate": [(BAD, "GL_ONE", "GL_ONE", "GL_ONE"), ("GL_ONE", BAD, "GL_ONE", "GL_ONE"),
                            ("GL_ONE", "GL_ONE", BAD, "GL_ONE"), ("GL_ONE", "GL_ONE", "GL_ONE", BAD)],
    "glBlendEquation": [(BAD,), ("GL_ONE",), ("GL_LOGIC_OP",)],
    "glBlendEquationSeparate": [(BAD, "GL_FUNC_ADD"), ("GL_FUNC_ADD", "GL_LOGIC_OP")],
    "glLogicOp": [(BAD,), ("GL_FUNC_ADD",), ("GL_ONE",)],
    "glDrawBuffer": [(BAD,), ("GL_FRONT_RIGHT",), ("GL_AUX0",), (0x8CE0,),
                     ("GL_DEPTH",)],
    "glReadBuffer": [(BAD,), ("GL_RIGHT",), ("GL_AUX1",), (0x8CE1,)],
    "glDepthFunc": [(BAD,), ("GL_KEEP",)],
    "glClipPlane": [(BAD, (1, 0, 0, 0)), (0x3008, (1, 0, 0, 0)),
                    ("GL_LIGHT0", (1, 0, 0, 0))],
    "glGetClipPlane": [(0x3008,), (BAD,)],
    "glLineWidth": [(0.0,), (-1.0,)],
    "glPointSize": [(0.0,), (-3.0,)],
    "glPolygonMode": [(BAD, "GL_LINE"), ("GL_FRONT", BAD)],
    "glPointParameterf": [(BAD, 1.0), ("GL_POINT_SIZE_MIN", -1.0), ("GL_POINT_SIZE_MAX", -0.5),
                          ("GL_POINT_FADE_THRESHOLD_SIZE", -2.0),
                          ("GL_POINT_SPRITE_COORD_ORIGIN", float(BAD))],
    "glPointParameteri": [(BAD, 1), ("GL_POINT_SPRITE_COORD_ORIGIN", 0)],
    "glPointParameterfv": [(BAD, (1.0, 0.0, 0.0)), ("GL_POINT_SIZE_MIN", (-1.0,))],
    "glPointParameteriv": [(BAD, (1, 0, 0)), ("GL_POINT_SIZE_MAX", (-4,))],
    "glTexEnvi": [("GL_POINT_SPRITE", "GL_COORD_REPLACE", 2), ("GL_POINT_SPRITE", BAD, 1),
                  ("GL_POINT_SPRITE", "GL_TEXTURE_ENV_MODE", "GL_MODULATE")],
    "glPixelTransferf": [(BAD, 1.0), ("GL_PIXEL_MAP_I_TO_I", 1.0)],
    "glPixelTransferi": [(BAD, 1), ("GL_ZOOM_X", 1)],
    "glPixelMapfv": [(BAD, 1, (0.0,)), ("GL_PIXEL_MAP_I_TO_I", 0, ()),
                     ("GL_PIXEL_MAP_I_TO_R", 3, (0.0, 0.5, 1.0)),
                     ("GL_PIXEL_MAP_S_TO_S", 257, (0.0,) * 257)],
    "glPixelMapuiv": [(BAD, 1, (0,)), ("GL_PIXEL_MAP_I_TO_G", 6, (0,) * 6)],
    "glPixelMapusv": [(BAD, 1, (0,)), ("GL_PIXEL_MAP_R_TO_R", 0, ())],
    "glPixelStorei": [(BAD, 1), ("GL_PACK_ALIGNMENT", 3), ("GL_UNPACK_ROW_LENGTH", -1),
                      ("GL_UNPACK_SKIP_ROWS", -2)],
    "glPixelStoref": [("GL_UNPACK_ALIGNMENT", 0.0), (BAD, 0.0)],
    "glAccum": [(BAD, 1.0), ("GL_LOAD", 1.0)],  # (the pbuffer has no accumulation buffer)
    "glDrawPixels": [(-1, 4, "GL_RGBA", "GL_UNSIGNED_BYTE", IMAGE),
                     (4, 4, BAD, "GL_UNSIGNED_BYTE", IMAGE), (4, 4, "GL_RGBA", BAD, IMAGE),
                     (2, 2, "GL_RGB", "GL_UNSIGNED_SHORT_4_4_4_4", IMAGE),
                     (4, 4, "GL_RGBA", "GL_BITMAP", IMAGE)],
    "glCopyPixels": [(0, 0, -1, 2, "GL_COLOR"), (0, 0, 2, 2, BAD), (0, 0, 2, 2, "GL_RGBA")],
    "glReadPixels": [(0, 0, -1, 2, "GL_RGBA", "GL_FLOAT"), (0, 0, 2, 2, "GL_COLOR_INDEX", "GL_FLOAT"),
                     (0, 0, 2, 2, "GL_RGB", "GL_UNSIGNED_INT_8_8_8_8")],
    # (a negative stride: README's deviations, Mesa stores it with the error)
    "glReadPixelsd": [(1, 1, 2, 1, "GL_GREEN")],  # (GL_DOUBLE is no glReadPixels type)
    "glFogCoordPointer": [(BAD, 0, FOG_COORDS), ("GL_INT", 0, FOG_COORDS)],
    "glClear": [(0x0001,), (0x4000 | 0x8000,)],
    "glPopAttrib": [()], "glPopClientAttrib": [()],  # (underflow: nothing pushed)
}
# Two faults in one call: which error Mesa checks first.
for _func, _grid in {
        "glDrawPixels": [(-1, 4, BAD, "GL_UNSIGNED_BYTE", IMAGE), (-1, 4, "GL_RGB", "GL_BITMAP", IMAGE),
                         (2, -2, "GL_STENCIL_INDEX", "GL_UNSIGNED_SHORT_5_6_5", IMAGE)],
        "glCopyPixels": [(0, 0, -1, 2, BAD), (0, 0, 2, -1, "GL_RGBA")],
        "glPixelMapfv": [(BAD, 0, ()), (BAD, 3, (0.0, 0.5, 1.0)),
                         ("GL_PIXEL_MAP_I_TO_R", 600, (0.0,) * 600)],
        "glStencilFuncSeparate": [(BAD, BAD, 0, 1)],
        "glStencilOpSeparate": [(BAD, BAD, "GL_KEEP", "GL_KEEP")],
        "glFogf": [("GL_FOG_MODE", -1.0)],
        "glAccum": [(BAD, -1.0)], "glBlendFuncSeparate": [(BAD, BAD, BAD, BAD)],
        "glReadPixels": [(0, 0, -1, 2, "GL_COLOR_INDEX", "GL_FLOAT")]}.items():
    BAD_ARGS[_func] = BAD_ARGS[_func] + _grid
del _func, _grid
# Calls that are fine between glBegin and glEnd (GL 2.1 section 2.6.3: the vertex
# attributes, glCallList) or that PyOpenGL or Mesa leave alone there.
INSIDE_BEGIN_OK = {"glFogCoordf", "glFogCoordfv", "glFogCoordd", "glFogCoorddv", "glColor4f"}


def _try(gl, step):
    """The GL error a call raises (or a Python exception's name), else 0."""
    from OpenGL.error import GLError
    try:
        _do(gl, step)
    except (GLError, fixedfunc.GLError) as exc:
        return int(exc.err)
    except (KeyError, ValueError, TypeError) as exc:
        return type(exc).__name__
    return 0


def _bad_steps():
    return [(func, args) for func, grid in BAD_ARGS.items() for args in grid]


def _good_steps():
    """One good call of each function of the tables, for glBegin/glEnd."""
    seen = {}
    for steps in GROUPS.values():
        for step in steps[0] + steps[1]:
            seen.setdefault(step[0], step)
    for step in IMMEDIATE:
        seen.setdefault(step[0], step)
    for func, grid in BAD_ARGS.items():
        seen.setdefault(func, (func, grid[0]))
    return [seen[f] for f in sorted(seen)]


def test_invalid_arguments_give_mesas_errors_and_change_nothing(backend):
    """Each bad call: Mesa's error (raised, ERROR_CHECKING on), and then every
    query still Mesa's (set to SET_A first, so that a change shows)."""
    def errors(gl):
        _prologue(gl)
        _apply(gl, 0)
        before = snapshot(gl, ("glGetIntegerv", "glGetFloatv"))
        codes = [_try(gl, step) for step in _bad_steps()]
        return codes, before, snapshot(gl, ("glGetIntegerv", "glGetFloatv"))
    (codes, before, after), actual = both(errors, backend)
    missed = [(step, code) for step, code in zip(_bad_steps(), codes) if not code]
    assert not missed, f"not errors on Mesa: {missed}"
    diff = [(step, e, a) for step, e, a in zip(_bad_steps(), codes, actual[0]) if e != a]
    assert not diff, "errors differ (call, Mesa, fixedfunc):\n" + "\n".join(map(str, diff))
    # (PyOpenGL's image calls set the pixel store before GL sees them)
    assert_same({k: v for k, v in before.items() if "PACK_" not in k[0]},
                {k: v for k, v in after.items() if "PACK_" not in k[0]}, "Mesa changed")
    assert_same(after, actual[2], "after the bad calls")


def test_invalid_arguments_with_error_checking_off(backend):
    """The same grid with fixedfunc.ERROR_CHECKING off: nothing raised, each
    error recorded for glGetError (Mesa's codes from the checked run)."""
    def errors(gl):
        _prologue(gl)
        _apply(gl, 0)
        return [_try(gl, step) for step in _bad_steps()], snapshot(gl, ("glGetIntegerv",))
    expected, _ = both(errors, backend)

    def unchecked(gl, glu):
        _mirror_pbuffer()
        _prologue(gl)
        _apply(gl, 0)
        out = []
        fixedfunc.ERROR_CHECKING = False
        try:
            for step in _bad_steps():
                raised = _try(gl, step)
                out.append(raised or gl.glGetError())
            assert gl.glGetError() == 0
            state = snapshot(gl, ("glGetIntegerv",))
            inside = {}
            for step in _good_steps():  # (test_each_call_inside_begin_end: Mesa's)
                gl.glBegin(gl.GL_POINTS)
                _do(gl, step)
                gl.glEnd()
                inside[step[0]] = gl.glGetError()
            assert inside == {step[0]: 0 if step[0] in INSIDE_BEGIN_OK else 0x0502
                              for step in _good_steps()}
        finally:
            fixedfunc.ERROR_CHECKING = True
        return out, state
    codes, state = testing.run_fixedfunc(unchecked, backend)
    diff = [(step, e, a) for step, e, a in zip(_bad_steps(), expected[0], codes) if e != a]
    assert not diff, "errors differ (call, Mesa, fixedfunc):\n" + "\n".join(map(str, diff))
    assert_same(expected[1], state, "after the unchecked bad calls")


def test_each_call_inside_begin_end(backend):
    """Between glBegin and glEnd every call of the tables but the vertex
    attributes is GL_INVALID_OPERATION, raised at glEnd as PyOpenGL does,
    and changes nothing."""
    def inside(gl):
        _prologue(gl)
        out = {}
        for step in _good_steps():
            gl.glBegin(gl.GL_POINTS)
            at_call = _try(gl, step)
            at_end = _try(gl, ("glEnd", ()))
            out[step[0]] = (at_call, at_end)
            # compiled, then called between glBegin and glEnd
            gl.glNewList(1, gl.GL_COMPILE)
            _try(gl, step)
            gl.glEndList()
            gl.glBegin(gl.GL_POINTS)
            gl.glCallList(1)
            out[step[0], "listed"] = _try(gl, ("glEnd", ()))
        out["state"] = snapshot(gl, ("glGetIntegerv", "glGetFloatv"))
        return out
    expected, actual = both(inside, backend)
    expected = dict(expected)
    state = expected.pop("state")
    assert_same(state, actual.pop("state"), "after the calls inside glBegin/glEnd")
    assert expected == actual
    assert {f for f, codes in expected.items() if codes == (0, 0x0502)} == \
        {f for f in expected if isinstance(f, str)} - INSIDE_BEGIN_OK


def test_invalid_arguments_compiled_report_when_called(backend):
    """A bad call compiled into a list (each its own): the error where Mesa
    gives it, at the compile (dlist.c checks a few there, and executes the
    immediate calls) or at glCallList; the state after all of them is Mesa's."""
    def listed(gl):
        _prologue(gl)
        _apply(gl, 0)
        out = []
        for step in _bad_steps():
            gl.glNewList(1, gl.GL_COMPILE)
            at_compile = _try(gl, step)
            at_end = _try(gl, ("glEndList", ()))
            out.append((at_compile, at_end, _try(gl, ("glCallList", (1,)))))
        return out, snapshot(gl, ("glGetIntegerv", "glGetFloatv"))
    expected, actual = both(listed, backend)
    diff = [(step, e, a) for step, e, a in zip(_bad_steps(), expected[0], actual[0]) if e != a]
    assert not diff, "errors differ (call, Mesa, fixedfunc):\n" + "\n".join(map(str, diff))
    assert all(any(codes) for codes in expected[0])
    assert_same(expected[1], actual[1], "after the compiled bad calls")


# -- the drawing calls in lists ------------------------------------------------------------------
_RGBA = np.arange(64, dtype=np.uint8).reshape(4, 4, 4) * 3
# Each draws into a 16 x 16 frame, one after the other: the frame must not
# change at GL_COMPILE and must be Mesa's after glCallList.
DRAWS = [
    ("glClearColor", (0.25, 0.5, 0.75, 1.0)),
    ("glClear", (0x4000 | 0x0100 | 0x0400 | 0x0200,)),  # (COLOR, DEPTH, STENCIL and ACCUM)
    ("glDrawPixels", (4, 4, "GL_RGBA", "GL_UNSIGNED_BYTE", _RGBA.tobytes())),
    ("glDrawPixelsub", ("GL_RGBA", _RGBA)),
    ("glDrawPixelsus", ("GL_RGB", (_RGBA[..., :3].astype(np.uint16) * 257))),
    ("glDrawPixelsui", ("GL_LUMINANCE", _RGBA[..., 0].astype(np.uint32) * 16843009)),
    ("glDrawPixelsb", ("GL_RED", (_RGBA[..., 1] // 2).astype(np.int8))),
    ("glDrawPixelss", ("GL_GREEN", _RGBA[..., 2].astype(np.int16) * 128)),
    ("glDrawPixelsi", ("GL_BLUE", _RGBA[..., 3].astype(np.int32) * 2 ** 23)),
    ("glDrawPixelsf", ("GL_LUMINANCE_ALPHA", _RGBA[..., :2].astype(np.float32) / 255)),
    ("glCopyPixels", (0, 0, 6, 6, "GL_COLOR")),
    ("glAccum", ("GL_LOAD", 1.0)),  # (GL_INVALID_OPERATION when called: no accumulation buffer)
]


def test_drawing_calls_compiled_and_called(backend):
    def draws(gl):
        _prologue(gl)
        out = {}
        for i, step in enumerate(DRAWS):
            gl.glWindowPos2i(1 + i, 2 + i // 2)
            frame = gl.glReadPixels(0, 0, 16, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
            gl.glNewList(1, gl.GL_COMPILE)
            _do(gl, step)
            gl.glEndList()
            compiled = gl.glReadPixels(0, 0, 16, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
            out[i, "compile"] = (compiled == frame, gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION),
                                 gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE))
            out[i, "error"] = _try(gl, ("glCallList", (1,)))
            out[i, "called"] = np.frombuffer(
                gl.glReadPixels(0, 0, 16, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
            out[i, "changed"] = out[i, "called"].tobytes() != frame
            gl.glNewList(1, gl.GL_COMPILE_AND_EXECUTE)
            out[i, "executed error"] = _try(gl, step)
            gl.glEndList()
            out[i, "compiled and executed"] = np.frombuffer(
                gl.glReadPixels(0, 0, 16, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
        return out
    expected, actual = both(draws, backend)
    for key in expected:
        assert_same({key: expected[key]}, {key: actual[key]}, key)
    assert all(expected[i, "compile"][0] for i in range(len(DRAWS)))
    assert [i for i in range(len(DRAWS)) if not expected[i, "changed"]] == [0, len(DRAWS) - 1]


# -- the tables cover the surface ---------------------------------------------------------------
# The calls of gl.py that set or read issue 11's state.
GL_PY_CALLS = {
    "glEnable", "glDisable", "glIsEnabled", "glHint", "glDepthFunc", "glDepthMask", "glDepthRange",
    "glClearDepth", "glBlendFunc", "glColorMask", "glIndexMask", "glClearIndex", "glClearStencil",
    "glClearColor", "glClear", "glPointSize", "glLineWidth", "glPolygonMode", "glPixelStorei",
    "glPixelStoref", "glTexEnvi", "glTexEnviv", "glTexEnvf", "glGetTexEnviv", "glGetTexEnvfv",
    "glEnableClientState", "glDisableClientState", "glWindowPos2i", "glGetBooleanv",
    "glGetIntegerv", "glGetFloatv", "glGetDoublev", "glMatrixMode", "glPopAttrib",
    "glPopClientAttrib", "glColor4f", "glRasterPos2f", "glRasterPos3f", "glRasterPos4f",
    "glWindowPos3f",
}
# What snapshot() reads with (besides the four glGets and glIsEnabled).
SNAPSHOT_CALLS = {"glGetClipPlane", "glGetPolygonStipple", "glGetPixelMapfv", "glGetPixelMapuiv",
                  "glGetPixelMapusv", "glGetTexEnviv", "glGetTexEnvfv", "glActiveTexture",
                  "glWindowPos2i"} | set(GETTERS) | {"glIsEnabled"}


def test_the_tables_cover_every_call_of_issue_11():
    """Every public gl function of the issue's modules, and the gl.py calls
    of its state, is in a table above: no more, no less."""
    wanted = set(GL_PY_CALLS)
    for module in (foggl, fragmentgl, rastgl, clip, pixelrect):
        wanted |= {n for n in module.__all__ if n.startswith("gl")}
    covered = {step[0] for steps in GROUPS.values() for step in steps[0] + steps[1]}
    covered |= {step[0] for step in IMMEDIATE + DRAWS} | set(BAD_ARGS) | SNAPSHOT_CALLS
    assert wanted - covered == set()
    assert covered - wanted <= {"glActiveTexture"}


# (unpack store, the bytes it makes GL read: rows of 4 bytes or of the row
# length, padded to the alignment, after the skipped rows and pixels)
STIPPLE_STORES = [((), 128), ((("GL_UNPACK_ROW_LENGTH", 40),), 31 * 8 + 4),
                  ((("GL_UNPACK_SKIP_ROWS", 1),), 32 * 4 + 4),
                  ((("GL_UNPACK_SKIP_PIXELS", 3), ("GL_UNPACK_ALIGNMENT", 1)), 31 * 4 + 5)]


@pytest.mark.parametrize("store, need", STIPPLE_STORES)
def test_an_undersized_stipple_raises_and_changes_nothing(backend, store, need):
    """Mesa (through PyOpenGL, which does not size it) reads past a short
    pattern; fixedfunc raises ValueError first, also when compiling, and
    takes one of the exact size the store asks for."""
    def fn(gl, glu):
        for pname, value in store:
            gl.glPixelStorei(getattr(gl, pname), value)
        gl.glPolygonStipple(STIPPLE_A * 3)
        before = snapshot(gl, ("glGetIntegerv",))
        raised = []
        for mode in (None, gl.GL_COMPILE):
            if mode:
                gl.glNewList(1, mode)
            for data in (bytes(need - 1), np.zeros(need - 1, np.uint8), [0] * (need - 1)):
                with pytest.raises(ValueError, match=f"glPolygonStipple.*{need} bytes"):
                    gl.glPolygonStipple(data)
                raised.append(True)
            if mode:
                gl.glEndList()
                gl.glCallList(1)
        assert gl.glGetError() == 0
        assert_same(before, snapshot(gl, ("glGetIntegerv",)), "after the refused patterns")
        gl.glPolygonStipple(bytes(need))
        return np.asarray(gl.glGetPolygonStipple()).any(), len(raised)
    assert testing.run_fixedfunc(fn, backend) == (False, 6)


# -- every valid enum of each call -------------------------------------------------------------
FUNCS = ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL",
         "GL_ALWAYS"]
STENCIL_OPS = ["GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT",
               "GL_INCR_WRAP", "GL_DECR_WRAP"]
FACTORS = ["GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
           "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
           "GL_ONE_MINUS_DST_ALPHA", "GL_CONSTANT_COLOR", "GL_ONE_MINUS_CONSTANT_COLOR",
           "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA", "GL_SRC_ALPHA_SATURATE"]
EQUATIONS = ["GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN", "GL_MAX"]
LOGIC_OPS = ["GL_CLEAR", "GL_AND", "GL_AND_REVERSE", "GL_COPY", "GL_AND_INVERTED", "GL_NOOP",
             "GL_XOR", "GL_OR", "GL_NOR", "GL_EQUIV", "GL_INVERT", "GL_OR_REVERSE",
             "GL_COPY_INVERTED", "GL_OR_INVERTED", "GL_NAND", "GL_SET"]
HINTS = ["GL_FOG_HINT", "GL_POINT_SMOOTH_HINT", "GL_LINE_SMOOTH_HINT", "GL_POLYGON_SMOOTH_HINT"]
TRANSFER = ["GL_MAP_COLOR", "GL_MAP_STENCIL", "GL_INDEX_SHIFT", "GL_INDEX_OFFSET", "GL_RED_SCALE",
            "GL_RED_BIAS", "GL_GREEN_SCALE", "GL_GREEN_BIAS", "GL_BLUE_SCALE", "GL_BLUE_BIAS",
            "GL_ALPHA_SCALE", "GL_ALPHA_BIAS", "GL_DEPTH_SCALE", "GL_DEPTH_BIAS"]
STORE = [f"GL_{side}_{name}" for side in ("PACK", "UNPACK") for name in (
    "SWAP_BYTES", "LSB_FIRST", "ROW_LENGTH", "IMAGE_HEIGHT", "SKIP_PIXELS", "SKIP_ROWS",
    "SKIP_IMAGES", "ALIGNMENT")]
VALID = (
    [("glAlphaFunc", (f, 0.25 * i - 0.5)) for i, f in enumerate(FUNCS)]
    + [("glDepthFunc", (f,)) for f in FUNCS]
    + [("glStencilFunc", (f, i * 40 - 20, 0xFF >> i)) for i, f in enumerate(FUNCS)]
    + [("glStencilFuncSeparate", (face, f, 3, 7)) for face in ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")
       for f in FUNCS[::3]]
    + [("glStencilOp", (op, STENCIL_OPS[i - 1], STENCIL_OPS[i - 2])) for i, op in enumerate(STENCIL_OPS)]
    + [("glStencilOpSeparate", (face, op, op, op)) for face in ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")
       for op in STENCIL_OPS[::3]]
    + [("glStencilMaskSeparate", (face, m)) for face, m in (("GL_FRONT", 5), ("GL_BACK", 6),
                                                           ("GL_FRONT_AND_BACK", 0x100))]
    + [("glBlendFunc", (f, FACTORS[i - 3])) for i, f in enumerate(FACTORS)]
    + [("glBlendFuncSeparate", (FACTORS[i - 1], f, FACTORS[i - 5], FACTORS[i - 7]))
       for i, f in enumerate(FACTORS)]
    + [("glBlendEquation", (e,)) for e in EQUATIONS]
    + [("glBlendEquationSeparate", (e, EQUATIONS[i - 2])) for i, e in enumerate(EQUATIONS)]
    + [("glLogicOp", (op,)) for op in LOGIC_OPS]
    + [("glHint", (h, m)) for h in HINTS for m in ("GL_FASTEST", "GL_NICEST", "GL_DONT_CARE")]
    + [("glFogi", ("GL_FOG_MODE", m)) for m in ("GL_LINEAR", "GL_EXP", "GL_EXP2")]
    + [("glFogi", ("GL_FOG_COORD_SRC", m)) for m in ("GL_FOG_COORD", "GL_FRAGMENT_DEPTH")]
    + [("glFogf", ("GL_FOG_DISTANCE_MODE_NV", m)) for m in ("GL_EYE_RADIAL_NV", "GL_EYE_PLANE",
                                                             "GL_EYE_PLANE_ABSOLUTE_NV")]
    + [("glPolygonMode", (face, m)) for face in ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")
       for m in ("GL_POINT", "GL_LINE", "GL_FILL")]
    + [("glPointParameteri", ("GL_POINT_SPRITE_COORD_ORIGIN", o)) for o in ("GL_LOWER_LEFT",
                                                                           "GL_UPPER_LEFT")]
    + [("glDrawBuffer", (b,)) for b in ("GL_FRONT", "GL_FRONT_LEFT", "GL_LEFT", "GL_BACK",
                                        "GL_BACK_LEFT", "GL_FRONT_AND_BACK", "GL_NONE")]
    + [("glReadBuffer", (b,)) for b in ("GL_FRONT", "GL_FRONT_LEFT", "GL_LEFT", "GL_BACK",
                                        "GL_BACK_LEFT", "GL_NONE", "GL_FRONT_AND_BACK")]
    + [("glPixelTransferf", (p, 1.75 - i)) for i, p in enumerate(TRANSFER)]
    + [("glPixelTransferi", (p, 3 - i)) for i, p in enumerate(TRANSFER)]
    + [("glPixelStorei", (p, 2)) for p in STORE] + [("glPixelStoref", (p, 8.4)) for p in STORE]
    + [("glPixelStorei", (p, 1)) for p in STORE]
    + [("glPixelZoom", (z, -z)) for z in (0.0, 1e-3, 3.7, -250.0)]
    + [("glLineStipple", (f, p)) for f, p in ((-3, 1), (1, -1), (256, 0xFFFF), (257, 0x10000))]
    + [("glLineWidth", (w,)) for w in (0.01, 1.0, 10.5, 1e6)]
    + [("glPointSize", (w,)) for w in (0.01, 63.5, 1e6)]
    + [("glSampleCoverage", (v, i % 2)) for i, v in enumerate((-1.0, 0.5, 2.0))]
    + [("glPolygonOffset", (f, u)) for f, u in ((0.5, 0.25), (-1e9, 1e9))]
    + [("glClearAccum", (-2.0, 0.3, 0.6, 2.0)), ("glClearDepth", (2.0,)), ("glClearStencil", (2 ** 31 - 1,)),
       ("glDepthRange", (-1.0, 0.5)), ("glBlendColor", (2.0, -1.0, 0.5, 0.25))]
)
# NaN and infinities: what each check (an error where Mesa gives one) and clamp makes of them.
NOT_FINITE = (
    [(func, args) for x in (float("nan"), float("inf"), -float("inf")) for func, args in (
        ("glFogf", ("GL_FOG_DENSITY", x)), ("glFogf", ("GL_FOG_START", x)),
        ("glFogfv", ("GL_FOG_COLOR", (x, 0.5, x, 1.0))), ("glAlphaFunc", ("GL_LESS", x)),
        ("glLineWidth", (x,)), ("glPointSize", (x,)), ("glPolygonOffset", (x, x)),
        ("glPointParameterf", ("GL_POINT_SIZE_MIN", x)),
        ("glPointParameterf", ("GL_POINT_SIZE_MAX", x)),
        ("glPointParameterf", ("GL_POINT_FADE_THRESHOLD_SIZE", x)),
        ("glPointParameterfv", ("GL_POINT_DISTANCE_ATTENUATION", (x, 1.0, x))),
        ("glSampleCoverage", (x, 0)), ("glPixelZoom", (x, x)), ("glClearAccum", (x, x, 0.5, x)),
        ("glBlendColor", (x, 0.5, x, 1.0)), ("glClearDepth", (x,)), ("glDepthRange", (x, 0.5)),
        ("glPixelTransferf", ("GL_RED_SCALE", x)), ("glPixelTransferf", ("GL_INDEX_SHIFT", x)),
        ("glPixelTransferf", ("GL_INDEX_OFFSET", x)), ("glFogf", ("GL_FOG_INDEX", x)),
        ("glClipPlane", ("GL_CLIP_PLANE3", (x, 1.0, 0.0, x))), ("glClearColor", (x, 0.5, x, 1.0)))
     if not (func in ("glLineWidth", "glPointSize") and x != x)]  # (NaN: test_nan_width_and_size)
)


def test_every_valid_value_is_taken_and_read_back_as_mesa(backend):
    """Each call with each of its valid enums (and values at the edges):
    no error, and the queries of the issue's state read back as Mesa's."""
    def sweep(gl):
        _prologue(gl)
        out = []
        for step in VALID + NOT_FINITE:
            out.append((_try(gl, step), snapshot_small(gl)))
        return out
    expected, actual = both(sweep, backend)
    assert [code for code, _ in expected[:len(VALID)]] == [0] * len(VALID)
    for step, (e_code, e), (a_code, a) in zip(VALID + NOT_FINITE, expected, actual):
        assert a_code == e_code, step
        assert_same(e, a, step)


def snapshot_small(gl):
    """glGetFloatv of the pnames fixedfunc's issue-11 modules answer (exact for
    their enums and integers; the conversions are test_every_query's)."""
    return {name: gl.glGetFloatv(_arg(gl, name)) for name in ISSUE_PNAMES}


def _issue_pnames():
    from fixedfunc import fog, fragment, pixelrect as pr, rasterization, raster
    names = []
    for name in PNAMES:
        kind, getter = queries.TABLE[int(_arg(fixedfunc.gl, name))]
        module = getattr(getter, "__module__", "")
        if module in (fog.__name__, fragment.__name__, pr.__name__, rasterization.__name__,
                      raster.__name__) or name in (
                "GL_DEPTH_FUNC", "GL_POLYGON_MODE", "GL_COLOR_CLEAR_VALUE", "GL_POINT_SIZE", "GL_LINE_WIDTH",
                "GL_DEPTH_RANGE", "GL_DEPTH_CLEAR_VALUE", "GL_STENCIL_CLEAR_VALUE",
                "GL_FOG_HINT", "GL_POINT_SMOOTH_HINT", "GL_LINE_SMOOTH_HINT",
                "GL_POLYGON_SMOOTH_HINT"):
            names.append(name)
    return names


ISSUE_PNAMES = _issue_pnames()


def test_booleans_other_than_0_and_1(backend):
    """A deviation: Mesa stores glDepthMask's and glSampleCoverage's
    GLboolean as given and reports 2 as 2, even through glGetBooleanv;
    fixedfunc stores GL_TRUE (section 6.1.2: true reads back as 1), as
    Mesa does for glColorMask."""
    def fn(gl, glu):
        gl.glDepthMask(2)
        gl.glSampleCoverage(0.5, 3)
        gl.glColorMask(2, 0, 255, 1)
        return [np.asarray(g(p)).tolist() for p in (gl.GL_DEPTH_WRITEMASK, gl.GL_SAMPLE_COVERAGE_INVERT,
                                                     gl.GL_COLOR_WRITEMASK)
                for g in (gl.glGetBooleanv, gl.glGetIntegerv)]
    assert testing.run_mesa(fn)[:4] == [2, 2, 3, 3]
    assert testing.run_fixedfunc(fn, backend) == [1, 1, 1, 1] + testing.run_mesa(fn)[4:]


def test_every_query_on_a_multisampled_context(backend):
    """GL_SAMPLE_BUFFERS, GL_SAMPLES and the rest on a 4-sample context."""
    from fixedfunc import backends, gl
    from fixedfunc.context import Context

    def fn(gl, glu=None):
        _apply(gl, 0)
        return snapshot(gl)
    backends._switch_to(None)
    expected = testing.mesa().run(fn, 16, 16, samples=4)
    ctx = Context(16, 16, backend=backend, samples=4)
    try:
        with ctx:
            _mirror_pbuffer()
            actual = fn(gl)
    finally:
        ctx.release()
    assert expected["GL_SAMPLES", "glGetIntegerv"] == 4
    assert_same(expected, actual, "4 samples")


# -- argument forms ---------------------------------------------------------------------------
def _forms(gl):
    """PyOpenGL's forms of a 4-vector (the short ones only where GL reads no more)."""
    return {"list": [0.25, -0.5, 0.75, 2.0], "tuple_int": (1, 0, -1, 3),
            "np64": np.array([0.25, -0.5, 0.75, 2.0]), "np32": np.array([0.5, 0.25, 1.5, -1], np.float32),
            "npint": np.array([3, 1, 0, 2]), "np2x2": np.array([[0.25, 0.5], [0.75, 1.0]]),
            "np1x4": np.array([[0.125, 0.5, 0.75, 0.25]]), "f4": gl.GLfloat_4(0.5, 0.25, 0.125, 1),
            "d4": gl.GLdouble_4(0.5, -0.25, 0.125, 1), "i4": (gl.GLint * 4)(1, 2, 3, 2 ** 30),
            "list5": [0.1, 0.2, 0.3, 0.4, 0.5]}


FORM_CALLS = [
    ("glFogfv", ("GL_FOG_COLOR",), "GL_FOG_COLOR"), ("glFogiv", ("GL_FOG_COLOR",), "GL_FOG_COLOR"),
    ("glFogfv", ("GL_FOG_DENSITY",), "GL_FOG_DENSITY"),
    ("glFogiv", ("GL_FOG_START",), "GL_FOG_START"),
    ("glClipPlane", ("GL_CLIP_PLANE2",), ("clip", 2)),
    ("glPointParameterfv", ("GL_POINT_DISTANCE_ATTENUATION",), "GL_POINT_DISTANCE_ATTENUATION"),
    ("glPointParameteriv", ("GL_POINT_DISTANCE_ATTENUATION",), "GL_POINT_DISTANCE_ATTENUATION"),
    ("glPointParameterfv", ("GL_POINT_SIZE_MAX",), "GL_POINT_SIZE_MAX"),
    ("glPixelMapfv", ("GL_PIXEL_MAP_I_TO_R", 4), ("GL_PIXEL_MAP_I_TO_R", "glGetPixelMapfv")),
    ("glPixelMapuiv", ("GL_PIXEL_MAP_I_TO_I", 4), ("GL_PIXEL_MAP_I_TO_I", "glGetPixelMapuiv")),
    ("glPixelMapusv", ("GL_PIXEL_MAP_S_TO_S", 2), ("GL_PIXEL_MAP_S_TO_S", "glGetPixelMapusv")),
]


def _read(gl, read):
    """A FORM_CALLS state: a pname through the four glGets, a clip plane, a pixel map."""
    if isinstance(read, str):
        return tuple(getattr(gl, g)(_arg(gl, read)) for g in GETTERS)
    if read[0] == "clip":
        return gl.glGetClipPlane(gl.GL_CLIP_PLANE0 + read[1])
    return getattr(gl, read[1])(_arg(gl, read[0]))


# the ctypes form whose element type is the call's (by the name's end)
CTYPES_FORM = {"ane": "d4", "gfv": "f4", "rfv": "f4", "pfv": "f4", "giv": "i4", "riv": "i4",
               "uiv": "i4"}


def test_vector_calls_take_pyopengls_forms(backend):
    """Each vector call of the issue with every form PyOpenGL takes: what
    it raises, or the state it leaves (read back with every getter)."""
    from test_pyopengl_surface import _outcome, _same_outcomes

    def forms(gl):
        out = {}
        for func, head, read in FORM_CALLS:
            for label, arg in _forms(gl).items():
                if label in ("f4", "d4", "i4") and label != CTYPES_FORM.get(func[-3:]):
                    # A ctypes array of another element type: PyOpenGL refuses
                    # it where it wants doubles and hands GL its bytes
                    # otherwise; fixedfunc reads its values (as for glColor3dv:
                    # test_pyopengl_surface.py).
                    continue
                out[func, head, label] = _outcome(
                    lambda: getattr(gl, func)(*[_arg(gl, a) for a in head], arg))
                out[func, head, label, "state"] = _read(gl, read)
        return out
    expected, actual = both(forms, backend)
    _same_outcomes({k: v for k, v in expected.items() if k[-1] != "state"},
                   {k: v for k, v in actual.items() if k[-1] != "state"})
    assert_same({k: v for k, v in expected.items() if k[-1] == "state"},
                {k: v for k, v in actual.items() if k[-1] == "state"}, "forms")


def test_output_arrays_are_pyopengls(backend):
    """The getters' optional output array: handed back itself (filled) when
    it has the type, a converted copy otherwise, PyOpenGL's TypeError where
    the copy would be smaller, the element of a one-value result."""
    import ctypes

    def outputs(gl):
        _apply(gl, 0)
        arrays = {"f4": lambda n: np.zeros(n, np.float32), "f8": lambda n: np.zeros(n),
                  "i4": lambda n: np.zeros(n, np.int32), "u1": lambda n: np.zeros(n, np.uint8),
                  "cf": lambda n: (ctypes.c_float * n)(), "cd": lambda n: (ctypes.c_double * n)(),
                  "ci": lambda n: (ctypes.c_int * n)(), "list": lambda n: [0] * n,
                  "2d": lambda n: np.zeros((1, n), np.float32)}
        calls = [("glGetFloatv", ("GL_FOG_COLOR",), 4), ("glGetFloatv", ("GL_FOG_DENSITY",), 1),
                 ("glGetIntegerv", ("GL_SCISSOR_BOX",), 4), ("glGetIntegerv", ("GL_FOG_MODE",), 1),
                 ("glGetBooleanv", ("GL_COLOR_WRITEMASK",), 4), ("glGetDoublev", ("GL_ZOOM_X",), 1),
                 ("glGetClipPlane", ("GL_CLIP_PLANE1",), 4), ("glGetPolygonStipple", (), 128),
                 ("glGetPixelMapfv", ("GL_PIXEL_MAP_I_TO_R",), 4),
                 ("glGetPixelMapuiv", ("GL_PIXEL_MAP_I_TO_I",), 3),
                 ("glGetPixelMapusv", ("GL_PIXEL_MAP_A_TO_A",), 2),
                 ("glGetTexEnviv", ("GL_POINT_SPRITE", "GL_COORD_REPLACE"), 1)]
        # PyOpenGL hands a ctypes array's address to GL whatever it holds (and
        # the pixel-map and stipple getters any array's): only their own
        # types there, lest Mesa write past a smaller one.
        own = {"glGetPolygonStipple": ("u1",), "glGetPixelMapfv": ("f4", "cf", "2d"),
               "glGetPixelMapuiv": ("ci",), "glGetPixelMapusv": ()}
        ctype = {"glGetFloatv": "cf", "glGetIntegerv": "ci", "glGetDoublev": "cd",
                 "glGetClipPlane": "cd", "glGetTexEnviv": "ci"}
        out = {}
        for func, head, n in calls:
            for label, make in arrays.items():
                if func in own and label not in own[func]:
                    continue
                if label in ("cf", "cd", "ci") and func not in own and ctype.get(func) != label:
                    continue
                given = make(n)
                try:
                    got = getattr(gl, func)(*[_arg(gl, a) for a in head], given)
                except (TypeError, ValueError) as exc:
                    out[func, head, label] = type(exc).__name__
                    continue
                out[func, head, label] = (got is given, type(got).__name__, np.shape(got),
                                          np.asarray(got).dtype.str, np.asarray(got).tolist(),
                                          np.asarray(given).tolist())
        return out
    expected, actual = both(outputs, backend)
    wrong = [(k, expected[k], actual[k]) for k in expected if expected[k] != actual[k]]
    assert not wrong, "\n".join(map(str, wrong))


def test_nan_width_and_size(backend):
    """A deviation: Mesa's glLineWidth and glPointSize check "<= 0", which a
    NaN passes, and store it; fixedfunc gives GL_INVALID_VALUE (section
    3.4: not positive) and keeps the width and size."""
    def fn(gl, glu):
        out = []
        for func, pname in (("glLineWidth", gl.GL_LINE_WIDTH), ("glPointSize", gl.GL_POINT_SIZE)):
            out.append((_try(gl, (func, (float("nan"),))), float(gl.glGetFloatv(pname))))
        return out
    assert [code for code, _ in testing.run_mesa(fn)] == [0, 0]
    assert testing.run_fixedfunc(fn, backend) == [(0x0501, 1.0), (0x0501, 1.0)]


def test_compiled_clip_planes_take_the_modelview_of_the_call(backend):
    """A compiled glClipPlane is transformed by the inverse of the modelview
    current when the list runs, not when it was compiled."""
    def planes(gl):
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 2.0, -0.5, 0.25))
        gl.glClipPlane(NV["GL_CLIP_PLANE7"], (0.0, -1.0, 3.0, 1.0))
        gl.glEndList()
        out = []
        for move in ((0, 0, 0), (1, -2, 0.5), (-3, 0.25, 2)):
            gl.glPushMatrix()
            gl.glTranslatef(*move)
            gl.glRotatef(sum(move) * 10, 0.2, 1, 0.3)
            gl.glCallList(1)
            gl.glPopMatrix()
            out.append((gl.glGetClipPlane(gl.GL_CLIP_PLANE0), gl.glGetClipPlane(NV["GL_CLIP_PLANE7"])))
        return out
    expected, actual = both(planes, backend)
    assert_same(dict(enumerate(expected)), dict(enumerate(actual)), "planes")
    assert not np.array_equal(expected[1][0], expected[2][0])
