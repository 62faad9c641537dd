"""GLUT as freeglut 3 gives it to PyOpenGL, on fixedfunc contexts.

``from fixedfunc.glut import *`` gives ``OpenGL.GLUT``'s names: the same
functions with the same arguments and return values, the same constants
(PyOpenGL's values, which are freeglut_std.h's and freeglut_ext.h's except
for a few PyOpenGL got wrong and programs see as PyOpenGL has them), and
callbacks called with the arguments PyOpenGL's GLUT passes (keyboard gets a
one-byte ``bytes`` and x, y; special an int key; mouse button, state, x,
y; the wheel wheel, direction, x, y).

Two ways to run, picked by :func:`configure` (``fixedfunc run`` sets it):

* **In a window** (``fixedfunc.window``, glfw): events come from glfw and are
  mapped to GLUT's codes; menus are popups fixedfunc draws itself, laid out
  and colored as freeglut draws its own.
* **Headless** (``fixedfunc.headless``, one context per GLUT window,
  subwindows too): glutMainLoop calls reshape, then display; between frames
  it runs the timer and idle callbacks on a virtual clock, so a run is
  reproducible: GLUT_ELAPSED_TIME starts at 0 and advances by a fixed frame
  time (1000/60 ms) each loop iteration while something is animating, and
  jumps to the next timer when only timers are left.  A run ends after its
  frame limit (``configure(frames=N)``; a frame is a glutSwapBuffers of a
  top-level window, or a display callback of a single-buffered one), or as
  soon as nothing can change any more (no idle callback, no timer, no
  redisplay posted).  The end of a run is handled like the user closing the
  window: the close callback runs, then GLUT_ACTION_ON_WINDOW_CLOSE applies
  (freeglut's default, GLUT_ACTION_EXIT, exits with status 0).

The loop follows freeglut's fg_main.c: each glutMainLoopEvent processes
events, fires the due timers (in due order, those due when it started),
then reshapes and redisplays the windows that need it (parents before
children); glutMainLoop runs the idle callback after each.

The objects (glutSolid*/glutWire*) and fonts (glutBitmap*/glutStroke*)
live in glut_shapes.py and glut_fonts.py and are re-exported here.
"""
import os
import sys
import time

from .constants import GLenum as _Enum

# -- constants ------------------------------------------------------------------
# OpenGL.GLUT's GLUT_* integer constants (PyOpenGL 3.1/4.0, from
# freeglut_std.h and freeglut_ext.h of freeglut 3), plus the freeglut_ext.h
# ones PyOpenGL leaves out.  Where PyOpenGL's value differs from the header
# (GLUT_KEY_NUM_LOCK, _BEGIN, _DELETE are 6 there, GLUT_DIRECT_RENDERING and
# GLUT_FULL_SCREEN 1) programs see PyOpenGL's value, as they would under
# PyOpenGL; the events fixedfunc delivers carry freeglut's codes.
_TABLE = """
3_2_CORE_PROFILE=2048 ACCUM=4 ACTION_CONTINUE_EXECUTION=2 ACTION_EXIT=0
ACTION_GLUTMAINLOOP_RETURNS=1 ACTION_ON_WINDOW_CLOSE=505 ACTIVE_ALT=4 ACTIVE_CTRL=2
ACTIVE_SHIFT=1 ACTIVE_SUPER=8 ALLOW_DIRECT_CONTEXT=1 ALLOW_NEGATIVE_WINDOW_POSITION=519
ALPHA=8 API_VERSION=4 APPSTATUS_PAUSE=1 APPSTATUS_RESUME=2 AUX=4096 AUX1=4096 AUX2=8192
AUX3=16384 AUX4=32768 BLUE=2 BORDERLESS=2048 CAPTIONLESS=1024 COMPATIBILITY_PROFILE=2
CORE_PROFILE=1 CREATE_NEW_CONTEXT=0 CURSOR_BOTTOM_LEFT_CORNER=19
CURSOR_BOTTOM_RIGHT_CORNER=18 CURSOR_BOTTOM_SIDE=13 CURSOR_CROSSHAIR=9 CURSOR_CYCLE=5
CURSOR_DESTROY=3 CURSOR_FULL_CROSSHAIR=102 CURSOR_HELP=4 CURSOR_INFO=2 CURSOR_INHERIT=100
CURSOR_LEFT_ARROW=1 CURSOR_LEFT_RIGHT=11 CURSOR_LEFT_SIDE=14 CURSOR_NONE=101
CURSOR_RIGHT_ARROW=0 CURSOR_RIGHT_SIDE=15 CURSOR_SPRAY=6 CURSOR_TEXT=8
CURSOR_TOP_LEFT_CORNER=16 CURSOR_TOP_RIGHT_CORNER=17 CURSOR_TOP_SIDE=12 CURSOR_UP_DOWN=10
CURSOR_WAIT=7 DEBUG=1 DEPTH=16 DEVICE_IGNORE_KEY_REPEAT=610 DEVICE_KEY_REPEAT=611
DIRECT_RENDERING=1 DISPLAY_MODE_POSSIBLE=400 DOUBLE=2 DOWN=0 ELAPSED_TIME=700 ENTERED=1
FORCE_DIRECT_CONTEXT=3 FORCE_INDIRECT_CONTEXT=0 FORWARD_COMPATIBLE=2 FULLY_COVERED=3
FULLY_RETAINED=1 FULL_SCREEN=1 GAME_MODE_ACTIVE=0 GAME_MODE_DISPLAY_CHANGED=6
GAME_MODE_HEIGHT=3 GAME_MODE_PIXEL_DEPTH=4 GAME_MODE_POSSIBLE=1 GAME_MODE_REFRESH_RATE=5
GAME_MODE_WIDTH=2 GEOMETRY_VISUALIZE_NORMALS=517 GREEN=1 HAS_DIAL_AND_BUTTON_BOX=603
HAS_JOYSTICK=612 HAS_KEYBOARD=600 HAS_MOUSE=601 HAS_MULTI=1 HAS_OVERLAY=802
HAS_SPACEBALL=602 HAS_TABLET=604 HIDDEN=0 INDEX=1 INIT_DISPLAY_MODE=504 INIT_FLAGS=514
INIT_MAJOR_VERSION=512 INIT_MINOR_VERSION=513 INIT_PROFILE=515 INIT_STATE=124
INIT_WINDOW_HEIGHT=503 INIT_WINDOW_WIDTH=502 INIT_WINDOW_X=500 INIT_WINDOW_Y=501
JOYSTICK_AXES=615 JOYSTICK_BUTTONS=614 JOYSTICK_BUTTON_A=1 JOYSTICK_BUTTON_B=2
JOYSTICK_BUTTON_C=4 JOYSTICK_BUTTON_D=8 JOYSTICK_POLL_RATE=616 KEY_ALT_L=116 KEY_ALT_R=117
KEY_BEGIN=6 KEY_CTRL_L=114 KEY_CTRL_R=115 KEY_DELETE=6 KEY_DOWN=103 KEY_END=107 KEY_F1=1
KEY_F10=10 KEY_F11=11 KEY_F12=12 KEY_F2=2 KEY_F3=3 KEY_F4=4 KEY_F5=5 KEY_F6=6 KEY_F7=7
KEY_F8=8 KEY_F9=9 KEY_HOME=106 KEY_INSERT=108 KEY_LEFT=100 KEY_NUM_LOCK=6
KEY_PAGE_DOWN=105 KEY_PAGE_UP=104 KEY_REPEAT_DEFAULT=2 KEY_REPEAT_OFF=0 KEY_REPEAT_ON=1
KEY_RIGHT=102 KEY_SHIFT_L=112 KEY_SHIFT_R=113 KEY_SUPER_L=118 KEY_SUPER_R=119 KEY_UP=101
LAYER_IN_USE=801 LEFT=0 LEFT_BUTTON=0 LUMINANCE=512 MENU_IN_USE=1 MENU_NOT_IN_USE=0
MENU_NUM_ITEMS=300 MIDDLE_BUTTON=1 MULTISAMPLE=128 NORMAL=0 NORMAL_DAMAGED=804
NOT_VISIBLE=0 NO_RECOVERY=1024 NUM_BUTTON_BOX_BUTTONS=607 NUM_DIALS=608
NUM_MOUSE_BUTTONS=605 NUM_SPACEBALL_BUTTONS=606 NUM_TABLET_BUTTONS=609 OVERLAY=1
OVERLAY_DAMAGED=805 OVERLAY_POSSIBLE=800 OWNS_JOYSTICK=613 PARTIALLY_RETAINED=2 RED=0
RENDERING_CONTEXT=509 RGB=0 RGBA=0 RIGHT_BUTTON=2 SCREEN_HEIGHT=201 SCREEN_HEIGHT_MM=203
SCREEN_WIDTH=200 SCREEN_WIDTH_MM=202 SINGLE=0 SKIP_STALE_MOTION_EVENTS=516
SPACEBALL_BUTTON_A=1 SPACEBALL_BUTTON_B=2 SPACEBALL_BUTTON_C=4 SPACEBALL_BUTTON_D=8
SPACEBALL_BUTTON_E=16 SRGB=4096 STENCIL=32 STEREO=256 STROKE_FONT_DRAW_JOIN_DOTS=518
TRANSPARENT_INDEX=803 TRY_DIRECT_CONTEXT=2 UP=1 USE_CURRENT_CONTEXT=1 VERSION=508
VIDEO_RESIZE_HEIGHT=909 VIDEO_RESIZE_HEIGHT_DELTA=905 VIDEO_RESIZE_IN_USE=901
VIDEO_RESIZE_POSSIBLE=900 VIDEO_RESIZE_WIDTH=908 VIDEO_RESIZE_WIDTH_DELTA=904
VIDEO_RESIZE_X=906 VIDEO_RESIZE_X_DELTA=902 VIDEO_RESIZE_Y=907 VIDEO_RESIZE_Y_DELTA=903
VISIBLE=1 WINDOW_ACCUM_ALPHA_SIZE=114 WINDOW_ACCUM_BLUE_SIZE=113
WINDOW_ACCUM_GREEN_SIZE=112 WINDOW_ACCUM_RED_SIZE=111 WINDOW_ALPHA_SIZE=110
WINDOW_BLUE_SIZE=109 WINDOW_BORDER_HEIGHT=507 WINDOW_BORDER_WIDTH=506
WINDOW_BUFFER_SIZE=104 WINDOW_COLORMAP_SIZE=119 WINDOW_CURSOR=122 WINDOW_DEPTH_SIZE=106
WINDOW_DOUBLEBUFFER=115 WINDOW_FORMAT_ID=123 WINDOW_GREEN_SIZE=108
WINDOW_HEADER_HEIGHT=507 WINDOW_HEIGHT=103 WINDOW_NUM_CHILDREN=118 WINDOW_NUM_SAMPLES=120
WINDOW_PARENT=117 WINDOW_RED_SIZE=107 WINDOW_RGBA=116 WINDOW_SRGB=125
WINDOW_STENCIL_SIZE=105 WINDOW_STEREO=121 WINDOW_WIDTH=102 WINDOW_X=100 WINDOW_Y=101
XLIB_IMPLEMENTATION=13
"""
_CONSTANTS = {}
for _tok in _TABLE.split():
    _n, _v = _tok.split("=")
    _CONSTANTS["GLUT_" + _n] = _Enum("GLUT_" + _n, int(_v))
