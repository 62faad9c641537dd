"""Texture environments, combiners and multitexture (GL 2.1 sections
3.8.13-3.8.16, tables 3.22-3.24) against Mesa's compatibility profile.

Each scene draws a grid of cells, one case per cell: a perspective quad
(its own glViewport) with colored, alpha-varying vertex colors over a
texture of seeded random texels, so that neither the interpolation nor the
texels are trivial.  Frames are compared exactly on both backends; a
mismatch names the cells that differ, and every cell of Mesa's frame must
show more than a few colors, so a case cannot pass by drawing nothing."""
import numpy as np
import pytest

from fixedfunc import testing

EXACT = dict(max_off_fraction=0.0, off_threshold=0)

# Vertex colors of a quad's corners: every channel varies, alpha too.
COLORS = ((0.95, 0.25, 0.10, 0.85), (0.15, 0.90, 0.35, 0.30),
          (0.20, 0.30, 0.95, 0.60), (0.85, 0.80, 0.15, 0.05))
CORNERS = ((-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8))
TEXCOORDS = ((-0.1, -0.15), (1.1, -0.05), (1.05, 1.2), (-0.05, 1.1))
ENV_COLOR = (0.30, 0.65, 0.85, 0.40)


def E(gl, name):
    return getattr(gl, name)


# -- textures -----------------------------------------------------------------------
def texels(seed, *shape):
    """Seeded random RGBA ubyte texels, shape (..., 4)."""
    return np.random.default_rng(seed).integers(0, 256, shape + (4,), dtype=np.uint8)


def _params(gl, target, filt, wrap=None):
    gl.glTexParameteri(target, gl.GL_TEXTURE_MIN_FILTER, filt)
    gl.glTexParameteri(target, gl.GL_TEXTURE_MAG_FILTER, filt)
    if wrap is not None:
        for pname in ("GL_TEXTURE_WRAP_S", "GL_TEXTURE_WRAP_T", "GL_TEXTURE_WRAP_R"):
            gl.glTexParameteri(target, E(gl, pname), wrap)


def tex2d(gl, internal="GL_RGBA", seed=1, size=8, filt="GL_NEAREST", name=None):
    """A 2D texture of ``internal`` format from RGBA ubyte texels (L, I from
    red, A from alpha), bound to GL_TEXTURE_2D of the active unit."""
    name = gl.glGenTextures(1) if name is None else name
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    _params(gl, gl.GL_TEXTURE_2D, E(gl, filt))
    fmt = E(gl, internal) if isinstance(internal, str) else internal
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, fmt, size, size, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, texels(seed, size, size))
    return name


def tex1d(gl, seed=2, size=8, filt="GL_NEAREST"):
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_1D, name)
    _params(gl, gl.GL_TEXTURE_1D, E(gl, filt))
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, size, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, texels(seed, size))
    return name


def tex3d(gl, seed=3, size=4, filt="GL_NEAREST"):
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_3D, name)
    _params(gl, gl.GL_TEXTURE_3D, E(gl, filt))
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, size, size, size, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, texels(seed, size, size, size))
    return name


def texcube(gl, seed=4, size=4, filt="GL_NEAREST"):
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, name)
    _params(gl, gl.GL_TEXTURE_CUBE_MAP, E(gl, filt), gl.GL_CLAMP_TO_EDGE)
    for face in range(6):
        gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, gl.GL_RGBA, size, size,
                        0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, texels(seed * 10 + face, size, size))
    return name


# -- cells --------------------------------------------------------------------------
def setup_view(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -2.3)
    gl.glRotatef(-38.0, 1.0, 0.35, 0.0)
    gl.glRotatef(12.0, 0.0, 0.0, 1.0)


class Grid:
    """Cells of ``size`` pixels, ``cols`` a row, ``n`` in all."""

    def __init__(self, n, cols, size=32):
        self.n, self.cols, self.size = n, cols, size
        self.rows = (n + cols - 1) // cols
        self.width, self.height = cols * size, self.rows * size

    def viewport(self, gl, index):
        r, c = divmod(index, self.cols)
        gl.glViewport(c * self.size, self.height - (r + 1) * self.size, self.size, self.size)

    def region(self, img, index):
        r, c = divmod(index, self.cols)
        s = self.size
        return img[r * s:(r + 1) * s, c * s:(c + 1) * s]


def quad(gl, colors=COLORS, texcoords=TEXCOORDS, units=None, mode="GL_QUADS"):
    """The cell's quad; ``units``: per-vertex coordinates for other units,
    {unit: [(s, t[, r]), ...]} through glMultiTexCoord; ``colors`` or
    ``texcoords`` None: none in the primitive."""
    gl.glBegin(E(gl, mode))
    for k, (x, y) in enumerate(CORNERS):
        if colors is not None:
            gl.glColor4f(*colors[k])
        if texcoords is not None:
            gl.glTexCoord2f(*texcoords[k])
        for unit, coords in (units or {}).items():
            c = coords[k]
            if len(c) == 2:
                gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + unit, *c)
            else:
                gl.glMultiTexCoord3f(gl.GL_TEXTURE0 + unit, *c)
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()


def check_cells(backend, name, grid, scene, labels, min_colors=6):
    """Render ``scene`` on Mesa and fixedfunc; every cell of Mesa's frame must
    show at least ``min_colors`` colors; an exact match, naming the cells
    that differ."""
    expected = testing.render_mesa(scene, grid.width, grid.height)
    actual = testing.render_fixedfunc(scene, grid.width, grid.height, backend)
    assert len(labels) == grid.n
    flat = []
    for i, label in enumerate(labels):
        colors = np.unique(grid.region(expected, i).reshape(-1, 4), axis=0)
        if len(colors) < min_colors:
            flat.append(label)
    assert not flat, f"Mesa's cells show (almost) nothing: {flat}"
    off = [label for i, label in enumerate(labels)
           if (grid.region(expected, i) != grid.region(actual, i)).any()]
    report = testing.compare_images(expected, actual, f"{name}-{backend}", **EXACT)
    assert report is None and not off, f"cells off: {off}; {report}"
    return expected, actual


# -- the legacy environments x base formats (tables 3.22, 3.23) -----------------------
FORMATS = ["GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGB",
           "GL_RGBA", 1, 2, 3, 4]
ENV_MODES = ["GL_MODULATE", "GL_DECAL", "GL_BLEND", "GL_REPLACE", "GL_ADD"]


