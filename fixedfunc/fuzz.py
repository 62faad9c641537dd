"""Differential fuzzing: random legacy GL programs on Mesa and on fixedfunc.

A *program* is plain data: a list of call *groups*, a group a list of
``(function name, args)`` pairs.  Arguments are JSON/pickle-friendly:

- ``"GL_..."`` / ``"GLU_..."`` strings name constants of the side's module;
- ``("np", dtype, shape, values)`` is a numpy array, ``("packed", fields,
  rows)`` the bytes of an interleaved array (``fields`` a list of
  ``(dtype, count)``), ``("Q", k)`` the program's k-th GLU quadric;
- anything else (numbers, lists of numbers) is passed as it is.

:func:`generate` makes a random, plausible program from a seed: matrices,
enables, lights and materials, raster state, geometry in all ten modes through
immediate mode, client arrays, display lists and GLU quadrics, and now and then
a bad call; then, each area from a random stream of its own (so that adding
one kept every other group of a seed's program), texturing, fog, user clip
planes, the per-fragment operations, line/point/polygon rasterization state
and pixel rectangles.  Geometry stays in the unit cube, which every projection the
generator sets up shows, so most of it lands on the 48x48 frame.

:class:`Fuzzer` runs a program on Mesa (PyOpenGL on an EGL pbuffer,
compatibility profile) and on fixedfunc (EGL or OSMesa), each side in its own
long-lived worker process and each program in a fresh context; :func:`compare`
lists the divergences: the error each call raised (this pins PyOpenGL's error
*timing*: after the call, and at glEnd for what happened between glBegin and
glEnd), query results, a final state snapshot, the pixels, and any other
Python exception.  With ``checking="off"`` fixedfunc runs with
``fixedfunc.ERROR_CHECKING = False`` and its glGetError at the end of each
group is compared with the first error Mesa raised in that group (PyOpenGL on
EGL cannot run unchecked).

:func:`shrink` reduces a divergent program while the same kind of divergence
persists; :func:`repro` prints it as a standalone script.  :data:`KNOWN` is
the table of deviations that are documented on purpose (README) with a
predicate over the program each; the generator steers around them, and the
shrinker refuses to wander into one.
"""
import functools
import math
import os
import random
import sys
import time
import traceback
from dataclasses import dataclass, field

import numpy as np

from . import constants as _C

WIDTH = HEIGHT = 48
SIDES = ("mesa", "egl", "osmesa")
BAD = 0x1234  # no GL enum has this value

# -- the calls the generator uses ---------------------------------------------
QUERIES = frozenset({
    "glGetFloatv", "glGetIntegerv", "glGetBooleanv", "glGetDoublev", "glIsEnabled",
    "glGetTexEnviv", "glGetTexEnvfv", "glGetTexGenfv", "glGetTexParameteriv", "glGenTextures",
    "glGetLightfv", "glGetLightiv", "glGetMaterialfv", "glGetMaterialiv", "glIsList",
    "glGetError", "glGenLists", "glGetClipPlane", "glReadPixels", "glGetPolygonStipple",
    "glGetPixelMapfv",
})
COLOR3 = ("glColor3f", "glColor3d", "glColor3ub", "glColor3b", "glColor3s", "glColor3us",
          "glColor3i", "glColor3ui", "glColor3fv", "glColor3ubv", "glColor3dv")
COLOR4 = ("glColor4f", "glColor4d", "glColor4ub", "glColor4b", "glColor4s", "glColor4us",
          "glColor4i", "glColor4ui", "glColor4fv", "glColor4ubv", "glColor4dv")
NORMALS = ("glNormal3f", "glNormal3d", "glNormal3b", "glNormal3s", "glNormal3i",
           "glNormal3fv", "glNormal3bv", "glNormal3dv")
# Per integer color/normal suffix: (min, max) of the type.
INT_RANGE = {"b": (-128, 127), "ub": (0, 255), "s": (-32768, 32767), "us": (0, 65535),
             "i": (-2 ** 31, 2 ** 31 - 1), "ui": (0, 2 ** 32 - 1)}
MODES = ("GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
         "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")
CAPS = ("GL_DEPTH_TEST", "GL_BLEND", "GL_CULL_FACE", "GL_DITHER", "GL_MULTISAMPLE",
        "GL_LIGHTING", "GL_COLOR_MATERIAL", "GL_NORMALIZE", "GL_RESCALE_NORMAL") + tuple(
            f"GL_LIGHT{i}" for i in range(8))
# Vertices per primitive of the modes Mesa merges from one glBegin/glEnd to
# the next (vbo_can_merge_prims).
_UNITS = {"GL_LINES": 2, "GL_TRIANGLES": 3, "GL_QUADS": 4}
CLIENT_CAPS = ("GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY", "GL_TEXTURE_COORD_ARRAY")
BLEND_FACTORS = ("GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
                 "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA",
                 "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA", "GL_SRC_ALPHA_SATURATE")
DEPTH_FUNCS = ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
               "GL_GEQUAL", "GL_ALWAYS")
MATERIAL_COLOR_PNAMES = ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION",
                         "GL_AMBIENT_AND_DIFFUSE")
# The programs carry bits (and the few enums PyOpenGL's GL 2.1 does not name) as
# numbers: constants' values as plain ints, so a printed program reads as before.
ATTRIB_BITS = {name: int(_C.CONSTANTS[name]) for name in (
    "GL_CURRENT_BIT", "GL_POINT_BIT", "GL_LINE_BIT", "GL_POLYGON_BIT", "GL_LIGHTING_BIT",
    "GL_DEPTH_BUFFER_BIT", "GL_VIEWPORT_BIT", "GL_TRANSFORM_BIT", "GL_ENABLE_BIT",
    "GL_COLOR_BUFFER_BIT")}
ALL_ATTRIB_BITS = 0x000FFFFF
LIGHTING_BIT, ENABLE_BIT = ATTRIB_BITS["GL_LIGHTING_BIT"], ATTRIB_BITS["GL_ENABLE_BIT"]
COLOR_BUFFER_BIT = ATTRIB_BITS["GL_COLOR_BUFFER_BIT"]
CLIP_PLANES_6_7 = (int(_C.GL_CLIP_DISTANCE6), int(_C.GL_CLIP_DISTANCE7))  # (unnamed in GL 2.1)
DEPTH_STENCIL, UNSIGNED_INT_24_8 = int(_C.GL_DEPTH_STENCIL), int(_C.GL_UNSIGNED_INT_24_8)
# glInterleavedArrays formats: (texcoord, color, normal, vertex) as (dtype, count).
INTERLEAVED = {
    "GL_V2F": [("f4", 2)], "GL_V3F": [("f4", 3)],
    "GL_C4UB_V2F": [("u1", 4), ("f4", 2)], "GL_C4UB_V3F": [("u1", 4), ("f4", 3)],
    "GL_C3F_V3F": [("f4", 3), ("f4", 3)], "GL_N3F_V3F": [("f4", 3), ("f4", 3)],
    "GL_C4F_N3F_V3F": [("f4", 4), ("f4", 3), ("f4", 3)],
    "GL_T2F_V3F": [("f4", 2), ("f4", 3)], "GL_T4F_V4F": [("f4", 4), ("f4", 4)],
    "GL_T2F_C4UB_V3F": [("f4", 2), ("u1", 4), ("f4", 3)],
    "GL_T2F_C3F_V3F": [("f4", 2), ("f4", 3), ("f4", 3)],
    "GL_T2F_N3F_V3F": [("f4", 2), ("f4", 3), ("f4", 3)],
    "GL_T2F_C4F_N3F_V3F": [("f4", 2), ("f4", 4), ("f4", 3), ("f4", 3)],
    "GL_T4F_C4F_N3F_V4F": [("f4", 4), ("f4", 4), ("f4", 3), ("f4", 4)],
}
GL_TYPES = {"GL_BYTE": "i1", "GL_UNSIGNED_BYTE": "u1", "GL_SHORT": "i2",
            "GL_UNSIGNED_SHORT": "u2", "GL_INT": "i4", "GL_UNSIGNED_INT": "u4",
            "GL_FLOAT": "f4", "GL_DOUBLE": "f8"}


def _is_color(name):
    """An immediate-mode glColor call (not glColorPointer, glColorMaterial...)."""
    return name.startswith("glColor") and name[7:8] in ("3", "4")


def _color_arity(name):
    return int(name[7])


def _scalar_alpha(name, args):
    """The alpha a glColor4 call sets, as a fraction of its type's maximum."""
    vals = list(args[0]) if name.endswith("v") else list(args)
    alpha = vals[3]
    suffix = name[8:].rstrip("v")
    if suffix in ("f", "d"):
        return float(alpha)
    return float(alpha) / INT_RANGE[suffix][1]


# -- the generator --------------------------------------------------------------
# Generator features that --avoid / avoid= can leave out, to look past a
# divergence already found.
FEATURES = {
    "int_colors": "integer forms of glColor and glNormal (b, ub, s, us, i, ui)",
    "signed_arrays": "GL_BYTE/GL_SHORT/GL_INT color and normal arrays",
    "list_errors": "bad calls compiled into display lists",
    "inside_begin_errors": "calls not allowed between glBegin and glEnd",
    "bad_calls": "bad-call groups (bad enums, values, stack overflow/underflow, nesting)",
    "compile_and_execute": "GL_COMPILE_AND_EXECUTE lists (GL_COMPILE only)",
    "lookat": "gluLookAt",
    "quads": "GL_QUADS and GL_QUAD_STRIP",
    "arrays_in_lists": "array draws compiled into lists",
    "materials_in_begin": "glMaterial between glBegin and glEnd",
    "polygon_mode": "glPolygonMode other than GL_FILL",
    "attrib_stack": "glPushAttrib / glPopAttrib blocks",
    "get_double": "glGetDoublev queries",
    "texturing": "texture objects, images, parameters, environments, texgen and textured draws",
    "color_sum": "GL_COLOR_SUM and glSecondaryColor",
    "fog": "glFog*, glFogCoord (per vertex and arrays), the fog coordinate source, GL_FOG_HINT",
    "clip_planes": "glClipPlane under random modelviews, their enables, glGetClipPlane",
    "fragment_ops": "alpha test, scissor, stencil, blending, logic op, color/depth masks",
    "rasterization": "line width/stipple/smooth, points (smooth, sprites, parameters), "
                     "polygon stipple and offset",
    "pixel_rects": "raster and window positions, glBitmap, glDrawPixels, glCopyPixels, "
                   "glReadPixels, zoom, transfer, store, glAccum",
    "evaluators": "glMap1/glMap2 (vertex, color, normal, texture maps), GL_AUTO_NORMAL, "
                  "glMapGrid, glEvalMesh, glEvalCoord, glEvalPoint",
}

# Evaluators (issue 12; a random stream of their own): the targets and the
# components of their control points.  (The index maps are left out: the
# frame is RGBA.)
EVAL_ATTRIBUTES = {"VERTEX_3": 3, "VERTEX_4": 4, "COLOR_4": 4, "NORMAL": 3,
                   "TEXTURE_COORD_1": 1, "TEXTURE_COORD_2": 2, "TEXTURE_COORD_3": 3,
                   "TEXTURE_COORD_4": 4}
EVAL_CALLS = ("glEvalMesh1", "glEvalMesh2", "glEvalCoord1f", "glEvalCoord1d", "glEvalCoord2f",
              "glEvalCoord2d", "glEvalCoord1fv", "glEvalCoord2fv", "glEvalCoord1dv",
              "glEvalCoord2dv", "glEvalPoint1", "glEvalPoint2")

# Texturing (drawn from a random stream of its own, so that adding it left
# every other group of a seed's program as it was).
TEX_INTERNAL = ("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_ALPHA",
                "GL_INTENSITY", 1, 2, 3, 4, "GL_RGBA8", "GL_RGB8", "GL_LUMINANCE8",
                "GL_ALPHA8", "GL_RGBA4", "GL_RGB5_A1")
TEX_FORMATS = {"GL_RGBA": 4, "GL_RGB": 3, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2,
               "GL_ALPHA": 1, "GL_BGRA": 4, "GL_BGR": 3, "GL_RED": 1}
MIN_FILTERS = ("GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST",
               "GL_LINEAR_MIPMAP_NEAREST", "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR")
WRAPS = ("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER", "GL_MIRRORED_REPEAT")
ENV_MODES = ("GL_MODULATE", "GL_DECAL", "GL_BLEND", "GL_REPLACE", "GL_ADD", "GL_COMBINE")
COMBINE_RGB = ("GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE",
               "GL_SUBTRACT", "GL_DOT3_RGB", "GL_DOT3_RGBA")
COMBINE_SOURCES = ("GL_TEXTURE", "GL_CONSTANT", "GL_PRIMARY_COLOR", "GL_PREVIOUS",
                   "GL_TEXTURE0", "GL_TEXTURE1")
TEXGEN_MODES = ("GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP", "GL_NORMAL_MAP",
                "GL_REFLECTION_MAP")


# -- issue 11: fog, clip planes, per-fragment operations, lines/points/polygons,
# pixel rectangles.  Each area draws from a random stream of its own (as
# texturing does), so that a seed keeps every group the other streams made;
# its groups are inserted between them.
FOG_MODES = ("GL_LINEAR", "GL_EXP", "GL_EXP2")
STENCIL_OPS = ("GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT",
               "GL_INCR_WRAP", "GL_DECR_WRAP")
LOGIC_OPS = ("GL_CLEAR", "GL_AND", "GL_AND_REVERSE", "GL_COPY", "GL_AND_INVERTED", "GL_NOOP",
             "GL_XOR", "GL_OR", "GL_NOR", "GL_EQUIV", "GL_INVERT", "GL_OR_REVERSE",
             "GL_COPY_INVERTED", "GL_OR_INVERTED", "GL_NAND", "GL_SET")
ALL_BLEND_FACTORS = BLEND_FACTORS + ("GL_CONSTANT_COLOR", "GL_ONE_MINUS_CONSTANT_COLOR",
                                     "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA")
BLEND_EQUATIONS = ("GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN",
                   "GL_MAX")
FACES = ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")
CLIP_PLANES = tuple(f"GL_CLIP_PLANE{i}" for i in range(6))
# glDrawPixels / glReadPixels: formats (components) and types (dtype, packed
# components or None).
COLOR_FORMATS = {"GL_RGBA": 4, "GL_RGB": 3, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2,
                 "GL_ALPHA": 1, "GL_RED": 1, "GL_GREEN": 1, "GL_BLUE": 1, "GL_BGRA": 4,
                 "GL_BGR": 3}
PIXEL_TYPES = {"GL_UNSIGNED_BYTE": "u1", "GL_BYTE": "i1", "GL_UNSIGNED_SHORT": "u2",
               "GL_SHORT": "i2", "GL_UNSIGNED_INT": "u4", "GL_INT": "i4", "GL_FLOAT": "f4"}
PACKED_TYPES = {"GL_UNSIGNED_SHORT_5_6_5": ("u2", "GL_RGB"),
                "GL_UNSIGNED_SHORT_4_4_4_4_REV": ("u2", "GL_RGBA"),
                "GL_UNSIGNED_SHORT_1_5_5_5_REV": ("u2", "GL_BGRA"),
                "GL_UNSIGNED_INT_8_8_8_8": ("u4", "GL_RGBA"),
                "GL_UNSIGNED_INT_2_10_10_10_REV": ("u4", "GL_BGRA")}
TRANSFER_FLOATS = ("GL_RED_SCALE", "GL_RED_BIAS", "GL_GREEN_SCALE", "GL_GREEN_BIAS",
                   "GL_BLUE_SCALE", "GL_BLUE_BIAS", "GL_ALPHA_SCALE", "GL_ALPHA_BIAS",
                   "GL_DEPTH_SCALE", "GL_DEPTH_BIAS")
POINT_BIT, LINE_BIT, POLYGON_BIT, POLYGON_STIPPLE_BIT = (int(b) for b in (
    _C.GL_POINT_BIT, _C.GL_LINE_BIT, _C.GL_POLYGON_BIT, _C.GL_POLYGON_STIPPLE_BIT))
DEPTH_BUFFER_BIT, FOG_BIT, STENCIL_BUFFER_BIT, SCISSOR_BIT = (int(b) for b in (
    _C.GL_DEPTH_BUFFER_BIT, _C.GL_FOG_BIT, _C.GL_STENCIL_BUFFER_BIT, _C.GL_SCISSOR_BIT))
PIXEL_MODE_BIT, TRANSFORM_BIT = int(_C.GL_PIXEL_MODE_BIT), int(_C.GL_TRANSFORM_BIT)
# The pname each issue-11 list number is compiled under (apart from the
# main stream's 1-8 and the bad calls' 20-21).
_LIST11 = {"fog": 40, "clip": 42, "fragment": 44, "raster": 46, "pixels": 48}


def _image_size(w, h, components, itemsize, store, slack=4):
    """Elements (of ``itemsize`` bytes) a w x h image needs under the UNPACK
    store (alignment, row length, skip rows, skip pixels), as GL 2.1 section
    3.6.4 lays it out, plus a little (fixedfunc refuses a short buffer where
    Mesa reads past it)."""
    align, row_length, skip_rows, skip_pixels = store[:4]
    length = max(row_length, w)  # (a row length under the width: rows overlap)
    if itemsize >= align:
        k = components * length
    else:
        k = align / itemsize * math.ceil(itemsize * components * length / align)
    return int(k * (skip_rows + h) + components * skip_pixels) + slack


def _bitmap_size(w, h, store, slack=2):
    align, row_length, skip_rows, skip_pixels = store[:4]
    k = align * math.ceil(max(row_length, w) / (8 * align))
    return k * (skip_rows + h) + skip_pixels // 8 + slack


def _short_images(program):
    """Whether a glBitmap, glPolygonStipple or glDrawPixels gets fewer bytes
    than the UNPACK store makes GL read (fixedfunc refuses some, Mesa reads
    past the buffer): a generated program sizes them for the store, a
    shrunk one may not."""
    store, stack = [4, 0, 0, 0], []
    slots = {"GL_UNPACK_ALIGNMENT": 0, "GL_UNPACK_ROW_LENGTH": 1, "GL_UNPACK_SKIP_ROWS": 2,
             "GL_UNPACK_SKIP_PIXELS": 3}
    for n, a in _flat(program):
        if n in ("glPixelStorei", "glPixelStoref") and a[0] in slots and isinstance(a[1], (int, float)):
            v = int(a[1])
            if (v in (1, 2, 4, 8)) if a[0] == "GL_UNPACK_ALIGNMENT" else v >= 0:
                store[slots[a[0]]] = v
        elif n == "glPushClientAttrib":
            # (GL_CLIENT_PIXEL_STORE_BIT saves the store)
            stack.append(list(store) if isinstance(a[0], int) and a[0] & 1 else None)
        elif n == "glPopClientAttrib" and stack:
            saved = stack.pop()
            if saved is not None:
                store = saved
        elif n in ("glBitmap", "glPolygonStipple", "glDrawPixels"):
            data = a[-1]
            if not (isinstance(data, tuple) and data and data[0] == "np"):
                continue
            nbytes = len(data[3]) * np.dtype(data[1]).itemsize
            try:
                if n == "glPolygonStipple":
                    need = _bitmap_size(32, 32, store, 0)
                elif n == "glBitmap":
                    need = _bitmap_size(int(a[0]), int(a[1]), store, 0) if a[0] > 0 and a[1] > 0 else 0
                else:
                    w, h, fmt, gltype = a[:4]
                    if w <= 0 or h <= 0 or gltype not in PIXEL_TYPES and (
                            gltype not in PACKED_TYPES or fmt not in COLOR_FORMATS):
                        continue  # (an error: nothing is read)
                    dt, comps = (PACKED_TYPES[gltype][0], 1) if gltype in PACKED_TYPES else (
                        PIXEL_TYPES.get(gltype, "u1"), COLOR_FORMATS.get(fmt, 1))
                    need = _image_size(int(w), int(h), comps, np.dtype(dt).itemsize, store, 0)
            except (TypeError, ValueError, KeyError):
                continue
            if nbytes < need:
                return True
    return False


