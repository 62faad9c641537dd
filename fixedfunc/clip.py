"""User clip planes (GL 2.1 section 2.12): glClipPlane, glGetClipPlane and
the GL_CLIP_PLANEi enables, as Mesa 22.3 keeps and llvmpipe draws them.

State (``state.clip``, a :class:`ClipPlanes`), as Mesa's clip.c keeps it:
glClipPlane transforms the plane by the inverse modelview at the call
(_mesa_transform_vector, in GLfloat: texture.transform_plane) into
``eye`` (EyeUserPlane).  What is drawn with is the clip-space plane
(_ClipUserPlane = EyeUserPlane times the inverse projection), which Mesa
forms at glEnable, at glClipPlane of an enabled plane and, for every
enabled plane, when the projection changed (matrix.c update_projection);
a glPopAttrib(GL_TRANSFORM_BIT) that gives an enabled plane its old eye
plane back leaves the clip-space plane as it was until one of those.  The
draw module (llvmpipe: PIPE_CAP_CLIP_PLANES, so no lowering) gets those
planes (st_atom_clip.c: the clip-space ones for fixed function) and clips
the clip-space position against them.

Drawing (the ProgramKey field ``clip_planes``: the mask of enabled planes;
the planes themselves are the uniform ``u_clip_plane``):

* lines and filled polygons: the vertex stage writes gl_ClipDistance[i] =
  dot4(position, plane) as draw_pipe_clip.c's getclipdist forms it in C
  (x*a + y*b + z*c + w*d, each step rounded, no fused multiply-add), so
  the core clipper (the same draw module, with clip distances) cuts at the
  same t and makes the same vertices;
* points: the draw module culls a point whose clip mask has a user plane's
  bit (clip_point_guard_xy), the mask being draw_llvm.c generate_clipmask's
  sum: a product, then three fused multiply-adds; the vertex stage does
  that test for legacy points (clip_vertex.glsl) and writes no distance,
  and hands core GL that sum as the distance of points it rasterizes
  itself (point sprites; POINTS_BIT in the key's value);
* polygons in glPolygonMode(GL_LINE / GL_POINT): the unfilled pass's
  clipper (unfilled_clip.glsl) takes the user planes after the six of the
  volume, bits 6 + i, with the same mask and distances, and the edge along
  a user plane is drawn (draw_pipe_clip.c: NVIDIA's behaviour);
* smooth quads: a vertex outside a user plane sends its chunk through the
  draw pipeline, which splits quads provoking-last (:func:`prepare`,
  vertexdata.USER_PLANES);
* glRasterPos: rastpos.c userclip_point (:func:`raster_clipped`);
* a GLSL program with a vertex shader: Mesa hands the draw module the eye
  planes instead, which it tests against gl_ClipVertex, or gl_Position
  where the shader writes none (glsl.py's epilogue, and the unfilled
  pass's clipper with the interpolated gl_ClipVertex).
"""
import struct

import numpy as np

from . import program, vertexdata
from .capabilities import CLIP_PLANES, MAX_CLIP_PLANES
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION
from .matrix import analysed, f32, inverse_of
from .primitives import POINT_CLASS
from .texture import transform_plane
from .constants import (GL_CLIP_DISTANCE0, GL_CLIP_DISTANCE1, GL_CLIP_DISTANCE2, GL_CLIP_DISTANCE3,
                        GL_CLIP_DISTANCE4, GL_CLIP_DISTANCE5, GL_CLIP_DISTANCE6, GL_CLIP_DISTANCE7,
                        GL_CLIP_PLANE0)

_ZERO = (0.0, 0.0, 0.0, 0.0)
assert CLIP_PLANES == tuple(range(GL_CLIP_PLANE0, GL_CLIP_PLANE0 + 8))  # (ClipPlanes.mask)

__all__ = []


