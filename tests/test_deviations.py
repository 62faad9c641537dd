"""Where Mesa 22.3 departs from the spec, fixedfunc follows the spec.

Each test shows the Mesa behaviour (so it notices if Mesa changes), and
checks fixedfunc against a reference built from Mesa renders or queries that
avoid the bug.  The README's deviation list names each of them.
"""
import numpy as np
import pytest

from fixedfunc import testing

import geometry


def _lit_scene(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.4, 1.0, 0.0])


def _quad(gl, x0, y0, x1, y1):
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0, 0, 1)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex2f(x, y)
    gl.glEnd()


def _material(gl):
    return np.asarray(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)).tolist()


def _matches_reference(backend, name, scene, reference, query=True, size=32):
    """Mesa draws ``scene`` (and, with ``query``, answers its queries)
    differently from ``reference``, a form of it that avoids the bug; and
    fixedfunc's ``scene`` is Mesa's ``reference``, exactly."""
    if query:
        expected = testing.run_mesa(reference)
        assert testing.run_mesa(scene) != expected
        assert testing.run_fixedfunc(scene, backend) == expected
    expected_pixels = testing.render_mesa(reference, size, size)
    if not query:
        assert (testing.render_mesa(scene, size, size) != expected_pixels).any()
    testing.assert_images_match(expected_pixels, testing.render_fixedfunc(scene, size, size, backend),
                                f"{name}-{backend}", max_off_fraction=0, off_threshold=0,
                                max_mean=1e-9)


# -- glPopAttrib(GL_LIGHTING_BIT) and the materials ----------------------------
def _pop_lighting(change_material=True):
    def scene(gl, glu):
        # No glMaterial and no drawing before the push: what Mesa needs to go
        # wrong.
        gl.glPushAttrib(gl.GL_LIGHTING_BIT)
        if change_material:
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.9, 0.1, 0.1, 1.0])
        gl.glPopAttrib()
        _lit_scene(gl)
        _quad(gl, -0.9, -0.9, 0.9, 0.9)
        return _material(gl)
    return scene


def test_pop_attrib_lighting_bit_restores_the_materials(backend):
    """GL 2.1 table 6.11: the material properties are GL_LIGHTING_BIT state.
    Mesa 22.3 does not restore them when neither glMaterial nor a draw came
    before the push; the reference leaves out the glMaterial the pop undoes."""
    assert testing.run_mesa(_pop_lighting())[:3] == pytest.approx([0.9, 0.1, 0.1])
    expected = testing.run_mesa(_pop_lighting(False))
    assert expected[:3] == pytest.approx([0.8, 0.8, 0.8])
    actual = testing.run_fixedfunc(_pop_lighting(), backend)
    assert actual == expected
    testing.assert_images_match(
        testing.render_mesa(_pop_lighting(False), 48, 48),
        testing.render_fixedfunc(_pop_lighting(), 48, 48, backend),
        f"pop-lighting-{backend}", max_off_fraction=0, off_threshold=0, max_mean=1e-9)


# -- glColor3 after glColor4 inside one primitive -----------------------------
def _color3_after_color4(explicit_alpha):
    def scene(gl, glu):
        def color3(r, g, b):
            if explicit_alpha:
                gl.glColor4f(r, g, b, 1.0)
            else:
                gl.glColor3f(r, g, b)  # alpha is 1 again (GL 2.1 section 2.7)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        # The sequence Mesa needs to go wrong: a glColor4 inside a primitive,
        # a glColor3 after it...
        gl.glBegin(gl.GL_POINTS)
        gl.glColor4f(1.0, 0.0, 0.0, 0.5)
        gl.glVertex2f(0.5, -0.5)
        gl.glEnd()
        color3(0.0, 1.0, 0.0)
        # ...then glColor4 and glColor3 inside one primitive.
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor4f(1.0, 0.2, 0.2, 0.5)
        gl.glVertex2f(-0.9, -0.9)
        color3(0.2, 1.0, 0.2)
        gl.glVertex2f(0.0, -0.9)
        gl.glVertex2f(-0.45, 0.0)
        gl.glEnd()
        # The current color after glEnd is the last one set: opaque.
        _quad(gl, 0.1, 0.1, 0.9, 0.9)
        return np.asarray(gl.glGetFloatv(gl.GL_CURRENT_COLOR)).tolist()
    return scene


def test_color3_after_color4_inside_a_primitive_sets_alpha_to_one(backend):
    """Mesa 22.3 keeps the earlier alpha (0.5) as the current color when
    glColor3 follows glColor4 between glBegin and glEnd, once a glColor4
    inside an earlier primitive was followed by a glColor3 outside one."""
    assert testing.run_mesa(_color3_after_color4(False))[3] == 0.5
    expected = testing.run_mesa(_color3_after_color4(True))
    assert expected[3] == 1.0
    assert testing.run_fixedfunc(_color3_after_color4(False), backend) == expected
    testing.assert_images_match(
        testing.render_mesa(_color3_after_color4(True), 48, 48),
        testing.render_fixedfunc(_color3_after_color4(False), 48, 48, backend),
        f"color3-after-color4-{backend}", max_off_fraction=0, off_threshold=0, max_mean=1e-9)


