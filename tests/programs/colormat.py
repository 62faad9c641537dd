"""Red Book colormat.c: glColorMaterial; mouse buttons change the diffuse
color (here a timer steps the red component, as clicks would)."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *
from OpenGL import GL, GLU, GLUT  # after the star imports: those bring a GLUT of their own

diffuseMaterial = [0.5, 0.5, 0.5, 1.0]


def init():
    mat_specular = [1.0, 1.0, 1.0, 1.0]
    light_position = [1.0, 1.0, 1.0, 0.0]
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_DEPTH_TEST)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuseMaterial)
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0)
    glLightfv(GL_LIGHT0, GL_POSITION, light_position)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    GLU.gluSphere(quad, 1.0, 20, 16)
    GLUT.glutSwapBuffers()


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


def mouse(button, state, x, y):
    if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN:
        diffuseMaterial[0] += 0.1
        if diffuseMaterial[0] > 1.0:
            diffuseMaterial[0] = 0.0
        glColor4fv(diffuseMaterial)
        glutPostRedisplay()


def click(value):
    mouse(GLUT_LEFT_BUTTON, GLUT_DOWN, 0, 0)
    glutTimerFunc(100, click, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(128, 128)
glutCreateWindow(b"colormat")
quad = GLU.gluNewQuadric()
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMouseFunc(mouse)
glutTimerFunc(100, click, 0)
glutMainLoop()
