"""Buffer objects (GL 1.5) against Mesa: draws from ARRAY_BUFFER and
ELEMENT_ARRAY_BUFFER, glDrawRangeElements, glMultiDrawElements, the values
and the errors of the buffer calls."""
import ctypes

import numpy as np
import pytest

import fixedfunc
from fixedfunc import testing

# Interleaved position (3 floats) + color (4 ubytes) + texcoord-free padding:
# 20 bytes a vertex, the color at offset 12.
_VERTS = np.array([(-0.9, -0.9, 0.0), (0.9, -0.8, 0.0), (0.8, 0.9, 0.0), (-0.85, 0.8, 0.0),
                   (0.0, 0.0, 0.5), (0.3, -0.6, -0.2)], np.float32)
_COLORS = np.array([(255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (255, 255, 0, 255),
                    (0, 255, 255, 255), (255, 0, 255, 255)], np.uint8)


def _interleaved():
    rec = np.zeros(len(_VERTS), [("p", np.float32, 3), ("c", np.uint8, 4), ("pad", np.uint8, 4)])
    rec["p"], rec["c"] = _VERTS, _COLORS
    return rec


_INDICES = np.array([0, 1, 2, 0, 2, 3, 4, 5, 1], np.uint16)


def _setup_vbo(gl, offset_form):
    """The interleaved vertices in a buffer, at byte 40 of it (after junk)."""
    data = np.concatenate([np.full(40, 7, np.uint8), _interleaved().view(np.uint8)])
    vbo, ibo = gl.glGenBuffers(2)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, data.nbytes, None, gl.GL_STATIC_DRAW)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 0, data)
    gl.glVertexPointer(3, gl.GL_FLOAT, 20, offset_form(40))
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 20, offset_form(52))
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ibo)
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, _INDICES, gl.GL_STATIC_DRAW)
    return vbo, ibo


_FORMS = {"int": int, "c_void_p": ctypes.c_void_p}


@pytest.mark.parametrize("form", list(_FORMS))
def test_draws_from_buffers(check, form):
    """glDrawArrays, glDrawElements, glDrawRangeElements, glMultiDrawElements
    and glArrayElement read the bound buffers at byte offsets."""
    def scene(gl, glu):
        _setup_vbo(gl, _FORMS[form])
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_SHORT, None)
        gl.glTranslatef(0.1, 0.05, 0.0)
        gl.glDrawRangeElements(gl.GL_TRIANGLES, 1, 5, 3, gl.GL_UNSIGNED_SHORT, _FORMS[form](12))
        gl.glScalef(0.5, 0.5, 1.0)
        gl.glMultiDrawElements(gl.GL_LINE_LOOP, np.array([3, 3], np.int32), gl.GL_UNSIGNED_SHORT,
                               np.array([0, 6], np.intp), 2)
        gl.glMultiDrawElements(gl.GL_POINTS, [2], gl.GL_UNSIGNED_SHORT,
                               (ctypes.c_void_p * 1)(2), 1)
        gl.glDrawArrays(gl.GL_LINE_STRIP, 2, 4)
        gl.glBegin(gl.GL_LINES)
        gl.glArrayElement(5)
        gl.glArrayElement(3)
        gl.glEnd()
    check(scene, 32, 32)


