"""Issue 12's rest of the GL 1.x surface, each compared with Mesa through
PyOpenGL: glGetPointerv, the edge flag array drawn, the color index array
and calls on an RGBA visual."""
import ctypes

import numpy as np
import pytest

from fixedfunc import constants as GL_NAMES
from fixedfunc.testing import run_fixedfunc, run_mesa
from geometry import lights_on
from test_arrays import FORMATS, _interleaved_bytes, grid, ortho


def _both(probe):
    """The probe's result on Mesa and on fixedfunc, which must be equal."""
    expected = run_mesa(probe)
    actual = run_fixedfunc(probe)
    assert actual == expected
    return expected


def _address(obj):
    """The address of what a pointer call returned (PyOpenGL may give a
    ctypes array for a list; fixedfunc a numpy array)."""
    if isinstance(obj, np.ndarray):
        return obj.ctypes.data
    return ctypes.addressof(obj)


def _err(gl, fn, *args):
    try:
        fn(*args)
    except gl.GLError as e:
        return int(e.err)
    return 0


# -- 1. glGetPointerv ----------------------------------------------------------------
def test_get_pointer_client_memory():
    """A numpy array of the declared type is kept (its address), a converted
    one or a list is PyOpenGL's copy (the address of what the call returned);
    a pointer never set reads 0.  The return is a numpy.uint64."""
    def probe(gl, glu):
        out = [type(gl.glGetPointerv(gl.GL_COLOR_ARRAY_POINTER)).__name__,
               int(gl.glGetPointerv(gl.GL_COLOR_ARRAY_POINTER))]
        v = np.zeros((4, 3), np.float32)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
        out.append(gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER) == v.ctypes.data)
        r = gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.zeros((4, 3), np.float64))
        out.append(gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER) == _address(r))
        r = gl.glNormalPointer(gl.GL_FLOAT, 0, [[0, 0, 1]] * 3)
        out.append(gl.glGetPointerv(gl.GL_NORMAL_ARRAY_POINTER) == _address(r))
        ip = np.arange(3, dtype=np.float32)
        r = gl.glIndexPointer(gl.GL_FLOAT, 0, ip)
        out += [r is ip, gl.glGetPointerv(gl.GL_INDEX_ARRAY_POINTER) == ip.ctypes.data]
        e = np.array([1, 0, 1], np.uint8)
        out.append(gl.glEdgeFlagPointer(0, e) is e)
        out.append(gl.glGetPointerv(gl.GL_EDGE_FLAG_ARRAY_POINTER) == e.ctypes.data)
        t = np.zeros((3, 2), np.float32)
        gl.glClientActiveTexture(gl.GL_TEXTURE1)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, t)
        out.append(gl.glGetPointerv(gl.GL_TEXTURE_COORD_ARRAY_POINTER) == t.ctypes.data)
        gl.glClientActiveTexture(gl.GL_TEXTURE0)
        out.append(int(gl.glGetPointerv(gl.GL_TEXTURE_COORD_ARRAY_POINTER)))  # unit 0's: none
        fb = gl.glFeedbackBuffer(16, gl.GL_3D)
        out.append(gl.glGetPointerv(gl.GL_FEEDBACK_BUFFER_POINTER) == fb.ctypes.data)
        sb = gl.glSelectBuffer(16)
        out.append(gl.glGetPointerv(gl.GL_SELECTION_BUFFER_POINTER) == sb.ctypes.data)
        return [bool(x) if isinstance(x, np.bool_) else x for x in out]
    result = _both(probe)
    assert result[0] == "uint64" and all(x is True for x in result[2:9])


