"""Every glBegin mode, flat and smooth, against Mesa's fixed-function pipeline."""
import math

import pytest

MODES = ["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
         "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]

# A different colour at every vertex, so the provoking vertex shows.
PALETTE = [(1.0, 0.1, 0.1), (0.1, 1.0, 0.1), (0.1, 0.2, 1.0), (1.0, 1.0, 0.1),
           (1.0, 0.1, 1.0), (0.1, 1.0, 1.0), (0.9, 0.6, 0.2), (0.4, 0.2, 0.8),
           (0.6, 0.9, 0.5), (0.95, 0.95, 0.95)]


def _vertices(mode):
    """Vertices laid out so each mode draws something well-formed."""
    if mode in ("GL_TRIANGLE_STRIP", "GL_QUAD_STRIP"):
        return [(-0.9 + 0.45 * (i // 2), -0.6 if i % 2 else 0.6) for i in range(10)]
    if mode == "GL_TRIANGLE_FAN":
        pts = [(0.0, -0.2)]
        pts += [(0.8 * math.cos(a), -0.2 + 0.8 * math.sin(a))
                for a in [math.radians(10 + 32 * k) for k in range(6)]]
        return pts
    if mode in ("GL_POLYGON",):
        return [(0.8 * math.cos(math.radians(90 + 60 * k)), 0.8 * math.sin(math.radians(90 + 60 * k)))
                for k in range(6)]
    if mode == "GL_QUADS":
        return [(-0.9, -0.9), (-0.1, -0.8), (-0.2, -0.1), (-0.8, -0.2),
                (0.1, 0.1), (0.9, 0.2), (0.8, 0.9), (0.2, 0.8)]
    if mode == "GL_TRIANGLES":
        return [(-0.9, -0.9), (0.0, -0.8), (-0.5, 0.0), (0.1, 0.0), (0.9, 0.1), (0.5, 0.9)]
    # points and lines: a zig-zag over the frame
    return [(-0.8 + 0.2 * i, -0.7 if i % 3 == 0 else (0.7 if i % 3 == 1 else 0.0)) for i in range(9)]


def _on_pixel_edges(vs, size, step=(1 / 32, 1 / 32)):
    """``vs`` moved to where a point of ``size`` sits on pixel edges: a whole
    window coordinate for odd sizes, a half one for even (``step``: NDC per
    window pixel under the scene's transform; 1/32 in a 64-pixel frame).
    There Mesa's legacy points, snapped to the pixel grid, and core GL's
    sprites at the same place cover different pixels; elsewhere they agree,
    and a test could not tell them apart (tests/test_exact.py)."""
    half = 0.0 if size % 2 else 0.5
    sx, sy = step
    return [((round(x / sx - half) + half) * sx, (round(y / sy - half) + half) * sy)
            for x, y in vs]


def _draw(gl, mode, flat, extra=0, points_on_edges=False):
    vs = _vertices(mode)
    if points_on_edges:  # (test_polygon_mode's halves: a window pixel is 1/16)
        vs = _on_pixel_edges(vs, 5, (1 / 16, 1 / 32))
    gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)
    gl.glPointSize(5.0)
    gl.glLineWidth(3.0)
    gl.glBegin(getattr(gl, mode))
    for i, (x, y) in enumerate(vs + vs[:extra]):
        gl.glColor3f(*PALETTE[i % len(PALETTE)])
        gl.glVertex2f(x, y)
    gl.glEnd()


@pytest.mark.parametrize("flat", [False, True], ids=["smooth", "flat"])
@pytest.mark.parametrize("mode", MODES)
def test_mode(check, mode, flat):
    check(lambda gl, glu: _draw(gl, mode, flat))


INCOMPLETE = {"GL_LINES": 1, "GL_TRIANGLES": 2, "GL_QUADS": 3, "GL_QUAD_STRIP": 1}


@pytest.mark.parametrize("mode", sorted(INCOMPLETE))
def test_leftover_vertices_are_dropped(check, mode):
    # The extra vertices would make a visible primitive if they were kept.
    check(lambda gl, glu: _draw(gl, mode, True, extra=INCOMPLETE[mode]))


@pytest.mark.parametrize("mode,count", [("GL_LINES", 1), ("GL_TRIANGLES", 2), ("GL_QUADS", 3),
                                        ("GL_POLYGON", 2), ("GL_LINE_STRIP", 1)])
def test_too_few_vertices_draw_nothing_but_keep_state(check, mode, count):
    def scene(gl, glu):
        gl.glBegin(getattr(gl, mode))
        for i in range(count):
            gl.glColor3f(0.2 * i, 0.5, 0.9)
            gl.glVertex2f(0.1 * i, 0.2)
        gl.glEnd()
        # The colour set inside the empty primitive is still current.
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(-1, -1)
        gl.glVertex2f(1, -1)
        gl.glVertex2f(0, 1)
        gl.glEnd()
    check(scene)


def test_many_pairs_batch_into_one_draw(backend):
    """Consecutive glBegin/glEnd pairs with equal state are one draw call,
    even when the program sets that state again between them."""
    import fixedfunc
    from fixedfunc import gl, testing

    def scene(gl_, glu):
        for k in range(50):
            gl_.glViewport(0, 0, 64, 64)
            gl_.glDepthMask(gl_.GL_TRUE)
            gl_.glPolygonMode(gl_.GL_FRONT_AND_BACK, gl_.GL_FILL)
            gl_.glShadeModel(gl_.GL_SMOOTH)
            gl_.glTranslatef(0.0, 0.0, 0.0)  # matrices never end a batch
            x = -1 + 0.04 * k
            gl_.glBegin(gl_.GL_QUADS)
            gl_.glColor3f(k / 50.0, 0.5, 1 - k / 50.0)
            gl_.glVertex2f(x, -0.5)
            gl_.glVertex2f(x + 0.03, -0.5)
            gl_.glVertex2f(x + 0.03, 0.5)
            gl_.glVertex2f(x, 0.5)
            gl_.glEnd()

    expected = testing.render_mesa(scene, 64, 64)
    with fixedfunc.headless(64, 64, backend=backend) as ctx:
        scene(gl, None)
        actual = ctx.read_array()
        assert ctx.stats["draws"] == 1
    ctx.release()
    testing.assert_images_match(expected, actual, f"batched-{backend}")


@pytest.mark.parametrize("front,back", [("GL_LINE", "GL_LINE"), ("GL_POINT", "GL_POINT"),
                                        ("GL_FILL", "GL_LINE"), ("GL_LINE", "GL_FILL"),
                                        ("GL_POINT", "GL_LINE"), ("GL_FILL", "GL_POINT")])
@pytest.mark.parametrize("mode", ["GL_QUADS", "GL_POLYGON", "GL_TRIANGLE_STRIP", "GL_QUAD_STRIP"])
def test_polygon_mode(check, mode, front, back):
    """Unfilled polygons outline the polygon, not its triangles; front and
    back faces each take their own mode."""
    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, front))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, back))
        # Left half as given, right half mirrored, so both facings show.
        for sx in (1.0, -1.0):
            gl.glPushMatrix()
            gl.glTranslatef(-0.5 * sx, 0.0, 0.0)
            gl.glScalef(0.5 * sx, 1.0, 1.0)
            _draw(gl, mode, False, points_on_edges="GL_POINT" in (front, back))
            gl.glPopMatrix()
    check(scene)