class _Issue11:
    """The generator's groups for fog, clip planes, per-fragment operations,
    rasterization state and pixel rectangles (mixed into _Gen)."""

    def _init11(self, seed):
        self.r11 = {k: random.Random(f"{k} {seed}") for k in _LIST11}
        # (alignment, row length, skip rows, skip pixels, set in this group)
        self.unpack = (4, 0, 0, 0, False)

    def _bad11(self, r):
        return bool(self.errors) and r.random() < self.errors * 1.5

    def _vals(self, r, k, lo=0.0, hi=1.0, nd=3):
        return [round(r.uniform(lo, hi), nd) for _ in range(k)]

    def _color4(self, r):
        c = self._vals(r, 3)
        return ("glColor4f", tuple(c) + ((round(r.uniform(0.0, 1.0), 3),) if self.rgba
                                         else (1.0,)))

    def _reset11(self, r):
        """What current_after_array_draw wants after an array draw (and the fog coordinate)."""
        return [self._color4(r), ("glNormal3f", (0.0, 0.0, 1.0)),
                ("glTexCoord4f", (round(r.uniform(0, 1), 3), round(r.uniform(0, 1), 3), 0.0, 1.0)),
                ("glEdgeFlag", (1,)), ("glFogCoordf", (round(r.uniform(-1, 4), 2),))]

    def _prim11(self, r, modes=None, fog=False, lim=0.85):
        """One primitive in the unit cube: colors at every vertex or none,
        fog coordinates at every vertex or none, one vertex form (so the
        vertex format never grows after the first vertex)."""
        mode = r.choice(modes or ("GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN",
                                  "GL_QUADS", "GL_POLYGON", "GL_LINES", "GL_LINE_STRIP",
                                  "GL_LINE_LOOP", "GL_POINTS"))
        n = {"GL_TRIANGLES": r.choice((3, 6)), "GL_TRIANGLE_STRIP": r.randint(3, 6),
             "GL_TRIANGLE_FAN": r.randint(3, 6), "GL_QUADS": 4, "GL_POLYGON": r.randint(3, 6),
             "GL_LINES": r.choice((2, 4, 6)), "GL_LINE_STRIP": r.randint(2, 5),
             "GL_LINE_LOOP": r.randint(3, 5), "GL_POINTS": r.randint(1, 6)}[mode]
        if mode in ("GL_QUADS", "GL_POLYGON"):
            cx, cy = r.uniform(-0.3, 0.3), r.uniform(-0.3, 0.3)
            rad = r.uniform(0.3, lim - 0.3 * 1.4)
            a0, z0, dz = r.uniform(0, 6.28), r.uniform(-0.4, 0.4), r.uniform(-0.3, 0.3)
            pts = [(round(cx + rad * math.cos(a0 + 6.283 * k / n), 3),
                    round(cy + rad * math.sin(a0 + 6.283 * k / n), 3),
                    round(z0 + dz * math.cos(a0 + 6.283 * k / n), 3)) for k in range(n)]
        else:
            pts = [(round(r.uniform(-lim, lim), 3), round(r.uniform(-lim, lim), 3),
                    round(r.uniform(-0.6, 0.6), 3)) for _ in range(n)]
        colors, fogc = r.random() < 0.6, fog and r.random() < 0.7
        # (something before glBegin: Mesa merges adjacent GL_TRIANGLES pairs,
        # KNOWN["llvmpipe_nine_vertex_triangles"])
        out = [("glNormal3f", (0.0, 0.0, 1.0)), ("glBegin", (mode,))]
        for p in pts:
            if colors:
                out.append(self._color4(r))
            if fogc:
                out.append(("glFogCoordf", (round(r.uniform(-2, 8), 2),)))
            out.append(("glVertex3f", p))
        out.append(("glEnd", ()))
        return out

    def _listed(self, area, r, calls, call=True):
        """State calls, now and then compiled into a list (and called; not
        under a pushed GL_ENABLE_BIT, ``call`` false: KNOWN["pop_enable_lights"])."""
        if not calls or r.random() >= 0.15:
            return calls
        name = _LIST11[area] + r.randrange(2)
        if r.random() < 0.5 and call:
            return [("glNewList", (name, "GL_COMPILE"))] + calls + [("glEndList", ()),
                                                                  ("glCallList", (name,))]
        return [("glNewList", (name, "GL_COMPILE_AND_EXECUTE"))] + calls + [("glEndList", ())]

    # -- fog -------------------------------------------------------------------------
    def fog_group(self):
        r = self.r11["fog"]
        state = []
        if r.random() < 0.8:
            state.append(("glEnable", ("GL_FOG",)))
        for _ in range(r.randint(1, 4)):
            k = r.random()
            if k < 0.25:
                state.append((r.choice(("glFogi", "glFogf")), ("GL_FOG_MODE", r.choice(FOG_MODES))))
            elif k < 0.45:
                pname = r.choice(("GL_FOG_START", "GL_FOG_END"))
                v = round(r.uniform(-1.0, 6.0), 2)
                state.append(r.choice((("glFogf", (pname, v)), ("glFogfv", (pname, [v])),
                                       ("glFogi", (pname, int(v))))))
            elif k < 0.58:
                v = round(r.uniform(0.0, 1.5), 3)
                state.append(r.choice((("glFogf", ("GL_FOG_DENSITY", v)),
                                       ("glFogfv", ("GL_FOG_DENSITY", [v])))))
            elif k < 0.72:
                c = self._vals(r, 4, -0.2, 1.2)
                if r.random() < 0.25:
                    state.append(("glFogiv", ("GL_FOG_COLOR", [int(max(-1, min(1, v)) * (2 ** 31 - 1))
                                                               for v in c])))
                else:
                    state.append(("glFogfv", ("GL_FOG_COLOR", c)))
            elif k < 0.86:
                state.append(("glFogi", (r.choice(("GL_FOG_COORD_SRC", "GL_FOG_COORDINATE_SOURCE")),
                                         r.choice(("GL_FOG_COORD", "GL_FRAGMENT_DEPTH",
                                                   "GL_FOG_COORDINATE")))))
            elif k < 0.94:
                state.append(("glHint", ("GL_FOG_HINT", r.choice(("GL_NICEST", "GL_FASTEST",
                                                                   "GL_DONT_CARE")))))
            else:
                state.append(("glFogf", ("GL_FOG_INDEX", round(r.uniform(0, 8), 1))))
        g = self._listed("fog", r, state)
        if self._bad11(r):
            g.append(r.choice([("glFogf", ("GL_FOG_DENSITY", -0.5)), ("glFogi", ("GL_FOG_MODE", "GL_LINE")),
                               ("glFogf", (BAD, 1.0)), ("glHint", ("GL_FOG_HINT", BAD)),
                               ("glHint", (BAD, "GL_NICEST")),
                               ("glFogi", ("GL_FOG_COORD_SRC", "GL_LINEAR"))]))
        for _ in range(r.randint(1, 2)):
            g += self._prim11(r, fog=True)
        if r.random() < 0.25:
            g += self._fog_array(r)
        if r.random() < 0.3:
            g.append((r.choice(("glGetFloatv", "glGetIntegerv")),
                      (r.choice(("GL_FOG_COLOR", "GL_FOG_MODE", "GL_FOG_DENSITY", "GL_FOG_START",
                                 "GL_FOG_END", "GL_FOG_COORD_SRC", "GL_FOG_HINT",
                                 "GL_CURRENT_FOG_COORD")),)))
        if r.random() < 0.25:
            g.append(("glDisable", ("GL_FOG",)))
        return g

    def _fog_array(self, r):
        """A fog-coordinate array drawn with a vertex array (the other
        arrays off, so that nothing reads past a pointer)."""
        n = r.randint(3, 6)
        mode = r.choice(("GL_TRIANGLE_FAN", "GL_LINE_STRIP", "GL_POINTS", "GL_TRIANGLE_STRIP"))
        verts = [round(r.uniform(-0.85, 0.85), 3) for _ in range(3 * n)]
        ftype = r.choice(("GL_FLOAT", "GL_DOUBLE"))
        fog = ("np", "f4" if ftype == "GL_FLOAT" else "f8", [n], self._vals(r, n, -1, 6, 2))
        g = [("glDisableClientState", (c,)) for c in CLIENT_CAPS[1:]]
        g += [("glVertexPointer", (3, "GL_FLOAT", 0, ("np", "f4", [n, 3], verts))),
              ("glFogCoordPointer", (ftype, 0, fog)),
              ("glEnableClientState", ("GL_VERTEX_ARRAY",)),
              ("glEnableClientState", ("GL_FOG_COORD_ARRAY",)),
              ("glDrawArrays", (mode, 0, n))]
        g += self._reset11(r)
        g += [("glDisableClientState", ("GL_FOG_COORD_ARRAY",)),
              ("glDisableClientState", ("GL_VERTEX_ARRAY",))]
        return g

    # -- user clip planes ------------------------------------------------------------
    def _transforms11(self, r, k):
        out = []
        for _ in range(k):
            t = r.random()
            if t < 0.4:
                out.append(("glRotatef", (round(r.uniform(-180, 180), 1), round(r.uniform(-1, 1), 2),
                                          round(r.uniform(-1, 1), 2), round(r.uniform(0.1, 1), 2))))
            elif t < 0.7:
                out.append(("glTranslatef", tuple(self._vals(r, 3, -0.4, 0.4))))
            else:
                out.append(("glScalef", tuple(self._vals(r, 3, 0.5, 1.5))))
        return out

    def clip_group(self):
        r = self.r11["clip"]
        g = []
        pushed = r.random() < 0.2
        if pushed:
            g.append(("glPushAttrib", (TRANSFORM_BIT,)))
        planes = [r.choice(CLIP_PLANES + CLIP_PLANES_6_7) for _ in range(r.randint(1, 3))]
        for plane in planes:
            eq = self._vals(r, 3, -1, 1) + [round(r.uniform(-0.4, 0.6), 3)]
            push = r.random() < 0.6
            calls = [("glPushMatrix", ())] if push else []
            calls += self._transforms11(r, r.randint(0, 2))
            calls.append(("glClipPlane", (plane, eq)))
            if push:
                calls.append(("glPopMatrix", ()))
            g += self._listed("clip", r, calls)
            g.append(("glEnable" if r.random() < 0.85 else "glDisable", (plane,)))
        if self._bad11(r):
            g.append(r.choice([("glClipPlane", (0x3008, [1.0, 0.0, 0.0, 0.0])),
                               ("glGetClipPlane", (BAD,)), ("glEnable", (0x3008,)),
                               ("glClipPlane", ("GL_LIGHT0", [0.0, 1.0, 0.0, 0.0]))]))
        for _ in range(r.randint(1, 2)):
            g += self._prim11(r)
        if r.random() < 0.4:
            g.append(("glGetClipPlane", (r.choice(planes),)))
        if r.random() < 0.3:
            g.append(("glIsEnabled", (r.choice(planes),)))
        if pushed:
            g.append(("glPopAttrib", ()))
        elif r.random() < 0.5:
            g += [("glDisable", (p,)) for p in sorted(set(planes), key=str)]
        return g

    # -- per-fragment operations -------------------------------------------------------
    def fragment_group(self):
        r = self.r11["fragment"]
        state = []
        mask = 0
        if r.random() < 0.2:
            mask = r.choice((STENCIL_BUFFER_BIT, SCISSOR_BIT, DEPTH_BUFFER_BIT, COLOR_BUFFER_BIT,
                             STENCIL_BUFFER_BIT | COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | SCISSOR_BIT,
                             ENABLE_BIT))
        for _ in range(r.randint(1, 5)):
            k = r.random()
            if k < 0.12:
                state += [("glEnable" if r.random() < 0.75 else "glDisable", ("GL_ALPHA_TEST",)),
                          ("glAlphaFunc", (r.choice(DEPTH_FUNCS), round(r.uniform(-0.2, 1.2), 3)))]
            elif k < 0.22:
                x, y = r.randint(-6, 40), r.randint(-6, 40)
                state += [("glEnable" if r.random() < 0.7 else "glDisable", ("GL_SCISSOR_TEST",)),
                          ("glScissor", (x, y, r.randint(0, 48), r.randint(0, 48)))]
            elif k < 0.45:
                state += self._stencil_calls(r)
            elif k < 0.55:
                s = r.randint(0, 300)
                state += [("glClearStencil", (s,)),
                          ("glClear", (r.choice((0x400, 0x400, 0x4400, 0x4500, 0x500)),))]
            elif k < 0.75:
                state += self._blend_calls(r)
            elif k < 0.83:
                state += [("glEnable" if r.random() < 0.7 else "glDisable", ("GL_COLOR_LOGIC_OP",)),
                          ("glLogicOp", (r.choice(LOGIC_OPS),))]
            elif k < 0.88:
                state.append(("glColorMask", tuple(int(r.random() < 0.8) for _ in range(4))))
            else:
                state += [("glEnable" if r.random() < 0.8 else "glDisable", ("GL_DEPTH_TEST",)),
                          ("glDepthFunc", (r.choice(DEPTH_FUNCS),))]
                if r.random() < 0.4:
                    state.append(("glDepthMask", (int(r.random() < 0.7),)))
        g = ([("glPushAttrib", (mask,))] if mask else []) + self._listed(
            "fragment", r, state, call=not mask & ENABLE_BIT)
        if self._bad11(r):
            g.append(r.choice([
                ("glAlphaFunc", ("GL_ZERO", 0.5)), ("glScissor", (0, 0, -1, 4)),
                ("glStencilFunc", ("GL_KEEP", 1, 255)), ("glStencilOp", ("GL_KEEP", "GL_LESS", "GL_KEEP")),
                ("glStencilFuncSeparate", ("GL_LEFT", "GL_LESS", 1, 255)),
                ("glStencilMaskSeparate", (BAD, 255)), ("glBlendEquation", ("GL_LOGIC_OP",)),
                ("glBlendEquation", (BAD,)), ("glBlendFuncSeparate", ("GL_ONE", BAD, "GL_ONE", "GL_ONE")),
                ("glLogicOp", ("GL_LESS",)), ("glBlendEquationSeparate", ("GL_FUNC_ADD", BAD)),
                ("glClear", (0x404,))]))
        for _ in range(r.randint(1, 3)):
            g += self._prim11(r)
        if r.random() < 0.4:
            g.append(self._read11(r, r.choice(("GL_STENCIL_INDEX", "GL_DEPTH_COMPONENT", "GL_RGBA"))))
        if mask:
            g.append(("glPopAttrib", ()))
        elif r.random() < 0.3:
            # now and then the frame's defaults again, so that later groups draw
            g += [("glDisable", ("GL_STENCIL_TEST",)), ("glDisable", ("GL_ALPHA_TEST",)),
                  ("glDisable", ("GL_SCISSOR_TEST",)), ("glDisable", ("GL_COLOR_LOGIC_OP",)),
                  ("glColorMask", (1, 1, 1, 1)), ("glDepthMask", (1,))]
        return g

    def _stencil_calls(self, r):
        out = [("glEnable" if r.random() < 0.8 else "glDisable", ("GL_STENCIL_TEST",))]
        ref, vmask = r.randint(-2, 260), r.choice((255, 0xFFFFFFFF, r.randint(0, 255)))
        if r.random() < 0.65:
            out.append(("glStencilFunc", (r.choice(DEPTH_FUNCS), ref, vmask)))
        else:
            out.append(("glStencilFuncSeparate", (r.choice(FACES), r.choice(DEPTH_FUNCS), ref, vmask)))
        ops = tuple(r.choice(STENCIL_OPS) for _ in range(3))
        if r.random() < 0.65:
            out.append(("glStencilOp", ops))
        else:
            out.append(("glStencilOpSeparate", (r.choice(FACES),) + ops))
        if r.random() < 0.4:
            wmask = r.choice((255, 0, 0xFFFFFFFF, r.randint(0, 255)))
            out.append(("glStencilMask", (wmask,)) if r.random() < 0.6 else
                       ("glStencilMaskSeparate", (r.choice(FACES), wmask)))
        return out

    def _blend_calls(self, r):
        out = [("glEnable" if r.random() < 0.8 else "glDisable", ("GL_BLEND",))]
        k = r.random()
        if k < 0.4:
            out.append(("glBlendFunc", (r.choice(ALL_BLEND_FACTORS), r.choice(ALL_BLEND_FACTORS[:10]
                                                                            + ALL_BLEND_FACTORS[11:]))))
        elif k < 0.7:
            out.append(("glBlendFuncSeparate", tuple(r.choice(ALL_BLEND_FACTORS[:10] + ALL_BLEND_FACTORS[11:])
                                                     for _ in range(4))))
        if r.random() < 0.5:
            if r.random() < 0.6:
                out.append(("glBlendEquation", (r.choice(BLEND_EQUATIONS),)))
            else:
                out.append(("glBlendEquationSeparate", (r.choice(BLEND_EQUATIONS),
                                                        r.choice(BLEND_EQUATIONS))))
        if r.random() < 0.4:
            out.append(("glBlendColor", tuple(self._vals(r, 4, -0.2, 1.2))))
        return out

    def _read11(self, r, fmt=None):
        """glReadPixels of a small rectangle, its result compared value by value."""
        fmt = fmt or r.choice(tuple(COLOR_FORMATS) + ("GL_DEPTH_COMPONENT", "GL_STENCIL_INDEX",
                                                      "GL_DEPTH_STENCIL"))
        if fmt == "GL_DEPTH_STENCIL":
            # (by number: GL_DEPTH_STENCIL and GL_UNSIGNED_INT_24_8 are GL 3.0
            # names, which fixedfunc.gl lacks; into an array, as PyOpenGL has
            # no size for the type)
            w, h = r.randint(1, 6), r.randint(1, 6)
            return ("glReadPixels", (r.randint(0, WIDTH - w), r.randint(0, HEIGHT - h), w, h,
                                     DEPTH_STENCIL, UNSIGNED_INT_24_8,
                                     ("np", "u4", [h, w], [0] * (w * h))))
        if fmt in COLOR_FORMATS and r.random() < 0.2:
            gltype = r.choice([t for t, (_, f) in PACKED_TYPES.items() if f == fmt] or ["GL_FLOAT"])
        else:
            gltype = r.choice(tuple(PIXEL_TYPES))
        # (inside the frame: what is read outside it is undefined)
        w, h = r.randint(1, 6), r.randint(1, 6)
        return ("glReadPixels", (r.randint(0, WIDTH - w), r.randint(0, HEIGHT - h), w, h, fmt, gltype))

    # -- lines, points, polygons -------------------------------------------------------
    def raster11_group(self):
        """Rasterization state pushed and popped around draws with identity
        matrices, inside the clip volume, filled polygons and no clip plane
        (the README's open cases: stippled lines that are clipped, stipples,
        sprites and offsets on unfilled polygons or crossing the volume)."""
        r = self.r11["raster"]
        g = [("glPushAttrib", (POINT_BIT | LINE_BIT | POLYGON_BIT | POLYGON_STIPPLE_BIT | ENABLE_BIT
                               | DEPTH_BUFFER_BIT,)),
             ("glMatrixMode", ("GL_PROJECTION",)), ("glPushMatrix", ()), ("glLoadIdentity", ()),
             ("glMatrixMode", ("GL_MODELVIEW",)), ("glPushMatrix", ()), ("glLoadIdentity", ()),
             ("glPolygonMode", ("GL_FRONT_AND_BACK", "GL_FILL"))]
        g += [("glDisable", (p,)) for p in CLIP_PLANES]
        kind = r.choice(("lines", "points", "stipple", "offset"))
        state = []
        if kind == "lines":
            state.append(("glLineWidth", (r.choice((1.0, 2.0, 3.0, 1.5, 2.5, 4.0, 5.0)),)))
            if r.random() < 0.4:
                # (no alpha test on smooth lines: fixedfunc tests the alpha
                # before llvmpipe's line coverage scales it, Mesa after: README)
                state += [("glEnable", ("GL_LINE_SMOOTH",)), ("glDisable", ("GL_ALPHA_TEST",))]
            if r.random() < 0.6:
                state += [("glLineStipple", (r.randint(1, 4), r.randint(1, 0xFFFF))),
                          ("glEnable", ("GL_LINE_STIPPLE",))]
            modes = ("GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP")
        elif kind == "points":
            state.append(("glPointSize", (r.choice((1.0, 2.0, 3.0, 4.0, 5.5, 7.0, 1.5)),)))
            k = r.random()
            if k < 0.35:
                state.append(("glEnable", ("GL_POINT_SMOOTH",)))
            elif k < 0.7:
                state += [("glEnable", ("GL_POINT_SPRITE",)),
                          ("glTexEnvi", ("GL_POINT_SPRITE", "GL_COORD_REPLACE", int(r.random() < 0.7)))]
                if r.random() < 0.5:
                    state.append(("glPointParameteri", ("GL_POINT_SPRITE_COORD_ORIGIN",
                                                        r.choice(("GL_UPPER_LEFT", "GL_LOWER_LEFT")))))
            for _ in range(r.randint(0, 2)):
                p = r.random()
                if p < 0.3:
                    state.append(("glPointParameterf", ("GL_POINT_SIZE_MIN", round(r.uniform(0, 4), 2))))
                elif p < 0.6:
                    state.append(("glPointParameterf", ("GL_POINT_SIZE_MAX", round(r.uniform(1, 10), 2))))
                elif p < 0.75:
                    state.append(("glPointParameterf", ("GL_POINT_FADE_THRESHOLD_SIZE",
                                                        round(r.uniform(0, 3), 2))))
                else:
                    state.append(("glPointParameterfv", ("GL_POINT_DISTANCE_ATTENUATION",
                                                         [1.0, round(r.uniform(0, 1), 2),
                                                          round(r.uniform(0, 1), 2)])))
            modes = ("GL_POINTS",)
        elif kind == "stipple":
            n = _bitmap_size(32, 32, self.unpack)
            pattern = [r.randrange(256) for _ in range(n)]
            state += [("glPolygonStipple", (("np", "u1", [n], pattern),)),
                      ("glEnable", ("GL_POLYGON_STIPPLE",))]
            modes = ("GL_TRIANGLES", "GL_QUADS", "GL_POLYGON", "GL_TRIANGLE_FAN")
        else:
            state += [("glEnable", ("GL_DEPTH_TEST",)),
                      ("glDepthFunc", (r.choice(("GL_LESS", "GL_LEQUAL")),)),
                      ("glPolygonOffset", (round(r.uniform(-2, 2), 2), round(r.uniform(-3, 4), 1)))]
            modes = ("GL_TRIANGLES", "GL_QUADS", "GL_POLYGON", "GL_TRIANGLE_STRIP")
        g += self._listed("raster", r, state, call=False)
        if self._bad11(r):
            g.append(r.choice([("glLineWidth", (0.0,)), ("glPointSize", (-1.0,)),
                               ("glPointParameterf", ("GL_POINT_SIZE_MIN", -1.0)),
                               ("glPointParameteri", ("GL_POINT_SPRITE_COORD_ORIGIN", "GL_POINT")),
                               ("glPointParameterf", (BAD, 1.0)),
                               ("glTexEnvi", ("GL_POINT_SPRITE", BAD, 1)),
                               ("glPointParameterfv", ("GL_POINT_FADE_THRESHOLD_SIZE", [-1.0]))]))
        if kind == "offset":
            # a filled polygon, then the same outlined or dotted with the offset
            prim = self._prim11(r, modes)
            mode = r.choice(("GL_LINE", "GL_POINT"))
            cap = {"GL_LINE": "GL_POLYGON_OFFSET_LINE", "GL_POINT": "GL_POLYGON_OFFSET_POINT"}[mode]
            first = r.random() < 0.5
            if first:  # (see _steer_smooth_offset)
                self._offset_groups[id(g)] = (g, len(g), prim)
            g += ([("glEnable", ("GL_POLYGON_OFFSET_FILL",))] if first else []) + prim
            g += [("glDisable", ("GL_POLYGON_OFFSET_FILL",)), ("glEnable", (cap,)),
                  ("glPolygonMode", ("GL_FRONT_AND_BACK", mode)), self._color4(r)]
            g += [c for c in prim if not c[0].startswith("glColor")]
        else:
            for _ in range(r.randint(1, 2)):
                g += self._prim11(r, modes)
            if ("glEnable", ("GL_LINE_SMOOTH",)) in state or \
                    ("glEnable", ("GL_POINT_SMOOTH",)) in state:
                self._smooth_groups.add(id(g))
        if r.random() < 0.3:
            g.append(r.choice([("glGetFloatv", ("GL_POINT_SIZE",)), ("glGetFloatv", ("GL_LINE_WIDTH",)),
                               ("glGetIntegerv", ("GL_LINE_STIPPLE_PATTERN",)),
                               ("glGetFloatv", ("GL_POLYGON_OFFSET_UNITS",)),
                               ("glGetFloatv", ("GL_POINT_DISTANCE_ATTENUATION",)),
                               ("glGetPolygonStipple", ()),
                               ("glIsEnabled", ("GL_POINT_SPRITE",))]))
            if g[-1][0] == "glGetPolygonStipple":  # (see _stipple_past_array)
                g.insert(len(g) - 1, ("glPixelStorei", ("GL_PACK_ALIGNMENT", 4)))
        g += [("glMatrixMode", ("GL_PROJECTION",)), ("glPopMatrix", ()),
              ("glMatrixMode", ("GL_MODELVIEW",)), ("glPopMatrix", ())]
        if r.random() < 0.85:
            g.append(("glPopAttrib", ()))
        else:
            g += [(c[0].replace("Enable", "Disable"), c[1]) for c in state if c[0] == "glEnable"]
            g.append(("glPolygonMode", ("GL_FRONT_AND_BACK", "GL_FILL")))
            g.append(("glPopAttrib", ()))
        return g

    # -- pixel rectangles ---------------------------------------------------------------
    def pixels_group(self):
        """Raster positions, bitmaps, glDrawPixels/glCopyPixels/glReadPixels
        under zoom, transfer and store state, the accumulation buffer's
        calls.  Pushed GL_ENABLE_BIT | GL_PIXEL_MODE_BIT with texgen off
        (fixedfunc's raster position does no texgen: README) and, for
        bitmaps and GL_MAP_COLOR, texturing off (Mesa's bitmap cache
        textures with the current coordinates at its flush: README); each
        glBitmap is flushed before the state changes (the same cache draws
        with the state of its flush)."""
        r = self.r11["pixels"]
        textures_off = r.random() < 0.6
        g = [("glPushAttrib", (ENABLE_BIT | PIXEL_MODE_BIT | COLOR_BUFFER_BIT,)),
             ("glSecondaryColor3f", (0.0, 0.0, 0.0))]  # KNOWN["bitmap_secondary_color"]
        for unit in ("GL_TEXTURE1", "GL_TEXTURE0"):
            g.append(("glActiveTexture", (unit,)))
            g += [("glDisable", (c,)) for c in ("GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T")
                  + (("GL_TEXTURE_1D", "GL_TEXTURE_2D") if textures_off else ())]
        for _ in range(r.randint(1, 5)):
            k = r.random()
            if k < 0.2:
                g += self._raster_pos(r)
                if textures_off and r.random() < 0.7:
                    g += self._bitmap(r)
            elif k < 0.4:
                g += self._raster_pos(r) + self._draw_pixels(r, textures_off)
            elif k < 0.5:
                g += self._raster_pos(r)
                w, h = r.randint(1, 16), r.randint(1, 16)
                kind = r.choice(("GL_COLOR", "GL_COLOR", "GL_DEPTH", "GL_STENCIL"))
                copy = ("glCopyPixels", (r.randint(0, WIDTH - w), r.randint(0, HEIGHT - h), w, h, kind))
                if kind == "GL_DEPTH":  # (no color written: KNOWN["copy_depth_color"])
                    g += [("glColorMask", (0, 0, 0, 0)), copy, ("glColorMask", (1, 1, 1, 1))]
                else:
                    g.append(copy)
            elif k < 0.62:
                g.append(self._read11(r))
            elif k < 0.7:
                g.append(("glPixelZoom", (r.choice((1.0, 2.0, -1.0, 0.5, 1.5, 3.0, -2.0)),
                                          r.choice((1.0, 2.0, -1.0, 0.5, 1.5, 3.0, -2.0)))))
            elif k < 0.82:
                g += self._transfer(r, textures_off)
            elif k < 0.92:
                g += self._store(r)
            else:
                g += [("glClearAccum", tuple(self._vals(r, 4, -1.5, 1.5))),
                      ("glClear", (r.choice((0x200, 0x4200)),)),
                      ("glAccum", (r.choice(("GL_ACCUM", "GL_LOAD", "GL_RETURN", "GL_MULT", "GL_ADD")),
                                   round(r.uniform(-1, 2), 2)))]
        if self._bad11(r):
            g.append(r.choice([
                ("glDrawPixels", (2, 2, "GL_RGBA", "GL_BITMAP", ("np", "u1", [16], [0] * 16))),
                ("glDrawPixels", (-1, 2, "GL_RGBA", "GL_UNSIGNED_BYTE", ("np", "u1", [16], [0] * 16))),
                ("glDrawPixels", (2, 2, "GL_DEPTH_COMPONENT", "GL_UNSIGNED_SHORT_5_6_5",
                                  ("np", "u2", [8], [0] * 8))),
                ("glCopyPixels", (0, 0, 4, 4, "GL_RGBA")), ("glCopyPixels", (0, 0, -4, 4, "GL_COLOR")),
                ("glPixelTransferf", (BAD, 1.0)),
                ("glPixelStorei", ("GL_UNPACK_ALIGNMENT", 3)), ("glPixelStorei", ("GL_PACK_ROW_LENGTH", -1)),
                ("glAccum", (BAD, 1.0)), ("glReadPixels", (0, 0, -1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE")),
                ("glReadPixels", (0, 0, 2, 2, "GL_RGB", "GL_UNSIGNED_SHORT_4_4_4_4_REV")),
                ("glBitmap", (-1, 1, 0, 0, 0, 0, ("np", "u1", [4], [0] * 4)))]))
        g.append(("glFlush", ()))
        g.append(("glPopAttrib", ()))
        # (the unpack store back to its defaults: the groups are made in
        # another order than they run, and the others size their images for
        # the defaults; problems() checks every image against the store)
        if self.unpack[4]:
            g += self._store_defaults()
        return g

    def _store_defaults(self):
        self.unpack = (4, 0, 0, 0, False)
        return [("glPixelStorei", ("GL_UNPACK_ALIGNMENT", 4)),
                ("glPixelStorei", ("GL_UNPACK_ROW_LENGTH", 0)),
                ("glPixelStorei", ("GL_UNPACK_SKIP_ROWS", 0)),
                ("glPixelStorei", ("GL_UNPACK_SKIP_PIXELS", 0)),
                ("glPixelStorei", ("GL_UNPACK_LSB_FIRST", 0)),
                ("glPixelStorei", ("GL_UNPACK_SWAP_BYTES", 0))]

    def _raster_pos(self, r):
        k = r.random()
        if k < 0.3:
            return [(r.choice(("glWindowPos2i", "glWindowPos2f", "glWindowPos2d")),
                     (r.randint(-4, 44), r.randint(-4, 44)))]
        if k < 0.4:
            return [("glWindowPos3f", (round(r.uniform(-2, 46), 1), round(r.uniform(-2, 46), 1),
                                       round(r.uniform(-0.2, 1.2), 3)))]
        x, y, z = self._vals(r, 3, -1.0, 1.0)
        form = r.choice(("glRasterPos2f", "glRasterPos3f", "glRasterPos3d", "glRasterPos4f",
                         "glRasterPos2i", "glRasterPos3fv", "glRasterPos2s"))
        # (unlit, in this GL_ENABLE_BIT push: KNOWN["rastpos_object_space"])
        unlit = ("glDisable", ("GL_LIGHTING",))
        if form == "glRasterPos4f":
            w = round(r.uniform(0.6, 1.5), 2)
            return [unlit, (form, (x * w, y * w, z * w, w))]
        if form in ("glRasterPos2i", "glRasterPos2s"):
            return [unlit, (form, (r.randint(-1, 1), r.randint(-1, 1)))]
        if form == "glRasterPos3fv":
            return [unlit, (form, ([x, y, z],))]
        return [unlit, (form, (x, y) if form[11] == "2" else (x, y, z))]

    def _bitmap(self, r):
        out = []
        if r.random() < 0.5:
            out.append(self._color4(r))
            out += self._raster_pos(r)
        for _ in range(r.randint(1, 3)):
            w, h = r.randint(1, 20), r.randint(1, 12)
            n = _bitmap_size(w, h, self.unpack)
            out.append(("glBitmap", (w, h, round(r.uniform(-2, 4), 1), round(r.uniform(-2, 4), 1),
                                     round(r.uniform(-4, 12), 1), round(r.uniform(-4, 8), 1),
                                     ("np", "u1", [n], [r.randrange(256) for _ in range(n)]))))
            out.append(("glFlush", ()))  # KNOWN["bitmap_cache"]
        return out

    def _draw_pixels(self, r, textures_off):
        k = r.random()
        if k < 0.65:
            fmt = r.choice(tuple(COLOR_FORMATS))
            packed = [t for t, (_, f) in PACKED_TYPES.items() if f == fmt]
            gltype = r.choice(packed) if packed and r.random() < 0.3 else r.choice(tuple(PIXEL_TYPES))
        elif k < 0.82:
            fmt, gltype = "GL_DEPTH_COMPONENT", r.choice(("GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT",
                                                         "GL_UNSIGNED_INT", "GL_FLOAT", "GL_SHORT"))
        else:
            fmt, gltype = "GL_STENCIL_INDEX", r.choice(("GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT",
                                                       "GL_UNSIGNED_INT", "GL_BYTE", "GL_FLOAT"))
        w, h = r.randint(1, 12), r.randint(1, 12)
        if gltype in PACKED_TYPES:
            dt, comps = PACKED_TYPES[gltype][0], 1
        else:
            dt, comps = PIXEL_TYPES[gltype], COLOR_FORMATS.get(fmt, 1)
        n = _image_size(w, h, comps, np.dtype(dt).itemsize, self.unpack)
        if dt == "f4":
            vals = self._vals(r, n, -0.2, 1.2) if fmt != "GL_STENCIL_INDEX" else \
                [float(r.randint(0, 300)) for _ in range(n)]
        else:
            info = np.iinfo(dt)
            vals = [r.randint(int(info.min), int(info.max)) for _ in range(n)]
        return [self._color4(r), ("glDrawPixels", (w, h, fmt, gltype, ("np", dt, [n], vals)))]

    def _transfer(self, r, textures_off):
        out = []
        for _ in range(r.randint(1, 3)):
            k = r.random()
            if k < 0.55:
                pname = r.choice(TRANSFER_FLOATS)
                v = round(r.uniform(0.2, 2.0), 2) if pname.endswith("SCALE") else round(r.uniform(-0.5, 0.5), 2)
                out.append((r.choice(("glPixelTransferf", "glPixelTransferi")) if v == int(v)
                            else "glPixelTransferf", (pname, v)))
            elif k < 0.75:
                out.append(("glPixelTransferi", (r.choice(("GL_INDEX_SHIFT", "GL_INDEX_OFFSET")),
                                                 r.randint(-3, 3))))
            elif k < 0.87:
                size = r.choice((1, 2, 4, 8))
                out.append(("glPixelMapuiv", ("GL_PIXEL_MAP_S_TO_S", size,
                                              ("np", "u4", [size], [r.randint(0, 255) for _ in range(size)]))))
                out.append(("glPixelTransferi", ("GL_MAP_STENCIL", int(r.random() < 0.7))))
            elif textures_off:
                for m in ("GL_PIXEL_MAP_R_TO_R", "GL_PIXEL_MAP_G_TO_G", "GL_PIXEL_MAP_B_TO_B",
                          "GL_PIXEL_MAP_A_TO_A"):
                    size = r.choice((1, 2, 4, 16))
                    out.append(("glPixelMapfv", (m, size, ("np", "f4", [size], self._vals(r, size)))))
                out.append(("glPixelTransferi", ("GL_MAP_COLOR", 1)))
        return out

    def _store(self, r):
        self.unpack = self.unpack[:4] + (True,)  # (restored at the group's end)
        out = []
        align, row_length, skip_rows, skip_pixels = self.unpack[:4]
        for _ in range(r.randint(1, 3)):
            k = r.random()
            if k < 0.35:
                align = r.choice((1, 2, 4, 8))
                out.append(("glPixelStorei", ("GL_UNPACK_ALIGNMENT", align)))
            elif k < 0.5:
                row_length = r.choice((0, 0, 13, 20))
                out.append(("glPixelStorei", ("GL_UNPACK_ROW_LENGTH", row_length)))
            elif k < 0.6:
                skip_rows = r.randint(0, 3)
                out.append(("glPixelStorei", ("GL_UNPACK_SKIP_ROWS", skip_rows)))
            elif k < 0.7:
                skip_pixels = r.randint(0, 3)
                out.append(("glPixelStorei", ("GL_UNPACK_SKIP_PIXELS", skip_pixels)))
            elif k < 0.8:
                out.append(("glPixelStorei", (r.choice(("GL_UNPACK_LSB_FIRST", "GL_UNPACK_SWAP_BYTES")),
                                              int(r.random() < 0.5))))
            else:
                # (only what PyOpenGL's glReadPixels sets again before it reads
                # into the array it sizes: a PACK row length or skip there
                # makes Mesa write past it; see problems())
                out.append(("glPixelStorei", (r.choice(("GL_PACK_ALIGNMENT", "GL_PACK_LSB_FIRST",
                                                        "GL_PACK_SWAP_BYTES")),
                                              r.choice((1, 2, 4, 8)))))
        self.unpack = (align, row_length, skip_rows, skip_pixels, True)
        return out

    def insert11(self, groups):
        """The issue-11 groups, each area from its own stream, inserted
        between the others."""
        makers = (("fog", "fog", self.fog_group), ("clip", "clip_planes", self.clip_group),
                  ("fragment", "fragment_ops", self.fragment_group),
                  ("raster", "rasterization", self.raster11_group),
                  ("pixels", "pixel_rects", self.pixels_group))
        for area, feature, make in makers:
            r = self.r11[area]
            if feature in self.avoid or r.random() >= 0.4:
                continue
            for _ in range(r.randint(1, 3)):
                where = r.randint(1 if groups else 0, len(groups))
                groups.insert(where, make())
        return groups


class _Gen(_Issue11):
    """One program.  Tracks just enough state to keep calls plausible (the
    matrix mode, the color policy, which lists exist) and steers around the
    deviations in :data:`KNOWN`."""

    def __init__(self, seed, errors=0.08, avoid=()):
        self.rng = random.Random(seed)
        self.avoid = frozenset(avoid)
        self.errors = 0 if "bad_calls" in self.avoid else errors
        # Mesa keeps an earlier alpha for glColor3 after glColor4 in some
        # sequences (KNOWN["color3_after_color4"]): a program either sets
        # every color with four components, or keeps every alpha at 1.
        self.rgba = self.rng.random() < 0.5
        self.lists = set()
        # raster11_group's smooth groups and offset groups (_steer_smooth_offset)
        self._smooth_groups, self._offset_groups = set(), {}
        self.graph = {}  # list -> the lists it calls
        # Inside a list, every glColor has the size Mesa's vbo gives it (3 for
        # glColor3f, 4 for the other forms, see _vbo_sizes): a color that grows
        # the vertex format in the middle of a primitive is
        # KNOWN["list_new_attribute_mid_strip"] (and "cae_format_upgrade").
        self.color_size = None
        # Colors set inside a compiled primitive never reach a tracked material
        # in Mesa (KNOWN["list_color_material"]): a program either uses
        # GL_COLOR_MATERIAL or sets colors inside its lists' primitives.
        # (Drawn apart from the main stream, so that seeds keep their programs.)
        self.color_material = random.Random(f"color material {seed}").random() < 0.5
        self.in_list_material = False  # a glMaterial inside the list being made
        self.list_calls = []
        self.risky = set()  # lists that set current values inside a compiled primitive
        self.trng = random.Random(f"texturing {seed}")
        self.tex_targets = {}  # texture name -> target, once texture_setup made them
        self.tex4 = self.trng.random() < 0.5
        # The color sum (its own stream too, for the same reason).
        self.csrng = random.Random(f"color sum {seed}")
        self.erng = random.Random(f"evaluators {seed}")
        self._init11(seed)

    def reach(self, name, seen=None):
        seen = set() if seen is None else seen
        if name not in seen:
            seen.add(name)
            for m in self.graph.get(name, ()):
                self.reach(m, seen)
        return seen

    # values
    def f(self, lo, hi, nd=3):
        return round(self.rng.uniform(lo, hi), nd)

    def chance(self, p):
        return self.rng.random() < p

    def pick(self, seq):
        return seq[self.rng.randrange(len(seq))]

    def color_call(self, arity=None):
        rng = self.rng
        if arity is None:
            arity = 4 if self.rgba or self.chance(0.15) else 3
        if self.color_size == 3:
            arity = 3
        names = COLOR4 if arity == 4 else COLOR3
        if self.color_size:
            names = tuple(n for n in names if _vbo_sizes(n, ())["color"] == self.color_size)
        if "int_colors" in self.avoid:
            names = tuple(n for n in names if n[8:].rstrip("v") in ("f", "d")) or names
        name = self.pick(names)
        suffix = name[8:].rstrip("v")
        rgba = [self.f(0, 1) for _ in range(3)] + [self.f(0.2, 1) if self.rgba else 1.0]
        if suffix in ("f", "d"):
            if self.chance(0.1):
                rgba[rng.randrange(3)] = self.f(-0.5, 1.5)  # out of range: clamped when drawn
            vals = rgba[:arity]
        else:
            lo, hi = INT_RANGE[suffix]
            vals = [int(round(v * hi)) if v >= 0 or lo == 0 else int(round(v * -lo))
                    for v in rgba[:3]]
            if lo < 0 and self.chance(0.2):
                vals[rng.randrange(3)] = rng.randint(lo, 0)
            if arity == 4:
                vals.append(hi if rgba[3] == 1.0 else int(round(rgba[3] * hi)))
        return (name, (list(vals),)) if name.endswith("v") else (name, tuple(vals))

    def normal_call(self):
        name = self.pick(NORMALS)
        if "int_colors" in self.avoid:
            name = self.pick(("glNormal3f", "glNormal3d", "glNormal3fv", "glNormal3dv"))
        v = [self.f(-1, 1) for _ in range(3)]
        if all(abs(c) < 0.1 for c in v):
            v[2] = 1.0
        if self.chance(0.2):
            v = [round(c * self.f(0.3, 3), 3) for c in v]  # unnormalized
        suffix = name[9:].rstrip("v")
        if suffix in INT_RANGE:
            hi = INT_RANGE[suffix][1]
            v = [max(INT_RANGE[suffix][0], min(hi, int(c * hi * 0.9))) for c in v]
        return (name, (v,)) if name.endswith("v") else (name, tuple(v))

    def vertex_call(self, x, y, z, w=1.0):
        r = self.rng.random()
        if r < 0.35:
            return ("glVertex3f", (x, y, z))
        if r < 0.5:
            return ("glVertex2f", (x, y))
        if r < 0.6:
            return ("glVertex3d", (x, y, z))
        if r < 0.68:
            return ("glVertex4f", (x * w, y * w, z * w, w))
        if r < 0.76:
            return ("glVertex3fv", ([x, y, z],))
        if r < 0.82:
            return ("glVertex2d", (x, y))
        if r < 0.88:
            return ("glVertex4dv", ([x * w, y * w, z * w, w],))
        if r < 0.94:
            return ("glVertex2dv", ([x, y],))
        # integer forms: on a corner of the clip square
        return (self.pick(("glVertex2i", "glVertex2s")), (int(round(x)), int(round(y))))

    # geometry
    def positions(self, mode, n):
        """n positions for ``mode`` that make well-formed primitives."""
        f = self.f
        cx, cy, cz = f(-0.4, 0.4), f(-0.4, 0.4), f(-0.5, 0.5)
        if mode in ("GL_POLYGON", "GL_QUADS"):
            # convex and planar: points on a circle, in order
            pts = []
            per = n if mode == "GL_POLYGON" else 4
            for k in range(n):
                if k % per == 0:
                    cx, cy, cz = f(-0.4, 0.4), f(-0.4, 0.4), f(-0.5, 0.5)
                    r = f(0.3, 0.7)
                    a0 = f(0, 6.28)
                    step = sorted(self.rng.uniform(0.4, 6.28 / per * 1.4) for _ in range(per))
                    angles = [a0 + sum(step[:i + 1]) * (6.0 / max(sum(step), 6.0)) for i in range(per)]
                    if self.chance(0.5):
                        angles.reverse()
                pts.append((round(cx + r * math.cos(angles[k % per]), 3),
                            round(cy + r * math.sin(angles[k % per]), 3), cz))
            return pts
        if mode == "GL_QUAD_STRIP":
            pts = []
            x0, dx = f(-0.9, -0.3), f(0.15, 0.4)
            y0, y1 = f(-0.8, -0.1), f(0.1, 0.8)
            for k in range(n // 2 + n % 2):
                x = round(x0 + k * dx + f(-0.05, 0.05), 3)
                pts += [(x, round(y0 + f(-0.1, 0.1), 3), cz), (x, round(y1 + f(-0.1, 0.1), 3), cz)]
            return pts[:n]
        return [(f(-0.9, 0.9), f(-0.9, 0.9), f(-0.9, 0.9)) for _ in range(n)]

    def count(self, mode):
        base = {"GL_POINTS": (1, 8), "GL_LINES": (2, 8), "GL_LINE_STRIP": (2, 6),
                "GL_LINE_LOOP": (2, 6), "GL_TRIANGLES": (3, 9), "GL_TRIANGLE_STRIP": (3, 8),
                "GL_TRIANGLE_FAN": (3, 8), "GL_QUADS": (4, 8), "GL_QUAD_STRIP": (4, 8),
                "GL_POLYGON": (3, 7)}[mode]
        n = self.rng.randint(*base)
        if mode in ("GL_TRIANGLES", "GL_QUADS", "GL_LINES") and not self.chance(0.15):
            unit = {"GL_TRIANGLES": 3, "GL_QUADS": 4, "GL_LINES": 2}[mode]
            n = max(unit, n - n % unit)
        if mode == "GL_TRIANGLES":
            # Whole triangles in sixes (6-8 vertices, or 12), so that no draw,
            # alone or merged with its neighbours, holds three triangles:
            # KNOWN["llvmpipe_nine_vertex_triangles"].
            n = 12 if n >= 9 else max(n, 6)
        return n

    def mode(self):
        modes = MODES
        if "quads" in self.avoid:
            modes = tuple(m for m in MODES if "QUAD" not in m)
        return self.pick(modes)

    def primitive(self, in_list=False):
        """glBegin .. glEnd with per-vertex attributes and materials."""
        mode = self.mode()
        n = self.count(mode)
        if in_list and mode in _POLYGON_MODES:
            n = max(n, _MIN_VERTICES[mode])  # KNOWN["list_short_polygon_unfilled"]
        pts = self.positions(mode, n)
        # Which attribute each vertex sets: none, only before the first
        # vertex, or at every vertex.  Inside a list, a new attribute first
        # set in the middle of a strip is KNOWN["list_new_attribute_mid_strip"]:
        # only "first" and "all" there.
        patterns = ("none", "first", "all") if in_list else ("none", "first", "all", "some")
        pat = {a: self.pick(patterns) for a in ("color", "normal", "material", "edge")}
        if not self.chance(0.15) or "materials_in_begin" in self.avoid:
            pat["material"] = "none"
        if mode == "GL_LINE_LOOP" and pat["material"] in ("all", "some"):
            pat["material"] = "first"  # KNOWN["line_loop_material"]
        if in_list and self.color_material:
            pat["color"] = "none"  # KNOWN["list_color_material"]
        if in_list and mode in _UNITS:
            n = max(_UNITS[mode], n - n % _UNITS[mode])  # KNOWN["list_merges_incomplete"]
            pts = pts[:n]
        if not self.chance(0.1):
            pat["edge"] = "none"
        calls = [("glBegin", (mode,))]
        # In a list, a vertex size that grows within a primitive is
        # KNOWN["list_vertex_size_upgrade"]: one vertex form per primitive there.
        form = self.vertex_call(0.0, 0.0, 0.0)[0] if in_list else None
        if mode in ("GL_LINE_LOOP", "GL_POLYGON", "GL_QUADS", "GL_QUAD_STRIP") and not in_list:
            # nor in a line loop, an immediate polygon or quads, whose vertex
            # format must not grow after the first vertex:
            # KNOWN["line_loop_vertex_upgrade"], KNOWN["unfilled_polygon_upgrade"],
            # KNOWN["quads_wrapped_twice"]
            form = self.vertex_call(0.0, 0.0, 0.0)[0]
            pat = {a: ("first" if p == "some" else p) for a, p in pat.items()}
            if pat["material"] != "none":
                pat["material"] = "first"
        material = self.material_call
        if in_list:
            # Mesa tells each material property of each face apart: a new one
            # in the middle is a new attribute too.
            face, pname = "GL_FRONT", self.pick(MATERIAL_COLOR_PNAMES[:4])
            material = lambda: self.material_call(face=face, pname=pname)  # noqa: E731
        if in_list == "uniform":
            form = self.list_form
            pat = {"color": "none" if self.color_material else "first", "normal": "first",
                   "material": "none", "edge": "none"}
        if in_list:
            pat["material"] = "none"  # KNOWN["list_material_values"]
        if in_list:
            # An attribute set inside a primitive reverts, after a state
            # command, for the list's later primitives in Mesa: they set it again.
            for attr in _list_reverts(self.list_calls):
                if pat.get(attr) == "none":
                    pat[attr] = "first"
                elif attr == "texcoord":  # (primitives set none otherwise)
                    calls.append(("glTexCoord4f", (0.5, 0.5, 0.0, 1.0)))
        saved_color_size = self.color_size
        if mode in ("GL_LINE_LOOP", "GL_POLYGON") and not in_list and saved_color_size is None:
            self.color_size = 4 if self.rgba or len(pts) % 2 else 3  # (one color size)
        for k, (x, y, z) in enumerate(pts):
            for attr, make in (("color", self.color_call), ("normal", self.normal_call),
                               ("material", material),
                               ("edge", lambda: ("glEdgeFlag", (int(self.chance(0.6)),)))):
                p = pat[attr]
                # (an immediate primitive's colors start at its first vertex:
                # KNOWN["color_joins_mid_primitive"])
                if (p == "first" and k == 0) or p == "all" or (p == "some" and (
                        self.chance(0.5) or (k == 0 and attr == "color" and not in_list))):
                    calls.append(make())
            if (in_list is False and self.chance(0.02) and self.errors
                    and "inside_begin_errors" not in self.avoid):
                calls.append(self.inside_begin_bad())
            v = self.vertex_call(x, y, z, self.f(0.6, 1.6))
            while form is not None and v[0] != form:
                v = self.vertex_call(x, y, z, self.f(0.6, 1.6))
            calls.append(v)
        self.color_size = saved_color_size
        calls.append(("glEnd", ()))
        return calls

    def material_call(self, inside=True, face=None, pname=None):
        if face is not None:
            vals = [self.f(0, 1) for _ in range(3)] + [self.f(0.3, 1) if self.rgba else 1.0]
            return ("glMaterialfv", (face, pname, vals))
        # A back material between glBegin and glEnd is Mesa's saturated back
        # faces (KNOWN["color_material_back"]): not inside.
        face = self.pick(("GL_FRONT", "GL_FRONT_AND_BACK") if inside else
                         ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"))
        if self.chance(0.2):
            # glMaterialf with a vector pname reads uninitialized memory in
            # Mesa (KNOWN["materialf_vector_pname"]): scalar forms only for
            # GL_SHININESS.
            form = self.pick(("glMaterialf", "glMateriali"))
            return (form, (face, "GL_SHININESS", self.f(0, 128, 1) if form == "glMaterialf"
                           else self.rng.randint(0, 128)))
        if self.chance(0.15):
            return ("glMaterialfv", (face, "GL_SHININESS", [self.f(0, 128, 1)]))
        pname = self.pick(MATERIAL_COLOR_PNAMES)
        vals = [self.f(0, 1) for _ in range(3)] + [self.f(0.3, 1) if self.rgba else 1.0]
        if self.chance(0.2) and "int_colors" not in self.avoid:
            return ("glMaterialiv", (face, pname, [int(v * (2 ** 31 - 1)) for v in vals]))
        return ("glMaterialfv", (face, pname, vals))

    def inside_begin_bad(self):
        return self.pick([("glEnable", ("GL_DEPTH_TEST",)), ("glTranslatef", (0.1, 0, 0)),
                          ("glPushMatrix", ()), ("glShadeModel", ("GL_FLAT",)),
                          ("glPointSize", (2.0,)), ("glLoadIdentity", ()),
                          ("glLightfv", ("GL_LIGHT0", "GL_DIFFUSE", [1, 0, 0, 1])),
                          ("glColorMaterial", ("GL_FRONT", "GL_DIFFUSE")),
                          ("glLightModeli", ("GL_LIGHT_MODEL_TWO_SIDE", 1)),
                          ("glNewList", (30, "GL_COMPILE")), ("glEndList", ()),
                          ("glClear", (COLOR_BUFFER_BIT,)), ("glBlendFunc", ("GL_ONE", "GL_ONE"))])

    # groups
    def setup(self):
        g = [("glMatrixMode", ("GL_PROJECTION",)), ("glLoadIdentity", ())]
        r = self.rng.random()
        post = []
        if r < 0.35:
            s = self.f(1.1, 1.6)
            g.append(("glOrtho" if self.chance(0.7) else "gluOrtho2D",
                      (-s, s, -s, s, -3.0, 3.0)))
            if g[-1][0] == "gluOrtho2D":
                g[-1] = ("gluOrtho2D", (-s, s, -s, s))
        elif r < 0.6:
            s = self.f(0.35, 0.5)
            g.append(("glFrustum", (-s, s, -s, s, 1.0, self.f(5, 10))))
            post = [("glTranslatef", (0.0, 0.0, -2.5))]
        elif r < 0.85:
            g.append(("gluPerspective", (self.f(35, 50), 1.0, self.f(0.3, 1.0), self.f(6, 12))))
            post = [("glTranslated", (0.0, 0.0, self.f(-3.2, -2.6)))]
        elif "lookat" not in self.avoid:
            g.append(("gluPerspective", (45.0, 1.0, 0.5, 10.0)))
            post = [("gluLookAt", (self.f(-1, 1), self.f(-1, 1), 3.0, 0, 0, 0, 0, 1, 0))]
        else:
            g.append(("glOrtho", (-1.2, 1.2, -1.2, 1.2, -3.0, 3.0)))
        g += [("glMatrixMode", ("GL_MODELVIEW",)), ("glLoadIdentity", ())] + post
        return g

    def transform_calls(self, k):
        out = []
        for _ in range(k):
            r = self.rng.random()
            t = "f" if self.chance(0.6) else "d"
            if r < 0.3:
                out.append((f"glRotate{t}", (self.f(-180, 180, 1), self.f(-1, 1), self.f(-1, 1),
                                             self.f(0.1, 1))))
            elif r < 0.55:
                out.append((f"glTranslate{t}", (self.f(-0.3, 0.3), self.f(-0.3, 0.3),
                                                self.f(-0.3, 0.3))))
            elif r < 0.75:
                s = self.f(0.6, 1.3)
                out.append((f"glScale{t}", (s, s if self.chance(0.6) else self.f(0.6, 1.3),
                                            s if self.chance(0.6) else self.f(0.6, 1.3))))
            elif r < 0.85:
                m = np.eye(4) + np.array([[self.f(-0.2, 0.2) for _ in range(4)]
                                          for _ in range(4)]) * np.array([1, 1, 1, 0])[:, None]
                m[3] = [self.f(-0.2, 0.2), self.f(-0.2, 0.2), self.f(-0.2, 0.2), 1.0]
                out.append((self.pick(("glMultMatrixf", "glMultMatrixd")),
                            ([round(float(v), 3) for v in m.reshape(-1)],)))
            elif r < 0.92:
                out.append(("glMatrixMode", ("GL_TEXTURE",)))
                out.append(("glRotatef", (self.f(0, 90, 1), 0, 0, 1)))
                out.append(("glMatrixMode", ("GL_MODELVIEW",)))
            else:
                out.append(("glPushMatrix", ()))
                out += self.transform_calls(1)
                out.append(("glPopMatrix", ()))
        return out

    def enable_calls(self):
        out = []
        for _ in range(self.rng.randint(1, 3)):
            cap = self.pick(CAPS)
            on = self.chance(0.7)
            if cap == "GL_COLOR_MATERIAL" and not self.color_material:
                on = False
            out.append(("glEnable" if on else "glDisable", (cap,)))
            if cap == "GL_COLOR_MATERIAL" and on:
                out.append(self.color_call())  # KNOWN["color_material_enable"]
        return out

    def light_calls(self):
        out = []
        for _ in range(self.rng.randint(1, 4)):
            r = self.rng.random()
            light = f"GL_LIGHT{self.rng.randrange(8) if self.chance(0.5) else self.rng.randrange(2)}"
            if r < 0.3:
                pname = self.pick(("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR"))
                vals = [self.f(0, 1) for _ in range(3)] + [1.0]
                if self.chance(0.2) and "int_colors" not in self.avoid:
                    out.append(("glLightiv", (light, pname, [int(v * (2 ** 31 - 1)) for v in vals])))
                else:
                    out.append(("glLightfv", (light, pname, vals)))
            elif r < 0.5:
                w = self.pick((0.0, 1.0, 1.0, 0.5))
                out.append(("glLightfv", (light, "GL_POSITION",
                                          [self.f(-2, 2), self.f(-2, 2), self.f(0.5, 3), w])))
            elif r < 0.6:
                out.append(("glLightfv", (light, "GL_SPOT_DIRECTION",
                                          [self.f(-1, 1), self.f(-1, 1), self.f(-1, -0.2)])))
            elif r < 0.75:
                pname, val = self.pick([("GL_SPOT_CUTOFF", self.pick((180.0, self.f(10, 90, 1)))),
                                        ("GL_SPOT_EXPONENT", self.f(0, 50, 1)),
                                        ("GL_CONSTANT_ATTENUATION", self.f(0.5, 2)),
                                        ("GL_LINEAR_ATTENUATION", self.f(0, 1)),
                                        ("GL_QUADRATIC_ATTENUATION", self.f(0, 0.5))])
                if self.chance(0.3):
                    out.append(("glLightfv", (light, pname, [val])))
                elif self.chance(0.2):
                    out.append(("glLighti", (light, pname, int(val))))
                else:
                    out.append(("glLightf", (light, pname, val)))
            elif r < 0.85:
                pname, val = self.pick([("GL_LIGHT_MODEL_LOCAL_VIEWER", self.rng.randint(0, 1)),
                                        ("GL_LIGHT_MODEL_TWO_SIDE", self.rng.randint(0, 1)),
                                        ("GL_LIGHT_MODEL_COLOR_CONTROL",
                                         self.pick(("GL_SINGLE_COLOR", "GL_SEPARATE_SPECULAR_COLOR")))])
                out.append(("glLightModeli", (pname, val)))
                if self.chance(0.3):
                    out.append(("glLightModelfv", ("GL_LIGHT_MODEL_AMBIENT",
                                                   [self.f(0, 0.5) for _ in range(3)] + [1.0])))
            elif r < 0.93:
                out.append(self.material_call(inside=False))
            else:
                # GL_BACK is KNOWN["color_material_back"].  A new mode while
                # tracking, right after a glColor, is
                # KNOWN["color_material_mode_change"]: switched with it off.
                out.append(("glDisable", ("GL_COLOR_MATERIAL",)))
                out.append(("glColorMaterial", (self.pick(("GL_FRONT", "GL_FRONT_AND_BACK")),
                                                self.pick(MATERIAL_COLOR_PNAMES))))
                if self.color_material:
                    out.append(("glEnable", ("GL_COLOR_MATERIAL",)))
                out.append(self.color_call())
        return out

    def lights_on(self):
        return [("glEnable", ("GL_LIGHTING",)), ("glEnable", (f"GL_LIGHT{self.rng.randrange(3)}",))]

    def raster_calls(self):
        out = []
        for _ in range(self.rng.randint(1, 3)):
            r = self.rng.random()
            if r < 0.15:
                out.append(("glShadeModel", (self.pick(("GL_FLAT", "GL_SMOOTH")),)))
            elif r < 0.27:
                out.append(("glPolygonMode", (self.pick(("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")),
                                              "GL_FILL" if "polygon_mode" in self.avoid else
                                              self.pick(("GL_FILL", "GL_FILL", "GL_LINE", "GL_POINT")))))
            elif r < 0.35:
                out.append(("glFrontFace", (self.pick(("GL_CW", "GL_CCW")),)))
            elif r < 0.43:
                out.append(("glCullFace", (self.pick(("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")),)))
            elif r < 0.5:
                out.append(("glPointSize", (self.pick((1.0, 2.0, 3.0, 4.0, 2.5, 1.5)),)))
            elif r < 0.53:
                out.append(("glLineWidth", (1.0,)))
            elif r < 0.62:
                out.append(("glDepthFunc", (self.pick(DEPTH_FUNCS),)))
            elif r < 0.67:
                out.append(("glDepthMask", (self.rng.randint(0, 1),)))
            elif r < 0.77:
                out.append(("glBlendFunc", (self.pick(BLEND_FACTORS[:10]), self.pick(BLEND_FACTORS[:10]))))
            elif r < 0.82:
                out.append(("glColorMask", tuple(1 if self.chance(0.8) else 0 for _ in range(4))))
            elif r < 0.9:
                out.append(("glClearColor", (self.f(0, 1), self.f(0, 1), self.f(0, 1), self.f(0, 1))))
                out.append(("glClear", (self.pick((COLOR_BUFFER_BIT,
                                                   COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT,
                                                   DEPTH_BUFFER_BIT)),)))
            elif r < 0.95:
                out.append(("glDepthRange", (self.f(0, 0.3), self.f(0.7, 1))))
            else:
                out.append(("glClearDepth", (self.f(0.5, 1),)))
                out.append(("glClear", (0x100,)))
        return out

    def draw_group(self, in_list=False):
        g = [("glPushMatrix", ())] if self.chance(0.6) else []
        g += self.transform_calls(self.rng.randint(0, 2))
        g += self.primitive(in_list)
        if g[0] == ("glPushMatrix", ()):
            g.append(("glPopMatrix", ()))
        return g

    def array_group(self, in_list=False):
        """Pointers set, enabled, drawn in bounds, (mostly) disabled again."""
        rng = self.rng
        n = rng.randint(3, 12)
        out = []
        push = self.chance(0.2) and not in_list
        if push:
            out.append(("glPushClientAttrib", (self.pick((0x1, 0x2, 0xFFFFFFFF)),)))
        used = ["GL_VERTEX_ARRAY"]
        mode = self.mode()
        pts = self.positions(mode, n)
        if self.chance(0.2):
            # KNOWN["color3_after_color4"]: no 3-component colors where
            # alphas vary
            fmt = self.pick(sorted(f for f in INTERLEAVED if not (self.rgba and "C3F" in f)))
            spec = INTERLEAVED[fmt]
            pad = self.pick((0, 0, 4, 8))
            rows = []
            for (x, y, z) in pts:
                row = []
                for i, (dt, cnt) in enumerate(spec):
                    last = i == len(spec) - 1
                    if last:
                        row.append([x, y, z, 1.0][:cnt] if cnt < 4 else [x, y, z, 1.0])
                    elif dt == "u1":
                        row.append([rng.randint(0, 255) for _ in range(3)]
                                   + [rng.randint(50, 255) if self.rgba else 255])
                    elif cnt == 3 and "N3F" in fmt and i == len(spec) - 2:
                        row.append([self.f(-1, 1), self.f(-1, 1), self.f(0.2, 1)])
                    elif cnt in (3, 4) and ("C3F" in fmt or "C4F" in fmt) and (
                            i == (1 if fmt.startswith("GL_T") else 0)):
                        row.append([self.f(0, 1) for _ in range(3)]
                                   + ([self.f(0.2, 1) if self.rgba else 1.0] if cnt == 4 else []))
                    else:
                        row.append([self.f(0, 1) for _ in range(cnt)])
                rows.append(row)
            fields = list(spec)
            if pad:
                fields.append(("u1", pad))
                rows = [r + [[0] * pad] for r in rows]
            stride = 0
            if pad:
                stride = sum(np.dtype(dt).itemsize * c for dt, c in fields)
            if not self.rgba and ("C3F" in fmt):
                pass
            out.append(("glInterleavedArrays", (fmt, stride, ("packed", fields, rows))))
            used = None
        else:
            size = self.pick((2, 3, 3, 4))
            vtype = self.pick(("GL_FLOAT", "GL_FLOAT", "GL_DOUBLE", "GL_SHORT", "GL_INT"))
            if vtype in ("GL_SHORT", "GL_INT"):
                vals = [[int(round(c)) for c in p] for p in pts]
            else:
                vals = [list(p) for p in pts]
            vals = [(v + [1.0])[:size] if size < 4 else v + [1.0] for v in vals]
            if size == 4 and vtype in ("GL_FLOAT", "GL_DOUBLE") and self.chance(0.3):
                w = self.f(0.6, 1.5)
                vals = [[round(c * w, 3) for c in v[:3]] + [w] for v in vals]
            out.append(self.pointer("glVertexPointer", size, vtype, vals))
            if self.chance(0.6):
                csize = 4 if self.rgba else self.pick((3, 3, 4))
                ctype = self.pick(("GL_FLOAT", "GL_UNSIGNED_BYTE", "GL_DOUBLE", "GL_UNSIGNED_SHORT",
                                   "GL_UNSIGNED_INT", "GL_FLOAT", "GL_UNSIGNED_BYTE")
                                  + (("GL_BYTE", "GL_SHORT", "GL_INT") if self.chance(0.15)
                                     and "signed_arrays" not in self.avoid else ()))
                cvals = []
                for _ in range(n):
                    c = [self.f(0, 1) for _ in range(3)] + [self.f(0.2, 1) if self.rgba else 1.0]
                    c = c[:csize]
                    if ctype in GL_TYPES and GL_TYPES[ctype][0] in "iu":
                        info = np.iinfo(GL_TYPES[ctype])
                        c = [int(v * info.max) for v in c]
                    cvals.append(c)
                out.append(self.pointer("glColorPointer", csize, ctype, cvals))
                used.append("GL_COLOR_ARRAY")
            if self.chance(0.4):
                ntype = self.pick(("GL_FLOAT", "GL_DOUBLE") if "signed_arrays" in self.avoid
                                  else ("GL_FLOAT", "GL_DOUBLE", "GL_BYTE", "GL_SHORT", "GL_INT"))
                nvals = []
                for _ in range(n):
                    v = [self.f(-1, 1), self.f(-1, 1), self.f(0.1, 1)]
                    if GL_TYPES[ntype][0] == "i":
                        info = np.iinfo(GL_TYPES[ntype])
                        v = [int(c * info.max) for c in v]
                    nvals.append(v)
                out.append(self.pointer("glNormalPointer", 3, ntype, nvals))
                used.append("GL_NORMAL_ARRAY")
            for cap in CLIENT_CAPS:
                if cap in used:
                    out.append(("glEnableClientState", (cap,)))
                else:
                    out.append(("glDisableClientState", (cap,)))
        out += self.array_draw(mode, n, in_list)
        if out[-1][0] in ("glDrawArrays", "glDrawElements"):
            # The current values of enabled arrays are indeterminate after
            # glDrawArrays / glDrawElements (GL 2.1 section 2.8):
            # KNOWN["current_after_array_draw"].
            out += self.reset()
        if used is not None and self.chance(0.8) and not push:
            for cap in used:
                out.append(("glDisableClientState", (cap,)))
        if used is None and self.chance(0.8) and not push:
            for cap in CLIENT_CAPS:
                out.append(("glDisableClientState", (cap,)))
        if push:
            out.append(("glPopClientAttrib", ()))
        return out

    def pointer(self, func, size, gltype, rows):
        dt = GL_TYPES[gltype]
        pad = self.pick((0, 0, 0, 1, 2))
        data = [list(r) + [0] * pad for r in rows]
        stride = (size + pad) * np.dtype(dt).itemsize if pad or self.chance(0.2) else 0
        arr = ("np", dt, [len(data), size + pad], [v for r in data for v in r])
        if func == "glNormalPointer":
            return (func, (gltype, stride, arr))
        return (func, (size, gltype, stride, arr))

    def array_draw(self, mode, n, in_list=False):
        if mode in ("GL_QUADS", "GL_QUAD_STRIP") and n == 3:
            mode = "GL_TRIANGLES"  # KNOWN["three_vertex_quads_in_list"]
        r = self.rng.random()
        if r < 0.45:
            first = self.rng.randint(0, max(0, n - 3))
            count = self.rng.randint(1, n - first)
            if mode in ("GL_QUADS", "GL_POLYGON", "GL_QUAD_STRIP"):
                first, count = 0, n
            if mode == "GL_TRIANGLES" and count in (9, 10, 11):
                count = 8  # KNOWN["llvmpipe_nine_vertex_triangles"]
            if in_list and mode in _UNITS:  # KNOWN["list_merges_incomplete"]
                count = max(_UNITS[mode], count - count % _UNITS[mode])
                if first + count > n:
                    first = 0
            if in_list and mode in _POLYGON_MODES and count < _MIN_VERTICES[mode]:
                first, count = 0, n  # KNOWN["list_short_polygon_unfilled"]
                if n < _MIN_VERTICES[mode]:
                    mode = "GL_LINE_STRIP"
            return [("glDrawArrays", (mode, first, count))]
        if r < 0.8:
            if mode in ("GL_QUADS", "GL_POLYGON", "GL_QUAD_STRIP"):
                idx = list(range(n))
            else:
                idx = [self.rng.randrange(n) for _ in range(self.rng.randint(1, 2 * n))]
                if in_list and mode in _UNITS:  # KNOWN["list_merges_incomplete"]
                    unit = _UNITS[mode]
                    idx = (idx * unit)[:max(unit, len(idx) - len(idx) % unit)]
                if in_list and mode in _POLYGON_MODES:  # KNOWN["list_short_polygon_unfilled"]
                    idx = (idx * 4)[:max(len(idx), _MIN_VERTICES[mode])]
            itype = self.pick(("GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT"))
            return [("glDrawElements", (mode, len(idx), itype, ("np", GL_TYPES[itype], [len(idx)], idx)))]
        out = [("glBegin", (mode,))]
        if in_list:
            # KNOWN["list_reverted_attribute"]: set again what would revert
            make = {"color": self.color_call, "normal": self.normal_call,
                    "texcoord": lambda: ("glTexCoord4f", (0.5, 0.5, 0.0, 1.0)),
                    "edge": lambda: ("glEdgeFlag", (1,))}
            for attr in sorted(_list_reverts(self.list_calls)):
                out.append(make[attr]())
        order = list(range(n)) if mode in ("GL_QUADS", "GL_POLYGON", "GL_QUAD_STRIP") else \
            [self.rng.randrange(n) for _ in range(n)]
        if mode == "GL_TRIANGLES":
            order = order[:6] if len(order) < 12 else order[:12]  # (as in count())
        if in_list and mode in _UNITS:  # KNOWN["list_merges_incomplete"]
            order = order[:max(_UNITS[mode], len(order) - len(order) % _UNITS[mode])]
        if in_list and mode in _POLYGON_MODES:  # KNOWN["list_short_polygon_unfilled"]
            order = (order * 4)[:max(len(order), _MIN_VERTICES[mode])]
        for i in order:
            out.append(("glArrayElement", (i,)))
        out.append(("glEnd", ()))
        return out

    def list_group(self):
        name = self.rng.randint(1, 8)
        mode = "GL_COMPILE" if self.chance(0.65) or "compile_and_execute" in self.avoid \
            else "GL_COMPILE_AND_EXECUTE"
        g = [("glNewList", (name, mode))]
        self.list_calls = g  # (read by primitive(): KNOWN["list_reverted_attribute"])
        # In GL_COMPILE_AND_EXECUTE, an attribute set after a primitive's
        # first vertex, or one (or a vertex size) the list's earlier
        # primitives did not use, makes Mesa take the next command for one
        # between glBegin and glEnd (KNOWN["cae_format_upgrade"]): such lists
        # set a color and a normal first, then draw with one vertex form,
        # colors and normals only before the first vertex, and nothing else.
        uniform = mode == "GL_COMPILE_AND_EXECUTE"
        callees = set()
        self.color_size = 4 if self.rgba or self.chance(0.5) else 3
        self.in_list_material = False
        self.list_form = self.vertex_call(0.0, 0.0, 0.0)[0]
        if uniform:
            g += [self.color_call(), self.normal_call()]
        for _ in range(self.rng.randint(1, 4)):
            r = self.rng.random()
            if uniform and 0.72 <= r < 0.94:
                r = 0.0  # no arrays, nested calls or quadrics there
            if r < 0.4:
                g += self.draw_group(in_list="uniform" if uniform else True)
            elif r < 0.55:
                g += self.transform_calls(2)
            elif r < 0.65:
                # (no glShadeModel after a primitive in GL_COMPILE_AND_EXECUTE:
                # KNOWN["cae_material_after_primitive"])
                g += [c for c in self.raster_calls()
                      if not (uniform and c[0] == "glShadeModel")]
            elif r < 0.72:
                # (no glMaterial after a primitive in GL_COMPILE_AND_EXECUTE:
                # KNOWN["cae_material_after_primitive"])
                g += [c for c in self.light_calls()
                      if not (uniform and c[0].startswith("glMaterial"))]
            elif r < 0.8 and "arrays_in_lists" not in self.avoid and not self.in_list_material \
                    and not _format_grew(g):
                # (not after a glMaterial inside a primitive of this list:
                # KNOWN["list_material_then_arrays"]; nor once the list's
                # vertex format grew: KNOWN["list_format_upgrade_then_arrays"])
                g += self.array_group(in_list=True)
            elif r < 0.88 and self.lists and not _reverted_attributes(
                    _expand_array_elements(g), True):
                # (a nested list after an attribute set inside a primitive:
                # KNOWN["list_reverted_attribute"])
                # no cycles: a list calling itself twice through another
                # would run 2^64 times before the nesting limit
                ok = [m for m in sorted(self.lists) if name not in self.reach(m)]
                if ok:
                    m = self.pick(ok)
                    callees.add(m)
                    g.append(("glCallList", (m,)))
                    g += self.after_list()
            elif r < 0.94:
                # An attribute set inside an earlier primitive of the list
                # reverts for the quadric in Mesa (KNOWN["list_reverted_attribute"]):
                # set again outside a primitive first.
                again = {"color": self.color_call, "normal": self.normal_call,
                         "texcoord": lambda: ("glTexCoord4f", (0.5, 0.5, 0.0, 1.0)),
                         "edge": lambda: ("glEdgeFlag", (1,))}
                for attr in sorted(_list_reverts(g)):
                    g.append(again[attr]())
                g += self.quadric_calls(in_list=True)
            elif self.errors and "list_errors" not in self.avoid:
                g.append(self.pick([("glEnable", (BAD,)), ("glPopMatrix", ()),
                                    ("glNewList", (name + 1, "GL_COMPILE")),
                                    ("glLightf", ("GL_LIGHT0", "GL_SPOT_CUTOFF", 95.0)),
                                    ("glDrawArrays", ("GL_TRIANGLES", 0, -1)),
                                    # (no lone glBegin: KNOWN["pyopengl_compiled_begin"])
                                    ("glEnd", ()),
                                    ("glMatrixMode", (BAD,))]))
        g.append(("glEndList", ()))
        self.color_size = None
        self.list_calls = []
        if _pred_list_new_normal_via_glu([g]):
            # A quadric's normals after geometry without any in the list are
            # KNOWN["list_new_normal_via_glu"]: a normal first.
            g.insert(1, self.normal_call())
        self.lists.add(name)
        self.graph[name] = callees
        if _sets_inside(g, _sets_values):
            self.risky.add(name)
        else:
            self.risky.discard(name)
        if mode == "GL_COMPILE_AND_EXECUTE" or self.chance(0.5):
            if mode == "GL_COMPILE":
                g.append(("glCallList", (name,)))
            g += self.after_list()
        return g

    def after_list(self):
        # Current values set inside a compiled primitive are lost after the
        # list in Mesa (KNOWN["list_current_values"]): set them again.
        return self.reset()

    def reset(self):
        """Color, normal, texture coordinates, edge flag set again (see _reset_follows)."""
        return [self.color_call(), self.normal_call(),
                ("glTexCoord4f", (self.f(0, 1), self.f(0, 1), 0.0, 1.0)), ("glEdgeFlag", (1,))]

    def call_group(self):
        if not self.lists:
            return self.list_group()
        r = self.rng.random()
        names = sorted(self.lists)
        if r < 0.45:
            g = [("glCallList", (self.pick(names),))]
        elif r < 0.75:
            base = self.pick((0, 0, 1, 2))
            picked = [self.pick(names) for _ in range(self.rng.randint(1, 3))]
            if len(picked) > 1 and self.risky & set(picked):
                # a list that sets current values inside a compiled primitive
                # loses them for the next list of the call in Mesa
                # (KNOWN["list_current_values"]): it is called alone
                picked = picked[:1]
            g = [("glListBase", (base,)),
                 ("glCallLists", ([max(0, p - base) for p in picked],))]
            return g + self.after_list() + [("glListBase", (0,))]
        elif r < 0.88:
            n = self.pick(names)
            g = [("glDeleteLists", (n, self.rng.randint(1, 2))), ("glIsList", (n,))]
            self.lists.discard(n)
            return g
        else:
            return [("glIsList", (self.rng.randint(0, 9),)), ("glGenLists", (self.rng.randint(1, 3),))]
        return g + self.after_list()

    def quadric_calls(self, in_list=False):
        q = ("Q", self.rng.randrange(2))
        out = []
        shape = self.pick(("gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk"))
        style = self.pick(("GLU_FILL", "GLU_FILL", "GLU_LINE", "GLU_POINT", "GLU_SILHOUETTE"))
        normals = self.pick(("GLU_SMOOTH", "GLU_SMOOTH", "GLU_FLAT", "GLU_NONE"))
        # libGLU reads uninitialized normals for flat normals with the point
        # style and for the silhouette of spheres and cylinders
        # (KNOWN["glu_uninitialized_normals"]).
        if style == "GLU_POINT" and normals == "GLU_FLAT":
            normals = "GLU_SMOOTH"
        if style == "GLU_SILHOUETTE" and shape in ("gluSphere", "gluCylinder"):
            style = "GLU_LINE"
        if in_list and normals == "GLU_FLAT":
            # libGLU sets flat normals after a fan's or strip's first
            # vertices: KNOWN["list_new_attribute_mid_strip"] in a list.
            normals = "GLU_SMOOTH"
        out += [("gluQuadricDrawStyle", (q, style)), ("gluQuadricNormals", (q, normals))]
        if self.chance(0.3):
            out.append(("gluQuadricOrientation", (q, self.pick(("GLU_OUTSIDE", "GLU_INSIDE")))))
        if self.chance(0.4):
            out.append(self.color_call())
        out.append(("glPushMatrix", ()))
        out += self.transform_calls(self.rng.randint(0, 2))
        sl, st = self.rng.randint(3, 12), self.rng.randint(1, 6)
        if shape == "gluSphere":
            # (no more stacks than slices: libGLU reads the south apex's
            # normal past its slice cache, KNOWN["glu_uninitialized_normals"])
            out.append((shape, (q, self.f(0.2, 0.8), sl, min(max(2, st), sl))))
        elif shape == "gluCylinder":
            out.append((shape, (q, self.f(0.1, 0.6), self.f(0, 0.6), self.f(0.3, 1.2), sl, st)))
        elif shape == "gluDisk":
            out.append((shape, (q, self.f(0, 0.3), self.f(0.4, 0.8), sl, st)))
        else:
            out.append((shape, (q, self.f(0, 0.3), self.f(0.4, 0.8), sl, st, self.f(-180, 180, 1),
                                self.f(-360, 360, 1))))
        out.append(("glPopMatrix", ()))
        return out

    def query_calls(self):
        out = []
        for _ in range(self.rng.randint(1, 3)):
            r = self.rng.random()
            if r < 0.45:
                getter = self.pick(("glGetFloatv", "glGetIntegerv", "glGetBooleanv")
                                   + (() if "get_double" in self.avoid else ("glGetDoublev",)))
                pname = self.pick(SNAP_PNAMES)
                if getter == "glGetIntegerv" and "MATRIX" in pname:
                    getter = "glGetFloatv"  # integer matrices: see _MATRIX_INT_TOL
                out.append((getter, (pname,)))
            elif r < 0.6:
                out.append(("glIsEnabled", (self.pick(CAPS + CLIENT_CAPS),)))
            elif r < 0.75:
                out.append((self.pick(("glGetLightfv", "glGetLightiv")),
                            (f"GL_LIGHT{self.rng.randrange(8)}", self.pick(LIGHT_QUERY_PNAMES))))
            elif r < 0.9:
                out.append((self.pick(("glGetMaterialfv", "glGetMaterialiv")),
                            (self.pick(("GL_FRONT", "GL_BACK")), self.pick(MATERIAL_QUERY_PNAMES))))
            else:
                out.append(("glGetError", ()))
        return out

    def attrib_group(self):
        mask_name = self.pick(sorted(ATTRIB_BITS) + ["GL_ALL_ATTRIB_BITS"])
        mask = ALL_ATTRIB_BITS if mask_name == "GL_ALL_ATTRIB_BITS" else ATTRIB_BITS[mask_name]
        if self.chance(0.3):
            mask |= ATTRIB_BITS[self.pick(sorted(ATTRIB_BITS))]
        g = [("glPushAttrib", (mask,))]
        for _ in range(self.rng.randint(1, 3)):
            # glPopAttrib(GL_LIGHTING_BIT) restores materials in fixedfunc,
            # not in Mesa 22.3 (KNOWN["pop_lighting_materials"]), and an
            # GL_ENABLE_BIT pop the GL_LIGHTi enables
            # (KNOWN["pop_enable_lights"]): nothing touching those in between.
            if mask & LIGHTING_BIT:
                g += self.pick((self.raster_calls, lambda: self.transform_calls(2)))()
                if self.chance(0.4):
                    g.append(("glLightfv", ("GL_LIGHT0", "GL_DIFFUSE", [self.f(0, 1) for _ in range(3)] + [1.0])))
            else:
                g += self.pick((self.raster_calls, lambda: self.transform_calls(2), self.draw_group,
                                self.safe_enables))()
        if self.chance(0.3):
            g += self.query_calls()
        g.append(("glPopAttrib", ()))
        return g

    def safe_enables(self):
        caps = [c for c in CAPS if not c.startswith("GL_LIGHT") and c != "GL_COLOR_MATERIAL"]
        return [(self.pick(("glEnable", "glDisable")), (self.pick(caps),))]

    def bad_group(self):
        r = self.rng.random()
        p = self.pick
        if r < 0.5:
            return [p([
                ("glEnable", (BAD,)), ("glDisable", ("GL_TRIANGLES",)), ("glIsEnabled", (BAD,)),
                ("glMatrixMode", ("GL_LIGHT0",)), ("glPopMatrix", ()),
                ("glFrustum", (-1, 1, -1, 1, 0, 10)), ("glFrustum", (1, 1, -1, 1, 1, 10)),
                ("glOrtho", (-1, 1, -1, 1, 2, 2)), ("glPointSize", (0.0,)), ("glLineWidth", (-1.0,)),
                ("glClear", (COLOR_BUFFER_BIT | 0x1,)), ("glViewport", (0, 0, -1, 10)), ("glDepthFunc", ("GL_LINES",)),
                ("glBlendFunc", (BAD, "GL_ONE")), ("glCullFace", ("GL_CW",)),
                ("glFrontFace", ("GL_FRONT",)), ("glShadeModel", ("GL_FILL",)),
                ("glPolygonMode", ("GL_LEFT", "GL_LINE")), ("glPolygonMode", ("GL_FRONT", "GL_FLAT")),
                ("glLightf", ("GL_LIGHT0", "GL_SPOT_CUTOFF", 100.0)),
                ("glLightf", ("GL_LIGHT0", "GL_SPOT_EXPONENT", 200.0)),
                ("glLightfv", ("GL_LIGHT0", "GL_LINEAR_ATTENUATION", [-1.0])),
                ("glLightfv", (0x4008, "GL_DIFFUSE", [1, 1, 1, 1])),
                ("glLightfv", ("GL_LIGHT1", BAD, [1, 1, 1, 1])),
                ("glMaterialf", ("GL_FRONT", "GL_SHININESS", 129.0)),
                ("glMaterialfv", (BAD, "GL_DIFFUSE", [1, 1, 1, 1])),
                ("glMaterialfv", ("GL_FRONT", BAD, [1, 1, 1, 1])),
                ("glLightModeli", (BAD, 1)), ("glColorMaterial", ("GL_FRONT", "GL_SHININESS")),
                ("glColorMaterial", (BAD, "GL_DIFFUSE")),
                # (glGet* of a bad pname: PyOpenGL raises KeyError itself)
                ("glEndList", ()), ("glNewList", (0, "GL_COMPILE")), ("glNewList", (3, BAD)),
                ("glGenLists", (-1,)), ("glDeleteLists", (1, -1)), ("glCallLists", ([],)),
                ("glDrawArrays", (BAD, 0, 3)), ("glDrawArrays", ("GL_POINTS", 0, -2)),
                ("glDrawElements", ("GL_POINTS", 2, "GL_FLOAT", ("np", "f4", [2], [0, 1]))),
                ("glPopAttrib", ()), ("glPopClientAttrib", ()), ("glPushAttrib", (0,)),
                ("glInterleavedArrays", (BAD, 0, ("packed", [("f4", 3)], [[[0, 0, 0]]]))),
                ("glVertexPointer", (1, "GL_FLOAT", 0, ("np", "f4", [4], [0, 0, 0, 0]))),
                ("glVertexPointer", (3, "GL_UNSIGNED_BYTE", 0, ("np", "u1", [6], [0] * 6))),
                ("glColorPointer", (2, "GL_FLOAT", 0, ("np", "f4", [4], [0] * 4))),
                ("glNormalPointer", ("GL_UNSIGNED_BYTE", 0, ("np", "u1", [6], [0] * 6))),
                ("glEnableClientState", (BAD,)), ("glDepthRange", (0.2, 0.1)),
            ])]
        if r < 0.6:
            return [("glBegin", (p(("GL_POINTS", "GL_TRIANGLES")),)),
                    ("glVertex2f", (0.1, 0.2)), ("glBegin", ("GL_LINES",)), ("glVertex2f", (0.3, 0.1)),
                    ("glEnd", ())]
        if r < 0.67:
            return [("glBegin", (p((15, BAD, -1 & 0xFFFFFFFF)),)), ("glVertex2f", (0.1, 0.2)), ("glEnd", ())]
        if r < 0.72:
            return [("glEnd", ())]
        if r < 0.85:
            mode = p(("GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE"))
            k = {"GL_MODELVIEW": 32, "GL_PROJECTION": 32, "GL_TEXTURE": 10}[mode] + self.rng.randint(-1, 1)
            return ([("glMatrixMode", (mode,))] + [("glPushMatrix", ())] * k + [("glPopMatrix", ())] * k
                    + [("glMatrixMode", ("GL_MODELVIEW",))])
        if r < 0.92:
            k = 16 + self.rng.randint(-1, 1)
            return [("glPushAttrib", (0x1,))] * k + [("glPopAttrib", ())] * k
        return [("glNewList", (20, "GL_COMPILE")), ("glNewList", (21, "GL_COMPILE")),
                ("glTranslatef", (0.1, 0, 0)), ("glEndList", ()), ("glEndList", ()),
                ("glIsList", (20,)), ("glIsList", (21,))]

    def program(self, ngroups):
        rng = self.rng
        groups = [self.setup()] if self.chance(0.85) else []
        if self.chance(0.5):
            groups.append(self.lights_on())
        makers = [(self.draw_group, 22), (self.array_group, 10), (self.list_group, 8),
                  (self.call_group, 6), (self.quadric_calls, 6), (self.transform_calls_group, 6),
                  (self.enable_calls, 7), (self.light_calls, 8), (self.raster_calls, 8),
                  (self.query_calls, 6), (self.attrib_group, 0 if "attrib_stack" in self.avoid else 4),
                  (self.bad_group, 100 * self.errors)]
        total = sum(w for _, w in makers)
        for _ in range(ngroups):
            x = rng.uniform(0, total)
            for make, w in makers:
                x -= w
                if x <= 0:
                    break
            groups.append(make())
        if "texturing" not in self.avoid and self.trng.random() < 0.5:
            for _ in range(self.trng.randint(1, 4)):
                where = self.trng.randint(1 if groups else 0, len(groups))
                groups.insert(where, self.texture_group())
        if "color_sum" not in self.avoid and self.csrng.random() < 0.35:
            for _ in range(self.csrng.randint(1, 3)):
                where = self.csrng.randint(1 if groups else 0, len(groups))
                groups.insert(where, self.color_sum_group())
        self.insert11(groups)
        if "evaluators" not in self.avoid and self.erng.random() < 0.35:
            for _ in range(self.erng.randint(1, 3)):
                where = self.erng.randint(1 if groups else 0, len(groups))
                groups.insert(where, self.eval_group())
        self._steer_smooth_offset(groups)
        return [g for g in groups if g]

    def _steer_smooth_offset(self, groups):
        """An offset group that draws with GL_POLYGON_OFFSET_FILL first, after
        a smooth lines/points group: draw its polygon once without the offset
        first (the first draw after a smooth one loses its offset in Mesa,
        KNOWN["smooth_draw_loses_offset"]).  No random numbers are drawn."""
        after_smooth = False
        for g in groups:
            if id(g) in self._smooth_groups:
                after_smooth = True
            elif after_smooth and id(g) in self._offset_groups:
                group, at, prim = self._offset_groups[id(g)]
                group[at:at] = prim
                after_smooth = False

    # -- evaluators ------------------------------------------------------------------
    def eval_group(self):
        """One or two dimensions: a vertex map and maybe color, normal and
        texture maps (random orders and domains, points in the unit cube),
        maybe GL_AUTO_NORMAL, then glEvalMesh over a glMapGrid, or
        glEvalCoord / glEvalPoint between glBegin and glEnd.  Every
        attribute a map evaluates is set after glBegin and again after the
        evaluation (KNOWN["eval_stale_current"])."""
        r = self.erng
        dims = r.choice((1, 2))
        auto = dims == 2 and r.random() < 0.4
        pre = f"GL_MAP{dims}_"
        g, enabled = [], []
        names = ["VERTEX_3" if r.random() < 0.7 else "VERTEX_4"]
        names += r.sample(["COLOR_4", "NORMAL", r.choice(("TEXTURE_COORD_1", "TEXTURE_COORD_2",
                                                            "TEXTURE_COORD_3", "TEXTURE_COORD_4"))],
                          r.randint(0, 2))
        for name in names:
            k = EVAL_ATTRIBUTES[name]
            u1, u2 = round(r.uniform(-1.0, 0.5), 2), round(r.uniform(0.6, 2.0), 2)
            if r.random() < 0.15:
                u1, u2 = u2, u1  # (a reversed domain)
            # (no order 1 under GL_AUTO_NORMAL: KNOWN["eval_auto_normal_order_one"])
            orders = [r.randint(2 if auto else 1, 5) for _ in range(dims)]
            count = math.prod(orders)
            if name.startswith("VERTEX"):
                pts = [[round(r.uniform(-0.85, 0.85), 3), round(r.uniform(-0.85, 0.85), 3),
                        round(r.uniform(-0.5, 0.5), 3)] for _ in range(count)]
                if k == 4:
                    for p in pts:
                        w = round(r.uniform(0.6, 1.5), 2)
                        p[:] = [round(c * w, 3) for c in p] + [w]
            elif name == "NORMAL":
                pts = [[round(r.uniform(-1, 1), 3) for _ in range(3)] for _ in range(count)]
            else:
                pts = [[round(r.uniform(0, 1), 3) for _ in range(k)] for _ in range(count)]
            values = [c for p in pts for c in p]
            func = r.choice(("glMap1f", "glMap1d")) if dims == 1 else r.choice(("glMap2f",
                                                                                 "glMap2d"))
            dtype = "f4" if func.endswith("f") else "f8"
            shape = orders + [k]
            if dims == 1:
                g.append((func, (pre + name, u1, u2, ("np", dtype, shape, values))))
            else:
                v1, v2 = round(r.uniform(-1.0, 0.5), 2), round(r.uniform(0.6, 2.0), 2)
                g.append((func, (pre + name, u1, u2, v1, v2, ("np", dtype, shape, values))))
            g.append(("glEnable", (pre + name,)))
            enabled.append(pre + name)
        g.append(("glEnable" if auto else "glDisable", ("GL_AUTO_NORMAL",)))
        if r.random() < 0.3:
            g.append(("glEnable", ("GL_NORMALIZE",)))
        how = r.choice(("mesh", "mesh", "coord", "point"))
        n1, n2 = r.randint(1, 6), r.randint(1, 5)
        if how != "coord":
            if dims == 1:
                g.append((r.choice(("glMapGrid1f", "glMapGrid1d")),
                          (n1, round(r.uniform(-1, 0.3), 2), round(r.uniform(0.5, 2), 2))))
            else:
                g.append((r.choice(("glMapGrid2f", "glMapGrid2d")),
                          (n1, round(r.uniform(-1, 0.3), 2), round(r.uniform(0.5, 2), 2),
                           n2, round(r.uniform(-1, 0.3), 2), round(r.uniform(0.5, 2), 2))))
        # (the current values of what the maps evaluate: Mesa's glBegin flushes
        # those set before it, so inside glBegin, and set again after)
        current = [self._color4(r), ("glNormal3f", (0.0, 0.0, 1.0)),
                   ("glTexCoord4f", (round(r.uniform(0, 1), 3), round(r.uniform(0, 1), 3), 0.0,
                                     1.0))]
        if how == "mesh":
            if dims == 1:
                mode = r.choice(("GL_POINT", "GL_LINE"))
                i1 = r.randint(0, n1)
                g.append(("glEvalMesh1", (mode, i1, r.randint(i1, n1))))
            else:
                mode = r.choice(("GL_POINT", "GL_LINE", "GL_FILL", "GL_FILL"))
                i1, j1 = r.randint(0, n1), r.randint(0, n2)
                g.append(("glEvalMesh2", (mode, i1, r.randint(i1, n1), j1, r.randint(j1, n2))))
        else:
            mode = r.choice(("GL_POINTS", "GL_LINE_STRIP", "GL_TRIANGLE_STRIP", "GL_POLYGON"))
            g.append(("glBegin", (mode,)))
            g += current
            for _ in range(r.randint(3, 8)):
                if how == "point":
                    g.append(("glEvalPoint1", (r.randint(0, n1),)) if dims == 1 else
                             ("glEvalPoint2", (r.randint(0, n1), r.randint(0, n2))))
                elif dims == 1:
                    u = round(r.uniform(-0.5, 1.5), 3)
                    g.append(r.choice((("glEvalCoord1f", (u,)), ("glEvalCoord1d", (u,)),
                                       ("glEvalCoord1fv", ([u],)))))
                else:
                    u, v = round(r.uniform(-0.5, 1.5), 3), round(r.uniform(-0.5, 1.5), 3)
                    g.append(r.choice((("glEvalCoord2f", (u, v)), ("glEvalCoord2d", (u, v)),
                                       ("glEvalCoord2fv", ([u, v],)))))
            g.append(("glEnd", ()))
        g += current
        if r.random() < 0.6:
            g += [("glDisable", (t,)) for t in enabled]
        return g

    # -- the color sum ---------------------------------------------------------------
    def secondary_call(self, r):
        form = r.choice(("glSecondaryColor3f", "glSecondaryColor3d", "glSecondaryColor3fv",
                         "glSecondaryColor3ub", "glSecondaryColor3us", "glSecondaryColor3b"))
        values = [round(r.uniform(-0.2, 0.7), 3) for _ in range(3)]
        if form.endswith(("ub", "us")):
            hi = 255 if form.endswith("ub") else 65535
            values = [int(max(v, 0.0) * hi) for v in values]
        elif form.endswith("b"):
            values = [int(v * 127) for v in values]
        return (form, (values,)) if form.endswith("v") else (form, tuple(values))

    def color_sum_group(self):
        """GL_COLOR_SUM on (mostly) or off, maybe a secondary color before the
        primitive, then a primitive with a secondary color at every vertex or
        none (as colors: KNOWN["color_joins_mid_primitive"]).  What follows
        draws with it; lit draws are unaffected (colorsum.py)."""
        r = self.csrng
        g = [("glEnable" if r.random() < 0.75 else "glDisable", ("GL_COLOR_SUM",))]
        if r.random() < 0.5:
            g.append(self.secondary_call(r))
        # (two triangles, never three in a draw: KNOWN["llvmpipe_nine_vertex_triangles"])
        mode = r.choice(("GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_POLYGON", "GL_LINE_STRIP",
                         "GL_POINTS"))
        n = {"GL_TRIANGLES": 6, "GL_TRIANGLE_STRIP": 5, "GL_POLYGON": 5, "GL_LINE_STRIP": 4,
             "GL_POINTS": 5}[mode]
        per_vertex, colors = r.random() < 0.6, r.random() < 0.5

        def color():  # (dark enough for the sum to show)
            c = tuple(round(r.uniform(0, 0.6), 3) for _ in range(3))
            return ("glColor4f", c + ((round(r.uniform(0.2, 1), 3),) if self.rgba else (1.0,)))
        if not colors:
            g.append(color())
        g.append(("glBegin", (mode,)))
        for p in self.positions_from(r, mode, n):
            if colors:
                g.append(color())
            if per_vertex:
                g.append(self.secondary_call(r))
            g.append(("glVertex3f", p))
        g.append(("glEnd", ()))
        return g

    def transform_calls_group(self):
        return self.transform_calls(self.rng.randint(1, 3))

    # -- texturing -------------------------------------------------------------------
    def texture_setup(self, t):
        """Two texture units' worth of textures: glGenTextures, images with
        random texels in the base formats, filters, wraps, mip levels."""
        r = self.trng
        g = [("glGenTextures", (3,))]
        for name in (1, 2, 3):
            target = "GL_TEXTURE_2D" if name != 3 else r.choice(("GL_TEXTURE_1D",
                                                                  "GL_TEXTURE_2D"))
            self.tex_targets[name] = target
            g.append(("glBindTexture", (target, name)))
            w = r.choice((1, 2, 4, 8, 3, 5))
            h = 1 if target == "GL_TEXTURE_1D" else r.choice((1, 2, 4, 8, 3, 6))
            internal = r.choice(TEX_INTERNAL)
            fmt = r.choice(tuple(TEX_FORMATS))
            n = TEX_FORMATS[fmt]
            mip = r.random() < 0.5
            align = r.choice((1, 2, 4, 8))
            g.append(("glPixelStorei", ("GL_UNPACK_ALIGNMENT", align)))
            g += self.texture_parameters(target)
            levels = [(w, h)]
            if mip:
                while levels[-1] != (1, 1):
                    lw, lh = levels[-1]
                    levels.append((max(lw // 2, 1), max(lh // 2, 1)))
            for level, (lw, lh) in enumerate(levels):
                # Rows padded to the alignment: the data holds exactly what GL
                # reads (a shorter buffer is fixedfunc's ValueError, where
                # Mesa reads past it).
                ubyte = r.random() < 0.5
                size = 1 if ubyte else 4
                row = -(-(lw * n * size) // align) * align
                count = (row * (lh - 1) + lw * n * size) // size
                if ubyte:
                    data = ("np", "uint8", [count], [r.randrange(256) for _ in range(count)])
                else:
                    data = ("np", "float32", [count],
                            [round(r.uniform(-0.2, 1.2), 3) for _ in range(count)])
                gltype = "GL_UNSIGNED_BYTE" if ubyte else "GL_FLOAT"
                if target == "GL_TEXTURE_1D":
                    g.append(("glTexImage1D", (target, level, internal, lw, 0, fmt, gltype,
                                               data)))
                else:
                    g.append(("glTexImage2D", (target, level, internal, lw, lh, 0, fmt, gltype,
                                               data)))
        g.append(("glPixelStorei", ("GL_UNPACK_ALIGNMENT", 4)))
        return g

    def texture_parameters(self, target):
        r = self.trng
        out = []
        for _ in range(r.randint(1, 4)):
            k = r.random()
            if k < 0.3:
                out.append(("glTexParameteri", (target, "GL_TEXTURE_MIN_FILTER",
                                                r.choice(MIN_FILTERS))))
            elif k < 0.5:
                out.append(("glTexParameteri", (target, "GL_TEXTURE_MAG_FILTER",
                                                r.choice(("GL_NEAREST", "GL_LINEAR")))))
            elif k < 0.8:
                out.append((r.choice(("glTexParameteri", "glTexParameterf")),
                            (target, r.choice(("GL_TEXTURE_WRAP_S", "GL_TEXTURE_WRAP_T")),
                             r.choice(WRAPS))))
            elif k < 0.9:
                out.append(("glTexParameterfv", (target, "GL_TEXTURE_BORDER_COLOR",
                                                 [round(r.uniform(0, 1), 3) for _ in range(4)])))
            else:
                out.append(("glTexParameterf", (target, r.choice(("GL_TEXTURE_MIN_LOD",
                                                                  "GL_TEXTURE_MAX_LOD",
                                                                  "GL_TEXTURE_LOD_BIAS")),
                                                round(r.uniform(-2, 3), 2))))
        return out

    def texture_group(self):
        """Texture state on unit 0 or 1, then a textured primitive."""
        r = self.trng
        g = []
        if not self.tex_targets:
            g += self.texture_setup(0)
        unit = 0 if r.random() < 0.6 else 1
        g.append(("glActiveTexture", (f"GL_TEXTURE{unit}",)))
        for _ in range(r.randint(1, 5)):
            k = r.random()
            if k < 0.25:
                name = r.choice((1, 2, 3))
                target = self.tex_targets[name]
                g.append(("glBindTexture", (target, name)))
                g.append(("glEnable" if r.random() < 0.85 else "glDisable", (target,)))
            elif k < 0.45:
                mode = r.choice(ENV_MODES)
                g.append(("glTexEnvi", ("GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", mode)))
                if mode == "GL_COMBINE":
                    g += self.combine_calls()
            elif k < 0.55:
                g.append(("glTexEnvfv", ("GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR",
                                         [round(r.uniform(-0.2, 1.2), 3) for _ in range(4)])))
            elif k < 0.7:
                coord = r.choice(("GL_S", "GL_T"))
                mode = r.choice(TEXGEN_MODES)
                g.append(("glTexGeni", (coord, "GL_TEXTURE_GEN_MODE", mode)))
                if mode in ("GL_OBJECT_LINEAR", "GL_EYE_LINEAR"):
                    plane = "GL_OBJECT_PLANE" if mode == "GL_OBJECT_LINEAR" else "GL_EYE_PLANE"
                    g.append(("glTexGenfv", (coord, plane,
                                             [round(r.uniform(-1.5, 1.5), 2) for _ in range(4)])))
                g.append(("glEnable" if r.random() < 0.7 else "glDisable",
                          ("GL_TEXTURE_GEN_" + coord[-1],)))
            elif k < 0.8:
                name = r.choice((1, 2, 3))
                g.append(("glBindTexture", (self.tex_targets[name], name)))
                g += self.texture_parameters(self.tex_targets[name])
            elif unit == 0:  # (KNOWN["texture_matrix_other_unit"]: unit 0's only)
                g.append(("glMatrixMode", ("GL_TEXTURE",)))
                g.append(r.choice((("glRotatef", (round(r.uniform(0, 90), 1), 0, 0, 1)),
                                   ("glScalef", (round(r.uniform(0.5, 2), 2),
                                                 round(r.uniform(0.5, 2), 2), 1.0)),
                                   ("glTranslatef", (round(r.uniform(-0.5, 0.5), 2), 0.25, 0.0)),
                                   ("glLoadIdentity", ()))))
                g.append(("glMatrixMode", ("GL_MODELVIEW",)))
        g.append(("glActiveTexture", ("GL_TEXTURE0",)))
        g += self.textured_primitive()
        return g

    def combine_calls(self):
        r = self.trng
        out = [("glTexEnvi", ("GL_TEXTURE_ENV", "GL_COMBINE_RGB", r.choice(COMBINE_RGB))),
               ("glTexEnvi", ("GL_TEXTURE_ENV", "GL_COMBINE_ALPHA", r.choice(COMBINE_RGB[:6])))]
        for i in range(3):
            if r.random() < 0.5:
                out.append(("glTexEnvi", ("GL_TEXTURE_ENV", f"GL_SOURCE{i}_RGB",
                                          r.choice(COMBINE_SOURCES))))
            if r.random() < 0.3:
                out.append(("glTexEnvi", ("GL_TEXTURE_ENV", f"GL_SOURCE{i}_ALPHA",
                                          r.choice(COMBINE_SOURCES))))
            if r.random() < 0.3:
                out.append(("glTexEnvi", ("GL_TEXTURE_ENV", f"GL_OPERAND{i}_RGB",
                                          r.choice(("GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR",
                                                    "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA")))))
            if r.random() < 0.2:
                out.append(("glTexEnvi", ("GL_TEXTURE_ENV", f"GL_OPERAND{i}_ALPHA",
                                          r.choice(("GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA")))))
        if r.random() < 0.3:
            out.append(("glTexEnvf", ("GL_TEXTURE_ENV", r.choice(("GL_RGB_SCALE",
                                                                  "GL_ALPHA_SCALE")),
                                      r.choice((1.0, 2.0, 4.0)))))
        return out

    def textured_primitive(self):
        """Triangles, quads or a strip with per-vertex coordinates for both units."""
        r = self.trng
        mode = r.choice(("GL_TRIANGLES", "GL_QUADS", "GL_TRIANGLE_STRIP", "GL_POLYGON"))
        n = {"GL_TRIANGLES": 6, "GL_QUADS": 4, "GL_TRIANGLE_STRIP": 5, "GL_POLYGON": 5}[mode]
        pts = self.positions_from(r, mode, n)
        out = [("glBegin", (mode,))]
        lo, hi = (-0.6, 1.6) if r.random() < 0.5 else (0.0, 1.0)
        # Colors at every vertex or none (KNOWN["color_joins_mid_primitive"]),
        # with four components or alpha 1 as the program's policy says.
        colors = r.random() < 0.5
        for p in pts:
            if colors:
                c = [round(r.uniform(0, 1), 3) for _ in range(3)]
                out.append(("glColor4f", tuple(c) + ((round(r.uniform(0, 1), 3),) if self.rgba
                                                     else (1.0,))))
            s_, t_ = round(r.uniform(lo, hi), 3), round(r.uniform(lo, hi), 3)
            # A program's texture coordinates all have four components, or
            # all two: Mesa keeps an earlier q for glTexCoord2 after
            # glTexCoord4 as it keeps alpha (KNOWN["color3_after_color4"]).
            if self.tex4:
                out.append(("glTexCoord4f", (s_, t_, 0.0, round(r.uniform(0.6, 1.6), 3))))
            else:
                out.append(("glTexCoord2f", (s_, t_)))
            out.append(("glMultiTexCoord2f", ("GL_TEXTURE1", round(r.uniform(lo, hi), 3),
                                              round(r.uniform(lo, hi), 3))))
            out.append(("glNormal3f", (0.0, 0.0, 1.0)))
            out.append(("glVertex3f", p))
        out.append(("glEnd", ()))
        return out

    def positions_from(self, r, mode, n):
        if mode in ("GL_QUADS", "GL_POLYGON"):
            cx, cy, rad = r.uniform(-0.3, 0.3), r.uniform(-0.3, 0.3), r.uniform(0.4, 0.8)
            a0 = r.uniform(0, 6.28)
            return [(round(cx + rad * math.cos(a0 + 6.283 * k / n), 3),
                     round(cy + rad * math.sin(a0 + 6.283 * k / n), 3), 0.1)
                    for k in range(n)]
        return [(round(r.uniform(-0.9, 0.9), 3), round(r.uniform(-0.9, 0.9), 3),
                 round(r.uniform(-0.5, 0.5), 3)) for _ in range(n)]


def generate(seed, groups=None, errors=0.08, avoid=()):
    """A random program (a list of call groups) from ``seed``; ``avoid``
    names :data:`FEATURES` to leave out."""
    gen = _Gen(seed, errors, avoid)
    n = groups if groups is not None else gen.rng.randint(4, 16)
    return gen.program(n)


# -- what is compared at the end -------------------------------------------------
SNAP_PNAMES = [
    "GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_TEXTURE_MATRIX",
    "GL_MODELVIEW_STACK_DEPTH", "GL_PROJECTION_STACK_DEPTH", "GL_TEXTURE_STACK_DEPTH",
    "GL_MATRIX_MODE", "GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS",
    "GL_SHADE_MODEL", "GL_EDGE_FLAG", "GL_VIEWPORT", "GL_DEPTH_RANGE", "GL_COLOR_CLEAR_VALUE",
    "GL_DEPTH_CLEAR_VALUE", "GL_DEPTH_FUNC", "GL_DEPTH_WRITEMASK", "GL_COLOR_WRITEMASK",
    "GL_BLEND_SRC", "GL_BLEND_DST", "GL_CULL_FACE_MODE", "GL_FRONT_FACE", "GL_POINT_SIZE",
    "GL_LINE_WIDTH", "GL_POLYGON_MODE", "GL_LIGHT_MODEL_AMBIENT", "GL_LIGHT_MODEL_LOCAL_VIEWER",
    "GL_LIGHT_MODEL_TWO_SIDE", "GL_LIGHT_MODEL_COLOR_CONTROL", "GL_COLOR_MATERIAL_FACE",
    "GL_COLOR_MATERIAL_PARAMETER", "GL_ATTRIB_STACK_DEPTH", "GL_CLIENT_ATTRIB_STACK_DEPTH",
    "GL_LIST_BASE", "GL_LIST_INDEX", "GL_LIST_MODE",
    "GL_VERTEX_ARRAY_SIZE", "GL_VERTEX_ARRAY_TYPE", "GL_VERTEX_ARRAY_STRIDE",
    "GL_COLOR_ARRAY_SIZE", "GL_COLOR_ARRAY_TYPE", "GL_COLOR_ARRAY_STRIDE",
    "GL_NORMAL_ARRAY_TYPE", "GL_NORMAL_ARRAY_STRIDE",
    "GL_TEXTURE_COORD_ARRAY_SIZE", "GL_TEXTURE_COORD_ARRAY_TYPE",
    "GL_ACTIVE_TEXTURE", "GL_TEXTURE_BINDING_1D", "GL_TEXTURE_BINDING_2D",
    "GL_CURRENT_SECONDARY_COLOR", "GL_COLOR_SUM",
]
LIGHT_QUERY_PNAMES = ["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION",
                      "GL_SPOT_DIRECTION", "GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF",
                      "GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION",
                      "GL_QUADRATIC_ATTENUATION"]
MATERIAL_QUERY_PNAMES = ["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_SHININESS"]
# Every queried value, light positions and spot directions included (glLight
# transforms them in GLfloat as Mesa does), must come out exactly.


def _snapshot_queries():
    out = []
    for pname in SNAP_PNAMES:
        getter = "glGetFloatv" if ("MATRIX" in pname or "COLOR" in pname.replace("COLOR_MATERIAL", "")
                                   or pname in ("GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS",
                                                "GL_DEPTH_RANGE", "GL_DEPTH_CLEAR_VALUE",
                                                "GL_POINT_SIZE", "GL_LINE_WIDTH",
                                                "GL_LIGHT_MODEL_AMBIENT")) else "glGetIntegerv"
        if pname in ("GL_COLOR_WRITEMASK", "GL_LIGHT_MODEL_COLOR_CONTROL", "GL_COLOR_ARRAY_SIZE",
                     "GL_COLOR_ARRAY_TYPE", "GL_COLOR_ARRAY_STRIDE", "GL_COLOR_MATERIAL_FACE",
                     "GL_COLOR_MATERIAL_PARAMETER"):
            getter = "glGetIntegerv"
        out.append((getter, (pname,)))
    out += [("glIsEnabled", (cap,)) for cap in CAPS + CLIENT_CAPS]
    out += [("glIsEnabled", (cap,)) for cap in ("GL_TEXTURE_1D", "GL_TEXTURE_2D",
                                                 "GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T")]
    out += [("glGetTexEnviv", ("GL_TEXTURE_ENV", p)) for p in (
        "GL_TEXTURE_ENV_MODE", "GL_COMBINE_RGB", "GL_COMBINE_ALPHA", "GL_SOURCE0_RGB",
        "GL_OPERAND0_RGB")]
    out += [("glGetTexEnvfv", ("GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR"))]
    out += [("glGetTexGenfv", (c, p)) for c in ("GL_S", "GL_T")
            for p in ("GL_OBJECT_PLANE", "GL_EYE_PLANE")]
    out += [("glGetTexParameteriv", ("GL_TEXTURE_2D", p)) for p in (
        "GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER", "GL_TEXTURE_WRAP_S")]
    for i in range(8):
        out += [("glGetLightfv", (f"GL_LIGHT{i}", p)) for p in LIGHT_QUERY_PNAMES]
    for face in ("GL_FRONT", "GL_BACK"):
        out += [("glGetMaterialfv", (face, p)) for p in MATERIAL_QUERY_PNAMES]
    out += [("glIsList", (n,)) for n in range(1, 12)] + [("glIsList", (20,)), ("glIsList", (21,))]
    out.append(("glGetError", ()))
    return out


# Issue 11's state (not in SNAP_PNAMES, which the query groups pick from).
SNAP11_FLOATS = (
    "GL_FOG_COLOR", "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END", "GL_FOG_INDEX",
    "GL_CURRENT_FOG_COORD", "GL_ALPHA_TEST_REF", "GL_BLEND_COLOR", "GL_POLYGON_OFFSET_FACTOR",
    "GL_POLYGON_OFFSET_UNITS", "GL_POINT_SIZE_MIN", "GL_POINT_SIZE_MAX",
    "GL_POINT_FADE_THRESHOLD_SIZE", "GL_POINT_DISTANCE_ATTENUATION",
    "GL_CURRENT_RASTER_POSITION", "GL_CURRENT_RASTER_COLOR", "GL_CURRENT_RASTER_DISTANCE",
    "GL_ZOOM_X", "GL_ZOOM_Y", "GL_RED_SCALE", "GL_RED_BIAS", "GL_GREEN_SCALE", "GL_BLUE_BIAS",
    "GL_ALPHA_SCALE", "GL_ALPHA_BIAS", "GL_DEPTH_SCALE", "GL_DEPTH_BIAS", "GL_ACCUM_CLEAR_VALUE")
SNAP11_INTS = (
    "GL_FOG_MODE", "GL_FOG_COORD_SRC", "GL_FOG_HINT", "GL_ALPHA_TEST_FUNC", "GL_SCISSOR_BOX",
    "GL_STENCIL_FUNC", "GL_STENCIL_REF", "GL_STENCIL_VALUE_MASK", "GL_STENCIL_WRITEMASK",
    "GL_STENCIL_FAIL", "GL_STENCIL_PASS_DEPTH_FAIL", "GL_STENCIL_PASS_DEPTH_PASS",
    "GL_STENCIL_BACK_FUNC", "GL_STENCIL_BACK_REF", "GL_STENCIL_BACK_VALUE_MASK",
    "GL_STENCIL_BACK_WRITEMASK", "GL_STENCIL_BACK_FAIL", "GL_STENCIL_BACK_PASS_DEPTH_FAIL",
    "GL_STENCIL_BACK_PASS_DEPTH_PASS", "GL_STENCIL_CLEAR_VALUE", "GL_BLEND_SRC_RGB",
    "GL_BLEND_DST_RGB", "GL_BLEND_SRC_ALPHA", "GL_BLEND_DST_ALPHA", "GL_BLEND_EQUATION_RGB",
    "GL_BLEND_EQUATION_ALPHA", "GL_LOGIC_OP_MODE", "GL_LINE_STIPPLE_PATTERN",
    "GL_LINE_STIPPLE_REPEAT", "GL_POINT_SPRITE_COORD_ORIGIN", "GL_CURRENT_RASTER_POSITION_VALID",
    "GL_INDEX_SHIFT", "GL_INDEX_OFFSET", "GL_MAP_COLOR", "GL_MAP_STENCIL", "GL_UNPACK_ALIGNMENT",
    "GL_UNPACK_ROW_LENGTH", "GL_UNPACK_SKIP_ROWS", "GL_UNPACK_SKIP_PIXELS", "GL_UNPACK_LSB_FIRST",
    "GL_UNPACK_SWAP_BYTES", "GL_PACK_ALIGNMENT", "GL_PACK_ROW_LENGTH", "GL_ACCUM_RED_BITS",
    "GL_STENCIL_BITS")
SNAP11_CAPS = ("GL_FOG", "GL_ALPHA_TEST", "GL_SCISSOR_TEST", "GL_STENCIL_TEST",
               "GL_COLOR_LOGIC_OP", "GL_LINE_SMOOTH", "GL_LINE_STIPPLE", "GL_POINT_SMOOTH",
               "GL_POINT_SPRITE", "GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE",
               "GL_POLYGON_OFFSET_POINT", "GL_POLYGON_STIPPLE", "GL_POLYGON_SMOOTH",
               "GL_FOG_COORD_ARRAY") + tuple(f"GL_CLIP_PLANE{i}" for i in range(6))


def _snapshot11():
    out = [("glGetFloatv", (p,)) for p in SNAP11_FLOATS]
    out += [("glGetIntegerv", (p,)) for p in SNAP11_INTS]
    out += [("glIsEnabled", (c,)) for c in SNAP11_CAPS]
    out += [("glGetClipPlane", (f"GL_CLIP_PLANE{i}",)) for i in range(6)]
    # (PyOpenGL's 128-byte stipple array holds the pattern under alignments
    # 1, 2 and 4 only: _stipple_past_array)
    out += [("glGetTexEnviv", ("GL_POINT_SPRITE", "GL_COORD_REPLACE")),
            ("glPixelStorei", ("GL_PACK_ALIGNMENT", 4)), ("glGetPolygonStipple", ())]
    # the depth and stencil buffers, value by value
    out += [("glReadPixels", (0, 0, WIDTH, HEIGHT, "GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE")),
            ("glReadPixels", (0, 0, WIDTH, HEIGHT, "GL_DEPTH_COMPONENT", "GL_UNSIGNED_INT"))]
    return out


SNAPSHOT = _snapshot_queries()
SNAPSHOT[-1:-1] = _snapshot11()  # (glGetError stays last)


# -- running a program on one side ------------------------------------------------
def _value(r):
    """A query's result as plain data: (type, dtype, shape, values)."""
    if r is None:
        return None
    if isinstance(r, (bytes, bytearray)):
        return ("bytes", len(r), bytes(r))
    a = np.asarray(r)
    return (type(r).__name__, a.dtype.str, a.shape, a.ravel().tolist())


class _Env:
    def __init__(self, gl, glu, mesa):
        self.gl, self.glu, self.mesa = gl, glu, mesa
        self.quadrics = {}
        self.keep = []  # arrays PyOpenGL may point at

    def arg(self, a):
        if isinstance(a, str):
            return getattr(self.glu if a.startswith("GLU_") else self.gl, a)
        if isinstance(a, tuple) and a and isinstance(a[0], str):
            tag = a[0]
            if tag == "np":
                arr = np.array(a[3], dtype=a[1]).reshape(a[2])
                self.keep.append(arr)
                return arr
            if tag == "packed":
                return packed_bytes(a[1], a[2])
            if tag == "Q":
                if a[1] not in self.quadrics:
                    self.quadrics[a[1]] = self.glu.gluNewQuadric()
                return self.quadrics[a[1]]
        if isinstance(a, tuple):
            return tuple(self.arg(x) for x in a)
        return a

    def func(self, name):
        return getattr(self.glu if name.startswith("glu") else self.gl, name)


def packed_bytes(fields, rows):
    out = bytearray()
    for row in rows:
        for (dt, cnt), vals in zip(fields, row):
            out += np.asarray(vals[:cnt] + [0] * (cnt - len(vals)), dtype=dt).tobytes()
    return bytes(out)


def execute(gl, glu, program, checking="on", mesa=False, width=WIDTH, height=HEIGHT):
    """Run ``program`` in the current context; a plain-data record of it."""
    import fixedfunc
    errors = _gl_errors(gl)
    env = _Env(gl, glu, mesa)
    off = checking == "off"
    if not mesa:
        # Mesa's EGL pbuffer has no accumulation buffer (README): nor here.
        from . import gl as _ffgl
        _ffgl._ctx.state.pixel.accum_bits = 0
    calls, group_errors = [], []
    for group in program:
        out = []
        first = None  # Mesa, checking off: the first error of the group
        if off and not mesa:
            fixedfunc.ERROR_CHECKING = False
        for name, args in group:
            try:
                r = env.func(name)(*[env.arg(a) for a in args])
                if off and mesa and name == "glGetError":
                    r, first = (first or 0), None
                out.append(("ok", _value(r) if name in QUERIES else None))
            except errors as exc:
                if off and mesa:
                    first = first or int(exc.err)
                    out.append(("erred", None))  # what was returned is undefined
                else:
                    out.append(("err", int(exc.err)))
            except Exception as exc:  # noqa: BLE001 - any other exception is a divergence
                out.append(("exc", type(exc).__name__, str(exc)[:300]))
        if off:
            if mesa:
                # what PyOpenGL did not read (its checks were suspended)
                group_errors.append(first or int(gl.glGetError()))
            else:
                group_errors.append(int(gl.glGetError()))
                fixedfunc.ERROR_CHECKING = True
        calls.append(out)
    fixedfunc.ERROR_CHECKING = True
    state = {}
    for name, args in SNAPSHOT:
        key = name + "(" + ", ".join(map(str, args)) + ")"
        try:
            state[key] = ("ok", _value(env.func(name)(*[env.arg(a) for a in args])))
        except errors as exc:
            state[key] = ("err", int(exc.err))
        except Exception as exc:  # noqa: BLE001
            state[key] = ("exc", type(exc).__name__, str(exc)[:300])
    try:
        gl.glFinish()
        px = gl.glReadPixels(0, 0, width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        pixels = bytes(px)
    except Exception as exc:  # noqa: BLE001
        pixels = ("exc", type(exc).__name__, str(exc)[:300])
    return {"calls": calls, "group_errors": group_errors, "state": state, "pixels": pixels}


def _gl_errors(gl):
    import fixedfunc
    if gl.__name__.startswith("OpenGL"):
        from OpenGL.error import GLError
        return (GLError, fixedfunc.GLError)
    return (fixedfunc.GLError,)


def run_local(side, program, checking="on", width=WIDTH, height=HEIGHT):
    """Run ``program`` in this process on ``side`` ("mesa", "egl", "osmesa")."""
    from . import testing
    if side == "mesa":
        def fn(gl, glu):
            _resume_pyopengl_checking()
            testing._prepare_mesa(gl, width, height)
            return execute(gl, glu, program, checking, mesa=True, width=width, height=height)
        return testing.run_mesa(fn, width, height)
    return testing.run_fixedfunc(
        lambda gl, glu: execute(gl, glu, program, checking, width=width, height=height),
        side, width, height)


def _resume_pyopengl_checking():
    """PyOpenGL suspends its error checks from a glBegin to the next glEnd,
    in a flag of the process, not of the context: a glBegin compiled into a
    list without its glEnd leaves them off for the programs that follow."""
    from OpenGL.GL import exceptional
    if hasattr(exceptional, "_block_checking"):
        exceptional._block_checking("onEnd")
        exceptional._suspend_c_checking(False)


def _prepare_process(side):
    if side == "mesa":
        os.environ["PYOPENGL_PLATFORM"] = "egl"
        os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    import warnings
    from .state import NotEmulatedWarning
    # As under pytest: a capability fixedfunc does not render is an error.
    warnings.simplefilter("error", NotEmulatedWarning)


def _worker_main(side, conn):
    _prepare_process(side)
    while True:
        try:
            msg = conn.recv()
        except EOFError:
            return
        if msg is None:
            return
        program, checking = msg
        try:
            res = run_local(side, program, checking)
        except BaseException:  # noqa: BLE001
            res = {"fatal": traceback.format_exc()[-2000:]}
        conn.send(res)


class Worker:
    """One long-lived process running programs on one side."""

    def __init__(self, side, timeout=60.0):
        self.side, self.timeout = side, timeout
        self.proc = self.conn = None
        self.restarts = 0

    def start(self):
        import multiprocessing as mp
        ctx = mp.get_context("spawn")
        parent, child = ctx.Pipe()
        self.proc = ctx.Process(target=_worker_main, args=(self.side, child), daemon=True,
                                name=f"fuzz-{self.side}")
        self.proc.start()
        child.close()
        self.conn = parent

    def send(self, program, checking):
        if self.proc is None or not self.proc.is_alive():
            if self.proc is not None:
                self.restarts += 1
            self.start()
        self.conn.send((program, checking))

    def receive(self):
        try:
            if self.conn.poll(self.timeout):
                return self.conn.recv()
            why = f"timed out after {self.timeout:.0f} s"
        except (EOFError, OSError):
            why = "died"
        code = self.kill()
        return {"crash": f"the {self.side} worker {why} (exit code {code})"}

    def run(self, program, checking="on"):
        self.send(program, checking)
        return self.receive()

    def kill(self):
        code = None
        if self.proc is not None:
            if self.proc.is_alive():
                self.proc.kill()
            self.proc.join(5)
            code = self.proc.exitcode
        self.proc = None
        return code

    def close(self):
        if self.proc is not None and self.proc.is_alive():
            try:
                self.conn.send(None)
                self.proc.join(5)
            except (OSError, BrokenPipeError):
                pass
        self.kill()


# -- comparing ----------------------------------------------------------------------
@dataclass
class Divergence:
    kind: tuple          # what the shrinker keeps: position-independent
    where: str           # "group 3, call 2 (glEnd)", "state ...", "pixels"
    mesa: object
    fixedfunc: object

    def __str__(self):
        return f"{self.where}: Mesa {_fmt(self.mesa)} / fixedfunc {_fmt(self.fixedfunc)}"


def _fmt(v):
    if isinstance(v, tuple) and v and v[0] == "err":
        return _ERROR_NAMES.get(v[1], hex(v[1]))
    if isinstance(v, tuple) and v and v[0] == "ok" and len(v) == 2:
        if v[1] is None:
            return "no error"
        t = v[1]
        if isinstance(t, tuple) and len(t) == 4:
            vals = t[3]
            return f"{t[0]}[{t[1]}]{list(t[2]) if t[2] else ''} {vals if len(vals) != 1 else vals[0]}"
        return repr(t)
    if isinstance(v, int):
        return _ERROR_NAMES.get(v, hex(v)) if v else "no error"
    return repr(v)[:400]


_ERROR_NAMES = {0x500: "GL_INVALID_ENUM", 0x501: "GL_INVALID_VALUE", 0x502: "GL_INVALID_OPERATION",
                0x503: "GL_STACK_OVERFLOW", 0x504: "GL_STACK_UNDERFLOW", 0x505: "GL_OUT_OF_MEMORY"}


# Depth values read back may differ by this much (in steps of the 24-bit
# depth buffer) in a program that enables a user clip plane or draws
# polygons outlined or as points, or stipple lines: the depths of polygons
# that a volume plane and a user plane both cut, of outlined polygons' edges
# under a depth range other than [0, 1], and of stippled lines' pieces, are
# not matched to the bit yet (README; fuzz seeds 5, 6002, 6092, 282; the
# largest seen is 2).  Elsewhere depths
# compare exactly.
DEPTH_TOLERANCE = 8


def _depth_slack(program):
    """DEPTH_TOLERANCE where the program has one of its causes, else 0."""
    for n, a in _flat(program):
        if n == "glEnable" and (str(a[0]).startswith("GL_CLIP_PLANE") or a[0] in CLIP_PLANES_6_7):
            return DEPTH_TOLERANCE
        if n == "glPolygonMode" and len(a) > 1 and a[1] in ("GL_LINE", "GL_POINT"):
            return DEPTH_TOLERANCE
        if n.startswith("gluQuadricDrawStyle") and len(a) > 1 and a[1] != "GLU_FILL":
            return DEPTH_TOLERANCE
        if n == "glEnable" and a[0] == "GL_LINE_STIPPLE":  # (fuzz seed 282: a step)
            return DEPTH_TOLERANCE
    return 0


def _depth_close(name, args, e, a, slack):
    """A glReadPixels of GL_DEPTH_COMPONENT whose values differ by no more
    than ``slack`` 24-bit steps (and a step of the type read)."""
    if not slack or name != "glReadPixels" or len(args) < 6 or args[4] != "GL_DEPTH_COMPONENT":
        return False
    try:
        (_, ev), (_, av) = e, a
        if ev[0] == "bytes" and av[0] == "bytes":
            x, y, scale = np.frombuffer(ev[2], np.uint8), np.frombuffer(av[2], np.uint8), 255.0
        elif ev[:3] == av[:3]:
            x, y = np.asarray(ev[3], np.float64), np.asarray(av[3], np.float64)
            dt = np.dtype(ev[1])
            scale = 1.0 if dt.kind == "f" else float(np.iinfo(dt).max)
        else:
            return False
    except (TypeError, ValueError):
        return False
    if x.shape != y.shape:
        return False
    d = np.abs(x.astype(np.float64) - y.astype(np.float64)) / scale
    return bool((d <= slack / 16777215.0 + (1.0 / scale if scale > 1 else 0.0)
                 + 1e-12).all())


def _signature_args(name, args):
    """The enum arguments of a call, which say what kind of call it is."""
    return tuple(a for a in args if isinstance(a, str))[:2]


def compare(program, mesa, ff, checking="on", pixel_threshold=0):
    """The divergences between two records of ``program``, first first."""
    out = []
    for side, res in (("mesa", mesa), ("fixedfunc", ff)):
        if "crash" in res or "fatal" in res:
            out.append(Divergence(("crash", side), f"{side} worker",
                                  res.get("crash") or res.get("fatal"), None))
    if out:
        return out
    slack = _depth_slack(program)
    for gi, (group, ecalls, acalls) in enumerate(zip(program, mesa["calls"], ff["calls"])):
        for ci, ((name, args), e, a) in enumerate(zip(group, ecalls, acalls)):
            where = f"group {gi}, call {ci} ({name})"
            if e[0] == "exc" or a[0] == "exc":
                if e != a:
                    side = "fixedfunc" if a[0] == "exc" else "mesa"
                    exc = a if a[0] == "exc" else e
                    out.append(Divergence(("exception", name, side, exc[1]), where, e, a))
                continue
            if checking == "off":
                if e[0] == "erred":
                    continue  # the value of a failed query is undefined
                if a[0] == "err":  # fixedfunc raised with checking off
                    out.append(Divergence(("raised_unchecked", name), where, e, a))
                    continue
            if e[0] != a[0] or (e[0] == "err" and e[1] != a[1]):
                ecode = e[1] if e[0] == "err" else 0
                acode = a[1] if a[0] == "err" else 0
                out.append(Divergence(("error", name, ecode, acode), where, e, a))
            elif e[0] == "ok" and e != a and not _depth_close(name, args, e, a, slack):
                out.append(Divergence(("query", name) + _signature_args(name, args), where, e, a))
        if checking == "off" and gi < len(mesa["group_errors"]):
            ge, ga = mesa["group_errors"][gi], ff["group_errors"][gi]
            if ge != ga:
                out.append(Divergence(("group_error", ge, ga), f"group {gi}: glGetError at its end",
                                      ge, ga))
    snap = {name + "(" + ", ".join(map(str, args)) + ")": (name, args) for name, args in SNAPSHOT}
    for key, e in mesa["state"].items():
        a = ff["state"].get(key)
        if e != a and not _depth_close(*snap.get(key, ("", ())), e, a, slack):
            out.append(Divergence(("state", key), f"state {key}", e, a))
    pe, pa = mesa["pixels"], ff["pixels"]
    if isinstance(pe, bytes) and isinstance(pa, bytes) and len(pe) == len(pa):
        d = np.abs(np.frombuffer(pe, np.uint8).astype(np.int16)
                   - np.frombuffer(pa, np.uint8).astype(np.int16)).reshape(-1, 4)
        off = (d > pixel_threshold).any(axis=1)
        if off.any():
            out.append(Divergence(("pixels",), "pixels",
                                  f"{int(off.sum())} of {len(off)} pixels differ",
                                  f"max difference {int(d.max())}"))
    elif pe != pa:
        out.append(Divergence(("pixels",), "pixels", repr(pe)[:200], repr(pa)[:200]))
    return out


# -- documented deviations ------------------------------------------------------------
def _flat(program):
    return [c for g in program for c in g]


def _calls_between(calls, start, stop_name):
    out = []
    for name, args in calls[start + 1:]:
        if name == stop_name:
            break
        out.append((name, args))
    return out


def _pred_adjacency(program):
    return any(n in ("glBegin", "glDrawArrays", "glDrawElements") and a and a[0] in (10, 11, 12, 13)
               for n, a in _flat(program))


def _pred_color_material_back(program):
    if any(n == "glColorMaterial" and a[0] == "GL_BACK" for n, a in _flat(program)):
        return True
    # The same Mesa bug through glMaterial(GL_BACK, ...) between glBegin and
    # glEnd, with two-sided lighting (back faces only show its back colors).
    calls = _flat(program)
    two_side = any(n.startswith("glLightModel") and a[0] == "GL_LIGHT_MODEL_TWO_SIDE"
                   and np.any(np.asarray(a[1], dtype=float) != 0) for n, a in calls)
    return two_side and any(n.startswith("glMaterial") and a[0] == "GL_BACK"
                            for prim in _all_primitives(program) for n, a in prim)


def _attrib_blocks(program):
    """(mask, calls in between) for each glPushAttrib .. glPopAttrib pair."""
    calls = _flat(program)
    stack, out = [], []
    for i, (n, a) in enumerate(calls):
        if n == "glPushAttrib":
            stack.append((i, a[0]))
        elif n == "glPopAttrib" and stack:
            j, mask = stack.pop()
            out.append((mask if isinstance(mask, int) else 0, calls[j + 1:i]))
    return out


def _pred_pop_enable_lights(program):
    return any(mask & ENABLE_BIT and not mask & LIGHTING_BIT and any(
        (n in ("glEnable", "glDisable") and str(a[0]).startswith("GL_LIGHT") and a[0] != "GL_LIGHTING")
        or n in ("glCallList", "glCallLists") for n, a in inner)
        for mask, inner in _attrib_blocks(program))


_SMOOTH_CAPS = ("GL_POINT_SMOOTH", "GL_LINE_SMOOTH")
_OFFSET_CAPS = ("GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT")
_DRAWS = ("glBegin", "glRect", "glDrawArrays", "glDrawElements", "glDrawRangeElements",
          "glMultiDraw", "glCallList", "glEvalMesh", "glArrayElement", "gluSphere",
          "gluCylinder", "gluDisk", "gluPartialDisk", "gluEndSurface", "gluEndCurve",
          "gluTessEndPolygon", "gluEndPolygon")  # (what draws: gluPerspective does not)


def _pred_smooth_draw_offset(program):
    """A draw with a polygon offset on, the first after smooth points or
    lines were turned off following a draw with them: Mesa 22.3 loses the
    offset from there until a draw under another rasterization state
    (README).  The calls are followed in order, glPushAttrib/glPopAttrib's
    enables too."""
    on, stack = set(), []
    armed = pending = False  # (a draw under the smooth state; then turned off)
    smooth = set(_SMOOTH_CAPS)
    compiling = False  # (inside glNewList(..., GL_COMPILE): not executed)
    for n, a in _flat(program):
        if n == "glNewList":
            compiling = len(a) > 1 and a[1] == "GL_COMPILE"
        elif n == "glEndList":
            compiling = False
        if compiling:
            continue
        before = bool(on & smooth)
        if n in ("glEnable", "glDisable") and a:
            (on.add if n == "glEnable" else on.discard)(a[0])
        elif n == "glPushAttrib":
            stack.append(set(on))
        elif n == "glPopAttrib" and stack:
            on = stack.pop()
        elif n.startswith(_DRAWS):
            if pending and on & set(_OFFSET_CAPS):
                return True
            armed, pending = before, False
        if before and not on & smooth and armed:
            armed, pending = False, True
    return False


_MATERIAL_CHANGERS = ("glMaterial", "glCallList", "glDrawArrays", "glDrawElements",
                      "glArrayElement", "glColorMaterial", "glu")


def _pred_pop_lighting_materials(program):
    return any(mask & LIGHTING_BIT and any(n.startswith(_MATERIAL_CHANGERS) or _is_color(n)
                                           for n, _ in inner)
               for mask, inner in _attrib_blocks(program))


def _pred_negative_stride(program):
    return any(n.endswith("Pointer") and len(a) >= 3 and isinstance(a[-2], int) and a[-2] < 0
               for n, a in _flat(program))


def _list_blocks(program):
    """(glNewList call, calls compiled, index of glEndList) for each list
    that really opens (a valid glNewList outside glBegin/glEnd)."""
    calls = _flat(program)
    out, start, inside = [], None, False
    for i, (n, a) in enumerate(calls):
        if start is None and n == "glBegin" and a[0] in MODES:
            inside = True
        elif start is None and n == "glEnd":
            inside = False
        if n == "glNewList" and start is None and not inside and isinstance(a[0], int) and a[0] > 0 \
                and a[1] in ("GL_COMPILE", "GL_COMPILE_AND_EXECUTE"):
            start = i
        elif n == "glEndList" and start is not None:
            out.append((calls[start], calls[start + 1:i], i))
            start = None
    return out


_ATTR_KIND = {"glColor": "color", "glNormal": "normal", "glMaterial": "material",
              "glEdgeFlag": "edge", "glTexCoord": "texcoord"}


def _attr_kind(name):
    for prefix, kind in _ATTR_KIND.items():
        if name.startswith(prefix) and (prefix != "glColor" or _is_color(name)):
            return kind
    return None


def _attr_ids(name, args):
    """The attributes a call sets, as Mesa's vbo tells them apart (each
    material property of each face is one)."""
    kind = _attr_kind(name)
    if kind != "material":
        return {kind} if kind else set()
    faces = {"GL_FRONT": ("F",), "GL_BACK": ("B",)}.get(args[0], ("F", "B"))
    pnames = ("GL_AMBIENT", "GL_DIFFUSE") if args[1] == "GL_AMBIENT_AND_DIFFUSE" else (args[1],)
    return {("material", f, p) for f in faces for p in pnames}


def _vbo_sizes(name, args):
    """The vertex-format slots a call fills and their sizes, as Mesa's vbo
    module (vbo_exec in immediate mode, vbo_save in lists) sizes them.  Its
    attribute macros store glColor3f/glColor3fv as three components and every
    other glColor3 (the integer and the double forms) as four, with alpha 1:
    so glColor3ub after glColor3f grows the format, as a new attribute does."""
    if name.startswith("glVertex") and name[8:9] in ("2", "3", "4"):
        return {"position": int(name[8])}
    kind = _attr_kind(name)
    if kind == "color":
        return {"color": 3 if name in ("glColor3f", "glColor3fv") else 4}
    if kind == "normal":
        return {"normal": 3}
    if kind == "texcoord":
        return {"texcoord": int(name[10])} if name[10:11].isdigit() else {"texcoord": 4}
    if kind == "edge":
        return {"edge": 1}
    if kind == "material":
        size = 1 if args[1] == "GL_SHININESS" else (3 if args[1] == "GL_COLOR_INDEXES" else 4)
        return {i: size for i in _attr_ids(name, args)}
    return {}


def _format_grows(fmt, name, args):
    """Whether ``name(*args)`` grows the vbo vertex format ``fmt`` (updated)."""
    grows = False
    for slot, size in _vbo_sizes(name, args).items():
        if size > fmt.get(slot, 0):
            grows = True
            fmt[slot] = size
    return grows


def _unknown_format(name, args):
    """List commands whose vertex format the predicates do not model: array
    draws (vbo_save turns them into vertices of the arrays' formats), nested
    lists and quadrics."""
    return (_valid_draw(name, args) or name in ("glCallList", "glCallLists", "glArrayElement")
            or name.startswith("glu"))


def _save_upgrades(inner):
    """Walk a list's commands the way vbo_save builds its vertex store; yield
    (vertices of the open primitive, vertices in the store) at each point where
    the vertex format grows, and (None, None) where the format is unknown.
    The store, and with it the format, starts afresh at every command that is
    not glBegin, glEnd or one inside them: those flush it (SAVE_FLUSH_VERTICES),
    attributes set between primitives included (they compile to their own
    nodes)."""
    fmt, stored, inside, vertices = {}, 0, False, 0
    for n, a in inner:
        if inside and n == "glArrayElement":
            yield None, None  # (a vertex in the enabled arrays' format)
            vertices += 1
            stored += 1
        elif _unknown_format(n, a):
            yield None, None
            fmt, stored = {}, 0
        elif n == "glBegin":
            if not inside:  # (a nested glBegin is an error that changes nothing)
                inside, vertices = True, 0
        elif n == "glEnd":
            inside = False
        elif not inside and _vbo_sizes(n, a) and not n.endswith("Pointer"):
            # An attribute between primitives joins the format of the
            # primitives that follow (vbo_save keeps it in its template).
            if _format_grows(fmt, n, a):
                yield 0, stored
        elif not inside:
            fmt, stored = {}, 0
        else:
            if _format_grows(fmt, n, a):
                yield vertices, stored
            if n.startswith("glVertex"):
                vertices += 1
                stored += 1


def _pred_list_last_loop_upgrade(program):
    """In a list, a GL_LINE_LOOP that ends what Mesa's list compiler holds in
    one vertex store (the list's end, or a state command, follows) and grows
    the vertex format of the primitives before it there (a new attribute, a
    larger vertex size; an array draw's arrays): Mesa loses the loop's
    closing segment (fuzz seeds 110297, 111146)."""
    client = ("glVertexPointer", "glNormalPointer", "glColorPointer", "glTexCoordPointer",
              "glEdgeFlagPointer", "glInterleavedArrays", "glEnableClientState",
              "glDisableClientState", "glPushClientAttrib", "glPopClientAttrib")
    for _, inner, _ in _list_blocks([_expand_array_elements(_flat(program))]):
        node, inside, k = [], False, 0  # node: the draws (index) in the current store
        for k, (n, a) in enumerate(inner + [("glEndList", ())]):
            if n == "glBegin" and a[0] in MODES and not inside:
                inside = True
                node.append(k)
            elif n == "glEnd":
                inside = False
            elif inside or n in client:
                continue
            elif _valid_draw(n, a):
                node.append(k)
            else:  # a state command, or the list's end: the store is flushed
                if len(node) >= 2 and _loop_grows(inner, node):
                    return True
                node = []
    return False


def _loop_grows(inner, node):
    """Whether the last draw of ``node`` (indexes into ``inner``) is a
    GL_LINE_LOOP that grows the format of the draws before it."""
    n, a = inner[node[-1]]
    if a[0] != "GL_LINE_LOOP":
        return False
    if n != "glBegin":
        return True  # (an array draw: its arrays' format is not modelled)
    fmt = {}
    for m, b in inner[node[0]:node[-1]]:
        _format_grows(fmt, m, b)
    for m, b in inner[node[-1] + 1:]:
        if m == "glEnd":
            break
        if _format_grows(fmt, m, b):
            return True
    return False


def _pred_list_mid_strip(program):
    """In a list, the vertex format grows after a primitive's first vertex
    (a quadric's calls included: libGLU's flat normals come after a fan's
    first vertices; fuzz seed 140184)."""
    for _, inner, _ in _list_blocks([_expand_quadrics(_flat(program))]):
        for vertices, _stored in _save_upgrades(inner):
            if vertices:
                return True
    return False


def _pred_list_current_values(program):
    calls = _flat(program)
    risky = set()
    for (_, (name, mode)), inner, end in _list_blocks(program):
        if _sets_inside(inner, _sets_values):
            risky.add(name)
            if mode == "GL_COMPILE_AND_EXECUTE" and not _reset_follows(calls, end):
                return True
    if not risky:
        return False
    base = 0
    for i, (n, a) in enumerate(calls):
        if n == "glListBase":
            base = a[0] if isinstance(a[0], int) else 0
        elif n == "glCallLists" and a[0]:
            # the next list of the same call sees the lost values
            if any(base + m in risky for m in list(a[0])[:-1]):
                return True
        if ((n == "glCallList" and a[0] in risky) or (n == "glCallLists" and a[0])) \
                and not _reset_follows(calls, i):
            return True
    return False


def _reset_follows(calls, i):
    """Calls i+1.. set the color, the normal, the texture coordinates and the edge flag."""
    nxt = [n for n, _ in calls[i + 1:i + 5]]
    return (len(nxt) == 4 and _is_color(nxt[0]) and nxt[1].startswith("glNormal")
            and nxt[2].startswith("glTexCoord") and nxt[3].startswith("glEdgeFlag"))


def _array_alphas_max(arg, gltype, stride_elems=None):
    """Whether every alpha of a size-4 color array is its type's maximum."""
    try:
        if arg[0] == "np":
            rowlen = arg[2][1] if len(arg[2]) > 1 else 4
            alphas = arg[3][3::rowlen]
            hi = 1.0 if np.dtype(arg[1]).kind == "f" else np.iinfo(arg[1]).max
            return all(v == hi for v in alphas)
        if arg[0] == "packed":
            for i, (dt, cnt) in enumerate(arg[1]):
                if cnt == 4 and i < len(arg[1]) - 1 and not (dt == "f4" and i == 0 and len(arg[1]) > 2
                                                            and arg[1][1][1] == 4):
                    hi = 255 if dt == "u1" else 1.0
                    return all(row[i][3] == hi for row in arg[2])
    except (TypeError, IndexError, ValueError, KeyError):
        return False
    return True


def _pred_color3_after_color4(program):
    seen4 = False
    for n, a in _flat(program):
        if n == "glColorPointer" and a[0] == 4 and _array_alphas_max(a[3], a[1]):
            continue
        if n == "glInterleavedArrays" and "C4" in str(a[0]) and _array_alphas_max(a[2], None):
            continue
        if _is_color(n):
            if _color_arity(n) == 4 and _scalar_alpha(n, a) != 1.0:
                seen4 = True
            elif _color_arity(n) == 3 and seen4:
                return True
        elif n == "glColorPointer" or n == "glInterleavedArrays":
            if n == "glColorPointer" and a[0] == 3 and seen4:
                return True
            if n == "glColorPointer" and a[0] == 4:
                seen4 = True
            if n == "glInterleavedArrays" and ("C4" in str(a[0])):
                seen4 = True
            if n == "glInterleavedArrays" and ("C3F" in str(a[0])) and seen4:
                return True
    return False


def _pred_materialf_vector(program):
    return any(n in ("glMaterialf", "glMateriali") and a[1] != "GL_SHININESS"
               for n, a in _flat(program))


def _pred_glu_normals(program):
    style, normals, texture = {}, {}, {}
    for n, a in _flat(program):
        if n == "gluQuadricDrawStyle":
            style[a[0]] = a[1]
        elif n == "gluQuadricNormals":
            normals[a[0]] = a[1]
        elif n == "gluQuadricTexture":
            texture[a[0]] = a[1] not in (0, False, "GLU_FALSE")
        elif n.startswith("glu") and n in ("gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk"):
            s, nm = style.get(a[0], "GLU_FILL"), normals.get(a[0], "GLU_SMOOTH")
            if s == "GLU_POINT" and nm == "GLU_FLAT":
                return True
            if (n == "gluSphere" and s == "GLU_FILL" and nm == "GLU_SMOOTH"
                    and not texture.get(a[0]) and isinstance(a[2], int) and isinstance(a[3], int)
                    and a[3] > a[2]):
                return True  # the south apex's normal reads sinCache2a[stacks] (seed 170192)
            if s == "GLU_SILHOUETTE" and n in ("gluSphere", "gluCylinder") and nm != "GLU_NONE":
                return True
    return False


def _primitives(calls, mode=None):
    """The calls of each glBegin .. glEnd among ``calls`` (of ``mode`` only,
    when given)."""
    prim = None
    for n, a in calls:
        if n == "glBegin" and a[0] in MODES and prim is None:
            prim, this = [], a[0]  # (a nested glBegin is an error that changes nothing)
        elif n == "glBegin" and prim is not None:
            continue
        elif n == "glEnd" and prim is not None:
            if mode is None or this == mode:
                yield prim
            prim = None
        elif prim is not None:
            prim.append((n, a))


def _sets_inside(inner, test):
    """Whether a call between glBegin and glEnd among ``inner`` has a name
    ``test`` accepts."""
    return any(test(n) for prim in _primitives(inner) for n, _ in prim)


def _sets_values(name):
    """A call that sets current values (what Mesa loses after a list)."""
    return bool(_attr_kind(name)) or name == "glArrayElement"


def _list_primitives(program):
    """The calls of each glBegin .. glEnd compiled into a list."""
    for _, inner, _ in _list_blocks(program):
        yield from _primitives(inner)


def _vertex_size(name, args):
    if name == "glArrayElement":
        return None
    if name.startswith("glVertex") and name[8:9] in ("2", "3", "4"):
        return int(name[8])
    return None


def _pred_cae_format_upgrade(program):
    """A GL_COMPILE_AND_EXECUTE list whose vertex format grows while vbo_save's
    store holds vertices: of the open primitive, or of earlier primitives with
    no other command since (array draws, nested lists and quadrics count as
    unknown).  Mesa runs each finished store through its loopback at once and
    the primitive that was open at the growth loses its glBegin there."""
    for (_, args), inner, _ in _list_blocks(program):
        if args[1] != "GL_COMPILE_AND_EXECUTE":
            continue
        for _vertices, stored in _save_upgrades(inner):
            if stored is None or stored:
                return True
    return False


def _pred_list_vertex_size_upgrade(program):
    for prim in _list_primitives(program):
        sizes = [_vertex_size(n, a) for n, a in prim if _vertex_size(n, a)]
        if sizes and max(sizes) > sizes[0]:
            return True
    return False


def _all_primitives(program):
    """The calls of each glBegin .. glEnd, immediate or compiled."""
    return _primitives(_flat(program))


def _pred_pyopengl_compiled_begin(program):
    for _, inner, _ in _list_blocks(program):
        depth = 0
        for n, a in inner:
            if n == "glBegin":
                depth = 1
            elif n == "glEnd":
                depth = 0
        if depth:
            return True
    return False


class _QuadricRecorder:
    """What the quadric code calls, recorded as program calls (enums as
    names) instead of run."""

    def __init__(self):
        self.calls = []

    def __getattr__(self, name):
        if name.startswith("GL_"):
            return name
        if name.startswith("gl"):
            return lambda *args: self.calls.append((name, args))
        raise AttributeError(name)


@functools.lru_cache(maxsize=4096)
def _quadric_calls(name, args, state):
    """The GL calls of quadric draw ``name(quad, *args)`` for a quadric in
    ``state`` ((normals, texture, orientation, draw style) as enum names)."""
    from . import glu_quadrics as _quadrics
    quad = _quadrics.GLUquadric()
    normals, texture, orientation, style = state
    quad.normals, quad.texture = getattr(_quadrics, normals), texture
    quad.orientation, quad.draw_style = getattr(_quadrics, orientation), getattr(_quadrics, style)
    recorder, saved = _QuadricRecorder(), _quadrics.gl
    _quadrics.gl = recorder
    try:
        getattr(_quadrics, name)(quad, *args)
    except Exception:  # noqa: BLE001 - a bad argument: nothing drawn
        return ()
    finally:
        _quadrics.gl = saved
    return tuple(recorder.calls)


def _expand_quadrics(calls):
    """``calls`` with each quadric draw written out as the GL calls it makes
    (libGLU's, as fixedfunc's GLU emits them), for the predicates that
    follow Mesa's vertex format through them."""
    states, out = {}, []
    defaults = ("GLU_SMOOTH", False, "GLU_OUTSIDE", "GLU_FILL")
    setters = {"gluQuadricNormals": 0, "gluQuadricTexture": 1, "gluQuadricOrientation": 2,
               "gluQuadricDrawStyle": 3}
    for n, a in calls:
        if n in setters and a:
            st = list(states.get(a[0], defaults))
            value = a[1]
            if n == "gluQuadricTexture":
                value = bool(value) if isinstance(value, (bool, int)) else value == "GLU_TRUE"
            elif not isinstance(value, str):
                continue
            st[setters[n]] = value
            states[a[0]] = tuple(st)
        elif n in _QUADRIC_DRAWS and a:
            try:
                out.extend(_quadric_calls(n, tuple(a[1:]), states.get(a[0], defaults)))
            except (AttributeError, TypeError):
                out.append((n, a))
            continue
        out.append((n, a))
    return out


_ARRAY_ATTRIBUTES = (("GL_COLOR_ARRAY", ("glColor4f", (0.0, 0.0, 0.0, 0.0))),
                     ("GL_NORMAL_ARRAY", ("glNormal3f", (0.0, 0.0, 1.0))),
                     ("GL_TEXTURE_COORD_ARRAY", ("glTexCoord4f", (0.0, 0.0, 0.0, 1.0))),
                     ("GL_EDGE_FLAG_ARRAY", ("glEdgeFlag", (1,))))


def _expand_array_elements(calls):
    """``calls`` with each glArrayElement written out as what it issues: the
    attribute of each enabled array (placeholder values), then, with
    GL_VERTEX_ARRAY enabled, the vertex; without it, no vertex (GL 2.1
    section 2.8).  Client state is not compiled into lists, so a list sees
    the arrays as they are while it is compiled."""
    out, enabled, stack = [], set(), []
    for n, a in calls:
        if n in ("glEnableClientState", "glDisableClientState") and isinstance(a[0], str):
            (enabled.add if n == "glEnableClientState" else enabled.discard)(a[0])
        elif n == "glInterleavedArrays" and isinstance(a[0], str):
            fmt = a[0][3:]
            enabled = {"GL_VERTEX_ARRAY"} | {cap for cap, letter in (
                ("GL_COLOR_ARRAY", "C"), ("GL_NORMAL_ARRAY", "N"), ("GL_TEXTURE_COORD_ARRAY", "T"))
                if letter in fmt.split("_V")[0]}
        elif n == "glPushClientAttrib":
            stack.append(set(enabled))
        elif n == "glPopClientAttrib" and stack:
            enabled = stack.pop()
        elif n == "glArrayElement":
            out.extend(call for cap, call in _ARRAY_ATTRIBUTES if cap in enabled)
            if "GL_VERTEX_ARRAY" in enabled:
                out.append((n, a))
            continue
        out.append((n, a))
    return out


def _pred_dangling_attribute(program):
    for prim in _primitives(_expand_array_elements(_flat(program))):
        last_vertex = max([i for i, (n, _) in enumerate(prim)
                           if n.startswith("glVertex") or n == "glArrayElement"
                           or n in EVAL_CALLS], default=-1)  # (glEvalCoord/Point: vertices)
        if any(_attr_kind(n) for n, _ in prim[last_vertex + 1:]):
            return True
    return False


def _pred_color_material_mode_change(program):
    """glColorMaterial while color material is on, after a glColor with no
    vertex since."""
    on, colored, inside = False, False, False
    for n, a in _flat(program):
        if n in ("glBegin", "glEnd"):
            inside = n == "glBegin" and a[0] in MODES
        if inside and n == "glColorMaterial":
            continue  # refused there
        if n in ("glEnable", "glDisable") and a[0] == "GL_COLOR_MATERIAL":
            on = n == "glEnable"
        elif _is_color(n):
            colored = True
        elif n.startswith("glVertex") or n in ("glArrayElement", "glDrawArrays", "glDrawElements",
                                                "glCallList", "glCallLists") or n.startswith("glu"):
            colored = False
        elif (n == "glColorMaterial" and on and colored
              and a[0] in ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")
              and a[1] in MATERIAL_COLOR_PNAMES):
            return True
    return False


_QUADRIC_DRAWS = ("gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk")


def _pred_list_new_normal_via_glu(program):
    """The new-attribute-mid-strip bug reached through GLU: in a list, a
    quadric that sets normals after geometry that had none in the list."""
    normals = {}  # quadric -> gluQuadricNormals mode (GLU_SMOOTH by default)
    for n, a in _flat(program):
        if n == "gluQuadricNormals":
            normals[a[0]] = a[1]
    for _, inner, _ in _list_blocks([_expand_array_elements(_flat(program))]):
        modes, normal_set, geometry = {}, False, False
        for n, a in inner:
            if n == "gluQuadricNormals":
                modes[a[0]] = a[1]
            elif n.startswith("glNormal") and n != "glNormalPointer":
                normal_set = True
            elif n in _QUADRIC_DRAWS:
                with_normals = modes.get(a[0], normals.get(a[0], "GLU_SMOOTH")) != "GLU_NONE"
                if with_normals and geometry and not normal_set:
                    return True
                geometry = True
                normal_set = normal_set or with_normals
            elif n.startswith("glVertex") or n in ("glArrayElement", "glDrawArrays",
                                                    "glDrawElements"):
                geometry = True
    return False


def _pred_line_loop_material(program):
    """glMaterial between glBegin(GL_LINE_LOOP) and glEnd after three vertices."""
    mode, vertices = None, 0
    for n, a in _flat(program):
        if n == "glBegin":
            mode, vertices = a[0], 0
        elif n == "glEnd":
            mode = None
        elif mode == "GL_LINE_LOOP":
            if n.startswith("glVertex") or n == "glArrayElement":
                vertices += 1
            elif n.startswith("glMaterial") and vertices >= 3:
                return True
    return False


def _growths(prim):
    """Per vertex of a primitive's calls: how many times the vertex format
    grew since the vertex before (a new attribute or a larger size, the
    vertex's own size included), and whether any attribute was set since."""
    fmt, growths, pending, out = {}, 0, False, []
    for n, a in prim:
        if n.startswith("glVertex") or n == "glArrayElement":
            if _format_grows(fmt, n, a):
                growths += 1
            out.append((growths, pending))
            growths, pending = 0, False
        elif _attr_kind(n):
            pending = True
            if _format_grows(fmt, n, a):
                growths += 1
    return out


def _immediate_calls(program):
    """The calls run as they come: all but the bodies of GL_COMPILE lists."""
    out, compiling = [], False
    for n, a in _flat(program):
        if n == "glNewList":
            compiling = a[1] != "GL_COMPILE_AND_EXECUTE"
        elif n == "glEndList":
            compiling = False
        elif not compiling:
            out.append((n, a))
    return out


def _pred_line_loop_vertex_upgrade(program):
    """A GL_LINE_LOOP whose vertex format grows at its fourth vertex or later
    twice over (an attribute and the vertex size, or two new attributes):
    vbo_exec wraps the loop twice there and loses a segment."""
    for prim in _primitives(_flat(program), "GL_LINE_LOOP"):
        for k, (growths, pending) in enumerate(_growths(prim)):
            if k >= 3 and (growths >= 2 or (growths and pending and _size_grew(prim, k))):
                return True
    return False


def _size_grew(prim, k):
    sizes = [_vertex_size(n, a) or 0 for n, a in prim if n.startswith("glVertex")]
    return k < len(sizes) and sizes[k] > max(sizes[:k], default=0)


def _pred_unfilled_polygon_upgrade(program):
    """An immediate-mode GL_POLYGON whose vertex format grows after its second
    vertex, in a program that draws polygons unfilled: vbo_exec wraps it into
    two polygons, and the outline shows the edge between them."""
    if not any(n == "glPolygonMode" and a[1] in ("GL_LINE", "GL_POINT") for n, a in _flat(program)):
        return False
    for prim in _primitives(_immediate_calls(program), "GL_POLYGON"):
        for k, (growths, _pending) in enumerate(_growths(prim)):
            if k >= 2 and growths:
                return True
    return False


def _pred_quads_wrapped_twice(program):
    """An immediate-mode GL_QUADS or GL_QUAD_STRIP whose vertex format grows
    twice after its first vertex, or whose vertex size grows (fuzz seed
    30784): each growth makes vbo_exec draw what it holds, so Mesa's quads
    come in several draws, and whether a quad takes llvmpipe's clipping
    path (which splits it along the other diagonal) depends on which draw
    holds it.  fixedfunc models the draws a new attribute makes, not those
    of a size that grows (it does not record vertex sizes)."""
    for mode in ("GL_QUADS", "GL_QUAD_STRIP"):
        for prim in _primitives(_immediate_calls(program), mode):
            sizes = [int(n[8]) for n, _ in prim if n.startswith("glVertex") and n[8:9] in "234"
                     and n[8:9]]
            if any(b > a for a, b in zip(sizes, sizes[1:])):
                return True
            if sum(g for g, _ in _growths(prim)[1:]) >= 2:
                return True
    return False


def _pred_color_joins_mid_primitive(program):
    """An immediate-mode primitive whose first glColor comes after its first
    vertex, under a perspective projection (glFrustum, gluPerspective): when
    the color joins vbo_exec's vertex format there, Mesa draws what it holds
    so far with the current color as a constant and the rest with the color
    interpolated; fixedfunc interpolates the whole primitive, which can differ
    in the last bit under a perspective (fuzz seed 160671).  Not modelled yet."""
    calls = _flat(program)
    if not any(n in ("glFrustum", "gluPerspective") for n, _ in calls):
        return False
    for prim in _primitives(_expand_array_elements(_immediate_calls(program))):
        vertex = False
        for n, _a in prim:
            if n.startswith("glVertex") or n == "glArrayElement":
                vertex = True
            elif _is_color(n) or n == "glColor4f":
                if vertex:
                    return True
                break
    return False


def _nine_vertex_triangle_draws(program):
    """Vertex counts of the non-indexed GL_TRIANGLES draws Mesa makes: each
    glDrawArrays, and each run of glBegin(GL_TRIANGLES) pairs that its vbo
    merges into one draw (glEnd then glBegin, nothing between).
    Compiled lists draw indexed, so only GL_COMPILE_AND_EXECUTE bodies count."""
    run, mode, vertices = 0, None, 0
    compiling = False
    for n, a in _flat(program):
        if n == "glNewList":
            compiling = a[1] != "GL_COMPILE_AND_EXECUTE"
        elif n == "glEndList":
            compiling = False
        if compiling:
            continue
        if n == "glBegin":
            mode, vertices = a[0], 0
            if mode != "GL_TRIANGLES":
                run = 0
            continue
        if n == "glEnd":
            if mode == "GL_TRIANGLES":
                run += vertices
                yield run
            mode = None
            continue
        if mode is not None:
            if n.startswith("glVertex") or n == "glArrayElement":
                vertices += 1
        elif n == "glDrawArrays" and a[0] == "GL_TRIANGLES":
            run = 0
            yield a[2]
        elif n == "glMultiDrawArrays" and a[0] == "GL_TRIANGLES":
            run = 0
            yield from (c for c in (a[2] if isinstance(a[2], (list, tuple)) else ()))
        else:
            run = 0  # (even a glColor between two pairs keeps them apart)


def _pred_llvmpipe_nine_vertex_triangles(program):
    """A non-indexed draw of three triangles (nine vertices, or ten or eleven
    before trimming): llvmpipe's lp_setup_analyse_triangles takes such a draw
    for Aero's 'mixed up rectangle' when its last triangle is flat in window
    y, and then draws nothing."""
    return any(c in (9, 10, 11) for c in _nine_vertex_triangle_draws(program))


def _pred_draw_without_vertex_array(program):
    """glDrawArrays/glDrawElements with GL_VERTEX_ARRAY disabled.  By GL 2.1
    (section 2.8) they are ArrayElement loops, and ArrayElement without the
    vertex array specifies no vertex: nothing is drawn.  Mesa draws every
    element at the current position (GL 3's attribute 0 rule)."""
    enabled, stack = False, []
    for n, a in _flat(program):
        if n in ("glEnableClientState", "glDisableClientState") and a[0] == "GL_VERTEX_ARRAY":
            enabled = n == "glEnableClientState"
        elif n == "glInterleavedArrays" and a[0] in INTERLEAVED:
            enabled = True
        elif n == "glPushClientAttrib":
            stack.append(enabled)
        elif n == "glPopClientAttrib" and stack:
            enabled = stack.pop()
        elif _valid_draw(n, a) and not enabled:
            return True
    return False


# What a list compiles without recording it: client state (GL 2.1 section 5.4).
_NOT_COMPILED = frozenset((
    "glVertexPointer", "glColorPointer", "glNormalPointer", "glTexCoordPointer",
    "glEdgeFlagPointer", "glInterleavedArrays", "glEnableClientState", "glDisableClientState",
    "glPushClientAttrib", "glPopClientAttrib", "glPixelStorei", "glPixelStoref"))


def _pred_list_merges_incomplete(program):
    """In a GL_COMPILE list, a GL_LINES/GL_TRIANGLES/GL_QUADS primitive (or
    array draw) with an incomplete last line, triangle or quad, right before
    another of the same mode: vbo_save merges the two and draws the second's
    vertices in the wrong groups."""
    for (_, args), inner, _ in _list_blocks(program):
        if args[1] != "GL_COMPILE":
            continue
        prev, mode, vertices = None, None, 0
        for n, a in inner:
            if n == "glBegin":
                mode, vertices = a[0], 0
                if prev and prev[0] == mode and mode in _UNITS and prev[1] % _UNITS[mode]:
                    return True
            elif n == "glEnd":
                prev, mode = (mode, vertices), None
            elif mode is not None:
                if n.startswith("glVertex") or n == "glArrayElement":
                    vertices += 1
            elif _valid_draw(n, a):
                count = a[2] if n == "glDrawArrays" else a[1]
                if prev and prev[0] == a[0] and a[0] in _UNITS and prev[1] % _UNITS[a[0]]:
                    return True
                prev = (a[0], count)
            elif n not in _NOT_COMPILED:
                prev = None
    return False


def _pred_list_material_then_arrays(program):
    """A list whose primitive sets a material between glBegin and glEnd, and
    that then draws arrays: after the list Mesa's material is the one from
    before (vbo_save loses it)."""
    for _, inner, _ in _list_blocks(program):
        inside, material = False, False
        for n, a in inner:
            if n == "glBegin":
                inside = True
            elif n == "glEnd":
                inside = False
            elif inside and n.startswith("glMaterial"):
                material = True
            elif material and _valid_draw(n, a):
                return True
    return False


_POLYGON_MODES = ("GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS",
                  "GL_QUAD_STRIP", "GL_POLYGON")
_MIN_VERTICES = {"GL_POINTS": 1, "GL_LINES": 2, "GL_LINE_STRIP": 2, "GL_LINE_LOOP": 2,
                 "GL_TRIANGLES": 3, "GL_TRIANGLE_STRIP": 3, "GL_TRIANGLE_FAN": 3,
                 "GL_QUADS": 4, "GL_QUAD_STRIP": 4, "GL_POLYGON": 3}


def _format_grew(list_calls):
    """Whether the list compiled so far (``list_calls``, from its glNewList)
    may have grown its vertex format after a vertex, taking every
    glArrayElement for one with every array enabled (the generator's
    conservative test for KNOWN["list_format_upgrade_then_arrays"])."""
    enable = [("glEnableClientState", (cap,)) for cap in (
        "GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY", "GL_TEXTURE_COORD_ARRAY",
        "GL_EDGE_FLAG_ARRAY")]
    calls = [c for c in list_calls[1:] if c[0] != "glDisableClientState"]
    probe = enable + [("glNewList", (1, "GL_COMPILE"))] + calls + [
        ("glDrawArrays", ("GL_POINTS", 0, 1)), ("glEndList", ())]
    return _pred_list_format_upgrade_then_arrays([probe])


def _list_draws(program):
    """Per list block, its draws in order as (mode, vertex count, array draw):
    each glBegin/glEnd (a nested glBegin is an error that changes nothing;
    glArrayElement counts as a vertex only with GL_VERTEX_ARRAY on when the
    list is compiled) and each glDrawArrays/glDrawElements of a valid mode."""
    out = []
    for _, inner, _ in _list_blocks([_expand_array_elements(_flat(program))]):
        draws, mode, vertices = [], None, 0
        for n, a in inner:
            if n == "glBegin" and mode is None:
                mode, vertices = a[0], 0
            elif n == "glEnd" and mode is not None:
                draws.append((mode, vertices, False))
                mode = None
            elif mode is not None and (n.startswith("glVertex") or n == "glArrayElement"):
                vertices += 1
            elif mode is None and n in ("glDrawArrays", "glDrawElements") and a[0] in MODES:
                count = a[2] if n == "glDrawArrays" else a[1]
                if isinstance(count, int) and count >= 0 and (n != "glDrawElements"
                                                               or _valid_draw(n, a)):
                    draws.append((a[0], count, True))
        out.append(draws)
    return out


def _list_short_primitive_then_arrays(program):
    """A list primitive with too few vertices to draw anything, followed in the
    list by an array draw (fuzz seeds 50293, 191180)."""
    for draws in _list_draws(program):
        short = False
        for mode, count, arrays in draws:
            if arrays and short:
                return True
            short = short or (not arrays and count < _MIN_VERTICES.get(mode, 1))
    return False


def _pred_list_short_polygon_unfilled(program):
    """A list primitive of a polygon mode with too few vertices for one
    polygon (glBegin/glEnd or an array draw), with glPolygonMode(GL_POINT or
    GL_LINE) somewhere: Mesa's list draws its vertices as points, or its
    edges as lines (fuzz seed 70165); nothing is drawn (GL 2.1 section 2.6.1)."""
    if not any(n == "glPolygonMode" and len(a) > 1 and a[1] in ("GL_POINT", "GL_LINE")
               for n, a in _flat(program)):
        return False
    return any(mode in _POLYGON_MODES and 0 < count < _MIN_VERTICES[mode]
               for draws in _list_draws(program) for mode, count, _ in draws)


def _pred_three_vertex_quads_in_list(program):
    """A GL_QUADS or GL_QUAD_STRIP of exactly three vertices in a list."""
    return any(mode in ("GL_QUADS", "GL_QUAD_STRIP") and count == 3
               for draws in _list_draws(program) for mode, count, _ in draws)


def _pred_list_format_upgrade_then_arrays(program):
    """A list whose vertex format grows after it holds a vertex (a new
    attribute, a larger color, texture coordinate or vertex size), followed
    in the list by an array draw: after the list Mesa is left inside a
    glBegin/glEnd, so it refuses the next glBegin (fuzz seed 50054) and takes
    what follows for commands inside one (a glLight there changes the light;
    fuzz seed 50293).  glArrayElement counts with the arrays enabled when the
    list is compiled (client state is not compiled)."""
    calls = _flat(program)
    blocks = {end - len(inner): end for _, inner, end in _list_blocks(program)}
    client = {"GL_VERTEX_ARRAY": False, "GL_COLOR_ARRAY": False, "GL_NORMAL_ARRAY": False,
              "GL_TEXTURE_COORD_ARRAY": False, "GL_EDGE_FLAG_ARRAY": False}
    sizes = {"GL_VERTEX_ARRAY": 4, "GL_COLOR_ARRAY": 4, "GL_TEXTURE_COORD_ARRAY": 4}
    pointers = {"glVertexPointer": "GL_VERTEX_ARRAY", "glColorPointer": "GL_COLOR_ARRAY",
                "glTexCoordPointer": "GL_TEXTURE_COORD_ARRAY"}
    kinds = {"GL_VERTEX_ARRAY": "vertex", "GL_COLOR_ARRAY": "color", "GL_NORMAL_ARRAY": "normal",
             "GL_TEXTURE_COORD_ARRAY": "texcoord", "GL_EDGE_FLAG_ARRAY": "edge"}
    end, fmt, has_vertex, grown = None, {}, False, False

    def use(kind, size):
        nonlocal grown
        if has_vertex and size > fmt.get(kind, 0):
            grown = True
        fmt[kind] = max(size, fmt.get(kind, 0))

    for i, (n, a) in enumerate(calls):
        if i in blocks and end is None:
            end, fmt, has_vertex, grown = blocks[i], {}, False, False
        if n in ("glEnableClientState", "glDisableClientState") and a[0] in client:
            client[a[0]] = n == "glEnableClientState"
        elif n in pointers and isinstance(a[0], int) and 1 <= a[0] <= 4:
            sizes[pointers[n]] = a[0]
        if end is None:
            continue
        if i >= end:
            end = None
            continue
        vbo = _vbo_sizes(n, a) if not n.endswith("Pointer") else None
        if vbo:
            for kind, size in vbo.items():
                use("vertex" if kind == "position" else kind, size)
            has_vertex = has_vertex or "position" in vbo
        elif n == "glArrayElement":
            for cap, on in client.items():
                if on:
                    use(kinds[cap], sizes.get(cap, 1))
            has_vertex = has_vertex or client["GL_VERTEX_ARRAY"]
        elif _valid_draw(n, a):
            if grown:
                return True
            # The draw's own arrays may grow the format of what the list
            # holds (fuzz seed 191180: a color array after primitives with
            # normals only).
            for cap, on in client.items():
                if on:
                    use(kinds[cap], sizes.get(cap, 1))
            if grown:
                return True
            has_vertex = has_vertex or client["GL_VERTEX_ARRAY"]
    return False


def _pred_list_edge_flag_recalled(program):
    """A list that sets glEdgeFlag inside a compiled primitive, run more than
    once, in a program with glPolygonMode(GL_LINE or GL_POINT): from its
    second run on, Mesa outlines its polygons with every edge flag FALSE
    (fuzz seed 150643)."""
    calls = _flat(program)
    if not any(n == "glPolygonMode" and len(a) > 1 and a[1] in ("GL_LINE", "GL_POINT")
               for n, a in calls):
        return False
    flagged = {start[1][0]: start[1][1] for start, inner, _ in _list_blocks(program)
               if _sets_inside(inner, lambda n: n.startswith("glEdgeFlag") and "Pointer" not in n)}
    if not flagged:
        return False
    runs = {m: int(mode == "GL_COMPILE_AND_EXECUTE") for m, mode in flagged.items()}
    for n, a in calls:
        if n == "glCallList" and a[0] in runs:
            runs[a[0]] += 1
        elif n == "glCallLists" and a[0]:
            for m in runs:
                runs[m] += 1  # (any list of glCallLists may be it: list base)
    return any(count >= 2 for count in runs.values())


def _pred_cae_material_after_primitive(program):
    """In a GL_COMPILE_AND_EXECUTE list, a glMaterial or glShadeModel after a
    primitive of the list: the primitive is drawn with the state it had
    (commands run in order); Mesa's save_Materialfv and save_ShadeModel run
    the command before they flush the vertex store, so the primitive is drawn
    with the new material or shade model (fuzz seeds 120649, 150271)."""
    for (_, (_name, mode)), inner, _ in _list_blocks(program):
        if mode != "GL_COMPILE_AND_EXECUTE":
            continue
        drawn, inside = False, False
        for n, a in inner:
            if n == "glBegin":
                inside = True
            elif n == "glEnd":
                inside, drawn = False, True
            elif (n.startswith("glMaterial") or n == "glShadeModel") and not inside and drawn:
                return True
    return False


def _pred_material_reverted_by_flush(program):
    """glMaterial outside glBegin/glEnd, then GL_COLOR_MATERIAL tracking that
    property and a glColor, with no draw since the glMaterial: Mesa's vbo keeps the
    glMaterial value as a current attribute, and the next FLUSH_CURRENT (a
    query of GL_CURRENT_COLOR, as the final snapshot makes) copies it back
    over the property the color set (fuzz seed 110556)."""
    faces = {"GL_FRONT": (0,), "GL_BACK": (1,), "GL_FRONT_AND_BACK": (0, 1)}
    props = {"GL_AMBIENT": ("a",), "GL_DIFFUSE": ("d",), "GL_AMBIENT_AND_DIFFUSE": ("a", "d"),
             "GL_SPECULAR": ("s",), "GL_EMISSION": ("e",)}

    def expand(face, pname):
        return {(f, p) for f in faces.get(face, ()) for p in props.get(pname, ())}

    outside, tracked = set(), expand("GL_FRONT_AND_BACK", "GL_AMBIENT_AND_DIFFUSE")
    enabled, colored, inside = False, False, False
    for n, a in _immediate_calls(program):
        if n in ("glBegin", "glCallList", "glCallLists", "glArrayElement") or _valid_draw(n, a):
            outside = set()  # a draw takes the glMaterial values into the current state
        if n == "glBegin":
            inside = True
        elif n == "glEnd":
            inside = False
        elif n.startswith("glMaterial") and not inside and len(a) > 1:
            outside |= expand(a[0], a[1])
        elif n == "glColorMaterial" and len(a) > 1 and a[0] in faces and a[1] in props:
            tracked = expand(a[0], a[1])
        elif n == "glEnable" and a[0] == "GL_COLOR_MATERIAL":
            enabled = True
        elif n == "glDisable" and a[0] == "GL_COLOR_MATERIAL":
            enabled, colored = False, False
        elif _is_color(n) and enabled and outside & tracked:
            colored = True
        elif colored and (n.startswith("glGet") or n.startswith("glPushAttrib")):
            return True
        elif colored and (n in ("glBegin", "glCallList", "glCallLists", "glArrayElement")
                          or _valid_draw(n, a)):
            colored = False
    return colored  # (the final snapshot queries GL_CURRENT_COLOR)


def _pred_color_material_enable(program):
    """glEnable(GL_COLOR_MATERIAL) (or glColorMaterial while it is on) with no
    glColor after it before a draw or a material query: the spec tracks the
    current color at once, Mesa waits for the next glColor."""
    pending, enabled, inside = False, False, False
    for n, a in _flat(program):
        if n in ("glBegin", "glEnd"):
            inside = n == "glBegin" and a[0] in MODES
        if inside and n in ("glColorMaterial", "glEnable", "glDisable"):
            continue  # refused there
        if n == "glEnable" and a[0] == "GL_COLOR_MATERIAL":
            pending, enabled = True, True
        elif n == "glDisable" and a[0] == "GL_COLOR_MATERIAL":
            pending, enabled = False, False
        elif n == "glColorMaterial" and enabled and a[0] in ("GL_FRONT", "GL_BACK",
                                                             "GL_FRONT_AND_BACK"):
            pending = True
        elif _is_color(n) or n.startswith("glPopAttrib"):
            pending = False
        elif pending and (n in ("glBegin", "glCallList", "glCallLists", "glArrayElement")
                          or _valid_draw(n, a) or n.startswith("glu") or n.startswith("glGetMaterial")
                          or n.startswith("glMaterial") or n.startswith("glPushAttrib")):
            return True
    return pending  # (the final state is compared too)


def _pred_list_material_values(program):
    """A called (or compiled-and-executed) list whose primitive sets a
    material between glBegin and glEnd: after the list Mesa's material is the
    one set outside a primitive before (fuzz seed 80474)."""
    calls = _flat(program)
    names = set()
    for (_, (name, mode)), inner, _ in _list_blocks(program):
        if _sets_inside(inner, lambda n: n.startswith("glMaterial")):
            if mode == "GL_COMPILE_AND_EXECUTE":
                return True
            names.add(name)
    return bool(names) and any(n in ("glCallList", "glCallLists") for n, _ in calls)


def _pred_list_color_material(program):
    """A list that sets a color inside a compiled primitive, in a program that
    enables GL_COLOR_MATERIAL: the colors never reach the tracked material in
    Mesa (the current values set inside compiled primitives are lost, and the
    material tracks them lazily)."""
    calls = _flat(program)
    enabled = [i for i, (n, a) in enumerate(calls) if n == "glEnable" and a[0] == "GL_COLOR_MATERIAL"]
    if not enabled:
        return False
    # Only lists that run after color material was first enabled: called
    # then (directly or from a list called then), or compiled and executed then.
    blocks = _list_blocks(program)
    bodies = {start[1][0]: inner for start, inner, _ in blocks}
    called, todo = set(), []
    for n, a in calls[enabled[0]:]:
        if n == "glCallList" and isinstance(a[0], int):
            todo.append(a[0])
        elif n == "glCallLists" and a[0]:
            todo.extend(range(0, 1 << 16)) if not isinstance(a[0], (list, tuple)) else \
                todo.extend(m for m in a[0] if isinstance(m, int))
    while todo:
        m = todo.pop()
        if m in called or m not in bodies:
            continue
        called.add(m)
        todo.extend(b[0] for n, b in bodies[m] if n == "glCallList" and isinstance(b[0], int))
    return any(_sets_inside(inner, lambda n: _is_color(n) or n == "glArrayElement")
               and (start[1][0] in called or (start[1][1] == "GL_COMPILE_AND_EXECUTE"
                                              and end > enabled[0]))
               for start, inner, end in blocks)


def _reverted_attributes(inner, flush_after=False):
    """Attributes (color, normal, texcoord, edge) a list's calls set inside a
    primitive, with a command since that flushes Mesa's immediate-mode vertex
    state: Mesa's later primitives take the value its immediate-mode state
    held (set by a glColor/glNormal outside a primitive, in the list or
    before it), not the one from inside (fuzz seeds 40504, 50039)."""
    set_inside, reverted, inside = set(), set(), False
    for n, _a in inner:
        if n == "glBegin":
            inside = True
            continue
        if n == "glEnd":
            inside = False
            continue
        kind = _attr_kind(n)
        if inside:
            if kind not in (None, "material"):
                set_inside.add(kind)
        elif kind not in (None, "material"):
            set_inside.discard(kind)
            reverted.discard(kind)
        elif n not in _NOT_COMPILED:
            reverted |= set_inside
    return reverted | set_inside if flush_after else reverted


def _list_reverts(list_calls):
    """_reverted_attributes of a list compiled so far, its array elements and
    quadrics written out (for the generator)."""
    return _reverted_attributes(_expand_quadrics(_expand_array_elements(list_calls)), True)


def _pred_list_reverted_attribute(program):
    """In a list, an attribute set inside a primitive, a state command, then a
    primitive that does not set it: Mesa may draw that one with the value
    set outside any primitive before (see _reverted_attributes); a
    glArrayElement sets what its enabled arrays hold (fuzz seed 120954)."""
    blocks = _list_blocks([_expand_quadrics(_expand_array_elements(_flat(program)))])
    draws = {start[1][0] for start, body, _ in blocks
             if any(n == "glBegin" or n in _QUADRIC_DRAWS or _valid_draw(n, a) for n, a in body)}
    for _, inner, _ in blocks:
        for i, (n, _a) in enumerate(inner):
            if n == "glCallList" and _a[0] in draws and _reverted_attributes(inner[:i], True):
                return True  # (a nested list's primitives: fuzz seed 141216)
            if n != "glBegin":
                continue
            reverted = _reverted_attributes(inner[:i])
            if not reverted:
                continue
            before = set()
            for m, _b in inner[i + 1:]:
                if m.startswith("glVertex") or m == "glArrayElement" or m == "glEnd":
                    break
                before.add(_attr_kind(m))
            if reverted - before:
                return True
    return False


def _pred_current_after_array_draw(program):
    calls = _flat(program)
    return any(_valid_draw(n, a) and not _reset_follows(calls, i) for i, (n, a) in enumerate(calls))


def _valid_draw(n, a):
    if n == "glDrawArrays":
        return a[0] in MODES and isinstance(a[2], int) and a[2] >= 0 and a[1] >= 0
    if n == "glDrawElements":
        return a[0] in MODES and a[1] >= 0 and a[2] in ("GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT",
                                                         "GL_UNSIGNED_INT")
    return False


@dataclass
class Known:
    name: str
    reason: str
    predicate: object = field(repr=False)


# The deviations documented on purpose (README, "Where fixedfunc and Mesa 22.3
# differ") and the ones being added now.  The generator steers around each
# (see the comments naming them in _Gen); a divergent program that matches a
# predicate is reported as known, not as a bug.
_TEXTURE_MATRIX_OPS = ("glRotate", "glTranslate", "glScale", "glLoadMatrix", "glMultMatrix",
                       "glLoadTransposeMatrix", "glMultTransposeMatrix", "glFrustum", "glOrtho",
                       "glPopMatrix", "glLoadIdentity")


def _eval_dims(name):
    return 1 if name in ("glEvalMesh1", "glEvalPoint1") or name.startswith("glEvalCoord1") else 2


def _eval_attribute(name):
    """The current attribute a call sets: color, normal, texcoord, or None."""
    if _is_color(name):
        return "color"
    if name.startswith("glNormal3"):
        return "normal"
    if name.startswith("glTexCoord"):
        return "texcoord"
    return None


def _pred_eval_stale_current(program):
    """An evaluation of a color, normal or texture map (or GL_AUTO_NORMAL's
    normal) whose attribute is not in Mesa's vbo_exec vertex format then:
    glBegin (and glEvalMesh's own) flushes the attributes set outside it, so
    between glBegin and glEnd it must have been set after glBegin; after a
    glEvalMesh (or such a glEnd) the attribute must be set again before
    anything else, or its current value is Mesa's stale slot (README's
    evaluator deviation)."""
    enabled, auto = set(), False
    for group in program:
        inside, fresh, owed = False, set(), set()
        for name, args in group:
            attribute = _eval_attribute(name)
            if owed and attribute is None and not (name == "glEnd" and inside):
                return True  # (a stale current value outlived the evaluation)
            if attribute is not None:
                fresh.add(attribute)
                owed.discard(attribute)
            elif name in ("glEnable", "glDisable") and args and isinstance(args[0], str) and (
                    args[0].startswith("GL_MAP") or args[0] == "GL_AUTO_NORMAL"):
                on = name == "glEnable"
                if args[0] == "GL_AUTO_NORMAL":
                    auto = on
                elif on:
                    enabled.add(args[0])
                else:
                    enabled.discard(args[0])
            elif name == "glBegin":
                inside, fresh = True, set()
            elif name == "glEnd":
                inside = False
            elif name in EVAL_CALLS:
                pre = f"GL_MAP{_eval_dims(name)}_"
                need = {"color" if t.endswith("COLOR_4") else "normal" if t.endswith("NORMAL")
                        else "texcoord" for t in enabled
                        if t.startswith(pre) and "VERTEX" not in t and "INDEX" not in t}
                if auto and pre == "GL_MAP2_" and enabled & {"GL_MAP2_VERTEX_3",
                                                             "GL_MAP2_VERTEX_4"}:
                    need.add("normal")
                if inside and need - fresh:
                    return True
                if not inside:
                    owed |= need
            elif inside and name.startswith("glVertex"):
                pass
        if owed:
            return True
    return False


def _pred_eval_auto_normal_order_one(program):
    """A 2D evaluation under GL_AUTO_NORMAL with an enabled 2D vertex map of
    order 1 in u or v (see the Known entry)."""
    auto, enabled, flat = False, set(), set()
    for n, a in _flat(program):
        if n in ("glEnable", "glDisable") and a and isinstance(a[0], str):
            on = n == "glEnable"
            if a[0] == "GL_AUTO_NORMAL":
                auto = on
            elif on:
                enabled.add(a[0])
            else:
                enabled.discard(a[0])
        elif n in ("glMap2f", "glMap2d") and len(a) == 6 and isinstance(a[5], tuple) \
                and a[5][:1] == ("np",):
            (flat.add if 1 in list(a[5][2])[:2] else flat.discard)(a[0])
        elif n in EVAL_CALLS and _eval_dims(n) == 2 and auto and enabled & flat & {
                "GL_MAP2_VERTEX_3", "GL_MAP2_VERTEX_4"}:
            return True
    return False


def _pred_texture_matrix_other_unit(program):
    """A texture matrix changed on a unit other than unit 0, and then a
    texture matrix of another unit (see the Known entry)."""
    unit, mode, touched = "GL_TEXTURE0", "GL_MODELVIEW", []
    for name, args in _flat(program):
        if name == "glActiveTexture" and args:
            unit = args[0]
        elif name == "glMatrixMode" and args:
            mode = args[0]
        elif mode == "GL_TEXTURE" and name.startswith(_TEXTURE_MATRIX_OPS):
            if any(u != unit and u != "GL_TEXTURE0" for u in touched):
                return True
            if unit not in touched:
                touched.append(unit)
            if unit != "GL_TEXTURE0" and len(touched) > 1:
                return True
    return False


# What draws Mesa's bitmap cache (st_flush_bitmap_cache: glFlush, glFinish,
# reads, clears, pixel rectangles and draws), and what a cached bitmap does
# not care about.
_BITMAP_FLUSHES = ("glFlush", "glFinish", "glReadPixels", "glClear", "glDrawPixels",
                   "glCopyPixels", "glAccum", "glDrawArrays", "glDrawElements", "gluSphere",
                   "gluCylinder", "gluDisk", "gluPartialDisk")
_BITMAP_HARMLESS = ("glBitmap", "glRasterPos", "glWindowPos", "glNormal", "glFogCoord",
                    "glEdgeFlag", "glGet", "glIsEnabled", "glIsList", "glPixelStore",
                    "glMatrixMode", "glLoadIdentity", "glPushMatrix", "glPopMatrix", "glTranslate",
                    "glRotate", "glScale", "glMultMatrix", "glLoadMatrix", "glOrtho", "glFrustum",
                    "gluPerspective", "gluLookAt", "gluOrtho2D", "glGenLists", "glBegin", "glEnd")


def _pred_bitmap_cache(program):
    """A glBitmap whose fragments wait in Mesa's bitmap cache while a state
    command runs (Mesa draws them with the state of the cache's flush), or a
    second glBitmap joining the cache in a program with stencil, blending or
    a logic op (Mesa draws the cache once: overlapping bits reach the stencil
    and the blend once, not once a bitmap; fuzz seed 19)."""
    calls = _flat(program)
    twice = any(n == "glEnable" and a[0] in ("GL_STENCIL_TEST", "GL_BLEND", "GL_COLOR_LOGIC_OP")
                for n, a in calls)
    cached = False
    for n, a in calls:
        if n == "glBitmap":
            if cached and twice:
                return True
            cached = True
        elif n in _BITMAP_FLUSHES or n.startswith("glVertex"):
            cached = False
        elif cached and not (_is_color(n) or n.startswith(_BITMAP_HARMLESS) and "Pointer" not in n):
            return True
    return False


def _pred_bitmap_secondary_color(program):
    """A glBitmap with the color sum on (GL_COLOR_SUM, or lit with
    GL_SEPARATE_SPECULAR_COLOR) while the raster or the current secondary
    color may not be black (see the Known entry; conservative: a
    glPopAttrib or a list that sets a secondary color counts as setting
    one, an array of them too)."""
    sum_on = lit = separate = sec = raster = False
    lists_with_sec = set()
    listing = None
    for n, a in _flat(program):
        if n == "glNewList" and a:
            listing = a[0]
        elif n == "glEndList":
            listing = None
        if n.startswith("glSecondaryColor3") or n.startswith("glSecondaryColorPointer"):
            values = a[0] if n.endswith("v") and a else a
            nonzero = not (isinstance(values, (list, tuple)) and values
                           and all(isinstance(v, (int, float)) and v == 0 for v in values[:3]))
            if listing is not None:
                lists_with_sec.add(listing)
                sec = sec or nonzero
            else:
                sec = nonzero
        elif n in ("glCallList", "glCallLists") and (lists_with_sec or listing is not None):
            sec = sec or bool(lists_with_sec)
        elif n in ("glEnable", "glDisable") and a and a[0] in ("GL_COLOR_SUM", "GL_LIGHTING"):
            on = n == "glEnable"
            if a[0] == "GL_COLOR_SUM":
                sum_on = on
            else:
                lit = on
        elif n == "glPopAttrib":
            sum_on, lit, sec = True, True, True  # (what it restores: conservative)
        elif n.startswith("glLightModel") and a and a[0] == "GL_LIGHT_MODEL_COLOR_CONTROL":
            separate = a[1] != "GL_SINGLE_COLOR" if len(a) > 1 else True
        elif n.startswith("glRasterPos"):
            raster = (lit and separate) or (not lit and sec)
        elif n.startswith("glWindowPos"):
            raster = sec
        elif n == "glBitmap" and (sum_on or (lit and separate)) and (raster or sec):
            return True
    return False


_MODELVIEW_OPS = ("glTranslate", "glRotate", "glScale", "glMultMatrix", "glLoadMatrix",
                  "glMultTransposeMatrix", "glLoadTransposeMatrix", "glFrustum", "glOrtho",
                  "glPopMatrix", "gluLookAt", "gluPerspective", "gluOrtho2D", "gluPickMatrix",
                  "glCallList")


def _pred_rastpos_object_space(program):
    """glRasterPos lit with an enabled positional light (or a local viewer)
    under a modelview that may move it (see the Known entry; conservative
    across glPopAttrib and lists)."""
    lit, local, moved = False, False, False
    positional, enabled = set(), set()
    mode = "GL_MODELVIEW"
    calls = _flat(program)
    for n, a in calls:
        if n in ("glEnable", "glDisable") and a and isinstance(a[0], str):
            on = n == "glEnable"
            if a[0] == "GL_LIGHTING":
                lit = on
            elif a[0].startswith("GL_LIGHT") and a[0][8:].isdigit():
                (enabled.add if on else enabled.discard)(a[0])
        elif n in ("glPopAttrib", "glCallList", "glCallLists"):
            lit = lit or ("glEnable", ("GL_LIGHTING",)) in calls
            enabled |= {c[1][0] for c in calls if c[0] == "glEnable" and c[1]
                        and str(c[1][0]).startswith("GL_LIGHT") and str(c[1][0])[8:].isdigit()}
            moved = True
        elif n.startswith("glLight") and not n.startswith("glLightModel") and len(a) == 3 \
                and a[1] == "GL_POSITION":
            v = a[2]
            if isinstance(v, (list, tuple)) and len(v) == 4 and v[3] == 0:
                positional.discard(a[0])
            else:
                positional.add(a[0])
        elif n.startswith("glLightModel") and a and a[0] == "GL_LIGHT_MODEL_LOCAL_VIEWER":
            local = local or not (len(a) > 1 and a[1] in (0, 0.0, [0], [0.0], False))
        elif n == "glMatrixMode" and a:
            mode = a[0]
        elif n == "glLoadIdentity" and mode == "GL_MODELVIEW":
            moved = False
        elif n.startswith(_MODELVIEW_OPS) and mode == "GL_MODELVIEW":
            moved = True
        elif n.startswith("glRasterPos") and lit and moved and (local or positional & enabled):
            return True
    return False


def _pred_copy_depth_color(program):
    """glCopyPixels(GL_DEPTH) with color writes on (the color mask as last
    set; a glPopAttrib may turn them back on) or the alpha test enabled
    (conservative across glPopAttrib and lists: on there once ever enabled)."""
    on, tested, ever = True, False, False
    for n, a in _flat(program):
        if n == "glColorMask" and len(a) == 4:
            on = any(bool(v) for v in a)
        elif n in ("glEnable", "glDisable") and a and a[0] == "GL_ALPHA_TEST":
            tested = n == "glEnable"
            ever = ever or tested
        elif n in ("glPopAttrib", "glEndList", "glCallList", "glCallLists"):
            on = on or n == "glPopAttrib"
            tested = tested or ever
        elif n == "glCopyPixels" and len(a) == 5 and a[4] == "GL_DEPTH" and (on or tested):
            return True
    return False


KNOWN = {k.name: k for k in [
    Known("adjacency_modes", "glBegin rejects GL 3.2's adjacency modes (fixedfunc is GL 2.1); "
          "Mesa's compatibility profile accepts them", _pred_adjacency),
    Known("color_material_back", "glColorMaterial(GL_BACK, ...), or glMaterial(GL_BACK, ...) "
          "between glBegin and glEnd, with a light on: Mesa's back faces come out with "
          "saturated green and blue", _pred_color_material_back),
    Known("pop_enable_lights", "glPopAttrib of GL_ENABLE_BIT restores the GL_LIGHTi enables "
          "(the spec); Mesa leaves them", _pred_pop_enable_lights),
    Known("smooth_draw_loses_offset", "smooth points or lines turned off right after a "
          "draw with them: Mesa 22.3 (llvmpipe) applies no polygon offset to the next filled "
          "draws, until another rasterization state changes; fixedfunc does",
          _pred_smooth_draw_offset),
    Known("negative_stride", "a negative stride is GL_INVALID_VALUE in both, but Mesa still "
          "stores the size and type", _pred_negative_stride),
    Known("list_new_attribute_mid_strip", "a list that sets a new attribute in the middle of a "
          "strip: Mesa drops a triangle there", _pred_list_mid_strip),
    Known("glu_uninitialized_normals", "libGLU reads normals it never computed (flat normals "
          "with the point style; silhouettes of spheres and cylinders; a smooth sphere's south "
          "apex with more stacks than slices)", _pred_glu_normals),
    Known("pop_lighting_materials", "glPopAttrib(GL_LIGHTING_BIT) restores the materials; "
          "Mesa 22.3 does not", _pred_pop_lighting_materials),
    Known("color3_after_color4", "glColor3 after glColor4 keeps the earlier alpha in some "
          "sequences in Mesa", _pred_color3_after_color4),
    Known("list_current_values", "current values set inside a compiled primitive are lost "
          "after the list in Mesa", _pred_list_current_values),
    Known("materialf_vector_pname", "Mesa's glMaterialf with a vector pname reads "
          "uninitialized memory", _pred_materialf_vector),
    # Found by this fuzzer; Mesa 22.3 bugs in its display-list compiler
    # (vbo_save), where fixedfunc does what the spec says:
    Known("cae_format_upgrade", "in a GL_COMPILE_AND_EXECUTE list, an attribute set after a "
          "primitive's first vertex, or one (or a vertex size) the list's earlier primitives did "
          "not use: Mesa then takes the next command for one inside glBegin/glEnd and rejects it "
          "(GL_INVALID_OPERATION)", _pred_cae_format_upgrade),
    Known("list_vertex_size_upgrade", "a list primitive whose vertex size grows (glVertex3f "
          "then glVertex4f), the same as a new attribute in the middle of a strip",
          _pred_list_vertex_size_upgrade),
    Known("dangling_attribute", "an attribute set after a primitive's last vertex (or in one "
          "with no vertex): in a list, Mesa drops the list's next primitive after a matrix "
          "change; in immediate mode, glMaterial(GL_FRONT_AND_BACK) there drops a "
          "GL_LINE_LOOP's closing segment", _pred_dangling_attribute),
    Known("color_material_mode_change", "glColorMaterial while color material is on, after a "
          "glColor with no vertex since: the property that stops tracking keeps the last "
          "color (GL 2.1 section 2.14.3); Mesa's reverts to the one before that glColor",
          _pred_color_material_mode_change),
    Known("list_new_normal_via_glu", "a list whose quadric sets normals after geometry that "
          "had none in the list: the new-attribute-mid-strip bug, through GLU",
          _pred_list_new_normal_via_glu),
    Known("line_loop_material", "glMaterial inside a GL_LINE_LOOP after its third vertex: "
          "Mesa loses or changes segments of the loop", _pred_line_loop_material),
    Known("line_loop_vertex_upgrade", "a GL_LINE_LOOP whose vertex format grows twice at its "
          "fourth vertex or later (a vertex size growing with a color or normal set just before, "
          "or two new attributes): Mesa loses a segment of the loop",
          _pred_line_loop_vertex_upgrade),
    Known("draw_without_vertex_array", "glDrawArrays or glDrawElements with GL_VERTEX_ARRAY "
          "disabled: nothing is drawn (GL 2.1 section 2.8: no ArrayElement specifies a vertex); "
          "Mesa draws every element at the current position", _pred_draw_without_vertex_array),
    Known("list_merges_incomplete", "a GL_COMPILE list with a GL_LINES, GL_TRIANGLES or "
          "GL_QUADS primitive whose last line, triangle or quad is incomplete, right before "
          "another of the same mode (or an array draw): Mesa merges them and draws the second's "
          "vertices in the wrong groups (each glBegin/glEnd is its own primitive, and an "
          "incomplete one is dropped: GL 2.1 section 2.6.1)", _pred_list_merges_incomplete),
    Known("list_material_then_arrays", "a list primitive that sets a material between glBegin "
          "and glEnd, followed in the list by an array draw: after the list Mesa's material is "
          "the one from before", _pred_list_material_then_arrays),
    Known("color_material_enable", "glEnable(GL_COLOR_MATERIAL) with no glColor after it: "
          "the tracked properties take the current color at once (GL 2.1 section 2.14.3); Mesa "
          "keeps the old material until the next glColor", _pred_color_material_enable),
    Known("list_last_loop_upgrade", "a list whose last primitive is a GL_LINE_LOOP that "
          "grows the vertex format of the list's earlier primitives (a new attribute, a larger "
          "vertex size, an array draw's arrays): Mesa loses the loop's closing segment",
          _pred_list_last_loop_upgrade),
    Known("list_edge_flag_recalled", "a list that sets glEdgeFlag inside a compiled "
          "primitive, run more than once, drawn in GL_LINE or GL_POINT polygon mode: from its "
          "second run on, Mesa takes every edge flag for FALSE", _pred_list_edge_flag_recalled),
    Known("cae_material_after_primitive", "in a GL_COMPILE_AND_EXECUTE list, glMaterial or "
          "glShadeModel after a primitive: Mesa draws the primitive with the new material or "
          "shade model",
          _pred_cae_material_after_primitive),
    Known("material_reverted_by_flush", "glMaterial outside glBegin/glEnd, then "
          "GL_COLOR_MATERIAL and a glColor: a later query of the current color makes Mesa put "
          "the glMaterial value back over the tracked property", _pred_material_reverted_by_flush),
    Known("list_material_values", "a list primitive that sets a material between glBegin and "
          "glEnd: after the list Mesa's material is the one set before, outside a primitive "
          "(the spec: the last glMaterial)", _pred_list_material_values),
    Known("list_color_material", "colors set inside a compiled primitive with "
          "GL_COLOR_MATERIAL on: Mesa's tracked material never takes them (the spec: each "
          "glColor updates it)", _pred_list_color_material),
    Known("list_reverted_attribute", "in a list, a color or normal set inside a primitive, "
          "then a state command, then a primitive that does not set it: Mesa draws that one "
          "with the value last set outside a primitive (in the list or before it)",
          _pred_list_reverted_attribute),
    Known("list_short_polygon_unfilled", "a list primitive of a polygon mode with too few "
          "vertices for a polygon, drawn with glPolygonMode(GL_POINT) or (GL_LINE): Mesa draws "
          "its vertices as points or its edges as lines; nothing is drawn (GL 2.1 section 2.6.1)",
          _pred_list_short_polygon_unfilled),
    Known("list_format_upgrade_then_arrays", "a list whose vertex format grows once it holds a "
          "vertex (a new attribute, a larger color or vertex size), or with a primitive too "
          "short to draw anything, then an array draw in the same list: after the list Mesa "
          "may be left inside a glBegin/glEnd (it refuses the next glBegin, commands up to the "
          "next glEnd are not refused, and queries there answer nothing)",
          lambda program: (_pred_list_format_upgrade_then_arrays(program)
                           or _list_short_primitive_then_arrays(program))),
    # llvmpipe's, not GL's: fixedfunc draws what the spec says.
    Known("llvmpipe_nine_vertex_triangles", "a non-indexed GL_TRIANGLES draw of exactly three "
          "triangles (glDrawArrays, or glBegin/glEnd pairs Mesa merges) whose last triangle has "
          "all three vertices on one window row: llvmpipe takes it for a rectangle pattern of "
          "Windows' Aero (lp_setup_analyse_triangles) and draws nothing",
          _pred_llvmpipe_nine_vertex_triangles),
    # Not modelled yet (fixedfunc's own gap, not a Mesa bug):
    Known("color_joins_mid_primitive", "an immediate-mode primitive whose first glColor comes "
          "after its first vertex, under a perspective: Mesa draws the part before with the "
          "current color as a constant, fixedfunc interpolates it (the last bit can differ)",
          _pred_color_joins_mid_primitive),
    Known("quads_wrapped_twice", "an immediate-mode GL_QUADS or GL_QUAD_STRIP whose vertex "
          "format grows twice after its first vertex, or whose vertex size grows, crossing the "
          "clip volume: Mesa draws its quads in several draws, and a smooth-shaded quad's "
          "diagonal depends on which draw holds it; fixedfunc models one draw per growth of a "
          "new attribute only", _pred_quads_wrapped_twice),
    Known("unfilled_polygon_upgrade", "an immediate-mode GL_POLYGON drawn unfilled whose vertex "
          "format grows after its second vertex (a new attribute, a larger color or vertex "
          "size): Mesa splits it in two and outlines the edge between the parts",
          _pred_unfilled_polygon_upgrade),
    Known("three_vertex_quads_in_list", "a GL_QUADS or GL_QUAD_STRIP of exactly three "
          "vertices in a display list: Mesa draws a list whose only primitive it is as a "
          "triangle (an incomplete quad is dropped, GL 2.1 section 2.6.1)",
          _pred_three_vertex_quads_in_list),
    # PyOpenGL's bookkeeping, not GL's:
    Known("pyopengl_compiled_begin", "a list that compiles a glBegin without its glEnd: PyOpenGL "
          "suspends its error checks at any glBegin, compiled or not, until the next glEnd, so "
          "Mesa's errors surface there (or never)", _pred_pyopengl_compiled_begin),
    Known("texture_matrix_other_unit", "a texture matrix change on one unit after a draw "
          "with another unit's non-identity texture matrix: Mesa 22.3's "
          "_mesa_update_texture_matrices recomputes _TexMatEnabled only for the units whose "
          "matrix is dirty, so the other unit's matrix stops applying until its texture state "
          "changes; fixedfunc applies every unit's matrix (GL 2.1 section 2.11.2)",
          _pred_texture_matrix_other_unit),
    Known("eval_stale_current", "an evaluation that brings an attribute into Mesa's vbo_exec "
          "vertex format (a color, normal or texture map, or GL_AUTO_NORMAL) with that attribute "
          "not set since the last flush leaves its current value at whatever the new slot held "
          "(vbo_exec_wrap_upgrade_vertex); fixedfunc keeps the current values (GL 2.1 "
          "section 5.1)", _pred_eval_stale_current),
    Known("eval_auto_normal_order_one", "GL_AUTO_NORMAL with a 2D vertex map of order 1 in u "
          "or v: Mesa's _math_de_casteljau_surf reads a second row of control points that is "
          "not there (the next row, then its scratch buffer); fixedfunc evaluates the surface "
          "as constant in that direction (GL 2.1 section 5.1)", _pred_eval_auto_normal_order_one),
    Known("bitmap_cache", "a glBitmap that waits in Mesa's bitmap cache while state changes, "
          "or two that overlap there under stencil, blending or a logic op: Mesa draws the "
          "cache with the state of its flush, once (each glBitmap's fragments are its own, "
          "GL 2.1 section 3.7)", _pred_bitmap_cache),
    Known("bitmap_secondary_color", "glBitmap's fragments under the color sum: GL 2.1 sums them "
          "with the raster secondary color (sections 2.13, 3.7, 3.10; glWindowPos takes the "
          "current one, lit or not); Mesa's bitmap quad adds the current secondary color at "
          "its flush where its fragment program reads it as a constant, else nothing (a "
          "varying its pass-through vertex shader does not write: a secondary color set per "
          "vertex in the last draw, or lighting on; fuzz seeds 192, 7000, 8002, 8032)",
          _pred_bitmap_secondary_color),
    Known("rastpos_object_space", "glRasterPos lit with a positional light or a local viewer "
          "under a modelview that moves the point: the spec lights it at its eye coordinates "
          "(section 2.13), Mesa's shade_rastpos at its object coordinates (README; fuzz "
          "seed 282)", _pred_rastpos_object_space),
    Known("copy_depth_color", "glCopyPixels(GL_DEPTH): its fragments take the current raster "
          "color (GL 2.1 section 4.3.3, as glDrawPixels(GL_DEPTH_COMPONENT)'s); Mesa colors "
          "them with the current color (fuzz seed 1001), and alpha tests that color's alpha, "
          "so the depth it writes differs too, color writes off or not", _pred_copy_depth_color),
    # Undefined by the spec, so not compared:
    Known("current_after_array_draw", "the current values of enabled arrays are indeterminate "
          "after glDrawArrays/glDrawElements (GL 2.1 section 2.8); Mesa leaves the last "
          "element's, fixedfunc the previous ones", _pred_current_after_array_draw),
]}


def known_deviations(program):
    """Names of the KNOWN deviations ``program`` may hit."""
    return [k.name for k in KNOWN.values() if k.predicate(program)]


# -- well-formedness (what the shrinker may produce) -------------------------------------
def _array_count(arg, size, gltype, stride):
    if not (isinstance(arg, tuple) and arg and arg[0] == "np"):
        return None
    itemsize = np.dtype(arg[1]).itemsize
    nbytes = len(arg[3]) * itemsize
    elem = size * np.dtype(GL_TYPES.get(gltype, "f4")).itemsize
    step = stride or elem
    return 0 if nbytes < elem else (nbytes - elem) // step + 1


def _interleaved_counts(fmt, stride, arg):
    spec = INTERLEAVED.get(fmt)
    if spec is None or not (isinstance(arg, tuple) and arg[0] == "packed"):
        return None
    natural = sum(np.dtype(dt).itemsize * c for dt, c in spec)
    nbytes = len(packed_bytes(arg[1], arg[2]))
    step = stride or natural
    n = 0 if nbytes < natural else (nbytes - natural) // step + 1
    names = ["GL_VERTEX_ARRAY"]
    if "N3F" in fmt:
        names.append("GL_NORMAL_ARRAY")
    if "C3F" in fmt or "C4" in fmt:
        names.append("GL_COLOR_ARRAY")
    if fmt.startswith("GL_T"):
        names.append("GL_TEXTURE_COORD_ARRAY")
    return {c: (n if c in names else None) for c in CLIENT_CAPS}, names


def problems(program):
    """What makes a program unfit to compare (a set of strings): an open
    glBegin or list at a group's end, a query between glBegin and glEnd,
    an array read out of bounds or from an enabled array with no pointer."""
    out = set()
    counts = {c: None for c in CLIENT_CAPS}
    enabled = {c: False for c in CLIENT_CAPS}
    client_stack = []
    for gi, group in enumerate(program):
        begin = listing = list_begin = False
        list_vertices = 0
        for name, args in group:
            inside = list_begin if listing else begin
            if name == "glNewList":
                if not begin and not listing and args[1] in ("GL_COMPILE", "GL_COMPILE_AND_EXECUTE") \
                        and isinstance(args[0], int) and args[0] > 0:
                    listing = True
            elif name == "glEndList":
                if listing and list_begin:
                    out.add("open glBegin at glEndList")
                listing = False if not begin else listing
            elif name == "glBegin":
                if args[0] not in MODES:
                    pass  # an error: nothing begins
                elif listing:
                    list_begin, list_vertices = True, 0
                elif not begin:
                    begin = True
            elif name == "glEnd":
                if listing:
                    if list_begin and not list_vertices:
                        # Mesa drops the next primitive after a state change
                        # that follows an empty one in a list: a different bug
                        # the shrinker must not wander into.
                        out.add("empty primitive in a list")
                    list_begin = False
                else:
                    begin = False
            elif listing and list_begin and (name.startswith("glVertex") or name == "glArrayElement"):
                list_vertices += 1
            elif name in QUERIES and inside:
                out.add("query inside glBegin")
            try:
                _check_arrays(name, args, counts, enabled, client_stack, out)
            except (TypeError, IndexError, KeyError, ValueError):
                out.add("arrays")
        if begin:
            out.add("open glBegin at group end")
        if listing:
            out.add("open list at group end")
    if any(n in ("glPixelStorei", "glPixelStoref") and a[0] in _UNSAFE_PACK and a[1]
           and not (isinstance(a[1], (int, float)) and a[1] < 0) for n, a in _flat(program)):
        out.add("pack store PyOpenGL's glReadPixels does not reset")
    if _short_images(program):
        out.add("an image shorter than the unpack store reads")
    if _stipple_past_array(program):
        out.add("glGetPolygonStipple under GL_PACK_ALIGNMENT 8")
    if _list_work(program) > 20000:
        out.add("display lists calling each other too often")
    return out


# PyOpenGL's glReadPixels sizes its array for a tight pack store but sets only
# the alignment, SWAP_BYTES and LSB_FIRST before it reads: with any of these
# set, Mesa writes past the array (and the worker dies of a corrupted heap).
_UNSAFE_PACK = ("GL_PACK_ROW_LENGTH", "GL_PACK_SKIP_ROWS", "GL_PACK_SKIP_PIXELS",
                "GL_PACK_IMAGE_HEIGHT", "GL_PACK_SKIP_IMAGES")


def _stipple_past_array(program):
    """glGetPolygonStipple under GL_PACK_ALIGNMENT 8: PyOpenGL hands it a
    128-byte array, the rows padded to 8 bytes need 252, and Mesa writes past
    the array (fixedfunc raises ValueError; fuzz seed 109's worker died of a
    corrupted heap)."""
    align = 4
    for n, a in _flat(program):
        if n in ("glPixelStorei", "glPixelStoref") and a and a[0] == "GL_PACK_ALIGNMENT" \
                and a[1:] and a[1] in (1, 2, 4, 8):
            align = a[1]
        elif n == "glPopClientAttrib":
            align = 8 if align == 8 else 4  # (conservative)
        elif n == "glGetPolygonStipple" and align == 8:
            return True
    return False


def _list_work(program):
    """About how many list executions the program's glCallList calls make
    (nesting stops at depth 64, as in Mesa)."""
    defs, current, total, base = {}, None, 0, 0
    memo = {}

    def cost(name, depth):
        if depth >= 64 or name not in defs:
            return 1
        key = (name, depth, id(defs[name]))
        if key not in memo:
            memo[key] = 1
            memo[key] = min(10 ** 9, 1 + sum(cost(m, depth + 1) for m in defs[name]))
        return memo[key]

    for name, args in _flat(program):
        if name == "glNewList" and current is None and isinstance(args[0], int):
            current = (args[0], [], args[1])
        elif name == "glEndList" and current is not None:
            defs[current[0]] = current[1]
            memo.clear()
            if current[2] == "GL_COMPILE_AND_EXECUTE":
                total += cost(current[0], 0)
            current = None
        elif name == "glListBase" and isinstance(args[0], int):
            base = args[0]
        elif name in ("glCallList", "glCallLists"):
            names = [args[0]] if name == "glCallList" else [base + v for v in args[0] if isinstance(v, int)] \
                if isinstance(args[0], list) else []
            if current is not None:
                current[1].extend(names)
            else:
                total += sum(cost(n, 1) for n in names if isinstance(n, int))
        if total > 10 ** 6:
            break
    return total


def _check_arrays(name, args, counts, enabled, stack, out):
    cap_of = {"glVertexPointer": "GL_VERTEX_ARRAY", "glColorPointer": "GL_COLOR_ARRAY",
              "glNormalPointer": "GL_NORMAL_ARRAY"}
    if name in cap_of:
        if name == "glNormalPointer":
            gltype, stride, arr = args
            size = 3
        else:
            size, gltype, stride, arr = args
        if gltype in GL_TYPES and isinstance(size, int) and isinstance(stride, int) and stride >= 0:
            valid = {"glVertexPointer": (2, 3, 4), "glColorPointer": (3, 4), "glNormalPointer": (3,)}
            if size in valid[name] and not (name == "glVertexPointer" and gltype in (
                    "GL_BYTE", "GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT")) and not (
                    name == "glNormalPointer" and gltype.startswith("GL_UNSIGNED")):
                counts[cap_of[name]] = _array_count(arr, size, gltype, stride)
    elif name == "glInterleavedArrays":
        res = _interleaved_counts(args[0], args[1], args[2])
        if res is not None:
            new, names = res
            counts.update(new)
            for c in CLIENT_CAPS:
                enabled[c] = c in names
    elif name in ("glEnableClientState", "glDisableClientState") and args[0] in enabled:
        enabled[args[0]] = name == "glEnableClientState"
    elif name == "glPushClientAttrib":
        stack.append((dict(counts), dict(enabled)))
    elif name == "glPopClientAttrib" and stack:
        c, e = stack.pop()
        counts.update(c)
        enabled.update(e)
    elif name in ("glDrawArrays", "glDrawElements", "glArrayElement"):
        if name == "glDrawArrays":
            if not (isinstance(args[1], int) and isinstance(args[2], int)) or args[2] < 0 or args[1] < 0:
                return
            hi = args[1] + args[2] - 1 if args[2] else -1
        elif name == "glDrawElements":
            if not isinstance(args[3], tuple) or args[2] not in ("GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT",
                                                                   "GL_UNSIGNED_INT"):
                return
            idx = args[3][3][:args[1]]
            if args[1] > len(args[3][3]):
                out.add("arrays")
            hi = max(idx) if idx else -1
        else:
            hi = args[0]
        if hi < 0 or not enabled["GL_VERTEX_ARRAY"]:
            return
        for cap in CLIENT_CAPS:
            if enabled[cap] and (counts[cap] is None or hi >= counts[cap]):
                out.add("arrays")


# -- the fuzzer -------------------------------------------------------------------------
@dataclass
class Finding:
    seed: object
    backend: str
    checking: str
    program: list
    divergences: list
    known: list = field(default_factory=list)
    shrunk: list = None
    shrunk_divergences: list = None

    @property
    def primary(self):
        return (self.shrunk_divergences or self.divergences)[0]


class Fuzzer:
    """Workers for Mesa and the fixedfunc backends; runs and compares."""

    def __init__(self, backends=("egl", "osmesa"), timeout=60.0, pixel_threshold=0, mutate=None):
        """``mutate(program)``, when given, changes what the fixedfunc sides
        run (the fuzzer's own tests plant divergences with it)."""
        self.backends = tuple(backends)
        self.mutate = mutate
        self.workers = {side: Worker(side, timeout) for side in ("mesa",) + self.backends}
        self.pixel_threshold = pixel_threshold
        self.runs = 0

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        for w in self.workers.values():
            w.close()

    def run(self, program, checking="on", backends=None):
        """{side: record}, the sides running in parallel."""
        sides = ("mesa",) + tuple(backends or self.backends)
        for side in sides:
            mine = program if side == "mesa" or self.mutate is None else self.mutate(program)
            self.workers[side].send(mine, checking)
        self.runs += 1
        return {side: self.workers[side].receive() for side in sides}

    def divergences(self, program, checking="on", backends=None):
        """{backend: [Divergence]} for the backends that diverge."""
        res = self.run(program, checking, backends)
        out = {}
        for b in backends or self.backends:
            d = compare(program, res["mesa"], res[b], checking, self.pixel_threshold)
            if d:
                out[b] = d
        return out

    def check(self, seed, checking="on", shrink=True, groups=None, errors=0.08, deadline=None,
              avoid=()):
        """Findings for one seed (one per diverging backend)."""
        program = generate(seed, groups, errors, avoid)
        found = []
        for backend, divs in self.divergences(program, checking).items():
            f = Finding(seed, backend, checking, program, divs, known_deviations(program))
            if shrink:
                f.shrunk, f.shrunk_divergences = self.shrink(program, divs[0].kind, backend, checking,
                                                             deadline=deadline)
                f.known = known_deviations(f.shrunk)
            found.append(f)
        return found

    def shrink(self, program, kind, backend, checking="on", deadline=None, max_runs=600,
               anywhere=False):
        """The smallest program found that still shows divergence ``kind``
        first (``anywhere``: among its divergences)."""
        base_problems = problems(program)
        base_known = set(known_deviations(program))
        runs = [0]

        def interesting(p):
            if not p or runs[0] >= max_runs or (deadline and time.monotonic() > deadline):
                return None
            if problems(p) - base_problems:
                return None
            if set(known_deviations(p)) - base_known:
                return None  # do not wander into a documented deviation
            runs[0] += 1
            divs = self.divergences(p, checking, (backend,)).get(backend, [])
            if anywhere:
                return divs if any(d.kind == kind for d in divs) else None
            return divs if divs and divs[0].kind == kind else None

        best = [list(map(list, program))]
        best_divs = interesting(best[0])
        if best_divs is None:  # flaky, or out of budget: keep the original
            return program, None

        def attempt(p):
            nonlocal best_divs
            d = interesting(p)
            if d is not None:
                best[0], best_divs = p, d
                return True
            return False

        # 1. groups, then calls within groups (ddmin-style chunks)
        for level in ("groups", "calls"):
            changed = True
            while changed:
                changed = False
                if level == "groups":
                    units = len(best[0])
                    n = max(1, units // 2)
                    while n >= 1:
                        i = 0
                        while i < len(best[0]):
                            cand = best[0][:i] + best[0][i + n:]
                            if attempt(cand):
                                changed = True
                            else:
                                i += n
                        n //= 2
                else:
                    for gi in range(len(best[0])):
                        if gi >= len(best[0]):
                            break
                        n = max(1, len(best[0][gi]) // 2)
                        while n >= 1:
                            ci = 0
                            while ci < len(best[0][gi]):
                                g = best[0][gi]
                                ng = g[:ci] + g[ci + n:]
                                cand = best[0][:gi] + ([ng] if ng else []) + best[0][gi + 1:]
                                if attempt(cand):
                                    changed = True
                                    if not ng:
                                        break
                                else:
                                    ci += n
                            if gi >= len(best[0]) or not ng and best[0] is cand:
                                break
                            n //= 2
        # 2. merge all groups into one (a shorter repro), if that still holds
        if len(best[0]) > 1 and checking == "on":
            attempt([[c for g in best[0] for c in g]])
        # 3. simpler arguments; not for pixel divergences, where round
        # coordinates put edges on pixel boundaries and the shrinker would
        # drift into rounding ties
        for gi in range(len(best[0]) if kind != ("pixels",) else 0):
            for ci in range(len(best[0][gi])):
                name, args = best[0][gi][ci]
                for ai, a in enumerate(args):
                    for simpler in _simpler(a):
                        nargs = args[:ai] + (simpler,) + args[ai + 1:]
                        cand = [list(g) for g in best[0]]
                        cand[gi][ci] = (name, nargs)
                        if attempt(cand):
                            args = nargs
                            break
        return best[0], best_divs


def _simpler(a):
    if isinstance(a, bool) or not isinstance(a, (int, float)):
        if isinstance(a, list) and a and all(isinstance(v, (int, float)) for v in a):
            outs = []
            r1 = [round(v, 1) if isinstance(v, float) else v for v in a]
            if r1 != a:
                outs.append(r1)
            return outs
        return []
    if isinstance(a, float):
        outs = [float(round(a))] if round(a) != a else []
        if round(a, 1) != a and round(a, 1) not in outs:
            outs.append(round(a, 1))
        return outs
    return []


# -- printing a repro --------------------------------------------------------------------
def _arg_src(a):
    if isinstance(a, str):
        return ("glu." if a.startswith("GLU_") else "gl.") + a
    if isinstance(a, tuple) and a and isinstance(a[0], str):
        if a[0] == "np":
            vals = a[3]
            shape = tuple(a[2])
            return f"np.array({vals!r}, np.{np.dtype(a[1]).name}).reshape{shape!r}"
        if a[0] == "packed":
            return f"packed({a[1]!r}, {a[2]!r})"
        if a[0] == "Q":
            return f"q[{a[1]}]"
    if isinstance(a, int) and a == BAD:
        return "0x1234"
    return repr(a)


def _call_src(name, args):
    mod = "glu" if name.startswith("glu") else "gl"
    return f"{mod}.{name}({', '.join(_arg_src(a) for a in args)})"


def repro(program, divergences=(), backend="egl", checking="on", title=""):
    """A standalone script showing ``program`` on Mesa and on fixedfunc."""
    marks = {}
    for d in divergences:
        if d.where.startswith("group "):
            try:
                g, c = d.where.split(",")[:2]
                marks[(int(g.split()[1]), int(c.split()[1]))] = str(d)
            except (ValueError, IndexError):
                pass
    lines = [
        f'"""fixedfunc fuzz repro{": " + title if title else ""}',
        "",
        *[f"    {d}" for d in divergences[:8]],
        '"""',
        "import os",
        "import sys",
        "",
        'os.environ["PYOPENGL_PLATFORM"] = "egl"',
        'os.environ.setdefault("EGL_PLATFORM", "surfaceless")',
        "import numpy as np  # noqa: E402,F401",
        "",
        "from fixedfunc.fuzz import packed, show  # noqa: E402,F401",
        "",
        "",
        "def scene(gl, glu, call):",
        "    q = {k: glu.gluNewQuadric() for k in (0, 1)}  # noqa: F841",
    ]
    for gi, group in enumerate(program):
        if len(program) > 1:
            lines.append(f"    # group {gi}")
        for ci, (name, args) in enumerate(group):
            src = _call_src(name, args)
            lam = f"lambda: {src}"
            line = f"    call({src.split('(')[0]!r}, {lam})"
            if len(line) > 100:
                line = f"    call({src.split('(')[0]!r},\n         {lam})"
            if (gi, ci) in marks:
                line += f"  # <- {marks[(gi, ci)]}"
            lines.append(line)
        if checking == "off":
            lines.append("    call.group_end()")
    lines += [
        "",
        "",
        'if __name__ == "__main__":',
        f"    show(scene, backends=sys.argv[1:] or [{backend!r}], checking={checking!r})",
    ]
    return "\n".join(lines) + "\n"


def packed(fields, rows):
    """The bytes of an interleaved array (used by repro scripts)."""
    return packed_bytes(fields, rows)


class _Caller:
    """The ``call`` of a repro scene: runs one call, logs what it raised
    and what it returned."""

    def __init__(self, gl, checking):
        import fixedfunc
        self.gl, self.checking, self.errors = gl, checking, _gl_errors(gl)
        self.mesa = gl.__name__.startswith("OpenGL")
        self.log, self.first = [], None
        if checking == "off" and not self.mesa:
            fixedfunc.ERROR_CHECKING = False

    def __call__(self, name, fn):
        try:
            r = fn()
            self.log.append((name, "ok", _value(r) if name in QUERIES else None))
        except self.errors as exc:
            self.first = self.first or int(exc.err)
            self.log.append((name, _ERROR_NAMES.get(int(exc.err), hex(int(exc.err)))))
        except Exception as exc:  # noqa: BLE001
            self.log.append((name, "exception", f"{type(exc).__name__}: {exc}"[:200]))

    def group_end(self):
        code = (self.first or 0) if self.mesa else int(self.gl.glGetError())
        self.log.append(("glGetError at group end", _ERROR_NAMES.get(code, code)))
        self.first = None


def show(scene, backends=("egl",), checking="on", width=WIDTH, height=HEIGHT):
    """Run a repro scene on Mesa and on fixedfunc and print where they differ."""
    import fixedfunc
    from . import testing

    def run(gl, glu):
        if gl.__name__.startswith("OpenGL"):
            testing._prepare_mesa(gl, width, height)
        call = _Caller(gl, checking)
        try:
            scene(gl, glu, call)
        finally:
            fixedfunc.ERROR_CHECKING = True
        state = execute(gl, glu, [], "on", mesa=call.mesa, width=width, height=height)
        return call.log, state

    _prepare_process("mesa")
    results = {"mesa": testing.run_mesa(run, width, height)}
    for b in backends:
        results[b] = testing.run_fixedfunc(run, b, width, height)
    mlog, mstate = results["mesa"]
    same = True
    for b in backends:
        log, st = results[b]
        for i, (e, a) in enumerate(zip(mlog, log)):
            if e != a:
                same = False
                print(f"call {i} {e[0]}: Mesa {e[1:]} / fixedfunc-{b} {a[1:]}")
        for d in compare([], mstate, st):
            same = False
            print(f"fixedfunc-{b}: {d}")
    if same:
        print("no divergence")
    return results


def describe(finding):
    """A finding as text: where, what, which known deviation, the repro."""
    divs = finding.shrunk_divergences or finding.divergences
    prog = finding.shrunk or finding.program
    head = (f"seed {finding.seed} [{finding.backend}, checking {finding.checking}]: "
            f"{divs[0]}")
    if finding.known:
        head += f"\n  known deviation(s): {', '.join(finding.known)}"
    return head + "\n" + repro(prog, divs, finding.backend, finding.checking,
                               title=f"seed {finding.seed}, {finding.backend}")


def kind_name(kind):
    return ":".join(str(k) if not isinstance(k, int) or k == 0 else _ERROR_NAMES.get(k, hex(k))
                    for k in kind)


if __name__ == "__main__":  # pragma: no cover
    sys.exit("use tools/fuzz.py")
