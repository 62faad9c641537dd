"""Texturing's API surface against Mesa's compatibility profile through
PyOpenGL: glGet of the texture state, the glGetTex* queries, errors (with
PyOpenGL's error checking and with fixedfunc.ERROR_CHECKING off), texture
objects, display lists, the attribute stacks and glGetTexImage's results.

Each test runs one list of steps on Mesa and on fixedfunc and compares what
every step gave: the value exactly, with its Python type, numpy dtype and
shape, or the exception's type and GL error code.  ``dump`` steps read back
every texture state of the units and their bound objects, so "no state
change" after an error is a comparison too.
"""
import ctypes
import math

import numpy as np
import pytest

import fixedfunc
from fixedfunc import testing

UNITS = 8
TARGETS = ("GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP")
BINDINGS = ("GL_TEXTURE_BINDING_1D", "GL_TEXTURE_BINDING_2D", "GL_TEXTURE_BINDING_3D",
            "GL_TEXTURE_BINDING_CUBE_MAP")
CAPS = TARGETS + ("GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T", "GL_TEXTURE_GEN_R",
                  "GL_TEXTURE_GEN_Q")
TEX_PNAMES = ("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER", "GL_TEXTURE_WRAP_S",
              "GL_TEXTURE_WRAP_T", "GL_TEXTURE_WRAP_R", "GL_TEXTURE_BORDER_COLOR",
              "GL_TEXTURE_PRIORITY", "GL_TEXTURE_RESIDENT", "GL_TEXTURE_MIN_LOD",
              "GL_TEXTURE_MAX_LOD", "GL_TEXTURE_BASE_LEVEL", "GL_TEXTURE_MAX_LEVEL",
              "GL_TEXTURE_LOD_BIAS", "GL_GENERATE_MIPMAP", "GL_DEPTH_TEXTURE_MODE",
              "GL_TEXTURE_COMPARE_MODE", "GL_TEXTURE_COMPARE_FUNC")
LEVEL_PNAMES = ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_DEPTH",
                "GL_TEXTURE_BORDER", "GL_TEXTURE_INTERNAL_FORMAT", "GL_TEXTURE_RED_SIZE",
                "GL_TEXTURE_GREEN_SIZE", "GL_TEXTURE_BLUE_SIZE", "GL_TEXTURE_ALPHA_SIZE",
                "GL_TEXTURE_LUMINANCE_SIZE", "GL_TEXTURE_INTENSITY_SIZE",
                "GL_TEXTURE_DEPTH_SIZE", "GL_TEXTURE_COMPRESSED")
ENV_PNAMES = ("GL_TEXTURE_ENV_MODE", "GL_TEXTURE_ENV_COLOR", "GL_COMBINE_RGB",
              "GL_COMBINE_ALPHA", "GL_SOURCE0_RGB", "GL_SOURCE1_RGB", "GL_SOURCE2_RGB",
              "GL_SOURCE0_ALPHA", "GL_SOURCE1_ALPHA", "GL_SOURCE2_ALPHA", "GL_OPERAND0_RGB",
              "GL_OPERAND1_RGB", "GL_OPERAND2_RGB", "GL_OPERAND0_ALPHA", "GL_OPERAND1_ALPHA",
              "GL_OPERAND2_ALPHA", "GL_RGB_SCALE", "GL_ALPHA_SCALE")
COORDS = ("GL_S", "GL_T", "GL_R", "GL_Q")
GEN_PNAMES = ("GL_TEXTURE_GEN_MODE", "GL_OBJECT_PLANE", "GL_EYE_PLANE")


# -- the harness ----------------------------------------------------------------------
def _norm(v):
    """A result as comparable data: its type, dtype and shape with its values."""
    if isinstance(v, np.ndarray):
        return ("ndarray", v.dtype.str, v.shape, _nan_safe(v.tolist()))
    if isinstance(v, np.generic):
        return (type(v).__name__, _nan_safe(v.item()))
    if isinstance(v, (list, tuple)):
        return (type(v).__name__, [_norm(x) for x in v])
    if isinstance(v, ctypes.Array):
        return ("ctypes", type(v)._type_.__name__, [_norm(x) for x in v])
    if isinstance(v, dict):
        return ("dict", sorted((k, _norm(x)) for k, x in v.items()))
    if isinstance(v, float):
        return ("float", _nan_safe(v))
    return (type(v).__name__, v)


def _nan_safe(v):
    if isinstance(v, list):
        return [_nan_safe(x) for x in v]
    if isinstance(v, float) and math.isnan(v):
        return "nan"
    return v


def _resolve(GL, arg):
    if isinstance(arg, str) and arg.startswith("GL_"):
        return getattr(GL, arg)
    return arg


def _run_step(GL, step):
    if callable(step):
        return step(GL)
    name, *args = step
    return getattr(GL, name)(*(_resolve(GL, a) for a in args))


def _label(step):
    if callable(step):
        return getattr(step, "__name__", repr(step))
    return f"{step[0]}{tuple(step[1:])}"


def observe(GL, steps, checking=True):
    """Each step's result, or ("raise", type name, GL code).  With checking
    off (fixedfunc only: PyOpenGL's is fixed at import), the error is the
    one glGetError reports after the step."""
    ff = GL.__name__.startswith("fixedfunc")
    if ff:
        fixedfunc.ERROR_CHECKING = checking
    out = []
    try:
        for step in steps:
            try:
                rec = ("ok", _norm(_run_step(GL, step)))
            except Exception as e:  # noqa: BLE001  the exception is the result
                rec = ("raise", type(e).__name__, int(getattr(e, "err", 0) or 0))
            if ff and not checking:
                code = int(GL.glGetError())
                if code:
                    assert rec[0] == "ok", (step, rec)
                    rec = ("raise", "GLError", code)
            out.append(rec)
    finally:
        fixedfunc.ERROR_CHECKING = True
    return out


def compare(steps, checking=True, setup=None, backend="egl"):
    """Run ``steps`` on Mesa and on fixedfunc; assert every step matched."""
    def fn(GL, GLU):
        if setup is not None:
            setup(GL)
        return observe(GL, steps, checking)
    expected = testing.run_mesa(fn)
    actual = testing.run_fixedfunc(fn, backend)
    bad = [f"{i}: {_label(s)}\n  mesa  {e}\n  fixed {a}"
           for i, (s, e, a) in enumerate(zip(steps, expected, actual)) if e != a]
    assert not bad, "\n".join(bad[:12]) + f"\n({len(bad)} of {len(steps)} steps differ)"
    return expected


