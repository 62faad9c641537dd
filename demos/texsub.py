"""The Red Book's texsub.c (example 9-3): glTexSubImage2D replaces part of a
texture, in PyOpenGL + GLUT.

checker.c's scene (a 64 x 64 checkerboard on two quads, GL_REPEAT,
GL_NEAREST, GL_DECAL); ``s`` writes a 16 x 16 red-and-black checkerboard
into the texture at texel (12, 44) with glTexSubImage2D, ``r`` restores the
original with glTexImage2D.

    s   the subimage          r   the original texture          Esc   quit

One change from the C: the program presses ``s`` once itself, from a timer
due at once (before the first frame), so that a headless run's one frame
(``fixedfunc run --headless``, the README's picture, the tests) shows the
subimage; texsub.c starts with the plain checkerboard, which ``r`` gives.
"""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

checkImageWidth = 64
checkImageHeight = 64
subImageWidth = 16
subImageHeight = 16
checkImage = np.zeros((checkImageHeight, checkImageWidth, 4), np.uint8)
subImage = np.zeros((subImageHeight, subImageWidth, 4), np.uint8)
texName = 0


def makeCheckImages():
    for i in range(checkImageHeight):
        for j in range(checkImageWidth):
            c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) * 255
            checkImage[i, j] = (c, c, c, 255)
    for i in range(subImageHeight):
        for j in range(subImageWidth):
            c = (((i & 0x4) == 0) ^ ((j & 0x4) == 0)) * 255
            subImage[i, j] = (c, 0, 0, 255)


def init():
    global texName
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    glEnable(GL_DEPTH_TEST)

    makeCheckImages()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)

    texName = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texName)

    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, checkImageWidth, checkImageHeight,
                 0, GL_RGBA, GL_UNSIGNED_BYTE, checkImage)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glBindTexture(GL_TEXTURE_2D, texName)
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-2.0, 1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(0.0, 1.0, 0.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(0.0, -1.0, 0.0)

    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(2.41421, 1.0, -1.41421)
    glTexCoord2f(1.0, 0.0); glVertex3f(2.41421, -1.0, -1.41421)
    glEnd()
    glFlush()
    glDisable(GL_TEXTURE_2D)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.6)


def keyboard(key, x, y):
    if key in (b"s", b"S"):
        glBindTexture(GL_TEXTURE_2D, texName)
        glTexSubImage2D(GL_TEXTURE_2D, 0, 12, 44, subImageWidth, subImageHeight,
                        GL_RGBA, GL_UNSIGNED_BYTE, subImage)
        glutPostRedisplay()
    elif key in (b"r", b"R"):
        glBindTexture(GL_TEXTURE_2D, texName)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, checkImageWidth, checkImageHeight,
                     0, GL_RGBA, GL_UNSIGNED_BYTE, checkImage)
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(0)


def press(key):
    keyboard(bytes([key]), 0, 0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(250, 250)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"texsub")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutTimerFunc(0, press, ord("s"))
glutMainLoop()
