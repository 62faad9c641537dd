"""GL_COLOR_SUM and the secondary color (GL 1.4 / EXT_secondary_color) against Mesa (issue 11).

glSecondaryColor* in immediate mode (per vertex and once before glBegin),
GL_SECONDARY_COLOR_ARRAY through glDrawArrays/glDrawElements/glArrayElement,
display lists (compiled, compiled and executed, prebuilt and replayed), the
sum after GL_MODULATE/GL_REPLACE/GL_DECAL texturing and before fog, flat and
smooth shading, under a perspective (where a constant secondary color and an
interpolated one can differ in the last bit), lighting on and off with and
without GL_SEPARATE_SPECULAR_COLOR, two-sided lighting, lines, points and
unfilled polygons, GLSL's gl_SecondaryColor; the queries, errors and
attribute stacks.  Frames are compared exactly on both backends; a frame is
a grid of tiles, one viewport each.
"""
import ctypes
import itertools
import math

import numpy as np
import pytest

from fixedfunc import testing
from test_deviations import _matches_reference

EXACT = dict(max_off_fraction=0.0, off_threshold=0)
TILE = 24


def not_blank(frame, least=8):
    colors = np.unique(frame.reshape(-1, 4), axis=0)
    assert len(colors) > least, len(colors)


def tiles(gl, columns, count, draw):
    for i in range(count):
        gl.glViewport((i % columns) * TILE, (i // columns) * TILE, TILE, TILE)
        draw(i)


def perspective(gl, glu):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(45.0, 1.0, 0.5, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def texture_on(gl, env="GL_MODULATE"):
    a = np.random.RandomState(5).randint(0, 256, (8, 8, 4)).astype(np.uint8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    a.tobytes())
    for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, env))
    gl.glEnable(gl.GL_TEXTURE_2D)


def vertex(i, j, n):
    """A wavy sheet's vertex: position, normal, color, secondary color, texcoord."""
    u, v = i / n, j / n
    x, y = 2.4 * u - 1.2, 2.4 * v - 1.2
    z = 0.35 * math.sin(3.1 * u + 1.3 * v)
    c = math.cos(3.1 * u + 1.3 * v)
    nx, ny = -0.35 * 3.1 / 2.4 * c, -0.35 * 1.3 / 2.4 * c
    ln = math.sqrt(nx * nx + ny * ny + 1.0)
    color = (0.15 + 0.5 * u, 0.6 - 0.4 * v, 0.2 + 0.3 * u * v, 0.4 + 0.6 * v)
    # (beyond [0, 1] in places: clamped before the sum)
    secondary = (0.9 - 0.8 * v, -0.3 + 1.4 * u * v, 0.1 + 0.45 * u, 0.25)
    return (x, y, z), (nx / ln, ny / ln, 1.0 / ln), color, secondary, (u, v)


def place(gl):
    gl.glTranslatef(0.0, 0.0, -3.5)
    gl.glRotatef(-58.0, 1.0, 0.0, 0.0)


def sheet(gl, n=5, secondary="vertex", rows=None, mode=None):
    """The sheet in immediate mode: its secondary color per vertex, set once
    before each glBegin ("before"), or never ("none")."""
    gl.glPushMatrix()
    place(gl)
    for j in rows if rows is not None else range(n):
        if secondary == "before":
            gl.glSecondaryColor3f(*vertex(0, j, n)[3][:3])
        gl.glBegin(gl.GL_QUAD_STRIP if mode is None else mode)
        for i in range(n + 1):
            for jj in (j, j + 1):
                p, nrm, c, s, t = vertex(i, jj, n)
                gl.glColor4f(*c)
                if secondary == "vertex":
                    gl.glSecondaryColor3f(*s[:3])
                gl.glNormal3f(*nrm)
                gl.glTexCoord2f(*t)
                gl.glVertex3f(*p)
        gl.glEnd()
    gl.glPopMatrix()


def fog_on(gl):
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.3, 0.5, 0.9, 1.0))
    gl.glFogf(gl.GL_FOG_START, 1.5)
    gl.glFogf(gl.GL_FOG_END, 6.0)


