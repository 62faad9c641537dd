"""Fog (GL 2.1 section 3.10), as Mesa 22.3 implements it.

The state is validated as Mesa's fog.c validates it and hangs on the State as
``state.fog``.  Drawing follows Mesa's fixed-function programs: the vertex
stage forms the fog coordinate as ffvertex_prog.c's build_fog does (the
absolute eye z from the modelview's third row, or the fog coordinate
attribute), the fragment stage applies ff_fragment_shader.cpp's
emit_fog_instructions after texturing and the color sum, with the
parameters prog_statevars.c forms on the CPU in GLfloat
(gl_FogParamsOptimizedMESA).  The program key holds (mode, distance mode)
only: start, end, density and color are uniforms.
"""
import struct

import numpy as np

from . import program, queries
from .constants import (
    GL_EXP, GL_EXP2, GL_EYE_PLANE, GL_EYE_PLANE_ABSOLUTE_NV, GL_EYE_RADIAL_NV, GL_FOG,
    GL_FOG_COLOR, GL_FOG_COORD, GL_FOG_COORD_ARRAY, GL_FOG_COORD_SRC, GL_FOG_DENSITY,
    GL_FOG_DISTANCE_MODE_NV, GL_FOG_END, GL_FOG_INDEX, GL_FOG_MODE, GL_FOG_START,
    GL_FRAGMENT_DEPTH, GL_LINEAR,
)
from .errors import GL_INVALID_ENUM, GL_INVALID_VALUE

# GL_NV_fog_distance, which Mesa's llvmpipe exposes (and so accepts in glFog).

# ff_fragment_shader.cpp's FOG_LINEAR, FOG_EXP, FOG_EXP2 (the key's mode).
MODES = {GL_LINEAR: 1, GL_EXP: 2, GL_EXP2: 3}
# ffvertex_prog.c's fog distance modes (the key's source).
FDM_EYE_RADIAL, FDM_EYE_PLANE, FDM_EYE_PLANE_ABS, FDM_FROM_ARRAY = 0, 1, 2, 3
DISTANCE_MODES = {GL_EYE_RADIAL_NV: FDM_EYE_RADIAL, GL_EYE_PLANE: FDM_EYE_PLANE,
                  GL_EYE_PLANE_ABSOLUTE_NV: FDM_EYE_PLANE_ABS}

M_LOG2E = 1.4426950408889634074
ONE_DIV_SQRT_LN2 = 1.201122408786449815  # (prog_statevars.c)


def _f32(x):
    return float(np.float32(x))


class FogState:
    """glFog's state (Mesa's gl_fog_attrib); GL_FOG itself is a capability."""

    def __init__(self, state):
        self.state = state
        self.mode = GL_EXP
        self.density = 1.0
        self.start = 0.0
        self.end = 1.0
        self.index = 0.0
        self.color = (0.0, 0.0, 0.0, 0.0)  # clamped to [0, 1], as glGet and drawing read it
        self.source = GL_FRAGMENT_DEPTH
        self.distance_mode = GL_EYE_PLANE_ABSOLUTE_NV
        self.serial = 0

    def _set(self, name, value):
        """Mesa's `if (old == new) return; FLUSH_VERTICES`: the pending batch
        is drawn only if the value really changes."""
        if getattr(self, name) != value:
            self.state._touch()
            setattr(self, name, value)
            self.serial += 1

    def set(self, pname, p):
        """glFogfv(pname, p) with p's GLfloats (four, zero-padded): Mesa's
        _mesa_Fogfv, its checks and its no-op on an equal value."""
        error = self.state.error
        p = tuple(p) + (0.0,) * (4 - len(p))
        if pname == GL_FOG_MODE:
            m = _enum(p[0])
            if m not in MODES:
                return error(GL_INVALID_ENUM)
            self._set("mode", m)
        elif pname == GL_FOG_DENSITY:
            if p[0] < 0.0:
                return error(GL_INVALID_VALUE)
            self._set("density", _f32(p[0]))
        elif pname == GL_FOG_START:
            self._set("start", _f32(p[0]))
        elif pname == GL_FOG_END:
            self._set("end", _f32(p[0]))
        elif pname == GL_FOG_INDEX:
            self._set("index", _f32(p[0]))
        elif pname == GL_FOG_COLOR:
            self._set("color", tuple(_f32(min(max(0.0, v), 1.0)) for v in p[:4]))
        elif pname == GL_FOG_COORD_SRC:
            m = _enum(p[0])
            if m not in (GL_FOG_COORD, GL_FRAGMENT_DEPTH):
                return error(GL_INVALID_ENUM)
            self._set("source", m)
        elif pname == GL_FOG_DISTANCE_MODE_NV:
            m = _enum(p[0])
            if m not in DISTANCE_MODES:
                return error(GL_INVALID_ENUM)
            self._set("distance_mode", m)
        else:
            return error(GL_INVALID_ENUM)
        return None

    # -- glPushAttrib(GL_FOG_BIT) ---------------------------------------------------
    def snapshot(self):
        return (self.color, self.density, self.start, self.end, self.index, self.mode)

    def restore(self, saved):
        """Mesa's glPopAttrib(GL_FOG_BIT) (attrib.c): color, density, start,
        end, index and mode are set back; the coordinate source and the
        distance mode are not."""
        (self.color, self.density, self.start, self.end, self.index, self.mode) = saved
        self.serial += 1

    # -- drawing --------------------------------------------------------------
    def distance(self):
        """The key's source: ffvertex_prog.c translate_fog_distance_mode."""
        if self.source == GL_FOG_COORD:
            return FDM_FROM_ARRAY
        return DISTANCE_MODES[self.distance_mode]

    def params(self):
        """gl_FogParamsOptimizedMESA, as prog_statevars.c forms it in GLfloat."""
        end, start, density = self.end, self.start, self.density
        val = 1.0 if end == start else _f32(-1.0 / _f32(end - start))
        return (val, _f32(end * -val), _f32(density * M_LOG2E), _f32(density * ONE_DIV_SQRT_LN2))


