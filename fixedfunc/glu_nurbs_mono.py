"""libGLU's nurbtess triangulation of one trimmed monotone piece
(slicer.cc Slicer::slice_new -> sampleMonoPoly.cc sampleMonoPoly), ported
in GLfloat for glu_nurbs: the fans of its primStream in libGLU's order and
its rectBlocks (the glEvalMesh2 rows evalRBArray draws).

Ported: sampleMonoPoly (its branch for a grid two lines wide or high:
triangulateConvexPoly, triangulateXYMonoTB, DBG_isConvex /
DBG_is_U_direction), sampleMonoPolyRec, findLeft/RightGridIndices (SHORTEN_GRID_LINE off),
findNeckF, findUp/DownCorners, sampleConnectedComp, sampleCompLeft/Right,
sampleLeft/RightSingleTrimEdgeRegion(Gen), sampleLeft/RightStripRecF,
sampleLeft/RightOneGridStep(NoMiddle), sampleCompTop (sampleCompTopSimple,
sampleCompTopSimpleOpt, sampleTopRightWithGridLine), sampleCompBot
(sampleCompBotSimple, sampleBotLeft/RightWithGridLine), triangulateXYMono,
stripOfFanLeft/Right, monoTriangulation2/RecGen/RecGenOpt/RecFun/Fun/Opt
(a single interior u-cusp by polygonConvert / findDiagonal_singleCuspX /
connectDiagonal_2slines), reflexChain, vertexArray's searches, gridWrap, gridBoundaryChain.
Where libGLU would go where this port does not (monoTriangulationRec,
monoPolyPart for several interior u-cusps, reads outside an array) it
raises NotImplementedError and glu_nurbs draws the piece its older,
approximate way."""
import struct

_F32 = struct.Struct("f")


def _f(x):
    return _F32.unpack(_F32.pack(x))[0]


def area(a, b, c):
    """polyUtil.cc area, every operation in GLfloat."""
    bx, by = _f(b[0] - a[0]), _f(b[1] - a[1])
    cx, cy = _f(c[0] - a[0]), _f(c[1] - a[1])
    return _f(_f(bx * cy) - _f(cx * by))


def comp_y(a, b):
    """directedLine.cc compV2InY."""
    if a[1] < b[1] or (a[1] == b[1] and a[0] < b[0]):
        return -1
    return 0 if (a[1] == b[1] and a[0] == b[0]) else 1


def comp_x(a, b):
    """directedLine.cc compV2InX."""
    if a[0] < b[0] or (a[0] == b[0] and a[1] < b[1]):
        return -1
    return 0 if (a[0] == b[0] and a[1] == b[1]) else 1


class PrimStream:
    """primitiveStream.cc: the fans, in order (each a list of (u, v))."""

    def __init__(self):
        self.fans = []
        self._cur = None

    def begin(self):
        self._cur = []

    def insert(self, p):
        self._cur.append((p[0], p[1]))

    def end(self):
        if self._cur:
            self.fans.append(self._cur)
        self._cur = None

    def triangle(self, a, b, c):
        self.fans.append([(a[0], a[1]), (b[0], b[1]), (c[0], c[1])])


# -- vertexArray (monoTriangulation.cc): a Python list of points --------------------------
def find_index_below_gen(arr, v, start, end):
    if start > end or arr[end][1] > v:
        return end + 1
    i = end - 1
    while i >= start and not arr[i][1] > v:
        i -= 1
    return i + 1


def find_index_strict_below_gen(arr, v, start, end):
    if start > end or arr[end][1] >= v:
        return end + 1
    i = end - 1
    while i >= start and not arr[i][1] >= v:
        i -= 1
    return i + 1


def find_index_first_above_equal_gen(arr, v, start, end):
    if start > end or arr[start][1] < v:
        return start - 1
    i = start
    while i <= end and not arr[i][1] <= v:
        i += 1
    if i > end:
        return end
    return i if arr[i][1] == v else i - 1


def find_index_above_gen(arr, v, start, end):
    if start > end or arr[start][1] < v:
        return start - 1
    i = start + 1
    while i <= end and not arr[i][1] < v:
        i += 1
    return i - 1


def skip_equality_from_start(arr, v, start, end):
    if arr[start][1] != v:
        return start
    i = start + 1
    while i <= end and arr[i][1] == v:
        i += 1
    return i - 1


class ReflexChain:
    """monoTriangulation.cc reflexChain."""

    def __init__(self, increasing):
        self.q = []
        self.inc = increasing

    def output_fan(self, v, ps):
        ps.begin()
        ps.insert(v)
        for p in (self.q if self.inc else self.q[::-1]):
            ps.insert(p)
        ps.end()

    def process(self, v, ps):
        q = self.q
        if len(q) <= 1:
            q.append(v)
            return
        j = len(q) - 1
        i = j
        while i >= 1:
            if self.inc:
                reflex = area(q[i - 1], q[i], v) <= 0.0
            else:
                reflex = area(v, q[i], q[i - 1]) <= 0.0
            if reflex:
                break
            i -= 1
        if i < j:
            ps.begin()
            ps.insert(v)
            for k in (range(i, j + 1) if self.inc else range(j, i - 1, -1)):
                ps.insert(q[k])
            ps.end()
        del q[i + 1:]
        q.append(v)


def _chain_run(top, bot, chain, start, stop, increasing, ps):
    r = ReflexChain(increasing)
    r.process(top, ps)
    for i in range(start, stop):
        r.process(chain[i], ps)
    r.process(bot, ps)


def mono_rec_gen(top, bot, inc, ic, ie, dec, dc, de, ps, comp=comp_y):
    """monoTriangulationRecGen (comp_y) / monoTriangulationRecFunGen."""
    while True:
        if ic > ie and dc > de:
            return
        if ic > ie:
            _chain_run(top, bot, dec, dc, de + 1, False, ps)
            return
        if dc > de:
            _chain_run(top, bot, inc, ic, ie + 1, True, ps)
            return
        if comp(inc[ic], dec[dc]) <= 0:
            r = ReflexChain(False)
            r.process(top, ps)
            i = dc
            while i <= de and comp(inc[ic], dec[i]) <= 0:
                r.process(dec[i], ps)
                i += 1
            r.output_fan(inc[ic], ps)
            top, dc = dec[i - 1], i
        else:
            r = ReflexChain(True)
            r.process(top, ps)
            i = ic
            while i <= ie and comp(inc[i], dec[dc]) > 0:
                r.process(inc[i], ps)
                i += 1
            r.output_fan(dec[dc], ps)
            top, ic = inc[i - 1], i


def mono_rec_fun(top, bot, inc, ic, dec, dc, comp, ps):
    """monoTriangulationRecFun: to the chains' ends."""
    mono_rec_gen(top, bot, inc, ic, len(inc) - 1, dec, dc, len(dec) - 1, ps, comp)


