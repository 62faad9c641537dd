"""Decomposing GL 1.x primitives into what core GL draws.

Every glBegin mode becomes one of three core primitive classes (points, lines
or triangles) drawn with an index list.  Core GLSL ``flat`` takes the *last*
vertex of each core primitive, so each decomposed primitive is ordered so
that the GL 2.1 provoking vertex (table 2.12) comes last:

=================  ==========================  =============================
mode               provoking vertex (1-based)  emitted as
=================  ==========================  =============================
LINES              2i                          (2i-1, 2i)
LINE_STRIP/LOOP    i+1; loop closes with 1     (i, i+1); (n, 1)
TRIANGLES          3i                          (3i-2, 3i-1, 3i)
TRIANGLE_STRIP     i+2                         (i, i+1, i+2), odd i swapped
TRIANGLE_FAN       i+2                         (1, i+1, i+2)
QUADS              4i                          (1, 2, 4), (2, 3, 4)
QUAD_STRIP         2i+2                        (3, 1, 4), (1, 2, 4)
POLYGON            1                           (i+1, i+2, 1)
=================  ==========================  =============================

The triangle orders are those of Mesa's draw module (draw_decompose_tmp.h),
so interpolation across a quad's diagonal matches the reference exactly, and
winding is preserved.  Which diagonal a quad is split along shows under
smooth shading, and there llvmpipe has two paths: its draw pipeline (engaged
for unfilled polygons, indexed draws and vertex chunks that cross the clip
volume, see vertexdata.py) uses the order above, while its direct setup path
(lp_setup_draw_arrays) splits quads as a fan from their first vertex,
(1, 2, 3), (1, 3, 4), and quad strips' quads as (1, 2, 4), (3, 1, 4): the
same triangles as above in another order and vertex rotation, which shows
where a strip overlaps itself and in the last bit of interpolated colors
(both measured against Mesa 22.3).  ``decompose(..., provoking_last=False)``
gives the latter.  Each triangle also carries *edge flags* (which of its
edges v0-v1, v1-v2, v2-v0 lie on the original polygon's boundary) so that
glPolygonMode(GL_LINE) outlines a quad without its diagonal.  Incomplete
primitives are dropped (GL 2.1 section 2.6.1).
"""
from functools import lru_cache

import numpy as np

from .constants import (
    GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_POINTS, GL_POLYGON, GL_QUADS, GL_QUAD_STRIP,
    GL_TRIANGLES, GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP,
)

POINT_CLASS, LINE_CLASS, TRIANGLE_CLASS = GL_POINTS, GL_LINES, GL_TRIANGLES  # the core GL modes
PRIMITIVE_CLASS = {
    GL_POINTS: POINT_CLASS,
    GL_LINES: LINE_CLASS, GL_LINE_LOOP: LINE_CLASS, GL_LINE_STRIP: LINE_CLASS,
    GL_TRIANGLES: TRIANGLE_CLASS, GL_TRIANGLE_STRIP: TRIANGLE_CLASS,
    GL_TRIANGLE_FAN: TRIANGLE_CLASS, GL_QUADS: TRIANGLE_CLASS,
    GL_QUAD_STRIP: TRIANGLE_CLASS, GL_POLYGON: TRIANGLE_CLASS,
}

_EMPTY = np.zeros(0, np.uint32)


def _tri_edges(n_tris):
    return np.ones((n_tris, 3), np.uint8)