# -- glMaterialf with a vector pname -------------------------------------------
def _materialf(vector_form):
    def fn(gl, glu):
        out = []
        for pname in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION"):
            if vector_form:
                gl.glMaterialfv(gl.GL_FRONT, getattr(gl, pname), [0.5, 0.0, 0.0, 0.0])
            else:
                gl.glMaterialf(gl.GL_FRONT, getattr(gl, pname), 0.5)
            out.append(np.asarray(gl.glGetMaterialfv(gl.GL_FRONT, getattr(gl, pname))).tolist())
        return out
    return fn


def test_materialf_with_a_vector_pname_pads_with_zeros(backend):
    """Mesa reads three floats past glMaterialf's one (uninitialized memory:
    the values vary from run to run); fixedfunc takes (param, 0, 0, 0), as
    Mesa's own glLightf does."""
    expected = testing.run_mesa(_materialf(True))
    assert testing.run_fixedfunc(_materialf(False), backend) == expected


# -- display lists ---------------------------------------------------------------
def _timeline(steps):
    import test_semantics
    return test_semantics._timeline(steps, pixels=True)


TRIANGLE = [("glVertex3f", (-0.5, -0.5, 0)), ("glVertex3f", (0.5, -0.5, 0)),
            ("glVertex3f", (0.0, 0.5, 0))]


@pytest.mark.parametrize("mode", ["GL_QUADS", "GL_QUAD_STRIP"])
def test_three_vertex_quads_in_a_list_draw_nothing(backend, mode):
    """An incomplete quad is dropped (GL 2.1 section 2.6.1).  Mesa 22.3
    draws a list whose only primitive is a GL_QUADS or GL_QUAD_STRIP of
    exactly three vertices as a triangle; the reference does not call it."""
    square = [("glVertex3f", (x, y, 0)) for x, y in ((-0.9, -0.9), (-0.6, -0.9), (-0.6, -0.6),
                                                     (-0.9, -0.6))]
    if mode == "GL_QUAD_STRIP":
        square = [square[0], square[1], square[3], square[2]]
    quad = [("glBegin", (mode,))] + square + [("glEnd", ())]
    three = [("glBegin", (mode,))] + TRIANGLE + [("glEnd", ())]
    lists = [("glNewList", ("L0", "GL_COMPILE"))] + quad + [("glEndList", ()),
                                                            ("glNewList", ("L1", "GL_COMPILE"))]
    lists += three + [("glEndList", ())]
    listed = lists + [("glCallList", ("L0",)), ("glCallList", ("L1",))]
    reference = lists + [("glCallList", ("L0",))]
    buggy = testing.run_mesa(_timeline(listed), 32, 32)[2]
    expected = testing.run_mesa(_timeline(reference), 32, 32)[2]
    assert (buggy != expected).any()  # Mesa draws the triangle
    actual = testing.run_fixedfunc(_timeline(listed), backend, 32, 32)[2]
    testing.assert_images_match(expected, actual, f"three-vertex-{mode}-{backend}",
                                max_off_fraction=0, off_threshold=0, max_mean=1e-9)


# -- Mesa's display-list compiler (vbo_save), found by the fuzzer ----------------------
def _lines_list(mode, call):
    """A list whose primitive sets a normal only after its first vertex."""
    def fn(gl, glu):
        from OpenGL.error import GLError as PyGLError
        import fixedfunc
        out = []
        gl.glNewList(1, getattr(gl, mode))
        gl.glBegin(gl.GL_LINES)
        gl.glColor3f(1.0, 0.5, 0.0)
        gl.glVertex2f(-0.9, -0.5)
        gl.glNormal3f(0, 1, 0)
        gl.glVertex2f(0.9, 0.5)
        gl.glEnd()
        try:
            gl.glShadeModel(gl.GL_FLAT)
            out.append(None)
        except (PyGLError, fixedfunc.GLError) as exc:
            out.append(int(exc.err))
        gl.glEndList()
        if call:
            gl.glCallList(1)
        out.append(int(gl.glGetIntegerv(gl.GL_SHADE_MODEL)))
        return out
    return fn


def test_compile_and_execute_with_a_new_attribute_mid_primitive(backend):
    """GL_COMPILE_AND_EXECUTE runs each command as it is compiled.  Mesa 22.3,
    when a primitive of such a list sets an attribute after its first vertex
    (or one, or a vertex size, its earlier primitives did not use), takes the
    next command for one inside glBegin/glEnd and rejects it.  The reference
    compiles the same list with GL_COMPILE and calls it."""
    assert testing.run_mesa(_lines_list("GL_COMPILE_AND_EXECUTE", False)) == [0x0502, 0x1D01]
    expected = testing.run_mesa(_lines_list("GL_COMPILE", True))
    assert expected == [None, 0x1D00]
    assert testing.run_fixedfunc(_lines_list("GL_COMPILE_AND_EXECUTE", False), backend) == expected
    testing.assert_images_match(
        testing.render_mesa(_lines_list("GL_COMPILE", True), 32, 32),
        testing.render_fixedfunc(_lines_list("GL_COMPILE_AND_EXECUTE", False), 32, 32, backend),
        f"cae-new-attribute-{backend}", max_off_fraction=0, off_threshold=0, max_mean=1e-9)


