"""Shared test set-up.

The reference renderer is Mesa's compatibility profile through PyOpenGL on
an EGL pbuffer (surfaceless platform); PyOpenGL picks its platform at import
time, so the environment is set before anything imports OpenGL.
"""
import os

os.environ["PYOPENGL_PLATFORM"] = "egl"
os.environ.setdefault("EGL_PLATFORM", "surfaceless")

import pytest  # noqa: E402

pytest_plugins = ["pytester"]
# fixedfunc's own plugin (gl_context, the baseline options) comes through its
# pytest11 entry point once the checkout is pip-installed; before that, here.
if not any(ep.name == "fixedfunc" for ep in
           __import__("importlib.metadata").metadata.entry_points(group="pytest11")):
    pytest_plugins.append("fixedfunc.pytest_plugin")

import fixedfunc  # noqa: E402
from fixedfunc import context as _context  # noqa: E402
from fixedfunc import testing  # noqa: E402

BACKENDS = ["egl", "osmesa"]


@pytest.fixture(params=BACKENDS)
def backend(request):
    return request.param


@pytest.fixture
def check(backend, request):
    """check(scene, w=64, h=64): render on Mesa and on fixedfunc, compare."""
    def run(scene, width=64, height=64, **kw):
        name = kw.pop("name", request.node.name.replace("/", "_"))
        return testing.check_scene(scene, width, height, backend, name=name, **kw)
    return run


@pytest.fixture(autouse=True)
def _clean_state():
    """Every test starts and ends with error checking on and no context."""
    fixedfunc.ERROR_CHECKING = True
    yield
    leaked = _context.current()
    fixedfunc.ERROR_CHECKING = True
    if leaked is not None:
        leaked.release()
        pytest.fail(f"test left a current fixedfunc context behind: {leaked!r}")


@pytest.fixture(scope="session")
def xdisplay():
    """A running Xvfb (installed on first use, see tests/xvfb.py); its $DISPLAY."""
    import xvfb
    return xvfb.display()
