"""Immediate mode, side by side: PyOpenGL + Mesa's fixed function vs fixedfunc.

Both run the same scene functions in one process, on the same llvmpipe, and
the result is a ratio (these machines are shared and noisy: absolute times
mean little).  The *_list scenes compile the scene into a display list once
and call it every frame.  Run:  python3 benchmarks/immediate.py [--frames N]
"""
import argparse
import os
import time

os.environ["PYOPENGL_PLATFORM"] = "egl"
os.environ.setdefault("EGL_PLATFORM", "surfaceless")

import fixedfunc  # noqa: E402
from fixedfunc import testing  # noqa: E402
from fixedfunc.scenes import _sphere as sphere  # noqa: E402

W = H = 256


def quads_grid(gl, n=40):
    """n*n quads, a colour per vertex: 4 n^2 glVertex + 4 n^2 glColor."""
    step = 2.0 / n
    gl.glBegin(gl.GL_QUADS)
    for i in range(n):
        x = -1.0 + i * step
        for j in range(n):
            y = -1.0 + j * step
            gl.glColor3f(i / n, j / n, 0.5)
            gl.glVertex2f(x, y)
            gl.glColor3f(i / n, 0.5, j / n)
            gl.glVertex2f(x + step, y)
            gl.glColor3f(0.5, i / n, j / n)
            gl.glVertex2f(x + step, y + step)
            gl.glColor3f(j / n, i / n, 0.5)
            gl.glVertex2f(x, y + step)
    gl.glEnd()


