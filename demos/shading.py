"""Flat, Gouraud and Phong shading side by side on a coarse sphere, in
PyOpenGL + GLUT.

Phong is glShadeModel(GL_PHONG_WIN) (the WIN_phong_shading extension):
the lighting equation per pixel.  fixedfunc has it; Mesa and most GL
drivers do not, and say so with GL_INVALID_ENUM, which PyOpenGL raises as
GLError: then the third panel shows Gouraud and says why.
"""
import sys

from OpenGL.GL import *
from OpenGL.GL.WIN.phong_shading import GL_PHONG_WIN
from OpenGL.GLU import *
from OpenGL.GLUT import *

phong_missing = None  # why GL_PHONG_WIN failed, once it has


def init():
    glClearColor(0.1, 0.1, 0.12, 1.0)
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.2, 1.5, 0.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.1, 0.02, 0.02, 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.8, 0.15, 0.1, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0)


def shade(panel):
    """Set panel's shade model; returns its label."""
    global phong_missing
    if panel == 0:
        glShadeModel(GL_FLAT)
        return "flat"
    if panel == 1:
        glShadeModel(GL_SMOOTH)
        return "Gouraud"
    if phong_missing is None:
        try:
            glShadeModel(GL_PHONG_WIN)
            return "Phong"
        except GLError as exc:
            phong_missing = f"no GL_PHONG_WIN here (error 0x{int(exc.err):04X})"
    glShadeModel(GL_SMOOTH)
    return "Phong: " + phong_missing + ", Gouraud"


def display():
    w, h = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    third = w // 3
    for panel in range(3):
        glViewport(panel * third, 0, third, h)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluPerspective(30.0, third / max(h, 1), 1.0, 10.0)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glTranslatef(0.0, 0.1, -4.5)
        glEnable(GL_LIGHTING)
        label = shade(panel)
        glutSolidSphere(1.0, 12, 8)
        glDisable(GL_LIGHTING)
        glColor3f(1.0, 1.0, 0.8)
        glWindowPos2i(panel * third + 6, 6)
        for ch in label:
            glutBitmapCharacter(GLUT_BITMAP_HELVETICA_10, ord(ch))
    glViewport(0, 0, w, h)
    glutSwapBuffers()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(600, 220)
glutCreateWindow(b"shading: flat, Gouraud, Phong")
init()
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
