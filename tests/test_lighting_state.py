"""Lighting state: queries, errors and the attribute stack, against Mesa."""
import numpy as np
import pytest

import fixedfunc
from fixedfunc import testing

from test_queries import _snapshot, assert_same_values

LIGHT_PNAMES = ["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION",
                "GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION",
                "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION"]
MATERIAL_PNAMES = ["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_SHININESS",
                   "GL_COLOR_INDEXES"]
LIGHTING_PNAMES = ["GL_LIGHT_MODEL_AMBIENT", "GL_LIGHT_MODEL_LOCAL_VIEWER",
                   "GL_LIGHT_MODEL_TWO_SIDE", "GL_LIGHT_MODEL_COLOR_CONTROL",
                   "GL_COLOR_MATERIAL_FACE", "GL_COLOR_MATERIAL_PARAMETER", "GL_LIGHTING",
                   "GL_COLOR_MATERIAL", "GL_NORMALIZE", "GL_RESCALE_NORMAL", "GL_SHADE_MODEL",
                   "GL_MAX_LIGHTS"] + [f"GL_LIGHT{i}" for i in range(8)]


def lighting_snapshot(gl, glu=None):
    out = _snapshot(gl, pnames=LIGHTING_PNAMES)
    for i in range(8):
        for p in LIGHT_PNAMES:
            out[(i, p, "fv")] = gl.glGetLightfv(gl.GL_LIGHT0 + i, getattr(gl, p))
            out[(i, p, "iv")] = gl.glGetLightiv(gl.GL_LIGHT0 + i, getattr(gl, p))
    for face in ("GL_FRONT", "GL_BACK"):
        for p in MATERIAL_PNAMES:
            out[(face, p, "fv")] = gl.glGetMaterialfv(getattr(gl, face), getattr(gl, p))
            out[(face, p, "iv")] = gl.glGetMaterialiv(getattr(gl, face), getattr(gl, p))
    for i in range(8):
        out[("enabled", i)] = np.uint8(gl.glIsEnabled(gl.GL_LIGHT0 + i))
    return out


def _both(fn, backend):
    return testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)


def test_defaults(backend):
    assert_same_values(*_both(lighting_snapshot, backend))


def _set_lighting(gl, glu):
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.5, -1.5, 2.0)
    gl.glRotatef(30, 0.2, 1.0, 0.3)
    gl.glScalef(1.5, 0.5, 2.0)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [1.6, -2.5, 3.4, 1.0])   # transformed now
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_POSITION, [0.3, 0.4, 0.5, 0.0])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, [0.6, -0.5, -2.7])  # by the 3x3
    gl.glLoadIdentity()  # later changes do not move them
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_AMBIENT, [0.5, 0.25, -0.3, 1.7])
    gl.glLightiv(gl.GL_LIGHT3, gl.GL_DIFFUSE, [2 ** 30, -2 ** 31, 2 ** 31 - 1, 0])
    gl.glLighti(gl.GL_LIGHT4, gl.GL_SPOT_EXPONENT, 17)
    gl.glLightf(gl.GL_LIGHT4, gl.GL_SPOT_CUTOFF, 45.7)
    gl.glLightf(gl.GL_LIGHT5, gl.GL_AMBIENT, 0.5)  # one value: (0.5, 0, 0, 0), as Mesa
    gl.glLightf(gl.GL_LIGHT6, gl.GL_CONSTANT_ATTENUATION, 2.5)
    gl.glLightf(gl.GL_LIGHT6, gl.GL_LINEAR_ATTENUATION, 0.6)
    gl.glLightf(gl.GL_LIGHT6, gl.GL_QUADRATIC_ATTENUATION, 0.25)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.1, 0.2, 0.3, 0.4])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 5)
    gl.glLightModelf(gl.GL_LIGHT_MODEL_TWO_SIDE, 0.5)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [0.3, -0.2, 1.5, 0.5])
    gl.glMaterialiv(gl.GL_BACK, gl.GL_SPECULAR, [2 ** 30, 0, -2 ** 30, 2 ** 31 - 1])
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 12.6)
    gl.glMateriali(gl.GL_BACK, gl.GL_SHININESS, 7)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, [0.9, 0.8, 0.7, 0.6])
    gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, [0.05, 0.1, 0.15, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_COLOR_INDEXES, [1.0, 2.5, 3.0])
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT3)
    gl.glEnable(gl.GL_LIGHT7)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glShadeModel(gl.GL_FLAT)


