"""Mesa's compatibility profile on OSMesa with an accumulation buffer, as a reference.

The in-process reference (fixedfunc.testing, an EGL pbuffer) has no
accumulation buffer: EGL has no attribute for one, and Mesa's glAccum there
is GL_INVALID_OPERATION.  OSMesa makes a context with one
(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16): depth 24, stencil 8,
accum 16 bits a channel, Mesa's RGBA16_SNORM), so the accumulation tests
run their scenes here, in a subprocess with PyOpenGL bound to OSMesa:

    python3 tests/osmesa_reference.py MODULE_PATH OUT.npz W H NAME...

runs ``MODULE.NAME(GL)`` for each NAME on a fresh context and stores the
frame (uint8, top row first, as fixedfunc.testing reads frames) and what the
function returned (``NAME.result``, via repr) in OUT.npz.
"""
import importlib.util
import os
import sys

os.environ["PYOPENGL_PLATFORM"] = "osmesa"
os.environ.setdefault("PYOPENGL_ERROR_DEBUG_OUTPUT", "0")

import numpy as np  # noqa: E402
from OpenGL import GL, arrays, osmesa  # noqa: E402


def main(path, out, width, height, names):
    spec = importlib.util.spec_from_file_location("scenes", path)
    scenes = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(scenes)
    results = {}
    for name in names:
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 16, None)
        buf = arrays.GLubyteArray.zeros((height, width, 4))
        if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, width, height):
            raise SystemExit("OSMesaMakeCurrent failed")
        # What a fresh fixedfunc context starts with (testing._prepare_mesa).
        GL.glViewport(0, 0, width, height)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        result = getattr(scenes, name)(GL)
        GL.glFinish()
        data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        results[name] = np.frombuffer(data, np.uint8).reshape(height, width, 4)[::-1].copy()
        results[name + ".result"] = np.array(repr(result))
        osmesa.OSMesaDestroyContext(ctx)
    np.savez(out, **results)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5:])
