"""State key, GLSL composition and the program cache."""
import shutil
import subprocess

import numpy as np
import pytest

import fixedfunc
from fixedfunc import gl, program
from fixedfunc.errors import ShaderCompileError


def _draw_frame(gl, color, angle, size, flat=False):
    gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)
    gl.glLoadIdentity()
    gl.glRotatef(angle, 0, 0, 1)
    gl.glPointSize(size)
    gl.glViewport(0, 0, 16 + int(size), 16)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(*color)
    gl.glVertex2f(-1, -1)
    gl.glVertex2f(1, -1)
    gl.glVertex2f(0, 1)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(0, 0)
    gl.glEnd()
    gl.glFinish()


def test_value_changes_never_compile(backend):
    with fixedfunc.headless(32, 32, backend=backend) as ctx:
        _draw_frame(gl, (1, 0, 0), 0, 1)
        compiled = ctx.stats["compiles"]
        assert compiled == 2  # triangles and points
        for k in range(20):
            _draw_frame(gl, (k / 20, 1 - k / 20, 0.5), 10 * k, 1 + k % 5)
        assert ctx.stats["compiles"] == compiled
        assert ctx.stats["hits"] >= 40
        _draw_frame(gl, (1, 1, 1), 0, 1, flat=True)  # the shape changes
        assert ctx.stats["compiles"] == compiled + 2
        _draw_frame(gl, (1, 1, 1), 5, 2, flat=True)
        _draw_frame(gl, (1, 1, 1), 5, 2, flat=False)
        assert ctx.stats["compiles"] == compiled + 2
        assert ctx.stats["programs"] == 4
    ctx.release()


def test_keys_are_canonical():
    # The unfilled geometry stage needs point snapping exactly when it emits points.
    assert program.make_key(True, program.GL_POINT) == program.make_key(1, program.GL_POINT, points=True)
    assert program.make_key(False) == program.make_key(0, 0, False)
    assert hash(program.make_key(1)) == hash(program.make_key(True))


def _preprocessed(source):
    """``source`` through the C preprocessor (GLSL's is the same for what
    the chunks use), without #version / #extension and blank lines."""
    body = "\n".join(line for line in source.splitlines()
                     if not line.startswith(("#version", "#extension")))
    out = subprocess.run(["cpp", "-P", "-undef", "-nostdinc"], input=body, text=True,
                         capture_output=True, check=True).stdout
    return [" ".join(line.split()) for line in out.splitlines() if line.strip()]


def _sources(key):
    return [s for s in program.compose(key, 4)[:3] if s is not None]


@pytest.mark.skipif(shutil.which("cpp") is None, reason="needs cpp")
def test_dropped_key_fields_give_the_same_code():
    """statekey.build_key drops the local viewer where no exponent is lit:
    the programs are the same code, compared here after preprocessing."""
    lights = ((0, 0, 0, 1), (1, 1, 1, 0))
    for phong in (False, True):
        for two_side in (0, 1):
            lit = program.LightingKey(lights, 1, two_side, 0, 0, 0, 2, 1, 0)
            viewer = program.make_key(False, lighting=lit, phong=phong)
            plain = program.make_key(False, lighting=lit._replace(local_viewer=0), phong=phong)
            assert "#define FF_LOCAL_VIEWER 1" in program.defines(viewer)
            assert list(map(_preprocessed, _sources(viewer))) == \
                list(map(_preprocessed, _sources(plain)))
            # (it does matter with an exponent: the comparison can fail)
            viewer, plain = (k._replace(lighting=k.lighting._replace(shininess_zero=0))
                             for k in (viewer, plain))
            assert list(map(_preprocessed, _sources(viewer))) != \
                list(map(_preprocessed, _sources(plain)))


