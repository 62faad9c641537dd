"""The fixed-function lighting equation against Mesa (GL 2.1 section 2.14)."""
import math

import pytest

from geometry import lights_on, perspective, plane, sphere


def shiny(gl, face="GL_FRONT", shininess=40.0, specular=(1.0, 1.0, 1.0, 1.0)):
    gl.glMaterialfv(getattr(gl, face), gl.GL_SPECULAR, specular)
    gl.glMaterialf(getattr(gl, face), gl.GL_SHININESS, shininess)


def test_default_light0_and_material(check):
    def scene(gl, glu):
        lights_on(gl, 0)
        sphere(gl)
    check(scene)


def test_lights_1_to_7_default_to_black(check):
    def scene(gl, glu):
        lights_on(gl, 3)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.4, 0.3, 0.2, 1.0])
        sphere(gl)  # only the scene ambient shows: light 3 has no diffuse
    check(scene)


@pytest.mark.parametrize("w", [0.0, 1.0, 2.0])
def test_light_position_and_w(check, w):
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.2, 1.0, 1.5, w])
        shiny(gl)
        sphere(gl)
    check(scene)


def test_light_colors_and_material_properties(check):
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.2, 0.1, 0.3, 1.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [0.9, 0.7, 0.4, 1.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, [0.3, 0.6, 1.0, 1.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [-1.0, 1.0, 1.0, 0.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [0.5, 0.4, 0.3, 1.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.3, 0.6, 0.8, 1.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, [0.1, 0.0, 0.05, 1.0])
        shiny(gl, shininess=12.0, specular=(0.8, 0.8, 0.5, 1.0))
        sphere(gl)
    check(scene)


@pytest.mark.parametrize("pname,value", [("GL_CONSTANT_ATTENUATION", 2.0),
                                         ("GL_LINEAR_ATTENUATION", 0.6),
                                         ("GL_QUADRATIC_ATTENUATION", 0.4)])
def test_attenuation(check, pname, value):
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.2, 0.3, 1.0, 1.0])
        gl.glLightf(gl.GL_LIGHT0, getattr(gl, pname), value)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.3, 0.3, 0.3, 1.0])  # attenuated too
        plane(gl, n=10)
    check(scene)


@pytest.mark.parametrize("exponent", [0.0, 4.0, 60.0])
@pytest.mark.parametrize("cutoff", [15.0, 40.0, 90.0])
def test_spot(check, cutoff, exponent):
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.0, 0.0, 1.5, 1.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, [0.2, 0.1, -1.0])
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, cutoff)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, exponent)
        plane(gl, n=24)
    check(scene)


def test_spot_with_attenuation_on_a_directional_light(check):
    """Mesa applies a spot to a directional light too (and no distance)."""
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.2, 1.0, 0.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, [-0.3, -0.2, -1.0])
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 30.0)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 2.0)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 3.0)
        sphere(gl)
    check(scene)


def test_position_is_fixed_in_eye_space_at_call_time(check):
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        gl.glPushMatrix()
        gl.glRotatef(70, 0, 1, 0)
        gl.glTranslatef(0.0, 0.5, 1.0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.0, 0.0, 1.0, 1.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, [0.0, 0.0, -1.0])
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 50.0)
        gl.glPopMatrix()
        gl.glRotatef(-40, 1, 0, 0)  # moves the sphere, not the light
        shiny(gl)
        sphere(gl)
    check(scene)


@pytest.mark.parametrize("local", [0, 1])
def test_local_viewer(check, local):
    def scene(gl, glu):
        perspective(gl, glu, eye_z=2.2)
        lights_on(gl, 0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, local)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.0, 1.0, 1.0, 0.0])
        shiny(gl, shininess=20)
        sphere(gl)
        gl.glTranslatef(0.0, 0.0, -0.5)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [-1.0, 0.5, 1.0, 1.0])
        plane(gl, n=6, z=-0.9)
    check(scene)


