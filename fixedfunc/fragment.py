"""Per-fragment operations (GL 2.1 section 4.1) and the buffers they write.

The alpha test, scissor, stencil, blending (separate factors, equations,
constant color), logic op, dithering, the multisample coverage state and
glDrawBuffer / glReadBuffer, kept as immutable values on the State (so
glPushAttrib saves them as they are), validated as Mesa 22.3 validates
(main/stencil.c, blend.c, scissor.c, multisample.c, buffers.c), and applied
at draw time:

- The alpha test is code: llvmpipe tests alpha itself (PIPE_CAP_ALPHA_TEST,
  so Mesa's state tracker lowers nothing), in the color buffer's precision
  (lp_bld_alpha.c): the output alpha and the reference, each clamped to
  [0, 1], are converted to 8 bits (lp_build_clamped_float_to_unsigned_norm:
  x * 255/256 + 2^15 in float, so round-half-even of float(x * 255)) and
  compared as integers.  The function is the program key's ``alpha_test``
  field, the converted reference a uniform.
- Everything else is raster state that core GL still has: mirrored in the
  renderer (:func:`sync`), through rawgl.  The frame is drawn upside down,
  so the scissor box's y is flipped.  llvmpipe has no dithering
  (PIPE_CAP_DITHERING is 0: Mesa never dithers there), so GL_DITHER is kept
  and mirrored but changes no pixel on either side.

The framebuffer has 8 stencil bits on every backend (context.py); Mesa's
stencil reference is clamped to them when used and queried.
"""
import struct

import numpy as np

from .constants import (
    CONSTANTS as C, GL_ALPHA_TEST, GL_ALWAYS, GL_AUX0, GL_BACK, GL_BACK_LEFT, GL_BACK_RIGHT,
    GL_CLEAR, GL_COLOR_ATTACHMENT0, GL_COLOR_BUFFER_BIT, GL_COLOR_LOGIC_OP, GL_COPY, GL_DITHER,
    GL_EQUAL, GL_FRONT, GL_FRONT_AND_BACK, GL_FRONT_LEFT, GL_FRONT_RIGHT, GL_FUNC_ADD, GL_GEQUAL,
    GL_GREATER, GL_KEEP, GL_LEFT, GL_LEQUAL, GL_LESS, GL_MULTISAMPLE, GL_MULTISAMPLE_BIT, GL_NEVER,
    GL_NONE, GL_NOTEQUAL, GL_PIXEL_MODE_BIT, GL_RIGHT, GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE, GL_SCISSOR_BIT, GL_SCISSOR_TEST, GL_SET,
    GL_STENCIL_BUFFER_BIT, GL_STENCIL_TEST, GL_ZERO,
)
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE


def _e(name):
    return int(C[name])


COMPARE_FUNCS = frozenset(range(GL_NEVER, GL_ALWAYS + 1))
STENCIL_OPS = frozenset((GL_KEEP, GL_ZERO, _e("GL_REPLACE"), _e("GL_INCR"), _e("GL_DECR"),
                         _e("GL_INVERT"), _e("GL_INCR_WRAP"), _e("GL_DECR_WRAP")))
FACES = (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK)
BLEND_EQUATIONS = frozenset((GL_FUNC_ADD, _e("GL_FUNC_SUBTRACT"), _e("GL_FUNC_REVERSE_SUBTRACT"),
                             _e("GL_MIN"), _e("GL_MAX")))
LOGIC_OPS = frozenset(range(GL_CLEAR, GL_SET + 1))

STENCIL_BITS = 8
_INT_MAX = 0x7FFFFFFF
MAX_DRAW_BUFFERS = 8
NO_MORE_BUFFERS = (GL_NONE,) * (MAX_DRAW_BUFFERS - 1)


def _f32(x):
    return float(np.float32(x))


