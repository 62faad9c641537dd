"""The secondary color gl functions (GL 1.4, EXT_secondary_color), with PyOpenGL's names.

glSecondaryColor3{b,s,i,f,d,ub,us,ui}[v] are vertex attribute calls like
glColor3*: one record in the command stream (immediate.SECONDARY), the
integer forms converted as Mesa's vbo_attrib_tmp.h converts them (the same
macros as glColor3's: UBYTE_TO_FLOAT, BYTE_TO_FLOAT, ...), alpha 1.  They
are made from the same source as glColor3's fast and slow paths, compiled in
fixedfunc.gl's namespace so that they emit where its glColor3f emits
(the stream, or a list being compiled).  glSecondaryColorPointer is the
color array's twin (arrays.py).  fixedfunc.gl re-exports these names and
puts the EXT ones (:func:`ext_names`) in its _EXTENSION_NAMES, which
``fixedfunc run`` serves as OpenGL.GL.EXT.secondary_color.
"""
from .immediate import SECONDARY
from .constants import GL_SECONDARY_COLOR_ARRAY as _GL_SECONDARY_COLOR_ARRAY

__all__ = []

# suffix -> (argument codes, the conversion of one checked value ``c``), as
# gl.py's glColor3<suffix> converts.
_FORMS = {
    "ub": ("BBB", "{c} / 255.0"),
    "b": ("bbb", "(2 * {c} + 1) * _SIGNED_BYTE_SCALE"),
    "us": ("HHH", "{c} * _SHORT_SCALE"),
    "s": ("hhh", "(2 * {c} + 1) * _SHORT_SCALE"),
    "ui": ("III", "{c} * _INT_SCALE"),
    "i": ("iii", "_int_to_float({c})"),
}


def make(namespace):
    """The functions, compiled in ``namespace`` (fixedfunc.gl's globals: its
    _emit, _rec, _reals, conversions), their integer packers added to it."""
    tag = repr(float(SECONDARY))
    src = [
        f"def glSecondaryColor3f(red, green, blue):\n"
        f"    try:\n"
        f"        _emit(_rec({tag}, red, green, blue, 1.0))\n"
        f"    except _BAD:\n"
        f"        _emit(_rec({tag}, *_reals((red, green, blue)), 1.0))\n",
        f"def glSecondaryColor3fv(v):\n"
        f"    try:\n"
        f"        r, g, b = v\n"
        f"    except (TypeError, ValueError):\n"
        f"        r, g, b = _flat(v, 3)\n"
        f"    try:\n"
        f"        _emit(_rec({tag}, r, g, b, 1.0))\n"
        f"    except _BAD:\n"
        f"        _emit(_rec({tag}, *_elements((r, g, b)), 1.0))\n"]
    for t, (codes, conv) in _FORMS.items():
        namespace[f"_sc_p{t}"], namespace[f"_sc_u{t}"] = namespace["_integers"](codes)
        values = ", ".join(conv.format(c=c) for c in ("red", "green", "blue"))
        src.append(f"def glSecondaryColor3{t}(red, green, blue):\n"
                   f"    try:\n"
                   f"        red, green, blue = _sc_u{t}(_sc_p{t}(red, green, blue))\n"
                   f"    except _BAD:\n"
                   f"        red, green, blue = _reals((red, green, blue))\n"
                   f"    _emit(_rec({tag}, {values}, 1.0))\n")
    functions = {}
    exec(compile("".join(src), "<fixedfunc.secondarygl>", "exec"), namespace, functions)  # noqa: S102
    alias, vector = namespace["_alias"], namespace["_vector_form"]
    functions["glSecondaryColor3d"] = alias(functions["glSecondaryColor3f"], "glSecondaryColor3d")
    functions["glSecondaryColor3dv"] = alias(functions["glSecondaryColor3fv"],
                                             "glSecondaryColor3dv")
    for t in _FORMS:
        name = f"glSecondaryColor3{t}"
        functions[name + "v"] = vector(functions[name], 3, name + "v")
    for func in functions.values():
        func.__module__ = "fixedfunc.gl"
    __all__.extend(sorted(functions) + ["glSecondaryColorPointer"])
    return functions


def glSecondaryColorPointer(size, type, stride, pointer):
    """The secondary color array: sizes 3 and 4, every type, normalized (Mesa's
    _mesa_SecondaryColorPointer checks it as glColorPointer).  None, as
    PyOpenGL's (the bare C entry point, not a glColorPointer-style wrapper
    that hands the array back)."""
    from . import gl
    gl._s.array_pointer(_GL_SECONDARY_COLOR_ARRAY, int(size), int(type), int(stride),
                               pointer)


def ext_names(functions):
    """OpenGL.GL.EXT.secondary_color's names: the same functions under the
    EXT names (the code keeps its own name, which the slow path reads its
    argument type from)."""
    out = {}
    for name, func in functions.items():
        ext = name + "EXT"
        clone = type(func)(func.__code__, func.__globals__, ext, func.__defaults__,
                           func.__closure__)
        clone.__qualname__ = ext
        clone.__doc__ = func.__doc__
        clone.__module__ = func.__module__
        out[ext] = clone
    return out