@pytest.mark.parametrize("mode", ENV_MODES)
def test_env_mode_by_base_format(backend, mode):
    """One env mode over every base internal format (and the 1-4 component
    counts), each on its own texture; GL_BLEND with an env color of every
    channel different; a LINEAR texture in the second row."""
    grid = Grid(len(FORMATS) * 2, len(FORMATS), 24)

    def scene(gl, glu):
        setup_view(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, E(gl, mode))
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, ENV_COLOR)
        for i, fmt in enumerate(FORMATS * 2):
            grid.viewport(gl, i)
            tex2d(gl, fmt, seed=10 + i, filt="GL_NEAREST" if i < len(FORMATS) else "GL_LINEAR")
            quad(gl)
    labels = [f"{f}/{'nearest' if i < len(FORMATS) else 'linear'}"
              for i, f in enumerate(FORMATS * 2)]
    check_cells(backend, f"env_{mode}", grid, scene, labels)


# -- GL_COMBINE ---------------------------------------------------------------------
RGB_FUNCS = ["GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE",
             "GL_SUBTRACT", "GL_DOT3_RGB", "GL_DOT3_RGBA"]
ALPHA_FUNCS = RGB_FUNCS[:6]
SOURCE_NAMES = ["GL_SOURCE0", "GL_SOURCE1", "GL_SOURCE2"]
OPERAND_NAMES = ["GL_OPERAND0", "GL_OPERAND1", "GL_OPERAND2"]
# Unit 1's coordinates (unit 0's are TEXCOORDS): another mapping of the quad.
UNIT1_COORDS = ((1.1, 0.05), (0.9, 1.15), (-0.2, 0.95), (0.1, -0.1))
UNIT3_COORDS = ((0.3, 1.2), (-0.1, 0.4), (0.6, -0.2), (1.2, 0.7))


def combine(gl, rgb="GL_MODULATE", alpha="GL_MODULATE", rgb_args=(), alpha_args=(),
            rgb_scale=1.0, alpha_scale=1.0):
    """The active unit in GL_COMBINE: ``*_args`` are (source, operand) names per
    argument, None for one left as it is."""
    env = gl.GL_TEXTURE_ENV
    gl.glTexEnvi(env, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
    gl.glTexEnvi(env, gl.GL_COMBINE_RGB, E(gl, rgb))
    gl.glTexEnvi(env, gl.GL_COMBINE_ALPHA, E(gl, alpha))
    for suffix, args in (("_RGB", rgb_args), ("_ALPHA", alpha_args)):
        for j, arg in enumerate(args):
            if arg is None:
                continue
            src, op = arg
            gl.glTexEnvi(env, E(gl, SOURCE_NAMES[j] + suffix), E(gl, src))
            gl.glTexEnvi(env, E(gl, OPERAND_NAMES[j] + suffix), E(gl, op))
    gl.glTexEnvf(env, gl.GL_RGB_SCALE, rgb_scale)
    gl.glTexEnvf(env, gl.GL_ALPHA_SCALE, alpha_scale)


def two_units(gl, unit0="GL_LUMINANCE_ALPHA", unit1="GL_RGBA", filt="GL_NEAREST"):
    """Unit 0: a modulated texture (so PREVIOUS is not the primary color);
    unit 1 made active, its own texture bound and enabled, env color set."""
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glEnable(gl.GL_TEXTURE_2D)
    tex2d(gl, unit0, seed=21, filt=filt)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.9, 0.1, 0.5, 0.7))
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glEnable(gl.GL_TEXTURE_2D)
    tex2d(gl, unit1, seed=22, filt=filt)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, ENV_COLOR)


def test_combine_functions(backend):
    """Every RGB function against every alpha function on unit 1 (arguments:
    its texture, the previous unit's result, the primary color's alpha/color)."""
    cases = [(r, a) for r in RGB_FUNCS for a in ALPHA_FUNCS]
    grid = Grid(len(cases), len(ALPHA_FUNCS), 24)
    rgb_args = (("GL_TEXTURE", "GL_SRC_COLOR"), ("GL_PREVIOUS", "GL_SRC_COLOR"),
                ("GL_PRIMARY_COLOR", "GL_SRC_ALPHA"))
    alpha_args = (("GL_PREVIOUS", "GL_SRC_ALPHA"), ("GL_TEXTURE", "GL_SRC_ALPHA"),
                  ("GL_PRIMARY_COLOR", "GL_ONE_MINUS_SRC_ALPHA"))

    def scene(gl, glu):
        setup_view(gl)
        two_units(gl)
        for i, (r, a) in enumerate(cases):
            grid.viewport(gl, i)
            combine(gl, r, a, rgb_args, alpha_args)
            quad(gl, units={1: UNIT1_COORDS})
    check_cells(backend, "combine_functions", grid, scene, [f"{r}/{a}" for r, a in cases])


SOURCES = ["GL_TEXTURE", "GL_TEXTURE0", "GL_TEXTURE1", "GL_CONSTANT", "GL_PRIMARY_COLOR",
           "GL_PREVIOUS"]
RGB_OPERANDS = ["GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA",
                "GL_ONE_MINUS_SRC_ALPHA"]
ALPHA_OPERANDS = ["GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"]


def _shifted(pairs, k, offsets):
    return tuple(pairs[(k + d) % len(pairs)] for d in offsets)


def _label(k, args):
    return f"{k}: " + " ".join(f"{s[3:]}.{o[3:]}" for s, o in args)


def test_combine_sources_and_operands(backend):
    """Every source (its own texture, the crossbar's GL_TEXTURE0 and
    GL_TEXTURE1, the env color, the primary color, the previous unit's
    result) with every operand in every argument of GL_INTERPOLATE on unit 1,
    RGB and alpha: cell k takes the (source, operand) pairs k, k + 9, k + 19
    for its three RGB arguments (k, k + 5, k + 11 for alpha), so that each
    pair meets each argument.  The last cells have both units' textures
    LINEAR."""
    rgb_pairs = [(s, o) for s in SOURCES for o in RGB_OPERANDS]
    alpha_pairs = [(s, o) for s in SOURCES for o in ALPHA_OPERANDS]
    n = len(rgb_pairs)
    cases = [(_shifted(rgb_pairs, k, (0, 9, 19)), _shifted(alpha_pairs, k, (0, 5, 11)))
             for k in range(n)]
    cases += cases[:4]
    grid = Grid(len(cases), 7, 24)

    def scene(gl, glu):
        setup_view(gl)
        two_units(gl)
        for i, (rgb_args, alpha_args) in enumerate(cases):
            grid.viewport(gl, i)
            if i == n:
                two_units(gl, filt="GL_LINEAR")
            combine(gl, "GL_INTERPOLATE", "GL_INTERPOLATE", rgb_args, alpha_args)
            quad(gl, units={1: UNIT1_COORDS})
    check_cells(backend, "combine_sources", grid, scene,
                [_label(k, r + a) for k, (r, a) in enumerate(cases)])


