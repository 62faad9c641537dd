"""A multitextured lightmap, Quake style: unit 0 a brick texture, unit 1 a
luminance lightmap (both GL_MODULATE), the floor in immediate mode with
glMultiTexCoord2f, the wall from vertex arrays with a texture coordinate
array per unit (glClientActiveTexture); a timer moves the camera."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy

eye = 0.0
textures = None


def bricks():
    y, x = numpy.mgrid[0:32, 0:32]
    image = numpy.empty((32, 32, 3), numpy.uint8)
    image[...] = (170, 70, 50)
    mortar = (y % 8 == 0) | (((y // 8) % 2 == 0) & (x % 16 == 0)) | \
        (((y // 8) % 2 == 1) & (x % 16 == 8))
    image[mortar] = (200, 200, 190)
    return image


def lightmap():
    y, x = numpy.mgrid[0:16, 0:16] + 0.5
    d = numpy.hypot(x - 5.0, y - 9.0) / 9.0
    return (40 + 215 * numpy.clip(1.0 - d, 0.0, 1.0)).astype(numpy.uint8)


def init():
    global textures
    glClearColor(0.0, 0.0, 0.1, 1.0)
    glEnable(GL_DEPTH_TEST)
    textures = glGenTextures(2)
    glActiveTexture(GL_TEXTURE0)
    glBindTexture(GL_TEXTURE_2D, textures[0])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, bricks())
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)
    glActiveTexture(GL_TEXTURE1)
    glBindTexture(GL_TEXTURE_2D, textures[1])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                 lightmap())
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)
    glActiveTexture(GL_TEXTURE0)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / float(h), 0.1, 50.0)
    glMatrixMode(GL_MODELVIEW)


WALL = numpy.array([[-2, 0, -3], [2, 0, -3], [2, 2.5, -3], [-2, 2.5, -3]], numpy.float32)
WALL_BRICKS = numpy.array([[0, 0], [4, 0], [4, 2.5], [0, 2.5]], numpy.float32)
WALL_LIGHT = numpy.array([[0, 0], [1, 0], [1, 1], [0, 1]], numpy.float32)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(eye, 1.2, 1.5, 0.0, 0.8, -3.0, 0.0, 1.0, 0.0)
    # The floor: immediate mode, one coordinate set per unit.
    glColor3f(0.9, 0.9, 0.8)
    glBegin(GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        glMultiTexCoord2f(GL_TEXTURE0, s * 6.0, t * 6.0)
        glMultiTexCoord2f(GL_TEXTURE1, s, t)
        glVertex3f(-2.0 + 4.0 * s, 0.0, 1.0 - 4.0 * t)
    glEnd()
    # The wall: arrays.
    glColor3f(1.0, 1.0, 1.0)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, WALL)
    glClientActiveTexture(GL_TEXTURE0)
    glEnableClientState(GL_TEXTURE_COORD_ARRAY)
    glTexCoordPointer(2, GL_FLOAT, 0, WALL_BRICKS)
    glClientActiveTexture(GL_TEXTURE1)
    glEnableClientState(GL_TEXTURE_COORD_ARRAY)
    glTexCoordPointer(2, GL_FLOAT, 0, WALL_LIGHT)
    glDrawArrays(GL_QUADS, 0, 4)
    glDisableClientState(GL_TEXTURE_COORD_ARRAY)
    glClientActiveTexture(GL_TEXTURE0)
    glDisableClientState(GL_TEXTURE_COORD_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)
    glutSwapBuffers()


def tick(value):
    global eye
    eye += 0.4
    glutPostRedisplay()
    glutTimerFunc(50, tick, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"lightmap")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutTimerFunc(50, tick, 1)
glutMainLoop()
