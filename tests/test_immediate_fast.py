"""The immediate-mode flush's fast paths, exact against Mesa.

The batch build reads each vertex's attributes by a gather when the stream
repeats one record pattern (glNormal + glVertex, glColor + glVertex,
glColor + glNormal + glVertex) and by a forward fill otherwise; the quad
split's clip test is skipped when the batch's bounding box shows every
vertex inside.  Each scene below sits where a wrong answer shows: a lit
grid under a perspective, bow-tie quad strips against the volume's side.
"""
import numpy as np
import pytest

from fixedfunc import vertexdata

from test_primitives import QUAD_COLOURS, check_exact


def _perspective(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 6.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.0, 0.0, -2.2)
    gl.glRotatef(-35.0, 1.0, 0.3, 0.0)


def _lit(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.4, 0.8, 1.0, 0.0])
    gl.glEnable(gl.GL_COLOR_MATERIAL)


def _grid_point(i, j, n=6):
    x, y = -1.0 + 2.0 * i / n, -1.0 + 2.0 * j / n
    return x, y, 0.2 * x * y, (-0.2 * y, -0.2 * x, 1.0)


# Per vertex, the calls before its glVertex: a record pattern, or an irregular
# mix (a vertex with two normals, one with none, a color every third vertex).
PATTERNS = {
    "normal": lambda k: "n",
    "color": lambda k: "c",
    "color_normal": lambda k: "cn",
    "normal_color": lambda k: "nc",
    "irregular": lambda k: ("nn", "", "cn", "n", "c")[k % 5],
}


@pytest.mark.parametrize("pattern", sorted(PATTERNS))
@pytest.mark.parametrize("mode", ["GL_QUAD_STRIP", "GL_TRIANGLE_STRIP"])
def test_record_patterns(check, pattern, mode):
    calls = PATTERNS[pattern]

    def scene(gl, glu):
        _perspective(gl)
        _lit(gl)
        k = 0
        for i in range(6):
            gl.glBegin(getattr(gl, mode))
            for j in range(7):
                for di in (0, 1):
                    x, y, z, n = _grid_point(i + di, j)
                    for call in calls(k):
                        if call == "n":
                            gl.glNormal3f(*n)
                        else:
                            gl.glColor3f(*QUAD_COLOURS[k % 8])
                    gl.glVertex3f(x, y, z)
                    k += 1
            gl.glEnd()
    check(scene, 48, 48)


# x of the corner vertex that decides whether the batch reaches past the
# clip volume's right side (identity matrices: clip x is x): on the side,
# one float32 ulp past it, and a hair inside.
EDGES = {"on": 1.0, "ulp_out": float(np.nextafter(np.float32(1.0), np.float32(2.0))),
         "inside": 0.9999}


@pytest.mark.parametrize("edge", sorted(EDGES))
def test_quad_strip_split_at_the_volume_side(backend, edge):
    """Bow-tie quad strips (their split shows) in one batch, one vertex on,
    just past or just inside the right side: only the one past it sends the
    chunk through llvmpipe's pipeline, which splits the other way."""
    def scene(gl, glu):
        gl.glBegin(gl.GL_QUAD_STRIP)
        k = 0
        for c in range(5):
            x0 = -0.9 + 0.4 * c
            for v in ((x0, -0.8), (x0 + 0.3, 0.7), (x0 + 0.3, -0.7), (x0, 0.8)):
                gl.glColor3f(*QUAD_COLOURS[k % 8])
                gl.glVertex2f(*v)
                k += 1
        gl.glColor3f(1, 1, 1)
        gl.glVertex2f(EDGES[edge], 0.0)
        gl.glVertex2f(0.95, 0.5)
        gl.glEnd()
    check_exact(scene, backend, f"strip-edge-{edge}", 64, 64)