def test_get_pointer_buffer_offsets_and_errors():
    """With a buffer bound each pointer is its offset (None: 0, an int, a
    c_void_p); a bad pname is GL_INVALID_ENUM; inside glBegin/glEnd
    GL_INVALID_OPERATION (PyOpenGL raises it at glEnd)."""
    def probe(gl, glu):
        b = gl.glGenBuffers(1)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, 64, None, gl.GL_STATIC_DRAW)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, ctypes.c_void_p(4))
        gl.glNormalPointer(gl.GL_FLOAT, 0, 8)
        gl.glColorPointer(4, gl.GL_FLOAT, 0, ctypes.c_void_p(16))
        gl.glColorPointer(4, gl.GL_FLOAT, 0, None)
        gl.glIndexPointer(gl.GL_FLOAT, 0, 12)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, 20)
        gl.glEdgeFlagPointer(0, ctypes.c_void_p(24))
        gl.glFogCoordPointer(gl.GL_FLOAT, 0, 28)
        gl.glSecondaryColorPointer(3, gl.GL_FLOAT, 0, 32)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
        out = [int(gl.glGetPointerv(getattr(gl, "GL_%s_POINTER" % n))) for n in (
            "VERTEX_ARRAY", "NORMAL_ARRAY", "COLOR_ARRAY", "INDEX_ARRAY", "TEXTURE_COORD_ARRAY",
            "EDGE_FLAG_ARRAY", "FOG_COORD_ARRAY", "SECONDARY_COLOR_ARRAY")]
        out += [int(gl.glGetPointerv(gl.GL_FEEDBACK_BUFFER_POINTER)),
                int(gl.glGetPointerv(gl.GL_SELECTION_BUFFER_POINTER))]
        for bad in (gl.GL_VERTEX_ARRAY, 0, gl.GL_VERTEX_ARRAY_STRIDE):
            out.append(_err(gl, gl.glGetPointerv, bad))
        gl.glBegin(gl.GL_POINTS)
        gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER)
        out.append(_err(gl, gl.glEnd))
        out.append(int(gl.glGetError()))
        return out
    assert _both(probe) == [4, 8, 0, 12, 20, 24, 28, 32, 0, 0, 0x500, 0x500, 0x500, 0x502, 0]


# -- 2. the edge flag array, drawn ----------------------------------------------------------
# A fan of polygons: each vertex's flag says whether the edge from it is drawn.
_QUADS = np.array([[-0.8, -0.8], [-0.1, -0.8], [-0.1, -0.1], [-0.8, -0.1],
                   [0.1, 0.1], [0.8, 0.1], [0.8, 0.8], [0.1, 0.8]], np.float32)
_FLAGS = np.array([1, 0, 1, 0, 0, 1, 1, 0], np.uint8)


def _edge_setup(gl, poly_mode):
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, poly_mode))
    gl.glPointSize(3.0)
    gl.glColor3f(1.0, 0.8, 0.2)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, _QUADS)
    gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
    gl.glEdgeFlagPointer(0, _FLAGS)


_EDGE_DRAWS = {
    "arrays_quads": lambda gl: gl.glDrawArrays(gl.GL_QUADS, 0, 8),
    "arrays_polygon": lambda gl: gl.glDrawArrays(gl.GL_POLYGON, 0, 4),
    "arrays_triangles": lambda gl: gl.glDrawArrays(gl.GL_TRIANGLES, 0, 6),
    "elements": lambda gl: gl.glDrawElements(gl.GL_QUADS, 8, gl.GL_UNSIGNED_INT,
                                             np.array([4, 5, 6, 7, 3, 0, 1, 2], np.uint32)),
    "array_element": lambda gl: (gl.glBegin(gl.GL_QUADS),
                                 [gl.glArrayElement(i) for i in (0, 1, 2, 3, 5, 6, 7, 4)],
                                 gl.glEnd()),
    "range_elements": lambda gl: gl.glDrawRangeElements(
        gl.GL_QUADS, 0, 7, 8, gl.GL_UNSIGNED_BYTE, np.array([4, 5, 6, 7, 0, 1, 2, 3], np.uint8)),
    "multi_arrays": lambda gl: gl.glMultiDrawArrays(gl.GL_QUADS, [0, 4], [4, 4], 2),
    "clipped": lambda gl: (gl.glScalef(1.6, 1.6, 1.0), gl.glDrawArrays(gl.GL_QUADS, 0, 8)),
    "buffer": lambda gl: (
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, gl.glGenBuffers(1)),
        gl.glBufferData(gl.GL_ARRAY_BUFFER, 12,
                        np.concatenate([np.zeros(4, np.uint8), _FLAGS[::-1]]), gl.GL_STATIC_DRAW),
        gl.glEdgeFlagPointer(0, ctypes.c_void_p(4)),
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0),
        gl.glDrawArrays(gl.GL_QUADS, 0, 8)),
    # compiled: the flags read at compile time, drawn with the array off
    "list_arrays": lambda gl: _in_list(gl, lambda: gl.glDrawArrays(gl.GL_QUADS, 0, 8)),
    "list_array_element": lambda gl: _in_list(gl, lambda: (
        gl.glBegin(gl.GL_QUADS), [gl.glArrayElement(i) for i in (0, 1, 2, 3, 5, 6, 7, 4)],
        gl.glEnd())),
}


def _in_list(gl, body):
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    body()
    gl.glEndList()
    gl.glDisableClientState(gl.GL_EDGE_FLAG_ARRAY)
    gl.glCallList(lst)


