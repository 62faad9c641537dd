"""Client vertex arrays against Mesa: every legal size, type and stride."""
import numpy as np
import pytest

import fixedfunc
from fixedfunc import testing

from geometry import lights_on
from test_queries import _snapshot, assert_same_values

ORTHO = 16.0  # integer vertex types draw in a 0..16 grid


def ortho(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, ORTHO, 0, ORTHO, -ORTHO, ORTHO)
    gl.glMatrixMode(gl.GL_MODELVIEW)


def grid(n=4):
    """Quads covering the 16 x 16 grid: (n*n*4, 3) integer-valued floats."""
    out = []
    step = ORTHO / n
    for i in range(n):
        for j in range(n):
            x, y = i * step + 1, j * step + 1
            out += [(x, y, i - j), (x + step - 2, y, i), (x + step - 2, y + step - 2, j),
                    (x, y + step - 2, 0)]
    return np.array(out, np.float64)


def colors_for(n, type_):
    """n varied colors in the full range of ``type_``."""
    rng = np.random.default_rng(7)
    unit = rng.random((n, 4)) * 0.8 + 0.2
    info = {"GL_UNSIGNED_BYTE": 255, "GL_UNSIGNED_SHORT": 65535, "GL_UNSIGNED_INT": 2 ** 32 - 1,
            "GL_BYTE": 127, "GL_SHORT": 32767, "GL_INT": 2 ** 31 - 1}
    if type_ in info:
        return unit * info[type_]
    return unit


DTYPE = {"GL_BYTE": np.int8, "GL_UNSIGNED_BYTE": np.uint8, "GL_SHORT": np.int16,
         "GL_UNSIGNED_SHORT": np.uint16, "GL_INT": np.int32, "GL_UNSIGNED_INT": np.uint32,
         "GL_FLOAT": np.float32, "GL_DOUBLE": np.float64}


@pytest.mark.parametrize("size", [2, 3, 4])
@pytest.mark.parametrize("type_", ["GL_SHORT", "GL_INT", "GL_FLOAT", "GL_DOUBLE"])
def test_vertex_pointer(check, size, type_):
    verts = grid()
    if size == 4:
        verts = np.hstack([verts * 2, np.full((len(verts), 1), 2.0)])  # w = 2 halves them
    data = verts[:, :size].astype(DTYPE[type_])

    def scene(gl, glu):
        ortho(gl)
        gl.glColor3f(0.9, 0.6, 0.2)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(size, getattr(gl, type_), 0, data)
        gl.glDrawArrays(gl.GL_QUADS, 0, len(data))
    check(scene)