def test_lighting_defines_go_to_the_stage_that_lights():
    """Each stage has its own #define block (program.stage_defines): the
    lighting equation's lines (the light masks of lighting_pars.glsl's loop,
    the material sources) go to the vertex stage under Gouraud shading and to
    the fragment stage under Phong shading; what the FFVertex block carries
    goes to every stage; defines() is their union."""
    lights = ((1, 1, 0, 0), (4, 0, 1, 1))  # GL_LIGHT1 directional, GL_LIGHT4 an attenuated spot
    lit = program.LightingKey(lights, 0, 1, 0, 0, 0, 2, 0, 0)
    masks = ["#define FF_LIGHTS 0x12", "#define FF_LIGHTS_DIRECTIONAL 0x02",
             "#define FF_LIGHTS_SPOT 0x10", "#define FF_LIGHTS_ATTENUATED 0x10"]
    for phong in (False, True):
        key = program.make_key(False, lighting=lit, phong=phong)
        blocks = {stage: text.splitlines() for stage, text in program.stage_defines(key).items()}
        lighting, other = (program.FRAGMENT, program.VERTEX) if phong else \
            (program.VERTEX, program.FRAGMENT)
        assert all(line in blocks[lighting] for line in masks)
        assert "#define FF_FRONT_DIFFUSE u_mat_diffuse[0]" in blocks[lighting]
        for stage in (other, program.GEOMETRY):
            assert not any(line.startswith(("#define FF_LIGHTS", "#define FF_FRONT_"))
                           for line in blocks[stage])
        for stage in program.STAGES:
            assert "#define FF_TWO_SIDE 1" in blocks[stage]
            assert ("#define FF_PHONG 1" in blocks[stage]) == phong
        assert "#define FF_NORMALS 2" in blocks[program.VERTEX]
        assert "#define FF_NORMALS 2" not in blocks[program.FRAGMENT]
        union = set(program.defines(key).splitlines())
        assert union == set().union(*map(set, blocks.values()))


def test_fragment_feature_defines_go_to_the_fragment_stage():
    """A feature's #define lines go to the stages it names (Feature.stages,
    or a (line, stages) pair): the alpha test, the polygon stipple and the
    points' scissor row are the fragment stage's alone."""
    from fixedfunc.constants import GL_GREATER
    key = program.make_key(False, alpha_test=GL_GREATER, raster=("polygon_stipple",))
    blocks = program.stage_defines(key)
    for line in ("#define FF_ALPHA_TEST 1", "#define FF_POLYGON_STIPPLE 1"):
        assert line in blocks[program.FRAGMENT].splitlines()
        assert line not in blocks[program.VERTEX] and line not in blocks[program.GEOMETRY]
    points = program.make_key(False, points=True, raster=("point_scissor",))
    assert "#define FF_POINT_SCISSOR 1" in program.stage_defines(points)[program.FRAGMENT]
    assert "FF_POINT_SCISSOR" not in program.stage_defines(points)[program.VERTEX]


@pytest.mark.parametrize("kind", ["snapped", "sprite"])
def test_flat_points_keep_their_key(check, kind):
    """Flat and smooth points under a perspective, with colors whose last
    bit an interpolation moves (0.5): exact against Mesa.  ``flat`` cannot
    leave the key for points (issue 14 asked it): with the smooth program a
    flat point's 0.5 comes out 127 where Mesa's constant gives 128 (measured,
    statekey.py).  (Smooth points are left out: their blended edges are 1 off
    already, not traced.)"""

    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 7.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -2.5)
        gl.glRotatef(-61.0, -0.391, 0.196, 0.289)
        gl.glPointSize(4.0)
        if kind == "sprite":
            gl.glEnable(gl.GL_POINT_SPRITE)
        for k, shade in enumerate((gl.GL_FLAT, gl.GL_SMOOTH)):
            gl.glShadeModel(shade)
            gl.glBegin(gl.GL_POINTS)
            for i in range(24):
                a = i * 0.7 + k * 0.35
                gl.glColor4f(0.5, 0.5 + 0.02 * i, 0.25 + 0.5 * np.sin(a) ** 2, 0.5)
                gl.glVertex3f(0.9 * np.cos(a), 0.9 * np.sin(a), 0.6 * np.sin(3 * a))
            gl.glEnd()
    check(scene, 48, 48, off_threshold=0, max_off_fraction=0.0)


def test_defines_one_line_per_feature():
    key = program.make_key(True, program.GL_LINE)
    lines = program.defines(key).splitlines()
    assert "#define FF_FLAT 1" in lines and "#define FF_UNFILLED 1" in lines
    assert program.defines(program.make_key(False)) == ""


def test_include_resolution_and_errors(monkeypatch):
    src = program.resolve_includes("ff_vertex")
    assert "#include" not in src and "gl_Position = u_mvp[FF_SLOT] * a_position;" in src
    monkeypatch.setitem(program._chunk_cache, "loop_a", "#include <loop_b>\n")
    monkeypatch.setitem(program._chunk_cache, "loop_b", "#include <loop_a>\n")
    with pytest.raises(ShaderCompileError, match="loop_a -> loop_b -> loop_a"):
        program.resolve_includes("loop_a")
    monkeypatch.setitem(program._chunk_cache, "parent", "#include <no_such_chunk>\n")
    with pytest.raises(ShaderCompileError, match="no_such_chunk.*included from parent.glsl"):
        program.resolve_includes("parent")


