"""Shading cost at 512x512: a display list of a big lit sphere (gluSphere,
64x48) and two lights with specular highlights, drawn GL_SMOOTH (Gouraud)
or, where PHONG is set (fixedfunc only: Mesa has no GL_WIN_phong_shading),
GL_PHONG_WIN: the lighting per fragment."""
PHONG = globals().get("PHONG", False)


def setup():
    global LIST
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1.0, 1.0, 1.5, 0.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (1.5, -0.5, 2.0, 1.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.3, 0.3, 0.6, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.4, 0.2, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0)
    glShadeModel(GL_PHONG_WIN if PHONG else GL_SMOOTH)
    quadric = gluNewQuadric()
    LIST = glGenLists(1)
    glNewList(LIST, GL_COMPILE)
    gluSphere(quadric, 0.95, 64, 48)
    glEndList()
    gluDeleteQuadric(quadric)


def frame(n):
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glCallList(LIST)