def _dangling(inside):
    """A color set in a primitive with no vertex, then a matrix change and
    a triangle, all in a list."""
    def scene(gl, glu):
        gl.glNewList(2, gl.GL_COMPILE)
        gl.glBegin(gl.GL_LINE_LOOP)
        if inside:
            gl.glColor4f(0.4, 0.7, 0.8, 0.8)
        gl.glEnd()
        if not inside:
            gl.glColor4f(0.4, 0.7, 0.8, 0.8)
        gl.glRotatef(-42, 1, 0, 1)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(-0.5, -0.5)
        gl.glVertex2f(0.5, -0.5)
        gl.glVertex2f(0.0, 0.5)
        gl.glEnd()
        gl.glEndList()
        gl.glCallList(2)
        return gl.glGetFloatv(gl.GL_CURRENT_COLOR).tolist()
    return scene


def test_attribute_in_an_empty_list_primitive_is_current(backend):
    """An attribute between glBegin and glEnd sets the current value, vertex
    or not (GL 2.1 section 2.7).  In a list, Mesa 22.3 leaves garbage as the
    current color there (and draws the next primitive with it) once a matrix
    change follows; the reference sets the color outside the primitive."""
    _matches_reference(backend, "dangling-attribute", _dangling(True), _dangling(False))


def _line_loop(material_at):
    """A line loop with a glMaterial before vertex ``material_at`` (4: after
    the last one; None: after glEnd)."""
    def scene(gl, glu):
        gl.glBegin(gl.GL_LINE_LOOP)
        for i, (x, y) in enumerate(((-0.038, 0.826), (0.787, -0.195), (-0.253, 0.387),
                                    (-0.7, -0.6))):
            if i == material_at:
                gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 22.7)
            gl.glVertex2f(x, y)
        if material_at == 4:
            gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 22.7)
        gl.glEnd()
        if material_at is None:
            gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 22.7)
    return scene


@pytest.mark.parametrize("material_at", [3, 4])
def test_material_inside_a_line_loop_keeps_it_whole(backend, material_at):
    """Mesa 22.3 loses segments of a GL_LINE_LOOP when glMaterial comes
    after its third vertex; the reference calls glMaterial after glEnd (with
    lighting off the material changes nothing drawn)."""
    _matches_reference(backend, f"line-loop-material-{material_at}", _line_loop(material_at),
                       _line_loop(None), query=False)


def _list_color(reset_after):
    """A color before a matrix change and a primitive that sets another."""
    def scene(gl, glu):
        gl.glNewList(7, gl.GL_COMPILE)
        gl.glColor3f(0.16, 0.22, 0.45)
        gl.glPushMatrix()
        gl.glTranslatef(0.0, 0.0, 0.0)
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        gl.glColor4f(0.8, 0.1, 0.25, 1.0)
        gl.glVertex2f(-0.9, -0.9)
        gl.glVertex2f(0.0, -0.9)
        gl.glVertex2f(-0.45, 0.0)
        gl.glEnd()
        gl.glPopMatrix()
        gl.glEndList()
        gl.glCallList(7)
        if reset_after:
            gl.glColor4f(0.8, 0.1, 0.25, 1.0)
        # Drawn with the current color: the primitive's last one.
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(0.1, 0.1)
        gl.glVertex2f(0.9, 0.1)
        gl.glVertex2f(0.5, 0.9)
        gl.glEnd()
        return gl.glGetFloatv(gl.GL_CURRENT_COLOR).tolist()
    return scene


def test_current_values_set_in_a_list_primitive_last(backend):
    """After a list, the current values are the last ones it set.  Mesa 22.3
    reverts to a color the list set before a matrix change and its primitive;
    the reference sets the primitive's color again after the call."""
    _matches_reference(backend, "list-current-values", _list_color(False), _list_color(True))


# -- glColorMaterial right after a glColor --------------------------------------
def _color_material_change(draw_between):
    def fn(gl, glu):
        gl.glEnable(gl.GL_COLOR_MATERIAL)  # tracks ambient and diffuse
        gl.glColor4f(0.6, 0.3, 0.2, 0.5)
        if draw_between:
            gl.glBegin(gl.GL_POINTS)
            gl.glVertex2f(2.0, 2.0)  # outside the frame
            gl.glEnd()
        gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE)  # ambient stops tracking
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [1.0, 1.0, 1.0, 1.0])
        gl.glColor4f(0.1, 0.1, 0.1, 1.0)
        _quad(gl, -0.9, -0.9, 0.9, 0.9)
        return np.asarray(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT)).tolist()
    return fn


def test_color_material_keeps_the_last_tracked_color(backend):
    """A property that stops tracking the current color keeps the last color
    it tracked (GL 2.1 section 2.14.3).  Mesa 22.3 updates tracked materials
    lazily: when glColorMaterial follows a glColor with no vertex between, the
    property reverts to the color before it (here the default white).  The
    reference draws an off-screen point between the two."""
    assert testing.run_mesa(_color_material_change(False)) == [1.0, 1.0, 1.0, 1.0]
    expected = testing.run_mesa(_color_material_change(True))
    assert expected == pytest.approx([0.6, 0.3, 0.2, 0.5])
    assert testing.run_fixedfunc(_color_material_change(False), backend) == expected
    testing.assert_images_match(
        testing.render_mesa(_color_material_change(True), 32, 32),
        testing.render_fixedfunc(_color_material_change(False), 32, 32, backend),
        f"color-material-change-{backend}", max_off_fraction=0, off_threshold=0, max_mean=1e-9)


