"""The immediate-mode vertex assembler: glBegin/glVertex/glEnd into batches.

The hot path is Python function calls, so each call does the least possible:
every glVertex*, glColor*, glNormal* and glTexCoord* appends one record
``(tag, a, b, c, d)`` to the *command stream*, a flat ``array('f')``.  The gl
functions pack the record with one ``struct`` call (:data:`pack_record`),
which is also what checks their arguments at the call: it converts numbers
as ctypes does for PyOpenGL (``PyFloat_AsDouble``) and refuses anything
else before anything is stored.  There is no other per-call bookkeeping.  At
draw time :meth:`Assembler.build` reads the stream as one numpy buffer and
turns it into arrays in a few vectorized steps: each vertex record takes,
for every attribute, the newest record of that attribute before it, which
is exactly GL's notion of "current" values.

Consecutive glBegin/glEnd pairs that need the same state and the same core
primitive class accumulate in one batch and are drawn with one call.  Matrix
changes do not end a batch: each glBegin records the *matrix slot* it was
issued under (see renderer.py), and the vertex stage picks its matrix by slot.
"""
from array import array
from functools import lru_cache
from itertools import chain
from struct import Struct

import numpy as np

from .constants import (GL_LINE_LOOP, GL_LINE_STRIP, GL_LINES, GL_POINTS, GL_QUAD_STRIP, GL_QUADS,
                        GL_TRIANGLE_STRIP, GL_TRIANGLES)
from .primitives import PRIMITIVE_CLASS
from .vertexdata import TEXCOORD_COLUMNS  # each unit's vertex column

RECORD = 5  # floats per stream record
# The stream holds GLfloats, as Mesa's current values and vertex stores do
# (vbo_attrib_tmp.h: glVertex3d is ATTR3F of (GLfloat) x...): a value is
# rounded to float32 when its call packs it, where the batch build rounded it
# before (the same rounding: round to nearest), and every reader of the
# stream (the current-value queries, glPushAttrib, the display-list compiler,
# the build) sees the float32 values Mesa holds.
STREAM_DTYPE = np.float32
ITEMSIZE = 4  # bytes a stream value
#: One record as the stream stores it: ``stream.frombytes(pack_record(...))``.
#: (struct's native "f" is C's (float) cast: no range check, an overflow is
#: an infinity, as ctypes' c_float gives PyOpenGL's glVertex3f.)
pack_record = Struct("5f").pack
#: The hot calls' records with their zeros as pad bytes (+0.0 is four zero
#: bytes): one argument fewer to pack, the same bytes.  glVertex3f's
#: (VERTEX, x, y, z, w), glVertex2f's (VERTEX, x, y, 0.0, w) and glNormal3f's
#: (NORMAL, x, y, z, 0.0), VERTEX being 0.0.
pack_vertex3 = Struct("4x4f").pack
pack_vertex2 = Struct("4x2f4xf").pack
pack_normal = Struct("4f4x").pack


def new_stream():
    """An empty command stream (GLfloats; extend it with records' bytes)."""
    return array("f")
VERTEX, COLOR, NORMAL, TEXCOORD, EDGE = 0.0, 1.0, 2.0, 3.0, 4.0
ATTRIBUTE_TAGS = (COLOR, NORMAL, TEXCOORD)
# glEdgeFlag records are rare, so they are not among the seeded attributes:
# the flag current at the start of the stream is kept on the assembler.
# glMaterial between glBegin and glEnd: one tag per (face, property), the
# property numbered as in lighting.py (emission, ambient, diffuse, specular,
# shininess).
MATERIAL_TAG0 = 16


def material_tag(face, prop):
    return float(MATERIAL_TAG0 + face * 5 + prop)


# glVertexAttrib between glBegin and glEnd (a user program's generic
# attributes 1-15, GL 2.1 section 2.7): one tag per index, after the
# materials' (attribute 0 is glVertex itself).  Like glMaterial there, they
# cost nothing when no program uses them: a batch without one builds no column.
GENERIC_TAG0 = MATERIAL_TAG0 + 10

# glMultiTexCoord of texture units 1-7 (unit 0 is glTexCoord's TEXCOORD): one
# tag per unit, after the generic attributes'.  Most programs never touch
# them, so like the generic attributes they are not seeded attributes: a
# batch without a record of a unit builds no column for it, and a unit's
# value from before the stream is kept on the assembler (texcoord_start).
MAX_TEXTURE_COORDS = 8  # Mesa's GL_MAX_TEXTURE_COORDS
TEXUNIT_TAG0 = GENERIC_TAG0 + 15  # unit u's tag is TEXUNIT_TAG0 + u (u = 1..7)
# glFogCoord (fog.py): a sparse tag like units 1-7's, after theirs; a batch
# without a record of it builds no column, and its value from before the
# stream is kept on the assembler (fog_start).
FOGCOORD = float(TEXUNIT_TAG0 + MAX_TEXTURE_COORDS)
FOGCOORD_TAG = int(FOGCOORD)
_UNIT_BITS = sum(1 << (TEXUNIT_TAG0 + u) for u in range(1, MAX_TEXTURE_COORDS))  # units 1-7
# glSecondaryColor (colorsum.py): sparse like glFogCoord, after it; its value
# from before the stream is kept on the assembler (secondary_start).
SECONDARY = FOGCOORD + 1.0
SECONDARY_DEFAULT = (0.0, 0.0, 0.0, 1.0)
_SECONDARY_BIT = 1 << int(SECONDARY)  # (its bit in a vertex format)
_EDGE_BIT = 1 << int(EDGE)
TAG_COUNT = int(SECONDARY) + 1
#: Each unit's record tag (unit 0's is TEXCOORD): glMultiTexCoord's record.
TEXCOORD_TAGS = (TEXCOORD,) + tuple(float(TEXUNIT_TAG0 + u) for u in range(1, MAX_TEXTURE_COORDS))
_TEXCOORD_BITS = tuple(1 << int(t) for t in TEXCOORD_TAGS)  # each unit's bit in a format

DEFAULTS = {
    COLOR: (COLOR, 1.0, 1.0, 1.0, 1.0),
    NORMAL: (NORMAL, 0.0, 0.0, 1.0, 0.0),
    TEXCOORD: (TEXCOORD, 0.0, 0.0, 0.0, 1.0),
}


_ELEMENT_TAGS = (("a_color", COLOR), ("a_normal", NORMAL)) + tuple(zip(TEXCOORD_COLUMNS,
                                                                       TEXCOORD_TAGS)) \
    + (("a_fogcoord", FOGCOORD), ("a_secondary", SECONDARY), ("a_edgeflag", EDGE))