@pytest.mark.parametrize("flat", [False, True], ids=["smooth", "flat"])
def test_polygon_mode_line_takes_polygon_colour_when_flat(check, flat):
    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        _draw(gl, "GL_POLYGON", flat)
    check(scene)


@pytest.mark.parametrize("cull", ["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"])
@pytest.mark.parametrize("front_face", ["GL_CCW", "GL_CW"])
@pytest.mark.parametrize("fill", ["GL_FILL", "GL_LINE"])
def test_culling(check, cull, front_face, fill):
    def scene(gl, glu):
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(getattr(gl, cull))
        gl.glFrontFace(getattr(gl, front_face))
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, fill))
        # A counter-clockwise quad on the left, a clockwise one on the right,
        # and a point that is never culled so the frame is never blank.
        gl.glBegin(gl.GL_QUADS)
        for (x, y) in [(-0.9, -0.5), (-0.1, -0.5), (-0.1, 0.5), (-0.9, 0.5),
                       (0.1, -0.5), (0.1, 0.5), (0.9, 0.5), (0.9, -0.5)]:
            gl.glColor3f(0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.7)
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glPointSize(4)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0.0, 0.9)
        gl.glEnd()
    check(scene)


def test_wide_lines_and_large_points(check):
    def scene(gl, glu):
        for size, y in ((1.0, -0.6), (2.0, -0.2), (7.0, 0.2), (12.5, 0.6)):
            gl.glPointSize(size)
            gl.glLineWidth(size)
            gl.glBegin(gl.GL_POINTS)
            gl.glColor3f(1, size / 13.0, 0)
            gl.glVertex2f(*_on_pixel_edges([(-0.6, y)], round(size))[0])
            gl.glEnd()
            gl.glBegin(gl.GL_LINES)
            gl.glColor3f(0, size / 13.0, 1)
            gl.glVertex2f(-0.2, y)
            gl.glVertex2f(0.8, y + 0.1)
            gl.glEnd()
    check(scene)


def test_vertex_forms_2_3_4(check):
    def scene(gl, glu):
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0, 0)
        gl.glVertex2f(-0.9, -0.9)
        gl.glVertex3f(-0.1, -0.9, 0.5)
        gl.glVertex4f(-0.25, -0.05, 0.0, 0.5)  # w = 0.5 doubles x and y
        gl.glColor3f(0, 1, 0)
        gl.glVertex2i(0, 0)
        gl.glVertex3d(0.9, 0.0, 0.0)
        gl.glVertex4s(1, 2, 0, 2)
        gl.glColor3f(0, 0, 1)
        gl.glVertex2fv([-0.9, 0.1])
        gl.glVertex3dv((-0.2, 0.1, 0.0))
        gl.glVertex4iv([-1, 2, 0, 2])
        gl.glEnd()
    check(scene)


@pytest.mark.parametrize("mode", ["GL_POLYGON", "GL_QUADS", "GL_TRIANGLES", "GL_TRIANGLE_FAN",
                                  "GL_TRIANGLE_STRIP", "GL_QUAD_STRIP"])
@pytest.mark.parametrize("polygon_mode", ["GL_LINE", "GL_POINT"])
def test_edge_flags(check, mode, polygon_mode):
    """glEdgeFlag hides the edges that start at unflagged vertices (the spec
    says strips and fans ignore it; Mesa applies it to them as well)."""
    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, polygon_mode))
        gl.glPointSize(4)
        gl.glLineWidth(2)
        vs = _vertices(mode)
        if polygon_mode == "GL_POINT":
            vs = _on_pixel_edges(vs, 4)
        gl.glBegin(getattr(gl, mode))
        for i, (x, y) in enumerate(vs):
            gl.glEdgeFlag(gl.GL_FALSE if i % 3 == 1 else gl.GL_TRUE)
            gl.glColor3f(*PALETTE[i % len(PALETTE)])
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glEdgeFlag(gl.GL_TRUE)
    check(scene)


def test_edge_flag_state(backend):
    from fixedfunc import testing

    def fn(gl, glu):
        out = [gl.glGetBooleanv(gl.GL_EDGE_FLAG)]
        gl.glEdgeFlag(gl.GL_FALSE)
        out.append(gl.glGetBooleanv(gl.GL_EDGE_FLAG))
        gl.glPushAttrib(gl.GL_CURRENT_BIT)
        gl.glEdgeFlagv([1])
        out.append(gl.glGetBooleanv(gl.GL_EDGE_FLAG))
        gl.glPopAttrib()
        out.append(gl.glGetBooleanv(gl.GL_EDGE_FLAG))
        return [int(v) for v in out]
    assert testing.run_mesa(fn) == testing.run_fixedfunc(fn, backend) == [1, 0, 1, 0]


