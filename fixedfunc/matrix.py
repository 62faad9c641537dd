"""4x4 matrices and the GL matrix stacks, computed as Mesa 22.3 computes them.

Matrices are flat lists of 16 floats in GL's column-major order (element
(row r, column c) at index ``c*4 + r``), which is what glLoadMatrix takes and
glGet returns.  Mesa keeps them in GLfloat and forms every matrix call in
float arithmetic (src/mesa/math/m_matrix.c, src/mesa/main/matrix.c): the
arguments are converted to GLfloat first and each product and sum is
rounded to float32 in the order the C code writes it (x86-64 baseline: SSE,
no fused multiply-add).  So do the stacks here, and so the matrices read
back with glGet are Mesa's to the last bit and the pixels drawn with them
are Mesa's.

How: a product of two float32 values is exact in a double, and a double
sum, difference, quotient or square root of float32 values rounded to
float32 is the correctly rounded float32 result (53 >= 2 * 24 + 2), so each
float operation is one double operation and one rounding.  Roundings are
done many at a time with ``struct`` (one C call for a whole column or
matrix); matrix calls are frequent and tiny, so this stays in pure Python.

Mesa also tracks what kind of matrix each one is (MAT_FLAG_* flags, the
type that _math_matrix_analyse derives from them when a draw needs the
matrix) and inverts it with a routine chosen by that type.  The flags pick
matmul34 or matmul4 for products and the inverse that lights normals, so
:class:`MatrixStack` tracks them exactly as Mesa does, and analyses a matrix
where Mesa does (glPushMatrix, draws, glRasterPos).
"""
import ctypes
import math
import struct

from .errors import GL_INVALID_VALUE, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW

IDENTITY = (1.0, 0.0, 0.0, 0.0,
            0.0, 1.0, 0.0, 0.0,
            0.0, 0.0, 1.0, 0.0,
            0.0, 0.0, 0.0, 1.0)

_F32 = struct.Struct("f")
_S3, _S4, _S8, _S9, _S12 = (struct.Struct(f"{n}f") for n in (3, 4, 8, 9, 12))
_S6, _S16, _S36, _S64 = (struct.Struct(f"{n}f") for n in (6, 16, 36, 64))
_S3_pack, _S3_unpack, _S4_pack, _S4_unpack = _S3.pack, _S3.unpack, _S4.pack, _S4.unpack
_S8_pack, _S8_unpack = _S8.pack, _S8.unpack
_S16_pack = _S16.pack


def f32(x):
    """x rounded to float32, the precision GL (and libGLU) store values in."""
    return _F32.unpack(_F32.pack(x))[0]


def _not_numbers(*values):
    """The TypeError Python's float arithmetic gives for a non-number."""
    bad = next((v for v in values if not isinstance(v, (int, float))), values[0])
    return TypeError(f"must be real number, not {type(bad).__name__}")


def _r(struct_, values):
    """float32 rounding of many doubles with one C call (``struct_`` is the
    Struct for their count); a list, as matrices are."""
    return list(struct_.unpack(struct_.pack(*values)))


# -- Mesa's matrix flags and types (m_matrix.c, m_matrix.h) ---------------------------
FLAG_GENERAL = 0x1
FLAG_ROTATION = 0x2
FLAG_TRANSLATION = 0x4
FLAG_UNIFORM_SCALE = 0x8
FLAG_GENERAL_SCALE = 0x10
FLAG_GENERAL_3D = 0x20
FLAG_PERSPECTIVE = 0x40
FLAG_SINGULAR = 0x80
DIRTY_TYPE = 0x100
DIRTY_FLAGS = 0x200
DIRTY_INVERSE = 0x400
DIRTY = DIRTY_TYPE | DIRTY_FLAGS | DIRTY_INVERSE
FLAGS_ANGLE_PRESERVING = FLAG_ROTATION | FLAG_TRANSLATION | FLAG_UNIFORM_SCALE
FLAGS_GEOMETRY = 0xFF
FLAGS_LENGTH_PRESERVING = FLAG_ROTATION | FLAG_TRANSLATION
FLAGS_3D = (FLAG_ROTATION | FLAG_TRANSLATION | FLAG_UNIFORM_SCALE | FLAG_GENERAL_SCALE
            | FLAG_GENERAL_3D)
# TEST_MAT_FLAGS(mat, a) is "no geometry flag outside a": flags & _NOT[a] == 0.
_NOT_3D = FLAGS_GEOMETRY & ~FLAGS_3D
_NOT_ANGLE_PRESERVING = FLAGS_GEOMETRY & ~FLAGS_ANGLE_PRESERVING
_NOT_LENGTH_PRESERVING = FLAGS_GEOMETRY & ~FLAGS_LENGTH_PRESERVING
_NOT_NO_ROT = FLAGS_GEOMETRY & ~(FLAG_TRANSLATION | FLAG_UNIFORM_SCALE | FLAG_GENERAL_SCALE)

(MATRIX_GENERAL, MATRIX_IDENTITY, MATRIX_3D_NO_ROT, MATRIX_PERSPECTIVE, MATRIX_2D,
 MATRIX_2D_NO_ROT, MATRIX_3D) = range(7)


# -- products ----------------------------------------------------------------------
def _product_source(name, rows, known=None):
    """The source of matmul4 (rows=4) or matmul34 (rows=3), unrolled.

    matmul4:  P(i,j) = ((A(i,0)B(0,j) + A(i,1)B(1,j)) + A(i,2)B(2,j)) + A(i,3)B(3,j)
    matmul34: rows 0-2 only, without the A(i,3)B(3,j) term but + A(i,3) in
    column 3; row 3 is (0, 0, 0, 1).  Every product and sum is a float.

    ``known`` maps indices of B that are always exactly 0.0 or 1.0 (a
    rotation's zeros) to that value: a product with such an entry is exact,
    and so is a sum with such a zero product, so those steps are left to
    double arithmetic (which gives the same value, signed zeros and NaNs
    included) and only the others are rounded, a stage at a time, with one
    C call per stage.
    """
    known = known or {}
    products = []  # the products to round, in stage 0
    stages = []  # stages[d]: the sums rounded in stage d + 1
    cells = {}
    for j in range(4):
        for i in range(rows):
            terms = []  # (expression, is an exact zero)
            for k in range(4 if rows == 4 else 3):
                b = known.get(j * 4 + k)
                if b == 0.0:
                    terms.append((f"a{k * 4 + i}*0.0", True))
                elif b == 1.0:
                    terms.append((f"a{k * 4 + i}", False))
                else:
                    products.append(f"a{k * 4 + i}*b{j * 4 + k}")
                    terms.append((f"t[{len(products) - 1}]", False))
            if rows == 3 and j == 3:
                terms.append((f"a{12 + i}", False))
            acc, acc_zero, depth = terms[0][0], terms[0][1], 0
            for term, zero in terms[1:]:
                if zero or acc_zero:  # adding a +-0 (or NaN) product is exact
                    acc = f"({acc} + {term})"
                    acc_zero = acc_zero and zero
                else:
                    if len(stages) <= depth:
                        stages.append([])
                    stages[depth].append(f"{acc} + {term}")
                    acc = f"s{depth}[{len(stages[depth]) - 1}]"
                    depth += 1
            cells[j * 4 + i] = acc
    if rows == 3:
        cells.update({3: "0.0", 7: "0.0", 11: "0.0", 15: "1.0"})
    lines = [f"def {name}(a, b):",
             "    " + ", ".join(f"a{i}" for i in range(16)) + ", = a",
             "    " + ", ".join(f"b{i}" for i in range(16)) + ", = b"]
    if products:
        lines.append(f"    t = _round({len(products)}, ({', '.join(products)}))")
    for d, items in enumerate(stages):
        lines.append(f"    s{d} = _round({len(items)}, ({', '.join(items)}))")
    lines.append("    return [" + ", ".join(cells[c] for c in range(16)) + "]")
    return "\n".join(lines)