def emit_element(stream, values):
    """Records for one glArrayElement: attributes first, then the vertex."""
    extend = stream.extend
    for name, tag in _ELEMENT_TAGS:
        if name in values:
            v = values[name]
            extend((tag,) + v + (0.0,) * (4 - len(v)))
    if "a_position" in values:
        extend((VERTEX,) + values["a_position"])


@lru_cache(maxsize=256)
def _texcoord_current(fmt):
    """The units whose coordinates are not in vbo_exec's format ``fmt``."""
    return sum(1 << u for u, bit in enumerate(_TEXCOORD_BITS) if not fmt & bit)


# sync_format fast-forwards a run of segments that cannot change the format
# (tests turn it off to compare with the segment-by-segment model).
STEADY_RUNS = True
# sync_format reads a stream of one repeating record unit (glNormal +
# glVertex, ...) by arithmetic on its segments' bounds (tests turn it off to
# compare with the general path, which reads every record's tag).
PERIODIC_STREAMS = True


def _periodic(tags):
    """(k, the unit's tags) when ``tags`` (float32, contiguous) are one unit
    of k records repeated, the unit ending in its only vertex record
    (glNormal + glVertex: k = 2), more than twice over; else None."""
    n = len(tags)
    head = tags[:8].tolist()
    if VERTEX not in head:
        return None
    k = head.index(VERTEX) + 1
    if n % k or n // k <= 2 or not (tags[k:] == tags[:-k]).all():
        return None
    return k, head[:k]


def _copied(mode, n):
    """Vertices vbo_exec copies when it wraps a primitive of ``mode`` after
    ``n`` of its vertices (vbo_exec_draw.c vbo_copy_vertices)."""
    if mode == GL_POINTS:
        return 0
    if mode == GL_LINES:
        return n % 2
    if mode == GL_TRIANGLES:
        return n % 3
    if mode == GL_QUADS:
        return n % 4
    if mode == GL_LINE_STRIP:
        return min(n, 1)
    if mode in (GL_TRIANGLE_STRIP, GL_QUAD_STRIP):
        return n if n <= 1 else 2 + n % 2
    return min(n, 2)  # loops, fans, polygons: the first and the last


def _gap_summary(stream, start, end, records=None):
    """What the format model reads of records [start, end) of ``stream``
    outside glBegin/glEnd (Assembler._sync_gap, reset_format): the bits of
    their tags, how many are vertices, the offset of the last color (or
    None).  Cached by the records' bytes: between list calls they are the
    same few again and again (a list's final values, which append_current
    issues anew)."""
    if records is None:  # (or the records' bytes, given)
        records = stream[start:end].tobytes()
    summary = _GAP_SUMMARIES.get(records)
    if summary is None:
        gap = held = 0
        color = None
        for i in range(start, end, RECORD):
            tag = stream[i]
            gap |= 1 << int(tag)
            if tag == VERTEX:
                held += 1
            elif tag == COLOR:
                color = i - start
        if len(_GAP_SUMMARIES) > 64:
            _GAP_SUMMARIES.clear()
        summary = _GAP_SUMMARIES[records] = gap, held, color
    return summary


_GAP_SUMMARIES = {}


def _strip_resets(tags, new, mode):
    """The lines of a GL_LINE_STRIP or GL_LINE_LOOP (record tags ``tags``)
    that start a draw of vbo_exec's own: each attribute in ``new`` joins the
    format at its first record, where vbo_exec_wrap_upgrade_vertex draws
    what it holds and goes on from a copy of the last vertex, so the line
    from that vertex starts a draw (DRAW_PIPE_RESET_STIPPLE: the stipple
    counter restarts).  A loop's does so from its third vertex on (measured:
    after two, Mesa's counter runs on)."""
    vertex = tags == VERTEX
    lines = []
    least = 3 if mode == GL_LINE_LOOP else 2
    for up in sorted(int(np.argmax(tags == t)) for t in range(TAG_COUNT) if new >> t & 1):
        before = int(np.count_nonzero(vertex[:up]))
        if before >= least:
            lines.append(before - 1)
    return lines


def _held_after_upgrades(stream, first, end, new, mode):
    """The vertices vbo_exec holds at the end of a primitive (records
    [first, end) of ``stream``) in which the attributes ``new`` joined the
    format (each at its first record): those since the last one joined,
    and the ones the wrap copied."""
    tags = np.frombuffer(stream, STREAM_DTYPE)[first * RECORD:end * RECORD:RECORD]
    vertex = tags == VERTEX
    held = 0
    last = 0
    ups = sorted(int(np.argmax(tags == t)) for t in range(TAG_COUNT) if new >> t & 1)
    del tags
    for up in ups:
        held = _copied(mode, held + int(np.count_nonzero(vertex[last:up])))
        last = up
    return held + int(np.count_nonzero(vertex[last:]))


def _newest_before(tag, vertex_at, t, even=False):
    """Each vertex's newest record of attribute ``t``, and whether those are
    the vertices' records shifted by one distance.

    The common streams repeat a pattern, glNormal + glVertex or glColor +
    glNormal + glVertex: when every vertex has the attribute's record k
    places before it and none nearer, that is its newest one, a gather
    with no scan of the stream.  Otherwise a forward fill finds it.
    ``even``: the vertices are evenly spaced (_vertex_records), so those
    records are a strided slice of the tags, read without a gather (and
    the records found are given as a range)."""
    first = int(vertex_at[0]) if len(vertex_at) else 0
    step = int(vertex_at[1] - vertex_at[0]) if even and len(vertex_at) > 1 else 0
    for k in (1, 2, 3):
        if first < k:
            break
        if step:
            hit = tag[first - k:int(vertex_at[-1]) - k + 1:step] == t
        else:
            hit = tag[vertex_at - k] == t
        if hit.all():
            if step:  # (evenly spaced: a range, which _rows reads as a strided slice)
                return range(first - k, int(vertex_at[-1]) - k + 1, step), True
            return vertex_at - k, True
        if k < 3 and hit.any():
            break  # (some vertex has it nearer: no fixed distance)
    newest = np.zeros(len(tag), np.intp)
    hits = np.flatnonzero(tag == t)
    newest[hits] = hits
    np.maximum.accumulate(newest, out=newest)
    return newest[vertex_at], False


_NO_RECORDS = np.zeros(0, np.intp)