def test_crossbar_to_a_disabled_unit(backend):
    """GL_TEXTUREn of a disabled unit (unit 2, and unit 5 past the last
    enabled one) as an RGB argument of each function: the spec leaves it
    undefined (GL 2.1 section 3.8.16); Mesa means it as 0 (its dummy_tex), but
    assigns a float 0 to the vec4 (ff_fragment_shader.cpp load_texture), so
    only its x is 0 and y, z, w are whatever the register holds.  fixedfunc
    reads (0, 0, 0, 0); the comparison writes red only (glColorMask), the
    one component Mesa defines.  Some cells are one color (0 times anything),
    on a gray background."""
    funcs = ["GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE",
             "GL_SUBTRACT"]
    others = [("GL_TEXTURE0", "GL_SRC_COLOR"), ("GL_PRIMARY_COLOR", "GL_SRC_COLOR"),
              ("GL_TEXTURE", "GL_ONE_MINUS_SRC_COLOR"), ("GL_CONSTANT", "GL_SRC_COLOR")]
    cases = []
    for f in funcs:
        for slot in range(3 if f == "GL_INTERPOLATE" else 2 if f != "GL_REPLACE" else 1):
            for op in ("GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR"):
                args = [others[(len(cases) + j) % 4] for j in range(3)]
                args[slot] = ("GL_TEXTURE5" if len(cases) % 3 == 2 else "GL_TEXTURE2", op)
                cases.append((f, tuple(args)))
    grid = Grid(len(cases), 7, 24)

    def scene(gl, glu):
        setup_view(gl)
        two_units(gl)
        gl.glClearColor(0.5, 0.5, 0.5, 0.5)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
        for i, (f, args) in enumerate(cases):
            grid.viewport(gl, i)
            combine(gl, f, "GL_MODULATE", args)
            quad(gl, units={1: UNIT1_COORDS})
    check_cells(backend, "crossbar_disabled", grid, scene,
                [_label(f[3:], args) for f, args in cases], min_colors=2)


SCALES = [(r, a) for r in (1.0, 2.0, 4.0) for a in (1.0, 2.0, 4.0)]


def test_combine_scales(backend):
    """GL_RGB_SCALE and GL_ALPHA_SCALE 1, 2, 4, equal and different, under
    functions that Mesa saturates (ADD, ADD_SIGNED, SUBTRACT, DOT3_RGBA:
    the clamp moves after the scale) and that it does not (MODULATE,
    INTERPOLATE)."""
    funcs = [("GL_MODULATE", "GL_MODULATE"), ("GL_ADD_SIGNED", "GL_ADD_SIGNED"),
             ("GL_INTERPOLATE", "GL_SUBTRACT"), ("GL_DOT3_RGBA", "GL_ADD"),
             ("GL_DOT3_RGB", "GL_INTERPOLATE")]
    some = [(1.0, 1.0), (2.0, 2.0), (4.0, 1.0), (1.0, 4.0)]
    cases = [(f, s) for f in funcs for s in (SCALES if f[0] in ("GL_MODULATE", "GL_ADD_SIGNED")
                                             else some)]
    grid = Grid(len(cases), 9, 24)
    rgb_args = (("GL_TEXTURE", "GL_SRC_COLOR"), ("GL_PREVIOUS", "GL_ONE_MINUS_SRC_COLOR"),
                ("GL_PRIMARY_COLOR", "GL_SRC_COLOR"))
    alpha_args = (("GL_TEXTURE", "GL_SRC_ALPHA"), ("GL_PRIMARY_COLOR", "GL_SRC_ALPHA"),
                  ("GL_CONSTANT", "GL_SRC_ALPHA"))

    def scene(gl, glu):
        setup_view(gl)
        two_units(gl)
        for i, ((r, a), (rs, as_)) in enumerate(cases):
            grid.viewport(gl, i)
            combine(gl, r, a, rgb_args, alpha_args, rs, as_)
            quad(gl, units={1: UNIT1_COORDS})
    labels = [f"{r}/{a} x{rs:g}/x{as_:g}" for (r, a), (rs, as_) in cases]
    check_cells(backend, "combine_scales", grid, scene, labels)


def test_combine_args_match(backend):
    """Mesa evaluates RGB and alpha as one vec4 when the functions are the
    same and each alpha argument reads what its RGB argument reads
    (ff_fragment_shader.cpp args_match), else in two parts: matching and
    non-matching arguments under each function, on unit 0 (PREVIOUS is
    the primary color there) and on unit 1."""
    t, p, c, q = "GL_TEXTURE", "GL_PREVIOUS", "GL_CONSTANT", "GL_PRIMARY_COLOR"
    sc, msc, sa, msa = ("GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA",
                        "GL_ONE_MINUS_SRC_ALPHA")
    variants = [
        # (rgb args, alpha args): matching ones first
        (((t, sc), (p, sc), (q, sa)), ((t, sa), (p, sa), (q, sa))),
        (((t, sa), (p, msc), (c, msa)), ((t, sa), (p, msa), (c, msa))),
        (((t, msc), (q, msa), (p, sa)), ((t, msa), (q, msa), (p, sa))),
        # a source differs / an operand of the other sense
        (((t, sc), (p, sc), (q, sa)), ((p, sa), (t, sa), (q, sa))),
        (((t, sc), (p, msc), (q, sa)), ((t, sa), (p, sa), (q, msa))),
        (((t, msa), (c, sc), (q, sa)), ((t, sa), (c, sa), (q, sa))),
    ]
    funcs = ["GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE",
             "GL_SUBTRACT"]
    cases = [(unit, f, v) for unit in (0, 1) for f in funcs for v in range(len(variants))
             if unit == 1 or f in ("GL_REPLACE", "GL_INTERPOLATE")]
    grid = Grid(len(cases), 12, 24)

    def scene(gl, glu):
        setup_view(gl)
        two_units(gl, unit0="GL_RGBA")
        for i, (unit, f, v) in enumerate(cases):
            grid.viewport(gl, i)
            if unit == 0 and i == 0:
                gl.glDisable(gl.GL_TEXTURE_2D)  # unit 1 off: unit 0 alone
                gl.glActiveTexture(gl.GL_TEXTURE0)
            elif unit == 1 and cases[i - 1][0] == 0:
                combine(gl, "GL_MODULATE", "GL_MODULATE", ((t, sc), (p, sc)), ((t, sa), (p, sa)))
                gl.glActiveTexture(gl.GL_TEXTURE1)
                gl.glEnable(gl.GL_TEXTURE_2D)
            combine(gl, f, f, *variants[v])
            quad(gl, units={1: UNIT1_COORDS})
    labels = [f"unit{u} {f} variant {v}" for u, f, v in cases]
    check_cells(backend, "combine_args_match", grid, scene, labels)



