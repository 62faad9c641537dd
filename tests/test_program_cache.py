"""The on-disk program cache (programcache.py, issue 13): a second context
loads its programs from their binaries (ctx.stats' disk_hits) and draws
exactly what Mesa draws; a corrupt, stale or foreign entry is refused
(disk_rejected), compiled and written again, never drawn from; a folder
that cannot be written only costs the cache; without binary formats (Mesa's
shader cache off) or without FIXEDFUNC_PROGRAM_CACHE there is no cache."""
import hashlib
import json
import struct
import subprocess
import sys

import numpy as np
import pytest

from fixedfunc import program, programcache, testing
from fixedfunc.context import Context

W = H = 32


def scene(gl, glu):
    """Four programs: a smooth background, a lit fogged triangle, its GL_LINE
    outline (a geometry stage) and smooth stippled lines in two draws of one
    program (linked again before the second: ProgramBase.relink)."""
    gl.glClearColor(0.1, 0.15, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glBegin(gl.GL_QUADS)
    for color, (x, y) in zip(((0.2, 0.1, 0.6), (0.1, 0.5, 0.3), (0.6, 0.4, 0.1), (0.3, 0.3, 0.3)),
                             ((-1, -1), (1, -1), (1, 1), (-1, 1))):
        gl.glColor3f(*color)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, -1.0)
    gl.glFogf(gl.GL_FOG_END, 1.5)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.4, 0.2, 1.0))
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0.3, 0.2, 1.0)
    gl.glVertex3f(-0.9, -0.9, 0.0)
    gl.glVertex3f(0.9, -0.6, 0.5)
    gl.glVertex3f(-0.1, 0.9, -0.3)
    gl.glEnd()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glDisable(gl.GL_FOG)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glColor3f(0.2, 0.9, 0.3)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-0.6, -0.5)
    gl.glVertex2f(0.7, -0.2)
    gl.glVertex2f(0.0, 0.8)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(2, 0x0F0F)
    for i in range(2):
        gl.glLineWidth(1.0 + i)
        gl.glBegin(gl.GL_LINES)
        gl.glColor3f(1.0, 0.4 * i, 0.5)
        gl.glVertex2f(-0.9, -0.7 + 0.8 * i)
        gl.glVertex2f(0.9, -0.4 + 0.8 * i)
        gl.glEnd()


@pytest.fixture(scope="module")
def mesa_frame():
    frame = testing.render_mesa(scene, W, H)
    assert len(np.unique(frame.reshape(-1, 4), axis=0)) > 8  # (not blank, all drawn)
    return frame


def _render(backend):
    from fixedfunc import gl, glu
    ctx = Context(W, H, backend=backend)
    try:
        with ctx:
            scene(gl, glu)
            return ctx.read_array(), dict(ctx.stats)
    finally:
        ctx.release()


def _drawn(mesa_frame, frame, name):
    testing.assert_images_match(mesa_frame, frame, name)


def _entries(folder):
    return sorted(folder.glob("*.bin"))


def test_second_context_loads_from_disk(backend, tmp_path, monkeypatch, mesa_frame):
    monkeypatch.setenv("FIXEDFUNC_PROGRAM_CACHE", str(tmp_path))
    first, s1 = _render(backend)
    n = s1["compiles"]
    assert n >= 4 and (s1["disk_misses"], s1["disk_writes"], s1["disk_hits"]) == (n, n, 0), s1
    assert len(_entries(tmp_path)) == n
    second, s2 = _render(backend)
    assert (s2["disk_hits"], s2["disk_misses"], s2["disk_rejected"], s2["disk_writes"]) == \
        (n, 0, 0, 0), s2
    _drawn(mesa_frame, first, f"cache-first-{backend}")
    _drawn(mesa_frame, second, f"cache-second-{backend}")


def _split(data):
    body = data[len(programcache.MAGIC) + 32:]
    (size,) = struct.unpack_from("<I", body)
    return json.loads(body[4:4 + size]), body[4 + size:]


def _join(saved, binary):
    meta = json.dumps(saved, sort_keys=True).encode()
    body = struct.pack("<I", len(meta)) + meta + binary
    return programcache.MAGIC + hashlib.sha256(body).digest() + body


def _foreign(saved, binary):
    saved["id"]["renderer"] = "llvmpipe (LLVM 99.0.0, 512 bits)"  # (a valid checksum)
    return _join(saved, binary)


