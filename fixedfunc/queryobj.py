"""Occlusion queries (GL 1.5, ARB_occlusion_query): glGenQueries,
glBeginQuery/glEndQuery(GL_SAMPLES_PASSED), glGetQueryObject{i,ui}v,
glGetQueryiv, glIsQuery, glDeleteQueries, as Mesa 22.3's queryobj.c keeps
them, with PyOpenGL's names and forms.

The samples are counted by a real GL_SAMPLES_PASSED query of the core
context around fixedfunc's own draws into its frame (the pending batch is
drawn first at glBeginQuery and at glEndQuery), so the count is what the
same rasterizer passes for the same fragments.  State (``state.query_objects``):
names handed out after the highest one ever used; a name is a query
(glIsQuery) once begun; glBeginQuery of a name never generated creates it
(a compatibility profile's rule).  glBeginQuery/glEndQuery are compiled
into display lists (Mesa's save_BeginQuery); the other calls run at once.
"""
import ctypes

import numpy as np

from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from .constants import (
    GL_CURRENT_QUERY, GL_QUERY_COUNTER_BITS, GL_QUERY_RESULT, GL_QUERY_RESULT_AVAILABLE,
    GL_SAMPLES_PASSED,
)

COUNTER_BITS = 64  # llvmpipe's, for GL_SAMPLES_PASSED

__all__ = []


class Query:
    __slots__ = ("name", "target", "glo", "result", "active")

    def __init__(self, name):
        self.name, self.target, self.glo = name, None, 0
        self.result = None  # the count, once read
        self.active = False


class QueryObjects:
    """The query objects of a context (``state.query_objects``)."""

    def __init__(self, state):
        self.state = state
        self.objects = {}   # name -> Query (None: generated, never begun)
        self.highest = 0
        self.current = None  # the active GL_SAMPLES_PASSED query

    @property
    def raw(self):
        return self.state.driver.raw

    def _flush(self):
        self.state.asm.mesa_flush()
        self.state.driver.flush()

    # -- compiled into lists (State.query_command) ------------------------------
    def command(self, name, *args):
        return getattr(self, name)(*args)

    def begin(self, target, name):
        """Mesa's _mesa_BeginQuery: the target, an active one, id 0, then the
        object (created when new; a target other than its own refused)."""
        if target != GL_SAMPLES_PASSED:
            return self.state.error(GL_INVALID_ENUM)
        if self.current is not None or name == 0:
            return self.state.error(GL_INVALID_OPERATION)
        q = self.objects.get(name)
        if q is None:
            q = self.objects[name] = Query(name)
            self.highest = max(self.highest, name)
        elif q.active or (q.target is not None and q.target != target):
            return self.state.error(GL_INVALID_OPERATION)
        self._flush()
        if not q.glo:
            out = (ctypes.c_uint * 1)()
            self.raw.glGenQueries(1, out)
            q.glo = out[0]
        q.target, q.active, q.result = int(target), True, None
        self.current = q
        self.raw.glBeginQuery(GL_SAMPLES_PASSED, q.glo)
        return None

    def end(self, target):
        if target != GL_SAMPLES_PASSED:
            return self.state.error(GL_INVALID_ENUM)
        if self.current is None:
            return self.state.error(GL_INVALID_OPERATION)
        self._flush()
        self.raw.glEndQuery(GL_SAMPLES_PASSED)
        self.current.active = False
        self.current = None
        return None

    # -- run at once (State.query_op) -----------------------------------------------
    def op(self, name, *args):
        return getattr(self, name)(*args)

    def gen(self, n):
        if n < 0:
            self.state.error(GL_INVALID_VALUE)
            return []
        names = list(range(self.highest + 1, self.highest + 1 + n))
        for name in names:
            self.objects[name] = None
        self.highest += n
        return names

    def delete(self, names):
        for name in names:
            q = self.objects.pop(int(name), None) if int(name) else None
            if q is None:
                continue
            if q.active:  # (Mesa ends an active query it deletes)
                self.end(q.target)
            if q.glo:
                self.raw.glDeleteQueries(1, (ctypes.c_uint * 1)(q.glo))

    def is_query(self, name):
        q = self.objects.get(int(name))
        return 1 if q is not None and q.target is not None else 0

    def get_query(self, target, pname):
        if target != GL_SAMPLES_PASSED:
            self.state.error(GL_INVALID_ENUM)
            return None
        if pname == GL_CURRENT_QUERY:
            return 0 if self.current is None else self.current.name
        if pname == GL_QUERY_COUNTER_BITS:
            return COUNTER_BITS
        self.state.error(GL_INVALID_ENUM)
        return None

    def get_object(self, name, pname):
        """glGetQueryObject's value: a never-begun, unknown or active query is
        GL_INVALID_OPERATION, then a bad pname GL_INVALID_ENUM."""
        q = self.objects.get(int(name)) if int(name) else None
        if q is None or q.active or q.target is None:
            self.state.error(GL_INVALID_OPERATION)
            return None
        if pname == GL_QUERY_RESULT:
            if q.result is None:
                out = (ctypes.c_uint * 1)()
                self.raw.glGetQueryObjectuiv(q.glo, GL_QUERY_RESULT, out)
                q.result = int(out[0])
            return q.result
        if pname == GL_QUERY_RESULT_AVAILABLE:
            if q.result is not None:
                return 1
            out = (ctypes.c_uint * 1)()
            self.raw.glGetQueryObjectuiv(q.glo, GL_QUERY_RESULT_AVAILABLE, out)
            return int(out[0])
        self.state.error(GL_INVALID_ENUM)
        return None


