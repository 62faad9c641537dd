"""GLU on fixedfunc.gl: the matrix helpers, projection and the quadrics.

Written from what SGI's libGLU (the one Mesa ships) does, so the results
match it: the quadrics emit the same primitives with the same vertices,
normals and texture coordinates, in the same order.  libGLU computes them
in single precision (GLfloat caches and temporaries); so does this module,
rounding where the C code stores to a GLfloat (``_f``), so that vertices are
equal to the last bit.
"""
import math

from . import matrix
from .gl import _checked
from .gl import _unchecked as gl
from .raster import _vector
from .glu_mipmap import *  # noqa: F401,F403  gluScaleImage, gluBuild*Mipmap*
from .glu_nurbs import *  # noqa: F401,F403  gluNewNurbsRenderer, gluNurbsCurve, ...
from .glu_tess import *  # noqa: F401,F403  the tessellator (gluNewTess, gluTess*)

from .glu_quadrics import (GLU_ERROR, GLU_EXTENSIONS, GLU_FALSE, GLU_FILL,  # noqa: F401
                        GLU_FLAT, GLU_INCOMPATIBLE_GL_VERSION, GLU_INSIDE, GLU_INVALID_ENUM,
                        GLU_INVALID_OPERATION, GLU_INVALID_VALUE, GLU_LINE, GLU_NONE,
                        GLU_OUT_OF_MEMORY, GLU_OUTSIDE, GLU_POINT, GLU_SILHOUETTE, GLU_SMOOTH,
                        GLU_TRUE, GLU_VERSION, GLUquadric, GLUquadricObj, _f, _PI,
                        gluCylinder, gluDeleteQuadric, gluDisk, gluNewQuadric, gluPartialDisk,
                        gluQuadricCallback, gluQuadricDrawStyle, gluQuadricNormals,
                        gluQuadricOrientation, gluQuadricTexture, gluSphere)
from . import constants as _constants, errors as _errors


# -- matrices -----------------------------------------------------------------
def gluPerspective(fovy, aspect, zNear, zFar):
    """A glMultMatrix; silently nothing when degenerate (zero depth range,
    zero sine or zero aspect), as libGLU does."""
    radians = fovy / 2.0 * _PI / 180.0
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
    """libGLU's normalize() on a float[3]: the sum of squares in float, its
    square root rounded to a float, then three float divisions."""
    r = _f(math.sqrt(_f(_f(_f(v[0] * v[0]) + _f(v[1] * v[1])) + _f(v[2] * v[2]))))
    if r == 0.0:
        return v
    return [_f(v[0] / r), _f(v[1] / r), _f(v[2] / r)]


def _cross(a, b):
    """libGLU's cross() on float[3]s: each product and difference a float."""
    return [_f(_f(a[1] * b[2]) - _f(a[2] * b[1])), _f(_f(a[2] * b[0]) - _f(a[0] * b[2])),
            _f(_f(a[0] * b[1]) - _f(a[1] * b[0]))]


def gluLookAt(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    """libGLU's gluLookAt: the rotation in GLfloat, then glMultMatrixf(m) and
    glTranslated(-eye), which the matrix stacks form as Mesa does."""
    forward = [_f(centerX - eyeX), _f(centerY - eyeY), _f(centerZ - eyeZ)]
    up = [_f(upX), _f(upY), _f(upZ)]
    forward = _normalize(forward)
    side = _normalize(_cross(forward, up))
    up = _cross(side, forward)
    m = [side[0], up[0], -forward[0], 0.0,
         side[1], up[1], -forward[1], 0.0,
         side[2], up[2], -forward[2], 0.0,
         0.0, 0.0, 0.0, 1.0]
    gl.glMultMatrixf(m)
    gl.glTranslated(-eyeX, -eyeY, -eyeZ)


def gluOrtho2D(left, right, bottom, top):
    gl.glOrtho(left, right, bottom, top, -1.0, 1.0)


def gluPickMatrix(x, y, deltaX, deltaY, viewport):
    """Restrict drawing to a deltaX x deltaY region around (x, y)."""
    viewport = _vector(viewport, 4, "i")
    if deltaX <= 0 or deltaY <= 0:
        return
    vx, vy, vw, vh = (viewport[0], viewport[1], viewport[2], viewport[3])
    gl.glTranslatef((vw - 2 * (x - vx)) / deltaX, (vh - 2 * (y - vy)) / deltaY, 0)
    gl.glScalef(vw / deltaX, vh / deltaY, 1.0)


def _mat(m):
    """A 16-element column-major list from a flat or 4x4 matrix."""
    flat = []
    for row in m:
        if hasattr(row, "__len__"):
            flat.extend(float(v) for v in row)
        else:
            flat.append(float(row))
    return flat


def _mult_vec(m, v):
    return [v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i]
            for i in range(4)]


