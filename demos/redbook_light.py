"""The Red Book's first lighting example (light.c, example 5-1), ported.

Only the imports differ from a PyOpenGL version of the program, and a
headless context stands in for the GLUT window.  Run:

    python3 demos/redbook_light.py [out.png]
"""
import math
import sys

import fixedfunc
from fixedfunc.gl import *  # noqa: F401,F403 - the PyOpenGL way


def solid_sphere(radius, slices, stacks):
    """What glutSolidSphere draws: quad strips with unit normals."""
    for i in range(stacks):
        t0 = math.pi * i / stacks - math.pi / 2
        t1 = t0 + math.pi / stacks
        glBegin(GL_QUAD_STRIP)
        for j in range(slices + 1):
            p = 2 * math.pi * j / slices
            for t in (t1, t0):
                x, y, z = math.cos(t) * math.cos(p), math.cos(t) * math.sin(p), math.sin(t)
                glNormal3f(x, y, z)
                glVertex3f(radius * x, radius * y, radius * z)
        glEnd()


def init():
    mat_specular = [1.0, 1.0, 1.0, 1.0]
    mat_shininess = [50.0]
    light_position = [1.0, 1.0, 1.0, 0.0]
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
    glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess)
    glLightfv(GL_LIGHT0, GL_POSITION, light_position)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)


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


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    solid_sphere(1.0, 20, 16)
    glFlush()


def main(out="redbook_light.png", size=(500, 500)):
    with fixedfunc.headless(*size) as ctx:
        init()
        reshape(*size)
        display()
        ctx.save(out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(*sys.argv[1:2])