def test_lists_and_maps(check):
    """A list compiled from buffer arrays keeps the data of then; glMapBuffer's
    address is written with ctypes.memmove; glInterleavedArrays takes an
    offset; pointers set before a glBufferData read the new store."""
    def scene(gl, glu):
        vbo, ibo = _setup_vbo(gl, int)
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_SHORT, 0)
        gl.glDrawRangeElements(gl.GL_LINE_LOOP, 0, 5, 3, gl.GL_UNSIGNED_SHORT, 12)
        gl.glMultiDrawElements(gl.GL_POINTS, [1, 2], gl.GL_UNSIGNED_SHORT,
                               np.array([8, 14], np.intp), 2)
        gl.glEndList()
        address = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_WRITE)
        for i in range(len(_VERTS)):  # every color white, then
            ctypes.memmove(address + 52 + 20 * i, b"\xff\xff\xff\xff", 4)
        assert gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
        gl.glTranslatef(0.3, 0.0, 0.0)
        gl.glCallList(1)  # (the colors of the compile)
        gl.glTranslatef(-0.5, -0.2, 0.0)
        gl.glDrawElements(gl.GL_LINE_LOOP, 3, gl.GL_UNSIGNED_SHORT, 6)  # white
        c3 = np.array([(0.2, 0.5, 0.9, -0.5, 0.5, 0.0), (0.6, 0.1, 0.3, 0.5, -0.5, 0.0),
                       (0.9, 0.9, 0.1, 0.5, 0.5, 0.0)], np.float32)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, 8 + c3.nbytes, None, gl.GL_DYNAMIC_DRAW)
        gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 8, c3.nbytes, c3)
        gl.glInterleavedArrays(gl.GL_C3F_V3F, 0, ctypes.c_void_p(8))
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
        gl.glLoadIdentity()
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, [2, 0, 1])
        # glMultiDrawElements without an element buffer: the index arrays' addresses
        idx = np.array([0, 1, 1, 2], np.uint32)
        gl.glScalef(1.2, 0.6, 1.0)
        gl.glMultiDrawElements(gl.GL_LINES, np.array([2, 2], np.int32), gl.GL_UNSIGNED_INT,
                               np.array([idx.ctypes.data, idx[2:].ctypes.data], np.intp), 2)
    check(scene, 32, 32)


def _values(gl, glu=None):
    """Values of the buffer queries along a sequence of calls."""
    out = []
    names = gl.glGenBuffers(3)
    out.append(("gen", [int(n) for n in names], int(gl.glGenBuffers(1))))
    out.append(("is", [gl.glIsBuffer(int(n)) for n in names]))
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, int(names[0]))
    gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, 9)
    out.append(("is bound", gl.glIsBuffer(int(names[0])), gl.glIsBuffer(9)))
    q = gl.glGetBufferParameteriv
    out.append(("fresh", [int(q(gl.GL_ARRAY_BUFFER, p)) for p in (
        gl.GL_BUFFER_SIZE, gl.GL_BUFFER_USAGE, gl.GL_BUFFER_ACCESS, gl.GL_BUFFER_MAPPED)]))
    gl.glBufferData(gl.GL_ARRAY_BUFFER, np.arange(10, dtype=np.float32), gl.GL_STREAM_READ)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 4, b"\x01\x02\x03")
    got = gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 2, 9)
    out.append(("subdata", type(got).__name__, got.dtype.name, got.tolist()))
    address = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_WRITE_ONLY)
    out.append(("map", type(address).__name__, [int(q(gl.GL_ARRAY_BUFFER, p)) for p in (
        gl.GL_BUFFER_SIZE, gl.GL_BUFFER_USAGE, gl.GL_BUFFER_ACCESS, gl.GL_BUFFER_MAPPED)]))
    view = np.frombuffer((ctypes.c_ubyte * 40).from_address(address), np.uint8)
    out.append(("mapped bytes", view[:12].tolist()))
    ctypes.memmove(address + 36, b"\xaa\xbb\xcc\xdd", 4)
    out.append(("unmap", gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)))
    out.append(("after", gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 32, 8).tolist(),
                int(q(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAPPED))))
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, 8)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, int(names[1]))
    gl.glColorPointer(4, gl.GL_FLOAT, 0, None)
    gl.glSecondaryColorPointer(3, gl.GL_FLOAT, 0, 4)
    gl.glVertexAttribPointer(3, 2, gl.GL_FLOAT, gl.GL_FALSE, 8, ctypes.c_void_p(24))
    out.append(("generic", [int(gl.glGetVertexAttribiv(i, gl.GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING)[0])
                            for i in (2, 3)], int(gl.glGetVertexAttribPointerv(
                                3, gl.GL_VERTEX_ATTRIB_ARRAY_POINTER))))
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, int(names[2]))
    gi = gl.glGetIntegerv
    bindings = (gl.GL_ARRAY_BUFFER_BINDING, gl.GL_ELEMENT_ARRAY_BUFFER_BINDING,
                gl.GL_PIXEL_PACK_BUFFER_BINDING, gl.GL_PIXEL_UNPACK_BUFFER_BINDING,
                gl.GL_VERTEX_ARRAY_BUFFER_BINDING, gl.GL_COLOR_ARRAY_BUFFER_BINDING,
                gl.GL_NORMAL_ARRAY_BUFFER_BINDING, gl.GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING,
                gl.GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, gl.GL_FOG_COORD_ARRAY_BUFFER_BINDING)
    out.append(("bindings", [int(gi(b)) for b in bindings]))
    gl.glPushClientAttrib(gl.GL_CLIENT_ALL_ATTRIB_BITS)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
    gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, 0)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, [0.0, 1.0])
    out.append(("pushed", [int(gi(b)) for b in bindings]))
    gl.glDeleteBuffers(1, [int(names[1])])
    gl.glPopClientAttrib()
    out.append(("popped", [int(gi(b)) for b in bindings], gl.glIsBuffer(int(names[1]))))
    gl.glDeleteBuffers(2, np.array([names[0], 12345], np.uint32))
    out.append(("deleted", [int(gi(b)) for b in bindings], gl.glIsBuffer(int(names[0]))))
    out.append(("gen after", int(gl.glGenBuffers(1))))
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 3)  # (never compiled)
    gl.glEndList()
    out.append(("list", int(gi(gl.GL_ARRAY_BUFFER_BINDING))))
    return out