globals().update(_CONSTANTS)
del _tok, _n, _v

# freeglut's own codes where PyOpenGL's constants differ (freeglut_ext.h).
_KEY_NUM_LOCK, _KEY_BEGIN, _KEY_DELETE = 0x006D, 0x006E, 0x006F
_Q_DIRECT_RENDERING, _Q_FULL_SCREEN = 0x01FE, 0x01FF
_GLUT_INIT_PROFILE = 0x0203
_GLUT_MULTISAMPLE_OPTION = 0x0080  # glutSetOption(GLUT_MULTISAMPLE, n)

#: The virtual clock's step per loop iteration in headless runs (60 Hz).
FRAME_MS = 1000.0 / 60.0
#: What a headless run reports as the screen (glutGet(GLUT_SCREEN_WIDTH)...).
HEADLESS_SCREEN = (1920, 1080)
_MM_PER_PIXEL = 25.4 / 96.0
#: freeglut 3.4.0's glutGet(GLUT_VERSION).
_VERSION = 30400


# -- configuration: window or headless, frame limit, frame capture ----------------
class _Config:
    def __init__(self):
        self.mode = "auto"      # "auto" (a window when a display is there), "window", "headless"
        self.frames = None      # frame limit; None: 1 headless, none in a window
        self.size = None        # (w, h) instead of glutInitWindowSize / -geometry
        self.backend = "auto"   # headless backend
        self.on_frame = None    # on_frame(index, rgba) at every frame
        self.frame_ms = FRAME_MS
        self.max_idle_iterations = 100000


_config = _Config()
_UNSET = object()


def configure(*, mode=None, frames=_UNSET, size=_UNSET, backend=None, on_frame=_UNSET,
              frame_ms=None):
    """How GLUT windows are made and how long a run lasts (not a GLUT call).

    ``mode``: ``"window"`` (fixedfunc.window, glfw), ``"headless"`` or
    ``"auto"`` (a window when $DISPLAY or $WAYLAND_DISPLAY is set).
    ``frames``: the run ends after this many frames (None: 1 headless, no
    limit in a window).  ``size``: (w, h) for the first window instead of
    the program's glutInitWindowSize.  ``on_frame(index, rgba)`` is called
    with every frame as a (h, w, 4) uint8 array, top row first, subwindows
    composited over their parent.
    """
    if mode is not None:
        if mode not in ("auto", "window", "headless"):
            raise ValueError(f"mode must be 'auto', 'window' or 'headless', not {mode!r}")
        _config.mode = mode
    if frames is not _UNSET:
        if frames is not None and int(frames) < 1:
            raise ValueError("frames must be 1 or more")
        _config.frames = None if frames is None else int(frames)
    if size is not _UNSET:
        _config.size = None if size is None else (int(size[0]), int(size[1]))
    if backend is not None:
        _config.backend = backend
    if on_frame is not _UNSET:
        _config.on_frame = on_frame
    if frame_ms is not None:
        _config.frame_ms = float(frame_ms)


def _display_present():
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


# -- freeglut's state -------------------------------------------------------------------
class _Window:
    def __init__(self, wid, parent, x, y, width, height, mode, title):
        self.id, self.parent, self.children = wid, parent, []
        self.x, self.y, self.width, self.height = x, y, width, height
        self.mode, self.title = mode, title
        self.cb = {}
        self.work = {"init", "display"}
        self.visible = True
        self.destroyed = False
        self.menus = {}  # mouse button -> menu id
        self.cursor = GLUT_CURSOR_INHERIT
        self.fullscreen = False
        self.ignore_repeat = False
        self.data = None
        self.ctx = None
        self.glfw = None  # the raw glfw window, in a window
        self.image = None  # the last frame it showed (subwindows)
        self.swapped = False
        self.buttons = set()
        self.mouse = (0, 0)
        self.keys = {}  # glfw key -> the bytes delivered at its press
        self.visualize_normals = False  # GLUT_GEOMETRY_VISUALIZE_NORMALS, per window


class _Menu:
    def __init__(self, mid, callback):
        self.id, self.callback = mid, callback
        self.entries = []  # [label bytes, value or submenu id, is submenu]
        self.data = None


class _State:
    def __init__(self):
        self.initialized = False
        self.program = ""
        self.display_mode = GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH
        self.init_size = (300, 300)
        self.init_pos = (-1, -1)
        self.windows = {}
        self.top = []  # top-level windows in creation order
        self.current = None
        self.next_window = 1
        self.menus = {}
        self.current_menu = None
        self.next_menu = 1
        self.idle = None
        self.timers = []  # [due ms, sequence, function, value], sorted
        self.timer_seq = 0
        self.t = 0.0
        self.t0 = time.monotonic()
        self.ticked = False
        self.headless = True
        self.action = GLUT_ACTION_EXIT
        self.options = {}
        self.modifiers = None  # None outside input callbacks
        self.in_loop = 0
        self.leave = False
        self.frames = 0
        self.finishing = False
        self.idle_iterations = 0
        self.key_repeat = GLUT_KEY_REPEAT_ON
        self.popup = None  # the open menu in a window
        self.menu_status = None  # glutMenuStatusFunc / glutMenuStateFunc
        self.menu_state = None
        self.first_size_used = False
        self.callback_error = None  # raised in a glfw callback, re-raised after the poll
        self.error_func = None  # glutInitErrorFunc, kept across fgDeinitialize as freeglut does
        self.warning_func = None  # glutInitWarningFunc


_st = _State()
_pyopengl_initialized = False  # PyOpenGL's own glutInit guard


def _reset():
    """Forget every window, menu and timer and the PyOpenGL glutInit guard
    (for tests: a fresh GLUT as if the process had just started)."""
    global _st, _pyopengl_initialized
    _deinitialize()
    _st = _State()
    _pyopengl_initialized = False


class _RunOver(SystemExit):
    """Unwinds a callback that keeps swapping past the frame limit."""

    def __init__(self):
        super().__init__(0)


# -- freeglut's messages ------------------------------------------------------------------
# fgError and fgWarning (fg_main.c) take a printf format and its arguments;
# a handler set with glutInitErrorFunc / glutInitWarningFunc gets them as
# (fmt, ap), ``fmt`` the format as bytes and ``ap`` the arguments as a tuple
# (str ones as bytes), so that ``fmt % ap`` is the message, as
# ``vprintf(fmt, ap)`` is in C.  Without a handler the message goes to
# stderr, "freeglut (argv[0]): " in front while glutInit's program name is
# set; fgError then deinitializes and exits with status 1.
def _c_args(args):
    """The arguments as C's varargs carry them: strings as bytes."""
    return tuple(a.encode("latin-1", "replace") if isinstance(a, str) else a for a in args)


def _message(fmt, args):
    prog = f"({_st.program}): " if _st.program else ""
    if args:
        fmt = fmt % tuple(a.decode("latin-1") if isinstance(a, bytes) else a for a in args)
    return f"freeglut {prog}{fmt}"


def _warning(fmt, *args):
    """fgWarning."""
    if _st.warning_func is not None:
        _st.warning_func(fmt.encode("latin-1", "replace"), _c_args(args))
        return
    print(_message(fmt, args), file=sys.stderr)


def _error(fmt, *args):
    """fgError: the message, then exit(1); with glutInitErrorFunc's handler,
    only the handler, and the caller goes on as freeglut's does (where
    freeglut would then use a window or menu that is not there, the Python
    error met there ends the call)."""
    if _st.error_func is not None:
        _st.error_func(fmt.encode("latin-1", "replace"), _c_args(args))
        return
    message = _message(fmt, args)
    if _st.initialized:
        _deinitialize()
    raise SystemExit(message)


def glutInitErrorFunc(callback):
    """freeglut 3's glutInitErrorFunc (PyOpenGL 4.0 does not wrap it): from
    now on fgError calls ``callback(fmt, ap)`` (see above) in place of
    printing and exiting; None restores freeglut's own."""
    _st.error_func = _handler(callback, "glutInitErrorFunc")


