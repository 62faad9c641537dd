"""Uniform values, formed on the CPU once per change, as bytes to upload.

The matrices of a batch's slots are formed for all slots at once with numpy;
the lighting values once per change of the lighting state (its serial).
Where Mesa precomputes a value on the CPU (normalized light directions, the
infinite half vector, cos(cutoff)), so does this module, the same way.
"""
import functools
import itertools
import math
import operator
import struct

import numpy as np

from . import matrix
from .lighting import (AMBIENT, DIFFUSE, EMISSION, SHININESS, SPECULAR)


_MAT4 = struct.Struct("16f")
_FLAGS = operator.attrgetter("flags")


_S9 = struct.Struct("9f")
# The inverse routines of these types form the inverse's upper 3x3 from the
# matrix's upper 3x3 alone (invert_matrix_3d, _3d_no_rot, _2d_no_rot); the
# translation enters only the inverse's last column, which u_normal omits.
_AFFINE = frozenset((matrix.MATRIX_IDENTITY, matrix.MATRIX_3D, matrix.MATRIX_2D,
                     matrix.MATRIX_3D_NO_ROT, matrix.MATRIX_2D_NO_ROT))
_normals = {}  # (upper 3x3 bits, type, flags) -> u_normal, for affine modelviews


def normal_uniform(mv):
    """u_normal for an analysed modelview (see _normal_uniform), shared by
    the modelviews that differ only in their translation: objects placed by
    glTranslate under one parent matrix invert one 3x3 a frame."""
    if mv.type not in _AFFINE or mv._inv is not None:
        return _normal_uniform(mv)
    key = (_S9.pack(mv[0], mv[1], mv[2], mv[4], mv[5], mv[6], mv[8], mv[9], mv[10]),
           mv.type, mv.flags, mv._inv_flags)
    out = _normals.get(key)
    if out is None:
        if len(_normals) > 256:
            _normals.clear()
        out = _normals[key] = _normal_uniform(mv)
    return out


def _normal_uniform(mv):
    """u_normal for an analysed modelview: column-major, GLSL's mat3(u_normal)
    must be inv^T, so its columns are the rows of Mesa's inverse (the
    identity when Mesa found the matrix singular); [3][3] holds
    GL_RESCALE_NORMAL's factor (Mesa's _ModelViewInvScaleEyespace), and
    [3][0] 1.0 where the modelview is length-preserving: there Mesa lights in
    object space when the lights allow it (program.LightingKey)."""
    inv = mv.inv
    object_space = 0.0 if mv.flags & matrix._NOT_LENGTH_PRESERVING else 1.0
    return (inv[0], inv[4], inv[8], 0.0,
            inv[1], inv[5], inv[9], 0.0,
            inv[2], inv[6], inv[10], 0.0,
            object_space, 0.0, 0.0, matrix.normal_scale(mv.flags, inv))


def single_slot_matrices(modelview, projection, lighting):
    """The one-slot case in plain Python: numpy costs more than the math.

    u_mvp is Mesa's _ModelProjectMatrix, projection x modelview formed in
    GLfloat (_math_matrix_mul_matrix: matmul34 when both are 3D, else
    matmul4).  Programs drawn with one slot read only element 0 of each
    array, so one matrix each is all they take.
    """
    mv, p = matrix.snapshot(modelview), matrix.snapshot(projection)
    out = {"u_mvp": _MAT4.pack(*matrix.mul_matrix(p, mv))}
    if lighting:
        out["u_modelview"] = mv.packed or _MAT4.pack(*mv)
        out["u_normal"] = _MAT4.pack(*normal_uniform(mv))
    return out


def slot_matrices(modelviews, projections, max_slots, lighting):
    """u_mvp[] (and with lighting u_modelview[] and u_normal[]) for the slots.

    The slots' products are formed at once with numpy in float32, term by
    term in matmul4's order (each numpy float32 operation rounds as C's
    float arithmetic does), then matmul34's for the slots where both
    matrices are 3D.
    """
    k = len(modelviews)
    if k == 1:
        return single_slot_matrices(modelviews[0], projections[0], lighting)
    alike = _alike(modelviews)
    if alike or (len(set(map(type, modelviews))) == 1 and type(modelviews[0]) is matrix.Analysed):
        mvs = modelviews  # (the renderer's: snapshots all)
    else:
        mvs = [matrix.snapshot(m) for m in modelviews]
    first = projections[0]
    if all(map(operator.is_, projections, itertools.repeat(first))):  # (usually: one for all)
        ps = [matrix.snapshot(first)]
    else:
        ps = [matrix.snapshot(m) for m in projections]
    pack = _MAT4.pack
    mv_bytes = b"".join([m.packed or pack(*m) for m in mvs])  # (Analysed.packed)
    out = {"u_mvp": _products(ps, mvs, mv_bytes, alike).tobytes()}
    if lighting:
        # (the program pads the arrays' other slots with zeros: ProgramBase.set)
        out["u_modelview"] = mv_bytes
        out["u_normal"] = _normals_bytes(mvs, mv_bytes, alike)
    return out


