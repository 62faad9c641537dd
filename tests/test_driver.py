"""The state reaches the GL below only through its driver's interface (driver.py)."""
import ast
import os

import pytest

import fixedfunc
from fixedfunc import driver, state
from fixedfunc.renderer import Renderer

# The state's modules that talk to the driver (and, where a module holds
# renderer-side code too, the class that is the state's).
SOURCES = [(name, None) for name in (
    "state.py", "drawarrays.py", "dlist.py", "selection.py", "feedback.py", "raster.py",
    "texture.py", "queryobj.py", "fragment.py", "queries.py", "rasterization.py", "glsl.py")]
SOURCES.append(("pixelrect.py", "PixelState"))


def _tree(name, cls):
    with open(os.path.join(os.path.dirname(state.__file__), name)) as f:
        tree = ast.parse(f.read())
    if cls is None:
        return tree
    return next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == cls)


def _attributes(tree, base):
    """(name, line) of every ``<...>.base.name`` read in ``tree``."""
    return [(node.attr, node.lineno) for node in ast.walk(tree)
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Attribute)
            and node.value.attr == base]


def _loads(tree, name):
    """Lines where attribute ``name`` is read (not assigned)."""
    return [node.lineno for node in ast.walk(tree)
            if isinstance(node, ast.Attribute) and node.attr == name
            and isinstance(node.ctx, ast.Load)]


@pytest.mark.parametrize("source", SOURCES, ids=lambda s: s[0])
def test_the_state_uses_only_the_driver_interface(source):
    tree = _tree(*source)
    used = _attributes(tree, "driver")
    driver_locals = [(n.attr, n.lineno) for n in ast.walk(tree)
                     if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name)
                     and n.value.id == "driver"]
    assert used  # (the scan sees the state's calls)
    outside = sorted({(a, line) for a, line in used + driver_locals
                      if a not in driver.INTERFACE})
    assert not outside, (f"{source} uses what the Driver interface lacks: {outside} "
                         "(add the operation to driver.Driver)")
    # ...and never the renderer or the context behind it.
    behind = _loads(tree, "renderer") + _loads(tree, "context")
    assert not behind, (f"{source} reaches past its driver at lines {behind}: ask "
                        "state.driver (driver.Driver), not state.renderer or state.context")


def test_the_scan_sees_a_call_outside_the_interface():
    tree = ast.parse("def f(self):\n    self.driver.draw(1, 2, 3, 4)\n    self.renderer.flush()\n")
    assert [a for a, _ in _attributes(tree, "driver") if a not in driver.INTERFACE] == ["draw"]
    assert _loads(tree, "renderer") == [3]


def test_the_renderer_implements_the_interface_the_state_was_made_with():
    methods = [n for n in driver.INTERFACE if callable(getattr(driver.Driver, n, None))]
    assert all(getattr(Renderer, n) is not getattr(driver.Driver, n) for n in
               ("flush", "draw_now", "draw_list", "clear", "matrix_slot", "bitmap",
                "texture_rebound"))
    with fixedfunc.headless(8, 8) as ctx:
        assert ctx.state.driver is ctx.renderer and isinstance(ctx.renderer, driver.Driver)
        assert ctx.renderer.frame is ctx
        # (nothing else of the context or the renderer is the state's)
        assert not hasattr(ctx.state, "renderer") and not hasattr(ctx.state, "context")
        for name in driver.INTERFACE:
            assert hasattr(ctx.state.driver, name), name
        assert methods
    ctx.release()