def mono_triangulation2(top, bot, chain, small, large, is_inc, ps):
    """monoTriangulation2."""
    while True:
        if small > large:
            return
        if small == large:
            if is_inc:
                ps.triangle(chain[small], bot, top)
            else:
                ps.triangle(chain[small], top, bot)
            return
        if is_inc and bot[1] == chain[large][1]:
            ps.triangle(bot, chain[large - 1], chain[large])
            large -= 1
            continue
        if not is_inc and top[1] == chain[small][1]:
            ps.triangle(top, chain[small + 1], chain[small])
            small += 1
            continue
        _chain_run(top, bot, chain, small, large + 1, is_inc, ps)
        return


# -- directedLine polygons: a list of lines, each a list of points (head first) --------------
def _is_cusp_x(poly, k):
    t = poly[k][0]
    p = poly[k - 1][0]
    n = poly[(k + 1) % len(poly)][0]
    return ((comp_x(t, p) != -1 and comp_x(t, n) != -1)
            or (comp_x(t, p) != 1 and comp_x(t, n) != 1))


def _is_reflex_x(poly, k):
    a, b, c = poly[k - 1][0], poly[k][0], poly[k][-1]
    bx, by = _f(10 * _f(b[0] - a[0])), _f(10 * _f(b[1] - a[1]))
    cx, cy = _f(10 * _f(c[0] - a[0])), _f(10 * _f(c[1] - a[1]))
    return _f(_f(bx * cy) - _f(cx * by)) < -1.0e-6


def interior_cusps_x(poly):
    """findInteriorCuspsX: the lines whose head is a reflex cusp in u."""
    return [k for k in range(len(poly)) if _is_cusp_x(poly, k) and _is_reflex_x(poly, k)]


def mono_triangulation_fun(poly, comp, ps):
    """monoTriangulationFun."""
    top = bot = 0
    for k in range(1, len(poly)):
        if comp(poly[top][0], poly[k][0]) < 0:
            top = k
        if comp(poly[bot][0], poly[k][0]) > 0:
            bot = k
    n = len(poly)
    inc = list(poly[top][1:-1])
    k = (top + 1) % n
    while k != bot:
        inc += poly[k][:-1]
        k = (k + 1) % n
    dec = []
    k = (top - 1) % n
    while k != bot:
        dec += poly[k][-2::-1]
        k = (k - 1) % n
    dec += poly[bot][-2:0:-1]
    if inc or dec:
        mono_rec_fun(poly[top][0], poly[bot][0], inc, 0, dec, 0, comp, ps)


def _single_cusp(poly, k, ps):
    """polygonConvert (two-point lines from the cusp on),
    findDiagonal_singleCuspX and connectDiagonal_2slines: the polygon cut
    along the diagonal from the cusp, each part by monoTriangulationFun in
    u; False when no diagonal is found."""
    conv = []
    for m in range(len(poly)):
        line = poly[(k + m) % len(poly)]
        conv += [[line[i], line[i + 1]] for i in range(len(line) - 1)]
    h = conv[0][0]
    minimal = comp_x(h, conv[0][-1]) == -1
    other = next((o for o in range(1, len(conv))
                  if comp_x(h, conv[o][0]) == (1 if minimal else -1)), None)
    if other is None:
        return False
    o = conv[other][0]
    mono_triangulation_fun([[o, h]] + conv[:other], comp_x, ps)
    mono_triangulation_fun([[h, o]] + conv[other:], comp_x, ps)
    return True


def mono_triangulation_opt(poly, ps):
    """monoTriangulationOpt (two or more interior cusps: by v, as libGLU)."""
    cusps = interior_cusps_x(poly)
    if not cusps:
        mono_triangulation_fun(poly, comp_x, ps)
    elif len(cusps) == 1:
        if not _single_cusp(poly, cusps[0], ps):
            mono_triangulation_fun(poly, comp_x, ps)
    else:
        mono_triangulation_fun(poly, comp_y, ps)


def _chains_poly(top, bot, inc, ic, ie, dec, dc, de):
    """The polygon monoTriangulationRecGenOpt builds of two-point lines."""
    pts = [top] + [inc[i] for i in range(ic, ie + 1)] + [bot] + \
        [dec[i] for i in range(de, dc - 1, -1)]
    return [[pts[i], pts[(i + 1) % len(pts)]] for i in range(len(pts))]


def mono_rec_gen_opt(top, bot, inc, ic, ie, dec, dc, de, ps):
    """monoTriangulationRecGenOpt (its code after the cusp test is dead)."""
    poly = _chains_poly(top, bot, inc, ic, ie, dec, dc, de)
    cusps = interior_cusps_x(poly)
    if not cusps:
        mono_triangulation_fun(poly, comp_x, ps)
    elif len(cusps) == 1:
        if not _single_cusp(poly, cusps[0], ps):
            mono_triangulation_fun(poly, comp_x, ps)
    else:
        raise NotImplementedError("monoTriangulationRecGenOpt: monoPolyPart")


# -- gridWrap.cc ---------------------------------------------------------------------------
class GridWrap:
    def __init__(self, nu, nv, umin, umax, vmin, vmax):
        self.nu, self.nv = nu, nv
        self.umin, self.umax, self.vmin, self.vmax = umin, umax, vmin, vmax
        du, dv = _f(_f(umax - umin) / (nu - 1)), _f(_f(vmax - vmin) / (nv - 1))
        self.u, x = [umin], umin
        for _ in range(1, nu):
            x = _f(x + du)
            self.u.append(x)
        self.u[-1] = umax
        self.v, x = [vmin], vmin
        for _ in range(1, nv):
            x = _f(x + dv)
            self.v.append(x)
        self.v[-1] = vmax

    def output_fan_with_point(self, v, uleft, uright, vert, ps):
        if uleft >= uright:
            return
        ps.begin()
        ps.insert(vert)
        rng = range(uleft, uright + 1) if vert[1] > self.v[v] else range(uright, uleft - 1, -1)
        for i in rng:
            ps.insert((self.u[i], self.v[v]))
        ps.end()


class GridBoundaryChain:
    def __init__(self, grid, first, n, ulines, inner):
        self.grid, self.first, self.n = grid, first, n
        self.uline, self.inner = list(ulines[:n]), list(inner[:n])
        self.vert = [(grid.u[self.uline[i]], grid.v[first - i]) for i in range(n)]

    def v_value(self, i):
        return self.vert[i][1]

    def u_value(self, i):
        return self.vert[i][0]

    def vline_index(self, i):
        return self.first - i

    def lookfor(self, v, i1, i2):
        while i1 < i2 - 1:
            mid = (i1 + i2) // 2
            if v > self.vert[mid][1]:
                i2 = mid
            else:
                i1 = mid
        return i1

    def right_end_fan(self, i, ps):
        g = self.grid
        if self.uline[i] > self.uline[i - 1]:
            ps.begin()
            ps.insert(self.vert[i - 1])
            for j in range(self.uline[i - 1], self.uline[i] + 1):
                ps.insert((g.u[j], self.v_value(i)))
            ps.end()
        elif self.uline[i] < self.uline[i - 1]:
            ps.begin()
            ps.insert(self.vert[i])
            for j in range(self.uline[i - 1], self.uline[i] - 1, -1):
                ps.insert((g.u[j], self.v_value(i - 1)))
            ps.end()

    def left_end_fan(self, i, ps):
        g = self.grid
        if self.uline[i] < self.uline[i - 1]:
            ps.begin()
            ps.insert(self.vert[i - 1])
            for j in range(self.uline[i], self.uline[i - 1] + 1):
                ps.insert((g.u[j], self.v_value(i)))
            ps.end()
        elif self.uline[i] > self.uline[i - 1]:
            ps.begin()
            ps.insert(self.vert[i])
            for j in range(self.uline[i], self.uline[i - 1] - 1, -1):
                ps.insert((g.u[j], self.v_value(i - 1)))
            ps.end()