class ClipPlanes:
    """The user clip planes of a context (``state.clip``)."""

    def __init__(self, state):
        self.state = state
        self.eye = [_ZERO] * MAX_CLIP_PLANES    # EyeUserPlane
        self.clip = [_ZERO] * MAX_CLIP_PLANES   # _ClipUserPlane, as last formed
        self.dirty = 0          # planes Mesa forms again before the next draw
        self.mask_drawn = 0     # the planes enabled at the last draw
        self.projection_drawn = None  # the projection (snapshot) of the last draw
        self.serial = 0         # bumped when ``clip`` changes (uniform uploads)
        self.eye_serial = 0     # bumped when ``eye`` changes (a user program's uniforms)

    def mask(self):
        """The enabled planes (bit i: GL_CLIP_PLANE0 + i)."""
        c = self.state.caps  # (per draw: spelled out)
        return (c[GL_CLIP_DISTANCE0] | c[GL_CLIP_DISTANCE1] << 1 | c[GL_CLIP_DISTANCE2] << 2
                | c[GL_CLIP_DISTANCE3] << 3 | c[GL_CLIP_DISTANCE4] << 4
                | c[GL_CLIP_DISTANCE5] << 5 | c[GL_CLIP_DISTANCE6] << 6 | c[GL_CLIP_DISTANCE7] << 7)

    # -- the calls -------------------------------------------------------------
    def clip_plane(self, plane, equation):
        """glClipPlane (clip.c _mesa_ClipPlane)."""
        p = plane - GL_CLIP_PLANE0
        if not 0 <= p < MAX_CLIP_PLANES:
            return self.state.error(GL_INVALID_ENUM)
        mv = self.state.modelview
        mv.analyse()  # (_math_matrix_analyse when dirty, then its inverse)
        eye = transform_plane(tuple(f32(v) for v in equation[:4]), mv.inverse())
        if eye == self.eye[p]:  # (TEST_EQ_4V: nothing happens)
            return
        self.state._touch()
        self.eye[p] = eye
        self.eye_serial += 1
        self.dirty |= 1 << p

    def get_clip_plane(self, plane):
        p = plane - GL_CLIP_PLANE0
        if not 0 <= p < MAX_CLIP_PLANES:
            return self.state.error(GL_INVALID_ENUM)
        return np.array(self.eye[p], np.float64)

    # -- glPushAttrib(GL_TRANSFORM_BIT) -----------------------------------------
    def snapshot(self):
        return tuple(self.eye)

    def restore(self, saved):
        """attrib.c: the eye planes come back as they are (COPY_4V, no
        _ClipUserPlane update); only a plane the pop enables is formed anew
        (_mesa_set_enable), which :meth:`refresh` sees as newly enabled."""
        if list(saved) != self.eye:
            self.eye = list(saved)
            self.eye_serial += 1

    # -- drawing -----------------------------------------------------------------
    def refresh(self, projection):
        """The clip-space planes for a draw under ``projection`` (a matrix
        snapshot): formed for the planes enabled since the last draw or set
        since, and for all enabled planes if the projection changed."""
        mask = self.mask()
        again = (self.dirty | (mask & ~self.mask_drawn)) & mask
        if projection is not self.projection_drawn:
            again = mask
            self.projection_drawn = projection
        self.mask_drawn = mask
        self.dirty &= ~mask
        if again:
            inv = _projection_inverse(self.state, projection)
            for p in range(MAX_CLIP_PLANES):
                if again & (1 << p):
                    plane = transform_plane(self.eye[p], inv)
                    if plane != self.clip[p]:
                        self.clip[p] = plane
                        self.serial += 1
        return mask


def _projection_inverse(state, projection):
    """Mesa's inverse of the projection (update_projection analyses it): the
    stack's own when ``projection`` is its current matrix, else a copy's."""
    stack = state.projection
    if stack.snapshot(False) is projection:
        stack.analyse()
        return stack.inverse()
    flags, mtype, inv, inv_flags = analysed(list(projection), projection.flags,
                                            projection.type, projection._inv,
                                            projection._inv_flags)
    return inverse_of(projection, mtype, inv, inv_flags)


def _dot4(v, plane):
    """dot4 / userclip_point in C: x*a + y*b + z*c + w*d, each step in GLfloat."""
    s = f32(f32(v[0] * plane[0]) + f32(v[1] * plane[1]))
    s = f32(s + f32(v[2] * plane[2]))
    return f32(s + f32(v[3] * plane[3]))


def raster_clipped(state, clip):
    """rastpos.c userclip_point: whether the raster position at clip-space
    ``clip`` is outside an enabled plane (glRasterPos's state update forms
    the planes first, as a draw's does)."""
    c = state.clip
    if not c.mask():
        return False
    mask = c.refresh(state.projection.snapshot(False))
    return any(mask & (1 << p) and _dot4(clip, c.clip[p]) < 0.0
               for p in range(MAX_CLIP_PLANES))


# -- the program key ------------------------------------------------------------------
POINTS_BIT = 0x100  # (in the key's value: a draw of points, see _defines)


def _key(state, cls, renderer):
    """The enabled planes' mask; POINTS_BIT added for points, which the
    draw module culls by the clip mask alone."""
    mask = state.clip.mask()
    if not mask:
        return None
    return mask | POINTS_BIT if cls == POINT_CLASS else mask


