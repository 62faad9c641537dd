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


# -- 1D and 3D (Mesa 22.3: no 1D compressed format, BPTC the only 3D one) -------------
BPTC = 0x8E8C
FMTS = {"DXT1": (0x83F0, 4, 8), "DXT5": (0x83F3, 4, 16), "RGTC1": (0x8DBB, 4, 8),
        "BPTC": (BPTC, 4, 16), "BPTC_FLOAT": (0x8E8E, 4, 16), "FXT1": (0x86B0, 8, 16),
        "ETC2": (0x9274, 4, 8), "ASTC4x4": (0x93B0, 4, 16)}


def _err(GL, fn, *args):
    try:
        fn(*args)
        return int(GL.glGetError())
    except GL.GLError as exc:
        return int(exc.err)


def test_compressed_1d_and_3d_errors_as_mesa():
    """Each format's glCompressedTexImage1D/3D and SubImage1D/3D on fresh,
    RGBA and compressed images, then the error paths of Mesa's
    compressed_subtexture_target_check / _error_check in their order."""
    def fn(GL, GLU):
        out = []
        GL.glBindTexture(GL.GL_TEXTURE_1D, 1)
        GL.glTexImage1D(GL.GL_TEXTURE_1D, 0, GL.GL_RGBA, 8, 0, GL.GL_RGBA,
                        GL.GL_UNSIGNED_BYTE, bytes(32))
        GL.glBindTexture(GL.GL_TEXTURE_3D, 2)
        GL.glTexImage3D(GL.GL_TEXTURE_3D, 0, GL.GL_RGBA, 8, 8, 4, 0, GL.GL_RGBA,
                        GL.GL_UNSIGNED_BYTE, bytes(8 * 8 * 4 * 4))
        for name, (fmt, bw, bs) in FMTS.items():
            blocks = (8 // bw) * 2 * 4
            out.append((name, _err(GL, GL.glCompressedTexImage1D, GL.GL_TEXTURE_1D, 0, fmt, 8,
                                   0, bytes(2 * bs)),
                        _err(GL, GL.glCompressedTexSubImage1D, GL.GL_TEXTURE_1D, 0, 0, 4, fmt,
                             bytes(bs)),
                        _err(GL, GL.glCompressedTexSubImage3D, GL.GL_TEXTURE_3D, 0, 0, 0, 0,
                             bw, 4, 1, fmt, bytes(bs)),  # (on the RGBA image)
                        _err(GL, GL.glCompressedTexImage3D, GL.GL_PROXY_TEXTURE_3D, 0, fmt,
                             8, 8, 4, 0, bytes(blocks * bs))))
            GL.glBindTexture(GL.GL_TEXTURE_3D, 10 + len(out))
            out.append((name, _err(GL, GL.glCompressedTexImage3D, GL.GL_TEXTURE_3D, 0, fmt,
                                   8, 8, 4, 0, bytes(blocks * bs)),
                        _err(GL, GL.glCompressedTexSubImage3D, GL.GL_TEXTURE_3D, 0, 0, 0, 1,
                             bw, 4, 2, fmt, bytes(2 * bs)),
                        int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_3D, 0,
                                                        GL.GL_TEXTURE_COMPRESSED))))
        GL.glBindTexture(GL.GL_TEXTURE_3D, 3)
        GL.glCompressedTexImage3D(GL.GL_TEXTURE_3D, 0, BPTC, 8, 8, 3, 0, bytes(4 * 3 * 16))
        sub = GL.glCompressedTexSubImage3D
        for args in ((GL.GL_TEXTURE_2D, 0, 0, 0, 0, 4, 4, 1, BPTC, bytes(16)),
                     (GL.GL_TEXTURE_CUBE_MAP, 0, 0, 0, 0, 4, 4, 1, BPTC, bytes(16)),
                     (0x1234, 0, 0, 0, 0, 4, 4, 1, BPTC, bytes(16)),
                     (GL.GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 1, 0x1234, bytes(16)),
                     (GL.GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 1, 0x8E8D, bytes(16)),  # other BPTC
                     (GL.GL_TEXTURE_3D, 12, 0, 0, 0, 4, 4, 1, BPTC, bytes(16)),
                     (GL.GL_TEXTURE_3D, -1, 0, 0, 0, 4, 4, 1, BPTC, bytes(16)),
                     (GL.GL_TEXTURE_3D, 1, 0, 0, 0, 4, 4, 1, BPTC, bytes(16)),  # no level 1
                     (GL.GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 1, BPTC, bytes(15)),
                     (GL.GL_TEXTURE_3D, 0, 0, 0, 0, -4, 4, 1, BPTC, bytes(0)),
                     (GL.GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, -1, BPTC, bytes(0)),
                     (GL.GL_TEXTURE_3D, 0, 2, 0, 0, 4, 4, 1, BPTC, bytes(16)),
                     (GL.GL_TEXTURE_3D, 0, 4, 4, 2, 4, 4, 1, BPTC, bytes(16)),
                     (GL.GL_TEXTURE_3D, 0, 4, 4, 2, 4, 4, 2, BPTC, bytes(32)),
                     (GL.GL_TEXTURE_3D, 0, 0, 0, -1, 4, 4, 1, BPTC, bytes(16)),
                     (GL.GL_TEXTURE_3D, 0, 0, 0, 0, 3, 4, 1, BPTC, bytes(16)),
                     (GL.GL_TEXTURE_3D, 0, 4, 0, 0, 4, 8, 3, BPTC, bytes(2 * 3 * 16)),
                     (GL.GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 0, BPTC, bytes(0))):
            out.append(_err(GL, sub, *args))
        for args in ((GL.GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 1, GL.GL_COMPRESSED_RGB, bytes(16)),
                     (GL.GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL.GL_COMPRESSED_RGBA, bytes(16)),
                     (GL.GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL.GL_RGBA, bytes(16)),
                     (GL.GL_TEXTURE_2D, 0, 0, 0, 4, 4, BPTC, bytes(15))):
            fn2 = sub if len(args) == 10 else GL.glCompressedTexSubImage2D
            out.append(_err(GL, fn2, *args))
        out.append(_err(GL, GL.glCompressedTexImage3D, GL.GL_TEXTURE_3D, 0, BPTC, 8, 8, 3, 1,
                        bytes(4 * 3 * 16)))
        out.append(_err(GL, GL.glCompressedTexImage3D, GL.GL_TEXTURE_3D, 0, BPTC, 8, 8, 3, 0,
                        bytes(16)))
        out.append(_err(GL, GL.glCompressedTexImage3D, GL.GL_TEXTURE_3D, 0, BPTC, 4096, 4, 1, 0,
                        bytes(1024 * 16)))
        GL.glBegin(GL.GL_POINTS)
        GL.glCompressedTexSubImage1D(GL.GL_TEXTURE_1D, 0, 0, 4, BPTC, bytes(16))
        out.append(_err(GL, GL.glEnd))
        GL.glBindTexture(GL.GL_TEXTURE_3D, 3)
        for pname in ("GL_TEXTURE_COMPRESSED_IMAGE_SIZE", "GL_TEXTURE_INTERNAL_FORMAT",
                      "GL_TEXTURE_DEPTH"):
            out.append(int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_3D, 0, getattr(GL, pname))))
        out.append(_err(GL, GL.glGetCompressedTexImage, GL.GL_TEXTURE_1D, 0, np.zeros(64, np.uint8)))
        return out
    expected = testing.run_mesa(fn)
    assert expected[-4:-1] == [192, BPTC, 3]
    assert testing.run_fixedfunc(fn) == expected


