"""GLUT's geometric objects, vertex for vertex as freeglut 3.4 draws them.

glutSolidSphere, glutWireTorus, glutSolidTeapot and the rest make the same
GL calls as freeglut 3.4 in a compatibility context (its fghDrawGeometry
{Solid,Wire}11): they enable the vertex and normal arrays, point them at
float32 vertex and normal arrays, draw them with glDrawArrays or
glDrawElements (GLushort indices) in freeglut's primitives and order
(triangle strips, triangles, line loops, line strips, lines), and disable
the arrays again.  So the objects work in display lists, and render as
freeglut's do on Mesa, edge for edge.

The arrays are computed the way freeglut computes them (fg_geometry.c,
fg_teapot.c), in the same single precision and operation order, so that
every vertex and normal is equal to the last bit: freeglut's circle tables
are the double sin/cos of a float angle, rounded to float; the rest is float
arithmetic.  Each argument set's arrays are built once and cached.

The arguments are handled as PyOpenGL's ctypes functions handle them
(GLdouble, GLint and GLdouble[3] parameters; too few arguments, a wrong type:
the same TypeError and ctypes.ArgumentError; keywords ignored).  What freeglut
does with odd values is done too: nothing drawn for zero slices, the
16-bit index wrap-around past 65535 vertices (with freeglut's warning), and
where freeglut gives up (a negative slice count makes it fail to allocate
memory) its message and exit status, as ``SystemExit(1)``.

``fixedfunc.glut`` sets the hooks below when it is imported: ``_error``/
``_warning`` (fgError and fgWarning, printf-style ``(fmt, *args)``, which
honour glutInitErrorFunc and glutInitWarningFunc), ``_program_name``
(glutInit's argv[0], which freeglut puts in its messages), ``_visualize_normals``
(the current window's GLUT_GEOMETRY_VISUALIZE_NORMALS: solids then draw their
normals as lines, as freeglut does) and ``_check_init`` (freeglut exits when
glutInit was not called).  Without it the objects draw in any current
fixedfunc context.  Where freeglut's error handler returns from a failed
allocation, freeglut goes on with NULL arrays and crashes; here nothing is
drawn.
"""
import ctypes
import math
import struct
import sys

import numpy as np

from .gl import _unchecked as _gl
from .constants import (GL_CURRENT_COLOR, GL_FLOAT, GL_LINE_LOOP, GL_LINE_STRIP, GL_LINES,
                        GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_TRIANGLE_STRIP, GL_TRIANGLES,
                        GL_UNSIGNED_SHORT, GL_VERTEX_ARRAY)

__all__ = [
    "glutSolidCone", "glutSolidCube", "glutSolidCylinder", "glutSolidDodecahedron",
    "glutSolidIcosahedron", "glutSolidOctahedron", "glutSolidRhombicDodecahedron",
    "glutSolidSierpinskiSponge", "glutSolidSphere", "glutSolidTeacup", "glutSolidTeapot",
    "glutSolidTeaspoon", "glutSolidTetrahedron", "glutSolidTorus",
    "glutWireCone", "glutWireCube", "glutWireCylinder", "glutWireDodecahedron",
    "glutWireIcosahedron", "glutWireOctahedron", "glutWireRhombicDodecahedron",
    "glutWireSierpinskiSponge", "glutWireSphere", "glutWireTeacup", "glutWireTeapot",
    "glutWireTeaspoon", "glutWireTetrahedron", "glutWireTorus",
]


_f = np.float32
_PI_F = _f(math.pi)                 # (GLfloat)M_PI
_MAX_ALLOCATION = 1 << 32           # a malloc this large is taken as failing (see _alloc)


# -- freeglut's messages ------------------------------------------------------
_program_name = None


def _say(fmt, *args):
    """fgWarning, without fixedfunc.glut."""
    name = f"({_program_name}): " if _program_name else ""
    sys.stderr.write(f"freeglut {name}{fmt % args if args else fmt}\n")


def _default_error(fmt, *args):
    """fgError, without fixedfunc.glut: the message, then exit(1)."""
    _say(fmt, *args)
    raise SystemExit(1)


_error = _default_error
_warning = _say


def _visualize_normals():
    """The current window's GLUT_GEOMETRY_VISUALIZE_NORMALS option."""
    return False


#: freeglut's FREEGLUT_EXIT_IF_NOT_INITIALISED, called with the function's
#: name after its arguments are converted; None: draw without glutInit.
_check_init = None


def _i32(n):
    """n as C's int arithmetic leaves it (wrapping at 32 bits)."""
    return (n + 0x80000000) % 0x100000000 - 0x80000000


def _alloc(count, item_size, where):
    """freeglut's ``malloc(count * sizeof(item))``, with ``count`` a C int:
    a negative count becomes a huge size_t and malloc fails, and freeglut
    gives up.  Requests past 4 GiB are taken as failing too, rather than
    trying to build arrays that large here."""
    if count < 0 or count * item_size > _MAX_ALLOCATION:
        _error(f"Failed to allocate memory in {where}")
        raise _GaveUp       # the error handler returned


class _GaveUp(Exception):
    """An allocation failed and glutInitErrorFunc's handler returned."""


def _indices(values):
    """GLushort indices: C stores each int modulo 2^16."""
    return (np.asarray(values, np.int64).reshape(-1) & 0xFFFF).astype(np.uint16)


# -- arguments, as PyOpenGL's ctypes functions take them ------------------------
_FLOAT_BITS = struct.Struct("f")
_DOUBLE3_BITS = struct.Struct("3d")


def _argument_error(n, exc):
    return ctypes.ArgumentError(f"argument {n}: {type(exc).__name__}: {exc}")


def _double_as_float(value, n):
    """A GLdouble argument, then (GLfloat) as freeglut casts it: its 4 bytes
    (a cache key that tells -0.0 and NaN apart)."""
    try:
        ctypes.c_double.from_param(value)
    except Exception as exc:
        raise _argument_error(n, exc) from None
    try:
        return _FLOAT_BITS.pack(float(value))
    except OverflowError:       # beyond float range: C's cast gives an infinity
        return _FLOAT_BITS.pack(math.copysign(math.inf, float(value)))


def _int(value, n):
    """A GLint argument, truncated to 32 bits as ctypes passes it."""
    try:
        ctypes.c_int.from_param(value)
    except Exception as exc:
        raise _argument_error(n, exc) from None
    return ctypes.c_int(value).value


