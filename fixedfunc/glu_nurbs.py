"""GLU NURBS curves and surfaces, as libGLU (SGI's libnurbs, the one Mesa ships) draws them.

libGLU turns a NURBS into Bezier segments and patches by knot insertion
(internals/tobezier.cc, in single precision), chooses the sampling from the
control points projected by the sampling matrix (curve.cc, patch.cc,
mapdescv.cc: GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE and
the object-space methods), and in GLU_NURBS_RENDERER mode draws every
segment through GL's own evaluators (interface/glcurveval.cc,
glsurfeval.cc): glMap1f/glMapGrid1f/glEvalMesh1 for a curve segment; for an
untrimmed patch its boundary as triangle fans and quad strips of
glEvalCoord2f (arctess.cc's boundary points, slicer.cc's rectangle
triangulation, glsurfeval.cc's evalUStrip/evalVStrip) and its inside as one
glMapGrid2d/glEvalMesh2.  This module makes the same GL calls with the same
GLfloat values (every float operation of the C code rounded where it
rounds), so the evaluators draw what Mesa + libGLU draw.

In GLU_NURBS_TESSELLATOR mode the same tessellation goes to the GLU_NURBS_*
callbacks instead, evaluated by libGLU's own evaluator (incurveeval.cc,
insurfeval.cc: Bernstein coefficients and sums in GLfloat, normals from the
partials when a normal callback is set), patch by patch in its order.

Trimming: a loop round the domain's edge gives the patches libGLU's edges
(exact); holes inside it get libGLU's monotone pieces, grids and inner
glEvalMesh2 rows, the ring around them ear-clipped (where libGLU runs its
sampleMonoPoly); other trims are cut cell by cell; open, unconnected or
self-intersecting loops are drawn otherwise than libGLU's odd ways.
"""
import math
import struct

import numpy as np

from . import evalgl as _evalgl
from . import gl as _gl
from .errors import Error
from .gl import _unchecked as _plain
from .constants import (
    GL_BACK as _GL_BACK, GL_EVAL_BIT as _GL_EVAL_BIT, GL_FILL as _GL_FILL, GL_FRONT as _GL_FRONT,
    GL_FRONT_AND_BACK as _GL_FRONT_AND_BACK, GL_LINE as _GL_LINE, GL_LINE_STRIP as _GL_LINE_STRIP,
    GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4, GL_MODELVIEW_MATRIX as _GL_MODELVIEW_MATRIX,
    GL_POLYGON_MODE as _GL_POLYGON_MODE, GL_PROJECTION_MATRIX as _GL_PROJECTION_MATRIX,
    GL_QUAD_STRIP as _GL_QUAD_STRIP, GL_TRIANGLE_FAN as _GL_TRIANGLE_FAN,
    GL_VIEWPORT as _GL_VIEWPORT,
)

__all__ = []

_F32 = struct.Struct("f")


def _f(x):
    """x rounded to a GLfloat (libnurbs' REAL); overflow gives infinity, as in C."""
    try:
        return _F32.unpack(_F32.pack(x))[0]
    except OverflowError:
        return math.copysign(math.inf, x)


class _GL:
    """The gl functions libGLU calls, unchecked (the evaluator ones from evalgl)."""

    def __getattr__(self, name):
        return getattr(_evalgl if name in _evalgl.__all__ else _plain, name)


gl = _GL()


class GLUError(Error):
    """PyOpenGL's OpenGL.error.GLUError: raised by its gluNurbsCurve and
    gluNurbsSurface wrappers for an order or knot vector they refuse."""


# -- glu.h ----------------------------------------------------------------------------
GLU_AUTO_LOAD_MATRIX = 100200
GLU_CULLING = 100201
GLU_SAMPLING_TOLERANCE = 100203
GLU_DISPLAY_MODE = 100204
GLU_PARAMETRIC_TOLERANCE = 100202
GLU_SAMPLING_METHOD = 100205
GLU_U_STEP = 100206
GLU_V_STEP = 100207
GLU_NURBS_MODE = GLU_NURBS_MODE_EXT = 100160
GLU_NURBS_TESSELLATOR = GLU_NURBS_TESSELLATOR_EXT = 100161
GLU_NURBS_RENDERER = GLU_NURBS_RENDERER_EXT = 100162
GLU_OBJECT_PARAMETRIC_ERROR = GLU_OBJECT_PARAMETRIC_ERROR_EXT = 100208
GLU_OBJECT_PATH_LENGTH = GLU_OBJECT_PATH_LENGTH_EXT = 100209
GLU_PATH_LENGTH = 100215
GLU_PARAMETRIC_ERROR = 100216
GLU_DOMAIN_DISTANCE = 100217
GLU_MAP1_TRIM_2 = 100210
GLU_MAP1_TRIM_3 = 100211
GLU_OUTLINE_POLYGON = 100240
GLU_OUTLINE_PATCH = 100241
GLU_NURBS_ERROR = 100103
GLU_NURBS_BEGIN = GLU_NURBS_BEGIN_EXT = 100164
GLU_NURBS_VERTEX = GLU_NURBS_VERTEX_EXT = 100165
GLU_NURBS_NORMAL = GLU_NURBS_NORMAL_EXT = 100166
GLU_NURBS_COLOR = GLU_NURBS_COLOR_EXT = 100167
GLU_NURBS_TEXTURE_COORD = GLU_NURBS_TEX_COORD_EXT = 100168
GLU_NURBS_END = GLU_NURBS_END_EXT = 100169
GLU_NURBS_BEGIN_DATA = GLU_NURBS_BEGIN_DATA_EXT = 100170
GLU_NURBS_VERTEX_DATA = GLU_NURBS_VERTEX_DATA_EXT = 100171
GLU_NURBS_NORMAL_DATA = GLU_NURBS_NORMAL_DATA_EXT = 100172
GLU_NURBS_COLOR_DATA = GLU_NURBS_COLOR_DATA_EXT = 100173
GLU_NURBS_TEXTURE_COORD_DATA = GLU_NURBS_TEX_COORD_DATA_EXT = 100174
GLU_NURBS_END_DATA = GLU_NURBS_END_DATA_EXT = 100175
for _i in range(1, 38):
    globals()[f"GLU_NURBS_ERROR{_i}"] = 100250 + _i
del _i
_GLU_INVALID_ENUM, _GLU_INVALID_VALUE, _GLU_FILL = 100900, 100901, 100012

# GL enums libGLU uses.
# (target, rational, ncoords): GLUnurbs' defineMap calls (glrenderer.cc), and
# Maplist::initialize's two trimming-curve types (N_P2D, N_P2DR).
_N_P2D, _N_P2DR = 0x8, 0xD
_MAPS = ((GL_MAP2_NORMAL, 0, 3), (GL_MAP1_NORMAL, 0, 3),
         (GL_MAP2_TEXTURE_COORD_1, 0, 1), (GL_MAP1_TEXTURE_COORD_1, 0, 1),
         (GL_MAP2_TEXTURE_COORD_2, 0, 2), (GL_MAP1_TEXTURE_COORD_2, 0, 2),
         (GL_MAP2_TEXTURE_COORD_3, 0, 3), (GL_MAP1_TEXTURE_COORD_3, 0, 3),
         (GL_MAP2_TEXTURE_COORD_4, 1, 4), (GL_MAP1_TEXTURE_COORD_4, 1, 4),
         (GL_MAP2_VERTEX_4, 1, 4), (GL_MAP1_VERTEX_4, 1, 4),
         (GL_MAP2_VERTEX_3, 0, 3), (GL_MAP1_VERTEX_3, 0, 3),
         (GL_MAP2_COLOR_4, 0, 4), (GL_MAP1_COLOR_4, 0, 4),
         (GL_MAP2_INDEX, 0, 1), (GL_MAP1_INDEX, 0, 1),
         (_N_P2D, 0, 2), (_N_P2DR, 1, 3))
# the four every property goes to
_VERTEX_MAPS = (GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4)

# nurbsconsts.h
_N_NOSAMPLING, _N_FIXEDRATE, _N_DOMAINDISTANCE = 0.0, 3.0, 2.0
_N_PARAMETRICDISTANCE, _N_PATHLENGTH, _N_SURFACEAREA = 5.0, 6.0, 7.0
_N_OBJECTSPACE_PARA, _N_OBJECTSPACE_PATH = 8.0, 9.0
_N_FILL, _N_OUTLINE_POLY, _N_OUTLINE_PATCH = 1.0, 2.0, 5.0
_MAXORDER = 24
_CULL_TRIVIAL_REJECT, _CULL_TRIVIAL_ACCEPT, _CULL_ACCEPT = 0, 1, 2
_TOLERANCE = 1.0e-5  # knotvector.h


def _identical(x, y):
    return _f(x - y) < _TOLERANCE


class _Jump(Exception):
    """libnurbs' mylongjmp: an error number that ends the current object."""

    def __init__(self, code):
        super().__init__(code)
        self.code = code


# -- Mapdesc: one range space (mapdesc.cc, mapdescv.cc) -------------------------------
class _Mapdesc:
    def __init__(self, target, rational, ncoords):
        self.type = target
        self.rational = rational
        self.ncoords = ncoords
        self.hcoords = ncoords + (0 if rational else 1)
        self.inhcoords = ncoords - (1 if rational else 0)
        self.mask = (1 << (self.inhcoords * 2)) - 1
        self.pixel_tolerance = 1.0
        self.error_tolerance = 1.0
        self.culling = 0.0
        self.sampling = _N_NOSAMPLING
        self.clampfactor = 0.0
        self.minsavings = 0.0
        self.bbox_subdividing = 0.0
        self.s_steps = self.t_steps = 0.0
        self.maxrate = self.maxsrate = self.maxtrate = 0.0
        eye = [[1.0 if i == j else 0.0 for j in range(self.hcoords)] for i in range(self.hcoords)]
        self.cmat = [row[:] for row in eye]
        self.smat = [row[:] for row in eye]

    def set_property(self, tag, value):
        value = _f(value)
        if tag == "pixel":
            self.pixel_tolerance = value
        elif tag == "error":
            self.error_tolerance = value
        elif tag == "culling":
            self.culling = value
        elif tag == "sampling":
            self.sampling = value
        elif tag == "s_steps":
            value = max(value, 0.0)
            self.s_steps = self.maxrate = self.maxsrate = value
        elif tag == "t_steps":
            value = max(value, 0.0)
            self.t_steps = self.maxtrate = value

    def set_matrix(self, which, mat):
        """setCmat/setSmat: the hcoords x hcoords corner of a 4x4 INREAL matrix."""
        n = self.hcoords
        setattr(self, which, [[_f(mat[i][j]) for j in range(n)] for i in range(n)])

    # the sampling predicates (mapdesc.h)
    def is_range_sampling(self):
        return self.sampling in (_N_PARAMETRICDISTANCE, _N_PATHLENGTH, _N_SURFACEAREA,
                                 _N_OBJECTSPACE_PARA, _N_OBJECTSPACE_PATH)

    def is_culling(self):
        return self.culling != 0.0

    def xform(self, mat, p):
        """xformRational / xformNonrational: a point into sampling or culling space."""
        n = self.hcoords
        if self.rational:
            out = []
            for j in range(n):
                acc = _f(p[0] * mat[0][j])
                for i in range(1, n):
                    acc = _f(acc + _f(p[i] * mat[i][j]))
                out.append(acc)
            return out
        m = self.inhcoords
        out = []
        for j in range(n):
            acc = _f(p[0] * mat[0][j])
            for i in range(1, m):
                acc = _f(acc + _f(p[i] * mat[i][j]))
            out.append(_f(acc + mat[m][j]))
        return out

    def clipbits(self, p):
        nc = self.inhcoords
        pw = p[nc]
        nw = -pw
        if pw == 0.0:
            return self.mask
        bits = 0
        for i in range(nc - 1, -1, -1):
            hi, lo = (1 << (2 * i + 1)), (1 << (2 * i))
            if pw > 0.0:
                if p[i] <= pw:
                    bits |= hi
                if p[i] >= nw:
                    bits |= lo
            else:
                if p[i] <= nw:
                    bits |= hi
                if p[i] >= pw:
                    bits |= lo
        return bits

    def cull_check(self, points):
        inbits, outbits = self.mask, 0
        for q in points:
            bits = self.clipbits(q)
            outbits |= bits
            inbits &= bits
            if outbits == self.mask and inbits != self.mask:
                return _CULL_ACCEPT
        if outbits != self.mask:
            return _CULL_TRIVIAL_REJECT
        if inbits == self.mask:
            return _CULL_TRIVIAL_ACCEPT
        return _CULL_ACCEPT

    def sum_pt(self, a, b, alpha, beta):
        return [_f(_f(a[i] * alpha) + _f(b[i] * beta)) for i in range(self.hcoords)]

    def subdivide(self, pts, v):
        """Mapdesc::subdivide of one row of control points at v: (lower, upper)."""
        mv = _f(1.0 - v)
        src = [list(p) for p in pts]
        lower = []
        for send in range(len(src), 0, -1):
            lower.append(list(src[0]))
            for q in range(send - 1):
                src[q] = self.sum_pt(src[q], src[q + 1], mv, v)
        return lower, src

    def project(self, pts):
        """Mapdesc::project: homogeneous to inhomogeneous; None when the
        weights change sign (the control points cross infinity)."""
        m = self.inhcoords
        sign = _sign(pts[0][m])
        out = []
        for p in pts:
            w = p[m]
            if _sign(w) != sign:
                return None
            out.append([_f(p[k] / w) if w != 0.0 else _div0(p[k]) for k in range(m)])
        return out


def _sign(x):
    return 1 if x > 0 else (-1 if x < 0.0 else 0)


def _div0(x):
    return math.nan if x == 0.0 else math.copysign(math.inf, x)


def _sqrtf(x):
    return _f(math.sqrt(x)) if x >= 0.0 else math.nan


def _partial_velocity1(md, p, partial, rng):
    """calcPartialVelocity of a curve's projected points."""
    ncols = len(p)
    m = md.inhcoords
    tmp = [list(q[:m]) for q in p]
    for t in range(partial):
        for j in range(ncols - t - 1):
            tmp[j] = [_f(tmp[j + 1][k] - tmp[j][k]) for k in range(m)]
    mags = []
    for j in range(ncols - partial):
        acc = 0.0
        for k in range(m):
            acc = _f(acc + _f(tmp[j][k] * tmp[j][k]))
        mags.append(acc)
    fac = 1.0
    invt = _f(1.0 / rng) if rng != 0.0 else _div0(1.0)
    for t in range(ncols - 1, ncols - 1 - partial, -1):
        fac = _f(fac * _f(t * invt))
    biggest = 0.0
    for v in mags:
        if v > biggest:
            biggest = v
    return _f(fac * _sqrtf(biggest))


def _partial_velocity2(md, p, spartial, tpartial, srange, trange, side):
    """calcPartialVelocity of a patch's projected points p[s][t]: (max, dist)."""
    nrows, ncols = len(p), len(p[0])
    m = md.inhcoords
    tmp = [[list(q[:m]) for q in row] for row in p]
    for r in range(spartial):
        for i in range(nrows - 1 - r):
            for j in range(ncols):
                tmp[i][j] = [_f(tmp[i + 1][j][k] - tmp[i][j][k]) for k in range(m)]
    for r in range(tpartial):
        for j in range(ncols - 1 - r):
            for i in range(nrows - spartial):
                tmp[i][j] = [_f(tmp[i][j + 1][k] - tmp[i][j][k]) for k in range(m)]
    mag = [[0.0] * ncols for _ in range(nrows)]
    biggest = 0.0
    for i in range(nrows - spartial):
        for j in range(ncols - tpartial):
            acc = 0.0
            for k in range(m):
                acc = _f(acc + _f(tmp[i][j][k] * tmp[i][j][k]))
            mag[i][j] = acc
            if acc > biggest:
                biggest = acc
    fac = 1.0
    invs = _f(1.0 / srange) if srange != 0.0 else _div0(1.0)
    invt = _f(1.0 / trange) if trange != 0.0 else _div0(1.0)
    for s in range(nrows - 1, nrows - 1 - spartial, -1):
        fac = _f(fac * _f(s * invs))
    for t in range(ncols - 1, ncols - 1 - tpartial, -1):
        fac = _f(fac * _f(t * invt))
    dist = None
    if side in (0, 1):
        d0 = d1 = 0.0
        if side == 0:
            for i in range(nrows - spartial):
                d0 = max(d0, mag[i][0]) if mag[i][0] > d0 else d0
                d1 = mag[i][ncols - tpartial - 1] if mag[i][ncols - tpartial - 1] > d1 else d1
        else:
            for j in range(ncols - tpartial):
                d0 = mag[0][j] if mag[0][j] > d0 else d0
                d1 = mag[nrows - spartial - 1][j] if mag[nrows - spartial - 1][j] > d1 else d1
        dist = (_f(fac * _sqrtf(d0)), _f(fac * _sqrtf(d1)))
    return _f(fac * _sqrtf(biggest)), dist


# -- knot insertion: tobezier.cc -------------------------------------------------------
class _Breakpt:
    __slots__ = ("value", "multi", "deficit")

    def __init__(self):
        self.value, self.multi, self.deficit = 0.0, 0, 0


