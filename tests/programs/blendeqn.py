"""Red Book blendeqn.c (chapter 6): a blue square on a yellow background
blended with GL_ONE/GL_ONE; 'a', 's', 'r', 'm' and 'x' pick
glBlendEquation's GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT,
GL_MIN and GL_MAX.  A timer presses 's', 'm', 'x' and 'a' in turn (as the
other programs stand timers in for the user; 'r' makes a uniform yellow
frame, which the suite refuses to compare as blank).  The window is 128x128 (512x512 in
the book)."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *


def init():
    glClearColor(1.0, 1.0, 0.0, 0.0)

    glBlendFunc(GL_ONE, GL_ONE)
    glEnable(GL_BLEND)


def display():
    glClear(GL_COLOR_BUFFER_BIT)

    glColor3f(0.0, 0.0, 1.0)
    glRectf(-0.5, -0.5, 0.5, 0.5)

    glFlush()


def reshape(w, h):
    aspect = w / h

    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if aspect < 1.0:
        aspect = 1.0 / aspect
        glOrtho(-aspect, aspect, -1.0, 1.0, -1.0, 1.0)
    else:
        glOrtho(-1.0, 1.0, -aspect, aspect, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    if key in (b"a", b"A"):
        # Colors are added as: (1, 1, 0) + (0, 0, 1) = (1, 1, 1)
        # which will produce a white square on a yellow background.
        glBlendEquation(GL_FUNC_ADD)
    elif key in (b"s", b"S"):
        # Colors are subtracted as: (0, 0, 1) - (1, 1, 0) = (-1, -1, 1)
        # which is clamped to (0, 0, 1), producing a blue square on a
        # yellow background
        glBlendEquation(GL_FUNC_SUBTRACT)
    elif key in (b"r", b"R"):
        # Colors are subtracted as: (1, 1, 0) - (0, 0, 1) = (1, 1, -1)
        # which is clamed to (1, 1, 0).  This produces yellow for both
        # the square and the background.
        glBlendEquation(GL_FUNC_REVERSE_SUBTRACT)
    elif key in (b"m", b"M"):
        # The minimum of each component is computed, as
        # [min(1, 0), min(1, 0), min(0, 1)] which equates to (0, 0, 0).
        # This will produce a black square on the yellow background.
        glBlendEquation(GL_MIN)
    elif key in (b"x", b"X"):
        # The minimum of each component is computed, as
        # [max(1, 0), max(1, 0), max(0, 1)] which equates to (1, 1, 1)
        # This will produce a white square on the yellow background.
        glBlendEquation(GL_MAX)
    elif key == b"\x1b":
        sys.exit(0)

    glutPostRedisplay()


KEYS = b"smxa"


def press(value):
    keyboard(KEYS[value:value + 1], 0, 0)
    if value + 1 < len(KEYS):
        glutTimerFunc(100, press, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"blendeqn")
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutTimerFunc(100, press, 0)
glutMainLoop()
