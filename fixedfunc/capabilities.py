"""glEnable capabilities and implementation limits (Mesa's values)."""
from .constants import CONSTANTS as C

# Mesa's limits (src/mesa/main/config.h).
MAX_ATTRIB_STACK_DEPTH = 16
MAX_CLIENT_ATTRIB_STACK_DEPTH = 16
MAX_LIST_NESTING = 64
MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 32
MAX_TEXTURE_STACK_DEPTH = 10
MAX_LIGHTS = 8

# Capabilities fixedfunc renders, with their defaults.
RENDERED_CAPS = {
    "GL_DEPTH_TEST": False, "GL_BLEND": False, "GL_CULL_FACE": False,
    "GL_DITHER": True, "GL_MULTISAMPLE": True, "GL_LIGHTING": False,
    "GL_COLOR_MATERIAL": False, "GL_NORMALIZE": False, "GL_RESCALE_NORMAL": False,
    "GL_VERTEX_PROGRAM_TWO_SIDE": False,  # (a user program's color selection: glsl.py)
    "GL_VERTEX_PROGRAM_POINT_SIZE": False,  # (a user program's gl_PointSize: glsl.py)
    "GL_FOG": False,  # (fog.py)
    "GL_AUTO_NORMAL": False,  # (evaluators.py, and the map enables below)
    "GL_COLOR_SUM": False,  # (colorsum.py)
}
RENDERED_CAPS.update({f"GL_LIGHT{i}": False for i in range(MAX_LIGHTS)})
RENDERED_CAPS.update({f"GL_CLIP_PLANE{i}": False for i in range(6)})  # (clip.py)
RENDERED_CAPS.update({f"GL_MAP{d}_{kind}": False for d in (1, 2) for kind in (
    "COLOR_4", "INDEX", "NORMAL", "TEXTURE_COORD_1", "TEXTURE_COORD_2", "TEXTURE_COORD_3",
    "TEXTURE_COORD_4", "VERTEX_3", "VERTEX_4")})  # (evaluators.py)
# Lines and polygons (rasterization.py): mirrored natively or emulated; smooth
# polygons as llvmpipe draws them, plain.
RENDERED_CAPS.update({n: False for n in (
    "GL_LINE_SMOOTH", "GL_LINE_STIPPLE", "GL_POINT_SMOOTH", "GL_POINT_SPRITE",
    "GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT",
    "GL_POLYGON_STIPPLE", "GL_POLYGON_SMOOTH")})
# The per-fragment tests and operations (fragment.py).  GL_INDEX_LOGIC_OP
# changes nothing in an RGBA frame (Mesa's neither): rendered as that.
RENDERED_CAPS.update({n: False for n in (
    "GL_ALPHA_TEST", "GL_SCISSOR_TEST", "GL_STENCIL_TEST", "GL_COLOR_LOGIC_OP",
    "GL_INDEX_LOGIC_OP", "GL_SAMPLE_ALPHA_TO_COVERAGE", "GL_SAMPLE_ALPHA_TO_ONE",
    "GL_SAMPLE_COVERAGE")})
# The others GL 2.1 defines: held for glIsEnabled so that programs run, with
# one NotEmulatedWarning saying they are not rendered yet.  None is left: every
# capability GL 2.1 defines is rendered (the color sum was the last: colorsum.py).
HELD_CAPS = []
# Mesa has GL_MAX_CLIP_PLANES = 8, but GL 2.1 (and so PyOpenGL) names only
# the first six: programs reach the others as GL_CLIP_PLANE0 + i.  Rendered
# as the named ones are (glEnable, glIsEnabled, glGet, glPushAttrib).
MAX_CLIP_PLANES = 8
UNNAMED_CAPS = {int(C["GL_CLIP_PLANE0"]) + i: f"GL_CLIP_PLANE{i}" for i in range(6, MAX_CLIP_PLANES)}
CLIP_PLANES = tuple(int(C["GL_CLIP_PLANE0"]) + i for i in range(MAX_CLIP_PLANES))


# Per texture unit (texture.py): glEnable/glIsEnabled act on the active unit.
TEXTURE_CAPS = ("GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP",
                "GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T", "GL_TEXTURE_GEN_R", "GL_TEXTURE_GEN_Q")


def default_caps():
    caps = {int(C[n]): v for n, v in RENDERED_CAPS.items()}
    caps.update({int(C[n]): False for n in HELD_CAPS})
    caps.update({cap: False for cap in UNNAMED_CAPS})
    return caps


RENDERED = frozenset(int(C[n]) for n in RENDERED_CAPS) | frozenset(UNNAMED_CAPS)
