"""``fixedfunc run``: a legacy PyOpenGL program, unchanged, on fixedfunc.

An import hook (a ``sys.meta_path`` finder, :class:`OpenGLFinder`) answers
every import of ``OpenGL`` and its modules with fixedfunc's: ``OpenGL.GL``
(and ``OpenGL.GL.shaders``, ``OpenGL.GL.ARB.*``, ``OpenGL.raw.GL...``) is
fixedfunc.gl, ``OpenGL.GLU`` fixedfunc.glu, ``OpenGL.GLUT`` fixedfunc.glut,
``OpenGL.error.GLError`` is :class:`fixedfunc.GLError`, and the package's
flags (``OpenGL.ERROR_CHECKING``...) are fixedfunc's.  A name fixedfunc lacks
fails with an error that names it; :func:`main` turns that into one line.

The program runs as ``__main__`` with ``sys.argv = [SCRIPT, ARGS...]``;
GLUT runs in a window, or headless (see fixedfunc.glut) when asked or when
there is no display.  Its own exceptions print its own traceback, without
fixedfunc's frames.
"""
import importlib.abc
import importlib.machinery
import os
import re
import sys
import types

#: ``OpenGL.__version__`` as programs see it.
PYOPENGL_VERSION = "3.1.7"

# PyOpenGL's package flags (OpenGL/__init__.py) and their defaults.  All but
# ERROR_CHECKING are kept and have no effect.
FLAGS = {
    "ERROR_LOGGING": False, "ERROR_ON_COPY": False, "ARRAY_SIZE_CHECKING": True,
    "STORE_POINTERS": True, "WARN_ON_FORMAT_UNAVAILABLE": False,
    "FORWARD_COMPATIBLE_ONLY": False, "SIZE_1_ARRAY_UNPACK": True, "USE_ACCELERATE": True,
    "CONTEXT_CHECKING": False, "ERROR_DEBUG_OUTPUT": True, "FULL_LOGGING": False,
    "ALLOW_NUMPY_SCALARS": False, "UNSIGNED_BYTE_IMAGES_AS_STRING": True,
    "MODULE_ANNOTATIONS": False, "TYPE_ANNOTATIONS": False,
}

_GL_PACKAGES = {"GL", "GLU", "GLUT"}
# Folders of OpenGL.GL (and OpenGL.raw.GL) that hold extension modules.
_EXTENSION_DIR = re.compile(r"[A-Z][A-Z0-9_]*$")
_MODULE_NAME = re.compile(r"[a-z_][a-z0-9_]*$|GL_[0-9]_[0-9]$")


class MissingName(AttributeError):
    """A name a program uses that fixedfunc does not have (yet)."""

    def __init__(self, message, *, name=None, module=None):
        super().__init__(message)
        self.missing, self.module = name, module


class MissingModule(ImportError):
    """A module of PyOpenGL's that fixedfunc does not have (yet)."""

    def __init__(self, message, *, name=None):
        super().__init__(message, name=name)


Missing = (MissingName, MissingModule)


def missing_message(module, name):
    return (f"fixedfunc has no {module}.{name} yet; `fixedfunc check SCRIPT` lists every "
            "name a program uses that fixedfunc lacks")


# -- the modules a program imports ----------------------------------------------------------
def _namespace(kind):
    """The public names of fixedfunc's module behind OpenGL.GL / GLU / GLUT."""
    import importlib
    module = importlib.import_module({"GL": "fixedfunc.gl", "GLU": "fixedfunc.glu",
                                      "GLUT": "fixedfunc.glut"}[kind])
    names = getattr(module, "__all__", None)
    if names is None:
        prefix = {"GL": ("gl", "GL"), "GLU": ("glu", "GLU"), "GLUT": ("glut", "GLUT")}[kind]
        names = [n for n in vars(module) if n.startswith(prefix)]
    return {n: getattr(module, n) for n in names}


