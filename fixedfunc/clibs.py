"""C libraries by their usual file names first.

``ctypes.util.find_library`` runs ``ldconfig -p`` (or a compiler) in a
subprocess on Linux: 4-15 ms of wall clock a call, and three were made
before a process's first frame (libm twice at import, libEGL for the
context).  ``ctypes.CDLL`` of a soname searches as the dynamic linker does,
with no subprocess; find_library stays the fallback (other systems, other
sonames).
"""
import ctypes
import ctypes.util
import functools


@functools.lru_cache(maxsize=None)
def find(name, *sonames):
    """A name ``ctypes.CDLL`` loads for library ``name``: the first of
    ``sonames`` that loads, else ``ctypes.util.find_library(name)`` (None
    where that finds nothing either)."""
    for soname in sonames:
        try:
            ctypes.CDLL(soname)
        except OSError:
            continue
        return soname
    return ctypes.util.find_library(name)
