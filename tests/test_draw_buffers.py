"""glDrawBuffers (and its ARB/ATI names) against Mesa 22.3 on the
single-buffered pbuffer: the buffers it accepts and the errors of Mesa's
draw_buffers (buffers.c), GL_DRAW_BUFFERi, glPushAttrib(GL_COLOR_BUFFER_BIT),
display lists, ERROR_CHECKING off, inside glBegin/glEnd, PyOpenGL's argument
forms, and what is drawn (GL_NONE in every entry draws no color).
"""
import numpy as np
import pytest

import fixedfunc
from fixedfunc import testing

# (steps): each step is (function, args); the names are resolved on each side.
CASES = {
    "none": [("glDrawBuffers", (1, ["GL_NONE"]))],
    "back": [("glDrawBuffers", (1, ["GL_BACK"]))],
    "front_left": [("glDrawBuffers", (1, ["GL_FRONT_LEFT"]))],
    "back_left": [("glDrawBuffers", (1, ["GL_BACK_LEFT"]))],
    "front": [("glDrawBuffers", (1, ["GL_FRONT"]))],
    "left": [("glDrawBuffers", (1, ["GL_LEFT"]))],
    "right": [("glDrawBuffers", (1, ["GL_RIGHT"]))],
    "front_and_back": [("glDrawBuffers", (1, ["GL_FRONT_AND_BACK"]))],
    "front_right": [("glDrawBuffers", (1, ["GL_FRONT_RIGHT"]))],
    "back_right": [("glDrawBuffers", (1, ["GL_BACK_RIGHT"]))],
    "aux0": [("glDrawBuffers", (1, ["GL_AUX0"]))],
    "attachment0": [("glDrawBuffers", (1, [0x8CE0]))],
    "not_an_enum": [("glDrawBuffers", (1, [0x1234]))],
    "depth": [("glDrawBuffers", (1, ["GL_DEPTH"]))],
    "n0": [("glDrawBuffers", (0, []))],
    "n_negative": [("glDrawBuffers", (-1, ["GL_NONE"]))],
    "n9": [("glDrawBuffers", (9, ["GL_NONE"] * 9))],
    "n8": [("glDrawBuffers", (1, ["GL_FRONT_LEFT"])), ("glDrawBuffers", (8, ["GL_NONE"] * 8))],
    "second": [("glDrawBuffers", (3, ["GL_NONE", "GL_FRONT_LEFT", "GL_NONE"]))],
    "first_of_two": [("glDrawBuffers", (2, ["GL_BACK_LEFT", "GL_NONE"]))],
    "twice": [("glDrawBuffers", (2, ["GL_FRONT_LEFT", "GL_BACK_LEFT"]))],
    "back_in_two": [("glDrawBuffers", (2, ["GL_BACK", "GL_NONE"]))],
    "enum_before_op": [("glDrawBuffers", (2, [0x1234, "GL_FRONT_RIGHT"]))],
    "op_before_enum": [("glDrawBuffers", (2, ["GL_FRONT_RIGHT", "GL_FRONT"]))],
    "error_keeps": [("glDrawBuffers", (2, ["GL_NONE", "GL_FRONT_LEFT"])),
                    ("glDrawBuffers", (2, ["GL_FRONT_LEFT", "GL_FRONT_RIGHT"]))],
    "draw_buffer_resets": [("glDrawBuffers", (2, ["GL_NONE", "GL_FRONT_LEFT"])),
                           ("glDrawBuffer", ("GL_FRONT",))],
    # PyOpenGL's forms: the list alone, numpy, the ARB and ATI names
    "one_argument": [("glDrawBuffers", (["GL_NONE", "GL_BACK_LEFT"],))],
    "numpy": [("glDrawBuffers", (np.array([0, 0x0400], np.uint32),))],
    "arb": [("glDrawBuffersARB", (2, ["GL_NONE", "GL_FRONT_LEFT"]))],
    "ati": [("glDrawBuffersATI", (["GL_FRONT_LEFT"],))],
    "push_pop": [("glDrawBuffers", (2, ["GL_NONE", "GL_FRONT_LEFT"])),
                 ("glPushAttrib", ("GL_COLOR_BUFFER_BIT",)),
                 ("glDrawBuffers", (1, ["GL_BACK"])), ("glPopAttrib", ())],
    "push_other_bit": [("glPushAttrib", ("GL_ENABLE_BIT",)),
                       ("glDrawBuffers", (2, ["GL_NONE", "GL_FRONT_LEFT"])),
                       ("glPopAttrib", ())],
    "compiled": [("glNewList", (1, "GL_COMPILE")),
                 ("glDrawBuffers", (2, ["GL_NONE", "GL_FRONT_LEFT"])), ("glEndList", ()),
                 ("query", ()), ("glCallList", (1,))],
    "compile_and_execute": [("glNewList", (1, "GL_COMPILE_AND_EXECUTE")),
                            ("glDrawBuffers", (2, ["GL_NONE", "GL_FRONT_LEFT"])),
                            ("glEndList", ()), ("glDrawBuffer", ("GL_NONE",)),
                            ("query", ()), ("glCallList", (1,))],
    "compiled_error": [("glNewList", (1, "GL_COMPILE")),
                       ("glDrawBuffers", (1, ["GL_FRONT"])), ("glEndList", ()),
                       ("glCallList", (1,))],
    "in_begin_end": [("glBegin", ("GL_POINTS",)), ("glDrawBuffers", (1, ["GL_NONE"])),
                     ("glEnd", ())],
}
EXT = {"glDrawBuffersARB": "ARB", "glDrawBuffersATI": "ATI"}


