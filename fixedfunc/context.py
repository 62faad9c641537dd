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

from . import backends, pixels
from .constants import (
    GL_ALPHA, GL_BLUE, GL_COLOR,
    GL_COLOR_ATTACHMENT1, GL_COLOR_BUFFER_BIT, GL_DEPTH24_STENCIL8, GL_DEPTH_BUFFER_BIT,
    GL_DEPTH_COMPONENT, GL_DEPTH_STENCIL_ATTACHMENT, GL_DRAW_FRAMEBUFFER, GL_FLOAT,
    GL_FRAMEBUFFER, GL_GREEN, GL_LINEAR, GL_LOWER_LEFT, GL_NEAREST, GL_NEGATIVE_ONE_TO_ONE,
    GL_PACK_ALIGNMENT, GL_PIXEL_PACK_BUFFER, GL_PIXEL_UNPACK_BUFFER,
    GL_READ_FRAMEBUFFER, GL_RED, GL_RENDERBUFFER, GL_RENDERER, GL_RGB, GL_RGBA, GL_RGBA8,
    GL_SCISSOR_TEST, GL_STENCIL_BUFFER_BIT, GL_UNSIGNED_BYTE, GL_UPPER_LEFT, GL_VENDOR,
    GL_VERSION,
)
from .rawgl import RawGL
from .renderer import Renderer
from .state import State

_current = None  # the fixedfunc context the gl functions talk to


def _raise_malloc_thresholds():
    """Free one 16 MiB block of malloc's, once per process: glibc raises its
    dynamic thresholds then, as after any such free (mallopt(3): the mmap
    threshold becomes the freed block's size, the trim threshold twice
    that), so that a frame's few MB of transient memory (llvmpipe's
    scene and draw buffers, a batch's arrays) stay in the heap between
    frames.  With glibc's starting thresholds (128 KiB, or whatever this
    process freed so far) the heap's top was returned to the system after a
    frame and faulted in afresh during the next: ~700 page faults, ~1 ms of
    a 10 ms frame of the immediate benchmark, in 3 processes of 4.  No
    mallopt: the thresholds stay glibc's dynamic ones (other allocators:
    a malloc and a free, nothing else)."""
    global _MALLOC_RAISED
    if _MALLOC_RAISED:
        return
    _MALLOC_RAISED = True
    try:
        libc = ctypes.CDLL(None)
        malloc, free = libc.malloc, libc.free
    except (OSError, AttributeError, TypeError):  # (no C library to load by name)
        return
    malloc.restype, malloc.argtypes = ctypes.c_void_p, [ctypes.c_size_t]
    free.restype, free.argtypes = None, [ctypes.c_void_p]
    block = malloc(16 << 20)  # (above every threshold: mapped, never touched)
    if block:
        free(block)