@pytest.mark.parametrize("poly_mode", ["GL_LINE", "GL_POINT"])
@pytest.mark.parametrize("draw", list(_EDGE_DRAWS))
def test_edge_flag_array_drawn(check, poly_mode, draw):
    def scene(gl, glu):
        _edge_setup(gl, poly_mode)
        _EDGE_DRAWS[draw](gl)
    check(scene, 32, 32)


def test_edge_flag_array_stride_and_bool_list(check):
    """A strided edge flag array (every other byte), then a list of Python
    booleans (PyOpenGL's GLboolean conversion); filled polygons ignore them."""
    def scene(gl, glu):
        _edge_setup(gl, "GL_LINE")
        gl.glEdgeFlagPointer(2, np.repeat(_FLAGS[::-1], 2))
        gl.glDrawArrays(gl.GL_QUADS, 0, 4)
        gl.glEdgeFlagPointer(0, [True, False, True, True, False, True, False, True])
        gl.glDrawArrays(gl.GL_QUADS, 4, 4)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        gl.glTranslatef(0.1, 0.0, 0.0)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    check(scene, 32, 32)


def test_edge_flag_array_state():
    """glArrayElement outside glBegin/glEnd sets GL_EDGE_FLAG from the array;
    the enable and stride queries; Mesa's errors (a negative stride)."""
    def probe(gl, glu):
        gl.glEdgeFlagPointer(1, np.array([0, 1], np.uint8))
        gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
        out = [bool(gl.glIsEnabled(gl.GL_EDGE_FLAG_ARRAY)),
               int(gl.glGetIntegerv(gl.GL_EDGE_FLAG_ARRAY_STRIDE))]
        gl.glArrayElement(0)
        out.append(bool(gl.glGetBooleanv(gl.GL_EDGE_FLAG)))
        gl.glArrayElement(1)
        out.append(bool(gl.glGetBooleanv(gl.GL_EDGE_FLAG)))
        # (the stride after the refused call is not compared: Mesa reads -1
        # there for every pointer call, fixedfunc keeps the old one)
        out.append(_err(gl, gl.glEdgeFlagPointer, -1, np.zeros(2, np.uint8)))
        return out
    assert _both(probe) == [True, 1, False, True, 0x501]


# -- 4. color index on an RGBA visual -----------------------------------------------------------
def test_index_array_state():
    """glIndexPointer: its checks, type and stride queries, the typed helper
    forms; glArrayElement sets GL_CURRENT_INDEX from it (inside glBegin/glEnd
    too), as Mesa's vbo does."""
    def probe(gl, glu):
        out = [int(gl.glGetIntegerv(gl.GL_INDEX_ARRAY_TYPE)),
               bool(gl.glIsEnabled(gl.GL_INDEX_ARRAY))]
        gl.glIndexPointer(gl.GL_SHORT, 4, np.array([3, 0, 7, 0, 11, 0], np.int16))
        gl.glEnableClientState(gl.GL_INDEX_ARRAY)
        out += [int(gl.glGetIntegerv(gl.GL_INDEX_ARRAY_TYPE)),
                int(gl.glGetIntegerv(gl.GL_INDEX_ARRAY_STRIDE)),
                bool(gl.glGetBooleanv(gl.GL_INDEX_ARRAY))]
        gl.glArrayElement(1)
        out.append(float(gl.glGetFloatv(gl.GL_CURRENT_INDEX)))
        gl.glBegin(gl.GL_POINTS)
        gl.glArrayElement(2)
        gl.glEnd()
        out.append(float(gl.glGetFloatv(gl.GL_CURRENT_INDEX)))
        out.append(_err(gl, gl.glIndexPointer, gl.GL_BYTE, 0, np.zeros(2, np.int8)))
        out.append(int(gl.glGetIntegerv(gl.GL_INDEX_ARRAY_TYPE)))
        for form, t in (("ub", np.uint8), ("s", np.int16), ("i", np.int32), ("f", np.float32),
                        ("d", np.float64), ("b", np.int8)):
            getattr(gl, "glIndexPointer" + form)(np.array([5, 9], t))
            gl.glArrayElement(1)
            out += [int(gl.glGetIntegerv(gl.GL_INDEX_ARRAY_TYPE)),
                    float(gl.glGetFloatv(gl.GL_CURRENT_INDEX))]
        return out
    result = _both(probe)
    assert result[:7] == [0x1406, False, 0x1402, 4, True, 7.0, 11.0]


