"""The on-disk program cache: linked programs kept as GL program binaries.

Where the driver offers program binaries (``GL_NUM_PROGRAM_BINARY_FORMATS``
above 0: on Mesa 22.3 only while its own shader disk cache is on), a program
the cache compiled is saved with ``glGetProgramBinary``, and a later process
asking for the same key loads it with ``glProgramBinary`` instead of
generating its GLSL and compiling it.  An entry is named by a hash of all
that decides its code: the layout of these files, fixedfunc's version, what
generates the GLSL (the size and modification time of each of fixedfunc's
modules and of each chunk in ``shaders/``, taken once a process),
``GL_RENDERER``, ``GL_VERSION``, ``GL_VENDOR``, the binary formats, the
library of the GL entry points, the state key and the matrix slots.

A file is ``MAGIC``, the SHA-256 of the rest, then a header (JSON: the same
identity, the binary's format and the table of the program's uniforms and
attributes as moderngl describes them) and the binary.  Loading checks the
checksum, that the header names this program in this driver, that
``glProgramBinary`` links (``GL_LINK_STATUS``) and that every uniform and
attribute has the location the table says; anything else rejects the entry
(``disk_rejected``): the program is compiled from its sources and the entry
written again.  Writes go to a temporary file renamed over the entry; an
unreadable or unwritable folder only costs the cache (no error).

The folder is bounded: ``FIXEDFUNC_PROGRAM_CACHE_MAX_SIZE`` bytes of
entries (a number, with an optional ``K``, ``M`` or ``G`` suffix: KiB, MiB,
GiB; 64M unless set, or where set to anything else).  A write that takes
the entries past it removes the least recently used ones (by modification
time, which loading an entry renews) until they fit again.  The total is
counted by scanning the folder at the first write of a process, then kept
up to date by what it writes: a write rescans only when the count passes
the bound (other processes may have written or removed entries meanwhile).

The cache is off unless ``FIXEDFUNC_PROGRAM_CACHE`` turns it on: ``1`` (or
``on``, ``true``, ``yes``) keeps the entries in ``fixedfunc/programs`` in
``$XDG_CACHE_HOME`` (else ``~/.cache``), any other value but ``0``,
``off``, ``false``, ``no`` or empty names the folder.  Off by default, as
it cuts nothing measurable on Mesa 22.3 (README, Performance): Mesa's own
cache already spares the compile, and the one link each moderngl program
object needs (below) costs what loading a binary saves.

moderngl builds programs only from sources, so a loaded program is a
moderngl Program made from a one-line vertex stage (a stand-in) whose GL
program object then receives the binary, its member table (the uniforms and
attributes moderngl found when the program was first compiled) put back from
the entry.  The stand-in's shader stays attached, so such a program is
linked again by loading its binary again (program.ProgramBase.relink),
never by ``glLinkProgram``.
"""
import ctypes
import hashlib
import json
import os
import struct
import tempfile
from pathlib import Path

from .constants import (
    GL_LINK_STATUS as _GL_LINK_STATUS,
    GL_NUM_PROGRAM_BINARY_FORMATS as _GL_NUM_PROGRAM_BINARY_FORMATS,
    GL_PROGRAM_BINARY_FORMATS as _GL_PROGRAM_BINARY_FORMATS,
    GL_PROGRAM_BINARY_LENGTH as _GL_PROGRAM_BINARY_LENGTH,
)

MAGIC = b"FFPROG1\n"
LAYOUT = 1  # (the file's layout: part of every entry's name)
_OFF = ("0", "off", "false", "no", "")
_ON = ("1", "on", "true", "yes")
_STAND_IN = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n"
_MEMBER_SKIP = ("program_obj", "ctx", "extra")
DEFAULT_MAX_SIZE = 64 << 20
_UNITS = {"K": 1 << 10, "M": 1 << 20, "G": 1 << 30}


