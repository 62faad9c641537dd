"""GLUT's geometric objects against the real freeglut 3.4.

The reference is freeglut itself: a subprocess (PyOpenGL on GLX under Xvfb,
a freeglut window, an offscreen framebuffer in it) draws every case with
freeglut and writes what came out to an .npz, in one run:

- Mesa's feedback of freeglut's draw, three times: with texgen putting each
  vertex's object coordinates into its texture coordinates (exact positions),
  with GL_NORMAL_MAP texgen (exact normals, the modelview being the identity)
  and with neither (the teapots' texture coordinates), each time lit, so the
  colors show the normals too.  The same three passes of fixedfunc's calls
  (fixedfunc.glut_shapes run on PyOpenGL, in the same context) must give the
  same buffers to the bit: same primitives, order, vertices, normals.
- The pixels of a lit, perspective render of the case, which fixedfunc's
  render (EGL and OSMesa) must match.
- Client array state after each draw, the arguments PyOpenGL accepts and the
  errors it raises, freeglut's warnings.

Run as a script (``python3 tests/test_glut_shapes.py out.npz``) it is that
reference; the tests start it through the ``xdisplay`` fixture.
"""
import ctypes
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SIZE = 112
PROGRAM = "glut_shapes_reference"

# (id, [(glut function, arguments), ...], compiled into a display list?)
_SHAPES = [
    ("Sphere", [(1.0, 16, 12), (0.9, 7, 5), (1.0, 1, 2), (1.0, 3, 2), (-1.1, 8, 6),
                (1.0, 0, 5), (1.0, 8, 1), (1.0, -2, 2), (1.0, -1, 3)]),
    ("Cone", [(1.0, 1.6, 12, 4), (0.8, 1.2, 5, 3), (1.0, 1.0, 1, 1), (1.0, -1.5, 8, 2),
              (0.0, 0.0, 6, 2), (1.0, 1.0, 8, 0), (1.0, 1.0, 0, 3)]),
    ("Cylinder", [(0.8, 1.5, 12, 3), (0.7, 1.2, 5, 1), (1.0, 1.0, 1, 2), (-0.8, 1.5, 7, 2),
                  (0.8, -1.0, 9, 2), (0.8, 1.5, 0, 3), (0.8, 1.5, 6, 0)]),
    ("Torus", [(0.3, 1.0, 12, 16), (0.25, 0.8, 5, 7), (0.3, 1.0, 2, 2), (-0.3, 1.0, 6, 8),
               (0.4, -0.9, 9, 3), (0.3, 1.0, 1, 8), (0.3, 1.0, 8, 1)]),
    ("Cube", [(1.0,), (1.5,), (-1.2,), (0.0,)]),
    ("Teapot", [(1.0,), (0.6,), (-0.8,)]),
    ("Teacup", [(1.0,), (2.0,)]),
    ("Teaspoon", [(1.0,), (2.5,)]),
    ("Tetrahedron", [()]), ("Octahedron", [()]), ("Dodecahedron", [()]),
    ("Icosahedron", [()]), ("RhombicDodecahedron", [()]),
    ("SierpinskiSponge", [(0, (0.0, 0.0, 0.0), 1.0), (1, (0.1, -0.2, 0.3), 1.5),
                          (3, (0.0, 0.0, 0.0), 1.2), (2, [0.3, 0.1, -0.2], -1.0),
                          (-1, (0.0, 0.0, 0.0), 1.0)]),
]
CASES = [(f"{style}{shape}-{i}", [(f"glut{style}{shape}", args)], False)
         for shape, arg_sets in _SHAPES for style in ("Solid", "Wire")
         for i, args in enumerate(arg_sets)]
# freeglut draws nothing for these (zero or too few slices or stacks, a vertex
# count that comes out 0, a negative sponge level)
EMPTY = {f"{style}{shape}-{i}" for style in ("Solid", "Wire") for shape, indices in
         (("Sphere", (5, 6, 7, 8)), ("Cone", (5, 6)), ("Cylinder", (5, 6)), ("Torus", (5, 6)),
          ("SierpinskiSponge", (4,))) for i in indices}