def glutInitWarningFunc(callback):
    """freeglut 3's glutInitWarningFunc: fgWarning calls ``callback(fmt,
    ap)`` in place of printing; None restores freeglut's own."""
    _st.warning_func = _handler(callback, "glutInitWarningFunc")


def _handler(callback, name):
    if callback is None or callback == 0:
        return None
    if not callable(callback):
        raise TypeError(f"{name}: the handler must be callable or None, not "
                        f"{type(callback).__name__}")
    return callback


def _need_init(name):
    if not _st.initialized:
        _error(" ERROR:  Function <%s> called without first calling 'glutInit'.", name)


def _need_window(name):
    _need_init(name)
    win = _st.current
    if win is None or win.destroyed:
        _error(" ERROR:  Function <%s> called with no current window defined.", name)
    return win


def _text(value):
    """A label or title as PyOpenGL's STRING passes it (str is UTF-8)."""
    if isinstance(value, str):
        return value.encode("utf-8")
    return bytes(value)


def _as_8_bit(value):
    return value if isinstance(value, bytes) else str(value).encode("latin-1")


# -- initialization ----------------------------------------------------------------------
def glutInit(*args):
    """Initialise GLUT; returns the arguments left once GLUT took its own
    (``-display``, ``-geometry WxH+X+Y``, ``-direct``, ``-indirect``,
    ``-iconic``, ``-gldebug``, ``-sync``), as bytes, like PyOpenGL's glutInit
    (``[b'foo']`` when called with nothing).  A second call returns its
    arguments unchanged, as PyOpenGL's does."""
    global _pyopengl_initialized
    if _pyopengl_initialized:
        return args
    _pyopengl_initialized = True
    if args:
        arg, rest = args[0], args[1:]
        if isinstance(arg, int):
            if arg != len(rest):
                raise ValueError(f"Specified count of {arg} does not match length "
                                 f"({len(rest)}) of argument list {rest}")
            argv = list(rest)
        elif isinstance(arg, (bytes, str)):
            argv = list(args)
        else:
            argv = list(arg)
    else:
        argv = []
    argv = [_as_8_bit(a) for a in argv]
    if not argv:
        argv = [b"foo"]
    return _initialize(argv)


def _initialize(argv):
    if _st.initialized:
        _error("illegal glutInit() reinitialization attempt")
    _st.program = argv[0].decode("latin-1", "replace")
    for part in (p for p in _PARTS if hasattr(p, "_program_name")):
        part._program_name = _st.program
    kept = [argv[0]]
    i = 1
    while i < len(argv):
        a = argv[i]
        if a in (b"-display", b"-geometry") and i + 1 < len(argv):
            if a == b"-geometry":
                _parse_geometry(argv[i + 1].decode("latin-1"))
            i += 2
            continue
        if a in (b"-direct", b"-indirect", b"-iconic", b"-gldebug", b"-sync"):
            i += 1
            continue
        kept.append(a)
        i += 1
    mode = _config.mode
    if mode == "auto":
        mode = "window" if _display_present() else "headless"
    _st.headless = mode == "headless"
    _st.t = 0.0
    _st.t0 = time.monotonic()
    _st.initialized = True
    return kept


def _parse_geometry(spec):
    import re
    m = re.fullmatch(r"=?(?:(\d+)x(\d+))?(?:([+-]\d+)([+-]\d+))?", spec)
    if not m:
        return
    if m.group(1):
        _st.init_size = (int(m.group(1)), int(m.group(2)))
    if m.group(3):
        _st.init_pos = (int(m.group(3)), int(m.group(4)))


def glutInitDisplayMode(mode):
    _st.display_mode = int(mode)


def glutInitDisplayString(displayMode):
    """Parsed for the buffers it asks for (rgba, double, depth, samples)."""
    words = _text(displayMode).decode("latin-1").split()
    mode = 0
    for w in words:
        name = w.split("=")[0].split("<")[0].split(">")[0].split("~")[0]
        mode |= {"double": GLUT_DOUBLE, "depth": GLUT_DEPTH, "stencil": GLUT_STENCIL,
                 "alpha": GLUT_ALPHA, "samples": GLUT_MULTISAMPLE, "acc": GLUT_ACCUM,
                 "acca": GLUT_ACCUM, "stereo": GLUT_STEREO}.get(name, 0)
    _st.display_mode = mode


def glutInitWindowSize(width, height):
    _st.init_size = (int(width), int(height))


def glutInitWindowPosition(x, y):
    _st.init_pos = (int(x), int(y))


def glutInitContextVersion(majorVersion, minorVersion):
    _st.options[GLUT_INIT_MAJOR_VERSION] = int(majorVersion)
    _st.options[GLUT_INIT_MINOR_VERSION] = int(minorVersion)


def glutInitContextFlags(flags):
    _st.options[GLUT_INIT_FLAGS] = int(flags)


def glutInitContextProfile(profile):
    _st.options[_GLUT_INIT_PROFILE] = int(profile)


# -- windows ------------------------------------------------------------------------------
def _samples(mode):
    return _st.options.get(_GLUT_MULTISAMPLE_OPTION, 4) if mode & GLUT_MULTISAMPLE else 0


def _configure_accum(ctx, accum):
    from .pixelrect import configure_window  # (the accumulation buffer, sRGB as on GLX)
    configure_window(ctx, accum)


def _make_context(win, title, parent):
    import fixedfunc
    from .fragment import configure_window
    samples = _samples(win.mode)
    if _st.headless or parent is not None:
        win.ctx = fixedfunc.headless(win.width, win.height, backend=_config.backend,
                                     samples=samples)
        configure_window(win.ctx, win.mode & GLUT_DOUBLE, win.mode & GLUT_STENCIL)
        _configure_accum(win.ctx, win.mode & GLUT_ACCUM)
        return
    from .window import window
    win.ctx = window(win.width, win.height, title=title.decode("utf-8", "replace"),
                     samples=samples)
    configure_window(win.ctx, win.mode & GLUT_DOUBLE, win.mode & GLUT_STENCIL)
    _configure_accum(win.ctx, win.mode & GLUT_ACCUM)
    win.glfw = win.ctx.glfw_window
    _install_glfw_callbacks(win)
    if win.x >= 0 and win.y >= 0:
        win.ctx._glfw.set_window_pos(win.glfw, win.x, win.y)


def _new_window(parent, x, y, width, height, title):
    wid = _st.next_window
    _st.next_window += 1
    win = _Window(wid, parent, x, y, width, height, _st.display_mode, title)
    _make_context(win, title, parent)
    _st.windows[wid] = win
    if parent is None:
        _st.top.append(win)
    else:
        parent.children.append(win)
    _set_current(win)
    return win


def glutCreateWindow(title):
    """A top-level window, current from now on; returns its id (1, 2...)."""
    _need_init("glutCreateWindow")
    w, h = _st.init_size
    if _config.size is not None and not _st.first_size_used:
        w, h = _config.size
    _st.first_size_used = True
    x, y = _st.init_pos
    return _new_window(None, x, y, w, h, _text(title)).id


def glutCreateSubWindow(win, x, y, width, height):
    """A child of window ``win`` at (x, y) from its top-left corner."""
    _need_init("glutCreateSubWindow")
    parent = _st.windows.get(int(win))
    if parent is None or parent.destroyed:
        _error(" ERROR:  Function <%s> called with invalid window %d.",
               "glutCreateSubWindow", int(win))
    x, y, width, height = int(x), int(y), int(width), int(height)
    # freeglut: negative positions and sizes are relative to the parent's size.
    if x < 0:
        x = parent.width + x
        if width >= 0:
            x -= width
    if y < 0:
        y = parent.height + y
        if height >= 0:
            y -= height
    if width < 0:
        width = parent.width - x + width
    if height < 0:
        height = parent.height - y + height
    width, height = max(width, 1), max(height, 1)
    return _new_window(parent, x, y, width, height, b"").id


def _set_current(win):
    _st.current = win
    if win is not None and win.ctx is not None and not win.destroyed:
        win.ctx.make_current()


def _descendants(win):
    for child in win.children:
        yield from _descendants(child)
        yield child


def glutDestroyWindow(window):
    _need_init("glutDestroyWindow")
    win = _st.windows.get(int(window))
    if win is None or win.destroyed:
        return
    _destroy(win)


def _destroy(win):
    for w in [*_descendants(win), win]:
        cb = w.cb.pop("Close", None)
        if cb is not None and _st.initialized and not w.destroyed:
            previous = _st.current
            _set_current(w)
            cb()
            if previous is not None and previous is not w and not previous.destroyed:
                _set_current(previous)
        w.destroyed = True
        _st.windows.pop(w.id, None)
        if w in _st.top:
            _st.top.remove(w)
        if w.parent is not None and w in w.parent.children:
            w.parent.children.remove(w)
        if _st.popup is not None and _st.popup["window"] is w:
            _st.popup = None
        if _st.current is w:
            _st.current = None
        if w.ctx is not None:
            w.ctx.release()
            w.ctx = None


def glutSetWindow(win):
    _need_init("glutSetWindow")
    w = _st.windows.get(int(win))
    if w is None or w.destroyed:
        _warning("glutSetWindow(): window ID %d not found!", int(win))
        return
    _set_current(w)


def glutGetWindow():
    if not _st.initialized or _st.current is None or _st.current.destroyed:
        return 0
    return _st.current.id


def glutSetWindowTitle(title):
    win = _need_window("glutSetWindowTitle")
    win.title = _text(title)
    if win.glfw is not None:
        win.ctx.set_title(win.title.decode("utf-8", "replace"))


def glutSetIconTitle(title):
    _need_window("glutSetIconTitle")