def _back_material_inside(inside):
    def scene(gl, glu):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        if not inside:
            gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, [0.319, 0.558, 0.349, 1.0])
        gl.glBegin(gl.GL_TRIANGLES)  # clockwise: its back faces the viewer
        gl.glVertex2f(-0.9, 0.9)
        if inside:
            gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, [0.319, 0.558, 0.349, 1.0])
        gl.glVertex2f(0.0, 0.0)
        gl.glVertex2f(-0.9, 0.0)
        gl.glEnd()
    return scene


def test_back_material_between_begin_and_end(backend):
    """A back material set between glBegin and glEnd applies from the next
    vertex on; here the whole triangle's back is seen unlit by light 0
    (ambient only).  Mesa 22.3's back faces come out saturated green and
    blue; the reference sets the same material before glBegin (the first
    vertex's back color then differs from the spec's in neither: the light
    does not reach the back, so the diffuse does not show)."""
    _matches_reference(backend, "back-material-inside", _back_material_inside(True),
                       _back_material_inside(False), query=False)


def _back_material_before(flush):
    def scene(gl, glu):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glBegin(gl.GL_TRIANGLES)  # one vertex: draws nothing, sets the material
        gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, [0.0, 0.6, 0.5, 1.0])
        gl.glVertex2f(0.0, 0.0)
        gl.glEnd()
        if flush:
            gl.glFlush()
        gl.glBegin(gl.GL_TRIANGLES)  # clockwise: its back faces the viewer
        gl.glVertex2f(-0.9, 0.9)
        gl.glVertex2f(0.9, 0.0)
        gl.glVertex2f(-0.9, -0.9)
        gl.glEnd()
    return scene


def test_back_material_between_begin_and_end_reaches_the_next_draws(backend):
    """The saturated back faces reach the following glBegin/glEnd, which sets
    no material, until Mesa flushes (test_lighting's scenes flush); the
    reference flushes in between."""
    _matches_reference(backend, "back-material-next", _back_material_before(False),
                       _back_material_before(True), query=False)


def _spheres_in_a_list(normal_first):
    def scene(gl, glu):
        bare, flat = glu.gluNewQuadric(), glu.gluNewQuadric()
        glu.gluQuadricNormals(bare, glu.GLU_NONE)
        glu.gluQuadricNormals(flat, glu.GLU_FLAT)
        gl.glNewList(7, gl.GL_COMPILE)
        if normal_first:
            gl.glNormal3f(0.0, 0.0, 1.0)  # unlit: changes nothing drawn
        glu.gluSphere(bare, 0.474, 10, 5)
        glu.gluSphere(flat, 0.349, 6, 4)
        gl.glEndList()
        gl.glCallList(7)
    return scene


def test_quadric_normals_after_geometry_without_in_a_list(backend):
    """The README's new-attribute-in-a-list bug reached through GLU: a
    quadric with normals after one without, in one list, loses Mesa some
    triangles; the reference sets a normal at the start of the list."""
    _matches_reference(backend, "glu-normals-in-list", _spheres_in_a_list(False),
                       _spheres_in_a_list(True), query=False, size=48)


# -- glEnable(GL_COLOR_MATERIAL) and the current color --------------------------
def _enable_color_material(color_again):
    def scene(gl, glu):
        _lit_scene(gl)
        gl.glColor3f(*((1.0, 1.0, 1.0) if color_again else (0.2, 0.9, 0.3)))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [1.0, 0.0, 0.0, 1.0])
        gl.glEnable(gl.GL_COLOR_MATERIAL)  # GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE
        if color_again:
            gl.glColor3f(0.2, 0.9, 0.3)
        _quad(gl, -0.9, -0.9, 0.9, 0.9)
        return _material(gl)
    return scene


def test_enabling_color_material_tracks_the_current_color_at_once(backend):
    """GL 2.1 section 2.14.3: while GL_COLOR_MATERIAL is enabled the tracked
    properties are the current color, so enabling it takes the color current
    then (the Red Book's colormat enables it before any glColor).  Mesa 22.3
    waits for the next glColor that changes the color and draws with the old
    glMaterial meanwhile; the reference sets the color after the enable."""
    assert testing.run_mesa(_enable_color_material(False))[:3] == pytest.approx([1.0, 0.0, 0.0])
    _matches_reference(backend, "enable-color-material", _enable_color_material(False),
                       _enable_color_material(True))


# -- the lit raster position ------------------------------------------------------------
def _lit_raster(eye_space):
    def scene(gl, glu):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.5, 0.5, 1.0, 1.0])  # positional, eye space
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.75)
        gl.glNormal3f(0.0, 0.0, 1.0)
        if eye_space:
            gl.glRasterPos3f(0.375, -0.25, -0.5)  # where the translation puts it, exactly
        else:
            gl.glTranslatef(0.25, -0.5, -0.5)
            gl.glRasterPos3f(0.125, 0.25, 0.0)
        gl.glBitmap(12, 12, 0, 0, 0, 0, b"\xff\xf0\x00\x00" * 12)  # rows padded to 4 bytes
        return np.asarray(gl.glGetFloatv(gl.GL_CURRENT_RASTER_COLOR)).tolist()
    return scene


