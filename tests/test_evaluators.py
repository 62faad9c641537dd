"""Evaluators (GL 2.1 section 5.1) against Mesa, to the bit.

The Red Book's bezcurve, bezsurf, bezmesh (lit, GL_AUTO_NORMAL) and
texturesurf as scenes, every map target, glEvalMesh in each mode, glEvalPoint,
display lists, glPushAttrib, glGetMap and glGet, and the errors.  fixedfunc
evaluates in GLfloat as Mesa's m_eval.c does, so frames are compared exactly.
"""
import numpy as np
import pytest

from fixedfunc import testing

SIZE = 64
EXACT = dict(off_threshold=0, max_off_fraction=0.0)

# The Red Book's control points (bezcurve.c, bezsurf.c / bezmesh.c / texturesurf.c).
CURVE = [[-4.0, -4.0, 0.0], [-2.0, 4.0, 0.0], [2.0, -4.0, 0.0], [4.0, 4.0, 0.0]]
SURFACE = [
    [[-1.5, -1.5, 4.0], [-0.5, -1.5, 2.0], [0.5, -1.5, -1.0], [1.5, -1.5, 2.0]],
    [[-1.5, -0.5, 1.0], [-0.5, -0.5, 3.0], [0.5, -0.5, 0.0], [1.5, -0.5, -1.0]],
    [[-1.5, 0.5, 4.0], [-0.5, 0.5, 0.0], [0.5, 0.5, 3.0], [1.5, 0.5, 4.0]],
    [[-1.5, 1.5, -2.0], [-0.5, 1.5, -2.0], [0.5, 1.5, 0.0], [1.5, 1.5, -1.0]]]
TEXPTS = [[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]]


def _exact(scene, backend, name, size=SIZE, colors=2):
    expected = testing.render_mesa(scene, size, size)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) >= colors, "Mesa's frame is blank"
    actual = testing.render_fixedfunc(scene, size, size, backend)
    testing.assert_images_match(expected, actual, f"{name}-{backend}", **EXACT)
    return expected


def _ortho(gl, half=4.0):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-half, half, -half, half, -half, half)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def bezcurve(gl, glu):
    gl.glShadeModel(gl.GL_FLAT)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    _ortho(gl, 5.0)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(31):
        gl.glEvalCoord1f(i / 30.0)
    gl.glEnd()
    gl.glPointSize(5.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glBegin(gl.GL_POINTS)
    for p in CURVE:
        gl.glVertex3fv(p)
    gl.glEnd()


def bezsurf(gl, glu):
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, SURFACE)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glShadeModel(gl.GL_FLAT)
    _ortho(gl)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glPushMatrix()
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)
    for j in range(9):
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(31):
            gl.glEvalCoord2f(i / 30.0, j / 8.0)
        gl.glEnd()
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(31):
            gl.glEvalCoord2f(j / 8.0, i / 30.0)
        gl.glEnd()
    gl.glPopMatrix()


def _bezmesh_state(gl):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, SURFACE)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 2.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SHININESS, (50.0,))
    _ortho(gl)


def bezmesh(gl, glu):
    _bezmesh_state(gl)
    gl.glPushMatrix()
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 20, 0, 20)
    gl.glPopMatrix()


def _texture(gl):
    i = np.arange(64)[:, None]
    j = np.arange(64)[None, :]
    ti = 2.0 * 3.14159265 * i / 64
    tj = 2.0 * 3.14159265 * j / 64
    image = np.zeros((64, 64, 3), np.uint8)
    image[..., 0] = (127 * (1.0 + np.sin(ti)) + 0 * tj).astype(np.uint8)
    image[..., 1] = (127 * (1.0 + np.cos(2 * tj)) + 0 * ti).astype(np.uint8)
    image[..., 2] = (127 * (1.0 + np.cos(ti + tj))).astype(np.uint8)
    gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
    for p in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T):
        gl.glTexParameterf(gl.GL_TEXTURE_2D, p, gl.GL_REPEAT)
    for p in (gl.GL_TEXTURE_MAG_FILTER, gl.GL_TEXTURE_MIN_FILTER):
        gl.glTexParameterf(gl.GL_TEXTURE_2D, p, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 64, 64, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    image.tobytes())
    gl.glEnable(gl.GL_TEXTURE_2D)


def texturesurf(gl, glu):
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, SURFACE)
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0, 1, 0, 1, TEXPTS)
    gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    _texture(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glShadeModel(gl.GL_FLAT)
    _ortho(gl)
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 20, 0, 20)


@pytest.mark.parametrize("scene", [bezcurve, bezsurf, bezmesh, texturesurf],
                         ids=lambda s: s.__name__)
def test_red_book(scene, backend):
    _exact(scene, backend, scene.__name__, colors=8 if scene in (bezmesh, texturesurf) else 2)


# -- every target, order and mode: tiles of one frame ---------------------------------------
TILE = 32
RNG = np.random.RandomState(12)


def _surface(uorder, vorder, dim=3, lift=1.0):
    """A wavy patch over [-1, 1]^2 (x from u, y from v), z bumps; a 4th
    component (rational weights) when ``dim`` is 4."""
    u = np.linspace(-1.0, 1.0, uorder)[:, None]
    v = np.linspace(-1.0, 1.0, vorder)[None, :]
    z = RNG.uniform(-lift, lift, (uorder, vorder))
    pts = np.stack(np.broadcast_arrays(u * 1.0, v * 1.0, z), axis=-1)
    if dim == 4:
        w = RNG.uniform(0.6, 1.6, (uorder, vorder, 1))
        pts = np.concatenate([pts * w, w], axis=-1)
    return np.round(pts, 3).astype(np.float32)