def glutReshapeWindow(width, height):
    win = _need_window("glutReshapeWindow")
    width, height = max(int(width), 1), max(int(height), 1)
    win.pending_size = (width, height)
    win.work.add("reshape")


def glutPositionWindow(x, y):
    win = _need_window("glutPositionWindow")
    win.x, win.y = int(x), int(y)
    if win.glfw is not None:
        win.ctx._glfw.set_window_pos(win.glfw, win.x, win.y)
    if win.parent is not None:
        win.parent.work.add("display")


def glutFullScreen():
    """In a window: the monitor's size; headless: only GLUT_FULL_SCREEN
    changes, so a run keeps its size."""
    win = _need_window("glutFullScreen")
    win.fullscreen = True
    if win.glfw is not None:
        g = win.ctx._glfw
        monitor = g.get_primary_monitor()
        mode = g.get_video_mode(monitor)
        g.set_window_monitor(win.glfw, monitor, 0, 0, mode.size.width, mode.size.height,
                             mode.refresh_rate)


def glutFullScreenToggle():
    win = _need_window("glutFullScreenToggle")
    if win.fullscreen and win.glfw is not None:
        win.ctx._glfw.set_window_monitor(win.glfw, None, max(win.x, 0), max(win.y, 0),
                                         win.width, win.height, 0)
        win.fullscreen = False
    elif win.fullscreen:
        win.fullscreen = False
    else:
        glutFullScreen()


def glutLeaveFullScreen():
    win = _need_window("glutLeaveFullScreen")
    if win.fullscreen:
        glutFullScreenToggle()


def _set_visible(win, visible):
    if win.visible == visible:
        return
    win.visible = visible
    if win.glfw is not None:
        (win.ctx.show if visible else win.ctx.hide)()
    _visibility(win, visible)
    if visible:
        win.work.add("display")


def glutShowWindow():
    _set_visible(_need_window("glutShowWindow"), True)


def glutHideWindow():
    _set_visible(_need_window("glutHideWindow"), False)


def glutIconifyWindow():
    win = _need_window("glutIconifyWindow")
    if win.glfw is not None:
        win.ctx._glfw.iconify_window(win.glfw)
    _set_visible(win, False)


def glutPopWindow():
    _need_window("glutPopWindow")


def glutPushWindow():
    _need_window("glutPushWindow")


_CURSORS = {}  # glut cursor -> glfw standard cursor name


def glutSetCursor(cursor):
    win = _need_window("glutSetCursor")
    win.cursor = int(cursor)
    if win.glfw is not None:
        g = win.ctx._glfw
        c = int(cursor)
        if c == GLUT_CURSOR_NONE:
            g.set_input_mode(win.glfw, g.CURSOR, g.CURSOR_HIDDEN)
            return
        g.set_input_mode(win.glfw, g.CURSOR, g.CURSOR_NORMAL)
        shape = {GLUT_CURSOR_CROSSHAIR: g.CROSSHAIR_CURSOR,
                 GLUT_CURSOR_FULL_CROSSHAIR: g.CROSSHAIR_CURSOR,
                 GLUT_CURSOR_TEXT: g.IBEAM_CURSOR, GLUT_CURSOR_INFO: g.HAND_CURSOR,
                 GLUT_CURSOR_LEFT_RIGHT: g.HRESIZE_CURSOR,
                 GLUT_CURSOR_UP_DOWN: g.VRESIZE_CURSOR}.get(c)
        if shape is None:
            g.set_cursor(win.glfw, None)
        else:
            if shape not in _CURSORS:
                _CURSORS[shape] = g.create_standard_cursor(shape)
            g.set_cursor(win.glfw, _CURSORS[shape])


def glutWarpPointer(x, y):
    win = _need_window("glutWarpPointer")
    if win.glfw is not None:
        win.ctx._glfw.set_cursor_pos(win.glfw, float(x), float(y))


def glutSetWindowData(data):
    _need_window("glutSetWindowData").data = data


def glutGetWindowData():
    return _need_window("glutGetWindowData").data


def glutPostRedisplay():
    _need_window("glutPostRedisplay").work.add("display")


def glutPostWindowRedisplay(window):
    _need_init("glutPostWindowRedisplay")
    win = _st.windows.get(int(window))
    if win is None:
        _error(" ERROR:  Function <%s> called with invalid window %d.",
               "glutPostWindowRedisplay", int(window))
    win.work.add("display")


def glutSwapBuffers():
    """Shows the frame (in a window) and marks it: the run's frame count
    and ``configure(on_frame=...)`` see it here."""
    win = _need_window("glutSwapBuffers")
    win.ctx.renderer.flush()
    win.swapped = True
    _frame_done(win)
    if win.glfw is not None:
        if _st.popup is not None and _st.popup["window"] is win:
            _draw_popup(win)
        win.ctx.swap()


def glutReportErrors():
    from . import gl
    win = _st.current
    if win is None:
        return
    while True:
        code = gl._unchecked.glGetError()
        if not code:
            break
        from .errors import DESCRIPTIONS
        _warning("GL error: %s", DESCRIPTIONS.get(int(code), b"unknown"))


# -- frames -------------------------------------------------------------------------------
def _frame_image(win):
    """The window's frame with its subwindows' last frames over it."""
    import numpy as np
    img = win.ctx.read_array()
    for child in win.children:
        if child.destroyed or not child.visible:
            continue
        cimg = _frame_image(child) if child.image is None else child.image
        h, w = img.shape[:2]
        x0, y0 = max(child.x, 0), max(child.y, 0)
        x1, y1 = min(child.x + cimg.shape[1], w), min(child.y + cimg.shape[0], h)
        if x1 > x0 and y1 > y0:
            img[y0:y1, x0:x1] = cimg[y0 - child.y:y1 - child.y, x0 - child.x:x1 - child.x]
    return np.ascontiguousarray(img)


def _shown_image(win):
    """What the window shows: without GLUT_ALPHA its visual has no alpha
    bits, so alpha reads 1, as on a GLX window."""
    img = _frame_image(win)
    if not win.mode & GLUT_ALPHA:
        img[..., 3] = 255
    return img


def _frame_done(win):
    if win.parent is not None:
        win.image = _frame_image(win)
        return
    limit = _frame_limit()
    if limit is not None and _st.frames >= limit:
        # Past the limit: a callback that never returns keeps swapping.
        raise _RunOver()
    index = _st.frames
    _st.frames += 1
    _st.idle_iterations = 0
    if _config.on_frame is not None:
        _config.on_frame(index, _shown_image(win))
    if limit is not None and _st.frames >= limit:
        _st.finishing = True


def _frame_limit():
    if _config.frames is not None:
        return _config.frames
    return 1 if _st.headless else None


# -- callbacks ----------------------------------------------------------------------------
def _register(kind, needs_window=True):
    def register(function):
        win = _need_window(f"glut{kind}Func")
        if function is None or not callable(function):
            win.cb.pop(kind, None)
        else:
            win.cb[kind] = function
        return function
    register.__name__ = register.__qualname__ = f"glut{kind}Func"
    register.__doc__ = f"Set the current window's {kind} callback (None removes it)."
    return register


def glutDisplayFunc(function):
    win = _need_window("glutDisplayFunc")
    if function is None or not callable(function):
        _error("Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ "
               "or freeglut 2.0.1+")
    win.cb["Display"] = function
    return function


glutReshapeFunc = _register("Reshape")
glutKeyboardFunc = _register("Keyboard")
glutKeyboardUpFunc = _register("KeyboardUp")
glutSpecialFunc = _register("Special")
glutSpecialUpFunc = _register("SpecialUp")
glutMouseFunc = _register("Mouse")
glutMotionFunc = _register("Motion")
glutPassiveMotionFunc = _register("PassiveMotion")
glutEntryFunc = _register("Entry")
glutVisibilityFunc = _register("Visibility")
glutWindowStatusFunc = _register("WindowStatus")
glutMouseWheelFunc = _register("MouseWheel")
glutCloseFunc = _register("Close")
glutWMCloseFunc = _register("Close")
glutWMCloseFunc.__name__ = glutWMCloseFunc.__qualname__ = "glutWMCloseFunc"
glutPositionFunc = _register("Position")
glutOverlayDisplayFunc = _register("OverlayDisplay")
# Devices fixedfunc has none of, as freeglut without them: kept, never called.
glutJoystickFunc_ = _register("Joystick")
glutSpaceballMotionFunc = _register("SpaceballMotion")
glutSpaceballRotateFunc = _register("SpaceballRotate")
glutSpaceballButtonFunc = _register("SpaceballButton")
glutButtonBoxFunc = _register("ButtonBox")
glutDialsFunc = _register("Dials")
glutTabletMotionFunc = _register("TabletMotion")
glutTabletButtonFunc = _register("TabletButton")


def glutJoystickFunc(function, pollInterval):
    glutJoystickFunc_(function)


del glutJoystickFunc_


def glutForceJoystickFunc():
    _need_window("glutForceJoystickFunc")


def glutIdleFunc(function):
    _need_init("glutIdleFunc")
    _st.idle = function if callable(function) else None
    return function


def glutTimerFunc(milliseconds, function, value):
    """``function(value)`` once, ``milliseconds`` from now (virtual time
    when headless)."""
    _need_init("glutTimerFunc")
    _st.timer_seq += 1
    timer = (_now() + max(int(milliseconds), 0), _st.timer_seq, function, value)
    import bisect
    bisect.insort(_st.timers, timer, key=lambda t: (t[0], t[1]))
    return function


def glutMenuStatusFunc(function):
    _need_init("glutMenuStatusFunc")
    _st.menu_status = function if callable(function) else None
    return function


def glutMenuStateFunc(function):
    _need_init("glutMenuStateFunc")
    _st.menu_state = function if callable(function) else None
    return function


