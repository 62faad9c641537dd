"""Red Book accpersp.c (chapter 10): full-scene antialiasing by jittering
the perspective frustum (accFrustum/accPerspective) eight times (jitter.h's
j8) and averaging the passes with glAccum.  The window is 120x120 (250x250
in the book)."""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

# jitter.h: j8, sub-pixel offsets in pixels
j8 = ((-0.334818, 0.435331), (0.286438, -0.393495), (0.459462, 0.141540),
      (-0.414498, -0.192829), (-0.183790, 0.082102), (-0.079263, -0.317383),
      (0.102254, 0.299133), (0.164216, -0.054399))

PI_ = 3.14159265358979323846


def accFrustum(left, right, bottom, top, zNear, zFar, pixdx, pixdy, eyedx, eyedy, focus):
    """The first 6 arguments are identical to the glFrustum() call.

    pixdx and pixdy are anti-alias jitter in pixels.  Set both equal to 0.0
    for no anti-alias jitter.  eyedx and eyedy are depth-of field jitter in
    pixels.  Set both equal to 0.0 for no depth of field effects.

    focus is distance from eye to plane in focus.  focus must be greater
    than, but not equal to 0.0.

    Note that accFrustum() calls glTranslatef().  You will probably want to
    insure that your ModelView matrix has been initialized to identity
    before calling accFrustum()."""
    viewport = glGetIntegerv(GL_VIEWPORT)

    xwsize = right - left
    ywsize = top - bottom

    dx = -(pixdx * xwsize / viewport[2] + eyedx * zNear / focus)
    dy = -(pixdy * ywsize / viewport[3] + eyedy * zNear / focus)

    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(left + dx, right + dx, bottom + dy, top + dy, zNear, zFar)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(-eyedx, -eyedy, 0.0)


def accPerspective(fovy, aspect, zNear, zFar, pixdx, pixdy, eyedx, eyedy, focus):
    """The first 4 arguments are identical to the gluPerspective() call.
    pixdx and pixdy are anti-alias jitter in pixels, eyedx and eyedy
    depth-of field jitter in pixels; focus is distance from eye to plane in
    focus.  Note that accPerspective() calls accFrustum()."""
    fov2 = ((fovy * PI_) / 180.0) / 2.0

    top = zNear / (math.cos(fov2) / math.sin(fov2))
    bottom = -top

    right = top * aspect
    left = -right

    accFrustum(left, right, bottom, top, zNear, zFar, pixdx, pixdy, eyedx, eyedy, focus)


def init():
    """Initialize lighting and other values."""
    mat_ambient = [1.0, 1.0, 1.0, 1.0]
    mat_specular = [1.0, 1.0, 1.0, 1.0]
    light_position = [0.0, 0.0, 10.0, 1.0]
    lm_ambient = [0.2, 0.2, 0.2, 1.0]

    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient)
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0)
    glLightfv(GL_LIGHT0, GL_POSITION, light_position)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lm_ambient)

    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)

    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearAccum(0.0, 0.0, 0.0, 0.0)


def displayObjects():
    torus_diffuse = [0.7, 0.7, 0.0, 1.0]
    cube_diffuse = [0.0, 0.7, 0.7, 1.0]
    sphere_diffuse = [0.7, 0.0, 0.7, 1.0]
    octa_diffuse = [0.7, 0.4, 0.4, 1.0]

    glPushMatrix()
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)

    glPushMatrix()
    glTranslatef(-0.80, 0.35, 0.0)
    glRotatef(100.0, 1.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, torus_diffuse)
    glutSolidTorus(0.275, 0.85, 16, 16)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(-0.75, -0.50, 0.0)
    glRotatef(45.0, 0.0, 0.0, 1.0)
    glRotatef(45.0, 1.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, cube_diffuse)
    glutSolidCube(1.5)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(0.75, 0.60, 0.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, sphere_diffuse)
    glutSolidSphere(1.0, 16, 16)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(0.70, -0.90, 0.25)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, octa_diffuse)
    glutSolidOctahedron()
    glPopMatrix()

    glPopMatrix()


ACSIZE = 8


def display():
    viewport = glGetIntegerv(GL_VIEWPORT)

    glClear(GL_ACCUM_BUFFER_BIT)
    for jitter in range(ACSIZE):
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        accPerspective(50.0, viewport[2] / viewport[3], 1.0, 15.0,
                       j8[jitter][0], j8[jitter][1], 0.0, 0.0, 1.0)
        displayObjects()
        glAccum(GL_ACCUM, 1.0 / ACSIZE)
    glAccum(GL_RETURN, 1.0)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


# Be certain you request an accumulation buffer.
glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH)
glutInitWindowSize(120, 120)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"accpersp")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