def max_size(environ=os.environ):
    """The bound on the entries' total size, in bytes
    (FIXEDFUNC_PROGRAM_CACHE_MAX_SIZE; see the module's text)."""
    value = environ.get("FIXEDFUNC_PROGRAM_CACHE_MAX_SIZE", "").strip().upper()
    unit = _UNITS.get(value[-1:], 1)
    digits = value[:-1] if unit != 1 else value
    if not digits.isdigit() or int(digits) <= 0:
        return DEFAULT_MAX_SIZE
    return int(digits) * unit


def evict(folder, limit):
    """Remove the least recently used entries (oldest modification time
    first) of ``folder`` until their total size is at most ``limit``; the
    total left, and how many were removed."""
    entries = []
    try:
        with os.scandir(folder) as it:
            for entry in it:
                if entry.name.endswith(".bin"):
                    try:
                        st = entry.stat()
                    except OSError:
                        continue  # (removed meanwhile)
                    entries.append((st.st_mtime_ns, entry.name, st.st_size))
    except OSError:
        return 0, 0
    total = sum(size for _, _, size in entries)
    removed = 0
    if total > limit:
        for _, name, size in sorted(entries):
            try:
                os.unlink(os.path.join(folder, name))
            except FileNotFoundError:
                pass  # (another process removed it: it counts as gone)
            except OSError:
                continue
            total -= size
            removed += 1
            if total <= limit:
                break
    return total, removed


def cache_dir(environ=os.environ):
    """The folder of the entries, or None when the cache is off."""
    value = environ.get("FIXEDFUNC_PROGRAM_CACHE")
    if value is None or value.strip().lower() in _OFF:
        return None
    if value.strip().lower() not in _ON:
        return Path(value)
    base = environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "fixedfunc" / "programs"


_files_hash = None  # (taken once a process: the files of the code it runs)


def _files():
    """A hash of (name, size, modification time) of every module of
    fixedfunc (any of them may write GLSL: #define blocks, a feature's
    chunks) and of every chunk in shaders/: an edit anywhere names other
    entries.  Python trusts its bytecode cache on the same test (in
    seconds; here nanoseconds).  Reading the chunks to hash their texts
    would cost what composing a program does (1.5-2 ms a process)."""
    global _files_hash
    if _files_hash is None:
        from . import __version__, program
        h = hashlib.sha256(__version__.encode())
        for folder, suffix in ((os.path.dirname(os.path.abspath(__file__)), ".py"),
                               (str(program._shader_dir()), ".glsl")):
            h.update(f"{folder}\0".encode())
            for entry in sorted(os.scandir(folder), key=lambda e: e.name):
                if entry.name.endswith(suffix):
                    st = entry.stat()
                    h.update(f"{entry.name}\0{st.st_size}\0{st.st_mtime_ns}\0".encode())
        _files_hash = h.hexdigest()
    return _files_hash


def generator_hash():
    """The hash of what the generated GLSL comes from (:func:`_files`), and
    of the texts of chunks replaced in program.load_chunk's cache, as tests
    do (not read from their files)."""
    from . import program
    files = program._chunk_files
    replaced = sorted((name, text) for name, text in program._chunk_cache.items()
                      if files.get(name) is not text)
    if not replaced:
        return _files()
    h = hashlib.sha256(_files().encode())
    for name, text in replaced:
        h.update(name.encode() + b"\0" + text.encode() + b"\0")
    return h.hexdigest()


class _DlInfo(ctypes.Structure):
    _fields_ = [("dli_fname", ctypes.c_char_p), ("dli_fbase", ctypes.c_void_p),
                ("dli_sname", ctypes.c_char_p), ("dli_saddr", ctypes.c_void_p)]