def test_raster_position_is_lit_at_its_eye_space_position(backend):
    """GL 2.1 section 2.13: the raster position is lit like a vertex, at its
    eye coordinates.  Mesa 22.3's shade_rastpos is handed the object-space
    position, which matters for positional lights (and local viewers) under a
    modelview that moves it; the reference issues the eye-space position
    under an identity modelview."""
    _matches_reference(backend, "lit-raster-position", _lit_raster(False), _lit_raster(True))


@pytest.mark.parametrize("growth", ["new color", "new texture coordinate", "larger vertex",
                                    "short primitive, new color"])
def test_list_format_growth_then_array_draw_closes_its_primitives(backend, growth):
    """A list whose vertex format grows after it holds a vertex, then draws
    arrays: after glCallList Mesa is still inside a glBegin/glEnd, so it
    refuses the next glBegin (fuzz seed 50054).  The list's primitives all
    ended; fixedfunc's next glBegin/glEnd is fine, as Mesa's is for the
    same list whose format does not grow."""
    def scene(grows):
        def run(gl, glu):
            verts = np.array([[0.1 * i, 0.05 * i, 0.0] for i in range(10)], np.float32)
            gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glNewList(6, gl.GL_COMPILE)
            gl.glBegin(gl.GL_POINTS)
            gl.glNormal3f(0.8, -0.3, -0.6)
            gl.glVertex2f(0.5, 0.0)
            gl.glEnd()
            gl.glBegin(gl.GL_TRIANGLES)
            if grows and "color" in growth:
                gl.glColor4f(0.1, 0.2, 0.3, 1.0)
            if grows and "texture" in growth:
                gl.glTexCoord2f(0.1, 0.2)
            if "short" in growth:
                gl.glVertex2f(0.5, 0.5)
            elif grows and "larger" in growth:
                for v in ((0, 0, 0), (-0.5, 0, 0), (0, -0.5, 0)):
                    gl.glVertex3f(*v)
            else:
                for v in ((0, 0), (-0.5, 0), (0, -0.5)):
                    gl.glVertex2f(*v)
            gl.glEnd()
            gl.glDrawArrays(gl.GL_LINE_STRIP, 2, 2)
            gl.glEndList()
            gl.glCallList(6)
            out = [int(gl.glGetError())]
            try:
                gl.glBegin(gl.GL_LINE_LOOP)
                gl.glEnd()
                out.append(0)
            except Exception as exc:  # PyOpenGL reports glBegin's error at glEnd
                out.append(int(exc.err))
            return out
        return run
    assert testing.run_mesa(scene(True)) == [0, 0x0502]  # the bug
    assert testing.run_mesa(scene(False)) == [0, 0]      # no growth, no bug
    assert testing.run_fixedfunc(scene(True), backend) == [0, 0]


@pytest.mark.parametrize("query_first", [False, True])
def test_color_material_is_not_reverted_by_a_current_color_query(backend, query_first):
    """glMaterial, then GL_COLOR_MATERIAL and a glColor: the tracked
    properties are the color (section 2.14.3), whatever is queried first.
    Mesa puts the glMaterial value back into the ambient once
    GL_CURRENT_COLOR is queried (its vbo still holds the glMaterial as a
    current attribute and copies it over; fuzz seed 110556)."""
    def scene(query):
        def run(gl, glu):
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, [0.28, 0.158, 0.146, 0.503])
            gl.glEnable(gl.GL_COLOR_MATERIAL)
            gl.glColor4f(0.0, 1.0, 0.0, 1.0)
            if query:
                gl.glGetFloatv(gl.GL_CURRENT_COLOR)
            return [round(float(c), 6) for c in gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT)]
        return run
    green = [0.0, 1.0, 0.0, 1.0]
    assert testing.run_mesa(scene(False)) == green
    assert testing.run_mesa(scene(True)) == [0.28, 0.158, 0.146, 0.503]  # the bug
    assert testing.run_fixedfunc(scene(query_first), backend) == green


# -- pixel rectangles -------------------------------------------------------------
def _smooth_frame(gl):
    """A 16x16 frame of many colors (a smooth-shaded quad)."""
    gl.glViewport(0, 0, 16, 16)
    gl.glBegin(gl.GL_QUADS)
    for color, vertex in (((1, 0, 0, 0.1), (-1, -1)), ((0, 1, 0.3, 1), (1, -1)),
                          ((0.2, 0.5, 1, 0.6), (1, 1)), ((1, 1, 1, 0), (-1, 1))):
        gl.glColor4f(*color)
        gl.glVertex2f(*vertex)
    gl.glEnd()


def _transfer_on(gl):
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_BLUE_BIAS, 0.25)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, 4, [0.9, 0.1, 0.6, 0.3])
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)


def _transfer_off(gl):
    gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_BLUE_BIAS, 0.0)
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 0)


