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
# in State.__init__ or their classes are made there, as clip.py's ClipPlanes and
# lighting.py's LightingState; their commands are State methods): they are the State's
# code, so they write its attributes.  Everything else asks the owner (a
# method, or a constructor argument).
_STATE_MODULES = frozenset(name for name, _ in SOURCES) | {"attribs.py", "evaluators.py",
                                                           "fog.py", "clip.py", "lighting.py"}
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


# -- no module calls another's private methods ---------------------------------------------
# (module, name): why its calls of that object's underscore methods are its owner's own.
CALLS_ALLOWED = {
    ("interop.py", "ctx"): "the Context's moderngl interop (Context.mgl, Context.modern), kept "
                           "apart from context.py: the Context's own code",
    ("glut.py", "ctx"): "a GLUT window resizes its headless frame as window.Window.resize "
                        "does (a headless Context's size is fixed for users: no public resize)",
}


def _private_methods(modules):
    """The names of the underscore methods the classes of ``modules`` define."""
    names = set()
    for module in modules:
        for node in ast.walk(_tree(module, None)):
            if isinstance(node, ast.ClassDef):
                names.update(n.name for n in node.body
                             if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))
                             and n.name.startswith("_") and not n.name.endswith("__"))
                # (and its aliases of them: Renderer's _set = mirror)
                names.update(t.id for n in node.body if isinstance(n, ast.Assign)
                             and all(isinstance(v, ast.Name) for v in ast.walk(n.value)
                                     if not isinstance(v, (ast.Tuple, ast.Load)))
                             for t in ast.walk(n.targets[0]) if isinstance(t, ast.Name)
                             and t.id.startswith("_") and not t.id.endswith("__"))
    return names


def _foreign_calls(module, tree, methods=None):
    """(line, what) of every call X._name(...) in ``tree`` (module ``module``)
    where X is an object of OWNERS that ``module`` does not own, and of every
    X._name read that is one of its owner's methods (``f = X._name``, called
    later; ``methods``: name -> its owner's underscore methods).  Data
    attributes read are not calls (renderer._slots)."""
    called = {id(node.func) for node in ast.walk(tree)
              if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)}
    found = []
    for node in ast.walk(tree):
        if not (isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Load)
                and node.attr.startswith("_") and not node.attr.endswith("__")):
            continue
        name = _object_name(node.value)
        if name not in OWNERS or module in OWNERS[name] or (module, name) in CALLS_ALLOWED:
            continue
        if id(node) in called or (methods is not None and node.attr in methods[name]):
            found.append((node.lineno, f"{ast.unparse(node.value)}.{node.attr}"))
    return sorted(found)


@pytest.fixture(scope="module")
def owners_methods():
    return {name: _private_methods(modules) for name, modules in OWNERS.items()}


@pytest.mark.parametrize("module", _modules())
def test_no_module_calls_another_modules_private_methods(module, owners_methods):
    found = _foreign_calls(module, _tree(module, None), owners_methods)
    assert not found, (f"{module} calls underscore methods of objects it does not own: {found} "
                       "(give their class a public, documented method, or move the code there)")


def test_the_call_scan_sees_each_form():
    source = ("def f(ctx, renderer, s, self):\n"
              "    renderer._set('viewport', v, apply)\n"
              "    ctx.renderer._sync_draw()\n"
              "    _set, _enable = self.renderer._set, renderer._enable\n"
              "    x = renderer._slots[0]\n"
              "    s._touch(1)\n"
              "    local._set(1)\n"
              "    renderer.__len__()\n")
    methods = {name: set() for name in OWNERS}
    methods["renderer"] = {"_set", "_enable", "_sync_draw"}
    found = _foreign_calls("gl.py", ast.parse(source), methods)
    assert found == [(2, "renderer._set"), (3, "ctx.renderer._sync_draw"),
                     (4, "renderer._enable"), (4, "self.renderer._set"), (6, "s._touch")]
    # ...the renderer's own module calls them, the state's its State's.
    assert _foreign_calls("renderer.py", ast.parse(source), methods) == [(6, "s._touch")]
    assert _foreign_calls("state.py", ast.parse(source), methods) == [
        (2, "renderer._set"), (3, "ctx.renderer._sync_draw"), (4, "renderer._enable"),
        (4, "self.renderer._set")]
    # (and the renderer's private methods are found where they are defined)
    assert {"_set", "_sync_draw", "_upload", "_constants"} <= _private_methods(_RENDERER_MODULES)


# -- the renderer's attributes are declared where it is made ---------------------------------
def _undeclared(cls):
    """{attribute: method} of every self.<attribute> a method of class node
    ``cls`` assigns that neither its __init__ nor its class body does."""
    declared = {t.id for n in cls.body if isinstance(n, ast.Assign)
                for t in ast.walk(n.targets[0]) if isinstance(t, ast.Name)}
    found = {}
    for method in cls.body:
        if not isinstance(method, ast.FunctionDef):
            continue
        for node in ast.walk(method):
            targets = (node.targets if isinstance(node, ast.Assign) else
                       [node.target] if isinstance(node, (ast.AugAssign, ast.AnnAssign)) else [])
            for target in targets:
                for t in ast.walk(target):
                    if isinstance(t, ast.Attribute) and isinstance(t.value, ast.Name) \
                            and t.value.id == "self":
                        if method.name == "__init__":
                            declared.add(t.attr)
                        else:
                            found.setdefault(t.attr, method.name)
    return {a: m for a, m in found.items() if a not in declared}


def test_the_renderer_declares_its_attributes_in_init():
    found = _undeclared(_tree("renderer.py", "Renderer"))
    assert not found, f"Renderer methods set attributes __init__ does not: {found}"


def test_the_declaration_scan_sees_an_undeclared_attribute():
    cls = ast.parse("class R:\n    k = 1\n    def __init__(self):\n        self.a = 1\n"
                    "    def draw(self):\n        self.a, self.b = 2, 3\n        self.k += 1\n"
                    "        self.c += 1\n").body[0]
    assert _undeclared(cls) == {"b": "draw", "c": "draw"}