def dump(GL, units=range(UNITS), levels=(0, 1)):
    """Every texture state of ``units`` and their bound objects."""
    g = GL.glGetIntegerv
    out = {"active": g(GL.GL_ACTIVE_TEXTURE)}
    active = int(out["active"])
    for u in units:
        GL.glActiveTexture(GL.GL_TEXTURE0 + u)
        d = out[u] = {}
        d["bindings"] = [g(getattr(GL, b)) for b in BINDINGS]
        d["enables"] = [GL.glIsEnabled(getattr(GL, c)) for c in CAPS]
        d["getb"] = [GL.glGetBooleanv(getattr(GL, c)) for c in CAPS]
        d["matrix"] = GL.glGetFloatv(GL.GL_TEXTURE_MATRIX)
        d["depth"] = g(GL.GL_TEXTURE_STACK_DEPTH)
        d["env"] = [(GL.glGetTexEnvfv(GL.GL_TEXTURE_ENV, getattr(GL, p)),
                     GL.glGetTexEnviv(GL.GL_TEXTURE_ENV, getattr(GL, p))) for p in ENV_PNAMES]
        d["bias"] = GL.glGetTexEnvfv(GL.GL_TEXTURE_FILTER_CONTROL, GL.GL_TEXTURE_LOD_BIAS)
        d["gen"] = [(GL.glGetTexGenfv(getattr(GL, c), getattr(GL, p)),
                     GL.glGetTexGeniv(getattr(GL, c), getattr(GL, p)),
                     GL.glGetTexGendv(getattr(GL, c), getattr(GL, p)))
                    for c in COORDS for p in GEN_PNAMES]
        for t in TARGETS:
            target = getattr(GL, t)
            d[t] = [(GL.glGetTexParameterfv(target, getattr(GL, p)),
                     GL.glGetTexParameteriv(target, getattr(GL, p))) for p in TEX_PNAMES]
            image = GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X if t == "GL_TEXTURE_CUBE_MAP" else target
            d[t + " levels"] = [GL.glGetTexLevelParameteriv(image, level, getattr(GL, p))
                                for level in levels for p in LEVEL_PNAMES]
    GL.glActiveTexture(active)
    return out


def dump_unit(GL):
    return dump(GL, units=(int(GL.glGetIntegerv(GL.GL_ACTIVE_TEXTURE)) - GL.GL_TEXTURE0,))


def rgba(w, h, seed=0, d=None):
    rng = np.random.default_rng(seed)
    shape = (h, w, 4) if d is None else (d, h, w, 4)
    return rng.integers(0, 256, shape, dtype=np.uint8)


# -- glGet ------------------------------------------------------------------------------
LIMITS = ("GL_MAX_TEXTURE_UNITS", "GL_MAX_TEXTURE_COORDS", "GL_MAX_TEXTURE_IMAGE_UNITS",
          "GL_MAX_TEXTURE_SIZE", "GL_MAX_3D_TEXTURE_SIZE", "GL_MAX_CUBE_MAP_TEXTURE_SIZE",
          "GL_MAX_TEXTURE_LOD_BIAS", "GL_MAX_TEXTURE_STACK_DEPTH", "GL_ACTIVE_TEXTURE",
          "GL_GENERATE_MIPMAP_HINT", "GL_TEXTURE_MATRIX", "GL_TEXTURE_STACK_DEPTH",
          "GL_CLIENT_ACTIVE_TEXTURE") + BINDINGS + CAPS
GETS = ("glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev")


def test_get_defaults_and_limits():
    steps = [(get, p) for p in LIMITS for get in GETS]
    steps += [("glIsEnabled", c) for c in CAPS]
    steps += [("glGetIntegerv", p) for p in ("GL_TEXTURE_ENV_MODE", "GL_TEXTURE_ENV_COLOR",
                                             "GL_TEXTURE_GEN_MODE")]
    steps += [dump]
    compare(steps)


def _per_unit_gets(GL):
    """glGet of the per-unit state on every unit, each set differently."""
    out = []
    for u in range(UNITS):
        GL.glActiveTexture(GL.GL_TEXTURE0 + u)
        out.append([GL.glGetIntegerv(getattr(GL, p)) for p in ("GL_ACTIVE_TEXTURE",) + BINDINGS]
                   + [GL.glGetBooleanv(getattr(GL, c)) for c in CAPS]
                   + [GL.glGetDoublev(GL.GL_TEXTURE_MATRIX), GL.glGetIntegerv(GL.GL_TEXTURE_MATRIX),
                      GL.glGetIntegerv(GL.GL_TEXTURE_STACK_DEPTH)])
    return out


def _setup_units(GL):
    names = GL.glGenTextures(12)
    GL.glMatrixMode(GL.GL_TEXTURE)
    for u in range(UNITS):
        GL.glActiveTexture(GL.GL_TEXTURE0 + u)
        GL.glBindTexture(getattr(GL, TARGETS[u % 4]), int(names[u]))
        if u % 3 == 0:
            GL.glBindTexture(GL.GL_TEXTURE_2D, int(names[8 + u % 4]))
        GL.glEnable(getattr(GL, CAPS[u % 8]))
        GL.glEnable(getattr(GL, CAPS[(3 * u + 1) % 8]))
        for _ in range(u % 4):
            GL.glPushMatrix()
        GL.glRotatef(10.0 * u, 0.2, 0.3, 1.0)
        GL.glTranslatef(0.5, -0.25 * u, 2.0)
    GL.glActiveTexture(GL.GL_TEXTURE3)
    GL.glMatrixMode(GL.GL_MODELVIEW)


def test_get_per_unit():
    compare([_per_unit_gets, dump, ("glGetIntegerv", "GL_ACTIVE_TEXTURE"),
             ("glActiveTexture", "GL_TEXTURE8"), ("glGetIntegerv", "GL_ACTIVE_TEXTURE"),
             ("glActiveTexture", 0x84C0 + 31), ("glActiveTexture", 0x84C0 - 1),
             ("glEnable", "GL_TEXTURE_2D"), ("glIsEnabled", "GL_TEXTURE_2D"),
             ("glHint", "GL_GENERATE_MIPMAP_HINT", "GL_NICEST"),
             ("glGetIntegerv", "GL_GENERATE_MIPMAP_HINT")], setup=_setup_units)


