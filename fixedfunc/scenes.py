"""fixedfunc.scenes: the demo content that ``fixedfunc render`` draws.

Public, and no part of the GL core (nothing in fixedfunc imports it but the
command line): a small set of scenes, written against the PyOpenGL names
only.  Each scene is ``scene(gl, glu, width, height)`` (``gl``, ``glu``:
fixedfunc.gl/glu or OpenGL.GL/GLU), so the same code runs on fixedfunc or,
for comparison, on PyOpenGL.  :data:`SCENES` maps each name to its scene,
:data:`DEFAULT` is the one ``fixedfunc render`` draws unless told
(``--scene``).
"""
__all__ = ["DEFAULT", "MATERIALS", "SCENES", "cubes", "spheres"]


def _cube(gl):
    faces = [
        ((1.0, 0.2, 0.2), [(1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)]),
        ((0.2, 1.0, 0.2), [(-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)]),
        ((0.2, 0.4, 1.0), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
        ((1.0, 1.0, 0.2), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
        ((1.0, 0.2, 1.0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)]),
        ((0.2, 1.0, 1.0), [(-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)]),
    ]
    gl.glBegin(gl.GL_QUADS)
    for (r, g, b), corners in faces:
        for k, v in enumerate(corners):
            shade = 0.55 + 0.15 * k
            gl.glColor3f(r * shade, g * shade, b * shade)
            gl.glVertex3f(*v)
    gl.glEnd()


def cubes(gl, glu, width, height):
    """Two colored cubes, depth tested: one smooth, one flat, plus a wireframe."""
    gl.glViewport(0, 0, width, height)
    gl.glClearColor(0.08, 0.09, 0.12, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(40.0, width / float(height), 1.0, 50.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0.0, 2.5, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    for x, model, mode in ((-2.6, gl.GL_SMOOTH, gl.GL_FILL), (0.0, gl.GL_FLAT, gl.GL_FILL),
                           (2.6, gl.GL_SMOOTH, gl.GL_LINE)):
        gl.glPushMatrix()
        gl.glTranslatef(x, 0.0, 0.0)
        gl.glRotatef(30.0, 1.0, 0.0, 0.0)
        gl.glRotatef(40.0 + 25.0 * x, 0.0, 1.0, 0.0)
        gl.glShadeModel(model)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, mode)
        gl.glLineWidth(2.0)
        _cube(gl)
        gl.glPopMatrix()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)


def _sphere(gl, stacks=24, slices=32):
    """A unit sphere of quad strips, in double precision: the scene's own, not
    gluSphere's or glutSolidSphere's (those reproduce libGLU's and freeglut's
    float arithmetic and vertex order; this picture keeps its own)."""
    import math
    for i in range(stacks):
        t0 = math.pi * i / stacks - math.pi / 2
        t1 = t0 + math.pi / stacks
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            p = 2 * math.pi * j / slices
            for t in (t1, t0):
                x, y, z = math.cos(t) * math.cos(p), math.sin(t), math.cos(t) * math.sin(p)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(x, y, z)
        gl.glEnd()


# (ambient, diffuse, specular, shininess): Red Book style materials.
MATERIALS = [
    ((0.25, 0.20, 0.07), (0.75, 0.61, 0.23), (0.63, 0.56, 0.37), 51.2),   # gold
    ((0.02, 0.17, 0.02), (0.08, 0.61, 0.08), (0.63, 0.73, 0.63), 76.8),   # emerald
    ((0.17, 0.01, 0.01), (0.61, 0.04, 0.04), (0.73, 0.63, 0.63), 76.8),   # ruby
    ((0.10, 0.19, 0.17), (0.40, 0.74, 0.69), (0.30, 0.31, 0.31), 12.8),   # turquoise
    ((0.19, 0.19, 0.19), (0.51, 0.51, 0.51), (0.51, 0.51, 0.51), 51.2),   # silver
    ((0.05, 0.05, 0.20), (0.18, 0.17, 0.60), (0.90, 0.90, 1.00), 110.0),  # blue plastic
]


def spheres(gl, glu, width, height):
    """Six materials under two lights; flat, Gouraud, and a spot on the floor."""
    gl.glViewport(0, 0, width, height)
    gl.glClearColor(0.05, 0.06, 0.08, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(35.0, width / float(height), 1.0, 50.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0.0, 3.0, 10.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [-3.0, 4.0, 5.0, 0.0])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [0.0, 3.5, 0.0, 1.0])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, [0.9, 0.8, 0.6, 1.0])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, [0.0, -1.0, 0.0])
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 35.0)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 8.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    for k, (amb, dif, spe, shine) in enumerate(MATERIALS):
        gl.glPushMatrix()
        gl.glTranslatef(-2.6 + 2.6 * (k % 3), 1.2 - 2.4 * (k // 3), 0.0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, amb + (1.0,))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, dif + (1.0,))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, spe + (1.0,))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, shine)
        gl.glShadeModel(gl.GL_FLAT if k == 3 else gl.GL_SMOOTH)
        _sphere(gl, *((10, 14) if k == 3 else (24, 32)))
        gl.glPopMatrix()
    # The floor, lit by the spot.
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.6, 0.6, 0.6, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.0, 0.0, 0.0, 1.0])
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_QUADS)
    n = 24
    for i in range(n):
        for j in range(n):
            x, z = -6.0 + 12.0 * i / n, -6.0 + 12.0 * j / n
            d = 12.0 / n
            gl.glVertex3f(x, -2.4, z)
            gl.glVertex3f(x, -2.4, z + d)
            gl.glVertex3f(x + d, -2.4, z + d)
            gl.glVertex3f(x + d, -2.4, z)
    gl.glEnd()
    gl.glDisable(gl.GL_LIGHTING)


SCENES = {"spheres": spheres, "cubes": cubes}
DEFAULT = "spheres"
