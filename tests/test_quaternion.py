"""fixedfunc.quaternion against Mesa's matrix calls, through PyOpenGL and fixedfunc.

The reference for every matrix is what Mesa's compatibility profile makes of
glRotatef, read back with glGetFloatv(GL_MODELVIEW_MATRIX) through PyOpenGL
(testing.run_mesa); fixedfunc's own glMultMatrixf/glGetFloatv must give
Mesa's bits.  Where GL has no counterpart (slerp, the million products) the
comparison is with from_axis_angle's closed form for the same rotation.
"""
import copy
import math
import pickle

import numpy as np
import pytest

from fixedfunc import testing
from fixedfunc.quaternion import Arcball, Quaternion, slerp

F32_STEP = 2.0 ** -24  # half the float32 spacing in [1, 2): one rounding of a value <= 1


def f32(v):
    return float(np.float32(v))


def _half_ulp_of_radians(degrees):
    """Half the float32 spacing at |degrees| * pi / 180.

    Mesa's glRotatef (_math_matrix_rotate) takes sinf/cosf of angle*M_PI/180
    rounded to float, so its sine and cosine are those of an angle off by up
    to this much (4.8e-7 at 720 degrees): the one error that grows with the
    angle.
    """
    return 0.5 * float(np.spacing(np.float32(abs(degrees) * math.pi / 180.0)))


def _rotation_cases():
    """(degrees, axis), both float32 values, so GL and Python get the same numbers."""
    rng = np.random.default_rng(9)
    cases = []
    for axis in [(1, 0, 0), (0, 1, 0), (0, 0, 1), (0, 0, -1), (-1, 0, 0), (0, 2, 0),
                 (1, 1, 0), (0, 1, 1), (1, 0, 1), (1, 1, 1), (-3, 0.5, 2)]:
        for angle in (0, 1e-3, 30, 45, 90, 135, 180, 270, 360, -90, -180, 720, -700):
            cases.append((angle, axis))
    for _ in range(500):
        cases.append((rng.uniform(-720, 720), tuple(rng.normal(size=3) * 10 ** rng.uniform(-2, 2))))
    return [(f32(a), tuple(f32(c) for c in axis)) for a, axis in cases]


ROTATIONS = _rotation_cases()


def _base(gl):
    """A modelview to multiply onto, so the products are real float32 products."""
    gl.glTranslatef(1.0, -2.0, 3.0)
    gl.glRotatef(33.0, 1.0, 2.0, 3.0)


def _rotate_vs_mult(gl, glu):
    """For each case: the modelview after glRotatef, and after glMultMatrixf(q.to_matrix())."""
    out = []
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for base in (lambda gl: None, _base):
        for angle, axis in ROTATIONS:
            gl.glLoadIdentity()
            base(gl)
            gl.glRotatef(angle, *axis)
            rotated = np.array(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), np.float64)
            gl.glLoadIdentity()
            base(gl)
            gl.glMultMatrixf(Quaternion.from_axis_angle(axis, angle).to_matrix())
            out.append((rotated, np.array(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), np.float64)))
    return out


def _assert_rotations_agree(pairs):
    worst = 0.0
    for (angle, axis), (rotated, multiplied) in zip(ROTATIONS * 2, pairs):
        assert rotated.shape == (4, 4)
        excess = (np.abs(rotated - multiplied).max() - _half_ulp_of_radians(angle)) / F32_STEP
        worst = max(worst, excess)
    # Beyond the rounded angle, glRotatef's matrix and the lecture's (each
    # rounded to float32, then multiplied in float32) differ by float32
    # roundings of entries <= 1: measured at most 3 steps of 2^-24 on this
    # grid (Mesa 22.3, llvmpipe); the bound is one step above.
    assert worst <= 4.0, f"{worst} float32 steps beyond the rounded angle"
    exact = sum(np.array_equal(r, m) for r, m in pairs)
    assert exact < len(pairs)  # the two formulas really are different computations


def test_to_matrix_through_glmultmatrixf_is_glrotatef_on_mesa():
    _assert_rotations_agree(testing.run_mesa(_rotate_vs_mult))