def _flatten(value):
    """A nested sequence's numbers, in order."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__"):
        return [value]
    return [x for item in value for x in _flatten(item)]


def _double3(value, n):
    """PyOpenGL's GLdoubleArray argument (a sequence, nested ones too, or a
    float64 array), of which freeglut reads three doubles: their bytes."""
    if isinstance(value, np.ndarray):
        if value.dtype != np.float64:
            raise ctypes.ArgumentError(
                f"argument {n}: CopyError: ('Array of type %r passed, required array of "
                f"type %r', {value.dtype.char!r}, GL_DOUBLE)")
        data = value.reshape(-1).tolist()
    elif isinstance(value, (str, bytes, bytearray, memoryview)):
        # PyOpenGL passes the characters, which freeglut reads as doubles.
        raise ctypes.ArgumentError(f"argument {n}: TypeError: fixedfunc needs three numbers "
                                   f"here, not {type(value).__name__}")
    elif not hasattr(value, "__len__"):
        raise ctypes.ArgumentError(f"argument {n}: TypeError: " + str(TypeError(
            f"byref() argument must be a ctypes instance, not '{type(value).__name__}'",
            " If you have ERROR_ON_COPY enabled, remember to pass in an array to "
            "array-requiring functions.")))
    else:
        data = []
        for item in _flatten(value):
            try:
                data.append(ctypes.c_double(item).value)
            except TypeError as exc:
                raise _argument_error(n, exc) from None
        if not data:
            raise ctypes.ArgumentError(f"argument {n}: TypeError: invalid type")
    if len(data) < 3:
        # PyOpenGL passes the shorter array and freeglut reads past its end.
        raise ctypes.ArgumentError(f"argument {n}: ValueError: freeglut reads three values "
                                   f"from this array, but it has {len(data)}")
    return _DOUBLE3_BITS.pack(data[0], data[1], data[2])


def _check_extra(args, start):
    """ctypes passes arguments past the declared ones as C varargs: ints,
    None, bytes and str; anything else is an ArgumentError."""
    for n, value in enumerate(args[start:], start + 1):
        if value is None or isinstance(value, (bytes, str, ctypes._SimpleCData)):
            continue
        if isinstance(value, int):
            if not -(1 << 63) <= value < (1 << 64):
                raise ctypes.ArgumentError(f"argument {n}: OverflowError: int too long to convert")
            continue
        raise ctypes.ArgumentError(
            f"argument {n}: TypeError: Don't know how to convert parameter {n}")


def _arguments(args, converters):
    have, need = len(args), len(converters)
    if have != need:
        if have < need:
            raise TypeError(f"this function takes at least {need} argument"
                            f"{'s' if need != 1 else ''} ({have} given)")
        _check_extra(args, need)
    return tuple(convert(value, n) for n, (convert, value) in
                 enumerate(zip(converters, args), 1))


# -- one object's arrays and draw calls ----------------------------------------------
class _Draw:
    """The arrays of one object and the draws freeglut makes of them."""

    __slots__ = ("vertices", "normals", "texcoords", "calls", "warning", "solid", "_normal_lines")

    def __init__(self, vertices, normals, calls, texcoords=None, warning=None):
        self.vertices = np.ascontiguousarray(vertices, np.float32)
        self.normals = np.ascontiguousarray(normals, np.float32)
        self.texcoords = None if texcoords is None else np.ascontiguousarray(texcoords, np.float32)
        #: (mode, first, count, indices): glDrawArrays(mode, first, count) when
        #: indices is None, else glDrawElements(mode, count, GL_UNSIGNED_SHORT, indices).
        self.calls = tuple(calls)
        #: what freeglut warns each time it builds these arrays (every call)
        self.warning = warning
        self.solid = bool(self.calls) and self.calls[0][0] in (GL_TRIANGLES, GL_TRIANGLE_STRIP)
        self._normal_lines = None

    def run(self, gl):
        """fghDrawGeometrySolid11/fghDrawGeometryWire11 on ``gl``."""
        gl.glEnableClientState(GL_VERTEX_ARRAY)
        gl.glEnableClientState(GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, GL_FLOAT, 0, self.vertices)
        gl.glNormalPointer(GL_FLOAT, 0, self.normals)
        texcoords = self.texcoords
        if texcoords is not None:
            gl.glEnableClientState(GL_TEXTURE_COORD_ARRAY)
            gl.glTexCoordPointer(2, GL_FLOAT, 0, texcoords)
        draw_arrays, draw_elements = gl.glDrawArrays, gl.glDrawElements
        for mode, first, count, indices in self.calls:
            if indices is None:
                draw_arrays(mode, first, count)
            else:
                draw_elements(mode, count, GL_UNSIGNED_SHORT, indices)
        gl.glDisableClientState(GL_VERTEX_ARRAY)
        gl.glDisableClientState(GL_NORMAL_ARRAY)
        if texcoords is not None:
            gl.glDisableClientState(GL_TEXTURE_COORD_ARRAY)
        if self.solid and _visualize_normals():
            self._draw_normals(gl)

    def _draw_normals(self, gl):
        """fghDrawNormalVisualization11 (glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS)):
        a line from each vertex along a quarter of its normal, in the
        current color's complement."""
        lines = self._normal_lines
        if lines is None:
            lines = np.empty((len(self.vertices), 2, 3), np.float32)
            lines[:, 0] = self.vertices
            with np.errstate(over="ignore", invalid="ignore"):
                lines[:, 1] = self.vertices + self.normals / _f(4.0)
            self._normal_lines = lines
        red, green, blue, alpha = (_f(c) for c in np.asarray(
            gl.glGetFloatv(GL_CURRENT_COLOR), np.float32).reshape(-1)[:4])
        one = _f(1.0)
        gl.glColor4f(float(one - red), float(one - green), float(one - blue), float(alpha))
        gl.glEnableClientState(GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, GL_FLOAT, 0, lines)
        gl.glDrawArrays(GL_LINES, 0, len(lines) * 2)
        gl.glDisableClientState(GL_VERTEX_ARRAY)
        gl.glColor4f(float(red), float(green), float(blue), float(alpha))


def _parts(mode, indices, parts, per_part):
    """``parts`` glDrawElements of ``per_part`` indices each, one after the other."""
    return [(mode, 0, per_part, indices[i * per_part:(i + 1) * per_part]) for i in range(parts)]


_NOTHING = None                     # a cached "freeglut draws nothing"
_cache = {}
_CACHE_LIMIT = 256


def _reset():
    """Forget every cached object and the teapots' first normals, as a fresh
    freeglut process starts (for tests)."""
    _cache.clear()
    _teaset_normals.clear()


def _unpack(bits):
    return _f(_FLOAT_BITS.unpack(bits)[0])


# -- round objects: fghCircleTable and the fghGenerate* functions ------------------
def _circle_table(n, half):
    """fghCircleTable: |n| + 1 sines and cosines around a circle (half of
    one when ``half``), the double sin/cos of a float angle rounded to
    float; the sign of n turns the direction."""
    size = abs(n)
    _alloc(size + 1, 4, "fghCircleTable")
    angle = _f(_f((1 if half else 2) * _PI_F) / _f(n if n else 1))
    steps = (angle * np.arange(1, size, dtype=np.int64).astype(np.float32)).tolist()
    sin = np.empty(size + 1, np.float32)
    cos = np.empty(size + 1, np.float32)
    sin[0], cos[0] = 0.0, 1.0
    sin[1:size] = [math.sin(a) for a in steps]
    cos[1:size] = [math.cos(a) for a in steps]
    if half:
        sin[size], cos[size] = 0.0, -1.0
    else:
        sin[size], cos[size] = sin[0], cos[0]
    return sin, cos


def _too_many(n_vert, where):
    """freeglut's warning past 65535 vertices (GLushort indices wrap)."""
    if n_vert > 65535:
        text = f"{where}: too many slices or stacks requested, indices will wrap"
        _warning(text)
        return text
    return None


def _xyz(x, y, z):
    """Columns broadcast together into an (n, 3) float32 array."""
    x, y, z = np.broadcast_arrays(x, y, z)
    return np.stack([x, y, z], -1).reshape(-1, 3).astype(np.float32)


def _sphere(radius, slices, stacks, wire):
    radius = _unpack(radius)
    if slices == 0 or stacks < 2:
        return _NOTHING
    n_vert = _i32(slices * (stacks - 1) + 2)
    warning = _too_many(n_vert, "fghGenerateSphere")
    sin1, cos1 = _circle_table(-slices, False)
    sin2, cos2 = _circle_table(stacks, True)
    _alloc(_i32(n_vert * 3), 4, "fghGenerateSphere")
    if n_vert == 0:
        return _NOTHING
    columns = max(slices, 0)
    s2, c2 = sin2[1:stacks, None], cos2[1:stacks, None]
    x, y = cos1[None, :columns] * s2, sin1[None, :columns] * s2
    z = np.broadcast_to(c2, x.shape)
    zero, one = _f(0.0), _f(1.0)
    vertices = np.vstack([[[zero, zero, radius]], _xyz(x * radius, y * radius, z * radius),
                          [[zero, zero, -radius]]])
    normals = np.vstack([[[zero, zero, one]], _xyz(x, y, z), [[zero, zero, -one]]])
    vertices, normals = vertices[:n_vert], normals[:n_vert]   # slices -1: 1 of 2 fits
    if wire:
        _alloc(_i32(slices * (stacks + 1)), 2, "fghSphere")
        _alloc(_i32(slices * (stacks - 1)), 2, "fghSphere")
        rows = np.arange(stacks - 1)[:, None]
        stack_idx = _indices(1 + rows * slices + np.arange(slices))
        slice_idx = np.empty((slices, stacks + 1), np.int64)
        slice_idx[:, 0] = 0
        slice_idx[:, 1:stacks] = 1 + np.arange(slices)[:, None] + np.arange(stacks - 1) * slices
        slice_idx[:, stacks] = n_vert - 1
        calls = (_parts(GL_LINE_STRIP, _indices(slice_idx), slices, stacks + 1)
                 + _parts(GL_LINE_LOOP, stack_idx, stacks - 1, slices))
        return _Draw(vertices, normals, calls, warning=warning)
    _alloc(_i32((slices + 1) * 2 * stacks), 2, "fghSphere")
    per_part = (slices + 1) * 2
    if slices < 0:              # slices == -1: freeglut draws empty strips
        calls = _parts(GL_TRIANGLE_STRIP, _indices([]), stacks, 0)
        return _Draw(vertices, normals, calls, warning=warning)
    around = np.r_[np.arange(slices), 0]        # each strip closes on its first slice
    strips = np.empty((stacks, slices + 1, 2), np.int64)
    strips[0, :, 0], strips[0, :, 1] = around + 1, 0
    offsets = 1 + np.arange(stacks - 2)[:, None] * slices
    strips[1:stacks - 1, :, 0] = offsets + around + slices
    strips[1:stacks - 1, :, 1] = offsets + around
    strips[stacks - 1, :, 0] = n_vert - 1
    strips[stacks - 1, :, 1] = 1 + (stacks - 2) * slices + around
    calls = _parts(GL_TRIANGLE_STRIP, _indices(strips), stacks, per_part)
    return _Draw(vertices, normals, calls, warning=warning)


