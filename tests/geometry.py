"""Geometry for reference scenes, written against the PyOpenGL names only."""
import math


def sphere(gl, radius=0.8, stacks=14, slices=20, mode="GL_QUAD_STRIP", normal_scale=1.0):
    """A lit sphere: quad strips with unit normals (times ``normal_scale``)."""
    for i in range(stacks):
        t0 = math.pi * i / stacks - math.pi / 2
        t1 = math.pi * (i + 1) / stacks - math.pi / 2
        gl.glBegin(getattr(gl, mode))
        for j in range(slices + 1):
            p = 2 * math.pi * j / slices
            for t in (t1, t0):
                x, y, z = math.cos(t) * math.cos(p), math.sin(t), math.cos(t) * math.sin(p)
                gl.glNormal3f(x * normal_scale, y * normal_scale, z * normal_scale)
                gl.glVertex3f(radius * x, radius * y, radius * z)
        gl.glEnd()


def plane(gl, n=12, z=0.0, size=1.0, normal=(0.0, 0.0, 1.0)):
    """An n x n grid of quads in the z = const plane, facing +z."""
    gl.glNormal3f(*normal)
    step = 2.0 * size / n
    gl.glBegin(gl.GL_QUADS)
    for i in range(n):
        for j in range(n):
            x, y = -size + i * step, -size + j * step
            gl.glVertex3f(x, y, z)
            gl.glVertex3f(x + step, y, z)
            gl.glVertex3f(x + step, y + step, z)
            gl.glVertex3f(x, y + step, z)
    gl.glEnd()


def perspective(gl, glu, eye_z=3.0):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -eye_z)


def lights_on(gl, *indices):
    gl.glEnable(gl.GL_LIGHTING)
    for i in indices:
        gl.glEnable(gl.GL_LIGHT0 + i)


def draw_by(gl, how, draw):
    """``draw()`` as it comes, or (``how == "list"``) compiled into a display
    list and called."""
    if how != "list":
        return draw()
    n = gl.glGenLists(1)
    gl.glNewList(n, gl.GL_COMPILE)
    draw()
    gl.glEndList()
    gl.glCallList(n)
