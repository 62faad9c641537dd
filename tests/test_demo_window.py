"""``fixedfunc demo`` in a real window under Xvfb, driven by real input.

The demo runs as ``fixedfunc demo --window`` would for a user; XTest, the X
server's own synthetic keyboard and mouse, presses its keys, drags and
turns the wheel, and XGetImage reads what the window shows after each: the
first frame is the headless one pixel for pixel, each key changes the
picture where it should, pressing it again (or its opposite) restores the
picture exactly, and Esc ends the program with status 0.
"""
import subprocess
import sys
import time

import numpy as np

import fixedfunc.gl
from test_demos import _env, _ff, _png
from test_glut import _X

W, H = 320, 240
SCENE = slice(36, H - 30)  # below the two status lines, above the two help lines
HELP = slice(H - 30, H)


class _Demo:
    def __init__(self, display):
        self.x = _X(display)
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "fixedfunc", "demo", "--window", "--size", f"{W}x{H}"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env(DISPLAY=display))

    def shot(self):
        return self.x.screenshot(0, 0, W, H)  # the demo's window is at (0, 0)

    def until(self, predicate, what, timeout=8.0):
        deadline = time.monotonic() + timeout
        while True:
            shot = self.shot()
            if predicate(shot):
                return shot
            if self.proc.poll() is not None:
                raise AssertionError(f"the demo exited ({self.proc.returncode}) waiting for "
                                     f"{what}: {self.proc.stderr.read()[-2000:]}")
            if time.monotonic() > deadline:
                raise AssertionError(f"timed out waiting for {what}")
            time.sleep(0.03)

    def key(self, keysym, shift=False):
        if shift:
            self.x.key("Shift_L", True)
        self.x.key(keysym)
        if shift:
            self.x.key("Shift_L", False)


def _differs(before, rows):
    return lambda shot: not np.array_equal(shot[rows], before[rows])


def _equals(expected):
    return lambda shot: np.array_equal(shot, expected)


def test_lighting_demo_keys_mouse_and_wheel_in_a_window(xdisplay, tmp_path):
    r = _ff("demo", "--headless", "--size", f"{W}x{H}", "--alpha", "--out", tmp_path / "headless.png")
    assert r.returncode == 0, r.stderr
    headless = _png(tmp_path / "headless.png")
    demo = _Demo(xdisplay)
    try:
        start = demo.until(_equals(headless), "the window to show the headless frame", 20)
        # The window takes keys once the pointer is over it: 'f' (flat) is
        # idempotent, so press it until the picture changes.
        deadline = time.monotonic() + 20
        while True:
            demo.x.move(W // 2, H // 2)
            demo.key("f")
            try:
                demo.until(_differs(start, SCENE), "flat shading", 1.0)
                break
            except AssertionError:
                if time.monotonic() > deadline:
                    raise
        demo.key("g")
        demo.until(_equals(start), "Gouraud again")

        def toggle(on, off=None, rows=SCENE, off_shift=False):
            demo.key(on)
            changed = demo.until(_differs(start, rows), f"{on!r} to change the picture")
            demo.key(off or on, shift=off_shift)
            demo.until(_equals(start), f"{off or on!r} to restore it")
            return changed

        phong = toggle("p", "g")            # per-pixel Phong is not Gouraud
        for key in "1vtoc":                 # light 1, local viewer, two-sided, spot, colormat
            toggle(key)
        toggle("m", "m", off_shift=True)    # next Red Book material, then back (M)
        # 'h' hides the help lines and nothing else.
        hidden = toggle("h", rows=HELP)
        assert np.array_equal(hidden[:H - 30], start[:H - 30])
        # GLSL: the lecture's shader where fixedfunc has GLSL, else the
        # scene stays Gouraud's (the status line says why).
        demo.key("s")
        if hasattr(fixedfunc.gl, "glCreateShader"):
            glsl = demo.until(_differs(start, SCENE), "the GLSL shader")
            assert not np.array_equal(glsl[SCENE], phong[SCENE])
        else:
            glsl = demo.until(_differs(start, slice(0, 36)), "the GLSL status line")
            assert np.array_equal(glsl[SCENE], start[SCENE])
        demo.key("g")
        demo.until(_equals(start), "Gouraud again")
        # An arcball drag rotates the scene; 'r' resets it.
        demo.x.move(W // 2, H // 2)
        demo.x.button(1, True)
        for step in range(1, 5):
            demo.x.move(W // 2 + 15 * step, H // 2 - 5 * step)
        demo.x.button(1, False)
        demo.until(_differs(start, SCENE), "the drag to rotate the scene")
        demo.key("r")
        demo.until(_equals(start), "'r' to reset the view")
        # The wheel (X buttons 4/5, freeglut's GLUT buttons 3/4) zooms.
        demo.x.button(5, True)
        demo.x.button(5, False)
        demo.until(_differs(start, SCENE), "the wheel to zoom out")
        demo.key("r")
        demo.until(_equals(start), "'r' to reset the zoom")
        demo.key("Escape")
        code = demo.proc.wait(20)
    finally:
        if demo.proc.poll() is None:
            demo.proc.kill()
            demo.proc.wait()
    assert code == 0, demo.proc.stderr.read()


def test_a_demo_without_a_display_says_so_in_one_line():
    r = subprocess.run([sys.executable, "-m", "fixedfunc", "demo", "--window", "light"],
                       capture_output=True, text=True, timeout=60, env=_env(DISPLAY=""))
    assert r.returncode == 1
    assert len(r.stderr.splitlines()) == 1 and "display" in r.stderr
    assert "Traceback" not in r.stderr