def clear(gl):
    gl.glClearColor(0.1, 0.1, 0.15, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


# -- rendering ---------------------------------------------------------------------
UNLIT = list(itertools.product((None, "GL_MODULATE", "GL_REPLACE", "GL_DECAL"),
                               ("GL_SMOOTH", "GL_FLAT"), (False, True), ("vertex", "before")))


def test_unlit_sum_after_texturing_before_fog(check):
    """Unlit: the clamped secondary RGB is added after each texture
    environment (its alpha ignored) and before fog, flat from the provoking
    vertex or smooth; a secondary color set before glBegin is Mesa's
    constant.  The last tiles: GL_COLOR_SUM off (nothing added), and the sum
    of the default secondary color (0, 0, 0)."""
    def scene(gl, glu):
        clear(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        perspective(gl, glu)

        def draw(i):
            # (set each time: Mesa's glPopAttrib does not restore GL_COLOR_SUM,
            # see test_pop_attrib_restores_color_sum)
            gl.glDisable(gl.GL_COLOR_SUM)
            if i == len(UNLIT) + 1:
                gl.glSecondaryColor3f(0.0, 0.0, 0.0)
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
            if i < len(UNLIT):
                env, shade, fog, kind = UNLIT[i]
                gl.glEnable(gl.GL_COLOR_SUM)
                if env is not None:
                    texture_on(gl, env)
                gl.glShadeModel(getattr(gl, shade))
                if fog:
                    fog_on(gl)
                sheet(gl, secondary=kind)
            elif i == len(UNLIT):
                sheet(gl)  # (GL_COLOR_SUM off)
            else:
                gl.glEnable(gl.GL_COLOR_SUM)
                sheet(gl, secondary="none")
            gl.glPopAttrib()
        tiles(gl, 9, len(UNLIT) + 2, draw)
    expected, _ = check(scene, 9 * TILE, 4 * TILE, **EXACT)
    not_blank(expected)


LIT = list(itertools.product((False, True), (False, True), (False, True), (False, True)))


def test_lighting_separate_specular_and_two_sides(check):
    """Lit, GL_COLOR_SUM adds nothing of glSecondaryColor: with
    GL_SINGLE_COLOR Mesa's lighting writes no secondary color (0 is added),
    with GL_SEPARATE_SPECULAR_COLOR the specular sum is the secondary color;
    two-sided lighting picks each face's; textured or not."""
    def scene(gl, glu):
        clear(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        perspective(gl, glu)

        def draw(i):
            color_sum, separate, two_side, textured = LIT[i]
            gl.glDisable(gl.GL_COLOR_SUM)  # (Mesa's glPopAttrib leaves it)
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
            if color_sum:
                gl.glEnable(gl.GL_COLOR_SUM)
            if textured:
                texture_on(gl)
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
            gl.glEnable(gl.GL_COLOR_MATERIAL)
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.4, 1.0, 0.6, 0.0))
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.9, 0.8, 0.7, 1.0))
            gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 9.0)
            if separate:
                gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
            if two_side:
                gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
                gl.glMaterialfv(gl.GL_BACK, gl.GL_SPECULAR, (0.2, 0.9, 0.3, 1.0))
                gl.glFrontFace(gl.GL_CW)  # (the sheet shows its back)
            sheet(gl)
            gl.glPopAttrib()
        tiles(gl, 8, len(LIT), draw)
    expected, _ = check(scene, 8 * TILE, 2 * TILE, **EXACT)
    not_blank(expected)


PRIMITIVES = list(itertools.product(("lines", "points", "GL_LINE", "GL_POINT", "back",
                                     "GL_LINE before"), ("GL_SMOOTH", "GL_FLAT")))


def test_lines_points_unfilled_and_back_faces(check):
    """The secondary color on lines and points, on polygons outlined by
    glPolygonMode (some crossing the near plane: the clipper interpolates it
    with the primary color), and on back faces with two-sided lighting on
    but lighting off (no two-sided color then)."""
    def scene(gl, glu):
        clear(gl)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(45.0, 1.0, 2.4, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glPointSize(2.0)

        def draw(i):
            kind, shade = PRIMITIVES[i]
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
            gl.glEnable(gl.GL_COLOR_SUM)
            gl.glShadeModel(getattr(gl, shade))
            if kind.startswith("GL_"):  # (the current secondary color too: flat, clipped)
                gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, kind.split()[0]))
                sheet(gl, secondary="before" if kind.endswith("before") else "vertex")
            elif kind == "back":
                gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
                gl.glFrontFace(gl.GL_CW)
                sheet(gl)
            else:
                mode = gl.GL_LINE_STRIP if kind == "lines" else gl.GL_POINTS
                sheet(gl, rows=(0, 2, 4), mode=mode)
            gl.glPopAttrib()
        tiles(gl, 6, len(PRIMITIVES), draw)
    expected, _ = check(scene, 6 * TILE, 2 * TILE, **EXACT)
    not_blank(expected)


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("secondary", ["vertex", "before"])
def test_stippled_lines(check, shade, secondary):
    """Stippled lines' pieces carry the secondary color, per vertex or the
    current value.  (One draw a frame: a second stippled draw starts its
    counter where fixedfunc and Mesa differ today, with or without a
    secondary color.)"""
    def scene(gl, glu):
        clear(gl)
        perspective(gl, glu)
        gl.glEnable(gl.GL_COLOR_SUM)
        gl.glShadeModel(getattr(gl, shade))
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x33F7)
        sheet(gl, rows=(0, 2, 4), mode=gl.GL_LINE_STRIP, secondary=secondary)
    expected, _ = check(scene, TILE, TILE, **EXACT)
    not_blank(expected, 4)