def _copy_tex_under_transfer(copy):
    """glCopyTexImage2D, then glCopyTexSubImage2D, under scale, bias and
    GL_MAP_COLOR; with ``copy`` False the same through glReadPixels (which
    applies the transfer) and glTexImage2D / glTexSubImage2D without it."""
    def run(gl, glu):
        _smooth_frame(gl)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        out = []
        for internal in (gl.GL_RGBA, gl.GL_RGB5_A1, gl.GL_LUMINANCE):
            gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
            _transfer_on(gl)
            if copy:
                gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 1, 2, 8, 6, 0)
                gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 9, 5, 3, 2)
                _transfer_off(gl)
            else:
                image = gl.glReadPixels(1, 2, 8, 6, gl.GL_RGBA, gl.GL_FLOAT)
                sub = gl.glReadPixels(9, 5, 3, 2, gl.GL_RGBA, gl.GL_FLOAT)
                _transfer_off(gl)
                gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 8, 6, 0, gl.GL_RGBA, gl.GL_FLOAT,
                                image)
                gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 3, 2, gl.GL_RGBA, gl.GL_FLOAT, sub)
            out.append(np.asarray(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA,
                                                   gl.GL_UNSIGNED_BYTE)).tobytes())
        return out
    return run


def test_copy_tex_image_applies_the_pixel_transfer_to_every_row(backend):
    """glCopyTexImage / glCopyTexSubImage under pixel transfer store the
    transferred pixels (section 3.8.2); Mesa's fallback_copy_texsubimage
    (which the transfer forces) stores only the region's top row, into the
    texture's first row of the region, and zeros in the others."""
    _matches_reference(backend, "copy_tex_transfer", _copy_tex_under_transfer(True),
                       _copy_tex_under_transfer(False))


def _redrawn_depth(same_buffer):
    """The same depth image drawn twice with glDrawPixels, the second time
    under depth scale and bias; from one buffer, or from a copy."""
    def run(gl, glu):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_ALWAYS)
        image = np.random.default_rng(2).uniform(0, 1, (6, 7)).astype(np.float32)
        gl.glWindowPos2i(1, 1)
        gl.glDrawPixels(7, 6, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, image)
        gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 0.5)
        gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.25)
        gl.glWindowPos2i(9, 1)
        gl.glDrawPixels(7, 6, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT,
                        image if same_buffer else image.copy())
        gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 1.0)
        gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.0)
        gl.glDisable(gl.GL_DEPTH_TEST)
        depth = np.asarray(gl.glReadPixels(0, 0, 16, 8, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT))
        gl.glWindowPos2i(0, 0)  # (and the depth shown as colors)
        gl.glDrawPixels(16, 8, gl.GL_LUMINANCE, gl.GL_FLOAT, np.ascontiguousarray(depth))
        return np.asarray(gl.glReadPixels(0, 0, 16, 8, gl.GL_DEPTH_COMPONENT,
                                          gl.GL_UNSIGNED_INT)).tobytes()
    return run


def test_draw_pixels_takes_the_transfer_of_each_call(backend):
    """glDrawPixels(GL_DEPTH_COMPONENT) again from the same buffer after a
    change of depth scale and bias draws the new depth; Mesa's drawpixels
    cache (same pointer, same contents) draws the texture made the first
    time, unscaled."""
    _matches_reference(backend, "drawpixels_cache", _redrawn_depth(True), _redrawn_depth(False))


def _depth_texture_read(scaled):
    """glGetTexImage(GL_DEPTH_COMPONENT) of depth textures in several
    types, under depth scale and bias or not."""
    def run(gl, glu):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        depth = np.random.default_rng(3).uniform(0, 1, (3, 5)).astype(np.float32)
        out = []
        for internal in (gl.GL_DEPTH_COMPONENT, gl.GL_DEPTH_COMPONENT16):
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 5, 3, 0, gl.GL_DEPTH_COMPONENT,
                            gl.GL_FLOAT, depth)
            if scaled:
                gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 0.5)
                gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.25)
            for read in (gl.GL_FLOAT, gl.GL_UNSIGNED_SHORT, gl.GL_UNSIGNED_BYTE):
                out.append(np.asarray(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT,
                                                       read)).tobytes())
            gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 1.0)
            gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.0)
        _smooth_frame(gl)  # (something to compare the frames by)
        return out
    return run


def test_get_tex_image_of_depth_applies_no_pixel_transfer(backend):
    """glGetTexImage performs no pixel transfer (section 6.1.4); Mesa's
    get_tex_depth scales and biases depth reads (_mesa_pack_depth_span),
    except where get_tex_memcpy takes them (a GL_DEPTH_COMPONENT16 texture
    read as GL_UNSIGNED_SHORT)."""
    scaled = testing.run_mesa(_depth_texture_read(True))
    plain = testing.run_mesa(_depth_texture_read(False))
    assert [s == p for s, p in zip(scaled, plain)] == [False] * 4 + [True] + [False]
    _matches_reference(backend, "depth_get_tex_image", _depth_texture_read(True),
                       _depth_texture_read(False))