SURFACES = {
    "3x5": _surface(3, 5), "5x3w": _surface(5, 3, 4), "2x4": _surface(2, 4), "4x2": _surface(4, 2),
    "4x4": _surface(4, 4), "6x6w": _surface(6, 6, 4), "1x4": _surface(1, 4), "3x6": _surface(3, 6),
    "6x3": _surface(6, 3), "2x2": _surface(2, 2),
}
COLORS = RNG.uniform(0.0, 1.0, (2, 3, 4)).round(3).astype(np.float32)
NORMALS = RNG.uniform(-1.0, 1.0, (3, 3, 3)).round(3).astype(np.float32) + [0, 0, 1.5]
TEX3 = RNG.uniform(-0.5, 1.5, (2, 3, 3)).round(3).astype(np.float32)
CURVE5 = RNG.uniform(-1.0, 1.0, (5, 3)).round(3).astype(np.float32)
CURVE4W = np.concatenate([CURVE5[:4] * 1.3, [[1.3], [0.8], [1.1], [1.3]]], 1).astype(np.float32)
TEX4 = np.concatenate([TEX3, RNG.uniform(0.7, 1.4, (2, 3, 1)).round(3)], axis=-1)


def _tile(gl, k, columns=3):
    gl.glViewport((k % columns) * TILE, (k // columns) * TILE, TILE, TILE)


def _lit(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 1.0, 2.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)


def _checker(gl):
    image = (np.indices((8, 8)).sum(axis=0) % 2 * 200 + 30).astype(np.uint8)
    image = np.stack([image, 255 - image, image // 2], axis=-1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    image.tobytes())
    for p in (gl.GL_TEXTURE_MAG_FILTER, gl.GL_TEXTURE_MIN_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_NEAREST)


def surfaces(gl, glu):
    """Map2 in every configuration, one tile each."""
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClearColor(0.1, 0.1, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    _ortho(gl, 1.6)
    gl.glRotatef(-50.0, 1.0, 0.3, 0.0)
    gl.glMapGrid2f(9, 0.0, 1.0, 7, 0.0, 1.0)

    def mesh(k, name, mode=None, target=None, grid=(0, 9, 0, 7), domain=(0.0, 1.0, 0.0, 1.0)):
        _tile(gl, k, 4)
        pts = SURFACES[name]
        target = target or (gl.GL_MAP2_VERTEX_4 if pts.shape[2] == 4 else gl.GL_MAP2_VERTEX_3)
        gl.glMap2f(target, domain[0], domain[1], domain[2], domain[3], pts)
        gl.glEnable(target)
        gl.glEvalMesh2(mode or gl.GL_FILL, *grid)
        gl.glDisable(target)

    # colors (order 2x3) on a 3x5 patch
    gl.glMap2f(gl.GL_MAP2_COLOR_4, 0, 1, 0, 1, COLORS)
    gl.glEnable(gl.GL_MAP2_COLOR_4)
    mesh(0, "3x5")
    gl.glShadeModel(gl.GL_FLAT)
    mesh(1, "3x6", gl.GL_LINE, grid=(1, 8, 2, 6))
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glDisable(gl.GL_MAP2_COLOR_4)
    # lit, GL_AUTO_NORMAL: every de Casteljau case, rational and not
    _lit(gl)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    for k, name in enumerate(("5x3w", "2x4", "4x2", "6x6w", "6x3", "2x2"), 2):
        mesh(k, name)
    # the same with a scaled modelview, GL_NORMALIZE on
    gl.glPushMatrix()
    gl.glScalef(0.7, 0.7, 0.7)
    gl.glEnable(gl.GL_NORMALIZE)
    mesh(8, "3x5")
    gl.glDisable(gl.GL_NORMALIZE)
    gl.glDisable(gl.GL_AUTO_NORMAL)
    # a normal map (scaled, unnormalized normals)
    gl.glMap2f(gl.GL_MAP2_NORMAL, 0, 1, 0, 1, NORMALS)
    gl.glEnable(gl.GL_MAP2_NORMAL)
    mesh(9, "4x4")
    gl.glEnable(gl.GL_NORMALIZE)
    mesh(10, "4x4", domain=(-0.5, 1.5, 0.25, 1.25))
    gl.glPopMatrix()
    gl.glDisable(gl.GL_MAP2_NORMAL)
    gl.glDisable(gl.GL_NORMALIZE)
    gl.glDisable(gl.GL_LIGHTING)
    # texture coordinates of 3 and 4 components (the 4-component map wins);
    # the color set again: Mesa's evaluation leaves the color it brought into
    # its vertex format at a stale value (README: deviations)
    gl.glColor3f(1.0, 1.0, 1.0)
    _checker(gl)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_3, 0, 1, 0, 1, TEX3)
    gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_3)
    mesh(11, "4x4")
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_4, 0, 1, 0, 1, TEX4)
    gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_4)
    mesh(12, "4x4")
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glDisable(gl.GL_MAP2_TEXTURE_COORD_3)
    gl.glDisable(gl.GL_MAP2_TEXTURE_COORD_4)
    # points and lines; an order-1 direction; index maps evaluate nothing in RGBA
    gl.glMap2f(gl.GL_MAP2_INDEX, 0, 1, 0, 1, [[[3.0], [9.0]], [[1.0], [2.0]]])
    gl.glEnable(gl.GL_MAP2_INDEX)
    gl.glPointSize(2.0)
    gl.glColor3f(1.0, 0.8, 0.2)
    mesh(13, "6x3", gl.GL_POINT, grid=(2, 8, 1, 7))
    mesh(14, "1x4", gl.GL_LINE)
    gl.glMapGrid2d(5, 0.9, 0.1, 6, 0.0, 0.8)  # (a reversed grid, doubles)
    mesh(15, "3x5", gl.GL_LINE, grid=(0, 5, 0, 6))


def curves(gl, glu):
    """Map1 with every target; glEvalMesh1, glEvalPoint1 and glEvalCoord1 mixed
    with plain vertices."""
    gl.glClearColor(0.1, 0.1, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    _ortho(gl, 1.2)
    curve, curve4 = CURVE5, CURVE4W
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, curve)
    gl.glMap1d(gl.GL_MAP1_VERTEX_4, -1.0, 2.0, curve4.astype(np.float64))
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, COLORS[0])
    gl.glMapGrid1f(12, 0.1, 0.9)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glEnable(gl.GL_MAP1_COLOR_4)
    _tile(gl, 0)
    gl.glEvalMesh1(gl.GL_LINE, 2, 10)
    _tile(gl, 1)
    gl.glPointSize(3.0)
    gl.glEvalMesh1(gl.GL_POINT, 0, 12)
    gl.glDisable(gl.GL_MAP1_COLOR_4)
    _tile(gl, 2)
    gl.glEnable(gl.GL_MAP1_VERTEX_4)
    gl.glColor3f(0.3, 1.0, 0.5)
    gl.glEvalMesh1(gl.GL_LINE, 0, 12)
    gl.glDisable(gl.GL_MAP1_VERTEX_4)
    # lit by a normal map; textured by a 2-component map
    _tile(gl, 3)
    _lit(gl)
    gl.glMap1f(gl.GL_MAP1_NORMAL, 0.0, 1.0, NORMALS[0])
    gl.glEnable(gl.GL_MAP1_NORMAL)
    gl.glEvalMesh1(gl.GL_LINE, 0, 12)
    gl.glDisable(gl.GL_LIGHTING)
    _tile(gl, 4)
    _checker(gl)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_2, 0.0, 1.0, TEX3[0, :, :2])
    gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_1, 0.0, 1.0, TEX3[1, :, :1])
    gl.glEnable(gl.GL_MAP1_TEXTURE_COORD_1)
    gl.glEvalMesh1(gl.GL_LINE, 0, 12)
    gl.glEnable(gl.GL_MAP1_TEXTURE_COORD_2)
    _tile(gl, 5)
    gl.glEvalMesh1(gl.GL_LINE, 0, 12)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glDisable(gl.GL_MAP1_TEXTURE_COORD_1)
    gl.glDisable(gl.GL_MAP1_TEXTURE_COORD_2)
    # glEvalPoint and glEvalCoord among glVertex and glColor: the evaluated
    # color is not current afterwards
    gl.glEnable(gl.GL_MAP1_COLOR_4)
    _tile(gl, 6)
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glColor3f(1.0, 0.0, 0.0)
    for i in range(0, 13, 2):
        gl.glEvalPoint1(i)
        gl.glVertex2f(i / 12.0 - 0.5, -0.8)
    gl.glEnd()
    _tile(gl, 7)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    gl.glColor3f(0.2, 0.9, 0.9)  # (in the vertex format first: see surfaces)
    for i in range(7):
        gl.glEvalCoord1d(i / 6.0)
        gl.glVertex2f(i / 6.0 - 0.5, 0.9)
    gl.glEnd()
    _tile(gl, 8)
    gl.glColor3f(0.9, 0.9, 0.2)
    gl.glEvalCoord1f(0.5)  # (outside glBegin/glEnd: nothing drawn, nothing current changes)
    gl.glEvalPoint1(3)
    gl.glBegin(gl.GL_POINTS)
    for i in range(7):
        gl.glEvalCoord1fv([i / 6.0])
    gl.glEnd()
    gl.glVertex2f(0.0, 0.0)  # (outside glBegin/glEnd: nothing)
    gl.glDisable(gl.GL_MAP1_COLOR_4)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(-0.9, -0.9)
    gl.glVertex2f(0.9, -0.7)
    gl.glEnd()


