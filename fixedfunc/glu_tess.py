"""The GLU tessellator: SGI's libtess as libGLU 9.0 ships it, ported line by line.

Output equals libGLU's: the same callbacks in the same order, the same
triangles, strips, fans and line loops, the same vertex order, edge flags and
combine calls.  libtess computes in GLdouble and so does Python, so the port
keeps the C's order of operations (geom.c's stable evaluations and
interpolations), its data structures where their order shows (the quad-edge
mesh with vertices and faces inserted *before* a given one, the sorted list
used as the edge dictionary, priorityq.c's quicksort with its LCG pivot and
the heap behind it), its GLfloat combine weights, and its quirks:
``gluTessProperty(GLU_TESS_WINDING_RULE, v)`` with an integer ``v`` that is no
winding rule falls through to ``GLU_TESS_BOUNDARY_ONLY`` (tess.c's missing
``break``), and a single contour of at most 100 vertices goes through
render.c's fan fast path (``__gl_renderCache``) unless edge flags are wanted.

The Python surface is PyOpenGL's (OpenGL/GLU/tess.py): ``gluNewTess()``
returns a ``GLUtesselator``; ``gluTessVertex(tess, location, data=None)`` (the
vertex callbacks get ``data``, ``None`` when left out); the combine callback is
``combine(coords, vertex_data, weights[, polygon_data])`` with coords a float64
and weights a float32 numpy array, and what it returns becomes the new vertex's
data; an unknown callback name raises ValueError; an exception in a callback is
reported as ctypes reports it and the tessellation goes on.
"""
import sys

import numpy

from .matrix import f32 as _f
from .constants import (
    GL_LINE_LOOP as _GL_LINE_LOOP, GL_TRIANGLES as _GL_TRIANGLES,
    GL_TRIANGLE_FAN as _GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP as _GL_TRIANGLE_STRIP,
)

# glu.h
GLU_TESS_BEGIN = GLU_BEGIN = 100100
GLU_TESS_VERTEX = GLU_VERTEX = 100101
GLU_TESS_END = GLU_END = 100102
GLU_TESS_ERROR = 100103
GLU_TESS_EDGE_FLAG = GLU_EDGE_FLAG = 100104
GLU_TESS_COMBINE = 100105
GLU_TESS_BEGIN_DATA = 100106
GLU_TESS_VERTEX_DATA = 100107
GLU_TESS_END_DATA = 100108
GLU_TESS_ERROR_DATA = 100109
GLU_TESS_EDGE_FLAG_DATA = 100110
GLU_TESS_COMBINE_DATA = 100111
GLU_CW, GLU_CCW, GLU_INTERIOR, GLU_EXTERIOR, GLU_UNKNOWN = 100120, 100121, 100122, 100123, 100124
GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY, GLU_TESS_TOLERANCE = 100140, 100141, 100142
GLU_TESS_WINDING_ODD = 100130
GLU_TESS_WINDING_NONZERO = 100131
GLU_TESS_WINDING_POSITIVE = 100132
GLU_TESS_WINDING_NEGATIVE = 100133
GLU_TESS_WINDING_ABS_GEQ_TWO = 100134
(GLU_TESS_ERROR1, GLU_TESS_ERROR2, GLU_TESS_ERROR3, GLU_TESS_ERROR4, GLU_TESS_ERROR5,
 GLU_TESS_ERROR6, GLU_TESS_ERROR7, GLU_TESS_ERROR8) = range(100151, 100159)
GLU_TESS_MISSING_BEGIN_POLYGON = GLU_TESS_ERROR1
GLU_TESS_MISSING_BEGIN_CONTOUR = GLU_TESS_ERROR2
GLU_TESS_MISSING_END_POLYGON = GLU_TESS_ERROR3
GLU_TESS_MISSING_END_CONTOUR = GLU_TESS_ERROR4
GLU_TESS_COORD_TOO_LARGE = GLU_TESS_ERROR5
GLU_TESS_NEED_COMBINE_CALLBACK = GLU_TESS_ERROR6
GLU_TESS_MAX_COORD = 1.0e150
_GLU_INVALID_ENUM, _GLU_INVALID_VALUE = 100900, 100901

_T_DORMANT, _T_IN_POLYGON, _T_IN_CONTOUR = 0, 1, 2
_TESS_MAX_CACHE = 100
_SENTINEL_COORD = 4 * GLU_TESS_MAX_COORD
_NULL = object()  # a NULL polygon-data pointer (gluBeginPolygon, GotoState's recovery)


# -- mesh.c: the quad-edge structure ------------------------------------------
class _Vertex:
    __slots__ = ("next", "prev", "anEdge", "data", "coords", "s", "t", "pqHandle")

    def __init__(self):
        self.next = self.prev = self.anEdge = self.data = None
        self.coords = [0.0, 0.0, 0.0]
        self.s = self.t = 0.0
        self.pqHandle = 0


class _Face:
    __slots__ = ("next", "prev", "anEdge", "data", "trail", "marked", "inside")

    def __init__(self):
        self.next = self.prev = self.anEdge = self.data = self.trail = None
        self.marked = self.inside = False


class _Edge:
    # ``first``: the half-edge that comes first in its EdgePair (mesh.c
    # compares the two addresses, ``eNext->Sym < eNext``).
    __slots__ = ("next", "Sym", "Onext", "Lnext", "Org", "Lface", "activeRegion", "winding",
                 "first")

    def __init__(self, first):
        self.next = self.Sym = self.Onext = self.Lnext = None
        self.Org = self.Lface = self.activeRegion = None
        self.winding = 0
        self.first = first


class _Mesh:
    __slots__ = ("vHead", "fHead", "eHead", "eHeadSym")

    def __init__(self):  # __gl_meshNewMesh
        v = self.vHead = _Vertex()
        f = self.fHead = _Face()
        e = self.eHead = _Edge(True)
        eSym = self.eHeadSym = _Edge(False)
        v.next = v.prev = v
        f.next = f.prev = f
        e.next = e
        e.Sym = eSym
        eSym.next = eSym
        eSym.Sym = e


def _make_edge(eNext):
    e = _Edge(True)
    eSym = _Edge(False)
    if not eNext.first:
        eNext = eNext.Sym
    ePrev = eNext.Sym.next
    eSym.next = ePrev
    ePrev.Sym.next = e
    e.next = eNext
    eNext.Sym.next = eSym
    e.Sym = eSym
    e.Onext = e
    e.Lnext = eSym
    eSym.Sym = e
    eSym.Onext = eSym
    eSym.Lnext = e
    return e


def _splice(a, b):
    aOnext = a.Onext
    bOnext = b.Onext
    aOnext.Sym.Lnext = b
    bOnext.Sym.Lnext = a
    a.Onext = bOnext
    b.Onext = aOnext


def _make_vertex(vNew, eOrig, vNext):
    vPrev = vNext.prev
    vNew.prev = vPrev
    vPrev.next = vNew
    vNew.next = vNext
    vNext.prev = vNew
    vNew.anEdge = eOrig
    vNew.data = None
    e = eOrig
    while True:
        e.Org = vNew
        e = e.Onext
        if e is eOrig:
            break


def _make_face(fNew, eOrig, fNext):
    fPrev = fNext.prev
    fNew.prev = fPrev
    fPrev.next = fNew
    fNew.next = fNext
    fNext.prev = fNew
    fNew.anEdge = eOrig
    fNew.data = None
    fNew.trail = None
    fNew.marked = False
    fNew.inside = fNext.inside
    e = eOrig
    while True:
        e.Lface = fNew
        e = e.Lnext
        if e is eOrig:
            break


def _kill_edge(eDel):
    if not eDel.first:
        eDel = eDel.Sym
    eNext = eDel.next
    ePrev = eDel.Sym.next
    eNext.Sym.next = ePrev
    ePrev.Sym.next = eNext


def _kill_vertex(vDel, newOrg):
    eStart = e = vDel.anEdge
    while True:
        e.Org = newOrg
        e = e.Onext
        if e is eStart:
            break
    vPrev = vDel.prev
    vNext = vDel.next
    vNext.prev = vPrev
    vPrev.next = vNext


def _kill_face(fDel, newLface):
    eStart = e = fDel.anEdge
    while True:
        e.Lface = newLface
        e = e.Lnext
        if e is eStart:
            break
    fPrev = fDel.prev
    fNext = fDel.next
    fNext.prev = fPrev
    fPrev.next = fNext


def _mesh_make_edge(mesh):
    e = _make_edge(mesh.eHead)
    _make_vertex(_Vertex(), e, mesh.vHead)
    _make_vertex(_Vertex(), e.Sym, mesh.vHead)
    _make_face(_Face(), e, mesh.fHead)
    return e


