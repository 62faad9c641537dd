"""Phong shading, glShadeModel(GL_PHONG_WIN) (GL_WIN_phong_shading).

Mesa has no per-pixel lighting, but its per-vertex lighting is the
reference all the same: a surface drawn by fixedfunc as two big triangles
with GL_PHONG_WIN must look like the same surface drawn by Mesa as a grid
with a vertex on every pixel center, GL_SMOOTH, each vertex given the
attributes the big triangles interpolate there (position, normal, color,
material).  Mesa then lights every pixel center itself.  The surfaces are
chosen so that those attributes are exactly linear over each big triangle
(a plane; normals, colors and materials given per corner), so both sides
light the same inputs.

They cannot agree to the bit: fixedfunc's inputs are interpolated by the
rasterizer in float, Mesa's computed in Python in double, and a color near
a rounding boundary of the 8-bit frame then lands on either side of it.
The tests that meet it allow 1/255 in any channel (measured: at most 15
pixels, a mean far below 1/255), that rounding and nothing else; the rest
are exact.
"""
import numpy as np
import pytest

from fixedfunc import testing

GL_PHONG_WIN, GL_PHONG_HINT_WIN = 0x80EA, 0x80EB
W = H = 48
# Corners of the patch, on pixel centers, and its two triangles (the
# diagonal from corner 0 to corner 2).
CORNERS = np.array([(0.5, 0.5), (W - 0.5, 0.5), (W - 0.5, H - 0.5), (0.5, H - 0.5)])
TRIANGLES = ((0, 1, 2), (0, 2, 3))
MAX_DIFF = 1       # /255, in any channel of any pixel (the rounding above)
MAX_MEAN = 0.05    # /255, over all pixels and channels
ROUNDING = ("inputs interpolated in float by the rasterizer against Mesa's computed in "
            "double: a color at an 8-bit rounding boundary lands either side (module doc)")


# -- the surfaces --------------------------------------------------------------------
def _weights(x, y):
    """Which big triangle holds window point (x, y), and its barycentric weights."""
    for tri in TRIANGLES:
        a, b, c = CORNERS[list(tri)]
        m = np.array([[a[0], b[0], c[0]], [a[1], b[1], c[1]], [1.0, 1.0, 1.0]])
        w = np.linalg.solve(m, [x, y, 1.0])
        if (w >= -1e-12).all():
            return tri, w
    raise AssertionError((x, y))


def _grid():
    """Mesa's dense grid: per pixel center, (triangle, weights); and the
    triangles joining neighbouring centers, as index triples."""
    points = [_weights(i + 0.5, j + 0.5) for j in range(H) for i in range(W)]
    tris = []
    for j in range(H - 1):
        for i in range(W - 1):
            v = j * W + i
            tris += [(v, v + 1, v + W + 1), (v, v + W + 1, v + W)]
    return points, tris


GRID = _grid()


def _attribute(corner_values, tri, w):
    values = np.asarray(corner_values, float)[list(tri)]
    return w @ values


