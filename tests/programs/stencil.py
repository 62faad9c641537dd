"""Red Book stencil.c, in PyOpenGL + GLUT: a diamond written into the stencil
buffer at reshape time; a blue sphere drawn where the stencil is 1, two
yellow tori where it is not.  Double-buffered, with a stencil buffer."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

YELLOWMAT, BLUEMAT = 1, 2


def init():
    yellow_diffuse = [0.7, 0.7, 0.0, 1.0]
    yellow_specular = [1.0, 1.0, 1.0, 1.0]
    blue_diffuse = [0.1, 0.1, 0.7, 1.0]
    blue_specular = [0.1, 1.0, 1.0, 1.0]
    position_one = [1.0, 1.0, 1.0, 0.0]

    glNewList(YELLOWMAT, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, yellow_diffuse)
    glMaterialfv(GL_FRONT, GL_SPECULAR, yellow_specular)
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0)
    glEndList()

    glNewList(BLUEMAT, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue_diffuse)
    glMaterialfv(GL_FRONT, GL_SPECULAR, blue_specular)
    glMaterialf(GL_FRONT, GL_SHININESS, 45.0)
    glEndList()

    glLightfv(GL_LIGHT0, GL_POSITION, position_one)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHTING)
    glEnable(GL_DEPTH_TEST)
    glClearStencil(0x0)
    glEnable(GL_STENCIL_TEST)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    # the blue sphere where the stencil is 1
    glStencilFunc(GL_EQUAL, 0x1, 0x1)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glCallList(BLUEMAT)
    glutSolidSphere(0.5, 15, 15)
    # the tori where the stencil is not 1
    glStencilFunc(GL_NOTEQUAL, 0x1, 0x1)
    glPushMatrix()
    glRotatef(45.0, 0.0, 0.0, 1.0)
    glRotatef(45.0, 0.0, 1.0, 0.0)
    glCallList(YELLOWMAT)
    glutSolidTorus(0.275, 0.85, 15, 15)
    glPushMatrix()
    glRotatef(90.0, 1.0, 0.0, 0.0)
    glutSolidTorus(0.275, 0.85, 15, 15)
    glPopMatrix()
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    # a diamond-shaped stencil area
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        gluOrtho2D(-3.0, 3.0, -3.0 * h / w, 3.0 * h / w)
    else:
        gluOrtho2D(-3.0 * w / h, 3.0 * w / h, -3.0, 3.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()

    glClear(GL_STENCIL_BUFFER_BIT)
    glStencilFunc(GL_ALWAYS, 0x1, 0x1)
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
    glBegin(GL_QUADS)
    glVertex2f(-1.0, 0.0)
    glVertex2f(0.0, 1.0)
    glVertex2f(1.0, 0.0)
    glVertex2f(0.0, -1.0)
    glEnd()

    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 3.0, 7.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(200, 200)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
