"""Red Book polyoff.c (chapter 6): a lit sphere drawn filled with
GL_POLYGON_OFFSET_FILL, then outlined in white with glPolygonMode(GL_LINE),
both from one display list; 't'/'T' move it nearer and farther, 'F'/'f'
and 'U'/'u' raise and lower the offset's factor and units, the mouse
buttons spin it.  A timer presses t, f, u and T in turn (as the other
programs stand timers in for the user); the offset messages go to stderr
(the harness reads stdout).  The window is GLUT's default, 300x300."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

list_ = 0
spinx = 0
spiny = 0
tdist = 0.0
polyfactor = 1.0
polyunits = 1.0


def display():
    """display() draws two spheres, one with a gray, diffuse material, the
    other sphere with a magenta material with a specular highlight."""
    gray = [0.8, 0.8, 0.8, 1.0]
    black = [0.0, 0.0, 0.0, 1.0]

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(0.0, 0.0, tdist)
    glRotatef(spinx, 1.0, 0.0, 0.0)
    glRotatef(spiny, 0.0, 1.0, 0.0)

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gray)
    glMaterialfv(GL_FRONT, GL_SPECULAR, black)
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(polyfactor, polyunits)
    glCallList(list_)
    glDisable(GL_POLYGON_OFFSET_FILL)

    glDisable(GL_LIGHTING)
    glDisable(GL_LIGHT0)
    glColor3f(1.0, 1.0, 1.0)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glCallList(list_)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)

    glPopMatrix()
    glFlush()


def gfxinit():
    """specify initial properties, create display list with sphere,
    initialize lighting and depth buffer"""
    global list_
    light_ambient = [0.0, 0.0, 0.0, 1.0]
    light_diffuse = [1.0, 1.0, 1.0, 1.0]
    light_specular = [1.0, 1.0, 1.0, 1.0]
    light_position = [1.0, 1.0, 1.0, 0.0]

    global_ambient = [0.2, 0.2, 0.2, 1.0]

    glClearColor(0.0, 0.0, 0.0, 1.0)

    list_ = glGenLists(1)
    glNewList(list_, GL_COMPILE)
    glutSolidSphere(1.0, 20, 12)
    glEndList()

    glEnable(GL_DEPTH_TEST)

    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse)
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular)
    glLightfv(GL_LIGHT0, GL_POSITION, light_position)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient)


def reshape(width, height):
    """call when window is resized"""
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, width / height, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def mouse(button, state, x, y):
    """call when mouse button is pressed"""
    global spinx, spiny
    if button == GLUT_LEFT_BUTTON:
        if state == GLUT_DOWN:
            spinx = (spinx + 5) % 360
            glutPostRedisplay()
    elif button == GLUT_MIDDLE_BUTTON:
        if state == GLUT_DOWN:
            spiny = (spiny + 5) % 360
            glutPostRedisplay()
    elif button == GLUT_RIGHT_BUTTON:
        if state == GLUT_UP:
            sys.exit(0)


def keyboard(key, x, y):
    global tdist, polyfactor, polyunits
    if key == b"t":
        if tdist < 4.0:
            tdist = tdist + 0.5
            glutPostRedisplay()
    elif key == b"T":
        if tdist > -5.0:
            tdist = tdist - 0.5
            glutPostRedisplay()
    elif key == b"F":
        polyfactor = polyfactor + 0.1
        print("polyfactor is %f" % polyfactor, file=sys.stderr)
        glutPostRedisplay()
    elif key == b"f":
        polyfactor = polyfactor - 0.1
        print("polyfactor is %f" % polyfactor, file=sys.stderr)
        glutPostRedisplay()
    elif key == b"U":
        polyunits = polyunits + 1.0
        print("polyunits is %f" % polyunits, file=sys.stderr)
        glutPostRedisplay()
    elif key == b"u":
        polyunits = polyunits - 1.0
        print("polyunits is %f" % polyunits, file=sys.stderr)
        glutPostRedisplay()


KEYS = b"tfuT"


def press(value):
    keyboard(KEYS[value:value + 1], 0, 0)
    if value + 1 < len(KEYS):
        glutTimerFunc(100, press, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutCreateWindow(b"polyoff")
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMouseFunc(mouse)
glutKeyboardFunc(keyboard)
gfxinit()
glutTimerFunc(100, press, 0)
glutMainLoop()
