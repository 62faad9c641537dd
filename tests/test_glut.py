"""fixedfunc.glut against PyOpenGL's OpenGL.GLUT on freeglut 3.

* The surface: every GLUT_ constant with PyOpenGL's value, every glut
  function PyOpenGL has (but the ones README lists as not there yet).
* GLUT's answers and the loop's callbacks: tests/programs/probe.py logs
  glutInit's return, glutGet/glutDeviceGet answers, window and menu ids and
  every callback with GLUT_ELAPSED_TIME; it runs headless and on real
  PyOpenGL + freeglut under Xvfb (tests/glut_reference.py) and the logs must
  be the same.
* Headless details in-process: subwindows, glutReshapeWindow, the ways a
  loop ends.
* In a real glfw window under Xvfb: XTest input reaches the callbacks with
  GLUT's codes, a menu entry is chosen from the popup, and a screenshot of
  the window (XGetImage) is the headless frame.
"""
import ctypes
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import fixedfunc
from fixedfunc import glut, testing

HERE = Path(__file__).parent
PROGRAMS = HERE / "programs"

# PyOpenGL functions fixedfunc.glut does not have yet (README: "Running
# legacy programs").
NOT_YET = {
    "glutCheckLoop", "glutCopyColormap", "glutEnterGameMode", "glutLeaveGameMode",
    "glutGameModeGet", "glutGameModeString", "glutEstablishOverlay", "glutRemoveOverlay",
    "glutShowOverlay", "glutHideOverlay", "glutUseLayer", "glutLayerGet",
    "glutPostOverlayRedisplay", "glutPostWindowOverlayRedisplay", "glutGetColor",
    "glutSetColor", "glutGetModeValues", "glutGetProcAddress", "glutSetupVideoResizing",
    "glutStopVideoResizing", "glutVideoPan", "glutVideoResize", "glutVideoResizeGet",
}


def _env(**extra):
    env = dict(os.environ)
    env.pop("PYOPENGL_PLATFORM", None)
    env.update(extra)
    return env