def _grid(n=5):
    verts = np.array([vertex(i, j, n)[0] for j in range(n + 1) for i in range(n + 1)], np.float32)
    colors = np.array([vertex(i, j, n)[2] for j in range(n + 1) for i in range(n + 1)], np.float32)
    second = np.array([vertex(i, j, n)[3] for j in range(n + 1) for i in range(n + 1)], np.float32)
    quads = np.array([[j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1,
                       (j + 1) * (n + 1) + i] for j in range(n) for i in range(n)], np.uint32)
    return verts, colors, second, quads.reshape(-1)


def _arrays(gl, kind="float3"):
    verts, colors, second, quads = _grid()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, colors)
    gl.glEnableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
    if kind == "float3":
        data = np.ascontiguousarray(second[:, :3])
        gl.glSecondaryColorPointer(3, gl.GL_FLOAT, 0, data)
    elif kind == "ubyte4":  # (the alpha read and ignored)
        data = (np.clip(second, 0, 1) * 255).astype(np.uint8)
        gl.glSecondaryColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, data)
    elif kind == "bgra":  # (ARB_vertex_array_bgra: both colors' bytes in B, G, R, A order)
        data = (np.clip(second, 0, 1) * 255).astype(np.uint8)[:, [2, 1, 0, 3]].copy()
        gl.glSecondaryColorPointer(gl.GL_BGRA, gl.GL_UNSIGNED_BYTE, 0, data)
        bgra = (colors * 255).astype(np.uint8)[:, [2, 1, 0, 3]].copy()
        gl.glColorPointer(gl.GL_BGRA, gl.GL_UNSIGNED_BYTE, 0, bgra)
        data = (data, bgra)
    else:  # doubles, interleaved with a stride
        data = np.hstack([second[:, :3], np.ones((len(second), 1), np.float32)]).astype(np.float64)
        gl.glSecondaryColorPointer(3, gl.GL_DOUBLE, 32, data)
    return verts, colors, data, quads


