"""Fixed-function state, kept in Python, validated the way Mesa validates.

Each public method is one GL call's semantics.  It checks everything first
and reports an error through :meth:`State.error` *before* it writes
anything, so an erroneous call changes nothing.  Anything a pending batch
would be drawn with must not change under it: :meth:`State._touch` draws the
batch first.

Between glBegin and glEnd the gl functions talk to :class:`InsideBeginEnd`
instead, which refuses everything GL refuses there.  That is Mesa's approach
(it swaps dispatch tables at glBegin), and it keeps the check out of every
method and off the hot path.
"""
import math
import struct
import warnings

import numpy as np

from . import arrays, attribs, capabilities, colorsum, fog, queries, texture  # noqa: F401
from . import rasterization  # (glLineStipple, glPolygonStipple, glPolygonOffset, glPointParameter)
from . import fragment  # (glAlphaFunc, glScissor, glStencil*, glBlend*, glLogicOp, glDrawBuffer...)
from . import evaluators  # (glMap*, glMapGrid*, glEvalCoord*, glEvalPoint*, glEvalMesh*, glGetMap*)
from . import selection  # (glRenderMode, glSelectBuffer, the name stack)
from . import feedback  # (glFeedbackBuffer, glPassThrough)
from . import drawarrays  # (glDrawArrays, glDrawElements and their multi and range forms)
from .arrays import ClientArrays
from .buffers import BufferObjects
from .dlist import DisplayLists, ListRecorder
from .capabilities import (MAX_MODELVIEW_STACK_DEPTH, MAX_PROJECTION_STACK_DEPTH,
                           MAX_TEXTURE_STACK_DEPTH)
from .constants import (
    CONSTANTS as C, GL_ACCUM_BUFFER_BIT, GL_ALWAYS, GL_BACK, GL_CCW,
    GL_COLOR_BUFFER_BIT, GL_COLOR_MATERIAL, GL_CW, GL_DEPTH_BUFFER_BIT,
    GL_EXTENSIONS, GL_FEEDBACK_BUFFER_POINTER, GL_FILL, GL_FLAT, GL_FRONT, GL_FRONT_AND_BACK,
    GL_LESS, GL_LINE, GL_MODELVIEW, GL_NEVER, GL_ONE, GL_PHONG_WIN, GL_POINT, GL_PROJECTION,
    GL_RENDERER, GL_SELECTION_BUFFER_POINTER, GL_SHADING_LANGUAGE_VERSION, GL_SMOOTH,
    GL_STENCIL_BUFFER_BIT, GL_TEXTURE, GL_VENDOR, GL_VERSION, GL_ZERO,
)
from .constants import enum_name
from .errors import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE,
                     GL_NO_ERROR)
from .immediate import RECORD, Assembler

MATERIAL_BIT = 1 << 16  # glMaterial's place in immediate.Assembler.fmt (any material tag)
INDEX_BIT = 1 << 30  # glIndex's (the color index attribute)
from .lighting import _COLOR_TARGETS_BY_PNAME, _S4_pack, _S4_unpack, LightingState
from .matrix import MatrixStack, f32
from .primitives import PRIMITIVE_CLASS

# glGetString(GL_EXTENSIONS): what fixedfunc adds to GL 2.1.
EXTENSIONS = "GL_WIN_phong_shading"

DEPTH_FUNCS = frozenset(range(GL_NEVER, GL_ALWAYS + 1))
BLEND_FACTORS = frozenset(int(C[n]) for n in (
    "GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
    "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
    "GL_ONE_MINUS_DST_ALPHA", "GL_CONSTANT_COLOR", "GL_ONE_MINUS_CONSTANT_COLOR",
    "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA", "GL_SRC_ALPHA_SATURATE"))
CLEAR_BITS = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT
FACES = (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK)

# Mesa's glReadPixels checks: what GL 2.1 defines, so the error matches even
# where fixedfunc cannot (yet) deliver the pixels.
READ_FORMATS = frozenset(int(C[n]) for n in (
    "GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA", "GL_RGB", "GL_RGBA", "GL_BGR", "GL_BGRA",
    "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_DEPTH_COMPONENT"))
