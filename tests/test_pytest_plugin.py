"""fixedfunc's pytest plugin, run as a user's project runs it (pytester): golden
PNGs written, matched, missed and changed; a blank frame; Mesa as the reference
through check_gl_equal; the failure summary and HTML page."""
import importlib.metadata
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from fixedfunc.testing import check_gl_equal

SCENE = '''
import pytest
from fixedfunc import gl
from fixedfunc.testing import assert_render_matches


def draw(r=1.0):
    gl.glClearColor(0.0, 0.0, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(r, 0.0, 0.0); gl.glVertex2f(-0.8, -0.8)
    gl.glColor3f(0.0, 1.0, 0.0); gl.glVertex2f(0.8, -0.8)
    gl.glColor3f(0.0, 0.0, 1.0); gl.glVertex2f(0.0, 0.8)
    gl.glEnd()


def test_triangle(gl_context):
    draw(float(__import__("os").environ.get("RED", "1.0")))
    assert_render_matches(gl_context, "baselines/triangle.png")


@pytest.mark.fixedfunc_context(32, 16)
def test_blank(gl_context):
    gl.glClearColor(0.5, 0.5, 0.5, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    assert gl_context.width == 32 and gl_context.height == 16
    assert_render_matches(gl_context, "baselines/blank.png")
'''


def _plugin_installed():
    return any(ep.name == "fixedfunc" and ep.value == "fixedfunc.pytest_plugin"
               for ep in importlib.metadata.entry_points(group="pytest11"))


@pytest.fixture
def project(pytester, monkeypatch):
    """A user's project: a test file drawing a triangle, its pytest run
    in-process (a subprocess per run would cost seconds each)."""
    monkeypatch.delenv("FIXEDFUNC_UPDATE_BASELINES", raising=False)
    results = pytester.path / "results"
    pytester.makepyfile(test_scene=SCENE)

    def run(*args, subprocess=False):
        extra = () if _plugin_installed() else ("-p", "fixedfunc.pytest_plugin")
        if subprocess:
            # In-process runs drop the modules they import when they end; a
            # PyOpenGL imported anew installs its import hook a second time.
            monkeypatch.setenv("PYTHONPATH", str(Path(__file__).resolve().parent.parent))
            return pytester.runpytest_subprocess(*extra, "-p", "no:cacheprovider",
                                                 f"--fixedfunc-results={results}", *args)
        return pytester.runpytest(*extra, "-p", "no:cacheprovider",
                                  f"--fixedfunc-results={results}", *args)
    return run


def test_the_entry_point_names_the_plugin():
    # pip install -e . registers it (pyproject's [project.entry-points.pytest11])
    if not _plugin_installed():
        pytest.skip("this checkout is not pip-installed: the entry point is not registered")
    import fixedfunc.pytest_plugin  # noqa: F401


def test_missing_baseline_fails_then_update_writes_it_then_it_passes(project, pytester):
    r = project("-k", "triangle")
    r.assert_outcomes(failed=1)
    r.stdout.fnmatch_lines(["*no baseline*baselines/triangle.png*--fixedfunc-update-baselines*"])
    baseline = pytester.path / "baselines" / "triangle.png"
    assert not baseline.exists()
    r = project("-k", "triangle", "--fixedfunc-update-baselines", "-rs")
    r.assert_outcomes(skipped=1)  # an update run never passes
    r.stdout.fnmatch_lines(["*baseline written*triangle.png*"])
    assert baseline.exists()
    with Image.open(baseline) as img:
        frame = np.asarray(img)
    assert img.size == (64, 64) and len(np.unique(frame.reshape(-1, 4), axis=0)) > 100
    r = project("-k", "triangle", "--fixedfunc-backend=all", "-v")
    r.assert_outcomes(passed=2)  # the EGL and the OSMesa frames are both the baseline
    r.stdout.fnmatch_lines(["*test_triangle?egl? PASSED*", "*test_triangle?osmesa? PASSED*"])


def test_a_changed_frame_fails_with_images_side_by_side(project, pytester, monkeypatch):
    project("-k", "triangle", "--fixedfunc-update-baselines").assert_outcomes(skipped=1)
    monkeypatch.setenv("RED", "0.5")
    html = pytester.path / "report.html"
    r = project("-k", "triangle", f"--fixedfunc-html={html}")
    r.assert_outcomes(failed=1)
    r.stdout.fnmatch_lines(["*fixedfunc: failed image comparisons*",
                            "*test_triangle*pixels differ by more than 0/255*",
                            "*triangle-side-by-side.png"])
    side = pytester.path / "results" / "triangle-side-by-side.png"
    with Image.open(side) as img:
        assert img.size == (3 * 64 + 4, 64)
    assert html.read_text().count("data:image/png;base64") == 3
    # the update option rewrites a changed baseline, and then it matches
    project("-k", "triangle", "--fixedfunc-update-baselines").assert_outcomes(skipped=1)
    project("-k", "triangle").assert_outcomes(passed=1)


