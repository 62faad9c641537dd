"""Display lists (GL 2.1 section 5.4).

While a list is being compiled, the gl functions talk to a
:class:`ListRecorder` instead of the state.  It records each command in
order; commands GL never compiles (queries, client-array state, list
management, glFinish...) run at once instead.  Vertices go into the
recorder's own command stream, in the assembler's record format.

At glEndList the recording is compiled: runs of glBegin/glEnd pairs with no
state change between them become one *geometry chunk*, built once into a
:class:`~fixedfunc.vertexdata.StaticSource` on the GPU, so calling the list
costs no Python work per vertex.  Attributes the chunk never sets take the
value current when the list is called (a vertex attribute constant), and
after the chunk the state's current values are those it left, as if its
commands had run.  A chunk that cannot be prebuilt (a primitive left open
across the list's end, glMaterial between glBegin and glEnd, a color set
only after some vertices) is replayed through the assembler instead, which
is what GL does anyway.

Errors follow Mesa's list compiler (vbo_save_api.c, dlist.c): what can be
checked at compile time (a bad glBegin mode, a glBegin inside a compiled
primitive, a bad glDrawArrays/glDrawElements) is compiled as an error and
reported each time the list runs, and the erroneous command is dropped.
With GL_COMPILE_AND_EXECUTE every command also runs as it is compiled, so
its errors come at once and a glGet in the middle sees the state of then.
"""
from array import array
from types import FunctionType

import numpy as np

from .capabilities import MAX_LIST_NESTING
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from .immediate import (ATTRIBUTE_TAGS, COLOR, EDGE, FOGCOORD, RECORD, SECONDARY,
                        TEXCOORD_COLUMNS,
                        TEXCOORD_TAGS,
                        VERTEX, Assembler, emit_element, new_stream)
from .primitives import PRIMITIVE_CLASS
from .vertexdata import StaticSource
from .constants import GL_COMPILE, GL_COMPILE_AND_EXECUTE
from .drawarrays import ELEMENT_TYPES

# State methods GL never compiles into a list: they act when called.
IMMEDIATE = frozenset({
    "get", "get_light_values", "get_material_values", "get_error", "is_enabled",
    "get_string", "read_pixels", "finish", "flush", "array_pointer", "enable_client_state",
    "interleaved_arrays", "push_client_attrib", "pop_client_attrib", "gen_lists",
    "delete_lists", "is_list", "pixel_store", "client_active_texture",
    "render_mode", "select_buffer", "feedback_buffer",  # (not compiled: dlist.c)
    "buffer_op", "buffer_query", "query_op",  # (glBeginQuery/glEndQuery are compiled)
    "get_pointer",
})


# -- the items of a compiled list ---------------------------------------------
# A compiled list is a sequence of typed items, each running itself:
# ``item.run(lists)`` with the context's DisplayLists (CompiledList keeps the
# bound ``run`` of each, so calling a list is one loop of bound calls).

class Item:
    __slots__ = ()

    def release(self):
        """Free what the item holds on the GPU (nothing, for most)."""


def _function(cls, name):
    """The plain function ``cls`` defines (or inherits) as ``name``, or None."""
    key = (cls, name)
    if key not in _FUNCTIONS:
        raw = next((k.__dict__[name] for k in cls.__mro__ if name in k.__dict__), None)
        _FUNCTIONS[key] = raw if isinstance(raw, FunctionType) else None
    return _FUNCTIONS[key]


_FUNCTIONS = {}


def _refused(inside, *args):
    """A command GL does not allow inside glBegin/glEnd, run there from a
    list (InsideBeginEnd.__getattr__'s)."""
    inside.outside.error(GL_INVALID_OPERATION)