def test_arrays_and_display_lists(check):
    """GL_SECONDARY_COLOR_ARRAY (GLfloat, GLubyte with 4 components, GLdouble
    with a stride, GL_BGRA with a GL_BGRA color array) through glDrawElements, glDrawArrays, glArrayElement and
    arrays compiled into a list; the array disabled (the current value);
    glSecondaryColor per vertex in a GL_COMPILE list (prebuilt), once before
    glBegin in a list, and in a GL_COMPILE_AND_EXECUTE list; flat shading of
    an array; the current secondary color after a list and across
    glPushAttrib(GL_CURRENT_BIT)."""
    def scene(gl, glu):
        clear(gl)
        perspective(gl, glu)
        gl.glEnable(gl.GL_COLOR_SUM)
        place(gl)
        keep = []

        def draw(i):
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
            gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
            if i in (0, 1, 2, 11):
                keep.append(_arrays(gl, ("float3", "ubyte4", "double", "bgra")[min(i, 3)]))
                gl.glDrawElements(gl.GL_QUADS, len(keep[-1][3]), gl.GL_UNSIGNED_INT, keep[-1][3])
            elif i == 3:
                keep.append(_arrays(gl))
                gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 0, 12)
                gl.glBegin(gl.GL_QUAD_STRIP)
                for k in range(18, 24):
                    gl.glArrayElement(k)
                    gl.glArrayElement(k + 6)
                gl.glEnd()
            elif i == 4:
                keep.append(_arrays(gl))
                gl.glShadeModel(gl.GL_FLAT)
                gl.glDrawElements(gl.GL_QUADS, len(keep[-1][3]), gl.GL_UNSIGNED_INT, keep[-1][3])
            elif i == 5:
                keep.append(_arrays(gl))
                gl.glDisableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
                gl.glSecondaryColor3f(0.5, 0.1, 0.6)
                gl.glDrawElements(gl.GL_QUADS, len(keep[-1][3]), gl.GL_UNSIGNED_INT, keep[-1][3])
            elif i == 6:
                keep.append(_arrays(gl, "ubyte4"))
                lst = gl.glGenLists(1)
                gl.glNewList(lst, gl.GL_COMPILE)
                gl.glDrawElements(gl.GL_QUADS, len(keep[-1][3]), gl.GL_UNSIGNED_INT, keep[-1][3])
                gl.glEndList()
                gl.glDisableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
                gl.glCallList(lst)
            elif i == 7:
                lst = gl.glGenLists(1)
                gl.glNewList(lst, gl.GL_COMPILE)
                gl.glPushMatrix()
                gl.glLoadIdentity()
                sheet(gl)
                gl.glPopMatrix()
                gl.glEndList()
                gl.glPushMatrix()
                gl.glLoadIdentity()
                perspective(gl, glu)
                gl.glCallList(lst)
                gl.glPopMatrix()
            elif i == 8:
                lst = gl.glGenLists(1)
                gl.glNewList(lst, gl.GL_COMPILE)
                gl.glSecondaryColor3ub(200, 30, 90)
                gl.glBegin(gl.GL_QUADS)
                for a, b in ((0, 0), (5, 0), (5, 5), (0, 5)):
                    p, _, c, _, _ = vertex(a, b, 5)
                    gl.glColor4f(*c)
                    gl.glVertex3f(*p)
                gl.glEnd()
                gl.glEndList()
                gl.glCallList(lst)
            elif i == 9:
                lst = gl.glGenLists(1)
                gl.glNewList(lst, gl.GL_COMPILE_AND_EXECUTE)
                gl.glBegin(gl.GL_TRIANGLE_FAN)
                for a, b in ((2, 2), (0, 0), (5, 0), (5, 5), (0, 5), (0, 0)):
                    p, _, c, s, _ = vertex(a, b, 5)
                    gl.glColor4f(*c)
                    gl.glSecondaryColor3fv(s[:3])
                    gl.glVertex3f(*p)
                gl.glEnd()
                gl.glEndList()
            elif i == 10:
                gl.glSecondaryColor3us(60000, 20000, 40000)
                gl.glPushAttrib(gl.GL_CURRENT_BIT)
                gl.glSecondaryColor3f(0.0, 1.0, 0.0)
                gl.glPopAttrib()
                gl.glBegin(gl.GL_TRIANGLES)
                for k in (0, 5, 35, 0, 35, 30):
                    p, _, c, _, _ = vertex(k % 6, k // 6, 5)
                    gl.glColor4f(*c)
                    gl.glVertex3f(*p)
                gl.glEnd()
            gl.glPopClientAttrib()
            gl.glPopAttrib()
        tiles(gl, 6, 12, draw)
    expected, _ = check(scene, 6 * TILE, 2 * TILE, **EXACT)
    not_blank(expected)


SECONDARY_VS = """#version 120
void main() {
    gl_FrontColor = gl_Color * 0.5 + gl_SecondaryColor * 0.5;
    gl_FrontSecondaryColor = gl_SecondaryColor.bgra;
    gl_Position = ftransform();
}
"""
SECONDARY_FS = """#version 120
void main() {
    gl_FragColor = vec4(gl_SecondaryColor.rgb, 1.0) * 0.75 + gl_Color * 0.25;
}
"""


def test_glsl_reads_the_secondary_color(check):
    """A user vertex shader's gl_SecondaryColor is the attribute (per vertex,
    its current value, the array), with the fixed-function fragment stage or
    a user one; a fixed-function vertex stage hands the user fragment
    shader the secondary color GL_COLOR_SUM passes through.  The
    fixed-function fragment stage adds a user shader's
    gl_FrontSecondaryColor only under GL_COLOR_SUM or lit with the separate
    specular color, as Mesa's texenv_doing_secondary_color() (the last two
    tiles)."""
    def scene(gl, glu):
        clear(gl)
        perspective(gl, glu)

        def program(vs, fs):
            prog = gl.glCreateProgram()
            for kind, text in ((gl.GL_VERTEX_SHADER, vs), (gl.GL_FRAGMENT_SHADER, fs)):
                if text is None:
                    continue
                sh = gl.glCreateShader(kind)
                gl.glShaderSource(sh, text)
                gl.glCompileShader(sh)
                gl.glAttachShader(prog, sh)
            gl.glLinkProgram(prog)
            return prog

        progs = [program(SECONDARY_VS, None), program(SECONDARY_VS, SECONDARY_FS),
                 program(None, SECONDARY_FS)]
        keep = []

        def draw(i):
            prog, kind = divmod(i, 3) if i < 9 else (0, 0)
            gl.glDisable(gl.GL_COLOR_SUM)  # (Mesa's glPopAttrib leaves it)
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
            if i < 9:
                gl.glEnable(gl.GL_COLOR_SUM)
            elif i == 10:  # (lit with the separate specular color: summed)
                gl.glEnable(gl.GL_LIGHTING)
                gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
            gl.glUseProgram(progs[prog])
            if kind == 0:
                sheet(gl)
            elif kind == 1:
                gl.glSecondaryColor3f(0.2, 0.7, 0.4)
                sheet(gl, secondary="none")
            else:
                gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
                gl.glPushMatrix()
                place(gl)
                keep.append(_arrays(gl))
                gl.glDrawElements(gl.GL_QUADS, len(keep[-1][3]), gl.GL_UNSIGNED_INT, keep[-1][3])
                gl.glPopMatrix()
                gl.glPopClientAttrib()
            gl.glUseProgram(0)
            gl.glPopAttrib()
        tiles(gl, 3, 11, draw)
    expected, _ = check(scene, 3 * TILE, 4 * TILE, **EXACT)
    not_blank(expected)


# -- state: queries, errors, attribute stacks, lists ---------------------------------
PNAMES = ("GL_COLOR_SUM", "GL_CURRENT_SECONDARY_COLOR", "GL_SECONDARY_COLOR_ARRAY",
          "GL_SECONDARY_COLOR_ARRAY_SIZE", "GL_SECONDARY_COLOR_ARRAY_TYPE",
          "GL_SECONDARY_COLOR_ARRAY_STRIDE")


def values(gl):
    out = []
    for name in PNAMES:
        for get in (gl.glGetBooleanv, gl.glGetIntegerv, gl.glGetFloatv, gl.glGetDoublev):
            v = np.asarray(get(getattr(gl, name)))
            out.append((name, get.__name__, str(v.dtype), v.shape, v.tolist()))
    buf = (ctypes.c_float * 4)()  # (PyOpenGL knows no size for it: an output array)
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_SECONDARY_COLOR, buf)
    out.append(("raster", list(buf)))
    out.append(("enabled", int(gl.glIsEnabled(gl.GL_COLOR_SUM)),
                int(gl.glIsEnabled(gl.GL_SECONDARY_COLOR_ARRAY))))
    return out