def test_values_match_mesa(backend):
    expected = testing.run_mesa(_values)
    actual = testing.run_fixedfunc(_values, backend)
    assert actual == expected


def _errors(gl, glu=None):
    """(call, GL error) along a sequence of bad calls, then the state they left."""
    out = []

    def t(name, *args):
        try:
            getattr(gl, name)(*args)
        except gl.GLError as e:
            out.append((name, int(e.err)))
            return
        err = gl.glGetError()
        out.append((name, int(err)))

    A = gl.GL_ARRAY_BUFFER
    t("glBufferData", A, 4, None, gl.GL_STATIC_DRAW)             # nothing bound
    t("glBindBuffer", gl.GL_TEXTURE_2D, 1)                       # bad target
    t("glBufferData", gl.GL_TEXTURE_2D, 4, None, gl.GL_STATIC_DRAW)
    t("glBindBuffer", A, 1)
    t("glBufferData", A, -1, None, gl.GL_STATIC_DRAW)
    t("glBufferData", A, 4, None, gl.GL_RGBA)                    # bad usage
    t("glMapBuffer", A, gl.GL_READ_ONLY)                         # size 0
    t("glUnmapBuffer", A)                                        # not mapped
    t("glBufferData", A, 16, np.arange(16, dtype=np.uint8), gl.GL_DYNAMIC_DRAW)
    t("glMapBuffer", A, gl.GL_RGBA)                              # bad access
    t("glMapBuffer", gl.GL_TEXTURE_2D, gl.GL_RGBA)
    t("glMapBuffer", A, gl.GL_READ_ONLY)
    t("glMapBuffer", A, gl.GL_READ_ONLY)                         # mapped twice
    t("glBufferSubData", A, 0, 4, b"abcd")                       # mapped
    t("glBufferSubData", A, 14, 4, b"abcd")                      # range first
    t("glGetBufferSubData", A, 0, 4)
    t("glUnmapBuffer", A)
    t("glBufferSubData", A, 14, 4, b"abcd")
    t("glBufferSubData", A, -1, 4, b"abcd")
    t("glBufferSubData", A, 16, 0, b"")
    t("glGetBufferSubData", A, 14, 4)
    t("glGetBufferParameteriv", A, gl.GL_TEXTURE_2D)
    t("glMapBuffer", A, gl.GL_READ_WRITE)
    t("glBufferData", A, 8, None, gl.GL_STREAM_DRAW)             # unmaps it
    t("glDeleteBuffers", -1, [1])
    t("glDrawRangeElements", gl.GL_TRIANGLES, 3, 0, 3, gl.GL_UNSIGNED_SHORT, [0, 1, 2])
    t("glDrawRangeElements", gl.GL_TRIANGLES, 0, 3, -1, gl.GL_UNSIGNED_SHORT, [0, 1, 2])
    t("glDrawRangeElements", gl.GL_TRIANGLES, 0, 3, 3, gl.GL_FLOAT, [0, 1, 2])
    t("glMultiDrawElements", gl.GL_TRIANGLES, np.array([3, -3], np.int32),
      gl.GL_UNSIGNED_SHORT, np.array([0, 0], np.intp), 2)
    t("glMultiDrawElements", 99, np.array([3], np.int32), gl.GL_UNSIGNED_SHORT,
      np.array([0], np.intp), 1)
    gl.glBindBuffer(A, 0)
    t("glGetBufferParameteriv", A, gl.GL_BUFFER_SIZE)            # nothing bound
    t("glUnmapBuffer", A)
    t("glGetBufferSubData", A, 0, 4)
    gl.glBegin(gl.GL_POINTS)
    gl.glBindBuffer(A, 5)
    t("glEnd")
    gl.glBindBuffer(A, 1)
    out.append(("left", int(gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING)),
                int(gl.glGetBufferParameteriv(A, gl.GL_BUFFER_SIZE)),
                int(gl.glGetBufferParameteriv(A, gl.GL_BUFFER_USAGE)),
                int(gl.glGetBufferParameteriv(A, gl.GL_BUFFER_MAPPED)),
                gl.glGetBufferSubData(A, 0, 8).tolist()))
    return out


