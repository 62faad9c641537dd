"""Texture coordinates of the eight texture units (GL 1.3 multitexture):
glMultiTexCoord in immediate mode, each unit's client array
(glClientActiveTexture), display lists, the attribute stacks, queries and
errors, against Mesa's compatibility profile through PyOpenGL.

Until fixedfunc textures, the coordinates are made visible by a GLSL
program that writes gl_MultiTexCoordN (or gl_TexCoord[N] through the
built-in varying) to the fragment color.  The values are dyadic fractions,
so that the color arithmetic is exact in both."""
import numpy as np
import pytest

import fixedfunc.gl
from fixedfunc import testing

EXACT = dict(max_off_fraction=0.0, off_threshold=0)
# Until texturing lands, fixedfunc may lack glActiveTexture (the server
# active unit GL_CURRENT_TEXTURE_COORDS reads); its queries wait for it.
HAS_ACTIVE_TEXTURE = hasattr(fixedfunc.gl, "glActiveTexture")

FS = """varying vec4 v;
void main() { gl_FragColor = v; }
"""


def _program(GL, expr, fs=FS, vs=None):
    """A program drawing ``expr`` (a vec4 of the vertex's attributes) as the color."""
    vs = vs or f"""varying vec4 v;
void main() {{
    v = {expr};
    gl_Position = ftransform();
}}
"""
    prog = GL.glCreateProgram()
    for kind, text in ((GL.GL_VERTEX_SHADER, vs), (GL.GL_FRAGMENT_SHADER, fs)):
        sh = GL.glCreateShader(kind)
        GL.glShaderSource(sh, text)
        GL.glCompileShader(sh)
        assert GL.glGetShaderiv(sh, GL.GL_COMPILE_STATUS), GL.glGetShaderInfoLog(sh)
        GL.glAttachShader(prog, sh)
    GL.glLinkProgram(prog)
    assert GL.glGetProgramiv(prog, GL.GL_LINK_STATUS), GL.glGetProgramInfoLog(prog)
    return prog


def _unit_program(GL, unit):
    """Unit ``unit``'s (s, t, r, q) as (s, t, 3/4 r + 1/4 q): the fill of a
    short form (r = 0, q = 1) shows as 1/4 in blue."""
    tc = f"gl_MultiTexCoord{unit}"
    return _program(GL, f"vec4({tc}.x, {tc}.y, 0.75 * {tc}.z + 0.25 * {tc}.w, 1.0)")


def _pair_program(GL, a, b):
    """Units ``a`` and ``b``: (a.s, a.t, b.s + b.q / 4)."""
    return _program(GL, f"vec4(gl_MultiTexCoord{a}.xy, gl_MultiTexCoord{b}.x * 0.75 + "
                        f"gl_MultiTexCoord{b}.w * 0.25, 1.0)")


def _quad(GL, x, y, w, h, per_vertex=None):
    """A triangle strip over (x, y, w, h); ``per_vertex(k, sx, sy)`` before
    each vertex (sx, sy: 0 or 1, the corner)."""
    GL.glBegin(GL.GL_TRIANGLE_STRIP)
    for k, (sx, sy) in enumerate(((0, 0), (1, 0), (0, 1), (1, 1))):
        if per_vertex is not None:
            per_vertex(k, sx, sy)
        GL.glVertex2f(x + sx * w, y + sy * h)
    GL.glEnd()


def _form_values(n, t, sx, sy):
    """A corner's coordinates for a glMultiTexCoord<n><t> form."""
    if t in "si":
        return [sx, sy, 1 - sy, 1][:n]
    return [0.25 + 0.5 * sx, 0.125 + 0.75 * sy, 0.75 - 0.5 * sy, 0.5 + 0.25 * sx][:n]


FORMS = [(n, t, v) for n in (1, 2, 3, 4) for t in "sifd" for v in ("", "v")]