# -- sampleMonoPoly.cc: the grid lines' intervals inside the polygon ---------------------
_ZERO = 0.00001


def find_left_grid_indices(poly, top, first, last, grid):
    """findLeftGridIndices (SHORTEN_GRID_LINE off): walking the lines from
    ``top`` forwards, each grid line's first u index inside and its inner
    index (the u the chain reaches between this line and the one above)."""
    n = len(poly)
    nu, umin, umax = grid.nu, grid.umin, grid.umax
    slop, is_horiz = 0.0, False
    k_line = top
    vtail = _f(grid.v[first] + 1.0)
    temp_max = umin
    ind, inner = [], []
    for i in range(first, last - 1, -1):
        gv = grid.v[i]
        if vtail > gv:
            while True:
                vtail = poly[k_line][-1][1]
                if not vtail > gv:
                    break
                temp_max = max(temp_max, poly[k_line][-1][0])
                k_line = (k_line + 1) % n
            head, tail = poly[k_line][0], poly[k_line][-1]
            if abs(_f(head[1] - vtail)) < _ZERO:
                is_horiz = True
            else:
                is_horiz = False
                slop = _f(_f(head[0] - tail[0]) / _f(head[1] - vtail))
        head, tail = poly[k_line][0], poly[k_line][-1]
        if is_horiz:
            uinterc = max(head[0], tail[0])
        else:
            uinterc = _f(_f(slop * _f(gv - vtail)) + tail[0])
        temp_max = max(temp_max, uinterc)
        if umin - _ZERO <= uinterc < umin:
            uinterc = umin
        if umax < uinterc <= umax + _ZERO:
            uinterc = umax
        if uinterc == umax:
            idx = nu - 1
        else:
            idx = int(_f(_f(_f(uinterc - umin) / _f(umax - umin)) * (nu - 1))) + 1
        ind.append(min(idx, nu - 1))
        inner.append(int(_f(_f(_f(temp_max - umin) / _f(umax - umin)) * (nu - 1))) + 1)
        temp_max = uinterc
    return ind, inner


def find_right_grid_indices(poly, top, first, last, grid):
    """findRightGridIndices (SHORTEN_GRID_LINE off): walking backwards."""
    import math
    n = len(poly)
    nu, umin, umax = grid.nu, grid.umin, grid.umax
    slop = 0.0
    k_line = (top - 1) % n
    vhead = poly[k_line][-1][1]
    temp_min = umax
    ind, inner = [], []
    for i in range(first, last - 1, -1):
        gv = grid.v[i]
        if vhead >= gv:
            while True:
                vhead = poly[k_line][0][1]
                if not vhead > gv:
                    break
                temp_min = min(temp_min, poly[k_line][0][0])
                k_line = (k_line - 1) % n
            while poly[k_line][0][1] == gv:
                k_line = (k_line - 1) % n
            head, tail = poly[k_line][0], poly[k_line][-1]
            slop = _f(_f(tail[0] - head[0]) / _f(tail[1] - head[1]))
        head = poly[k_line][0]
        uinterc = _f(_f(slop * _f(gv - head[1])) + head[0])
        if uinterc < umin:
            uinterc = umin
        elif uinterc > umax:
            uinterc = umax
        temp_min = min(temp_min, uinterc)
        if uinterc == umin:
            ind.append(0)
        else:
            ind.append(int(math.ceil(_f(_f(_f(uinterc - umin) / _f(umax - umin)) * (nu - 1)))) - 1)
        inner.append(int(math.ceil(_f(_f(_f(temp_min - umin) / _f(umax - umin)) * (nu - 1)))) - 1)
        temp_min = uinterc
    return ind, inner


def _edges_intersect(a, b, c, d):
    """polyDBG.cc DBG_edgesIntersectGen (the products in GLfloat)."""
    return (_f(area(a, b, c) * area(a, b, d)) < 0
            and _f(area(c, d, a) * area(c, d, b)) < 0)


def _intersect_chain(chain, start, end, a, b):
    """DBG_intersectChain."""
    return any(_edges_intersect(chain[i], chain[i + 1], a, b) for i in range(start, end - 1))


def find_down_corners(bot, left, ls, le, right, rs, re, v, uleft, uright):
    """findDownCorners: (left where, left index, right where, right index);
    where 0: the left chain, 1: the bottom vertex, 2: the right chain."""
    lgp, rgp = (uleft, v), (uright, v)
    i1 = find_index_below_gen(left, v, ls, le)
    i2 = find_index_below_gen(right, v, rs, re)
    if i2 <= re:
        i2 = skip_equality_from_start(right, v, i2, re)
    lw = li = rw = ri = 0
    if i1 > le and i2 > re:
        return 1, 0, 1, 0
    if i1 > le:
        rw, ri = 2, i2
        tmin, ti = right[i2][0], i2
        for i in range(i2 + 1, re + 1):
            if right[i][0] < tmin:
                ti, tmin = i, right[i][0]
        if _intersect_chain(right, rs, re, lgp, bot):
            lw, li = 2, i2
        elif bot[0] < tmin:
            lw = 1
        else:
            lw, li = 2, ti
        return lw, li, rw, ri
    if i2 > re:
        lw, li = 0, i1
        ti = i1
        while ti <= le and not left[ti][1] < v:
            ti += 1
        if ti > le:
            return lw, li, 1, 0
        tmax = left[ti][0]
        for i in range(ti, le + 1):
            if left[i][0] > tmax:
                ti, tmax = i, left[i][0]
        if _intersect_chain(left, ls, le, rgp, bot):
            rw, ri = 0, i1
        elif bot[0] > tmax:
            rw = 1
        else:
            rw, ri = 0, ti
        return lw, li, rw, ri
    if left[i1][1] >= right[i2][1]:
        lw, li = 0, i1
        ti, tmax = i1, left[i1][0]
        for i in range(i1 + 1, le + 1):
            if left[i][1] < right[i2][1]:
                break
            if left[i][0] > tmax:
                ti, tmax = i, left[i][0]
        if _intersect_chain(left, ls, le, rgp, right[i2]):
            rw, ri = 0, i1
        elif tmax >= right[i2][0] or tmax >= uright:
            rw, ri = 0, ti
        else:
            rw, ri = 2, i2
    else:
        rw, ri = 2, i2
        ti, tmin = i2, right[i2][0]
        for i in range(i2 + 1, re + 1):
            if right[i][1] < left[i1][1]:
                break
            if right[i][0] < tmin:
                ti, tmin = i, right[i][0]
        if _intersect_chain(right, rs, re, lgp, left[i1]):
            lw, li = 2, i2
        elif tmin <= left[i1][0] or tmin <= uleft:
            lw, li = 2, ti
        else:
            lw, li = 0, i1
    return lw, li, rw, ri


