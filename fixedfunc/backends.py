"""GL backends: a core-profile context moderngl can drive.

Two ways to get one without a display (``fixedfunc.headless``):

* ``egl``: moderngl's standalone EGL context (glcontext), on Mesa this is
  llvmpipe through EGL's device/surfaceless platform.
* ``osmesa``: libOSMesa's OSMesaCreateContextAttribs with a 3.3 core profile;
  moderngl attaches to it through ``moderngl.init_context(loader=...)`` with
  OSMesaGetProcAddress as the loader.

And one with a display (``fixedfunc.window``):

* ``glfw``: a glfw window with a 3.3 core context (GLX on X11, EGL on
  Wayland, NSGL on macOS, WGL on Windows); moderngl attaches to it through
  ``moderngl.init_context`` with glfwGetProcAddress as the loader.

All render into framebuffer objects fixedfunc owns (see context.py), so the
frame never depends on a window-system surface; a window shows it when the
program swaps (window.py).  FIXEDFUNC_EGL_LIBRARY and
FIXEDFUNC_OSMESA_LIBRARY name the libraries to load instead of searching.

Two Mesa contexts from different libraries can share libglapi's dispatch in
one process, so a backend is always made current explicitly, and the one that
was current before is released first (see :func:`_switch_to`).
"""
import atexit
import ctypes
import ctypes.util
import os
import sys

from .constants import GL_RGBA, GL_UNSIGNED_BYTE
from .errors import BackendUnavailable

#: The backends ``fixedfunc.headless`` tries for "auto", in order.
HEADLESS = ("egl", "osmesa")
#: Every backend: the headless ones, then the windowed one.
BACKENDS = HEADLESS + ("glfw",)

_FIX = (
    "On Debian/Ubuntu install the Mesa drivers: "
    "`apt-get install libegl1 libgl1-mesa-dri libosmesa6`."
)

_active = None  # the backend whose context is current on this thread


def _switch_to(backend):
    global _active
    if _active is not None and _active is not backend:
        _active.release_current()
    _active = backend


class Backend:
    name = "?"
    mgl = None

    def get_proc_address(self, name):
        raise NotImplementedError

    def make_current(self):
        raise NotImplementedError

    def release_current(self):
        raise NotImplementedError

    def destroy(self):
        global _active
        if _active is self:
            _active = None


def _load_moderngl():
    try:
        import moderngl
    except ImportError as exc:  # pragma: no cover - a broken install
        raise BackendUnavailable(
            f"moderngl is not importable ({exc}); `pip install moderngl`."
        ) from None
    return moderngl


class EGLBackend(Backend):
    """moderngl.create_standalone_context(backend='egl')."""

    name = "egl"

    def __init__(self):
        moderngl = _load_moderngl()
        from .clibs import find
        libegl = os.environ.get("FIXEDFUNC_EGL_LIBRARY") or find("EGL", "libEGL.so.1")
        if libegl is None:
            raise BackendUnavailable("libEGL.so was not found. " + _FIX)
        try:
            egl = ctypes.CDLL(libegl)
        except OSError as exc:
            raise BackendUnavailable(f"libEGL could not be loaded ({exc}). " + _FIX) from None
        previous = _active
        # A context of another window-system library (glfw's GLX) may be
        # current on this thread: release it before EGL makes its own current.
        _switch_to(None)
        try:
            self.mgl = moderngl.create_standalone_context(
                backend="egl", require=330, libegl=libegl,
                libgl=find("GL", "libGL.so.1"))  # (else glcontext runs find_library)
        except Exception as exc:
            if previous is not None:
                previous.make_current()
            raise BackendUnavailable(
                f"EGL could not create an OpenGL 3.3 core context ({exc}). " + _FIX
            ) from None
        self._getproc = egl.eglGetProcAddress
        self._getproc.restype = ctypes.c_void_p
        self._getproc.argtypes = [ctypes.c_char_p]
        self._egl = egl
        egl.eglGetCurrentContext.restype = ctypes.c_void_p
        egl.eglGetCurrentDisplay.restype = ctypes.c_void_p
        # glcontext made it current; remember its handles to re-enter it.
        self._display = egl.eglGetCurrentDisplay()
        self._context = egl.eglGetCurrentContext()
        egl.eglMakeCurrent.argtypes = [ctypes.c_void_p] * 4
        _switch_to(self)

    def get_proc_address(self, name):
        return self._getproc(name.encode()) or 0

    def make_current(self):
        _switch_to(self)
        if self._egl.eglGetCurrentContext() != self._context:
            if not self._egl.eglMakeCurrent(self._display, None, None, self._context):
                raise BackendUnavailable("eglMakeCurrent failed for a fixedfunc context")

    def release_current(self):
        if self._egl.eglGetCurrentContext() == self._context:
            self._egl.eglMakeCurrent(self._display, None, None, None)

    def destroy(self):
        if self.mgl is not None:
            self.make_current()
            self.mgl.release()
            self.mgl = None
            # glcontext destroys the context but leaves it current, and a
            # context current in EGL makes GLX (a glfw window) fail to make
            # its own current: unbind it.
            if self._egl.eglGetCurrentContext() == self._context:
                if not self._egl.eglMakeCurrent(self._display, None, None, None):
                    self._egl.eglReleaseThread()
        super().destroy()