def test_index_and_edge_arrays_in_lists():
    """glArrayElement compiled into a list: the color index and edge flag
    arrays' values become current when it runs, as Mesa's vbo_save; compiled
    glDrawArrays leaves both as they were."""
    def probe(gl, glu):
        _edge_setup(gl, "GL_LINE")
        gl.glIndexPointer(gl.GL_FLOAT, 0, np.arange(8, dtype=np.float32) + 2)
        gl.glEnableClientState(gl.GL_INDEX_ARRAY)
        gl.glEdgeFlag(gl.GL_FALSE)
        gl.glIndexf(0.5)
        arrays = gl.glGenLists(2)
        gl.glNewList(arrays, gl.GL_COMPILE)
        gl.glDrawArrays(gl.GL_QUADS, 0, 8)
        gl.glEndList()
        gl.glCallList(arrays)
        out = [bool(gl.glGetBooleanv(gl.GL_EDGE_FLAG)), float(gl.glGetFloatv(gl.GL_CURRENT_INDEX))]
        gl.glNewList(arrays + 1, gl.GL_COMPILE)
        gl.glBegin(gl.GL_POINTS)
        gl.glArrayElement(5)
        gl.glArrayElement(6)
        gl.glEnd()
        gl.glEndList()
        out += [bool(gl.glGetBooleanv(gl.GL_EDGE_FLAG)), float(gl.glGetFloatv(gl.GL_CURRENT_INDEX))]
        gl.glCallList(arrays + 1)
        out += [bool(gl.glGetBooleanv(gl.GL_EDGE_FLAG)), float(gl.glGetFloatv(gl.GL_CURRENT_INDEX))]
        return out
    assert _both(probe) == [False, 0.5, False, 0.5, True, 8.0]


def test_index_calls_rgba():
    """The color index calls on an RGBA visual: accepted, kept for glGet and
    display lists, nothing drawn differently; the visual's index queries."""
    def probe(gl, glu):
        out = [bool(gl.glGetBooleanv(gl.GL_INDEX_MODE)), bool(gl.glGetBooleanv(gl.GL_RGBA_MODE)),
               int(gl.glGetIntegerv(gl.GL_INDEX_BITS)),
               float(gl.glGetFloatv(gl.GL_CURRENT_RASTER_INDEX)),
               float(gl.glGetFloatv(gl.GL_CURRENT_INDEX)),
               int(gl.glGetIntegerv(gl.GL_INDEX_WRITEMASK)),
               int(gl.glGetIntegerv(gl.GL_INDEX_CLEAR_VALUE))]
        for name, v in (("glIndexs", 3), ("glIndexi", 4), ("glIndexf", 5.5), ("glIndexd", 6.25),
                        ("glIndexub", 7), ("glIndexsv", [8]), ("glIndexiv", [9]),
                        ("glIndexfv", [10.5]), ("glIndexdv", [11.75]), ("glIndexubv", [12])):
            getattr(gl, name)(v)
            out.append(float(gl.glGetFloatv(gl.GL_CURRENT_INDEX)))
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glIndexf(21.0)
        gl.glIndexMask(0x5A)
        gl.glClearIndex(3.0)
        gl.glEndList()
        out += [float(gl.glGetFloatv(gl.GL_CURRENT_INDEX)),
                int(gl.glGetIntegerv(gl.GL_INDEX_WRITEMASK))]
        gl.glCallList(lst)
        out += [float(gl.glGetFloatv(gl.GL_CURRENT_INDEX)),
                int(gl.glGetIntegerv(gl.GL_INDEX_WRITEMASK)),
                int(gl.glGetIntegerv(gl.GL_INDEX_CLEAR_VALUE))]
        gl.glRasterPos2f(0.0, 0.0)
        out.append(float(gl.glGetFloatv(gl.GL_CURRENT_RASTER_INDEX)))
        return out
    expected, actual = run_mesa(probe), run_fixedfunc(probe)
    # Mesa's list replays glClearIndex with the bits of its float argument
    # (dlist.c OPCODE_CLEAR_INDEX: (GLfloat) n[1].ui of the n[1].f saved): a
    # Mesa bug (README's deviations); fixedfunc keeps the index, as GL says.
    assert expected[-2] == int(np.float32(3.0).view(np.uint32)) and actual[-2] == 3
    del expected[-2], actual[-2]
    assert actual == expected
    assert actual[:2] == [False, True] and actual[-3:-1] == [21.0, 0x5A]


