"""GLSL programs of the GL 2.0/2.1 era on the core-profile context.

Two halves, as in raster.py: the *state* side (:class:`GLSLState`, one per
context, hung on the State as ``state.glsl`` when first used) and, at the
bottom, the thin gl functions with PyOpenGL's names and argument forms,
re-exported (and error-checked) by ``fixedfunc.gl``.

A shader's source is translated when it is compiled (:func:`translate`):
``#version 110``/``120`` becomes the context's ``#version 330 core``, and
each compatibility built-in (``gl_Vertex``, ``gl_ModelViewMatrix``,
``gl_FrontColor``, ``ftransform()``...) is renamed to a declared ``ff_``
name of the same length, token by token (never inside comments), so the
driver's log names the user's lines and columns (a ``#line`` follows the
prelude).  The built-in attributes are fixedfunc's packed vertex attributes
(program.ATTRIBUTES), the built-in color varyings the FFVertex block the
fixed-function stages pass, so a program with only a vertex (or only a
fragment) shader links with the generated fixed-function stage for the
other one.  ``ftransform()`` is transform_vertex.glsl's own expression, so
it is invariant with the fixed-function transform.

A linked program is compiled per *variant* of the draw state that changes
the code (flat shading, two-sided color selection, legacy points), like the
fixed-function programs.  Its state uniforms (``gl_LightSource[]``...) are
formed on the CPU from fixedfunc's state as Mesa's prog_statevars.c forms
them, and written only where the variant uses them.
"""
import ctypes
import math
import re
import struct

import numpy as np

from . import matrix
from .constants import (
    GL_ACTIVE_ATTRIBUTES, GL_ACTIVE_ATTRIBUTE_MAX_LENGTH, GL_ACTIVE_UNIFORMS,
    GL_ACTIVE_UNIFORM_MAX_LENGTH, GL_ATTACHED_SHADERS, GL_BGRA, GL_BOOL, GL_BOOL_VEC2,
    GL_BOOL_VEC3, GL_BOOL_VEC4, GL_COLOR_SUM, GL_COMPILE_STATUS, GL_CURRENT_VERTEX_ATTRIB,
    GL_DELETE_STATUS, GL_FLOAT, GL_FLOAT_MAT2, GL_FLOAT_MAT2x3, GL_FLOAT_MAT2x4, GL_FLOAT_MAT3,
    GL_FLOAT_MAT3x2, GL_FLOAT_MAT3x4, GL_FLOAT_MAT4, GL_FLOAT_MAT4x2, GL_FLOAT_MAT4x3,
    GL_FLOAT_VEC2, GL_FLOAT_VEC3, GL_FLOAT_VEC4, GL_FRAGMENT_SHADER, GL_INFO_LOG_LENGTH, GL_INT,
    GL_INT_VEC2, GL_INT_VEC3, GL_INT_VEC4, GL_LIGHT0, GL_LIGHTING, GL_LINE, GL_LINK_STATUS,
    GL_POINT, GL_OBJECT_SUBTYPE_ARB, GL_OBJECT_TYPE_ARB, GL_PROGRAM_OBJECT_ARB,
    GL_SAMPLER_1D, GL_SAMPLER_1D_SHADOW, GL_SAMPLER_2D, GL_SAMPLER_2D_SHADOW, GL_SAMPLER_3D,
    GL_SAMPLER_CUBE, GL_SHADER_OBJECT_ARB, GL_SHADER_SOURCE_LENGTH, GL_SHADER_TYPE, GL_TEXTURE_1D,
    GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_VALIDATE_STATUS,
    GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, GL_VERTEX_ATTRIB_ARRAY_DIVISOR,
    GL_VERTEX_ATTRIB_ARRAY_ENABLED, GL_VERTEX_ATTRIB_ARRAY_INTEGER, GL_VERTEX_ATTRIB_ARRAY_LONG,
    GL_VERTEX_ATTRIB_ARRAY_NORMALIZED, GL_VERTEX_ATTRIB_ARRAY_POINTER, GL_VERTEX_ATTRIB_ARRAY_SIZE,
    GL_VERTEX_ATTRIB_ARRAY_STRIDE, GL_VERTEX_ATTRIB_ARRAY_TYPE, GL_VERTEX_ATTRIB_BINDING,
    GL_VERTEX_ATTRIB_RELATIVE_OFFSET, GL_VERTEX_PROGRAM_POINT_SIZE, GL_VERTEX_PROGRAM_TWO_SIDE,
    GL_VERTEX_SHADER,
)
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from .program import ATTRIBUTES, PRECISE, ProgramBase, compose, resolve_includes

MAX_VERTEX_ATTRIBS = 16

_FLOAT_TYPES = {GL_FLOAT: 1, GL_FLOAT_VEC2: 2, GL_FLOAT_VEC3: 3, GL_FLOAT_VEC4: 4}  # float, vec2-4
_INT_TYPES = {GL_INT: 1, GL_INT_VEC2: 2, GL_INT_VEC3: 3, GL_INT_VEC4: 4}
_BOOL_TYPES = {GL_BOOL: 1, GL_BOOL_VEC2: 2, GL_BOOL_VEC3: 3, GL_BOOL_VEC4: 4}
_MATRIX_TYPES = {GL_FLOAT_MAT2: 2, GL_FLOAT_MAT3: 3, GL_FLOAT_MAT4: 4}  # mat2-4
# GLSL 1.20's non-square matrices (GL_FLOAT_MAT2x3...): (columns, rows).
_NONSQUARE_TYPES = {GL_FLOAT_MAT2x3: (2, 3), GL_FLOAT_MAT2x4: (2, 4), GL_FLOAT_MAT3x2: (3, 2),
                    GL_FLOAT_MAT3x4: (3, 4), GL_FLOAT_MAT4x2: (4, 2), GL_FLOAT_MAT4x3: (4, 3)}
# Samplers: set with glUniform1i.
_SAMPLER_TYPES = frozenset(range(GL_SAMPLER_1D, GL_SAMPLER_2D_SHADOW + 1))
# sampler1D, 2D, 3D, Cube, 1DShadow, 2DShadow -> the texture target they read
_SAMPLER_TARGETS = {GL_SAMPLER_1D: GL_TEXTURE_1D, GL_SAMPLER_2D: GL_TEXTURE_2D,
                    GL_SAMPLER_3D: GL_TEXTURE_3D, GL_SAMPLER_CUBE: GL_TEXTURE_CUBE_MAP,
                    GL_SAMPLER_1D_SHADOW: GL_TEXTURE_1D, GL_SAMPLER_2D_SHADOW: GL_TEXTURE_2D}


# -- translation ----------------------------------------------------------------
_TOKEN = re.compile(r"//[^\n]*|/\*.*?\*/|\d[\w.]*|[A-Za-z_]\w*", re.S)
_DIRECTIVE = re.compile(r"^[ \t]*#[ \t]*(version|extension)\b[^\n]*", re.M)

# Mesa's llvmpipe limits, as its compatibility profile declares them.
_MAX_CONSTANTS = {"gl_MaxLights": 8, "gl_MaxClipPlanes": 8, "gl_MaxTextureUnits": 8,
                  "gl_MaxTextureCoords": 8, "gl_MaxVaryingFloats": 128}

# The state uniforms (GLSL 1.20 section 7.5): declaration, by built-in name.
_STRUCTS = {
    "gl_DepthRangeParameters": "struct ff_DepthRangeParameters { float near; float far; "
                               "float diff; };",
    "gl_PointParameters": "struct ff_PointParameters { float size; float sizeMin; "
                          "float sizeMax; float fadeThresholdSize; "
                          "float distanceConstantAttenuation; float distanceLinearAttenuation; "
                          "float distanceQuadraticAttenuation; };",
    "gl_MaterialParameters": "struct ff_MaterialParameters { vec4 emission; vec4 ambient; "
                             "vec4 diffuse; vec4 specular; float shininess; };",
    "gl_LightSourceParameters": "struct ff_LightSourceParameters { vec4 ambient; vec4 diffuse; "
                                "vec4 specular; vec4 position; vec4 halfVector; "
                                "vec3 spotDirection; float spotExponent; float spotCutoff; "
                                "float spotCosCutoff; float constantAttenuation; "
                                "float linearAttenuation; float quadraticAttenuation; };",
    "gl_LightModelParameters": "struct ff_LightModelParameters { vec4 ambient; };",
    "gl_LightModelProducts": "struct ff_LightModelProducts { vec4 sceneColor; };",
    "gl_LightProducts": "struct ff_LightProducts { vec4 ambient; vec4 diffuse; "
                        "vec4 specular; };",
    "gl_FogParameters": "struct ff_FogParameters { vec4 color; float density; float start; "
                        "float end; float scale; };",
}
_UNIFORMS = {}
for _m in ("ModelView", "Projection", "ModelViewProjection"):
    for _form in ("", "Inverse", "Transpose", "InverseTranspose"):
        _UNIFORMS[f"gl_{_m}Matrix{_form}"] = (f"mat4 ff_{_m}Matrix{_form}", ())
for _form in ("", "Inverse", "Transpose", "InverseTranspose"):
    _UNIFORMS[f"gl_TextureMatrix{_form}"] = (f"mat4 ff_TextureMatrix{_form}[8]", ())
_UNIFORMS.update({
    "gl_NormalMatrix": ("mat3 ff_NormalMatrix", ()),
    "gl_NormalScale": ("float ff_NormalScale", ()),
    "gl_DepthRange": ("ff_DepthRangeParameters ff_DepthRange", ("gl_DepthRangeParameters",)),
    "gl_ClipPlane": ("vec4 ff_ClipPlane[8]", ()),
    "gl_Point": ("ff_PointParameters ff_Point", ("gl_PointParameters",)),
    "gl_FrontMaterial": ("ff_MaterialParameters ff_FrontMaterial", ("gl_MaterialParameters",)),
    "gl_BackMaterial": ("ff_MaterialParameters ff_BackMaterial", ("gl_MaterialParameters",)),
    "gl_LightSource": ("ff_LightSourceParameters ff_LightSource[8]",
                       ("gl_LightSourceParameters",)),
    "gl_LightModel": ("ff_LightModelParameters ff_LightModel", ("gl_LightModelParameters",)),
    "gl_FrontLightModelProduct": ("ff_LightModelProducts ff_FrontLightModelProduct",
                                  ("gl_LightModelProducts",)),
    "gl_BackLightModelProduct": ("ff_LightModelProducts ff_BackLightModelProduct",
                                 ("gl_LightModelProducts",)),
    "gl_FrontLightProduct": ("ff_LightProducts ff_FrontLightProduct[8]", ("gl_LightProducts",)),
    "gl_BackLightProduct": ("ff_LightProducts ff_BackLightProduct[8]", ("gl_LightProducts",)),
    "gl_TextureEnvColor": ("vec4 ff_TextureEnvColor[8]", ()),
    "gl_Fog": ("ff_FogParameters ff_Fog", ("gl_FogParameters",)),
})
for _c in "STRQ":
    _UNIFORMS[f"gl_EyePlane{_c}"] = (f"vec4 ff_EyePlane{_c}[8]", ())
    _UNIFORMS[f"gl_ObjectPlane{_c}"] = (f"vec4 ff_ObjectPlane{_c}[8]", ())
del _m, _form, _c

# Per stage: built-in -> what its ff_ name stands for (a #define), or None
# when the prelude declares the ff_ name itself.
_VERTEX = {
    "gl_Vertex": "a_position", "gl_Color": "a_color", "gl_Normal": "a_normal",
    "gl_MultiTexCoord0": "a_texcoord",
    "gl_SecondaryColor": "a_secondary", "gl_FogCoord": "a_fogcoord",
    "gl_FrontColor": "ff_out.color", "gl_BackColor": "ff_out.back_color",
    "gl_FrontSecondaryColor": "ff_out.secondary", "gl_BackSecondaryColor": "ff_out.back_secondary",
    "gl_TexCoord": None, "gl_FogFragCoord": None, "gl_ClipVertex": None,
}
# gl_MultiTexCoord1-7: texture units 1-7's coordinates (glMultiTexCoord, the
# units' arrays), the columns a_texcoord1-7.
_VERTEX.update({f"gl_MultiTexCoord{i}": f"a_texcoord{i}" for i in range(1, 8)})
_FRAGMENT = {
    "gl_Color": None, "gl_SecondaryColor": None, "gl_TexCoord": None, "gl_FogFragCoord": None,
    "gl_FragColor": None, "gl_FragData": None, "gl_FragCoord": None,
}
# Keywords and functions GLSL 1.30 renamed, padded to the same length.
_RENAMED = {"texture1D": "texture  ", "texture2D": "texture  ", "texture3D": "texture  ",
            "textureCube": "texture    ", "texture2DProj": "textureProj  ",
            "texture1DProj": "textureProj  ", "texture3DProj": "textureProj  ",
            "texture2DLod": "textureLod  ", "texture1DLod": "textureLod  ",
            "texture3DLod": "textureLod  ", "textureCubeLod": "textureLod    "}