class _Knotspec:
    def __init__(self, knots, order, prestride):
        self.K = knots
        self.order = order
        self.prestride = prestride
        self.next = None

    def preselect(self):
        K, order, inkend = self.K, self.order, len(self.K)
        klast = inkend - order
        kval = K[klast]
        while klast != inkend:
            if not _identical(K[klast], kval):
                break
            klast += 1
        self.klast = klast
        kfirst = order - 1
        kval = K[kfirst]
        while kfirst != inkend:
            if not _identical(K[kfirst], kval):
                break
            kfirst += 1
        self.kfirst = kfirst
        k = kfirst - 1
        while k >= 0:
            if not _identical(kval, K[k]):
                break
            k -= 1
        k += 1
        self.B = [_Breakpt() for _ in range(max(klast - kfirst + 1, 1))]
        self.B[0].multi = kfirst - k
        self.B[0].value = kval
        self.bend = 0
        self.kleft = self.kright = kfirst

    def select(self):
        self._breakpoints()
        self._knots()
        self._factors()
        self.preoffset = self.kleft - self.order
        self.postwidth = self.bend * self.order
        self.prewidth = len(self.OK) - self.order
        d = self.B[0].deficit
        self.postoffset = d - 1 if d > 1 else 0

    def _breakpoints(self):
        B, K, order = self.B, self.K, self.order
        ub = 0
        B[0].value = B[self.bend].value
        B[0].multi = B[self.bend].multi
        self.kleft = self.kright
        nfactors = 0
        while self.kright != self.klast:
            if _identical(K[self.kright], B[ub].value):
                B[ub].multi += 1
            else:
                B[ub].deficit = order - B[ub].multi
                nfactors += (B[ub].deficit * (B[ub].deficit - 1)) // 2
                ub += 1
                if ub == len(B):
                    B.append(_Breakpt())
                B[ub].value = K[self.kright]
                B[ub].multi = 1
            self.kright += 1
        B[ub].deficit = order - B[ub].multi
        nfactors += (B[ub].deficit * (B[ub].deficit - 1)) // 2
        self.bend = ub
        self.S = [0.0] * nfactors

    def _knots(self):
        start = self.kleft - self.order
        end = self.kright + self.B[self.bend].deficit
        self.OK = [self.K[i] if 0 <= i < len(self.K) else 0.0 for i in range(start, end)]

    def _factors(self):
        OK, B, order, S = self.OK, self.B, self.order, self.S
        mid = (len(OK) - 1) - order + B[self.bend].multi
        fptr = 0
        for b in range(self.bend, -1, -1):
            mid -= B[b].multi
            deficit = B[b].deficit - 1
            if deficit <= 0:
                continue
            kv = B[b].value
            kf = (mid - deficit) + (order - 1)
            kl = kf + deficit
            while kl != kf:
                kt, kh = kl, mid
                while kt != kf:
                    S[fptr] = _f(_f(kv - OK[kh]) / _f(OK[kt] - OK[kh]))
                    fptr += 1
                    kh -= 1
                    kt -= 1
                OK[kl] = kv
                kl -= 1

    def copy(self, src, inpt, out, outpt):
        inpt += self.preoffset
        for o in range(outpt, outpt + self.prewidth, self.poststride):
            if self.next is not None:
                self.next.copy(src, inpt, out, o)
            else:
                out[o:o + self.ncoords] = [_f(v) for v in src[inpt:inpt + self.ncoords]]
            inpt += self.prestride

    def transform(self, out, p):
        if self.next is not None:
            if self is self.trans:
                self.next.transform(out, p)
            elif self.istransformed:
                p += self.postoffset
                for q in range(p, p + self.postwidth, self.poststride):
                    self.next.transform(out, q)
            else:
                for q in range(p, p + self.prewidth, self.poststride):
                    self.next.transform(out, q)
        else:
            if self is self.trans:
                self.insert(out, p)
            elif self.istransformed:
                p += self.postoffset
                for q in range(p, p + self.postwidth, self.poststride):
                    self.trans.insert(out, q)
            else:
                for q in range(p, p + self.prewidth, self.poststride):
                    self.trans.insert(out, q)

    def _sum(self, out, x, y, z, a, b):
        for i in range(self.ncoords):
            out[x + i] = _f(_f(a * out[y + i]) + _f(b * out[z + i]))

    def insert(self, out, p):
        st, B, S, n = self.poststride, self.B, self.S, self.ncoords
        fptr = 0
        srcpt = p + self.prewidth - st
        dstpt = p + self.postwidth + self.postoffset - st
        pend = srcpt - st * B[self.bend].deficit
        while srcpt != pend:
            p1, p2 = srcpt, srcpt - st
            while p2 != pend:
                self._sum(out, p1, p1, p2, S[fptr], _f(1.0 - S[fptr]))
                fptr += 1
                p1, p2 = p2, p2 - st
            pend += st
        for b in range(self.bend - 1, -1, -1):
            for _ in range(B[b].multi):
                out[dstpt:dstpt + n] = out[srcpt:srcpt + n]
                dstpt -= st
                srcpt -= st
            pend = srcpt - st * B[b].deficit
            while srcpt != pend:
                out[dstpt:dstpt + n] = out[srcpt:srcpt + n]
                p1, p2 = srcpt, srcpt - st
                while p2 != pend:
                    self._sum(out, p1, p1, p2, S[fptr], _f(1.0 - S[fptr]))
                    fptr += 1
                    p1, p2 = p2, p2 - st
                pend += st
                dstpt -= st


class _Quilt:
    """Bezier segments or patches of one NURBS (quilt.cc), with its range space."""

    def __init__(self, mapdesc, kspecs, data, ncoords):
        self.mapdesc = mapdesc
        for ks in kspecs:
            ks.preselect()
            ks.select()
        stride = ncoords
        for ks in kspecs:
            ks.poststride = stride
            stride *= ks.bend * ks.order + ks.postoffset
            ks.preoffset *= ks.prestride
            ks.prewidth *= ks.poststride
            ks.postwidth *= ks.poststride
            ks.postoffset *= ks.poststride
            ks.ncoords = ncoords
        self.cpts = [0.0] * stride
        self.qspec = []
        for ks in kspecs:
            self.qspec.append({"stride": ks.poststride, "width": ks.bend, "order": ks.order,
                               "offset": ks.postoffset, "index": 0,
                               "breakpoints": [ks.B[i].value for i in range(ks.bend + 1)]})
        kspecs[0].copy(data, 0, self.cpts, 0)
        for ks in kspecs:
            ks.istransformed = 0
        for ks in kspecs:
            for k2 in kspecs:
                k2.trans = ks
            kspecs[0].transform(self.cpts, 0)
            ks.istransformed = 1

    def select(self, pta, ptb):
        for i, q in enumerate(self.qspec):
            bp = q["breakpoints"]
            for j in range(q["width"] - 1, -1, -1):
                if bp[j] <= pta[i] and ptb[i] <= bp[j + 1]:
                    break
            q["index"] = j

    def base(self):
        ps = sum(q["offset"] for q in self.qspec)
        return ps + sum(q["index"] * q["order"] * q["stride"] for q in self.qspec)

    def points(self):
        """The selected segment's (patch's) control points: [i] or [i][j]."""
        ps, n, q = self.base(), self.mapdesc.hcoords, self.qspec
        nc = self.mapdesc.ncoords
        c = self.cpts
        if len(q) == 1:
            return [c[ps + i * q[0]["stride"]:ps + i * q[0]["stride"] + nc][:n]
                    for i in range(q[0]["order"])]
        return [[c[ps + i * q[0]["stride"] + j * q[1]["stride"]:
                   ps + i * q[0]["stride"] + j * q[1]["stride"] + nc]
                 for j in range(q[1]["order"])] for i in range(q[0]["order"])]

    def download(self):
        """Quilt::download: the selected piece to the evaluator, and glEnable
        (in GLU_NURBS_TESSELLATOR mode too for a curve, outside its
        glPushAttrib: libGLU leaves that map enabled; not for a surface)."""
        _out.map(self)
        if not getattr(_out, "surface", False):
            gl.glEnable(self.mapdesc.type)

    def gl_map(self):
        """glMap1f/glMap2f of the selected piece."""
        ps, q, t = self.base(), self.qspec, self.mapdesc.type
        data = np.array(self.cpts[ps:], np.float32)
        if len(q) == 1:
            bp = q[0]["breakpoints"]
            i = q[0]["index"]
            _gl._s.map1(t, bp[i], bp[i + 1], q[0]["stride"], q[0]["order"], data)
        else:
            bs, bt = q[0]["breakpoints"], q[1]["breakpoints"]
            i, j = q[0]["index"], q[1]["index"]
            _gl._s.map2(t, bs[i], bs[i + 1], q[0]["stride"], q[0]["order"],
                        bt[j], bt[j + 1], q[1]["stride"], q[1]["order"], data)


def _validate_knots(knots, order):
    """Knotvector::validate: 0 or libGLU's error number."""
    count = len(knots)
    kindex = count - 1
    if order < 1 or order > _MAXORDER:
        return 1
    if count < 2 * order:
        return 2
    if _identical(knots[kindex - (order - 1)], knots[order - 1]):
        return 3
    for i in range(kindex):
        if knots[i] > knots[i + 1]:
            return 4
    multi = 1
    while kindex >= 1:
        if _f(knots[kindex] - knots[kindex - 1]) < _TOLERANCE:
            multi += 1
        else:
            if multi > order:
                return 5
            multi = 1
        kindex -= 1
    if multi > order:
        return 5
    return 0


def _breakpoint_list(quilts, dim):
    """Quilt::getRange: the common range and the breakpoints in it."""
    lo = quilts[0].qspec[dim]["breakpoints"][0]
    hi = quilts[0].qspec[dim]["breakpoints"][-1]
    pts = []
    for q in quilts:
        bp = q.qspec[dim]["breakpoints"]
        lo = max(lo, bp[0]) if bp[0] > lo else lo
        hi = bp[-1] if bp[-1] < hi else hi
        pts.extend(bp)
    pts = sorted(set(pts))
    return [p for p in pts if lo <= p <= hi]


# -- curves: curve.cc, curvelist.cc, curvesub.cc ---------------------------------------
class _Curve:
    def __init__(self, quilt=None, pta=0.0, ptb=0.0):
        if quilt is None:
            return
        md = self.mapdesc = quilt.mapdesc
        self.needs_sampling = md.is_range_sampling()
        self.cullval = _CULL_ACCEPT if md.is_culling() else _CULL_TRIVIAL_ACCEPT
        self.order = quilt.qspec[0]["order"]
        pts = quilt.points()
        self.spts = [md.xform(md.smat, p) for p in pts] if self.needs_sampling else None
        self.cpts = [md.xform(md.cmat, p) for p in pts] if self.cullval == _CULL_ACCEPT else None
        bp, i = quilt.qspec[0]["breakpoints"], quilt.qspec[0]["index"]
        self.range = [bp[i], bp[i + 1], _f(bp[i + 1] - bp[i])]
        # As curve.cc does: "Curve lower(*this, pta); *this = lower" keeps the
        # piece below pta, and for ptb the piece above it (the sampling of a
        # curve whose maps have different breakpoints comes from those).
        if self.range[0] != pta:
            lower = self.split(pta)
            self.__dict__.update(lower.__dict__)
        if self.range[1] != ptb:
            self.split(ptb)

    def split(self, value):
        """Curve(upper, value): returns the lower part, this becomes the upper."""
        lower = _Curve()
        lower.mapdesc, lower.needs_sampling = self.mapdesc, self.needs_sampling
        lower.order, lower.cullval = self.order, self.cullval
        d = _f(_f(value - self.range[0]) / self.range[2])
        lower.spts = lower.cpts = None
        if self.needs_sampling:
            lower.spts, self.spts = self.mapdesc.subdivide(self.spts, d)
        if self.cullval == _CULL_ACCEPT:
            lower.cpts, self.cpts = self.mapdesc.subdivide(self.cpts, d)
        lower.range = [self.range[0], value, _f(value - self.range[0])]
        self.range = [value, self.range[1], _f(self.range[1] - value)]
        return lower

    def getstepsize(self):
        md = self.mapdesc
        self.minstepsize = 0.0
        rng = self.range[2]
        if md.sampling == _N_FIXEDRATE:
            self._set(md.maxrate)
        elif md.sampling == _N_DOMAINDISTANCE:
            self._set(_f(md.maxrate * rng))
        else:
            tmp = md.project(self.spts) if self.spts is not None else None
            if tmp is None:
                self._set(md.maxrate)
                return
            t = md.pixel_tolerance
            if md.sampling == _N_PARAMETRICDISTANCE:
                d = _partial_velocity1(md, tmp, 2, rng)
                self.stepsize = _sqrtf(_f(8.0 * t / d)) if d > 0.0 else rng
                self.minstepsize = _f(rng / md.maxrate) if md.maxrate > 0.0 else 0.0
            elif md.sampling == _N_PATHLENGTH:
                d = _partial_velocity1(md, tmp, 1, rng)
                self.stepsize = _f(t / d) if d > 0.0 else rng
                self.minstepsize = _f(rng / md.maxrate) if md.maxrate > 0.0 else 0.0
            else:
                self._set(md.maxrate)

    def _set(self, most):
        self.stepsize = _f(self.range[2] / most) if most >= 1.0 else self.range[2]
        self.minstepsize = self.stepsize

    def clamp(self):
        if self.stepsize < self.minstepsize:
            self.stepsize = _f(self.mapdesc.clampfactor * self.minstepsize)

    def needs_subdivision(self):
        return self.stepsize < self.minstepsize

    def cull_check(self):
        if self.cullval == _CULL_ACCEPT:
            self.cullval = self.mapdesc.cull_check(self.cpts)
        return self.cullval


class _Curvelist:
    def __init__(self, curves, rng):
        self.curves = curves
        self.range = rng

    @classmethod
    def of(cls, quilts, pta, ptb):
        curves = [_Curve(q, pta, ptb) for q in quilts]
        curves.reverse()  # (each new Curve goes in front)
        return cls(curves, [pta, ptb, _f(ptb - pta)])

    def split(self, value):
        lower = _Curvelist([c.split(value) for c in self.curves][::-1],
                           [self.range[0], value, _f(value - self.range[0])])
        self.range = [value, self.range[1], _f(self.range[1] - value)]
        return lower

    def cull_check(self):
        for c in self.curves:
            if c.cull_check() == _CULL_TRIVIAL_REJECT:
                return _CULL_TRIVIAL_REJECT
        return _CULL_ACCEPT

    def getstepsize(self):
        self.stepsize = self.range[2]
        self.needs = False
        for c in self.curves:
            c.getstepsize()
            c.clamp()
            if c.stepsize < self.stepsize:
                self.stepsize = c.stepsize
            if c.needs_subdivision():
                self.needs = True
                break


def _sampling_split_curve(cl, subdivisions):
    if cl.cull_check() == _CULL_TRIVIAL_REJECT:
        return
    cl.getstepsize()
    if cl.needs and subdivisions > 0:
        mid = _f(_f(cl.range[0] + cl.range[1]) * 0.5)
        lower = cl.split(mid)
        _sampling_split_curve(lower, subdivisions - 1)
        _sampling_split_curve(cl, subdivisions - 1)
        return
    q = _f(cl.range[2] / cl.stepsize) if cl.stepsize != 0.0 else -math.inf
    # (long) of a quotient out of range is x86's LONG_MIN, and the GLint
    # glMapGrid1f/glEvalMesh1 get is its low 32 bits: a curve piece whose
    # clamped step came out -0.0 is drawn as one segment, as under libGLU.
    nu = 1 + (int(q) if math.isfinite(q) and abs(q) < 2.0 ** 63 else -(1 << 63))
    nu = ((nu + (1 << 31)) & 0xFFFFFFFF) - (1 << 31)
    _out.grid_mesh1(nu, cl.range[0], cl.range[1])


# -- patches: patch.cc, patchlist.cc ----------------------------------------------------
class _Patchspec:
    __slots__ = ("order", "range", "stepsize", "minstepsize", "sidestep", "needs")

    def single_step(self):
        self.stepsize = abs(self.range[2])
        self.sidestep = [self.stepsize, self.stepsize]

    def getstepsize(self, most):
        s = _f(self.range[2] / most) if most >= 1.0 else self.range[2]
        s = abs(s)
        self.stepsize = self.minstepsize = s
        self.sidestep = [s, s]