def test_surely_inside_never_contradicts_the_vertex_test():
    """Where the bounding box says inside, no vertex is outside by the
    per-vertex test (float32 products and sums), for vertices walked ulp by
    ulp across the volume's side under random matrices."""
    rng = np.random.default_rng(5)
    ident = [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0]
    shown = 0
    for trial in range(60):
        m = np.eye(4) + rng.normal(0, 0.4, (4, 4))
        mv = [float(v) for v in m.T.ravel()]
        d = rng.normal(0, 1, 3)
        clip_of = lambda s: (np.append(s * d, 1.0) @ m.T)  # exact enough to bisect
        lo, hi = 0.0, 100.0
        if np.abs(clip_of(hi)[:3]).max() <= clip_of(hi)[3] or clip_of(0.0)[3] <= 0 \
                or np.abs(clip_of(0.0)[:3]).max() >= clip_of(0.0)[3]:
            continue
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            c = clip_of(mid)
            lo, hi = (mid, hi) if np.abs(c[:3]).max() <= c[3] else (lo, mid)
        base = np.append(lo * d, 1.0).astype(np.float32)
        for k in range(-24, 24):
            pos = base.copy()
            pos[:3] = base[:3] * np.float32(1 + k * 2.0 ** -23)
            pos = np.stack([pos, pos * np.float32([0.5, 0.5, 0.5, 1])])
            inside = vertexdata.surely_inside(pos, [mv], [ident])
            each = vertexdata.outside_clip_volume(pos, None, [mv], [ident])
            assert not (inside and each.any())
            # (per range of vertices, as a batch's segments ask)
            per_range = vertexdata.surely_inside(pos, [mv], [ident], [(0, 1), (1, 1)])
            assert not (per_range & each).any()
            shown += inside
    assert shown > 20  # (the shortcut does answer near the side)


@pytest.mark.parametrize("slots", [1, 2])
def test_object_space_lights_per_draw(backend, slots):
    """Eight directional lights under a rotated (length-preserving)
    modelview: Mesa lights in object space, its light vectors formed on the
    CPU.  With one matrix slot fixedfunc forms them once a draw
    (uniforms.object_lights), with several per vertex (test_lighting_exact
    compares the colors' bits through feedback)."""
    def scene(gl, glu):
        _perspective(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)
        for i in range(8):
            gl.glEnable(gl.GL_LIGHT0 + i)
            gl.glLightfv(gl.GL_LIGHT0 + i, gl.GL_POSITION,
                         [0.3 * i - 1.0, 0.7 - 0.2 * i, 1.0, 0.0])
            gl.glLightfv(gl.GL_LIGHT0 + i, gl.GL_DIFFUSE, [0.15, 0.1 + 0.02 * i, 0.12, 1.0])
            gl.glLightfv(gl.GL_LIGHT0 + i, gl.GL_SPECULAR, [0.2, 0.2, 0.2, 1.0])
        for part in range(2):
            if slots == 2 and part:
                gl.glRotatef(11.0, 0.0, 0.0, 1.0)
            gl.glBegin(gl.GL_QUAD_STRIP)
            for j in range(7):
                for di in (0, 1):
                    x, y, z, n = _grid_point(j, 3 * part + di)
                    gl.glNormal3f(*n)
                    gl.glVertex3f(x, y, z)
            gl.glEnd()
    check_exact(scene, backend, f"object-lights-{slots}", 48, 48)


