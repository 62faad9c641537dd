"""fixedfunc's pytest plugin (the ``pytest11`` entry point ``fixedfunc``).

- ``gl_context``: a fresh headless fixedfunc context per test, current while
  the test runs and released after it.  64x64 unless the test is marked
  ``@pytest.mark.fixedfunc_context(width, height, samples=0)``.  Its backend is
  ``--fixedfunc-backend`` (``auto``, ``egl``, ``osmesa``, or ``all``: every test
  that uses it runs once per backend), or per test with
  ``@pytest.mark.parametrize("gl_context", ["egl", "osmesa"], indirect=True)``.
- ``--fixedfunc-update-baselines`` (or ``FIXEDFUNC_UPDATE_BASELINES=1``): missing
  and changed baselines of ``fixedfunc.testing.assert_render_matches`` are
  written, and those tests are skipped saying so.
- ``--fixedfunc-results DIR``: where failed comparisons leave their images
  (default ``test-results``).  The terminal summary lists them;
  ``--fixedfunc-html PATH`` also writes a page showing each one side by side.

Nothing is imported from OpenGL here: a test run without the reference
(PyOpenGL, Mesa) can still use baselines.
"""
import os

import pytest

BACKENDS = ("egl", "osmesa")
_SAVED = pytest.StashKey()


def pytest_addoption(parser):
    group = parser.getgroup("fixedfunc", "fixedfunc image tests")
    group.addoption("--fixedfunc-update-baselines", action="store_true", default=False,
                    help="write missing and changed baseline PNGs (the tests are skipped, "
                         "saying so); also FIXEDFUNC_UPDATE_BASELINES=1")
    group.addoption("--fixedfunc-backend", default="auto",
                    choices=("auto",) + BACKENDS + ("all",),
                    help="the gl_context fixture's backend; 'all' runs each test once per "
                         "backend (default: auto, EGL then OSMesa)")
    group.addoption("--fixedfunc-results", default=None, metavar="DIR",
                    help="where failed image comparisons write their PNGs "
                         "(default: FIXEDFUNC_RESULTS or test-results)")
    group.addoption("--fixedfunc-html", default=None, metavar="PATH",
                    help="write an HTML page of the failed image comparisons")


def pytest_configure(config):
    config.addinivalue_line("markers", "fixedfunc_context(width=64, height=64, samples=0): "
                                       "the size of the gl_context fixture's frame")
    # The Mesa reference is PyOpenGL on an EGL pbuffer; PyOpenGL picks its
    # platform when first imported, so say it before a test imports it.
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    from . import testing
    config.stash[_SAVED] = (testing.UPDATE_BASELINES, testing.RESULTS_DIR)
    if config.getoption("fixedfunc_update_baselines"):
        testing.UPDATE_BASELINES = True
    results = config.getoption("fixedfunc_results")
    if results:
        from pathlib import Path
        testing.RESULTS_DIR = Path(results)


def pytest_unconfigure(config):
    from . import testing
    if _SAVED in config.stash:  # a session run in-process leaves no option behind
        testing.UPDATE_BASELINES, testing.RESULTS_DIR = config.stash[_SAVED]


def pytest_generate_tests(metafunc):
    if "gl_context" not in metafunc.fixturenames:
        return
    if any(m.name == "parametrize" and "gl_context" in str(m.args[0])
           for m in metafunc.definition.iter_markers()):
        return
    if metafunc.config.getoption("fixedfunc_backend") == "all":
        metafunc.parametrize("gl_context", BACKENDS, indirect=True)


@pytest.fixture
def gl_context(request):
    """A fresh, current headless fixedfunc context; released after the test."""
    import fixedfunc
    backend = getattr(request, "param", None) or request.config.getoption("fixedfunc_backend")
    if backend == "all":
        backend = "auto"
    marker = request.node.get_closest_marker("fixedfunc_context")
    size = dict(width=64, height=64, samples=0)
    if marker is not None:
        size.update(zip(("width", "height", "samples"), marker.args))
        size.update(marker.kwargs)
    try:
        ctx = fixedfunc.headless(size["width"], size["height"], backend=backend,
                                 samples=size["samples"])
    except fixedfunc.BackendUnavailable as exc:
        pytest.skip(f"fixedfunc backend {backend}: {exc}")
    try:
        yield ctx
    finally:
        ctx.release()


_FAILED_IMAGES = pytest.StashKey()
_ITEM_IMAGES = pytest.StashKey()


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_call(item):
    from . import testing
    before = len(testing.FAILURES)
    yield
    item.stash[_ITEM_IMAGES] = testing.FAILURES[before:]


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if call.when == "call" and report.failed:
        item.config.stash.setdefault(_FAILED_IMAGES, []).extend(
            (report.nodeid, name, text, paths)
            for name, text, paths in item.stash.get(_ITEM_IMAGES, []))


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    failed = config.stash.get(_FAILED_IMAGES, [])
    if not failed:
        return
    terminalreporter.section("fixedfunc: failed image comparisons")
    for nodeid, name, text, paths in failed:
        terminalreporter.write_line(f"{nodeid}: {text}")
        terminalreporter.write_line(f"    {paths.get('side_by_side', paths['actual'])}")
    html = config.getoption("fixedfunc_html")
    if html:
        _write_html(html, failed)
        terminalreporter.write_line(f"fixedfunc: the failed images are shown in {html}")


def _write_html(path, failed):
    import base64
    import html as _html
    from pathlib import Path

    def img(p):
        if not p or not os.path.exists(p):
            return "<td>(none)</td>"
        data = base64.b64encode(Path(p).read_bytes()).decode()
        return (f'<td><img src="data:image/png;base64,{data}" '
                'style="image-rendering: pixelated; min-width: 128px"></td>')

    rows = "".join(
        f"<tr><td><b>{_html.escape(nodeid)}</b><br>{_html.escape(text)}</td>"
        f"{img(p.get('expected'))}{img(p.get('actual'))}{img(p.get('diff'))}</tr>"
        for nodeid, name, text, p in failed)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text(
        "<!doctype html><meta charset=utf-8><title>fixedfunc: failed images</title>"
        "<table border=1 cellpadding=4><tr><th>test</th><th>expected</th><th>actual</th>"
        f"<th>difference (x10)</th></tr>{rows}</table>\n", encoding="utf-8")