def test_errors_match_mesa(backend):
    expected = testing.run_mesa(_errors)
    assert testing.run_fixedfunc(_errors, backend) == expected


def test_errors_recorded_unchecked(backend):
    """With ERROR_CHECKING off each error waits for glGetError."""
    expected = testing.run_mesa(_errors)
    fixedfunc.ERROR_CHECKING = False
    try:
        actual = testing.run_fixedfunc(_errors, backend)
    finally:
        fixedfunc.ERROR_CHECKING = True
    # (the glEnd of the begin/end pair raises at once when checked)
    assert actual == expected


def test_surface_forms():
    """PyOpenGL's return forms: names as uint32, glMapBuffer an int,
    glGetBufferPointerv's TypeError without an output, the ARB names."""
    from fixedfunc import gl
    ctx = fixedfunc.headless(8, 8)
    try:
        one, many = gl.glGenBuffers(1), gl.glGenBuffers(2)
        assert type(one) is np.uint32 and many.dtype == np.uint32 and many.shape == (2,)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, int(one))
        gl.glBufferData(gl.GL_ARRAY_BUFFER, 8, b"12345678", gl.GL_STATIC_DRAW)
        assert type(gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_SIZE)) is np.int32
        address = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY)
        assert type(address) is int and ctypes.string_at(address, 8) == b"12345678"
        with pytest.raises(TypeError):
            gl.glGetBufferPointerv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAP_POINTER)
        pointer = ctypes.c_void_p()
        gl.glGetBufferPointerv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAP_POINTER, pointer)
        assert pointer.value == address
        assert gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER) == 1
        assert gl.glVertexPointer(2, gl.GL_FLOAT, 0, None) is None
        assert gl.glVertexPointer(2, gl.GL_FLOAT, 0, 4).value == 4
        with pytest.raises(ValueError):
            gl.glBufferData(gl.GL_ARRAY_BUFFER, 16, b"short", gl.GL_STATIC_DRAW)
        arb = gl._EXTENSION_NAMES[("ARB", "vertex_buffer_object")]
        with pytest.raises(gl.GLError) as exc:
            arb["glBufferDataARB"](gl.GL_ARRAY_BUFFER, -1, None, gl.GL_STATIC_DRAW)
        assert exc.value.err == gl.GL_INVALID_VALUE
        assert int(arb["GL_ARRAY_BUFFER_ARB"]) == int(gl.GL_ARRAY_BUFFER)
        assert arb["glInitVertexBufferObjectARB"]() is True
        query = gl._EXTENSION_NAMES[("ARB", "occlusion_query")]
        assert query["glInitOcclusionQueryARB"]() is True
        q = query["glGenQueriesARB"](1)
        query["glBeginQueryARB"](query["GL_SAMPLES_PASSED_ARB"], int(q[0]))
        gl.glRectf(-1, -1, 0, 0)
        query["glEndQueryARB"](gl.GL_SAMPLES_PASSED)
        assert query["glGetQueryObjectuivARB"](int(q[0]), gl.GL_QUERY_RESULT) == 16
    finally:
        ctx.release()


