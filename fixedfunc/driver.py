"""The driver: what the GL state asks of the GL that draws it.

A call goes gl.py (PyOpenGL's argument forms) -> :class:`~fixedfunc.state.State`
(validated as Mesa validates, the state changed, dirty flags set) -> the
state's driver when it must reach the GL below (draw what is pending, draw
arrays or a list's geometry, clear, finish) -> the renderer (program key,
uniforms, batched draws on the core profile).  This is Mesa's
``ctx->Driver`` (the dd_function_table the state tracker fills in); here the
:class:`~fixedfunc.renderer.Renderer` is the driver, and :class:`Driver` is
the part of it the state may use.

The context hands the state a factory, ``State(width, height, make_driver)``;
the state calls it once, at the end of its own construction, and keeps what
it returns as ``state.driver``: nothing is wired into the state afterwards,
and the state holds no renderer or context.  state.py and the modules that
keep parts of the state (dlist, drawarrays, texture, pixelrect's PixelState,
glsl, selection, feedback, raster, queryobj, fragment, queries,
rasterization) reach the GL below through the members of :data:`INTERFACE`
only (tests/test_driver.py checks their source).  No module assigns the
attributes of another module's objects (the renderer's, the state's, the
context's): it calls their methods, or hands them values as they are made
(test_driver's write scan); and it calls only their public methods, never
their underscore ones (test_driver's call scan, whose two exceptions say why).
"""
import numpy as np

from .fragment import STENCIL_BITS
from .constants import (GL_ALIASED_LINE_WIDTH_RANGE, GL_ALIASED_POINT_SIZE_RANGE, GL_COLOR_ARRAY,
                        GL_COLOR_BUFFER_BIT, GL_DRAW_FRAMEBUFFER, GL_FEEDBACK, GL_FRAMEBUFFER,
                        GL_MAX_VIEWPORT_DIMS, GL_NEAREST, GL_PROGRAM_POINT_SIZE,
                        GL_READ_FRAMEBUFFER, GL_RENDER, GL_SCISSOR_TEST, GL_SELECT)
from .primitives import PRIMITIVE_CLASS
from .vertexdata import StreamSource