def _mesh_splice(eOrg, eDst):
    joiningLoops = joiningVertices = False
    if eOrg is eDst:
        return
    if eDst.Org is not eOrg.Org:
        joiningVertices = True
        _kill_vertex(eDst.Org, eOrg.Org)
    if eDst.Lface is not eOrg.Lface:
        joiningLoops = True
        _kill_face(eDst.Lface, eOrg.Lface)
    _splice(eDst, eOrg)
    if not joiningVertices:
        _make_vertex(_Vertex(), eDst, eOrg.Org)
        eOrg.Org.anEdge = eOrg
    if not joiningLoops:
        _make_face(_Face(), eDst, eOrg.Lface)
        eOrg.Lface.anEdge = eOrg


def _mesh_delete(eDel):
    eDelSym = eDel.Sym
    joiningLoops = False
    if eDel.Lface is not eDel.Sym.Lface:
        joiningLoops = True
        _kill_face(eDel.Lface, eDel.Sym.Lface)
    if eDel.Onext is eDel:
        _kill_vertex(eDel.Org, None)
    else:
        eDel.Sym.Lface.anEdge = eDel.Sym.Lnext
        eDel.Org.anEdge = eDel.Onext
        _splice(eDel, eDel.Sym.Lnext)
        if not joiningLoops:
            _make_face(_Face(), eDel, eDel.Lface)
    if eDelSym.Onext is eDelSym:
        _kill_vertex(eDelSym.Org, None)
        _kill_face(eDelSym.Lface, None)
    else:
        eDel.Lface.anEdge = eDelSym.Sym.Lnext
        eDelSym.Org.anEdge = eDelSym.Onext
        _splice(eDelSym, eDelSym.Sym.Lnext)
    _kill_edge(eDel)


def _mesh_add_edge_vertex(eOrg):
    eNew = _make_edge(eOrg)
    eNewSym = eNew.Sym
    _splice(eNew, eOrg.Lnext)
    eNew.Org = eOrg.Sym.Org
    _make_vertex(_Vertex(), eNewSym, eNew.Org)
    eNew.Lface = eNewSym.Lface = eOrg.Lface
    return eNew


def _mesh_split_edge(eOrg):
    eNew = _mesh_add_edge_vertex(eOrg).Sym
    _splice(eOrg.Sym, eOrg.Sym.Sym.Lnext)
    _splice(eOrg.Sym, eNew)
    eOrg.Sym.Org = eNew.Org
    eNew.Sym.Org.anEdge = eNew.Sym
    eNew.Sym.Lface = eOrg.Sym.Lface
    eNew.winding = eOrg.winding
    eNew.Sym.winding = eOrg.Sym.winding
    return eNew


def _mesh_connect(eOrg, eDst):
    joiningLoops = False
    eNew = _make_edge(eOrg)
    eNewSym = eNew.Sym
    if eDst.Lface is not eOrg.Lface:
        joiningLoops = True
        _kill_face(eDst.Lface, eOrg.Lface)
    _splice(eNew, eOrg.Lnext)
    _splice(eNewSym, eDst)
    eNew.Org = eOrg.Sym.Org
    eNewSym.Org = eDst.Org
    eNew.Lface = eNewSym.Lface = eOrg.Lface
    eOrg.Lface.anEdge = eNewSym
    if not joiningLoops:
        _make_face(_Face(), eNew, eOrg.Lface)
    return eNew


# -- geom.c ---------------------------------------------------------------------
def _vert_leq(u, v):
    return u.s < v.s or (u.s == v.s and u.t <= v.t)


def _trans_leq(u, v):
    return u.t < v.t or (u.t == v.t and u.s <= v.s)


def _edge_eval(u, v, w):
    gapL = v.s - u.s
    gapR = w.s - v.s
    if gapL + gapR > 0:
        if gapL < gapR:
            return (v.t - u.t) + (u.t - w.t) * (gapL / (gapL + gapR))
        return (v.t - w.t) + (w.t - u.t) * (gapR / (gapL + gapR))
    return 0.0


def _edge_sign(u, v, w):
    gapL = v.s - u.s
    gapR = w.s - v.s
    if gapL + gapR > 0:
        return (v.t - w.t) * gapL + (v.t - u.t) * gapR
    return 0.0


def _trans_eval(u, v, w):
    gapL = v.t - u.t
    gapR = w.t - v.t
    if gapL + gapR > 0:
        if gapL < gapR:
            return (v.s - u.s) + (u.s - w.s) * (gapL / (gapL + gapR))
        return (v.s - w.s) + (w.s - u.s) * (gapR / (gapL + gapR))
    return 0.0


def _trans_sign(u, v, w):
    gapL = v.t - u.t
    gapR = w.t - v.t
    if gapL + gapR > 0:
        return (v.s - w.s) * gapL + (v.s - u.s) * gapR
    return 0.0


def _interpolate(a, x, b, y):
    a = 0 if a < 0 else a
    b = 0 if b < 0 else b
    if a <= b:
        if b == 0:
            return (x + y) / 2
        return x + (y - x) * (a / (a + b))
    return y + (x - y) * (b / (a + b))


def _edge_intersect(o1, d1, o2, d2, v):
    if not _vert_leq(o1, d1):
        o1, d1 = d1, o1
    if not _vert_leq(o2, d2):
        o2, d2 = d2, o2
    if not _vert_leq(o1, o2):
        o1, o2 = o2, o1
        d1, d2 = d2, d1
    if not _vert_leq(o2, d1):
        v.s = (o2.s + d1.s) / 2
    elif _vert_leq(d1, d2):
        z1 = _edge_eval(o1, o2, d1)
        z2 = _edge_eval(o2, d1, d2)
        if z1 + z2 < 0:
            z1 = -z1
            z2 = -z2
        v.s = _interpolate(z1, o2.s, z2, d1.s)
    else:
        z1 = _edge_sign(o1, o2, d1)
        z2 = -_edge_sign(o1, d2, d1)
        if z1 + z2 < 0:
            z1 = -z1
            z2 = -z2
        v.s = _interpolate(z1, o2.s, z2, d2.s)

    if not _trans_leq(o1, d1):
        o1, d1 = d1, o1
    if not _trans_leq(o2, d2):
        o2, d2 = d2, o2
    if not _trans_leq(o1, o2):
        o1, o2 = o2, o1
        d1, d2 = d2, d1
    if not _trans_leq(o2, d1):
        v.t = (o2.t + d1.t) / 2
    elif _trans_leq(d1, d2):
        z1 = _trans_eval(o1, o2, d1)
        z2 = _trans_eval(o2, d1, d2)
        if z1 + z2 < 0:
            z1 = -z1
            z2 = -z2
        v.t = _interpolate(z1, o2.t, z2, d1.t)
    else:
        z1 = _trans_sign(o1, o2, d1)
        z2 = -_trans_sign(o1, d2, d1)
        if z1 + z2 < 0:
            z1 = -z1
            z2 = -z2
        v.t = _interpolate(z1, o2.t, z2, d2.t)


def _div(a, b):
    """a / b as a C double division (no exception at zero)."""
    try:
        return a / b
    except ZeroDivisionError:
        if a != a or a == 0:
            return float("nan")
        return float("inf") if (a > 0) == (str(b)[0] != "-") else float("-inf")


# -- priorityq-heap.c, priorityq.c ----------------------------------------------
_INIT_SIZE = 32


class _Heap:
    __slots__ = ("nodes", "hkey", "hnode", "size", "max", "initialized", "freeList")

    def __init__(self):
        self.size = 0
        self.max = _INIT_SIZE
        self.nodes = [0] * (_INIT_SIZE + 1)
        self.hkey = [None] * (_INIT_SIZE + 1)
        self.hnode = [0] * (_INIT_SIZE + 1)
        self.initialized = False
        self.freeList = 0
        self.nodes[1] = 1

    def float_down(self, curr):
        n, hk, hn = self.nodes, self.hkey, self.hnode
        hCurr = n[curr]
        while True:
            child = curr << 1
            if child < self.size and _vert_leq(hk[n[child + 1]], hk[n[child]]):
                child += 1
            hChild = n[child]
            if child > self.size or _vert_leq(hk[hCurr], hk[hChild]):
                n[curr] = hCurr
                hn[hCurr] = curr
                break
            n[curr] = hChild
            hn[hChild] = curr
            curr = child

    def float_up(self, curr):
        n, hk, hn = self.nodes, self.hkey, self.hnode
        hCurr = n[curr]
        while True:
            parent = curr >> 1
            hParent = n[parent]
            if parent == 0 or _vert_leq(hk[hParent], hk[hCurr]):
                n[curr] = hCurr
                hn[hCurr] = curr
                break
            n[curr] = hParent
            hn[hParent] = curr
            curr = parent

    def init(self):
        for i in range(self.size, 0, -1):
            self.float_down(i)
        self.initialized = True

    def insert(self, keyNew):
        self.size += 1
        curr = self.size
        if curr * 2 > self.max:
            grow = self.max + 1
            self.max <<= 1
            self.nodes.extend([0] * grow)
            self.hkey.extend([None] * grow)
            self.hnode.extend([0] * grow)
        if self.freeList == 0:
            free = curr
        else:
            free = self.freeList
            self.freeList = self.hnode[free]
        self.nodes[curr] = free
        self.hnode[free] = curr
        self.hkey[free] = keyNew
        if self.initialized:
            self.float_up(curr)
        return free

    def minimum(self):
        return self.hkey[self.nodes[1]]

    def extract_min(self):
        n, hk, hn = self.nodes, self.hkey, self.hnode
        hMin = n[1]
        mn = hk[hMin]
        if self.size > 0:
            n[1] = n[self.size]
            hn[n[1]] = 1
            hk[hMin] = None
            hn[hMin] = self.freeList
            self.freeList = hMin
            self.size -= 1
            if self.size > 0:
                self.float_down(1)
        return mn

    def delete(self, hCurr):
        n, hk, hn = self.nodes, self.hkey, self.hnode
        curr = hn[hCurr]
        n[curr] = n[self.size]
        hn[n[curr]] = curr
        self.size -= 1
        if curr <= self.size:
            if curr <= 1 or _vert_leq(hk[n[curr >> 1]], hk[n[curr]]):
                self.float_down(curr)
            else:
                self.float_up(curr)
        hk[hCurr] = None
        hn[hCurr] = self.freeList
        self.freeList = hCurr


