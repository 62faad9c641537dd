"""glPushAttrib / glPopAttrib of the held state (hints, the stencil clear
value, the color index state) and of the clip planes past GL_CLIP_PLANE5,
each against Mesa: push a group, change its state, pop, read it back."""
import pytest

from fixedfunc import testing
from test_pyopengl_surface import _outcome, _same_outcomes

GETTERS = ("glGetIntegerv", "glGetFloatv", "glGetBooleanv")
# (group, pname read back, the call that changes it) -- the held state as
# Mesa's attrib.c groups it.
CHANGES = [
    ("GL_HINT_BIT", "GL_PERSPECTIVE_CORRECTION_HINT",
     lambda gl: gl.glHint(gl.GL_PERSPECTIVE_CORRECTION_HINT, gl.GL_NICEST)),
    ("GL_HINT_BIT", "GL_FOG_HINT", lambda gl: gl.glHint(gl.GL_FOG_HINT, gl.GL_FASTEST)),
    ("GL_HINT_BIT", "GL_GENERATE_MIPMAP_HINT",
     lambda gl: gl.glHint(gl.GL_GENERATE_MIPMAP_HINT, gl.GL_NICEST)),
    ("GL_HINT_BIT", "GL_FRAGMENT_SHADER_DERIVATIVE_HINT",
     lambda gl: gl.glHint(gl.GL_FRAGMENT_SHADER_DERIVATIVE_HINT, gl.GL_NICEST)),
    ("GL_HINT_BIT", "GL_TEXTURE_COMPRESSION_HINT",
     lambda gl: gl.glHint(gl.GL_TEXTURE_COMPRESSION_HINT, gl.GL_NICEST)),
    ("GL_HINT_BIT", "GL_POLYGON_SMOOTH_HINT",
     lambda gl: gl.glHint(gl.GL_POLYGON_SMOOTH_HINT, gl.GL_NICEST)),
    ("GL_STENCIL_BUFFER_BIT", "GL_STENCIL_CLEAR_VALUE", lambda gl: gl.glClearStencil(77)),
    ("GL_CURRENT_BIT", "GL_CURRENT_INDEX", lambda gl: gl.glIndexf(3.25)),
    ("GL_COLOR_BUFFER_BIT", "GL_INDEX_CLEAR_VALUE", lambda gl: gl.glClearIndex(6)),
    ("GL_COLOR_BUFFER_BIT", "GL_INDEX_WRITEMASK", lambda gl: gl.glIndexMask(0x3C)),
    ("GL_CURRENT_BIT", "GL_CURRENT_RASTER_POSITION", lambda gl: gl.glRasterPos2f(0.5, 0.25)),
    ("GL_CURRENT_BIT", "GL_CURRENT_RASTER_COLOR",
     lambda gl: (gl.glColor3f(0.5, 0.25, 1), gl.glRasterPos2f(0.5, 0.25))),
]
OTHER_BITS = ("GL_CURRENT_BIT", "GL_COLOR_BUFFER_BIT", "GL_HINT_BIT", "GL_STENCIL_BUFFER_BIT",
              "GL_ENABLE_BIT", "GL_TRANSFORM_BIT")


@pytest.mark.parametrize("case", range(len(CHANGES)),
                         ids=[f"{c[0]}-{c[1]}" for c in CHANGES])
