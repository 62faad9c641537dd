"""The reference for ``fixedfunc run --headless``: the same program on real
PyOpenGL + freeglut, on Mesa's GLX (compatibility profile) under Xvfb.

    PYOPENGL_PLATFORM=glx DISPLAY=:99 python tests/glut_reference.py \\
        --frames N --out 'dir/ref-{frame}.png' [--size WxH] SCRIPT [ARGS...]

freeglut itself opens the window, reshapes and redisplays it and runs the
program's callbacks.  Only the clock is virtual, as in a headless fixedfunc
run (fixedfunc/glut.py), so both runs see the same times and make the same
frames:

* ``glutGet(GLUT_ELAPSED_TIME)`` reads the virtual clock;
* ``glutTimerFunc`` and ``glutIdleFunc`` keep their callbacks here, and the
  loop below (in place of glutMainLoop) fires them on that clock: each pass
  advances it by 1000/60 ms while something animates (an idle callback, a
  redisplay posted, a timer already due), or jumps to the next timer; fires the due timers; runs
  one ``glutMainLoopEvent`` (freeglut's events, reshape, redisplay); then
  the idle callback.  It ends after N frames or when nothing is left to do.
* the window system's own redisplays while the window maps (a late
  Expose) are absorbed before the loop starts, since a headless run has no
  window system to send them;
* a frame is a ``glutSwapBuffers`` of a top-level window (read back from
  GL_BACK just before the swap), or a single-buffered display callback
  (read back from GL_FRONT after it); a ``GLUT_MULTISAMPLE`` window's is
  resolved by a blit first (Mesa's glReadPixels of a multisampled window
  returns one sample per pixel).

It prints ``frames=K displays=D`` on success.  Nothing in GL is replaced.
"""
import argparse
import bisect
import os
import runpy
import sys
import time

os.environ.setdefault("PYOPENGL_ERROR_DEBUG_OUTPUT", "0")