# OSMesa's attribute names (GL/osmesa.h, where OSMESA_RGBA is GL_RGBA).
OSMESA_FORMAT = 0x22
OSMESA_RGBA = GL_RGBA
OSMESA_DEPTH_BITS = 0x30
OSMESA_STENCIL_BITS = 0x31
OSMESA_PROFILE = 0x33
OSMESA_CORE_PROFILE = 0x34
OSMESA_CONTEXT_MAJOR_VERSION = 0x36
OSMESA_CONTEXT_MINOR_VERSION = 0x37

_osmesa_lib = None


def _load_osmesa():
    global _osmesa_lib
    if _osmesa_lib is not None:
        return _osmesa_lib
    override = os.environ.get("FIXEDFUNC_OSMESA_LIBRARY")
    names = [override] if override else [ctypes.util.find_library("OSMesa"), "libOSMesa.so.8",
                                          "libOSMesa.so.6", "libOSMesa.so"]
    lib = None
    for name in names:
        if not name:
            continue
        try:
            lib = ctypes.CDLL(name)
            break
        except OSError:
            continue
    if lib is None:
        raise BackendUnavailable("libOSMesa was not found. " + _FIX)
    if not hasattr(lib, "OSMesaCreateContextAttribs"):
        raise BackendUnavailable(
            "this libOSMesa has no OSMesaCreateContextAttribs, so it cannot make a core "
            "profile context; install Mesa 12 or newer (`apt-get install libosmesa6`)."
        )
    lib.OSMesaCreateContextAttribs.restype = ctypes.c_void_p
    lib.OSMesaCreateContextAttribs.argtypes = [ctypes.POINTER(ctypes.c_int), ctypes.c_void_p]
    lib.OSMesaMakeCurrent.restype = ctypes.c_ubyte
    lib.OSMesaMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint,
                                      ctypes.c_int, ctypes.c_int]
    lib.OSMesaGetCurrentContext.restype = ctypes.c_void_p
    lib.OSMesaDestroyContext.argtypes = [ctypes.c_void_p]
    lib.OSMesaGetProcAddress.restype = ctypes.c_void_p
    lib.OSMesaGetProcAddress.argtypes = [ctypes.c_char_p]
    _osmesa_lib = lib
    return lib


class _OSMesaLoader:
    """The loader object moderngl.init_context expects."""

    def __init__(self, lib):
        self._lib = lib

    def load_opengl_function(self, name):
        return self._lib.OSMesaGetProcAddress(name.encode()) or 0

    def release(self):
        pass


