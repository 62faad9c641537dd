"""Memory stays flat over thousands of frames (issue 13).

Every glCallList of a prebuilt chunk appends its final current values to
the immediate-mode stream; with no glBegin in a frame nothing used to
compact it, so a program that only calls lists grew by 40 bytes a call.
Here a list-call scene and an immediate-mode scene run for thousands of
frames: the stream and every container the assembler, the renderer and the
program cache hold must stay bounded, and the process's resident memory
must not grow by what the old stream did (1.6 MB over these frames)."""
import gc
import os

import numpy as np
import pytest

import fixedfunc
from fixedfunc import gl
from fixedfunc.immediate import ATTRIBUTE_TAGS, RECORD

OBJECTS = 20
WARMUP, FRAMES = 100, 2000


def _rss():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def _cube():
    gl.glBegin(gl.GL_QUADS)
    for normal, corners in (((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
                            ((0, 0, -1), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)))):
        gl.glNormal3f(*normal)
        for v in corners:
            gl.glVertex3f(*v)
    gl.glEnd()


def _list_scene():
    """The issue's 400-object scene, smaller: only list calls, no glBegin."""
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    _cube()
    gl.glEndList()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)

    def frame():
        for k in range(OBJECTS):
            gl.glPushMatrix()
            gl.glTranslatef(-0.8 + 1.6 * (k % 5) / 4, -0.8 + 1.6 * (k // 5) / 3, 0)
            gl.glScalef(0.1, 0.1, 0.1)
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [k / OBJECTS, 0.5, 1 - k / OBJECTS, 1])
            gl.glCallList(name)
            gl.glPopMatrix()
    return frame


def _immediate_scene():
    """Small NeHe-style objects, each its own matrix and glBegin/glEnd,
    with a glColor between them outside glBegin/glEnd."""
    def frame():
        for k in range(OBJECTS):
            gl.glColor3f(k / OBJECTS, 0.5, 0.25)
            gl.glPushMatrix()
            gl.glTranslatef(-0.8 + 1.6 * (k % 5) / 4, -0.8 + 1.6 * (k // 5) / 3, 0)
            gl.glScalef(0.1, 0.1, 1)
            gl.glBegin(gl.GL_TRIANGLE_FAN)
            gl.glVertex2f(0, 0)
            for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1), (-1, -1)):
                gl.glColor3f((x + 1) / 2, (y + 1) / 2, 0.5)
                gl.glVertex2f(x, y)
            gl.glEnd()
            gl.glPopMatrix()
    return frame


def _sizes(ctx):
    """The length of every container the assembler, the renderer and the
    program cache hold (and each cached program's)."""
    r = ctx.renderer
    out = {}
    for label, obj in (("asm", ctx.state.asm), ("renderer", r), ("programs", r.programs)):
        for k, v in vars(obj).items():
            if isinstance(v, (list, dict, set, bytearray)) or hasattr(v, "typecode"):
                out[f"{label}.{k}"] = len(v)
    for i, p in enumerate(r.programs._programs.values()):
        for k, v in vars(p).items():
            if isinstance(v, (list, dict, set)):
                out[f"program{i}.{k}"] = len(v)
    return out


@pytest.mark.parametrize("make", [_list_scene, _immediate_scene], ids=["lists", "immediate"])
def test_no_growth_over_thousands_of_frames(make, backend):
    ctx = fixedfunc.headless(32, 32, backend=backend)
    try:
        frame = make()

        def run():
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            frame()
            gl.glFinish()
        for _ in range(WARMUP):
            run()
        img = ctx.read_array()
        assert img.any(), "the scene drew nothing"
        gc.collect()
        sizes0, rss0 = _sizes(ctx), _rss()
        streams = []
        for i in range(FRAMES):
            run()
            streams.append(len(ctx.state.asm.stream))
        gc.collect()
        sizes1, rss1 = _sizes(ctx), _rss()
        # The stream is compacted once it holds more than a few dozen
        # records beyond the seeded current values: bounded, not growing.
        bound = RECORD * (len(ATTRIBUTE_TAGS) + 64 + 8 * OBJECTS)
        assert max(streams) <= bound, (max(streams), bound)
        grown = {k: (sizes0.get(k), n) for k, n in sizes1.items()
                 if n > sizes0.get(k, 0) + 4 and k != "asm.stream"}
        assert not grown, grown
        assert rss1 - rss0 < 1 << 19, f"RSS grew {(rss1 - rss0) / 1e6:.2f} MB over {FRAMES} frames"
        # (the frame still drawn: the same image as after the warm-up)
        assert np.array_equal(ctx.read_array(), img)
    finally:
        ctx.release()


def test_frames_never_read_back_stay_bounded(backend):
    """A loop that never reads back (no glFinish, no glReadPixels): llvmpipe
    bins each frame into its current scene until the scene holds 36 MB,
    queues it, and starts another while the rasterizer threads lag behind
    (up to 64 scenes, each keeping its blocks until it is reused): RSS grew
    by ~40 MB over these 200 frames of a 32x32 sphere (1 GB over 10,000
    frames of the gouraud benchmark).  A whole-frame color clear waits for
    the frame before the last one (renderer.Renderer._throttle)."""
    from fixedfunc import glu
    ctx = fixedfunc.headless(32, 32, backend=backend)
    try:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        quadric = glu.gluNewQuadric()
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        glu.gluSphere(quadric, 0.9, 64, 48)  # (~0.26 MB of llvmpipe's bins a frame)
        gl.glEndList()
        glu.gluDeleteQuadric(quadric)

        def frame():
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
            gl.glCallList(name)
        for _ in range(10):
            frame()
        gl.glFinish()
        img = ctx.read_array()
        assert img.any(), "the scene drew nothing"
        rss0 = _rss()
        for _ in range(200):
            frame()
        rss1 = _rss()
        assert rss1 - rss0 < 8 << 20, f"RSS grew {(rss1 - rss0) / 2**20:.1f} MiB over 200 frames"
        assert np.array_equal(ctx.read_array(), img)
    finally:
        ctx.release()
