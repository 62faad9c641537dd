"""The GLU tessellator against libGLU's (through PyOpenGL): every callback,
with its arguments, in order, for every winding rule, boundary-only on and
off, with and without edge flags and gluTessNormal, on convex, concave,
self-intersecting, holed, nested, collinear, duplicate and degenerate input,
random polygons, the API's errors; and pictures drawn through the callbacks."""
import math
import random

import numpy as np
import pytest

from fixedfunc import glu as ffglu

pyglu = pytest.importorskip("OpenGL.GLU")

WINDINGS = ["GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO", "GLU_TESS_WINDING_POSITIVE",
            "GLU_TESS_WINDING_NEGATIVE", "GLU_TESS_WINDING_ABS_GEQ_TWO"]


def _tessellate(glu, contours, winding="GLU_TESS_WINDING_ODD", boundary=False, normal=None,
                edge=False, combine=True, data=False, tolerance=None, old=False,
                polygon_data="poly"):
    """Everything the callbacks receive, in order.  Vertex data are (contour,
    index) tags; a combine callback's result is ("C", n), n its place in the log."""
    log = []
    t = glu.gluNewTess()
    cb = glu.gluTessCallback
    if data:
        cb(t, glu.GLU_TESS_BEGIN_DATA, lambda mode, d: log.append(("begin", mode, d)))
        cb(t, glu.GLU_TESS_VERTEX_DATA, lambda v, *d: log.append(("vertex", v) + d))
        cb(t, glu.GLU_TESS_END_DATA, lambda d: log.append(("end", d)))
        cb(t, glu.GLU_TESS_ERROR_DATA, lambda e, d: log.append(("error", e, d)))
        if edge:
            cb(t, glu.GLU_TESS_EDGE_FLAG_DATA, lambda f, d: log.append(("edge", f, d)))
    else:
        cb(t, glu.GLU_TESS_BEGIN, lambda mode: log.append(("begin", mode)))
        cb(t, glu.GLU_TESS_VERTEX, lambda v: log.append(("vertex", v)))
        cb(t, glu.GLU_TESS_END, lambda: log.append(("end",)))
        cb(t, glu.GLU_TESS_ERROR, lambda e: log.append(("error", e)))
        if edge:
            cb(t, glu.GLU_TESS_EDGE_FLAG, lambda f: log.append(("edge", f)))
    if combine:
        def combine_cb(coords, vertex_data, weights, *d):
            assert coords.dtype == np.float64 and weights.dtype == np.float32
            result = ("C", len(log))
            log.append(result + (tuple(coords.tolist()), tuple(vertex_data),
                                 tuple(weights.tolist())) + d)
            return result
        cb(t, glu.GLU_TESS_COMBINE_DATA if data else glu.GLU_TESS_COMBINE, combine_cb)
    glu.gluTessProperty(t, glu.GLU_TESS_WINDING_RULE, getattr(glu, winding))
    glu.gluTessProperty(t, glu.GLU_TESS_BOUNDARY_ONLY, boundary)
    if tolerance is not None:
        glu.gluTessProperty(t, glu.GLU_TESS_TOLERANCE, tolerance)
    if normal is not None:
        glu.gluTessNormal(t, *normal)
    if old:
        glu.gluBeginPolygon(t)
        for k, contour in enumerate(contours):
            if k:
                glu.gluNextContour(t, glu.GLU_UNKNOWN)
            for i, p in enumerate(contour):
                glu.gluTessVertex(t, p, (k, i))
        glu.gluEndPolygon(t)
    else:
        glu.gluTessBeginPolygon(t, polygon_data)
        for k, contour in enumerate(contours):
            glu.gluTessBeginContour(t)
            for i, p in enumerate(contour):
                glu.gluTessVertex(t, p, (k, i))
            glu.gluTessEndContour(t)
        glu.gluTessEndPolygon(t)
    glu.gluDeleteTess(t)
    return log


def _same(contours, **kw):
    theirs = _tessellate(pyglu, contours, **kw)
    ours = _tessellate(ffglu, contours, **kw)
    assert ours == theirs, kw
    return theirs


def _circle(n, r=1.0, phase=0.0, cw=False):
    pts = [(r * math.cos(2 * math.pi * i / n + phase), r * math.sin(2 * math.pi * i / n + phase),
            0.0) for i in range(n)]
    return pts[::-1] if cw else pts