def _call(win, kind, *args):
    """Invoke ``win``'s callback with ``win`` current, as freeglut does."""
    cb = win.cb.get(kind)
    if cb is None or win.destroyed:
        return False
    _set_current(win)
    cb(*[int(a) if isinstance(a, _Enum) else a for a in args])  # plain ints, as ctypes gives
    return True


def _visibility(win, visible):
    if "WindowStatus" in win.cb:
        _call(win, "WindowStatus", GLUT_FULLY_RETAINED if visible else GLUT_HIDDEN)
    _call(win, "Visibility", GLUT_VISIBLE if visible else GLUT_NOT_VISIBLE)


# -- state queries ------------------------------------------------------------------------
def _now():
    if _st.headless:
        return _st.t
    return (time.monotonic() - _st.t0) * 1000.0


def _screen_size():
    if not _st.headless:
        try:
            import glfw
            if glfw.init():
                mode = glfw.get_video_mode(glfw.get_primary_monitor())
                if mode is not None:
                    return mode.size.width, mode.size.height
        except Exception:  # noqa: BLE001 no monitor to ask: the headless answer
            pass
    return HEADLESS_SCREEN


def glutGet(state):
    """freeglut's glutGet; an enum it does not know gives -1 (with its warning)."""
    s = int(state)
    if s == GLUT_INIT_STATE:
        return int(_st.initialized)
    if s == GLUT_ELAPSED_TIME:
        return int(_now())
    init = {GLUT_INIT_WINDOW_X: _st.init_pos[0], GLUT_INIT_WINDOW_Y: _st.init_pos[1],
            GLUT_INIT_WINDOW_WIDTH: _st.init_size[0], GLUT_INIT_WINDOW_HEIGHT: _st.init_size[1],
            GLUT_INIT_DISPLAY_MODE: _st.display_mode,
            GLUT_ACTION_ON_WINDOW_CLOSE: _st.action, GLUT_VERSION: _VERSION}
    if s in init:
        return int(init[s])
    if s in (GLUT_INIT_MAJOR_VERSION, GLUT_INIT_MINOR_VERSION, GLUT_INIT_FLAGS,
             _GLUT_INIT_PROFILE):
        return _st.options.get(s, {GLUT_INIT_MAJOR_VERSION: 1}.get(s, 0))
    _need_init("glutGet")
    if s in (GLUT_SCREEN_WIDTH, GLUT_SCREEN_HEIGHT, GLUT_SCREEN_WIDTH_MM,
             GLUT_SCREEN_HEIGHT_MM):
        w, h = _screen_size()
        return {GLUT_SCREEN_WIDTH: w, GLUT_SCREEN_HEIGHT: h,
                GLUT_SCREEN_WIDTH_MM: round(w * _MM_PER_PIXEL),
                GLUT_SCREEN_HEIGHT_MM: round(h * _MM_PER_PIXEL)}[s]
    if s == GLUT_MENU_NUM_ITEMS:
        menu = _st.menus.get(_st.current_menu)
        return len(menu.entries) if menu is not None else 0
    if s == GLUT_DISPLAY_MODE_POSSIBLE:
        return 1
    if s in (GLUT_RENDERING_CONTEXT,):
        return _st.options.get(s, GLUT_CREATE_NEW_CONTEXT)
    if s == _Q_DIRECT_RENDERING:
        return _st.options.get(s, GLUT_TRY_DIRECT_CONTEXT)
    if s == GLUT_GEOMETRY_VISUALIZE_NORMALS:        # the current window's (fg_state.c)
        return int(_visualize_normals())
    if s == GLUT_SKIP_STALE_MOTION_EVENTS or \
            s == GLUT_STROKE_FONT_DRAW_JOIN_DOTS or s == GLUT_ALLOW_NEGATIVE_WINDOW_POSITION:
        return _st.options.get(s, 1 if s == GLUT_STROKE_FONT_DRAW_JOIN_DOTS else 0)
    if s == _GLUT_MULTISAMPLE_OPTION:
        return _st.options.get(s, 4)
    win = _st.current
    if win is None or win.destroyed:
        if s in _WINDOW_QUERIES:
            return 0
        _warning("glutGet(): missing enum handle %d", s)
        return -1
    if s in (GLUT_WINDOW_X, GLUT_WINDOW_Y):
        if win.glfw is not None:
            x, y = win.ctx._glfw.get_window_pos(win.glfw)
            return x if s == GLUT_WINDOW_X else y
        return max(win.x, 0) if s == GLUT_WINDOW_X else max(win.y, 0)
    if s in (GLUT_WINDOW_WIDTH, GLUT_WINDOW_HEIGHT):
        return win.width if s == GLUT_WINDOW_WIDTH else win.height
    if s in _WINDOW_QUERIES:
        return _WINDOW_QUERIES[s](win)
    _warning("glutGet(): missing enum handle %d", s)
    return -1


def _mode_bit(bit):
    return lambda win: int(bool(win.mode & bit))


_WINDOW_QUERIES = {
    GLUT_WINDOW_BUFFER_SIZE: lambda win: 32,
    GLUT_WINDOW_STENCIL_SIZE: lambda win: 0,
    GLUT_WINDOW_DEPTH_SIZE: lambda win: 24,
    GLUT_WINDOW_RED_SIZE: lambda win: 8,
    GLUT_WINDOW_GREEN_SIZE: lambda win: 8,
    GLUT_WINDOW_BLUE_SIZE: lambda win: 8,
    GLUT_WINDOW_ALPHA_SIZE: lambda win: 8 if win.mode & GLUT_ALPHA else 0,
    GLUT_WINDOW_ACCUM_RED_SIZE: lambda win: 0,
    GLUT_WINDOW_ACCUM_GREEN_SIZE: lambda win: 0,
    GLUT_WINDOW_ACCUM_BLUE_SIZE: lambda win: 0,
    GLUT_WINDOW_ACCUM_ALPHA_SIZE: lambda win: 0,
    GLUT_WINDOW_DOUBLEBUFFER: _mode_bit(GLUT_DOUBLE),
    GLUT_WINDOW_RGBA: lambda win: int(not win.mode & GLUT_INDEX),
    GLUT_WINDOW_PARENT: lambda win: 0 if win.parent is None else win.parent.id,
    GLUT_WINDOW_NUM_CHILDREN: lambda win: len(win.children),
    GLUT_WINDOW_COLORMAP_SIZE: lambda win: 0,
    GLUT_WINDOW_NUM_SAMPLES: lambda win: win.ctx.samples if win.ctx is not None else 0,
    GLUT_WINDOW_STEREO: lambda win: 0,
    GLUT_WINDOW_CURSOR: lambda win: int(win.cursor),
    GLUT_WINDOW_FORMAT_ID: lambda win: 0,
    GLUT_WINDOW_BORDER_WIDTH: lambda win: 0,
    GLUT_WINDOW_HEADER_HEIGHT: lambda win: 0,
    GLUT_WINDOW_SRGB: lambda win: 0,
    _Q_FULL_SCREEN: lambda win: int(win.fullscreen),
}


def glutDeviceGet(query):
    _need_init("glutDeviceGet")
    q = int(query)
    values = {GLUT_HAS_KEYBOARD: 1, GLUT_HAS_MOUSE: 1, GLUT_NUM_MOUSE_BUTTONS: 3,
              GLUT_HAS_SPACEBALL: 0, GLUT_HAS_DIAL_AND_BUTTON_BOX: 0, GLUT_HAS_TABLET: 0,
              GLUT_NUM_SPACEBALL_BUTTONS: 0, GLUT_NUM_BUTTON_BOX_BUTTONS: 0,
              GLUT_NUM_DIALS: 0, GLUT_NUM_TABLET_BUTTONS: 0, GLUT_HAS_JOYSTICK: 0,
              GLUT_OWNS_JOYSTICK: 0, GLUT_JOYSTICK_BUTTONS: 0, GLUT_JOYSTICK_AXES: 0,
              GLUT_JOYSTICK_POLL_RATE: 0, GLUT_DEVICE_KEY_REPEAT: _st.key_repeat}
    if q == GLUT_DEVICE_IGNORE_KEY_REPEAT:
        win = _st.current
        return int(win.ignore_repeat) if win is not None else 0
    if q in values:
        return int(values[q])
    _warning("glutDeviceGet(): missing enum handle %d", q)
    return -1


def glutGetModifiers():
    _need_init("glutGetModifiers")
    if _st.modifiers is None:
        _warning("glutGetModifiers() called outside an input callback")
        return 0
    return _st.modifiers


def glutExtensionSupported(extension):
    """Whether the current window's GL_EXTENSIONS lists ``extension``."""
    _need_init("glutExtensionSupported")
    if _st.current is None:
        return 0
    from . import gl
    name = _text(extension)
    if not name or b" " in name:
        return 0
    exts = gl._unchecked.glGetString(gl.GL_EXTENSIONS) or b""
    return int(name in exts.split())