def _occlusion(gl, glu=None):
    """Sample counts of occlusion queries around triangles (depth-tested,
    partly hidden), lines, points, a list and arrays from a buffer."""
    out = []
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    q = gl.glGenQueries(4)
    out.append(("gen", type(q).__name__, q.tolist(), gl.glGenQueries(1).tolist()))
    out.append(("is before", [gl.glIsQuery(int(n)) for n in q]))

    def tri(z, dx=0.0):
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex3f(-0.9 + dx, -0.8, z)
        gl.glVertex3f(0.7 + dx, -0.6, z)
        gl.glVertex3f(0.1 + dx, 0.85, z)
        gl.glEnd()
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, int(q[0]))
    out.append(("current", int(gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_CURRENT_QUERY))))
    tri(0.2)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, int(q[1]))
    tri(0.5, 0.3)  # behind the first where they overlap
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(-1.0, 0.9, -0.5)
    gl.glVertex3f(0.9, -0.95, -0.5)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(-0.5, 0.5, -0.9)
    gl.glVertex3f(0.6, 0.6, 0.9)
    gl.glEnd()
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, int(q[2]))  # (compiled)
    tri(-0.5, -0.2)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    gl.glEndList()
    out.append(("after compile", int(gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_CURRENT_QUERY)),
                gl.glIsQuery(int(q[2]))))
    gl.glCallList(1)
    vbo = gl.glGenBuffers(1)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, np.array([-1, -1, 0.9, 1, -1, 0.9, 1, 1, 0.9],
                                                 np.float32), gl.GL_STATIC_DRAW)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, None)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, int(q[3]))
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)  # mostly hidden
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    for n in q:
        r = gl.glGetQueryObjectiv(int(n), gl.GL_QUERY_RESULT)
        a = gl.glGetQueryObjectuiv(int(n), gl.GL_QUERY_RESULT_AVAILABLE)
        out.append(("result", type(r).__name__, int(r), type(a).__name__, int(a)))
    out.append(("is", [gl.glIsQuery(int(n)) for n in q],
                int(gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_QUERY_COUNTER_BITS))))
    gl.glDeleteQueries(q[:2])
    gl.glDeleteQueries(1, [int(q[2])])
    out.append(("deleted", [gl.glIsQuery(int(n)) for n in q], gl.glGenQueries(1).tolist()))
    return out


def test_occlusion_sample_counts_match_mesa(backend):
    expected = testing.run_mesa(_occlusion, 32, 32)
    assert 0 < expected[4][2] < 32 * 32 and expected[5][2] > 0  # (counted, partly)
    assert testing.run_fixedfunc(_occlusion, backend, 32, 32) == expected