def _square(x0, y0, x1, y1, cw=False):
    pts = [(x0, y0, 0.0), (x1, y0, 0.0), (x1, y1, 0.0), (x0, y1, 0.0)]
    return pts[::-1] if cw else pts


SHAPES = {
    "convex": [_square(0, 0, 2, 1)],
    "convex_cw_pentagon": [_circle(5, cw=True)],
    "triangle": [[(0, 0, 0), (3, 0, 0), (1, 2, 0)]],
    "concave": [[(0, 0, 0), (4, 0, 0), (4, 3, 0), (2, 1, 0), (0, 3, 0)]],
    "star": [[(250, 50, 0), (325, 200, 0), (400, 50, 0), (250, 150, 0), (400, 150, 0)]],
    "bowtie": [[(0, 0, 0), (2, 2, 0), (2, 0, 0), (0, 2, 0)]],
    "hole": [_square(0, 0, 10, 10), _square(3, 3, 6, 6)],
    "hole_reversed": [_square(0, 0, 10, 10), _square(3, 3, 6, 6, cw=True)],
    "nested": [_square(50, 50, 300, 300), _square(100, 100, 250, 250),
               _square(150, 150, 200, 200)],
    "spiral": [[(400, 250, 0), (400, 50, 0), (50, 50, 0), (50, 400, 0), (350, 400, 0),
                (350, 100, 0), (100, 100, 0), (100, 350, 0), (300, 350, 0), (300, 150, 0),
                (150, 150, 0), (150, 300, 0), (250, 300, 0), (250, 200, 0), (200, 200, 0),
                (200, 250, 0)]],
    "overlapping": [_square(50, 150, 350, 200), _square(100, 100, 300, 350),
                    [(200, 50, 0), (250, 300, 0), (150, 300, 0)]],
    "collinear": [[(0, 0, 0), (1, 0, 0), (2, 0, 0), (2, 1, 0), (2, 2, 0), (1, 2, 0), (0, 2, 0),
                   (0, 1, 0)]],
    "duplicates": [[(0, 0, 0), (0, 0, 0), (2, 0, 0), (2, 2, 0), (2, 2, 0), (0, 2, 0)],
                   [(2, 2, 0), (3, 2, 0), (3, 3, 0)]],
    "coincident_edges": [_square(0, 0, 2, 2), _square(2, 0, 4, 2), _square(0, 0, 2, 2)],
    "line": [[(0, 0, 0), (1, 1, 0), (3, 3, 0), (2, 2, 0)]],
    "zero_area": [[(0, 0, 0), (2, 0, 0), (1, 0, 0), (0, 0, 0), (2, 0, 0)]],
    "point": [[(1, 1, 1)]],
    "two_points": [[(0, 0, 0), (1, 0, 0)]],
    "empty_contours": [[], _square(0, 0, 1, 1), []],
    "tilted_3d": [[(0, 0, 0), (2, 0, 1), (2, 2, 2), (1, 1, 1.0), (0, 2, 1)]],
    "xz_plane": [[(0, 0, 0), (0, 0, 2), (2, 0, 2), (1, 0, 1)]],
    "circle_120": [_circle(120, phase=0.1)],
    "wavy_150": [[(math.cos(2 * math.pi * i / 150) * (1 + 0.3 * (i % 2)),
                   math.sin(2 * math.pi * i / 150) * (1 + 0.3 * (i % 2)), 0.0)
                  for i in range(150)]],
}


@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_shapes_every_rule_and_property(shape):
    """5 rules x boundary-only x edge flags x (no normal, +z, -z)."""
    contours = SHAPES[shape]
    outputs = set()
    n = 0
    for winding in WINDINGS:
        for boundary in (False, True):
            for edge in (False, True):
                for normal in (None, (0, 0, 1), (0, 0, -1)):
                    n += 1
                    log = _same(contours, winding=winding, boundary=boundary, edge=edge,
                                normal=normal, data=n % 3 == 0)
                    outputs.add(repr(log))
    if shape not in ("line", "zero_area", "point", "two_points"):
        assert len(outputs) > 1  # (the options do change what comes out)


def test_fast_path_and_the_mesh_give_different_primitives():
    """A convex contour is a single fan (render.c's cache); with the edge flag
    callback the same contour goes through the mesh as separate triangles."""
    fan = _same([_circle(6)])
    assert [e for e in fan if e[0] == "begin"] == [("begin", 0x0006)]
    tris = _same([_circle(6)], edge=True)
    assert ("begin", 0x0004) in tris and ("edge", 1) in tris and ("edge", 0) in tris
    assert _same([_circle(6)], boundary=True)[0] == ("begin", 0x0002)