class Patch:
    """A lit surface: per corner, a z, a normal, and optionally a color and
    per-vertex material values (face, pname) -> 4 corner values."""

    def __init__(self, z=(0, 0, 0, 0), normals=((0, 0, 1),) * 4, colors=None, materials=None,
                 back=False):
        self.z, self.normals, self.colors = z, normals, colors
        self.materials = materials or {}
        self.back = back  # wound clockwise: seen from the back

    def _order(self, tri):
        return tri[::-1] if self.back else tri

    def _vertex(self, gl, tri, w):
        if self.colors is not None:
            gl.glColor4f(*_attribute(self.colors, tri, w))
        for (face, pname), values in self.materials.items():
            gl.glMaterialfv(getattr(gl, face), getattr(gl, pname),
                            list(_attribute(values, tri, w)))
        gl.glNormal3f(*_attribute(self.normals, tri, w))
        x, y = w @ CORNERS[list(tri)]
        gl.glVertex3f(x, y, _attribute(self.z, tri, w))

    def coarse(self, gl):
        """fixedfunc: the two big triangles."""
        gl.glBegin(gl.GL_TRIANGLES)
        for tri in TRIANGLES:
            for corner in self._order(tri):
                self._vertex(gl, (corner,), np.ones(1))
        gl.glEnd()

    def dense(self, gl):
        """Mesa: a vertex per pixel center."""
        points, tris = GRID
        if self.materials:  # glMaterial per vertex needs immediate mode
            gl.glBegin(gl.GL_TRIANGLES)
            for tri in tris:
                for v in self._order(tri):
                    self._vertex(gl, *points[v])
            gl.glEnd()
            return
        pos = np.array([list(w @ CORNERS[list(t)]) + [_attribute(self.z, t, w)]
                        for t, w in points], np.float32)
        nrm = np.array([_attribute(self.normals, t, w) for t, w in points], np.float32)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
        if self.colors is not None:
            col = np.array([_attribute(self.colors, t, w) for t, w in points], np.float32)
            gl.glEnableClientState(gl.GL_COLOR_ARRAY)
            gl.glColorPointer(4, gl.GL_FLOAT, 0, col)
        idx = np.array([self._order(t) for t in tris], np.uint32)
        gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)


