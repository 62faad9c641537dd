"""Texture sampling against Mesa's compatibility profile (issue 10): the
filters, wrap modes, border colors and bordered images, mipmap chains
(per-level images, GL_GENERATE_MIPMAP), BASE/MAX_LEVEL, MIN/MAX_LOD and
the texture's and the unit's LOD bias, incomplete textures, the 1D, 3D and
cube map targets and depth textures (DEPTH_TEXTURE_MODE, every compare
function, a shadow map through texgen and the texture matrix).

llvmpipe samples Mesa's fixed-function program and fixedfunc's with the
same code, so the same sampler state and the same coordinates give the same
texels: the frames are compared exactly.  Each frame is a grid of tiles
(one viewport each) so that a mismatch names its case by where it is:
the tile order is given by each test's table.
"""
import numpy as np
import pytest

from fixedfunc import testing

EXACT = dict(max_off_fraction=0.0, off_threshold=0)
TILE = 32

MIN_FILTERS = ("GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST",
               "GL_LINEAR_MIPMAP_NEAREST", "GL_NEAREST_MIPMAP_LINEAR",
               "GL_LINEAR_MIPMAP_LINEAR")
WRAPS = ("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER",
         "GL_MIRRORED_REPEAT")
BORDER = (0.25, 0.875, 0.5, 1.0)


def texels(shape, seed):
    """Seeded random RGBA bytes, opaque."""
    a = np.random.RandomState(seed).randint(0, 256, tuple(shape) + (4,)).astype(np.uint8)
    a[..., 3] = 255
    return a.tobytes()


def level_texels(size, level, comps=4):
    """A level's texels: a checker of two colors of its own (levels apart
    by color, texels apart by the checker)."""
    rng = np.random.RandomState(100 + level)
    c0, c1 = rng.randint(0, 256, (2, 4))
    w, h = size
    yy, xx = np.mgrid[0:h, 0:w]
    a = np.where(((xx + yy) % 2 == 0)[..., None], c0, c1).astype(np.uint8)
    a[..., 3] = 255
    return a[..., :comps].tobytes()