def _calls(gl, steps):
    out = []
    for step in steps:
        try:
            step(gl)
            out.append(None)
        except gl.GLError as e:
            out.append(int(e.err))
        except Exception as e:  # noqa: BLE001  (PyOpenGL's own: the same class)
            out.append(type(e).__name__)
    return out, values(gl)


def _compare(steps, backend):
    expected = testing.run_mesa(lambda gl, glu: _calls(gl, steps))
    actual = testing.run_fixedfunc(lambda gl, glu: _calls(gl, steps), backend)
    assert expected[0] == actual[0]
    for e, a in zip(expected[1], actual[1]):
        assert e == a, (e, a)
    return expected


def _set(form, args):
    return lambda gl: getattr(gl, form)(*args)


FORMS = [("glSecondaryColor3f", (0.25, 1.5, -0.5)), ("glSecondaryColor3d", (0.1, 0.2, 0.3)),
         ("glSecondaryColor3b", (-128, 127, 5)), ("glSecondaryColor3s", (-32768, 32767, 9)),
         ("glSecondaryColor3i", (-2 ** 31, 2 ** 31 - 1, 77)),
         ("glSecondaryColor3ub", (255, 128, 300)),  # (300 wraps to 44, as ctypes)
         ("glSecondaryColor3us", (65535, 1, 2)), ("glSecondaryColor3ui", (2 ** 32 - 1, 5, 0)),
         ("glSecondaryColor3fv", ([0.5, 0.25, 0.125],)),
         ("glSecondaryColor3dv", (np.array([0.7, 0.8, 0.9]),)),
         ("glSecondaryColor3bv", ((1, -2, 3),)), ("glSecondaryColor3sv", ([100, -200, 300],)),
         ("glSecondaryColor3iv", (np.array([1, 2, 3], np.int32),)),
         ("glSecondaryColor3ubv", ((9, 99, 199),)), ("glSecondaryColor3usv", ([1, 2, 3],)),
         ("glSecondaryColor3uiv", ([4, 5, 6],))]