def namespace(kind):
    """What ``from OpenGL.<kind> import *`` gives under ``fixedfunc run``:
    fixedfunc's names, plus what PyOpenGL's star imports carry along that
    programs lean on (``except GLError`` after ``from OpenGL.GL import *``;
    ``sys`` and ``ctypes`` after ``from OpenGL.GLUT import *``)."""
    import ctypes
    ns = {"ctypes": ctypes}
    if kind in ("GL", "GLU"):
        ns.update({n: v for n, v in vars(_errors()).items()
                   if n in ("Error", "GLError", "GLerror", "GLUError", "GLUerror",
                            "GLUTError", "GLUTerror")})
    if kind == "GLUT":
        import logging
        import traceback
        ns.update(sys=sys, os=os, traceback=traceback, logging=logging, HAVE_FREEGLUT=True)
        try:
            from fixedfunc import pytypes
        except ImportError:
            pytypes = None
        if pytypes is not None:
            names = getattr(pytypes, "__all__", [n for n in vars(pytypes) if not n.startswith("_")])
            ns.update({n: getattr(pytypes, n) for n in names})
    ns.update(_namespace(kind))
    return ns


class _Proxy(types.ModuleType):
    """A module with fixedfunc's names whose missing names fail clearly."""

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        raise MissingName(missing_message(self.__name__, name), name=name, module=self.__name__)


class _OpenGLPackage(_Proxy):
    """The ``OpenGL`` package: its flags; ERROR_CHECKING is fixedfunc's."""

    @property
    def ERROR_CHECKING(self):
        import fixedfunc
        return fixedfunc.ERROR_CHECKING

    @ERROR_CHECKING.setter
    def ERROR_CHECKING(self, value):
        import fixedfunc
        fixedfunc.ERROR_CHECKING = bool(value)


_ERRORS = None


def _errors():
    """OpenGL.error: one module object, so every import form sees the same classes."""
    global _ERRORS
    if _ERRORS is None:
        _ERRORS = _error_module("OpenGL.error")
    return _ERRORS


def _error_module(name):
    import fixedfunc
    from fixedfunc import errors
    mod = _Proxy(name)

    NullFunctionError = errors.NullFunctionError  # (absentgl's null functions raise it)

    class CopyError(errors.Error):
        """An array had to be copied (PyOpenGL's ERROR_ON_COPY)."""

    class NoContext(errors.Error):
        """A GL call without a current context."""

    from .glu_nurbs import GLUError  # (what gluNurbsCurve/gluNurbsSurface raise)

    class GLUTError(errors.Error):
        """A GLUT error."""

    for cls in (NullFunctionError, CopyError, NoContext, GLUTError):
        cls.__module__ = name
    mod.__dict__.update(
        Error=fixedfunc.Error, GLError=fixedfunc.GLError, GLerror=fixedfunc.GLError,
        NullFunctionError=NullFunctionError, CopyError=CopyError, NoContext=NoContext,
        GLUError=GLUError, GLUerror=GLUError, GLUTError=GLUTError, GLUTerror=GLUTError)
    return mod


def _kind_of(parts):
    """Which fixedfunc namespace a dotted OpenGL module name maps to, or None.

    ``parts`` is the name without the leading ``OpenGL``."""
    if parts and parts[0] == "raw":
        parts = parts[1:]
    if not parts or parts[0] not in _GL_PACKAGES:
        return None
    kind, rest = parts[0], parts[1:]
    if kind == "GL":
        # OpenGL.GL.shaders, OpenGL.GL.ARB.vertex_buffer_object, OpenGL.GL.VERSION.GL_1_5...
        if len(rest) == 1 and not (_MODULE_NAME.match(rest[0]) or _EXTENSION_DIR.match(rest[0])):
            return None
        if len(rest) == 2 and not (_EXTENSION_DIR.match(rest[0]) and _MODULE_NAME.match(rest[1])):
            return None
        if len(rest) > 2:
            return None
    elif rest and not (len(rest) == 1 and _MODULE_NAME.match(rest[0])):
        return None
    return kind