def test_index_array_and_calls_draw_nothing_different(check):
    """An enabled index array and the index calls leave an RGBA frame as it is."""
    def scene(gl, glu):
        gl.glIndexMask(0)
        gl.glClearIndex(9.0)
        gl.glClearColor(0.1, 0.2, 0.3, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_INDEX_ARRAY)
        gl.glIndexPointer(gl.GL_FLOAT, 0, np.arange(8, dtype=np.float32))
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, _QUADS)
        gl.glColor3f(0.9, 0.4, 0.1)
        gl.glIndexf(4.0)
        gl.glDrawArrays(gl.GL_QUADS, 0, 8)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glIndexi(2)
        gl.glArrayElement(0)
        gl.glArrayElement(1)
        gl.glArrayElement(6)
        gl.glEnd()
    check(scene, 32, 32)


# -- 3. glInterleavedArrays: the 14 formats with a stride, from a buffer ----------------------
@pytest.mark.parametrize("fmt", FORMATS)
def test_interleaved_stride_and_buffer(check, fmt):
    """Each format (tests/test_arrays.py draws them tightly packed from client
    memory) with 8 bytes of padding per record, from client memory and from
    a GL_ARRAY_BUFFER at an offset; the frame against Mesa's."""
    from fixedfunc.arrays import interleaved_layout
    verts = grid()
    raw = _interleaved_bytes(fmt, verts)
    record = len(raw) // len(verts)
    assert record == interleaved_layout(int(GL_NAMES.CONSTANTS[fmt]))[1]
    padded = b"".join(raw[i * record:(i + 1) * record] + b"\x55" * 8 for i in range(len(verts)))
    half = len(verts) // 2

    def scene(gl, glu):
        ortho(gl)
        lights_on(gl, 0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(0.8, 0.8, 0.8)
        gl.glInterleavedArrays(getattr(gl, fmt), record + 8, padded)
        gl.glDrawArrays(gl.GL_QUADS, 0, half)
        buf = gl.glGenBuffers(1)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, buf)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, len(padded) + 12, b"\0" * 12 + padded,
                        gl.GL_STATIC_DRAW)
        gl.glInterleavedArrays(getattr(gl, fmt), record + 8, ctypes.c_void_p(12))
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
        gl.glDrawArrays(gl.GL_QUADS, half, len(verts) - half)
    check(scene, 32, 32)


# -- 5. what fixedfunc still lacks of PyOpenGL's GL 1.0-2.1 and GLU --------------------------
# README "What is still absent" lists these, grouped, with the reasons.  A
# name that goes missing fails this test; so does one that is added (drop
# it from here and from the README).  ARB_imaging's functions are null
# functions, as PyOpenGL gives them on Mesa 22.3 (test_imaging_as_on_mesa).
def _imaging_functions():
    """ARB_imaging's functions, from PyOpenGL's OpenGL.GL.ARB.imaging (less the
    two that GL 1.4 made core: glBlendColor, glBlendEquation)."""
    import OpenGL.GL.ARB.imaging as imaging
    return frozenset(n for n in dir(imaging) if n.startswith("gl") and not n.startswith("glInit")
                     and callable(getattr(imaging, n))) - {"glBlendColor", "glBlendEquation"}


IMAGING = _imaging_functions()
ABSENT_GL = set()
ABSENT_GLU = set()


def _pyopengl_names():
    """PyOpenGL's own lists: the functions of OpenGL.GL.VERSION.GL_1_0 ...
    GL_2_1, and OpenGL.GLU's (its submodules left out)."""
    import importlib
    import types
    gl_names = set()
    for v in ("1_0", "1_1", "1_2", "1_3", "1_4", "1_5", "2_0", "2_1"):
        mod = importlib.import_module("OpenGL.GL.VERSION.GL_" + v)
        gl_names |= {n for n in dir(mod) if n.startswith("gl") and callable(getattr(mod, n))}
    import OpenGL.GLU as GLU
    glu_names = {n for n in dir(GLU) if n.startswith("glu")
                 and not isinstance(getattr(GLU, n), types.ModuleType)}
    return gl_names, glu_names


def test_what_is_still_absent(tmp_path):
    """``fixedfunc check`` over a program importing every one of those names
    reports exactly the pinned absences."""
    from fixedfunc import check
    gl_names, glu_names = _pyopengl_names()
    assert len(gl_names) > 550 and len(glu_names) > 50  # (PyOpenGL's lists, not empty ones)
    script = tmp_path / "everything.py"
    script.write_text("from OpenGL.GL import (%s)\nfrom OpenGL.GLU import (%s)\n" % (
        ", ".join(sorted(gl_names)), ", ".join(sorted(glu_names))))
    missing = check.analyse(str(script))
    assert set(missing) <= {"OpenGL.GL", "OpenGL.GLU"}
    assert set(missing.get("OpenGL.GL", ())) == ABSENT_GL
    assert set(missing.get("OpenGL.GLU", ())) == ABSENT_GLU