def _window(gl, scale=1.0):
    """An orthographic view with object x, y in pixels (under a modelview
    scaled by ``scale``, a view as much smaller)."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, W * scale, 0, H * scale, 1.0, 200.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -50.0)
    gl.glScalef(scale, scale, scale)


def _light(gl, position, shininess=90.0):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, position)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [0.6, 0.5, 0.4, 1.0])
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, [0.9, 0.9, 0.8, 1.0])
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, shininess)


def _render(setup, patch, backend, shade):
    """(Mesa's dense GL_SMOOTH frame, fixedfunc's coarse frame in ``shade``)."""
    def mesa(gl, glu):
        setup(gl)
        patch.dense(gl)

    def ours(gl, glu):
        gl.glShadeModel(shade)
        setup(gl)
        patch.coarse(gl)
    return testing.render_mesa(mesa, W, H), testing.render_fixedfunc(ours, W, H, backend)


def assert_close(expected, actual, name, max_diff=0, max_mean=MAX_MEAN, why=None):
    """Exact, or at most ``max_diff``/255 off anywhere for the cause ``why``, a
    mean under ``max_mean``; not blank (compare_images writes the three PNGs
    when it fails)."""
    report = testing.compare_images(expected, actual, name, tol=max_diff, why=why,
                                    max_mean=max_mean)
    assert report is None, report


# -- the scenes --------------------------------------------------------------------
def _positional(gl):
    _window(gl)
    _light(gl, [20.0, 28.0, 20.0, 1.0])  # 20 above the plane: a tight highlight


def _local_viewer(gl):
    _positional(gl)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)


def _spot(gl):
    _window(gl)
    _light(gl, [24.0, 24.0, 30.0, 1.0], shininess=40.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, [0.3, -0.2, -1.0])
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 60.0)  # its edge beyond the patch
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 12.0)


def _attenuation(gl):
    _window(gl)
    _light(gl, [10.0, 30.0, 40.0, 1.0], shininess=30.0)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, 0.5)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.02)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, 0.002)


def _two_sided(gl):
    _positional(gl)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.9, 0.1, 0.1, 1.0])
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, [0.1, 0.3, 0.9, 1.0])
    gl.glMaterialfv(gl.GL_BACK, gl.GL_SPECULAR, [0.2, 0.9, 0.3, 1.0])


def _color_material(gl):
    _positional(gl)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.3, 0.3, 0.3, 1.0])


def _separate_specular(gl):
    # (Without texturing the color sum of the two colors, each clamped, is
    # the one color clamped: this runs the path, the picture is the same.)
    _color_material(gl)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)


def _curved(gl):
    _window(gl)
    _light(gl, [-0.3, 0.4, 1.0, 0.0], shininess=60.0)  # directional
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [36.0, 12.0, 20.0, 1.0])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, [0.5, 0.7, 1.0, 1.0])
    gl.glEnable(gl.GL_NORMALIZE)


def _scaled(gl, cap):
    """The modelview scaled by 1/2: normals come out twice as long, which
    GL_RESCALE_NORMAL repairs and neither cap does."""
    _window(gl, 0.5)
    _light(gl, [20.0, 28.0, 30.0, 1.0])
    if cap:
        gl.glEnable(getattr(gl, cap))


# Unit normals at the corners: GL_NORMALIZE then acts per vertex on them as
# on Mesa's interpolated ones, whose direction is the interpolated one.
CURVED = tuple(tuple(n / np.linalg.norm(n)) for n in np.array(
    [(-0.5, -0.4, 1.0), (0.6, -0.5, 1.0), (0.4, 0.6, 1.0), (-0.6, 0.5, 1.0)]))
COLORS = ((1.0, 0.2, 0.2, 1.0), (0.2, 1.0, 0.2, 1.0), (0.2, 0.2, 1.0, 0.6), (1.0, 1.0, 0.2, 1.0))

SCENES = {
    "positional": (_positional, Patch()),
    "tilted": (_positional, Patch(z=(0, 10, 25, 5))),
    "local_viewer": (_local_viewer, Patch(z=(0, 5, 12, 3))),
    "spot": (_spot, Patch()),
    "attenuation": (_attenuation, Patch(z=(-5, 0, 8, 2))),
    "two_sided_back": (_two_sided, Patch(normals=((0, 0, -1),) * 4, back=True)),
    "two_sided_front": (_two_sided, Patch()),
    "color_material": (_color_material, Patch(colors=COLORS)),
    "separate_specular": (_separate_specular, Patch(colors=COLORS)),
    "curved": (_curved, Patch(normals=CURVED)),
    "rescale_normal": (lambda gl: _scaled(gl, "GL_RESCALE_NORMAL"), Patch()),
    "scaled_normals": (lambda gl: _scaled(gl, None), Patch()),
    "vertex_material": (_positional, Patch(materials={
        ("GL_FRONT", "GL_DIFFUSE"): COLORS,
        ("GL_FRONT", "GL_SPECULAR"): ((1, 1, 1, 1), (0.2, 0.2, 0.9, 1), (0.9, 0.2, 0.2, 1),
                                      (0.3, 0.3, 0.3, 1))})),
}


@pytest.mark.parametrize("name", list(SCENES))
def test_phong_is_mesa_lighting_every_pixel(backend, name):
    setup, patch = SCENES[name]
    expected, actual = _render(setup, patch, backend, GL_PHONG_WIN)
    rounded = name in ("color_material", "separate_specular")  # (2 pixels each)
    assert_close(expected, actual, f"phong-{name}-{backend}", max_diff=MAX_DIFF if rounded else 0,
                 why=ROUNDING if rounded else None)


def test_spot_cone_edge_inside_the_patch(backend):
    """The spot's cutoff is a step: pixels right on the cone's edge fall
    inside or outside it by the rounding of their interpolated position."""
    def setup(gl):
        _spot(gl)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 25.0)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 2.0)
    expected, actual = _render(setup, Patch(), backend, GL_PHONG_WIN)
    edge = (np.abs(expected.astype(int) - actual) > MAX_DIFF).any(-1)
    assert edge.sum() <= 4, edge.sum()
    lit = (expected[..., :3] > 40).any(-1)
    assert 200 < lit.sum() < W * H - 200  # the cone's edge is in the picture
    assert_close(expected, actual, f"phong-spot-edge-{backend}")


def test_differs_from_gouraud_on_the_same_triangles(backend):
    """The highlight lies inside a big triangle, away from its corners:
    Gouraud shading misses it, Phong shading draws it as Mesa's dense grid."""
    expected, phong = _render(_positional, Patch(), backend, GL_PHONG_WIN)
    _, gouraud = _render(_positional, Patch(), backend, 0x1D01)  # GL_SMOOTH
    assert_close(expected, phong, f"phong-vs-gouraud-{backend}")
    missed = np.abs(expected.astype(int) - gouraud).max(-1)
    assert missed.max() > 150 and (missed > 64).sum() > 40, (missed.max(), (missed > 64).sum())