class _PriorityQ:
    """priorityq.c: keys sorted once (quicksort, LCG pivot), later ones in a heap."""
    __slots__ = ("heap", "keys", "order", "size", "initialized")

    def __init__(self):
        self.heap = _Heap()
        self.keys = []
        self.order = None
        self.size = 0
        self.initialized = False

    def init(self):
        keys = self.keys
        order = self.order = list(range(self.size))
        leq = _vert_leq
        seed = 2016473283
        stack = [(0, self.size - 1)]
        while stack:
            p, r = stack.pop()
            while r > p + 10:
                seed = (seed * 1539415821 + 1) & 0xFFFFFFFFFFFFFFFF
                i = p + seed % (r - p + 1)
                piv = order[i]
                order[i] = order[p]
                order[p] = piv
                pk = keys[piv]
                i = p - 1
                j = r + 1
                while True:
                    i += 1
                    while not leq(keys[order[i]], pk):
                        i += 1
                    j -= 1
                    while not leq(pk, keys[order[j]]):
                        j -= 1
                    order[i], order[j] = order[j], order[i]
                    if not i < j:
                        break
                order[i], order[j] = order[j], order[i]
                if i - p < r - j:
                    stack.append((j + 1, r))
                    r = i - 1
                else:
                    stack.append((p, i - 1))
                    p = j + 1
            for i in range(p + 1, r + 1):
                piv = order[i]
                pk = keys[piv]
                j = i
                while j > p and not leq(pk, keys[order[j - 1]]):
                    order[j] = order[j - 1]
                    j -= 1
                order[j] = piv
        self.initialized = True
        self.heap.init()

    def insert(self, keyNew):
        if self.initialized:
            return self.heap.insert(keyNew)
        curr = self.size
        self.size += 1
        self.keys.append(keyNew)
        return -(curr + 1)

    def extract_min(self):
        if self.size == 0:
            return self.heap.extract_min()
        keys, order = self.keys, self.order
        sortMin = keys[order[self.size - 1]]
        if self.heap.size != 0:
            heapMin = self.heap.minimum()
            if _vert_leq(heapMin, sortMin):
                return self.heap.extract_min()
        while True:
            self.size -= 1
            if not (self.size > 0 and keys[order[self.size - 1]] is None):
                break
        return sortMin

    def minimum(self):
        if self.size == 0:
            return self.heap.minimum()
        sortMin = self.keys[self.order[self.size - 1]]
        if self.heap.size != 0:
            heapMin = self.heap.minimum()
            if _vert_leq(heapMin, sortMin):
                return heapMin
        return sortMin

    def delete(self, curr):
        if curr >= 0:
            self.heap.delete(curr)
            return
        curr = -(curr + 1)
        self.keys[curr] = None
        keys, order = self.keys, self.order
        while self.size > 0 and keys[order[self.size - 1]] is None:
            self.size -= 1


# -- dict.c (the sorted list libGLU builds with) --------------------------------
class _DictNode:
    __slots__ = ("key", "next", "prev")

    def __init__(self, key):
        self.key = key
        self.next = self.prev = self


class _Dict:
    __slots__ = ("head", "tess")

    def __init__(self, tess):
        self.head = _DictNode(None)
        self.tess = tess

    def insert_before(self, node, key):
        tess = self.tess
        while True:
            node = node.prev
            if node.key is None or _edge_leq(tess, node.key, key):
                break
        newNode = _DictNode(key)
        newNode.next = node.next
        node.next.prev = newNode
        newNode.prev = node
        node.next = newNode
        return newNode

    def search(self, key):
        tess = self.tess
        node = self.head
        while True:
            node = node.next
            if node.key is None or _edge_leq(tess, key, node.key):
                return node


def _dict_delete(node):
    node.next.prev = node.prev
    node.prev.next = node.next


# -- sweep.c ----------------------------------------------------------------------
class _Region:
    __slots__ = ("eUp", "nodeUp", "windingNumber", "inside", "sentinel", "dirty", "fixUpperEdge")

    def __init__(self, eUp=None):
        self.eUp = eUp
        self.nodeUp = None
        self.windingNumber = 0
        self.inside = self.sentinel = self.dirty = self.fixUpperEdge = False


def _below(r):
    return r.nodeUp.prev.key


def _above(r):
    return r.nodeUp.next.key


def _add_winding(eDst, eSrc):
    eDst.winding += eSrc.winding
    eDst.Sym.winding += eSrc.Sym.winding


def _edge_leq(tess, reg1, reg2):
    event = tess.event
    e1 = reg1.eUp
    e2 = reg2.eUp
    if e1.Sym.Org is event:
        if e2.Sym.Org is event:
            if _vert_leq(e1.Org, e2.Org):
                return _edge_sign(e2.Sym.Org, e1.Org, e2.Org) <= 0
            return _edge_sign(e1.Sym.Org, e2.Org, e1.Org) >= 0
        return _edge_sign(e2.Sym.Org, event, e2.Org) <= 0
    if e2.Sym.Org is event:
        return _edge_sign(e1.Sym.Org, event, e1.Org) >= 0
    t1 = _edge_eval(e1.Sym.Org, event, e1.Org)
    t2 = _edge_eval(e2.Sym.Org, event, e2.Org)
    return t1 >= t2


def _delete_region(tess, reg):
    reg.eUp.activeRegion = None
    _dict_delete(reg.nodeUp)


def _fix_upper_edge(reg, newEdge):
    _mesh_delete(reg.eUp)
    reg.fixUpperEdge = False
    reg.eUp = newEdge
    newEdge.activeRegion = reg


def _top_left_region(reg):
    org = reg.eUp.Org
    while True:
        reg = _above(reg)
        if reg.eUp.Org is not org:
            break
    if reg.fixUpperEdge:
        e = _mesh_connect(_below(reg).eUp.Sym, reg.eUp.Lnext)
        _fix_upper_edge(reg, e)
        reg = _above(reg)
    return reg


def _top_right_region(reg):
    dst = reg.eUp.Sym.Org
    while True:
        reg = _above(reg)
        if reg.eUp.Sym.Org is not dst:
            return reg


def _add_region_below(tess, regAbove, eNewUp):
    regNew = _Region(eNewUp)
    regNew.nodeUp = tess.dict.insert_before(regAbove.nodeUp, regNew)
    eNewUp.activeRegion = regNew
    return regNew


def _is_winding_inside(tess, n):
    rule = tess.windingRule
    if rule == GLU_TESS_WINDING_ODD:
        return bool(n & 1)
    if rule == GLU_TESS_WINDING_NONZERO:
        return n != 0
    if rule == GLU_TESS_WINDING_POSITIVE:
        return n > 0
    if rule == GLU_TESS_WINDING_NEGATIVE:
        return n < 0
    return n >= 2 or n <= -2


def _compute_winding(tess, reg):
    reg.windingNumber = _above(reg).windingNumber + reg.eUp.winding
    reg.inside = _is_winding_inside(tess, reg.windingNumber)


def _finish_region(tess, reg):
    e = reg.eUp
    f = e.Lface
    f.inside = reg.inside
    f.anEdge = e
    _delete_region(tess, reg)


def _finish_left_regions(tess, regFirst, regLast):
    regPrev = regFirst
    ePrev = regFirst.eUp
    while regPrev is not regLast:
        regPrev.fixUpperEdge = False
        reg = _below(regPrev)
        e = reg.eUp
        if e.Org is not ePrev.Org:
            if not reg.fixUpperEdge:
                _finish_region(tess, regPrev)
                break
            e = _mesh_connect(ePrev.Onext.Sym, e.Sym)
            _fix_upper_edge(reg, e)
        if ePrev.Onext is not e:
            _mesh_splice(e.Sym.Lnext, e)
            _mesh_splice(ePrev, e)
        _finish_region(tess, regPrev)
        ePrev = reg.eUp
        regPrev = reg
    return ePrev