def init(state):
    """The GL defaults (Mesa's _mesa_init_color, _mesa_init_stencil,
    _mesa_init_scissor, _mesa_init_multisample; the buffers a pbuffer
    reports: drawing GL_BACK, reading GL_FRONT)."""
    _, _, w, h = state.viewport
    state.alpha_func = (GL_ALWAYS, 0.0)  # (function, reference as given: GLclampf)
    state.scissor_box = (0, 0, w, h)
    # Per face (front, back): (function, reference, value mask), (sfail,
    # zfail, zpass), write mask.  The masks as given (GLuint).
    state.stencil_funcs = ((GL_ALWAYS, 0, 0xFF), (GL_ALWAYS, 0, 0xFF))
    state.stencil_ops = ((GL_KEEP,) * 3, (GL_KEEP,) * 3)
    state.stencil_writemasks = (0xFF, 0xFF)
    state.blend_equation = (GL_FUNC_ADD, GL_FUNC_ADD)  # (RGB, alpha)
    state.blend_color = (0.0, 0.0, 0.0, 0.0)  # unclamped, as given
    state.logic_op = GL_COPY
    state.sample_coverage = (1.0, 0)  # (value, invert)
    state.draw_buffer = GL_BACK
    state.draw_buffers_rest = NO_MORE_BUFFERS  # (GL_DRAW_BUFFER1..7: glDrawBuffers)
    state.read_buffer = GL_FRONT


def double_buffered(state):
    return state.driver.double_buffered


def stencil_bits(state):
    """8, or 0 for a GLUT window that asked for no stencil (its visual has
    none on Mesa's GLX: the stencil test is then off, the reference 0)."""
    return state.driver.stencil_bits


def configure_window(ctx, double, stencil):
    """A GLUT window's buffers as Mesa's GLX visual for its display mode
    gives them (measured with freeglut): double-buffered ones draw and read
    GL_BACK, single-buffered ones GL_FRONT; GLUT_STENCIL or no stencil bits.
    A double-buffered one (not multisampled) gets a front buffer of its own
    (context.attach_front_buffer)."""
    ctx.set_visual(bool(double), STENCIL_BITS if stencil else 0)
    s = ctx.state
    s.draw_buffer = s.read_buffer = GL_BACK if double else GL_FRONT
    s.draw_buffers_rest = NO_MORE_BUFFERS
    if double and not ctx.samples:
        ctx.attach_front_buffer()


def clear_value_mask(state):
    """The stencil clear as glClear writes it: (value, write mask) of the
    front face, 8 bits.  For the pixel-rectangle code too."""
    return state.clear_stencil & 0xFF, state.stencil_writemasks[0] & 0xFF


def stencil_ref(state, face):
    """_mesa_get_stencil_ref: the reference clamped to the stencil bits."""
    return min(max(state.stencil_funcs[face][1], 0), (1 << stencil_bits(state)) - 1)


