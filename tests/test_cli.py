"""The fixedfunc command: info and a headless render to a real PNG."""
import shutil
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from fixedfunc import testing
from fixedfunc.scenes import DEFAULT, SCENES


def _run(*args):
    return subprocess.run([sys.executable, "-m", "fixedfunc", *args], capture_output=True,
                          text=True, timeout=300)


def test_info_lists_backends_renderer_and_version():
    import fixedfunc
    r = _run("info")
    assert r.returncode == 0, r.stderr
    assert f"fixedfunc {fixedfunc.__version__}" in r.stdout
    assert "backend egl: available" in r.stdout and "backend osmesa: available" in r.stdout
    assert "GL_RENDERER: llvmpipe" in r.stdout and "Core Profile" in r.stdout


def test_console_script_is_installed():
    exe = shutil.which("fixedfunc")
    assert exe is not None, "pip install the project to get the fixedfunc command"
    r = subprocess.run([exe, "info"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and "backends available: egl, osmesa" in r.stdout


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_render_writes_the_demo_as_mesa_draws_it(tmp_path, backend, scene):
    out = tmp_path / "demo.png"
    args = ["render", str(out), "--size", "160x120", "--backend", backend]
    if scene != DEFAULT:
        args += ["--scene", scene]
    r = _run(*args)
    assert r.returncode == 0, r.stderr
    with Image.open(out) as img:
        assert img.format == "PNG" and img.size == (160, 120)
        actual = np.asarray(img.convert("RGBA"))
    expected = testing.render_mesa(lambda gl, glu: SCENES[scene](gl, glu, 160, 120), 160, 120)
    testing.assert_images_match(expected, actual, f"cli-{scene}-{backend}")


def test_render_rejects_a_bad_size(tmp_path):
    r = _run("render", str(tmp_path / "x.png"), "--size", "big")
    assert r.returncode == 2 and "WIDTHxHEIGHT" in r.stderr