def find_up_corners(top, left, ls, le, right, rs, re, v, uleft, uright):
    """findUpCorners: as find_down_corners, 1 meaning the top vertex."""
    lgp, rgp = (uleft, v), (uright, v)
    i1 = find_index_first_above_equal_gen(left, v, ls, le)
    i2 = find_index_first_above_equal_gen(right, v, rs, re)
    if i2 >= ls:  # (sic: libGLU compares with the left chain's start)
        i2 = skip_equality_from_start(right, v, i2, re)
    lw = li = rw = ri = 0
    if i1 < ls and i2 < rs:
        return 1, 0, 1, 0
    if i1 < ls:
        rw, ri = 2, i2
        tmin, ti = right[i2][0], i2
        for i in range(i2 - 1, rs - 1, -1):
            if right[i][0] < tmin:
                tmin, ti = right[i][0], i
        if _intersect_chain(right, rs, re, lgp, top):
            lw, li = 2, i2
        elif top[0] < tmin:
            lw = 1
        else:
            lw, li = 2, ti
        return lw, li, rw, ri
    if i2 < rs:
        lw, li = 0, i1
        tmax, ti = left[i1][0], i1
        for i in range(i1 - 1, ls - 1, -1):
            if left[i][0] > tmax:
                tmax, ti = left[i][0], i
        if _intersect_chain(left, ls, le, rgp, top):
            rw, ri = 0, i1
        elif top[0] > tmax:
            rw = 1
        else:
            rw, ri = 0, ti
        return lw, li, rw, ri
    if left[i1][1] <= right[i2][1]:
        lw, li = 0, i1
        ti, tmax = i1, left[i1][0]
        for i in range(i1 - 1, ls - 1, -1):
            if left[i][1] > right[i2][1]:
                break
            if left[i][0] > tmax:
                ti, tmax = i, left[i][0]
        if _intersect_chain(left, ls, le, rgp, right[i2]):
            rw, ri = 0, i1
        elif tmax >= right[i2][0] or tmax >= uright:
            rw, ri = 0, ti
        else:
            rw, ri = 2, i2
    else:
        rw, ri = 2, i2
        ti, tmin = i2, right[i2][0]
        for i in range(i2 - 1, rs - 1, -1):
            if right[i][1] > left[i1][1]:
                break
            if right[i][0] < tmin:
                ti, tmin = i, right[i][0]
        if _intersect_chain(right, rs, re, lgp, left[i1]):
            lw, li = 2, i2
        elif tmin <= left[i1][0] or tmin <= uleft:
            lw, li = 2, ti
        else:
            lw, li = 0, i1
    return lw, li, rw, ri


def find_neck_f(left, bli, right, bri, lgc, rgc, gstart):
    """findNeckF: (neckLeft, neckRight) or None."""
    if bli >= len(left) or bri >= len(right):
        return None
    v = min(left[bli][1], right[bri][1])
    i = gstart
    while i < lgc.n:
        if lgc.v_value(i) <= v and lgc.uline[i] <= rgc.uline[i]:
            break
        i += 1
    if i == lgc.n:
        return None
    gv = lgc.v_value(i)
    bl2 = find_index_first_above_equal_gen(left, gv, bli, len(left) - 1) - 1
    br2 = find_index_first_above_equal_gen(right, gv, bri, len(right) - 1) - 1
    br2, bl2 = max(br2, bri), max(bl2, bli)
    ti, t = bli, left[bli][0]
    for i in range(bli + 1, bl2 + 1):
        if left[i][0] > t:
            t, ti = left[i][0], i
    neck_left = ti
    ti, t = bri, right[bri][0]
    for i in range(bri + 1, br2 + 1):
        if right[i][0] < t:
            t, ti = right[i][0], i
    return neck_left, ti


def _is_convex(poly):
    """polyDBG.cc DBG_isConvex."""
    n = len(poly)
    return not any(area(poly[k][0], poly[k][-1], poly[(k + 1) % n][-1]) < 0.0
                   for k in range(n))


def _is_u_direction(poly):
    """polyDBG.cc DBG_is_U_direction: more points on lines nearer u."""
    vc = uc = 0
    for line in poly:
        h, t = line[0], line[-1]
        if abs(_f(h[0] - t[0])) <= abs(_f(h[1] - t[1])):
            vc += len(line)
        else:
            uc += len(line)
    return uc > vc


def triangulate_xy_mono_tb(left, right, ps):
    """monoTriangulation.cc triangulateXYMonoTB (its first case inserts
    rightVerts[j] over and over, as libGLU does)."""
    nl, nr = len(left), len(right)
    if left[0][1] >= right[0][1]:
        i, j, top = 1, 0, left[0]
    else:
        i, j, top = 0, 1, right[0]
    while True:
        if i >= nl:
            if j < nr - 1:
                ps.begin()
                ps.insert(top)
                for _ in range(nr - 1, j - 1, -1):
                    ps.insert(right[j])
                ps.end()
            return
        if j >= nr:
            if i < nl - 1:
                ps.begin()
                ps.insert(top)
                for k in range(i, nl):
                    ps.insert(left[k])
                ps.end()
            return
        if left[i][1] >= right[j][1]:
            ps.begin()
            ps.insert(right[j])
            ps.insert(top)
            k = i
            while k < nl and not left[k][1] < right[j][1]:
                k += 1
            k -= 1
            for m in range(i, k + 1):
                ps.insert(left[m])
            ps.end()
            i, top = k + 1, left[k]
        else:
            ps.begin()
            ps.insert(left[i])
            k = j
            while k < nr and not right[k][1] <= left[i][1]:
                k += 1
            k -= 1
            for m in range(k, j - 1, -1):
                ps.insert(right[m])
            ps.insert(top)
            ps.end()
            j, top = k + 1, right[k]


def _triangulate_convex_poly(poly, ps):
    """sampleMonoPoly.cc triangulateConvexPoly (neither u nor v linear)."""
    n = len(poly)
    top = bot = 0
    for k in range(1, n):
        if comp_y(poly[top][0], poly[k][0]) < 0:
            top = k
        if comp_y(poly[bot][0], poly[k][0]) > 0:
            bot = k
    k = top
    while k != bot and not poly[k][-1][0] >= poly[k][0][0]:
        k = (k + 1) % n
    lv = k
    k = bot
    while k != top and not poly[k][-1][0] <= poly[k][0][0]:
        k = (k + 1) % n
    rv = k
    if _is_u_direction(poly):  # (triangulateConvexPolyHoriz)
        lower, upper = [], []
        k = lv
        while k != rv:
            lower += poly[k]
            k = (k + 1) % n
        k, stop = (lv - 1) % n, (rv - 1) % n
        while k != stop:
            upper += poly[k][::-1]
            k = (k - 1) % n
        triangulate_xy_mono(upper, lower, ps)
    else:  # (triangulateConvexPolyVertical)
        left, right = [], []
        k = top
        while k != bot:
            left += poly[k][1:]
            k = (k + 1) % n
        k, stop = (top - 1) % n, (bot - 1) % n
        while k != stop:
            right += poly[k][:0:-1]
            k = (k - 1) % n
        triangulate_xy_mono_tb(left, right, ps)