def build_module(name):
    """The module object ``fixedfunc run`` gives for ``import <name>``, or
    None when it has none (then the import fails clearly)."""
    parts = name.split(".")[1:]
    if not parts:
        mod = _OpenGLPackage(name)
        mod.__dict__.update(FLAGS)
        mod.__version__ = PYOPENGL_VERSION
        mod.version = types.SimpleNamespace(__version__=PYOPENGL_VERSION)
        mod.__path__ = []
        return mod
    if parts == ["error"]:
        return _errors()
    if parts in (["arrays"], ["raw"]):
        mod = _Proxy(name)
        mod.__path__ = []
        return mod
    kind = _kind_of(parts)
    if kind is None:
        return None
    mod = _Proxy(name)
    mod.__dict__.update(namespace(kind))
    if parts == ["GL", "shaders"]:  # PyOpenGL's helpers too (compileShader...)
        from . import glsl
        mod.__dict__.update({n: getattr(glsl, n) for n in glsl.SHADERS_HELPERS})
    if parts[-2:-1] == ["ARB"]:  # OpenGL.GL.ARB.shader_objects and friends: the ARB names
        from . import glsl
        mod.__dict__.update(glsl.ARB)
    if parts[-2:] == ["EXT", "fog_coord"]:  # (glFogCoordfEXT...: foggl.py)
        from .foggl import EXT_NAMES
        mod.__dict__.update(EXT_NAMES)
    if len(parts) == 3:  # the enums and functions an extension adds under its suffix
        from . import gl
        mod.__dict__.update(gl._EXTENSION_NAMES.get(tuple(parts[1:]), {}))
    if parts[-2:] == ["EXT", "texture_compression_s3tc"]:  # (DDS loaders' formats)
        from .texture import S3TC_NAMES
        mod.__dict__.update(S3TC_NAMES)
    mod.__all__ = sorted(n for n in mod.__dict__ if not n.startswith("_"))
    mod.__path__ = []
    return mod


class OpenGLFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Answers ``import OpenGL...`` with fixedfunc's modules."""

    def find_spec(self, fullname, path=None, target=None):
        if fullname != "OpenGL" and not fullname.startswith("OpenGL."):
            return None
        parts = fullname.split(".")
        if len(parts) > 1 and parts[-1].startswith(("gl", "GL_", "GLU_", "GLUT_")) and \
                not _EXTENSION_DIR.match(parts[-1]) and parts[-1] not in _GL_PACKAGES and \
                not re.match(r"GL_[0-9]_[0-9]$", parts[-1]):
            # ``from OpenGL.GL import glFoo`` asks for a submodule glFoo
            # first; there is none (the name is reported as missing).
            return None
        return importlib.machinery.ModuleSpec(fullname, self, is_package=True)

    def create_module(self, spec):
        mod = build_module(spec.name)
        if mod is None:
            raise MissingModule(f"fixedfunc has no module {spec.name} yet (it provides "
                                "OpenGL, OpenGL.GL, OpenGL.GLU, OpenGL.GLUT, OpenGL.error, "
                                "OpenGL.arrays and OpenGL.GL's extension modules)",
                                name=spec.name)
        return mod

    def exec_module(self, module):
        pass


def install():
    """Put the hook first on sys.meta_path (dropping any real OpenGL
    modules already imported).  Returns the finder."""
    for name in [n for n in sys.modules if n == "OpenGL" or n.startswith("OpenGL.")]:
        del sys.modules[name]
    for finder in sys.meta_path:
        if isinstance(finder, OpenGLFinder):
            return finder
    finder = OpenGLFinder()
    sys.meta_path.insert(0, finder)
    return finder


def uninstall():
    sys.meta_path[:] = [f for f in sys.meta_path if not isinstance(f, OpenGLFinder)]
    for name in [n for n in sys.modules if n == "OpenGL" or n.startswith("OpenGL.")]:
        del sys.modules[name]


# -- running a program ------------------------------------------------------------------------
_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))
_GL_NAME = re.compile(r"(gl|glu|glut)[A-Z]\w*$|(GL|GLU|GLUT)_\w+$")