def test_a_blank_frame_is_refused_even_with_its_baseline(project, pytester):
    r = project("-k", "blank", "--fixedfunc-update-baselines")
    r.assert_outcomes(failed=1)
    r.stdout.fnmatch_lines(["*the frame is blank*proves nothing*"])
    assert not (pytester.path / "baselines" / "blank.png").exists()


MESA_CHECK = '''
import pytest
from fixedfunc.testing import check_gl_equal


@check_gl_equal(width=32, height=32)
def test_lit_quad(gl, glu):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glNormal3f(0.3, 0.2, 1.0)
    gl.glRectf(-0.7, -0.7, 0.7, 0.7)


@check_gl_equal(width=32, height=32)
@pytest.mark.parametrize("mode", ["fill", "line"])
def test_modes(gl, glu, mode):
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL if mode == "fill" else gl.GL_LINE)
    gl.glColor3f(1, 1, 0)
    gl.glRectf(-0.5, -0.5, 0.5, 0.5)


@check_gl_equal(width=32, height=32)
def test_drawn_differently(gl, glu):
    # Mesa's GL module has no fixedfunc attribute: a scene that draws
    # differently on the two sides must fail
    import fixedfunc
    gl.glColor3f(1, 0, 0) if gl.__name__.startswith("fixedfunc") else gl.glColor3f(0, 1, 0)
    gl.glRectf(-0.5, -0.5, 0.5, 0.5)
'''


# A legacy renderer written against PyOpenGL, unmodified: a package whose
# module star-imports OpenGL.GL and uses a helper module of its own.
LEGACY_SCENE = """
from OpenGL.GL import *
from OpenGL.GLU import *
from legacyapp.shapes import ball


def draw():
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_CULL_FACE)  # (the default projection keeps +z far: no depth test)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.4, 0.2, 1.0))
    ball(0.8)
"""
LEGACY_SHAPES = """
from OpenGL.GLU import gluNewQuadric, gluSphere


def ball(radius):
    gluSphere(gluNewQuadric(), radius, 16, 12)
"""
LEGACY_CHECK = '''
import sys
from fixedfunc.testing import check_gl_equal, import_legacy


@check_gl_equal(width=32, height=32)
def test_legacy_module_both_ways(gl, glu):
    import_legacy("legacyapp.scene", gl).draw()


def test_legacy_module_in_gl_context(gl_context):
    import OpenGL.GL
    real = sys.modules["OpenGL.GL"]
    scene = import_legacy("legacyapp.scene")
    assert scene.glEnable.__module__.startswith("fixedfunc")
    scene.draw()
    import numpy as np
    frame = gl_context.read_array()
    assert len(np.unique(frame.reshape(-1, 4), axis=0)) > 20   # a lit, shaded ball
    # sys.modules is as it was: the real PyOpenGL, no legacyapp left imported
    assert sys.modules["OpenGL.GL"] is real and "legacyapp.scene" not in sys.modules
'''


def test_check_gl_equal_renders_on_mesa_and_fixedfunc(pytester, project):
    pytester.makepyfile(test_mesa=MESA_CHECK, test_legacy=LEGACY_CHECK)
    pytester.mkpydir("legacyapp")
    (pytester.path / "legacyapp" / "scene.py").write_text(LEGACY_SCENE)
    (pytester.path / "legacyapp" / "shapes.py").write_text(LEGACY_SHAPES)
    r = project("test_mesa.py", "test_legacy.py", subprocess=True)
    r.assert_outcomes(passed=5, failed=1)
    r.stdout.fnmatch_lines(["*test_drawn_differently*(expected: Mesa)*"])


# The project's own tests use the plugin too.
@pytest.mark.fixedfunc_context(24, 16)
@pytest.mark.parametrize("gl_context", ["egl", "osmesa"], indirect=True)
def test_gl_context_is_fresh_current_and_sized(gl_context):
    import fixedfunc
    from fixedfunc import gl
    assert fixedfunc.context.current() is gl_context and gl_context.backend in ("egl", "osmesa")
    assert (gl_context.width, gl_context.height) == (24, 16)
    assert not gl.glIsEnabled(gl.GL_LIGHTING)


@check_gl_equal(width=32, height=32)
def test_check_gl_equal_in_this_suite(gl, glu):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    glu.gluSphere(glu.gluNewQuadric(), 0.8, 12, 8)