class StateItem(Item):
    """A state command: ``method(*args)`` on the state, or inside
    glBegin/glEnd on what the state allows there.  Both are resolved when
    the list is compiled: the state's command bound to it (its class's
    function, or a part's method the state holds: lighting's glLight...),
    and the InsideBeginEnd function."""
    __slots__ = ("command", "args", "inside")

    def __init__(self, state, method, args):
        self.args = args
        # (a command the state holds only as an attribute acts through its
        # class's _mode_ function: state.ATTRIBUTE_COMMANDS)
        function = _function(type(state), method) or _function(type(state), "_mode_" + method)
        self.command = function.__get__(state) if function is not None else \
            getattr(state, method, None) or _late(state, method)
        self.inside = _function(type(state.inside), method) or _refused

    def run(self, lists):
        state = lists.state
        if state.asm.mode is not None:
            self.inside(state.inside, *self.args)
        else:
            self.command(*self.args)


def _late(state, method):
    """A command the state does not have: looked up when run (and failing
    there, as a call of it outside a list would)."""
    def command(*args):
        return getattr(state, method)(*args)
    return command


class ErrorItem(Item):
    """An error Mesa compiled into the list: reported each time it runs."""
    __slots__ = ("code",)

    def __init__(self, code):
        self.code = code

    def run(self, lists):
        lists.state.error(self.code)


class GlslItem(Item):
    """glUseProgram / glUniform* / glVertexAttrib: the context's GLSLState
    command (glsl.py), resolved when compiled, checked when run."""
    __slots__ = ("command", "args", "anywhere")

    def __init__(self, state, method, args):
        from .glsl import glsl_state
        self.command = getattr(glsl_state(state), method)
        self.args = args
        self.anywhere = method == "vertex_attrib"  # (allowed inside glBegin/glEnd)

    def run(self, lists):
        """(glsl.run_listed's check, then the command)"""
        if lists.state.asm.mode is not None and not self.anywhere:
            return lists.state.error(GL_INVALID_OPERATION)
        self.command(*self.args)


class CallItem(Item):
    """glCallList inside the list."""
    __slots__ = ("name",)

    def __init__(self, name):
        self.name = name

    def run(self, lists):
        lists.call(self.name)


class CallListsItem(Item):
    """glCallLists inside the list (the names offset by glListBase when run)."""
    __slots__ = ("names",)

    def __init__(self, names):
        self.names = names

    def run(self, lists):
        lists.call_many(self.names)


def _begin_step(lists, mode):
    lists.target().begin(mode)


def _end_step(lists):
    lists.target().end()


def _material_step(lists, face, pname, params):
    lists.target().material(face, pname, params)


def _error_step(lists, code):
    lists.state.error(code)


def _generic_step(lists, vertex_attrib, index, values):
    vertex_attrib(index, values)  # (GLSLState.vertex_attrib, bound when compiled)


# What each kind of chunk event does when the chunk is replayed.
_STEPS = {"begin": _begin_step, "end": _end_step, "material": _material_step,
          "error": _error_step, "generic": _generic_step}


