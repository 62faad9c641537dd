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


def test_lines_points_and_unfilled_polygons(check):
    """Fogged lines and points, and polygons drawn as lines and points, some
    crossing the near plane (Mesa's clipper interpolates the fog coordinate
    with the colors), flat and smooth, from the depth and from glFogCoord."""
    cases = list(itertools.product(("lines", "points", "GL_LINE", "GL_POINT"), SOURCES,
                                   ("GL_SMOOTH", "GL_FLAT"), ("GL_LINEAR", "GL_EXP2")))

    def scene(gl, glu):
        gl.glClearColor(0.05, 0.05, 0.05, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        perspective(gl, glu)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(45.0, 1.0, 2.4, 20.0)  # (the sheet's near edge is clipped)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glPointSize(2.0)

        def draw(i):
            kind, source, shade, mode = cases[i]
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
            fog(gl, mode, source, density=0.3)
            gl.glShadeModel(getattr(gl, shade))
            if kind.startswith("GL_"):
                gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, kind))
                sheet(gl, n=5, fogcoords=source == "GL_FOG_COORD")
            else:
                prim = gl.GL_LINE_STRIP if kind == "lines" else gl.GL_POINTS
                gl.glPushMatrix()
                gl.glTranslatef(0.0, 0.0, -3.5)
                gl.glRotatef(-62.0, 1.0, 0.0, 0.0)
                for j in range(0, 7, 2):
                    gl.glBegin(prim)
                    for k in range(7):
                        p, _, c, _, f = grid_vertex(k, j, 6)
                        gl.glColor4f(*c)
                        gl.glFogCoordf(f)
                        gl.glVertex3f(*p)
                    gl.glEnd()
                gl.glPopMatrix()
            gl.glPopAttrib()
        tiles(gl, 8, len(cases), draw)
    expected, _ = check(scene, 8 * TILE, 4 * TILE, **EXACT)
    not_blank(expected)


def test_orthographic_and_the_nv_distance_modes(check):
    """An orthographic projection (the eye z is then no depth), and
    GL_FOG_DISTANCE_MODE_NV's three modes (llvmpipe exposes NV_fog_distance),
    lit by a positional light and unlit."""
    cases = list(itertools.product(("GL_EYE_PLANE_ABSOLUTE_NV", "GL_EYE_PLANE",
                                    "GL_EYE_RADIAL_NV"), MODES, (None, "positional"),
                                   ("ortho", "perspective")))

    def scene(gl, glu):
        from OpenGL.GL.NV import fog_distance as nv  # (the enums only)
        gl.glClearColor(0.1, 0.1, 0.15, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)

        def draw(i):
            distance, mode, light, projection = cases[i]
            if projection == "ortho":
                ortho(gl)
            else:
                perspective(gl, glu)
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
            fog(gl, mode, start=0.5, end=6.0, density=0.3)
            gl.glFogi(nv.GL_FOG_DISTANCE_MODE_NV, getattr(nv, distance))
            if distance == "GL_EYE_PLANE":
                gl.glFogf(gl.GL_FOG_START, -6.0)  # (the signed eye z is negative)
                gl.glFogf(gl.GL_FOG_END, -0.5)
            lighting(gl, light, False)
            sheet(gl)
            gl.glPopAttrib()
        tiles(gl, 9, len(cases), draw)
    expected, _ = check(scene, 9 * TILE, 4 * TILE, **EXACT)
    not_blank(expected)


FOG_COORDS = np.array([grid_vertex(i, j, 6)[4] for j in range(7) for i in range(7)], np.float32)


def _grid_arrays(gl, fog_type="GL_FLOAT"):
    verts = np.array([grid_vertex(i, j, 6)[0] for j in range(7) for i in range(7)], np.float32)
    colors = np.array([grid_vertex(i, j, 6)[2] for j in range(7) for i in range(7)], np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, colors)
    gl.glEnableClientState(gl.GL_FOG_COORD_ARRAY)
    coords = FOG_COORDS.astype(np.float64 if fog_type == "GL_DOUBLE" else np.float32)
    gl.glFogCoordPointer(getattr(gl, fog_type), 0, coords)
    indices = np.array([[j * 7 + i, j * 7 + i + 1, (j + 1) * 7 + i + 1, (j + 1) * 7 + i]
                        for j in range(6) for i in range(6)], np.uint32).reshape(-1)
    return verts, colors, coords, indices


