"""Texture coordinate generation and the texture matrix (GL 2.1 sections
2.11.4, 2.12.2) against Mesa's compatibility profile (issue 10).

Each mode (OBJECT_LINEAR, EYE_LINEAR with planes set under different
modelviews, SPHERE_MAP, NORMAL_MAP, REFLECTION_MAP) on S, T, R and Q, lit
and unlit, on spheres (tests/geometry.py and gluSphere), with GL_NORMALIZE,
GL_RESCALE_NORMAL and scaled modelviews; the texture matrix (rotations,
scales, a projective one) and the projective divide; the modes that R and
Q refuse.  Mesa's fixed-function vertex program (ffvertex_prog.c) and
fixedfunc's generated one compute the coordinates expression for
expression, so the frames are compared exactly.  A frame is a grid of
tiles, one viewport each, in the order of the test's table.
"""
import numpy as np
import pytest

import geometry
from fixedfunc import testing

EXACT = dict(max_off_fraction=0.0, off_threshold=0)
TILE = 32
COORDS = ("S", "T", "R", "Q")


def texels(size, seed):
    a = np.random.RandomState(seed).randint(0, 256, (size, size, 4)).astype(np.uint8)
    a[..., 3] = 255
    return a.tobytes()


def tiles(gl, columns, rows, draw):
    for i in range(columns * rows):
        gl.glViewport((i % columns) * TILE, (i // columns) * TILE, TILE, TILE)
        draw(i)


def texture_2d(gl, size=16, seed=1, filt="GL_LINEAR", wrap="GL_REPEAT"):
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, size, size, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, texels(size, seed))
    for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, getattr(gl, filt))
    for p in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, getattr(gl, wrap))
    gl.glEnable(gl.GL_TEXTURE_2D)


def gen(gl, coords, mode, plane_kind=None, planes=None):
    """Texgen ``mode`` on ``coords`` (a string of S/T/R/Q), enabled, with
    ``planes`` (one per coordinate) as GL_OBJECT_PLANE or GL_EYE_PLANE."""
    for k, c in enumerate(coords):
        coord = getattr(gl, "GL_" + c)
        gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, getattr(gl, mode))
        if planes is not None:
            gl.glTexGenfv(coord, getattr(gl, plane_kind), planes[k])
        gl.glEnable(getattr(gl, "GL_TEXTURE_GEN_" + c))


def ungen(gl):
    for c in COORDS:
        gl.glDisable(getattr(gl, "GL_TEXTURE_GEN_" + c))


def camera(gl, z=-2.4, spin=0.0):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, z)
    gl.glRotatef(spin, 0.2, 1.0, 0.1)


def lit(gl):
    geometry.lights_on(gl, 0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.4, 0.8, 1.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.5, 0.5, 0.5, 1.0))


def check_frame(check, scene, columns, rows):
    expected, _ = check(scene, TILE * columns, TILE * rows, **EXACT)
    assert not testing.image_is_blank(expected)


PLANES = [(1.5, 0.25, 0.0, 0.5), (0.0, 1.25, 0.5, 0.25), (0.5, 0.0, 1.0, 0.0),
          (0.125, 0.25, 0.0, 1.0)]


# -- the linear modes -----------------------------------------------------------------
LINEAR_CASES = [
    ("GL_OBJECT_LINEAR", "ST", False),
    ("GL_OBJECT_LINEAR", "S", False),        # T from glTexCoord
    ("GL_OBJECT_LINEAR", "STRQ", False),     # q from the plane: the projective divide
    ("GL_OBJECT_LINEAR", "STQ", True),
    ("GL_EYE_LINEAR", "ST", False),
    ("GL_EYE_LINEAR", "T", True),
    ("GL_EYE_LINEAR", "STRQ", False),
    ("GL_EYE_LINEAR", "STRQ", True),
]