@pytest.mark.parametrize("separate", [False, True])
def test_separate_specular(check, separate):
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        if separate:
            gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.0, 1.0, 2.0, 0.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.9, 0.5, 0.1, 0.7])
        shiny(gl, shininess=8, specular=(0.9, 0.9, 1.0, 0.2))
        sphere(gl)
    check(scene)


@pytest.mark.parametrize("front_face", ["GL_CCW", "GL_CW"])
@pytest.mark.parametrize("mode", ["GL_QUAD_STRIP", "GL_TRIANGLE_STRIP"])
def test_two_sided(check, front_face, mode):
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glFrontFace(getattr(gl, front_face))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.5, 1.0, 1.0, 0.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.9, 0.3, 0.2, 1.0])
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, [0.2, 0.4, 0.9, 1.0])
        shiny(gl, "GL_BACK", shininess=10)
        gl.glRotatef(60, 1, 0, 0)
        # A half cylinder: we see its outside at the top, its inside below.
        gl.glBegin(getattr(gl, mode))
        for k in range(13):
            a = math.pi * k / 12
            gl.glNormal3f(math.cos(a), 0.0, math.sin(a))
            gl.glVertex3f(0.8 * math.cos(a), -0.8, 0.8 * math.sin(a))
            gl.glVertex3f(0.8 * math.cos(a), 0.8, 0.8 * math.sin(a))
        gl.glEnd()
    check(scene)


def test_two_sided_quads_and_polygon(check):
    def scene(gl, glu):
        lights_on(gl, 0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, [0.3, 0.9, 0.3, 1.0])
        gl.glBegin(gl.GL_QUADS)
        for (x, y, nz) in [(-0.9, -0.9, 1.0), (-0.1, -0.8, 0.2), (-0.2, -0.1, -0.5), (-0.8, -0.2, 0.7)]:
            gl.glNormal3f(0.3, 0.2, nz)
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glBegin(gl.GL_POLYGON)  # clockwise: we see its back
        for k in range(6):
            a = -math.radians(60 * k)
            gl.glNormal3f(math.cos(a), math.sin(a), 1.0)
            gl.glVertex2f(0.5 + 0.4 * math.cos(a), 0.4 + 0.4 * math.sin(a))
        gl.glEnd()
    check(scene)


def test_two_sided_unfilled_takes_each_polygons_side(check):
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, [0.1, 0.9, 0.9, 1.0])
        gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
        gl.glLineWidth(2)
        gl.glRotatef(100, 1, 0, 0)
        sphere(gl, stacks=8, slices=10)
    check(scene)


def test_eight_lights_of_mixed_kinds(check):
    def scene(gl, glu):
        perspective(gl, glu)
        gl.glEnable(gl.GL_LIGHTING)
        colors = [(0.6, 0.1, 0.1), (0.1, 0.6, 0.1), (0.1, 0.1, 0.6), (0.5, 0.5, 0.1),
                  (0.5, 0.1, 0.5), (0.1, 0.5, 0.5), (0.4, 0.3, 0.2), (0.2, 0.3, 0.4)]
        for i, c in enumerate(colors):
            light = gl.GL_LIGHT0 + i
            gl.glEnable(light)
            a = 2 * math.pi * i / 8
            w = 0.0 if i % 2 == 0 else 1.0
            gl.glLightfv(light, gl.GL_POSITION, [1.5 * math.cos(a), 1.5 * math.sin(a), 1.2, w])
            gl.glLightfv(light, gl.GL_DIFFUSE, list(c) + [1.0])
            gl.glLightfv(light, gl.GL_SPECULAR, [0.3, 0.3, 0.3, 1.0])
            if i % 3 == 1:
                gl.glLightfv(light, gl.GL_SPOT_DIRECTION, [-math.cos(a), -math.sin(a), -1.0])
                gl.glLightf(light, gl.GL_SPOT_CUTOFF, 35.0)
                gl.glLightf(light, gl.GL_SPOT_EXPONENT, 3.0)
            if i % 4 == 3:
                gl.glLightf(light, gl.GL_QUADRATIC_ATTENUATION, 0.3)
        shiny(gl, shininess=25)
        sphere(gl)
    check(scene)