# -- Phong where Mesa's own pipeline is the reference as it is --------------------------
def _is_ours(gl):
    return gl.__name__.startswith("fixedfunc")


def _phong(gl):
    """GL_PHONG_WIN on fixedfunc, GL_SMOOTH on Mesa (which lacks it)."""
    gl.glShadeModel(GL_PHONG_WIN if _is_ours(gl) else gl.GL_SMOOTH)


def test_unlit_draws_are_smooth_shading(check):
    """Without lighting Phong shading is smooth shading: colors interpolated
    as Mesa interpolates them, to the bit (one program: the key drops it)."""
    def scene(gl, glu):
        _phong(gl)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-1, 1, -1, 1, 1.5, 10)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0, 0, -3)
        gl.glRotatef(30, 1, 1, 0)
        gl.glBegin(gl.GL_TRIANGLES)
        for color, vertex in (((1, 0, 0), (-1, -1, 0)), ((0, 1, 0), (1, -1, 0.5)),
                              ((0, 0, 1), (0, 1, -0.5))):
            gl.glColor3f(*color)
            gl.glVertex3f(*vertex)
        gl.glEnd()
        gl.glBegin(gl.GL_LINES)
        gl.glColor3f(1, 1, 0)
        gl.glVertex2f(-1, 0.8)
        gl.glColor3f(0, 1, 1)
        gl.glVertex2f(1, 0.9)
        gl.glEnd()
        gl.glPointSize(3)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3f(1, 0, 1)
        gl.glVertex2f(0.5, -0.8)
        gl.glEnd()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_QUADS)
        for color, vertex in (((1, 1, 1), (-0.9, -0.9)), ((1, 0, 0), (-0.3, -0.9)),
                              ((0, 1, 0), (-0.3, -0.3)), ((0, 0, 1), (-0.9, -0.3))):
            gl.glColor3f(*color)
            gl.glVertex2f(*vertex)
        gl.glEnd()
    check(scene, max_off_fraction=0.0, off_threshold=0, max_mean=1e-9)


def test_lit_points_are_mesa_per_vertex_lighting(check):
    """A point's varyings are the same on all its fragments, so lighting it
    per fragment is lighting it per vertex: bit-exact to Mesa."""
    def scene(gl, glu):
        _phong(gl)
        _curved(gl)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
        gl.glPointSize(3)
        gl.glBegin(gl.GL_POINTS)
        for i in range(10):
            for j in range(10):
                gl.glNormal3f(i / 5 - 1, j / 5 - 1, 1)
                gl.glVertex3f(4 + 4.4 * i, 4 + 4.4 * j, i - j)
        gl.glEnd()
    check(scene, W, H, max_off_fraction=0.0, off_threshold=0, max_mean=1e-9)


def _edges(gl, corners, attrs, dense):
    """Lines along the patch's edges; Mesa's (``dense``) with a vertex per
    pixel center, each carrying what the edge interpolates there."""
    for a, b in corners:
        gl.glBegin(gl.GL_LINE_STRIP)
        pa, pb = CORNERS[a], CORNERS[b]
        steps = int(round(np.abs(pb - pa).max())) if dense else 1
        for k in range(steps + 1):
            t = k / steps
            for set_attr, values in attrs:
                va, vb = np.asarray(values[a], float), np.asarray(values[b], float)
                set_attr(*((1 - t) * va + t * vb))
            gl.glVertex2f(*((1 - t) * pa + t * pb))
        gl.glEnd()


def test_lines_are_lit_per_fragment(backend):
    """A lit line with a highlight between its ends, against Mesa's line
    strip with a vertex per pixel."""
    normals = ((-0.6, -0.6, 1), (0.7, -0.5, 1), (0.6, 0.6, 1), (-0.5, 0.7, 1))
    sides = ((0, 1), (1, 2), (2, 3), (3, 0), (0, 2))

    def scene(dense):
        def draw(gl, glu):
            _positional(gl)
            gl.glEnable(gl.GL_NORMALIZE)
            _edges(gl, sides, [(gl.glNormal3f, normals)], dense)
        return draw
    expected = testing.render_mesa(scene(True), W, H)

    def ours(gl, glu):
        gl.glShadeModel(GL_PHONG_WIN)
        scene(False)(gl, glu)
    actual = testing.render_fixedfunc(ours, W, H, backend)
    assert_close(expected, actual, f"phong-lines-{backend}", max_diff=MAX_DIFF, why=ROUNDING)