def test_imaging_as_on_mesa():
    """ARB_imaging on Mesa 22.3 (no GL_ARB_imaging): every function false under
    bool() and a NullFunctionError with PyOpenGL's words when called (also
    through OpenGL.GL.ARB.imaging), and each of its enums, in the calls that
    take a cap, a target or a query, gives Mesa's error."""
    import OpenGL.GL.ARB.imaging as ARB_IMAGING
    from fixedfunc import gl

    enums = sorted(n for n in dir(ARB_IMAGING) if n.startswith("GL_")
                   and isinstance(getattr(ARB_IMAGING, n), int)
                   and n in {"GL_COLOR_TABLE", "GL_CONVOLUTION_1D", "GL_CONVOLUTION_2D",
                             "GL_SEPARABLE_2D", "GL_HISTOGRAM", "GL_MINMAX",
                             "GL_POST_CONVOLUTION_COLOR_TABLE",
                             "GL_POST_COLOR_MATRIX_COLOR_TABLE", "GL_COLOR_MATRIX",
                             "GL_MAX_CONVOLUTION_WIDTH", "GL_COLOR_MATRIX_STACK_DEPTH",
                             "GL_POST_CONVOLUTION_RED_SCALE", "GL_HISTOGRAM_WIDTH"})

    def probe(g, glu):
        out = []
        for name in IMAGING:
            fn = getattr(g, name)
            try:
                fn(*([0] * 12))
                out.append((name, bool(fn), "no error"))
            except Exception as exc:  # noqa: BLE001 (PyOpenGL's NullFunctionError, or ours)
                out.append((name, bool(fn), type(exc).__name__, str(exc)))
        for name in enums:
            value = getattr(g, name)
            assert int(value) == int(getattr(ARB_IMAGING, name))
            row = [name]
            g.glGetError()
            for call in (lambda: g.glEnable(value), lambda: g.glIsEnabled(value),
                         lambda: g.glGetIntegerv(value), lambda: g.glTexParameteri(value, 0x2801, 0x2600)):
                try:
                    call()
                    row.append(g.glGetError())
                except Exception as exc:  # noqa: BLE001 checking on: the GLError's code
                    row.append(getattr(exc, "err", type(exc).__name__))
            out.append(tuple(row))
        return out

    expected, actual = run_mesa(probe), run_fixedfunc(probe)
    n = len(IMAGING)
    assert actual[n:] == expected[n:] and len(enums) == 13
    # PyOpenGL converts some arguments before it finds the function null (an
    # image argument of 0 is a KeyError there): those rows compare bool() only
    null = [i for i, r in enumerate(expected[:n]) if r[2] == "NullFunctionError"]
    assert len(null) >= 20
    assert [actual[i] for i in null] == [expected[i] for i in null]
    assert [r[:2] for r in actual[:n]] == [r[:2] for r in expected[:n]] == \
        [(name, False) for name in IMAGING]
    assert not gl.glHistogram and gl.glHistogram.__name__ == "glHistogram"


def test_version_checks_as_mesa():
    """PyOpenGL's glInitGl<NN>VERSION / glInitImagingARB, as on Mesa."""
    def probe(gl, glu):
        import OpenGL.GL as G
        return [bool(getattr(G, "glInitGl%sVERSION" % v)()) for v in
                ("10", "11", "12", "13", "14", "15", "20", "21")] + [bool(G.glInitImagingARB())]
    expected = run_mesa(probe)
    from fixedfunc import gl
    assert [bool(getattr(gl, "glInitGl%sVERSION" % v)()) for v in
            ("10", "11", "12", "13", "14", "15", "20", "21")] + [bool(gl.glInitImagingARB())] \
        == expected == [True] * 8 + [False]


