"""Lines, points and polygons the GL 1.x way (GL 2.1 sections 3.3-3.5)
against Mesa's compatibility profile: wide and smooth lines, the polygon
stipple, polygon offset; their state, queries, errors, attribute groups and
display lists."""
import numpy as np
import pytest

from fixedfunc import testing

EXACT = dict(off_threshold=0, max_off_fraction=0.0)


def _not_uniform(image):
    assert len(np.unique(image.reshape(-1, 4), axis=0)) >= 2, "the Mesa frame is uniform"


def _check(check, scene, w=64, h=64):
    expected, _ = check(scene, w, h, **EXACT)
    _not_uniform(expected)
    return expected


def _background(gl):
    """A blended background: a smooth-shaded quad under the primitives."""
    gl.glClearColor(0.1, 0.15, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(0.2, 0.1, 0.6, 1.0)
    gl.glVertex2f(-1, -1)
    gl.glColor4f(0.1, 0.5, 0.3, 0.5)
    gl.glVertex2f(1, -1)
    gl.glColor4f(0.6, 0.4, 0.1, 1.0)
    gl.glVertex2f(1, 1)
    gl.glColor4f(0.3, 0.3, 0.3, 0.2)
    gl.glVertex2f(-1, 1)
    gl.glEnd()


def _fan_of_lines(gl, mode="GL_LINES"):
    gl.glBegin(getattr(gl, mode))
    for i in range(9):
        a = i * 0.37
        gl.glColor4f(1.0, 0.3 + 0.07 * i, 0.2, 1.0)
        gl.glVertex2f(-0.85 + 0.05 * i, -0.8 + 0.013 * i)
        gl.glColor4f(0.2, 0.9, 1.0 - 0.1 * i, 0.8)
        gl.glVertex2f(0.9 * np.cos(a) + 0.003, 0.9 * np.sin(a) - 0.011)
    gl.glEnd()


# -- wide lines ---------------------------------------------------------------------
@pytest.mark.parametrize("width", [1.0, 1.5, 3.0, 4.5, 12.0])
def test_wide_lines(check, width):
    def scene(gl, glu):
        gl.glLineWidth(width)
        _fan_of_lines(gl)
        gl.glBegin(gl.GL_LINE_LOOP)
        gl.glColor3f(0.9, 0.9, 0.1)
        for x, y in ((-0.5, -0.3), (0.4, -0.6), (0.7, 0.5), (-0.2, 0.7)):
            gl.glVertex2f(x, y)
        gl.glEnd()
    _check(check, scene)


def test_wide_outlined_polygons(check):
    def scene(gl, glu):
        gl.glLineWidth(3.0)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(0.9, 0.5, 0.1)
        for x, y in ((-0.7, -0.6), (0.6, -0.7), (0.7, 0.6), (-0.6, 0.7)):
            gl.glVertex2f(x, y)
        gl.glEnd()
    _check(check, scene)


# -- smooth lines -----------------------------------------------------------------
@pytest.mark.parametrize("width", [1.0, 3.5, 6.0])
@pytest.mark.parametrize("blend", [True, False])
def test_smooth_lines_over_a_blended_background(check, width, blend):
    def scene(gl, glu):
        _background(gl)
        if blend:
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glEnable(gl.GL_LINE_SMOOTH)
        gl.glHint(gl.GL_LINE_SMOOTH_HINT, gl.GL_NICEST)
        gl.glLineWidth(width)
        _fan_of_lines(gl, "GL_LINE_STRIP")
    _check(check, scene)


def test_smooth_lines_of_outlined_polygons(check):
    def scene(gl, glu):
        _background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE)
        gl.glEnable(gl.GL_LINE_SMOOTH)
        gl.glLineWidth(2.0)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor4f(0.9, 0.8, 0.2, 1.0)
        gl.glVertex2f(-0.8, -0.7)
        gl.glVertex2f(0.75, -0.4)
        gl.glVertex2f(0.1, 0.85)
        gl.glEnd()
    _check(check, scene)


# -- the line stipple ----------------------------------------------------------------
STIPPLES = [(1, 0x0101), (1, 0x00FF), (1, 0x1C47), (2, 0xAAAA), (3, 0x3F07), (5, 0x1C47),
            (256, 0x8001), (1, 0xFFFF), (1, 0x0000)]


@pytest.mark.parametrize("mode", ["GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP"])
@pytest.mark.parametrize("factor,pattern", STIPPLES)
def test_line_stipple(check, mode, factor, pattern):
    """Each pattern and factor; the counter restarts at every line of
    GL_LINES and runs on along a strip or loop."""
    def scene(gl, glu):
        _background(gl)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(factor, pattern)
        _fan_of_lines(gl, mode)
        gl.glBegin(getattr(gl, mode))   # a second primitive: the counter restarts
        gl.glColor3f(0.9, 0.9, 0.1)
        for x, y in ((-0.95, 0.9), (0.95, 0.85), (0.9, -0.95), (-0.9, -0.6)):
            gl.glVertex2f(x, y)
        gl.glEnd()
    _check(check, scene)


@pytest.mark.parametrize("width", [2.0, 3.0, 5.0])
@pytest.mark.parametrize("smooth", [False, True])
def test_wide_and_smooth_stippled_lines(check, width, smooth):
    def scene(gl, glu):
        _background(gl)
        if smooth:
            gl.glEnable(gl.GL_LINE_SMOOTH)
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x1C47)
        gl.glLineWidth(width)
        _fan_of_lines(gl, "GL_LINE_STRIP")
    _check(check, scene)


