"""Selection (GL 2.1 section 5.2): glRenderMode, glSelectBuffer and the
name stack, as Mesa 22.3 (gallium) implements them.

State (``state.select``, a :class:`Selection`) and its commands follow
src/mesa/main/feedback.c: a hit record (the name-stack depth, the hit's
min and max window z as ``(GLuint)(4294967296.0f * z)``, the names) is
written when the name stack changes (glInitNames, glLoadName,
glPushName, glPopName) or the mode leaves GL_SELECT, and only if a
primitive hit since the last record; values past the buffer's size are
counted, not written, and glRenderMode then returns -1.  glLoadName,
glPushName and glPopName do nothing outside GL_SELECT; glInitNames,
glLoadName, glPushName, glPopName compile into display lists; glRenderMode
and glSelectBuffer run at once.

Drawing in GL_SELECT (the renderer hands each draw to :func:`select_draw`
instead of drawing) is st_cb_feedback.c's select stage at the end of the
draw module's pipeline: the clip stage (draw_pipe_clip.c, the volume's six
planes and the user planes), the cull stage (draw_pipe_cull.c), the
unfilled stage (draw_pipe_unfilled.c: the edges or corners it keeps), then
every vertex of every point, line and triangle that reaches the end
updates the hit (_mesa_update_hitflag) with its window z.  The clip-space
positions are vertexdata.clip_coordinates's (the vertex stage's u_mvp product,
bit for bit); window z is the post-vertex-shader stage's
``fma(z * (1/w), scale, translate)`` for shaded vertices and the clipper's
``z * (1/w) * scale + translate`` for the vertices it makes.
"""
import numpy as np

from .errors import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE,
                     GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW)
from .constants import GL_FEEDBACK, GL_RENDER, GL_SELECT

MAX_NAME_STACK_DEPTH = 64
_F = np.float32
_ZSCALE = _F(4294967295.0)  # ((GLfloat) ~0u: 2^32)


def _z_to_uint(z):
    """write_hit_record's (GLuint) ((GLfloat) zscale * z): the product in
    GLfloat, truncated through a 64-bit conversion (x86-64's cvttss2si),
    its low 32 bits kept (so z = 1.0 gives 0)."""
    v = float(_F(_ZSCALE * _F(z)))
    if not abs(v) < 9.223372036854775808e18:
        return 0
    return int(v) & 0xFFFFFFFF


class Selection:
    """ctx->Select and ctx->RenderMode."""

    def __init__(self):
        self.mode = GL_RENDER
        self.buffer = None      # what glSelectBuffer was given (GL_SELECTION_BUFFER_POINTER)
        self.view = None        # a uint32 view of it that values are written through
        self.size = 0
        self.count = 0
        self.hits = 0
        self.names = []
        self.hit_flag = False
        self.min_z = 1.0
        self.max_z = 0.0

    def update_hit(self, zmin, zmax):
        """_mesa_update_hitflag for z values whose extremes are zmin, zmax."""
        self.hit_flag = True
        if zmin < self.min_z:
            self.min_z = zmin
        if zmax > self.max_z:
            self.max_z = zmax

    def _write(self, value):
        if self.count < self.size and self.view is not None and self.count < self.view.size:
            self.view[self.count] = value
        self.count += 1

    def write_hit_record(self):
        zmin, zmax = _z_to_uint(self.min_z), _z_to_uint(self.max_z)
        self._write(len(self.names))
        self._write(zmin)
        self._write(zmax)
        for name in self.names:
            self._write(name)
        self.hits += 1
        self.hit_flag = False
        self.min_z = 1.0
        self.max_z = -1.0


def _uint32_view(buffer):
    """A writable uint32 view of what PyOpenGL would hand Mesa (None when it
    would hand a temporary copy: a list, a tuple)."""
    if isinstance(buffer, np.ndarray):
        if buffer.dtype.itemsize == 4 and buffer.flags.c_contiguous and buffer.flags.writeable:
            return buffer.reshape(-1).view(np.uint32)
        return None
    try:
        import ctypes
        if isinstance(buffer, ctypes.Array):
            return np.ctypeslib.as_array(buffer).reshape(-1).view(np.uint32)
    except (TypeError, ValueError):
        return None
    return None


