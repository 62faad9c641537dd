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


# -- no module writes another's attributes ------------------------------------------------
# The names that stand for each kind of object in fixedfunc's modules, and the
# modules that may assign its attributes: its class's own.  A State's parts
# are kept by the modules of SOURCES and a few more (their init functions run
# in State.__init__, their commands are State methods): they are the State's
# code, so they write its attributes.  Everything else asks the owner (a
# method, or a constructor argument).
_STATE_MODULES = frozenset(name for name, _ in SOURCES) | {"attribs.py", "evaluators.py",
                                                           "fog.py"}
_RENDERER_MODULES = frozenset({"renderer.py", "driver.py"})
OWNERS = {"renderer": _RENDERER_MODULES, "r": _RENDERER_MODULES, "driver": _RENDERER_MODULES,
          "state": _STATE_MODULES, "s": _STATE_MODULES,
          "ctx": {"context.py"}, "context": {"context.py"}, "frame": {"context.py"},
          "textures": _STATE_MODULES}  # (a part of the state: texture.py's Textures)
# (module, name): why a write there is not to another module's object.
ALLOWED = {("glu_nurbs.py", "s"): "the NURBS tessellator's own stepper records, not a State"}


def _object_name(node):
    """The name an attribute's object goes by: ``state`` for state.x and
    self.state.x alike, None for anything else (a call, a subscript)."""
    if isinstance(node, ast.Name):
        return node.id
    return node.attr if isinstance(node, ast.Attribute) else None


def _foreign_writes(module, tree):
    """(line, what) of every assignment in ``tree`` (module ``module``) to an
    attribute of an object of OWNERS that ``module`` does not own: X.a = ...,
    X.a += ..., X.__dict__[k] = ..., X.__dict__.setdefault(...), setattr(X, ...)."""
    found = []

    def check(obj, what, line):
        name = _object_name(obj)
        if name in OWNERS and module not in OWNERS[name] and (module, name) not in ALLOWED:
            found.append((line, f"{ast.unparse(obj)}.{what}"))

    for node in ast.walk(tree):
        targets = []
        if isinstance(node, ast.Assign):
            targets = list(node.targets)
        elif isinstance(node, (ast.AugAssign, ast.AnnAssign)):
            targets = [node.target]
        elif isinstance(node, ast.Call):
            func = node.func
            if isinstance(func, ast.Name) and func.id == "setattr" and node.args:
                check(node.args[0], "<setattr>", node.lineno)
            elif isinstance(func, ast.Attribute) and isinstance(func.value, ast.Attribute) \
                    and func.value.attr == "__dict__":
                check(func.value.value, f"__dict__.{func.attr}()", node.lineno)
        while targets:
            target = targets.pop()
            if isinstance(target, (ast.Tuple, ast.List)):
                targets.extend(target.elts)
            elif isinstance(target, ast.Starred):
                targets.append(target.value)
            elif isinstance(target, ast.Attribute):
                check(target.value, target.attr, target.lineno)
            elif isinstance(target, ast.Subscript) and isinstance(target.value, ast.Attribute) \
                    and target.value.attr == "__dict__":
                check(target.value.value, "__dict__[]", target.lineno)
    return sorted(found)


def _modules():
    folder = os.path.dirname(state.__file__)
    return sorted(name for name in os.listdir(folder) if name.endswith(".py"))


@pytest.mark.parametrize("module", _modules())
def test_no_module_writes_another_modules_objects(module):
    tree = _tree(module, None)
    found = _foreign_writes(module, tree)
    assert not found, (f"{module} assigns attributes of objects it does not own: {found} "
                       "(give their class a method or a constructor argument)")


def test_the_write_scan_sees_each_form():
    source = ("def f(ctx, renderer, s):\n"
              "    ctx.renderer.stale = True\n"
              "    renderer._stipple_counters, x = tex, 1\n"
              "    ctx.state.on_error = hook\n"
              "    renderer.draws += 1\n"
              "    renderer.__dict__.setdefault('_p', {})\n"
              "    s.__dict__['glsl'] = g\n"
              "    setattr(ctx, 'stencil_bits', 0)\n"
              "    self.x = renderer.y = 2\n"
              "    local.frame_width = 3\n")
    found = _foreign_writes("gl.py", ast.parse(source))
    assert found == [(2, "ctx.renderer.stale"), (3, "renderer._stipple_counters"),
                     (4, "ctx.state.on_error"), (5, "renderer.draws"),
                     (6, "renderer.__dict__.setdefault()"), (7, "s.__dict__[]"),
                     (8, "ctx.<setattr>"), (9, "renderer.y")]
    # ...and none of them in the module of the objects' class (only the state's here).
    assert [what for _, what in _foreign_writes("renderer.py", ast.parse(source))] == [
        "ctx.state.on_error", "s.__dict__[]", "ctx.<setattr>"]
    assert not [w for w in _foreign_writes("glu_nurbs.py", ast.parse("s.needs = 1\n"))]