def _ring_strips(slices, stacks, first_offset):
    """The cone's and cylinder's side strips: for each of ``stacks`` rings
    from vertex ``first_offset + i*slices``, (ring j, next ring j), closed."""
    around = np.r_[np.arange(slices), 0]
    offsets = first_offset + np.arange(stacks)[:, None] * slices
    strips = np.empty((stacks, slices + 1, 2), np.int64)
    strips[:, :, 0] = offsets + around
    strips[:, :, 1] = offsets + around + slices
    return strips


def _cap_strip(slices, center, ring, center_first):
    around = np.r_[np.arange(slices), 0]
    strip = np.empty((1, slices + 1, 2), np.int64)
    strip[0, :, 0 if center_first else 1] = center
    strip[0, :, 1 if center_first else 0] = ring + around
    return strip


def _ratio(a, b):
    """A double division as C does it (x/0 is an infinity or NaN)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return _f(np.float64(a) / np.float64(b))


def _cone(base, height, slices, stacks, wire):
    base, height = _unpack(base), _unpack(height)
    if slices == 0 or stacks < 1:
        return _NOTHING
    n_vert = _i32(slices * (stacks + 2) + 1)
    warning = _too_many(n_vert, "fghGenerateCone")
    sin, cos = _circle_table(-slices, False)
    _alloc(_i32(n_vert * 3), 4, "fghGenerateCone")
    with np.errstate(over="ignore", invalid="ignore"):
        z_step, r_step = _f(height / _f(stacks)), _f(base / _f(stacks))
        # (GLfloat)(height / sqrt(height*height + base*base)): a float sum, a double root
        root = math.sqrt(float(_f(_f(height * height) + _f(base * base))))
    cos_n, sin_n = _ratio(height, root), _ratio(base, root)
    s, c = sin[:slices], cos[:slices]
    zero = _f(0.0)
    vertices = [[[zero, zero, zero]], _xyz(c * base, s * base, zero)]
    normals = [[[zero, zero, _f(-1.0)]], _xyz(zero, zero, np.full(slices, -1.0, np.float32))]
    z, r = zero, base
    with np.errstate(over="ignore", invalid="ignore"):
        for _ in range(stacks + 1):
            vertices.append(_xyz(c * r, s * r, z))
            normals.append(_xyz(c * cos_n, s * cos_n, sin_n))
            z, r = _f(z + z_step), _f(r - r_step)
    vertices, normals = np.vstack(vertices), np.vstack(normals)
    if wire:
        _alloc(_i32(slices * stacks), 2, "fghCone")
        _alloc(_i32(slices * 2), 2, "fghCone")
        return _Draw(vertices, normals, _side_lines(slices, stacks, stacks), warning=warning)
    _alloc(_i32((slices + 1) * 2 * (stacks + 1)), 2, "fghCone")
    strips = np.vstack([_cap_strip(slices, 0, 1, True), _ring_strips(slices, stacks, 1 + slices)])
    calls = _parts(GL_TRIANGLE_STRIP, _indices(strips), stacks + 1, (slices + 1) * 2)
    return _Draw(vertices, normals, calls, warning=warning)


def _side_lines(slices, stacks, loops):
    """The cone's and cylinder's wire: one GL_LINES draw of the slice edges
    from the first side ring to the last, then ``loops`` ring loops."""
    first = 1 + np.arange(slices)
    lines = _indices(np.stack([first + slices, first + (stacks + 1) * slices], -1))
    rings = _indices(1 + (np.arange(loops)[:, None] + 1) * slices + np.arange(slices))
    return [(GL_LINES, 0, slices * 2, lines)] + _parts(GL_LINE_LOOP, rings, loops, slices)


def _cylinder(radius, height, slices, stacks, wire):
    radius, height = _unpack(radius), _unpack(height)
    if slices == 0 or stacks < 1:
        return _NOTHING
    n_vert = _i32(slices * (stacks + 3) + 2)
    warning = _too_many(n_vert, "fghGenerateCylinder")
    sin, cos = _circle_table(-slices, False)
    _alloc(_i32(n_vert * 3), 4, "fghGenerateCylinder")
    with np.errstate(over="ignore", invalid="ignore"):
        z_step = _f(height / _f(stacks))
    s, c = sin[:slices], cos[:slices]
    zero, one = _f(0.0), _f(1.0)
    x, y = c * radius, s * radius
    flat = np.zeros(slices, np.float32)
    vertices = [[[zero, zero, zero]], _xyz(x, y, zero)]
    normals = [[[zero, zero, -one]], _xyz(flat, flat, -one)]
    z = zero
    with np.errstate(over="ignore", invalid="ignore"):
        for _ in range(stacks + 1):
            vertices.append(_xyz(x, y, z))
            normals.append(_xyz(c, s, zero))
            z = _f(z + z_step)
        z = _f(z - z_step)
    vertices += [_xyz(x, y, z), [[zero, zero, height]]]
    normals += [_xyz(flat, flat, one), [[zero, zero, one]]]
    vertices, normals = np.vstack(vertices), np.vstack(normals)
    if wire:
        _alloc(_i32(slices * (stacks + 1)), 2, "fghCylinder")
        _alloc(_i32(slices * 2), 2, "fghCylinder")
        return _Draw(vertices, normals, _side_lines(slices, stacks, stacks + 1), warning=warning)
    _alloc(_i32((slices + 1) * 2 * (stacks + 2)), 2, "fghCylinder")
    strips = np.vstack([_cap_strip(slices, 0, 1, True), _ring_strips(slices, stacks, 1 + slices),
                        _cap_strip(slices, n_vert - 1, 1 + (stacks + 2) * slices, False)])
    calls = _parts(GL_TRIANGLE_STRIP, _indices(strips), stacks + 2, (slices + 1) * 2)
    return _Draw(vertices, normals, calls, warning=warning)


def _torus(inner, outer, sides, rings, wire):
    inner, outer = _unpack(inner), _unpack(outer)
    if sides < 2 or rings < 2:
        return _NOTHING
    n_vert = _i32(sides * rings)
    warning = _too_many(n_vert, "fghGenerateTorus")
    spsi, cpsi = _circle_table(rings, False)
    sphi, cphi = _circle_table(-sides, False)
    _alloc(_i32(n_vert * 3), 4, "fghGenerateTorus")
    with np.errstate(over="ignore", invalid="ignore"):
        spsi, cpsi = spsi[:rings, None], cpsi[:rings, None]     # j: rows
        sphi, cphi = sphi[None, :sides], cphi[None, :sides]     # i: columns
        across = outer + cphi * inner
        vertices = _xyz(cpsi * across, spsi * across, sphi * inner)
        normals = _xyz(cpsi * cphi, spsi * cphi, sphi)
    if wire:
        _alloc(_i32(rings * sides), 2, "fghTorus")
        grid = np.arange(rings)[:, None] * sides + np.arange(sides)     # [j, i]
        calls = (_parts(GL_LINE_LOOP, _indices(grid), rings, sides)
                 + _parts(GL_LINE_LOOP, _indices(grid.T), sides, rings))
        return _Draw(vertices, normals, calls, warning=warning)
    _alloc(_i32((rings + 1) * 2 * sides), 2, "fghTorus")
    strips = np.empty((sides, rings + 1, 2), np.int64)
    side = np.arange(sides)[:, None]
    step = np.where(side == sides - 1, -side, 1)     # the last side's strip wraps to side 0
    around = np.r_[np.arange(rings), 0]
    strips[:, :, 0] = around * sides + side
    strips[:, :, 1] = around * sides + side + step
    calls = _parts(GL_TRIANGLE_STRIP, _indices(strips), sides, (rings + 1) * 2)
    return _Draw(vertices, normals, calls, warning=warning)


# -- polyhedra ---------------------------------------------------------------------
def _table(text, dtype=np.float32):
    """One of the tables at the end of this module (C float literals)."""
    return np.array([float(t) for t in text.split()], np.float64).astype(dtype)


# Triangles of a quad and of a pentagon (freeglut's vert4Decomp, vert5Decomp).
_DECOMPOSE = {4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}


def _polyhedron_arrays(name):
    """fghGenerateGeometry: a vertex and the face's normal per face corner."""
    table = globals()
    corners = _table(table[f"_{name}_VI"], np.int64)
    points = _table(table[f"_{name}_V"]).reshape(-1, 3)
    face_normals = _table(table[f"_{name}_N"]).reshape(-1, 3)
    faces = len(face_normals)
    edges = len(corners) // faces
    return points[corners], np.repeat(face_normals, edges, axis=0), faces, edges