_MALLOC_RAISED = False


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
        _raise_malloc_thresholds()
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
        from . import gl  # (its error sink: gl.py's check after each call)
        self.state = State(width, height, self._make_driver, gl._mark_pending)
        from .interop import Guarded
        self._guard = Guarded(mgl, self)
        self.renderer.invalidate()
        self.make_current()
        # Start with the GL defaults on screen: glClear's default values.
        self.renderer.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)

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
        raw.glBindRenderbuffer(GL_RENDERBUFFER, name[0])
        raw.glRenderbufferStorageMultisample(GL_RENDERBUFFER, self.samples, GL_DEPTH24_STENCIL8,
                                             width, height)
        raw.glBindRenderbuffer(GL_RENDERBUFFER, 0)
        raw.glBindFramebuffer(GL_FRAMEBUFFER, self.fbo.glo)
        raw.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                      name[0])

    def set_visual(self, double_buffered, stencil_bits):
        """A GLUT window's visual (fragment.configure_window): whether it is
        double-buffered, and its stencil bits (the driver's, driver.py)."""
        self.double_buffered = double_buffered
        self.stencil_bits = stencil_bits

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
        raw.glBindRenderbuffer(GL_RENDERBUFFER, name[0])
        raw.glRenderbufferStorageMultisample(GL_RENDERBUFFER, self.samples, GL_RGBA8, self.width,
                                             self.height)
        raw.glBindRenderbuffer(GL_RENDERBUFFER, 0)
        raw.glBindFramebuffer(GL_FRAMEBUFFER, self.fbo.glo)
        raw.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER,
                                      name[0])
        raw.glClearBufferfv(GL_COLOR, 1, (ctypes.c_float * 4)())  # (it starts as the back: 0)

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
        self.renderer.resize(width, height)
        self.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        # moderngl set its own viewport, masks and clear values: re-apply ours.
        self.renderer.invalidate()
        self.renderer.clear_new_stencil()

    def _make_driver(self, state):
        """The driver of ``state`` (driver.py), made as the state is: the
        renderer that draws it."""
        self.renderer = Renderer(self._mgl, self.raw, state, self, self._resync)
        return self.renderer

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
        """The moderngl context, guarded (fixedfunc.interop): modern code may
        draw into the same frame and change any GL state through it, or
        through any object made with it, at any time; fixedfunc's pending
        drawing is drawn before each such call, and fixedfunc sets its GL
        state again before it next draws.  ``with ctx.modern() as mgl`` is
        the same with a scope."""
        self._check_alive()
        return self._guard

    def modern(self):
        """``with ctx.modern() as mgl:`` a scope for moderngl code: it draws
        into fixedfunc's frame (bound, stored top row first, so NDC +y is up
        and viewport and scissor rows count from the top); on exit fixedfunc
        re-applies its own GL state.  ``mgl`` is guarded as ``ctx.mgl`` is."""
        from .interop import modern_scope
        return modern_scope(self)

    def _before_modern(self):
        """moderngl is about to be used: fixedfunc's pending drawing first."""
        self.make_current()
        self.renderer.flush()
        self.renderer.modern_state()

    def _after_modern(self):
        """moderngl may have changed any GL state: set it all before the next draw."""
        self.renderer.mark_stale()

    def _resync(self):
        """Re-apply every piece of GL state fixedfunc relies on, forgetting
        what it had recorded (moderngl code may have changed any of it)."""
        self.renderer.resynced()
        self.state.textures.forget_core_bindings()
        raw = self.raw
        raw.glClipControl(GL_UPPER_LEFT, GL_NEGATIVE_ONE_TO_ONE)
        self.fbo.use()  # (through moderngl, which records what is bound and rebinds it)
        raw.glBindBuffer(GL_PIXEL_PACK_BUFFER, 0)  # (fixedfunc's PBOs are its own)
        raw.glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0)

    @classmethod
    def from_moderngl(cls, mgl_ctx, framebuffer=None, *, samples=0):
        """fixedfunc inside an existing moderngl context (a user's glfw,
        pyglet or Qt window, or a standalone one): see EmbeddedContext."""
        return EmbeddedContext(mgl_ctx, framebuffer, samples=samples)

    @property
    def stats(self):
        """Counters: ``programs`` cached, ``compiles`` (cache misses) and
        ``hits`` of the program cache, ``uploads`` (uniform writes) and
        ``redundant_uploads`` (writes skipped: the uniform held those bytes
        already) of the generated programs, ``batches`` and ``draws``,
        ``scene_flushes`` (the glFlushes of the scene-flush policy,
        renderer.SCENE_WORK: llvmpipe and softpipe only); of
        the on-disk program cache (programcache.py; all 0 while it is off)
        ``disk_hits`` (programs loaded from their binaries), ``disk_misses``
        (no entry), ``disk_rejected`` (an entry refused: corrupt, stale or
        not linking; compiled and written again) and ``disk_writes``."""
        r = self.renderer
        programs = r.programs.values()
        disk = r.programs.disk
        return {
            "programs": len(r.programs),
            "hits": r.programs.hits,
            "compiles": r.programs.compiles,
            "uploads": sum(p.uploads for p in programs),
            "redundant_uploads": sum(p.redundant for p in programs),
            "batches": r.batches,
            "draws": r.draws,
            "scene_flushes": r.scene_flushes,
            "disk_hits": disk.hits if disk else 0,
            "disk_misses": disk.misses if disk else 0,
            "disk_rejected": disk.rejected if disk else 0,
            "disk_writes": disk.writes if disk else 0,
        }

    @property
    def info(self):
        """GL_RENDERER, GL_VERSION and GL_VENDOR of the core context."""
        raw = self.raw
        return {name: (raw.glGetString(code) or b"").decode()
                for name, code in (("GL_RENDERER", GL_RENDERER), ("GL_VERSION", GL_VERSION),
                                   ("GL_VENDOR", GL_VENDOR))}

    # -- reading the frame --------------------------------------------------
    def _read_fbo(self):
        """The framebuffer to read from, resolved when multisampled."""
        self.make_current()
        self.renderer.flush()
        self.renderer.gl_flushed()  # (the read flushes the GL below)
        if self.renderer.stale:  # (moderngl code ran since: fixedfunc's bindings again)
            self._resync()
        if self._resolve_fbo is None:
            if self._front_rb is not None:  # (raw reads take glReadBuffer's buffer)
                from .fragment import read_attachment
                self.raw.glReadBuffer(read_attachment(self.state))
            return self.fbo
        from .fragment import no_scissor
        no_scissor(self.renderer)  # (the resolving blit would honour it)
        self._mgl.copy_framebuffer(self._resolve_fbo, self.fbo)
        return self._resolve_fbo

    def _show_frame(self, target, dw, dh):
        """Blit the frame onto framebuffer ``target`` (a GL name) of ``dw`` x
        ``dh`` pixels, flipped to GL's bottom-up rows (the frame is stored top
        row first) and scaled (nearest when the sizes agree, linear
        otherwise), unscissored.  The read and draw bindings are left on the
        frame and ``target``: the caller rebinds what it needs."""
        src = self._read_fbo()  # current, pending drawing flushed, resolved
        raw = self.raw
        scissor = raw.glIsEnabled(GL_SCISSOR_TEST)
        if scissor:
            raw.glDisable(GL_SCISSOR_TEST)
        raw.glBindFramebuffer(GL_READ_FRAMEBUFFER, src.glo)
        raw.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target)
        same = (dw, dh) == (self.width, self.height)
        raw.glBlitFramebuffer(0, 0, self.width, self.height, 0, dh, dw, 0, GL_COLOR_BUFFER_BIT,
                              GL_NEAREST if same else GL_LINEAR)
        if scissor:
            raw.glEnable(GL_SCISSOR_TEST)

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
    _READ_FORMATS = {GL_RGBA: (4, slice(0, 4)), GL_RGB: (3, slice(0, 3)),
                     GL_RED: (4, slice(0, 1)), GL_GREEN: (4, slice(1, 2)),
                     GL_BLUE: (4, slice(2, 3)), GL_ALPHA: (4, slice(3, 4))}
    _READ_TYPES = {GL_UNSIGNED_BYTE: "f1", GL_FLOAT: "f4"}

    def read_core(self, x, y, width, height, format, type, dtype):
        """Core glReadPixels of window rectangle (x, y, w, h) with a tight PACK
        store, rows flipped to GL's bottom-first order; a flat array of dtype
        (the driver's, for pixelrect's glReadPixels)."""
        self.make_current()
        fbo = self._read_fbo()
        raw = self.raw
        bpp = pixels._bytes_per_pixel(format, type)
        buf = (ctypes.c_ubyte * (width * height * bpp))()
        raw.glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo.glo)
        raw.glPixelStorei(GL_PACK_ALIGNMENT, 1)
        raw.glReadPixels(x, self.height - y - height, width, height, format, type, buf)
        raw.glBindFramebuffer(GL_READ_FRAMEBUFFER, self.fbo.glo)
        data = np.frombuffer(buf, np.uint8).reshape(height, width * bpp)[::-1]
        return np.ascontiguousarray(data).reshape(-1).view(dtype)

    def read_pixels_as(self, x, y, width, height, format, type):
        """glReadPixels' pixels as an (n, components) numpy array, bottom-up."""
        if format == GL_DEPTH_COMPONENT and type == GL_FLOAT:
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


