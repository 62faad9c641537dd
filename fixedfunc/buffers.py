"""Buffer objects (GL 2.1 section 2.9; ARB_vertex_buffer_object,
ARB_pixel_buffer_object), kept as Mesa 22.3's bufferobj.c keeps them.

A buffer's data store is a numpy uint8 array in Python (``Buffer.data``):
the vertex arrays read it at each draw (arrays.Array with a ``buffer``), a
display list reads it when compiled, glMapBuffer hands out its address.
Nothing is uploaded apart from what a draw uploads anyway.

State (``state.buffers``): the names (handed out after the highest one ever
used, as Mesa's hash table does), the objects, and the binding of each
target.  glBindBuffer of a name never generated creates it (a compatibility
profile's rule); a generated name is no buffer (glIsBuffer) until bound.
glDeleteBuffers unbinds a deleted buffer from every target and from every
vertex array (Mesa's unbind of the current VAO's arrays), and unmaps it.

The commands reach it through two State entries, ``buffer_op`` and
``buffer_query``: never compiled into a display list (Mesa executes the
buffer commands at once), GL_INVALID_OPERATION between glBegin and glEnd.
"""
import numpy as np

from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from .constants import (
    GL_ARRAY_BUFFER, GL_ARRAY_BUFFER_BINDING, GL_BUFFER_ACCESS, GL_BUFFER_MAPPED,
    GL_BUFFER_MAP_POINTER, GL_BUFFER_SIZE, GL_BUFFER_USAGE, GL_DYNAMIC_COPY, GL_DYNAMIC_DRAW,
    GL_DYNAMIC_READ, GL_ELEMENT_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER_BINDING,
    GL_PIXEL_PACK_BUFFER, GL_PIXEL_PACK_BUFFER_BINDING, GL_PIXEL_UNPACK_BUFFER,
    GL_PIXEL_UNPACK_BUFFER_BINDING, GL_READ_ONLY, GL_READ_WRITE, GL_STATIC_COPY, GL_STATIC_DRAW,
    GL_STATIC_READ, GL_STREAM_COPY, GL_STREAM_DRAW, GL_STREAM_READ, GL_WRITE_ONLY,
)

TARGETS = (GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_PIXEL_PACK_BUFFER, GL_PIXEL_UNPACK_BUFFER)
BINDINGS = {GL_ARRAY_BUFFER_BINDING: GL_ARRAY_BUFFER,
            GL_ELEMENT_ARRAY_BUFFER_BINDING: GL_ELEMENT_ARRAY_BUFFER,
            GL_PIXEL_PACK_BUFFER_BINDING: GL_PIXEL_PACK_BUFFER,
            GL_PIXEL_UNPACK_BUFFER_BINDING: GL_PIXEL_UNPACK_BUFFER}
USAGES = frozenset((GL_STREAM_DRAW, GL_STREAM_READ, GL_STREAM_COPY,
                    GL_STATIC_DRAW, GL_STATIC_READ, GL_STATIC_COPY,
                    GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY))

_EMPTY = np.zeros(0, np.uint8)


class PixelBufferError(Exception):
    """A pixel call's access past the end of its pack/unpack buffer, or into
    a mapped one: GL_INVALID_OPERATION once the call is otherwise valid."""


class Buffer:
    """One buffer object (Mesa's gl_buffer_object, the parts GL 2.1 has)."""
    __slots__ = ("name", "data", "usage", "access", "mapped", "deleted")

    def __init__(self, name):
        self.name = name
        self.data = _EMPTY
        self.usage = GL_STATIC_DRAW
        self.access = GL_READ_WRITE
        self.mapped = False
        self.deleted = False

    @property
    def address(self):
        """The data store's address (glMapBuffer, GL_BUFFER_MAP_POINTER)."""
        return int(self.data.ctypes.data) if self.mapped else 0


def data_bytes(data, size):
    """``size`` bytes of ``data`` (numpy, bytes-like, ctypes or a sequence, as
    PyOpenGL's ArrayDatatype.asArray takes it), or None for no data.
    An array shorter than ``size`` is a ValueError: Mesa would read past it."""
    if data is None:
        return None
    if isinstance(data, (bytes, bytearray, memoryview)):
        raw = np.frombuffer(data, np.uint8)
    elif isinstance(data, np.ndarray):
        raw = np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    elif hasattr(data, "_type_") or hasattr(data, "_length_"):  # a ctypes array or scalar
        raw = np.frombuffer(bytes(memoryview(data).cast("B")), np.uint8)
    else:
        raw = np.ascontiguousarray(np.asarray(data)).reshape(-1).view(np.uint8)
    if size is None:
        return raw
    if len(raw) < size:
        raise ValueError(f"the data given has {len(raw)} bytes, fewer than the size "
                         f"({size}); nothing was stored")
    return raw[:size]