class _Patch:
    def __init__(self, quilt, pta, ptb):
        md = self.mapdesc = quilt.mapdesc
        self.cullval = _CULL_ACCEPT if md.is_culling() else _CULL_TRIVIAL_ACCEPT
        self.needs_sampling = md.is_range_sampling()
        quilt.select(pta, ptb)
        pts = quilt.points()
        self.spts = ([[md.xform(md.smat, p) for p in row] for row in pts]
                     if self.needs_sampling else None)
        self.cpts = ([[md.xform(md.cmat, p) for p in row] for row in pts]
                     if self.cullval == _CULL_ACCEPT else None)
        self.pspec = [_Patchspec(), _Patchspec()]
        for d in (0, 1):
            q = quilt.qspec[d]
            bp, i = q["breakpoints"], q["index"]
            self.pspec[d].order = q["order"]
            self.pspec[d].range = [bp[i], bp[i + 1], _f(bp[i + 1] - bp[i])]
        # patch.cc keeps the piece below pta and the one above ptb (as curve.cc).
        for d in (0, 1):
            if self.pspec[d].range[0] != pta[d]:
                self._cut(d, pta[d], keep_upper=False)
            if self.pspec[d].range[1] != ptb[d]:
                self._cut(d, ptb[d], keep_upper=True)

    def split(self, param, value):
        """Patch(upper, param, value): the piece below value; this one becomes
        the piece above."""
        lower = object.__new__(_Patch)
        lower.mapdesc, lower.cullval = self.mapdesc, self.cullval
        lower.needs_sampling = self.needs_sampling
        lower.spts, lower.cpts = self.spts, self.cpts
        lower.pspec = [_Patchspec(), _Patchspec()]
        for a, b in zip(lower.pspec, self.pspec):
            a.order, a.range = b.order, list(b.range)
        lower._cut(param, value, keep_upper=False)
        self._cut(param, value, keep_upper=True)
        return lower

    def _cut(self, param, value, keep_upper):
        ps = self.pspec[param]
        d = _f(_f(value - ps.range[0]) / ps.range[2])
        for name in ("spts", "cpts"):
            grid = getattr(self, name)
            if grid is None:
                continue
            if param == 0:
                cols = [[grid[i][j] for i in range(len(grid))] for j in range(len(grid[0]))]
                parts = [self.mapdesc.subdivide(col, d) for col in cols]
                pick = [p[1] if keep_upper else p[0] for p in parts]
                grid = [[pick[j][i] for j in range(len(pick))] for i in range(len(pick[0]))]
            else:
                grid = [(lambda p: p[1] if keep_upper else p[0])(self.mapdesc.subdivide(row, d))
                        for row in grid]
            setattr(self, name, grid)
        if keep_upper:
            ps.range = [value, ps.range[1], _f(ps.range[1] - value)]
        else:
            ps.range = [ps.range[0], value, _f(value - ps.range[0])]

    def cull_check(self):
        if self.cullval == _CULL_ACCEPT:
            self.cullval = self.mapdesc.cull_check([p for row in self.cpts for p in row])
        return self.cullval

    def getstepsize(self):
        md, s, t = self.mapdesc, self.pspec[0], self.pspec[1]
        s.minstepsize = t.minstepsize = 0.0
        s.needs = t.needs = False
        if md.sampling == _N_FIXEDRATE:
            s.getstepsize(md.maxsrate)
            t.getstepsize(md.maxtrate)
        elif md.sampling == _N_DOMAINDISTANCE:
            s.getstepsize(_f(md.maxsrate * s.range[2]))
            t.getstepsize(_f(md.maxtrate * t.range[2]))
        elif not self.needs_sampling:
            s.single_step()
            t.single_step()
        else:
            tmp = [md.project(row) for row in self.spts]
            if any(r is None for r in tmp) or not _same_sign(md, self.spts):
                s.getstepsize(md.maxsrate)
                t.getstepsize(md.maxtrate)
            else:
                self._sampled_steps(md, tmp, s, t)
        if md.minsavings != 0.0:
            savings = 1.0 / (s.stepsize * t.stepsize)
            savings -= (2.0 / (s.sidestep[0] + s.sidestep[1])) * (2.0 / (t.sidestep[0] + t.sidestep[1]))
            savings = _f(_f(savings) * s.range[2] * t.range[2])
            if savings > md.minsavings:
                s.needs = t.needs = True
        if s.stepsize < s.minstepsize:
            s.needs = True
        if t.stepsize < t.minstepsize:
            t.needs = True

    def _sampled_steps(self, md, tmp, s, t):
        t1 = md.pixel_tolerance
        s.minstepsize = _f(s.range[2] / md.maxsrate) if md.maxsrate > 0.0 else 0.0
        t.minstepsize = _f(t.range[2] / md.maxtrate) if md.maxtrate > 0.0 else 0.0
        sr, tr = s.range[2], t.range[2]
        if md.sampling in (_N_PARAMETRICDISTANCE, _N_OBJECTSPACE_PARA):
            t2 = md.error_tolerance
            ss, ssv = _partial_velocity2(md, tmp, 2, 0, sr, tr, 0)
            st, _ = _partial_velocity2(md, tmp, 1, 1, sr, tr, -1)
            tt, ttv = _partial_velocity2(md, tmp, 0, 2, sr, tr, 1)
            ss, st, tt = abs(ss), abs(st), abs(tt)
            scut = _f(2.0 * t2 / _f(sr * sr))
            tcut = _f(2.0 * t2 / _f(tr * tr))
            if ss != 0.0 and tt != 0.0:
                ttq, ssq = _sqrtf(ss), _sqrtf(tt)
                ds = _sqrtf(_f(_f(_f(4 * t2) * ttq) / _f(_f(ss * ttq) + _f(st * ssq))))
                dt = _sqrtf(_f(_f(_f(4 * t2) * ssq) / _f(_f(tt * ssq) + _f(st * ttq))))
                s.stepsize = ds if ds < sr else sr
                s.sidestep = [_sqrtf(_f(2.0 * t2 / v)) if v > scut else sr for v in ssv]
                t.stepsize = dt if dt < tr else tr
                t.sidestep = [_sqrtf(_f(2.0 * t2 / v)) if v > tcut else tr for v in ttv]
            elif ss != 0.0:
                x = _f(tr * st)
                ds = _f((_sqrtf(_f(x * x + 8.0 * t2 * ss)) - x) / ss)
                s.stepsize = ds if ds < sr else sr
                s.sidestep = [_sqrtf(_f(2.0 * t2 / v)) if v > scut else sr for v in ssv]
                t.single_step()
            elif tt != 0.0:
                x = _f(sr * st)
                dt = _f((_sqrtf(_f(x * x + 8.0 * t2 * tt)) - x) / tt)
                s.single_step()
                t.stepsize = dt if dt < tr else tr
                t.sidestep = [_sqrtf(_f(2.0 * t2 / v)) if v > tcut else tr for v in ttv]
            else:
                if 4.0 * t2 > st * sr * tr:
                    s.single_step()
                    t.single_step()
                else:
                    area = _f(4.0 * t2 / st)
                    ds = _sqrtf(_f(area * sr / tr))
                    dt = _sqrtf(_f(area * tr / sr))
                    s.stepsize = ds if ds < sr else sr
                    s.sidestep = [sr, sr]
                    t.stepsize = dt if dt < tr else tr
                    t.sidestep = [tr, tr]
        elif md.sampling in (_N_PATHLENGTH, _N_OBJECTSPACE_PATH):
            ms, msv = _partial_velocity2(md, tmp, 1, 0, sr, tr, 0)
            mt, mtv = _partial_velocity2(md, tmp, 0, 1, sr, tr, 1)
            if ms != 0.0:
                if mt != 0.0:
                    ds = _f(t1 / (2.0 * ms))
                    dt = _f(t1 / (2.0 * mt))
                    s.stepsize = ds if ds < sr else sr
                    s.sidestep = [_f(_f(1.0 * t1) / v) if _f(v * sr) > t1 else sr for v in msv]
                    t.stepsize = dt if dt < tr else tr
                    t.sidestep = [_f(_f(1.0 * t1) / v) if _f(v * tr) > t1 else tr for v in mtv]
                else:
                    s.stepsize = _f(t1 / ms) if t1 < _f(ms * sr) else sr
                    s.sidestep = [_f(t1 / v) if _f(v * sr) > t1 else sr for v in msv]
                    t.single_step()
            elif mt != 0.0:
                s.single_step()
                t.stepsize = _f(t1 / mt) if t1 < _f(mt * tr) else tr
                t.sidestep = [_f(t1 / v) if _f(v * tr) > t1 else tr for v in mtv]
            else:
                s.single_step()
                t.single_step()
        else:
            s.single_step()
            t.single_step()


def _same_sign(md, spts):
    """Mapdesc::project's test over the whole patch: one sign of w."""
    m = md.inhcoords
    sign = _sign(spts[0][0][m])
    return all(_sign(p[m]) == sign for row in spts for p in row)


class _Patchlist:
    def __init__(self, quilts, pta, ptb):
        self.patches = [_Patch(q, pta, ptb) for q in quilts][::-1]
        self.pspec = [_Patchspec(), _Patchspec()]
        for d in (0, 1):
            self.pspec[d].range = [pta[d], ptb[d], _f(ptb[d] - pta[d])]

    def cull_check(self):
        for p in self.patches:
            if p.cull_check() == _CULL_TRIVIAL_REJECT:
                return _CULL_TRIVIAL_REJECT
        return _CULL_ACCEPT

    def getstepsize(self):
        for d in (0, 1):
            ps = self.pspec[d]
            ps.stepsize = ps.range[2]
            ps.sidestep = [ps.range[2], ps.range[2]]
        for p in self.patches:
            p.getstepsize()
            if p.mapdesc.clampfactor != 0.0:
                for ps in p.pspec:
                    cf = p.mapdesc.clampfactor
                    ps.sidestep = [_f(cf * ps.minstepsize) if v < ps.minstepsize else v
                                   for v in ps.sidestep]
                    if ps.stepsize < ps.minstepsize:
                        ps.stepsize = _f(cf * ps.minstepsize)
            for d in (0, 1):
                mine, theirs = self.pspec[d], p.pspec[d]
                mine.stepsize = min(mine.stepsize, theirs.stepsize)
                mine.sidestep = [min(a, b) for a, b in zip(mine.sidestep, theirs.sidestep)]

    def orders(self):
        return self.patches[0].pspec[0].order, self.patches[0].pspec[1].order

    def split(self, param, value):
        """Patchlist(upper, param, value): the lower list (its patches in the
        reverse order, as libGLU links them); this one becomes the upper."""
        lower = object.__new__(_Patchlist)
        lower.patches = [p.split(param, value) for p in self.patches][::-1]
        lower.pspec = [_Patchspec(), _Patchspec()]
        for d in (0, 1):
            lower.pspec[d].range = list(self.pspec[d].range)
        ps = self.pspec[param]
        lower.pspec[param].range = [ps.range[0], value, _f(value - ps.range[0])]
        ps.range = [value, ps.range[1], _f(ps.range[1] - value)]
        return lower

    def needs_sampling_subdivision(self):
        """Patchlist::needsSamplingSubdivision (both directions take the s
        direction's need, as libGLU's copy does)."""
        return any(p.pspec[0].needs for p in self.patches)


# -- the boundary and the rectangle's triangulation: arctess.cc, slicer.cc, glsurfeval.cc
def _steps(large, small, rate):
    q = _f(_f(large - small) / rate) if rate != 0.0 else math.inf
    return max(1, 1 + (int(q) if math.isfinite(q) else 0))


def _pwl_up(a, b, rate):
    """pwl_bottom/pwl_right: from a up to b, the stepsize added in GLfloat."""
    n = _steps(b, a, rate)
    step = _f(_f(b - a) / n)
    out, x = [], a
    for _ in range(n):
        out.append(x)
        x = _f(x + step)
    out.append(b)
    return out


def _pwl_down(a, b, rate):
    """pwl_top/pwl_left: from a down to b (a > b), b + k*step in reverse."""
    n = _steps(a, b, rate)
    step = _f(_f(a - b) / n)
    vals = [0.0] * (n + 1)
    x = b
    for i in range(n, 0, -1):
        vals[i] = x
        x = _f(x + step)
    vals[0] = a
    return vals


class _GLSink:
    """OpenGLSurfaceEvaluator/OpenGLCurveEvaluator in GLU_NURBS_RENDERER mode:
    what they draw goes to GL."""

    @staticmethod
    def map(quilt):
        quilt.gl_map()

    @staticmethod
    def fan(points):
        gl.glBegin(_GL_TRIANGLE_FAN)
        for u, v in points:
            gl.glEvalCoord2f(u, v)
        gl.glEnd()

    @staticmethod
    def strip(points):
        gl.glBegin(_GL_QUAD_STRIP)
        for u, v in points:
            gl.glEvalCoord2f(u, v)
        gl.glEnd()

    @staticmethod
    def line(points):
        gl.glBegin(_GL_LINE_STRIP)
        for u, v in points:
            gl.glEvalCoord2f(u, v)
        gl.glEnd()

    @staticmethod
    def grid_mesh2(nu, u0, u1, nv, v0, v1, wire):
        gl.glMapGrid2d(nu, u0, u1, nv, v0, v1)
        gl.glEvalMesh2(_GL_LINE if wire else _GL_FILL, 0, nu, 0, nv)

    @staticmethod
    def grid_mesh2_runs(nu, u0, u1, nv, v0, v1, runs, wire):
        gl.glMapGrid2d(nu, u0, u1, nv, v0, v1)
        for a, b, j in runs:
            gl.glEvalMesh2(_GL_LINE if wire else _GL_FILL, a, b, j, j + 1)

    @staticmethod
    def grid_mesh1(nu, u0, u1):
        gl.glMapGrid1f(nu, u0, u1)
        gl.glEvalMesh1(_GL_LINE, 0, nu)


_out = _GLSink


class _Recorder:
    """Holds a sink's calls until it is known they are wanted."""

    def __init__(self):
        self.calls = []

    def __getattr__(self, name):
        return lambda *args: self.calls.append((name, args))

    def replay(self, sink):
        for name, args in self.calls:
            getattr(sink, name)(*args)


def _eval_ustrip(upper, v_upper, lower, v_lower):
    """glsurfeval.cc evalUStrip: fans between two rows of increasing u."""
    n_upper, n_lower = len(upper), len(lower)
    if upper[0] <= lower[0]:
        i, j = 1, 0
        left = (upper[0], v_upper)
    else:
        i, j = 0, 1
        left = (lower[0], v_lower)
    while True:
        if i >= n_upper:
            if j < n_lower - 1:
                _out.fan([left] + [(lower[k], v_lower) for k in range(j, n_lower)])
            break
        if j >= n_lower:
            if i < n_upper - 1:
                _out.fan([left] + [(upper[k], v_upper) for k in range(n_upper - 1, i - 1, -1)])
            break
        if upper[i] <= lower[j]:
            k = i
            while k < n_upper and not upper[k] > lower[j]:
                k += 1
            k -= 1
            _out.fan([(lower[j], v_lower)] + [(upper[l], v_upper) for l in range(k, i - 1, -1)]
                         + [left])
            i = k + 1
            left = (upper[k], v_upper)
        else:
            pts = [(upper[i], v_upper), left]
            k = j
            while k < n_lower:
                if lower[k] >= upper[i]:
                    break
                pts.append((lower[k], v_lower))
                k += 1
            _out.fan(pts)
            j = k
            left = (lower[j - 1], v_lower)


def _eval_vstrip(left_vals, u_left, right_vals, u_right):
    """glsurfeval.cc evalVStrip: fans between two columns of increasing v."""
    n_left, n_right = len(left_vals), len(right_vals)
    if left_vals[0] <= right_vals[0]:
        i, j = 1, 0
        bot = (u_left, left_vals[0])
    else:
        i, j = 0, 1
        bot = (u_right, right_vals[0])
    while True:
        if i >= n_left:
            if j < n_right - 1:
                _out.fan([bot] + [(u_right, right_vals[k]) for k in range(j, n_right)])
            break
        if j >= n_right:
            if i < n_left - 1:
                _out.fan([bot] + [(u_left, left_vals[k]) for k in range(n_left - 1, i - 1, -1)])
            break
        if left_vals[i] <= right_vals[j]:
            k = i
            while k < n_left and not left_vals[k] > right_vals[j]:
                k += 1
            k -= 1
            _out.fan([(u_right, right_vals[j])]
                         + [(u_left, left_vals[l]) for l in range(k, i - 1, -1)] + [bot])
            i = k + 1
            bot = (u_left, left_vals[k])
        else:
            pts = [(u_left, left_vals[i]), bot]
            k = j
            while k < n_right:
                if right_vals[k] >= left_vals[i]:
                    break
                pts.append((u_right, right_vals[k]))
                k += 1
            _out.fan(pts)
            j = k
            bot = (u_right, right_vals[j - 1])


def _triangulate_rect_aux(top, bot, left, right):
    """slicer.cc triangulateRectAux: the sides' points as (u, v) lists, each
    in its arc's direction (counterclockwise around the rectangle)."""
    fan = _out.fan
    if len(top) == 2:
        fan([top[0]] + left + bot[1:len(bot) - 1])
        fan([bot[-2]] + right)
        return
    if len(bot) == 2:
        fan([bot[0]] + right + top[1:len(top) - 1])
        fan([top[-2]] + left)
        return
    d = len(left) // 2
    fan([top[-2]] + left[:d + 1])
    fan([bot[1], top[-2]] + left[d:])
    d = len(right) // 2
    if d < len(right) - 1:
        fan([top[1]] + right[d:])
    fan([bot[-2]] + right[:d + 1] + [top[1]])
    topd_left, topd_right = len(top) - 2, 1
    botd_left, botd_right = 1, len(bot) - 2
    if len(top) < len(bot):
        delta = len(bot) - len(top)
        u = delta // 2
        botd_left = 1 + u
        botd_right = len(bot) - 2 - (delta - u)
        if botd_left > 1:
            fan([top[-2]] + bot[1:botd_left + 1])
        if botd_right < len(bot) - 2:
            fan([top[1]] + bot[botd_right:len(bot) - 1])
    elif len(top) > len(bot):
        delta = len(top) - len(bot)
        u = delta // 2
        topd_left = len(top) - 2 - u
        topd_right = 1 + delta - u
        if topd_left < len(top) - 2:
            fan([bot[1]] + top[topd_left:len(top) - 1])
        if topd_right > 1:
            fan([bot[-2]] + top[1:topd_right + 1])
    if topd_left <= topd_right:
        return
    pts = []
    j = botd_left
    for i in range(topd_left, topd_right - 1, -1):
        pts += [top[i], bot[j]]
        j += 1
    _out.strip(pts)


def _initial_sides(s0, s1, t0, t1, border):
    """A patch's four boundary arcs before tessellation: None for libGLU's
    linear "bezier" arcs (tessellated at the patch's rates), else the
    parameters along the side (a trim loop round the domain's edge keeps its
    own points, as libGLU's pwl arcs do)."""
    b = border or {}

    def side(key, lo, hi, up):
        if key not in b:
            return None
        inner = sorted(x for x in b[key] if lo < x < hi)
        return [lo] + inner + [hi] if up else [hi] + inner[::-1] + [lo]
    return {"bottom": side(("t", t0), s0, s1, True), "right": side(("s", s1), t0, t1, True),
            "top": side(("t", t1), s0, s1, False), "left": side(("s", s0), t0, t1, False)}