@pytest.mark.parametrize("case", ["front", "back_two_sided", "clipped"])
def test_unfilled_polygons_are_lit_per_fragment(backend, case):
    """glPolygonMode(GL_LINE): the outline of a big quad, its varyings handed
    on by the unfilled pass's geometry stage (and by its clipper), lit per
    fragment.  Mesa draws the outline as line strips with a vertex per pixel;
    for a back face, with the back material and the negated normal, which
    is what two-sided lighting gives the outline of a back face."""
    normals = [(-0.5, -0.5, 1), (0.6, -0.4, 1), (0.5, 0.5, 1), (-0.4, 0.6, 1)]
    back = case == "back_two_sided"
    corners = [tuple(c) for c in CORNERS]
    if case == "clipped":  # the right side beyond the viewport
        corners[1] = (W + 20.5, 0.5)
        corners[2] = (W + 20.5, H - 0.5)

    def setup(gl):
        _two_sided(gl) if back else _positional(gl)
        gl.glEnable(gl.GL_NORMALIZE)

    def ours(gl, glu):
        gl.glShadeModel(GL_PHONG_WIN)
        setup(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_QUADS)
        for i in ((3, 2, 1, 0) if back else (0, 1, 2, 3)):
            gl.glNormal3f(*(np.negative(normals[i]) if back else normals[i]))
            gl.glVertex2f(*corners[i])
        gl.glEnd()

    def mesa(gl, glu):
        setup(gl)
        if back:  # the outline of a back face shows its back material
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.1, 0.3, 0.9, 1.0])
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.2, 0.9, 0.3, 1.0])
        sides = ((0, 1), (1, 2), (2, 3), (3, 0))
        if back:  # in the order and direction the back face is wound
            sides = ((3, 2), (2, 1), (1, 0), (0, 3))
        if case == "clipped":  # the clipper's edge along the viewport is not drawn
            sides = ((3, 0), (0, 1), (2, 3))
        for a, b in sides:
            pa, pb = np.array(corners[a]), np.array(corners[b])
            steps = int(round(np.abs(pb - pa).max()))
            gl.glBegin(gl.GL_LINE_STRIP)
            for k in range(steps + 1):
                t = k / steps
                gl.glNormal3f(*((1 - t) * np.array(normals[a]) + t * np.array(normals[b])))
                gl.glVertex2f(*((1 - t) * pa + t * pb))
            gl.glEnd()
    expected = testing.render_mesa(mesa, W, H)
    actual = testing.render_fixedfunc(ours, W, H, backend)
    assert_close(expected, actual, f"phong-unfilled-{case}-{backend}", max_diff=MAX_DIFF,
                 why=ROUNDING)


# -- state, queries, attributes, lists, errors ----------------------------------------
def _outcome(fn):
    """What a call did: None, or the GL error (else the exception) it raised."""
    try:
        fn()
    except Exception as e:  # noqa: BLE001 the error is the observation
        return int(e.err) if hasattr(e, "err") else type(e).__name__
    return None


def _state(gl):
    return (int(gl.glGetIntegerv(gl.GL_SHADE_MODEL)), int(gl.glGetError()))