_STRUCTS = {}


def _round(n, values):
    """float32 rounding of ``n`` doubles with one C call."""
    st = _STRUCTS.get(n)
    if st is None:
        st = _STRUCTS[n] = struct.Struct(f"{n}f")
    return st.unpack(st.pack(*values))


# The zeros (and the one) of the rotations _math_matrix_rotate multiplies by:
# any axis, and the axis-aligned ones.
_ROTATION_ANY = {3: 0.0, 7: 0.0, 11: 0.0, 12: 0.0, 13: 0.0, 14: 0.0, 15: 1.0}
_ROTATION_SHAPES = {
    "any": _ROTATION_ANY,
    "x": {**_ROTATION_ANY, 0: 1.0, 1: 0.0, 2: 0.0, 4: 0.0, 8: 0.0},
    "y": {**_ROTATION_ANY, 5: 1.0, 1: 0.0, 4: 0.0, 6: 0.0, 9: 0.0},
    "z": {**_ROTATION_ANY, 10: 1.0, 2: 0.0, 6: 0.0, 8: 0.0, 9: 0.0},
}
exec(_product_source("matmul4", 4))  # noqa: S102 (generated from the formula above)
exec(_product_source("matmul34", 3))  # noqa: S102
_ROTATE = {}  # shape -> (matmul34, matmul4) for that rotation's known entries
for _shape, _known in _ROTATION_SHAPES.items():
    exec(_product_source("_r34", 3, _known))  # noqa: S102
    exec(_product_source("_r4", 4, _known))  # noqa: S102
    _ROTATE[_shape] = (_r34, _r4)  # noqa: F821 (defined just above)
del _shape, _known, _r34, _r4  # noqa: F821


def multiply(a, b):
    """a @ b as Mesa's matmul4 forms it in GLfloat (``a`` and ``b`` hold
    float32 values): see _product_source."""
    return matmul4(a, b)


multiply_f32 = multiply


def _mul(flags, a, b):
    """matmul34 when ``flags`` say both matrices are 3D (rows 0-2 affine),
    else matmul4: Mesa's matrix_multf and _math_matrix_mul_matrix."""
    return matmul34(a, b) if not flags & _NOT_3D else matmul4(a, b)


NOT_3D = _NOT_3D


def mul_matrix(a, b):
    """_math_matrix_mul_matrix(dest, a, b) for two :class:`Analysed`
    matrices: a @ b (the MVP is mul_matrix(projection, modelview))."""
    return _mul(a.flags | b.flags, a, b)


def translate_f32(m, x, y, z):
    """m @ T(x, y, z) as Mesa's _math_matrix_translate does it in GLfloat:
    m[12+i] = ((m[i] x + m[4+i] y) + m[8+i] z) + m[12+i], rounded at each step."""
    x, y, z = _S3.unpack(_S3.pack(x, y, z))
    p = _S12.unpack(_S12.pack(m[0] * x, m[1] * x, m[2] * x, m[3] * x,
                              m[4] * y, m[5] * y, m[6] * y, m[7] * y,
                              m[8] * z, m[9] * z, m[10] * z, m[11] * z))
    s = _S4.unpack(_S4.pack(p[0] + p[4], p[1] + p[5], p[2] + p[6], p[3] + p[7]))
    s = _S4.unpack(_S4.pack(s[0] + p[8], s[1] + p[9], s[2] + p[10], s[3] + p[11]))
    return list(m[:12]) + list(_S4.unpack(_S4.pack(s[0] + m[12], s[1] + m[13],
                                                    s[2] + m[14], s[3] + m[15])))


def transform_point(m, x, y, z, w):
    """m @ (x, y, z, w) in GLfloat, as Mesa's TRANSFORM_POINT (m_matrix.h)
    computes it: each product and each sum, left to right, rounded."""
    x, y, z, w = f32(x), f32(y), f32(z), f32(w)
    return tuple(f32(f32(f32(f32(m[i] * x) + f32(m[4 + i] * y)) + f32(m[8 + i] * z))
                     + f32(m[12 + i] * w)) for i in range(4))


def transform_direction(m, x, y, z):
    """The upper 3x3 of m @ (x, y, z) in GLfloat (Mesa's TRANSFORM_DIRECTION)."""
    x, y, z = f32(x), f32(y), f32(z)
    return tuple(f32(f32(f32(x * m[i]) + f32(y * m[4 + i])) + f32(z * m[8 + i]))
                 for i in range(3))


def normalize3fv(v):
    """Mesa's NORMALIZE_3FV (macros.h) in GLfloat: len = v.v, then each
    component times 1.0f / sqrtf(len); unchanged when len is 0.  (A float
    square root or quotient computed in double and rounded once is the
    float one.)"""
    x, y, z = f32(v[0]), f32(v[1]), f32(v[2])
    length = f32(f32(f32(x * x) + f32(y * y)) + f32(z * z))
    if not length:
        return (x, y, z)
    inv = f32(1.0 / f32(math.sqrt(length)))
    return (f32(x * inv), f32(y * inv), f32(z * inv))


def cos_cutoff(cutoff):
    """Mesa's _CosCutoff: cosf((float)(cutoff * M_PI / 180.0)), 0 below 0."""
    c = _cosf(f32(float(cutoff) * math.pi / 180.0))
    return 0.0 if c < 0 else c


# -- the matrices of glRotate, glFrustum and glOrtho ------------------------------------
def _libm():
    from .clibs import find
    lib = ctypes.CDLL(find("m", "libm.so.6") or "libm.so.6")
    for name in ("sinf", "cosf"):
        fn = getattr(lib, name)
        fn.restype, fn.argtypes = ctypes.c_float, [ctypes.c_float]
    return lib.sinf, lib.cosf


_sinf, _cosf = _libm()
_1E_4 = f32(1.0e-4)
_rotations = {}  # recent glRotate arguments -> rotation(); programs repeat them


