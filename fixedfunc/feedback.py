"""Feedback (GL 2.1 section 5.3): glFeedbackBuffer, glPassThrough and
glRenderMode(GL_FEEDBACK), as Mesa 22.3 (gallium) implements them.

State (``state.feedback``) and commands follow src/mesa/main/feedback.c;
the values follow st_cb_feedback.c's feedback stage, fed by the draw
module's pipeline (drawpipe.py, the same stages as selection): a
GL_POINT_TOKEN, GL_LINE_TOKEN or GL_LINE_RESET_TOKEN (the first line after
a stipple reset), or GL_POLYGON_TOKEN with the count 3 (the pipeline hands
on triangles) per primitive, then each vertex: window x, y (from the
bottom: the frame's height minus the y-down position), z, 1 / (1/w), the
vertex stage's color output (clamped), and its unit-0 texture coordinate
output, or the current texture coordinate when the vertex stage writes
none (unit 0 not enabled).  The vertex stage's outputs are fixedfunc's own
vertex program's, read back by transform feedback, so lit colors and
generated or transformed texture coordinates are the floats Mesa's
program writes; the clipper LINTERPs them for the vertices it makes.
"""
import numpy as np

from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from .constants import (
    GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE, GL_BITMAP_TOKEN,
    GL_COPY_PIXEL_TOKEN, GL_DRAW_PIXEL_TOKEN, GL_FEEDBACK, GL_LINE_RESET_TOKEN, GL_LINE_TOKEN,
    GL_PASS_THROUGH_TOKEN, GL_POINTS, GL_POINT_TOKEN, GL_POLYGON_TOKEN,
)

_F = np.float32
FB_3D, FB_4D, FB_COLOR, FB_TEXTURE = 1, 2, 4, 8
_MASKS = {GL_2D: 0, GL_3D: FB_3D, GL_3D_COLOR: FB_3D | FB_COLOR,
          GL_3D_COLOR_TEXTURE: FB_3D | FB_COLOR | FB_TEXTURE,
          GL_4D_COLOR_TEXTURE: FB_3D | FB_4D | FB_COLOR | FB_TEXTURE}


class Feedback:
    """ctx->Feedback."""

    def __init__(self):
        self.type = GL_2D
        self.mask = 0
        self.buffer = None
        self.view = None
        self.size = 0
        self.count = 0

    def token(self, value):
        """_mesa_feedback_token."""
        if self.count < self.size and self.view is not None and self.count < self.view.size:
            self.view[self.count] = value
        self.count += 1

    def vertex(self, win, color, texcoord):
        """_mesa_feedback_vertex."""
        token = self.token
        token(win[0])
        token(win[1])
        if self.mask & FB_3D:
            token(win[2])
        if self.mask & FB_4D:
            token(win[3])
        if self.mask & FB_COLOR:
            for v in color:
                token(v)
        if self.mask & FB_TEXTURE:
            for v in texcoord:
                token(v)


def _float32_view(buffer):
    if isinstance(buffer, np.ndarray):
        if buffer.dtype.itemsize == 4 and buffer.flags.c_contiguous and buffer.flags.writeable:
            return buffer.reshape(-1).view(np.float32)
        return None
    import ctypes
    if isinstance(buffer, ctypes.Array):
        return np.ctypeslib.as_array(buffer).reshape(-1).view(np.float32)
    return None


class FeedbackCommands:
    """The State methods (state.py installs them)."""

    def feedback_buffer(self, size, type_, buffer):
        fb = self.feedback
        if self.select.mode == GL_FEEDBACK:
            return self.error(GL_INVALID_OPERATION)
        if size < 0:
            return self.error(GL_INVALID_VALUE)
        if buffer is None and size > 0:
            fb.size = 0
            return self.error(GL_INVALID_VALUE)
        if type_ not in _MASKS:
            return self.error(GL_INVALID_ENUM)
        self.driver.flush()
        fb.mask = _MASKS[type_]
        fb.type = int(type_)
        fb.size = int(size)
        fb.buffer, fb.view = buffer, _float32_view(buffer)
        fb.count = 0

    def pass_through(self, token):
        if self.select.mode == GL_FEEDBACK:
            self.driver.flush()
            self.feedback.token(_F(GL_PASS_THROUGH_TOKEN))
            self.feedback.token(_F(token))


