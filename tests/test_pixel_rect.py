"""Pixel rectangles (GL 2.1 sections 3.6, 4.3): glReadPixels, glPixelTransfer,
glPixelMap, glPixelZoom, glDrawPixels, glCopyPixels, against Mesa's
compatibility profile through PyOpenGL, exactly."""
import ctypes
import re

import numpy as np
import pytest

from fixedfunc import testing

W = H = 16
FORMATS = ("GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA", "GL_RGB", "GL_RGBA", "GL_BGR", "GL_BGRA",
           "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_DEPTH_COMPONENT")
TYPES = ("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_UNSIGNED_INT",
         "GL_INT", "GL_FLOAT", "GL_HALF_FLOAT", "GL_UNSIGNED_BYTE_3_3_2",
         "GL_UNSIGNED_BYTE_2_3_3_REV", "GL_UNSIGNED_SHORT_5_6_5", "GL_UNSIGNED_SHORT_5_6_5_REV",
         "GL_UNSIGNED_SHORT_4_4_4_4", "GL_UNSIGNED_SHORT_4_4_4_4_REV",
         "GL_UNSIGNED_SHORT_5_5_5_1", "GL_UNSIGNED_SHORT_1_5_5_5_REV",
         "GL_UNSIGNED_INT_8_8_8_8", "GL_UNSIGNED_INT_8_8_8_8_REV",
         "GL_UNSIGNED_INT_10_10_10_2", "GL_UNSIGNED_INT_2_10_10_10_REV")