@pytest.mark.parametrize("scene,size", [(surfaces, 4 * TILE), (curves, 3 * TILE)],
                         ids=["surfaces", "curves"])
def test_targets_orders_modes(scene, size, backend):
    _exact(scene, backend, scene.__name__, size=size, colors=40)


# -- display lists and the attribute stack ---------------------------------------------------
def lists(gl, glu):
    """glMap copies its points when compiled; glEvalMesh, glMapGrid, the
    enables and glEvalCoord/glEvalPoint (inside a compiled primitive too)
    run with the state of when the list is called."""
    gl.glEnable(gl.GL_DEPTH_TEST)
    _ortho(gl, 1.6)
    gl.glRotatef(-50.0, 1.0, 0.3, 0.0)
    points = SURFACES["4x4"].copy()
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, points)
    gl.glMap2d(gl.GL_MAP2_COLOR_4, 0, 1, 0, 1, COLORS.astype(np.float64))
    gl.glMapGrid2f(6, 0.0, 1.0, 5, 0.0, 1.0)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEvalMesh2(gl.GL_FILL, 0, 6, 0, 5)
    gl.glEndList()
    points[:] = 0.0  # (the list holds its own copy)
    gl.glNewList(2, gl.GL_COMPILE)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(9):
        gl.glEvalCoord2f(i / 8.0, 0.5)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    for i in range(6):
        gl.glEvalPoint2(i, 4)
    gl.glEvalCoord2dv((0.1, 0.9))
    gl.glEvalCoord2d(0.9, 0.1)
    gl.glEvalCoord2fv(np.array([0.5, 0.25], np.float32))
    gl.glEnd()
    gl.glMap1d(gl.GL_MAP1_VERTEX_4, 0.0, 1.0, CURVE4W.astype(np.float64))
    gl.glEnable(gl.GL_MAP1_VERTEX_4)
    gl.glMapGrid1f(5, 0.0, 1.0)
    gl.glColor3f(0.5, 1.0, 0.5)  # (Mesa left the evaluated color stale: see surfaces)
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glEvalCoord1f(0.0)
    gl.glEvalCoord1d(0.3)
    gl.glEvalCoord1dv([0.5])
    gl.glEvalPoint1(4)
    gl.glEnd()
    gl.glDisable(gl.GL_MAP1_VERTEX_4)
    gl.glEndList()
    gl.glViewport(0, 0, TILE, TILE)
    gl.glEnable(gl.GL_MAP2_COLOR_4)
    gl.glCallList(1)
    gl.glViewport(TILE, 0, TILE, TILE)
    gl.glMapGrid2f(3, 0.0, 1.0, 3, 0.0, 1.0)  # (called lists evaluate on the current grid)
    gl.glEvalMesh2(gl.GL_LINE, 0, 3, 0, 3)
    gl.glCallList(2)
    gl.glViewport(0, TILE, TILE, TILE)
    gl.glColor3f(1.0, 1.0, 0.6)  # (Mesa left the evaluated color stale: see surfaces)
    gl.glNewList(3, gl.GL_COMPILE_AND_EXECUTE)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE5)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glMapGrid1d(10, 0.0, 1.0)
    gl.glEvalMesh1(gl.GL_LINE, 0, 10)
    gl.glEndList()
    gl.glViewport(TILE, TILE, TILE, TILE)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE5[::-1].copy())
    gl.glEvalMesh1(gl.GL_POINT, 0, 10)
    gl.glCallList(3)


