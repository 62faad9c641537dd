"""GLU NURBS (issue 12) against Mesa + libGLU through PyOpenGL.

fixedfunc's NURBS make the GL calls libGLU makes (the same Bezier control
points to glMap1f/glMap2f, the same grids, fans, strips and glEvalCoord2f
parameters), so what Mesa's evaluators draw is compared exactly: the
feedback buffers value for value, and the pixels.
"""
import numpy as np
import pytest

import fixedfunc
from fixedfunc import testing

U4 = [0, 0, 0, 0, 1, 1, 1, 1]
P5 = [[-3, -2, 0], [-2, 2, 0], [0, -3, 1], [1, 3, 0], [3, -1, 0]]
P7 = P5 + [[3.5, 2, 0], [2, 3, 0]]
MULTI_S, MULTI_T = [0, 0, 0, 0, 1, 2, 3, 3, 3, 3], [0, 0, 0, 0, 0.5, 1, 1, 1, 1]


def _grid(nu, nv, rational=False):
    c = np.zeros((nu, nv, 4 if rational else 3), np.float32)
    for u in range(nu):
        for v in range(nv):
            x, y = -3 + 6 * u / (nu - 1), -3 + 6 * v / (nv - 1)
            z = 2.0 * np.sin(u * 1.3) * np.cos(v * 0.9)
            w = 1.0 + 0.3 * ((u + v) % 2) if rational else 1.0
            c[u, v] = (x * w, y * w, z * w, w) if rational else (x, y, z)
    return c


def _view(gl, persp):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if persp:
        gl.glFrustum(-1, 1, -1, 1, 1.5, 20)
    else:
        gl.glOrtho(-4, 4, -4, 4, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    if persp:
        gl.glTranslatef(0, 0, -6)
        gl.glRotatef(30, 1, 0.5, 0.2)


def _props(glu, n, props):
    for p, v in props:
        glu.gluNurbsProperty(n, getattr(glu, p), getattr(glu, v) if isinstance(v, str) else v)


def curve(knots, points, target="GL_MAP1_VERTEX_3", props=(), persp=False, extra=None):
    def scene(gl, glu):
        _view(gl, persp)
        n = glu.gluNewNurbsRenderer()
        _props(glu, n, props)
        glu.gluBeginCurve(n)
        if extra:
            extra(gl, glu, n)
        glu.gluNurbsCurve(n, np.array(knots, np.float32), np.array(points, np.float32),
                          getattr(gl, target))
        glu.gluEndCurve(n)
    return scene


def surface(sk, tk, ctl, target="GL_MAP2_VERTEX_3", props=(), extra=None, pre=None):
    def scene(gl, glu):
        _view(gl, True)
        n = glu.gluNewNurbsRenderer()
        _props(glu, n, props)
        if pre:
            pre(gl, glu, n)
        glu.gluBeginSurface(n)
        if extra:
            extra(gl, glu, n)
        glu.gluNurbsSurface(n, np.array(sk, np.float32), np.array(tk, np.float32), ctl,
                            getattr(gl, target))
        glu.gluEndSurface(n)
    return scene


def _color_map(gl, glu, n):
    c = np.array([[[u / 3.0, v / 3.0, 0.5, 1.0] for v in range(4)] for u in range(4)], np.float32)
    glu.gluNurbsSurface(n, np.array(U4, np.float32), np.array(U4, np.float32), c,
                        gl.GL_MAP2_COLOR_4)


def _texture_map(gl, glu, n):  # (a smaller domain: only the patches inside it are drawn)
    c = np.array([[[0, 0], [0, 1]], [[1, 0], [1, 1]]], np.float32)
    glu.gluNurbsSurface(n, np.array([0, 0, 1, 1], np.float32), np.array([0, 0, 1, 1], np.float32),
                        c, gl.GL_MAP2_TEXTURE_COORD_2)


def _curve_color(gl, glu, n):
    glu.gluNurbsCurve(n, np.array([0, 0, 1, 1], np.float32),
                      np.array([[1, 0, 0, 1], [0, 0, 1, 1]], np.float32), gl.GL_MAP1_COLOR_4)


def _curve_color_cut(gl, glu, n):
    glu.gluNurbsCurve(n, np.array([0, 0, 0, 0.3, 0.7, 1, 1, 1], np.float32),
                      np.linspace(0, 1, 20).reshape(5, 4).astype(np.float32), gl.GL_MAP1_COLOR_4)


def _surface_color_cut(gl, glu, n):
    glu.gluNurbsSurface(n, np.array([0, 0, 0, 1.2, 3, 3, 3], np.float32),
                        np.array([0, 0, 0.6, 1, 1], np.float32),
                        np.linspace(0, 1, 48).reshape(4, 3, 4).astype(np.float32),
                        gl.GL_MAP2_COLOR_4)


def _sampling_matrices(gl, glu, n):
    glu.gluNurbsProperty(n, glu.GLU_AUTO_LOAD_MATRIX, gl.GL_FALSE)
    model = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, -8, 1]], np.float32)
    proj = np.array([[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, -1, -1], [0, 0, -2, 0]], np.float32)
    glu.gluLoadSamplingMatrices(n, model, proj, (0, 0, 200, 100))