def _alike(mvs):
    """Whether ``mvs`` are all Analysed snapshots of one analysis (the
    first's type, flags and inverse flags) with no inverse formed: objects
    placed by glTranslate under one parent matrix.  (A loop: reading three
    attributes of each in one pass costs less than an attrgetter map each.)"""
    first = mvs[0]
    if first.__class__ is not matrix.Analysed:
        return False
    kind, flags, inv_flags = first.type, first.flags, first._inv_flags
    for m in mvs:
        if (m.__class__ is not matrix.Analysed or m._inv is not None or m.flags != flags
                or m.type != kind or m._inv_flags != inv_flags):
            return False
    return True


def _normals_bytes(mvs, mv_bytes, alike=None):
    """u_normal[] packed: at once where every slot's modelview has the same
    upper 3x3 bits and analysis (objects placed by glTranslate alone);
    ``alike``: _alike(mvs), where the caller has it."""
    first = mvs[0]
    if alike is None:
        alike = _alike(mvs)
    if alike and first.type in _AFFINE:
        rows = np.frombuffer(mv_bytes, np.uint32).reshape(len(mvs), 16)[:, :11]
        if (rows == rows[0]).all():
            return normal_bytes(first, mv_bytes, 0) * len(mvs)
    return b"".join([normal_bytes(m, mv_bytes, 64 * i) for i, m in enumerate(mvs)])


def normal_bytes(mv, packed, at):
    """u_normal of ``mv`` packed, ``packed[at:at + 64]`` being ``mv`` packed:
    shared by the modelviews whose upper 3x3 (and analysis) are the same
    bits (see normal_uniform)."""
    if mv.type not in _AFFINE or mv._inv is not None:
        return _MAT4.pack(*_normal_uniform(mv))
    key = (packed[at:at + 44], mv.type, mv.flags, mv._inv_flags)
    out = _normal_bytes.get(key)
    if out is None:
        if len(_normal_bytes) > 256:
            _normal_bytes.clear()
        out = _normal_bytes[key] = _MAT4.pack(*_normal_uniform(mv))
    return out


_normal_bytes = {}


def _products(ps, mvs, mv_bytes, alike=False):
    """(k, 16) float32: P x MV per slot as Mesa forms it, column-major (one
    P for all slots when ``ps`` holds one).

    Formed as t[q, i, s, j] = A(i, q) B(q, j), slot s's A and B (one product
    each), summed over q in matmul4's order: the last two axes run together
    over the slots, so each numpy operation is one long loop (not one of four
    elements a slot), and the sums are transposed to column-major at the end.
    ``alike``: the modelviews' flags are all the first's (_alike).
    """
    k = len(mvs)
    # a[q, i, s, 0] = A(i, q): the flat column-major P as (column, row)
    a = np.array(ps, np.float32).reshape(len(ps), 4, 4).transpose(1, 2, 0)[:, :, :, None]
    # b[q, 0, s, j] = B(q, j)
    b = np.frombuffer(mv_bytes, np.float32).reshape(k, 4, 4).transpose(2, 0, 1).reshape(4, 1, k, 4)
    t = a * b
    three = (t[0] + t[1]) + t[2]  # [i, s, j]
    full = three + t[3]
    if len(ps) == 1:
        p_flags = ps[0].flags
        mv_flags = mvs[0].flags if alike else functools.reduce(operator.or_, map(_FLAGS, mvs))
        if not (p_flags | mv_flags) & matrix.NOT_3D:
            affine = (True,)  # (all: no flag of any outside 3D)
        else:
            affine = [not (p_flags | m.flags) & matrix.NOT_3D for m in mvs]
    else:
        affine = [not (p.flags | m.flags) & matrix.NOT_3D for p, m in zip(ps, mvs)]
    # matmul34 where both are 3D: rows 0-2 without the A(i,3)B(3,j) term in
    # columns 0-2 (column 3 adds A(i,3), which is A(i,3) B(3,3)), row 3
    # (0, 0, 0, 1).
    if all(affine):  # (the usual case: no selection)
        full[:3, :, :3] = three[:3, :, :3]
        full[3] = (0.0, 0.0, 0.0, 1.0)
    elif any(affine):
        sel = np.array(affine)
        full[:3, sel, :3] = three[:3][:, sel, :3]
        full[3, sel] = (0.0, 0.0, 0.0, 1.0)
    return full.transpose(1, 2, 0).reshape(k, 16)


