"""Vertex sources: where a draw's vertices come from.

A source holds per-vertex columns (``a_position``, ``a_color``, ...) and the
primitive segments to draw from them, and knows how to put them in front of
a program.  Two kinds:

* :class:`StreamSource` - built for one draw (an immediate-mode batch, a
  glDrawArrays call) and uploaded into the renderer's streaming buffers.
* :class:`StaticSource` - built once (a display list's geometry) into its
  own GPU buffers, so drawing it again costs no per-vertex work at all.

Both decompose their segments with :func:`primitives.decompose` for the
provoking-vertex order in force at draw time, and de-index for the
unfilled-polygon pass, which needs per-corner edge flags.
"""
import numpy as np

from .primitives import decompose

# Every column a program may read, with its width, in packing order.  The
# static layout always holds the first four; materials only when present.
COLUMNS = (("a_position", 4), ("a_color", 4), ("a_normal", 3), ("a_texcoord", 4),
           ("a_slot", 1), ("a_edge", 1)) + tuple((f"a_mat{i}", 4) for i in range(10))
WIDTH = dict(COLUMNS)


def decompose_segments(segments, provoking_last):
    """(indices, edge flags or None) for a list of (mode, first, count)."""
    parts, edge_parts = [], []
    for mode, first, count in segments:
        idx, edges = decompose(mode, count, provoking_last)
        if not len(idx):
            continue
        parts.append(idx + np.uint32(first) if first else idx)
        if edges is not None:
            edge_parts.append(edges)
    if not parts:
        return None, None
    indices = np.concatenate(parts) if len(parts) > 1 else parts[0]
    edges = None
    if edge_parts:
        edges = np.concatenate(edge_parts) if len(edge_parts) > 1 else edge_parts[0]
    return indices, edges


def interleave(columns, layout, n):
    """One float32 array holding ``columns`` side by side, in ``layout``."""
    stride = sum(w for _, w in layout)
    data = np.empty((n, stride), np.float32)
    col = 0
    for name, width in layout:
        data[:, col:col + width] = columns[name]
        col += width
    return data


class StreamSource:
    """Columns for one draw, uploaded into the renderer's streaming buffers.

    Columns left out (say a_color when no color array is enabled) are not
    vertex arrays at all: the renderer gives the program the current value.
    """

    def __init__(self, columns, segments, vertex_material_mask=0, quads_split_last=False,
                 edge_flags=None):
        self.columns = columns
        self.edge_flags = edge_flags  # per vertex, from glEdgeFlag (None: all boundary)
        self.segments = segments
        self.vertex_material_mask = vertex_material_mask
        self.present = frozenset(columns)
        # Mesa's indexed draws (glDrawElements) and display lists split quads
        # the provoking-last way even when shading smooth (measured against
        # llvmpipe; see primitives.py).
        self.quads_split_last = quads_split_last
        self._decomposed = {}

    def indices(self, provoking_last):
        if provoking_last not in self._decomposed:
            self._decomposed[provoking_last] = decompose_segments(
                self.segments, provoking_last or self.quads_split_last)
        return self._decomposed[provoking_last]

    def bind(self, renderer, program, provoking_last, unfilled):
        """A vertex array for ``program``, the vertex count to draw and the
        columns it holds.

        For the unfilled pass the columns are de-indexed and carry per-corner
        edge flags; otherwise the index list is used.
        """
        indices, edges = self.indices(provoking_last)
        columns = self.columns
        if unfilled:
            columns = {name: np.asarray(col)[indices] for name, col in columns.items()}
            flags = edges.astype(np.float32)
            if self.edge_flags is not None:
                # An edge is drawn when the polygon has it and the vertex it
                # starts at was flagged (GL 2.1 section 2.6.2).
                flags *= self.edge_flags[indices]
            columns["a_edge"] = flags.reshape(-1, 1)
        layout = [(n, w) for n, w in program.attributes if n in columns]
        n = len(columns["a_position"])
        data = interleave(columns, layout, n)
        renderer.vbo.orphan(data.nbytes)
        renderer.vbo.write(data)
        key = (tuple(name for name, _ in layout), not unfilled)
        vao = program.vaos.get(key)
        if vao is None:
            vao = renderer.make_vao(program, renderer.vbo, layout,
                                    None if unfilled else renderer.ibo)
            program.vaos[key] = vao
        if unfilled:
            return vao, n, columns.keys()
        renderer.ibo.orphan(indices.nbytes)
        renderer.ibo.write(indices)
        return vao, len(indices), columns.keys()


class StaticSource:
    """Geometry kept on the GPU: vertex data and index lists made once.

    Drawing it again uploads nothing.  Columns the geometry never set (a
    display list that draws with whatever color is current) are left out,
    and the renderer supplies the current value when it draws.
    """

    def __init__(self, mgl, columns, segments, vertex_material_mask=0, quads_split_last=True):
        self.mgl = mgl
        self.quads_split_last = quads_split_last
        self.segments = segments
        self.vertex_material_mask = vertex_material_mask
        self.present = frozenset(columns)
        self.layout = [(name, w) for name, w in COLUMNS if name in columns]
        self.n = len(columns["a_position"])
        self.vbo = mgl.buffer(interleave(columns, self.layout, self.n).tobytes())
        self._columns = columns  # for the unfilled pass, made on first use
        self._indices = {}  # provoking_last -> (indices, edges, index buffer)
        self._unfilled = {}  # provoking_last -> (vertex buffer, layout, count)
        self._vaos = {}

    def indices(self, provoking_last):
        entry = self._indices.get(provoking_last)
        if entry is None:
            indices, edges = decompose_segments(self.segments,
                                                provoking_last or self.quads_split_last)
            ibo = self.mgl.buffer(indices.tobytes()) if indices is not None else None
            entry = self._indices[provoking_last] = (indices, edges, ibo)
        return entry[0], entry[1]

    def bind(self, renderer, program, provoking_last, unfilled):
        indices, edges, ibo = self._indices[provoking_last]
        key = (program.key, provoking_last, unfilled)
        if not unfilled:
            vao = self._vaos.get(key)
            if vao is None:
                vao = self._vaos[key] = renderer.make_vao(program, self.vbo, self.layout, ibo)
            return vao, len(indices), self.present
        entry = self._unfilled.get(provoking_last)
        if entry is None:
            columns = {name: np.asarray(col)[indices] for name, col in self._columns.items()}
            columns["a_edge"] = edges.astype(np.float32).reshape(-1, 1)
            layout = [(n, w) for n, w in COLUMNS if n in columns]
            vbo = self.mgl.buffer(interleave(columns, layout, len(indices)).tobytes())
            entry = self._unfilled[provoking_last] = (vbo, layout, len(indices))
        vbo, layout, count = entry
        vao = self._vaos.get(key)
        if vao is None:
            vao = self._vaos[key] = renderer.make_vao(program, vbo, layout, None)
        return vao, count, self.present | {"a_edge"}

    def release(self):
        for vao in self._vaos.values():
            vao.release()
        for _, _, ibo in self._indices.values():
            if ibo is not None:
                ibo.release()
        for vbo, _, _ in self._unfilled.values():
            vbo.release()
        self.vbo.release()
        self._vaos.clear()