def sample_mono_poly(poly, grid, ps, blocks):
    """sampleMonoPoly (neither u nor v linear): the fans into ``ps``, the
    inner blocks (rectBlock: up line, low line, left and right inner
    indices) appended to ``blocks``."""
    if grid.nu == 2 or grid.nv == 2:
        if _is_convex(poly) and len(poly) >= 4:
            _triangulate_convex_poly(poly, ps)
            return
        if _is_u_direction(poly):
            cusps = interior_cusps_x(poly)
            if not cusps:
                mono_triangulation_fun(poly, comp_x, ps)
                return
            if len(cusps) == 1:
                if not _single_cusp(poly, cusps[0], ps):
                    mono_triangulation_fun(poly, comp_x, ps)
                return
    top = bot = 0
    for k in range(1, len(poly)):
        if comp_y(poly[top][0], poly[k][0]) < 0:
            top = k
        if comp_y(poly[bot][0], poly[k][0]) > 0:
            bot = k
    topv, botv = poly[top][0], poly[bot][0]
    span = _f(grid.vmax - grid.vmin)
    first = int(_f(_f(_f(topv[1] - grid.vmin) / span) * (grid.nv - 1)))
    last = int(_f(_f(_f(botv[1] - grid.vmin) / span) * (grid.nv - 1))) + 1
    li, lin = find_left_grid_indices(poly, top, first, last, grid)
    ri, rin = find_right_grid_indices(poly, top, first, last, grid)
    lgc = GridBoundaryChain(grid, first, first - last + 1, li, lin)
    rgc = GridBoundaryChain(grid, first, first - last + 1, ri, rin)
    n = len(poly)
    left = list(poly[top][1:-1])
    k = (top + 1) % n
    while k != bot:
        left += poly[k][:-1]
        k = (k + 1) % n
    right = []
    k = (top - 1) % n
    while k != bot:
        right += poly[k][-2::-1]
        k = (k - 1) % n
    right += poly[bot][-2:0:-1]
    _sample_rec(topv, botv, left, 0, right, 0, lgc, rgc, 0, ps, blocks)


def _sample_rec(topv, botv, left, ls, right, rs, lgc, rgc, gstart, ps, blocks):
    """sampleMonoPolyRec."""
    while True:
        if topv[1] <= botv[1]:
            return
        i = gstart
        while i < lgc.n and not lgc.v_value(i) < topv[1]:
            i += 1
        index1, skipped = i, 0
        while index1 < lgc.n and not lgc.uline[index1] <= rgc.uline[index1]:
            skipped += 1
            index1 += 1
        if index1 >= lgc.n:
            if skipped < 2:
                mono_rec_gen_opt(topv, botv, left, ls, len(left) - 1,
                                 right, rs, len(right) - 1, ps)
            else:
                raise NotImplementedError("monoTriangulationRec (a narrow piece)")
            return
        index2 = index1 + 1
        if index2 < lgc.n:
            while lgc.inner[index2] <= rgc.inner[index2]:
                index2 += 1
                if index2 >= lgc.n:
                    break
        index2 -= 1
        bli = find_index_strict_below_gen(left, lgc.v_value(index2), ls, len(left) - 1)
        bri = find_index_strict_below_gen(right, rgc.v_value(index2), rs, len(right) - 1)
        neck = find_neck_f(left, bli, right, bri, lgc, rgc, index2)
        nls = nrs = 0
        if neck is None:
            tbot = ntop = botv
            bli, bri = len(left) - 1, len(right) - 1
        else:
            nl, nr = neck
            if left[nl][1] <= right[nr][1]:
                tbot, bli, bri, ntop = left[nl], nl - 1, nr, right[nr]
                nls, nrs = nl, nr + 1
            else:
                tbot, bli, bri, ntop = right[nr], nl, nr - 1, left[nl]
                nls, nrs = nl + 1, nr
        up = find_up_corners(topv, left, ls, bli, right, rs, bri, lgc.v_value(index1),
                             lgc.u_value(index1), rgc.u_value(index1))
        down = find_down_corners(tbot, left, ls, bli, right, rs, bri, lgc.v_value(index2),
                                 lgc.u_value(index2), rgc.u_value(index2))
        sample_connected_comp(topv, tbot, left, ls, bli, right, rs, bri, lgc, rgc,
                              index1, index2, up, down, ps)
        blocks.append((lgc.vline_index(index1), lgc.vline_index(index2),
                       [lgc.inner[j] for j in range(index1, index2 + 1)],
                       [rgc.inner[j] for j in range(index1, index2 + 1)]))
        topv, ls, rs, gstart = ntop, nls, nrs, index2 + 1


def sample_connected_comp(topv, botv, left, ls, le, right, rs, re, lgc, rgc, g1, g2,
                          up, down, ps):
    """sampleConnectedComp (its rectBlock appended by the caller)."""
    sample_comp_left(topv, botv, left, ls, le, right, rs, re, lgc, g1, g2,
                     up[0], up[1], down[0], down[1], ps)
    sample_comp_right(topv, botv, left, ls, le, right, rs, re, rgc, g1, g2,
                      up[2], up[3], down[2], down[3], ps)
    sample_comp_top(topv, left, ls, right, rs, lgc, rgc, g1, up, ps)
    sample_comp_bot(botv, left, le, right, re, lgc, rgc, g2, down, ps)


def sample_comp_left(topv, botv, left, ls, le, right, rs, re, lgc, g1, g2,
                     ulw, uli, dlw, dli, ps):
    """sampleComp.cc sampleCompLeft."""
    mid1 = find_index_below_gen(left, lgc.v_value(g1), ls, le)
    mid2 = -1
    gm1 = gm2 = 0
    if mid1 <= le and g1 < g2 and left[mid1][1] >= lgc.v_value(g2):
        mid2 = find_index_above_gen(left, lgc.v_value(g2), mid1, le)
        gm1 = lgc.lookfor(left[mid1][1], g1, g2)
        gm2 = 1 + lgc.lookfor(left[mid2][1], gm1, g2)
    if ulw == 0:
        ctop, cls, crue = left[uli], uli + 1, -1
    elif ulw == 1:
        ctop, cls, crue = topv, ls, -1
    else:
        ctop, cls, crue = topv, ls, uli
    if dlw == 0:
        cbot, cle, crds = left[dli], dli - 1, re + 1
    elif dlw == 1:
        cbot, cle, crds = botv, le, re + 1
    else:
        cbot, cle, crds = botv, le, dli
    if mid2 >= 0:
        _left_single_gen(ctop, left[mid1], left, cls, mid1 - 1, lgc, g1, gm1,
                         right, rs, crue, 0, -1, ps)
        _left_single_gen(left[mid2], cbot, left, mid2 + 1, cle, lgc, gm2, g2,
                         right, 0, -1, crds, re, ps)
        sample_left_strip_rec_f(left, mid1, mid2, lgc, gm1, gm2, ps)
    else:
        _left_single_gen(ctop, cbot, left, cls, cle, lgc, g1, g2,
                         right, rs, crue, crds, re, ps)