def test_object_lights_round_as_the_scalar_forms():
    """uniforms.object_lights forms each step's three roundings by one
    struct call (_round3, _normalize3): pinned to the scalar form it
    replaced (matrix.f32 term by term, matrix.normalize3fv) on random
    modelviews and lights, zero vectors and tiny and huge values included."""
    import struct
    from fixedfunc import matrix, uniforms
    f32, normalize = matrix.f32, matrix.normalize3fv

    def scalar(lights, matrices, enabled):
        normal = struct.unpack("16f", matrices["u_normal"][:64])
        eye = struct.unpack("32f", lights["u_light_eye"])
        out = np.zeros((16, 4), np.float32)
        mv = struct.unpack("16f", matrices["u_modelview"][:64])
        z = (mv[2], mv[6], mv[10])
        for i in enabled:
            e = eye[4 * i:4 * i + 3]
            d = normalize(tuple(f32(f32(f32(normal[4 * r] * e[0]) + f32(normal[4 * r + 1] * e[1]))
                                    + f32(normal[4 * r + 2] * e[2])) for r in range(3)))
            out[i, :3] = d
            out[8 + i, :3] = normalize(tuple(f32(d[r] + z[r]) for r in range(3)))
        return out.tobytes()

    rng = np.random.default_rng(1313)
    for trial in range(200):
        scale = (1.0, 1e-20, 1e18, 0.0)[trial % 4]
        normal = rng.standard_normal(16).astype(np.float32)
        normal[12] = 1.0  # (length-preserving: lit in object space)
        eye = (rng.standard_normal(32) * scale).astype(np.float32)
        mv = (rng.standard_normal(16) * (1.0, scale)[trial % 2]).astype(np.float32)
        if trial % 5 == 0:
            eye[:3] = 0.0
        lights = {"u_light_eye": eye.tobytes()}
        matrices = {"u_normal": normal.tobytes(), "u_modelview": mv.tobytes()}
        enabled = range(8) if trial % 3 else [0, 5]
        assert uniforms.object_lights(lights, matrices, enabled) == \
            scalar(lights, matrices, enabled), trial
    for v in [(0.0, 0.0, 0.0), (-0.0, 0.0, 0.0), (1e-30, 0.0, 0.0), (3.0, -4.0, 12.0),
              (1e19, 1.0, 0.0)] + [tuple(rng.standard_normal(3)) for _ in range(200)]:
        assert struct.pack("3f", *uniforms._normalize3(*v)) == struct.pack("3f", *normalize(v)), v


def test_shared_rows_upload_the_records_as_they_are():
    """A batch whose columns are strided views of its records (one record
    pattern: build's views) is uploaded as those rows, padding between the
    columns; a column copied out of them is interleaved instead.  (Exact
    against Mesa through test_record_patterns, whose patterns take it.)"""
    rec = np.arange(5 * 9, dtype=np.float32).reshape(-1, 5)  # 3 seeds, then (normal, vertex) x 3
    normals, positions = rec[3:9:2, 1:4], rec[4:9:2, 1:]
    layout = [("a_position", 4), ("a_normal", 3)]
    data, padded = vertexdata._shared_rows({"a_position": positions, "a_normal": normals},
                                           layout, 3)
    assert padded == [("a_normal", 3), ("", 2), ("a_position", 4), ("", 1)]
    rows = np.frombuffer(bytes(data) + bytes(4), np.float32).reshape(3, 10)  # (+ the last row's pad)
    np.testing.assert_array_equal(rows[:, 0:3], normals)
    np.testing.assert_array_equal(rows[:, 5:9], positions)
    assert vertexdata._shared_rows({"a_position": positions.copy(), "a_normal": normals},
                                   layout, 3) is None


# Doubles that are no GLfloat: rounded to nearest, past FLT_MAX to an
# infinity, under half the least subnormal to a signed zero, to a subnormal.
_DOUBLES = (0.1, 1.0 / 3.0, 3.5e38, -1e-46, 1e-40, 2.0 ** 0.5)


