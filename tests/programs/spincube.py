"""A NeHe-style spinning cube: double-buffered, the angle from
GLUT_ELAPSED_TIME in an idle callback, the colors changed by a timer."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0
palette = 0
FACES = (((0, 0, 1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)),
         ((0, 0, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)),
         ((0, 1, 0), (-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)),
         ((0, -1, 0), (-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)),
         ((1, 0, 0), (1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)),
         ((-1, 0, 0), (-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)))
COLORS = ((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1))


def InitGL(width, height):
    glClearColor(0.1, 0.1, 0.2, 0.0)
    glClearDepth(1.0)
    glDepthFunc(GL_LESS)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)


def ReSizeGLScene(width, height):
    if height == 0:
        height = 1
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(width) / float(height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def DrawGLScene():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -6.0)
    glRotatef(angle, 1.0, 1.0, 0.0)
    glBegin(GL_QUADS)
    for i, (normal, *corners) in enumerate(FACES):
        glColor3fv(COLORS[(i + palette) % 6])
        for c in corners:
            glVertex3f(*c)
    glEnd()
    glutSwapBuffers()


def idle():
    global angle
    angle = glutGet(GLUT_ELAPSED_TIME) * 0.09
    glutPostRedisplay()


def recolor(value):
    global palette
    palette = value
    glutTimerFunc(50, recolor, value + 1)


def keyPressed(key, x, y):
    if key == b"\x1b":
        glutLeaveMainLoop()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(128, 128)
glutInitWindowPosition(0, 0)
window = glutCreateWindow(b"NeHe-style cube")
glutDisplayFunc(DrawGLScene)
glutIdleFunc(idle)
glutReshapeFunc(ReSizeGLScene)
glutKeyboardFunc(keyPressed)
glutTimerFunc(50, recolor, 1)
InitGL(128, 128)
glutMainLoop()