def _add_right_edges(tess, regUp, eFirst, eLast, eTopLeft, cleanUp):
    firstTime = True
    e = eFirst
    while True:
        _add_region_below(tess, regUp, e.Sym)
        e = e.Onext
        if e is eLast:
            break
    if eTopLeft is None:
        eTopLeft = _below(regUp).eUp.Sym.Onext
    regPrev = regUp
    ePrev = eTopLeft
    while True:
        reg = _below(regPrev)
        e = reg.eUp.Sym
        if e.Org is not ePrev.Org:
            break
        if e.Onext is not ePrev:
            _mesh_splice(e.Sym.Lnext, e)
            _mesh_splice(ePrev.Sym.Lnext, e)
        reg.windingNumber = regPrev.windingNumber - e.winding
        reg.inside = _is_winding_inside(tess, reg.windingNumber)
        regPrev.dirty = True
        if not firstTime and _check_for_right_splice(tess, regPrev):
            _add_winding(e, ePrev)
            _delete_region(tess, regPrev)
            _mesh_delete(ePrev)
        firstTime = False
        regPrev = reg
        ePrev = e
    regPrev.dirty = True
    if cleanUp:
        _walk_dirty_regions(tess, regPrev)


def _call_combine(tess, isect, data, weights, needed):
    coords = isect.coords
    got = False
    fn = tess._combine_fn()
    if fn is not None:
        try:
            result = fn(numpy.array(coords, numpy.float64), list(data),
                        numpy.array(weights, numpy.float32))
            got = True
        except Exception:
            _unraisable(fn)
    if got:
        isect.data = result
    elif not needed:
        isect.data = data[0]
    elif not tess.fatalError:
        tess._error(GLU_TESS_NEED_COMBINE_CALLBACK)
        tess.fatalError = True


def _splice_merge_vertices(tess, e1, e2):
    data = [e1.Org.data, e2.Org.data, None, None]
    _call_combine(tess, e1.Org, data, [0.5, 0.5, 0.0, 0.0], False)
    _mesh_splice(e1, e2)


def _vertex_weights(isect, org, dst, weights, k):
    t1 = abs(org.s - isect.s) + abs(org.t - isect.t)
    t2 = abs(dst.s - isect.s) + abs(dst.t - isect.t)
    w0 = weights[k] = _f(_div(0.5 * t2, t1 + t2))
    w1 = weights[k + 1] = _f(_div(0.5 * t1, t1 + t2))
    c, oc, dc = isect.coords, org.coords, dst.coords
    c[0] += w0 * oc[0] + w1 * dc[0]
    c[1] += w0 * oc[1] + w1 * dc[1]
    c[2] += w0 * oc[2] + w1 * dc[2]


def _get_intersect_data(tess, isect, orgUp, dstUp, orgLo, dstLo):
    data = [orgUp.data, dstUp.data, orgLo.data, dstLo.data]
    weights = [0.0, 0.0, 0.0, 0.0]
    isect.coords = [0.0, 0.0, 0.0]
    _vertex_weights(isect, orgUp, dstUp, weights, 0)
    _vertex_weights(isect, orgLo, dstLo, weights, 2)
    _call_combine(tess, isect, data, weights, True)


def _check_for_right_splice(tess, regUp):
    regLo = _below(regUp)
    eUp = regUp.eUp
    eLo = regLo.eUp
    if _vert_leq(eUp.Org, eLo.Org):
        if _edge_sign(eLo.Sym.Org, eUp.Org, eLo.Org) > 0:
            return False
        if not (eUp.Org.s == eLo.Org.s and eUp.Org.t == eLo.Org.t):
            _mesh_split_edge(eLo.Sym)
            _mesh_splice(eUp, eLo.Sym.Lnext)
            regUp.dirty = regLo.dirty = True
        elif eUp.Org is not eLo.Org:
            tess.pq.delete(eUp.Org.pqHandle)
            _splice_merge_vertices(tess, eLo.Sym.Lnext, eUp)
    else:
        if _edge_sign(eUp.Sym.Org, eLo.Org, eUp.Org) < 0:
            return False
        regUp.dirty = True
        _above(regUp).dirty = True
        _mesh_split_edge(eUp.Sym)
        _mesh_splice(eLo.Sym.Lnext, eUp)
    return True


def _check_for_left_splice(tess, regUp):
    regLo = _below(regUp)
    eUp = regUp.eUp
    eLo = regLo.eUp
    if _vert_leq(eUp.Sym.Org, eLo.Sym.Org):
        if _edge_sign(eUp.Sym.Org, eLo.Sym.Org, eUp.Org) < 0:
            return False
        regUp.dirty = True
        _above(regUp).dirty = True
        e = _mesh_split_edge(eUp)
        _mesh_splice(eLo.Sym, e)
        e.Lface.inside = regUp.inside
    else:
        if _edge_sign(eLo.Sym.Org, eUp.Sym.Org, eLo.Org) > 0:
            return False
        regUp.dirty = regLo.dirty = True
        e = _mesh_split_edge(eLo)
        _mesh_splice(eUp.Lnext, eLo.Sym)
        e.Sym.Lface.inside = regUp.inside
    return True


def _veq(u, v):
    return u.s == v.s and u.t == v.t


def _check_for_intersect(tess, regUp):
    regLo = _below(regUp)
    eUp = regUp.eUp
    eLo = regLo.eUp
    orgUp = eUp.Org
    orgLo = eLo.Org
    dstUp = eUp.Sym.Org
    dstLo = eLo.Sym.Org
    event = tess.event
    if orgUp is orgLo:
        return False
    tMinUp = orgUp.t if orgUp.t <= dstUp.t else dstUp.t
    tMaxLo = orgLo.t if orgLo.t >= dstLo.t else dstLo.t
    if tMinUp > tMaxLo:
        return False
    if _vert_leq(orgUp, orgLo):
        if _edge_sign(dstLo, orgUp, orgLo) > 0:
            return False
    else:
        if _edge_sign(dstUp, orgLo, orgUp) < 0:
            return False

    isect = _Vertex()
    _edge_intersect(dstUp, orgUp, dstLo, orgLo, isect)
    if _vert_leq(isect, event):
        isect.s = event.s
        isect.t = event.t
    orgMin = orgUp if _vert_leq(orgUp, orgLo) else orgLo
    if _vert_leq(orgMin, isect):
        isect.s = orgMin.s
        isect.t = orgMin.t

    if _veq(isect, orgUp) or _veq(isect, orgLo):
        _check_for_right_splice(tess, regUp)
        return False

    if ((not _veq(dstUp, event) and _edge_sign(dstUp, event, isect) >= 0)
            or (not _veq(dstLo, event) and _edge_sign(dstLo, event, isect) <= 0)):
        if dstLo is event:
            _mesh_split_edge(eUp.Sym)
            _mesh_splice(eLo.Sym, eUp)
            regUp = _top_left_region(regUp)
            eUp = _below(regUp).eUp
            _finish_left_regions(tess, _below(regUp), regLo)
            _add_right_edges(tess, regUp, eUp.Sym.Lnext, eUp, eUp, True)
            return True
        if dstUp is event:
            _mesh_split_edge(eLo.Sym)
            _mesh_splice(eUp.Lnext, eLo.Sym.Lnext)
            regLo = regUp
            regUp = _top_right_region(regUp)
            e = _below(regUp).eUp.Sym.Onext
            regLo.eUp = eLo.Sym.Lnext
            eLo = _finish_left_regions(tess, regLo, None)
            _add_right_edges(tess, regUp, eLo.Onext, eUp.Sym.Onext, e, True)
            return True
        if _edge_sign(dstUp, event, isect) >= 0:
            regUp.dirty = True
            _above(regUp).dirty = True
            _mesh_split_edge(eUp.Sym)
            eUp.Org.s = event.s
            eUp.Org.t = event.t
        if _edge_sign(dstLo, event, isect) <= 0:
            regUp.dirty = regLo.dirty = True
            _mesh_split_edge(eLo.Sym)
            eLo.Org.s = event.s
            eLo.Org.t = event.t
        return False

    _mesh_split_edge(eUp.Sym)
    _mesh_split_edge(eLo.Sym)
    _mesh_splice(eLo.Sym.Lnext, eUp)
    eUp.Org.s = isect.s
    eUp.Org.t = isect.t
    eUp.Org.pqHandle = tess.pq.insert(eUp.Org)
    _get_intersect_data(tess, eUp.Org, orgUp, dstUp, orgLo, dstLo)
    regUp.dirty = regLo.dirty = True
    _above(regUp).dirty = True
    return False