def light_values(lt):
    """The light and light-model uniforms of a LightingState, as bytes by name.

    What Mesa's state tracker computes on the CPU (prog_statevars.c,
    light.c compute_light_positions) is computed the same way, in GLfloat:
    the normalized direction towards a directional light and its infinite
    half vector (NORMALIZE_3FV), a point light's position times 1.0f / w,
    the spot direction normalized twice over and cosf of the cutoff.
    u_light_eye keeps the eye-space position as glLight stored it, for the
    lighting Mesa does in object space (lighting_pars.glsl).
    """
    amb = np.zeros((8, 4), np.float32)
    dif = np.zeros((8, 4), np.float32)
    spe = np.zeros((8, 4), np.float32)
    pos = np.zeros((8, 4), np.float32)
    eye = np.zeros((8, 4), np.float32)
    half = np.zeros((8, 4), np.float32)
    spot = np.zeros((8, 4), np.float32)
    att = np.zeros((8, 4), np.float32)
    f32, normalize = matrix.f32, matrix.normalize3fv
    for i, light in enumerate(lt.lights):
        amb[i], dif[i], spe[i] = light.ambient, light.diffuse, light.specular
        p = light.position
        eye[i] = p
        if p[3] == 0.0:
            d = normalize(p[:3])
            pos[i] = d + (0.0,)
            half[i] = normalize((d[0], d[1], f32(d[2] + 1.0))) + (1.0,)
        else:
            w_inv = f32(1.0 / p[3])
            pos[i] = (f32(p[0] * w_inv), f32(p[1] * w_inv), f32(p[2] * w_inv), 1.0)
        spot[i, :3] = normalize(normalize(light.spot_direction))
        spot[i, 3] = matrix.cos_cutoff(light.spot_cutoff)
        att[i] = light.attenuation + (light.spot_exponent,)
    return {
        "u_light_ambient": amb.tobytes(), "u_light_diffuse": dif.tobytes(),
        "u_light_specular": spe.tobytes(), "u_light_position": pos.tobytes(),
        "u_light_eye": eye.tobytes(),
        "u_light_half": half.tobytes(), "u_light_spot": spot.tobytes(),
        "u_light_attenuation": att.tobytes(),
        "u_scene_ambient": np.array(lt.model_ambient, np.float32).tobytes(),
    }


def object_lights(lights, matrices, enabled=range(8)):
    """u_light_object for a draw of one matrix slot: the directions towards
    the directional lights (0-7) and their half vectors (8-15) that
    lighting_pars.glsl's object-space lighting reads, as it would compute
    them per vertex from the slot's u_normal and u_modelview: the inverse
    modelview's upper 3x3 times the eye-space position, then NORMALIZE_3FV,
    and NORMALIZE_3FV of that plus the eye's z axis in object space, each
    product and sum in GLfloat in the shader's (and Mesa's CPU) order.  The
    eye-space ones where the slot does not light in object space.
    ``lights``/``matrices``: light_values' and slot_matrices' bytes;
    ``enabled``: the lights to form (the others are never read)."""
    normal = struct.unpack("16f", matrices["u_normal"][:64])
    eye = struct.unpack("32f", lights["u_light_eye"])
    out = np.zeros((16, 4), np.float32)
    if normal[12] == 0.0:  # (not length-preserving: Mesa lights in eye space)
        out[:8] = np.frombuffer(lights["u_light_position"], np.float32).reshape(8, 4)
        out[8:] = np.frombuffer(lights["u_light_half"], np.float32).reshape(8, 4)
        return out.tobytes()
    mv = struct.unpack("16f", matrices["u_modelview"][:64])
    z0, z1, z2 = mv[2], mv[6], mv[10]
    n = normal
    r3 = _round3
    for i in enabled:
        e0, e1, e2 = eye[4 * i:4 * i + 3]
        # Row r: f32(f32(f32(n[4r] e0) + f32(n[4r+1] e1)) + f32(n[4r+2] e2)),
        # the three rows rounded by one struct call a step (_round3)
        a = r3(n[0] * e0, n[4] * e0, n[8] * e0)
        b = r3(n[1] * e1, n[5] * e1, n[9] * e1)
        a = r3(a[0] + b[0], a[1] + b[1], a[2] + b[2])
        b = r3(n[2] * e2, n[6] * e2, n[10] * e2)
        d = _normalize3(a[0] + b[0], a[1] + b[1], a[2] + b[2])
        out[i, :3] = d
        out[8 + i, :3] = _normalize3(d[0] + z0, d[1] + z1, d[2] + z2)
    return out.tobytes()