def _query_errors(gl, glu=None):
    out = []

    def t(name, *args):
        try:
            r = getattr(gl, name)(*args)
        except gl.GLError as e:
            out.append((name, int(e.err), None))
            return
        out.append((name, int(gl.glGetError()), None if r is None else int(r)))

    S = gl.GL_SAMPLES_PASSED
    gl.glGenQueries(2)
    t("glGetQueryObjectiv", 1, gl.GL_QUERY_RESULT)        # never begun
    t("glBeginQuery", S, 0)
    t("glBeginQuery", gl.GL_TEXTURE_2D, 1)
    t("glBeginQuery", S, 1)
    t("glBeginQuery", S, 2)                              # one is active
    t("glGetQueryObjectiv", 1, gl.GL_QUERY_RESULT)        # active
    t("glEndQuery", gl.GL_TEXTURE_2D)
    t("glEndQuery", S)
    t("glEndQuery", S)                                   # none active
    t("glGetQueryObjectuiv", 1, gl.GL_TEXTURE_2D)
    t("glGetQueryObjectuiv", 77, gl.GL_QUERY_RESULT)
    t("glGetQueryiv", gl.GL_TEXTURE_2D, gl.GL_CURRENT_QUERY)
    t("glGetQueryiv", S, gl.GL_TEXTURE_2D)
    t("glBeginQuery", S, 50)                             # never generated: made
    t("glIsQuery", 50)
    t("glEndQuery", S)
    t("glBeginQuery", S, 2)
    t("glDeleteQueries", 1, [2])                         # ends it
    t("glGetQueryiv", S, gl.GL_CURRENT_QUERY)
    t("glEndQuery", S)
    t("glDeleteQueries", -1, [1])
    gl.glBegin(gl.GL_POINTS)
    gl.glBeginQuery(S, 3)
    t("glEnd")
    t("glGetQueryiv", S, gl.GL_CURRENT_QUERY)
    return out


def test_query_errors_match_mesa(backend):
    expected = testing.run_mesa(_query_errors)
    assert testing.run_fixedfunc(_query_errors, backend) == expected
    fixedfunc.ERROR_CHECKING = False
    try:
        assert testing.run_fixedfunc(_query_errors, backend) == expected
    finally:
        fixedfunc.ERROR_CHECKING = True


# -- pixel buffer objects --------------------------------------------------------------
_PIXELS = (np.arange(256, dtype=np.uint32) * 2654435761 >> 7).astype(np.uint8)


def _pixel_buffers(gl, glu=None):
    """glDrawPixels and glTexImage2D/glTexSubImage2D from a pixel unpack
    buffer, glReadPixels and glGetTexImage into a pixel pack buffer: the
    errors, the returns and the bytes that land in the pack buffer."""
    out = []

    def t(name, *args):
        try:
            r = getattr(gl, name)(*args)
        except gl.GLError as e:
            out.append((name, int(e.err)))
            return
        out.append((name, int(gl.glGetError()), r if isinstance(r, int) else type(r).__name__))
    gl.glClearColor(0.2, 0.4, 0.6, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    unpack, pack = gl.glGenBuffers(2)
    gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, unpack)
    gl.glBufferData(gl.GL_PIXEL_UNPACK_BUFFER, 64, _PIXELS[:64], gl.GL_STREAM_DRAW)
    gl.glRasterPos2f(-1, -1)
    t("glDrawPixels", 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    gl.glRasterPos2f(0, 0)
    t("glDrawPixels", 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, ctypes.c_void_p(16))
    t("glDrawPixels", 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, ctypes.c_void_p(4))  # past the end
    t("glDrawPixels", 4, 4, gl.GL_RGBA, gl.GL_FLOAT, None)
    gl.glMapBuffer(gl.GL_PIXEL_UNPACK_BUFFER, gl.GL_READ_ONLY)
    t("glDrawPixels", 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)  # mapped
    gl.glUnmapBuffer(gl.GL_PIXEL_UNPACK_BUFFER)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    t("glTexImage2D", gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
      ctypes.c_void_p(4))
    t("glTexSubImage2D", gl.GL_TEXTURE_2D, 0, 1, 0, 1, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
      ctypes.c_void_p(40))
    t("glTexSubImage2D", gl.GL_TEXTURE_2D, 0, 0, 0, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
      ctypes.c_void_p(56))
    t("glTexImage2D", gl.GL_TEXTURE_2D, 1, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
      ctypes.c_void_p(8))
    out.append(("level 1", int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 1,
                                                           gl.GL_TEXTURE_WIDTH))))
    gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, 0)
    out.append(("texels", gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)))
    gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, pack)
    gl.glBufferData(gl.GL_PIXEL_PACK_BUFFER, 96, _PIXELS[100:196], gl.GL_STREAM_READ)
    t("glReadPixels", 0, 0, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 0)
    r = gl.glReadPixels(7, 7, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, ctypes.c_void_p(20))
    out.append(("c_void_p", type(r).__name__, r.value))
    gl.glPixelStorei(gl.GL_PACK_SKIP_PIXELS, 1)
    gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, 3)
    t("glReadPixels", 14, 14, 2, 2, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, 60)
    t("glReadPixels", 0, 0, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 60)  # past the end
    gl.glPixelStorei(gl.GL_PACK_SKIP_PIXELS, 0)
    gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, 0)
    t("glReadPixels", -30, -30, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 90)  # all clipped
    gl.glMapBuffer(gl.GL_PIXEL_PACK_BUFFER, gl.GL_READ_ONLY)
    t("glReadPixels", 0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 0)  # mapped
    gl.glUnmapBuffer(gl.GL_PIXEL_PACK_BUFFER)
    t("glGetTexImage", gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 80)
    t("glGetTexImage", gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 81)  # past the end
    t("glGetTexImage", gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_FLOAT, 0)
    out.append(("pack", gl.glGetBufferSubData(gl.GL_PIXEL_PACK_BUFFER, 0, 96).tolist()))
    return out