def test_to_matrix_through_fixedfunc_glmultmatrixf(backend):
    """fixedfunc's glMultMatrixf/glGetFloatv give Mesa's bits, so the same bound holds."""
    mesa = testing.run_mesa(_rotate_vs_mult)
    ours = testing.run_fixedfunc(_rotate_vs_mult, backend)
    for (m_rot, m_mult), (f_rot, f_mult) in zip(mesa, ours):
        np.testing.assert_array_equal(f_mult, m_mult)
        np.testing.assert_array_equal(f_rot, m_rot)
    _assert_rotations_agree(ours)


def test_from_axis_angle_zero_axis_is_a_valueerror_where_glrotatef_does_nothing():
    # Mesa leaves the matrix alone for a zero axis; a quaternion has no such
    # "nothing", so it refuses rather than return NaNs or the identity.
    before = testing.run_mesa(lambda gl, glu: gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX))
    after = testing.run_mesa(lambda gl, glu: (gl.glRotatef(45, 0, 0, 0),
                                              gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX))[1])
    np.testing.assert_array_equal(before, after)
    with pytest.raises(ValueError, match="axis is the zero vector"):
        Quaternion.from_axis_angle((0, 0, 0), 45)


# -- products ----------------------------------------------------------------
def _pair_cases():
    rng = np.random.default_rng(11)
    out = []
    for _ in range(300):
        a = (f32(rng.uniform(-360, 360)), tuple(f32(c) for c in rng.normal(size=3)))
        b = (f32(rng.uniform(-360, 360)), tuple(f32(c) for c in rng.normal(size=3)))
        out.append((a, b))
    out.append(((90.0, (1.0, 0.0, 0.0)), (90.0, (0.0, 1.0, 0.0))))  # order matters here
    return out


PAIRS = _pair_cases()


def _two_rotations(gl, glu):
    out = []
    for (a, ax), (b, bx) in PAIRS:
        gl.glLoadIdentity()
        gl.glRotatef(a, *ax)
        gl.glRotatef(b, *bx)
        out.append(np.array(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), np.float64))
    return out


def test_products_compose_like_successive_glrotatef():
    """glRotatef(a); glRotatef(b) on Mesa is (qa * qb).to_matrix(): b first, then a."""
    worst = 0.0
    for ((a, ax), (b, bx)), m in zip(PAIRS, testing.run_mesa(_two_rotations)):
        q = Quaternion.from_axis_angle(ax, a) * Quaternion.from_axis_angle(bx, b)
        d = np.abs(m - q.to_matrix()).max()
        worst = max(worst, (d - _half_ulp_of_radians(a) - _half_ulp_of_radians(b)) / F32_STEP)
        wrong_order = Quaternion.from_axis_angle(bx, b) * Quaternion.from_axis_angle(ax, a)
        if (a, b) == (90.0, 90.0):
            assert np.abs(m - wrong_order.to_matrix()).max() > 0.5
    # Both rounded angles, then two float32 matrices and their float32
    # product against the double result: measured 1.86 steps of 2^-24 on
    # this grid; bound just above.
    assert worst <= 2.0, worst


def test_from_matrix_of_mesa_glrotatef_matrices():
    """from_matrix reads glGetFloatv's layout: Mesa's matrices give the rotations made."""
    worst = 0.0
    for ((a, ax), (b, bx)), m in zip(PAIRS, testing.run_mesa(_two_rotations)):
        expected = Quaternion.from_axis_angle(ax, a) * Quaternion.from_axis_angle(bx, b)
        q = Quaternion.from_matrix(m)
        assert q.w >= 0.0
        assert abs(q.norm() - 1.0) < 1e-15
        worst = max(worst, q.angle_to(expected))
        # and flattened, as glMultMatrixf also takes it
        assert Quaternion.from_matrix(m.reshape(16)) == q
    # Mesa's entries are float32, off by up to ~5e-7 from the exact rotation
    # (see above), i.e. an angle off by the same in radians: measured
    # 2.58e-5 degrees; bound just above.
    assert worst < 2.7e-5, worst


