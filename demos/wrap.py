"""The Red Book's wrap.c (example 9-7): the wrap modes, in PyOpenGL + GLUT.

checker.c's scene with texture coordinates from 0 to 3, so the
checkerboard either repeats three times each way (GL_REPEAT) or is clamped
(GL_CLAMP: past the edge the edge texels stretch, with GL_NEAREST).

    s   clamp s (GL_CLAMP)          S   repeat s (GL_REPEAT)
    t   clamp t                     T   repeat t
    Esc quit

One change from the C: the program presses ``s`` once itself, from a timer
due at once (before the first frame), so that a headless run's one frame
(``fixedfunc run --headless``, the README's picture, the tests) shows both
modes, s clamped and t repeated; wrap.c starts with both repeated (``S``).
"""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

checkImageWidth = 64
checkImageHeight = 64
checkImage = np.zeros((checkImageHeight, checkImageWidth, 4), np.uint8)
texName = 0


def makeCheckImage():
    for i in range(checkImageHeight):
        for j in range(checkImageWidth):
            c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) * 255
            checkImage[i, j] = (c, c, c, 255)


def init():
    global texName
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    glEnable(GL_DEPTH_TEST)

    makeCheckImage()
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
    glTexCoord2f(0.0, 3.0); glVertex3f(-2.0, 1.0, 0.0)
    glTexCoord2f(3.0, 3.0); glVertex3f(0.0, 1.0, 0.0)
    glTexCoord2f(3.0, 0.0); glVertex3f(0.0, -1.0, 0.0)

    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 0.0)
    glTexCoord2f(0.0, 3.0); glVertex3f(1.0, 1.0, 0.0)
    glTexCoord2f(3.0, 3.0); glVertex3f(2.41421, 1.0, -1.41421)
    glTexCoord2f(3.0, 0.0); glVertex3f(2.41421, -1.0, -1.41421)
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
    if key == b"s":
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP)
        glutPostRedisplay()
    elif key == b"S":
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
        glutPostRedisplay()
    elif key == b"t":
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP)
        glutPostRedisplay()
    elif key == b"T":
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(0)


def press(key):
    keyboard(bytes([key]), 0, 0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(250, 250)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"wrap")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutTimerFunc(0, press, ord("s"))
glutMainLoop()