@pytest.fixture(scope="module")
def pyopengl_glut():
    """OpenGL.GLUT's names: constants with values, and the functions."""
    code = ("import json, OpenGL.GLUT as G\n"
            "c = {n: int(getattr(G, n)) for n in dir(G) if n.startswith('GLUT_') and "
            "isinstance(getattr(G, n), int) and n != 'GLUT_GUARD_CALLBACKS'}\n"
            "f = [n for n in dir(G) if n.startswith('glut') and callable(getattr(G, n))]\n"
            "fonts = [n for n in dir(G) if n.startswith(('GLUT_BITMAP', 'GLUT_STROKE'))]\n"
            "print(json.dumps([c, f, fonts]))\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=_env(PYOPENGL_PLATFORM="glx"), timeout=60)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


@pytest.fixture(autouse=True)
def _fresh_glut():
    glut._reset()
    glut.configure(mode="headless", frames=None, size=None, on_frame=None, backend="auto")
    yield
    glut._reset()
    glut.configure(mode="auto", frames=None, size=None, on_frame=None)


def test_every_constant_has_pyopengls_value(pyopengl_glut):
    constants, _, fonts = pyopengl_glut
    assert len(constants) > 200
    wrong = {n: (getattr(glut, n, None), v) for n, v in constants.items()
             if getattr(glut, n, None) != v}
    assert not wrong
    assert repr(glut.GLUT_DOUBLE) == "GLUT_DOUBLE"
    for name in fonts:
        assert getattr(glut, name, None) is not None, name


def test_every_pyopengl_function_is_there_but_the_listed_ones(pyopengl_glut):
    _, functions, _ = pyopengl_glut
    missing = {n for n in functions if not callable(getattr(glut, n, None))}
    assert missing == NOT_YET
    exported = set(glut.__all__)
    assert set(functions) - NOT_YET <= exported
    assert {"glutMainLoopEvent", "glutLeaveMainLoop", "glutMouseWheelFunc",
            "glutCloseFunc", "glutSetOption"} <= exported


def test_probe_logs_the_same_as_pyopengl_on_freeglut(xdisplay, tmp_path):
    script = PROGRAMS / "probe.py"
    ref = subprocess.run([sys.executable, str(HERE / "glut_reference.py"), "--frames", "4",
                          "--out", str(tmp_path / "r{frame}.png"), str(script)],
                         capture_output=True, text=True, timeout=120,
                         env=_env(PYOPENGL_PLATFORM="glx", DISPLAY=xdisplay))
    ours = subprocess.run([sys.executable, "-m", "fixedfunc", "run", "--headless",
                           "--frames", "4", str(script)], capture_output=True, text=True,
                          timeout=120, env=_env(DISPLAY=""))
    assert ref.returncode == 0, ref.stderr
    assert ours.returncode == 0, ours.stderr
    expected = ref.stdout.splitlines()
    assert expected[-1] == "frames=4 displays=4"
    assert ours.stdout.splitlines() == expected[:-1]
    # freeglut's warnings, word for word (the reference adds its spaceball one).
    for line in ours.stderr.splitlines():
        assert line in ref.stderr.splitlines()
    assert "glutGet(): missing enum handle 9999" in ours.stderr


def test_glutinit_argument_forms():
    assert glut.glutInit() == [b"foo"]
    glut._reset()
    assert glut.glutInit("prog", "-gldebug", "x") == [b"prog", b"x"]
    glut._reset()
    assert glut.glutInit(2, "a", "b") == [b"a", b"b"]
    glut._reset()
    with pytest.raises(ValueError):
        glut.glutInit(3, "a")


def _window(w=32, h=24, mode=None):
    glut.glutInit()
    glut.glutInitDisplayMode(glut.GLUT_DOUBLE | glut.GLUT_RGB if mode is None else mode)
    glut.glutInitWindowSize(w, h)
    return glut.glutCreateWindow("t")


def _main_loop():
    glut.glutSetOption(glut.GLUT_ACTION_ON_WINDOW_CLOSE, glut.GLUT_ACTION_GLUTMAINLOOP_RETURNS)
    glut.glutMainLoop()


def test_subwindows_are_composited_into_the_frame():
    from fixedfunc import gl
    frames = []
    glut.configure(frames=1, on_frame=lambda i, img: frames.append(img))
    top = _window(32, 24)

    def parent():
        gl.glClearColor(1, 0, 0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        glut.glutSwapBuffers()
    glut.glutDisplayFunc(parent)
    glut.glutCreateSubWindow(top, 4, 6, 10, 8)

    def child():
        gl.glClearColor(0, 0, 1, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        glut.glutSwapBuffers()
    glut.glutDisplayFunc(child)
    _main_loop()
    # The parent swaps first (freeglut displays parents, then children), so
    # the first frame shows no child yet.  Compare the second pass instead.
    frames.clear()
    glut._reset()
    glut.configure(mode="headless", frames=2, on_frame=lambda i, img: frames.append(img))
    top = _window(32, 24)
    glut.glutDisplayFunc(parent)
    glut.glutIdleFunc(lambda: glut.glutPostWindowRedisplay(top))
    glut.glutCreateSubWindow(top, 4, 6, 10, 8)
    glut.glutDisplayFunc(child)
    _main_loop()
    img = frames[-1]
    assert img.shape == (24, 32, 4)
    assert (img[6:14, 4:14] == [0, 0, 255, 255]).all()
    assert (img[0:6] == [255, 0, 0, 255]).all() and (img[14:] == [255, 0, 0, 255]).all()


def test_reshape_window_resizes_the_frame_and_calls_reshape():
    from fixedfunc import gl
    log, frames = [], []
    glut.configure(frames=2, on_frame=lambda i, img: frames.append(img.shape))
    _window(20, 10)

    def display():
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        glut.glutSwapBuffers()
        if len(frames) == 1:
            glut.glutReshapeWindow(40, 30)

    def reshape(w, h):
        log.append((w, h, tuple(gl.glGetIntegerv(gl.GL_VIEWPORT))))
    glut.glutDisplayFunc(display)
    glut.glutReshapeFunc(reshape)
    _main_loop()
    assert frames == [(10, 20, 4), (30, 40, 4)]
    # A reshape callback that sets no viewport leaves the old one, as in GL.
    assert log == [(20, 10, (0, 0, 20, 10)), (40, 30, (0, 0, 20, 10))]


def test_default_reshape_sets_the_viewport():
    from fixedfunc import gl
    seen = []
    glut.configure(frames=1)
    _window(20, 10)
    glut.glutDisplayFunc(lambda: (seen.append(tuple(gl.glGetIntegerv(gl.GL_VIEWPORT))),
                                  glut.glutSwapBuffers()))
    _main_loop()
    assert seen == [(0, 0, 20, 10)]


def test_leave_main_loop_exits_unless_told_to_return():
    _window()
    glut.glutDisplayFunc(lambda: glut.glutLeaveMainLoop())
    with pytest.raises(SystemExit) as exc:
        glut.glutMainLoop()
    assert exc.value.code == 0
    assert glut.glutGet(glut.GLUT_INIT_STATE) == 0  # freeglut deinitialized
    glut._reset()
    _window()
    glut.glutDisplayFunc(lambda: glut.glutLeaveMainLoop())
    _main_loop()  # returns
    assert glut.glutGetWindow() == 0


def test_zero_ms_timers_wait_for_the_next_pass():
    calls = []
    glut.configure(frames=3)
    _window()

    def timer(v):
        calls.append((v, glut.glutGet(glut.GLUT_ELAPSED_TIME)))
        glut.glutTimerFunc(0, timer, v + 1)
        glut.glutPostRedisplay()
    glut.glutDisplayFunc(glut.glutSwapBuffers)
    glut.glutTimerFunc(0, timer, 0)
    _main_loop()
    assert calls == [(0, 0), (1, 16), (2, 33)]


def test_window_close_runs_the_close_callback():
    closed = []
    glut.configure(frames=1)
    _window()
    glut.glutDisplayFunc(glut.glutSwapBuffers)
    glut.glutCloseFunc(lambda: closed.append(glut.glutGetWindow()))
    _main_loop()
    assert closed == [1]


def test_glut_calls_before_glutinit_exit_like_freeglut():
    with pytest.raises(SystemExit) as exc:
        glut.glutCreateWindow("x")
    assert "glutCreateWindow" in str(exc.value.code) and "glutInit" in str(exc.value.code)


# -- in a real window, under Xvfb ------------------------------------------------------------
class _XImage(ctypes.Structure):
    _fields_ = [("width", ctypes.c_int), ("height", ctypes.c_int), ("xoffset", ctypes.c_int),
                ("format", ctypes.c_int), ("data", ctypes.POINTER(ctypes.c_ubyte)),
                ("byte_order", ctypes.c_int), ("bitmap_unit", ctypes.c_int),
                ("bitmap_bit_order", ctypes.c_int), ("bitmap_pad", ctypes.c_int),
                ("depth", ctypes.c_int), ("bytes_per_line", ctypes.c_int),
                ("bits_per_pixel", ctypes.c_int)]


class _X:
    """Real X input (XTest) and screenshots (XGetImage) on the test's Xvfb."""

    def __init__(self, display):
        self.x11 = ctypes.CDLL("libX11.so.6")
        self.xtst = ctypes.CDLL("libXtst.so.6")
        self.x11.XOpenDisplay.restype = ctypes.c_void_p
        self.x11.XDefaultRootWindow.restype = ctypes.c_ulong
        self.x11.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
        self.x11.XGetImage.restype = ctypes.POINTER(_XImage)
        self.x11.XGetImage.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int,
                                       ctypes.c_int, ctypes.c_uint, ctypes.c_uint,
                                       ctypes.c_ulong, ctypes.c_int]
        self.x11.XStringToKeysym.restype = ctypes.c_ulong
        self.x11.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
        for name in ("XTestFakeMotionEvent", "XTestFakeButtonEvent", "XTestFakeKeyEvent"):
            getattr(self.xtst, name).argtypes = [ctypes.c_void_p] + [ctypes.c_int] * 3 + \
                ([ctypes.c_ulong] if name != "XTestFakeMotionEvent" else [ctypes.c_int, ctypes.c_ulong])
        self.xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int,
                                                   ctypes.c_int, ctypes.c_ulong]
        self.xtst.XTestFakeButtonEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint,
                                                   ctypes.c_int, ctypes.c_ulong]
        self.xtst.XTestFakeKeyEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int,
                                                ctypes.c_ulong]
        self.x11.XFlush.argtypes = [ctypes.c_void_p]
        self.dpy = self.x11.XOpenDisplay(display.encode())
        assert self.dpy, f"cannot open {display}"

    def flush(self):
        self.x11.XFlush(self.dpy)
        time.sleep(0.08)

    def move(self, x, y):
        self.xtst.XTestFakeMotionEvent(self.dpy, -1, x, y, 0)
        self.flush()

    def button(self, button, press):
        self.xtst.XTestFakeButtonEvent(self.dpy, button, int(press), 0)
        self.flush()

    def key(self, keysym, press=None):
        code = self.x11.XKeysymToKeycode(self.dpy, self.x11.XStringToKeysym(keysym.encode()))
        for p in ((True, False) if press is None else (press,)):
            self.xtst.XTestFakeKeyEvent(self.dpy, code, int(p), 0)
        self.flush()

    def screenshot(self, x, y, w, h):
        root = self.x11.XDefaultRootWindow(self.dpy)
        img = self.x11.XGetImage(self.dpy, root, x, y, w, h, 0xFFFFFFFF, 2)  # ZPixmap
        im = img.contents
        assert im.bits_per_pixel == 32
        raw = np.ctypeslib.as_array(im.data, shape=(h * im.bytes_per_line,)).copy()
        bgrx = raw.reshape(h, im.bytes_per_line // 4, 4)[:, :w]
        rgba = np.empty((h, w, 4), np.uint8)
        rgba[..., 0], rgba[..., 1], rgba[..., 2] = bgrx[..., 2], bgrx[..., 1], bgrx[..., 0]
        rgba[..., 3] = 255
        return rgba


class _Program:
    """A program under ``fixedfunc run --window``, its output read as it comes."""

    def __init__(self, display, script, *args):
        import threading
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "fixedfunc", "run", "--window", *args, str(script)],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
            env=_env(DISPLAY=display))
        self.lines = []
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.proc.stdout:
            self.lines.append(line.rstrip("\n"))

    def wait_for(self, prefix, timeout=10):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            for line in self.lines:
                if line.startswith(prefix):
                    return line
            if self.proc.poll() is not None and not any(
                    line.startswith(prefix) for line in self.lines):
                time.sleep(0.2)
                break
            time.sleep(0.05)
        raise AssertionError(f"no {prefix!r} line; got {self.lines}; stderr: "
                             f"{self.proc.stderr.read() if self.proc.poll() is not None else ''}")

    def finish(self, timeout=20):
        try:
            self.proc.wait(timeout)
        finally:
            if self.proc.poll() is None:
                self.proc.kill()
        return self.proc.returncode, self.proc.stderr.read()


