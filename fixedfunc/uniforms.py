"""Uniform values, formed on the CPU once per change, as bytes to upload.

The matrices of a batch's slots are formed for all slots at once with numpy;
the lighting values once per change of the lighting state (its serial).
Where Mesa precomputes a value on the CPU (normalized light directions, the
infinite half vector, cos(cutoff)), so does this module, the same way.
"""
import math
import struct

import numpy as np

from . import matrix
from .lighting import (AMBIENT, DIFFUSE, EMISSION, SHININESS, SPECULAR)


_MAT4 = struct.Struct("16f")


def single_slot_matrices(modelview, projection, lighting):
    """The one-slot case in plain Python: numpy costs more than the math.

    Programs drawn with one slot read only element 0 of each array, so one
    matrix each is all they take.
    """
    out = {"u_mvp": _MAT4.pack(*matrix.multiply(projection, modelview))}
    if lighting:
        out["u_modelview"] = _MAT4.pack(*modelview)
        inv = matrix.inverse(modelview) or list(matrix.IDENTITY)
        # Column-major, GLSL's mat3(u_normal) must be inv^T: its columns are
        # the rows of inv.  [3][3] holds GL_RESCALE_NORMAL's factor.
        f = inv[2] * inv[2] + inv[6] * inv[6] + inv[10] * inv[10]
        scale = 1.0 / math.sqrt(f if f >= 1e-12 else 1.0)
        out["u_normal"] = _MAT4.pack(inv[0], inv[4], inv[8], 0.0,
                                     inv[1], inv[5], inv[9], 0.0,
                                     inv[2], inv[6], inv[10], 0.0,
                                     0.0, 0.0, 0.0, scale)
    return out


def slot_matrices(modelviews, projections, max_slots, lighting):
    """u_mvp[] (and with lighting u_modelview[] and u_normal[]) for the slots.

    A flat column-major GL matrix read row-major is its transpose, and
    (P M)^T = M^T P^T, so the products below come out in the column-major
    layout GLSL wants.
    """
    k = len(modelviews)
    if k == 1:
        return single_slot_matrices(modelviews[0], projections[0], lighting)
    mv_t = np.array(modelviews, np.float64).reshape(k, 4, 4)
    p_t = np.array(projections, np.float64).reshape(k, 4, 4)
    out = {}
    mvp = np.zeros((max_slots, 4, 4), np.float32)
    np.matmul(mv_t, p_t, out=mvp[:k], casting="same_kind")
    out["u_mvp"] = mvp.tobytes()
    if lighting:
        mv = np.zeros((max_slots, 4, 4), np.float32)
        mv[:k] = mv_t
        out["u_modelview"] = mv.tobytes()
        out["u_normal"] = normal_matrices(mv_t, max_slots).tobytes()
    return out


def normal_matrices(mv_t, max_slots):
    """Per slot: the inverse transpose of the modelview in the upper 3x3 (as
    GLSL reads it) and GL_RESCALE_NORMAL's factor in [3][3].

    Mesa transforms normals by the upper 3x3 of the inverse of the whole
    modelview, transposed, and uses the identity when the modelview is
    singular.  The rescale factor is 1 / |third row of that inverse|
    (GL 2.1 section 2.11.3; Mesa's _ModelViewInvScale).
    """
    k = len(mv_t)
    m = np.transpose(mv_t, (0, 2, 1))  # the matrices themselves, row-major
    det = np.linalg.det(m)
    good = np.abs(det) > 1e-300
    inv = np.tile(np.eye(4), (k, 1, 1))
    if good.any():
        inv[good] = np.linalg.inv(m[good])
    out = np.zeros((max_slots, 4, 4), np.float32)
    # GLSL reads out[s] column-major, i.e. as out[s].T: for it to see inv^T
    # in mat3(), out[s][:3, :3] must hold inv's upper 3x3 row-major.
    out[:k, :3, :3] = inv[:, :3, :3]
    row = inv[:, 2, :3]
    f = np.sum(row * row, axis=1)
    f[f < 1e-12] = 1.0
    out[:k, 3, 3] = 1.0 / np.sqrt(f)
    return out


def _normalized(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v) if n else tuple(v)


def light_values(lt):
    """The light and light-model uniforms of a LightingState, as bytes by name."""
    amb = np.zeros((8, 4), np.float32)
    dif = np.zeros((8, 4), np.float32)
    spe = np.zeros((8, 4), np.float32)
    pos = np.zeros((8, 4), np.float32)
    half = np.zeros((8, 4), np.float32)
    spot = np.zeros((8, 4), np.float32)
    att = np.zeros((8, 4), np.float32)
    for i, light in enumerate(lt.lights):
        amb[i], dif[i], spe[i] = light.ambient, light.diffuse, light.specular
        p = light.position
        if p[3] == 0.0:
            # Directional: the unit vector towards the light, and Mesa's
            # STATE_LIGHT_HALF_VECTOR for an infinite viewer.
            d = _normalized(p[:3])
            pos[i] = d + (0.0,)
            half[i] = _normalized((d[0], d[1], d[2] + 1.0)) + (1.0,)
        else:
            # A point light at (x, y, z) / w (Mesa divides when it makes
            # STATE_LIGHT_POSITION).
            pos[i] = (p[0] / p[3], p[1] / p[3], p[2] / p[3], 1.0)
        spot[i, :3] = _normalized(light.spot_direction)
        spot[i, 3] = math.cos(math.radians(light.spot_cutoff))
        att[i] = light.attenuation + (light.spot_exponent,)
    return {
        "u_light_ambient": amb.tobytes(), "u_light_diffuse": dif.tobytes(),
        "u_light_specular": spe.tobytes(), "u_light_position": pos.tobytes(),
        "u_light_half": half.tobytes(), "u_light_spot": spot.tobytes(),
        "u_light_attenuation": att.tobytes(),
        "u_scene_ambient": np.array(lt.model_ambient, np.float32).tobytes(),
    }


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
