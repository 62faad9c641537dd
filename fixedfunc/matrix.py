"""4x4 matrices and the GL matrix stacks, in plain Python.

Matrices are flat lists of 16 floats in GL's column-major order (element
(row r, column c) at index ``c*4 + r``), which is what glLoadMatrix takes and
glGet returns.  Matrix calls are frequent and tiny, so this stays in pure
Python with the common products written out: a numpy call per glTranslatef
costs more than the arithmetic.  Formulas: GL 2.1 specification, 2.11.2.
"""
import math
import struct
from array import array

from .errors import GL_INVALID_VALUE, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW

IDENTITY = (1.0, 0.0, 0.0, 0.0,
            0.0, 1.0, 0.0, 0.0,
            0.0, 0.0, 1.0, 0.0,
            0.0, 0.0, 0.0, 1.0)


def multiply(a, b):
    """a @ b for column-major flat 4x4 matrices."""
    a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15 = a
    out = []
    for c in (0, 4, 8, 12):
        b0, b1, b2, b3 = b[c], b[c + 1], b[c + 2], b[c + 3]
        out += (a0 * b0 + a4 * b1 + a8 * b2 + a12 * b3,
                a1 * b0 + a5 * b1 + a9 * b2 + a13 * b3,
                a2 * b0 + a6 * b1 + a10 * b2 + a14 * b3,
                a3 * b0 + a7 * b1 + a11 * b2 + a15 * b3)
    return out


_F32 = struct.Struct("f")


def f32(x):
    """x rounded to float32, the precision GL (and libGLU) store values in."""
    return _F32.unpack(_F32.pack(x))[0]


def _round_all(values):
    """float32 rounding of many doubles at once (array('f') converts in C)."""
    return array("f", values).tolist()


def multiply_f32(a, b):
    """a @ b exactly as Mesa's matmul4 (m_matrix.c) forms it in GLfloat:
    P(i,j) = ((A(i,0) B(0,j) + A(i,1) B(1,j)) + A(i,2) B(2,j)) + A(i,3) B(3,j),
    every product and sum rounded to float32.  ``a`` and ``b`` hold float32
    values.  Products of two float32 values are exact in double and a double
    sum of two float32 values rounds to float32 correctly, so each step is
    one double operation and one rounding.
    """
    # terms[k][c*4 + r] = A(r, k) * B(k, c)
    terms = [_round_all([a[k * 4 + r] * b[c * 4 + k] for c in range(4) for r in range(4)])
             for k in range(4)]
    acc = terms[0]
    for k in (1, 2, 3):
        acc = _round_all([x + y for x, y in zip(acc, terms[k])])
    return acc


def translate_f32(m, x, y, z):
    """m @ T(x, y, z) as Mesa's _math_matrix_translate does it in GLfloat:
    m[12+i] = ((m[i] x + m[4+i] y) + m[8+i] z) + m[12+i], rounded at each step."""
    x, y, z = _round_all((x, y, z))
    px = _round_all([m[i] * x for i in range(4)])
    py = _round_all([m[4 + i] * y for i in range(4)])
    pz = _round_all([m[8 + i] * z for i in range(4)])
    col = _round_all([px[i] + py[i] for i in range(4)])
    col = _round_all([col[i] + pz[i] for i in range(4)])
    col = _round_all([col[i] + m[12 + i] for i in range(4)])
    return list(m[:12]) + col


def transform_point(m, x, y, z, w):
    """m @ (x, y, z, w)."""
    return (m[0] * x + m[4] * y + m[8] * z + m[12] * w,
            m[1] * x + m[5] * y + m[9] * z + m[13] * w,
            m[2] * x + m[6] * y + m[10] * z + m[14] * w,
            m[3] * x + m[7] * y + m[11] * z + m[15] * w)


def transform_direction(m, x, y, z):
    """The upper 3x3 of m @ (x, y, z)."""
    return (m[0] * x + m[4] * y + m[8] * z,
            m[1] * x + m[5] * y + m[9] * z,
            m[2] * x + m[6] * y + m[10] * z)


_NO_ROTATION = ()
_rotations = {}  # recent glRotate arguments -> rotation3(); programs repeat them


def rotation3(angle, x, y, z):
    """The upper 3x3 of glRotate's matrix, column-major (GL 2.1 eq. 2.7)."""
    mag = math.sqrt(x * x + y * y + z * z)
    if mag <= 1.0e-4:
        return _NO_ROTATION
    x, y, z = x / mag, y / mag, z / mag
    rad = angle * (math.pi / 180.0)
    s, c = math.sin(rad), math.cos(rad)
    t = 1.0 - c
    return (x * x * t + c, y * x * t + z * s, x * z * t - y * s,
            x * y * t - z * s, y * y * t + c, y * z * t + x * s,
            x * z * t + y * s, y * z * t - x * s, z * z * t + c)