def _polyhedron_calls(faces, edges, wire):
    if wire:
        return [(GL_LINE_LOOP, i * edges, edges, None) for i in range(faces)]
    if edges == 3:
        return [(GL_TRIANGLES, 0, faces * 3, None)]
    indices = _indices(np.arange(faces)[:, None] * edges + np.array(_DECOMPOSE[edges]))
    return [(GL_TRIANGLES, 0, len(indices), indices)]


def _polyhedron(name, wire):
    vertices, normals, faces, edges = _polyhedron_arrays(name)
    return _Draw(vertices, normals, _polyhedron_calls(faces, edges, wire))


def _cube(size, wire):
    vertices, normals, faces, edges = _polyhedron_arrays("CUBE")
    with np.errstate(over="ignore", invalid="ignore"):
        vertices = _unpack(size) * vertices
    return _Draw(vertices, normals, _polyhedron_calls(faces, edges, wire))


def _ipow4(levels):
    """freeglut's ipow(4, levels) in C's 32-bit arithmetic: 0 from 16 levels on."""
    return 4 ** levels if levels < 16 else 0


def _sponge(levels, offset, scale, wire):
    scale = _unpack(scale)
    tetrahedra = 0 if levels < 0 else _ipow4(levels)
    if not tetrahedra:
        return _NOTHING
    n_vert = _i32(tetrahedra * 12)
    _alloc(_i32(n_vert * 3), 4, "fghSierpinskiSponge")
    points = _table(_TETRAHEDRON_V).reshape(-1, 3)
    corners = points[_table(_TETRAHEDRON_VI, np.int64)]
    face_normals = _table(_TETRAHEDRON_N).reshape(-1, 3)
    # fghSierpinskiSpongeGenerate: each level halves the (float) scale and
    # adds scale * corner, a float product, to the double offsets; children
    # follow their parent in corner order.
    offsets = np.array([_DOUBLE3_BITS.unpack(offset)], np.float64)
    with np.errstate(over="ignore", invalid="ignore"):
        for _ in range(levels):
            scale = _f(np.float64(scale) / 2.0)
            steps = (scale * points).astype(np.float64)
            offsets = (offsets[:, None, :] + steps[None, :, :]).reshape(-1, 3)
        vertices = offsets.astype(np.float32)[:, None, :] + (scale * corners)[None, :, :]
    normals = np.broadcast_to(np.repeat(face_normals, 3, axis=0)[None], vertices.shape)
    vertices, normals = vertices.reshape(-1, 3), normals.reshape(-1, 3)
    if wire:
        calls = [(GL_LINE_LOOP, i * 3, 3, None) for i in range(tetrahedra * 4)]
    else:
        calls = [(GL_TRIANGLES, 0, n_vert, None)]
    return _Draw(vertices, normals, calls)


# -- the teapot, teacup and teaspoon: fg_teapot.c -------------------------------------
_SOLID_SUBDIVISIONS, _WIRE_SUBDIVISIONS = 8, 10
# name: (patches, control points, lid and bottom normal fix, rotate or flip, z offset, scale)
_TEASET = {
    "teapot": ("_PATCHDATA_TEAPOT", "_CPDATA_TEAPOT", True, True, "1.575", False),
    "teacup": ("_PATCHDATA_TEACUP", "_CPDATA_TEACUP", False, True, "1.5121", True),
    "teaspoon": ("_PATCHDATA_TEASPOON", "_CPDATA_TEASPOON", False, False, "-0.0315", True),
}
#: (name, wire) -> the normals freeglut made at its first call: it computes
#: them once per process, at that call's size, and reuses them for any size.
_teaset_normals = {}


def _bernstein(n):
    """pregenBernstein: the cubic Bernstein polynomials and their
    derivatives at n steps, in float (bernstein3's operation order)."""
    x = (np.arange(n, dtype=np.float32) / _f(n - 1.0)).astype(np.float32)
    inv = _f(1.0) - x
    b0 = np.empty((n, 4), np.float32)
    b1 = np.empty((n, 4), np.float32)
    t = inv * inv
    b0[:, 0], b1[:, 0] = inv * t, _f(-3) * t
    b0[:, 1], b1[:, 1] = (_f(3) * x) * t, _f(3) * t - (_f(6) * x) * inv
    t = x * x
    b0[:, 2], b1[:, 2] = (_f(3) * t) * inv, (_f(6) * x) * inv - _f(3) * t
    b0[:, 3], b1[:, 3] = x * t, _f(3) * t
    return b0, b1


def _copies(values, flag, n):
    """rotOrReflect for every patch: values (patches, n, n, 3) ->
    (patches, flag copies, n, n, 3).  flag 4: the patch and its rotations by
    90, 180 and 270 degrees about y; flag 2: the patch and its mirror in z,
    rows reversed (to keep the winding)."""
    x, y, z = values[..., 0], values[..., 1], values[..., 2]
    if flag == 4:
        copies = [values, np.stack([z, y, -x], -1), np.stack([-x, y, -z], -1),
                  np.stack([-z, y, x], -1)]
    elif flag == 2:
        copies = [values, np.stack([x, y, -z], -1)[:, ::-1]]
    else:
        copies = [values]
    return np.stack(copies, 1)


def _bezier(cp, b0, b1):
    """evalBezierWithNorm for patches cp (P, 4, 4, 3): the vertices and the
    normals at every (u, v), with freeglut's float sums (each starts at +0)."""
    patches, n = len(cp), len(b0)
    shape = (patches, n, n, 3)
    verts, tan1, tan2 = (np.zeros(shape, np.float32) for _ in range(3))
    for i in range(4):
        v0 = np.zeros((patches, n, 3), np.float32)        # [p, v, k]
        v1 = np.zeros((patches, n, 3), np.float32)
        for j in range(4):
            v0 = v0 + b0[None, :, j, None] * cp[:, None, i, j, :]
            v1 = v1 + b1[None, :, j, None] * cp[:, None, i, j, :]
        bu0 = b0[None, :, i, None, None]                   # [p, u, v, k]
        bu1 = b1[None, :, i, None, None]
        verts = verts + bu0 * v0[:, None]
        tan1 = tan1 + bu0 * v1[:, None]
        tan2 = tan2 + bu1 * v0[:, None]
    a, b = tan1, tan2
    normals = np.stack([a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
                        a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
                        a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]], -1)
    squares = normals * normals
    length = np.sqrt((squares[..., 0] + squares[..., 1]) + squares[..., 2])
    return verts, normals / length[..., None]


