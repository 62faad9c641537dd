"""gluCylinder, gluDisk, gluPartialDisk and gluSphere.

The same primitives, vertex order, normals and texture coordinates as SGI's
libGLU (quad.c), computed in the same single precision: every value the C
code keeps in a GLfloat goes through ``_f`` where it does.  Where libGLU
reads a cache it never filled (flat normals for the point style, and for
the sphere's and cylinder's silhouette) this fills the cache the obvious
way instead of reproducing stack garbage.
"""
import math

from .gl import _unchecked as gl
from .matrix import f32 as _f

# glu.h
GLU_FALSE, GLU_TRUE = 0, 1
GLU_VERSION, GLU_EXTENSIONS = 100800, 100801
GLU_INVALID_ENUM, GLU_INVALID_VALUE = 100900, 100901
GLU_OUT_OF_MEMORY, GLU_INCOMPATIBLE_GL_VERSION, GLU_INVALID_OPERATION = 100902, 100903, 100904
GLU_SMOOTH, GLU_FLAT, GLU_NONE = 100000, 100001, 100002
GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE = 100010, 100011, 100012, 100013
GLU_OUTSIDE, GLU_INSIDE = 100020, 100021
GLU_ERROR = 100103

_PI = 3.14159265358979323846
_CACHE_SIZE = 240  # libGLU's cache of sines and cosines
# libGLU's SIN and COS: the double-precision sin and cos of the (float)
# angle; where the result is kept in a GLfloat, callers round it.
_S = math.sin
_C = math.cos


class GLUquadric:
    """gluNewQuadric's object: how quadrics are drawn."""

    def __init__(self):
        self.normals = GLU_SMOOTH
        self.texture = False
        self.orientation = GLU_OUTSIDE
        self.draw_style = GLU_FILL
        self.error_callback = None

    def error(self, which):
        if self.error_callback is not None:
            self.error_callback(which)


GLUquadricObj = GLUquadric


def gluNewQuadric():
    return GLUquadric()


def gluDeleteQuadric(quad):
    pass


def gluQuadricCallback(quad, which, callback):
    if which != GLU_ERROR:
        return quad.error(GLU_INVALID_ENUM)
    quad.error_callback = callback


def gluQuadricNormals(quad, normal):
    if normal not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        return quad.error(GLU_INVALID_ENUM)
    quad.normals = normal


def gluQuadricTexture(quad, texture):
    quad.texture = bool(texture)


def gluQuadricOrientation(quad, orientation):
    if orientation not in (GLU_OUTSIDE, GLU_INSIDE):
        return quad.error(GLU_INVALID_ENUM)
    quad.orientation = orientation


def gluQuadricDrawStyle(quad, draw):
    if draw not in (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE):
        return quad.error(GLU_INVALID_ENUM)
    quad.draw_style = draw