_S3 = struct.Struct("3f")


def _round3(x, y, z, _pack=_S3.pack, _unpack=_S3.unpack):
    """(f32(x), f32(y), f32(z)) in one struct call (matrix.f32 each)."""
    return _unpack(_pack(x, y, z))


def _normalize3(x, y, z, _pack=_S3.pack, _unpack=_S3.unpack, _f32=matrix.f32,
                _sqrt=math.sqrt):
    """matrix.normalize3fv((x, y, z)) (Mesa's NORMALIZE_3FV in GLfloat),
    the three components' roundings of each step in one struct call:
    the same operations in the same order (tests/test_lighting.py pins it)."""
    x, y, z = _unpack(_pack(x, y, z))
    xx, yy, zz = _unpack(_pack(x * x, y * y, z * z))
    length = _f32(_f32(xx + yy) + zz)
    if not length:
        return (x, y, z)
    inv = _f32(1.0 / _f32(_sqrt(length)))
    return _unpack(_pack(x * inv, y * inv, z * inv))


def light_products(lt):
    """u_light_product: each light's ambient, diffuse and specular color
    times the material's of each face, as Mesa's state tracker forms them
    on the CPU (prog_statevars.c STATE_LIGHTPROD, a GLfloat product), in
    (face * 3 + term) * 8 + light order (lighting_pars.glsl ff_product)."""
    lights = np.array([(light.ambient, light.diffuse, light.specular) for light in lt.lights],
                      np.float32)  # (8, 3, 4)
    mats = np.array([[m.props[AMBIENT], m.props[DIFFUSE], m.props[SPECULAR]]
                     for m in lt.materials], np.float32)  # (2, 3, 4)
    return (mats[:, :, None, :] * lights.transpose(1, 0, 2)[None]).tobytes()  # (2, 3, 8, 4)


def scene_colors(lt):
    """u_scene_color: each face's emission plus the light model's ambient
    times the material's, as Mesa's state tracker forms them on the CPU
    (prog_statevars.c STATE_LIGHTMODEL_SCENECOLOR: a GLfloat product, then
    a GLfloat sum; lighting_pars.glsl ff_scene_color)."""
    model = np.array(lt.model_ambient, np.float32)
    mats = np.array([[m.props[AMBIENT], m.props[EMISSION]] for m in lt.materials], np.float32)
    return (model * mats[:, 0] + mats[:, 1]).tobytes()  # (2, 4); w unused


_MATERIAL_BITS = struct.Struct("34f")  # (both faces: four colors and the shininess each)


def material_bits(lt):
    """Both faces' material properties as float32 bits: what material_values,
    light_products and scene_colors read of them (GLfloat state), or None
    where they do not pack so."""
    front, back = lt.materials
    try:
        return _MATERIAL_BITS.pack(*itertools.chain.from_iterable(front.props + back.props))
    except (struct.error, OverflowError, TypeError):
        return None


def material_values(lt):
    """The front and back material uniforms, as bytes by name."""
    mats = lt.materials
    prop = lambda p: np.array([mats[0].props[p], mats[1].props[p]], np.float32)  # noqa: E731
    return {
        "u_mat_emission": prop(EMISSION).tobytes(), "u_mat_ambient": prop(AMBIENT).tobytes(),
        "u_mat_diffuse": prop(DIFFUSE).tobytes(), "u_mat_specular": prop(SPECULAR).tobytes(),
        "u_mat_shininess": np.array([mats[0].props[SHININESS][0], mats[1].props[SHININESS][0]],
                                    np.float32).tobytes(),
    }
