"""Immediate mode: 20,000 vertices a frame, glNormal3f + glVertex3f in
100 GL_QUAD_STRIPs over a lit height field, one directional light."""
import math

N = 100  # strips, each of N column pairs: 2 N^2 = 20,000 vertices


def _point(x, y):
    z = 0.15 * math.sin(3.0 * x) * math.cos(3.0 * y)
    dzdx = 0.45 * math.cos(3.0 * x) * math.cos(3.0 * y)
    dzdy = -0.45 * math.sin(3.0 * x) * math.sin(3.0 * y)
    n = math.sqrt(dzdx * dzdx + dzdy * dzdy + 1.0)
    return (-dzdx / n, -dzdy / n, 1.0 / n, x, y, z)


STRIPS = []
for i in range(N):
    x0, x1 = -1.0 + 2.0 * i / N, -1.0 + 2.0 * (i + 1) / N
    strip = []
    for j in range(N):
        y = -1.0 + 2.0 * j / (N - 1)
        strip.append(_point(x0, y))
        strip.append(_point(x1, y))
    STRIPS.append(strip)


def setup():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.0)
    glRotatef(-30.0, 1.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.5, 1.0, 2.0, 0.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.6, 0.3, 1.0))


def frame(n):
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for strip in STRIPS:
        glBegin(GL_QUAD_STRIP)
        for nx, ny, nz, x, y, z in strip:
            glNormal3f(nx, ny, nz)
            glVertex3f(x, y, z)
        glEnd()