def gluCylinder(quad, base, top, height, slices, stacks):
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        return quad.error(GLU_INVALID_VALUE)
    delta = _f(base - top)
    length = _f(math.sqrt(_f(delta * delta) + height * height))
    if length == 0.0:
        return quad.error(GLU_INVALID_VALUE)
    z_normal = _f(delta / length)
    xy = _f(height / length)
    if quad.orientation != GLU_OUTSIDE:
        xy_sign = -1.0
    else:
        xy_sign = 1.0
    sin1, cos1, sin2, cos2, sin3, cos3 = [], [], [], [], [], []
    for i in range(slices):
        angle = _f(2 * _PI * i / slices)
        s, c = _S(angle), _C(angle)
        sin2.append(_f(xy_sign * xy * s))
        cos2.append(_f(xy_sign * xy * c))
        sin1.append(_f(s))
        cos1.append(_f(c))
        angle3 = _f(2 * _PI * (i - 0.5) / slices)
        sin3.append(_f(xy_sign * xy * _S(angle3)))
        cos3.append(_f(xy_sign * xy * _C(angle3)))
    for cache in (sin1, cos1, sin2, cos2, sin3, cos3):
        cache.append(cache[0])
    normals, texture, outside = quad.normals, quad.texture, quad.orientation == GLU_OUTSIDE

    def face_normal(i):
        if normals == GLU_FLAT:
            gl.glNormal3f(sin3[i], cos3[i], z_normal)
        elif normals == GLU_SMOOTH:
            gl.glNormal3f(sin2[i], cos2[i], z_normal)

    def radius_at(j):
        return _f(base - _f(delta * _f(j / stacks)))

    def tex(i, j):
        if texture:
            gl.glTexCoord2f(_f(1 - _f(i / slices)), _f(j / stacks))

    style = quad.draw_style
    if style == GLU_FILL:
        for j in range(stacks):
            z_low, z_high = _f(j * height / stacks), _f((j + 1) * height / stacks)
            r_low, r_high = radius_at(j), radius_at(j + 1)
            gl.glBegin(gl.GL_QUAD_STRIP)
            for i in range(slices + 1):
                face_normal(i)
                low = (_f(r_low * sin1[i]), _f(r_low * cos1[i]), z_low)
                high = (_f(r_high * sin1[i]), _f(r_high * cos1[i]), z_high)
                if outside:
                    tex(i, j)
                    gl.glVertex3f(*low)
                    tex(i, j + 1)
                    gl.glVertex3f(*high)
                else:
                    tex(i, j + 1)
                    gl.glVertex3f(*high)
                    tex(i, j)
                    gl.glVertex3f(*low)
            gl.glEnd()
    elif style == GLU_POINT:
        gl.glBegin(gl.GL_POINTS)
        for i in range(slices):
            if normals != GLU_NONE:
                gl.glNormal3f(sin2[i], cos2[i], z_normal)
            for j in range(stacks + 1):
                z, r = _f(j * height / stacks), radius_at(j)
                tex(i, j)
                gl.glVertex3f(_f(r * sin1[i]), _f(r * cos1[i]), z)
        gl.glEnd()
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        rings = list(range(1, stacks)) if style == GLU_LINE else []
        for j in rings + [0, stacks]:
            z, r = _f(j * height / stacks), radius_at(j)
            gl.glBegin(gl.GL_LINE_STRIP)
            for i in range(slices + 1):
                face_normal(i)
                tex(i, j)
                gl.glVertex3f(_f(r * sin1[i]), _f(r * cos1[i]), z)
            gl.glEnd()
        for i in range(slices):
            if normals != GLU_NONE:
                gl.glNormal3f(sin2[i], cos2[i], 0.0)
            gl.glBegin(gl.GL_LINE_STRIP)
            for j in range(stacks + 1):
                z, r = _f(j * height / stacks), radius_at(j)
                tex(i, j)
                gl.glVertex3f(_f(r * sin1[i]), _f(r * cos1[i]), z)
            gl.glEnd()


def gluDisk(quad, inner, outer, slices, loops):
    gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0)


def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep):
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        return quad.error(GLU_INVALID_VALUE)
    if sweep < -360.0:
        sweep = 360.0  # (sic: libGLU does this)
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start += sweep
        sweep = -sweep
    slices2 = slices if sweep == 360.0 else slices + 1
    delta = _f(outer - inner)
    offset = _f(start / 180.0 * _PI)
    sin1, cos1 = [], []
    for i in range(slices + 1):
        angle = _f(offset + ((_PI * sweep) / 180.0) * i / slices)
        sin1.append(_f(_S(angle)))
        cos1.append(_f(_C(angle)))
    if sweep == 360.0:
        sin1[slices], cos1[slices] = sin1[0], cos1[0]
    if quad.normals != GLU_NONE:
        gl.glNormal3f(0.0, 0.0, 1.0 if quad.orientation == GLU_OUTSIDE else -1.0)
    texture, outside = quad.texture, quad.orientation == GLU_OUTSIDE

    def radius_at(j):
        return _f(outer - _f(delta * _f(j / loops)))

    def vertex(r, i, t):
        if texture:
            gl.glTexCoord2f(_f(_f(t * sin1[i]) + 0.5), _f(_f(t * cos1[i]) + 0.5))
        gl.glVertex3f(_f(r * sin1[i]), _f(r * cos1[i]), 0.0)

    def tex_radius(r):
        return _f(r / outer / 2) if texture else 0.0

    style = quad.draw_style
    if style == GLU_FILL:
        if inner == 0.0:
            finish = loops - 1
            gl.glBegin(gl.GL_TRIANGLE_FAN)
            if texture:
                gl.glTexCoord2f(0.5, 0.5)
            gl.glVertex3f(0.0, 0.0, 0.0)
            r = _f(outer - _f(delta * _f((loops - 1) / loops)))
            t = tex_radius(r)
            order = range(slices, -1, -1) if outside else range(slices + 1)
            for i in order:
                vertex(r, i, t)
            gl.glEnd()
        else:
            finish = loops
        for j in range(finish):
            r_low, r_high = radius_at(j), radius_at(j + 1)
            t_low, t_high = tex_radius(r_low), tex_radius(r_high)
            gl.glBegin(gl.GL_QUAD_STRIP)
            for i in range(slices + 1):
                if outside:
                    vertex(r_low, i, t_low)
                    vertex(r_high, i, t_high)
                else:
                    vertex(r_high, i, t_high)
                    vertex(r_low, i, t_low)
            gl.glEnd()
    elif style == GLU_POINT:
        gl.glBegin(gl.GL_POINTS)
        for i in range(slices2):
            for j in range(loops + 1):
                r = radius_at(j)
                vertex(r, i, tex_radius(r))
        gl.glEnd()
    elif style == GLU_LINE:
        if inner == outer:
            gl.glBegin(gl.GL_LINE_STRIP)
            for i in range(slices + 1):
                if texture:
                    gl.glTexCoord2f(_f(_f(sin1[i] / 2) + 0.5), _f(_f(cos1[i] / 2) + 0.5))
                gl.glVertex3f(_f(inner * sin1[i]), _f(inner * cos1[i]), 0.0)
            gl.glEnd()
            return
        for j in range(loops + 1):
            r = radius_at(j)
            t = tex_radius(r)
            gl.glBegin(gl.GL_LINE_STRIP)
            for i in range(slices + 1):
                vertex(r, i, t)
            gl.glEnd()
        for i in range(slices2):
            gl.glBegin(gl.GL_LINE_STRIP)
            for j in range(loops + 1):
                r = radius_at(j)
                vertex(r, i, tex_radius(r))
            gl.glEnd()
    elif style == GLU_SILHOUETTE:
        if sweep < 360.0:
            for i in (0, slices):
                gl.glBegin(gl.GL_LINE_STRIP)
                for j in range(loops + 1):
                    r = radius_at(j)
                    vertex(r, i, tex_radius(r))
                gl.glEnd()
        for j in (0, loops):
            r = radius_at(j)
            t = tex_radius(r)
            gl.glBegin(gl.GL_LINE_STRIP)
            for i in range(slices + 1):
                vertex(r, i, t)
            gl.glEnd()
            if inner == outer:
                break