@pytest.mark.parametrize("size", [3, 4])
@pytest.mark.parametrize("type_", list(DTYPE))
def test_color_pointer(check, size, type_):
    verts = grid().astype(np.float32)
    colors = colors_for(len(verts), type_)[:, :size].astype(DTYPE[type_])

    def scene(gl, glu):
        ortho(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
        gl.glColorPointer(size, getattr(gl, type_), 0, colors)
        gl.glDrawArrays(gl.GL_QUADS, 0, len(verts))
    check(scene)


@pytest.mark.parametrize("type_", ["GL_BYTE", "GL_SHORT", "GL_INT", "GL_FLOAT", "GL_DOUBLE"])
def test_normal_pointer(check, type_):
    verts = grid().astype(np.float32)
    rng = np.random.default_rng(3)
    normals = rng.random((len(verts), 3)) * 1.6 - 0.8
    normals[:, 2] = 0.9
    scale = {"GL_BYTE": 127, "GL_SHORT": 32767, "GL_INT": 2 ** 31 - 1}.get(type_, 1)
    data = (normals * scale).astype(DTYPE[type_])

    def scene(gl, glu):
        ortho(gl)
        lights_on(gl, 0)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
        gl.glNormalPointer(getattr(gl, type_), 0, data)
        gl.glDrawArrays(gl.GL_QUADS, 0, len(verts))
    check(scene)


def _interleaved_record():
    """A float32 record of 12: position 3, pad 1, normal 3, color 4, pad 1."""
    verts = grid().astype(np.float32)
    n = len(verts)
    rec = np.zeros((n, 12), np.float32)
    rec[:, 0:3] = verts
    rec[:, 4:7] = (0.2, 0.3, 0.9)
    rec[:, 7:11] = colors_for(n, "GL_FLOAT")
    return rec


@pytest.mark.parametrize("lit", [False, True])
def test_strided_arrays_share_one_buffer(check, lit):
    rec = _interleaved_record()

    def scene(gl, glu):
        ortho(gl)
        if lit:
            lights_on(gl, 0)
            gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        flat = rec.reshape(-1)  # pointers into one buffer, as C would pass them
        gl.glVertexPointer(3, gl.GL_FLOAT, 48, flat)
        gl.glNormalPointer(gl.GL_FLOAT, 48, flat[4:])
        gl.glColorPointer(4, gl.GL_FLOAT, 48, flat[7:])
        gl.glDrawArrays(gl.GL_QUADS, 0, len(rec))
    check(scene)


def test_strided_mixed_types_from_bytes(check):
    """Positions as shorts and colors as bytes in one raw byte buffer."""
    verts = grid().astype(np.int16)
    n = len(verts)
    record = np.zeros(n, dtype=[("pos", np.int16, 3), ("pad", np.int16), ("rgba", np.uint8, 4)])
    record["pos"] = verts
    record["rgba"] = colors_for(n, "GL_UNSIGNED_BYTE").astype(np.uint8)
    raw = record.tobytes()

    def scene(gl, glu):
        ortho(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_SHORT, 12, raw)
        gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 12, raw[8:])
        gl.glDrawArrays(gl.GL_QUADS, 0, n)
    check(scene)


FORMATS = ["GL_V2F", "GL_V3F", "GL_C4UB_V2F", "GL_C4UB_V3F", "GL_C3F_V3F", "GL_N3F_V3F",
           "GL_C4F_N3F_V3F", "GL_T2F_V3F", "GL_T4F_V4F", "GL_T2F_C4UB_V3F", "GL_T2F_C3F_V3F",
           "GL_T2F_N3F_V3F", "GL_T2F_C4F_N3F_V3F", "GL_T4F_C4F_N3F_V4F"]


def _interleaved_bytes(fmt, verts):
    """Build the records of ``fmt`` for ``verts``, field by field."""
    name = fmt[3:]
    parts = name.split("_")
    n = len(verts)
    rng = np.random.default_rng(11)
    fields = []
    for part in parts:
        count, kind = int(part[1]), part[2:]
        if part[0] == "T":
            fields.append(rng.random((n, count)).astype(np.float32))
        elif part[0] == "C":
            c = colors_for(n, "GL_UNSIGNED_BYTE" if kind == "UB" else "GL_FLOAT")[:, :count]
            fields.append(c.astype(np.uint8 if kind == "UB" else np.float32))
        elif part[0] == "N":
            nrm = rng.random((n, 3)).astype(np.float32) - 0.5
            nrm[:, 2] = 0.9
            fields.append(nrm)
        else:
            v = verts[:, :count].astype(np.float32) if count < 4 else \
                np.hstack([verts, np.ones((n, 1))]).astype(np.float32)
            fields.append(v)
    return b"".join(b"".join(f[i].tobytes() for f in fields) for i in range(n))