def attributes(gl, glu):
    """GL_EVAL_BIT saves the map enables, GL_AUTO_NORMAL and the grids (not
    the maps); GL_ENABLE_BIT the enables."""
    _bezmesh_state(gl)
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)
    gl.glViewport(0, 0, TILE, TILE)
    gl.glPushAttrib(gl.GL_EVAL_BIT)
    gl.glMapGrid2f(4, 0.0, 1.0, 3, 0.0, 1.0)
    gl.glDisable(gl.GL_AUTO_NORMAL)
    gl.glEvalMesh2(gl.GL_FILL, 0, 4, 0, 3)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, SURFACES["3x5"])
    gl.glPopAttrib()
    gl.glViewport(TILE, 0, TILE, TILE)
    gl.glEvalMesh2(gl.GL_FILL, 0, 20, 0, 20)
    gl.glViewport(0, TILE, TILE, TILE)
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glDisable(gl.GL_MAP2_VERTEX_3)
    gl.glEvalMesh2(gl.GL_FILL, 0, 20, 0, 20)  # (no vertex map: nothing)
    gl.glPopAttrib()
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)  # (not the evaluator group)
    gl.glDisable(gl.GL_AUTO_NORMAL)
    gl.glPopAttrib()
    gl.glViewport(TILE, TILE, TILE, TILE)
    gl.glNormal3f(0.3, 0.5, 0.8)  # (Mesa left the evaluated normal stale: see surfaces)
    gl.glEvalMesh2(gl.GL_FILL, 0, 20, 0, 20)


@pytest.mark.parametrize("scene", [lists, attributes], ids=lambda s: s.__name__)
def test_lists_and_attributes(scene, backend):
    _exact(scene, backend, scene.__name__, size=2 * TILE, colors=8)


# -- queries ---------------------------------------------------------------------------------
QUERY_TARGETS = ("GL_MAP1_VERTEX_3", "GL_MAP1_COLOR_4", "GL_MAP1_INDEX", "GL_MAP1_TEXTURE_COORD_2",
                 "GL_MAP2_VERTEX_4", "GL_MAP2_NORMAL", "GL_MAP2_TEXTURE_COORD_1", "GL_MAP2_INDEX")
QUERY_PNAMES = ("GL_MAP1_GRID_DOMAIN", "GL_MAP1_GRID_SEGMENTS", "GL_MAP2_GRID_DOMAIN",
                "GL_MAP2_GRID_SEGMENTS", "GL_MAX_EVAL_ORDER", "GL_AUTO_NORMAL", "GL_MAP2_VERTEX_3")