def test_smooth_lines_from_geometry_stages_in_every_draw(check):
    """Smooth lines out of the geometry stages (stippled lines, GL_LINE
    outlines) in several draws of one program each: llvmpipe draws them
    right only in a program object's first smooth draw, so the renderer
    links it again before each later one (program.Program.relink)."""
    def scene(gl, glu):
        _background(gl)
        gl.glEnable(gl.GL_LINE_SMOOTH)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x0F0F)
        for i in range(3):  # (each width its own draw)
            gl.glLineWidth(1.0 + i)
            gl.glBegin(gl.GL_LINES)
            gl.glColor3f(1.0, 0.3 * i, 0.5)
            gl.glVertex2f(-0.9, -0.8 + 0.3 * i)
            gl.glVertex2f(0.9, -0.6 + 0.3 * i)
            gl.glEnd()
        gl.glDisable(gl.GL_LINE_STIPPLE)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        for i, width in enumerate((2.0, 1.0)):
            gl.glLineWidth(width)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glColor3f(0.2, 0.9, 0.3 + 0.5 * i)
            gl.glVertex2f(-0.8 + 0.2 * i, 0.1)
            gl.glVertex2f(0.7, 0.2 + 0.1 * i)
            gl.glVertex2f(-0.1, 0.9 - 0.1 * i)
            gl.glEnd()
    _check(check, scene)


def test_smooth_outlines_of_a_glsl_program_in_every_draw(check):
    """The same for a GLSL program's GL_LINE outlines (its variant's
    unfilled geometry stage, glsl.py), in two draws."""
    def scene(gl, glu):
        _background(gl)
        vs = gl.glCreateShader(gl.GL_VERTEX_SHADER)
        gl.glShaderSource(vs, "#version 120\nvoid main() { gl_FrontColor = gl_Color;"
                              " gl_Position = ftransform(); }")
        gl.glCompileShader(vs)
        prog = gl.glCreateProgram()
        gl.glAttachShader(prog, vs)
        gl.glLinkProgram(prog)
        gl.glUseProgram(prog)
        gl.glEnable(gl.GL_LINE_SMOOTH)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        for i, width in enumerate((2.0, 1.0)):
            gl.glLineWidth(width)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glColor3f(0.2, 0.9, 0.3 + 0.5 * i)
            gl.glVertex2f(-0.8 + 0.2 * i, -0.6)
            gl.glVertex2f(0.7, -0.5 + 0.1 * i)
            gl.glVertex2f(-0.1, 0.9 - 0.1 * i)
            gl.glEnd()
        gl.glUseProgram(0)
    _check(check, scene)


def test_line_stipple_flat_perspective_depth(check):
    def scene(gl, glu):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -3.0)
        gl.glRotatef(60.0, 1.0, 0.2, 0.0)
        gl.glBegin(gl.GL_QUADS)                  # depth for the lines to test against
        gl.glColor3f(0.2, 0.2, 0.5)
        for x, y, z in ((-1, -1, 0.1), (1, -1, -0.1), (1, 1, 0.1), (-1, 1, -0.1)):
            gl.glVertex3f(x, y, z)
        gl.glEnd()
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(1, 0x0F0F)
        for flat in (False, True):
            gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)
            gl.glBegin(gl.GL_LINE_LOOP)
            for i in range(7):
                a = i * 0.9 + flat
                gl.glColor3f(0.5 + 0.5 * np.cos(a), 0.5, 0.5 + 0.5 * np.sin(a))
                gl.glVertex3f(0.9 * np.cos(a), 0.9 * np.sin(a), 0.3 * np.sin(3 * a))
            gl.glEnd()
    # A channel constant along the line at a half 8-bit level (0.5) takes
    # its last bit from the pieces' 1/w (the fragment stage divides by it
    # itself: FF_MANUAL_PERSPECTIVE).  One piece of the smooth loop has an
    # end whose window y no clip y reaches through core GL's viewport
    # transform under the w of its own 1/w (c * (1/w) skips values): that
    # end an ulp off moved the piece's interpolated 1/w and depth by ulps,
    # and its green from 128 to Mesa's 127.  A w a few ulps away reaches it
    # (window_pars.glsl ff_clip_for_window): exact.
    expected, _ = check(scene, 64, 64)
    _not_uniform(expected)


def test_smooth_stippled_pieces_in_a_frame_not_a_power_of_two(check):
    """A smooth stippled line's pieces keep w = 1 (their coverage is
    interpolated with it), so core GL's viewport transform reaches their
    window positions only under a power-of-two scale: in a 48x48 frame one
    piece landed an ulp off, a coverage of 81 where Mesa has 82 (fuzz seed
    95124; rasterization.stipple_viewport)."""
    def scene(gl, glu):
        gl.glLineWidth(2.5)
        gl.glEnable(gl.GL_LINE_SMOOTH)
        gl.glLineStipple(1, 0xF140)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glBegin(gl.GL_LINE_STRIP)
        gl.glVertex3f(-0.139, -0.494, -0.422)
        gl.glVertex3f(-0.048, 0.753, -0.433)
        gl.glVertex3f(0.429, -0.393, 0.235)
        gl.glEnd()
    _check(check, scene, 48, 48)