@pytest.mark.parametrize("fmt", FORMATS)
def test_interleaved_arrays(check, fmt):
    verts = grid()
    raw = _interleaved_bytes(fmt, verts)

    def scene(gl, glu):
        ortho(gl)
        lights_on(gl, 0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(0.8, 0.8, 0.8)
        gl.glEnableClientState(gl.GL_INDEX_ARRAY)  # glInterleavedArrays turns it off
        gl.glInterleavedArrays(getattr(gl, fmt), 0, raw)
        gl.glDrawArrays(gl.GL_QUADS, 0, len(verts))
    check(scene)


@pytest.mark.parametrize("type_", ["GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT"])
@pytest.mark.parametrize("flat", [False, True])
def test_draw_elements(check, type_, flat):
    verts = grid(3).astype(np.float32)
    colors = colors_for(len(verts), "GL_FLOAT").astype(np.float32)
    indices = np.array([0, 1, 2, 0, 2, 3, 5, 9, 13, 22, 20, 21, 30, 31, 34, 35, 14, 7],
                       DTYPE[type_])

    def scene(gl, glu):
        ortho(gl)
        gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
        gl.glColorPointer(4, gl.GL_FLOAT, 0, colors)
        gl.glDrawElements(gl.GL_TRIANGLES, len(indices), getattr(gl, type_), indices)
        gl.glTranslatef(0.5, 0.5, 0.0)
        gl.glDrawElements(gl.GL_LINE_LOOP, 6, getattr(gl, type_), indices[6:])
    check(scene)


@pytest.mark.parametrize("mode", ["GL_POINTS", "GL_LINE_STRIP", "GL_TRIANGLE_STRIP",
                                  "GL_TRIANGLE_FAN", "GL_QUAD_STRIP", "GL_POLYGON"])
def test_draw_arrays_modes_and_first(check, mode):
    rng = np.random.default_rng(5)
    verts = (rng.random((20, 2)) * ORTHO).astype(np.float32)
    colors = rng.random((20, 3)).astype(np.float32)

    def scene(gl, glu):
        ortho(gl)
        gl.glPointSize(3)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, verts)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, colors)
        gl.glDrawArrays(getattr(gl, mode), 3, 11)
    check(scene)


def test_pyopengl_helper_forms(check):
    verts = grid().astype(np.float32)
    colors = colors_for(len(verts), "GL_UNSIGNED_BYTE").astype(np.uint8)[:, :3]
    normals = np.tile(np.array([[0.2, 0.3, 1.0]]), (len(verts), 1))

    def scene(gl, glu):
        ortho(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointerf(verts)
        gl.glColorPointerub(colors)
        gl.glNormalPointerd(normals)
        gl.glDrawArrays(gl.GL_QUADS, 0, 32)
        gl.glVertexPointerd(verts.astype(np.float64) + 0.5)
        gl.glDrawElementsui(gl.GL_QUADS, np.arange(32, 64, dtype=np.uint32))
        gl.glDrawElementsus(gl.GL_POINTS, [0, 5, 9])
        gl.glDrawElementsub(gl.GL_LINES, np.array([1, 40, 2, 50], np.uint8))
    check(scene)


def test_array_element_inside_begin_end(check):
    verts = grid().astype(np.float32)
    colors = colors_for(len(verts), "GL_FLOAT").astype(np.float32)

    def scene(gl, glu):
        ortho(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
        gl.glColorPointer(4, gl.GL_FLOAT, 0, colors)
        gl.glBegin(gl.GL_TRIANGLES)
        for i in (0, 1, 2, 8, 9, 10, 40, 41, 42):
            gl.glArrayElement(i)
        gl.glEnd()
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glColor3f(1, 1, 1)
        gl.glBegin(gl.GL_LINE_LOOP)  # color from glColor: its array is off
        for i in (20, 21, 22, 23):
            gl.glArrayElement(i)
        gl.glEnd()
    check(scene)


def test_multi_draw_arrays(check):
    verts = grid().astype(np.float32)

    def scene(gl, glu):
        ortho(gl)
        gl.glColor3f(0.3, 0.9, 0.5)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
        gl.glMultiDrawArrays(gl.GL_QUADS, [0, 12, 40], [8, 4, 16], 3)
    check(scene)


def test_arrays_ignored_without_the_vertex_array(check):
    verts = grid().astype(np.float32)

    def scene(gl, glu):
        ortho(gl)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, verts / ORTHO)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
        gl.glDrawArrays(gl.GL_QUADS, 0, 16)  # the vertex array is off: nothing
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDrawArrays(gl.GL_QUADS, 16, 16)
    check(scene)


def test_changing_the_array_after_the_pointer_call(check):
    """Client arrays are read at draw time, not at glVertexPointer time."""
    def scene(gl, glu):
        verts = grid().astype(np.float32)
        ortho(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
        verts[:, 0] *= 0.5
        gl.glDrawArrays(gl.GL_QUADS, 0, len(verts))
    check(scene)


ARRAY_PNAMES = ["GL_VERTEX_ARRAY", "GL_VERTEX_ARRAY_SIZE", "GL_VERTEX_ARRAY_TYPE",
                "GL_VERTEX_ARRAY_STRIDE", "GL_NORMAL_ARRAY", "GL_NORMAL_ARRAY_TYPE",
                "GL_NORMAL_ARRAY_STRIDE", "GL_COLOR_ARRAY", "GL_COLOR_ARRAY_SIZE",
                "GL_COLOR_ARRAY_TYPE", "GL_COLOR_ARRAY_STRIDE", "GL_TEXTURE_COORD_ARRAY",
                "GL_TEXTURE_COORD_ARRAY_SIZE", "GL_TEXTURE_COORD_ARRAY_TYPE",
                "GL_TEXTURE_COORD_ARRAY_STRIDE", "GL_CLIENT_ATTRIB_STACK_DEPTH",
                "GL_MAX_CLIENT_ATTRIB_STACK_DEPTH"]


def _array_state(gl):
    out = _snapshot(gl, pnames=ARRAY_PNAMES)
    for cap in ("GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY",
                "GL_TEXTURE_COORD_ARRAY", "GL_INDEX_ARRAY", "GL_EDGE_FLAG_ARRAY"):
        out[cap] = np.uint8(gl.glIsEnabled(getattr(gl, cap)))
    return out


def _set_arrays(gl):
    data = np.zeros(64, np.float32)
    gl.glVertexPointer(2, gl.GL_SHORT, 8, data.astype(np.int16))
    gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 4, data.astype(np.uint8))
    gl.glNormalPointer(gl.GL_BYTE, 6, data.astype(np.int8))
    gl.glTexCoordPointer(1, gl.GL_DOUBLE, 16, data.astype(np.float64))
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)