# -- which diagonal a smooth quad is split along, clipped or not ---------------
#
# llvmpipe splits a smooth, filled quad along one diagonal when it draws it
# directly and along the other when the quad goes through its draw pipeline,
# which happens for indexed draws (glDrawElements, display lists) and for the
# vertex chunks of non-indexed ones (immediate mode, glDrawArrays) that hold a
# vertex outside the clip volume.  These scenes give every vertex a very
# different colour, so a quad split the wrong way differs over half its area.
#
# They are compared exactly, against the usual reference (Mesa drawing into
# its pbuffer).  fixedfunc draws its frame the way Mesa draws a window's or a
# pbuffer's, first row at the top (GL_UPPER_LEFT clip control, see
# Renderer.__init__), so llvmpipe's triangle setup rounds every interpolated
# colour as it does there.

QUAD_COLOURS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1),
                (0.2, 0.2, 0.2)]


def check_exact(scene, backend, name, width=96, height=96):
    from fixedfunc import testing
    expected = testing.render_mesa(scene, width, height)
    actual = testing.render_fixedfunc(scene, width, height, backend)
    testing.assert_images_match(expected, actual, f"{name}-{backend}", max_off_fraction=0.0,
                                off_threshold=0, max_mean=1.0)


def _quad_grid(poke=None):
    """16 quads in a 4x4 grid; ``poke`` = (quad, vertex, axis, value) moves
    one vertex (x, y, z or w) out of the clip volume."""
    quads = []
    for k in range(16):
        r, c = divmod(k, 4)
        x0, y0 = -1 + 0.5 * c, -1 + 0.5 * r
        quads.append([[x0 + 0.05, y0 + 0.05, 0, 1], [x0 + 0.45, y0 + 0.1, 0, 1],
                      [x0 + 0.4, y0 + 0.45, 0, 1], [x0 + 0.1, y0 + 0.4, 0, 1]])
    if poke is not None:
        quad, vertex, axis, value = poke
        quads[quad][vertex][axis] = value
    return quads


def _draw_quads(gl, quads, mode, how):
    m = getattr(gl, mode)
    verts = [v for q in quads for v in q]
    colours = [QUAD_COLOURS[i % 8] for i in range(len(verts))]
    if how in ("immediate", "pairs", "list"):
        groups = [quads] if how != "pairs" else [[q] for q in quads]
        for group in groups:
            gl.glBegin(m)
            for i, v in enumerate(v for q in group for v in q):
                gl.glColor3f(*QUAD_COLOURS[i % 8])
                gl.glVertex4f(*v)
            gl.glEnd()
        return
    import numpy as np
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(4, gl.GL_FLOAT, 0, np.array(verts, np.float32))
    gl.glColorPointer(3, gl.GL_FLOAT, 0, np.array(colours, np.float32))
    if mode == "GL_QUAD_STRIP":  # one strip per quad
        for k in range(len(quads)):
            if how == "arrays":
                gl.glDrawArrays(m, 4 * k, 4)
            else:
                gl.glDrawElements(m, 4, gl.GL_UNSIGNED_INT,
                                  np.arange(4 * k, 4 * k + 4, dtype=np.uint32))
    elif how == "arrays":
        gl.glDrawArrays(m, 0, len(verts))
    else:
        gl.glDrawElements(m, len(verts), gl.GL_UNSIGNED_INT, np.arange(len(verts), dtype=np.uint32))


POKES = {"inside": None, "x": (15, 2, 0, 1.3), "y": (14, 2, 1, 1.3), "near": (5, 2, 2, -1.5),
         "far": (5, 2, 2, 1.5), "w<0": (5, 2, 3, -0.5)}


@pytest.mark.parametrize("mode,how", [(m, h) for m in ("GL_QUADS", "GL_QUAD_STRIP")
                                      for h in ("immediate", "pairs", "arrays", "elements", "list")
                                      if (m, h) != ("GL_QUAD_STRIP", "immediate")])
@pytest.mark.parametrize("poke", sorted(POKES))
def test_quads_split_like_mesa_clipped_or_not(backend, poke, mode, how):
    """One vertex outside the clip volume (on x, y, the near or far plane, or
    behind the eye) makes Mesa split every quad of that draw the pipeline's
    way; drawn as quad strips the split shows where the strip overlaps itself
    (bow-tie quads)."""
    # As a quad strip, a, b, c, d is the quad a, b, d, c: its two triangles
    # overlap, and which is drawn last shows.
    # (Quad strips are one strip per quad: "pairs" draws them in one batch.)
    quads = _quad_grid(POKES[poke])

    def scene(gl, glu):
        if how == "list":
            n = gl.glGenLists(1)
            gl.glNewList(n, gl.GL_COMPILE)
            _draw_quads(gl, quads, mode, "immediate" if mode == "GL_QUADS" else "pairs")
            gl.glEndList()
            gl.glCallList(n)
        else:
            _draw_quads(gl, quads, mode, how)
    check_exact(scene, backend, f"quad-split-{poke}-{mode}-{how}")


# States under which llvmpipe hands filled triangles to its draw pipeline
# (rasterization.uses_pipeline), and controls that leave them on its direct path.
PIPELINE_STATES = {
    "point_smooth+offset_fill": (True, ["GL_POINT_SMOOTH", "GL_POLYGON_OFFSET_FILL"]),
    "line_smooth+offset_line": (True, ["GL_LINE_SMOOTH", "GL_POLYGON_OFFSET_LINE"]),
    "point_smooth+offset_point": (True, ["GL_POINT_SMOOTH", "GL_POLYGON_OFFSET_POINT"]),
    "line_smooth+two_side": (True, ["GL_LINE_SMOOTH", "two_side"]),
    "offset_fill": (False, ["GL_POLYGON_OFFSET_FILL"]),
    "point_smooth": (False, ["GL_POINT_SMOOTH"]),
    "point_smooth+two_side_unlit": (False, ["GL_POINT_SMOOTH", "two_side_unlit"]),
}