def glutSetOption(option_flag, value):
    _need_init("glutSetOption")
    o, v = int(option_flag), int(value)
    if o == GLUT_ACTION_ON_WINDOW_CLOSE:
        _st.action = v
    elif o == GLUT_INIT_WINDOW_X:
        _st.init_pos = (v, _st.init_pos[1])
    elif o == GLUT_INIT_WINDOW_Y:
        _st.init_pos = (_st.init_pos[0], v)
    elif o == GLUT_INIT_WINDOW_WIDTH:
        _st.init_size = (v, _st.init_size[1])
    elif o == GLUT_INIT_WINDOW_HEIGHT:
        _st.init_size = (_st.init_size[0], v)
    elif o == GLUT_INIT_DISPLAY_MODE:
        _st.display_mode = v
    elif o in (GLUT_RENDERING_CONTEXT, _Q_DIRECT_RENDERING, _GLUT_MULTISAMPLE_OPTION,
               GLUT_INIT_MAJOR_VERSION, GLUT_INIT_MINOR_VERSION, GLUT_INIT_FLAGS,
               _GLUT_INIT_PROFILE, GLUT_SKIP_STALE_MOTION_EVENTS, GLUT_STROKE_FONT_DRAW_JOIN_DOTS,
               GLUT_ALLOW_NEGATIVE_WINDOW_POSITION):
        _st.options[o] = v
    elif o == GLUT_GEOMETRY_VISUALIZE_NORMALS:
        # freeglut keeps it per window: the current one's, none without one
        win = _st.current
        if win is not None and not win.destroyed:
            win.visualize_normals = bool(v)
    elif o == GLUT_WINDOW_CURSOR:
        if _st.current is not None:
            glutSetCursor(v)
    else:
        _warning("glutSetOption(): missing enum handle %d", o)


def glutIgnoreKeyRepeat(ignore):
    _need_window("glutIgnoreKeyRepeat").ignore_repeat = bool(ignore)


def glutSetKeyRepeat(repeatMode):
    _need_init("glutSetKeyRepeat")
    mode = int(repeatMode)
    if mode not in (GLUT_KEY_REPEAT_OFF, GLUT_KEY_REPEAT_ON, GLUT_KEY_REPEAT_DEFAULT):
        _error("Invalid glutSetKeyRepeat mode: %d", mode)
    _st.key_repeat = mode


# -- menus ----------------------------------------------------------------------------------
def glutCreateMenu(func):
    """A new menu, current from now on; ``func(value)`` gets the value of the
    entry chosen.  Returns its id (1, 2...)."""
    _need_init("glutCreateMenu")
    mid = _st.next_menu
    _st.next_menu += 1
    _st.menus[mid] = _Menu(mid, func)
    _st.current_menu = mid
    return mid


def _menu(name):
    _need_init(name)
    menu = _st.menus.get(_st.current_menu)
    if menu is None:
        _error(" ERROR:  Function <%s> called with no current menu defined.", name)
    return menu


def glutDestroyMenu(menu):
    _need_init("glutDestroyMenu")
    m = _st.menus.pop(int(menu), None)
    if m is None:
        return
    for win in _st.windows.values():
        for button in [b for b, mid in win.menus.items() if mid == m.id]:
            del win.menus[button]
    if _st.current_menu == m.id:
        _st.current_menu = None


def glutGetMenu():
    if not _st.initialized or _st.current_menu not in _st.menus:
        return 0
    return _st.current_menu


def glutSetMenu(menu):
    _need_init("glutSetMenu")
    if int(menu) in _st.menus:
        _st.current_menu = int(menu)


def glutAddMenuEntry(label, value):
    _menu("glutAddMenuEntry").entries.append([_text(label), int(value), False])


def glutAddSubMenu(label, subMenu):
    menu = _menu("glutAddSubMenu")
    if int(subMenu) not in _st.menus:
        _error(" ERROR:  Function <%s> called with invalid submenu %d.", "glutAddSubMenu",
               int(subMenu))
    menu.entries.append([_text(label), int(subMenu), True])


def _entry(name, item):
    menu = _menu(name)
    item = int(item)
    if not 1 <= item <= len(menu.entries):
        _error(" ERROR:  Function <%s> called with an invalid entry %d.", name, item)
    return menu, item - 1


def glutChangeToMenuEntry(item, label, value):
    menu, i = _entry("glutChangeToMenuEntry", item)
    menu.entries[i] = [_text(label), int(value), False]


def glutChangeToSubMenu(item, label, value):
    menu, i = _entry("glutChangeToSubMenu", item)
    menu.entries[i] = [_text(label), int(value), True]


def glutRemoveMenuItem(item):
    menu, i = _entry("glutRemoveMenuItem", item)
    del menu.entries[i]


def glutAttachMenu(button):
    win = _need_window("glutAttachMenu")
    menu = _menu("glutAttachMenu")
    win.menus[int(button)] = menu.id


def glutDetachMenu(button):
    win = _need_window("glutDetachMenu")
    win.menus.pop(int(button), None)


def glutSetMenuData(data):
    _menu("glutSetMenuData").data = data


def glutGetMenuData():
    return _menu("glutGetMenuData").data


def glutMenuDestroyFunc(function):
    _menu("glutMenuDestroyFunc")


def _choose(win, menu_id, value):
    """An entry was chosen: its menu's callback gets the value, with the
    menu and the window it was opened in current (as freeglut)."""
    menu = _st.menus.get(menu_id)
    if menu is None:
        return
    _st.current_menu = menu_id
    _set_current(win)
    if callable(menu.callback):
        menu.callback(value)


# -- the loop -------------------------------------------------------------------------------
def _windows_in_order():
    """Every live window, parents before their children (fgEnumWindows)."""
    def walk(win):
        yield win
        for child in list(win.children):
            yield from walk(child)
    for top in list(_st.top):
        yield from walk(top)


def _pending_work():
    return any(w.work for w in _windows_in_order() if w.visible or "init" in w.work)


def _reshape(win, width, height):
    if not _call(win, "Reshape", width, height):
        _set_current(win)
        from . import gl
        gl.glViewport(0, 0, width, height)
    win.work.add("display")


def _process_events():
    """What a window system would report: new windows mapped (visibility,
    then reshape), and sizes changed by glutReshapeWindow."""
    for win in list(_windows_in_order()):
        if win.destroyed:
            continue
        if "init" in win.work:
            win.work.discard("init")
            if "Display" not in win.cb:
                _error("ERROR:  No display callback registered for window %d\n", win.id)
            _visibility(win, True)
            _reshape(win, win.width, win.height)
        if "reshape" in win.work:
            win.work.discard("reshape")
            w, h = win.pending_size
            if (w, h) != (win.width, win.height):
                win.width, win.height = w, h
                if win.glfw is not None:
                    win.ctx.resize(w, h)
                elif hasattr(win.ctx, "_resize_frame"):
                    win.ctx._resize_frame(w, h)
                _reshape(win, w, h)


def _fire_timers():
    """The timers due now, in due order; ones added meanwhile wait for the
    next iteration (their time has not come on the virtual clock)."""
    now = _now()
    due = []
    while _st.timers and _st.timers[0][0] <= now:
        due.append(_st.timers.pop(0))
    for _, _, function, value in due:
        function(value)
        if _st.finishing:
            return


def _display(win):
    win.work.discard("display")
    previous = _st.current
    win.swapped = False
    _call(win, "Display")
    if not win.swapped and not win.mode & GLUT_DOUBLE and not win.destroyed:
        # Single-buffered: what the callback drew is what the window shows.
        win.ctx.renderer.flush()
        _frame_done(win)
        if win.glfw is not None:
            if _st.popup is not None and _st.popup["window"] is win:
                _draw_popup(win)
            win.ctx.swap()
    if previous is not None and not previous.destroyed:
        _set_current(previous)


def _process_work():
    for win in list(_windows_in_order()):
        if win.destroyed or _st.finishing:
            continue
        if "reshape" in win.work:
            _process_events()
        if "display" in win.work and win.visible:
            _display(win)


def _advance_clock():
    if not _st.ticked:
        _st.ticked = True
        return
    step = _config.frame_ms
    if _st.in_loop and _st.idle is None and not _pending_work() and _st.timers \
            and _st.timers[0][0] > _st.t:
        _st.t = float(_st.timers[0][0])  # only timers left: on to the next one
    else:
        _st.t += step


def glutMainLoopEvent():
    """One pass of freeglut's loop: events, due timers, reshape and redisplay."""
    _need_init("glutMainLoopEvent")
    if _st.finishing:
        _end_run()
        return
    if _st.headless:
        _advance_clock()
        _process_events()
    else:
        _process_events()
        _poll_window_events()
    _st.idle_iterations += 1
    if not _st.finishing:
        _fire_timers()
    if not _st.finishing:
        _process_work()
    if _st.finishing:
        _end_run()
    elif _st.headless and _st.idle_iterations > _config.max_idle_iterations:
        _warning("no frame in %d loop iterations: ending the headless run",
                 _config.max_idle_iterations)
        _end_run()


def _static():
    """Nothing can change a headless run any more."""
    return _st.idle is None and not _st.timers and not _pending_work()


def glutMainLoop():
    """Run until glutLeaveMainLoop, the windows are closed, or (headless or
    with a frame limit) the run is over; then, as freeglut, exit(0) unless
    GLUT_ACTION_ON_WINDOW_CLOSE says otherwise."""
    _need_init("glutMainLoop")
    if not _st.top:
        _error(" ERROR:  glutMainLoop called with no windows created.")
    _st.leave = False
    _st.in_loop += 1
    try:
        while True:
            glutMainLoopEvent()
            if _st.leave or not _st.top:
                break
            if _st.idle is not None:
                if _st.current is None or _st.current.destroyed:
                    _set_current(_st.top[0])
                _st.idle()
                if _st.finishing:
                    _end_run()
                    if not _st.top:
                        break
            elif _st.headless:
                if _static():
                    _end_run()
                    if not _st.top:
                        break
            else:
                _wait_window_events()
    except _RunOver:
        _end_run(exit_now=False)
    finally:
        _st.in_loop -= 1
    action = _st.action
    _deinitialize()
    if action == GLUT_ACTION_EXIT:
        raise SystemExit(0)


def glutLeaveMainLoop():
    _need_init("glutLeaveMainLoop")
    _st.leave = True