def _constant_rows(rec, seed, n):
    """``np.broadcast_to(rec[seed, 1:], (n, RECORD - 1))``: record ``seed``'s
    values as n rows, a read-only view of stride 0 (made directly: ~10x
    cheaper than broadcast_to)."""
    return np.ndarray((n, RECORD - 1), STREAM_DTYPE, rec, rec.strides[0] * seed + rec.strides[1],
                      (0, rec.strides[1]))


def _vertex_records(is_vertex):
    """(flatnonzero(is_vertex), whether those records are evenly spaced).

    A stream of one repeating record pattern (glNormal + glVertex...) has
    its vertices every k records: then they are an arange, found with no
    scan for them (a quarter of a 20,000-vertex batch's format model)."""
    n = int(np.count_nonzero(is_vertex))
    if n > 2:
        first = int(is_vertex.argmax())
        # (the only step they can have: the distance to the second one)
        step = int(is_vertex[first + 1:first + 5].argmax()) + 1
        last = first + step * (n - 1)
        if is_vertex[first + step] and last < len(is_vertex) \
                and is_vertex[first:last + 1:step].all():
            # (n of them there, and n in all: these are all of them)
            return np.arange(first, last + 1, step), True
    return np.flatnonzero(is_vertex), False


def _rows(rec, at, even=False):
    """``rec[at, 1:]``: a strided view when ``at`` steps evenly (a stream
    of one repeating record pattern), which the upload copies once
    (``even``: it is known to, see _vertex_records)."""
    if even and len(at) > 1 and at[1] > at[0]:
        return rec[int(at[0]):int(at[-1]) + 1:int(at[1] - at[0]), 1:]
    if len(at) > 2:
        step = int(at[1] - at[0])
        if step > 0 and int(at[-1] - at[0]) == step * (len(at) - 1) \
                and (np.diff(at) == step).all():
            return rec[int(at[0]):int(at[-1]) + 1:step, 1:]
    return rec[at, 1:]


class Batch:
    """One batch as arrays: what the renderer draws."""

    __slots__ = ("positions", "attributes", "materials", "segments", "edge_flags", "generics",
                 "texcoords", "fogcoord", "secondary", "edge_flag_culls", "segment_table",
                 "line_resets")

    def __init__(self, positions, attributes, materials, segments, edge_flags=None,
                 generics=None, texcoords=None):
        self.positions = positions  # (n, 4) float32
        self.attributes = attributes  # tag -> (n, 4) float32
        self.materials = materials  # face * 5 + property -> (n, 4), per-vertex glMaterial
        self.segments = segments  # (mode, first vertex, vertex count, slot)
        self.segment_table = None  # their first three as an (n, 3) intp array, if at hand
        self.edge_flags = edge_flags  # (n,) float32 from glEdgeFlag, or None if all set
        # A false edge flag that no vertex of the batch changes (Mesa's
        # st edgeflag_culls_prims: see Renderer.draw)
        self.edge_flag_culls = False
        # Per segment (or None for all): the lines of a line strip or loop
        # that start a draw of vbo_exec's own (a new attribute mid-strip), whose
        # stipple counter restarts (rasterization.prepare)
        self.line_resets = None
        self.generics = generics or {}  # generic index -> (n, 4), per-vertex glVertexAttrib
        # texture unit 1-7 -> (n, 4), for the units the batch has records of
        self.texcoords = texcoords or {}
        self.fogcoord = None  # (n, 1) from glFogCoord, for a batch that has records of it
        self.secondary = None  # (n, 4) from glSecondaryColor, likewise


