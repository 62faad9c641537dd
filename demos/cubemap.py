"""The Red Book's cubemap.c (example 9-9): a cube map texture, in PyOpenGL +
GLUT.

Six 4 x 4 checkerboards, each in its own colors (white, yellow, magenta,
cyan, red-white and blue-white on +x, +y, +z, -x, -y, -z), make one cube map
(GL_NEAREST); glTexGen's GL_NORMAL_MAP on s, t and r looks it up along each
vertex's eye-space normal, and GL_MODULATE lights the result on a sphere.

    f   move the sphere forward (toward the viewer)    b   backward
    r   GL_REFLECTION_MAP on s, t, r (the eye's reflected ray)
    n   GL_NORMAL_MAP again (the start)
    Esc quit

Changes from the C: the core GL 1.3 names (GL_TEXTURE_CUBE_MAP,
GL_NORMAL_MAP...) for the ARB/EXT ones, the same values; the ``r`` and
``n`` keys are new (cubemap.c has only GL_NORMAL_MAP); GL_AUTO_NORMAL, which
only affects evaluators (freeglut 3's sphere is none), is left out.
"""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

imageSize = 4
image1 = np.zeros((imageSize, imageSize, 4), np.uint8)
image2 = np.zeros((imageSize, imageSize, 4), np.uint8)
image3 = np.zeros((imageSize, imageSize, 4), np.uint8)
image4 = np.zeros((imageSize, imageSize, 4), np.uint8)
image5 = np.zeros((imageSize, imageSize, 4), np.uint8)
image6 = np.zeros((imageSize, imageSize, 4), np.uint8)

ztrans = 0.0


def makeImages():
    for i in range(imageSize):
        for j in range(imageSize):
            c = (((i & 0x1) == 0) ^ ((j & 0x1) == 0)) * 255
            image1[i, j] = (c, c, c, 255)
            image2[i, j] = (c, c, 0, 255)
            image3[i, j] = (c, 0, c, 255)
            image4[i, j] = (0, c, c, 255)
            image5[i, j] = (255, c, c, 255)
            image6[i, j] = (c, c, 255, 255)


def init():
    diffuse = [1.0, 1.0, 1.0, 1.0]

    glClearColor(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)

    makeImages()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, imageSize,
                 imageSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, image1)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 0, GL_RGBA, imageSize,
                 imageSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, image4)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, imageSize,
                 imageSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, image2)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGBA, imageSize,
                 imageSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, image5)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0, GL_RGBA, imageSize,
                 imageSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, image3)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGBA, imageSize,
                 imageSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, image6)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP)
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glEnable(GL_TEXTURE_GEN_R)

    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)

    glEnable(GL_TEXTURE_CUBE_MAP)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)

    glPushMatrix()
    glTranslatef(0.0, 0.0, ztrans)
    glutSolidSphere(5.0, 20, 10)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 300.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -20.0)


def texgen(mode):
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode)
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, mode)


def keyboard(key, x, y):
    global ztrans
    if key == b"f":
        ztrans = ztrans - 0.2
        glutPostRedisplay()
    elif key == b"b":
        ztrans = ztrans + 0.2
        glutPostRedisplay()
    elif key == b"r":
        texgen(GL_REFLECTION_MAP)
        glutPostRedisplay()
    elif key == b"n":
        texgen(GL_NORMAL_MAP)
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(400, 400)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"cubemap")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
