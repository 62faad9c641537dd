"""A spotlight over a tessellated floor and a sphere, in PyOpenGL + GLUT.

Per-vertex lighting only sees the cone where there are vertices, so the
floor is a 48 x 48 grid of quads.

    + -          cutoff (GL_SPOT_CUTOFF) up / down by 5 degrees
    e E          exponent (GL_SPOT_EXPONENT) down / up
    arrow keys   aim the spot
    a            animate the aim (a timer)
    Esc          quit
"""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

cutoff, exponent = 30.0, 8.0
aim = [0.4, 0.2]  # where on the floor (x, z) the spot points
animating = False
angle = 0.0
floor_list = 0
N = 48


def init():
    global floor_list
    glClearColor(0.05, 0.05, 0.08, 1.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.08, 0.08, 0.08, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 0.95, 0.8, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    floor_list = glGenLists(1)
    glNewList(floor_list, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [0.6, 0.6, 0.65, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.2, 0.2, 0.2, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0)
    glNormal3f(0.0, 1.0, 0.0)
    for i in range(N):
        z0, z1 = -3.0 + 6.0 * i / N, -3.0 + 6.0 * (i + 1) / N
        glBegin(GL_QUAD_STRIP)
        for j in range(N + 1):
            x = -3.0 + 6.0 * j / N
            glVertex3f(x, -1.0, z1)
            glVertex3f(x, -1.0, z0)
        glEnd()
    glEndList()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 3.0, 6.0, 0.0, -0.5, 0.0, 0.0, 1.0, 0.0)
    position = [0.0, 2.5, 0.0, 1.0]
    glLightfv(GL_LIGHT0, GL_POSITION, position)
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, [aim[0], -1.0 - position[1], aim[1]])
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff)
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent)
    glCallList(floor_list)
    glPushMatrix()
    glTranslatef(-0.6, -0.4, -0.4)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [0.8, 0.2, 0.1, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0)
    glutSolidSphere(0.6, 32, 16)
    glPopMatrix()
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 1.0, 0.7)
    glWindowPos2i(6, 6)
    for ch in f"cutoff {cutoff:g}  exponent {exponent:g}":
        glutBitmapCharacter(GLUT_BITMAP_HELVETICA_12, ord(ch))
    glEnable(GL_LIGHTING)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / max(h, 1), 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    global cutoff, exponent, animating
    if key == b"\x1b":
        sys.exit(0)
    elif key in (b"+", b"="):
        cutoff = min(cutoff + 5.0, 90.0)
    elif key == b"-":
        cutoff = max(cutoff - 5.0, 5.0)
    elif key == b"e":
        exponent = max(exponent - 4.0, 0.0)
    elif key == b"E":
        exponent = min(exponent + 4.0, 128.0)
    elif key == b"a":
        animating = not animating
        if animating:
            glutTimerFunc(33, step, 0)
    glutPostRedisplay()


def special(key, x, y):
    dx, dz = {GLUT_KEY_LEFT: (-0.2, 0.0), GLUT_KEY_RIGHT: (0.2, 0.0),
              GLUT_KEY_UP: (0.0, -0.2), GLUT_KEY_DOWN: (0.0, 0.2)}.get(key, (0.0, 0.0))
    aim[0] += dx
    aim[1] += dz
    glutPostRedisplay()


def step(value):
    global angle
    if not animating:
        return
    angle += 0.05
    aim[0], aim[1] = 1.2 * math.cos(angle), 1.2 * math.sin(angle)
    glutPostRedisplay()
    glutTimerFunc(33, step, 0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(480, 360)
glutCreateWindow(b"spot")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutSpecialFunc(special)
glutMainLoop()