CASES += [
    ("solid-sphere-empty-strips", [("glutSolidSphere", (1.0, -1, 2))], False),
    ("list-torus-cube", [("glutSolidTorus", (0.25, 0.9, 7, 11)), ("glutWireCube", (1.2,))], True),
    ("list-teapot-sphere", [("glutWireTeapot", (0.7,)), ("glutSolidSphere", (0.5, 9, 7))], True),
    ("several", [("glutWireCone", (0.6, 1.0, 7, 2)), ("glutSolidOctahedron", ()),
                 ("glutWireSierpinskiSponge", (1, (0.0, 0.5, 0.0), 0.8))], False),
]
# glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS, 1): solids draw their normals too
for i, (name, args) in enumerate([("glutSolidSphere", (1.0, 7, 5)), ("glutSolidTeapot", (0.8,)),
                                  ("glutSolidCube", (1.3,)), ("glutWireTorus", (0.3, 1.0, 6, 8)),
                                  ("glutSolidSierpinskiSponge", (1, (0.0, 0.0, 0.0), 1.0))]):
    CASES.append((f"normals-{i}", [("glColor4f", (0.2, 0.7, 0.4, 0.9)),
                                   ("visualize_normals", (1,)), (name, args),
                                   ("visualize_normals", (0,))], i == 1))
# More vertices than a GLushort counts: freeglut warns and its indices wrap.
WRAP_CASE = ("SolidTorus-wrap", [("glutSolidTorus", (0.3, 1.0, 260, 253))], False)
CASES.append(WRAP_CASE)
WRAP_WARNING = "fghGenerateTorus: too many slices or stacks requested, indices will wrap"
# The teapots' normals are made at the first call, at its size: the first
# ones are drawn at these sizes, in both processes, before any case.
TEASET_FIRST = [("glutSolidTeapot", 1.3), ("glutWireTeapot", 0.9), ("glutSolidTeacup", 0.7),
                ("glutWireTeacup", 1.4), ("glutSolidTeaspoon", 1.6), ("glutWireTeaspoon", 0.8)]

# Argument handling: evaluated with PyOpenGL's functions and with fixedfunc's.
ARGUMENTS = [
    "glutSolidSphere(1, 8, 6)", "glutSolidSphere(1.0, 8.0, 6)", "glutSolidSphere(1, True, 6)",
    "glutSolidSphere(np.float32(1), np.int32(8), np.int64(6))",
    "glutSolidSphere(np.array(1.0), np.array(5), np.uint8(4))",
    "glutSolidSphere('1', 8, 6)", "glutSolidSphere(None, 8, 6)", "glutSolidSphere(1, 8)",
    "glutSolidSphere()", "glutSolidSphere(radius=1, slices=8, stacks=6)",
    "glutSolidSphere(1, slices=8, stacks=6)", "glutSolidSphere(1, 8, 6, 99)",
    "glutSolidSphere(1, 8, 6, 1.5)", "glutSolidSphere(1, 8, 6, None, b'x', 's')",
    "glutSolidSphere(1, 8, 6, 2**70)", "glutSolidSphere(1, 2**33 + 5, 6)",
    "glutSolidSphere(1, np.float64(3), 4)", "glutWireSphere(1, 3, 2.5)",
    "glutSolidCube(10**400)", "glutSolidCube(2 + 0j)", "glutSolidCube(np.array([2.0]))",
    "glutSolidCube(fractions.Fraction(1, 2))", "glutSolidCube(decimal.Decimal('0.5'))",
    "glutWireCube()", "glutWireTetrahedron(1)", "glutWireTetrahedron(1.5)",
    "glutWireTetrahedron(x=1)", "glutSolidTorus(0.2, 0.8, 6, 8, 'extra')",
    "glutSolidCone(1, 2, 3.0, 4)", "glutWireCylinder(1, 2, 3)", "glutWireTeapot('big')",
    "glutSolidSierpinskiSponge(1, (0, 0, 0), 1)", "glutSolidSierpinskiSponge(1, [0, 0, 0], 1)",
    "glutSolidSierpinskiSponge(1, np.zeros(3), 1)",
    "glutSolidSierpinskiSponge(1, np.zeros((3, 1)), 1)",
    "glutSolidSierpinskiSponge(1, [[0, 0, 0]], 1)",
    "glutSolidSierpinskiSponge(1, np.zeros(3, np.float32), 1)",
    "glutSolidSierpinskiSponge(1, np.zeros(3, np.int64), 1)",
    "glutSolidSierpinskiSponge(1.0, (0, 0, 0), 1)", "glutSolidSierpinskiSponge(1, (0, 0, 0))",
    "glutSolidSierpinskiSponge(1, (0, 0, 0, 0), 1)",
    "glutSolidSierpinskiSponge(1, [0, 0, 'a'], 1)", "glutSolidSierpinskiSponge(1, [], 1)",
    "glutSolidSierpinskiSponge(1, 5.0, 1)", "glutWireSierpinskiSponge(1, (0, 0, 0), 'x')",
]
# Where freeglut gives up: its message, then exit(1).
FATAL = [
    ("glutWireSphere", (1.0, -1, 2), "Failed to allocate memory in fghSphere"),
    ("glutSolidSphere", (1.0, -1, 4), "Failed to allocate memory in fghGenerateSphere"),
    ("glutSolidCone", (1.0, 1.0, -1, 2), "Failed to allocate memory in fghGenerateCone"),
    ("glutWireCylinder", (1.0, 1.0, -3, 1), "Failed to allocate memory in fghGenerateCylinder"),
]
PASSES = ("position", "normal", "plain")