def test_rotate_is_q_v_qstar_and_the_matrix_mesa_made():
    rng = np.random.default_rng(5)
    mats = testing.run_mesa(_rotate_vs_mult)
    for (angle, axis), (rotated, _) in zip(ROTATIONS[::7], mats[::7]):
        q = Quaternion.from_axis_angle(axis, angle)
        v = tuple(rng.normal(size=3))
        got = np.array(q.rotate(v))
        # q v q* written out as two Hamilton products
        p = q * Quaternion(*v, 0.0) * q.conjugate()
        np.testing.assert_allclose(got, p.vector, rtol=0, atol=1e-14)
        assert abs(p.w) < 1e-14
        # column-vector convention: GL's matrix is rotated.T in numpy terms
        mesa_v = rotated[:3, :3].T @ np.array(v)
        bound = np.linalg.norm(v) * 3 * (_half_ulp_of_radians(angle) + 4 * F32_STEP)
        assert np.abs(got - mesa_v).max() <= bound
    assert isinstance(q.rotate(np.array([1.0, 2.0, 3.0])), tuple)


# -- algebra and value type ----------------------------------------------------
def test_value_type():
    q = Quaternion(0.1, -0.2, 0.3, 0.9)
    assert tuple(q) == (0.1, -0.2, 0.3, 0.9)
    assert (q.x, q.y, q.z, q.w) == tuple(q) and q.vector == (0.1, -0.2, 0.3)
    assert list(q) == [0.1, -0.2, 0.3, 0.9] and len(q) == 4 and q[3] == 0.9
    assert eval(repr(q), {"Quaternion": Quaternion}) == q
    assert q == Quaternion(0.1, -0.2, 0.3, 0.9) and hash(q) == hash(Quaternion(*q))
    assert q != -q and q != tuple(q) and (q == tuple(q)) is False
    assert pickle.loads(pickle.dumps(q)) == q and copy.deepcopy(q) == q
    with pytest.raises(AttributeError):
        q.x = 1.0
    with pytest.raises(AttributeError):
        q.extra = 1.0
    assert Quaternion() == Quaternion.identity() == Quaternion(0, 0, 0, 1)
    assert np.asarray(q).tolist() == list(q)
    assert isinstance(np.float64(2.0) * q, Quaternion) and 2 * q == q * 2.0 == Quaternion(0.2, -0.4, 0.6, 1.8)


def test_conjugate_inverse_norm_normalized():
    q = Quaternion(1.0, 2.0, 3.0, 4.0)
    assert q.conjugate() == Quaternion(-1.0, -2.0, -3.0, 4.0)
    assert q.norm() == math.sqrt(30.0)
    n = q.normalized()
    assert abs(n.norm() - 1.0) < 1e-15
    for a, b in zip(q * q.inverse(), (0, 0, 0, 1)):
        assert abs(a - b) < 1e-15
    for a, b in zip(q.inverse() * q, (0, 0, 0, 1)):
        assert abs(a - b) < 1e-15
    # the lecture: q^-1 = q* for a unit quaternion
    for a, b in zip(n.inverse(), n.conjugate()):
        assert abs(a - b) < 3e-16  # ||n||^2 is 1 to an ulp or two
    # the inverse undoes the rotation
    r = Quaternion.from_axis_angle((1, -2, 0.5), 77)
    v = (0.3, 0.2, -1.0)
    np.testing.assert_allclose(r.inverse().rotate(r.rotate(v)), v, atol=1e-15)
    # tiny and huge quaternions: no overflow to inf or 0 in the norm
    assert Quaternion(1e-200, 0, 0, 0).normalized() == Quaternion(1.0, 0, 0, 0)
    assert Quaternion(1e200, 0, 0, 1e200).normalized().w == pytest.approx(math.sqrt(0.5))
    assert Quaternion(1e-200, 0, 0, 0).inverse().x == pytest.approx(-1e200)
    big = Quaternion(0, 0, 1e300, 1e300)  # x^2 + ... overflows; the rotation does not
    np.testing.assert_allclose(big.to_matrix(), Quaternion.from_axis_angle((0, 0, 1), 90).to_matrix(),
                               atol=1e-15)


def test_to_axis_angle_and_angle_to():
    axis, angle = Quaternion.from_axis_angle((0, 3, 4), 250).to_axis_angle()
    np.testing.assert_allclose(axis, (0, 0.6, 0.8), atol=1e-15)
    assert angle == pytest.approx(250)
    assert Quaternion().to_axis_angle() == ((1.0, 0.0, 0.0), 0.0)
    q = Quaternion.from_axis_angle((1, 1, 0), 40)
    assert q.angle_to(-q) == 0.0
    assert q.angle_to(Quaternion()) == pytest.approx(40)
    assert Quaternion.from_axis_angle((0, 0, 1), 350).angle_to(Quaternion()) == pytest.approx(10)


