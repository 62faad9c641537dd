// Window positions as Mesa's draw module computes them, in the window
// system's y-down frame (st_atom_viewport flips y for a window, and
// fixedfunc's frame is stored the same way): the rasterizer's rounding,
// the point grid and the facing of polygons drawn through the draw
// pipeline all start from these exact floats.
//
// Shaded vertices get theirs from the JIT-compiled post-vertex-shader
// stage (draw_llvm.c generate_viewport): x * (1/w), then one fused
// multiply-add with the viewport's scale and translation.  Vertices the
// clipper makes get theirs from C (draw_pipe_clip.c interp), a multiply
// and an add, each rounded.
#ifndef FF_WINDOW_PARS
#define FF_WINDOW_PARS 1

#ifndef FF_EXACT
#ifdef GL_ARB_gpu_shader5
// Keeps the compiler from reassociating or fusing the exact arithmetic.
#define FF_EXACT precise
#else
#define FF_EXACT
#endif
#endif

uniform vec4 u_window_xform;  // Mesa's viewport: scale x, translate x, scale y, translate y (y down)

// a * b + c rounded once, as llvm.fmuladd gives it on a CPU with FMA, from
// float operations only (Dekker's product, Knuth's sum).  llvmpipe splits a
// GLSL fma() into a multiply and an add, so fma() will not do.
float ff_fma(float a, float b, float c) {
    FF_EXACT float p = a * b;
    FF_EXACT float ca = 4097.0 * a;
    FF_EXACT float ah = ca - (ca - a);
    FF_EXACT float al = a - ah;
    FF_EXACT float cb = 4097.0 * b;
    FF_EXACT float bh = cb - (cb - b);
    FF_EXACT float bl = b - bh;
    FF_EXACT float e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;  // a * b = p + e
    FF_EXACT float s = p + c;
    FF_EXACT float v = s - p;
    FF_EXACT float err = (p - (s - v)) + (c - v);  // p + c = s + err
    FF_EXACT float r = s + (err + e);
    return r;
}

// A shaded vertex's window position (the post-vertex-shader stage).
vec2 ff_window(vec4 clip) {
    FF_EXACT float inv_w = 1.0 / clip.w;
    FF_EXACT float nx = clip.x * inv_w;
    FF_EXACT float ny = clip.y * inv_w;
    return vec2(ff_fma(nx, u_window_xform.x, u_window_xform.y),
                ff_fma(ny, u_window_xform.z, u_window_xform.w));
}

// A vertex the clipper made: its window position (the clipper's C code).
vec2 ff_window_clipped(vec4 clip) {
    FF_EXACT float inv_w = 1.0 / clip.w;
    FF_EXACT float nx = clip.x * inv_w;
    FF_EXACT float ny = clip.y * inv_w;
    FF_EXACT float sx = nx * u_window_xform.x;
    FF_EXACT float sy = ny * u_window_xform.z;
    FF_EXACT vec2 win = vec2(sx + u_window_xform.y, sy + u_window_xform.w);
    return win;
}

// Mesa's facing of a triangle from its corners' window positions
// (draw_pipe_cull.c: det = ex * fy - ey * fx with e = v0 - v2, f = v1 - v2,
// in C; draw_pipe_unfilled.c: clockwise when det >= 0, so a zero area is
// clockwise and a NaN counter-clockwise).  In a y-down frame a triangle
// counter-clockwise on screen has det < 0.
float ff_window_det(vec2 a, vec2 b, vec2 c) {
    FF_EXACT vec2 e = a - c;
    FF_EXACT vec2 f = b - c;
    FF_EXACT float ef = e.x * f.y;
    FF_EXACT float fe = e.y * f.x;
    FF_EXACT float det = ef - fe;
    return det;
}

#endif
