"""Client vertex arrays (GL 2.1 section 2.8): pointers, enables, fetching.

The arrays live in client memory, as in GL: a pointer call keeps a reference
to the caller's numpy array (converted to the declared type only when it is
not that type already, as PyOpenGL does), and a draw reads it then.  With a
buffer bound to GL_ARRAY_BUFFER the pointer is a byte offset into it
(None, an int or a ctypes.c_void_p, as PyOpenGL passes one) and the array
keeps the buffer: a draw reads the buffer's data store as it is then
(buffers.py).  Every
read is bounds-checked: an index past the end of an array raises IndexError
instead of reading past it.
"""
import ctypes

import numpy as np

from .buffers import is_offset, offset_of
from .capabilities import MAX_CLIENT_ATTRIB_STACK_DEPTH
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW
from .vertexdata import TEXCOORD_COLUMNS
from .constants import (
    GL_ARRAY_BUFFER, GL_BGRA, GL_BYTE, GL_C3F_V3F, GL_C4F_N3F_V3F, GL_C4UB_V2F, GL_C4UB_V3F,
    GL_CLIENT_PIXEL_STORE_BIT, GL_CLIENT_VERTEX_ARRAY_BIT, GL_COLOR_ARRAY, GL_COLOR_ARRAY_POINTER,
    GL_DOUBLE, GL_EDGE_FLAG_ARRAY, GL_EDGE_FLAG_ARRAY_POINTER, GL_ELEMENT_ARRAY_BUFFER, GL_FLOAT,
    GL_FOG_COORD_ARRAY, GL_FOG_COORD_ARRAY_POINTER, GL_INDEX_ARRAY, GL_INDEX_ARRAY_POINTER, GL_INT,
    GL_N3F_V3F, GL_NORMAL_ARRAY, GL_NORMAL_ARRAY_POINTER, GL_PIXEL_PACK_BUFFER,
    GL_PIXEL_UNPACK_BUFFER, GL_SECONDARY_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY_POINTER, GL_SHORT,
    GL_T2F_C3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T2F_C4UB_V3F, GL_T2F_N3F_V3F, GL_T2F_V3F,
    GL_T4F_C4F_N3F_V4F, GL_T4F_V4F, GL_TEXTURE0, GL_TEXTURE_COORD_ARRAY,
    GL_TEXTURE_COORD_ARRAY_POINTER, GL_UNSIGNED_BYTE, GL_UNSIGNED_INT, GL_UNSIGNED_SHORT, GL_V2F,
    GL_V3F, GL_VERTEX_ARRAY, GL_VERTEX_ARRAY_POINTER,
)

DTYPES = {GL_BYTE: np.int8, GL_UNSIGNED_BYTE: np.uint8, GL_SHORT: np.int16,
          GL_UNSIGNED_SHORT: np.uint16, GL_INT: np.int32, GL_UNSIGNED_INT: np.uint32,
          GL_FLOAT: np.float32, GL_DOUBLE: np.float64}
# Normalized integer colors and normals map c to [0, 1] / [-1, 1], and Mesa
# converts them two ways, depending on the path a value takes (measured
# against Mesa 22.3):
#
# * read on the CPU -- glArrayElement, and arrays read into a display list
#   (vbo_save replays them element by element) -- with main/macros.h's
#   conversions, GL 2.1 table 2.9: c / (2^b - 1) unsigned, (2c + 1) /
#   (2^b - 1) signed, as glColor3b and glNormal3s themselves;
# * fetched by the GPU -- glDrawArrays, glDrawElements -- through gallium's
#   UNORM/SNORM vertex formats: signed ones as max(c / (2^(b-1) - 1), -1),
#   GL 4.2's rule, not GL 2.1's.
UNSIGNED_MAX = {GL_UNSIGNED_BYTE: 255.0, GL_UNSIGNED_SHORT: 65535.0,
                GL_UNSIGNED_INT: 4294967295.0}
SIGNED_MAX = {GL_BYTE: 127.0, GL_SHORT: 32767.0, GL_INT: 2147483647.0}