class Driver:
    """The operations and the queued drawing a State sees of its renderer.

    Queued drawing, read by the state (the driver empties them as it draws):

    ``bitmaps``
        glBitmap quads waiting to be drawn (a list: true when any wait).
    ``instances``
        the pending instanced draw of display-list geometry, or None.

    State._touch, begin, material and material_color read these two
    directly, not through a method: those are glMaterialfv's and glBegin's
    paths, and a ``driver.pending(values)`` call there (tried) made 100k
    glMaterialfv outside glBegin ~5% slower (timeit, 3 alternating runs:
    91.7-93.7 ms against 85.6-89.8 ms; glBegin/glVertex/glEnd within noise;
    the objects case's CPU ratio 0.92-0.93 against 0.90-0.92 in the same
    period).

    ``mgl`` is the moderngl context the driver draws with (display lists
    make their vertex buffers with it), ``raw`` its GL functions
    (rawgl.RawGL: query objects), ``programs`` its program cache (the
    generated programs, which glsl.py's programs compose with), and
    ``frame_width`` x ``frame_height`` the frame's size.  ``frame``, the
    Context it draws into, is its own.
    """

    # -- drawing (the Renderer's) -------------------------------------------------
    def flush(self, list_draw=False):
        """Draw whatever is pending: the immediate-mode batch, the bitmaps,
        the instanced list draw.  ``list_draw``: the batch is a display
        list's replayed geometry (drawn as Mesa draws a list's)."""
        raise NotImplementedError

    def draw_now(self, cls, source):
        """Draw vertex source ``source`` (primitive class ``cls``) with the
        current state, after what is pending."""
        raise NotImplementedError

    def draw_list(self, cls, source, finals=None):
        """Draw a display list's prebuilt geometry (a StaticSource); it may
        join a pending instanced draw.  ``finals``: the records (bytes) that
        set the current values the list leaves, issued after the draw
        (Assembler.append_current)."""
        raise NotImplementedError

    def draw_arrays(self, mode, indices, indexed=False):
        """Draw the enabled client arrays' elements ``indices`` as one
        primitive of ``mode`` (a validated glDrawArrays, or glDrawElements:
        ``indexed``, whose quads split as Mesa's indexed draws do), their
        vertices fetched now."""
        client = self.state.client
        if not client.has_vertices:
            return  # GL draws nothing without the vertex array (or generic array 0)
        columns = client.columns(indices)
        # Without an edge flag array every vertex takes the current edge flag
        # (glArrayElement sets none).
        edge_flags = client.edge_flags(indices)
        if edge_flags is None and not self.state.asm.current_edge_flag():
            edge_flags = np.zeros(len(indices), np.float32)
        source = StreamSource(columns, [(int(mode), 0, len(indices))], quads_split_last=indexed,
                              edge_flags=edge_flags)
        # The color is a varying input of the draw only with the color array.
        source.color_current = not client.enabled[GL_COLOR_ARRAY]
        source.array_colors = not source.color_current
        self.draw_now(PRIMITIVE_CLASS[mode], source)

    def clear(self, mask):
        """glClear of the buffers in ``mask``, after what is pending."""
        raise NotImplementedError

    def bitmap(self, x, y, width, height, bits, color, z, texcoords=None,
               secondary=(0.0, 0.0, 0.0, 1.0)):
        """Queue one glBitmap at window (x, y): its set bits (``bits``,
        ``width`` x ``height``) in ``color`` at depth ``z``, with the raster
        position's texture coordinates and secondary color."""
        raise NotImplementedError

    def render_mode(self, mode):
        """glRenderMode's new mode: in GL_SELECT and GL_FEEDBACK every draw
        goes through the CPU pipeline to the selection's or the feedback
        buffer's stage (selection.select_draw, feedback.feedback_draw), as
        Mesa's st_RenderMode plugs its draw module's last stage; in
        GL_RENDER to the frame."""
        from .feedback import feedback_draw
        from .selection import select_draw
        self.capture = {GL_RENDER: None, GL_SELECT: select_draw,
                        GL_FEEDBACK: feedback_draw}[mode]

    def use_program(self, program):
        """glUseProgram's outcome: the draws go through ``program`` (the
        GLSLState, while a program is current: glsl.py) or, with None, the
        generated programs, which size points by glPointSize."""
        self.user_program = program
        if program is None:
            self.program_point_size(False)

    def program_point_size(self, on):
        """GL_PROGRAM_POINT_SIZE on the GL below: a vertex program's
        gl_PointSize sizes the points (GL_VERTEX_PROGRAM_POINT_SIZE)."""
        raw = self.raw
        self._set("program_point_size", on, lambda v: (
            raw.glEnable if v else raw.glDisable)(GL_PROGRAM_POINT_SIZE))

    def texture_rebound(self, obj):
        """glBindTexture of ``obj`` on unit 0 in a batch, with the program's
        shape kept: whether the pending batch takes it in a texture slot
        (the primitives after it sampling ``obj``) instead of being drawn."""
        raise NotImplementedError

    def matrix_slot(self):
        """The matrix slot of the pending batch a glBegin's primitive takes
        (the current modelview and projection)."""
        raise NotImplementedError

    # -- synchronisation and the frame ---------------------------------------------
    def finish(self):
        """glFinish: what is pending drawn, and the GL below finished."""
        self.flush()
        self.raw.glFinish()
        self.gl_flushed()

    def gl_flush(self):
        """glFlush: what is pending drawn, and the GL below flushed."""
        self.flush()
        self.raw.glFlush()
        self.gl_flushed()

    def gl_flushed(self):
        """The GL below flushed what was issued (glFlush, glFinish, a
        readback): a renderer counting the work queued since starts again."""

    def gl(self):
        """The GL functions, for the objects the state keeps in the GL below
        (textures, samplers); fixedfunc's GL state is set again first where
        moderngl code ran since (fixedfunc.interop)."""
        if self.stale:
            self.on_stale()
        return self.raw

    def get_proc_address(self, name):
        """The address of GL function ``name`` in the GL below (glsl.py
        compiles shaders with the core context's own glCompileShader)."""
        return self.frame._backend.get_proc_address(name)

    def read_frame(self):
        """The frame's pixels, uint8 RGBA rows top first (glCopyTexImage)."""
        return self.frame.read_array()

    # -- the pixel path (pixelrect.py: glDrawPixels, glCopyPixels, glReadPixels,
    # glAccum) ----------------------------------------------------------------------
    def read_pixels(self, x, y, width, height):
        """The frame's RGBA8 rows of window rectangle (x, y, width, height),
        bottom first, as bytes."""
        return self.frame.read_pixels(x, y, width, height)

    def read_core(self, x, y, width, height, format, type, dtype):
        """Core glReadPixels of window rectangle (x, y, w, h) with a tight PACK
        store, rows flipped to GL's bottom-first order; a flat array of dtype."""
        return self.frame.read_core(x, y, width, height, format, type, dtype)

    def write_frame(self, x, y, rgba8):
        """Put (height, width, 4) uint8 rows (bottom first) into the frame at
        window (x, y), bypassing every fragment operation (a blit)."""
        ctx = self.frame
        self.flush()
        height, width = rgba8.shape[:2]
        mgl = ctx._mgl
        tex = mgl.texture((width, height), 4, np.ascontiguousarray(rgba8[::-1]).tobytes(),
                          alignment=1)
        fbo = mgl.framebuffer([tex])
        raw = ctx.raw
        top = ctx.height - y - height
        raw.glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo.glo)
        raw.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx.fbo.glo)
        scissor = raw.glIsEnabled(GL_SCISSOR_TEST)
        if scissor:
            raw.glDisable(GL_SCISSOR_TEST)
        raw.glColorMask(1, 1, 1, 1)
        raw.glBlitFramebuffer(0, 0, width, height, x, top, x + width, top + height,
                              GL_COLOR_BUFFER_BIT, GL_NEAREST)
        if scissor:
            raw.glEnable(GL_SCISSOR_TEST)
        raw.glBindFramebuffer(GL_FRAMEBUFFER, ctx.fbo.glo)
        self.invalidate()
        fbo.release()
        tex.release()

    def pixel_drawer(self):
        """The program and buffers glDrawPixels draws with (pixelrect.PixelDrawer),
        made on first use."""
        drawer = self.__dict__.get("_pixel_drawer")
        if drawer is None:
            from .pixelrect import PixelDrawer
            drawer = self._pixel_drawer = PixelDrawer(self)
        return drawer

    def limits(self):
        """The GL below's GL_MAX_VIEWPORT_DIMS, GL_ALIASED_POINT_SIZE_RANGE
        and GL_ALIASED_LINE_WIDTH_RANGE, as tuples (the state's, from its
        construction on)."""
        raw = self.raw
        return (tuple(raw.get_integers(GL_MAX_VIEWPORT_DIMS, 2)),
                tuple(raw.get_floats(GL_ALIASED_POINT_SIZE_RANGE, 2)),
                tuple(raw.get_floats(GL_ALIASED_LINE_WIDTH_RANGE, 2)))

    # -- the frame's visual (a GLUT window's set by fragment.configure_window) ------------
    @property
    def samples(self):
        """The frame's samples per pixel (0: not multisampled)."""
        return self.frame.samples

    @property
    def stencil_bits(self):
        """The frame's stencil bits: 8, or 0 for a GLUT window without."""
        return getattr(self.frame, "stencil_bits", STENCIL_BITS)

    @property
    def double_buffered(self):
        """Whether the frame is a double-buffered window's."""
        return bool(getattr(self.frame, "double_buffered", False))

    @property
    def front_buffer(self):
        """Whether the frame has a front color buffer of its own (a
        double-buffered window's, on color attachment 1)."""
        return getattr(self.frame, "_front_rb", None) is not None

    @property
    def info(self):
        """GL_RENDERER, GL_VERSION and GL_VENDOR of the GL below."""
        return self.frame.info

    def read_pixels_as(self, x, y, width, height, format, type):
        """glReadPixels' rows of the frame, in ``format`` and ``type``."""
        return self.frame.read_pixels_as(x, y, width, height, format, type)


# What the state may use of its driver.
INTERFACE = frozenset({"bitmaps", "instances", "mgl", "raw", "programs", "frame_width",
                       "frame_height"} |
                      {name for name in vars(Driver) if not name.startswith("_")})