class SelectCommands:
    """The State methods (state.py installs them)."""

    def render_mode(self, mode):
        """glRenderMode: the hits (or -1) of the mode being left."""
        sel = self.select
        self.driver.flush()
        old = sel.mode
        if old == GL_SELECT:
            if sel.hit_flag:
                sel.write_hit_record()
            result = -1 if sel.count > sel.size else sel.hits
            sel.count = sel.hits = 0
            sel.names = []
        elif old == GL_FEEDBACK:
            fb = self.feedback
            result = -1 if fb.count > fb.size else fb.count
            fb.count = 0
        else:
            result = 0
        if mode == GL_SELECT:
            if sel.size == 0:
                self.error(GL_INVALID_OPERATION)  # (no glSelectBuffer yet: the mode is set anyway)
        elif mode == GL_FEEDBACK:
            if self.feedback.size == 0:
                self.error(GL_INVALID_OPERATION)  # (likewise)
        elif mode != GL_RENDER:
            self.error(GL_INVALID_ENUM)
            return 0
        sel.mode = int(mode)
        self.driver.render_mode(sel.mode)
        return result

    def select_buffer(self, size, buffer):
        sel = self.select
        if size < 0:
            return self.error(GL_INVALID_VALUE)
        if sel.mode == GL_SELECT:
            return self.error(GL_INVALID_OPERATION)
        self.driver.flush()
        sel.buffer, sel.view, sel.size = buffer, _uint32_view(buffer), int(size)
        sel.count = 0
        sel.hit_flag = False
        sel.min_z, sel.max_z = 1.0, 0.0

    def init_names(self):
        sel = self.select
        self.driver.flush()
        if sel.mode == GL_SELECT and sel.hit_flag:
            sel.write_hit_record()
        sel.names = []
        sel.hit_flag = False
        sel.min_z, sel.max_z = 1.0, 0.0

    def load_name(self, name):
        sel = self.select
        if sel.mode != GL_SELECT:
            return
        if not sel.names:
            return self.error(GL_INVALID_OPERATION)
        self.driver.flush()
        if sel.hit_flag:
            sel.write_hit_record()
        sel.names[-1] = int(name) & 0xFFFFFFFF

    def push_name(self, name):
        sel = self.select
        if sel.mode != GL_SELECT:
            return
        self.driver.flush()
        if sel.hit_flag:
            sel.write_hit_record()
        if len(sel.names) >= MAX_NAME_STACK_DEPTH:
            return self.error(GL_STACK_OVERFLOW)
        sel.names.append(int(name) & 0xFFFFFFFF)

    def pop_name(self):
        sel = self.select
        if sel.mode != GL_SELECT:
            return
        self.driver.flush()
        if sel.hit_flag:
            sel.write_hit_record()
        if not sel.names:
            return self.error(GL_STACK_UNDERFLOW)
        sel.names.pop()


def install(state_cls):
    for name, value in vars(SelectCommands).items():
        if callable(value) and not name.startswith("__"):
            setattr(state_cls, name, value)


# -- the select stage -----------------------------------------------------------------
def select_draw(renderer, cls, source, slots, slot_serial):
    """One draw in GL_SELECT: the hit it makes (st_cb_feedback.c select_*:
    every vertex of what reaches the stage), nothing drawn."""
    from .drawpipe import run_pipeline
    zmin, zmax = None, None
    fast = []
    for _, verts, _ in run_pipeline(renderer, cls, source, slots, fast_z=fast):
        for v in verts:
            z = v.win[2]
            if zmin is None:
                zmin = zmax = z
            else:
                zmin, zmax = min(zmin, z), max(zmax, z)
    fast = [z for z in fast if len(z)]
    if fast:
        z = np.concatenate(fast)
        lo, hi = z.min(), z.max()
        zmin, zmax = (lo, hi) if zmin is None else (min(zmin, lo), max(zmax, hi))
    if zmin is not None:
        renderer.state.select.update_hit(float(zmin), float(zmax))


# -- the gl functions, with PyOpenGL's forms (OpenGL/GL/pointers.py, selection.py) ------
__all__ = []