# glGetPointerv's array pnames (GL_*_ARRAY_POINTER) -> the array.
POINTER_PNAMES = {GL_VERTEX_ARRAY_POINTER: GL_VERTEX_ARRAY,
                  GL_NORMAL_ARRAY_POINTER: GL_NORMAL_ARRAY,
                  GL_COLOR_ARRAY_POINTER: GL_COLOR_ARRAY, GL_INDEX_ARRAY_POINTER: GL_INDEX_ARRAY,
                  GL_TEXTURE_COORD_ARRAY_POINTER: GL_TEXTURE_COORD_ARRAY,
                  GL_EDGE_FLAG_ARRAY_POINTER: GL_EDGE_FLAG_ARRAY,
                  GL_FOG_COORD_ARRAY_POINTER: GL_FOG_COORD_ARRAY,
                  GL_SECONDARY_COLOR_ARRAY_POINTER: GL_SECONDARY_COLOR_ARRAY}
CLIENT_CAPS = (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_INDEX_ARRAY,
               GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY, GL_FOG_COORD_ARRAY,
               GL_SECONDARY_COLOR_ARRAY)

# array -> (allowed sizes, allowed types, default size for "size" queries)
SPECS = {
    GL_VERTEX_ARRAY: ((2, 3, 4), (GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE), 4),
    GL_NORMAL_ARRAY: ((3,), (GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE), 3),
    GL_COLOR_ARRAY: ((3, 4), tuple(DTYPES), 4),
    GL_TEXTURE_COORD_ARRAY: ((1, 2, 3, 4), (GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE), 4),
    GL_FOG_COORD_ARRAY: ((1,), (GL_FLOAT, GL_DOUBLE), 1),  # (glFogCoordPointer: fog.py)
    GL_SECONDARY_COLOR_ARRAY: ((3, 4), tuple(DTYPES), 3),  # (glSecondaryColorPointer: colorsum.py)
    # glIndexPointer's types (Mesa's _mesa_IndexPointer); glEdgeFlagPointer's
    # GLboolean.  Neither is a shader input: the index array sets the current
    # index (glArrayElement), the edge flag array the flags of unfilled outlines.
    GL_INDEX_ARRAY: ((1,), (GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE), 1),
    GL_EDGE_FLAG_ARRAY: ((1,), (GL_UNSIGNED_BYTE,), 1),
}
# What a missing component reads as (GL 2.1 section 2.8).
FILL = {GL_VERTEX_ARRAY: (0.0, 0.0, 0.0, 1.0), GL_NORMAL_ARRAY: (0.0, 0.0, 0.0, 0.0),
        GL_COLOR_ARRAY: (0.0, 0.0, 0.0, 1.0), GL_TEXTURE_COORD_ARRAY: (0.0, 0.0, 0.0, 1.0),
        GL_FOG_COORD_ARRAY: (0.0,), GL_SECONDARY_COLOR_ARRAY: (0.0, 0.0, 0.0, 1.0)}
COLUMN = {GL_VERTEX_ARRAY: "a_position", GL_NORMAL_ARRAY: "a_normal",
          GL_COLOR_ARRAY: "a_color", GL_TEXTURE_COORD_ARRAY: "a_texcoord",
          GL_FOG_COORD_ARRAY: "a_fogcoord", GL_SECONDARY_COLOR_ARRAY: "a_secondary"}


# Generic attribute arrays (glVertexAttribPointer, GL 2.1 section 2.8):
# the types PyOpenGL has client arrays for (others are its KeyError before
# the call), and GL_BGRA as a size (ARB_vertex_array_bgra: normalized
# unsigned bytes in B, G, R, A order).
MAX_VERTEX_ATTRIBS = 16

# Texture coordinate arrays, one per texture unit (GL 1.3): glTexCoordPointer
# and GL_TEXTURE_COORD_ARRAY act on the client active unit's
# (glClientActiveTexture), and a draw reads every enabled one.
MAX_TEXTURE_COORDS = 8  # Mesa's GL_MAX_TEXTURE_COORDS
MAX_VERTEX_ATTRIB_STRIDE = 2048  # Mesa's, checked since GL 4.4 (its 4.5 compatibility profile)


