"""Red Book alpha.c (chapter 6): two overlapping triangles, yellow and cyan,
both 0.75 alpha, blended with GL_SRC_ALPHA/GL_ONE_MINUS_SRC_ALPHA; 't'
swaps which one is drawn first.  A timer presses 't' (as the other programs
stand timers in for the user)."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

leftFirst = GL_TRUE


def init():
    """Initialize alpha blending function."""
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glShadeModel(GL_FLAT)
    glClearColor(0.0, 0.0, 0.0, 0.0)


def drawLeftTriangle():
    # draw yellow triangle on LHS of screen
    glBegin(GL_TRIANGLES)
    glColor4f(1.0, 1.0, 0.0, 0.75)
    glVertex3f(0.1, 0.9, 0.0)
    glVertex3f(0.1, 0.1, 0.0)
    glVertex3f(0.7, 0.5, 0.0)
    glEnd()


def drawRightTriangle():
    # draw cyan triangle on RHS of screen
    glBegin(GL_TRIANGLES)
    glColor4f(0.0, 1.0, 1.0, 0.75)
    glVertex3f(0.9, 0.9, 0.0)
    glVertex3f(0.3, 0.5, 0.0)
    glVertex3f(0.9, 0.1, 0.0)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT)

    if leftFirst:
        drawLeftTriangle()
        drawRightTriangle()
    else:
        drawRightTriangle()
        drawLeftTriangle()

    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        gluOrtho2D(0.0, 1.0, 0.0, 1.0 * h / w)
    else:
        gluOrtho2D(0.0, 1.0 * w / h, 0.0, 1.0)


def keyboard(key, x, y):
    global leftFirst
    if key in (b"t", b"T"):
        leftFirst = not leftFirst
        glutPostRedisplay()
    elif key == b"\x1b":  # Escape key
        sys.exit(0)


def press(value):
    keyboard(b"t", 0, 0)
    glutTimerFunc(100, press, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(200, 200)
glutCreateWindow(b"alpha")
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutTimerFunc(100, press, 0)
glutMainLoop()