def _proc_loader():
    """GL function addresses for the context current on this thread, whoever
    made it: EGL's, else GLX's, else WGL's loader."""
    import ctypes.util
    for lib_name, current, getproc in (("EGL", "eglGetCurrentContext", "eglGetProcAddress"),
                                       ("GL", "glXGetCurrentContext", "glXGetProcAddressARB"),
                                       ("opengl32", "wglGetCurrentContext", "wglGetProcAddress")):
        path = ctypes.util.find_library(lib_name)
        if path is None:
            continue
        try:
            lib = ctypes.CDLL(path)
            get_current, load = getattr(lib, current), getattr(lib, getproc)
        except (OSError, AttributeError):
            continue
        get_current.restype = ctypes.c_void_p
        if not get_current():
            continue
        load.restype = ctypes.c_void_p
        load.argtypes = [ctypes.c_char_p]
        return lambda name, load=load: load(name.encode()) or 0
    raise backends.BackendUnavailable(
        "fixedfunc.Context.from_moderngl: no current EGL, GLX or WGL context on this thread; "
        "make the moderngl context's window current first")


class _ExternalBackend(backends.Backend):
    """A moderngl context fixedfunc does not own: it is current when the
    user's code makes it so; fixedfunc never makes it current or destroys it."""

    name = "moderngl"

    def __init__(self, mgl):
        self.mgl = mgl
        self.get_proc_address = _proc_loader()

    def make_current(self):
        backends._switch_to(self)

    def release_current(self):
        pass

    def destroy(self):
        self.mgl = None
        super().destroy()


