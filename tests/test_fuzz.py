"""Random legacy GL programs give what Mesa gives (issue [4]), and the
fuzzer that checks it can tell when they do not.

The seeded runs use fixedfunc/fuzz.py: each program runs on Mesa and on a
fixedfunc backend in worker processes; per-call errors, query results, the
final state and the pixels must agree.  A divergence fails the test with the
shrunk, standalone repro of every failing seed.  ``python3 tools/fuzz.py``
runs the same fuzzer for longer.
"""
import pickle
import subprocess
import sys
import time
from pathlib import Path

import pytest

from fixedfunc import fuzz

ROOT = Path(__file__).resolve().parent.parent
# Fixed seeds: checking on (per-call errors, PyOpenGL's timing) and off
# (glGetError at each group's end).  Together about 35 s on 2 cores.  Most
# draw some of issue 11's state too (fog, clip planes, per-fragment
# operations, rasterization, pixel rectangles); the 6000s were picked for
# drawing many of its parts at once.
SEEDS = {"on": list(range(0, 60)) + [6006, 6032, 6078, 6090],
         "off": list(range(1000, 1025)) + [6106, 6117, 6135]}
# Pixels must be identical.  (They used to differ by 1/255 for two causes
# that turned out to be one: Mesa's reference draws into a pbuffer, which it
# stores first row at the top, and llvmpipe's interpolation rounds
# differently that way up; fixedfunc now stores its frame the same way.)
PIXEL_THRESHOLD = 0
SHRINK_SECONDS = 60  # per test, for all its failing seeds together
# In-suite seeds whose divergence is open, with what is known of it.  They
# are left out of the run above and pinned below: each must still diverge,
# so the entry goes (and the seed comes back) when it is fixed.
OPEN = {}


@pytest.fixture(scope="module")
def fuzzer():
    with fuzz.Fuzzer(("egl", "osmesa"), pixel_threshold=PIXEL_THRESHOLD) as fz:
        yield fz


@pytest.mark.parametrize("checking", sorted(SEEDS))
@pytest.mark.parametrize("backend", ["egl", "osmesa"])
def test_random_programs_match_mesa(fuzzer, backend, checking):
    failures = []
    deadline = time.monotonic() + SHRINK_SECONDS
    for seed in SEEDS[checking]:
        if (checking, seed) in OPEN:
            continue
        program = fuzz.generate(seed)
        divs = fuzzer.divergences(program, checking, (backend,)).get(backend)
        if not divs:
            continue
        f = fuzz.Finding(seed, backend, checking, program, divs, fuzz.known_deviations(program))
        if time.monotonic() < deadline:
            f.shrunk, f.shrunk_divergences = fuzzer.shrink(program, divs[0].kind, backend, checking,
                                                           deadline=deadline, max_runs=300)
            f.known = fuzz.known_deviations(f.shrunk)
        failures.append(f)
    if failures:
        summary = ", ".join(f"{f.seed} ({fuzz.kind_name(f.primary.kind)})" for f in failures)
        pytest.fail(f"{len(failures)} of {len(SEEDS[checking])} seeds diverge from Mesa on "
                    f"{backend}, checking {checking}: {summary}\n\n"
                    + "\n\n".join(fuzz.describe(f) for f in failures), pytrace=False)


@pytest.mark.parametrize("checking,seed", sorted(OPEN))
def test_open_divergences_are_still_open(fuzzer, checking, seed):
    """An open divergence that no longer diverges: take it out of OPEN."""
    divs = fuzzer.divergences(fuzz.generate(seed), checking, ("egl",)).get("egl")
    assert divs, f"seed {seed} (checking {checking}) matches Mesa now: remove it from OPEN"


# -- the fuzzer itself ----------------------------------------------------------
CLEAN = [[("glColor3f", (1.0, 0.5, 0.25)), ("glBegin", ("GL_TRIANGLES",)),
          ("glVertex2f", (-0.61, -0.53)), ("glVertex2f", (0.57, -0.49)), ("glVertex2f", (0.03, 0.71)),
          ("glEnd", ())],
         [("glGetFloatv", ("GL_CURRENT_COLOR",)), ("glIsEnabled", ("GL_LIGHTING",))]]


def test_detects_a_different_program(fuzzer):
    """Mesa running one program and fixedfunc another must diverge, in the
    pixels, the state and the queries (a comparison that cannot fail would
    prove nothing)."""
    other = [[("glColor3f", (0.0, 0.5, 0.25))] + CLEAN[0][1:], CLEAN[1]]
    mesa = fuzzer.workers["mesa"].run(CLEAN)
    ff = fuzzer.workers["egl"].run(other)
    kinds = {d.kind for d in fuzz.compare(CLEAN, mesa, ff)}
    assert ("pixels",) in kinds
    assert ("state", "glGetFloatv(GL_CURRENT_COLOR)") in kinds
    assert ("query", "glGetFloatv", "GL_CURRENT_COLOR") in kinds
    # ...and the same program does not
    assert fuzz.compare(CLEAN, mesa, fuzzer.workers["egl"].run(CLEAN)) == []


def test_detects_error_timing_and_exceptions(fuzzer):
    program = [[("glPopMatrix", ())], [("glEnable", ("GL_DEPTH_TEST",))]]
    mesa = fuzzer.workers["mesa"].run(program)
    assert mesa["calls"][0] == [("err", 0x0504)]
    ff = fuzzer.workers["egl"].run([[("glPushMatrix", ())], program[1]])
    [d] = [d for d in fuzz.compare(program, mesa, ff) if d.kind[0] == "error"]
    assert d.kind == ("error", "glPopMatrix", 0x0504, 0) and d.where.startswith("group 0, call 0")
    # A Python exception on one side is a divergence too.
    bad = [[("glVertexPointer", (3, "GL_FLOAT", 0, ("np", "f4", [2, 3], [0.0] * 6))),
            ("glEnableClientState", ("GL_VERTEX_ARRAY",)), ("glDrawArrays", ("GL_POINTS", 0, 5))]]
    assert "arrays" in fuzz.problems(bad)  # the generator never reads out of bounds
    ff = fuzzer.workers["egl"].run(bad)
    assert ff["calls"][0][2][:2] == ("exc", "IndexError")
    divs = fuzz.compare(bad, {**ff, "calls": [[("ok", None)] * 3]}, ff)
    assert divs[0].kind == ("exception", "glDrawArrays", "fixedfunc", "IndexError")


