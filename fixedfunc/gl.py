"""The GL surface: PyOpenGL-compatible names over fixedfunc's state.

``from fixedfunc.gl import *`` gives the GL_ constants (Khronos values) and
the functions with PyOpenGL's signatures.  This module is deliberately thin:
each function checks and converts its arguments and calls into the current
context's :class:`~fixedfunc.state.State`; nothing here renders.

The vertex calls are the hot path of immediate mode.  They reach the current
context's assembler through module globals that :func:`_bind` rebinds when a
context becomes current, so a glVertex3f is one tuple and one list.extend.
"""
from . import queries as _queries
from .constants import CONSTANTS as _CONSTANTS
from .errors import NoCurrentContextError as _NoCurrentContextError

globals().update(_CONSTANTS)

_len = len


# -- the current context ---------------------------------------------------
class _NoContext:
    """Stands in for the state and the assembler lists while none is current."""

    def __getattr__(self, name):
        raise _NoCurrentContextError("fixedfunc.gl")

    def __len__(self):
        raise _NoCurrentContextError("fixedfunc.gl")


def _no_context(*args):
    raise _NoCurrentContextError("fixedfunc.gl")


_NONE = _NoContext()
_ctx = _NONE
_s = _NONE
_pos = _NONE
_vx = _col = _nrm = _tex = _no_context


def _bind(ctx):
    """Point the gl functions at ``ctx`` (None: no current context)."""
    global _ctx, _s, _pos, _vx, _col, _nrm, _tex
    if ctx is None:
        _ctx = _s = _pos = _NONE
        _vx = _col = _nrm = _tex = _no_context
        return
    asm = ctx.state.asm
    _ctx, _s, _pos = ctx, ctx.state, asm.pos
    _vx = asm.pos.extend
    _col = asm.color_log.append
    _nrm = asm.normal_log.append
    _tex = asm.texcoord_log.append


def _alias(func, name):
    """The same function under another GL name (glVertex3d is glVertex3f)."""
    code = func.__code__.replace(co_name=name)
    clone = type(func)(code, func.__globals__, name, func.__defaults__, func.__closure__)
    clone.__qualname__ = name
    clone.__doc__ = func.__doc__
    return clone


def _matrix16(m, name):
    """16 numbers from a flat or 4x4 sequence, in GL (column-major) order."""
    try:
        flat = [float(v) for row in m for v in (row if hasattr(row, "__len__") else (row,))]
    except TypeError:
        raise TypeError(f"{name} needs 16 numbers") from None
    if _len(flat) != 16:
        raise ValueError(f"{name} needs 16 numbers, got {_len(flat)}")
    return flat


# -- immediate mode --------------------------------------------------------
def glBegin(mode):
    _s.begin(mode)


def glEnd():
    _s.end()


def glVertex2f(x, y):
    _vx((x, y, 0.0, 1.0))


def glVertex3f(x, y, z):
    _vx((x, y, z, 1.0))


def glVertex4f(x, y, z, w):
    _vx((x, y, z, w))


def glVertex2fv(v):
    _vx((v[0], v[1], 0.0, 1.0))


def glVertex3fv(v):
    _vx((v[0], v[1], v[2], 1.0))


def glVertex4fv(v):
    _vx((v[0], v[1], v[2], v[3]))


def glNormal3f(nx, ny, nz):
    _nrm((_len(_pos), nx, ny, nz))


def glNormal3fv(v):
    _nrm((_len(_pos), v[0], v[1], v[2]))


# Signed integer normals and colors map to [-1, 1] as (2c + 1) / (2^b - 1)
# (GL 2.1 table 2.9), which is what Mesa's compatibility profile does.
def glNormal3b(nx, ny, nz):
    _nrm((_len(_pos), (2 * nx + 1) / 255.0, (2 * ny + 1) / 255.0, (2 * nz + 1) / 255.0))


def glNormal3bv(v):
    glNormal3b(v[0], v[1], v[2])


def glNormal3s(nx, ny, nz):
    _nrm((_len(_pos), (2 * nx + 1) / 65535.0, (2 * ny + 1) / 65535.0, (2 * nz + 1) / 65535.0))


def glNormal3sv(v):
    glNormal3s(v[0], v[1], v[2])


def glNormal3i(nx, ny, nz):
    _nrm((_len(_pos), (2 * nx + 1) / 4294967295.0, (2 * ny + 1) / 4294967295.0,
          (2 * nz + 1) / 4294967295.0))


