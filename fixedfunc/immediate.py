"""The immediate-mode vertex assembler: glBegin/glVertex/glEnd into batches.

The hot path is Python function calls, so per call it does the least
possible: glVertex* extends one flat list with (x, y, z, w); glColor*,
glNormal* and glTexCoord* append one tuple to that attribute's *change log*,
stamped with the flat index at which the next vertex will land.  Nothing is
converted per vertex.  At draw time (see renderer.py) each log becomes a
per-vertex array in one vectorized step: vertex i takes the newest change
stamped at or before it.

Consecutive glBegin/glEnd pairs that need the same state and the same core
primitive class accumulate in one batch and are drawn with one call.
"""
import numpy as np

from .primitives import PRIMITIVE_CLASS, decompose

DEFAULT_COLOR = (1.0, 1.0, 1.0, 1.0)
DEFAULT_NORMAL = (0.0, 0.0, 1.0)
DEFAULT_TEXCOORD = (0.0, 0.0, 0.0, 1.0)


class Assembler:
    def __init__(self):
        self.pos = []  # x, y, z, w for every vertex of the batch, flat
        self.color_log = [(0,) + DEFAULT_COLOR]
        self.normal_log = [(0,) + DEFAULT_NORMAL]
        self.texcoord_log = [(0,) + DEFAULT_TEXCOORD]
        self.logs = (self.color_log, self.normal_log, self.texcoord_log)
        self.segments = []  # (mode, first vertex, vertex count) per glEnd
        self.batch_class = None
        self.mode = None  # the glBegin mode while inside glBegin/glEnd
        self.start = 0  # flat index of the open glBegin's first vertex
        self.committed = 0  # flat length of pos that belongs to segments

    # -- current values -------------------------------------------------
    @property
    def inside(self):
        return self.mode is not None

    def current(self, log):
        return log[-1][1:]

    def set_current(self, log, values):
        log.append((len(self.pos),) + tuple(values))

    # -- glBegin / glEnd ------------------------------------------------
    def begin(self, mode):
        if len(self.pos) != self.committed:
            # glVertex outside glBegin/glEnd has no effect (GL 2.1 2.6.3).
            self._truncate(self.committed)
        if not self.segments:
            self._compact()
        self.mode = mode
        self.start = self.committed

    def end(self):
        mode, start = self.mode, self.start
        self.mode = None
        extra = (len(self.pos) - start) % 4
        if extra:  # pragma: no cover - every glVertex adds four values
            self._truncate(len(self.pos) - extra)
        n = (len(self.pos) - start) // 4
        if len(decompose(mode, n)[0]):
            self.segments.append((mode, start // 4, n))
            self.batch_class = PRIMITIVE_CLASS[mode]
            self.committed = len(self.pos)
        else:
            # Not even one whole primitive: nothing is drawn.
            self._truncate(start)

    def _truncate(self, length):
        del self.pos[length:]
        for log in self.logs:
            for j in range(len(log) - 1, 0, -1):
                if log[j][0] <= length:
                    break
                log[j] = (length,) + log[j][1:]

    def _compact(self):
        for log in self.logs:
            if len(log) > 1 or log[0][0] != 0:
                log[:] = [(0,) + log[-1][1:]]

    # -- draw time ------------------------------------------------------
    def vertex_count(self):
        return self.committed // 4

    def positions(self):
        n = self.committed // 4
        try:
            return np.array(self.pos[: self.committed], dtype=np.float32).reshape(n, 4)
        except (TypeError, ValueError) as exc:
            self.reset()
            raise TypeError(f"glVertex was given a value that is not a number ({exc})") from None

    def expand(self, log, width):
        """Per-vertex values of one attribute, from its change log."""
        n = self.committed // 4
        try:
            if len(log) == 1:
                row = np.array(log[0][1:], dtype=np.float32)
                return np.broadcast_to(row, (n, width))
            table = np.array(log, dtype=np.float64)
        except (TypeError, ValueError) as exc:
            self.reset()
            raise TypeError(f"a glColor/glNormal/glTexCoord value is not a number ({exc})") from None
        stamps = table[:, 0]
        pick = np.searchsorted(stamps, np.arange(n, dtype=np.float64) * 4.0, side="right") - 1
        return table[pick, 1:].astype(np.float32)

    def reset(self):
        """Forget the drawn batch; the current values carry over."""
        self.pos.clear()
        self.segments.clear()
        self.batch_class = None
        self.committed = 0
        self.start = 0
        self._compact()