def test_immediate_forms(check):
    """Every glMultiTexCoord form, per vertex, each on a unit of its own
    (GL_TEXTURE0 too); a short form fills (0, 0, 1) as glTexCoord does."""
    def scene(GL, GLU):
        programs = [_unit_program(GL, u) for u in range(8)]
        for i, (n, t, v) in enumerate(FORMS):
            unit = (3 * i + 1) % 8
            func = getattr(GL, f"glMultiTexCoord{n}{t}{v}")
            target = GL.GL_TEXTURE0 + unit
            GL.glUseProgram(programs[unit])

            def corner(k, sx, sy, func=func, target=target, n=n, t=t, v=v):
                values = _form_values(n, t, sx, sy)
                if not v:
                    func(target, *values)
                elif k % 3 == 0:
                    func(target, values)  # a list
                elif k % 3 == 1:
                    func(target, tuple(values))
                else:
                    func(target, np.array(values))
            _quad(GL, -1 + (i % 8) * 0.25, -1 + (i // 8) * 0.5, 0.25, 0.5, corner)
    check(scene, 64, 64, **EXACT)


def test_units_set_before_glbegin(check):
    """Coordinates set outside glBegin/glEnd are constant over the primitives
    after them, across batches (a state change between draws them) and the
    ones never set keep (0, 0, 0, 1); glMultiTexCoord with GL_TEXTURE0 is
    glTexCoord, and Mesa takes the unit as target & 7."""
    def scene(GL, GLU):
        GL.glUseProgram(_pair_program(GL, 5, 2))
        GL.glMultiTexCoord2f(GL.GL_TEXTURE5, 0.5, 0.25)
        _quad(GL, -1, -1, 0.5, 0.5)
        GL.glMultiTexCoord1f(GL.GL_TEXTURE2, 0.75)
        _quad(GL, -0.5, -1, 0.5, 0.5)  # (the same batch)
        GL.glPointSize(2.0)  # draws the batch: the values carry over
        _quad(GL, 0, -1, 0.5, 0.5)
        GL.glMultiTexCoord4f(GL.GL_TEXTURE5 + 8, 1.0, 0.5, 0.0, 1.0)  # unit 5 again
        GL.glMultiTexCoord2f(GL.GL_TEXTURE2 + 16, 0.25, 0.0)  # unit 2
        _quad(GL, 0.5, -1, 0.5, 0.5)
        GL.glUseProgram(_pair_program(GL, 0, 3))  # unit 3 never set
        GL.glTexCoord2f(0.25, 0.75)
        _quad(GL, -1, -0.5, 0.5, 0.5)
        GL.glMultiTexCoord2f(GL.GL_TEXTURE0, 0.5, 0.5)  # is glTexCoord2f
        _quad(GL, -0.5, -0.5, 0.5, 0.5)
        GL.glMultiTexCoord2f(0, 0.75, 0.25)  # 0 & 7: unit 0
        _quad(GL, 0, -0.5, 0.5, 0.5)
        GL.glMultiTexCoord2f(GL.GL_TEXTURE3, 0.5, 0.5)
        GL.glUseProgram(_pair_program(GL, 3, 0))  # unit 3 set, then the program changes
        _quad(GL, 0.5, -0.5, 0.5, 0.5)
        GL.glUseProgram(_program(GL, "gl_MultiTexCoord7"))  # never set: (0, 0, 0, 1)
        _quad(GL, -1, 0, 0.5, 0.5)
    check(scene, 64, 64, **EXACT)


def test_all_units_per_vertex(check):
    """All eight units set at every vertex of one primitive, each its own
    values, read by four programs two units at a time; then through
    gl_TexCoord[] (the built-in varying)."""
    def geometry(GL):
        GL.glBegin(GL.GL_TRIANGLES)
        for k, (x, y) in enumerate(((0.0, 0.0), (1.0, 0.0), (0.0, 1.0))):
            for unit in range(8):
                a = ((unit + k) % 4) * 0.25
                b = ((unit * 3 + k) % 5) * 0.125
                GL.glMultiTexCoord4f(GL.GL_TEXTURE0 + unit, a, b, 1.0 - a, 0.5 + b)
            GL.glVertex2f(x, y)
        GL.glEnd()

    def scene(GL, GLU):
        for i, (a, b) in enumerate(((0, 1), (2, 3), (4, 5), (6, 7), (7, 0), (1, 6))):
            GL.glUseProgram(_pair_program(GL, a, b))
            GL.glLoadIdentity()
            GL.glTranslatef(-1 + (i % 3) * 0.66, -1 + (i // 3) * 1.0, 0.0)
            GL.glScalef(0.6, 0.9, 1.0)
            geometry(GL)
        vs = ("void main() {\n" + "".join(f"    gl_TexCoord[{u}] = gl_MultiTexCoord{u};\n"
                                           for u in range(8)) +
              "    gl_Position = ftransform();\n}\n")
        fs = ("void main() { gl_FragColor = vec4(gl_TexCoord[3].x, gl_TexCoord[6].y, "
              "gl_TexCoord[1].w - 0.5, 1.0); }\n")
        GL.glUseProgram(_program(GL, None, fs, vs))
        GL.glLoadIdentity()
        GL.glTranslatef(0.4, 0.1, 0.0)
        GL.glScalef(0.6, 0.9, 1.0)
        geometry(GL)
    check(scene, 64, 64, **EXACT)


# -- client arrays ---------------------------------------------------------------------
TYPES = {"GL_SHORT": np.int16, "GL_INT": np.int32, "GL_FLOAT": np.float32,
         "GL_DOUBLE": np.float64}
VERTS = np.array([(x, y) for y in (-1.0, -0.5, 0.0, 0.5, 1.0) for x in (-1.0, -0.5, 0.0, 0.5, 1.0)],
                 np.float32)
INDICES = np.array([i + 5 * j + d for j in range(4) for i in range(4)
                    for d in (0, 1, 5, 1, 6, 5)], np.uint32)


def _coords(size, type_):
    """Per vertex of VERTS: ``size`` coordinates in ``type_`` (integers 0, 1).

    A scene keeps every array it hands to glTexCoordPointer alive itself:
    PyOpenGL keeps one texture coordinate array per context, not one per
    unit, so a temporary given to one unit is freed when the next unit's is
    set, and Mesa then reads freed memory (test_display_lists failed so, now
    and then, in CI: Mesa's frame took another allocation's bytes)."""
    x, y = VERTS[:, 0], VERTS[:, 1]
    if type_ in ("GL_SHORT", "GL_INT"):
        cols = [(x > 0), (y > 0), (x < 0), (y < 0.5)]
    else:
        cols = [(x + 1) / 2, (y + 1) / 2, (1 - x) / 4, 0.5 + y / 4]
    return np.stack(cols[:size], axis=1).astype(TYPES[type_])


@pytest.mark.parametrize("draw", ["arrays", "elements", "element"])
def test_unit_arrays(check, draw):
    """Each unit's own array (glClientActiveTexture + glTexCoordPointer):
    every size, the four types, strides; unit 0's array alongside, and a
    unit whose array is off takes its current value."""
    cases = [(1, 1, "GL_SHORT", 0), (2, 2, "GL_INT", 0), (3, 3, "GL_FLOAT", 20),
             (4, 4, "GL_DOUBLE", 0), (5, 2, "GL_FLOAT", 12), (6, 3, "GL_DOUBLE", 40),
             (7, 4, "GL_FLOAT", 0), (0, 2, "GL_DOUBLE", 0)]

    def scene(GL, GLU):
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glVertexPointer(2, GL.GL_FLOAT, 0, VERTS)
        kept = []
        for unit, size, type_, stride in cases:
            data = _coords(size, type_)
            if stride:  # padded rows, read with the stride
                itemsize = data.itemsize
                padded = np.zeros((len(data), stride // itemsize), data.dtype)
                padded[:, :size] = data
                data = padded
            kept.append(data)
            GL.glClientActiveTexture(GL.GL_TEXTURE0 + unit)
            GL.glTexCoordPointer(size, getattr(GL, type_), stride, data)
            GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glClientActiveTexture(GL.GL_TEXTURE6)
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)  # unit 6: its current value
        GL.glMultiTexCoord3f(GL.GL_TEXTURE6, 0.25, 0.5, 1.0)
        for i, (a, b) in enumerate(((1, 2), (3, 4), (5, 6), (7, 0))):
            GL.glUseProgram(_pair_program(GL, a, b))
            GL.glLoadIdentity()
            GL.glTranslatef(-0.5 + (i % 2), -0.5 + (i // 2), 0.0)
            GL.glScalef(0.45, 0.45, 1.0)
            if draw == "arrays":
                GL.glDrawArrays(GL.GL_POINTS, 0, len(VERTS))
                GL.glDrawArrays(GL.GL_TRIANGLE_STRIP, 0, 10)
            elif draw == "elements":
                GL.glDrawElements(GL.GL_TRIANGLES, len(INDICES), GL.GL_UNSIGNED_INT, INDICES)
            else:
                GL.glBegin(GL.GL_TRIANGLES)
                for index in INDICES.tolist():
                    GL.glArrayElement(index)
                GL.glEnd()
    check(scene, 64, 64, **EXACT)


def test_array_element_sets_current_values(check):
    """glArrayElement outside glBegin/glEnd sets each enabled unit's current
    value; a primitive after it without arrays draws with them."""
    def scene(GL, GLU):
        GL.glUseProgram(_pair_program(GL, 4, 1))
        kept = []  # (PyOpenGL keeps one texture coordinate array alive, not one a unit)
        for unit, size in ((4, 2), (1, 4)):
            GL.glClientActiveTexture(GL.GL_TEXTURE0 + unit)
            kept.append(_coords(size, "GL_FLOAT"))
            GL.glTexCoordPointer(size, GL.GL_FLOAT, 0, kept[-1])
            GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glArrayElement(7)
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)  # unit 1 only
        GL.glClientActiveTexture(GL.GL_TEXTURE4)
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        _quad(GL, -1, -1, 1, 1)
        GL.glArrayElement(18)  # nothing enabled: nothing changes
        _quad(GL, 0, 0, 1, 1)
    check(scene, 32, 32, **EXACT)


@pytest.mark.parametrize("fmt", ["GL_T2F_V3F", "GL_T4F_V4F", "GL_T2F_C4F_N3F_V3F"])
def test_interleaved_arrays_on_unit_2(check, fmt):
    """glInterleavedArrays sets the client active unit's coordinate array
    (unit 2) and leaves unit 0's as it was."""
    tex, extra = {"GL_T2F_V3F": (2, 0), "GL_T4F_V4F": (4, 0), "GL_T2F_C4F_N3F_V3F": (2, 7)}[fmt]
    vsize = 4 if fmt == "GL_T4F_V4F" else 3
    rows = []
    for (x, y), tc in zip(VERTS.tolist(), _coords(4, "GL_FLOAT").tolist()):
        rows.append(tc[:tex] + [0.5, 0.25, 1.0, 1.0, 0.0, 0.0, 1.0][:extra]
                    + [x, y, 0.0, 1.0][:vsize])
    data = np.array(rows, np.float32)

    def scene(GL, GLU):
        GL.glUseProgram(_pair_program(GL, 2, 0))
        unit0 = _coords(2, "GL_FLOAT")[::-1].copy()  # (kept: see _coords)
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, unit0)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)  # unit 0's
        GL.glClientActiveTexture(GL.GL_TEXTURE2)
        GL.glInterleavedArrays(getattr(GL, fmt), 0, data)
        GL.glDrawElements(GL.GL_TRIANGLES, len(INDICES), GL.GL_UNSIGNED_INT, INDICES)
        GL.glUseProgram(_pair_program(GL, 0, 2))
        GL.glScalef(0.5, 0.5, 1.0)
        GL.glDrawArrays(GL.GL_TRIANGLE_STRIP, 5, 10)
    check(scene, 32, 32, **EXACT)


# -- display lists ---------------------------------------------------------------------
def test_display_lists(check):
    """glMultiTexCoord compiled into lists: set before the first vertex (a
    prebuilt chunk), per vertex (replayed), outside a primitive; the
    coordinates a list leaves are current after it; array draws and
    glArrayElement compiled with the units' arrays as they were."""
    def scene(GL, GLU):
        GL.glUseProgram(_pair_program(GL, 3, 6))
        lists = GL.glGenLists(4)
        GL.glNewList(lists, GL.GL_COMPILE)
        GL.glMultiTexCoord2f(GL.GL_TEXTURE3, 0.25, 0.75)
        _quad(GL, -1, -1, 0.5, 0.5)
        GL.glEndList()
        GL.glNewList(lists + 1, GL.GL_COMPILE)
        _quad(GL, -0.5, -1, 0.5, 0.5, lambda k, sx, sy: (
            GL.glMultiTexCoord2f(GL.GL_TEXTURE3, 0.5 * sx, 0.25 + 0.5 * sy),
            GL.glMultiTexCoord4f(GL.GL_TEXTURE6, 0.25 * k, 0, 0, 1.0)))
        GL.glEndList()
        unit6, unit3 = _coords(4, "GL_FLOAT"), _coords(2, "GL_SHORT")  # (kept: see _coords)
        GL.glClientActiveTexture(GL.GL_TEXTURE6)
        GL.glTexCoordPointer(4, GL.GL_FLOAT, 0, unit6)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glClientActiveTexture(GL.GL_TEXTURE3)
        GL.glTexCoordPointer(2, GL.GL_SHORT, 0, unit3)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glVertexPointer(2, GL.GL_FLOAT, 0, VERTS * 0.25 + 0.25)
        GL.glNewList(lists + 2, GL.GL_COMPILE)
        GL.glDrawElements(GL.GL_TRIANGLES, len(INDICES), GL.GL_UNSIGNED_INT, INDICES)
        GL.glBegin(GL.GL_POINTS)
        for i in range(0, 25, 3):
            GL.glArrayElement(i)
        GL.glEnd()
        GL.glEndList()
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)  # (the list has the data)
        GL.glClientActiveTexture(GL.GL_TEXTURE6)
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
        GL.glNewList(lists + 3, GL.GL_COMPILE_AND_EXECUTE)
        GL.glMultiTexCoord3f(GL.GL_TEXTURE6, 1.0, 0.0, 0.5)  # outside a primitive
        GL.glEndList()
        GL.glMultiTexCoord2f(GL.GL_TEXTURE3, 1.0, 1.0)
        GL.glCallList(lists)  # its 0.25, 0.75
        _quad(GL, -1, -0.5, 0.5, 0.5)  # still the list's
        GL.glCallList(lists + 1)
        _quad(GL, -0.5, -0.5, 0.5, 0.5)  # the list's last vertex's
        GL.glCallList(lists + 2)
        GL.glMultiTexCoord4f(GL.GL_TEXTURE6, 0, 0, 0, 0)
        GL.glCallList(lists + 3)
        _quad(GL, 0.5, -1, 0.5, 0.5)
    check(scene, 64, 64, **EXACT)


# -- the attribute stacks ----------------------------------------------------------------
def test_push_pop_current_and_client_attribs(check):
    """glPushAttrib(GL_CURRENT_BIT) saves every unit's current coordinates;
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT) every unit's array and
    the client active unit."""
    def scene(GL, GLU):
        GL.glUseProgram(_pair_program(GL, 2, 5))
        GL.glMultiTexCoord2f(GL.GL_TEXTURE2, 0.75, 0.25)
        GL.glPushAttrib(GL.GL_CURRENT_BIT)
        GL.glMultiTexCoord2f(GL.GL_TEXTURE2, 0.0, 0.0)
        GL.glMultiTexCoord1f(GL.GL_TEXTURE5, 1.0)
        _quad(GL, -1, -1, 0.5, 0.5)
        GL.glPopAttrib()  # unit 2 back to (0.75, 0.25), unit 5 to its default
        _quad(GL, -0.5, -1, 0.5, 0.5)
        GL.glMultiTexCoord1f(GL.GL_TEXTURE5, 0.5)
        GL.glPushAttrib(GL.GL_CURRENT_BIT)
        GL.glPopAttrib()  # nothing changed
        _quad(GL, 0, -1, 0.5, 0.5)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glVertexPointer(2, GL.GL_FLOAT, 0, VERTS * 0.5)
        kept = [_coords(2, "GL_FLOAT"), _coords(2, "GL_FLOAT")[::-1].copy(),
                _coords(4, "GL_FLOAT"), _coords(1, "GL_SHORT")]  # (see _coords)
        GL.glClientActiveTexture(GL.GL_TEXTURE2)
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, kept[0])
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glPushClientAttrib(GL.GL_CLIENT_VERTEX_ARRAY_BIT)
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, kept[1])
        GL.glClientActiveTexture(GL.GL_TEXTURE5)
        GL.glTexCoordPointer(4, GL.GL_FLOAT, 0, kept[2])
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glTranslatef(-0.5, 0.5, 0.0)
        GL.glDrawElements(GL.GL_TRIANGLES, len(INDICES), GL.GL_UNSIGNED_INT, INDICES)
        GL.glPopClientAttrib()  # unit 2's first array, unit 5 off, unit 2 client active
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)  # (unit 2's)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glTranslatef(1.0, 0.0, 0.0)
        GL.glDrawElements(GL.GL_TRIANGLES, len(INDICES), GL.GL_UNSIGNED_INT, INDICES)
        GL.glTexCoordPointer(1, GL.GL_SHORT, 0, kept[3])  # unit 2's again
        GL.glTranslatef(0.0, -1.0, 0.0)
        GL.glDrawElements(GL.GL_TRIANGLES, len(INDICES), GL.GL_UNSIGNED_INT, INDICES)
    check(scene, 64, 64, **EXACT)