def test_double_calls_store_glfloats(backend):
    """The stream holds GLfloats: a double given to glColor4d, glNormal3d,
    glTexCoord4dv, glVertex4d... is rounded when the call records it, as
    Mesa's vbo casts it (vbo_attrib_tmp.h: ATTR of (GLfloat) x): the current
    values (glGetDoublev), after glPushAttrib/glPopAttrib and after a list's
    glCallList, and the feedback buffer's vertices are Mesa's."""
    from fixedfunc import testing

    def run(gl, glu):
        a, b, c, d, e, f = _DOUBLES
        out = []

        def current():
            out.append([np.asarray(gl.glGetDoublev(p), np.float64).tolist() for p in (
                gl.GL_CURRENT_COLOR, gl.GL_CURRENT_NORMAL, gl.GL_CURRENT_TEXTURE_COORDS)])
        gl.glColor4d(a, b, e, f)
        gl.glNormal3d(b, c, d)
        gl.glTexCoord4dv([c, d, e, a])
        current()
        gl.glPushAttrib(gl.GL_CURRENT_BIT)
        gl.glColor3d(f, f, f)
        gl.glPopAttrib()
        current()
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glColor4dv([f, e, b, a])
        gl.glNormal3dv([d, a, b])
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3d(a, b, 0.0)
        gl.glEnd()
        gl.glEndList()
        gl.glCallList(name)
        current()
        buf = gl.glFeedbackBuffer(64, gl.GL_4D_COLOR_TEXTURE)
        gl.glRenderMode(gl.GL_FEEDBACK)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor4d(a, b, e, f)
        gl.glTexCoord2d(b, a)
        gl.glVertex4d(a, b, d, 1.0)
        gl.glVertex2dv([b * 0.5, e])
        gl.glEnd()
        gl.glRenderMode(gl.GL_RENDER)
        out.append(np.array(buf).tolist())
        return out
    expected = testing.run_mesa(run)
    assert np.isinf(expected[0][1][1])  # (the normal's FLT_MAX-passing y)
    assert testing.run_fixedfunc(run, backend) == expected



def _currents(gl, out):
    """The sparse attributes' current values as doubles, floats and
    integers (Mesa's FLOAT_TO_INT of its GLfloats for the colors)."""
    for get in (gl.glGetDoublev, gl.glGetFloatv, gl.glGetIntegerv):
        out.append([np.asarray(get(p), np.float64).tolist() for p in (
            gl.GL_CURRENT_SECONDARY_COLOR, gl.GL_CURRENT_FOG_COORD, gl.GL_CURRENT_COLOR)])
    gl.glActiveTexture(gl.GL_TEXTURE1)
    out.append(np.asarray(gl.glGetDoublev(gl.GL_CURRENT_TEXTURE_COORDS), np.float64).tolist())
    gl.glActiveTexture(gl.GL_TEXTURE0)
    out.append(np.asarray(gl.glGetVertexAttribdv(3, gl.GL_CURRENT_VERTEX_ATTRIB),
                          np.float64).tolist())