def test_values_after_setting(backend):
    def fn(gl, glu):
        _set_lighting(gl, glu)
        return lighting_snapshot(gl)
    assert_same_values(*_both(fn, backend))


def test_color_material_tracking_is_visible_in_queries(backend):
    def fn(gl, glu):
        out = {}
        gl.glColor4f(0.1, 0.2, 0.3, 0.4)
        gl.glColorMaterial(gl.GL_BACK, gl.GL_SPECULAR)
        gl.glEnable(gl.GL_COLOR_MATERIAL)           # copies the color at once
        out["enabled"] = lighting_snapshot(gl)
        gl.glColor4f(0.9, 0.8, 0.7, 0.6)            # tracked from now on
        out["tracked"] = lighting_snapshot(gl)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_SPECULAR, [0, 0, 0, 1])  # ignored while tracked
        out["ignored"] = lighting_snapshot(gl)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor4f(0.3, 0.3, 0.9, 1.0)
        gl.glVertex2f(0, 0)
        gl.glEnd()
        out["inside"] = lighting_snapshot(gl)
        gl.glColorMaterial(gl.GL_FRONT, gl.GL_EMISSION)  # back keeps the last color
        gl.glColor4f(0.2, 0.9, 0.2, 1.0)
        out["moved"] = lighting_snapshot(gl)
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glColor4f(0.5, 0.5, 0.5, 0.5)
        out["disabled"] = lighting_snapshot(gl)
        return out
    expected, actual = _both(fn, backend)
    for key in expected:
        assert_same_values(expected[key], actual[key])


def test_material_inside_begin_end_updates_state(backend):
    def fn(gl, glu):
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.1, 0.2, 0.3, 0.4])
        gl.glVertex2f(0, 0)
        gl.glMaterialf(gl.GL_BACK, gl.GL_SHININESS, 64.0)
        gl.glVertex2f(1, 0)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, [0.5, 0.6, 0.7, 0.8])
        gl.glVertex2f(0, 1)
        gl.glEnd()
        return lighting_snapshot(gl)
    assert_same_values(*_both(fn, backend))


