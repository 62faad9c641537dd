"""What a process pays before its first frame (issue 13): importing
fixedfunc and making an EGL context start no subprocess (ctypes.util's
find_library runs ``ldconfig -p`` in one, 4-15 ms of wall clock a call:
clibs.find loads the usual sonames first)."""
import json
import subprocess
import sys

from fixedfunc import clibs

_COUNT = """
import json, subprocess
started = []
popen = subprocess.Popen.__init__
def counted(self, *args, **kwargs):
    started.append(str(args[0] if args else kwargs.get("args")))
    return popen(self, *args, **kwargs)
subprocess.Popen.__init__ = counted
import fixedfunc, fixedfunc.gl, fixedfunc.glu
ctx = fixedfunc.headless(8, 8, backend="egl")
fixedfunc.gl.glRotatef(30.0, 0.0, 0.0, 1.0)
ctx.release()
print(json.dumps(started))
"""


def test_no_subprocess_before_the_first_frame():
    proc = subprocess.run([sys.executable, "-c", _COUNT], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout.strip().splitlines()[-1]) == []


def test_find_prefers_the_soname_and_falls_back():
    assert clibs.find("m", "libm.so.6") == "libm.so.6"
    assert clibs.find("m", "libnothing-here.so.9") is not None  # (find_library's answer)
    assert clibs.find("nothing-here-at-all", "libnothing-here.so.9") is None
