"""Mesa's evaluator arithmetic (src/mesa/math/m_eval.c), vectorized over points.

Each function is m_eval.c's, operation for operation in GLfloat, run on
numpy float32 arrays that hold one parameter value per evaluated point, so
that a whole mesh is evaluated at once and every point gets the float Mesa
computes for it (x86-64 SSE: no fused multiply-add).  Control points are
float32 arrays: ``(order, dim)`` for a curve, ``(uorder, vorder, dim)`` for a
surface, the layout Mesa's _mesa_copy_map_points* store.
"""
import collections

import numpy as np

f32 = np.float32
ONE = f32(1.0)
MAX_EVAL_ORDER = 30
# m_eval.c's inv_tab: 1.0F / i.
INV_TAB = [f32(0.0)] + [ONE / f32(i) for i in range(1, MAX_EVAL_ORDER)]


def horner_curve(cp, t, order):
    """_math_horner_bezier_curve: ``cp`` a sequence of ``order`` points, each
    (dim,) or (n, dim); ``t`` (n, 1).  Returns (n, dim) float32."""
    if order < 2:
        return np.broadcast_to(np.asarray(cp[0], np.float32), (len(t), np.shape(cp[0])[-1]))
    bincoeff = f32(order - 1)
    s = ONE - t
    out = s * cp[0] + (bincoeff * t) * cp[1]
    powert = t * t
    for i in range(2, order):
        bincoeff = bincoeff * f32(order - i)
        bincoeff = bincoeff * INV_TAB[i]
        out = s * out + (bincoeff * powert) * cp[i]
        powert = powert * t
    return out


def horner_surface(points, u, v):
    """_math_horner_bezier_surf: ``points`` (uorder, vorder, dim); ``u`` and
    ``v`` (n, 1).  Returns (n, dim) float32."""
    uorder, vorder = points.shape[:2]
    if vorder > uorder:
        if uorder >= 2:
            # The control polygon of the curve in v: each point the curve in u
            # of a column (the same operations as horner_curve, on u).
            cp = [horner_curve(points[:, j], u, uorder) for j in range(vorder)]
            return horner_curve(cp, v, vorder)
        return horner_curve(points[0], v, vorder)
    if vorder > 1:
        cp = [horner_curve(points[i], v, vorder) for i in range(uorder)]
        return horner_curve(cp, u, uorder)
    return horner_curve(points[:, 0], u, uorder)


def de_casteljau_surface(points, u, v):
    """_math_de_casteljau_surf: the point and the partial derivatives in u and
    v (each (n, dim) float32), for GL_AUTO_NORMAL.  ``u`` and ``v`` are (n,).

    A literal transcription; Mesa runs it one component at a time, with the
    same operations for each, so here every step acts on all components at
    once (D is Mesa's scratch buffer DCN, a (n, dim) array per cell).  An
    order of 1, for which Mesa reads past its control points (the next row,
    then its scratch buffer: README's deviations), reads its one row twice
    here: the surface is constant that way, as GL 2.1 section 5.1 has it,
    and its derivative there 0.
    """
    uorder, vorder, dim = points.shape
    P = np.zeros((max(uorder, 2), max(vorder, 2), dim), np.float32)
    P[:uorder, :vorder] = points
    if vorder == 1:
        P[:uorder, 1] = points[:, 0]
    if uorder == 1:
        P[1, :] = P[0, :]
    n = len(u)
    if n == 1:
        # One point (glEvalCoord2): numpy scalars, one component at a time.
        u0, v0 = f32(u[0]), f32(v[0])
        parts = [_casteljau(lambda i, j, k=k: P[i, j, k], u0, v0, uorder, vorder)
                 for k in range(dim)]
        return tuple(np.array([[p[m] for p in parts]], np.float32) for m in range(3))
    out, du, dv = _casteljau(lambda i, j: P[i, j], u.reshape(n, 1), v.reshape(n, 1),
                             uorder, vorder)
    return _full(out, n, dim), _full(du, n, dim), _full(dv, n, dim)


