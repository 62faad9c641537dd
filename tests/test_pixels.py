"""fixedfunc.pixels against Mesa: the same image uploaded by Mesa's
compatibility profile (glTexImage with the legacy internal format) and by
core Mesa the way texture.py does it (core_internal_format, unpack), then
read back: compat glGetTexImage against core glGetTexImage through pack.
Exact bytes throughout.

All compat work runs in one compat context and all core work in one
fixedfunc context (module fixtures); tests look their case up.
"""
import ctypes
import itertools

import numpy as np
import pytest

from fixedfunc import pixels as P
from fixedfunc import testing

GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D = 0x0DE0, 0x0DE1, 0x806F
GL_TEXTURE15 = 0x84CF
TARGETS = {1: GL_TEXTURE_1D, 2: GL_TEXTURE_2D, 3: GL_TEXTURE_3D}
UNPACK = (0x0CF0, 0x0CF1, 0x0CF2, 0x806E, 0x0CF4, 0x0CF3, 0x806D, 0x0CF5)
PACK = (0x0D00, 0x0D01, 0x0D02, 0x806C, 0x0D04, 0x0D03, 0x806B, 0x0D05)
DEFAULT = (0, 0, 0, 0, 0, 0, 0, 4)
TIGHT = (0, 0, 0, 0, 0, 0, 0, 1)
SIZES = (0x805C, 0x805D, 0x805E, 0x805F, 0x8060, 0x8061, 0x884A)  # R G B A L I DEPTH _SIZE

BASIC = (P.GL_UNSIGNED_BYTE, P.GL_BYTE, P.GL_UNSIGNED_SHORT, P.GL_SHORT, P.GL_UNSIGNED_INT,
         P.GL_INT, P.GL_FLOAT, P.GL_HALF_FLOAT)
COLOR_FORMATS = (P.GL_RED, P.GL_GREEN, P.GL_BLUE, P.GL_ALPHA, P.GL_LUMINANCE,
                 P.GL_LUMINANCE_ALPHA, P.GL_RG, P.GL_RGB, P.GL_BGR, P.GL_RGBA, P.GL_BGRA,
                 P.GL_ABGR_EXT)
PACKED = {P.GL_RGB: P._PACKED_TYPES[:4],
          P.GL_RGBA: P._PACKED_TYPES[4:], P.GL_BGRA: P._PACKED_TYPES[4:],
          P.GL_ABGR_EXT: (P.GL_UNSIGNED_SHORT_4_4_4_4, P.GL_UNSIGNED_SHORT_4_4_4_4_REV,
                          P.GL_UNSIGNED_INT_8_8_8_8, P.GL_UNSIGNED_INT_8_8_8_8_REV)}
UNSIZED = (P.GL_ALPHA, P.GL_LUMINANCE, P.GL_LUMINANCE_ALPHA, P.GL_INTENSITY, P.GL_RGB,
           P.GL_RGBA, 1, 2, 3, 4, P.GL_RED, P.GL_RG)
SIZED = (0x803B, 0x803C, 0x803E, 0x8040, 0x8042, 0x8043, 0x8044, 0x8045, 0x8048, 0x804B,
         0x804D, P.GL_R3_G3_B2, 0x804F, 0x8050, 0x8052, P.GL_RGB8, P.GL_RGB16, 0x8055,
         P.GL_RGBA4, P.GL_RGB5_A1, P.GL_RGBA8, P.GL_RGB10_A2, P.GL_RGBA16, P.GL_R16, P.GL_RG8,
         0x84E9, 0x84EA, 0x84EC,                               # generic compressed A L I
         0x881C, 0x8816, 0x881E, 0x8819, 0x881D, 0x8814, 0x881A)  # ARB_texture_float
FLOATY = (P.GL_FLOAT, P.GL_HALF_FLOAT)