class Array:
    __slots__ = ("size", "type", "stride", "data", "normalized", "bgra", "buffer", "offset")

    def __init__(self, size, type_):
        self.size, self.type, self.stride = size, type_, 0
        self.data = None  # the caller's array, as bytes-compatible numpy
        self.normalized = False
        self.bgra = False  # a generic array of size GL_BGRA
        self.buffer = None  # the buffers.Buffer it reads, from byte ``offset``
        self.offset = 0

    def copy(self):
        other = Array(self.size, self.type)
        other.stride, other.data, other.normalized = self.stride, self.data, self.normalized
        other.bgra, other.buffer, other.offset = self.bgra, self.buffer, self.offset
        return other

    def store(self):
        """The bytes the array reads: the caller's array, or its buffer's data
        store from the offset on (as it is now); None without data."""
        if self.buffer is not None:
            return self.buffer.data[self.offset:]
        return self.data

    @property
    def element_bytes(self):
        return self.size * np.dtype(DTYPES[self.type]).itemsize

    def count(self):
        """How many elements the array holds."""
        data = self.store()
        if data is None:
            return 0
        nbytes = data.nbytes
        step = self.stride or self.element_bytes
        return 0 if nbytes < self.element_bytes else (nbytes - self.element_bytes) // step + 1

    def fetch(self, indices, what, snorm=True):
        """Elements ``indices`` as float32 (n, size), bounds-checked.

        ``snorm``: normalized values as the GPU fetches them (draws); False:
        as Mesa converts them on the CPU (glArrayElement, display lists)."""
        data = self.store()
        if data is None:
            raise ValueError(f"{what} is enabled but has no data: call its pointer function")
        n = self.count()
        if len(indices) and (int(indices.max()) >= n or int(indices.min()) < 0):
            if int(indices.min()) < 0:
                raise IndexError(f"vertex {int(indices.min())} is before the start of the "
                                 f"{what}; nothing was drawn")
            raise IndexError(f"vertex {int(indices.max())} is past the end of the {what} "
                             f"({n} elements); nothing was drawn")
        raw = np.frombuffer(data, np.uint8) if not isinstance(data, np.ndarray) \
            else data.reshape(-1).view(np.uint8)
        step = self.stride or self.element_bytes
        rows = np.lib.stride_tricks.as_strided(raw, shape=(n, self.element_bytes),
                                               strides=(step, 1), writeable=False)
        picked = np.ascontiguousarray(rows[indices]).view(DTYPES[self.type])
        raw = picked.reshape(len(indices), self.size)
        if self.bgra:
            raw = raw[:, [2, 1, 0, 3]]
        if self.normalized and not snorm and self.type in _CPU_CONVERSIONS:
            return _CPU_CONVERSIONS[self.type](raw)
        if self.normalized and self.type == GL_UNSIGNED_INT:
            return _unorm32_fetch(raw)
        values = raw.astype(np.float32)
        if self.normalized and self.type in UNSIGNED_MAX:
            # llvmpipe multiplies by the float reciprocal (lp_build_unsigned_norm_to_float),
            # which is an ulp off c / 255 for c = 3, 6, 7, 12...: seen in a
            # generic array's interpolated color (test_glsl's ubyte_norm).
            values *= np.float32(1.0 / UNSIGNED_MAX[self.type])
        elif self.normalized and self.type in SIGNED_MAX:
            values = np.maximum(values / np.float32(SIGNED_MAX[self.type]), np.float32(-1.0))
        return values


def _unorm32_fetch(raw):
    """A normalized GL_UNSIGNED_INT as llvmpipe's vertex fetch reads it
    (lp_build_unsigned_norm_to_float: wider than a float's mantissa, so cut
    to its top 23 bits, then scaled by 2^23 / (2^23 - 1) in float).  Checked
    against glDrawArrays on Mesa 22.3; u / (2^32 - 1) is 1/255 off in places."""
    top = (raw >> np.uint32(9)).astype(np.float32) * np.float32(1.0 / 8388608.0)
    return top * np.float32(8388608.0 / 8388607.0)


