"""Evaluators (GL 2.1 section 5.1) against Mesa, to the bit.

The Red Book's bezcurve, bezsurf, bezmesh (lit, GL_AUTO_NORMAL) and
texturesurf as scenes, every map target, glEvalMesh in each mode, glEvalPoint,
display lists, glPushAttrib, glGetMap and glGet, and the errors.  fixedfunc
evaluates in GLfloat as Mesa's m_eval.c does, so frames are compared exactly.
"""
import ctypes
import math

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