@pytest.mark.parametrize("how", ["immediate", "list", "arrays"])
@pytest.mark.parametrize("state", sorted(PIPELINE_STATES))
def test_quads_split_the_pipeline_way_under_smooth_points_or_lines(backend, state, how):
    """Smooth points or lines make llvmpipe leave polygon offset and two-sided
    lighting to the draw module, whose pipeline then splits quads (1, 2, 4),
    (2, 3, 4): a quad whose (1, 2, 3) and (1, 3, 4) halves have no area is
    drawn then (fuzz seed 9139: 60 pixels and their depth), and bow-tie quad
    strips show which half lands last."""
    import numpy as np
    pipeline, enables = PIPELINE_STATES[state]
    strips = _quad_grid()

    def scene(gl, glu):
        for name in enables:
            if name.startswith("two_side"):
                if name == "two_side":
                    gl.glEnable(gl.GL_LIGHTING)
                    gl.glEnable(gl.GL_LIGHT0)
                gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
            else:
                gl.glEnable(getattr(gl, name))
        gl.glEnable(gl.GL_DEPTH_TEST)
        degenerate = [(0.0, 0.0, 0.0, 1.0), (0.0, 0.9, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0),
                      (0.5, 0.0, 0.0, 1.0)]
        gl.glColor3f(1.0, 0.5, 0.2)
        if how == "arrays":
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glVertexPointer(4, gl.GL_FLOAT, 0, np.array(degenerate, np.float32))
            gl.glDrawArrays(gl.GL_QUADS, 0, 4)
            gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        else:
            if how == "list":
                n = gl.glGenLists(1)
                gl.glNewList(n, gl.GL_COMPILE)
            gl.glBegin(gl.GL_QUADS)
            for v in degenerate:
                gl.glVertex4f(*v)
            gl.glEnd()
            if how == "list":
                gl.glEndList()
                gl.glCallList(n)
        _draw_quads(gl, strips[:6], "GL_QUAD_STRIP", "pairs" if how != "arrays" else how)
    check_exact(scene, backend, f"pipeline-split-{state}-{how}", 48, 48)
    # Mesa draws the degenerate quad's (1, 2, 4) half (the top right quarter)
    # exactly when the pipeline is engaged (always for a list: Mesa replays it
    # as an indexed draw): the cases tell the two paths apart.
    from fixedfunc import testing
    drawn = int((testing.render_mesa(scene, 48, 48)[:24, 24:, :3] != 0).any(-1).sum())
    assert (drawn > 20) if pipeline or how == "list" else (drawn == 0)



FLAT_QUAD_COLORS = {
    # state: whether Mesa's fragment program reads a color varying (a flat
    # input: the provoking-last split) or none (the direct split)
    "current_color": False, "secondary_unsummed": False, "fog_coords": False,
    "color_array_off": False, "vertex_colors": True, "secondary_summed": True,
}


