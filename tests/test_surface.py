"""The fixedfunc.gl / fixedfunc.glu surface: names, values, signatures."""
import inspect
from pathlib import Path

import pytest

import fixedfunc
from fixedfunc import gl, glu
from fixedfunc.constants import GLenum

DATA = Path(__file__).parent / "data"


def test_exported_functions_are_exactly_the_intended_list():
    """No more, no less: adding a function means adding it to the list."""
    intended = DATA.joinpath("gl_functions.txt").read_text().split()
    exported = sorted(n for n in gl.__all__ if not n.startswith("GL_"))
    assert exported == sorted(intended)
    # (pytest's assertion rewriting, which marks the modules of a distribution
    # with a pytest11 entry point, adds @py_builtins and @pytest_ar: not names)
    assert sorted(n for n in dir(gl) if not n.startswith("_") and n.isidentifier()) == \
        sorted(gl.__all__)


def test_every_function_exists_in_pyopengl_with_the_same_name():
    import OpenGL.GL as pygl
    for name in gl.__all__:
        if name not in ("GL_PHONG_WIN", "GL_PHONG_HINT_WIN"):  # an extension PyOpenGL lacks
            assert hasattr(pygl, name), name


def test_constants_have_pyopengl_values_and_readable_reprs():
    import OpenGL.GL as pygl
    constants = [n for n in gl.__all__ if n.startswith("GL_")]
    assert len(constants) > 800
    for name in constants:
        value = getattr(gl, name)
        assert isinstance(value, GLenum) and repr(value) == name
        if name not in ("GL_PHONG_WIN", "GL_PHONG_HINT_WIN"):
            assert int(value) == int(getattr(pygl, name)), name
    assert gl.GL_PHONG_WIN == 0x80EA and gl.GL_PHONG_HINT_WIN == 0x80EB


def test_star_import_gives_the_surface():
    ns = {}
    exec("from fixedfunc.gl import *", ns)
    assert "glBegin" in ns and "GL_TRIANGLES" in ns and "_bind" not in ns


def test_aliases_carry_their_own_names():
    assert gl.glVertex3d.__name__ == "glVertex3d"
    assert gl.glColor4us.__name__ == "glColor4us"
    assert gl.glColor3bv.__name__ == "glColor3bv"
    assert gl.glTranslated.__name__ == "glTranslated"


@pytest.mark.parametrize("name", ["glBegin", "glVertex3f", "glColor4f", "glNormal3f",
                                  "glTexCoord2f", "glFrustum", "glOrtho", "glRotatef",
                                  "glViewport", "glClearColor", "glBlendFunc", "glPolygonMode",
                                  "glColorMask", "glReadPixels", "glGetFloatv", "glLoadMatrixf"])
def test_arity_matches_pyopengl(name):
    import OpenGL.GL as pygl
    ours = inspect.signature(getattr(gl, name))
    required = [p for p in ours.parameters.values() if p.default is inspect.Parameter.empty]
    theirs = getattr(pygl, name)
    arg_names = getattr(theirs, "argNames", None) or getattr(theirs, "pyConverterNames", None)
    if arg_names is not None:
        pyopengl_required = [a for a in arg_names if a not in ("array", "outputType", "params", "data")]
        assert len(required) == len(pyopengl_required), (name, ours, arg_names)


def test_glu_names_exist_in_pyopengl():
    import OpenGL.GLU as pyglu
    expected = {"gluPerspective", "gluLookAt", "gluOrtho2D", "gluPickMatrix", "gluProject",
                "gluUnProject", "gluNewQuadric", "gluDeleteQuadric", "gluQuadricNormals",
                "gluQuadricOrientation", "gluQuadricDrawStyle", "gluQuadricTexture",
                "gluQuadricCallback", "gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk",
                "gluErrorString", "gluScaleImage", "gluBuild1DMipmaps", "gluBuild2DMipmaps",
                "gluBuild3DMipmaps", "gluBuild1DMipmapLevels", "gluBuild2DMipmapLevels",
                "gluBuild3DMipmapLevels", "gluGetString", "gluCheckExtension",
                "gluUnProject4"}
    expected |= {"gluNewTess", "gluDeleteTess", "gluTessBeginPolygon", "gluTessEndPolygon",
                 "gluTessBeginContour", "gluTessEndContour", "gluTessVertex", "gluTessCallback",
                 "gluTessProperty", "gluGetTessProperty", "gluTessNormal", "gluBeginPolygon",
                 "gluNextContour", "gluEndPolygon"}
    expected |= {"gluNewNurbsRenderer", "gluDeleteNurbsRenderer", "gluNurbsProperty",
                 "gluGetNurbsProperty", "gluLoadSamplingMatrices", "gluBeginCurve",
                 "gluNurbsCurve", "gluEndCurve", "gluBeginSurface", "gluNurbsSurface",
                 "gluEndSurface", "gluBeginTrim", "gluPwlCurve", "gluEndTrim",
                 "gluNurbsCallback", "gluNurbsCallbackData", "gluNurbsCallbackDataEXT"}
    functions = {n for n in glu.__all__ if n.startswith("glu")}
    assert functions == expected
    for name in glu.__all__:
        assert hasattr(pyglu, name), name


def test_package_exports():
    for name in fixedfunc.__all__:
        assert hasattr(fixedfunc, name)
    assert fixedfunc.ERROR_CHECKING is True


def test_shaders_ship_as_package_data():
    from importlib import resources
    root = resources.files("fixedfunc.shaders")
    assert root.joinpath("ff_vertex.glsl").is_file()
    assert root.joinpath("common.glsl").read_text().startswith("//")