@pytest.mark.parametrize("how", ["immediate", "list"])
def test_linear_modes(check, how):
    """OBJECT_LINEAR and EYE_LINEAR on a spinning sphere (tiles as
    LINEAR_CASES: mode, generated coordinates, lit), the other coordinates
    from glTexCoord4f; the planes are set under a modelview of their own
    (an eye plane is transformed by its inverse at the call)."""
    def scene(gl, glu):
        texture_2d(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glTexCoord4f(0.25, 0.75, 0.5, 1.25)

        def draw(i):
            mode, coords, lights = LINEAR_CASES[i]
            ungen(gl)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadIdentity()
            gl.glRotatef(30.0 * i, 1.0, 0.5, 0.0)
            gl.glScalef(1.0, 1.5, 0.75)
            kind = "GL_EYE_PLANE" if mode == "GL_EYE_LINEAR" else "GL_OBJECT_PLANE"
            gen(gl, coords, mode, kind, [PLANES["STRQ".index(c)] for c in coords])
            if lights:
                lit(gl)
            else:
                gl.glDisable(gl.GL_LIGHTING)
            camera(gl, spin=20.0 + 15.0 * i)
            geometry.draw_by(gl, how, lambda: geometry.sphere(gl, radius=0.9, stacks=8,
                                                              slices=12))
        tiles(gl, 4, 2, draw)
    check_frame(check, scene, 4, 2)


def test_eye_planes_follow_the_modelview_of_their_call(check, backend):
    """One eye plane set under four modelviews (identity, translated,
    rotated, scaled non-uniformly, projective), the draw under another; and
    glGetTexGen's eye plane against Mesa's (the transformed one)."""
    mvs = [[], [("glTranslatef", 0.5, -0.25, -1.0)], [("glRotatef", 40.0, 0.0, 0.3, 1.0)],
           [("glScalef", 2.0, 0.5, 1.5)],
           [("glMultMatrixf", (1, 0, 0, 0.25, 0, 1, 0, 0.125, 0, 0, 1, 0, 0, 0, 0, 1))],
           [("glRotatef", -70.0, 1.0, 0.0, 0.0), ("glTranslatef", 0.0, 0.0, 0.5)]]

    def setup(gl, i):
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        for name, *args in mvs[i]:
            getattr(gl, name)(*args)
        gen(gl, "ST", "GL_EYE_LINEAR", "GL_EYE_PLANE", PLANES[:2])
        gen(gl, "Q", "GL_EYE_LINEAR", "GL_EYE_PLANE", [(0.0, 0.25, 0.0, 1.0)])

    def scene(gl, glu):
        texture_2d(gl)

        def draw(i):
            setup(gl, i)
            camera(gl, spin=10.0)
            geometry.plane(gl, n=3, size=1.0)
        tiles(gl, 3, 2, draw)
    check_frame(check, scene, 3, 2)

    def query(gl, glu):
        out = []
        for i in range(len(mvs)):
            setup(gl, i)
            for c in ("S", "T", "Q"):
                out.append(np.asarray(gl.glGetTexGenfv(getattr(gl, "GL_" + c),
                                                       gl.GL_EYE_PLANE), np.float32))
        return np.array(out)
    ours = testing.run_fixedfunc(query, backend=backend)
    mesa = testing.run_mesa(query)
    assert mesa.shape == (18, 4) and np.array_equal(ours, mesa), (ours, mesa)


# -- the normal-based modes ------------------------------------------------------------
NORMAL_CASES = [
    # (mode, coords, lit, normals: unit / scaled, modelview scale, normalize/rescale)
    ("GL_SPHERE_MAP", "ST", False, 1.0, 1.0, None),
    ("GL_SPHERE_MAP", "ST", True, 1.0, 1.0, None),
    ("GL_SPHERE_MAP", "ST", False, 1.7, 1.0, None),        # non-unit normals as given
    ("GL_SPHERE_MAP", "ST", True, 1.7, 1.0, "GL_NORMALIZE"),
    ("GL_SPHERE_MAP", "ST", False, 1.0, 0.6, None),        # a scaled modelview
    ("GL_SPHERE_MAP", "ST", True, 1.0, 0.6, "GL_RESCALE_NORMAL"),
    ("GL_SPHERE_MAP", "ST", False, 1.0, 0.6, "GL_RESCALE_NORMAL"),
    ("GL_SPHERE_MAP", "S", True, 1.0, 1.0, None),          # T from glTexCoord
    ("GL_NORMAL_MAP", "STR", False, 1.0, 1.0, None),
    ("GL_NORMAL_MAP", "ST", True, 1.4, 0.6, None),
    ("GL_NORMAL_MAP", "STR", False, 1.4, 1.0, "GL_NORMALIZE"),
    ("GL_NORMAL_MAP", "ST", False, 1.0, 0.6, "GL_RESCALE_NORMAL"),
    ("GL_REFLECTION_MAP", "STR", False, 1.0, 1.0, None),
    ("GL_REFLECTION_MAP", "ST", True, 1.0, 1.0, None),
    ("GL_REFLECTION_MAP", "STR", False, 1.3, 0.6, None),
    ("GL_REFLECTION_MAP", "ST", True, 1.3, 0.6, "GL_NORMALIZE"),
]


def test_normal_based_modes(check):
    """SPHERE_MAP, NORMAL_MAP and REFLECTION_MAP on spheres (tiles as
    NORMAL_CASES: mode, coordinates, lit, the normals' length, the
    modelview's uniform scale, GL_NORMALIZE or GL_RESCALE_NORMAL), sampled
    from a 2D texture under GL_MODULATE (R, when generated, is unused by a
    2D texture but computed)."""
    def scene(gl, glu):
        texture_2d(gl, wrap="GL_MIRRORED_REPEAT")
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glTexCoord2f(0.3, 0.6)

        def draw(i):
            mode, coords, lights, nscale, scale, enable = NORMAL_CASES[i]
            ungen(gl)
            gen(gl, coords, mode)
            for cap in ("GL_NORMALIZE", "GL_RESCALE_NORMAL"):
                (gl.glEnable if cap == enable else gl.glDisable)(getattr(gl, cap))
            if lights:
                lit(gl)
            else:
                gl.glDisable(gl.GL_LIGHTING)
            camera(gl, spin=15.0 + 7.0 * i)
            gl.glScalef(scale, scale, scale)
            geometry.sphere(gl, radius=0.9 / scale, stacks=8, slices=12, normal_scale=nscale)
        tiles(gl, 4, 4, draw)
    check_frame(check, scene, 4, 4)


def test_glu_quadrics_sphere_mapped(check):
    """gluSphere and gluCylinder with smooth normals, sphere-mapped, lit and
    unlit, under rotation-only (length-preserving) and scaled modelviews."""
    def scene(gl, glu):
        texture_2d(gl, seed=3)
        gl.glEnable(gl.GL_DEPTH_TEST)
        q = glu.gluNewQuadric()
        gen(gl, "ST", "GL_SPHERE_MAP")

        def draw(i):
            if i % 2:
                lit(gl)
            else:
                gl.glDisable(gl.GL_LIGHTING)
            camera(gl, spin=25.0 * i)
            if i >= 2:
                gl.glScalef(0.8, 1.2, 1.0)
            gl.glRotatef(60.0, 1.0, 0.0, 0.0)
            if i < 2:
                glu.gluSphere(q, 0.9, 12, 8)
            else:
                gl.glTranslatef(0.0, 0.0, -0.6)
                glu.gluCylinder(q, 0.7, 0.4, 1.2, 12, 3)
        tiles(gl, 2, 2, draw)
    check_frame(check, scene, 2, 2)


# -- the texture matrix ------------------------------------------------------------------
MATRICES = [
    [("glRotatef", 35.0, 0.0, 0.0, 1.0)],
    [("glScalef", 3.0, 0.5, 1.0)],
    [("glTranslatef", 0.5, 0.25, 0.0), ("glRotatef", 50.0, 1.0, 1.0, 0.0)],
    [("glMultMatrixf", (1, 0, 0, 0.5, 0, 1, 0, 0.75, 0, 0, 1, 0, 0, 0, 0, 1))],  # q != 1
    [("glMultMatrixf", (2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0.25, 0, 0, 0, 1))],   # q from r
    [],                                                                          # identity
]


@pytest.mark.parametrize("source,wrap", [("texcoord", "GL_REPEAT"), ("texgen", "GL_REPEAT"),
                                         ("texcoord", "GL_CLAMP")])
def test_texture_matrix(check, source, wrap):
    """The texture matrix (tiles as MATRICES: rotation, scale, translation
    and rotation, projective ones giving q != 1) on a plane whose
    coordinates come from glTexCoord4f with q != 1 at some corners
    (source "texcoord") or from OBJECT_LINEAR texgen of S, T, R, Q; with
    GL_CLAMP and mipmaps, whose lookup divides by q in the program."""
    corners = [(-0.5, -0.5, 0.25, 1.0), (1.5, -0.5, 0.5, 2.0), (1.5, 1.5, 0.75, 1.0),
               (-0.5, 1.5, 1.0, 0.5)]

    def scene(gl, glu):
        texture_2d(gl, wrap=wrap)
        if wrap == "GL_CLAMP":
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, texels(16, 9))
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER,
                               gl.GL_LINEAR_MIPMAP_LINEAR)
            gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR,
                                (0.25, 0.875, 0.5, 1.0))

        def draw(i):
            gl.glMatrixMode(gl.GL_TEXTURE)
            gl.glLoadIdentity()
            for name, *args in MATRICES[i]:
                getattr(gl, name)(*args)
            camera(gl, spin=25.0)
            gl.glRotatef(-35.0, 1.0, 0.0, 0.0)
            if source == "texgen":
                gen(gl, "STRQ", "GL_OBJECT_LINEAR", "GL_OBJECT_PLANE",
                    [(1.0, 0.0, 0.0, 0.5), (0.0, 1.0, 0.0, 0.5), (0.25, 0.25, 0.0, 0.5),
                     (0.0, 0.25, 0.0, 1.0)])
            gl.glBegin(gl.GL_QUADS)
            for k, (x, y) in enumerate(((-1, -1), (1, -1), (1, 1), (-1, 1))):
                gl.glTexCoord4f(*corners[k])
                gl.glVertex3f(x, y, 0.0)
            gl.glEnd()
        tiles(gl, 3, 2, draw)
    check_frame(check, scene, 3, 2)


