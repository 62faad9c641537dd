"""freeglut's messages and options as fixedfunc.glut connects them to the objects.

The reference is freeglut 3.4 itself: the same script runs twice in a
subprocess, once on PyOpenGL's GLUT (GLX under Xvfb; glutInitErrorFunc and
glutInitWarningFunc, which PyOpenGL does not wrap, through ctypes, the
handler formatting freeglut's va_list with libc's vsnprintf) and once on
fixedfunc.glut (headless), and what each prints and its exit status must be
the same: freeglut's message and exit status for an object drawn before
glutInit, the warnings with the program name glutInit got, the handlers'
formats and messages, and GLUT_GEOMETRY_VISUALIZE_NORMALS kept per window.
"""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
PROGRAM = "hooks_program"

_PRELUDE = """
import ctypes, os, sys
side = sys.argv[1]
if side == "freeglut":
    os.environ["PYOPENGL_PLATFORM"] = "glx"
    import fixedfunc.testing
    from OpenGL import GLUT
    _lib, _libc = ctypes.CDLL(GLUT.platform.PLATFORM.GLUT._name), ctypes.CDLL(None)
    _HANDLER = ctypes.CFUNCTYPE(None, ctypes.c_char_p, ctypes.c_void_p)
    _kept = []

    def _install(setter, handler):
        def call(fmt, ap):
            buf = ctypes.create_string_buffer(4096)
            _libc.vsnprintf(buf, len(buf), fmt, ctypes.c_void_p(ap))
            handler(fmt, buf.value)
        _kept.append(_HANDLER(call))
        getattr(_lib, setter)(_kept[-1])
else:
    from fixedfunc import glut as GLUT
    GLUT.configure(mode="headless")

    def _install(setter, handler):
        getattr(GLUT, setter)(lambda fmt, ap: handler(fmt, fmt % ap))


def log(*args):
    print(*args, flush=True)
"""

_BEFORE_INIT = _PRELUDE + """
GLUT.glutSolidCube(1.0)
log("returned")
"""

_WARNINGS = _PRELUDE + """
GLUT.glutInit([%r])
GLUT.glutCreateWindow(b"one")
GLUT.glutSetWindow(77)
GLUT.glutGet(9999)
GLUT.glutSetOption(9999, 1)
sys.stderr.flush()
log("default warnings done")
_install("glutInitWarningFunc", lambda fmt, message: log("warning", fmt, message))
GLUT.glutSetWindow(78)
GLUT.glutSetOption(9998, 1)
GLUT.glutSolidTorus(0.3, 1.0, 260, 253)
_install("glutInitErrorFunc", lambda fmt, message: log("error", fmt, message))
GLUT.glutSetKeyRepeat(7)
log("returned")
""" % PROGRAM.encode()

_NORMALS = _PRELUDE + """
V = 517   # GLUT_GEOMETRY_VISUALIZE_NORMALS
GLUT.glutInit([b"normals"])
one = GLUT.glutCreateWindow(b"one")
log("one", GLUT.glutGet(V))
GLUT.glutSetOption(V, 1)
log("one set", GLUT.glutGet(V))
two = GLUT.glutCreateWindow(b"two")
log("two", GLUT.glutGet(V))
sub = GLUT.glutCreateSubWindow(one, 0, 0, 10, 10)
log("sub of one", GLUT.glutGet(V))
GLUT.glutSetWindow(one)
log("one again", GLUT.glutGet(V))
GLUT.glutSetOption(V, 5)
log("one set 5", GLUT.glutGet(V))
GLUT.glutSetWindow(two)
GLUT.glutSetOption(V, 1)
GLUT.glutSetOption(V, 0)
log("two cleared", GLUT.glutGet(V))
GLUT.glutSetWindow(one)
log("one still", GLUT.glutGet(V))
GLUT.glutDestroyWindow(one)
log("none current", GLUT.glutGet(V))
GLUT.glutSetOption(V, 1)
GLUT.glutSetWindow(two)
log("two after", GLUT.glutGet(V))
"""


