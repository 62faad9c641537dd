"""moderngl code beside fixedfunc, in one GL context.

fixedfunc keeps a record of the GL state it has set (the renderer's state
mirror, the texture bindings, the bound framebuffer, clip control) so that
a draw sets only what changed.  moderngl code changes that state behind its
back.  Every way in keeps the record right:

- ``ctx.mgl`` and ``with ctx.modern() as mgl`` hand out the moderngl context
  *guarded*: before any call or attribute write through it (or through any
  object made with it, a framebuffer, a program, a uniform...) fixedfunc's
  pending drawing is drawn, so the order of the two is kept; after it,
  fixedfunc marks its record stale and sets everything again at its next
  draw, clear or read.  Holding the handle is safe: no path leaves the record
  wrong.  Guarded objects pass for the moderngl ones (``isinstance`` works,
  moderngl takes them as arguments).
- ``Context.from_moderngl(mgl)`` runs fixedfunc inside a context it does not
  own (a user's glfw, pyglet or Qt window): ``with ctx:`` blocks take the GL
  state over and hand it back (see ``EmbeddedContext``).
"""
import contextlib

_WRAPPED_MODULES = ("moderngl",)


def _is_moderngl_object(value):
    module = type(value).__module__ or ""
    return module == "moderngl" or module.startswith("moderngl.")


def wrap(value, ctx):
    """``value`` guarded when it is a moderngl object (or holds some)."""
    if isinstance(value, Guarded):
        return value
    if _is_moderngl_object(value):
        return Guarded(value, ctx)
    if type(value) in (list, tuple) and any(_is_moderngl_object(v) for v in value):
        return type(value)(wrap(v, ctx) for v in value)
    if type(value) is dict and any(_is_moderngl_object(v) for v in value.values()):
        return {k: wrap(v, ctx) for k, v in value.items()}
    return value


def unwrap(value):
    """The moderngl object behind a guard, in arguments (lists and dicts too)."""
    if isinstance(value, Guarded):
        return object.__getattribute__(value, "_obj")
    if type(value) in (list, tuple):
        return type(value)(unwrap(v) for v in value)
    if type(value) is dict:
        return {k: unwrap(v) for k, v in value.items()}
    return value


def _call(ctx, fn, args, kwargs):
    ctx._before_modern()
    try:
        result = fn(*unwrap(args), **unwrap(kwargs))
    finally:
        ctx._after_modern()
    return wrap(result, ctx)


class _GuardedMethod:
    __slots__ = ("_fn", "_ctx")

    def __init__(self, fn, ctx):
        self._fn, self._ctx = fn, ctx

    def __call__(self, *args, **kwargs):
        return _call(self._ctx, self._fn, args, kwargs)

    def __repr__(self):
        return f"<guarded {self._fn!r}>"


class Guarded:
    """A moderngl object whose uses keep fixedfunc's GL state record right."""

    __slots__ = ("_obj", "_ctx")

    def __init__(self, obj, ctx):
        object.__setattr__(self, "_obj", obj)
        object.__setattr__(self, "_ctx", ctx)

    @property
    def __class__(self):  # isinstance(guarded, moderngl.Framebuffer) holds
        return type(object.__getattribute__(self, "_obj"))

    def __getattr__(self, name):
        obj = object.__getattribute__(self, "_obj")
        ctx = object.__getattribute__(self, "_ctx")
        value = getattr(obj, name)
        if callable(value) and not isinstance(value, type) and not _is_moderngl_object(value):
            return _GuardedMethod(value, ctx)
        return wrap(value, ctx)

    def __setattr__(self, name, value):
        obj = object.__getattribute__(self, "_obj")
        ctx = object.__getattribute__(self, "_ctx")
        _call(ctx, setattr, (obj, name, value), {})

    def __delattr__(self, name):
        _call(object.__getattribute__(self, "_ctx"), delattr,
              (object.__getattribute__(self, "_obj"), name), {})

    def __getitem__(self, key):
        obj = object.__getattribute__(self, "_obj")
        return wrap(obj[unwrap(key)], object.__getattribute__(self, "_ctx"))

    def __setitem__(self, key, value):
        obj = object.__getattribute__(self, "_obj")
        _call(object.__getattribute__(self, "_ctx"), obj.__setitem__, (key, value), {})

    def __contains__(self, key):
        return unwrap(key) in object.__getattribute__(self, "_obj")

    def __iter__(self):
        ctx = object.__getattribute__(self, "_ctx")
        return (wrap(v, ctx) for v in object.__getattribute__(self, "_obj"))

    def __len__(self):
        return len(object.__getattribute__(self, "_obj"))

    def __bool__(self):
        return bool(object.__getattribute__(self, "_obj"))

    def __enter__(self):
        obj = object.__getattribute__(self, "_obj")
        return wrap(_call(object.__getattribute__(self, "_ctx"), obj.__enter__, (), {}),
                    object.__getattribute__(self, "_ctx"))

    def __exit__(self, *exc):
        obj = object.__getattribute__(self, "_obj")
        return _call(object.__getattribute__(self, "_ctx"), obj.__exit__, exc, {})

    def __eq__(self, other):
        return object.__getattribute__(self, "_obj") == unwrap(other)

    def __hash__(self):
        return hash(object.__getattribute__(self, "_obj"))

    def __repr__(self):
        return repr(object.__getattribute__(self, "_obj"))

    def __dir__(self):
        return dir(object.__getattribute__(self, "_obj"))


@contextlib.contextmanager
def modern_scope(ctx):
    """``with ctx.modern() as mgl``: fixedfunc's drawing so far is drawn on
    entry; moderngl draws into the same frame (bound on entry, stored top
    row first like fixedfunc's); on exit fixedfunc sets its GL state again."""
    ctx._check_alive()
    ctx.make_current()
    ctx.renderer.flush()
    ctx._resync()
    try:
        yield ctx._guard
    finally:
        if not ctx._released:
            ctx.make_current()
            ctx._resync()
