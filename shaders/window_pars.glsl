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

// The vertices a geometry stage emits are mapped to the window by the draw
// module's C code (draw_cliptest_tmp.h: c * (1/w) * scale + translate, each
// operation rounded), the shaded vertices Mesa draws by its JIT code (one
// fused multiply-add, ff_window).  ff_emitted(clip) is the position, with
// the same w, that the C transform maps where the JIT one maps ``clip``:
// each coordinate moved by as few ulps as that takes.  Lines drawn from the
// geometry stage so cover the pixels and take the depths Mesa's do (depth
// ties between a polygon's outlines are decided by the last bit).
uniform vec2 u_depth_xform;   // Mesa's viewport z: scale, translate

bool ff_not_finite(float v) {
    return isnan(v) || isinf(v);
}

float ff_step_ulp(float x, bool up) {
    if (x == 0.0)
        return up ? uintBitsToFloat(1u) : -uintBitsToFloat(1u);
    uint bits = floatBitsToUint(x);
    return uintBitsToFloat((x > 0.0) == up ? bits + 1u : bits - 1u);
}

float ff_c_preimage(float c, float inv_w, float s, float t) {
    FF_EXACT float n = c * inv_w;
    float target = ff_fma(n, s, t);
    bool increasing = (inv_w > 0.0) == (s > 0.0);
    FF_EXACT float x = c;
    for (int k = 0; k < 8; ++k) {
        FF_EXACT float m = x * inv_w;
        FF_EXACT float ms = m * s;
        FF_EXACT float v = ms + t;
        if (v == target || ff_not_finite(v))
            return x;
        x = ff_step_ulp(x, (v < target) == increasing);
    }
    return c;
}

vec4 ff_emitted(vec4 clip) {
    FF_EXACT float inv_w = 1.0 / clip.w;
    return vec4(ff_c_preimage(clip.x, inv_w, u_window_xform.x, u_window_xform.y),
                ff_c_preimage(clip.y, inv_w, u_window_xform.z, u_window_xform.w),
                ff_c_preimage(clip.z, inv_w, u_depth_xform.x, u_depth_xform.y), clip.w);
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

// Exact inverses of the window transform and exact interpolation, for the
// geometry stages that emit pieces of lines and points (the line stipple,
// its outline form, smooth points).
// (a piece's end at t = 0 or 1 is the line's own vertex, not interpolated:
// emit_segment interpolates only for t0 > 0 and t1 < 1)
float ff_lerp_s(float t, float a, float b) {
    FF_EXACT float r = a + t * (b - a);
    return t <= 0.0 ? a : t >= 1.0 ? b : r;
}
vec4 ff_lerp_v(float t, vec4 a, vec4 b) {
    FF_EXACT vec4 r = a + t * (b - a);
    return t <= 0.0 ? a : t >= 1.0 ? b : r;
}

// A clip coordinate, for clip w ``w``, that the draw module's C viewport
// transform (c * (1 / w) * s + t, each step rounded) maps onto ``win``.
float ff_c_for_window(float win, float w, float s, float t) {
    FF_EXACT float inv_w = 1.0 / w;
    FF_EXACT float x = (win - t) / s * w;
    bool increasing = (inv_w > 0.0) == (s > 0.0);
    for (int k = 0; k < 16; ++k) {
        FF_EXACT float m = x * inv_w;
        FF_EXACT float ms = m * s;
        FF_EXACT float v = ms + t;
        if (v == win || ff_not_finite(v))
            return x;
        x = ff_step_ulp(x, (v < win) == increasing);
    }
    return x;
}

// A clip w whose reciprocal (as the draw module takes it) is ``rhw``: Mesa
// interpolates 1/w along the line (the post-viewport position holds 1/w).
float ff_w_for_rhw(float rhw) {
    FF_EXACT float w = 1.0 / rhw;
    for (int k = 0; k < 8; ++k) {
        FF_EXACT float r = 1.0 / w;
        if (r == rhw || ff_not_finite(r))
            return w;
        w = ff_step_ulp(w, (r > rhw) == (w > 0.0));
    }
    return w;
}

// Whether the C viewport transform maps clip coordinate ``c`` (clip w
// ``w``) exactly onto ``win``.
bool ff_c_reaches(float c, float w, float s, float t, float win) {
    FF_EXACT float inv_w = 1.0 / w;
    FF_EXACT float m = c * inv_w;
    FF_EXACT float ms = m * s;
    FF_EXACT float v = ms + t;
    return v == win;
}

// A clip position the C viewport transform maps exactly onto ``win``
// (x and y under ``xy`` = scale x, translate x, scale y, translate y; z
// under u_depth_xform), its w one whose reciprocal is ``rhw``.  For a
// given 1/w some window positions have no preimage (c * (1/w) skips
// values where it drops a binade), and a piece's ends a few ulps off move
// the rasterizer's interpolation of its depth and 1/w by as many: the w's
// a few ulps on either side are tried in turn until one reaches all three
// coordinates.  Only with ``any_w``: where no one looks at the position's
// own 1/w (the fragment stage divides by the ``rhw`` varying; the smooth
// lines' coverage interpolates with the position's w, so they keep it).
vec4 ff_clip_for_window(vec3 win, float rhw, vec4 xy, bool any_w) {
    float w0 = ff_w_for_rhw(rhw);
    vec4 first = vec4(0.0);
    float up = w0, down = w0;
    for (int k = 0; k < 33; ++k) {
        float w = k == 0 ? w0 : (k & 1) != 0 ? (up = ff_step_ulp(up, true))
                                             : (down = ff_step_ulp(down, false));
        if (k > 0 && !any_w) {
            FF_EXACT float r = 1.0 / w;
            if (r != rhw)
                continue;
        }
        vec4 c = vec4(ff_c_for_window(win.x, w, xy.x, xy.y), ff_c_for_window(win.y, w, xy.z, xy.w),
                      ff_c_for_window(win.z, w, u_depth_xform.x, u_depth_xform.y), w);
        if (k == 0)
            first = c;
        if (ff_not_finite(w) || (ff_c_reaches(c.x, w, xy.x, xy.y, win.x)
                                 && ff_c_reaches(c.y, w, xy.z, xy.w, win.y)
                                 && ff_c_reaches(c.z, w, u_depth_xform.x, u_depth_xform.y, win.z)))
            return c;
    }
    return first;
}

// generate_clipmask's six volume planes (draw_cliptest_tmp.h): bit i set
// when the clip position is outside plane i (the user planes follow from
// bit 6: clip_pars.glsl), for the geometry stages that clip as Mesa does.
int ff_volume_clip_mask(vec4 p) {
    FF_EXACT float left = p.x + p.w;
    FF_EXACT float bottom = p.y + p.w;
    FF_EXACT float near = p.z + p.w;
    int m = 0;
    if (p.x > p.w) m |= 1;
    if (0.0 > left) m |= 2;
    if (p.y > p.w) m |= 4;
    if (0.0 > bottom) m |= 8;
    if (0.0 > near) m |= 16;
    if (p.z > p.w) m |= 32;
    return m;
}

#endif