def _mult_mat(a, b):
    """libGLU's __gluMultMatricesd: r = a * b (as it defines the order)."""
    return [a[i * 4 + 0] * b[0 * 4 + j] + a[i * 4 + 1] * b[1 * 4 + j]
            + a[i * 4 + 2] * b[2 * 4 + j] + a[i * 4 + 3] * b[3 * 4 + j]
            for i in range(4) for j in range(4)]


def _matrices(model, proj, view):
    if model is None:
        model = gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)
    if proj is None:
        proj = gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)
    if view is None:
        view = gl.glGetIntegerv(gl.GL_VIEWPORT)
    return _mat(model), _mat(proj), [float(v) for v in view]


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """Object to window coordinates: (winX, winY, winZ).  As PyOpenGL, the
    matrices and viewport default to the current ones, and a failure raises
    ValueError."""
    model, proj, view = _matrices(model, proj, view)
    v = _mult_vec(proj, _mult_vec(model, [objX, objY, objZ, 1.0]))
    if v[3] == 0.0:
        raise ValueError("Projection failed!")
    x, y, z = (v[0] / v[3]) * 0.5 + 0.5, (v[1] / v[3]) * 0.5 + 0.5, (v[2] / v[3]) * 0.5 + 0.5
    return x * view[2] + view[0], y * view[3] + view[1], z


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """Window to object coordinates: (objX, objY, objZ)."""
    model, proj, view = _matrices(model, proj, view)
    final = matrix.inverse(_mult_mat(model, proj))  # __gluInvertMatrixd
    if final is None:
        raise ValueError("Projection failed!")
    v = [(winX - view[0]) / view[2], (winY - view[1]) / view[3], winZ, 1.0]
    v = [c * 2 - 1 for c in v[:3]] + [1.0]
    out = _mult_vec(final, v)
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return out[0] / out[3], out[1] / out[3], out[2] / out[3]


def gluUnProject4(winX, winY, winZ, clipW, model=None, proj=None, view=None, near=0.0, far=1.0):
    """libGLU's: window coordinates and clip w, the depth range ``near``..``far``,
    to (objX, objY, objZ, objW), not divided by w."""
    model, proj, view = _matrices(model, proj, view)
    final = matrix.inverse(_mult_mat(model, proj))  # __gluInvertMatrixd
    if final is None:
        raise ValueError("Projection failed!")
    v = [(winX - view[0]) / view[2], (winY - view[1]) / view[3],
         (winZ - near) / (far - near)]
    out = _mult_vec(final, [c * 2 - 1 for c in v] + [float(clipW)])
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return out[0], out[1], out[2], out[3]


