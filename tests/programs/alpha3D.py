"""Red Book alpha3D.c (chapter 6): an opaque lit sphere and a translucent
cube (GL_SRC_ALPHA/GL_ONE, depth mask off) in display lists; 'a' animates
them through each other, 'r' resets.  A timer presses 'a' (as the other
programs stand timers in for the user).  The window is 160x160 (500x500 in
the book)."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

MAXZ = 8.0
MINZ = -8.0
ZINC = 0.4

solidZ = MAXZ
transparentZ = MINZ
sphereList = cubeList = 0


def init():
    global sphereList, cubeList
    mat_specular = [1.0, 1.0, 1.0, 0.15]
    mat_shininess = [100.0]
    position = [0.5, 0.5, 1.0, 0.0]

    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
    glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess)
    glLightfv(GL_LIGHT0, GL_POSITION, position)

    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)

    sphereList = glGenLists(1)
    glNewList(sphereList, GL_COMPILE)
    glutSolidSphere(0.4, 16, 16)
    glEndList()

    cubeList = glGenLists(1)
    glNewList(cubeList, GL_COMPILE)
    glutSolidCube(0.6)
    glEndList()


def display():
    mat_solid = [0.75, 0.75, 0.0, 1.0]
    mat_zero = [0.0, 0.0, 0.0, 1.0]
    mat_transparent = [0.0, 0.8, 0.8, 0.6]
    mat_emission = [0.0, 0.3, 0.3, 0.6]

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)

    glPushMatrix()
    glTranslatef(-0.15, -0.15, solidZ)
    glMaterialfv(GL_FRONT, GL_EMISSION, mat_zero)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_solid)
    glCallList(sphereList)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(0.15, 0.15, transparentZ)
    glRotatef(15.0, 1.0, 1.0, 0.0)
    glRotatef(30.0, 0.0, 1.0, 0.0)
    glMaterialfv(GL_FRONT, GL_EMISSION, mat_emission)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_transparent)
    glEnable(GL_BLEND)
    glDepthMask(GL_FALSE)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE)
    glCallList(cubeList)
    glDepthMask(GL_TRUE)
    glDisable(GL_BLEND)
    glPopMatrix()

    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10.0, 10.0)
    else:
        glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def animate():
    global solidZ, transparentZ
    if solidZ <= MINZ or transparentZ >= MAXZ:
        glutIdleFunc(None)
    else:
        solidZ -= ZINC
        transparentZ += ZINC
        glutPostRedisplay()


def keyboard(key, x, y):
    global solidZ, transparentZ
    if key in (b"a", b"A"):
        solidZ = MAXZ
        transparentZ = MINZ
        glutIdleFunc(animate)
    elif key in (b"r", b"R"):
        solidZ = MAXZ
        transparentZ = MINZ
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(0)


def press(value):
    keyboard(b"a", 0, 0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 160)
glutCreateWindow(b"alpha3D")
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutTimerFunc(100, press, 0)
glutMainLoop()
