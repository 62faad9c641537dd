"""Red Book multisamp.c (chapter 6): in a GLUT_MULTISAMPLE window, a
"pinwheel" of lines 1 to 3 pixels wide and triangles drawn twice, with
GL_MULTISAMPLE enabled (left) and disabled (right), over a checkerboard of
quads; 'b' toggles the checkerboard.  The sample counts go to stderr (the
harness reads stdout).  A timer presses 'b' (as the other programs stand
timers in for the user).  The window is 200x100 (600x300 in the book)."""
import sys

from OpenGL.GL import *
from OpenGL.GL.ARB.multisample import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

bgtoggle = 1


def init():
    """Print out state values related to multisampling.  Create display list
    with "pinwheel" of lines and triangles."""
    glClearColor(0.0, 0.0, 0.0, 0.0)
    buf = glGetIntegerv(GL_SAMPLE_BUFFERS_ARB)
    print("number of sample buffers is %d" % buf, file=sys.stderr)
    sbuf = glGetIntegerv(GL_SAMPLES_ARB)
    print("number of samples is %d" % sbuf, file=sys.stderr)

    glNewList(1, GL_COMPILE)
    for i in range(19):
        glPushMatrix()
        glRotatef(360.0 * i / 19.0, 0.0, 0.0, 1.0)
        glColor3f(1.0, 1.0, 1.0)
        glLineWidth((i % 3) + 1.0)
        glBegin(GL_LINES)
        glVertex2f(0.25, 0.05)
        glVertex2f(0.9, 0.2)
        glEnd()
        glColor3f(0.0, 1.0, 1.0)
        glBegin(GL_TRIANGLES)
        glVertex2f(0.25, 0.0)
        glVertex2f(0.9, 0.0)
        glVertex2f(0.875, 0.10)
        glEnd()
        glPopMatrix()
    glEndList()

    glNewList(2, GL_COMPILE)
    glColor3f(1.0, 0.5, 0.0)
    glBegin(GL_QUADS)
    for i in range(16):
        for j in range(16):
            if ((i + j) % 2) == 0:
                glVertex2f(-2.0 + (i * 0.25), -2.0 + (j * 0.25))
                glVertex2f(-2.0 + (i * 0.25), -1.75 + (j * 0.25))
                glVertex2f(-1.75 + (i * 0.25), -1.75 + (j * 0.25))
                glVertex2f(-1.75 + (i * 0.25), -2.0 + (j * 0.25))
    glEnd()
    glEndList()


def display():
    """Draw two sets of primitives, so that you can compare the user of
    multisampling against its absence.

    This code enables antialiasing and draws one display list and disables
    and draws the other display list"""
    glClear(GL_COLOR_BUFFER_BIT)

    if bgtoggle:
        glCallList(2)

    glEnable(GL_MULTISAMPLE_ARB)
    glPushMatrix()
    glTranslatef(-1.0, 0.0, 0.0)
    glCallList(1)
    glPopMatrix()

    glDisable(GL_MULTISAMPLE_ARB)
    glPushMatrix()
    glTranslatef(1.0, 0.0, 0.0)
    glCallList(1)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= (2 * h):
        gluOrtho2D(-2.0, 2.0, -2.0 * h / w, 2.0 * h / w)
    else:
        gluOrtho2D(-2.0 * w / h, 2.0 * w / h, -2.0, 2.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global bgtoggle
    if key in (b"b", b"B"):
        bgtoggle = not bgtoggle
        glutPostRedisplay()
    elif key == b"\x1b":  # Escape Key
        sys.exit(0)


def press(value):
    keyboard(b"b", 0, 0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_MULTISAMPLE)
glutInitWindowSize(200, 100)
glutCreateWindow(b"multisamp")
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutTimerFunc(100, press, 0)
glutMainLoop()
