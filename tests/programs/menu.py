"""A menu-driven program: the right button's menu picks the shape, its
submenu the color; the chosen values are printed as they arrive."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

shape = 1
color = (1.0, 0.5, 0.0)
COLORS = {10: (1.0, 0.0, 0.0), 11: (0.0, 1.0, 0.0), 12: (0.2, 0.4, 1.0)}


def display():
    glClearColor(0.2, 0.2, 0.2, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(*color)
    if shape == 1:
        glBegin(GL_TRIANGLES)
        glVertex2f(-0.7, -0.6); glVertex2f(0.7, -0.6); glVertex2f(0.0, 0.7)
        glEnd()
    else:
        glRectf(-0.6, -0.6, 0.6, 0.6)
    glutSwapBuffers()


def choose_shape(value):
    global shape
    print("shape", value, flush=True)
    if value == 99:
        glutLeaveMainLoop()
        return
    shape = value
    glutPostRedisplay()


def choose_color(value):
    global color
    print("color", value, flush=True)
    color = COLORS[value]
    glutPostRedisplay()


def keyboard(key, x, y):
    print("key", key, x, y, glutGetModifiers(), flush=True)
    if key == b"q":
        glutLeaveMainLoop()


def special(key, x, y):
    print("special", key, glutGetModifiers(), flush=True)


def mouse(button, state, x, y):
    print("mouse", button, state, x, y, flush=True)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(160, 160)
glutInitWindowPosition(0, 0)
glutCreateWindow("menu")
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutSpecialFunc(special)
glutMouseFunc(mouse)
colors = glutCreateMenu(choose_color)
glutAddMenuEntry("Red", 10)
glutAddMenuEntry("Green", 11)
glutAddMenuEntry("Blue", 12)
main_menu = glutCreateMenu(choose_shape)
glutAddMenuEntry("Triangle", 1)
glutAddMenuEntry("Square", 2)
glutAddSubMenu("Color", colors)
glutAddMenuEntry("Quit", 99)
glutAttachMenu(GLUT_RIGHT_BUTTON)
glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS)
glutMainLoop()
print("after main loop", flush=True)
