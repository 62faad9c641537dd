"""The Red Book's mipmap.c (example 9-5): mipmaps, in PyOpenGL + GLUT.

Each of the six levels (32 x 32 down to 1 x 1) is one solid, contrasting
color (yellow, magenta, red, green, blue, white), so the long quad receding
from the viewer shows which level GL_NEAREST_MIPMAP_NEAREST picks where:
the nearer end samples level 0, farther on smaller levels.  Esc quits.

As in the C, init's glTranslatef is undone by reshape's glLoadIdentity.
"""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

mipmapImage32 = np.zeros((32, 32, 4), np.uint8)
mipmapImage16 = np.zeros((16, 16, 4), np.uint8)
mipmapImage8 = np.zeros((8, 8, 4), np.uint8)
mipmapImage4 = np.zeros((4, 4, 4), np.uint8)
mipmapImage2 = np.zeros((2, 2, 4), np.uint8)
mipmapImage1 = np.zeros((1, 1, 4), np.uint8)
texName = 0


def makeImages():
    for i in range(32):
        for j in range(32):
            mipmapImage32[i, j] = (255, 255, 0, 255)
    for i in range(16):
        for j in range(16):
            mipmapImage16[i, j] = (255, 0, 255, 255)
    for i in range(8):
        for j in range(8):
            mipmapImage8[i, j] = (255, 0, 0, 255)
    for i in range(4):
        for j in range(4):
            mipmapImage4[i, j] = (0, 255, 0, 255)
    for i in range(2):
        for j in range(2):
            mipmapImage2[i, j] = (0, 0, 255, 255)
    mipmapImage1[0, 0] = (255, 255, 255, 255)


def init():
    global texName
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)

    glTranslatef(0.0, 0.0, -3.6)
    makeImages()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)

    texName = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texName)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, mipmapImage32)
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 16, 16, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, mipmapImage16)
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA, 8, 8, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, mipmapImage8)
    glTexImage2D(GL_TEXTURE_2D, 3, GL_RGBA, 4, 4, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, mipmapImage4)
    glTexImage2D(GL_TEXTURE_2D, 4, GL_RGBA, 2, 2, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, mipmapImage2)
    glTexImage2D(GL_TEXTURE_2D, 5, GL_RGBA, 1, 1, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, mipmapImage1)

    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glEnable(GL_TEXTURE_2D)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBindTexture(GL_TEXTURE_2D, texName)
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0)
    glTexCoord2f(0.0, 8.0); glVertex3f(-2.0, 1.0, 0.0)
    glTexCoord2f(8.0, 8.0); glVertex3f(2000.0, 1.0, -6000.0)
    glTexCoord2f(8.0, 0.0); glVertex3f(2000.0, -1.0, -6000.0)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 30000.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(500, 500)
glutInitWindowPosition(50, 50)
glutCreateWindow(b"mipmap")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