def test_compile_error_shows_the_failing_lines_and_key(backend, monkeypatch):
    broken = program.load_chunk("color_vertex") + "    this is not glsl;\n"
    monkeypatch.setitem(program._chunk_cache, "color_vertex", broken)
    with fixedfunc.headless(8, 8, backend=backend) as ctx:
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0, 0)
        gl.glEnd()
        with pytest.raises(ShaderCompileError) as info:
            gl.glFinish()
    ctx.release()
    text = str(info.value)
    assert "ProgramKey(" in text and "vertex shader" in text
    marked = [line for line in text.splitlines() if line.startswith(">")]
    assert marked and "this is not glsl" in "\n".join(text.splitlines())
    assert sum(1 for line in text.splitlines() if line[:1] in (" ", ">") and ":" in line) >= 7


def _lit_frame(gl, k):
    gl.glLoadIdentity()
    gl.glRotatef(7 * k, 0, 1, 0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [k / 10, 0.5, 1 - k / 10, 1])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [k - 5, 1, 2, 0])         # stays directional
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [1, k - 5, 2, 1])         # stays positional
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 20 + k)                 # stays a spot
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, k)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 0.1 + k / 10)    # stays attenuated
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.1 * k, 0.1, 0.1, 1])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.5, k / 10, 0.5, 1])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 5 + k)                  # stays non-zero
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0, 0, 1)
    gl.glVertex3f(-1, -1, 0)
    gl.glVertex3f(1, -1, 0)
    gl.glVertex3f(0, 1, 0)
    gl.glEnd()
    gl.glFinish()


def test_lighting_value_changes_never_compile(backend):
    with fixedfunc.headless(32, 32, backend=backend) as ctx:
        _lit_frame(gl, 1)
        compiled = ctx.stats["compiles"]
        for k in range(2, 10):
            _lit_frame(gl, k)
        assert ctx.stats["compiles"] == compiled
        # Shape changes do compile: light 0 becomes positional...
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0, 0, 1, 1])
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(-1, -1)
        gl.glVertex2f(1, -1)
        gl.glVertex2f(0, 1)
        gl.glEnd()
        gl.glFinish()
        assert ctx.stats["compiles"] == compiled + 1
        # ... and the same state again is a cache hit.
        _lit_frame(gl, 3)
        assert ctx.stats["compiles"] == compiled + 1
    ctx.release()


def test_lighting_keys_are_canonical(backend):
    """Lighting off: no lighting field; light bits that cannot matter are zeroed."""
    from fixedfunc.primitives import LINE_CLASS, TRIANGLE_CLASS
    with fixedfunc.headless(8, 8, backend=backend) as ctx:
        r = ctx.renderer
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        assert r._key(TRIANGLE_CLASS).lighting is None
        gl.glEnable(gl.GL_LIGHTING)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.5)  # directional: no effect
        lit = r._key(TRIANGLE_CLASS).lighting
        assert lit.lights == ((0, 1, 0, 0),) and lit.two_side == 1
        assert r._key(LINE_CLASS).lighting.two_side == 0  # lines show the front color
    ctx.release()


