"""Red Book tess.c, in PyOpenGL + GLUT: a rectangle with a triangular hole
(glVertex3dv itself as the vertex callback) and a smooth-shaded
self-intersecting star (GLU_TESS_WINDING_POSITIVE, a combine callback that
mixes the colors), each tessellated inside glNewList(GL_COMPILE)."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

startList = None


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glCallList(startList)
    glCallList(startList + 1)
    glFlush()


def beginCallback(which):
    glBegin(which)


def errorCallback(errorCode):
    estring = gluErrorString(errorCode)
    print("Tessellation Error: %s" % estring, file=sys.stderr)
    sys.exit(0)


def endCallback():
    glEnd()


def vertexCallback(vertex):
    glColor3dv(vertex[3:6])
    glVertex3dv(vertex[0:3])


def combineCallback(coords, vertex_data, weight):
    vertex = [coords[0], coords[1], coords[2]]
    for i in range(3, 6):
        vertex.append(weight[0] * vertex_data[0][i] + weight[1] * vertex_data[1][i]
                      + weight[2] * vertex_data[2][i] + weight[3] * vertex_data[3][i])
    return vertex


def init():
    global startList
    rect = [[50.0, 50.0, 0.0], [200.0, 50.0, 0.0], [200.0, 200.0, 0.0], [50.0, 200.0, 0.0]]
    tri = [[75.0, 75.0, 0.0], [125.0, 175.0, 0.0], [175.0, 75.0, 0.0]]
    star = [[250.0, 50.0, 0.0, 1.0, 0.0, 1.0],
            [325.0, 200.0, 0.0, 1.0, 1.0, 0.0],
            [400.0, 50.0, 0.0, 0.0, 1.0, 1.0],
            [250.0, 150.0, 0.0, 1.0, 0.0, 0.0],
            [400.0, 150.0, 0.0, 0.0, 1.0, 0.0]]

    glClearColor(0.0, 0.0, 0.0, 0.0)
    startList = glGenLists(2)
    tobj = gluNewTess()
    gluTessCallback(tobj, GLU_TESS_VERTEX, glVertex3dv)
    gluTessCallback(tobj, GLU_TESS_BEGIN, beginCallback)
    gluTessCallback(tobj, GLU_TESS_END, endCallback)
    gluTessCallback(tobj, GLU_TESS_ERROR, errorCallback)

    # rectangle with triangular hole inside
    glNewList(startList, GL_COMPILE)
    glShadeModel(GL_FLAT)
    gluTessBeginPolygon(tobj, None)
    gluTessBeginContour(tobj)
    for v in rect:
        gluTessVertex(tobj, v, v)
    gluTessEndContour(tobj)
    gluTessBeginContour(tobj)
    for v in tri:
        gluTessVertex(tobj, v, v)
    gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()

    gluTessCallback(tobj, GLU_TESS_VERTEX, vertexCallback)
    gluTessCallback(tobj, GLU_TESS_BEGIN, beginCallback)
    gluTessCallback(tobj, GLU_TESS_END, endCallback)
    gluTessCallback(tobj, GLU_TESS_ERROR, errorCallback)
    gluTessCallback(tobj, GLU_TESS_COMBINE, combineCallback)

    # smooth shaded, self-intersecting star
    glNewList(startList + 1, GL_COMPILE)
    glShadeModel(GL_SMOOTH)
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE)
    gluTessBeginPolygon(tobj, None)
    gluTessBeginContour(tobj)
    for v in star:
        gluTessVertex(tobj, v[0:3], v)
    gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()
    gluDeleteTess(tobj)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, w, 0.0, h)


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(420, 230)
glutCreateWindow(sys.argv[0])
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
