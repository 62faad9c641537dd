"""A GLUT text overlay as a new user writes one over a lit, depth-tested 3D
scene: a label anchored to the model with glRasterPos3f while lighting is
still on (the raster color is then lit), one anchored outside the view (an
invalid raster position: nothing drawn), and a HUD placed in window
coordinates with glWindowPos2i (depth test still on, lighting off) in
bitmap fonts, glutBitmapString and glutBitmapCharacter; a timer turns the
teapot and counts the frames."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0
frame = 0


def init():
    glClearColor(0.05, 0.05, 0.1, 1.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 2.0, 0.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.8, 0.5, 0.2, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)


def text(font, s):
    for c in s:
        glutBitmapCharacter(font, ord(c))


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -4.0)
    glPushMatrix()
    glRotatef(angle, 0.0, 1.0, 0.0)
    glutSolidTeapot(0.8)
    glPopMatrix()

    # labels in the scene
    glRasterPos3f(-0.4, 0.8, 0.0)
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, b"teapot")
    glRasterPos3f(5.0, 0.0, 0.0)  # out of view: nothing is drawn
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, b"hidden")

    # the HUD
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 1.0, 0.0)
    glWindowPos2i(4, 4)
    glutBitmapString(GLUT_BITMAP_8_BY_13, b"frame %d" % frame)
    glColor3f(0.4, 1.0, 0.6)
    w = glutGet(GLUT_WINDOW_WIDTH)
    h = glutGet(GLUT_WINDOW_HEIGHT)
    label = "angle %.0f" % angle
    width = sum(glutBitmapWidth(GLUT_BITMAP_9_BY_15, ord(c)) for c in label)
    glWindowPos2i(w - 4 - width, h - 16)
    text(GLUT_BITMAP_9_BY_15, label)
    glEnable(GL_LIGHTING)

    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


def tick(value):
    global angle, frame
    angle = (angle + 25.0) % 360.0
    frame = value
    glutPostRedisplay()
    glutTimerFunc(100, tick, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"hud")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutTimerFunc(100, tick, 1)
glutMainLoop()