def rotation(angle, x, y, z):
    """(shape, matrix): the matrix _math_matrix_rotate multiplies by, for
    float32 arguments, and which of _ROTATION_SHAPES it has; None where it
    leaves the matrix as it is (an axis shorter than 1e-4).

    s and c are the C library's sinf and cosf of angle * M_PI / 180.0 (a
    double, converted to float for the call).  An axis along x, y or z puts
    c and +-s in place exactly; any other is normalized with sqrtf and the
    matrix built from float products.
    """
    rad = angle * math.pi / 180.0
    s, c = _sinf(rad), _cosf(rad)
    m = list(IDENTITY)
    if x == 0.0 and y == 0.0 and z != 0.0:  # about z
        m[0] = m[5] = c
        m[4], m[1] = (s, -s) if z < 0.0 else (-s, s)
        return "z", m
    if x == 0.0 and z == 0.0 and y != 0.0:  # about y
        m[0] = m[10] = c
        m[8], m[2] = (-s, s) if y < 0.0 else (s, -s)
        return "y", m
    if y == 0.0 and z == 0.0 and x != 0.0:  # about x
        m[5] = m[10] = c
        m[9], m[6] = (s, -s) if x < 0.0 else (-s, s)
        return "x", m
    # any other axis: normalized, the matrix built from float products
    xx, yy, zz = _S3.unpack(_S3.pack(x * x, y * y, z * z))
    mag = f32(math.sqrt(f32(f32(xx + yy) + zz)))
    if mag <= _1E_4:
        return None
    x, y, z = _S3.unpack(_S3.pack(x / mag, y / mag, z / mag))
    xx, yy, zz, xy, yz, zx, xs, ys, zs = _S9.unpack(_S9.pack(
        x * x, y * y, z * z, x * y, y * z, z * x, x * s, y * s, z * s))
    one_c = f32(1.0 - c)
    p = _S9.unpack(_S9.pack(one_c * xx, one_c * xy, one_c * zx, one_c * yy, one_c * yz,
                            one_c * zz, 0.0, 0.0, 0.0))
    # M(row, col) = m[col * 4 + row]
    (m[0], m[4], m[8], m[1], m[5], m[9], m[2], m[6], m[10]) = _S9.unpack(_S9.pack(
        p[0] + c, p[1] - zs, p[2] + ys,
        p[1] + zs, p[3] + c, p[4] - xs,
        p[2] - ys, p[4] + xs, p[5] + c))
    return "any", m


def frustum(l, r, b, t, n, f):
    """_math_matrix_frustum's matrix, for float32 arguments."""
    x, y, a, bb, c, d = _r(_S6, (
        f32(2.0 * n) / f32(r - l), f32(2.0 * n) / f32(t - b),
        f32(r + l) / f32(r - l), f32(t + b) / f32(t - b),
        -f32(f + n) / f32(f - n), -f32(f32(2.0 * f) * n) / f32(f - n)))
    return [x, 0.0, 0.0, 0.0,
            0.0, y, 0.0, 0.0,
            a, bb, c, -1.0,
            0.0, 0.0, d, 0.0]


def ortho(l, r, b, t, n, f):
    """_math_float_ortho's matrix, for float32 arguments."""
    sx, sy, sz, tx, ty, tz = _r(_S6, (
        2.0 / f32(r - l), 2.0 / f32(t - b), -2.0 / f32(f - n),
        -f32(r + l) / f32(r - l), -f32(t + b) / f32(t - b), -f32(f + n) / f32(f - n)))
    return [sx, 0.0, 0.0, 0.0,
            0.0, sy, 0.0, 0.0,
            0.0, 0.0, sz, 0.0,
            tx, ty, tz, 1.0]


# -- analysis (_math_matrix_analyse) ----------------------------------------------------
def _sq(x):
    return f32(x * x)


def _dot3(a, i, b, j):
    """DOT3(a + i, b + j) in float."""
    p = _S3.unpack(_S3.pack(a[i] * b[j], a[i + 1] * b[j + 1], a[i + 2] * b[j + 2]))
    return f32(f32(p[0] + p[1]) + p[2])


_EPS2 = _sq(f32(1e-6))
_MASK_NO_TRX = (1 << 12) | (1 << 13) | (1 << 14)
_MASK_NO_2D_SCALE = (1 << 16) | (1 << 21)


def _bits(*zeros, ones=()):
    return sum(1 << i for i in zeros) | sum(1 << (i + 16) for i in ones)


_MASK_IDENTITY = _bits(4, 8, 12, 1, 9, 13, 2, 6, 14, 3, 7, 11, ones=(0, 5, 10, 15))
_MASK_2D_NO_ROT = _bits(4, 8, 1, 9, 2, 6, 14, 3, 7, 11, ones=(10, 15))
_MASK_2D = _bits(8, 9, 2, 6, 14, 3, 7, 11, ones=(10, 15))
_MASK_3D_NO_ROT = _bits(4, 8, 1, 9, 2, 6, 3, 7, 11, ones=(15,))
_MASK_3D = _bits(3, 7, 11, ones=(15,))
_MASK_PERSPECTIVE = _bits(4, 12, 1, 13, 2, 6, 3, 7, 15)


def _analyse_from_scratch(m, flags):
    """(type, flags) from the values alone (analyse_from_scratch)."""
    mask = 0
    for i in range(16):
        if m[i] == 0.0:
            mask |= 1 << i
    for i in (0, 5, 10, 15):
        if m[i] == 1.0:
            mask |= 1 << (i + 16)
    flags &= ~FLAGS_GEOMETRY
    if (mask & _MASK_NO_TRX) != _MASK_NO_TRX:
        flags |= FLAG_TRANSLATION
    if mask == _MASK_IDENTITY:
        return MATRIX_IDENTITY, flags
    if (mask & _MASK_2D_NO_ROT) == _MASK_2D_NO_ROT:
        if (mask & _MASK_NO_2D_SCALE) != _MASK_NO_2D_SCALE:
            flags |= FLAG_GENERAL_SCALE
        return MATRIX_2D_NO_ROT, flags
    if (mask & _MASK_2D) == _MASK_2D:
        p = _S4.unpack(_S4.pack(m[0] * m[0], m[1] * m[1], m[4] * m[4], m[5] * m[5]))
        mm, m4m4 = f32(p[0] + p[1]), f32(p[2] + p[3])
        p = _S4.unpack(_S4.pack(m[0] * m[4], m[1] * m[5], 0.0, 0.0))
        mm4 = f32(p[0] + p[1])
        if _sq(f32(mm - 1.0)) > _EPS2 or _sq(f32(m4m4 - 1.0)) > _EPS2:
            flags |= FLAG_GENERAL_SCALE
        flags |= FLAG_GENERAL_3D if _sq(mm4) > _EPS2 else FLAG_ROTATION
        return MATRIX_2D, flags
    if (mask & _MASK_3D_NO_ROT) == _MASK_3D_NO_ROT:
        if _sq(f32(m[0] - m[5])) < _EPS2 and _sq(f32(m[0] - m[10])) < _EPS2:
            if _sq(f32(m[0] - 1.0)) > _EPS2:
                flags |= FLAG_UNIFORM_SCALE
        else:
            flags |= FLAG_GENERAL_SCALE
        return MATRIX_3D_NO_ROT, flags
    if (mask & _MASK_3D) == _MASK_3D:
        c1, c2, c3 = _dot3(m, 0, m, 0), _dot3(m, 4, m, 4), _dot3(m, 8, m, 8)
        d1 = _dot3(m, 0, m, 4)
        if _sq(f32(c1 - c2)) < _EPS2 and _sq(f32(c1 - c3)) < _EPS2:
            if _sq(f32(c1 - 1.0)) > _EPS2:
                flags |= FLAG_UNIFORM_SCALE
        else:
            flags |= FLAG_GENERAL_SCALE
        if _sq(d1) < _EPS2:
            p = _S9.unpack(_S9.pack(m[1] * m[6], m[2] * m[5], m[2] * m[4], m[0] * m[6],
                                    m[0] * m[5], m[1] * m[4], 0.0, 0.0, 0.0))
            cp = _S3.unpack(_S3.pack(p[0] - p[1], p[2] - p[3], p[4] - p[5]))
            cp = _S3.unpack(_S3.pack(cp[0] - m[8], cp[1] - m[9], cp[2] - m[10]))
            flags |= FLAG_ROTATION if _dot3(cp, 0, cp, 0) < _EPS2 else FLAG_GENERAL_3D
        else:
            flags |= FLAG_GENERAL_3D
        return MATRIX_3D, flags
    if (mask & _MASK_PERSPECTIVE) == _MASK_PERSPECTIVE and m[11] == -1.0:
        return MATRIX_PERSPECTIVE, flags | FLAG_GENERAL
    return MATRIX_GENERAL, flags | FLAG_GENERAL


