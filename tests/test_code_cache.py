"""codecache.py (issue 13, the first frame): the code of the functions
gl.py generates at import is kept between processes; a second import
compiles none of it and its functions behave the same; a torn, altered or
another Python's file is ignored and written again; nothing is written
where Python writes no bytecode or the cache is off."""
import json
import os
import subprocess
import sys

import pytest

from fixedfunc import codecache

SOURCES = {f"def f{i}(x):\n    return x + {i}\n": f"<gen {i}>" for i in range(5)}


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("FIXEDFUNC_CODE_CACHE", str(tmp_path))
    monkeypatch.setattr(sys, "dont_write_bytecode", False)
    return tmp_path


def _run(cache_obj):
    out = []
    for source, filename in SOURCES.items():
        scope = {}
        exec(cache_obj.compile(source, filename), scope)  # noqa: S102
        fn = next(v for k, v in scope.items() if k.startswith("f"))
        out.append((fn(10), fn.__code__.co_filename))
    return out


def test_codes_come_back(cache):
    first = codecache.CodeCache("t")
    expected = _run(first)
    assert (first.hits, first.misses) == (0, 5)
    first.save()
    assert [p.name for p in cache.iterdir()] == [os.path.basename(first.path)]
    second = codecache.CodeCache("t")
    assert _run(second) == expected == [(10 + i, f"<gen {i}>") for i in range(5)]
    assert (second.hits, second.misses) == (5, 0)
    mtime = os.stat(second.path).st_mtime_ns
    second.save()  # (nothing compiled: nothing written)
    assert os.stat(second.path).st_mtime_ns == mtime


@pytest.mark.parametrize("corruption", ["truncated", "flipped byte", "another Python",
                                        "not marshal", "empty"])
def test_a_bad_file_is_ignored_and_written_again(cache, corruption):
    first = codecache.CodeCache("t")
    expected = _run(first)
    first.save()
    data = open(first.path, "rb").read()
    head = codecache._head()
    if corruption == "truncated":
        data = data[:len(data) // 2]
    elif corruption == "flipped byte":
        data = data[:-20] + bytes([data[-20] ^ 0x10]) + data[-19:]
    elif corruption == "another Python":
        data = data.replace(sys.version.encode(), b"3.99.0 (elsewhere)", 1)
    elif corruption == "not marshal":
        import hashlib
        body = b"\xff" * 64
        data = head + hashlib.sha256(body).digest() + body
    else:
        data = b""
    with open(first.path, "wb") as f:
        f.write(data)
    second = codecache.CodeCache("t")
    assert _run(second) == expected
    assert (second.hits, second.misses) == (0, 5)
    second.save()
    third = codecache.CodeCache("t")
    assert _run(third) == expected and (third.hits, third.misses) == (5, 0)


def test_nothing_written_without_bytecode_or_when_off(cache, monkeypatch):
    monkeypatch.setattr(sys, "dont_write_bytecode", True)
    c = codecache.CodeCache("t")
    _run(c)
    c.save()
    assert not list(cache.iterdir())
    for value in ("0", "off", ""):
        monkeypatch.setenv("FIXEDFUNC_CODE_CACHE", value)
        assert codecache.cache_file("t") is None
    monkeypatch.setenv("FIXEDFUNC_CODE_CACHE", "1")
    monkeypatch.setenv("XDG_CACHE_HOME", str(cache))
    assert os.path.dirname(codecache.cache_file("t")) == str(cache / "fixedfunc" / "python")
    blocker = cache / "a file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("FIXEDFUNC_CODE_CACHE", str(blocker / "sub"))
    monkeypatch.setattr(sys, "dont_write_bytecode", False)
    c = codecache.CodeCache("t")
    _run(c)
    c.save()  # (an unwritable folder only costs the cache)


_IMPORT = """
import json
import fixedfunc
import fixedfunc.gl as gl
out = {"hits": gl._CODE.hits, "misses": gl._CODE.misses}
ctx = fixedfunc.headless(8, 8, backend="egl")
gl.glColor3f(1.0, 0.5, 0.25)
gl.glRectf(-1.0, -1.0, 0.0, 1.0)
try:
    gl.glEnable(0x1234)
except gl.GLError as exc:
    out["error"] = int(exc.err)
out["pixels"] = ctx.read_array()[4, [0, 7]].tolist()
ctx.release()
print(json.dumps(out))
"""


def test_gl_import_compiles_nothing_the_second_time(tmp_path):
    env = dict(os.environ, FIXEDFUNC_CODE_CACHE=str(tmp_path))
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    runs = []
    for _ in range(2):
        proc = subprocess.run([sys.executable, "-c", _IMPORT], env=env, capture_output=True,
                              text=True, timeout=60)
        assert proc.returncode == 0, proc.stderr
        runs.append(json.loads(proc.stdout.strip().splitlines()[-1]))
    first, second = runs
    assert first["hits"] == 0 and first["misses"] > 200, first
    assert (second["hits"], second["misses"]) == (first["misses"], 0), second
    assert first["error"] == second["error"] == 0x0500  # GL_INVALID_ENUM, raised after the call
    assert first["pixels"] == second["pixels"] == [[255, 128, 64, 255], [0, 0, 0, 0]]
