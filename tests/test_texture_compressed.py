"""Compressed texture images (GL 1.3, ARB_texture_compression with S3TC,
RGTC, BPTC and FXT1 formats): glCompressedTexImage2D / SubImage2D and
glGetCompressedTexImage as PyOpenGL exposes them, the blocks handed to
core as they are, sampled and queried like Mesa's.  Against Mesa."""
import numpy as np
import pytest

from fixedfunc import testing

RNG = np.random.default_rng(13)
# (the S3TC names live in OpenGL.GL.EXT.texture_compression_s3tc: by value here)
S3TC = {"GL_COMPRESSED_RGB_S3TC_DXT1_EXT": 0x83F0, "GL_COMPRESSED_RGBA_S3TC_DXT5_EXT": 0x83F3}
FORMATS = {"GL_COMPRESSED_RGB_S3TC_DXT1_EXT": 8, "GL_COMPRESSED_RGBA_S3TC_DXT5_EXT": 16,
           "GL_COMPRESSED_RED_RGTC1": 8, "GL_COMPRESSED_RG_RGTC2": 16,
           "GL_COMPRESSED_RGBA_BPTC_UNORM": 16}


def _blocks(n, size):
    return RNG.integers(0, 256, n * size, dtype=np.uint8)


@pytest.mark.parametrize("name", sorted(FORMATS))
@pytest.mark.parametrize("env", ["GL_MODULATE", "GL_DECAL"])
def test_compressed_texture_renders(check, name, env):
    data = _blocks(4, FORMATS[name])  # 8 x 8: four 4x4 blocks

    def scene(GL, GLU):
        fmt = S3TC.get(name) or getattr(GL, name)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
        GL.glCompressedTexImage2D(GL.GL_TEXTURE_2D, 0, fmt, 8, 8, 0, data)
        GL.glCompressedTexSubImage2D(GL.GL_TEXTURE_2D, 0, 4, 0, 4, 4, fmt,
                                     np.ascontiguousarray(data[::-1][:FORMATS[name]]))
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, getattr(GL, env))
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glFrustum(-1, 1, -1, 1, 1, 10)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glTranslatef(0, 0, -2)
        GL.glRotatef(40, 1, 0, 0)
        GL.glBegin(GL.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            GL.glColor4f(0.5 + 0.5 * s, 0.8, 0.4 + 0.6 * t, 0.7)
            GL.glTexCoord2f(1.5 * s, 1.5 * t)
            GL.glVertex2f(2 * s - 1, 2 * t - 1)
        GL.glEnd()
    expected, _ = check(scene, 48, 48, off_threshold=0, max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 20


DXT1 = 0x83F0


def test_compressed_queries_readback_and_errors():
    data = _blocks(4, 8)

    def fn(GL, GLU):
        out = []
        GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
        GL.glCompressedTexImage2D(GL.GL_TEXTURE_2D, 0, DXT1, 8, 8, 0,
                                  data)
        for pname in ("GL_TEXTURE_COMPRESSED", "GL_TEXTURE_COMPRESSED_IMAGE_SIZE",
                      "GL_TEXTURE_INTERNAL_FORMAT", "GL_TEXTURE_WIDTH", "GL_TEXTURE_RED_SIZE"):
            out.append(int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, getattr(GL, pname))))
        img = np.zeros(32, np.uint8)
        out.append(repr(GL.glGetCompressedTexImage(GL.GL_TEXTURE_2D, 0, img)))
        out.append(img.tobytes() == data.tobytes())
        out.append(int(GL.glGetIntegerv(GL.GL_NUM_COMPRESSED_TEXTURE_FORMATS)))
        out.append(GL.glGetIntegerv(GL.GL_COMPRESSED_TEXTURE_FORMATS).tolist())
        for args in ((GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 8, 8, 0, data),           # not compressed
                     (GL.GL_TEXTURE_2D, 0, DXT1, 8, 8, 1, data),
                     (GL.GL_TEXTURE_2D, 0, DXT1, 8, 4, 0, data),
                     (GL.GL_TEXTURE_2D, -1, DXT1, 8, 8, 0, data)):
            try:
                GL.glCompressedTexImage2D(*args)
                out.append("ok")
            except Exception as exc:  # noqa: BLE001 - the GLError's code is compared
                out.append(int(getattr(exc, "err", -1)))
        try:
            GL.glCompressedTexSubImage2D(GL.GL_TEXTURE_2D, 0, 2, 0, 4, 4,
                                         DXT1, data[:8])
            out.append("ok")
        except Exception as exc:  # noqa: BLE001
            out.append(int(getattr(exc, "err", -1)))
        out.append(int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, GL.GL_TEXTURE_WIDTH)))
        return out
    expected = testing.run_mesa(fn)
    assert expected[:2] == [1, 32]
    assert testing.run_fixedfunc(fn) == expected