# Mesa's CPU conversions of normalized integers (main/macros.h), operation
# for operation: GLfloat arithmetic where the macro's operands are floats,
# double where one is a double constant.  Checked bit for bit against
# glArrayElement + glGetFloatv(GL_CURRENT_COLOR) on Mesa 22.3.
_F1 = np.float32(1.0)
_F2 = np.float32(2.0)
_CPU_CONVERSIONS = {
    # UBYTE_TO_FLOAT: a table of (float) u / 255.0F
    GL_UNSIGNED_BYTE: lambda c: c.astype(np.float32) / np.float32(255.0),
    # BYTE_TO_FLOAT: (2.0F * b + 1.0F) * (1.0F / 255.0F)
    GL_BYTE: lambda c: (_F2 * c.astype(np.float32) + _F1) * (_F1 / np.float32(255.0)),
    # USHORT_TO_FLOAT: (GLfloat) s * (1.0F / 65535.0F)
    GL_UNSIGNED_SHORT: lambda c: c.astype(np.float32) * (_F1 / np.float32(65535.0)),
    # SHORT_TO_FLOAT: (2.0F * s + 1.0F) * (1.0F / 65535.0F)
    GL_SHORT: lambda c: (_F2 * c.astype(np.float32) + _F1) * (_F1 / np.float32(65535.0)),
    # UINT_TO_FLOAT: (GLfloat) (u * (1.0F / 4294967295.0)), the product in double
    GL_UNSIGNED_INT: lambda c: (c.astype(np.float64) * (1.0 / 4294967295.0)).astype(np.float32),
    # INT_TO_FLOAT: (GLfloat) ((2.0F * i + 1.0F) * (1.0F / 4294967295.0)): the
    # sum in float (i rounded to float first), the product in double
    GL_INT: lambda c: ((_F2 * c.astype(np.float32) + _F1).astype(np.float64)
                       * (1.0 / 4294967295.0)).astype(np.float32),
}


def as_client_array(pointer, type_):
    """The caller's data as a numpy array of ``type_`` (no copy when it is one).

    bytes-like objects are taken as raw memory, as C would.
    """
    if isinstance(pointer, (bytes, bytearray, memoryview)):
        return np.frombuffer(pointer, np.uint8)
    if pointer is None or isinstance(pointer, int):
        raise TypeError("an offset needs a buffer bound to GL_ARRAY_BUFFER (glBindBuffer); "
                        "without one pass the vertex data itself (a numpy array or a sequence)")
    return np.ascontiguousarray(pointer, dtype=DTYPES[type_])