def test_fog_coordinate_arrays_and_lists(check):
    """GL_FOG_COORD_ARRAY (GLfloat and GLdouble) through glDrawElements,
    glDrawArrays, glArrayElement and arrays compiled into a list; glFogCoord
    per vertex in a list (replayed) and once before the vertices (a
    prebuilt chunk); glFog itself compiled; the current fog coordinate kept
    after a list and across glPushAttrib(GL_CURRENT_BIT)."""
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.1, 0.15, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        perspective(gl, glu)
        fog(gl, "GL_LINEAR", "GL_FOG_COORD", start=0.0, end=5.0)
        gl.glTranslatef(0.0, 0.0, -3.5)
        gl.glRotatef(-62.0, 1.0, 0.0, 0.0)
        keep = []

        def draw(i):
            if i in (0, 1):
                keep.append(_grid_arrays(gl, ("GL_FLOAT", "GL_DOUBLE")[i]))
                gl.glDrawElements(gl.GL_QUADS, len(keep[-1][3]), gl.GL_UNSIGNED_INT, keep[-1][3])
            elif i == 2:
                keep.append(_grid_arrays(gl))
                gl.glDrawArrays(gl.GL_POINTS, 0, 49)
                gl.glBegin(gl.GL_TRIANGLE_STRIP)
                for k in range(7):
                    gl.glArrayElement(k)
                    gl.glArrayElement(k + 7)
                gl.glEnd()
            elif i == 3:
                keep.append(_grid_arrays(gl))
                lst = gl.glGenLists(1)
                gl.glNewList(lst, gl.GL_COMPILE)
                gl.glDrawElements(gl.GL_QUADS, len(keep[-1][3]), gl.GL_UNSIGNED_INT, keep[-1][3])
                gl.glEndList()
                gl.glDisableClientState(gl.GL_FOG_COORD_ARRAY)
                gl.glCallList(lst)
            elif i == 4:
                lst = gl.glGenLists(1)
                gl.glNewList(lst, gl.GL_COMPILE)
                gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP)
                gl.glFogf(gl.GL_FOG_DENSITY, 0.4)
                gl.glFogfv(gl.GL_FOG_COLOR, (0.9, 0.5, 0.3, 1.0))
                gl.glBegin(gl.GL_QUAD_STRIP)
                for k in range(7):
                    for j in (2, 3):
                        p, _, c, _, f = grid_vertex(k, j, 6)
                        gl.glColor4f(*c)
                        gl.glFogCoordf(f)
                        gl.glVertex3f(*p)
                gl.glEnd()
                gl.glEndList()
                gl.glPushAttrib(gl.GL_FOG_BIT)
                gl.glCallList(lst)
                gl.glPopAttrib()
            elif i == 5:
                lst = gl.glGenLists(1)
                gl.glNewList(lst, gl.GL_COMPILE_AND_EXECUTE)
                gl.glFogCoordfv([2.5])
                gl.glBegin(gl.GL_QUADS)
                for k in range(6):
                    for a, b in ((k, 1), (k + 1, 1), (k + 1, 4), (k, 4)):
                        p, _, c, _, _ = grid_vertex(a, b, 6)
                        gl.glColor4f(*c)
                        gl.glVertex3f(*p)
                gl.glEnd()
                gl.glEndList()
                gl.glTranslatef(0.0, 0.0, 0.3)
                gl.glCallList(lst)
            elif i == 6:
                gl.glFogCoordd(4.0)
                gl.glPushAttrib(gl.GL_CURRENT_BIT)
                gl.glFogCoordf(0.5)
                gl.glPopAttrib()  # (4.0 again)
                gl.glBegin(gl.GL_TRIANGLES)
                for k in (0, 6, 48, 0, 48, 42):
                    p, _, c, _, _ = grid_vertex(k % 7, k // 7, 6)
                    gl.glColor4f(*c)
                    gl.glVertex3f(*p)
                gl.glEnd()
            gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
            gl.glDisableClientState(gl.GL_COLOR_ARRAY)
            gl.glDisableClientState(gl.GL_FOG_COORD_ARRAY)
        tiles(gl, 4, 7, draw)
    expected, _ = check(scene, 4 * TILE, 2 * TILE, **EXACT)
    not_blank(expected)


def test_bitmaps_are_fogged_at_distance_zero(check):
    """Mesa draws glBitmap through a pass-through vertex shader with no fog
    coordinate: its fragments take fog coordinate 0 (not the raster
    distance), whatever the raster position's depth; LINEAR with a start
    below 0 shows it, EXP leaves the color.  (glFlush before each glFog:
    Mesa's bitmap cache draws a cached bitmap with the fog state of its
    flush, which glFog does not cause; fixedfunc fogs each bitmap with the
    state of its glBitmap, as GL says.)"""
    def scene(gl, glu):
        gl.glClearColor(0.0, 0.0, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        perspective(gl, glu)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        bits = bytes([0xF0, 0x3C, 0xFF, 0x81] * 2)
        for k, (mode, start, end) in enumerate((("GL_LINEAR", -1.0, 0.5), ("GL_LINEAR", 0.0, 2.0),
                                                ("GL_LINEAR", 5.0, 1.0), ("GL_EXP", 0.0, 1.0))):
            gl.glFlush()
            fog(gl, mode, start=start, end=end, color=(0.0, 0.3, 1.0, 1.0))
            gl.glColor3f(1.0, 0.8, 0.0)
            for z in (-1.0, -4.0):
                gl.glRasterPos3f(-0.3 + 0.3 * k * -z / 4, 0.2 * z / 4, z)
                gl.glBitmap(8, 8, 0, 0, 0, 0, bits)
        gl.glFlush()
        gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
        gl.glFogCoordf(3.0)
        gl.glRasterPos3f(0.0, -0.3, -2.0)
        gl.glBitmap(8, 8, 0, 0, 0, 0, bits)
    expected, _ = check(scene, 48, 48, **EXACT)
    colors = np.unique(expected.reshape(-1, 4), axis=0)
    assert len(colors) >= 4, colors


# -- state: queries, errors, attribute stack, lists -----------------------------------
FOG_PNAMES = ("GL_FOG", "GL_FOG_MODE", "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END",
              "GL_FOG_INDEX", "GL_FOG_COLOR", "GL_FOG_COORD_SRC", "GL_FOG_HINT",
              "GL_CURRENT_FOG_COORD", "GL_FOG_COORD_ARRAY", "GL_FOG_COORD_ARRAY_TYPE",
              "GL_FOG_COORD_ARRAY_STRIDE")
GL_FOG_DISTANCE_MODE_NV = 0x855A


def fog_values(gl):
    """Every fog value through the four glGet forms, and glIsEnabled."""
    out = []
    for name in FOG_PNAMES + (GL_FOG_DISTANCE_MODE_NV,):
        pname = getattr(gl, name) if isinstance(name, str) else name
        for get in (gl.glGetBooleanv, gl.glGetIntegerv, gl.glGetFloatv, gl.glGetDoublev):
            v = np.asarray(get(pname))
            out.append((name, get.__name__, str(v.dtype), v.shape, v.tolist()))
    out.append(("enabled", int(gl.glIsEnabled(gl.GL_FOG))))
    return out


def _calls(gl, steps):
    """Each step's outcome (None, or the GLError's code), then the values."""
    out = []
    for step in steps:
        try:
            step(gl)
            out.append(None)
        except gl.GLError as e:
            out.append(int(e.err))
    return out, fog_values(gl)


def _compare(steps, backend):
    expected = testing.run_mesa(lambda gl, glu: _calls(gl, steps))
    actual = testing.run_fixedfunc(lambda gl, glu: _calls(gl, steps), backend)
    assert expected[0] == actual[0]
    for e, a in zip(expected[1], actual[1]):
        assert e == a, (e, a)
    return expected


def test_defaults_and_every_value_read_back(backend):
    _compare([], backend)
    steps = [
        lambda gl: gl.glEnable(gl.GL_FOG),
        lambda gl: gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR),
        lambda gl: gl.glFogf(gl.GL_FOG_DENSITY, 0.3),
        lambda gl: gl.glFogf(gl.GL_FOG_START, -2.5),
        lambda gl: gl.glFogf(gl.GL_FOG_END, 1e30),
        lambda gl: gl.glFogf(gl.GL_FOG_INDEX, 3.7),
        lambda gl: gl.glFogfv(gl.GL_FOG_COLOR, (2.0, -1.0, 0.3, 0.7)),  # (read back clamped)
        lambda gl: gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD),
        lambda gl: gl.glFogi(GL_FOG_DISTANCE_MODE_NV, gl.GL_EYE_PLANE),
        lambda gl: gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST),
        lambda gl: gl.glFogCoordf(2.5),
        lambda gl: gl.glFogCoordPointer(gl.GL_DOUBLE, 24, np.zeros(9)),
        lambda gl: gl.glEnableClientState(gl.GL_FOG_COORD_ARRAY),
    ]
    _compare(steps, backend)

    def client_stack(gl):  # (glPushClientAttrib keeps the fog coordinate array)
        gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
        gl.glDisableClientState(gl.GL_FOG_COORD_ARRAY)
        gl.glFogCoordPointer(gl.GL_FLOAT, 4, np.zeros(3, np.float32))
        gl.glPopClientAttrib()
    _compare(steps + [client_stack, lambda gl: gl.glInterleavedArrays(
        gl.GL_C3F_V3F, 0, np.zeros(12, np.float32))], backend)


