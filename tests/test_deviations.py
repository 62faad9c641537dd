"""Where Mesa 22.3 departs from the spec, fixedfunc follows the spec.

Each test shows the Mesa behaviour (so it notices if Mesa changes), and
checks fixedfunc against a reference built from Mesa renders or queries that
avoid the bug.  The README's deviation list names each of them.
"""
import numpy as np
import pytest

from fixedfunc import testing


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