# -- the strings ------------------------------------------------------------------
_GLU_STRINGS = {GLU_VERSION: b"1.3",
                GLU_EXTENSIONS: b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess "}


def gluGetString(name):
    """libGLU 9.0's strings (None for any other name, its NULL)."""
    return _GLU_STRINGS.get(int(name))


def gluCheckExtension(extName, extString):
    """libGLU's: whether ``extName`` is one of the words (split at spaces) of
    ``extString``; 1 or 0, a GLboolean (PyOpenGL encodes str arguments)."""
    if extString is None:
        return 0
    if isinstance(extName, str):
        extName = extName.encode()
    if isinstance(extString, str):
        extString = extString.encode()
    return 1 if bytes(extName) in bytes(extString).split(b" ") else 0


# -- error strings ----------------------------------------------------------------
_ERRORS = {
    _errors.GL_NO_ERROR: b"no error", _errors.GL_INVALID_ENUM: b"invalid enumerant",
    _errors.GL_INVALID_VALUE: b"invalid value", _errors.GL_INVALID_OPERATION: b"invalid operation",
    _errors.GL_STACK_OVERFLOW: b"stack overflow", _errors.GL_STACK_UNDERFLOW: b"stack underflow",
    _errors.GL_OUT_OF_MEMORY: b"out of memory",
    _constants.GL_INVALID_FRAMEBUFFER_OPERATION: b"invalid framebuffer operation",
    GLU_INVALID_ENUM: b"invalid enumerant", GLU_INVALID_VALUE: b"invalid value",
    GLU_OUT_OF_MEMORY: b"out of memory", GLU_INCOMPATIBLE_GL_VERSION: b"incompatible gl version",
    GLU_INVALID_OPERATION: b"invalid operation",
}
# The tessellator's and the NURBS library's messages, as libGLU has them.
_TESS_ERRORS = (b"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
                b"gluTessBeginContour() must precede a gluTessEndContour()",
                b"gluTessEndPolygon() must follow a gluTessBeginPolygon()",
                b"gluTessEndContour() must follow a gluTessBeginContour()",
                b"a coordinate is too large", b"need combine callback")
_NURBS_ERRORS = (
    b"spline order un-supported", b"too few knots", b"valid knot range is empty",
    b"decreasing knot sequence knot", b"knot multiplicity greater than order of spline",
    b"gluEndCurve() must follow gluBeginCurve()", b"gluBeginCurve() must precede gluEndCurve()",
    b"missing or extra geometric data", b"can't draw piecewise linear trimming curves",
    b"missing or extra domain data", b"missing or extra domain data",
    b"gluEndTrim() must precede gluEndSurface()",
    b"gluBeginSurface() must precede gluEndSurface()",
    b"curve of improper type passed as trim curve",
    b"gluBeginSurface() must precede gluBeginTrim()", b"gluEndTrim() must follow gluBeginTrim()",
    b"gluBeginTrim() must precede gluEndTrim()", b"invalid or missing trim curve",
    b"gluBeginTrim() must precede gluPwlCurve()",
    b"piecewise linear trimming curve referenced twice",
    b"piecewise linear trimming curve and nurbs curve mixed",
    b"improper usage of trim data type", b"nurbs curve referenced twice",
    b"nurbs curve and piecewise linear trimming curve mixed", b"nurbs surface referenced twice",
    b"invalid property", b"gluEndSurface() must follow gluBeginSurface()",
    b"intersecting or misoriented trim curves", b"intersecting trim curves", b"UNUSED",
    b"unconnected trim curves", b"unknown knot error", b"negative vertex count encountered",
    b"negative byte-stride encounteed", b"unknown type descriptor",
    b"null control point reference", b"duplicate point on piecewise linear trimming curve")
_ERRORS.update({100151 + i: s for i, s in enumerate(_TESS_ERRORS)})
_ERRORS.update({100251 + i: s for i, s in enumerate(_NURBS_ERRORS)})


def gluErrorString(errCode):
    """The message for a GL or GLU error code (None for an unknown one)."""
    return _ERRORS.get(int(errCode))


# The scalar arguments as PyOpenGL's ctypes functions take them (GLdouble:
# ints, floats, GLdouble instances, numpy scalars; else a ctypes.ArgumentError
# at the call), converted by fixedfunc.gl's scheme (gl._checked).
for _name, _codes in (("gluPerspective", "dddd"), ("gluLookAt", "ddddddddd"),
                      ("gluOrtho2D", "dddd"), ("gluPickMatrix", "dddd*"),
                      ("gluProject", "ddd***"), ("gluUnProject", "ddd***"),
                      ("gluUnProject4", "dddd***dd"), ("gluTessProperty", "*Id"),
                      ("gluTessNormal", "*ddd"), ("gluGetTessProperty", "*I*")):
    globals()[_name] = _checked(globals()[_name], False, _codes, check=False)
del _name, _codes

__all__ = sorted(n for n in list(globals()) if n.startswith(("glu", "GLU")))
