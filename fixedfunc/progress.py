"""A progress bar for long runs, redrawn in place on a terminal.

``fixedfunc run --frames N`` and the benchmarks use it.  Off a terminal it
writes plain lines when asked to (``lines=True``: logs of CI runs), or
nothing.
"""
import sys
import time


class Progress:
    """``step(label)`` after each of ``total`` units of work."""

    def __init__(self, total, stream=None, *, lines=True, width=30):
        self.total, self.done = max(int(total), 1), 0
        self.stream = sys.stderr if stream is None else stream
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.lines, self.width = lines, width
        self.t0 = time.monotonic()

    @property
    def shown(self):
        """Whether anything is written at all."""
        return self.tty or self.lines

    def _bar(self, label):
        fill = self.width * self.done // self.total
        self.stream.write(f"\r[{'#' * fill}{'.' * (self.width - fill)}] "
                          f"{self.done}/{self.total} {time.monotonic() - self.t0:5.0f}s "
                          f"{label:44.44s}")
        self.stream.flush()

    def running(self, label):
        """Say what runs now, without a step (on a terminal only)."""
        if self.tty:
            self._bar("now: " + label)

    def step(self, label=""):
        self.done = min(self.done + 1, self.total)
        if self.tty:
            self._bar(label)
            if self.done == self.total:
                self.stream.write("\n")
        elif self.lines:
            self.stream.write(f"[{self.done}/{self.total}] {label}\n")
        else:
            return
        self.stream.flush()

    def close(self):
        """End the bar's line if the run stopped short of ``total``."""
        if self.tty and 0 < self.done < self.total:
            self.stream.write("\n")
            self.stream.flush()