@pytest.mark.parametrize("form,args", FORMS, ids=[f for f, _ in FORMS])
def test_each_call_form_sets_the_current_value(backend, form, args):
    """Each form's conversion (Mesa's vbo_attrib_tmp.h, glColor3's macros),
    alpha 1, read back through the four glGets; the raster secondary color
    is the current one, unclamped, as rastpos.c copies it (lit: the
    specular, (0, 0, 0, 1) here)."""
    _compare([_set(form, args), lambda gl: gl.glRasterPos2f(0.0, 0.0)], backend)


def test_defaults_queries_and_arrays(backend):
    _compare([], backend)
    data = np.zeros(24, np.float32)
    steps = [lambda gl: gl.glEnable(gl.GL_COLOR_SUM),
             lambda gl: gl.glSecondaryColor3f(0.5, 2.0, -1.0),
             lambda gl: gl.glEnable(gl.GL_LIGHTING),
             lambda gl: gl.glRasterPos2f(0.1, 0.1),  # (lit: no specular, (0, 0, 0, 1))
             lambda gl: gl.glSecondaryColorPointer(4, gl.GL_SHORT, 16, data),
             lambda gl: gl.glEnableClientState(gl.GL_SECONDARY_COLOR_ARRAY)]
    _compare(steps + [  # (the size GL_BGRA reads back as GL_BGRA)
        lambda gl: gl.glSecondaryColorPointer(gl.GL_BGRA, gl.GL_UNSIGNED_BYTE, 8, bytes(32))],
        backend)
    _compare(steps, backend)

    def client_stack(gl):
        gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
        gl.glDisableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
        gl.glSecondaryColorPointer(3, gl.GL_UNSIGNED_BYTE, 3, data)
        gl.glPopClientAttrib()
    _compare(steps + [client_stack, lambda gl: gl.glInterleavedArrays(
        gl.GL_C3F_V3F, 0, np.zeros(12, np.float32))], backend)


def test_errors_change_nothing(backend):
    """glSecondaryColorPointer as Mesa's validate_array_and_format: sizes 3
    and 4 only (GL_INVALID_VALUE), a bad type GL_INVALID_ENUM, GL_BGRA of
    another type than GL_UNSIGNED_BYTE GL_INVALID_OPERATION (glColorPointer's
    too), a negative stride or one over 2048 GL_INVALID_VALUE; glEnable(GL_COLOR_SUM) inside glBegin/glEnd
    GL_INVALID_OPERATION; a bad scalar is ctypes' ArgumentError, a short
    vector PyOpenGL's error, before anything is stored."""
    data = np.zeros(16, np.float32)

    def bad_stride(stride):
        def step(gl):
            """(Mesa stores a negative stride or one over 2048 despite its
            error, as for the other pointers, see README: set back before
            the values are compared)"""
            try:
                gl.glSecondaryColorPointer(3, gl.GL_FLOAT, stride, data)
            finally:
                gl.glSecondaryColorPointer(3, gl.GL_FLOAT, 0, data)
        return step

    def inside(gl):
        gl.glBegin(gl.GL_POINTS)
        try:
            gl.glEnable(gl.GL_COLOR_SUM)
            gl.glSecondaryColor3f(0.5, 0.5, 0.5)  # (allowed there)
        finally:
            gl.glEnd()
    steps = [
        lambda gl: gl.glSecondaryColorPointer(3, gl.GL_FLOAT, 0, data),
        lambda gl: gl.glSecondaryColorPointer(2, gl.GL_FLOAT, 0, data),
        lambda gl: gl.glSecondaryColorPointer(1, gl.GL_SHORT, 0, data),
        lambda gl: gl.glSecondaryColorPointer(5, gl.GL_FLOAT, 4, data),
        lambda gl: gl.glSecondaryColorPointer(4, 0x1234, 0, data),
        lambda gl: gl.glSecondaryColorPointer(gl.GL_BGRA, gl.GL_FLOAT, 0, data),
        lambda gl: gl.glSecondaryColorPointer(gl.GL_BGRA, 0x1234, 0, data),
        lambda gl: gl.glColorPointer(gl.GL_BGRA, gl.GL_SHORT, 0, data),
        lambda gl: gl.glSecondaryColorPointer(3, gl.GL_FLOAT, 2048, data),
        lambda gl: gl.glSecondaryColorPointer(3, gl.GL_FLOAT, 0, data),
        bad_stride(-4), bad_stride(2049),
        inside,
        lambda gl: gl.glSecondaryColor3f("x", 0.0, 0.0),
        lambda gl: gl.glSecondaryColor3ub(1.5, 0, 0),
        lambda gl: gl.glSecondaryColor3fv([0.1, 0.2]),
    ]
    _compare(steps, backend)