class OSMesaBackend(Backend):
    name = "osmesa"

    def __init__(self):
        moderngl = _load_moderngl()
        lib = _load_osmesa()
        attrs = (ctypes.c_int * 13)(
            OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
            OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0,
        )
        self._ctx = lib.OSMesaCreateContextAttribs(attrs, None)
        if not self._ctx:
            raise BackendUnavailable(
                "OSMesaCreateContextAttribs could not make a 3.3 core profile context "
                "(a Gallium libOSMesa is needed). " + _FIX
            )
        self._lib = lib
        # OSMesa insists on a colour buffer even though fixedfunc draws into
        # its own framebuffer objects; a 1x1 one is enough.
        self._buffer = (ctypes.c_ubyte * 4)()
        self.make_current()
        moderngl.init_context(loader=_OSMesaLoader(lib))
        self.mgl = moderngl.get_context()
        self._getproc = lib.OSMesaGetProcAddress

    def get_proc_address(self, name):
        return self._getproc(name.encode()) or 0

    def make_current(self):
        _switch_to(self)
        if self._lib.OSMesaGetCurrentContext() != self._ctx:
            if not self._lib.OSMesaMakeCurrent(self._ctx, self._buffer, GL_UNSIGNED_BYTE, 1, 1):
                raise BackendUnavailable("OSMesaMakeCurrent failed for a fixedfunc context")

    def release_current(self):
        if self._lib.OSMesaGetCurrentContext() == self._ctx:
            self._lib.OSMesaMakeCurrent(None, None, GL_UNSIGNED_BYTE, 0, 0)

    def destroy(self):
        if self._ctx:
            self.make_current()
            if self.mgl is not None:
                self.mgl.release()
                self.mgl = None
            self.release_current()
            self._lib.OSMesaDestroyContext(self._ctx)
            self._ctx = None
        super().destroy()


# -- glfw: a window ------------------------------------------------------------
_NO_DISPLAY = (
    "fixedfunc.window() needs a display and {why}; draw offscreen with "
    "fixedfunc.headless(width, height) instead, or run the program under a virtual "
    "X server: `xvfb-run python3 program.py`."
)
_glfw_ready = False


def _load_glfw():
    """The glfw module, or BackendUnavailable naming the fix."""
    try:
        import glfw
    except ModuleNotFoundError as exc:
        if exc.name != "glfw":
            raise
        raise BackendUnavailable(
            "the glfw package is not installed: `pip install glfw` (its wheels bundle "
            "libglfw)."
        ) from None
    except ImportError as exc:  # pyglfw found no libglfw
        raise BackendUnavailable(
            f"libglfw could not be loaded ({exc}): `pip install --force-reinstall glfw` "
            "(its wheels bundle libglfw), or `apt-get install libglfw3`, or set "
            "PYGLFW_LIBRARY to the library's path."
        ) from None
    return glfw


def _glfw_call(glfw, fn, *args):
    """``fn(*args)`` with glfw's error warnings held back: (result, last error)."""
    glfw.get_error()  # forget older errors
    saved = glfw.ERROR_REPORTING
    glfw.ERROR_REPORTING = "ignore"
    try:
        result = fn(*args)
    finally:
        glfw.ERROR_REPORTING = saved
    code, description = glfw.get_error()
    if isinstance(description, bytes):
        description = description.decode(errors="replace")
    return result, (description if code else None)


def _no_display_reason():
    """Why there is no display, on systems where one is named by the environment."""
    if sys.platform in ("darwin", "win32", "cygwin"):
        return None
    if os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"):
        return None
    return "there is none ($DISPLAY and $WAYLAND_DISPLAY are unset)"


def _init_glfw():
    """Load and initialize glfw once; BackendUnavailable with one line if it cannot."""
    global _glfw_ready
    glfw = _load_glfw()
    if _glfw_ready:
        return glfw
    why = _no_display_reason()
    if why:
        raise BackendUnavailable(_NO_DISPLAY.format(why=why))
    ok, error = _glfw_call(glfw, glfw.init)
    if not ok:
        display = os.environ.get("WAYLAND_DISPLAY") or os.environ.get("DISPLAY") or ""
        error = error or "glfwInit failed"
        if display and display not in error:
            error += f"; display {display}"
        raise BackendUnavailable(_NO_DISPLAY.format(why=f"glfw could not open one ({error})"))
    _glfw_ready = True
    atexit.register(_terminate_glfw)
    return glfw


def _terminate_glfw():
    global _glfw_ready
    if _glfw_ready:
        import glfw
        glfw.terminate()
        _glfw_ready = False