BAD = 0x1234
ERRORS = {
    "light8": ([], [("glLightf", (0x4008, "GL_SPOT_EXPONENT", 1.0))]),
    "light_bad_enum": ([], [("glLightf", (BAD, "GL_SPOT_EXPONENT", 1.0))]),
    "light_bad_pname": ([], [("glLightf", ("GL_LIGHT0", "GL_SHININESS", 1.0))]),
    "spot_exponent_negative": ([], [("glLightf", ("GL_LIGHT0", "GL_SPOT_EXPONENT", -1.0))]),
    "spot_exponent_129": ([], [("glLightf", ("GL_LIGHT0", "GL_SPOT_EXPONENT", 129.0))]),
    "spot_cutoff_95": ([], [("glLightf", ("GL_LIGHT1", "GL_SPOT_CUTOFF", 95.0))]),
    "spot_cutoff_negative": ([], [("glLightf", ("GL_LIGHT1", "GL_SPOT_CUTOFF", -1.0))]),
    "spot_cutoff_179": ([], [("glLightf", ("GL_LIGHT1", "GL_SPOT_CUTOFF", 179.0))]),
    "constant_attenuation_negative": ([], [("glLightf", ("GL_LIGHT2", "GL_CONSTANT_ATTENUATION", -0.5))]),
    "linear_attenuation_negative": ([], [("glLightf", ("GL_LIGHT2", "GL_LINEAR_ATTENUATION", -0.5))]),
    "quadratic_attenuation_negative": ([], [("glLightfv", ("GL_LIGHT2", "GL_QUADRATIC_ATTENUATION", [-1.0]))]),
    "light_model_bad_pname": ([], [("glLightModelf", (BAD, 1.0))]),
    "light_model_bad_color_control": ([], [("glLightModeli", ("GL_LIGHT_MODEL_COLOR_CONTROL", "GL_FRONT"))]),
    "material_bad_face": ([], [("glMaterialf", ("GL_LEFT", "GL_SHININESS", 1.0))]),
    "material_bad_pname": ([], [("glMaterialf", ("GL_FRONT", "GL_SPOT_CUTOFF", 1.0))]),
    "shininess_negative": ([], [("glMaterialf", ("GL_FRONT", "GL_SHININESS", -0.5))]),
    "shininess_128_5": ([], [("glMaterialf", ("GL_FRONT_AND_BACK", "GL_SHININESS", 128.5))]),
    "shininess_inside_begin_end": ([], [("glBegin", ("GL_POINTS",)),
                                        ("glMaterialf", ("GL_FRONT", "GL_SHININESS", 200.0)),
                                        ("glEnd", ())]),
    "color_material_bad_face": ([], [("glColorMaterial", ("GL_LEFT", "GL_DIFFUSE"))]),
    "color_material_bad_mode": ([], [("glColorMaterial", ("GL_FRONT", "GL_SHININESS"))]),
    "get_light_bad_pname": ([], [("raw:glGetLightfv", ("GL_LIGHT0", "GL_SHININESS"))]),
    "get_material_front_and_back": ([], [("raw:glGetMaterialfv", ("GL_FRONT_AND_BACK", "GL_AMBIENT"))]),
    "get_material_ambient_and_diffuse": ([], [("raw:glGetMaterialfv", ("GL_FRONT", "GL_AMBIENT_AND_DIFFUSE"))]),
    "light_inside_begin_end": ([], [("glBegin", ("GL_TRIANGLES",)),
                                    ("glLightf", ("GL_LIGHT0", "GL_SPOT_EXPONENT", 2.0)),
                                    ("glEnd", ())]),
    "light_model_inside_begin_end": ([], [("glBegin", ("GL_TRIANGLES",)),
                                          ("glLightModeli", ("GL_LIGHT_MODEL_TWO_SIDE", 1)),
                                          ("glEnd", ())]),
    "color_material_inside_begin_end": ([], [("glBegin", ("GL_TRIANGLES",)),
                                             ("glColorMaterial", ("GL_FRONT", "GL_DIFFUSE")),
                                             ("glEnd", ())]),
    "push_attrib_inside_begin_end": ([], [("glBegin", ("GL_TRIANGLES",)),
                                          ("glPushAttrib", (0x40,)), ("glEnd", ())]),
    "pop_attrib_underflow": ([], [("glPopAttrib", ())]),
    "push_attrib_overflow": ([("glPushAttrib", (0x40,))] * 16, [("glPushAttrib", (0x40,))]),
}


