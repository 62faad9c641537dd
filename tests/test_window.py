"""fixedfunc.window: a glfw window on a real X server (Xvfb), drawing like headless().

Every frame is checked against the same calls on a headless context and,
through it, against Mesa; what the window shows is read back from the X
server itself (XGetImage); input comes from XTest, the X server's own
synthetic devices, as a user's keyboard and mouse would.
"""
import ctypes
import json
import os
import subprocess
import sys
import time

import numpy as np
import pytest

import fixedfunc
from fixedfunc import backends, gl, testing

glfw = pytest.importorskip("glfw")

GL_VIEWPORT = 0x0BA2
GL_BACK = 0x0405
GL_READ_FRAMEBUFFER = 0x8CA8
GL_FRAMEBUFFER = 0x8D40
GL_PACK_ALIGNMENT = 0x0D05
GL_RGBA = 0x1908
GL_UNSIGNED_BYTE = 0x1401


def _setup(gl, width=64, height=48, dx=0.0):
    gl.glViewport(0, 0, width, height)
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -2, 2)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(dx, 0, 0)
    gl.glRotatef(20, 0, 0, 1)


def _scene(gl, glu, width=64, height=48):
    """Depth-tested smooth and flat triangles, lines and wide points: points
    land by the frame's height, so a frame of the wrong size shows."""
    _setup(gl, width, height)
    _draw(gl)


def _draw(gl):
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0); gl.glVertex3f(-0.9, -0.8, 0.5)
    gl.glColor3f(0, 1, 0); gl.glVertex3f(0.8, -0.7, -0.5)
    gl.glColor3f(0, 0, 1); gl.glVertex3f(-0.1, 0.9, 0.0)
    gl.glEnd()
    gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1, 1, 0); gl.glVertex3f(-0.2, -0.2, -0.8)
    gl.glColor3f(0, 1, 1); gl.glVertex3f(0.6, -0.2, 0.8)
    gl.glVertex3f(0.6, 0.6, 0.8)
    gl.glVertex3f(-0.2, 0.6, -0.8)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(1, 1, 1)
    for i in range(7):
        gl.glVertex2f(-0.85 + 0.27 * i, 0.83 - 0.11 * i)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glColor3f(1, 0, 1)
    gl.glVertex2f(-0.95, 0.95); gl.glVertex2f(0.3, -0.95); gl.glVertex2f(0.95, 0.4)
    gl.glEnd()


def _overdraw(gl):
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0.5, 0); gl.glVertex2f(-1, -1); gl.glVertex2f(0, -1); gl.glVertex2f(-1, 0)
    gl.glEnd()


def _headless(scene, width, height, samples=0):
    ctx = fixedfunc.headless(width, height, backend="egl", samples=samples)
    try:
        scene(gl, None)
        return ctx.read_array()
    finally:
        ctx.release()


def _read_default_back_buffer(ctx):
    """glReadPixels of the window's default framebuffer, back buffer, top row first."""
    with ctx.modern():  # fixedfunc's drawing first, its GL state set again after
        read_buffer = ctypes.CFUNCTYPE(None, ctypes.c_uint)(glfw.get_proc_address("glReadBuffer"))
        w, h = ctx.framebuffer_size
        out = (ctypes.c_ubyte * (w * h * 4))()
        ctx.raw.glBindFramebuffer(GL_READ_FRAMEBUFFER, 0)
        read_buffer(GL_BACK)
        ctx.raw.glPixelStorei(GL_PACK_ALIGNMENT, 1)
        ctx.raw.glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out)
        ctx.raw.glBindFramebuffer(GL_FRAMEBUFFER, ctx.fbo.glo)
        return np.frombuffer(out, np.uint8).reshape(h, w, 4)[::-1].copy()


# -- the X server's side: what the window shows, and synthetic input ------------
class _XImage(ctypes.Structure):
    _fields_ = [("width", ctypes.c_int), ("height", ctypes.c_int), ("xoffset", ctypes.c_int),
                ("format", ctypes.c_int), ("data", ctypes.c_void_p),
                ("byte_order", ctypes.c_int), ("bitmap_unit", ctypes.c_int),
                ("bitmap_bit_order", ctypes.c_int), ("bitmap_pad", ctypes.c_int),
                ("depth", ctypes.c_int), ("bytes_per_line", ctypes.c_int),
                ("bits_per_pixel", ctypes.c_int), ("red_mask", ctypes.c_ulong),
                ("green_mask", ctypes.c_ulong), ("blue_mask", ctypes.c_ulong),
                ("obdata", ctypes.c_void_p),
                ("destroy_image", ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p))]


