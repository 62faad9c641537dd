"""Red Book pointp.c (chapter 6): 250 random smooth, blended points in a
display list, sized by glPointParameterfvEXT's distance attenuation (linear
at first) with a fade threshold of 2, in a GLUT_MULTISAMPLE window; 'c',
'l' and 'q' pick constant, linear and quadratic attenuation, '+' and '-'
change the point size, 'b' and 'f' move back and forth.  rand() is Python's
random, seeded as srand(12345).  A timer presses c, q, +, f and l in turn
(as the other programs stand timers in for the user).  The window is
160x160 (500x500 in the book)."""
import random
import sys

from OpenGL.GL import *
from OpenGL.GL.EXT.point_parameters import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

psize = 7.0
pmax = [0.0]
constant = [1.0, 0.0, 0.0]
linear = [0.0, 0.12, 0.0]
quadratic = [0.0, 0.0, 0.01]


def init():
    global pmax
    random.seed(12345)

    glNewList(1, GL_COMPILE)
    glBegin(GL_POINTS)
    for i in range(250):
        glColor3f(1.0, (random.random() * 0.5) + 0.5, random.random())
        # randomly generated vertices:
        # -5 < x < 5;  -5 < y < 5;  -5 < z < -45
        glVertex3f((random.random() * 10.0) - 5.0,
                   (random.random() * 10.0) - 5.0,
                   (random.random() * 40.0) - 45.0)
    glEnd()
    glEndList()

    glEnable(GL_DEPTH_TEST)
    glEnable(GL_POINT_SMOOTH)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glPointSize(psize)
    pmax = [glGetFloatv(GL_POINT_SIZE_MAX_EXT)]

    glPointParameterfvEXT(GL_DISTANCE_ATTENUATION_EXT, linear)
    glPointParameterfEXT(GL_POINT_FADE_THRESHOLD_SIZE_EXT, 2.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glCallList(1)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(35.0, 1.0, 0.25, 200.0)
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(0.0, 0.0, -10.0)


def keyboard(key, x, y):
    global psize
    if key == b"b":
        glMatrixMode(GL_MODELVIEW)
        glTranslatef(0.0, 0.0, -0.5)
        glutPostRedisplay()
    elif key == b"c":
        glPointParameterfvEXT(GL_DISTANCE_ATTENUATION_EXT, constant)
        glutPostRedisplay()
    elif key == b"f":
        glMatrixMode(GL_MODELVIEW)
        glTranslatef(0.0, 0.0, 0.5)
        glutPostRedisplay()
    elif key == b"l":
        glPointParameterfvEXT(GL_DISTANCE_ATTENUATION_EXT, linear)
        glutPostRedisplay()
    elif key == b"q":
        glPointParameterfvEXT(GL_DISTANCE_ATTENUATION_EXT, quadratic)
        glutPostRedisplay()
    elif key == b"+":
        if psize < (pmax[0] + 1.0):
            psize = psize + 1.0
        glPointSize(psize)
        glutPostRedisplay()
    elif key == b"-":
        if psize >= 2.0:
            psize = psize - 1.0
        glPointSize(psize)
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(0)


KEYS = b"cq+fl"


def press(value):
    keyboard(KEYS[value:value + 1], 0, 0)
    if value + 1 < len(KEYS):
        glutTimerFunc(100, press, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH | GLUT_MULTISAMPLE)
glutInitWindowSize(160, 160)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"pointp")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutTimerFunc(100, press, 0)
glutMainLoop()