def _teaset(name, size, wire):
    patch_table, point_table, normal_fix, rot_flip, z_offset, per_2_5 = _TEASET[name]
    scale = _unpack(size)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        if per_2_5:
            scale = _f(scale / _f(2.5))                    # (GLfloat)size/2.5f
        n = _WIRE_SUBDIVISIONS if wire else _SOLID_SUBDIVISIONS
        b0, b1 = _bernstein(n)
        patches = _table(globals()[patch_table], np.int64).reshape(-1, 4, 4)
        points = _table(globals()[point_table]).reshape(-1, 3)[patches]  # (P, 4, 4, 3)
        two = _f(2.0)
        # The original's glRotate(270, x), glScale(scale/2), glTranslate(0, 0, -offset),
        # folded into the control points as freeglut does.
        cp = np.stack([(points[..., 0] * scale) / two,
                       ((points[..., 2] - _f(float(z_offset))) * scale) / two,
                       ((-points[..., 1]) * scale) / two], -1)
        verts, normals = _bezier(cp, b0, b1)
    if normal_fix:          # the lid's top and the bottom's centre: their first row
        normals[3, 0] = (0.0, 1.0, 0.0)
        normals[5, 0] = (0.0, -1.0, 0.0)
    flags = [(4 if p < 6 else 2) if rot_flip else 1 for p in range(len(patches))]
    verts = np.concatenate([_copies(verts[p:p + 1], flag, n).reshape(-1, 3)
                            for p, flag in enumerate(flags)])
    normals = np.concatenate([_copies(normals[p:p + 1], flag, n).reshape(-1, 3)
                              for p, flag in enumerate(flags)])
    normals = _teaset_normals.setdefault((name, wire), normals)
    n_patches = sum(flags)
    grid = np.arange(n * n).reshape(n, n)                  # [row u, column v]
    first = (np.arange(n_patches) * n * n)[:, None, None]
    if wire:
        # strips along u at each v, then along v at each u, for every patch
        indices = np.concatenate([(first + grid.T).reshape(-1), (first + grid).reshape(-1)])
        calls = _parts(GL_LINE_STRIP, _indices(indices), n_patches * n * 2, n)
        return _Draw(verts, normals, calls)
    row1 = first + grid[:-1, :-1]
    row2 = row1 + n
    quads = np.stack([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1], -1)
    indices = _indices(quads)
    steps = (np.arange(n, dtype=np.float32) / _f(n - 1.0)).astype(np.float32)
    texcoords = np.stack(np.broadcast_arrays(steps[:, None], steps[None, :]), -1)
    texcoords = np.broadcast_to(texcoords.reshape(1, -1, 2), (n_patches, n * n, 2)).reshape(-1, 2)
    return _Draw(verts, normals, [(GL_TRIANGLES, 0, len(indices), indices)], texcoords)


# -- the GLUT entry points -------------------------------------------------------------
def _draw(build, args, converters, wire, name):
    """Convert ``args`` as PyOpenGL does, then draw ``build(*arguments, wire)``
    (built on the first call with these arguments, then cached)."""
    key = (build, wire) + _arguments(args, converters)
    if _check_init is not None:
        _check_init(name)
    try:
        draw = _cache[key]
        if draw is not None and draw.warning:
            _warning(draw.warning)
    except KeyError:
        try:
            draw = build(*key[2:], wire)
        except _GaveUp:
            return          # freeglut would crash on its NULL arrays; not cached
        if len(_cache) >= _CACHE_LIMIT:
            del _cache[next(iter(_cache))]
        _cache[key] = draw
    if draw is not None:
        draw.run(_gl)


_SPHERE = (_double_as_float, _int, _int)
_CONE = _CYLINDER = _TORUS = (_double_as_float, _double_as_float, _int, _int)
_SIZE = (_double_as_float,)
_SPONGE = (_int, _double3, _double_as_float)
_NONE = ()


def _teapot(size, wire):
    return _teaset("teapot", size, wire)


def _teacup(size, wire):
    return _teaset("teacup", size, wire)


def _teaspoon(size, wire):
    return _teaset("teaspoon", size, wire)


def _tetrahedron(wire):
    return _polyhedron("TETRAHEDRON", wire)


def _octahedron(wire):
    return _polyhedron("OCTAHEDRON", wire)


def _dodecahedron(wire):
    return _polyhedron("DODECAHEDRON", wire)


def _icosahedron(wire):
    return _polyhedron("ICOSAHEDRON", wire)


def _rhombic_dodecahedron(wire):
    return _polyhedron("RHOMBICDODECAHEDRON", wire)



def glutSolidSphere(*args, **_keywords):
    """glutSolidSphere(radius, slices, stacks)"""
    _draw(_sphere, args, _SPHERE, False, "glutSolidSphere")


def glutWireSphere(*args, **_keywords):
    """glutWireSphere(radius, slices, stacks)"""
    _draw(_sphere, args, _SPHERE, True, "glutWireSphere")


def glutSolidCone(*args, **_keywords):
    """glutSolidCone(base, height, slices, stacks)"""
    _draw(_cone, args, _CONE, False, "glutSolidCone")


def glutWireCone(*args, **_keywords):
    """glutWireCone(base, height, slices, stacks)"""
    _draw(_cone, args, _CONE, True, "glutWireCone")


def glutSolidCylinder(*args, **_keywords):
    """glutSolidCylinder(radius, height, slices, stacks)"""
    _draw(_cylinder, args, _CYLINDER, False, "glutSolidCylinder")


def glutWireCylinder(*args, **_keywords):
    """glutWireCylinder(radius, height, slices, stacks)"""
    _draw(_cylinder, args, _CYLINDER, True, "glutWireCylinder")


def glutSolidTorus(*args, **_keywords):
    """glutSolidTorus(innerRadius, outerRadius, sides, rings)"""
    _draw(_torus, args, _TORUS, False, "glutSolidTorus")


def glutWireTorus(*args, **_keywords):
    """glutWireTorus(innerRadius, outerRadius, sides, rings)"""
    _draw(_torus, args, _TORUS, True, "glutWireTorus")


def glutSolidCube(*args, **_keywords):
    """glutSolidCube(size)"""
    _draw(_cube, args, _SIZE, False, "glutSolidCube")


def glutWireCube(*args, **_keywords):
    """glutWireCube(size)"""
    _draw(_cube, args, _SIZE, True, "glutWireCube")


def glutSolidTeapot(*args, **_keywords):
    """glutSolidTeapot(size)"""
    _draw(_teapot, args, _SIZE, False, "glutSolidTeapot")


def glutWireTeapot(*args, **_keywords):
    """glutWireTeapot(size)"""
    _draw(_teapot, args, _SIZE, True, "glutWireTeapot")


def glutSolidTeacup(*args, **_keywords):
    """glutSolidTeacup(size)"""
    _draw(_teacup, args, _SIZE, False, "glutSolidTeacup")


def glutWireTeacup(*args, **_keywords):
    """glutWireTeacup(size)"""
    _draw(_teacup, args, _SIZE, True, "glutWireTeacup")


def glutSolidTeaspoon(*args, **_keywords):
    """glutSolidTeaspoon(size)"""
    _draw(_teaspoon, args, _SIZE, False, "glutSolidTeaspoon")


def glutWireTeaspoon(*args, **_keywords):
    """glutWireTeaspoon(size)"""
    _draw(_teaspoon, args, _SIZE, True, "glutWireTeaspoon")


def glutSolidTetrahedron(*args, **_keywords):
    """glutSolidTetrahedron()"""
    _draw(_tetrahedron, args, _NONE, False, "glutSolidTetrahedron")