def test_array_state_queries(backend):
    def fn(gl, glu):
        out = {"default": _array_state(gl)}
        _set_arrays(gl)
        out["set"] = _array_state(gl)
        gl.glInterleavedArrays(gl.GL_T2F_C4UB_V3F, 0, bytes(240))
        out["interleaved"] = _array_state(gl)
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    for key in expected:
        assert_same_values(expected[key], actual[key])


@pytest.mark.parametrize("mask", ["GL_CLIENT_VERTEX_ARRAY_BIT", "GL_CLIENT_PIXEL_STORE_BIT",
                                  "GL_CLIENT_ALL_ATTRIB_BITS"])
def test_push_pop_client_attrib(backend, mask):
    def fn(gl, glu):
        gl.glPushClientAttrib(getattr(gl, mask))
        depth = gl.glGetIntegerv(gl.GL_CLIENT_ATTRIB_STACK_DEPTH)
        _set_arrays(gl)
        gl.glPopClientAttrib()
        return {"depth": depth, "state": _array_state(gl)}
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    assert expected["depth"] == actual["depth"] == 1
    assert_same_values(expected["state"], actual["state"])


def test_push_pop_client_attrib_restores_drawing(check):
    verts = grid().astype(np.float32)

    def scene(gl, glu):
        ortho(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
        gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, verts / ORTHO)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, verts[:, :2] * 0.5)
        gl.glDrawArrays(gl.GL_QUADS, 0, 32)
        gl.glPopClientAttrib()
        gl.glDrawArrays(gl.GL_QUADS, 32, 32)
    check(scene)


def test_reading_past_an_array_raises_and_draws_nothing(backend):
    from fixedfunc import gl
    verts = grid().astype(np.float32)
    with fixedfunc.headless(16, 16, backend=backend) as ctx:
        ortho(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
        with pytest.raises(IndexError, match="past the end of the vertex array"):
            gl.glDrawArrays(gl.GL_QUADS, 60, 8)
        with pytest.raises(IndexError, match="past the end"):
            gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, [1, 2, 64])
        with pytest.raises(IndexError, match="before the start"):
            gl.glDrawArrays(gl.GL_TRIANGLES, -1, 3)  # no GL error (as Mesa), no read
        with pytest.raises(IndexError, match="indices were given"):
            gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_INT, [1, 2, 3])
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glColorPointer(4, gl.GL_FLOAT, 32, np.zeros(10, np.float32))  # 1 element
        with pytest.raises(IndexError, match="color array"):
            gl.glDrawArrays(gl.GL_POINTS, 0, 2)
        with pytest.raises(TypeError, match="needs a buffer bound to GL_ARRAY_BUFFER"):
            gl.glVertexPointer(3, gl.GL_FLOAT, 0, 0)
        gl.glFinish()
        assert testing.image_is_blank(ctx.read_array())
    ctx.release()