def test_star_combines_and_needs_combine():
    star = SHAPES["star"]
    log = _same(star, winding="GLU_TESS_WINDING_POSITIVE")
    combines = [e for e in log if e[0] == "C"]
    assert len(combines) == 5 and all(len(e[3]) == 4 for e in combines)
    # No combine callback: GLU_TESS_NEED_COMBINE_CALLBACK, once, and nothing drawn.
    log = _same(star, combine=False)
    assert log == [("error", pyglu.GLU_TESS_NEED_COMBINE_CALLBACK)]
    log = _same(star, combine=False, data=True, polygon_data=[1, 2])
    assert log == [("error", pyglu.GLU_TESS_NEED_COMBINE_CALLBACK, [1, 2])]


def test_random_polygons():
    """Seeded random polygons on small integer grids (so that intersections,
    shared vertices and collinear edges are common), floats, 3D, many vertices."""
    rng = random.Random(12)
    combined = 0
    for case in range(300):
        kind = case % 4
        if kind == 0:
            span = rng.choice([1, 2, 3, 6])
            contours = [[(rng.randint(-span, span), rng.randint(-span, span), 0)
                         for _ in range(rng.randint(3, 9))] for _ in range(rng.randint(1, 3))]
        elif kind == 1:
            contours = [[(rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0)
                         for _ in range(rng.randint(3, 10))] for _ in range(rng.randint(1, 2))]
        elif kind == 2:
            contours = [[(x, y, 0.5 * x - 0.25 * y) for x, y in
                         ((rng.randint(-4, 4), rng.randint(-4, 4)) for _ in range(rng.randint(3, 8)))]
                        for _ in range(rng.randint(1, 3))]
        else:
            n = rng.randint(95, 110)
            contours = [[(math.cos(2 * math.pi * i / n) * rng.uniform(0.6, 1),
                          math.sin(2 * math.pi * i / n) * rng.uniform(0.6, 1), 0.0)
                         for i in range(n)]]
        kw = dict(winding=rng.choice(WINDINGS), boundary=rng.random() < 0.4,
                  edge=rng.random() < 0.5, data=rng.random() < 0.3, old=rng.random() < 0.1,
                  combine=rng.random() < 0.9)
        if rng.random() < 0.3:
            kw["normal"] = rng.choice([(0, 0, 1), (0, 0, -1), (0.3, -0.2, 0.9), (1, 0, 0)])
        if rng.random() < 0.1:
            kw["tolerance"] = rng.random()
        log = _same(contours, **kw)
        combined += any(e[0] == "C" for e in log)
    assert combined > 50


def test_polygon_data_and_vertex_data_as_pyopengl_passes_them():
    # data=None: the vertex callback gets None (PyOpenGL passes its own None).
    for glu in (pyglu, ffglu):
        got = []
        t = glu.gluNewTess()
        glu.gluTessCallback(t, glu.GLU_TESS_VERTEX, lambda *v: got.append(v))
        glu.gluTessBeginPolygon(t, None)
        glu.gluTessBeginContour(t)
        for p in _square(0, 0, 1, 1):
            glu.gluTessVertex(t, p)
        glu.gluTessEndContour(t)
        glu.gluTessEndPolygon(t)
        assert got == [(None,)] * 4, glu
    # gluBeginPolygon: a NULL polygon data, which PyOpenGL's VERTEX_DATA
    # wrapper drops (one argument) while BEGIN_DATA gets None.
    for shape in ("convex", "hole", "star"):
        log = _same(SHAPES[shape], data=True, old=True)
        assert all(len(e) == 2 for e in log if e[0] == "vertex")
        log = _same(SHAPES[shape], data=True, polygon_data=None)
        assert all(len(e) == 3 and e[2] is None for e in log if e[0] == "vertex")


def _api(glu, steps):
    log = []
    t = glu.gluNewTess()
    glu.gluTessCallback(t, glu.GLU_TESS_ERROR, lambda e: log.append(("error", e)))
    glu.gluTessCallback(t, glu.GLU_TESS_BEGIN, lambda m: log.append(("begin", m)))
    glu.gluTessCallback(t, glu.GLU_TESS_VERTEX, lambda v: log.append(("vertex", v)))
    glu.gluTessCallback(t, glu.GLU_TESS_END, lambda: log.append(("end",)))
    for name, *args in steps:
        try:
            result = getattr(glu, name)(t, *args)
        except Exception as exc:
            log.append(("raises", type(exc).__name__))
        else:
            if result is not None:
                log.append(("returns", "nan" if result != result else result))
    return log


