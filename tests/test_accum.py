"""The accumulation buffer (GL 2.1 section 4.2.4) against Mesa's.

The reference is Mesa's compatibility profile on OSMesa with a 16-bit
accumulation buffer (tests/osmesa_reference.py: the in-process EGL pbuffer
has none), every scene of tests/accum_scenes.py drawn there and on
fixedfunc, on both backends; frames compare exactly, and what the scenes
return (errors, queries) equal.
"""
import os
import subprocess
import sys

import numpy as np
import pytest

from fixedfunc import testing

HERE = os.path.dirname(__file__)
sys.path.insert(0, HERE)
import accum_scenes  # noqa: E402

W = H = 32


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("accum") / "mesa.npz")
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa", PYOPENGL_ERROR_DEBUG_OUTPUT="0")
    proc = subprocess.run([sys.executable, os.path.join(HERE, "osmesa_reference.py"),
                           os.path.join(HERE, "accum_scenes.py"), out, str(W), str(H),
                           *accum_scenes.SCENES], env=env, capture_output=True, text=True,
                          timeout=120)
    if proc.returncode:
        pytest.fail(f"the OSMesa reference failed:\n{proc.stderr[-3000:]}")
    return dict(np.load(out))


@pytest.mark.parametrize("name", accum_scenes.SCENES)
def test_scene_is_mesas(reference, backend, name):
    expected = reference[name]
    result = []

    def scene(gl, glu):
        result.append(getattr(accum_scenes, name)(gl))
    actual = testing.render_fixedfunc(scene, W, H, backend)
    if name != "errors_and_queries":  # (a blank frame there: only its results count)
        assert not testing.image_is_blank(expected), "the Mesa frame is blank"
        assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 1
        testing.assert_images_match(expected, actual, f"accum-{name}-{backend}",
                                    off_threshold=0, max_off_fraction=0.0)
    assert repr(result[0]) == str(reference[name + ".result"])


PROBE = '''
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *
glutInit(sys.argv)
mode = GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | (GLUT_ACCUM if sys.argv[-1] == "accum" else 0)
glutInitDisplayMode(mode)
glutInitWindowSize(32, 32)
glutCreateWindow(b"probe")
bits = [int(glGetIntegerv(p)) for p in (GL_ACCUM_RED_BITS, GL_ACCUM_GREEN_BITS,
                                        GL_ACCUM_BLUE_BITS, GL_ACCUM_ALPHA_BITS)]
try:
    glAccum(GL_LOAD, 1.0)
    err = 0
except Exception as exc:
    err = int(exc.err)
print("RESULT", bits, err)
'''


@pytest.mark.parametrize("mode", ["none", "accum"])
def test_glut_window_accum_buffer_is_freeglut_on_mesa_glx(xdisplay, tmp_path, mode):
    """A GLUT window has an accumulation buffer only under GLUT_ACCUM, as the
    visual freeglut gets from Mesa's GLX."""
    script = tmp_path / "probe.py"
    script.write_text(PROBE)
    env = dict(os.environ, DISPLAY=xdisplay, PYOPENGL_PLATFORM="glx",
               PYOPENGL_ERROR_DEBUG_OUTPUT="0")
    ref = subprocess.run([sys.executable, str(script), mode], env=env, capture_output=True,
                         text=True, timeout=60)
    ours = subprocess.run([sys.executable, "-m", "fixedfunc", "run", "--headless", "--frames",
                           "1", str(script), mode], capture_output=True, text=True, timeout=60)

    def result(proc):
        lines = [line for line in proc.stdout.splitlines() if line.startswith("RESULT")]
        assert lines, proc.stderr[-2000:]
        return lines[0]
    expected = result(ref)
    assert expected == ("RESULT [0, 0, 0, 0] 1282" if mode == "none" else "RESULT [16, 16, 16, 16] 0")
    assert result(ours) == expected