MODES = ["GL_EMISSION", "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_AMBIENT_AND_DIFFUSE"]


def _color_material_scene(face, mode):
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.5, 0.5, 0.5, 1.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.0, 1.0, 1.0, 0.0])
        shiny(gl, "GL_FRONT_AND_BACK", shininess=15, specular=(0.5, 0.5, 0.5, 1.0))
        if face is not None:
            gl.glColorMaterial(getattr(gl, face), getattr(gl, mode))
            gl.glEnable(gl.GL_COLOR_MATERIAL)
        _half_cylinder(gl)
    return scene


def _half_cylinder(gl):
    gl.glRotatef(70, 1, 0, 0)
    gl.glBegin(gl.GL_QUAD_STRIP)  # a coloured half cylinder, inside and outside
    for k in range(13):
        a = math.pi * k / 12
        gl.glColor3f(0.5 + 0.5 * math.cos(a), 0.3, 0.5 + 0.5 * math.sin(a))
        gl.glNormal3f(math.cos(a), 0.0, math.sin(a))
        gl.glVertex3f(0.8 * math.cos(a), -0.8, 0.8 * math.sin(a))
        gl.glVertex3f(0.8 * math.cos(a), 0.8, 0.8 * math.sin(a))
    gl.glEnd()


@pytest.mark.parametrize("face", ["GL_FRONT", "GL_FRONT_AND_BACK"])
@pytest.mark.parametrize("mode", MODES)
def test_color_material(check, mode, face):
    check(_color_material_scene(face, mode))


@pytest.mark.parametrize("mode", MODES)
def test_color_material_back_only(backend, mode):
    """glColorMaterial(GL_BACK, ...) with a light on.

    Mesa 22.3 gets this wrong: the back faces' green and blue come out as 0
    or 1 whatever the color (its red is right).  The reference is therefore
    assembled from Mesa renders that do not hit the bug: back-facing pixels
    from GL_FRONT_AND_BACK tracking (the back material is the same there),
    front-facing ones from no tracking (the front material is untouched by
    GL_BACK tracking), split by a Mesa render of which side each pixel shows.
    """
    import numpy as np
    from fixedfunc import testing

    def sides(gl, glu):
        perspective(gl, glu)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, [1.0, 0.0, 0.0, 1.0])
        gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, [0.0, 1.0, 0.0, 1.0])
        _half_cylinder(gl)

    back = testing.render_mesa(sides, 64, 64)[..., 1:2] == 255
    both = testing.render_mesa(_color_material_scene("GL_FRONT_AND_BACK", mode), 64, 64)
    none = testing.render_mesa(_color_material_scene(None, mode), 64, 64)
    assert back.any() and (~back).any()
    expected = np.where(back, both, none)
    actual = testing.render_fixedfunc(_color_material_scene("GL_BACK", mode), 64, 64, backend)
    testing.assert_images_match(expected, actual, f"color-material-back-{mode}-{backend}")


def test_color_material_enable_copies_and_disable_keeps(check):
    def scene(gl, glu):
        lights_on(gl, 0)
        gl.glColor3f(0.9, 0.2, 0.1)
        gl.glEnable(gl.GL_COLOR_MATERIAL)   # the diffuse becomes red now
        gl.glColor3f(0.1, 0.2, 0.9)         # ... and blue
        gl.glDisable(gl.GL_COLOR_MATERIAL)  # blue stays
        gl.glColor3f(0.0, 1.0, 0.0)         # no effect on the material
        sphere(gl)
    check(scene)


