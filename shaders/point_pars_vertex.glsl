// Non-antialiased GL 1.x points (GL 2.1 section 3.4.1).  Core GL rasterizes
// every point as a sprite: the pixels whose centres fall in a square around
// the exact position.  Legacy points instead cover an integer-sized square
// whose centre snaps to a pixel centre (odd sizes) or a pixel corner (even
// sizes).  Snapping the position here and drawing a sprite of the integer
// size gives exactly the legacy coverage.  Used by the vertex stage for
// GL_POINTS and by the geometry stage for glPolygonMode(GL_POINT).
//
// Where the square lands is decided as llvmpipe decides it (lp_setup_point.c,
// legacy points), to the bit: the draw module's viewport transform
// (draw_llvm.c generate_viewport: x * (1/w), then one fused multiply-add
// with the viewport's scale and translation, in the window system's y-down
// frame), then the position in 1/256 pixel fixed point, rounded to nearest
// (util_iround), and the square's first pixel from that (y one unit lower:
// the bottom-edge rule of a y-down frame).  So a point within 1/512 pixel
// below a pixel edge lands past it.
//
// The square may land outside the viewport (a point just inside its edge
// rounds past it), and Mesa draws it there, clipped only by the frame.  So
// points are drawn under a native viewport a margin larger than the frame
// (u_viewport, set by the renderer), which core GL's clipping of the snapped
// position never reaches, and GL_POINTS are clipped here, by the original
// position, as Mesa's draw module clips them (no guard band).
uniform vec4 u_viewport;     // the native viewport the points are drawn under
uniform vec2 u_point;        // the integer size the renderer also set natively, frame height
// The integer size: glPointSize's, or a user program's gl_PointSize as
// llvmpipe rounds it (glsl.py, GL_VERTEX_PROGRAM_POINT_SIZE).
#ifndef FF_POINT_SIZE
#define FF_POINT_SIZE u_point.x
#endif

#include <window_pars>

// util_iround: (int)(f + 0.5f), or (int)(f - 0.5f) below zero.
float ff_iround(float f) {
    FF_EXACT float r = f >= 0.0 ? f + 0.5 : f - 0.5;
    return trunc(r);
}

// The point of clip-space ``clip`` whose window position is ``win``.
vec4 ff_snap_window(vec4 clip, vec2 win) {
    vec2 fixed_pos = vec2(ff_iround(256.0 * win.x), ff_iround(256.0 * win.y) - 1.0);
    float size = FF_POINT_SIZE;
    // The square's first pixel (lowest x, highest y on screen).
    vec2 first = (mod(size, 2.0) == 1.0)
        ? floor(fixed_pos / 256.0) - (size - 1.0) * 0.5
        : floor((fixed_pos + 128.0) / 256.0) - size * 0.5;
    vec2 centre = vec2(first.x + size * 0.5, u_point.y - first.y - size * 0.5);
    clip.xy = ((centre - u_viewport.xy) / u_viewport.zw * 2.0 - 1.0) * clip.w;
    return clip;
}

vec4 ff_snap_point(vec4 clip) {
    return ff_snap_window(clip, ff_window(clip));
}

// Mesa's clip test of a point (draw_llvm.c generate_clipmask), x and y
// planes; core GL tests z against the same clip coordinates.
bool ff_point_clipped(vec4 clip) {
    FF_EXACT float left = clip.x + clip.w;
    FF_EXACT float bottom = clip.y + clip.w;
    return clip.x > clip.w || 0.0 > left || clip.y > clip.w || 0.0 > bottom;
}