def test_pixel_buffers_match_mesa(backend):
    expected = testing.run_mesa(_pixel_buffers)
    assert testing.run_fixedfunc(_pixel_buffers, backend) == expected


def test_pixel_buffer_frame(check):
    """A texture and a glDrawPixels from an unpack buffer, drawn."""
    def scene(gl, glu):
        pbo = gl.glGenBuffers(1)
        gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, pbo)
        gl.glBufferData(gl.GL_PIXEL_UNPACK_BUFFER, _PIXELS, gl.GL_STATIC_DRAW)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glRasterPos2f(-0.9, 0.3)
        gl.glPixelZoom(2.0, 2.0)
        gl.glDrawPixels(5, 3, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, ctypes.c_void_p(7))
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        None)
        gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 1, 3, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                           ctypes.c_void_p(200))
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBegin(gl.GL_QUADS)
        for s, t_, x, y in ((0, 0, -0.8, -0.9), (1, 0, 0.9, -0.9), (1, 1, 0.9, 0.1),
                            (0, 1, -0.8, 0.1)):
            gl.glTexCoord2f(s, t_)
            gl.glVertex2f(x, y)
        gl.glEnd()
    check(scene, 32, 32)


def test_mesa_checks_a_clipped_readpixels_from_the_image_start(backend):
    """Mesa's bug (README): a glReadPixels clipped at the frame's left/bottom
    is checked against the pack buffer with the clipped size but the
    unclipped start, so a write past the buffer's end passes unreported;
    fixedfunc checks where it writes (the spec): GL_INVALID_OPERATION."""
    def fn(gl, glu=None):
        pbo = gl.glGenBuffers(1)
        gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, pbo)
        gl.glBufferData(gl.GL_PIXEL_PACK_BUFFER, 64, None, gl.GL_STREAM_READ)
        try:
            gl.glReadPixels(-3, -3, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 4)
        except gl.GLError as e:
            return int(e.err)
        return 0
    assert testing.run_mesa(fn) == 0
    assert testing.run_fixedfunc(fn, backend) == 0x0502


_STIPPLE = np.tile(np.array([0xF0, 0x0F, 0xCC, 0x33, 0xAA, 0x55, 0xFF, 0x00], np.uint8), 20)