def test_material_changes_inside_begin_end(check):
    """Per-vertex glMaterial in one strip and one fan, without breaking them."""
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.5, 0.5, 1.0, 0.0])
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for k in range(10):
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, [k / 9.0, 1 - k / 9.0, 0.4, 1.0])
            if k == 4:
                gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
                gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10.0)
            gl.glNormal3f(0.0, 0.3, 1.0)
            gl.glVertex3f(-0.9 + 0.2 * k, 0.1 if k % 2 else 0.8, 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glVertex3f(0.0, -0.5, 0.0)
        for k in range(7):
            a = math.radians(180 + 30 * k)
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, [0.1 * k, 0.0, 0.3, 1.0])
            gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, [0.0, 0.1 * k, 0.5, 1.0])
            gl.glNormal3f(math.cos(a), math.sin(a), 0.5)
            gl.glVertex3f(0.7 * math.cos(a), -0.5 + 0.4 * math.sin(a), 0.0)
        gl.glEnd()
        # (A flush: Mesa 22.3 lights the next primitives' back faces with
        # the fan's per-vertex GL_BACK material saturated until it flushes,
        # README; test_deviations.test_back_material_between_begin_and_end.)
        gl.glFlush()
        sphere(gl, radius=0.3)  # after glEnd the last material stays
    check(scene)


@pytest.mark.parametrize("normals", ["none", "GL_NORMALIZE", "GL_RESCALE_NORMAL", "both"])
@pytest.mark.parametrize("scale", [(0.5, 0.5, 0.5), (1.6, 1.6, 1.6), (0.6, 1.2, 1.0)])
def test_scaled_modelview_and_normals(check, normals, scale):
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.0, 0.5, 1.0, 0.0])
        shiny(gl, shininess=20)
        if normals in ("GL_NORMALIZE", "both"):
            gl.glEnable(gl.GL_NORMALIZE)
        if normals in ("GL_RESCALE_NORMAL", "both"):
            gl.glEnable(gl.GL_RESCALE_NORMAL)
        gl.glScalef(*scale)
        sphere(gl, radius=0.6)
    check(scene)


def test_unnormalized_input_normals(check):
    def scene(gl, glu):
        lights_on(gl, 0)
        sphere(gl, radius=0.45, normal_scale=0.5)
        gl.glTranslatef(0.5, 0.5, 0.0)
        sphere(gl, radius=0.4, normal_scale=1.8)  # brighter, and clamped
    check(scene)


@pytest.mark.parametrize("mode", ["GL_QUAD_STRIP", "GL_TRIANGLE_STRIP", "GL_TRIANGLES"])
def test_flat_shading_uses_the_provoking_vertex_lit_color(check, mode):
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        gl.glShadeModel(gl.GL_FLAT)
        shiny(gl, shininess=10)
        sphere(gl, stacks=8, slices=10, mode=mode)
    check(scene)


def test_shininess_zero_with_specular_material(check):
    """No exponent: specular is 1 on the lit side, 0 on the other (and Mesa's
    attenuated path, which feeds n.l to LIT, is followed too)."""
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0, 1)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.6, 0.5, 0.2, 1.0])
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 0.0)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, [0.2, 0.2, 0.6, 1.0])
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [-1.0, 0.0, 1.0, 1.0])
        gl.glLightf(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 0.2)
        sphere(gl)
    check(scene)


def test_high_shininess_and_clamping(check):
    def scene(gl, glu):
        lights_on(gl, 0, 1)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, [2.0, 2.0, 1.5, 1.0])
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [-1.0, 1.0, 0.5, 0.0])
        shiny(gl, shininess=128.0)
        sphere(gl)
    check(scene)


def test_lit_alpha_is_the_diffuse_alpha(check):
    def scene(gl, glu):
        gl.glClearColor(0.2, 0.5, 0.2, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        lights_on(gl, 0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [0.5, 0.5, 0.5, 0.9])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, [0.1, 0.1, 0.1, 0.9])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.9, 0.3, 0.8, 0.35])
        gl.glColor4f(1, 1, 1, 1)  # the current color plays no part
        sphere(gl)
    check(scene)