READ_TYPES = frozenset(int(C[n]) for n in (
    "GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_UNSIGNED_INT", "GL_INT",
    "GL_FLOAT", "GL_UNSIGNED_BYTE_3_3_2", "GL_UNSIGNED_BYTE_2_3_3_REV",
    "GL_UNSIGNED_SHORT_5_6_5", "GL_UNSIGNED_SHORT_5_6_5_REV", "GL_UNSIGNED_SHORT_4_4_4_4",
    "GL_UNSIGNED_SHORT_4_4_4_4_REV", "GL_UNSIGNED_SHORT_5_5_5_1",
    "GL_UNSIGNED_SHORT_1_5_5_5_REV", "GL_UNSIGNED_INT_8_8_8_8", "GL_UNSIGNED_INT_8_8_8_8_REV",
    "GL_UNSIGNED_INT_10_10_10_2", "GL_UNSIGNED_INT_2_10_10_10_REV"))

def _ignore():
    pass


def _f32(x):
    return f32(float(x))


def legacy_point_size(size, largest):
    """The integer width a non-antialiased point rasterizes at.

    Measured on Mesa's llvmpipe: sizes round to nearest with halves going
    down (2.5 draws 2 pixels wide, 2.6 draws 3), and never below one pixel.
    """
    if not size < largest:  # (an infinite size draws at the largest; NaN at one pixel)
        return float(int(largest)) if size == size else 1.0
    return float(min(max(1, math.ceil(size - 0.5)), int(largest)))


# The matrix commands: State's name for each, and the MatrixStack method
# that does it (State._select_stack binds these on the current stack).
MATRIX_COMMANDS = {
    "load_identity": "load_identity", "load_matrix": "load", "mult_matrix": "multiply",
    "translate": "translate", "translate_f32": "translate_f32", "scale": "scale",
    "rotate": "rotate", "frustum": "frustum",
    "ortho": "ortho", "push_matrix": "push", "pop_matrix": "pop",
}
# The commands a State holds only as instance attributes, in every matrix
# mode (the current stack's methods; in GL_TEXTURE mode the class's
# ``_mode_`` functions, bound), never on the class: glPushMatrix,
# glTranslatef and glPopMatrix (per object, frequent) and glCallList (the
# lists' call).  The gl wrappers read them with a plain attribute load
# (gl._checked): Python 3.11 specializes that where the class has no
# attribute of the name, while a method call on a State (whose attribute
# dict is materialized) is never specialized, ~150 instructions more a call.
# (A list's StateItem resolves the class's ``_mode_`` function: dlist.py.)
ATTRIBUTE_COMMANDS = frozenset({"translate_f32", "push_matrix", "pop_matrix", "call_list"})


class NotEmulatedWarning(UserWarning):
    """A GL feature is accepted and recorded but not rendered (yet)."""


