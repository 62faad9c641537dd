"""Testing helpers: Mesa's own fixed-function pipeline as the reference.

Every behaviour is checked by running the *same* scene twice: once through
PyOpenGL on Mesa's compatibility profile (an EGL pbuffer on the surfaceless
platform; a fresh context per run) and once through fixedfunc on a core
profile.  A scene is a function ``scene(gl, glu)`` that uses only names both
``OpenGL.GL`` and ``fixedfunc.gl`` provide.

Images are compared with :func:`compare_images`, which refuses blank frames
and, on failure, writes ``name-expected.png``, ``name.png`` and an amplified
``name-failed-diff.png`` into a results folder (matplotlib's layout).
"""
import ctypes
import os
from pathlib import Path

import numpy as np

# The reference tests are exact (issue [14]): every channel of every pixel
# equals Mesa's.  A test that allows a difference names it and its cause:
# ``tol`` (the largest channel difference allowed, in 1/255 steps),
# ``max_off_fraction`` (the share of pixels that may differ by more than
# ``tol``) and ``why`` (the reason, required with either).


class AllowanceWithoutReason(TypeError):
    """A comparison was given a tolerance but not its cause (``why=``)."""


# PyOpenGL 4 reads errors through a GL_KHR_debug callback per context, keyed
# by the context's handle.  The reference makes a fresh context per scene,
# and one made at a freed one's address is taken for the old (already
# offered) one: its errors are then never read.  glGetError after every call,
# PyOpenGL's classic check, is always right.  PyOpenGL reads this when it is
# first imported.
os.environ.setdefault("PYOPENGL_ERROR_DEBUG_OUTPUT", "0")

RESULTS_DIR = Path(os.environ.get("FIXEDFUNC_RESULTS", "test-results"))


class ImageMismatch(AssertionError):
    pass


def image_is_blank(img):
    """True when every pixel has one colour: such a frame proves nothing."""
    img = np.asarray(img)
    flat = img.reshape(-1, img.shape[-1])
    return bool((flat == flat[0]).all())


def _save(img, path):
    from PIL import Image
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.ascontiguousarray(img, dtype=np.uint8), "RGBA").save(path, format="PNG")


# Every image comparison that failed in this process, for the pytest plugin's
# summary: (name, report, {"expected": path, "actual": path, "diff": path,
# "side_by_side": path}).
FAILURES = []


def _failure_images(expected, actual, name, out):
    """name-expected.png, name.png, and where the sizes agree name-failed-diff.png
    (the difference x10, any differing pixel at least 64) and name-side-by-side.png
    (expected | actual | difference) in ``out``; their paths."""
    paths = {"expected": out / f"{name}-expected.png", "actual": out / f"{name}.png"}
    _save(expected, paths["expected"])
    _save(actual if actual.shape[-1:] == (4,) else expected * 0, paths["actual"])
    if expected.shape == actual.shape:
        diff = np.abs(expected.astype(np.int16) - actual.astype(np.int16))
        amp = np.clip(diff * 10, 0, 255).astype(np.uint8)
        differs = diff.max(axis=-1) > 0
        amp[differs] = np.maximum(amp[differs], 64)
        amp[..., 3] = 255
        paths["diff"] = out / f"{name}-failed-diff.png"
        _save(amp, paths["diff"])
        gap = np.full((expected.shape[0], 2, 4), 255, np.uint8)
        paths["side_by_side"] = out / f"{name}-side-by-side.png"
        _save(np.concatenate([expected, gap, actual, gap, amp], axis=1), paths["side_by_side"])
    return paths


def _allowance(tol, off_threshold, max_off_fraction, why):
    """The threshold of a comparison; refuses a looser one without its reason."""
    if tol is not None and off_threshold is not None and tol != off_threshold:
        raise TypeError("give tol or off_threshold (the same thing), not both")
    threshold = tol if tol is not None else (off_threshold or 0)
    if (threshold or max_off_fraction) and not (isinstance(why, str) and why.strip()):
        raise AllowanceWithoutReason(
            f"an image comparison allows a difference (tol={threshold}, max_off_fraction="
            f"{max_off_fraction}) without its cause: pass why='...' naming it")
    return threshold