_TRI = [("gluTessVertex", (0, 0, 0), 1), ("gluTessVertex", (1, 0, 0), 2),
        ("gluTessVertex", (1, 1, 0), 3)]
_API_CASES = {
    "vertex_outside_polygon": _TRI + [("gluTessEndPolygon",)],
    "vertex_outside_contour": [("gluTessBeginPolygon", None)] + _TRI + [("gluTessEndPolygon",)],
    "begin_polygon_twice": [("gluTessBeginPolygon", None), ("gluTessBeginPolygon", None)]
                           + _TRI + [("gluTessEndContour",), ("gluTessEndPolygon",)],
    "contour_outside_polygon": [("gluTessBeginContour",)] + _TRI
                               + [("gluTessEndContour",), ("gluTessEndPolygon",)],
    "ends_alone": [("gluTessEndContour",), ("gluTessEndPolygon",)],
    "nested_begins_delete": [("gluTessBeginPolygon", 5), ("gluTessBeginContour",),
                             ("gluTessBeginContour",)] + _TRI + [("gluTessBeginPolygon", 1)]
                            + _TRI + [("gluDeleteTess",)],
    "winding_values": [("gluTessProperty", 100140, v) for v in
                       (100130, 100135, 0, 1, -1, 100130.5, 1e20, float("nan"), 100134,
                        2 ** 32 + 100130, 100131)]
                      + [("gluGetTessProperty", 100140), ("gluGetTessProperty", 100141)],
    "tolerance_values": [("gluTessProperty", 100142, v) for v in (0.5, -0.1, 1.1, 1.0)]
                        + [("gluGetTessProperty", 100142),
                           ("gluTessProperty", 100142, float("nan")),
                           ("gluGetTessProperty", 100142)],
    "boundary_and_bad_enums": [("gluTessProperty", 100141, v) for v in (0.5, 0, 2)]
                              + [("gluGetTessProperty", 100141), ("gluTessProperty", 12345, 1),
                                 ("gluGetTessProperty", 12345)],
    "coord_too_large": [("gluTessBeginPolygon", None), ("gluTessBeginContour",),
                        ("gluTessVertex", (1e200, 0, 0), 1), ("gluTessVertex", (0, -1e300, 0), 2),
                        ("gluTessVertex", (5, 5, 5), 3), ("gluTessEndContour",),
                        ("gluTessEndPolygon",)],
    "bad_locations": [("gluTessBeginPolygon", None), ("gluTessBeginContour",),
                      ("gluTessVertex", (0, 0), 1), ("gluTessVertex", (0, 0, 0, 0), 1),
                      ("gluTessEndContour",), ("gluTessEndPolygon",)],
    "bad_callbacks": [("gluTessCallback", 12345, print), ("gluTessCallback", 100112, print),
                      ("gluTessCallback", 100100, None), ("gluTessCallback", 100100, 3.5)],
    "old_interface": [("gluBeginPolygon",)] + _TRI + [("gluNextContour", 100124)]
                     + [("gluTessVertex", (0, 0, 0), 4), ("gluTessVertex", (0, 1, 0), 5),
                        ("gluTessVertex", (-1, 1, 0), 6), ("gluEndPolygon",)],
    "old_empty_contours": [("gluBeginPolygon",), ("gluNextContour", 100124),
                           ("gluNextContour", 100124)] + _TRI
                          + [("gluNextContour", 100124), ("gluEndPolygon",)],
    "nan_vertex": [("gluTessBeginPolygon", None), ("gluTessBeginContour",),
                   ("gluTessVertex", (float("nan"), 0, 0), 1), ("gluTessVertex", (1, 0, 0), 2),
                   ("gluTessVertex", (1, 1, 0), 3), ("gluTessEndContour",),
                   ("gluTessEndPolygon",)],
    "normal_flips_the_fan": [("gluTessNormal", 0, 0, -1), ("gluTessBeginPolygon", None),
                             ("gluTessBeginContour",)] + _TRI
                            + [("gluTessEndContour",), ("gluTessEndPolygon",)],
    "numpy_and_ints": [("gluTessBeginPolygon", None), ("gluTessBeginContour",),
                       ("gluTessVertex", np.array([0, 0, 0], np.float32), 1),
                       ("gluTessVertex", [2, 0, 0], 2), ("gluTessVertex", np.array([[1, 3, 0]]), 3),
                       ("gluTessEndContour",), ("gluTessEndPolygon",)],
}