# -- glTexParameter / glTexEnv / glTexGen set and queried ------------------------------------
def _params_steps(target):
    t = target
    return [
        ("glTexParameteri", t, "GL_TEXTURE_MIN_FILTER", "GL_LINEAR_MIPMAP_NEAREST"),
        ("glTexParameterf", t, "GL_TEXTURE_MAG_FILTER", float(0x2600)),
        ("glTexParameteriv", t, "GL_TEXTURE_WRAP_S", [0x812F]),
        ("glTexParameterfv", t, "GL_TEXTURE_WRAP_T", np.array([0x8370], np.float32)),
        ("glTexParameteri", t, "GL_TEXTURE_WRAP_R", "GL_CLAMP_TO_BORDER"),
        ("glTexParameterfv", t, "GL_TEXTURE_BORDER_COLOR", (0.25, -0.5, 1.5, 0.3)),
        dump_unit,
        ("glTexParameteriv", t, "GL_TEXTURE_BORDER_COLOR", [2 ** 30, -2 ** 31, 2 ** 31 - 1, 12345]),
        ("glTexParameterf", t, "GL_TEXTURE_PRIORITY", 0.3),
        ("glTexParameterf", t, "GL_TEXTURE_MIN_LOD", -2.5),
        ("glTexParameterf", t, "GL_TEXTURE_MAX_LOD", 2.5),
        ("glTexParameterf", t, "GL_TEXTURE_LOD_BIAS", 1.5),
        ("glTexParameteri", t, "GL_TEXTURE_BASE_LEVEL", 2),
        ("glTexParameterf", t, "GL_TEXTURE_MAX_LEVEL", 5.6),
        ("glTexParameteri", t, "GL_GENERATE_MIPMAP", 1),
        ("glTexParameteri", t, "GL_DEPTH_TEXTURE_MODE", "GL_INTENSITY"),
        ("glTexParameteri", t, "GL_TEXTURE_COMPARE_MODE", "GL_COMPARE_R_TO_TEXTURE"),
        ("glTexParameteri", t, "GL_TEXTURE_COMPARE_FUNC", "GL_GEQUAL"),
        dump_unit,
        ("glTexParameterf", t, "GL_TEXTURE_PRIORITY", 1.7),
        ("glTexParameterf", t, "GL_TEXTURE_MIN_LOD", 3.5),
        ("glTexParameterf", t, "GL_TEXTURE_MAX_LOD", -0.5),
        ("glTexParameterf", t, "GL_TEXTURE_LOD_BIAS", -40.0),
        ("glTexParameterf", t, "GL_TEXTURE_MAX_LEVEL", 2.5),
        ("glTexParameterf", t, "GL_TEXTURE_BASE_LEVEL", 1.5),
        ("glTexParameteri", t, "GL_GENERATE_MIPMAP", 7),
        ("glTexParameterf", t, "GL_TEXTURE_MIN_LOD", 1e12),
        ("glTexParameteri", t, "GL_TEXTURE_PRIORITY", -3),
        ("glTexParameter", t, "GL_TEXTURE_MIN_FILTER", 0x2601),
        ("glTexParameter", t, "GL_TEXTURE_MIN_LOD", 0.75),
        ("glTexParameter", t, "GL_TEXTURE_BORDER_COLOR", [0.1, 0.2, 0.3, 0.4]),
        dump_unit,
    ]


@pytest.mark.parametrize("target", TARGETS)
def test_tex_parameters(target):
    compare([("glBindTexture", target, 5)] + _params_steps(target))
    
    
def test_default_texture_parameters():
    """Parameters of the default textures (name 0), per target."""
    compare(_params_steps("GL_TEXTURE_2D") + [("glBindTexture", "GL_TEXTURE_2D", 3), dump_unit,
                                             ("glBindTexture", "GL_TEXTURE_2D", 0), dump_unit])


def _env_steps():
    e = "GL_TEXTURE_ENV"
    steps = [("glTexEnvi", e, "GL_TEXTURE_ENV_MODE", "GL_COMBINE"),
             ("glTexEnvfv", e, "GL_TEXTURE_ENV_COLOR", (0.2, -1.0, 3.0, 0.7)),
             dump_unit,
             ("glTexEnviv", e, "GL_TEXTURE_ENV_COLOR", [2 ** 30, -2 ** 31, 2 ** 31 - 1, 77]),
             ("glTexEnvi", e, "GL_COMBINE_RGB", "GL_DOT3_RGBA"),
             ("glTexEnvf", e, "GL_COMBINE_ALPHA", float(0x84E7)),
             ("glTexEnvi", e, "GL_SOURCE1_RGB", "GL_TEXTURE3"),
             ("glTexEnvi", e, "GL_SOURCE2_ALPHA", "GL_CONSTANT"),
             ("glTexEnvi", e, "GL_SOURCE0_ALPHA", "GL_PRIMARY_COLOR"),
             ("glTexEnvi", e, "GL_OPERAND2_RGB", "GL_ONE_MINUS_SRC_ALPHA"),
             ("glTexEnvi", e, "GL_OPERAND1_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"),
             ("glTexEnvf", e, "GL_RGB_SCALE", 4.0),
             ("glTexEnviv", e, "GL_ALPHA_SCALE", [2]),
             ("glTexEnvf", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS", -2.25),
             dump_unit,
             ("glTexEnvf", e, "GL_TEXTURE_ENV_MODE", float(0x2101)),
             ("glTexEnvfv", e, "GL_TEXTURE_ENV_MODE", [0x0BE2]),
             ("glGetTexEnvfv", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS"),
             ("glGetTexEnviv", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS"),
             dump_unit]
    return steps


def test_tex_env():
    compare(_env_steps() + [("glActiveTexture", "GL_TEXTURE5")] + _env_steps()
            + [("glActiveTexture", "GL_TEXTURE2"), dump])


def _gen_steps():
    return [("glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"),
            ("glTexGenf", "GL_T", "GL_TEXTURE_GEN_MODE", float(0x2402)),
            ("glTexGend", "GL_R", "GL_TEXTURE_GEN_MODE", float(0x8512)),
            ("glTexGeniv", "GL_Q", "GL_TEXTURE_GEN_MODE", [0x2400]),
            ("glTexGenfv", "GL_S", "GL_OBJECT_PLANE", (1.5, -2.25, 0.1, 3.0)),
            ("glTexGendv", "GL_T", "GL_OBJECT_PLANE", (0.1, 0.2, 0.3, 0.4)),
            ("glTexGeniv", "GL_R", "GL_OBJECT_PLANE", [1, 2, -3, 4]),
            ("glTexGenfv", "GL_S", "GL_EYE_PLANE", (1.5, -2.25, 0.1, 3.0)),
            ("glTexGendv", "GL_Q", "GL_EYE_PLANE", (0.7, 0.2, -0.3, 0.4)),
            ("glTexGeniv", "GL_T", "GL_EYE_PLANE", [3, 2, -3, 4]),
            ("glTexGenfv", "GL_R", "GL_EYE_PLANE", [0.3, 0.6, 0.9, 1.2]),
            dump_unit]


def test_tex_gen_planes_transformed():
    """Eye planes are stored times the inverse modelview of the call."""
    def setup(GL):
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glRotatef(33.0, 0.3, 0.5, 0.8)
        GL.glTranslatef(0.5, -1.5, 2.0)
        GL.glScalef(2.0, 0.5, 1.25)
    compare(_gen_steps() + [("glActiveTexture", "GL_TEXTURE7"), ("glLoadIdentity",)]
            + _gen_steps(), setup=setup)


# -- errors: no state change, with error checking on and off -------------------------------
def _error_setup(GL):
    GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    rgba(4, 4))
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, 2)
    GL.glBindTexture(GL.GL_TEXTURE_3D, 3)
    GL.glTexImage3D(GL.GL_TEXTURE_3D, 0, GL.GL_LUMINANCE, 2, 2, 2, 0, GL.GL_LUMINANCE,
                    GL.GL_UNSIGNED_BYTE, bytes(16))
    GL.glActiveTexture(GL.GL_TEXTURE2)
    GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
    GL.glActiveTexture(GL.GL_TEXTURE0)


def _inside_begin_end(GL):
    GL.glBegin(GL.GL_POINTS)
    out = [GL.glBindTexture(GL.GL_TEXTURE_2D, 0),
           GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST),
           GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_DECAL),
           GL.glTexGeni(GL.GL_S, GL.GL_TEXTURE_GEN_MODE, GL.GL_OBJECT_LINEAR),
           GL.glActiveTexture(GL.GL_TEXTURE1),
           GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 1, 1, 0, GL.GL_RGBA,
                           GL.GL_UNSIGNED_BYTE, bytes(4)),
           GL.glDeleteTextures([1]), GL.glIsTexture(1)]
    GL.glEnd()
    return out


