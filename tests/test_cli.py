"""The fixedfunc command: info and a headless render to a real PNG."""
import shutil
import subprocess
import sys
from pathlib import Path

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
    args = ["render", str(out), "--size", "160x120", "--backend", backend, "--alpha"]
    if scene != DEFAULT:
        args += ["--scene", scene]
    r = _run(*args)
    assert r.returncode == 0, r.stderr
    with Image.open(out) as img:
        assert img.format == "PNG" and img.size == (160, 120)
        actual = np.asarray(img.convert("RGBA"))
    expected = testing.render_mesa(lambda gl, glu: SCENES[scene](gl, glu, 160, 120), 160, 120)
    testing.assert_images_match(expected, actual, f"cli-{scene}-{backend}")


def _one_line_error(r, code, *words):
    """A user error: exit ``code``, one line on stderr naming it, no traceback."""
    assert r.returncode == code, (r.returncode, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    for word in words:
        assert word in lines[0], lines[0]
    return lines[0]


@pytest.mark.parametrize("size", ["big", "0x0", "-4x4", "10x0", "10", "axb"])
def test_render_rejects_a_bad_size(tmp_path, size):
    _one_line_error(_run("render", str(tmp_path / "x.png"), f"--size={size}"), 2, "WIDTHxHEIGHT")
    assert not (tmp_path / "x.png").exists()


@pytest.mark.parametrize("samples", ["3", "-1", "many"])
def test_render_rejects_an_invalid_sample_count(tmp_path, samples):
    _one_line_error(_run("render", str(tmp_path / "x.png"), f"--samples={samples}"), 2,
                    "--samples", "power of two")


def test_render_names_the_sample_limit(tmp_path):
    _one_line_error(_run("render", str(tmp_path / "x.png"), "--samples", "1024"), 2,
                    "samples=1024", "limit")


def test_render_reports_an_unwritable_path(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    _one_line_error(_run("render", str(blocker / "x.png")), 1, "cannot write",
                    f"{blocker} is a file")
    _one_line_error(_run("render", str(tmp_path)), 1, "cannot write", "is a folder")


CLEAR_ALPHA_0 = """
from OpenGL.GL import *
from OpenGL.GLUT import *
def display():
    glClearColor(0.2, 0.4, 0.6, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor4f(1.0, 0.5, 0.0, 0.5)
    glRectf(-0.5, -0.5, 0.5, 0.5)
    glFlush()
glutInit()
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGBA | GLUT_ALPHA)
glutInitWindowSize(32, 24)
glutCreateWindow(b"alpha")
glutDisplayFunc(display)
glutMainLoop()
"""


def test_pngs_are_opaque_rgb_unless_alpha_is_asked(tmp_path):
    out = tmp_path / "new" / "folder" / "x.png"
    r = _run("render", str(out), "--size", "32x24", "--scene", "cubes")
    assert r.returncode == 0, r.stderr
    with Image.open(out) as img:  # the folder was made
        assert img.mode == "RGB" and img.size == (32, 24)
    script = tmp_path / "clear_alpha_0.py"
    script.write_text(CLEAR_ALPHA_0)
    for flags, name in (((), "rgb.png"), (("--alpha",), "rgba.png")):
        r = _run("run", "--headless", *flags, "--out", str(tmp_path / name), str(script))
        assert r.returncode == 0, r.stderr
    with Image.open(tmp_path / "rgb.png") as img:
        assert img.mode == "RGB"
        rgb = np.asarray(img)
    with Image.open(tmp_path / "rgba.png") as img:
        assert img.mode == "RGBA"
        rgba = np.asarray(img)
    np.testing.assert_array_equal(rgb, rgba[..., :3])
    assert rgba[0, 0, 3] == 0 and rgba[12, 16, 3] == 128, "alpha kept where asked"
    assert tuple(rgb[0, 0]) == (51, 102, 153) and tuple(rgb[12, 16]) == (255, 128, 0)


def test_unknown_scene_and_demo_are_one_line(tmp_path):
    _one_line_error(_run("render", str(tmp_path / "x.png"), "--scene", "nope"), 2, "nope")
    _one_line_error(_run("demo", "nope"), 2, "unknown demo", "--list")
    _one_line_error(_run("frobnicate"), 2, "frobnicate")


def test_run_error_paths_are_one_line(tmp_path):
    script = Path(__file__).parent / "programs" / "light.py"
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    _one_line_error(_run("run", str(tmp_path / "missing.py")), 2, "no such script")
    _one_line_error(_run("run", "--frames", "0", str(script)), 2, "--frames")
    _one_line_error(_run("run", "--size", "0x3", str(script)), 2, "WIDTHxHEIGHT")
    for out in (blocker / "x.png", blocker / "f{frame}.png"):
        _one_line_error(_run("run", "--headless", "--out", str(out), str(script)), 1,
                        "cannot write", "is a file")
    _one_line_error(_run("run", "--headless", "--out", str(tmp_path / "{frame:q}.png"),
                         str(script)), 2, "frame pattern")


def test_version_and_help_describe_every_option():
    import argparse

    import fixedfunc
    from fixedfunc.__main__ import build_parser
    r = _run("--version")
    assert r.returncode == 0 and r.stdout.strip() == f"fixedfunc {fixedfunc.__version__}"
    parser = build_parser()
    commands = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    assert set(commands.choices) == {"info", "render", "run", "check", "demo"}
    for name, sub in commands.choices.items():
        assert sub.description, name
        for action in sub._actions:
            assert action.help, (name, action.dest)
    r = _run("render", "--help")
    text = " ".join(r.stdout.split())
    assert r.returncode == 0
    for default in ("(default: 640x480)", "(default: auto)", "(default: spheres)",
                    "(default: 0)", "(default: fixedfunc-demo.png)"):
        assert default in text, default