def tiles(gl, columns, rows, draw):
    """``draw(i)`` in the viewport of tile i (row-major from the bottom left)."""
    for i in range(columns * rows):
        gl.glViewport((i % columns) * TILE, (i // columns) * TILE, TILE, TILE)
        draw(i)


def receding(gl, lo=-1.5, hi=2.5, tex=None):
    """A plane leaning away under a perspective, its coordinates running
    from ``lo`` to ``hi``: magnified at the bottom, minified at the top.
    ``tex(s, t)`` issues a corner's coordinates (default glTexCoord2f)."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, -0.35, -1.6)
    gl.glRotatef(-72.0, 1.0, 0.0, 0.0)
    tex = tex or gl.glTexCoord2f
    gl.glBegin(gl.GL_QUADS)
    for sx, sy in ((0, 0), (1, 0), (1, 1), (0, 1)):
        tex(lo + (hi - lo) * sx, lo + (hi - lo) * sy)
        gl.glVertex3f(-1.0 + 2.0 * sx, -1.0 + 8.0 * sy, 0.0)
    gl.glEnd()


def flat_quad(gl, lo=-0.75, hi=1.75, tex=None):
    """A screen-aligned quad with coordinates from ``lo`` to ``hi``."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    tex = tex or gl.glTexCoord2f
    gl.glBegin(gl.GL_QUADS)
    for sx, sy in ((0, 0), (1, 0), (1, 1), (0, 1)):
        tex(lo + (hi - lo) * sx, lo + (hi - lo) * sy)
        gl.glVertex2f(-1.0 + 2.0 * sx, -1.0 + 2.0 * sy)
    gl.glEnd()


def new_texture(gl, target="GL_TEXTURE_2D"):
    name = gl.glGenTextures(1)
    gl.glBindTexture(getattr(gl, target), name)
    return name


def params(gl, target="GL_TEXTURE_2D", **kw):
    """glTexParameter by GL name (values: GL names, numbers, tuples)."""
    t = getattr(gl, target)
    for pname, value in kw.items():
        p = getattr(gl, "GL_TEXTURE_" + pname.upper(), None) or getattr(gl, "GL_" + pname.upper())
        if isinstance(value, str):
            gl.glTexParameteri(t, p, getattr(gl, value))
        elif isinstance(value, tuple):
            gl.glTexParameterfv(t, p, value)
        elif isinstance(value, float):
            gl.glTexParameterf(t, p, value)
        else:
            gl.glTexParameteri(t, p, value)


def check_frame(check, scene, columns, rows, **kw):
    expected, _ = check(scene, TILE * columns, TILE * rows, **dict(EXACT, **kw))
    assert not testing.image_is_blank(expected)
    return expected


# -- filters and wraps -----------------------------------------------------------
@pytest.mark.parametrize("min_filter", MIN_FILTERS)
def test_filters_and_wraps(check, min_filter):
    """Columns: the five wrap modes on S and T; rows: GL_NEAREST and
    GL_LINEAR magnification.  A random 8x8 texture with generated mipmaps
    on a receding plane, coordinates from -1.5 to 2.5 (GL_CLAMP and
    CLAMP_TO_BORDER meet the non-black border color there)."""
    data = texels((8, 8), 1)

    def scene(gl, glu):
        gl.glEnable(gl.GL_TEXTURE_2D)

        def draw(i):
            new_texture(gl)
            params(gl, generate_mipmap=1)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, data)
            wrap = WRAPS[i % 5]
            params(gl, min_filter=min_filter, mag_filter=("GL_NEAREST", "GL_LINEAR")[i // 5],
                   wrap_s=wrap, wrap_t=wrap, border_color=BORDER)
            receding(gl)
        tiles(gl, 5, 2, draw)
    check_frame(check, scene, 5, 2)


def test_mixed_wraps_and_formats(check):
    """S and T wrapped differently (GL_CLAMP on one axis only), and
    GL_CLAMP's border color through the base formats' swizzles (LUMINANCE,
    ALPHA, INTENSITY, LUMINANCE_ALPHA, RGB) under linear filtering."""
    data = texels((8, 8), 2)
    cases = [("GL_CLAMP", "GL_REPEAT", "GL_RGBA"), ("GL_MIRRORED_REPEAT", "GL_CLAMP", "GL_RGBA"),
             ("GL_CLAMP_TO_BORDER", "GL_CLAMP_TO_EDGE", "GL_RGBA"),
             ("GL_CLAMP", "GL_CLAMP_TO_BORDER", "GL_RGBA"),
             ("GL_CLAMP", "GL_CLAMP", "GL_LUMINANCE"), ("GL_CLAMP", "GL_CLAMP", "GL_ALPHA"),
             ("GL_CLAMP", "GL_CLAMP", "GL_INTENSITY"),
             ("GL_CLAMP", "GL_CLAMP", "GL_LUMINANCE_ALPHA"),
             ("GL_CLAMP_TO_BORDER", "GL_CLAMP", "GL_RGB"), ("GL_CLAMP", "GL_CLAMP", "GL_RGB")]

    def scene(gl, glu):
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glColor4f(1.0, 0.75, 0.5, 0.75)

        def draw(i):
            ws, wt, internal = cases[i]
            new_texture(gl)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, internal), 8, 8, 0, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, data)
            params(gl, min_filter="GL_LINEAR", mag_filter="GL_LINEAR", wrap_s=ws, wrap_t=wt,
                   border_color=(0.25, 0.875, 0.5, 0.625))
            flat_quad(gl, -0.6, 1.6)
        tiles(gl, 5, 2, draw)
    check_frame(check, scene, 5, 2)


def test_bordered_images(check):
    """Images with a one-texel border (border=1, (w+2) x (h+2) texels).
    Mesa's state tracker strips the border (StripTextureBorder) and samples
    the border *color* where the spec samples border texels: GL_CLAMP and
    CLAMP_TO_BORDER under linear filtering show the color, not the texels.
    Columns: the wrap modes; rows: nearest and linear filtering."""
    data = texels((10, 10), 3)

    def scene(gl, glu):
        gl.glEnable(gl.GL_TEXTURE_2D)

        def draw(i):
            new_texture(gl)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 10, 10, 1, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, data)
            f = ("GL_NEAREST", "GL_LINEAR")[i // 5]
            params(gl, min_filter=f, mag_filter=f, wrap_s=WRAPS[i % 5], wrap_t=WRAPS[i % 5],
                   border_color=BORDER)
            flat_quad(gl, -0.4, 1.4)
        tiles(gl, 5, 2, draw)
    check_frame(check, scene, 5, 2)


# -- mipmaps and the level of detail ------------------------------------------------
def _chain(gl, size=16, levels=None, internal="GL_RGBA", skip=(), sizes=None, formats=None):
    """Levels 0.. of a mip chain from glTexImage2D, each its own checker."""
    n = size.bit_length() if levels is None else levels
    for level in range(n):
        if level in skip:
            continue
        s = max(size >> level, 1)
        w, h = sizes.get(level, (s, s)) if sizes else (s, s)
        fmt = formats.get(level, internal) if formats else internal
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, getattr(gl, fmt), w, h, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, level_texels((w, h), level))