def depth_tex(gl, mode, seed=91, size=8):
    """A GL_DEPTH_COMPONENT texture (float depths) read as ``mode``
    (GL_DEPTH_TEXTURE_MODE), no comparison."""
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    _params(gl, gl.GL_TEXTURE_2D, gl.GL_NEAREST)
    depths = np.random.default_rng(seed).random((size, size), dtype=np.float32)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, size, size, 0,
                    gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, depths)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_DEPTH_TEXTURE_MODE, E(gl, mode))
    return name


def test_base_formats_under_combine_and_depth_modes(backend):
    """What each base format reads as (R, G, B, A) under GL_COMBINE, where no
    table applies (ALPHA's color is 0, LUMINANCE's and RGB's alpha 1,
    INTENSITY's alpha its intensity), with an env color outside [0, 1]
    (glTexEnv clamps it); then depth textures under the legacy modes, whose
    table row is that of their GL_DEPTH_TEXTURE_MODE (texstate.c
    update_tex_combine)."""
    formats = ["GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGB",
               "GL_RGBA"]
    depth_modes = ["GL_LUMINANCE", "GL_INTENSITY", "GL_ALPHA"]
    cases = [("combine", f, None) for f in formats]
    cases += [("depth", m, e) for m in depth_modes for e in ENV_MODES]
    grid = Grid(len(cases), 6, 24)

    def scene(gl, glu):
        setup_view(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        for i, (kind, fmt, mode) in enumerate(cases):
            grid.viewport(gl, i)
            if kind == "combine":
                tex2d(gl, fmt, seed=90 + i)
                gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (1.5, -0.5, 0.6, 2.0))
                combine(gl, "GL_INTERPOLATE", "GL_INTERPOLATE",
                        (("GL_TEXTURE", "GL_SRC_COLOR"), ("GL_CONSTANT", "GL_SRC_COLOR"),
                         ("GL_TEXTURE", "GL_SRC_ALPHA")),
                        (("GL_TEXTURE", "GL_SRC_ALPHA"), ("GL_PRIMARY_COLOR", "GL_SRC_ALPHA"),
                         ("GL_CONSTANT", "GL_SRC_ALPHA")))
            else:
                depth_tex(gl, fmt, seed=90 + i)
                gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, ENV_COLOR)
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, E(gl, mode))
            quad(gl)
    check_cells(backend, "formats_combine_depth", grid, scene,
                [f"{k} {f} {m or ''}" for k, f, m in cases])


COMPARE_FUNCS = ["GL_LEQUAL", "GL_GREATER", "GL_LESS", "GL_GEQUAL", "GL_NOTEQUAL"]


def test_shadow_comparison_under_env_modes(backend):
    """Depth textures with GL_COMPARE_R_TO_TEXTURE: the comparison's result
    read as GL_DEPTH_TEXTURE_MODE says (LUMINANCE, INTENSITY, ALPHA, RED),
    through each legacy env mode, NEAREST and LINEAR (a weighted sum of the
    four comparisons), r and q varying (the projective divide comes before
    the comparison); comparison functions in turn.  Cells of one comparison
    outcome show two colors."""
    cases = [(m, e, f) for m in ("GL_LUMINANCE", "GL_INTENSITY", "GL_ALPHA", "GL_RED")
             for e in ENV_MODES for f in ("GL_NEAREST", "GL_LINEAR")]
    grid = Grid(len(cases), 10, 24)
    rq = ((0.13, 1.3), (0.65, 1.1), (1.17, 1.4), (0.78, 0.9))

    def scene(gl, glu):
        setup_view(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, ENV_COLOR)
        for i, (m, e, f) in enumerate(cases):
            grid.viewport(gl, i)
            depth_tex(gl, m, seed=100 + i)
            _params(gl, gl.GL_TEXTURE_2D, E(gl, f))
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_MODE,
                               gl.GL_COMPARE_R_TO_TEXTURE)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_FUNC,
                               E(gl, COMPARE_FUNCS[i % len(COMPARE_FUNCS)]))
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, E(gl, e))
            gl.glBegin(gl.GL_QUADS)
            for k, (x, y) in enumerate(CORNERS):
                (s, t), (r, q) = TEXCOORDS[k], rq[k]
                gl.glColor4f(*COLORS[k])
                gl.glTexCoord4f(s * q, t * q, r * q * 0.8, q)
                gl.glVertex3f(x, y, 0.0)
            gl.glEnd()
    check_cells(backend, "shadow_env", grid, scene,
                [f"{m} {e} {f} {COMPARE_FUNCS[i % 5]}" for i, (m, e, f) in enumerate(cases)],
                min_colors=2)

def test_constant_color_and_coordinates(backend):
    """A color and texture coordinates set before glBegin are no varying
    inputs of the draw: Mesa's fragment program reads them from the current
    values (ff_fragment_shader.cpp get_gl_Color, load_texture) instead of
    interpolating them under the perspective; unit 0 in each env mode, unit
    1 DECAL."""
    grid = Grid(len(ENV_MODES) * 2, len(ENV_MODES), 24)

    def scene(gl, glu):
        setup_view(gl)
        two_units(gl, unit0="GL_RGBA", filt="GL_LINEAR")
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, ENV_COLOR)
        for i in range(grid.n):
            grid.viewport(gl, i)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE,
                         E(gl, ENV_MODES[i % len(ENV_MODES)]))
            gl.glColor4f(0.3 + 0.05 * i, 0.7, 0.45 - 0.03 * i, 0.55)
            gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.37 + 0.01 * i, 0.61)
            if i < len(ENV_MODES):  # unit 0's per vertex, unit 1's constant
                quad(gl, colors=None)
            else:  # unit 0's constant too
                gl.glTexCoord2f(0.43, 0.29 + 0.02 * i)
                quad(gl, colors=None, texcoords=None)
    labels = [f"{m} {'unit 0 per vertex' if i < 5 else 'all constant'}"
              for i, m in enumerate(ENV_MODES * 2)]
    check_cells(backend, "constant_inputs", grid, scene, labels, min_colors=2)