def _export(func):
    __all__.append(func.__name__)
    return func


def _uint_to_long(value):
    if value < 0:
        value = (value & 0x7fffffff) + 0x80000000
    return value


class GLSelectRecord:
    """PyOpenGL's hit record (OpenGL/GL/selection.py): ``near`` and ``far``
    as the buffer's values / (2**32 - 1) (numpy float64 for PyOpenGL's own
    uint32 buffer), ``names`` the buffer's values; also a 3-sequence."""
    DISTANCE_DIVISOR = float((2 ** 32) - 1)
    __slots__ = ("near", "far", "names")

    @classmethod
    def fromArray(cls, array, total):
        result = []
        index = 0
        length = len(array)
        for _ in range(total):
            if index + 2 >= length:
                break
            count = array[index]
            result.append(cls(array[index + 1], array[index + 2],
                              [_uint_to_long(v) for v in array[index + 3:index + 3 + count]]))
            index += 3 + count
        return result

    def __init__(self, near, far, names):
        self.near = self.convertDistance(near)
        self.far = self.convertDistance(far)
        self.names = names

    def convertDistance(self, value):
        return _uint_to_long(value) / self.DISTANCE_DIVISOR

    def __getitem__(self, key):
        if isinstance(key, int):
            return (self.near, self.far, self.names)[key]
        if key in self.__slots__:
            return getattr(self, key)
        return None

    def __len__(self):
        return 3


@_export
def glRenderMode(mode):
    """PyOpenGL's glRenderMode: the count leaving GL_RENDER; leaving
    GL_SELECT, the list of :class:`GLSelectRecord` read from the buffer
    glSelectBuffer was given; leaving GL_FEEDBACK, feedback.parse_feedback's
    list; or GLError(GL_STACK_OVERFLOW) when the buffer overflowed
    (glRenderMode returned -1)."""
    from . import gl as _gl
    state = _gl._ctx.state
    current = state.select.mode
    result = _gl._s.render_mode(int(mode))
    if current == GL_RENDER:
        return result
    if _gl._pending:
        _gl._check(glRenderMode, (mode,), result)
    result = int(result)
    what = "glSelectBuffer" if current == GL_SELECT else "glFeedbackBuffer"
    if result < 0:
        from .errors import GLError
        raise GLError(GL_STACK_OVERFLOW, description=b"stack overflow",
                      result=f"{what} too small to hold selection results")
    if current == GL_FEEDBACK:
        from .feedback import parse_feedback
        return parse_feedback(state.feedback.buffer, result, state.feedback.type)
    return GLSelectRecord.fromArray(state.select.buffer, result)


@_export
def glSelectBuffer(size, buffer=None):
    """PyOpenGL's: a new uint32 array of ``size`` when ``buffer`` is None;
    the buffer is returned and kept (GL_SELECTION_BUFFER_POINTER)."""
    from . import gl as _gl
    if buffer is None:
        buffer = np.zeros((size,), np.uint32)
    size = (int(size) + 0x80000000) % 0x100000000 - 0x80000000  # (GLsizei, as Mesa reads it)
    _gl._s.select_buffer(size, buffer)
    return buffer


@_export
def glInitNames():
    from . import gl as _gl
    _gl._s.init_names()


@_export
def glLoadName(name):
    from . import gl as _gl
    _gl._s.load_name(name)


@_export
def glPushName(name):
    from . import gl as _gl
    _gl._s.push_name(name)


@_export
def glPopName():
    from . import gl as _gl
    _gl._s.pop_name()


SIGNATURES = {"glRenderMode": "I", "glSelectBuffer": "I*", "glInitNames": "",
              "glLoadName": "I", "glPushName": "I", "glPopName": ""}


# -- glGet --------------------------------------------------------------------------------
def _register_queries():
    from . import queries
    queries.register({
        "GL_RENDER_MODE": ("e", lambda s: (s.select.mode,)),
        "GL_NAME_STACK_DEPTH": ("i", lambda s: (len(s.select.names),)),
        "GL_SELECTION_BUFFER_SIZE": ("i", lambda s: (s.select.size,)),
    })


_register_queries()