def _key_changes_scene(gl, glu):
    """One prebuilt lit list called 16 times, each kind of state the program
    key reads changed between two calls (and a call with no change)."""
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y in ((-1, -1), (1, -1), (0, 1), (-1, 1), (-0.2, 0.8), (-1, -0.2)):
        gl.glNormal3f(0.3 * x, 0.3 * y, 1.0)
        gl.glTexCoord2f(0.5 * x + 0.5, 0.5 * y + 0.5)
        gl.glVertex3f(0.1 * x, 0.1 * y, 0.05 * x * y)
    gl.glEnd()
    gl.glEndList()
    texture = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, texture)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    bytes((255, 255, 255, 255, 60, 200, 90, 255, 200, 60, 90, 255,
                           255, 255, 255, 255)))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glFogf(gl.GL_FOG_END, 3.0)
    changes = [
        lambda: None,
        lambda: gl.glShadeModel(gl.GL_FLAT),
        lambda: gl.glShadeModel(gl.GL_SMOOTH),
        lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0),  # (the half vector)
        lambda: gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1),
        lambda: gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.2, 0.3, 1.0, 1.0)),
        lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 60.0),
        lambda: gl.glEnable(gl.GL_LIGHT1),
        lambda: gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL,
                                 gl.GL_SEPARATE_SPECULAR_COLOR),
        lambda: gl.glEnable(gl.GL_COLOR_MATERIAL),
        lambda: gl.glEnable(gl.GL_FOG),
        lambda: gl.glEnable(gl.GL_TEXTURE_2D),
        lambda: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL),
        lambda: (gl.glMatrixMode(gl.GL_TEXTURE), gl.glScalef(2.0, 2.0, 1.0),
                 gl.glMatrixMode(gl.GL_MODELVIEW)),
        lambda: gl.glDisable(gl.GL_LIGHTING),
        lambda: (gl.glAlphaFunc(gl.GL_GREATER, 0.5), gl.glEnable(gl.GL_ALPHA_TEST),
                 gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)),
    ]
    for k, change in enumerate(changes):
        change()
        gl.glColor4f(0.2 + 0.05 * k, 0.9 - 0.05 * k, 0.5, 0.4 + 0.04 * k)
        gl.glPushMatrix()
        gl.glTranslatef(-0.75 + 0.5 * (k % 4), 0.75 - 0.5 * (k // 4), 0.0)
        gl.glCallList(lst)
        gl.glPopMatrix()


def test_cached_keys_follow_every_change_between_list_calls(check, monkeypatch):
    """The renderer keeps a draw's program key while nothing it reads changed
    (Renderer._key, State.key_serial): calls of one list with each kind of
    key-fed state changed in between (shade model, shininess, local viewer,
    positional light, spot, another light, separate specular, color
    material, fog, texturing, env mode, texture matrix, lighting off, alpha
    test, polygon mode) render as Mesa's, every cached key compared with a
    fresh one (CHECK_KEYS)."""
    from fixedfunc import renderer
    monkeypatch.setattr(renderer, "CHECK_KEYS", True)
    check(_key_changes_scene, 64, 64)


def test_the_key_check_sees_a_missing_bump(backend, monkeypatch):
    """CHECK_KEYS fails where a change forgets its key_serial bump (here:
    State._touch's, undone), so the test above can fail."""
    from fixedfunc import renderer, state, testing
    monkeypatch.setattr(renderer, "CHECK_KEYS", True)
    touch = state.State._touch

    def forgetful(self, values=False):
        serial = self.key_serial
        touch(self, values)
        self.key_serial = serial
    monkeypatch.setattr(state.State, "_touch", forgetful)
    monkeypatch.setattr(state.State, "set_capability", _unbumped(state.State.set_capability))
    with pytest.raises(AssertionError, match="stale program key"):
        testing.render_fixedfunc(_key_changes_scene, 32, 32, backend)


def _unbumped(method):
    def call(self, *args):
        serial = self.key_serial
        method(self, *args)
        self.key_serial = serial
    return call


def test_an_unchanged_state_builds_no_key(backend, monkeypatch):
    """Issue 13: a draw whose state did not change reuses its key, never
    building it again (frames of 30 list calls: the instanced draws of
    each frame after the first build none)."""
    from fixedfunc import renderer
    monkeypatch.setattr(renderer, "CHECK_KEYS", False)  # (its fresh keys would count)
    built = []
    build = renderer.build_key
    monkeypatch.setattr(renderer, "build_key", lambda *a: built.append(1) or build(*a))
    with fixedfunc.headless(32, 32, backend=backend) as ctx:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glNormal3f(0, 0, 1)
        for x, y in ((-1, -1), (1, -1), (0, 1)):
            gl.glVertex2f(0.05 * x, 0.05 * y)
        gl.glEnd()
        gl.glEndList()
        for frame in range(3):
            if frame == 1:
                first = len(built)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            for k in range(30):
                gl.glPushMatrix()
                gl.glTranslatef(-0.9 + 0.06 * k, 0.0, 0.0)
                gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (k / 30, 0.5, 0.2, 1.0))
                gl.glCallList(lst)
                gl.glPopMatrix()
            gl.glFinish()
        assert first >= 1 and ctx.stats["draws"] >= 3
        assert len(built) == first
    ctx.release()