@pytest.mark.parametrize("fmt", [BPTC, 0x93B0], ids=["BPTC", "ASTC_4x4"])
def test_compressed_3d_texture_renders(check, fmt):
    """A BPTC (ASTC) 3D texture, a sub-image of two slices, sampled across
    its slices; glGetCompressedTexImage of it is what went in."""
    data = _blocks(4 * 4, 16)  # 8 x 8 x 4
    patch = _blocks(2, 16)
    if fmt != BPTC:  # (ASTC: LDR void-extent blocks, one random color each)
        for blocks in (data, patch):
            blocks.reshape(-1, 16)[:, :8] = np.frombuffer(bytes.fromhex("FCFDFFFFFFFFFFFF"),
                                                          np.uint8)
    got = {}

    def scene(GL, GLU):
        GL.glBindTexture(GL.GL_TEXTURE_3D, 1)
        GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
        GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
        GL.glCompressedTexImage3D(GL.GL_TEXTURE_3D, 0, fmt, 8, 8, 4, 0, data)
        GL.glCompressedTexSubImage3D(GL.GL_TEXTURE_3D, 0, 4, 4, 1, 4, 4, 2, fmt, patch)
        img = np.zeros(16 * 16, np.uint8)
        GL.glGetCompressedTexImage(GL.GL_TEXTURE_3D, 0, img)
        got[GL.__name__] = img.tobytes()
        GL.glEnable(GL.GL_TEXTURE_3D)
        GL.glBegin(GL.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            GL.glTexCoord3f(s, t, 0.1 + 0.8 * s)
            GL.glVertex2f(2 * s - 1, 2 * t - 1)
        GL.glEnd()
    expected, _ = check(scene, 32, 32, off_threshold=0, max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > (20 if fmt == BPTC else 1)
    want = bytearray(data.tobytes())
    for z in (1, 2):  # (block (1, 1) of slices 1 and 2)
        at = (z * 4 + 3) * 16
        want[at:at + 16] = patch.tobytes()[(z - 1) * 16:z * 16]
    assert set(got.values()) == {bytes(want)}


# -- glTexImage with compressed internal formats (compat compresses) --------------------
@pytest.mark.parametrize("internal", [0x83F0, 0x83F3, 0x8DBB, 0x8E8C, "GL_COMPRESSED_RGB",
                                      "GL_COMPRESSED_RGBA", "GL_COMPRESSED_LUMINANCE"],
                         ids=["DXT1", "DXT5", "RGTC1", "BPTC", "RGB", "RGBA", "LUMINANCE"])
def test_teximage_compresses_as_mesa(check, internal):
    """glTexImage2D of RGBA bytes into a specific or generic compressed
    format: Mesa's compat profile compresses with the encoders core Mesa
    uses; the same blocks come back from glGetCompressedTexImage, the same
    queries, and the same texels drawn."""
    texels = (RNG.integers(0, 256, (8, 8, 4)) // 64 * 85).astype(np.uint8)
    got = {}

    def scene(GL, GLU):
        fmt = getattr(GL, internal) if isinstance(internal, str) else internal
        GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, fmt, 8, 8, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, texels)
        q = [int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, p)) for p in (
            GL.GL_TEXTURE_INTERNAL_FORMAT, GL.GL_TEXTURE_COMPRESSED,
            GL.GL_TEXTURE_COMPRESSED_IMAGE_SIZE)]
        blocks = np.zeros(q[2], np.uint8)
        GL.glGetCompressedTexImage(GL.GL_TEXTURE_2D, 0, blocks)
        got[GL.__name__] = (tuple(q), blocks.tobytes())
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glBegin(GL.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            GL.glTexCoord2f(s, t)
            GL.glVertex2f(2 * s - 1, 2 * t - 1)
        GL.glEnd()
    check(scene, 16, 16, off_threshold=0, max_off_fraction=0.0)
    assert len(set(got.values())) == 1, got.keys()


def test_teximage_compressed_internal_formats_as_mesa():
    """Every compressed internal format through glTexImage1D/2D/3D: Mesa's
    errors (no 1D compressed format, BPTC/ASTC the 3D ones, ETC2/EAC/ASTC
    for glCompressedTexImage only) and the level queries, the generic ones
    reporting what Mesa chose (GL_COMPRESSED_LUMINANCE: LATC)."""
    formats = (0x83F0, 0x83F1, 0x83F2, 0x83F3, 0x8DBB, 0x8DBD, 0x8E8C, 0x8E8E, 0x86B0, 0x9274,
               0x9270, 0x93B0, 0x84ED, 0x84EE, 0x8225, 0x8226, 0x84EA, 0x84EB, 0x84E9, 0x84EC,
               0x8C48, 0x8C49)

    def fn(GL, GLU):
        out = []
        data = (np.arange(8 * 8 * 4) * 37 % 256).astype(np.uint8)
        for fmt in formats:
            GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
            row = [_err(GL, GL.glTexImage2D, GL.GL_TEXTURE_2D, 0, fmt, 8, 8, 0, GL.GL_RGBA,
                        GL.GL_UNSIGNED_BYTE, data)]
            row += [int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, p)) for p in (
                GL.GL_TEXTURE_INTERNAL_FORMAT, GL.GL_TEXTURE_COMPRESSED)]
            GL.glBindTexture(GL.GL_TEXTURE_1D, 2)
            row.append(_err(GL, GL.glTexImage1D, GL.GL_TEXTURE_1D, 0, fmt, 8, 0, GL.GL_RGBA,
                            GL.GL_UNSIGNED_BYTE, data[:32]))
            row.append(int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_1D, 0,
                                                        GL.GL_TEXTURE_INTERNAL_FORMAT)))
            GL.glBindTexture(GL.GL_TEXTURE_3D, 3)
            row.append(_err(GL, GL.glTexImage3D, GL.GL_TEXTURE_3D, 0, fmt, 4, 4, 2, 0, GL.GL_RGBA,
                            GL.GL_UNSIGNED_BYTE, data[:128]))
            row.append(int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_3D, 0,
                                                        GL.GL_TEXTURE_INTERNAL_FORMAT)))
            out.append(row)
        return out
    expected = testing.run_mesa(fn)
    assert expected[0][:3] == [0, 0x83F0, 1]
    assert testing.run_fixedfunc(fn) == expected
