"""gluScaleImage and gluBuild*Mipmap*[Levels] against the real libGLU (Debian's
libglu1-mesa 9.0.2) on Mesa's compatibility profile, exact.

Three ways in, all batched (one context per batch):
- gluScaleImage: libGLU's through PyOpenGL on Mesa, fixedfunc's on a fixedfunc
  context, the same images and pixel-store settings: the output bytes.
- The levels themselves: libGLU's gluBuild*Mipmaps into one Mesa texture, and
  glu_mipmap's code driving Mesa's own GL (unchecked ctypes calls, as libGLU's)
  into another; every level read back as GL_FLOAT from GL_RGBA32F storage, so
  the level data is compared, not fixedfunc's texture conversion.
- End to end: libGLU on Mesa against fixedfunc's gluBuild*Mipmaps on fixedfunc's
  textures: glGetTexImage bytes and glGetTexLevelParameteriv sizes per level,
  return codes, glGetError, the pixel store left behind.

Left out on purpose (libGLU reads memory it never wrote, so its result is the
heap's): 2D levels whose first internal level libGLU uploads unpadded while the
unpack alignment asks for padded rows (``_reads_past_2d``), any 3D level with
such rows (libGLU never pads 3D rows, ``_reads_past_3d``), and 1D mipmaps of
the packed types (their levels are scaled with one component per pixel).
"""
import ctypes

import numpy as np
import pytest

from fixedfunc import gl as C
from fixedfunc import glu_mipmap as M
from fixedfunc import testing

RGBA32F = 0x8814
UBYTE = C.GL_UNSIGNED_BYTE
TYPES = [C.GL_UNSIGNED_BYTE, C.GL_BYTE, C.GL_UNSIGNED_SHORT, C.GL_SHORT, C.GL_UNSIGNED_INT,
         C.GL_INT, C.GL_FLOAT]
FORMATS = [C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA, C.GL_RGB, C.GL_RGBA, C.GL_BGR, C.GL_BGRA,
           C.GL_ALPHA, C.GL_RED]
PACKED = {C.GL_UNSIGNED_BYTE_3_3_2: C.GL_RGB, C.GL_UNSIGNED_BYTE_2_3_3_REV: C.GL_RGB,
          C.GL_UNSIGNED_SHORT_5_6_5: C.GL_RGB, C.GL_UNSIGNED_SHORT_5_6_5_REV: C.GL_RGB,
          C.GL_UNSIGNED_SHORT_4_4_4_4: C.GL_RGBA, C.GL_UNSIGNED_SHORT_4_4_4_4_REV: C.GL_BGRA,
          C.GL_UNSIGNED_SHORT_5_5_5_1: C.GL_RGBA, C.GL_UNSIGNED_SHORT_1_5_5_5_REV: C.GL_RGBA,
          C.GL_UNSIGNED_INT_8_8_8_8: C.GL_RGBA, C.GL_UNSIGNED_INT_8_8_8_8_REV: C.GL_RGBA,
          C.GL_UNSIGNED_INT_10_10_10_2: C.GL_RGBA, C.GL_UNSIGNED_INT_2_10_10_10_REV: C.GL_BGRA}
STORE = {"UA": C.GL_UNPACK_ALIGNMENT, "URL": C.GL_UNPACK_ROW_LENGTH,
         "USR": C.GL_UNPACK_SKIP_ROWS, "USP": C.GL_UNPACK_SKIP_PIXELS,
         "USB": C.GL_UNPACK_SWAP_BYTES, "USI": C.GL_UNPACK_SKIP_IMAGES,
         "UIH": C.GL_UNPACK_IMAGE_HEIGHT, "PA": C.GL_PACK_ALIGNMENT,
         "PRL": C.GL_PACK_ROW_LENGTH, "PSR": C.GL_PACK_SKIP_ROWS, "PSP": C.GL_PACK_SKIP_PIXELS,
         "PSB": C.GL_PACK_SWAP_BYTES, "ULSB": C.GL_UNPACK_LSB_FIRST,
         "PLSB": C.GL_PACK_LSB_FIRST}
STORE_NAMES = list(STORE)