@pytest.mark.parametrize("how", ["immediate", "arrays"])
def test_flat_quads_split_by_their_color_varyings(backend, how):
    """Under GL_FLAT a quad is split provoking-last, (1, 2, 4), (2, 3, 4),
    only where Mesa's fragment program reads a color varying: with the
    primary color the current value (glColor before glBegin, no color
    array, unlit) and no secondary color summed per vertex, llvmpipe sees no
    flat input and splits it (1, 2, 3), (1, 3, 4) as smooth quads.  The
    texture coordinates interpolate across that diagonal (fuzz seed 80228:
    684 pixels, predates this session)."""
    import numpy as np
    corners = [(-0.9, -0.85), (0.8, -0.9), (0.9, 0.8), (-0.8, 0.9)]
    coords = [(0.0, 0.0), (0.9, 0.1), (0.1, 0.8), (0.266, 0.32)]
    colors = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)]

    def scene(gl, glu):
        gl.glShadeModel(gl.GL_FLAT)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 3, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        (np.arange(96) * 37 % 256).astype(np.uint8))
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
        for k, state in enumerate(sorted(FLAT_QUAD_COLORS)):
            gl.glLoadIdentity()
            gl.glTranslatef(-2.0 / 3 + (k % 3) * 2.0 / 3, -0.5 + (k // 3), 0.0)
            gl.glScalef(0.3, 0.45, 1.0)
            gl.glColor3f(0.9, 0.8, 0.7)
            for cap in ("GL_FOG", "GL_COLOR_SUM"):
                gl.glDisable(getattr(gl, cap))
            if state == "fog_coords":
                gl.glEnable(gl.GL_FOG)
            if state == "secondary_summed":
                gl.glEnable(gl.GL_COLOR_SUM)
            vertex_colors = state == "vertex_colors"
            if how == "arrays" and state != "secondary_unsummed" and state != "fog_coords":
                scene.keep = arrays = [np.array(a, np.float32) for a in (corners, coords, colors)]
                gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
                gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
                gl.glVertexPointer(2, gl.GL_FLOAT, 0, arrays[0])
                gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, arrays[1])
                if vertex_colors or state == "secondary_summed":
                    array = gl.GL_COLOR_ARRAY if vertex_colors else gl.GL_SECONDARY_COLOR_ARRAY
                    gl.glEnableClientState(array)
                    (gl.glColorPointer if vertex_colors else gl.glSecondaryColorPointer)(
                        3, gl.GL_FLOAT, 0, arrays[2])
                gl.glDrawArrays(gl.GL_QUADS, 0, 4)
                for array in (gl.GL_VERTEX_ARRAY, gl.GL_TEXTURE_COORD_ARRAY, gl.GL_COLOR_ARRAY,
                              gl.GL_SECONDARY_COLOR_ARRAY):
                    gl.glDisableClientState(array)
                continue
            gl.glBegin(gl.GL_QUADS)
            for i in range(4):
                if vertex_colors:
                    gl.glColor3f(*colors[i])
                if state.startswith("secondary"):
                    gl.glSecondaryColor3f(*colors[i])
                if state == "fog_coords":
                    gl.glFogCoordf(0.3 * i)
                gl.glTexCoord2f(*coords[i])
                gl.glVertex2f(*corners[i])
            gl.glEnd()
    check_exact(scene, backend, f"flat-quad-split-{how}", 48, 32)

FLAT_QUAD_TEXENVS = {
    # state: whether Mesa's fragment program still reads the primary color
    # (per vertex here, or lit), or a secondary color (the provoking-last split)
    "rgba_replace": False, "rgb_replace": True, "textures_combined": False,
    "unit1_replace": False, "lit_replace": False, "lit_color_sum_replace": True,
}


def test_flat_quads_split_by_what_the_texenv_reads(backend):
    """The same where the texture environments decide: Mesa's fixed-function
    fragment program has no primary color input when its result does not
    depend on it (GL_REPLACE of an RGBA texture, a combiner of textures
    only, a later unit's GL_REPLACE), per-vertex or lit colors or not, and
    then llvmpipe splits flat quads (1, 2, 3), (1, 3, 4); a summed
    secondary color (lit: GL_COLOR_SUM or the separate specular color) is
    an input still (fuzz seed 71034's split, predates this session)."""
    import numpy as np
    corners = [(-0.9, -0.85), (0.8, -0.9), (0.9, 0.8), (-0.8, 0.9)]
    coords = [(0.0, 0.0), (0.9, 0.1), (0.1, 0.8), (0.266, 0.32)]
    colors = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)]
    texels = (np.arange(96) * 37 % 256).astype(np.uint8)

    def scene(gl, glu):
        gl.glShadeModel(gl.GL_FLAT)
        for unit in (1, 0):
            gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
            for name, fmt in ((1, gl.GL_RGBA), (2, gl.GL_RGB)):
                gl.glBindTexture(gl.GL_TEXTURE_2D, name)
                gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
                gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, fmt, 3, 8 if fmt == gl.GL_RGBA else 4, 0,
                                fmt, gl.GL_UNSIGNED_BYTE, texels)
            gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glEnable(gl.GL_LIGHT0)
        for k, state in enumerate(sorted(FLAT_QUAD_TEXENVS)):
            gl.glLoadIdentity()
            gl.glTranslatef(-2.0 / 3 + (k % 3) * 2.0 / 3, -0.5 + (k // 3), 0.0)
            gl.glScalef(0.3, 0.45, 1.0)
            lit = state.startswith("lit")
            (gl.glEnable if lit else gl.glDisable)(gl.GL_LIGHTING)
            (gl.glEnable if state == "lit_color_sum_replace" else gl.glDisable)(gl.GL_COLOR_SUM)
            gl.glActiveTexture(gl.GL_TEXTURE1)
            (gl.glEnable if state == "unit1_replace" else gl.glDisable)(gl.GL_TEXTURE_2D)
            gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
            gl.glActiveTexture(gl.GL_TEXTURE0)
            gl.glBindTexture(gl.GL_TEXTURE_2D, 2 if state == "rgb_replace" else 1)
            if state == "textures_combined":
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
                for pname, value in (("COMBINE_RGB", "MODULATE"), ("COMBINE_ALPHA", "ADD"),
                                     ("SOURCE1_RGB", "CONSTANT"), ("SOURCE1_ALPHA", "TEXTURE")):
                    gl.glTexEnvi(gl.GL_TEXTURE_ENV, getattr(gl, "GL_" + pname),
                                 getattr(gl, "GL_" + value))
                gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.9, 0.5, 0.7, 0.2))
            else:
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE,
                             gl.GL_MODULATE if state == "unit1_replace" else gl.GL_REPLACE)
            gl.glBegin(gl.GL_QUADS)
            for i in range(4):
                if not lit:
                    gl.glColor3f(*colors[i])
                gl.glMultiTexCoord2f(gl.GL_TEXTURE0, *coords[i])
                gl.glMultiTexCoord2f(gl.GL_TEXTURE1, *coords[3 - i])
                gl.glVertex2f(*corners[i])
            gl.glEnd()
    check_exact(scene, backend, "flat-quad-split-texenv", 48, 32)


_FLAT_VS = """varying vec4 t;
void main() {
    gl_Position = ftransform(); gl_FrontColor = gl_Color; gl_FrontSecondaryColor = 0.25 * gl_Color;
    t = gl_MultiTexCoord0;
}"""
FLAT_FRAGMENT_SHADERS = {  # reads a flat input: the provoking-last split
    "color": ("varying vec4 t; void main() { gl_FragColor = vec4(t.xy, 0.5, 1.0) * gl_Color; }",
              True),
    "secondary": ("varying vec4 t;\n"
                  "void main() { gl_FragColor = vec4(t.xy, 0.5, 1.0) + gl_SecondaryColor; }", True),
    "neither": ("varying vec4 t; void main() { gl_FragColor = vec4(t.xy, 0.5, 1.0); }", False),
}


def test_flat_quads_split_by_what_a_user_fragment_shader_reads(backend):
    """Under GL_FLAT, a user program's quads split provoking-last where its
    fragment shader reads gl_Color or gl_SecondaryColor (flat inputs), and
    (1, 2, 3), (1, 3, 4) where it reads neither, whatever the current color
    (fixedfunc gave every user program the fixed-function rule, then
    provoking-last: both predate this session); the texture coordinate
    varying shows the diagonal."""
    corners = [(-0.9, -0.85), (0.8, -0.9), (0.9, 0.8), (-0.8, 0.9)]
    coords = [(0.0, 0.0), (0.9, 0.1), (0.1, 0.8), (0.266, 0.32)]

    def scene(gl, glu):
        from test_glsl import _program
        gl.glShadeModel(gl.GL_FLAT)
        gl.glColor3f(0.9, 0.8, 0.7)
        for k, name in enumerate(sorted(FLAT_FRAGMENT_SHADERS)):
            for vertex_colors in (False, True):
                gl.glUseProgram(_program(gl, _FLAT_VS, FLAT_FRAGMENT_SHADERS[name][0]))
                gl.glLoadIdentity()
                gl.glTranslatef(-2.0 / 3 + k * 2.0 / 3, -0.5 + vertex_colors, 0.0)
                gl.glScalef(0.3, 0.45, 1.0)
                gl.glBegin(gl.GL_QUADS)
                for i in range(4):
                    if vertex_colors:
                        gl.glColor3f(0.9, 0.8 - 0.2 * i, 0.7)
                    gl.glTexCoord2f(*coords[i])
                    gl.glVertex2f(*corners[i])
                gl.glEnd()
        gl.glUseProgram(0)
    check_exact(scene, backend, "flat-quad-split-user-fs", 48, 32)