LOD_CASES = [
    dict(),                                          # the whole chain
    dict(base_level=1),
    dict(max_level=2),
    dict(base_level=1, max_level=2),
    dict(min_lod=1.5),
    dict(max_lod=1.25),
    dict(min_lod=-2.0, max_lod=0.5),
    dict(lod_bias=1.3),
    dict(lod_bias=-0.7),
    dict(lod_bias=0.6, unit_bias=0.9),              # Mesa adds the two
    dict(unit_bias=-1.5),
    dict(lod_bias=0.7 / 256, unit_bias=0.7 / 256),  # each quantized to 1/256 first
    dict(lod_bias=20.0),                             # clamped to 16
    dict(base_level=2, min_lod=0.5, lod_bias=0.25),
    dict(generate=True),                             # the chain from GL_GENERATE_MIPMAP
    dict(generate=True, base_level=1),
]


@pytest.mark.parametrize("min_filter", ["GL_LINEAR_MIPMAP_LINEAR", "GL_NEAREST_MIPMAP_NEAREST"])
def test_mipmap_levels_and_lod(check, min_filter):
    """A 16x16 chain whose levels differ in color, on receding planes; the
    tiles as LOD_CASES lists them (unit_bias: glTexEnvf(GL_TEXTURE_FILTER_CONTROL,
    GL_TEXTURE_LOD_BIAS); generate: level 0 only, GL_GENERATE_MIPMAP)."""
    base = texels((16, 16), 4)

    def scene(gl, glu):
        gl.glEnable(gl.GL_TEXTURE_2D)

        def draw(i):
            case = dict(LOD_CASES[i])
            new_texture(gl)
            if case.pop("generate", False):
                params(gl, generate_mipmap=1)
                gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA,
                                gl.GL_UNSIGNED_BYTE, base)
            else:
                _chain(gl)
            gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS,
                         case.pop("unit_bias", 0.0))
            params(gl, min_filter=min_filter, mag_filter="GL_LINEAR",
                   **{k: float(v) if k.endswith(("lod", "bias")) else v
                      for k, v in case.items()})
            receding(gl, -2.0, 3.0)
        tiles(gl, 4, 4, draw)
    check_frame(check, scene, 4, 4)


INCOMPLETE = [
    dict(skip=(2,)),                                 # a level missing
    dict(sizes={3: (3, 2)}),                         # a level of the wrong size
    dict(formats={1: "GL_RGB"}),                     # a level of another format
    dict(base_level=1, max_level=0),                 # MAX_LEVEL < BASE_LEVEL
    dict(base_level=6),                              # BASE_LEVEL past the images
    dict(skip=(2,), min_filter="GL_LINEAR"),         # complete without mipmaps
    dict(base_level=1, max_level=0, min_filter="GL_NEAREST"),
    dict(skip=(2,), max_level=1),                    # the missing level past MAX_LEVEL
    dict(sizes={0: (16, 8)}, levels=5),              # a non-square chain, complete
    dict(sizes={0: (0, 0)}),                         # an empty base image
]


def test_incomplete_textures(check):
    """An incomplete texture disables its unit (GL 2.1 section 3.8.10): the
    quad shows its vertex color, which GL_MODULATE would otherwise darken.
    Tiles as INCOMPLETE lists them (level images of a 16x16 chain left out,
    resized or of another format; the levels that sampling uses)."""
    def scene(gl, glu):
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glColor3f(0.5, 0.75, 1.0)

        def draw(i):
            case = dict(INCOMPLETE[i])
            new_texture(gl)
            sizes = case.pop("sizes", None)
            if sizes and 0 in sizes and sizes[0] != (0, 0):
                sizes = {lv: (max(16 >> lv, 1), max(8 >> lv, 1)) for lv in range(5)}
            _chain(gl, levels=case.pop("levels", None), skip=case.pop("skip", ()),
                   sizes=sizes, formats=case.pop("formats", None))
            params(gl, min_filter=case.pop("min_filter", "GL_NEAREST_MIPMAP_NEAREST"),
                   mag_filter="GL_NEAREST", **case)
            receding(gl, -1.0, 2.0)
        tiles(gl, 5, 2, draw)
    check_frame(check, scene, 5, 2)


