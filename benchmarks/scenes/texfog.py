"""A textured, fogged scene: a 64x64 RGB checker texture (GL_LINEAR,
GL_MODULATE) on a 40x40 grid of quads receding into linear fog, drawn in
immediate mode (glColor3f, glTexCoord2f, glVertex3f)."""
N = 40
TEXELS = bytes(c for i in range(64) for j in range(64)
               for c in ((230, 220, 90) if (i // 8 + j // 8) % 2 else (40, 90, 160)))
QUADS = []
for i in range(N):
    for j in range(N):
        x0, z0 = -2.0 + 4.0 * i / N, -8.0 + 7.5 * j / N
        x1, z1 = x0 + 4.0 / N, z0 + 7.5 / N
        QUADS.append(((0.6 + 0.4 * i / N, 0.8, 1.0 - 0.3 * j / N),
                      ((i / 4.0, j / 4.0, x0, z0), ((i + 1) / 4.0, j / 4.0, x1, z0),
                       ((i + 1) / 4.0, (j + 1) / 4.0, x1, z1), (i / 4.0, (j + 1) / 4.0, x0, z1))))


def setup():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, 1.0, 0.5, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 1.0, 1.0, 0.0, 0.0, -4.0, 0.0, 1.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, TEXELS)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_START, 2.0)
    glFogf(GL_FOG_END, 9.0)
    glFogfv(GL_FOG_COLOR, (0.5, 0.5, 0.55, 1.0))
    glClearColor(0.5, 0.5, 0.55, 1.0)


def frame(n):
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBegin(GL_QUADS)
    for color, corners in QUADS:
        glColor3f(*color)
        for s, t, x, z in corners:
            glTexCoord2f(s, t)
            glVertex3f(x, -0.5, z)
    glEnd()
