"""The immediate-mode vertex assembler: glBegin/glVertex/glEnd into batches.

The hot path is Python function calls, so each call does the least possible:
every glVertex*, glColor*, glNormal* and glTexCoord* appends one record
``(tag, a, b, c, d)`` to the *command stream*, a flat ``array('d')``.  The gl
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
from struct import Struct

import numpy as np

from .primitives import PRIMITIVE_CLASS

RECORD = 5  # floats per stream record
#: One record as the stream stores it: ``stream.frombytes(pack_record(...))``.
pack_record = Struct("5d").pack


def new_stream():
    """An empty command stream (doubles; extend it with records' bytes)."""
    return array("d")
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

DEFAULTS = {
    COLOR: (COLOR, 1.0, 1.0, 1.0, 1.0),
    NORMAL: (NORMAL, 0.0, 0.0, 1.0, 0.0),
    TEXCOORD: (TEXCOORD, 0.0, 0.0, 0.0, 1.0),
}


_ELEMENT_TAGS = (("a_color", COLOR), ("a_normal", NORMAL), ("a_texcoord", TEXCOORD))


def emit_element(stream, values):
    """Records for one glArrayElement: attributes first, then the vertex."""
    extend = stream.extend
    for name, tag in _ELEMENT_TAGS:
        if name in values:
            v = values[name]
            extend((tag,) + v + (0.0,) * (4 - len(v)))
    if "a_position" in values:
        extend((VERTEX,) + values["a_position"])


class Batch:
    """One batch as arrays: what the renderer draws."""

    __slots__ = ("positions", "attributes", "materials", "segments", "edge_flags")

    def __init__(self, positions, attributes, materials, segments, edge_flags=None):
        self.positions = positions  # (n, 4) float32
        self.attributes = attributes  # tag -> (n, 4) float32
        self.materials = materials  # face * 5 + property -> (n, 4), per-vertex glMaterial
        self.segments = segments  # (mode, first vertex, vertex count, slot)
        self.edge_flags = edge_flags  # (n,) float32 from glEdgeFlag, or None if all set


class Assembler:
    def __init__(self):
        self.stream = new_stream()
        for tag in ATTRIBUTE_TAGS:
            self.stream.extend(DEFAULTS[tag])
        self.segments = []  # (mode, first record, end record, slot) per glEnd
        self.batch_class = None
        self.mode = None  # the glBegin mode while inside glBegin/glEnd
        self.slot = 0  # the matrix slot of the open glBegin
        self.start = 0  # record index of the open glBegin
        self._newest = None  # each attribute's newest record, found by build()
        # face * 5 + property -> value before the batch's first glMaterial
        # for it between glBegin and glEnd.
        self.material_start = {}
        # Stream offset after a color restored by glPopAttrib: color material
        # does not track such a color, only ones glColor sets after it.
        self.color_frozen_at = None
        self.edge_flag = 1.0  # the glEdgeFlag value at the start of the stream

    # -- current values -------------------------------------------------
    @property
    def inside(self):
        return self.mode is not None

    def newest(self, tag):
        """The stream offset of an attribute's newest record."""
        stream = self.stream
        # Usually it is near the end; otherwise let numpy find it.
        stop = max(len(stream) - 64 * RECORD, 0)
        for i in range(len(stream) - RECORD, stop - 1, -RECORD):
            if stream[i] == tag:
                return i
        tags = np.frombuffer(stream, np.float64, stop)[::RECORD]
        found = RECORD * int(np.flatnonzero(tags == tag)[-1])
        del tags  # a view: the stream cannot grow while it lives
        return found

    def current(self, tag):
        """The current value of an attribute: its newest record."""
        i = self.newest(tag)
        return tuple(self.stream[i + 1:i + RECORD])

    def current_edge_flag(self):
        stream = self.stream
        for i in range(len(stream) - RECORD, -1, -RECORD):
            if stream[i] == EDGE:
                return stream[i + 1]
        return self.edge_flag

    @property
    def color_set_since_freeze(self):
        """Whether glColor was called since :attr:`color_frozen_at` was set."""
        return self.color_frozen_at is None or self.newest(COLOR) >= self.color_frozen_at

    # -- glBegin / glEnd ------------------------------------------------
    def begin(self, mode, slot):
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

    @property
    def vertex_material_mask(self):
        mask = 0
        for index in self.material_start:
            mask |= 1 << index
        return mask

    # -- draw time ------------------------------------------------------
    def build(self):
        """The pending batch as arrays (see :class:`Batch`)."""
        stream = self.stream
        # (a copy: a view would keep the stream from growing)
        rec = np.frombuffer(stream, np.float64).astype(np.float32).reshape(-1, RECORD)
        tag = rec[:, 0]
        is_vertex = tag == VERTEX
        n = int(np.count_nonzero(is_vertex))
        order = np.arange(len(rec))
        attributes = {}
        self._newest = {}
        for t in ATTRIBUTE_TAGS:
            hits = np.flatnonzero(tag == t)
            last = int(hits[-1])
            self._newest[t] = stream[RECORD * last:RECORD * last + RECORD]
            if len(hits) == 1:  # constant over the batch (often: normals, texcoords)
                attributes[t] = np.broadcast_to(rec[last, 1:], (n, RECORD - 1))
                continue
            # Forward fill: the index of the newest record of this attribute.
            newest = np.zeros(len(rec), np.intp)
            newest[hits] = hits
            np.maximum.accumulate(newest, out=newest)
            attributes[t] = rec[newest[is_vertex], 1:]
        materials = {}
        for index, start in self.material_start.items():
            newest = np.where(tag == MATERIAL_TAG0 + index, order, -1)
            np.maximum.accumulate(newest, out=newest)
            picked = newest[is_vertex]
            values = rec[np.maximum(picked, 0), 1:]
            start = tuple(start) + (0.0,) * (4 - len(start))
            values[picked < 0] = np.array(start, np.float32)
            materials[index] = values
        edge_flags = None
        if (tag == EDGE).any():
            newest = np.where(tag == EDGE, order, -1)
            np.maximum.accumulate(newest, out=newest)
            picked = newest[is_vertex]
            edge_flags = np.where(picked < 0, np.float32(self.edge_flag),
                                  rec[np.maximum(picked, 0), 1])
        elif self.edge_flag != 1.0:
            edge_flags = np.zeros(n, np.float32)
        positions = rec[is_vertex, 1:]
        # Vertices before each record, to turn record ranges into vertex ranges.
        before = np.concatenate(([0], np.cumsum(is_vertex)))
        segments = [(mode, int(before[a]), int(before[b] - before[a]), slot)
                    for mode, a, b, slot in self.segments]
        return Batch(positions, attributes, materials, segments, edge_flags)

    def reset(self):
        """Forget the drawn batch; the current values carry over."""
        newest = self._newest or {tag: (tag,) + self.current(tag) for tag in ATTRIBUTE_TAGS}
        self._newest = None
        self.edge_flag = self.current_edge_flag()
        if self.color_frozen_at is not None:
            # Re-seeded records count as older than the freeze point.
            self.color_frozen_at = None if self.color_set_since_freeze else RECORD * 3
        del self.stream[:]
        for tag in ATTRIBUTE_TAGS:
            self.stream.extend(newest[tag])
        self.segments.clear()
        self.batch_class = None
        self.material_start.clear()

    def compact(self):
        """Drop what accumulated outside glBegin/glEnd with nothing to draw.

        glVertex outside glBegin/glEnd has no effect (GL 2.1 section 2.6.3)
        and attribute changes only matter through their newest value.
        """
        if not self.segments and len(self.stream) > RECORD * (len(ATTRIBUTE_TAGS) + 64):
            self.reset()
