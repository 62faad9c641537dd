"""Sphere-mapped chrome, Red Book style: an environment image on S and T
from GL_SPHERE_MAP texgen, modulated by lighting, on a glutSolidTeapot and
a gluSphere; a timer turns them."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy

angle = 0.0
quadric = None


def make_environment():
    """A 64x64 'studio' environment: a gradient sky, a bright window and a
    dark floor, as an RGB image."""
    y, x = numpy.mgrid[0:64, 0:64] / 63.0
    image = numpy.zeros((64, 64, 3), numpy.uint8)
    image[..., 0] = 40 + 180 * y
    image[..., 1] = 60 + 150 * y * (1 - x) + 40 * x
    image[..., 2] = 200 - 120 * y
    image[40:52, 10:30] = (255, 255, 230)
    image[:12] = (30, 20, 10)
    return image


def init():
    global quadric
    glClearColor(0.1, 0.1, 0.1, 1.0)
    glEnable(GL_DEPTH_TEST)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 make_environment())
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0)
    glEnable(GL_NORMALIZE)
    quadric = gluNewQuadric()
    gluQuadricNormals(quadric, GLU_SMOOTH)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(h), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 0.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glPushMatrix()
    glTranslatef(-0.9, 0.0, 0.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    glutSolidTeapot(0.8)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.2, 0.0, 0.0)
    glRotatef(angle * 0.5, 1.0, 0.0, 0.0)
    gluSphere(quadric, 0.7, 24, 16)
    glPopMatrix()
    glutSwapBuffers()


def tick(value):
    global angle
    angle += 25.0
    glutPostRedisplay()
    glutTimerFunc(50, tick, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"sphere map")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutTimerFunc(50, tick, 1)
glutMainLoop()