class EmbeddedContext(Context):
    """fixedfunc inside a moderngl context it does not own (``Context.from_moderngl``).

    fixedfunc draws into its own frame, as every fixedfunc context does (RGBA8
    + depth24/stencil8, stored top row first, so that it renders as Mesa
    does), the size of ``framebuffer`` (default: the context's screen).
    Draw inside ``with ctx:`` blocks: on entry fixedfunc takes the GL state
    over (its frame bound, its clip control, every piece of state it sets);
    on exit it draws what is pending and hands the state back: clip control
    ``GL_LOWER_LEFT`` again and the framebuffer that was bound on entry.
    ``ctx.blit()`` copies the frame onto ``framebuffer`` (or a framebuffer
    given), bottom row first as GL shows it, the way a fixedfunc window
    shows its frame.  ``ctx.mgl`` is the user's context, guarded.
    """

    def __init__(self, mgl_ctx, framebuffer=None, *, samples=0):
        target = framebuffer if framebuffer is not None else mgl_ctx.screen
        if target is None:
            raise ValueError("from_moderngl: this moderngl context has no screen (a "
                             "standalone context): pass framebuffer=, the framebuffer that "
                             "blit() shows the frame on")
        self._ext_mgl, self._target = mgl_ctx, target
        self._handed = []
        width, height = target.size
        previous, previous_current = mgl_ctx.fbo, _current
        super().__init__(width, height, backend=mgl_ctx, samples=samples)
        self._hand_back(previous)
        self._unbind(previous_current)  # (fixedfunc.gl draws here inside `with ctx:` only)

    def _open_backend(self, backend, width, height):
        return _ExternalBackend(backend)

    def _unbind(self, previous):
        global _current
        if previous is not None and not previous._released:
            previous.make_current()
        elif _current is self:
            _current = None
            from . import gl
            gl._bind(None)

    def _taken(self):
        """A scope that takes the GL state unless a `with ctx:` block has it."""
        import contextlib
        return contextlib.nullcontext() if self._handed else self

    def read_pixels(self, *args, **kwargs):
        with self._taken():
            return super().read_pixels(*args, **kwargs)

    def read_array(self):
        with self._taken():
            return super().read_array()

    def __enter__(self):
        previous = self._ext_mgl.fbo
        super().__enter__()
        self._handed.append(previous)
        self._resync()
        return self

    def __exit__(self, *exc):
        if not self._released:
            self.make_current()
            self.renderer.flush()
            self._hand_back(self._handed.pop() if self._handed else None)
        return super().__exit__(*exc)

    def _hand_back(self, fbo):
        """The GL state to its owner: lower-left clip control, its framebuffer."""
        self.raw.glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE)
        self.renderer.modern_state()
        if fbo is not None:
            fbo.use()
        self.renderer.mark_stale()

    def blit(self, framebuffer=None):
        """Copy the frame onto ``framebuffer`` (default: the one given at
        creation), bottom row first, scaled to its size (nearest when equal,
        linear otherwise); the previous framebuffer binding is kept."""
        from .interop import unwrap
        target = unwrap(framebuffer if framebuffer is not None else self._target)
        previous = self._ext_mgl.fbo
        self._show_frame(target.glo, *target.size)
        if self._handed:  # inside `with ctx:`: fixedfunc's bindings again at its next draw
            self.renderer.mark_stale()
            self.fbo.use()
        else:  # the state back to its owner, as it was
            self._hand_back(previous)


def headless(width, height, *, backend="auto", samples=0):
    """A headless fixedfunc context, already current.

    ``backend`` is ``"egl"``, ``"osmesa"`` or ``"auto"`` (EGL, then OSMesa).
    Use it as a context manager to make it current for a block.
    """
    return Context(width, height, backend=backend, samples=samples)
