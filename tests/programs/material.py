"""Red Book material.c: twelve spheres, each a different material."""
import sys

import OpenGL.GL as gl
import OpenGL.GLU as glu
import OpenGL.GLUT as glut


def init():
    ambient = [0.0, 0.0, 0.0, 1.0]
    diffuse = [1.0, 1.0, 1.0, 1.0]
    position = [0.0, 3.0, 2.0, 0.0]
    lmodel_ambient = [0.4, 0.4, 0.4, 1.0]
    local_view = [0.0]
    gl.glClearColor(0.0, 0.1, 0.1, 0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, ambient)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, diffuse)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, position)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, lmodel_ambient)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, local_view)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)


no_mat = [0.0, 0.0, 0.0, 1.0]
mat_ambient = [0.7, 0.7, 0.7, 1.0]
mat_ambient_color = [0.8, 0.8, 0.2, 1.0]
mat_diffuse = [0.1, 0.5, 0.8, 1.0]
mat_specular = [1.0, 1.0, 1.0, 1.0]
no_shininess = [0.0]
low_shininess = [5.0]
high_shininess = [100.0]
mat_emission = [0.3, 0.2, 0.2, 0.0]


def sphere(x, y, ambient, specular, shininess, emission):
    gl.glPushMatrix()
    gl.glTranslatef(x, y, 0.0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, ambient)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, mat_diffuse)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, specular)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SHININESS, shininess)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, emission)
    glu.gluSphere(quad, 1.0, 16, 16)
    gl.glPopMatrix()


def display():
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    rows = [(no_mat, mat_ambient, mat_ambient_color)]
    for r, (y, amb) in enumerate(((3.0, no_mat), (0.0, mat_ambient), (-3.0, mat_ambient_color))):
        sphere(-3.75, y, amb, no_mat, no_shininess, no_mat)
        sphere(-1.25, y, amb, mat_specular, low_shininess, no_mat)
        sphere(1.25, y, amb, mat_specular, high_shininess, no_mat)
        sphere(3.75, y, amb, no_mat, no_shininess, mat_emission)
    gl.glFlush()


def reshape(w, h):
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if w <= h * 2:
        gl.glOrtho(-6.0, 6.0, -3.0 * (h * 2) / w, 3.0 * (h * 2) / w, -10.0, 10.0)
    else:
        gl.glOrtho(-6.0 * w / (h * 2), 6.0 * w / (h * 2), -3.0, 3.0, -10.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


glut.glutInit(sys.argv)
glut.glutInitDisplayMode(glut.GLUT_SINGLE | glut.GLUT_RGB | glut.GLUT_DEPTH)
glut.glutInitWindowSize(200, 150)
glut.glutCreateWindow(b"material")
quad = glu.gluNewQuadric()
init()
glut.glutReshapeFunc(reshape)
glut.glutDisplayFunc(display)
glut.glutMainLoop()
