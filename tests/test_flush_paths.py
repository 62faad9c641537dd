"""The immediate-mode flush's shortcuts give what the general code gives
(issue 13): the quad-strip splits found in one vectorized step, the index
lists cached per segment pattern, the vertex-format model's steady runs,
and the row-at-once interleave.  Each is compared with the general path on
random inputs; the frames themselves are compared with Mesa's by the image
tests (test_immediate_fast, test_primitives, ...), and the last test draws
quad strips whose vertex format settles after the first (a steady run)
across the clip volume's edge, against Mesa."""
import random

import numpy as np
import pytest

from fixedfunc import immediate, vertexdata
from fixedfunc.primitives import GL_QUAD_STRIP, GL_QUADS, GL_TRIANGLE_STRIP, GL_TRIANGLES

from test_primitives import QUAD_COLOURS

_MODES = (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_QUAD_STRIP, GL_QUAD_STRIP, GL_QUADS, 9, 1)
_COUNTS = (0, 1, 2, 3, 4, 5, 6, 7, 100, 1023, 1024, 1026, 4095, 4096, 4097, 4099)


def _segments(rng):
    segments, first = [], 0
    for _ in range(rng.randint(1, 8)):
        count = rng.choice(_COUNTS)
        segments.append((rng.choice(_MODES), first, count))
        first += count + rng.choice((0, 0, 1))
    return segments, first


def _same(a, b):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return np.array_equal(a, b)
    return a is b or (a == b and type(a) is type(b))


def test_quad_splits_and_cached_indices_equal_the_general_path():
    rng = random.Random(13)
    for _ in range(400):
        segments, n = _segments(rng)
        outside = np.array([rng.random() < 0.002 for _ in range(n + 2)])
        slots = [rng.choice((0, 1)) for _ in segments] if rng.random() < 0.3 else None
        cumulative = np.concatenate(([0], np.cumsum(outside, dtype=np.int64)))
        for indexed in (False, True):
            chunk = vertexdata.INDEXED_CHUNK if indexed else vertexdata.LINEAR_CHUNK
            fast = vertexdata.mesa_quad_splits(segments, slots, outside, indexed)
            general = vertexdata._merged_quad_splits(segments, slots, cumulative, chunk, indexed)
            assert all(_same(a, b) for a, b in zip(fast, general)), (segments, indexed)
            for provoking_last in (False, True):
                want = vertexdata._decompose_segments(segments, provoking_last, fast, indexed)
                for _ in range(2):  # (the second from the cache)
                    got = vertexdata.decompose_segments(segments, provoking_last, fast, indexed)
                    assert all(_same(a, b) for a, b in zip(got, want))


def _stream(rng, asm):
    """Random glBegin/glEnd pairs of color, normal, vertex and texcoord
    records, with records and flushes between them."""
    pack = immediate.pack_record
    tags = (immediate.COLOR, immediate.NORMAL, immediate.TEXCOORD, immediate.SECONDARY)
    for _ in range(rng.randint(1, 40)):
        if rng.random() < 0.2:
            asm.stream.frombytes(pack(rng.choice(tags), 0.5, 0.25, 0.0, 1.0))
        if rng.random() < 0.1:
            asm.mesa_flush()
        asm.begin(rng.choice((GL_QUAD_STRIP, GL_TRIANGLES, GL_QUADS)), 0,
                  rng.choice((0, 0, 0, 0, 1, 2, 3)))
        pattern = rng.sample(tags, rng.randint(0, 2)) if rng.random() < 0.3 else []
        for _ in range(rng.randint(0, 12)):
            for tag in pattern:
                asm.stream.frombytes(pack(tag, rng.random(), 0.0, 0.0, 1.0))
            asm.stream.frombytes(pack(immediate.VERTEX, rng.random(), 0.0, 0.0, 1.0))
        asm.end()


def _model(asm):
    asm.sync_format()
    return (list(asm.segment_current), list(asm.segment_material),
            list(asm.segment_texcoord_current), list(asm.segment_secondary_current),
            asm.fmt, asm.fmt_need, asm._count(), asm.material_color)