def _split_sides(rect, sides, order, param, mid):
    """Subdivider::split of a rectangle's bin at s or t = mid: the lower and
    upper sides (the cut arcs new "bezier" ones) and bin orders.  Where mid
    falls inside a segment of a crossing arc, arc_split emits the sliver
    between the segment and its new vertex as a triangle (the later point,
    the new one, the earlier), in the bin's order: as observed on libGLU,
    the latest cut arc first, and a patch's own arcs from the one its
    outline starts with (_outline_rect)."""
    s0, s1, t0, t1 = rect
    where = {"bottom": (True, lambda x: (x, t0)), "top": (False, lambda x: (x, t1)),
             "left": (False, lambda x: (s0, x)), "right": (True, lambda x: (s1, x))}
    crossing = ("bottom", "top") if param == 0 else ("left", "right")
    for name in order:
        if name not in crossing:
            continue
        vals = sides[name]
        if mid in vals:
            continue
        for a, b in zip(vals, vals[1:]):
            if min(a, b) < mid < max(a, b):
                pt = where[name][1]
                _out.fan([pt(b), pt(mid), pt(a)])
                break

    def below(vals, up):
        keep = [x for x in vals if x < mid]
        return keep + [mid] if up else [mid] + keep

    def above(vals, up):
        keep = [x for x in vals if x > mid]
        return [mid] + keep if up else keep + [mid]
    if param == 0:
        lower = {"bottom": below(sides["bottom"], True), "top": below(sides["top"], False),
                 "left": sides["left"], "right": None}
        upper = {"bottom": above(sides["bottom"], True), "top": above(sides["top"], False),
                 "left": None, "right": sides["right"]}
        cut_low, cut_up = "right", "left"
    else:
        lower = {"left": below(sides["left"], False), "right": below(sides["right"], True),
                 "bottom": sides["bottom"], "top": None}
        upper = {"left": above(sides["left"], False), "right": above(sides["right"], True),
                 "bottom": None, "top": sides["top"]}
        cut_low, cut_up = "top", "bottom"
    low_order = [cut_low] + [n for n in order if n != cut_low]
    up_order = [cut_up] + [n for n in order if n != cut_up]
    return lower, upper, low_order, up_order


def _sampling_split(rect, sides, pl, subdivisions, param, wire, holes,
                    order=("right", "top", "left", "bottom")):
    """Subdivider::samplingSplit of an untrimmed (or edge-trimmed) patch."""
    if pl.cull_check() == _CULL_TRIVIAL_REJECT:
        return
    pl.getstepsize()
    s0, s1, t0, t1 = rect
    s, t = pl.pspec
    sides = dict(sides)
    if sides["bottom"] is None:
        sides["bottom"] = _pwl_up(s0, s1, s.sidestep[0])
    if sides["right"] is None:
        sides["right"] = _pwl_up(t0, t1, t.sidestep[1])
    if sides["top"] is None:
        sides["top"] = _pwl_down(s1, s0, s.sidestep[1])
    if sides["left"] is None:
        sides["left"] = _pwl_down(t1, t0, t.sidestep[0])
    if pl.needs_sampling_subdivision() and subdivisions > 0:
        param = 1 - param
        ps = pl.pspec[param]
        mid = _f(_f(ps.range[0] + ps.range[1]) * 0.5)
        low_sides, up_sides, low_order, up_order = _split_sides(rect, sides, order, param, mid)
        sub = pl.split(param, mid)
        low_rect = (s0, mid, t0, t1) if param == 0 else (s0, s1, t0, mid)
        up_rect = (mid, s1, t0, t1) if param == 0 else (s0, s1, mid, t1)
        _sampling_split(low_rect, low_sides, sub, subdivisions - 1, param, wire, holes,
                        low_order)
        _sampling_split(up_rect, up_sides, pl, subdivisions - 1, param, wire, holes, up_order)
        return
    _slice_rect(rect, sides, pl, wire, holes)


def _slice_rect(rect, sides, pl, wire, holes=None):
    """Slicer::slice_new on a rectangle whose arcs are tessellated; ``holes``
    (trim loops inside) are cut from the inner grid approximately
    (_grid_with_holes)."""
    s0, s1, t0, t1 = rect
    s, t = pl.pspec
    bottom = [(u, t0) for u in sides["bottom"]]
    right = [(s1, v) for v in sides["right"]]
    top = [(u, t1) for u in sides["top"]]
    left = [(s0, v) for v in sides["left"]]
    du, dv = abs(s.stepsize), abs(t.stepsize)
    uorder, vorder = pl.orders()
    ulinear, vlinear = uorder == 2, vorder == 2
    umin, umax = min(s0, s1), max(s0, s1)
    vmin, vmax = min(t0, t1), max(t0, t1)
    if umax == umin:
        return
    num_u = 2 if du > _f(umax - umin) else 3 + int(_f(_f(umax - umin) / du))
    num_v = 2 if dv >= _f(vmax - vmin) else 2 + int(_f(_f(vmax - vmin) / dv))
    if num_u <= 2 or num_v <= 2:
        if vlinear:
            _triangulate_rect_aux(top, bottom, left, right)
        elif ulinear:
            _triangulate_rect_aux(left, right, bottom, top)
        elif len(top) + len(bottom) < len(left) + len(right):
            _triangulate_rect_aux(left, right, bottom, top)
        else:
            _triangulate_rect_aux(top, bottom, left, right)
        return
    n_u, n_v = num_u - 2, num_v - 2
    ustep = _f(_f(s1 - s0) / _f(n_u + 1))
    vstep = _f(_f(t1 - t0) / _f(n_v + 1))
    u_val, x = [], _f(s0 + ustep)
    for _ in range(n_u):
        u_val.append(x)
        x = _f(x + ustep)
    v_val, x = [], _f(t0 + vstep)
    for _ in range(n_v):
        v_val.append(x)
        x = _f(x + vstep)
    _eval_ustrip([p[0] for p in reversed(top)], t1, u_val, v_val[-1])
    _eval_ustrip(u_val, v_val[0], [p[0] for p in bottom], t0)
    _eval_vstrip([p[1] for p in reversed(left)], s0, v_val, u_val[0])
    _eval_vstrip(v_val, u_val[-1], [p[1] for p in right], s1)
    if n_u > 1 and n_v > 1:
        if holes:
            _grid_with_holes(u_val, v_val, holes, wire)
        else:
            _out.grid_mesh2(n_u - 1, u_val[0], u_val[-1], n_v - 1, v_val[-1], v_val[0], wire)


def _outline_rect(s0, s1, t0, t1, pl, upper, border=None):
    """GLU_OUTLINE_PATCH: Subdivider::outline, each boundary arc a line strip
    of its points backwards, going round the loop backwards from the bin's
    first arc: the left arc in a patch that was the upper side of its last
    split in t, the right arc in one that was the lower side (a bin is a
    stack; the order observed on libGLU, for every grid of patches tried).
    A side on a trim loop round the domain's edge keeps the loop's points."""
    s, t = pl.pspec
    sides = _initial_sides(s0, s1, t0, t1, border)
    arcs = [[(u, t0) for u in (sides["bottom"] or _pwl_up(s0, s1, s.sidestep[0]))],
            [(s1, v) for v in (sides["right"] or _pwl_up(t0, t1, t.sidestep[1]))],
            [(u, t1) for u in (sides["top"] or _pwl_down(s1, s0, s.sidestep[1]))],
            [(s0, v) for v in (sides["left"] or _pwl_down(t1, t0, t.sidestep[0]))]]
    for k in ((3, 2, 1, 0) if upper else (1, 0, 3, 2)):
        if len(arcs[k]) >= 2:
            _out.line(arcs[k][::-1])


def _upper_leaves(n):
    """Which t intervals Subdivider::splitInT reaches as the upper side of
    its last split, for n breakpoints: {interval index: True/False}."""
    sides = {}

    def walk(start, end, upper):
        if start == end:
            sides[start] = upper
            return
        i = start + (end - start) // 2
        walk(start, i, False)
        walk(i + 1, end, True)
    walk(0, n, True)
    return sides


# -- trimmed surfaces: an approximation (libGLU's slicer/sampleMonoPoly are not ported) --------
def _power_matrix(order):
    """ArcTessellator::gl_Bernstein[order - 1]: Bezier to power basis, the
    highest power first."""
    from math import comb
    d = order - 1
    return [[float(comb(d, j) * comb(d - j, (d - i) - j) * (-1) ** ((d - i) - j))
             if d - i >= j else 0.0 for j in range(order)] for i in range(order)]


def _sample_trim(quilt, rate):
    """Subdivider::tessellate of a NURBS trimming curve's Bezier arcs
    (monotonizer.cc, arctess.cc): a linear arc as the pwl sides are made, a
    curved one at size / (rate * 1/velocity) steps by Horner on its power
    coefficients, in GLfloat, its ends exact."""
    md, q = quilt.mapdesc, quilt.qspec[0]
    out = []
    for seg in range(q["width"]):
        ps = q["offset"] + seg * q["order"] * q["stride"]
        cp = [quilt.cpts[ps + i * q["stride"]:ps + i * q["stride"] + md.ncoords]
              for i in range(q["order"])]
        order = len(cp)
        pts = md.project(cp) if md.rational else [p[:2] for p in cp]
        velocity = _partial_velocity1(md, pts if pts else [p[:2] for p in cp], 1, 1.0)
        arc_step = _f(1.0 / velocity) if velocity > 1.0 else 1.0
        first = (_f(cp[0][0] / cp[0][2]), _f(cp[0][1] / cp[0][2])) if md.rational else \
            (cp[0][0], cp[0][1])
        last = (_f(cp[-1][0] / cp[-1][2]), _f(cp[-1][1] / cp[-1][2])) if md.rational else \
            (cp[-1][0], cp[-1][1])
        if order == 2:
            (a, b), (c, d) = first, last
            if a == c:
                vals = _pwl_up(b, d, rate) if b < d else _pwl_down(b, d, rate)
                out += [(a, v) for v in vals]
            elif b == d:
                vals = _pwl_up(a, c, rate) if a < c else _pwl_down(a, c, rate)
                out += [(u, b) for u in vals]
            else:
                n = max(1, max(1 + int(_f(abs(_f(c - a)) / rate)), 1 + int(_f(abs(_f(d - b)) / rate))))
                su, sv = _f(_f(c - a) / n), _f(_f(d - b) / n)
                x, y = a, b
                for _ in range(n):
                    out.append((x, y))
                    x, y = _f(x + su), _f(y + sv)
                out.append(last)
            continue
        step = _f(rate * arc_step)
        us, vs = [p[0] for p in cp], [p[1] for p in cp]
        size = max(_f(max(us) - min(us)), _f(max(vs) - min(vs)))
        n = int(_f(size / step)) if step > 0 else 1
        n = max(n, 1)
        dp = _f(1.0 / n)
        mat = _power_matrix(order)
        coords = range(3 if md.rational else 2)
        power = []
        for c in coords:
            row = []
            for i in range(order):
                acc = 0.0
                for j in range(order):
                    acc = _f(acc + _f(mat[i][j] * cp[j][c]))
                row.append(acc)
            power.append(row)
        out.append(first)
        for k in range(1, n):
            p = _f(dp * k)
            vals = []
            for row in power:
                acc = row[0]
                for i in range(1, order):
                    acc = _f(_f(acc * p) + row[i])
                vals.append(acc)
            out.append((_f(vals[0] / vals[2]), _f(vals[1] / vals[2])) if md.rational
                       else (vals[0], vals[1]))
        out.append(last)
    return out


def _trim_rate(quilts, sp, tp):
    """Quilt::findRates: the trimming curves' step, the smallest patch step
    per unit of domain (0.4 of the range to begin with)."""
    rate = [_f(0.4 * _f(sp[-1] - sp[0])), _f(0.4 * _f(tp[-1] - tp[0]))]
    for i in range(len(sp) - 1):
        for j in range(len(tp) - 1):
            pta, ptb = [sp[i], tp[j]], [sp[i + 1], tp[j + 1]]
            pl = _Patchlist(quilts, pta, ptb)
            pl.getstepsize()
            for d in (0, 1):
                edge = _f(min(abs(_f(ptb[d] - pta[d])), 1.0))
                r = _f(pl.pspec[d].stepsize / edge)
                if r < rate[d]:
                    rate[d] = r
    return min(rate)


def _trim_loops(trims, quilts, sp, tp):
    """The trimming loops as closed polylines in the domain."""
    try:
        rate = _trim_rate(quilts, sp, tp)
    except (ZeroDivisionError, IndexError):
        rate = min(_f(0.4 * (sp[-1] - sp[0])), _f(0.4 * (tp[-1] - tp[0])))
    loops = []
    for trim in trims:
        pts = []
        for curve in trim:
            seqs = curve.get("points", []) if curve["type"] == "pwl" else [
                _sample_trim(q, rate) for q in curve["quilts"]]
            for seq in seqs:
                for p in seq:
                    if not pts or pts[-1] != p:
                        pts.append(p)
        if len(pts) > 1 and pts[0] == pts[-1]:
            pts.pop()
        if len(pts) >= 3:
            loops.append(pts)
    return loops


def _border_only(loops, s0, s1, t0, t1):
    """When the one loop runs counterclockwise round the domain's edge: its
    points on each edge, keyed ("t", t) / ("s", s); else None."""
    if len(loops) != 1:
        return None
    loop = loops[0]
    if any(not (u in (s0, s1) or v in (t0, t1)) for u, v in loop):
        return None
    if not all(c in loop for c in ((s0, t0), (s1, t0), (s1, t1), (s0, t1))):
        return None
    area = sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(loop, loop[1:] + loop[:1]))
    if area <= 0:
        return None
    for a, b in zip(loop, loop[1:] + loop[:1]):  # (every edge along the domain's edge)
        if not ((a[0] == b[0] and a[0] in (s0, s1)) or (a[1] == b[1] and a[1] in (t0, t1))):
            return None
    return {("t", t0): [u for u, v in loop if v == t0], ("t", t1): [u for u, v in loop if v == t1],
            ("s", s0): [v for u, v in loop if u == s0], ("s", s1): [v for u, v in loop if u == s1]}


def _winding(loops, u, v):
    """The loops' winding number at (u, v): counterclockwise loops count +1,
    clockwise ones (holes) -1; libGLU keeps what is inside a counterclockwise
    loop and outside the clockwise ones (a lone clockwise loop trims all)."""
    w = 0
    for loop in loops:
        for (ax, ay), (bx, by) in zip(loop, loop[1:] + loop[:1]):
            if (ay > v) != (by > v):
                x = ax + (v - ay) * (bx - ax) / (by - ay)
                if x > u:
                    w += 1 if by > ay else -1
    return w


def _inside(loops, u, v):
    return _winding(loops, u, v) > 0


def _clip_segment(a, b, u0, u1, v0, v1):
    """Liang-Barsky: the part of a-b in the closed rectangle, or None."""
    t0, t1 = 0.0, 1.0
    dx, dy = b[0] - a[0], b[1] - a[1]
    for p, q in ((-dx, a[0] - u0), (dx, u1 - a[0]), (-dy, a[1] - v0), (dy, v1 - a[1])):
        if p == 0:
            if q < 0:
                return None
        else:
            r = q / p
            if p < 0:
                t0 = max(t0, r)
            else:
                t1 = min(t1, r)
    if t0 > t1:
        return None
    return (a[0] + t0 * dx, a[1] + t0 * dy), (a[0] + t1 * dx, a[1] + t1 * dy)


def _render_trimmed(s0, s1, t0, t1, pl, wire, loops):
    """A trimmed patch, approximately: slice_new's grid over the patch, its
    cells inside the trim drawn by glEvalMesh2 as libGLU draws its inner
    blocks, the cells a trimming curve crosses cut into trapezoids along
    the curve (libGLU's sampleMonoPoly triangulates those differently)."""
    s, t = pl.pspec
    du, dv = abs(s.stepsize), abs(t.stepsize)
    num_u = 2 if du > _f(s1 - s0) else 3 + int(_f(_f(s1 - s0) / du))
    num_v = 2 if dv >= _f(t1 - t0) else 2 + int(_f(_f(t1 - t0) / dv))
    us = [s0 + (s1 - s0) * i / (num_u - 1) for i in range(num_u)]
    vs = [t0 + (t1 - t0) * j / (num_v - 1) for j in range(num_v)]
    segs = [(a, b) for loop in loops for a, b in zip(loop, loop[1:] + loop[:1])]
    clean_runs = []
    for j in range(num_v - 1):
        run = None
        for i in range(num_u - 1):
            cell = (us[i], us[i + 1], vs[j], vs[j + 1])
            clipped = [c for c in (_clip_segment(a, b, *cell) for a, b in segs) if c]
            if not clipped:
                if _inside(loops, (cell[0] + cell[1]) / 2, (cell[2] + cell[3]) / 2):
                    run = [i, i + 1, j] if run is None else [run[0], i + 1, j]
                    continue
            else:
                _trapezoids(cell, clipped, loops)
            if run is not None:
                clean_runs.append(run)
                run = None
        if run is not None:
            clean_runs.append(run)
    if clean_runs:
        _out.grid_mesh2_runs(num_u - 1, s0, s1, num_v - 1, t1, t0,
                             [(a, b, num_v - 2 - j) for a, b, j in clean_runs], wire)