# -- the calls (State methods, see install) -----------------------------------------------
class FragmentOps:
    """The State methods of this module's gl calls (display lists record
    them by name, as every State method)."""

    def _fragment_assign(self, name, value):
        if getattr(self, name) != value:
            self._touch()
            setattr(self, name, value)

    def set_alpha_func(self, func, ref):
        ref = _f32(ref)
        if (func, ref) == self.alpha_func:
            return
        if func not in COMPARE_FUNCS:
            return self.error(GL_INVALID_ENUM)
        self._touch()
        self.alpha_func = (int(func), ref)

    def set_scissor(self, x, y, width, height):
        if width < 0 or height < 0:
            return self.error(GL_INVALID_VALUE)
        self._fragment_assign("scissor_box", (int(x), int(y), int(width), int(height)))

    def set_stencil_func(self, func, ref, mask):
        if func not in COMPARE_FUNCS:
            return self.error(GL_INVALID_ENUM)
        entry = (int(func), int(ref), int(mask) & 0xFFFFFFFF)
        self._fragment_assign("stencil_funcs", (entry, entry))

    def set_stencil_func_separate(self, face, func, ref, mask):
        if face not in FACES or func not in COMPARE_FUNCS:
            return self.error(GL_INVALID_ENUM)
        entry = (int(func), int(ref), int(mask) & 0xFFFFFFFF)
        front, back = self.stencil_funcs
        self._touch()  # (Mesa flushes even when nothing changes)
        self.stencil_funcs = (entry if face != GL_BACK else front,
                              entry if face != GL_FRONT else back)

    def set_stencil_op(self, sfail, zfail, zpass):
        if sfail not in STENCIL_OPS or zfail not in STENCIL_OPS or zpass not in STENCIL_OPS:
            return self.error(GL_INVALID_ENUM)
        entry = (int(sfail), int(zfail), int(zpass))
        self._fragment_assign("stencil_ops", (entry, entry))

    def set_stencil_op_separate(self, face, sfail, zfail, zpass):
        if sfail not in STENCIL_OPS or zfail not in STENCIL_OPS or zpass not in STENCIL_OPS \
                or face not in FACES:
            return self.error(GL_INVALID_ENUM)
        entry = (int(sfail), int(zfail), int(zpass))
        front, back = self.stencil_ops
        self._fragment_assign("stencil_ops", (entry if face != GL_BACK else front,
                                              entry if face != GL_FRONT else back))

    def set_stencil_mask(self, mask):
        mask = int(mask) & 0xFFFFFFFF
        self._fragment_assign("stencil_writemasks", (mask, mask))

    def set_stencil_mask_separate(self, face, mask):
        if face not in FACES:
            return self.error(GL_INVALID_ENUM)
        mask = int(mask) & 0xFFFFFFFF
        front, back = self.stencil_writemasks
        self._touch()
        self.stencil_writemasks = (mask if face != GL_BACK else front,
                                   mask if face != GL_FRONT else back)

    def set_blend_func_separate(self, src_rgb, dst_rgb, src_alpha, dst_alpha):
        from .state import BLEND_FACTORS
        # (Mesa's validate_blend_factors: in that order, all GL_INVALID_ENUM)
        if any(f not in BLEND_FACTORS for f in (src_rgb, dst_rgb, src_alpha, dst_alpha)):
            return self.error(GL_INVALID_ENUM)
        self._fragment_assign("blend_func", (int(src_rgb), int(dst_rgb), int(src_alpha),
                                             int(dst_alpha)))

    def set_blend_equation(self, mode):
        self.set_blend_equation_separate(mode, mode)

    def set_blend_equation_separate(self, mode_rgb, mode_alpha):
        if (mode_rgb, mode_alpha) == self.blend_equation:
            return  # (Mesa: before any check)
        if mode_rgb not in BLEND_EQUATIONS or mode_alpha not in BLEND_EQUATIONS:
            return self.error(GL_INVALID_ENUM)
        self._touch()
        self.blend_equation = (int(mode_rgb), int(mode_alpha))

    def set_blend_color(self, red, green, blue, alpha):
        self._fragment_assign("blend_color", tuple(_f32(v) for v in (red, green, blue, alpha)))

    def set_logic_op(self, opcode):
        if opcode == self.logic_op:
            return
        if opcode not in LOGIC_OPS:
            return self.error(GL_INVALID_ENUM)
        self._touch()
        self.logic_op = int(opcode)

    def set_sample_coverage(self, value, invert):
        self._fragment_assign("sample_coverage",
                              (min(max(0.0, _f32(value)), 1.0), 1 if invert else 0))

    def set_draw_buffer(self, buffer):
        self.asm.mesa_flush()
        if buffer != GL_NONE:
            bits = _buffer_bits(self, buffer, drawing=True)
            if bits is None:
                return self.error(GL_INVALID_ENUM)
            if not bits:
                return self.error(GL_INVALID_OPERATION)
        self._fragment_assign("draw_buffer", int(buffer))
        self._fragment_assign("draw_buffers_rest", NO_MORE_BUFFERS)  # (_mesa_drawbuffers)

    def set_draw_buffers(self, n, buffers):
        """glDrawBuffers(n, buffers) as Mesa 22.3's draw_buffers on the
        window-system framebuffer of a GL 4.5 compatibility context: n out
        of [0, MAX_DRAW_BUFFERS] GL_INVALID_VALUE; then each entry in turn:
        GL_BACK alone (n == 1, else GL_INVALID_OPERATION), GL_FRONT, GL_LEFT,
        GL_RIGHT, GL_FRONT_AND_BACK and non-buffers GL_INVALID_ENUM, a buffer
        that does not exist (single-buffered: the back ones are the front
        ones) or is named twice GL_INVALID_OPERATION.  ``buffers`` is a
        tuple of n ints."""
        self.asm.mesa_flush()
        if n < 0 or n > MAX_DRAW_BUFFERS:
            return self.error(GL_INVALID_VALUE)
        used = 0
        for buffer in buffers:
            if buffer == GL_BACK:
                if n != 1:
                    return self.error(GL_INVALID_OPERATION)
            elif buffer in (GL_FRONT, GL_LEFT, GL_RIGHT, GL_FRONT_AND_BACK):
                return self.error(GL_INVALID_ENUM)
            if buffer == GL_NONE:
                continue
            bits = _buffer_bits(self, buffer, drawing=True)
            if bits is None:
                return self.error(GL_INVALID_ENUM)
            if not bits or bits & used:
                return self.error(GL_INVALID_OPERATION)
            used |= bits
        full = tuple(int(b) for b in buffers) + (GL_NONE,) * (MAX_DRAW_BUFFERS - n)
        self._fragment_assign("draw_buffer", full[0])
        self._fragment_assign("draw_buffers_rest", full[1:])

    def set_read_buffer(self, buffer):
        self.asm.mesa_flush()
        if buffer != GL_NONE:
            bits = _buffer_bits(self, buffer, drawing=False)
            if bits is None:
                return self.error(GL_INVALID_ENUM)
            if not bits:
                return self.error(GL_INVALID_OPERATION)
        self._fragment_assign("read_buffer", int(buffer))