class Translation:
    """A shader translated for the core context (or the shaders of one
    stage of a program, merged: :func:`merge`)."""

    def __init__(self, stage, text, used, version, body="", extensions=()):
        self.stage = stage
        self.text = text  # the whole source, prelude included, before the variant defines
        self.used = used  # the gl_ built-ins (and ftransform) the source names
        self.version = version
        self.body = body  # the user's source, translated, without prelude and epilogue
        self.extensions = extensions  # its #extension lines


def _ff(name):
    return "ff_" + name[3:]


def translate(source, stage):
    """``source`` (one string) as core GLSL: a :class:`Translation`."""
    version = 110
    extensions = []

    def directive(m):
        line = m.group(0)
        if m.group(1) == "version":
            nonlocal version
            try:
                version = int(line.split()[1]) if line.split()[0] == "#version" else \
                    int(line.split()[2])
            except (IndexError, ValueError):
                return line  # let the compiler complain
            return ""
        extensions.append(line.strip())
        return ""

    body = _DIRECTIVE.sub(directive, source)
    builtins = _VERTEX if stage == GL_VERTEX_SHADER else _FRAGMENT
    used = set()
    keyword_in = "in     " if stage == GL_FRAGMENT_SHADER else "out    "

    def token(m):
        t = m.group(0)
        c = t[0]
        if c == "/" or c.isdigit():
            return t
        if t.startswith("gl_"):
            if t in builtins or t in _UNIFORMS or t in _STRUCTS or t in _MAX_CONSTANTS:
                used.add(t)
                return _ff(t)
            if t == "gl_PointSize":
                used.add(t)
            return t
        if t == "ftransform" and stage == GL_VERTEX_SHADER:
            used.add(t)
            return "ff_ftransf"
        if t == "varying":
            return keyword_in
        if t == "attribute" and stage == GL_VERTEX_SHADER:
            return "in       "
        if t == "main":
            used.add(t)
            return t
        return _RENAMED.get(t, t)

    body = _TOKEN.sub(token, body)
    used = frozenset(used)
    return Translation(stage, _assemble(stage, used, extensions, [body]), used, version, body,
                       tuple(extensions))


def _assemble(stage, used, extensions, bodies):
    """Prelude, the bodies (each from its line 1), and the epilogue that
    calls the user's main (only where a body has one: a shader without
    main compiles, as in GL, and fails at link)."""
    text = "\n".join(dict.fromkeys(extensions)) + "\n" + _prelude(stage, used) + \
        "\n#define main ff_main\n"
    for body in bodies:
        text += "#line 1\n" + body + "\n"
    text += "#undef main\n"
    if "main" in used:
        text += _epilogue(stage, used)
    return text


_DECLARATION = re.compile(r"\s*(uniform|in|out|const|attribute)\b")


def _global_statements(body):
    """(start, end, text without comments) of each statement of ``body``
    outside functions (declarations, prototypes)."""
    depth, start = 0, 0
    for m in re.finditer(r"//[^\n]*|/\*.*?\*/|[{};]", body, re.S):
        t = m.group(0)
        if t == "{":
            depth += 1
        elif t == "}":
            depth -= 1
            if depth == 0:
                start = m.end()
        elif t == ";" and depth == 0:
            code = re.sub(r"//[^\n]*|/\*.*?\*/", " ", body[start:m.end()], flags=re.S)
            yield start, m.end(), code
            start = m.end()
        elif t[0] == "/" and depth == 0 and body[start:m.start()].strip() == "":
            start = m.end()


def _blank(body, spans):
    """``body`` with the ``spans`` turned to spaces, lines kept."""
    for a, b in sorted(spans, reverse=True):
        body = body[:a] + re.sub(r"[^\n]", " ", body[a:b]) + body[b:]
    return body


def _without_repeats(body, seen):
    """``body`` with its global declarations that an earlier shader of the
    stage made (``seen``, updated) blanked out, lines kept: in GL each shader
    object declares the uniforms and varyings it uses, and the linker
    merges them; concatenated, they would be redeclarations."""
    out = []
    for start, end, code in _global_statements(body):
        norm = " ".join(code.split())
        if _DECLARATION.match(code) and norm in seen:
            out.append((start, end))
        seen.add(norm)
    return _blank(body, out)


_VARYING = re.compile(r"\s*((?:(?:invariant|centroid|smooth|flat|noperspective)\s+)*)"
                      r"out\s+(\w+)\s+(.*);\s*$", re.S)
_BUILTIN_OUT = {"gl_TexCoord": ("out vec4 ff_TexCoord[8];", ("", "vec4", "ff_TexCoord", "[8]")),
                "gl_FogFragCoord": ("out float ff_FogFragCoord;",
                                    ("", "float", "ff_FogFragCoord", "")),
                # (the clipper of the unfilled pass tests the user planes with it: clip.py)
                "gl_ClipVertex": ("vec4 ff_ClipVertex;", ("", "vec4", "ff_ClipVertex", ""))}


def _through_geometry(translation):
    """A vertex translation for a draw with the unfilled pass's geometry
    stage between it and the fragment stage: (its text, its varyings as
    (qualifiers, type, name, array suffix)).  The varyings go out in an
    FFUser block (``#define name ff_uv.name``, their declarations blanked,
    lines kept) that the geometry stage reads and hands on under their
    own names, as the fragment stage declares them; the edge flags go out
    too (edge_pars_vertex.glsl)."""
    cached = getattr(translation, "_geometry", None)
    if cached is not None:
        return cached
    varyings, spans = [], []
    for start, end, code in _global_statements(translation.body):
        m = _VARYING.match(code)
        if m is None:
            continue
        spans.append((start, end))
        for item in m.group(3).split(","):
            item = item.strip()
            name = re.match(r"\w+", item).group(0)
            varyings.append((m.group(1), m.group(2), name, item[len(name):].strip()))
    body = _blank(translation.body, spans)
    text = _assemble(GL_VERTEX_SHADER, translation.used, translation.extensions, [body])
    for name, (decl, varying) in _BUILTIN_OUT.items():
        if name in translation.used:
            text = text.replace(decl + "\n", "", 1)
            varyings.append(varying)
    block = "".join(f" {t} {n}{a};" for _, t, n, a in varyings)
    names = "".join(f"#define {n} ff_uv.{n}\n" for _, _, n, _ in varyings)
    head = ("#include <edge_pars_vertex>\n"
            + (f"out FFUser {{{block} }} ff_uv;\n{names}" if varyings else ""))
    text = text.replace("\n#define main ff_main\n", "\n" + head + "#define main ff_main\n", 1)
    text = text.replace("    ff_main();\n", "    ff_main();\n    v_edge = a_edge;\n", 1)
    translation._geometry = (text, varyings)
    return translation._geometry


def _geometry_source(varyings, defines):
    """The unfilled pass's geometry stage (unfilled_geometry.glsl) handing
    a user program's ``varyings`` on: each emitted vertex takes its
    corner's; the clipper interpolates them as Mesa's interp() does every
    vertex output (LINTERP per component, the colors' arithmetic)."""
    lines = ["#version 330 core", "#extension GL_ARB_gpu_shader5 : enable",
             "#define FF_MATRIX_SLOTS 1", defines]
    if varyings:
        lines.append(resolve_includes("window_pars"))  # (FF_EXACT; the chunk is guarded)
        lines += [f"const int {_ff(n)} = {v};" for n, v in _MAX_CONSTANTS.items()]
        block = "".join(f" {t} {n}{a};" for _, t, n, a in varyings)
        lines.append(f"in FFUser {{{block} }} ff_uin[3];")
        emit, load, interp, copy, clipped = [], [], [], [], []
        for q, t, n, a in varyings:
            lines.append(f"{q}out {t} {n}{a};")
            size = f"{n}.length()" if a else "1"
            lines.append(f"{t} ff_clip_{n}[32 * {size if not a else a[1:-1]}];")
            lines.append(f"{t} ff_lerp_{n}(float t, {t} a, {t} b) {{ FF_EXACT {t} d = b - a; "
                         f"FF_EXACT {t} m = t * d; FF_EXACT {t} r = a + m; return r; }}")
            emit.append(f"{n} = ff_uin[i].{n};")
            if a:
                loop = f"for (int ff_k = 0; ff_k < {n}.length(); ++ff_k) "
                at = f"[(X) * {n}.length() + ff_k]"
                load.append(loop + f"ff_clip_{n}{at.replace('X', 'i')} = ff_uin[i].{n}[ff_k];")
                interp.append(loop + f"ff_clip_{n}{at.replace('X', 'dst')} = ff_lerp_{n}(t, "
                              f"ff_clip_{n}{at.replace('X', 'from')}, "
                              f"ff_clip_{n}{at.replace('X', 'to')});")
                copy.append(loop + f"ff_clip_{n}{at.replace('X', 'dst')} = "
                            f"ff_clip_{n}{at.replace('X', 'from')};")
                clipped.append(loop + f"{n}[ff_k] = ff_clip_{n}{at.replace('X', 'j')};")
            else:
                load.append(f"ff_clip_{n}[i] = ff_uin[i].{n};")
                interp.append(f"ff_clip_{n}[dst] = ff_lerp_{n}(t, ff_clip_{n}[from], "
                              f"ff_clip_{n}[to]);")
                copy.append(f"ff_clip_{n}[dst] = ff_clip_{n}[from];")
                clipped.append(f"{n} = ff_clip_{n}[j];")
        lines.append("#define FF_USER_VARYINGS 1")
        lines.append("#define FF_USER_EMIT(i) " + " ".join(emit))
        lines.append("#define FF_USER_CLIP_LOAD(i) " + " ".join(load))
        lines.append("#define FF_USER_CLIP_INTERP(dst, t, from, to) " + " ".join(interp))
        lines.append("#define FF_USER_CLIP_COPY(dst, from) " + " ".join(copy))
        lines.append("#define FF_USER_EMIT_CLIPPED(j) " + " ".join(clipped))
        if any(n == "ff_ClipVertex" for _, _, n, _ in varyings):
            lines.append("#define FF_CLIP_VERTEX_IN(i) ff_uin[i].ff_ClipVertex")
            lines.append("#define FF_CLIP_VERTEX(j) ff_clip_ff_ClipVertex[j]")
    return "\n".join(lines) + "\n" + resolve_includes("unfilled_geometry")


def merge(translations):
    """The shaders of one stage as one translation: one prelude for all the
    built-ins they use, their bodies in attach order."""
    if len(translations) == 1:
        return translations[0]
    stage = translations[0].stage
    used = frozenset().union(*(t.used for t in translations))
    seen = set()
    bodies = [_without_repeats(t.body, seen) for t in translations]
    extensions = [e for t in translations for e in t.extensions]
    return Translation(stage, _assemble(stage, used, extensions, bodies), used,
                       max(t.version for t in translations), "\n".join(bodies),
                       tuple(extensions))