# -- queries and errors ----------------------------------------------------------------
def _outcome(GL, fn):
    try:
        value = fn()
    except GL.GLError as exc:
        return ("GLError", int(exc.err))
    if isinstance(value, np.ndarray):
        return (str(value.dtype), value.tolist())
    if isinstance(value, np.generic):
        return (type(value).__name__, value.item())
    return value


def _queries(GL, GLU):
    out = []

    def q(label, fn):
        out.append((label, _outcome(GL, fn)))

    def arrays(label):
        q(label + " unit", lambda: GL.glGetIntegerv(GL.GL_CLIENT_ACTIVE_TEXTURE))
        for pname in ("GL_TEXTURE_COORD_ARRAY", "GL_TEXTURE_COORD_ARRAY_SIZE",
                      "GL_TEXTURE_COORD_ARRAY_TYPE", "GL_TEXTURE_COORD_ARRAY_STRIDE"):
            q(label + pname, lambda: GL.glGetIntegerv(getattr(GL, pname)))
        q(label + " enabled", lambda: GL.glIsEnabled(GL.GL_TEXTURE_COORD_ARRAY))

    arrays("initial")
    q("max coords", lambda: GL.glGetIntegerv(GL.GL_MAX_TEXTURE_COORDS))
    data = np.zeros((4, 4), np.float64)
    GL.glClientActiveTexture(GL.GL_TEXTURE3)
    GL.glTexCoordPointer(3, GL.GL_DOUBLE, 32, data)
    GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    arrays("unit 3")
    GL.glClientActiveTexture(GL.GL_TEXTURE0)
    arrays("unit 0 again")
    GL.glClientActiveTexture(GL.GL_TEXTURE3)
    GL.glPushClientAttrib(GL.GL_CLIENT_VERTEX_ARRAY_BIT)
    GL.glClientActiveTexture(GL.GL_TEXTURE7)
    GL.glTexCoordPointer(1, GL.GL_SHORT, 0, np.zeros(4, np.int16))
    GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    arrays("unit 7 pushed")
    GL.glPopClientAttrib()
    arrays("popped")
    GL.glClientActiveTexture(GL.GL_TEXTURE7)
    arrays("unit 7 popped")
    GL.glPushClientAttrib(GL.GL_CLIENT_PIXEL_STORE_BIT)
    GL.glClientActiveTexture(GL.GL_TEXTURE1)
    GL.glPopClientAttrib()
    arrays("pixel store pop keeps the unit")
    # Errors: a unit past 7, or no texture enum, is GL_INVALID_ENUM and changes nothing.
    for bad in (GL.GL_TEXTURE0 + 8, 0, GL.GL_TEXTURE0 - 1):
        q(f"bad {bad}", lambda: GL.glClientActiveTexture(bad))
        q(f"after bad {bad}", lambda: GL.glGetIntegerv(GL.GL_CLIENT_ACTIVE_TEXTURE))
    q("same unit", lambda: GL.glClientActiveTexture(GL.GL_TEXTURE1))
    GL.glBegin(GL.GL_POINTS)
    GL.glClientActiveTexture(GL.GL_TEXTURE4)  # refused there
    q("end", GL.glEnd)
    q("after inside", lambda: GL.glGetIntegerv(GL.GL_CLIENT_ACTIVE_TEXTURE))
    GL.glInterleavedArrays(GL.GL_T4F_V4F, 0, np.zeros(32, np.float32))
    arrays("interleaved on unit 1")
    GL.glClientActiveTexture(GL.GL_TEXTURE0)
    arrays("interleaved left unit 0")
    # The current coordinates: GL_CURRENT_TEXTURE_COORDS is the server
    # active unit's (unit 0 without glActiveTexture), whatever the client's.
    GL.glMultiTexCoord3f(GL.GL_TEXTURE0 + 8, 0.1, 0.2, 0.3)  # unit 0 (8 & 7)
    GL.glMultiTexCoord2s(GL.GL_TEXTURE5, -3, 7)
    GL.glMultiTexCoord4iv(GL.GL_TEXTURE6, [70000, -1, 2, 3])
    GL.glBegin(GL.GL_POINTS)
    GL.glMultiTexCoord2d(GL.GL_TEXTURE1, 0.1, 1e-50)
    GL.glVertex2f(0.0, 0.0)
    GL.glEnd()
    GL.glClientActiveTexture(GL.GL_TEXTURE6)
    q("current unit 0", lambda: GL.glGetFloatv(GL.GL_CURRENT_TEXTURE_COORDS))
    q("current unit 0 int", lambda: GL.glGetIntegerv(GL.GL_CURRENT_TEXTURE_COORDS))
    if HAS_ACTIVE_TEXTURE:
        for unit in (1, 5, 6, 7):
            GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
            q(f"current unit {unit}", lambda: GL.glGetFloatv(GL.GL_CURRENT_TEXTURE_COORDS))
        GL.glMultiTexCoord4f(GL.GL_TEXTURE7, 0.5, 0.25, 0.125, 2.0)
        GL.glPushAttrib(GL.GL_CURRENT_BIT)
        GL.glMultiTexCoord4f(GL.GL_TEXTURE7, 1, 1, 1, 1)
        GL.glMultiTexCoord4f(GL.GL_TEXTURE1, 1, 1, 1, 1)
        GL.glPopAttrib()
        for unit in (1, 7):
            GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
            q(f"popped current {unit}", lambda: GL.glGetFloatv(GL.GL_CURRENT_TEXTURE_COORDS))
        GL.glActiveTexture(GL.GL_TEXTURE0)
    return out