# The color buffers a name selects (buffers.c draw_buffer_enum_to_bitmask,
# read_buffer_enum_to_index): front left 1, back left 2, the right ones 4 and
# 8, something that never exists here (aux buffers, FBO attachments) 16.
_DRAW_BITS = {GL_FRONT: 1 | 4, GL_BACK: 2 | 8, GL_RIGHT: 4 | 8, GL_FRONT_RIGHT: 4,
              GL_BACK_RIGHT: 8, GL_BACK_LEFT: 2, GL_FRONT_AND_BACK: 15, GL_LEFT: 1 | 2,
              GL_FRONT_LEFT: 1}
_READ_BITS = {GL_FRONT: 1, GL_BACK: 2, GL_RIGHT: 4, GL_FRONT_RIGHT: 4, GL_BACK_RIGHT: 8,
              GL_BACK_LEFT: 2, GL_LEFT: 1, GL_FRONT_LEFT: 1, GL_FRONT_AND_BACK: 1}
_BACK_TO_FRONT = {GL_BACK: GL_FRONT, GL_BACK_RIGHT: GL_FRONT_RIGHT, GL_BACK_LEFT: GL_FRONT_LEFT}


def draw_buffer_list(state):
    """GL_DRAW_BUFFER0..7."""
    return (state.draw_buffer,) + state.draw_buffers_rest


def num_color_draw_buffers(state):
    """Mesa's fb->_NumColorDrawBuffers (_mesa_drawbuffers): the buffers
    draw buffer 0 names when it names more than one (GL_FRONT_AND_BACK in
    a double-buffered window: 2), else one past the last one that is not
    GL_NONE."""
    count = bin(_buffer_bits(state, state.draw_buffer, drawing=True) or 0).count("1")
    if count > 1:
        return count
    listed = draw_buffer_list(state)
    return max((i + 1 for i, b in enumerate(listed) if b != GL_NONE), default=0)


def _buffer_bits(state, buffer, drawing):
    """The existing buffers ``buffer`` names (0: none exists), or None for
    a name that is no buffer at all (GL_INVALID_ENUM)."""
    double = double_buffered(state)
    if not double:  # (_mesa_back_to_front_if_single_buffered)
        buffer = _BACK_TO_FRONT.get(buffer, buffer)
    if GL_AUX0 <= buffer <= GL_AUX0 + 3 or GL_COLOR_ATTACHMENT0 <= buffer <= GL_COLOR_ATTACHMENT0 + 31:
        return 0
    bits = (_DRAW_BITS if drawing else _READ_BITS).get(buffer)
    if bits is None:
        return None
    return bits & (3 if double else 1)