def glutWireTetrahedron(*args, **_keywords):
    """glutWireTetrahedron()"""
    _draw(_tetrahedron, args, _NONE, True, "glutWireTetrahedron")


def glutSolidOctahedron(*args, **_keywords):
    """glutSolidOctahedron()"""
    _draw(_octahedron, args, _NONE, False, "glutSolidOctahedron")


def glutWireOctahedron(*args, **_keywords):
    """glutWireOctahedron()"""
    _draw(_octahedron, args, _NONE, True, "glutWireOctahedron")


def glutSolidDodecahedron(*args, **_keywords):
    """glutSolidDodecahedron()"""
    _draw(_dodecahedron, args, _NONE, False, "glutSolidDodecahedron")


def glutWireDodecahedron(*args, **_keywords):
    """glutWireDodecahedron()"""
    _draw(_dodecahedron, args, _NONE, True, "glutWireDodecahedron")


def glutSolidIcosahedron(*args, **_keywords):
    """glutSolidIcosahedron()"""
    _draw(_icosahedron, args, _NONE, False, "glutSolidIcosahedron")


def glutWireIcosahedron(*args, **_keywords):
    """glutWireIcosahedron()"""
    _draw(_icosahedron, args, _NONE, True, "glutWireIcosahedron")


def glutSolidRhombicDodecahedron(*args, **_keywords):
    """glutSolidRhombicDodecahedron()"""
    _draw(_rhombic_dodecahedron, args, _NONE, False, "glutSolidRhombicDodecahedron")


def glutWireRhombicDodecahedron(*args, **_keywords):
    """glutWireRhombicDodecahedron()"""
    _draw(_rhombic_dodecahedron, args, _NONE, True, "glutWireRhombicDodecahedron")


def glutSolidSierpinskiSponge(*args, **_keywords):
    """glutSolidSierpinskiSponge(num_levels, offset, scale)"""
    _draw(_sponge, args, _SPONGE, False, "glutSolidSierpinskiSponge")


def glutWireSierpinskiSponge(*args, **_keywords):
    """glutWireSierpinskiSponge(num_levels, offset, scale)"""
    _draw(_sponge, args, _SPONGE, True, "glutWireSierpinskiSponge")