def _log_comparison(name, diff, expected, threshold):
    """With FIXEDFUNC_COMPARE_LOG=path, one line per comparison is appended
    there: the test, the name, the largest difference, the pixels that differ
    at all, the size and the threshold (how the suite is measured)."""
    log = os.environ.get("FIXEDFUNC_COMPARE_LOG")
    if log:
        with open(log, "a") as f:
            f.write(f"{os.environ.get('PYTEST_CURRENT_TEST', '?')}\t{name}\t{int(diff.max())}\t"
                    f"{int(diff.any(axis=-1).sum())}\t{expected.shape[1]}x{expected.shape[0]}\t"
                    f"{threshold}\n")


def compare_images(expected, actual, name="image", *, tol=None, why=None, max_off_fraction=0.0,
                   off_threshold=None, max_mean=None, allow_blank=False, results_dir=None):
    """None when ``actual`` matches ``expected``, else a report string.

    Both are uint8 (H, W, 4) arrays.  They match when every channel of every
    pixel is equal, unless the caller allows more: ``tol``, the largest
    difference in any channel (``off_threshold`` is its older name), and
    ``max_off_fraction``, the share of pixels that may differ by more than
    ``tol``; either needs ``why``, the cause, or AllowanceWithoutReason is
    raised.  ``max_mean`` optionally caps the mean difference.  Blank frames
    never match unless ``allow_blank``.  On a mismatch the three PNGs are
    written to ``results_dir`` (default ``test-results/``) and named in the
    report.
    """
    threshold = _allowance(tol, off_threshold, max_off_fraction, why)
    expected = np.asarray(expected)
    actual = np.asarray(actual)
    problems = []
    if expected.shape != actual.shape:
        problems.append(f"shapes differ: expected {expected.shape}, got {actual.shape}")
    else:
        if not allow_blank:
            if image_is_blank(expected):
                problems.append("the expected (Mesa) frame is blank: the scene tests nothing")
            if image_is_blank(actual):
                problems.append("the fixedfunc frame is blank")
        diff = np.abs(expected.astype(np.int16) - actual.astype(np.int16))
        _log_comparison(name, diff, expected, threshold)
        off = diff.max(axis=-1) > threshold
        count = int(off.sum())
        if count > max_off_fraction * off.size:
            y, x = (int(v) for v in np.argwhere(off)[0])
            allowed = (f"allowed {max_off_fraction:.2%}: {why}" if max_off_fraction
                       else f"allowed none: {why}" if threshold else "exact")
            problems.append(
                f"{count} of {off.size} pixels differ by more than {threshold}/255 "
                f"({allowed}); max difference {int(diff.max())}; first at x={x}, y={y} "
                f"(top row 0): expected {tuple(int(v) for v in expected[y, x])}, got "
                f"{tuple(int(v) for v in actual[y, x])}")
        mean = float(diff.mean())
        if max_mean is not None and mean >= max_mean:
            problems.append(f"mean difference {mean:.3f}/255 (allowed < {max_mean})")
    if not problems:
        return None
    out = Path(results_dir) if results_dir is not None else RESULTS_DIR
    paths = _failure_images(expected, actual, name, out)
    report = f"{name}: " + "; ".join(problems)
    FAILURES.append((name, report, {k: str(v) for k, v in paths.items()}))
    return report + f" (images in {out}/: {paths.get('side_by_side', paths['actual']).name})"


def assert_images_match(expected, actual, name="image", **kw):
    report = compare_images(expected, actual, name, **kw)
    if report is not None:
        raise ImageMismatch(report)


# -- the reference: Mesa's compatibility profile through PyOpenGL --------------
_egl = None


