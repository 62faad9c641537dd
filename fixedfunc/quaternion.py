"""Unit quaternions for rotations, as the visual-appearance lecture gives them.

A :class:`Quaternion` holds ``(x, y, z, w)``: the vector part ``(x, y, z)``
and the scalar part ``w``, in the lecture's order ("the unit quaternion
q = (qx, qy, qz, qw)").  The formulas, all from the lecture's quaternion
recap (shared/seed/visual-appearance-lecture.txt):

- a rotation of 2*phi about the unit vector v is ``r = (sin(phi) v, cos(phi))``
  and rotates a point p as ``r p r*`` (:meth:`Quaternion.from_axis_angle`,
  :meth:`Quaternion.rotate`);
- rotations concatenate by multiplying: ``q r p r* q* = c p c*`` with
  ``c = q r`` -- so ``q * r`` rotates by r first, then by q, just as
  ``glRotatef(q); glRotatef(r)`` does to a vertex;
- for a unit quaternion ``q^-1 = q*`` (:meth:`conjugate`, :meth:`inverse`);
- round-off makes repeated products drift from unit length, fixed by
  ``q' = q / ||q||`` (:meth:`normalized`), "a lot cheaper than orthogonalizing
  a matrix";
- the rotation matrix of a unit quaternion (:meth:`to_matrix`)::

      | 1-2(yy+zz)   2(xy-zw)     2(xz+yw)  |
      | 2(xy+zw)     1-2(xx+zz)   2(yz-xw)  |
      | 2(xz-yw)     2(yz+xw)     1-2(xx+yy)|

  and back (:meth:`from_matrix`, "slightly more complicated": Shepperd's
  method);
- the rotation taking the unit vector s to the unit vector t, ``e = s . t``
  (:meth:`from_vectors`)::

      q = ( (s x t) / sqrt(2(1+e)),  sqrt(2(1+e)) / 2 )

- spherical linear interpolation (:func:`slerp`).

Matrices are numpy float64 4x4 arrays in the layout ``glMultMatrixf`` takes
and ``glGetFloatv(GL_MODELVIEW_MATRIX)`` returns through PyOpenGL: GL's
column-major order, so numpy row i holds column i of the mathematical
matrix (``m[3][:3]`` is the translation).  They work with PyOpenGL and with
:mod:`fixedfunc.gl` alike.

:class:`Arcball` turns mouse drags (window coordinates, y down, as GLUT and
glfw report them) into quaternions with Shoemake's mapping onto a sphere.

Bad input -- a zero axis or vector, a zero quaternion where a rotation is
needed, NaN or infinity anywhere -- raises ValueError naming what was wrong;
nothing here returns NaNs.  Only numpy and math are used.
"""
import math

import numpy as np

__all__ = ["Quaternion", "slerp", "Arcball"]

# slerp switches to a normalized lerp when the angle theta between the two
# (4D, unit) quaternions is below this: sin(t theta) / sin(theta) is then t
# to within theta^2 / 6 ~ 2e-13, which is all the lerp gets wrong, while the
# sines of tiny angles lose digits.  (The often-quoted dot > 0.9995, theta
# ~ 1.8 degrees, makes the lerp's angle off by 5e-5 degrees.)
_SLERP_LERP_THETA = 1e-6

# from_vectors: |s + t| = sqrt(2(1+e)) below this means s and t are
# antiparallel to within 1e-8 rad.  The lecture's formula divides by it, and
# s x t (length ~|s + t|, rounding error ~1e-16) fixes its axis only to
# ~1e-16 / |s + t| rad: below 1e-8 that is worse than taking any axis
# perpendicular to s (off by |s + t| rad), so that is done instead.
_ANTIPARALLEL = 1e-8

# from_matrix accepts a matrix whose columns are orthonormal to this: float32
# matrices read back from GL after a few hundred products are well within it.
_ORTHO_TOL = 1e-3


def _finite(value, what):
    try:
        f = float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{what} must be a number, not {type(value).__name__}") from None
    if not math.isfinite(f):
        raise ValueError(f"{what} is not finite: {f!r}")
    return f