def test_line_stipple_restarts_where_a_new_attribute_joins_a_strip(check):
    """An attribute new to vbo_exec's vertex format in the middle of an
    immediate-mode GL_LINE_STRIP makes Mesa draw the strip so far and go on
    from a copy of its last vertex in a draw of its own
    (vbo_exec_wrap_upgrade_vertex), whose first line restarts the stipple
    counter (fuzz seed 95124): a glColor after two vertices, a glNormal and
    a glTexCoord later in another strip (two restarts), and a glFogCoord
    after the first vertex (no line drawn before it: no change); a
    GL_LINE_LOOP restarts so after its third vertex, not after its second
    (measured), its closing line going on from there."""
    def scene(gl, glu):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glLineStipple(1, 0xF140)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glBegin(gl.GL_LINE_STRIP)
        gl.glVertex3f(-0.139, -0.494, -0.422)
        gl.glVertex3f(-0.048, 0.753, -0.433)
        gl.glColor4f(0.189, 0.634, 0.255, 1.0)
        gl.glVertex3f(-0.832, -0.144, 0.274)
        gl.glVertex3f(-0.2, -0.9, 0.1)
        gl.glEnd()
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(7):
            if i == 3:
                gl.glNormal3f(0.0, 1.0, 0.0)
            elif i == 5:
                gl.glTexCoord2f(0.5, 0.5)
            gl.glVertex2f(0.1 + 0.13 * i, 0.9 * np.cos(1.7 * i))
        gl.glEnd()
        gl.glBegin(gl.GL_LINE_STRIP)
        gl.glVertex2f(-0.95, 0.95)
        gl.glFogCoordf(0.5)
        gl.glVertex2f(-0.1, 0.6)
        gl.glVertex2f(-0.9, 0.2)
        gl.glEnd()
        for at, size, r in ((3, 2.0, 0.45), (2, 3.0, 0.85)):
            gl.glPointSize(size)  # (a state change: vbo_exec's format starts afresh)
            gl.glBegin(gl.GL_LINE_LOOP)
            for i in range(8):
                if i == at:
                    gl.glColor4f(0.9, 0.3 * at, 0.2, 1.0)
                a = 2.4 * i
                gl.glVertex2f(r * np.cos(a), r * np.sin(1.3 * a))
            gl.glEnd()
    _check(check, scene, 48, 48)


@pytest.mark.parametrize("smooth", [False, True])
def test_line_stipple_crossing_the_view_volume(check, smooth):
    """Stippled lines that leave the view volume (its sides, under a
    viewport smaller than the frame, and the near plane in perspective):
    Mesa's clip stage cuts each line first and the stipple runs from the
    cut end (draw_pipe_clip.c do_clip_line before draw_pipe_stipple.c); a
    strip's counter goes on over the lengths left, and a line wholly
    outside takes the counter's reset with it.  Channels held at half 8-bit
    levels (0.3, 0.9) take their last bit from the pieces' 1/w."""
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.15, 0.2, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glViewport(5, 3, 52, 57)
        if smooth:
            gl.glEnable(gl.GL_LINE_SMOOTH)
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x1C47)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 6.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -2.0)
        gl.glBegin(gl.GL_LINE_STRIP)                 # through the sides
        for i in range(7):
            gl.glColor3f(1.0, 0.2 + 0.1 * i, 0.3)
            gl.glVertex3f(-1.6 + 0.55 * i, 1.3 * np.sin(2.1 * i) + 0.03, 0.2 * np.cos(i))
        gl.glEnd()
        gl.glBegin(gl.GL_LINES)                      # through the near plane
        for i in range(5):
            gl.glColor3f(0.2, 1.0 - 0.15 * i, 0.9)
            gl.glVertex3f(-0.6 + 0.3 * i, -0.7, 1.7)
            gl.glColor3f(0.85, 0.35, 0.15 * i)
            gl.glVertex3f(-0.5 + 0.25 * i, 0.4 + 0.05 * i, -0.8)
        gl.glEnd()
        gl.glBegin(gl.GL_LINE_LOOP)                  # its first line wholly outside
        gl.glColor3f(0.85, 0.85, 0.2)
        for x, y in ((-3.0, 2.5), (-2.5, 2.9), (0.6, 0.5), (-0.7, -0.6)):
            gl.glVertex3f(x, y, 0.1)
        gl.glEnd()
    _check(check, scene)


@pytest.mark.parametrize("mode,extra", [
    ("GL_TRIANGLES", ()), ("GL_QUADS", ()), ("GL_QUAD_STRIP", ("flat",)),
    ("GL_POLYGON", ("smooth", "wide")), ("GL_TRIANGLE_FAN", ("perspective", "offset")),
    ("GL_TRIANGLE_STRIP", ("perspective", "back-fill", "cull"))])
def test_line_stipple_on_outlines(check, mode, extra):
    """glPolygonMode(GL_LINE) outlines stippled: Mesa's unfilled stage hands
    each edge to its stipple stage (draw_pipe_validate.c), the counter
    running on from edge to edge (2-0, 0-1, 1-2) and restarting at each
    triangle that carries DRAW_PIPE_RESET_STIPPLE (each of GL_TRIANGLES,
    strips and fans; the first of a quad, of a polygon) and at one drawn
    filled; smooth, wide, flat, offset over the polygon filled, culled."""
    def scene(gl, glu):
        _background(gl)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x1C47)
        gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
        gl.glPolygonMode(gl.GL_BACK, gl.GL_FILL if "back-fill" in extra else gl.GL_LINE)
        if "smooth" in extra:
            gl.glEnable(gl.GL_LINE_SMOOTH)
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        if "wide" in extra:
            gl.glLineWidth(2.5)
        if "flat" in extra:
            gl.glShadeModel(gl.GL_FLAT)
        if "cull" in extra:
            gl.glEnable(gl.GL_CULL_FACE)
            gl.glCullFace(gl.GL_FRONT)
        if "perspective" in extra:
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 6.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glTranslatef(0.0, 0.0, -2.2)
            gl.glRotatef(55.0, 1.0, 0.3, 0.0)
        passes = ((gl.GL_FILL, False), (gl.GL_LINE, True)) if "offset" in extra \
            else ((None, True),)
        for fill, on in passes:
            if "offset" in extra:
                gl.glEnable(gl.GL_DEPTH_TEST)
                gl.glPolygonMode(gl.GL_FRONT_AND_BACK, fill)
                if on:
                    gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
                    gl.glPolygonOffset(-1.0, -2.0)
            gl.glBegin(getattr(gl, mode))
            for i in range(8 if mode != "GL_TRIANGLES" else 6):
                a = 0.3 + 0.85 * i
                gl.glColor3f(1.0, 0.25 + 0.09 * i, 0.35 + 0.3 * on)
                gl.glVertex3f(0.85 * np.cos(a), 0.8 * np.sin(a) * (1.0 - 0.1 * (i % 3)),
                              0.3 * np.sin(2 * a))
            gl.glEnd()
        gl.glBegin(gl.GL_QUADS)             # another primitive: the counter restarts
        gl.glColor3f(0.85, 0.85, 0.2)
        for x, y in ((-0.95, -0.95), (-0.2, -0.9), (-0.25, -0.35), (-0.9, -0.4)):
            gl.glVertex2f(x, y)
        gl.glEnd()
    _check(check, scene)