FRAME_MS = 1000.0 / 60.0


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--frames", type=int, default=1)
    parser.add_argument("--out", required=True)
    parser.add_argument("--size", default=None)
    parser.add_argument("script")
    parser.add_argument("args", nargs=argparse.REMAINDER)
    opts = parser.parse_args()

    import numpy as np
    import OpenGL.GL as GL
    import OpenGL.GLUT as G
    from PIL import Image

    real = {n: getattr(G, n) for n in ("glutGet", "glutTimerFunc", "glutIdleFunc",
                                       "glutPostRedisplay", "glutPostWindowRedisplay",
                                       "glutSwapBuffers", "glutDisplayFunc",
                                       "glutCreateWindow", "glutInitWindowSize", "glutDestroyWindow",
                                       "glutMainLoop")}
    st = {"t": 0.0, "timers": [], "seq": 0, "idle": None, "posted": set(), "frames": 0,
          "displays": 0, "top": set(), "double": {}, "sized": False, "swapped": False,
          "warming": True}
    size = tuple(int(v) for v in opts.size.split("x")) if opts.size else None

    class Done(BaseException):
        pass

    def resolved(w, h):
        """A single-sampled copy of the read buffer of a multisampled window
        (bound for reading): Mesa's glReadPixels of a multisampled window
        reads one sample per pixel, not the resolved color the window shows."""
        fbo, rb = GL.glGenFramebuffers(1), GL.glGenRenderbuffers(1)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, w, h)
        GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, fbo)
        GL.glFramebufferRenderbuffer(GL.GL_DRAW_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0,
                                     GL.GL_RENDERBUFFER, rb)
        GL.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, fbo)
        return fbo, rb

    def capture(buffer):
        w, h = real["glutGet"](G.GLUT_WINDOW_WIDTH), real["glutGet"](G.GLUT_WINDOW_HEIGHT)
        read_buffer = GL.glGetIntegerv(GL.GL_READ_BUFFER)
        GL.glReadBuffer(buffer)
        copy = resolved(w, h) if GL.glGetIntegerv(GL.GL_SAMPLE_BUFFERS) else None
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        if copy is not None:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
            GL.glDeleteFramebuffers(1, [copy[0]])
            GL.glDeleteRenderbuffers(1, [copy[1]])
        GL.glReadBuffer(read_buffer)
        img = np.frombuffer(data, np.uint8).reshape(h, w, 4)[::-1].copy()
        Image.fromarray(img, "RGBA").save(opts.out.format(frame=st["frames"]))
        st["frames"] += 1

    def glutGet(state):
        if int(state) == int(G.GLUT_ELAPSED_TIME):
            return int(st["t"])
        return real["glutGet"](state)

    def glutTimerFunc(ms, function, value):
        st["seq"] += 1
        bisect.insort(st["timers"], (st["t"] + max(int(ms), 0), st["seq"], function, value),
                      key=lambda t: (t[0], t[1]))

    def glutIdleFunc(function):
        st["idle"] = function if callable(function) else None

    def glutPostRedisplay():
        st["posted"].add(G.glutGetWindow())
        real["glutPostRedisplay"]()

    def glutPostWindowRedisplay(win):
        st["posted"].add(int(win))
        real["glutPostWindowRedisplay"](win)

    def glutSwapBuffers():
        win = G.glutGetWindow()
        if win in st["top"]:
            if st["frames"] >= opts.frames:
                raise Done()
            capture(GL.GL_BACK)
            st["swapped"] = True
        real["glutSwapBuffers"]()

    def glutDisplayFunc(function):
        win = G.glutGetWindow()

        def display():
            if st["warming"] and st["displays"]:
                return  # the window system's own redisplays while the window maps
            st["posted"].discard(win)
            st["displays"] += 1
            st["swapped"] = False
            function()
            if win in st["top"] and not st["double"][win] and not st["swapped"]:
                GL.glFlush()
                if st["frames"] < opts.frames:
                    capture(GL.GL_FRONT)
        return real["glutDisplayFunc"](display)

    def glutInitWindowSize(w, h):
        real["glutInitWindowSize"](*(size if size and not st["sized"] else (w, h)))

    def glutCreateWindow(title):
        if size and not st["sized"]:
            real["glutInitWindowSize"](*size)
        st["sized"] = True
        win = real["glutCreateWindow"](title)
        st["top"].add(win)
        st["double"][win] = bool(real["glutGet"](G.GLUT_WINDOW_DOUBLEBUFFER))
        st["posted"].add(win)
        return win

    def glutDestroyWindow(win):
        st["posted"].discard(int(win))
        st["top"].discard(int(win))
        real["glutDestroyWindow"](win)

    def fire_timers():
        due = []
        while st["timers"] and st["timers"][0][0] <= st["t"]:
            due.append(st["timers"].pop(0))
        for _, _, function, value in due:
            function(value)

    def glutMainLoop():
        try:
            fire_timers()
            deadline = time.monotonic() + 10
            while st["displays"] == 0:  # the window is mapped and shown once
                real_event()
                if time.monotonic() > deadline:
                    sys.exit("glut_reference: the window was never displayed")
                time.sleep(0.01)
            # The rest of the map's events (a late Expose) without redrawing:
            # a headless run has no window system to send them.
            settle = time.monotonic() + 0.1
            while time.monotonic() < settle:
                real_event()
                time.sleep(0.01)
            st["warming"] = False
            while st["frames"] < opts.frames:
                if st["idle"] is not None:
                    st["idle"]()
                    if st["frames"] >= opts.frames:
                        break
                elif not st["timers"] and not st["posted"]:
                    break
                if st["idle"] is None and not st["posted"] and st["timers"] and \
                        st["timers"][0][0] > st["t"]:
                    st["t"] = float(st["timers"][0][0])
                else:
                    st["t"] += FRAME_MS
                fire_timers()
                real_event()
        except Done:
            pass
        print(f"frames={st['frames']} displays={st['displays']}")
        sys.stdout.flush()
        os._exit(0)

    real_event = G.glutMainLoopEvent
    for name, fn in list(locals().items()):
        if name in real:
            setattr(G, name, fn)
    sys.argv = [opts.script, *opts.args]
    sys.path.insert(0, os.path.dirname(os.path.abspath(opts.script)))
    runpy.run_path(opts.script, run_name="__main__")


if __name__ == "__main__":
    main()