class ClientArrays:
    """The client array state of one context."""

    def __init__(self, state):
        self.state = state
        self.arrays = {a: Array(spec[2], GL_FLOAT) for a, spec in SPECS.items()}
        self.arrays[GL_COLOR_ARRAY].normalized = True
        self.arrays[GL_NORMAL_ARRAY].normalized = True
        self.arrays[GL_SECONDARY_COLOR_ARRAY].normalized = True
        self.arrays[GL_EDGE_FLAG_ARRAY].type = GL_UNSIGNED_BYTE
        self.enabled = {cap: False for cap in CLIENT_CAPS}
        # Each texture unit's coordinate array and enable.  The entries of
        # ``arrays`` and ``enabled`` for GL_TEXTURE_COORD_ARRAY are the client
        # active unit's (the same Array object, and its enable), kept so by
        # _select_unit and enable.
        self.texcoords = [Array(4, GL_FLOAT) for _ in range(MAX_TEXTURE_COORDS)]
        self.texcoords_on = [False] * MAX_TEXTURE_COORDS
        self.active_texture = 0  # glClientActiveTexture's unit
        self._select_unit()
        self.generic = [Array(4, GL_FLOAT) for _ in range(MAX_VERTEX_ATTRIBS)]
        self.generic_on = ()  # the enabled generic arrays' indices, in order
        self.stack = []

    def set_pointer(self, array, size, type_, stride, pointer):
        """Checked as Mesa's validate_array / validate_array_format: the
        stride (negative, or over GL_MAX_VERTEX_ATTRIB_STRIDE: Mesa's 4.5
        compatibility profile checks it for these pointers too), the type,
        then GL_BGRA (colors only, ARB_vertex_array_bgra: normalized unsigned
        bytes, else GL_INVALID_OPERATION) or the size."""
        sizes, types, _ = SPECS[array]
        if stride < 0 or stride > MAX_VERTEX_ATTRIB_STRIDE:
            return self.state.error(GL_INVALID_VALUE)
        if type_ not in types:
            return self.state.error(GL_INVALID_ENUM)
        bgra = size == GL_BGRA and array in (GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY)
        if bgra and type_ != GL_UNSIGNED_BYTE:
            return self.state.error(GL_INVALID_OPERATION)
        if not bgra and size not in sizes:
            return self.state.error(GL_INVALID_VALUE)
        data, buf, offset = self.source(pointer, type_)
        a = self.arrays[array]
        a.size, a.type, a.stride, a.data = 4 if bgra else int(size), int(type_), int(stride), data
        a.bgra = bgra
        a.buffer, a.offset = buf, offset
        if buf is not None:  # PyOpenGL's return for an offset
            return None if pointer is None else ctypes.c_void_p(offset or None)
        return data  # PyOpenGL's pointer functions return the array they keep

    def size_of(self, array):
        """The GL_*_ARRAY_SIZE query: GL_BGRA for a BGRA array."""
        a = self.arrays[array]
        return GL_BGRA if a.bgra else a.size

    def source(self, pointer, type_):
        """(client data, buffer, offset) of a pointer argument: an offset into
        the GL_ARRAY_BUFFER binding when one is bound and the pointer is one."""
        buf = self.state.buffers.bound[GL_ARRAY_BUFFER]
        if buf is not None and is_offset(pointer):
            return None, buf, offset_of(pointer)
        return as_client_array(pointer, type_), None, 0

    def all_arrays(self):
        return list(self.arrays.values()) + self.texcoords + self.generic

    def unbind_buffer(self, buf):
        """A deleted buffer leaves the arrays that read it (Mesa's unbind)."""
        for a in self.all_arrays():
            if a.buffer is buf:
                a.buffer, a.data = None, None

    def set_generic_pointer(self, index, size, type_, normalized, stride, pointer):
        """glVertexAttribPointer, checked as Mesa's _mesa_VertexAttribPointer
        (index, then stride, then type, size and the BGRA rules)."""
        if not 0 <= index < MAX_VERTEX_ATTRIBS:
            return self.state.error(GL_INVALID_VALUE)
        if stride < 0 or stride > MAX_VERTEX_ATTRIB_STRIDE:
            return self.state.error(GL_INVALID_VALUE)
        if type_ not in DTYPES:
            return self.state.error(GL_INVALID_ENUM)
        bgra = size == GL_BGRA
        if bgra and (type_ != GL_UNSIGNED_BYTE or not normalized):
            return self.state.error(GL_INVALID_OPERATION)
        if not bgra and not 1 <= size <= 4:
            return self.state.error(GL_INVALID_VALUE)
        data, buf, offset = self.source(pointer, type_)
        a = self.generic[index]
        a.size, a.type, a.stride, a.data = 4 if bgra else int(size), int(type_), int(stride), data
        a.buffer, a.offset = buf, offset
        a.normalized, a.bgra = bool(normalized), bgra
        return None

    def enable_generic(self, index, on):
        if not 0 <= index < MAX_VERTEX_ATTRIBS:
            return self.state.error(GL_INVALID_VALUE)
        on_now = set(self.generic_on)
        (on_now.add if on else on_now.discard)(index)
        self.generic_on = tuple(sorted(on_now))

    @property
    def has_vertices(self):
        """Whether a draw has positions: the vertex array or generic array 0."""
        return self.enabled[GL_VERTEX_ARRAY] or (self.generic_on[:1] == (0,))

    def enable(self, cap, on):
        if cap not in self.enabled:
            return self.state.error(GL_INVALID_ENUM)
        self.enabled[cap] = bool(on)
        if cap == GL_TEXTURE_COORD_ARRAY:
            self.texcoords_on[self.active_texture] = bool(on)

    def set_active_texture(self, texture):
        """glClientActiveTexture, as Mesa's: GL_INVALID_ENUM outside
        GL_TEXTURE0..7 (the unit is compared first: the same unit is no error)."""
        unit = int(texture) - GL_TEXTURE0
        if unit == self.active_texture:
            return None
        if not 0 <= unit < MAX_TEXTURE_COORDS:
            return self.state.error(GL_INVALID_ENUM)
        self.active_texture = unit
        self._select_unit()
        return None

    def _select_unit(self):
        """Point GL_TEXTURE_COORD_ARRAY's entries at the client active unit's."""
        unit = self.active_texture
        self.arrays[GL_TEXTURE_COORD_ARRAY] = self.texcoords[unit]
        self.enabled[GL_TEXTURE_COORD_ARRAY] = self.texcoords_on[unit]

    def columns(self, indices, snorm=True):
        """Columns for the vertices ``indices`` of the enabled arrays.

        Attributes whose array is off are left out: they take the current
        value, as GL says.  ``snorm``: convert signed normalized values as a
        draw's GPU fetch does; False as glArrayElement and display lists do
        (see UNSIGNED_MAX).
        """
        indices = np.asarray(indices, np.int64)
        out = {}
        for cap, name in COLUMN.items():
            if not self.enabled[cap] or cap == GL_TEXTURE_COORD_ARRAY:
                continue
            a = self.arrays[cap]
            values = a.fetch(indices, _ARRAY_NAMES[cap], snorm)
            width = 3 if cap == GL_NORMAL_ARRAY else 1 if cap == GL_FOG_COORD_ARRAY else 4
            if values.shape[1] < width:
                fill = np.tile(np.array(FILL[cap][values.shape[1]:width], np.float32),
                               (len(values), 1))
                values = np.hstack([values, fill])
            out[name] = values
        for unit, on in enumerate(self.texcoords_on):
            if on:
                values = self.texcoords[unit].fetch(
                    indices, "texture coordinate array" + (f" {unit}" if unit else ""), snorm)
                if values.shape[1] < 4:
                    fill = np.tile(np.array((0.0, 0.0, 0.0, 1.0)[values.shape[1]:], np.float32),
                                   (len(values), 1))
                    values = np.hstack([values, fill])
                out[TEXCOORD_COLUMNS[unit]] = values
        for index in self.generic_on:
            # Generic array 0 is the vertex (it takes precedence over the vertex
            # array in a compatibility profile: Mesa's ATTRIBUTE_MAP_MODE_GENERIC0).
            name = "a_position" if index == 0 else f"a_generic{index}"
            values = self.generic[index].fetch(indices, f"generic attribute array {index}", snorm)
            if values.shape[1] < 4:
                fill = np.tile(np.array((0.0, 0.0, 0.0, 1.0)[values.shape[1]:], np.float32),
                               (len(values), 1))
                values = np.hstack([values, fill])
            out[name] = values
        return out

    def edge_flags(self, indices):
        """The edge flag array's flags (float32 0/1) for ``indices``; None when off."""
        if not self.enabled[GL_EDGE_FLAG_ARRAY]:
            return None
        flags = self.arrays[GL_EDGE_FLAG_ARRAY].fetch(np.asarray(indices, np.int64),
                                                      "edge flag array")
        return (flags[:, 0] != 0).astype(np.float32)

    def element(self, i):
        """glArrayElement's values: {column: tuple} for the enabled arrays;
        "a_edgeflag" and "index" for the edge flag and color index arrays."""
        values = {name: tuple(float(v) for v in values[0])
                  for name, values in self.columns(np.array([i]), snorm=False).items()}
        flags = self.edge_flags(np.array([i]))
        if flags is not None:
            values["a_edgeflag"] = (float(flags[0]),)
        if self.enabled[GL_INDEX_ARRAY]:
            values["index"] = float(self.arrays[GL_INDEX_ARRAY].fetch(
                np.array([i]), "color index array")[0, 0])
        return values

    def pointer_address(self, array):
        """GL_*_ARRAY_POINTER: the byte offset into the array's buffer, or the
        address of the client data it keeps (0 for none).  A deleted
        buffer's arrays keep their offset, as Mesa's do."""
        a = self.arrays[array]
        if a.data is None:
            return a.offset
        return int(a.data.ctypes.data)

    # -- glPushClientAttrib / glPopClientAttrib ---------------------------------
    def push(self, mask):
        if len(self.stack) >= MAX_CLIENT_ATTRIB_STACK_DEPTH:
            return self.state.error(GL_STACK_OVERFLOW)
        saved = None
        if mask & GL_CLIENT_VERTEX_ARRAY_BIT:  # (the generic arrays too)
            # Every unit's texture coordinate array and the client active
            # unit too, as Mesa's copy_array_attrib (attrib.c) saves them.
            saved = ({k: a.copy() for k, a in self.arrays.items()}, dict(self.enabled),
                     [a.copy() for a in self.generic], self.generic_on,
                     [a.copy() for a in self.texcoords], list(self.texcoords_on),
                     self.active_texture,
                     self.state.buffers.snapshot((GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER)))
        pixel_store = self.state.raster.snapshot_pixel_store() \
            if mask & GL_CLIENT_PIXEL_STORE_BIT else None
        if pixel_store is not None:  # (Mesa's copy_pixelstore: the pack/unpack buffers too)
            pixel_store = (pixel_store, self.state.buffers.snapshot(
                (GL_PIXEL_PACK_BUFFER, GL_PIXEL_UNPACK_BUFFER)))
        self.stack.append((saved, pixel_store))  # 0x1: GL_CLIENT_PIXEL_STORE_BIT

    def pop(self):
        if not self.stack:
            return self.state.error(GL_STACK_UNDERFLOW)
        saved, pixel_store = self.stack.pop()
        if pixel_store is not None:
            self.state.raster.restore_pixel_store(pixel_store[0])
            self.state.buffers.restore(pixel_store[1])
        if saved is not None:
            arrays, enabled, self.generic, self.generic_on, self.texcoords, self.texcoords_on, \
                self.active_texture, bindings = saved
            self.state.buffers.restore(bindings)
            self.arrays = arrays
            self.enabled = enabled
            self._select_unit()


