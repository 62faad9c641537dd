"""Red Book fogcoord.c (chapter 6): a triangle in GL_EXP fog whose vertices
carry explicit fog coordinates (glFogCoordfEXT, GL_FOG_COORDINATE_EXT as
the coordinate source).  'c' and 'C' switch the source to
GL_FRAGMENT_DEPTH_EXT and back, '1'/'2'/'3' and '8'/'9'/'0' raise and lower
the three coordinates, 'b' and 'f' move the triangle back and forth.  A
timer presses c, C, 1, 3, 9 and b in turn (as the other programs stand
timers in for the user).  The window is 160x160 (500x500 in the book)."""
import sys

from OpenGL.GL import *
from OpenGL.GL.EXT.fog_coord import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

f1 = f2 = f3 = 0.0


def init():
    """Initialize fog"""
    global f1, f2, f3
    fogColor = [0.0, 0.25, 0.25, 1.0]
    f1 = 1.0
    f2 = 5.0
    f3 = 10.0

    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_EXP)
    glFogfv(GL_FOG_COLOR, fogColor)
    glFogf(GL_FOG_DENSITY, 0.25)
    glHint(GL_FOG_HINT, GL_DONT_CARE)
    glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FOG_COORDINATE_EXT)
    glClearColor(0.0, 0.25, 0.25, 1.0)  # fog color


def display():
    """display() draws a triangle at an angle."""
    glClear(GL_COLOR_BUFFER_BIT)

    glColor3f(1.0, 0.75, 0.0)
    glBegin(GL_TRIANGLES)
    glFogCoordfEXT(f1)
    glVertex3f(2.0, -2.0, 0.0)
    glFogCoordfEXT(f2)
    glVertex3f(-2.0, 0.0, -5.0)
    glFogCoordfEXT(f3)
    glVertex3f(0.0, 2.0, -10.0)
    glEnd()

    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, 1.0, 0.25, 25.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def keyboard(key, x, y):
    global f1, f2, f3
    if key == b"c":
        glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FRAGMENT_DEPTH_EXT)
        glutPostRedisplay()
    elif key == b"C":
        glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FOG_COORDINATE_EXT)
        glutPostRedisplay()
    elif key == b"1":
        f1 = f1 + 0.25
        glutPostRedisplay()
    elif key == b"2":
        f2 = f2 + 0.25
        glutPostRedisplay()
    elif key == b"3":
        f3 = f3 + 0.25
        glutPostRedisplay()
    elif key == b"8":
        if f1 > 0.25:
            f1 = f1 - 0.25
            glutPostRedisplay()
    elif key == b"9":
        if f2 > 0.25:
            f2 = f2 - 0.25
            glutPostRedisplay()
    elif key == b"0":
        if f3 > 0.25:
            f3 = f3 - 0.25
            glutPostRedisplay()
    elif key == b"b":
        glMatrixMode(GL_MODELVIEW)
        glTranslatef(0.0, 0.0, -0.25)
        glutPostRedisplay()
    elif key == b"f":
        glMatrixMode(GL_MODELVIEW)
        glTranslatef(0.0, 0.0, 0.25)
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(0)


KEYS = b"cC139b"


def press(value):
    keyboard(KEYS[value:value + 1], 0, 0)
    if value + 1 < len(KEYS):
        glutTimerFunc(100, press, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(160, 160)
glutCreateWindow(b"fogcoord")
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutTimerFunc(100, press, 0)
glutMainLoop()