def _is_internal(filename):
    if filename.startswith("<checked ") or filename.startswith("<frozen "):
        return True
    path = os.path.abspath(filename)
    return path.startswith(_PACKAGE_DIR + os.sep) or filename == __file__


def _program_frames(tb):
    """The traceback's frames outside fixedfunc (and Python's runpy)."""
    import traceback
    return [f for f in traceback.extract_tb(tb) if not _is_internal(f.filename)]


def _where(exc, script):
    frames = _program_frames(exc.__traceback__)
    if frames:
        f = frames[-1]
        return f"{os.path.relpath(f.filename)}:{f.lineno}"
    return os.path.relpath(script)


def print_program_traceback(exc, file=sys.stderr):
    """The program's traceback, with fixedfunc's own frames left out."""
    import traceback
    te = traceback.TracebackException.from_exception(exc)
    for item in _chain(te):
        item.stack = traceback.StackSummary.from_list(
            [f for f in item.stack if not _is_internal(f.filename)])
    print("".join(te.format()), end="", file=file)


def _chain(te):
    seen = set()
    while te is not None and id(te) not in seen:
        seen.add(id(te))
        yield te
        te = te.__cause__ or te.__context__


def _missing_line(exc, script):
    """One line for a name or module fixedfunc lacks, or None."""
    if isinstance(exc, Missing):
        return f"{_where(exc, script)}: {exc.args[0]}"
    if isinstance(exc, ImportError) and (exc.name or "").split(".")[0] == "OpenGL":
        m = re.match(r"cannot import name '([^']+)' from '([^']+)'", str(exc))
        if m:
            return f"{_where(exc, script)}: {missing_message(m.group(2), m.group(1))}"
    if isinstance(exc, NameError) and _GL_NAME.match(getattr(exc, "name", "") or ""):
        name = exc.name
        module = ("OpenGL.GLUT" if name.lower().startswith("glut") else
                  "OpenGL.GLU" if name.lower().startswith("glu") else "OpenGL.GL")
        return f"{_where(exc, script)}: {missing_message(module, name)}"
    return None