BAD = 0x1234
DATA = np.zeros(64, np.float32)
ARRAY_ERRORS = {
    "vertex_size_1": [("glVertexPointer", (1, "GL_FLOAT", 0, "DATA"))],
    "vertex_size_5": [("glVertexPointer", (5, "GL_FLOAT", 0, "DATA"))],
    "vertex_type_ubyte": [("glVertexPointer", (3, "GL_UNSIGNED_BYTE", 0, "DATA"))],
    "vertex_type_bad": [("glVertexPointer", (3, BAD, 0, "DATA"))],
    "vertex_stride_negative": [("glVertexPointer", (3, "GL_FLOAT", -4, "DATA"))],
    "vertex_bad_type_and_size": [("glVertexPointer", (7, BAD, 0, "DATA"))],
    "vertex_bad_everything": [("glVertexPointer", (7, BAD, -1, "DATA"))],
    "color_size_2": [("glColorPointer", (2, "GL_FLOAT", 0, "DATA"))],
    "color_type_bad": [("glColorPointer", (4, BAD, 0, "DATA"))],
    "color_stride_negative": [("glColorPointer", (4, "GL_UNSIGNED_BYTE", -1, "DATA"))],
    "normal_type_ubyte": [("glNormalPointer", ("GL_UNSIGNED_BYTE", 0, "DATA"))],
    "normal_stride_negative": [("glNormalPointer", ("GL_FLOAT", -12, "DATA"))],
    "texcoord_size_5": [("glTexCoordPointer", (5, "GL_FLOAT", 0, "DATA"))],
    "texcoord_type_byte": [("glTexCoordPointer", (2, "GL_BYTE", 0, "DATA"))],
    "enable_client_bad": [("glEnableClientState", (BAD,))],
    "enable_client_lighting": [("glEnableClientState", ("GL_LIGHTING",))],
    "disable_client_bad": [("glDisableClientState", (BAD,))],
    "draw_arrays_bad_mode": [("glDrawArrays", (15, 0, 3))],
    "draw_arrays_negative_count": [("glDrawArrays", ("GL_TRIANGLES", 0, -1))],
    "draw_elements_bad_type": [("glDrawElements", ("GL_TRIANGLES", 3, "GL_FLOAT", "DATA"))],
    "draw_elements_bad_mode": [("glDrawElements", (15, 3, "GL_UNSIGNED_INT", "IDX"))],
    "draw_elements_negative_count": [("glDrawElements", ("GL_TRIANGLES", -3, "GL_UNSIGNED_INT", "IDX"))],
    "interleaved_bad_format": [("glInterleavedArrays", (BAD, 0, "DATA"))],
    "interleaved_negative_stride": [("glInterleavedArrays", ("GL_V3F", -1, "DATA"))],
    "pop_client_underflow": [("glPopClientAttrib", ())],
    "push_client_overflow": [("glPushClientAttrib", (0x2,))] * 17,
    "draw_arrays_inside_begin_end": [("glBegin", ("GL_POINTS",)),
                                     ("glDrawArrays", ("GL_POINTS", 0, 1)), ("glEnd", ())],
    "draw_elements_inside_begin_end": [("glBegin", ("GL_POINTS",)),
                                       ("glDrawElements", ("GL_POINTS", 1, "GL_UNSIGNED_INT", "IDX")),
                                       ("glEnd", ())],
}