def test_line_stipple_arrays_lists_and_attribs(check):
    verts = np.array([[-0.9, -0.8], [0.7, -0.5], [0.8, 0.6], [-0.6, 0.9], [0.1, 0.0]], np.float32)

    def scene(gl, glu):
        gl.glClearColor(0.0, 0.1, 0.1, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x33F3)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, verts)
        gl.glColor3f(1.0, 0.6, 0.2)
        gl.glDrawArrays(gl.GL_LINE_STRIP, 0, 5)
        gl.glDrawElements(gl.GL_LINES, 4, gl.GL_UNSIGNED_INT, np.array([4, 0, 2, 3], np.uint32))
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glLineStipple(1, 0x00FF)
        gl.glBegin(gl.GL_LINE_LOOP)
        for x, y in ((-0.3, -0.3), (0.5, -0.2), (0.2, 0.4)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glEndList()
        gl.glPushAttrib(gl.GL_LINE_BIT)
        gl.glColor3f(0.3, 1.0, 0.5)
        gl.glCallList(lst)
        gl.glPopAttrib()
        gl.glTranslatef(0.05, 0.07, 0.0)
        gl.glColor3f(0.5, 0.5, 1.0)
        gl.glDrawArrays(gl.GL_LINE_LOOP, 0, 5)      # the restored stipple
    _check(check, scene)


def test_line_stipple_textured(check):
    texels = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 0, 255]],
                      np.uint8)

    def scene(gl, glu):
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, texels)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(1, 0x3333)
        gl.glLineWidth(3.0)
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(6):
            gl.glTexCoord2f(i / 5.0, (i % 2) * 0.9)
            gl.glVertex2f(-0.9 + 0.35 * i, -0.7 + 0.25 * (i % 3))
        gl.glEnd()
    _check(check, scene)


# -- points: sizes, parameters, sprites -------------------------------------------------
_TEXELS = np.array([[[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 0, 255], [9, 9, 9, 255]],
                    [[0, 0, 255, 255], [255, 255, 0, 255], [90, 90, 90, 255], [200, 100, 0, 255]]]
                   * 2, np.uint8)


def _points(gl, n=6):
    gl.glBegin(gl.GL_POINTS)
    for i in range(n):
        gl.glTexCoord2f(0.3 * i, 0.6)
        gl.glColor3f(1.0, 0.5 + 0.08 * i, 0.2)
        gl.glVertex2f(-0.8 + 0.31 * i, -0.7 + 0.27 * i + 0.013)
    gl.glEnd()


@pytest.mark.parametrize("size", [1.0, 2.5, 6.6])
@pytest.mark.parametrize("limits", [(4.0, 255.0), (0.0, 2.0), (5.0, 3.0)])
def test_point_size_min_max(check, size, limits):
    """GL_POINT_SIZE_MIN/MAX clamp glPointSize's (legacy points round after)."""
    def scene(gl, glu):
        _background(gl)
        gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, limits[0])
        gl.glPointParameterf(gl.GL_POINT_SIZE_MAX, limits[1])
        gl.glPointSize(size)
        _points(gl)
    _check(check, scene)


@pytest.mark.parametrize("origin", ["GL_UPPER_LEFT", "GL_LOWER_LEFT"])
@pytest.mark.parametrize("replace", [False, True])
@pytest.mark.parametrize("size", [1.5, 7.3])
def test_point_sprites(check, origin, replace, size):
    """GL_POINT_SPRITE: points of the float size, and with GL_COORD_REPLACE
    texture coordinates across them from the origin's corner."""
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.1, 0.2, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, _TEXELS)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glEnable(gl.GL_POINT_SPRITE)
        gl.glTexEnvi(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE, int(replace))
        gl.glPointParameteri(gl.GL_POINT_SPRITE_COORD_ORIGIN, getattr(gl, origin))
        gl.glPointSize(size)
        _points(gl)
        gl.glDisable(gl.GL_POINT_SPRITE)   # legacy points again, in the same frame
        gl.glPointSize(3.0)
        gl.glTranslatef(0.1, -0.2, 0.0)
        _points(gl)
    _check(check, scene)


@pytest.mark.parametrize("variant", ["plain", "lower-left", "perspective-clipped",
                                     "attenuated", "attenuated-legacy", "smooth",
                                     "attenuated-smooth"])
