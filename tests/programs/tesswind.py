"""Red Book tesswind.c, in PyOpenGL + GLUT: four sets of contours (nested
squares both ways round, a spiral, overlapping quads and a triangle)
tessellated into display lists under the current winding rule; 'w' (a timer
here) cycles ODD, NONZERO, POSITIVE, NEGATIVE, ABS_GEQ_TWO and rebuilds them."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

currentWinding = GLU_TESS_WINDING_ODD
tobj = None
lists = None

rects = [[50.0, 50.0, 0.0], [300.0, 50.0, 0.0], [300.0, 300.0, 0.0], [50.0, 300.0, 0.0],
         [100.0, 100.0, 0.0], [250.0, 100.0, 0.0], [250.0, 250.0, 0.0], [100.0, 250.0, 0.0],
         [150.0, 150.0, 0.0], [200.0, 150.0, 0.0], [200.0, 200.0, 0.0], [150.0, 200.0, 0.0]]
spiral = [[400.0, 250.0, 0.0], [400.0, 50.0, 0.0], [50.0, 50.0, 0.0], [50.0, 400.0, 0.0],
          [350.0, 400.0, 0.0], [350.0, 100.0, 0.0], [100.0, 100.0, 0.0], [100.0, 350.0, 0.0],
          [300.0, 350.0, 0.0], [300.0, 150.0, 0.0], [150.0, 150.0, 0.0], [150.0, 300.0, 0.0],
          [250.0, 300.0, 0.0], [250.0, 200.0, 0.0], [200.0, 200.0, 0.0], [200.0, 250.0, 0.0]]
quad1 = [[50.0, 150.0, 0.0], [350.0, 150.0, 0.0], [350.0, 200.0, 0.0], [50.0, 200.0, 0.0]]
quad2 = [[100.0, 100.0, 0.0], [300.0, 100.0, 0.0], [300.0, 350.0, 0.0], [100.0, 350.0, 0.0]]
tri = [[200.0, 50.0, 0.0], [250.0, 300.0, 0.0], [150.0, 300.0, 0.0]]


def contour(vertices):
    gluTessBeginContour(tobj)
    for v in vertices:
        gluTessVertex(tobj, v, v)
    gluTessEndContour(tobj)


def makeNewLists():
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, currentWinding)

    glNewList(lists, GL_COMPILE)
    gluTessBeginPolygon(tobj, None)
    contour(rects[0:4])
    contour(rects[4:8])
    contour(rects[8:12])
    gluTessEndPolygon(tobj)
    glEndList()

    glNewList(lists + 1, GL_COMPILE)
    gluTessBeginPolygon(tobj, None)
    contour(rects[0:4])
    contour(rects[7:3:-1])
    contour(rects[11:7:-1])
    gluTessEndPolygon(tobj)
    glEndList()

    glNewList(lists + 2, GL_COMPILE)
    gluTessBeginPolygon(tobj, None)
    contour(spiral)
    gluTessEndPolygon(tobj)
    glEndList()

    glNewList(lists + 3, GL_COMPILE)
    gluTessBeginPolygon(tobj, None)
    contour(quad1)
    contour(quad2)
    contour(tri)
    gluTessEndPolygon(tobj)
    glEndList()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glPushMatrix()
    glCallList(lists)
    glTranslatef(0.0, 500.0, 0.0)
    glCallList(lists + 1)
    glTranslatef(500.0, -500.0, 0.0)
    glCallList(lists + 2)
    glTranslatef(0.0, 500.0, 0.0)
    glCallList(lists + 3)
    glPopMatrix()
    glFlush()


def beginCallback(which):
    glBegin(which)


def errorCallback(errorCode):
    print("Tessellation Error: %s" % gluErrorString(errorCode), file=sys.stderr)
    sys.exit(0)


def endCallback():
    glEnd()


def combineCallback(coords, data, weight):
    return [coords[0], coords[1], coords[2]]


def init():
    global tobj, lists
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    tobj = gluNewTess()
    gluTessCallback(tobj, GLU_TESS_VERTEX, glVertex3dv)
    gluTessCallback(tobj, GLU_TESS_BEGIN, beginCallback)
    gluTessCallback(tobj, GLU_TESS_END, endCallback)
    gluTessCallback(tobj, GLU_TESS_ERROR, errorCallback)
    gluTessCallback(tobj, GLU_TESS_COMBINE, combineCallback)
    lists = glGenLists(4)
    makeNewLists()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        gluOrtho2D(0.0, 1000.0, 0.0, 1000.0 * h / w)
    else:
        gluOrtho2D(0.0, 1000.0 * w / h, 0.0, 1000.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global currentWinding
    if key in (b"w", b"W"):
        if currentWinding == GLU_TESS_WINDING_ODD:
            currentWinding = GLU_TESS_WINDING_NONZERO
        elif currentWinding == GLU_TESS_WINDING_NONZERO:
            currentWinding = GLU_TESS_WINDING_POSITIVE
        elif currentWinding == GLU_TESS_WINDING_POSITIVE:
            currentWinding = GLU_TESS_WINDING_NEGATIVE
        elif currentWinding == GLU_TESS_WINDING_NEGATIVE:
            currentWinding = GLU_TESS_WINDING_ABS_GEQ_TWO
        elif currentWinding == GLU_TESS_WINDING_ABS_GEQ_TWO:
            currentWinding = GLU_TESS_WINDING_ODD
        makeNewLists()
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(0)


def press(value):
    keyboard(b"w", 0, 0)
    glutTimerFunc(100, press, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(160, 160)
glutCreateWindow(sys.argv[0])
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutTimerFunc(100, press, 0)
glutMainLoop()
