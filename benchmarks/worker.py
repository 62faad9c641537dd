"""One benchmark process: ``python -m benchmarks.worker SPEC.json``.

SPEC names the side (``fixedfunc`` or ``mesa``), its platform and the jobs
(cases) to run; each job runs on a fresh context.  A scene module (in
``scenes/``) is executed the way a real program is: its globals are what
``from OpenGL.GL import *`` / ``from OpenGL.GLU import *`` or the same
star imports of ``fixedfunc.gl`` / ``fixedfunc.glu`` bind, so every GL call
in it is a plain global lookup on both sides.  Results (per-frame times,
RSS, the final frame's path) go to the JSON file SPEC names.
"""
import json
import os
import sys
import time

_T0 = time.time()  # (the parent passes its own spawn time too)

SCENES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenes")


def _rss():
    """Resident set size in bytes, from /proc/self/statm."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def _scene(name, gl_module, glu_module, defs):
    ns = {"__name__": f"scene_{name}", "__builtins__": __builtins__}
    ns.update(defs)
    exec(f"from {gl_module} import *\nfrom {glu_module} import *\n", ns)
    path = os.path.join(SCENES, name + ".py")
    with open(path, encoding="utf-8") as f:
        exec(compile(f.read(), path, "exec"), ns)
    return ns


def _run_job(job, ns, finish, read_frame, spawn_time, first):
    """Set-up, one first frame, warm-up frames, then the timed frames."""
    import numpy as np
    context_at = time.time() - spawn_time if first else None
    t = time.perf_counter()
    ns["setup"]()
    finish()
    setup_s = time.perf_counter() - t
    t = time.perf_counter()
    ns["frame"](0)
    finish()
    first_frame_s = time.perf_counter() - t
    since_spawn = time.time() - spawn_time if first else None
    cpu = time.process_time() if first else None  # (all threads, since the process began)
    n = 1
    for _ in range(job["warmup"]):
        ns["frame"](n)
        n += 1
    finish()
    rss0 = _rss()
    times, cpu_times = [], []
    frame, clock, cpu_clock = ns["frame"], time.perf_counter, time.process_time
    for _ in range(job["frames"]):
        t, c = clock(), cpu_clock()
        frame(n)
        finish()
        times.append(clock() - t)
        cpu_times.append(cpu_clock() - c)
        n += 1
    rss1 = _rss()
    image = read_frame()
    blank = bool((image.reshape(-1, 4) == image.reshape(-1, 4)[0]).all())
    path = os.path.join(job["outdir"], f"{job['case']}.npy")
    np.save(path, image)
    return {"case": job["case"], "setup_s": setup_s, "first_frame_s": first_frame_s,
            "spawn_to_context_s": context_at, "spawn_to_first_frame_s": since_spawn,
            "cpu_to_first_frame_s": cpu,
            "frame_s": times, "frame_cpu_s": cpu_times, "frames_drawn": n,
            "rss_before": rss0, "rss_after": rss1, "blank": blank, "frame": path}


def _fixedfunc(spec):
    import fixedfunc
    results, info = [], {}
    for i, job in enumerate(spec["jobs"]):
        ctx = fixedfunc.headless(job["size"], job["size"], backend=spec["backend"])
        try:
            ns = _scene(job["scene"], "fixedfunc.gl", "fixedfunc.glu", job["defs"])
            finish = ns["glFinish"]
            result = _run_job(job, ns, finish, ctx.read_array, spec["spawn_time"], i == 0)
            result["stats"] = dict(ctx.stats)
            info = dict(ctx.info, backend=ctx.backend)
            results.append(result)
        finally:
            ctx.release()
    return results, info


def _read(GL, size):
    import numpy as np
    GL.glFinish()
    data = GL.glReadPixels(0, 0, size, size, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(size, size, 4)[::-1].copy()


def _egl_contexts():
    """Mesa's compatibility profile on an EGL pbuffer, surfaceless platform
    (as fixedfunc.testing's reference): yields a context maker."""
    import ctypes
    from OpenGL import EGL
    display = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not EGL.eglInitialize(display, ctypes.pointer(major), ctypes.pointer(minor)):
        raise SystemExit("eglInitialize failed")
    attrs = [EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RED_SIZE, 8,
             EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8, EGL.EGL_ALPHA_SIZE, 8,
             EGL.EGL_DEPTH_SIZE, 24, EGL.EGL_STENCIL_SIZE, 8,
             EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT, EGL.EGL_NONE]
    configs, count = (EGL.EGLConfig * 1)(), EGL.EGLint()
    EGL.eglChooseConfig(display, (EGL.EGLint * len(attrs))(*attrs), configs, 1,
                        ctypes.pointer(count))

    def make(size):
        surface = EGL.eglCreatePbufferSurface(
            display, configs[0], (EGL.EGLint * 5)(EGL.EGL_WIDTH, size, EGL.EGL_HEIGHT, size,
                                                  EGL.EGL_NONE))
        EGL.eglBindAPI(EGL.EGL_OPENGL_API)
        context = EGL.eglCreateContext(display, configs[0], EGL.EGL_NO_CONTEXT, None)
        if not context or not EGL.eglMakeCurrent(display, surface, surface, context):
            raise SystemExit("could not make a Mesa compatibility context current")

        def release():
            EGL.eglMakeCurrent(display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE,
                               EGL.EGL_NO_CONTEXT)
            EGL.eglDestroyContext(display, context)
            EGL.eglDestroySurface(display, surface)
        return release
    return make


def _osmesa_contexts():
    from OpenGL import GL, arrays, osmesa

    def make(size):
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        buf = arrays.GLubyteArray.zeros((size, size, 4))
        if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, size, size):
            raise SystemExit("OSMesaMakeCurrent failed")
        return lambda: (osmesa.OSMesaDestroyContext(ctx), buf)
    return make


def _mesa(spec):
    results, info = [], {}
    make = _egl_contexts() if spec["backend"] == "egl" else _osmesa_contexts()
    from OpenGL import GL
    for i, job in enumerate(spec["jobs"]):
        size = job["size"]
        release = make(size)
        try:
            # What a fresh fixedfunc context starts with (testing._prepare_mesa).
            GL.glViewport(0, 0, size, size)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
            ns = _scene(job["scene"], "OpenGL.GL", "OpenGL.GLU", job["mesa_defs"])
            result = _run_job(job, ns, ns["glFinish"], lambda: _read(GL, size),
                              spec["spawn_time"], i == 0)
            info = {name: GL.glGetString(code).decode() for name, code in
                    (("GL_RENDERER", GL.GL_RENDERER), ("GL_VERSION", GL.GL_VERSION))}
            info["backend"] = spec["backend"]
            results.append(result)
        finally:
            release()
    return results, info


def main(path):
    with open(path, encoding="utf-8") as f:
        spec = json.load(f)
    if spec["side"] == "mesa":
        os.environ["PYOPENGL_PLATFORM"] = spec["backend"]
        if spec["backend"] == "egl":
            os.environ.setdefault("EGL_PLATFORM", "surfaceless")
        # PyOpenGL's classic glGetError checks (see fixedfunc.testing).
        os.environ.setdefault("PYOPENGL_ERROR_DEBUG_OUTPUT", "0")
        results, info = _mesa(spec)
    else:
        results, info = _fixedfunc(spec)
    with open(spec["result"], "w", encoding="utf-8") as f:
        json.dump({"results": results, "info": info, "process_start": _T0}, f)


if __name__ == "__main__":
    main(sys.argv[1])
