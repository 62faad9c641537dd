"""moderngl code beside fixedfunc in one context, against Mesa doing the same
in one compatibility context (the modern pass there restores what it changes,
glPushAttrib/glPopAttrib: moderngl's changes never leak into fixedfunc's GL
state, and fixedfunc's record of what it set never goes stale)."""
import ctypes

import moderngl
import numpy as np
import pytest

import fixedfunc
from fixedfunc import gl as ffgl
from fixedfunc import glu as ffglu
from fixedfunc import testing

W = H = 32
VS = """#version 330
layout(location = 0) in vec2 in_pos;
out vec2 uv;
void main() { uv = in_pos * 0.5 + 0.5; gl_Position = vec4(in_pos, 0.25, 1.0); }
"""
FS = """#version 330
uniform vec4 color;
uniform sampler2D tex;
in vec2 uv;
out vec4 frag;
void main() { frag = color * texture(tex, uv); }
"""
TRIANGLE = np.array([-0.9, -0.9, 0.9, -0.6, -0.2, 0.9], "f4")  # not symmetric in y
CHECKER = np.array([[255, 255, 255, 255] if (i + j) % 2 else [40, 200, 90, 255]
                    for i in range(4) for j in range(4)], np.uint8)
STRIPES = np.array([[255, 0, 0, 255] if i % 2 else [0, 0, 255, 255]
                    for i in range(4) for j in range(4)], np.uint8)


def fixed_pass_1(gl, glu):
    gl.glViewport(0, 0, W, H)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    q = glu.gluNewQuadric()
    glu.gluSphere(q, 0.7, 12, 8)
    glu.gluDeleteQuadric(q)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    CHECKER.tobytes())


def fixed_pass_2(gl, glu):
    # depth test still on, blending still off, fixedfunc's texture on unit 0,
    # and its viewport: a quarter of the frame
    gl.glViewport(0, 0, W // 2, H // 2)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glColor4f(1, 1, 1, 0.3)
    gl.glBegin(gl.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(2 * s - 1.0, 2 * t - 1.0, 0.5)
    gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_2D)


def mesa_modern_pass(GL):
    """The modern pass in the compatibility context, restoring what it changes."""
    from OpenGL.GL import shaders
    GL.glPushAttrib(GL.GL_ALL_ATTRIB_BITS)
    prog = shaders.compileProgram(shaders.compileShader(VS, GL.GL_VERTEX_SHADER),
                                  shaders.compileShader(FS, GL.GL_FRAGMENT_SHADER))
    vao = GL.glGenVertexArrays(1)
    GL.glBindVertexArray(vao)
    vbo = GL.glGenBuffers(1)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, vbo)
    GL.glBufferData(GL.GL_ARRAY_BUFFER, TRIANGLE.nbytes, TRIANGLE, GL.GL_STATIC_DRAW)
    GL.glEnableVertexAttribArray(0)
    GL.glVertexAttribPointer(0, 2, GL.GL_FLOAT, GL.GL_FALSE, 0, None)
    tex = GL.glGenTextures(1)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    STRIPES.tobytes())
    GL.glUseProgram(prog)
    GL.glUniform4f(GL.glGetUniformLocation(prog, "color"), 1.0, 1.0, 0.2, 0.5)
    GL.glUniform1i(GL.glGetUniformLocation(prog, "tex"), 0)
    GL.glViewport(0, 0, W, H)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
    GL.glUseProgram(0)
    GL.glBindVertexArray(0)
    GL.glDeleteTextures([tex])
    GL.glPopAttrib()
    GL.glBindTexture(GL.GL_TEXTURE_2D, 1)  # (GL_TEXTURE_BIT restored it; said again)


def moderngl_pass(mgl):
    prog = mgl.program(vertex_shader=VS, fragment_shader=FS)
    vbo = mgl.buffer(TRIANGLE.tobytes())
    vao = mgl.vertex_array(prog, [(vbo, "2f", "in_pos")])
    tex = mgl.texture((4, 4), 4, STRIPES.tobytes())
    tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    tex.use(0)
    prog["color"].value = (1.0, 1.0, 0.2, 0.5)
    prog["tex"].value = 0
    mgl.viewport = (0, 0, W, H)
    mgl.disable(moderngl.DEPTH_TEST)
    mgl.enable(moderngl.BLEND)
    mgl.blend_func = moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA
    vao.render(moderngl.TRIANGLES)
    return [prog, vbo, vao, tex]


def _mesa_reference():
    def scene(GL, GLU):
        fixed_pass_1(GL, GLU)
        mesa_modern_pass(GL)
        fixed_pass_2(GL, GLU)
    return testing.render_mesa(scene, W, H)


@pytest.mark.parametrize("how", ["scope", "held handle"])
def test_a_moderngl_pass_between_fixed_function_passes(backend, how):
    expected = _mesa_reference()
    ctx = fixedfunc.headless(W, H, backend=backend)
    try:
        mgl = ctx.mgl  # held from the start, as the stale-handle case
        fixed_pass_1(ffgl, ffglu)
        if how == "scope":
            with ctx.modern() as scoped:
                objects = moderngl_pass(scoped)
        else:
            objects = moderngl_pass(mgl)
        fixed_pass_2(ffgl, ffglu)
        actual = ctx.read_array()
        for obj in objects:
            obj.release()
    finally:
        ctx.release()
    # the modern pass is there, and fixedfunc's second pass drew with its own state
    testing.assert_images_match(expected, actual, f"interop-{how}-{backend}",
                                max_off_fraction=0, off_threshold=0, max_mean=1e-9)
    assert len({tuple(p) for p in expected.reshape(-1, 4)}) > 20


