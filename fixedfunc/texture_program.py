"""GLSL for the texture units of a program key (program.py's defines).

The vertex side follows Mesa's fixed-function vertex program
(ffvertex_prog.c build_texture_transform, build_sphere_texgen,
build_reflect_texgen): generated coordinates, then the texture matrix.
The fragment side follows its fixed-function fragment shader
(ff_fragment_shader.cpp emit_instructions, emit_texenv, emit_combine,
load_texture) expression for expression, since llvmpipe compiles both
through the same GLSL IR and NIR passes: the same expression tree rounds
the same way.

Everything is emitted as one-line ``#define`` bodies that the chunks in
shaders/texture_*.glsl expand.
"""
from functools import lru_cache

from . import texture as T
from .constants import (
    GL_ADD, GL_ADD_SIGNED, GL_ALPHA, GL_CONSTANT, GL_DOT3_RGB, GL_DOT3_RGBA, GL_INTENSITY,
    GL_INTERPOLATE, GL_LUMINANCE, GL_MODULATE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE_MINUS_SRC_COLOR,
    GL_PREVIOUS, GL_PRIMARY_COLOR, GL_RED, GL_REPLACE, GL_SRC_ALPHA, GL_SRC_COLOR, GL_SUBTRACT,
    GL_TEXTURE, GL_TEXTURE0,
)

SAMPLER_TYPES = ("samplerCube", "sampler3D", "sampler2D", "sampler1D")
SHADOW_TYPES = ("samplerCubeShadow", None, "sampler2DShadow", "sampler1DShadow")
INPUT_NAMES = ["a_texcoord"] + [f"a_texcoord{i}" for i in range(1, 8)]

# Texgen codes (texture.TEXGEN_CODES) that need eye coordinates / the normal.
_EYE_CODES = (2, 3, 4, 5)


def needs_eye(tex):
    return tex is not None and any(u is not None and any(m in _EYE_CODES for m in u.texgen)
                                   for u in tex.units)


@lru_cache(maxsize=256)
def reads_primary(tex):
    """Whether the fragment side's result depends on the primary color
    (``tex`` a TexturingKey or None): where it does not (GL_REPLACE of an
    RGBA texture, a combiner of textures and constants only...), Mesa's
    fixed-function fragment program has no primary color input at all, so
    llvmpipe sees no flat input under GL_FLAT (renderer.draw's quad split)."""
    if tex is None:
        return True
    rgb = alpha = True  # (what the previous stage's RGB and alpha depend on)
    for u in tex.units:
        if u is None:
            continue
        if u.combine is None:
            return True
        mode_rgb, mode_a, _, _, args_rgb, args_a = u.combine

        def depends(args, scalar):
            return any((src == GL_PRIMARY_COLOR or src == GL_PREVIOUS) and (
                (alpha if scalar or op in (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) else rgb)
                if src == GL_PREVIOUS else True) for src, op in args)
        new_rgb = depends(args_rgb, False)
        rgb, alpha = new_rgb, new_rgb if mode_rgb == GL_DOT3_RGBA else depends(args_a, True)
    return rgb or alpha


def inputs(tex):
    """The texture coordinate attributes the vertex stage reads."""
    names = []
    for i, u in enumerate(tex.units):
        if u is not None and not all(u.texgen):
            names.append(INPUT_NAMES[i])
    return names