_ARRAY_NAMES = {GL_VERTEX_ARRAY: "vertex array", GL_NORMAL_ARRAY: "normal array",
                GL_INDEX_ARRAY: "color index array", GL_EDGE_FLAG_ARRAY: "edge flag array",
                GL_COLOR_ARRAY: "color array", GL_TEXTURE_COORD_ARRAY: "texture coordinate array",
                GL_FOG_COORD_ARRAY: "fog coordinate array",
                GL_SECONDARY_COLOR_ARRAY: "secondary color array"}

# glInterleavedArrays formats (GL 2.1 table 2.5): texcoord size, color size
# and type, normal?, vertex size.
_F, _UB = GL_FLOAT, GL_UNSIGNED_BYTE
INTERLEAVED = {
    GL_V2F: (0, 0, None, False, 2),
    GL_V3F: (0, 0, None, False, 3),
    GL_C4UB_V2F: (0, 4, _UB, False, 2),
    GL_C4UB_V3F: (0, 4, _UB, False, 3),
    GL_C3F_V3F: (0, 3, _F, False, 3),
    GL_N3F_V3F: (0, 0, None, True, 3),
    GL_C4F_N3F_V3F: (0, 4, _F, True, 3),
    GL_T2F_V3F: (2, 0, None, False, 3),
    GL_T4F_V4F: (4, 0, None, False, 4),
    GL_T2F_C4UB_V3F: (2, 4, _UB, False, 3),
    GL_T2F_C3F_V3F: (2, 3, _F, False, 3),
    GL_T2F_N3F_V3F: (2, 0, None, True, 3),
    GL_T2F_C4F_N3F_V3F: (2, 4, _F, True, 3),
    GL_T4F_C4F_N3F_V4F: (4, 4, _F, True, 4),
}