def _left_single_gen(topv, botv, left, lstart, lend, gc, gb, ge, right,
                     rub, rue, rdb, rde, ps):
    """sampleLeftSingleTrimEdgeRegionGen."""
    arr = [right[i] for i in range(rub, rue + 1)]
    arr.append(gc.vert[gb])
    for i in range(gb + 1, ge + 1):
        arr.append(gc.vert[i])
        gc.left_end_fan(i, ps)
    arr += [right[i] for i in range(rdb, rde + 1)]
    mono_rec_gen(topv, botv, left, lstart, lend, arr, 0, len(arr) - 1, ps)


def _check_middle(chain, begin, end, vup, vbelow):
    for i in range(begin, end + 1):
        if vbelow < chain[i][1] < vup:
            return i
    return -1


def sample_left_strip_rec_f(left, tli, bli, gc, gs, ge, ps):
    """sampleMonoPoly.cc sampleLeftStripRecF."""
    while True:
        if tli > bli or gs >= ge:
            return
        second = gc.v_value(gs + 1)
        index1 = tli
        while left[index1][1] > second:
            index1 += 1
            if index1 > bli:
                break
        if index1 > bli:
            index1 -= 1
        elif left[index1][1] < second:
            index1 -= 1
        _left_one_grid_step(left, tli, index1, gc, gs, ps)
        if left[index1][1] == second:
            tli, gs = index1, gs + 1
            continue
        if index1 < bli:
            upper, lower = left[index1], left[index1 + 1]
            index2 = gs + 1
            while gc.v_value(index2) >= lower[1]:
                index2 += 1
                if index2 > ge:
                    break
            index2 -= 1
            _left_single(upper, lower, gc, gs + 1, index2, ps)
            tli, gs = index1 + 1, index2
            continue
        return


def _left_single(upper, lower, gc, b, e, ps):
    """sampleLeftSingleTrimEdgeRegion."""
    arr = [gc.vert[b]]
    for i in range(b + 1, e + 1):
        arr.append(gc.vert[i])
        gc.left_end_fan(i, ps)
    mono_triangulation2(upper, lower, arr, 0, e - b, False, ps)


def _left_one_grid_step(left, b, e, gc, gs, ps):
    """sampleLeftOneGridStep (its code after the polygon case is dead)."""
    if _check_middle(left, b, e, gc.v_value(gs), gc.v_value(gs + 1)) < 0:
        gc.left_end_fan(gs + 1, ps)  # (sampleLeftOneGridStepNoMiddle)
        mono_triangulation2(gc.vert[gs], gc.vert[gs + 1], left, b, e, True, ps)
        return
    g = gc.grid
    inner, upper, lower = gc.inner[gs + 1], gc.uline[gs], gc.uline[gs + 1]
    uv, lv = gc.v_value(gs), gc.v_value(gs + 1)
    poly = [[(g.u[i], uv), (g.u[i - 1], uv)] for i in range(inner, upper, -1)]
    poly.append([(g.u[upper], uv), left[b]])
    poly += [[left[i], left[i + 1]] for i in range(b, e)]
    poly.append([left[e], (g.u[lower], lv)])
    poly += [[(g.u[i], lv), (g.u[i + 1], lv)] for i in range(lower, inner)]
    poly.append([(g.u[inner], lv), (g.u[inner], uv)])
    mono_triangulation_opt(poly, ps)


def sample_comp_right(topv, botv, left, ls, le, right, rs, re, gc, g1, g2,
                      urw, uri, drw, dri, ps):
    """sampleCompRight.cc sampleCompRight."""
    mid1 = find_index_below_gen(right, gc.v_value(g1), rs, re)
    mid2 = -1
    gm1 = gm2 = 0
    if mid1 <= re and g1 < g2 and right[mid1][1] >= gc.v_value(g2):
        mid2 = find_index_above_gen(right, gc.v_value(g2), mid1, re)
        temp = right[mid1][1]
        gm1 = g1
        if gc.v_value(g1) != temp:
            while gc.v_value(gm1) > temp:
                gm1 += 1
            gm1 -= 1
        temp = right[mid2][1]
        gm2 = gm1 + 1
        while gm2 <= g2 and not gc.v_value(gm2) <= temp:
            gm2 += 1
    if urw == 2:
        ctop, crs, clue = right[uri], uri + 1, -1
    elif urw == 1:
        ctop, crs, clue = topv, rs, -1
    else:
        ctop, crs, clue = topv, rs, uri
    if drw == 2:
        cbot, cre, clds = right[dri], dri - 1, le + 1
    elif drw == 1:
        cbot, cre, clds = botv, re, le + 1
    else:
        cbot, cre, clds = botv, re, dri
    if mid2 >= 0:
        _right_single_gen(ctop, right[mid1], right, crs, mid1 - 1, gc, g1, gm1,
                          left, ls, clue, 0, -1, ps)
        _right_single_gen(right[mid2], cbot, right, mid2 + 1, cre, gc, gm2, g2,
                          left, 0, -1, clds, le, ps)
        sample_right_strip_rec_f(right, mid1, mid2, gc, gm1, gm2, ps)
    else:
        _right_single_gen(ctop, cbot, right, crs, cre, gc, g1, g2,
                          left, ls, clue, clds, le, ps)


def _right_single_gen(topv, botv, right, rstart, rend, gc, gb, ge, left,
                      lub, lue, ldb, lde, ps):
    """sampleRightSingleTrimEdgeRegionGen."""
    arr = [left[i] for i in range(lub, lue + 1)]
    arr.append(gc.vert[gb])
    for i in range(gb + 1, ge + 1):
        arr.append(gc.vert[i])
        gc.right_end_fan(i, ps)
    arr += [left[i] for i in range(ldb, lde + 1)]
    mono_rec_gen(topv, botv, arr, 0, len(arr) - 1, right, rstart, rend, ps)


def sample_right_strip_rec_f(right, tri, bri, gc, gs, ge, ps):
    """sampleCompRight.cc sampleRightStripRecF."""
    while True:
        if tri > bri or gs >= ge:
            return
        second = gc.v_value(gs + 1)
        index1 = tri
        while right[index1][1] >= second:
            index1 += 1
            if index1 > bri:
                break
        index1 -= 1
        _right_one_grid_step(right, tri, index1, gc, gs, ps)
        if right[index1][1] == second:
            tri, gs = index1, gs + 1
            continue
        if index1 < bri:
            upper, lower = right[index1], right[index1 + 1]
            index2 = gs + 1
            while gc.v_value(index2) > lower[1]:
                index2 += 1
                if index2 > ge:
                    break
            index2 -= 1
            _right_single(upper, lower, gc, gs + 1, index2, ps)
            tri, gs = index1 + 1, index2
            continue
        return


