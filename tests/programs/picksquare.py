"""Red Book picksquare.c (chapter 13): a 3x3 grid of squares; a left click
picks the square under the cursor by selection (gluPickMatrix over a 5x5
pixel region, one name for the row and one pushed for the column) and
steps its blue.  Timers stand in for the clicks (as the other programs
stand timers in for the user), two of them on the same square.  The hits
are printed to stderr (the runner's stdout reports the frames)."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

board = [[0] * 3 for _ in range(3)]  # amount of color for each square
BUFSIZE = 512


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)


def drawSquares(mode):
    for i in range(3):
        if mode == GL_SELECT:
            glLoadName(i)
        for j in range(3):
            if mode == GL_SELECT:
                glPushName(j)
            glColor3f(i / 3.0, j / 3.0, board[i][j] / 3.0)
            glRecti(i, j, i + 1, j + 1)
            if mode == GL_SELECT:
                glPopName()


def processHits(hits):
    """PyOpenGL's glRenderMode returns the hit records themselves."""
    out = sys.stderr
    print("hits = %d" % len(hits), file=out)
    for record in hits:
        names = record.names
        print(" number of names for this hit = %d" % len(names), file=out)
        print("  z1 is %g; z2 is %g" % (record.near, record.far), file=out)
        print("   names are " + " ".join("%d" % n for n in names), file=out)
        ii, jj = names[0], names[1]
        board[ii][jj] = (board[ii][jj] + 1) % 3


def pickSquares(button, state, x, y):
    if button != GLUT_LEFT_BUTTON or state != GLUT_DOWN:
        return
    viewport = glGetIntegerv(GL_VIEWPORT)
    glSelectBuffer(BUFSIZE)
    glRenderMode(GL_SELECT)

    glInitNames()
    glPushName(0)

    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    # create 5x5 pixel picking region near cursor location
    gluPickMatrix(x, viewport[3] - y, 5.0, 5.0, viewport)
    gluOrtho2D(0.0, 3.0, 0.0, 3.0)
    drawSquares(GL_SELECT)

    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glFlush()

    hits = glRenderMode(GL_RENDER)
    processHits(hits)
    glutPostRedisplay()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    drawSquares(GL_RENDER)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, 3.0, 0.0, 3.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


CLICKS = [(50, 50), (10, 90), (50, 50), (90, 34), (33, 66)]  # (the last on a corner)


def click(value):
    x, y = CLICKS[value % len(CLICKS)]
    pickSquares(GLUT_LEFT_BUTTON, GLUT_DOWN, x, y)
    glutTimerFunc(100, click, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(100, 100)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"picksquare")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMouseFunc(pickSquares)
glutKeyboardFunc(keyboard)
glutTimerFunc(100, click, 0)
glutMainLoop()