@pytest.mark.parametrize("form", ["f", "i", "fv", "iv"])
def test_each_call_form(backend, form):
    """glFogf/i/fv/iv for every pname (glFogiv's color through INT_TO_FLOAT,
    glFogf(GL_FOG_COLOR) setting red only, as Mesa pads with zeros)."""
    def call(pname, value):
        def step(gl):
            p = getattr(gl, pname) if isinstance(pname, str) else pname
            v = getattr(gl, value) if isinstance(value, str) else value
            if form == "f":
                gl.glFogf(p, float(v[0] if isinstance(v, tuple) else v))
            elif form == "i":
                gl.glFogi(p, int(v[0] if isinstance(v, tuple) else v))
            elif form == "fv":
                gl.glFogfv(p, v if isinstance(v, tuple) else (float(v),))
            else:
                gl.glFogiv(p, [int(x) for x in v] if isinstance(v, tuple) else [int(v)])
        return step
    steps = [call("GL_FOG_MODE", "GL_EXP2"), call("GL_FOG_DENSITY", 2), call("GL_FOG_START", 3),
             call("GL_FOG_END", 7), call("GL_FOG_INDEX", 5),
             call("GL_FOG_COLOR", (0.25, 0.5, 1, 0) if form in ("f", "fv")
                  else (2 ** 30, -2 ** 31, 2 ** 31 - 1, 12345)),
             call("GL_FOG_COORD_SRC", "GL_FOG_COORD"), call(GL_FOG_DISTANCE_MODE_NV, 0x855B)]
    _compare(steps, backend)