def _end_run(exit_now=True):
    """The run is over: as if the user closed every window."""
    _st.finishing = False
    action = _st.action
    for win in list(_st.top):
        if win.destroyed:
            continue
        _destroy(win)
    if action == GLUT_ACTION_EXIT and exit_now:
        _deinitialize()
        raise SystemExit(0)


def _deinitialize():
    """fgDeinitialize: every window (its close callback runs), menu and
    timer goes; glutInit may be called again (PyOpenGL's glutInit will not
    call it again, as under PyOpenGL)."""
    st = _st
    if st.initialized:
        for win in list(st.top):
            if not win.destroyed:
                _destroy(win)
    for win in list(st.windows.values()):
        win.destroyed = True
        if win.ctx is not None:
            win.ctx.release()
            win.ctx = None
    st.popup = None
    st.windows.clear()
    st.top.clear()
    st.current = None
    st.menus.clear()
    st.current_menu = None
    st.timers.clear()
    st.idle = None
    st.initialized = False
    st.action = GLUT_ACTION_EXIT
    st.finishing = False
    st.next_window = st.next_menu = 1
    st.program = ""                 # fgDeinitialize frees fgState.ProgramName
    for part in (p for p in _PARTS if hasattr(p, "_program_name")):
        part._program_name = None


# -- in a window: glfw events as GLUT callbacks --------------------------------------------
_SPECIAL = {}  # glfw key -> GLUT special key
_KEYBOARD = {}  # glfw key -> the byte GLUT's keyboard callback gets


def _key_tables(g):
    if _SPECIAL:
        return
    for i in range(12):
        _SPECIAL[getattr(g, f"KEY_F{i + 1}")] = int(GLUT_KEY_F1) + i
    _SPECIAL.update({
        g.KEY_LEFT: GLUT_KEY_LEFT, g.KEY_UP: GLUT_KEY_UP, g.KEY_RIGHT: GLUT_KEY_RIGHT,
        g.KEY_DOWN: GLUT_KEY_DOWN, g.KEY_PAGE_UP: GLUT_KEY_PAGE_UP,
        g.KEY_PAGE_DOWN: GLUT_KEY_PAGE_DOWN, g.KEY_HOME: GLUT_KEY_HOME,
        g.KEY_END: GLUT_KEY_END, g.KEY_INSERT: GLUT_KEY_INSERT,
        g.KEY_NUM_LOCK: _KEY_NUM_LOCK,
        g.KEY_LEFT_SHIFT: GLUT_KEY_SHIFT_L, g.KEY_RIGHT_SHIFT: GLUT_KEY_SHIFT_R,
        g.KEY_LEFT_CONTROL: GLUT_KEY_CTRL_L, g.KEY_RIGHT_CONTROL: GLUT_KEY_CTRL_R,
        g.KEY_LEFT_ALT: GLUT_KEY_ALT_L, g.KEY_RIGHT_ALT: GLUT_KEY_ALT_R,
        g.KEY_LEFT_SUPER: GLUT_KEY_SUPER_L, g.KEY_RIGHT_SUPER: GLUT_KEY_SUPER_R,
    })
    # X11's XLookupString gives these keys a character, so GLUT's keyboard
    # callback gets them.
    _KEYBOARD.update({
        g.KEY_ESCAPE: b"\x1b", g.KEY_ENTER: b"\r", g.KEY_KP_ENTER: b"\r", g.KEY_TAB: b"\t",
        g.KEY_BACKSPACE: b"\x08", g.KEY_DELETE: b"\x7f",
    })


def _modifiers(g, mods):
    m = 0
    if mods & g.MOD_SHIFT:
        m |= GLUT_ACTIVE_SHIFT
    if mods & g.MOD_CONTROL:
        m |= GLUT_ACTIVE_CTRL
    if mods & g.MOD_ALT:
        m |= GLUT_ACTIVE_ALT
    if mods & g.MOD_SUPER:
        m |= GLUT_ACTIVE_SUPER
    return m


def _input(win, kind, mods, *args):
    """An input callback, with glutGetModifiers valid during it."""
    _st.modifiers = mods
    try:
        return _call(win, kind, *args)
    finally:
        _st.modifiers = None


def _mouse_xy(win):
    x, y = win.ctx._glfw.get_cursor_pos(win.glfw)
    return int(x), int(y)


def _install_glfw_callbacks(win):
    g = win.ctx._glfw
    _key_tables(g)
    handle = win.glfw
    win._glfw_callbacks = []  # glfw keeps only a weak hold: keep them alive

    def keep(setter, fn):
        def guarded(*args):
            # pyGLFW lets a SystemExit (sys.exit in a keyboard callback) die
            # in ctypes: keep any exception for after the poll.
            if _st.callback_error is not None:
                return
            try:
                fn(*args)
            except BaseException as exc:  # noqa: BLE001 re-raised once glfw returns
                _st.callback_error = exc
        win._glfw_callbacks.append(guarded)
        setter(handle, guarded)

    def on_key(_h, key, scancode, action, mods):
        if action == g.REPEAT and (win.ignore_repeat or _st.key_repeat == GLUT_KEY_REPEAT_OFF):
            return
        m = _modifiers(g, mods)
        x, y = _mouse_xy(win)
        down = action in (g.PRESS, g.REPEAT)
        if key in _SPECIAL:
            _input(win, "Special" if down else "SpecialUp", m, _SPECIAL[key], x, y)
            return
        char = _KEYBOARD.get(key)
        if char is None and mods & g.MOD_CONTROL and g.KEY_A <= key <= g.KEY_Z:
            char = bytes([key - g.KEY_A + 1])  # X11's control characters
        if down:
            if char is not None:
                win.keys[key] = char
                _input(win, "Keyboard", m, char, x, y)
            else:
                win.keys[key] = None  # its character comes with the char event
                win.pending_key = key
        else:
            char = win.keys.pop(key, None)
            if char is not None:
                _input(win, "KeyboardUp", m, char, x, y)

    def on_char(_h, codepoint):
        if codepoint > 0xFF:
            return
        char = bytes([codepoint])
        key = getattr(win, "pending_key", None)
        if key is not None:
            win.keys[key] = char
            win.pending_key = None
        mods = 0
        for k, bit in ((g.KEY_LEFT_SHIFT, GLUT_ACTIVE_SHIFT), (g.KEY_RIGHT_SHIFT, GLUT_ACTIVE_SHIFT),
                       (g.KEY_LEFT_ALT, GLUT_ACTIVE_ALT), (g.KEY_RIGHT_ALT, GLUT_ACTIVE_ALT)):
            if g.get_key(handle, k) == g.PRESS:
                mods |= bit
        x, y = _mouse_xy(win)
        _input(win, "Keyboard", mods, char, x, y)

    def on_button(_h, button, action, mods):
        glut_button = {g.MOUSE_BUTTON_LEFT: GLUT_LEFT_BUTTON,
                       g.MOUSE_BUTTON_MIDDLE: GLUT_MIDDLE_BUTTON,
                       g.MOUSE_BUTTON_RIGHT: GLUT_RIGHT_BUTTON}.get(button, button)
        x, y = _mouse_xy(win)
        state = GLUT_DOWN if action == g.PRESS else GLUT_UP
        if _menu_mouse(win, glut_button, state, x, y):
            return
        if state == GLUT_DOWN:
            win.buttons.add(glut_button)
        else:
            win.buttons.discard(glut_button)
        _input(win, "Mouse", _modifiers(g, mods), glut_button, state, x, y)

    def on_scroll(_h, dx, dy):
        x, y = _mouse_xy(win)
        for wheel, amount in ((0, dy), (1, dx)):
            if not amount:
                continue
            direction = 1 if amount > 0 else -1
            if "MouseWheel" in win.cb:
                _input(win, "MouseWheel", 0, wheel, direction, x, y)
            else:
                # No wheel callback: freeglut reports buttons 3/4 (6/7 sideways).
                button = (3 if direction > 0 else 4) if wheel == 0 else (6 if direction < 0 else 7)
                _input(win, "Mouse", 0, button, GLUT_DOWN, x, y)
                _input(win, "Mouse", 0, button, GLUT_UP, x, y)

    def on_cursor(_h, fx, fy):
        x, y = int(fx), int(fy)
        win.mouse = (x, y)
        if _st.popup is not None and _st.popup["window"] is win:
            _menu_motion(win, x, y)
            return
        _call(win, "Motion" if win.buttons else "PassiveMotion", x, y)

    def on_enter(_h, entered):
        _call(win, "Entry", GLUT_ENTERED if entered else GLUT_LEFT)

    def on_size(_h, width, height):
        if width > 0 and height > 0:
            win.pending_size = (width, height)
            win.work.add("reshape")

    def on_refresh(_h):
        win.work.add("display")

    def on_iconify(_h, iconified):
        _set_visible(win, not iconified)

    def on_pos(_h, x, y):
        win.x, win.y = x, y
        _call(win, "Position", x, y)

    keep(g.set_key_callback, on_key)
    keep(g.set_char_callback, on_char)
    keep(g.set_mouse_button_callback, on_button)
    keep(g.set_scroll_callback, on_scroll)
    keep(g.set_cursor_pos_callback, on_cursor)
    keep(g.set_cursor_enter_callback, on_enter)
    keep(g.set_framebuffer_size_callback, on_size)
    keep(g.set_window_refresh_callback, on_refresh)
    keep(g.set_window_iconify_callback, on_iconify)
    keep(g.set_window_pos_callback, on_pos)


def _closed_windows():
    """Windows whose close button was pressed: freeglut destroys them (the
    close callback runs); unless GLUT_ACTION_CONTINUE_EXECUTION, that ends
    glutMainLoop."""
    for win in list(_st.top):
        if win.glfw is None or win.destroyed or not win.ctx.should_close:
            continue
        action = _st.action
        _destroy(win)
        if action == GLUT_ACTION_EXIT:
            _deinitialize()
            raise SystemExit(0)
        if action == GLUT_ACTION_GLUTMAINLOOP_RETURNS:
            _st.leave = True