def vertex_defines(tex):
    lines = [f"#define FF_TEXCOORDS {len(tex.units)}"]
    if tex.flat:
        lines.append("#define FF_TEXCOORD_FLAT 1")
    if tex.slots:
        lines.append(f"#define FF_TEXSLOTS {T.TEXTURE_SLOTS}")
    decls = " ".join(f"in vec4 {name};" for name in inputs(tex))
    lines.append("#define FF_TEXCOORD_INPUTS " + decls)
    if needs_eye(tex):
        lines.append("#define FF_TEXGEN_EYE 1")
    sphere = any(u is not None and 3 in u.texgen for u in tex.units)
    reflect = any(u is not None and 5 in u.texgen for u in tex.units)
    body = []
    if sphere or reflect:
        # get_eye_position_normalized (emit_normalize_vec3: DP3, RSQ, MUL)
        body.append("vec3 ff_u = ff_eye.xyz * inversesqrt(dot(ff_eye.xyz, ff_eye.xyz));")
        # n.u, 2n.u, (-2n.u)n + u (build_reflect_texgen / build_sphere_texgen)
        body.append("float ff_nu = dot(ff_normal, ff_u); ff_nu = ff_nu + ff_nu;")
        body.append("vec3 ff_r = -ff_nu * ff_normal + ff_u;")
    if sphere:
        body.append("vec3 ff_rz = ff_r + vec3(0.0, 0.0, 1.0);")
        body.append("float ff_m = inversesqrt(dot(ff_rz, ff_rz)) * 0.5;")
        body.append("vec2 ff_sphere = ff_r.xy * ff_m + 0.5;")
    for i, u in enumerate(tex.units):
        if u is None:
            body.append(f"ff_out.texcoord[{i}] = vec4(0.0, 0.0, 0.0, 1.0);")
            continue
        src = INPUT_NAMES[i] if not all(u.texgen) else "vec4(0.0, 0.0, 0.0, 1.0)"
        body.append(f"{{ vec4 ff_tc = {src};")
        for j, mode in enumerate(u.texgen):
            c = "xyzw"[j]
            if mode == 1:  # GL_OBJECT_LINEAR: DP4 of the object position
                body.append(f"ff_tc.{c} = dot(a_position, u_texgen[{i * 8 + j}]);")
            elif mode == 2:  # GL_EYE_LINEAR: DP4 of the eye position
                body.append(f"ff_tc.{c} = dot(ff_eye, u_texgen[{i * 8 + 4 + j}]);")
            elif mode == 3:
                body.append(f"ff_tc.{c} = ff_sphere.{c};")
            elif mode == 4:
                body.append(f"ff_tc.{c} = ff_normal.{c};")
            elif mode == 5:
                body.append(f"ff_tc.{c} = ff_r.{c};")
        # The texture matrix (emit_transpose_matrix_transform_vec4, as the
        # position's): always applied, the identity leaves it as it is.
        body.append(f"ff_out.texcoord[{i}] = u_texmat[{i}] * ff_tc; }}")
    lines.append("#define FF_TEXTURE_VERTEX " + " ".join(body))
    return lines


# -- the fragment side --------------------------------------------------------------
_SATURATED = {GL_ADD, GL_ADD_SIGNED, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA}


def _sample(i, u):
    """load_texture: the projective lookup of unit i."""
    tc = f"FF_TEXCOORD({i})"  # (ff_in.texcoord[i], or a point sprite's: rasterization.py)
    if u.clamp:
        return _clamped_sample(i, u, tc)
    if u.shadow:
        if u.target == 0:  # cube: (Mesa compares q / q)
            r = f"texture(u_sampler{i}, vec4({tc}.xyz * (1.0 / {tc}.w), 1.0))"
        else:
            r = f"textureProj(u_sampler{i}, {tc})"
        return {GL_LUMINANCE: f"vec4(vec3({r}), 1.0)", GL_INTENSITY: f"vec4({r})",
                GL_ALPHA: f"vec4(0.0, 0.0, 0.0, {r})",
                GL_RED: f"vec4({r}, 0.0, 0.0, 1.0)"}[u.shadow]
    if u.target == 0:
        return f"texture(u_sampler{i}, {tc}.xyz * (1.0 / {tc}.w))"
    return f"textureProj(u_sampler{i}, {tc})"


# The quad's top-left pixel, found from the pixels' own parities (whatever
# the frame's orientation): the derivatives llvmpipe's implicit level of
# detail takes (lp_build_rho: one per 2x2 quad, from its top-left pixel).
_QUAD_CORNER = ("float ff_py = mod(floor(gl_FragCoord.y), 2.0); "
                "float ff_px = mod(floor(gl_FragCoord.x), 2.0); "
                "bool ff_top = ff_py == (dFdy(ff_py) > 0.0 ? 0.0 : 1.0); "
                "bool ff_left = ff_px == (dFdx(ff_px) > 0.0 ? 0.0 : 1.0);")