def test_points_of_point_polygons(check, variant):
    """glPolygonMode(GL_POINT) under GL_POINT_SPRITE: Mesa's unfilled stage
    hands its points to llvmpipe's sprite setup, so they are float-sized
    sprites at the vertices' window positions (the clipper's where it cut
    the polygon), with GL_COORD_REPLACE across them.  Under distance
    attenuation each point takes its vertex's size (the clipper's
    interpolation of it at the vertices it makes), rounded for legacy
    points.  GL_POINT_SMOOTH sends them through the aapoint stage: discs
    of the float size, coverage into alpha (aapoint_geometry.glsl)."""
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.1, 0.2, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, _TEXELS)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glEnable(gl.GL_POINT_SPRITE)
        gl.glTexEnvi(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE, gl.GL_TRUE)
        if variant == "lower-left":
            gl.glPointParameteri(gl.GL_POINT_SPRITE_COORD_ORIGIN, gl.GL_LOWER_LEFT)
        if variant.startswith("attenuated"):
            gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.2, 0.5, 0.3))
            gl.glPointParameterf(gl.GL_POINT_SIZE_MAX, 9.0)
        if variant in ("attenuated-legacy", "smooth", "attenuated-smooth"):
            gl.glDisable(gl.GL_POINT_SPRITE)
        if variant.endswith("smooth"):
            gl.glEnable(gl.GL_POINT_SMOOTH)
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        if variant != "plain" and variant != "lower-left":
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 6.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glTranslatef(0.0, 0.0, -2.0)
            gl.glRotatef(50.0, 1.0, 0.3, 0.0)
        gl.glPointSize(5.5)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(8):
            a = i * 0.8
            gl.glTexCoord2f(0.1 * i, 0.2)
            gl.glColor3f(1.0, 0.2 + 0.09 * i, 0.35)
            gl.glVertex3f(1.3 * np.cos(a), 1.1 * np.sin(a), 0.6 * (i % 2) - 0.3)
        gl.glEnd()
    _check(check, scene)


def test_point_sprites_second_unit_and_list(check):
    """COORD_REPLACE per unit: unit 1 replaced, unit 0 interpolated; the
    enable and the parameters compiled into a list."""
    def scene(gl, glu):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        for unit in (0, 1):
            gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
            gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, np.roll(_TEXELS, unit, axis=1))
            gl.glEnable(gl.GL_TEXTURE_2D)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glTexEnvi(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE, gl.GL_TRUE)  # (unit 1)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glEnable(gl.GL_POINT_SPRITE)
        gl.glPointSize(9.0)
        gl.glPointParameterf(gl.GL_POINT_SIZE_MAX, 8.0)
        gl.glEndList()
        gl.glCallList(lst)
        _points(gl)
    _check(check, scene)


@pytest.mark.parametrize("size", [1.0, 2.5, 7.3])
@pytest.mark.parametrize("alpha", [1.0, 0.45])
def test_smooth_points_over_a_blended_background(check, size, alpha):
    """GL_POINT_SMOOTH as Mesa 22.3 draws it (draw_pipe_aapoint.c with
    nir_lower_aapoint_fs): discs, alpha scaled by its select of the
    coverage; smooth lines beside them."""
    def scene(gl, glu):
        _background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glEnable(gl.GL_POINT_SMOOTH)
        gl.glHint(gl.GL_POINT_SMOOTH_HINT, gl.GL_NICEST)
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for i in range(6):
            gl.glColor4f(1.0, 0.5 + 0.08 * i, 0.2, alpha)
            gl.glVertex2f(-0.8 + 0.31 * i, -0.7 + 0.27 * i + 0.013)
        gl.glEnd()
        gl.glEnable(gl.GL_LINE_SMOOTH)
        gl.glLineWidth(size)
        gl.glBegin(gl.GL_LINES)
        gl.glColor4f(0.3, 1.0, 0.6, alpha)
        gl.glVertex2f(-0.9, 0.3)
        gl.glVertex2f(0.2, 0.9)
        gl.glEnd()
    _check(check, scene)


@pytest.mark.parametrize("sprite", [False, True])
def test_points_with_multisampling_on(check, sprite):
    """A 4-sample frame with GL_MULTISAMPLE on: Mesa ignores GL_POINT_SMOOTH
    (st_atom_rasterizer.c) and llvmpipe draws float-sized squares without the
    legacy rounding (lp_setup.c legacy_points); with GL_MULTISAMPLE off the
    legacy points come back.  (The Red Book's pointp.c in test_run.)"""
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, 32, 0, 32, -1, 1)
        if sprite:
            gl.glEnable(gl.GL_POINT_SPRITE)
        gl.glPointSize(3.6)
        for x, y, smooth, multisample in ((6.3, 6.3, False, True), (20.3, 6.3, True, True),
                                          (6.3, 20.3, False, False), (20.3, 20.3, True, False)):
            (gl.glEnable if smooth else gl.glDisable)(gl.GL_POINT_SMOOTH)
            (gl.glEnable if multisample else gl.glDisable)(gl.GL_MULTISAMPLE)
            gl.glColor3f(1.0, 0.6 + 0.1 * smooth, 0.3 + 0.2 * multisample)
            gl.glBegin(gl.GL_POINTS)
            for dx in (0.0, 4.55):
                gl.glVertex2f(x + dx, y)
                gl.glVertex2f(x + dx, y + 5.2)
            gl.glEnd()
    check(scene, 32, 32, samples=4, off_threshold=0, max_off_fraction=0.0)


def test_smooth_points_textured_perspective_list(check):
    def scene(gl, glu):
        _background(gl)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, _TEXELS)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -2.5)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glEnable(gl.GL_POINT_SMOOTH)
        gl.glPointSize(6.0)
        _points(gl)
        gl.glEndList()
        gl.glCallList(lst)
        gl.glEnable(gl.GL_POINT_SPRITE)      # sprites win over smooth points
        gl.glTranslatef(0.2, 0.1, 0.0)
        _points(gl)
    _check(check, scene)