def raster_token(state, token):
    """glBitmap, glDrawPixels, glCopyPixels outside GL_RENDER (drawpix.c):
    in GL_FEEDBACK, the token and the raster position's vertex when it is
    valid; in GL_SELECT nothing."""
    if state.select.mode != GL_FEEDBACK or not state.raster.valid:
        return
    state.driver.flush()
    r = state.raster
    fb = state.feedback
    fb.token(_F(token))
    fb.vertex(tuple(_F(v) for v in r.position), tuple(_F(v) for v in r.color),
              tuple(_F(v) for v in r.texcoords[0]))


def install(state_cls):
    for name, value in vars(FeedbackCommands).items():
        if callable(value) and not name.startswith("__"):
            setattr(state_cls, name, value)


# -- the feedback stage ---------------------------------------------------------------------
class FeedbackStage:
    """What a renderer keeps of the feedback stage across draws
    (renderer.feedback_stage)."""

    def __init__(self):
        self.programs = {}  # program key -> its transform feedback Program
        # The stage's stipple-reset flag (feedback_reset_stipple_counter): set
        # by the unfilled stage only, kept across draws.
        self.reset = False


def _vertex_outputs(r, cls, source, slots, slot_serial):
    """(colors, texcoords or None), (n, 4) float32 each: the vertex stage's
    color and unit-0 texture coordinate outputs for every vertex of
    ``source``, by transform feedback of the program the draw would use."""
    from .program import Program
    from .vertexdata import interleave
    key = r.capture_key(cls, source, slots, slot_serial)
    tex0 = key.texture is not None and key.texture.units[0] is not None
    varyings = ["FFVertex.color", "FFVertex.back_color"] + (["FFVertex.texcoord[0]"]
                                                            if tex0 else [])
    programs = r.feedback_stage.programs
    prog = programs.get(key)
    if prog is None:
        prog = programs[key] = Program(r.mgl, key, r.programs.matrix_slots, varyings)
    columns = getattr(source, "columns", None) or source._columns
    n = len(columns["a_position"])
    layout = [(name, w) for name, w in prog.attributes if name in columns]
    vbo = r.mgl.buffer(interleave(columns, layout, n).tobytes())
    out = r.mgl.buffer(reserve=max(n, 1) * 16 * len(varyings))
    vao = r.make_vao(prog, vbo, layout, None)
    try:
        r.upload_for(prog, key, columns.keys())
        vao.transform(out, mode=GL_POINTS, vertices=n)
        values = np.frombuffer(out.read(), np.float32)[:n * 4 * len(varyings)]
    finally:
        vao.release()
        vbo.release()
        out.release()
    values = values.reshape(n, len(varyings), 4)
    return values[:, 0].copy(), values[:, 1].copy(), (values[:, 2].copy() if tex0 else None)


def feedback_draw(renderer, cls, source, slots, slot_serial):
    """One draw in GL_FEEDBACK: its tokens and values, nothing drawn."""
    from .drawpipe import run_pipeline
    s = renderer.state
    if renderer.user_program is not None:
        raise NotImplementedError("glRenderMode(GL_FEEDBACK) with a GLSL program bound is not "
                                  "emulated: its vertex outputs are not known to fixedfunc")
    fb = s.feedback
    columns = getattr(source, "columns", None) or source._columns
    if not len(columns["a_position"]):
        return  # (a glBegin/glEnd of no vertex, e.g. glEvalMesh1 with i2 < i1: nothing to report)
    colors, back, texcoords = _vertex_outputs(renderer, cls, source, slots, slot_serial)
    if texcoords is None:
        # ffvertex_prog.c: in GL_FEEDBACK the program writes TEX0 anyway,
        # unit 0's coordinates as given (no texture matrix or texgen without
        # a texture): the vertices' own, or the current ones.
        columns = getattr(source, "columns", None) or source._columns
        if "a_texcoord" in columns:
            texcoords = np.asarray(columns["a_texcoord"], np.float32)
        else:
            from .immediate import TEXCOORD
            texcoords = np.broadcast_to(np.asarray(s.asm.current(TEXCOORD), np.float32),
                                        colors.shape)
    attributes = (colors, texcoords, back)
    height = _F(renderer.frame_height)
    stage = renderer.feedback_stage
    reset = stage.reset
    for kind, verts, _ in run_pipeline(renderer, cls, source, slots, attributes):
        if kind == "reset":
            reset = True
            continue
        if kind == "tri":
            fb.token(_F(GL_POLYGON_TOKEN))
            fb.token(_F(3))
        elif kind == "line":
            fb.token(_F(GL_LINE_RESET_TOKEN if reset else GL_LINE_TOKEN))
            reset = False
        else:
            fb.token(_F(GL_POINT_TOKEN))
        for v in verts:
            win = (v.win[0], _F(height - v.win[1]), v.win[2], _F(_F(1) / v.win[3]))
            fb.vertex(win, v.attrs[0], v.attrs[1])
    stage.reset = reset