def _user_vertex_shader(renderer):
    """Whether a user program's vertex shader draws: then Mesa hands the
    draw module the eye planes (st_atom_clip.c use_eye), which it tests
    against gl_ClipVertex, or gl_Position where the shader writes none
    (glsl.py's epilogue)."""
    up = renderer.user_program
    link = getattr(up, "executable", None) if up is not None else None
    return link is not None and link.vs is not None


def _clips_itself(key):
    """Whether the draw's geometry stage clips as the draw module does: the
    line stipple's lines (stipple_geometry.glsl), smooth points culled whole
    by the clip mask (aapoint_geometry.glsl; fuzz seed 1014): no core
    clipping then."""
    return bool(key.raster) and ("line_stipple" in key.raster or "point_smooth" in key.raster)


def _defines(value, key):
    """FF_CLIP_PLANES (the mask, and POINTS_BIT for points) and, where the
    core clipper clips, FF_CLIP_DISTANCES: gl_ClipDistance[i] for each
    enabled plane i: the distance as draw_pipe_clip.c takes it, or for
    points drawn as core's (sprites: key.points is 0) the clip mask's sum,
    whose sign alone culls them."""
    lines = [f"#define FF_CLIP_PLANES {value}"]
    if not key.points and not key.unfilled and not _clips_itself(key):
        distance = "ff_clip_mask_sum" if value & POINTS_BIT else "ff_clip_distance"
        lines.append("#define FF_CLIP_DISTANCES " + " ".join(
            f"gl_ClipDistance[{i}] = {distance}(gl_Position, u_clip_plane[{i}]);"
            for i in range(MAX_CLIP_PLANES) if value & (1 << i)))
    return lines


def prepare(renderer, key, slots):
    """Before a draw: its clip-space planes, which the draw module's clip
    test also uses to decide how llvmpipe splits quads (vertexdata.py)."""
    if not key.clip_planes or _user_vertex_shader(renderer):
        # (a user program's clip vertex is not known here: its quads split
        # by the clip volume alone)
        vertexdata.USER_PLANES = ()
        return
    c = renderer.state.clip
    mask = c.refresh(slots[1][0])
    vertexdata.USER_PLANES = tuple(c.clip[p] for p in range(MAX_CLIP_PLANES) if mask & (1 << p))


def native(renderer, mask):
    """Core GL's GL_CLIP_DISTANCEi enables: the planes whose distances the
    vertex stage writes (none for points and the unfilled pass, which
    clip for themselves)."""
    applied = renderer._applied
    now = applied.get("clip_distances")
    if now == mask:
        return
    raw = renderer.raw
    for i in range(MAX_CLIP_PLANES):
        bit = 1 << i
        if now is None or (now ^ mask) & bit:
            (raw.glEnable if mask & bit else raw.glDisable)(GL_CLIP_DISTANCE0 + i)
    applied["clip_distances"] = mask


def _upload(renderer, program_, key):
    c = renderer.state.clip
    mask = c.refresh(renderer._slots[1][0])
    native(renderer, 0 if key.points or key.unfilled or _clips_itself(key) else mask)
    if _user_vertex_shader(renderer):
        program_.set("u_clip_plane", ("eye", c.eye_serial),
                     struct.pack("32f", *(v for plane in c.eye for v in plane)))
    else:
        program_.set("u_clip_plane", ("clip", c.serial),
                     struct.pack("32f", *(v for plane in c.clip for v in plane)))


program.register_feature(program.Feature("clip_planes", key=_key, defines=_defines,
                                         upload=_upload))


# -- the gl functions ---------------------------------------------------------------
def _export(func):
    __all__.append(func.__name__)
    return func


def _equation(equation):
    values = np.ravel(np.asarray(equation, np.float64))
    if values.size != 4:  # (PyOpenGL: "Expected 32 byte array", for more values too)
        raise ValueError(f"glClipPlane needs 4 plane coefficients, got {values.size}")
    return tuple(float(v) for v in values)


@_export
def glClipPlane(plane, equation):
    _gl._s.clip_plane(int(plane), _equation(equation))


@_export
def glGetClipPlane(plane, equation=None):
    state = _gl._ctx.state
    if state.asm.mode is not None:
        # (PyOpenGL hands back the array it made, which Mesa left alone)
        state.error(GL_INVALID_OPERATION)
        return np.zeros(4, np.float64) if equation is None else equation
    values = state.clip.get_clip_plane(int(plane))
    if values is None:
        return np.zeros(4, np.float64) if equation is None else equation
    return _gl._fill(equation, values)


from . import gl as _gl  # noqa: E402  (at the bottom: gl re-exports this module)