def _swapped_depth_stencil(swap, preswapped=False):
    """glDrawPixels(GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8) under
    GL_UNPACK_SWAP_BYTES and GL_MAP_STENCIL (or its words swapped by hand,
    without either); the depth-stencil words read back."""
    def run(gl, glu):
        from test_pixel_rect import _draw_raw, _read_zs
        gl.glClearStencil(0x21)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, swap)
        gl.glPixelMapuiv(gl.GL_PIXEL_MAP_S_TO_S, 4, [200, 17, 99, 5])
        gl.glPixelTransferi(gl.GL_MAP_STENCIL, swap)
        words = np.random.default_rng(1).integers(0, 2**32, (6, 7), dtype=np.uint64)
        words = words.astype(np.uint32)
        gl.glWindowPos2i(2, 3)
        _draw_raw(gl, 7, 6, 0x84F9, 0x84FA, words.byteswap() if preswapped else words)
        gl.glPixelTransferi(gl.GL_MAP_STENCIL, 0)
        gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, 0)
        return np.frombuffer(_read_zs(gl, 0x84FA), np.uint32).tolist()
    return run


def test_swapped_depth_stencil_pixels_swap_the_depth(backend):
    """GL_UNPACK_SWAP_BYTES swaps a GL_UNSIGNED_INT_24_8 image's words
    (section 3.6.4); Mesa's texstore swaps them for the stencil (and maps
    it: no memcpy then) but takes _mesa_unpack_depth_span's shortcut
    (src >> 8) for the depth, unswapped.  The reference: the depth of the
    words swapped by hand, the stencil of Mesa's swapped draw."""
    swapped = np.array(testing.run_mesa(_swapped_depth_stencil(1), 32, 32), np.uint32)
    by_hand = np.array(testing.run_mesa(_swapped_depth_stencil(0, True), 32, 32), np.uint32)
    assert ((swapped >> 8) != (by_hand >> 8)).any()  # the bug
    assert ((swapped & 0xFF) != (by_hand & 0xFF)).any()  # (the stencil map applies)
    expected = ((by_hand >> 8) << 8) | (swapped & 0xFF)
    actual = testing.run_fixedfunc(_swapped_depth_stencil(1), backend, 32, 32)
    assert actual == expected.tolist()


def _stencil_bitmap(as_bytes):
    """A GL_STENCIL_INDEX image of GL_BITMAP (LSB first, a skipped pixel),
    or the same indices (0 and 1) as GL_UNSIGNED_BYTE; the stencil buffer
    read back, and shown."""
    def run(gl, glu):
        gl.glClearStencil(0x21)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        bits = np.random.default_rng(4).integers(0, 256, (6, 2), dtype=np.uint8)
        indices = np.unpackbits(bits, axis=1, bitorder="little")[:, 1:12]
        gl.glPixelZoom(2.0, 2.0)
        gl.glWindowPos2i(3, 2)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        if as_bytes:
            gl.glDrawPixels(11, 6, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE,
                            np.ascontiguousarray(indices))
        else:
            gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
            gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 1)
            gl.glDrawPixels(11, 6, gl.GL_STENCIL_INDEX, gl.GL_BITMAP, bits)
            gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 0)
            gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)
        gl.glPixelZoom(1.0, 1.0)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        stencil = np.frombuffer(bytes(gl.glReadPixels(0, 0, 32, 32, gl.GL_STENCIL_INDEX,
                                                      gl.GL_UNSIGNED_BYTE)), np.uint8)
        gl.glWindowPos2i(0, 0)
        gl.glDrawPixels(32, 32, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, stencil * 100)
        return stencil.tolist()
    return run


def test_stencil_pixels_of_gl_bitmap(backend):
    """glDrawPixels(GL_STENCIL_INDEX, GL_BITMAP) writes the bits as indices
    0 and 1 (section 3.6.4); Mesa 22.3 never returns from it (its stencil
    unpacking prints "Unsupported format/type" without end), so the
    reference is Mesa drawing the same indices as GL_UNSIGNED_BYTE."""
    reference = _stencil_bitmap(True)
    expected = testing.run_mesa(reference, 32, 32)
    assert len(set(expected)) == 3  # (0x21, 0 and 1)
    assert testing.run_fixedfunc(_stencil_bitmap(False), backend, 32, 32) == expected
    testing.assert_images_match(testing.render_mesa(reference, 32, 32),
                                testing.render_fixedfunc(_stencil_bitmap(False), 32, 32, backend),
                                f"stencil_bitmap-{backend}", max_off_fraction=0, off_threshold=0,
                                max_mean=1e-9)


# -- a display list's triangle strips joined -----------------------------------
def _two_strips(lists):
    def strip(gl, k):
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for j in range(4):
            gl.glVertex2f(-0.8 + 0.5 * j, -0.8 + 0.9 * k)
            gl.glVertex2f(-0.8 + 0.5 * j, -0.3 + 0.9 * k)
        gl.glEnd()

    def scene(gl, glu):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        groups = [(0, 1)] if lists == 1 else [(0,), (1,)]
        for group in groups:
            n = gl.glGenLists(1)
            gl.glNewList(n, gl.GL_COMPILE)
            for k in group:
                strip(gl, k)
            gl.glEndList()
            gl.glCallList(n)
    return scene


def test_list_strips_outlined_apart(backend):
    """Consecutive GL_TRIANGLE_STRIPs of one list are separate primitives
    (section 2.6.1).  Mesa's list compiler joins them into one strip by
    degenerate triangles (vbo_save_api.c compile_vertex_list), whose edges
    glPolygonMode(GL_LINE) outlines: a line from one strip's last vertex to
    the next's first.  The reference compiles each strip in a list of its own."""
    _matches_reference(backend, "list-strips-joined", _two_strips(1), _two_strips(2),
                       query=False)


