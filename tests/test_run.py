"""``fixedfunc run`` and ``fixedfunc check``: legacy programs, unchanged.

The programs in tests/programs/ are written as PyOpenGL + GLUT programs of
the Red Book / NeHe era.  Each runs twice: through ``fixedfunc run
--headless`` and through real PyOpenGL + freeglut on Mesa's GLX under Xvfb
(tests/glut_reference.py, which gives freeglut the same virtual clock), and
every frame must match at the suite's tolerance.
"""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from fixedfunc import testing

HERE = Path(__file__).parent
PROGRAMS = HERE / "programs"
REFERENCE = HERE / "glut_reference.py"


def fixedfunc_cmd(*args):
    return [sys.executable, "-m", "fixedfunc", *map(str, args)]


def _env(**extra):
    env = dict(os.environ)
    env.pop("PYOPENGL_PLATFORM", None)
    env.update(extra)
    return env


def run(*args, cwd=None, env=None, timeout=120):
    return subprocess.run(fixedfunc_cmd(*args), capture_output=True, text=True, cwd=cwd,
                          env=env or _env(DISPLAY=""), timeout=timeout)


def _load(path):
    with Image.open(path) as img:
        return np.asarray(img.convert("RGBA"))


def _pyopengl_frames(display, program, frames, out, size=None):
    """Popen of the reference run (PyOpenGL + freeglut on GLX)."""
    cmd = [sys.executable, str(REFERENCE), "--frames", str(frames), "--out", str(out)]
    if size:
        cmd += ["--size", size]
    return subprocess.Popen(cmd + [str(program)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True,
                            env=_env(PYOPENGL_PLATFORM="glx", DISPLAY=display))


# program, frames; each run headless and on PyOpenGL + freeglut.
CASES = [
    ("light", 1),        # single-buffered: the frame is the display callback's glFlush
    ("material", 1),     # `import OpenGL.GL as gl` and friends
    ("colormat", 4),     # a timer stands in for mouse clicks
    ("movelight", 4),    # `import OpenGL.GLUT`, a 250 ms timer on the virtual clock
    ("spincube", 6),     # idle + GLUT_ELAPSED_TIME + a timer; `sys` from GLUT's star import
    ("menu", 1),         # menus made and attached (nothing chosen headless)
    ("text", 2),         # bitmap and stroke fonts over a lit scene
    ("objects", 1),      # every GLUT object, solid and wire
    ("nehe06", 3),       # NeHe 6: glGenTextures/glTexImage2D, a DECAL-textured cube
    ("nehe07", 4),       # NeHe 7: lit MODULATE, nearest/linear/gluBuild2DMipmaps filters
    ("spheremap", 3),    # GL_SPHERE_MAP texgen on a lit teapot and gluSphere
    ("lightmap", 3),     # two units: glMultiTexCoord2f and per-unit texcoord arrays
    ("lines", 1),        # the Red Book's lines.c: stipples, wide lines, a stippled strip
    ("clip", 1),         # two user clip planes on glutWireSphere
    ("stencil", 1),      # the Red Book's stencil.c: a diamond stencil mask, lit sphere and tori
    ("fog", 4),          # the Red Book's fog.c: EXP, then 'f' (a timer): EXP2, LINEAR, EXP
    ("accanti", 1),      # the Red Book's accanti.c: 8 jittered passes averaged by glAccum
    ("aargb", 2),        # aargb.c: smooth 1.5-pixel lines, blended; 'r' rotates them
    ("aapoly", 2),       # aapoly.c: GL_POLYGON_SMOOTH + GL_SRC_ALPHA_SATURATE; 't' toggles
    ("alpha", 2),        # alpha.c: two 0.75-alpha triangles; 't' swaps their order
    ("alpha3D", 24),     # alpha3D.c: a translucent cube through a sphere ('a', idle)
    ("blendeqn", 5),     # blendeqn.c: glBlendEquation ADD, SUBTRACT, MIN, MAX by its keys
    ("accpersp", 1),     # accpersp.c: antialiasing by a jittered frustum and glAccum
    ("dof", 1),          # dof.c: depth of field, 8 eye-jittered passes of 5 teapots
    ("fogcoord", 7),     # fogcoord.c: glFogCoordfEXT per vertex; its keys change source, coords
    ("pointp", 3),       # pointp.c: smooth points under glPointParameter, GLUT_MULTISAMPLE
    ("multisamp", 2),    # multisamp.c: lines and triangles with GL_MULTISAMPLE on and off
    ("bezmesh", 1),      # bezmesh.c: glMap2f, GL_AUTO_NORMAL, glEvalMesh2(GL_FILL), lit
    ("hud", 3),          # a bitmap-font HUD by glWindowPos2i, a lit glRasterPos3f label
    ("polyoff", 5),      # polyoff.c: an offset lit sphere outlined; its keys move it, offset
    ("picksquare", 5),   # picksquare.c: selection under gluPickMatrix, timers for the clicks
    ("surface", 2),      # surface.c: a lit GLU NURBS surface; 'c' (a timer) adds its points
    ("surfpoints", 2),   # surfpoints.c: the same in GLU_NURBS_TESSELLATOR mode, by callbacks
    ("trim", 1),         # trim.c: the NURBS surface with a hole
    ("tess", 1),         # tess.c: gluTess* inside glNewList: a holed rectangle, a combined star
    ("tesswind", 5),     # tesswind.c: each winding rule ('w', a timer) rebuilds four lists
]

# Exact, except objects.py: 14 of its pixels (on the wire cube, rhombic
# dodecahedron and sponge) differ from freeglut's, up to 154/255: freeglut's
# window under Xvfb gets a 32-bit depth buffer for GLUT_DEPTH, fixedfunc's
# frame is 24-bit, and depth ties between the wire objects' lines (edges
# drawn once per face) break the other way.  (Measured: the same calls on a
# Mesa pbuffer give freeglut's frame to the bit with 32 depth bits,
# fixedfunc's with 24.)
EXACT = {name: dict(off_threshold=0, max_off_fraction=0.0) for name, _ in CASES
         if name != "objects"}
EXACT["objects"] = dict(tol=154, max_off_fraction=14 / (240 * 160),
                        why="the reference window's 32-bit depth buffer against fixedfunc's "
                            "24 bits: depth ties between lines break the other way (comment above)")

# Frames where fixedfunc's core and Mesa part ways, outside GLUT: named so
# the test says so, and strict so it notices when they meet.
CORE_DIVERGENCES = {
    ("colormat", 0): "glEnable(GL_COLOR_MATERIAL) before any glColor: Mesa keeps the "
                     "glMaterial diffuse (0.5) for the first draw, fixedfunc tracks the "
                     "current color (1.0) at once, as GL 2.1 section 2.14.3 says",
}


@pytest.mark.parametrize("program,frames", CASES, ids=[c[0] for c in CASES])
def test_program_frames_match_pyopengl_and_freeglut(program, frames, xdisplay, tmp_path):
    script = PROGRAMS / f"{program}.py"
    ref = _pyopengl_frames(xdisplay, script, frames, tmp_path / "ref-{frame}.png")
    ours = run("run", "--headless", "--frames", frames, "--alpha", "--out", tmp_path / "ff-{frame}.png",
               script)
    out, err = ref.communicate(timeout=120)
    assert ours.returncode == 0, ours.stderr
    assert ref.returncode == 0, err
    assert out.split()[0] == f"frames={frames}", out
    mismatches = []
    for i in range(frames):
        expected = _load(tmp_path / f"ref-{i}.png")
        actual = _load(tmp_path / f"ff-{i}.png")
        report = testing.compare_images(expected, actual, f"run-{program}-{i}",
                                        **EXACT.get(program, {}))
        known = CORE_DIVERGENCES.get((program, i))
        if known:
            assert report is not None, f"frame {i} now matches: drop the divergence ({known})"
            continue
        if report:
            mismatches.append(f"frame {i}: {report}")
    assert not mismatches, "\n".join(mismatches)
    if program == "picksquare":  # (its hit records, printed, as PyOpenGL + Mesa gives them)
        def hits(text):
            return [line for line in text.splitlines()
                    if line.strip().startswith(("hits", "number", "z1", "names"))]
        assert hits(ours.stderr) == hits(err) and len(hits(err)) >= 8
    # The frames are not all the same picture (the run really animates).
    if program in ("spincube", "movelight", "colormat", "nehe06", "nehe07", "spheremap",
                   "lightmap", "picksquare", "tesswind"):
        first, last = _load(tmp_path / "ff-1.png"), _load(tmp_path / f"ff-{frames - 1}.png")
        assert (first != last).any()


@pytest.mark.parametrize("program,frames", [("nehe06", 2), ("nehe07", 4), ("spheremap", 2),
                                            ("lightmap", 2), ("accanti", 1), ("multisamp", 2)])
def test_textured_programs_on_osmesa(program, frames, xdisplay, tmp_path):
    """The textured programs, the accumulation buffer and a multisampled
    window match on the OSMesa backend too."""
    script = PROGRAMS / f"{program}.py"
    ref = _pyopengl_frames(xdisplay, script, frames, tmp_path / "ref-{frame}.png")
    ours = run("run", "--headless", "--backend", "osmesa", "--frames", frames,
               "--alpha", "--out", tmp_path / "ff-{frame}.png", script)
    ref.communicate(timeout=120)
    assert ours.returncode == 0, ours.stderr
    for i in range(frames):
        testing.assert_images_match(_load(tmp_path / f"ref-{i}.png"),
                                    _load(tmp_path / f"ff-{i}.png"), f"run-{program}-osmesa-{i}",
                                    off_threshold=0, max_off_fraction=0.0)  # exact


def test_out_without_frame_writes_the_last_frame(tmp_path):
    script = PROGRAMS / "spincube.py"
    every = run("run", "--headless", "--frames", 4, "--alpha", "--out", tmp_path / "f{frame}.png", script)
    last = run("run", "--headless", "--frames", 4, "--alpha", "--out", tmp_path / "last.png", script)
    assert every.returncode == 0 and last.returncode == 0, every.stderr + last.stderr
    assert sorted(p.name for p in tmp_path.glob("f*.png")) == [f"f{i}.png" for i in range(4)]
    assert np.array_equal(_load(tmp_path / "last.png"), _load(tmp_path / "f3.png"))
    assert not np.array_equal(_load(tmp_path / "f0.png"), _load(tmp_path / "f3.png"))


def test_size_overrides_the_program_window_size(tmp_path):
    r = run("run", "--headless", "--size", "96x40", "--alpha", "--out", tmp_path / "s.png",
            PROGRAMS / "light.py")
    assert r.returncode == 0, r.stderr
    assert _load(tmp_path / "s.png").shape == (40, 96, 4)


def test_backend_osmesa_renders_the_same(tmp_path, xdisplay):
    script = PROGRAMS / "material.py"
    ref = _pyopengl_frames(xdisplay, script, 1, tmp_path / "ref-{frame}.png")
    r = run("run", "--headless", "--backend", "osmesa", "--alpha", "--out", tmp_path / "m.png", script)
    ref.communicate(timeout=120)
    assert r.returncode == 0, r.stderr
    testing.assert_images_match(_load(tmp_path / "ref-0.png"), _load(tmp_path / "m.png"),
                                "run-material-osmesa")


IMPORT_FORMS = '''
import importlib, sys
import fixedfunc
import fixedfunc.gl, fixedfunc.glu, fixedfunc.glut
import OpenGL
OpenGL.ERROR_CHECKING = False
assert fixedfunc.ERROR_CHECKING is False and OpenGL.ERROR_CHECKING is False
OpenGL.ERROR_CHECKING = True
assert fixedfunc.ERROR_CHECKING is True
OpenGL.ERROR_ON_COPY = True
assert OpenGL.ERROR_ON_COPY is True and OpenGL.__version__.startswith("3.")
import OpenGL.GL
import OpenGL.GL as gl
from OpenGL import GL, GLU, GLUT
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
from OpenGL.GL import glBegin as begin, GL_LIGHT0 as light0
from OpenGL.GLU import gluPerspective
from OpenGL.GLUT import glutInit as init, GLUT_DOUBLE
import OpenGL.GLU as glu_module, OpenGL.GLUT as glut_module
import OpenGL.error
from OpenGL.error import GLError as GLE
from OpenGL import error, arrays
from OpenGL.GL.shaders import *
import OpenGL.GL.shaders
from OpenGL.GL.ARB.multitexture import *
from OpenGL.GL.VERSION.GL_1_1 import glVertex3f as v3
import OpenGL.raw.GL
from OpenGL.raw.GL.VERSION.GL_1_0 import glColor3f as c3
from OpenGL.GLUT.freeglut import glutLeaveMainLoop as leave
from OpenGL.GLUT import special, fonts
mods = [importlib.import_module(n) for n in ("OpenGL.GL", "OpenGL.GLU", "OpenGL.GLUT")]
assert begin is glBegin is gl.glBegin is GL.glBegin is OpenGL.GL.glBegin is fixedfunc.gl.glBegin
assert mods[0].glEnd is fixedfunc.gl.glEnd and mods[1] is glu_module and mods[2] is glut_module
assert v3 is fixedfunc.gl.glVertex3f and c3 is fixedfunc.gl.glColor3f
assert OpenGL.GL.shaders.glBegin is glBegin
assert light0 == 0x4000 and GLUT_DOUBLE == 2
assert gluPerspective is fixedfunc.glu.gluPerspective is GLU.gluPerspective
assert init is glutInit is GLUT.glutInit is fixedfunc.glut.glutInit
assert leave is fixedfunc.glut.glutLeaveMainLoop is special.glutLeaveMainLoop
assert GLE is fixedfunc.GLError is OpenGL.error.GLError is error.GLError is GLError
assert OpenGL.error.Error is fixedfunc.Error
assert sys.modules["OpenGL.GL"] is OpenGL.GL is GL
assert GLfloat_4 is fixedfunc.gl.GLfloat_4
glutInit(sys.argv)
glutCreateWindow(b"forms")
try:
    glEnable(0x1234)
except OpenGL.error.GLError as exc:
    assert exc.err == GL_INVALID_ENUM
else:
    raise AssertionError("no GLError")
OpenGL.ERROR_CHECKING = False
glEnable(0x1234)
assert glGetError() == GL_INVALID_ENUM
print("all forms ok")
'''


def test_every_import_form_resolves_to_fixedfunc(tmp_path):
    script = tmp_path / "forms.py"
    script.write_text(IMPORT_FORMS)
    r = run("run", "--headless", script)
    assert r.returncode == 0, r.stderr
    assert "all forms ok" in r.stdout


def test_extension_modules_serve_pyopengls_suffixed_names():
    """OpenGL.GL.EXT.fog_coord, EXT.point_parameters and ARB.multisample give
    the suffixed names PyOpenGL's modules give, with its values; the
    functions are checked as their core forms are."""
    import importlib
    from fixedfunc import gl, run as ffrun
    for (vendor, ext), names in gl._EXTENSION_NAMES.items():
        theirs = importlib.import_module(f"OpenGL.GL.{vendor}.{ext}")
        ours = ffrun.build_module(f"OpenGL.GL.{vendor}.{ext}")
        for name, value in names.items():
            assert getattr(ours, name) is value
            assert hasattr(theirs, name), name
            if name.startswith("GL_"):
                assert int(value) == int(getattr(theirs, name)), name
    import fixedfunc
    ctx = fixedfunc.headless(8, 8)
    try:
        point_parameter = gl._EXTENSION_NAMES[("EXT", "point_parameters")]["glPointParameterfvEXT"]
        with pytest.raises(gl.GLError) as exc:
            point_parameter(gl.GL_LIGHT0, [1.0, 0.0, 0.0])
        assert exc.value.err == gl.GL_INVALID_ENUM
        point_parameter(gl.GL_POINT_DISTANCE_ATTENUATION, [0.0, 0.12, 0.0])
        assert list(gl.glGetFloatv(gl.GL_POINT_DISTANCE_ATTENUATION)) == pytest.approx([0, 0.12, 0])
    finally:
        ctx.release()


@pytest.mark.parametrize("source,name", [
    ("from OpenGL.GL import *\nglTexStorage2D(0)\n", "OpenGL.GL.glTexStorage2D"),
    ("from OpenGL.GL import glBegin, glGenVertexArrays\n", "OpenGL.GL.glGenVertexArrays"),
    ("import OpenGL.GL as gl\ngl.glDrawArraysInstanced(0, 0)\n", "OpenGL.GL.glDrawArraysInstanced"),
    ("from OpenGL.GL.shaders import glGetProgramBinary\n", "OpenGL.GL.shaders.glGetProgramBinary"),
    ("from OpenGL.GLUT import *\nglutGameModeString('x')\n", "OpenGL.GLUT.glutGameModeString"),
    ("import OpenGL.GLE\n", "OpenGL.GLE"),
    ("from OpenGL.arrays import vbo\n", "OpenGL.arrays.vbo"),
], ids=["star", "from", "attribute", "shaders", "glut", "module", "arrays"])
def test_a_name_fixedfunc_lacks_is_one_clear_line(tmp_path, source, name):
    script = tmp_path / "prog.py"
    script.write_text(source)
    r = run("run", "--headless", script)
    assert r.returncode == 1
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert name in lines[0] and "fixedfunc" in lines[0] and "prog.py:" in lines[0]
    assert "Traceback" not in r.stderr


def test_a_program_catching_importerror_gets_one(tmp_path):
    script = tmp_path / "fallback.py"
    script.write_text("try:\n    from OpenGL.GL.NV.fence import glGenFencesNV\n"
                      "except ImportError:\n    print('no fences')\n")
    r = run("run", "--headless", script)
    assert r.returncode == 0 and "no fences" in r.stdout, r.stderr


def test_the_programs_own_exception_shows_its_traceback_only(tmp_path):
    script = tmp_path / "boom.py"
    script.write_text("from OpenGL.GL import *\nfrom OpenGL.GLUT import *\n"
                      "def display():\n    glClear(GL_COLOR_BUFFER_BIT)\n    glEnable(0x1234)\n"
                      "glutInit()\nglutCreateWindow('b')\nglutDisplayFunc(display)\nglutMainLoop()\n")
    r = run("run", "--headless", script)
    assert r.returncode == 1
    assert r.stderr.startswith("Traceback (most recent call last):")
    assert 'boom.py", line 5, in display' in r.stderr and "GLError" in r.stderr
    assert "fixedfunc" + os.sep not in r.stderr and "runpy" not in r.stderr


@pytest.mark.parametrize("args,source,code,words", [
    (["run", "nothere.py"], None, 2, ["no such script", "nothere.py"]),
    (["run", "--bogus", "PROG"], "", 2, ["--bogus", "--help"]),
    (["run", "--frames", "0", "PROG"], "", 2, ["--frames"]),
    (["run", "--size", "big", "PROG"], "", 2, ["WIDTHxHEIGHT"]),
    (["run", "--window", "PROG"], "", 1, ["no display", "--headless", "xvfb-run"]),
    (["run", "PROG"], "import not_a_module_anywhere\n", 1,
     ["not_a_module_anywhere", "not installed", "pip install"]),
    (["run", "PROG"], "def broken(:\n", 1, ["SyntaxError"]),
    (["run", "PROG"], "import sys\nsys.exit(3)\n", 3, []),
    (["run", "PROG"], "from OpenGL.GLUT import *\nglutCreateWindow('x')\n", 1,
     ["glutCreateWindow", "glutInit"]),
    (["run", "PROG"], "from OpenGL.GLUT import *\nglutInit()\nglutCreateWindow('x')\n"
     "glutMainLoop()\n", 1, ["No display callback"]),
    (["check", "nothere.py"], None, 2, ["no such script"]),
], ids=["missing-script", "unknown-option", "bad-frames", "bad-size", "window-no-display",
        "missing-module", "syntax-error", "exit-code", "no-glutinit", "no-display-callback",
        "check-missing-script"])
def test_bad_input_gets_one_line_and_a_status(tmp_path, args, source, code, words):
    if source is not None:
        (tmp_path / "prog.py").write_text(source)
    args = [a.replace("PROG", str(tmp_path / "prog.py")) for a in args]
    r = run(*args, cwd=tmp_path, timeout=60)
    assert r.returncode == code, r.stderr
    for w in words:
        assert w in r.stderr, r.stderr
    if words:
        assert len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert "Traceback" not in r.stderr


def test_headless_is_the_default_without_a_display(tmp_path):
    r = run("run", "--alpha", "--out", tmp_path / "x.png", PROGRAMS / "light.py",
            env=_env(DISPLAY="", WAYLAND_DISPLAY=""))
    assert r.returncode == 0, r.stderr
    assert _load(tmp_path / "x.png").shape == (120, 160, 4)


def test_a_run_always_ends(tmp_path):
    # A display that never returns, a program without glutPostRedisplay and
    # one that loops on glutMainLoopEvent: each ends after its frames, status 0.
    forever = ("from OpenGL.GL import *\nfrom OpenGL.GLUT import *\nn = 0\n"
               "def display():\n    global n\n    while True:\n        n += 1\n"
               "        glClearColor(n / 10, 0, 0, 1)\n        glClear(GL_COLOR_BUFFER_BIT)\n"
               "        glutSwapBuffers()\n"
               "glutInit()\nglutInitDisplayMode(GLUT_DOUBLE)\nglutInitWindowSize(8, 8)\n"
               "glutCreateWindow('f')\nglutDisplayFunc(display)\nglutMainLoop()\n")
    static = ("from OpenGL.GL import *\nfrom OpenGL.GLUT import *\n"
              "def display():\n    glClear(GL_COLOR_BUFFER_BIT)\n    glFlush()\n"
              "glutInit()\nglutInitWindowSize(8, 8)\nglutCreateWindow('s')\n"
              "glutDisplayFunc(display)\nglutMainLoop()\nprint('unreachable')\n")
    own_loop = ("from OpenGL.GL import *\nfrom OpenGL.GLUT import *\n"
                "glutInit()\nglutInitDisplayMode(GLUT_DOUBLE)\nglutInitWindowSize(8, 8)\n"
                "glutCreateWindow('o')\nglutDisplayFunc(lambda: None)\n"
                "while True:\n    glutMainLoopEvent()\n    glClear(GL_COLOR_BUFFER_BIT)\n"
                "    glutSwapBuffers()\n")
    for name, source, frames in (("forever", forever, 3), ("static", static, 5),
                                 ("own_loop", own_loop, 4)):
        script = tmp_path / f"{name}.py"
        script.write_text(source)
        r = run("run", "--headless", "--frames", frames, "--alpha", "--out", tmp_path / (name + "{frame}.png"),
                script, timeout=60)
        assert r.returncode == 0, (name, r.stderr)
        assert "unreachable" not in r.stdout
        written = sorted(tmp_path.glob(f"{name}*.png"))
        assert len(written) == (1 if name == "static" else frames), (name, written)
    # The never-returning display's frames are its first three (ever redder).
    reds = [int(_load(tmp_path / f"forever{i}.png")[0, 0, 0]) for i in range(3)]
    assert reds == sorted(set(reds)) and 20 < reds[0] < 30, reds


def test_seed_and_arguments_reach_the_program(tmp_path):
    script = tmp_path / "seed.py"
    script.write_text("import random, sys\nimport numpy\n"
                      "print(sys.argv, random.random(), numpy.random.rand())\n")
    a = run("run", "--headless", "--seed", 5, script, "-x", "1")
    b = run("run", "--headless", "--seed", 5, script, "-x", "1")
    assert a.returncode == 0 and a.stdout == b.stdout, a.stderr
    assert f"['{script}', '-x', '1']" in a.stdout


def test_console_script_runs_too(tmp_path):
    import shutil
    exe = shutil.which("fixedfunc")
    assert exe is not None, "pip install the project to get the fixedfunc command"
    r = subprocess.run([exe, "run", "--headless", "--out", str(tmp_path / "c.png"),
                        str(PROGRAMS / "light.py")], capture_output=True, text=True,
                       env=_env(DISPLAY=""), timeout=120)
    assert r.returncode == 0, r.stderr
    assert not testing.image_is_blank(_load(tmp_path / "c.png"))


# -- fixedfunc check ---------------------------------------------------------------------
def test_check_lists_missing_names_grouped_by_module(tmp_path):
    (tmp_path / "helpers.py").write_text(
        "from OpenGL.GL import *\n"
        "def upload():\n    glTexStorage3D(0, 1, GL_RGB8, 1, 1, 1)\n"
        "def glMyHelper():\n    pass\n")
    (tmp_path / "prog.py").write_text(
        "from OpenGL.GL import *\nfrom OpenGL.GLU import *\nfrom OpenGL.GLUT import *\n"
        "import OpenGL.GL as gl\nfrom OpenGL import GL\nfrom helpers import *\n"
        "from OpenGL.GL.NV.fence import glGenFencesNV\n"
        "gl.glTexStorage2D(0, 8, GL_RGB, 0)\nGL.glBindVertexArray(0)\n"
        "glBegin(GL_QUADS)\nglEnd()\ngluNurbsCurve(1)\nglutGameModeString('x')\n"
        "glMyHelper()\nglutInit()\n")
    r = run("check", "prog.py", cwd=tmp_path)
    assert r.returncode == 1, r.stderr
    assert r.stdout.splitlines() == [
        "prog.py: fixedfunc lacks 5 names it uses",
        "  OpenGL.GL: glBindVertexArray (prog.py:9), glTexStorage2D (prog.py:8), "
        "glTexStorage3D (helpers.py:3)",
        "  OpenGL.GL.NV.fence: glGenFencesNV (prog.py:7)",
        "  OpenGL.GLUT: glutGameModeString (prog.py:13)",
    ]


def test_check_passes_the_era_programs():
    r = run("check", *sorted(PROGRAMS.glob("*.py")))
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.count("fixedfunc has every GL, GLU and GLUT name it uses") == \
        len(list(PROGRAMS.glob("*.py")))