def test_format_model_steady_runs_equal_the_segment_by_segment_model(monkeypatch):
    for seed in range(150):
        models = []
        for steady in (True, False):
            monkeypatch.setattr(immediate, "STEADY_RUNS", steady)
            rng = random.Random(seed)
            asm = immediate.Assembler()
            out = []
            for _ in range(3):  # (each stream starts from the last one's format)
                _stream(rng, asm)
                out.append(_model(asm))
                asm.reset()
            models.append(out)
        assert models[0] == models[1], seed


_UNITS = ("v", "nv", "cv", "cnv", "ncv", "tnv", "nnv", "cntsv", "nctnsnv")


def _periodic_stream(rng, asm):
    """glBegin/glEnd pairs of one repeating record unit (glNormal + glVertex,
    ...; sync_format's arithmetic path), now and then broken: a pair that
    ends inside a unit, records or whole units between pairs, empty pairs."""
    pack = immediate.pack_record
    tags = {"v": immediate.VERTEX, "n": immediate.NORMAL, "c": immediate.COLOR,
            "t": immediate.TEXCOORD, "s": immediate.SECONDARY}
    unit = rng.choice(_UNITS)
    for _ in range(rng.randint(1, 12)):
        if rng.random() < 0.05:
            asm.stream.frombytes(pack(tags[rng.choice("nc")], 0.5, 0.25, 0.0, 1.0))
        if rng.random() < 0.05:  # (a whole unit between pairs: a vertex outside them)
            for t in unit:
                asm.stream.frombytes(pack(tags[t], rng.random(), 0.0, 0.0, 1.0))
        if rng.random() < 0.1:
            asm.mesa_flush()
        asm.begin(rng.choice((GL_QUAD_STRIP, GL_TRIANGLES, GL_QUADS)), 0,
                  rng.choice((0, 0, 0, 0, 1, 2, 3)))
        for _ in range(rng.choice((0, 1, 2, 3, 5, 8, 40))):
            for t in unit:
                asm.stream.frombytes(pack(tags[t], rng.random(), rng.random(), 0.0, 1.0))
        if rng.random() < 0.05:
            asm.stream.frombytes(pack(tags[unit[0]], 0.5, 0.0, 0.0, 1.0))
        asm.end()


def _built(asm):
    batch = asm.build()
    return (_model(asm)[:-2] + (batch.segments, batch.positions.tobytes(),
            {t: (a.tobytes(), a.strides[0] == 0) for t, a in batch.attributes.items()},
            None if batch.secondary is None else batch.secondary.tobytes()))


def test_periodic_streams_equal_the_general_path(monkeypatch):
    """sync_format's and build's arithmetic for a stream of one repeating
    record unit give what reading every record's tag gives."""
    taken = 0
    for seed in range(300):
        results = []
        for periodic in (True, False):
            monkeypatch.setattr(immediate, "PERIODIC_STREAMS", periodic)
            rng = random.Random(seed)
            asm = immediate.Assembler()
            out = []
            for _ in range(2):  # (the second stream starts from the first's format)
                _periodic_stream(rng, asm)
                if periodic:
                    tags = np.frombuffer(asm.stream, immediate.STREAM_DTYPE)[3 * 5::5].copy()
                    taken += immediate._periodic(tags) is not None
                out.append(_built(asm))
                asm.reset()
            results.append(out)
        assert results[0] == results[1], seed
    assert taken > 200  # (the arithmetic path answers most of them)


def test_interleave_rows_at_once_equal_column_copies():
    rng = np.random.default_rng(5)
    rec = rng.random((41, 5)).astype(np.float32)
    rec[3, 2] = np.nan
    columns = {"a_position": rec[1::2, 1:], "a_color": np.broadcast_to(rec[0, 1:], (20, 4)),
               "a_normal": rec[2::2, 1:][:, :3], "a_slot": np.zeros((20, 1), np.float32),
               "a_texcoord": rec[1::2, 1:].astype(np.float64)}
    layout = [("a_position", 4), ("a_color", 4), ("a_normal", 3), ("a_slot", 1),
              ("a_texcoord", 4)]
    want = np.empty((20, 16), np.float32)
    col = 0
    for name, width in layout:
        want[:, col:col + width] = columns[name]
        col += width
    for scratch in (False, True, True):
        got = vertexdata.interleave(columns, layout, 20, scratch)
        assert got.tobytes() == want.tobytes()