def test_push_pop_and_lists(backend):
    """GL_CURRENT_BIT keeps the current secondary color; a list compiles
    glSecondaryColor (GL_COMPILE changes nothing until it runs) and not the
    pointer calls (executed at once)."""
    def current(gl):
        gl.glSecondaryColor3f(0.1, 0.2, 0.3)
        gl.glPushAttrib(gl.GL_CURRENT_BIT)
        gl.glSecondaryColor3f(0.9, 0.8, 0.7)
        gl.glPopAttrib()

    def compile_only(gl):
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glSecondaryColor3b(100, -100, 50)
        gl.glEnable(gl.GL_COLOR_SUM)
        gl.glSecondaryColorPointer(3, gl.GL_INT, 0, np.zeros(9, np.int32))
        gl.glEnableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
        gl.glEndList()
        return values(gl)

    def execute(gl):
        gl.glNewList(2, gl.GL_COMPILE_AND_EXECUTE)
        gl.glSecondaryColor3ui(2 ** 31, 2 ** 30, 0)
        gl.glEndList()
        gl.glSecondaryColor3f(0.0, 0.0, 0.0)
    _compare([current], backend)
    _compare([current, compile_only, lambda gl: gl.glCallList(1), execute,
              lambda gl: gl.glCallList(2)], backend)


def _pop_enable(mask_name, push_enabled):
    """Push with GL_COLOR_SUM off (or on), flip it, pop, then draw a summed
    quad; the answer of glIsEnabled after the pop."""
    def scene(gl, glu):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        if push_enabled:
            gl.glEnable(gl.GL_COLOR_SUM)
        gl.glPushAttrib(getattr(gl, mask_name))
        (gl.glDisable if push_enabled else gl.glEnable)(gl.GL_COLOR_SUM)
        gl.glPopAttrib()
        gl.glColor3f(0.2, 0.3, 0.1)
        gl.glSecondaryColor3f(0.5, 0.25, 0.6)
        gl.glRectf(-0.8, -0.8, 0.8, 0.8)
        return int(gl.glIsEnabled(gl.GL_COLOR_SUM))
    return scene


@pytest.mark.parametrize("mask", ["GL_ENABLE_BIT", "GL_FOG_BIT"])
def test_pop_attrib_restores_color_sum(backend, mask):
    """GL 2.1 table 6.20 puts GL_COLOR_SUM in the fog and enable groups;
    Mesa 22.3's attrib.c saves it in neither, so its glPopAttrib leaves it
    as it was changed.  fixedfunc restores it (README's deviations): it
    draws and answers as Mesa does with the flip left out."""
    for on in (False, True):
        _matches_reference(backend, f"pop-{mask}-{on}", _pop_enable(mask, on),
                           lambda gl, glu, on=on: _reference(gl, on))


def _reference(gl, on):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    if on:
        gl.glEnable(gl.GL_COLOR_SUM)
    gl.glColor3f(0.2, 0.3, 0.1)
    gl.glSecondaryColor3f(0.5, 0.25, 0.6)
    gl.glRectf(-0.8, -0.8, 0.8, 0.8)
    return int(gl.glIsEnabled(gl.GL_COLOR_SUM))


# -- glBitmap ------------------------------------------------------------------------
BITS = bytes([0xF0, 0x3C, 0xFF, 0x81, 0x7E, 0x18, 0xFF, 0xC3])


