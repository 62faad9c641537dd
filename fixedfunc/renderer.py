"""Draw time: batch -> key -> cached program -> dirty uniforms -> one draw.

The renderer turns the assembler's batch into core GL.  Raster state is
mirrored: ``_set`` issues a GL call only when the wanted value differs from
the one last applied, and the whole mirror is forgotten (``invalidate``)
when user code may have touched GL behind fixedfunc's back through
``ctx.mgl``.
"""
import itertools
import math
import operator
import os
import struct

import numpy as np

from . import fragment, uniforms
from .driver import Driver
from .immediate import (COLOR, FOGCOORD, ITEMSIZE, NORMAL, RECORD, SECONDARY, TEXCOORD,
                        TEXCOORD_TAGS)
from .primitives import TRIANGLE_CLASS
from .feedback import FeedbackStage
from .lighting import Material
from . import rasterization
from . import fog  # (bitmaps: fog.py)
from . import colorsum  # (bitmaps: colorsum.py)
from . import clip
from .program import FEATURES, ProgramCache
from .statekey import build_key
from .immediate import TEXCOORD_COLUMNS as _TEXCOORD_COLUMNS
from .matrix import DIRTY as _MATRIX_DIRTY, MATRIX_IDENTITY
from .texture import TEXTURE_SLOTS, TexturingKey
from .texture_program import needs_eye as _texgen_needs_eye, reads_primary as _texenv_reads_primary
from .vertexdata import STRIPS_DIRECT, StreamSource, facing_runs
from .constants import (
    GL_BACK, GL_BLEND, GL_CCW, GL_COLOR_BUFFER_BIT, GL_COLOR_MATERIAL, GL_COLOR_SUM,
    GL_CULL_FACE, GL_DEPTH_BUFFER_BIT, GL_DEPTH_TEST, GL_FILL, GL_FRONT, GL_FRONT_AND_BACK,
    GL_LIGHTING, GL_LINE_SMOOTH, GL_NEAREST, GL_NEGATIVE_ONE_TO_ONE, GL_POINTS, GL_POLYGON_OFFSET_FILL,
    GL_PRIMITIVE_RESTART, GL_PROGRAM_POINT_SIZE, GL_SCISSOR_TEST, GL_STENCIL_BUFFER_BIT,
    GL_RENDERER, GL_TRIANGLE_STRIP, GL_UNSIGNED_SHORT, GL_UPPER_LEFT,
)

_FACE_BITS = {GL_FRONT: 1, GL_BACK: 2}
# The scene-flush policy (Renderer.scene_limit).  llvmpipe bins every draw
# into one scene and rasterizes it only when the scene is flushed (glFlush,
# glFinish, a fence, a readback: lp_setup_flush -> lp_setup_rasterize_scene
# -> lp_rast_queue_scene), so a frame drawn at once is binned whole on the
# calling thread and only then rasterized, its rasterizer threads idle until
# the end and the scene's bins large.  A glFlush once SCENE_WORK vertices (an
# index each, times the instances) were issued since the last one hands each
# part to the rasterizer threads while the next is binned; the pixels are the
# same (the scenes are rasterized in order, straight into the buffers).
# The count is llvmpipe's work, roughly: its binning is per triangle, and a
# triangle is about one index of a strip, three of a list.  Measured
# (dlist_lights, 200k strip triangles, 2 CPUs, the machine otherwise idle):
# wall 23.0 ms a frame unflushed; 14.0 at 16K, 13.5 at 32K, 14.4 at 64K
# vertices a scene; CPU 25.3 -> 22.3 / 20.4 / 20.6 ms: the instructions are
# the same (callgrind), the bins are read while still in cache, and smaller
# scenes cost more per scene.  None: no flushes.
SCENE_WORK = 32768
# The renderers whose rasterizer runs on the CPU, by GL_RENDERER: the policy's
# only ones (a GPU's driver flushes on its own).
_CPU_RASTERIZERS = (b"llvmpipe", b"softpipe")
# Renderer._key builds each key afresh too and fails on a cached key that
# differs (a change of state that forgot its State.key_serial bump).
CHECK_KEYS = os.environ.get("FIXEDFUNC_CHECK_KEYS") == "1"
_FILLED = (GL_FILL, GL_FILL)
_D4 = struct.Struct("4d")
# The current values a draw reads where its source has no column (_constants),
# by stream tag: the column's name, and how the record's four values become it.
_CURRENT = {NORMAL: ("a_normal", "normal"),
            FOGCOORD: ("a_fogcoord", "fog"), SECONDARY: ("a_secondary", None)}
_CURRENT.update({tag: (_TEXCOORD_COLUMNS[u], None) for u, tag in enumerate(TEXCOORD_TAGS)})
_NO_TEXCOORDS = ((0.0, 0.0, 0.0, 1.0),) * 8


# An immediate batch's seeded columns (immediate.ATTRIBUTE_TAGS): one with no
# record in the batch is a broadcast of the current value, which the draw
# reads as a constant instead of uploading it per vertex (StreamSource).
_SEEDED_COLUMNS = frozenset(("a_color", "a_normal", "a_texcoord"))


def window_xform(viewport, frame_height):
    """Mesa's viewport transform for a window-system frame (y down), as
    window_pars.glsl reads it: scale x, translate x, scale y, translate y.

    _mesa_get_viewport_xform gives scale (w/2, h/2) and translation
    (x + w/2, y + h/2); st_atom_viewport flips y for a window (Y_0_TOP):
    scale -h/2, translation frame height - (y + h/2).  All exact in float.
    """
    x, y, w, h = viewport
    half_w, half_h = 0.5 * w, 0.5 * h
    return struct.pack("4f", half_w, half_w + x, -half_h, frame_height - (half_h + y))


def depth_xform(depth_range):
    """Mesa's viewport transform of z (_mesa_get_viewport_xform, with
    GL_NEGATIVE_ONE_TO_ONE): scale (f - n) / 2, translate (n + f) / 2."""
    n, f = depth_range
    return struct.pack("2f", (f - n) / 2.0, (n + f) / 2.0)


# The inputs a user fragment shader reads flat under GL_FLAT (Renderer.draw).
_FLAT_INPUTS = frozenset(("gl_Color", "gl_SecondaryColor"))  # (a user fragment shader's)

# Sync objects (GL 3.2), core GL's own: fixedfunc's GL 2.1 has no such names.
_SYNC_GPU_COMMANDS_COMPLETE, _SYNC_FLUSH_COMMANDS_BIT = 0x9117, 0x1
_TIMEOUT_IGNORED = 0xFFFFFFFFFFFFFFFF