def _prelude(stage, used):
    lines = ["#include <common>"]
    structs = set()
    for name in sorted(used):
        if name in _UNIFORMS:
            decl, needs = _UNIFORMS[name]
            structs.update(needs)
    for name in sorted(structs | (used & set(_STRUCTS))):
        lines.append(_STRUCTS[name])
    for name in sorted(used):
        if name in _UNIFORMS:
            lines.append(f"uniform {_UNIFORMS[name][0]};")
        elif name in _MAX_CONSTANTS:
            lines.append(f"const int {_ff(name)} = {_MAX_CONSTANTS[name]};")
    if stage == GL_VERTEX_SHADER:
        lines.append("#include <transform_pars_vertex>")  # a_position, u_mvp
        lines.append("#include <color_pars_vertex>")  # a_color, the FFVertex block out
        # GL_VERTEX_PROGRAM_POINT_SIZE: the points' size is gl_PointSize's,
        # rounded as llvmpipe rounds a legacy point's (the epilogue).
        lines.append("#if defined(FF_PROGRAM_POINT_SIZE)\nfloat ff_psize;\n"
                     "#define FF_POINT_SIZE ff_psize\n#endif")
        lines.append("#if defined(FF_POINTS)\n#include <point_pars_vertex>\n#endif")
        if "gl_Normal" in used:
            lines.append("in vec3 a_normal;")
        for i in range(8):
            if f"gl_MultiTexCoord{i}" in used:
                lines.append(f"in vec4 a_texcoord{i or ''};")
        if "gl_FogCoord" in used:  # (glFogCoord, the fog coordinate array: fog.py)
            lines.append("in float a_fogcoord;")
        if "gl_SecondaryColor" in used:  # (glSecondaryColor, its array: colorsum.py)
            lines.append("in vec4 a_secondary;")
        for name in sorted(used):
            target = _VERTEX.get(name)
            if target is not None:
                lines.append(f"#define {_ff(name)} {target}")
        if "gl_TexCoord" in used:
            lines.append("out vec4 ff_TexCoord[8];")
        if "gl_FogFragCoord" in used:
            lines.append("out float ff_FogFragCoord;")
        if "gl_ClipVertex" in used:
            lines.append("vec4 ff_ClipVertex;")
        if "ftransform" in used:
            # transform_vertex.glsl's own expression (invariance with the
            # fixed-function passes: the same uniform, the same arithmetic).
            expr = resolve_includes("transform_vertex").strip()
            expr = expr.replace("gl_Position =", "return", 1)
            lines.append("vec4 ff_ftransf() {\n" + expr + "\n}")
    else:
        lines.append("in FF_VERTEX_BLOCK ff_in;")
        lines.append("#ifdef FF_TWO_SIDE\n"
                     "#define ff_Color (gl_FrontFacing ? ff_in.color : ff_in.back_color)\n"
                     "#define ff_SecondaryColor (gl_FrontFacing ? ff_in.secondary "
                     ": ff_in.back_secondary)\n"
                     "#else\n#define ff_Color ff_in.color\n"
                     "#define ff_SecondaryColor ff_in.secondary\n#endif")
        if "gl_TexCoord" in used:
            lines.append("in vec4 ff_TexCoord[8];")
        if "gl_FogFragCoord" in used:
            lines.append("in float ff_FogFragCoord;")
        if "gl_FragData" in used:
            lines.append("layout(location = 0) out vec4 ff_FragData[8];")
        elif "gl_FragColor" in used:
            lines.append("layout(location = 0) out vec4 ff_FragColor;")
        if "gl_FragCoord" in used:
            # The frame is drawn first row at the top (GL_UPPER_LEFT clip
            # control, see renderer.py): GL's window y counts from the bottom.
            lines.append("uniform float u_frame_height;\n#define ff_FragCoord "
                         "vec4(gl_FragCoord.x, u_frame_height - gl_FragCoord.y, "
                         "gl_FragCoord.zw)")
    return "\n".join(lines)


def _epilogue(stage, used):
    if stage != GL_VERTEX_SHADER:
        # The alpha test (fragment.py) on the color output, as llvmpipe's.
        # (and GL 1.x points' scissor row, rasterization._point_scissor)
        scissor = ("#ifdef FF_POINT_SCISSOR\n#include <point_scissor_pars_fragment>\n#endif\n",
                   "#ifdef FF_POINT_SCISSOR\n#include <point_scissor_fragment>\n#endif\n")
        if not used & {"gl_FragColor", "gl_FragData"}:  # (no color: no alpha to test)
            return scissor[0] + "void main() {\n" + scissor[1] + "    ff_main();\n}\n"
        value = "ff_FragData[0].a" if "gl_FragData" in used else "ff_FragColor.a"
        return ("#ifdef FF_ALPHA_TEST\nuniform float u_alpha_ref;\n"
                f"#define FF_ALPHA_VALUE {value}\n#endif\n" + scissor[0] +
                "void main() {\n" + scissor[1] + "    ff_main();\n"
                "#ifdef FF_ALPHA_TEST\n#include <alpha_test_fragment>\n#endif\n}\n")
    out = ["void main() {"]
    if "gl_BackColor" not in used:
        out.append("    ff_out.back_color = vec4(0.0);")
    if "gl_BackSecondaryColor" not in used:
        out.append("    ff_out.back_secondary = vec4(0.0);")
    if "gl_FrontSecondaryColor" not in used:
        out.append("    ff_out.secondary = vec4(0.0);")
    out.append("    ff_main();")
    # GL_CLAMP_VERTEX_COLOR (TRUE): the color varyings are clamped.
    for field in ("color", "secondary", "back_color", "back_secondary"):
        out.append(f"    ff_out.{field} = ff_clamp_color(ff_out.{field});")
    if "gl_BackColor" not in used:
        out.append("    ff_out.back_color = ff_out.color;")
    if "gl_BackSecondaryColor" not in used:
        out.append("    ff_out.back_secondary = ff_out.secondary;")
    # Legacy points land where Mesa puts them (point_pars_vertex.glsl), at
    # the integer size state.legacy_point_size gives glPointSize's.
    out.append("#if defined(FF_PROGRAM_POINT_SIZE)\n"
               "    ff_psize = min(max(1.0, ceil(gl_PointSize - 0.5)), FF_POINT_MAX);\n"
               "    gl_PointSize = ff_psize;\n#endif")
    # The enabled user clip planes (clip.py): Mesa's draw module tests the
    # eye planes against gl_ClipVertex, or gl_Position where the shader
    # writes none; points are culled whole, lines and polygons cut by the
    # core clipper, the unfilled pass clips in its geometry stage.
    cv = "ff_ClipVertex" if "gl_ClipVertex" in used else "gl_Position"
    out.append("#if defined(FF_CLIP_PLANES) && defined(FF_POINTS)\n"
               f"    if (ff_user_clip_mask({cv}) != 0) gl_Position = vec4(0.0, 0.0, 0.0, -1.0);\n"
               "#elif defined(FF_CLIP_PLANES) && !defined(FF_UNFILLED)\n"
               + "".join(f"    if ((FF_CLIP_PLANES & {1 << i}) != 0) gl_ClipDistance[{i}] = "
                         f"((FF_CLIP_PLANES & 256) != 0 ? ff_clip_mask_sum({cv}, u_clip_plane[{i}])"
                         f" : ff_clip_distance({cv}, u_clip_plane[{i}]));\n" for i in range(8))
               + "#endif")
    out.append("#if defined(FF_POINTS)\n#include <point_vertex>\n#endif")
    out.append("}")
    return "#ifdef FF_CLIP_PLANES\n#include <clip_pars>\n#endif\n" + "\n".join(out) + "\n"


_INCLUDE = re.compile(r"^[ \t]*#include\s+<([\w.]+)>[ \t]*$", re.M)


def _expand(text):
    return _INCLUDE.sub(lambda m: resolve_includes(m.group(1)), text)


def variant_source(translation, defines, exact=False):
    """The translation's full source for a variant's #define block."""
    ext = PRECISE if exact else ""
    return ("#version 330 core\n" + ext + "#define FF_MATRIX_SLOTS 1\n" + defines + "\n"
            + _expand(translation.text))


# -- the raw compiler: status and log of one shader ------------------------------
class _Compiler:
    """glCreateShader/glCompileShader on the core context, for a shader's
    status and log (programs are built by moderngl at link time)."""

    def __init__(self, get_proc_address):
        def fn(name, res, *args):
            return ctypes.CFUNCTYPE(res, *args)(get_proc_address(name))
        u, i = ctypes.c_uint, ctypes.c_int
        self.create = fn("glCreateShader", u, u)
        self.source = fn("glShaderSource", None, u, i, ctypes.POINTER(ctypes.c_char_p),
                         ctypes.c_void_p)
        self.compile_ = fn("glCompileShader", None, u)
        self.getiv = fn("glGetShaderiv", None, u, u, ctypes.POINTER(i))
        self.log = fn("glGetShaderInfoLog", None, u, i, ctypes.c_void_p, ctypes.c_char_p)
        self.delete = fn("glDeleteShader", None, u)

    def compile(self, stage, text):
        name = self.create(stage)
        src = (ctypes.c_char_p * 1)(text.encode())
        self.source(name, 1, src, None)
        self.compile_(name)
        status, length = ctypes.c_int(), ctypes.c_int()
        self.getiv(name, GL_COMPILE_STATUS, ctypes.byref(status))
        self.getiv(name, GL_INFO_LOG_LENGTH, ctypes.byref(length))
        log = b""
        if length.value > 1:
            buf = ctypes.create_string_buffer(length.value)
            self.log(name, length.value, None, buf)
            log = buf.value
        self.delete(name)
        return bool(status.value), log.decode("utf-8", "replace")


# -- objects ---------------------------------------------------------------------
class Shader:
    def __init__(self, name, kind):
        self.name = name
        self.kind = kind
        self.source = None  # str, as glShaderSource gave it
        self.compiled = False
        self.log = ""
        self.translation = None
        self.delete_pending = False
        self.attached = 0  # programs it is attached to


class Program:
    def __init__(self, name):
        self.name = name
        self.shaders = []
        self.bindings = {}  # attribute name -> index, for the next link
        self.linked = False
        self.log = ""
        self.validated = False
        self.delete_pending = False
        self.link = None  # a Linked, after a successful link


def _cut_log(message):
    """The driver's log in a moderngl error ("GLSL Linker failed ... ===\\n")."""
    parts = message.split("=\n", 1)
    text = parts[1] if len(parts) == 2 else message
    return text.strip() + "\n"


# -- linked programs and their variants -------------------------------------------
_BUILTIN_ATTRIBUTES = {"a_position": "gl_Vertex", "a_color": "gl_Color",
                       "a_normal": "gl_Normal", "a_texcoord": "gl_MultiTexCoord0"}
_BUILTIN_ATTRIBUTES.update({f"a_texcoord{i}": f"gl_MultiTexCoord{i}" for i in range(1, 8)})
_BUILTIN_ATTRIBUTES["a_fogcoord"] = "gl_FogCoord"
_BUILTIN_ATTRIBUTES["a_secondary"] = "gl_SecondaryColor"
_PACKED = {name for name, _ in ATTRIBUTES}


class Uniform:
    """A user uniform of a linked program: its type and locations."""

    __slots__ = ("name", "gl_type", "size", "location", "kind", "components", "shape")

    def __init__(self, name, gl_type, size, location):
        self.name, self.gl_type, self.size, self.location = name, gl_type, size, location
        self.shape = None  # a matrix's (columns, rows)
        if gl_type in _MATRIX_TYPES:
            self.kind, self.components = "m", _MATRIX_TYPES[gl_type] ** 2
            self.shape = (_MATRIX_TYPES[gl_type],) * 2
        elif gl_type in _NONSQUARE_TYPES:
            self.shape = _NONSQUARE_TYPES[gl_type]
            self.kind, self.components = "m", self.shape[0] * self.shape[1]
        elif gl_type in _FLOAT_TYPES:
            self.kind, self.components = "f", _FLOAT_TYPES[gl_type]
        elif gl_type in _INT_TYPES:
            self.kind, self.components = "i", _INT_TYPES[gl_type]
        elif gl_type in _BOOL_TYPES:
            self.kind, self.components = "b", _BOOL_TYPES[gl_type]
        elif gl_type in _SAMPLER_TYPES:
            self.kind, self.components = "s", 1
        else:  # (a type GL 2.1 does not have)
            self.kind, self.components = "m", 16