def _client_data(fmt, typ, size, seed):
    """Random bytes for integer types; floats in [-0.25, 1.25] for float types."""
    rng = np.random.default_rng(seed)
    if typ == P.GL_FLOAT:
        return rng.uniform(-0.25, 1.25, size // 4).astype(np.float32).tobytes() + bytes(size % 4)
    if typ == P.GL_HALF_FLOAT:
        return rng.uniform(-0.25, 1.25, size // 2).astype(np.float16).tobytes() + bytes(size % 2)
    return rng.integers(0, 256, size, dtype=np.uint8).tobytes()


class Case:
    def __init__(self, internal, fmt, typ, w=5, h=3, d=1, dims=2, store=TIGHT, pack=None,
                 read=(P.GL_RGBA, P.GL_FLOAT), seed=0, data=None):
        self.internal, self.fmt, self.typ = internal, fmt, typ
        self.w, self.h, self.d, self.dims, self.store = w, h, d, dims, store
        self.read, self.pack = read, pack or TIGHT
        self.pyopengl = data is not None and not isinstance(data, bytes)  # PyOpenGL's wrapper
        if data is None:
            need = P.image_size(w, h, d, fmt, typ, store, dims)
            data = _client_data(fmt, typ, need, seed + internal * 7 + fmt * 3 + typ)
        self.data = data

    @property
    def base(self):
        return P.base_internal_format(self.internal)


def _dims_args(c):
    return {1: (c.w,), 2: (c.w, c.h), 3: (c.w, c.h, c.d)}[c.dims]


def _compat(GL, cases):
    """Each case through Mesa's compat glTexImage and glGetTexImage (the C entry
    points, so PyOpenGL's own pixel-store calls stay out)."""
    from OpenGL.raw.GL.VERSION import GL_1_1, GL_1_2
    from OpenGL.error import GLError
    teximage = {1: GL_1_1.glTexImage1D, 2: GL_1_1.glTexImage2D, 3: GL_1_2.glTexImage3D}
    out = []
    for c in cases:
        target = TARGETS[c.dims]
        tex = GL.glGenTextures(1)
        GL.glBindTexture(target, tex)
        for pname, value in zip(UNPACK, c.store):
            GL.glPixelStorei(pname, value)
        try:
            if c.pyopengl:
                GL.glTexImage2D(target, 0, c.internal, c.w, c.h, 0, c.fmt, c.typ, c.data)
            else:
                buf = ctypes.create_string_buffer(c.data, max(len(c.data), 1))
                teximage[c.dims](target, 0, c.internal, *_dims_args(c), 0, c.fmt, c.typ, buf)
        except GLError as e:
            out.append(("error", int(e.err)))
            GL.glDeleteTextures([tex])
            continue
        sizes = [int(GL.glGetTexLevelParameteriv(target, 0, p)) for p in SIZES]
        for pname, value in zip(PACK, c.pack):
            GL.glPixelStorei(pname, value)
        n = P.image_size(c.w, c.h, c.d, c.read[0], c.read[1], c.pack, c.dims)
        got = ctypes.create_string_buffer(b"\xab" * n, max(n, 1))
        GL_1_1.glGetTexImage(target, 0, c.read[0], c.read[1], got)
        for pname, value in zip(PACK, DEFAULT):
            GL.glPixelStorei(pname, value)
        GL.glDeleteTextures([tex])
        out.append((got.raw[:n], sizes))
    return out


def _core(cases):
    """Each case as texture.py does it on the core profile."""
    from fixedfunc import context
    raw = context.current().raw
    raw.glActiveTexture(GL_TEXTURE15)
    teximage = {1: raw.glTexImage1D, 2: raw.glTexImage2D, 3: raw.glTexImage3D}
    out = []
    for c in cases:
        err = P.check_format_type(c.fmt, c.typ, c.dims)
        if not err and c.base is None:
            err = P.GL_INVALID_VALUE
        err = err or P.check_internal_with_format(c.base, c.fmt, c.typ)
        if err:
            out.append(("error", err))
            continue
        target = TARGETS[c.dims]
        name = ctypes.c_uint()
        raw.glGenTextures(1, ctypes.byref(name))
        raw.glBindTexture(target, name.value)
        for pname, value in zip(UNPACK, TIGHT):
            raw.glPixelStorei(pname, value)
        up = P.unpack(c.data, c.w, c.h, c.d, c.fmt, c.typ, c.store, c.base, "glTexImage",
                      internalformat=c.internal, dims=c.dims)
        core_internal = P.core_internal_format(c.internal, c.fmt, c.typ, c.store[0])
        teximage[c.dims](target, 0, core_internal, *_dims_args(c), 0, up[1], up[2],
                         ctypes.create_string_buffer(up[0], max(len(up[0]), 1)))
        e = raw.glGetError()
        if e:
            out.append(("core error", e, hex(core_internal), hex(up[1]), hex(up[2])))
            continue
        sizes = []
        for p in SIZES:
            v = ctypes.c_int()
            if p not in (0x8060, 0x8061):  # no LUMINANCE/INTENSITY_SIZE in core
                raw.glGetTexLevelParameteriv(target, 0, p, ctypes.byref(v))
            sizes.append(v.value)
        for pname, value in zip(PACK, TIGHT):
            raw.glPixelStorei(pname, value)
        fmt, typ = c.read
        if c.base == P.GL_DEPTH_COMPONENT:
            core_fmt, core_type, comps = fmt, typ, 1
        else:
            core_fmt, core_type, comps = P.GL_RGBA, P.readback_type(fmt, typ), 4
        itemsize = np.dtype(P._DTYPES[core_type][0]).itemsize
        got = ctypes.create_string_buffer(c.w * c.h * c.d * comps * itemsize)
        raw.glGetTexImage(target, 0, core_fmt, core_type, got)
        n = P.image_size(c.w, c.h, c.d, fmt, typ, c.pack, c.dims)
        packed = P.pack(got.raw, c.w, c.h, c.d, fmt, typ, c.pack, c.base, core_type,
                        dims=c.dims, into=b"\xab" * n)
        raw.glDeleteTextures(1, ctypes.byref(name))
        e = raw.glGetError()
        out.append((packed, sizes) if not e else ("core error", e, "after the upload"))
    return out


def _storage_sizes(base, core_sizes):
    """Core's R/G/B/A/depth sizes where compat reports L, I, A, LA sizes."""
    r, g, b, a, _, _, depth = core_sizes
    return {P.GL_ALPHA: [0, 0, 0, r, 0, 0, 0], P.GL_LUMINANCE: [0, 0, 0, 0, r, 0, 0],
            P.GL_INTENSITY: [0, 0, 0, 0, 0, r, 0],
            P.GL_LUMINANCE_ALPHA: [0, 0, 0, g, r, 0, 0]}.get(base, list(core_sizes))


def _run(cases):
    expected = testing.run_mesa(lambda GL, GLU: _compat(GL, cases))
    actual = testing.run_fixedfunc(lambda gl, glu: _core(cases), "egl")
    return expected, actual


def _mismatches(cases, expected, actual):
    bad = []
    for c, e, a in zip(cases, expected, actual):
        if e[0] == "error" or a[0] in ("error", "core error"):
            if tuple(e) != tuple(a):
                bad.append((hex(c.internal), hex(c.fmt), hex(c.typ), e, a))
            continue
        if e[0] != a[0]:
            diff = np.flatnonzero(np.frombuffer(e[0], np.uint8) != np.frombuffer(a[0], np.uint8))
            bad.append((hex(c.internal), hex(c.fmt), hex(c.typ), c.store, c.pack, c.read,
                        f"{len(diff)} bytes differ from byte {diff[:1]}"))
        elif _storage_sizes(c.base, a[1]) != e[1]:
            bad.append((hex(c.internal), hex(c.fmt), hex(c.typ), "sizes", e[1], a[1]))
        elif c.read[0] in (P.GL_RGBA, P.GL_DEPTH_COMPONENT) and e[1] != [P.component_size(
                c.internal, c.base, p, P.core_internal_format(c.internal, c.fmt, c.typ,
                                                              c.store[0])) for p in SIZES]:
            bad.append((hex(c.internal), hex(c.fmt), hex(c.typ), "component_size", e[1]))
    return bad


# -- every base internal format x client format x type -------------------------------------
def _matrix_cases():
    cases = []
    for internal in UNSIZED + SIZED:
        for fmt in COLOR_FORMATS:
            types = BASIC + PACKED.get(fmt, ())
            for typ in types:
                if P.check_format_type(fmt, typ):
                    continue
                cases.append(Case(internal, fmt, typ))
    for internal in (P.GL_DEPTH_COMPONENT, P.GL_DEPTH_COMPONENT16, P.GL_DEPTH_COMPONENT24,
                     P.GL_DEPTH_COMPONENT32):
        for typ in BASIC:
            cases.append(Case(internal, P.GL_DEPTH_COMPONENT, typ,
                              read=(P.GL_DEPTH_COMPONENT, P.GL_FLOAT)))
    return cases


@pytest.mark.xfail(strict=True, reason="GL_COMPRESSED_LUMINANCE_ALPHA: compat Mesa stores LATC2, "
                   "core RGTC2 (the same blocks); util_format encodes and decodes the two "
                   "differently (values a step of 1/255 or a float ulp apart)")
def test_compressed_luminance_alpha():
    cases = [Case(0x84EB, P.GL_LUMINANCE_ALPHA, P.GL_UNSIGNED_BYTE, 8, 8)]
    expected, actual = _run(cases)
    assert not _mismatches(cases, expected, actual)


@pytest.fixture(scope="module")
def matrix():
    cases = _matrix_cases()
    return cases, *_run(cases)


def test_matrix_is_large_and_not_blank(matrix):
    cases, expected, actual = matrix
    assert len(cases) > 2000
    images = [e[0] for e in expected if e[0] != "error"]
    assert len(images) == len(cases)  # every pair the matrix holds is valid in Mesa
    assert len(set(images)) > len(images) // 2  # the data differ, images are not blank


@pytest.mark.parametrize("internal", UNSIZED + SIZED + (P.GL_DEPTH_COMPONENT,),
                         ids=lambda i: hex(i))
def test_upload_matches_mesa(matrix, internal):
    cases, expected, actual = matrix
    rows = [i for i, c in enumerate(cases) if c.internal == internal
            or (internal == P.GL_DEPTH_COMPONENT and c.base == P.GL_DEPTH_COMPONENT)]
    assert rows
    bad = _mismatches([cases[i] for i in rows], [expected[i] for i in rows],
                      [actual[i] for i in rows])
    assert not bad, bad


# -- the UNPACK pixel store -------------------------------------------------------------------
def _store(swap=0, row_length=0, image_height=0, skip_pixels=0, skip_rows=0, skip_images=0,
           alignment=4):
    return (swap, 0, row_length, image_height, skip_pixels, skip_rows, skip_images, alignment)


STORE_FORMATS = ((P.GL_RGB, P.GL_UNSIGNED_BYTE), (P.GL_LUMINANCE_ALPHA, P.GL_UNSIGNED_BYTE),
                 (P.GL_LUMINANCE, P.GL_UNSIGNED_SHORT), (P.GL_RGBA, P.GL_SHORT),
                 (P.GL_BGR, P.GL_HALF_FLOAT), (P.GL_RGB, P.GL_UNSIGNED_BYTE_3_3_2),
                 (P.GL_RGB, P.GL_UNSIGNED_SHORT_5_6_5), (P.GL_ALPHA, P.GL_FLOAT),
                 (P.GL_RGBA, P.GL_UNSIGNED_INT_8_8_8_8))
STORES = [_store(alignment=a) for a in (1, 2, 4, 8)] + [
    _store(row_length=7, alignment=8), _store(skip_rows=2, skip_pixels=3),
    _store(row_length=9, skip_rows=1, skip_pixels=2, alignment=2)]
# SWAP_BYTES without skips: Mesa's texstore_rgba swaps the rows from the start of
# the client's buffer, before the skips are applied (it then reads rows it never
# swapped, and past its copy: uninitialized memory), so skips are left out here.
SWAPS = [_store(swap=1, alignment=a) for a in (1, 8)] + [_store(swap=1, row_length=7)]
SWAP_FORMATS = ((P.GL_LUMINANCE, P.GL_UNSIGNED_SHORT), (P.GL_RGBA, P.GL_SHORT),
                (P.GL_RGB, P.GL_UNSIGNED_INT), (P.GL_LUMINANCE_ALPHA, P.GL_INT),
                (P.GL_RGBA, P.GL_FLOAT), (P.GL_RG, P.GL_HALF_FLOAT),
                (P.GL_RGB, P.GL_UNSIGNED_SHORT_5_6_5), (P.GL_BGRA, P.GL_UNSIGNED_SHORT_4_4_4_4),
                (P.GL_RGBA, P.GL_UNSIGNED_INT_2_10_10_10_REV),
                (P.GL_ABGR_EXT, P.GL_UNSIGNED_INT_8_8_8_8))


def _store_cases():
    cases = []
    for internal in (P.GL_ALPHA, P.GL_LUMINANCE_ALPHA, P.GL_RGBA, 0x8042):  # 0x8042: L16
        for (fmt, typ), store in itertools.product(STORE_FORMATS, STORES):
            cases.append(Case(internal, fmt, typ, 5, 3, store=store))
        for (fmt, typ), store in itertools.product(SWAP_FORMATS, SWAPS):
            cases.append(Case(internal, fmt, typ, 5, 3, store=store))
        # 3D: image height and skipped images; 1D: skipped rows still count
        for fmt, typ in STORE_FORMATS[:4]:
            for store in (_store(image_height=5, skip_images=1, alignment=1),
                          _store(image_height=4, skip_images=2, skip_rows=1, row_length=6)):
                cases.append(Case(internal, fmt, typ, 3, 2, 3, dims=3, store=store))
            cases.append(Case(internal, fmt, typ, 7, 1, dims=1,
                              store=_store(skip_rows=2, skip_pixels=1, row_length=9)))
    for typ in (P.GL_UNSIGNED_SHORT, P.GL_UNSIGNED_INT, P.GL_FLOAT):   # depth, swapped
        cases.append(Case(P.GL_DEPTH_COMPONENT, P.GL_DEPTH_COMPONENT, typ, 5, 3,
                          store=_store(swap=1), read=(P.GL_DEPTH_COMPONENT, P.GL_FLOAT)))
    # storage chosen with byte swapping: the matching format does not apply
    for internal, fmt, typ in ((P.GL_LUMINANCE, P.GL_LUMINANCE, P.GL_UNSIGNED_SHORT),
                               (P.GL_RGBA, P.GL_RGBA, P.GL_UNSIGNED_SHORT_4_4_4_4),
                               (P.GL_RGBA, P.GL_RGBA, P.GL_UNSIGNED_SHORT_5_5_5_1),
                               (P.GL_DEPTH_COMPONENT, P.GL_DEPTH_COMPONENT, P.GL_UNSIGNED_SHORT)):
        read = (P.GL_DEPTH_COMPONENT, P.GL_FLOAT) if fmt == P.GL_DEPTH_COMPONENT else None
        cases.append(Case(internal, fmt, typ, 4, 2, store=_store(swap=1), read=read or
                          (P.GL_RGBA, P.GL_FLOAT)))
    return cases


def test_unpack_store_matches_mesa():
    cases = _store_cases()
    expected, actual = _run(cases)
    assert all(e[0] != "error" for e in expected)
    assert not _mismatches(cases, expected, actual)


def test_image_size_follows_the_store():
    """The sizes the store cases read (and so the bounds check) against a direct
    count: skipped rows and images, padded rows, the last row unpadded."""
    assert P.image_size(5, 3, 1, P.GL_RGB, P.GL_UNSIGNED_BYTE, _store(alignment=4), 2) == 16 * 2 + 15
    assert P.image_size(5, 3, 1, P.GL_RGB, P.GL_UNSIGNED_BYTE, _store(alignment=8), 2) == 16 * 2 + 15
    assert P.image_size(5, 3, 1, P.GL_RGB, P.GL_UNSIGNED_BYTE,
                        _store(row_length=7, skip_rows=2, skip_pixels=3, alignment=1), 2) \
        == 21 * 4 + 9 + 15
    st = _store(image_height=5, skip_images=1, alignment=1)
    assert P.image_size(3, 2, 3, P.GL_LUMINANCE, P.GL_UNSIGNED_SHORT, st, 3) == 30 * 3 + 6 + 6
    assert P.image_size(3, 2, 1, P.GL_LUMINANCE, P.GL_UNSIGNED_SHORT, st, 2) == 6 + 6
    assert P.image_size(0, 2, 1, P.GL_RGBA, P.GL_UNSIGNED_BYTE, st, 2) == 0


# -- glGetTexImage: every client format and type, PACK store --------------------------------
def _pack_cases():
    cases = []
    internals = (P.GL_ALPHA, P.GL_LUMINANCE, P.GL_LUMINANCE_ALPHA, P.GL_INTENSITY, P.GL_RGB,
                 P.GL_RGBA, 0x8042, P.GL_RGBA16, 0x881A, 0x8816)  # L16, RGBA16F, ALPHA32F
    for internal in internals:
        for fmt in COLOR_FORMATS:
            for typ in BASIC + PACKED.get(fmt, ()):
                cases.append(Case(internal, P.GL_RGBA, P.GL_FLOAT, 4, 3, read=(fmt, typ)))
    for store in STORES + SWAPS:
        for internal in (P.GL_LUMINANCE_ALPHA, P.GL_RGBA):
            for fmt, typ in STORE_FORMATS + SWAP_FORMATS:
                cases.append(Case(internal, P.GL_RGBA, P.GL_UNSIGNED_BYTE, 5, 3,
                                  pack=store, read=(fmt, typ)))
    for internal in (P.GL_ALPHA, P.GL_RGB):
        for fmt, typ in STORE_FORMATS[:4]:
            cases.append(Case(internal, P.GL_RGBA, P.GL_UNSIGNED_BYTE, 3, 2, 3, dims=3,
                              pack=_store(image_height=4, skip_images=1, skip_rows=1),
                              read=(fmt, typ)))
    for internal in (P.GL_DEPTH_COMPONENT16, P.GL_DEPTH_COMPONENT24, P.GL_DEPTH_COMPONENT32):
        for typ in BASIC:
            cases.append(Case(internal, P.GL_DEPTH_COMPONENT, P.GL_FLOAT, 5, 3,
                              pack=_store(alignment=8, skip_pixels=1),
                              read=(P.GL_DEPTH_COMPONENT, typ)))
    return cases


def _pack_known_deviation(c):
    """Reads pack() does not match yet (it converts from core's float readback):
    8-bit RGBA storage read as 10-bit packed types (Mesa packs the stored bytes
    straight, _mesa_pack_ubyte_rgba_row), 16-bit storage read as packed types of
    8 bits or less (Mesa narrows to ubyte first), and float storage read as
    GL_LUMINANCE(_ALPHA)/GL_UNSIGNED_INT."""
    fmt, typ = c.read
    if c.internal == P.GL_RGBA and typ in (P.GL_UNSIGNED_INT_10_10_10_2,
                                           P.GL_UNSIGNED_INT_2_10_10_10_REV):
        return True
    if c.internal == P.GL_RGBA16 and typ in P._FIELDS and (fmt, typ) not in P._BYTE_ORDER:
        return True
    return c.internal in (0x881A, 0x8816) and typ == P.GL_UNSIGNED_INT and fmt in (
        P.GL_LUMINANCE, P.GL_LUMINANCE_ALPHA)


@pytest.mark.xfail(strict=True, reason=_pack_known_deviation.__doc__)
def test_pack_known_deviations():
    cases = [c for c in _pack_cases() if _pack_known_deviation(c)]
    expected, actual = _run(cases)
    assert not _mismatches(cases, expected, actual)


def test_pack_matches_mesa():
    cases = [c for c in _pack_cases() if not _pack_known_deviation(c)]
    expected, actual = _run(cases)
    assert all(e[0] != "error" for e in expected)
    assert len({e[0] for e in expected}) > len(cases) // 2
    assert not _mismatches(cases, expected, actual)


# -- errors: Mesa's codes and order ------------------------------------------------------------
ERROR_CASES = (
    (P.GL_RGBA, P.GL_RGBA, P.GL_BITMAP), (P.GL_RGBA, P.GL_RGB, P.GL_UNSIGNED_SHORT_4_4_4_4),
    (P.GL_RGBA, P.GL_RGBA, P.GL_UNSIGNED_SHORT_5_6_5), (P.GL_RGB, P.GL_BGR, P.GL_UNSIGNED_BYTE_3_3_2),
    (P.GL_RGBA, P.GL_ABGR_EXT, P.GL_UNSIGNED_SHORT_5_5_5_1),
    (P.GL_RGBA, P.GL_LUMINANCE, P.GL_UNSIGNED_INT_8_8_8_8),
    (P.GL_DEPTH_COMPONENT, P.GL_RGBA, P.GL_UNSIGNED_BYTE),
    (P.GL_RGBA, P.GL_DEPTH_COMPONENT, P.GL_FLOAT), (P.GL_RGBA, P.GL_STENCIL_INDEX, P.GL_UNSIGNED_BYTE),
    (P.GL_DEPTH_COMPONENT, P.GL_COLOR_INDEX, P.GL_UNSIGNED_BYTE),
    (0x1234, P.GL_RGBA, P.GL_UNSIGNED_BYTE), (5, P.GL_RGBA, P.GL_UNSIGNED_BYTE),
    (0, P.GL_RGBA, P.GL_UNSIGNED_BYTE), (P.GL_RGBA, 0x1234, P.GL_UNSIGNED_BYTE),
    (P.GL_RGBA, P.GL_RGBA, 0x1234), (0x1234, P.GL_RGBA, 0x1234),
    (0x1234, P.GL_RGBA, P.GL_UNSIGNED_SHORT_5_6_5), (P.GL_DEPTH_COMPONENT, P.GL_RGB, 0x1234),
    (P.GL_LUMINANCE, P.GL_INTENSITY, P.GL_UNSIGNED_BYTE),
    (P.GL_RGBA, P.GL_DEPTH_STENCIL, P.GL_UNSIGNED_BYTE),
    (P.GL_RGBA, P.GL_DEPTH_STENCIL, P.GL_UNSIGNED_INT_24_8),
    (P.GL_RGBA, P.GL_RG, P.GL_UNSIGNED_INT_10F_11F_11F_REV),
    (P.GL_RGBA, P.GL_RGBA, P.GL_UNSIGNED_INT_24_8), (P.GL_RGBA, P.GL_BGR, P.GL_UNSIGNED_INT_2_10_10_10_REV),
    (P.GL_RGBA, P.GL_GREEN, P.GL_HALF_FLOAT_OES), (P.GL_RGBA, P.GL_BGR, P.GL_HALF_FLOAT_OES),
)


def test_errors_match_mesa():
    cases = [Case(i, f, t, 2, 2, data=b"\0" * 256) for i, f, t in ERROR_CASES]
    expected, actual = _run(cases)
    codes = [e[1] for e in expected if e[0] == "error"]
    assert len(codes) == len(cases)
    assert {P.GL_INVALID_ENUM, P.GL_INVALID_VALUE, P.GL_INVALID_OPERATION} <= set(codes)
    assert not _mismatches(cases, expected, actual)


def test_other_valid_pairs_match_mesa():
    """Pairs Mesa accepts that are not plain color data: color indices (through
    the default pixel maps: zero), bitmaps, depth-stencil data for a depth
    texture, packed-float RGB."""
    cases = [Case(P.GL_RGBA, P.GL_COLOR_INDEX, P.GL_UNSIGNED_BYTE, 4, 2),
             Case(P.GL_LUMINANCE_ALPHA, P.GL_COLOR_INDEX, P.GL_FLOAT, 4, 2),
             Case(P.GL_ALPHA, P.GL_COLOR_INDEX, P.GL_BITMAP, 9, 3, store=_store(skip_pixels=3)),
             Case(P.GL_RGB, P.GL_RGB, P.GL_UNSIGNED_INT_10F_11F_11F_REV, 4, 2),
             Case(P.GL_LUMINANCE, P.GL_RGB, P.GL_UNSIGNED_INT_5_9_9_9_REV, 4, 2),
             Case(P.GL_DEPTH_COMPONENT24, P.GL_DEPTH_STENCIL, P.GL_UNSIGNED_INT_24_8, 4, 2,
                  read=(P.GL_DEPTH_COMPONENT, P.GL_UNSIGNED_INT))]
    expected, actual = _run(cases)
    assert all(e[0] != "error" for e in expected), expected
    assert not _mismatches(cases, expected, actual)


# -- the client's data forms ---------------------------------------------------------------------
def test_data_forms_match_pyopengl():
    """What PyOpenGL's glTexImage2D makes of numpy arrays (cast to the type's
    dtype, not reinterpreted), lists (ctypes arrays, ints wrapping), bytes,
    ctypes arrays."""
    rng = np.random.default_rng(5)
    f32 = rng.uniform(-300, 300, (3, 5, 4)).astype(np.float32)
    i32 = rng.integers(-70000, 70000, (3, 5, 4)).astype(np.int32)
    strided = np.arange(3 * 10 * 4, dtype=np.uint16).reshape(3, 10, 4)[:, ::2]
    u8 = rng.integers(0, 256, 60).astype(np.uint8)
    forms = [(P.GL_UNSIGNED_BYTE, f32), (P.GL_UNSIGNED_BYTE, i32), (P.GL_FLOAT, i32),
             (P.GL_UNSIGNED_SHORT, strided), (P.GL_SHORT, f32), (P.GL_HALF_FLOAT, f32 / 300),
             (P.GL_UNSIGNED_BYTE, [int(v) for v in i32.reshape(-1)]),
             (P.GL_UNSIGNED_SHORT, i32.reshape(3, 20).tolist()),
             (P.GL_FLOAT, [float(v) for v in f32.reshape(-1) / 300]),
             (P.GL_UNSIGNED_BYTE, bytes(u8)), (P.GL_UNSIGNED_BYTE, bytearray(u8)),
             (P.GL_UNSIGNED_BYTE, (ctypes.c_ubyte * 60)(*u8)),
             (P.GL_UNSIGNED_SHORT_4_4_4_4, (ctypes.c_ushort * 15)(*range(0, 60000, 4000)))]
    cases = [Case(P.GL_RGBA16 if t != P.GL_UNSIGNED_BYTE else P.GL_LUMINANCE_ALPHA,
                  P.GL_RGBA, t, 5, 3, data=d) for t, d in forms]
    expected, actual = _run(cases)
    assert all(e[0] != "error" for e in expected)
    assert not _mismatches(cases, expected, actual)


def test_pointer_none_and_bounds():
    store = _store()
    size = P.image_size(5, 3, 1, P.GL_RGB, P.GL_UNSIGNED_BYTE, store, 2)
    assert size == 47
    data = bytes(range(size))
    ref = P.unpack(data, 5, 3, 1, P.GL_RGB, P.GL_UNSIGNED_BYTE, store, P.GL_RGB, "glTexImage2D")
    buf = ctypes.create_string_buffer(data)
    for pointer in (ctypes.cast(buf, ctypes.c_void_p), ctypes.cast(buf, ctypes.POINTER(ctypes.c_ubyte))):
        assert P.unpack(pointer, 5, 3, 1, P.GL_RGB, P.GL_UNSIGNED_BYTE, store, P.GL_RGB,
                        "glTexImage2D") == ref
    assert ref[1:] == (P.GL_RGB, P.GL_UNSIGNED_BYTE) and len(ref[0]) == 45
    assert P.unpack(None, 5, 3, 1, P.GL_RGB, P.GL_UNSIGNED_BYTE, store, P.GL_RGB, "x") is None
    assert P.unpack(ctypes.c_void_p(), 5, 3, 1, P.GL_RGB, P.GL_UNSIGNED_BYTE, store, P.GL_RGB,
                    "x") is None
    for short in (data[:-1], np.zeros(46, np.uint8), list(range(46)), np.zeros(46, np.float32)):
        with pytest.raises(ValueError, match=r"glTexImage2D: .*46 bytes.* 47 bytes"):
            P.unpack(short, 5, 3, 1, P.GL_RGB, P.GL_UNSIGNED_BYTE, store, P.GL_RGB,
                     "glTexImage2D")
    with pytest.raises(ValueError, match=r"glTexSubImage2D: .*88 bytes.* 90 bytes"):
        P.unpack(np.zeros(44, np.uint16), 5, 3, 1, P.GL_RGB, P.GL_UNSIGNED_SHORT, _store(alignment=1),
                 P.GL_RGB, "glTexSubImage2D")


def test_swizzle_table():
    assert P.swizzle(P.GL_ALPHA) == (P.GL_ZERO, P.GL_ZERO, P.GL_ZERO, P.GL_RED)
    assert P.swizzle(P.GL_LUMINANCE) == (P.GL_RED, P.GL_RED, P.GL_RED, P.GL_ONE)
    assert P.swizzle(P.GL_LUMINANCE_ALPHA) == (P.GL_RED, P.GL_RED, P.GL_RED, P.GL_GREEN)
    assert P.swizzle(P.GL_INTENSITY) == (P.GL_RED,) * 4
    assert P.swizzle(P.GL_RGBA) == (P.GL_RED, P.GL_GREEN, P.GL_BLUE, P.GL_ALPHA)
