"""The Red Book's texgen.c (example 9-8): generated texture coordinates, in
PyOpenGL + GLUT.

A lit teapot (GL_MODULATE) textured with a 1D stripe image (32 texels: five
red, the rest green; GL_REPEAT, GL_LINEAR), whose s coordinate comes from
glTexGen: the distance from a plane, in object or in eye coordinates.

    e   GL_EYE_LINEAR (the stripes stay put as the teapot would move)
    o   GL_OBJECT_LINEAR (the stripes stick to the teapot; the start)
    s   the slanted plane x + y + z = 0
    x   the plane x = 0 (the start)
    Esc quit

One change from the C: texgen.c also enables GL_AUTO_NORMAL, which only
affects evaluators; freeglut 3's teapot is not drawn with evaluators, so
the call did nothing there and is left out here (as in teapots.py).
"""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

stripeImageWidth = 32
stripeImage = np.zeros(4 * stripeImageWidth, np.uint8)
texName = 0

# planes for texture coordinate generation
xequalzero = [1.0, 0.0, 0.0, 0.0]
slanted = [1.0, 1.0, 1.0, 0.0]
currentCoeff = None
currentPlane = None
currentGenMode = None


def makeStripeImage():
    for j in range(stripeImageWidth):
        stripeImage[4 * j] = 255 if j <= 4 else 0
        stripeImage[4 * j + 1] = 255 if j > 4 else 0
        stripeImage[4 * j + 2] = 0
        stripeImage[4 * j + 3] = 255


def init():
    global texName, currentCoeff, currentPlane, currentGenMode
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)

    makeStripeImage()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)

    texName = glGenTextures(1)
    glBindTexture(GL_TEXTURE_1D, texName)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, stripeImageWidth, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, stripeImage)

    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    currentCoeff = xequalzero
    currentGenMode = GL_OBJECT_LINEAR
    currentPlane = GL_OBJECT_PLANE
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, currentGenMode)
    glTexGenfv(GL_S, currentPlane, currentCoeff)

    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_1D)
    glEnable(GL_CULL_FACE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glFrontFace(GL_CW)
    glCullFace(GL_BACK)
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)

    glPushMatrix()
    glRotatef(45.0, 0.0, 0.0, 1.0)
    glBindTexture(GL_TEXTURE_1D, texName)
    glutSolidTeapot(2.0)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-3.5, 3.5, -3.5 * h / w, 3.5 * h / w, -3.5, 3.5)
    else:
        glOrtho(-3.5 * w / h, 3.5 * w / h, -3.5, 3.5, -3.5, 3.5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global currentCoeff, currentPlane, currentGenMode
    if key in (b"e", b"E"):
        currentGenMode = GL_EYE_LINEAR
        currentPlane = GL_EYE_PLANE
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, currentGenMode)
        glTexGenfv(GL_S, currentPlane, currentCoeff)
        glutPostRedisplay()
    elif key in (b"o", b"O"):
        currentGenMode = GL_OBJECT_LINEAR
        currentPlane = GL_OBJECT_PLANE
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, currentGenMode)
        glTexGenfv(GL_S, currentPlane, currentCoeff)
        glutPostRedisplay()
    elif key in (b"s", b"S"):
        currentCoeff = slanted
        glTexGenfv(GL_S, currentPlane, currentCoeff)
        glutPostRedisplay()
    elif key in (b"x", b"X"):
        currentCoeff = xequalzero
        glTexGenfv(GL_S, currentPlane, currentCoeff)
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(256, 256)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"texgen")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
