"""The buffer object gl functions (GL 1.5), with PyOpenGL's names and forms
(OpenGL/GL/VERSION/GL_1_5.py), and glDrawRangeElements / glMultiDrawElements.

State: buffers.py.  The calls reach it through ``state.buffer_op`` /
``buffer_query``, so they run at once inside a display list's compile and
are GL_INVALID_OPERATION between glBegin and glEnd, as in Mesa.
fixedfunc.gl re-exports these names, checked like the others.
"""
import ctypes

import numpy as np

__all__ = []


def _export(func):
    __all__.append(func.__name__)
    return func


def _names(values, n):
    if isinstance(values, (int, np.integer)):
        values = [values]
    return [int(v) for v in np.ravel(np.asarray(values, np.int64))[:max(int(n), 0)]]


@_export
def glGenBuffers(n, buffers=None):
    """PyOpenGL's: one name as a numpy uint32 scalar, several as an array."""
    names = _gl._s.buffer_op("gen", int(n))
    if names is None:  # (between glBegin and glEnd: GL_INVALID_OPERATION, zeros)
        names = [0] * max(int(n), 0)
    if buffers is not None:
        np.asarray(buffers).reshape(-1)[:len(names)] = names
        return buffers
    out = np.array(names, np.uint32)
    return out[0] if int(n) == 1 and len(out) else out


@_export
def glDeleteBuffers(n, buffers):
    if int(n) < 0:
        from .errors import GL_INVALID_VALUE
        return _gl._s.error(GL_INVALID_VALUE)
    _gl._s.buffer_op("delete", _names(buffers, n))


@_export
def glIsBuffer(buffer):
    return _gl._s.buffer_query("is_buffer", int(buffer))


@_export
def glBindBuffer(target, buffer):
    _gl._s.buffer_op("bind", int(target), int(buffer))


@_export
def glBufferData(target, size, data=None, usage=None):
    """glBufferData(target, size, data, usage) or PyOpenGL's
    glBufferData(target, data, usage) (the size is the data's)."""
    if usage is None:
        usage, data, size = data, size, None
    if size is None:
        size = len(_buffers.data_bytes(data, None))
    _gl._s.buffer_op("buffer_data", int(target), int(size), data, int(usage))


@_export
def glBufferSubData(target, offset, size=None, data=None):
    """PyOpenGL's forms: (target, offset, size, data) or (target, offset, data)."""
    if size is None and data is None:
        raise TypeError("Need data or size")
    if size is not None and not isinstance(size, (int, np.integer)) and data is None:
        size, data = None, size
    if size is None:
        size = len(_buffers.data_bytes(data, None))
    _gl._s.buffer_op("buffer_sub_data", int(target), int(offset), int(size), data)


@_export
def glGetBufferSubData(target, offset, size, data=None):
    """The bytes as a uint8 array (PyOpenGL's return), or written into ``data``."""
    got = _gl._s.buffer_query("get_buffer_sub_data", int(target), int(offset), int(size))
    if data is None:
        return got
    out = np.asarray(data)
    if out.size < int(size):  # (PyOpenGL compares the elements with the bytes)
        raise TypeError(f"data: pass-in output array was coerced to a smaller buffer "
                        f"({out.size} < {int(size)} bytes), so the GL result cannot be written "
                        "back into your array. Pass a correctly-typed array, or None to have "
                        "one allocated.")
    if got is not None:
        out.reshape(-1).view(np.uint8)[:len(got)] = got
    return data


@_export
def glMapBuffer(target, access):
    """The data store's address as an int (PyOpenGL's return; write through
    it with ctypes.memmove, or numpy over (ctypes.c_ubyte * n).from_address)."""
    return _gl._s.buffer_op("map", int(target), int(access))


@_export
def glUnmapBuffer(target):
    return _gl._s.buffer_query("unmap", int(target))


@_export
def glGetBufferParameteriv(target, pname, params=None):
    value = _gl._s.buffer_query("parameter", int(target), int(pname))
    if value is None:
        return None
    if params is not None:
        np.asarray(params).reshape(-1)[0] = value
        return params
    return np.int32(value)


@_export
def glGetBufferPointerv(target, pname, params=None):
    """PyOpenGL's wrapper cannot return the pointer (it passes byref() of a
    numpy array: a TypeError); given a ctypes.c_void_p, it is set here."""
    if params is None:
        raise TypeError("byref() argument must be a ctypes instance, not 'numpy.ndarray'")
    value = _gl._s.buffer_query("pointer", int(target), int(pname))
    if value is not None:
        params.value = value or None
    return None


# -- drawing with element arrays (GL 1.2, 1.4) -----------------------------------------
@_export
def glDrawRangeElements(mode, start, end, count, type, indices):
    _gl._s.draw_range_elements(mode, start, end, count, type, indices)
    return _gl._element_return(type, indices)


@_export
def glMultiDrawElements(mode, count, type, indices, drawcount):
    """``indices``: drawcount offsets into the element array buffer (a numpy
    integer array or a ctypes array of c_void_p), or without a buffer the
    addresses of the index arrays, PyOpenGL's only working forms (a list is
    its KeyError)."""
    if isinstance(indices, (list, tuple)):
        raise KeyError("glMultiDrawElements: pass the index pointers as a numpy integer "
                       "array or a ctypes array of c_void_p (PyOpenGL's forms)")
    if int(drawcount) < 0:
        from .errors import GL_INVALID_VALUE
        return _gl._s.error(GL_INVALID_VALUE)
    counts = [int(c) for c in np.ravel(np.asarray(count, np.int64))[:int(drawcount)]]
    if isinstance(indices, ctypes.Array):
        pointers = [int(p or 0) for p in indices[:int(drawcount)]]
    else:
        pointers = [int(p) for p in np.ravel(np.asarray(indices, np.int64))[:int(drawcount)]]
    from .constants import GL_ELEMENT_ARRAY_BUFFER
    state = _gl._ctx.state
    if state.buffers.bound[GL_ELEMENT_ARRAY_BUFFER] is None and int(type) in _gl._DTYPES:
        # Client memory: read each array at its address, as C does.
        size = np.dtype(_gl._DTYPES[int(type)]).itemsize
        pointers = [ctypes.string_at(p, max(c, 0) * size) for p, c in zip(pointers, counts)]
    _gl._s.multi_draw_elements(mode, counts, type, pointers)


from . import buffers as _buffers  # noqa: E402
from . import gl as _gl  # noqa: E402  (at the bottom: gl re-exports this module)