def test_a_million_small_concatenations_stay_unit_with_renormalization():
    """The lecture: products drift from unit length; q / ||q|| each step fixes it."""
    axis = (1.0, 2.0, 3.0)
    step = Quaternion.from_axis_angle(axis, 0.001)
    q = Quaternion.identity()
    worst = 0.0
    for i in range(1_000_000):
        q = (q * step).normalized()
        if not i % 1000:
            worst = max(worst, abs(q.norm() - 1.0))
    assert worst < 1e-12 and abs(q.norm() - 1.0) < 1e-12
    expected = Quaternion.from_axis_angle(axis, 1000.0)  # 10^6 * 0.001 degrees
    # Each product and normalization rounds by a few ulps (~4 * 2^-53): a
    # million of them, all in one direction, would be 4.4e-10 rad =
    # 2.5e-8 degrees; measured 9.4e-11 degrees (they mostly cancel).
    assert q.angle_to(expected) < 2.5e-8
    np.testing.assert_allclose(q.to_matrix(), expected.to_matrix(), rtol=0, atol=1e-9)


# -- slerp ---------------------------------------------------------------------
def test_slerp_ends():
    a = Quaternion.from_axis_angle((1, 2, 3), 30)
    b = Quaternion.from_axis_angle((-1, 0, 2), 110)
    assert slerp(a, b, 0.0) == a.normalized()
    end = slerp(a, b, 1.0)
    assert max(abs(u - v) for u, v in zip(end, b)) < 1e-15
    assert Quaternion.slerp(a, b, 0.25) == slerp(a, b, 0.25)
    # b's other cover -b (the same rotation, a . -b < 0): t = 1 gives b again
    assert a.dot(b) > 0
    assert slerp(a, -b, 1.0) == end
    assert slerp(-a, b, 1.0) == -end


def test_slerp_is_the_rotation_by_a_fraction_of_the_angle():
    axis = (0.3, -1.0, 0.2)
    for total in (20.0, 90.0, 179.0):
        b = Quaternion.from_axis_angle(axis, total)
        for t in np.linspace(0, 1, 11):
            assert slerp(Quaternion(), b, t).angle_to(Quaternion.from_axis_angle(axis, t * total)) < 1e-9


def test_slerp_takes_the_shortest_path():
    a = Quaternion.from_axis_angle((0, 0, 1), 10)
    b = Quaternion.from_axis_angle((0, 0, 1), 350)  # 20 degrees away, through 0
    assert a.dot(b) < 0  # the long way round in the 4D sense, so slerp must flip
    mid = slerp(a, b, 0.5)
    assert mid.angle_to(Quaternion()) < 1e-12
    for t in np.linspace(0, 1, 9):
        assert slerp(a, b, t).angle_to(a) == pytest.approx(20 * t, abs=1e-9)


@pytest.mark.parametrize("degrees", [1e-7, 1e-4, 2e-4, 0.5, 3.0, 5.0, 60.0, 179.9])
def test_slerp_constant_angular_speed(degrees):
    a = Quaternion.from_axis_angle((1, 1, 1), -40)
    b = Quaternion.from_axis_angle((0.2, 1, -0.4), degrees) * a
    ts = np.linspace(0, 1, 21)
    qs = [slerp(a, b, t) for t in ts]
    steps = [p.angle_to(q) for p, q in zip(qs, qs[1:])]
    assert sum(steps) == pytest.approx(degrees, rel=1e-6)
    # constant with the sines; the normalized lerp (under 1.15e-4 degrees)
    # is off by < theta^2 / 6 relatively, ~2e-13.  Below that, the angle
    # between two float64 quaternions is itself only known to ~2^-53 rad
    # per component: ~1e-14 degrees (measured 6e-15 at 1e-7 degrees).
    assert max(steps) - min(steps) <= 1e-9 * degrees / 20 + 1.3e-14
    assert all(abs(q.norm() - 1) < 1e-15 for q in qs)