def install(cls):
    """Give the State class this module's methods (state.py calls it)."""
    for name, value in vars(FragmentOps).items():
        if callable(value) and not name.startswith("__"):
            setattr(cls, name, value)


# -- draw time ----------------------------------------------------------------------------
def sync(renderer):
    """Mirror the per-fragment state into core GL (renderer.sync_common:
    draws and clears).  Each piece is set through the renderer's mirror
    where the mirror's own test (``applied.get(name) != value``, written out
    here, as clip.native reads it) finds it changed: a draw's fixed cost,
    no call or applier made for the pieces that hold."""
    s, raw, _set, _enable = renderer.state, renderer.raw, renderer.mirror, renderer.mirror_enable
    a = renderer._applied
    caps = s.caps
    on = caps[GL_SCISSOR_TEST]
    if a.get(GL_SCISSOR_TEST) != on:
        _enable(GL_SCISSOR_TEST, on)
    if on:
        v = (s.scissor_box, renderer.frame_height)
        if a.get("scissor") != v:
            _set("scissor", v, lambda v: _raw_scissor(raw, v))
    stencil = caps[GL_STENCIL_TEST] and stencil_bits(s) > 0  # (as st_atom_depth.c)
    if a.get(GL_STENCIL_TEST) != stencil:
        _enable(GL_STENCIL_TEST, stencil)
    if stencil:
        for i, face in ((0, GL_FRONT), (1, GL_BACK)):
            func, _, mask = s.stencil_funcs[i]
            _set(("stencil_func", i), (func, stencil_ref(s, i), mask & 0xFF),
                 lambda v, face=face: raw.glStencilFuncSeparate(face, *v))
            _set(("stencil_op", i), s.stencil_ops[i],
                 lambda v, face=face: raw.glStencilOpSeparate(face, *v))
    masks = s.stencil_writemasks
    if a.get(_STENCIL_MASK_FRONT) != masks[0] & 0xFF or a.get(_STENCIL_MASK_BACK) != masks[1] & 0xFF:
        for i, face in ((0, GL_FRONT), (1, GL_BACK)):
            _set(("stencil_mask", i), masks[i] & 0xFF,
                 lambda v, face=face: raw.glStencilMaskSeparate(face, v))
    v = s.blend_equation
    if a.get("blend_equation") != v:
        _set("blend_equation", v, lambda v: raw.glBlendEquationSeparate(*v))
    v = tuple(min(max(c, 0.0), 1.0) for c in s.blend_color)
    if a.get("blend_color") != v:
        _set("blend_color", v, lambda v: raw.glBlendColor(*v))
    on = caps[GL_COLOR_LOGIC_OP]
    if a.get(GL_COLOR_LOGIC_OP) != on:
        _enable(GL_COLOR_LOGIC_OP, on)
    v = s.logic_op
    if a.get("logic_op") != v:
        _set("logic_op", v, raw.glLogicOp)
    for cap in _SAMPLE_CAPS:
        on = caps[cap]
        if a.get(cap) != on:
            _enable(cap, on)
    v = s.sample_coverage
    if a.get("sample_coverage") != v:
        _set("sample_coverage", v, lambda v: raw.glSampleCoverage(*v))
    _set("draw_buffer", _attachment(s), raw.glDrawBuffer)


_STENCIL_MASK_FRONT, _STENCIL_MASK_BACK = ("stencil_mask", 0), ("stencil_mask", 1)
_SAMPLE_CAPS = (GL_DITHER, GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE,
                GL_SAMPLE_COVERAGE)  # (sync's enables, in its order)