ERROR_STEPS = [
    ("glBindTexture", 5, 1), ("glBindTexture", "GL_TEXTURE_3D", 1),
    ("glBindTexture", "GL_TEXTURE_CUBE_MAP", 1), ("glBindTexture", "GL_TEXTURE_2D", 2),
    ("glActiveTexture", 0x84C0 + 192), ("glActiveTexture", 0x84C0 - 1), ("glActiveTexture", 0),
    ("glGenTextures", -1), ("glDeleteTextures", -1, [1]), ("glIsTexture", 1),
    ("glTexImage2D", "GL_TEXTURE_3D", 0, "GL_RGBA", 1, 1, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None),
    ("glTexImage2D", "GL_TEXTURE_2D", -1, "GL_RGBA", 1, 1, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None),
    ("glTexImage2D", "GL_TEXTURE_2D", 15, "GL_RGBA", 1, 1, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None),
    ("glTexImage2D", "GL_TEXTURE_2D", 14, "GL_RGBA", 2, 1, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None),
    ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", -1, 1, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None),
    ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 1, 16385, 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
     None),
    ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 1, 1, 2, "GL_RGBA", "GL_UNSIGNED_BYTE", None),
    ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 1, 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", None),
    ("glTexImage2D", "GL_TEXTURE_2D", 0, 0, 1, 1, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None),
    ("glTexImage2D", "GL_TEXTURE_2D", 0, 5, 1, 1, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None),
    ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 1, 1, 0, "GL_LINE", "GL_UNSIGNED_BYTE", None),
    ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 1, 1, 0, "GL_RGB",
     "GL_UNSIGNED_SHORT_4_4_4_4", None),
    ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_DEPTH_COMPONENT", 1, 1, 0, "GL_RGBA",
     "GL_UNSIGNED_BYTE", None),
    ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 1, 1, 0, "GL_DEPTH_COMPONENT", "GL_FLOAT",
     None),
    ("glTexImage2D", "GL_TEXTURE_CUBE_MAP_POSITIVE_X", 0, "GL_RGBA", 2, 1, 0, "GL_RGBA",
     "GL_UNSIGNED_BYTE", None),
    ("glTexImage2D", "GL_TEXTURE_CUBE_MAP", 0, "GL_RGBA", 2, 2, 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
     None),
    ("glTexImage1D", "GL_TEXTURE_2D", 0, "GL_RGBA", 2, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None),
    ("glTexImage3D", "GL_TEXTURE_3D", 0, "GL_DEPTH_COMPONENT", 2, 2, 2, 0, "GL_DEPTH_COMPONENT",
     "GL_FLOAT", None),
    ("glTexImage3D", "GL_TEXTURE_3D", 0, "GL_RGBA", 2, 2, 2049, 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
     None),
    ("glTexSubImage2D", "GL_TEXTURE_2D", 0, 3, 0, 2, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", bytes(8)),
    ("glTexSubImage2D", "GL_TEXTURE_2D", 0, -1, 0, 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", bytes(4)),
    ("glTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, -1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", bytes(4)),
    ("glTexSubImage2D", "GL_TEXTURE_2D", 1, 0, 0, 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", bytes(4)),
    ("glTexSubImage2D", "GL_TEXTURE_2D", -1, 0, 0, 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", bytes(4)),
    ("glTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 1, 1, "GL_DEPTH_COMPONENT", "GL_FLOAT",
     bytes(4)),
    ("glTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE_3_3_2",
     bytes(4)),
    ("glTexSubImage2D", "GL_PROXY_TEXTURE_2D", 0, 0, 0, 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE",
     bytes(4)),
    ("glTexSubImage3D", "GL_TEXTURE_3D", 0, 0, 0, 1, 2, 2, 2, "GL_LUMINANCE", "GL_UNSIGNED_BYTE",
     bytes(8)),
    ("glCopyTexImage2D", "GL_TEXTURE_2D", 0, 0, 0, 0, 2, 2, 0),
    ("glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 0, 0, 2, 2, 2),
    ("glCopyTexImage2D", "GL_TEXTURE_2D", -1, "GL_RGBA", 0, 0, 2, 2, 0),
    ("glCopyTexImage2D", "GL_PROXY_TEXTURE_2D", 0, "GL_RGBA", 0, 0, 2, 2, 0),
    ("glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 0, 0, -2, 2, 0),
    ("glCopyTexSubImage2D", "GL_TEXTURE_2D", 1, 0, 0, 0, 0, 1, 1),
    ("glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 3, 3, 0, 0, 2, 1),
    ("glCopyTexSubImage1D", "GL_TEXTURE_1D", 0, 0, 0, 0, 1),
    ("glTexParameteri", 5, "GL_TEXTURE_MIN_FILTER", "GL_NEAREST"),
    ("glTexParameteri", "GL_TEXTURE_CUBE_MAP_POSITIVE_X", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST"),
    ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_WIDTH", 1),
    ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_REPEAT"),
    ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", "GL_LINEAR_MIPMAP_LINEAR"),
    ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_S", "GL_LINEAR"),
    ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_R", 0),
    ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_BASE_LEVEL", -1),
    ("glTexParameterf", "GL_TEXTURE_2D", "GL_TEXTURE_MAX_LEVEL", -5.0),
    ("glTexParameteri", "GL_TEXTURE_2D", "GL_DEPTH_TEXTURE_MODE", "GL_RGBA"),
    ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_COMPARE_FUNC", "GL_NONE"),
    ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_COMPARE_MODE", "GL_LEQUAL"),
    ("glTexParameterf", "GL_TEXTURE_2D", "GL_TEXTURE_BORDER_COLOR", 1.0),
    ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_BORDER_COLOR", 1),
    ("glTexParameterfv", "GL_TEXTURE_2D", "GL_TEXTURE_ENV_MODE", [1.0]),
    ("glTexEnvi", 5, "GL_TEXTURE_ENV_MODE", "GL_DECAL"),
    ("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_WIDTH", "GL_DECAL"),
    ("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", 5),
    ("glTexEnvi", "GL_TEXTURE_ENV", "GL_COMBINE_ALPHA", "GL_DOT3_RGB"),
    ("glTexEnvi", "GL_TEXTURE_ENV", "GL_COMBINE_RGB", "GL_DECAL"),
    ("glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE0_RGB", "GL_TEXTURE_2D"),
    ("glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE1_ALPHA", 0x84C0 + 8),
    ("glTexEnvi", "GL_TEXTURE_ENV", "GL_OPERAND0_ALPHA", "GL_SRC_COLOR"),
    ("glTexEnvi", "GL_TEXTURE_ENV", "GL_OPERAND2_RGB", "GL_ONE"),
    ("glTexEnvf", "GL_TEXTURE_ENV", "GL_RGB_SCALE", 3.0),
    ("glTexEnvf", "GL_TEXTURE_ENV", "GL_ALPHA_SCALE", 0.5),
    ("glTexEnvf", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_ENV_MODE", 1.0),
    ("glTexEnvi", "GL_POINT_SPRITE", "GL_COORD_REPLACE", 2),
    ("glTexEnvi", "GL_POINT_SPRITE", "GL_TEXTURE_ENV_MODE", 1),
    ("glTexEnvi", "GL_POINT_SPRITE", "GL_COORD_REPLACE", 1),
    ("glGetTexEnviv", "GL_POINT_SPRITE", "GL_COORD_REPLACE"),
    ("glTexGeni", 5, "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"),
    ("glTexGeni", "GL_S", "GL_TEXTURE_ENV_MODE", "GL_OBJECT_LINEAR"),
    ("glTexGeni", "GL_R", "GL_TEXTURE_GEN_MODE", "GL_SPHERE_MAP"),
    ("glTexGeni", "GL_Q", "GL_TEXTURE_GEN_MODE", "GL_REFLECTION_MAP"),
    ("glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_LINEAR"),
    ("glGetTexParameteriv", 5, "GL_TEXTURE_MIN_FILTER"),
    ("glGetTexParameterfv", "GL_TEXTURE_2D", "GL_TEXTURE_WIDTH"),
    ("glGetTexLevelParameteriv", "GL_TEXTURE_2D", -1, "GL_TEXTURE_WIDTH"),
    ("glGetTexLevelParameteriv", "GL_TEXTURE_CUBE_MAP", 0, "GL_TEXTURE_WIDTH"),
    ("glGetTexLevelParameteriv", "GL_TEXTURE_2D", 0, "GL_TEXTURE_MIN_FILTER"),
    ("glGetTexEnvfv", 5, "GL_TEXTURE_ENV_MODE"),
    ("glGetTexGeniv", "GL_S", "GL_TEXTURE_ENV_MODE"),
    ("glAreTexturesResident", [0]), ("glAreTexturesResident", [99]),
    ("glAreTexturesResident", [1, 3]),
    ("glPrioritizeTextures", -1, [1], [0.5]),
    ("glGetTexImage", "GL_TEXTURE_2D", 0, "GL_DEPTH_COMPONENT", "GL_FLOAT"),
    ("glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_BITMAP"),
    ("glGetTexImage", "GL_PROXY_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"),
    ("glGetTexImage", "GL_TEXTURE_2D", 15, "GL_RGBA", "GL_UNSIGNED_BYTE"),
    _inside_begin_end,
    ("glEnable", "GL_TEXTURE_2D"),
    ("glDeleteTextures", [1]),
    dump,
]


@pytest.mark.parametrize("checking", [True, False], ids=["checked", "unchecked"])
def test_errors_leave_the_state(checking):
    compare(ERROR_STEPS, checking=checking, setup=_error_setup)


# -- objects -------------------------------------------------------------------------
OBJECT_STEPS = [
    ("glGenTextures", 3), ("glGenTextures", 1), ("glGenTextures", 0),
    ("glIsTexture", 2), ("glBindTexture", "GL_TEXTURE_2D", 2), ("glIsTexture", 2),
    ("glIsTexture", 0), ("glIsTexture", 12345),
    ("glDeleteTextures", [2, 3]), ("glGenTextures", 2), ("glDeleteTextures", [5, 6]),
    ("glGenTextures", 1), ("glIsTexture", 2), ("glGetIntegerv", "GL_TEXTURE_BINDING_2D"),
    ("glBindTexture", "GL_TEXTURE_CUBE_MAP", 50), ("glIsTexture", 50), ("glGenTextures", 2),
    ("glBindTexture", "GL_TEXTURE_2D", 51),
    ("glDeleteTextures", np.array([50], np.uint32)), ("glDeleteTextures", 1, [51, 52]),
    ("glDeleteTextures", 52), ("glGetIntegerv", "GL_TEXTURE_BINDING_2D"), ("glGenTextures", 1),
    ("glBindTexture", "GL_TEXTURE_1D", 4), ("glBindTexture", "GL_TEXTURE_3D", 8),
    ("glAreTexturesResident", [4]), ("glAreTexturesResident", (4, 8)),
    ("glAreTexturesResident", np.array([4, 8], np.uint32)),
    ("glAreTexturesResident", 2, [4, 8]), ("glAreTexturesResident", 1, [8, 99]),
    ("glAreTexturesResident", [4, 7]),
    ("glPrioritizeTextures", 2, [4, 8], [0.25, 2.0]),
    ("glGetTexParameterfv", "GL_TEXTURE_1D", "GL_TEXTURE_PRIORITY"),
    ("glGetTexParameteriv", "GL_TEXTURE_3D", "GL_TEXTURE_PRIORITY"),
    ("glPrioritizeTextures", 1, np.array([8, 4], np.uint32), np.array([0.5, 0.1], np.float32)),
    ("glPrioritizeTextures", 2, [0, 99], [0.5, 0.5]),
    ("glGetTexParameterfv", "GL_TEXTURE_3D", "GL_TEXTURE_PRIORITY"),
    ("glGetTexParameterfv", "GL_TEXTURE_1D", "GL_TEXTURE_PRIORITY"),
    # one object on several units; parameters of the default textures
    ("glActiveTexture", "GL_TEXTURE3"), ("glBindTexture", "GL_TEXTURE_1D", 4),
    ("glTexParameteri", "GL_TEXTURE_1D", "GL_TEXTURE_WRAP_S", "GL_CLAMP"),
    ("glActiveTexture", "GL_TEXTURE0"), ("glGetTexParameteriv", "GL_TEXTURE_1D", "GL_TEXTURE_WRAP_S"),
    ("glBindTexture", "GL_TEXTURE_1D", 0),
    ("glTexParameteri", "GL_TEXTURE_1D", "GL_TEXTURE_MAG_FILTER", "GL_NEAREST"),
    ("glDeleteTextures", [0, 4]), ("glActiveTexture", "GL_TEXTURE3"),
    ("glGetIntegerv", "GL_TEXTURE_BINDING_1D"),
    ("glGetTexParameteriv", "GL_TEXTURE_1D", "GL_TEXTURE_MAG_FILTER"),
    ("glActiveTexture", 0x84C0 + 40), ("glBindTexture", "GL_TEXTURE_3D", 8),
    ("glDeleteTextures", [8]), ("glGetIntegerv", "GL_TEXTURE_BINDING_3D"),
    dump,
]


def test_objects():
    compare(OBJECT_STEPS)


def _image_unit_steps():
    steps = [("glActiveTexture", 0x84C0 + 8)]
    steps += [("glIsEnabled", c) for c in CAPS] + [("glGetBooleanv", c) for c in CAPS]
    steps += [("glEnable", "GL_TEXTURE_2D"), ("glEnable", "GL_TEXTURE_GEN_S"),
              ("glDisable", "GL_TEXTURE_GEN_T"), ("glIsEnabled", "GL_TEXTURE_2D"),
              ("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_DECAL"),
              ("glTexEnvi", "GL_TEXTURE_ENV", 5, 5), ("glTexEnvi", 5, 5, 5),
              ("glGetTexEnviv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE"),
              ("glGetTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR"),
              ("glTexEnvi", "GL_POINT_SPRITE", "GL_COORD_REPLACE", 1),
              ("glGetTexEnviv", "GL_POINT_SPRITE", "GL_COORD_REPLACE"),
              ("glTexEnvf", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS", 2.75),
              ("glGetTexEnviv", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS"),
              ("glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"),
              ("glGetTexGenfv", "GL_S", "GL_TEXTURE_GEN_MODE"),
              ("glGetIntegerv", "GL_TEXTURE_MATRIX"), ("glGetIntegerv", "GL_TEXTURE_STACK_DEPTH"),
              ("glGetFloatv", "GL_CURRENT_TEXTURE_COORDS"),
              ("glMatrixMode", "GL_TEXTURE"), ("glTranslatef", 1, 2, 3), ("glPushMatrix",),
              ("glActiveTexture", "GL_TEXTURE1"), ("glGetFloatv", "GL_TEXTURE_MATRIX"),
              ("glGetIntegerv", "GL_TEXTURE_STACK_DEPTH"), ("glActiveTexture", 0x84C0 + 8),
              ("glPopMatrix",), ("glMatrixMode", "GL_MODELVIEW"),
              ("glBindTexture", "GL_TEXTURE_2D", 4), ("glGetIntegerv", "GL_TEXTURE_BINDING_2D"),
              ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST"),
              ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 2, 2, 0, "GL_RGBA",
               "GL_UNSIGNED_BYTE", bytes(range(16))),
              ("glGetTexLevelParameteriv", "GL_TEXTURE_2D", 0, "GL_TEXTURE_WIDTH"),
              ("glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"),
              ("glActiveTexture", 0x84C0 + 191), ("glBindTexture", "GL_TEXTURE_2D", 4),
              ("glPushAttrib", 0x00042000), ("glActiveTexture", "GL_TEXTURE2"),
              ("glBindTexture", "GL_TEXTURE_2D", 9), ("glPopAttrib",),
              ("glGetIntegerv", "GL_ACTIVE_TEXTURE"), ("glGetIntegerv", "GL_TEXTURE_BINDING_2D"),
              ("glActiveTexture", "GL_TEXTURE2"), ("glGetIntegerv", "GL_TEXTURE_BINDING_2D"),
              ("glActiveTexture", 0x84C0 + 8), ("glDeleteTextures", [4]),
              ("glGetIntegerv", "GL_TEXTURE_BINDING_2D"), dump]
    return steps


def test_units_past_the_fixed_function_ones():
    """Mesa takes units up to GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS (192): the
    GL 2.1 spec's range for glActiveTexture."""
    compare(_image_unit_steps())


# -- level parameters, proxies ------------------------------------------------------------
INTERNALS = ("GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGB",
             "GL_RGBA", 3, "GL_RGB5", "GL_RGBA4", "GL_RGB5_A1", "GL_LUMINANCE16", "GL_ALPHA12",
             "GL_R3_G3_B2", "GL_RGB10_A2", "GL_RGBA16", "GL_DEPTH_COMPONENT",
             "GL_DEPTH_COMPONENT16", "GL_DEPTH_COMPONENT24", "GL_DEPTH_COMPONENT32")


def _level_steps():
    steps = []
    for i, internal in enumerate(INTERNALS):
        depth = str(internal).startswith("GL_DEPTH")
        fmt = "GL_DEPTH_COMPONENT" if depth else "GL_RGBA"
        steps += [("glTexImage2D", "GL_TEXTURE_2D", i % 3, internal, 3 + i % 2, 2, i % 2, fmt,
                   "GL_FLOAT", None)]
        steps += [(get, "GL_TEXTURE_2D", i % 3, p) for p in LEVEL_PNAMES
                  for get in ("glGetTexLevelParameteriv", "glGetTexLevelParameterfv")]
    steps += [("glTexImage1D", "GL_PROXY_TEXTURE_1D", 0, "GL_RGBA", 32768, 0, "GL_RGBA",
               "GL_UNSIGNED_BYTE", None),
              ("glTexImage2D", "GL_PROXY_TEXTURE_2D", 0, "GL_RGBA8", 64, 32, 1, "GL_RGBA",
               "GL_UNSIGNED_BYTE", None),
              ("glTexImage3D", "GL_PROXY_TEXTURE_3D", 2, "GL_LUMINANCE", 16, 8, 4, 0,
               "GL_LUMINANCE", "GL_UNSIGNED_BYTE", None),
              ("glTexImage2D", "GL_PROXY_TEXTURE_CUBE_MAP", 0, "GL_RGB", 16, 16, 0, "GL_RGB",
               "GL_UNSIGNED_BYTE", None)]
    for proxy in ("GL_PROXY_TEXTURE_1D", "GL_PROXY_TEXTURE_2D", "GL_PROXY_TEXTURE_3D",
                  "GL_PROXY_TEXTURE_CUBE_MAP"):
        steps += [("glGetTexLevelParameteriv", proxy, level, p) for level in (0, 2)
                  for p in LEVEL_PNAMES]
    steps += [("glTexImage2D", "GL_PROXY_TEXTURE_2D", 0, "GL_RGBA8", 32768, 4, 0, "GL_RGBA",
               "GL_UNSIGNED_BYTE", None),
              ("glGetTexLevelParameteriv", "GL_PROXY_TEXTURE_2D", 0, "GL_TEXTURE_WIDTH"),
              ("glGetTexLevelParameteriv", "GL_PROXY_TEXTURE_2D", 0, "GL_TEXTURE_INTERNAL_FORMAT"),
              ("glTexImage2D", "GL_PROXY_TEXTURE_2D", 0, 0, 4, 4, 0, "GL_RGBA",
               "GL_UNSIGNED_BYTE", None),
              dump_unit]
    return steps


def test_level_parameters_and_proxies():
    compare([("glBindTexture", "GL_TEXTURE_2D", 7)] + _level_steps())


# -- glGetTexImage's results -------------------------------------------------------------
READS = (("GL_RGBA", "GL_UNSIGNED_BYTE"), ("GL_RGB", "GL_FLOAT"), ("GL_LUMINANCE", "GL_SHORT"),
         ("GL_LUMINANCE_ALPHA", "GL_UNSIGNED_INT"), ("GL_RGBA", "GL_INT"), ("GL_ALPHA", "GL_BYTE"),
         ("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5"), ("GL_RGBA", "GL_UNSIGNED_SHORT_4_4_4_4"),
         ("GL_BGRA", "GL_UNSIGNED_INT_8_8_8_8_REV"), ("GL_RED", "GL_HALF_FLOAT"),
         ("GL_BGR", "GL_UNSIGNED_BYTE"))
PACK_NAMES = ("GL_PACK_SWAP_BYTES", "GL_PACK_LSB_FIRST", "GL_PACK_ROW_LENGTH",
              "GL_PACK_IMAGE_HEIGHT", "GL_PACK_SKIP_PIXELS", "GL_PACK_SKIP_ROWS",
              "GL_PACK_SKIP_IMAGES", "GL_PACK_ALIGNMENT")


def _pack_state(GL):
    return [GL.glGetIntegerv(getattr(GL, p)) for p in PACK_NAMES]


def _images_setup(GL):
    GL.glBindTexture(GL.GL_TEXTURE_1D, 1)
    GL.glTexImage1D(GL.GL_TEXTURE_1D, 0, GL.GL_RGBA, 5, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    rgba(5, 1, 1))
    GL.glBindTexture(GL.GL_TEXTURE_2D, 2)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 5, 3, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    rgba(5, 3, 2))
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 1, GL.GL_LUMINANCE_ALPHA, 2, 1, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, rgba(2, 1, 3))
    GL.glBindTexture(GL.GL_TEXTURE_3D, 3)
    GL.glTexImage3D(GL.GL_TEXTURE_3D, 0, GL.GL_RGB, 3, 2, 2, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    rgba(3, 2, 4, d=2))
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, 4)
    for face in range(6):
        GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL.GL_RGBA, 2, 2, 0,
                        GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, rgba(2, 2, 10 + face))


def _image_steps():
    steps = []
    for target in ("GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D",
                   "GL_TEXTURE_CUBE_MAP_NEGATIVE_Y"):
        for fmt, typ in READS:
            steps += [("glPixelStorei", "GL_PACK_SWAP_BYTES", 1),
                      ("glPixelStorei", "GL_PACK_ALIGNMENT", 8),
                      ("glPixelStorei", "GL_PACK_IMAGE_HEIGHT", 0),
                      ("glGetTexImage", target, 0, fmt, typ), _pack_state]
    steps += [("glGetTexImage", "GL_TEXTURE_2D", 1, "GL_RGBA", "GL_UNSIGNED_BYTE", None, None),
              ("glGetTexImage", "GL_TEXTURE_2D", 1, "GL_LUMINANCE_ALPHA", "GL_FLOAT"),
              ("glGetTexImage", "GL_TEXTURE_2D", 2, "GL_RGBA", "GL_FLOAT"),
              ("glPixelStorei", "GL_PACK_ROW_LENGTH", 7), ("glPixelStorei", "GL_PACK_SKIP_PIXELS", 1),
              ("glPixelStorei", "GL_PACK_SKIP_ROWS", 1), ("glPixelStorei", "GL_PACK_ALIGNMENT", 4),
              ("glPixelStorei", "GL_PACK_SWAP_BYTES", 1),
              ("glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGB", "GL_UNSIGNED_SHORT",
               np.full(200, 7, np.uint16)),
              ("glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
               np.full((10, 40), 9, np.uint8)),
              ("glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_FLOAT",
               np.zeros(200, np.float64)),
              ("glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
               np.zeros(160, np.uint8), None),
              _pack_state]
    return steps


def test_get_tex_image_results():
    compare(_image_steps(), setup=_images_setup)


# -- display lists (GL 2.1 section 5.4) ----------------------------------------------------
_LIST_PIXELS = {}


def _compile_list(GL):
    data = _LIST_PIXELS[GL.__name__] = rgba(4, 4, 21)
    GL.glNewList(1, GL.GL_COMPILE)
    GL.glBindTexture(GL.GL_TEXTURE_2D, 6)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    data)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_DECAL)
    GL.glTexGeni(GL.GL_S, GL.GL_TEXTURE_GEN_MODE, GL.GL_SPHERE_MAP)
    GL.glActiveTexture(GL.GL_TEXTURE1)
    GL.glBindTexture(GL.GL_TEXTURE_3D, 6)  # (an error when run: 6 is 2D by then)
    GL.glTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR, (0.5, 0.25, 1.0, 0.0))
    names = GL.glGenTextures(2)  # these run now
    resident = GL.glAreTexturesResident(names)
    GL.glBindTexture(GL.GL_TEXTURE_1D, 9)
    GL.glEndList()
    data[:] = 0  # the list keeps the pixels of the call
    return [names, resident, GL.glIsTexture(6), GL.glIsList(1)]


def _call_list(GL):
    GL.glCallList(1)
    return GL.glGetError()


LIST_STEPS = [_compile_list, dump, ("glIsTexture", 6), _call_list, dump,
              ("glActiveTexture", "GL_TEXTURE0"),
              ("glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"),
              ("glNewList", 2, "GL_COMPILE_AND_EXECUTE"),
              ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", "GL_NEAREST"),
              ("glGetTexParameteriv", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER"),
              ("glDeleteTextures", [6]), ("glIsTexture", 6), ("glEndList",),
              ("glGetIntegerv", "GL_TEXTURE_BINDING_2D"), dump_unit]


def test_display_lists():
    compare(LIST_STEPS)


def test_list_draws_its_texture(check):
    """A list that uploads its texture and draws with it, drawn after the
    array changed (the list draws the old pixels)."""
    def scene(GL, GLU):
        data = rgba(4, 4, 33)
        GL.glNewList(1, GL.GL_COMPILE)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 3)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 4, 4, 0, GL.GL_RGBA,
                        GL.GL_UNSIGNED_BYTE, data)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glBegin(GL.GL_QUADS)
        for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)),
                                  ((-0.9, -0.9), (0.9, -0.9), (0.9, 0.9), (-0.9, 0.9))):
            GL.glColor3f(1.0, 0.8, 0.6)
            GL.glTexCoord2f(s, t)
            GL.glVertex2f(x, y)
        GL.glEnd()
        GL.glEndList()
        data[:] = 255
        GL.glCallList(1)
    check(scene, 32, 32)


