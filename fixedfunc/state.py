"""Fixed-function state, kept in Python, validated the way Mesa validates.

Each public method is one GL call's semantics.  It checks everything first
and reports an error through :meth:`State.error` *before* it writes
anything, so an erroneous call changes nothing.  Anything a pending batch
would be drawn with must not change under it: :meth:`State._touch` draws the
batch first.
"""
import math
import warnings

from . import matrix
from .constants import CONSTANTS, enum_name
from .errors import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE,
                     GL_NO_ERROR, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW,
                     GLError, calling_function)
from .immediate import Assembler
from .matrix import MatrixStack

C = CONSTANTS

GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE = 0x1700, 0x1701, 0x1702
# Mesa's limits (src/mesa/main/config.h).
MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 32
MAX_TEXTURE_STACK_DEPTH = 10
MAX_LIGHTS = 8

GL_FLAT, GL_SMOOTH = 0x1D00, 0x1D01
GL_PHONG_WIN = 0x80EA
GL_FRONT, GL_BACK, GL_FRONT_AND_BACK = 0x0404, 0x0405, 0x0408
GL_CW, GL_CCW = 0x0900, 0x0901
GL_POINT, GL_LINE, GL_FILL = 0x1B00, 0x1B01, 0x1B02

DEPTH_FUNCS = frozenset(range(0x0200, 0x0208))  # GL_NEVER .. GL_ALWAYS
BLEND_SRC = frozenset(int(C[n]) for n in (
    "GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
    "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
    "GL_ONE_MINUS_DST_ALPHA", "GL_CONSTANT_COLOR", "GL_ONE_MINUS_CONSTANT_COLOR",
    "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA", "GL_SRC_ALPHA_SATURATE"))
BLEND_DST = BLEND_SRC  # GL 1.4+ accepts every factor for both (Mesa too)
PRIMITIVE_MODES = frozenset(range(0, 10))
CLEAR_BITS = 0x4000 | 0x0100 | 0x0400 | 0x0200  # color, depth, stencil, accum

# Capabilities fixedfunc renders.  The others GL 2.1 defines are held for
# glIsEnabled so programs run, with one warning that they are not emulated.
RENDERED_CAPS = {
    "GL_DEPTH_TEST": False, "GL_BLEND": False, "GL_CULL_FACE": False,
    "GL_DITHER": True, "GL_MULTISAMPLE": True,
}
HELD_CAPS = [
    "GL_ALPHA_TEST", "GL_AUTO_NORMAL", "GL_COLOR_LOGIC_OP", "GL_COLOR_MATERIAL",
    "GL_COLOR_SUM", "GL_FOG", "GL_INDEX_LOGIC_OP", "GL_LIGHTING", "GL_LINE_SMOOTH",
    "GL_LINE_STIPPLE", "GL_NORMALIZE", "GL_POINT_SMOOTH", "GL_POINT_SPRITE",
    "GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT",
    "GL_POLYGON_SMOOTH", "GL_POLYGON_STIPPLE", "GL_RESCALE_NORMAL",
    "GL_SAMPLE_ALPHA_TO_COVERAGE", "GL_SAMPLE_ALPHA_TO_ONE", "GL_SAMPLE_COVERAGE",
    "GL_SCISSOR_TEST", "GL_STENCIL_TEST", "GL_TEXTURE_1D", "GL_TEXTURE_2D",
    "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_GEN_Q", "GL_TEXTURE_GEN_R",
    "GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T", "GL_VERTEX_PROGRAM_POINT_SIZE",
    "GL_VERTEX_PROGRAM_TWO_SIDE",
    "GL_MAP1_COLOR_4", "GL_MAP1_INDEX", "GL_MAP1_NORMAL", "GL_MAP1_TEXTURE_COORD_1",
    "GL_MAP1_TEXTURE_COORD_2", "GL_MAP1_TEXTURE_COORD_3", "GL_MAP1_TEXTURE_COORD_4",
    "GL_MAP1_VERTEX_3", "GL_MAP1_VERTEX_4", "GL_MAP2_COLOR_4", "GL_MAP2_INDEX",
    "GL_MAP2_NORMAL", "GL_MAP2_TEXTURE_COORD_1", "GL_MAP2_TEXTURE_COORD_2",
    "GL_MAP2_TEXTURE_COORD_3", "GL_MAP2_TEXTURE_COORD_4", "GL_MAP2_VERTEX_3",
    "GL_MAP2_VERTEX_4",
] + [f"GL_CLIP_PLANE{i}" for i in range(6)] + [f"GL_LIGHT{i}" for i in range(MAX_LIGHTS)]