class _XClientMessage(ctypes.Structure):
    _fields_ = [("type", ctypes.c_int), ("serial", ctypes.c_ulong),
                ("send_event", ctypes.c_int), ("display", ctypes.c_void_p),
                ("window", ctypes.c_ulong), ("message_type", ctypes.c_ulong),
                ("format", ctypes.c_int), ("l", ctypes.c_long * 5),
                ("pad", ctypes.c_long * 12)]  # XEvent is 24 longs


class XClient:
    """A second X connection, as another client (the user's devices, a window
    manager) would have: XGetImage, XTest input, WM_DELETE_WINDOW."""

    def __init__(self):
        v, i, ul, u = ctypes.c_void_p, ctypes.c_int, ctypes.c_ulong, ctypes.c_uint
        x = self.x = ctypes.CDLL("libX11.so.6")
        t = self.t = ctypes.CDLL("libXtst.so.6")
        x.XOpenDisplay.restype = v
        x.XOpenDisplay.argtypes = [ctypes.c_char_p]
        x.XGetImage.restype = ctypes.POINTER(_XImage)
        x.XGetImage.argtypes = [v, ul, i, i, u, u, ul, i]
        x.XStringToKeysym.restype = ul
        x.XStringToKeysym.argtypes = [ctypes.c_char_p]
        x.XKeysymToKeycode.restype = ctypes.c_ubyte
        x.XKeysymToKeycode.argtypes = [v, ul]
        x.XInternAtom.restype = ul
        x.XInternAtom.argtypes = [v, ctypes.c_char_p, i]
        x.XSendEvent.argtypes = [v, ul, i, ctypes.c_long, ctypes.c_void_p]
        x.XSync.argtypes = [v, i]
        x.XCloseDisplay.argtypes = [v]
        t.XTestFakeMotionEvent.argtypes = [v, i, i, i, ul]
        t.XTestFakeButtonEvent.argtypes = [v, u, i, ul]
        t.XTestFakeKeyEvent.argtypes = [v, u, i, ul]
        self.d = x.XOpenDisplay(None)
        assert self.d, "XOpenDisplay failed"

    def close(self):
        self.x.XCloseDisplay(self.d)

    def image(self, window, width, height):
        """The window's pixels as the X server holds them: RGB, top row first."""
        p = self.x.XGetImage(self.d, window, 0, 0, width, height, 0xFFFFFFFF, 2)  # ZPixmap
        im = p.contents
        assert (im.bits_per_pixel, im.byte_order, im.red_mask) == (32, 0, 0xFF0000)
        data = ctypes.string_at(im.data, im.bytes_per_line * height)
        im.destroy_image(ctypes.cast(p, ctypes.c_void_p))
        rows = np.frombuffer(data, np.uint8).reshape(height, im.bytes_per_line // 4, 4)
        return rows[:, :width, [2, 1, 0]].copy()

    def _sync(self):
        self.x.XSync(self.d, 0)

    def move(self, x, y):
        self.t.XTestFakeMotionEvent(self.d, -1, x, y, 0)
        self._sync()

    def click(self, button):
        for down in (1, 0):
            self.t.XTestFakeButtonEvent(self.d, button, down, 0)
        self._sync()

    def key(self, keysym):
        code = self.x.XKeysymToKeycode(self.d, self.x.XStringToKeysym(keysym.encode()))
        for down in (1, 0):
            self.t.XTestFakeKeyEvent(self.d, code, down, 0)
        self._sync()

    def request_close(self, window):
        """What a window manager sends when the user clicks the close button."""
        ev = _XClientMessage(type=33, window=window, format=32)  # ClientMessage
        ev.message_type = self.x.XInternAtom(self.d, b"WM_PROTOCOLS", 0)
        ev.l[0] = self.x.XInternAtom(self.d, b"WM_DELETE_WINDOW", 0)
        self.x.XSendEvent(self.d, window, 0, 0, ctypes.byref(ev))
        self._sync()


@pytest.fixture
def xclient(xdisplay):
    import xvfb
    xvfb.ensure_packages(("libxtst6",))
    c = XClient()
    yield c
    c.close()


def _pump(ctx, done, timeout=3.0):
    deadline = time.monotonic() + timeout
    while not done() and time.monotonic() < deadline:
        ctx.wait_events(0.02)
    return done()


# -- drawing: the same frame as headless, shown by swap() -------------------------
@pytest.mark.parametrize("samples", [0, 4])
def test_window_draws_what_headless_draws_and_swap_shows_it(xclient, samples):
    expected = _headless(_scene, 64, 48, samples)
    ctx = fixedfunc.window(64, 48, title="fixedfunc test", samples=samples)
    try:
        assert isinstance(ctx, fixedfunc.Context) and ctx.backend == "glfw"
        assert "Core Profile" in ctx.info["GL_VERSION"]
        _scene(gl, None)
        frame = ctx.read_array()
        assert not testing.image_is_blank(frame)
        np.testing.assert_array_equal(frame, expected)
        assert ctx.stats["draws"] > 0
        ctx.swap()
        # The X server shows the frame (the visual has no alpha)...
        shown = xclient.image(glfw.get_x11_window(ctx.glfw_window), 64, 48)
        np.testing.assert_array_equal(shown, frame[..., :3])
        # ...and the default framebuffer holds it: its back buffer, which
        # GL leaves undefined after a swap and Mesa's swrast keeps.
        np.testing.assert_array_equal(_read_default_back_buffer(ctx), frame)
        _overdraw(gl)  # drawing goes on into the frame after a swap
        after = ctx.read_array()
    finally:
        ctx.release()

    def more(gl, glu):
        _scene(gl, glu)
        _overdraw(gl)
    assert (after != frame).any()
    np.testing.assert_array_equal(after, _headless(more, 64, 48, samples))
    if not samples:
        testing.assert_images_match(testing.render_mesa(more, 64, 48), after, "window-mesa")


def test_read_image_save_and_moderngl_draw_into_the_frame(xdisplay, tmp_path):
    ctx = fixedfunc.window(32, 24, visible=False)
    try:
        assert not ctx.visible
        _scene(gl, None, 32, 24)
        mgl = ctx.mgl
        mgl.scissor = (0, 0, 8, 8)
        ctx.fbo.clear(1.0, 0.0, 1.0, 1.0)  # moderngl writes into the same frame
        mgl.scissor = None
        arr = ctx.read_array()
        # The frame is stored first row at the top, as Mesa stores a window's
        # (README, "The frame"): moderngl's row 0 is the picture's top row.
        np.testing.assert_array_equal(arr[:8, :8], np.full((8, 8, 4), [255, 0, 255, 255]))
        assert (arr[-8:, :8] != [255, 0, 255, 255]).any()
        from PIL import Image
        with Image.open(ctx.save(tmp_path / "w.png", alpha=True)) as img:
            np.testing.assert_array_equal(np.asarray(img), arr)
        assert ctx.read_image().size == (32, 24)
        ctx.show()
        assert ctx.visible
        ctx.visible = False
        assert not ctx.visible
    finally:
        ctx.release()
    with pytest.raises(RuntimeError):
        ctx.swap()


# -- viewport and resize, like a GL window --------------------------------------
def _glx_window_viewports():
    """A plain glfw window (Mesa's compatibility context, no fixedfunc): its
    viewport when first made current, and after the window is resized."""
    backends._switch_to(None)
    glfw.default_window_hints()
    glfw.window_hint(glfw.VISIBLE, True)
    win = glfw.create_window(64, 48, "reference", None, None)
    try:
        glfw.make_context_current(win)
        get = ctypes.CFUNCTYPE(None, ctypes.c_uint, ctypes.c_void_p)(
            glfw.get_proc_address("glGetIntegerv"))
        vp = (ctypes.c_int * 4)()
        get(GL_VIEWPORT, vp)
        first = tuple(vp)
        glfw.set_window_size(win, 80, 60)
        glfw.poll_events()
        glfw.make_context_current(None)
        glfw.make_context_current(win)
        get(GL_VIEWPORT, vp)
        resized = tuple(vp), tuple(glfw.get_framebuffer_size(win))
        glfw.make_context_current(None)
    finally:
        glfw.destroy_window(win)
    return first, resized


def test_viewport_and_resize_follow_a_gl_window(xclient):
    first, (resized_vp, resized_fb) = _glx_window_viewports()
    assert first == (0, 0, 64, 48) and resized_fb == (80, 60)

    def before(gl, glu):  # state set before the resize, kept through it
        gl.glClearColor(0.3, 0.1, 0.2, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.1, -0.1, 0)
        gl.glPointSize(4.0)
        gl.glEnable(gl.GL_DEPTH_TEST)

    def after(gl, glu):  # after it: the program sets the new viewport itself
        gl.glViewport(0, 0, 80, 60)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 1, 0); gl.glVertex3f(-0.8, -0.8, 0.3)
        gl.glColor3f(0, 1, 1); gl.glVertex3f(0.8, -0.6, -0.3)
        gl.glColor3f(1, 0, 1); gl.glVertex3f(0.0, 0.8, 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3f(1, 1, 1)
        for i in range(6):
            gl.glVertex2f(-0.9 + 0.33 * i, 0.9 - 0.3 * i)
        gl.glEnd()

    ctx = fixedfunc.window(64, 48)
    try:
        assert tuple(gl.glGetIntegerv(gl.GL_VIEWPORT)) == first
        before(gl, None)
        ctx.resize(80, 60)
        assert (ctx.width, ctx.height) == (80, 60)
        assert ctx.window_size == (80, 60) and ctx.framebuffer_size == resized_fb
        assert tuple(gl.glGetIntegerv(gl.GL_VIEWPORT)) == resized_vp == first
        assert gl.glGetFloatv(gl.GL_POINT_SIZE) == 4.0
        after(gl, None)
        frame = ctx.read_array()
        assert frame.shape == (60, 80, 4)
        ctx.swap()
        shown = xclient.image(glfw.get_x11_window(ctx.glfw_window), 80, 60)
        np.testing.assert_array_equal(shown, frame[..., :3])
        # The window made larger behind the context's back (a window
        # manager): the frame is shown from the lower-left corner, unscaled.
        glfw.set_window_size(ctx.glfw_window, 96, 72)
        ctx.poll_events()
        assert ctx.framebuffer_size == (96, 72) and (ctx.width, ctx.height) == (80, 60)
        ctx.swap()
        shown = xclient.image(glfw.get_x11_window(ctx.glfw_window), 96, 72)
        np.testing.assert_array_equal(shown[72 - 60:, :80], frame[..., :3])
    finally:
        ctx.release()

    def whole(gl, glu):
        before(gl, glu)
        after(gl, glu)
    assert not testing.image_is_blank(frame)
    np.testing.assert_array_equal(frame, _headless(whole, 80, 60))
    testing.assert_images_match(testing.render_mesa(whole, 80, 60), frame, "window-resize")


# -- events -----------------------------------------------------------------------
def test_should_close_title_and_a_close_request(xclient):
    ctx = fixedfunc.window(40, 30, title="first")
    try:
        win = ctx.glfw_window
        assert not ctx.should_close
        glfw.set_window_should_close(win, True)
        assert ctx.should_close
        ctx.should_close = False
        assert not glfw.window_should_close(win)
        ctx.set_title("second")
        assert ctx.title == "second"
        closed = []
        glfw.set_window_close_callback(win, lambda w: closed.append(True))
        xclient.request_close(glfw.get_x11_window(win))
        assert _pump(ctx, lambda: ctx.should_close)
        assert closed == [True]
    finally:
        ctx.release()


def test_key_and_mouse_input_reach_callbacks_on_the_glfw_window(xclient):
    ctx = fixedfunc.window(64, 48)
    try:
        win = ctx.glfw_window
        events = []
        glfw.set_key_callback(win, lambda w, key, scancode, action, mods:
                              events.append(("key", key, action)))
        glfw.set_mouse_button_callback(win, lambda w, button, action, mods:
                                       events.append(("button", button, action,
                                                      glfw.get_cursor_pos(w))))
        ctx.poll_events()
        x, y = glfw.get_window_pos(win)
        xclient.move(x + 10, y + 20)
        xclient.click(1)
        xclient.key("a")
        assert _pump(ctx, lambda: len(events) >= 4)
        assert events == [("button", glfw.MOUSE_BUTTON_LEFT, glfw.PRESS, (10.0, 20.0)),
                          ("button", glfw.MOUSE_BUTTON_LEFT, glfw.RELEASE, (10.0, 20.0)),
                          ("key", glfw.KEY_A, glfw.PRESS), ("key", glfw.KEY_A, glfw.RELEASE)]
    finally:
        ctx.release()


# -- several contexts ---------------------------------------------------------------
def test_window_and_headless_contexts_coexist_and_switch(xdisplay):
    expected = {dx: _headless(lambda gl, glu: (_setup(gl, dx=dx), _draw(gl)), 64, 48)
                for dx in (-0.3, 0.3)}
    assert (expected[-0.3] != expected[0.3]).any()
    win = fixedfunc.window(64, 48)                   # a window first,
    egl = fixedfunc.headless(64, 48, backend="egl")  # EGL made while it is current,
    osm = fixedfunc.headless(64, 48, backend="osmesa")
    win2 = fixedfunc.window(64, 48, visible=False)   # a window made while OSMesa is
    contexts = [(win, -0.3), (egl, 0.3), (osm, -0.3), (win2, 0.3)]
    try:
        assert fixedfunc.context.current() is win2
        for ctx, dx in contexts:  # each context's state set up, in turn...
            with ctx:
                _setup(gl, dx=dx)
        for ctx, dx in contexts:  # ...then each drawn under its own state
            with ctx:
                assert fixedfunc.context.current() is ctx
                assert abs(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)[3, 0] - dx) < 1e-6
                _draw(gl)
        with win:
            win.swap()
            with egl:
                assert fixedfunc.context.current() is egl
            assert fixedfunc.context.current() is win
            win.swap()
        # The Mesa reference (its own EGL contexts) runs in between.
        reference = testing.render_mesa(lambda gl, glu: (_setup(gl, dx=-0.3), _draw(gl)), 64, 48)
        for ctx, dx in contexts:
            np.testing.assert_array_equal(ctx.read_array(), expected[dx])
        testing.assert_images_match(reference, win.read_array(), "window-coexist")
        egl.release()
        win2.release()
        with win:
            gl.glClearColor(0, 1, 0, 1)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            win.swap()
        np.testing.assert_array_equal(win.read_array()[0, 0], [0, 255, 0, 255])
        np.testing.assert_array_equal(osm.read_array(), expected[-0.3])
    finally:
        for ctx, _ in contexts:
            ctx.release()