def _data(rng, type_, n):
    """n bytes of image: random bytes, floats in [-0.3, 1.3) for GL_FLOAT (swapped bytes
    then make NaNs and huge values, which the conversions must treat as C does)."""
    if type_ == C.GL_FLOAT:
        return rng.uniform(-0.3, 1.3, n // 4).astype(np.float32).view(np.uint8)
    return rng.integers(0, 256, n, dtype=np.uint8)


def _set_store(gl, store):
    for k, v in store.items():
        gl.glPixelStorei(STORE[k], v)


def _reset_store(gl, store):
    for k in store:
        gl.glPixelStorei(STORE[k], 4 if k in ("UA", "PA") else 0)


def _store_state(gl):
    return tuple(int(np.asarray(gl.glGetIntegerv(STORE[k])).reshape(-1)[0])
                 for k in STORE_NAMES)


# -- gluScaleImage -------------------------------------------------------------------------
def _scale_cases():
    rng = np.random.default_rng(10)
    stores = [{}, {"UA": 1, "PA": 1}, {"UA": 8, "PA": 2}, {"USR": 1, "USP": 2, "URL": 20,
                                                           "PRL": 9, "PSP": 1, "PSR": 2},
              {"USB": 1, "PSB": 1}, {"UA": 1, "USB": 1, "PA": 8}]
    sizes = [(4, 4, 2, 2), (5, 3, 7, 2), (1, 7, 3, 1), (8, 1, 1, 3), (13, 11, 4, 4),
             (3, 3, 16, 10), (64, 48, 17, 33), (1, 1, 5, 5), (2, 2, 1, 1), (31, 1, 7, 1)]
    formats = [C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA, C.GL_RGB, C.GL_RGBA, C.GL_COLOR_INDEX,
               C.GL_BGRA, C.GL_DEPTH_COMPONENT]
    cases = []
    for wi, hi, wo, ho in sizes:
        for t in TYPES:
            for f in formats:
                t_out = t if rng.random() < 0.5 else TYPES[rng.integers(len(TYPES))]
                cases.append((f, wi, hi, t, wo, ho, t_out))
        for t, f in PACKED.items():
            cases.append((f, wi, hi, t, wo, ho, t))
        for f in (C.GL_COLOR_INDEX, C.GL_LUMINANCE_ALPHA):  # bitmaps, both bit orders
            cases.append((f, wi, hi, C.GL_BITMAP, wo, ho, C.GL_BITMAP))
            cases.append((f, wi, hi, C.GL_BITMAP, wo, ho, C.GL_UNSIGNED_BYTE))
    cases += [(C.GL_RGBA, 256, 256, C.GL_UNSIGNED_BYTE, 100, 37, C.GL_UNSIGNED_BYTE),
              (C.GL_RGB, 300, 200, C.GL_FLOAT, 1, 1, C.GL_FLOAT),
              (C.GL_LUMINANCE, 1024, 1, C.GL_UNSIGNED_SHORT, 3, 1, C.GL_UNSIGNED_SHORT),
              (C.GL_RGBA, 40, 30, C.GL_UNSIGNED_INT_8_8_8_8, 97, 61, C.GL_UNSIGNED_INT)]
    out = []
    for i, case in enumerate(cases):
        store = dict(stores[i % len(stores)])
        if case[3] == C.GL_BITMAP and i % 2:
            store.update(ULSB=1, PLSB=1)
        wi, hi = case[1:3]
        out.append((case, store, _data(rng, case[3], (wi + 22) * (hi + 3) * 16)))
    return out


SCALE_CASES = _scale_cases()


def _run_scale(gl, glu, cases):
    results = []
    for (f, wi, hi, ti, wo, ho, to), store, data in cases:
        _set_store(gl, store)
        out = np.full((wo + 10) * (ho + 3) * 16 + 64, 0xAB, np.uint8)
        rc = glu.gluScaleImage(f, wi, hi, ti, data, wo, ho, to, out)
        _reset_store(gl, store)
        results.append((int(rc), out))
    return results


@pytest.fixture(scope="module")
def scale_results():
    expected = testing.run_mesa(lambda GL, GLU: _run_scale(GL, GLU, SCALE_CASES))
    actual = testing.run_fixedfunc(lambda gl, glu: _run_scale(gl, glu, SCALE_CASES))
    return expected, actual


def test_scale_image_matches_libglu(scale_results):
    expected, actual = scale_results
    bad = []
    for (case, store, _), (rc_e, out_e), (rc_a, out_a) in zip(SCALE_CASES, expected, actual):
        assert rc_e == 0, case
        if rc_e != rc_a or not np.array_equal(out_e, out_a):
            bad.append((case, store, int((out_e != out_a).sum())))
    # (a case may scale to the 0xAB it is written over: uniform colours do)
    written = sum(bool((out != 0xAB).any()) for _, out in expected)
    assert written >= len(SCALE_CASES) - 3
    assert not bad, f"{len(bad)} of {len(SCALE_CASES)} differ: {bad[:5]}"


SCALE_ERRORS = [
    (C.GL_RGBA, 0, 4, C.GL_UNSIGNED_BYTE, 4, 4, 0x1234),   # a zero size first: 0
    (C.GL_RGBA, 4, 4, C.GL_UNSIGNED_BYTE, 4, 0, C.GL_UNSIGNED_BYTE),
    (C.GL_RGBA, -1, 4, C.GL_UNSIGNED_BYTE, 4, 4, C.GL_UNSIGNED_BYTE),
    (C.GL_RGBA, 4, 4, C.GL_UNSIGNED_BYTE, 4, -4, 0x1234),  # negative before the enums
    (0x1234, 4, 4, C.GL_UNSIGNED_BYTE, 4, 4, C.GL_UNSIGNED_BYTE),
    (C.GL_RGBA, 4, 4, C.GL_DOUBLE, 4, 4, C.GL_UNSIGNED_BYTE),
    (C.GL_RGBA, 4, 4, C.GL_UNSIGNED_BYTE, 4, 4, C.GL_HALF_FLOAT if hasattr(C, "GL_HALF_FLOAT")
     else 0x140B),
    (C.GL_RGBA, 4, 4, C.GL_UNSIGNED_SHORT_5_6_5, 4, 4, C.GL_UNSIGNED_BYTE),
    (C.GL_RGB, 4, 4, C.GL_UNSIGNED_BYTE, 4, 4, C.GL_UNSIGNED_INT_8_8_8_8),
    (C.GL_BGR, 4, 4, C.GL_UNSIGNED_BYTE_3_3_2, 2, 2, C.GL_UNSIGNED_BYTE),
    (C.GL_STENCIL_INDEX, 4, 4, C.GL_UNSIGNED_BYTE, 2, 2, C.GL_UNSIGNED_BYTE),  # legal here
]


def test_scale_image_error_codes():
    def run(gl, glu):
        out = []
        for args in SCALE_ERRORS:
            buf = np.full(256, 7, np.uint8)
            rc = glu.gluScaleImage(*args[:4], np.arange(256, dtype=np.uint8), *args[4:], buf)
            out.append((int(rc), buf.tobytes(), int(gl.glGetError())))
        return out
    expected = testing.run_mesa(run)
    assert {rc for rc, _, _ in expected} == {0, M.GLU_INVALID_VALUE, M.GLU_INVALID_ENUM,
                                             M.GLU_INVALID_OPERATION}
    assert testing.run_fixedfunc(run) == expected


def test_scale_image_argument_forms():
    """dataIn and dataOut in PyOpenGL's forms: bytes, numpy of any dtype, ctypes arrays,
    bytearray; a list is PyOpenGL's ctypes.ArgumentError.  (dataOut as bytes: both write
    into the immutable object, which the interpreter may share, so it is not tried.)"""
    src = np.arange(48, dtype=np.uint8)

    def run(gl, glu):
        outs = []
        ins = [src.tobytes(), src.view(np.uint16), (ctypes.c_ubyte * 48)(*src.tolist()),
               bytearray(src.tobytes())]
        for data in ins:
            # (36 bytes: three rows of 9 padded to the default GL_PACK_ALIGNMENT
            # of 4, which libGLU writes; a 27-byte buffer made it write past
            # the end and crash the process later)
            for make in (lambda: np.zeros(36, np.uint8), lambda: bytearray(36),
                         lambda: (ctypes.c_ubyte * 36)()):
                out = make()
                rc = glu.gluScaleImage(C.GL_RGB, 4, 4, C.GL_UNSIGNED_BYTE, data, 3, 3,
                                       C.GL_UNSIGNED_BYTE, out)
                outs.append((int(rc), bytes(out)))
        with pytest.raises(ctypes.ArgumentError):
            glu.gluScaleImage(C.GL_RGB, 4, 4, C.GL_UNSIGNED_BYTE, src.tolist(), 3, 3,
                              C.GL_UNSIGNED_BYTE, np.zeros(27, np.uint8))
        return outs
    expected = testing.run_mesa(run)
    assert len({o for _, o in expected}) == 1 and expected[0][1] != bytes(36)
    assert testing.run_fixedfunc(run) == expected


# -- the levels: glu_mipmap's code on Mesa's GL against libGLU -----------------------------
class _MesaGL:
    """Mesa's GL functions as libGLU calls them: plain C calls, no PyOpenGL checks."""

    def __init__(self):
        import OpenGL.platform as platform
        lib = platform.PLATFORM.GL
        u, i, v, pi = ctypes.c_uint, ctypes.c_int, ctypes.c_void_p, ctypes.POINTER(ctypes.c_int)
        proto = ctypes.CFUNCTYPE
        self.glTexImage1D = proto(None, u, i, i, i, i, u, u, v)(("glTexImage1D", lib))
        self.glTexImage2D = proto(None, u, i, i, i, i, i, u, u, v)(("glTexImage2D", lib))
        self.glTexImage3D = proto(None, u, i, i, i, i, i, i, u, u, v)(("glTexImage3D", lib))
        self.glPixelStorei = proto(None, u, i)(("glPixelStorei", lib))
        self.glGetString = proto(ctypes.c_char_p, u)(("glGetString", lib))
        self.glGetError = proto(u)(("glGetError", lib))
        self._get = proto(None, u, pi)(("glGetIntegerv", lib))
        self._level = proto(None, u, i, u, pi)(("glGetTexLevelParameteriv", lib))

    def glGetIntegerv(self, pname):
        value = ctypes.c_int()
        self._get(pname, ctypes.byref(value))
        return value.value

    def glGetTexLevelParameteriv(self, target, level, pname):
        value = ctypes.c_int()
        self._level(target, level, pname, ctypes.byref(value))
        return value.value


_TARGETS = {1: C.GL_TEXTURE_1D, 2: C.GL_TEXTURE_2D, 3: C.GL_TEXTURE_3D}
_MINE = {"gluBuild1DMipmaps": M._build_1d_mipmaps, "gluBuild2DMipmaps": M._build_2d_mipmaps,
         "gluBuild3DMipmaps": M._build_3d_mipmaps,
         "gluBuild1DMipmapLevels": M._build_1d_mipmap_levels,
         "gluBuild2DMipmapLevels": M._build_2d_mipmap_levels,
         "gluBuild3DMipmapLevels": M._build_3d_mipmap_levels}


def _levels(gl, target, dims, read_format, read_type):
    out = []
    for level in range(12 if dims == 3 else 15):
        size = tuple(int(np.asarray(gl.glGetTexLevelParameteriv(target, level, p)).reshape(-1)[0])
                     for p in (C.GL_TEXTURE_WIDTH, C.GL_TEXTURE_HEIGHT, C.GL_TEXTURE_DEPTH))
        if size[0] == 0:
            continue
        image = gl.glGetTexImage(target, level, read_format, read_type)
        out.append((level, size, bytes(image) if isinstance(image, bytes)
                    else np.ascontiguousarray(image).tobytes()))
    return out


def _build_all(GL, GLU, cases, mine):
    raw = _MesaGL()
    results = []
    for name, target, args, store, data in cases:
        dims = int(name[8])
        tex = GL.glGenTextures(1)
        GL.glBindTexture(_TARGETS[dims], tex)
        _set_store(GL, store)
        call = [target, RGBA32F] + list(args) + [data]
        rc = _MINE[name](raw, *call) if mine else getattr(GLU, name)(*call)
        err = raw.glGetError()
        state = _store_state(GL)
        _reset_store(GL, store)
        results.append((int(rc), int(err), state,
                        _levels(GL, _TARGETS[dims], dims, C.GL_RGBA, C.GL_FLOAT)))
        GL.glDeleteTextures([tex])
    return results


def _gs(format, type_):
    return M._element_size(type_) * M._groups(format, type_)


def _reads_past_2d(w, h, format, type_, alignment, exact=False):
    """libGLU uploads its first internal level with rows of width * pixel size bytes
    whatever GL_UNPACK_ALIGNMENT says: GL reads past the end of that buffer.  And an
    odd width (gluBuild2DMipmapLevels takes any) makes its row size, halved with the
    width, differ from the rows it holds: its copies then read past them."""
    gs = _gs(format, type_)
    nw, nh = M._nearest_power(w), M._nearest_power(h)
    if exact or (w, h) == (nw, nh):
        if (w, h) == (1, 1):
            return False
        nw, nh = max(w // 2, 1), max(h // 2, 1)
    if (nw * gs) % alignment != 0 and nh > 1:
        return True
    row = nw * gs
    while (nw, nh) != (1, 1):
        if nw > 1:
            nw, row = nw // 2, row // 2
        nh = max(nh // 2, 1)
        if row != nw * gs:
            return True
    return False


def _reads_past_3d(w, h, d, format, type_, alignment):
    """libGLU's 3D levels are never padded to the alignment."""
    nw, nh, nd = M._nearest_power(w), M._nearest_power(h), M._nearest_power(d)
    if (w, h, d) == (nw, nh, nd):
        if (w, h, d) == (1, 1, 1):
            return False
        nw, nh, nd = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1)
    while True:
        if (nw * _gs(format, type_)) % alignment and nh * nd > 1:
            return True
        if (nw, nh, nd) == (1, 1, 1):
            return False
        nw, nh, nd = max(nw // 2, 1), max(nh // 2, 1), max(nd // 2, 1)


def _level_cases():
    rng = np.random.default_rng(20)
    stores = [{}, {"UA": 1}, {"UA": 8}, {"UA": 2, "URL": 20, "USR": 1, "USP": 2}, {"USB": 1},
              {"UA": 1, "USB": 1}]
    cases = []
    i = 0
    for w, h in [(8, 8), (16, 4), (1, 8), (8, 1), (1, 1), (2, 1), (5, 3), (13, 11), (7, 1),
                 (1, 7), (3, 3), (6, 10), (37, 29)]:
        for t in TYPES + list(PACKED):
            f = PACKED.get(t) or FORMATS[i % len(FORMATS)]
            store = stores[i % len(stores)]
            i += 1
            if not _reads_past_2d(w, h, f, t, store.get("UA", 4)):
                cases.append(("gluBuild2DMipmaps", C.GL_TEXTURE_2D, (w, h, f, t), store,
                              _data(rng, t, 40 * 40 * 16)))
    for w, h in [(45, 47), (100, 60)]:  # box filters with middle rows, swapped or not
        for t in (C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_UNSIGNED_INT, C.GL_UNSIGNED_SHORT_5_6_5):
            for store in ({}, {"USB": 1}):
                f = PACKED.get(t, C.GL_LUMINANCE_ALPHA)
                cases.append(("gluBuild2DMipmaps", C.GL_TEXTURE_2D, (w, h, f, t), store,
                              _data(rng, t, 110 * 70 * 16)))
    for w in (1, 2, 8, 5, 13, 100):
        for t in TYPES:
            cases.append(("gluBuild1DMipmaps", C.GL_TEXTURE_1D, (w, FORMATS[i % 8], t),
                          stores[i % len(stores)], _data(rng, t, 200 * 16)))
            i += 1
    stores3 = [{}, {"UA": 1}, {"UA": 2, "URL": 6, "USR": 1, "USP": 1}, {"USB": 1},
               {"UA": 1, "USI": 1, "UIH": 6}, {"UA": 8}]
    for w, h, d in [(4, 4, 4), (8, 2, 1), (1, 1, 8), (2, 2, 2), (4, 1, 4), (1, 4, 2), (5, 3, 2),
                    (3, 3, 3), (1, 1, 1), (8, 4, 2)]:
        for t in TYPES + list(PACKED):
            f = PACKED.get(t) or FORMATS[i % len(FORMATS)]
            store = stores3[i % len(stores3)]
            i += 1
            if not _reads_past_3d(w, h, d, f, t, store.get("UA", 4)):
                cases.append(("gluBuild3DMipmaps", C.GL_TEXTURE_3D, (w, h, d, f, t), store,
                              _data(rng, t, 12 * 12 * 12 * 16)))
    for w, h in [(8, 8), (16, 4), (1, 8), (5, 8), (3, 2), (6, 16), (4, 1)]:
        for level, base, top in [(0, 0, 3), (1, 2, 3), (2, 2, 2), (0, 1, 1), (3, 3, 6)]:
            t, f, store = TYPES[i % 7], FORMATS[i % 8], stores[i % len(stores)]
            i += 1
            if not _reads_past_2d(w, h, f, t, store.get("UA", 4), exact=True):
                cases.append(("gluBuild2DMipmapLevels", C.GL_TEXTURE_2D,
                              (w, h, f, t, level, base, top), store, _data(rng, t, 20 * 20 * 16)))
    for w in (8, 1, 5, 16):
        for level, base, top in [(0, 0, 3), (1, 2, 3), (0, 1, 1), (2, 3, 6)]:
            t = TYPES[i % 7]
            cases.append(("gluBuild1DMipmapLevels", C.GL_TEXTURE_1D,
                          (w, FORMATS[i % 8], t, level, base, top), stores[i % 6],
                          _data(rng, t, 400)))
            i += 1
    for w, h, d in [(4, 4, 4), (8, 2, 2), (2, 2, 8)]:
        for level, base, top in [(0, 0, 3), (1, 2, 3), (0, 1, 1)]:
            t = TYPES[i % 7]
            cases.append(("gluBuild3DMipmapLevels", C.GL_TEXTURE_3D,
                          (w, h, d, (C.GL_RGBA, C.GL_LUMINANCE_ALPHA)[i % 2], t, level, base,
                           top), ({"UA": 1}, {"UA": 1, "USB": 1})[i % 2],
                          _data(rng, t, 9 * 9 * 9 * 16)))
            i += 1
    for w, h in [(8, 8), (5, 3), (16, 1), (3, 9)]:  # GL_BITMAP: the GLushort path
        for f in (C.GL_LUMINANCE, C.GL_RGBA):
            for store in ({}, {"UA": 1, "USP": 3, "URL": 17}, {"ULSB": 1}):
                cases.append(("gluBuild2DMipmaps", C.GL_TEXTURE_2D, (w, h, f, C.GL_BITMAP),
                              store, _data(rng, C.GL_UNSIGNED_BYTE, 200)))
    return cases


LEVEL_CASES = _level_cases()


def test_mipmap_levels_match_libglu():
    """Every level libGLU makes, computed by glu_mipmap: same sizes, same GL_FLOAT
    readback of RGBA32F storage to the bit, same return code, glGetError, pixel store."""
    expected = testing.run_mesa(lambda GL, GLU: _build_all(GL, GLU, LEVEL_CASES, False))
    actual = testing.run_mesa(lambda GL, GLU: _build_all(GL, GLU, LEVEL_CASES, True))
    assert sum(len(levels) for *_, levels in expected) > 3 * len(LEVEL_CASES)
    bad = [(case[0], case[2], case[3]) for case, e, a in zip(LEVEL_CASES, expected, actual)
           if e != a]
    assert not bad, f"{len(bad)} of {len(LEVEL_CASES)} differ: {bad[:6]}"


# -- end to end: fixedfunc's textures ------------------------------------------------------
def _e2e_cases():
    rng = np.random.default_rng(30)
    stores = [{}, {"UA": 1}, {"UA": 2, "URL": 20, "USR": 1, "USP": 2}]
    internals = [C.GL_RGBA, C.GL_RGB8, C.GL_LUMINANCE, C.GL_RGBA16, C.GL_LUMINANCE_ALPHA]
    cases = []
    i = 0
    for w, h in [(8, 8), (5, 3), (16, 4), (1, 8), (13, 11), (64, 48), (128, 128)]:
        for t in TYPES + [C.GL_UNSIGNED_SHORT_5_6_5, C.GL_UNSIGNED_INT_8_8_8_8_REV,
                          C.GL_UNSIGNED_SHORT_4_4_4_4]:
            f = PACKED.get(t) or [C.GL_RGBA, C.GL_RGB, C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA][i % 4]
            store = stores[i % 3]
            i += 1
            if not _reads_past_2d(w, h, f, t, store.get("UA", 4)):
                cases.append(("gluBuild2DMipmaps", C.GL_TEXTURE_2D, internals[i % 5],
                              (w, h, f, t), store, _data(rng, t, 130 * 130 * 16)))
    face = C.GL_TEXTURE_CUBE_MAP_POSITIVE_Y
    cases.append(("gluBuild2DMipmaps", face, C.GL_RGBA, (6, 6, C.GL_RGBA, C.GL_UNSIGNED_BYTE),
                  {}, _data(rng, C.GL_UNSIGNED_BYTE, 200)))
    cases.append(("gluBuild2DMipmapLevels", C.GL_TEXTURE_2D, C.GL_RGBA,
                  (16, 8, C.GL_RGB, C.GL_UNSIGNED_BYTE, 1, 2, 4), {}, _data(rng, UBYTE, 600)))
    for w in (1, 7, 64, 40000):  # 40000: the proxy refuses 32768, closestFit halves it
        cases.append(("gluBuild1DMipmaps", C.GL_TEXTURE_1D, C.GL_LUMINANCE,
                      (w, C.GL_LUMINANCE, C.GL_UNSIGNED_BYTE), {}, _data(rng, UBYTE, 40000)))
    cases.append(("gluBuild1DMipmapLevels", C.GL_TEXTURE_1D, C.GL_RGBA,
                  (16, C.GL_RGBA, C.GL_UNSIGNED_SHORT, 0, 1, 3), {"UA": 1},
                  _data(rng, C.GL_UNSIGNED_SHORT, 200)))
    for (w, h, d), t in [((4, 4, 4), C.GL_UNSIGNED_BYTE), ((5, 3, 2), C.GL_FLOAT),
                         ((8, 2, 1), C.GL_UNSIGNED_SHORT)]:
        cases.append(("gluBuild3DMipmaps", C.GL_TEXTURE_3D, C.GL_RGBA, (w, h, d, C.GL_RGBA, t),
                      {"UA": 1}, _data(rng, t, 10 * 10 * 10 * 16)))
    cases.append(("gluBuild2DMipmaps", C.GL_TEXTURE_2D, C.GL_RGBA,
                  (7, 5, C.GL_LUMINANCE, C.GL_BITMAP), {}, _data(rng, UBYTE, 64)))
    return cases


E2E_CASES = _e2e_cases()


def _run_e2e(gl, glu, cases):
    results = []
    for name, target, internal, args, store, data in cases:
        dims = int(name[8])
        bind = C.GL_TEXTURE_CUBE_MAP if target == C.GL_TEXTURE_CUBE_MAP_POSITIVE_Y else target
        tex = gl.glGenTextures(1)
        gl.glBindTexture(bind, tex)
        _set_store(gl, store)
        rc = getattr(glu, name)(target, internal, *args, data)
        err = gl.glGetError()
        state = _store_state(gl)
        _reset_store(gl, store)
        results.append((int(rc), int(err), state, _levels(gl, target, dims, C.GL_RGBA, UBYTE)))
        gl.glDeleteTextures([tex])
    return results


def test_mipmaps_fixedfunc_matches_libglu():
    """fixedfunc's gluBuild*Mipmaps on fixedfunc's textures against libGLU's on Mesa:
    each level's glGetTexImage bytes and sizes, return codes, errors, pixel store."""
    expected = testing.run_mesa(lambda GL, GLU: _run_e2e(GL, GLU, E2E_CASES))
    actual = testing.run_fixedfunc(lambda gl, glu: _run_e2e(gl, glu, E2E_CASES))
    sizes = {len(levels) for *_, levels in expected}
    assert max(sizes) >= 15 and min(sizes) >= 1
    bad = [(case[0], hex(case[1]), case[3], case[4]) for case, e, a
           in zip(E2E_CASES, expected, actual) if e != a]
    assert not bad, f"{len(bad)} of {len(E2E_CASES)} differ: {bad[:6]}"


# -- return codes for bad input ------------------------------------------------------------
RGBA, U8 = C.GL_RGBA, C.GL_UNSIGNED_BYTE
MIPMAP_ERRORS = [
    ("gluBuild2DMipmaps", (C.GL_TEXTURE_2D, RGBA, 0, 4, RGBA, U8)),
    ("gluBuild2DMipmaps", (C.GL_TEXTURE_2D, RGBA, 4, -1, RGBA, U8)),
    ("gluBuild2DMipmaps", (C.GL_TEXTURE_2D, RGBA, 4, 4, 0x1234, U8)),
    ("gluBuild2DMipmaps", (C.GL_TEXTURE_2D, RGBA, 4, 4, RGBA, C.GL_DOUBLE)),
    ("gluBuild2DMipmaps", (C.GL_TEXTURE_2D, RGBA, 4, 4, C.GL_STENCIL_INDEX, U8)),
    ("gluBuild2DMipmaps", (C.GL_TEXTURE_2D, RGBA, 4, 4, RGBA, C.GL_UNSIGNED_SHORT_5_6_5)),
    ("gluBuild2DMipmaps", (C.GL_TEXTURE_2D, RGBA, -4, 4, 0x1234, U8)),  # enum first
    ("gluBuild2DMipmaps", (0x1234, RGBA, 4, 4, RGBA, U8)),           # GL's error: 0
    ("gluBuild2DMipmaps", (C.GL_TEXTURE_2D, 0x1234, 6, 4, RGBA, U8)),  # bad internal format
    ("gluBuild2DMipmapLevels", (C.GL_TEXTURE_2D, RGBA, 4, 4, RGBA, U8, 0, 0, 3)),
    ("gluBuild2DMipmapLevels", (C.GL_TEXTURE_2D, RGBA, 4, 4, RGBA, U8, 1, 0, 2)),
    ("gluBuild2DMipmapLevels", (C.GL_TEXTURE_2D, RGBA, 4, 4, RGBA, U8, 0, 2, 1)),
    ("gluBuild2DMipmapLevels", (C.GL_TEXTURE_2D, RGBA, 4, 4, RGBA, U8, 0, -1, 1)),
    ("gluBuild2DMipmapLevels", (C.GL_TEXTURE_2D, RGBA, 3, 1, RGBA, U8, 0, 0, 0)),
    ("gluBuild1DMipmaps", (C.GL_TEXTURE_1D, RGBA, 0, RGBA, U8)),
    ("gluBuild1DMipmaps", (C.GL_TEXTURE_1D, RGBA, 4, RGBA, 0x1234)),
    ("gluBuild1DMipmapLevels", (C.GL_TEXTURE_1D, RGBA, 6, RGBA, U8, 0, 0, 1)),
    ("gluBuild1DMipmapLevels", (C.GL_TEXTURE_1D, RGBA, 8, RGBA, U8, 0, 0, 4)),
    ("gluBuild3DMipmaps", (C.GL_TEXTURE_3D, RGBA, 2, 2, 0, RGBA, U8)),
    ("gluBuild3DMipmaps", (C.GL_TEXTURE_3D, RGBA, 2, 2, 2, RGBA, C.GL_BITMAP)),
    ("gluBuild3DMipmaps", (C.GL_TEXTURE_3D, RGBA, 2, 2, 2, C.GL_RGB, C.GL_UNSIGNED_INT_8_8_8_8)),
    ("gluBuild3DMipmapLevels", (C.GL_TEXTURE_3D, RGBA, 4, 4, 2, RGBA, U8, 0, 0, 3)),
    ("gluBuild3DMipmapLevels", (C.GL_TEXTURE_3D, RGBA, 4, 4, 2, RGBA, U8, 2, 1, 3)),
]


def test_mipmap_error_codes():
    data = np.arange(4096, dtype=np.uint8)

    def run(gl, glu):
        out = []
        for name, args in MIPMAP_ERRORS:
            dims = int(name[8])
            gl.glBindTexture(_TARGETS[dims], gl.glGenTextures(1))
            out.append((int(getattr(glu, name)(*args, data)), int(gl.glGetError())))
        return out
    expected = testing.run_mesa(run)
    codes = {rc for rc, _ in expected}
    assert {0, M.GLU_INVALID_VALUE, M.GLU_INVALID_ENUM, M.GLU_INVALID_OPERATION} <= codes
    assert {err for _, err in expected} > {0}
    assert testing.run_fixedfunc(run) == expected