class Chunk(Item):
    """Recorded immediate-mode geometry between two state commands."""

    def __init__(self, start):
        self.start = start  # first record of the chunk in the recorder's stream
        # Events, each (kind, record index, payload...): ("begin", at, mode) /
        # ("end", at) / ("material", at, face, pname, params) /
        # ("generic", at, index, values) / ("error", at, code): a compiled error
        self.events = []
        self.open = None  # mode of a glBegin not yet matched by glEnd
        self.cls = None
        self.static = None  # a StaticSource, when it could be prebuilt
        self.finals = ()  # records that set the current values after the chunk
        self.units = ()  # the record tags of the texcoord units 1-7 the chunk sets
        self.errors = ()  # compiled errors, reported when the chunk runs
        self.begins = False  # whether the chunk starts with a glBegin
        self.draws = False  # whether it has a glBegin at all
        self.records = None  # float32 (n, 5): the stream, for replay

    def mixes(self, mode):
        """Whether a glBegin of ``mode`` cannot join this chunk's draw."""
        return self.cls is not None and PRIMITIVE_CLASS.get(mode) != self.cls

    def compile(self, mgl, stream, state):
        """Take the chunk's records out of ``stream`` (flat) and prebuild."""
        # Event positions become relative to the chunk.
        s0 = self.start
        self.events = [(e[0], e[1] - s0) + tuple(e[2:]) for e in self.events]
        self.errors = tuple(e[2] for e in self.events if e[0] == "error")
        # The events as replay runs them: (record index, step, its arguments);
        # a glVertexAttrib's step gets the command it runs.
        generic = ()
        if any(e[0] == "generic" for e in self.events):
            from .glsl import glsl_state
            generic = (glsl_state(state).vertex_attrib,)
        self.steps = tuple((e[1], _STEPS[e[0]], generic + e[2:] if e[0] == "generic" else e[2:])
                           for e in self.events)
        self.begins = bool(self.events) and self.events[0][0] == "begin"
        self.draws = any(e[0] == "begin" for e in self.events)
        self.records = np.array(stream, np.float32).reshape(-1, RECORD) if stream else \
            np.zeros((0, RECORD), np.float32)
        finals = []
        tags = self.records[:, 0]
        # (texcoord units 1-7, the fog coordinate and the secondary color only
        # where the chunk sets them)
        units = tuple(t for t in TEXCOORD_TAGS[1:] + (FOGCOORD, SECONDARY) if (tags == t).any())
        self.units = units
        for tag in ATTRIBUTE_TAGS + units:
            for i in range(len(stream) - RECORD, -1, -RECORD):
                if stream[i] == tag:
                    finals.append(tuple(stream[i:i + RECORD]))
                    break
        self.finals = tuple(finals)
        self.segment_current = self._segment_current()
        self.segment_secondary_current = self._segment_current(SECONDARY)
        if self._prebuildable():
            self.static = self._build(mgl)
            self.static.color_current = self.segment_current[0]
            self.static.secondary_current = self.segment_secondary_current[0]

    def _segment_current(self, tag=COLOR):
        """Per primitive of the chunk, whether its color (or the attribute of
        record ``tag``: the secondary color's alike) is the current color
        when the list runs.  Mesa's list compiler (vbo_save) makes a vertex
        list node of primitives with nothing between them (an attribute set
        outside glBegin/glEnd is a state command of its own); a glColor in
        one of them grows the node's vertex format, which starts a new node
        (vbo_save wraps its store): the color is varying from that primitive
        on, current before it (checked against Mesa in test_interpolation)."""
        tags = self.records[:, 0]
        color = tags == tag
        out, begin, last_end, varying = [], None, None, False
        for event in self.events:
            if event[0] == "begin":
                begin = event[1]
                if last_end is None or begin != last_end:
                    varying = False  # a new node, its format empty
            elif event[0] == "end" and begin is not None:
                varying = varying or bool(color[begin:event[1]].any())
                out.append(not varying)
                last_end, begin = event[1], None
        return out

    def _prebuildable(self):
        if self.open is not None or any(e[0] in ("material", "generic") for e in self.events):
            return False
        if not any(e[0] == "begin" for e in self.events) or self.cls is None:
            return False
        if len(set(self.segment_current)) > 1 or len(set(self.segment_secondary_current)) > 1:
            return False  # (drawn in runs by the assembler: replayed)
        # Every vertex inside a glBegin/glEnd, and each attribute either set
        # before the first vertex or never.
        tags = self.records[:, 0]
        inside = np.zeros(len(tags), bool)
        begin = None
        for event in self.events:
            if event[0] == "begin":
                begin = event[1]
            elif event[0] == "end":
                inside[begin:event[1]] = True
        vertices = np.flatnonzero(tags == VERTEX)
        if not len(vertices) or not inside[vertices].all() or (tags == EDGE).any():
            return False  # (edge flags are replayed: they only matter unfilled)
        first_vertex = vertices[0]
        for tag in ATTRIBUTE_TAGS + self.units:
            hits = np.flatnonzero(tags == tag)
            if len(hits) and hits[0] > first_vertex:
                return False
        return True

    def _build(self, mgl):
        asm = Assembler()
        del asm.stream[:]  # no seeds: unset attributes are left out below
        tags = self.records[:, 0]
        # Seed each attribute the chunk sets with its first value, so the
        # assembler's forward fill has a value for every vertex.
        seeds = []
        present = []
        for tag in ATTRIBUTE_TAGS:
            hits = np.flatnonzero(tags == tag)
            if len(hits):
                seeds.extend(self.records[hits[0]].tolist())
                present.append(tag)
            else:
                seeds.extend((tag,) + _NEUTRAL[tag])
        offset = len(seeds) // RECORD
        asm.stream.extend(seeds)
        asm.stream.frombytes(self.records.tobytes())  # (float32, as the stream)
        for event in self.events:
            if event[0] == "begin":
                mode, start = event[2], event[1] + offset
            elif event[0] == "end":
                asm.segments.append((mode, start, event[1] + offset, 0))
        batch = asm.build()
        columns = {"a_position": batch.positions}
        names = {1.0: "a_color", 2.0: "a_normal", 3.0: "a_texcoord"}
        for tag in present:
            values = batch.attributes[tag]
            columns[names[tag]] = values[:, :3] if tag == 2.0 else values
        for unit, values in batch.texcoords.items():  # (each set before the first vertex)
            columns[TEXCOORD_COLUMNS[unit]] = values
        if batch.fogcoord is not None:
            columns["a_fogcoord"] = batch.fogcoord
        if batch.secondary is not None:
            columns["a_secondary"] = batch.secondary
        segments = [seg[:3] for seg in batch.segments]
        return StaticSource(mgl, columns, segments)

    def run(self, lists):
        """Draw the chunk: prebuilt, or replayed through the assembler."""
        chunk = self
        state = lists.state
        asm = state.asm
        if chunk.begins and asm.mode is not None:
            # Compiled primitives cannot run inside glBegin/glEnd: Mesa skips
            # the whole vertex list ("recursive" draw).
            return state.error(GL_INVALID_OPERATION)
        if chunk.static is not None and asm.mode is None:
            for code in chunk.errors:
                state.error(code)
            # (a prebuilt chunk sets no edge flag: its vertices take the
            # current one, which draw_list reads where it matters)
            state.driver.draw_list(chunk.cls, chunk.static)
            for record in chunk.finals:
                asm.stream.extend(record)
            return
        # Replay: the chunk's commands through the assembler, in order, as a
        # draw of its own.  Mesa compiles the list's primitives into indexed
        # draws whatever they hold (vbo_save), so they split as those do.
        replay_alone = asm.mode is None and chunk.draws
        if replay_alone:
            state.driver.flush()
            asm.reset_format()  # FLUSH_FOR_DRAW, as the list's vertices are drawn
        first_segment = len(asm.segments)
        records = chunk.records
        position = 0
        for at, step, args in chunk.steps:
            asm.replay_records(records[position:at])
            position = at
            step(lists, *args)
        asm.replay_records(records[position:])
        if replay_alone:
            asm.note_list_segments(first_segment, chunk.segment_current,
                                   chunk.segment_secondary_current)
        if replay_alone and asm.mode is None:
            state.driver.flush(list_draw=True)
            asm.reset_format()  # (what the replay did to the model is no vbo_exec format)

    def release(self):
        if self.static is not None:
            self.static.release()
            self.static = None