@lru_cache(maxsize=1024)
def decompose(mode, n, provoking_last=True):
    """(indices, edge_flags) for ``n`` vertices of ``mode``, counted from 0.

    ``provoking_last`` selects the quad split that keeps the provoking vertex
    last (needed for flat shading); False gives llvmpipe's direct split.

    ``indices`` is a read-only uint32 array in core primitive order;
    ``edge_flags`` (triangles only, else None) holds one flag per index: the
    flag of the edge that starts at that corner.  Cached, because programs
    draw the same small shapes over and over.
    """
    edges = None
    if mode == GL_POINTS:
        idx = np.arange(n)
    elif mode == GL_LINES:
        idx = np.arange(n - n % 2)
    elif mode in (GL_LINE_STRIP, GL_LINE_LOOP):
        if n < 2:
            idx = _EMPTY
        else:
            i = np.arange(n - 1)
            pairs = np.stack([i, i + 1], axis=1)
            if mode == GL_LINE_LOOP:
                pairs = np.vstack([pairs, [[n - 1, 0]]])
            idx = pairs.ravel()
    elif mode == GL_TRIANGLES:
        m = n - n % 3
        idx = np.arange(m)
        edges = _tri_edges(m // 3)
    elif mode == GL_TRIANGLE_STRIP:
        if n < 3:
            idx = _EMPTY
        else:
            i = np.arange(n - 2)
            odd = i & 1
            tris = np.stack([i + odd, i + 1 - odd, i + 2], axis=1)
            idx = tris.ravel()
            edges = _tri_edges(n - 2)
    elif mode == GL_TRIANGLE_FAN:
        if n < 3:
            idx = _EMPTY
        else:
            i = np.arange(n - 2)
            tris = np.stack([np.zeros_like(i), i + 1, i + 2], axis=1)
            idx = tris.ravel()
            edges = _tri_edges(n - 2)
    elif mode == GL_QUADS:
        q = np.arange(n // 4) * 4
        if provoking_last:
            # (0,1,3): edges 0-1 and 3-0 are the quad's; (1,2,3): 1-2, 2-3.
            tris = np.stack([q, q + 1, q + 3, q + 1, q + 2, q + 3], axis=1)
            flags = [1, 0, 1, 1, 1, 0]
        else:
            # (0,1,2): edges 0-1, 1-2; (0,2,3): edges 2-3, 3-0.
            tris = np.stack([q, q + 1, q + 2, q, q + 2, q + 3], axis=1)
            flags = [1, 1, 0, 0, 1, 1]
        idx = tris.ravel()
        edges = np.tile(np.array(flags, np.uint8), len(q))
    elif mode == GL_QUAD_STRIP:
        m = n - n % 2
        if m < 4:
            idx = _EMPTY
        else:
            a = np.arange((m - 2) // 2) * 2
            if provoking_last:
                # (2,0,3): edges 2-0 and 3-2; (0,1,3): edges 0-1 and 1-3.
                tris = np.stack([a + 2, a, a + 3, a, a + 1, a + 3], axis=1)
                flags = [1, 0, 1, 1, 1, 0]
            else:
                # lp_setup_draw_arrays: (i-3, i-2, i), (i-1, i-3, i).
                # (0,1,3): edges 0-1 and 1-3; (2,0,3): edges 2-0 and 3-2.
                tris = np.stack([a, a + 1, a + 3, a + 2, a, a + 3], axis=1)
                flags = [1, 1, 0, 1, 0, 1]
            idx = tris.ravel()
            edges = np.tile(np.array(flags, np.uint8), len(a))
    elif mode == GL_POLYGON:
        if n < 3:
            idx = _EMPTY
        else:
            i = np.arange(n - 2)
            tris = np.stack([i + 1, i + 2, np.zeros_like(i)], axis=1)
            idx = tris.ravel()
            # (i+1, i+2, 0): edge i+1 - i+2 is always the polygon's; the
            # closing edge (n-1) - 0 only in the last triangle, 0 - 1 only
            # in the first.
            e = np.zeros((n - 2, 3), np.uint8)
            e[:, 0] = 1
            e[-1, 1] = 1
            e[0, 2] = 1
            edges = e
    else:  # pragma: no cover - modes are validated by glBegin
        raise ValueError(mode)
    idx = np.ascontiguousarray(idx, dtype=np.uint32)
    idx.flags.writeable = False
    if edges is not None:
        edges = np.ascontiguousarray(edges, dtype=np.uint8).ravel()
        edges.flags.writeable = False
    return idx, edges