@pytest.mark.parametrize("name", sorted(ERRORS))
def test_errors_match_mesa_and_change_nothing(backend, name):
    setup, bad = ERRORS[name]
    raw_pairs = {"raw:glGetLightfv": "glGetLightfv", "raw:glGetMaterialfv": "glGetMaterialfv"}

    def fn(gl, glu):
        from OpenGL.error import GLError as PyGLError
        errors = (PyGLError, fixedfunc.GLError)
        for func, args in setup:
            getattr(gl, func)(*[getattr(gl, a) if isinstance(a, str) else a for a in args])
        before = lighting_snapshot(gl)
        first = None
        for func, args in bad:
            args = [getattr(gl, a) if isinstance(a, str) else a for a in args]
            try:
                if func in raw_pairs and gl.__name__.startswith("OpenGL"):
                    import ctypes
                    from OpenGL import raw
                    getattr(raw.GL.VERSION.GL_1_0, raw_pairs[func])(*args, (ctypes.c_float * 16)())
                else:
                    getattr(gl, raw_pairs.get(func, func))(*args)
            except errors as exc:
                first = int(exc.err) if first is None else first
        return {"error": first, "before": before, "after": lighting_snapshot(gl),
                "depth": gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH)}

    expected, actual = _both(fn, backend)
    assert expected["error"] is not None, "not an error on Mesa"
    assert actual["error"] == expected["error"]
    assert actual["depth"] == expected["depth"]
    assert_same_values(actual["before"], actual["after"])
    assert_same_values(expected["after"], actual["after"])


GROUPS = ["GL_CURRENT_BIT", "GL_POINT_BIT", "GL_LINE_BIT", "GL_POLYGON_BIT", "GL_LIGHTING_BIT",
          "GL_DEPTH_BUFFER_BIT", "GL_VIEWPORT_BIT", "GL_TRANSFORM_BIT", "GL_COLOR_BUFFER_BIT",
          "GL_ENABLE_BIT", "GL_ALL_ATTRIB_BITS"]


def _everything(gl, glu):
    from test_queries import _set_everything
    _set_everything(gl, glu)
    _set_lighting(gl, glu)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glMatrixMode(gl.GL_TEXTURE)


def _state(gl):
    from test_queries import PNAMES
    out = lighting_snapshot(gl)
    out.update(_snapshot(gl, pnames=PNAMES))
    return out


def _push_everything_pop(mask_names):
    def fn(gl, glu):
        mask = 0
        for name in mask_names:
            mask |= getattr(gl, name)
        gl.glPushAttrib(mask)
        depth = gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH)
        _everything(gl, glu)
        gl.glPopAttrib()
        return {"depth": depth, "state": _state(gl)}
    return fn


@pytest.mark.parametrize("group", GROUPS)
def test_push_pop_attrib(backend, group):
    fn = _push_everything_pop([group])
    expected, actual = _both(fn, backend)
    if group == "GL_ENABLE_BIT":
        # Mesa 22.3 does not restore the GL_LIGHTi enables from an
        # GL_ENABLE_BIT entry (GL 2.1 table 6.28 says it must; it does for
        # GL_LIGHTING_BIT).  Those eight come from the GL_LIGHTING_BIT run.
        lights = testing.run_mesa(_push_everything_pop(["GL_ENABLE_BIT", "GL_LIGHTING_BIT"]))
        for key, value in lights["state"].items():
            if (isinstance(key, tuple) and key[0] == "enabled") or \
                    (isinstance(key, tuple) and str(key[0]).startswith("GL_LIGHT")
                     and str(key[0])[8:].isdigit()):
                expected["state"][key] = value
    assert expected["depth"] == actual["depth"] == 1
    assert_same_values(expected["state"], actual["state"])


def test_push_pop_attrib_restores_rendering(check):
    from geometry import lights_on, sphere

    def scene(gl, glu):
        lights_on(gl, 0)
        gl.glPushAttrib(gl.GL_LIGHTING_BIT | gl.GL_POLYGON_BIT)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [1.0, 0.0, 0.0, 1.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.2, 0.9, 0.2, 1.0])
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glTranslatef(-0.45, 0.0, 0.0)
        sphere(gl, radius=0.4)
        gl.glPopAttrib()
        gl.glTranslatef(0.9, 0.0, 0.0)
        sphere(gl, radius=0.4)
    check(scene)