def _casteljau(CN, u, v, uorder, vorder):
    """m_eval.c's steps on CN(i, j) (a component, or all of them) at (u, v)."""
    us, vs = ONE - u, ONE - v
    minorder = min(uorder, vorder)
    # (Mesa's last-step loops run over rows past the ones still in use, whose
    # results it never reads: those read zeros here.)
    D = collections.defaultdict(lambda: f32(0.0))
    if minorder < 3:
        if uorder == vorder:
            du = vs * (CN(1, 0) - CN(0, 0)) + v * (CN(1, 1) - CN(0, 1))
            dv = us * (CN(0, 1) - CN(0, 0)) + u * (CN(1, 1) - CN(1, 0))
            out = us * (vs * CN(0, 0) + v * CN(0, 1)) + u * (vs * CN(1, 0) + v * CN(1, 1))
        elif minorder == uorder:
            D[1, 0] = CN(1, 0) - CN(0, 0)
            D[0, 0] = us * CN(0, 0) + u * CN(1, 0)
            for j in range(vorder - 1):
                D[1, j + 1] = CN(1, j + 1) - CN(0, j + 1)
                D[1, j] = vs * D[1, j] + v * D[1, j + 1]
                D[0, j + 1] = us * CN(0, j + 1) + u * CN(1, j + 1)
                D[0, j] = vs * D[0, j] + v * D[0, j + 1]
            for h in range(minorder, vorder - 1):
                for j in range(vorder - h):
                    D[1, j] = vs * D[1, j] + v * D[1, j + 1]
                    D[0, j] = vs * D[0, j] + v * D[0, j + 1]
            dv = D[0, 1] - D[0, 0]
            du = vs * D[1, 0] + v * D[1, 1]
            out = vs * D[0, 0] + v * D[0, 1]
        else:  # minorder == vorder
            D[0, 1] = CN(0, 1) - CN(0, 0)
            D[0, 0] = vs * CN(0, 0) + v * CN(0, 1)
            for i in range(uorder - 1):
                D[i + 1, 1] = CN(i + 1, 1) - CN(i + 1, 0)
                D[i, 1] = us * D[i, 1] + u * D[i + 1, 1]
                D[i + 1, 0] = vs * CN(i + 1, 0) + v * CN(i + 1, 1)
                D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
            for h in range(minorder, uorder - 1):
                for i in range(uorder - h):
                    D[i, 1] = us * D[i, 1] + u * D[i + 1, 1]
                    D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
            du = D[1, 0] - D[0, 0]
            dv = us * D[0, 1] + u * D[1, 1]
            out = us * D[0, 0] + u * D[1, 0]
        return out, du, dv
    # First bilinear de Casteljau step, then the remaining ones until the
    # second last (the same in the three cases below).
    for i in range(uorder - 1):
        D[i, 0] = us * CN(i, 0) + u * CN(i + 1, 0)
        for j in range(vorder - 1):
            D[i, j + 1] = us * CN(i, j + 1) + u * CN(i + 1, j + 1)
            D[i, j] = vs * D[i, j] + v * D[i, j + 1]
    for h in range(2, minorder - 1):
        for i in range(uorder - h):
            D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
            for j in range(vorder - h):
                D[i, j + 1] = us * D[i, j + 1] + u * D[i + 1, j + 1]
                D[i, j] = vs * D[i, j] + v * D[i, j + 1]
    if uorder == vorder:
        du = vs * (D[1, 0] - D[0, 0]) + v * (D[1, 1] - D[0, 1])
        dv = us * (D[0, 1] - D[0, 0]) + u * (D[1, 1] - D[1, 0])
        out = us * (vs * D[0, 0] + v * D[0, 1]) + u * (vs * D[1, 0] + v * D[1, 1])
    elif minorder == uorder:
        D[2, 0] = D[1, 0] - D[0, 0]
        D[0, 0] = us * D[0, 0] + u * D[1, 0]
        for j in range(vorder - 1):
            D[2, j + 1] = D[1, j + 1] - D[0, j + 1]
            D[2, j] = vs * D[2, j] + v * D[2, j + 1]
            D[0, j + 1] = us * D[0, j + 1] + u * D[1, j + 1]
            D[0, j] = vs * D[0, j] + v * D[0, j + 1]
        for h in range(minorder, vorder - 1):
            for j in range(vorder - h):
                D[2, j] = vs * D[2, j] + v * D[2, j + 1]
                D[0, j] = vs * D[0, j] + v * D[0, j + 1]
        dv = D[0, 1] - D[0, 0]
        du = vs * D[2, 0] + v * D[2, 1]
        out = vs * D[0, 0] + v * D[0, 1]
    else:  # minorder == vorder
        D[0, 2] = D[0, 1] - D[0, 0]
        D[0, 0] = vs * D[0, 0] + v * D[0, 1]
        for i in range(uorder - 1):
            D[i + 1, 2] = D[i + 1, 1] - D[i + 1, 0]
            D[i, 2] = us * D[i, 2] + u * D[i + 1, 2]
            D[i + 1, 0] = vs * D[i + 1, 0] + v * D[i + 1, 1]
            D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
        for h in range(minorder, uorder - 1):
            for i in range(uorder - h):
                D[i, 2] = us * D[i, 2] + u * D[i + 1, 2]
                D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
        du = D[1, 0] - D[0, 0]
        dv = us * D[0, 2] + u * D[1, 2]
        out = us * D[0, 0] + u * D[1, 0]
    return out, du, dv


