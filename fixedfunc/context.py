"""A fixedfunc context: a core-profile GL context plus fixed-function state.

``fixedfunc.headless(w, h)`` makes one and makes it current;
``fixedfunc.window(w, h)`` (window.py) makes one that also shows its frame
in a glfw window.  Entering it
with ``with ctx:`` makes it current for the ``fixedfunc.gl`` functions and,
on leaving, restores whichever fixedfunc context was current before, so
several contexts can be used side by side.
"""
import ctypes

import numpy as np

from . import backends
from .rawgl import RawGL
from .renderer import Renderer
from .state import State

_current = None  # the fixedfunc context the gl functions talk to


def current():
    return _current


class Context:
    """Fixed-function GL on a core-profile context.

    Draws into an offscreen framebuffer of ``width`` x ``height`` RGBA8 with
    a 24-bit depth and 8-bit stencil buffer (multisampled when ``samples`` > 0).
    """

    def __init__(self, width, height, *, backend="auto", samples=0):
        width, height, samples = int(width), int(height), int(samples)
        if width <= 0 or height <= 0:
            raise ValueError(f"width and height must be positive, not {width}x{height}")
        if samples < 0 or samples & (samples - 1):
            raise ValueError(f"samples must be 0 or a power of two (1, 2, 4, 8...), not {samples}")
        self._backend = self._open_backend(backend, width, height)
        self._released = False
        self.width, self.height, self.samples = width, height, samples
        self._prev = []
        mgl = self._backend.mgl
        self._mgl = mgl
        self.raw = RawGL(self._backend.get_proc_address)
        if samples:
            max_samples = mgl.max_samples
            if samples > max_samples:
                raise ValueError(f"samples={samples} exceeds this context's limit of {max_samples}")
        self._make_framebuffers(width, height)
        self.state = State(width, height)
        self.state.context = self
        self._query_limits()
        self.renderer = Renderer(mgl, self.raw, self.state)
        self.state.renderer = self.renderer
        self.renderer.invalidate()
        self.make_current()
        # Start with the GL defaults on screen: glClear's default values.
        self.renderer.clear(0x4000 | 0x0100 | 0x0400)

    def _open_backend(self, backend, width, height):
        if backend == "glfw":
            raise ValueError("headless contexts draw offscreen; for a glfw window use "
                             "fixedfunc.window(width, height)")
        if backend not in ("auto",) + backends.HEADLESS:
            raise ValueError(f"unknown backend {backend!r}; choose one of "
                             f"{('auto',) + backends.HEADLESS}")
        return backends.create(backend)

    def _make_framebuffers(self, width, height):
        """The frame: RGBA8 + depth24_stencil8 renderbuffers (and a resolve
        target when multisampled), bound for drawing."""
        mgl, samples, size = self._mgl, self.samples, (width, height)
        self._color_rb = mgl.renderbuffer(size, 4, samples=samples)
        self._depth_rb = mgl.depth_renderbuffer(size, samples=samples)
        self.fbo = mgl.framebuffer([self._color_rb], self._depth_rb)
        self._attach_depth_stencil(width, height)
        self._front_rb = None
        if getattr(self, "double_buffered", False) and not samples:
            self.attach_front_buffer()
        if samples:
            self._resolve_rb = mgl.renderbuffer(size, 4)
            self._resolve_fbo = mgl.framebuffer([self._resolve_rb])
        else:
            self._resolve_fbo = None
        self.fbo.use()

    def _attach_depth_stencil(self, width, height):
        """A GL_DEPTH24_STENCIL8 renderbuffer in place of moderngl's depth one
        (moderngl makes none with stencil): the frame's depth and stencil.
        moderngl's stays allocated, so that its framebuffer object still
        knows it has a depth buffer (reads, clears)."""
        raw = self.raw
        name = (ctypes.c_uint * 1)()
        raw.glGenRenderbuffers(1, name)
        self._depth_stencil_rb = name[0]
        raw.glBindRenderbuffer(0x8D41, name[0])  # GL_RENDERBUFFER
        raw.glRenderbufferStorageMultisample(0x8D41, self.samples, 0x88F0, width, height)
        raw.glBindRenderbuffer(0x8D41, 0)
        raw.glBindFramebuffer(0x8D40, self.fbo.glo)  # GL_FRAMEBUFFER
        raw.glFramebufferRenderbuffer(0x8D40, 0x821A, 0x8D41, name[0])  # DEPTH_STENCIL_ATTACHMENT

    def attach_front_buffer(self):
        """A double-buffered surface's front color buffer (GLUT_DOUBLE): an
        RGBA8 renderbuffer on color attachment 1, beside the back buffer on
        0 that every frame is read from.  glDrawBuffer(GL_FRONT) draws into
        it, glReadBuffer(GL_FRONT) reads it (fragment.py).  As on Mesa's GLX
        under Xvfb (drisw), a swap does not change what the front buffer
        reads: it holds what was drawn into it."""
        if self._front_rb is not None:
            return
        raw = self.raw
        name = (ctypes.c_uint * 1)()
        raw.glGenRenderbuffers(1, name)
        self._front_rb = name[0]
        raw.glBindRenderbuffer(0x8D41, name[0])
        raw.glRenderbufferStorageMultisample(0x8D41, self.samples, 0x8058, self.width,
                                             self.height)  # GL_RGBA8
        raw.glBindRenderbuffer(0x8D41, 0)
        raw.glBindFramebuffer(0x8D40, self.fbo.glo)
        raw.glFramebufferRenderbuffer(0x8D40, 0x8CE1, 0x8D41, name[0])  # COLOR_ATTACHMENT1
        raw.glClearBufferfv(0x1800, 1, (ctypes.c_float * 4)())  # (it starts as the back: 0)

    def _release_framebuffers(self):
        if getattr(self, "_front_rb", None) is not None:
            self.raw.glDeleteRenderbuffers(1, (ctypes.c_uint * 1)(self._front_rb))
            self._front_rb = None
        for obj in (self.fbo, self._color_rb, self._depth_rb):
            obj.release()
        self.raw.glDeleteRenderbuffers(1, (ctypes.c_uint * 1)(self._depth_stencil_rb))
        if self._resolve_fbo is not None:
            self._resolve_fbo.release()
            self._resolve_rb.release()

    def _resize_frame(self, width, height):
        """A new frame of ``width`` x ``height``; the GL state (viewport
        included) stays as it is.  The new frame's pixels are undefined in
        GL; here they start cleared to 0 with depth 1."""
        self.make_current()
        self.renderer.flush()
        self._release_framebuffers()
        self._make_framebuffers(width, height)
        self.width, self.height = width, height
        self.renderer.frame_width, self.renderer.frame_height = width, height
        self.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        # moderngl set its own viewport, masks and clear values: re-apply ours.
        self.renderer.invalidate()
        self._clear_stencil()

    def _clear_stencil(self):
        """The new frame's stencil to 0 (as its color and depth), through the
        state mirror: unscissored, all bits written."""
        raw, r = self.raw, self.renderer
        r._enable(0x0C11, False)  # GL_SCISSOR_TEST
        r._set(("stencil_mask", 0), 0xFF, lambda v: raw.glStencilMaskSeparate(0x0404, v))
        r._set("clear_stencil", 0, raw.glClearStencil)
        raw.glClear(0x0400)

    def _query_limits(self):
        raw, s = self.raw, self.state
        s.max_viewport = tuple(raw.get_integers(0x0D3A, 2))  # GL_MAX_VIEWPORT_DIMS
        s.point_size_range = tuple(raw.get_floats(0x846D, 2))  # ALIASED_POINT_SIZE_RANGE
        s.line_width_range = tuple(raw.get_floats(0x846E, 2))  # ALIASED_LINE_WIDTH_RANGE

    # -- current context ----------------------------------------------------
    @property
    def backend(self):
        return self._backend.name

    def make_current(self):
        global _current
        self._check_alive()
        self._backend.make_current()
        if _current is not self:
            _current = self
            from . import gl
            gl._bind(self)

    def __enter__(self):
        self._prev.append(_current)
        self.make_current()
        return self

    def __exit__(self, *exc):
        global _current
        prev = self._prev.pop() if self._prev else None
        self.renderer.flush()
        if prev is not None and not prev._released:
            prev.make_current()
        elif _current is self:
            _current = None
            from . import gl
            gl._bind(None)
        return False

    def _check_alive(self):
        if self._released:
            raise RuntimeError("this fixedfunc context has been released")

    # -- moderngl interop ---------------------------------------------------
    @property
    def mgl(self):
        """The moderngl context, for modern code drawing into the same frame.

        Pending fixedfunc drawing is flushed first, and fixedfunc forgets
        the GL state it set, since moderngl code may change it.
        """
        self._check_alive()
        self.renderer.flush()
        self.renderer.invalidate()
        return self._mgl

    @property
    def stats(self):
        """Counters: ``programs`` cached, ``compiles`` (cache misses) and
        ``hits`` of the program cache, ``uploads`` (uniform writes) and
        ``redundant_uploads`` (writes skipped: the uniform held those bytes
        already) of the generated programs, ``batches`` and ``draws``."""
        r = self.renderer
        programs = r.programs.values()
        return {
            "programs": len(r.programs),
            "hits": r.programs.hits,
            "compiles": r.programs.compiles,
            "uploads": sum(p.uploads for p in programs),
            "redundant_uploads": sum(p.redundant for p in programs),
            "batches": r.batches,
            "draws": r.draws,
        }

    @property
    def info(self):
        """GL_RENDERER, GL_VERSION and GL_VENDOR of the core context."""
        raw = self.raw
        return {name: (raw.glGetString(code) or b"").decode()
                for name, code in (("GL_RENDERER", 0x1F01), ("GL_VERSION", 0x1F02),
                                   ("GL_VENDOR", 0x1F00))}

    # -- reading the frame --------------------------------------------------
    def _read_fbo(self):
        """The framebuffer to read from, resolved when multisampled."""
        self.make_current()
        self.renderer.flush()
        if self._resolve_fbo is None:
            if self._front_rb is not None:  # (raw reads take glReadBuffer's buffer)
                from .fragment import read_attachment
                self.raw.glReadBuffer(read_attachment(self.state))
            return self.fbo
        from .fragment import no_scissor
        no_scissor(self.renderer)  # (the resolving blit would honour it)
        self._mgl.copy_framebuffer(self._resolve_fbo, self.fbo)
        return self._resolve_fbo

    def read_pixels(self, x, y, width, height, components=4, dtype="f1", depth=False):
        """Raw bottom-up pixel rows, as glReadPixels returns them."""
        fbo = self._read_fbo()
        # The frame is stored top row first (see Renderer.__init__).
        rows = (x, self.height - y - height, width, height)
        if depth:
            if self._resolve_fbo is not None:
                raise ValueError("reading depth from a multisampled context is not supported")
            data, row = fbo.read(rows, attachment=-1, components=1, dtype="f4", alignment=1), 4 * width
        else:
            data = fbo.read(rows, components=components, dtype=dtype, alignment=1)
            row = width * components * (1 if dtype == "f1" else 4)
        if height <= 1 or not row:
            return data
        return np.frombuffer(data, np.uint8).reshape(height, row)[::-1].tobytes()

    # glReadPixels formats fixedfunc delivers: format -> (components read,
    # the channels kept).
    _READ_FORMATS = {0x1908: (4, slice(0, 4)), 0x1907: (3, slice(0, 3)),  # RGBA, RGB
                     0x1903: (4, slice(0, 1)), 0x1904: (4, slice(1, 2)),  # RED, GREEN
                     0x1905: (4, slice(2, 3)), 0x1906: (4, slice(3, 4))}  # BLUE, ALPHA
    _READ_TYPES = {0x1401: "f1", 0x1406: "f4"}  # GL_UNSIGNED_BYTE, GL_FLOAT

    def read_pixels_as(self, x, y, width, height, format, type):
        """glReadPixels' pixels as an (n, components) numpy array, bottom-up."""
        if format == 0x1902 and type == 0x1406:  # GL_DEPTH_COMPONENT, GL_FLOAT
            data = self.read_pixels(x, y, width, height, depth=True)
            return np.frombuffer(data, np.float32).reshape(-1, 1).copy()
        if format not in self._READ_FORMATS or type not in self._READ_TYPES:
            raise NotImplementedError(
                "fixedfunc's glReadPixels reads GL_RGBA, GL_RGB, GL_RED, GL_GREEN, GL_BLUE "
                "and GL_ALPHA as GL_UNSIGNED_BYTE or GL_FLOAT, and GL_DEPTH_COMPONENT as "
                "GL_FLOAT")
        comps, channels = self._READ_FORMATS[format]
        dtype = self._READ_TYPES[type]
        raw = self.read_pixels(x, y, width, height, components=comps, dtype=dtype)
        pixels = np.frombuffer(raw, np.uint8 if dtype == "f1" else np.float32)
        return pixels.reshape(-1, comps)[:, channels].copy()

    def read_array(self):
        """The frame as uint8 (height, width, 4), top row first."""
        data = self.read_pixels(0, 0, self.width, self.height)
        return np.frombuffer(data, np.uint8).reshape(self.height, self.width, 4)[::-1].copy()

    def read_image(self):
        from PIL import Image
        return Image.fromarray(self.read_array(), "RGBA")

    def save(self, path, *, alpha=False):
        """Write the frame as a PNG, as a window would show it: opaque RGB,
        the framebuffer's alpha dropped (a program that clears with alpha 0
        would otherwise look transparent, white in most viewers).
        ``alpha=True`` keeps the alpha channel (RGBA)."""
        img = self.read_image()
        (img if alpha else img.convert("RGB")).save(path, format="PNG")
        return path

    # -- teardown -------------------------------------------------------------
    def release(self):
        global _current
        if self._released:
            return
        self._backend.make_current()
        self.renderer.release()
        self._release_framebuffers()
        self._backend.destroy()
        self._released = True
        if _current is self:
            _current = None
            from . import gl
            gl._bind(None)

    def __repr__(self):
        state = "released" if self._released else self._backend.name
        return f"<fixedfunc.Context {self.width}x{self.height} {state}>"


def headless(width, height, *, backend="auto", samples=0):
    """A headless fixedfunc context, already current.

    ``backend`` is ``"egl"``, ``"osmesa"`` or ``"auto"`` (EGL, then OSMesa).
    Use it as a context manager to make it current for a block.
    """
    return Context(width, height, backend=backend, samples=samples)
