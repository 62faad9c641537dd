"""The Red Book's multitex.c (example 9-10): two texture units, in PyOpenGL
+ GLUT.

Unit 0 holds a 32 x 32 ramp (red up the rows, green along them; GL_NEAREST,
GL_REPEAT) under a texture matrix that turns it 45 degrees about its
center, and replaces the fragment color (GL_REPLACE); unit 1 holds a
16 x 16 ramp (full red; green and blue ramps; GL_LINEAR, GL_CLAMP_TO_EDGE)
that modulates it.  One triangle gets each unit's coordinates from
glMultiTexCoord2f.  Esc quits.

One change from the C: the core GL 1.3 names glActiveTexture,
glMultiTexCoord2f and GL_TEXTURE0/GL_TEXTURE1 for multitex.c's ARB ones
(the same entry points and values).  Both ramps are dark (texel values up
to 31 of 255), as in the C.
"""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

texels0 = np.zeros((32, 32, 4), np.uint8)
texels1 = np.zeros((16, 16, 4), np.uint8)


def makeCheckImages():
    for i in range(32):
        for j in range(32):
            texels0[i, j, 0] = i
            texels0[i, j, 1] = j
            texels0[i, j, 2] = (i * j) % 256 // 255  # C's (GLubyte) (i*j)/255
            texels0[i, j, 3] = 255

    for i in range(16):
        for j in range(16):
            texels1[i, j, 0] = 255
            texels1[i, j, 1] = i
            texels1[i, j, 2] = j
            texels1[i, j, 3] = 255


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    glEnable(GL_DEPTH_TEST)

    makeCheckImages()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)

    texNames = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, texNames[0])
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, texels0)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)

    glBindTexture(GL_TEXTURE_2D, texNames[1])
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, texels1)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    # Use the two texture objects to define two texture units
    # for use in multitexturing
    glActiveTexture(GL_TEXTURE0)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, texNames[0])
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glTranslatef(0.5, 0.5, 0.0)
    glRotatef(45.0, 0.0, 0.0, 1.0)
    glTranslatef(-0.5, -0.5, 0.0)
    glMatrixMode(GL_MODELVIEW)
    glActiveTexture(GL_TEXTURE1)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, texNames[1])
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    glMultiTexCoord2f(GL_TEXTURE0, 0.0, 0.0)
    glMultiTexCoord2f(GL_TEXTURE1, 1.0, 0.0)
    glVertex2f(0.0, 0.0)
    glMultiTexCoord2f(GL_TEXTURE0, 0.5, 1.0)
    glMultiTexCoord2f(GL_TEXTURE1, 0.5, 0.0)
    glVertex2f(50.0, 100.0)
    glMultiTexCoord2f(GL_TEXTURE0, 1.0, 0.0)
    glMultiTexCoord2f(GL_TEXTURE1, 1.0, 1.0)
    glVertex2f(100.0, 0.0)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        gluOrtho2D(0.0, 100.0, 0.0, 100.0 * h / w)
    else:
        gluOrtho2D(0.0, 100.0 * w / h, 0.0, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(250, 250)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"multitex")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