_NEUTRAL = {1.0: (1.0, 1.0, 1.0, 1.0), 2.0: (0.0, 0.0, 1.0, 0.0), 3.0: (0.0, 0.0, 0.0, 1.0)}


class CompiledList:
    def __init__(self, items=()):
        self.items = tuple(items)
        self.runs = tuple(item.run for item in self.items)  # (DisplayLists.call)
        # A list of one prebuilt chunk (a glBegin/glEnd object), called the
        # most: run without the item loop (DisplayLists.call).
        self.chunk = None
        if len(self.items) == 1 and isinstance(self.items[0], Chunk):
            chunk = self.items[0]
            if chunk.static is not None and not chunk.errors:
                self.chunk = chunk
                self.finals = array("f", [v for record in chunk.finals for v in record]).tobytes()

    def release(self):
        for item in self.items:
            item.release()


class ArraysItem(Item):
    """glDrawArrays / glDrawElements compiled: the data as read at compile time."""
    __slots__ = ("mode", "cls", "source")

    def __init__(self, mgl, mode, columns):
        self.mode = mode
        self.cls = PRIMITIVE_CLASS[mode]
        flags = columns.pop("a_edgeflag", None)  # (the edge flag array's, read now)
        n = len(columns["a_position"])
        self.source = StaticSource(mgl, columns, [(mode, 0, n)])
        self.source.vertex_edge_flags = flags

    def run(self, lists):
        state = lists.state
        if state.asm.mode is not None:
            return state.error(GL_INVALID_OPERATION)
        self.source.edge_flag = 1.0 if state.asm.current_edge_flag() else 0.0
        state.driver.draw_now(self.cls, self.source)

    def release(self):
        self.source.release()