# -- multitexture --------------------------------------------------------------------
TARGET_CAPS = ["GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP"]
CUBE_COORDS = ((0.7, -0.5, 0.9), (-0.8, -0.3, 0.7), (-0.4, 0.9, -0.6), (0.9, 0.6, -0.5))
COORDS_3D = ((0.1, 0.2, 0.15), (0.95, 0.1, 0.4), (0.85, 0.9, 0.9), (0.05, 0.8, 0.6))


def reset_units(gl, n=8):
    """Every unit off, GL_MODULATE, identity texture matrix; unit 0 active."""
    for u in reversed(range(n)):
        gl.glActiveTexture(gl.GL_TEXTURE0 + u)
        for cap in TARGET_CAPS:
            gl.glDisable(E(gl, cap))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glLoadIdentity()
        gl.glMatrixMode(gl.GL_MODELVIEW)


def unit(gl, u, *caps, mode=None, color=None):
    gl.glActiveTexture(gl.GL_TEXTURE0 + u)
    for cap in caps:
        gl.glEnable(E(gl, cap))
    if mode is not None:
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, E(gl, mode))
    if color is not None:
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, color)


def test_multitexture_units_targets_and_priority(backend):
    """More than two units, each fed by glMultiTexCoord: 1D, 2D, 3D and cube
    map targets on different units, units enabled with gaps, a unit whose
    texture is incomplete (a mipmap filter, one level: as if off), a texture
    matrix on one unit; on one unit several targets at once (CUBE_MAP > 3D >
    2D > 1D), and an incomplete cube map over a complete 2D texture (Mesa
    takes the first complete one in that order: texstate.c
    update_ff_texture_state, where GL 2.1 section 3.8.16 would disable the
    unit); all eight units at once."""
    all_units = {u: UNIT1_COORDS if u % 2 else TEXCOORDS for u in range(1, 8)}
    all_units.update({3: COORDS_3D, 5: CUBE_COORDS})

    def chain(gl, gap=1):
        unit(gl, 0, "GL_TEXTURE_1D")
        if gap != 1:
            unit(gl, 1, "GL_TEXTURE_2D", mode="GL_DECAL")
        unit(gl, 3, "GL_TEXTURE_3D", mode="GL_BLEND", color=ENV_COLOR)
        unit(gl, 4, "GL_TEXTURE_2D")  # incomplete
        unit(gl, 5, "GL_TEXTURE_CUBE_MAP")
        combine(gl, "GL_ADD_SIGNED", "GL_MODULATE",
                (("GL_TEXTURE", "GL_SRC_COLOR"), ("GL_PREVIOUS", "GL_SRC_COLOR")))
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glRotatef(25.0, 0.2, 0.3, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)

    def priority(gl, caps, u=2):
        unit(gl, 0, "GL_TEXTURE_2D", mode="GL_REPLACE")
        unit(gl, u, *caps, mode="GL_MODULATE")

    def incomplete_cube(gl):
        priority(gl, ["GL_TEXTURE_2D", "GL_TEXTURE_CUBE_MAP"], u=6)

    def all_eight(gl):
        modes = ["GL_MODULATE", "GL_DECAL", "GL_ADD", "GL_BLEND"]
        for u in range(8):
            unit(gl, u, "GL_TEXTURE_2D", mode=modes[u % 4],
                 color=(0.1 * u, 1.0 - 0.1 * u, 0.5, 0.125 * u))
        unit(gl, 3, "GL_TEXTURE_3D", "GL_TEXTURE_1D", mode="GL_REPLACE")
        unit(gl, 5, "GL_TEXTURE_CUBE_MAP", mode="GL_DECAL")

    cases = [("1D, 3D, incomplete 2D, cube, gap at 1, 2", chain),
             ("the same, gap at 2", lambda gl: chain(gl, gap=2)),
             ("1D+2D", lambda gl: priority(gl, TARGET_CAPS[:2])),
             ("2D+3D", lambda gl: priority(gl, TARGET_CAPS[1:3])),
             ("3D+cube", lambda gl: priority(gl, TARGET_CAPS[2:])),
             ("1D+2D+3D+cube", lambda gl: priority(gl, TARGET_CAPS)),
             ("1D+3D", lambda gl: priority(gl, ["GL_TEXTURE_1D", "GL_TEXTURE_3D"])),
             ("incomplete cube over 2D", incomplete_cube),
             ("units 0-7", all_eight)]
    grid = Grid(len(cases), 3, 32)

    def scene(gl, glu):
        setup_view(gl)
        for u in range(8):  # every target bound to a texture of its own on every unit
            gl.glActiveTexture(gl.GL_TEXTURE0 + u)
            tex1d(gl, seed=30 + u)
            tex2d(gl, "GL_RGBA", seed=40 + u)
            tex3d(gl, seed=50 + u)
            texcube(gl, seed=60 + u)
        gl.glActiveTexture(gl.GL_TEXTURE4)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
        gl.glActiveTexture(gl.GL_TEXTURE6)
        texcube(gl, seed=66)
        gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, texels(6, 2, 2))  # faces of other sizes
        for i, (label, setup) in enumerate(cases):
            grid.viewport(gl, i)
            reset_units(gl)
            setup(gl)
            quad(gl, units=all_units)
    check_cells(backend, "multitexture", grid, scene, [label for label, _ in cases])