def test_slerp_continuous_across_the_lerp_switch():
    """Either side of the switch (theta = 1e-6 rad between the quaternions,
    a rotation of 2e-6 rad = 1.146e-4 degrees) it is the fraction of the angle."""
    a = Quaternion.from_axis_angle((1, 0, 2), 25)
    for degrees in (1.1e-4, 1.15e-4, 1.2e-4):
        b = Quaternion.from_axis_angle((0, 1, 0), degrees) * a
        for t in (0.3, 0.5, 0.9):
            # (the absolute term: the angle between float64 quaternions, as above)
            assert abs(slerp(a, b, t).angle_to(a) - t * degrees) < 1e-13 * degrees + 1.3e-14


# -- from_matrix ----------------------------------------------------------------
def _random_unit(rng):
    v = rng.normal(size=4)
    return Quaternion(*(v / np.linalg.norm(v)))


def test_from_matrix_round_trip_all_branches():
    rng = np.random.default_rng(3)
    qs = [_random_unit(rng) for _ in range(300)]
    # near and at 180 degrees about each axis: the trace is -1 there and
    # Shepperd's method divides by the largest diagonal term instead
    for axis in [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0.1, -0.2, 1), (1, 1, 1)]:
        for angle in (0.0, 1e-9, 90.0, 179.0, 179.9999999, 180.0, 200.0):
            qs.append(Quaternion.from_axis_angle(axis, angle))
    for q in qs:
        m = q.to_matrix()
        back = Quaternion.from_matrix(m)
        sign = 1.0 if q.dot(back) >= 0 else -1.0
        assert max(abs(a - sign * b) for a, b in zip(back, q)) < 1e-15, (q, back)
        assert Quaternion.from_matrix(m[:3, :3]) == back
    # the translation of a 4x4 modelview is ignored
    m = qs[0].to_matrix()
    m[3, :3] = (5.0, -6.0, 7.0)
    assert Quaternion.from_matrix(m) == Quaternion.from_matrix(qs[0].to_matrix())


# -- from_vectors ---------------------------------------------------------------
def _parallel(u, v):
    u = np.asarray(u, float) / np.linalg.norm(u)
    v = np.asarray(v, float) / np.linalg.norm(v)
    return np.abs(u - v).max()


def test_from_vectors_takes_s_to_t():
    rng = np.random.default_rng(8)
    for _ in range(300):
        s, t = rng.normal(size=3) * 3, rng.normal(size=3) * 0.2
        q = Quaternion.from_vectors(s, t)
        assert abs(q.norm() - 1) < 1e-15
        assert _parallel(q.rotate(s), t) < 1e-14
        # the shortest such rotation: about s x t, by the angle between them
        axis, angle = q.to_axis_angle()
        cos = np.dot(s, t) / np.linalg.norm(s) / np.linalg.norm(t)
        assert angle == pytest.approx(math.degrees(math.acos(cos)), abs=1e-9)
        assert _parallel(axis, np.cross(s, t)) < 1e-9


def test_from_vectors_matches_mesa_glrotatef_by_the_angle_between():
    rng = np.random.default_rng(21)
    pairs = [(rng.normal(size=3), rng.normal(size=3)) for _ in range(50)]
    calls = []
    for s, t in pairs:
        axis = tuple(f32(c) for c in np.cross(s, t))
        angle = f32(math.degrees(math.acos(np.dot(s, t) / np.linalg.norm(s) / np.linalg.norm(t))))
        calls.append((angle, axis, s, t))

    def fn(gl, glu):
        out = []
        for angle, axis, _, _ in calls:
            gl.glLoadIdentity()
            gl.glRotatef(angle, *axis)
            out.append(np.array(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), np.float64))
        return out
    for (angle, axis, s, t), m in zip(calls, testing.run_mesa(fn)):
        d = np.abs(Quaternion.from_vectors(s, t).to_matrix() - m).max()
        # as glRotatef against to_matrix, plus the float32 rounding of the
        # angle and axis handed to glRotatef (each < 2^-24 relative)
        assert d <= _half_ulp_of_radians(angle) + 8 * F32_STEP


@pytest.mark.parametrize("s", [(1, 0, 0), (0, 1, 0), (0, 0, 1), (0, 0, -2), (1, 1, 1),
                               (0.3, -0.8, 0.1), (1e-30, 0, 1e-30), (1e30, 2e30, -1e30)])