# -- freeglut's tables (fg_geometry.c, fg_teapot_data.h), as C float literals -------
_PATCHDATA_TEAPOT = """
    0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 24 25
    26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 40 43 44 45 46 47 47 47 47 48 49 50 51 48
    49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 64 64 64 65 66 67 68 69 70 71 72 39 38 37 36
    73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99
    100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 113 114 115 116 117 118
    119 120 121 122 123 124 125 126 127 128
"""
_CPDATA_TEAPOT = """
    1.4 0 2.4 1.4 -0.784 2.4 0.784 -1.4 2.4 0 -1.4 2.4 1.3375 0 2.53125 1.3375 -0.749 2.53125
    0.749 -1.3375 2.53125 0 -1.3375 2.53125 1.4375 0 2.53125 1.4375 -0.805 2.53125 0.805 -1.4375
    2.53125 0 -1.4375 2.53125 1.5 0 2.4 1.5 -0.84 2.4 0.84 -1.5 2.4 0 -1.5 2.4 1.75 0 1.875 1.75
    -0.98 1.875 0.98 -1.75 1.875 0 -1.75 1.875 2 0 1.35 2 -1.12 1.35 1.12 -2 1.35 0 -2 1.35 2 0
    0.9 2 -1.12 0.9 1.12 -2 0.9 0 -2 0.9 2 0 0.45 2 -1.12 0.45 1.12 -2 0.45 0 -2 0.45 1.5 0
    0.225 1.5 -0.84 0.225 0.84 -1.5 0.225 0 -1.5 0.225 1.5 0 0.15 1.5 -0.84 0.15 0.84 -1.5 0.15
    0 -1.5 0.15 0 0 3.15 0 -0.002 3.15 0.002 0 3.15 0.8 0 3.15 0.8 -0.45 3.15 0.45 -0.8 3.15 0
    -0.8 3.15 0 0 2.85 0.2 0 2.7 0.2 -0.112 2.7 0.112 -0.2 2.7 0 -0.2 2.7 0.4 0 2.55 0.4 -0.224
    2.55 0.224 -0.4 2.55 0 -0.4 2.55 1.3 0 2.55 1.3 -0.728 2.55 0.728 -1.3 2.55 0 -1.3 2.55 1.3
    0 2.4 1.3 -0.728 2.4 0.728 -1.3 2.4 0 -1.3 2.4 0 0 0 0 -1.425 0 0.798 -1.425 0 1.425 -0.798
    0 1.425 0 0 0 -1.5 0.075 0.84 -1.5 0.075 1.5 -0.84 0.075 1.5 0 0.075 -1.6 0 2.025 -1.6 -0.3
    2.025 -1.5 -0.3 2.25 -1.5 0 2.25 -2.3 0 2.025 -2.3 -0.3 2.025 -2.5 -0.3 2.25 -2.5 0 2.25
    -2.7 0 2.025 -2.7 -0.3 2.025 -3 -0.3 2.25 -3 0 2.25 -2.7 0 1.8 -2.7 -0.3 1.8 -3 -0.3 1.8 -3
    0 1.8 -2.7 0 1.575 -2.7 -0.3 1.575 -3 -0.3 1.35 -3 0 1.35 -2.5 0 1.125 -2.5 -0.3 1.125 -2.65
    -0.3 0.9375 -2.65 0 0.9375 -2 0 0.9 -2 -0.3 0.9 -1.9 -0.3 0.6 -1.9 0 0.6 1.7 0 1.425 1.7
    -0.66 1.425 1.7 -0.66 0.6 1.7 0 0.6 2.6 0 1.425 2.6 -0.66 1.425 3.1 -0.66 0.825 3.1 0 0.825
    2.3 0 2.1 2.3 -0.25 2.1 2.4 -0.25 2.025 2.4 0 2.025 2.7 0 2.4 2.7 -0.25 2.4 3.3 -0.25 2.4
    3.3 0 2.4 2.8 0 2.475 2.8 -0.25 2.475 3.525 -0.25 2.49375 3.525 0 2.49375 2.9 0 2.475 2.9
    -0.15 2.475 3.45 -0.15 2.5125 3.45 0 2.5125 2.8 0 2.4 2.8 -0.15 2.4 3.2 -0.15 2.4 3.2 0 2.4
"""
_PATCHDATA_TEACUP = """
    0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29
    30 31 32 33 34 35 36 37 38 39 0 1 2 3 24 25 26 27 40 41 42 43 44 45 46 47 48 49 50 51 48 49
    50 51 52 53 54 55 56 57 58 59 60 61 62 63 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76
    77 78 79 80 81 82 83 84 85 86 87 88 89 90 91
"""
_CPDATA_TEACUP = """
    1.44205 0 2.72386 1.44205 -0.80755 2.72386 0.80755 -1.44205 2.72386 0 -1.44205 2.72386
    1.44205 0 3.12443 1.44205 -0.80755 3.12443 0.80755 -1.44205 3.12443 0 -1.44205 3.12443
    1.60227 0 3.12443 1.60227 -0.89727 3.12443 0.89727 -1.60227 3.12443 0 -1.60227 3.12443
    1.60227 0 2.72386 1.60227 -0.89727 2.72386 0.89727 -1.60227 2.72386 0 -1.60227 2.72386
    1.60227 0 1.92273 1.60227 -0.89727 1.92273 0.89727 -1.60227 1.92273 0 -1.60227 1.92273
    1.60227 0 0.96136 1.60227 -0.89727 0.96136 0.89727 -1.60227 0.96136 0 -1.60227 0.96136
    1.12159 0 0.16023 1.12159 -0.62809 0.16023 0.62809 -1.12159 0.16023 0 -1.12159 0.16023
    0.96136 0 0.16023 0.96136 -0.53836 0.16023 0.53836 -0.96136 0.16023 0 -0.96136 0.16023
    1.44205 0 0.96136 1.44205 -0.80755 0.96136 0.80755 -1.44205 0.96136 0 -1.44205 0.96136
    1.44205 0 1.92273 1.44205 -0.80755 1.92273 0.80755 -1.44205 1.92273 0 -1.44205 1.92273
    1.92273 0 0.16023 1.92273 -1.07673 0.16023 1.07673 -1.92273 0.16023 0 -1.92273 0.16023
    2.56364 0 0.48068 2.56364 -1.43564 0.48068 1.43564 -2.56364 0.48068 0 -2.56364 0.48068
    3.20455 0 0.48068 3.20455 -1.79455 0.48068 1.79455 -3.20455 0.48068 0 -3.20455 0.48068 3.525
    0 0.48068 3.525 -1.974 0.48068 1.974 -3.525 0.48068 0 -3.525 0.48068 3.525 0 0.32045 3.525
    -1.974 0.32045 1.974 -3.525 0.32045 0 -3.525 0.32045 3.20455 0 0.32045 3.20455 -1.79455
    0.32045 1.79455 -3.20455 0.32045 0 -3.20455 0.32045 2.56364 0 0.32045 2.56364 -1.43564
    0.32045 1.43564 -2.56364 0.32045 0 -2.56364 0.32045 1.92273 0 0 1.92273 -1.07673 0 1.07673
    -1.92273 0 0 -1.92273 0 1.12159 0 0 1.12159 -0.62809 0 0.62809 -1.12159 0 0 -1.12159 0
    -1.60227 0 2.48352 -1.60227 -0.16023 2.48352 -1.60227 -0.16023 2.72386 -1.60227 0 2.72386
    -2.72386 0 3.04432 -2.72386 -0.16023 3.04432 -2.88409 -0.16023 3.36477 -2.88409 0 3.36477
    -2.72386 0 1.84261 -2.72386 -0.16023 1.84261 -3.20455 -0.16023 1.68239 -3.20455 0 1.68239
    -1.44205 0 1.28182 -1.44205 -0.16023 1.28182 -1.44205 -0.16023 1.04148 -1.44205 0 1.04148
"""
_PATCHDATA_TEASPOON = """
    0 1 2 3 4 5 6 7 8 9 10 11 12 13 13 12 3 14 15 16 7 17 18 19 11 20 21 22 12 23 24 25 26 27 28
    0 29 30 31 4 32 33 34 8 25 24 23 12 16 35 36 26 19 37 38 29 22 39 40 32 25 41 41 25 42 43 44
    45 46 47 48 49 50 51 52 53 0 1 2 3 45 54 55 56 49 57 58 59 53 60 61 62 3 14 15 16 56 63 64
    65 59 66 67 68 62 69 70 71 16 35 36 26 65 72 73 42 68 74 75 46 71 76 77 50 26 27 28 0 78 79
    80 81 82 83 84 85 86 87 88 89 42 43 44 45 81 90 91 92 85 93 94 95 89 96 97 98 45 54 55 56 92
    99 100 101 95 102 103 104 98 105 106 107 56 63 64 65 101 108 109 78 104 110 111 82 107 112
    113 86 65 72 73 42 114 115 116 116 117 118 119 120 121 122 123 124 78 79 80 81 116 116 125
    125 120 126 127 128 124 129 130 131 81 90 91 92 125 125 132 132 128 133 134 135 131 136 137
    138 92 99 100 101 132 132 139 114 135 140 141 117 138 142 143 121 101 108 109 78
"""
_CPDATA_TEASPOON = """
    -0.37768 0 -0.06295 -0.15737 0 -0.31473 0.15737 0 -0.31473 0.37768 0 -0.06295 -0.37768
    0.33573 -0.06295 -0.15737 0.33573 -0.31473 0.15737 0.33573 -0.31473 0.37768 0.33573 -0.06295
    -0.18884 0.72388 0 -0.07851 0.62946 -0.18834 0.07851 0.62946 -0.18834 0.18884 0.72388 0 -0
    0.72388 0 0 0.69241 -0.06295 0.43276 0 0 0.50357 0 0.01574 0.44062 0 -0.06295 0.43276
    0.33573 0 0.50357 0.33573 0.01574 0.44062 0.33573 -0.06295 0.21642 0.74749 0.04708 0.25179
    0.77896 0.05508 0.22031 0.75536 0 0 0.73175 0.01574 0 0.76323 0.01574 0 0.75536 0 -0.44062 0
    -0.06295 -0.50357 0 0.01574 -0.43276 0 0 -0.44062 0.33573 -0.06295 -0.50357 0.33573 0.01574
    -0.43276 0.33573 0 -0.22031 0.75536 0 -0.25179 0.77896 0.05508 -0.21642 0.74749 0.04708
    0.18884 0 -0.37768 -0.18884 0 -0.37768 0.18884 0.33573 -0.37768 -0.18884 0.33573 -0.37768
    0.09442 0.66094 -0.22031 -0.09442 0.66094 -0.22031 0 0.72388 -0.06295 -0.04721 -0.88125
    0.18884 -0.01966 -0.88125 0.18884 0.01966 -0.88125 0.18884 0.04721 -0.88125 0.18884 -0.04721
    -0.56652 0.13638 -0.01966 -0.56652 0.13638 0.01966 -0.56652 0.13638 0.04721 -0.56652 0.13638
    -0.37768 -0.50357 -0.06295 -0.15737 -0.50357 -0.31473 0.15737 -0.50357 -0.31473 0.37768
    -0.50357 -0.06295 0.0541 -0.88125 0.18884 0.06295 -0.88125 0.16327 0.05508 -0.88125 0.15737
    0.0541 -0.56652 0.13638 0.06295 -0.56652 0.11081 0.05508 -0.56652 0.10491 0.43276 -0.50357 0
    0.50357 -0.50357 0.01574 0.44062 -0.50357 -0.06295 0.0236 -0.88125 0.13376 -0.02753 -0.88125
    0.12589 -0.05508 -0.88125 0.15737 0.0236 -0.56652 0.0813 -0.02753 -0.56652 0.07343 -0.05508
    -0.56652 0.10491 0.18884 -0.50357 -0.37768 -0.18884 -0.50357 -0.37768 -0.44062 -0.50357
    -0.06295 -0.06196 -0.88125 0.16523 -0.0541 -0.88125 0.18884 -0.06196 -0.56652 0.11277
    -0.0541 -0.56652 0.13638 -0.50357 -0.50357 0.01574 -0.43276 -0.50357 0 -0.15737 -3.02143
    0.12589 -0.03147 -3.02143 0.15737 0.03147 -3.02143 0.15737 0.15737 -3.02143 0.12589 -0.15737
    -2.39196 0.18884 -0.03147 -2.39196 0.22031 0.03147 -2.39196 0.22031 0.15737 -2.39196 0.18884
    -0.04721 -1.63648 0.31473 -0.01966 -1.63648 0.31473 0.01966 -1.63648 0.31473 0.04721
    -1.63648 0.31473 0.18884 -3.02143 0.11802 0.18884 -3.02143 0.05508 0.15737 -3.02143 0.06295
    0.18884 -2.39196 0.18097 0.18884 -2.39196 0.11802 0.15737 -2.39196 0.12589 0.0541 -1.63661
    0.31473 0.06295 -1.63648 0.28916 0.05508 -1.63648 0.28326 0.03147 -3.02143 0.09442 -0.03147
    -3.02143 0.09442 -0.15737 -3.02143 0.06295 0.03147 -2.39196 0.15737 -0.03147 -2.39196
    0.15737 -0.15737 -2.39196 0.12589 0.0236 -1.63661 0.25965 -0.02753 -1.63648 0.25179 -0.05508
    -1.63648 0.28326 -0.18884 -3.02143 0.05508 -0.18884 -3.02143 0.11802 -0.18884 -2.39196
    0.11802 -0.18884 -2.39196 0.18097 -0.06196 -1.63661 0.29113 -0.0541 -1.63661 0.31473
    -0.00126 -3.525 0.06295 0.00126 -3.525 0.06295 0 -3.525 0.06295 -0.1901 -3.52374 0.06295
    0.00126 -3.52374 0.06295 0 -3.52374 0.06295 0.18884 -3.52374 0.06295 -0.15737 -3.27321
    0.10071 -0.03147 -3.27321 0.13219 0.03147 -3.27321 0.13219 0.15737 -3.27321 0.10071 0.00126
    -3.525 0 0.23605 -3.52374 0.06295 0.23731 -3.52374 0 0.1901 -3.52374 0 0.18884 -3.27321
    0.09285 0.18884 -3.27321 0.0299 0.15737 -3.27321 0.03777 -0.00126 -3.525 0 0.00126 -3.52374
    0 -0.00126 -3.52374 0 -0.1901 -3.52374 0 0.03147 -3.27321 0.06924 -0.03147 -3.27321 0.06924
    -0.15737 -3.27321 0.03777 -0.00189 -3.525 0.06295 -0.23731 -3.52374 0 -0.23794 -3.52374
    0.06295 -0.18884 -3.27321 0.0299 -0.18884 -3.27321 0.09285
"""
_CUBE_V = """
     .5 0.5 0.5 -0.5 0.5 0.5 -0.5 -0.5 0.5  .5 -0.5 0.5  .5 -0.5 -0.5  .5 0.5 -0.5 -0.5 0.5 -0.5
    -0.5 -0.5 -0.5
"""
_CUBE_N = """
     0 0 1  1 0 0  0 1 0 -1 0 0  0 -1 0  0 0 -1
"""
_CUBE_VI = """
     0 1 2 3  0 3 4 5  0 5 6 1  1 6 7 2  7 4 3 2  4 7 6 5
"""
_DODECAHEDRON_V = """
     0 1.61803398875 0.61803398875 -1 1 1 -0.61803398875 0 1.61803398875  0.61803398875 0
    1.61803398875  1 1 1  0 1.61803398875 -0.61803398875  1 1 -1  0.61803398875 0 -1.61803398875
    -0.61803398875 0 -1.61803398875 -1 1 -1  0 -1.61803398875 0.61803398875  1 -1 1 -1 -1 1  0
    -1.61803398875 -0.61803398875 -1 -1 -1  1 -1 -1  1.61803398875 -0.61803398875 0
    1.61803398875 0.61803398875 0 -1.61803398875 0.61803398875 0 -1.61803398875 -0.61803398875 0
"""
_DODECAHEDRON_N = """
     0 0.525731112119 0.850650808354  0 0.525731112119 -0.850650808354  0 -0.525731112119
    0.850650808354  0 -0.525731112119 -0.850650808354   0.850650808354 0 0.525731112119
    -0.850650808354 0 0.525731112119  0.850650808354 0 -0.525731112119 -0.850650808354 0
    -0.525731112119   0.525731112119 0.850650808354 0  0.525731112119 -0.850650808354 0
    -0.525731112119 0.850650808354 0 -0.525731112119 -0.850650808354 0
"""
_DODECAHEDRON_VI = """
     0 1 2 3 4  5 6 7 8 9  10 11 3 2 12  13 14 8 7 15   3 11 16 17 4  2 1 18 19 12  7 6 17 16 15
    8 14 19 18 9   17 6 5 0 4  16 11 10 13 15  18 1 0 5 9  19 14 13 10 12
"""
_ICOSAHEDRON_V = """
     1 0 0  0.4472135955 0.894427191 0  0.4472135955 0.276393202252 0.850650808354  0.4472135955
    -0.723606797748 0.525731112119  0.4472135955 -0.723606797748 -0.525731112119  0.4472135955
    0.276393202252 -0.850650808354 -0.4472135955 -0.894427191 0 -0.4472135955 -0.276393202252
    0.850650808354 -0.4472135955 0.723606797748 0.525731112119 -0.4472135955 0.723606797748
    -0.525731112119 -0.4472135955 -0.276393202252 -0.850650808354 -1 0 0
"""
_ICOSAHEDRON_N = """
     0.760845213037948 0.470228201835026 0.3416407864988  0.760845213036861 -0.179611190632978
    0.5527864045  0.760845213033849 -0.581234022404097 0  0.760845213036861 -0.179611190632978
    -0.5527864045  0.760845213037948 0.470228201835026 -0.3416407864988  0.179611190628666
    0.760845213037948 0.552786404498399  0.179611190634277 -0.290617011204044 0.894427191
    0.179611190633958 -0.940456403667806 0  0.179611190634278 -0.290617011204044 -0.894427191
    0.179611190628666 0.760845213037948 -0.552786404498399 -0.179611190633958 0.940456403667806
    0 -0.179611190634277 0.290617011204044 0.894427191 -0.179611190628666 -0.760845213037948
    0.552786404498399 -0.179611190628666 -0.760845213037948 -0.552786404498399
    -0.179611190634277 0.290617011204044 -0.894427191 -0.760845213036861 0.179611190632978
    -0.5527864045 -0.760845213033849 0.581234022404097 0 -0.760845213036861 0.179611190632978
    0.5527864045 -0.760845213037948 -0.470228201835026 0.3416407864988 -0.760845213037948
    -0.470228201835026 -0.3416407864988
"""
_ICOSAHEDRON_VI = """
     0 1 2  0 2 3  0 3 4  0 4 5  0 5 1  1 8 2  2 7 3  3 6 4  4 10 5  5 9 1  1 9 8  2 8 7  3 7 6
    4 6 10  5 10 9  11 9 10  11 8 9  11 7 8  11 6 7  11 10 6
"""
_OCTAHEDRON_V = """
     1 0 0  0 1 0  0 0 1 -1 0 0  0 -1 0  0 0 -1
"""
_OCTAHEDRON_N = """
     0.577350269189 0.577350269189 0.577350269189  0.577350269189 0.577350269189 -0.577350269189
    0.577350269189 -0.577350269189 0.577350269189  0.577350269189 -0.577350269189
    -0.577350269189 -0.577350269189 0.577350269189 0.577350269189 -0.577350269189 0.577350269189
    -0.577350269189 -0.577350269189 -0.577350269189 0.577350269189 -0.577350269189
    -0.577350269189 -0.577350269189
"""
_OCTAHEDRON_VI = """
     0 1 2  0 5 1  0 2 4  0 4 5  3 2 1  3 1 5  3 4 2  3 5 4
"""
_RHOMBICDODECAHEDRON_V = """
     0 0 1  0.707106781187 0 0.5  0 0.707106781187 0.5 -0.707106781187 0 0.5  0 -0.707106781187
    0.5  0.707106781187 0.707106781187 0 -0.707106781187 0.707106781187 0 -0.707106781187
    -0.707106781187 0  0.707106781187 -0.707106781187 0  0.707106781187 0 -0.5  0 0.707106781187
    -0.5 -0.707106781187 0 -0.5  0 -0.707106781187 -0.5  0 0 -1
"""
_RHOMBICDODECAHEDRON_N = """
     0.353553390594 0.353553390594 0.5 -0.353553390594 0.353553390594 0.5 -0.353553390594
    -0.353553390594 0.5  0.353553390594 -0.353553390594 0.5  0 1 0 -1 0 0  0 -1 0  1 0 0
    0.353553390594 0.353553390594 -0.5 -0.353553390594 0.353553390594 -0.5 -0.353553390594
    -0.353553390594 -0.5  0.353553390594 -0.353553390594 -0.5
"""
_RHOMBICDODECAHEDRON_VI = """
     0 1 5 2  0 2 6 3  0 3 7 4  0 4 8 1  5 10 6 2  6 11 7 3  7 12 8 4  8 9 5 1  5 9 13 10  6 10
    13 11  7 11 13 12  8 12 13 9
"""
_TETRAHEDRON_V = """
     1 0 0 -0.333333333333 0.942809041582 0 -0.333333333333 -0.471404520791 0.816496580928
    -0.333333333333 -0.471404520791 -0.816496580928
"""
_TETRAHEDRON_N = """
    -1 0 0  0.333333333333 -0.942809041582 0  0.333333333333 0.471404520791 -0.816496580928
    0.333333333333 0.471404520791 0.816496580928
"""
_TETRAHEDRON_VI = """
     1 3 2  0 2 3  0 3 1  0 1 2
"""
