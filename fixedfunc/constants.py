"""GL enums as named ints: the one source of every GL enum fixedfunc uses.

Every constant is a :class:`GLenum`: an ``int`` whose ``repr`` is its name, so
error messages read ``GL_LIGHT0`` rather than ``16384``.  The tables themselves
are generated (see ``_enums.py``); this module only wraps them.  Modules take
their enums from here (``from .constants import GL_LIGHT0``), never as a number
of their own (tests/test_enum_source.py).

:data:`CONSTANTS` is PyOpenGL's GL 2.1 surface, what ``fixedfunc.gl`` exports.
The GL 3+ and extension names fixedfunc uses itself (raw calls on the core
context beneath, formats and pnames the 2.1 calls take) are module attributes
here too, but only in :data:`INTERNAL_CONSTANTS`: not exported, and not what
:func:`enum_name` reads.
"""
from ._enums import ENUMS, INTERNAL


class GLenum(int):
    """An int that remembers its GL name (like PyOpenGL's IntConstant)."""

    def __new__(cls, name, value):
        if not 0 <= value < 1 << 32:  # (a GLenum, GLbitfield or GLuint: gl._checked relies on it)
            raise ValueError(f"{name}: {value} is not a 32-bit unsigned value")
        self = int.__new__(cls, value)
        self.name = name
        return self

    def __repr__(self):
        return self.name

    __str__ = __repr__

    def __reduce__(self):
        return (GLenum, (self.name, int(self)))


CONSTANTS = {name: GLenum(name, value) for name, value in ENUMS}
INTERNAL_CONSTANTS = {name: GLenum(name, value) for name, value in INTERNAL}

# Reverse lookup for messages.  Many names share a value (GL_ZERO, GL_POINTS,
# GL_NONE, GL_FALSE are all 0); the first name in the table wins unless a
# caller passes the names it expects.
_BY_VALUE = {}
for _name, _value in ENUMS:
    _BY_VALUE.setdefault(_value, _name)


def enum_name(value, candidates=None):
    """Return a readable name for ``value``: one of ``candidates`` if given."""
    if isinstance(value, GLenum):
        return value.name
    if candidates:
        for name in candidates:
            if CONSTANTS[name] == value:
                return name
    try:
        return _BY_VALUE.get(int(value), f"0x{int(value):X}")
    except (TypeError, ValueError):
        return repr(value)


globals().update(CONSTANTS)
globals().update(INTERNAL_CONSTANTS)