def test_from_vectors_parallel_and_antiparallel(s):
    assert Quaternion.from_vectors(s, s) == Quaternion()
    # (5s normalized may differ from s normalized in the last bit)
    assert Quaternion.from_vectors(s, np.multiply(s, 5.0)).angle_to(Quaternion()) < 1e-13
    for t in (np.multiply(s, -1.0), np.multiply(s, -0.01)):
        q = Quaternion.from_vectors(s, t)
        assert q.w == 0.0 and abs(q.norm() - 1) < 1e-15  # 180 degrees
        assert abs(np.dot(q.vector, s)) < 1e-15 * np.linalg.norm(s)  # axis perpendicular to s
        assert _parallel(q.rotate(s), t) < 1e-15
        assert all(math.isfinite(c) for c in q)
    # nearly antiparallel, either side of the switch to the fallback axis
    u = np.asarray(s, float) / np.linalg.norm(s)
    p = np.cross(u, [0.6, 0.0, 0.8] if abs(u[1]) > 0.5 or abs(u[0]) > 0.9 else [0, 1, 0])
    p /= np.linalg.norm(p)
    for eps in (1e-3, 1e-5, 1e-6, 1e-7, 2e-8, 1e-8, 5e-9, 1e-9, 1e-12):
        t = -u * math.cos(eps) + p * math.sin(eps)  # 180 degrees - eps away
        q = Quaternion.from_vectors(s, t)
        # By the formula the axis s x t is known to ~1e-16 / eps rad; within
        # 1e-8 rad of antiparallel a perpendicular axis is taken, off by eps.
        bound = 1.01 * eps if eps < 1e-8 else 4e-16 / eps
        assert _parallel(q.rotate(s), t) < max(bound, 1e-15), eps
        assert q.to_axis_angle()[1] == pytest.approx(180 - math.degrees(eps), abs=1e-6)


# -- arcball --------------------------------------------------------------------
def test_arcball_press_and_drag_to_the_same_point_is_identity():
    ball = Arcball(200, 120)
    for x, y in [(100, 60), (13, 7), (190, 100), (-50, 400)]:
        ball.reset()
        ball.press(x, y)
        assert ball.drag(x, y) == Quaternion()
    assert Arcball(10, 10).drag(3, 4) == Quaternion()  # motion before any press


def test_arcball_axes_and_the_rim():
    ball = Arcball(200, 100)  # radius 50 px about (100, 50)
    ball.press(100, 50)
    q = ball.drag(125, 50)  # to the right: about +y
    axis, angle = q.to_axis_angle()
    np.testing.assert_allclose(axis, (0, 1, 0), atol=1e-15)
    assert angle == pytest.approx(2 * math.degrees(math.asin(0.5)))  # Shoemake: twice the arc
    ball.reset()
    ball.press(100, 50)
    axis, _ = ball.drag(100, 30).to_axis_angle()  # up the window (y down): about -x
    np.testing.assert_allclose(axis, (-1, 0, 0), atol=1e-15)
    # outside the ball: projected onto the rim, a quarter circle -> 180 degrees
    ball.reset()
    ball.press(100, 50)
    assert ball.drag(400, 50).to_axis_angle()[1] == pytest.approx(180)
    assert ball.sphere_point(400, 50) == (1.0, 0.0, 0.0)
    assert ball.sphere_point(100, -1000) == (0.0, 1.0, 0.0)
    # a second drag continues from where the first left off
    ball.reset()
    ball.press(100, 50)
    first = ball.drag(110, 50)
    ball.release()
    ball.press(100, 50)
    second = ball.drag(110, 50)
    assert second.angle_to(first * first) < 1e-12
    ball = Arcball(200, 100, shoemake=False)
    ball.press(100, 50)
    assert ball.drag(125, 50).to_axis_angle()[1] == pytest.approx(30)


def _front_point_scene(matrix):
    """The sphere's front point (0, 0, 1), turned by ``matrix``, as one pixel
    under an orthographic view where the unit sphere fills the window."""
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(-1, 1, -1, 1, -2, 2)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glMultMatrixf(matrix)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3f(1, 1, 1)
        gl.glVertex3f(0, 0, 1)
        gl.glEnd()
    return scene


def _lit(img):
    rows, cols = np.nonzero(img[..., 0])
    assert len(rows) == 1, "expected exactly one lit pixel"
    return int(rows[0]), int(cols[0])  # top row first