# -- the state both sides draw in -------------------------------------------------------
def _draw_calls(gl, glut, calls, in_list):
    if in_list:
        gl.glNewList(1, gl.GL_COMPILE)
    for name, args in calls:
        if name.startswith("glut"):
            getattr(glut, name)(*args)
        elif name.startswith("gl"):
            getattr(gl, name)(*args)
        elif hasattr(glut, "visualize_normals"):        # freeglut: the window's option
            glut.visualize_normals(*args)
        else:                                           # fixedfunc.glut_shapes' hook
            glut._visualize_normals = (lambda: True) if args[0] else _no_normals
    if in_list:
        gl.glEndList()
        gl.glCallList(1)


def _no_normals():
    return False


def _lights(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.4, 0.7, 1.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.9, 0.85, 0.7, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.8, 0.55, 0.3, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 24.0)


def pixel_scene(gl, glu, glut, calls, in_list):
    """A lit perspective view; returns the client arrays' enables after the draw."""
    gl.glViewport(0, 0, SIZE, SIZE)
    gl.glClearColor(0.1, 0.12, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(38.0, 1.0, 2.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -7.5)
    gl.glRotatef(28.0, 1.0, 0.0, 0.0)
    gl.glRotatef(-35.0, 0.0, 1.0, 0.0)
    _lights(gl)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)      # freeglut leaves it off, if it draws
    _draw_calls(gl, glut, calls, in_list)
    enables = [bool(gl.glIsEnabled(cap)) for cap in
               (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_TEXTURE_COORD_ARRAY)]
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glFinish()
    return enables


def _feedback_state(gl, which):
    gl.glViewport(0, 0, SIZE, SIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-4.0, 4.0, -4.0, 4.0, -4.0, 4.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glDisable(gl.GL_DEPTH_TEST)
    _lights(gl)
    gens = (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R, gl.GL_TEXTURE_GEN_Q)
    for cap in gens:
        gl.glDisable(cap)
    coords = (gl.GL_S, gl.GL_T, gl.GL_R, gl.GL_Q)
    if which == "position":
        for i, (coord, cap) in enumerate(zip(coords, gens)):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
            gl.glTexGenfv(coord, gl.GL_OBJECT_PLANE, [float(i == k) for k in range(4)])
            gl.glEnable(cap)
    elif which == "normal":
        for coord, cap in zip(coords[:3], gens[:3]):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_NORMAL_MAP)
            gl.glEnable(cap)


# -- the reference process ----------------------------------------------------------------
def _outcome(expression, namespace):
    try:
        eval(expression, namespace)  # noqa: S307 - the fixed expressions above
    except Exception as exc:
        return f"{type(exc).__name__}: {exc}"
    return "ok"