def test_queries_and_errors(backend):
    """GL_CLIENT_ACTIVE_TEXTURE and the client active unit's array queries,
    glClientActiveTexture's errors (raised after the call, state unchanged),
    the stacks, and the current coordinates, as Mesa answers them."""
    expected = testing.run_mesa(_queries)
    actual = testing.run_fixedfunc(_queries, backend)
    assert [e[0] for e in expected] == [a[0] for a in actual]
    for e, a in zip(expected, actual):
        assert e == a


def test_arb_names(check):
    """ARB_multitexture's names (OpenGL.GL.ARB.multitexture, as ``fixedfunc
    run`` gives that module) are the same calls and enums."""
    def scene(GL, GLU):
        if GL is fixedfunc.gl:
            from fixedfunc import run
            arb = run.build_module("OpenGL.GL.ARB.multitexture")
        else:
            import OpenGL.GL.ARB.multitexture as arb
        GL.glUseProgram(_pair_program(GL, 1, 4))
        arb.glClientActiveTextureARB(arb.GL_TEXTURE4_ARB)
        GL.glTexCoordPointer(1, GL.GL_FLOAT, 0, _coords(1, "GL_FLOAT"))
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glVertexPointer(2, GL.GL_FLOAT, 0, VERTS)
        arb.glMultiTexCoord2fARB(arb.GL_TEXTURE1_ARB, 0.25, 0.75)
        assert GL.glGetIntegerv(arb.GL_CLIENT_ACTIVE_TEXTURE_ARB) == GL.GL_TEXTURE4
        GL.glDrawElements(GL.GL_TRIANGLES, 24, GL.GL_UNSIGNED_INT, INDICES)
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
        _quad(GL, 0, 0, 1, 1, lambda k, sx, sy: arb.glMultiTexCoord2ivARB(
            GL.GL_TEXTURE1, [sx, sy]))
    check(scene, 32, 32, **EXACT)