def _window_address(window):
    return ctypes.cast(window, ctypes.c_void_p).value if window else None


class _GLFWLoader:
    """The loader object moderngl.init_context expects."""

    def __init__(self, glfw):
        self._glfw = glfw

    def load_opengl_function(self, name):
        return self._glfw.get_proc_address(name) or 0

    def release(self):
        pass


class GLFWBackend(Backend):
    """A glfw window with an OpenGL 3.3 core context.

    The window's default framebuffer only shows frames (see window.py); the
    context draws into fixedfunc's framebuffer objects like the others.
    """

    name = "glfw"

    def __init__(self, width=64, height=64, title="fixedfunc", visible=False):
        moderngl = _load_moderngl()
        glfw = _init_glfw()
        self._glfw = glfw
        self.window = None
        previous = _active
        # glfwCreateWindow makes the new context current for a moment and
        # then restores glfw's previous one: release any other first.
        _switch_to(None)
        try:
            glfw.default_window_hints()
            for hint, value in (
                    (glfw.CONTEXT_VERSION_MAJOR, 3), (glfw.CONTEXT_VERSION_MINOR, 3),
                    (glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE),
                    (glfw.OPENGL_FORWARD_COMPAT, True),
                    # fixedfunc's framebuffer holds depth and samples; the
                    # window's only receives finished frames.
                    (glfw.DEPTH_BITS, 0), (glfw.STENCIL_BITS, 0), (glfw.SAMPLES, 0),
                    (glfw.DOUBLEBUFFER, True), (glfw.VISIBLE, bool(visible))):
                glfw.window_hint(hint, value)
            window, error = _glfw_call(glfw, glfw.create_window, int(width), int(height),
                                       str(title), None, None)
            glfw.default_window_hints()
            if not window:
                raise BackendUnavailable(
                    f"glfw could not open a window with an OpenGL 3.3 core context "
                    f"({error or 'glfwCreateWindow failed'}); draw offscreen with "
                    "fixedfunc.headless(width, height) instead.")
            self.window = window
            self._address = _window_address(window)
            self.make_current()
            try:
                moderngl.init_context(loader=_GLFWLoader(glfw))
                self.mgl = moderngl.get_context()
            except Exception as exc:
                self.destroy()
                raise BackendUnavailable(
                    f"moderngl could not use the glfw window's context ({exc})") from None
        except BaseException:
            if previous is not None and previous is not self:
                previous.make_current()
            raise

    def get_proc_address(self, name):
        return self._glfw.get_proc_address(name) or 0

    def _is_current(self):
        return _window_address(self._glfw.get_current_context()) == self._address

    def make_current(self):
        _switch_to(self)
        if not self._is_current():
            self._glfw.make_context_current(self.window)

    def release_current(self):
        if self.window is not None and self._is_current():
            self._glfw.make_context_current(None)

    def destroy(self):
        if self.window is not None:
            self.make_current()
            if self.mgl is not None:
                self.mgl.release()
                self.mgl = None
            self.release_current()
            self._glfw.destroy_window(self.window)
            self.window = None
        super().destroy()


_FACTORIES = {"egl": EGLBackend, "osmesa": OSMesaBackend, "glfw": GLFWBackend}


def create(backend="auto", **options):
    """Start a backend by name, or the first headless one that works for ``"auto"``.

    ``options`` go to the backend (the glfw window's size, title, visibility).
    """
    if backend == "auto":
        failures = []
        for name in HEADLESS:
            try:
                return _FACTORIES[name]()
            except BackendUnavailable as exc:
                failures.append(f"  {name}: {exc}")
        raise BackendUnavailable(
            "no headless OpenGL backend could start:\n" + "\n".join(failures)
        )
    try:
        factory = _FACTORIES[backend]
    except KeyError:
        raise ValueError(f"unknown backend {backend!r}; choose one of {('auto',) + BACKENDS}") from None
    return factory(**options)


def available():
    """Names of the backends that start on this machine (each is tried; glfw
    with a hidden window)."""
    names = []
    for name in BACKENDS:
        try:
            b = _FACTORIES[name]()
        except BackendUnavailable:
            continue
        b.destroy()
        names.append(name)
    return names