def _run(xdisplay, script, side):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]))
    env.pop("EGL_PLATFORM", None)
    if side == "freeglut":
        env.update(PYOPENGL_PLATFORM="glx", DISPLAY=xdisplay)
    else:
        env.pop("PYOPENGL_PLATFORM", None)
        env["DISPLAY"] = ""
    run = subprocess.run([sys.executable, "-c", script, side], env=env, capture_output=True,
                         text=True, timeout=120, cwd=str(ROOT))
    return run.returncode, run.stdout, run.stderr


def _both(xdisplay, script):
    return _run(xdisplay, script, "freeglut"), _run(xdisplay, script, "fixedfunc")


def test_an_object_before_glutinit_exits_as_freeglut(xdisplay):
    (rc, out, err), ours = _both(xdisplay, _BEFORE_INIT)
    message = "freeglut  ERROR:  Function <glutSolidCube> called without first calling 'glutInit'."
    assert (rc, out, err.splitlines()[-1:]) == (1, "", [message])
    assert (ours[0], ours[1], ours[2].splitlines()) == (1, "", [message])


def test_warnings_and_handlers_as_freeglut(xdisplay):
    reference, ours = _both(xdisplay, _WARNINGS)
    rc, out, err = reference
    assert rc == 0, err[-2000:]
    lines = out.splitlines()
    # the test's own expectations of freeglut, so that it cannot pass vacuously
    assert f"freeglut ({PROGRAM}): glutSetWindow(): window ID 77 not found!" in err.splitlines()
    assert "warning b'glutSetWindow(): window ID %d not found!' " \
           "b'glutSetWindow(): window ID 78 not found!'" in lines
    assert any("fghGenerateTorus: too many slices" in line for line in lines)
    assert lines[-2:] == ["error b'Invalid glutSetKeyRepeat mode: %d' "
                          "b'Invalid glutSetKeyRepeat mode: 7'", "returned"]
    assert ours == (rc, out, err)


def test_visualize_normals_is_kept_per_window(xdisplay):
    reference, ours = _both(xdisplay, _NORMALS)
    assert reference[0] == 0, reference[2][-2000:]
    assert "one set 1" in reference[1] and "two 0" in reference[1]
    assert ours[:2] == reference[:2]


def test_objects_draw_normals_in_the_windows_that_asked():
    """The objects read the current window's option: a solid cube in a
    window with GLUT_GEOMETRY_VISUALIZE_NORMALS has the normals' lines drawn
    (fixedfunc.glut_shapes' lines, tested against freeglut's vertex for
    vertex in test_glut_shapes.py), in one without it only the cube."""
    from fixedfunc import glut, glut_shapes
    from fixedfunc import gl

    glut._reset()
    glut.configure(mode="headless")
    try:
        glut.glutInit(["normals"])
        frames = {}
        windows = [glut.glutCreateWindow(b"on"), glut.glutCreateWindow(b"off")]
        glut.glutSetWindow(windows[0])
        glut.glutSetOption(glut.GLUT_GEOMETRY_VISUALIZE_NORMALS, 1)
        for wid in windows:
            glut.glutSetWindow(wid)
            assert glut_shapes._visualize_normals() == (wid == windows[0])
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            gl.glColor3f(1.0, 0.0, 0.0)
            glut.glutSolidCube(1.0)
            frames[wid] = glut._st.windows[wid].ctx.read_array()
        on, off = frames[windows[0]], frames[windows[1]]
        red = (off[..., 0] > 0) & (off[..., 1] == 0)
        cyan = (on[..., 0] == 0) & (on[..., 1] > 0)       # the normals: 1 - red
        assert red.sum() > 100 and not ((off[..., 1] > 0).any())
        assert cyan.sum() > 10 and not np.array_equal(on, off)
    finally:
        glut._reset()


if __name__ == "__main__":
    pytest.main([__file__])