def glNormal3iv(v):
    glNormal3i(v[0], v[1], v[2])


def glColor3f(red, green, blue):
    _col((_len(_pos), red, green, blue, 1.0))


def glColor4f(red, green, blue, alpha):
    _col((_len(_pos), red, green, blue, alpha))


def glColor3fv(v):
    _col((_len(_pos), v[0], v[1], v[2], 1.0))


def glColor4fv(v):
    _col((_len(_pos), v[0], v[1], v[2], v[3]))


def glColor3ub(red, green, blue):
    _col((_len(_pos), red / 255.0, green / 255.0, blue / 255.0, 1.0))


def glColor4ub(red, green, blue, alpha):
    _col((_len(_pos), red / 255.0, green / 255.0, blue / 255.0, alpha / 255.0))


def glColor3ubv(v):
    _col((_len(_pos), v[0] / 255.0, v[1] / 255.0, v[2] / 255.0, 1.0))


def glColor4ubv(v):
    _col((_len(_pos), v[0] / 255.0, v[1] / 255.0, v[2] / 255.0, v[3] / 255.0))


def _color_normalized(unsigned_max):
    """glColor for one integer type: (c) / max unsigned, (2c + 1) / max signed."""
    def unsigned3(red, green, blue):
        _col((_len(_pos), red / unsigned_max, green / unsigned_max, blue / unsigned_max, 1.0))

    def unsigned4(red, green, blue, alpha):
        _col((_len(_pos), red / unsigned_max, green / unsigned_max, blue / unsigned_max,
              alpha / unsigned_max))

    def signed3(red, green, blue):
        _col((_len(_pos), (2 * red + 1) / unsigned_max, (2 * green + 1) / unsigned_max,
              (2 * blue + 1) / unsigned_max, 1.0))

    def signed4(red, green, blue, alpha):
        _col((_len(_pos), (2 * red + 1) / unsigned_max, (2 * green + 1) / unsigned_max,
              (2 * blue + 1) / unsigned_max, (2 * alpha + 1) / unsigned_max))

    return unsigned3, unsigned4, signed3, signed4


glColor3us, glColor4us, glColor3s, glColor4s = _color_normalized(65535.0)
glColor3ui, glColor4ui, glColor3i, glColor4i = _color_normalized(4294967295.0)
glColor3b, glColor4b = _color_normalized(255.0)[2:]


def _vector_form(func, n, name):
    """glXxxNtv(v) in terms of glXxxNt(*v[:n])."""
    if n == 3:
        def vector(v):
            func(v[0], v[1], v[2])
    else:
        def vector(v):
            func(v[0], v[1], v[2], v[3])
    return _alias(vector, name)


def glTexCoord1f(s):
    _tex((_len(_pos), s, 0.0, 0.0, 1.0))


def glTexCoord2f(s, t):
    _tex((_len(_pos), s, t, 0.0, 1.0))


def glTexCoord3f(s, t, r):
    _tex((_len(_pos), s, t, r, 1.0))


def glTexCoord4f(s, t, r, q):
    _tex((_len(_pos), s, t, r, q))


def glTexCoord1fv(v):
    _tex((_len(_pos), v[0], 0.0, 0.0, 1.0))


def glTexCoord2fv(v):
    _tex((_len(_pos), v[0], v[1], 0.0, 1.0))


def glTexCoord3fv(v):
    _tex((_len(_pos), v[0], v[1], v[2], 1.0))


def glTexCoord4fv(v):
    _tex((_len(_pos), v[0], v[1], v[2], v[3]))


def _register_variants():
    g = globals()
    # Plain numeric types need no conversion: d, i and s are the f function.
    for base in ("glVertex2", "glVertex3", "glVertex4", "glTexCoord1", "glTexCoord2",
                 "glTexCoord3", "glTexCoord4"):
        for t in ("d", "i", "s"):
            g[base + t] = _alias(g[base + "f"], base + t)
            g[base + t + "v"] = _alias(g[base + "fv"], base + t + "v")
    g["glNormal3d"] = _alias(glNormal3f, "glNormal3d")
    g["glNormal3dv"] = _alias(glNormal3fv, "glNormal3dv")
    for n in (3, 4):
        g[f"glColor{n}d"] = _alias(g[f"glColor{n}f"], f"glColor{n}d")
        g[f"glColor{n}dv"] = _alias(g[f"glColor{n}fv"], f"glColor{n}dv")
        for t in ("b", "s", "us", "i", "ui"):
            g[f"glColor{n}{t}"] = _alias(g[f"glColor{n}{t}"], f"glColor{n}{t}")
            g[f"glColor{n}{t}v"] = _vector_form(g[f"glColor{n}{t}"], n, f"glColor{n}{t}v")