def _gradient(GL):
    """A smooth-shaded, depth-tested quad: every pixel a different color,
    alpha and depth."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glBegin(GL.GL_QUADS)
    GL.glColor4f(1, 0, 0, 0.1)
    GL.glVertex3f(-1, -1, -0.5)
    GL.glColor4f(0, 1, 0.3, 1)
    GL.glVertex3f(1, -1, 0.2)
    GL.glColor4f(0.2, 0.5, 1, 0.6)
    GL.glVertex3f(1, 1, 0.9)
    GL.glColor4f(1, 1, 1, 0.0)
    GL.glVertex3f(-1, 1, 0.1)
    GL.glEnd()
    GL.glDisable(GL.GL_DEPTH_TEST)


def _transfer(GL):
    GL.glPixelTransferf(GL.GL_RED_SCALE, 1.7)
    GL.glPixelTransferf(GL.GL_GREEN_BIAS, -0.3)
    GL.glPixelTransferf(GL.GL_ALPHA_SCALE, -0.5)
    GL.glPixelTransferf(GL.GL_BLUE_BIAS, 0.25)
    GL.glPixelTransferf(GL.GL_DEPTH_SCALE, 0.7)
    GL.glPixelTransferf(GL.GL_DEPTH_BIAS, 0.1)


def _map_color(GL):
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_R_TO_R, 4, [0.9, 0.1, 0.6, 0.3])
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_G_TO_G, 2, [1.0, 0.0])
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_B_TO_B, 8, [0.0, 0.5, 0.25, 1.0, 0.75, 0.125, 0.875, 0.3])
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_A_TO_A, 1, [0.4])
    GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_TRUE)
    GL.glPixelTransferf(GL.GL_RED_SCALE, 0.8)


def _read_all(GL, setup):
    """Every format and type pair, read into a buffer with a PACK store that
    pads rows, skips rows and pixels, and a rectangle that leaves the frame."""
    GL.glViewport(0, 0, W, H)
    _gradient(GL)
    setup(GL)
    out = {}
    for f in FORMATS:
        for t in TYPES:
            GL.glPixelStorei(GL.GL_PACK_ROW_LENGTH, W + 3)
            GL.glPixelStorei(GL.GL_PACK_SKIP_ROWS, 1)
            GL.glPixelStorei(GL.GL_PACK_SKIP_PIXELS, 2)
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4)
            try:
                buf = np.full(W * H * 16 + 64, 0xA5, np.uint8)
                r = GL.glReadPixels(-1, 1, W - 3, H - 2, getattr(GL, f), getattr(GL, t), buf)
                out[f, t] = np.asarray(r).view(np.uint8).tobytes()
            except _gl_errors() as exc:
                out[f, t] = ("error", int(exc.err))
    return out


def _gl_errors():
    import fixedfunc
    from OpenGL.error import GLError
    return (GLError, fixedfunc.GLError)


def _none(GL):
    pass


@pytest.mark.parametrize("setup", [_none, _transfer, _map_color], ids=["plain", "scale_bias",
                                                                       "map_color"])
def test_read_pixels_every_format_and_type_is_mesas(backend, setup):
    expected = testing.run_mesa(lambda GL, GLU: _read_all(GL, setup), W, H)
    actual = testing.run_fixedfunc(lambda gl, glu: _read_all(gl, setup), backend, W, H)
    assert len(expected) == len(FORMATS) * len(TYPES)
    errors = [k for k, v in expected.items() if isinstance(v, tuple)]
    assert len(errors) == 112  # (packed types with a format they do not fit)
    distinct = {v for v in expected.values() if not isinstance(v, tuple)}
    assert len(distinct) > 100  # the reads differ: the test sees what they hold
    wrong = [k for k in expected if expected[k] != actual[k]]
    assert wrong == []


def _results(GL, GLU=None):
    GL.glViewport(0, 0, W, H)
    _gradient(GL)
    out = []
    for f, t in (("GL_RGBA", "GL_UNSIGNED_BYTE"), ("GL_RGB", "GL_FLOAT"),
                 ("GL_LUMINANCE", "GL_UNSIGNED_SHORT"), ("GL_DEPTH_COMPONENT", "GL_FLOAT"),
                 ("GL_BGRA", "GL_UNSIGNED_INT_8_8_8_8_REV"), ("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5"),
                 ("GL_ALPHA", "GL_BYTE"), ("GL_LUMINANCE_ALPHA", "GL_HALF_FLOAT")):
        r = GL.glReadPixels(1, 2, 5, 3, getattr(GL, f), getattr(GL, t))
        out.append((type(r).__name__, getattr(r, "dtype", None), np.shape(r),
                    np.asarray(r).tobytes() if not isinstance(r, bytes) else r))
    r = GL.glReadPixels(0, 0, 3, 2, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, outputType=None)
    out.append((type(r).__name__, r.dtype, r.shape, r.tobytes()))
    for name in ("glReadPixelsub", "glReadPixelsf", "glReadPixelsus", "glReadPixelsb",
                 "glReadPixelss", "glReadPixelsi", "glReadPixelsui"):
        r = getattr(GL, name)(2, 1, 4, 3, GL.GL_RGB)
        out.append((name, type(r).__name__, getattr(r, "dtype", None), np.shape(r),
                    np.asarray(r).tobytes() if not isinstance(r, bytes) else r))
    # the PACK store PyOpenGL leaves after its own read
    out.append([int(GL.glGetIntegerv(getattr(GL, "GL_PACK_" + n))) for n in (
        "ALIGNMENT", "ROW_LENGTH", "SKIP_ROWS", "SKIP_PIXELS", "SWAP_BYTES")])
    GL.glPixelStorei(GL.GL_PACK_SWAP_BYTES, 1)
    buf = np.zeros(64, np.uint16)
    GL.glReadPixels(0, 0, 3, 2, GL.GL_RGB, GL.GL_UNSIGNED_SHORT, buf)
    out.append(buf.tobytes())
    return out


def test_read_pixels_results_are_pyopengls(backend):
    expected = testing.run_mesa(_results, W, H)
    actual = testing.run_fixedfunc(_results, backend, W, H)
    assert repr(expected) == repr(actual)


def _transfer_state(GL):
    out = []

    def err(fn, *args):
        try:
            fn(*args)
        except _gl_errors() as exc:
            return int(exc.err)
        return 0
    names = ("GL_MAP_COLOR", "GL_MAP_STENCIL", "GL_INDEX_SHIFT", "GL_INDEX_OFFSET",
             "GL_RED_SCALE", "GL_RED_BIAS", "GL_GREEN_SCALE", "GL_GREEN_BIAS", "GL_BLUE_SCALE",
             "GL_BLUE_BIAS", "GL_ALPHA_SCALE", "GL_ALPHA_BIAS", "GL_DEPTH_SCALE",
             "GL_DEPTH_BIAS", "GL_ZOOM_X", "GL_ZOOM_Y", "GL_MAX_PIXEL_MAP_TABLE")

    def snapshot():
        return [(n, g, repr(getattr(GL, g)(getattr(GL, n)))) for n in names
                for g in ("glGetIntegerv", "glGetFloatv", "glGetBooleanv", "glGetDoublev")]
    out.append(snapshot())
    for i, n in enumerate(names[:14]):
        out.append(err(GL.glPixelTransferf, getattr(GL, n), 0.75 + i - 3.3))
    out.append(err(GL.glPixelTransferi, GL.GL_INDEX_SHIFT, -3))
    out.append(err(GL.glPixelTransferf, GL.GL_ZOOM_X, 2.0))
    out.append(err(GL.glPixelTransferf, 0x1234, 2.0))
    out.append(err(GL.glPixelZoom, 2.5, -1.5))
    out.append(snapshot())
    GL.glPushAttrib(GL.GL_PIXEL_MODE_BIT)
    GL.glPixelZoom(1.0, 1.0)
    GL.glPixelTransferf(GL.GL_RED_SCALE, 1.0)
    GL.glPixelTransferi(GL.GL_MAP_COLOR, 0)
    out.append(snapshot())
    GL.glPopAttrib()
    out.append(snapshot())
    return out


def test_pixel_transfer_and_zoom_state_is_mesas(backend):
    expected = testing.run_mesa(lambda GL, GLU: _transfer_state(GL))
    actual = testing.run_fixedfunc(lambda gl, glu: _transfer_state(gl), backend)
    assert expected == actual


def _maps(GL):
    out = []

    def err(fn, *args):
        try:
            fn(*args)
        except _gl_errors() as exc:
            return int(exc.err)
        return 0
    maps = [getattr(GL, "GL_PIXEL_MAP_" + n) for n in (
        "I_TO_I", "S_TO_S", "I_TO_R", "I_TO_G", "I_TO_B", "I_TO_A", "R_TO_R", "G_TO_G",
        "B_TO_B", "A_TO_A")]

    def snapshot():
        got = []
        for m in maps:
            for g in ("glGetPixelMapfv", "glGetPixelMapuiv", "glGetPixelMapusv"):
                r = getattr(GL, g)(m)
                got.append((g, type(r).__name__, np.asarray(r).dtype.str, np.shape(r),
                            np.asarray(r).tobytes()))
            got.append(int(GL.glGetIntegerv(m + 0x40)))  # GL_PIXEL_MAP_*_SIZE
        return got
    out.append(snapshot())
    values = [0.3, -0.2, 1.7, 0.5, 2.5, -3.5, 65536.7, 0.999]
    for i, m in enumerate(maps):
        out.append(err(GL.glPixelMapfv, m, 8 - (i % 3), values))
    out.append(snapshot())
    for i, m in enumerate(maps):
        out.append(err(GL.glPixelMapuiv, m, 4, [0, 7, 4294967295, 2147483648]))
    out.append(snapshot())
    for i, m in enumerate(maps):
        out.append(err(GL.glPixelMapusv, m, 2, [65535, 12345]))
    out.append(snapshot())
    out.append(err(GL.glPixelMapfv, 0x1234, 2, [0.0, 1.0]))
    out.append(err(GL.glPixelMapfv, 0x1234, 0, [0.0]))
    out.append(err(GL.glPixelMapfv, maps[6], 0, [0.0]))
    out.append(err(GL.glPixelMapfv, maps[6], 257, [0.0] * 257))
    out.append(err(GL.glPixelMapfv, maps[0], 3, [0.0] * 3))  # (I_TO_I: no power of two check)
    try:
        GL.glGetPixelMapfv(0x1234)
    except KeyError:  # PyOpenGL sizes the output by the map's size pname
        out.append("KeyError")
    GL.glPixelMapfv(maps[7], 256, np.linspace(0, 1, 256, dtype=np.float32))
    out.append(snapshot())
    return out


def test_pixel_maps_are_mesas(backend):
    expected = testing.run_mesa(lambda GL, GLU: _maps(GL))
    actual = testing.run_fixedfunc(lambda gl, glu: _maps(gl), backend)
    assert len(expected) == len(actual)
    for i, (e, a) in enumerate(zip(expected, actual)):
        assert e == a, i


# -- glDrawPixels ------------------------------------------------------------------------
DRAW_FORMATS = ("GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA", "GL_RGB", "GL_RGBA", "GL_BGR",
                "GL_BGRA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_ABGR_EXT")
_COUNTS = {"GL_RED": 1, "GL_GREEN": 1, "GL_BLUE": 1, "GL_ALPHA": 1, "GL_RGB": 3, "GL_RGBA": 4,
           "GL_BGR": 3, "GL_BGRA": 4, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2,
           "GL_ABGR_EXT": 4}
_SIZES = {"GL_UNSIGNED_BYTE": 1, "GL_BYTE": 1, "GL_UNSIGNED_SHORT": 2, "GL_SHORT": 2,
          "GL_UNSIGNED_INT": 4, "GL_INT": 4, "GL_FLOAT": 4, "GL_HALF_FLOAT": 2,
          "GL_UNSIGNED_BYTE_3_3_2": 1, "GL_UNSIGNED_BYTE_2_3_3_REV": 1}


def _image_bytes(fmt, typ, w, h, seed):
    rng = np.random.default_rng(seed)
    if typ == "GL_FLOAT":
        return rng.uniform(-0.3, 1.3, w * h * _COUNTS[fmt]).astype(np.float32).tobytes()
    if typ == "GL_HALF_FLOAT":
        return rng.uniform(-0.3, 1.3, w * h * _COUNTS[fmt]).astype(np.float16).tobytes()
    size = _SIZES.get(typ)
    n = w * h * _COUNTS[fmt] * size if size else w * h * (2 if "SHORT" in typ else 4)
    return rng.integers(0, 256, n, dtype=np.uint8).tobytes()


def _draw_all(GL, pairs):
    GL.glClearColor(0.1, 0.2, 0.3, 0.4)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, 64, 0, 64, -1, 1)
    for i, (fmt, typ) in enumerate(pairs):
        data = _image_bytes(fmt, typ, 5, 4, i)
        GL.glRasterPos2f(1 + (i % 10) * 6.3, 1 + (i // 10) * 5.2)
        GL.glDrawPixels(5, 4, _enum(GL, fmt), getattr(GL, typ), data)


def _enum(GL, name):
    return 0x8000 if name == "GL_ABGR_EXT" else getattr(GL, name)  # (OpenGL.GL lacks it)


def _pairs(types):
    out = []
    for f in DRAW_FORMATS:
        for t in types:
            if t.startswith("GL_UNSIGNED_BYTE_3") or t.startswith("GL_UNSIGNED_BYTE_2"):
                if f != "GL_RGB":
                    continue
            out.append((f, t))
    return out


_BASIC_TYPES = ("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT",
                "GL_UNSIGNED_INT", "GL_INT", "GL_FLOAT", "GL_HALF_FLOAT")


def test_draw_pixels_every_format_and_basic_type(check):
    pairs = _pairs(_BASIC_TYPES)
    assert len(pairs) == 88
    expected, _ = check(lambda gl, glu: _draw_all(gl, pairs[:60]), 64, 64, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 500
    check(lambda gl, glu: _draw_all(gl, pairs[60:]), 64, 64, off_threshold=0,
          max_off_fraction=0.0)


def test_draw_pixels_packed_types(check):
    pairs = [("GL_RGB", t) for t in ("GL_UNSIGNED_BYTE_3_3_2", "GL_UNSIGNED_BYTE_2_3_3_REV",
                                     "GL_UNSIGNED_SHORT_5_6_5", "GL_UNSIGNED_SHORT_5_6_5_REV")]
    for f in ("GL_RGBA", "GL_BGRA"):
        pairs += [(f, t) for t in ("GL_UNSIGNED_SHORT_4_4_4_4", "GL_UNSIGNED_SHORT_4_4_4_4_REV",
                                   "GL_UNSIGNED_SHORT_5_5_5_1", "GL_UNSIGNED_SHORT_1_5_5_5_REV",
                                   "GL_UNSIGNED_INT_8_8_8_8", "GL_UNSIGNED_INT_8_8_8_8_REV",
                                   "GL_UNSIGNED_INT_10_10_10_2",
                                   "GL_UNSIGNED_INT_2_10_10_10_REV")]
    pairs += [("GL_ABGR_EXT", t) for t in ("GL_UNSIGNED_SHORT_4_4_4_4", "GL_UNSIGNED_INT_8_8_8_8")]
    expected, _ = check(lambda gl, glu: _draw_all(gl, pairs), 64, 64, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 300


def _zoomed(GL):
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    rng = np.random.default_rng(7)
    img = rng.integers(0, 256, (5, 7, 4), dtype=np.uint8)
    for i, (zx, zy, rx, ry) in enumerate(((2.5, -1.7, 0.2, 0.6), (1.0, 1.0, -0.5, -0.41),
                                         (-1.5, 2.25, 0.05, -0.9), (0.6, 0.45, -0.95, 0.7),
                                         (3.0, 3.0, -0.9, -0.2), (-2.0, -1.0, 0.9, -0.1))):
        GL.glPixelZoom(zx, zy)
        GL.glRasterPos2f(rx, ry)
        GL.glDrawPixels(7, 5, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glPixelZoom(1.0, 1.0)
    # a raster position clipped away: nothing drawn
    GL.glRasterPos3f(0.0, 0.0, 2.0)
    GL.glDrawPixels(7, 5, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    # glWindowPos: exactly at a window position, partly outside the frame
    GL.glWindowPos2f(60.5, 2.49)
    GL.glDrawPixels(7, 5, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)


def test_draw_pixels_zoom_and_raster_position(check):
    expected, _ = check(lambda gl, glu: _zoomed(gl), 64, 64, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 30


def _transferred(GL):
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    rng = np.random.default_rng(3)
    img = rng.integers(0, 256, (6, 9, 4), dtype=np.uint8)
    GL.glRasterPos2f(-0.9, -0.9)
    GL.glPixelTransferf(GL.GL_RED_SCALE, 0.5)
    GL.glPixelTransferf(GL.GL_BLUE_BIAS, 0.25)
    GL.glPixelTransferf(GL.GL_ALPHA_SCALE, 1.7)
    GL.glPixelTransferf(GL.GL_GREEN_BIAS, -0.3)
    GL.glDrawPixels(9, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glRasterPos2f(0.1, -0.9)
    GL.glDrawPixels(9, 6, GL.GL_LUMINANCE, GL.GL_FLOAT, rng.uniform(0, 1, (6, 9)).astype(np.float32))
    # blended, over what is there
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glRasterPos2f(-0.5, -0.7)
    GL.glDrawPixels(9, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img[::-1].copy())
    GL.glDisable(GL.GL_BLEND)
    # (the readback of the frame must not go through the transfer)
    for p in ("RED_SCALE", "ALPHA_SCALE"):
        GL.glPixelTransferf(getattr(GL, "GL_" + p), 1.0)
    for p in ("BLUE_BIAS", "GREEN_BIAS"):
        GL.glPixelTransferf(getattr(GL, "GL_" + p), 0.0)


def test_draw_pixels_scale_bias_and_blending(check):
    expected, _ = check(lambda gl, glu: _transferred(gl), 32, 32, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 50


def _copied(GL):
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor4f(1, 0, 0, 1)
    GL.glVertex2f(-1, -1)
    GL.glColor4f(0, 1, 0, 0.5)
    GL.glVertex2f(0.2, -1)
    GL.glColor4f(0, 0.4, 1, 0.2)
    GL.glVertex2f(-1, 0.3)
    GL.glEnd()
    GL.glWindowPos2i(20, 3)
    GL.glCopyPixels(0, 0, 12, 10, GL.GL_COLOR)
    GL.glPixelZoom(1.5, -2.0)
    GL.glWindowPos2i(10, 30)
    GL.glCopyPixels(2, 1, 8, 6, GL.GL_COLOR)
    GL.glPixelZoom(1.0, 1.0)
    GL.glPixelTransferf(GL.GL_GREEN_SCALE, 0.5)
    GL.glWindowPos2i(3, 20)
    GL.glCopyPixels(20, 3, 10, 9, GL.GL_COLOR)  # (a copy of a copy, transferred)
    GL.glPixelTransferf(GL.GL_GREEN_SCALE, 1.0)


def test_copy_pixels_color(check):
    expected, _ = check(lambda gl, glu: _copied(gl), 32, 32, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 50


def _textured(GL):
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    tex = np.array([[[255, 0, 0, 255], [0, 255, 0, 128]], [[0, 0, 255, 255], [255, 255, 0, 60]]],
                   np.uint8)
    GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 2, 2, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glEnable(GL.GL_TEXTURE_2D)
    img = np.random.default_rng(5).integers(0, 256, (6, 9, 4), dtype=np.uint8)
    GL.glTexCoord2f(0.75, 0.25)
    GL.glRasterPos2f(-0.9, -0.9)
    GL.glTexCoord2f(0.25, 0.75)  # (after the raster position: Mesa samples this one)
    GL.glDrawPixels(9, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_ADD)
    GL.glRasterPos2f(0.1, 0.1)
    GL.glDrawPixels(9, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glDisable(GL.GL_TEXTURE_2D)


def test_draw_pixels_textured_as_mesa(check):
    expected, _ = check(lambda gl, glu: _textured(gl), 32, 32, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 50


def test_draw_pixels_replaced_by_the_texture(check):
    """GL_REPLACE with an RGBA texture leaves the image unread: its sampler
    is optimized out of the program (fixedfunc raised KeyError setting it),
    and the rectangle takes the texel at the current coordinate; a second
    draw under scale and bias, whose uniforms go too."""
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.2, 0.3, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        img = np.full((6, 9, 4), 200, np.uint8)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        _textured(gl)  # (MODULATE, then ADD)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glRasterPos2f(-0.9, 0.1)
        gl.glDrawPixels(9, 6, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
        gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
        gl.glTexCoord2f(0.75, 0.75)
        gl.glRasterPos2f(0.1, -0.9)
        gl.glDrawPixels(9, 6, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
        gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)  # (the frame is read with glReadPixels)
    expected, _ = check(scene, 32, 32, off_threshold=0, max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 50



def _image_and_bitmap(gl):
    """A color image and a bitmap, drawn in the current color."""
    gl.glColor4f(0.9, 0.6, 0.3, 1.0)
    gl.glRasterPos2f(-0.9, -0.9)
    img = (np.arange(9 * 6 * 4, dtype=np.uint32) * 7 % 256).astype(np.uint8)
    gl.glDrawPixels(9, 6, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glRasterPos2f(0.1, 0.1)
    gl.glBitmap(8, 4, 0, 0, 0, 0, bytes([0xA5, 0x3C, 0xFF, 0x81]))


def test_draw_pixels_and_bitmap_where_no_unit_samples(check):
    """GL_DECAL of a GL_LUMINANCE_ALPHA texture leaves the fragment's color
    as it is (GL 2.1 table 3.21 has no entry: Mesa's texenv passes it), so
    the program reads no texture coordinate: glDrawPixels and glBitmap made
    a vertex array of none and raised moderngl's 'content[1][2] must not be
    empty' (fuzz seed 80038; predates this session)."""
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.2, 0.3, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE_ALPHA, 2, 2, 0, gl.GL_RGB,
                        gl.GL_UNSIGNED_BYTE, np.arange(12, dtype=np.uint8) * 20)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
        gl.glEnable(gl.GL_TEXTURE_2D)
        _image_and_bitmap(gl)
    check(scene, 32, 32)