# -- the gl functions -----------------------------------------------------------------
def _export(func):
    __all__.append(func.__name__)
    return func


@_export
def glGenQueries(n, ids=None):
    """PyOpenGL's: always a uint32 array (one name too)."""
    names = _gl._s.query_op("gen", int(n))
    if names is None:
        names = [0] * max(int(n), 0)
    if ids is not None:
        np.asarray(ids).reshape(-1)[:len(names)] = names
        return ids
    return np.array(names, np.uint32)


@_export
def glDeleteQueries(n, ids=None):
    """glDeleteQueries(n, ids) or PyOpenGL's glDeleteQueries(ids)."""
    if ids is None:
        ids = np.ravel(np.asarray(n, np.int64))
        n = len(ids)
    if int(n) < 0:
        return _gl._s.error(GL_INVALID_VALUE)
    names = [int(v) for v in np.ravel(np.asarray(ids, np.int64))[:int(n)]]
    _gl._s.query_op("delete", names)


@_export
def glIsQuery(id):
    return _gl._s.query_op("is_query", int(id)) or 0


@_export
def glBeginQuery(target, id):
    _gl._s.query_command("begin", int(target), int(id))


@_export
def glEndQuery(target):
    _gl._s.query_command("end", int(target))


@_export
def glGetQueryiv(target, pname, params=None):
    return _out(_gl._s.query_op("get_query", int(target), int(pname)), params, np.int32)


@_export
def glGetQueryObjectiv(id, pname, params=None):
    return _out(_gl._s.query_op("get_object", int(id), int(pname)), params, np.int32)


@_export
def glGetQueryObjectuiv(id, pname, params=None):
    return _out(_gl._s.query_op("get_object", int(id), int(pname)), params, np.uint32)


def _out(value, params, dtype):
    """PyOpenGL's return: a numpy scalar of the type (into ``params`` when given)."""
    if value is None:
        return None
    if params is not None:
        np.asarray(params).reshape(-1)[0] = value
        return params
    return dtype(np.array(value).astype(dtype))


from . import gl as _gl  # noqa: E402  (at the bottom: gl re-exports this module)