def _reference(out_path):
    """Draw every case with freeglut (and fixedfunc's calls on PyOpenGL for
    the feedback); write the results to ``out_path``."""
    import decimal
    import fractions

    os.environ["PYOPENGL_PLATFORM"] = "glx"
    sys.path.insert(0, str(ROOT))
    import fixedfunc.testing  # noqa: F401 - before OpenGL
    from OpenGL import GL, GLU, GLUT
    from OpenGL.raw.GL.VERSION.GL_1_0 import glFeedbackBuffer, glRenderMode
    from fixedfunc import glut_shapes as ours

    GLUT.glutInit([PROGRAM])
    GLUT.glutInitDisplayMode(GLUT.GLUT_RGBA | GLUT.GLUT_DEPTH)
    GLUT.glutInitWindowSize(SIZE, SIZE)
    GLUT.glutCreateWindow(b"glut shapes")
    # freeglut draws into its window, which Mesa stores first row at the top
    # (as fixedfunc stores its frame): interpolation rounds the same way.
    # A white texture, so that Mesa's feedback carries texture coordinates.
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 1, 1, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    b"\xff\xff\xff\xff")
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)

    # freeglut's own functions; the teacup and teaspoon PyOpenGL does not wrap.
    freeglut = type("freeglut", (), {})()
    library = ctypes.CDLL(GLUT.platform.PLATFORM.GLUT._name)
    for name in ours.__all__:
        function = getattr(GLUT, name, None)
        if function is None:
            function = getattr(library, name)
            function.argtypes, function.restype = [ctypes.c_double], None
        setattr(freeglut, name, function)
    freeglut.visualize_normals = lambda on: GLUT.glutSetOption(
        0x0205, on)                     # GLUT_GEOMETRY_VISUALIZE_NORMALS (freeglut_ext.h)
    ours._gl = GL           # fixedfunc's calls, made on Mesa

    buffer = np.zeros(1 << 21, np.float32)
    pointer = buffer.ctypes.data_as(ctypes.POINTER(ctypes.c_float))

    def feedback(glut, calls, in_list, which):
        GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
        GL.glEnable(GL.GL_TEXTURE_2D)
        _feedback_state(GL, which)
        glFeedbackBuffer(len(buffer), GL.GL_4D_COLOR_TEXTURE, pointer)
        glRenderMode(GL.GL_FEEDBACK)
        _draw_calls(GL, glut, calls, in_list)
        count = glRenderMode(GL.GL_RENDER)
        GL.glDisable(GL.GL_TEXTURE_2D)
        if count < 0:
            raise RuntimeError("the feedback buffer overflowed")
        return buffer[:count].copy()

    out = {}
    for name, size in TEASET_FIRST:
        for glut in (freeglut, ours):
            pixel_scene(GL, GLU, glut, [(name, (size,))], False)
    for case, calls, in_list in CASES:
        out[f"{case}/enables"] = np.array(pixel_scene(GL, GLU, freeglut, calls, in_list))
        data = GL.glReadPixels(0, 0, SIZE, SIZE, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        out[f"{case}/pixels"] = np.frombuffer(data, np.uint8).reshape(SIZE, SIZE, 4)[::-1]
        if in_list or case == WRAP_CASE[0]:
            # Mesa 22.3 crashes calling a list of line loops with normals in
            # feedback mode; the wrap case is too big for the buffer: pixels only.
            continue
        for which in PASSES:
            out[f"{case}/{which}/freeglut"] = feedback(freeglut, calls, in_list, which)
            out[f"{case}/{which}/fixedfunc"] = feedback(ours, calls, in_list, which)
    for side, glut in (("freeglut", freeglut), ("fixedfunc", ours)):
        namespace = {name: getattr(glut, name) for name in ours.__all__}
        namespace.update(np=np, fractions=fractions, decimal=decimal)
        out[f"arguments/{side}"] = np.array([_outcome(e, namespace) for e in ARGUMENTS])
    np.savez(out_path, **out)


def _run_reference(xdisplay, args, timeout):
    env = dict(os.environ, PYOPENGL_PLATFORM="glx", DISPLAY=xdisplay,
               PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]))
    env.pop("EGL_PLATFORM", None)
    return subprocess.run([sys.executable, *args], env=env, capture_output=True, text=True,
                          timeout=timeout, cwd=str(ROOT))


@pytest.fixture(scope="module")
def reference(xdisplay, tmp_path_factory):
    path = tmp_path_factory.mktemp("glut_shapes") / "freeglut.npz"
    run = _run_reference(xdisplay, [__file__, str(path)], timeout=300)
    if run.returncode != 0:
        pytest.fail(f"the freeglut reference failed ({run.returncode}): {run.stderr[-2000:]}")
    with np.load(path) as data:
        results = dict(data)
    results["stderr"] = run.stderr
    return results