def _clamped_sample(i, u, tc):
    """GL_CLAMP's lookup (TextureState._clamp_bits): a helper taking the
    unit's coordinates, returning the texel; (call, (type, body)).  A
    compared depth texture takes r / q as its reference and gives the
    depth texture mode's vec4 of the result, as the shadow lookup does."""
    n = {1: 3, 2: 2, 3: 1}[u.target]
    sw = "xyz"[:n]
    ty = "float" if n == 1 else f"vec{n}"
    mirror = u.clamp & 16
    parts = []
    for j in range(n):
        c = f"ff_c.{'xyz'[j]}" if n > 1 else "ff_c"
        if u.clamp & (1 << j):
            c = f"max({c}, 0.0)" if mirror else f"clamp({c}, 0.0, 1.0)"
        parts.append(c)
    clamped = f"{ty}({', '.join(parts)})" if n > 1 else parts[0]
    # The projective divide as Mesa's lowering of the projector does it
    # (the coordinate times the reciprocal of q).
    body = [f"{ty} ff_c = ff_tc.{sw} * (1.0 / ff_tc.w);"]
    if u.clamp & 8:
        # The level of detail of the unclamped coordinate: textureGrad with
        # the derivatives of the quad's top-left pixel in every pixel of the
        # quad, which llvmpipe turns into the very level implicit
        # derivatives give (a pixel of the other row or column reads the
        # corner's through one more derivative: -(0 - d) is d exactly).
        zero = "0.0" if n == 1 else f"{ty}(0.0)"
        body += [_QUAD_CORNER,
                 f"{ty} ff_dx = dFdx(ff_c); {ty} ff_dy = dFdy(ff_c);",
                 f"{ty} ff_ux = ff_top ? ff_dx : {zero}; {ty} ff_uy = ff_left ? ff_dy : {zero};",
                 "ff_dx = ff_top ? ff_dx : -dFdy(ff_ux); ff_dy = ff_left ? ff_dy : -dFdx(ff_uy);"]
        grad = ", ff_dx, ff_dy"
    else:
        grad = ""
    if u.shadow:
        ref = "ff_tc.z * (1.0 / ff_tc.w)"
        coord = f"vec3({clamped}, {ref})" if n == 2 else f"vec3({clamped}, 0.0, {ref})"
        r = f"ff_r{i}"
        body.append(f"float {r} = texture{'Grad' if grad else ''}(u_sampler{i}, {coord}{grad});")
        body.append("return " + {GL_LUMINANCE: f"vec4(vec3({r}), 1.0)",
                                 GL_INTENSITY: f"vec4({r})",
                                 GL_ALPHA: f"vec4(0.0, 0.0, 0.0, {r})",
                                 GL_RED: f"vec4({r}, 0.0, 0.0, 1.0)"}[u.shadow] + ";")
    else:
        body.append(f"return texture{'Grad' if grad else ''}(u_sampler{i}, {clamped}{grad});")
    return f"ff_clamped{i}({tc})", ("vec4", " ".join(body))


def _source(src, unit, prev):
    if src == GL_TEXTURE:
        return f"ff_tex{unit}", False
    if GL_TEXTURE0 <= src < GL_TEXTURE0 + 8:
        return f"ff_tex{src - GL_TEXTURE0}", False
    if src == GL_CONSTANT:
        return f"u_env_color[{unit}]", False
    if src == GL_PRIMARY_COLOR:
        return "ff_primary", False
    return prev, False  # GL_PREVIOUS


def _operand(src, operand, unit, prev):
    """emit_combine_source: (expression, is scalar)."""
    s, _ = _source(src, unit, prev)
    if operand == GL_ONE_MINUS_SRC_COLOR:
        return f"(1.0 - {s})", False
    if operand == GL_SRC_ALPHA:
        return f"{s}.w", True
    if operand == GL_ONE_MINUS_SRC_ALPHA:
        return f"(1.0 - {s}.w)", True
    return s, False


def _smear(expr, scalar):
    return f"vec4({expr})" if scalar else expr


def _combine(mode, args, unit, prev):
    """emit_combine: (expression, is scalar)."""
    src = [_operand(s, o, unit, prev) for s, o in args]
    e = [x for x, _ in src]
    scalar = all(sc for _, sc in src)
    if mode == GL_REPLACE:
        return e[0], src[0][1]
    if mode == GL_MODULATE:
        return f"({e[0]} * {e[1]})", scalar
    if mode == GL_ADD:
        return f"({e[0]} + {e[1]})", scalar
    if mode == GL_ADD_SIGNED:
        return f"(({e[0]} + {e[1]}) + -0.5)", scalar
    if mode == GL_INTERPOLATE:
        return f"(({e[0]} * {e[2]}) + ({e[1]} * (1.0 - {e[2]})))", scalar
    if mode == GL_SUBTRACT:
        return f"({e[0]} - {e[1]})", scalar
    # DOT3_RGB / DOT3_RGBA
    t0 = _smear(f"(({e[0]} * 2.0) + -1.0)", src[0][1])
    t1 = _smear(f"(({e[1]} * 2.0) + -1.0)", src[1][1])
    return f"dot({t0}.xyz, {t1}.xyz)", True


def _args_match(combine):
    mode_rgb, mode_a, _, _, args_rgb, args_a = combine
    for (src_rgb, op_rgb), (src_a, op_a) in zip(args_rgb, args_a):
        if src_rgb != src_a:
            return False
        if op_a == GL_SRC_ALPHA and op_rgb not in (GL_SRC_COLOR, GL_SRC_ALPHA):
            return False
        if op_a == GL_ONE_MINUS_SRC_ALPHA and op_rgb not in (GL_ONE_MINUS_SRC_COLOR,
                                                              GL_ONE_MINUS_SRC_ALPHA):
            return False
    return True