def _random_chains(seed, n):
    """``n`` cells of 1-3 units each, legacy modes and combiners at random
    (crossbar sources only of enabled units: see the test above)."""
    rng = np.random.default_rng(seed)

    def pick(seq):
        return seq[int(rng.integers(len(seq)))]
    cells = []
    for _ in range(n):
        units = []
        count = int(rng.integers(1, 4))
        sources = ["GL_TEXTURE", "GL_CONSTANT", "GL_PRIMARY_COLOR", "GL_PREVIOUS"] + \
            [f"GL_TEXTURE{k}" for k in range(count)]
        for _ in range(count):
            extra = (pick(FORMATS), pick(["GL_NEAREST", "GL_LINEAR"]),
                     tuple(float(v) for v in rng.random(4)))
            if rng.random() < 0.35:
                units.append(("legacy", pick(ENV_MODES)) + extra)
                continue
            rgb = tuple((pick(sources), pick(RGB_OPERANDS)) for _ in "012")
            alpha = tuple((pick(sources), pick(ALPHA_OPERANDS)) for _ in "012")
            units.append(("combine", (pick(RGB_FUNCS), pick(ALPHA_FUNCS), rgb, alpha,
                                      pick([1.0, 2.0, 4.0]), pick([1.0, 2.0, 4.0]))) + extra)
        cells.append(units)
    return cells


def test_random_chains(backend):
    """Seeded random chains of up to three units mixing legacy modes (over
    any base format) and combiners (any function, sources, operands and
    scales) with random env colors: how the units meet."""
    cells = _random_chains(20261215, 30)
    grid = Grid(len(cells), 10, 24)

    def scene(gl, glu):
        setup_view(gl)
        for i, units in enumerate(cells):
            grid.viewport(gl, i)
            reset_units(gl, 3)
            for u, (kind, how, fmt, filt, color) in enumerate(units):
                gl.glActiveTexture(gl.GL_TEXTURE0 + u)
                gl.glEnable(gl.GL_TEXTURE_2D)
                tex2d(gl, fmt, seed=200 + 3 * i + u, filt=filt)
                gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, color)
                if kind == "legacy":
                    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, E(gl, how))
                else:
                    combine(gl, *how)
            quad(gl, units={1: UNIT1_COORDS, 2: UNIT3_COORDS})
    check_cells(backend, "random_chains", grid, scene, [repr(c) for c in cells], min_colors=2)

# -- after the environments: the color sum; lighting, shading, primitives -----------
def bumpy_grid(gl, n=5, normals=True, colors=True, mode="GL_QUADS", facing=1.0):
    """An n x n grid of quads over the cell's quad, texture coordinates
    spread over TEXCOORDS' range, normals tilted per vertex so lighting
    varies (``facing``: the normals' z), vertex colors varying."""
    def vertex(i, j):
        u, v = i / n, j / n
        if colors:
            a = COLORS[(i + 2 * j) % 4]
            gl.glColor4f(a[0] * (1 - u) + u * 0.3, a[1], a[2] * (1 - v) + v * 0.7, a[3])
        if normals:
            gl.glNormal3f(0.35 * np.sin(3.1 * u + 1.3 * v), 0.3 * np.cos(2.3 * v - u), facing)
        gl.glTexCoord2f(-0.1 + 1.2 * u, -0.15 + 1.3 * v)
        gl.glVertex3f(-0.8 + 1.6 * u, -0.8 + 1.6 * v, 0.0)
    gl.glBegin(E(gl, mode))
    for i in range(n):
        for j in range(n):
            for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                vertex(i + di, j + dj)
    gl.glEnd()


def lit(gl, two_side=False, separate=True):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.4, 0.6, 1.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.7, 0.6, 0.5, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.6, 0.5, 0.4, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.6, 0.45, 0.7, 0.6))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.9, 0.4, 0.8))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, (0.1, 0.0, 0.3, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR
                     if separate else gl.GL_SINGLE_COLOR)


def test_lighting_shading_and_color_sum(backend):
    """Textures on lit surfaces: the secondary (specular) color added after
    the environment (GL_SEPARATE_SPECULAR_COLOR) under several env modes and
    a combiner, against GL_SINGLE_COLOR; two-sided lighting (back faces by
    glFrontFace(GL_CW), their normals reversed so the back is lit) with
    textures; flat shading (the provoking vertex's color, texture
    coordinates still interpolated) lit and unlit."""
    def env(mode):
        def setup(gl):
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, E(gl, mode))
        return setup

    def comb(gl):
        combine(gl, "GL_ADD_SIGNED", "GL_SUBTRACT",
                (("GL_TEXTURE", "GL_SRC_COLOR"), ("GL_PRIMARY_COLOR", "GL_SRC_COLOR")),
                (("GL_PRIMARY_COLOR", "GL_SRC_ALPHA"), ("GL_TEXTURE", "GL_SRC_ALPHA")),
                rgb_scale=2.0)

    cases = []
    for separate in (True, False):
        for name in ("GL_MODULATE", "GL_REPLACE", "GL_DECAL", "GL_BLEND", "GL_ADD"):
            cases.append((f"lit {name[3:]} separate={separate}", env(name), dict(
                separate=separate)))
        cases.append((f"lit COMBINE separate={separate}", comb, dict(separate=separate)))
    for two_side, back in ((True, False), (True, True), (False, True)):
        cases.append((f"two_side={two_side} back={back}", env("GL_MODULATE"),
                      dict(two_side=two_side, back=back)))
    cases.append(("two-sided back, ADD", env("GL_ADD"), dict(two_side=True, back=True)))
    cases.append(("flat lit separate", env("GL_MODULATE"), dict(flat=True)))
    cases.append(("flat lit BLEND", env("GL_BLEND"), dict(flat=True, separate=False)))
    cases.append(("flat unlit DECAL", env("GL_DECAL"), dict(flat=True, light=False)))
    cases.append(("flat unlit COMBINE", comb, dict(flat=True, light=False)))
    grid = Grid(len(cases), 6, 32)

    def scene(gl, glu):
        setup_view(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        tex2d(gl, "GL_RGBA", seed=71, size=4, filt="GL_LINEAR")
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, ENV_COLOR)
        for i, (label, setup, opts) in enumerate(cases):
            grid.viewport(gl, i)
            setup(gl)
            if opts.get("light", True):
                lit(gl, opts.get("two_side", False), opts.get("separate", True))
            else:
                gl.glDisable(gl.GL_LIGHTING)
            gl.glShadeModel(gl.GL_FLAT if opts.get("flat") else gl.GL_SMOOTH)
            back = opts.get("back", False)
            gl.glFrontFace(gl.GL_CW if back else gl.GL_CCW)
            bumpy_grid(gl, colors=not opts.get("light", True), facing=-1.0 if back else 1.0)
        gl.glFrontFace(gl.GL_CCW)
    check_cells(backend, "lighting_color_sum", grid, scene, [c[0] for c in cases])