@pytest.mark.parametrize("kind", ["legacy", "smooth", "sprite"])
@pytest.mark.parametrize("attenuation", [(0.0, 0.5, 0.0), (1.0, 0.0, 0.25), (0.3, 0.2, 0.1)])
def test_point_size_attenuation(check, kind, attenuation):
    """GL_POINT_DISTANCE_ATTENUATION: each point's size from its eye
    distance, clamped by GL_POINT_SIZE_MIN/MAX, as Mesa's vertex program
    computes it; legacy points round it, sprites and smooth points keep it."""
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.1, 0.2, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -2.0)
        if kind == "smooth":
            gl.glEnable(gl.GL_POINT_SMOOTH)
        if kind == "sprite":
            gl.glEnable(gl.GL_POINT_SPRITE)
        gl.glPointSize(14.0)
        gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, attenuation)
        gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 1.5)
        gl.glPointParameterf(gl.GL_POINT_SIZE_MAX, 11.0)
        gl.glPointParameterf(gl.GL_POINT_FADE_THRESHOLD_SIZE, 4.0)  # (Mesa: no fade)
        gl.glBegin(gl.GL_POINTS)
        for i in range(8):
            gl.glColor3f(1.0, 0.5 + 0.06 * i, 0.2)
            gl.glVertex3f(-0.8 + 0.23 * i, -0.7 + 0.2 * i, -1.2 * i)
        gl.glEnd()
        gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (1.0, 0.0, 0.0))
        gl.glBegin(gl.GL_POINTS)              # (and back to the constant size)
        gl.glVertex3f(0.6, -0.6, 0.0)
        gl.glEnd()
    _check(check, scene)


def test_polygon_smooth_is_mesas(check):
    """GL_POLYGON_SMOOTH: llvmpipe does not antialias polygons (the state
    tracker passes poly_smooth, its rasterizer ignores it), so the
    polygons Mesa draws are the plain ones; so are fixedfunc's."""
    def scene(gl, glu):
        gl.glClearColor(0.1, 0.1, 0.2, 0.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glEnable(gl.GL_POLYGON_SMOOTH)
        gl.glHint(gl.GL_POLYGON_SMOOTH_HINT, gl.GL_NICEST)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor4f(1.0, 0.5, 0.2, 0.8)
        for x, y in ((-0.9, -0.8), (0.7, -0.5), (0.1, 0.83)):
            gl.glVertex2f(x, y)
        gl.glEnd()
    _check(check, scene)


# -- the polygon stipple ------------------------------------------------------------
def _halftone():
    """A pattern with distinct rows and columns (so a flip or shift shows)."""
    rows = [(0x80000001 | (1 << (i % 31)) | (0x00F00000 >> (i % 8)) | (0xFF << 8 if i < 5 else 0))
            & 0xFFFFFFFF for i in range(32)]
    return np.array([b for r in rows for b in r.to_bytes(4, "big")], np.uint8)


@pytest.mark.parametrize("size", [(64, 64), (45, 37)])
def test_polygon_stipple(check, size):
    pattern = _halftone()

    def scene(gl, glu):
        gl.glClearColor(0.1, 0.1, 0.2, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glPolygonStipple(pattern)
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(0.9, 0.2, 0.1)
        gl.glVertex2f(-0.9, -0.9)
        gl.glColor3f(0.1, 0.9, 0.2)
        gl.glVertex2f(0.9, -0.8)
        gl.glColor3f(0.2, 0.3, 0.9)
        gl.glVertex2f(0.8, 0.9)
        gl.glColor3f(0.9, 0.9, 0.1)
        gl.glVertex2f(-0.8, 0.8)
        gl.glEnd()
        gl.glDisable(gl.GL_POLYGON_STIPPLE)  # (lines and unstippled polygons after)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glVertex2f(-0.3, -0.2)
        gl.glVertex2f(0.2, -0.3)
        gl.glVertex2f(0.0, 0.3)
        gl.glEnd()
    _check(check, scene, *size)


def test_polygon_stipple_unpack_state_and_outlines(check):
    """The pattern read under GL_UNPACK_LSB_FIRST and a skip; unfilled
    polygons and lines are not stippled."""
    pattern = np.concatenate([np.zeros(8, np.uint8), _halftone()[::-1]])

    def scene(gl, glu):
        gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, gl.GL_TRUE)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 2)
        gl.glPolygonStipple(pattern)
        gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, gl.GL_FALSE)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 0)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glPolygonMode(gl.GL_FRONT, gl.GL_FILL)
        gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(0.9, 0.6, 0.1)
        for x, y in ((-0.9, -0.9), (0.9, -0.9), (0.0, 0.9)):      # front: stippled
            gl.glVertex2f(x, y)
        gl.glColor3f(0.2, 0.9, 0.9)
        for x, y in ((-0.6, 0.5), (0.0, -0.6), (0.6, 0.5)):       # back: outlined
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(-1.0, 0.1)
        gl.glVertex2f(1.0, 0.13)
        gl.glEnd()
    _check(check, scene)


def test_polygon_stipple_in_a_list_and_attrib_stack(check):
    a, b = _halftone(), np.roll(_halftone(), 5)

    def scene(gl, glu):
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glPolygonStipple(a)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glPolygonStipple(b)       # unpacked now, run later
        gl.glEndList()
        gl.glPushAttrib(gl.GL_POLYGON_STIPPLE_BIT)
        gl.glCallList(lst)
        gl.glRectf(-0.9, -0.9, 0.0, 0.9)
        gl.glPopAttrib()
        gl.glColor3f(0.3, 0.8, 0.2)
        gl.glRectf(0.0, -0.9, 0.9, 0.9)
    _check(check, scene)


# -- polygon offset -----------------------------------------------------------------
def _coplanar(gl, offset_cap, factor, units, mode="GL_FILL"):
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 9.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glRotatef(55.0, 1.0, 0.3, 0.0)
    for i, (on, color) in enumerate(((False, (0.2, 0.4, 0.9)), (True, (0.9, 0.8, 0.1)))):
        if on:
            gl.glEnable(getattr(gl, offset_cap))
            gl.glPolygonOffset(factor, units)
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glColor3f(*color)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8)):
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()


@pytest.mark.parametrize("factor,units", [(0.0, 0.0), (1.0, 1.0), (-1.0, -1.0), (2.5, 0.0),
                                          (-0.5, 3.0)])