def _queries(gl):
    out = {}
    for name in QUERY_TARGETS:
        target = getattr(gl, name)
        for query, size in ((gl.GL_COEFF, 6 * 5 * 4), (gl.GL_ORDER, 2), (gl.GL_DOMAIN, 4)):
            for kind, dtype in (("f", np.float32), ("d", np.float64), ("i", np.int32)):
                v = np.full(size, -7, dtype)
                ret = getattr(gl, "glGetMap" + kind + "v")(target, query, v)
                out[name, int(query), kind] = v
                out[name, int(query), kind, "ret"] = ret
    for name in QUERY_PNAMES:
        pname = getattr(gl, name)
        for get in ("glGetFloatv", "glGetIntegerv", "glGetDoublev", "glGetBooleanv"):
            out[name, get] = getattr(gl, get)(pname)
    return out


def test_queries(backend):
    from test_queries import assert_same_values

    def fn(gl, glu):
        out = {"default": _queries(gl)}
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, -0.3, 2.7, CURVE5)
        gl.glMap1d(gl.GL_MAP1_COLOR_4, 1.0 / 3.0, -1.1, COLORS[0].astype(np.float64) * 3.7)
        gl.glMap1f(gl.GL_MAP1_INDEX, 0.5, 1.5, [[2.5], [-3.5], [1.49]])
        gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_2, 0.0, 1.0, TEX3[0, :, :2])
        gl.glMap2f(gl.GL_MAP2_VERTEX_4, 0.25, 0.5, -2.5, 7.5, SURFACES["5x3w"])
        gl.glMap2d(gl.GL_MAP2_NORMAL, 0.0, 1.0, 0.0, 2.0, NORMALS.astype(np.float64))
        gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_1, 0.0, 1.0, 0.0, 1.0, TEX3[:, :, :1])
        gl.glMap2f(gl.GL_MAP2_INDEX, 0.0, 1.0, 0.0, 1.0, [[[0.5], [1.5]], [[-0.5], [-1.5]]])
        gl.glMapGrid1d(7, 0.1, 1.0 / 3.0)
        gl.glMapGrid2f(9, 0.6, -1.4, 4, 2.5, 3.5)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        out["set"] = _queries(gl)
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    for key in expected:
        assert_same_values(expected[key], actual[key])


# -- bad input: Mesa's errors, and nothing changes -------------------------------------------
def _error_calls(gl):
    pts3 = CURVE5[:4]
    return [
        ("u1 == u2", lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.5, 0.5, pts3)),
        ("u1 == u2 as GLfloat", lambda: gl.glMap1d(gl.GL_MAP1_VERTEX_3, 1.0, 1.0 + 1e-12, pts3)),
        ("order 0", lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, np.zeros((0, 3)))),
        ("order 31", lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, np.ones((31, 3)))),
        ("order 30", lambda: gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, np.full((30, 4), 0.5))),
        ("stride", lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_4, 0.0, 1.0, np.ones((4, 3)))),
        ("stride 5", lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, np.arange(20.0).reshape(4, 5))),
        ("target", lambda: gl.glMap1f(0x1234, 0.0, 1.0, pts3)),
        ("2d target", lambda: gl.glMap1f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, pts3)),
        ("target and order", lambda: gl.glMap1f(0x1234, 0.0, 1.0, np.ones((40, 3)))),
        ("flat points", lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, [1.0, 2.0, 3.0])),
        ("map2 u", lambda: gl.glMap2f(gl.GL_MAP2_VERTEX_3, 1, 1, 0, 1, SURFACE)),
        ("map2 v", lambda: gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 2, 2, SURFACE)),
        ("map2 uorder", lambda: gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, np.ones((31, 2, 3)))),
        ("map2 vorder", lambda: gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, np.ones((2, 31, 3)))),
        ("map2 stride", lambda: gl.glMap2f(gl.GL_MAP2_NORMAL, 0, 1, 0, 1, np.ones((2, 2, 2)))),
        ("map2 target", lambda: gl.glMap2f(gl.GL_MAP1_NORMAL, 0, 1, 0, 1, SURFACE)),
        ("map2 rank", lambda: gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, pts3)),
        ("grid1", lambda: gl.glMapGrid1f(0, 0.0, 1.0)),
        ("grid2 u", lambda: gl.glMapGrid2f(-1, 0.0, 1.0, 3, 0.0, 1.0)),
        ("grid2 v", lambda: gl.glMapGrid2d(3, 0.0, 1.0, 0, 0.0, 1.0)),
        ("mesh1 fill", lambda: gl.glEvalMesh1(gl.GL_FILL, 0, 3)),
        ("mesh2 mode", lambda: gl.glEvalMesh2(gl.GL_POINTS, 0, 3, 0, 3)),
        ("getmap target", lambda: gl.glGetMapfv(0x1234, gl.GL_ORDER, np.zeros(2, np.float32))),
        ("getmap query", lambda: gl.glGetMapiv(gl.GL_MAP1_VERTEX_3, 0x1234, np.zeros(2, np.int32))),
    ]