def _walk_dirty_regions(tess, regUp):
    regLo = _below(regUp)
    while True:
        while regLo.dirty:
            regUp = regLo
            regLo = _below(regLo)
        if not regUp.dirty:
            regLo = regUp
            regUp = _above(regUp)
            if regUp is None or not regUp.dirty:
                return
        regUp.dirty = False
        eUp = regUp.eUp
        eLo = regLo.eUp

        if eUp.Sym.Org is not eLo.Sym.Org:
            if _check_for_left_splice(tess, regUp):
                if regLo.fixUpperEdge:
                    _delete_region(tess, regLo)
                    _mesh_delete(eLo)
                    regLo = _below(regUp)
                    eLo = regLo.eUp
                elif regUp.fixUpperEdge:
                    _delete_region(tess, regUp)
                    _mesh_delete(eUp)
                    regUp = _above(regLo)
                    eUp = regUp.eUp
        if eUp.Org is not eLo.Org:
            if (eUp.Sym.Org is not eLo.Sym.Org
                    and not regUp.fixUpperEdge and not regLo.fixUpperEdge
                    and (eUp.Sym.Org is tess.event or eLo.Sym.Org is tess.event)):
                if _check_for_intersect(tess, regUp):
                    return
            else:
                _check_for_right_splice(tess, regUp)
        if eUp.Org is eLo.Org and eUp.Sym.Org is eLo.Sym.Org:
            _add_winding(eLo, eUp)
            _delete_region(tess, regUp)
            _mesh_delete(eUp)
            regUp = _above(regLo)


def _connect_right_vertex(tess, regUp, eBottomLeft):
    eTopLeft = eBottomLeft.Onext
    regLo = _below(regUp)
    eUp = regUp.eUp
    eLo = regLo.eUp
    degenerate = False
    if eUp.Sym.Org is not eLo.Sym.Org:
        _check_for_intersect(tess, regUp)
    if _veq(eUp.Org, tess.event):
        _mesh_splice(eTopLeft.Sym.Lnext, eUp)
        regUp = _top_left_region(regUp)
        eTopLeft = _below(regUp).eUp
        _finish_left_regions(tess, _below(regUp), regLo)
        degenerate = True
    if _veq(eLo.Org, tess.event):
        _mesh_splice(eBottomLeft, eLo.Sym.Lnext)
        eBottomLeft = _finish_left_regions(tess, regLo, None)
        degenerate = True
    if degenerate:
        _add_right_edges(tess, regUp, eBottomLeft.Onext, eTopLeft, eTopLeft, True)
        return
    if _vert_leq(eLo.Org, eUp.Org):
        eNew = eLo.Sym.Lnext
    else:
        eNew = eUp
    eNew = _mesh_connect(eBottomLeft.Onext.Sym, eNew)
    _add_right_edges(tess, regUp, eNew, eNew.Onext, eNew.Onext, False)
    eNew.Sym.activeRegion.fixUpperEdge = True
    _walk_dirty_regions(tess, regUp)


def _connect_left_degenerate(tess, regUp, vEvent):
    e = regUp.eUp
    if _veq(e.Org, vEvent):
        _splice_merge_vertices(tess, e, vEvent.anEdge)
        return
    if not _veq(e.Sym.Org, vEvent):
        _mesh_split_edge(e.Sym)
        if regUp.fixUpperEdge:
            _mesh_delete(e.Onext)
            regUp.fixUpperEdge = False
        _mesh_splice(vEvent.anEdge, e)
        _sweep_event(tess, vEvent)
        return
    regUp = _top_right_region(regUp)
    reg = _below(regUp)
    eTopRight = reg.eUp.Sym
    eTopLeft = eLast = eTopRight.Onext
    if reg.fixUpperEdge:
        _delete_region(tess, reg)
        _mesh_delete(eTopRight)
        eTopRight = eTopLeft.Sym.Lnext
    _mesh_splice(vEvent.anEdge, eTopRight)
    if not _vert_leq(eTopLeft.Sym.Org, eTopLeft.Org):
        eTopLeft = None
    _add_right_edges(tess, regUp, eTopRight.Onext, eLast, eTopLeft, True)


def _connect_left_vertex(tess, vEvent):
    tmp = _Region(vEvent.anEdge.Sym)
    regUp = tess.dict.search(tmp).key
    regLo = _below(regUp)
    eUp = regUp.eUp
    eLo = regLo.eUp
    if _edge_sign(eUp.Sym.Org, vEvent, eUp.Org) == 0:
        _connect_left_degenerate(tess, regUp, vEvent)
        return
    reg = regUp if _vert_leq(eLo.Sym.Org, eUp.Sym.Org) else regLo
    if regUp.inside or reg.fixUpperEdge:
        if reg is regUp:
            eNew = _mesh_connect(vEvent.anEdge.Sym, eUp.Lnext)
        else:
            eNew = _mesh_connect(eLo.Sym.Onext.Sym, vEvent.anEdge).Sym
        if reg.fixUpperEdge:
            _fix_upper_edge(reg, eNew)
        else:
            _compute_winding(tess, _add_region_below(tess, regUp, eNew))
        _sweep_event(tess, vEvent)
    else:
        _add_right_edges(tess, regUp, vEvent.anEdge, vEvent.anEdge, None, True)


def _sweep_event(tess, vEvent):
    tess.event = vEvent
    e = vEvent.anEdge
    while e.activeRegion is None:
        e = e.Onext
        if e is vEvent.anEdge:
            _connect_left_vertex(tess, vEvent)
            return
    regUp = _top_left_region(e.activeRegion)
    reg = _below(regUp)
    eTopLeft = reg.eUp
    eBottomLeft = _finish_left_regions(tess, reg, None)
    if eBottomLeft.Onext is eTopLeft:
        _connect_right_vertex(tess, regUp, eBottomLeft)
    else:
        _add_right_edges(tess, regUp, eBottomLeft.Onext, eTopLeft, eTopLeft, True)


def _add_sentinel(tess, t):
    reg = _Region()
    e = _mesh_make_edge(tess.mesh)
    e.Org.s = _SENTINEL_COORD
    e.Org.t = t
    e.Sym.Org.s = -_SENTINEL_COORD
    e.Sym.Org.t = t
    tess.event = e.Sym.Org
    reg.eUp = e
    reg.sentinel = True
    reg.nodeUp = tess.dict.insert_before(tess.dict.head, reg)


def _remove_degenerate_edges(tess):
    eHead = tess.mesh.eHead
    e = eHead.next
    while e is not eHead:
        eNext = e.next
        eLnext = e.Lnext
        if _veq(e.Org, e.Sym.Org) and e.Lnext.Lnext is not e:
            _splice_merge_vertices(tess, eLnext, e)
            _mesh_delete(e)
            e = eLnext
            eLnext = e.Lnext
        if eLnext.Lnext is e:
            if eLnext is not e:
                if eLnext is eNext or eLnext is eNext.Sym:
                    eNext = eNext.next
                _mesh_delete(eLnext)
            if e is eNext or e is eNext.Sym:
                eNext = eNext.next
            _mesh_delete(e)
        e = eNext


def _remove_degenerate_faces(mesh):
    fHead = mesh.fHead
    f = fHead.next
    while f is not fHead:
        fNext = f.next
        e = f.anEdge
        if e.Lnext.Lnext is e:
            _add_winding(e.Onext, e)
            _mesh_delete(e)
        f = fNext


def _compute_interior(tess):
    tess.fatalError = False
    _remove_degenerate_edges(tess)
    pq = tess.pq = _PriorityQ()
    vHead = tess.mesh.vHead
    v = vHead.next
    while v is not vHead:
        v.pqHandle = pq.insert(v)
        v = v.next
    pq.init()
    tess.dict = _Dict(tess)
    _add_sentinel(tess, -_SENTINEL_COORD)
    _add_sentinel(tess, _SENTINEL_COORD)
    while True:
        v = pq.extract_min()
        if v is None:
            break
        while True:
            vNext = pq.minimum()
            if vNext is None or not _veq(vNext, v):
                break
            vNext = pq.extract_min()
            _splice_merge_vertices(tess, v.anEdge, vNext.anEdge)
        _sweep_event(tess, v)
    # DoneEdgeDict
    head = tess.dict.head
    while head.next.key is not None:
        _delete_region(tess, head.next.key)
    tess.dict = None
    tess.pq = None
    _remove_degenerate_faces(tess.mesh)