def test_held_state_is_saved_by_its_group(backend, case):
    """Its own group restores it; every other group leaves the change."""
    bit, pname, change = CHANGES[case]

    def fn(gl, glu):
        out = {}
        # Its own group first, while the state still has its default.
        for pushed in (bit,) + tuple(b for b in OTHER_BITS if b != bit) + ("GL_ALL_ATTRIB_BITS",):
            gl.glPushAttrib(getattr(gl, pushed))
            out[pushed, "push"] = {g: getattr(gl, g)(getattr(gl, pname)) for g in GETTERS}
            change(gl)
            out[pushed, "changed"] = {g: getattr(gl, g)(getattr(gl, pname)) for g in GETTERS}
            gl.glPopAttrib()
            out[pushed, "popped"] = {g: getattr(gl, g)(getattr(gl, pname)) for g in GETTERS}
        return out
    expected, actual = testing.run_mesa(fn), testing.run_fixedfunc(fn, backend)
    flat = {}
    for side, result in (("e", expected), ("a", actual)):
        flat[side] = {k + (g,): v for k, values in result.items() for g, v in values.items()}
    _same_outcomes(flat["e"], flat["a"])
    if pname in ("GL_GENERATE_MIPMAP_HINT", "GL_FRAGMENT_SHADER_DERIVATIVE_HINT"):
        return  # Mesa's glPopAttrib leaves these two hints as they are
    # The test can fail: its own group brings the old value back, others do not.
    own = expected[bit, "popped"]["glGetFloatv"]
    assert (own == expected[bit, "push"]["glGetFloatv"]).all()
    assert not (expected[bit, "changed"]["glGetFloatv"] == own).all()


def test_clip_planes_past_the_named_six(backend):
    """GL_MAX_CLIP_PLANES is 8: GL_CLIP_PLANE0 + 6 and + 7 enable, query,
    push and pop as the named ones do (and clip: test_clip_planes.py); + 8
    is GL_INVALID_ENUM."""
    def fn(gl, glu):
        out = {"max": gl.glGetIntegerv(gl.GL_MAX_CLIP_PLANES)}
        for i in (5, 6, 7, 8):
            cap = gl.GL_CLIP_PLANE0 + i
            out[i, "before"] = _outcome(lambda: gl.glIsEnabled(cap))
            out[i, "enable"] = _outcome(lambda: gl.glEnable(cap))
            out[i, "after"] = _outcome(lambda: gl.glIsEnabled(cap))
            if i < 8:
                out[i, "get"] = (gl.glGetBooleanv(cap), gl.glGetIntegerv(cap))
            for bit in ("GL_TRANSFORM_BIT", "GL_ENABLE_BIT", "GL_LIGHTING_BIT"):
                gl.glPushAttrib(getattr(gl, bit))
                out[i, bit, "disable"] = _outcome(lambda: gl.glDisable(cap))
                out[i, bit, "disabled"] = _outcome(lambda: gl.glIsEnabled(cap))
                gl.glPopAttrib()
                out[i, bit, "popped"] = _outcome(lambda: gl.glIsEnabled(cap))
                gl.glEnable(cap) if i < 8 else None
        return out
    actual = testing.run_fixedfunc(fn, backend)
    expected = testing.run_mesa(fn)
    _same_outcomes(expected, actual)
    assert expected[6, "after"] == expected[7, "after"] == 1
    assert expected[6, "GL_TRANSFORM_BIT", "popped"] == 1
    assert expected[6, "GL_LIGHTING_BIT", "popped"] == 0


@pytest.mark.parametrize("draw", ["glDrawArrays", "glDrawElements"])
def test_color_array_is_tracked_after_popping_the_current_color(check, draw):
    """glPopAttrib(GL_CURRENT_BIT) restores the current color without color
    material seeing it, until the next glColor; but a color array's colors
    are each vertex's own, so the material tracks them in the next array
    draw, as in Mesa (fuzz seed 210007)."""
    import numpy as np
    rng = np.random.default_rng(3)
    vertices = rng.uniform(-0.8, 0.8, (12, 3)).astype(np.float32)
    colors = rng.uniform(0, 1, (12, 4)).astype(np.float32)

    def scene(gl, glu):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor4f(0.16, 0.64, 0.64, 0.94)
        gl.glPushAttrib(gl.GL_CURRENT_BIT)
        gl.glPopAttrib()
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
        gl.glColorPointer(4, gl.GL_FLOAT, 0, colors)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        if draw == "glDrawArrays":
            gl.glDrawArrays(gl.GL_TRIANGLES, 0, 12)
        else:
            gl.glDrawElements(gl.GL_TRIANGLES, 12, gl.GL_UNSIGNED_SHORT,
                              np.arange(12, dtype=np.uint16))
    check(scene, 48, 48)