def run_script(script, args, *, mode="auto", frames=None, out=None, size=None,
               backend="auto", seed=None, alpha=False):
    """Run ``script`` as ``__main__`` under the hook; returns the exit status.

    ``out``: a PNG path; with ``{frame}`` in it every frame is written
    (``out.format(frame=i)``), otherwise the last frame.  The PNGs are opaque
    RGB, as a window shows the frame, unless ``alpha`` (RGBA).
    """
    import runpy

    import fixedfunc
    from fixedfunc import glut

    if not os.path.isfile(script):
        print(f"fixedfunc run: no such script: {script}", file=sys.stderr)
        return 2
    if mode == "window" and not glut._display_present():
        print("fixedfunc run: no display for a window: run with --headless, or under "
              "xvfb-run", file=sys.stderr)
        return 1
    if seed is not None:
        import random
        random.seed(seed)
        try:
            import numpy
            numpy.random.seed(seed)
        except ImportError:
            pass
    last = {}
    keep_every = out is not None and "{frame" in out
    if out is not None:
        try:
            check_writable(out.format(frame=0) if keep_every else out)
        except OutputError as exc:
            print(f"fixedfunc run: {exc}", file=sys.stderr)
            return 1
        except (ValueError, IndexError, KeyError) as exc:
            print(f"fixedfunc run: --out {out!r} is not a frame pattern ({exc}); write "
                  "{frame} or {frame:03d}", file=sys.stderr)
            return 2

    from fixedfunc.progress import Progress
    progress = Progress(frames, lines=False) if frames and frames > 1 else None
    if progress is not None and not progress.tty:
        progress = None

    def on_frame(index, rgba):
        if progress is not None:
            progress.step(f"frame {index}")
        if out is None:
            return
        if keep_every:
            try:
                _save(rgba, out.format(frame=index), alpha)
            except OutputError as exc:
                print(f"fixedfunc run: {exc}", file=sys.stderr)
                raise SystemExit(1) from None
        else:
            last["image"] = rgba

    glut._reset()
    glut.configure(mode=mode, frames=frames, size=size, backend=backend,
                   on_frame=on_frame if out is not None or progress is not None else None)
    install()
    saved_argv, saved_path = sys.argv[:], sys.path[:]
    sys.argv = [script, *args]
    sys.path.insert(0, os.path.dirname(os.path.abspath(script)))
    status = 0
    try:
        runpy.run_path(script, run_name="__main__")
    except SystemExit as exc:
        status = _exit_status(exc)
    except fixedfunc.BackendUnavailable as exc:
        print(f"fixedfunc run: {exc}", file=sys.stderr)
        status = 1
    except SyntaxError as exc:
        where = f"{os.path.relpath(exc.filename or script)}:{exc.lineno}"
        code = f": {exc.text.strip()}" if exc.text else ""
        print(f"fixedfunc run: {where}: SyntaxError: {exc.msg}{code} (the program does not "
              "compile)", file=sys.stderr)
        status = 1
    except KeyboardInterrupt:
        status = 130
    except BaseException as exc:  # noqa: BLE001 the program's own error: its traceback, exit 1
        line = _missing_line(exc, script)
        if line is not None:
            print(f"fixedfunc run: {line}", file=sys.stderr)
        elif isinstance(exc, ModuleNotFoundError) and exc.name:
            print(f"fixedfunc run: {_where(exc, script)}: the program imports {exc.name}, "
                  f"which is not installed (pip install {exc.name.split('.')[0]})",
                  file=sys.stderr)
        else:
            print_program_traceback(exc)
        status = 1
    finally:
        sys.argv, sys.path[:] = saved_argv, saved_path
        try:
            glut._reset()
        except BaseException:  # noqa: BLE001 tearing down after the program's own failure
            pass
        glut.configure(on_frame=None, frames=None, size=None, mode="auto")
        uninstall()
        if progress is not None:
            progress.close()
    if out is not None and not keep_every:
        if "image" in last:
            try:
                _save(last["image"], out, alpha)
            except OutputError as exc:
                print(f"fixedfunc run: {exc}", file=sys.stderr)
                return 1
        elif status == 0:
            print(f"fixedfunc run: the program showed no frame, so {out} was not written "
                  "(a frame is a glutSwapBuffers, or a single-buffered display callback)",
                  file=sys.stderr)
            status = 1
    return status


def _exit_status(exc):
    code = exc.code
    if code is None:
        return 0
    if isinstance(code, int):
        return code
    print(code, file=sys.stderr)
    return 1


class OutputError(OSError):
    """A PNG that cannot be written, said in one line."""


def _why_unwritable(exc, path):
    folder = os.path.dirname(os.path.abspath(path))
    while folder and not os.path.exists(folder):
        folder = os.path.dirname(folder)
    if folder and not os.path.isdir(folder):
        return f"{folder} is a file, not a folder"
    return exc.strerror or str(exc)


def save_png(rgba, path, alpha=False):
    """Write an RGBA frame as a PNG, making its folder: opaque RGB unless
    ``alpha``.  Raises OutputError with one line saying why it cannot."""
    from PIL import Image
    path = os.fspath(path)
    img = Image.fromarray(rgba, "RGBA")
    try:
        folder = os.path.dirname(path)
        if folder:
            os.makedirs(folder, exist_ok=True)
        (img if alpha else img.convert("RGB")).save(path, format="PNG")
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {_why_unwritable(exc, path)}") from None


def check_writable(path):
    """Fail early, before a program runs, for an --out that cannot be written:
    its folder is a file, or cannot be made or written."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {_why_unwritable(exc, path)}") from None
    if not os.access(folder, os.W_OK) or os.path.isdir(path):
        why = "it is a folder" if os.path.isdir(path) else f"{folder} is not writable"
        raise OutputError(f"cannot write {path}: {why}")


_save = save_png