def _bitmap_tile(gl, k, textured=False, fogged=False):
    gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    gl.glEnable(gl.GL_COLOR_SUM)
    if textured:
        texture_on(gl, "GL_MODULATE")
        gl.glTexCoord2f(0.3 + 0.1 * k, 0.6)
    if fogged:
        fog_on(gl)
        gl.glFogf(gl.GL_FOG_START, -1.0)  # (a bitmap is fogged at coordinate 0: fog.py)
    gl.glColor4f(0.3, 0.1 * k, 0.2, 0.8)
    gl.glSecondaryColor3f(0.6 - 0.1 * k, 0.2, 0.15 * k)
    gl.glRasterPos2f(-0.6 + 0.25 * k, -0.5 + 0.2 * k)
    gl.glBitmap(8, 8, 0, 0, 0, 0, BITS)
    gl.glFlush()  # (Mesa draws its bitmap cache with the state of then: before the pop)
    gl.glPopAttrib()


def test_bitmaps_sum_the_raster_secondary_color(check):
    """Unlit bitmaps under GL_COLOR_SUM: the raster secondary color (the
    current one at glRasterPos, which Mesa's bitmap quad reads as the
    current value at its flush: the same here) is added after texturing and
    before fog."""
    def scene(gl, glu):
        gl.glClearColor(0.0, 0.0, 0.1, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        for k in range(5):
            _bitmap_tile(gl, k, textured=k in (1, 3), fogged=k >= 3)
    expected, _ = check(scene, 40, 40, **EXACT)
    not_blank(expected, 4)


def _bitmap_after_a_new_secondary(gl, glu):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glEnable(gl.GL_COLOR_SUM)
    gl.glColor3f(0.2, 0.2, 0.2)
    gl.glSecondaryColor3f(0.5, 0.0, 0.25)
    gl.glRasterPos2f(-0.5, -0.5)
    gl.glSecondaryColor3f(0.0, 0.5, 0.0)  # (after the raster position)
    gl.glBitmap(8, 8, 0, 0, 0, 0, BITS)
    gl.glFlush()


def _bitmap_raster_secondary(gl, glu):
    """The same bitmap with no glSecondaryColor before its draw."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glEnable(gl.GL_COLOR_SUM)
    gl.glColor3f(0.2, 0.2, 0.2)
    gl.glSecondaryColor3f(0.5, 0.0, 0.25)
    gl.glRasterPos2f(-0.5, -0.5)
    gl.glBitmap(8, 8, 0, 0, 0, 0, BITS)
    gl.glFlush()


def _lit_bitmap(gl, glu):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.2, 0.5, 1.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.3, 0.2, 0.1, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.4, 0.6, 0.5, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 5.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glRasterPos2f(-0.5, -0.5)
    gl.glBitmap(8, 8, 0, 0, 0, 0, BITS)
    gl.glFlush()


def _lit_bitmap_reference(gl, glu):
    """The lit raster position's colors (Mesa's), drawn unlit with the sum on."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    _lit_bitmap(gl, glu)  # (draws the bitmap without the specular part)
    color, secondary = (ctypes.c_float * 4)(), (ctypes.c_float * 4)()
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_COLOR, color)
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_SECONDARY_COLOR, secondary)
    gl.glPopAttrib()
    assert max(secondary[:3]) > 0.05
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_COLOR_SUM)
    gl.glColor4fv(list(color))
    gl.glSecondaryColor3fv(list(secondary)[:3])
    gl.glRasterPos2f(-0.5, -0.5)
    gl.glBitmap(8, 8, 0, 0, 0, 0, BITS)
    gl.glFlush()
    gl.glDisable(gl.GL_COLOR_SUM)


@pytest.mark.parametrize("case", ["secondary after glRasterPos", "lit, separate specular"])
def test_bitmaps_follow_the_raster_position(backend, case):
    """GL 2.1 section 3.7: a bitmap's fragments take the raster position's
    secondary color, and section 3.9 sums it under GL_COLOR_SUM or lit with
    GL_SEPARATE_SPECULAR_COLOR.  Mesa's bitmap quad adds the current
    secondary color at its flush when unlit, and nothing when lit
    (README's deviations); fixedfunc draws what Mesa draws where these agree."""
    if case == "secondary after glRasterPos":
        scene, reference = _bitmap_after_a_new_secondary, _bitmap_raster_secondary
    else:
        scene, reference = _lit_bitmap, _lit_bitmap_reference
    _matches_reference(backend, "bitmap-" + case.split(",")[0].replace(" ", "-"), scene,
                       reference, query=False, size=16)
