"""4x4 matrices and the GL matrix stacks, in plain Python.

Matrices are flat lists of 16 floats in GL's column-major order (element
(row r, column c) at index ``c*4 + r``), which is what glLoadMatrix takes and
glGet returns.  Matrix calls are frequent and tiny, so this stays in pure
Python: a numpy call per glTranslatef costs more than the arithmetic.
Builders follow the GL 2.1 specification, section 2.11.2.
"""
import math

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


def transform_point(m, x, y, z, w):
    """m @ (x, y, z, w)."""
    return (m[0] * x + m[4] * y + m[8] * z + m[12] * w,
            m[1] * x + m[5] * y + m[9] * z + m[13] * w,
            m[2] * x + m[6] * y + m[10] * z + m[14] * w,
            m[3] * x + m[7] * y + m[11] * z + m[15] * w)


def rotation(angle, x, y, z):
    """glRotate: ``angle`` degrees about (x, y, z), normalized (GL 2.1 eq. 2.7).

    A zero axis leaves the matrix unchanged, as Mesa's _math_matrix_rotate does.
    """
    mag = math.sqrt(x * x + y * y + z * z)
    if mag <= 1.0e-4:
        return None
    x, y, z = x / mag, y / mag, z / mag
    rad = math.radians(angle)
    s, c = math.sin(rad), math.cos(rad)
    t = 1.0 - c
    return (x * x * t + c, y * x * t + z * s, x * z * t - y * s, 0.0,
            x * y * t - z * s, y * y * t + c, y * z * t + x * s, 0.0,
            x * z * t + y * s, y * z * t - x * s, z * z * t + c, 0.0,
            0.0, 0.0, 0.0, 1.0)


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


def inverse(m):
    """General 4x4 inverse by cofactors; None when singular."""
    a = m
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
    det = a[0] * inv[0] + a[1] * inv[4] + a[2] * inv[8] + a[3] * inv[12]
    if det == 0.0:
        return None
    d = 1.0 / det
    return [v * d for v in inv]


class MatrixStack:
    """One matrix stack (GL 2.1 section 2.11.2).

    ``top`` is the current matrix, ``saved`` the pushed ones below it.
    ``serial`` increases on every change so the renderer can tell, with one
    comparison, whether a uniform needs uploading again.
    """

    __slots__ = ("top", "saved", "max_depth", "serial")

    def __init__(self, max_depth):
        self.top = list(IDENTITY)
        self.saved = []
        self.max_depth = max_depth
        self.serial = 0

    @property
    def depth(self):
        return len(self.saved) + 1

    def load(self, m):
        self.top = list(m)
        self.serial += 1

    def multiply(self, m):
        self.top = multiply(self.top, m)
        self.serial += 1

    def translate(self, x, y, z):
        m = self.top
        for r in range(4):
            m[12 + r] = m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r]
        self.serial += 1

    def scale(self, x, y, z):
        m = self.top
        for r in range(4):
            m[r] *= x
            m[4 + r] *= y
            m[8 + r] *= z
        self.serial += 1

    def push(self):
        """False on overflow (the caller reports GL_STACK_OVERFLOW)."""
        if len(self.saved) + 1 >= self.max_depth:
            return False
        self.saved.append(list(self.top))
        return True

    def pop(self):
        """False on underflow (the caller reports GL_STACK_UNDERFLOW)."""
        if not self.saved:
            return False
        self.top = self.saved.pop()
        self.serial += 1
        return True

    def snapshot(self):
        return (list(self.top), [list(m) for m in self.saved])

    def restore(self, snap):
        top, saved = snap
        self.top = list(top)
        self.saved = [list(m) for m in saved]
        self.serial += 1