def test_double_sparse_attributes_store_glfloats(backend):
    """The sparse attributes' d forms (glMultiTexCoord of unit 1,
    glSecondaryColor3d, glFogCoordd, glVertexAttrib4d) are GLfloats too, as
    Mesa's ATTR of (GLfloat) x: outside and inside glBegin/glEnd, after
    glPushAttrib/glPopAttrib, in a GL_COMPILE_AND_EXECUTE list and its
    replay.  (glFogCoordd's 1/3 was a double before the stream held
    GLfloats.)"""
    from fixedfunc import testing

    def run(gl, glu):
        a, b, c, d, e, f = _DOUBLES
        out = []

        def calls(a, b, c, d, e, f):
            gl.glMultiTexCoord4d(gl.GL_TEXTURE1, a, b, e, f)
            gl.glSecondaryColor3d(b, a, f)
            gl.glFogCoordd(b)
            gl.glColor4d(b, a, f, 1e-8)
            gl.glVertexAttrib4d(3, a, b, e, f)
        calls(a, b, c, d, e, f)
        _currents(gl, out)
        gl.glPushAttrib(gl.GL_CURRENT_BIT)
        gl.glFogCoorddv([a])
        gl.glSecondaryColor3dv([f, f, f])
        gl.glPopAttrib()
        _currents(gl, out)
        gl.glBegin(gl.GL_POINTS)
        calls(f, e, b, a, c, b)
        gl.glVertex2d(b, a)
        gl.glMultiTexCoord2dv(gl.GL_TEXTURE1, [a / 3, d])
        gl.glFogCoordd(a / 3)
        gl.glEnd()
        _currents(gl, out)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE_AND_EXECUTE)
        calls(a / 3, f, a, b, e, c)
        gl.glEndList()
        _currents(gl, out)
        calls(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
        gl.glCallList(name)
        _currents(gl, out)
        return out
    expected = testing.run_mesa(run)
    assert expected[0][1] != 1.0 / 3.0 and expected[2][0][0] > 0  # (GLfloats; FLOAT_TO_INT)
    assert testing.run_fixedfunc(run, backend) == expected


def test_double_positions_off_glvertex_are_glfloats(backend):
    """Positions and attributes given as doubles other than by glVertex:
    glRectd, glArrayElement, glDrawArrays and glDrawElements of GL_DOUBLE
    arrays (also replayed from a list), glMap1d's curve by glEvalCoord1d and
    glEvalMesh1 (with a double color map): the feedback buffer and the
    selection's hit depths are Mesa's, computed from its GLfloats.  (A
    glPassThrough between the draws: a list's vertex list of several
    primitives is a README deviation in feedback.)"""
    from fixedfunc import testing

    def run(gl, glu):
        a, b = 0.1, 1.0 / 3.0
        pos = np.array([[a, b, -a], [b, a, 1 / 7], [-b, 2 / 3, a / 3], [2 / 7, -b, 0.3]])
        col = np.array([[a, b, 0.7, 1 / 3], [b, a, 1 / 7, 1.0], [2 / 3, a / 3, b, 0.9],
                        [1 / 9, 0.3, 0.6, 0.1]])

        def draws():
            gl.glRectd(a, b, 1 / 7, -a)
            gl.glPassThrough(1.0)
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_COLOR_ARRAY)
            gl.glVertexPointer(3, gl.GL_DOUBLE, 0, pos)
            gl.glColorPointer(4, gl.GL_DOUBLE, 0, col)
            gl.glBegin(gl.GL_TRIANGLES)
            for i in (0, 1, 2):
                gl.glArrayElement(i)
            gl.glEnd()
            gl.glPassThrough(2.0)
            gl.glDrawArrays(gl.GL_POINTS, 0, 4)
            gl.glPassThrough(3.0)
            gl.glDrawElements(gl.GL_LINES, 4, gl.GL_UNSIGNED_INT,
                              np.array([3, 0, 2, 1], np.uint32))
            gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
            gl.glDisableClientState(gl.GL_COLOR_ARRAY)
            gl.glMap1d(gl.GL_MAP1_VERTEX_3, b, 1.0 + a, pos[:3])
            gl.glMap1d(gl.GL_MAP1_COLOR_4, b, 1.0 + a, col[:3])
            gl.glEnable(gl.GL_MAP1_VERTEX_3)
            gl.glEnable(gl.GL_MAP1_COLOR_4)
            gl.glPassThrough(4.0)
            gl.glBegin(gl.GL_POINTS)
            for u in (0.5, b, 0.77):
                gl.glEvalCoord1d(u)
            gl.glEnd()
            gl.glMapGrid1d(7, b, 1.0 + a)
            gl.glPassThrough(5.0)
            gl.glEvalMesh1(gl.GL_LINE, 1, 5)
            gl.glDisable(gl.GL_MAP1_VERTEX_3)
            gl.glDisable(gl.GL_MAP1_COLOR_4)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        draws()
        gl.glEndList()
        out = []
        buf = gl.glFeedbackBuffer(1024, gl.GL_3D_COLOR)
        gl.glRenderMode(gl.GL_FEEDBACK)
        draws()
        gl.glCallList(name)
        gl.glRenderMode(gl.GL_RENDER)
        out.append(np.array(buf).tolist())
        sel = gl.glSelectBuffer(64)
        gl.glRenderMode(gl.GL_SELECT)
        gl.glInitNames()
        for i, draw in enumerate((lambda: gl.glRectd(a, b, 1 / 7, -a), draws,
                                  lambda: gl.glCallList(name))):
            gl.glPushName(i)
            draw()
            gl.glPopName()
        hits = gl.glRenderMode(gl.GL_RENDER)
        out.append([(h.near, h.far, list(h.names)) for h in hits])
        out.append(np.array(sel).tolist())
        return out
    expected = testing.run_mesa(run)
    assert len(expected[1]) == 3 and sum(v != 0.0 for v in expected[0]) > 200
    assert testing.run_fixedfunc(run, backend) == expected