def _strips(gl, shift):
    """Quad strips of one vertex format after the first (glColor joins it),
    colors that show each quad's diagonal; ``shift`` moves them across the
    clip volume's edge."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 6.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(shift, 0.0, -2.0)
    gl.glRotatef(-40.0, 1.0, 0.2, 0.0)
    for i in range(6):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(8):
            for k in (0, 1):
                x, y = -0.9 + 0.25 * j, -0.9 + 0.3 * (i + k)
                if i:  # (the color joins the format at the second strip)
                    gl.glColor3f(*QUAD_COLOURS[(3 * j + k + i) % 8])
                gl.glNormal3f(0.3 * x, -0.2 * y, 1.0)
                gl.glVertex3f(x, y, 0.2 * x * y)
        gl.glEnd()


@pytest.mark.parametrize("shift", [0.0, 0.6])
def test_steady_strips_against_mesa(check, shift):
    def scene(gl, glu):
        _strips(gl, -0.3)
        _strips(gl, shift)
    check(scene, 48, 48)


def test_surely_inside_ranges_hold_no_outside_vertex():
    """The bounding-box shortcut of the clip test is sound (NaN and
    infinite coordinates too) and not vacuous."""
    rng = np.random.default_rng(1)
    shown = 0
    for trial in range(300):
        n = int(rng.integers(1, 300))
        pos = (rng.standard_normal((n, 4)) * rng.choice([0.3, 1.0, 3.0])).astype(np.float32)
        pos[:, 3] = 1.0
        if trial % 7 == 0:
            pos[rng.integers(0, n), rng.integers(0, 3)] = rng.choice([np.nan, np.inf, -np.inf])
        modelview = [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, -float(rng.uniform(1.5, 4)), 1]
        a = float(rng.uniform(0.5, 3.0))
        projection = [a, 0, 0, 0, 0, a, 0, 0, 0, 0, -1.35, -1.0, 0, 0, -3.5, 0]
        cuts = sorted(set(rng.integers(0, n, size=int(rng.integers(0, 6))).tolist()) | {0})
        ranges = [(c, d - c) for c, d in zip(cuts, cuts[1:] + [n])]
        sure = vertexdata.surely_inside(pos, [modelview], [projection], ranges)
        outside = vertexdata.outside_clip_volume(pos, None, [modelview], [projection])
        for (first, count), inside in zip(ranges, sure):
            assert not (inside and outside[first:first + count].any())
            shown += bool(inside)
    assert shown > 100


def test_constant_seeded_columns_against_mesa(check):
    """A batch with no glColor or glNormal record of its own (they were set
    before the last flush) reads them as constants, not uploaded per
    vertex: lit, with color material; then a batch whose color varies."""
    def scene(gl, glu):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(0.9, 0.4, 0.2)
        gl.glNormal3f(0.3, 0.4, 0.8)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex3f(0.5, 0.5, 0.0)
        gl.glVertex3f(0.9, 0.5, 0.0)
        gl.glVertex3f(0.9, 0.9, 0.0)
        gl.glEnd()
        gl.glFinish()  # (the stream starts afresh: its seeds are these values)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(6):
            gl.glVertex3f(-0.9 + 0.3 * j, -0.9, 0.0)
            gl.glVertex3f(-0.9 + 0.3 * j, -0.1, 0.1)
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for j in range(6):
            gl.glColor3f(*QUAD_COLOURS[j % 8])
            gl.glVertex3f(-0.9 + 0.3 * j, 0.1, 0.0)
            gl.glVertex3f(-0.9 + 0.3 * j, 0.9, -0.1)
        gl.glEnd()
    check(scene, 32, 32)