@pytest.mark.parametrize("case", sorted(_API_CASES))
def test_api_errors_as_libglu(case):
    """Out-of-order calls (tess.c's GotoState: the error, then recovery),
    GLU_INVALID_ENUM/VALUE, clamped coordinates, PyOpenGL's exceptions."""
    steps = _API_CASES[case]
    theirs = _api(pyglu, steps)
    assert _api(ffglu, steps) == theirs
    assert theirs  # (each case does report or draw something)


def test_invalid_winding_rule_falls_through_to_boundary_only():
    """tess.c has no break after the winding rules: an integer that names no
    rule sets GLU_TESS_BOUNDARY_ONLY (to value != 0), without an error."""
    for glu in (pyglu, ffglu):
        t = glu.gluNewTess()
        glu.gluTessProperty(t, glu.GLU_TESS_WINDING_RULE, 7)
        assert glu.gluGetTessProperty(t, glu.GLU_TESS_BOUNDARY_ONLY) == 1.0
        assert glu.gluGetTessProperty(t, glu.GLU_TESS_WINDING_RULE) == glu.GLU_TESS_WINDING_ODD


def test_exception_in_a_callback_is_reported_and_the_tessellation_goes_on():
    """As ctypes does with a PyOpenGL callback: reported (sys.unraisablehook),
    the call returns, later callbacks still come; a failing combine leaves the
    vertex without data, hence GLU_TESS_NEED_COMBINE_CALLBACK."""
    import sys

    def run(glu):
        log, reported = [], []
        hook, sys.unraisablehook = sys.unraisablehook, lambda a: reported.append(
            type(a.exc_value).__name__)
        try:
            t = glu.gluNewTess()

            def vertex(v):
                log.append(v)
                if v == (0, 1):
                    raise KeyError(v)

            def combine(c, d, w):
                raise RuntimeError("no")
            glu.gluTessCallback(t, glu.GLU_TESS_VERTEX, vertex)
            glu.gluTessCallback(t, glu.GLU_TESS_ERROR, log.append)
            glu.gluTessCallback(t, glu.GLU_TESS_COMBINE, combine)
            for contours in (SHAPES["convex"], SHAPES["star"]):
                glu.gluTessBeginPolygon(t, None)
                for k, contour in enumerate(contours):
                    glu.gluTessBeginContour(t)
                    for i, p in enumerate(contour):
                        glu.gluTessVertex(t, p, (k, i))
                    glu.gluTessEndContour(t)
                glu.gluTessEndPolygon(t)
        finally:
            sys.unraisablehook = hook
        return log, reported
    theirs = run(pyglu)
    assert run(ffglu) == theirs
    assert theirs[0][-1] == pyglu.GLU_TESS_NEED_COMBINE_CALLBACK and "KeyError" in theirs[1]


def test_error_strings_and_types():
    for code in range(100151, 100159):
        assert ffglu.gluErrorString(code) == pyglu.gluErrorString(code)
    t = ffglu.gluNewTess()
    assert isinstance(t, ffglu.GLUtesselator) and ffglu.GLUtesselatorObj is ffglu.GLUtesselator
    assert ffglu.gluGetTessProperty(t, ffglu.GLU_TESS_WINDING_RULE) == 100130.0
    for name in dir(pyglu):
        if name.startswith("GLU_TESS") or name in ("GLU_BEGIN", "GLU_VERTEX", "GLU_END",
                                                   "GLU_EDGE_FLAG", "GLU_CW", "GLU_CCW",
                                                   "GLU_INTERIOR", "GLU_EXTERIOR", "GLU_UNKNOWN"):
            assert getattr(ffglu, name) == getattr(pyglu, name), name