def _eval_state(gl):
    out = {}
    for name in ("GL_MAP1_VERTEX_3", "GL_MAP1_VERTEX_4", "GL_MAP1_COLOR_4", "GL_MAP2_VERTEX_3",
                 "GL_MAP2_NORMAL"):
        for query in (gl.GL_ORDER, gl.GL_DOMAIN, gl.GL_COEFF):
            v = np.zeros(4 * 31 * 2, np.float32)
            gl.glGetMapfv(getattr(gl, name), query, v)
            out[name, int(query)] = v
    for name in ("GL_MAP1_GRID_DOMAIN", "GL_MAP1_GRID_SEGMENTS", "GL_MAP2_GRID_DOMAIN",
                 "GL_MAP2_GRID_SEGMENTS"):
        out[name] = gl.glGetFloatv(getattr(gl, name))
    return out


def test_errors(backend):
    from test_pyopengl_surface import _outcome, _same_outcomes

    class Out(dict):
        def __setitem__(self, key, value):  # (the state snapshots, flattened)
            if isinstance(value, dict):
                for k, v in value.items():
                    dict.__setitem__(self, key + (k if isinstance(k, tuple) else (k,)), v)
            else:
                dict.__setitem__(self, key, value)

    def fn(gl, glu):
        out = Out()
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
        for name, call in _error_calls(gl):
            out[name] = _outcome(call)
            out[name, "state"] = _eval_state(gl)
            out[name, "error"] = gl.glGetError()
        # inside glBegin/glEnd: the error at glEnd, nothing changed
        for name, call in (("map inside", lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0, 1, CURVE5)),
                           ("grid inside", lambda: gl.glMapGrid1f(5, 0.0, 1.0)),
                           ("mesh inside", lambda: gl.glEvalMesh1(gl.GL_LINE, 0, 2)),
                           ("getmap inside", lambda: gl.glGetMapfv(
                               gl.GL_MAP1_VERTEX_3, gl.GL_ORDER, np.zeros(1, np.float32)))):
            gl.glBegin(gl.GL_POINTS)
            out[name] = _outcome(call)
            out[name, "end"] = _outcome(gl.glEnd)
            out[name, "state"] = _eval_state(gl)
        gl.glActiveTexture(gl.GL_TEXTURE1)
        out["unit 1"] = _outcome(lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE5))
        out["unit 1 map2"] = _outcome(lambda: gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, SURFACE))
        gl.glActiveTexture(gl.GL_TEXTURE0)
        out["unit 1", "state"] = _eval_state(gl)
        # compiled: Mesa copies no points for a bad target (glMap1 then finds
        # none: GL_INVALID_VALUE; glMap2 reports the target), and compiles the
        # points packed, so a bad stride is no error when the list runs.
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glMap1f(0x1234, 0.0, 1.0, CURVE)
        gl.glEndList()
        gl.glNewList(2, gl.GL_COMPILE)
        gl.glMap2f(0x1234, 0, 1, 0, 1, SURFACE)
        gl.glEndList()
        gl.glNewList(3, gl.GL_COMPILE)
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, np.arange(16.0).reshape(4, 4))
        gl.glMap2f(gl.GL_MAP2_NORMAL, 0, 1, 0, 1, np.arange(8.0).reshape(2, 1, 4))
        gl.glMap1f(gl.GL_MAP1_VERTEX_4, 0.0, 1.0, np.ones((31, 4)))
        gl.glMapGrid2f(0, 0.0, 1.0, 1, 0.0, 1.0)
        gl.glEvalMesh2(gl.GL_POINTS, 0, 1, 0, 1)
        gl.glEndList()
        for n in (1, 2, 3):
            out["list", n] = _outcome(lambda n=n: gl.glCallList(n))
            out["list", n, "error"] = gl.glGetError()
        out["list", "state"] = _eval_state(gl)
        return dict(out)
    _same_outcomes(testing.run_mesa(fn), testing.run_fixedfunc(fn, backend))


# -- the evaluated values themselves, against Mesa's feedback ---------------------------------
FLAT = np.array([[[-0.5, -0.5, 0.0], [-0.5, 0.5, 0.0]], [[0.5, -0.5, 0.0], [0.5, 0.5, 0.0]]],
                np.float32)
VALUE_CASES = [  # (texcoord map orders, color map orders, domain), mesh or curve
    ((5, 3), (2, 4), (0.0, 1.0, 0.0, 1.0)), ((3, 6), (4, 4), (-0.5, 2.0, 0.25, 0.75)),
    ((1, 4), (3, 1), (0.0, 1.0, 1.0, -1.0)), ((7, 7), (2, 2), (0.3, 0.9, 0.0, 1.0)),
    ((6,), (3,), (0.0, 1.0)), ((2,), (8,), (-1.0, 3.0)),
]
VALUE_POINTS = [RNG.uniform(-2.0, 2.0, t + (4,)).round(4).astype(np.float32)
                for t, _, _ in VALUE_CASES]
VALUE_UV = RNG.uniform(0.0, 1.0, (14, 6, 2)).astype(np.float32)  # (glEvalCoord's parameters)
VALUE_COLORS = [RNG.uniform(0.0, 1.0, c + (4,)).round(4).astype(np.float32)
                for _, c, _ in VALUE_CASES]


