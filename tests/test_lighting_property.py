"""Property test: random lighting states, rendered by Mesa and by fixedfunc."""
import math

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fixedfunc import testing

from geometry import perspective

unit = st.floats(0.0, 1.0)
color = st.tuples(unit, unit, unit, unit)
coord = st.floats(-2.0, 2.0)

light = st.fixed_dictionaries({
    "index": st.integers(0, 7),
    "position": st.tuples(coord, coord, st.floats(0.5, 2.5), st.sampled_from([0.0, 1.0])),
    "ambient": color, "diffuse": color, "specular": color,
    "cutoff": st.one_of(st.just(180.0), st.floats(15.0, 90.0)),
    "exponent": st.floats(0.0, 30.0),
    "direction": st.tuples(coord, coord, st.floats(-2.0, -0.5)),
    "attenuation": st.tuples(st.floats(0.5, 2.0), st.floats(0.0, 1.0), st.floats(0.0, 0.5)),
})
material = st.fixed_dictionaries({
    "face": st.sampled_from(["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"]),
    "ambient": color, "diffuse": color, "specular": color, "emission": color,
    "shininess": st.one_of(st.just(0.0), st.floats(1.0, 100.0)),
})
state = st.fixed_dictionaries({
    "lights": st.lists(light, min_size=1, max_size=4),
    "materials": st.lists(material, min_size=1, max_size=3),
    "model_ambient": color,
    "local_viewer": st.booleans(), "two_side": st.booleans(), "separate": st.booleans(),
    # Back-only tracking is left out: Mesa 22.3 renders it wrongly
    # (see test_lighting.test_color_material_back_only).
    "color_material": st.one_of(st.none(), st.tuples(
        st.sampled_from(["GL_FRONT", "GL_FRONT_AND_BACK"]),
        st.sampled_from(["GL_EMISSION", "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR",
                         "GL_AMBIENT_AND_DIFFUSE"]))),
    "normals": st.sampled_from([None, "GL_NORMALIZE", "GL_RESCALE_NORMAL"]),
    "scale": st.floats(0.6, 1.4),
    "angles": st.tuples(st.floats(-180, 180), st.floats(-180, 180)),
    "flat": st.booleans(),
    "mode": st.sampled_from(["GL_QUAD_STRIP", "GL_TRIANGLE_STRIP"]),
})


def scene_for(s):
    def scene(gl, glu):
        perspective(gl, glu)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        for lt in s["lights"]:
            n = gl.GL_LIGHT0 + lt["index"]
            gl.glEnable(n)
            gl.glLightfv(n, gl.GL_POSITION, lt["position"])
            gl.glLightfv(n, gl.GL_AMBIENT, lt["ambient"])
            gl.glLightfv(n, gl.GL_DIFFUSE, lt["diffuse"])
            gl.glLightfv(n, gl.GL_SPECULAR, lt["specular"])
            gl.glLightfv(n, gl.GL_SPOT_DIRECTION, lt["direction"])
            gl.glLightf(n, gl.GL_SPOT_CUTOFF, lt["cutoff"])
            gl.glLightf(n, gl.GL_SPOT_EXPONENT, lt["exponent"])
            for pname, v in zip(("GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION",
                                 "GL_QUADRATIC_ATTENUATION"), lt["attenuation"]):
                gl.glLightf(n, getattr(gl, pname), v)
        for m in s["materials"]:
            face = getattr(gl, m["face"])
            for pname in ("ambient", "diffuse", "specular", "emission"):
                gl.glMaterialfv(face, getattr(gl, "GL_" + pname.upper()), m[pname])
            gl.glMaterialf(face, gl.GL_SHININESS, m["shininess"])
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, s["model_ambient"])
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(s["local_viewer"]))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(s["two_side"]))
        if s["separate"]:
            gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        if s["color_material"]:
            face, mode = s["color_material"]
            gl.glColorMaterial(getattr(gl, face), getattr(gl, mode))
            gl.glEnable(gl.GL_COLOR_MATERIAL)
        if s["normals"]:
            gl.glEnable(getattr(gl, s["normals"]))
        if s["flat"]:
            gl.glShadeModel(gl.GL_FLAT)
        gl.glRotatef(s["angles"][0], 0, 1, 0)
        gl.glRotatef(s["angles"][1], 1, 0, 0)
        gl.glScalef(s["scale"], s["scale"], s["scale"])
        gl.glColor4f(0.9, 0.5, 0.2, 0.8)
        # An open sphere: a slice is left out so the inside shows too.
        for i in range(10):
            t0 = math.pi * i / 10 - math.pi / 2
            t1 = t0 + math.pi / 10
            gl.glBegin(getattr(gl, s["mode"]))
            for j in range(13):
                p = 1.6 * math.pi * j / 12
                gl.glColor4f(0.5 + 0.5 * math.cos(p), 0.4, 0.5 + 0.5 * math.sin(t0), 0.8)
                for t in (t1, t0):
                    x, y, z = math.cos(t) * math.cos(p), math.sin(t), math.cos(t) * math.sin(p)
                    gl.glNormal3f(x, y, z)
                    gl.glVertex3f(0.8 * x, 0.8 * y, 0.8 * z)
            gl.glEnd()
    return scene


@settings(max_examples=25, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(s=state)
def test_random_lighting_states_match_mesa(backend, s):
    scene = scene_for(s)
    expected = testing.render_mesa(scene, 48, 48)
    actual = testing.render_fixedfunc(scene, 48, 48, backend)
    # A state can light nothing (all black on black): then there is nothing
    # to compare but that fixedfunc also drew nothing.
    blank = testing.image_is_blank(expected)
    testing.assert_images_match(expected, actual, f"property-{backend}", allow_blank=blank)