class Variant(ProgramBase):
    """One compiled form of a linked program, fed by the renderer as a
    program.Program is (attributes, locations, uniforms, set, vaos)."""

    def __init__(self, mgl, linked, key, vs, fs, gs=None):
        self.mgl = mgl.program(vertex_shader=vs, geometry_shader=gs, fragment_shader=fs)
        # The VAO caches of the sources are keyed by the program's key.
        self.key = ("glsl", id(linked), key)
        self.attributes = [(n, w) for n, w in ATTRIBUTES if n in self.mgl]
        self.locations = {n: self.mgl[n].location for n, _ in self.attributes}
        self.uniforms = {}
        self.builtins = []  # the ff_ state uniforms it uses, by name
        self.user = {}  # user uniform name -> moderngl uniform
        self.generic = {}  # user attribute name -> its location here
        for name in self.mgl:
            member = self.mgl[name]
            if not hasattr(member, "value") or type(member).__name__ == "Attribute":
                if type(member).__name__ == "Attribute" and name not in _PACKED:
                    self.generic[name] = member.location
                continue
            if name.startswith("u_"):
                self.uniforms[name.split("[")[0]] = (member, 4 * member.dimension
                                                     * member.array_length)
            elif name.startswith("ff_"):
                self.builtins.append(name)
            else:
                self.user[name] = member
        self.uploaded = {}
        self.written = {}
        self.vaos = {}
        self.user_serial = None
        self.state_for = None
        self.aliases = {}  # source column -> the attribute reading it (renderer.make_vao)
        self.program_point_size = False  # (see Linked._build)
        self.has_geometry = gs is not None  # (the unfilled pass: ProgramBase.relink)
        self.smooth_drawn = False

    def _relinked(self):
        self.user_serial = self.state_for = None

    def bind_generic(self, generic):
        """Let the generic attribute arrays (vertexdata's ``a_generic<i>``
        columns, ``a_position`` for index 0) feed the user's attributes,
        by the generic index each has (``generic``: name -> index)."""
        for name, index in generic.items():
            if name not in self.generic:
                continue
            column = "a_position" if index == 0 else f"a_generic{index}"
            if column == "a_position" and "a_position" in self.locations:
                continue  # (gl_Vertex already reads it)
            self.aliases[column] = name
            self.attributes.append((column, 4))



class Linked:
    """What a successful glLinkProgram made: the translations and the
    program's interface (user uniforms, attributes), and its variants."""

    def __init__(self, glsl, program, vs, fs):
        self.glsl = glsl
        self.vs, self.fs = vs, fs  # Translations (or None: the fixed-function stage)
        self.variants = {}
        base = self._build(None)  # raises on a link error
        self.variants[base.key[2]] = base
        self.uniforms = []  # Uniform, in location order
        self.by_location = {}  # location -> (Uniform, element)
        self.by_name = {}
        location = 0
        for name, member in base.user.items():
            size = member.array_length
            base_name = name[:-3] if name.endswith("[0]") else name
            u = Uniform(base_name, member.gl_type, size, location)
            self.uniforms.append(u)
            for e in range(size):
                self.by_location[location + e] = (u, e)
            self.by_name[base_name] = location
            if size > 1 or name.endswith("[0]"):
                for e in range(size):
                    self.by_name[f"{base_name}[{e}]"] = location + e
            location += size
        self.values = {loc: (0,) * u.components for loc, (u, _) in self.by_location.items()}
        self.values_serial = 0
        # Attributes: the user's, with their generic indices (bound, else
        # the lowest free ones; 0 is gl_Vertex's when the program reads it).
        self.attributes = []  # (name, gl_type, location)
        taken = {0} if "a_position" in base.locations else set()
        taken.update(v for k, v in program.bindings.items() if k in base.generic)
        generic = {}
        for name in base.generic:
            if name in program.bindings:
                generic[name] = program.bindings[name]
            else:
                loc = min(set(range(MAX_VERTEX_ATTRIBS)) - taken)
                taken.add(loc)
                generic[name] = loc
        self.generic = generic
        base.bind_generic(generic)
        self.active_attributes = []
        for name in base.mgl:
            member = base.mgl[name]
            if type(member).__name__ != "Attribute":
                continue
            if name in _BUILTIN_ATTRIBUTES:
                self.active_attributes.append((_BUILTIN_ATTRIBUTES[name], member.gl_type, -1))
            elif name in generic:
                self.active_attributes.append((name, member.gl_type, generic[name]))
        self.active_uniforms = []
        for name in base.mgl:
            member = base.mgl[name]
            if type(member).__name__ == "Attribute":
                continue
            if name.startswith("ff_"):
                self.active_uniforms.append(("gl_" + name[3:], member.gl_type,
                                             member.array_length))
            elif not name.startswith("u_"):
                self.active_uniforms.append((name, member.gl_type, member.array_length))

    def samplers(self):
        """unit -> target the program's sampler uniforms read (their
        glUniform1i values), cached until a uniform changes."""
        cached = self.__dict__.get("_samplers")
        if cached is not None and cached[0] == self.values_serial:
            return cached[1]
        out = {}
        for u in self.uniforms:
            if u.kind != "s":
                continue
            target = _SAMPLER_TARGETS.get(u.gl_type)
            for e in range(u.size):
                unit = int(self.values[u.location + e][0])
                if target is not None and 0 <= unit < 8:
                    out[unit] = target
        self._samplers = (self.values_serial, out)
        return out

    def variant_key(self, key):
        """What of the renderer's program key changes this program's code."""
        state = self.glsl.state
        if self.vs is None:
            return ("ff-vertex", key)
        two_side = bool(state.caps.get(GL_VERTEX_PROGRAM_TWO_SIDE))
        points = bool(key.points and not key.unfilled)
        color_sum = False
        if self.fs is None:
            # The fixed-function fragment stage sums the secondary color as
            # Mesa's texenv_doing_secondary_color() says: lit with the
            # separate specular color, or GL_COLOR_SUM (not because the
            # shader writes gl_FrontSecondaryColor: measured).
            lit = key.lighting
            color_sum = bool(lit is not None and lit.separate_specular) or bool(
                state.caps.get(GL_COLOR_SUM))
        psize = points and bool(state.caps.get(GL_VERTEX_PROGRAM_POINT_SIZE)) \
            and "gl_PointSize" in self.vs.used
        # (the enabled user clip planes: the epilogue clips, clip.py)
        # (the alpha test: llvmpipe tests a program's color output too, fragment.py)
        alpha = key.alpha_test or 0 if self.fs is None or self.fs.used & {
            "gl_FragColor", "gl_FragData"} else 0
        # (GL 1.x points stop at the scissor box: rasterization._point_scissor)
        scissor = (points or key.unfilled == GL_POINT) and "point_scissor" in (key.raster or ())
        return (int(key.flat), two_side, points, color_sum, int(key.unfilled), psize,
                key.clip_planes or 0, alpha, scissor)

    def variant(self, key):
        vkey = self.variant_key(key) if key is not None else None
        found = self.variants.get(vkey)
        if found is None:
            found = self.variants[vkey] = self._build(key)
            found.bind_generic(self.generic)
        return found

    def _build(self, key):
        from .program import FRAGMENT, make_key, stage_defines
        if key is None:
            key = make_key(False)
        vkey = self.variant_key(key)
        mgl = self.glsl.state.driver.mgl
        slots = self.glsl.state.driver.programs.matrix_slots
        gs_text = None
        if self.vs is None:
            vs_text, gs_text, _ = compose(key, slots)  # (the defines carry FF_TWO_SIDE)
            head = stage_defines(key)[FRAGMENT]
            # (the user's fragment shader reads its inputs as they come: no
            # divide by the line stipple's 1/w, rasterization.py)
            from .rasterization import MANUAL_PERSPECTIVE
            vs_text, head = vs_text.replace(MANUAL_PERSPECTIVE, ""), head.replace(
                MANUAL_PERSPECTIVE, "")
            gs_text = gs_text and gs_text.replace(MANUAL_PERSPECTIVE, "")
            fs_text = variant_source(self.fs, head, exact=False)
        else:
            flat, two_side, points, color_sum, unfilled, psize, clip_planes, alpha, scissor = vkey
            lines = [f"#define FF_CLIP_PLANES {clip_planes}"] if clip_planes else []
            if scissor:
                lines.append("#define FF_POINT_SCISSOR 1")
            if alpha:
                from .fragment import alpha_defines
                lines += alpha_defines(alpha)
            if flat:
                lines.append("#define FF_FLAT 1")
            if two_side:
                lines.append("#define FF_TWO_SIDE 1")
            if points:
                lines.append("#define FF_POINTS 1")
            head = "\n".join(lines)
            if psize:
                largest = self.glsl.state.point_size_range[1]
                head += f"\n#define FF_PROGRAM_POINT_SIZE 1\n#define FF_POINT_MAX {largest:.1f}"
            if unfilled:
                # glPolygonMode(GL_LINE / GL_POINT): the generated pass's
                # geometry stage outlines the polygons, the user's varyings
                # handed through it (_through_geometry).
                text, varyings = _through_geometry(self.vs)
                unfilled_head = head + ("\n#define FF_MODE_LINE 1\n#define FF_MODE_POINT 2\n"
                                        "#define FF_UNFILLED " + ("1" if unfilled == GL_LINE else "2"))
                vs_text = variant_source(Translation(GL_VERTEX_SHADER, text, self.vs.used, 0),
                                         unfilled_head, exact=True)
                gs_text = _geometry_source(varyings, unfilled_head + (
                    "" if unfilled == GL_LINE else "\n#define FF_POINTS 1"))
            else:
                vs_text = variant_source(self.vs, head, exact=points or clip_planes)
            if self.fs is None:
                if color_sum:
                    head += "\n#define FF_SEPARATE_SPECULAR 1"
                fs_text = ("#version 330 core\n#define FF_MATRIX_SLOTS 1\n" + head + "\n"
                           + resolve_includes("ff_fragment"))
            else:
                fs_text = variant_source(self.fs, head)
        variant = Variant(mgl, self, vkey, vs_text, fs_text, gs_text)
        # (core GL takes the sprite's size from gl_PointSize only when enabled)
        variant.program_point_size = bool(self.vs is not None and vkey[5])
        return variant

    def release(self):
        for v in self.variants.values():
            v.release()
        self.variants.clear()


# -- the state uniforms, as Mesa forms them ------------------------------------------
_f32 = np.float32


_DEFAULT_POSITION = (0.0, 0.0, 1.0, 0.0)


def _half_vector(position):
    """_HalfVector, as do_light forms it for GL_POSITION: normalize(
    normalize(position) + (0, 0, 1)), w 1.  A light whose position was never
    set holds zeros there (Mesa computes it only in glLight; fixedfunc takes
    the default position for one never set)."""
    if tuple(position) == _DEFAULT_POSITION:
        return (0.0, 0.0, 0.0, 0.0)
    p = matrix.normalize3fv(position)
    p = matrix.normalize3fv((p[0], p[1], _f32(p[2] + _f32(1.0))))
    return tuple(float(c) for c in p) + (1.0,)


def _pack(values):
    return np.asarray(values, np.float32).tobytes()


def _matrix_forms(prefix, m, inv):
    return {f"{prefix}": m, f"{prefix}Inverse": inv, f"{prefix}Transpose": matrix.transpose(m),
            f"{prefix}InverseTranspose": matrix.transpose(inv)}