def test_draw_pixels_and_bitmap_env_color_of_the_first_unit_only(check):
    """GL_BLEND on unit 0 and GL_MODULATE on unit 1: the program keeps one
    u_env_color element of two, and glDrawPixels and glBitmap wrote both
    (moderngl's 'invalid uniform size'; fuzz seed 80173, predates this
    session)."""
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.2, 0.3, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 2)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, np.arange(16, dtype=np.uint8) * 15)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_BLEND)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, [0.2, 0.9, 0.4, 0.6])
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glActiveTexture(gl.GL_TEXTURE1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 2)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glTexCoord2f(0.75, 0.25)
        _image_and_bitmap(gl)
    check(scene, 32, 32)

def _textured_other_units(GL):
    """glDrawPixels and glCopyPixels with texture units 1 and 2 enabled: a
    linear and a nearest 2D texture, alone and with unit 0's, a cube map,
    a mipmapped 1D one; each unit's current and raster coordinates set."""
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    rng = np.random.default_rng(23)
    img = rng.integers(0, 256, (6, 9, 4), dtype=np.uint8)
    names = GL.glGenTextures(4)
    GL.glActiveTexture(GL.GL_TEXTURE1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, names[0])
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 2, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    rng.integers(0, 256, (2, 4, 4), dtype=np.uint8))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    for unit in range(3):
        GL.glMultiTexCoord4f(GL.GL_TEXTURE0 + unit, 0.6, 0.7, 0.2, 1.0)
    GL.glRasterPos2f(-0.9, -0.9)
    for unit in range(3):
        GL.glMultiTexCoord4f(GL.GL_TEXTURE0 + unit, 0.3, 0.2, 0.5, 1.0)
    GL.glDrawPixels(9, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_ADD)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glBindTexture(GL.GL_TEXTURE_2D, names[1])
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 2, 2, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    rng.integers(0, 256, (2, 2, 4), dtype=np.uint8))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glRasterPos2f(0.1, -0.9)
    GL.glDrawPixels(9, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glWindowPos2i(2, 6)  # (overlapping: not blitted, drawn textured)
    GL.glCopyPixels(0, 2, 26, 8, GL.GL_COLOR)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glActiveTexture(GL.GL_TEXTURE2)
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, names[2])
    for face in range(6):
        GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL.GL_RGBA, 1, 1, 0,
                        GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                        np.array([40 * face, 255 - 40 * face, 128, 255], np.uint8))
    GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)
    GL.glRasterPos2f(-0.9, 0.5)
    GL.glDrawPixels(9, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glDisable(GL.GL_TEXTURE_CUBE_MAP)
    GL.glBindTexture(GL.GL_TEXTURE_1D, names[3])
    GL.glTexImage1D(GL.GL_TEXTURE_1D, 0, GL.GL_RGB, 4, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                    rng.integers(0, 256, (4, 3), dtype=np.uint8))
    GL.glTexImage1D(GL.GL_TEXTURE_1D, 1, GL.GL_RGB, 2, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                    rng.integers(0, 256, (2, 3), dtype=np.uint8))
    GL.glTexImage1D(GL.GL_TEXTURE_1D, 2, GL.GL_RGB, 1, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                    rng.integers(0, 256, (1, 3), dtype=np.uint8))
    GL.glEnable(GL.GL_TEXTURE_1D)
    GL.glRasterPos2f(0.1, 0.5)
    GL.glDrawPixels(9, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glDisable(GL.GL_TEXTURE_1D)
    GL.glActiveTexture(GL.GL_TEXTURE1)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glActiveTexture(GL.GL_TEXTURE0)


def test_draw_and_copy_pixels_textured_on_other_units(check):
    """Units 1 and above sample at (0, 0, 0, 0), q = 0 (Mesa's drawpixels
    vertex shader writes only unit 0's coordinates; llvmpipe fills the
    others with zeros), neither the raster nor the current coordinates:
    fuzz seed 6116."""
    expected, _ = check(lambda gl, glu: _textured_other_units(gl), 32, 32, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 100


def _blit_copies(GL):
    """glCopyPixels(GL_COLOR) where st_CopyPixels blits (no zoom, transfer,
    blend, alpha test, fog, depth test that could fail or write, stencil op
    that writes on the front; the regions apart): textured, color-masked,
    stencil GL_NEVER with GL_KEEP, scissored, partly outside the frame;
    then a stencil fail op that writes, and an overlapping copy, drawn; the
    stencil shown at the end."""
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    rng = np.random.default_rng(29)
    GL.glWindowPos2i(0, 0)
    GL.glDrawPixels(8, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    rng.integers(0, 256, (6, 8, 4), dtype=np.uint8))
    GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 2, 2, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    rng.integers(0, 256, (2, 2, 4), dtype=np.uint8))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glWindowPos2i(10, 0)
    GL.glCopyPixels(0, 0, 8, 6, GL.GL_COLOR)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glColorMask(1, 0, 1, 0)
    GL.glWindowPos2i(20, 0)
    GL.glCopyPixels(0, 0, 8, 6, GL.GL_COLOR)
    GL.glColorMask(1, 1, 1, 1)
    GL.glEnable(GL.GL_STENCIL_TEST)
    GL.glStencilFunc(GL.GL_NEVER, 3, 0xFF)
    GL.glStencilOpSeparate(GL.GL_BACK, GL.GL_REPLACE, GL.GL_KEEP, GL.GL_KEEP)
    GL.glWindowPos2i(0, 8)
    GL.glCopyPixels(0, 0, 8, 6, GL.GL_COLOR)
    GL.glStencilOpSeparate(GL.GL_FRONT, GL.GL_REPLACE, GL.GL_KEEP, GL.GL_KEEP)
    GL.glWindowPos2i(10, 8)
    GL.glCopyPixels(0, 0, 8, 6, GL.GL_COLOR)
    GL.glDisable(GL.GL_STENCIL_TEST)
    GL.glEnable(GL.GL_SCISSOR_TEST)
    GL.glScissor(22, 9, 4, 3)
    GL.glWindowPos2i(20, 8)
    GL.glCopyPixels(-3, -2, 8, 6, GL.GL_COLOR)
    GL.glDisable(GL.GL_SCISSOR_TEST)
    GL.glWindowPos2i(0, 16)
    GL.glCopyPixels(-3, -2, 8, 6, GL.GL_COLOR)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glWindowPos2i(4, 2)  # (overlapping its source: drawn textured)
    GL.glCopyPixels(0, 0, 8, 6, GL.GL_COLOR)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glEnable(GL.GL_STENCIL_TEST)
    GL.glStencilFunc(GL.GL_EQUAL, 3, 0xFF)
    GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_KEEP)
    GL.glColor4f(0.9, 0.8, 0.1, 1.0)
    GL.glRectf(-1, -1, 1, 1)
    GL.glDisable(GL.GL_STENCIL_TEST)


def test_copy_pixels_blitted_as_mesa(check):
    """st_CopyPixels' blit_copy_pixels: the copy bypasses texturing, the
    color mask and a stencil test whose front ops keep; a front fail op
    that writes, or overlapping regions, take the drawn path."""
    expected, _ = check(lambda gl, glu: _blit_copies(gl), 32, 32, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 40


def _map_color_then_read(GL, GLU=None):
    """A GL_MAP_COLOR draw with the default maps read back with the flag
    still on, then with it off: the frame holds what the draw made (B and A
    from Mesa's (B, A) lookup), and a read under the flag maps every
    channel by its one-entry map to 0 (GL 2.1 section 4.3.2), which is
    what made B and A look as if they depended on state after the draw."""
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    img = np.random.default_rng(3).integers(0, 256, (8, 12, 4), dtype=np.uint8)
    GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_TRUE)
    GL.glWindowPos2i(0, 0)
    GL.glDrawPixels(12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    mapped = GL.glReadPixels(0, 0, 12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_FALSE)
    frame = GL.glReadPixels(0, 0, 12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return bytes(mapped), bytes(frame)


@pytest.mark.parametrize("where", ["bottom_left", "top_right", "scissor", "inside"])
def test_map_color_lookup_reads_the_clipped_image(check, where):
    """Mesa 22.3's second GL_MAP_COLOR lookup reads B and A from the image
    itself at (B, A), and st_DrawPixels clips an unzoomed image to the draw
    bounds (the frame, the scissor box where it is on) before making its
    texture: the lookup reads the part inside only (fuzz seeds 80681,
    95218: an image cut by the frame's top edge)."""
    img = np.random.default_rng(5).integers(0, 256, (7, 6, 4), dtype=np.uint8)
    pos = {"bottom_left": (-2, -3), "top_right": (12, 13), "scissor": (3, 4),
           "inside": (5, 5)}[where]

    def scene(gl, glu):
        gl.glClearColor(0.1, 0.2, 0.3, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        if where == "scissor":
            gl.glEnable(gl.GL_SCISSOR_TEST)
            gl.glScissor(5, 6, 3, 4)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 4, [0.9, 0.1, 0.6, 0.3])
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, 2, [1.0, 0.2])
        gl.glPixelTransferi(gl.GL_MAP_COLOR, gl.GL_TRUE)
        gl.glWindowPos2i(*pos)
        gl.glDrawPixels(6, 7, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
        gl.glPixelTransferi(gl.GL_MAP_COLOR, gl.GL_FALSE)  # (the frame read unmapped)
    expected, _ = check(scene, 16, 16, off_threshold=0, max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 4


@pytest.mark.parametrize("where", ["source_out", "dest_out", "scissor", "zoomed_source_out"])
def test_map_color_copy_lookup_reads_the_whole_source(check, where):
    """st_CopyPixels clips neither to the destination nor to the scissor box
    (unlike st_DrawPixels): its texture is the source region's size, the
    part inside the frame read into it (_mesa_clip_readpixels), the rest
    zero (llvmpipe's fresh texture), and GL_MAP_COLOR's (B, A) lookup reads
    all of it, first row at the top (invertTex).  Clipping the texture to
    the destination as glDrawPixels does fails dest_out and scissor; other
    texels outside the frame fail source_out and zoomed_source_out."""
    img = np.random.default_rng(5).integers(0, 256, (16, 16, 4), dtype=np.uint8)
    src, dst, zoom = {"source_out": ((-2, -3), (8, 8), (1, 1)),
                      "dest_out": ((2, 2), (12, 11), (1, 1)),
                      "scissor": ((2, 2), (8, 8), (1, 1)),
                      "zoomed_source_out": ((-2, 12), (3, 2), (2, 1.5))}[where]

    def scene(gl, glu):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glWindowPos2i(0, 0)
        gl.glDrawPixels(16, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
        if where == "scissor":
            gl.glEnable(gl.GL_SCISSOR_TEST)
            gl.glScissor(9, 10, 3, 4)
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 4, [0.9, 0.1, 0.6, 0.3])
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, 2, [1.0, 0.2])
        gl.glPixelTransferi(gl.GL_MAP_COLOR, gl.GL_TRUE)
        gl.glPixelZoom(*zoom)
        gl.glWindowPos2i(*dst)
        gl.glCopyPixels(*src, 6, 7, gl.GL_COLOR)
        gl.glPixelTransferi(gl.GL_MAP_COLOR, gl.GL_FALSE)  # (the frame read unmapped)
    check(scene, 16, 16, off_threshold=0, max_off_fraction=0.0)


def _copy_test_frame(GL):
    """The copy tests' 16x16 frame: cleared to a color, depth 0.5 and
    stencil 3 that a drawn copy of zeros would change, an image drawn over
    it, the depth test on and passing always."""
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClearDepth(0.5)
    GL.glClearStencil(3)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    GL.glWindowPos2i(0, 0)
    GL.glDrawPixels(16, 16, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    np.random.default_rng(9).integers(0, 256, (16, 16, 4), dtype=np.uint8))
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_ALWAYS)


def _show_depth_and_stencil(GL):
    """The frame's stencil and depth shown in color: a red quad where the
    stencil is 0, a green one where the depth is below the cleared 0.5."""
    GL.glEnable(GL.GL_STENCIL_TEST)
    GL.glStencilFunc(GL.GL_EQUAL, 0, 0xFF)
    GL.glColor3f(1.0, 0.0, 0.0)
    GL.glRectf(-1, -1, 1, 1)
    GL.glDisable(GL.GL_STENCIL_TEST)
    GL.glDepthFunc(GL.GL_GREATER)
    GL.glColor3f(0.0, 1.0, 0.0)
    GL.glRectf(-1, -1, 1, 1)  # (depth 0.5: drawn only where a copy wrote less)


def _copies_from_outside(GL, kinds):
    """Copies whose source lies wholly outside the frame, drawn (not
    blitted: zoomed, transferred, mapped), on _copy_test_frame; then the
    depth and stencil shown in color."""
    _copy_test_frame(GL)
    copies = {"color_mapped": ((-7, 4, 6, 5), (1.0, 1.0), "GL_MAP_COLOR", (2, 2), "GL_COLOR"),
              "color_zoomed": ((3, 16, 5, 4), (2.0, 1.5), None, (8, 1), "GL_COLOR"),
              "color_scaled": ((16, -9, 4, 8), (1.0, 1.0), "GL_RED_SCALE", (1, 8), "GL_COLOR"),
              "depth": ((-5, -6, 5, 6), (1.0, 1.0), None, (9, 9), "GL_DEPTH"),
              "stencil": ((20, 3, 4, 4), (1.0, 1.0), None, (3, 10), "GL_STENCIL"),
              "depth_stencil": ((2, -4, 6, 4), (-1.0, 1.0), None, (14, 3), "GL_DEPTH_STENCIL")}
    for kind in kinds:
        src, zoom, transfer, pos, what = copies[kind]
        if transfer == "GL_MAP_COLOR":
            GL.glPixelMapfv(GL.GL_PIXEL_MAP_R_TO_R, 2, [0.9, 0.4])
            GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_TRUE)
        elif transfer:
            GL.glPixelTransferf(GL.GL_RED_SCALE, 0.5)
        GL.glPixelZoom(*zoom)
        GL.glWindowPos2i(*pos)
        if what == "GL_DEPTH":  # (the copy's color is not Mesa's: README)
            GL.glColorMask(0, 0, 0, 0)
        GL.glCopyPixels(*src, getattr(GL, what))
        GL.glColorMask(1, 1, 1, 1)
        GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_FALSE)
        GL.glPixelTransferf(GL.GL_RED_SCALE, 1.0)
    GL.glPixelZoom(1.0, 1.0)
    _show_depth_and_stencil(GL)