def _right_single(upper, lower, gc, b, e, ps):
    """sampleRightSingleTrimEdgeRegion."""
    arr = [gc.vert[b]]
    for i in range(b + 1, e + 1):
        arr.append(gc.vert[i])
        gc.right_end_fan(i, ps)
    mono_triangulation2(upper, lower, arr, 0, e - b, True, ps)


def _right_one_grid_step(right, b, e, gc, gs, ps):
    """sampleRightOneGridStep (its code after the polygon case is dead)."""
    if _check_middle(right, b, e, gc.v_value(gs), gc.v_value(gs + 1)) < 0:
        gc.right_end_fan(gs + 1, ps)  # (sampleRightOneGridStepNoMiddle)
        mono_triangulation2(gc.vert[gs], gc.vert[gs + 1], right, b, e, False, ps)
        return
    g = gc.grid
    inner, upper, lower = gc.inner[gs + 1], gc.uline[gs], gc.uline[gs + 1]
    uv, lv = gc.v_value(gs), gc.v_value(gs + 1)
    poly = [[(g.u[i], uv), (g.u[i - 1], uv)] for i in range(upper, inner, -1)]
    poly.append([(g.u[inner], uv), (g.u[inner], lv)])
    poly += [[(g.u[i], lv), (g.u[i + 1], lv)] for i in range(inner, lower)]
    poly.append([(g.u[lower], lv), right[e]])
    poly += [[right[i], right[i - 1]] for i in range(e, b, -1)]
    poly.append([right[b], (g.u[upper], uv)])
    mono_triangulation_opt(poly, ps)


def _at(chain, i):
    """chain[i] where libGLU reads it; outside the array (undefined in C) the
    port gives up."""
    if not 0 <= i < len(chain):
        raise NotImplementedError("libGLU reads outside a vertex array")
    return chain[i]


def triangulate_xy_mono(upper, lower, ps):
    """sampleMonoPoly.cc triangulateXYMono."""
    nu, nl = len(upper), len(lower)
    if upper[0][0] <= lower[0][0]:
        i, j, left_most = 1, 0, upper[0]
    else:
        i, j, left_most = 0, 1, lower[0]
    while True:
        if i >= nu:
            if j < nl - 1:
                ps.begin()
                ps.insert(left_most)
                for p in lower[j:]:
                    ps.insert(p)
                ps.end()
            return
        if j >= nl:
            if i < nu - 1:
                ps.begin()
                ps.insert(left_most)
                for k in range(nu - 1, i - 1, -1):
                    ps.insert(upper[k])
                ps.end()
            return
        if upper[i][0] <= lower[j][0]:
            ps.begin()
            ps.insert(lower[j])
            k = i
            while k < nu and not upper[k][0] > lower[j][0]:
                k += 1
            k -= 1
            for m in range(k, i - 1, -1):
                ps.insert(upper[m])
            ps.insert(left_most)
            ps.end()
            i, left_most = k + 1, upper[k]
        else:
            ps.begin()
            ps.insert(upper[i])
            ps.insert(left_most)
            k = j
            while k < nl and not lower[k][0] >= upper[i][0]:
                ps.insert(lower[k])
                k += 1
            ps.end()
            j, left_most = k, lower[k - 1]


def _strip_of_fan(chain, large, small, grid, vline, usmall, ularge, ps, grid_up, right):
    """stripOfFanLeft (right False) / stripOfFanRight."""
    gv = grid.v[vline]
    forward = grid_up if not right else not grid_up
    idx = range(small, large + 1) if forward else range(large, small - 1, -1)
    trim = [chain[i] for i in idx]
    gpts = [(grid.u[i], gv) for i in range(usmall, ularge + 1)]
    if grid_up:
        triangulate_xy_mono(gpts, trim, ps)
    else:
        triangulate_xy_mono(trim, gpts, ps)


def sample_comp_top(topv, left, ls, right, rs, lgc, rgc, g1, up, ps):
    """sampleCompTop.cc sampleCompTop (its NOT_REACHABLE code left out)."""
    ulw, uli, urw, uri = up
    grid = lgc.grid
    if ulw == 1 and urw == 1:
        grid.output_fan_with_point(lgc.vline_index(g1), lgc.uline[g1], rgc.uline[g1], topv, ps)
        return
    if ulw != 0:
        if ulw == 1:
            trs, ttop = rs, topv
        else:
            trs, ttop = uli + 1, right[uli]
        _top_right_with_grid_line(ttop, right, trs, uri, grid, lgc.vline_index(g1),
                                  lgc.uline[g1], rgc.uline[g1], ps)
        return
    _comp_top_simple(topv, left, ls, right, rs, lgc, rgc, g1, up, ps)


def _top_right_with_grid_line(topv, right, rstart, rend, grid, gv, lu, ru, ps):
    """sampleTopRightWithGridLine / findTopRightSegment / ...Post."""
    if rend < rstart:
        grid.output_fan_with_point(gv, lu, ru, topv, ps)
        return
    u = grid.u[ru]
    i = rend
    while i >= rstart and not right[i][0] <= u:
        i -= 1
    large, small = i, 0
    if large >= rstart:
        i = large
        while i > rstart and not right[i - 1][0] >= right[i][0]:
            i -= 1
        small = i
    if large < rend:
        ttop = right[large] if large >= rstart else topv
        mono_rec_gen_opt(ttop, (grid.u[ru], grid.v[gv]), [], 1, 0, right, large + 1, rend, ps)
    if large >= rstart:
        _strip_of_fan(right, large, small, grid, gv, lu, ru, ps, False, True)
        mono_triangulation2(topv, (grid.u[lu], grid.v[gv]), right, rstart, small, False, ps)
    else:
        grid.output_fan_with_point(gv, lu, ru, topv, ps)


def _comp_top_simple(topv, left, ls, right, rs, lgc, rgc, g1, up, ps):
    """sampleCompTopSimple."""
    ulw, uli, urw, uri = up
    grid = lgc.grid
    gv, glu, gru = lgc.vline_index(g1), lgc.uline[g1], rgc.uline[g1]
    gpts = [(grid.u[i], grid.v[gv]) for i in range(gru, glu - 1, -1)]
    ars = rs if ulw != 2 else uli + 1
    are = rs - 1 if urw != 2 else uri
    achain = [right[i] for i in range(ars, are + 1)] + gpts
    ale = ls - 1 if ulw != 0 else uli
    als = ls if urw != 0 else uri + 1
    if ulw == 0:
        atop = left[uri] if urw == 0 else topv
    elif ulw == 1:
        atop = topv
    else:
        atop = right[uli]
    abot = gpts[gru - glu]
    if _at(left, ale)[1] == abot[1]:
        _comp_top_simple_opt(grid, gv, atop, left[ale], left, als, ale - 1,
                             achain, 0, len(achain) - 1, ps)
    else:
        _comp_top_simple_opt(grid, gv, atop, abot, left, als, ale,
                             achain, 0, len(achain) - 2, ps)