def _full(values, n, dim):
    return np.ascontiguousarray((values), np.float32)


def auto_normal(vertex, du, dv):
    """vbo_exec_do_EvalCoord2f's GL_AUTO_NORMAL: the partials made affine for
    a 4-component map, CROSS3, NORMALIZE_3FV (1.0f / sqrtf of the squared
    length; a zero normal stays zero)."""
    if vertex.shape[1] == 4:
        w = vertex[:, 3:4]
        du = du[:, :3] * w - du[:, 3:4] * vertex[:, :3]
        dv = dv[:, :3] * w - dv[:, 3:4] * vertex[:, :3]
    n0 = du[:, 1] * dv[:, 2] - du[:, 2] * dv[:, 1]
    n1 = du[:, 2] * dv[:, 0] - du[:, 0] * dv[:, 2]
    n2 = du[:, 0] * dv[:, 1] - du[:, 1] * dv[:, 0]
    length = n0 * n0 + n1 * n1 + n2 * n2
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = np.where(length != 0, ONE / np.sqrt(length), ONE).astype(np.float32)
    return np.stack([n0 * scale, n1 * scale, n2 * scale], axis=1)


# -- one point (glEvalCoord, glEvalPoint): the same steps on numpy float32 scalars -------------
# (A scalar operation costs a few dozen nanoseconds, one on a small array
# about a microsecond; the floats are the same.)
def scalar_rows(points):
    """The control points as nested lists of numpy float32 scalars [i][j][k]."""
    return [[[f32(x) for x in row] for row in column] for column in points]


def horner_curve1(cp, t, order, dim):
    """_math_horner_bezier_curve for one ``t``: ``cp[i][k]`` scalars."""
    if order < 2:
        return list(cp[0][:dim])
    bincoeff = f32(order - 1)
    s = ONE - t
    bt = bincoeff * t
    c0, c1 = cp[0], cp[1]
    out = [s * c0[k] + bt * c1[k] for k in range(dim)]
    powert = t * t
    for i in range(2, order):
        bincoeff = bincoeff * f32(order - i)
        bincoeff = bincoeff * INV_TAB[i]
        bp = bincoeff * powert
        ci = cp[i]
        out = [s * out[k] + bp * ci[k] for k in range(dim)]
        powert = powert * t
    return out


def horner_surface1(rows, u, v, uorder, vorder, dim):
    """_math_horner_bezier_surf for one (u, v); ``rows`` from scalar_rows."""
    if vorder > uorder:
        if uorder >= 2:
            cp = [horner_curve1([rows[i][j] for i in range(uorder)], u, uorder, dim)
                  for j in range(vorder)]
            return horner_curve1(cp, v, vorder, dim)
        return horner_curve1(rows[0], v, vorder, dim)
    if vorder > 1:
        cp = [horner_curve1(rows[i], v, vorder, dim) for i in range(uorder)]
        return horner_curve1(cp, u, uorder, dim)
    return horner_curve1([rows[i][0] for i in range(uorder)], u, uorder, dim)


def de_casteljau_surface1(rows, u, v, uorder, vorder, dim):
    """_math_de_casteljau_surf for one (u, v): (point, du, dv) lists."""
    zero = [f32(0.0)] * dim
    padded = [[(rows[i][j] if i < uorder and j < vorder else zero)
               for j in range(max(vorder, 2))] for i in range(max(uorder, 2))]
    parts = [_casteljau(lambda i, j, k=k: padded[i][j][k], u, v, uorder, vorder)
             for k in range(dim)]
    return tuple([p[m] for p in parts] for m in range(3))


def auto_normal1(vertex, du, dv):
    """auto_normal for one point (lists of scalars)."""
    if len(vertex) == 4:
        w = vertex[3]
        du = [du[k] * w - du[3] * vertex[k] for k in range(3)]
        dv = [dv[k] * w - dv[3] * vertex[k] for k in range(3)]
    n = [du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2],
         du[0] * dv[1] - du[1] * dv[0]]
    length = n[0] * n[0] + n[1] * n[1] + n[2] * n[2]
    if length:
        with np.errstate(divide="ignore", invalid="ignore"):
            scale = ONE / np.sqrt(length)
        n = [x * scale for x in n]
    return n
