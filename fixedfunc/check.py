"""``fixedfunc check``: the GL, GLU and GLUT names a program uses that fixedfunc lacks.

Reads the program (and the modules beside it that it imports) with ``ast``,
without running it, and compares every name it takes from OpenGL with what
``fixedfunc run`` gives for that module (fixedfunc/run.py):

* ``from OpenGL.GL import glFoo`` and ``from OpenGL import GL`` then
  ``GL.glFoo``, ``import OpenGL.GL as gl`` then ``gl.glFoo``,
  ``OpenGL.GL.glFoo``;
* after ``from OpenGL.GL import *`` (or a star import of a local module that
  does one), every ``gl*``/``GL_*``, ``glu*``/``GLU_*`` and ``glut*``/``GLUT_*``
  name the file reads but does not define, by its prefix.
"""
import ast
import os
import re
import sys

_PREFIXES = (("glut", "OpenGL.GLUT"), ("GLUT_", "OpenGL.GLUT"), ("glu", "OpenGL.GLU"),
             ("GLU_", "OpenGL.GLU"), ("gl", "OpenGL.GL"), ("GL", "OpenGL.GL"))
_GL_NAME = re.compile(r"(gl|glu|glut)[A-Z0-9]\w*$|(GL|GLU|GLUT)_\w+$")


def _module_of(name):
    for prefix, module in _PREFIXES:
        if name.startswith(prefix):
            return module
    return "OpenGL.GL"


def _kind(module):
    """GL, GLU or GLUT for an OpenGL module name (OpenGL.GL.ARB.x is GL)."""
    parts = module.split(".")
    if parts[0] != "OpenGL" or len(parts) < 2:
        return None
    if parts[1] == "raw" and len(parts) > 2:
        parts = parts[1:]
    return parts[1] if parts[1] in ("GL", "GLU", "GLUT") else None


_NAMESPACES = {}


def available(module):
    """The names ``fixedfunc run`` gives for an OpenGL module (None: no such module)."""
    if module not in _NAMESPACES:
        from . import run
        mod = run.build_module(module)
        _NAMESPACES[module] = None if mod is None else set(vars(mod))
    return _NAMESPACES[module]


class _Uses(ast.NodeVisitor):
    def __init__(self):
        self.uses = []           # (module, name, line)
        self.aliases = {}        # local name -> OpenGL module it stands for
        self.star_gl = False     # a star import of OpenGL (maybe through a local module)
        self.star_modules = set()  # the OpenGL modules star-imported (OpenGL.GL.EXT.fog_coord...)
        self.defined = set()
        self.local_imports = []  # (module name, star?)
        self.loaded = []         # (name, line) of bare names read

    def visit_Import(self, node):
        for a in node.names:
            if a.name == "OpenGL" or a.name.startswith("OpenGL."):
                self.uses.append((a.name, None, node.lineno))
                if a.asname:
                    self.aliases[a.asname] = a.name
                else:
                    self.aliases["OpenGL"] = "OpenGL"
            else:
                self.local_imports.append((a.name, False))
                self.defined.add((a.asname or a.name).split(".")[0])

    def visit_ImportFrom(self, node):
        mod = node.module or ""
        if node.level == 0 and (mod == "OpenGL" or mod.startswith("OpenGL.")):
            self.uses.append((mod, None, node.lineno))
            for a in node.names:
                if a.name == "*":
                    self.star_gl = True
                    self.star_modules.add(mod)
                    continue
                sub = f"{mod}.{a.name}"
                if mod == "OpenGL" or (_kind(sub) and not _GL_NAME.match(a.name)):
                    self.aliases[a.asname or a.name] = sub
                    self.uses.append((sub, None, node.lineno))
                else:
                    self.uses.append((mod, a.name, node.lineno))
                self.defined.add(a.asname or a.name)
            return
        self.local_imports.append(("." * node.level + mod, any(a.name == "*" for a in node.names)))
        for a in node.names:
            if a.name != "*":
                self.defined.add(a.asname or a.name)

    def visit_Attribute(self, node):
        chain = []
        n = node
        while isinstance(n, ast.Attribute):
            chain.append(n.attr)
            n = n.value
        if isinstance(n, ast.Name) and n.id in self.aliases:
            chain.reverse()
            module = self.aliases[n.id]
            # OpenGL.GL.glFoo: walk down the package parts first.
            while chain and (module == "OpenGL" or not _GL_NAME.match(chain[0])) and \
                    _kind(f"{module}.{chain[0]}") is not None and \
                    not _GL_NAME.match(chain[0]):
                module = f"{module}.{chain.pop(0)}"
            if chain and _kind(module):
                self.uses.append((module, chain[0], node.lineno))
            elif chain and module == "OpenGL" and chain[0] in ("error", "arrays"):
                pass
            return
        self.generic_visit(node)

    def visit_Name(self, node):
        if isinstance(node.ctx, ast.Load):
            self.loaded.append((node.id, node.lineno))
        else:
            self.defined.add(node.id)

    def _define(self, node):
        self.defined.add(node.name)
        self.generic_visit(node)

    visit_FunctionDef = visit_AsyncFunctionDef = visit_ClassDef = _define

    def visit_arg(self, node):
        self.defined.add(node.arg)