def _analyse_from_flags(m, flags):
    """The type from flags that are known to be right (analyse_from_flags)."""
    if not flags & FLAGS_GEOMETRY:
        return MATRIX_IDENTITY
    if not flags & _NOT_NO_ROT:
        return MATRIX_2D_NO_ROT if m[10] == 1.0 and m[14] == 0.0 else MATRIX_3D_NO_ROT
    if not flags & _NOT_3D:
        if (m[8] == 0.0 and m[9] == 0.0 and m[2] == 0.0 and m[6] == 0.0 and m[10] == 1.0
                and m[14] == 0.0):
            return MATRIX_2D
        return MATRIX_3D
    if (m[4] == 0.0 and m[12] == 0.0 and m[1] == 0.0 and m[13] == 0.0 and m[2] == 0.0
            and m[6] == 0.0 and m[3] == 0.0 and m[7] == 0.0 and m[11] == -1.0
            and m[15] == 0.0):
        return MATRIX_PERSPECTIVE
    return MATRIX_GENERAL


# -- inversion (the inv_mat_tab routines), all in float ---------------------------------
def _invert_general(m):
    """invert_matrix_general: Gauss-Jordan with partial pivoting, unrolled as
    in Mesa (rows of [m | I]); None when singular."""
    f = f32
    # Rows of the matrix (MAT(m, r, c) = m[c*4 + r]) beside the identity.
    rows = [[m[r], m[4 + r], m[8 + r], m[12 + r]] + [1.0 if k == r else 0.0 for k in range(4)]
            for r in range(4)]
    r0, r1, r2, r3 = rows
    if abs(r3[0]) > abs(r2[0]):
        r3, r2 = r2, r3
    if abs(r2[0]) > abs(r1[0]):
        r2, r1 = r1, r2
    if abs(r1[0]) > abs(r0[0]):
        r1, r0 = r0, r1
    if r0[0] == 0.0:
        return None
    m1, m2, m3 = f(r1[0] / r0[0]), f(r2[0] / r0[0]), f(r3[0] / r0[0])
    for k in (1, 2, 3):
        s = r0[k]
        r1[k] = f(r1[k] - f(m1 * s))
        r2[k] = f(r2[k] - f(m2 * s))
        r3[k] = f(r3[k] - f(m3 * s))
    for k in (4, 5, 6, 7):
        s = r0[k]
        if s != 0.0:
            r1[k] = f(r1[k] - f(m1 * s))
            r2[k] = f(r2[k] - f(m2 * s))
            r3[k] = f(r3[k] - f(m3 * s))
    if abs(r3[1]) > abs(r2[1]):
        r3, r2 = r2, r3
    if abs(r2[1]) > abs(r1[1]):
        r2, r1 = r1, r2
    if r1[1] == 0.0:
        return None
    m2, m3 = f(r2[1] / r1[1]), f(r3[1] / r1[1])
    for k in (2, 3):
        r2[k] = f(r2[k] - f(m2 * r1[k]))
        r3[k] = f(r3[k] - f(m3 * r1[k]))
    for k in (4, 5, 6, 7):
        s = r1[k]
        if s != 0.0:
            r2[k] = f(r2[k] - f(m2 * s))
            r3[k] = f(r3[k] - f(m3 * s))
    if abs(r3[2]) > abs(r2[2]):
        r3, r2 = r2, r3
    if r2[2] == 0.0:
        return None
    m3 = f(r3[2] / r2[2])
    for k in (3, 4, 5, 6, 7):
        r3[k] = f(r3[k] - f(m3 * r2[k]))
    if r3[3] == 0.0:
        return None
    s = f(1.0 / r3[3])
    for k in (4, 5, 6, 7):
        r3[k] = f(r3[k] * s)
    m2 = r2[3]
    s = f(1.0 / r2[2])
    for k in (4, 5, 6, 7):
        r2[k] = f(s * f(r2[k] - f(r3[k] * m2)))
    m1 = r1[3]
    for k in (4, 5, 6, 7):
        r1[k] = f(r1[k] - f(r3[k] * m1))
    m0 = r0[3]
    for k in (4, 5, 6, 7):
        r0[k] = f(r0[k] - f(r3[k] * m0))
    m1 = r1[2]
    s = f(1.0 / r1[1])
    for k in (4, 5, 6, 7):
        r1[k] = f(s * f(r1[k] - f(r2[k] * m1)))
    m0 = r0[2]
    for k in (4, 5, 6, 7):
        r0[k] = f(r0[k] - f(r2[k] * m0))
    m0 = r0[1]
    s = f(1.0 / r0[0])
    for k in (4, 5, 6, 7):
        r0[k] = f(s * f(r0[k] - f(r1[k] * m0)))
    # MAT(out, r, c) = row r's [4 + c]
    return [r0[4], r1[4], r2[4], r3[4], r0[5], r1[5], r2[5], r3[5],
            r0[6], r1[6], r2[6], r3[6], r0[7], r1[7], r2[7], r3[7]]


