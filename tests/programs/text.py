"""A text overlay over a lit scene: a bitmap-font HUD (glRasterPos2i +
glutBitmapString / glutBitmapCharacter, lit raster color off) and a stroke
font title (glutStrokeString, scaled), the frame counter from a timer."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

frame = 0


def display():
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, 200.0 / 150.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, -0.3, -5.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glRotatef(20.0 + 15.0 * frame, 0.0, 1.0, 0.0)
    q = gluNewQuadric()
    gluSphere(q, 1.0, 16, 12)
    gluDeleteQuadric(q)
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 200, 0, 150)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glColor3f(1.0, 1.0, 0.0)
    glRasterPos2i(5, 5)
    glutBitmapString(GLUT_BITMAP_HELVETICA_18, b"frame %d" % frame)
    glColor3f(0.5, 1.0, 0.5)
    glRasterPos2i(5, 30)
    for c in "9x15 font":
        glutBitmapCharacter(GLUT_BITMAP_9_BY_15, ord(c))
    glRasterPos2i(110, 30)
    glutBitmapString(GLUT_BITMAP_TIMES_ROMAN_10, b"Times 10")
    glRasterPos2i(110, 45)
    glutBitmapString(GLUT_BITMAP_8_BY_13, b"8x13")
    glColor3f(1.0, 0.6, 0.6)
    glPushMatrix()
    glTranslatef(10.0, 120.0, 0.0)
    glScalef(0.12, 0.12, 1.0)
    glutStrokeString(GLUT_STROKE_ROMAN, b"Stroke!")
    glPopMatrix()
    glPushMatrix()
    glTranslatef(120.0, 100.0, 0.0)
    glScalef(0.08, 0.08, 1.0)
    glutStrokeString(GLUT_STROKE_MONO_ROMAN, b"mono")
    glPopMatrix()
    glutSwapBuffers()


def tick(value):
    global frame
    frame = value
    glutPostRedisplay()
    glutTimerFunc(100, tick, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(200, 150)
glutCreateWindow(b"text")
glutDisplayFunc(display)
glutTimerFunc(100, tick, 1)
glutMainLoop()