def test_cube_map_texgen_and_texture_matrix(check):
    """REFLECTION_MAP and NORMAL_MAP into a cube map whose faces differ, lit
    and unlit, under a rotated and a scaled texture matrix."""
    def scene(gl, glu):
        gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, gl.glGenTextures(1))
        for k in range(6):
            tint = np.array([(1, .3, .3, 1), (.3, 1, .3, 1), (.3, .3, 1, 1), (1, 1, .3, 1),
                             (1, .3, 1, 1), (.3, 1, 1, 1)][k])
            a = (np.frombuffer(texels(8, 20 + k), np.uint8).reshape(8, 8, 4) * tint)
            gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, gl.GL_RGBA, 8, 8, 0,
                            gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, a.astype(np.uint8).tobytes())
        for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
            gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, p, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
        gl.glEnable(gl.GL_DEPTH_TEST)

        def draw(i):
            gen(gl, "STR", ("GL_REFLECTION_MAP", "GL_NORMAL_MAP")[i % 2])
            if i >= 2:
                lit(gl)
            gl.glMatrixMode(gl.GL_TEXTURE)
            gl.glLoadIdentity()
            if i in (1, 2):
                gl.glRotatef(70.0, 1.0, 0.2, 0.0)
            if i == 3:
                gl.glScalef(1.0, -2.0, 0.5)
            camera(gl, spin=30.0 * i)
            geometry.sphere(gl, radius=0.9, stacks=10, slices=14)
        tiles(gl, 2, 2, draw)
    check_frame(check, scene, 2, 2)


