"""The Red Book's material example (material.c, example 5-8), ported.

Twelve spheres: across, no / ambient / ambient+diffuse+specular / emission
materials; down, no specular / low shininess / high shininess / a colored
ambient.  Only the imports differ from a PyOpenGL version.  Run:

    python3 demos/redbook_material.py [out.png]
"""
import sys

import fixedfunc
from fixedfunc.gl import *  # noqa: F401,F403 - the PyOpenGL way

from redbook_light import solid_sphere


def init():
    ambient = [0.0, 0.0, 0.0, 1.0]
    diffuse = [1.0, 1.0, 1.0, 1.0]
    position = [0.0, 3.0, 2.0, 0.0]
    lmodel_ambient = [0.4, 0.4, 0.4, 1.0]
    local_view = [0.0]
    glClearColor(0.0, 0.1, 0.1, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse)
    glLightfv(GL_LIGHT0, GL_POSITION, position)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient)
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, local_view)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)


def sphere_at(x, y, ambient, diffuse, specular, shininess, emission):
    glPushMatrix()
    glTranslatef(x, y, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse)
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular)
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess)
    glMaterialfv(GL_FRONT, GL_EMISSION, emission)
    solid_sphere(1.0, 16, 16)
    glPopMatrix()


def display():
    no_mat = [0.0, 0.0, 0.0, 1.0]
    mat_ambient = [0.7, 0.7, 0.7, 1.0]
    mat_ambient_color = [0.8, 0.8, 0.2, 1.0]
    mat_diffuse = [0.1, 0.5, 0.8, 1.0]
    mat_specular = [1.0, 1.0, 1.0, 1.0]
    no_shininess = [0.0]
    low_shininess = [5.0]
    high_shininess = [100.0]
    mat_emission = [0.3, 0.2, 0.2, 0.0]
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    # Rows: no ambient, gray ambient, yellow ambient.  Columns: diffuse only,
    # low and high shininess, emission.
    for y, ambient in ((3.0, no_mat), (0.0, mat_ambient), (-3.0, mat_ambient_color)):
        sphere_at(-3.75, y, ambient, mat_diffuse, no_mat, no_shininess, no_mat)
        sphere_at(-1.25, y, ambient, mat_diffuse, mat_specular, low_shininess, no_mat)
        sphere_at(1.25, y, ambient, mat_diffuse, mat_specular, high_shininess, no_mat)
        sphere_at(3.75, y, ambient, mat_diffuse, no_mat, no_shininess, mat_emission)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h * 2:
        glOrtho(-6.0, 6.0, -3.0 * (h * 2) / w, 3.0 * (h * 2) / w, -10.0, 10.0)
    else:
        glOrtho(-6.0 * w / (h * 2), 6.0 * w / (h * 2), -3.0, 3.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def main(out="redbook_material.png", size=(600, 450)):
    with fixedfunc.headless(*size) as ctx:
        init()
        reshape(*size)
        display()
        ctx.save(out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(*sys.argv[1:2])