def _border_trim(points):
    def pre(gl, glu, n):
        glu.gluNurbsProperty(n, glu.GLU_SAMPLING_TOLERANCE, 10.0)

    def extra(gl, glu, n):
        glu.gluBeginTrim(n)
        glu.gluPwlCurve(n, np.array(points, np.float32), glu.GLU_MAP1_TRIM_2)
        glu.gluEndTrim(n)
    return pre, extra


def _lit(gl, glu, n):
    for cap in (gl.GL_AUTO_NORMAL, gl.GL_LIGHTING, gl.GL_LIGHT0):
        gl.glEnable(cap)


TOL10 = ("GLU_SAMPLING_TOLERANCE", 10.0)
EDGE_TRIM = _border_trim([[0, 0], [0.4, 0], [1.5, 0], [3, 0], [3, 0.3], [3, 1], [2.2, 1], [0, 1],
                          [0, 0.6], [0, 0]])
RATIONAL_ARC = [[-3, 0, 0, 1], [-1, 2, 0, 0.5], [0, 0, 0, 1], [1, -2, 0, 0.5], [3, 0, 0, 1]]
SCENES = {
    # curves: orders 2 to 5, uniform and not, an interior double knot, rational
    "curve_order4": curve([0, 0, 0, 0, 1, 2, 2, 2, 2], P5),
    "curve_order2": curve([0, 0, 1, 2, 3, 4, 4], P5),
    "curve_order3_nonuniform": curve([0, 0, 0, 0.3, 1.7, 2.5, 2.5, 2.5], P5),
    "curve_order5": curve([0, 0, 0, 0, 0, 1, 1, 1, 1, 1], P5),
    "curve_double_knot": curve([0, 0, 0, 0, 1, 1, 2, 3, 3, 3, 3], P7),
    "curve_perspective": curve([0, 0, 0, 0, 1, 2, 2, 2, 2], P5, persp=True),
    "curve_rational": curve([0, 0, 0, 1, 1, 2, 2, 2], RATIONAL_ARC, "GL_MAP1_VERTEX_4"),
    "curve_tolerance": curve([0, 0, 0, 0, 1, 2, 2, 2, 2], P5, props=[("GLU_SAMPLING_TOLERANCE", 5.0)]),
    "curve_parametric": curve([0, 0, 0, 0, 1, 2, 2, 2, 2], P5, props=[
        ("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"), ("GLU_SAMPLING_TOLERANCE", 2.0)]),
    "curve_domain": curve([0, 0, 0, 0, 1, 2, 2, 2, 2], P5, props=[
        ("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 7.0)]),
    "curve_object_path": curve([0, 0, 0, 0, 1, 2, 2, 2, 2], P5, props=[
        ("GLU_SAMPLING_METHOD", "GLU_OBJECT_PATH_LENGTH")]),
    "curve_culled": curve([0, 0, 0, 0, 1, 2, 3, 3, 3, 3],
                          [[-9, 0, 0], [-7, 1, 0], [-6, 0, 0], [0, 1, 0], [2, 2, 0], [3, 0, 0]],
                          props=[("GLU_CULLING", 1.0)]),
    # surfaces: the Red Book's bicubic, interior knots, orders 2 x 3, rational
    "surface_bicubic": surface(U4, U4, _grid(4, 4)),
    "surface_multi": surface(MULTI_S, MULTI_T, _grid(6, 5)),
    "surface_order2x3": surface([0, 0, 1, 2, 3, 3], [0, 0, 0, 1, 2, 2, 2], _grid(4, 4)),
    "surface_rational": surface(U4, [0, 0, 0, 1, 1, 1], _grid(4, 3, True), "GL_MAP2_VERTEX_4"),
    "surface_tolerance": surface(MULTI_S, MULTI_T, _grid(6, 5), props=[TOL10]),
    # a step under 1/U_STEP of the patch: libGLU's sampling subdivision, its
    # cut arcs and the slivers it emits where a cut splits a boundary segment
    "surface_subdivided": surface(MULTI_S, MULTI_T, _grid(6, 5), props=[
        TOL10, ("GLU_U_STEP", 3.0), ("GLU_V_STEP", 3.0)]),
    "surface_parametric": surface(U4, U4, _grid(4, 4), props=[
        ("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"), ("GLU_PARAMETRIC_TOLERANCE", 0.2)]),
    "surface_domain": surface(U4, U4, _grid(4, 4), props=[
        ("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 5.0), ("GLU_V_STEP", 3.0)]),
    "surface_object_path": surface(U4, U4, _grid(4, 4), props=[
        ("GLU_SAMPLING_METHOD", "GLU_OBJECT_PATH_LENGTH"), ("GLU_SAMPLING_TOLERANCE", 0.5)]),
    "surface_object_parametric": surface(U4, U4, _grid(4, 4), props=[
        ("GLU_SAMPLING_METHOD", "GLU_OBJECT_PARAMETRIC_ERROR"),
        ("GLU_PARAMETRIC_TOLERANCE", 0.05)]),
    "surface_outline_polygon": surface(U4, U4, _grid(4, 4), props=[
        ("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"), TOL10]),
    "surface_outline_patch": surface(MULTI_S, MULTI_T, _grid(6, 5), props=[
        ("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH"), TOL10]),
    "surface_texture_domain": surface(MULTI_S, MULTI_T, _grid(6, 5), extra=_texture_map),
    "surface_sampling_matrices": surface(U4, U4, _grid(4, 4), pre=_sampling_matrices),
    # trimmed by one counterclockwise loop round the domain's edge: libGLU
    # keeps the loop's points as the patches' edges (exact)
    "surface_trimmed_edge": surface(MULTI_S, MULTI_T, _grid(6, 5), pre=EDGE_TRIM[0],
                                    extra=EDGE_TRIM[1]),
    "surface_culled": surface(MULTI_S, MULTI_T, _grid(6, 5) * np.float32([3, 1, 1]),
                              props=[("GLU_CULLING", 1.0)]),
    # maps with other breakpoints than the vertices': libGLU cuts each map's
    # piece to the common one (curve.cc/patch.cc keep the piece below the
    # first cut and above the second, and a step of -0.0 gives a (long) of
    # LONG_MIN whose low 32 bits, 1, glMapGrid1f gets) - then the colors
    "curve_color_cut": curve([0] * 6 + [1] * 6, np.random.default_rng(0).uniform(-3, 3, (6, 3)),
                             persp=True, props=[("GLU_SAMPLING_TOLERANCE", 20.0)],
                             extra=_curve_color_cut),
    "surface_color_cut": surface(MULTI_S, MULTI_T, _grid(6, 5), props=[TOL10],
                                 extra=_surface_color_cut),
    # (last: after an evaluated color Mesa's current color is left at vbo_exec's
    # zeros, which fixedfunc does not copy - README's deviations; what follows
    # these is lit or colored by its own map)
    "curve_color": curve([0, 0, 0, 0, 1, 2, 2, 2, 2], P5, extra=_curve_color),
    "surface_color": surface(U4, U4, _grid(4, 4), extra=_color_map),
    "surface_lit": surface(U4, U4, _grid(4, 4), pre=_lit),
}


def _feedback(names):
    def probe(gl, glu):
        gl.glViewport(0, 0, 64, 64)
        out = []
        for name in names:
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
            buf = gl.glFeedbackBuffer(150000, gl.GL_3D_COLOR)
            gl.glRenderMode(gl.GL_FEEDBACK)
            SCENES[name](gl, glu)
            items = gl.glRenderMode(gl.GL_RENDER)
            gl.glPopAttrib()
            out.append((len(items), np.array(buf, np.float32)))
        return out
    return probe


@pytest.fixture(scope="module")
def expected_feedback():
    return dict(zip(SCENES, testing.run_mesa(_feedback(list(SCENES)), 64, 64)))


def test_feedback_is_mesa_and_libglu_value_for_value(expected_feedback, backend):
    """Every scene's GL_3D_COLOR feedback, each vertex's window position and
    color, equals Mesa's under libGLU (a different step count, parameter or
    control point would change it)."""
    actual = dict(zip(SCENES, testing.run_fixedfunc(_feedback(list(SCENES)), backend, 64, 64)))
    for name in SCENES:
        (n_exp, exp), (n_act, act) = expected_feedback[name], actual[name]
        assert n_exp >= 2, name
        assert n_act == n_exp, name
        np.testing.assert_array_equal(act, exp, err_msg=name)


@pytest.mark.parametrize("name", ["surface_lit", "surface_outline_patch", "curve_rational",
                                  "surface_multi"])
def test_pixels_match(check, name):
    check(SCENES[name], 64, 64, off_threshold=0, max_off_fraction=0.0)


def _trim_c(gl, glu, hole=None, edge=True):
    """The Red Book's trim.c at 128 x 128: a hole of a NURBS and a pwl curve
    (or the pwl loops ``hole``; without the edge loop if not ``edge``)."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    glu.gluPerspective(45.0, 1.0, 3.0, 8.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0, 0, -5)
    gl.glRotatef(330, 1, 0, 0)
    gl.glScalef(0.5, 0.5, 0.5)
    for cap in (gl.GL_LIGHTING, gl.GL_LIGHT0, gl.GL_DEPTH_TEST, gl.GL_AUTO_NORMAL, gl.GL_NORMALIZE):
        gl.glEnable(cap)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.7, 0.7, 0.7, 1])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1, 1, 1, 1])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SHININESS, [100.0])
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    ctl = np.array([[[2 * (u - 1.5), 2 * (v - 1.5), 3.0 if u in (1, 2) and v in (1, 2) else -3.0]
                     for v in range(4)] for u in range(4)], np.float32)
    n = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(n, glu.GLU_SAMPLING_TOLERANCE, 25.0)
    glu.gluBeginSurface(n)
    glu.gluNurbsSurface(n, K4, K4, ctl, gl.GL_MAP2_VERTEX_3)
    if edge:
        glu.gluBeginTrim(n)
        glu.gluPwlCurve(n, np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]], np.float32),
                        glu.GLU_MAP1_TRIM_2)
        glu.gluEndTrim(n)
    glu.gluBeginTrim(n)
    if hole is not None:
        for k, loop in enumerate(hole):
            if k:
                glu.gluEndTrim(n)
                glu.gluBeginTrim(n)
            glu.gluPwlCurve(n, np.array(loop, np.float32), glu.GLU_MAP1_TRIM_2)
    else:
        glu.gluNurbsCurve(n, K4, np.array([[0.25, 0.5], [0.25, 0.75], [0.75, 0.75],
                                           [0.75, 0.5]], np.float32), glu.GLU_MAP1_TRIM_2)
        glu.gluPwlCurve(n, np.array([[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]], np.float32),
                        glu.GLU_MAP1_TRIM_2)
    glu.gluEndTrim(n)
    glu.gluEndSurface(n)


def test_trimmed_hole_is_exact(check):
    """A hole: libGLU's monotone pieces (split where the hole turns back,
    the split lines stepped as splitarcs.cc steps them, arc_split's
    degenerate triangles), each piece's gridWrap grid, sampleMonoPoly's fans
    and evalRBArray's glEvalMesh2 rows: the same GL calls as libGLU's, so
    every pixel equal."""
    check(_trim_c, 128, 128, off_threshold=0, max_off_fraction=0.0)


_TWO_HOLES = [[[0.1, 0.1], [0.15, 0.3], [0.3, 0.12], [0.1, 0.1]],
              [[0.6, 0.6], [0.65, 0.85], [0.85, 0.7], [0.6, 0.6]]]


@pytest.mark.parametrize("hole,size", [
    ([[[0.3, 0.3], [0.5, 0.7], [0.7, 0.3], [0.3, 0.3]]], 128),
    ([[[0.3, 0.3], [0.3, 0.6], [0.6, 0.6], [0.6, 0.3], [0.3, 0.3]]], 128),
    ([[[0.2, 0.5], [0.45, 0.8], [0.7, 0.45], [0.42, 0.15], [0.2, 0.5]]], 128),
    (_TWO_HOLES, 128), (_TWO_HOLES, 48)],
    ids=["triangle", "square", "diamond", "two", "two-48px"])
def test_pwl_holes_are_exact(check, hole, size):
    """pwl holes (clockwise loops) whose corners lie on the split lines
    (libGLU splits there: a piece above and one below a hole, a square's
    pieces rectangles for triangulateRectGen), pieces two grid lines wide
    (monoTriangulationFunBackend), a ring fan with one interior u-cusp
    (connectDiagonal_2slines), at 48 px a piece whose grid is two lines
    each way (sampleMonoPoly's triangulateConvexPoly): every pixel equal."""
    check(lambda gl, glu: _trim_c(gl, glu, hole), size, size, off_threshold=0,
          max_off_fraction=0.0)


@pytest.mark.parametrize("island", [
    [[0.3, 0.3], [0.7, 0.3], [0.5, 0.7], [0.3, 0.3]],
    [[0.3, 0.3], [0.6, 0.3], [0.6, 0.6], [0.3, 0.6], [0.3, 0.3]],
    [[0.2, 0.2], [0.5, 0.35], [0.8, 0.2], [0.65, 0.5], [0.8, 0.8], [0.5, 0.65], [0.2, 0.8],
     [0.35, 0.5], [0.2, 0.2]],
    [[0.2, 0.2], [0.8, 0.2], [0.8, 0.8], [0.6, 0.8], [0.6, 0.4], [0.4, 0.4], [0.4, 0.8],
     [0.2, 0.8], [0.2, 0.2]],
    ([[0.2, 0.2], [0.8, 0.2], [0.8, 0.8], [0.2, 0.8], [0.2, 0.2]],
     [[0.4, 0.4], [0.4, 0.6], [0.6, 0.6], [0.6, 0.4], [0.4, 0.4]]),
    ([[0.2, 0.2], [0.8, 0.2], [0.8, 0.8], [0.2, 0.8], [0.2, 0.2]],
     [[0.4, 0.4], [0.5, 0.6], [0.6, 0.4], [0.4, 0.4]]),
    ([[0.1, 0.1], [0.4, 0.1], [0.25, 0.4], [0.1, 0.1]],
     [[0.5, 0.5], [0.9, 0.55], [0.7, 0.9], [0.5, 0.5]]),
    ([[0, 0], [1, 0], [1, 1], [0.6, 1], [0.5, 0.7], [0.4, 1], [0, 1], [0, 0]],
     [[0.4, 0.4], [0.5, 0.6], [0.6, 0.4], [0.4, 0.4]]),
    [[0, 0], [1, 0], [1, 0.5], [0, 0.5], [0, 0]]],
    ids=["triangle", "square", "star", "U", "square-holed", "triangle-holed", "two",
         "notched-edge-holed", "lower-half"])
def test_an_island_is_exact(check, island):
    """One counterclockwise loop inside the domain and no edge loop: libGLU
    slices just that loop (sampleMonoPoly, or triangulateRectGen for the
    square), split first where a concave one turns back in t (the star's
    and the U's pieces) or where a hole inside it does; two islands (the
    same triangles; their order, libGLU's bin order, not followed); loops
    along part of the domain's edge (a notched edge loop with a hole, the
    lower half): every pixel equal."""
    loops = list(island) if isinstance(island, tuple) else [island]
    check(lambda gl, glu: _trim_c(gl, glu, loops, edge=False), 128, 128, off_threshold=0,
          max_off_fraction=0.0)


def test_display_list_compiles_the_evaluator_calls(check):
    """Inside glNewList libGLU's glMap/glEvalMesh/glEvalCoord calls are
    compiled (the matrices are read when the surface begins)."""
    def scene(gl, glu):
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        SCENES["surface_lit"](gl, glu)
        gl.glEndList()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glCallList(lst)
    check(scene, 64, 64, off_threshold=0, max_off_fraction=0.0)


# -- the API: errors through the callback, properties, PyOpenGL's forms -------------------------
K4 = np.array(U4, np.float32)
C4 = np.array([[0, 0, 0], [1, 1, 0], [2, -1, 0], [3, 0, 0]], np.float32)
S4 = np.zeros((4, 4, 3), np.float32)
LINE = np.array([[0, 0], [1, 0]], np.float32)
PROPS = ("GLU_AUTO_LOAD_MATRIX", "GLU_CULLING", "GLU_SAMPLING_METHOD", "GLU_SAMPLING_TOLERANCE",
         "GLU_PARAMETRIC_TOLERANCE", "GLU_U_STEP", "GLU_V_STEP", "GLU_DISPLAY_MODE",
         "GLU_NURBS_MODE")


def _errors(gl, glu):
    out = []
    n = glu.gluNewNurbsRenderer()
    glu.gluNurbsCallback(n, glu.GLU_NURBS_ERROR, lambda e: out.append(int(e)))
    v3, trim2 = gl.GL_MAP1_VERTEX_3, glu.GLU_MAP1_TRIM_2

    def knots(*k):
        return np.array(k, np.float32)
    steps = {
        "end curve alone": lambda: glu.gluEndCurve(n),
        "end surface alone": lambda: glu.gluEndSurface(n),
        "end trim alone": lambda: glu.gluEndTrim(n),
        "begin curve twice": lambda: (glu.gluBeginCurve(n), glu.gluBeginCurve(n),
                                      glu.gluNurbsCurve(n, K4, C4, v3), glu.gluEndCurve(n)),
        "begin surface twice": lambda: (glu.gluBeginSurface(n), glu.gluBeginSurface(n),
                                        glu.gluEndSurface(n)),
        "empty curve": lambda: (glu.gluBeginCurve(n), glu.gluEndCurve(n)),
        "decreasing knots": lambda: (glu.gluBeginCurve(n), glu.gluNurbsCurve(
            n, knots(0, 0, 0, 0, 2, 1, 1, 1), C4, v3), glu.gluEndCurve(n)),
        "empty knot range": lambda: (glu.gluBeginCurve(n), glu.gluNurbsCurve(
            n, knots(1, 1, 1, 1, 1, 1, 1, 1), C4, v3), glu.gluEndCurve(n)),
        "surface knots": lambda: (glu.gluBeginSurface(n), glu.gluNurbsSurface(
            n, knots(0, 0, 0, 0, 1, 0.5, 1, 1), K4, S4, gl.GL_MAP2_VERTEX_3),
            glu.gluEndSurface(n)),
        "trim outside a surface": lambda: (glu.gluBeginTrim(n), glu.gluEndTrim(n),
                                           glu.gluEndSurface(n)),
        "empty trim": lambda: (glu.gluBeginSurface(n), glu.gluBeginTrim(n), glu.gluEndTrim(n),
                               glu.gluNurbsSurface(n, K4, K4, S4, gl.GL_MAP2_VERTEX_3),
                               glu.gluEndSurface(n)),
        "unended trim": lambda: (glu.gluBeginSurface(n), glu.gluBeginTrim(n),
                                 glu.gluEndSurface(n)),
        "pwl outside a trim": lambda: (glu.gluBeginSurface(n), glu.gluPwlCurve(n, LINE, trim2),
                                       glu.gluEndSurface(n)),
        "pwl in a curve": lambda: (glu.gluBeginCurve(n), glu.gluPwlCurve(n, LINE, trim2),
                                   glu.gluEndCurve(n)),
        "mixed trim curve": lambda: (
            glu.gluBeginSurface(n), glu.gluNurbsSurface(n, K4, K4, S4, gl.GL_MAP2_VERTEX_3),
            glu.gluBeginTrim(n), glu.gluBeginCurve(n), glu.gluPwlCurve(n, LINE, trim2),
            glu.gluNurbsCurve(n, knots(0, 0, 1, 1), LINE[::-1].copy(), trim2),
            glu.gluEndCurve(n), glu.gluEndTrim(n), glu.gluEndSurface(n)),
        "bad property": lambda: glu.gluNurbsProperty(n, 12345, 1.0),
        "bad sampling method": lambda: glu.gluNurbsProperty(n, glu.GLU_SAMPLING_METHOD, 7.0),
        "bad display mode": lambda: glu.gluNurbsProperty(n, glu.GLU_DISPLAY_MODE, 7.0),
        "bad nurbs mode": lambda: glu.gluNurbsProperty(n, glu.GLU_NURBS_MODE, 7.0),
        "get bad property": lambda: out.append(glu.gluGetNurbsProperty(n, 12345)),
    }
    for name, step in steps.items():
        out.append(name)
        step()
    try:
        glu.gluNurbsCallback(n, 12345, lambda *a: None)
    except ValueError as e:
        out.append(str(e))
    props = [glu.gluGetNurbsProperty(n, getattr(glu, p)) for p in PROPS]
    for p, v in (("GLU_SAMPLING_METHOD", glu.GLU_OBJECT_PATH_LENGTH), ("GLU_U_STEP", -3.0),
                 ("GLU_DISPLAY_MODE", glu.GLU_OUTLINE_PATCH), ("GLU_CULLING", 2.5),
                 ("GLU_NURBS_MODE", glu.GLU_NURBS_TESSELLATOR), ("GLU_SAMPLING_TOLERANCE", 0.3)):
        glu.gluNurbsProperty(n, getattr(glu, p), v)
    props += [glu.gluGetNurbsProperty(n, getattr(glu, p)) for p in PROPS]
    value = np.zeros(1, np.float32)
    glu.gluGetNurbsProperty(n, glu.GLU_U_STEP, value)
    out += [props, float(value[0])]
    checks = [lambda order=order: glu.gluNurbsCurve(n, np.zeros(order + 4, np.float32), C4, v3)
              for order in (0, 9)]  # PyOpenGL's own checks, before libGLU sees the curve
    checks += [lambda: glu.gluNurbsCurve(n, K4, C4.reshape(-1), v3),
               lambda: glu.gluNurbsSurface(n, K4, K4, C4, gl.GL_MAP2_VERTEX_3),
               lambda: glu.gluNurbsCurve(n, K4[::-1].copy(), C4, v3),
               lambda: glu.gluPwlCurve(n, LINE, 12345),
               lambda: glu.gluPwlCurve(n, np.zeros((2, 3), np.float32), glu.GLU_MAP1_TRIM_3)]
    for check in checks:
        try:
            check()
        except Exception as e:  # noqa: BLE001  (OpenGL.error.GLUError / fixedfunc's)
            out.append((type(e).__name__, str(e)))
    glu.gluDeleteNurbsRenderer(n)
    return out


def test_errors_properties_and_pyopengl_checks():
    """libGLU's GLU_NURBS_ERRORn codes through the error callback, in its
    order (misplaced begin/end, knot errors, trims), GLU_INVALID_ENUM/VALUE
    for properties, gluGetNurbsProperty's values before and after setting
    them, and PyOpenGL's GLUError for an order it refuses."""
    expected = testing.run_mesa(_errors)
    assert testing.run_fixedfunc(_errors) == expected
    assert sum(isinstance(x, int) and x > 100250 for x in expected) >= 15


def test_error_strings_and_surface():
    from fixedfunc import glu
    from OpenGL import GLU
    for code in range(100251, 100288):
        assert glu.gluErrorString(code) == GLU.gluErrorString(code)
    for name in dir(GLU):
        if name.startswith("GLU_") and ("NURBS" in name or name.startswith(("GLU_MAP1_TRIM",
                                                                            "GLU_OUTLINE"))):
            assert getattr(glu, name) == int(getattr(GLU, name)), name
    assert fixedfunc.glu.GLUnurbs is glu.GLUnurbsObj


# -- GLU_NURBS_TESSELLATOR mode: the callbacks, with libGLU's own evaluator -----------------------
TESSELLATED = ["curve_order4", "curve_rational", "curve_color", "surface_bicubic", "surface_multi",
               "surface_rational", "surface_color", "surface_texture_domain",
               "surface_outline_patch", "surface_domain", "surface_parametric"]


def _callbacks(names, data):
    """Each scene in GLU_NURBS_TESSELLATOR mode: the callbacks in order, with
    their values (and user data), and which maps it left enabled."""
    def probe(gl, glu):
        results = []
        for name in names:
            out = []
            new = glu.gluNewNurbsRenderer

            def tessellator():
                n = new()
                glu.gluNurbsProperty(n, glu.GLU_NURBS_MODE, glu.GLU_NURBS_TESSELLATOR)
                if data:
                    glu.gluNurbsCallbackData(n, {"user": name})
                    for which, tag in (("BEGIN", "B"), ("VERTEX", "V"), ("COLOR", "C")):
                        glu.gluNurbsCallback(
                            n, getattr(glu, f"GLU_NURBS_{which}_DATA"),
                            lambda v, d, tag=tag: out.append((tag, np.array(v).tolist(), d)))
                    glu.gluNurbsCallback(n, glu.GLU_NURBS_END_DATA, lambda d: out.append(("E", d)))
                    return n
                for which, tag in (("BEGIN", "B"), ("VERTEX", "V"), ("NORMAL", "N"),
                                   ("COLOR", "C")):
                    glu.gluNurbsCallback(n, getattr(glu, f"GLU_NURBS_{which}"),
                                         lambda v, tag=tag: out.append((tag, np.array(v).tolist())))
                glu.gluNurbsCallback(n, glu.GLU_NURBS_TEXTURE_COORD,  # (a C pointer, in PyOpenGL)
                                     lambda p: out.append(("T", [p[0], p[1]])))
                glu.gluNurbsCallback(n, glu.GLU_NURBS_END, lambda: out.append(("E",)))
                return n
            glu.gluNewNurbsRenderer = tessellator
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
            gl.glFeedbackBuffer(1000, gl.GL_3D)
            gl.glRenderMode(gl.GL_FEEDBACK)
            try:
                SCENES[name](gl, glu)
            finally:
                glu.gluNewNurbsRenderer = new
            out.append(len(gl.glRenderMode(gl.GL_RENDER)))  # (nothing drawn)
            out.append([bool(gl.glIsEnabled(c)) for c in (gl.GL_MAP1_VERTEX_3, gl.GL_MAP1_VERTEX_4,
                                                          gl.GL_MAP2_VERTEX_3)])
            gl.glPopAttrib()
            results.append(out)
        return results
    return probe


@pytest.mark.parametrize("data", [False, True], ids=["plain", "data"])
def test_tessellator_mode_callbacks_are_libglus(data):
    """GLU_NURBS_BEGIN/VERTEX/NORMAL/COLOR/TEXTURE_COORD/END (and the _DATA
    forms with gluNurbsCallbackData's object): the same primitives, the same
    vertices, normals (from the partials, a normal callback being set),
    colors and texture coordinates, equal to the last bit (libGLU's
    insurfeval.cc/incurveeval.cc evaluator, in GLfloat as it computes);
    nothing drawn, and a curve's maps left enabled as libGLU leaves them."""
    expected = testing.run_mesa(_callbacks(TESSELLATED, data), 64, 64)
    actual = testing.run_fixedfunc(_callbacks(TESSELLATED, data), width=64, height=64)
    for name, e, a in zip(TESSELLATED, expected, actual):
        assert sum(1 for x in e[:-2] if x[0] == "V") >= 3 and e[-2] == 0, name
        assert a == e, name


def test_a_lone_clockwise_trim_leaves_nothing():
    """libGLU keeps what is inside counterclockwise loops and outside
    clockwise ones: a surface trimmed by one clockwise loop draws nothing
    (a counterclockwise one keeps its inside: drawn, compared above at an
    allowance through trim.c's edge loop)."""
    def probe(gl, glu):
        gl.glViewport(0, 0, 64, 64)
        out = []
        for loop in ([[0.2, 0.2], [0.2, 0.8], [0.8, 0.8], [0.8, 0.2], [0.2, 0.2]],
                     [[0, 0], [0, 1], [1, 1], [1, 0], [0, 0]]):
            n = glu.gluNewNurbsRenderer()
            gl.glFeedbackBuffer(10000, gl.GL_2D)
            gl.glRenderMode(gl.GL_FEEDBACK)
            glu.gluBeginSurface(n)
            glu.gluNurbsSurface(n, K4, K4, _grid(4, 4), gl.GL_MAP2_VERTEX_3)
            glu.gluBeginTrim(n)
            glu.gluPwlCurve(n, np.array(loop, np.float32), glu.GLU_MAP1_TRIM_2)
            glu.gluEndTrim(n)
            glu.gluEndSurface(n)
            out.append(len(gl.glRenderMode(gl.GL_RENDER)))
        n = glu.gluNewNurbsRenderer()  # (and untrimmed, the same surface is there)
        gl.glFeedbackBuffer(10000, gl.GL_2D)
        gl.glRenderMode(gl.GL_FEEDBACK)
        glu.gluBeginSurface(n)
        glu.gluNurbsSurface(n, K4, K4, _grid(4, 4), gl.GL_MAP2_VERTEX_3)
        glu.gluEndSurface(n)
        out.append(len(gl.glRenderMode(gl.GL_RENDER)))
        return out
    expected = testing.run_mesa(probe, 64, 64)
    assert testing.run_fixedfunc(probe, width=64, height=64) == expected
    assert expected[:2] == [0, 0] and expected[2] > 4