def _translation_part(m, out):
    """MAT(out, r, 3) = -(MAT(in,0,3) MAT(out,r,0) + MAT(in,1,3) MAT(out,r,1)
    + MAT(in,2,3) MAT(out,r,2)) for r = 0, 1, 2, in float."""
    t0, t1, t2 = m[12], m[13], m[14]
    p = _S9.unpack(_S9.pack(t0 * out[0], t1 * out[4], t2 * out[8],
                            t0 * out[1], t1 * out[5], t2 * out[9],
                            t0 * out[2], t1 * out[6], t2 * out[10]))
    s = _S3.unpack(_S3.pack(p[0] + p[1], p[3] + p[4], p[6] + p[7]))
    s = _S3.unpack(_S3.pack(s[0] + p[2], s[1] + p[5], s[2] + p[8]))
    out[12], out[13], out[14] = -s[0], -s[1], -s[2]


def _det3(m):
    """invert_matrix_3d_general's determinant of the upper 3x3: six float
    triple products, summed as a positive and a negative part."""
    a00, a10, a20, a01, a11, a21, a02, a12, a22 = (m[0], m[1], m[2], m[4], m[5], m[6],
                                                   m[8], m[9], m[10])
    p = _S6.unpack(_S6.pack(a00 * a11, a10 * a21, a20 * a01, -a20 * a11, -a10 * a01,
                            -a00 * a21))
    p = _S6.unpack(_S6.pack(p[0] * a22, p[1] * a02, p[2] * a12, p[3] * a02, p[4] * a22,
                            p[5] * a12))
    pos = neg = 0.0
    for t in p:  # a sum with a zero is exact: rounded only where it is not
        if t >= 0.0:
            pos = f32(pos + t) if pos and t else pos + t
        else:
            neg = f32(neg + t) if neg else neg + t
    return f32(pos + neg) if pos and neg else pos + neg


def _invert_3d_general(m):
    """invert_matrix_3d_general: the upper 3x3 by its adjugate over the
    determinant (summed as positive and negative parts), then the
    translation; None when |det| < 1e-25."""
    det = _det3(m)
    if abs(det) < _1E_25:
        return None
    det = f32(1.0 / det)
    # MAT(in, r, c) = m[c*4 + r]
    a00, a10, a20, a01, a11, a21, a02, a12, a22 = (m[0], m[1], m[2], m[4], m[5], m[6],
                                                   m[8], m[9], m[10])
    p = _S36.unpack(_S36.pack(
        a11 * a22, a21 * a12, a01 * a22, a21 * a02, a01 * a12, a11 * a02,
        a10 * a22, a20 * a12, a00 * a22, a20 * a02, a00 * a12, a10 * a02,
        a10 * a21, a20 * a11, a00 * a21, a20 * a01, a00 * a11, a10 * a01,
        *([0.0] * 18)))
    d = _S9.unpack(_S9.pack(*(p[2 * k] - p[2 * k + 1] for k in range(9))))
    # out(0,0) = (d0) det, out(0,1) = -(d1) det, ... alternating signs
    sign = (1, -1, 1, -1, 1, -1, 1, -1, 1)
    v = _S9.unpack(_S9.pack(*(sign[k] * d[k] * det for k in range(9))))
    out = list(IDENTITY)
    # v in MAT(out, r, c) order: (0,0) (0,1) (0,2) (1,0) (1,1) (1,2) (2,0) (2,1) (2,2)
    out[0], out[4], out[8], out[1], out[5], out[9], out[2], out[6], out[10] = v
    _translation_part(m, out)
    return out


_1E_25 = f32(1e-25)


def _invert_3d(m, flags):
    """invert_matrix_3d: a rotation (times a uniform scale) is inverted by
    its transpose (over the squared scale), else invert_matrix_3d_general."""
    if flags & _NOT_ANGLE_PRESERVING:
        return _invert_3d_general(m)
    out = list(IDENTITY)
    if flags & FLAG_UNIFORM_SCALE:
        p = _S3.unpack(_S3.pack(m[0] * m[0], m[4] * m[4], m[8] * m[8]))
        scale = f32(f32(p[0] + p[1]) + p[2])
        if scale == 0.0:
            return None
        scale = f32(1.0 / scale)
        (out[0], out[4], out[8], out[1], out[5], out[9], out[2], out[6], out[10]) = \
            _S9.unpack(_S9.pack(scale * m[0], scale * m[1], scale * m[2],
                                scale * m[4], scale * m[5], scale * m[6],
                                scale * m[8], scale * m[9], scale * m[10]))
    elif flags & FLAG_ROTATION:
        out[0], out[4], out[8] = m[0], m[1], m[2]
        out[1], out[5], out[9] = m[4], m[5], m[6]
        out[2], out[6], out[10] = m[8], m[9], m[10]
    else:  # a translation alone
        out[12], out[13], out[14] = -m[12], -m[13], -m[14]
        return out
    if flags & FLAG_TRANSLATION:
        _translation_part(m, out)
    else:
        out[12] = out[13] = out[14] = 0.0
    return out


def _invert_no_rot(m, flags, three_d):
    """invert_matrix_3d_no_rot / invert_matrix_2d_no_rot."""
    if m[0] == 0.0 or m[5] == 0.0 or (three_d and m[10] == 0.0):
        return None
    out = list(IDENTITY)
    out[0], out[5] = f32(1.0 / m[0]), f32(1.0 / m[5])
    if three_d:
        out[10] = f32(1.0 / m[10])
    if flags & FLAG_TRANSLATION:
        out[12], out[13] = -f32(m[12] * out[0]), -f32(m[13] * out[5])
        if three_d:
            out[14] = -f32(m[14] * out[10])
    return out


def invert(m, flags, mtype):
    """The inverse Mesa's matrix_invert computes for a matrix of type
    ``mtype`` with ``flags``; None when that routine finds it singular (Mesa
    then uses the identity and sets MAT_FLAG_SINGULAR)."""
    if mtype == MATRIX_IDENTITY:
        return list(IDENTITY)
    if mtype == MATRIX_3D or mtype == MATRIX_2D:
        return _invert_3d(m, flags)
    if mtype == MATRIX_3D_NO_ROT:
        return _invert_no_rot(m, flags, True)
    if mtype == MATRIX_2D_NO_ROT:
        return _invert_no_rot(m, flags, False)
    return _invert_general(m)  # general and perspective


_COMPUTE = object()


def _singular(m, flags, mtype):
    """Whether the inverse routine for ``mtype`` will find ``m`` singular,
    found cheaply (the inverse itself is formed only when lighting needs
    it).  None where it cannot matter: for a general or perspective matrix
    MAT_FLAG_GENERAL or MAT_FLAG_PERSPECTIVE already fails every test that
    reads MAT_FLAG_SINGULAR, until an analysis from scratch resets both.
    _COMPUTE where only inverting tells (a matrix general by a stale
    MAT_FLAG_SINGULAR alone)."""
    if mtype == MATRIX_IDENTITY:
        return False
    if mtype == MATRIX_3D or mtype == MATRIX_2D:
        if flags & _NOT_ANGLE_PRESERVING:
            if mtype == MATRIX_2D:
                # m[2] = m[6] = m[8] = m[9] = 0, m[10] = 1: of the six terms
                # only a00 a11 and -a10 a01 can be other than zero, so
                # |det| is |a00 a11 - a10 a01| (infinities and NaNs give
                # NaN or infinity either way: not singular).
                p = _S3.unpack(_S3.pack(m[0] * m[5], -m[1] * m[4], 0.0))
                return abs(f32(p[0] + p[1])) < _1E_25
            return abs(_det3(m)) < _1E_25
        if flags & FLAG_UNIFORM_SCALE:
            p = _S3.unpack(_S3.pack(m[0] * m[0], m[4] * m[4], m[8] * m[8]))
            return f32(f32(p[0] + p[1]) + p[2]) == 0.0
        return False
    if mtype == MATRIX_3D_NO_ROT:
        return m[0] == 0.0 or m[5] == 0.0 or m[10] == 0.0
    if mtype == MATRIX_2D_NO_ROT:
        return m[0] == 0.0 or m[5] == 0.0
    return None if flags & (FLAG_GENERAL | FLAG_PERSPECTIVE) else _COMPUTE