def read_attachment(state):
    """The core read buffer for glReadBuffer's: a double-buffered window's
    front buffer (attachment 1) for GL_FRONT, GL_FRONT_LEFT, GL_LEFT and
    GL_FRONT_AND_BACK (buffers.c reads the front left one for those), else
    the back (or only) buffer."""
    if state.read_buffer in (GL_FRONT, GL_FRONT_LEFT, GL_LEFT, GL_FRONT_AND_BACK) and \
            state.driver.front_buffer:
        return GL_COLOR_ATTACHMENT0 + 1
    return GL_COLOR_ATTACHMENT0


def _attachment(state):
    """The core draw buffer for glDrawBuffer's: GL_NONE, the back (or only)
    buffer on color attachment 0, or a double-buffered window's front one
    on attachment 1 (context.attach_front_buffer).  GL_FRONT_AND_BACK and
    GL_LEFT draw into the back buffer only (see the README).  Of
    glDrawBuffers' list, the first one that is not GL_NONE: the
    fixed-function pipeline's color (and gl_FragColor) goes to all of them,
    and they are one buffer (the README: two in a window)."""
    buffer = next((b for b in draw_buffer_list(state) if b != GL_NONE), GL_NONE)
    if buffer == GL_NONE:
        return GL_NONE
    if buffer in (GL_FRONT, GL_FRONT_LEFT) and state.driver.front_buffer:
        return GL_COLOR_ATTACHMENT0 + 1
    return GL_COLOR_ATTACHMENT0


def _raw_scissor(raw, value):
    (x, y, w, h), frame_height = value
    raw.glScissor(x, frame_height - y - h, w, h)  # (the frame is upside down)


def no_scissor(renderer):
    """Scissoring off for a copy of the whole frame (a blit honours it)."""
    renderer.mirror_enable(GL_SCISSOR_TEST, False)


# -- the alpha test in the program key ----------------------------------------------------
_COMPARE = {GL_NEVER: "false", GL_LESS: "<", GL_EQUAL: "==", GL_LEQUAL: "<=", GL_GREATER: ">",
            GL_NOTEQUAL: "!=", GL_GEQUAL: ">=", GL_ALWAYS: "true"}


def _alpha_key(state, cls, renderer):
    if not state.caps[GL_ALPHA_TEST] or state.alpha_func[0] == GL_ALWAYS:
        return None  # (Mesa lowers nothing for GL_ALWAYS)
    return state.alpha_func[0]


def alpha_defines(func, key=None):
    """The alpha test's #define lines; FF_ALPHA_VALUE is the tested alpha
    (alpha_test_fragment.glsl: the generated program's frag_color.a)."""
    op = _COMPARE[func]
    test = op if op in ("true", "false") else \
        f"roundEven(clamp(FF_ALPHA_VALUE, 0.0, 1.0) * 255.0) {op} u_alpha_ref"
    return ["#define FF_ALPHA_TEST 1", f"#define FF_ALPHA_PASSES ({test})"]


_alpha_defines = alpha_defines


def alpha_ref_8bit(ref):
    """The reference as llvmpipe compares it: clamped, then to 8 bits."""
    x = np.float32(min(max(ref, 0.0), 1.0)) * np.float32(255.0)
    return float(np.round(x))  # (numpy rounds halves to even)


def bitmap_defines(state):
    """The alpha test's #define lines for glBitmap's program (a tuple): Mesa
    tests bitmap fragments too (llvmpipe's test is depth-stencil-alpha state)."""
    func = _alpha_key(state, None, None)
    return () if func is None else tuple(_alpha_defines(func, None))


def _alpha_upload(renderer, program, key):
    ref = renderer.state.alpha_func[1]
    program.set("u_alpha_ref", ref, struct.pack("f", alpha_ref_8bit(ref)))


