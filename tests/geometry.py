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


def nearest_texture(gl, name, image, fmt="GL_RGBA"):
    """Texture ``name`` (GL_TEXTURE_2D) holding the uint8 (h, w, n) ``image``,
    GL_NEAREST both ways, bound and enabled."""
    height, width = image.shape[:2]
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    f = getattr(gl, fmt)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, f, width, height, 0, f, gl.GL_UNSIGNED_BYTE, image)
    gl.glEnable(gl.GL_TEXTURE_2D)


def points_around_scissor_rows(gl, polygons=False, size=64):
    """Points (or GL_POINT triangles' corners) on the window rows around a
    scissor box from y = 20 to 31: 17-21 and 30-33, every other column."""
    def px(i):
        return (i + 0.5) / (size / 2.0) - 1.0
    rows = (17, 18, 19, 20, 21, 30, 31, 32, 33)
    if polygons:
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
        gl.glBegin(gl.GL_TRIANGLES)
        for i in range(0, size, 4):
            for j in rows:
                gl.glVertex2f(px(i), px(j))
                gl.glVertex2f(px(i + 2), px(j))
                gl.glVertex2f(px(i + 1), px(j) + 0.0001)
    else:
        gl.glBegin(gl.GL_POINTS)
        for i in range(0, size, 2):
            for j in rows:
                gl.glVertex2f(px(i) + 0.3 / size, px(j) + 0.2 / size)
    gl.glEnd()


def textured_quad(gl, x, y, size=0.4):
    """A square from (x, y), texture coordinates 0-1 across it."""
    gl.glBegin(gl.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x + size * s, y + size * t)
    gl.glEnd()