def _moved(saved, binary):
    member = next(m for m in saved["members"] if m[1] == "Uniform")
    member[2]["location"] += 7  # (the table disagrees with the program)
    return _join(saved, binary)


def _garbled(saved, binary):
    middle = len(binary) // 2
    return _join(saved, binary[:middle] + bytes(b ^ 0x5A for b in binary[middle:middle + 64])
                 + binary[middle + 64:])


CORRUPTIONS = {
    "truncated": lambda data: data[:len(data) // 2],
    "flipped byte": lambda data: data[:-100] + bytes([data[-100] ^ 1]) + data[-99:],
    "wrong magic": lambda data: b"NOTFFPR\n" + data[8:],
    "empty": lambda data: b"",
    "another renderer's": lambda data: _foreign(*_split(data)),
    "locations not the program's": lambda data: _moved(*_split(data)),
    "binary the driver refuses": lambda data: _garbled(*_split(data)),
}


@pytest.mark.parametrize("corruption", list(CORRUPTIONS))
def test_corrupt_entries_are_rebuilt(backend, tmp_path, monkeypatch, mesa_frame, corruption):
    monkeypatch.setenv("FIXEDFUNC_PROGRAM_CACHE", str(tmp_path))
    _, s1 = _render(backend)
    n = s1["disk_writes"]
    for path in _entries(tmp_path):
        path.write_bytes(CORRUPTIONS[corruption](path.read_bytes()))
    frame, s2 = _render(backend)
    assert (s2["disk_rejected"], s2["disk_hits"], s2["disk_writes"]) == (n, 0, n), s2
    _drawn(mesa_frame, frame, f"cache-{corruption.replace(' ', '-')}-{backend}")
    again, s3 = _render(backend)  # (the entries written again are good)
    assert (s3["disk_hits"], s3["disk_rejected"]) == (n, 0), s3
    assert np.array_equal(frame, again)


def test_unwritable_folder_is_survived(backend, tmp_path, monkeypatch, mesa_frame):
    blocker = tmp_path / "a file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("FIXEDFUNC_PROGRAM_CACHE", str(blocker / "programs"))
    frame, stats = _render(backend)
    assert stats["disk_writes"] == 0 and stats["disk_misses"] == stats["compiles"] > 0, stats
    _drawn(mesa_frame, frame, f"cache-unwritable-{backend}")
    assert not list(tmp_path.glob("**/.tmp-*"))


def test_replaced_chunk_names_other_entries(tmp_path, monkeypatch):
    """A chunk replaced in program._chunk_cache (as tests do) is no entry
    compiled from its file: every program includes ff_vertex."""
    monkeypatch.setenv("FIXEDFUNC_PROGRAM_CACHE", str(tmp_path))
    _, s1 = _render("egl")
    before = programcache.generator_hash()
    text = program.load_chunk("ff_vertex")
    monkeypatch.setitem(program._chunk_cache, "ff_vertex", text + "\n// (changed)\n")
    assert programcache.generator_hash() != before
    _, s2 = _render("egl")
    assert (s2["disk_hits"], s2["disk_misses"]) == (0, s1["compiles"]), s2
    monkeypatch.setitem(program._chunk_cache, "ff_vertex", text)
    assert programcache.generator_hash() == before


def test_off_unless_asked(monkeypatch, tmp_path):
    for value in (None, "0", "off", ""):
        if value is None:
            monkeypatch.delenv("FIXEDFUNC_PROGRAM_CACHE", raising=False)
        else:
            monkeypatch.setenv("FIXEDFUNC_PROGRAM_CACHE", value)
        assert programcache.cache_dir() is None
        _, stats = _render("egl")
        assert stats["disk_misses"] == stats["disk_writes"] == 0 < stats["compiles"], (value, stats)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    monkeypatch.setenv("FIXEDFUNC_PROGRAM_CACHE", "1")
    assert programcache.cache_dir() == tmp_path / "fixedfunc" / "programs"


_NO_FORMATS = """
import json, os, sys
import fixedfunc
from fixedfunc import gl
out = {}
for backend in ("egl", "osmesa"):
    ctx = fixedfunc.headless(16, 16, backend=backend)
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glRectf(-0.5, -0.5, 0.5, 0.5)
    frame = ctx.read_array()
    disk = ctx.renderer.programs.disk
    out[backend] = dict(ctx.stats, formats=list(disk.formats), enabled=disk.enabled,
                        colors=len({tuple(p) for p in frame.reshape(-1, 4)}))
    ctx.release()
out["files"] = os.listdir(sys.argv[1]) if os.path.exists(sys.argv[1]) else []
print(json.dumps(out))
"""


def test_no_binary_formats_no_cache(tmp_path):
    """Mesa 22.3 offers program binaries through its shader cache only:
    with MESA_SHADER_CACHE_DISABLE=true GL_NUM_PROGRAM_BINARY_FORMATS is 0
    on both backends, and the cache stays off (a process of its own: Mesa
    reads the variable when it makes its screen)."""
    import os
    folder = tmp_path / "programs"
    env = dict(os.environ, MESA_SHADER_CACHE_DISABLE="true", FIXEDFUNC_PROGRAM_CACHE=str(folder))
    proc = subprocess.run([sys.executable, "-c", _NO_FORMATS, str(folder)], env=env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    assert out["files"] == []
    for backend in ("egl", "osmesa"):
        stats = out[backend]
        assert stats["formats"] == [] and not stats["enabled"], stats
        assert stats["colors"] == 2 and stats["compiles"] == 1, stats
        assert stats["disk_misses"] == stats["disk_writes"] == 0, stats


def test_max_size_parsed():
    parse = programcache.max_size
    assert parse({}) == programcache.DEFAULT_MAX_SIZE == 64 << 20
    for value, size in (("4096", 4096), ("10K", 10 << 10), (" 3m ", 3 << 20), ("1G", 1 << 30)):
        assert parse({"FIXEDFUNC_PROGRAM_CACHE_MAX_SIZE": value}) == size
    for value in ("", "0", "-5", "K", "2.5M", "lots"):
        assert parse({"FIXEDFUNC_PROGRAM_CACHE_MAX_SIZE": value}) == 64 << 20


def test_evict_removes_the_least_recently_used(tmp_path):
    import os
    for i, (name, size) in enumerate((("c", 300), ("a", 200), ("d", 100), ("b", 400))):
        path = tmp_path / f"{name}.bin"
        path.write_bytes(b"x" * size)
        os.utime(path, ns=(10**18 + i * 10**9,) * 2)  # (used in the order c, a, d, b)
    (tmp_path / ".tmp-x").write_bytes(b"y" * 5000)  # (not an entry)
    assert programcache.evict(tmp_path, 1000) == (1000, 0)
    assert programcache.evict(tmp_path, 999) == (700, 1)  # c goes
    assert programcache.evict(tmp_path, 450) == (400, 2)  # then a, d
    assert [p.name for p in _entries(tmp_path)] == ["b.bin"]
    assert programcache.evict(tmp_path / "none", 10) == (0, 0)


def test_folder_kept_within_its_bound(tmp_path, monkeypatch, mesa_frame):
    """Past FIXEDFUNC_PROGRAM_CACHE_MAX_SIZE a write removes the least
    recently used entries (two old ones here, junk no key names: the older
    goes); loading an entry renews it."""
    import os
    import time
    monkeypatch.setenv("FIXEDFUNC_PROGRAM_CACHE", str(tmp_path))
    _, s1 = _render("egl")
    entries = _entries(tmp_path)
    n = s1["disk_writes"]
    assert len(entries) == n >= 4
    total = sum(p.stat().st_size for p in entries)
    day_ago = time.time_ns() - 86400 * 10**9
    for i, path in enumerate(entries):
        os.utime(path, ns=(day_ago + (i + 10) * 10**9,) * 2)
    for i, name in enumerate(("older", "old")):
        (tmp_path / f"{name}.bin").write_bytes(b"x" * 1000)
        os.utime(tmp_path / f"{name}.bin", ns=(day_ago + i * 10**9,) * 2)
    entries[-1].unlink()  # (written again: the bound is checked then)
    monkeypatch.setenv("FIXEDFUNC_PROGRAM_CACHE_MAX_SIZE", str(total + 1000))
    start = time.time_ns() - 10**9
    frame, s2 = _render("egl")
    _drawn(mesa_frame, frame, "cache-bounded")
    assert (s2["disk_hits"], s2["disk_writes"]) == (n - 1, 1), s2
    left = _entries(tmp_path)
    assert sum(p.stat().st_size for p in left) <= total + 1000
    assert sorted(p.name for p in left) == sorted([p.name for p in entries] + ["old.bin"])
    assert all(p.stat().st_mtime_ns >= start for p in entries)  # (renewed, or written)