# -- other targets ------------------------------------------------------------------
def test_1d_textures(check):
    """GL_TEXTURE_1D: the wrap modes (columns) under nearest and linear
    filtering with generated mipmaps (rows: GL_NEAREST_MIPMAP_NEAREST/GL_NEAREST,
    GL_LINEAR_MIPMAP_LINEAR/GL_LINEAR); a bordered 1D image beside."""
    data = texels((16,), 5)

    def scene(gl, glu):
        gl.glEnable(gl.GL_TEXTURE_1D)

        def draw(i):
            new_texture(gl, "GL_TEXTURE_1D")
            params(gl, "GL_TEXTURE_1D", generate_mipmap=1)
            if i in (5, 11):
                gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 18, 1, gl.GL_RGBA,
                                gl.GL_UNSIGNED_BYTE, texels((18,), 6))
            else:
                gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 16, 0, gl.GL_RGBA,
                                gl.GL_UNSIGNED_BYTE, data)
            lin = i >= 6
            params(gl, "GL_TEXTURE_1D",
                   min_filter="GL_LINEAR_MIPMAP_LINEAR" if lin else "GL_NEAREST_MIPMAP_NEAREST",
                   mag_filter="GL_LINEAR" if lin else "GL_NEAREST",
                   wrap_s=WRAPS[i % 6] if i % 6 < 5 else "GL_CLAMP", border_color=BORDER)
            receding(gl, tex=lambda s, t: gl.glTexCoord2f(s + 0.3 * t, t))
        tiles(gl, 6, 2, draw)
    check_frame(check, scene, 6, 2)


def test_3d_textures(check):
    """GL_TEXTURE_3D: the wrap modes on R (columns) with S and T repeating,
    nearest and linear filtering (rows); r runs along the plane."""
    data = texels((4, 8, 8), 7)

    def scene(gl, glu):
        gl.glEnable(gl.GL_TEXTURE_3D)

        def draw(i):
            new_texture(gl, "GL_TEXTURE_3D")
            gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 8, 8, 4, 0, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, data)
            f = ("GL_NEAREST", "GL_LINEAR")[i // 5]
            params(gl, "GL_TEXTURE_3D", min_filter=f, mag_filter=f, wrap_s="GL_REPEAT",
                   wrap_t="GL_CLAMP", wrap_r=WRAPS[i % 5], border_color=BORDER)
            receding(gl, tex=lambda s, t: gl.glTexCoord3f(s * 0.5, t * 0.25, t * 0.6 - 0.3))
        tiles(gl, 5, 2, draw)
    check_frame(check, scene, 5, 2)


def _cube_faces(gl, size=8, seed=10):
    """Six faces, each a random image tinted by a color of its own."""
    tints = [(1, 0.3, 0.3), (0.3, 1, 0.3), (0.3, 0.3, 1), (1, 1, 0.3), (1, 0.3, 1), (0.3, 1, 1)]
    for k, face in enumerate(range(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X,
                                   gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + 6)):
        a = np.frombuffer(texels((size, size), seed + k), np.uint8).reshape(size, size, 4)
        a = (a * np.array(tints[k] + (1,))).astype(np.uint8)
        gl.glTexImage2D(face, 0, gl.GL_RGBA, size, size, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        a.tobytes())


def test_cube_map_reflection(check):
    """A cube map whose faces differ, on a sphere through GL_REFLECTION_MAP
    and GL_NORMAL_MAP texgen (tiles: reflection nearest, reflection linear
    with generated mipmaps, normal map linear, reflection under a rotated
    texture matrix, then GL_CLAMP and CLAMP_TO_BORDER under linear
    filtering: each face filtered on its own, its edges meeting the border
    color)."""
    import geometry

    def scene(gl, glu):
        new_texture(gl, "GL_TEXTURE_CUBE_MAP")
        params(gl, "GL_TEXTURE_CUBE_MAP", generate_mipmap=1)
        _cube_faces(gl)
        gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
        gl.glEnable(gl.GL_DEPTH_TEST)
        for c in ("S", "T", "R"):
            gl.glEnable(getattr(gl, "GL_TEXTURE_GEN_" + c))

        def draw(i):
            f = ("GL_NEAREST", "GL_LINEAR_MIPMAP_LINEAR", "GL_LINEAR", "GL_LINEAR", "GL_LINEAR",
                 "GL_LINEAR")[i]
            wrap = ("GL_REPEAT",) * 4 + ("GL_CLAMP", "GL_CLAMP_TO_BORDER")
            params(gl, "GL_TEXTURE_CUBE_MAP", min_filter=f,
                   mag_filter="GL_NEAREST" if i == 0 else "GL_LINEAR", wrap_s=wrap[i],
                   wrap_t=wrap[i], wrap_r=wrap[i], border_color=BORDER)
            mode = gl.GL_NORMAL_MAP if i == 2 else gl.GL_REFLECTION_MAP
            for c in (gl.GL_S, gl.GL_T, gl.GL_R):
                gl.glTexGeni(c, gl.GL_TEXTURE_GEN_MODE, mode)
            gl.glMatrixMode(gl.GL_TEXTURE)
            gl.glLoadIdentity()
            if i == 3:
                gl.glRotatef(50.0, 0.3, 1.0, 0.2)
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadIdentity()
            gl.glTranslatef(0.0, 0.0, -2.2)
            gl.glRotatef(25.0, 1.0, 0.0, 0.0)
            geometry.sphere(gl, radius=0.9, stacks=10, slices=14)
        tiles(gl, 3, 2, draw)
    check_frame(check, scene, 3, 2)


# -- depth textures -------------------------------------------------------------------
COMPARE_FUNCS = ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
                 "GL_GEQUAL", "GL_ALWAYS")