class BufferObjects:
    """The buffer objects of a context (``state.buffers``)."""

    def __init__(self, state):
        self.state = state
        self.objects = {}        # name -> Buffer, or None for a generated, unbound name
        self.highest = 0
        self.bound = {t: None for t in TARGETS}

    # -- the dispatch (State.buffer_op / buffer_query) ---------------------------
    def op(self, name, *args):
        return getattr(self, name)(*args)

    query = op

    # -- helpers -----------------------------------------------------------------
    def target_buffer(self, target):
        """Mesa's get_buffer: the buffer bound to ``target``; a bad target is
        GL_INVALID_ENUM, none bound GL_INVALID_OPERATION (None either way)."""
        if target not in self.bound:
            self.state.error(GL_INVALID_ENUM)
            return None
        buf = self.bound[target]
        if buf is None:
            self.state.error(GL_INVALID_OPERATION)
        return buf

    def binding(self, target):
        buf = self.bound[target]
        return 0 if buf is None else buf.name

    def lookup(self, name):
        """The buffer named ``name``, created when it is new (glBindBuffer's
        rule, also Mesa's for the names a glPopClientAttrib binds again)."""
        if name == 0:
            return None
        buf = self.objects.get(name)
        if buf is None:
            buf = self.objects[name] = Buffer(name)
            self.highest = max(self.highest, name)
        return buf

    # -- the commands ------------------------------------------------------------
    def gen(self, n):
        if n < 0:
            self.state.error(GL_INVALID_VALUE)
            return []
        first = self.highest + 1
        names = list(range(first, first + n))
        for name in names:
            self.objects[name] = None
        self.highest += n
        return names

    def delete(self, names):
        client = self.state.client
        for name in names:
            buf = self.objects.pop(int(name), None) if int(name) else None
            if buf is None:
                continue
            buf.mapped, buf.deleted = False, True
            for target, bound in self.bound.items():
                if bound is buf:
                    self.bound[target] = None
            client.unbind_buffer(buf)

    def is_buffer(self, name):
        return 1 if self.objects.get(int(name)) is not None else 0

    def bind(self, target, name):
        if target not in self.bound:
            return self.state.error(GL_INVALID_ENUM)
        self.bound[target] = self.lookup(int(name))
        return None

    def buffer_data(self, target, size, data, usage):
        buf = self.target_buffer(target)
        if buf is None:
            return None
        if size < 0:
            return self.state.error(GL_INVALID_VALUE)
        if usage not in USAGES:
            return self.state.error(GL_INVALID_ENUM)
        raw = data_bytes(data, size)
        # (a mapped buffer is unmapped first: Mesa's _mesa_buffer_unmap_all_mappings)
        buf.mapped, buf.access = False, GL_READ_WRITE
        buf.data = np.zeros(size, np.uint8) if raw is None else raw.copy()
        buf.usage = int(usage)
        return None

    def _range(self, target, offset, size):
        """Mesa's buffer_object_subdata_range_good: the buffer, or None."""
        buf = self.target_buffer(target)
        if buf is None:
            return None
        if offset < 0 or size < 0 or offset + size > len(buf.data):
            self.state.error(GL_INVALID_VALUE)
            return None
        if buf.mapped:
            self.state.error(GL_INVALID_OPERATION)
            return None
        return buf

    def buffer_sub_data(self, target, offset, size, data):
        buf = self._range(target, offset, size)
        if buf is not None and size:
            buf.data[offset:offset + size] = data_bytes(data, size)

    def get_buffer_sub_data(self, target, offset, size):
        buf = self._range(target, offset, size)
        return None if buf is None else buf.data[offset:offset + size].copy()

    def map(self, target, access):
        """glMapBuffer: the data store's address (an int, as PyOpenGL returns
        it), or None.  Checked as Mesa's _mesa_MapBuffer: the access first."""
        if access not in (GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE):
            self.state.error(GL_INVALID_ENUM)
            return None
        buf = self.target_buffer(target)
        if buf is None:
            return None
        if buf.mapped or not len(buf.data):  # (Mesa: "buffer size = 0")
            self.state.error(GL_INVALID_OPERATION)
            return None
        buf.mapped, buf.access = True, int(access)
        return buf.address

    def unmap(self, target):
        buf = self.target_buffer(target)
        if buf is None:
            return 0
        if not buf.mapped:
            self.state.error(GL_INVALID_OPERATION)
            return 0
        buf.mapped = False
        return 1

    def parameter(self, target, pname):
        """glGetBufferParameteriv's value, or None (Mesa: the buffer, then the pname)."""
        buf = self.target_buffer(target)
        if buf is None:
            return None
        if pname not in (GL_BUFFER_SIZE, GL_BUFFER_USAGE, GL_BUFFER_ACCESS, GL_BUFFER_MAPPED):
            self.state.error(GL_INVALID_ENUM)
            return None
        return {GL_BUFFER_SIZE: len(buf.data), GL_BUFFER_USAGE: buf.usage,
                GL_BUFFER_ACCESS: buf.access, GL_BUFFER_MAPPED: int(buf.mapped)}[pname]

    def pointer(self, target, pname):
        """glGetBufferPointerv(GL_BUFFER_MAP_POINTER): the address, 0 unmapped."""
        if pname != GL_BUFFER_MAP_POINTER:
            self.state.error(GL_INVALID_ENUM)
            return None
        buf = self.target_buffer(target)
        return None if buf is None else buf.address

    # -- glPushClientAttrib / glPopClientAttrib -----------------------------------
    def snapshot(self, targets):
        return {t: self.bound[t] for t in targets}

    def restore(self, saved):
        """Mesa's pop binds the saved buffers again by name (_mesa_BindBuffer):
        one deleted meanwhile comes back as a new, empty buffer."""
        for target, buf in saved.items():
            self.bound[target] = None if buf is None else self.lookup(buf.name)


def is_offset(pointer):
    """Whether a pointer argument is an offset into a bound buffer, as
    PyOpenGL passes it: None, an int, or a ctypes.c_void_p."""
    import ctypes
    return pointer is None or isinstance(pointer, (int, ctypes.c_void_p)) and \
        not isinstance(pointer, bool)


def offset_of(pointer):
    import ctypes
    if isinstance(pointer, ctypes.c_void_p):
        return pointer.value or 0
    return int(pointer or 0)