def frustum(l, r, b, t, n, f):
    """glFrustum (GL 2.1 eq. 2.8)."""
    return (2.0 * n / (r - l), 0.0, 0.0, 0.0,
            0.0, 2.0 * n / (t - b), 0.0, 0.0,
            (r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1.0,
            0.0, 0.0, -2.0 * f * n / (f - n), 0.0)


def ortho(l, r, b, t, n, f):
    """glOrtho (GL 2.1 eq. 2.9)."""
    return (2.0 / (r - l), 0.0, 0.0, 0.0,
            0.0, 2.0 / (t - b), 0.0, 0.0,
            0.0, 0.0, -2.0 / (f - n), 0.0,
            -(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), 1.0)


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


def inverse(m):
    """General 4x4 inverse by cofactors; None when singular."""
    inv, det = _cofactor_inverse(m)
    if det == 0.0:
        return None
    d = 1.0 / det
    return [v * d for v in inv]


class MatrixStack:
    """One matrix stack (GL 2.1 section 2.11.2) and the calls that change it.

    ``top`` is the current matrix, ``saved`` the pushed ones below it.
    ``serial`` increases on every change so the renderer can tell, with one
    comparison, whether a matrix changed.  The methods are GL calls: the
    state exposes the current stack's methods as its own (see
    State.matrix_mode), and ``error`` reports GL errors for them.
    """

    __slots__ = ("top", "saved", "max_depth", "serial", "error")

    def __init__(self, max_depth, error):
        self.top = list(IDENTITY)
        self.saved = []
        self.max_depth = max_depth
        self.serial = 0
        self.error = error

    @property
    def depth(self):
        return len(self.saved) + 1

    def load_identity(self):
        self.top = list(IDENTITY)
        self.serial += 1

    def load(self, m):
        self.top = list(m)
        self.serial += 1

    def multiply(self, m):
        self.top = multiply(self.top, m)
        self.serial += 1

    def translate(self, x, y, z):
        """top @ T(x, y, z): only the last column changes."""
        m = self.top
        m[12] = m[0] * x + m[4] * y + m[8] * z + m[12]
        m[13] = m[1] * x + m[5] * y + m[9] * z + m[13]
        m[14] = m[2] * x + m[6] * y + m[10] * z + m[14]
        m[15] = m[3] * x + m[7] * y + m[11] * z + m[15]
        self.serial += 1

    def scale(self, x, y, z):
        m = self.top
        m[0] *= x; m[1] *= x; m[2] *= x; m[3] *= x  # noqa: E702
        m[4] *= y; m[5] *= y; m[6] *= y; m[7] *= y  # noqa: E702
        m[8] *= z; m[9] *= z; m[10] *= z; m[11] *= z  # noqa: E702
        self.serial += 1

    def rotate(self, angle, x, y, z):
        """top @ R: ``angle`` degrees about (x, y, z), normalized (eq. 2.7).

        A zero axis leaves the matrix unchanged, as Mesa's _math_matrix_rotate
        does.  R only has an upper 3x3, so the product is 36 multiplies; the
        3x3 itself is cached, since programs rotate by the same angles.
        """
        key = (angle, x, y, z)
        r = _rotations.get(key)
        if r is None:
            r = _rotations[key] = rotation3(angle, x, y, z)
            if len(_rotations) > 512:
                _rotations.clear()
        if r is _NO_ROTATION:
            return
        r0, r1, r2, r4, r5, r6, r8, r9, r10 = r
        m = self.top
        a, b, d = m[0], m[4], m[8]
        m[0], m[4], m[8] = a * r0 + b * r1 + d * r2, a * r4 + b * r5 + d * r6, a * r8 + b * r9 + d * r10
        a, b, d = m[1], m[5], m[9]
        m[1], m[5], m[9] = a * r0 + b * r1 + d * r2, a * r4 + b * r5 + d * r6, a * r8 + b * r9 + d * r10
        a, b, d = m[2], m[6], m[10]
        m[2], m[6], m[10] = a * r0 + b * r1 + d * r2, a * r4 + b * r5 + d * r6, a * r8 + b * r9 + d * r10
        a, b, d = m[3], m[7], m[11]
        m[3], m[7], m[11] = a * r0 + b * r1 + d * r2, a * r4 + b * r5 + d * r6, a * r8 + b * r9 + d * r10
        self.serial += 1

    def frustum(self, l, r, b, t, n, f):
        if n <= 0.0 or f <= 0.0 or n == f or l == r or t == b:
            return self.error(GL_INVALID_VALUE)
        self.multiply(frustum(l, r, b, t, n, f))

    def ortho(self, l, r, b, t, n, f):
        if l == r or b == t or n == f:
            return self.error(GL_INVALID_VALUE)
        self.multiply(ortho(l, r, b, t, n, f))

    def push(self):
        if len(self.saved) + 1 >= self.max_depth:
            return self.error(GL_STACK_OVERFLOW)
        self.saved.append(list(self.top))

    def pop(self):
        if not self.saved:
            return self.error(GL_STACK_UNDERFLOW)
        self.top = self.saved.pop()
        self.serial += 1