def analysed(m, flags=FLAG_GENERAL | DIRTY, mtype=MATRIX_GENERAL, inv=None, inv_flags=None):
    """_math_matrix_analyse of ``m``: (flags, type, inverse, inverse flags).

    The inverse is None while it is still to be formed (by
    :func:`inverse_of`), from ``m``, its type and the flags the routine
    sees (the inverse flags); a bare matrix (the default flags) is analysed
    from its values.
    """
    if flags & DIRTY_TYPE:
        if flags & DIRTY_FLAGS:
            mtype, flags = _analyse_from_scratch(m, flags)
        else:
            mtype = _analyse_from_flags(m, flags)
    if flags & DIRTY_INVERSE or (inv is None and inv_flags is None):
        singular = _singular(m, flags, mtype)
        if singular is _COMPUTE:
            inv = _invert_general(m)
            singular = inv is None
            inv, inv_flags = inv or IDENTITY, None
        else:
            inv, inv_flags = None, flags
        if singular is True:
            flags |= FLAG_SINGULAR
        elif singular is False:
            flags &= ~FLAG_SINGULAR
        flags &= ~DIRTY_INVERSE
    return flags & ~(DIRTY_FLAGS | DIRTY_TYPE), mtype, inv, inv_flags


# MatrixStack.snapshot's shortcut: a rotation, maybe translated, stale in
# type and inverse only (no DIRTY_FLAGS, no other geometry flag).
_STEADY_MASK = DIRTY | FLAGS_GEOMETRY
_STEADY = DIRTY_TYPE | DIRTY_INVERSE | FLAG_ROTATION | FLAG_TRANSLATION
_ANALYSED_MASK = ~(FLAG_SINGULAR | DIRTY)  # (what snapshot's inline analysis clears)
# The flags that take the shortcut (dirty, and steady: flags & DIRTY and
# flags & _STEADY_MASK | FLAG_TRANSLATION == _STEADY, of every value the
# flags can hold) -> their flags analysed, looked up: the three int & of
# the test cost ~190 instructions each (generic calls in Python 3.11), the
# look-up less than one.  (Flags outside it take analysed(), which finds the same.)
_STEADY_ANALYSED = {f: f & _ANALYSED_MASK for f in range(DIRTY_INVERSE << 1)
                    if f & DIRTY and f & _STEADY_MASK | FLAG_TRANSLATION == _STEADY}
_TRANSLATED = FLAG_TRANSLATION | DIRTY_TYPE | DIRTY_INVERSE  # (what glTranslate sets)


def inverse_of(m, mtype, inv, inv_flags):
    """The inverse Mesa holds for an analysed matrix (the identity where it
    found the matrix singular)."""
    if inv is None:
        inv = invert(m, inv_flags, mtype) or IDENTITY
    return inv


class Analysed(list):
    """A copy of a matrix as a draw sees it: its values, with the flags
    (after analysis) and the inverse Mesa holds for it then (``inv``);
    ``packed``: its values as 16 float32 (``_S16.pack(*self)``), where the
    copy was made with them (a glTranslate'd object's, MatrixStack.snapshot's
    shortcut: packed there from the stack's plain list, which costs half
    what packing the copy, a list subclass, costs at the draw), else None."""

    __slots__ = ("flags", "type", "_inv", "_inv_flags", "packed")

    @property
    def inv(self):
        if self._inv is None:
            self._inv = inverse_of(self, self.type, None, self._inv_flags)
        return self._inv


def snapshot(m):
    """An :class:`Analysed` copy of a bare matrix (no history: from its values)."""
    if isinstance(m, Analysed):
        return m
    out = Analysed(m)
    out.flags, out.type, out._inv, out._inv_flags = analysed(out)
    out.packed = None
    return out


def normal_scale(flags, inv):
    """Mesa's _ModelViewInvScaleEyespace (GL_RESCALE_NORMAL's factor): 1 for
    a length-preserving modelview, else 1 / sqrtf of the inverse's third row
    squared (1 where that is under 1e-12)."""
    if not flags & _NOT_LENGTH_PRESERVING:
        return 1.0
    p = _S3.unpack(_S3.pack(inv[2] * inv[2], inv[6] * inv[6], inv[10] * inv[10]))
    f = f32(f32(p[0] + p[1]) + p[2])
    if f < _1E_12:
        f = 1.0
    return f32(1.0 / f32(math.sqrt(f)))


_1E_12 = f32(1e-12)