def test_textured_primitives(backend):
    """Textured polygons, fans and quad strips whose coordinates no affine map
    gives (the triangulation shows), a polygon from coordinate arrays of
    two units; GL_LINES, GL_LINE_STRIP (widths 1 and 3) and GL_POINTS
    (sizes 1 and 4: a point takes its vertex's coordinates), and polygons
    drawn through the unfilled pass (glPolygonMode GL_LINE and GL_POINT,
    front and back different): each vertex's texture coordinates handed on
    to the outline, on two units with a combiner, and when clipped."""
    def prims(mode, width=1.0, size=1.0):
        def draw(gl):
            gl.glLineWidth(width)
            gl.glPointSize(size)
            bumpy_grid(gl, n=6, normals=False, mode=mode)
        return draw

    def unfilled(front, back, cw=False, clip=False):
        def draw(gl):
            gl.glPolygonMode(gl.GL_FRONT, E(gl, front))
            gl.glPolygonMode(gl.GL_BACK, E(gl, back))
            if cw:
                gl.glFrontFace(gl.GL_CW)
            if clip:
                gl.glMatrixMode(gl.GL_PROJECTION)
                gl.glPushMatrix()
                gl.glScalef(1.6, 1.6, 1.0)
                gl.glMatrixMode(gl.GL_MODELVIEW)
            bumpy_grid(gl, n=5, normals=False)
            quad(gl, units={1: UNIT1_COORDS})
            if clip:
                gl.glMatrixMode(gl.GL_PROJECTION)
                gl.glPopMatrix()
                gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glFrontFace(gl.GL_CCW)
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        return draw

    def ring(gl, mode, n=7):
        """An n-gon (as GL_POLYGON / GL_TRIANGLE_FAN) or a ring of quads
        (GL_QUAD_STRIP) with coordinates no affine map gives, both units'."""
        gl.glBegin(E(gl, mode))
        for k in range(n if mode != "GL_QUAD_STRIP" else 2 * n):
            a = 2 * np.pi * (k // 2 if mode == "GL_QUAD_STRIP" else k) / n
            rad = 0.85 if mode != "GL_QUAD_STRIP" or k % 2 else 0.4
            x, y = rad * np.cos(a), rad * np.sin(a)
            gl.glColor4f(*COLORS[k % 4])
            gl.glTexCoord2f(0.5 + x * (0.7 + 0.3 * y), 0.5 + y * y)
            gl.glMultiTexCoord2f(gl.GL_TEXTURE1, x * x - 0.1, 0.6 * y + 0.1 * k)
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()

    def arrays(gl):
        """glDrawArrays with each unit's coordinate array (glClientActiveTexture)."""
        k = np.arange(12)
        a = 2 * np.pi * k / 12
        rad = np.where(k % 2, 0.85, 0.8)  # (convex: 0.8 > 0.85 cos 30)
        pos = np.stack([rad * np.cos(a), rad * np.sin(a), 0 * a], -1).astype(np.float32)
        tc0 = np.stack([0.5 + pos[:, 0] * 0.9, 0.4 + pos[:, 1] ** 2], -1).astype(np.float32)
        tc1 = np.stack([pos[:, 1] * 1.2, pos[:, 0] * pos[:, 1] + 0.3], -1).astype(np.float32)
        col = np.array([COLORS[i % 4] for i in k], np.float32)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
        gl.glColorPointer(4, gl.GL_FLOAT, 0, col)
        for u, tc in ((0, tc0), (1, tc1)):
            gl.glClientActiveTexture(gl.GL_TEXTURE0 + u)
            gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
            gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, tc)
        gl.glDrawArrays(gl.GL_POLYGON, 0, 12)
        for u in (1, 0):
            gl.glClientActiveTexture(gl.GL_TEXTURE0 + u)
            gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    cases = [("polygon", lambda gl: ring(gl, "GL_POLYGON")),
             ("fan", lambda gl: ring(gl, "GL_TRIANGLE_FAN", 9)),
             ("quad strip", lambda gl: ring(gl, "GL_QUAD_STRIP", 8)),
             ("arrays, two units", arrays),
             ("polygon, flat", lambda gl: (gl.glShadeModel(gl.GL_FLAT), ring(gl, "GL_POLYGON"),
                                           gl.glShadeModel(gl.GL_SMOOTH))),
             ("lines", prims("GL_LINES")), ("line strip", prims("GL_LINE_STRIP")),
             ("wide lines", prims("GL_LINES", width=3.0)),
             ("line loop", prims("GL_LINE_LOOP")),
             ("points", prims("GL_POINTS")), ("big points", prims("GL_POINTS", size=4.0)),
             ("fill/line", unfilled("GL_LINE", "GL_POINT")),
             ("back: point/line", unfilled("GL_POINT", "GL_LINE", cw=True)),
             ("line, clipped", unfilled("GL_LINE", "GL_LINE", clip=True)),
             ("point, clipped", unfilled("GL_POINT", "GL_POINT", clip=True))]
    grid = Grid(len(cases), 5, 32)

    def scene(gl, glu):
        setup_view(gl)
        two_units(gl, unit0="GL_RGB", filt="GL_LINEAR")
        combine(gl, "GL_INTERPOLATE", "GL_ADD",
                (("GL_TEXTURE", "GL_SRC_COLOR"), ("GL_PREVIOUS", "GL_SRC_COLOR"),
                 ("GL_TEXTURE0", "GL_SRC_COLOR")),
                (("GL_TEXTURE", "GL_SRC_ALPHA"), ("GL_PREVIOUS", "GL_SRC_ALPHA")))
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.3, 0.6)  # what the grids' vertices keep
        for i, (label, draw) in enumerate(cases):
            grid.viewport(gl, i)
            draw(gl)
    check_cells(backend, "textured_prims", grid, scene, [c[0] for c in cases])