def test_integer_colors_round_as_mesas(backend):
    """INT_TO_FLOAT forms 2.0F * I + 1.0F in GLfloat: past 2^23 the sum
    rounds before the double product (fuzz seed 6023: 10737418 is
    0.004999999888 in Mesa, not 0.005000000354).  The same macro converts
    glTexEnviv's and glTexParameteriv's colors."""
    big = [10737418, 1254130449, 16777217, 2 ** 31 - 1]

    def run(gl, glu):
        gl.glFogiv(gl.GL_FOG_COLOR, big)
        gl.glTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, big)
        gl.glTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, big)
        return [np.asarray(v).tolist() for v in (
            gl.glGetFloatv(gl.GL_FOG_COLOR),
            gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR),
            gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR))]
    expected = testing.run_mesa(run)
    assert expected[0][0] == float(np.float32(0.0049999999))  # (the rounded sum shows)
    assert testing.run_fixedfunc(run, backend) == expected


def test_errors_change_nothing(backend):
    """Mesa's fog.c: a bad mode, source or distance mode and an unknown pname
    are GL_INVALID_ENUM, a negative density GL_INVALID_VALUE; inside
    glBegin/glEnd GL_INVALID_OPERATION; glFogCoordPointer's type and stride."""
    def inside(gl):
        gl.glBegin(gl.GL_POINTS)
        try:
            gl.glFogf(gl.GL_FOG_START, 4.0)
        finally:
            gl.glEnd()
    steps = [
        lambda gl: gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINE),
        lambda gl: gl.glFogf(gl.GL_FOG_MODE, 2048.5),  # (truncated to GL_EXP: accepted)
        lambda gl: gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR),
        lambda gl: gl.glFogf(gl.GL_FOG_DENSITY, -0.5),
        lambda gl: gl.glFogf(gl.GL_FOG_DENSITY, 0.0),
        lambda gl: gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_LINEAR),
        lambda gl: gl.glFogi(GL_FOG_DISTANCE_MODE_NV, gl.GL_FOG_COORD),
        lambda gl: gl.glFogi(gl.GL_FOG_COORD_ARRAY, 1),
        lambda gl: gl.glFogiv(0x1234, [1]),
        inside,
        lambda gl: gl.glFogCoordPointer(gl.GL_INT, 0, np.zeros(4, np.int32)),
        lambda gl: gl.glFogCoordPointer(gl.GL_FLOAT, -4, np.zeros(4, np.float32)),
        lambda gl: gl.glFogCoordPointer(gl.GL_FLOAT, 8, np.zeros(4, np.float32)),
    ]
    _compare(steps, backend)