@pytest.mark.parametrize("func", ["GL_LESS", "GL_NOTEQUAL"])
def test_polygon_offset_fill(check, factor, units, func):
    def scene(gl, glu):
        gl.glDepthFunc(getattr(gl, func))
        _coplanar(gl, "GL_POLYGON_OFFSET_FILL", factor, units)
    _check(check, scene)


@pytest.mark.parametrize("mode,cap", [("GL_LINE", "GL_POLYGON_OFFSET_LINE"),
                                      ("GL_POINT", "GL_POLYGON_OFFSET_POINT"),
                                      ("GL_LINE", "GL_POLYGON_OFFSET_FILL")])
@pytest.mark.parametrize("factor,units", [(0.0, 0.0), (-1.0, -1.0), (-2.0, 0.0), (0.0, -3.0)])
@pytest.mark.parametrize("func", ["GL_LESS"])
def test_polygon_offset_of_outlines(check, mode, cap, factor, units, func):
    """Outlines and points of a polygon over the same polygon filled: the
    offset is the polygon's (its depth slope), applied where that mode's
    enable is on (GL_POLYGON_OFFSET_FILL does not move outlines)."""
    def scene(gl, glu):
        gl.glDepthFunc(getattr(gl, func))
        gl.glPointSize(3.0)
        _coplanar(gl, cap, factor, units, mode)
    _check(check, scene)


@pytest.mark.parametrize("when", ["at_once", "later"])
def test_polygon_offset_after_smooth_lines(check, when):
    """GL_POLYGON_OFFSET_FILL on the first polygons after smooth lines, with
    GL_LINE_SMOOTH turned off (fuzz seed 71): llvmpipe's aaline stage binds
    the previous rasterizer back on the next change (renderer._aaline_rebind),
    which core's first draw would take.  (Mesa drops the offset too unless a
    draw comes between: here the color inside glBegin/glEnd splits its draw;
    README.)"""
    def scene(gl, glu):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LINE_SMOOTH)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(0.9, -0.9)
        gl.glVertex2f(0.8, 0.9)
        gl.glEnd()
        gl.glDisable(gl.GL_LINE_SMOOTH)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glPolygonOffset(0.0, 2.0)
        if when == "later":
            gl.glRectf(-0.9, -0.9, -0.6, -0.6)
        for emission, offset in (((1.0, 0.2, 0.1, 1.0), True), ((0.1, 1.0, 0.3, 1.0), False)):
            (gl.glEnable if offset else gl.glDisable)(gl.GL_POLYGON_OFFSET_FILL)
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_EMISSION, emission)
            gl.glBegin(gl.GL_QUADS)  # (the second, unmoved, wins GL_LESS)
            gl.glVertex2f(-0.5, -0.5)
            gl.glVertex2f(0.5, -0.5)
            gl.glColor4f(0.0, 1.0, 1.0, 0.0)
            gl.glVertex2f(0.5, 0.5)
            gl.glVertex2f(-0.5, 0.5)
            gl.glEnd()
    expected = _check(check, scene, 32, 32)
    assert expected[16, 16, 1] == 255  # (the unmoved quad's green)


def test_hidden_line_outlines(check):
    """The Red Book's hidden-line removal: filled polygons pushed back with
    GL_POLYGON_OFFSET_FILL, their outlines drawn on top."""
    def scene(gl, glu):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -3.5)
        gl.glRotatef(35.0, 1.0, 1.0, 0.0)
        faces = [((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)),
                 ((1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)),
                 ((-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1))]
        for pass_ in ("fill", "line"):
            if pass_ == "fill":
                gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
                gl.glPolygonOffset(1.0, 1.0)
                gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
            else:
                gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
                gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
            gl.glBegin(gl.GL_QUADS)
            for k, face in enumerate(faces):
                gl.glColor3f(*((0.2 + 0.2 * k, 0.3, 0.5) if pass_ == "fill" else (1, 1, 1)))
                for v in face:
                    gl.glVertex3f(*v)
            gl.glEnd()
    _check(check, scene)


# -- state ------------------------------------------------------------------------
def _compare(fn, backend):
    expected = testing.run_mesa(fn)
    actual = testing.run_fixedfunc(fn, backend)
    assert repr(actual) == repr(expected)
    return expected


def _get_all(gl):
    out = []
    for name, getter in (("GL_LINE_STIPPLE_PATTERN", gl.glGetIntegerv),
                         ("GL_LINE_STIPPLE_REPEAT", gl.glGetIntegerv),
                         ("GL_POLYGON_OFFSET_FACTOR", gl.glGetFloatv),
                         ("GL_POLYGON_OFFSET_UNITS", gl.glGetFloatv),
                         ("GL_POINT_SIZE_MIN", gl.glGetFloatv),
                         ("GL_POINT_SIZE_MAX", gl.glGetFloatv),
                         ("GL_POINT_FADE_THRESHOLD_SIZE", gl.glGetFloatv),
                         ("GL_POINT_DISTANCE_ATTENUATION", gl.glGetFloatv),
                         ("GL_POINT_SPRITE_COORD_ORIGIN", gl.glGetIntegerv),
                         ("GL_LINE_STIPPLE", gl.glIsEnabled),
                         ("GL_POLYGON_STIPPLE", gl.glIsEnabled),
                         ("GL_POLYGON_OFFSET_FILL", gl.glIsEnabled),
                         ("GL_LINE_SMOOTH", gl.glIsEnabled)):
        value = getter(getattr(gl, name))
        out.append((name, np.asarray(value).tolist(), np.asarray(value).dtype.kind))
    out.append(("stipple", np.asarray(gl.glGetPolygonStipple()).tolist()))
    out.append(("error", int(gl.glGetError())))
    return out


def _errors(gl, calls):
    out = []
    for call in calls:
        try:
            call()
            out.append(0)
        except gl.GLError as exc:
            out.append(int(exc.err))
    return out


def test_defaults(backend):
    _compare(lambda gl, glu: _get_all(gl), backend)