# -- no display, no libglfw: one line each -----------------------------------------------
_PROBE = r"""
import json, os, sys
import fixedfunc
from fixedfunc import backends
out = {}
def attempt(key, fn):
    try:
        fn()
        out[key] = None
    except fixedfunc.BackendUnavailable as exc:
        out[key] = str(exc)
    except ValueError as exc:
        out[key] = "ValueError: " + str(exc)
for key in sys.argv[1:]:
    if key == "window":
        attempt(key, lambda: fixedfunc.window(16, 16).release())
    elif key == "bad-display":
        os.environ["DISPLAY"] = ":4242"
        attempt(key, lambda: fixedfunc.window(16, 16).release())
    elif key == "headless-auto":
        attempt(key, lambda: fixedfunc.headless(16, 16).release())
    elif key == "headless-glfw":
        attempt(key, lambda: fixedfunc.headless(16, 16, backend="glfw"))
print(json.dumps(out))
"""


def _probe(env, *keys):
    r = subprocess.run([sys.executable, "-c", _PROBE, *keys], env=env, capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout.strip().splitlines()[-1])


def _env(**changes):
    env = dict(os.environ)
    for name, value in changes.items():
        if value is None:
            env.pop(name, None)
        else:
            env[name] = value
    return env


def _one_line(message):
    assert message and "\n" not in message and "Traceback" not in message, message
    return message