# -- glPushAttrib / glPushClientAttrib --------------------------------------------------------
def _attrib_changes(GL):
    GL.glActiveTexture(GL.GL_TEXTURE2)
    GL.glBindTexture(GL.GL_TEXTURE_2D, 30)
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, 31)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_ADD)
    GL.glTexGeni(GL.GL_T, GL.GL_TEXTURE_GEN_MODE, GL.GL_OBJECT_LINEAR)
    GL.glTexGenfv(GL.GL_T, GL.GL_EYE_PLANE, (1.0, 2.0, 3.0, 4.0))
    GL.glEnable(GL.GL_TEXTURE_3D)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glEnable(GL.GL_TEXTURE_GEN_R)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glBindTexture(GL.GL_TEXTURE_2D, 1)  # the object bound at the push, changed
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
    GL.glTexParameterf(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_PRIORITY, 0.5)
    GL.glActiveTexture(GL.GL_TEXTURE5)


def _attrib_setup(GL):
    _setup_units(GL)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glActiveTexture(GL.GL_TEXTURE2)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_BLEND)
    GL.glActiveTexture(GL.GL_TEXTURE1)


ATTRIB_STEPS = [dump]
for _mask in (0x00040000, 0x00002000, 0x00042000, 0x000FFFFF):  # TEXTURE, ENABLE, both, all
    ATTRIB_STEPS += [("glPushAttrib", _mask), _attrib_changes, ("glDeleteTextures", [10]),
                     ("glPopAttrib",), dump]