def _vec3(v, what):
    """v as three finite floats; ValueError for another length, NaN or inf."""
    try:
        n = len(v)
    except TypeError:
        raise TypeError(f"{what} must be a 3-vector, not {type(v).__name__}") from None
    if n != 3:
        raise ValueError(f"{what} must have 3 components, got {n}")
    a, b, c = v
    return _finite(a, what), _finite(b, what), _finite(c, what)


def _unit3(v, what):
    x, y, z = _vec3(v, what)
    n = math.hypot(x, y, z)
    if n == 0.0:
        raise ValueError(f"{what} is the zero vector: it has no direction")
    return x / n, y / n, z / n


_new = object.__new__


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


class Quaternion:
    """An immutable quaternion ``(x, y, z, w)``; unit ones are rotations.

    ``Quaternion()`` is the identity.  ``tuple(q)`` is ``(x, y, z, w)``,
    ``q == r`` compares the components exactly (note that ``q`` and ``-q``
    are different quaternions for the same rotation: see
    :meth:`angle_to`), and ``repr(q)`` evaluates back to ``q``.

    ``q * r`` is the Hamilton product: the rotation r, then q (the lecture's
    ``c = q r``).  ``q * 2.0`` and ``-q`` scale.
    """

    __slots__ = ("_x", "_y", "_z", "_w")
    __array_ufunc__ = None  # numpy scalars defer to __rmul__ instead of broadcasting

    def __init__(self, x=0.0, y=0.0, z=0.0, w=1.0):
        self._x = _finite(x, "x")
        self._y = _finite(y, "y")
        self._z = _finite(z, "z")
        self._w = _finite(w, "w")

    @classmethod
    def _make(cls, x, y, z, w):
        # Internal: components already floats (results of finite arithmetic).
        q = _new(cls)
        q._x = x
        q._y = y
        q._z = z
        q._w = w
        return q

    # Read-only: immutable the way fractions.Fraction is (no setters; the
    # slots are private), which keeps construction cheap for long chains.
    x = property(lambda self: self._x, doc="The vector part's x.")
    y = property(lambda self: self._y, doc="The vector part's y.")
    z = property(lambda self: self._z, doc="The vector part's z.")
    w = property(lambda self: self._w, doc="The scalar part.")

    @property
    def vector(self):
        """The vector part ``(x, y, z)``."""
        return (self._x, self._y, self._z)

    # -- construction -----------------------------------------------------
    @classmethod
    def identity(cls):
        """``(0, 0, 0, 1)``: no rotation."""
        return cls._make(0.0, 0.0, 0.0, 1.0)

    @classmethod
    def from_axis_angle(cls, axis, degrees):
        """The rotation by ``degrees`` about ``axis``, as glRotatef(degrees, *axis).

        The lecture's ``r = (sin(phi) v, cos(phi))`` rotates by 2*phi about
        the unit vector v, so phi is half the angle; the axis is normalized
        here (glRotatef normalizes it too).  A zero axis is a ValueError
        (glRotatef would silently do nothing).
        """
        ax, ay, az = _unit3(axis, "axis")
        half = math.radians(_finite(degrees, "degrees")) * 0.5
        s = math.sin(half)
        return cls._make(ax * s, ay * s, az * s, math.cos(half))

    @classmethod
    def from_vectors(cls, s, t):
        """The shortest rotation taking the direction of ``s`` to that of ``t``.

        The lecture's formula, with e = s . t for the unit vectors::

            q = ( (s x t) / sqrt(2(1+e)),  sqrt(2(1+e)) / 2 )

        ``s`` and ``t`` need not be unit (they are normalized first) but
        must not be zero.  Parallel vectors give the identity.  Antiparallel
        ones (1 + e -> 0, where the formula divides by zero and s x t has no
        direction; here: within 1e-8 rad of antiparallel) give 180 degrees
        about an axis perpendicular to s: any such axis is a shortest
        rotation; the one taken is s crossed with the coordinate axis least
        aligned with s.  sqrt(2(1+e)) is computed as |s + t|, its value for
        unit vectors, which keeps its precision near e = -1.
        """
        s = _unit3(s, "s")
        t = _unit3(t, "t")
        # sqrt(2(1+e)) is |s + t| for unit vectors (|s+t|^2 = 2 + 2 s.t): the
        # same number without the cancellation in 1 + e near e = -1.
        d = math.hypot(s[0] + t[0], s[1] + t[1], s[2] + t[2])
        if d < _ANTIPARALLEL:
            k = min(range(3), key=lambda i: abs(s[i]))
            basis = [0.0, 0.0, 0.0]
            basis[k] = 1.0
            px, py, pz = _cross(s, basis)
            n = math.hypot(px, py, pz)
            return cls._make(px / n, py / n, pz / n, 0.0)
        cx, cy, cz = _cross(s, t)
        # Normalized again: s and t were rounded to unit length, so the
        # formula's result is unit only to within a few ulps.
        return cls._make(cx / d, cy / d, cz / d, d * 0.5).normalized()

    @classmethod
    def from_matrix(cls, m):
        """The unit quaternion of a rotation matrix, ``w >= 0``.

        ``m`` is in the layout :meth:`to_matrix` returns and glGetFloatv
        gives (numpy row i = column i): 4x4, 16 values in column-major
        order, or 3x3 in the same transposed layout.  Only the upper-left
        3x3 is read (a translation is ignored); it must be a rotation
        (orthonormal to 1e-3, determinant +1), else ValueError -- a scaled
        modelview is not one.

        Inverting the lecture's matrix: R21 - R12 = 4xw, R02 - R20 = 4yw,
        R10 - R01 = 4zw, 1 + trace = 4ww, 1 + R00 - R11 - R22 = 4xx, and so on.
        Shepperd's method takes the largest of 4ww, 4xx, 4yy, 4zz to divide
        by, so no division is by a small number whatever the rotation.
        """
        a = np.asarray(m, dtype=np.float64)
        if a.shape == (16,):
            a = a.reshape(4, 4)
        if a.shape not in ((4, 4), (3, 3)):
            raise ValueError(f"m must be a 4x4, 3x3 or 16-value matrix, got shape {a.shape}")
        if not np.isfinite(a).all():
            raise ValueError("m has a component that is not finite")
        r = a[:3, :3].T  # r[row][col], the lecture's R
        err = float(np.abs(r.T @ r - np.eye(3)).max())
        if err > _ORTHO_TOL or np.linalg.det(r) < 0.0:
            raise ValueError("m is not a rotation matrix (its upper-left 3x3 is not orthonormal "
                             f"with determinant +1; off by {err:.3g}): a scale or reflection?")
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = r.tolist()
        trace = r00 + r11 + r22
        big = max(trace, r00, r11, r22)
        if big == trace:
            w = 0.5 * math.sqrt(max(1.0 + trace, 0.0))
            f = 0.25 / w
            q = (f * (r21 - r12), f * (r02 - r20), f * (r10 - r01), w)
        elif big == r00:
            x = 0.5 * math.sqrt(max(1.0 + r00 - r11 - r22, 0.0))
            f = 0.25 / x
            q = (x, f * (r01 + r10), f * (r02 + r20), f * (r21 - r12))
        elif big == r11:
            y = 0.5 * math.sqrt(max(1.0 - r00 + r11 - r22, 0.0))
            f = 0.25 / y
            q = (f * (r01 + r10), y, f * (r12 + r21), f * (r02 - r20))
        else:
            z = 0.5 * math.sqrt(max(1.0 - r00 - r11 + r22, 0.0))
            f = 0.25 / z
            q = (f * (r02 + r20), f * (r12 + r21), z, f * (r10 - r01))
        q = cls._make(*q).normalized()
        return -q if q._w < 0.0 else q

    # -- value-type behaviour ----------------------------------------------
    def __iter__(self):
        return iter((self._x, self._y, self._z, self._w))

    def __len__(self):
        return 4

    def __getitem__(self, i):
        return (self._x, self._y, self._z, self._w)[i]

    def __eq__(self, other):
        if not isinstance(other, Quaternion):
            return NotImplemented
        return (self._x == other._x and self._y == other._y
                and self._z == other._z and self._w == other._w)

    def __hash__(self):
        return hash((self._x, self._y, self._z, self._w))

    def __repr__(self):
        return f"Quaternion({self._x!r}, {self._y!r}, {self._z!r}, {self._w!r})"

    def __reduce__(self):
        return (Quaternion, tuple(self))

    def __neg__(self):
        return Quaternion._make(-self._x, -self._y, -self._z, -self._w)

    def __mul__(self, other):
        if isinstance(other, Quaternion):
            # Hamilton product (qv, qw)(rv, rw) = (qw rv + rw qv + qv x rv, qw rw - qv . rv)
            ax, ay, az, aw = self._x, self._y, self._z, self._w
            bx, by, bz, bw = other._x, other._y, other._z, other._w
            return Quaternion._make(aw * bx + ax * bw + ay * bz - az * by,
                                    aw * by + ay * bw + az * bx - ax * bz,
                                    aw * bz + az * bw + ax * by - ay * bx,
                                    aw * bw - ax * bx - ay * by - az * bz)
        if isinstance(other, (int, float, np.integer, np.floating)) and not isinstance(other, bool):
            k = _finite(other, "scale factor")
            return Quaternion._make(self._x * k, self._y * k, self._z * k, self._w * k)
        return NotImplemented

    def __rmul__(self, other):
        if isinstance(other, Quaternion):
            return NotImplemented
        return self.__mul__(other)

    # -- algebra --------------------------------------------------------------
    def dot(self, other):
        """The 4D dot product: cos(angle/2) between two unit rotations, up to sign."""
        return (self._x * other._x + self._y * other._y
                + self._z * other._z + self._w * other._w)

    def norm(self):
        """||q|| = sqrt(x^2 + y^2 + z^2 + w^2) (without overflow or underflow)."""
        return math.hypot(self._x, self._y, self._z, self._w)

    def normalized(self):
        """q / ||q||, the lecture's fix for drift; ValueError for a zero quaternion."""
        n = self.norm()
        if n == 0.0:
            raise ValueError("cannot normalize the zero quaternion")
        if n == math.inf:
            raise ValueError(f"{self!r} has overflowed: its norm is infinite")
        return Quaternion._make(self._x / n, self._y / n, self._z / n, self._w / n)

    def conjugate(self):
        """q* = (-x, -y, -z, w): the inverse rotation for a unit quaternion."""
        return Quaternion._make(-self._x, -self._y, -self._z, self._w)

    def inverse(self):
        """q^-1 = q* / ||q||^2 (= q* for a unit quaternion); ValueError for zero.

        Divided twice by ||q|| (not once by the dot product, which underflows
        for tiny q); ValueError too where the inverse would overflow.
        """
        n = self.norm()
        if n == 0.0:
            raise ValueError("the zero quaternion has no inverse")
        q = Quaternion._make(-self._x / n / n, -self._y / n / n, -self._z / n / n, self._w / n / n)
        if not all(map(math.isfinite, q)):
            raise ValueError(f"{self!r} is too small to invert: its inverse overflows")
        return q

    # -- as a rotation -------------------------------------------------------
    def rotate(self, v):
        """The vector part of ``q (v, 0) q*``: v rotated, for a unit q.

        The lecture's ``R p = r p r*``.  Computed in closed form,
        ``(w^2 - u.u) v + 2 (u.v) u + 2 w (u x v)`` with u = (x, y, z); for
        a non-unit q the result is also scaled by ||q||^2, as q v q* is.
        Returns a tuple of three floats.
        """
        vx, vy, vz = _vec3(v, "v")
        ux, uy, uz, w = self._x, self._y, self._z, self._w
        k = w * w - (ux * ux + uy * uy + uz * uz)
        d = 2.0 * (ux * vx + uy * vy + uz * vz)
        w2 = 2.0 * w
        return (k * vx + d * ux + w2 * (uy * vz - uz * vy),
                k * vy + d * uy + w2 * (uz * vx - ux * vz),
                k * vz + d * uz + w2 * (ux * vy - uy * vx))

    def to_matrix(self):
        """The lecture's rotation matrix, homogeneous, for glMultMatrixf.

        A 4x4 float64 numpy array in GL's column-major layout as PyOpenGL
        returns it (row i holds column i): ``glMultMatrixf(q.to_matrix())``
        does what ``glRotatef(angle, *axis)`` does.  The lecture's matrix
        is for a unit q; the 2 in it is taken as 2 / ||q||^2 here, which is
        the same for a unit q and makes any non-zero q give its rotation
        (never a scaled matrix).  ValueError for the zero quaternion.
        """
        x, y, z, w = self._x, self._y, self._z, self._w
        n2 = x * x + y * y + z * z + w * w
        if n2 == 0.0:
            raise ValueError("the zero quaternion is no rotation")
        if not math.isfinite(n2):
            x, y, z, w = self.normalized()
            n2 = x * x + y * y + z * z + w * w
        s = 2.0 / n2
        xx, yy, zz = s * x * x, s * y * y, s * z * z
        xy, xz, yz = s * x * y, s * x * z, s * y * z
        xw, yw, zw = s * x * w, s * y * w, s * z * w
        # Rows of this literal are the columns of R (GL's column-major order).
        return np.array([[1.0 - (yy + zz), xy + zw, xz - yw, 0.0],
                         [xy - zw, 1.0 - (xx + zz), yz + xw, 0.0],
                         [xz + yw, yz - xw, 1.0 - (xx + yy), 0.0],
                         [0.0, 0.0, 0.0, 1.0]])

    def to_axis_angle(self):
        """``(axis, degrees)`` with a unit axis and 0 <= degrees <= 360.

        The inverse of :meth:`from_axis_angle` (for a unit q; q is normalized
        first).  The identity gives the axis (1, 0, 0) and 0 degrees.
        """
        x, y, z, w = self.normalized()
        s = math.hypot(x, y, z)
        if s == 0.0:
            return (1.0, 0.0, 0.0), 0.0
        return (x / s, y / s, z / s), math.degrees(2.0 * math.atan2(s, w))

    def angle_to(self, other):
        """The angle in degrees (0..180) of the rotation taking self to other.

        Sign-blind: q and -q are the same rotation, so ``q.angle_to(-q)`` is 0.
        Both are normalized first.
        """
        a = self.normalized()
        b = other.normalized()
        # 2*atan2(|a - b|, |a + b|) is accurate for tiny and large angles alike.
        diff = math.hypot(a._x - b._x, a._y - b._y, a._z - b._z, a._w - b._w)
        summ = math.hypot(a._x + b._x, a._y + b._y, a._z + b._z, a._w + b._w)
        half = math.atan2(min(diff, summ), max(diff, summ))
        return math.degrees(4.0 * half)


