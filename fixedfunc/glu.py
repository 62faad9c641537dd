"""The GLU matrix helpers, built on fixedfunc.gl (SGI libGLU's formulas)."""
import math

from . import gl


def gluPerspective(fovy, aspect, zNear, zFar):
    """libGLU's gluPerspective: a glMultMatrix; silently nothing when
    degenerate (zero depth range, zero sine or zero aspect), as libGLU does."""
    radians = math.radians(fovy / 2.0)
    delta_z = zFar - zNear
    sine = math.sin(radians)
    if delta_z == 0 or sine == 0 or aspect == 0:
        return
    cotangent = math.cos(radians) / sine
    m = [cotangent / aspect, 0.0, 0.0, 0.0,
         0.0, cotangent, 0.0, 0.0,
         0.0, 0.0, -(zFar + zNear) / delta_z, -1.0,
         0.0, 0.0, -2.0 * zNear * zFar / delta_z, 0.0]
    gl.glMultMatrixd(m)


def _normalize(v):
    r = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    if r == 0.0:
        return v
    return [v[0] / r, v[1] / r, v[2] / r]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def gluLookAt(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    """libGLU's gluLookAt: a rotation then a translation by -eye."""
    forward = _normalize([centerX - eyeX, centerY - eyeY, centerZ - eyeZ])
    side = _normalize(_cross(forward, [upX, upY, upZ]))
    up = _cross(side, forward)
    m = [side[0], up[0], -forward[0], 0.0,
         side[1], up[1], -forward[1], 0.0,
         side[2], up[2], -forward[2], 0.0,
         0.0, 0.0, 0.0, 1.0]
    gl.glMultMatrixf(m)
    gl.glTranslated(-eyeX, -eyeY, -eyeZ)


def gluOrtho2D(left, right, bottom, top):
    gl.glOrtho(left, right, bottom, top, -1.0, 1.0)