def test_lit_points_and_lines_show_the_front_color(check):
    def scene(gl, glu):
        perspective(gl, glu)
        lights_on(gl, 0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, [0.0, 1.0, 0.0, 1.0])
        gl.glPointSize(3)
        gl.glLineWidth(2)
        gl.glBegin(gl.GL_POINTS)
        for k in range(12):
            a = 2 * math.pi * k / 12
            gl.glNormal3f(math.cos(a), math.sin(a), -0.5)
            gl.glVertex3f(0.7 * math.cos(a), 0.7 * math.sin(a), 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_LINE_LOOP)
        for k in range(12):
            a = 2 * math.pi * k / 12
            gl.glNormal3f(math.cos(a), math.sin(a), 0.8)
            gl.glVertex3f(0.4 * math.cos(a), 0.4 * math.sin(a), 0.0)
        gl.glEnd()
    check(scene)


def test_everything_at_once(check):
    """Spot with attenuation, local viewer, two-sided, color material and
    per-vertex material together, with a scaled modelview."""
    def scene(gl, glu):
        perspective(gl, glu, eye_z=2.6)
        lights_on(gl, 0, 2, 5)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        gl.glLightfv(gl.GL_LIGHT2, gl.GL_POSITION, [0.0, 0.8, 1.2, 1.0])
        gl.glLightfv(gl.GL_LIGHT2, gl.GL_DIFFUSE, [0.8, 0.8, 0.2, 1.0])
        gl.glLightfv(gl.GL_LIGHT2, gl.GL_SPOT_DIRECTION, [0.0, -0.6, -1.0])
        gl.glLightf(gl.GL_LIGHT2, gl.GL_SPOT_CUTOFF, 25.0)
        gl.glLightf(gl.GL_LIGHT2, gl.GL_SPOT_EXPONENT, 5.0)
        gl.glLightf(gl.GL_LIGHT2, gl.GL_LINEAR_ATTENUATION, 0.3)
        gl.glLightfv(gl.GL_LIGHT5, gl.GL_POSITION, [-1.0, -0.5, 0.3, 0.0])
        gl.glLightfv(gl.GL_LIGHT5, gl.GL_DIFFUSE, [0.2, 0.3, 0.9, 1.0])
        gl.glLightfv(gl.GL_LIGHT5, gl.GL_SPECULAR, [0.9, 0.9, 0.9, 1.0])
        gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glEnable(gl.GL_NORMALIZE)
        shiny(gl, "GL_FRONT_AND_BACK", shininess=30)
        gl.glScalef(1.3, 0.9, 1.1)
        gl.glRotatef(35, 1, 0, 0)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for k in range(17):
            a = math.pi * k / 16
            gl.glColor3f(0.3 + 0.7 * k / 16, 0.4, 0.9 - 0.6 * k / 16)
            # (emission: a GL_BACK ambient, diffuse or specular set here
            # comes out saturated in Mesa 22.3, README)
            gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, [0.3, 0.1 + 0.03 * k, 0.1, 1.0])
            gl.glNormal3f(math.cos(a), 0.0, math.sin(a))
            gl.glVertex3f(0.8 * math.cos(a), -0.7, 0.8 * math.sin(a))
            gl.glVertex3f(0.8 * math.cos(a), 0.7, 0.8 * math.sin(a))
        gl.glEnd()
    check(scene)


def test_lighting_off_ignores_normals_and_materials(check):
    def scene(gl, glu):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [0.0, 0.0, 0.0, 1.0])
        gl.glEnable(gl.GL_LIGHT0)  # on, but GL_LIGHTING is off
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, [1.0, 0.0, 0.0, 1.0])
        gl.glColor3f(0.2, 0.6, 0.9)
        sphere(gl)
    check(scene)