def slerp(a, b, t):
    """Spherical linear interpolation from rotation ``a`` (t=0) to ``b`` (t=1).

    ``slerp(a, b, t) = (sin((1-t) theta) a + sin(t theta) b) / sin(theta)``,
    ``cos(theta) = a . b``, on the normalized a and b.  Along the shortest
    path: when a . b < 0 the other cover of b, -b, is used (same rotation,
    the shorter arc), so the result at t=1 may be -b.  When a and b are
    nearly parallel (theta < 1e-6 rad) it falls back to the normalized
    lerp.  theta is taken as 2 atan2(|a - b|, |a + b|), which unlike
    acos(a . b) keeps its digits for small angles.  The angular speed is
    constant in t; t outside [0, 1] extrapolates.
    """
    if not (isinstance(a, Quaternion) and isinstance(b, Quaternion)):
        raise TypeError("slerp takes two Quaternions and t")
    t = _finite(t, "t")
    a = a.normalized()
    b = b.normalized()
    if a.dot(b) < 0.0:
        b = -b
    dx, dy, dz, dw = b._x - a._x, b._y - a._y, b._z - a._z, b._w - a._w
    theta = 2.0 * math.atan2(math.hypot(dx, dy, dz, dw),
                             math.hypot(a._x + b._x, a._y + b._y, a._z + b._z, a._w + b._w))
    if theta < _SLERP_LERP_THETA:
        return Quaternion._make(a._x + t * dx, a._y + t * dy,
                                a._z + t * dz, a._w + t * dw).normalized()
    s = math.sin(theta)
    ka = math.sin((1.0 - t) * theta) / s
    kb = math.sin(t * theta) / s
    return Quaternion._make(ka * a._x + kb * b._x, ka * a._y + kb * b._y,
                            ka * a._z + kb * b._z, ka * a._w + kb * b._w)