@pytest.mark.parametrize("kinds", [("color_mapped", "color_zoomed", "color_scaled"),
                                   ("depth", "stencil", "depth_stencil")],
                         ids=["color", "depth_stencil"])
def test_copy_pixels_from_wholly_outside_the_frame_draws_nothing(check, kinds):
    """st_CopyPixels draws nothing where _mesa_clip_readpixels leaves none of
    the source ("completely out of bounds.  Do nothing"), on its drawn path
    too: fixedfunc drew a source-sized image of zeros, as for a source partly
    outside."""
    check(lambda gl, glu: _copies_from_outside(gl, kinds), 16, 16, off_threshold=0,
          max_off_fraction=0.0)


def _copies_clipped_at_the_destination(GL, zoom):
    """Depth, stencil and depth-stencil copies (and, as a control, a biased
    color one) whose source's part inside the frame lands outside the frame
    or the scissor box, its part outside (zeros) inside them; the depth and
    stencil then shown in color."""
    _copy_test_frame(GL)
    GL.glColor4f(0.9, 0.6, 0.3, 0.7)  # (current and raster color alike: README)
    GL.glPixelZoom(*zoom)
    for src, pos, scissor, what in (((-6, 2, 8, 4), (12, 1), None, "GL_DEPTH"),
                                    ((8, -7, 6, 12), (1, -4), (1, 0, 8, 3), "GL_DEPTH"),
                                    ((2, -3, 3, 6), (6, 8), (0, 0, 16, 10), "GL_STENCIL"),
                                    ((14, 1, 4, 3), (-2, 12), None, "GL_DEPTH_STENCIL"),
                                    ((-6, 9, 8, 4), (12, 9), None, "GL_COLOR")):
        if scissor:
            GL.glEnable(GL.GL_SCISSOR_TEST)
            GL.glScissor(*scissor)
        GL.glPixelTransferf(GL.GL_RED_BIAS, 0.5)  # (color: not blit_copy_pixels' to do)
        GL.glWindowPos2i(*pos)
        GL.glCopyPixels(*src, getattr(GL, what))
        GL.glPixelTransferf(GL.GL_RED_BIAS, 0.0)
        GL.glDisable(GL.GL_SCISSOR_TEST)
    GL.glPixelZoom(1.0, 1.0)
    _show_depth_and_stencil(GL)


@pytest.mark.parametrize("zoom", [(1.0, 1.0), (2.0, 1.0)], ids=["unzoomed", "zoomed"])
def test_copy_pixels_clipped_at_the_destination(check, zoom):
    """st_CopyPixels tries blit_copy_pixels first for depth and stencil
    whenever there is no zoom and no occlusion query: it clips the source
    to the frame, then that part's destination to the frame and the scissor
    box, and draws nothing where none is left, before finding llvmpipe
    cannot blit depth or stencil; the drawn path then draws the whole
    source region, its part outside the frame zeros (zoomed, and the
    biased color copy, so).  fixedfunc drew the zeros of the unzoomed
    depth, stencil and depth-stencil copies too."""
    expected, _ = check(lambda gl, glu: _copies_clipped_at_the_destination(gl, zoom), 16, 16,
                        off_threshold=0, max_off_fraction=0.0)


def test_map_color_draw_read_back_under_the_flag(backend):
    expected = testing.run_mesa(_map_color_then_read)
    mapped, frame = expected
    assert not any(mapped) and any(frame[2::4]) and any(frame[3::4])
    assert testing.run_fixedfunc(_map_color_then_read, backend) == expected


def _listed(GL):
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    img = np.random.default_rng(9).integers(0, 256, (6, 9, 4), dtype=np.uint8)
    name = GL.glGenLists(1)
    GL.glNewList(name, GL.GL_COMPILE)
    GL.glPixelZoom(2.0, 1.5)
    GL.glPixelTransferf(GL.GL_RED_SCALE, 0.25)
    GL.glRasterPos2f(-0.9, -0.9)
    GL.glDrawPixels(9, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)  # (read now)
    GL.glPixelTransferf(GL.GL_RED_SCALE, 1.0)
    GL.glWindowPos2i(20, 20)
    GL.glCopyPixels(0, 0, 9, 6, GL.GL_COLOR)
    GL.glPixelZoom(1.0, 1.0)
    GL.glEndList()
    zoom = [float(v) for v in (GL.glGetFloatv(GL.GL_ZOOM_X), GL.glGetFloatv(GL.GL_ZOOM_Y))]
    img[:] = 0
    GL.glCallList(name)
    # the unpack store at compile time, a glPixelStorei inside the list (run
    # at once, not compiled: it changes how the next compiled image is read),
    # the pixel maps and GL_MAP_COLOR compiled, a bitmap with that store
    rng = np.random.default_rng(10)
    wide = rng.integers(0, 256, (8, 7, 4), dtype=np.uint8)
    bits = rng.integers(0, 256, 64, dtype=np.uint8)
    GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 7)
    GL.glPixelStorei(GL.GL_UNPACK_SKIP_PIXELS, 1)
    GL.glNewList(name + 1, GL.GL_COMPILE)
    GL.glPixelStorei(GL.GL_UNPACK_SKIP_ROWS, 2)
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_G_TO_G, 2, [1.0, 0.0])
    GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_TRUE)
    GL.glWindowPos2i(40, 2)
    GL.glDrawPixels(5, 4, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, wide)
    GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_FALSE)
    GL.glColor3f(1.0, 0.9, 0.2)
    GL.glWindowPos2i(40, 30)
    GL.glBitmap(20, 6, 0, 0, 0, 0, bits)
    GL.glEndList()
    skip_rows = int(GL.glGetIntegerv(GL.GL_UNPACK_SKIP_ROWS))
    for pname in ("ROW_LENGTH", "SKIP_PIXELS", "SKIP_ROWS"):
        GL.glPixelStorei(getattr(GL, "GL_UNPACK_" + pname), 0)
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_G_TO_G, 1, [0.5])
    wide[:] = 255
    bits[:] = 0
    GL.glCallList(name + 1)
    return zoom, skip_rows, float(GL.glGetPixelMapfv(GL.GL_PIXEL_MAP_G_TO_G)[1])


