"""Red Book aargb.c (chapter 6): two antialiased lines forming an X,
GL_LINE_SMOOTH with GL_SRC_ALPHA/GL_ONE_MINUS_SRC_ALPHA blending, 1.5 pixels
wide; 'r' rotates them 20 degrees in opposite directions.  A timer presses
'r' (as the other programs stand timers in for the user); the line width
queries go to stderr (the harness reads stdout)."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

rotAngle = 0.0


def init():
    """Initialize antialiasing for RGBA mode, including alpha blending, hint,
    and line width.  Print out implementation specific info on line width
    granularity and width."""
    values = glGetFloatv(GL_LINE_WIDTH_GRANULARITY)
    print("GL_LINE_WIDTH_GRANULARITY value is %3.1f" % values, file=sys.stderr)
    values = glGetFloatv(GL_LINE_WIDTH_RANGE)
    print("GL_LINE_WIDTH_RANGE values are %3.1f %3.1f" % (values[0], values[1]),
          file=sys.stderr)

    glEnable(GL_LINE_SMOOTH)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE)
    glLineWidth(1.5)

    glClearColor(0.0, 0.0, 0.0, 0.0)


def display():
    """Draw 2 diagonal lines to form an X."""
    glClear(GL_COLOR_BUFFER_BIT)

    glColor3f(0.0, 1.0, 0.0)
    glPushMatrix()
    glRotatef(-rotAngle, 0.0, 0.0, 0.1)
    glBegin(GL_LINES)
    glVertex2f(-0.5, 0.5)
    glVertex2f(0.5, -0.5)
    glEnd()
    glPopMatrix()

    glColor3f(0.0, 0.0, 1.0)
    glPushMatrix()
    glRotatef(rotAngle, 0.0, 0.0, 0.1)
    glBegin(GL_LINES)
    glVertex2f(0.5, 0.5)
    glVertex2f(-0.5, -0.5)
    glEnd()
    glPopMatrix()

    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        gluOrtho2D(-1.0, 1.0, -1.0 * h / w, 1.0 * h / w)
    else:
        gluOrtho2D(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global rotAngle
    if key in (b"r", b"R"):
        rotAngle += 20.0
        if rotAngle >= 360.0:
            rotAngle = 0.0
        glutPostRedisplay()
    elif key == b"\x1b":  # Escape key
        sys.exit(0)


def press(value):
    keyboard(b"r", 0, 0)
    glutTimerFunc(100, press, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(200, 200)
glutCreateWindow(b"aargb")
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutTimerFunc(100, press, 0)
glutMainLoop()
