"""Red Book movelight.c: a light moved by a modeling transformation; the
mouse spun it, here a timer does, 30 degrees every 250 ms."""
import sys

import OpenGL
OpenGL.ERROR_CHECKING = True
import OpenGL.GL
import OpenGL.GLU
import OpenGL.GLUT
from OpenGL.GL import *

spin = 0


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)


def display():
    position = [0.0, 0.0, 1.5, 1.0]
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    OpenGL.GLU.gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glPushMatrix()
    glRotated(spin, 1.0, 0.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, position)
    glTranslated(0.0, 0.0, 1.5)
    glDisable(GL_LIGHTING)
    glColor3f(0.0, 1.0, 1.0)
    glBegin(GL_LINE_LOOP)
    for x, y in ((-0.1, -0.1), (0.1, -0.1), (0.1, 0.1), (-0.1, 0.1)):
        glVertex3f(x, y, 0.0)
    glEnd()
    glEnable(GL_LIGHTING)
    glPopMatrix()
    q = OpenGL.GLU.gluNewQuadric()
    OpenGL.GLU.gluCylinder(q, 0.6, 0.3, 1.0, 15, 8)
    OpenGL.GLU.gluDeleteQuadric(q)
    glPopMatrix()
    glFlush()
    OpenGL.GLUT.glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    OpenGL.GLU.gluPerspective(40.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def step(value):
    global spin
    spin = (spin + 30) % 360
    OpenGL.GLUT.glutPostRedisplay()
    OpenGL.GLUT.glutTimerFunc(250, step, value)


OpenGL.GLUT.glutInit(sys.argv)
OpenGL.GLUT.glutInitDisplayMode(OpenGL.GLUT.GLUT_DOUBLE | OpenGL.GLUT.GLUT_RGB |
                                OpenGL.GLUT.GLUT_DEPTH)
OpenGL.GLUT.glutInitWindowSize(128, 128)
OpenGL.GLUT.glutCreateWindow(b"movelight")
init()
OpenGL.GLUT.glutDisplayFunc(display)
OpenGL.GLUT.glutReshapeFunc(reshape)
OpenGL.GLUT.glutTimerFunc(250, step, 0)
OpenGL.GLUT.glutMainLoop()