def test_push_pop_attrib(backend):
    """glPopAttrib(GL_FOG_BIT) sets back the enable, color, density, start,
    end, index and mode, and, as Mesa's attrib.c, not the coordinate source or
    the distance mode; GL_ENABLE_BIT keeps GL_FOG; GL_CURRENT_BIT the fog
    coordinate; GL_HINT_BIT the fog hint.  (The fog coordinate is set only
    with GL_CURRENT_BIT alone: where another group's pop changes state after
    the current values are restored, Mesa's vbo_exec copies its own current
    values back over them, for every attribute; fixedfunc does not model that
    for any, see the report.)"""
    def change(gl, current):
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP2)
        gl.glFogf(gl.GL_FOG_DENSITY, 0.125)
        gl.glFogf(gl.GL_FOG_START, 2.0)
        gl.glFogf(gl.GL_FOG_END, 9.0)
        gl.glFogf(gl.GL_FOG_INDEX, 4.0)
        gl.glFogfv(gl.GL_FOG_COLOR, (0.1, 0.2, 0.3, 0.4))
        gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
        gl.glFogi(GL_FOG_DISTANCE_MODE_NV, 0x855B)
        if current:
            gl.glFogCoordf(7.0)
        gl.glHint(gl.GL_FOG_HINT, gl.GL_FASTEST)

    def bits(mask):
        def step(gl):
            gl.glPushAttrib(mask(gl))
            change(gl, mask(gl) != gl.GL_ALL_ATTRIB_BITS)
            gl.glPopAttrib()
        return step
    for mask in (lambda gl: gl.GL_FOG_BIT, lambda gl: gl.GL_ENABLE_BIT,
                 lambda gl: gl.GL_CURRENT_BIT, lambda gl: gl.GL_HINT_BIT,
                 lambda gl: gl.GL_ALL_ATTRIB_BITS):
        _compare([lambda gl: gl.glFogfv(gl.GL_FOG_COLOR, (1.0, 0.5, 0.0, 1.0)), bits(mask)],
                 backend)


def test_display_lists_compile_fog(backend):
    """glFog is compiled (GL_COMPILE changes nothing until glCallList;
    GL_COMPILE_AND_EXECUTE at once), its errors raised when the list runs;
    glFogCoord in a list sets the current fog coordinate when it runs."""
    def compile_only(gl):
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
        gl.glFogf(gl.GL_FOG_START, 0.1)  # (a double rounded to GLfloat, as save_Fogfv)
        gl.glFogfv(gl.GL_FOG_COLOR, (0.3, 0.6, 0.9, 1.0))
        gl.glFogCoordd(0.7)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINE)  # (its error is the list's, when called)
        gl.glEndList()
        values = fog_values(gl)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP2)
        return values

    def execute(gl):
        gl.glNewList(2, gl.GL_COMPILE_AND_EXECUTE)
        gl.glFogf(gl.GL_FOG_END, 12.0)
        gl.glFogiv(gl.GL_FOG_COLOR, [2 ** 30, 0, 2 ** 31 - 1, 2 ** 31 - 1])
        gl.glEndList()
        gl.glFogf(gl.GL_FOG_END, 3.0)
    steps = [lambda gl: compile_only(gl), lambda gl: gl.glCallList(1), execute,
             lambda gl: gl.glCallList(2)]
    _compare(steps, backend)