def _array_call(gl, func, args):
    """Call ``func``; on Mesa through PyOpenGL's raw entry points, since its
    wrappers refuse bad types themselves.  Returns the GL error or None."""
    from OpenGL.error import GLError as PyGLError
    import ctypes
    idx = np.arange(3, dtype=np.uint32)
    conv = []
    for a in args:
        if a == "DATA":
            a = DATA
        elif a == "IDX":
            a = idx
        elif isinstance(a, str):
            a = getattr(gl, a)
        conv.append(a)
    try:
        if gl.__name__.startswith("OpenGL") and func not in ("glBegin", "glEnd"):
            from OpenGL.raw.GL.VERSION import GL_1_0, GL_1_1
            fn = getattr(GL_1_1, func, None) or getattr(GL_1_0, func)
            conv = [ctypes.c_void_p(a.ctypes.data) if isinstance(a, np.ndarray) else a
                    for a in conv]
            fn(*conv)
        else:
            getattr(gl, func)(*conv)
    except (PyGLError, fixedfunc.GLError) as exc:
        return int(exc.err)
    return None


@pytest.mark.parametrize("name", sorted(ARRAY_ERRORS))
def test_array_errors_match_mesa(backend, name):
    def fn(gl, glu):
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, DATA)
        before = _array_state(gl)
        errors = [_array_call(gl, f, a) for f, a in ARRAY_ERRORS[name]]
        first = next((e for e in errors if e is not None), None)
        return {"error": first, "before": before, "after": _array_state(gl)}
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    assert expected["error"] is not None, "not an error on Mesa"
    assert actual["error"] == expected["error"]
    if "stride_negative" not in name:
        # Mesa 22.3 reports a negative stride but stores the call's size,
        # type and stride anyway; fixedfunc keeps the rule that an erroneous
        # call changes nothing (checked just below).
        assert_same_values(expected["after"], actual["after"])
    if "push" not in name:
        assert_same_values(actual["before"], actual["after"])


# -- normalized integers: Mesa converts them two ways ----------------------------
NORMALIZED = ["GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT",
              "GL_UNSIGNED_INT", "GL_INT"]


def _normalized_values(type_):
    """Every byte value, and random others with the extremes and 0, -1, 1."""
    dtype = DTYPE[type_]
    info = np.iinfo(dtype)
    if info.bits == 8:
        vals = np.arange(info.min, info.max + 1)
    else:
        vals = np.random.default_rng(3).integers(info.min, info.max, 252, endpoint=True)
        vals = np.concatenate([vals, [info.min, info.max, 0, 1]])
    return vals.astype(dtype).reshape(-1, 4)


@pytest.mark.parametrize("type_", NORMALIZED)
def test_array_element_converts_normalized_values_like_mesa(backend, type_):
    """glArrayElement converts on the CPU, with Mesa's macros: GL 2.1 table 2.9,
    (2c + 1) / (2^b - 1) for signed types, to the last bit of GL_CURRENT_COLOR
    and GL_CURRENT_NORMAL."""
    vals = _normalized_values(type_)

    def fn(gl, glu):
        t = getattr(gl, type_)
        colors, normals = [], []
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glColorPointer(4, t, 0, vals)
        for i in range(len(vals)):
            gl.glArrayElement(i)
            colors.append(np.array(gl.glGetFloatv(gl.GL_CURRENT_COLOR)))
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        if type_ in ("GL_BYTE", "GL_SHORT", "GL_INT"):  # the normal array's types
            gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
            gl.glNormalPointer(t, vals.itemsize * 4, vals)  # x, y, z of each row
            for i in range(len(vals)):
                gl.glArrayElement(i)
                normals.append(np.array(gl.glGetFloatv(gl.GL_CURRENT_NORMAL)))
        return np.array(colors), np.array(normals)
    (e_colors, e_normals), (a_colors, a_normals) = testing.run_mesa(fn), testing.run_fixedfunc(
        fn, backend)
    np.testing.assert_array_equal(a_colors, e_colors)
    np.testing.assert_array_equal(a_normals, e_normals)


_SNORM_PATHS = ["array_element", "draw_arrays", "draw_elements", "list_draw_arrays",
                "list_draw_elements", "list_array_element"]


