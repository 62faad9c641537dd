"""GLUT's fonts against the real freeglut 3.4: pixels and metrics.

The reference is freeglut itself, through PyOpenGL's GLUT on Mesa's GLX
under Xvfb: one subprocess (this file run as a script) opens one window,
draws every case with freeglut, reads the pixels back and writes them, and
every metric, to an .npz.  fixedfunc draws the same cases headless with
fixedfunc.glut_fonts; the frames must be identical, the metrics equal.
"""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

W, H = 400, 128
BITMAP_FONTS = ("GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_8_BY_13", "GLUT_BITMAP_TIMES_ROMAN_10",
                "GLUT_BITMAP_TIMES_ROMAN_24", "GLUT_BITMAP_HELVETICA_10",
                "GLUT_BITMAP_HELVETICA_12", "GLUT_BITMAP_HELVETICA_18")
STROKE_FONTS = ("GLUT_STROKE_ROMAN", "GLUT_STROKE_MONO_ROMAN")
PRINTABLE = bytes(range(32, 127))
# The printable range in lines, so that each frame holds all of it.
LINES = b"\n".join(PRINTABLE[i:i + 24] for i in range(0, len(PRINTABLE), 24))
STRINGS = (b"", b"A", b"Hello, world", b"two\nlines", b"\nlead", b"tab\there", LINES,
           bytes(range(1, 256)), b"trail\n")


