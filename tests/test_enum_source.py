"""One enum source (issue 14): every GL enum fixedfunc/ (and benchmarks/, tools/)
uses comes from fixedfunc/constants.py (its generated tables, fixedfunc/_enums.py).
No module binds a GL_ name of its own (``GL_FOO = 0x1234``, ``GL_FOO =
int(C["GL_FOO"])``) or imports one from another module than constants (errors.py
for the error codes), no known enum value is written as a hex literal, and no
number stands for the enum its comment names; the internal GL 3+ names carry
PyOpenGL's values, are all used, and stay out of fixedfunc.gl's surface.  A static
scan: no context, no rendering."""
import ast
import importlib
import io
import pathlib
import re
import tokenize

import pytest

from fixedfunc import constants

PACKAGE = pathlib.Path(constants.__file__).parent
SOURCE = {"constants.py", "_enums.py"}
GL_NAME = re.compile(r"^_?(GL_[A-Za-z0-9_]+?)_?$")
# 4+ hex digits (0x0B50, 0x8D40): how enums are written; 0xFF, 0x100 are masks and sizes.
ENUMS = {**constants.CONSTANTS, **constants.INTERNAL_CONSTANTS}
ENUM_VALUES = set(map(int, ENUMS.values()))
# Integer masks (GL_ALL_ATTRIB_BITS is 0xFFFFFFFF too): numbers wherever they are.
MASKS = {0xFFFF, 0xFFFFFFFF}
# Hex literals that are numbers, not enums, though an enum has the value: (file, value): why.
NOT_ENUMS = {
    ("glut.py", 0x0203): "freeglut_ext.h's GLUT_INIT_PROFILE, a GLUT code",
    ("glut.py", 0x0080): "freeglut_ext.h's GLUT_MULTISAMPLE option, a GLUT code",
    **{("glu_mipmap.py", v): "a packed pixel type's component mask (libGLU's mipmap.c)"
       for v in (0x0001, 0x0003, 0x8000)},
}
# GL_ names a module binds on purpose: (file, name): why.
OWN_NAMES = {
    ("errors.py", name): "the error codes as plain ints (constants' values): glGetError's return"
    for name in ("GL_NO_ERROR", "GL_INVALID_ENUM", "GL_INVALID_VALUE", "GL_INVALID_OPERATION",
                 "GL_STACK_OVERFLOW", "GL_STACK_UNDERFLOW", "GL_OUT_OF_MEMORY")
}


def _literal_ints(node):
    """The ints a literal value holds (a number, a tuple of them; range(...) and
    int(...) count as one), or None."""
    if isinstance(node, ast.Constant) and type(node.value) is int:
        return [node.value]
    if isinstance(node, ast.Tuple) and node.elts and all(_literal_ints(e) for e in node.elts):
        return [v for e in node.elts for v in _literal_ints(e)]
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) \
            and node.func.id in ("range", "int"):
        return [0]
    return None


def scan(source, filename="<module>"):
    """The enum re-declarations, enums imported from another module than
    constants (errors.py's codes excepted), hex enum literals and numbers
    their comment names in ``source``: (line, what)."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom) and node.level == 1 \
                and node.module not in ("constants", "errors"):
            found += [(node.lineno, f"imports {a.name} from .{node.module}")
                      for a in node.names if GL_NAME.match(a.name)]
        targets = []
        if isinstance(node, ast.Assign):
            targets, value = node.targets, node.value
        elif isinstance(node, ast.AnnAssign) and node.value is not None:
            targets, value = [node.target], node.value
        names = [t.id for target in targets
                 for t in (target.elts if isinstance(target, ast.Tuple) else [target])
                 if isinstance(t, ast.Name) and GL_NAME.match(t.id)]
        if names and _literal_ints(value) is not None:
            for name in names:
                if (filename, name) not in OWN_NAMES:
                    found.append((node.lineno, f"binds {name}"))
    tokens = list(tokenize.generate_tokens(io.StringIO(source).readline))
    comments = {tok.start[0]: tok.string for tok in tokens if tok.type == tokenize.COMMENT}
    for tok in tokens:
        if tok.type != tokenize.NUMBER or not re.fullmatch(r"0[xX][0-9a-fA-F]+|\d+", tok.string):
            continue
        value = int(tok.string, 0)
        if tok.string[:2].lower() == "0x" and len(tok.string) >= 6:
            if value in ENUM_VALUES and value not in MASKS and (filename, value) not in NOT_ENUMS:
                found.append((tok.start[0], f"hex literal {tok.string}"))
        elif any(ENUMS.get(name) == value for name in
                 re.findall(r"GL_\w+", comments.get(tok.start[0], ""))):
            # a bare number its comment names: mode == 4  # GL_TRIANGLES
            found.append((tok.start[0], f"number {tok.string} named in its comment"))
    return found


def _modules():
    """fixedfunc/*.py, and benchmarks/ and tools/ (gen_enums.py is the table's source)."""
    root = PACKAGE.parent
    return sorted([p for p in PACKAGE.glob("*.py") if p.name not in SOURCE]
                  + list((root / "benchmarks").rglob("*.py"))
                  + [p for p in (root / "tools").glob("*.py") if p.name != "gen_enums.py"])


def test_no_module_declares_or_spells_an_enum():
    found = [f"{path.name}:{line}: {what}" for path in _modules()
             for line, what in scan(path.read_text(), path.name)]
    assert not found, "GL enums outside fixedfunc/constants.py:\n" + "\n".join(found)


def test_the_scan_catches_what_it_is_for():
    """The scan fails on each kind of violation (and passes the import form)."""
    bad = ("GL_LIGHTING = 0x0B50\n"
           "GL_FRONT, GL_BACK = 0x0404, 0x0405\n"
           "_GL_FOG = int(C['GL_FOG'])\n"
           "def f(r):\n"
           "    r.enable(0x0C11, 0x8D40)\n"
           "from .buffers import GL_ARRAY_BUFFER, BufferObjects\n"
           "strip = mode in (4, 5)  # GL_TRIANGLES, GL_TRIANGLE_STRIP\n")
    # lines 1 and 2 twice each: the binding and its hex values
    assert sorted(line for line, _ in scan(bad)) == [1, 1, 2, 2, 2, 2, 3, 5, 5, 6, 7, 7]
    good = ("from .constants import GL_LIGHTING, GL_FRAMEBUFFER\n"
            "from .errors import GL_INVALID_ENUM\n"
            "MASK = 0xFF\n"
            "def f(r):\n"
            "    r.enable(GL_LIGHTING, 0x1234)\n"
            "    return min(n, 2)  # loops: the first and the last\n")
    assert scan(good) == []


def test_internal_names_are_pyopengls_and_not_exported():
    import fixedfunc.gl as gl
    from tools import gen_enums
    internal = constants.INTERNAL_CONSTANTS
    assert internal and not set(internal) & set(constants.CONSTANTS)
    assert not set(internal) & set(gl.__all__)
    for name, value in internal.items():
        module = importlib.import_module(gen_enums.INTERNAL_MODULES.get(name, "OpenGL.GL"))
        assert int(getattr(module, name)) == value, name
        assert getattr(constants, name) is value and repr(value) == name
    # and each is used (the table holds what fixedfunc needs, no more)
    used = {word for p in _modules() for word in re.findall(r"\bGL_\w+", p.read_text())}
    assert not set(internal) - used


def test_generated_table_is_current():
    pytest.importorskip("OpenGL.GL")
    import contextlib
    from tools import gen_enums
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        gen_enums.main()
    assert out.getvalue() == (PACKAGE / "_enums.py").read_text()