def _parse(path):
    with open(path, "rb") as f:
        source = f.read()
    return ast.parse(source, filename=path)


def _local_module(name, folder):
    base = name.lstrip(".")
    if not base:
        return None
    rel = os.path.join(folder, *base.split("."))
    for candidate in (rel + ".py", os.path.join(rel, "__init__.py")):
        if os.path.isfile(candidate):
            return candidate
    return None


def analyse(script):
    """{module: {name: first line}} of what ``script`` and its local
    imports use that fixedfunc lacks; the name is None for a whole module."""
    missing = {}
    seen = set()
    exports = {}

    def visit(path):
        path = os.path.abspath(path)
        if path in seen:
            return exports.get(path, (False, set(), set()))
        seen.add(path)
        exports[path] = (False, set(), set())
        tree = _parse(path)
        uses = _Uses()
        uses.visit(tree)
        star = uses.star_gl
        star_modules = set(uses.star_modules)
        defined = set(uses.defined)
        folder = os.path.dirname(path)
        for name, is_star in uses.local_imports:
            local = _local_module(name, folder)
            if local is None:
                continue
            sub_star, sub_defined, sub_modules = visit(local)
            if is_star:
                star = star or sub_star
                defined |= sub_defined
                star_modules |= sub_modules
        where = os.path.relpath(path)
        for module, name, line in uses.uses:
            names = available(module)
            if names is None:
                missing.setdefault(module, {}).setdefault(None, f"{where}:{line}")
            elif name is not None and name not in names:
                missing.setdefault(module, {}).setdefault(name, f"{where}:{line}")
        if star:
            for name, line in uses.loaded:
                if name in defined or not _GL_NAME.match(name):
                    continue
                module = _module_of(name)
                if name not in available(module) and not any(
                        name in (available(m) or ()) for m in star_modules):
                    missing.setdefault(module, {}).setdefault(name, f"{where}:{line}")
        exports[path] = (star, defined, star_modules)
        return exports[path]

    visit(script)
    return missing


def main(scripts, file=sys.stdout):
    """Print what each script lacks; 1 when anything is missing, 2 when a
    script cannot be read."""
    status = 0
    for script in scripts:
        try:
            missing = analyse(script)
        except FileNotFoundError:
            print(f"fixedfunc check: no such script: {script}", file=sys.stderr)
            status = 2
            continue
        except SyntaxError as exc:
            print(f"fixedfunc check: {script}:{exc.lineno}: cannot parse it: {exc.msg}",
                  file=sys.stderr)
            status = 2
            continue
        count = sum(len(v) for v in missing.values())
        if not count:
            print(f"{script}: fixedfunc has every GL, GLU and GLUT name it uses")
            continue
        status = max(status, 1)
        print(f"{script}: fixedfunc lacks {count} name{'s' if count != 1 else ''} it uses")
        for module in sorted(missing):
            names = missing[module]
            if None in names:
                print(f"  {module} (the whole module; first imported at {names[None]})")
            listed = sorted(n for n in names if n is not None)
            if listed:
                print(f"  {module}: " + ", ".join(f"{n} ({names[n]})" for n in listed))
    return status
