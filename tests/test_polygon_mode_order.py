"""glPolygonMode with front and back faces in different modes: Mesa draws
each triangle in primitive order, in its own face's mode (its draw
pipeline's unfilled stage works triangle by triangle), so where front and
back faces of one draw overlap, the later triangle wins whatever its mode."""
import math

import numpy as np
import pytest

from fixedfunc import testing

from geometry import draw_by


def _exact(scene, backend, name, size=64):
    expected = testing.render_mesa(scene, size, size)
    actual = testing.render_fixedfunc(scene, size, size, backend)
    testing.assert_images_match(expected, actual, f"{name}-{backend}", max_off_fraction=0.0,
                                off_threshold=0, max_mean=1.0)


def test_strip_back_line(backend):
    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        gl.glVertex4f(0.75858, 0.06392, 0.59032, 0.94)
        gl.glVertex3f(0.443, -0.157, 0.324)
        gl.glVertex3f(-0.524, 0.78, 0.053)
        gl.glColor4f(0.971, 0.833, 0.765, 0.97)
        gl.glVertex2i(1, 0)
        gl.glEnd()
    _exact(scene, backend, "order-strip", 48)


def test_fan_front_line(backend):
    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
        gl.glRotatef(53.8, -0.372, 0.555, 0.244)
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        gl.glVertex2d(-0.372, -0.57)
        gl.glVertex2d(-0.718, -0.076)
        gl.glVertex3f(-0.184, 0.734, 0.63)
        gl.glColor3ubv([31, 131, 189])
        gl.glVertex4f(-0.164298, 0.315594, -0.483438, 1.182)
        gl.glEnd()
    _exact(scene, backend, "order-fan", 48)


def _sphere(slices=12, stacks=8, r=0.8):
    """Unit normals and primitives (mode name, index list) of a closed sphere
    of radius ``r``: quad strips between the rings and a triangle fan at each
    pole, so that no triangle is degenerate."""
    verts = [(0.0, 1.0, 0.0)]
    for i in range(1, stacks):
        phi = math.pi * i / stacks
        for j in range(slices):
            th = 2 * math.pi * j / slices
            verts.append((math.sin(phi) * math.cos(th), math.cos(phi),
                          math.sin(phi) * math.sin(th)))
    verts.append((0.0, -1.0, 0.0))
    bottom = len(verts) - 1

    def ring(i, j):
        return 1 + (i - 1) * slices + j % slices
    prims = [("GL_TRIANGLE_FAN", [0] + [ring(1, j) for j in range(slices, -1, -1)])]
    for i in range(1, stacks - 1):
        row = []
        for j in range(slices + 1):
            row += [ring(i, j), ring(i + 1, j)]
        prims.append(("GL_QUAD_STRIP", row))
    prims.append(("GL_TRIANGLE_FAN", [bottom] + [ring(stacks - 1, j) for j in range(slices + 1)]))
    return np.array(verts, np.float32), r, prims


@pytest.mark.parametrize("front_face", ["GL_CCW", "GL_CW"])
@pytest.mark.parametrize("modes", [("GL_FILL", "GL_LINE"), ("GL_LINE", "GL_FILL"),
                                   ("GL_FILL", "GL_POINT"), ("GL_POINT", "GL_LINE")])
@pytest.mark.parametrize("how", ["immediate", "elements", "list"])
def test_lit_sphere(backend, how, modes, front_face):
    verts, r, prims = _sphere()

    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, modes[0]))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, modes[1]))
        gl.glFrontFace(getattr(gl, front_face))
        gl.glPointSize(3.0)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 1.0, 1.0, 0.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.9, 0.3, 1.0))
        gl.glRotatef(30.0, 1.0, 0.4, 0.0)
        if how == "elements":
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
            pos = np.ascontiguousarray(verts * r)
            gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
            gl.glNormalPointer(gl.GL_FLOAT, 0, verts)
            for mode, row in prims:
                gl.glDrawElements(getattr(gl, mode), len(row), gl.GL_UNSIGNED_INT,
                                  np.array(row, np.uint32))
            gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
            gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
            return

        def draw():
            for mode, row in prims:
                gl.glBegin(getattr(gl, mode))
                for k in row:
                    gl.glNormal3f(*map(float, verts[k]))
                    gl.glVertex3f(*map(float, verts[k] * r))
                gl.glEnd()
        draw_by(gl, how, draw)
    _exact(scene, backend, f"order-sphere-{how}-{modes[0]}-{modes[1]}-{front_face}")


@pytest.mark.parametrize("back", ["GL_LINE", "GL_FILL"])
def test_triangles_crossing_w_zero(backend, back):
    """Triangles with a vertex behind the eye (w < 0), clipped, overlapping
    triangles of the other facing: the facing is the winding of the visible,
    clipped part.  (Flat: smooth colours of such clipped triangles are off by
    one here and there whatever the polygon mode, a separate matter.)"""
    def scene(gl, glu):
        gl.glShadeModel(gl.GL_FLAT)
        gl.glPolygonMode(gl.GL_FRONT, gl.GL_FILL if back == "GL_LINE" else gl.GL_LINE)
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, back))
        gl.glBegin(gl.GL_TRIANGLES)
        tris = [
            [(-0.8, -0.8, 0, 1), (0.8, -0.6, 0, 1), (0.2, 0.5, 0, -0.5)],
            [(-0.7, 0.7, 0, 1), (0.6, -0.7, 0, 1), (0.7, 0.6, 0, 1)],
            [(0.3, 0.2, 0, -1), (-0.9, 0.1, 0, 1), (0.5, 0.9, 0, 1)],
            [(-0.6, -0.5, 0, 1), (0.5, 0.8, 0, 1), (-0.2, 0.9, 0, 1)],
            [(0.9, -0.9, 0, 1), (-0.4, 0.3, 0, -0.3), (-0.9, -0.2, 0, 1)],
            [(-0.5, -0.9, 0, 1), (0.9, 0.0, 0, 1), (-0.5, 0.5, 0, 1)],
        ]
        colors = [(1, 0.2, 0.2), (0.2, 1, 0.2), (0.3, 0.3, 1), (1, 1, 0.2), (1, 0.2, 1),
                  (0.2, 1, 1)]
        for tri, c in zip(tris, colors):
            gl.glColor3f(*c)
            for v in tri:
                gl.glVertex4f(*v)
        gl.glEnd()
    _exact(scene, backend, f"order-wzero-{back}")


@pytest.mark.parametrize("back", ["GL_LINE", "GL_POINT"])
def test_batch_across_matrix_changes(backend, back):
    """One immediate-mode batch whose glBegin/glEnd pairs take different
    matrices (mirrored ones flip the facing): the order holds across them."""
    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, back))
        gl.glPointSize(4.0)
        gl.glLineWidth(3.0)
        for k, sx in enumerate((1.0, -1.0, 1.0, -1.0)):
            gl.glPushMatrix()
            gl.glRotatef(25.0 * k, 0.0, 0.0, 1.0)
            gl.glScalef(sx, 1.0, 1.0)
            gl.glColor3f(0.3 + 0.2 * k, 1.0 - 0.2 * k, 0.5)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glVertex2f(-0.7, -0.6)
            gl.glVertex2f(0.8, -0.3)
            gl.glVertex2f(-0.1, 0.8)
            gl.glEnd()
            gl.glPopMatrix()
    _exact(scene, backend, f"order-batch-{back}")