class State:
    """All the fixed-function state of one context."""

    def __init__(self, width, height, make_driver, on_error=_ignore):
        """``make_driver(state)``: the driver that draws this state
        (driver.py), made once, when the rest of the state is.
        ``on_error()``: the gl surface's error sink, called as each error is
        recorded (gl.py's check after the call: an error is pending)."""
        self.error_flag = GL_NO_ERROR
        self.on_error = on_error
        # Bumped by every change of state the program key reads (each _touch,
        # each enable): the renderer keeps a draw's key until it moves
        # (renderer.Renderer._key).
        self.key_serial = 0
        self.asm = Assembler()
        self.asm.on_new_stream = self._new_stream
        self.inside = InsideBeginEnd(self)
        self.modelview = MatrixStack(MAX_MODELVIEW_STACK_DEPTH, self.error)
        self.projection = MatrixStack(MAX_PROJECTION_STACK_DEPTH, self.error)
        # One texture matrix stack per texture unit; ``texture`` is the
        # active unit's (glActiveTexture, texture.py).
        self.texture_stacks = [MatrixStack(MAX_TEXTURE_STACK_DEPTH, self.error)
                               for _ in range(texture.MAX_TEXTURE_UNITS)]
        self.texture = self.texture_stacks[0]
        self.stacks = {GL_MODELVIEW: self.modelview, GL_PROJECTION: self.projection,
                       GL_TEXTURE: self.texture}
        self._select_stack(GL_MODELVIEW)
        self.caps = capabilities.default_caps()
        self.textures = texture.Textures(self)
        from .clip import ClipPlanes  # (here: clip.py imports fixedfunc.gl)
        self.clip = ClipPlanes(self)  # glClipPlane (clip.py)
        self.clip_plane = self.clip.clip_plane
        self.fog = fog.FogState(self)  # glFog (fog.py)
        self.lighting = lt = LightingState(self)
        self.light, self.get_light = lt.light, lt.get_light
        self.light_model, self.color_material = lt.light_model, lt.color_material
        self.get_material = lt.get_material
        self.buffers = BufferObjects(self)  # glBindBuffer... (buffers.py, buffergl.py)
        self.buffer_op = self.buffer_query = self.buffers.op
        from .queryobj import QueryObjects  # (here: queryobj.py imports fixedfunc.gl)
        self.query_objects = QueryObjects(self)  # glBeginQuery... (queryobj.py)
        self.query_op, self.query_command = self.query_objects.op, self.query_objects.command
        self.client = ClientArrays(self)
        self.lists = DisplayLists(self)
        self.call_list = self.lists.call  # (glCallList one call shallower: list calls are frequent)
        self._warned = set()
        self.viewport = (0, 0, width, height)
        self.max_viewport = (16384, 16384)
        self.depth_range = (0.0, 1.0)
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.clear_depth = 1.0
        self.depth_func = GL_LESS
        self.depth_mask = 1
        self.blend_func = (GL_ONE, GL_ZERO, GL_ONE, GL_ZERO)  # RGB, then alpha
        self.cull_face_mode = GL_BACK
        self.front_face = GL_CCW
        self.point_size = 1.0
        self.point_size_int = 1.0
        self.line_width = 1.0
        self.point_size_range = (1.0, 255.0)
        self.line_width_range = (1.0, 255.0)
        rasterization.init_state(self)  # (stipples, polygon offset, point parameters)
        self.polygon_mode = (GL_FILL, GL_FILL)
        self.color_mask = (1, 1, 1, 1)
        self.shade_model = GL_SMOOTH
        self.shade_model_flat = False
        self.attrib_stack = []
        from .raster import Raster  # (here: raster.py imports fixedfunc.gl)
        self.raster = rs = Raster(self)
        self.bitmap = rs.bitmap
        self.pixel_store = rs.set_pixel_store
        from . import pixelrect  # pixel rectangles and the accumulation buffer
        pixelrect.install(self)
        queries.init_held(self)
        fragment.init(self)  # (alpha test, scissor, stencil, blending, buffers)
        evaluators.init(self)  # (the maps and the grids)
        self.select = selection.Selection()  # (glRenderMode, the name stack)
        self.feedback = feedback.Feedback()  # (glFeedbackBuffer)
        # What draws this state (driver.py): every part of the state reaches
        # the GL below through it.
        self.driver = make_driver(self)
        # The GL below's limits (the viewport's, the aliased point and line sizes').
        self.max_viewport, self.point_size_range, self.line_width_range = self.driver.limits()

    # -- errors -------------------------------------------------------------
    def error(self, code):
        """Record GL error ``code`` for the call in progress.

        Only records, as GL does: the first error sticks until glGetError
        reads it (Mesa's behaviour), and the call goes on being ignored, so a
        failing command inside a display list skips only itself.  Raising is
        the gl surface's business: like PyOpenGL's glCheckError it reads the
        error after the call returns (see gl.py).  Returns None so callers
        can ``return self.error(...)``.
        """
        if self.error_flag == GL_NO_ERROR:
            self.error_flag = code
        self.on_error()
        return None

    def get_error(self):
        code, self.error_flag = self.error_flag, GL_NO_ERROR
        return code

    def _touch(self, values=False):
        """State the pending batch depends on is about to change: draw it.
        (Mesa's FLUSH_VERTICES, which also resets vbo_exec's vertex format.)
        ``values``: a change that pending list instances carry per instance
        (glMaterial: renderer.draw_list), which they need not be drawn for."""
        self.asm.mesa_flush()
        driver = self.driver
        if self.asm.segments or driver.bitmaps or (driver.instances is not None
                                                   and not values):
            driver.flush()
        self.key_serial += 1  # (after the flush: its draws' keys are the old state's)

    def material_color(self, face, pname, params):
        """glMaterialfv's params as given (gl.py), for a color of four numbers
        with GL_COLOR_MATERIAL off and nothing waiting to be drawn: material()'s
        effect with no _seq copy first (a glMaterialfv per object is frequent).
        False, having changed nothing, where material() must run."""
        asm = self.asm
        if asm.segments or self.driver.bitmaps:
            return False
        kind = params.__class__
        if (kind is tuple or kind is list) and not self.caps[GL_COLOR_MATERIAL]:
            # The usual case in one step: store_color's store of four values,
            # then outside_attribute's bookkeeping, without their calls.
            try:
                targets = _COLOR_TARGETS_BY_PNAME[pname][face]  # (_COLOR_TARGETS[face, pname])
                values = _S4_unpack(_S4_pack(*params))
            except (KeyError, struct.error, OverflowError, TypeError):
                pass  # (more or fewer values, bad ones, not a color: the steps below)
            else:
                lighting = self.lighting
                materials = lighting.materials
                for f, p in targets:
                    materials[f].props[p] = values
                lighting.material_serial += 2  # (as store_color)
                if asm.flushed or asm._fmt_record * RECORD != len(asm.stream) \
                        or asm._fmt_segment:  # (no segments: see above)
                    asm.sync_format()
                fmt = asm.fmt
                if not fmt & MATERIAL_BIT:
                    if fmt and (asm.fmt_count if asm._fmt_pending is None
                                else asm._count()) > 8:
                        fmt = 0
                    asm.fmt = fmt | MATERIAL_BIT
                    asm.fmt_count, asm._fmt_pending = 0, None
                return True
        if not self.lighting.store_color(face, pname, params):
            return False
        asm.outside_attribute(MATERIAL_BIT)
        return True

    def material(self, face, pname, params):
        """glMaterial outside glBegin/glEnd: for vbo_exec an attribute (it
        joins the vertex format), no FLUSH_VERTICES."""
        asm = self.asm
        if not asm.segments and not self.driver.bitmaps and \
                self.lighting.store_color(face, pname, params):
            asm.outside_attribute(MATERIAL_BIT)  # (what follows does, in short)
            return
        asm.attribute_call = True  # (its _touch draws the batch, but flushes no format)
        try:
            self.lighting.material(face, pname, params)
        finally:
            asm.attribute_call = False
        asm.outside_attribute(MATERIAL_BIT)

    def raster_pos(self, *args):
        self.asm.mesa_flush()  # (a FLUSH_VERTICES in Mesa)
        return self.raster.raster_pos(*args)

    def window_pos(self, *args):
        self.asm.mesa_flush()
        return self.raster.window_pos(*args)

    # -- matrices -----------------------------------------------------------
    def select_texture_stack(self, unit):
        """glActiveTexture: GL_TEXTURE's matrix calls act on the unit's stack."""
        self.texture = self.stacks[GL_TEXTURE] = self.texture_stacks[unit]
        if self.matrix_mode_value == GL_TEXTURE:
            self._select_stack(GL_TEXTURE)

    def _select_stack(self, mode):
        """Make ``mode``'s stack current.  The modelview's and projection's
        commands are then the stack's own methods, bound as this state's
        attributes, so that glTranslatef is one call deep (matrix calls are
        frequent); in GL_TEXTURE mode (and for glRotate) the class-level
        commands act (MATRIX_COMMANDS)."""
        stack = self.stacks[mode]
        self.matrix_mode_value = mode
        self.current_stack = stack
        attrs = self.__dict__
        if mode == GL_TEXTURE:
            for name in MATRIX_COMMANDS:
                if name in ATTRIBUTE_COMMANDS:
                    attrs[name] = getattr(self, "_mode_" + name)
                else:
                    attrs.pop(name, None)
            return
        for name, op in MATRIX_COMMANDS.items():
            if name != "rotate":
                attrs[name] = getattr(stack, op)

    def matrix_mode(self, mode):
        if mode not in self.stacks:
            return self.error(GL_INVALID_ENUM)
        self._select_stack(mode)

    # The matrix commands on the current stack, whatever the mode (a display
    # list resolves these when compiled: dlist.StateItem).  The texture
    # matrix is a uniform of the draw: a change draws the pending batch
    # first (the other matrices go by matrix slots).  Mesa flushes vbo_exec
    # even for a rotation that changes nothing (which bumps no serial):
    # glRotate notes it for the next glBegin.
    def load_identity(self):
        if self.matrix_mode_value == GL_TEXTURE:
            self._touch()
        self.current_stack.load_identity()

    def load_matrix(self, m):
        if self.matrix_mode_value == GL_TEXTURE:
            self._touch()
        self.current_stack.load(m)

    def mult_matrix(self, m):
        if self.matrix_mode_value == GL_TEXTURE:
            self._touch()
        self.current_stack.multiply(m)

    def translate(self, x, y, z):
        if self.matrix_mode_value == GL_TEXTURE:
            self._touch()
        self.current_stack.translate(x, y, z)

    def _mode_translate_f32(self, x, y, z):  # (glTranslatef: GLfloat values already)
        if self.matrix_mode_value == GL_TEXTURE:
            self._touch()
        self.current_stack.translate_f32(x, y, z)

    def scale(self, x, y, z):
        if self.matrix_mode_value == GL_TEXTURE:
            self._touch()
        self.current_stack.scale(x, y, z)

    def rotate(self, angle, x, y, z):
        if self.matrix_mode_value == GL_TEXTURE:
            self._touch()
        else:
            self.asm.flushed = True
        self.current_stack.rotate(angle, x, y, z)

    def frustum(self, l, r, b, t, n, f):
        if self.matrix_mode_value == GL_TEXTURE:
            self._touch()
        self.current_stack.frustum(l, r, b, t, n, f)

    def ortho(self, l, r, b, t, n, f):
        if self.matrix_mode_value == GL_TEXTURE:
            self._touch()
        self.current_stack.ortho(l, r, b, t, n, f)

    def _mode_push_matrix(self):
        if self.matrix_mode_value == GL_TEXTURE:
            self._touch()
        self.current_stack.push()

    def _mode_pop_matrix(self):
        if self.matrix_mode_value == GL_TEXTURE:
            self._touch()
        self.current_stack.pop()

    # -- enables ------------------------------------------------------------
    def set_capability(self, cap, on):
        if cap in texture.TEXTURE_CAPS:
            self.asm.mesa_flush()
            return self.textures.set_enabled(cap, bool(on))
        if cap not in self.caps:
            return self.error(GL_INVALID_ENUM)
        on = bool(on)
        if self.caps[cap] == on:
            return
        self.asm.mesa_flush()
        self.key_serial += 1  # (a recorded cap may feed the key: GL_MULTISAMPLE)
        if cap in capabilities.RENDERED:
            self._touch()
        elif on and cap not in self._warned:
            self._warned.add(cap)
            warnings.warn(f"{enum_name(cap)} is recorded but fixedfunc does not render it yet",
                          NotEmulatedWarning, stacklevel=3)
        if cap == GL_COLOR_MATERIAL:
            # Enabling copies the current color in at once; disabling keeps
            # what was tracked last (GL 2.1 section 2.14.3).
            self.lighting.sync_color_material()
            self.asm.copy_current()  # (FLUSH_CURRENT: Mesa's material takes the color)
            self.caps[cap] = on
            if on:
                # ...even a color glPopAttrib restored, which Mesa's color
                # material otherwise ignores until the next glColor.
                self.asm.color_frozen_at = None
            self.lighting.sync_color_material()
            return
        self.caps[cap] = on

    def is_enabled(self, cap):
        if cap in texture.TEXTURE_CAPS:
            return 1 if self.textures.is_enabled(cap) else 0
        if cap in self.client.enabled:
            return 1 if self.client.enabled[cap] else 0
        if cap not in self.caps:
            self.error(GL_INVALID_ENUM)
            return 0
        return 1 if self.caps[cap] else 0

    def enabled(self, cap):
        return self.caps[cap]

    # -- raster state -----------------------------------------------------------
    def _assign(self, name, value):
        """Set a piece of raster state; the pending batch is drawn first only
        if the value really changes (programs re-set state between objects)."""
        if getattr(self, name) != value:
            self._touch()
            setattr(self, name, value)

    def set_viewport(self, x, y, w, h):
        if w < 0 or h < 0:
            return self.error(GL_INVALID_VALUE)
        w = min(int(w), self.max_viewport[0])
        h = min(int(h), self.max_viewport[1])
        self._assign("viewport", (int(x), int(y), w, h))

    def set_depth_range(self, n, f):
        self._assign("depth_range", (_f32(min(max(0.0, float(n)), 1.0)),
                                     _f32(min(max(0.0, float(f)), 1.0))))

    def set_clear_color(self, r, g, b, a):
        self.clear_color = (_f32(r), _f32(g), _f32(b), _f32(a))  # (no FLUSH_VERTICES in Mesa)

    def set_clear_depth(self, d):
        self.clear_depth = min(max(0.0, float(d)), 1.0)  # (NaN: 0, as Mesa's CLAMP)

    def clear(self, mask):
        if mask & ~CLEAR_BITS:
            return self.error(GL_INVALID_VALUE)
        self.asm.mesa_flush()
        self.driver.clear(mask)
        if mask & GL_ACCUM_BUFFER_BIT:  # (pixelrect.py)
            self.pixel.clear_accum_buffer()

    def set_depth_func(self, func):
        if func not in DEPTH_FUNCS:
            return self.error(GL_INVALID_ENUM)
        self._assign("depth_func", int(func))

    def set_depth_mask(self, flag):
        self._assign("depth_mask", 1 if flag else 0)

    def set_blend_func(self, src, dst):
        if src not in BLEND_FACTORS or dst not in BLEND_FACTORS:
            return self.error(GL_INVALID_ENUM)
        self._assign("blend_func", (int(src), int(dst), int(src), int(dst)))

    def set_cull_face(self, face):
        if face not in FACES:
            return self.error(GL_INVALID_ENUM)
        self._assign("cull_face_mode", int(face))

    def set_front_face(self, mode):
        if mode not in (GL_CW, GL_CCW):
            return self.error(GL_INVALID_ENUM)
        self._assign("front_face", int(mode))

    def set_point_size(self, size):
        if not size > 0.0:
            return self.error(GL_INVALID_VALUE)
        self._assign("point_size", _f32(size))
        rasterization.update_point_size(self)  # (clamped to GL_POINT_SIZE_MIN/MAX first)

    def set_line_width(self, width):
        if not width > 0.0:
            return self.error(GL_INVALID_VALUE)
        self._assign("line_width", _f32(width))

    def rasterization(self, command, *args):
        """glLineStipple, glPolygonStipple, glPolygonOffset, glPointParameter
        (rasterization.py): one method, so display lists record them."""
        rasterization.COMMANDS[command](self, *args)

    def set_polygon_mode(self, face, mode):
        if face not in FACES or mode not in (GL_POINT, GL_LINE, GL_FILL):
            return self.error(GL_INVALID_ENUM)
        front, back = self.polygon_mode
        if face != GL_BACK:
            front = int(mode)
        if face != GL_FRONT:
            back = int(mode)
        self._assign("polygon_mode", (front, back))

    def set_color_mask(self, r, g, b, a):
        self._assign("color_mask", tuple(1 if v else 0 for v in (r, g, b, a)))

    def set_shade_model(self, mode):
        # GL_PHONG_WIN (GL_WIN_phong_shading) lights per fragment; Mesa
        # lacks the extension and answers it with GL_INVALID_ENUM.
        if mode not in (GL_FLAT, GL_SMOOTH, GL_PHONG_WIN):
            return self.error(GL_INVALID_ENUM)
        if mode != self.shade_model:
            self._touch()
            self.shade_model = int(mode)
            self.shade_model_flat = mode == GL_FLAT

    @property
    def shade_model_phong(self):
        """Phong shading: lighting per fragment (program.make_key)."""
        return self.shade_model == GL_PHONG_WIN

    # -- immediate mode -----------------------------------------------------
    def begin(self, mode):
        """glBegin; True when it opened a primitive (the gl functions then
        talk to ``self.inside`` until glEnd)."""
        cls = PRIMITIVE_CLASS.get(mode)
        if cls is None:
            return self.error(GL_INVALID_ENUM)
        asm = self.asm
        driver = self.driver
        if (asm.segments and asm.batch_class != cls) or driver.bitmaps \
                or driver.instances is not None:
            driver.flush()
        if not asm.segments:
            asm.compact()  # (it has nothing to do while primitives are pending)
        # Every matrix call is a FLUSH_VERTICES in Mesa, even one that
        # changes nothing (the serials count calls that may change a matrix).
        serial = (self.modelview.serial, self.projection.serial, self.texture.serial)
        note = 0
        if serial != asm.begin_serial or asm.flushed:
            asm.begin_serial = serial
            asm.flushed = False
            note = asm.FLUSH_BEFORE
        asm.begin(int(mode), driver.matrix_slot(), note)
        return True

    def end(self):
        return self.error(GL_INVALID_OPERATION)  # glEnd without glBegin

    # -- client arrays ------------------------------------------------------
    def array_pointer(self, array, size, type_, stride, pointer):
        return self.client.set_pointer(array, size, type_, stride, pointer)

    def enable_client_state(self, cap, on):
        self.client.enable(cap, on)

    def client_active_texture(self, texture):  # (texcoord units: arrays.py)
        self.client.set_active_texture(texture)

    def interleaved_arrays(self, fmt, stride, pointer):
        arrays.set_interleaved(self.client, fmt, stride, pointer)

    def get_pointer(self, pname):
        """glGetPointerv: an array's pointer (a byte offset into its buffer
        or its data's address), the selection or feedback buffer's address;
        as PyOpenGL gives Mesa's, a numpy.uint64 (0 when none)."""
        array = arrays.POINTER_PNAMES.get(pname)
        if array is not None:
            return np.uint64(self.client.pointer_address(array))
        if pname in (GL_SELECTION_BUFFER_POINTER, GL_FEEDBACK_BUFFER_POINTER):
            view = (self.select if pname == GL_SELECTION_BUFFER_POINTER else self.feedback).view
            return np.uint64(0 if view is None else view.ctypes.data)
        self.error(GL_INVALID_ENUM)
        return np.uint64(0)

    def push_client_attrib(self, mask):
        self.client.push(int(mask))

    def pop_client_attrib(self):
        self.client.pop()

    def array_element(self, i):
        """glArrayElement outside glBegin/glEnd: the attribute arrays set the
        current values (the vertex array, if on, has no effect)."""
        values = self.client.element(i)
        values.pop("a_position", None)
        if "index" in values:  # (the color index array sets the current index)
            queries.set_held(self, "index", (values.pop("index"),))
        if self.client.generic_on:
            _generic_elements(self, values)
        self.asm.emit_element(values)

    # -- display lists ------------------------------------------------------
    def _new_stream(self):
        """The assembler took a fresh stream (Assembler.reset): the gl calls
        of the current context pack their records into it from now on."""
        from . import gl
        if gl._ctx is not gl._NONE and gl._ctx.state is self:
            gl._rebind()

    def dispatch(self):
        """(what the gl functions call, where vertex records go) right now."""
        recorder = self.lists.recorder
        if recorder is not None:
            return recorder, recorder.emitter()
        target = self if self.asm.mode is None else self.inside
        return target, self.asm.stream.frombytes  # records packed by the gl calls

    def new_list(self, name, mode):
        return self.lists.new(name, mode)

    def end_list(self):
        return self.error(GL_INVALID_OPERATION)  # not compiling a list

    # (glCallList: self.call_list, the lists' call, bound in __init__)
    def call_lists(self, names):
        self.lists.call_many(names)

    def gen_lists(self, count):
        return self.lists.gen(count)

    def delete_lists(self, first, count):
        self.lists.delete(first, count)

    def is_list(self, name):
        return self.lists.is_list(name)

    def list_base(self, base):
        self.lists.list_base(base)

    # -- texturing (texture.py; these are compiled into display lists) ------------
    def bind_texture(self, target, name):
        self.textures.bind(target, name)

    def active_texture(self, texture):
        self.textures.active_texture(texture)

    def prioritize_textures(self, names, priorities):
        self.textures.prioritize(names, priorities)

    def tex_image(self, *args):
        self.textures.tex_image(*args)

    def tex_sub_image(self, *args):
        self.textures.tex_sub_image(*args)

    def compressed_tex_image(self, *args):
        self.textures.compressed_tex_image(*args)

    def compressed_tex_sub_image(self, *args):
        self.textures.compressed_tex_sub_image(*args)

    def copy_tex_image(self, *args):
        self.textures.copy_tex_image(*args)

    def copy_tex_sub_image(self, *args):
        self.textures.copy_tex_sub_image(*args)

    def tex_parameter(self, target, pname, params):
        self.textures.tex_parameter(target, pname, params)

    def tex_env(self, target, pname, params):
        self.textures.tex_env(target, pname, params)

    def tex_gen(self, coord, pname, params):
        self.textures.tex_gen(coord, pname, params)

    # -- fog (fog.py; compiled into display lists) ---------------------------
    def fog_param(self, pname, params):
        self.fog.set(pname, params)

    # -- the attribute stack ------------------------------------------------
    def push_attrib(self, mask):
        attribs.push(self, int(mask))

    def pop_attrib(self):
        attribs.pop(self)

    # -- queries ------------------------------------------------------------
    def set_held(self, name, *args):
        """glHint, glClearStencil, glIndex...: state only glGet reads (queries.py)."""
        held = (self.hints, self.index_mask)
        queries.set_held(self, name, args)
        if held != (self.hints, self.index_mask):
            # A FLUSH_VERTICES in Mesa (its clear values are none).
            self.asm.mesa_flush()
        elif name == "index":
            self.asm.outside_attribute(INDEX_BIT)  # glIndex: a vbo_exec attribute

    def get(self, pname, target):
        return queries.get(self, pname, target)

    def get_light_values(self, light, pname, integer):
        return queries.get_light(self, light, pname, integer)

    def get_material_values(self, face, pname, integer):
        return queries.get_material(self, face, pname, integer)

    def get_string(self, name, version):
        info = self.driver.info
        strings = {
            GL_VENDOR: "fixedfunc",
            GL_RENDERER: info["GL_RENDERER"],
            GL_VERSION: f"2.1 fixedfunc {version} (on {info['GL_VERSION']})",
            GL_SHADING_LANGUAGE_VERSION: "1.20",
            GL_EXTENSIONS: EXTENSIONS,
        }
        if name not in strings:
            return self.error(GL_INVALID_ENUM)
        return strings[int(name)].encode()

    def read_pixels(self, x, y, width, height, format, type):
        """Validated as Mesa does: the size, then the format (an unknown one
        is GL_INVALID_OPERATION), then the type.  Returns the raw rows, or
        None after an error."""
        if width < 0 or height < 0:
            return self.error(GL_INVALID_VALUE)
        if format not in READ_FORMATS:
            return self.error(GL_INVALID_OPERATION)
        if type not in READ_TYPES:
            return self.error(GL_INVALID_ENUM)
        return self.driver.read_pixels_as(x, y, width, height, int(format), int(type))

    # -- synchronisation ----------------------------------------------------
    def finish(self):
        self.asm.mesa_flush()
        self.driver.finish()

    def flush(self):
        self.asm.mesa_flush()
        self.driver.gl_flush()