@pytest.fixture(scope="module")
def shapes():
    """fixedfunc.glut_shapes as a fresh freeglut process has it, after the
    teapots' first calls the reference made (which fix their normals)."""
    from fixedfunc import glut_shapes
    glut_shapes._reset()
    for name, size in TEASET_FIRST:
        kind = name.replace("glutSolid", "").replace("glutWire", "").lower()
        glut_shapes._teaset(kind, glut_shapes._FLOAT_BITS.pack(size), "Wire" in name)
    # the module's own hooks, whether or not fixedfunc.glut (imported by other
    # tests) has connected its own (tests/test_glut_hooks.py tests those)
    hooks = ("_error", "_warning", "_program_name", "_visualize_normals", "_check_init")
    saved = {hook: getattr(glut_shapes, hook) for hook in hooks}
    glut_shapes._error, glut_shapes._warning = glut_shapes._default_error, glut_shapes._say
    glut_shapes._visualize_normals, glut_shapes._check_init = _no_normals, None
    glut_shapes._program_name = PROGRAM
    yield glut_shapes
    for hook, value in saved.items():
        setattr(glut_shapes, hook, value)


# -- the tests ------------------------------------------------------------------------
def test_exports_exactly_the_glut_objects():
    from fixedfunc import glut_shapes
    expected = {f"glut{style}{shape}" for style in ("Solid", "Wire") for shape, _ in _SHAPES}
    assert set(glut_shapes.__all__) == expected and len(glut_shapes.__all__) == len(expected)
    assert all(callable(getattr(glut_shapes, name)) for name in expected)


def test_tables_are_rounded_as_a_c_compiler_rounds_float_literals():
    """The tables hold freeglut's decimal literals; the module reads each as
    a double and rounds that to a float.  A C compiler rounds the decimal to
    float directly: the two agree unless the double lands on a midpoint."""
    from fractions import Fraction
    from fixedfunc import glut_shapes
    for name, text in vars(glut_shapes).items():
        if not (name.startswith("_") and name.isupper() and isinstance(text, str)):
            continue
        for token in text.split():
            got = np.float32(float(token))
            exact = Fraction(token)
            up = np.nextafter(got, np.float32(np.inf))
            down = np.nextafter(got, np.float32(-np.inf))
            error = abs(Fraction(float(got)) - exact)
            assert error <= abs(Fraction(float(up)) - exact), (name, token)
            assert error <= abs(Fraction(float(down)) - exact), (name, token)
            assert np.signbit(got) == token.startswith("-"), (name, token)


FEEDBACK_CASES = [c for c in CASES if c is not WRAP_CASE and not c[2]]


@pytest.mark.parametrize("case", FEEDBACK_CASES, ids=[c[0] for c in FEEDBACK_CASES])
def test_feedback_vertex_for_vertex(reference, case):
    """freeglut's and fixedfunc's calls give Mesa the same primitives: the
    feedback buffers are equal to the bit (positions, normals, lit colors,
    texture coordinates, primitive tokens and order)."""
    name = case[0]
    for which in PASSES:
        expected = reference[f"{name}/{which}/freeglut"]
        actual = reference[f"{name}/{which}/fixedfunc"]
        assert len(expected) == len(actual), (which, len(expected), len(actual))
        same = (expected == actual) | (np.isnan(expected) & np.isnan(actual))
        if not same.all():
            first = int(np.argmin(same))
            pytest.fail(f"{which} pass: first difference at float {first} of {len(expected)}: "
                        f"freeglut {expected[max(first - 4, 0):first + 4]}, "
                        f"fixedfunc {actual[max(first - 4, 0):first + 4]}")
    drawn = len(reference[f"{name}/position/freeglut"]) > 0
    assert drawn == (name not in EMPTY and name != "solid-sphere-empty-strips")


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_pixels_match_freeglut(reference, shapes, backend, case):
    """fixedfunc's render of the case is freeglut's render on Mesa."""
    from fixedfunc import gl, glu, testing
    from fixedfunc.context import Context
    name, calls, in_list = case
    ctx = Context(SIZE, SIZE, backend=backend)
    try:
        with ctx:
            enables = pixel_scene(gl, glu, shapes, calls, in_list)
            actual = ctx.read_array()
    finally:
        ctx.release()
    assert enables == list(reference[f"{name}/enables"])
    expected = reference[f"{name}/pixels"]
    # The geometry is freeglut's to the bit (test_feedback_vertex_for_vertex),
    # and the lighting Mesa's: every case is exact (issue 14's measurement).
    blank = testing.image_is_blank(expected)
    testing.assert_images_match(expected, actual, f"glut-{name}-{backend}", allow_blank=blank)