_BEFORE = {
    "fresh": lambda gl: None,
    "normal": lambda gl: gl.glNormal3f(0.0, 0.0, 1.0),
    "colors": lambda gl: (gl.glColor3f(0.2, 0.4, 0.6), gl.glColor4f(0.1, 0.2, 0.3, 0.4)),
    "drawn": lambda gl: (gl.glBegin(gl.GL_TRIANGLES), gl.glVertex2f(0, 0), gl.glVertex2f(1, 0),
                         gl.glVertex2f(0, 1), gl.glEnd()),
    "material": lambda gl: gl.glMaterialfv(gl.GL_BACK, gl.GL_SPECULAR, np.ones(4, np.float32)),
    "list": lambda gl: (gl.glNewList(1, gl.GL_COMPILE), gl.glBegin(gl.GL_POINTS),
                        gl.glColor3f(1, 0, 0), gl.glVertex2f(0, 0), gl.glEnd(), gl.glEndList(),
                        gl.glCallList(1), gl.glCallList(1)),
}


@pytest.mark.parametrize("before", sorted(_BEFORE))
def test_material_color_fast_path_equals_the_general_one(before):
    """glMaterialfv of a color tuple takes State.material_color's inline step;
    a numpy array takes store_color + Assembler.outside_attribute: the
    materials and the vertex-format model come out the same, call after call."""
    from fixedfunc import gl
    seen = []
    for as_array in (False, True):
        ctx = fixedfunc.headless(8, 8)
        try:
            _BEFORE[before](gl)
            out = []
            for face in (gl.GL_FRONT, gl.GL_BACK, gl.GL_FRONT_AND_BACK):
                for pname in (gl.GL_AMBIENT, gl.GL_DIFFUSE, gl.GL_SPECULAR, gl.GL_EMISSION,
                              gl.GL_AMBIENT_AND_DIFFUSE):
                    color = (0.1 * face % 1.0, 0.25, 0.5, 1.0)
                    gl.glMaterialfv(face, pname, np.array(color, np.float32) if as_array
                                    else color)
                    s = ctx.state
                    asm = s.asm
                    out.append((asm.fmt, asm._count(), s.lighting.material_serial,
                                [m.props[:4] for m in s.lighting.materials]))
            seen.append(out)
        finally:
            ctx.release()
    assert seen[0] == seen[1]


def test_material_uniforms_by_value(check):
    """The material uniforms (and the light products, the scene colors) are
    formed once per materials' and lights' values (Renderer._upload): the
    same materials again after other lights, immediate mode and instanced
    list calls (whose first instance's material is the draw's), give Mesa's."""
    def scene(gl, glu):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.3, 0.1, 0.2, 1.0))
        quad = gl.glGenLists(1)
        gl.glNewList(quad, gl.GL_COMPILE)
        gl.glBegin(gl.GL_QUADS)
        gl.glNormal3f(0.0, 0.0, 1.0)
        for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glVertex2f(0.2 * x, 0.2 * y)
        gl.glEnd()
        gl.glEndList()
        colors = [(0.9, 0.2, 0.1, 1.0), (0.1, 0.8, 0.3, 1.0), (0.9, 0.2, 0.1, 1.0)]
        for row, light in enumerate(((1.0, 1.0, 1.0, 1.0), (0.4, 0.9, 0.6, 1.0),
                                     (1.0, 1.0, 1.0, 1.0))):
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, light)
            for k, color in enumerate(colors * 2):
                gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, color)
                gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, color[::-1])
                gl.glPushMatrix()
                gl.glTranslatef(-0.95 + 0.3 * k, -0.9 + 0.6 * row, 0.0)
                if k < 3:
                    gl.glCallList(quad)
                else:
                    gl.glBegin(gl.GL_TRIANGLES)
                    gl.glNormal3f(0.0, 0.0, 1.0)
                    gl.glVertex2f(0.0, 0.3)
                    gl.glVertex2f(0.2, 0.3)
                    gl.glVertex2f(0.1, 0.5)
                    gl.glEnd()
                gl.glPopMatrix()
    check(scene)