def gluSphere(quad, radius, slices, stacks):
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if stacks >= _CACHE_SIZE:
        stacks = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or radius < 0.0:
        return quad.error(GLU_INVALID_VALUE)
    sign = 1.0 if quad.orientation == GLU_OUTSIDE else -1.0
    n_a = max(slices, stacks) + 1  # libGLU indexes the slice caches by stacks once
    sin1a = [_f(_S(_f(2 * _PI * i / slices))) for i in range(n_a)]
    cos1a = [_f(_C(_f(2 * _PI * i / slices))) for i in range(n_a)]
    sin3a = [_f(_S(_f(2 * _PI * (i - 0.5) / slices))) for i in range(n_a)]
    cos3a = [_f(_C(_f(2 * _PI * (i - 0.5) / slices))) for i in range(n_a)]
    sin1a[slices], cos1a[slices] = sin1a[0], cos1a[0]
    sin3a[slices], cos3a[slices] = sin3a[0], cos3a[0]
    sin2a, cos2a = sin1a, cos1a
    sin1b, cos1b, sin2b, cos2b, sin3b, cos3b = [], [], [], [], [], []
    for j in range(stacks + 1):
        angle = _f(_PI * j / stacks)
        s, c = _S(angle), _C(angle)
        sin2b.append(_f(sign * s))
        cos2b.append(_f(sign * c))
        sin1b.append(_f(radius * s))
        cos1b.append(_f(radius * c))
        angle3 = _f(_PI * (j - 0.5) / stacks)
        sin3b.append(_f(sign * _S(angle3)))
        cos3b.append(_f(sign * _C(angle3)))
    sin1b[0] = 0.0  # make sure it comes to a point
    sin1b[stacks] = 0.0
    normals, texture, outside = quad.normals, quad.texture, quad.orientation == GLU_OUTSIDE

    def tex(i, j):
        if texture:
            gl.glTexCoord2f(_f(1 - _f(i / slices)), _f(1 - _f(j / stacks)))

    style = quad.draw_style
    if style == GLU_FILL:
        if not texture:
            start, finish = 1, stacks - 1
            # The caps as triangle fans: the low end (j = 0) first.
            for end in (0, 1):
                ring = 1 if end == 0 else stacks - 1
                s2, z_high = sin1b[ring], cos1b[ring]
                if normals == GLU_FLAT:
                    k = 1 if end == 0 else stacks
                    s3, c3 = sin3b[k], cos3b[k]
                elif normals == GLU_SMOOTH:
                    s3, c3 = sin2b[ring], cos2b[ring]
                    apex = 0 if end == 0 else stacks
                    gl.glNormal3f(_f(sin2a[apex] * sin2b[apex]), _f(cos2a[apex] * sin2b[apex]),
                                  cos2b[apex])
                gl.glBegin(gl.GL_TRIANGLE_FAN)
                gl.glVertex3f(0.0, 0.0, radius if end == 0 else -radius)
                downward = outside if end == 0 else not outside
                order = range(slices, -1, -1) if downward else range(slices + 1)
                for i in order:
                    if normals == GLU_SMOOTH:
                        gl.glNormal3f(_f(sin2a[i] * s3), _f(cos2a[i] * s3), c3)
                    elif normals == GLU_FLAT:
                        if downward:
                            if i != slices:
                                gl.glNormal3f(_f(sin3a[i + 1] * s3), _f(cos3a[i + 1] * s3), c3)
                        else:
                            gl.glNormal3f(_f(sin3a[i] * s3), _f(cos3a[i] * s3), c3)
                    gl.glVertex3f(_f(s2 * sin1a[i]), _f(s2 * cos1a[i]), z_high)
                gl.glEnd()
        else:
            start, finish = 0, stacks
        for j in range(start, finish):
            z_low, z_high = cos1b[j], cos1b[j + 1]
            s1, s2 = sin1b[j], sin1b[j + 1]
            if normals == GLU_FLAT:
                s4, c4 = sin3b[j + 1], cos3b[j + 1]
            elif normals == GLU_SMOOTH:
                if outside:
                    s3, c3, s4, c4 = sin2b[j + 1], cos2b[j + 1], sin2b[j], cos2b[j]
                else:
                    s3, c3, s4, c4 = sin2b[j], cos2b[j], sin2b[j + 1], cos2b[j + 1]
            gl.glBegin(gl.GL_QUAD_STRIP)
            for i in range(slices + 1):
                if normals == GLU_SMOOTH:
                    gl.glNormal3f(_f(sin2a[i] * s3), _f(cos2a[i] * s3), c3)
                if outside:
                    tex(i, j + 1)
                    gl.glVertex3f(_f(s2 * sin1a[i]), _f(s2 * cos1a[i]), z_high)
                else:
                    tex(i, j)
                    gl.glVertex3f(_f(s1 * sin1a[i]), _f(s1 * cos1a[i]), z_low)
                if normals == GLU_SMOOTH:
                    gl.glNormal3f(_f(sin2a[i] * s4), _f(cos2a[i] * s4), c4)
                elif normals == GLU_FLAT:
                    gl.glNormal3f(_f(sin3a[i] * s4), _f(cos3a[i] * s4), c4)
                if outside:
                    tex(i, j)
                    gl.glVertex3f(_f(s1 * sin1a[i]), _f(s1 * cos1a[i]), z_low)
                else:
                    tex(i, j + 1)
                    gl.glVertex3f(_f(s2 * sin1a[i]), _f(s2 * cos1a[i]), z_high)
            gl.glEnd()
    elif style == GLU_POINT:
        gl.glBegin(gl.GL_POINTS)
        for j in range(stacks + 1):
            s1, c1 = sin1b[j], cos1b[j]
            s2, c2 = sin2b[j], cos2b[j]
            for i in range(slices):
                if normals != GLU_NONE:
                    gl.glNormal3f(_f(sin2a[i] * s2), _f(cos2a[i] * s2), c2)
                tex(i, j)
                gl.glVertex3f(_f(s1 * sin1a[i]), _f(s1 * cos1a[i]), c1)
        gl.glEnd()
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        for j in range(1, stacks):
            s1, c1 = sin1b[j], cos1b[j]
            s2, c2 = sin2b[j], cos2b[j]
            gl.glBegin(gl.GL_LINE_STRIP)
            for i in range(slices + 1):
                if normals == GLU_FLAT:
                    gl.glNormal3f(_f(sin3a[i] * s2), _f(cos3a[i] * s2), c2)
                elif normals == GLU_SMOOTH:
                    gl.glNormal3f(_f(sin2a[i] * s2), _f(cos2a[i] * s2), c2)
                tex(i, j)
                gl.glVertex3f(_f(s1 * sin1a[i]), _f(s1 * cos1a[i]), c1)
            gl.glEnd()
        for i in range(slices):
            s1, c1 = sin1a[i], cos1a[i]
            s2, c2 = sin2a[i], cos2a[i]
            gl.glBegin(gl.GL_LINE_STRIP)
            for j in range(stacks + 1):
                if normals == GLU_FLAT:
                    gl.glNormal3f(_f(s2 * sin3b[j]), _f(c2 * sin3b[j]), cos3b[j])
                elif normals == GLU_SMOOTH:
                    gl.glNormal3f(_f(s2 * sin2b[j]), _f(c2 * sin2b[j]), cos2b[j])
                tex(i, j)
                gl.glVertex3f(_f(s1 * sin1b[j]), _f(c1 * sin1b[j]), cos1b[j])
            gl.glEnd()