def test_a_batch_kept_alive_gives_the_assembler_a_fresh_stream(check):
    """build()'s batch views the stream's records (no copy), so a reset
    while one lives (a traceback's, a caller's: here the scene's) cannot
    shrink the stream: the assembler takes a fresh one and the gl calls,
    and a GL_COMPILE_AND_EXECUTE list's recorder, pack into it; the frame
    and the list are Mesa's.  A flush that keeps no batch resets the
    stream in place."""
    kept = []

    def strip(gl, x0, y0, color):
        gl.glColor3f(*color)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(4):
            for dx in (0.0, 0.25):
                gl.glVertex2f(x0 + dx, y0 + 0.2 * j)
        gl.glEnd()

    def scene(gl, glu):
        asm = None
        if gl.__name__ == "fixedfunc.gl":
            from fixedfunc import context
            asm = context.current().state.asm

        def keep_and_finish():
            stream = asm and asm.stream
            if asm is not None:
                kept.append(asm.build())
            gl.glFinish()
            assert asm is None or (asm.stream is not stream and len(kept[-1].positions) >= 8)
        strip(gl, -0.9, -0.9, (1.0, 0.5, 0.25))
        if asm is not None:
            stream = asm.stream
            gl.glFinish()
            assert asm.stream is stream  # (in place)
        strip(gl, -0.5, -0.9, (0.25, 1.0, 0.5))
        keep_and_finish()
        strip(gl, -0.1, -0.9, (0.5, 0.25, 1.0))  # (the gl calls pack into the fresh stream)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE_AND_EXECUTE)
        strip(gl, 0.3, -0.9, (0.25, 0.5, 1.0))
        keep_and_finish()
        strip(gl, 0.6, -0.9, (1.0, 1.0, 0.25))  # (and the recorder's executed calls)
        gl.glEndList()
        gl.glTranslatef(0.0, 1.0, 0.0)
        gl.glCallList(name)
    check(scene, 48, 48)
    assert len(kept) == 2


def test_an_index_list_the_buffer_holds_is_not_uploaded_again(check):
    """The quad strips' index list, decompose_segments' cached (read-only)
    one, stays in the renderer's index buffer: the same strips drawn again
    upload none, other strips between them upload theirs, and every draw
    reads its own (frames exact against Mesa)."""
    lists = []

    def strips(gl, count, x0, color):
        gl.glColor3f(*color)
        for k in range(count):
            gl.glBegin(gl.GL_QUAD_STRIP)
            for j in range(3):
                for dx in (0.0, 0.12):
                    gl.glVertex2f(x0 + 0.3 * k + dx, -0.8 + 0.5 * j)
            gl.glEnd()

    def scene(gl, glu):
        renderer = None
        if gl.__name__ == "fixedfunc.gl":
            from fixedfunc import context
            renderer = context.current().renderer
        for count, x0, color in ((2, -0.9, (1.0, 0.5, 0.25)), (3, -0.75, (0.25, 1.0, 0.5)),
                                 (2, -0.3, (0.5, 0.25, 1.0)), (2, 0.3, (1.0, 1.0, 0.25))):
            strips(gl, count, x0, color)
            gl.glFinish()
            if renderer is not None:
                lists.append(renderer.ibo_indices)
    check(scene, 48, 48)
    first, other, again, last = lists
    assert first is not None and other is not first and again is first and last is first