class _MesaEGL:
    """One EGL display on the surfaceless platform, PyOpenGL bound to it."""

    def __init__(self):
        if os.environ.get("PYOPENGL_PLATFORM", "egl") != "egl":
            raise RuntimeError("the Mesa reference needs PYOPENGL_PLATFORM=egl")
        os.environ["PYOPENGL_PLATFORM"] = "egl"
        os.environ.setdefault("EGL_PLATFORM", "surfaceless")
        import OpenGL
        if getattr(OpenGL, "ERROR_DEBUG_OUTPUT", False):
            import warnings
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                OpenGL.ERROR_DEBUG_OUTPUT = False
            if caught:
                raise RuntimeError(
                    "the Mesa reference needs PyOpenGL's glGetError checks: import "
                    "fixedfunc.testing before OpenGL, or set PYOPENGL_ERROR_DEBUG_OUTPUT=0")
        if not OpenGL.ERROR_CHECKING:
            raise RuntimeError("import OpenGL with ERROR_CHECKING on: PyOpenGL's EGL "
                               "module cannot be imported without it")
        from OpenGL import EGL, GL, GLU
        self.EGL, self.GL, self.GLU = EGL, GL, GLU
        self.display = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
        major, minor = EGL.EGLint(), EGL.EGLint()
        if not EGL.eglInitialize(self.display, ctypes.pointer(major), ctypes.pointer(minor)):
            raise RuntimeError("eglInitialize failed for the Mesa reference")

    def _config(self, samples):
        EGL = self.EGL
        attrs = [EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT,
                 EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8,
                 EGL.EGL_ALPHA_SIZE, 8, EGL.EGL_DEPTH_SIZE, 24,
                 EGL.EGL_STENCIL_SIZE, 8, EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT]
        if samples:
            attrs += [EGL.EGL_SAMPLE_BUFFERS, 1, EGL.EGL_SAMPLES, samples]
        attrs.append(EGL.EGL_NONE)
        configs = (EGL.EGLConfig * 1)()
        count = EGL.EGLint()
        EGL.eglChooseConfig(self.display, (EGL.EGLint * len(attrs))(*attrs), configs, 1,
                            ctypes.pointer(count))
        if count.value < 1:
            raise RuntimeError(f"no EGL config for the Mesa reference (samples={samples})")
        return configs[0]

    def run(self, fn, width, height, samples=0):
        """Call ``fn(GL, GLU)`` in a fresh compatibility context; its result."""
        EGL = self.EGL
        config = self._config(samples)
        surface = EGL.eglCreatePbufferSurface(
            self.display, config,
            (EGL.EGLint * 5)(EGL.EGL_WIDTH, width, EGL.EGL_HEIGHT, height, EGL.EGL_NONE))
        EGL.eglBindAPI(EGL.EGL_OPENGL_API)
        context = EGL.eglCreateContext(self.display, config, EGL.EGL_NO_CONTEXT, None)
        if not context or not EGL.eglMakeCurrent(self.display, surface, surface, context):
            raise RuntimeError("could not make a Mesa compatibility context current")
        try:
            return fn(self.GL, self.GLU)
        finally:
            EGL.eglMakeCurrent(self.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE,
                               EGL.EGL_NO_CONTEXT)
            EGL.eglDestroyContext(self.display, context)
            EGL.eglDestroySurface(self.display, surface)


def mesa():
    global _egl
    if _egl is None:
        from . import backends
        backends._switch_to(None)
        _egl = _MesaEGL()
    return _egl


def _read_top_down(GL, width, height):
    GL.glFinish()
    data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(height, width, 4)[::-1].copy()


def _prepare_mesa(GL, width, height):
    # What a fresh fixedfunc context starts with: the viewport covers the
    # frame and the frame is cleared to the default clear values.
    GL.glViewport(0, 0, width, height)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)


