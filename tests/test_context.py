"""Contexts: backends, read-back, PNGs, several contexts, moderngl interop."""
import os
import subprocess
import sys

import numpy as np
import pytest

import fixedfunc
from fixedfunc import gl, testing


def _triangle(gl, glu):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(-0.9, -0.9)
    gl.glColor3f(0, 1, 0)
    gl.glVertex2f(0.9, -0.9)
    gl.glColor3f(0, 0, 1)
    gl.glVertex2f(0.0, 0.9)
    gl.glEnd()


def test_headless_context_is_current_and_reads_back(backend, tmp_path):
    ctx = fixedfunc.headless(48, 32, backend=backend)
    try:
        assert ctx.backend == backend
        _triangle(gl, None)
        arr = ctx.read_array()
        assert arr.shape == (32, 48, 4) and arr.dtype == np.uint8
        # Top row first: the apex (top) is blue-ish, the base (bottom) is not.
        assert arr[4, 24, 2] > arr[4, 24, 0]
        assert arr[-4, 4, 0] > arr[-4, 4, 2]
        img = ctx.read_image()
        assert img.size == (48, 32) and img.mode == "RGBA"
        path = ctx.save(tmp_path / "frame.png")
        from PIL import Image
        with Image.open(path) as reread:  # opaque RGB by default, as a window shows it
            assert reread.format == "PNG" and reread.mode == "RGB"
            np.testing.assert_array_equal(np.asarray(reread), arr[..., :3])
        with Image.open(ctx.save(tmp_path / "frame-rgba.png", alpha=True)) as reread:
            assert reread.mode == "RGBA"
            np.testing.assert_array_equal(np.asarray(reread), arr)
        expected = testing.render_mesa(_triangle, 48, 32)
        testing.assert_images_match(expected, arr, f"readback-{backend}")
    finally:
        ctx.release()


def test_auto_backend_prefers_egl():
    ctx = fixedfunc.headless(8, 8)
    try:
        assert ctx.backend == "egl"
        assert "Core Profile" in ctx.info["GL_VERSION"]
    finally:
        ctx.release()


def test_several_contexts_side_by_side():
    a = fixedfunc.headless(16, 16, backend="egl")
    b = fixedfunc.headless(16, 16, backend="osmesa")
    c = fixedfunc.headless(16, 16, backend="egl")
    try:
        for ctx, color in ((a, (1, 0, 0, 1)), (b, (0, 1, 0, 1)), (c, (0, 0, 1, 1))):
            with ctx:
                gl.glClearColor(*color)
                gl.glClear(gl.GL_COLOR_BUFFER_BIT)
                gl.glTranslatef(0.25, 0, 0)
        with a:
            with b:  # nested: b is current inside, a again after
                assert fixedfunc.context.current() is b
                np.testing.assert_array_equal(b.read_array()[0, 0], [0, 255, 0, 255])
            assert fixedfunc.context.current() is a
            gl.glTranslatef(0.25, 0, 0)
            assert gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)[3, 0] == 0.5
        with c:
            assert gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)[3, 0] == 0.25
        c.release()
        np.testing.assert_array_equal(a.read_array()[0, 0], [255, 0, 0, 255])
        np.testing.assert_array_equal(b.read_array()[0, 0], [0, 255, 0, 255])
    finally:
        for ctx in (a, b, c):
            ctx.release()


def test_moderngl_draws_into_the_same_frame(backend):
    """fixedfunc, then moderngl through ctx.mgl, then fixedfunc again."""
    def reference(gl, glu):
        _triangle(gl, glu)
        gl.glColor3f(1.0, 1.0, 0.0)          # what the moderngl program draws
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(-0.2, 0.2)
        gl.glVertex2f(0.8, 0.2)
        gl.glVertex2f(0.3, 0.8)
        gl.glEnd()
        gl.glPointSize(4)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3f(1, 1, 1)
        gl.glVertex2f(-0.5, 0.5)
        gl.glEnd()

    ctx = fixedfunc.headless(64, 64, backend=backend)
    try:
        _triangle(gl, None)
        mgl = ctx.mgl
        prog = mgl.program(
            vertex_shader="#version 330\nin vec2 p; void main() { gl_Position = vec4(p, 0, 1); }",
            fragment_shader="#version 330\nout vec4 c; void main() { c = vec4(1, 1, 0, 1); }")
        vbo = mgl.buffer(np.array([-0.2, 0.2, 0.8, 0.2, 0.3, 0.8], "f4").tobytes())
        vao = mgl.vertex_array(prog, [(vbo, "2f", "p")])
        mgl.disable(mgl.DEPTH_TEST)
        mgl.point_size = 9.0  # fixedfunc must re-apply its own state afterwards
        vao.render()
        gl.glPointSize(4)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3f(1, 1, 1)
        gl.glVertex2f(-0.5, 0.5)
        gl.glEnd()
        actual = ctx.read_array()
    finally:
        ctx.release()
    testing.assert_images_match(testing.render_mesa(reference, 64, 64), actual, f"mgl-{backend}")


def test_bad_sizes():
    with pytest.raises(ValueError):
        fixedfunc.headless(0, 10)
    with pytest.raises(ValueError):
        fixedfunc.headless(10, 10, backend="vulkan")


def test_released_context_refuses_use():
    ctx = fixedfunc.headless(8, 8)
    ctx.release()
    with pytest.raises(RuntimeError, match="released"):
        ctx.make_current()
    with pytest.raises(fixedfunc.NoCurrentContextError):
        gl.glLoadIdentity()


def _run_without_libraries(code):
    env = dict(os.environ, FIXEDFUNC_EGL_LIBRARY="/nonexistent/libEGL.so.1",
               FIXEDFUNC_OSMESA_LIBRARY="/nonexistent/libOSMesa.so.8")
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                          timeout=120)


def test_missing_libraries_name_the_fix():
    r = _run_without_libraries(
        "import fixedfunc\n"
        "try:\n    fixedfunc.headless(8, 8)\n"
        "except fixedfunc.BackendUnavailable as e:\n    print('MESSAGE', e)\n")
    assert r.returncode == 0, r.stderr
    assert "MESSAGE" in r.stdout
    for needle in ("libegl1", "libgl1-mesa-dri", "libosmesa6", "egl:", "osmesa:"):
        assert needle in r.stdout
    assert "Traceback" not in r.stdout + r.stderr


def test_missing_libraries_cli_message():
    r = _run_without_libraries("import sys; from fixedfunc.__main__ import main; "
                               "sys.exit(main(['render', '/dev/null']))")
    assert r.returncode == 1
    assert "apt-get install libegl1 libgl1-mesa-dri libosmesa6" in r.stderr
    assert "Traceback" not in r.stderr


@pytest.mark.skipif(not sys.platform.startswith("linux") or
                    __import__("platform").libc_ver()[0] != "glibc", reason="glibc's malloc")
def test_frame_sized_memory_stays_in_the_heap():
    """After a context is made, freeing and allocating again a few MB (a
    frame's transient memory) reuses the same pages: glibc's thresholds were
    raised (context._raise_malloc_thresholds), so the block is neither
    mapped afresh nor trimmed off the heap's top.  In a fresh process, since
    the thresholds only grow."""
    code = """if 1:
        import resource, numpy as np, fixedfunc
        ctx = fixedfunc.headless(8, 8)
        faults = []
        for _ in range(3):
            before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
            block = np.ones(6 << 20, np.uint8)
            faults.append(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
            del block
        print(faults[1:])
        ctx.release()
    """
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert max(eval(out)) < 100, out  # (1536 pages when mapped afresh)