def _comp_top_simple_opt(grid, gv, topv, botv, inc, ic, ie, dec, dc, de, ps):
    """sampleCompTopSimpleOpt."""
    while True:
        if gv <= 0 or de < dc or ie < ic:
            mono_rec_gen_opt(topv, botv, inc, ic, ie, dec, dc, de, ps)
            return
        if gv + 1 >= grid.nv:
            raise NotImplementedError("libGLU reads past the grid's v values")
        cur = grid.v[gv + 1]
        if cur >= topv[1]:
            mono_rec_gen_opt(topv, botv, inc, ic, ie, dec, dc, de, ps)
            return
        if inc[ie][1] <= cur and dec[de][1] < cur:
            i = ie
            while i >= ic and not inc[i][1] > cur:
                i -= 1
            i += 1
            j = de
            while j >= dc and not dec[j][1] >= cur:
                j -= 1
            j += 1
            if inc[i][1] <= dec[j][1]:
                k = j
                while k <= de and not dec[k][1] < inc[i][1]:
                    k += 1
                ti = j
                tmin = abs(_f(inc[i][0] - dec[j][0]))
                for m in range(j + 1, k):
                    d = abs(_f(inc[i][0] - dec[m][0]))
                    if d <= tmin:
                        tmin, ti = d, m
                mono_rec_gen_opt(dec[ti], botv, inc, i, ie, dec, ti + 1, de, ps)
                gv, botv, ie, de = gv + 1, inc[i], i - 1, ti
            else:
                k = i
                while k <= ie and not inc[k][1] <= dec[j][1]:
                    k += 1
                ti = i
                tmin = abs(_f(inc[i][0] - dec[j][0]))
                for m in range(i + 1, k):
                    d = abs(_f(inc[m][0] - dec[j][0]))
                    if d <= tmin:
                        tmin, ti = d, m
                mono_rec_gen_opt(inc[ti], botv, inc, ti + 1, ie, dec, j, de, ps)
                gv, botv, ie, de = gv + 1, dec[j], ti, j - 1
        else:
            gv += 1


def sample_comp_bot(botv, left, le, right, re, lgc, rgc, g, down, ps):
    """sampleCompBot.cc sampleCompBot (its NOT_REACHABLE code left out)."""
    dlw, dli, drw, dri = down
    grid = lgc.grid
    if dlw == 1 and drw == 1:
        grid.output_fan_with_point(lgc.vline_index(g), lgc.uline[g], rgc.uline[g], botv, ps)
        return
    if dlw != 0:
        if dlw == 1:
            tre, tbot = re, botv
        else:
            tre, tbot = dli - 1, right[dli]
        _bot_right_with_grid_line(tbot, right, tre, dri, grid, lgc.vline_index(g),
                                  lgc.uline[g], rgc.uline[g], ps)
        return
    if drw != 2:
        if drw == 1:
            tle, tbot = le, botv
        else:
            tle, tbot = dri - 1, left[dri]
        _bot_left_with_grid_line(tbot, left, tle, dli, grid, lgc.vline_index(g),
                                 lgc.uline[g], rgc.uline[g], ps)
        return
    _comp_bot_simple(botv, left, le, right, re, lgc, rgc, g, down, ps)


def _bot_right_with_grid_line(botv, right, rend, rcorner, grid, gv, lu, ru, ps):
    """sampleBotRightWithGridLine / findBotRightSegment / ...Post."""
    if rend < rcorner:
        grid.output_fan_with_point(gv, lu, ru, botv, ps)
        return
    u = grid.u[ru]
    i = rcorner
    while i <= rend and not right[i][0] <= u:
        i += 1
    pas, mono = i, 0
    if pas <= rend:
        i = pas
        while i < rend and not right[i + 1][0] >= right[i][0]:
            i += 1
        mono = i
    if pas > rcorner:
        tbot = right[pas] if pas <= rend else botv
        mono_triangulation2((grid.u[ru], grid.v[gv]), tbot, right, rcorner, pas - 1, False, ps)
    if pas <= rend:
        optimize = not botv[0] <= grid.u[lu]
        if optimize:
            optimize = not any(right[i][0] <= botv[0] for i in range(mono, rend + 1))
        if optimize:
            mid = lu
            while grid.u[mid] <= botv[0]:
                mid += 1
                if mid > ru:
                    break
            mid -= 1
            grid.output_fan_with_point(gv, lu, mid, botv, ps)
            _strip_of_fan(right, mono, pas, grid, gv, mid, ru, ps, True, True)
            mono_triangulation2((grid.u[mid], grid.v[gv]), botv, right, mono, rend, False, ps)
        else:
            _strip_of_fan(right, mono, pas, grid, gv, lu, ru, ps, True, True)
            mono_triangulation2((grid.u[lu], grid.v[gv]), botv, right, mono, rend, False, ps)
    else:
        grid.output_fan_with_point(gv, lu, ru, botv, ps)


def _bot_left_with_grid_line(botv, left, lend, lcorner, grid, gv, lu, ru, ps):
    """sampleBotLeftWithGridLine / findBotLeftSegment / ...Post."""
    if lend < lcorner:
        grid.output_fan_with_point(gv, lu, ru, botv, ps)
        return
    u = grid.u[lu]
    i = lcorner
    while i <= lend and not left[i][0] >= u:
        i += 1
    pas, mono = i, 0
    if pas <= lend:
        i = pas
        while i < lend and not left[i + 1][0] <= left[i][0]:
            i += 1
        mono = i
    if pas > lcorner:
        tbot = left[pas] if pas <= lend else botv
        mono_triangulation2((grid.u[lu], grid.v[gv]), tbot, left, lcorner, pas - 1, True, ps)
    if pas <= lend:
        _strip_of_fan(left, mono, pas, grid, gv, lu, ru, ps, True, False)
        mono_triangulation2((grid.u[ru], grid.v[gv]), botv, left, mono, lend, True, ps)
    else:
        grid.output_fan_with_point(gv, lu, ru, botv, ps)


def _comp_bot_simple(botv, left, le, right, re, lgc, rgc, g, down, ps):
    """sampleCompBotSimple."""
    dlw, dli, drw, dri = down
    grid = lgc.grid
    gv, glu, gru = lgc.vline_index(g), lgc.uline[g], rgc.uline[g]
    gpts = [(grid.u[i], grid.v[gv]) for i in range(gru, glu - 1, -1)]
    ale = le if drw != 0 else dri - 1
    als = le + 1 if dlw != 0 else dli
    achain = gpts + [left[i] for i in range(als, ale + 1)]
    ars = re + 1 if drw != 2 else dri
    are = re if dlw != 2 else dli - 1
    if drw == 2:
        abot = right[dli] if dlw == 2 else botv
    elif drw == 1:
        abot = botv
    else:
        abot = left[dri]
    atop = gpts[0]
    if _at(right, ars)[1] == atop[1]:
        mono_rec_gen_opt(right[ars], abot, achain, 0, len(achain) - 1, right, ars + 1, are, ps)
    else:
        mono_rec_gen_opt(atop, abot, achain, 1, len(achain) - 1, right, ars, are, ps)