def test_a_viewport_set_through_a_held_handle_is_not_fixedfuncs():
    """The issue's case: a viewport set through moderngl drew 1024 red pixels
    where fixedfunc's glViewport asked for 256."""
    def square(gl):
        gl.glColor3f(1, 0, 0)
        gl.glRectf(-1, -1, 1, 1)

    ctx = fixedfunc.headless(W, H)
    try:
        mgl = ctx.mgl
        ffgl.glViewport(0, 0, 16, 16)
        square(ffgl)
        mgl.viewport = (0, 0, W, H)
        ffgl.glClear(ffgl.GL_COLOR_BUFFER_BIT)
        square(ffgl)
        red = int((ctx.read_array()[..., 0] == 255).sum())
    finally:
        ctx.release()
    assert red == 256


def test_primitive_restart_for_moderngl_code_only():
    """moderngl turns GL_PRIMITIVE_RESTART on; fixedfunc's draws go without
    it (no index list of fixedfunc holds the restart index, and llvmpipe
    would read every index for it), moderngl code finds it on again."""
    restart = 0x8F9D  # GL_PRIMITIVE_RESTART
    ctx = fixedfunc.headless(8, 8)
    try:
        ffgl.glRectf(-1, -1, 1, 1)
        ffgl.glFinish()
        assert not ctx.raw.glIsEnabled(restart)
        with ctx.modern() as mgl:
            mgl.clear(0.0, 0.0, 0.0, 1.0)  # (a call through the guard)
            assert ctx.raw.glIsEnabled(restart)
        ffgl.glRectf(-1, -1, 1, 1)
        ffgl.glFinish()
        assert not ctx.raw.glIsEnabled(restart)
    finally:
        ctx.release()


def test_guarded_objects_pass_for_moderngl_ones():
    ctx = fixedfunc.headless(8, 8)
    try:
        assert isinstance(ctx.mgl, moderngl.Context)
        buf = ctx.mgl.buffer(reserve=16)
        assert isinstance(buf, moderngl.Buffer) and buf.size == 16
        prog = ctx.mgl.program(vertex_shader=VS, fragment_shader=FS)
        vao = ctx.mgl.vertex_array(prog, [(buf, "2f", "in_pos")])  # guards taken as arguments
        assert isinstance(vao, moderngl.VertexArray) and "color" in prog
        for obj in (vao, prog, buf):
            obj.release()
    finally:
        ctx.release()


def test_from_moderngl_draws_in_a_users_context_and_hands_it_back(backend):
    def scene(gl, glu):
        fixed_pass_1(gl, glu)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glColor3f(0.2, 0.9, 0.4)
        gl.glRectf(-0.9, 0.3, -0.3, 0.9)  # upper left: the flip would show

    expected = testing.render_mesa(scene, W, H)
    # the user's context: a standalone one (a window's works alike), its own framebuffer
    user = moderngl.create_standalone_context(backend="egl", require=330)
    try:
        target = user.simple_framebuffer((W, H))
        target.use()
        target.clear(0.0, 0.0, 0.0, 1.0)
        ctx = fixedfunc.Context.from_moderngl(user, framebuffer=target)
        try:
            assert ctx.backend == "moderngl" and (ctx.width, ctx.height) == (W, H)
            with ctx:
                scene(ffgl, ffglu)
            ctx.blit()
            assert user.fbo is target  # handed back
            shown = np.frombuffer(target.read(components=4), np.uint8).reshape(H, W, 4)[::-1]
            testing.assert_images_match(expected, shown, f"from-moderngl-{backend}",
                                        max_off_fraction=0, off_threshold=0, max_mean=1e-9)
            np.testing.assert_array_equal(ctx.read_array(), expected)
            # the user's own drawing after it: GL_LOWER_LEFT again (y up, row 0 at the bottom)
            prog = user.program(vertex_shader=VS, fragment_shader=FS)
            vbo = user.buffer(np.array([-1, 0.5, 1, 0.5, 0, 1], "f4").tobytes())
            vao = user.vertex_array(prog, [(vbo, "2f", "in_pos")])
            white = user.texture((1, 1), 4, b"\xff\xff\xff\xff")
            white.use(0)
            prog["color"].value = (1, 1, 1, 1)
            user.disable(moderngl.DEPTH_TEST | moderngl.BLEND)
            target.clear(0.0, 0.0, 0.0, 1.0)
            vao.render()
            rows = np.frombuffer(target.read(components=4), np.uint8).reshape(H, W, 4)
            lit = np.nonzero(rows[..., 0].max(axis=1))[0]
            assert lit.min() >= 3 * H // 4 - 1, lit  # the top rows, counted from the bottom
        finally:
            ctx.release()
        user.buffer(reserve=4).release()  # the user's context lives on
    finally:
        user.release()