def test_draw_and_copy_pixels_in_a_display_list(check, backend):
    """Compiled: glPixelZoom, glPixelTransfer, glPixelMap, glDrawPixels and
    glBitmap (their data read at the compile, with the unpack store then),
    glCopyPixels; run at once: glPixelStorei (the list's next image is read
    with it), the queries."""
    expected, _ = check(lambda gl, glu: _listed(gl), 64, 64, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 50
    state = testing.run_mesa(lambda GL, GLU: _listed(GL), 64, 64)
    assert state == ([1.0, 1.0], 2, 0.0)
    assert testing.run_fixedfunc(lambda gl, glu: _listed(gl), backend, 64, 64) == state


def _draw_errors(GL, GLU=None):
    out = []

    def err(fn, *args):
        try:
            fn(*args)
        except _gl_errors() as exc:
            return int(exc.err)
        return 0
    data = bytes(256)
    out.append(err(GL.glDrawPixels, -1, 2, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, data))
    out.append(err(GL.glDrawPixels, 2, 2, 0x1234, GL.GL_UNSIGNED_BYTE, data))
    out.append(err(GL.glDrawPixels, 2, 2, GL.GL_RGBA, GL.GL_BITMAP, data))
    out.append(err(GL.glDrawPixels, 2, 2, GL.GL_RED, GL.GL_UNSIGNED_SHORT_5_6_5, data))
    out.append(err(GL.glDrawPixels, 2, 2, 0x8D99, GL.GL_UNSIGNED_BYTE, data))
    out.append(err(GL.glCopyPixels, 0, 0, -1, 2, GL.GL_COLOR))
    out.append(err(GL.glCopyPixels, 0, 0, 2, 2, 0x1234))
    GL.glBegin(GL.GL_POINTS)
    GL.glDrawPixels(2, 2, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, data)
    out.append(err(GL.glEnd))
    return out


def test_draw_and_copy_pixels_errors_are_mesas(backend):
    assert testing.run_mesa(_draw_errors) == testing.run_fixedfunc(_draw_errors, backend)


def _depth_pixels(GL):
    rng = np.random.default_rng(2)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glClearColor(0.1, 0.2, 0.3, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1, 0, 0)
    GL.glVertex3f(-1, -1, -0.8)
    GL.glVertex3f(1, -1, 0.9)
    GL.glVertex3f(0, 1, 0.0)
    GL.glEnd()
    GL.glColor3f(0.2, 0.9, 0.4)  # (the raster color: what the depth pixels' fragments show)
    for i, (t, dt) in enumerate((("GL_UNSIGNED_BYTE", np.uint8), ("GL_UNSIGNED_SHORT", np.uint16),
                                 ("GL_UNSIGNED_INT", np.uint32), ("GL_FLOAT", np.float32),
                                 ("GL_BYTE", np.int8), ("GL_SHORT", np.int16),
                                 ("GL_INT", np.int32), ("GL_HALF_FLOAT", np.float16))):
        if dt in (np.float32, np.float16):
            data = rng.uniform(-0.1, 1.1, (6, 7)).astype(dt)
        else:
            data = rng.integers(np.iinfo(dt).min, np.iinfo(dt).max, (6, 7), dtype=dt,
                                endpoint=True)
        GL.glRasterPos2f(-0.95 + (i % 4) * 0.45, -0.9 + (i // 4) * 0.5)
        GL.glDrawPixels(7, 6, GL.GL_DEPTH_COMPONENT, getattr(GL, t), data)
    GL.glPixelZoom(1.5, -1.25)
    GL.glRasterPos2f(0.1, 0.9)
    GL.glCopyPixels(2, 3, 20, 10, GL.GL_DEPTH)
    GL.glPixelZoom(1, 1)
    GL.glWindowPos2i(30, 40)
    GL.glCopyPixels(0, 0, 30, 30, GL.GL_DEPTH)
    GL.glDepthFunc(GL.GL_ALWAYS)
    GL.glColor3f(0.9, 0.9, 0.1)
    GL.glWindowPos2i(3, 45)
    GL.glCopyPixels(30, 5, 12, 8, GL.GL_DEPTH)
    GL.glDepthFunc(GL.GL_LESS)
    # the depth buffer shown as colors (read, then drawn as luminance)
    GL.glDisable(GL.GL_DEPTH_TEST)
    d = np.asarray(GL.glReadPixels(0, 0, 64, 64, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT), np.float32)
    GL.glWindowPos2i(0, 0)
    GL.glDrawPixels(64, 64, GL.GL_LUMINANCE, GL.GL_FLOAT, np.ascontiguousarray(d.T))


def test_draw_and_copy_depth_pixels(check):
    """GL_DEPTH_COMPONENT in every type at the raster position's color,
    depth tested; glCopyPixels(GL_DEPTH) zoomed, overlapping and with
    GL_ALWAYS; the depth buffer then read and drawn, all exactly Mesa's."""
    expected, _ = check(lambda gl, glu: _depth_pixels(gl), 64, 64, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 100


def _depth_image(GL):
    """A cleared frame, the depth test passing all, and a 7x6 depth image
    at (1, 1) (a copy's source): the image, (7, 6) GLfloat depths."""
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glClearColor(0.1, 0.2, 0.3, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_ALWAYS)
    data = np.linspace(0.05, 0.95, 6 * 7, dtype=np.float32).reshape(6, 7)
    GL.glWindowPos2i(1, 1)
    GL.glDrawPixels(7, 6, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT, data)  # (copy's source)
    return data


def _put_depth_image(GL, copy, data):
    """_depth_image's image again at the raster position: copied from
    (1, 1) (glCopyPixels) or drawn (glDrawPixels)."""
    if copy:
        GL.glCopyPixels(1, 1, 7, 6, GL.GL_DEPTH)
    else:
        GL.glDrawPixels(7, 6, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT, data)


def _alpha_tested_depth(GL, copy=False):
    data = _depth_image(GL)
    GL.glColor4f(0.9, 0.6, 0.3, 0.7)  # (alpha 178.5 of 255: 178, as the references)
    GL.glEnable(GL.GL_ALPHA_TEST)
    for i, (func, ref) in enumerate((("GL_GEQUAL", 1.124), ("GL_LESS", 0.8), ("GL_GREATER", 0.7),
                                     ("GL_GEQUAL", 0.7), ("GL_NEVER", 0.0), ("GL_LEQUAL", -0.3))):
        GL.glAlphaFunc(getattr(GL, func), ref)
        GL.glWindowPos2i(1 + (i % 3) * 10, 9 + (i // 3) * 10)
        _put_depth_image(GL, copy, data)
    GL.glDisable(GL.GL_ALPHA_TEST)
    # the depth buffer shown in the blue channel (read, then drawn as luminance)
    GL.glDisable(GL.GL_DEPTH_TEST)
    d = np.asarray(GL.glReadPixels(0, 0, 32, 32, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT), np.float32)
    GL.glColorMask(0, 0, 1, 0)
    GL.glWindowPos2i(0, 0)
    GL.glDrawPixels(32, 32, GL.GL_LUMINANCE, GL.GL_FLOAT, np.ascontiguousarray(d.T))
    GL.glColorMask(1, 1, 1, 1)


@pytest.mark.parametrize("copy", [False, True], ids=["draw", "copy"])
def test_depth_pixels_alpha_tested(check, copy):
    """glDrawPixels(GL_DEPTH_COMPONENT)'s and glCopyPixels(GL_DEPTH)'s
    fragments are alpha tested with the raster color's alpha (GL 2.1
    section 4.1.4; Mesa's draw_textured_quad keeps llvmpipe's
    depth-stencil-alpha state), a reference above 1 clamped: what fails
    writes neither color nor depth (fuzz seed 71028).  (The copy's current
    color is the raster color here: README's deviations.)"""
    expected, _ = check(lambda gl, glu: _alpha_tested_depth(gl, copy), 32, 32, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 30


def _fogged_textured_depth(GL, copy):
    data = _depth_image(GL)
    texels = np.array([[[255, 0, 0, 255], [0, 255, 0, 128]],
                       [[0, 0, 255, 64], [255, 255, 0, 255]]], np.uint8)
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 2, 2, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    texels)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glTexCoord2f(0.75, 0.25)
    GL.glEnable(GL.GL_FOG)
    GL.glFogi(GL.GL_FOG_MODE, GL.GL_LINEAR)
    GL.glFogf(GL.GL_FOG_START, -1.0)
    GL.glFogf(GL.GL_FOG_END, 0.5)
    GL.glFogfv(GL.GL_FOG_COLOR, [0.2, 0.9, 0.4, 1.0])
    GL.glColor4ub(230, 153, 77, 255)  # (bytes: the frame's own)
    for i, textured in enumerate((False, True)):
        if textured:
            GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glWindowPos2i(1 + 10 * i, 12)
        _put_depth_image(GL, copy, data)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glDisable(GL.GL_FOG)
    GL.glRasterPos2f(0.2, 0.2)  # (a color image beside, fogged and textured: the scene's fog
    GL.glEnable(GL.GL_FOG)      # and texture are on for what uses them)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glDrawPixels(2, 2, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, texels)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glDisable(GL.GL_FOG)


@pytest.mark.parametrize("copy", [False, True], ids=["draw", "copy"])
def test_depth_pixels_neither_textured_nor_fogged(check, copy):
    """glDrawPixels(GL_DEPTH_COMPONENT) and glCopyPixels(GL_DEPTH) under
    fog and a texture: their fragments keep the raster color, in Mesa and
    here (GL 2.1 section 4.3.2 would texture and fog them: README), while a
    color image beside them is fogged and textured."""
    expected, _ = check(lambda gl, glu: _fogged_textured_depth(gl, copy), 32, 32,
                        off_threshold=0, max_off_fraction=0.0)
    color = np.array([230, 153, 77], np.uint8)  # (the raster color)
    rows = expected[::-1]  # (bottom row first, as the window positions)
    for x in (1, 11):
        assert np.array_equal(rows[12:18, x:x + 7, :3], np.broadcast_to(color, (6, 7, 3)))
    assert not np.array_equal(rows[19, 19, :3], [255, 0, 0])  # (the color image: fogged)


def _fogged_alpha_tested(GL):
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    img = np.random.default_rng(11).integers(0, 256, (8, 12, 4), dtype=np.uint8)
    GL.glEnable(GL.GL_ALPHA_TEST)
    GL.glAlphaFunc(GL.GL_GREATER, 0.4)
    GL.glRasterPos2f(-0.9, -0.9)
    GL.glDrawPixels(12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glDisable(GL.GL_ALPHA_TEST)
    GL.glEnable(GL.GL_FOG)
    GL.glFogi(GL.GL_FOG_MODE, GL.GL_LINEAR)
    GL.glFogf(GL.GL_FOG_START, -1.0)
    GL.glFogf(GL.GL_FOG_END, 2.0)
    GL.glFogfv(GL.GL_FOG_COLOR, [0.9, 0.5, 0.1, 1.0])
    GL.glRasterPos2f(0.1, 0.1)
    GL.glDrawPixels(12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glDisable(GL.GL_FOG)


def test_draw_pixels_alpha_test_and_fog(check):
    """The fragment stage of glDrawPixels: alpha tested, and fogged at
    coordinate 0 as Mesa's pass-through vertex shader leaves it."""
    expected, _ = check(lambda gl, glu: _fogged_alpha_tested(gl), 32, 32, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 50


def _stencil_pixels(GL):
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glClearColor(0.1, 0.2, 0.3, 1)
    GL.glClearStencil(0x0F)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    rng = np.random.default_rng(4)
    for i, (t, dt) in enumerate((("GL_UNSIGNED_BYTE", np.uint8), ("GL_UNSIGNED_SHORT", np.uint16),
                                 ("GL_INT", np.int32), ("GL_FLOAT", np.float32))):
        data = rng.integers(0, 300, (6, 7)).astype(dt)
        GL.glRasterPos2f(-0.95 + i * 0.45, -0.9)
        GL.glDrawPixels(7, 6, GL.GL_STENCIL_INDEX, getattr(GL, t), data)
    GL.glPixelTransferi(GL.GL_INDEX_SHIFT, 2)
    GL.glPixelTransferi(GL.GL_INDEX_OFFSET, 3)
    GL.glStencilMask(0x3C)
    GL.glPixelZoom(2.0, -1.5)
    GL.glRasterPos2f(-0.9, 0.9)
    GL.glDrawPixels(7, 6, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_BYTE,
                    rng.integers(0, 256, (6, 7), dtype=np.uint8))
    GL.glPixelZoom(1.0, 1.0)
    GL.glStencilMask(0xFF)
    GL.glPixelTransferi(GL.GL_INDEX_SHIFT, 0)
    GL.glPixelTransferi(GL.GL_INDEX_OFFSET, 0)
    GL.glPixelMapuiv(GL.GL_PIXEL_MAP_S_TO_S, 4, [200, 17, 99, 5])
    GL.glPixelTransferi(GL.GL_MAP_STENCIL, 1)
    GL.glRasterPos2f(0.3, 0.3)
    GL.glDrawPixels(7, 6, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_BYTE,
                    rng.integers(0, 256, (6, 7), dtype=np.uint8))
    GL.glPixelTransferi(GL.GL_MAP_STENCIL, 0)
    GL.glWindowPos2i(40, 40)
    GL.glCopyPixels(2, 2, 20, 10, GL.GL_STENCIL)
    GL.glPixelZoom(1.5, 1.5)
    GL.glWindowPos2i(10, 20)
    GL.glCopyPixels(0, 0, 16, 12, GL.GL_STENCIL)
    GL.glPixelZoom(1.0, 1.0)
    # the stencil buffer shown as colors
    s = np.asarray(GL.glReadPixels(0, 0, 64, 64, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_BYTE))
    GL.glWindowPos2i(0, 0)
    GL.glDrawPixels(64, 64, GL.GL_LUMINANCE, GL.GL_UNSIGNED_BYTE,
                    np.ascontiguousarray(np.frombuffer(bytes(s), np.uint8)))


def test_draw_and_copy_stencil_pixels(check):
    """GL_STENCIL_INDEX in several types, with the write mask, zoom, index
    shift and offset and GL_MAP_STENCIL; glCopyPixels(GL_STENCIL); the
    stencil buffer then read back and drawn, exactly as on Mesa."""
    expected, _ = check(lambda gl, glu: _stencil_pixels(gl), 64, 64, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 100


def _stencil_reads(GL, GLU=None):
    out = []
    GL.glClearStencil(0x35)
    GL.glClear(GL.GL_STENCIL_BUFFER_BIT)
    GL.glPixelMapuiv(GL.GL_PIXEL_MAP_S_TO_S, 4, [200, 17, 99, 5])
    for shift, offset, m in ((0, 0, 0), (2, 3, 0), (0, 0, 1), (-1, 5, 1), (3, -7, 0), (-9, -2, 0)):
        GL.glPixelTransferi(GL.GL_INDEX_SHIFT, shift)
        GL.glPixelTransferi(GL.GL_INDEX_OFFSET, offset)
        GL.glPixelTransferi(GL.GL_MAP_STENCIL, m)
        for t in ("GL_UNSIGNED_BYTE", "GL_FLOAT", "GL_UNSIGNED_SHORT", "GL_BYTE", "GL_SHORT",
                  "GL_INT", "GL_UNSIGNED_INT", "GL_HALF_FLOAT"):
            r = GL.glReadPixels(0, 0, 2, 1, GL.GL_STENCIL_INDEX, getattr(GL, t))
            out.append((t, type(r).__name__, np.shape(r), np.asarray(r).tobytes()))
    return out


def test_read_stencil_pixels_with_index_transfer(backend):
    """glReadPixels(GL_STENCIL_INDEX) in every type, shifted, offset and
    mapped in 8 bits as Mesa's _mesa_pack_stencil_span does."""
    expected = testing.run_mesa(_stencil_reads, 8, 8)
    assert len({e[3] for e in expected}) > 10
    assert expected == testing.run_fixedfunc(_stencil_reads, backend, 8, 8)


def _map_color_draw(GL):
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    img = np.random.default_rng(12).integers(0, 256, (8, 12, 4), dtype=np.uint8)
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_R_TO_R, 4, [0.9, 0.1, 0.6, 0.3])
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_G_TO_G, 2, [1.0, 0.0])
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_B_TO_B, 8, [0.0, 0.5, 0.25, 1.0, 0.75, 0.125, 0.875, 0.3])
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_A_TO_A, 3, [0.4, 0.7, 1.0])
    GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_TRUE)
    GL.glRasterPos2f(-0.9, -0.9)
    GL.glDrawPixels(12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glPixelTransferf(GL.GL_RED_SCALE, 0.7)
    GL.glPixelTransferf(GL.GL_GREEN_BIAS, 0.2)
    GL.glRasterPos2f(0.1, -0.9)
    GL.glDrawPixels(12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glWindowPos2i(2, 20)
    GL.glCopyPixels(0, 0, 30, 10, GL.GL_COLOR)
    GL.glDisable(GL.GL_BLEND)
    GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_FALSE)
    GL.glPixelTransferf(GL.GL_RED_SCALE, 1.0)
    GL.glPixelTransferf(GL.GL_GREEN_BIAS, 0.0)


def test_draw_and_copy_pixels_map_color(check):
    """GL_MAP_COLOR as Mesa 22.3 draws it: the maps in its 256 x 256 RGBA8
    table, R and G looked up there, B and A (its NIR lowering's second lookup
    names no texture) from the image itself at (B, A)."""
    expected, _ = check(lambda gl, glu: _map_color_draw(gl), 32, 32, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 100



def _map_color_textured(GL):
    """GL_MAP_COLOR with texturing: a 2D RGBA texture on unit 0 (linear,
    repeating: the second map lookup samples it nearest and clamped), a
    luminance one, a 1D one, unit 1 alone, units 0 and 1, units 0 to 2."""
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    rng = np.random.default_rng(14)
    img = rng.integers(0, 256, (8, 12, 4), dtype=np.uint8)
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_R_TO_R, 4, [0.9, 0.1, 0.6, 0.3])
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_G_TO_G, 2, [1.0, 0.0])
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_B_TO_B, 8, [0.0, 0.5, 0.25, 1.0, 0.75, 0.125, 0.875, 0.3])
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_A_TO_A, 3, [0.4, 0.7, 1.0])
    GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_TRUE)
    names = GL.glGenTextures(3)
    GL.glBindTexture(GL.GL_TEXTURE_2D, names[0])
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 5, 3, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    rng.integers(0, 256, (3, 5, 4), dtype=np.uint8))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexCoord2f(0.3, 0.6)
    GL.glRasterPos2f(-0.9, -0.9)
    GL.glDrawPixels(12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glPixelTransferf(GL.GL_RED_SCALE, 0.7)
    GL.glPixelTransferf(GL.GL_BLUE_BIAS, 0.2)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_ADD)
    GL.glRasterPos2f(0.1, -0.9)
    GL.glDrawPixels(12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glWindowPos2i(2, 40)
    GL.glCopyPixels(0, 0, 30, 10, GL.GL_COLOR)
    GL.glBindTexture(GL.GL_TEXTURE_2D, names[1])
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_LUMINANCE, 4, 4, 0, GL.GL_LUMINANCE,
                    GL.GL_UNSIGNED_BYTE, rng.integers(0, 256, (4, 4), dtype=np.uint8))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glWindowPos2i(34, 2)
    GL.glDrawPixels(12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img[::-1].copy())
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glBindTexture(GL.GL_TEXTURE_1D, names[2])
    GL.glTexImage1D(GL.GL_TEXTURE_1D, 0, GL.GL_RGB, 8, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                    rng.integers(0, 256, (8, 3), dtype=np.uint8))
    GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glEnable(GL.GL_TEXTURE_1D)
    GL.glWindowPos2i(34, 14)
    GL.glDrawPixels(12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img[:, ::-1].copy())
    GL.glDisable(GL.GL_TEXTURE_1D)
    GL.glActiveTexture(GL.GL_TEXTURE1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, names[0])
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glWindowPos2i(34, 26)
    GL.glDrawPixels(12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img[::-1, ::-1].copy())
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glBindTexture(GL.GL_TEXTURE_2D, names[1])
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glWindowPos2i(34, 38)
    GL.glDrawPixels(12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glActiveTexture(GL.GL_TEXTURE2)
    GL.glBindTexture(GL.GL_TEXTURE_1D, names[2])
    GL.glEnable(GL.GL_TEXTURE_1D)
    GL.glWindowPos2i(2, 20)
    GL.glDrawPixels(12, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img[::-1].copy())
    GL.glDisable(GL.GL_TEXTURE_1D)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glActiveTexture(GL.GL_TEXTURE1)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_FALSE)
    GL.glPixelTransferf(GL.GL_RED_SCALE, 1.0)
    GL.glPixelTransferf(GL.GL_BLUE_BIAS, 0.0)


def test_draw_and_copy_pixels_map_color_textured(check):
    """GL_MAP_COLOR with texturing, as Mesa 22.3 draws it: the image then
    takes sampler slot 1 and the nameless second map lookup reads slot 0,
    the highest enabled unit's texture (nearest, clamped), at (B, A) for B
    and A."""
    expected, _ = check(lambda gl, glu: _map_color_textured(gl), 48, 48, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 100


def _pushed_pixel_mode(GL):
    """glPushAttrib(GL_PIXEL_MODE_BIT) around a zoom, scale, bias, the
    color and stencil maps and the read buffer: drawn with them inside,
    with the popped state after."""
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClearStencil(0x0F)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    rng = np.random.default_rng(16)
    img = rng.integers(0, 256, (5, 6, 4), dtype=np.uint8)
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_R_TO_R, 2, [0.0, 1.0])
    GL.glPixelMapuiv(GL.GL_PIXEL_MAP_S_TO_S, 2, [7, 200])
    GL.glPixelZoom(1.5, 1.0)
    GL.glPushAttrib(GL.GL_PIXEL_MODE_BIT)
    GL.glPixelZoom(2.0, -2.0)
    GL.glPixelTransferf(GL.GL_GREEN_SCALE, 0.3)
    GL.glPixelTransferf(GL.GL_ALPHA_BIAS, 0.4)
    GL.glPixelTransferi(GL.GL_MAP_COLOR, 1)
    GL.glPixelTransferi(GL.GL_MAP_STENCIL, 1)
    GL.glPixelTransferf(GL.GL_DEPTH_SCALE, 0.5)
    GL.glReadBuffer(GL.GL_FRONT)
    for popped in (False, True):
        if popped:
            GL.glPopAttrib()
        GL.glWindowPos2i(2 + 16 * popped, 14)
        GL.glDrawPixels(6, 5, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
        GL.glWindowPos2i(2 + 16 * popped, 18)
        GL.glDrawPixels(6, 5, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_BYTE, img[..., 0].copy())
        GL.glWindowPos2i(2 + 16 * popped, 28)
        GL.glDrawPixels(6, 5, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_SHORT,
                        img[..., 1].astype(np.uint16) * 3)
    s = np.asarray(GL.glReadPixels(0, 0, 32, 32, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_BYTE))
    GL.glWindowPos2i(0, 32)  # (the stencil buffer shown as colors)
    GL.glDrawPixels(32, 32, GL.GL_LUMINANCE, GL.GL_UNSIGNED_BYTE,
                    np.ascontiguousarray(np.frombuffer(bytes(s), np.uint8)))


def test_push_attrib_pixel_mode_bit_draws(check):
    """What GL_PIXEL_MODE_BIT restores is what glDrawPixels draws with
    after the pop (the state queries: test_issue11_surface.py).  As in Mesa,
    GL_MAP_STENCIL maps the GL_UNSIGNED_SHORT stencil image, not the
    GL_UNSIGNED_BYTE one (memcpy'd into its S8 texture)."""
    expected, _ = check(lambda gl, glu: _pushed_pixel_mode(gl), 32, 64, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 40

def _tex_images(GL, GLU=None, transfer=True):
    out = []
    rng = np.random.default_rng(5)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)

    def on():
        if transfer:
            for p, v in (("RED_SCALE", 0.6), ("GREEN_BIAS", 0.3), ("ALPHA_SCALE", 1.8),
                         ("BLUE_SCALE", -0.5), ("BLUE_BIAS", 0.75)):
                GL.glPixelTransferf(getattr(GL, "GL_" + p), v)

    def off():
        for p, v in (("RED_SCALE", 1.0), ("GREEN_BIAS", 0.0), ("ALPHA_SCALE", 1.0),
                     ("BLUE_SCALE", 1.0), ("BLUE_BIAS", 0.0)):
            GL.glPixelTransferf(getattr(GL, "GL_" + p), v)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    for internal in ("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_ALPHA", "GL_LUMINANCE_ALPHA",
                     "GL_INTENSITY", "GL_RGBA16", "GL_RGB5_A1"):
        for fmt, typ, data in (
                ("GL_RGBA", "GL_UNSIGNED_BYTE", rng.integers(0, 256, (3, 5, 4), dtype=np.uint8)),
                ("GL_LUMINANCE", "GL_UNSIGNED_SHORT",
                 rng.integers(0, 65536, (3, 5), dtype=np.uint16)),
                ("GL_RGB", "GL_FLOAT", rng.uniform(-0.2, 1.2, (3, 5, 3)).astype(np.float32)),
                ("GL_BGRA", "GL_UNSIGNED_SHORT_4_4_4_4_REV",
                 rng.integers(0, 65536, (3, 5), dtype=np.uint16)),
                ("GL_RGBA", "GL_BYTE", rng.integers(-128, 128, (3, 5, 4), dtype=np.int8))):
            on()
            GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, getattr(GL, internal), 5, 3, 0,
                            getattr(GL, fmt), getattr(GL, typ), data)
            got = GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, GL.GL_FLOAT)  # (no transfer)
            off()
            out.append((internal, fmt, typ, np.asarray(got).tobytes()))
    on()
    GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 1, 1, 2, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                       np.full((1, 2, 4), 200, np.uint8))
    off()
    out.append(("sub", np.asarray(GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA,
                                                   GL.GL_FLOAT)).tobytes()))
    return out