class ListRecorder:
    """What the gl functions talk to while a list is being compiled.

    Each command is recorded as Mesa's compiler records it; with
    GL_COMPILE_AND_EXECUTE (``self.execute``) it also runs at once, on the
    state or, inside glBegin/glEnd, on what the state allows there.
    """

    def __init__(self, lists, name, mode):
        self.lists = lists
        self.state = lists.state
        self.name = name
        self.mode = mode
        self.execute = mode == GL_COMPILE_AND_EXECUTE
        self.items = []
        # One stream for the whole recording (the gl vertex calls extend it);
        # chunks are ranges of it.
        self.stream = new_stream()
        self._open_chunk()

    def emitter(self):
        """Where the gl vertex calls put their records while compiling."""
        if not self.execute:
            return self.stream.frombytes
        record, run = self.stream.frombytes, self.state.asm.stream.frombytes

        def both(values):
            record(values)
            run(values)
        return both

    def _target(self):
        return self.lists.target()

    # -- vertex stream bookkeeping --------------------------------------------
    def _open_chunk(self):
        self.chunk = Chunk(len(self.stream) // RECORD)

    def _close_chunk(self):
        chunk = self.chunk
        if chunk.events or len(self.stream) // RECORD > chunk.start:
            chunk.compile(self.state.driver.mgl, self.stream[chunk.start * RECORD:], self.state)
            self.items.append(chunk)
        self._open_chunk()

    def _compile_error(self, code):
        """An error Mesa compiles into the list (and, executing, reports now)."""
        if self.chunk.open is not None:
            self.chunk.events.append(("error", len(self.stream) // RECORD, code))
        else:
            self._close_chunk()
            self.items.append(ErrorItem(code))
        if self.execute:
            self.state.error(code)

    # -- recorded commands -----------------------------------------------------
    def begin(self, mode):
        chunk = self.chunk
        if mode not in PRIMITIVE_CLASS:
            return self._compile_error(GL_INVALID_ENUM)
        if chunk.open is not None:
            # A glBegin inside a compiled primitive is dropped (Mesa's
            # "recursive glBegin"); the primitive goes on in its first mode.
            return self._compile_error(GL_INVALID_OPERATION)
        if chunk.mixes(mode):
            self._close_chunk()
            chunk = self.chunk
        if chunk.cls is None:
            chunk.cls = PRIMITIVE_CLASS[mode]
        chunk.events.append(("begin", len(self.stream) // RECORD, mode))
        chunk.open = mode
        if self.execute:
            self._target().begin(mode)
        return None  # the gl functions keep talking to the recorder

    def end(self):
        if self.chunk.open is None:
            # A glEnd with no glBegin in the list: it ends whatever
            # primitive is open when the list runs (or is an error then).
            return self._record("end", ())
        self.chunk.events.append(("end", len(self.stream) // RECORD))
        self.chunk.open = None
        if self.execute:
            self._target().end()
        return None

    def material_color(self, face, pname, params):
        return False  # (State's one step is not compiled: material() records it)

    def material(self, face, pname, params):
        if self.chunk.open is not None:
            self.chunk.events.append(("material", len(self.stream) // RECORD, face, pname,
                                      tuple(params)))
            if self.execute:
                self._target().material(face, pname, params)
            return
        self._record("material", (face, pname, tuple(params)))

    def array_element(self, i):
        """Compiled with the array values as they are now."""
        values = self.state.client.element(i)
        if "index" in values:  # (the color index array's: compiled as a glIndex)
            self.set_held("index", values.pop("index"))
        for name in [n for n in values if n.startswith("a_generic")]:
            self.chunk.events.append(("generic", len(self.stream) // RECORD, int(name[9:]),
                                      values.pop(name)))
        emit_element(self.stream, values)
        if self.execute:
            self._target().array_element(i)

    def draw_arrays(self, mode, first, count):
        self._arrays("draw_arrays", (mode, first, count))

    def draw_elements(self, mode, count, type_, indices):
        self._arrays("draw_elements", (mode, count, type_, indices))

    def multi_draw_arrays(self, mode, firsts, counts):
        for first, count in zip(firsts, counts):
            self._arrays("draw_arrays", (mode, first, count))

    def draw_range_elements(self, mode, start, end, count, type_, indices):
        if end < start:  # (Mesa's save_DrawRangeElements)
            return self._compile_error(GL_INVALID_VALUE)
        self._arrays("draw_elements", (mode, count, type_, indices))

    def multi_draw_elements(self, mode, counts, type_, indices):
        for count, pointer in zip(counts, indices):
            self._arrays("draw_elements", (mode, count, type_, pointer))

    def _arrays(self, method, args):
        """Arrays are read now (GL 2.1 section 5.4), drawn when called.

        Checked as Mesa's compiler checks them (save_DrawArrays,
        save_DrawElements): a bad mode is GL_INVALID_ENUM, a negative count
        and, for glDrawElements, a bad index type GL_INVALID_VALUE, each
        compiled as an error.
        """
        mode, count = args[0], args[2] if method == "draw_arrays" else args[1]
        if mode not in PRIMITIVE_CLASS:
            return self._compile_error(GL_INVALID_ENUM)
        if count < 0:
            return self._compile_error(GL_INVALID_VALUE)
        if method == "draw_elements" and args[2] not in ELEMENT_TYPES:
            return self._compile_error(GL_INVALID_VALUE)
        chunk = self.chunk
        if chunk.open is not None:
            # Mesa's compiler gives the arrays a primitive of their own, and
            # the open one is lost with its vertices (the list's glEnd is
            # then a stray one).
            last = max(i for i, e in enumerate(chunk.events) if e[0] == "begin")
            del chunk.events[last]
            chunk.open = None
        compiled = self.state.compile_arrays(method, args)
        if compiled is not None:
            self._close_chunk()
            mode, columns = compiled
            self.items.append(ArraysItem(self.state.driver.mgl, mode, columns))
        if self.execute:
            getattr(self._target(), method)(*args)

    def call_list(self, name):
        self._close_chunk()
        self.items.append(CallItem(int(name)))
        if self.execute:
            self.lists.call(name)

    def call_lists(self, names):
        self._close_chunk()
        self.items.append(CallListsItem(tuple(int(n) for n in names)))
        if self.execute:
            self.lists.call_many(names)

    def vertex_attrib(self, index, values):
        """glVertexAttrib (glsl.py): a vertex's attribute inside a compiled
        primitive (replayed with it), else a command of its own."""
        if self.chunk.open is None:
            return self.compile_glsl("vertex_attrib", (index, values))
        self.chunk.events.append(("generic", len(self.stream) // RECORD, index, values))
        if self.execute:
            from .glsl import glsl_state
            glsl_state(self.state).vertex_attrib(index, values)

    def compile_glsl(self, method, args):
        """glUseProgram / glUniform* (glsl.py): compiled, checked when run."""
        self._close_chunk()
        item = GlslItem(self.state, method, args)
        self.items.append(item)
        if self.execute:
            item.run(self.lists)

    def new_list(self, name, mode):
        return self.state.error(GL_INVALID_OPERATION)  # no nesting of glNewList

    def end_list(self):
        self._close_chunk()
        return self.lists.finish_compile(self)

    def _record(self, method, args, given=None):
        """Compile ``method(*args)``; in GL_COMPILE_AND_EXECUTE also run it,
        with the arguments as ``given`` (Mesa's save_* functions call the
        command with the caller's values, not the GLfloat copies they keep:
        glClearDepth(0.8) then reads back 0.8, not 0.800000011920929)."""
        self._close_chunk()
        self.items.append(StateItem(self.state, method, args))
        if self.execute:
            getattr(self._target(), method)(*(args if given is None else given))

    def __getattr__(self, method):
        if method.startswith("__"):
            raise AttributeError(method)
        if method in IMMEDIATE:
            return getattr(self.state, method)

        def record(*args):
            self._record(method, tuple(_stored(a) for a in args), args)
        return record


def _stored(arg):
    """An argument as Mesa's list compiler keeps it: its nodes hold GLfloat
    (save_ClearDepth, save_LoadMatrixd, save_Frustum... cast doubles to
    float), so a double argument is rounded to float32 when compiled."""
    if isinstance(arg, float):
        return float(np.float32(arg))
    if isinstance(arg, (list, tuple, np.ndarray)):
        return tuple(float(np.float32(v)) if isinstance(v, (float, np.floating)) else v
                     for v in (arg.tolist() if isinstance(arg, np.ndarray) else arg))
    return arg


class DisplayLists:
    """The lists of one context, and running them."""

    def __init__(self, state):
        self.state = state
        self.lists = {}
        self.highest = 0  # the highest list name ever used
        self.base = 0
        self.recorder = None
        self.depth = 0

    # -- names ------------------------------------------------------------------
    def gen(self, count):
        if count < 0:
            self.state.error(GL_INVALID_VALUE)
            return 0
        if count == 0:
            return 0
        # Mesa hands out the names after the highest one ever used (its hash
        # table's quick path), and makes them empty lists at once.
        first = self.highest + 1
        for i in range(count):
            self.lists[first + i] = CompiledList()
        self.highest = first + count - 1
        return first

    def delete(self, first, count):
        if count < 0:
            return self.state.error(GL_INVALID_VALUE)
        self.state.driver.flush()  # (pending instances may draw what goes: draw_list)
        for name in range(first, first + count):
            lst = self.lists.pop(name, None)
            if lst is not None:
                lst.release()

    def is_list(self, name):
        return 1 if name in self.lists else 0

    def list_base(self, base):
        self.base = int(base)

    # -- compiling --------------------------------------------------------------
    def new(self, name, mode):
        if name == 0:
            return self.state.error(GL_INVALID_VALUE)
        if mode not in (GL_COMPILE, GL_COMPILE_AND_EXECUTE):
            return self.state.error(GL_INVALID_ENUM)
        self.recorder = ListRecorder(self, int(name), int(mode))
        return True

    def finish_compile(self, recorder):
        old = self.lists.get(recorder.name)
        if old is not None and self.state.driver.instances is not None:
            self.state.driver.flush()  # (what it replaces may be pending: draw_list)
        self.lists[recorder.name] = CompiledList(recorder.items)
        self.highest = max(self.highest, recorder.name)
        if old is not None and old is not self.lists[recorder.name]:
            old.release()
        self.recorder = None
        return True

    # -- running ------------------------------------------------------------------
    def call(self, name):
        """Run list ``name``; True when it was one prebuilt chunk, drawn
        (nothing then changes who the gl calls talk to)."""
        lst = self.lists.get(name)  # (an int from the checked glCallList: no int() first)
        if lst is None:
            lst = self.lists.get(int(name))
        if lst is None or self.depth >= MAX_LIST_NESTING:
            return  # an undefined list does nothing; too deep nesting stops
        chunk = lst.chunk
        if chunk is not None and self.state.asm.mode is None:  # (_run_chunk, straight)
            self.state.driver.draw_list(chunk.cls, chunk.static, lst.finals)
            return True
        self.depth += 1
        try:
            for run in lst.runs:
                run(self)
        finally:
            self.depth -= 1

    def call_many(self, names):
        for n in names:
            self.call(self.base + int(n))

    def target(self):
        """Who runs commands now: the state, or inside glBegin/glEnd what
        the state allows there."""
        state = self.state
        return state.inside if state.asm.mode is not None else state

    def release(self):
        for lst in self.lists.values():
            lst.release()
        self.lists.clear()