def _arg(gl, a):
    if isinstance(a, str):
        return getattr(gl, a)
    if isinstance(a, list):
        return [_arg(gl, v) for v in a]
    return a


def _function(gl, name):
    if name in EXT:
        if gl.__name__.startswith("OpenGL"):
            import importlib
            return getattr(importlib.import_module(f"OpenGL.GL.{EXT[name]}.draw_buffers"), name)
        return gl._EXTENSION_NAMES[(EXT[name], "draw_buffers")][name]
    return getattr(gl, name)


def _query(gl):
    return tuple(int(gl.glGetIntegerv(gl.GL_DRAW_BUFFER0 + i)) for i in range(8)) + (
        int(gl.glGetIntegerv(gl.GL_DRAW_BUFFER)),)


def _run(gl, steps, checking=True):
    """Each step's error (raised, or glGetError with checking off) and the
    GL_DRAW_BUFFERi after it."""
    out, inside = [], False
    for func, args in steps:
        if func == "query":
            out.append(("query", _query(gl)))
            continue
        err = 0
        try:
            _function(gl, func)(*[_arg(gl, a) for a in args])
        except gl.GLError as e:
            err = e.err
        if not checking:
            err = gl.glGetError()
        inside = func == "glBegin" or inside and func != "glEnd"
        out.append((func, int(err), () if inside else _query(gl)))
    return out


_MESA = {}


def _mesa(name):
    if not _MESA:
        _MESA.update(testing.run_mesa(lambda gl, glu: {
            n: _run(gl, steps) for n, steps in CASES.items()}))
    return _MESA[name]


def _fixedfunc(backend, checking):
    def run(gl, glu):
        fixedfunc.ERROR_CHECKING = checking
        try:
            return {n: _run(gl, steps, checking) for n, steps in CASES.items()}
        finally:
            fixedfunc.ERROR_CHECKING = True
    return testing.run_fixedfunc(run, backend)


@pytest.mark.parametrize("checking", [True, False], ids=["checked", "unchecked"])
def test_draw_buffers_as_mesa(backend, checking):
    actual = _fixedfunc(backend, checking)
    bad = [f"{n}: Mesa {_mesa(n)}\n   fixedfunc {actual[n]}" for n in CASES
           if _mesa(n) != actual[n]]
    assert not bad, "\n".join(bad)


def test_short_buffer_list_is_refused(backend):
    def run(gl, glu):
        with pytest.raises(ValueError, match="bufs holds 1"):
            gl.glDrawBuffers(2, [gl.GL_NONE])
        return _query(gl)
    assert testing.run_fixedfunc(run, backend)[0] == 0x0405  # (unchanged: GL_BACK)


def _scene(buffers):
    def scene(gl, glu):
        gl.glClearColor(0.2, 0.3, 0.4, 1.0)
        gl.glDrawBuffers(len(buffers), [getattr(gl, b) for b in buffers])
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glDrawBuffer(gl.GL_FRONT_LEFT)
        gl.glColor3f(1.0, 0.5, 0.0)
        gl.glRectf(-0.9, -0.9, 0.0, 0.0)  # (so no frame is blank)
        gl.glDrawBuffers(len(buffers), [getattr(gl, b) for b in buffers])
        gl.glColor3f(0.0, 1.0, 0.25)
        gl.glRectf(-0.5, -0.5, 0.8, 0.7)
        gl.glRasterPos2f(-0.8, 0.5)
        gl.glBitmap(8, 8, 0, 0, 0, 0, bytes([0xA5] * 32))
        gl.glWindowPos2i(2, 20)
        gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(64)))
        gl.glCopyPixels(0, 0, 8, 8, gl.GL_COLOR)
    return scene


@pytest.mark.parametrize("buffers", [
    ("GL_NONE",), ("GL_NONE", "GL_NONE", "GL_NONE"), ("GL_NONE", "GL_BACK_LEFT"),
    ("GL_NONE", "GL_NONE", "GL_NONE", "GL_NONE", "GL_NONE", "GL_NONE", "GL_NONE",
     "GL_FRONT_LEFT")], ids=["none", "three_none", "second", "eighth"])
def test_draw_buffers_render(check, buffers):
    """Drawing, clearing, glBitmap, glDrawPixels and glCopyPixels (its blit
    path only for one draw buffer) into the listed buffers."""
    check(_scene(buffers), 32, 32)