ATTRIB_STEPS += [("glClientActiveTexture", "GL_TEXTURE3"),
                 ("glEnableClientState", "GL_TEXTURE_COORD_ARRAY"),
                 ("glPushClientAttrib", 0xFFFFFFFF), ("glClientActiveTexture", "GL_TEXTURE1"),
                 ("glDisableClientState", "GL_TEXTURE_COORD_ARRAY"),
                 ("glActiveTexture", "GL_TEXTURE6"), ("glPopClientAttrib",),
                 ("glGetIntegerv", "GL_CLIENT_ACTIVE_TEXTURE"),
                 ("glGetIntegerv", "GL_ACTIVE_TEXTURE"),
                 ("glIsEnabled", "GL_TEXTURE_COORD_ARRAY"),
                 ("glPushAttrib", 0x00040000), ("glClientActiveTexture", "GL_TEXTURE0"),
                 ("glPopAttrib",), ("glGetIntegerv", "GL_CLIENT_ACTIVE_TEXTURE")]


def test_attribute_stacks():
    compare(ATTRIB_STEPS, setup=_attrib_setup)


# -- glCopyTexImage from the frame ----------------------------------------------------------
def _draw_frame(GL):
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1, 0, 0); GL.glVertex2f(-1, -1)
    GL.glColor3f(0, 1, 0); GL.glVertex2f(1, -1)
    GL.glColor3f(0, 0, 1); GL.glVertex2f(0, 1)
    GL.glEnd()