def _grid_with_holes(u_val, v_val, holes, wire):
    """triangulateRectCenter's grid with the holes cut out, approximately as
    libGLU's sampleMonoPoly does it: whole cells by glEvalMesh2 (the grid as
    Mesa steps it); the block of cells a hole crosses triangulated between
    its grid outline and the hole's own points (no vertex added on the
    trimming curve, so its silhouette is libGLU's chords)."""
    nu, nv = len(u_val) - 1, len(v_val) - 1
    u0, u1, v0, v1 = u_val[0], u_val[-1], v_val[-1], v_val[0]
    du, dv = _f(_f(u1 - u0) / _f(nu)), _f(_f(v1 - v0) / _f(nv))
    us = [_f(u0 + _f(i * du)) for i in range(nu + 1)]
    vs = [_f(v0 + _f(j * dv)) for j in range(nv + 1)]  # (downwards)
    blocked = set()
    holes = [h for h in holes
             if sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(h, h[1:] + h[:1])) < 0]
    for hole in holes:  # (a counterclockwise loop inside the edge's cuts nothing)
        cells = _hole_cells(hole, us, vs)
        outline = _cells_outline(cells, us, vs)
        if outline is None or not _ear_fill(outline, hole):
            for i, j in cells:  # (the fallback: trapezoids cell by cell)
                cell = (us[i], us[i + 1], vs[j + 1], vs[j])
                segs = [(a, b) for a, b in zip(hole, hole[1:] + hole[:1])]
                clipped = [c for c in (_clip_segment(a, b, *cell) for a, b in segs) if c]
                if clipped:
                    _trapezoids(cell, clipped, [hole], outside=True)
        blocked |= cells
    runs = []
    for j in range(nv):
        run = None
        for i in range(nu):
            if (i, j) not in blocked:
                run = [i, i + 1, j] if run is None else [run[0], i + 1, j]
                continue
            if run is not None:
                runs.append(tuple(run))
                run = None
        if run is not None:
            runs.append(tuple(run))
    if runs:
        _out.grid_mesh2_runs(nu, u0, u1, nv, v0, v1, runs, wire)


def _hole_cells(hole, us, vs):
    """The cells a hole touches or covers: its edges' cells and those
    between them."""
    nu, nv = len(us) - 1, len(vs) - 1
    cells = set()
    segs = list(zip(hole, hole[1:] + hole[:1]))
    for j in range(nv):
        for i in range(nu):
            cell = (us[i], us[i + 1], vs[j + 1], vs[j])
            if any(_clip_segment(a, b, *cell) for a, b in segs) or _winding(
                    [hole], (cell[0] + cell[1]) / 2, (cell[2] + cell[3]) / 2):
                cells.add((i, j))
    return cells


def _cells_outline(cells, us, vs):
    """The counterclockwise outline (grid points) of a set of cells, or None
    when it is not one simply connected block."""
    if not cells:
        return None
    edges = {}
    for i, j in cells:  # (v decreases with j: the cell's corners counterclockwise)
        corners = [(i, j + 1), (i + 1, j + 1), (i + 1, j), (i, j)]
        for a, b in zip(corners, corners[1:] + corners[:1]):
            if (b, a) in edges:
                del edges[(b, a)]
            else:
                edges[(a, b)] = True
    nxt = {}
    for a, b in edges:
        if a in nxt:
            return None
        nxt[a] = b
    start = min(nxt)
    loop, p = [start], nxt[start]
    while p != start:
        loop.append(p)
        p = nxt.get(p)
        if p is None or len(loop) > len(nxt):
            return None
    if len(loop) != len(nxt):
        return None
    return [(us[i], vs[j]) for i, j in loop]


def _area2(a, b, c):
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def _ear_fill(outer, hole):
    """Triangulate ``outer`` (counterclockwise) minus ``hole`` by a bridge and
    ear clipping; the triangles as fans of three.  False when it fails."""
    hole = list(hole)
    if sum(_area2((0, 0), a, b) for a, b in zip(hole, hole[1:] + hole[:1])) > 0:
        hole.reverse()  # (a hole goes clockwise)
    k = max(range(len(hole)), key=lambda n: (hole[n][0], -hole[n][1]))
    h = hole[k]
    best = None
    for n, o in enumerate(outer):  # (the nearest outline point that sees h)
        if o[0] < h[0]:
            continue
        seg_ok = True
        for a, b in list(zip(outer, outer[1:] + outer[:1])) + list(zip(hole, hole[1:] + hole[:1])):
            if h in (a, b) or o in (a, b):
                continue
            if _segments_cross(h, o, a, b):
                seg_ok = False
                break
        if seg_ok:
            d = (o[0] - h[0]) ** 2 + (o[1] - h[1]) ** 2
            if best is None or d < best[0]:
                best = (d, n)
    if best is None:
        return False
    n = best[1]
    poly = outer[:n + 1] + hole[k:] + hole[:k + 1] + outer[n:]
    tris = []
    guard = 0
    while len(poly) > 3 and guard < 10000:
        guard += 1
        m = len(poly)
        for i in range(m):
            a, b, c = poly[i - 1], poly[i], poly[(i + 1) % m]
            if _area2(a, b, c) <= 0:
                continue
            if any(p not in (a, b, c) and _area2(a, b, p) >= 0 and _area2(b, c, p) >= 0
                   and _area2(c, a, p) >= 0 for p in poly):
                continue
            tris.append((a, b, c))
            del poly[i]
            break
        else:
            return False
    if len(poly) == 3 and _area2(*poly) > 0:
        tris.append(tuple(poly))
    for tri in tris:
        _out.fan([(_f(u), _f(v)) for u, v in tri])
    return True


def _segments_cross(p, q, a, b):
    d1, d2 = _area2(p, q, a), _area2(p, q, b)
    d3, d4 = _area2(a, b, p), _area2(a, b, q)
    return ((d1 > 0) != (d2 > 0)) and ((d3 > 0) != (d4 > 0)) and 0 not in (d1, d2, d3, d4)


def _trapezoids(cell, clipped, loops, outside=False):
    ua, ub, va, vb = cell
    ys = sorted({va, vb} | {p[1] for c in clipped for p in c if va < p[1] < vb})
    for y0, y1 in zip(ys, ys[1:]):
        ym = (y0 + y1) / 2
        cross = []
        for (ax, ay), (bx, by) in clipped:
            if ay == by or min(ay, by) > y0 or max(ay, by) < y1:
                continue
            def x_at(y, ax=ax, ay=ay, bx=bx, by=by):
                return ax + (y - ay) * (bx - ax) / (by - ay)
            cross.append((x_at(ym), x_at(y0), x_at(y1), 1 if by > ay else -1))
        cross.sort()
        w = _winding(loops, ua, ym) + (1 if outside else 0)
        edges = [(ua, ua, ua, 0)] + cross + [(ub, ub, ub, 0)]
        for k in range(len(edges) - 1):
            if k > 0:
                w -= edges[k][3]
            if w <= 0:
                continue
            left, right = edges[k], edges[k + 1]
            if right[1] - left[1] <= 0 and right[2] - left[2] <= 0:
                continue
            _out.fan([(_f(left[1]), _f(y0)), (_f(right[1]), _f(y0)),
                      (_f(right[2]), _f(y1)), (_f(left[2]), _f(y1))])


# -- holes the libGLU way, approximately: monotone slabs, gridWrap, blocks, the ring ---------
def _ear_triangulate(outer, holes):
    """Ear clipping of ``outer`` (counterclockwise) minus clockwise ``holes``
    (each bridged to the outline in turn, rightmost first): triangles, or
    None when it fails."""
    poly = list(outer)
    for hole in sorted(holes, key=lambda h: -max(p[0] for p in h)):
        hole = list(hole)
        if sum(_area2((0, 0), a, b) for a, b in zip(hole, hole[1:] + hole[:1])) > 0:
            hole.reverse()
        k = max(range(len(hole)), key=lambda n: (hole[n][0], -hole[n][1]))
        h = hole[k]
        edges = list(zip(poly, poly[1:] + poly[:1]))
        for other in holes:
            edges += list(zip(other, other[1:] + other[:1]))
        best = None
        for n, o in enumerate(poly):
            if o[0] < h[0] or o == h:
                continue
            if any(_segments_cross(h, o, a, b) for a, b in edges
                   if h not in (a, b) and o not in (a, b)):
                continue
            d = (o[0] - h[0]) ** 2 + (o[1] - h[1]) ** 2
            if best is None or d < best[0]:
                best = (d, n)
        if best is None:
            return None
        n = best[1]
        poly = poly[:n + 1] + hole[k:] + hole[:k + 1] + poly[n:]
    tris = []
    guard = 0
    while len(poly) > 3 and guard < 20000:
        guard += 1
        m = len(poly)
        for i in range(m):
            a, b, c = poly[i - 1], poly[i], poly[(i + 1) % m]
            if _area2(a, b, c) <= 0:
                continue
            if any(p not in (a, b, c) and _area2(a, b, p) >= 0 and _area2(b, c, p) >= 0
                   and _area2(c, a, p) >= 0 for p in poly):
                continue
            tris.append((a, b, c))
            del poly[i]
            break
        else:
            return None
    if len(poly) == 3 and _area2(*poly) > 0:
        tris.append(tuple(poly))
    return tris


def _irregular_s(holes, s0, s1):
    """Subdivider::findIrregularS on the holes: the s of each vertex where a
    hole turns back in t against the region (libGLU splits the region there
    into monotone pieces)."""
    out = set()
    for loop in holes:
        m = len(loop)
        for i in range(m):
            a, b, c = loop[i - 1], loop[i], loop[(i + 1) % m]
            if b[1] == a[1] and b[1] == c[1]:
                continue
            if (b[1] <= a[1] and b[1] <= c[1]) or (b[1] >= a[1] and b[1] >= c[1]):
                if _area2(a, b, c) < 0 and s0 < b[0] < s1:
                    out.add(b[0])
    return sorted(out)


def _vert_interp(p, q, x):
    """intersect.cc vert_interp: the point at s = x between p and q, in
    GLfloat from the end with the smaller s."""
    lo, hi = (p, q) if p[0] < q[0] else (q, p)
    if lo[1] == hi[1]:
        return (x, lo[1])
    ratio = _f(_f(x - lo[0]) / _f(hi[0] - lo[0]))
    return (x, _f(lo[1] + _f(ratio * _f(hi[1] - lo[1]))))


def _clip_to_slab(poly, sa, sb):
    """Sutherland-Hodgman: the polygon's part with sa <= s <= sb."""
    def clip(pts, inside, cut):
        out = []
        for i in range(len(pts)):
            cur, prev = pts[i], pts[i - 1]
            if inside(cur):
                if not inside(prev):
                    out.append(cut(prev, cur))
                out.append(cur)
            elif inside(prev):
                out.append(cut(prev, cur))
        return out

    def at(x):
        def cut(p, q):
            return _vert_interp(p, q, x)
        return cut
    pts = clip(list(poly), lambda p: p[0] >= sa, at(sa))
    if pts:
        pts = clip(pts, lambda p: p[0] <= sb, at(sb))
    out = []
    for p in pts:
        if not out or out[-1] != p:
            out.append(p)
    while len(out) > 1 and out[0] == out[-1]:
        out.pop()
    return out


def _slab_region(sa, sb, t0, t1, sides, holes, split=(False, False), rate=None):
    """The region's outline in a slab (counterclockwise, the domain's edge
    points kept, the holes the slab lines cut merged into it) and the holes
    wholly inside it; None when a hole does not fit that pattern.  ``split``:
    whether sa / sb is a split line inside the domain (not its edge); its
    runs between the holes are then stepped as splitarcs.cc steps them
    (pwl_right / pwl_left at the t stepsize ``rate``)."""
    bottom = [(u, t0) for u in sides["bottom"] if sa < u < sb]
    top = [(u, t1) for u in sides["top"] if sa < u < sb]
    left_pts = [(sa, v) for v in sides["left"] if t0 < v < t1] if sides["left"] else []
    right_pts = [(sb, v) for v in sides["right"] if t0 < v < t1] if sides["right"] else []
    if split[0]:
        left_pts = []
    if split[1]:
        right_pts = []
    inner, on_right, on_left = [], [], []
    for hole in holes:
        piece = _clip_to_slab(hole, sa, sb)
        if len(piece) < 3:
            continue
        touch_r = [k for k, p in enumerate(piece) if p[0] == sb]
        touch_l = [k for k, p in enumerate(piece) if p[0] == sa]
        if not touch_r and not touch_l:
            inner.append(piece)
            continue
        if touch_r and touch_l:
            return None
        m = len(piece)
        keys = touch_r or touch_l
        # the piece's run along the slab line: two consecutive vertices on it
        run = [k for k in keys if (k + 1) % m in keys]
        if len(run) != 1:
            return None
        k = run[0]
        hi, lo = piece[k], piece[(k + 1) % m]  # (clockwise: down the right line)
        chain = [piece[(k + 1 + n) % m] for n in range(m)]  # lo ... hi
        (on_right if touch_r else on_left).append((lo, hi, chain))
    outline = [(sa, t0)] + sorted(bottom) + [(sb, t0)]
    cuts = sorted(on_right, key=lambda c: c[0][1])
    line = sorted(right_pts, key=lambda p: p[1])
    for lo, hi, chain in cuts:
        outline += [p for p in line if p[1] < lo[1] and p[1] > outline[-1][1]]
        outline += chain
    outline += [p for p in line if p[1] > outline[-1][1]] + [(sb, t1)]
    outline += sorted(top, reverse=True) + [(sa, t1)]
    cuts = sorted(on_left, key=lambda c: -c[0][1])
    line = sorted(left_pts, key=lambda p: -p[1])
    for lo, hi, chain in cuts:  # (on the left line the clockwise run goes up)
        lo, hi = hi, lo
        outline += [p for p in line if p[1] > lo[1] and p[1] < outline[-1][1]]
        outline += chain
    outline += [p for p in line if p[1] < outline[-1][1]]
    clean = []
    for p in outline:
        if not clean or clean[-1] != p:
            clean.append(p)
    if clean[0] == clean[-1]:
        clean.pop()
    if rate is not None and (split[0] or split[1]):
        stepped = []
        for a, b in zip(clean, clean[1:] + clean[:1]):
            stepped.append(a)
            if a[0] == b[0] and a[1] != b[1] and ((split[0] and a[0] == sa) or
                                                  (split[1] and a[0] == sb)):
                vals = _pwl_up(min(a[1], b[1]), max(a[1], b[1]), rate)[1:-1]
                stepped += [(a[0], v) for v in (vals if b[1] > a[1] else vals[::-1])]
        clean = stepped
    return clean, inner


def _point_in(poly, u, v):
    w = False
    for (ax, ay), (bx, by) in zip(poly, poly[1:] + poly[:1]):
        if (ay > v) != (by > v):
            if ax + (v - ay) * (bx - ax) / (by - ay) > u:
                w = not w
    return w


def _render_slabs(rect, sides, pl, wire, holes):
    """A patch with holes as libGLU draws it, approximately: split where the
    holes turn back (monotone pieces), in each a gridWrap grid over it, the
    cells strictly inside drawn by glEvalMesh2 rows (evalRBArray), the ring
    between them and the trimming curves by ear clipping (where libGLU's
    sampleMonoPoly makes its fans), the ring first as libGLU streams it.
    False when the holes do not fit (the caller falls back)."""
    s0, s1, t0, t1 = rect
    s, t = pl.pspec
    du, dv = abs(s.stepsize), abs(t.stepsize)
    cuts = [s0] + _irregular_s(holes, s0, s1) + [s1]
    linear = 2 in pl.orders()
    jobs = []
    for sa, sb in zip(cuts, cuts[1:]):
        split = (sa != s0, sb != s1)
        traced = _slab_loops(sa, sb, t0, t1, sides, holes, split, t.stepsize)
        if traced is not None:
            pieces = []
            for loop, breaks in traced:
                us_, vs_ = [p[0] for p in loop], [p[1] for p in loop]
                umin, umax, vmin, vmax = min(us_), max(us_), min(vs_), max(vs_)
                num_u = 2 if du > _f(umax - umin) else 3 + int(_f(_f(umax - umin) / du))
                num_v = 2 if dv >= _f(vmax - vmin) else 2 + int(_f(_f(vmax - vmin) / dv))
                got = _mono_slab(loop, split, rect, (num_u, num_v, umin, umax, vmin, vmax),
                                 wire, breaks, linear)
                if got is None:
                    break
                pieces += got
            else:
                jobs.append(pieces)
                continue
        got = _slab_region(sa, sb, t0, t1, sides, holes, split, t.stepsize)
        if got is None:
            return False
        outline, inner = got
        us_, vs_ = [p[0] for p in outline], [p[1] for p in outline]
        umin, umax, vmin, vmax = min(us_), max(us_), min(vs_), max(vs_)
        num_u = 2 if du > _f(umax - umin) else 3 + int(_f(_f(umax - umin) / du))
        num_v = 2 if dv >= _f(vmax - vmin) else 2 + int(_f(_f(vmax - vmin) / dv))
        gu, gv = _f(_f(umax - umin) / _f(num_u - 1)), _f(_f(vmax - vmin) / _f(num_v - 1))
        us, x = [umin], umin
        for _ in range(1, num_u):
            x = _f(x + gu)
            us.append(x)
        us[-1] = umax
        vs, x = [vmin], vmin
        for _ in range(1, num_v):
            x = _f(x + gv)
            vs.append(x)
        vs[-1] = vmax
        grid = (num_u - 1, umin, umax, num_v - 1, vmax, vmin)
        ported = None if inner else _mono_slab(outline, (sa != s0, sb != s1), rect,
                                               (num_u, num_v, umin, umax, vmin, vmax), wire,
                                               linear=linear)
        if ported is not None:
            jobs.append(ported)
            continue
        segs = [(a, b) for loop in [outline] + inner for a, b in zip(loop, loop[1:] + loop[:1])]

        def strictly_in(u, v):
            if not _point_in(outline, u, v) or any(_point_in(h, u, v) for h in inner):
                return False
            return not any(_clip_segment(a, b, u, u, v, v) for a, b in segs)
        inside = [[strictly_in(u, v) for u in us] for v in vs]
        cells = set()
        for j in range(num_v - 1):
            for i in range(num_u - 1):
                if (inside[j][i] and inside[j][i + 1] and inside[j + 1][i]
                        and inside[j + 1][i + 1]):
                    cell = (us[i], us[i + 1], vs[j], vs[j + 1])
                    if not any(_clip_segment(a, b, *cell) for a, b in segs
                               if not (min(a[0], b[0]) >= cell[1] or max(a[0], b[0]) <= cell[0])
                               or True) or True:
                        if not any(_crosses_open(a, b, cell) for a, b in segs):
                            cells.add((i, j))
        block_holes = []
        if cells:
            flipped = {(i, num_v - 2 - j) for i, j in cells}
            outline_cells = _cells_outline(flipped, us, vs[::-1])
            if outline_cells is None:
                return False
            block_holes = [outline_cells[::-1]]
        tris = _ear_triangulate(outline, inner + block_holes)
        if tris is None:
            return False
        rows = {}
        for i, j in cells:
            rows.setdefault(num_v - 2 - j, []).append(i)
        runs = []
        for row in sorted(rows):
            idx = sorted(rows[row])
            start = prev = idx[0]
            for i in idx[1:] + [None]:
                if i is not None and i == prev + 1:
                    prev = i
                    continue
                runs.append((start, prev + 1, row))
                if i is not None:
                    start = prev = i
        calls = [("fan", ([(_f(u), _f(v)) for u, v in tri],)) for tri in tris]
        if runs:
            calls.append(("grid_mesh2_runs", (*grid, runs, wire)))
        jobs.append(calls)
    for item in _split_order(cuts[1:-1], sides, holes, t0, t1):
        if item[0] == "fan":
            _out.fan(item[1])
            continue
        for name, args in jobs[item[1]]:
            getattr(_out, name)(*args)
    return True


