"""Static geometry: one display list of 200,344 triangles (316 triangle
strips over a lit height field), eight lights with specular highlights."""
import math

ROWS, COLS = 316, 317  # 2 * COLS triangles a strip


def _point(x, y):
    z = 0.1 * math.sin(5.0 * x) * math.cos(4.0 * y)
    dzdx = 0.5 * math.cos(5.0 * x) * math.cos(4.0 * y)
    dzdy = -0.4 * math.sin(5.0 * x) * math.sin(4.0 * y)
    n = math.sqrt(dzdx * dzdx + dzdy * dzdy + 1.0)
    return (-dzdx / n, -dzdy / n, 1.0 / n, x, y, z)


LIGHTS = [GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7]


def setup():
    global LIST
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.0)
    glRotatef(-35.0, 1.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    for i, light in enumerate(LIGHTS):
        a = 2.0 * math.pi * i / 8
        glEnable(light)
        w = float(i % 2)  # even lights directional, odd ones positional
        glLightfv(light, GL_POSITION, (math.cos(a), math.sin(a), 1.0, w))
        glLightfv(light, GL_DIFFUSE, (0.3 + 0.1 * (i % 3), 0.2 + 0.1 * (i % 4), 0.25, 1.0))
        glLightfv(light, GL_SPECULAR, (0.4, 0.4, 0.4, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.7, 0.7, 0.7, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    LIST = glGenLists(1)
    glNewList(LIST, GL_COMPILE)
    for i in range(ROWS):
        y0, y1 = -1.0 + 2.0 * i / ROWS, -1.0 + 2.0 * (i + 1) / ROWS
        glBegin(GL_TRIANGLE_STRIP)
        for j in range(COLS + 1):
            x = -1.0 + 2.0 * j / COLS
            for y in (y1, y0):
                nx, ny, nz, px, py, pz = _point(x, y)
                glNormal3f(nx, ny, nz)
                glVertex3f(px, py, pz)
        glEnd()
    glEndList()


def frame(n):
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glCallList(LIST)