_A = [(-0.9, -0.9, 0, 1), (-0.1, -0.8, 0, 1), (-0.2, -0.1, 0, 1), (-0.8, -0.2, 0, 1)]
_B = [(0.1, 0.1, 0, 1), (0.9, 0.2, 0, 1), (0.8, 1.3, 0, 1), (0.2, 0.8, 0, 1)]  # y = 1.3: clipped
_B_INSIDE = [(0.1, 0.1, 0, 1), (0.9, 0.2, 0, 1), (0.8, 0.9, 0, 1), (0.2, 0.8, 0, 1)]


def _emit(gl, vertices, k=0):
    for i, v in enumerate(vertices):
        gl.glColor3f(*QUAD_COLOURS[(i + k) % 8])
        gl.glVertex4f(*v)


def _quads(gl, vertices, k=0):
    gl.glBegin(gl.GL_QUADS)
    _emit(gl, vertices, k)
    gl.glEnd()


def _draw_by(gl, how, mode, colours, verts):
    """``verts`` (n, 4) with ``colours`` (n, 3) as one ``mode`` primitive:
    immediate mode, glDrawArrays, glDrawElements or a display list."""
    import numpy as np
    if how in ("immediate", "list"):
        if how == "list":
            n = gl.glGenLists(1)
            gl.glNewList(n, gl.GL_COMPILE)
        gl.glBegin(getattr(gl, mode))
        for c, v in zip(colours, verts):
            gl.glColor3f(*c)
            gl.glVertex4f(*v)
        gl.glEnd()
        if how == "list":
            gl.glEndList()
            gl.glCallList(n)
        return
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(4, gl.GL_FLOAT, 0, np.asarray(verts, np.float32))
    gl.glColorPointer(3, gl.GL_FLOAT, 0, np.asarray(colours, np.float32))
    if how == "arrays":
        gl.glDrawArrays(getattr(gl, mode), 0, len(verts))
    else:
        gl.glDrawElements(getattr(gl, mode), len(verts), gl.GL_UNSIGNED_INT,
                          np.arange(len(verts), dtype=np.uint32))


def _arrays(gl, vertices):
    import numpy as np
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(4, gl.GL_FLOAT, 0, np.array(vertices, np.float32))
    gl.glColorPointer(3, gl.GL_FLOAT, 0,
                      np.array([QUAD_COLOURS[i % 8] for i in range(len(vertices))], np.float32))


def _merged(gl):  # one Mesa draw: both quads split the pipeline's way
    _quads(gl, _A)
    _quads(gl, _B, 3)


def _leftover_breaks_merge(gl):  # 6 vertices: not merged, A is drawn directly
    _quads(gl, _A + _A[:2])
    _quads(gl, _B, 3)


def _matrix_change_flushes(gl):
    _quads(gl, _A)
    gl.glTranslatef(0, 0, 0)
    _quads(gl, _B, 3)


def _new_attribute_between(gl):  # vbo_exec draws A before the normal joins its format
    _quads(gl, _A)
    gl.glNormal3f(0.0, 0.0, 1.0)  # (fuzz seeds 80601, 80686: merged, A split as B)
    _quads(gl, _B, 3)


def _new_fog_coordinate_between(gl):
    _quads(gl, _A)
    gl.glFogCoordf(0.5)
    _quads(gl, _B, 3)


def _other_mode_between(gl):
    _quads(gl, _A)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glEnd()
    _quads(gl, _B, 3)


def _leftover_outside(gl):  # incomplete quads are not drawn, nor clip-tested
    _quads(gl, _A + [(0, 5, 0, 1), (0, 6, 0, 1), (1, 5, 0, 1)])


def _own_matrix_moves_out(gl):  # each glBegin/glEnd is tested under its matrices
    _quads(gl, _A)
    gl.glPushMatrix()
    gl.glTranslatef(0, 0.3, 0)
    _quads(gl, _B_INSIDE, 3)
    gl.glPopMatrix()
    _quads(gl, [(x + 1.0, y, z, w) for x, y, z, w in _A], 5)


def _own_matrix_moves_in(gl):
    gl.glPushMatrix()
    gl.glTranslatef(0, -0.45, 0)
    _quads(gl, _B, 3)
    gl.glPopMatrix()
    _quads(gl, _A)