Quaternion.slerp = staticmethod(slerp)


class Arcball:
    """Mouse drags to rotations: Shoemake's arcball (Graphics Interface '92).

    ``Arcball(width, height)`` covers the window with a sphere of radius
    ``radius`` times half the window's shorter side, centred in it.
    ``press(x, y)`` starts a drag, ``drag(x, y)`` returns the orientation
    now (the drag's rotation after the orientation at the press), so a
    program can do, in its motion callback::

        glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0, 0, -5)
        glMultMatrixf(ball.matrix())

    Coordinates are window pixels with y down (GLUT, glfw).  A point maps to
    the sphere's front half, (px, py, sqrt(1 - px^2 - py^2)) with y up and z
    toward the viewer; a point outside the sphere is projected onto its rim
    (z = 0).  The drag's rotation is Shoemake's ``(v0 x v1, v0 . v1)``,
    twice the arc from v0 to v1: a drag from the centre to the rim turns
    180 degrees, and a drag's result depends only on its end points.  With
    ``shoemake=False`` it is the lecture's from_vectors(v0, v1) instead: the
    point under the cursor stays under it.  Dragging from the centre to the
    right turns about +y (the front moves right), upward about -x.
    """

    def __init__(self, width, height, radius=1.0, orientation=None, *, shoemake=True):
        self.resize(width, height)
        self.radius = _finite(radius, "radius")
        if self.radius <= 0.0:
            raise ValueError(f"radius must be positive, got {self.radius!r}")
        self.shoemake = bool(shoemake)
        self.orientation = Quaternion.identity() if orientation is None else orientation.normalized()
        self._start = None  # the press's point on the sphere, while dragging
        self._base = self.orientation  # the orientation at the press

    def resize(self, width, height):
        """The window's new size in pixels (as a reshape callback gets it)."""
        w = _finite(width, "width")
        h = _finite(height, "height")
        if w <= 0.0 or h <= 0.0:
            raise ValueError(f"window size must be positive, got {width!r} x {height!r}")
        self.width, self.height = w, h

    def sphere_point(self, x, y):
        """Window pixel (x, y), y down, on the unit sphere (z toward the viewer)."""
        x = _finite(x, "x")
        y = _finite(y, "y")
        r = 0.5 * min(self.width, self.height) * self.radius
        px = (x - 0.5 * self.width) / r
        py = (0.5 * self.height - y) / r  # window y grows downward; the sphere's upward
        d2 = px * px + py * py
        if d2 > 1.0:
            d = math.sqrt(d2)
            return (px / d, py / d, 0.0)
        return (px, py, math.sqrt(1.0 - d2))

    def press(self, x, y):
        """Start a drag at window pixel (x, y); returns the current orientation."""
        self._start = self.sphere_point(x, y)
        self._base = self.orientation
        return self.orientation

    def drag(self, x, y):
        """The orientation with the drag from the press to (x, y) applied.

        Without a press first (glfw reports motion with no button down) the
        orientation is returned unchanged.
        """
        if self._start is None:
            return self.orientation
        v0 = self._start
        v1 = self.sphere_point(x, y)
        if self.shoemake:
            cx, cy, cz = _cross(v0, v1)
            q = Quaternion._make(cx, cy, cz, v0[0] * v1[0] + v0[1] * v1[1] + v0[2] * v1[2])
        else:
            q = Quaternion.from_vectors(v0, v1)
        self.orientation = (q * self._base).normalized()
        return self.orientation

    def release(self, x=None, y=None):
        """End the drag (at (x, y) when given); returns the orientation."""
        if x is not None and y is not None:
            self.drag(x, y)
        self._start = None
        return self.orientation

    def reset(self, orientation=None):
        """Back to the identity (or ``orientation``), ending any drag."""
        self.orientation = Quaternion.identity() if orientation is None else orientation.normalized()
        self._start = None

    def matrix(self):
        """The orientation as a 4x4 array for glMultMatrixf (see Quaternion.to_matrix)."""
        return self.orientation.to_matrix()
