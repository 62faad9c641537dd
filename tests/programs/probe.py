"""Not an era program: GLUT queries and the loop's callbacks, logged, to run
both ways (fixedfunc run --headless and PyOpenGL + freeglut) and compare."""
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *
out = []
def log(*a):
    print(" ".join(map(str, a)), flush=True)
log("init", glutInit(["prog", "-geometry", "90x70+3+4", "-iconic", "rest"]))
log("again", glutInit(["x"]))
log("init_state", glutGet(GLUT_INIT_STATE), "size", glutGet(GLUT_INIT_WINDOW_WIDTH), glutGet(GLUT_INIT_WINDOW_HEIGHT))
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
log("mode", glutGet(GLUT_INIT_DISPLAY_MODE))
w1 = glutCreateWindow("one")
log("w1", w1, glutGetWindow(), glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT),
    glutGet(GLUT_WINDOW_DOUBLEBUFFER), glutGet(GLUT_WINDOW_RGBA), glutGet(GLUT_WINDOW_PARENT),
    glutGet(GLUT_WINDOW_NUM_CHILDREN), glutGet(GLUT_WINDOW_RED_SIZE), glutGet(GLUT_WINDOW_STEREO),
    glutGet(GLUT_WINDOW_CURSOR), glutGet(GLUT_DISPLAY_MODE_POSSIBLE))
sub = glutCreateSubWindow(w1, 10, 10, 30, 20)
log("sub", sub, glutGetWindow(), glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT),
    glutGet(GLUT_WINDOW_PARENT))
glutSetWindow(w1)
log("children", glutGet(GLUT_WINDOW_NUM_CHILDREN))
glutDestroyWindow(sub)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(50, 40)
w2 = glutCreateWindow(b"two")
log("w2", w2, glutGet(GLUT_WINDOW_DOUBLEBUFFER), glutGet(GLUT_WINDOW_WIDTH))
glutDestroyWindow(w2)
log("after destroy", glutGetWindow())
glutSetWindow(w1)
m1 = glutCreateMenu(lambda v: None)
glutAddMenuEntry("a", 1)
glutAddMenuEntry(b"b", 2)
m2 = glutCreateMenu(lambda v: None)
log("menus", m1, m2, glutGetMenu(), glutGet(GLUT_MENU_NUM_ITEMS))
glutAddSubMenu("sub", m1)
glutAddMenuEntry("c", 3)
glutChangeToMenuEntry(1, "d", 4)
log("items", glutGet(GLUT_MENU_NUM_ITEMS))
glutRemoveMenuItem(1)
log("removed", glutGet(GLUT_MENU_NUM_ITEMS))
glutSetMenu(m1)
log("setmenu", glutGetMenu(), glutGet(GLUT_MENU_NUM_ITEMS))
glutAttachMenu(GLUT_RIGHT_BUTTON)
glutDetachMenu(GLUT_RIGHT_BUTTON)
glutDestroyMenu(m2)
log("menu after destroy", glutGetMenu())
log("devices", glutDeviceGet(GLUT_HAS_KEYBOARD), glutDeviceGet(GLUT_HAS_MOUSE),
    glutDeviceGet(GLUT_HAS_JOYSTICK), glutDeviceGet(GLUT_HAS_SPACEBALL), glutDeviceGet(GLUT_DEVICE_KEY_REPEAT))
log("modifiers outside", glutGetModifiers())
log("ext", glutExtensionSupported("GL_not_an_extension"))
log("unknown get", glutGet(9999))
log("action", glutGet(GLUT_ACTION_ON_WINDOW_CLOSE))
glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION)
log("action set", glutGet(GLUT_ACTION_ON_WINDOW_CLOSE))
glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_EXIT)
state = {"idle": 0}
def display():
    log("display", glutGet(GLUT_ELAPSED_TIME))
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()
def reshape(w, h):
    log("reshape", w, h, glutGet(GLUT_ELAPSED_TIME))
def timer(v):
    log("timer", v, glutGet(GLUT_ELAPSED_TIME))
    if v < 3:
        glutTimerFunc(40, timer, v + 1)
    glutPostRedisplay()
def idle():
    state["idle"] += 1
    log("idle", glutGet(GLUT_ELAPSED_TIME))
    if state["idle"] == 2:
        glutIdleFunc(None)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutTimerFunc(30, timer, 1)
glutTimerFunc(30, timer, 10)
glutIdleFunc(idle)
glutMainLoop()