def test_glu_strings_and_unproject4():
    """gluGetString, gluCheckExtension and gluUnProject4 as libGLU answers them
    through PyOpenGL (the results, the failures)."""
    def probe(gl, glu):
        G = glu  # (OpenGL.GLU on Mesa, fixedfunc.glu here)
        out = [G.gluGetString(G.GLU_VERSION), G.gluGetString(G.GLU_EXTENSIONS),
               G.gluGetString(0), G.gluGetString(G.GLU_VERSION + 2)]
        ext = G.gluGetString(G.GLU_EXTENSIONS)
        out += [int(G.gluCheckExtension(n, s)) for n, s in (
            (b"GLU_EXT_nurbs_tessellator", ext), (b"GLU_EXT_object_space_tess", ext),
            (b"GLU_EXT", ext), (b"GLU_EXT", b"GLU_EXT_foo  GLU_EXT"), ("GLU_EXT", "GLU_EXT"),
            (b"", b"a b"), (b"a b", b"a b"))]
        m = [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, 0, 0, 1]
        p = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, -1, 0, 0, -0.2, 0]  # a perspective-like matrix
        out.append([round(v, 12) for v in G.gluUnProject4(10, 20, 0.25, 0.5, m, p,
                                                           [2, 4, 64, 32], 0.1, 0.9)])
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadMatrixf(p)
        gl.glViewport(1, 2, 30, 40)
        out.append([round(v, 6) for v in G.gluUnProject4(7, 9, 0.5, 2.0)])
        for args in ((10, 20, 0.5, 1.0, [0] * 16, m, [0, 0, 64, 64], 0.0, 1.0),):
            try:
                G.gluUnProject4(*args)
                out.append("none")
            except ValueError as e:
                out.append(str(e))
        return out
    result = _both(probe)
    assert result[:3] == [b"1.3", b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess ", None]
    assert result[-1] == "Projection failed!"


def test_index_and_edge_arrays_buffers_and_client_stack():
    """The index and edge flag arrays' GL_*_ARRAY_BUFFER_BINDING, an int
    offset to glEdgeFlagPointer (PyOpenGL's ctypes.ArgumentError; None is
    offset 0), glPush/PopClientAttrib of both, and a deleted buffer's
    arrays (binding 0, the offset kept), as Mesa."""
    def probe(gl, glu):
        out = []
        b = gl.glGenBuffers(1)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, 64, None, gl.GL_STATIC_DRAW)
        gl.glIndexPointer(gl.GL_FLOAT, 0, 12)
        gl.glEdgeFlagPointer(0, ctypes.c_void_p(4))
        out += [int(gl.glGetIntegerv(gl.GL_INDEX_ARRAY_BUFFER_BINDING)),
                int(gl.glGetIntegerv(gl.GL_EDGE_FLAG_ARRAY_BUFFER_BINDING))]
        for arg in (None, 8):
            try:
                gl.glEdgeFlagPointer(0, arg)
                out.append(int(gl.glGetPointerv(gl.GL_EDGE_FLAG_ARRAY_POINTER)))
            except ctypes.ArgumentError:
                out.append("ArgumentError")
        gl.glEdgeFlagPointer(0, ctypes.c_void_p(4))
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
        gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
        gl.glEnableClientState(gl.GL_INDEX_ARRAY)
        gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
        gl.glIndexPointer(gl.GL_SHORT, 6, np.zeros(8, np.int16))
        gl.glEdgeFlagPointer(3, np.zeros(8, np.uint8))
        out += [int(gl.glGetIntegerv(gl.GL_INDEX_ARRAY_BUFFER_BINDING)),
                int(gl.glGetIntegerv(gl.GL_INDEX_ARRAY_STRIDE))]
        gl.glPopClientAttrib()
        out += [bool(gl.glIsEnabled(gl.GL_INDEX_ARRAY)),
                bool(gl.glIsEnabled(gl.GL_EDGE_FLAG_ARRAY)),
                int(gl.glGetIntegerv(gl.GL_INDEX_ARRAY_TYPE)),
                int(gl.glGetIntegerv(gl.GL_INDEX_ARRAY_STRIDE)),
                int(gl.glGetIntegerv(gl.GL_EDGE_FLAG_ARRAY_STRIDE)),
                int(gl.glGetPointerv(gl.GL_INDEX_ARRAY_POINTER)),
                int(gl.glGetIntegerv(gl.GL_INDEX_ARRAY_BUFFER_BINDING)),
                int(gl.glGetIntegerv(gl.GL_EDGE_FLAG_ARRAY_BUFFER_BINDING))]
        gl.glDeleteBuffers(1, [b])
        out += [int(gl.glGetIntegerv(gl.GL_INDEX_ARRAY_BUFFER_BINDING)),
                int(gl.glGetPointerv(gl.GL_INDEX_ARRAY_POINTER)),
                int(gl.glGetPointerv(gl.GL_EDGE_FLAG_ARRAY_POINTER))]
        return out
    assert _both(probe) == [1, 1, 0, "ArgumentError", 0, 6, False, False, 0x1406, 0, 0, 12,
                            1, 1, 0, 12, 4]