def test_values_and_errors(backend):
    def fn(gl, glu):
        errors = _errors(gl, [
            lambda: gl.glLineStipple(0, 0xF0F0),       # factor clamped to 1
            lambda: gl.glLineStipple(300, 0x1234),     # ... and to 256
            lambda: gl.glLineStipple(3, 0x1C47),
            lambda: gl.glPolygonOffset(1.25, -2.5),
            lambda: gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, -1.0),
            lambda: gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 2.0),
            lambda: gl.glPointParameterf(gl.GL_POINT_SIZE_MAX, -0.5),
            lambda: gl.glPointParameteri(gl.GL_POINT_SIZE_MAX, 40),
            lambda: gl.glPointParameterf(gl.GL_POINT_FADE_THRESHOLD_SIZE, -2.0),
            lambda: gl.glPointParameterf(gl.GL_POINT_FADE_THRESHOLD_SIZE, 3.5),
            lambda: gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.5, 0.25, 0.125)),
            lambda: gl.glPointParameteriv(gl.GL_POINT_DISTANCE_ATTENUATION, [2, 0, 1]),
            lambda: gl.glPointParameteri(gl.GL_POINT_SPRITE_COORD_ORIGIN, gl.GL_LOWER_LEFT),
            lambda: gl.glPointParameteri(gl.GL_POINT_SPRITE_COORD_ORIGIN, gl.GL_FRONT),
            lambda: gl.glPointParameterf(gl.GL_POINT_SIZE, 2.0),
            lambda: gl.glPointParameteri(gl.GL_LINE_WIDTH, 2),
            lambda: gl.glPolygonStipple(np.arange(128, dtype=np.uint8)),
        ])
        return errors, _get_all(gl)
    _compare(fn, backend)


def test_inside_begin_end(backend):
    def fn(gl, glu):
        gl.glBegin(gl.GL_TRIANGLES)
        errors = _errors(gl, [lambda: gl.glLineStipple(2, 0x0F0F),
                              lambda: gl.glPolygonOffset(1.0, 1.0),
                              lambda: gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 2.0),
                              gl.glEnd])
        return errors, _get_all(gl)
    _compare(fn, backend)


@pytest.mark.parametrize("store", [(), (("GL_PACK_LSB_FIRST", 1),), (("GL_PACK_SKIP_ROWS", 1),
                                   ("GL_PACK_SKIP_PIXELS", 3), ("GL_PACK_ALIGNMENT", 8))])
def test_get_polygon_stipple_pack_state(backend, store):
    def fn(gl, glu):
        gl.glPolygonStipple(np.arange(128, dtype=np.uint8) * 7)
        for name, value in store:
            gl.glPixelStorei(getattr(gl, name), value)
        out = np.zeros(512, np.uint8)
        gl.glGetPolygonStipple(out)
        return out.tolist(), np.asarray(gl.glGetPolygonStipple()).tolist() if not store else 0
    _compare(fn, backend)


def test_attrib_groups_and_lists(backend):
    def fn(gl, glu):
        out = []
        gl.glLineStipple(4, 0xAAAA)
        gl.glPolygonOffset(2.0, 3.0)
        gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 1.5)
        gl.glPolygonStipple(np.full(128, 0x55, np.uint8))
        gl.glPushAttrib(gl.GL_LINE_BIT | gl.GL_POLYGON_BIT | gl.GL_POINT_BIT
                        | gl.GL_POLYGON_STIPPLE_BIT)
        gl.glLineStipple(7, 0x00FF)
        gl.glPolygonOffset(-1.0, -1.0)
        gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 4.0)
        gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.0, 1.0, 0.0))
        gl.glPolygonStipple(np.full(128, 0x0F, np.uint8))
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        out.append(_get_all(gl))
        gl.glPopAttrib()
        out.append(_get_all(gl))
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glLineStipple(9, 0x1111)
        gl.glPolygonOffset(0.5, 0.25)
        gl.glPointParameterf(gl.GL_POINT_FADE_THRESHOLD_SIZE, 6.0)
        gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, -3.0)  # compiled, an error when run
        gl.glPolygonStipple(np.full(128, 0x33, np.uint8))
        gl.glEndList()
        out.append(_get_all(gl))
        out.append(_errors(gl, [lambda: gl.glCallList(lst)]))
        out.append(_get_all(gl))
        return out
    _compare(fn, backend)


def test_point_bit_restores_coord_replace(backend):
    """GL_POINT_BIT holds every unit's GL_COORD_REPLACE (Mesa's
    Point.CoordReplace; fuzz seed 6040): popped back, on both units."""
    def fn(gl, glu):
        out = []
        gl.glActiveTexture(gl.GL_TEXTURE1)
        gl.glTexEnvi(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE, 1)
        gl.glPushAttrib(gl.GL_POINT_BIT)
        gl.glTexEnvi(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE, 0)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glTexEnvi(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE, 1)
        gl.glPopAttrib()
        for unit in (gl.GL_TEXTURE0, gl.GL_TEXTURE1):
            gl.glActiveTexture(unit)
            out.append(int(gl.glGetTexEnviv(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE)))
        assert out == [0, 1]
        return out
    _compare(fn, backend)


def test_enables_warn_no_more():
    import warnings

    from fixedfunc import gl
    from fixedfunc.context import Context
    ctx = Context(8, 8)
    try:
        with ctx, warnings.catch_warnings():
            warnings.simplefilter("error")
            for cap in ("GL_LINE_SMOOTH", "GL_LINE_STIPPLE", "GL_POLYGON_STIPPLE",
                        "GL_POLYGON_OFFSET_FILL", "GL_POINT_SPRITE", "GL_POINT_SMOOTH",
                        "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT",
                        "GL_POLYGON_SMOOTH"):
                gl.glEnable(getattr(gl, cap))
    finally:
        ctx.release()