def _perspective(gl):
    """Corners outside x and y, a vertex in front of the near plane.

    glFrustum(-1, 1, -1, 1, 1, 10) times glTranslatef(0, 0, -2), loaded as
    one matrix: Mesa forms projection x modelview in float32, fixedfunc
    rounds the double product, and where clipping makes new vertices from
    clip coordinates that differ in the last bit, a pixel or two come out
    1/255 apart (measured); with one matrix both products are exact."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadMatrixf([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -11 / 9, -1, 0, 0, 2 * 11 / 9 - 20 / 9, 2])
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _quads(gl, [(-1.5, -1.5, 0, 1), (1.2, -1.4, 0, 1), (1.4, 1.6, 0, 1), (-1.6, 1.2, 0, 1),
                (-0.5, -0.5, 0.5, 1), (0.5, -0.5, 0.5, 1), (0.5, 0.5, 1.2, 1), (-0.5, 0.5, 0.5, 1)])


def _multi_draw(gl):  # each draw of glMultiDrawArrays decides for itself
    _arrays(gl, _A + _B)
    gl.glMultiDrawArrays(gl.GL_QUADS, [0, 4], [4, 4], 2)


def _one_draw_arrays(gl):
    _arrays(gl, _A + _B)
    gl.glDrawArrays(gl.GL_QUADS, 0, 8)


def _array_elements(gl):
    _arrays(gl, _A + _B)
    gl.glBegin(gl.GL_QUADS)
    for i in range(8):
        gl.glArrayElement(i)
    gl.glEnd()


def _lit(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glNormal3f(0.3, 0.2, 1)
    _merged(gl)


def _list_called_inside_begin_end(gl):  # Mesa replays it as immediate mode
    n = gl.glGenLists(1)
    gl.glNewList(n, gl.GL_COMPILE)
    _emit(gl, _A + _B)
    gl.glEndList()
    gl.glBegin(gl.GL_QUADS)
    gl.glCallList(n)
    gl.glEnd()


DRAW_RULES = [_merged, _leftover_breaks_merge, _matrix_change_flushes, _new_attribute_between,
              _new_fog_coordinate_between, _other_mode_between,
              _leftover_outside, _own_matrix_moves_out, _own_matrix_moves_in, _perspective,
              _multi_draw, _one_draw_arrays, _array_elements, _lit, _list_called_inside_begin_end]


@pytest.mark.parametrize("scene", DRAW_RULES, ids=[f.__name__.strip("_") for f in DRAW_RULES])
def test_clip_test_decides_per_mesa_draw(backend, scene):
    """The clip test that picks a quad's split covers one Mesa draw: a
    glDrawArrays, or a glBegin/glEnd pair merged with the GL_QUADS pairs
    before it (vbo_merge_draws) unless vbo_exec drew those first (an
    attribute new to its format), under its own matrices."""
    check_exact(lambda gl, glu: scene(gl), backend, f"clip-draw-{scene.__name__}")


_P = (0.0, 0.0, 0.0, 1.0)
# Quad strips a, b, c, d draw the quad a, b, d, c; these two overlap themselves.
_STRIP_A = [(-0.9, -0.9, 0, 1), (-0.2, -0.6, 0, 1), (-0.4, -0.75, 0, 1), _P]
_STRIP_B = [_P, (0.6, 0.2, 0, 1), (0.4, 0.05, 0, 1), (0.7, 1.3, 0, 1)]  # clipped


@pytest.mark.parametrize("mode,how,pad", [
    ("GL_QUADS", "arrays", 1022), ("GL_QUADS", "arrays", 1023),  # 4096 vertices, or 4100
    ("GL_QUADS", "immediate", 1023),
    ("GL_QUAD_STRIP", "arrays", 4092), ("GL_QUAD_STRIP", "arrays", 4094),  # chunks overlap by 2
    ("GL_QUAD_STRIP", "elements", 1020), ("GL_QUAD_STRIP", "elements", 1022),  # 1024 indices
    ("GL_QUAD_STRIP", "list", 1020), ("GL_QUAD_STRIP", "list", 1022)])
def test_clip_test_decides_per_vertex_chunk(backend, mode, how, pad):
    """Mesa clip-tests a draw a chunk at a time: 4096 vertices of a
    glDrawArrays or immediate-mode draw, 1024 indices of an indexed one (a
    display list's too), quad strip chunks overlapping by two vertices.  A
    quad a chunk before the clipped one is drawn directly."""
    import numpy as np
    if mode == "GL_QUADS":  # A, pad empty quads (degenerate, inside), B
        zero = [_P] * 4
        verts = _A + zero * pad + _B
    else:  # A starts at vertex pad; degenerate quads around it
        verts = [_STRIP_A[0]] * pad + _STRIP_A + [_P] * 100 + _STRIP_B
    colours = np.array([QUAD_COLOURS[i % 8] for i in range(len(verts))], np.float32)

    def scene(gl, glu):
        _draw_by(gl, how, mode, colours, verts)
    check_exact(scene, backend, f"clip-chunk-{mode}-{how}-{pad}")


@pytest.mark.parametrize("how", ["immediate", "arrays", "elements", "list"])
@pytest.mark.parametrize("seed", range(4))
def test_quad_strip_triangle_order_unclipped(backend, how, seed):
    """Inside the clip volume llvmpipe draws a quad strip's quad as (1, 2, 4)
    then (3, 1, 4), for every kind of draw; random strips overlap themselves
    and show the order, and the vertex rotation shows in the last bit of the
    interpolated colours."""
    import numpy as np
    rng = np.random.default_rng(seed)
    verts = rng.uniform(-0.95, 0.95, (12, 4)).astype(np.float32)
    verts[:, 2], verts[:, 3] = 0.0, 1.0
    colours = rng.uniform(0, 1, (12, 3)).astype(np.float32)

    def scene(gl, glu):
        _draw_by(gl, how, "GL_QUAD_STRIP", colours, verts)
    check_exact(scene, backend, f"strip-order-{how}-{seed}")


@pytest.mark.parametrize("clipped", [False, True])
@pytest.mark.parametrize("how", ["immediate", "list", "arrays"])
def test_flat_quad_strip_triangle_order(backend, how, clipped):
    """Under GL_FLAT too llvmpipe's direct path draws a quad strip's quad as
    (1, 2, 4) then (3, 1, 4) (lp_setup_vbuf.c: both end with the provoking
    vertex 4), the pipeline's order reversed (taken when a vertex is outside
    the clip volume): flat colours are one per quad, but texture coordinates
    are interpolated, and where a strip overlaps itself the texels of the
    half drawn last show."""
    import numpy as np
    rng = np.random.default_rng(7)
    verts = rng.uniform(-0.95, 0.95, (12, 4)).astype(np.float32)
    verts[:, 2], verts[:, 3] = 0.0, 1.0
    if clipped:  # (one quad more, half outside)
        verts = np.vstack([verts, [(0.5, 0.9, 0, 1), (1.4, 0.5, 0, 1)]]).astype(np.float32)
    colours = rng.uniform(0.5, 1, (14, 3)).astype(np.float32)
    coords = rng.uniform(0, 1, (14, 2)).astype(np.float32)
    texels = rng.integers(0, 256, (4, 4, 3), dtype=np.uint8)

    def scene(gl, glu):
        gl.glShadeModel(gl.GL_FLAT)
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB,
                        gl.GL_UNSIGNED_BYTE, texels)
        gl.glEnable(gl.GL_TEXTURE_2D)
        if how == "arrays":
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_COLOR_ARRAY)
            gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
            gl.glVertexPointer(4, gl.GL_FLOAT, 0, verts)
            gl.glColorPointer(3, gl.GL_FLOAT, 0, colours)
            gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, coords)
            gl.glDrawArrays(gl.GL_QUAD_STRIP, 0, len(verts))
            return
        if how == "list":
            gl.glNewList(1, gl.GL_COMPILE)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for c, t, v in zip(colours, coords, verts):
            gl.glColor3f(*c)
            gl.glTexCoord2f(*t)
            gl.glVertex4f(*v)
        gl.glEnd()
        if how == "list":
            gl.glEndList()
            gl.glCallList(1)
    check_exact(scene, backend, f"flat-strip-order-{how}", 48, 48)


# -- where a legacy point lands, to the pixel ----------------------------------
#
# llvmpipe places a non-sprite point from its window position in 1/256 pixel
# fixed point, rounded to nearest, after a viewport transform done with a
# fused multiply-add in the window's y-down frame (lp_setup_point.c,
# draw_llvm.c).  A point within 1/512 pixel below a pixel edge lands past it;
# these scenes put points on both sides of that line, and of the lines where
# fused and unfused arithmetic disagree, and compare exactly with Mesa's
# window (pbuffer) rendering.

def check_points_exact(scene, backend, name, width=48, height=48):
    from fixedfunc import testing
    testing.check_scene(scene, width, height, backend, name=f"{name}", max_off_fraction=0.0,
                        off_threshold=0, max_mean=1.0)


# x (NDC, a 48-pixel viewport) where x * 24 + 24 rounded once and rounded
# twice put the point in different pixels (found by search, float32 values).
FMA_SENSITIVE_X = (-0.8750814, -0.83341473, -0.20841476, -0.083414756, 0.20825191,
                   0.37491852, 0.6249185, 0.8749185)


def _edge_points(w, shift=0.0):
    """(x, y, z, w) clip positions around pixel edges of a 48x48 window (around
    pixel centres with ``shift`` 0.5: the edges of even-sized points' grid)."""
    pts = []
    offsets = (-1 / 512 - 1e-5, -1 / 512 + 1e-5, -1e-4, 0.0, 1e-4, 1 / 512)
    for i, dx in enumerate(offsets):
        for j, dy in enumerate(offsets):
            xw, yw = 4 + shift + 7 * i + dx, 4 + shift + 7 * j + dy
            pts.append(((xw / 24 - 1) * w, (yw / 24 - 1) * w, 0.0, w))
    for k, x in enumerate(FMA_SENSITIVE_X):
        y = (44 + 0.5 - 24) / 24 if k % 2 else (2 + 0.5 - 24) / 24
        pts.append((x, y, 0.0, 1.0))
    return pts


@pytest.mark.parametrize("w", [1.0, 1.37])
@pytest.mark.parametrize("size", [1.0, 2.0, 3.0, 4.0])
def test_points_land_on_llvmpipes_pixels(backend, size, w):
    pts = _edge_points(w)

    def scene(gl, glu):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for k, p in enumerate(pts):
            gl.glColor3f(*PALETTE[k % len(PALETTE)])
            gl.glVertex4f(*p)
        gl.glEnd()
    check_points_exact(scene, backend, f"points-edges-{size}-{w}")


@pytest.mark.parametrize("size", [1.0, 2.0, 3.0])
def test_points_at_the_viewports_edges(backend, size):
    """A point just inside the viewport's edge may round past it, and Mesa
    draws it there; one just outside is clipped, whatever its size."""
    vx, vy, vw, vh = 5, 7, 31, 33

    def ndc(win, origin, extent):
        return (win - origin) / extent * 2 - 1

    def scene(gl, glu):
        gl.glViewport(vx, vy, vw, vh)
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for k, d in enumerate((-1e-3, -1e-4, 1e-4, 1e-3)):
            gl.glColor3f(*PALETTE[k])
            for t in (9.5, 15.5, 21.5 + k):
                gl.glVertex2f(ndc(vx + vw + d, vx, vw), ndc(vy + t, vy, vh))   # right
                gl.glVertex2f(ndc(vx + d, vx, vw), ndc(vy + t + 2, vy, vh))    # left
                gl.glVertex2f(ndc(vx + t, vx, vw), ndc(vy + vh + d, vy, vh))   # top
                gl.glVertex2f(ndc(vx + t + 2, vx, vw), ndc(vy + d, vy, vh))    # bottom
        gl.glEnd()
    check_points_exact(scene, backend, f"points-viewport-edges-{size}")


@pytest.mark.parametrize("size", [1.0, 2.0, 3.0])
def test_polygon_points_land_on_llvmpipes_pixels(backend, size):
    """glPolygonMode(GL_POINT) puts its points where GL_POINTS would; with
    the back faces filled, the fill pass keeps the GL viewport."""
    pts = _edge_points(1.0, 0.5 if size % 2 == 0 else 0.0)[:36]

    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT, gl.GL_POINT)
        gl.glPointSize(size)
        gl.glBegin(gl.GL_TRIANGLES)
        for k in range(2, 30, 6):
            gl.glColor3f(*PALETTE[k % len(PALETTE)])
            for p in (pts[k], pts[k + 6], pts[k + 1]):   # counter-clockwise: front
                gl.glVertex4f(*p)
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLES)                       # clockwise: back, filled
        gl.glColor3f(0.3, 0.6, 0.9)
        for x, y in ((0.5, -0.9), (0.5, -0.5), (0.9, -0.9)):
            gl.glVertex2f(x, y)
        gl.glEnd()
    check_points_exact(scene, backend, f"polygon-points-{size}")