def test_checking_off_compares_group_errors(fuzzer):
    program = [[("glEnable", (fuzz.BAD,)), ("glPopMatrix", ())], [("glGetError", ())]]
    mesa = fuzzer.workers["mesa"].run(program, "off")
    ff = fuzzer.workers["egl"].run(program, "off")
    assert mesa["group_errors"] == [0x0500, 0] == ff["group_errors"]
    assert ff["calls"][0] == [("ok", None), ("ok", None)]  # nothing raised
    assert fuzz.compare(program, mesa, ff, "off") == []
    ff = fuzzer.workers["egl"].run([[("glPopMatrix", ())], program[1]], "off")
    assert [d.kind for d in fuzz.compare(program, mesa, ff, "off")][0] == ("group_error", 0x0500, 0x0504)


def test_shrinker_reduces_a_planted_divergence():
    """fixedfunc runs glPointSize(2) where the program says glPointSize(3):
    the shrinker must find that one call in a big random program."""
    planted = ("glPointSize", (3.0,))

    def mutate(program):
        return [[("glPointSize", (2.0,)) if c == planted else c for c in g] for g in program]

    program = fuzz.generate(7, groups=12, avoid=fuzz.FEATURES)
    program.insert(len(program) // 2, [planted])
    with fuzz.Fuzzer(("egl",), mutate=mutate) as fz:
        divs = fz.divergences(program)["egl"]
        kind = ("state", "glGetFloatv(GL_POINT_SIZE)")
        assert kind in [d.kind for d in divs]
        shrunk, shrunk_divs = fz.shrink(program, kind, "egl", anywhere=True)
    assert [c for g in shrunk for c in g] == [planted]
    assert shrunk_divs[0].kind == kind
    script = fuzz.repro(shrunk, shrunk_divs, "egl")
    assert "gl.glPointSize(3.0)" in script and "GL_POINT_SIZE" in script


def test_repro_script_runs_on_both_sides(tmp_path):
    script = tmp_path / "repro.py"
    script.write_text(fuzz.repro(CLEAN, title="clean"))
    out = subprocess.run([sys.executable, str(script), "egl"], capture_output=True, text=True,
                         cwd=ROOT, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip().splitlines()[-1] == "no divergence"


def test_a_worker_that_dies_is_restarted(fuzzer):
    worker = fuzzer.workers["egl"]
    worker.run(CLEAN)
    worker.proc.kill()
    worker.proc.join()
    before = worker.restarts
    res = worker.run(CLEAN)
    assert "calls" in res and worker.restarts == before + 1
    # a worker that dies during a program is reported as a crash
    worker.send(CLEAN, "on")
    worker.proc.kill()
    assert "crash" in worker.receive()


def test_programs_are_plain_data():
    for seed in range(20):
        program = fuzz.generate(seed)
        assert pickle.loads(pickle.dumps(program)) == program
        assert eval(repr(program)) == program  # noqa: S307 - our own data


def test_generator_steers_around_known_deviations():
    for seed in range(300):
        program = fuzz.generate(seed)
        assert fuzz.known_deviations(program) == [], seed
        assert fuzz.problems(program) == set(), seed


def _LIST(calls):
    return [("glNewList", (1, "GL_COMPILE"))] + calls + [("glEndList", ()), ("glCallList", (1,))]


_QUAD_A = [("glVertex3f", v) for v in ((-0.18, 0.02, -0.16), (0.47, -0.07, -0.16),
                                        (0.45, -0.56, -0.16), (-0.15, 0.08, -0.33))]
_QUAD_B = [("glVertex3f", v) for v in ((0.8, 0.29, -0.09), (0.37, -0.37, -0.09),
                                        (-0.12, -0.13, -0.09), (-0.14, 0.38, -0.09))]

_INT_VERTICES = [0, 0, 1, 1, 0, 0, 0, 0, 1, 0, -1, 1, -1, 1, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1, 0,
                 1, 1, 0, 1, 0, -1, 0, 0, 1, 0]

# One program per KNOWN entry that shows it: the predicates must fire there.
_BITMAPS = [("glEnable", ("GL_STENCIL_TEST",)), ("glStencilOp", ("GL_KEEP", "GL_KEEP", "GL_INVERT")),
            ("glPixelStorei", ("GL_UNPACK_ALIGNMENT", 1)), ("glRasterPos2f", (-0.2, -0.2)),
            ("glBitmap", (8, 4, 0, 0, 3.0, 1.0, ("np", "u1", [4], [0xFF] * 4))),
            ("glBitmap", (8, 4, 0, 0, 0, 0, ("np", "u1", [4], [0xFF] * 4)))]
_COPY_DEPTH = [("glColor3f", (0.8, 0.6, 0.4)), ("glRasterPos2f", (-0.5, -0.5)),
               ("glColor3f", (0.2, 0.4, 0.6)), ("glCopyPixels", (0, 0, 4, 4, "GL_DEPTH"))]
# (fuzz seed 3's evaluator groups, shrunk: a normal map evaluated between
# glBegin and glEnd with the normal set before glBegin; a 5x1 rational map
# under GL_AUTO_NORMAL)
_EVAL_STALE = [("glEnable", ("GL_MAP1_VERTEX_3",)), ("glEnable", ("GL_MAP1_NORMAL",)),
               ("glColor4f", (0.0, 1.0, 0.0, 1.0)), ("glNormal3f", (0.0, 0.0, 1.0)),
               ("glBegin", ("GL_POLYGON",)), ("glEvalPoint1", (0,)), ("glEnd", ()),
               ("glDisable", ("GL_MAP1_NORMAL",))]
_FLAT_POINTS = [0.022, 0.951, 0.387, 1.18, 0.393, -0.169, -0.27, 0.73, -0.034, 0.044, -0.063,
                1.02, 0.584, 1.001, 0.15, 1.49, 0.252, -0.587, -0.407, 0.9]
_EVAL_FLAT = [("glMap2f", ("GL_MAP2_VERTEX_4", 0.11, 0.75, -0.23, 1.81,
                           ("np", "f4", [5, 1, 4], _FLAT_POINTS))),
              ("glEnable", ("GL_MAP2_VERTEX_4",)), ("glEnable", ("GL_AUTO_NORMAL",)),
              ("glMapGrid2f", (3, -0.05, 0.93, 5, -0.27, 1.01)),
              ("glEvalMesh2", ("GL_POINT", 2, 2, 1, 5)), ("glNormal3f", (0.0, 0.0, 1.0))]
# (fuzz seeds 192, 7000, 8002: a secondary color set per vertex, then a
# glWindowPos and a glBitmap under GL_COLOR_SUM; seed 8032: the same lit)
_BITMAP_BITS = ("np", "u1", [16], [0xFF] * 16)
_SUM_BITMAP = [("glEnable", ("GL_COLOR_SUM",)), ("glColor3f", (0.2, 0.1, 0.4)),
               ("glBegin", ("GL_LINE_STRIP",)), ("glSecondaryColor3f", (0.0, 0.3, 0.2)),
               ("glVertex3f", (-0.5, -0.5, 0.0)), ("glVertex3f", (0.5, 0.2, 0.0)), ("glEnd", ()),
               ("glWindowPos2f", (5.0, 5.0)), ("glBitmap", (8, 4, 0, 0, 0, 0, _BITMAP_BITS))]
_LIT_SUM_BITMAP = [("glEnable", ("GL_LIGHTING",)), ("glEnable", ("GL_COLOR_SUM",)),
                   ("glSecondaryColor3b", (68, 64, 44)), ("glColor4f", (0.201, 0.13, 0.756, 0.459)),
                   ("glWindowPos3f", (6.3, 33.6, 0.969)),
                   ("glBitmap", (8, 4, 0, 0, 0, 0, _BITMAP_BITS))]
# (fuzz seed 282, shrunk: a raster position lit by a positional light under a
# modelview that moves it, here gluPerspective and gluLookAt)
_LIT_RASTER = [("gluPerspective", (45.0, 1.0, 0.0, 10.0)),
               ("gluLookAt", (0.0, 1.0, 3.0, 0, 0, 0, 0, 1, 0)), ("glEnable", ("GL_LIGHTING",)),
               ("glEnable", ("GL_LIGHT0",)),
               ("glLightfv", ("GL_LIGHT0", "GL_POSITION", [1.6, 0.3, 1.2, 1.0])),
               ("glRasterPos4f", (0.0, -1.0, 0.0, 1.0))]
KNOWN_EXAMPLES = {
    # (fuzz seed 9139: a smooth point drawn in a pushed GL_ENABLE_BIT, then
    # a quad with GL_POLYGON_OFFSET_FILL: Mesa's depth has no offset)
    "smooth_draw_loses_offset": [[
        ("glPushAttrib", (8478,)), ("glEnable", ("GL_POINT_SMOOTH",)),
        ("glBegin", ("GL_POINTS",)), ("glVertex3f", (0.0, 1.0, 0.0)), ("glEnd", ()),
        ("glPopAttrib", ()), ("glEnable", ("GL_DEPTH_TEST",)),
        ("glEnable", ("GL_POLYGON_OFFSET_FILL",)), ("glBegin", ("GL_QUADS",)),
        ("glVertex3f", (0.0, 0.0, 0.0)), ("glVertex3f", (0.0, 1.0, 0.0)),
        ("glVertex3f", (0.0, 0.1, 0.0)), ("glVertex3f", (0.2, 0.0, 0.0)), ("glEnd", ())]],
    "bitmap_cache": [_BITMAPS],
    "copy_depth_color": [_COPY_DEPTH],
    # (fuzz seed 35: unit 1's rotation stops applying after a draw and a
    # rotation of unit 0's texture matrix)
    "texture_matrix_other_unit": [[
        ("glBindTexture", ("GL_TEXTURE_2D", 1)),
        ("glTexImage2D", ("GL_TEXTURE_2D", 0, "GL_LUMINANCE8", 1, 2, 0, "GL_LUMINANCE_ALPHA",
                          "GL_UNSIGNED_BYTE", ("np", "uint8", [6], [60, 19, 218, 18, 240, 199]))),
        ("glTexImage2D", ("GL_TEXTURE_2D", 1, "GL_LUMINANCE8", 1, 1, 0, "GL_LUMINANCE_ALPHA",
                          "GL_UNSIGNED_BYTE", ("np", "uint8", [2], [208, 184]))),
        ("glActiveTexture", ("GL_TEXTURE1",)), ("glBindTexture", ("GL_TEXTURE_2D", 1)),
        ("glEnable", ("GL_TEXTURE_2D",)), ("glMatrixMode", ("GL_TEXTURE",)),
        ("glRotatef", (68.4, 0, 0, 1)), ("glActiveTexture", ("GL_TEXTURE0",)),
        ("glBegin", ("GL_POLYGON",)), ("glMultiTexCoord2f", ("GL_TEXTURE1", 0.512, -0.306)),
        ("glEnd", ()), ("glRotatef", (10.6, 0, 0, 1)),
        ("glBegin", ("GL_POINTS",)), ("glVertex3f", (0.45, 0.65, -0.141)),
        ("glColor3dv", ([0.148, 0.475, 0.556],)), ("glVertex2d", (-0.031, -0.819)),
        ("glEnd", ())]],
    "adjacency_modes": [[("glBegin", (10,)), ("glEnd", ())]],
    "color_material_back": [[("glColorMaterial", ("GL_BACK", "GL_DIFFUSE")), ("glColor3f", (1, 0, 0))]],
    "pop_enable_lights": [[("glPushAttrib", (0x2000,)), ("glEnable", ("GL_LIGHT1",)), ("glPopAttrib", ())]],
    "negative_stride": [[("glVertexPointer", (3, "GL_FLOAT", -4, ("np", "f4", [3], [0, 0, 0])))]],
    "list_new_attribute_mid_strip": [[
        ("glNewList", (1, "GL_COMPILE")), ("glBegin", ("GL_TRIANGLE_STRIP",)),
        ("glVertex2f", (0, 0)), ("glColor3f", (1, 0, 0)), ("glVertex2f", (1, 0)),
        ("glVertex2f", (0, 1)), ("glEnd", ()), ("glEndList", ())]],
    "glu_uninitialized_normals": [[("gluQuadricDrawStyle", (("Q", 0), "GLU_SILHOUETTE")),
                                   ("gluSphere", (("Q", 0), 0.5, 8, 4))]],
    "pop_lighting_materials": [[("glPushAttrib", (0x40,)),
                                ("glMaterialfv", ("GL_FRONT", "GL_DIFFUSE", [1, 0, 0, 1])),
                                ("glPopAttrib", ())]],
    "color3_after_color4": [[("glColor4f", (1, 0, 0, 0.5)), ("glColor3f", (0, 1, 0))]],
    "list_current_values": [[
        ("glNewList", (1, "GL_COMPILE")), ("glBegin", ("GL_POINTS",)), ("glColor3f", (1, 0, 0)),
        ("glVertex2f", (0, 0)), ("glEnd", ()), ("glEndList", ()), ("glCallList", (1,))]],
    "materialf_vector_pname": [[("glMaterialf", ("GL_FRONT", "GL_DIFFUSE", 0.5))]],
    "cae_format_upgrade": [[
        ("glNewList", (1, "GL_COMPILE_AND_EXECUTE")), ("glBegin", ("GL_LINES",)),
        ("glVertex2f", (0, 0)), ("glNormal3f", (0, 1, 0)), ("glVertex2f", (1, 0)), ("glEnd", ()),
        ("glShadeModel", ("GL_FLAT",)), ("glEndList", ())]],
    "list_vertex_size_upgrade": [[
        ("glNewList", (1, "GL_COMPILE")), ("glBegin", ("GL_LINES",)), ("glVertex2f", (0, 0)),
        ("glVertex4f", (1, 0, 0, 1)), ("glEnd", ()), ("glEndList", ())]],
    "dangling_attribute": [[("glBegin", ("GL_LINE_LOOP",)), ("glVertex2f", (0, 0)),
                            ("glVertex2f", (0.5, 0)), ("glVertex2f", (0, 0.5)),
                            ("glMaterialf", ("GL_FRONT_AND_BACK", "GL_SHININESS", 5.0)), ("glEnd", ())]],
    "color_material_mode_change": [[("glEnable", ("GL_COLOR_MATERIAL",)),
                                    ("glColor3f", (1, 0, 0)),
                                    ("glColorMaterial", ("GL_FRONT", "GL_DIFFUSE"))]],
    "list_new_normal_via_glu": [[
        ("glNewList", (1, "GL_COMPILE")), ("gluQuadricNormals", (("Q", 0), "GLU_NONE")),
        ("gluSphere", (("Q", 0), 0.5, 8, 4)), ("gluSphere", (("Q", 1), 0.3, 6, 4)),
        ("glEndList", ())]],
    "line_loop_material": [[("glBegin", ("GL_LINE_LOOP",)), ("glVertex2f", (0, 0)),
                            ("glVertex2f", (0.5, 0)), ("glVertex2f", (0, 0.5)),
                            ("glMaterialfv", ("GL_FRONT", "GL_AMBIENT", [1, 0, 0, 1])),
                            ("glVertex2f", (-0.5, 0)), ("glEnd", ())]],
    "line_loop_vertex_upgrade": [[
        ("glBegin", ("GL_LINE_LOOP",)), ("glVertex2f", (0.64, 0.4)), ("glVertex2f", (0.7, -0.16)),
        ("glVertex2f", (0.72, 0.56)), ("glColor3f", (0.4, 0.9, 0.1)),
        ("glVertex3f", (-0.66, 0.26, -0.35)), ("glEnd", ())]],
    "llvmpipe_nine_vertex_triangles": [[
        ("glBegin", ("GL_TRIANGLES",)), ("glVertex2f", (-0.9, 0.6)), ("glVertex2f", (-0.5, 0.9)),
        ("glVertex2f", (-0.8, 0.95)), ("glEnd", ()),
        ("glBegin", ("GL_TRIANGLES",)), ("glVertex2f", (0, -1)), ("glVertex2f", (1, 0)),
        ("glVertex2f", (-1, 0)), ("glVertex2f", (0, 0.5)), ("glVertex2f", (0.5, 0.5)),
        ("glVertex2f", (-0.3, 0.5)), ("glEnd", ())]],
    "draw_without_vertex_array": [[("glDrawArrays", ("GL_POINTS", 0, 3))]],
    "list_merges_incomplete": [_LIST(
        [("glBegin", ("GL_QUADS",))] + _QUAD_A + [("glVertex3f", (-0.13, -0.38, -0.33)), ("glEnd", ()),
         ("glBegin", ("GL_QUADS",))] + _QUAD_B + [("glEnd", ())])],
    "list_material_then_arrays": [_LIST(
        [("glBegin", ("GL_POINTS",)), ("glMaterialfv", ("GL_FRONT", "GL_EMISSION", [0.7, 0.5, 0.6, 1.0])),
         ("glVertex2f", (0.5, 0.0)), ("glEnd", ()),
         ("glVertexPointer", (2, "GL_FLOAT", 0, ("np", "f4", [3, 2], [0.1, 0.1, 0.4, 0.1, 0.2, 0.5]))),
         ("glEnableClientState", ("GL_VERTEX_ARRAY",)), ("glDrawArrays", ("GL_TRIANGLES", 0, 3))])],
    "list_color_material": [[("glEnable", ("GL_COLOR_MATERIAL",))] + _LIST(
        [("glColor3f", (0.6, 0.2, 0.6)), ("glBegin", ("GL_POLYGON",)), ("glColor3f", (0.0, 0.0, 1.0)),
         ("glVertex3f", (-0.5, 0.0, 0.0)), ("glEnd", ())]) + [("glDisable", ("GL_COLOR_MATERIAL",))]],
    "list_reverted_attribute": [[("glEnable", ("GL_LIGHTING",)), ("glEnable", ("GL_LIGHT0",))] + _LIST(
        [("glNormal3f", (-0.78, -0.99, 0.41)), ("glBegin", ("GL_LINES",)), ("glNormal3b", (-54, -77, -107)),
         ("glVertex3d", (-0.4, -0.39, -0.27)), ("glEnd", ()), ("glScaled", (0.631, 0.631, 0.631)),
         ("glBegin", ("GL_LINES",)), ("glVertex4f", (-0.518, 0.122, 0.09, 0.615)),
         ("glVertex4f", (0.735, -0.598, 0.62, 1.057)), ("glEnd", ())]) + [("glNormal3f", (0, 0, 1))]],
    "quads_wrapped_twice": [[("glBegin", ("GL_QUADS",)), ("glVertex2f", (-0.117, 0.259)),
                             ("glVertex2f", (-0.456, 0.0)), ("glVertex2f", (-0.466, -0.433)),
                             ("glColor3us", (48496, 328, 21692)), ("glVertex2f", (0.152, -0.695)),
                             ("glVertex3f", (0.096, -0.87, -0.372)), ("glEnd", ())]],
    "list_last_loop_upgrade": [_LIST(
        [("glBegin", ("GL_TRIANGLE_STRIP",))]
        + [("glVertex3f", v) for v in ((0.461, 0.844, -0.748), (0.754, -0.452, -0.377),
                                       (-0.083, -0.787, -0.427), (0.542, -0.249, 0.403))]
        + [("glEnd", ()), ("glBegin", ("GL_LINE_LOOP",)), ("glColor3f", (1.0, 0.2, 0.2))]
        + [("glVertex3f", v) for v in ((-0.7, -0.8, 0.1), (-0.6, 0.7, 0.3), (0.2, 0.1, 0.0))]
        + [("glEnd", ())])],
    "cae_material_after_primitive": [[
        ("glEnable", ("GL_LIGHTING",)), ("glNewList", (7, "GL_COMPILE_AND_EXECUTE")),
        ("glBegin", ("GL_LINE_STRIP",)), ("glVertex2f", (0.049, 0.524)), ("glVertex2f", (0.48, 0.219)),
        ("glVertex2f", (-0.3, -0.5)), ("glEnd", ()),
        ("glMaterialfv", ("GL_FRONT_AND_BACK", "GL_EMISSION", [0.252, 0.176, 0.381, 0.302])),
        ("glEndList", ())]],
    "color_joins_mid_primitive": [[
        ("glFrustum", (-0.471, 0.471, -0.471, 0.471, 1.0, 5.711)),
        ("glTranslatef", (0.0, 0.0, -2.5)), ("glBegin", ("GL_QUAD_STRIP",)),
        ("glColor3i", (21474836, 1503238553, 1346472247)), ("glVertex3f", (0.271, -0.7, 0.201)),
        ("glEnd", ()), ("glScalef", (1.211, 1.211, 1.225)),
        ("glBegin", ("GL_TRIANGLE_FAN",)), ("glVertex2f", (0.553, -0.386)),
        ("glVertex2f", (0.443, 0.109)), ("glVertex3d", (0.081, -0.741, -0.059)),
        ("glColor3fv", ([0.542, 0.945, 0.148],)), ("glVertex2f", (0.734, -0.677)), ("glEnd", ())]],
    "list_edge_flag_recalled": [_LIST(
        [("glBegin", ("GL_QUAD_STRIP",)), ("glEdgeFlag", (1,))]
        + [("glVertex3f", v) for v in ((0.192, -0.833, 0.101), (0.192, 0.639, 0.101),
                                       (0.446, -0.814, 0.101), (0.446, 0.601, 0.101))]
        + [("glEnd", ())]) + [("glPolygonMode", ("GL_FRONT_AND_BACK", "GL_LINE")),
                              ("glCallList", (1,))]],
    "material_reverted_by_flush": [[
        ("glMaterialfv", ("GL_FRONT_AND_BACK", "GL_AMBIENT", [0.28, 0.158, 0.146, 0.503])),
        ("glEnable", ("GL_COLOR_MATERIAL",)), ("glColor4f", (0.0, 1.0, 0.0, 1.0))]],
    "list_short_polygon_unfilled": [[("glPolygonMode", ("GL_FRONT_AND_BACK", "GL_POINT"))] + _LIST(
        [("glBegin", ("GL_TRIANGLE_FAN",)), ("glVertex2f", (0.5, 0.5)), ("glVertex2f", (-0.5, 0.2)),
         ("glEnd", ())])],
    "list_format_upgrade_then_arrays": [_LIST(
        [("glBegin", ("GL_TRIANGLES",)), ("glNormal3b", (-74, -32, -75)), ("glVertex2f", (1.0, 1.0)),
         ("glEnd", ()), ("glVertexPointer", (4, "GL_INT", 20, ("np", "i4", [7, 5], _INT_VERTICES))),
         ("glEnableClientState", ("GL_VERTEX_ARRAY",)), ("glBegin", ("GL_TRIANGLE_FAN",)),
         ("glArrayElement", (0,)), ("glEnd", ()),
         ("glDrawElements", ("GL_POLYGON", 5, "GL_UNSIGNED_SHORT", ("np", "u2", [5], [0, 1, 2, 3, 4])))])
        + [("glNormal3f", (0, 0, 1)), ("glBegin", ("GL_QUADS",)),
           ("glLightfv", ("GL_LIGHT0", "GL_DIFFUSE", [1, 0, 0, 1])), ("glEnd", ())]],
    "color_material_enable": [[("glColor3f", (0.2, 0.9, 0.3)), ("glEnable", ("GL_COLOR_MATERIAL",)),
                               ("glBegin", ("GL_POINTS",)), ("glVertex2f", (0, 0)), ("glEnd", ())]],
    "unfilled_polygon_upgrade": [[
        ("glPolygonMode", ("GL_FRONT", "GL_LINE")), ("glBegin", ("GL_POLYGON",)),
        ("glVertex3f", (-0.604, 0.472, 0.266)), ("glVertex2f", (-0.896, -0.127)),
        ("glVertex3d", (0.316, -0.363, 0.266)), ("glNormal3s", (-324, -32768, 8080)),
        ("glVertex3f", (0.058, 0.492, 0.266)), ("glEnd", ())]],
    "list_material_values": [[("glEnable", ("GL_LIGHTING",))] + _LIST(
        [("glMaterialfv", ("GL_FRONT", "GL_EMISSION", [0.525, 0.29, 0.913, 0.835])),
         ("glBegin", ("GL_POINTS",)), ("glMaterialfv", ("GL_FRONT", "GL_EMISSION", [0.729, 0.318, 0.179, 0.955])),
         ("glVertex3f", (0.03, -0.129, 0.171)), ("glEnd", ())])
        + [("glBegin", ("GL_LINES",)), ("glVertex2f", (-0.5, -0.5)), ("glVertex2f", (0.5, 0.4)), ("glEnd", ())]],
    "three_vertex_quads_in_list": [[
        ("glNewList", (1, "GL_COMPILE")), ("glBegin", ("GL_QUADS",)), ("glVertex2f", (0, 0)),
        ("glVertex2f", (0.5, 0)), ("glVertex2f", (0, 0.5)), ("glEnd", ()), ("glEndList", ())]],
    "pyopengl_compiled_begin": [[("glNewList", (1, "GL_COMPILE")), ("glBegin", ("GL_POINTS",)),
                                 ("glEndList", ())]],
    "current_after_array_draw": [[
        ("glVertexPointer", (2, "GL_FLOAT", 0, ("np", "f4", [3, 2], [0] * 6))),
        ("glEnableClientState", ("GL_VERTEX_ARRAY",)), ("glDrawArrays", ("GL_POINTS", 0, 3))]],
    "eval_stale_current": [_EVAL_STALE],
    "bitmap_secondary_color": [_SUM_BITMAP],
    "rastpos_object_space": [_LIT_RASTER],
    "eval_auto_normal_order_one": [_EVAL_FLAT],
}


# Mesa's vbo sizes glColor3f as three components and every other glColor3 as
# four (fuzz._vbo_sizes): these programs grow the vertex format where Mesa
# mishandles it, and their twins, the same with glColor3f, do not.
_POINTS_THEN_LINES = [("glNewList", (1, "GL_COMPILE_AND_EXECUTE")), ("glBegin", ("GL_POINTS",)),
                      ("glColor3f", (0.1, 0.2, 0.3)), ("glVertex2f", (0.1, 0.1)), ("glEnd", ()),
                      ("glBegin", ("GL_LINES",)), "COLOR", ("glVertex2f", (0.3, 0.1)),
                      ("glVertex2f", (0.3, 0.5)), ("glEnd", ()), ("glEndList", ()),
                      ("glColor3f", (1, 1, 1))]
_MID_STRIP = [("glNewList", (2, "GL_COMPILE")), ("glBegin", ("GL_TRIANGLE_STRIP",)),
              ("glColor3f", (0.95, 0.06, 0.2)), ("glVertex3f", (-0.9, -0.65, -0.3)), "COLOR",
              ("glVertex3f", (-0.6, 0.8, 0.3)), ("glVertex3f", (0.7, -0.86, -0.25)), ("glEnd", ()),
              ("glEndList", ()), ("glCallList", (2,)), ("glColor3f", (1, 1, 1))]
_GROWS = ("glColor3ub", (200, 120, 30))
_SAME = ("glColor3f", (200 / 255, 120 / 255, 30 / 255))


@pytest.mark.parametrize("known,template", [("cae_format_upgrade", _POINTS_THEN_LINES),
                                            ("list_new_attribute_mid_strip", _MID_STRIP)])
def test_vbo_format_growth_is_what_mesa_mishandles(fuzzer, known, template):
    grows = [[_GROWS if c == "COLOR" else c for c in template]]
    same = [[_SAME if c == "COLOR" else c for c in template]]
    assert known in fuzz.known_deviations(grows)
    assert known not in fuzz.known_deviations(same)
    assert fuzzer.divergences(grows, "on", ("egl",)).get("egl"), "Mesa no longer mishandles it"
    assert not fuzzer.divergences(same, "on", ("egl",)).get("egl")


def test_nine_vertex_triangle_draws_are_what_llvmpipe_drops(fuzzer):
    """Three triangles in one draw, the last flat in window y: llvmpipe draws
    nothing (lp_setup_analyse_triangles); four are drawn."""
    nine = KNOWN_EXAMPLES["llvmpipe_nine_vertex_triangles"]
    twelve = [nine[0][:-1] + nine[0][-4:]]
    apart = [nine[0][:5] + [("glColor3f", (1, 1, 1))] + nine[0][5:]]  # two draws
    assert fuzz.known_deviations(twelve) == fuzz.known_deviations(apart) == []
    assert not fuzzer.divergences(apart, "on", ("egl",)).get("egl")
    assert fuzzer.divergences(nine, "on", ("egl",)).get("egl"), "llvmpipe draws it now"
    assert not fuzzer.divergences(twelve, "on", ("egl",)).get("egl")


# Twins of list examples above that Mesa gets right: a command between the
# two primitives; no array draw after the material; the color outside glBegin;
# no state command between the primitives; no array draw after the short one;
# the inner material set before glBegin instead.
_LIST_TWINS = {
    "list_merges_incomplete": lambda p: [p[0][:8] + [("glShadeModel", ("GL_SMOOTH",))] + p[0][8:]],
    "list_material_then_arrays": lambda p: [p[0][:-2] + [p[0][-1]]],
    "list_color_material": lambda p: [[c for c in p[0] if c != ("glColor3f", (0.0, 0.0, 1.0))]],
    "list_reverted_attribute": lambda p: [[c for c in p[0] if c[0] != "glScaled"]],
    "list_format_upgrade_then_arrays": lambda p: [[c for c in p[0] if c[0] != "glDrawElements"]],
    # the loop's color set before the strip: no growth at the loop
    "list_last_loop_upgrade": lambda p: [p[0][:1] + [("glColor3f", (1.0, 0.2, 0.2))]
                                         + [c for c in p[0][1:] if c[0] != "glColor3f"]],
    # compiled, then called: Mesa draws the strip with the material it had
    "cae_material_after_primitive": lambda p: [
        [c if c[0] != "glNewList" else ("glNewList", (7, "GL_COMPILE")) for c in p[0]]
        + [("glCallList", (7,))]],
    # the list run once, in GL_LINE mode
    "list_edge_flag_recalled": lambda p: [
        [c for c in p[0] if c != ("glCallList", (1,))][:-1]
        + [("glPolygonMode", ("GL_FRONT_AND_BACK", "GL_LINE")), ("glCallList", (1,))]],
    # the same short fan drawn outside a list
    "list_short_polygon_unfilled": lambda p: [p[0][:1] + p[0][2:-2]],
    "list_material_values": lambda p: [p[0][:3] + [p[0][4], p[0][3]] + p[0][5:]],  # material first
}


@pytest.mark.parametrize("name", sorted(_LIST_TWINS))
def test_list_deviations_are_what_mesa_does(fuzzer, name):
    example = KNOWN_EXAMPLES[name]
    twin = _LIST_TWINS[name](example)
    assert name not in fuzz.known_deviations(twin)
    assert fuzzer.divergences(example, "on", ("egl",)).get("egl"), f"Mesa gets {name} right now"
    assert not fuzzer.divergences(twin, "on", ("egl",)).get("egl")


_LOOP_TWO_NEW = [("glBegin", ("GL_LINE_LOOP",)), ("glVertex2f", (-0.649, -0.871)),
                 ("glVertex2f", (0.09, -0.122)), ("glVertex2f", (0.532, 0.355)),
                 ("glColor3ub", (151, 5, 130)), ("glNormal3f", (-0.714, 0.639, 0.698)),
                 ("glVertex2f", (-0.558, 0.307)), ("glEnd", ())]


@pytest.mark.parametrize("name,program,twin", [
    ("unfilled_polygon_upgrade", KNOWN_EXAMPLES["unfilled_polygon_upgrade"],
     # the normal set before the first vertex
     [[c for c in KNOWN_EXAMPLES["unfilled_polygon_upgrade"][0] if c[0] != "glNormal3s"][:2]
      + [("glNormal3s", (-324, -32768, 8080))]
      + [c for c in KNOWN_EXAMPLES["unfilled_polygon_upgrade"][0] if c[0] != "glNormal3s"][2:]]),
    ("line_loop_vertex_upgrade", [_LOOP_TWO_NEW],  # two new attributes at the fourth vertex
     [_LOOP_TWO_NEW[:1] + _LOOP_TWO_NEW[4:6] + _LOOP_TWO_NEW[1:4] + _LOOP_TWO_NEW[6:]]),
], ids=["polygon", "loop"])
def test_vbo_exec_wraps_are_what_mesa_mishandles(fuzzer, name, program, twin):
    assert name in fuzz.known_deviations(program)
    assert name not in fuzz.known_deviations(twin)
    assert fuzzer.divergences(program, "on", ("egl",)).get("egl"), f"Mesa gets {name} right now"
    assert not fuzzer.divergences(twin, "on", ("egl",)).get("egl")


def test_evaluator_deviations_are_what_mesa_does(fuzzer):
    """The normal set after glBegin (so in Mesa's vertex format when the map
    is evaluated) and again after glEnd: Mesa agrees.  The 5x1 map given as
    5x2 (its row twice, the same surface): Mesa agrees."""
    stale_twin = (_EVAL_STALE[:5] + [("glNormal3f", (0.0, 0.0, 1.0))] + _EVAL_STALE[5:7]
                  + [("glNormal3f", (0.0, 0.0, 1.0))] + _EVAL_STALE[7:])
    doubled = [v for i in range(5) for v in _FLAT_POINTS[4 * i:4 * i + 4] * 2]
    flat_twin = [("glMap2f", _EVAL_FLAT[0][1][:5] + (("np", "f4", [5, 2, 4], doubled),))] \
        + _EVAL_FLAT[1:]
    for name, example, twin in (("eval_stale_current", _EVAL_STALE, stale_twin),
                                ("eval_auto_normal_order_one", _EVAL_FLAT, flat_twin)):
        assert name not in fuzz.known_deviations([twin]), name
        assert fuzzer.divergences([example], "on", ("egl",)).get("egl"), f"Mesa gets {name} right"
        assert not fuzzer.divergences([twin], "on", ("egl",)).get("egl"), name


def test_bitmap_secondary_color_is_what_mesa_drops(fuzzer):
    """glBitmap under GL_COLOR_SUM after glWindowPos: fixedfunc sums the
    raster secondary color (the current one at glWindowPos, GL 2.1 section
    2.13); Mesa adds nothing when the last draw had a secondary color per
    vertex, or when lit.  With the secondary color set outside glBegin (Mesa's
    fragment program then reads it as a constant) and unlit, they agree."""
    twin = [_SUM_BITMAP[:2] + [_SUM_BITMAP[3]] + [_SUM_BITMAP[2]] + _SUM_BITMAP[4:]]
    assert "bitmap_secondary_color" in fuzz.known_deviations(twin)  # (conservative)
    for example in (_SUM_BITMAP, _LIT_SUM_BITMAP):
        assert "bitmap_secondary_color" in fuzz.known_deviations([example])
        assert fuzzer.divergences([example], "on", ("egl",)).get("egl"), "Mesa sums it now"
    assert not fuzzer.divergences(twin, "on", ("egl",)).get("egl")
    unlit = [[c for c in _LIT_SUM_BITMAP if c[1] != ("GL_LIGHTING",)]]
    assert not fuzzer.divergences(unlit, "on", ("egl",)).get("egl")


def test_rastpos_object_space_is_what_mesa_lights(fuzzer):
    """The raster position lit under a modelview that moves it: fixedfunc
    lights its eye coordinates (the spec), Mesa its object ones; under the
    identity they agree."""
    twin = [_LIT_RASTER[2:]]
    assert "rastpos_object_space" not in fuzz.known_deviations(twin)
    assert fuzzer.divergences([_LIT_RASTER], "on", ("egl",)).get("egl"), "Mesa lights eye space"
    assert not fuzzer.divergences(twin, "on", ("egl",)).get("egl")


def test_bitmap_cache_is_what_mesa_draws_once(fuzzer):
    """Two overlapping glBitmaps under GL_STENCIL_INVERT: each inverts the
    stencil where its bits are (0 where both overlap); Mesa's bitmap cache
    draws them as one (255 there).  A glFlush between, which draws the
    cache, makes Mesa agree; the stencil buffer is in the final snapshot."""
    twin = [_BITMAPS[:5] + [("glFlush", ())] + _BITMAPS[5:]]
    assert "bitmap_cache" not in fuzz.known_deviations(twin)
    assert fuzzer.divergences([_BITMAPS], "on", ("egl",)).get("egl"), "Mesa draws each bitmap now"
    assert not fuzzer.divergences(twin, "on", ("egl",)).get("egl")


def test_copy_depth_color_is_mesas_current_color(fuzzer):
    """glCopyPixels(GL_DEPTH) after the current color changed since
    glRasterPos: Mesa's fragments take the current color, fixedfunc's the
    raster color (the spec); with the color set back first they agree."""
    twin = [_COPY_DEPTH[:2] + _COPY_DEPTH[3:]]
    assert "copy_depth_color" in fuzz.known_deviations(twin)  # (the predicate is conservative)
    assert fuzzer.divergences([_COPY_DEPTH], "on", ("egl",)).get("egl"), "Mesa uses the raster color now"
    assert not fuzzer.divergences(twin, "on", ("egl",)).get("egl")


def test_copy_depth_alpha_test_is_mesas_current_color(fuzzer):
    """The same under the alpha test with color writes off: Mesa tests the
    current color's alpha (fixedfunc the raster color's), so it writes the
    depth the spec discards; with the raster color's alpha the current
    one's, they agree (the depth buffer is in the final snapshot)."""
    def prog(raster_alpha):
        return [[("glEnable", ("GL_DEPTH_TEST",)), ("glDepthFunc", ("GL_ALWAYS",)),
                 ("glWindowPos2i", (0, 0)),
                 ("glDrawPixels", (4, 4, "GL_DEPTH_COMPONENT", "GL_FLOAT",
                                   ("np", "f4", [16], [0.25] * 16))),
                 ("glEnable", ("GL_ALPHA_TEST",)), ("glAlphaFunc", ("GL_GREATER", 0.5)),
                 ("glColorMask", (0, 0, 0, 0)), ("glColor4f", (1, 1, 1, raster_alpha)),
                 ("glWindowPos2i", (10, 10)), ("glColor4f", (1, 1, 1, 0.8)),
                 ("glCopyPixels", (0, 0, 4, 4, "GL_DEPTH"))]]
    assert "copy_depth_color" in fuzz.known_deviations(prog(0.2))
    assert fuzzer.divergences(prog(0.2), "on", ("egl",)).get("egl"), "Mesa tests the raster alpha now"
    assert not fuzzer.divergences(prog(0.8), "on", ("egl",)).get("egl")


def test_every_known_deviation_has_an_example():
    assert sorted(KNOWN_EXAMPLES) == sorted(fuzz.KNOWN)


@pytest.mark.parametrize("name", sorted(KNOWN_EXAMPLES))
def test_known_deviation_predicates(name):
    assert name in fuzz.known_deviations(KNOWN_EXAMPLES[name])
    assert fuzz.KNOWN[name].reason
