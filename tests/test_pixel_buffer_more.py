"""Pixel buffer objects for the calls issue 12 left: glPixelMap*v (unpack),
glGetPixelMap*v (pack), glCompressedTexImage*/SubImage* (unpack) and
glGetCompressedTexImage (pack), against Mesa 22.3 through PyOpenGL: an offset
is a ctypes.c_void_p (None: 0); PyOpenGL hands any array's address instead,
past the buffer's end (Mesa's validate_pbo_access: GL_INVALID_OPERATION)."""
import ctypes

import numpy as np

from fixedfunc import testing


def _err(gl, fn, *args):
    try:
        r = fn(*args)
        e = int(gl.glGetError())
    except gl.GLError as exc:
        return int(exc.err), None
    except (ctypes.ArgumentError, ValueError, KeyError) as exc:
        return type(exc).__name__, None
    if isinstance(r, ctypes.c_void_p):
        return e, ("offset", r.value)
    return e, None if r is None else np.asarray(r).tolist()


def _contents(gl, target, size):
    return np.frombuffer(gl.glGetBufferSubData(target, 0, size), np.uint8).tolist()


def test_pixel_maps_through_buffers_as_mesa(backend):
    def fn(gl, glu):
        out = []
        vp = ctypes.c_void_p
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_R, 4, (0.0, 0.25, 0.5, 1.0))
        gl.glPixelMapuiv(gl.GL_PIXEL_MAP_S_TO_S, 2, (3, 70000))
        b = gl.glGenBuffers(1)
        gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, b)
        gl.glBufferData(gl.GL_PIXEL_PACK_BUFFER, 64, None, gl.GL_STREAM_READ)
        for fn, dt in (("glGetPixelMapfv", np.float32), ("glGetPixelMapuiv", np.uint32),
                       ("glGetPixelMapusv", np.uint16)):
            for m in ("GL_PIXEL_MAP_I_TO_R", "GL_PIXEL_MAP_S_TO_S"):
                for off in (vp(0), vp(8), vp(52), vp(56), 0, 8, None, np.zeros(8, dt)):
                    gl.glBufferSubData(gl.GL_PIXEL_PACK_BUFFER, 0, np.full(16, -1.0, np.float32))
                    e = _err(gl, getattr(gl, fn), getattr(gl, m), off)
                    out.append((fn, m, e, _contents(gl, gl.GL_PIXEL_PACK_BUFFER, 64)))
        out.append(_err(gl, gl.glGetPixelMapfv, 0x1234, vp(0)))
        gl.glMapBuffer(gl.GL_PIXEL_PACK_BUFFER, gl.GL_READ_ONLY)
        out.append(_err(gl, gl.glGetPixelMapfv, gl.GL_PIXEL_MAP_I_TO_R, vp(0)))
        gl.glUnmapBuffer(gl.GL_PIXEL_PACK_BUFFER)
        gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, 0)
        gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, b)
        gl.glBufferData(gl.GL_PIXEL_UNPACK_BUFFER, 64, np.arange(16, dtype=np.float32) / 16,
                        gl.GL_STREAM_DRAW)
        for fn, m in (("glPixelMapfv", "GL_PIXEL_MAP_I_TO_G"),
                      ("glPixelMapuiv", "GL_PIXEL_MAP_I_TO_B"),
                      ("glPixelMapusv", "GL_PIXEL_MAP_I_TO_A"),
                      ("glPixelMapuiv", "GL_PIXEL_MAP_I_TO_I")):
            for off, n in ((vp(0), 4), (vp(8), 3), (vp(60), 2), (vp(56), 2), (4, 2), (None, 2),
                           (vp(0), 0), (np.zeros(4, np.float32), 2)):
                e = _err(gl, getattr(gl, fn), getattr(gl, m), n, off)
                gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, 0)
                out.append((fn, m, n, e, gl.glGetPixelMapfv(getattr(gl, m)).tolist()))
                gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, b)
        out.append(_err(gl, gl.glPixelMapfv, 0x1234, 2, vp(0)))
        out.append(_err(gl, gl.glPixelMapfv, 0x1234, 2, vp(60)))
        return out
    expected = testing.run_mesa(fn)
    assert any(row[2][1] == ("offset", 8) for row in expected[:48])
    assert testing.run_fixedfunc(fn, backend) == expected


def test_compressed_images_through_buffers_as_mesa(backend):
    DXT1 = 0x83F0
    blocks = np.random.default_rng(5).integers(0, 256, 32, dtype=np.uint8)

    def fn(gl, glu):
        out = []
        vp = ctypes.c_void_p
        b = gl.glGenBuffers(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
        gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, DXT1, 8, 8, 0, blocks)
        gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, b)
        gl.glBufferData(gl.GL_PIXEL_PACK_BUFFER, 48, None, gl.GL_STREAM_READ)
        for img in (vp(0), vp(16), vp(17), None, np.zeros(32, np.uint8)):
            gl.glBufferSubData(gl.GL_PIXEL_PACK_BUFFER, 0, bytes([7]) * 48)
            out.append((_err(gl, gl.glGetCompressedTexImage, gl.GL_TEXTURE_2D, 0, img),
                        _contents(gl, gl.GL_PIXEL_PACK_BUFFER, 48)))
        out.append(_err(gl, gl.glGetCompressedTexImage, gl.GL_TEXTURE_2D, 3, vp(0)))
        gl.glMapBuffer(gl.GL_PIXEL_PACK_BUFFER, gl.GL_READ_ONLY)
        out.append(_err(gl, gl.glGetCompressedTexImage, gl.GL_TEXTURE_2D, 0, vp(0)))
        gl.glUnmapBuffer(gl.GL_PIXEL_PACK_BUFFER)
        gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, 0)
        # unpack: PyOpenGL's imageSize is the data's size, 0 for None (offset 0)
        gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, b)
        gl.glBufferData(gl.GL_PIXEL_UNPACK_BUFFER, 48, blocks[::-1].tobytes() + bytes(16),
                        gl.GL_STREAM_DRAW)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 2)
        for args in ((DXT1, 0, 0, None), (DXT1, 4, 4, None), (DXT1, 8, 8, None)):
            fmt, w, h, data = args
            out.append(_err(gl, gl.glCompressedTexImage2D, gl.GL_TEXTURE_2D, 0, fmt, w, h, 0,
                            data))
        out.append(_err(gl, gl.glCompressedTexSubImage2D, gl.GL_TEXTURE_2D, 0, 0, 0, 0, 0, DXT1,
                        None))
        gl.glMapBuffer(gl.GL_PIXEL_UNPACK_BUFFER, gl.GL_READ_ONLY)
        out.append(_err(gl, gl.glCompressedTexImage2D, gl.GL_TEXTURE_2D, 0, DXT1, 0, 0, 0,
                        None))
        gl.glUnmapBuffer(gl.GL_PIXEL_UNPACK_BUFFER)
        gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, 0)
        out.append(int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH)))
        return out
    expected = testing.run_mesa(fn)
    assert expected[0][0] == (0, None) and expected[0][1][:32] == blocks.tolist()
    assert testing.run_fixedfunc(fn, backend) == expected