# -- errors ------------------------------------------------------------------------------
def test_modes_refused_for_r_and_q(backend):
    """GL_SPHERE_MAP on R and Q, GL_NORMAL_MAP and GL_REFLECTION_MAP on Q and
    a mode that is no mode are GL_INVALID_ENUM and change nothing (texgen.c);
    every accepted mode reads back.  Compared with Mesa call by call."""
    def run(gl, glu):
        out = []
        for coord in ("GL_S", "GL_T", "GL_R", "GL_Q"):
            for mode in ("GL_OBJECT_LINEAR", "GL_SPHERE_MAP", "GL_NORMAL_MAP",
                         "GL_REFLECTION_MAP", "GL_EYE_LINEAR", "GL_LINEAR"):
                for call in ("glTexGeni", "glTexGenf", "glTexGeniv"):
                    value = getattr(gl, mode)
                    arg = [value] if call.endswith("v") else value
                    try:
                        getattr(gl, call)(getattr(gl, coord), gl.GL_TEXTURE_GEN_MODE, arg)
                        err = 0
                    except Exception as e:  # GLError: PyOpenGL's and fixedfunc's
                        err = int(getattr(e, "err", -1))
                    got = gl.glGetTexGeniv(getattr(gl, coord), gl.GL_TEXTURE_GEN_MODE)
                    out.append((coord, mode, call, err, int(np.asarray(got).ravel()[0])))
        return out
    ours = testing.run_fixedfunc(run, backend=backend)
    mesa = testing.run_mesa(run)
    assert any(e for *_, e, _ in mesa) and any(not e for *_, e, _ in mesa)
    assert ours == mesa


def test_texgen_per_unit(check):
    """Two units generating their own coordinates (unit 0 SPHERE_MAP, unit 1
    EYE_LINEAR with its own planes and texture matrix), combined by
    GL_MODULATE; then unit 1 generating only R and Q (S and T from
    glMultiTexCoord), lit."""
    def scene(gl, glu):
        gl.glActiveTexture(gl.GL_TEXTURE0)
        texture_2d(gl, seed=5)
        gen(gl, "ST", "GL_SPHERE_MAP")
        gl.glActiveTexture(gl.GL_TEXTURE1)
        texture_2d(gl, size=8, seed=6, filt="GL_NEAREST")
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glMultiTexCoord4f(gl.GL_TEXTURE1, 0.5, 0.25, 0.0, 1.0)

        def draw(i):
            gl.glActiveTexture(gl.GL_TEXTURE1)
            ungen(gl)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadIdentity()
            gl.glRotatef(20.0, 0.0, 0.0, 1.0)
            if i == 0:
                gen(gl, "ST", "GL_EYE_LINEAR", "GL_EYE_PLANE", PLANES[:2])
            else:
                gen(gl, "RQ", "GL_EYE_LINEAR", "GL_EYE_PLANE", PLANES[2:])
                lit(gl)
            gl.glMatrixMode(gl.GL_TEXTURE)
            gl.glLoadIdentity()
            gl.glRotatef(30.0, 0.0, 0.0, 1.0)
            gl.glMultMatrixf((1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.5, 0, 0, 0, 1))
            camera(gl, spin=20.0)
            geometry.sphere(gl, radius=0.9, stacks=8, slices=12)
        tiles(gl, 2, 1, draw)
    check_frame(check, scene, 2, 1)