def test_no_display_is_one_line_pointing_to_headless_and_xvfb(xdisplay):
    env = _env(DISPLAY=None, WAYLAND_DISPLAY=None)
    out = _probe(env, "window", "bad-display")
    for key in ("window", "bad-display"):
        msg = _one_line(out[key])
        assert "needs a display" in msg and "fixedfunc.headless(" in msg and "xvfb-run" in msg
    assert "$DISPLAY and $WAYLAND_DISPLAY are unset" in out["window"]
    assert ":4242" in out["bad-display"]
    # fixedfunc info still works, and says the same line for glfw.
    r = subprocess.run([sys.executable, "-m", "fixedfunc", "info"], env=env,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "backend egl: available" in r.stdout
    assert f"backend glfw: unavailable: {out['window']}\n" in r.stdout
    assert r.stdout.rstrip().endswith("backends available: egl, osmesa")


def test_missing_libglfw_is_one_line_with_the_fix(xdisplay):
    env = _env(PYGLFW_LIBRARY="/nonexistent/libglfw.so.3")
    msg = _one_line(_probe(env, "window")["window"])
    assert msg.startswith("libglfw could not be loaded") and "pip install" in msg


def test_headless_never_opens_a_window(xdisplay):
    # With both headless backends broken and a display present, "auto" fails
    # naming only them.
    env = _env(FIXEDFUNC_EGL_LIBRARY="/nonexistent/libEGL.so.1",
               FIXEDFUNC_OSMESA_LIBRARY="/nonexistent/libOSMesa.so.8")
    out = _probe(env, "headless-auto", "headless-glfw")
    msg = out["headless-auto"]
    assert msg.startswith("no headless OpenGL backend could start")
    assert "egl:" in msg and "osmesa:" in msg and "glfw" not in msg
    assert out["headless-glfw"].startswith("ValueError:") and "fixedfunc.window(" in \
        out["headless-glfw"]
    assert backends.BACKENDS == ("egl", "osmesa", "glfw")


def test_info_lists_glfw_with_its_renderer(xdisplay):
    r = subprocess.run([sys.executable, "-m", "fixedfunc", "info"], env=_env(),
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    i = lines.index("backend glfw: available")
    assert lines[i + 1].startswith("  GL_RENDERER: llvmpipe")
    assert "Core Profile" in lines[i + 2]
    assert lines[-1] == "backends available: egl, osmesa, glfw"


# -- fixedfunc inside a user's own glfw window --------------------------------------
def test_from_moderngl_in_a_users_own_glfw_window(xclient):
    """A user's glfw window and moderngl context (not fixedfunc's): fixedfunc
    draws in it through Context.from_moderngl, blits onto the window's
    framebuffer, the user's moderngl clear goes on top, and the X server
    shows Mesa's frame (the scene drawn by Mesa's fixed-function pipeline)."""
    import moderngl
    W, H = 64, 48
    expected = testing.render_mesa(_scene, W, H)
    assert glfw.init()
    for hint, value in ((glfw.CONTEXT_VERSION_MAJOR, 3), (glfw.CONTEXT_VERSION_MINOR, 3),
                        (glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE),
                        (glfw.OPENGL_FORWARD_COMPAT, True), (glfw.RESIZABLE, False)):
        glfw.window_hint(hint, value)
    window = glfw.create_window(W, H, "a user's window", None, None)
    assert window
    try:
        glfw.make_context_current(window)
        mgl = moderngl.create_context()
        ctx = fixedfunc.Context.from_moderngl(mgl)  # (framebuffer: mgl.screen)
        try:
            mgl.screen.use()
            mgl.clear(0.0, 0.0, 0.0, 1.0)
            with ctx:
                _scene(gl, None)
            ctx.blit()
            mgl.scissor = (W - 8, 0, 8, 8)  # the user's own pass: a square, bottom right
            mgl.clear(1.0, 1.0, 1.0, 1.0)
            mgl.scissor = None
            glfw.swap_buffers(window)
            shown = xclient.image(glfw.get_x11_window(window), W, H)
            np.testing.assert_array_equal(ctx.read_array(), expected)
        finally:
            ctx.release()
    finally:
        glfw.destroy_window(window)
    assert not testing.image_is_blank(expected)
    square = np.zeros((H, W), bool)
    square[H - 8:, W - 8:] = True
    np.testing.assert_array_equal(shown[~square], expected[..., :3][~square])
    assert (shown[square] == 255).all()