def test_textured_display_lists(backend):
    """Texturing compiled into display lists (GL 2.1 section 5.4): a list
    binding a texture, loading its image (the pixels read at compile time),
    setting its parameters, the env mode and color and a combiner on unit 1,
    and drawing; called after the texture was changed outside (its image
    reloaded by the list), a list that only draws (the current texture, as
    changed), lists nested, and one compiled with GL_COMPILE_AND_EXECUTE."""
    grid = Grid(6, 3, 32)

    def scene(gl, glu):
        setup_view(gl)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glEnable(gl.GL_TEXTURE_2D)
        tex2d(gl, "GL_LUMINANCE", seed=81)
        t1, t2 = gl.glGenTextures(2)
        data = texels(82, 8, 8)
        base = gl.glGenLists(3)
        draw, setup, both = base, base + 1, base + 2
        gl.glNewList(setup, gl.GL_COMPILE)
        gl.glActiveTexture(gl.GL_TEXTURE1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, t1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, data)
        _params(gl, gl.GL_TEXTURE_2D, gl.GL_LINEAR, gl.GL_MIRRORED_REPEAT)
        gl.glEnable(gl.GL_TEXTURE_2D)
        combine(gl, "GL_ADD_SIGNED", "GL_INTERPOLATE",
                (("GL_TEXTURE", "GL_SRC_COLOR"), ("GL_PREVIOUS", "GL_SRC_COLOR")),
                (("GL_TEXTURE", "GL_SRC_ALPHA"), ("GL_PRIMARY_COLOR", "GL_SRC_ALPHA"),
                 ("GL_CONSTANT", "GL_SRC_ALPHA")))
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, ENV_COLOR)
        gl.glEndList()
        data[:] = 0  # (the list has its own copy)
        gl.glNewList(draw, gl.GL_COMPILE)
        quad(gl, units={1: UNIT1_COORDS})
        gl.glEndList()
        gl.glNewList(both, gl.GL_COMPILE)
        gl.glCallList(setup)
        gl.glCallList(draw)
        gl.glEndList()

        grid.viewport(gl, 0)
        gl.glCallList(setup)
        gl.glCallList(draw)
        grid.viewport(gl, 1)  # the texture changed outside the lists
        gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 1, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                           texels(83, 4, 4))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, gl.GL_MODULATE)
        gl.glCallList(draw)
        grid.viewport(gl, 2)  # reloaded by the list
        gl.glCallList(both)
        grid.viewport(gl, 3)  # another texture, env mode: the list's draw only
        gl.glBindTexture(gl.GL_TEXTURE_2D, t2)
        tex2d(gl, "GL_INTENSITY", seed=84, name=t2)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_BLEND)
        gl.glCallList(draw)
        grid.viewport(gl, 4)  # compiled and executed at once
        n = gl.glGenLists(1)
        gl.glNewList(n, gl.GL_COMPILE_AND_EXECUTE)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_ADD)
        gl.glActiveTexture(gl.GL_TEXTURE1)
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glCallList(draw)
        gl.glEndList()
        grid.viewport(gl, 5)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glCallList(both)
    labels = ["setup + draw", "changed outside", "reloaded", "other texture, BLEND",
              "compile and execute", "again"]
    check_cells(backend, "texture_lists", grid, scene, labels)


# -- program keys --------------------------------------------------------------------
def test_texture_values_never_compile(backend):
    """The program key holds what changes the code's shape (Mesa's
    ff_fragment_shader.cpp state_key): a texture's contents, size and
    filters, the env color, the texture matrix, another texture of the same
    target and base format, and under GL_COMBINE any base format, compile
    nothing; the env mode, a combiner's function, source, operand or scale,
    the base format under a legacy mode, the target, a unit enabled or left
    incomplete do, once each (the same state again is a cache hit)."""
    import fixedfunc
    ctx = fixedfunc.headless(32, 32, backend=backend)
    try:
        _count_compiles(ctx)
    finally:
        ctx.release()


def _count_compiles(ctx):
    from fixedfunc import gl

    def frame():
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        quad(gl, units={1: UNIT1_COORDS})
        gl.glFinish()

    setup_view(gl)
    two_units(gl)
    frame()
    compiled = ctx.stats["compiles"]
    assert compiled >= 1
    t1 = gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)
    values = [
        lambda: gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 2, 2, gl.GL_RGBA,
                                   gl.GL_UNSIGNED_BYTE, texels(5, 2, 2)),
        lambda: tex2d(gl, "GL_RGBA", seed=6, size=16, name=t1),
        lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR),
        lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S,
                                   gl.GL_MIRRORED_REPEAT),
        lambda: gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (1, 0, 0.5, 0.25)),
        lambda: (gl.glMatrixMode(gl.GL_TEXTURE), gl.glRotatef(30, 0, 0, 1),
                 gl.glMatrixMode(gl.GL_MODELVIEW)),
        lambda: tex2d(gl, "GL_RGBA", seed=7),  # another texture object
        lambda: tex2d(gl, 4, seed=8),  # the same base format
    ]
    for change in values:
        change()
        frame()
        assert ctx.stats["compiles"] == compiled, change
    # (change, whether its key is new: a key met before is a cache hit)
    shapes = [
        (lambda: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL), 1),
        (lambda: tex2d(gl, "GL_RGB", seed=9), 1),  # DECAL of RGB: REPLACE
        (lambda: combine(gl, "GL_MODULATE", "GL_MODULATE"), 0),  # RGBA's MODULATE, the first key
        (lambda: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, gl.GL_ADD_SIGNED), 1),
        (lambda: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE1_ALPHA, gl.GL_CONSTANT), 1),
        (lambda: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_OPERAND0_RGB, gl.GL_SRC_ALPHA), 1),
        (lambda: gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE, 2.0), 1),
        (lambda: (gl.glEnable(gl.GL_TEXTURE_3D), tex3d(gl)), 1),  # 3D over 2D
        (lambda: gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MIN_FILTER,
                                    gl.GL_NEAREST_MIPMAP_NEAREST), 0),  # incomplete: 2D again
        (lambda: (gl.glActiveTexture(gl.GL_TEXTURE2), gl.glEnable(gl.GL_TEXTURE_2D),
                  tex2d(gl), gl.glActiveTexture(gl.GL_TEXTURE1)), 1),
    ]
    for k, (change, new) in enumerate(shapes):
        change()
        frame()
        compiled += new
        assert ctx.stats["compiles"] == compiled, k
    compiled = ctx.stats["compiles"]
    # Under GL_COMBINE the base format does not count; values still do not.
    for change in [lambda: tex2d(gl, "GL_LUMINANCE", seed=10),
                   lambda: tex2d(gl, "GL_ALPHA", seed=11),
                   lambda: gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_ALPHA_SCALE, 1.0),
                   lambda: gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR,
                                         (0, 1, 0, 1))]:
        change()
        frame()
        assert ctx.stats["compiles"] == compiled, change
    # Back to the first state: cached.
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glActiveTexture(gl.GL_TEXTURE2)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glDisable(gl.GL_TEXTURE_3D)
    tex2d(gl, "GL_RGBA", seed=12)
    frame()
    assert ctx.stats["compiles"] == compiled