def _msaa_framebuffer(GL, width, height, samples):
    """A multisampled colour+depth/stencil FBO; Mesa's MSAA pbuffers do not resolve
    on glReadPixels, so the reference renders where fixedfunc does."""
    fbo = GL.glGenFramebuffers(1)
    color, depth = GL.glGenRenderbuffers(2)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, color)
    GL.glRenderbufferStorageMultisample(GL.GL_RENDERBUFFER, samples, GL.GL_RGBA8, width, height)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth)
    GL.glRenderbufferStorageMultisample(GL.GL_RENDERBUFFER, samples, GL.GL_DEPTH24_STENCIL8,
                                        width, height)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, color)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_STENCIL_ATTACHMENT,
                                 GL.GL_RENDERBUFFER, depth)
    return fbo


def render_mesa(scene, width, height, samples=0):
    """The scene through Mesa's fixed-function pipeline: uint8 (H, W, 4)."""
    from . import backends

    def run(GL, GLU):
        fbo = _msaa_framebuffer(GL, width, height, samples) if samples else None
        if fbo is not None:
            # Drawn as Mesa draws a multisampled window, first row at the top
            # (its sample pattern is then mirrored as in a window): clip
            # control makes the state tracker flip an FBO the same way.  (A
            # scene's own glViewport is taken as given: full-frame ones agree.)
            GL.glClipControl(GL.GL_UPPER_LEFT, GL.GL_NEGATIVE_ONE_TO_ONE)
        _prepare_mesa(GL, width, height)
        scene(GL, GLU)
        if fbo is not None:
            GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, fbo)
            GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, 0)
            GL.glBlitFramebuffer(0, 0, width, height, 0, 0, width, height,
                                 GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
            return _read_top_down(GL, width, height)[::-1].copy()  # (stored top row first)
        return _read_top_down(GL, width, height)

    backends._switch_to(None)
    return mesa().run(run, width, height)


def run_mesa(fn, width=16, height=16):
    """``fn(GL, GLU)`` on a fresh Mesa compatibility context; its result."""
    from . import backends
    backends._switch_to(None)
    return mesa().run(fn, width, height)


def render_fixedfunc(scene, width, height, backend="auto", samples=0):
    """The same scene through fixedfunc on a core profile: uint8 (H, W, 4)."""
    from . import gl, glu
    from .context import Context
    ctx = Context(width, height, backend=backend, samples=samples)
    try:
        with ctx:
            scene(gl, glu)
            return ctx.read_array()
    finally:
        ctx.release()


def run_fixedfunc(fn, backend="auto", width=16, height=16):
    from . import gl, glu
    from .context import Context
    ctx = Context(width, height, backend=backend)
    try:
        with ctx:
            return fn(gl, glu)
    finally:
        ctx.release()


def check_scene(scene, width=64, height=64, backend="auto", name=None, samples=0, **tolerances):
    """Render ``scene`` on Mesa and on fixedfunc and assert they match: bit for
    bit unless ``tolerances`` (compare_images's ``tol``, ``max_off_fraction``,
    ``max_mean``) allow more, with ``why``, their cause."""
    name = name or getattr(scene, "__name__", "scene")
    expected = render_mesa(scene, width, height, samples)
    actual = render_fixedfunc(scene, width, height, backend, samples)
    assert_images_match(expected, actual, f"{name}-{backend}", **tolerances)
    return expected, actual


# -- users' own tests: golden PNGs and Mesa as the reference (matplotlib's habits)
class BaselineMissing(ImageMismatch):
    """There is no baseline PNG to compare with: a missing baseline never passes."""


# Set by the pytest plugin's --fixedfunc-update-baselines; None: read
# FIXEDFUNC_UPDATE_BASELINES from the environment.
UPDATE_BASELINES = None

def update_baselines():
    """Whether baselines are being written (the plugin's option, or the
    FIXEDFUNC_UPDATE_BASELINES environment variable set to anything but 0)."""
    if UPDATE_BASELINES is not None:
        return bool(UPDATE_BASELINES)
    return os.environ.get("FIXEDFUNC_UPDATE_BASELINES", "0") not in ("", "0")


def _as_frame(frame):
    """A frame as uint8 (H, W, 4): an array (RGB or RGBA), a PIL image, a PNG
    path, or a fixedfunc Context (its current frame)."""
    from PIL import Image
    if hasattr(frame, "read_array"):
        frame = frame.read_array()
    elif isinstance(frame, (str, os.PathLike)):
        with Image.open(frame) as img:
            frame = np.asarray(img.convert("RGBA"))
    elif isinstance(frame, Image.Image):
        frame = np.asarray(frame.convert("RGBA"))
    frame = np.asarray(frame)
    if frame.dtype != np.uint8 or frame.ndim != 3 or frame.shape[-1] not in (3, 4):
        raise TypeError(f"a frame is uint8 (height, width, 3 or 4), not {frame.dtype} "
                        f"{frame.shape}")
    if frame.shape[-1] == 3:
        frame = np.concatenate([frame, np.full(frame.shape[:2] + (1,), 255, np.uint8)], -1)
    return frame


def _skip(message):
    try:
        import pytest
    except ImportError:
        import warnings
        warnings.warn(message, stacklevel=3)
        return
    pytest.skip(message)


def _caller_dir(depth):
    import sys
    return Path(sys._getframe(depth + 1).f_code.co_filename).resolve().parent


def _user_tol(tol):
    """A user's ``tol`` as compare_images takes it: the caller asked for it,
    which is its reason."""
    return {"tol": tol, "why": f"the caller's tol={tol}"} if tol else {}


def assert_render_matches(frame, baseline, tol=0, *, name=None, allow_blank=False,
                          results_dir=None):
    """Compare ``frame`` with the golden PNG ``baseline``, bit for bit unless ``tol``.

    ``frame``: a uint8 (H, W, 3|4) array, a PIL image, a PNG path or a fixedfunc
    Context (its frame).  ``baseline``: a PNG path; a relative one is taken from
    the calling file's folder (``"baselines/name.png"`` next to the test).
    ``tol``: the largest difference allowed in any channel, in 1/255 steps (0:
    exact).  A blank frame (one color) proves nothing and is refused unless
    ``allow_blank``.  A missing baseline fails; with ``--fixedfunc-update-baselines``
    (or ``FIXEDFUNC_UPDATE_BASELINES=1``) missing and differing baselines are
    written and the test is skipped, saying so: an update run never passes.  On a
    failure ``name.png``, ``name-expected.png``, ``name-failed-diff.png`` and
    ``name-side-by-side.png`` go to ``results_dir`` (default ``test-results/``,
    or ``FIXEDFUNC_RESULTS``).
    """
    __tracebackhide__ = True  # (pytest shows the test's line, not these)
    actual = _as_frame(frame)
    path = Path(baseline)
    if not path.is_absolute():
        path = _caller_dir(1) / path
    name = name or path.stem
    if not allow_blank and image_is_blank(actual):
        raise ImageMismatch(f"{name}: the frame is blank (one color): it proves nothing "
                            "(pass allow_blank=True if that is what is meant)")
    if not path.exists():
        if update_baselines():
            _save(actual, path)
            _skip(f"baseline written: {path}")
            return
        out = Path(results_dir) if results_dir is not None else RESULTS_DIR
        _save(actual, out / f"{name}.png")
        raise BaselineMissing(f"{name}: no baseline {path}; the frame is in {out / (name + '.png')}."
                              " Run pytest --fixedfunc-update-baselines (or set "
                              "FIXEDFUNC_UPDATE_BASELINES=1) to write it")
    expected = _as_frame(path)
    if update_baselines():
        if expected.shape != actual.shape or int(
                np.abs(expected.astype(np.int16) - actual.astype(np.int16)).max()) > tol:
            _save(actual, path)
            _skip(f"baseline updated: {path}")
        return
    report = compare_images(expected, actual, name, **_user_tol(tol), allow_blank=True,
                            results_dir=results_dir)
    if report is not None:
        raise ImageMismatch(report)


def import_legacy(name, gl=None):
    """A fresh import of the module ``name`` (``"myapp.render"``) whose
    ``OpenGL`` imports are fixedfunc's, as under ``fixedfunc run``: legacy code
    written against PyOpenGL (``from OpenGL.GL import *``) draws into the
    current fixedfunc context, unmodified.

    The module and every module of its top-level package it imports are
    imported anew; ``sys.modules`` is left as it was (the real PyOpenGL, and
    the package as imported elsewhere, are untouched).  ``gl`` picks the
    binding: fixedfunc's (None, or ``fixedfunc.gl``) or, given PyOpenGL's
    ``OpenGL.GL`` (as :func:`check_gl_equal` passes on its Mesa pass), the
    real PyOpenGL, so one test draws the same legacy module both ways::

        @check_gl_equal()
        def test_same_as_mesa(gl, glu):
            import_legacy("myapp.render", gl).draw()
    """
    import importlib
    import sys
    from . import gl as ff_gl
    from . import run
    if gl is not None and gl is not ff_gl and \
            not getattr(gl, "__name__", "").startswith("OpenGL"):
        raise TypeError(f"import_legacy: gl is fixedfunc.gl or PyOpenGL's OpenGL.GL, "
                        f"not {gl!r}")
    fixed = gl is None or gl is ff_gl
    top = name.split(".")[0]

    def ours(key):
        return key == top or key.startswith(top + ".") or (
            fixed and (key == "OpenGL" or key.startswith("OpenGL.")))
    saved = {key: mod for key, mod in sys.modules.items() if ours(key)}
    for key in saved:
        del sys.modules[key]
    finder = None
    if fixed:
        finder = run.OpenGLFinder()
        sys.meta_path.insert(0, finder)
    try:
        return importlib.import_module(name)
    finally:
        if finder is not None:
            sys.meta_path.remove(finder)
        for key in [key for key in sys.modules if ours(key)]:
            del sys.modules[key]
        sys.modules.update(saved)


def check_gl_equal(reference="mesa", *, width=64, height=64, tol=0, backend="auto",
                   samples=0, allow_blank=False):
    """Decorate ``test(gl, glu, ...)``: its scene is drawn through fixedfunc and
    through Mesa's compatibility profile (PyOpenGL, an EGL pbuffer), and the two
    frames must match (bit for bit unless ``tol``, the largest channel difference
    allowed).  The scene may use only names both ``OpenGL.GL`` and ``fixedfunc.gl``
    have.  Without PyOpenGL or Mesa's EGL the test is skipped, saying which.
    Further parameters of the test (fixtures, parametrize) pass through."""
    import functools
    import inspect
    if reference != "mesa":
        raise ValueError(f"check_gl_equal: the reference is 'mesa', not {reference!r}")

    def decorate(test):
        sig = inspect.signature(test)
        params = list(sig.parameters.values())
        if len(params) < 2:
            raise TypeError(f"{test.__name__} takes (gl, glu, ...) to draw its scene")

        @functools.wraps(test)
        def wrapper(*args, **kwargs):
            __tracebackhide__ = True
            try:
                import OpenGL  # noqa: F401
            except ImportError:
                _skip("check_gl_equal needs PyOpenGL for the Mesa reference "
                      "(pip install PyOpenGL)")
                return
            name = test.__name__ + "".join(f"-{v}" for v in kwargs.values()
                                           if isinstance(v, (str, int, float)))
            try:
                mesa()
            except (RuntimeError, OSError, ImportError, AttributeError) as exc:
                _skip(f"check_gl_equal: no Mesa reference here: {exc}")
                return
            expected = render_mesa(lambda GL, GLU: test(GL, GLU, *args, **kwargs),
                                   width, height, samples)
            actual = render_fixedfunc(lambda gl, glu: test(gl, glu, *args, **kwargs),
                                      width, height, backend, samples)
            report = compare_images(expected, actual, name, **_user_tol(tol),
                                    allow_blank=allow_blank)
            if report is not None:
                raise ImageMismatch(report + " (expected: Mesa)")

        wrapper.__signature__ = sig.replace(parameters=params[2:])
        del wrapper.__wrapped__  # pytest reads __wrapped__'s signature otherwise
        return wrapper
    return decorate