def test_edge_flag_array_feedback_is_mesas_bug():
    """GL_FEEDBACK of GL_LINE quads with the edge flag array: Mesa 22.3 reads
    the flags as 0 there (README's deviations, as for glEdgeFlag) and gives
    nothing; fixedfunc the edges whose flag is set, as GL says."""
    def probe(gl, glu):
        _edge_setup(gl, "GL_LINE")
        fb = gl.glFeedbackBuffer(200, gl.GL_2D)
        gl.glRenderMode(gl.GL_FEEDBACK)
        gl.glDrawArrays(gl.GL_QUADS, 0, 4)
        records = gl.glRenderMode(gl.GL_RENDER)  # (PyOpenGL's parsed records)
        return [(int(r[0]), [tuple(round(float(c), 4) for c in v.vertex) for v in r[1:]])
                for r in records]
    assert run_mesa(probe) == []
    # _FLAGS[:4] = 1, 0, 1, 0: the edges from vertices 0 and 2 (a 16 x 16
    # viewport), the first after a GL_LINE_RESET_TOKEN.
    assert run_fixedfunc(probe) == [(0x0707, [(1.6, 1.6), (7.2, 1.6)]),
                                    (0x0702, [(7.2, 7.2), (1.6, 7.2)])]


# -- GLSL 1.20's non-square matrix uniforms ---------------------------------------------------
_NONSQUARE = [(2, 3), (2, 4), (3, 2), (3, 4), (4, 2), (4, 3)]


def _nonsquare_program(gl, cols, rows):
    from test_glsl import _program
    vec = {2: "vec2", 3: "vec3", 4: "vec4"}
    pad = {2: "m * v, 0.0, 1.0", 3: "m * v, 1.0", 4: "m * v"}[rows]
    fs = ("#version 120\nuniform mat%dx%d m;\nuniform %s v;\n"
          "void main() { gl_FragColor = clamp(vec4(%s), 0.0, 1.0); }\n"
          % (cols, rows, vec[cols], pad))
    return _program(gl, fs=fs)


@pytest.mark.parametrize("shape", _NONSQUARE, ids=["%dx%d" % s for s in _NONSQUARE])
def test_nonsquare_matrix_uniforms(check, shape):
    """glUniformMatrix{C}x{R}fv, as given and transposed, read by a GLSL 1.20
    fragment shader: the frame against Mesa's."""
    cols, rows = shape
    values = (np.arange(cols * rows, dtype=np.float32) + 1) / (cols * rows * 1.5)

    def scene(gl, glu):
        prog = _nonsquare_program(gl, cols, rows)
        gl.glUseProgram(prog)
        setter = getattr(gl, "glUniformMatrix%dx%dfv" % shape)
        getattr(gl, "glUniform%dfv" % cols)(gl.glGetUniformLocation(prog, "v"), 1,
                                            np.linspace(0.3, 0.9, cols).astype(np.float32))
        setter(gl.glGetUniformLocation(prog, "m"), 1, gl.GL_FALSE, values)
        gl.glRectf(-1, -1, 0, 1)
        setter(gl.glGetUniformLocation(prog, "m"), 1, gl.GL_TRUE, values[::-1].copy())
        gl.glRectf(0, -1, 1, 1)
    check(scene, 16, 16)


def test_nonsquare_matrix_uniform_state():
    """glGetUniformfv of a mat2x3 and mat4x3 (column by column), transposed
    input, and GL_INVALID_OPERATION for a size that is not the uniform's."""
    def probe(gl, glu):
        out = []
        for cols, rows in ((2, 3), (4, 3)):
            prog = _nonsquare_program(gl, cols, rows)
            gl.glUseProgram(prog)
            loc = gl.glGetUniformLocation(prog, "m")
            vals = np.arange(cols * rows, dtype=np.float32)
            getattr(gl, "glUniformMatrix%dx%dfv" % (cols, rows))(loc, 1, gl.GL_TRUE, vals)
            params = np.zeros(16, np.float32)
            gl.glGetUniformfv(prog, loc, params)
            out.append([float(x) for x in params[:cols * rows]])
            out.append(_err(gl, getattr(gl, "glUniformMatrix%dx%dfv" % (rows, cols)), loc, 1,
                            gl.GL_FALSE, vals))
            out.append(_err(gl, gl.glUniformMatrix3fv, loc, 1, gl.GL_FALSE, np.zeros(9)))
        gl.glUseProgram(0)
        return out
    result = _both(probe)
    assert result[0] == [0.0, 2.0, 4.0, 1.0, 3.0, 5.0] and result[1] == 0x502