FOG_VS = """#version 120
void main() {
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    gl_FogFragCoord = abs(eye.z);
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
"""
FOG_FS = """#version 120
void main() {
    float f = clamp((gl_Fog.end - gl_FogFragCoord) * gl_Fog.scale, 0.0, 1.0);
    float e = exp(-gl_Fog.density * gl_FogFragCoord);
    gl_FragColor = vec4(mix(gl_Fog.color.rgb, gl_Color.rgb, f), e);
}
"""


def test_a_glsl_program_reads_gl_fog(check):
    """A user program's gl_Fog is glFog's state (prog_statevars.c: the color
    clamped, scale 1/(end - start)), and gl_FogFragCoord carries its value."""
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.1, 0.15, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        perspective(gl, glu)
        fog(gl, "GL_LINEAR", color=(1.5, 0.6, -0.2, 1.0), density=0.3, start=2.0, end=5.0)
        prog = gl.glCreateProgram()
        for kind, text in ((gl.GL_VERTEX_SHADER, FOG_VS), (gl.GL_FRAGMENT_SHADER, FOG_FS)):
            sh = gl.glCreateShader(kind)
            gl.glShaderSource(sh, text)
            gl.glCompileShader(sh)
            gl.glAttachShader(prog, sh)
        gl.glLinkProgram(prog)
        gl.glUseProgram(prog)
        sheet(gl)
        gl.glFogf(gl.GL_FOG_END, 4.0)
        gl.glTranslatef(0.6, 0.4, -1.0)
        sheet(gl)
        gl.glUseProgram(0)
    expected, _ = check(scene, 48, 48, **EXACT)
    not_blank(expected)


COORD_VS = """#version 120
void main() {
    gl_FogFragCoord = gl_FogCoord;
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
"""


def test_a_glsl_program_reads_gl_fog_coord(check):
    """gl_FogCoord is the fog coordinate attribute: glFogCoord per vertex,
    its current value, and the fog coordinate array."""
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.1, 0.15, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        perspective(gl, glu)
        fog(gl, "GL_LINEAR", start=0.0, end=5.0)
        prog = gl.glCreateProgram()
        for kind, text in ((gl.GL_VERTEX_SHADER, COORD_VS), (gl.GL_FRAGMENT_SHADER, FOG_FS)):
            sh = gl.glCreateShader(kind)
            gl.glShaderSource(sh, text)
            gl.glCompileShader(sh)
            gl.glAttachShader(prog, sh)
        gl.glLinkProgram(prog)
        gl.glUseProgram(prog)
        sheet(gl, fogcoords=True)
        gl.glFogCoordf(3.0)
        gl.glTranslatef(0.5, 0.5, -1.0)
        sheet(gl)
        gl.glLoadIdentity()
        gl.glTranslatef(-0.4, 0.0, -5.0)
        gl.glRotatef(-40.0, 1.0, 0.0, 0.0)
        keep = _grid_arrays(gl)
        gl.glDrawElements(gl.GL_QUADS, len(keep[3]), gl.GL_UNSIGNED_INT, keep[3])
        gl.glUseProgram(0)
    expected, _ = check(scene, 48, 48, **EXACT)
    not_blank(expected)


def test_one_batch_of_many_matrices_and_textures(check):
    """Sixty small quads at increasing depths, each under its own modelview
    and binding one of three textures: one batch of matrix and texture slots
    (renderer.py), the eye z taken from each slot's modelview row."""
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.1, 0.15, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        perspective(gl, glu)
        names = gl.glGenTextures(3)
        for k, name in enumerate(names):
            gl.glBindTexture(gl.GL_TEXTURE_2D, name)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, texels(seed=k))
            for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
                gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        fog(gl, "GL_EXP", density=0.3)
        for k in range(60):
            gl.glBindTexture(gl.GL_TEXTURE_2D, names[k % 3])
            gl.glPushMatrix()
            gl.glTranslatef(-1.5 + 0.3 * (k % 10), -1.0 + (k // 10) / 3.0, -2.0 - 0.2 * k)
            gl.glRotatef(k * 7.0, 0.0, 0.0, 1.0)
            gl.glScalef(0.3, 0.3, 1.0)
            gl.glBegin(gl.GL_QUADS)
            for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
                gl.glTexCoord2f(s, t)
                gl.glVertex2f(2 * s - 1, 2 * t - 1)
            gl.glEnd()
            gl.glPopMatrix()
    expected, _ = check(scene, 96, 96, **EXACT)
    not_blank(expected)