# -- tessmono.c -------------------------------------------------------------------
def _tessellate_mono_region(face):
    up = face.anEdge
    while _vert_leq(up.Sym.Org, up.Org):
        up = up.Onext.Sym
    while _vert_leq(up.Org, up.Sym.Org):
        up = up.Lnext
    lo = up.Onext.Sym
    while up.Lnext is not lo:
        if _vert_leq(up.Sym.Org, lo.Org):
            while lo.Lnext is not up and (_vert_leq(lo.Lnext.Sym.Org, lo.Lnext.Org)
                                          or _edge_sign(lo.Org, lo.Sym.Org,
                                                        lo.Lnext.Sym.Org) <= 0):
                lo = _mesh_connect(lo.Lnext, lo).Sym
            lo = lo.Onext.Sym
        else:
            while lo.Lnext is not up and (_vert_leq(up.Onext.Sym.Org, up.Onext.Sym.Sym.Org)
                                          or _edge_sign(up.Sym.Org, up.Org,
                                                        up.Onext.Sym.Org) >= 0):
                up = _mesh_connect(up, up.Onext.Sym).Sym
            up = up.Lnext
    while lo.Lnext.Lnext is not up:
        lo = _mesh_connect(lo.Lnext, lo).Sym


def _tessellate_interior(mesh):
    fHead = mesh.fHead
    f = fHead.next
    while f is not fHead:
        nxt = f.next
        if f.inside:
            _tessellate_mono_region(f)
        f = nxt


def _set_winding_number(mesh, value, keepOnlyBoundary):
    eHead = mesh.eHead
    e = eHead.next
    while e is not eHead:
        eNext = e.next
        if e.Sym.Lface.inside != e.Lface.inside:
            e.winding = value if e.Lface.inside else -value
        elif not keepOnlyBoundary:
            e.winding = 0
        else:
            _mesh_delete(e)
        e = eNext


# -- normal.c -----------------------------------------------------------------------
def _long_axis(v):
    i = 0
    if abs(v[1]) > abs(v[0]):
        i = 1
    if abs(v[2]) > abs(v[i]):
        i = 2
    return i


def _compute_normal(tess, norm):
    vHead = tess.mesh.vHead
    maxVal = [-2 * GLU_TESS_MAX_COORD] * 3
    minVal = [2 * GLU_TESS_MAX_COORD] * 3
    maxVert = [None] * 3
    minVert = [None] * 3
    v = vHead.next
    while v is not vHead:
        c3 = v.coords
        for i in (0, 1, 2):
            c = c3[i]
            if c < minVal[i]:
                minVal[i] = c
                minVert[i] = v
            if c > maxVal[i]:
                maxVal[i] = c
                maxVert[i] = v
        v = v.next
    i = 0
    if maxVal[1] - minVal[1] > maxVal[0] - minVal[0]:
        i = 1
    if maxVal[2] - minVal[2] > maxVal[i] - minVal[i]:
        i = 2
    if minVal[i] >= maxVal[i]:
        norm[0], norm[1], norm[2] = 0.0, 0.0, 1.0
        return
    maxLen2 = 0
    v1 = minVert[i].coords
    v2 = maxVert[i].coords
    d1 = [v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]]
    v = vHead.next
    while v is not vHead:
        c = v.coords
        d20 = c[0] - v2[0]
        d21 = c[1] - v2[1]
        d22 = c[2] - v2[2]
        t0 = d1[1] * d22 - d1[2] * d21
        t1 = d1[2] * d20 - d1[0] * d22
        t2 = d1[0] * d21 - d1[1] * d20
        tLen2 = t0 * t0 + t1 * t1 + t2 * t2
        if tLen2 > maxLen2:
            maxLen2 = tLen2
            norm[0], norm[1], norm[2] = t0, t1, t2
        v = v.next
    if maxLen2 <= 0:
        norm[0] = norm[1] = norm[2] = 0.0
        norm[_long_axis(d1)] = 1.0


def _check_orientation(tess):
    fHead = tess.mesh.fHead
    vHead = tess.mesh.vHead
    area = 0
    f = fHead.next
    while f is not fHead:
        e = f.anEdge
        if e.winding > 0:
            while True:
                area += (e.Org.s - e.Sym.Org.s) * (e.Org.t + e.Sym.Org.t)
                e = e.Lnext
                if e is f.anEdge:
                    break
        f = f.next
    if area < 0:
        v = vHead.next
        while v is not vHead:
            v.t = -v.t
            v = v.next


def _project_polygon(tess):
    vHead = tess.mesh.vHead
    norm = list(tess.normal)
    computed = False
    if norm[0] == 0 and norm[1] == 0 and norm[2] == 0:
        _compute_normal(tess, norm)
        computed = True
    i = _long_axis(norm)
    sUnit = [0.0, 0.0, 0.0]
    tUnit = [0.0, 0.0, 0.0]
    sUnit[(i + 1) % 3] = 1.0
    sUnit[(i + 2) % 3] = 0.0
    tUnit[(i + 1) % 3] = -0.0 if norm[i] > 0 else 0.0
    tUnit[(i + 2) % 3] = 1.0 if norm[i] > 0 else -1.0
    s0, s1, s2 = sUnit
    t0, t1, t2 = tUnit
    v = vHead.next
    while v is not vHead:
        c = v.coords
        v.s = c[0] * s0 + c[1] * s1 + c[2] * s2
        v.t = c[0] * t0 + c[1] * t1 + c[2] * t2
        v = v.next
    if computed:
        _check_orientation(tess)


# -- render.c -----------------------------------------------------------------------
def _marked(f):
    return not f.inside or f.marked


def _render_mesh(tess, mesh):
    tess.lonelyTriList = None
    fHead = mesh.fHead
    f = fHead.next
    while f is not fHead:
        f.marked = False
        f = f.next
    f = fHead.next
    while f is not fHead:
        if f.inside and not f.marked:
            _render_maximum_face_group(tess, f)
        f = f.next
    if tess.lonelyTriList is not None:
        _render_lonely_triangles(tess, tess.lonelyTriList)
        tess.lonelyTriList = None


def _render_maximum_face_group(tess, fOrig):
    e = fOrig.anEdge
    best = (1, e, _render_triangle)
    if not tess.flagBoundary:
        for cand in (_maximum_fan(e), _maximum_fan(e.Lnext), _maximum_fan(e.Onext.Sym),
                     _maximum_strip(e), _maximum_strip(e.Lnext),
                     _maximum_strip(e.Onext.Sym)):
            if cand[0] > best[0]:
                best = cand
    best[2](tess, best[1], best[0])


def _free_trail(t):
    while t is not None:
        t.marked = False
        t = t.trail


def _maximum_fan(eOrig):
    size = 0
    trail = None
    e = eOrig
    while not _marked(e.Lface):
        f = e.Lface
        f.trail = trail
        trail = f
        f.marked = True
        size += 1
        e = e.Onext
    e = eOrig
    while not _marked(e.Sym.Lface):
        f = e.Sym.Lface
        f.trail = trail
        trail = f
        f.marked = True
        size += 1
        e = e.Sym.Lnext
    _free_trail(trail)
    return (size, e, _render_fan)


def _maximum_strip(eOrig):
    headSize = tailSize = 0
    trail = None
    e = eOrig
    while not _marked(e.Lface):
        f = e.Lface
        f.trail = trail
        trail = f
        f.marked = True
        tailSize += 1
        e = e.Lnext.Sym
        if _marked(e.Lface):
            break
        f = e.Lface
        f.trail = trail
        trail = f
        f.marked = True
        tailSize += 1
        e = e.Onext
    eTail = e
    e = eOrig
    while not _marked(e.Sym.Lface):
        f = e.Sym.Lface
        f.trail = trail
        trail = f
        f.marked = True
        headSize += 1
        e = e.Sym.Lnext
        if _marked(e.Sym.Lface):
            break
        f = e.Sym.Lface
        f.trail = trail
        trail = f
        f.marked = True
        headSize += 1
        e = e.Sym.Onext.Sym
    eHead = e
    size = tailSize + headSize
    if tailSize & 1 == 0:
        eStart = eTail.Sym
    elif headSize & 1 == 0:
        eStart = eHead
    else:
        size -= 1
        eStart = eHead.Onext
    _free_trail(trail)
    return (size, eStart, _render_strip)


def _render_triangle(tess, e, size):
    f = e.Lface
    f.trail = tess.lonelyTriList
    tess.lonelyTriList = f
    f.marked = True


def _render_lonely_triangles(tess, f):
    begin, vertex, end, edge_flag = tess._emitters()
    edgeState = -1
    flag = tess.flagBoundary
    begin(_GL_TRIANGLES)
    while f is not None:
        e = f.anEdge
        while True:
            if flag:
                newState = 0 if e.Sym.Lface.inside else 1
                if edgeState != newState:
                    edgeState = newState
                    edge_flag(edgeState)
            vertex(e.Org.data)
            e = e.Lnext
            if e is f.anEdge:
                break
        f = f.trail
    end()


def _render_fan(tess, e, size):
    begin, vertex, end, _ = tess._emitters()
    begin(_GL_TRIANGLE_FAN)
    vertex(e.Org.data)
    vertex(e.Sym.Org.data)
    while not _marked(e.Lface):
        e.Lface.marked = True
        e = e.Onext
        vertex(e.Sym.Org.data)
    end()