def test_index_wrap_warns_as_freeglut(reference, shapes, capsys):
    assert f"freeglut ({PROGRAM}): {WRAP_WARNING}" in reference["stderr"].splitlines()
    from fixedfunc import testing
    capsys.readouterr()

    def draw_twice(gl, glu):            # freeglut builds the arrays, and warns, each call
        shapes.glutSolidTorus(0.3, 1.0, 260, 253)
        shapes.glutSolidTorus(0.3, 1.0, 260, 253)
    testing.run_fixedfunc(draw_twice)
    assert capsys.readouterr().err.splitlines() == [f"freeglut ({PROGRAM}): {WRAP_WARNING}"] * 2


def test_arguments_like_pyopengl(reference):
    """Every argument form PyOpenGL's functions accept or reject, with the
    same exception and message."""
    expected, actual = reference["arguments/freeglut"], reference["arguments/fixedfunc"]
    mismatches = [(e, want, got) for e, want, got in zip(ARGUMENTS, expected, actual)
                  if want != got]
    assert not mismatches, mismatches
    assert sum(1 for o in expected if o == "ok") >= 10
    assert sum(1 for o in expected if o != "ok") >= 10


_FATAL_SCRIPT = """
import os, sys
os.environ["PYOPENGL_PLATFORM"] = "glx"
import fixedfunc.testing
from OpenGL import GLUT
GLUT.glutInit([%r])
GLUT.glutCreateWindow(b"fatal")
getattr(GLUT, sys.argv[1])(*eval(sys.argv[2]))
print("returned")
"""


@pytest.mark.parametrize("name,args,message", FATAL, ids=[f"{n}{a}" for n, a, _ in FATAL])
def test_fatal_arguments_exit_as_freeglut(xdisplay, shapes, capsys, name, args, message):
    run = _run_reference(xdisplay, ["-c", _FATAL_SCRIPT % PROGRAM, name, repr(args)], 60)
    assert (run.returncode, run.stdout) == (1, "")
    assert run.stderr.splitlines()[-1] == f"freeglut ({PROGRAM}): {message}"
    from fixedfunc import testing
    with pytest.raises(SystemExit) as exit_:
        testing.run_fixedfunc(lambda gl, glu: getattr(shapes, name)(*args))
    assert exit_.value.code == 1
    assert capsys.readouterr().err.splitlines() == [f"freeglut ({PROGRAM}): {message}"]


_NO_INIT_SCRIPT = """
import os
os.environ["PYOPENGL_PLATFORM"] = "glx"
import fixedfunc.testing
from OpenGL import GLUT
try:
    GLUT.glutWireCone(1.0, 1.0, 2.5, 3)
except Exception as exc:
    print(type(exc).__name__, exc)
GLUT.glutWireCone(1.0, 1.0, 3, 3)
print("returned")
"""


def test_without_glutinit_the_hook_runs_after_the_arguments(xdisplay, shapes, capsys):
    """freeglut converts the arguments (ctypes), then exits when glutInit was
    not called; fixedfunc.glut's ``_check_init`` hook runs at that point."""
    run = _run_reference(xdisplay, ["-c", _NO_INIT_SCRIPT], 60)
    message = " ERROR:  Function <glutWireCone> called without first calling 'glutInit'."
    assert run.returncode == 1
    assert run.stdout == "ArgumentError argument 3: TypeError: wrong type\n"
    assert run.stderr.splitlines()[-1] == f"freeglut {message}"

    def check_init(name):     # what fixedfunc.glut does before glutInit
        shapes._error(" ERROR:  Function <%s> called without first calling 'glutInit'.", name)
    name, shapes._program_name, shapes._check_init = shapes._program_name, None, check_init
    try:
        with pytest.raises(ctypes.ArgumentError, match="argument 3: TypeError: wrong type"):
            shapes.glutWireCone(1.0, 1.0, 2.5, 3)
        with pytest.raises(SystemExit):
            shapes.glutWireCone(1.0, 1.0, 3, 3)
    finally:
        shapes._program_name, shapes._check_init = name, None
    assert capsys.readouterr().err.splitlines() == [f"freeglut {message}"]


def test_repeated_calls_reuse_the_cached_arrays(shapes):
    from fixedfunc import testing

    shapes._cache.clear()

    def draw(gl, glu):
        shapes.glutSolidSphere(1.0, 9, 7)
        first = dict(shapes._cache)
        shapes.glutSolidSphere(1, 9, 7)
        shapes.glutSolidSphere(np.float32(1.0), np.int64(9), 7)
        return first, dict(shapes._cache)
    first, after = testing.run_fixedfunc(draw)
    assert len(first) == 1 and first == after


if __name__ == "__main__":
    _reference(sys.argv[1])