def test_window_input_reaches_the_callbacks_and_a_menu_entry_is_chosen(xdisplay):
    x = _X(xdisplay)
    prog = _Program(xdisplay, PROGRAMS / "menu.py")
    try:
        deadline = time.monotonic() + 20
        while not prog.lines and time.monotonic() < deadline:
            x.move(80, 80)  # the window is at (0, 0); nudge until it takes keys
            x.key("a")
            time.sleep(0.2)
        assert prog.wait_for("key b'a'") == "key b'a' 80 80 0"
        x.key("Shift_L", True)
        x.key("b")
        x.key("Shift_L", False)
        assert prog.wait_for("key b'B'") == "key b'B' 80 80 1"
        x.key("F1")
        assert prog.wait_for("special 1 ") == "special 1 0"
        x.key("Left")
        assert prog.wait_for("special 100") == "special 100 0"
        x.button(1, True)
        x.button(1, False)
        assert prog.wait_for("mouse 0 0") == "mouse 0 0 80 80"
        assert prog.wait_for("mouse 0 1") == "mouse 0 1 80 80"
        # The right button opens the menu where it is pressed; the entry
        # under the pointer on release is chosen (entries are
        # glutBitmapHeight(HELVETICA_18) + 2 pixels high, below a 2 pixel border).
        eh = glut.glutBitmapHeight(glut.GLUT_BITMAP_HELVETICA_18) + 2
        x.move(20, 20)
        x.button(3, True)
        x.move(40, 20 + 2 + eh + eh // 2)  # "Square"
        x.button(3, False)
        assert prog.wait_for("shape") == "shape 2"
        # The submenu opens to the right of its entry, level with it.
        x.move(20, 20)
        x.button(3, True)
        x.move(40, 20 + 2 + 2 * eh + eh // 2)  # "Color"
        time.sleep(0.2)
        width = _menu_width(["Triangle", "Square", "Color", "Quit"], submenu=True)
        x.move(20 + width + 20, 20 + 2 * eh + 2 + eh + eh // 2)  # "Green"
        x.button(3, False)
        assert prog.wait_for("color") == "color 11"
        assert not any(line.startswith("mouse 2") for line in prog.lines)
        x.move(80, 80)
        shot = x.screenshot(0, 0, 160, 160)
        assert (shot[80, 80] == [0, 255, 0, 255]).all()  # a green square now
        x.key("q")
        assert prog.wait_for("after main loop") == "after main loop"
    finally:
        code, err = prog.finish()
    assert code == 0, err


def _menu_width(labels, submenu=False):
    font = glut.GLUT_BITMAP_HELVETICA_18
    widest = max(glut.glutBitmapLength(font, label.encode()) for label in labels)
    if submenu:
        widest += glut.glutBitmapWidth(font, ord("_"))
    return widest + 4 * 2


def test_a_window_screenshot_is_the_headless_frame(xdisplay, tmp_path):
    headless = subprocess.run(
        [sys.executable, "-m", "fixedfunc", "run", "--headless", "--out",
         str(tmp_path / "headless.png"), str(PROGRAMS / "light.py")],
        capture_output=True, text=True, timeout=120, env=_env(DISPLAY=""))
    assert headless.returncode == 0, headless.stderr
    from PIL import Image
    expected = np.asarray(Image.open(tmp_path / "headless.png").convert("RGBA"))
    x = _X(xdisplay)
    prog = _Program(xdisplay, PROGRAMS / "light.py", "--out", str(tmp_path / "window.png"))
    try:
        shot = None
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline:  # light.py's window is at (100, 100)
            shot = x.screenshot(100, 100, 160, 120)
            if testing.compare_images(expected, shot, "glut-window-screenshot") is None:
                break
            time.sleep(0.2)
        x.move(150, 150)
        x.key("Escape")  # light.py's keyboard callback exits
    finally:
        code, err = prog.finish()
    assert code == 0, err
    testing.assert_images_match(expected, shot, "glut-window-screenshot")
    window_frame = np.asarray(Image.open(tmp_path / "window.png").convert("RGBA"))
    assert np.array_equal(window_frame, expected)