_register_variants()


def glShadeModel(mode):
    _s.set_shade_model(mode)


# -- matrices --------------------------------------------------------------
def glMatrixMode(mode):
    _s.matrix_mode(mode)


def glLoadIdentity():
    _s.load_identity()


def glLoadMatrixf(m):
    _s.load_matrix(_matrix16(m, "glLoadMatrix"))


def glMultMatrixf(m):
    _s.mult_matrix(_matrix16(m, "glMultMatrix"))


def _transpose(m):
    return [m[r * 4 + c] for c in range(4) for r in range(4)]


def glLoadTransposeMatrixf(m):
    _s.load_matrix(_transpose(_matrix16(m, "glLoadTransposeMatrix")))


def glMultTransposeMatrixf(m):
    _s.mult_matrix(_transpose(_matrix16(m, "glMultTransposeMatrix")))


def glTranslatef(x, y, z):
    _s.translate(float(x), float(y), float(z))


def glScalef(x, y, z):
    _s.scale(float(x), float(y), float(z))


def glRotatef(angle, x, y, z):
    _s.rotate(float(angle), float(x), float(y), float(z))


def glFrustum(left, right, bottom, top, zNear, zFar):
    _s.frustum(float(left), float(right), float(bottom), float(top), float(zNear), float(zFar))


def glOrtho(left, right, bottom, top, zNear, zFar):
    _s.ortho(float(left), float(right), float(bottom), float(top), float(zNear), float(zFar))


def glPushMatrix():
    _s.push_matrix()


def glPopMatrix():
    _s.pop_matrix()


for _f in ("glLoadMatrix", "glMultMatrix", "glLoadTransposeMatrix", "glMultTransposeMatrix",
           "glTranslate", "glScale", "glRotate"):
    globals()[_f + "d"] = _alias(globals()[_f + "f"], _f + "d")
del _f


# -- enables ---------------------------------------------------------------
def glEnable(cap):
    _s.set_capability(cap, True)


def glDisable(cap):
    _s.set_capability(cap, False)


def glIsEnabled(cap):
    return _s.is_enabled(cap)


# -- raster and framebuffer state -------------------------------------------
def glViewport(x, y, width, height):
    _s.set_viewport(x, y, width, height)


def glDepthRange(near_val, far_val):
    _s.set_depth_range(near_val, far_val)


def glClearColor(red, green, blue, alpha):
    _s.set_clear_color(red, green, blue, alpha)


def glClearDepth(depth):
    _s.set_clear_depth(depth)


def glClear(mask):
    _s.clear(int(mask))


def glDepthFunc(func):
    _s.set_depth_func(func)


def glDepthMask(flag):
    _s.set_depth_mask(flag)


def glBlendFunc(sfactor, dfactor):
    _s.set_blend_func(sfactor, dfactor)


def glCullFace(mode):
    _s.set_cull_face(mode)


def glFrontFace(mode):
    _s.set_front_face(mode)


def glPointSize(size):
    _s.set_point_size(float(size))


def glLineWidth(width):
    _s.set_line_width(float(width))


def glPolygonMode(face, mode):
    _s.set_polygon_mode(face, mode)


def glColorMask(red, green, blue, alpha):
    _s.set_color_mask(red, green, blue, alpha)


def glFinish():
    _s.finish()


def glFlush():
    _s.flush()


glClearDepthf = _alias(glClearDepth, "glClearDepthf")
glDepthRangef = _alias(glDepthRange, "glDepthRangef")