def _shade_model_calls(gl, mode):
    """Shade-model state through queries, glPushAttrib, lists and bad enums;
    ``mode`` is what the deviation sets: GL_PHONG_WIN on fixedfunc, and on
    Mesa GL_PHONG_WIN for the errors and GL_FLAT for the state."""
    out = {"default": _state(gl)}
    out["set"] = _outcome(lambda: gl.glShadeModel(mode)), _state(gl)
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glShadeModel(gl.GL_SMOOTH)
    out["pushed"] = _state(gl)
    gl.glPopAttrib()
    out["popped"] = _state(gl)
    gl.glPushAttrib(gl.GL_CURRENT_BIT)  # not the lighting group: no restore
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glPopAttrib()
    out["other group"] = _state(gl)
    for bad in (gl.GL_FILL, GL_PHONG_HINT_WIN, 0x80E9):
        gl.glShadeModel(mode if _is_ours(gl) else gl.GL_FLAT)
        out["bad", bad] = _outcome(lambda: gl.glShadeModel(bad)), _state(gl)
    gl.glShadeModel(gl.GL_SMOOTH)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glShadeModel(mode if _is_ours(gl) else gl.GL_FLAT)
    gl.glEndList()
    out["compiled"] = _state(gl)
    gl.glCallList(lst)
    out["called"] = _state(gl)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glNewList(lst, gl.GL_COMPILE_AND_EXECUTE)
    gl.glShadeModel(mode if _is_ours(gl) else gl.GL_FLAT)
    out["compile and execute"] = _state(gl)
    gl.glEndList()
    return out


def test_shade_model_state_against_mesa(backend):
    """Everything but the new enum behaves as on Mesa, where GL_FLAT takes
    GL_PHONG_WIN's place."""
    def fn(gl, glu):
        return _shade_model_calls(gl, GL_PHONG_WIN if _is_ours(gl) else gl.GL_FLAT)
    expected = testing.run_mesa(fn)
    actual = testing.run_fixedfunc(fn, backend)

    def flat_as_phong(value):  # Mesa's stand-in, GL_FLAT, read as GL_PHONG_WIN
        if isinstance(value, tuple):
            return tuple(flat_as_phong(v) for v in value)
        return GL_PHONG_WIN if value == 0x1D00 else value
    assert expected["default"] == (0x1D01, 0)
    assert expected["bad", GL_PHONG_HINT_WIN][0] == 0x0500  # bad enums are bad on both
    assert actual == {key: flat_as_phong(value) for key, value in expected.items()}


def test_phong_win_is_a_deliberate_deviation(backend):
    """Mesa lacks GL_WIN_phong_shading: glShadeModel(GL_PHONG_WIN) and
    glHint(GL_PHONG_HINT_WIN, ...) are GL_INVALID_ENUM there and change
    nothing.  fixedfunc implements the extension, so both are taken."""
    def fn(gl, glu):
        out = {"shade": _outcome(lambda: gl.glShadeModel(GL_PHONG_WIN)), "model": _state(gl)}
        out["hint"] = _outcome(lambda: gl.glHint(GL_PHONG_HINT_WIN, gl.GL_NICEST))
        out["hint query"] = _outcome(lambda: gl.glGetIntegerv(GL_PHONG_HINT_WIN))
        out["extensions"] = gl.glGetString(gl.GL_EXTENSIONS).split()
        return out
    mesa = testing.run_mesa(fn)
    ours = testing.run_fixedfunc(fn, backend)
    GL_INVALID_ENUM = 0x0500
    assert mesa["shade"] == mesa["hint"] == GL_INVALID_ENUM
    # PyOpenGL does not know the pname's size, so it never asks Mesa.
    assert mesa["hint query"] == "KeyError"
    assert mesa["model"] == (0x1D01, 0) and b"GL_WIN_phong_shading" not in mesa["extensions"]
    assert ours["shade"] is ours["hint"] is ours["hint query"] is None
    assert ours["model"] == (GL_PHONG_WIN, 0)
    assert ours["extensions"] == [b"GL_WIN_phong_shading"]