def _any_window():
    for win in _st.top:
        if win.glfw is not None and not win.destroyed:
            return win
    return None


def _raise_callback_error():
    exc, _st.callback_error = _st.callback_error, None
    if exc is not None:
        raise exc


def _poll_window_events():
    win = _any_window()
    if win is not None:
        win.ctx.poll_events()
    _raise_callback_error()
    _closed_windows()


def _wait_window_events():
    """fghSleepForEvents: wait for an event or the next timer."""
    if _pending_work():
        return
    win = _any_window()
    if win is None:
        return
    timeout = 0.5
    if _st.timers:
        timeout = max(0.0, min(timeout, (_st.timers[0][0] - _now()) / 1000.0))
    win.ctx.wait_events(timeout)
    _raise_callback_error()


# -- popup menus (drawn by fixedfunc, laid out as freeglut's fg_menu.c) ----------------------
_MENU_BORDER = 2
_MENU_PEN_FORE = (0.0, 0.0, 0.0, 1.0)    # fg_internal_x11.h
_MENU_PEN_BACK = (0.70, 0.70, 0.70, 1.0)
_MENU_PEN_HFORE = (0.0, 0.0, 0.0, 1.0)
_MENU_PEN_HBACK = (1.0, 1.0, 1.0, 1.0)


def _menu_font():
    return globals().get("GLUT_BITMAP_HELVETICA_18")


def _text_width(label):
    font = _menu_font()
    fn = globals().get("glutBitmapLength")
    if font is not None and fn is not None:
        return int(fn(font, label))
    return 10 * len(label)


def _entry_height():
    font = _menu_font()
    fn = globals().get("glutBitmapHeight")
    height = int(fn(font)) if font is not None and fn is not None else 22
    return height + _MENU_BORDER


def _menu_box(menu):
    """fghCalculateMenuBoxSize: the widest label plus borders, one row each."""
    width = 0
    for label, _, sub in menu.entries:
        w = _text_width(label) + (_text_width(b"_") if sub else 0)
        width = max(width, w)
    return width + 4 * _MENU_BORDER, len(menu.entries) * _entry_height() + 2 * _MENU_BORDER


def _open_popup(win, menu_id, x, y):
    menu = _st.menus.get(menu_id)
    if menu is None or not menu.entries:
        return
    w, h = _menu_box(menu)
    _st.popup = {"window": win, "levels": [[menu_id, x, y, w, h, None]], "moved": False}
    if _st.menu_state is not None:
        _st.menu_state(GLUT_MENU_IN_USE)
    if _st.menu_status is not None:
        _st.menu_status(GLUT_MENU_IN_USE, x, y)
    _menu_motion(win, x, y)
    win.work.add("display")


def _close_popup(win):
    _st.popup = None
    x, y = win.mouse
    if _st.menu_state is not None:
        _st.menu_state(GLUT_MENU_NOT_IN_USE)
    if _st.menu_status is not None:
        _st.menu_status(GLUT_MENU_NOT_IN_USE, x, y)
    win.work.add("display")


def _hit(level, x, y):
    """The entry index of a menu level under (x, y), or None."""
    _, mx, my, w, h, _ = level
    lx, ly = x - mx, y - my
    if _MENU_BORDER <= lx < w - _MENU_BORDER and _MENU_BORDER <= ly < h - _MENU_BORDER:
        return (ly - _MENU_BORDER) // _entry_height()
    return None


def _menu_motion(win, x, y):
    popup = _st.popup
    levels = popup["levels"]
    for depth in range(len(levels) - 1, -1, -1):
        i = _hit(levels[depth], x, y)
        if i is None:
            continue
        del levels[depth + 1:]
        level = levels[depth]
        if level[5] != i:
            level[5] = i
            win.work.add("display")
        menu = _st.menus.get(level[0])
        if menu is not None and i < len(menu.entries) and menu.entries[i][2]:
            sub = _st.menus.get(menu.entries[i][1])
            if sub is not None and sub.entries:
                sw, sh = _menu_box(sub)
                levels.append([sub.id, level[1] + level[3], level[2] + i * _entry_height(),
                               sw, sh, None])
        return
    top = levels[-1]
    if top[5] is not None:
        top[5] = None
        win.work.add("display")


def _menu_mouse(win, button, state, x, y):
    """Menu handling of a mouse button; True when the menu took the event."""
    popup = _st.popup
    if popup is None:
        if state == GLUT_DOWN and button in win.menus:
            _open_popup(win, win.menus[button], x, y)
            return True
        return False
    if popup["window"] is not win:
        return False
    for level in reversed(popup["levels"]):
        i = _hit(level, x, y)
        if i is None:
            continue
        menu = _st.menus.get(level[0])
        if state == GLUT_UP and menu is not None and i < len(menu.entries):
            label, value, sub = menu.entries[i]
            if not sub:
                _close_popup(win)
                _choose(win, menu.id, value)
        return True
    if state == GLUT_DOWN:
        _close_popup(win)
    return True


def _draw_popup(win):
    """The open menu over the frame, as freeglut's fghDisplayMenuBox draws it."""
    from . import gl
    g = gl
    popup = _st.popup
    g.glPushAttrib(g.GL_ALL_ATTRIB_BITS)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glPushMatrix()
    g.glLoadIdentity()
    g.glOrtho(0, win.width, win.height, 0, -1, 1)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glPushMatrix()
    for cap in (g.GL_LIGHTING, g.GL_DEPTH_TEST, g.GL_CULL_FACE, g.GL_BLEND):
        g.glDisable(cap)
    g.glPolygonMode(g.GL_FRONT_AND_BACK, g.GL_FILL)
    g.glViewport(0, 0, win.width, win.height)
    bitmap_string = globals().get("glutBitmapString")
    raster = getattr(g, "glRasterPos2i", None)
    eh, b = _entry_height(), _MENU_BORDER
    for menu_id, mx, my, w, h, active in popup["levels"]:
        menu = _st.menus.get(menu_id)
        if menu is None:
            continue
        g.glLoadIdentity()
        g.glTranslatef(mx, my, 0)
        g.glColor4f(1.0, 1.0, 1.0, 1.0)
        g.glBegin(g.GL_QUAD_STRIP)
        for vx, vy in ((w, 0), (w - b, b), (0, 0), (b, b), (0, h), (b, h - b)):
            g.glVertex2i(vx, vy)
        g.glEnd()
        g.glColor4f(0.5, 0.5, 0.5, 1.0)
        g.glBegin(g.GL_QUAD_STRIP)
        for vx, vy in ((0, h), (b, h - b), (w, h), (w - b, h - b), (w, 0), (w - b, b)):
            g.glVertex2i(vx, vy)
        g.glEnd()
        g.glColor4fv(_MENU_PEN_BACK)
        g.glBegin(g.GL_QUADS)
        for vx, vy in ((b, b), (w - b, b), (w - b, h - b), (b, h - b)):
            g.glVertex2i(vx, vy)
        g.glEnd()
        if active is not None:
            g.glColor4fv(_MENU_PEN_HBACK)
            g.glBegin(g.GL_QUADS)
            for vx, vy in ((b, active * eh + b), (w - b, active * eh + b),
                           (w - b, (active + 1) * eh + b), (b, (active + 1) * eh + b)):
                g.glVertex2i(vx, vy)
            g.glEnd()
        for i, (label, _, sub) in enumerate(menu.entries):
            g.glColor4fv(_MENU_PEN_HFORE if i == active else _MENU_PEN_FORE)
            if raster is not None and bitmap_string is not None and _menu_font() is not None:
                raster(2 * b, (i + 1) * eh - int(eh * 0.3 - b))
                bitmap_string(_menu_font(), label)
            if sub:
                xb = w - 2 - _text_width(b"_")
                yb = i * eh + b
                g.glBegin(g.GL_TRIANGLES)
                g.glVertex2i(xb, yb + 2 * b)
                g.glVertex2i(w - 2, yb + (eh + b) // 2)
                g.glVertex2i(xb, yb + eh - b)
                g.glEnd()
    g.glPopMatrix()
    g.glMatrixMode(g.GL_PROJECTION)
    g.glPopMatrix()
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glPopAttrib()
    win.ctx.renderer.flush()


# -- objects and fonts (glut_shapes.py, glut_fonts.py) ------------------------------------------
def _optional(name):
    import importlib
    try:
        return importlib.import_module(f"fixedfunc.{name}")
    except ModuleNotFoundError as exc:
        if exc.name != f"fixedfunc.{name}":
            raise
        return None


_PARTS = [m for m in (_optional("glut_shapes"), _optional("glut_fonts")) if m is not None]


def _visualize_normals():
    """The current window's GLUT_GEOMETRY_VISUALIZE_NORMALS (False without one)."""
    win = _st.current
    return win is not None and not win.destroyed and win.visualize_normals


# The objects' hooks (see glut_shapes.py): freeglut's messages, the program
# name, the current window's normals option and the glutInit check.
for _part in _PARTS:
    for _hook, _value in (("_error", _error), ("_warning", _warning),
                          ("_visualize_normals", _visualize_normals),
                          ("_check_init", _need_init)):
        if hasattr(_part, _hook):
            setattr(_part, _hook, _value)
for _part in _PARTS:
    globals().update({_n: getattr(_part, _n) for _n in _part.__all__})

__all__ = sorted(list(_CONSTANTS) + [
    _n for _n, _v in list(globals().items())
    if _n.startswith("glut") and callable(_v)] +
    [_n for _part in _PARTS for _n in _part.__all__ if _n not in _CONSTANTS])