def _render_strip(tess, e, size):
    begin, vertex, end, _ = tess._emitters()
    begin(_GL_TRIANGLE_STRIP)
    vertex(e.Org.data)
    vertex(e.Sym.Org.data)
    while not _marked(e.Lface):
        e.Lface.marked = True
        e = e.Lnext.Sym
        vertex(e.Org.data)
        if _marked(e.Lface):
            break
        e.Lface.marked = True
        e = e.Onext
        vertex(e.Sym.Org.data)
    end()


def _render_boundary(tess, mesh):
    begin, vertex, end, _ = tess._emitters()
    fHead = mesh.fHead
    f = fHead.next
    while f is not fHead:
        if f.inside:
            begin(_GL_LINE_LOOP)
            e = f.anEdge
            while True:
                vertex(e.Org.data)
                e = e.Lnext
                if e is f.anEdge:
                    break
            end()
        f = f.next


_SIGN_INCONSISTENT = 2


def _cache_normal(tess, norm, check):
    cache = tess.cache
    n = tess.cacheCount
    sign = 0
    if not check:
        norm[0] = norm[1] = norm[2] = 0.0
    v0 = cache[0][0]
    c = cache[1][0]
    xc = c[0] - v0[0]
    yc = c[1] - v0[1]
    zc = c[2] - v0[2]
    for k in range(2, n):
        xp, yp, zp = xc, yc, zc
        c = cache[k][0]
        xc = c[0] - v0[0]
        yc = c[1] - v0[1]
        zc = c[2] - v0[2]
        n0 = yp * zc - zp * yc
        n1 = zp * xc - xp * zc
        n2 = xp * yc - yp * xc
        dot = n0 * norm[0] + n1 * norm[1] + n2 * norm[2]
        if not check:
            if dot >= 0:
                norm[0] += n0
                norm[1] += n1
                norm[2] += n2
            else:
                norm[0] -= n0
                norm[1] -= n1
                norm[2] -= n2
        elif dot != 0:
            if dot > 0:
                if sign < 0:
                    return _SIGN_INCONSISTENT
                sign = 1
            else:
                if sign > 0:
                    return _SIGN_INCONSISTENT
                sign = -1
    return sign


def _render_cache(tess):
    n = tess.cacheCount
    if n < 3:
        return True
    norm = list(tess.normal)
    if norm[0] == 0 and norm[1] == 0 and norm[2] == 0:
        _cache_normal(tess, norm, False)
    sign = _cache_normal(tess, norm, True)
    if sign == _SIGN_INCONSISTENT:
        return False
    if sign == 0:
        return True
    rule = tess.windingRule
    if rule == GLU_TESS_WINDING_POSITIVE:
        if sign < 0:
            return True
    elif rule == GLU_TESS_WINDING_NEGATIVE:
        if sign > 0:
            return True
    elif rule == GLU_TESS_WINDING_ABS_GEQ_TWO:
        return True
    begin, vertex, end, _ = tess._emitters()
    cache = tess.cache
    begin(_GL_LINE_LOOP if tess.boundaryOnly else _GL_TRIANGLE_FAN if n > 3 else _GL_TRIANGLES)
    vertex(cache[0][1])
    if sign > 0:
        for k in range(1, n):
            vertex(cache[k][1])
    else:
        for k in range(n - 1, 0, -1):
            vertex(cache[k][1])
    end()
    return True


# -- callbacks as PyOpenGL delivers them ---------------------------------------------
class _UnraisableArgs:
    __slots__ = ("exc_type", "exc_value", "exc_traceback", "err_msg", "object")


def _unraisable(fn):
    """Report the exception being handled as ctypes reports one raised in a
    callback (and carry on, as libGLU does)."""
    exc = sys.exc_info()[1]
    args = _UnraisableArgs()
    args.exc_type, args.exc_value, args.exc_traceback = type(exc), exc, exc.__traceback__
    args.err_msg = "Exception ignored on calling ctypes callback function"
    args.object = fn
    try:
        sys.unraisablehook(args)
    except Exception:  # a hook that wants the real UnraisableHookArgs
        sys.__unraisablehook__(args)


def _safe(fn, *args):
    try:
        fn(*args)
    except Exception:
        _unraisable(fn)


def _noop(*args):
    pass


# Callbacks PyOpenGL registers with a Python wrapper (they take None, and
# then fail at each call) and those it hands to ctypes directly.
_WRAPPED = {GLU_TESS_BEGIN_DATA, GLU_TESS_EDGE_FLAG_DATA, GLU_TESS_VERTEX, GLU_TESS_VERTEX_DATA,
            GLU_TESS_END_DATA, GLU_TESS_COMBINE, GLU_TESS_COMBINE_DATA, GLU_TESS_ERROR_DATA}
_CALLBACKS = {GLU_TESS_BEGIN, GLU_TESS_BEGIN_DATA, GLU_TESS_EDGE_FLAG, GLU_TESS_EDGE_FLAG_DATA,
              GLU_TESS_VERTEX, GLU_TESS_VERTEX_DATA, GLU_TESS_END, GLU_TESS_END_DATA,
              GLU_TESS_COMBINE, GLU_TESS_COMBINE_DATA, GLU_TESS_ERROR, GLU_TESS_ERROR_DATA}
_RENDERING = (GLU_TESS_BEGIN, GLU_TESS_END, GLU_TESS_VERTEX, GLU_TESS_EDGE_FLAG,
              GLU_TESS_BEGIN_DATA, GLU_TESS_END_DATA, GLU_TESS_VERTEX_DATA,
              GLU_TESS_EDGE_FLAG_DATA)


class GLUtesselator:
    """gluNewTess's object (PyOpenGL's GLUtesselator)."""

    def __init__(self):
        self.state = _T_DORMANT
        self.lastEdge = None
        self.mesh = None
        self.normal = [0.0, 0.0, 0.0]
        self.relTolerance = 0.0
        self.windingRule = GLU_TESS_WINDING_ODD
        self.fatalError = False
        self.dict = self.pq = self.event = None
        self.flagBoundary = False
        self.boundaryOnly = False
        self.lonelyTriList = None
        self.emptyCache = False
        self.cacheCount = 0
        self.cache = []
        self.polygonData = _NULL
        self.callbacks = {}

    # PyOpenGL's methods
    def gluTessVertex(self, location, data=None):
        return gluTessVertex(self, location, data)

    def gluTessBeginPolygon(self, data):
        return gluTessBeginPolygon(self, data)

    def addCallback(self, which, function):
        return gluTessCallback(self, which, function)

    # CALL_*_OR_*_DATA
    def _polygon_data(self):
        pd = self.polygonData
        return None if pd is _NULL else pd

    def _error(self, errnum):
        cb = self.callbacks
        fn = cb.get(GLU_TESS_ERROR_DATA)
        if fn is not None:
            _safe(fn, errnum, self._polygon_data())
            return
        fn = cb.get(GLU_TESS_ERROR)
        if fn is not None:
            _safe(fn, errnum)

    def _combine_fn(self):
        cb = self.callbacks
        fn = cb.get(GLU_TESS_COMBINE_DATA)
        if fn is not None:
            return _Combine(fn, self._polygon_data())
        return cb.get(GLU_TESS_COMBINE)

    def _emitters(self):
        cb = self.callbacks
        pd = self.polygonData
        pdo = None if pd is _NULL else pd
        fn = cb.get(GLU_TESS_BEGIN_DATA)
        if fn is not None:
            def begin(t, fn=fn):
                _safe(fn, t, pdo)
        else:
            fn = cb.get(GLU_TESS_BEGIN)
            begin = _noop if fn is None else (lambda t, fn=fn: _safe(fn, t))
        fn = cb.get(GLU_TESS_VERTEX_DATA)
        if fn is not None:
            if pd is _NULL:  # PyOpenGL's vertexWrapper drops a NULL polygon data
                def vertex(d, fn=fn):
                    _safe(fn, d)
            else:
                def vertex(d, fn=fn):
                    _safe(fn, d, pdo)
        else:
            fn = cb.get(GLU_TESS_VERTEX)
            vertex = _noop if fn is None else (lambda d, fn=fn: _safe(fn, d))
        fn = cb.get(GLU_TESS_END_DATA)
        if fn is not None:
            def end(fn=fn):
                _safe(fn, pdo)
        else:
            fn = cb.get(GLU_TESS_END)
            end = _noop if fn is None else (lambda fn=fn: _safe(fn))
        fn = cb.get(GLU_TESS_EDGE_FLAG_DATA)
        if fn is not None:
            def edge(flag, fn=fn):
                _safe(fn, flag, pdo)
        else:
            fn = cb.get(GLU_TESS_EDGE_FLAG)
            edge = _noop if fn is None else (lambda flag, fn=fn: _safe(fn, flag))
        return begin, vertex, end, edge


class _Combine:
    __slots__ = ("fn", "pd")

    def __init__(self, fn, pd):
        self.fn = fn
        self.pd = pd

    def __call__(self, coords, data, weights):
        return self.fn(coords, data, weights, self.pd)


