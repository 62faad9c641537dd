"""400 objects a frame, each glPushMatrix, glTranslatef, glMaterialfv,
glCallList of a lit cube, glPopMatrix; the view turns a degree a frame."""
S = 0.03
FACES = (((0, 0, 1), ((-S, -S, S), (S, -S, S), (S, S, S), (-S, S, S))),
         ((0, 0, -1), ((-S, -S, -S), (-S, S, -S), (S, S, -S), (S, -S, -S))),
         ((1, 0, 0), ((S, -S, -S), (S, S, -S), (S, S, S), (S, -S, S))),
         ((-1, 0, 0), ((-S, -S, -S), (-S, -S, S), (-S, S, S), (-S, S, -S))),
         ((0, 1, 0), ((-S, S, -S), (-S, S, S), (S, S, S), (S, S, -S))),
         ((0, -1, 0), ((-S, -S, -S), (S, -S, -S), (S, -S, S), (-S, -S, S))))
OBJECTS = [(-0.95 + 0.1 * (k % 20), -0.95 + 0.1 * (k // 20),
            (k % 20 / 20.0, 0.3 + 0.5 * (k // 20) / 20.0, 1.0 - k % 7 / 7.0, 1.0))
           for k in range(400)]


def setup():
    global CUBE
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.3, 0.5, 1.0, 0.0))
    CUBE = glGenLists(1)
    glNewList(CUBE, GL_COMPILE)
    glBegin(GL_QUADS)
    for normal, corners in FACES:
        glNormal3f(*normal)
        for corner in corners:
            glVertex3f(*corner)
    glEnd()
    glEndList()


def frame(n):
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glRotatef(20.0 + n % 360, 1.0, 1.0, 0.0)
    for x, y, color in OBJECTS:
        glPushMatrix()
        glTranslatef(x, y, 0.0)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, color)
        glCallList(CUBE)
        glPopMatrix()