@pytest.mark.parametrize("path", _SNORM_PATHS)
@pytest.mark.parametrize("attribute", ["color", "normal"])
@pytest.mark.parametrize("type_", ["GL_BYTE", "GL_SHORT"])
def test_signed_normalized_arrays_per_path(check, type_, attribute, path):
    """Signed normalized colors and normals: glArrayElement and arrays read
    into a display list take GL 2.1's (2c + 1) / (2^b - 1), while Mesa's
    glDrawArrays and glDrawElements fetch them as gallium SNORM formats,
    max(c / (2^(b-1) - 1), -1), GL 4.2's rule.  A bright light makes the
    difference visible: 0 is 1/255 one way and 0 the other."""
    dtype = DTYPE[type_]
    big = 64.0 if dtype == np.int8 else 20000.0  # light diffuse: scales 1/(2^b - 1) up
    quad = np.array([[-1, -1, 0], [0.5, -1, 0], [0.5, 1, 0], [-1, 1, 0]], np.float32)
    if attribute == "color":
        data = np.array([[0, 1, -1, np.iinfo(dtype).max]] * 4, dtype)
    else:
        data = np.array([[0, 0, 1]] * 4, dtype)

    def scene(gl, glu):
        t = getattr(gl, type_)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0, 0, 0, 1])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [big, big, big, 1])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0, 0, 1, 0])
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, quad)
        if attribute == "color":
            gl.glEnable(gl.GL_COLOR_MATERIAL)
            gl.glNormal3f(0, 0, 1)
            gl.glEnableClientState(gl.GL_COLOR_ARRAY)
            gl.glColorPointer(4, t, 0, data)
        else:
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [0, 0, 0, 1])
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [1, 0.5, 0.25, 1])
            gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
            gl.glNormalPointer(t, 0, data)
        if path.startswith("list"):
            n = gl.glGenLists(1)
            gl.glNewList(n, gl.GL_COMPILE)
        if path.endswith("draw_arrays"):
            gl.glDrawArrays(gl.GL_QUADS, 0, 4)
        elif path.endswith("draw_elements"):
            gl.glDrawElements(gl.GL_QUADS, 4, gl.GL_UNSIGNED_INT, np.arange(4, dtype=np.uint32))
        else:
            gl.glBegin(gl.GL_QUADS)
            for i in range(4):
                gl.glArrayElement(i)
            gl.glEnd()
        if path.startswith("list"):
            gl.glEndList()
            gl.glCallList(n)
    check(scene, 16, 16, max_off_fraction=0.0, off_threshold=0)


@pytest.mark.parametrize("how", ["arrays", "elements", "list-flag-at-call", "list-flag-at-compile"])
def test_array_draws_take_the_current_edge_flag(check, how):
    """With no edge flag array, glArrayElement sets no edge flag, so every
    vertex of an array draw takes the current one: glEdgeFlag(GL_FALSE)
    hides the outlines of glPolygonMode(GL_LINE) array draws (fuzz seed
    30268).  A compiled draw takes the flag current when the list runs."""
    import numpy as np
    quad = np.array([[-0.6, -0.6], [-0.1, -0.6], [-0.1, -0.1], [-0.6, -0.1]], np.float32)

    def draw(gl, offset):
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, quad + np.float32(offset))
        if how == "elements":
            gl.glDrawElements(gl.GL_QUADS, 4, gl.GL_UNSIGNED_INT, np.arange(4, dtype=np.uint32))
        else:
            gl.glDrawArrays(gl.GL_QUADS, 0, 4)

    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        if how.startswith("list"):
            gl.glNewList(1, gl.GL_COMPILE)
            if how == "list-flag-at-compile":
                gl.glEdgeFlag(gl.GL_FALSE)
            draw(gl, 0.0)
            gl.glEndList()
            gl.glEdgeFlag(gl.GL_TRUE if how == "list-flag-at-compile" else gl.GL_FALSE)
            gl.glCallList(1)
        else:
            gl.glEdgeFlag(gl.GL_FALSE)
            draw(gl, 0.0)
        gl.glEdgeFlag(gl.GL_TRUE)
        draw(gl, 0.7)

    check(scene, 48, 48, off_threshold=0, max_off_fraction=0)
