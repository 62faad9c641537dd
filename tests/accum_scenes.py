"""Scenes for tests/test_accum.py: each takes the GL module (fixedfunc.gl or
PyOpenGL's, bound to OSMesa by tests/osmesa_reference.py) and draws with the
accumulation buffer; what it returns (plain Python values) is compared too."""


def _rects(GL, shift=0.0):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, 32, 0, 32, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glColor4f(0.9, 0.2, 0.4, 1.0)
    GL.glRectf(2 + shift, 2, 20 + shift, 20)
    GL.glColor4f(0.1, 0.7, 0.95, 0.5)
    GL.glRectf(12, 10 + shift, 30, 30 + shift)


def _err(fn, *args):
    try:
        fn(*args)
    except Exception as exc:  # GLError of either library
        return int(exc.err)
    return int(GL_NO_ERROR)


GL_NO_ERROR = 0


def load_accum_return(GL):
    GL.glClearColor(0.3, 0.6, 0.2, 0.8)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _rects(GL)
    GL.glAccum(GL.GL_LOAD, 0.5)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _rects(GL, 3.0)
    GL.glAccum(GL.GL_ACCUM, 0.25)
    GL.glClearColor(0.0, 0.0, 0.0, 0.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _rects(GL, 6.0)
    GL.glAccum(GL.GL_ACCUM, 0.3)
    GL.glAccum(GL.GL_RETURN, 1.1)


def mult_add_wrap(GL):
    GL.glClearColor(0.8, 0.1, 0.55, 0.3)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _rects(GL)
    GL.glAccum(GL.GL_LOAD, 1.0)
    GL.glAccum(GL.GL_MULT, 0.77)
    GL.glAccum(GL.GL_ADD, 0.31)
    GL.glAccum(GL.GL_ADD, 0.6)   # past 32767 for some channels: the C cast wraps
    GL.glAccum(GL.GL_MULT, 1.0)  # (nothing)
    GL.glAccum(GL.GL_ACCUM, 0.0)  # (nothing)
    GL.glAccum(GL.GL_ADD, -0.05)
    GL.glAccum(GL.GL_RETURN, 0.9)


def clear_mask_return(GL):
    GL.glClearAccum(-0.4, 0.35, 1.7, 0.123)
    GL.glClear(GL.GL_ACCUM_BUFFER_BIT)
    GL.glClearColor(0.2, 0.4, 0.6, 0.8)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _rects(GL)
    GL.glAccum(GL.GL_ACCUM, -0.5)
    GL.glColorMask(GL.GL_TRUE, GL.GL_FALSE, GL.GL_TRUE, GL.GL_FALSE)
    GL.glAccum(GL.GL_RETURN, 2.0)
    GL.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
    return [float(v) for v in GL.glGetFloatv(GL.GL_ACCUM_CLEAR_VALUE)]


def scissored(GL):
    GL.glClearColor(0.5, 0.5, 0.5, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _rects(GL)
    GL.glAccum(GL.GL_LOAD, 1.0)
    GL.glScissor(5, 7, 14, 11)
    GL.glEnable(GL.GL_SCISSOR_TEST)
    GL.glClearAccum(0.1, 0.2, 0.3, 0.4)
    GL.glClear(GL.GL_ACCUM_BUFFER_BIT)
    GL.glAccum(GL.GL_ADD, 0.2)
    GL.glDisable(GL.GL_SCISSOR_TEST)
    GL.glAccum(GL.GL_RETURN, 1.0)


def jittered(GL):
    """The Red Book's accanti.c way: a scene drawn under sub-pixel jitters,
    averaged in the accumulation buffer."""
    jitter = ((0.5625, 0.4375), (0.0625, 0.9375), (0.3125, 0.6875), (0.6875, 0.8125),
              (0.8125, 0.1875), (0.9375, 0.5625), (0.4375, 0.0625), (0.1875, 0.3125))
    GL.glClear(GL.GL_ACCUM_BUFFER_BIT)
    for dx, dy in jitter:
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glOrtho(-2.0 - dx * 4.0 / 32, 2.0 - dx * 4.0 / 32,
                   -2.0 - dy * 4.0 / 32, 2.0 - dy * 4.0 / 32, -1, 1)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glColor3f(1.0, 0.8, 0.2)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glVertex2f(-1.7, -1.3)
        GL.glVertex2f(1.5, -0.6)
        GL.glVertex2f(-0.2, 1.8)
        GL.glEnd()
        GL.glAccum(GL.GL_ACCUM, 1.0 / len(jitter))
    GL.glAccum(GL.GL_RETURN, 1.0)


def errors_and_queries(GL):
    out = [_err(GL.glAccum, 0x1234, 1.0), _err(GL.glAccum, GL.GL_RETURN, float("nan"))]
    GL.glBegin(GL.GL_POINTS)
    GL.glAccum(GL.GL_LOAD, 1.0)
    out.append(_err(GL.glEnd))  # (PyOpenGL checks at glEnd)
    out += [int(GL.glGetIntegerv(p)) for p in (GL.GL_ACCUM_RED_BITS, GL.GL_ACCUM_GREEN_BITS,
                                                GL.GL_ACCUM_BLUE_BITS, GL.GL_ACCUM_ALPHA_BITS)]
    GL.glClearAccum(0.25, -2.0, 0.5, 1.0)
    out.append([float(v) for v in GL.glGetFloatv(GL.GL_ACCUM_CLEAR_VALUE)])
    out.append([int(v) for v in GL.glGetIntegerv(GL.GL_ACCUM_CLEAR_VALUE)])
    out.append([bool(v) for v in GL.glGetBooleanv(GL.GL_ACCUM_CLEAR_VALUE)])
    GL.glPushAttrib(GL.GL_ACCUM_BUFFER_BIT)
    GL.glClearAccum(0.0, 0.0, 0.0, 0.0)
    out.append([float(v) for v in GL.glGetFloatv(GL.GL_ACCUM_CLEAR_VALUE)])
    GL.glPopAttrib()
    out.append([float(v) for v in GL.glGetFloatv(GL.GL_ACCUM_CLEAR_VALUE)])
    return out


def display_list(GL):
    GL.glClearColor(0.3, 0.6, 0.2, 0.8)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _rects(GL)
    name = GL.glGenLists(1)
    GL.glNewList(name, GL.GL_COMPILE)
    GL.glClearAccum(0.2, 0.1, 0.0, 0.5)
    GL.glClear(GL.GL_ACCUM_BUFFER_BIT)
    GL.glAccum(GL.GL_ACCUM, 0.7)
    GL.glAccum(GL.GL_RETURN, 1.0)
    GL.glEndList()
    before = [float(v) for v in GL.glGetFloatv(GL.GL_ACCUM_CLEAR_VALUE)]
    GL.glCallList(name)
    return before


SCENES = ("load_accum_return", "mult_add_wrap", "clear_mask_return", "scissored", "jittered",
          "errors_and_queries", "display_list")