# -- polygon offset after a smooth point or line draw -----------------------------
def _offset_after_smooth(smooth, points_first):
    def scene(gl, glu):
        def points():
            gl.glEnable(getattr(gl, smooth))
            gl.glPointSize(3.0)
            gl.glColor3f(1.0, 1.0, 1.0)
            gl.glBegin(gl.GL_POINTS if smooth == "GL_POINT_SMOOTH" else gl.GL_LINES)
            gl.glVertex2f(-0.8, 0.8)
            gl.glVertex2f(-0.5, 0.8)
            gl.glEnd()
            gl.glDisable(getattr(gl, smooth))

        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glColor3f(1.0, 0.0, 0.0)
        gl.glRectf(-0.5, -0.5, 0.5, 0.5)
        if points_first:
            points()
        gl.glPolygonOffset(0.0, -4.0)  # (pulled forward: it passes GL_LESS only offset)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glColor3f(0.0, 1.0, 0.0)
        gl.glRectf(-0.5, -0.5, 0.5, 0.5)
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        if not points_first:
            points()
    return scene


@pytest.mark.parametrize("smooth", ["GL_POINT_SMOOTH", "GL_LINE_SMOOTH"])
def test_polygon_offset_after_a_smooth_draw(backend, smooth):
    """Mesa 22.3 loses the polygon offset of the filled draws made straight
    after a draw with smooth points or lines on (the green square stays red
    there); the reference draws the same smooth primitives last."""
    _matches_reference(backend, f"offset-after-{smooth}", _offset_after_smooth(smooth, True),
                       _offset_after_smooth(smooth, False), query=False)


# -- the texture matrix after push, glLoadIdentity, a draw, pop -----------------------
def _texture_matrix_push_identity(push):
    image = np.random.default_rng(14).integers(0, 256, (4, 4, 4), dtype=np.uint8)

    def scene(gl, glu):
        geometry.nearest_texture(gl, 1, image)

        def quad(x, y):
            geometry.textured_quad(gl, x, y)

        def textured_matrix():
            gl.glTranslatef(0.25, 0.1, 0)
            gl.glRotatef(20, 0, 0, 1)
            gl.glScalef(1.5, 1.2, 1)

        gl.glMatrixMode(gl.GL_TEXTURE)
        textured_matrix()
        if push:
            gl.glPushMatrix()
            gl.glLoadIdentity()
        else:  # (the reference: the same matrices set without the stack)
            gl.glLoadIdentity()
        gl.glMatrixMode(gl.GL_MODELVIEW)
        quad(-0.6, 0.0)
        gl.glMatrixMode(gl.GL_TEXTURE)
        if push:
            gl.glPopMatrix()
        else:
            textured_matrix()
        gl.glMatrixMode(gl.GL_MODELVIEW)
        quad(0.2, 0.0)
    return scene


def test_texture_matrix_restored_by_pop_after_a_draw(backend):
    """Mesa 22.3 draws the second quad with no texture matrix: the popped
    matrix is not dirty, so _TexMatEnabled keeps the identity's answer."""
    _matches_reference(backend, "texmat-pop", _texture_matrix_push_identity(True),
                       _texture_matrix_push_identity(False), query=False, size=64)


def _pop_current(how):
    """glPushAttrib(GL_CURRENT_BIT), current values set with no vertex after
    them (``how``: by calls, by a list's trailing calls, or not at all: the
    reference), glPopAttrib, a flush, then a quad in the current color."""
    def scene(gl, glu):
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glEnd()
        gl.glColor4f(0.607, 0.948, 0.215, 0.801)
        gl.glTexCoord2f(0.25, 0.5)
        gl.glEndList()
        gl.glPushAttrib(gl.GL_CURRENT_BIT)
        if how == "calls":
            gl.glColor4f(0.9, 0.1, 0.3, 0.5)
            gl.glNormal3f(0.6, 0.8, 0.0)
        elif how == "list":
            gl.glCallList(name)
        gl.glPopAttrib()
        gl.glFinish()
        _quad(gl, -0.9, -0.9, 0.9, 0.9)
        return [np.asarray(gl.glGetFloatv(p)).tolist() for p in (
            gl.GL_CURRENT_COLOR, gl.GL_CURRENT_NORMAL, gl.GL_CURRENT_TEXTURE_COORDS)]
    return scene


@pytest.mark.parametrize("how", ["calls", "list"])
def test_pop_attrib_current_bit_holds_past_the_next_flush(backend, how):
    """glPopAttrib(GL_CURRENT_BIT) restores the current values (GL 2.1
    table 6.5).  Mesa 22.3 copies those set since the push with no vertex
    after them (in immediate mode or by a list) back over the restored ones
    at its next flush (here glFinish; glGetMaterialfv, glLight or a draw
    alike) where vbo_exec held none at the push (a fresh context: a color
    set before the push and not flushed hides it); the reference sets none
    (found by a list-call fuzzer, older than this session)."""
    _matches_reference(backend, f"pop-current-{how}", _pop_current(how), _pop_current(None))