EXACT = dict(max_off_fraction=0.0, off_threshold=0, max_mean=1e-9)


def test_nan_lit_color_clamps_to_one(check):
    """A specular power that overflows float32 (a long, unnormalized eye
    normal under a shrinking modelview, shininess 70.1) is +inf; times a zero
    specular product (the default material specular) it is NaN.  Mesa's
    vertex color clamp turns a NaN component into 1.0, so the polygon is
    white; GLSL's clamp() on llvmpipe made it 0.0 (black)."""
    def scene(gl, glu):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT2)
        gl.glScaled(0.631, 1.073, 0.631)
        gl.glRotated(-153.7, -0.697, 0.445, 0.745)
        gl.glScalef(0.794, 1.201, 0.794)
        gl.glScalef(0.81, 0.81, 0.81)
        gl.glBegin(gl.GL_POLYGON)
        gl.glNormal3f(-2.371, 0.311, -1.647)
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 70.1)
        gl.glVertex3f(-0.49, 0.543, 0.356)
        gl.glVertex3d(0.357, -0.035, 0.356)
        gl.glVertex2f(0.062, -0.475)
        gl.glEnd()
    expected, _ = check(scene, 48, 48, **EXACT)
    assert (expected == (255, 255, 255, 255)).all(axis=-1).sum() == 7


@pytest.mark.parametrize("two_side,separate", [(False, True), (True, False)])
def test_nan_lit_color_secondary_and_back(check, two_side, separate):
    """The same NaN in the secondary color (GL_SEPARATE_SPECULAR_COLOR) and
    in the back color of a two-sided, back-facing triangle: white, where the
    primary color alone would be the scene ambient's 10/255."""
    def scene(gl, glu):
        lights_on(gl, 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [0.0, 0.0, 0.0, 1.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, [0.0, 0.0, 0.0, 1.0])
        if two_side:
            gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
        if separate:
            gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        shiny(gl, face="GL_FRONT_AND_BACK", shininess=128.0)
        gl.glScalef(0.5, 0.5, 0.5)  # the eye normal is 10 long: 10^128 overflows
        gl.glBegin(gl.GL_TRIANGLES)
        # Back-facing (clockwise) with two-sided lighting: the back face's
        # normal is the negated one, (0, 0, 5).
        gl.glNormal3f(0.0, 0.0, -5.0 if two_side else 5.0)
        gl.glVertex2f(-1.5, -1.5)
        gl.glVertex2f(*((0.0, 1.5) if two_side else (1.5, -1.5)))
        gl.glVertex2f(*((1.5, -1.5) if two_side else (0.0, 1.5)))
        gl.glEnd()
    expected, _ = check(scene, 32, 32, **EXACT)
    assert (expected == (255, 255, 255, 255)).all(axis=-1).any()


@pytest.mark.parametrize("shade", ["GL_FLAT", "GL_SMOOTH"])
def test_nan_vertex_colors_clamp_to_one(check, shade):
    """Unlit: a NaN component of glColor is 1.0 after the vertex color clamp,
    per vertex, before interpolation (one NaN vertex shades a gradient)."""
    nan = float("nan")
    smooth = shade == "GL_SMOOTH"

    def scene(gl, glu):
        gl.glShadeModel(getattr(gl, shade))
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor4f(nan, 0.0, 0.0, 1.0)
        gl.glVertex2f(-0.9, -0.9)
        gl.glColor4f(0.0, 0.0, 0.0, 1.0)
        gl.glVertex2f(0.9, -0.9)
        if smooth:
            gl.glColor4f(0.0, 0.0, 0.0, 1.0)
        else:
            gl.glColor4f(nan, float("-inf"), 0.4, nan)
        gl.glVertex2f(0.0, 0.9)
        gl.glEnd()
    expected, _ = check(scene, 48, 48, **EXACT)
    if smooth:
        assert len({tuple(p) for p in expected.reshape(-1, 4)}) > 20  # a red gradient