def _copies(GL):
    _draw_frame(GL)
    GL.glBindTexture(GL.GL_TEXTURE_2D, 2)
    GL.glCopyTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 2, 3, 8, 6, 0)
    GL.glCopyTexSubImage2D(GL.GL_TEXTURE_2D, 0, 1, 1, 10, 9, 4, 3)
    GL.glBindTexture(GL.GL_TEXTURE_1D, 3)
    GL.glCopyTexImage1D(GL.GL_TEXTURE_1D, 0, GL.GL_LUMINANCE, 0, 7, 16, 0)
    GL.glCopyTexSubImage1D(GL.GL_TEXTURE_1D, 0, 2, 5, 2, 6)
    return [GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE),
            GL.glGetTexImage(GL.GL_TEXTURE_1D, 0, GL.GL_RGBA, GL.GL_FLOAT),
            GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, GL.GL_TEXTURE_INTERNAL_FORMAT)]


def test_copy_tex_image_reads_the_frame():
    got = compare([_copies])
    assert len(set(got[0][1][1][0][1])) > 4  # (bytes of many colors: not a blank frame)


def test_copy_tex_image_drawn(check):
    def scene(GL, GLU):
        _draw_frame(GL)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 2)
        GL.glCopyTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 16, 16, 0)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
        GL.glBegin(GL.GL_QUADS)
        for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)),
                                  ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0))):
            GL.glTexCoord2f(s, t)
            GL.glVertex2f(x, y)
        GL.glEnd()
    check(scene, 32, 32)