def _enum(v):
    """(GLenum) (GLint) of a GLfloat parameter."""
    try:
        return int(v) & 0xFFFFFFFF
    except (ValueError, OverflowError):
        return -1


def state_of(state):
    fog = getattr(state, "fog", None)
    if fog is None:
        fog = state.fog = FogState(state)
    return fog


# -- the program key ----------------------------------------------------------------
def _key(state, cls, renderer):
    if not state.caps[GL_FOG]:
        return None
    fog = state.fog
    return (MODES[fog.mode], fog.distance())


def _mesa_eye_computed(key):
    """Whether Mesa's vertex program has the eye position when it builds the
    fog coordinate (build_fog comes after build_lighting, before texgen):
    a positional light, or a local viewer with a specular exponent."""
    lt = key.lighting
    if lt is None:
        return False
    return any(not d for _, d, _, _ in lt.lights) or bool(lt.local_viewer
                                                          and not lt.shininess_zero)


def _defines(value, key):
    mode, source = value
    lines = [f"#define FF_FOG {mode}", f"#define FF_FOG_SOURCE {source}"]
    if source != FDM_FROM_ARRAY and _mesa_eye_computed(key):
        lines.append("#define FF_FOG_EYE 1")
    return lines


def _attributes(value, key):
    return ("a_fogcoord",) if value[1] == FDM_FROM_ARRAY else ()


def _upload(renderer, prog, key):
    fog = renderer.state.fog
    serial = ("fog", fog.serial)
    if prog.uploaded.get("u_fog_params") != serial:
        prog.set("u_fog_params", serial, struct.pack("4f", *fog.params()))
        prog.set("u_fog_color", serial, struct.pack("4f", *fog.color))
    source = key.fog[1]
    if source == FDM_FROM_ARRAY:
        return
    # The slots' modelviews (column-major, GLfloat): the eye z is their third
    # row's DP4 with the position; the radial distance needs them whole.
    name = "u_fog_modelview" if source == FDM_EYE_RADIAL else "u_fog_eye_z"
    serial = ("fogmv", renderer._slots_serial)
    if prog.uploaded.get(name) != serial:
        modelviews = renderer._slots[0]
        if source == FDM_EYE_RADIAL:
            data = b"".join(struct.pack("16f", *m) for m in modelviews)
        else:
            data = b"".join(struct.pack("4f", m[2], m[6], m[10], m[14]) for m in modelviews)
        prog.set(name, serial, data)


program.register_feature(program.Feature("fog", _key, _defines, _attributes, _upload))


# -- glBitmap ---------------------------------------------------------------------------
def bitmap_defines(state):
    """The bitmap program's fog lines (renderer.GlyphAtlas.program_for).
    Mesa draws a bitmap as a quad through a pass-through vertex shader that
    writes no fog coordinate, with the fixed-function fragment program: the
    fragments are fogged with coordinate 0 (measured: LINEAR gives
    end / (end - start), EXP and EXP2 leave the color), not with the raster
    distance."""
    if not state.caps[GL_FOG]:
        return ()
    return (f"#define FF_FOG {MODES[state.fog.mode]}",)


def bitmap_upload(state, prog):
    fog = state.fog
    for name, values in (("u_fog_params", fog.params()), ("u_fog_color", fog.color)):
        if name in prog:
            prog[name].write(struct.pack("4f", *values))


# -- glGet ----------------------------------------------------------------------------
queries.register({
    "GL_FOG_MODE": ("e", lambda s: (s.fog.mode,)),
    "GL_FOG_DENSITY": ("f", lambda s: (s.fog.density,)),
    "GL_FOG_START": ("f", lambda s: (s.fog.start,)),
    "GL_FOG_END": ("f", lambda s: (s.fog.end,)),
    "GL_FOG_INDEX": ("f", lambda s: (s.fog.index,)),
    "GL_FOG_COLOR": ("n", lambda s: s.fog.color),
    "GL_FOG_COORD_SRC": ("e", lambda s: (s.fog.source,)),
    GL_FOG_DISTANCE_MODE_NV: ("e", lambda s: (s.fog.distance_mode,)),
    "GL_CURRENT_FOG_COORD": ("f", lambda s: (s.asm.current_fog(),)),
    "GL_FOG_COORD_ARRAY": ("b", lambda s: (s.client.enabled[GL_FOG_COORD_ARRAY],)),
    "GL_FOG_COORD_ARRAY_TYPE": ("e", lambda s: (s.client.arrays[GL_FOG_COORD_ARRAY].type,)),
    "GL_FOG_COORD_ARRAY_STRIDE": ("i", lambda s: (s.client.arrays[GL_FOG_COORD_ARRAY].stride,)),
})
