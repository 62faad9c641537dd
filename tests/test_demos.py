"""The demos: real PNGs from the command line, and the porting promise.

Each demo is a legacy program whose only fixedfunc-specific line is
``from fixedfunc.gl import *``.  The test swaps that line for PyOpenGL's,
runs the program on Mesa's fixed-function pipeline, and compares frames.
"""
import subprocess
import sys
import types
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from fixedfunc import testing

DEMOS = Path(__file__).resolve().parent.parent / "demos"
PROGRAMS = {"redbook_light": (500, 500), "redbook_material": (600, 450)}


@pytest.mark.parametrize("name", sorted(PROGRAMS))
def test_demo_writes_a_png(tmp_path, name):
    out = tmp_path / f"{name}.png"
    r = subprocess.run([sys.executable, str(DEMOS / f"{name}.py"), str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    with Image.open(out) as img:
        assert img.format == "PNG" and img.size == PROGRAMS[name]
        assert not testing.image_is_blank(np.asarray(img))


def _load(name, flavour):
    """Import demos/<name>.py with its gl import pointing at ``flavour``."""
    source = (DEMOS / f"{name}.py").read_text()
    if flavour == "pyopengl":
        assert "from fixedfunc.gl import *" in source
        source = source.replace("from fixedfunc.gl import *", "from OpenGL.GL import *")
    module = types.ModuleType(name)
    module.__file__ = str(DEMOS / f"{name}.py")
    saved = {k: sys.modules.get(k) for k in PROGRAMS}
    sys.modules[name] = module
    try:
        for other in PROGRAMS:  # sibling imports get the same flavour
            if other != name and f"from {other} import" in source:
                sys.modules[other] = _load(other, flavour)
        exec(compile(source, module.__file__, "exec"), module.__dict__)
    finally:
        for k, v in saved.items():
            if v is None:
                sys.modules.pop(k, None)
            else:
                sys.modules[k] = v
    return module


@pytest.mark.parametrize("name", sorted(PROGRAMS))
def test_only_the_imports_change(backend, name):
    w, h = PROGRAMS[name]
    w, h = w // 4, h // 4

    def run(module):
        module.init()
        module.reshape(w, h)
        module.display()

    mesa = _load(name, "pyopengl")
    expected = testing.render_mesa(lambda gl, glu: run(mesa), w, h)
    ours = _load(name, "fixedfunc")
    actual = testing.render_fixedfunc(lambda gl, glu: run(ours), w, h, backend)
    testing.assert_images_match(expected, actual, f"demo-{name}-{backend}")
