"""Red Book aapoly.c (chapter 6): a color cube of filled polygons with
antialiased edges, GL_POLYGON_SMOOTH under GL_SRC_ALPHA_SATURATE/GL_ONE
blending, drawn front to back with glDrawElements; 't' turns the
antialiasing off (depth test instead) and on again.  A timer presses 't'
(as the other programs stand timers in for the user)."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

polySmooth = GL_TRUE


def init():
    glCullFace(GL_BACK)
    glEnable(GL_CULL_FACE)
    glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE)
    glClearColor(0.0, 0.0, 0.0, 0.0)


NFACE = 6
NVERT = 8


def drawCube(x0, x1, y0, y1, z0, z1):
    v = [[0.0] * 3 for _ in range(8)]
    c = [[0.0, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 1.0],
         [0.0, 1.0, 0.0, 1.0], [1.0, 1.0, 0.0, 1.0],
         [0.0, 0.0, 1.0, 1.0], [1.0, 0.0, 1.0, 1.0],
         [0.0, 1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0]]

    # indices of front, top, left, bottom, right, back faces
    indices = [4, 5, 6, 7, 2, 3, 7, 6, 0, 4, 7, 3,
               0, 1, 5, 4, 1, 5, 6, 2, 0, 3, 2, 1]

    v[0][0] = v[3][0] = v[4][0] = v[7][0] = x0
    v[1][0] = v[2][0] = v[5][0] = v[6][0] = x1
    v[0][1] = v[1][1] = v[4][1] = v[5][1] = y0
    v[2][1] = v[3][1] = v[6][1] = v[7][1] = y1
    v[0][2] = v[1][2] = v[2][2] = v[3][2] = z0
    v[4][2] = v[5][2] = v[6][2] = v[7][2] = z1

    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, v)
    glColorPointer(4, GL_FLOAT, 0, c)
    glDrawElements(GL_QUADS, NFACE * 4, GL_UNSIGNED_BYTE, indices)
    glDisableClientState(GL_VERTEX_ARRAY)
    glDisableClientState(GL_COLOR_ARRAY)


def display():
    """Note: polygons must be drawn from front to back for proper blending."""
    if polySmooth:
        glClear(GL_COLOR_BUFFER_BIT)
        glEnable(GL_BLEND)
        glEnable(GL_POLYGON_SMOOTH)
        glDisable(GL_DEPTH_TEST)
    else:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glDisable(GL_BLEND)
        glDisable(GL_POLYGON_SMOOTH)
        glEnable(GL_DEPTH_TEST)

    glPushMatrix()
    glTranslatef(0.0, 0.0, -8.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    glRotatef(60.0, 0.0, 1.0, 0.0)
    drawCube(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5)
    glPopMatrix()

    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global polySmooth
    if key in (b"t", b"T"):
        polySmooth = not polySmooth
        glutPostRedisplay()
    elif key == b"\x1b":  # Escape key
        sys.exit(0)


def press(value):
    keyboard(b"t", 0, 0)
    glutTimerFunc(100, press, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ALPHA | GLUT_DEPTH)
glutInitWindowSize(200, 200)
glutCreateWindow(b"aapoly")
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutTimerFunc(100, press, 0)
glutMainLoop()