class Assembler:
    resets = 0  # how many times the stream started afresh (reset)
    # Whether the edge flag was in the format at a segment since the last
    # build: the batch's edge flags are then vertex data (build).
    _edge_in_format = False
    # (segment, first record, end record, new bits) of the line strips and
    # loops since the last build in which attributes joined the format (build)
    _strip_upgrades = ()

    on_new_stream = None  # called when reset() replaces the stream (State: rebinds gl)

    def __init__(self):
        self.stream = new_stream()
        for tag in ATTRIBUTE_TAGS:
            self.stream.extend(DEFAULTS[tag])
        self.segments = []  # (mode, first record, end record, slot) per glEnd
        self._table = None  # their array (_segment_table)
        self.batch_class = None
        self.mode = None  # the glBegin mode while inside glBegin/glEnd
        self.slot = 0  # the matrix slot of the open glBegin
        self.start = 0  # record index of the open glBegin
        self._newest = None  # each attribute's newest record, found by build()
        # face * 5 + property -> value before the batch's first glMaterial
        # for it between glBegin and glEnd.
        self.material_start = {}
        # generic index -> its current value before the batch's first
        # glVertexAttrib of it between glBegin and glEnd (see generic()).
        self.generic_start = {}
        # Texture units 1-7 (glMultiTexCoord): each one's current value as of
        # the start of the stream (index 0 unused: TEXCOORD is seeded).
        self.texcoord_start = [DEFAULTS[TEXCOORD][1:]] * MAX_TEXTURE_COORDS
        self._unit_newest = None  # {unit: newest record} found by build()
        self.fog_start = 0.0  # glFogCoord's current value as of the start of the stream
        self._fog_newest = None  # its newest value, found by build()
        self._edge_newest = None  # the newest glEdgeFlag value, found by build()
        self._synced = None  # what sync_format's last full run read, for build()
        self.secondary_start = SECONDARY_DEFAULT  # glSecondaryColor's, the same way
        self._secondary_newest = None
        # Stream offset after a color restored by glPopAttrib: color material
        # does not track such a color, only ones glColor sets after it.
        self.color_frozen_at = None
        self.edge_flag = 1.0  # the glEdgeFlag value at the start of the stream
        # Mesa's vbo_exec vertex format, as far as the color's interpolation
        # depends on it (see sync_format): one bit per record tag in it, the
        # vertices vbo_exec holds since its last draw or format change, and
        # whether a non-empty glEnd awaits a FLUSH_VERTICES (NeedFlush).
        self.fmt = 0
        self.fmt_count = 0
        self.fmt_need = False
        self._fmt_pending = None  # (segment records, new bits, mode): fmt_count to work out
        self._fmt_record = len(self.stream) // RECORD  # first record not yet seen
        self._fmt_segment = 0  # first segment not yet seen
        self.flushed = False  # a FLUSH_VERTICES not yet seen by sync_format
        self.attribute_call = False  # in a call that is no FLUSH_VERTICES (glMaterial)
        self.begin_serial = None  # the matrix serials at the last glBegin (state.begin)
        # Per segment: a Mesa flush came before its glBegin (FLUSH_BEFORE),
        # or a display list fixes its color's kind (LIST_CONSTANT/LIST_VARYING).
        self.segment_notes = []
        # Per segment, after sync_format: its color is the current color.
        self.segment_current = []
        self.segment_texcoord_current = []  # per segment, after sync_format: a unit bitmask
        # Per segment, after sync_format: its secondary color is the current
        # one (not in vbo_exec's format: Mesa's fragment program reads it as a
        # constant then, as for the primary color); a display list's replay
        # may set it (secondary_notes: segment index -> current).
        self.segment_secondary_current = []
        self.secondary_notes = {}
        # GL_COLOR_MATERIAL in Mesa: the tracked material takes the current
        # color only when vbo_exec copies its attributes to the current
        # values (vbo_exec_copy_to_current -> _mesa_update_color_material):
        # at a flush of stored vertices (after their draw), at glBegin's
        # heuristic flush, before an array or list draw (FLUSH_FOR_DRAW),
        # and at glEnable(GL_COLOR_MATERIAL)/glColorMaterial.  A glColor
        # between primitives, or inside one, reaches the material only at the
        # next such copy.  ``material_color``: the color of the last copy;
        # per segment, after sync_format, the one its draw sees (a user
        # program's gl_FrontMaterial and light products; glsl.py).
        self.material_color = DEFAULTS[COLOR][1:]
        self.segment_material = []
        # Per segment, after sync_format: which of vbo_exec's draws it is in
        # (a count of the flushes that drew what it held: an attribute new
        # to the format between primitives, a FLUSH_VERTICES, glBegin's
        # heuristic), so that mesa_quad_splits merges no GL_QUADS across one.
        self.segment_draw = []
        self._draw = 0
        self._color_before = DEFAULTS[COLOR][1:]  # newest color before _fmt_record

    # -- current values -------------------------------------------------
    @property
    def inside(self):
        return self.mode is not None

    def newest(self, tag):
        """The stream offset of an attribute's newest record (None: it has
        none, which only an unseeded tag can lack)."""
        stream = self.stream
        # Usually it is near the end; otherwise let numpy find it.
        stop = max(len(stream) - 64 * RECORD, 0)
        for i in range(len(stream) - RECORD, stop - 1, -RECORD):
            if stream[i] == tag:
                return i
        tags = np.frombuffer(stream, STREAM_DTYPE, stop)[::RECORD]
        hits = np.flatnonzero(tags == tag)
        del tags  # a view: the stream cannot grow while it lives
        return RECORD * int(hits[-1]) if len(hits) else None

    def current(self, tag):
        """The current value of an attribute: its newest record."""
        i = self.newest(tag)
        return tuple(self.stream[i + 1:i + RECORD])

    def current_texcoord(self, unit):
        """The current texture coordinates of texture unit ``unit`` (0-7)."""
        if unit == 0:
            return self.current(TEXCOORD)
        i = self.newest(TEXUNIT_TAG0 + unit)
        if i is None:
            return self.texcoord_start[unit]
        return tuple(self.stream[i + 1:i + RECORD])

    def current_fog(self):
        """The current fog coordinate (glFogCoord)."""
        i = self.newest(FOGCOORD)
        return self.fog_start if i is None else self.stream[i + 1]

    def current_secondary(self):
        """The current secondary color (glSecondaryColor)."""
        i = self.newest(SECONDARY)
        return self.secondary_start if i is None else tuple(self.stream[i + 1:i + RECORD])

    def current_texcoords(self):
        """All eight units' current texture coordinates, in one pass."""
        current = list(self.texcoord_start)
        current[0] = self.current(TEXCOORD)
        for unit, record in self._unit_records().items():
            current[unit] = record[1:]
        return current

    def _unit_records(self, tag=None):
        """{unit: its newest record} for the units 1-7 the stream has
        records of (``tag``: the stream's tags as float32, if at hand)."""
        stream = self.stream
        tags = np.frombuffer(stream, STREAM_DTYPE)[::RECORD] if tag is None else tag
        found = {}
        if len(tags) and tags.max() > TEXUNIT_TAG0:  # (usually not: one comparison)
            for unit in range(1, MAX_TEXTURE_COORDS):
                hits = np.flatnonzero(tags == TEXUNIT_TAG0 + unit)
                if len(hits):
                    o = RECORD * int(hits[-1])
                    found[unit] = tuple(stream[o:o + RECORD])
        del tags
        return found

    def current_edge_flag(self):
        i = self.newest(EDGE)  # (glEdgeFlag records are rare: usually numpy finds none)
        return self.edge_flag if i is None else self.stream[i + 1]

    @property
    def color_set_since_freeze(self):
        """Whether glColor was called since :attr:`color_frozen_at` was set."""
        return self.color_frozen_at is None or self.newest(COLOR) >= self.color_frozen_at

    # -- glBegin / glEnd ------------------------------------------------
    def begin(self, mode, slot, note=0):
        self.segment_notes.append(note)
        self.mode = mode
        self.slot = slot
        self.start = len(self.stream) // RECORD

    def end(self):
        self.segments.append((self.mode, self.start, len(self.stream) // RECORD, self.slot))
        self.batch_class = PRIMITIVE_CLASS[self.mode]
        self.mode = None

    def emit_element(self, values):
        emit_element(self.stream, values)

    def material(self, face, prop, values, previous):
        """glMaterial between glBegin and glEnd: from this vertex on."""
        index = face * 5 + prop
        self.material_start.setdefault(index, previous)
        self.stream.extend((float(MATERIAL_TAG0 + index),) + tuple(values) + (0.0,) * (4 - len(values)))

    def generic(self, index, values, previous):
        """glVertexAttrib(index) between glBegin and glEnd: from this vertex on."""
        self.generic_start.setdefault(index, previous)
        self.stream.extend((float(GENERIC_TAG0 + index),) + tuple(values))

    @property
    def vertex_material_mask(self):
        mask = 0
        for index in self.material_start:
            mask |= 1 << index
        return mask

    # -- Mesa's vbo_exec vertex format ----------------------------------
    # Mesa interpolates the primary color only when it is in vbo_exec's
    # vertex format at the draw (ff_fragment_shader.c filter_fp_input_mask);
    # otherwise its fixed-function fragment program reads the current color
    # as a constant.  The format is modelled from the stream at draw time,
    # vectorized, not per call: the gl calls only append records, glBegin
    # notes a FLUSH_VERTICES before it (FLUSH_BEFORE), and state changes call
    # mesa_flush().  The rules (vbo_exec_api.c, Mesa 22.3):
    # - an attribute or vertex not in the format adds it
    #   (vbo_exec_wrap_upgrade_vertex, which draws what is held first);
    #   outside glBegin/glEnd, with more than 8 vertices held and a non-empty
    #   format, the format is reset first;
    # - glBegin resets a non-empty format that holds no position;
    # - a FLUSH_VERTICES after a non-empty glEnd resets it;
    # - an array draw or a display list's vertices (FLUSH_FOR_DRAW) reset it.
    FLUSH_BEFORE, LIST_CONSTANT, LIST_VARYING = 1, 2, 3

    def mesa_flush(self):
        """FLUSH_VERTICES (a state change): the format is reset after a
        non-empty glEnd.  Cheap: the model catches up at the next draw."""
        if not self.attribute_call:
            self.flushed = True

    def reset_format(self):
        """FLUSH_FOR_DRAW (an array draw, a display list's vertices)."""
        nrec = len(self.stream) // RECORD
        if self._fmt_segment == len(self.segments) and nrec - self._fmt_record <= 16:
            # Only records outside glBegin/glEnd since the model last ran (list
            # calls in a row): of them the reset keeps only the newest color.
            if nrec != self._fmt_record:
                stream = self.stream
                start = self._fmt_record * RECORD
                color = _gap_summary(stream, start, nrec * RECORD)[2]
                if color is not None:
                    self._color_before = tuple(stream[start + color + 1:start + color + RECORD])
            self._fmt_record = nrec
            self.flushed = False
            self.material_color = self._color_before
        else:
            self.copy_current()
        self.fmt, self.fmt_count, self.fmt_need, self._fmt_pending = 0, 0, False, None

    def copy_current(self):
        """vbo_exec_copy_to_current now (FLUSH_CURRENT): color material
        takes the current color."""
        self.sync_format()
        self.material_color = self._color_before

    def outside_attribute(self, bit):
        """An attribute set outside glBegin/glEnd by a call that writes no
        record (glMaterial): vbo_exec takes it into the format.  (State.
        material_color inlines this for glMaterialfv's colors, a call a
        object: change both; tests/test_lighting_state.py compares them.)"""
        if (self.flushed or self._fmt_record * RECORD != len(self.stream)
                or self._fmt_segment != len(self.segments)):
            self.sync_format()  # (else the model is up to date: between list calls)
        fmt = self.fmt
        if not fmt & bit:
            if fmt and (self.fmt_count if self._fmt_pending is None else self._count()) > 8:
                fmt = 0
            self.fmt = fmt | bit
            self.fmt_count, self._fmt_pending = 0, None

    def _count(self):
        pending = self._fmt_pending
        if pending is not None:
            self._fmt_pending = None
            self.fmt_count = _held_after_upgrades(*pending)
        return self.fmt_count

    def sync_format(self, tags=None):
        """Run the format model over what was issued since it last ran:
        each new segment's entry in segment_current.  ``tags``: every
        record's tag, as build has them at hand (float32)."""
        nrec = len(self.stream) // RECORD
        segments = self.segments
        k0 = self._fmt_segment
        self._synced = None
        if k0 == len(segments) and self._fmt_record == nrec:
            if self.flushed:
                self.flushed = False
                if self.fmt_need:
                    self.fmt, self.fmt_count, self.fmt_need, self._fmt_pending = 0, 0, False, None
                    self.material_color = self._color_before
                    self._draw += 1
            return
        if k0 == len(segments) and nrec - self._fmt_record <= 16:
            return self._sync_gap(nrec)  # (between list calls: a few records, no numpy)
        a = self._fmt_record
        if tags is None:
            tags = np.ascontiguousarray(
                np.frombuffer(self.stream, STREAM_DTYPE)[a * RECORD::RECORD])
        else:
            tags = tags[a:]  # (contiguous: cheaper to convert than the stream's every fifth)
        stream = self.stream
        carried = self._color_before
        colors = None  # (the color records' offsets from a, found when first asked)

        def color_before(record):
            """The newest color before stream record ``record``."""
            nonlocal colors
            if colors is None:
                # (most batches have no glColor: the intervals' bits show it)
                colors = np.flatnonzero(tags == COLOR) if int(ored_all) & 2 else _NO_RECORDS
            i = int(np.searchsorted(colors, record - a)) - 1
            if i < 0:
                return carried
            o = (a + int(colors[i])) * RECORD
            return tuple(stream[o + 1:o + RECORD])
        mat = self.material_color
        mats = self.segment_material
        # Interval bounds: the gap before each segment, the segment, ..., the last gap.
        m = len(segments) - k0
        starts = np.empty(2 * m + 2, np.intp)
        starts[0], starts[-1] = 0, nrec - a
        starts[1:-1] = self._segment_table()[k0:, 1:3].reshape(-1) - a
        ends = starts[1:]
        starts = starts[:-1]
        bounds = (starts + a).tolist()
        periodic = _periodic(tags) if PERIODIC_STREAMS and len(tags) else None
        if periodic is not None:
            k, unit = periodic
            lengths = ends - starts
            if ((lengths > 0) & (lengths < k)).any():
                periodic = None  # (an interval shorter than the unit: read as any stream)
        if periodic is not None:
            # The general path's values, by arithmetic: an interval of k
            # records or more holds every tag of the unit (its bits: ored),
            # the vertices are the unit's last records (counts: those in
            # [s, e), the multiples of k in [s + 1, e]).
            ored_all = 0
            for t in unit:
                ored_all |= 1 << int(t)
            ored = np.where(lengths > 0, ored_all, 0)
            counts = ends // k - starts // k
            # (the vertices as the stream numbers them, from record a on)
            self._synced = (a, nrec, ored_all, np.arange(a + k - 1, nrec, k), True, unit)
        elif len(tags):
            # (with a trailing 0 beyond them, for the reduceat below: so that
            # an interval that ends at the end of the stream reduces all of its
            # records: clipping its start to the last record dropped the one
            # before it, a glEnd's last vertex)
            padded = np.empty(len(tags) + 1, np.int64)
            padded[-1] = 0
            bits = np.left_shift(1, tags.astype(np.int64), out=padded[:-1])
            ored = np.bitwise_or.reduceat(padded, starts)
            ored[starts == ends] = 0
            ored_all = int(np.bitwise_or.reduce(ored))  # (every record's bits, from a on)
            vertex_at, even = _vertex_records(bits == 1)  # (cheaper than a cumulative sum)
            del bits, padded
            counts = np.searchsorted(vertex_at, ends) - np.searchsorted(vertex_at, starts)
            # (for build, which draws these records next: their tags' bits
            # ORed, their vertices, from record a on, whether those are evenly
            # spaced, and the repeating unit if any)
            self._synced = (a, nrec, ored_all, vertex_at + a, even, None)
        else:
            ored = counts = np.zeros(len(starts), np.int64)
            ored_all = 0
        # From each segment on: the bits of its gaps and insides, and whether
        # a note comes (for the steady run below).
        combined = np.asarray(ored[:2 * m]).reshape(m, 2)
        rest_bits = np.bitwise_or.accumulate((combined[:, 0] | combined[:, 1])[::-1])[::-1]
        notes = self.segment_notes
        noted = np.zeros(m + 1, bool)
        if any(notes[k0:]):
            at = np.flatnonzero(np.asarray(notes[k0:], np.int64)) + 1
            noted[:at[-1]] = True  # (a note at or after each of these segments)
        rest_bits, noted = rest_bits.tolist(), noted.tolist()
        steady = STEADY_RUNS and not self.secondary_notes
        ored, counts = ored.tolist(), counts.tolist()
        fmt, need, count, pending = self.fmt, self.fmt_need, self.fmt_count, self._fmt_pending
        out = self.segment_current
        draws, draw = self.segment_draw, self._draw
        for j, k in enumerate(range(k0, len(segments))):
            if steady and fmt & 1 and not rest_bits[j] & ~fmt and not noted[j]:
                # The rest adds nothing to the format and has no notes: each
                # of its segments sees what this one sees (a glBegin/glEnd
                # loop of one vertex format); only the held count grows.
                rest = m - j
                if fmt & _EDGE_BIT:
                    self._edge_in_format = True
                mats.extend([mat] * rest)
                out.extend([not fmt & 2] * rest)
                self.segment_texcoord_current.extend([_texcoord_current(fmt)] * rest)
                self.segment_secondary_current.extend([not fmt & _SECONDARY_BIT] * rest)
                draws.extend([draw] * rest)
                held = sum(counts[2 * j + 1:2 * m:2])
                if held:
                    need = True
                count += held
                break
            gap, inside, held = ored[2 * j], ored[2 * j + 1], counts[2 * j + 1]
            note = notes[k] if k < len(notes) else 0  # (a list's own assembler notes none)
            if gap & ~fmt:
                draw += 1  # (vbo_exec_wrap_upgrade_vertex draws what is held)
                if pending is not None:
                    count, pending = _held_after_upgrades(*pending) + count, None
                if gap & 1:  # a glVertex outside glBegin/glEnd: held, in the format
                    count += counts[2 * j]
                if count > 8 and fmt:
                    fmt = 0
                    mat = color_before(bounds[2 * j])
                fmt |= gap
                count = counts[2 * j] if gap & 1 else 0
            if note == 1 and need:
                fmt, count, need, pending = 0, 0, False, None
                mat = color_before(segments[k][1])
                draw += 1
            if fmt and not fmt & 1:  # glBegin's heuristic
                fmt, count, need, pending = 0, 0, False, None
                mat = color_before(segments[k][1])
                draw += 1
            mats.append(mat)
            draws.append(draw)
            new = inside & ~fmt
            fmt |= inside
            if fmt & _EDGE_BIT:
                self._edge_in_format = True
            if note >= 2:
                out.append(note == 2)
            else:
                out.append(not fmt & 2)
            # (the texture units whose coordinates are not in the format:
            # Mesa's fragment program reads their current value then)
            self.segment_texcoord_current.append(_texcoord_current(fmt))
            self.segment_secondary_current.append(
                self.secondary_notes.get(k, not fmt & _SECONDARY_BIT))
            if held:
                need = True
            if new:
                mode, first, end = segments[k][:3]
                pending = (stream, first, end, new, mode)
                if mode in (GL_LINE_STRIP, GL_LINE_LOOP):
                    self._strip_upgrades += ((k, first, end, new),)
                count = 0
            else:
                count += held  # (with a pending upgrade: added to what it leaves)
        gap = ored[-1]
        if gap & ~fmt:
            draw += 1
            if pending is not None:
                count, pending = _held_after_upgrades(*pending) + count, None
            if count > 8 and fmt:
                fmt = 0
                mat = color_before(bounds[-1])
            fmt |= gap
            count = counts[-1] if gap & 1 else 0
        self._color_before = color_before(nrec)
        if self.flushed:
            self.flushed = False
            if need:
                fmt, count, need, pending = 0, 0, False, None
                mat = self._color_before
                draw += 1
        self._draw = draw
        self.material_color = mat
        if pending is not None:  # the stream is about to be reset
            count, pending = _held_after_upgrades(*pending) + count, None
        self.fmt, self.fmt_need, self.fmt_count, self._fmt_pending = fmt, need, count, pending
        self._fmt_segment = len(segments)
        self._fmt_record = nrec

    def _line_resets(self, tag):
        """Batch.line_resets for the strips sync_format found upgraded."""
        upgrades, self._strip_upgrades = self._strip_upgrades, ()
        segments = self.segments
        resets = [None] * len(segments)
        for k, first, end, new in upgrades:
            if k < len(segments) and segments[k][1:3] == (first, end):
                resets[k] = _strip_resets(tag[first:end], new, segments[k][0]) or None
        return resets if any(resets) else None

    def _sync_gap(self, nrec):
        """sync_format when only records outside glBegin/glEnd came since it
        last ran (the trailing gap of its general case), in plain Python."""
        stream = self.stream
        start = self._fmt_record * RECORD
        gap, held, color = _gap_summary(stream, start, nrec * RECORD)
        if color is not None:
            color += start
        fmt, need, count, pending = self.fmt, self.fmt_need, self.fmt_count, self._fmt_pending
        mat = self.material_color
        if gap & ~fmt:
            self._draw += 1
            if pending is not None:
                count, pending = _held_after_upgrades(*pending) + count, None
            if count > 8 and fmt:
                fmt = 0
                mat = self._color_before
            fmt |= gap
            count = held if gap & 1 else 0
        if color is not None:
            self._color_before = tuple(stream[color + 1:color + RECORD])
        if self.flushed:
            self.flushed = False
            if need:
                fmt, count, need, pending = 0, 0, False, None
                mat = self._color_before
                self._draw += 1
        self.material_color = mat
        if pending is not None:
            count, pending = _held_after_upgrades(*pending) + count, None
        self.fmt, self.fmt_need, self.fmt_count, self._fmt_pending = fmt, need, count, pending
        self._fmt_segment = len(self.segments)
        self._fmt_record = nrec

    def _segment_table(self):
        """``segments`` as an (n, 4) intp array (mode, first record, end
        record, slot): made once for sync_format and build.  (Segments are
        only appended between resets: a table as long is theirs.)"""
        table = self._table
        segments = self.segments
        if table is None or len(table) != len(segments):
            # (np.array(segments, np.intp).reshape(-1, 4), from the flat ints: ~2x cheaper)
            table = self._table = np.fromiter(chain.from_iterable(segments), np.intp,
                                              4 * len(segments)).reshape(-1, 4)
        return table

    # -- draw time ------------------------------------------------------
    def build(self):
        """The pending batch as arrays (see :class:`Batch`)."""
        stream = self.stream
        # A read-only view, no copy: the batch's columns and the upload read
        # the records where the calls packed them.  While the batch lives the
        # stream cannot grow or shrink (a buffer export): the renderer draws
        # it and drops it before reset() (else reset gives the assembler a
        # fresh stream, see there).
        rec = np.frombuffer(stream, STREAM_DTYPE).reshape(-1, RECORD)
        rec.flags.writeable = False
        # The tags contiguous: compared and gathered below, and by the model.
        tag = np.ascontiguousarray(rec[:, 0])
        self.sync_format(tag)
        # Which tags the records after the seeds have, in one pass (a bit
        # each): most have none, and an attribute with no record but its
        # seed is constant over the batch.
        seeds = len(ATTRIBUTE_TAGS)
        synced, self._synced = self._synced, None
        head = tag[:seeds].astype(np.int64).tolist()
        if synced is not None and synced[:2] == (seeds, len(rec)) and VERTEX not in head:
            # The format model has just read the records after the seeds
            # (the vertices' records as the stream numbers them).
            after_seeds, vertex_at, even, unit = synced[2:]
        else:
            bits = np.left_shift(1, tag.astype(np.int64))
            after_seeds = int(np.bitwise_or.reduce(bits[seeds:]))
            del bits
            vertex_at, even = _vertex_records(tag == VERTEX)
            unit = None
        present = after_seeds
        for t in head:
            present |= 1 << t
        n = len(vertex_at)
        attributes = {}
        self._newest = {}
        for seed, t in enumerate(ATTRIBUTE_TAGS):
            if not after_seeds >> int(t) & 1 and tag[seed] == t:
                # constant over the batch (often: colors, texcoords)
                self._newest[t] = stream[RECORD * seed:RECORD * seed + RECORD]
                attributes[t] = _constant_rows(rec, seed, n)
                continue
            last = self.newest(t)
            self._newest[t] = stream[last:last + RECORD]
            d = unit[::-1].index(t) if unit is not None and t in unit else 4
            if d <= 3:
                # A repeating unit whose newest record of t is d records before
                # its vertex: what _newest_before finds by the tags, there.
                at = range(int(vertex_at[0]) - d, int(vertex_at[-1]) - d + 1, len(unit))
                shifted = True
            else:
                at, shifted = _newest_before(tag, vertex_at, t, even)
            attributes[t] = _rows(rec, at, even and shifted)

        def per_vertex(record_tag, start):
            # Each vertex's newest record of ``record_tag``; ``start`` for
            # the vertices before the batch's first one.
            newest = np.where(tag == record_tag, np.arange(len(rec)), -1)
            np.maximum.accumulate(newest, out=newest)
            picked = newest[vertex_at]
            values = rec[np.maximum(picked, 0), 1:]
            values[picked < 0] = np.array(tuple(start) + (0.0,) * (4 - len(start)), np.float32)
            return values

        materials = {index: per_vertex(MATERIAL_TAG0 + index, start)
                     for index, start in self.material_start.items()}
        generics = {index: per_vertex(GENERIC_TAG0 + index, start)
                    for index, start in self.generic_start.items()}
        # Texture units 1-7: a column only for those the batch has records of.
        self._unit_newest = self._unit_records(tag) if present & _UNIT_BITS else {}
        texcoords = {unit: per_vertex(TEXUNIT_TAG0 + unit, self.texcoord_start[unit])
                     for unit in self._unit_newest}
        edge_flags = None
        edge_culls = False
        self._edge_newest = self.edge_flag
        if present & (1 << int(EDGE)):
            self._edge_newest = stream[RECORD * int(np.flatnonzero(tag == EDGE)[-1]) + 1]
            newest = np.where(tag == EDGE, np.arange(len(rec)), -1)
            np.maximum.accumulate(newest, out=newest)
            picked = newest[vertex_at]
            edge_flags = np.where(picked < 0, np.float32(self.edge_flag),
                                  rec[np.maximum(picked, 0), 1])
            # (false throughout and not in vbo_exec's format at any of the
            # batch's primitives: a current value, not a vertex attribute.
            # A glEdgeFlag outside glBegin/glEnd enters the format, which
            # glBegin resets only when it holds no position: a glVertex
            # outside glBegin/glEnd after it, or a primitive before it with
            # no state change between, keeps it there; fuzz seed 81360)
            edge_culls = not edge_flags.any() and not self._edge_in_format
        elif self.edge_flag != 1.0:
            edge_flags = np.zeros(n, np.float32)
            edge_culls = not self._edge_in_format
        self._edge_in_format = False
        positions = _rows(rec, vertex_at, even)
        # Vertices before each record, to turn record ranges into vertex ranges.
        table = self._segment_table()  # (mode, first, end, slot)
        if unit is not None:
            # (the unit's vertices end its k records from the seeds on: as
            # many before record r as whole units before it, r >= seeds)
            before = (table[:, 1:3] - seeds) // len(unit)
        else:
            before = np.searchsorted(vertex_at, table[:, 1:3])
        vertex_table = np.empty((len(table), 3), np.intp)  # (mode, first vertex, count)
        vertex_table[:, 0] = table[:, 0]
        vertex_table[:, 1] = before[:, 0]
        np.subtract(before[:, 1], before[:, 0], out=vertex_table[:, 2])
        segments = list(zip(*vertex_table.T.tolist(), table[:, 3].tolist()))
        batch = Batch(positions, attributes, materials, segments, edge_flags, generics, texcoords)
        batch.segment_table = vertex_table
        batch.edge_flag_culls = edge_culls
        if self._strip_upgrades:
            batch.line_resets = self._line_resets(tag)
        self._fog_newest = self.fog_start
        self._secondary_newest = self.secondary_start
        if present >> FOGCOORD_TAG:  # (usually not)
            hits = np.flatnonzero(tag == FOGCOORD)
            if len(hits):
                batch.fogcoord = per_vertex(FOGCOORD, (self.fog_start,))[:, :1]
                self._fog_newest = stream[RECORD * int(hits[-1]) + 1]
            hits = np.flatnonzero(tag == SECONDARY)
            if len(hits):
                batch.secondary = per_vertex(SECONDARY, self.secondary_start)
                o = RECORD * int(hits[-1])
                self._secondary_newest = tuple(stream[o + 1:o + RECORD])
        return batch

    def reset(self):
        """Forget the drawn batch; the current values carry over."""
        self.resets += 1  # (renderer._current_columns: the stream starts afresh)
        newest = self._newest or {tag: (tag,) + self.current(tag) for tag in ATTRIBUTE_TAGS}
        self._newest = None
        units = self._unit_records() if self._unit_newest is None else self._unit_newest
        self._unit_newest = None
        for unit, record in units.items():
            self.texcoord_start[unit] = record[1:]
        self.edge_flag = (self.current_edge_flag() if self._edge_newest is None
                          else self._edge_newest)
        self._edge_newest = None
        self.fog_start = self.current_fog() if self._fog_newest is None else self._fog_newest
        self._fog_newest = None
        self.secondary_start = (self.current_secondary() if self._secondary_newest is None
                                else self._secondary_newest)
        self._secondary_newest = None
        if self.color_frozen_at is not None:
            # Re-seeded records count as older than the freeze point.
            self.color_frozen_at = None if self.color_set_since_freeze else RECORD * 3
        try:
            del self.stream[:]
        except BufferError:
            # A view of the records still lives (a batch that build() made,
            # kept by a traceback or a caller): the stream cannot shrink, so
            # the assembler takes a fresh one and whoever packs records into
            # it binds to that (on_new_stream).
            self.stream = new_stream()
            if self.on_new_stream is not None:
                self.on_new_stream()
        for tag in ATTRIBUTE_TAGS:
            self.stream.extend(newest[tag])
        self.segments.clear()
        self._table = None
        self.segment_notes.clear()
        self.segment_current.clear()
        self.segment_texcoord_current.clear()
        self.segment_secondary_current.clear()
        self.secondary_notes.clear()
        self.segment_material.clear()
        self.segment_draw.clear()
        self._fmt_segment = 0
        self._fmt_record = len(self.stream) // RECORD
        self.batch_class = None
        self.material_start.clear()
        self.generic_start.clear()

    def replay_records(self, records):
        """Append records a display list recorded (float32, (n, RECORD)):
        its vertices and attributes, replayed as if their calls ran."""
        self.stream.frombytes(records.astype(STREAM_DTYPE, copy=False).tobytes())

    def note_list_segments(self, first, current, secondary_current):
        """A display list's replay drew the segments from ``first`` on: the
        list's own vertex formats decide, per segment, whether its color
        and its secondary color are the current ones (``current``,
        ``secondary_current``: dlist.Chunk's, one flag a primitive)."""
        notes = self.segment_notes
        n = len(notes) - first
        for i, constant in enumerate(current[:n]):
            notes[first + i] = self.LIST_CONSTANT if constant else self.LIST_VARYING
        for i, constant in enumerate(secondary_current[:n]):
            self.secondary_notes[first + i] = constant

    def append_current(self, records):
        """Append ``records`` (bytes) that only set current values (a display
        list's last values, after it drew).  When the stream already ends with
        the same records, which the format model has taken in since (the same
        list called again, nothing in between), they are issued again where
        they are instead: the model takes them in anew, the newest values are
        the same, and the stream does not grow by a record per list call."""
        stream = self.stream
        n = len(records) // ITEMSIZE
        end = len(stream)
        if (n and self._fmt_record * RECORD == end and not self.segments
                and self.color_frozen_at is None and end > n
                and stream[-n:].tobytes() == records):
            if (self.fmt or self.fmt_count or self.fmt_need or self.flushed
                    or self._fmt_pending is not None):
                self._fmt_record -= n // RECORD
                return
            # The model is as a reset left it (FLUSH_FOR_DRAW, no flush
            # since): the records take it where _sync_gap would, now.
            self._take_in(stream, end, n, records)
        else:
            stream.frombytes(records)

    def _take_in(self, stream, end, n, records):
        """The format model takes in the ``n`` records (``records``) that end
        the stream, from the state a reset left it in: where _sync_gap
        would put it (their cached gap summary)."""
        gap, held, color = (_GAP_SUMMARIES.get(records)
                            or _gap_summary(stream, end - n, end, records))
        if color is not None:
            start = end - n
            self._color_before = tuple(stream[start + color + 1:start + color + RECORD])
        self.fmt = gap
        self.fmt_count = held if gap & 1 else 0

    def list_called(self, records, ends=False):
        """reset_format(), then append_current(records): a display list's
        call drawn (FLUSH_FOR_DRAW), its final values issued after it.  In one
        step where nothing was issued since the format model last ran and
        the stream ends with ``records`` (the same list called again, as
        append_current finds it), the reset then having nothing to summarize
        and append_current reissuing them into the model the reset left.
        ``ends``: the caller knows that the stream ends with ``records``, which
        are not empty, after other records, and that there are no segments (the
        renderer's repeated-call shortcut: nothing appended since the same
        list's call left them there), so that is not tested."""
        stream = self.stream
        end = len(stream)
        # (the records' count, n, only where it is read: not on the shortcut's way)
        if ((ends or (not self.segments and (n := len(records) // ITEMSIZE) and end > n
                      and stream[-n:].tobytes() == records))
                and not self._fmt_segment and self._fmt_record * RECORD == end
                and self.color_frozen_at is None):
            self.flushed = False
            self.material_color = self._color_before  # (the reset's, before the records)
            # (_take_in's, inline: a list call per object is frequent;
            # tests/test_lists.py compares this path with the two steps)
            gap, held, color = (_GAP_SUMMARIES.get(records)
                                or _gap_summary(stream, end - len(records) // ITEMSIZE, end,
                                                records))
            if color is not None:
                start = end - len(records) // ITEMSIZE
                self._color_before = tuple(stream[start + color + 1:start + color + RECORD])
            self.fmt = gap
            self.fmt_count = held if gap & 1 else 0
            self.fmt_need, self._fmt_pending = False, None
            return
        self.reset_format()
        self.append_current(records)

    def compact(self):
        """Drop what accumulated outside glBegin/glEnd with nothing to draw.

        glVertex outside glBegin/glEnd has no effect (GL 2.1 section 2.6.3)
        and attribute changes only matter through their newest value.
        """
        if not self.segments and len(self.stream) > RECORD * (len(ATTRIBUTE_TAGS) + 64):
            self.sync_format()
            self.reset()
