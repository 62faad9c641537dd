"""Red Book trim.c, in PyOpenGL + GLUT: surface.c's NURBS surface trimmed
(gluBeginTrim/gluEndTrim: the domain's edge as a counterclockwise
gluPwlCurve, a clockwise hole of a gluNurbsCurve and a gluPwlCurve)."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

ctlpoints = [[[0.0] * 3 for v in range(4)] for u in range(4)]
showPoints = 0
theNurb = None


def init_surface():
    for u in range(4):
        for v in range(4):
            ctlpoints[u][v][0] = 2.0 * (u - 1.5)
            ctlpoints[u][v][1] = 2.0 * (v - 1.5)
            if (u == 1 or u == 2) and (v == 1 or v == 2):
                ctlpoints[u][v][2] = 3.0
            else:
                ctlpoints[u][v][2] = -3.0


def nurbsError(errorCode):
    estring = gluErrorString(errorCode)
    print("Nurbs Error: %s" % estring, file=sys.stderr)
    sys.exit(0)


def init():
    global theNurb
    mat_diffuse = [0.7, 0.7, 0.7, 1.0]
    mat_specular = [1.0, 1.0, 1.0, 1.0]
    mat_shininess = [100.0]
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse)
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
    glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    init_surface()
    theNurb = gluNewNurbsRenderer()
    gluNurbsProperty(theNurb, GLU_SAMPLING_TOLERANCE, 25.0)
    gluNurbsProperty(theNurb, GLU_DISPLAY_MODE, GLU_FILL)
    gluNurbsCallback(theNurb, GLU_ERROR, nurbsError)


def display():
    knots = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(330.0, 1., 0., 0.)
    glScalef(0.5, 0.5, 0.5)
    edgePt = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]]  # counterclockwise
    curvePt = [[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], [0.75, 0.5]]  # clockwise
    curveKnots = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    pwlPt = [[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]]  # clockwise
    gluBeginSurface(theNurb)
    gluNurbsSurface(theNurb, knots, knots, ctlpoints, GL_MAP2_VERTEX_3)
    gluBeginTrim(theNurb)
    gluPwlCurve(theNurb, edgePt, GLU_MAP1_TRIM_2)
    gluEndTrim(theNurb)
    gluBeginTrim(theNurb)
    gluNurbsCurve(theNurb, curveKnots, curvePt, GLU_MAP1_TRIM_2)
    gluPwlCurve(theNurb, pwlPt, GLU_MAP1_TRIM_2)
    gluEndTrim(theNurb)
    gluEndSurface(theNurb)
    if showPoints:
        glPointSize(5.0)
        glDisable(GL_LIGHTING)
        glColor3f(1.0, 1.0, 0.0)
        glBegin(GL_POINTS)
        for i in range(4):
            for j in range(4):
                glVertex3f(ctlpoints[i][j][0], ctlpoints[i][j][1], ctlpoints[i][j][2])
        glEnd()
        glEnable(GL_LIGHTING)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 3.0, 8.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 160)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0])
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
