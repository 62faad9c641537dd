"""A fixedfunc context in a glfw window.

``fixedfunc.window(w, h)`` is a :class:`~fixedfunc.context.Context` like
``headless()``: it draws into the same offscreen RGBA8 + depth24 frame, so
``read_array()``, ``read_image()``, ``save()``, ``mgl`` and ``stats`` give what
a headless context gives for the same calls.  The window shows that frame:
:meth:`Window.swap` blits it to the window's default framebuffer and calls
glfwSwapBuffers, the way a double-buffered GL window shows its back buffer.

The viewport starts at the frame's size, as GL sets it when a context is
first made current to a window, and is the program's after that: a resize
(:meth:`Window.resize`) makes a new frame and leaves the viewport, like every
other piece of GL state, as it was.

Events are glfw's: :meth:`Window.poll_events` / :meth:`Window.wait_events`
process them (for every glfw window of the process, on the main thread), and
callbacks installed with glfw's own functions on :attr:`Window.glfw_window`
receive them.
"""
from .context import Context
from .constants import GL_FRAMEBUFFER


class Window(Context):
    """A fixedfunc context whose frame is shown in a glfw window.

    ``width`` x ``height`` is the frame's size in pixels and the window's
    size in screen coordinates; on a HiDPI screen the window's framebuffer
    (:attr:`framebuffer_size`) can be larger, and :meth:`swap` scales the
    frame to it.
    """

    def __init__(self, width, height, *, title="fixedfunc", samples=0, visible=True,
                 backend="glfw"):
        self._title = str(title)
        self._start_visible = bool(visible)
        super().__init__(width, height, backend=backend, samples=samples)
        # Show the cleared frame once.  Besides showing something defined,
        # this matters on Mesa's software GLX (llvmpipe): it re-reads the
        # window's size only at the first blit after a swap, so a window
        # resized before its first swap() would show its frame cut to the
        # old size.
        self.swap()

    def _open_backend(self, backend, width, height):
        from . import backends
        if backend != "glfw":
            raise ValueError(f"unknown window backend {backend!r}; choose 'glfw' "
                             "(for an offscreen context use fixedfunc.headless)")
        b = backends.create("glfw", width=width, height=height, title=self._title,
                            visible=self._start_visible)
        self._glfw = b._glfw
        return b

    # -- the raw window -------------------------------------------------------
    @property
    def glfw_window(self):
        """The glfw window handle, for glfw's own functions (callbacks...)."""
        self._check_alive()
        return self._backend.window

    # -- showing the frame ------------------------------------------------------
    def swap(self):
        """Show the frame: blit it to the window's back buffer, then swap.

        The frame is drawn over the window's framebuffer from its lower-left
        corner, scaled by framebuffer pixels per window coordinate (1 except
        on HiDPI screens).  Where the window is larger than the frame (it
        was resized and :meth:`resize` was not called), the rest of the
        window's framebuffer is undefined, as in GL.
        """
        win = self.glfw_window
        fw, fh = self._glfw.get_framebuffer_size(win)
        ww, wh = self._glfw.get_window_size(win)
        if fw > 0 and fh > 0 and ww > 0 and wh > 0:
            self._show_frame(0, round(self.width * fw / ww), round(self.height * fh / wh))
            self.raw.glBindFramebuffer(GL_FRAMEBUFFER, self.fbo.glo)
        else:  # (a minimized window shows nothing; pending drawing is drawn all the same)
            self._read_fbo()
        self._glfw.swap_buffers(win)

    def resize(self, width, height):
        """Make the window and the frame ``width`` x ``height``.

        The GL state, viewport included, is kept (a program sets the viewport
        for the new size itself, as on any GL window); the new frame starts
        cleared to 0 (GL leaves it undefined).
        """
        width, height = int(width), int(height)
        if width <= 0 or height <= 0:
            raise ValueError(f"width and height must be positive, not {width}x{height}")
        win = self.glfw_window
        if tuple(self._glfw.get_window_size(win)) != (width, height):
            self._glfw.set_window_size(win, width, height)
        if (width, height) != (self.width, self.height):
            self._resize_frame(width, height)

    @property
    def framebuffer_size(self):
        """The window's framebuffer in pixels: (width, height)."""
        return tuple(self._glfw.get_framebuffer_size(self.glfw_window))

    @property
    def window_size(self):
        """The window's size in screen coordinates: (width, height)."""
        return tuple(self._glfw.get_window_size(self.glfw_window))

    # -- events ---------------------------------------------------------------
    def poll_events(self):
        """Process pending events (of every glfw window) and return."""
        self._check_alive()
        self._glfw.poll_events()

    def wait_events(self, timeout=None):
        """Wait for an event (at most ``timeout`` seconds), then process events."""
        self._check_alive()
        if timeout is None:
            self._glfw.wait_events()
        else:
            self._glfw.wait_events_timeout(float(timeout))

    @property
    def should_close(self):
        """True once the user asked to close the window (or it was set)."""
        return bool(self._glfw.window_should_close(self.glfw_window))

    @should_close.setter
    def should_close(self, value):
        self._glfw.set_window_should_close(self.glfw_window, bool(value))

    # -- window properties ------------------------------------------------------
    @property
    def title(self):
        return self._title

    def set_title(self, title):
        self._title = str(title)
        self._glfw.set_window_title(self.glfw_window, self._title)

    @property
    def visible(self):
        return bool(self._glfw.get_window_attrib(self.glfw_window, self._glfw.VISIBLE))

    @visible.setter
    def visible(self, value):
        (self.show if value else self.hide)()

    def show(self):
        self._glfw.show_window(self.glfw_window)

    def hide(self):
        self._glfw.hide_window(self.glfw_window)

    def __repr__(self):
        state = "released" if self._released else "glfw"
        return f"<fixedfunc.Window {self.width}x{self.height} {state} {self._title!r}>"


def window(width, height, title="fixedfunc", samples=0, visible=True, backend="glfw"):
    """A fixedfunc context in a new glfw window, already current.

    It draws like ``fixedfunc.headless(width, height, samples=samples)``;
    ``swap()`` shows the frame.  Raises :class:`fixedfunc.BackendUnavailable`
    (one line naming the fix) when there is no display or no libglfw.
    """
    return Window(width, height, title=title, samples=samples, visible=visible,
                  backend=backend)