def _cofactor_inverse(a):
    inv = [0.0] * 16
    inv[0] = (a[5] * a[10] * a[15] - a[5] * a[11] * a[14] - a[9] * a[6] * a[15]
              + a[9] * a[7] * a[14] + a[13] * a[6] * a[11] - a[13] * a[7] * a[10])
    inv[4] = (-a[4] * a[10] * a[15] + a[4] * a[11] * a[14] + a[8] * a[6] * a[15]
              - a[8] * a[7] * a[14] - a[12] * a[6] * a[11] + a[12] * a[7] * a[10])
    inv[8] = (a[4] * a[9] * a[15] - a[4] * a[11] * a[13] - a[8] * a[5] * a[15]
              + a[8] * a[7] * a[13] + a[12] * a[5] * a[11] - a[12] * a[7] * a[9])
    inv[12] = (-a[4] * a[9] * a[14] + a[4] * a[10] * a[13] + a[8] * a[5] * a[14]
               - a[8] * a[6] * a[13] - a[12] * a[5] * a[10] + a[12] * a[6] * a[9])
    inv[1] = (-a[1] * a[10] * a[15] + a[1] * a[11] * a[14] + a[9] * a[2] * a[15]
              - a[9] * a[3] * a[14] - a[13] * a[2] * a[11] + a[13] * a[3] * a[10])
    inv[5] = (a[0] * a[10] * a[15] - a[0] * a[11] * a[14] - a[8] * a[2] * a[15]
              + a[8] * a[3] * a[14] + a[12] * a[2] * a[11] - a[12] * a[3] * a[10])
    inv[9] = (-a[0] * a[9] * a[15] + a[0] * a[11] * a[13] + a[8] * a[1] * a[15]
              - a[8] * a[3] * a[13] - a[12] * a[1] * a[11] + a[12] * a[3] * a[9])
    inv[13] = (a[0] * a[9] * a[14] - a[0] * a[10] * a[13] - a[8] * a[1] * a[14]
               + a[8] * a[2] * a[13] + a[12] * a[1] * a[10] - a[12] * a[2] * a[9])
    inv[2] = (a[1] * a[6] * a[15] - a[1] * a[7] * a[14] - a[5] * a[2] * a[15]
              + a[5] * a[3] * a[14] + a[13] * a[2] * a[7] - a[13] * a[3] * a[6])
    inv[6] = (-a[0] * a[6] * a[15] + a[0] * a[7] * a[14] + a[4] * a[2] * a[15]
              - a[4] * a[3] * a[14] - a[12] * a[2] * a[7] + a[12] * a[3] * a[6])
    inv[10] = (a[0] * a[5] * a[15] - a[0] * a[7] * a[13] - a[4] * a[1] * a[15]
               + a[4] * a[3] * a[13] + a[12] * a[1] * a[7] - a[12] * a[3] * a[5])
    inv[14] = (-a[0] * a[5] * a[14] + a[0] * a[6] * a[13] + a[4] * a[1] * a[14]
               - a[4] * a[2] * a[13] - a[12] * a[1] * a[6] + a[12] * a[2] * a[5])
    inv[3] = (-a[1] * a[6] * a[11] + a[1] * a[7] * a[10] + a[5] * a[2] * a[11]
              - a[5] * a[3] * a[10] - a[9] * a[2] * a[7] + a[9] * a[3] * a[6])
    inv[7] = (a[0] * a[6] * a[11] - a[0] * a[7] * a[10] - a[4] * a[2] * a[11]
              + a[4] * a[3] * a[10] + a[8] * a[2] * a[7] - a[8] * a[3] * a[6])
    inv[11] = (-a[0] * a[5] * a[11] + a[0] * a[7] * a[9] + a[4] * a[1] * a[11]
               - a[4] * a[3] * a[9] - a[8] * a[1] * a[7] + a[8] * a[3] * a[5])
    inv[15] = (a[0] * a[5] * a[10] - a[0] * a[6] * a[9] - a[4] * a[1] * a[10]
               + a[4] * a[2] * a[9] + a[8] * a[1] * a[6] - a[8] * a[2] * a[5])
    return inv, a[0] * inv[0] + a[1] * inv[4] + a[2] * inv[8] + a[3] * inv[12]


def transpose(m):
    """A flat 4x4 matrix transposed (glLoadTransposeMatrix, gl_*Transpose)."""
    return [m[c * 4 + r] for r in range(4) for c in range(4)]


def inverse(m):
    """General 4x4 inverse by cofactors in double (libGLU's
    __gluInvertMatrixd, for gluUnProject); None when singular."""
    inv, det = _cofactor_inverse(m)
    if det == 0.0:
        return None
    d = 1.0 / det
    return [v * d for v in inv]