def _value_meshes(gl, k, single=False):
    """Case ``k``'s glEvalMesh(GL_POINT) under a texture-coordinate and a
    color map (values kept in [0, 1]: feedback reports clamped colors); with
    ``single``, glEvalPoint and glEvalCoord one point at a time instead."""
    (tex, _, domain), points, colors = VALUE_CASES[k], VALUE_POINTS[k], VALUE_COLORS[k]
    if len(tex) == 2:
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, *domain, FLAT)  # (every point on screen)
        gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_4, *domain, points)
        gl.glMap2d(gl.GL_MAP2_COLOR_4, *domain, colors.astype(np.float64))
        for cap in (gl.GL_MAP2_VERTEX_3, gl.GL_MAP2_TEXTURE_COORD_4, gl.GL_MAP2_COLOR_4):
            gl.glEnable(cap)
        gl.glMapGrid2f(7, domain[0], domain[1], 5, domain[2], domain[3])
        if not single:
            return gl.glEvalMesh2(gl.GL_POINT, 0, 7, 0, 5)
        gl.glBegin(gl.GL_POINTS)
        for j in range(6):
            for i in range(8):
                if (i + j) % 2:
                    gl.glEvalPoint2(i, j)
                else:
                    a, b = VALUE_UV[i, j]
                    gl.glEvalCoord2f(domain[0] + (domain[1] - domain[0]) * a,
                                     domain[2] + (domain[3] - domain[2]) * b)
        gl.glEnd()
    else:
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, *domain, FLAT[0])
        gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_4, *domain, points)
        gl.glMap1f(gl.GL_MAP1_COLOR_4, *domain, colors)
        for cap in (gl.GL_MAP1_VERTEX_3, gl.GL_MAP1_TEXTURE_COORD_4, gl.GL_MAP1_COLOR_4):
            gl.glEnable(cap)
        gl.glMapGrid1f(13, domain[1], domain[0])
        if not single:
            return gl.glEvalMesh1(gl.GL_POINT, 0, 13)
        gl.glBegin(gl.GL_POINTS)
        for i in range(14):
            if i % 2:
                gl.glEvalPoint1(i)
            else:
                gl.glEvalCoord1f(domain[0] + (domain[1] - domain[0]) * VALUE_UV[i, 0, 0])
        gl.glEnd()


@pytest.mark.parametrize("single", [False, True], ids=["mesh", "points"])
def test_evaluated_values_are_mesas(backend, single):
    """Every evaluated texture coordinate and color is the float Mesa's
    feedback reports (GL_4D_COLOR_TEXTURE: point tokens in mesh order)."""
    def mesa(GL, GLU):
        out = []
        for k in range(len(VALUE_CASES)):
            buf = GL.glFeedbackBuffer(8192, GL.GL_4D_COLOR_TEXTURE)
            GL.glRenderMode(GL.GL_FEEDBACK)
            _value_meshes(GL, k, single)
            GL.glRenderMode(GL.GL_RENDER)
            raw = np.ctypeslib.as_array(buf) if not isinstance(buf, np.ndarray) else buf
            n = int(np.count_nonzero(raw[::13] == GL.GL_POINT_TOKEN))
            tokens = raw[:13 * n].reshape(n, 13)
            assert (tokens[:, 0] == GL.GL_POINT_TOKEN).all()
            out.append((tokens[:, 5:9].copy(), tokens[:, 9:13].copy()))
        return out

    def ours(gl, glu):
        from fixedfunc import context
        from fixedfunc.immediate import COLOR, RECORD, STREAM_DTYPE, TEXCOORD, VERTEX
        asm = context.current().state.asm
        out = []
        for k in range(len(VALUE_CASES)):
            gl.glFinish()
            start = len(asm.stream)
            _value_meshes(gl, k, single)
            view = np.frombuffer(asm.stream, STREAM_DTYPE)
            rec = view[start:].reshape(-1, RECORD).copy()
            del view  # (the stream cannot grow while a view of it lives)
            vertex = np.flatnonzero(rec[:, 0] == VERTEX)
            values = []
            for tag in (COLOR, TEXCOORD):
                hits = np.where(rec[:, 0] == tag, np.arange(len(rec)), -1)
                values.append(rec[np.maximum.accumulate(hits)[vertex], 1:].astype(np.float32))
            out.append(tuple(values))
        return out
    expected, actual = testing.run_mesa(mesa), testing.run_fixedfunc(ours, backend)
    assert [len(e[0]) for e in expected] == [8 * 6] * 4 + [14] * 2
    for k, (e, a) in enumerate(zip(expected, actual)):
        np.testing.assert_array_equal(a[0], e[0], err_msg=f"colors, case {k}")
        np.testing.assert_array_equal(a[1], e[1], err_msg=f"texture coordinates, case {k}")


