"""Every GLUT object, solid (top rows) and wire (bottom rows), lit."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

OBJECTS = [
    ("Sphere", (0.8, 16, 12)), ("Cube", (1.2,)), ("Cone", (0.7, 1.4, 12, 4)),
    ("Torus", (0.25, 0.6, 10, 16)), ("Cylinder", (0.6, 1.2, 12, 3)), ("Teapot", (0.6,)),
    ("Tetrahedron", ()), ("Octahedron", ()), ("Dodecahedron", ()), ("Icosahedron", ()),
    ("RhombicDodecahedron", ()), ("SierpinskiSponge", (3, (0.0, 0.0, 0.0), 1.0)),
]
SCALE = {"Dodecahedron": 0.5}


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for kind, row0 in (("Solid", 0), ("Wire", 2)):
        for i, (name, args) in enumerate(OBJECTS):
            glPushMatrix()
            glTranslatef(-5.0 + 2.0 * (i % 6), 3.0 - 2.0 * (row0 + i // 6), 0.0)
            glRotatef(30.0, 1.0, 1.0, 0.0)
            s = SCALE.get(name, 0.8)
            glScalef(s, s, s)
            globals()[f"glut{kind}{name}"](*args)
            glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-6.0, 6.0, -4.0, 4.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(240, 160)
glutCreateWindow(b"objects")
glClearColor(0.0, 0.0, 0.0, 0.0)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glEnable(GL_DEPTH_TEST)
glEnable(GL_NORMALIZE)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
