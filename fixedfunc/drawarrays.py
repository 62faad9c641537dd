"""glDrawArrays, glMultiDrawArrays, glDrawElements, glDrawRangeElements and
glMultiDrawElements (GL 2.1 section 2.8), the state's side.

Each is validated as Mesa's draw.c validates it and its indices read (for
glDrawElements the caller's, or the element array buffer's); then the
state's driver draws the enabled arrays' elements (driver.Driver.draw_arrays
fetches the vertices).  compile_arrays reads what a display list compiles
of them.  The State class gets these methods (:func:`install`).
"""
import numpy as np

from . import arrays
from .buffers import is_offset, offset_of
from .constants import (GL_ELEMENT_ARRAY_BUFFER, GL_UNSIGNED_BYTE, GL_UNSIGNED_INT,
                        GL_UNSIGNED_SHORT)
from .errors import GL_INVALID_ENUM, GL_INVALID_VALUE
from .primitives import PRIMITIVE_CLASS

ELEMENT_TYPES = (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT)


class ArrayDraws:
    """The methods :func:`install` gives State (``self`` is the state)."""

    def draw_arrays(self, mode, first, count):
        if mode not in PRIMITIVE_CLASS:
            return self.error(GL_INVALID_ENUM)
        if count < 0:
            return self.error(GL_INVALID_VALUE)
        # A negative first is no GL error in Mesa; reading before the array
        # is an IndexError here (see arrays.Array.fetch).
        self.driver.draw_arrays(mode, np.arange(first, first + count))

    def multi_draw_arrays(self, mode, firsts, counts):
        if mode not in PRIMITIVE_CLASS:
            return self.error(GL_INVALID_ENUM)
        if any(c < 0 for c in counts):
            return self.error(GL_INVALID_VALUE)
        for first, count in zip(firsts, counts):
            self.driver.draw_arrays(mode, np.arange(first, first + count))

    def draw_elements(self, mode, count, type_, indices):
        if mode not in PRIMITIVE_CLASS or type_ not in ELEMENT_TYPES:
            return self.error(GL_INVALID_ENUM)
        if count < 0:
            return self.error(GL_INVALID_VALUE)
        self.driver.draw_arrays(mode, self.element_indices(count, type_, indices), indexed=True)

    def element_indices(self, count, type_, indices):
        """The ``count`` indices of a glDrawElements: the caller's, or read
        from the GL_ELEMENT_ARRAY_BUFFER binding at the offset ``indices``."""
        buf = self.buffers.bound[GL_ELEMENT_ARRAY_BUFFER]
        if buf is not None and is_offset(indices):
            offset, dtype = offset_of(indices), np.dtype(arrays.DTYPES[type_])
            have = max(len(buf.data) - offset, 0) // dtype.itemsize
            if have < count:
                raise IndexError(f"glDrawElements: count is {count} but the element array "
                                 f"buffer holds {have} indices from offset {offset}; "
                                 "nothing was drawn")
            return np.frombuffer(buf.data, dtype, count, offset).astype(np.int64)
        picked = arrays.as_client_array(indices, type_).reshape(-1)
        if isinstance(indices, (bytes, bytearray, memoryview)):
            picked = picked.view(arrays.DTYPES[type_])
        if len(picked) < count:
            raise IndexError(f"glDrawElements: count is {count} but only {len(picked)} "
                             "indices were given; nothing was drawn")
        return picked[:count].astype(np.int64)

    def draw_range_elements(self, mode, start, end, count, type_, indices):
        """glDrawRangeElements: glDrawElements once Mesa's
        _mesa_validate_DrawRangeElements has checked end >= start (indices
        outside the range are drawn, as llvmpipe draws them)."""
        if end < start:
            return self.error(GL_INVALID_VALUE)
        return self.draw_elements(mode, count, type_, indices)

    def multi_draw_elements(self, mode, counts, type_, indices):
        """glMultiDrawElements: Mesa checks every count, the mode and the type
        first (_mesa_validate_MultiDrawElements), then draws each."""
        if any(c < 0 for c in counts):
            return self.error(GL_INVALID_VALUE)
        if mode not in PRIMITIVE_CLASS or type_ not in ELEMENT_TYPES:
            return self.error(GL_INVALID_ENUM)
        for count, pointer in zip(counts, indices):
            self.draw_elements(mode, count, type_, pointer)

    def compile_arrays(self, method, args):
        """A glDrawArrays/glDrawElements met while compiling a list (the
        recorder has checked it as Mesa does): its vertices, read now.
        (mode, columns), or None when it draws nothing."""
        if method == "draw_arrays":
            mode, first, count = args
            indices = np.arange(first, first + count)
        else:
            mode, count, type_, indices = args
            indices = self.element_indices(count, type_, indices)
        if not self.client.has_vertices or not len(indices):
            return None
        # Read now, converted as Mesa's display lists convert (vbo_save replays
        # arrays element by element: GL 2.1's signed normalized rule).
        columns = self.client.columns(indices, snorm=False)
        flags = self.client.edge_flags(indices)  # (kept per vertex, as vbo_save keeps them)
        if flags is not None:
            columns["a_edgeflag"] = flags
        return int(mode), columns


def install(cls):
    """Give the State class this module's methods (state.py calls it)."""
    for name, value in vars(ArrayDraws).items():
        if callable(value) and not name.startswith("__"):
            setattr(cls, name, value)