def _library(function):
    """The shared library a GL entry point lives in (dladdr), or None:
    OSMesa's driver refuses the binaries EGL's writes (every entry
    rejected, measured), though both report the same renderer strings, so
    that without it the two backends' entries would replace each other for
    ever; their entry points come from libglapi and glvnd's libGLdispatch."""
    try:
        info = _DlInfo()
        address = ctypes.cast(function, ctypes.c_void_p)
        if ctypes.CDLL(None).dladdr(address, ctypes.byref(info)) and info.dli_fname:
            return os.path.basename(info.dli_fname.decode(errors="replace"))
    except (OSError, AttributeError, TypeError):
        pass
    return None


def _canon(value):
    """A state key as JSON-able data that is the same in every process
    (namedtuples by type and field, sets sorted)."""
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    if isinstance(value, tuple) and hasattr(value, "_fields"):
        return [type(value).__name__] + [_canon(v) for v in value]
    if isinstance(value, (tuple, list)):
        return [_canon(v) for v in value]
    if isinstance(value, (set, frozenset)):
        return ["set"] + sorted((_canon(v) for v in value), key=json.dumps)
    raise TypeError(f"no canonical form for {type(value).__name__} in a state key")


class DiskCache:
    """The entries of one context's programs (see the module's text)."""

    def __init__(self, mgl, raw, folder):
        self.mgl, self.raw, self.folder = mgl, raw, folder
        self.hits = self.misses = self.rejected = self.writes = 0
        self.evicted = 0  # (entries this cache removed to stay within max_size)
        self.formats = ()
        self.max_size = max_size()
        self._total = None  # (the entries' total size as last counted, plus writes since)
        fns = (raw.glGetProgramiv, raw.glGetProgramBinary, raw.glProgramBinary,
               raw.glGetUniformLocation, raw.glGetAttribLocation)
        if folder is None or not all(fns):
            return
        (n,) = raw.get_integers(_GL_NUM_PROGRAM_BINARY_FORMATS)
        if n > 0:
            self.formats = tuple(raw.get_integers(_GL_PROGRAM_BINARY_FORMATS, n))
        info = mgl.info
        self._identity = {"layout": LAYOUT, "renderer": info.get("GL_RENDERER"),
                          "version": info.get("GL_VERSION"), "vendor": info.get("GL_VENDOR"),
                          "formats": list(self.formats),
                          "library": _library(raw.glProgramBinary)}

    @property
    def enabled(self):
        """A folder is set and the driver offers a binary format."""
        return bool(self.formats)

    def entry(self, key, matrix_slots):
        """The identity of ``key``'s entry (its file's name is its hash), or
        None where the cache is off or the key has no canonical form."""
        if not self.formats:
            return None
        from . import __version__
        try:
            canon = _canon(key)
        except TypeError:
            return None
        return dict(self._identity, fixedfunc=__version__, generator=generator_hash(),
                    key=canon, slots=int(matrix_slots))

    def _path(self, header):
        digest = hashlib.sha256(json.dumps(header, sort_keys=True).encode()).hexdigest()
        return self.folder / f"{digest}.bin"

    # -- loading ------------------------------------------------------------
    def load(self, header):
        """(moderngl Program, has_geometry, (format, binary)) from the entry
        ``header`` names, or None: a miss, or a rejected entry (compile it,
        then :meth:`store` it)."""
        path = self._path(header)
        try:
            data = path.read_bytes()
        except OSError:
            self.misses += 1
            return None
        made = self._from_entry(data, header)
        if made is None:
            self.rejected += 1
        else:
            self.hits += 1
            try:
                os.utime(path)  # (used now: the last to be evicted)
            except OSError:
                pass
        return made

    def _from_entry(self, data, header):
        if len(data) < len(MAGIC) + 36 or not data.startswith(MAGIC):
            return None
        body = data[len(MAGIC) + 32:]
        if hashlib.sha256(body).digest() != data[len(MAGIC):len(MAGIC) + 32]:
            return None
        (size,) = struct.unpack_from("<I", body)
        try:
            saved = json.loads(body[4:4 + size].decode())
        except ValueError:
            return None
        binary = body[4 + size:]
        if not isinstance(saved, dict) or saved.get("id") != header \
                or saved.get("format") not in self.formats or not binary:
            return None
        return self._link(saved, saved["format"], binary)

    def _link(self, saved, fmt, binary):
        """The stand-in program given ``binary``, its members put back."""
        import _moderngl
        raw = self.raw
        prog = self.mgl.program(vertex_shader=_STAND_IN)
        ok = False
        try:
            glo = prog.glo
            raw.glProgramBinary(glo, fmt, binary, len(binary))
            status = (ctypes.c_int * 1)()
            raw.glGetProgramiv(glo, _GL_LINK_STATUS, status)
            if raw.glGetError() or not status[0]:
                return None
            members = {}
            for name, kind, fields in saved["members"]:
                cls = {"Uniform": _moderngl.Uniform, "Attribute": _moderngl.Attribute}[kind]
                member = cls()
                for field, value in fields.items():
                    setattr(member, field, value)
                member.program_obj = glo
                if kind == "Uniform":
                    member.ctx = self.mgl.mglo
                    where = raw.glGetUniformLocation(glo, name.encode())
                else:
                    where = raw.glGetAttribLocation(glo, name.encode())
                if where != member.location:
                    return None
                members[name] = member
            prog._members = members
            prog._attribute_locations = {n: m.location for n, m in members.items()
                                         if isinstance(m, _moderngl.Attribute)}
            prog._attribute_types = {members[n].location: members[n]
                                     for n in prog._attribute_locations}
            prog._geom = tuple(saved["geom"])
            prog._is_transform = False
            ok = True
            return prog, bool(saved["geometry"]), (fmt, binary)
        except (KeyError, TypeError, ValueError, AttributeError):
            return None
        finally:
            if not ok:
                raw.glGetError()  # (what a refused binary left)
                prog.release()

    # -- writing ------------------------------------------------------------
    def store(self, header, prog, has_geometry):
        """Save ``prog``, just compiled, as the entry ``header`` names."""
        import _moderngl
        members = []
        for name, member in prog._members.items():
            kind = type(member).__name__
            if not isinstance(member, (_moderngl.Uniform, _moderngl.Attribute)):
                return  # (a member this table cannot describe: not cached)
            members.append([name, kind, {k: v for k, v in vars(member).items()
                                         if k not in _MEMBER_SKIP}])
        raw = self.raw
        length = (ctypes.c_int * 1)()
        raw.glGetProgramiv(prog.glo, _GL_PROGRAM_BINARY_LENGTH, length)
        if raw.glGetError() or length[0] <= 0:
            return
        buf = ctypes.create_string_buffer(length[0])
        got, fmt = (ctypes.c_int * 1)(), (ctypes.c_uint * 1)()
        raw.glGetProgramBinary(prog.glo, length[0], got, fmt, buf)
        if raw.glGetError() or got[0] <= 0:
            return
        saved = {"id": header, "format": fmt[0], "members": members,
                 "geom": list(prog._geom), "geometry": bool(has_geometry)}
        try:
            meta = json.dumps(saved, sort_keys=True).encode()
        except (TypeError, ValueError):
            return
        body = struct.pack("<I", len(meta)) + meta + buf.raw[:got[0]]
        self._write(self._path(header), MAGIC + hashlib.sha256(body).digest() + body)

    def _bound(self, added):
        """Keep the entries within max_size after a write of ``added`` bytes."""
        if self._total is not None:
            self._total += added
            if self._total <= self.max_size:
                return
        self._total, removed = evict(self.folder, self.max_size)
        self.evicted += removed

    def _write(self, path, data):
        tmp = None
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-")
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            os.replace(tmp, path)
            tmp = None
            self.writes += 1
            self._bound(len(data))
        except OSError:
            pass  # (a read-only or full disk: the cache is only skipped)
        finally:
            if tmp is not None:
                try:
                    os.unlink(tmp)
                except OSError:
                    pass
