"""Compiled code of the Python fixedfunc generates when imported (gl.py's
checked wrappers and vertex-call forms), kept between processes as Python
keeps a module's bytecode: compiling its ~240 sources took ~30 ms of CPU
before a process's first frame, loading them back ~3 ms.

One file per cache (``name``), Python (``sys.implementation.cache_tag``)
and fixedfunc's folder, holding the code objects by their source text: an entry is exact or
absent, so nothing can go stale.  The file starts with ``MAGIC``, Python's
version and a SHA-256 of the rest (a marshal of {(filename, source): code});
a torn, altered or foreign file is ignored, everything compiled and the file
written again (atomically: a temporary file renamed).  It is written only
where something had to be compiled, and never where Python writes no
bytecode (``sys.dont_write_bytecode``, ``PYTHONDONTWRITEBYTECODE``); read or
write errors only cost the cache.  Like ``__pycache__``, the folder is
trusted: code found there is run.

Folder: ``fixedfunc/python`` in ``$XDG_CACHE_HOME`` (else ``~/.cache``);
``FIXEDFUNC_CODE_CACHE=0`` (or ``off``, ``false``, ``no``, empty) turns it
off, another value (but ``1``, ``on``...) names the folder.
"""
import hashlib
import marshal
import os
import sys
import types

MAGIC = b"FFCODE1\n"
_OFF = ("0", "off", "false", "no", "")
_ON = ("1", "on", "true", "yes")


def cache_file(name, environ=os.environ):
    """The file of cache ``name`` for this Python, or None when off."""
    value = environ.get("FIXEDFUNC_CODE_CACHE")
    if value is not None and value.strip().lower() in _OFF:
        return None
    if value is not None and value.strip().lower() not in _ON:
        folder = value
    else:
        base = environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        folder = os.path.join(base, "fixedfunc", "python")
    # (one file per checkout or install too: two of them would replace each
    # other's file for ever where their generated sources differ)
    here = hashlib.sha256(os.path.dirname(os.path.abspath(__file__)).encode()).hexdigest()[:12]
    return os.path.join(folder, f"{name}-{sys.implementation.cache_tag or 'python'}-{here}.bin")


def _head():
    return MAGIC + f"{sys.version}\0{marshal.version}\0".encode()


def _read(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError:
        return {}
    head = _head()
    if not data.startswith(head) or len(data) < len(head) + 32:
        return {}
    digest, body = data[len(head):len(head) + 32], data[len(head) + 32:]
    if hashlib.sha256(body).digest() != digest:
        return {}
    try:
        codes = marshal.loads(body)
    except (EOFError, ValueError, TypeError):
        return {}
    if not isinstance(codes, dict):
        return {}
    return {k: v for k, v in codes.items()
            if isinstance(k, tuple) and len(k) == 2 and isinstance(v, types.CodeType)}


class CodeCache:
    """``compile(source, filename)``: the code of ``source``, loaded or
    compiled (``hits``, ``misses``); ``save()`` once everything is compiled."""

    def __init__(self, name):
        self.path = cache_file(name)
        self.saved = _read(self.path) if self.path else {}
        self.used = {}
        self.hits = self.misses = 0

    def compile(self, source, filename):
        key = (filename, source)
        code = self.saved.get(key)
        if code is None:
            code = compile(source, filename, "exec")
            self.misses += 1
        else:
            self.hits += 1
        self.used[key] = code
        return code

    def save(self):
        """Write the codes this process used, where one had to be compiled."""
        if not self.path or not self.misses or sys.dont_write_bytecode:
            return
        body = marshal.dumps(self.used)
        data = _head() + hashlib.sha256(body).digest() + body
        tmp = f"{self.path}.{os.getpid()}.tmp"
        try:
            os.makedirs(os.path.dirname(self.path), exist_ok=True)
            with open(tmp, "wb") as f:
                f.write(data)
            os.replace(tmp, self.path)
        except OSError:
            try:
                os.unlink(tmp)
            except OSError:
                pass