# -- the gl functions, with PyOpenGL's forms (OpenGL/GL/pointers.py, feedback.py) -----------
__all__ = []


def _export(func):
    __all__.append(func.__name__)
    return func


class Vertex:
    """PyOpenGL's feedback vertex (OpenGL/GL/feedback.py): slices of the
    buffer for ``vertex``, ``color`` and ``texture`` (None where the type
    has none)."""
    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None):
        self.vertex = vertex
        self.color = color
        self.texture = texture


def parse_feedback(buffer, count, type_):
    """PyOpenGL's parseFeedback: the tokens of ``buffer[:count]`` as tuples
    (token, Vertex...), (GL_POLYGON_TOKEN, Vertex, ...) and
    (GL_PASS_THROUGH_TOKEN, value)."""
    from .constants import CONSTANTS as C
    size = {GL_2D: 2, GL_3D: 3, GL_3D_COLOR: 3, GL_3D_COLOR_TEXTURE: 3,
            GL_4D_COLOR_TEXTURE: 4}[type_]
    color = type_ in (GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE)
    texture = type_ in (GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE)

    def get_vertex(i):
        end = i + size
        v, c, t = buffer[i:end], None, None
        if color:
            c, end = buffer[end:end + 4], end + 4
        if texture:
            t, end = buffer[end:end + 4], end + 4
        return Vertex(v, c, t), end
    single = {int(C[n]): C[n] for n in ("GL_BITMAP_TOKEN", "GL_COPY_PIXEL_TOKEN",
                                        "GL_DRAW_PIXEL_TOKEN", "GL_POINT_TOKEN")}
    double = {int(C[n]): C[n] for n in ("GL_LINE_TOKEN", "GL_LINE_RESET_TOKEN")}
    result = []
    i = 0
    while i < count:
        token = int(buffer[i])
        i += 1
        if token in single:
            v, i = get_vertex(i)
            result.append((single[token], v))
        elif token in double:
            v, i = get_vertex(i)
            w, i = get_vertex(i)
            result.append((double[token], v, w))
        elif token == GL_PASS_THROUGH_TOKEN:
            result.append((C["GL_PASS_THROUGH_TOKEN"], buffer[i]))
            i += 1
        elif token == GL_POLYGON_TOKEN:
            item = [C["GL_POLYGON_TOKEN"]]
            n = int(buffer[i])
            i += 1
            for _ in range(n):
                v, i = get_vertex(i)
                item.append(v)
            result.append(tuple(item))
        else:
            raise ValueError(f"Unrecognised token {token!r} in feedback stream")
    return result


@_export
def glFeedbackBuffer(size, type, buffer=None):
    """PyOpenGL's: a new float32 array of ``size`` when ``buffer`` is None;
    the buffer is returned and kept (GL_FEEDBACK_BUFFER_POINTER)."""
    from . import gl as _gl
    if buffer is None:
        buffer = np.zeros((size,), np.float32)
    size = (int(size) + 0x80000000) % 0x100000000 - 0x80000000  # (GLsizei)
    _gl._s.feedback_buffer(size, int(type), buffer)
    return buffer


@_export
def glPassThrough(token):
    from . import gl as _gl
    _gl._s.pass_through(float(token))


SIGNATURES = {"glFeedbackBuffer": "II*", "glPassThrough": "f"}


def _register_queries():
    from . import queries
    queries.register({
        "GL_FEEDBACK_BUFFER_SIZE": ("i", lambda s: (s.feedback.size,)),
        "GL_FEEDBACK_BUFFER_TYPE": ("e", lambda s: (s.feedback.type,)),
    })


_register_queries()