# -- Mesa's bug: an evaluated attribute new to vbo_exec's format is left stale ---------------
def _stale(reference):
    def scene(gl, glu):
        _ortho(gl, 1.6)
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, SURFACES["4x4"])
        gl.glMap2f(gl.GL_MAP2_COLOR_4, 0, 1, 0, 1, COLORS)
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        gl.glEnable(gl.GL_MAP2_COLOR_4)
        gl.glMapGrid2f(6, 0.0, 1.0, 6, 0.0, 1.0)
        gl.glEvalMesh2(gl.GL_FILL, 0, 6, 0, 6)  # (no glColor yet: the color joins the format)
        gl.glDisable(gl.GL_MAP2_COLOR_4)
        if reference:
            gl.glColor4f(1.0, 1.0, 1.0, 1.0)  # (the current color the evaluation kept)
        gl.glTranslatef(0.0, 0.0, -0.5)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((-1.5, -1.5), (-0.5, -1.5), (-1.0, -0.6)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        return np.asarray(gl.glGetFloatv(gl.GL_CURRENT_COLOR)).tolist()
    return scene


def test_evaluation_keeps_the_current_values(backend):
    """Mesa 22.3's glEvalCoord restores vbo_exec's vertex after evaluating,
    but an attribute the evaluation brought into the format had no value
    there (vbo_exec_wrap_upgrade_vertex does not fill it): the current color
    becomes (0, 0, 0, 0).  fixedfunc keeps it (GL 2.1 section 5.1)."""
    from test_deviations import _matches_reference
    assert testing.run_mesa(_stale(False)) == [0.0, 0.0, 0.0, 0.0]
    _matches_reference(backend, "stale", _stale(False), _stale(True), size=48)


# -- glGetnMap*v (ARB_robustness, GL 4.5) ----------------------------------------------
def _getn_probe(names):
    """Every query of a 1D and a 2D map (and an unset one) under bufSizes
    around what each needs, with PyOpenGL's OpenGL.GL.ARB.robustness forms
    (v None: allocated; an array given) or the GL 4.5 ones (v given)."""
    def probe(gl, glu):
        import numpy as np
        if names == "ARB":
            if gl.__name__.startswith("OpenGL"):
                import OpenGL.GL.ARB.robustness as R
                get = {c: getattr(R, f"glGetnMap{c}vARB") for c in "dfi"}
            else:
                get = {c: gl._EXTENSION_NAMES[("ARB", "robustness")][f"glGetnMap{c}vARB"]
                       for c in "dfi"}
        else:
            get = {c: getattr(gl, f"glGetnMap{c}v") for c in "dfi"}
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.5, 2.0,
                   np.arange(12, dtype=np.float32).reshape(4, 3) * 0.75 - 2.6)
        gl.glMap2d(gl.GL_MAP2_COLOR_4, -1.0, 1.0, 0.25, 3.5,
                   np.arange(24, dtype=np.float64).reshape(2, 3, 4) * 1.5)
        out = []
        for c, dt in (("d", np.float64), ("f", np.float32), ("i", np.int32)):
            item = np.dtype(dt).itemsize
            for target in ("GL_MAP1_VERTEX_3", "GL_MAP2_COLOR_4", "GL_MAP1_NORMAL"):
                for query, n in (("GL_COEFF", 24), ("GL_ORDER", 2), ("GL_DOMAIN", 4)):
                    for size in sorted({0, item, 2 * item, 3 * item, 4 * item, 12 * item,
                                        24 * item, 25 * item, 24 * item - 1}):
                        v = None if names == "ARB" and size % 3 else np.full(256, -7, dt)
                        try:
                            r = get[c](getattr(gl, target), getattr(gl, query), size, v)
                            e = 0
                        except gl.GLError as exc:
                            r, e = None, int(exc.err)
                        r = None if r is None else (type(r).__name__, np.asarray(r).tolist())
                        out.append((c, target, query, size, e, r,
                                    None if v is None else v[:40].tolist()))
            for args in ((0x1234, gl.GL_COEFF, 100), (gl.GL_MAP1_VERTEX_3, 0x1234, 100),
                         (gl.GL_MAP1_VERTEX_3, 0x1234, 0), (0x1234, gl.GL_ORDER, 0)):
                v = np.full(256, -7, dt)
                try:
                    get[c](*args, v)
                    out.append((c, args, 0, v[:40].tolist()))
                except gl.GLError as exc:
                    out.append((c, args, int(exc.err), v[:40].tolist()))
            if names == "ARB":  # (PyOpenGL refuses an array shorter than bufSize says)
                try:
                    get[c](gl.GL_MAP1_VERTEX_3, gl.GL_COEFF, 1000, np.zeros(64, dt))
                except ValueError as exc:
                    out.append(str(exc.args[0]))
        return out
    return probe


def test_getn_map_arb_as_mesa(backend):
    """OpenGL.GL.ARB.robustness' glGetnMap{d,f,i}vARB: Mesa's bufSize
    check (GL_INVALID_OPERATION, nothing written), PyOpenGL's allocation
    (bufSize // 8 doubles, bufSize floats or ints) and results."""
    run_mesa, run_fixedfunc = testing.run_mesa, testing.run_fixedfunc
    probe = _getn_probe("ARB")
    expected = run_mesa(probe)
    assert any(row[4] == 0x0502 for row in expected[:-4])
    assert run_fixedfunc(probe, backend) == expected


def test_getn_map_gl45_names_write_as_the_arb_ones():
    """Mesa 22.3's glGetnMap{d,f,i}v (GL 4.5 names, through PyOpenGL) write
    nothing and raise nothing: a no-op entry point (README's deviations).
    fixedfunc's answer as the ARB ones, which Mesa has."""
    run_mesa, run_fixedfunc = testing.run_mesa, testing.run_fixedfunc
    mesa = run_mesa(_getn_probe("GL45"))
    assert all(row[4] == 0 and row[-1] == [-7] * 40 for row in mesa if len(row) == 7)
    arb = run_mesa(_getn_probe("ARB"))
    ours = run_fixedfunc(_getn_probe("GL45"))
    arb = [row for row in arb if not isinstance(row, str)]
    assert len(arb) == len(ours)
    for a, b in zip(arb, ours):  # (same errors; the values where the ARB wrote into v)
        assert a[:5] == b[:5]
        if len(a) == 7 and a[6] is not None:
            assert a[6] == b[6]
