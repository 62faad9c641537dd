"""A real X server for the tests that need one: Xvfb, installed and started on demand.

The windowed tests (glfw windows) and the GLUT references (PyOpenGL + freeglut
on Mesa's GLX) need a display.  CI machines have none, so the first test that
asks for one installs the Debian packages it needs with apt-get (CI runs as
root) and starts one Xvfb for the whole session on a free display number.

    import xvfb                       # tests/ is on sys.path; or the ``xdisplay`` fixture
    display = xvfb.display()          # ":99"; also exported as $DISPLAY
"""
import atexit
import os
import shutil
import subprocess
import time
from pathlib import Path

#: The Debian packages behind the display tests: the X server, freeglut (the
#: GLUT reference) and Mesa's GLX (PyOpenGL's GLX platform under Xvfb).
PACKAGES = ("xvfb", "xauth", "freeglut3-dev", "libglx-mesa0", "libgl1")

_display = None
_proc = None


class NoDisplay(RuntimeError):
    pass


def ensure_packages(packages=PACKAGES):
    """apt-get install whichever of ``packages`` are missing (once per session)."""
    missing = [p for p in packages
               if subprocess.run(["dpkg", "-s", p], stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL).returncode != 0]
    if not missing:
        return
    sudo = [] if os.geteuid() == 0 else (["sudo", "-n"] if shutil.which("sudo") else None)
    if sudo is None:
        raise NoDisplay(f"the display tests need {' '.join(missing)}: "
                        f"`apt-get install {' '.join(missing)}` as root")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    subprocess.run(sudo + ["apt-get", "update", "-qq"], env=env, check=False,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    r = subprocess.run(sudo + ["apt-get", "install", "-y", "-qq", *missing], env=env,
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        raise NoDisplay(f"apt-get install {' '.join(missing)} failed: {r.stderr.strip()[-300:]}")


def _free_display():
    for n in range(99, 160):
        if not Path(f"/tmp/.X{n}-lock").exists() and not Path(f"/tmp/.X11-unix/X{n}").exists():
            return n
    raise NoDisplay("no free X display number in :99-:159")


def display(width=1280, height=1024):
    """Start Xvfb once (installing it first if needed); return its $DISPLAY."""
    global _display, _proc
    if _display is not None and _proc is not None and _proc.poll() is None:
        return _display
    ensure_packages()
    n = _free_display()
    _proc = subprocess.Popen(
        ["Xvfb", f":{n}", "-screen", "0", f"{width}x{height}x24", "-nolisten", "tcp",
         "+extension", "GLX", "-noreset"],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    atexit.register(stop)
    sock = Path(f"/tmp/.X11-unix/X{n}")
    deadline = time.monotonic() + 20
    while not sock.exists():
        if _proc.poll() is not None:
            raise NoDisplay(f"Xvfb :{n} exited: {_proc.stderr.read().decode()[-300:]}")
        if time.monotonic() > deadline:
            stop()
            raise NoDisplay(f"Xvfb :{n} did not start within 20 s")
        time.sleep(0.05)
    _display = f":{n}"
    os.environ["DISPLAY"] = _display
    return _display


def stop():
    global _display, _proc
    if _proc is not None and _proc.poll() is None:
        _proc.terminate()
        try:
            _proc.wait(5)
        except subprocess.TimeoutExpired:
            _proc.kill()
    _proc = None
    _display = None