def interleaved_layout(fmt):
    """(arrays to enable with (size, type, byte offset), default stride)."""
    tex, csize, ctype, normal, vsize = INTERLEAVED[fmt]
    offset = 0
    layout = {}
    if tex:
        layout[GL_TEXTURE_COORD_ARRAY] = (tex, GL_FLOAT, offset)
        offset += 4 * tex
    if csize:
        layout[GL_COLOR_ARRAY] = (csize, ctype, offset)
        offset += csize * (1 if ctype == _UB else 4)
    if normal:
        layout[GL_NORMAL_ARRAY] = (3, GL_FLOAT, offset)
        offset += 12
    layout[GL_VERTEX_ARRAY] = (vsize, GL_FLOAT, offset)
    offset += 4 * vsize
    return layout, offset


def set_interleaved(client, fmt, stride, pointer):
    if stride < 0:
        return client.state.error(GL_INVALID_VALUE)
    if fmt not in INTERLEAVED:
        return client.state.error(GL_INVALID_ENUM)
    layout, size = interleaved_layout(fmt)
    buf = client.state.buffers.bound[GL_ARRAY_BUFFER]
    if buf is not None and is_offset(pointer):
        raw, base = None, offset_of(pointer)
    elif isinstance(pointer, np.ndarray):
        raw = np.ascontiguousarray(pointer).reshape(-1).view(np.uint8)
    else:
        raw = as_client_array(pointer, GL_FLOAT).reshape(-1).view(np.uint8)
    stride = stride or size
    # (Mesa's _mesa_InterleavedArrays disables these two and leaves the fog
    # coordinate and secondary color arrays as they are)
    for cap in (GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY):
        client.enabled[cap] = False
    for cap in (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY):
        on = cap in layout
        client.enable(cap, on)  # (the texture coordinates: the client active unit's)
        if on:
            n, type_, offset = layout[cap]
            a = client.arrays[cap]
            a.size, a.type, a.stride = n, type_, stride
            a.bgra = False
            if raw is None:  # (offsets into the GL_ARRAY_BUFFER binding)
                a.data, a.buffer, a.offset = None, buf, base + offset
            else:
                a.data, a.buffer, a.offset = raw[offset:], None, 0