# -- reading back ------------------------------------------------------------
_READ_FORMATS = {  # format -> (components read, channel slice)
    int(GL_RGBA): (4, slice(0, 4)), int(GL_RGB): (3, slice(0, 3)),
    int(GL_RED): (4, slice(0, 1)), int(GL_GREEN): (4, slice(1, 2)),
    int(GL_BLUE): (4, slice(2, 3)), int(GL_ALPHA): (4, slice(3, 4)),
}
_READ_TYPES = {int(GL_UNSIGNED_BYTE): "f1", int(GL_FLOAT): "f4"}
# What GL 2.1 defines, so that the error matches Mesa's even where fixedfunc
# cannot (yet) deliver the pixels.
_GL_FORMATS = frozenset(int(v) for v in (
    GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB, GL_RGBA, GL_BGR, GL_BGRA, GL_LUMINANCE,
    GL_LUMINANCE_ALPHA, GL_DEPTH_COMPONENT))
_GL_TYPES = frozenset(int(v) for v in (
    GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT,
    GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5,
    GL_UNSIGNED_SHORT_5_6_5_REV, GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV,
    GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8,
    GL_UNSIGNED_INT_8_8_8_8_REV, GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV))


def glReadPixels(x, y, width, height, format, type, array=None, outputType=bytes):
    """Pixels from the frame, bottom row first, packed tightly (PyOpenGL's
    default transfer mode).  GL_UNSIGNED_BYTE gives bytes; GL_FLOAT a numpy
    array shaped (width, height[, components]) as PyOpenGL shapes it."""
    import numpy as np
    state = _s
    if not state.outside_begin_end():
        return None
    # Mesa's order: the size, then the format (an unknown one, or one with
    # no buffer behind it, is GL_INVALID_OPERATION), then the type.
    if width < 0 or height < 0:
        return state.error(GL_INVALID_VALUE)
    if format not in _GL_FORMATS:
        return state.error(GL_INVALID_OPERATION)
    if type not in _GL_TYPES:
        return state.error(GL_INVALID_ENUM)
    depth = format == GL_DEPTH_COMPONENT
    if (depth and type != GL_FLOAT) or (not depth and (format not in _READ_FORMATS
                                                        or type not in _READ_TYPES)):
        raise NotImplementedError(
            "fixedfunc's glReadPixels reads GL_RGBA, GL_RGB, GL_RED, GL_GREEN, GL_BLUE and "
            "GL_ALPHA as GL_UNSIGNED_BYTE or GL_FLOAT, and GL_DEPTH_COMPONENT as GL_FLOAT")
    if depth:
        data = _ctx.read_pixels(x, y, width, height, depth=True)
        return np.frombuffer(data, np.float32).reshape(width, height).copy()
    comps, channels = _READ_FORMATS[int(format)]
    dtype = _READ_TYPES[int(type)]
    raw = _ctx.read_pixels(x, y, width, height, components=comps, dtype=dtype)
    pixels = np.frombuffer(raw, np.uint8 if dtype == "f1" else np.float32)
    pixels = pixels.reshape(-1, comps)[:, channels]
    if dtype == "f1" and outputType is bytes:
        return pixels.tobytes()
    n = pixels.shape[1]
    return pixels.reshape((width, height, n) if n > 1 else (width, height)).copy()


# -- queries -----------------------------------------------------------------
def _get(pname, params, target):
    value = _queries.get(_s, pname, target)
    if params is not None and value is not None:
        import numpy as np
        np.asarray(params).reshape(-1)[: np.size(value)] = np.ravel(value)
    return value


def glGetBooleanv(pname, params=None):
    return _get(pname, params, "b")


def glGetIntegerv(pname, params=None):
    return _get(pname, params, "i")


def glGetFloatv(pname, params=None):
    return _get(pname, params, "f")


def glGetDoublev(pname, params=None):
    return _get(pname, params, "d")


def glGetError():
    return _s.get_error()


def glGetString(name):
    """GL_VERSION reports the emulated 2.1 and the core context beneath."""
    from . import __version__
    if not _s.outside_begin_end():
        return None
    info = _ctx.info
    strings = {
        int(GL_VENDOR): "fixedfunc",
        int(GL_RENDERER): info["GL_RENDERER"],
        int(GL_VERSION): f"2.1 fixedfunc {__version__} (on {info['GL_VERSION']})",
        int(GL_SHADING_LANGUAGE_VERSION): "1.20",
        int(GL_EXTENSIONS): "",
    }
    if name not in strings:
        return _s.error(GL_INVALID_ENUM)
    return strings[int(name)].encode()


__all__ = sorted(list(_CONSTANTS) + [
    _n for _n, _v in list(globals().items())
    if _n.startswith(("gl", "GL")) and callable(_v) and not _n.startswith("GL_")])