def test_active_attributes(backend):
    """A program's gl_MultiTexCoordN are its active built-in attributes."""
    def fn(GL, GLU):
        prog = _program(GL, "gl_MultiTexCoord2 + gl_MultiTexCoord7 * gl_MultiTexCoord0.x")
        n = int(GL.glGetProgramiv(prog, GL.GL_ACTIVE_ATTRIBUTES))
        found = sorted((str(GL.glGetActiveAttrib(prog, i)[0]), int(GL.glGetActiveAttrib(prog, i)[2]))
                       for i in range(n))
        return found, [int(GL.glGetAttribLocation(prog, f"gl_MultiTexCoord{u}"))
                       for u in (0, 2, 7)]
    expected = testing.run_mesa(fn)
    assert testing.run_fixedfunc(fn, backend) == expected


# -- the common case stays cheap -----------------------------------------------------------
def test_batches_without_units_build_no_unit_columns():
    """A batch that never sets units 1-7 builds no column for them, and a
    stream reset seeds none: their current values live on the assembler."""
    def fn(gl, glu):
        asm = fixedfunc.context.current().state.asm
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glTexCoord2f(0.5, 0.5)
        for _ in range(3):
            gl.glVertex2f(0.0, 0.0)
        gl.glEnd()
        plain = sorted(asm.build().texcoords)
        gl.glMultiTexCoord2f(gl.GL_TEXTURE3, 0.25, 0.5)
        with_unit = sorted(asm.build().texcoords)
        gl.glFinish()  # draws and resets the stream
        after = (sorted(asm.build().texcoords) if asm.segments else [],
                 asm.current_texcoord(3), len(asm.stream))
        return plain, with_unit, after
    plain, with_unit, (after, current, records) = testing.run_fixedfunc(fn)
    assert plain == [] and with_unit == [3] and after == []
    assert current == (0.25, 0.5, 0.0, 1.0)
    assert records == 3 * 5  # the seeded color, normal and texcoord only