def test_phong_hint(backend):
    """glHint(GL_PHONG_HINT_WIN, ...) takes GL_NICEST, GL_FASTEST and
    GL_DONT_CARE (the default) and reads back through every glGet; another
    mode is GL_INVALID_ENUM and changes nothing, as for Mesa's hints.
    (fixedfunc lights every fragment whatever the hint.)"""
    def fn(gl, glu):
        def get():
            return (int(gl.glGetIntegerv(GL_PHONG_HINT_WIN)),
                    float(gl.glGetFloatv(GL_PHONG_HINT_WIN)),
                    bool(gl.glGetBooleanv(GL_PHONG_HINT_WIN)))
        out = [get()]
        for mode in (gl.GL_NICEST, gl.GL_FASTEST, gl.GL_PHONG_WIN, gl.GL_DONT_CARE, gl.GL_NICEST):
            out.append((_outcome(lambda: gl.glHint(gl.GL_PHONG_HINT_WIN, mode)), get()))
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glHint(gl.GL_PHONG_HINT_WIN, gl.GL_FASTEST)
        gl.glEndList()
        out.append(get())
        gl.glCallList(lst)
        out.append(get())
        return out
    out = testing.run_fixedfunc(fn, backend)
    nicest, fastest, dont_care = 0x1102, 0x1101, 0x1100
    assert out == [(dont_care, float(dont_care), True),
                   (None, (nicest, float(nicest), True)), (None, (fastest, float(fastest), True)),
                   (0x0500, (fastest, float(fastest), True)),
                   (None, (dont_care, float(dont_care), True)),
                   (None, (nicest, float(nicest), True)),
                   (nicest, float(nicest), True), (fastest, float(fastest), True)]


def test_phong_programs_are_keyed_and_shared(backend):
    """The shade model is in the program key; without lighting Phong and
    smooth shading share programs, and value changes compile nothing."""
    import fixedfunc
    from fixedfunc import gl, program
    lit = program.LightingKey(((0, 0, 0, 0),), 0, 0, 0, 0, 0, 0, 0)
    assert program.make_key(False, phong=True) == program.make_key(False)
    assert (program.make_key(False, lighting=lit, phong=True)
            != program.make_key(False, lighting=lit))
    assert program.make_key(True, lighting=lit, phong=True) == program.make_key(True, lighting=lit)
    assert "#define FF_PHONG 1" in program.defines(program.make_key(0, lighting=lit, phong=True))
    with fixedfunc.headless(16, 16, backend=backend) as ctx:
        for k in range(6):
            gl.glShadeModel(GL_PHONG_WIN if k % 2 else gl.GL_SMOOTH)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glColor3f(k / 6, 0.5, 0.5)
            for v in ((-1, -1), (1, -1), (0, 1)):
                gl.glVertex2f(*v)
            gl.glEnd()
            gl.glFinish()
        assert ctx.stats["compiles"] == 1  # unlit: one program
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        for k in range(6):
            gl.glShadeModel(GL_PHONG_WIN if k % 2 else gl.GL_SMOOTH)
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [k / 6, 1, 1, 1])
            gl.glBegin(gl.GL_TRIANGLES)
            for v in ((-1, -1), (1, -1), (0, 1)):
                gl.glVertex2f(*v)
            gl.glEnd()
            gl.glFinish()
        assert ctx.stats["compiles"] == 3  # + lit smooth, lit Phong
        phong = [key for key in ctx.renderer.programs.keys() if key.phong]
        assert len(phong) == 1 and phong[0].lighting is not None
    ctx.release()


def test_pop_attrib_hint_bit_restores_the_phong_hint(backend):
    """GL_PHONG_HINT_WIN is in the hint attribute group (the extension's
    state table); Mesa has no counterpart, so this pins fixedfunc alone,
    next to a hint Mesa restores the same way."""
    def scene(gl, glu):
        gl.glHint(GL_PHONG_HINT_WIN, gl.GL_NICEST)
        gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST)
        gl.glPushAttrib(gl.GL_HINT_BIT)
        gl.glHint(GL_PHONG_HINT_WIN, gl.GL_FASTEST)
        gl.glHint(gl.GL_FOG_HINT, gl.GL_FASTEST)
        changed = (int(gl.glGetIntegerv(GL_PHONG_HINT_WIN)), int(gl.glGetIntegerv(gl.GL_FOG_HINT)))
        gl.glPopAttrib()
        return changed, (int(gl.glGetIntegerv(GL_PHONG_HINT_WIN)),
                         int(gl.glGetIntegerv(gl.GL_FOG_HINT)))
    changed, restored = testing.run_fixedfunc(scene, backend)
    assert changed == (0x1101, 0x1101)  # GL_FASTEST
    assert restored == (0x1102, 0x1102)  # GL_NICEST