def _bitmap_stipple(gl, glu=None):
    """glBitmap and glPolygonStipple from a pixel unpack buffer: the frame
    and, past the end or mapped, the error and the raster position."""
    out = []

    def t(name, *args):
        try:
            getattr(gl, name)(*args)
        except gl.GLError as e:
            out.append((name, int(e.err)))
            return
        out.append((name, int(gl.glGetError())))
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    pbo = gl.glGenBuffers(1)
    gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, pbo)
    gl.glBufferData(gl.GL_PIXEL_UNPACK_BUFFER, _STIPPLE, gl.GL_STATIC_DRAW)
    gl.glColor3f(0.9, 0.7, 0.1)
    gl.glRasterPos2f(-0.9, -0.9)
    t("glBitmap", 16, 8, 0.0, 0.0, 18.0, 2.0, None)
    t("glBitmap", 12, 6, 1.0, 0.0, 14.0, 0.0, ctypes.c_void_p(5))
    t("glBitmap", 64, 64, 0.0, 0.0, 3.0, 3.0, ctypes.c_void_p(8))  # past the end
    out.append(("raster", [float(v) for v in gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)]))
    gl.glMapBuffer(gl.GL_PIXEL_UNPACK_BUFFER, gl.GL_READ_ONLY)
    t("glBitmap", 8, 8, 0.0, 0.0, 3.0, 3.0, None)  # mapped
    t("glPolygonStipple", None)
    gl.glUnmapBuffer(gl.GL_PIXEL_UNPACK_BUFFER)
    out.append(("raster", [float(v) for v in gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)]))
    t("glPolygonStipple", ctypes.c_void_p(40))  # past the end
    t("glPolygonStipple", ctypes.c_void_p(3))
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glColor3f(0.2, 0.8, 0.6)
    gl.glRectf(-0.5, -0.2, 0.8, 0.9)
    gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, 0)
    out.append(("stipple", gl.glGetPolygonStipple().tolist()))
    gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, pbo)  # (the same buffer, 160 bytes)
    t("glGetPolygonStipple", ctypes.c_void_p(8))  # (an int is PyOpenGL's ArgumentError)
    gl.glPixelStorei(gl.GL_PACK_SKIP_ROWS, 1)
    gl.glPixelStorei(gl.GL_PACK_SKIP_PIXELS, 8)  # (whole bytes: see the report on 3)
    t("glGetPolygonStipple", ctypes.c_void_p(0))
    t("glGetPolygonStipple", ctypes.c_void_p(30))  # past the end
    gl.glMapBuffer(gl.GL_PIXEL_PACK_BUFFER, gl.GL_READ_ONLY)
    t("glGetPolygonStipple", None)  # mapped
    gl.glUnmapBuffer(gl.GL_PIXEL_PACK_BUFFER)
    out.append(("packed", gl.glGetBufferSubData(gl.GL_PIXEL_PACK_BUFFER, 0, 160).tolist()))
    gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, 0)  # (the frame is read back after)
    gl.glPixelStorei(gl.GL_PACK_SKIP_ROWS, 0)
    gl.glPixelStorei(gl.GL_PACK_SKIP_PIXELS, 0)
    return out


def _stipple_packs(gl, glu=None):
    """glGetPolygonStipple into a pack buffer under skips that are not whole
    bytes, MSB and LSB first, tight rows: _mesa_pack_bitmap writes each row's
    bytes whole (its first byte's skipped bits zero), so that a row sharing
    a byte with the one before overwrites it."""
    gl.glPolygonStipple(bytes((i * 37 + 11) & 0xFF for i in range(128)))
    pbo = gl.glGenBuffers(1)
    gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, pbo)
    out = []
    for skip, lsb, row_length in ((3, 0, 0), (5, 1, 0), (11, 0, 0), (6, 0, 36), (1, 1, 30)):
        gl.glBufferData(gl.GL_PIXEL_PACK_BUFFER, bytes([0xA5]) * 200, gl.GL_STREAM_READ)
        gl.glPixelStorei(gl.GL_PACK_SKIP_PIXELS, skip)
        gl.glPixelStorei(gl.GL_PACK_LSB_FIRST, lsb)
        gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, row_length)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        gl.glGetPolygonStipple(ctypes.c_void_p(0))
        out.append((skip, lsb, row_length, int(gl.glGetError()),
                    gl.glGetBufferSubData(gl.GL_PIXEL_PACK_BUFFER, 0, 200).tolist()))
    return out


def test_stipple_packed_at_skips_within_a_byte(backend):
    expected = testing.run_mesa(_stipple_packs)
    assert any(v != 0xA5 for *_, data in expected for v in data[:128])
    assert testing.run_fixedfunc(_stipple_packs, backend) == expected


def test_bitmap_and_stipple_from_a_buffer(check, backend):
    expected = testing.run_mesa(_bitmap_stipple)
    assert testing.run_fixedfunc(_bitmap_stipple, backend) == expected
    check(lambda gl, glu: _bitmap_stipple(gl), 32, 32)