def _slab_loops(sa, sb, t0, t1, sides, holes, split, rate):
    """The region between two split lines as libGLU's bin holds it: each
    loop counterclockwise (the holes' edges clipped to the slab, an edge
    along a slab line kept on the side it bounds, the free stretches of the
    lines between the points the holes touch, each stepped as splitarcs.cc
    steps a split arc, the domain's edges with their own points), traced
    face by face; with the points where one arc ends on a line (where
    libGLU's arcs, not a line's points, meet).  In libGLU's order as far as
    seen (the highest loop first); None when it does not come out."""
    if not (sa < sb and t0 < t1):
        return None
    edges = []
    if sides is not None:
        bottom = [(sa, t0)] + [(u, t0) for u in sorted(sides["bottom"]) if sa < u < sb] + \
            [(sb, t0)]
        top = [(sb, t1)] + [(u, t1) for u in sorted(sides["top"], reverse=True) if sa < u < sb] + \
            [(sa, t1)]
        edges += list(zip(bottom, bottom[1:])) + list(zip(top, top[1:]))
        on_line = {sa: {t0, t1}, sb: {t0, t1}}
        region = [[(sa, t0), (sb, t0), (sb, t1), (sa, t1)]] + list(holes)
    else:  # (an island: its own loops, no domain edge)
        on_line = {sa: set(), sb: set()}
        region = list(holes)
    covered = []
    for hole in holes:
        for p in hole:
            if p[0] in on_line:
                on_line[p[0]].add(p[1])
        for a, b in zip(hole, hole[1:] + hole[:1]):
            lo, hi = min(a[0], b[0]), max(a[0], b[0])
            if hi < sa or lo > sb:
                continue
            if a[0] != b[0]:
                if a[0] < sa or a[0] > sb:
                    a = _vert_interp(a, b, sa if a[0] < sa else sb)
                if b[0] < sa or b[0] > sb:
                    b = _vert_interp(a, b, sa if b[0] < sa else sb)
                if a == b:
                    continue
            elif a[1] == b[1]:
                continue
            for p in (a, b):
                if p[0] in on_line:
                    on_line[p[0]].add(p[1])
            if a[0] == b[0] and a[0] in on_line:
                covered.append((a[0], min(a[1], b[1]), max(a[1], b[1])))
                if (b[1] > a[1]) != (a[0] == sb):
                    continue  # (it bounds the piece on the line's other side)
            edges.append((a, b))
    delta = _f((sb - sa) * 1e-3)
    for x, inward in ((sb, -delta), (sa, delta)):
        ts = sorted(v for v in on_line[x] if t0 <= v <= t1)
        for lo, hi in zip(ts, ts[1:]):
            mid = (lo + hi) / 2
            if any(cx == x and clo <= lo and hi <= chi for cx, clo, chi in covered):
                continue
            if _winding(region, x + inward, mid) <= 0:
                continue
            if split[x == sb]:
                vals = _pwl_up(lo, hi, rate)
            else:
                key = "right" if x == sb else "left"
                vals = [lo] + sorted(v for v in sides[key] if lo < v < hi) + [hi]
            pts = [(x, v) for v in vals]
            if x == sa:
                pts.reverse()
            edges += list(zip(pts, pts[1:]))
    out = {}
    for a, b in edges:
        out.setdefault(a, []).append(b)
    used = set()
    loops = []
    for a0, b0 in edges:
        if (a0, b0) in used:
            continue
        loop, a, b = [a0], a0, b0
        while True:
            used.add((a, b))
            if b == a0:
                break
            loop.append(b)
            if len(loop) > len(edges) + 1:
                return None
            din = math.atan2(b[1] - a[1], b[0] - a[0])
            best = None
            for c in out.get(b, ()):
                if (b, c) in used and c != a0:
                    continue
                turn = math.atan2(c[1] - b[1], c[0] - b[0]) - din
                while turn <= -math.pi:
                    turn += 2 * math.pi
                while turn > math.pi:
                    turn -= 2 * math.pi
                if best is None or turn > best[0]:
                    best = (turn, c)
            if best is None:
                return None
            a, b = b, best[1]
        if len(loop) >= 3:
            loops.append(loop)
    if len(used) != len(set(edges)):
        return None
    breaks = {(x, v) for x, vs in on_line.items() for v in vs}
    loops.sort(key=lambda lp: -max(p[1] for p in lp))
    return [(lp, breaks) for lp in loops]


def _island(rect, pl, wire, loops):
    """Counterclockwise loops in a one-patch domain (not one round its whole
    edge; they may run along part of it), with their holes: split where a loop turns back in t
    (findIrregularS), each piece drawn by slice_new's path (_mono_slab; the
    pieces of one slab highest first, which for disjoint pieces draws the
    same pixels in any order); False when it is not that case or the port
    does not reach it."""
    s0, s1, t0, t1 = rect

    def ccw(lp):
        return sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(lp, lp[1:] + lp[:1])) > 0
    outer = [lp for lp in loops if ccw(lp)]
    if not outer:
        return False
    loop = outer[0]
    holes = [lp for lp in loops if lp is not loop]
    if any(not (s0 <= p[0] <= s1 and t0 <= p[1] <= t1) for lp in loops for p in lp):
        return False
    if any(not _inside(outer, *p) for hole in holes if not ccw(hole) for p in hole):
        return False  # (a hole outside the islands: not this case)
    s, t = pl.pspec
    du, dv = abs(s.stepsize), abs(t.stepsize)
    linear = 2 in pl.orders()
    cuts = [s0] + _irregular_s(loops, s0, s1) + [s1]
    jobs = []
    for sa, sb in zip(cuts, cuts[1:]):
        split = (sa != s0, sb != s1)
        if len(cuts) == 2 and not holes:
            traced = [(list(loop), frozenset())]
        else:
            traced = _slab_loops(sa, sb, t0, t1, None, [loop] + holes, split, t.stepsize)
        if traced is None:
            return False
        calls = []
        for piece, breaks in traced:
            us_, vs_ = [p[0] for p in piece], [p[1] for p in piece]
            umin, umax, vmin, vmax = min(us_), max(us_), min(vs_), max(vs_)
            num_u = 2 if du > _f(umax - umin) else 3 + int(_f(_f(umax - umin) / du))
            num_v = 2 if dv >= _f(vmax - vmin) else 2 + int(_f(_f(vmax - vmin) / dv))
            got = _mono_slab(piece, split, rect, (num_u, num_v, umin, umax, vmin, vmax), wire,
                             breaks, linear)
            if got is None:
                return False
            calls += got
        jobs.append(calls)
    for item in _split_order(cuts[1:-1], None, [loop] + holes, t0, t1):
        if item[0] == "fan":
            _out.fan(item[1])
            continue
        for name, args in jobs[item[1]]:
            getattr(_out, name)(*args)
    return True


def _split_order(cuts, sides, holes, t0, t1):
    """Subdivider::monosplitInS's order: the middle cut first, then the left
    half, then the right; each piece rendered where the recursion reaches
    it.  A cut crossing a trimming edge between two of its vertices makes
    intersect.cc arc_split draw the degenerate triangle (the vertex after,
    the new point, the vertex before) as a fan: ("fan", points) items, the
    pieces as ("slab", index) items.  (The domain's bottom and top edges are
    split in that order, as libGLU's bin holds them for trim.c; where the
    holes' crossings fall among them is not verified.)"""
    lines = [] if sides is None else [[(u, t0) for u in sides["bottom"]],
                                      [(u, t1) for u in sides["top"]]]
    lines += [list(h) + [h[0]] for h in holes]
    out = []

    def cut_at(c):
        for pts in lines:
            k = 0
            while k < len(pts) - 1:
                a, b = pts[k], pts[k + 1]
                if min(a[0], b[0]) < c < max(a[0], b[0]):
                    p = _vert_interp(a, b, c)
                    out.append(("fan", [b, p, a]))
                    pts.insert(k + 1, p)
                    k += 1
                k += 1

    def rec(start, end):
        if start != end:
            i = start + (end - start) // 2
            cut_at(cuts[i])
            rec(start, i)
            rec(i + 1, end)
        else:
            out.append(("slab", start))
    rec(0, len(cuts))
    return out


def _mono_slab(outline, split, rect, grid, wire, breaks=frozenset(), linear=False):
    """slice_new for one monotone piece: triangulateRect(Gen) for a
    rectangle, monoTriangulationFunBackend for a piece two grid lines wide,
    else sampleMonoPoly (glu_nurbs_mono, libGLU's code path ported in
    GLfloat) with evalRBArray's glEvalMesh2 rows: the sink calls, or None
    where the port does not reach (a linear patch, sampleMonoPoly's branch
    for a grid of two lines, a piece not monotone in v, a branch not
    ported)."""
    from . import glu_nurbs_mono as mono
    num_u, num_v, umin, umax, vmin, vmax = grid
    s0, s1, t0, t1 = rect
    n = len(outline)
    tops = sum(1 for k in range(n) if mono.comp_y(outline[k], outline[k - 1]) > 0
               and mono.comp_y(outline[k], outline[(k + 1) % n]) > 0)
    if tops != 1:
        return None
    sa = min(p[0] for p in outline)
    sb = max(p[0] for p in outline)

    def key(a, b):  # (arcs that stay one directedLine: the split lines, the domain's edges)
        if a[0] == b[0] and ((split[0] and a[0] == sa) or (split[1] and a[0] == sb)
                             or a[0] in (s0, s1)):
            return ("s", a[0])
        if a[1] == b[1] and a[1] in (t0, t1):
            return ("t", a[1])
        return None
    keys = [key(outline[k], outline[(k + 1) % n]) for k in range(n)]
    start = 0
    if keys[0] is not None:  # (start where a run begins)
        start = next((k for k in range(n) if keys[k] != keys[k - 1]), 0)
    poly = []
    for m in range(n):
        k = (start + m) % n
        a, b = outline[k], outline[(k + 1) % n]
        if (poly and keys[k] is not None and keys[k] == keys[k - 1] and m > 0
                and a not in breaks):
            poly[-1].append(b)
        else:
            poly.append([a, b])
    if linear:
        return None
    if _is_rect(poly):
        if num_u <= 2 or num_v <= 2:
            top, left, bot, right = _rect_sides(poly, exact=True)
            rec = _Recorder()
            saved = globals()["_out"]
            globals()["_out"] = rec
            try:
                if len(top) + len(bot) < len(left) + len(right):
                    _triangulate_rect_aux(left, right, bot, top)
                else:
                    _triangulate_rect_aux(top, bot, left, right)
            finally:
                globals()["_out"] = saved
            return rec.calls
        return _rect_gen(poly, num_u - 2, num_v - 2, wire)
    ps = mono.PrimStream()
    if num_u == 2 and num_v > 2:  # (monoTriangulationFunBackend)
        mono.mono_triangulation_fun(poly, mono.comp_y, ps)
        return [("fan", (fan,)) for fan in ps.fans]
    blocks = []
    try:
        mono.sample_mono_poly(poly, mono.GridWrap(num_u, num_v, umin, umax, vmin, vmax),
                              ps, blocks)
    except (NotImplementedError, IndexError, ZeroDivisionError, ValueError):
        return None
    runs = []
    for up, low, left, right in blocks:
        for k, i in enumerate(range(up, low, -1)):
            runs.append((left[k + 1], right[k + 1], num_v - 1 - i))
    calls = [("fan", (fan,)) for fan in ps.fans]
    calls.append(("grid_mesh2_runs", (num_u - 1, umin, umax, num_v - 1, vmax, vmin, runs, wire)))
    return calls


def _is_rect(poly):
    """slicer.cc is_rect on the piece's arcs (its lines here: the two agree
    but for a curved arc whose ends line up)."""
    if len(poly) != 4:
        return False

    def flat(line, k):
        return abs(_f(line[0][k] - line[-1][k])) <= 0.00001
    return ((flat(poly[0], 0) and flat(poly[1], 1) and flat(poly[3], 1) and flat(poly[2], 0))
            or (flat(poly[0], 1) and flat(poly[1], 0) and flat(poly[3], 0)
                and flat(poly[2], 1)))


def _rect_sides(poly, exact=False):
    """triangulateRect(Gen)'s top, left, bottom and right arcs."""
    loop = poly[0]
    if (loop[0][1] == loop[-1][1]) if exact else abs(_f(loop[0][1] - loop[-1][1])) <= 0.00001:
        top = 0 if loop[0][1] > poly[2][0][1] else 2
    else:
        top = 1 if loop[0][0] > poly[2][0][0] else 3
    return tuple(poly[(top + k) % 4] for k in range(4))


def _rect_gen(poly, n_u, n_v, wire):
    """slicer.cc triangulateRectGen: strips between each side and the inner
    grid lines, then triangulateRectCenter's glEvalMesh2."""
    top, left, bot, right = _rect_sides(poly)
    ustep = _f(_f(right[0][0] - left[0][0]) / _f(n_u + 1))
    vstep = _f(_f(top[0][1] - bot[0][1]) / _f(n_v + 1))
    u_val, x = [], _f(left[0][0] + ustep)
    for _ in range(n_u):
        u_val.append(x)
        x = _f(x + ustep)
    v_val, x = [], _f(bot[0][1] + vstep)
    for _ in range(n_v):
        v_val.append(x)
        x = _f(x + vstep)
    rec = _Recorder()
    saved = globals()["_out"]
    globals()["_out"] = rec
    try:
        _eval_ustrip([p[0] for p in top[::-1]], top[0][1], u_val, v_val[-1])
        _eval_ustrip(u_val, v_val[0], [p[0] for p in bot], bot[0][1])
        _eval_vstrip([p[1] for p in left[::-1]], left[0][0], v_val, u_val[0])
        _eval_vstrip(v_val, u_val[-1], [p[1] for p in right], right[0][0])
    finally:
        globals()["_out"] = saved
    calls = list(rec.calls)
    if n_u > 1 and n_v > 1:
        calls.append(("grid_mesh2", (n_u - 1, u_val[0], u_val[-1], n_v - 1, v_val[-1], v_val[0],
                                     wire)))
    return calls


def _crosses_open(a, b, cell):
    """Whether segment a-b passes through the open inside of the cell."""
    c = _clip_segment(a, b, *cell)
    if c is None:
        return False
    (x0, y0), (x1, y1) = c
    mx, my = (x0 + x1) / 2, (y0 + y1) / 2
    return cell[0] < mx < cell[1] and cell[2] < my < cell[3]


# -- GLU_NURBS_TESSELLATOR mode: glcurveval.cc/glsurfeval.cc with output_triangles,
# incurveeval.cc and insurfeval.cc's own evaluator, bezierPatchMesh.cc ------------------
_SLOT = {GL_MAP2_VERTEX_3: (0, 3), GL_MAP2_VERTEX_4: (0, 4), GL_MAP2_NORMAL: (1, 3),
         GL_MAP2_INDEX: (2, 1), GL_MAP2_COLOR_4: (2, 4), GL_MAP2_TEXTURE_COORD_1: (3, 1),
         GL_MAP2_TEXTURE_COORD_2: (3, 2), GL_MAP2_TEXTURE_COORD_3: (3, 3),
         GL_MAP2_TEXTURE_COORD_4: (3, 4),
         GL_MAP1_VERTEX_3: (0, 3), GL_MAP1_VERTEX_4: (0, 4), GL_MAP1_NORMAL: (1, 3),
         GL_MAP1_INDEX: (2, 1), GL_MAP1_COLOR_4: (2, 4), GL_MAP1_TEXTURE_COORD_1: (3, 1),
         GL_MAP1_TEXTURE_COORD_2: (3, 2), GL_MAP1_TEXTURE_COORD_3: (3, 3),
         GL_MAP1_TEXTURE_COORD_4: (3, 4)}