@pytest.mark.parametrize("to", [(38.5, 32.5), (32.5, 20.5), (45.5, 44.5)])
def test_arcball_rendered_point_follows_the_cursor(check, to):
    """Rendered by Mesa (and fixedfunc): with from_vectors the front point lands under the cursor."""
    ball = Arcball(64, 64, shoemake=False)
    ball.press(32, 32)  # the window's centre: the front point
    ball.drag(*to)
    expected, actual = check(_front_point_scene(ball.matrix()), 64, 64)
    assert _lit(expected) == (int(to[1]), int(to[0]))


def test_arcball_rendered_drag_right_turns_the_front_right(check):
    """Shoemake's twice-the-arc: dragging right from the centre moves the front right, twice as far."""
    ball = Arcball(64, 64)
    ball.press(32, 32)
    ball.drag(38.5, 32)
    expected, _ = check(_front_point_scene(ball.matrix()), 64, 64)
    row, col = _lit(expected)
    px = 6.5 / 32  # where the cursor is on the unit sphere
    assert row == 31 or row == 32  # on the horizontal through the centre
    assert col == int(32 + 32 * math.sin(2 * math.asin(px))) > 38


# -- bad input ------------------------------------------------------------------
NAN, INF = float("nan"), float("inf")


@pytest.mark.parametrize("call, message", [
    (lambda: Quaternion.from_axis_angle((0, 0, 0), 10), "axis is the zero vector"),
    (lambda: Quaternion.from_axis_angle((0, NAN, 1), 10), "axis is not finite"),
    (lambda: Quaternion.from_axis_angle((0, 0, 1), INF), "degrees is not finite"),
    (lambda: Quaternion.from_axis_angle((0, 1), 10), "axis must have 3 components"),
    (lambda: Quaternion.from_vectors((0, 0, 0), (1, 0, 0)), "s is the zero vector"),
    (lambda: Quaternion.from_vectors((1, 0, 0), [0.0, 0.0, 0.0]), "t is the zero vector"),
    (lambda: Quaternion.from_vectors((1, 0, -INF), (1, 0, 0)), "s is not finite"),
    (lambda: Quaternion(0, 0, NAN, 1), "z is not finite"),
    (lambda: Quaternion(0, 0, 0, -INF), "w is not finite"),
    (lambda: Quaternion(0, 0, 0, 0).inverse(), "zero quaternion has no inverse"),
    (lambda: Quaternion(0, 0, 0, 0).normalized(), "cannot normalize the zero quaternion"),
    (lambda: Quaternion(0, 0, 0, 0).to_matrix(), "zero quaternion is no rotation"),
    (lambda: Quaternion(0, 0, 0, 0).to_axis_angle(), "zero quaternion"),
    (lambda: Quaternion().rotate((1, NAN, 0)), "v is not finite"),
    (lambda: Quaternion() * INF, "scale factor is not finite"),
    (lambda: (Quaternion(1e200, 0, 0, 0) * Quaternion(1e200, 0, 0, 0)).normalized(), "overflowed"),
    (lambda: Quaternion.from_matrix(np.full((4, 4), NAN)), "not finite"),
    (lambda: Quaternion.from_matrix(np.zeros((4, 4))), "not a rotation matrix"),
    (lambda: Quaternion.from_matrix(np.diag([2.0, 2.0, 2.0, 1.0])), "not a rotation matrix"),
    (lambda: Quaternion.from_matrix(np.diag([-1.0, 1.0, 1.0, 1.0])), "not a rotation matrix"),
    (lambda: Quaternion.from_matrix(np.eye(5)), "4x4, 3x3 or 16-value"),
    (lambda: slerp(Quaternion(), Quaternion(), NAN), "t is not finite"),
    (lambda: slerp(Quaternion(), Quaternion(0, 0, 0, 0), 0.5), "zero quaternion"),
    (lambda: Arcball(0, 10), "window size must be positive"),
    (lambda: Arcball(10, 10, radius=0), "radius must be positive"),
    (lambda: Arcball(10, 10).press(NAN, 1), "x is not finite"),
])
def test_bad_input_is_a_clear_valueerror(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_wrong_types_are_typeerrors():
    with pytest.raises(TypeError):
        Quaternion.from_axis_angle(5, 10)
    with pytest.raises(TypeError):
        Quaternion("a", 0, 0, 1)
    with pytest.raises(TypeError):
        Quaternion() * "x"
    with pytest.raises(TypeError):
        slerp((0, 0, 0, 1), Quaternion(), 0.5)