def many_small_objects(gl, n=300):
    """n objects, each with its own matrix and glBegin/glEnd (NeHe style)."""
    for k in range(n):
        gl.glPushMatrix()
        gl.glTranslatef(-0.9 + 1.8 * (k % 20) / 20, -0.9 + 1.8 * (k // 20) / 15, 0)
        gl.glRotatef(k * 7.0, 0, 0, 1)
        gl.glScalef(0.05, 0.05, 1)
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        gl.glColor3f(1, 1, 1)
        gl.glVertex2f(0, 0)
        for a in range(9):
            gl.glColor3f(a / 8, 1 - a / 8, 0.5)
            gl.glVertex2f((-1, 1, 1, -1, -1, 0, 1, 0, -1)[a], (-1, -1, 1, 1, -1, 0.5, 0, -0.5, -1)[a])
        gl.glEnd()
        gl.glPopMatrix()


def lit_spheres(gl, n=4):
    """n*n lit spheres (normal + vertex per point), Red Book style materials."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.0, 1.0, 2.0, 0.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    for k in range(n * n):
        gl.glPushMatrix()
        gl.glTranslatef(-0.75 + 1.5 * (k % n) / (n - 1), -0.75 + 1.5 * (k // n) / (n - 1), 0)
        gl.glScalef(0.2, 0.2, 0.2)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [k / (n * n), 0.5, 1 - k / (n * n), 1])
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 5.0 + 8 * k)
        sphere(gl, 16, 24)
        gl.glPopMatrix()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glDisable(gl.GL_DEPTH_TEST)


def _list_of(scene):
    """The scene compiled into a display list once, then called each frame."""
    made = []

    def call(gl):
        if not made:  # each benchmark run starts with a fresh context
            made.append(gl.glGenLists(1))
            gl.glNewList(made[0], gl.GL_COMPILE)
            scene(gl)
            gl.glEndList()
        gl.glCallList(made[0])
    call.__name__ = scene.__name__ + "_list"
    call.reset = made.clear
    return call


def _textured(scene):
    """``scene`` with three 64x64 textures made once per context (bound to
    the names 1-3), GL_TEXTURE_2D on and GL_MODULATE."""
    import numpy as np
    made = []
    images = [np.random.default_rng(k).integers(0, 256, (64, 64, 3), dtype=np.uint8)
              for k in range(3)]

    def call(gl):
        if not made:
            made.append(gl.glGenTextures(3))
            for name, image in zip(made[0], images):
                gl.glBindTexture(gl.GL_TEXTURE_2D, name)
                gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
                gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 64, 64, 0, gl.GL_RGB,
                                gl.GL_UNSIGNED_BYTE, image)
            gl.glEnable(gl.GL_TEXTURE_2D)
        scene(gl)
    call.__name__ = scene.__name__
    call.reset = made.clear
    return call


def textured_quads(gl, n=40):
    """n*n textured quads: glTexCoord2f + glVertex2f per corner, one texture."""
    step = 2.0 / n
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glBegin(gl.GL_QUADS)
    for i in range(n):
        x = -1.0 + i * step
        for j in range(n):
            y = -1.0 + j * step
            gl.glTexCoord2f(0.0, 0.0)
            gl.glVertex2f(x, y)
            gl.glTexCoord2f(1.0, 0.0)
            gl.glVertex2f(x + step, y)
            gl.glTexCoord2f(1.0, 1.0)
            gl.glVertex2f(x + step, y + step)
            gl.glTexCoord2f(0.0, 1.0)
            gl.glVertex2f(x, y + step)
    gl.glEnd()


def textured_objects(gl, n=300):
    """n small objects, each binding one of three textures (NeHe 6 style)."""
    for k in range(n):
        gl.glBindTexture(gl.GL_TEXTURE_2D, 1 + k % 3)
        gl.glPushMatrix()
        gl.glTranslatef(-0.9 + 1.8 * (k % 20) / 20, -0.9 + 1.8 * (k // 20) / 15, 0)
        gl.glRotatef(k * 7.0, 0, 0, 1)
        gl.glScalef(0.05, 0.05, 1)
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(2 * s - 1, 2 * t - 1)
        gl.glEnd()
        gl.glPopMatrix()


SCENES = {"quads_grid": quads_grid, "many_small_objects": many_small_objects,
          "lit_spheres": lit_spheres, "lit_spheres_list": _list_of(lit_spheres),
          "quads_grid_list": _list_of(quads_grid),
          "textured_quads": _textured(textured_quads),
          "textured_objects": _textured(textured_objects)}


def _frames(gl, scene, frames):
    t0 = time.perf_counter()
    for _ in range(frames):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        scene(gl)
        gl.glFinish()
    return time.perf_counter() - t0


def bench_mesa(scene, frames):
    getattr(scene, "reset", lambda: None)()
    return testing.mesa().run(lambda GL, GLU: (_frames(GL, scene, 1), _frames(GL, scene, frames))[1],
                              W, H)


def bench_fixedfunc(scene, frames, backend):
    from fixedfunc import gl
    getattr(scene, "reset", lambda: None)()
    ctx = fixedfunc.headless(W, H, backend=backend)
    try:
        _frames(gl, scene, 1)  # compile outside the timing
        return _frames(gl, scene, frames)
    finally:
        ctx.release()


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--frames", type=int, default=20)
    parser.add_argument("--rounds", type=int, default=3, help="best of this many rounds")
    parser.add_argument("--only", help="comma-separated scene names")
    args = parser.parse_args()
    scenes = {k: v for k, v in SCENES.items()
              if not args.only or k in args.only.split(",")}
    print(f"{'scene':22s} {'PyOpenGL+Mesa':>14s} {'fixedfunc egl':>14s} {'osmesa':>10s}  speed-up")
    for name, scene in scenes.items():
        mesa = min(bench_mesa(scene, args.frames) for _ in range(args.rounds))
        egl = min(bench_fixedfunc(scene, args.frames, "egl") for _ in range(args.rounds))
        osm = min(bench_fixedfunc(scene, args.frames, "osmesa") for _ in range(args.rounds))
        print(f"{name:22s} {mesa / args.frames * 1e3:11.2f} ms {egl / args.frames * 1e3:11.2f} ms"
              f" {osm / args.frames * 1e3:7.2f} ms  x{mesa / egl:.2f} (egl), x{mesa / osm:.2f} (osmesa)")


if __name__ == "__main__":
    main()
