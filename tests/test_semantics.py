"""Exact semantics under call sequences real programs make (issue [4]).

Each test runs the same calls through Mesa's compatibility profile and
through fixedfunc and compares what GL reports or draws.
"""
import numpy as np



def ortho(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.2, 1.2, -1.2, 1.2, -2, 2)
    gl.glMatrixMode(gl.GL_MODELVIEW)


def _array_quad(gl):
    verts = np.array([[-0.9, -0.9, 0], [-0.3, -0.9, 0], [-0.3, -0.3, 0], [-0.9, -0.3, 0]],
                     np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def _triangle(gl):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0.5, 0)
    gl.glVertex2f(-0.5, -0.5)
    gl.glVertex2f(0.5, -0.5)
    gl.glVertex2f(0.0, 0.5)
    gl.glEnd()


def test_immediate_after_array_draw_takes_the_new_matrices(check):
    """glDrawArrays, glTranslatef, then glBegin/glEnd: the triangle moves."""
    def scene(gl, glu):
        ortho(gl)
        _array_quad(gl)
        gl.glTranslatef(0.5, 0.2, 0)
        _triangle(gl)
    check(scene)


def test_immediate_after_list_call_takes_the_new_matrices(check):
    def scene(gl, glu):
        ortho(gl)
        quad = gl.glGenLists(1)
        gl.glNewList(quad, gl.GL_COMPILE)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-0.9, -0.9), (-0.3, -0.9), (-0.3, -0.3), (-0.9, -0.3)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glEndList()
        gl.glCallList(quad)
        gl.glRotatef(30, 0, 0, 1)
        _triangle(gl)
        gl.glTranslatef(0.2, 0.2, 0)
        gl.glCallList(quad)
        gl.glTranslatef(-0.4, 0.1, 0)
        _triangle(gl)
    check(scene)


def test_quadric_after_array_draw_takes_the_new_matrices(check):
    def scene(gl, glu):
        ortho(gl)
        _array_quad(gl)
        gl.glTranslatef(0.4, 0.4, 0)
        q = glu.gluNewQuadric()
        glu.gluDisk(q, 0.0, 0.3, 12, 2)
        glu.gluDeleteQuadric(q)
    check(scene)