def _setup(gl, glu):
    gl.glClearColor(0.1, 0.15, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluOrtho2D(0, W, 0, H)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _bitmap_string(gl, glu, glut, font):
    _setup(gl, glu)
    gl.glColor3f(1.0, 0.9, 0.3)
    gl.glRasterPos2f(3.5, H - 24.25)
    glut.glutBitmapString(font, LINES)


def _bitmap_characters(gl, glu, glut, font):
    """glutBitmapCharacter one by one, with the caller's unpack state odd
    (freeglut sets and restores its own), colors and positions varying."""
    _setup(gl, glu)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
    for i, c in enumerate(PRINTABLE):
        if i % 24 == 0:
            gl.glColor3f(0.3 + 0.2 * (i // 24), 1.0, 0.5)
            gl.glRasterPos2i(-3 + 2 * (i // 24), H - 30 - 28 * (i // 24))
        glut.glutBitmapCharacter(font, c)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 0)


def _stroke_string(gl, glu, glut, font):
    _setup(gl, glu)
    gl.glColor3f(0.4, 1.0, 1.0)
    gl.glTranslatef(2.0, H - 26.0, 0.0)
    gl.glScalef(0.16, 0.16, 1.0)
    glut.glutStrokeString(font, LINES)


def _stroke_characters(gl, glu, glut, font):
    _setup(gl, glu)
    gl.glColor3f(1.0, 0.5, 1.0)
    for i, c in enumerate(PRINTABLE[:48]):
        if i % 24 == 0:
            gl.glLoadIdentity()
            gl.glTranslatef(5.0, H - 45.0 - 50.0 * (i // 24), 0.0)
            gl.glRotatef(4.0, 0.0, 0.0, 1.0)
            gl.glScalef(0.2, 0.25, 1.0)
        glut.glutStrokeCharacter(font, c)


CASES = [(f"bitmap-string-{f}", _bitmap_string, f) for f in BITMAP_FONTS] + \
    [(f"bitmap-chars-{f}", _bitmap_characters, f) for f in BITMAP_FONTS] + \
    [(f"stroke-string-{f}", _stroke_string, f) for f in STROKE_FONTS] + \
    [(f"stroke-chars-{f}", _stroke_characters, f) for f in STROKE_FONTS]


def _ubytes(string):
    """A string as PyOpenGL's glutBitmapLength and glutStrokeLength take it:
    a POINTER(c_ubyte) to NUL-terminated bytes (they refuse bytes)."""
    import ctypes
    buffer = (ctypes.c_ubyte * (len(string) + 1)).from_buffer_copy(string + b"\0")
    return ctypes.cast(buffer, ctypes.POINTER(ctypes.c_ubyte))


def metrics(glut):
    """Every metric function over every font and the test strings."""
    out = {}
    strings = [_ubytes(s) for s in STRINGS]
    for f in BITMAP_FONTS:
        font = getattr(glut, f)
        out[f"height-{f}"] = [glut.glutBitmapHeight(font)]
        out[f"width-{f}"] = [glut.glutBitmapWidth(font, c) for c in range(0, 257)]
        out[f"length-{f}"] = [glut.glutBitmapLength(font, s) for s in strings]
    for f in STROKE_FONTS:
        font = getattr(glut, f)
        out[f"height-{f}"] = [glut.glutStrokeHeight(font)]
        out[f"width-{f}"] = [glut.glutStrokeWidth(font, c) for c in range(0, 129)]
        out[f"widthf-{f}"] = [glut.glutStrokeWidthf(font, c) for c in range(0, 129)]
        out[f"length-{f}"] = [glut.glutStrokeLength(font, s) for s in strings]
        out[f"lengthf-{f}"] = [glut.glutStrokeLengthf(font, s) for s in strings]
    return out


# -- the reference: freeglut on Mesa's GLX (run as a script) ---------------------------
class _Freeglut:
    """OpenGL.GLUT, plus the freeglut functions PyOpenGL lacks (glutStrokeWidthf,
    glutStrokeLengthf) straight from the library."""

    def __init__(self, glut):
        import ctypes
        self._glut = glut
        dll = glut.platform.PLATFORM.GLUT
        for name, argtype in (("glutStrokeWidthf", ctypes.c_int),
                              ("glutStrokeLengthf", ctypes.POINTER(ctypes.c_ubyte))):
            func = getattr(dll, name)
            func.restype, func.argtypes = ctypes.c_float, [ctypes.c_void_p, argtype]
            setattr(self, name, func)

    def __getattr__(self, name):
        return getattr(self._glut, name)


def _reference(path):
    from OpenGL import GL, GLU, GLUT
    GLUT.glutInit([b"glut_font_reference"])
    GLUT.glutInitDisplayMode(GLUT.GLUT_RGBA | GLUT.GLUT_SINGLE)
    GLUT.glutInitWindowPosition(0, 0)
    GLUT.glutInitWindowSize(W, H)
    GLUT.glutCreateWindow(b"fonts")
    frames = {}
    for name, draw, font in CASES:
        draw(GL, GLU, GLUT, getattr(GLUT, font))
        GL.glFinish()
        data = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        frames[name] = np.frombuffer(data, np.uint8).reshape(H, W, 4)[::-1]
        error = GL.glGetError()
        assert error == 0, (name, error)
    values = {f"metric:{k}": np.asarray(v, np.float64) for k, v in metrics(_Freeglut(GLUT)).items()}
    np.savez_compressed(path, **frames, **values)


@pytest.fixture(scope="module")
def reference(xdisplay, tmp_path_factory):
    path = tmp_path_factory.mktemp("glut") / "fonts.npz"
    env = dict(os.environ, PYOPENGL_PLATFORM="glx", DISPLAY=xdisplay)
    env.pop("EGL_PLATFORM", None)
    r = subprocess.run([sys.executable, __file__, str(path)], env=env, capture_output=True,
                       text=True, timeout=120)
    if r.returncode != 0:
        pytest.fail(f"the freeglut reference failed:\n{r.stderr[-2000:]}")
    return dict(np.load(path))


@pytest.fixture(scope="module")
def ours():
    """Every case through fixedfunc, in one headless context."""
    from fixedfunc import gl, glu, glut_fonts
    from fixedfunc.context import Context
    ctx = Context(W, H, backend="egl")
    frames = {}
    try:
        with ctx:
            for name, draw, font in CASES:
                draw(gl, glu, glut_fonts, getattr(glut_fonts, font))
                frames[name] = ctx.read_array()
                assert gl.glGetError() == 0, name
    finally:
        ctx.release()
    return frames


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_pixels_match_freeglut(reference, ours, name):
    from fixedfunc import testing
    expected, actual = reference[name], ours[name]
    assert not testing.image_is_blank(expected), f"{name}: freeglut drew nothing"
    testing.assert_images_match(expected, actual, f"glut-{name}", max_off_fraction=0.0,
                                off_threshold=0)


def test_metrics_match_freeglut(reference):
    from fixedfunc import glut_fonts
    for key, values in metrics(glut_fonts).items():
        expected = reference[f"metric:{key}"]
        assert np.array_equal(np.asarray(values, np.float64), expected), key


if __name__ == "__main__":
    _reference(Path(sys.argv[1]))