# -- pictures: drawn by glBegin/glVertex callbacks, on Mesa + libGLU and here ------------
def _tess_scene(shapes, winding, edge=False, in_list=False, mode=None, direct=None):
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluOrtho2D(-0.5, 10.5, -0.5, 10.5)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        if mode is not None:
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        t = glu.gluNewTess()
        glu.gluTessCallback(t, glu.GLU_TESS_BEGIN, gl.glBegin)
        glu.gluTessCallback(t, glu.GLU_TESS_END, gl.glEnd)
        if direct:  # fixedfunc.gl's own function as the callback, as PyOpenGL passes the data
            glu.gluTessCallback(t, glu.GLU_TESS_VERTEX, getattr(gl, direct))
            gl.glColor3f(0.9, 0.6, 0.2)
        else:
            glu.gluTessCallback(t, glu.GLU_TESS_VERTEX, lambda v: (gl.glColor3dv(v[3:]),
                                                                    gl.glVertex3dv(v[:3])))
        if edge:
            glu.gluTessCallback(t, glu.GLU_TESS_EDGE_FLAG, gl.glEdgeFlag)
        glu.gluTessCallback(t, glu.GLU_TESS_COMBINE, lambda c, d, w: c if direct else list(c) + [
            sum(w[i] * d[i][j] for i in range(4) if d[i] is not None) for j in (3, 4, 5)])
        glu.gluTessProperty(t, glu.GLU_TESS_WINDING_RULE, getattr(glu, winding))
        if in_list:
            gl.glNewList(1, gl.GL_COMPILE)
        for contours in shapes:
            glu.gluTessBeginPolygon(t, None)
            for contour in contours:
                glu.gluTessBeginContour(t)
                for x, y in contour:
                    v = [x, y, 0.0, x / 10.0, y / 10.0, 1.0 - x / 10.0]
                    if direct == "glVertex3fv":
                        v = np.array(v[:3], np.float32)
                    elif direct:
                        v = tuple(v[:3])
                    glu.gluTessVertex(t, v[:3], v)
                glu.gluTessEndContour(t)
            glu.gluTessEndPolygon(t)
        if in_list:
            gl.glEndList()
            gl.glCallList(1)
        glu.gluDeleteTess(t)
    return scene


_STAR = [[(0, 0), (5, 10), (10, 0), (0, 7), (10, 7)]]
_HOLED = [[(0, 0), (10, 0), (10, 10), (0, 10)], [(2, 2), (2, 8), (8, 5)], [(5, 1), (9, 1), (9, 9)]]


@pytest.mark.parametrize("winding", ["GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO"])
def test_tessellated_pictures(check, winding):
    check(_tess_scene([_STAR, _HOLED], winding))


@pytest.mark.parametrize("direct", ["glVertex3dv", "glVertex3fv"])
def test_gl_functions_as_the_callbacks(check, direct):
    """glBegin, glEnd, glEdgeFlag and glVertex3dv/3fv themselves registered,
    getting what PyOpenGL hands them (the mode, the flag, the vertex data:
    tuples, float32 arrays, the combine callback's float64 array)."""
    check(_tess_scene([_STAR, _HOLED], "GLU_TESS_WINDING_NONZERO", edge=True, mode="GL_LINE",
                      direct=direct))


def test_tessellated_outline_by_edge_flags_in_a_list(check):
    """Edge flags from the tessellator keep the interior edges out of the
    GL_LINE outline; tessellated into a display list."""
    check(_tess_scene([_HOLED, _STAR], "GLU_TESS_WINDING_POSITIVE", edge=True, in_list=True,
                      mode="GL_LINE"))


def test_nan_coordinates_end_the_polygon_without_a_crash():
    """libGLU follows a NULL region and crashes on many of these (so no
    comparison); here the polygon ends, and the tessellator goes on working."""
    rng = random.Random(3)
    nan = float("nan")
    for _ in range(60):
        contours = [[(rng.choice([nan, 1.0, 2.0, 0.0, 3.0]), float(rng.randint(0, 3)),
                      rng.choice([0.0, nan])) for _ in range(rng.randint(3, 8))]
                    for _ in range(rng.randint(1, 3))]
        _tessellate(ffglu, contours, winding=rng.choice(WINDINGS), edge=rng.random() < 0.5)
    t = ffglu.gluNewTess()
    ffglu.gluTessBeginPolygon(t, None)
    ffglu.gluTessBeginContour(t)
    for p in [(nan, 1, 0), (0, 0, 0), (3, 3, nan), (2, 1, nan), (1e300, 1, nan), (-1e300, 0, nan)]:
        ffglu.gluTessVertex(t, p)
    ffglu.gluTessEndContour(t)
    ffglu.gluTessEndPolygon(t)
    assert ffglu.gluGetTessProperty(t, ffglu.GLU_TESS_WINDING_RULE) == 100130.0
    _same(SHAPES["star"], edge=True)