GLUtesselatorObj = GLUtesselator
GLUtriangulatorObj = GLUtesselator


_NONE = None


def _calls_none(*args):
    """What PyOpenGL's wrapper around None does at each call."""
    return _NONE(*args)


# -- tess.c ---------------------------------------------------------------------------
def gluNewTess():
    return GLUtesselator()


def _make_dormant(tess):
    tess.state = _T_DORMANT
    tess.lastEdge = None
    tess.mesh = None


def _goto_state(tess, newState):
    while tess.state != newState:
        if tess.state < newState:
            if tess.state == _T_DORMANT:
                tess._error(GLU_TESS_MISSING_BEGIN_POLYGON)
                _begin_polygon(tess, _NULL)
            elif tess.state == _T_IN_POLYGON:
                tess._error(GLU_TESS_MISSING_BEGIN_CONTOUR)
                gluTessBeginContour(tess)
        else:
            if tess.state == _T_IN_CONTOUR:
                tess._error(GLU_TESS_MISSING_END_CONTOUR)
                gluTessEndContour(tess)
            elif tess.state == _T_IN_POLYGON:
                tess._error(GLU_TESS_MISSING_END_POLYGON)
                _make_dormant(tess)


def gluDeleteTess(tess):
    if tess.state != _T_DORMANT:
        _goto_state(tess, _T_DORMANT)


def gluTessProperty(tess, which, value):
    if which == GLU_TESS_TOLERANCE:
        if not (value < 0.0 or value > 1.0):
            tess.relTolerance = value
            return
    elif which == GLU_TESS_WINDING_RULE or which == GLU_TESS_BOUNDARY_ONLY:
        if which == GLU_TESS_WINDING_RULE:
            rule = _to_glenum(value)
            if rule != value:  # not an integer
                tess._error(_GLU_INVALID_VALUE)
                return
            if GLU_TESS_WINDING_ODD <= rule <= GLU_TESS_WINDING_ABS_GEQ_TWO:
                tess.windingRule = rule
                return
            # tess.c has no break here: on to GLU_TESS_BOUNDARY_ONLY
        tess.boundaryOnly = value != 0
        return
    else:
        tess._error(_GLU_INVALID_ENUM)
        return
    tess._error(_GLU_INVALID_VALUE)


def _to_glenum(value):
    """``(GLenum) value`` as gcc compiles it on x86-64 (through a 64-bit
    integer: NaN and out-of-range values give 0x8000000000000000)."""
    if value != value or not -9.2233720368547758e18 <= value < 9.2233720368547758e18:
        return 0
    return int(value) & 0xFFFFFFFF


def gluGetTessProperty(tess, which, data=None):
    if which == GLU_TESS_TOLERANCE:
        value = float(tess.relTolerance)
    elif which == GLU_TESS_WINDING_RULE:
        value = float(tess.windingRule)
    elif which == GLU_TESS_BOUNDARY_ONLY:
        value = 1.0 if tess.boundaryOnly else 0.0
    else:
        value = 0.0
        tess._error(_GLU_INVALID_ENUM)
    if data is None:
        return value
    try:
        data[0] = value
    except (TypeError, IndexError, ValueError):
        pass
    return None


def gluTessNormal(tess, x, y, z):
    tess.normal = [x, y, z]


def gluTessCallback(tess, which, function):
    if which not in _CALLBACKS:
        raise ValueError("Don't have a registered callback type for %r" % (which,))
    which = int(which)
    if which in _WRAPPED:
        if function is not None and not callable(function):
            raise TypeError("Require a callable callback, got:  %s" % (function,))
        fn = _calls_none if function is None else function
    elif function is None or (not callable(function) and not isinstance(function, int)):
        raise TypeError("argument must be callable or integer function address")
    elif not callable(function):
        if function != 0:
            raise TypeError("argument must be callable or integer function address")
        fn = None  # a NULL function pointer: libGLU's default again
    else:
        fn = function
    if fn is None:
        tess.callbacks.pop(which, None)
    else:
        tess.callbacks[which] = fn
    if which in (GLU_TESS_EDGE_FLAG, GLU_TESS_EDGE_FLAG_DATA):
        tess.flagBoundary = fn is not None


def _add_vertex(tess, coords, data):
    e = tess.lastEdge
    if e is None:
        e = _mesh_make_edge(tess.mesh)
        _mesh_splice(e, e.Sym)
    else:
        _mesh_split_edge(e)
        e = e.Lnext
    v = e.Org
    v.data = data
    v.coords = [coords[0], coords[1], coords[2]]
    e.winding = 1
    e.Sym.winding = -1
    tess.lastEdge = e


def _empty_cache(tess):
    tess.mesh = _Mesh()
    for coords, data in tess.cache[:tess.cacheCount]:
        _add_vertex(tess, coords, data)
    tess.cacheCount = 0
    tess.cache = []
    tess.emptyCache = False


def _location(location):
    if type(location) in (tuple, list) and len(location) == 3:
        try:
            return [float(location[0]), float(location[1]), float(location[2])]
        except (TypeError, ValueError):
            pass
    try:
        a = numpy.asarray(location, numpy.float64)
    except (TypeError, ValueError):
        raise TypeError("Don't know how to convert %r to a GLdouble array" % (location,))
    if a.size != 3:
        raise ValueError("Require 3 doubles for array location, got: %s" % (location,))
    a = a.ravel()
    return [float(a[0]), float(a[1]), float(a[2])]


def gluTessVertex(tess, location, data=None):
    coords = _location(location)
    if tess.state != _T_IN_CONTOUR:
        _goto_state(tess, _T_IN_CONTOUR)
    if tess.emptyCache:
        _empty_cache(tess)
        tess.lastEdge = None
    tooLarge = False
    for i in (0, 1, 2):
        x = coords[i]
        if x < -GLU_TESS_MAX_COORD:
            coords[i] = -GLU_TESS_MAX_COORD
            tooLarge = True
        if x > GLU_TESS_MAX_COORD:
            coords[i] = GLU_TESS_MAX_COORD
            tooLarge = True
    if tooLarge:
        tess._error(GLU_TESS_COORD_TOO_LARGE)
    if tess.mesh is None:
        if tess.cacheCount < _TESS_MAX_CACHE:
            tess.cache.append((coords, data))
            tess.cacheCount += 1
            return
        _empty_cache(tess)
    _add_vertex(tess, coords, data)


def _begin_polygon(tess, data):
    if tess.state != _T_DORMANT:
        _goto_state(tess, _T_DORMANT)
    tess.state = _T_IN_POLYGON
    tess.cacheCount = 0
    tess.cache = []
    tess.emptyCache = False
    tess.mesh = None
    tess.polygonData = data


def gluTessBeginPolygon(tess, data):
    _begin_polygon(tess, data)


def gluTessBeginContour(tess):
    if tess.state != _T_IN_POLYGON:
        _goto_state(tess, _T_IN_POLYGON)
    tess.state = _T_IN_CONTOUR
    tess.lastEdge = None
    if tess.cacheCount > 0:
        tess.emptyCache = True


def gluTessEndContour(tess):
    if tess.state != _T_IN_CONTOUR:
        _goto_state(tess, _T_IN_CONTOUR)
    tess.state = _T_IN_POLYGON


def gluTessEndPolygon(tess):
    if tess.state != _T_IN_POLYGON:
        _goto_state(tess, _T_IN_POLYGON)
    tess.state = _T_DORMANT
    try:
        _end_polygon(tess)
    except (AttributeError, TypeError, IndexError, RecursionError):
        # NaN coordinates break the sweep's invariants: libGLU follows a NULL
        # region there and crashes; here the polygon ends, nothing more drawn.
        pass
    finally:
        tess.polygonData = _NULL
        tess.mesh = None
        tess.cache = []
        tess.cacheCount = 0


def _end_polygon(tess):
    """gluTessEndPolygon past its state change (tess.c)."""
    if tess.mesh is None:
        if not tess.flagBoundary:
            if _render_cache(tess):
                return
        _empty_cache(tess)
    _project_polygon(tess)
    _compute_interior(tess)
    mesh = tess.mesh
    if not tess.fatalError:
        if tess.boundaryOnly:
            _set_winding_number(mesh, 1, True)
        else:
            _tessellate_interior(mesh)
        cb = tess.callbacks
        if any(k in cb for k in _RENDERING):
            if tess.boundaryOnly:
                _render_boundary(tess, mesh)
            else:
                _render_mesh(tess, mesh)


# -- the obsolete calls -----------------------------------------------------------------
def gluBeginPolygon(tess):
    _begin_polygon(tess, _NULL)
    gluTessBeginContour(tess)


def gluNextContour(tess, type):
    gluTessEndContour(tess)
    gluTessBeginContour(tess)


def gluEndPolygon(tess):
    gluTessEndContour(tess)
    gluTessEndPolygon(tess)


__all__ = sorted(n for n in list(globals()) if n.startswith(("glu", "GLU")))