def test_tex_image_applies_pixel_transfer(backend):
    """glTexImage2D / glTexSubImage2D under scale and bias, for several base
    and sized internal formats and client types, stored as Mesa's texstore
    stores them (through RGBA float); glGetTexImage of a color texture
    applies none (Mesa's get_tex_rgba passes only IMAGE_CLAMP_BIT)."""
    expected = testing.run_mesa(_tex_images)
    plain = testing.run_mesa(lambda GL, GLU: _tex_images(GL, transfer=False))
    assert sum(e != p for e, p in zip(expected, plain)) > 35  # (it applies)
    assert expected == testing.run_fixedfunc(_tex_images, backend)


def _depth_tex_images(GL, GLU=None, transfer=True):
    """Depth textures of each internal format from each client type under
    depth scale and bias (glTexImage2D, glTexSubImage2D), read back."""
    rng = np.random.default_rng(15)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)

    def scale(on):
        GL.glPixelTransferf(GL.GL_DEPTH_SCALE, 0.63 if on and transfer else 1.0)
        GL.glPixelTransferf(GL.GL_DEPTH_BIAS, 0.21 if on and transfer else 0.0)
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    out = []
    for internal in ("GL_DEPTH_COMPONENT", "GL_DEPTH_COMPONENT16", "GL_DEPTH_COMPONENT24",
                     "GL_DEPTH_COMPONENT32"):
        for typ, dt in (("GL_UNSIGNED_BYTE", np.uint8), ("GL_SHORT", np.int16),
                        ("GL_UNSIGNED_INT", np.uint32), ("GL_FLOAT", np.float32),
                        ("GL_INT", np.int32)):
            if dt == np.float32:
                data = rng.uniform(-0.3, 1.3, (3, 5)).astype(dt)
            else:
                data = rng.integers(np.iinfo(dt).min, np.iinfo(dt).max, (3, 5), dtype=dt,
                                    endpoint=True)
            scale(True)
            GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, getattr(GL, internal), 5, 3, 0,
                            GL.GL_DEPTH_COMPONENT, getattr(GL, typ), data)
            GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 1, 1, 2, 1, GL.GL_DEPTH_COMPONENT,
                               getattr(GL, typ), np.ascontiguousarray(data[:1, :2]))
            scale(False)  # (glGetTexImage under depth scale: test_deviations.py)
            for read in ("GL_FLOAT", "GL_UNSIGNED_INT"):
                out.append(np.asarray(GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_DEPTH_COMPONENT,
                                                       getattr(GL, read))).tobytes())
    return out


