"""Red Book dof.c (chapter 10): depth of field with the accumulation
buffer.  Five teapots (ruby, gold, silver, emerald, cyan) in a display list
are drawn eight times, the eye jittered (0.33 times jitter.h's j8) about a
focal plane at z = 5, so the gold teapot stays in focus; glAccum averages the
passes.  The window is 160x160 (400x400 in the book)."""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

# jitter.h: j8, sub-pixel offsets in pixels
j8 = ((-0.334818, 0.435331), (0.286438, -0.393495), (0.459462, 0.141540),
      (-0.414498, -0.192829), (-0.183790, 0.082102), (-0.079263, -0.317383),
      (0.102254, 0.299133), (0.164216, -0.054399))

PI_ = 3.14159265358979323846

teapotList = 0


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
    global teapotList
    ambient = [0.0, 0.0, 0.0, 1.0]
    diffuse = [1.0, 1.0, 1.0, 1.0]
    position = [0.0, 3.0, 3.0, 0.0]

    lmodel_ambient = [0.2, 0.2, 0.2, 1.0]
    local_view = [0.0]

    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse)
    glLightfv(GL_LIGHT0, GL_POSITION, position)

    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient)
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, local_view)

    glFrontFace(GL_CW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glEnable(GL_DEPTH_TEST)

    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearAccum(0.0, 0.0, 0.0, 0.0)
    # make teapot display list
    teapotList = glGenLists(1)
    glNewList(teapotList, GL_COMPILE)
    glutSolidTeapot(0.5)
    glEndList()


def renderTeapot(x, y, z, ambr, ambg, ambb, difr, difg, difb, specr, specg, specb, shine):
    mat = [0.0, 0.0, 0.0, 0.0]

    glPushMatrix()
    glTranslatef(x, y, z)
    mat[0] = ambr; mat[1] = ambg; mat[2] = ambb; mat[3] = 1.0  # noqa: E702
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat)
    mat[0] = difr; mat[1] = difg; mat[2] = difb  # noqa: E702
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat)
    mat[0] = specr; mat[1] = specg; mat[2] = specb  # noqa: E702
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat)
    glMaterialf(GL_FRONT, GL_SHININESS, shine * 128.0)
    glCallList(teapotList)
    glPopMatrix()


def display():
    """display() draws 5 teapots into the accumulation buffer several times;
    each time with a jittered perspective.  The focal point is at z = 5.0,
    so the gold teapot will stay in focus.  The amount of jitter is adjusted
    by the magnitude of the accPerspective() jitter; in this example, 0.33.
    In this example, the teapots are drawn 8 times.  See jitter.h"""
    viewport = glGetIntegerv(GL_VIEWPORT)
    glClear(GL_ACCUM_BUFFER_BIT)

    for jitter in range(8):
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        accPerspective(45.0, viewport[2] / viewport[3], 1.0, 15.0, 0.0, 0.0,
                       0.33 * j8[jitter][0], 0.33 * j8[jitter][1], 5.0)

        # ruby, gold, silver, emerald, and cyan teapots
        renderTeapot(-1.1, -0.5, -4.5, 0.1745, 0.01175,
                     0.01175, 0.61424, 0.04136, 0.04136,
                     0.727811, 0.626959, 0.626959, 0.6)
        renderTeapot(-0.5, -0.5, -5.0, 0.24725, 0.1995,
                     0.0745, 0.75164, 0.60648, 0.22648,
                     0.628281, 0.555802, 0.366065, 0.4)
        renderTeapot(0.2, -0.5, -5.5, 0.19225, 0.19225,
                     0.19225, 0.50754, 0.50754, 0.50754,
                     0.508273, 0.508273, 0.508273, 0.4)
        renderTeapot(1.0, -0.5, -6.0, 0.0215, 0.1745, 0.0215,
                     0.07568, 0.61424, 0.07568, 0.633,
                     0.727811, 0.633, 0.6)
        renderTeapot(1.8, -0.5, -6.5, 0.0, 0.1, 0.06, 0.0,
                     0.50980392, 0.50980392, 0.50196078,
                     0.50196078, 0.50196078, .25)
        glAccum(GL_ACCUM, 0.125)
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
glutInitWindowSize(160, 160)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"dof")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