def state_values(state, names, matrices=None, color_material=((), None)):
    """Bytes for each ff_ state uniform in ``names`` (moderngl's names:
    ``ff_LightSource[0].position``, ``ff_TextureMatrix``...).  ``matrices``:
    (modelview, projection, analysed projection, texture) snapshots taken at
    an immediate-mode batch's glBegin (renderer.matrix_slot), else the
    stacks' now.  ``color_material``: the (face, property) pairs
    GL_COLOR_MATERIAL tracks and the color Mesa has put there for this draw
    (prog_statevars.c reads ctx->Light.Material, which
    _mesa_update_color_material fills; see immediate.py's material_color)."""
    out = {}
    if matrices is None:
        matrices = (None, None, None, None)
    mv_at, p_at, pa_at, t_at = matrices
    wanted = {n.split("[")[0].split(".")[0] for n in names}
    mats = {}
    if wanted & {"ff_ModelViewMatrix", "ff_ModelViewMatrixInverse", "ff_ModelViewMatrixTranspose",
                 "ff_ModelViewMatrixInverseTranspose", "ff_NormalMatrix", "ff_NormalScale",
                 "ff_ModelViewProjectionMatrix", "ff_ModelViewProjectionMatrixInverse",
                 "ff_ModelViewProjectionMatrixTranspose",
                 "ff_ModelViewProjectionMatrixInverseTranspose"}:
        mv = mv_at or state.modelview.snapshot()
        mats.update(_matrix_forms("ff_ModelViewMatrix", list(mv), list(mv.inv)))
        inv = mv.inv
        mats["ff_NormalMatrix"] = [inv[0], inv[4], inv[8], inv[1], inv[5], inv[9],
                                   inv[2], inv[6], inv[10]]
        mats["ff_NormalScale"] = [_normal_scale(state, mv)]
        if any(w.startswith("ff_ModelViewProjection") for w in wanted):
            p = p_at or state.projection.snapshot(False)
            mvp = matrix.snapshot(list(matrix.mul_matrix(p, mv)))
            mats.update(_matrix_forms("ff_ModelViewProjectionMatrix", list(mvp), list(mvp.inv)))
    if any(w.startswith("ff_ProjectionMatrix") for w in wanted):
        p = pa_at or state.projection.snapshot(True)
        mats.update(_matrix_forms("ff_ProjectionMatrix", list(p), list(p.inv)))
    if any(w.startswith("ff_TextureMatrix") for w in wanted):
        # Every unit's (a texture matrix change draws the pending batch
        # first, so the stacks hold what its glBegin saw).
        forms = {}
        for stack in state.texture_stacks:
            t = stack.snapshot(True)
            for form, values in _matrix_forms("ff_TextureMatrix", list(t), list(t.inv)).items():
                forms.setdefault(form, []).extend(values)
        mats.update(forms)
    for name, values in mats.items():
        if name in wanted:
            out[name] = _pack(values)
    lt = state.lighting
    if "ff_LightSource" in wanted:
        for i, light in enumerate(lt.lights):
            fields = {
                "ambient": light.ambient, "diffuse": light.diffuse, "specular": light.specular,
                "position": light.position, "halfVector": _half_vector(light.position),
                "spotDirection": light.spot_direction, "spotExponent": (light.spot_exponent,),
                "spotCutoff": (light.spot_cutoff,),
                "spotCosCutoff": (matrix.cos_cutoff(light.spot_cutoff),),
                "constantAttenuation": light.attenuation[:1],
                "linearAttenuation": light.attenuation[1:2],
                "quadraticAttenuation": light.attenuation[2:3]}
            for field, values in fields.items():
                out[f"ff_LightSource[{i}].{field}"] = _pack(values)
    mats_ = lt.materials
    tracked, color = color_material
    for face, side in ((0, "Front"), (1, "Back")):
        props = list(mats_[face].props)
        for f, prop in tracked:
            if f == face:
                props[prop] = color
        em, am, di, sp, sh = (tuple(props[k]) for k in range(5))
        if f"ff_{side}Material" in wanted:
            for field, values in (("emission", em), ("ambient", am), ("diffuse", di),
                                  ("specular", sp), ("shininess", sh[:1])):
                out[f"ff_{side}Material.{field}"] = _pack(values)
        if f"ff_{side}LightModelProduct" in wanted:
            a = [_f32(c) for c in lt.model_ambient]
            scene = [float(_f32(_f32(a[k] * _f32(am[k])) + _f32(em[k]))) for k in range(3)]
            out[f"ff_{side}LightModelProduct.sceneColor"] = _pack(scene + [di[3]])
        if f"ff_{side}LightProduct" in wanted:
            for i, light in enumerate(lt.lights):
                for field, lc, mc in (("ambient", light.ambient, am),
                                      ("diffuse", light.diffuse, di),
                                      ("specular", light.specular, sp)):
                    values = [float(_f32(_f32(lc[k]) * _f32(mc[k]))) for k in range(3)] + [mc[3]]
                    out[f"ff_{side}LightProduct[{i}].{field}"] = _pack(values)
    if "ff_LightModel" in wanted:
        out["ff_LightModel.ambient"] = _pack(lt.model_ambient)
    if "ff_DepthRange" in wanted:
        n, f = (_f32(v) for v in state.depth_range)
        out.update({"ff_DepthRange.near": _pack([n]), "ff_DepthRange.far": _pack([f]),
                    "ff_DepthRange.diff": _pack([f - n])})
    if "ff_Point" in wanted:
        # fixedfunc has no glPointParameter: its values are GL's defaults.
        for field, value in (("size", state.point_size), ("sizeMin", 0.0),
                             ("sizeMax", state.point_size_range[1]), ("fadeThresholdSize", 1.0),
                             ("distanceConstantAttenuation", 1.0),
                             ("distanceLinearAttenuation", 0.0),
                             ("distanceQuadraticAttenuation", 0.0)):
            out[f"ff_Point.{field}"] = _pack([value])
    if "ff_Fog" in wanted:
        # glFog's values (fog.py), as prog_statevars.c's STATE_FOG_COLOR (clamped)
        # and STATE_FOG_PARAMS (scale 1.0f / (end - start), in GLfloat).
        fog = state.fog
        diff = float(np.float32(fog.end - fog.start))
        scale = float(np.float32(1.0 / diff)) if diff else math.copysign(math.inf, diff)
        out.update({"ff_Fog.color": _pack(fog.color), "ff_Fog.density": _pack([fog.density]),
                    "ff_Fog.start": _pack([fog.start]), "ff_Fog.end": _pack([fog.end]),
                    "ff_Fog.scale": _pack([scale])})
    zeros = bytes(4 * 4 * 8)
    if "ff_ClipPlane" in wanted:  # (EyeUserPlane: prog_statevars.c STATE_CLIPPLANE)
        out["ff_ClipPlane"] = _pack([c for plane in state.clip.eye for c in plane])
    units = state.textures.units
    if "ff_TextureEnvColor" in wanted:
        out["ff_TextureEnvColor"] = _pack([c for u in units for c in u.env_color])
    for j, name in enumerate("STRQ"):
        for kind, field in (("Eye", "eye_plane"), ("Object", "object_plane")):
            if f"ff_{kind}Plane{name}" in wanted:
                out[f"ff_{kind}Plane{name}"] = _pack([c for u in units
                                                       for c in getattr(u, field)[j]])
    return out


def _normal_scale(state, mv):
    """Mesa's _ModelViewInvScale: 1 / sqrtf(f) when it needs eye
    coordinates (lighting with a positional light or a local viewer), else
    sqrtf(f), f from the inverse's third row (update_modelview_scale)."""
    if not mv.flags & matrix._NOT_LENGTH_PRESERVING:
        return 1.0
    inv = mv.inv
    f = _f32(_f32(_f32(inv[2]) * _f32(inv[2])) + _f32(_f32(inv[6]) * _f32(inv[6])))
    f = _f32(f + _f32(_f32(inv[10]) * _f32(inv[10])))
    if f < _f32(1e-12):
        f = _f32(1.0)
    lt = state.lighting
    eye = state.caps[GL_LIGHTING] and (lt.local_viewer or any(
        state.caps[GL_LIGHT0 + i] and light.position[3] != 0.0
        for i, light in enumerate(lt.lights)))
    root = _f32(math.sqrt(float(f)))
    return float(_f32(1.0) / root) if eye else float(root)