class Renderer(Driver):
    """The driver of one context's state (driver.py): it draws ``state``
    with moderngl ``mgl`` and the GL functions ``raw`` into the frame of
    ``frame`` (the Context); ``on_stale``, the Context's, sets fixedfunc's
    GL state again after moderngl code ran."""

    def __init__(self, mgl, raw, state, frame, on_stale):
        self.mgl = mgl
        self.raw = raw
        self.state = state
        self.frame = frame
        # The frame's height: Mesa draws into a window with y flipped, and
        # points land where that arithmetic puts them (window_xform).
        self.frame_width, self.frame_height = state.viewport[2:]
        # Mesa draws into a window-system frame (a window, or the reference's
        # pbuffer) upside down, first row at the top (st_atom_viewport), and
        # its rasterizer's rounding depends on that: interpolated colors and
        # depths come out differently in an FBO.  GL_UPPER_LEFT clip control
        # makes Mesa's state tracker draw our FBO the same way (it inverts
        # the viewport, the winding and the edge rule, as for a window).
        raw.glClipControl(GL_UPPER_LEFT, GL_NEGATIVE_ONE_TO_ONE)
        self.asm = state.asm
        self.programs = ProgramCache(mgl, raw)
        self.vbo = mgl.buffer(reserve=1 << 16, dynamic=True)
        # The unfilled pass's de-indexed vertices (see StreamSource.bind).
        self.unfilled_vbo = mgl.buffer(reserve=1 << 16, dynamic=True)
        self.ibo = mgl.buffer(reserve=1 << 14, dynamic=True)
        self.ibo_indices = None  # the read-only index list ibo holds (upload_indices)
        # llvmpipe's draw module reads a draw's vertex buffers while the draw
        # call runs (no binned scene refers to them), so rewriting one in
        # place never waits; orphaning it instead costs a fresh allocation
        # that llvmpipe zeroes (llvmpipe_resource_create).  Other GLs get
        # the usual orphaning (stream_upload).
        self.rewrite_vertices = "llvmpipe" in mgl.info.get("GL_RENDERER", "")
        self.draws = 0
        self.batches = 0
        # The scene-flush policy (SCENE_WORK): the vertices issued since the
        # GL below last flushed, the limit (None where the rasterizer is no
        # CPU's: never), and the glFlushes it made (ctx.stats' scene_flushes).
        self.scene_work = 0
        self.scene_limit = SCENE_WORK if (raw.glGetString(GL_RENDERER) or b"").startswith(
            _CPU_RASTERIZERS) else None
        self.scene_flushes = 0
        self._applied = {}
        # moderngl code ran (fixedfunc.interop): set every piece of GL state
        # again before the next draw, clear or read (on_stale does it).
        self.stale = False
        self.on_stale = on_stale
        # llvmpipe's stale rasterizer after smooth lines (_aaline_rebind)
        self._aaline_chain = False
        self._offset_drawn = None
        self._rebind_draw = None
        # Matrix slots: the MVP matrices the pending batch's segments were
        # issued under, one per distinct state of the matrix stacks.
        self.max_slots = self.programs.matrix_slots
        self.max_instances = self.programs.instance_slots  # (draw_list)
        self._slot_modelview = []  # per slot: a copy of the modelview matrix
        self._slot_projection = []  # per slot: a copy of the projection matrix
        self._slot_count = 0
        self._slot_serial = None
        self._slots = self._slots_serial = None  # the draw's slots (see draw, capture_key)
        # Texture slots (texture.TextureState._rebind_in_batch): per matrix
        # slot, unit 0's texture when its glBegin came; a glBindTexture that
        # keeps the program's shape takes a new slot instead of a draw.
        self._slot_textures = []
        self._texture_slots = None  # the draw's (distinct textures, slot -> index)
        # What identifies the matrices a draw's slots hold, for the uniform
        # caches: ("batch", n) for the n-th immediate-mode batch, ("now",
        # modelview serial, projection serial) for a draw under the current
        # matrices.  The two kinds never compare equal, so a batch drawn after
        # an array or list draw never takes that draw's matrices for its own.
        self._batch_id = 0
        self._matrices_for = None
        self._matrices = {}
        self._lights_for = None
        self._material_uniforms = {}  # (lt.serial, material_bits) -> (materials, products, scene)
        self._object_lights_for = self._products_for = None
        # (their values, made when those serials change: see _upload)
        self._object_lights = self._products = self._scene_colors = None
        self._object_lights_inputs = None
        self._point_for, self._point_values = None, {}
        self._window_for, self._window_values = None, (b"", b"")
        self._texture_for, self._texture_values = None, {}
        self._color_current = False  # the draw's (see draw)
        self.secondary_current = None  # the draw's (see draw, capture_key; colorsum.py)
        self._array_colors = False  # the draw's (see draw)
        self._texcoord_current = 0  # the draw's (see draw)
        self._lights = self._materials = {}
        self.bitmaps = []  # glBitmap quads waiting to be drawn: 6 vertices of 13 floats each
        self.bitmap_texcoords = []  # per queued glyph: its 8 units' raster coordinates
        self.user_program = None  # the GLSLState while a glUseProgram program is current
        # glRenderMode(GL_SELECT): what takes each draw instead (selection.py)
        self.capture = None
        self.material_color = None  # (see draw)
        self.user_matrices = None  # its batch's matrices (matrix_slot)
        self._glyphs = None  # the glyph atlas of glBitmap (see bitmap())
        # Display-list geometry called again and again with only values
        # changed in between (matrices, materials): one instanced draw
        # (see draw_list).  ``instances`` is the pending one, or None.
        self.instances = None
        self._instances = 1  # the instance count of the draw being made
        self._constant_override = None  # its current values (see _constants)
        self.instance_vbo = mgl.buffer(reserve=4 * self.max_instances * 45, dynamic=True)
        self._instance_data = None  # (what instance_vbo holds from its start: _draw_instances)
        self._mat_snap_for, self._mat_snap = None, None
        self._key_for = self._key_made = None  # (the last key and what it read: _key)
        self._current_for, self._current_values = None, None
        self._current_made = (None, None, ())
        self._current_color = None
        # The renderer-side parts of other modules' stages, one each.
        self.stipple_counters = rasterization.StippleCounters(mgl)  # (the line stipple's)
        self.feedback_stage = FeedbackStage()  # (GL_FEEDBACK's programs, its reset flag)
        self._init_gl()

    def _init_gl(self):
        # Points take their size from glPointSize, as in GL 1.x.
        self.raw.glDisable(GL_PROGRAM_POINT_SIZE)
        # moderngl turns primitive restart on when it makes a context; no
        # index list of fixedfunc holds the restart index, and while it is on
        # llvmpipe's draw module reads every index of a draw looking for it
        # (draw_pt_arrays_restart: ~2% of a large display list's frame).  Off
        # for fixedfunc's draws, as moderngl had it for moderngl's code
        # (modern_state).
        if self.primitive_restart is None:
            self.primitive_restart = bool(self.raw.glIsEnabled(GL_PRIMITIVE_RESTART))
        self.raw.glDisable(GL_PRIMITIVE_RESTART)

    primitive_restart = None  # (whether moderngl had it on)

    def modern_state(self):
        """Put back what fixedfunc's draws change of the state moderngl's
        code relies on (before moderngl code runs, or the state goes back to
        its owner); the next draw sets fixedfunc's again (invalidate)."""
        if self.primitive_restart:
            self.raw.glEnable(GL_PRIMITIVE_RESTART)

    def invalidate(self):
        """Forget what GL state was applied; the next draw sets it all."""
        self._applied.clear()
        self._init_gl()

    # -- the frame (the Context's calls) -------------------------------------------
    def resize(self, width, height):
        """The frame is now ``width`` x ``height`` (Context._resize_frame)."""
        self.frame_width, self.frame_height = width, height

    def mark_stale(self):
        """moderngl code ran, or may have (fixedfunc.interop): every piece of
        GL state is set again before the next draw, clear or read (on_stale)."""
        self.stale = True

    def resynced(self):
        """The context set fixedfunc's GL state again (Context._resync): not
        stale, and what was applied forgotten, so the next draw sets it all."""
        self.stale = False
        self.invalidate()

    # -- raster state mirror ----------------------------------------------
    def mirror(self, name, value, apply):
        """Set a piece of the GL below's state through the mirror:
        ``apply(value)`` unless ``name`` (a key of the renderer's choosing:
        "viewport", ("stencil_mask", 0), ...) last had ``value`` (forgotten
        by invalidate).  For renderer-side code in other modules
        (fragment.sync, pixelrect.PixelDrawer)."""
        if self._applied.get(name) != value:
            apply(value)
            self._applied[name] = value

    def mirror_enable(self, cap, on):
        """glEnable/glDisable of ``cap`` on the GL below through the mirror
        (see mirror)."""
        if self._applied.get(cap) != on:
            (self.raw.glEnable if on else self.raw.glDisable)(cap)
            self._applied[cap] = on

    _set, _enable = mirror, mirror_enable  # (the renderer's own calls' names)

    def sync_common(self):
        """Apply the state every draw and clear shares."""
        if self.stale:
            self.on_stale()
        s, raw, a = self.state, self.raw, self._applied
        # (each piece as mirror() sets it, its test written out: a draw's
        # fixed cost, ~25 pieces; the same tests, calls and order)
        v = s.viewport
        if a.get("viewport") != v:
            self._raw_viewport(v)
            a["viewport"] = v
        v = s.color_mask
        if a.get("color_mask") != v:
            raw.glColorMask(*v)
            a["color_mask"] = v
        v = s.depth_mask
        if a.get("depth_mask") != v:
            raw.glDepthMask(v)
            a["depth_mask"] = v
        fragment.sync(self)  # (scissor, stencil, blend equations, logic op, ...)

    def _sync_draw(self):
        s, raw = self.state, self.raw
        self.sync_common()
        a, caps = self._applied, s.caps
        # (as sync_common: mirror's and mirror_enable's tests written out)
        v = s.depth_range
        if a.get("depth_range") != v:
            raw.glDepthRange(*v)
            a["depth_range"] = v
        on = caps[GL_DEPTH_TEST]
        if a.get(GL_DEPTH_TEST) != on:
            (raw.glEnable if on else raw.glDisable)(GL_DEPTH_TEST)
            a[GL_DEPTH_TEST] = on
        v = s.depth_func
        if a.get("depth_func") != v:
            raw.glDepthFunc(v)
            a["depth_func"] = v
        on = caps[GL_BLEND]
        if a.get(GL_BLEND) != on:
            (raw.glEnable if on else raw.glDisable)(GL_BLEND)
            a[GL_BLEND] = on
        v = s.blend_func
        if a.get("blend_func") != v:
            raw.glBlendFuncSeparate(*v)
            a["blend_func"] = v
        v = s.front_face
        if a.get("front_face") != v:
            raw.glFrontFace(v)
            a["front_face"] = v
        v = rasterization.native_point_size(s)
        if a.get("point_size") != v:
            raw.glPointSize(v)
            a["point_size"] = v
        v = s.line_width
        if a.get("line_width") != v:
            raw.glLineWidth(v)
            a["line_width"] = v
        clip.native(self, 0)  # (a clipping pass enables its planes: clip.py)
        # (core keeps these: the same llvmpipe stages as Mesa's compatibility profile)
        for cap in (GL_LINE_SMOOTH, GL_POLYGON_OFFSET_FILL):
            on = caps[cap]
            if a.get(cap) != on:
                (raw.glEnable if on else raw.glDisable)(cap)
                a[cap] = on
        v = s.polygon_offset
        if a.get("polygon_offset") != v:
            raw.glPolygonOffset(*v)
            a["polygon_offset"] = v

    def _raw_viewport(self, v):
        """glViewport in the frame's rows: the frame is drawn upside down
        (see __init__), so GL's y counts from the top."""
        x, y, w, h = v
        self.raw.glViewport(x, self.frame_height - y - h, w, h)

    def _set_cull(self, face):
        """Native culling for this pass: None (off) or GL_FRONT/BACK/FRONT_AND_BACK."""
        self._enable(GL_CULL_FACE, face is not None)
        if face is not None:
            self._set("cull_face", face, self.raw.glCullFace)

    def sync_window_quad(self, front_face=None, depth_range=True):
        """The raster state for a quad in window coordinates over the whole
        frame (glBitmap's, pixelrect.PixelDrawer's glDrawPixels quads): a
        draw's state (_sync_draw), no culling, winding ``front_face`` if
        given, the viewport the whole frame, and with ``depth_range`` the
        depth range [0, 1] (the quad's z is a depth)."""
        self._sync_draw()
        self._set_cull(None)
        if front_face is not None:
            self._set("front_face", front_face, self.raw.glFrontFace)
        frame = (0, 0, self.frame_width, self.frame_height)
        self._set("viewport", frame, self._raw_viewport)
        if depth_range:
            self._set("depth_range", (0.0, 1.0), lambda v: self.raw.glDepthRange(*v))

    # -- clearing -----------------------------------------------------------
    def clear_new_stencil(self):
        """A new frame's stencil to 0 (as its color and depth: the Context's
        resize), through the state mirror: unscissored, all bits written."""
        raw = self.raw
        self._enable(GL_SCISSOR_TEST, False)
        self._set(("stencil_mask", 0), 0xFF, lambda v: raw.glStencilMaskSeparate(GL_FRONT, v))
        self._set("clear_stencil", 0, raw.glClearStencil)
        raw.glClear(GL_STENCIL_BUFFER_BIT)

    def clear(self, mask):
        self.flush()
        if self.capture is not None:  # (_mesa_Clear clears in GL_RENDER only)
            return
        s, raw = self.state, self.raw
        if mask & GL_COLOR_BUFFER_BIT and not s.caps[GL_SCISSOR_TEST]:
            self._throttle(raw)
        self.sync_common()
        self._set("clear_color", s.clear_color, lambda v: raw.glClearColor(*v))
        self._set("clear_depth", s.clear_depth, raw.glClearDepth)
        self._set("clear_stencil", s.clear_stencil, raw.glClearStencil)
        raw.glClear(mask & (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT))

    _frame_fence = None  # (the fence of the last whole-frame clear)

    def _throttle(self, raw):
        """A whole-frame color clear starts a frame: keep at most one frame
        in llvmpipe's queue behind it, as Mesa's DRI frontend does at each
        SwapBuffers (dri_flush: a new fence, then the previous frame's
        waited for).  A headless program has no swap: without this, a loop
        that never reads back piles its frames into llvmpipe's scenes (each
        holds up to 36 MB of bins, lp_scene.h LP_SCENE_MAX_SIZE; up to 64
        of them, lp_setup_context.h MAX_SCENES), and a scene keeps its
        blocks until it is reused (lp_setup_get_empty_scene ->
        lp_scene_end_rasterization): RSS grew by 1 GB.  The fence flushes
        the frame before (pipe->flush); nothing else changes."""
        fence = raw.glFenceSync(_SYNC_GPU_COMMANDS_COMPLETE, 0)
        self.scene_work = 0  # (the fence flushed: gl_flushed)
        previous, self._frame_fence = self._frame_fence, fence
        if previous:
            raw.glClientWaitSync(previous, _SYNC_FLUSH_COMMANDS_BIT, _TIMEOUT_IGNORED)
            raw.glDeleteSync(previous)

    # -- drawing ----------------------------------------------------------
    def flush(self, list_draw=False):
        """Draw the pending immediate-mode batch, if any.

        ``list_draw``: the batch is a display list's replayed geometry, which
        Mesa draws as indexed draws (GL_QUADS split provoking-last)."""
        if self.instances is not None:
            self._draw_instances()
        if self.bitmaps:
            self._draw_bitmaps()  # (glBitmap drew what was pending before them)
        asm = self.asm
        if not asm.segments:
            return
        try:
            self._draw_batch(asm, list_draw)
        finally:
            # (the batch's views of the stream are gone with _draw_batch's
            # frame: the stream is reset in place)
            asm.reset()
            self._slot_count = 0
            self._slot_modelview = []
            self._slot_projection = []
            self._slot_textures = []
            self._texture_slots = None
            self._batch_id += 1

    def _draw_batch(self, asm, list_draw):
        """flush's draws of the pending batch, in runs."""
        batch = asm.build()
        columns = {"a_position": batch.positions, "a_color": batch.attributes[COLOR],
                   "a_normal": batch.attributes[NORMAL][:, :3],
                   "a_texcoord": batch.attributes[TEXCOORD]}
        for index, values in batch.materials.items():
            columns[f"a_mat{index}"] = values
        for index, values in batch.generics.items():
            columns[f"a_generic{index}"] = values
        for unit, values in batch.texcoords.items():  # texcoord units 1-7 the batch set
            columns[f"a_texcoord{unit}"] = values
        if batch.fogcoord is not None:  # (glFogCoord in the batch: fog.py)
            columns["a_fogcoord"] = batch.fogcoord
        if batch.secondary is not None:  # (glSecondaryColor in the batch: colorsum.py)
            columns["a_secondary"] = batch.secondary
        segments = [seg[:3] for seg in batch.segments]
        columns["a_slot"] = self._slot_column(batch)
        slots = [seg[3] for seg in batch.segments]
        # Each run of segments whose color is (or is not) the current
        # color is drawn on its own, in order: in Mesa they are different
        # draws of vbo_exec (its vertex format changes between them).
        current = asm.segment_current
        # (and, for a user program, each run of segments whose draw sees
        # one color-material color: glsl.py's material uniforms)
        material = asm.segment_material if self.user_program is not None else current
        # (and each run whose texture coordinates are, or are not, the
        # current values: their varyings differ the same way)
        tex_current = asm.segment_texcoord_current
        sec_current = asm.segment_secondary_current  # (and the secondary color's)
        n = len(current)
        if n and all(flags.count(flags[0]) == n for flags in (current, material, tex_current,
                                                              sec_current)):
            runs = [0, n]  # (one run, found at C speed: a batch's usual case)
        else:
            runs = [0] + [i for i in range(1, n) if current[i] != current[i - 1]
                          or material[i] != material[i - 1]
                          or tex_current[i] != tex_current[i - 1]
                          or sec_current[i] != sec_current[i - 1]]
            runs.append(n)
        self._texture_slots = self._batch_texture_slots()
        for a, b in zip(runs, runs[1:]):
            # glEdgeFlag: the spec keeps edge flags to polygons, triangles and
            # quads, but Mesa applies them to strips and fans too: so do we.
            source = StreamSource(columns, segments[a:b], asm.vertex_material_mask,
                                  quads_split_last=list_draw, edge_flags=batch.edge_flags,
                                  segment_slots=slots[a:b])
            source.segment_table = batch.segment_table[a:b]
            source.segment_draws = asm.segment_draw[a:b]
            source.color_current = current[a]
            source.constant_columns = _SEEDED_COLUMNS
            source.edge_flag_culls = batch.edge_flag_culls
            if batch.line_resets is not None:
                source.line_resets = batch.line_resets[a:b]
            source.texcoord_current = tex_current[a]
            source.secondary_current = sec_current[a]
            source.material_color = material[a] if material is not current else None
            self.draw(asm.batch_class, source,
                      (self._slot_modelview, self._slot_projection), ("batch", self._batch_id))

    def _batch_texture_slots(self):
        """(distinct textures, each slot's index among them) when the batch's
        slots sample more than one texture on unit 0, else None."""
        textures = self._slot_textures
        current = self.state.textures.units[0].current()
        # (one texture all along is the current one's draw; but a batch whose
        # texture was rebound after its last glBegin samples the old one)
        if not textures or all(t is current for t in textures):
            return None
        distinct, index = [], []
        for t in textures:
            for k, d in enumerate(distinct):
                if d is t:
                    break
            else:
                k = len(distinct)
                distinct.append(t)
            index.append(k)
        return distinct, index

    def draw_now(self, cls, source):
        """Draw ``source`` with the current matrices (arrays, display lists)."""
        self.flush()
        self._texture_slots = None
        self.asm.reset_format()  # FLUSH_FOR_DRAW
        # (what glCallList of a prebuilt chunk or glColor between array draws
        # appended is only current values: without it the stream would grow
        # by every list call of a frame that has no glBegin)
        self.asm.compact()
        s = self.state
        s.texture.analyse()
        self.draw(cls, source, ([s.modelview.snapshot()], [s.projection.snapshot(False)]),
                  ("now", s.modelview.serial, s.projection.serial))

    # -- display-list geometry as instances ---------------------------------
    def _material_snapshot(self, lt):
        """Both faces' material properties as one list, taken once per change
        of the materials (a new list, never changed: instances keep it)."""
        front, back = lt.materials
        self._mat_snap = front.props + back.props
        self._mat_snap_for = lt.material_serial
        return self._mat_snap

    def draw_list(self, cls, source, finals=None):
        """A display list's prebuilt geometry (a StaticSource), drawn with the
        current state: as one instance of a pending instanced draw; then the
        records ``finals`` (the list's last current values) issued.

        Consecutive calls of the same geometry whose state differs only in
        values that go per instance (the modelview and projection, by matrix
        slot; the material, by per-instance material columns) are one draw:
        each call costs a few snapshots, not a draw.  Every other change of
        what a draw depends on draws the pending instances first (State._touch,
        glBegin, a different source, new current values), so each instance
        is drawn with the state of its call.  Instances of one draw are
        rasterized in order, each a pass of its own through llvmpipe's draw
        module (draw_pt.c draws instance by instance), as separate draws are.
        What cannot be drawn so (unfilled or non-triangle geometry, quad
        strips, whose split depends on each call's clip test, a user program,
        GL_SELECT/GL_FEEDBACK) is drawn now."""
        pending = self.instances
        if pending is not None and pending.source is source:
            # The same geometry again with nothing appended to the stream
            # since the last call (no new current values: the same length, no
            # reset) and the projection as it was: what the full path below
            # reads is what it read then, but the modelview and the material
            # (and the lighting is on where the instances have a shininess).
            asm, s = self.asm, self.state
            proj = s.projection
            if (pending.stream_at == (len(asm.stream), asm.resets, proj.serial, proj.flags)
                    and len(pending.modelviews) < self.max_instances
                    and not asm.segments and not self.bitmaps):
                material = None
                shininess = pending.shininess
                if shininess is not None:
                    lt = s.lighting
                    material = self._mat_snap
                    if self._mat_snap_for != lt.material_serial:
                        # (_material_snapshot's, without its call: a
                        # glMaterial per object is frequent)
                        front, back = lt.materials
                        material = self._mat_snap = front.props + back.props
                        self._mat_snap_for = lt.material_serial
                    # (whether glColor came since a glPopAttrib, shininess[2],
                    # changes only with the stream or by a glPopAttrib, which
                    # draws the pending ones)
                    if material[4] != shininess[0] or material[9] != shininess[1]:
                        material = False  # (the full path draws the pending ones)
                if material is not False:
                    # (the projection and the current color are the last
                    # call's: _Instances.fill repeats them)
                    pending.modelviews.append(s.modelview.snapshot())
                    pending.materials.append(material)
                    if finals is None:
                        asm.reset_format()  # FLUSH_FOR_DRAW
                    else:  # (and the records after it, in one step)
                        # The stream ends with ``finals`` where they are the
                        # full path's: it left them there (append_current
                        # appends, or finds them there), as each shortcut
                        # since (list_called), with nothing appended since.
                        # (not empty: pending.finals; after the stream's
                        # seeds; no segments: see above)
                        ends = finals is pending.finals
                        if CHECK_KEYS and ends:  # (the check mode tests it)
                            assert asm.stream[-(len(finals) // ITEMSIZE):].tobytes() == finals, \
                                "the shortcut's stream does not end with the list's records"
                        asm.list_called(finals, ends)
                    return
        s = self.state
        asm = self.asm
        # (while instances of ``source`` are pending, what lets it be drawn
        # so holds: each change of it draws them first)
        if pending is None or pending.source is not source:
            if (cls != TRIANGLE_CLASS or source._strips or source.vertex_edge_flags is not None
                    or self.user_program is not None or self.capture is not None
                    or s.polygon_mode != _FILLED):
                source.edge_flag = 1.0 if asm.current_edge_flag() else 0.0
                self.draw_now(cls, source)
                if finals is not None:
                    asm.append_current(finals)
                return
        if asm.segments or self.bitmaps:
            self.flush()
            pending = None
        asm.reset_format()  # FLUSH_FOR_DRAW
        asm.compact()
        current = self._current_columns(source)
        material = shininess = None
        caps = s.caps
        if caps[GL_LIGHTING]:
            lt = s.lighting
            material = self._mat_snap if self._mat_snap_for == lt.material_serial \
                else self._material_snapshot(lt)
            # (the shininess shapes the program: materials.shininess_is_zero;
            # with color material, whether glColor came since a glPopAttrib)
            shininess = (material[4], material[9],
                         caps[GL_COLOR_MATERIAL] and asm.color_set_since_freeze)
        projection = s.projection.snapshot(False)
        if pending is not None and (
                pending.source is not source or len(pending.modelviews) >= self.max_instances
                or (current is not pending.current and not pending.same_current(current))
                or shininess != pending.shininess
                # (a user clip plane's clip-space equation is one per draw: clip.py)
                or (pending.clipping and projection is not pending.projections[-1]
                    and projection != pending.projections[-1])):
            self._draw_instances()
            pending = None
        if pending is None:
            pending = self.instances = _Instances(cls, source, current, shininess,
                                                  bool(s.clip.mask()), s)
        else:
            pending.fill()
        pending.modelviews.append(s.modelview.snapshot())
        pending.projections.append(projection)
        pending.materials.append(material)
        pending.colors.append(None if "a_color" in source.present else self._current_color)
        proj = s.projection
        pending.stream_at = (len(asm.stream), asm.resets, proj.serial, proj.flags)
        pending.finals = finals or None  # (records, not empty: the shortcut's list_called)
        if finals is not None:
            asm.append_current(finals)

    def _current_columns(self, source):
        """The current values the draw of ``source`` reads as constants (the
        columns it lacks), as _constants would find them, but the color (in
        ``_current_color``): kept up to date by reading only the records
        appended since the last call."""
        asm = self.asm
        stream = asm.stream
        n = len(stream)
        cached = self._current_for
        values = self._current_values
        if cached is not None and cached[1] == n and cached[0] == asm.resets:
            made = self._current_made
            if made[0] is values and made[1] is source.present:
                return made[2]  # (nothing appended since: what the last call found)
        if cached is None or (cached[0] == asm.resets and cached[1] > n):
            self._current_color = asm.current(COLOR)
            values = {"a_normal": asm.current(NORMAL)[:3] + (1.0,),
                      "a_fogcoord": (asm.current_fog(), 0.0, 0.0, 1.0),
                      "a_secondary": asm.current_secondary()}
            for unit, name in enumerate(_TEXCOORD_COLUMNS):
                values[name] = asm.current_texcoord(unit)
            start = n
        elif cached[0] != asm.resets:
            # A reset keeps the current values (Assembler.reset): the stream
            # starts with them again, and the values it holds no record of
            # are its *_start ones.
            start = 0
            for name, value in zip(_TEXCOORD_COLUMNS[1:], asm.texcoord_start[1:]):
                values = _changed_value(values, self._current_values, name, tuple(value))
            values = _changed_value(values, self._current_values, "a_fogcoord",
                                    (asm.fog_start, 0.0, 0.0, 1.0))
            values = _changed_value(values, self._current_values, "a_secondary",
                                    tuple(asm.secondary_start))
        else:
            start = cached[1]
        for i in range(start, n, RECORD):
            tag = stream[i]
            if tag == COLOR:  # (per instance: draw_list)
                self._current_color = tuple(stream[i + 1:i + RECORD])
                continue
            entry = _CURRENT.get(tag)
            if entry is not None:
                values = _changed_value(values, self._current_values, entry[0],
                                        _current_value(entry[1], stream, i))
        self._current_for, self._current_values = (asm.resets, n), values
        present = source.present
        made = self._current_made
        if made[0] is values and made[1] is present:
            return made[2]  # (the same values for the same columns: the same tuple)
        out = tuple((name, value) for name, value in values.items() if name not in present)
        self._current_made = (values, present, out)
        return out

    def _draw_instances(self):
        """Draw the pending instances (see draw_list): up to max_instances calls
        of one source, their matrices in the slots, a_slot per instance, the
        material properties that differ between them per instance."""
        pending, self.instances = self.instances, None
        # (the calls' own current colors: fill() repeats the last one for the
        # shortcut's calls, which leaves the distinct ones as they are)
        colors = pending.colors
        color = colors[0]
        one_color = color is not None and (
            all(map(operator.is_, colors, itertools.repeat(color)))
            or len({repr(c) for c in colors}) == 1)
        pending.fill()
        cls, source, serial = pending.cls, pending.source, pending.serial
        modelviews, projections, materials = (pending.modelviews, pending.projections,
                                              pending.materials)
        s = self.state
        n = len(modelviews)
        names, varying, lt, saved = [("a_slot", 1)], 0, None, None
        columns = []  # (after the a_slot column: its values 0..n-1, _slot_column_bytes)
        first = materials[0]
        if first is not None:
            lt = s.lighting
            # (consecutive instances of one material share its snapshot; a
            # property varies when its values differ, -0.0 and 0.0 counting as
            # one: lit colors are sums of products clamped, which no sign of
            # zero changes)
            for i, values in enumerate(zip(*materials)) if n > 1 else ():
                if values.count(values[0]) != n:  # (unchanged ones: identical)
                    varying |= 1 << i
                    names.append((f"a_mat{i}", 4))
                    if len(first[i]) == 4:
                        column = _float32_rows(values, 4)
                    else:  # (the shininess: (s, 0, 0, 1), as _constants gives it)
                        column = np.zeros((n, 4), np.float32)
                        column[:, 3] = 1.0
                        column[:, :1] = values
                    columns.append(column)
            if lt.materials[0].props + lt.materials[1].props != first:
                # The material of the instances, not the one current now: the
                # uniforms (and the key: shininess) take the first instance's.
                saved = lt.materials
                front, back = Material(), Material()
                front.props, back.props = list(first[:5]), list(first[5:])
                lt.materials = [front, back]
                lt.material_serial += 1
        override = dict(pending.current)
        if one_color:
            override["a_color"] = color  # (one current color for all: a constant)
        elif color is not None:
            names.append(("a_color", 4))
            columns.append(np.array(pending.colors, np.float32))
        if columns:
            columns.insert(0, np.frombuffer(_slot_column_bytes(n), np.float32).reshape(n, 1))
            data = np.concatenate(columns, axis=1).tobytes()
        else:  # (the slot column alone: the concatenation of it alone)
            data = _slot_column_bytes(n)
        if data != self._instance_data:  # (a buffer holding these bytes is not written again)
            self.instance_vbo.write(data)
            self._instance_data = data
        self._texture_slots = None
        s.texture.analyse()
        self._instances = n
        self._constant_override = override
        asm = self.asm
        frozen = asm.color_frozen_at
        if pending.shininess is not None and s.caps[GL_COLOR_MATERIAL]:
            # The key sees color material as the calls did: whether a glColor
            # came after a glPopAttrib's restored color (attribs.py) then.
            asm.color_frozen_at = None if pending.shininess[2] else math.inf
        try:
            # (one instance: the matrices draw_now would name so, uploaded once)
            self.draw(cls, InstancedSource(source, tuple(names), varying),
                      (modelviews, projections), serial if n == 1 else ("instances", self._batch_id))
        finally:
            asm.color_frozen_at = frozen
            self._instances = 1
            self._constant_override = None
            self._batch_id += 1
            if saved is not None:
                lt.materials = saved
                lt.material_serial += 1

    def texture_rebound(self, obj):
        """glBindTexture of ``obj`` on unit 0 in the middle of a batch: True
        when the batch can go on with it (a new slot at the next glBegin),
        False when it must be drawn first (bitmaps waiting, a user program,
        no room for another texture or slot)."""
        if self.bitmaps or self.user_program is not None or self.instances is not None:
            return False
        if self.asm.segments:
            distinct = {id(t) for t in self._slot_textures} | {id(obj)}
            if len(distinct) > TEXTURE_SLOTS or self._slot_count >= self.max_slots:
                return False
        self._slot_serial = None  # (the next glBegin takes a slot of its own)
        return True

    def matrix_slot(self):
        """The slot holding the current matrices, for the glBegin being issued.

        A new slot is taken only when a matrix changed since the last one; when
        all are taken, the batch is drawn first.
        """
        s = self.state
        if s.texture.flags & _MATRIX_DIRTY:  # (MatrixStack.analyse's test, inline)
            s.texture.analyse()  # as Mesa's draw validation does
        serial = (s.modelview.serial, s.projection.serial)
        if serial != self._slot_serial or not self._slot_count:
            # (a user program reads one matrix state per draw: glsl.py)
            if self._slot_count == self.max_slots or (self.user_program is not None
                                                      and self._slot_count):
                self.flush()
            elif self._slot_count and s.projection.snapshot(False) \
                    is not self._slot_projection[-1] and s.clip.mask():
                self.flush()  # (one clip-space plane per draw: clip.py)
            # Copies (the stacks' tops change in place), as Mesa's draw
            # validation sees them (MatrixStack.snapshot).  The products
            # are formed for all slots at once when the batch is drawn.
            self._slot_modelview.append(s.modelview.snapshot())
            self._slot_projection.append(s.projection.snapshot(False))
            self._slot_textures.append(s.textures.units[0].current())
            if self.user_program is not None:  # (its state uniforms: glsl.py upload)
                self.user_matrices = (self._slot_modelview[-1], self._slot_projection[-1],
                                      s.projection.snapshot(True), s.texture.snapshot(True))
            self._slot_count += 1
            self._slot_serial = serial
        return self._slot_count - 1

    def _key(self, cls, vertex_material=0, unfilled=0, palette=False):
        """The canonical program key for drawing this primitive class now:
        the last one built while nothing it reads changed (issue 13).  The
        state's part is ``state.key_serial``, bumped by each State._touch and
        enable; the rest, which moves without one, is named here: the draw's
        shape and inputs, the bound textures (textures.key(), a rebind in a
        batch) and texture stacks, the shininess (list instances' materials,
        glMaterial outside a batch), glColor since a glPopAttrib, a user
        program, the frame's samples.  CHECK_KEYS builds every key afresh
        and compares (tests/test_program.py runs files so)."""
        s = self.state
        units = s.textures.key()
        props = s.lighting.materials
        caps = s.caps
        inputs = (s.key_serial, cls, vertex_material, unfilled, palette, self._color_current,
                  self._array_colors, self._texcoord_current, self.secondary_current,
                  self._texture_slots is None, units, props[0].props[4][0] == 0.0,
                  props[1].props[4][0] == 0.0,
                  caps[GL_COLOR_MATERIAL] and self.asm.color_set_since_freeze,
                  self.user_program is None, self.frame.samples,
                  units and tuple(stack.serial for stack in s.texture_stacks[:len(units)]))
        if inputs == self._key_for:
            key = self._key_made
            if CHECK_KEYS:
                fresh = build_key(self, cls, vertex_material, unfilled, palette)
                assert fresh == key, f"stale program key: cached {key}, built {fresh}"
            return key
        key = self._key_made = build_key(self, cls, vertex_material, unfilled, palette)
        self._key_for = inputs
        return key

    def texcoords_constant(self, units):
        """Whether every enabled unit's coordinates are the current value, not
        varying: none generated, the texture matrix the identity (Mesa's
        filter_fp_input_mask: _TexGenEnabled | _TexMatEnabled | the vertex
        format).  Mesa's fragment program then reads them as a constant
        (gl_CurrentAttribFrag), which an interpolation of equal values under
        a perspective can miss by an ulp: a texel boundary then moves."""
        current = self._texcoord_current
        stacks = self.state.texture_stacks
        for u, ukey in enumerate(units):
            if ukey is None:
                continue
            if not current >> u & 1 or any(ukey.texgen):
                return False
            stack = stacks[u]
            stack.analyse()
            if stack.type != MATRIX_IDENTITY:
                return False
        return True

    def capture_key(self, cls, source, slots, slot_serial):
        """The program key of ``source``'s draw, its inputs set up as draw()
        sets them (the color, secondary color, texture coordinates and
        material color that are current, the slots' matrices) for a draw made
        elsewhere: the feedback stage's transform feedback of the vertex
        stage."""
        self._color_current = source.color_current
        self._array_colors = getattr(source, "array_colors", False)
        current = getattr(source, "texcoord_current", None)
        if current is None:
            current = sum(1 << u for u, name in enumerate(_TEXCOORD_COLUMNS)
                          if name not in source.present)
        self._texcoord_current = current
        self.secondary_current = getattr(source, "secondary_current", None)
        if self.secondary_current is None:
            self.secondary_current = "a_secondary" not in source.present
        self.material_color = getattr(source, "material_color", None)
        key = self._key(cls, source.vertex_material_mask, palette=len(slots[0]) > 1)
        self._slots, self._slots_serial = slots, slot_serial
        return key

    def count_draw(self):
        """One more draw made (the stats' ``draws``) by a renderer-side
        helper drawing itself (pixelrect.PixelDrawer)."""
        self.draws += 1

    def draw(self, cls, source, slots, slot_serial):
        """Draw ``source`` as primitive class ``cls`` with the current state."""
        if self.capture is not None:  # (GL_SELECT: nothing is drawn)
            return self.capture(self, cls, source, slots, slot_serial)
        s = self.state
        # (instances of a list call: each its slot, by gl_InstanceID)
        palette = (2 if self._instances > 1 else 1) if len(slots[0]) > 1 else 0
        # The color is the current color, not interpolated (program.make_key).
        self._color_current = source.color_current
        self._array_colors = getattr(source, "array_colors", False)
        # The secondary color is the current one, not varying (colorsum.py):
        # a batch's runs and a list's chunks say; other sources lack the column.
        self.secondary_current = getattr(source, "secondary_current", None)
        if self.secondary_current is None:
            self.secondary_current = "a_secondary" not in source.present
        # The units whose coordinates are the current value (not in the
        # source's columns, or not in vbo_exec's format for a batch).
        self._texcoord_current = getattr(source, "texcoord_current", None)
        if self._texcoord_current is None:
            present = source.present
            self._texcoord_current = sum(1 << u for u, name in enumerate(_TEXCOORD_COLUMNS)
                                         if name not in present)
        # The color GL_COLOR_MATERIAL has put in the material for this draw
        # (None: the last copy's, an array or list draw's; immediate.py).
        self.material_color = getattr(source, "material_color", None)
        key = self._key(cls, source.vertex_material_mask, palette=palette)
        filled = s.polygon_mode == (GL_FILL, GL_FILL)
        # llvmpipe splits quads differently when its draw pipeline is engaged
        # (unfilled polygons, or vertices outside the clip volume: the clip
        # test needs the slots' matrices) than when it is not; see vertexdata.py.
        # Under GL_FLAT only where Mesa's fragment program reads a color
        # varying (a flat input for llvmpipe): the primary color where it is
        # no current value (color_current) and the texture environments read
        # it, or a secondary color summed, lit or varying; with none, quads
        # take the direct split (fuzz seeds 80228, 71034).  A user fragment
        # shader has them where it names gl_Color or gl_SecondaryColor.
        user = self.user_program
        fs = user.executable.fs if user is not None and user.executable is not None else None
        flat = key.flat and (
            bool(fs.used & _FLAT_INPUTS) if fs is not None else (
                (not key.color_current and _texenv_reads_primary(key.texture))
                or key.color_sum == colorsum.VARYING
                or (key.lighting is not None and (key.lighting.separate_specular
                                                  or s.caps[GL_COLOR_SUM]))))
        if not filled:
            provoking_last = True
        elif flat:  # (quad strips split as unflat on the direct path: vertexdata.py)
            provoking_last = True if rasterization.uses_pipeline(s, cls) else STRIPS_DIRECT
        else:
            provoking_last = rasterization.uses_pipeline(s, cls)
        clip.prepare(self, key, slots)  # (the user planes' clip test too: clip.py)
        indices, edges = source.indices(provoking_last, slots)
        if indices is None:
            return  # only incomplete primitives: nothing to draw
        self.batches += 1
        self._slots, self._slots_serial = slots, slot_serial
        rasterization.prepare(self, cls, source, slots, indices, edges)  # (the stipple's counters)
        self._sync_draw()
        if cls != TRIANGLE_CLASS:
            self._set_cull(None)
            self._draw(key, cls, source, provoking_last, False)
            return
        front_mode, back_mode = s.polygon_mode
        culled = s.cull_face_mode if s.enabled(GL_CULL_FACE) else None
        if getattr(source, "edge_flag_culls", False):
            # A constant false edge flag culls the faces drawn unfilled
            # (st_atom_rasterizer.c, edgeflag_culls_prims), the points and
            # edges the clipper makes along a user plane too (fuzz seed 6139).
            gone = {f for f, m in ((GL_FRONT, front_mode), (GL_BACK, back_mode)) if m != GL_FILL}
            if culled is not None:
                gone |= {GL_FRONT, GL_BACK} if culled == GL_FRONT_AND_BACK else {culled}
            if len(gone) == 2:
                return
            culled = gone.pop() if gone else None
        if filled:
            self._set_cull(culled)
            self._draw(key, cls, source, provoking_last, False)
            return
        # Front and back faces differ, or are not filled: one pass per
        # distinct mode, each pass drawing only the faces in that mode.
        drawn = {GL_FRONT: culled not in (GL_FRONT, GL_FRONT_AND_BACK),
                 GL_BACK: culled not in (GL_BACK, GL_FRONT_AND_BACK)}
        if front_mode != back_mode and drawn[GL_FRONT] and drawn[GL_BACK]:
            self._draw_in_order(key, cls, source, provoking_last, palette, indices, slots)
            return
        for mode in dict.fromkeys((front_mode, back_mode)):
            faces = [f for f, m in ((GL_FRONT, front_mode), (GL_BACK, back_mode))
                     if m == mode and drawn[f]]
            if not faces and not self._zero_area_drawn(mode):
                continue
            self._draw_pass(key, cls, source, provoking_last, palette, mode, faces)

    def _pass(self, key, cls, source, palette, mode, faces):
        """(program key, unfilled, face mask) of the pass drawing ``faces``
        in ``mode``, with the cull state it needs applied."""
        if mode == GL_FILL:
            other = GL_BACK if faces == [GL_FRONT] else GL_FRONT
            self._set_cull(None if len(faces) == 2 else other)
            return key, False, 0
        self._set_cull(None)
        mask = sum(_FACE_BITS[f] for f in faces)
        if self._zero_area_drawn(mode):
            mask |= 4
        return self._key(cls, source.vertex_material_mask, mode, palette), True, mask

    def _zero_area_drawn(self, mode):
        """Whether triangles of zero window area are drawn in ``mode``.
        Mesa's cull stage counts them as back facing, its unfilled stage
        as clockwise: so they survive unless back faces are culled, and are
        drawn in the mode of the clockwise side (the front one under
        glFrontFace(GL_CW), even when front faces are culled)."""
        s = self.state
        if s.enabled(GL_CULL_FACE) and s.cull_face_mode in (GL_BACK, GL_FRONT_AND_BACK):
            return False
        cw_mode = s.polygon_mode[0] if s.front_face != GL_CCW else s.polygon_mode[1]
        return mode != GL_FILL and cw_mode == mode

    def _draw_pass(self, key, cls, source, provoking_last, palette, mode, faces):
        pass_key, unfilled, mask = self._pass(key, cls, source, palette, mode, faces)
        self._draw(pass_key, cls, source, provoking_last, unfilled, face_mask=mask)

    def _draw_in_order(self, key, cls, source, provoking_last, palette, indices, slots):
        """Front and back faces both drawn, in different modes: Mesa draws
        triangle by triangle (its unfilled stage picks each one's mode), so
        where the faces overlap the later triangle wins.  The triangles are
        drawn in runs of one facing, in order, each by its face's pass."""
        s = self.state
        runs = facing_runs(indices, source.clip_coordinates(slots), s.front_face == GL_CCW,
                           struct.unpack("4f", window_xform(s.viewport, self.frame_height)))
        modes = {True: s.polygon_mode[0], False: s.polygon_mode[1]}
        if len(runs) == 1 and not runs[0][3]:
            face = GL_FRONT if runs[0][2] else GL_BACK
            self._draw_pass(key, cls, source, provoking_last, palette, modes[runs[0][2]], [face])
            return
        # Each pass is bound once and drawn a run at a time; the filled and
        # unfilled passes use different buffers, so they can take turns.  Two
        # unfilled modes (points and lines) share one and rebind in turn.
        # A run of clipped triangles is drawn by its side's pass, then by the
        # other side's, which draws what the clipper's pieces of a nearly
        # degenerate triangle show of that side (see facing_runs).
        bound = {}  # unfilled -> (front, program, vao, present)
        for first, count, front, clipped in runs:
            for side in (front, not front) if clipped else (front,):
                pass_key, unfilled, mask = self._pass(key, cls, source, palette, modes[side],
                                                      [GL_FRONT if side else GL_BACK])
                entry = bound.get(unfilled)
                if entry is None or entry[0] != side:
                    program = self._program(pass_key)
                    vao, _, present = source.bind(self, program, provoking_last, unfilled)
                    entry = bound[unfilled] = (side, program, vao, present)
                self._render(pass_key, cls, entry[1], entry[2], entry[3], mask, first, count)

    def _slot_column(self, batch):
        """Per-vertex matrix slot numbers, from the segments' slots."""
        n = len(batch.positions)
        if self._slot_count == 1:
            return np.zeros((n, 1), np.float32)
        firsts = np.array([seg[1] for seg in batch.segments])
        slots = np.array([seg[3] for seg in batch.segments], np.float32)
        # Vertices outside any segment (never drawn) take a neighbour's slot.
        owner = np.maximum(np.searchsorted(firsts, np.arange(n), side="right") - 1, 0)
        return slots[owner].reshape(n, 1)

    def stream_upload(self, buffer, data):
        """Put ``data`` at the start of a streaming vertex buffer (vbo,
        unfilled_vbo): in place where the buffer holds it and is not far
        larger (rewrite_vertices), else into fresh storage (orphaned)."""
        size = data.nbytes
        if not (self.rewrite_vertices and size <= buffer.size <= max(4 * size, 1 << 20)):
            buffer.orphan(size)
        buffer.write(data)

    def upload_indices(self, indices):
        """Put ``indices`` (uint32) in the stream's index buffer, unless it
        holds that list already: a read-only list (decompose_segments'
        cached one) is what the buffer holds until the next is written, so
        the same strips drawn again, frame after frame, upload none."""
        if self.ibo_indices is not indices:
            self.ibo.orphan(indices.nbytes)
            self.ibo.write(indices)
            self.ibo_indices = None if indices.flags.writeable else indices

    def make_vao(self, program, vbo, layout, ibo, instanced=None, index_size=4):
        """A vertex array reading ``layout`` from ``vbo`` for ``program``;
        columns the program does not read are skipped as padding.
        ``instanced``: (buffer, layout) of per-instance columns as well;
        ``index_size``: the bytes of an index in ``ibo``."""
        used = {name for name, _ in program.attributes}
        aliases = getattr(program, "aliases", None) or {}  # (a user program's generic arrays)
        content = []
        buffers = [(vbo, layout, "")]
        if instanced is not None:
            buffers.append((instanced[0], instanced[1], "/i"))
        for buffer, columns, suffix in buffers:
            fmt, names = [], []
            for name, width in columns:
                if name in used:
                    fmt.append(f"{width}f")
                    names.append(aliases.get(name, name))
                else:
                    fmt.append(f"{4 * width}x")
            if names or not content:
                content.append((buffer, " ".join(fmt) + suffix, *names))
        if ibo is None:
            return self.mgl.vertex_array(program.mgl, content, skip_errors=True)
        return self.mgl.vertex_array(program.mgl, content, ibo, index_element_size=index_size,
                                     skip_errors=True)

    def _constants(self, program, present):
        """Current values for what the program reads but the source lacks."""
        asm = self.asm
        override = self._constant_override
        for name, _ in program.attributes:
            if name in present or name not in program.locations:
                continue
            if override is not None and name in override:
                value = override[name]  # (an instanced draw's: as its calls found them)
            elif name == "a_slot":
                value = (0.0, 0.0, 0.0, 1.0)
            elif name == "a_color":
                value = asm.current(COLOR)
            elif name == "a_normal":
                value = asm.current(NORMAL)[:3] + (1.0,)
            elif name == "a_texcoord":
                value = asm.current(TEXCOORD)
            elif name.startswith("a_texcoord"):  # texcoord units 1-7 (glMultiTexCoord)
                value = asm.current_texcoord(int(name[10:]))
            elif name == "a_fogcoord":  # (glFogCoord's current value: fog.py)
                value = (asm.current_fog(), 0.0, 0.0, 1.0)
            elif name == "a_secondary":  # (glSecondaryColor's: colorsum.py)
                value = asm.current_secondary()
            else:  # a material property, as the state holds it now
                index = int(name[5:])
                props = self.state.lighting.materials[index // 5].props[index % 5]
                value = tuple(props) + (0.0, 0.0, 0.0, 1.0)[len(props):]
            self.raw.glVertexAttrib4f(program.locations[name], *value)

    def upload_for(self, program, key, present):
        """What a draw through ``program`` (made for ``key``) of a source
        with the attributes ``present`` reads, set as a draw sets it: the
        uniforms that changed, the current values of the attributes the
        source lacks (feedback's transform feedback pass)."""
        self._upload(program, key, 0)
        self._constants(program, present)

    def _upload(self, program, key, face_mask):
        """Write the uniforms ``program`` needs that changed since it last had them."""
        s = self.state
        for field, feature in FEATURES.items():
            if getattr(key, field):
                feature.upload(self, program, key)
        lit = key.lighting is not None or _texgen_needs_eye(key.texture)
        if self._matrices_for != (self._slots_serial, lit):
            modelviews, projections = self._slots
            self._matrices = uniforms.slot_matrices(modelviews, projections, self.max_slots, lit)
            self._matrices_for = (self._slots_serial, lit)
        for name, data in self._matrices.items():
            program.set(name, self._slots_serial, data)
        if key.texture is not None:
            textures = s.textures
            textures.bind_for_draw(key.texture.units)
            if key.texture.slots:
                distinct, index = self._texture_slots
                textures.bind_slots(distinct)
                program.set("u_slot_texture", ("texslots", self._slots_serial, tuple(index)),
                            struct.pack(f"{len(index)}i", *index))
            serial = (textures.values_serial(), len(key.texture.units))
            if self._texture_for != serial:
                self._texture_values = textures.uniforms(key.texture.units)
                self._texture_for = serial
            for name, data in self._texture_values.items():
                program.set(name, serial, data)
        if key.lighting is not None:
            lt = s.lighting
            if self._lights_for != lt.serial:
                self._lights = uniforms.light_values(lt)
                self._lights_for = lt.serial
            # (each program.set(name, lt.serial, data) of the loop is a no-op
            # where the loop's last name has lt.serial: only this loop sets
            # these names, each to its serial, so the last one has it only
            # where the loop ran to its end with it; fog.py's test the same)
            lights = self._lights
            if program.uploaded.get(next(reversed(lights))) != lt.serial:
                for name, data in lights.items():
                    program.set(name, lt.serial, data)
            if key.lighting.object_space and not key.palette and not key.phong:
                serial = ("object", self._slots_serial, lt.serial, key.lighting.lights)
                if self._object_lights_for != serial:
                    # (what it is formed from: a new batch under the same
                    # matrix and lights needs no new one)
                    lights, matrices = self._lights, self._matrices
                    inputs = (lights["u_light_eye"], lights["u_light_position"],
                              lights["u_light_half"], matrices["u_normal"][:64],
                              matrices["u_modelview"][:64], key.lighting.lights)
                    if inputs != self._object_lights_inputs:
                        self._object_lights = uniforms.object_lights(
                            lights, matrices, [light[0] for light in key.lighting.lights])
                        self._object_lights_inputs = inputs
                    self._object_lights_for = serial
                program.set("u_light_object", serial, self._object_lights)
            serial = ("products", lt.serial, lt.material_serial)
            if self._products_for != serial:
                # Formed once per materials' and lights' values: an instanced
                # draw puts its first instance's material in place and back
                # (_draw_instances), a new material_serial each draw.
                bits = uniforms.material_bits(lt)
                made = self._material_uniforms.get((lt.serial, bits)) if bits else None
                if made is None:
                    made = (uniforms.material_values(lt), uniforms.light_products(lt),
                            uniforms.scene_colors(lt))
                    if bits is not None:
                        if len(self._material_uniforms) > 16:
                            self._material_uniforms.clear()
                        self._material_uniforms[lt.serial, bits] = made
                self._materials, self._products, self._scene_colors = made
                self._products_for = serial
            materials = self._materials  # (the loop skipped as the lights' above)
            if program.uploaded.get(next(reversed(materials))) != lt.material_serial:
                for name, data in materials.items():
                    program.set(name, lt.material_serial, data)
            program.set("u_light_product", serial, self._products)
            program.set("u_scene_color", serial, self._scene_colors)
        if key.points:
            native = self._point_viewport()
            if self._point_for != (s.viewport, s.point_size_int, native):
                self._point_for = (s.viewport, s.point_size_int, native)
                self._point_values = {
                    "u_viewport": struct.pack("4f", *native),
                    "u_window_xform": window_xform(s.viewport, self.frame_height),
                    "u_point": struct.pack("2f", s.point_size_int, self.frame_height)}
            for name, data in self._point_values.items():
                program.set(name, self._point_for, data)
        if key.unfilled:
            if self._window_for != (s.viewport, s.depth_range):
                self._window_for = (s.viewport, s.depth_range)
                self._window_values = (window_xform(s.viewport, self.frame_height),
                                       depth_xform(s.depth_range))
            if not key.points:
                program.set("u_window_xform", self._window_for, self._window_values[0])
            program.set("u_depth_xform", self._window_for, self._window_values[1])
            program.set("u_face_mask", face_mask, struct.pack("i", face_mask))
            ccw = int(s.front_face == GL_CCW)
            program.set("u_front_ccw", ccw, struct.pack("i", ccw))

    def _point_viewport(self):
        """The native viewport of point draws: the frame and a margin wider
        than a point, so that core GL never clips a snapped point that Mesa
        draws (see point_pars_vertex.glsl)."""
        s = self.state
        m = int(s.point_size_int) + 2
        if self.user_program is not None and s.caps.get(GL_PROGRAM_POINT_SIZE):
            m = int(s.point_size_range[1]) + 2  # (gl_PointSize: any size up to the largest)
        return (-m, -m, self.frame_width + 2 * m, self.frame_height + 2 * m)

    def _draw(self, key, cls, source, provoking_last, unfilled, face_mask=0):
        program = self._program(key)
        if cls == TRIANGLE_CLASS and not unfilled and not program.has_geometry \
                and self.user_program is None and hasattr(source, "bind_native"):
            if self._instances == 1:  # (a list's strips, a vertex shaded once: vertexdata.py)
                ranged = source.bind_ranged(self, program)
                if ranged is not None:
                    vao, draws, present = ranged
                    self._render(key, GL_TRIANGLE_STRIP, program, vao, present, face_mask, 0, 0,
                                 draws)
                    return
            native = source.bind_native(self, program)  # (a list's strips: vertexdata.py)
            if native is not None:
                vao, count, present, mode = native
                self._render(key, mode, program, vao, present, face_mask, 0, count)
                return
        vao, count, present = source.bind(self, program, provoking_last, unfilled)
        self._render(key, cls, program, vao, present, face_mask, 0, count)

    def _program(self, key):
        """The program drawing for ``key``: the generated one, or the user's
        glUseProgram program (its variant for the key, see glsl.py)."""
        if self.user_program is not None:
            return self.user_program.variant(key)
        return self.programs.get(key)

    def _render(self, key, cls, program, vao, present, face_mask, first, count, ranges=None):
        # Point passes draw under their own viewport; the other passes of the
        # same draw (glPolygonMode(GL_FRONT, GL_POINT)) under the GL one.
        viewport = self._point_viewport() if key.points else self.state.viewport
        if key.raster and ("line_stipple" in key.raster or "point_smooth" in key.raster
                           or rasterization.outline_stipple_pass(key)
                           or rasterization.smooth_point_pass(key)):
            viewport = rasterization.stipple_viewport(self)  # (its pieces land exactly)
        if self.user_program is None:  # (a user program's: glsl.py)
            on = rasterization.per_vertex_size(key)
            self._set("program_point_size", on, lambda v: (
                self.raw.glEnable if v else self.raw.glDisable)(GL_PROGRAM_POINT_SIZE))
        self._set("viewport", viewport, self._raw_viewport)
        if program.has_geometry and rasterization.smooth_line_geometry(key, self.state):
            if program.smooth_drawn:  # (llvmpipe's aaline stage: ProgramBase.relink)
                program.relink(self.raw)
            program.smooth_drawn = True
        self._upload(program, key, face_mask)
        if self.user_program is not None:
            self.user_program.upload(program, self)
        self._constants(program, present)
        if rasterization.outline_stipple_pass(key):  # (the counters' triangle numbers)
            program.set("u_prim_base", first // 3, struct.pack("i", first // 3))
        self._aaline_rebind()
        limit = self.scene_limit
        if ranges is None:
            if limit is None:
                vao.render(cls, vertices=count, first=first, instances=self._instances)
            elif self.scene_work + count >= limit and cls == TRIANGLE_CLASS \
                    and self._instances == 1 and not face_mask and not program.has_geometry \
                    and self.user_program is None:
                self._render_in_scenes(vao, first, count, limit)
            else:
                vao.render(cls, vertices=count, first=first, instances=self._instances)
                self.scene_work += count * self._instances
                if self.scene_work >= limit:
                    self.scene_flush()
        else:  # (StaticSource.bind_ranged: what vao.render binds, then each draw)
            raw = self.raw
            raw.glUseProgram(program.mgl.glo)
            raw.glBindVertexArray(vao.glo)
            draw = raw.glDrawRangeElementsBaseVertex
            for low, high, n, offset, base in ranges:
                draw(cls, low, high, n, GL_UNSIGNED_SHORT, offset, base)
                if limit is not None:
                    self.scene_work += n
                    if self.scene_work >= limit:
                        self.scene_flush()  # (binds nothing: the next draw as bound)
        self.draws += 1

    def _render_in_scenes(self, vao, first, count, limit):
        """vao.render of ``count`` triangles' vertices from ``first``, in
        pieces that fill the scene up to ``limit``, each scene flushed (the
        scene-flush policy): a large batch's first scene is rasterized while
        the next is binned.  The same triangles in the same order, as the
        ranged draws of a list are (StaticSource.bind_ranged): filled, one
        instance, no geometry stage or user program (which could count
        primitives), so that no piece can tell where it began."""
        end = first + count
        render = vao.mglo.render  # (vao.render's call, without its wrapper: a piece is 2 calls)
        gl_flush = self.raw.glFlush
        work = self.scene_work
        while first < end:
            n = (limit - work) // 3 * 3 or 3
            if n > end - first:
                n = end - first
            render(TRIANGLE_CLASS, n, first, 1)
            first += n
            work += n
            if work >= limit:
                gl_flush()  # (scene_flush's)
                work = 0
                self.scene_flushes += 1
        self.scene_work = work

    def scene_flush(self):
        """The scene-flush policy's glFlush (SCENE_WORK): what was issued
        goes to the rasterizer threads now."""
        self.raw.glFlush()
        self.scene_work = 0
        self.scene_flushes += 1

    def gl_flushed(self):
        """The GL below flushed what was issued (a glFlush or glFinish, a
        fence, a readback): the scene-flush policy counts from nothing."""
        self.scene_work = 0

    def _aaline_rebind(self):
        """Once core has drawn smooth lines, llvmpipe's draw module keeps
        its aaline stage in the pipeline it validated last, and that stage's
        flush, run inside every later rasterizer bind before the new state is
        recorded, binds the previous rasterizer back to llvmpipe
        (draw_set_rasterizer_state, aaline_flush): the first draw after a
        change sets up triangles with the previous state's polygon offset
        (lp_make_setup_variant_key reads llvmpipe->rasterizer; with
        GL_LINE_SMOOTH on it holds none).  A draw in between brings the
        current state back (in Mesa too, where its vbo splits a draw), so a
        draw of one point outside the volume, before the first draw under a
        new offset, lets that one's triangles have their offset, as the spec
        says (README: Mesa 22.3 drops it)."""
        a = self._applied
        smooth = bool(a.get(GL_LINE_SMOOTH))
        offset = None if smooth or not a.get(GL_POLYGON_OFFSET_FILL) else \
            a.get("polygon_offset")
        if self._aaline_chain and offset != self._offset_drawn:
            if self._rebind_draw is None:
                prog = self.mgl.program(
                    vertex_shader="#version 330\nvoid main() "
                                  "{ gl_Position = vec4(2.0, 2.0, 2.0, 1.0); }\n",
                    fragment_shader="#version 330\nout vec4 c;\n"
                                    "void main() { c = vec4(0.0); }\n")
                self._rebind_draw = (prog, self.mgl.vertex_array(prog, []))
            self._rebind_draw[1].render(GL_POINTS, vertices=1)  # (outside the volume)
        self._offset_drawn = offset
        self._aaline_chain = self._aaline_chain or smooth

    # -- glBitmap ----------------------------------------------------------
    def bitmap(self, x, y, width, height, bits, color, z, texcoords=None,
               secondary=(0.0, 0.0, 0.0, 1.0)):
        """Queue one glBitmap: its set bits drawn at window (x, y) upwards in
        ``color`` at depth ``z``, through the fragment stage of every draw.
        Each distinct bitmap is uploaded once, into a glyph atlas; the quads
        queue until something else is drawn or the state changes (state.py's
        _touch), so a string of glyphs is one draw."""
        if not bits:
            return
        self.asm.mesa_flush()  # (glBitmap flushes vbo_exec)
        if self.asm.segments or self.instances is not None:
            self.flush()  # what came first is drawn first
        if self._glyphs is None:
            self._glyphs = GlyphAtlas(self.mgl)
        place = self._glyphs.place(width, height, bits)
        if place is None:  # the atlas is full: draw what uses it, start afresh
            self._draw_bitmaps()
            self._glyphs.reset()
            place = self._glyphs.place(width, height, bits)
        if place is None:  # larger than the atlas: in pieces
            return self._bitmap_in_pieces(x, y, width, height, bits, color, z, texcoords,
                                          secondary)
        u, v = place
        r, g, b, a = color
        sr, sg, sb, sa = secondary  # (the raster secondary color: colorsum.py)
        x1, y1, u1, v1 = x + width, y + height, u + width, v + height
        for px, py, pu, pv in ((x, y, u, v), (x1, y, u1, v), (x1, y1, u1, v1),
                               (x, y, u, v), (x1, y1, u1, v1), (x, y1, u, v1)):
            self.bitmaps += (px, py, z, pu, pv, r, g, b, a, sr, sg, sb, sa)
        # (the raster position's texture coordinates, per glyph: its
        # fragments are textured with them, GL 2.1 section 3.7)
        self.bitmap_texcoords.append(texcoords or _NO_TEXCOORDS)

    def _bitmap_in_pieces(self, x, y, width, height, bits, color, z, texcoords, secondary):
        rows = np.frombuffer(bits, np.uint8).reshape(height, -1)
        full = np.unpackbits(rows, axis=1)[:, :width]
        step = GlyphAtlas.SIZE
        for y0 in range(0, height, step):
            for x0 in range(0, width, step):
                piece = full[y0:y0 + step, x0:x0 + step]
                self.bitmap(x + x0, y + y0, piece.shape[1], piece.shape[0],
                            np.packbits(piece, axis=1).tobytes(), color, z, texcoords,
                            secondary)

    def _draw_bitmaps(self):
        data = np.array(self.bitmaps, np.float32)
        self.bitmaps = []
        texcoords, self.bitmap_texcoords = self.bitmap_texcoords, []
        glyphs = self._glyphs
        # Textured (the enabled units' environments), with the raster
        # position's coordinates as constants.
        units = self.state.textures.key()
        tex = TexturingKey(units, 0, 1) if units else None
        fog_lines = fog.bitmap_defines(self.state)  # (fogged at coordinate 0, as Mesa: fog.py)
        alpha_lines = fragment.bitmap_defines(self.state)  # (alpha tested too, as on Mesa)
        sum_lines = colorsum.bitmap_defines(self.state)  # (the raster secondary color)
        program, vao = glyphs.program_for(tex, fog_lines + alpha_lines + sum_lines)
        if alpha_lines and "u_alpha_ref" in program:  # (GL_NEVER tests no reference)
            program["u_alpha_ref"].value = fragment.alpha_ref_8bit(self.state.alpha_func[1])
        if fog_lines:
            fog.bitmap_upload(self.state, program)
        if glyphs.vbo.size < data.nbytes:
            glyphs.vbo.orphan(max(data.nbytes, 2 * glyphs.vbo.size))
        glyphs.vbo.write(data)
        if tex is not None:
            n = len(units)
            per_glyph = np.array(texcoords, np.float32)[:, :n].reshape(len(texcoords), 1, 4 * n)
            tdata = np.ascontiguousarray(np.broadcast_to(per_glyph, (len(texcoords), 6, 4 * n)))
            if glyphs.tex_vbo.size < tdata.nbytes:
                glyphs.tex_vbo.orphan(max(tdata.nbytes, 2 * glyphs.tex_vbo.size))
            glyphs.tex_vbo.write(tdata)
            textures = self.state.textures
            textures.bind_for_draw(units)
            if "u_env_color" in program:
                env = program["u_env_color"]  # (as long as the program kept it)
                env.write(textures.uniforms(units)["u_env_color"][:16 * env.array_length])
        # Raster fragments face front whatever glFrontFace says (two-sided
        # stencil; Mesa's bitmap rasterizer state is its own): these quads
        # wind counter-clockwise.  The raster z is a depth.
        self.sync_window_quad(GL_CCW)
        program["u_frame"].value = (float(self.frame_width), float(self.frame_height))
        glyphs.texture.use(GlyphAtlas.UNIT)
        vao.render(TRIANGLE_CLASS, vertices=len(data) // 13)
        self.draws += 1
        if self.scene_limit is not None:
            self.scene_work += len(data) // 13

    def release(self):
        if self._glyphs is not None:
            self._glyphs.release()
        self.programs.release()
        self.vbo.release()
        self.unfilled_vbo.release()
        self.ibo.release()
        self.instance_vbo.release()


def _float32_rows(rows, width):
    """``rows`` (tuples of ``width`` floats) as an (n, width) float32 array,
    packed by one struct call: np.array's discovery of a nested sequence
    costs several times more.  Values float32 holds come out the same; the
    others (out of its range) as np.array converts them."""
    n = len(rows) * width
    pack = _ROW_PACKS.get(n)
    if pack is None:
        if len(_ROW_PACKS) > 16:
            _ROW_PACKS.clear()
        pack = _ROW_PACKS[n] = struct.Struct(f"{n}f").pack
    try:
        return np.frombuffer(pack(*itertools.chain.from_iterable(rows)),
                             np.float32).reshape(-1, width)
    except (struct.error, OverflowError):
        return np.array(rows, np.float32)


_ROW_PACKS = {}


def _slot_column_bytes(n):
    """The instances' a_slot column, 0.0 .. n - 1 as float32 (an
    np.arange's bytes), made once a count."""
    out = _SLOT_COLUMNS.get(n)
    if out is None:
        out = _SLOT_COLUMNS[n] = np.arange(n, dtype=np.float32).tobytes()
    return out


_SLOT_COLUMNS = {}


def _changed_value(values, kept, name, value):
    """``values`` with ``name`` set to ``value``: a copy when that changes
    it (bit for bit: -0.0 is not 0.0) and ``values`` is still ``kept``."""
    old = values[name]
    if old == value and not (0.0 in value and _D4.pack(*old) != _D4.pack(*value)):
        return values
    if values is kept:
        values = dict(values)
    values[name] = value
    return values


def _current_value(kind, stream, i):
    """A current-value record as _constants gives it (see _CURRENT)."""
    if kind is None:
        return tuple(stream[i + 1:i + RECORD])
    if kind == "normal":
        return tuple(stream[i + 1:i + 4]) + (1.0,)
    return (stream[i + 1], 0.0, 0.0, 1.0)


class _Instances:
    """The pending instanced draw of Renderer.draw_list: its source, what
    its calls must share (the current values it reads, the shininess, whether
    user clip planes are on), and per call the matrices and the material."""

    __slots__ = ("cls", "source", "current", "shininess", "clipping", "serial",
                 "modelviews", "projections", "materials", "colors", "stream_at", "finals")

    def __init__(self, cls, source, current, shininess, clipping, state):
        self.cls, self.source, self.current = cls, source, current
        self.shininess, self.clipping = shininess, clipping
        self.colors = []  # the current color of each call (None: the source has colors)
        # (one instance: the matrices draw_now would name so, uploaded once)
        self.serial = ("now", state.modelview.serial, state.projection.serial)
        self.modelviews, self.projections, self.materials = [], [], []

    def fill(self):
        """Repeat the last projection and current color for the instances
        draw_list appended with neither (its shortcut: the same as the last)."""
        n = len(self.modelviews)
        for values in (self.projections, self.colors):
            if len(values) < n:
                values.extend([values[-1]] * (n - len(values)))

    def same_current(self, current):
        """Whether ``current`` (a new tuple) holds the same bits as the
        batch's current values; if so it stands for them from now on."""
        if repr(current) != repr(self.current):  # (repr tells -0.0 from 0.0)
            return False
        self.current = current
        return True


class InstancedSource:
    """A StaticSource drawn as instances (Renderer.draw_list): its geometry,
    plus per-instance columns (the matrix slot, varying material
    properties) from the renderer's instance buffer."""

    def __init__(self, static, instance_layout, vertex_material_mask):
        self.static = static
        self.segments = static.segments
        self.layout = instance_layout
        self.vertex_material_mask = vertex_material_mask
        self.color_current = static.color_current
        self.secondary_current = getattr(static, "secondary_current", None)
        self.present = static.present | {name for name, _ in instance_layout}

    def indices(self, provoking_last, slots=None):
        return self.static.indices(provoking_last, None)  # (no quad strips: draw_list)

    def bind(self, renderer, program, provoking_last, unfilled):
        return self.static.bind_instanced(renderer, program, provoking_last, self.layout)

    def bind_native(self, renderer, program):
        return self.static.bind_native(renderer, program, self.layout)

    def bind_ranged(self, renderer, program):
        return self.static.bind_ranged(renderer, program, self.layout)


class GlyphAtlas:
    """glBitmap's bitmaps as texels of one R8 texture (255 where a bit is
    set), placed on shelves; the program that draws them (shaders/
    bitmap_vertex.glsl, bitmap_fragment.glsl: ff_fragment behind a discard)."""

    SIZE = 1024
    UNIT = 15  # a texture unit of its own

    def __init__(self, mgl):
        from .program import resolve_includes
        self.mgl = mgl
        self.texture = mgl.texture((self.SIZE, self.SIZE), 1, dtype="f1")
        self.texture.filter = (GL_NEAREST, GL_NEAREST)  # (texelFetch anyway)
        self.vbo = mgl.buffer(reserve=1 << 14, dynamic=True)
        self.tex_vbo = mgl.buffer(reserve=1 << 14, dynamic=True)
        self.programs = {}  # texturing key (None: untextured) -> (program, vao)
        self.program, self.vao = self.program_for(None)
        self.reset()

    def program_for(self, tex, defines=()):
        """The bitmap program for a texturing key (texture_program's
        fragment side, the coordinates flat) and other features' #define
        lines (``defines``: fog), and its vertex array."""
        made = self.programs.get((tex, defines))
        if made is not None:
            return made
        from .program import resolve_includes
        from .texture_program import fragment_defines
        head = "#version 330 core\n" + "".join(line + "\n" for line in defines)
        if tex is not None:
            n = len(tex.units)
            head += "\n".join(fragment_defines(tex) + [
                "#define FF_TEXCOORD_FLAT 1",
                "#define FF_BITMAP_TEXCOORDS " + " ".join(
                    f"ff_out.texcoord[{i}] = a_btex{i};" for i in range(n)),
                "#define FF_BITMAP_TEXCOORD_INPUTS " + " ".join(
                    f"in vec4 a_btex{i};" for i in range(n))]) + "\n"
        program = self.mgl.program(vertex_shader=head + resolve_includes("bitmap_vertex"),
                                   fragment_shader=head + resolve_includes("bitmap_fragment"))
        program["u_bitmap"].value = self.UNIT
        content = [(self.vbo, "3f 2f 4f 4f", "a_window", "a_texel", "a_color", "a_secondary")]
        if tex is not None:
            for name in program:
                if name.startswith("u_sampler"):
                    program[name].value = int(name[9:])
            fmt = " ".join("4f" if f"a_btex{i}" in program else "16x" for i in range(n))
            names = [f"a_btex{i}" for i in range(n) if f"a_btex{i}" in program]
            if names:  # (none where no unit samples: GL_DECAL of GL_LUMINANCE_ALPHA...)
                content.append((self.tex_vbo, fmt, *names))
        vao = self.mgl.vertex_array(program, content, skip_errors=True)  # (GL_REPLACE: no color)
        made = self.programs[(tex, defines)] = (program, vao)
        return made

    def reset(self):
        self.places = {}  # (width, height, bits) -> (u, v)
        self.x = self.y = self.shelf = 0

    def place(self, width, height, bits):
        """Where the bitmap's texels are, uploading it if new; None when it
        does not fit (any more)."""
        key = (width, height, bits)
        where = self.places.get(key)
        if where is not None:
            return where
        if width > self.SIZE or height > self.SIZE:
            return None
        if self.x + width > self.SIZE:
            self.x, self.y, self.shelf = 0, self.y + self.shelf, 0
        if self.y + height > self.SIZE:
            return None
        rows = np.frombuffer(bits, np.uint8).reshape(height, -1)
        texels = np.unpackbits(rows, axis=1)[:, :width] * np.uint8(255)
        self.texture.write(np.ascontiguousarray(texels).tobytes(),
                           viewport=(self.x, self.y, width, height), alignment=1)
        where = self.places[key] = (self.x, self.y)
        self.x += width
        self.shelf = max(self.shelf, height)
        return where

    def release(self):
        for program, vao in self.programs.values():
            vao.release()
            program.release()
        self.vbo.release()
        self.tex_vbo.release()
        self.texture.release()