def _pre_evaluate(order, t):
    """inPreEvaluate: the Bernstein coefficients at t, in GLfloat."""
    if order == 1:
        return [1.0]
    omt = _f(1.0 - t)
    c = [omt, t] + [0.0] * (order - 2)
    for i in range(2, order):
        old = _f(c[0] * t)
        c[0] = _f(omt * c[0])
        for j in range(1, i):
            tmp, old = old, _f(c[j] * t)
            c[j] = _f(tmp + _f(omt * c[j]))
        c[i] = old
    return c


def _pre_evaluate_deriv(order, t):
    """inPreEvaluateWithDeriv: (coefficients, their derivatives)."""
    omt = _f(1.0 - t)
    if order == 1:
        return [1.0], [0.0]
    if order == 2:
        return [omt, t], [-1.0, 1.0]
    c = [omt, t] + [0.0] * (order - 2)
    i = 2
    for i in range(2, order - 1):
        old = _f(c[0] * t)
        c[0] = _f(omt * c[0])
        for j in range(1, i):
            tmp, old = old, _f(c[j] * t)
            c[j] = _f(tmp + _f(omt * c[j]))
        c[i] = old
    i = order - 1
    d = [0.0] * order
    d[0] = -c[0]
    j = 1
    while True:
        d[j] = _f(c[j - 1] - c[j])
        j += 1
        if not j < order - 1:
            break
    d[j] = c[j - 1]
    old = _f(c[0] * t)
    c[0] = _f(omt * c[0])
    for j in range(1, i):
        tmp, old = old, _f(c[j] * t)
        c[j] = _f(tmp + _f(omt * c[j]))
    c[i] = old
    return c, d


class _Machine:
    """A curveEvalMachine/surfEvalMachine: one map's packed control points."""

    def __init__(self, k, u1, u2, points, v1=None, v2=None):
        self.k, self.u1, self.u2, self.v1, self.v2 = k, u1, u2, v1, v2
        self.points = points  # [i][x] or [i][j][x]

    def curve(self, u):
        if self.u2 == self.u1:
            return [0.0] * self.k
        c = _pre_evaluate(len(self.points), _f(_f(u - self.u1) / _f(self.u2 - self.u1)))
        out = []
        for x in range(self.k):
            acc = 0.0
            for row, p in enumerate(self.points):
                acc = _f(acc + _f(c[row] * p[x]))
            out.append(acc)
        return out

    def _params(self, u, v):
        return (_f(_f(u - self.u1) / _f(self.u2 - self.u1)),
                _f(_f(v - self.v1) / _f(self.v2 - self.v1)))

    def surface(self, u, v):
        if self.u2 == self.u1 or self.v2 == self.v1:
            return [0.0] * self.k
        up, vp = self._params(u, v)
        cu, cv = _pre_evaluate(len(self.points), up), _pre_evaluate(len(self.points[0]), vp)
        out = []
        for x in range(self.k):
            acc = 0.0
            for row, line in enumerate(self.points):
                p = _f(cv[0] * line[0][x])
                for col in range(1, len(line)):
                    p = _f(p + _f(cv[col] * line[col][x]))
                acc = _f(acc + _f(cu[row] * p))
            out.append(acc)
        return out

    def surface_derivs(self, u, v):
        up, vp = self._params(u, v)
        cu, du = _pre_evaluate_deriv(len(self.points), up)
        cv, dv = _pre_evaluate_deriv(len(self.points[0]), vp)
        pt, pu, pv = [], [], []
        for x in range(self.k):
            r = ru = rv = 0.0
            for row, line in enumerate(self.points):
                p = _f(cv[0] * line[0][x])
                pdv = _f(dv[0] * line[0][x])
                for col in range(1, len(line)):
                    p = _f(p + _f(cv[col] * line[col][x]))
                    pdv = _f(pdv + _f(dv[col] * line[col][x]))
                r = _f(r + _f(cu[row] * p))
                ru = _f(ru + _f(du[row] * p))
                rv = _f(rv + _f(cu[row] * pdv))
            pt.append(r)
            pu.append(ru)
            pv.append(rv)
        return pt, pu, pv


def _machine(quilt):
    """inMap1f / inMap2fEM (via bezierPatchMeshPutPatch) of the selected piece."""
    slot, k = _SLOT[quilt.mapdesc.type]
    pts = quilt.points()
    q = quilt.qspec
    bp = [qs["breakpoints"] for qs in q]
    i = [qs["index"] for qs in q]
    if len(q) == 1:
        return slot, _Machine(k, bp[0][i[0]], bp[0][i[0] + 1], [p[:k] for p in pts])
    return slot, _Machine(k, bp[0][i[0]], bp[0][i[0] + 1], [[p[:k] for p in row] for row in pts],
                          bp[1][i[1]], bp[1][i[1] + 1])


class _TessSink:
    """The callbacks libGLU makes in GLU_NURBS_TESSELLATOR mode."""

    def __init__(self, nurb, surface):
        self.nurb = nurb
        cb = nurb._callbacks
        self.auto_normal = bool(cb.get(GLU_NURBS_NORMAL) or cb.get(GLU_NURBS_NORMAL_DATA))
        self.surface = surface
        self.machines = {}
        self.meshes = []  # bezierPatchMesh list, the newest first
        self.grid = None

    # the callbacks, as PyOpenGL's wrappers hand them over
    def _call(self, plain, data, args, convert=None):
        cb = self.nurb._callbacks
        if convert is not None:
            args = (convert(args[0]),)
        if cb.get(data):
            cb[data](*args, self.nurb._user_data)
        elif cb.get(plain):
            cb[plain](*args)

    def begin(self, mode):
        self._call(GLU_NURBS_BEGIN, GLU_NURBS_BEGIN_DATA, (mode,))

    def end(self):
        self._call(GLU_NURBS_END, GLU_NURBS_END_DATA, ())

    def vertex(self, values):
        self._call(GLU_NURBS_VERTEX, GLU_NURBS_VERTEX_DATA, (values,),
                   lambda v: np.array(v[:3], np.float32))

    def normal(self, values):
        self._call(GLU_NURBS_NORMAL, GLU_NURBS_NORMAL_DATA, (values,),
                   lambda v: np.array(v[:3], np.float32))

    def color(self, values):
        self._call(GLU_NURBS_COLOR, GLU_NURBS_COLOR_DATA, (values,),
                   lambda v: np.array((list(v) + [0.0] * 4)[:4], np.float32))

    def texcoord(self, values):
        import ctypes
        def raw(v):  # (PyOpenGL hands this one over as the C pointer)
            arr = (ctypes.c_float * 4)(*((list(v) + [0.0] * 4)[:4]))
            self._keep = arr
            return ctypes.cast(arr, ctypes.POINTER(ctypes.c_float))
        self._call(GLU_NURBS_TEXTURE_COORD, GLU_NURBS_TEXTURE_COORD_DATA, (values,), raw)

    # the evaluator side
    def map(self, quilt):
        slot, m = _machine(quilt)
        if not self.surface:
            self.machines[slot] = m
            return
        if not self.meshes or slot in self.meshes[0]["patches"]:
            self.meshes.insert(0, {"patches": {}, "strips": []})
        self.meshes[0]["patches"][slot] = m

    def _strip(self, mode, points):
        if not self.meshes:
            self.meshes.insert(0, {"patches": {}, "strips": []})
        self.meshes[0]["strips"].append((mode, [(_f(u), _f(v)) for u, v in points]))

    def fan(self, points):
        self._strip(_GL_TRIANGLE_FAN, points)

    def strip(self, points):
        self._strip(_GL_QUAD_STRIP, points)

    def line(self, points):
        self._strip(_GL_LINE_STRIP, points)

    def grid_mesh2(self, nu, u0, u1, nv, v0, v1, wire):
        """mapmesh2f with output_triangles: quad strips of parameters."""
        u0, u1, v0, v1 = _f(u0), _f(u1), _f(v0), _f(v1)
        if nu == 0 or nv == 0:
            return
        du, dv = _f(_f(u1 - u0) / _f(nu)), _f(_f(v1 - v0) / _f(nv))

        def at(i, n, a, b, d):
            return b if i == n else _f(a + _f(i * d))
        if nu >= nv:
            for i in range(0, nu):
                ua, ub = at(i, nu, u0, u1, du), at(i + 1, nu, u0, u1, du)
                pts = []
                for j in range(nv, -1, -1):
                    vv = at(j, nv, v0, v1, dv)
                    pts += [(ua, vv), (ub, vv)]
                self.strip(pts)
        else:
            for i in range(0, nv):
                va, vb = at(i, nv, v0, v1, dv), at(i + 1, nv, v0, v1, dv)
                pts = []
                for j in range(nu, -1, -1):
                    uu = at(j, nu, u0, u1, du)
                    pts += [(uu, vb), (uu, va)]
                self.strip(pts)

    def grid_mesh2_runs(self, nu, u0, u1, nv, v0, v1, runs, wire):
        u0, u1, v0, v1 = _f(u0), _f(u1), _f(v0), _f(v1)
        du, dv = _f(_f(u1 - u0) / _f(nu)), _f(_f(v1 - v0) / _f(nv))
        for a, b, j in runs:
            va, vb = _f(v0 + _f(j * dv)), _f(v0 + _f((j + 1) * dv))
            pts = []
            for i in range(b, a - 1, -1):
                uu = u1 if i == nu else _f(u0 + _f(i * du))
                pts += [(uu, vb), (uu, va)]
            self.strip(pts)

    def grid_mesh1(self, nu, u0, u1):
        """inMapMesh1f: a line strip of inDoEvalCoord1 points."""
        if nu == 0:
            return
        du = _f(_f(u1 - u0) / _f(nu))
        self.begin(_GL_LINE_STRIP)
        for i in range(0, nu + 1):
            u = u1 if i == nu else _f(u0 + _f(i * du))
            m = self.machines
            if 3 in m:
                self.texcoord(m[3].curve(u))
            if 2 in m:
                self.color(m[2].curve(u))
            if 1 in m:
                self.normal(m[1].curve(u))
            if 0 in m:
                self.vertex(m[0].curve(u))
        self.end()

    def finish(self):
        """inBPMListEvalEM: each mesh's strips, the newest mesh first; a map
        a mesh lacks keeps the one before it (the flags are not reset)."""
        for mesh in self.meshes:
            self.machines.update(mesh["patches"])
            for mode, points in mesh["strips"]:
                self.begin(mode)
                for u, v in points:
                    self._coord2(u, v)
                self.end()

    def _coord2(self, u, v):
        m = self.machines
        if 3 in m:
            self.texcoord(m[3].surface(u, v))
        if 2 in m:
            self.color(m[2].surface(u, v))
        if 1 in m:
            self.normal(m[1].surface(u, v))
            if 0 in m:
                self.vertex(_homogeneous(m[0].surface(u, v)))
        elif self.auto_normal and 0 in m:
            pt, du, dv = m[0].surface_derivs(u, v)
            if m[0].k == 4:
                for a in (du, dv):
                    a[0:3] = [_f(_f(a[i] * pt[3]) - _f(a[3] * pt[i])) for i in range(3)]
            self.normal(_normal(du, dv))
            self.vertex(_homogeneous(pt))
        elif 0 in m:
            self.vertex(_homogeneous(m[0].surface(u, v)))


def _homogeneous(p):
    if len(p) == 4:
        return [_f(p[0] / p[3]), _f(p[1] / p[3]), _f(p[2] / p[3])]
    return p


def _normal(pu, pv):
    """inComputeNormal2: pu x pv, normalized (the length in double, stored as a GLfloat)."""
    n = [_f(_f(pu[1] * pv[2]) - _f(pu[2] * pv[1])), _f(_f(pu[2] * pv[0]) - _f(pu[0] * pv[2])),
         _f(_f(pu[0] * pv[1]) - _f(pu[1] * pv[0]))]
    mag = _f(math.sqrt(_f(_f(_f(n[0] * n[0]) + _f(n[1] * n[1])) + _f(n[2] * n[2]))))
    if mag > 0.0:
        n = [_f(x / mag) for x in n]
    return n


