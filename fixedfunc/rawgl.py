"""The handful of core GL entry points fixedfunc calls directly.

moderngl owns buffers, programs, vertex arrays and framebuffers.  Fixed-
function *raster* state (viewport, depth, blending, culling, stencil...)
is set here through ctypes, because moderngl either lacks the call
(glDepthRange, glClipControl) or re-applies its own copy of the
state when it binds a framebuffer.  Function pointers come from the backend's
GetProcAddress, so this works the same on EGL, OSMesa and glfw.
"""
import ctypes
from ctypes import c_double, c_float, c_int, c_ubyte, c_uint, c_void_p

_SIGNATURES = {
    "glViewport": (None, c_int, c_int, c_int, c_int),
    "glDepthRange": (None, c_double, c_double),
    "glClearColor": (None, c_float, c_float, c_float, c_float),
    "glClearDepth": (None, c_double),
    "glClear": (None, c_uint),
    "glEnable": (None, c_uint),
    "glDisable": (None, c_uint),
    "glIsEnabled": (c_ubyte, c_uint),
    "glDepthFunc": (None, c_uint),
    "glDepthMask": (None, c_ubyte),
    "glCullFace": (None, c_uint),
    "glFrontFace": (None, c_uint),
    "glPointSize": (None, c_float),
    "glLineWidth": (None, c_float),
    "glPolygonOffset": (None, c_float, c_float),  # (rasterization.py)
    "glColorMask": (None, c_ubyte, c_ubyte, c_ubyte, c_ubyte),
    # Per-fragment operations and the stencil buffer (fragment.py, context.py).
    "glScissor": (None, c_int, c_int, c_int, c_int),
    "glStencilFuncSeparate": (None, c_uint, c_uint, c_int, c_uint),
    "glStencilOpSeparate": (None, c_uint, c_uint, c_uint, c_uint),
    "glStencilMaskSeparate": (None, c_uint, c_uint),
    "glClearStencil": (None, c_int),
    "glBlendFuncSeparate": (None, c_uint, c_uint, c_uint, c_uint),
    "glBlendEquationSeparate": (None, c_uint, c_uint),
    "glBlendColor": (None, c_float, c_float, c_float, c_float),
    "glLogicOp": (None, c_uint),
    "glSampleCoverage": (None, c_float, c_ubyte),
    "glDrawBuffer": (None, c_uint),
    "glReadBuffer": (None, c_uint),
    "glClearBufferfv": (None, c_uint, c_int, c_void_p),
    "glGenRenderbuffers": (None, c_int, c_void_p),
    "glDeleteRenderbuffers": (None, c_int, c_void_p),
    "glBindRenderbuffer": (None, c_uint, c_uint),
    "glRenderbufferStorageMultisample": (None, c_uint, c_int, c_uint, c_int, c_int),
    "glFramebufferRenderbuffer": (None, c_uint, c_uint, c_uint, c_uint),
    "glFinish": (None,),
    "glLinkProgram": (None, c_uint),  # (program.Program.relink)
    # A list's strips as ranged draws (renderer._render, vertexdata.ranged_strips).
    "glUseProgram": (None, c_uint),
    "glBindVertexArray": (None, c_uint),
    "glDrawRangeElementsBaseVertex": (None, c_uint, c_uint, c_uint, c_int, c_uint, c_void_p,
                                      c_int),
    # The first elements of a mat4 array uniform (program.ProgramBase.set).
    "glProgramUniformMatrix4fv": (None, c_uint, c_int, c_int, c_ubyte, c_void_p),
    # Occlusion queries (queryobj.py).
    "glGenQueries": (None, c_int, c_void_p),
    "glDeleteQueries": (None, c_int, c_void_p),
    "glBeginQuery": (None, c_uint, c_uint),
    "glEndQuery": (None, c_uint),
    "glGetQueryObjectuiv": (None, c_uint, c_uint, c_void_p),
    "glFlush": (None,),
    # The frames in flight (renderer.Renderer.clear's throttle).
    "glFenceSync": (c_void_p, c_uint, c_uint),
    "glClientWaitSync": (c_uint, c_void_p, c_uint, ctypes.c_uint64),
    "glDeleteSync": (None, c_void_p),
    "glGetError": (c_uint,),
    "glGetIntegerv": (None, c_uint, c_void_p),
    "glGetFloatv": (None, c_uint, c_void_p),
    "glGetString": (ctypes.c_char_p, c_uint),
    "glBindFramebuffer": (None, c_uint, c_uint),
    "glReadPixels": (None, c_int, c_int, c_int, c_int, c_uint, c_uint, c_void_p),
    "glPixelStorei": (None, c_uint, c_int),
    "glVertexAttrib4f": (None, c_uint, c_float, c_float, c_float, c_float),
    "glClipControl": (None, c_uint, c_uint),
    "glBindBuffer": (None, c_uint, c_uint),
    "glBlitFramebuffer": (None, c_int, c_int, c_int, c_int, c_int, c_int, c_int, c_int, c_uint, c_uint),
    # Textures (texture.py): objects, images, sampler objects.
    "glGenTextures": (None, c_int, c_void_p),
    "glDeleteTextures": (None, c_int, c_void_p),
    "glBindTexture": (None, c_uint, c_uint),
    "glActiveTexture": (None, c_uint),
    "glTexImage1D": (None, c_uint, c_int, c_int, c_int, c_int, c_uint, c_uint, c_void_p),
    "glTexImage2D": (None, c_uint, c_int, c_int, c_int, c_int, c_int, c_uint, c_uint, c_void_p),
    "glTexImage3D": (None, c_uint, c_int, c_int, c_int, c_int, c_int, c_int, c_uint, c_uint,
                     c_void_p),
    "glTexSubImage1D": (None, c_uint, c_int, c_int, c_int, c_uint, c_uint, c_void_p),
    "glTexSubImage2D": (None, c_uint, c_int, c_int, c_int, c_int, c_int, c_uint, c_uint,
                        c_void_p),
    "glTexSubImage3D": (None, c_uint, c_int, c_int, c_int, c_int, c_int, c_int, c_int, c_uint,
                        c_uint, c_void_p),
    "glGetTexImage": (None, c_uint, c_int, c_uint, c_uint, c_void_p),
    "glCompressedTexImage2D": (None, c_uint, c_int, c_uint, c_int, c_int, c_int, c_int,
                               c_void_p),
    "glCompressedTexSubImage2D": (None, c_uint, c_int, c_int, c_int, c_int, c_int, c_uint,
                                  c_int, c_void_p),
    "glCompressedTexImage3D": (None, c_uint, c_int, c_uint, c_int, c_int, c_int, c_int, c_int,
                               c_void_p),
    "glCompressedTexSubImage3D": (None, c_uint, c_int, c_int, c_int, c_int, c_int, c_int, c_int,
                                  c_uint, c_int, c_void_p),
    "glGetCompressedTexImage": (None, c_uint, c_int, c_void_p),
    "glTexParameteri": (None, c_uint, c_uint, c_int),
    "glTexParameteriv": (None, c_uint, c_uint, c_void_p),
    "glGetTexLevelParameteriv": (None, c_uint, c_int, c_uint, c_void_p),
    "glGenerateMipmap": (None, c_uint),
    "glGenSamplers": (None, c_int, c_void_p),
    "glDeleteSamplers": (None, c_int, c_void_p),
    "glBindSampler": (None, c_uint, c_uint),
    "glSamplerParameteri": (None, c_uint, c_uint, c_int),
    "glSamplerParameterf": (None, c_uint, c_uint, c_float),
    "glSamplerParameterfv": (None, c_uint, c_uint, c_void_p),
}
# Entry points a context may lack (None then): program binaries (GL 4.1,
# GL_ARB_get_program_binary), for the on-disk program cache (programcache.py).
_OPTIONAL = {
    "glGetProgramiv": (None, c_uint, c_uint, c_void_p),
    "glGetProgramBinary": (None, c_uint, c_int, c_void_p, c_void_p, c_void_p),
    "glProgramBinary": (None, c_uint, c_uint, c_void_p, c_int),
    "glGetUniformLocation": (c_int, c_uint, ctypes.c_char_p),
    "glGetAttribLocation": (c_int, c_uint, ctypes.c_char_p),
}


class RawGL:
    """Attribute access gives a ctypes function: ``raw.glEnable(GL_DEPTH_TEST)``."""

    def __init__(self, get_proc_address):
        for name, (restype, *argtypes) in _SIGNATURES.items():
            addr = get_proc_address(name)
            if not addr:
                raise RuntimeError(f"the GL context does not provide {name}")
            proto = ctypes.CFUNCTYPE(restype, *argtypes)
            setattr(self, name, proto(addr))
        for name, (restype, *argtypes) in _OPTIONAL.items():
            addr = get_proc_address(name)
            setattr(self, name, ctypes.CFUNCTYPE(restype, *argtypes)(addr) if addr else None)

    def get_integers(self, pname, count=1):
        out = (c_int * max(count, 4))()
        self.glGetIntegerv(pname, out)
        return list(out[:count])

    def get_floats(self, pname, count=1):
        out = (c_float * max(count, 4))()
        self.glGetFloatv(pname, out)
        return list(out[:count])