def _sat(expr, on):
    return f"clamp({expr}, 0.0, 1.0)" if on else expr


def _texenv(i, u, prev, out):
    """emit_texenv for unit i: statements appended to ``out``; the name
    of its result."""
    combine = u.combine
    mode_rgb, mode_a, shift_rgb, shift_a = combine[:4]
    sat_rgb = not shift_rgb and mode_rgb in _SATURATED
    sat_a = not shift_a and mode_a in _SATURATED
    name = f"ff_env{i}"
    if mode_rgb == mode_a and _args_match(combine):
        e, sc = _combine(mode_rgb, combine[4], i, prev)
        out.append(f"vec4 {name} = {_sat(_smear(e, sc), sat_rgb)};")
    elif mode_rgb == GL_DOT3_RGBA:
        e, sc = _combine(mode_rgb, combine[4], i, prev)
        out.append(f"vec4 {name} = {_sat(_smear(e, sc), sat_rgb)};")
    else:
        e, sc = _combine(mode_rgb, combine[4], i, prev)
        out.append(f"vec4 {name}; {name}.xyz = {_sat(_smear(e, sc) + '.xyz', sat_rgb)};")
        e, sc = _combine(mode_a, combine[5], i, prev)
        out.append(f"{name}.w = {_sat(_smear(e, sc) + '.w', sat_a)};")
    if shift_rgb or shift_a:
        if shift_rgb == shift_a:
            factor = f"{float(1 << shift_rgb)}"
        else:
            r, a = float(1 << shift_rgb), float(1 << shift_a)
            factor = f"vec4({r}, {r}, {r}, {a})"
        out.append(f"{name} = clamp({name} * {factor}, 0.0, 1.0);")
    return name


def fragment_defines(tex):
    lines = [f"#define FF_TEXCOORDS {len(tex.units)}"]
    decls, helpers = [], []
    for i, u in enumerate(tex.units):
        if u is None:
            continue
        kind = SHADOW_TYPES[u.target] if u.shadow else SAMPLER_TYPES[u.target]
        if i == 0 and tex.slots:
            # (the batch's textures of unit 0, chosen by the primitive's slot)
            decls.append(f"uniform {kind} u_tslot[{T.TEXTURE_SLOTS}];")
            continue
        decls.append(f"uniform {kind} u_sampler{i};")
    lines.append("#define FF_TEXTURE_SAMPLERS " + " ".join(decls))
    body = ["vec4 ff_primary = primary;"]
    # First pass: every texture a unit's combiner reads (crossbar included).
    loaded = []
    for i, u in enumerate(tex.units):
        if u is None:
            continue
        for src, _ in u.combine[4] + u.combine[5]:
            n = i if src == GL_TEXTURE else (src - GL_TEXTURE0 if GL_TEXTURE0 <= src
                                               < GL_TEXTURE0 + 8 else None)
            if n is None or n in loaded:
                continue
            loaded.append(n)
            target = tex.units[n] if n < len(tex.units) else None
            if target is None:
                body.append(f"vec4 ff_tex{n} = vec4(0.0);")  # (Mesa's dummy_tex)
                continue
            sample = _sample(n, target)
            if n == 0 and tex.slots:
                # Each case the same lookup, on the slot's sampler: a switch on
                # the flat slot (the coordinates are computed before it).
                lookup = sample.replace("FF_TEXCOORD(0)", "ff_tc0")
                cases = " ".join(f"case {k}: return {lookup.replace('u_sampler0', f'u_tslot[{k}]')};"
                                 for k in range(T.TEXTURE_SLOTS))
                helpers.append("vec4 ff_slot_sample(int ff_k, vec4 ff_tc0) { switch (ff_k) { "
                               + cases + " } return vec4(0.0); }")
                sample = "ff_slot_sample(ff_in.tex_slot, FF_TEXCOORD(0))"
            if isinstance(sample, tuple):
                call, (ty, look) = sample
                helpers.append(f"vec4 ff_clamped{n}({ty} ff_tc) {{ {look} }}")
                sample = call
            body.append(f"vec4 ff_tex{n} = {sample};")
    prev = "ff_primary"
    for i, u in enumerate(tex.units):
        if u is not None:
            prev = _texenv(i, u, prev, body)
    body.append(f"primary = {prev};")
    lines.append("#define FF_TEXTURE_HELPERS " + " ".join(helpers))
    lines.append("#define FF_TEXENV " + " ".join(body))
    return lines