def _depth_ramp(gl, size=16):
    """A depth texture whose values run along s (and a little along t)."""
    yy, xx = np.mgrid[0:size, 0:size]
    d = ((xx + 0.25 * yy) / (1.25 * size)).astype(np.float32)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, size, size, 0,
                    gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, d.tobytes())


def test_depth_texture_modes(check):
    """Depth textures through GL_DEPTH_TEXTURE_MODE (rows: LUMINANCE,
    INTENSITY, ALPHA) without comparison (column 0) and with
    GL_COMPARE_R_TO_TEXTURE under each compare function (columns 1-8);
    r runs against the ramp, the environment GL_MODULATE over a color, and
    the frame's alpha channel is compared too."""
    def scene(gl, glu):
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glColor4f(1.0, 0.75, 0.5, 1.0)

        def draw(i):
            col, row = i % 9, i // 9
            new_texture(gl)
            _depth_ramp(gl)
            params(gl, min_filter="GL_NEAREST", mag_filter="GL_NEAREST",
                   depth_texture_mode=("GL_LUMINANCE", "GL_INTENSITY", "GL_ALPHA")[row])
            if col:
                params(gl, compare_mode="GL_COMPARE_R_TO_TEXTURE",
                       compare_func=COMPARE_FUNCS[col - 1])
            flat_quad(gl, 0.0, 1.0, tex=lambda s, t: gl.glTexCoord3f(s, t, 1.0 - s))
        tiles(gl, 9, 3, draw)
    check_frame(check, scene, 9, 3)


