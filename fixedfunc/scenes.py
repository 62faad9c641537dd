"""Built-in demo scenes, written against the PyOpenGL names only.

Each scene is ``scene(gl, glu, width, height)`` so the same code can run on
fixedfunc or, for comparison, on PyOpenGL.
"""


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


SCENES = {"cubes": cubes}
DEFAULT = "cubes"