# -- the stacks -------------------------------------------------------------------
class MatrixStack:
    """One matrix stack (GL 2.1 section 2.11.2) and the calls that change it,
    as Mesa's matrix.c and m_matrix.c make them.

    ``top`` is the current matrix (float32 values in a list), ``flags`` /
    ``type`` / ``inv`` Mesa's GLmatrix fields for it (``inv`` stale while
    ``flags`` has DIRTY_INVERSE), ``saved`` the pushed entries below it.
    ``serial`` increases on every change so the renderer can tell, with one
    comparison, whether a matrix changed.  The methods are GL calls: the
    state exposes the current stack's methods as its own (see
    State.matrix_mode), and ``error`` reports GL errors for them.
    """

    __slots__ = ("top", "flags", "type", "inv", "inv_flags", "saved", "max_depth", "serial",
                 "error", "_snap", "_snap_serial")

    def __init__(self, max_depth, error):
        self.top = list(IDENTITY)
        self.flags = 0
        self.type = MATRIX_IDENTITY
        self.inv = IDENTITY
        self.inv_flags = None
        self._snap = self._snap_serial = None  # (the last snapshot: its serial; its flags its own)
        self.saved = []
        self.max_depth = max_depth
        self.serial = 0
        self.error = error

    @property
    def depth(self):
        return len(self.saved) + 1

    # -- what draws see ------------------------------------------------------------
    def analyse(self):
        """_math_matrix_analyse: bring the type and inverse up to date (a draw,
        glPushMatrix and glRasterPos do)."""
        if self.flags & DIRTY:
            self.flags, self.type, self.inv, self.inv_flags = analysed(
                self.top, self.flags, self.type, self.inv, self.inv_flags)

    def inverse(self):
        """Mesa's inverse of the (analysed) matrix."""
        if self.inv is None:
            self.inv = inverse_of(self.top, self.type, None, self.inv_flags)
        return self.inv

    def snapshot(self, analyse=True):
        """The matrix as the draw being issued now sees it, copied: analysed
        (as Mesa's state validation analyses the modelview), or not (the
        projection: Mesa 22 analyses it only for user clip planes)."""
        flags = self.flags
        steady = _STEADY_ANALYSED.get(flags)
        if steady is not None and analyse:
            # A rotation (and translation) whose type and inverse are
            # stale, glTranslate after an analysis the usual way: what
            # analysed() finds, without its calls (_analyse_from_flags:
            # 2D or 3D by the entries below; _singular: never singular).
            m = self.top
            # (a new copy: the flags changed, so no copy made holds them)
            out = self._snap = Analysed(m)
            out.type = self.type = MATRIX_2D if (
                m[8] == 0.0 and m[9] == 0.0 and m[2] == 0.0 and m[6] == 0.0
                and m[10] == 1.0 and m[14] == 0.0) else MATRIX_3D
            out._inv = self.inv = None
            out._inv_flags = self.inv_flags = flags
            out.flags = self.flags = steady
            out.packed = _S16_pack(*m)  # (objects placed by glTranslate: their slots)
            self._snap_serial = self.serial
            return out
        if analyse and flags & DIRTY:
            self.flags, self.type, self.inv, self.inv_flags = analysed(
                self.top, flags, self.type, self.inv, self.inv_flags)
        out = self._snap
        if out is not None and self._snap_serial == self.serial and out.flags == self.flags:
            return out  # unchanged since the last draw (readers do not change it)
        out = self._snap = Analysed(self.top)
        self._snap_serial = self.serial
        out.flags = self.flags
        out.type = self.type
        out._inv = self.inv
        out._inv_flags = self.inv_flags
        out.packed = None
        return out

    # -- the calls ---------------------------------------------------------------
    def load_identity(self):
        """_math_matrix_set_identity: the geometry flags stay as they were."""
        self.top = list(IDENTITY)
        self.inv = IDENTITY
        self.inv_flags = None
        self.type = MATRIX_IDENTITY
        self.flags &= ~DIRTY
        self.serial += 1

    def load(self, m):
        packed = _S16.pack(*m)
        if packed == _S16.pack(*self.top):
            return  # Mesa's memcmp: nothing changes, not even the flags
        self.top = list(_S16.unpack(packed))
        self.flags = FLAG_GENERAL | DIRTY
        self.serial += 1

    def multiply(self, m):
        packed = _S16.pack(*m)
        if packed == _IDENTITY_BITS:
            return  # matrix_mult skips the identity (_mesa_matrix_is_identity: bit for bit)
        m = list(_S16.unpack(packed))
        self.flags |= FLAG_GENERAL | DIRTY
        self.top = matmul4(self.top, m)
        self.serial += 1

    def translate(self, x, y, z):
        """top @ T(x, y, z): only the last column changes."""
        try:
            x, y, z = _S3_unpack(_S3_pack(x, y, z))
        except struct.error:
            raise _not_numbers(x, y, z) from None
        self.translate_f32(x, y, z)

    def translate_f32(self, x, y, z):
        """translate() of floats that are GLfloat values already (glTranslatef's,
        converted by its checked wrapper), the entries in locals: a
        glTranslate per object is frequent."""
        m = self.top
        m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15 = m
        if z == 0.0:
            # Adding a product with a zero argument (+-0, or NaN) is exact:
            # left to double arithmetic, one rounding stage fewer each.
            if y == 0.0:
                s0, s1, s2, s3 = _S4_unpack(_S4_pack(m0 * x, m1 * x, m2 * x, m3 * x))
                s0, s1, s2, s3 = s0 + m4 * y, s1 + m5 * y, s2 + m6 * y, s3 + m7 * y
            else:
                p0, p1, p2, p3, p4, p5, p6, p7 = _S8_unpack(_S8_pack(
                    m0 * x, m1 * x, m2 * x, m3 * x, m4 * y, m5 * y, m6 * y, m7 * y))
                s0, s1, s2, s3 = _S4_unpack(_S4_pack(p0 + p4, p1 + p5, p2 + p6, p3 + p7))
            m[12:16] = _S4_unpack(_S4_pack((s0 + m8 * z) + m12, (s1 + m9 * z) + m13,
                                           (s2 + m10 * z) + m14, (s3 + m11 * z) + m15))
        else:
            p0, p1, p2, p3, p4, p5, p6, p7, p8, p9, p10, p11 = _S12.unpack(_S12.pack(
                m0 * x, m1 * x, m2 * x, m3 * x, m4 * y, m5 * y, m6 * y, m7 * y,
                m8 * z, m9 * z, m10 * z, m11 * z))
            s0, s1, s2, s3 = _S4_unpack(_S4_pack(p0 + p4, p1 + p5, p2 + p6, p3 + p7))
            s0, s1, s2, s3 = _S4_unpack(_S4_pack(s0 + p8, s1 + p9, s2 + p10, s3 + p11))
            m[12:16] = _S4_unpack(_S4_pack(s0 + m12, s1 + m13, s2 + m14, s3 + m15))
        self.flags |= _TRANSLATED  # (one constant: an int | is a generic call in Python 3.11)
        self.serial += 1

    def scale(self, x, y, z):
        m = self.top
        try:
            x, y, z = _S3.unpack(_S3.pack(x, y, z))
        except struct.error:
            raise _not_numbers(x, y, z) from None
        m[:12] = _S12.unpack(_S12.pack(m[0] * x, m[1] * x, m[2] * x, m[3] * x,
                                       m[4] * y, m[5] * y, m[6] * y, m[7] * y,
                                       m[8] * z, m[9] * z, m[10] * z, m[11] * z))
        # fabsf(x - y) < 1e-8F: a double difference of floats rounds to the
        # float one, which only matters within a rounding of the bound.
        dy, dz = abs(x - y), abs(x - z)
        if dy < 2e-8 and dz < 2e-8 and f32(dy) < _1E_8 and f32(dz) < _1E_8:
            self.flags |= FLAG_UNIFORM_SCALE | DIRTY_TYPE | DIRTY_INVERSE
        else:
            self.flags |= FLAG_GENERAL_SCALE | DIRTY_TYPE | DIRTY_INVERSE
        self.serial += 1

    def rotate(self, angle, x, y, z):
        """top @ R: ``angle`` degrees about (x, y, z) (see :func:`rotation`).

        Nothing changes for a zero angle or a zero axis, as in Mesa; R is
        cached, since programs rotate by the same angles.
        """
        key = (angle, x, y, z)
        r = _rotations.get(key)
        if r is None:
            try:
                angle, x, y, z = _S4.unpack(_S4.pack(angle, x, y, z))
            except struct.error:
                raise _not_numbers(angle, x, y, z) from None
            r = None if angle == 0.0 else rotation(angle, x, y, z)
            # (matmul34, matmul4) for its shape, and the matrix; () for none
            r = _ROTATE[r[0]] + (r[1],) if r is not None else ()
            if len(_rotations) > 512:
                _rotations.clear()
            _rotations[key] = r
        if not r:
            return
        flags = self.flags = self.flags | FLAG_ROTATION | DIRTY_TYPE | DIRTY_INVERSE
        self.top = r[0](self.top, r[2]) if not flags & _NOT_3D else r[1](self.top, r[2])
        self.serial += 1

    def frustum(self, l, r, b, t, n, f):
        l, r, b, t, n, f = _r(_S6, (l, r, b, t, n, f))
        if n <= 0.0 or f <= 0.0 or n == f or l == r or t == b:
            return self.error(GL_INVALID_VALUE)
        flags = self.flags = self.flags | FLAG_PERSPECTIVE | DIRTY_TYPE | DIRTY_INVERSE
        self.top = _mul(flags, self.top, frustum(l, r, b, t, n, f))
        self.serial += 1

    def ortho(self, l, r, b, t, n, f):
        l, r, b, t, n, f = _r(_S6, (l, r, b, t, n, f))
        if l == r or b == t or n == f:
            return self.error(GL_INVALID_VALUE)
        flags = self.flags = (self.flags | FLAG_GENERAL_SCALE | FLAG_TRANSLATION | DIRTY_TYPE
                              | DIRTY_INVERSE)
        self.top = _mul(flags, self.top, ortho(l, r, b, t, n, f))
        self.serial += 1

    def push(self):
        if len(self.saved) + 1 >= self.max_depth:
            return self.error(GL_STACK_OVERFLOW)
        # _math_matrix_push_copy.  (flags & DIRTY, as a comparison: the
        # dirty bits are the ones above the geometry flags, and an int & is
        # a generic call in Python 3.11; analyse() tests the bits itself.)
        if self.flags > FLAGS_GEOMETRY:
            self.analyse()
        self.saved.append((list(self.top), self.flags, self.type, self.inv, self.inv_flags))

    def pop(self):
        if not self.saved:
            return self.error(GL_STACK_UNDERFLOW)
        self.top, self.flags, self.type, self.inv, self.inv_flags = self.saved.pop()
        self.serial += 1


_1E_8 = f32(1e-8)
_IDENTITY_BITS = _S16.pack(*IDENTITY)
