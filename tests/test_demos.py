"""The demos: real PNGs from the command line, and the porting promise.

Each demo is a legacy program whose only fixedfunc-specific line is
``from fixedfunc.gl import *``.  The test swaps that line for PyOpenGL's,
runs the program on Mesa's fixed-function pipeline, and compares frames.
"""
import subprocess
import sys
import types
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from fixedfunc import testing

DEMOS = Path(__file__).resolve().parent.parent / "demos"
PROGRAMS = {"redbook_light": (500, 500), "redbook_material": (600, 450)}


@pytest.mark.parametrize("name", sorted(PROGRAMS))
def test_demo_writes_a_png(tmp_path, name):
    out = tmp_path / f"{name}.png"
    r = subprocess.run([sys.executable, str(DEMOS / f"{name}.py"), str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    with Image.open(out) as img:
        assert img.format == "PNG" and img.size == PROGRAMS[name]
        assert not testing.image_is_blank(np.asarray(img))


def _load(name, flavour):
    """Import demos/<name>.py with its gl import pointing at ``flavour``."""
    source = (DEMOS / f"{name}.py").read_text()
    if flavour == "pyopengl":
        assert "from fixedfunc.gl import *" in source
        source = source.replace("from fixedfunc.gl import *", "from OpenGL.GL import *")
    module = types.ModuleType(name)
    module.__file__ = str(DEMOS / f"{name}.py")
    saved = {k: sys.modules.get(k) for k in PROGRAMS}
    sys.modules[name] = module
    try:
        for other in PROGRAMS:  # sibling imports get the same flavour
            if other != name and f"from {other} import" in source:
                sys.modules[other] = _load(other, flavour)
        exec(compile(source, module.__file__, "exec"), module.__dict__)
    finally:
        for k, v in saved.items():
            if v is None:
                sys.modules.pop(k, None)
            else:
                sys.modules[k] = v
    return module


@pytest.mark.parametrize("name", sorted(PROGRAMS))
def test_only_the_imports_change(backend, name):
    w, h = PROGRAMS[name]
    w, h = w // 4, h // 4

    def run(module):
        module.init()
        module.reshape(w, h)
        module.display()

    mesa = _load(name, "pyopengl")
    expected = testing.render_mesa(lambda gl, glu: run(mesa), w, h)
    ours = _load(name, "fixedfunc")
    actual = testing.render_fixedfunc(lambda gl, glu: run(ours), w, h, backend)
    testing.assert_images_match(expected, actual, f"demo-{name}-{backend}")


# -- the GLUT demos (demos/*.py) and `fixedfunc demo` ----------------------------------------
# Each runs through `fixedfunc run --headless` and on real PyOpenGL + freeglut
# + Mesa under Xvfb (tests/glut_reference.py), at a small --size to stay fast.
import os  # noqa: E402

from fixedfunc import demo as demo_registry  # noqa: E402

HERE = Path(__file__).resolve().parent
REFERENCE = HERE / "glut_reference.py"
GLUT_DEMOS = sorted(n for n in demo_registry.DEMOS if n != "lighting")
LIGHTING = demo_registry.demo_path("lighting")
SIZES = {"material": "160x120", "teapots": "100x120", "shading": "240x88"}
SHADERS_MISSING = "fixedfunc has no OpenGL.GL.shaders"
# A unit vector made per vertex (a positional light's direction, or a normal
# under GL_NORMALIZE) rounds a pixel or two to the neighbouring value in one
# of the two pipelines: Mesa's vertex program normalizes with RSQ, fixedfunc's
# GLSL otherwise; and the lit color's own arithmetic, now and then.  Measured:
# the lighting demo is exact with only directional lights on, 1-2 pixels off
# (by 1/255) with a positional one; teapots.c (GL_NORMALIZE) 2 pixels at
# 100x120, none at 160x120; shading.py's coarse sphere 1 pixel.  Frames named
# below may have this fraction of their pixels off by 1; the others are exact.
ROUNDING_PIXELS = 0.002


def _env(**extra):
    env = dict(os.environ)
    env.pop("PYOPENGL_PLATFORM", None)
    env.update(extra)
    return env


def _ff(*args, timeout=120):
    return subprocess.run([sys.executable, "-m", "fixedfunc", *map(str, args)],
                          capture_output=True, text=True, timeout=timeout, env=_env(DISPLAY=""))


def _png(path):
    with Image.open(path) as img:
        return np.asarray(img.convert("RGBA"))


def _glsl_missing(result):
    if result.returncode != 0 and SHADERS_MISSING in result.stderr:
        pytest.xfail("legacy GLSL (OpenGL.GL.shaders) has not landed in fixedfunc yet")


def _assert_close(expected, actual, name, rounding):
    """Exact; with ``rounding`` (see ROUNDING_PIXELS) a few pixels may be 1/255 off."""
    assert expected.shape == actual.shape
    assert not testing.image_is_blank(expected)
    diff = np.abs(expected.astype(int) - actual.astype(int)).max(axis=2)
    if not rounding:
        assert (diff == 0).all(), f"{name}: {(diff > 0).sum()} pixels differ, max {diff.max()}"
        return
    assert diff.max() <= 1, f"{name}: max difference {diff.max()}"
    assert (diff > 0).mean() <= ROUNDING_PIXELS, f"{name}: {(diff > 0).sum()} pixels off"


@pytest.mark.parametrize("name", GLUT_DEMOS)
def test_glut_demo_runs_headless_and_writes_a_png(tmp_path, name):
    out = tmp_path / f"{name}.png"
    r = _ff("run", "--headless", "--size", "96x72", "--alpha", "--out", out, DEMOS / f"{name}.py")
    _glsl_missing(r)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""  # no warnings (a capability fixedfunc does not render)
    with Image.open(out) as img:
        assert img.format == "PNG" and img.size == (96, 72)
        assert not testing.image_is_blank(np.asarray(img))


def _both(xdisplay, tmp_path, script, frames=1, size=None, args=()):
    """The script's frames on PyOpenGL + freeglut + Mesa and on fixedfunc."""
    sized = ["--size", size] if size else []
    ref = subprocess.Popen([sys.executable, str(REFERENCE), "--frames", str(frames), "--out",
                            str(tmp_path / "ref-{frame}.png"), *sized, str(script), *args],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           env=_env(PYOPENGL_PLATFORM="glx", DISPLAY=xdisplay))
    ours = _ff("run", "--headless", "--frames", frames, "--alpha", "--out", tmp_path / "ff-{frame}.png",
               *sized, script, *args)
    out, err = ref.communicate(timeout=120)
    _glsl_missing(ours)
    assert ours.returncode == 0, ours.stderr
    assert ref.returncode == 0, err
    assert out.split()[0] == f"frames={frames}", out
    return ([_png(tmp_path / f"ref-{i}.png") for i in range(frames)],
            [_png(tmp_path / f"ff-{i}.png") for i in range(frames)])


# demo -> whether it has a positional light or GL_NORMALIZE (ROUNDING_PIXELS).
SAME_AS_MESA = {"light": False, "material": False, "movelight": True, "spot": True,
                "teapots": True, "trackball": False, "glsl_phong": True}
# The Red Book's texture-mapping examples (chapter 9): exact, texgen.c's and
# cubemap.c's GL_NORMALIZE included (measured from 96x72 to their own sizes).
SAME_AS_MESA.update(dict.fromkeys(
    ["checker", "texsub", "mipmap", "texbind", "wrap", "texgen", "cubemap", "multitex"], False))


@pytest.mark.parametrize("name", sorted(SAME_AS_MESA))
def test_glut_demo_frame_is_mesas(xdisplay, tmp_path, name):
    (expected,), (actual,) = _both(xdisplay, tmp_path, DEMOS / f"{name}.py",
                                   size=SIZES.get(name, "120x90"))
    _assert_close(expected, actual, name, SAME_AS_MESA[name])


def test_colormat_first_frame_is_the_documented_deviation(xdisplay, tmp_path):
    # README, deviations: glEnable(GL_COLOR_MATERIAL) makes the diffuse the
    # current color (1.0) at once; Mesa keeps the glMaterial diffuse (0.5)
    # until the next glColor.  The Red Book's colormat.c shows it first.
    (expected,), (actual,) = _both(xdisplay, tmp_path, DEMOS / "colormat.py", size="64x64")
    lit = expected[..., :3].max(axis=2) > 0
    assert lit.any()
    ratio = actual[lit][:, :3].astype(float).sum() / expected[lit][:, :3].astype(float).sum()
    assert ratio > 1.2, "colormat's first frame now matches Mesa: drop the deviation"
    assert (actual[~lit] == expected[~lit]).all()


def test_shading_demo_flat_and_gouraud_are_mesas_and_phong_is_its_own(xdisplay, tmp_path):
    (expected,), (actual,) = _both(xdisplay, tmp_path, DEMOS / "shading.py", size="240x88")
    third = 80
    # Flat and Gouraud, labels too, exactly as on Mesa.
    _assert_close(expected[:, :2 * third], actual[:, :2 * third], "shading", True)
    phong, gouraud = actual[:-14, 2 * third:], actual[:-14, third:2 * third]
    mesa_phong, mesa_gouraud = expected[:-14, 2 * third:], expected[:-14, third:2 * third]
    # Mesa has no GL_PHONG_WIN: the program catches the GLError and draws Gouraud.
    assert np.array_equal(mesa_phong, mesa_gouraud)
    assert not np.array_equal(expected[-14:, 2 * third:], expected[-14:, third:2 * third])
    # fixedfunc lights per pixel there.
    assert not np.array_equal(phong, gouraud)


# The lighting demo: --keys presses one key per frame.  After '2' only
# directional lights are on until 'o' makes light 1 a spot; 's' is the
# lecture's GLSL shader, 'p' GL_PHONG_WIN.
LIGHTING_KEYS = "2fgvtmsgco2345678"
EXACT_FRAMES = range(1, 10)


def test_lighting_demo_frames_are_mesas_but_phong(xdisplay, tmp_path):
    keys = LIGHTING_KEYS + "pg"
    n = len(keys) + 1
    expected, actual = _both(xdisplay, tmp_path, LIGHTING, frames=n, size="160x120",
                             args=["--keys", keys])
    for i in range(n - 2):
        _assert_close(expected[i], actual[i], f"lighting frame {i} ({keys[i - 1:i]})",
                      i not in EXACT_FRAMES)
    # Every key changed the frame; 'g' is back to Gouraud exactly (after 'f', after 's').
    for i in range(1, n):
        assert not np.array_equal(expected[i], expected[i - 1]), keys[i - 1]
    assert np.array_equal(expected[3], expected[1]) and np.array_equal(expected[8], expected[6])
    scene = slice(36, -30)  # below the status lines, above the help
    p, g = n - 2, n - 1
    # Mesa: GL_PHONG_WIN is a GLError, caught; the scene is Gouraud's, the status says so.
    assert np.array_equal(expected[p][scene], expected[g][scene])
    assert not np.array_equal(expected[p][:36], expected[g][:36])
    # fixedfunc: per-pixel lighting; and back to Gouraud exactly.
    assert not np.array_equal(actual[p][scene], actual[g][scene])
    _assert_close(expected[g], actual[g], "lighting after g", True)


def test_lighting_demo_glsl_under_color_material_is_mesas(xdisplay, tmp_path):
    expected, actual = _both(xdisplay, tmp_path, LIGHTING, frames=3, size="96x72",
                             args=["--keys", "cs"])
    _assert_close(expected[2], actual[2], "GLSL with color material", True)


def test_demo_list_names_every_demo():
    r = _ff("demo", "--list")
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert [line.split()[0] for line in lines] == list(demo_registry.DEMOS)
    assert all(len(line.split(None, 1)) == 2 for line in lines)
    for name in GLUT_DEMOS:
        assert demo_registry.demo_path(name).is_file()


def test_unknown_demo_lists_the_known_ones():
    r = _ff("demo", "nosuchdemo")
    assert r.returncode == 2
    assert r.stdout == "" and len(r.stderr.splitlines()) == 1
    assert "nosuchdemo" in r.stderr and "Traceback" not in r.stderr
    assert all(name in r.stderr for name in demo_registry.DEMOS)
    r = _ff("demo", "light", "--keys", "1")
    assert r.returncode == 2 and len(r.stderr.splitlines()) == 1


def test_demo_headless_out_renders_the_lighting_demo_and_named_ones(tmp_path):
    r = _ff("demo", "--headless", "--alpha", "--out", tmp_path / "lighting.png")
    assert r.returncode == 0, r.stderr
    img = _png(tmp_path / "lighting.png")
    assert img.shape == (480, 640, 4) and not testing.image_is_blank(img)
    # `fixedfunc demo NAME` is `fixedfunc run demos/NAME.py`.
    r = _ff("demo", "movelight", "--headless", "--size", "64x48", "--alpha", "--out", tmp_path / "m.png")
    s = _ff("run", "--headless", "--size", "64x48", "--alpha", "--out", tmp_path / "r.png",
            DEMOS / "movelight.py")
    assert r.returncode == 0 and s.returncode == 0, r.stderr + s.stderr
    assert np.array_equal(_png(tmp_path / "m.png"), _png(tmp_path / "r.png"))