def _register():
    from . import attribs, program, queries
    program.register_feature(program.Feature("alpha_test", _alpha_key, _alpha_defines,
                                             upload=_alpha_upload, stages=(program.FRAGMENT,)))

    def clamp01(values):
        return [min(max(0.0, v), 1.0) for v in values]  # (NaN: 0, as Mesa's CLAMP)
    entries = {
        "GL_ALPHA_TEST_FUNC": ("e", lambda s: (s.alpha_func[0],)),
        "GL_ALPHA_TEST_REF": ("n", lambda s: clamp01(s.alpha_func[1:])),
        "GL_SCISSOR_BOX": ("i", lambda s: s.scissor_box),
        "GL_STENCIL_BITS": ("i", lambda s: (stencil_bits(s),)),
        "GL_BLEND_SRC": ("e", lambda s: (s.blend_func[0],)),
        "GL_BLEND_DST": ("e", lambda s: (s.blend_func[1],)),
        "GL_BLEND_SRC_RGB": ("e", lambda s: (s.blend_func[0],)),
        "GL_BLEND_DST_RGB": ("e", lambda s: (s.blend_func[1],)),
        "GL_BLEND_SRC_ALPHA": ("e", lambda s: (s.blend_func[2],)),
        "GL_BLEND_DST_ALPHA": ("e", lambda s: (s.blend_func[3],)),
        "GL_BLEND_EQUATION_RGB": ("e", lambda s: (s.blend_equation[0],)),
        "GL_BLEND_EQUATION_ALPHA": ("e", lambda s: (s.blend_equation[1],)),
        "GL_BLEND_COLOR": ("n", lambda s: clamp01(s.blend_color)),
        "GL_LOGIC_OP_MODE": ("e", lambda s: (s.logic_op,)),
        "GL_SAMPLE_COVERAGE_VALUE": ("f", lambda s: (s.sample_coverage[0],)),
        "GL_SAMPLE_COVERAGE_INVERT": ("b", lambda s: (s.sample_coverage[1],)),
        "GL_DRAW_BUFFER": ("e", lambda s: (s.draw_buffer,)),
        # (GL 2.0's draw buffer list: glDrawBuffer sets the first, the rest are NONE)
        "GL_DRAW_BUFFER0": ("e", lambda s: (s.draw_buffer,)),
        "GL_READ_BUFFER": ("e", lambda s: (s.read_buffer,)),
        "GL_DOUBLEBUFFER": ("b", lambda s: (double_buffered(s),)),
    }
    for prefix, face in (("GL_STENCIL_", 0), ("GL_STENCIL_BACK_", 1)):
        entries.update({
            prefix + "FUNC": ("e", lambda s, f=face: (s.stencil_funcs[f][0],)),
            prefix + "REF": ("i", lambda s, f=face: (stencil_ref(s, f),)),
            prefix + "VALUE_MASK": ("u", lambda s, f=face: (s.stencil_funcs[f][2],)),
            prefix + "WRITEMASK": ("u", lambda s, f=face: (s.stencil_writemasks[f],)),
            prefix + "FAIL": ("e", lambda s, f=face: (s.stencil_ops[f][0],)),
            prefix + "PASS_DEPTH_FAIL": ("e", lambda s, f=face: (s.stencil_ops[f][1],)),
            prefix + "PASS_DEPTH_PASS": ("e", lambda s, f=face: (s.stencil_ops[f][2],)),
        })
    entries.update({f"GL_DRAW_BUFFER{i}": ("e", lambda s, i=i: (s.draw_buffers_rest[i - 1],))
                    for i in range(1, MAX_DRAW_BUFFERS)})
    queries.register(entries)
    # glPushAttrib: where Mesa's attrib.c keeps each (GL 2.1 tables 6.20-6.24).
    extra = {
        GL_COLOR_BUFFER_BIT: ("alpha_func", "blend_equation", "blend_color",
                              "logic_op", "draw_buffer", "draw_buffers_rest"),
        GL_STENCIL_BUFFER_BIT: ("stencil_funcs", "stencil_ops", "stencil_writemasks"),
        GL_SCISSOR_BIT: ("scissor_box",),
        GL_MULTISAMPLE_BIT: ("sample_coverage",),
        GL_PIXEL_MODE_BIT: ("read_buffer",),
    }
    for bit, fields in extra.items():
        have = attribs.GROUP_FIELDS.get(bit, ())
        attribs.GROUP_FIELDS[bit] = have + tuple(f for f in fields if f not in have)


_register()