# -- the GLSL state of a context -------------------------------------------------------
class GLSLState:
    """Shader and program objects, the current program, the generic
    vertex attributes; each method one GL call's semantics (Mesa's errors,
    checked before anything changes)."""

    def __init__(self, state):
        self.state = state
        self.objects = {}
        self.next_name = 1
        self.current = None  # the Program in use
        self.executable = None  # its Linked (kept when a relink fails)
        self.compiler = _Compiler(state.driver.get_proc_address)
        self.generic = [(0.0, 0.0, 0.0, 1.0)] * MAX_VERTEX_ATTRIBS

    # -- lookups ------------------------------------------------------------------
    def _lookup(self, name, cls):
        """The object ``name`` of class ``cls``: GL_INVALID_VALUE for no
        object, GL_INVALID_OPERATION for an object of the other kind."""
        obj = self.objects.get(int(name))
        if obj is None:
            return self.state.error(GL_INVALID_VALUE)
        if not isinstance(obj, cls):
            return self.state.error(GL_INVALID_OPERATION)
        return obj

    def _new_name(self):
        name = self.next_name
        self.next_name += 1
        return name

    # -- shaders ------------------------------------------------------------------
    def create_shader(self, kind):
        if kind not in (GL_VERTEX_SHADER, GL_FRAGMENT_SHADER):
            self.state.error(GL_INVALID_ENUM)
            return 0
        name = self._new_name()
        self.objects[name] = Shader(name, int(kind))
        return name

    def shader_source(self, name, text):
        sh = self._lookup(name, Shader)
        if sh is not None:
            sh.source = text

    def compile_shader(self, name):
        sh = self._lookup(name, Shader)
        if sh is None:
            return
        tr = translate(sh.source or "", sh.kind)
        defines = "#define FF_POINTS 1" if sh.kind == GL_VERTEX_SHADER else ""
        ok, log = self.compiler.compile(sh.kind, variant_source(tr, defines, exact=True))
        if ok and "main" not in tr.used and False:
            pass
        sh.compiled, sh.log = ok, log
        sh.translation = tr if ok else None

    def get_shader(self, name, pname):
        sh = self._lookup(name, Shader)
        if sh is None:
            return None
        if pname == GL_SHADER_TYPE:
            return sh.kind
        if pname == GL_DELETE_STATUS:
            return int(sh.delete_pending)
        if pname == GL_COMPILE_STATUS:
            return int(sh.compiled)
        if pname == GL_INFO_LOG_LENGTH:
            return len(sh.log.encode()) + 1 if sh.log else 0
        if pname == GL_SHADER_SOURCE_LENGTH:
            return len(sh.source.encode()) + 1 if sh.source else 0
        return self.state.error(GL_INVALID_ENUM)

    def shader_log(self, name):
        sh = self._lookup(name, Shader)
        return None if sh is None else sh.log

    def shader_text(self, name):
        sh = self._lookup(name, Shader)
        return None if sh is None else (sh.source or "")

    def delete_shader(self, name):
        if not name:
            return
        sh = self._lookup(name, Shader)
        if sh is None:
            return
        sh.delete_pending = True
        if not sh.attached:
            del self.objects[sh.name]

    def is_shader(self, name):
        return int(isinstance(self.objects.get(int(name)), Shader))

    # -- programs -----------------------------------------------------------------
    def create_program(self):
        name = self._new_name()
        self.objects[name] = Program(name)
        return name

    def attach(self, program, shader):
        p = self._lookup(program, Program)
        if p is None:
            return
        sh = self._lookup(shader, Shader)
        if sh is None:
            return
        if sh in p.shaders:
            return self.state.error(GL_INVALID_OPERATION)
        p.shaders.append(sh)
        sh.attached += 1

    def detach(self, program, shader):
        p = self._lookup(program, Program)
        if p is None:
            return
        sh = self._lookup(shader, Shader)
        if sh is None:
            return
        if sh not in p.shaders:
            return self.state.error(GL_INVALID_OPERATION)
        self._drop(p, sh)

    def _drop(self, p, sh):
        p.shaders.remove(sh)
        sh.attached -= 1
        if sh.delete_pending and not sh.attached:
            self.objects.pop(sh.name, None)

    def bind_attrib_location(self, program, index, name):
        p = self._lookup(program, Program)
        if p is None:
            return
        if not 0 <= index < MAX_VERTEX_ATTRIBS:
            return self.state.error(GL_INVALID_VALUE)
        if name.startswith("gl_"):
            return self.state.error(GL_INVALID_OPERATION)
        p.bindings[name] = int(index)

    def link(self, program):
        p = self._lookup(program, Program)
        if p is None:
            return
        if p is self.current:
            self.state._touch()
        p.validated = False
        stages = {GL_VERTEX_SHADER: [], GL_FRAGMENT_SHADER: []}
        for sh in p.shaders:
            stages[sh.kind].append(sh)
        log = ""
        if any(not sh.compiled for sh in p.shaders):
            log = "error: linking with uncompiled/unsuccessfully compiled shader\n"
        elif not p.shaders:
            p.linked, p.log, p.link = True, "", None  # (the compatibility profile links it)
            return self._linked(p)
        else:
            # Several shader objects of a stage link as one (GL 2.1 section
            # 2.15.2): exactly one of them has main (Mesa's link_intrastage_shaders).
            for kind, shaders in stages.items():
                mains = sum("main" in sh.translation.used for sh in shaders)
                if mains > 1:
                    log = "error: function `main' is multiply defined\n"
                elif shaders and not mains:
                    name = "vertex" if kind == GL_VERTEX_SHADER else "fragment"
                    log = f"error: {name} shader lacks `main'\n"
                if log:
                    break
        if not log:
            vs, fs = (merge([sh.translation for sh in stages[kind]]) if stages[kind] else None
                      for kind in (GL_VERTEX_SHADER, GL_FRAGMENT_SHADER))
            try:
                linked = Linked(self, p, vs, fs)
            except Exception as exc:  # moderngl's Error: the driver's log
                log = _cut_log(str(exc))
            else:
                if p.link is not None and p.link is not self.executable:
                    p.link.release()
                p.linked, p.log, p.link = True, "", linked
                return self._linked(p)
        p.linked, p.log = False, log
        if p.link is not None and p.link is not self.executable:
            p.link.release()
        p.link = None

    def _linked(self, p):
        if p is self.current:
            self._set_executable(p.link)

    def validate(self, program):
        p = self._lookup(program, Program)
        if p is not None:
            p.validated = p.linked
            if not p.linked:
                p.log = p.log or "error: program not linked\n"

    def use(self, program):
        if not program:
            if self.current is not None:
                self.state._touch()
                old, self.current = self.current, None
                self._set_executable(None)
                self._maybe_delete(old)
            return
        p = self._lookup(program, Program)
        if p is None:
            return
        if not p.linked:
            return self.state.error(GL_INVALID_OPERATION)
        if p is self.current and self.executable is p.link:
            return
        self.state._touch()
        old, self.current = self.current, p
        self._set_executable(p.link)
        if old is not None and old is not p:
            self._maybe_delete(old)

    def _set_executable(self, link):
        self.executable = link
        self.state.driver.use_program(self if self.current is not None else None)

    def _program_point_size(self, on):
        self.state.driver.program_point_size(on)

    def _maybe_delete(self, p):
        if p.delete_pending and p is not self.current:
            for sh in list(p.shaders):
                self._drop(p, sh)
            self.objects.pop(p.name, None)
            if p.link is not None:
                p.link.release()

    def delete_program(self, name):
        if not name:
            return
        p = self._lookup(name, Program)
        if p is None:
            return
        p.delete_pending = True
        self._maybe_delete(p)

    def is_program(self, name):
        return int(isinstance(self.objects.get(int(name)), Program))

    def attached(self, program):
        p = self._lookup(program, Program)
        return None if p is None else [sh.name for sh in p.shaders]

    def get_program(self, name, pname):
        p = self._lookup(name, Program)
        if p is None:
            return None
        link = p.link
        if pname == GL_DELETE_STATUS:
            return int(p.delete_pending)
        if pname == GL_LINK_STATUS:
            return int(p.linked)
        if pname == GL_VALIDATE_STATUS:
            return int(p.validated)
        if pname == GL_INFO_LOG_LENGTH:
            return len(p.log.encode()) + 1 if p.log else 0
        if pname == GL_ATTACHED_SHADERS:
            return len(p.shaders)
        if pname == GL_ACTIVE_UNIFORMS:
            return len(link.active_uniforms) if link else 0
        if pname == GL_ACTIVE_ATTRIBUTES:
            return len(link.active_attributes) if link else 0
        if pname == GL_ACTIVE_UNIFORM_MAX_LENGTH:
            names = [_active_name(n, s) for n, _, s in link.active_uniforms] if link else []
            return max((len(n) + 1 for n in names), default=0)
        if pname == GL_ACTIVE_ATTRIBUTE_MAX_LENGTH:
            names = [n for n, _, _ in link.active_attributes] if link else []
            return max((len(n) + 1 for n in names), default=0)
        return self.state.error(GL_INVALID_ENUM)

    def program_log(self, name):
        p = self._lookup(name, Program)
        return None if p is None else p.log

    def _linked_program(self, name):
        p = self._lookup(name, Program)
        if p is None:
            return None
        if not p.linked:
            return self.state.error(GL_INVALID_OPERATION)
        return p

    def uniform_location(self, program, name):
        p = self._linked_program(program)
        if p is None:
            return -1
        if p.link is None or name.startswith("gl_"):
            return -1
        return p.link.by_name.get(name, -1)

    def attrib_location(self, program, name):
        p = self._linked_program(program)
        if p is None:
            return -1
        if p.link is None or name.startswith("gl_"):
            return -1
        return p.link.generic.get(name, -1)

    def active_uniform(self, program, index):
        p = self._lookup(program, Program)
        if p is None:
            return None
        entries = p.link.active_uniforms if p.link else []
        if not 0 <= index < len(entries):
            return self.state.error(GL_INVALID_VALUE)
        name, gl_type, size = entries[index]
        return _active_name(name, size), size, gl_type

    def active_attrib(self, program, index):
        p = self._lookup(program, Program)
        if p is None:
            return None
        entries = p.link.active_attributes if p.link else []
        if not 0 <= index < len(entries):
            return self.state.error(GL_INVALID_VALUE)
        name, gl_type, _ = entries[index]
        return name, 1, gl_type

    # -- uniforms -----------------------------------------------------------------
    def _target(self, location, count):
        """(linked, Uniform, element) for a glUniform*, or None (an error,
        or location -1)."""
        if count < 0:
            return self.state.error(GL_INVALID_VALUE)
        if self.current is None:
            return self.state.error(GL_INVALID_OPERATION)
        if location == -1:
            return None
        link = self.executable
        entry = link.by_location.get(location) if link is not None else None
        if entry is None:
            return self.state.error(GL_INVALID_OPERATION)
        u, element = entry
        if count > 1 and u.size == 1:
            return self.state.error(GL_INVALID_OPERATION)
        return link, u, element

    def uniform(self, location, kind, components, count, values):
        """glUniform{1,2,3,4}{f,i}[v]: ``values`` flat, ``count`` elements."""
        target = self._target(location, count)
        if target is None:
            return
        link, u, element = target
        if u.kind == "m" or u.components != components:
            return self.state.error(GL_INVALID_OPERATION)
        if u.kind == "s":
            if kind != "i" or components != 1:
                return self.state.error(GL_INVALID_OPERATION)
        elif u.kind == "f" and kind != "f" or u.kind == "i" and kind != "i":
            return self.state.error(GL_INVALID_OPERATION)
        self._store(link, u, element, count, components, values, kind)

    def uniform_matrix(self, location, n, count, transpose, values):
        """glUniformMatrix{2,3,4}fv (``n``) and {2x3,...}fv (``n`` = (columns, rows))."""
        target = self._target(location, count)
        if target is None:
            return
        link, u, element = target
        cols, rows = (n, n) if isinstance(n, int) else n
        size = cols * rows
        if u.kind != "m" or u.shape != (cols, rows):
            return self.state.error(GL_INVALID_OPERATION)
        if transpose:  # (each matrix given row by row)
            values = [values[k * size + r * cols + c] for k in range(len(values) // size)
                      for c in range(cols) for r in range(rows)]
        self._store(link, u, element, count, size, values, "f")

    def _store(self, link, u, element, count, components, values, kind):
        if self.current is not None and link is self.executable:
            self.state._touch()
        count = min(count, u.size - element)
        for k in range(count):
            chunk = values[k * components:(k + 1) * components]
            if u.kind == "b":
                chunk = tuple(1 if v else 0 for v in chunk)
            elif u.kind in ("i", "s"):
                chunk = tuple(int(v) for v in chunk)
            else:
                chunk = tuple(float(np.float32(v)) for v in chunk)
            link.values[u.location + element + k] = chunk
        link.values_serial += 1

    def get_uniform(self, program, location):
        p = self._linked_program(program)
        if p is None:
            return None
        entry = p.link.by_location.get(location) if p.link else None
        if entry is None:
            return self.state.error(GL_INVALID_OPERATION)
        u, element = entry
        return u, p.link.values[location]

    # -- generic attributes ---------------------------------------------------------
    def vertex_attrib(self, index, values):
        if not 0 <= index < MAX_VERTEX_ATTRIBS:
            return self.state.error(GL_INVALID_VALUE)
        with np.errstate(over="ignore"):  # (past FLT_MAX: an infinity, as C's cast)
            v = tuple(float(np.float32(x)) for x in values) + (0.0, 0.0, 0.0, 1.0)[len(values):]
        asm = self.state.asm
        if asm.mode is not None:  # between glBegin and glEnd: per vertex
            asm.generic(index, v, self.generic[index])
            self.generic[index] = v
        elif self.generic[index] != v:
            self.state._touch()
            self.generic[index] = v

    # -- drawing --------------------------------------------------------------------
    def variant(self, key):
        """The program the renderer draws with for its key ``key``."""
        link = self.executable
        if link is None:  # a linked program with no shaders: fixed function
            return self.state.driver.programs.get(key)
        return link.variant(key)

    def upload(self, program, renderer):
        """The user and state uniforms and the generic attribute values the
        variant ``program`` reads."""
        link = self.executable
        if link is None or not isinstance(program, Variant):
            return
        state = self.state
        if program.user_serial != link.values_serial:
            for u in link.uniforms:
                member = program.user.get(u.name) or program.user.get(u.name + "[0]")
                if member is None:
                    continue
                values = [v for e in range(u.size) for v in link.values[u.location + e]]
                n = min(member.array_length, u.size) * u.components
                code = "f" if u.kind in ("f", "m") else "i"
                member.write(struct.pack(f"{n}{code}", *values[:n]))
            program.user_serial = link.values_serial
        if program.builtins:
            lt = state.lighting
            # An immediate-mode batch is drawn with the matrices of its
            # glBegin (the stacks may have moved on since: the next glBegin
            # is what drew it); arrays and lists with the stacks' now.
            batch = renderer._slots_serial[0] == "batch"
            # GL_COLOR_MATERIAL: the tracked properties hold the color of
            # Mesa's last copy of the current values before this draw (a
            # glColor bumps no serial: the color is in the key).
            tracked = lt.tracked() if state.asm.color_set_since_freeze else ()
            color = None
            if tracked:
                color = renderer.material_color or state.asm.material_color
                color = tuple(float(_f32(c)) for c in color)
            key = (renderer._slots_serial if batch else
                   (state.modelview.serial, state.projection.serial),
                   tuple(t.serial for t in state.texture_stacks), state.textures.serial,
                   lt.serial, lt.material_serial, state.depth_range, state.point_size,
                   state.caps[GL_LIGHTING], tracked, color, state.clip.eye_serial)
            if program.state_for != key:
                values = state_values(state, program.builtins,
                                      renderer.user_matrices if batch else None,
                                      (tracked, color))
                for name in program.builtins:
                    data = values.get(name)
                    if data is not None:
                        member = program.mgl[name]
                        size = 4 * member.dimension * member.array_length
                        member.write(data[:size])
                program.state_for = key
        program.set("u_frame_height", renderer.frame_height,
                    struct.pack("f", renderer.frame_height))
        self._program_point_size(program.program_point_size)
        samplers = link.samplers()
        if samplers:
            # Each sampler reads its unit's bound texture of the sampler's
            # target (enabled or not, GL 2.1 section 2.15.4).
            state.textures.bind_for_program(samplers)
        for name, location in program.generic.items():
            index = link.generic.get(name)
            if index is not None:
                renderer.raw.glVertexAttrib4f(location, *self.generic[index])

    def release(self):
        for obj in self.objects.values():
            if isinstance(obj, Program) and obj.link is not None:
                obj.link.release()


def _active_name(name, size):
    return name + "[0]" if size > 1 else name


def glsl_state(state):
    """The context's GLSLState, made on first use."""
    g = state.__dict__.get("glsl")
    if g is None:
        g = state.__dict__["glsl"] = GLSLState(state)
    return g


# -- the gl functions ------------------------------------------------------------------
# Commands GL executes at once (not compiled into display lists, section
# 5.4) go to the context's GLSLState; glUseProgram and glUniform* are
# compiled into a list being made.  Between glBegin and glEnd all of them
# are GL_INVALID_OPERATION.
def _now():
    state = _gl._ctx.state
    if state.asm.mode is not None:
        state.error(GL_INVALID_OPERATION)
        return None
    return glsl_state(state)


def _listed(method, *args):
    s = _gl._s
    if isinstance(s, _ListRecorder):
        return s.compile_glsl(method, args)
    run_listed(_gl._ctx.state, method, args)


def run_listed(state, method, args):
    """A glUseProgram / glUniform*, called or run from a display list."""
    if state.asm.mode is not None and method != "vertex_attrib":
        return state.error(GL_INVALID_OPERATION)
    getattr(glsl_state(state), method)(*args)


def _text(value):
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    return str(value)


def _name_arg(name):
    if not name:
        raise ValueError("""Non-null name required""")
    name = _text(name)
    return name[:-1] if name.endswith("\0") else name


def _int(value):
    return np.int32(value)


def glCreateShader(shaderType):
    g = _now()
    return 0 if g is None else g.create_shader(shaderType)


def glShaderSource(shaderObj, string):
    """PyOpenGL's form: a str, bytes, or a sequence of them (joined)."""
    if isinstance(string, (str, bytes)):
        string = [string]
    text = "".join(_text(s) for s in string)
    g = _now()
    if g is not None:
        g.shader_source(shaderObj, text)


def glCompileShader(shader):
    g = _now()
    if g is not None:
        g.compile_shader(shader)


def _iv_result(value, params):
    """What PyOpenGL's glGetShaderiv/glGetProgramiv return: ``params``
    filled when given, else a numpy int32 (its array starts at 1, which is
    what an error leaves)."""
    if params is not None:
        if value is not None:
            _fill(params, value)
        return params
    out = np.ones(1, np.int32)
    if value is not None:
        out[0] = value
    return out[0]


def glGetShaderiv(shader, pname, status=None):
    g = _now()
    return _iv_result(None if g is None else g.get_shader(shader, pname), status)


def _log(value):
    if not value:
        return ""
    return value.encode()


def glGetShaderInfoLog(obj):
    g = _now()
    return _log(None if g is None else g.shader_log(obj))


def glGetShaderSource(obj):
    g = _now()
    return _log(None if g is None else g.shader_text(obj))


def glCreateProgram():
    g = _now()
    return 0 if g is None else g.create_program()


def glAttachShader(program, shader):
    g = _now()
    if g is not None:
        g.attach(program, shader)


def glDetachShader(program, shader):
    g = _now()
    if g is not None:
        g.detach(program, shader)


def glBindAttribLocation(program, index, name):
    g = _now()
    if g is not None:
        g.bind_attrib_location(program, index, _text(name).rstrip("\0"))


def glLinkProgram(program):
    g = _now()
    if g is not None:
        g.link(program)


def glValidateProgram(program):
    g = _now()
    if g is not None:
        g.validate(program)


def glGetProgramiv(program, pname, params=None):
    g = _now()
    return _iv_result(None if g is None else g.get_program(program, pname), params)


def glGetProgramInfoLog(obj):
    g = _now()
    return _log(None if g is None else g.program_log(obj))


def glUseProgram(program):
    _listed("use", int(program))


def glDeleteShader(shader):
    g = _now()
    if g is not None:
        g.delete_shader(shader)


def glDeleteProgram(program):
    g = _now()
    if g is not None:
        g.delete_program(program)


def glIsShader(shader):
    g = _now()
    return 0 if g is None else g.is_shader(shader)


def glIsProgram(program):
    g = _now()
    return 0 if g is None else g.is_program(program)


def glGetAttachedShaders(obj):
    g = _now()
    names = None if g is None else g.attached(obj)
    return np.array(names or [], np.uint32)


def glGetUniformLocation(program, name):
    name = _name_arg(name)
    g = _now()
    return -1 if g is None else int(g.uniform_location(program, name))


def glGetAttribLocation(program, name):
    name = _name_arg(name)
    g = _now()
    return -1 if g is None else int(g.attrib_location(program, name))


def glGetActiveUniform(program, index, bufSize=None):
    g = _now()
    if g is None:
        return None
    count = g.get_program(program, GL_ACTIVE_UNIFORMS)
    if count is None:
        return None
    if not 0 <= index < count:
        raise IndexError('Index %s out of range 0 to %i' % (index, count - 1))
    name, size, gl_type = g.active_uniform(program, index)
    return name.encode(), np.int32(size), np.uint32(gl_type)


def glGetActiveAttrib(program, index, bufSize=None):
    g = _now()
    result = None if g is None else g.active_attrib(program, index)
    if result is None:
        return None
    name, size, gl_type = result
    return name.encode(), np.int32(size), np.uint32(gl_type)


def _fill(params, value):
    np.asarray(params).reshape(-1)[: np.size(value)] = np.ravel(value)


def glGetUniformfv(program, location, params):
    g = _now()
    found = None if g is None else g.get_uniform(program, location)
    if found is not None:
        _fill(params, np.array(found[1], np.float32))


def glGetUniformiv(program, location, params):
    g = _now()
    found = None if g is None else g.get_uniform(program, location)
    if found is not None:
        values = found[1]
        if found[0].kind in ("f", "m"):
            values = [int(round(v)) for v in values]
        _fill(params, np.array(values, np.int32))


def _uniform_scalar(kind, n):
    def uniform(location, *values):
        if len(values) != n:
            raise TypeError(f"this function takes {n + 1} arguments ({len(values) + 1} given)")
        conv = float if kind == "f" else int
        _listed("uniform", int(location), kind, n, 1, tuple(conv(v) for v in values))
    return uniform


def _uniform_vector(kind, n):
    def uniform(location, count, value):
        dtype = np.float32 if kind == "f" else np.int32
        flat = np.asarray(value, dtype).reshape(-1)
        count = int(count)
        need = max(count, 0) * n
        _listed("uniform", int(location), kind, n, count, tuple(flat[:need].tolist()))
    return uniform


def _uniform_matrix(n):
    size = n * n if isinstance(n, int) else n[0] * n[1]

    def uniform(location, count, transpose, value):
        flat = np.asarray(value, np.float32).reshape(-1)
        count = int(count)
        _listed("uniform_matrix", int(location), n, count, bool(transpose),
                tuple(flat[:max(count, 0) * size].tolist()))
    return uniform


for _n in (1, 2, 3, 4):
    for _k in ("f", "i"):
        _f = _uniform_scalar(_k, _n)
        _f.__name__ = _f.__qualname__ = f"glUniform{_n}{_k}"
        globals()[_f.__name__] = _f
        _f = _uniform_vector(_k, _n)
        _f.__name__ = _f.__qualname__ = f"glUniform{_n}{_k}v"
        globals()[_f.__name__] = _f
for _n in (2, 3, 4):
    _f = _uniform_matrix(_n)
    _f.__name__ = _f.__qualname__ = f"glUniformMatrix{_n}fv"
    globals()[_f.__name__] = _f
for _n in _NONSQUARE_TYPES.values():  # (GL 2.1's glUniformMatrix2x3fv...)
    _f = _uniform_matrix(_n)
    _f.__name__ = _f.__qualname__ = f"glUniformMatrix{_n[0]}x{_n[1]}fv"
    globals()[_f.__name__] = _f
del _n, _k, _f


def _vertex_attrib(index, values):
    """A generic attribute's current value; attribute 0 is gl_Vertex (it
    issues a vertex, as glVertex4f: GL 2.1 section 2.7)."""
    if int(index) == 0:
        v = tuple(values) + (0.0, 0.0, 0.0, 1.0)[len(values):]
        return _gl.glVertex4f(*v)
    g = _gl._ctx.state
    if isinstance(_gl._s, _ListRecorder):
        return _gl._s.vertex_attrib(int(index), tuple(values))
    glsl_state(g).vertex_attrib(int(index), tuple(values))


def _attrib_scalar(n, convert):
    def attrib(index, *values):
        if len(values) != n:
            raise TypeError(f"this function takes {n + 1} arguments ({len(values) + 1} given)")
        _vertex_attrib(index, [convert(v) for v in values])
    return attrib


def _attrib_vector(n, convert, dtype):
    def attrib(index, v):
        flat = np.asarray(v, dtype).reshape(-1)
        if len(flat) != n:
            raise ValueError(f"expected {n} values, got {len(flat)}")
        _vertex_attrib(index, [convert(x) for x in flat.tolist()])
    return attrib


def _normalized(bits, signed):
    top = (1 << (bits - 1)) - 1 if signed else (1 << bits) - 1
    if signed:  # GL 2.1's (2c + 1) / (2^b - 1)
        return lambda c: (2.0 * int(c) + 1.0) / (2.0 * top + 1.0)
    return lambda c: int(c) / top


for _n in (1, 2, 3, 4):
    for _t, _dtype in (("f", np.float32), ("d", np.float64), ("s", np.int16)):
        _f = _attrib_scalar(_n, float)
        _f.__name__ = _f.__qualname__ = f"glVertexAttrib{_n}{_t}"
        globals()[_f.__name__] = _f
        _f = _attrib_vector(_n, float, _dtype)
        _f.__name__ = _f.__qualname__ = f"glVertexAttrib{_n}{_t}v"
        globals()[_f.__name__] = _f
for _t, _dtype in (("b", np.int8), ("i", np.int32), ("ub", np.uint8), ("us", np.uint16),
                   ("ui", np.uint32)):
    _f = _attrib_vector(4, float, _dtype)
    _f.__name__ = _f.__qualname__ = f"glVertexAttrib4{_t}v"
    globals()[_f.__name__] = _f
for _t, _dtype, _bits, _signed in (("b", np.int8, 8, True), ("s", np.int16, 16, True),
                                   ("i", np.int32, 32, True), ("ub", np.uint8, 8, False),
                                   ("us", np.uint16, 16, False), ("ui", np.uint32, 32, False)):
    _f = _attrib_vector(4, _normalized(_bits, _signed), _dtype)
    _f.__name__ = _f.__qualname__ = f"glVertexAttrib4N{_t}v"
    globals()[_f.__name__] = _f
_f = _attrib_scalar(4, _normalized(8, False))
_f.__name__ = _f.__qualname__ = "glVertexAttrib4Nub"
globals()["glVertexAttrib4Nub"] = _f
del _n, _t, _dtype, _f, _bits, _signed


# -- generic attribute arrays (arrays.py holds them) -------------------------------------
# Client state: executed at once, never compiled (GL 2.1 section 5.4);
# between glBegin and glEnd GL_INVALID_OPERATION.
_ARRAY_PNAMES = {GL_VERTEX_ATTRIB_ARRAY_ENABLED: "enabled", GL_VERTEX_ATTRIB_ARRAY_SIZE: "size",
                 GL_VERTEX_ATTRIB_ARRAY_STRIDE: "stride", GL_VERTEX_ATTRIB_ARRAY_TYPE: "type",
                 GL_VERTEX_ATTRIB_ARRAY_NORMALIZED: "normalized",
                 GL_VERTEX_ATTRIB_ARRAY_INTEGER: "integer",
                 GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING: "buffer",
                 GL_VERTEX_ATTRIB_ARRAY_DIVISOR: "divisor", GL_VERTEX_ATTRIB_BINDING: "binding",
                 GL_VERTEX_ATTRIB_RELATIVE_OFFSET: "offset", GL_VERTEX_ATTRIB_ARRAY_LONG: "long"}


def _client():
    state = _gl._ctx.state
    if state.asm.mode is not None:
        state.error(GL_INVALID_OPERATION)
        return None
    return state.client


def glVertexAttribPointer(index, size, type, normalized, stride, pointer):
    """A generic attribute array (PyOpenGL returns None; the array is kept)."""
    from .arrays import DTYPES
    if int(type) not in DTYPES and not isinstance(pointer, (bytes, bytearray, memoryview)):
        raise KeyError(type)  # (PyOpenGL's: no array type for it)
    client = _client()
    if client is not None:
        client.set_generic_pointer(int(index), int(size), int(type), bool(normalized),
                                   int(stride), pointer)


def glEnableVertexAttribArray(index):
    client = _client()
    if client is not None:
        client.enable_generic(int(index), True)


def glDisableVertexAttribArray(index):
    client = _client()
    if client is not None:
        client.enable_generic(int(index), False)


def _vertex_attrib_values(index, pname):
    """The four values glGetVertexAttrib*v writes (PyOpenGL returns four), or
    None after recording Mesa's error (get_vertex_array_attrib)."""
    state = _gl._ctx.state
    client = _client()
    if client is None:
        return None
    index, pname = int(index), int(pname)
    if not 0 <= index < MAX_VERTEX_ATTRIBS:
        return state.error(GL_INVALID_VALUE)
    if pname == GL_CURRENT_VERTEX_ATTRIB:  # attribute 0 is gl_Vertex's
        if index == 0:
            return state.error(GL_INVALID_OPERATION)
        return glsl_state(state).generic[index]
    what = _ARRAY_PNAMES.get(pname)
    if what is None:
        return state.error(GL_INVALID_ENUM)
    a = client.generic[index]
    value = {"enabled": index in client.generic_on, "size": GL_BGRA if a.bgra else a.size,
             "stride": a.stride, "type": a.type, "normalized": a.normalized,
             "binding": index, "buffer": 0 if a.buffer is None else a.buffer.name}.get(what, 0)
    return (int(value), 0, 0, 0)


def _get_vertex_attrib(dtype, convert):
    def get(index, pname, params=None):
        values = _vertex_attrib_values(index, pname)
        out = np.zeros(4, dtype)
        if values is not None:
            out[:] = [convert(v) for v in values]
        if params is not None:
            _fill(params, out)
            return params
        return out
    return get


glGetVertexAttribiv = _get_vertex_attrib(np.int32, int)  # (float values truncated, as Mesa)
glGetVertexAttribfv = _get_vertex_attrib(np.float32, float)
glGetVertexAttribdv = _get_vertex_attrib(np.float64, float)
for _f, _n in ((glGetVertexAttribiv, "glGetVertexAttribiv"),
               (glGetVertexAttribfv, "glGetVertexAttribfv"),
               (glGetVertexAttribdv, "glGetVertexAttribdv")):
    _f.__name__ = _f.__qualname__ = _n
del _f, _n


def glGetVertexAttribPointerv(index, pname, pointer=None):
    """The address of the array kept for ``index`` (0 when none), as
    PyOpenGL's numpy.uint64."""
    state = _gl._ctx.state
    client = _client()
    if client is None:
        return np.uint64(0)
    if not 0 <= int(index) < MAX_VERTEX_ATTRIBS:
        state.error(GL_INVALID_VALUE)
        return np.uint64(0)
    if int(pname) != GL_VERTEX_ATTRIB_ARRAY_POINTER:
        state.error(GL_INVALID_ENUM)
        return np.uint64(0)
    a = client.generic[int(index)]
    if a.buffer is not None:  # (an offset into its buffer)
        return np.uint64(a.offset)
    return np.uint64(0 if a.data is None else a.data.ctypes.data)


# -- ARB_shader_objects (GL 2.0's functions under their extension names) ----------------
def _object_kind(obj):
    g = glsl_state(_gl._ctx.state)
    return g, g.objects.get(int(obj))


def glGetObjectParameterivARB(obj, pname, params=None):
    """glGetShaderiv or glGetProgramiv by the object's kind, plus
    GL_OBJECT_TYPE_ARB."""
    g, o = _object_kind(obj)
    if pname == GL_OBJECT_TYPE_ARB and o is not None:
        value = GL_SHADER_OBJECT_ARB if isinstance(o, Shader) else GL_PROGRAM_OBJECT_ARB
        out = np.array([value], np.int32)
        if params is not None:
            _fill(params, out)
            return params
        return out[0]
    if isinstance(o, Program):
        return glGetProgramiv(obj, pname, params)
    return glGetShaderiv(obj, pname, params)


def glGetInfoLogARB(obj):
    g, o = _object_kind(obj)
    if isinstance(o, Program):
        return glGetProgramInfoLog(obj)
    return glGetShaderInfoLog(obj)


def glDeleteObjectARB(obj):
    g, o = _object_kind(obj)
    if isinstance(o, Program):
        return glDeleteProgram(obj)
    return glDeleteShader(obj)


def glGetAttachedObjectsARB(obj):
    return glGetAttachedShaders(obj)


_ARB = {"glCreateShaderObjectARB": "glCreateShader", "glShaderSourceARB": "glShaderSource",
        "glCompileShaderARB": "glCompileShader", "glCreateProgramObjectARB": "glCreateProgram",
        "glAttachObjectARB": "glAttachShader", "glDetachObjectARB": "glDetachShader",
        "glLinkProgramARB": "glLinkProgram", "glValidateProgramARB": "glValidateProgram",
        "glUseProgramObjectARB": "glUseProgram", "glGetUniformLocationARB": "glGetUniformLocation",
        "glGetActiveUniformARB": "glGetActiveUniform", "glGetShaderSourceARB": "glGetShaderSource",
        "glGetUniformfvARB": "glGetUniformfv", "glGetUniformivARB": "glGetUniformiv",
        "glBindAttribLocationARB": "glBindAttribLocation",
        "glGetAttribLocationARB": "glGetAttribLocation",
        "glGetActiveAttribARB": "glGetActiveAttrib"}
_ARB.update({f"glUniform{n}{t}{v}ARB": f"glUniform{n}{t}{v}" for n in (1, 2, 3, 4)
             for t in "fi" for v in ("", "v")})
_ARB.update({f"glUniformMatrix{n}fvARB": f"glUniformMatrix{n}fv" for n in (2, 3, 4)})
# ARB_vertex_program / ARB_vertex_shader's names (OpenGL.GL.ARB.vertex_shader).
_ARB.update({n + "ARB": n for n in list(globals()) if n.startswith("glVertexAttrib")
             or n in ("glEnableVertexAttribArray", "glDisableVertexAttribArray",
                      "glGetVertexAttribiv", "glGetVertexAttribfv", "glGetVertexAttribdv",
                      "glGetVertexAttribPointerv")})
for _arb, _core in _ARB.items():
    _f = globals()[_core]
    _clone = type(_f)(_f.__code__.replace(co_name=_arb), _f.__globals__, _arb, _f.__defaults__,
                      _f.__closure__)
    _clone.__qualname__ = _arb
    globals()[_arb] = _clone
del _arb, _core, _f, _clone


# ARB_shader_objects' own enums (the GL 2.0 values under their ARB names), from
# constants' internal table.
from .constants import INTERNAL_CONSTANTS as _INTERNAL  # noqa: E402

ARB_CONSTANTS = {name: _INTERNAL[name] for name in (
    "GL_PROGRAM_OBJECT_ARB", "GL_SHADER_OBJECT_ARB", "GL_OBJECT_TYPE_ARB", "GL_OBJECT_SUBTYPE_ARB",
    "GL_OBJECT_DELETE_STATUS_ARB", "GL_OBJECT_COMPILE_STATUS_ARB", "GL_OBJECT_LINK_STATUS_ARB",
    "GL_OBJECT_VALIDATE_STATUS_ARB", "GL_OBJECT_INFO_LOG_LENGTH_ARB",
    "GL_OBJECT_ATTACHED_OBJECTS_ARB", "GL_OBJECT_ACTIVE_UNIFORMS_ARB",
    "GL_OBJECT_ACTIVE_UNIFORM_MAX_LENGTH_ARB", "GL_OBJECT_SHADER_SOURCE_LENGTH_ARB",
    "GL_VERTEX_SHADER_ARB", "GL_FRAGMENT_SHADER_ARB")}
globals().update(ARB_CONSTANTS)


# -- OpenGL.GL.shaders: PyOpenGL 4.0.0's helpers ---------------------------------------
class ShaderCompilationError(RuntimeError):
    """Raised when a shader compilation fails"""


class ShaderValidationError(RuntimeError):
    """Raised when a program fails to validate"""


class ShaderLinkError(RuntimeError):
    """Raised when a shader link fails"""


class ShaderProgram(int):
    """Integer sub-class with context-manager operation (PyOpenGL's)."""

    validated = False
    validation_deferred = False

    def __enter__(self):
        _gl.glUseProgram(self)
        return self

    def __exit__(self, typ, val, tb):
        _gl.glUseProgram(0)

    def check_validate(self, when_meaningful=False):
        if when_meaningful and _distinct_sampler_targets(self) > 1:
            self.validation_deferred = True
            return self
        _gl.glValidateProgram(self)
        validation = int(_gl.glGetProgramiv(self, GL_VALIDATE_STATUS))
        if validation == 0:
            raise ShaderValidationError("""Validation failure (%r): %s""" % (
                validation, _gl.glGetProgramInfoLog(self)))
        self.validated = True
        self.validation_deferred = False
        return self

    def check_linked(self):
        link_status = int(_gl.glGetProgramiv(self, GL_LINK_STATUS))
        if link_status == 0:
            raise ShaderLinkError("""Link failure (%s): %s""" % (
                link_status, _gl.glGetProgramInfoLog(self)))
        return self


def _distinct_sampler_targets(program):
    types = set()
    for i in range(int(_gl.glGetProgramiv(program, GL_ACTIVE_UNIFORMS))):
        gl_type = int(_gl.glGetActiveUniform(program, i)[2])
        if gl_type in _SAMPLER_TYPES:
            types.add(gl_type)
    return len(types)


def compileShader(source, shaderType):
    """Compile shader source of given type; ShaderCompilationError(message,
    source as a list of bytes, shaderType) on failure, as PyOpenGL's."""
    if isinstance(source, (bytes, str)):
        source = [source]
    source = [s.encode("latin-1") if isinstance(s, str) else s for s in source]
    shader = _gl.glCreateShader(shaderType)
    _gl.glShaderSource(shader, source)
    _gl.glCompileShader(shader)
    result = int(_gl.glGetShaderiv(shader, GL_COMPILE_STATUS))
    if not result:
        raise ShaderCompilationError("""Shader compile failure (%s): %s""" % (
            result, _gl.glGetShaderInfoLog(shader)), source, shaderType)
    return shader


def compileProgram(*shaders, **named):
    """Create a program, attach, link and validate, as PyOpenGL 4.0.0's
    (the shaders are deleted once it validated)."""
    program = _gl.glCreateProgram()
    for shader in shaders:
        _gl.glAttachShader(program, shader)
    program = ShaderProgram(program)
    _gl.glLinkProgram(program)
    program.check_linked()
    if named.get("validate", True):
        program.check_validate(when_meaningful=True)
    for shader in shaders:
        _gl.glDeleteShader(shader)
    return program


SHADERS_HELPERS = ("compileShader", "compileProgram", "ShaderProgram", "ShaderCompilationError",
                   "ShaderValidationError", "ShaderLinkError")


def shaders_namespace():
    """What ``OpenGL.GL.shaders`` holds for a program: the gl functions and
    constants, and PyOpenGL's helpers."""
    from . import gl  # (called while gl.py finishes importing: no module-level name yet)
    ns = {n: getattr(gl, n) for n in set(gl.__all__).union(__all__)}
    ns.update({n: globals()[n] for n in SHADERS_HELPERS})
    return ns


# The ARB names live in OpenGL.GL.ARB.shader_objects, not in OpenGL.GL: they
# are fixedfunc.gl attributes outside its star import (gl.py's __getattr__),
# and what fixedfunc run's OpenGL.GL.ARB modules hold (run.py).
ARB_FUNCTIONS = sorted(n for n in list(globals()) if n.startswith("gl") and n.endswith("ARB"))
ARB = {}  # name -> the checked function or the enum (filled by gl.py)

__all__ = sorted(n for n in list(globals()) if n.startswith("gl") and callable(globals()[n])
                 and n not in ("glsl_state",) and not n.endswith("ARB"))


def _shaders_module():
    """fixedfunc.gl.shaders (``from fixedfunc.gl import shaders``), filled in
    once fixedfunc.gl has checked its functions (see gl.py)."""
    import sys
    import types
    mod = types.ModuleType("fixedfunc.gl.shaders", "PyOpenGL's OpenGL.GL.shaders on fixedfunc")
    sys.modules[mod.__name__] = mod
    return mod


shaders = _shaders_module()


from . import gl as _gl  # noqa: E402  (at the bottom: gl re-exports this module)
from .dlist import ListRecorder as _ListRecorder  # noqa: E402

_gl.__all__ = sorted(set(_gl.__all__).union(__all__))
