"""State key, GLSL composition and the program cache."""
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