def test_units_join_the_vertex_format(check):
    """glMultiTexCoord is a vbo_exec attribute like glTexCoord: it grows
    Mesa's vertex format, which decides whether a color set before glBegin
    is read as a constant (fixed-function, under a perspective)."""
    def scene(GL, GLU):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GLU.gluPerspective(50.0, 1.0, 0.5, 10.0)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glTranslatef(0.0, 0.0, -2.5)
        GL.glRotatef(50.0, 1.0, 0.3, 0.0)
        for i in range(6):
            GL.glColor3f(0.3 + 0.1 * i, 0.7, 0.2 + 0.13 * i)
            if i % 2:
                GL.glMultiTexCoord2f(GL.GL_TEXTURE0 + i, 0.5, 0.5)
            GL.glBegin(GL.GL_TRIANGLE_STRIP)
            for k in range(12):
                if i >= 3 and k == 5:
                    GL.glMultiTexCoord1f(GL.GL_TEXTURE0 + i + 1, 0.25)
                GL.glVertex3f(-1 + (k // 2) * 0.35, -1 + i * 0.33 + (k % 2) * 0.3, 0.1 * k)
            GL.glEnd()
    check(scene, 64, 64, **EXACT)


# -- through fixed-function texturing ---------------------------------------------------
def _texture(GL, unit, seed):
    rng = np.random.default_rng(seed)
    texels = (rng.random((8, 8, 4)) * 255).astype(np.uint8)
    GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 8, 8, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    texels)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glEnable(GL.GL_TEXTURE_2D)


@pytest.mark.skipif(not HAS_ACTIVE_TEXTURE, reason="fixedfunc does not texture yet")
def test_fixed_function_multitexture(check):
    """Three modulated texture units fed per vertex in immediate mode and a
    display list, then by unit 1's array with unit 5's current value."""
    def scene(GL, GLU):
        for unit, seed in ((0, 1), (1, 2), (5, 3)):
            _texture(GL, unit, seed)

        def quad(x, y):
            GL.glBegin(GL.GL_QUADS)
            for sx, sy in ((0, 0), (1, 0), (1, 1), (0, 1)):
                GL.glMultiTexCoord2f(GL.GL_TEXTURE0, sx, sy)
                GL.glMultiTexCoord2f(GL.GL_TEXTURE1, 1 - sy, sx * 0.5)
                GL.glMultiTexCoord2f(GL.GL_TEXTURE5, sy * 2, sx)
                GL.glVertex2f(x + 0.9 * sx, y + 0.9 * sy)
            GL.glEnd()
        quad(-0.95, -0.95)
        lst = GL.glGenLists(1)
        GL.glNewList(lst, GL.GL_COMPILE)
        quad(-0.95, 0.05)
        GL.glEndList()
        GL.glCallList(lst)
        GL.glMultiTexCoord2f(GL.GL_TEXTURE5, 0.3, 0.6)  # constant for the arrays
        verts = np.array([(0, 0), (0.9, 0), (0.9, 0.9), (0, 0.9)], np.float32)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glVertexPointer(2, GL.GL_FLOAT, 0, verts)
        GL.glClientActiveTexture(GL.GL_TEXTURE1)
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, verts * 1.1)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glDrawArrays(GL.GL_QUADS, 0, 4)
    check(scene, 48, 48, **EXACT)
