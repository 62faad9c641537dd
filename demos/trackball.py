"""A quaternion arcball, in PyOpenGL + GLUT: drag with the left button to
turn the teapot; let go while moving and it keeps spinning.

fixedfunc.quaternion's Arcball maps the pointer onto a sphere over the
window and turns each drag into a unit quaternion (the lecture's
q = (v sin(phi), cos(phi))); the orientation is a product of those, kept
unit by renormalizing, and reaches GL as glMultMatrixf(its matrix).

    r     reset          Esc   quit
"""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

from fixedfunc.quaternion import Arcball, Quaternion

START = Quaternion.from_axis_angle((1.0, 0.0, 0.0), 30.0) * \
    Quaternion.from_axis_angle((0.0, 1.0, 0.0), -40.0)
ball = Arcball(400, 400, orientation=START)
dragging = False
last = None   # the orientation at the previous motion event
spin = None   # the rotation per frame while spinning


def init():
    glClearColor(0.1, 0.1, 0.1, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 2.0, 0.0])
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.24725, 0.1995, 0.0745, 1.0])  # gold, teapots.c's
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.75164, 0.60648, 0.22648, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.628281, 0.555802, 0.366065, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 0.4 * 128.0)


def axes():
    glDisable(GL_LIGHTING)
    glBegin(GL_LINES)
    for axis in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)):
        glColor3f(*axis)
        glVertex3f(0.0, 0.0, 0.0)
        glVertex3f(*(1.6 * c for c in axis))
    glEnd()
    glEnable(GL_LIGHTING)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)
    glMultMatrixf(ball.matrix())
    axes()
    glFrontFace(GL_CW)  # freeglut's teapot winds its front faces clockwise
    glutSolidTeapot(1.0)
    glFrontFace(GL_CCW)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    ball.resize(max(w, 1), max(h, 1))
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / max(h, 1), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def mouse(button, state, x, y):
    global dragging, last, spin
    if button != GLUT_LEFT_BUTTON:
        return
    if state == GLUT_DOWN:
        spin = None
        glutIdleFunc(None)
        ball.press(x, y)
        dragging, last = True, ball.orientation
    else:
        dragging = False
        before = last
        after = ball.release(x, y)
        step = after * before.conjugate()  # the last motion's rotation
        if step.angle_to(Quaternion()) > 0.05:
            spin = step
            glutIdleFunc(idle)


def motion(x, y):
    global last
    if dragging:
        last = ball.orientation
        ball.drag(x, y)
        glutPostRedisplay()


def idle():
    ball.reset((spin * ball.orientation).normalized())
    glutPostRedisplay()


def keyboard(key, x, y):
    global spin
    if key == b"\x1b":
        sys.exit(0)
    if key == b"r":
        spin = None
        glutIdleFunc(None)
        ball.reset(START)
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(400, 400)
glutCreateWindow(b"trackball")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMouseFunc(mouse)
glutMotionFunc(motion)
glutKeyboardFunc(keyboard)
glutMainLoop()