drawarrays.install(State)  # glDrawArrays, glDrawElements... (drawarrays.py)
fragment.install(State)  # glAlphaFunc, glScissor, glStencil*, glBlend*, glLogicOp... (fragment.py)


# What refused calls return (GL returns 0 / GL_FALSE from refused queries).
_REFUSED_RESULTS = {"get_error": 0, "is_enabled": 0, "render_mode": 0, "buffer_query": 0,
                    "get_pointer": np.uint64(0)}


class InsideBeginEnd:
    """The state as the gl functions see it between glBegin and glEnd.

    Every call GL does not allow there records GL_INVALID_OPERATION and
    does nothing else (GL 2.1 section 2.6.3).  The vertex attribute calls
    never reach the state, so only the other allowed calls are defined here:
    glEnd, glMaterial, glArrayElement and glCallList(s) (and, as they
    arrive, glEdgeFlag; glEvalCoord and glEvalPoint: evaluators.py).
    """

    def __init__(self, state):
        self.outside = state

    def end(self):
        """glEnd; True, so the gl functions go back to the state itself."""
        self.outside.asm.end()
        return True

    def material(self, face, pname, params):
        self.outside.lighting.material_inside(face, pname, params)

    def material_color(self, face, pname, params):
        return False  # (State's one step is for outside glBegin/glEnd: material())

    def array_element(self, i):
        """glArrayElement: one vertex from the enabled arrays."""
        values = self.outside.client.element(i)
        if "index" in values:
            queries.set_held_inside(self.outside, "index", (values.pop("index"),))
        if self.outside.client.generic_on:
            _generic_elements(self.outside, values)
        self.outside.asm.emit_element(values)

    def call_list(self, name):
        self.outside.lists.call(name)

    def call_lists(self, names):
        self.outside.lists.call_many(names)

    def set_held(self, name, *args):
        queries.set_held_inside(self.outside, name, args)  # glIndex only

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        state = self.outside
        result = _REFUSED_RESULTS.get(name)

        def refused(*args, **kwargs):
            state.error(GL_INVALID_OPERATION)
            return result
        return refused


evaluators.install(State, InsideBeginEnd, ListRecorder)  # (evaluators.py)
selection.install(State)  # (selection.py)
feedback.install(State)  # (feedback.py)


def _generic_elements(state, values):
    """glArrayElement's generic attributes (1-15), taken out of ``values``:
    glVertexAttrib4f of each, before the vertex (glsl.py)."""
    from .glsl import glsl_state
    g = glsl_state(state)
    for name in [n for n in values if n.startswith("a_generic")]:
        g.vertex_attrib(int(name[9:]), values.pop(name))
