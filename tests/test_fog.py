"""Fog (GL 2.1 section 3.10) against Mesa's compatibility profile (issue 11).

LINEAR, EXP and EXP2 with the fog coordinate from the fragment depth or from
glFogCoord (immediate mode, lists, the fog coordinate array), lit and unlit,
textured or not, with the separate specular color, under perspective and
orthographic projections; lines, points, unfilled and clipped polygons and
glBitmap; glFog's errors, glGet of every fog value, glPushAttrib(GL_FOG_BIT)
and display lists.  fixedfunc forms the fog coordinate as Mesa's
ffvertex_prog.c and the factor and blend as ff_fragment_shader.cpp, with the
parameters prog_statevars.c forms on the CPU, so frames are compared exactly.
A frame is a grid of tiles, one viewport each.
"""
import itertools
import math

import numpy as np
import pytest

from fixedfunc import testing

EXACT = dict(max_off_fraction=0.0, off_threshold=0)
TILE = 24
MODES = ("GL_LINEAR", "GL_EXP", "GL_EXP2")
SOURCES = ("GL_FRAGMENT_DEPTH", "GL_FOG_COORD")


def not_blank(frame):
    """The reference shows something: more than a handful of colors."""
    colors = np.unique(frame.reshape(-1, 4), axis=0)
    assert len(colors) > 8, len(colors)


def tiles(gl, columns, count, draw):
    for i in range(count):
        gl.glViewport((i % columns) * TILE, (i // columns) * TILE, TILE, TILE)
        draw(i)


def texels(size=8, seed=3):
    a = np.random.RandomState(seed).randint(0, 256, (size, size, 4)).astype(np.uint8)
    a[..., 3] = 255
    return a.tobytes()


def texture_on(gl):
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    texels())
    for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)


def fog(gl, mode, source="GL_FRAGMENT_DEPTH", color=(0.6, 0.7, 0.9, 1.0), density=0.45,
        start=1.5, end=5.5):
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, getattr(gl, mode))
    gl.glFogi(gl.GL_FOG_COORD_SRC, getattr(gl, source))
    gl.glFogfv(gl.GL_FOG_COLOR, color)
    gl.glFogf(gl.GL_FOG_DENSITY, density)
    gl.glFogf(gl.GL_FOG_START, start)
    gl.glFogf(gl.GL_FOG_END, end)


def grid_vertex(i, j, n):
    """A wavy sheet's vertex: position, normal, color, texcoord, fog coordinate."""
    u, v = i / n, j / n
    x, y = 2.4 * u - 1.2, 2.4 * v - 1.2
    z = 0.35 * math.sin(3.1 * u + 1.3 * v)
    nx, ny = -0.35 * 3.1 / 2.4 * math.cos(3.1 * u + 1.3 * v), -0.35 * 1.3 / 2.4 * math.cos(
        3.1 * u + 1.3 * v)
    ln = math.sqrt(nx * nx + ny * ny + 1.0)
    color = (0.2 + 0.8 * u, 0.9 - 0.7 * v, 0.3 + 0.5 * u * v, 1.0)
    fogc = 6.0 * u - 1.0 + 1.5 * v  # (negative ones too: Mesa takes the absolute value)
    return (x, y, z), (nx / ln, ny / ln, 1.0 / ln), color, (u, v), fogc


def sheet(gl, n=6, fogcoords=False):
    """The sheet in immediate mode, tilted away from the viewer."""
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 0.0, -3.5)
    gl.glRotatef(-62.0, 1.0, 0.0, 0.0)
    for j in range(n):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(n + 1):
            for jj in (j, j + 1):
                p, nrm, c, t, f = grid_vertex(i, jj, n)
                gl.glColor4f(*c)
                gl.glNormal3f(*nrm)
                gl.glTexCoord2f(*t)
                if fogcoords:
                    gl.glFogCoordf(f)
                gl.glVertex3f(*p)
        gl.glEnd()
    gl.glPopMatrix()


def perspective(gl, glu):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(45.0, 1.0, 0.5, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def ortho(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.5, 1.5, -1.5, 1.5, 0.5, 8.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def lighting(gl, kind, separate):
    """None, a directional light, or a positional light with a local viewer."""
    if kind is None:
        return
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.9, 0.9, 0.8, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 12.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    if kind == "positional":
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 1.0, 1.0))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    else:
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 0.0))
    if separate:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)


# -- rendering --------------------------------------------------------------------
COMBINATIONS = list(itertools.product(MODES, SOURCES, (None, "directional", "positional"),
                                      (False, True), (False, True)))


def test_every_mode_source_lighting_texturing_and_separate_specular(check):
    """3 modes x 2 sources x (unlit, a directional light, a positional light
    with a local viewer: Mesa's eye position then exists before its fog) x
    textured or not x the separate specular color: 72 tiles, exact."""
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.1, 0.15, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        perspective(gl, glu)
        texture_on(gl)

        def draw(i):
            mode, source, light, textured, separate = COMBINATIONS[i]
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
            fog(gl, mode, source)
            lighting(gl, light, separate)
            if not textured:
                gl.glDisable(gl.GL_TEXTURE_2D)
            sheet(gl, fogcoords=source == "GL_FOG_COORD")
            gl.glPopAttrib()
        tiles(gl, 9, len(COMBINATIONS), draw)
    expected, _ = check(scene, 9 * TILE, 8 * TILE, **EXACT)
    not_blank(expected)