def test_shadow_map(check):
    """Shadow mapping as GL 1.4 programs do it: the light's depth copied
    into a depth texture (here uploaded: a disc's depths), EYE_LINEAR texgen
    on S, T, R, Q with the identity planes set under the camera's modelview,
    the texture matrix bias x light projection x light view x inverse camera,
    GL_COMPARE_R_TO_TEXTURE with LEQUAL under linear filtering (llvmpipe's
    percentage-closer filtering) and nearest, on a lit floor and sphere."""
    import geometry
    size = 32
    yy, xx = np.mgrid[0:size, 0:size]
    r = np.hypot(xx - 12.5, yy - 15.5) / size
    depth = np.where(r < 0.22, 0.35 + r, 0.97).astype(np.float32)

    def scene(gl, glu):
        new_texture(gl)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, size, size, 0,
                        gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, depth.tobytes())
        params(gl, wrap_s="GL_CLAMP_TO_EDGE", wrap_t="GL_CLAMP_TO_EDGE",
               compare_mode="GL_COMPARE_R_TO_TEXTURE", compare_func="GL_LEQUAL",
               depth_texture_mode="GL_LUMINANCE")
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glEnable(gl.GL_DEPTH_TEST)
        geometry.lights_on(gl, 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 1.0, 0.6, 0.0))
        gl.glEnable(gl.GL_COLOR_MATERIAL)

        def draw(i):
            f = "GL_LINEAR" if i else "GL_NEAREST"
            params(gl, min_filter=f, mag_filter=f)
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadIdentity()
            glu.gluLookAt(0.0, 1.2, 2.6, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
            # planes under the camera's modelview: eye coordinates back to
            # world (the inverse camera is folded into the planes)
            for c, plane in zip("STRQ", np.eye(4)):
                gl.glTexGeni(getattr(gl, "GL_" + c), gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
                gl.glTexGenfv(getattr(gl, "GL_" + c), gl.GL_EYE_PLANE, tuple(plane))
                gl.glEnable(getattr(gl, "GL_TEXTURE_GEN_" + c))
            gl.glMatrixMode(gl.GL_TEXTURE)
            gl.glLoadIdentity()
            gl.glTranslatef(0.5, 0.5, 0.5)
            gl.glScalef(0.5, 0.5, 0.5)
            glu.gluPerspective(50.0, 1.0, 1.0, 6.0)
            glu.gluLookAt(0.8, 2.5, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glColor3f(0.9, 0.8, 0.6)
            gl.glPushMatrix()
            gl.glRotatef(-90.0, 1.0, 0.0, 0.0)
            geometry.plane(gl, n=4, size=1.2)
            gl.glPopMatrix()
            gl.glTranslatef(0.1, 0.45, 0.0)
            geometry.sphere(gl, radius=0.3, stacks=8, slices=12)
        tiles(gl, 2, 1, draw)
    check_frame(check, scene, 2, 1)


def test_compared_depth_textures_under_gl_clamp(check):
    """GL_CLAMP on compared depth textures, coordinates past both edges and
    projective (q = 1.5): the reference r / q against the clamped texel or
    the border color.  Tiles: (min, mag) filters (nearest, linear, linear
    minification under nearest magnification: a level of detail), GL_CLAMP
    on S only; rows: LUMINANCE and ALPHA."""
    filters = [("GL_NEAREST", "GL_NEAREST"), ("GL_LINEAR", "GL_LINEAR"),
               ("GL_LINEAR", "GL_NEAREST"), ("GL_LINEAR", "GL_LINEAR")]

    def scene(gl, glu):
        gl.glEnable(gl.GL_TEXTURE_2D)

        def draw(i):
            minf, magf = filters[i % 4]
            new_texture(gl)
            _depth_ramp(gl)
            params(gl, min_filter=minf, mag_filter=magf, wrap_s="GL_CLAMP",
                   wrap_t="GL_REPEAT" if i % 4 == 3 else "GL_CLAMP",
                   border_color=(0.5, 0.5, 0.5, 0.5), compare_mode="GL_COMPARE_R_TO_TEXTURE",
                   depth_texture_mode=("GL_LUMINANCE", "GL_ALPHA")[i // 4])
            receding(gl, -0.5, 1.5, tex=lambda s, t: gl.glTexCoord4f(
                1.5 * s, 1.5 * t, 1.5 * (0.2 + 0.3 * s), 1.5))
        tiles(gl, 4, 2, draw)
    check_frame(check, scene, 4, 2)


def test_1d_depth_compare_takes_r(backend):
    """A compared 1D depth texture compares r, as GL 2.1 section 3.8.14
    says; Mesa's fixed-function fragment shader takes the coordinate after
    the texture's own (coords = 1: t) as the reference instead
    (ff_fragment_shader.cpp load_texture), a Mesa bug that fixedfunc does
    not follow.  Checked both ways: Mesa's frame with t and r swapped is
    fixedfunc's frame, and differs from Mesa's own frame."""
    def scene(swap):
        def draw(gl, glu):
            new_texture(gl, "GL_TEXTURE_1D")
            d = (np.arange(16) / 16.0).astype(np.float32)
            gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_DEPTH_COMPONENT, 16, 0,
                            gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, d.tobytes())
            params(gl, "GL_TEXTURE_1D", min_filter="GL_NEAREST", mag_filter="GL_LINEAR",
                   compare_mode="GL_COMPARE_R_TO_TEXTURE", compare_func="GL_LEQUAL")
            gl.glEnable(gl.GL_TEXTURE_1D)
            gl.glColor3f(1.0, 0.5, 0.25)

            def tex(s, t):
                r = 0.25 + 0.5 * s * t
                gl.glTexCoord3f(s, r, t) if swap else gl.glTexCoord3f(s, t, r)
            flat_quad(gl, 0.0, 1.0, tex=tex)
        return draw
    ours = testing.render_fixedfunc(scene(False), 32, 32, backend)
    swapped = testing.render_mesa(scene(True), 32, 32)
    mesa = testing.render_mesa(scene(False), 32, 32)
    testing.assert_images_match(swapped, ours, f"1d-compare-r-{backend}", **EXACT)
    assert not np.array_equal(mesa, ours)