def test_depth_tex_image_applies_depth_scale_and_bias(backend):
    """GL_DEPTH_SCALE / GL_DEPTH_BIAS on depth glTexImage2D and
    glTexSubImage2D (_mesa_unpack_depth_span in Mesa's texstore), every
    internal format and several types, bit for bit."""
    expected = testing.run_mesa(_depth_tex_images)
    plain = testing.run_mesa(lambda GL, GLU: _depth_tex_images(GL, transfer=False))
    assert all(e != p for e, p in zip(expected, plain))  # (it applies, stored and read)
    assert expected == testing.run_fixedfunc(_depth_tex_images, backend)


def _depth_scaled(GL):
    rng = np.random.default_rng(6)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_ALWAYS)
    GL.glColor3f(0.5, 0.7, 0.9)
    GL.glPixelTransferf(GL.GL_DEPTH_SCALE, 0.63)
    GL.glPixelTransferf(GL.GL_DEPTH_BIAS, 0.21)
    for i, (t, dt) in enumerate((("GL_UNSIGNED_BYTE", np.uint8), ("GL_UNSIGNED_SHORT", np.uint16),
                                 ("GL_UNSIGNED_INT", np.uint32), ("GL_FLOAT", np.float32),
                                 ("GL_BYTE", np.int8), ("GL_SHORT", np.int16),
                                 ("GL_INT", np.int32), ("GL_HALF_FLOAT", np.float16))):
        if dt in (np.float32, np.float16):
            data = rng.uniform(-0.3, 1.3, (6, 7)).astype(dt)
        else:
            data = rng.integers(np.iinfo(dt).min, np.iinfo(dt).max, (6, 7), dtype=dt,
                                endpoint=True)
        GL.glWindowPos2i(1 + (i % 4) * 8, 1 + (i // 4) * 8)
        GL.glDrawPixels(7, 6, GL.GL_DEPTH_COMPONENT, getattr(GL, t), data)
    GL.glPixelTransferf(GL.GL_DEPTH_SCALE, 1.0)
    GL.glPixelTransferf(GL.GL_DEPTH_BIAS, 0.0)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    return np.asarray(GL.glReadPixels(0, 0, 32, 16, GL.GL_DEPTH_COMPONENT,
                                      GL.GL_UNSIGNED_INT)).tobytes()


def test_draw_depth_pixels_scale_and_bias(backend):
    """GL_DEPTH_SCALE and GL_DEPTH_BIAS on glDrawPixels' depth values, every
    type: the depth buffer's bits equal Mesa's."""
    expected = testing.run_mesa(lambda GL, GLU: _depth_scaled(GL), 32, 32)
    assert len(set(np.frombuffer(expected, np.uint32).tolist())) > 200
    assert expected == testing.run_fixedfunc(lambda gl, glu: _depth_scaled(gl), backend, 32, 32)


def _draw_raw(GL, w, h, fmt, typ, data):
    """glDrawPixels with bytes through its raw entry point: PyOpenGL's image
    converter has no array type for the packed depth-stencil types (a
    KeyError, in fixedfunc's gl too), so on fixedfunc the state's command
    under it, with the UNPACK store as it is."""
    data = np.ascontiguousarray(data).tobytes()
    if GL.__name__.startswith("OpenGL"):
        from OpenGL.raw.GL.VERSION.GL_1_0 import glDrawPixels
        return glDrawPixels(w, h, fmt, typ, data)
    from fixedfunc import context
    state = context.current().state
    return state.draw_pixels(w, h, fmt, typ, (data, state.raster.pixel_store[1]))


def _depth_stencil_pixels(GL):
    rng = np.random.default_rng(8)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glClearStencil(0x21)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    words = rng.integers(0, 2**32, (6, 7), dtype=np.uint64).astype(np.uint32)
    GL.glWindowPos2i(2, 3)
    _draw_raw(GL, 7, 6, 0x84F9, 0x84FA, words)
    pairs = np.zeros((6, 7, 2), np.uint32)
    pairs[..., 0] = rng.uniform(0, 1, (6, 7)).astype(np.float32).view(np.uint32)
    pairs[..., 1] = rng.integers(0, 256, (6, 7))
    GL.glStencilMask(0x7E)
    GL.glPixelZoom(1.5, 2.0)
    GL.glWindowPos2i(12, 3)
    _draw_raw(GL, 7, 6, 0x84F9, 0x8DAD, pairs)
    GL.glStencilMask(0xFF)
    GL.glPixelZoom(1.0, 1.0)
    GL.glWindowPos2i(4, 20)
    GL.glCopyPixels(0, 0, 25, 10, 0x84F9)
    if GL.__name__.startswith("OpenGL"):  # (the raw call: as _draw_raw)
        import ctypes
        from OpenGL.raw.GL.VERSION.GL_1_0 import glReadPixels
        buf = (ctypes.c_ubyte * (32 * 32 * 4))()
        glReadPixels(0, 0, 32, 32, 0x84F9, 0x84FA, buf)
        zs = bytes(buf)
    else:
        from fixedfunc import context
        zs = context.current().state.pixel.read_pixels(0, 0, 32, 32, 0x84F9, 0x84FA)
    return [zs, np.asarray(GL.glReadPixels(0, 0, 32, 32, GL.GL_RGBA,
                                           GL.GL_UNSIGNED_BYTE)).tobytes()]


def test_draw_and_copy_depth_stencil_pixels(backend):
    """GL_DEPTH_STENCIL in both of its types and glCopyPixels(GL_DEPTH_STENCIL):
    depth and stencil as Mesa writes them (no color), bit for bit."""
    expected = testing.run_mesa(lambda GL, GLU: _depth_stencil_pixels(GL), 32, 32)
    assert len(set(np.frombuffer(expected[0], np.uint32).tolist())) > 90
    actual = testing.run_fixedfunc(lambda gl, glu: _depth_stencil_pixels(gl), backend, 32, 32)
    assert expected == actual



def _read_zs(GL, type):
    """glReadPixels(GL_DEPTH_STENCIL) of the frame (PyOpenGL's raw call: as
    _draw_raw)."""
    size = 32 * 32 * (8 if type == 0x8DAD else 4)
    if GL.__name__.startswith("OpenGL"):
        import ctypes
        from OpenGL.raw.GL.VERSION.GL_1_0 import glReadPixels
        buf = (ctypes.c_ubyte * size)()
        glReadPixels(0, 0, 32, 32, 0x84F9, type, buf)
        return bytes(buf)
    from fixedfunc import context
    return context.current().state.pixel.read_pixels(0, 0, 32, 32, 0x84F9, type)


def _depth_stencil_transfer(GL, apply=True):
    """GL_DEPTH_STENCIL draws, copies and reads under depth scale and bias,
    GL_MAP_STENCIL and index shift and offset, one setting at a time (or
    none, without ``apply``)."""
    rng = np.random.default_rng(9)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelMapuiv(GL.GL_PIXEL_MAP_S_TO_S, 4, [200, 17, 99, 5])
    settings = ((), (("GL_DEPTH_SCALE", 0.63), ("GL_DEPTH_BIAS", 0.21)),
                (("GL_MAP_STENCIL", 1),), (("GL_INDEX_SHIFT", 2), ("GL_INDEX_OFFSET", 3)),
                (("GL_DEPTH_SCALE", 1.4), ("GL_MAP_STENCIL", 1), ("GL_INDEX_SHIFT", -1)))
    out = []
    for setting in settings:
        # (new images each time: Mesa's drawpixels cache would otherwise
        # redraw the texture made under the previous setting, see README)
        words = rng.integers(0, 2**32, (6, 7), dtype=np.uint64).astype(np.uint32)
        pairs = np.zeros((6, 7, 2), np.uint32)
        pairs[..., 0] = rng.uniform(-0.2, 1.2, (6, 7)).astype(np.float32).view(np.uint32)
        pairs[..., 1] = rng.integers(0, 256, (6, 7))
        GL.glClearStencil(0x21)
        GL.glClear(GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
        for name, value in setting * apply:
            GL.glPixelTransferf(getattr(GL, name), value)
        GL.glWindowPos2i(2, 3)
        _draw_raw(GL, 7, 6, 0x84F9, 0x84FA, words)
        GL.glWindowPos2i(12, 3)
        _draw_raw(GL, 7, 6, 0x84F9, 0x8DAD, pairs)
        GL.glWindowPos2i(4, 20)
        GL.glCopyPixels(0, 0, 25, 10, 0x84F9)
        GL.glWindowPos2i(22, 12)
        GL.glCopyPixels(0, 0, 8, 8, GL.GL_DEPTH)
        GL.glWindowPos2i(22, 22)
        GL.glCopyPixels(0, 0, 8, 8, GL.GL_STENCIL)
        out += [_read_zs(GL, 0x84FA), _read_zs(GL, 0x8DAD)]
        for name, _ in setting:
            GL.glPixelTransferf(getattr(GL, name), 1.0 if name == "GL_DEPTH_SCALE" else 0.0)
        out.append(_read_zs(GL, 0x84FA))
    return out


def test_depth_stencil_pixels_under_pixel_transfer(backend):
    """As Mesa 22.3: glDrawPixels(GL_DEPTH_STENCIL) scales and biases the
    depth and maps the stencil (its texstore), but a GL_UNSIGNED_INT_24_8
    image without depth scale or bias is copied as it is (no map), and the
    index shift and offset never apply; glCopyPixels applies none of them;
    glReadPixels(GL_DEPTH_STENCIL) applies all of them."""
    expected = testing.run_mesa(lambda GL, GLU: _depth_stencil_transfer(GL), 32, 32)
    plain = testing.run_mesa(lambda GL, GLU: _depth_stencil_transfer(GL, False), 32, 32)
    assert all(expected[k] != plain[k] for k in range(3, 15) if k % 3 != 2)  # (they apply)
    actual = testing.run_fixedfunc(lambda gl, glu: _depth_stencil_transfer(gl), backend, 32, 32)
    assert [i for i, (e, a) in enumerate(zip(expected, actual)) if e != a] == []

def _typed_draws(GL):
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    rng = np.random.default_rng(13)
    for i, (suffix, dt) in enumerate((("ub", np.uint8), ("b", np.int8), ("us", np.uint16),
                                      ("s", np.int16), ("ui", np.uint32), ("i", np.int32),
                                      ("f", np.float32))):
        if dt == np.float32:
            data = rng.uniform(0, 1, (5, 4, 3)).astype(dt)
        else:
            data = rng.integers(np.iinfo(dt).min, np.iinfo(dt).max, (5, 4, 3), dtype=dt,
                                endpoint=True)
        GL.glWindowPos2i(1 + (i % 4) * 7, 1 + (i // 4) * 7)
        getattr(GL, "glDrawPixels" + suffix)(GL.GL_RGB, data)  # (5 wide, 4 high)


def test_typed_draw_pixels_are_pyopengls(check):
    expected, _ = check(lambda gl, glu: _typed_draws(gl), 32, 32, off_threshold=0,
                        max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 100


_STORE = (("ROW_LENGTH", 6), ("SKIP_ROWS", 1), ("SKIP_PIXELS", 1), ("ALIGNMENT", 8),
          ("IMAGE_HEIGHT", 5), ("SKIP_IMAGES", 1))


def _client_calls(gl):
    """Every call that reads or writes client pixel memory: (name, takes
    data in, call(buffer), a query of what it changes)."""
    t2, t1, t3 = gl.GL_TEXTURE_2D, gl.GL_TEXTURE_1D, gl.GL_TEXTURE_3D
    rgba, ub = gl.GL_RGBA, gl.GL_UNSIGNED_BYTE

    def width(target):
        return lambda: int(gl.glGetTexLevelParameteriv(target, 0, gl.GL_TEXTURE_WIDTH))
    frame = lambda: np.asarray(gl.glReadPixels(0, 0, 8, 8, rgba, ub, outputType=None)).tobytes()
    return (
        ("glDrawPixels", True, lambda d: gl.glDrawPixels(4, 4, rgba, ub, d), frame),
        ("glTexImage1D", True, lambda d: gl.glTexImage1D(t1, 0, rgba, 4, 0, rgba, ub, d),
         width(t1)),
        ("glTexImage2D", True, lambda d: gl.glTexImage2D(t2, 0, rgba, 4, 4, 0, rgba, ub, d),
         width(t2)),
        ("glTexImage3D", True, lambda d: gl.glTexImage3D(t3, 0, rgba, 4, 4, 2, 0, rgba, ub, d),
         width(t3)),
        ("glTexSubImage2D", True,
         lambda d: gl.glTexSubImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, 0, 0, 4, 4, rgba, ub,
                                      d),
         lambda: np.asarray(gl.glGetTexImage(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, rgba,
                                             ub)).tobytes()),
        ("glBitmap", True, lambda d: gl.glBitmap(20, 4, 0, 0, 1, 0, d),
         lambda: tuple(gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION))),
        ("glPolygonStipple", True, lambda d: gl.glPolygonStipple(d),
         lambda: gl.glGetPolygonStipple().tobytes()),
        ("glPixelMap", True, lambda d: gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 32, d),
         lambda: int(gl.glGetIntegerv(gl.GL_PIXEL_MAP_R_TO_R_SIZE))),
        ("glReadPixels", False, lambda d: gl.glReadPixels(0, 0, 4, 4, rgba, ub, d), None),
        ("glGetTexImage", False, lambda d: gl.glGetTexImage(t2, 0, rgba, ub, d), None),
        ("glGetPolygonStipple", False, lambda d: gl.glGetPolygonStipple(d), None),
        ("glGetPixelMap", False, lambda d: gl.glGetPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, d), None))


def _forms(n, data_in):
    """A buffer of n bytes in each of PyOpenGL's forms (lists and bytes only
    as input)."""
    forms = {"numpy": np.full(n, 0xA5, np.uint8), "bytearray": bytearray(b"\xa5" * n),
             "ctypes": (ctypes.c_ubyte * n)(*([0xA5] * n))}
    if data_in:
        forms.update(bytes=b"\xa5" * n, list=[0xA5] * n)
    return forms


def _value_forms(n):
    """n GLfloat values in each of PyOpenGL's forms (bytes and ctypes as
    raw data)."""
    values = np.linspace(0, 1, n, dtype=np.float32)
    return {"numpy": values, "list": values.tolist(), "bytes": values.tobytes(),
            "bytearray": bytearray(values.tobytes()), "ctypes": (ctypes.c_float * n)(*values)}


def _undersized(gl, glu):
    """Each call with a buffer one byte short of what the pixel store asks
    for (or, for the pixel maps, one value short), in each form: its error;
    then the buffer of exactly that size (or one value more, where a map
    counts values): no error."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    np.arange(64, dtype=np.uint8))
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, gl.glGenTextures(1))
    gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, np.arange(64, dtype=np.uint8))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, 64, np.linspace(0, 1, 64, dtype=np.float32))
    gl.glWindowPos2i(1, 1)
    out = {}

    def store(on):
        for pname, value in _STORE:
            value = value if on else (4 if pname == "ALIGNMENT" else 0)
            gl.glPixelStorei(getattr(gl, "GL_UNPACK_" + pname), value)
            gl.glPixelStorei(getattr(gl, "GL_PACK_" + pname), value)
    for name, data_in, call, plain_query in _client_calls(gl):
        def query(plain_query=plain_query):
            store(False)
            try:
                return plain_query()
            finally:
                store(True)
        store(True)
        need = {"glPixelMap": 32 * 4, "glGetPixelMap": 64 * 4}.get(name)
        if need is None:  # the size the error names, checked below both ways
            try:
                call(np.zeros(1, np.uint8))
            except ValueError as exc:
                need = int(re.search(r"needs? (\d+) bytes", str(exc)).group(1))
        forms = _forms(need - 1, data_in) if name != "glPixelMap" else _value_forms(31)
        for form, buf in forms.items():
            before = query() if plain_query else None
            try:
                call(buf)
                out[name, form] = "no error"
            except ValueError as exc:
                message = str(exc)
                out[name, form] = (name in message and str(need if name != "glPixelMap" else 32)
                                   in message,
                                   query() == before if plain_query else
                                   bytes(buf) == b"\xa5" * (need - 1))
            assert gl.glGetError() == 0
        call(np.full(need, 0xA5, np.uint8) if name != "glPixelMap" else _value_forms(32)["bytes"])
        assert gl.glGetError() == 0
        out[name] = need
    # PyOpenGL's own arrays (128 bytes; the level's size) under a pack store
    # that needs more: SetupPixelRead resets neither row length nor skips
    for key, call in (("owned stipple", gl.glGetPolygonStipple),
                      ("owned tex image", lambda: gl.glGetTexImage(gl.GL_TEXTURE_2D, 0,
                                                                   gl.GL_RGBA,
                                                                   gl.GL_UNSIGNED_BYTE))):
        try:
            call()
        except ValueError as exc:
            out[key] = str(exc)
    return out


def test_undersized_pixel_buffers_raise_and_touch_nothing():
    """Every call reading or writing client pixel memory, under a pixel
    store with row length, skips, alignment and image height: a buffer one
    byte short (numpy, bytes, bytearray, ctypes, list) is the call's
    ValueError naming both sizes, and neither the state nor the buffer
    changes (PyOpenGL hands Mesa the pointer, which reads or writes past it);
    the buffer of the size it names is enough."""
    out = testing.run_fixedfunc(_undersized, "egl", 8, 8)
    sizes = {k: v for k, v in out.items() if isinstance(k, str)}
    # (rows of 6 pixels aligned to 8 bytes, a row and a pixel skipped; 3D images of 5 rows)
    assert sizes["glDrawPixels"] == 24 + 4 + 3 * 24 + 16
    assert sizes["glTexImage3D"] == 5 * 24 + 24 + 4 + 5 * 24 + 3 * 24 + 16
    assert sizes["glPolygonStipple"] == 8 + 31 * 8 + 5  # (32 bits of a 6-bit row length)
    wrong = {k: v for k, v in out.items() if not isinstance(k, str) and v != (True, True)}
    assert wrong == {}
    assert len(out) - len(sizes) == 8 * 5 + 4 * 3
    assert "PyOpenGL's array holds 128 bytes" in sizes["owned stipple"]
    assert "holds 64 bytes, but the image needs 116" in sizes["owned tex image"]


def _compressed_short(GL, GLU=None):
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    out = []
    for data in (bytes(31), np.zeros(31, np.uint8), (ctypes.c_ubyte * 31)()):
        try:
            GL.glCompressedTexImage2D(GL.GL_TEXTURE_2D, 0, 0x83F0, 8, 8, 0, data)  # DXT1: 32
            out.append(None)
        except Exception as exc:
            out.append(int(exc.err))
        out.append(int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, GL.GL_TEXTURE_WIDTH)))
    GL.glCompressedTexImage2D(GL.GL_TEXTURE_2D, 0, 0x83F0, 8, 8, 0, bytes(range(32)))
    for data in (bytes(15), np.zeros(15, np.uint8)):  # (a 4 x 8 region: 16 bytes)
        try:
            GL.glCompressedTexSubImage2D(GL.GL_TEXTURE_2D, 0, 4, 0, 4, 8, 0x83F0, data)
            out.append(None)
        except Exception as exc:
            out.append(int(exc.err))
    out.append(np.asarray(GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA,
                                           GL.GL_UNSIGNED_BYTE)).tobytes())
    return out


def test_undersized_compressed_image_is_mesas_error(backend):
    """glCompressedTex(Sub)Image's size is the data's (PyOpenGL's
    imageSize): too little data for the format is Mesa's GL_INVALID_VALUE,
    nothing read or changed."""
    expected = testing.run_mesa(_compressed_short)
    assert expected[:8] == [0x0501, 0] * 3 + [0x0501] * 2
    assert testing.run_fixedfunc(_compressed_short, backend) == expected