def legacy_point_size(size, largest):
    """The integer width a non-antialiased point rasterizes at.

    Measured on Mesa's llvmpipe: sizes round to nearest with halves going
    down (2.5 draws 2 pixels wide, 2.6 draws 3), and never below one pixel.
    """
    return float(min(max(1, math.ceil(size - 0.5)), int(largest)))


class NotEmulatedWarning(UserWarning):
    """A GL feature is accepted and recorded but not rendered (yet)."""


def _f32(x):
    """Round to float32, the precision GL stores state in."""
    import struct
    return struct.unpack("f", struct.pack("f", float(x)))[0]


class State:
    """All the fixed-function state of one context."""

    def __init__(self, width, height, error_checking):
        self._error_checking = error_checking  # callable returning the switch
        self.error_flag = GL_NO_ERROR
        self.asm = Assembler()
        self.renderer = None  # set by the context
        self.modelview = MatrixStack(MAX_MODELVIEW_STACK_DEPTH)
        self.projection = MatrixStack(MAX_PROJECTION_STACK_DEPTH)
        self.texture = MatrixStack(MAX_TEXTURE_STACK_DEPTH)
        self.stacks = {GL_MODELVIEW: self.modelview, GL_PROJECTION: self.projection,
                       GL_TEXTURE: self.texture}
        self.matrix_mode_value = GL_MODELVIEW
        self.current_stack = self.modelview
        self.caps = {int(C[n]): v for n, v in RENDERED_CAPS.items()}
        self.caps.update({int(C[n]): False for n in HELD_CAPS})
        self.rendered_caps = frozenset(int(C[n]) for n in RENDERED_CAPS)
        self._warned = set()
        self.viewport = (0, 0, width, height)
        self.max_viewport = (16384, 16384)
        self.depth_range = (0.0, 1.0)
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.clear_depth = 1.0
        self.depth_func = 0x0201  # GL_LESS
        self.depth_mask = 1
        self.blend_func = (1, 0)  # GL_ONE, GL_ZERO
        self.cull_face_mode = GL_BACK
        self.front_face = GL_CCW
        self.point_size = 1.0
        self.point_size_int = 1.0
        self.line_width = 1.0
        self.point_size_range = (1.0, 255.0)
        self.line_width_range = (1.0, 255.0)
        self.polygon_mode = (GL_FILL, GL_FILL)
        self.color_mask = (1, 1, 1, 1)
        self.shade_model = GL_SMOOTH
        self.shade_model_flat = False

    # -- errors -------------------------------------------------------------
    def error(self, code):
        """Report GL error ``code`` for the call in progress.

        Raises :class:`GLError` (the default) or records the code for
        glGetError; the first error recorded sticks until it is read, as
        Mesa does.  Returns None so callers can ``return self.error(...)``.
        """
        if self._error_checking():
            func, args = calling_function()
            raise GLError(code, baseOperation=func, pyArgs=args)
        if self.error_flag == GL_NO_ERROR:
            self.error_flag = code
        return None

    def get_error(self):
        if self.asm.inside:
            # glGetError is not allowed between glBegin and glEnd.
            self.error(GL_INVALID_OPERATION)
            return GL_NO_ERROR
        code, self.error_flag = self.error_flag, GL_NO_ERROR
        return code

    def outside_begin_end(self):
        """True when the call may proceed; otherwise reports the error."""
        if self.asm.mode is None:
            return True
        self.error(GL_INVALID_OPERATION)
        return False

    def _touch(self):
        """State the pending batch depends on is about to change: draw it."""
        if self.asm.segments:
            self.renderer.flush()

    # -- matrices -----------------------------------------------------------
    def matrix_mode(self, mode):
        if not self.outside_begin_end():
            return
        stack = self.stacks.get(mode)
        if stack is None:
            return self.error(GL_INVALID_ENUM)
        self.matrix_mode_value = mode
        self.current_stack = stack

    def _matrix_op(self):
        """The stack a matrix call applies to, after the batch is drawn."""
        if not self.outside_begin_end():
            return None
        stack = self.current_stack
        if stack is not self.texture:
            self._touch()
        return stack

    def load_identity(self):
        stack = self._matrix_op()
        if stack is not None:
            stack.load(matrix.IDENTITY)

    def load_matrix(self, m):
        stack = self._matrix_op()
        if stack is not None:
            stack.load(m)

    def mult_matrix(self, m):
        stack = self._matrix_op()
        if stack is not None:
            stack.multiply(m)

    def translate(self, x, y, z):
        stack = self._matrix_op()
        if stack is not None:
            stack.translate(x, y, z)

    def scale(self, x, y, z):
        stack = self._matrix_op()
        if stack is not None:
            stack.scale(x, y, z)

    def rotate(self, angle, x, y, z):
        stack = self._matrix_op()
        if stack is not None:
            m = matrix.rotation(angle, x, y, z)
            if m is not None:
                stack.multiply(m)

    def frustum(self, l, r, b, t, n, f):
        if not self.outside_begin_end():
            return
        if n <= 0.0 or f <= 0.0 or n == f or l == r or t == b:
            return self.error(GL_INVALID_VALUE)
        self.mult_matrix(matrix.frustum(l, r, b, t, n, f))

    def ortho(self, l, r, b, t, n, f):
        if not self.outside_begin_end():
            return
        if l == r or b == t or n == f:
            return self.error(GL_INVALID_VALUE)
        self.mult_matrix(matrix.ortho(l, r, b, t, n, f))

    def push_matrix(self):
        stack = self._matrix_op()
        if stack is not None and not stack.push():
            self.error(GL_STACK_OVERFLOW)

    def pop_matrix(self):
        stack = self._matrix_op()
        if stack is not None and not stack.pop():
            self.error(GL_STACK_UNDERFLOW)

    # -- enables ------------------------------------------------------------
    def set_capability(self, cap, on):
        if not self.outside_begin_end():
            return
        if cap not in self.caps:
            return self.error(GL_INVALID_ENUM)
        on = bool(on)
        if self.caps[cap] == on:
            return
        if cap in self.rendered_caps:
            self._touch()
        elif on and cap not in self._warned:
            self._warned.add(cap)
            warnings.warn(f"{enum_name(cap)} is recorded but fixedfunc does not render it yet",
                          NotEmulatedWarning, stacklevel=4)
        self.caps[cap] = on

    def is_enabled(self, cap):
        if not self.outside_begin_end():
            return 0
        if cap not in self.caps:
            self.error(GL_INVALID_ENUM)
            return 0
        return 1 if self.caps[cap] else 0

    def enabled(self, cap):
        return self.caps[cap]

    # -- raster state -----------------------------------------------------------
    def set_viewport(self, x, y, w, h):
        if not self.outside_begin_end():
            return
        if w < 0 or h < 0:
            return self.error(GL_INVALID_VALUE)
        w = min(int(w), self.max_viewport[0])
        h = min(int(h), self.max_viewport[1])
        self._touch()
        self.viewport = (int(x), int(y), w, h)

    def set_depth_range(self, n, f):
        if not self.outside_begin_end():
            return
        self._touch()
        self.depth_range = (_f32(min(max(float(n), 0.0), 1.0)), _f32(min(max(float(f), 0.0), 1.0)))

    def set_clear_color(self, r, g, b, a):
        if self.outside_begin_end():
            self.clear_color = (_f32(r), _f32(g), _f32(b), _f32(a))

    def set_clear_depth(self, d):
        if self.outside_begin_end():
            self.clear_depth = min(max(float(d), 0.0), 1.0)

    def clear(self, mask):
        if not self.outside_begin_end():
            return
        if mask & ~CLEAR_BITS:
            return self.error(GL_INVALID_VALUE)
        self.renderer.clear(mask)

    def set_depth_func(self, func):
        if not self.outside_begin_end():
            return
        if func not in DEPTH_FUNCS:
            return self.error(GL_INVALID_ENUM)
        self._touch()
        self.depth_func = int(func)

    def set_depth_mask(self, flag):
        if self.outside_begin_end():
            self._touch()
            self.depth_mask = 1 if flag else 0

    def set_blend_func(self, src, dst):
        if not self.outside_begin_end():
            return
        if src not in BLEND_SRC or dst not in BLEND_DST:
            return self.error(GL_INVALID_ENUM)
        self._touch()
        self.blend_func = (int(src), int(dst))

    def set_cull_face(self, face):
        if not self.outside_begin_end():
            return
        if face not in (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK):
            return self.error(GL_INVALID_ENUM)
        self._touch()
        self.cull_face_mode = int(face)

    def set_front_face(self, mode):
        if not self.outside_begin_end():
            return
        if mode not in (GL_CW, GL_CCW):
            return self.error(GL_INVALID_ENUM)
        self._touch()
        self.front_face = int(mode)

    def set_point_size(self, size):
        if not self.outside_begin_end():
            return
        if not size > 0.0:
            return self.error(GL_INVALID_VALUE)
        self._touch()
        self.point_size = _f32(size)
        self.point_size_int = legacy_point_size(self.point_size, self.point_size_range[1])

    def set_line_width(self, width):
        if not self.outside_begin_end():
            return
        if not width > 0.0:
            return self.error(GL_INVALID_VALUE)
        self._touch()
        self.line_width = _f32(width)

    def set_polygon_mode(self, face, mode):
        if not self.outside_begin_end():
            return
        if face not in (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK) or mode not in (GL_POINT, GL_LINE, GL_FILL):
            return self.error(GL_INVALID_ENUM)
        self._touch()
        front, back = self.polygon_mode
        if face != GL_BACK:
            front = int(mode)
        if face != GL_FRONT:
            back = int(mode)
        self.polygon_mode = (front, back)

    def set_color_mask(self, r, g, b, a):
        if self.outside_begin_end():
            self._touch()
            self.color_mask = tuple(1 if v else 0 for v in (r, g, b, a))

    def set_shade_model(self, mode):
        if not self.outside_begin_end():
            return
        if mode not in (GL_FLAT, GL_SMOOTH):
            return self.error(GL_INVALID_ENUM)
        if mode != self.shade_model:
            self._touch()
            self.shade_model = int(mode)
            self.shade_model_flat = mode == GL_FLAT

    # -- immediate mode -----------------------------------------------------
    def begin(self, mode):
        asm = self.asm
        if asm.mode is not None:
            return self.error(GL_INVALID_OPERATION)
        if mode not in PRIMITIVE_MODES:
            return self.error(GL_INVALID_ENUM)
        from .primitives import PRIMITIVE_CLASS
        if asm.segments and asm.batch_class != PRIMITIVE_CLASS[mode]:
            self.renderer.flush()
        asm.begin(int(mode))

    def end(self):
        if self.asm.mode is None:
            return self.error(GL_INVALID_OPERATION)
        self.asm.end()

    # -- synchronisation ----------------------------------------------------
    def finish(self):
        if self.outside_begin_end():
            self.renderer.flush()
            self.renderer.raw.glFinish()

    def flush(self):
        if self.outside_begin_end():
            self.renderer.flush()
            self.renderer.raw.glFlush()