# -- the renderer object: glrenderer.cc, nurbstess.cc, nurbsinterfac.cc ----------------
class GLUnurbs:
    """gluNewNurbsRenderer's object."""

    def __init__(self):
        self._maps = {t: _Mapdesc(t, r, n) for t, r, n in _MAPS}
        for t in _VERTEX_MAPS:
            md = self._maps[t]
            md.set_property("sampling", _N_PATHLENGTH)
            md.set_property("pixel", 50.0)
            md.set_property("error", 0.5)
            md.set_property("s_steps", 100.0)
            md.set_property("t_steps", 100.0)
        self._dd_rate = [100.0, 100.0]
        self._dd_sampling = False
        self._autoload = True
        self._callback_mode = False
        self._display = _N_FILL
        self._callbacks = {}
        self._user_data = None
        self._error_callback = None
        self._in_curve = self._in_surface = self._in_trim = 0
        self._curve = None
        self._surface = None
        self._valid = True

    # errors
    def _post(self, code):
        if self._error_callback is not None:
            self._error_callback(code)

    def _nurbs_error(self, n):
        self._post(GLU_NURBS_ERROR1 + n - 1)

    # sampling matrices
    def _load_gl_matrices(self):
        m1 = _mat4(gl.glGetFloatv(_GL_MODELVIEW_MATRIX))
        m2 = _mat4(gl.glGetFloatv(_GL_PROJECTION_MATRIX))
        view = [int(v) for v in np.asarray(gl.glGetIntegerv(_GL_VIEWPORT)).reshape(-1)[:4]]
        self._load_matrices(_multmatrix(m1, m2), view)

    def _load_matrices(self, vmat, view):
        xsize = _f(0.5 * _f(view[2]))
        ysize = _f(0.5 * _f(view[3]))
        smat = [[_f(vmat[i][0] * xsize), _f(vmat[i][1] * ysize), 0.0, vmat[i][3]]
                for i in range(4)]
        for t in _VERTEX_MAPS:
            self._maps[t].set_matrix("smat", smat)
            self._maps[t].set_matrix("cmat", vmat)

    def _identity_sampling(self):
        eye = [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]
        for t in _VERTEX_MAPS:
            self._maps[t].set_matrix("smat", eye)

    def _bgnrender(self):
        if self._autoload:
            self._load_gl_matrices()

    # curves
    def bgncurve(self):
        if self._in_curve:
            self._nurbs_error(6)
            self.endcurve()
        self._in_curve = 1
        self._curve = {"type": None, "quilts": []}
        if self._in_trim:
            self._surface["trims"][-1].append(self._curve)
        else:
            self._bgnrender()
            self._valid = True

    def endcurve(self):
        if not self._in_curve:
            self._nurbs_error(7)
            return
        self._in_curve = 0
        if self._in_trim:
            return
        curve, self._curve = self._curve, None
        if not self._valid:
            return
        if curve["type"] == "nurbs":
            try:
                self._draw_curves(curve["quilts"][::-1])
            except _Jump as jump:
                self._nurbs_error(jump.code)
        else:
            self._nurbs_error(9)

    def nurbscurve(self, knots, stride, ctl, order, target):
        md = self._maps.get(_trim_type(target))
        if md is None:
            self._nurbs_error(35)
            self._valid = False
            return
        if stride < 0:
            self._nurbs_error(34)
            self._valid = False
            return
        knots = [_f(k) for k in knots]
        status = _validate_knots(knots, order)
        if status:
            self._nurbs_error(status)
            return
        quilt = _Quilt(md, [_Knotspec(knots, order, stride)], ctl, md.ncoords)
        if not self._in_curve:
            self.bgncurve()
            self._in_curve = 2
        if self._curve["type"] is None:
            self._curve["type"] = "nurbs"
        elif self._curve["type"] != "nurbs":
            self._nurbs_error(24)
            self._valid = False
            return
        self._curve["quilts"].append(quilt)
        if self._in_curve == 2:
            self.endcurve()

    def pwlcurve(self, count, data, stride, target):
        target = _trim_type(target)
        md = self._maps.get(target)
        if md is None:
            self._nurbs_error(35)
            self._valid = False
            return
        if target not in (_N_P2D, _N_P2DR):
            self._nurbs_error(22)
            self._valid = False
            return
        if count < 0:
            self._nurbs_error(33)
            self._valid = False
            return
        if stride < 0:
            self._nurbs_error(34)
            self._valid = False
            return
        if not self._in_trim:
            self._nurbs_error(19)
            return
        if not self._in_curve:
            self.bgncurve()
            self._in_curve = 2
        if self._curve["type"] is None:
            self._curve["type"] = "pwl"
        elif self._curve["type"] != "pwl":
            self._nurbs_error(21)
            self._valid = False
            return
        pts = []
        for i in range(count):
            p = [_f(v) for v in data[i * stride:i * stride + md.ncoords]]
            pts.append((p[0], p[1]) if target == _N_P2D else (_f(p[0] / p[2]), _f(p[1] / p[2])))
        self._curve.setdefault("points", []).append(pts)
        if self._in_curve == 2:
            self.endcurve()

    def _draw_curves(self, quilts):
        global _out
        bpts = _breakpoint_list(quilts, 0)
        if self._callback_mode:
            _out = _TessSink(self, False)
        else:
            gl.glPushAttrib(_GL_EVAL_BIT)
        try:
            for a, b in zip(bpts, bpts[1:]):
                for q in quilts:
                    q.select([a], [b])
                    q.download()
                _sampling_split_curve(_Curvelist.of(quilts, a, b), 6)
        finally:
            _out = _GLSink
        if not self._callback_mode:
            gl.glPopAttrib()

    # surfaces
    def bgnsurface(self):
        if self._in_surface:
            self._nurbs_error(27)
            self.endsurface()
        self._in_surface = 1
        self._bgnrender()
        self._valid = True
        self._surface = {"quilts": [], "trims": []}

    def endsurface(self):
        if self._in_trim:
            self._nurbs_error(12)
            self.endtrim()
        if not self._in_surface:
            self._nurbs_error(13)
            return
        self._in_surface = 0
        surface, self._surface = self._surface, None
        if not self._valid:
            return
        try:
            self._draw_surfaces(surface["quilts"][::-1], surface["trims"])
        except _Jump as jump:
            self._nurbs_error(jump.code)

    def nurbssurface(self, sknots, tknots, sstride, tstride, ctl, sorder, torder, target):
        md = self._maps.get(target)
        if md is None:
            self._nurbs_error(35)
            self._valid = False
            return
        if sstride < 0 or tstride < 0:
            self._nurbs_error(34)
            self._valid = False
            return
        sknots = [_f(k) for k in sknots]
        tknots = [_f(k) for k in tknots]
        for knots, order in ((sknots, sorder), (tknots, torder)):
            status = _validate_knots(knots, order)
            if status:
                self._nurbs_error(status)
                return
        quilt = _Quilt(md, _chain(_Knotspec(sknots, sorder, sstride),
                                  _Knotspec(tknots, torder, tstride)), ctl, md.ncoords)
        if not self._in_surface:
            self.bgnsurface()
            self._in_surface = 2
        self._surface["quilts"].append(quilt)
        if self._in_surface == 2:
            self.endsurface()

    def bgntrim(self):
        if not self._in_surface:
            self._nurbs_error(15)
            self.bgnsurface()
            self._in_surface = 2
        if self._in_trim:
            self._nurbs_error(16)
            self.endtrim()
        self._in_trim = 1
        self._surface["trims"].append([])

    def endtrim(self):
        if not self._in_trim:
            self._nurbs_error(17)
            return
        self._in_trim = 0
        if not self._surface["trims"][-1]:
            self._nurbs_error(18)
            self._valid = False

    def _draw_surfaces(self, quilts, trims=()):
        global _out
        if not quilts:
            return
        self._trims = trims
        wire = self._display != _N_FILL
        if self._callback_mode:
            _out = sink = _TessSink(self, True)
            try:
                self._patches(quilts, wire)
            finally:
                _out = _GLSink
            sink.finish()
            return
        gl.glPushAttrib(_GL_EVAL_BIT)
        mode = [int(v) for v in np.asarray(gl.glGetIntegerv(_GL_POLYGON_MODE)).reshape(-1)[:2]]
        gl.glPolygonMode(_GL_FRONT_AND_BACK, _GL_LINE if wire else _GL_FILL)
        self._patches(quilts, wire)
        gl.glPopAttrib()
        gl.glPolygonMode(_GL_FRONT, mode[0])
        gl.glPolygonMode(_GL_BACK, mode[1])

    def _patches(self, quilts, wire):
        sp = _breakpoint_list(quilts, 0)
        tp = _breakpoint_list(quilts, 1)
        loops, border, holes = None, None, None
        if self._trims:
            loops = _trim_loops(self._trims, quilts, sp, tp)
            for k, loop in enumerate(loops):
                border = _border_only([loop], sp[0], sp[-1], tp[0], tp[-1])
                if border is not None:
                    holes = loops[:k] + loops[k + 1:]
                    loops = None
                    break
        optimize = (self._dd_sampling and self._display != _N_OUTLINE_PATCH
                    and not self._trims)
        upper = _upper_leaves(len(tp))
        for i in range(len(sp) - 1):
            for j in range(len(tp) - 1):
                pta, ptb = [sp[i], tp[j]], [sp[i + 1], tp[j + 1]]
                for q in quilts:
                    q.select(pta, ptb)
                    q.download()
                if optimize:
                    nu = max(int(_f(_f(self._dd_rate[0]) * _f(ptb[0] - pta[0]))), 0) or 1
                    nv = max(int(_f(_f(self._dd_rate[1]) * _f(ptb[1] - pta[1]))), 0) or 1
                    _out.grid_mesh2(nu, pta[0], ptb[0], nv, ptb[1], pta[1], wire)
                    continue
                pl = _Patchlist(quilts, pta, ptb)
                if self._display == _N_OUTLINE_PATCH or loops is not None:
                    if pl.cull_check() == _CULL_TRIVIAL_REJECT:
                        continue
                    pl.getstepsize()
                if loops is not None:
                    if len(sp) == 2 and len(tp) == 2 and _island(
                            (pta[0], ptb[0], pta[1], ptb[1]), pl, wire, loops):
                        continue
                    _render_trimmed(pta[0], ptb[0], pta[1], ptb[1], pl, wire, loops)
                elif self._display == _N_OUTLINE_PATCH:
                    _outline_rect(pta[0], ptb[0], pta[1], ptb[1], pl, upper[j + 1], border)
                else:
                    rect = (pta[0], ptb[0], pta[1], ptb[1])
                    if holes and self._slabs(rect, border, pl, wire, holes):
                        continue
                    order = (("left", "top", "right", "bottom") if upper[j + 1]
                             else ("right", "bottom", "left", "top"))
                    _sampling_split(rect, _initial_sides(*rect, border), pl, 6, 0, wire, holes,
                                    order)

    @staticmethod
    def _slabs(rect, border, pl, wire, holes):
        """Holes inside an edge-trimmed patch (_render_slabs), if they fit."""
        ccw = [h for h in holes
               if sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(h, h[1:] + h[:1])) < 0]
        if not ccw or len(ccw) != len(holes):
            return False
        s0, s1, t0, t1 = rect
        if any(not (s0 < p[0] < s1 and t0 < p[1] < t1) for h in holes for p in h):
            return False
        if pl.cull_check() == _CULL_TRIVIAL_REJECT:
            return True
        pl.getstepsize()
        s, t = pl.pspec
        sides = _initial_sides(s0, s1, t0, t1, border)
        sides = {k: (v if v is not None else
                     {"bottom": lambda: _pwl_up(s0, s1, s.sidestep[0]),
                      "right": lambda: _pwl_up(t0, t1, t.sidestep[1]),
                      "top": lambda: _pwl_down(s1, s0, s.sidestep[1]),
                      "left": lambda: _pwl_down(t1, t0, t.sidestep[0])}[k]())
                 for k, v in sides.items()}
        saved = _out
        record = _Recorder()
        globals()["_out"] = record
        try:
            ok = _render_slabs(rect, sides, pl, wire, holes)
        except (ZeroDivisionError, ValueError, IndexError):
            ok = False
        finally:
            globals()["_out"] = saved
        if ok:
            record.replay(saved)
        return ok

    # properties
    def set_property(self, prop, value):
        value = _f(value)
        if prop == GLU_AUTO_LOAD_MATRIX:
            self._autoload = value != 0.0
        elif prop == GLU_CULLING:
            for t in _VERTEX_MAPS:
                self._maps[t].set_property("culling", 1.0 if value != 0.0 else 0.0)
        elif prop == GLU_SAMPLING_METHOD:
            method = {GLU_PATH_LENGTH: _N_PATHLENGTH, GLU_PARAMETRIC_ERROR: _N_PARAMETRICDISTANCE,
                      GLU_DOMAIN_DISTANCE: _N_DOMAINDISTANCE,
                      GLU_OBJECT_PARAMETRIC_ERROR: _N_OBJECTSPACE_PARA,
                      GLU_OBJECT_PATH_LENGTH: _N_OBJECTSPACE_PATH}.get(value)
            if method is None:
                return self._post(_GLU_INVALID_VALUE)
            if method == _N_DOMAINDISTANCE:
                self._dd_sampling = True
            elif method in (_N_OBJECTSPACE_PARA, _N_OBJECTSPACE_PATH):
                self._autoload = False
                self._identity_sampling()
            for t in _VERTEX_MAPS:
                self._maps[t].set_property("sampling", method)
        elif prop == GLU_SAMPLING_TOLERANCE:
            for t in _VERTEX_MAPS:
                self._maps[t].set_property("pixel", value)
        elif prop == GLU_PARAMETRIC_TOLERANCE:
            for t in _VERTEX_MAPS:
                self._maps[t].set_property("error", value)
        elif prop == GLU_DISPLAY_MODE:
            mode = {_GLU_FILL: _N_FILL, GLU_OUTLINE_POLYGON: _N_OUTLINE_POLY,
                    GLU_OUTLINE_PATCH: _N_OUTLINE_PATCH}.get(value)
            if mode is None:
                return self._post(_GLU_INVALID_VALUE)
            self._display = mode
        elif prop in (GLU_U_STEP, GLU_V_STEP):
            tag = "s_steps" if prop == GLU_U_STEP else "t_steps"
            for t in _VERTEX_MAPS:
                self._maps[t].set_property(tag, value)
            self._dd_rate[prop == GLU_V_STEP] = value
        elif prop == GLU_NURBS_MODE:
            if value == GLU_NURBS_RENDERER:
                self._callback_mode = False
            elif value == GLU_NURBS_TESSELLATOR:
                self._callback_mode = True
            else:
                self._post(_GLU_INVALID_ENUM)
        else:
            self._post(_GLU_INVALID_ENUM)

    def get_property(self, prop):
        md = self._maps[GL_MAP2_VERTEX_3]
        if prop == GLU_AUTO_LOAD_MATRIX:
            return 1.0 if self._autoload else 0.0
        if prop == GLU_CULLING:
            return 1.0 if md.culling == 1.0 else 0.0
        if prop == GLU_SAMPLING_METHOD:
            return float({_N_PATHLENGTH: GLU_PATH_LENGTH, _N_PARAMETRICDISTANCE: GLU_PARAMETRIC_ERROR,
                          _N_DOMAINDISTANCE: GLU_DOMAIN_DISTANCE,
                          _N_OBJECTSPACE_PATH: GLU_OBJECT_PATH_LENGTH,
                          _N_OBJECTSPACE_PARA: GLU_OBJECT_PARAMETRIC_ERROR}.get(md.sampling,
                                                                               md.sampling))
        if prop == GLU_SAMPLING_TOLERANCE:
            return md.pixel_tolerance
        if prop == GLU_PARAMETRIC_TOLERANCE:
            return md.error_tolerance
        if prop == GLU_U_STEP:
            return md.s_steps
        if prop == GLU_V_STEP:
            return md.t_steps
        if prop == GLU_DISPLAY_MODE:
            return float({_N_FILL: _GLU_FILL, _N_OUTLINE_POLY: GLU_OUTLINE_POLYGON}.get(
                self._display, GLU_OUTLINE_PATCH))
        if prop == GLU_NURBS_MODE:
            return float(GLU_NURBS_TESSELLATOR if self._callback_mode else GLU_NURBS_RENDERER)
        self._post(_GLU_INVALID_ENUM)
        return None


GLUnurbsObj = GLUnurbs


def _chain(*kspecs):
    for a, b in zip(kspecs, kspecs[1:]):
        a.next = b
    return list(kspecs)


def _trim_type(target):
    return {GLU_MAP1_TRIM_2: _N_P2D, GLU_MAP1_TRIM_3: _N_P2DR}.get(target, target)


def _mat4(values):
    """A GLfloat[4][4] as libGLU reads glGetFloatv's 16 values (m[i][j] = v[4i + j])."""
    flat = [_f(float(v)) for v in np.asarray(values, np.float64).reshape(-1)[:16]]
    return [flat[4 * i:4 * i + 4] for i in range(4)]


def _multmatrix(left, right):
    """GLUnurbs::multmatrix4d: n[i] = left[i] * right, in GLfloat."""
    out = []
    for row in left:
        out.append([_f(_f(_f(_f(row[0] * right[0][j]) + _f(row[1] * right[1][j]))
                          + _f(row[2] * right[2][j])) + _f(row[3] * right[3][j]))
                    for j in range(4)])
    return out


# -- the GLU functions with PyOpenGL's Python forms (OpenGL/GLU/glunurbs.py) ------------
def _export(func):
    __all__.append(func.__name__)
    return func


def _floats(data):
    return np.ascontiguousarray(np.asarray(data, dtype=np.float32))


def _check_order(order, count, name):
    if order < 1:
        raise GLUError(f"{name} should be 1 or more, is {order}")
    if order > 8:
        raise GLUError(f"{name} should be 8 or less, is {order}")
    if count < 2 * order:
        raise GLUError(f"Knotcount must be at least 2x {name} is {count} should be at least "
                       f"{2 * order}")


def _check_knots(knots, name):
    if len(knots):
        knot = knots[0]
        for nxt in knots[1:]:
            if nxt < knot:
                raise GLUError(f"{name} has decreasing knot {nxt} after {knot}")


def _checking():
    import fixedfunc
    return fixedfunc.ERROR_CHECKING


@_export
def gluNewNurbsRenderer():
    return GLUnurbs()


@_export
def gluDeleteNurbsRenderer(nurb):
    if nurb._in_trim:
        nurb._nurbs_error(12)
        nurb.endtrim()


@_export
def gluBeginCurve(nurb):
    nurb.bgncurve()


@_export
def gluEndCurve(nurb):
    nurb.endcurve()


@_export
def gluBeginSurface(nurb):
    nurb.bgnsurface()


@_export
def gluEndSurface(nurb):
    nurb.endsurface()


@_export
def gluBeginTrim(nurb):
    nurb.bgntrim()


@_export
def gluEndTrim(nurb):
    nurb.endtrim()


@_export
def gluNurbsCurve(nurb, knots, control, type):
    """PyOpenGL's form: the knot count, stride and order from the arrays'
    shapes (order = knot count - control points)."""
    knots = _floats(knots).reshape(-1)
    control = _floats(control)
    if control.ndim != 2:
        raise GLUError("Need a 2-dimensional control array")
    length, step = control.shape
    order = len(knots) - length
    if _checking():
        _check_order(order, len(knots), "order of NURBS curve")
        _check_knots(knots, "knots of NURBS curve")
    nurb.nurbscurve([float(k) for k in knots], int(step),
                    [float(v) for v in control.reshape(-1)], int(order), int(type))


@_export
def gluNurbsSurface(nurb, sKnots, tKnots, control, type):
    """PyOpenGL's form: control is (s count, t count, coordinates)."""
    sKnots = _floats(sKnots).reshape(-1)
    tKnots = _floats(tKnots).reshape(-1)
    control = _floats(control)
    if control.ndim != 3:
        raise GLUError("Need a 3-dimensional control array")
    length, width, step = control.shape
    sorder, torder = len(sKnots) - length, len(tKnots) - width
    if _checking():
        _check_order(sorder, len(sKnots), "sOrder of NURBS surface")
        _check_order(torder, len(tKnots), "tOrder of NURBS surface")
        _check_knots(sKnots, "sKnots of NURBS surface")
        _check_knots(tKnots, "tKnots of NURBS surface")
    if not (len(sKnots) - sorder) * (len(tKnots) - torder) == length * width:
        raise GLUError("Invalid NURB structure")
    nurb.nurbssurface([float(k) for k in sKnots], [float(k) for k in tKnots], int(width * step),
                      int(step), [float(v) for v in control.reshape(-1)], int(sorder),
                      int(torder), int(type))


@_export
def gluPwlCurve(nurb, data, type):
    """PyOpenGL's form: the point count from the array and the type.  As
    PyOpenGL's does, any type but GLU_MAP1_TRIM_2 fails with an
    AttributeError (its test of GLU_MAP1_TRIM_3 looks up GLU_MAP_TRIM_3)."""
    data = _floats(data).reshape(-1)
    if type == GLU_MAP1_TRIM_2:
        divisor = 2
    else:
        raise AttributeError("module 'OpenGL.raw.GLU' has no attribute 'GLU_MAP_TRIM_3'")
    nurb.pwlcurve(len(data) // divisor, [float(v) for v in data], divisor, int(type))


@_export
def gluNurbsProperty(nurb, property, value):
    nurb.set_property(int(property), float(value))


@_export
def gluGetNurbsProperty(nurb, property, value=None):
    """PyOpenGL's: the float returned (or written into ``value``)."""
    result = nurb.get_property(int(property))
    if value is None:
        return 0.0 if result is None else result
    if result is not None:
        np.asarray(value).reshape(-1)[0] = result
    return None


@_export
def gluLoadSamplingMatrices(nurb, model, perspective, view):
    m1 = _mat4(np.asarray(model, np.float32))
    m2 = _mat4(np.asarray(perspective, np.float32))
    v = [int(x) for x in np.asarray(view).reshape(-1)[:4]]
    nurb._load_matrices(_multmatrix(m1, m2), v)


@_export
def gluNurbsCallback(nurb, which, CallBackFunc):
    which = int(which)
    if which != GLU_NURBS_ERROR and not GLU_NURBS_BEGIN <= which <= GLU_NURBS_END_DATA:
        raise ValueError("""Don't have a registered callback type for %r""" % (which,))
    if which == GLU_NURBS_ERROR:
        nurb._error_callback = CallBackFunc
    elif GLU_NURBS_BEGIN <= which <= GLU_NURBS_END_DATA:
        nurb._callbacks[which] = CallBackFunc
    else:
        nurb._post(_GLU_INVALID_ENUM)


@_export
def gluNurbsCallbackData(nurb, userData):
    nurb._user_data = userData


@_export
def gluNurbsCallbackDataEXT(nurb, userData):
    nurb._user_data = userData


__all__ += sorted(n for n in list(globals()) if n.startswith("GLU_")) + ["GLUnurbs", "GLUnurbsObj"]
