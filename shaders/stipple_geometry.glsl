// The line stipple (GL 2.1 section 3.4.2) as Mesa's draw module makes it
// (draw_pipe_stipple.c, Mesa 22.3), after its clip stage: a line crossing
// the clip volume (its x and y planes the viewport's: no guard band for
// desktop GL's lines) or a user clip plane is first cut down as
// draw_pipe_clip.c do_clip_line cuts it (ff_clip_line), and the stipple
// runs over what is left, from its new start.  Each line is cut, in window space, into
// the pieces whose stipple bits are set, and the pieces are rasterized as
// lines of their own.  The line's length is max(|dx|, |dy|) of its window
// positions (sqrt(dx^2 + dy^2) for GL_LINE_SMOOTH: line_rectangular), and
// the counter steps once per pixel of ceil(length); bit
// (counter / factor) & 15 of the pattern decides.  The counter at the start
// of each line (0 after a reset: every line of GL_LINES, the first of a
// strip or loop) comes from the CPU (rasterization.py), by primitive number.
// A piece's ends are at t = start / length and i / length, every output
// interpolated linearly there (screen_interp: v0 + t * (v1 - v0)), window
// position included; the vertex is emitted where the draw module's
// viewport code maps it onto that window position (under a native
// viewport of its own: rasterization.stipple_viewport).
#include <common>

layout(lines, invocations = 32) in;
layout(line_strip, max_vertices = FF_STIPPLE_MAX_VERTICES) out;
#include <window_pars>
#ifdef FF_CLIP_PLANES
#include <clip_pars>
#endif

in FF_VERTEX_BLOCK ff_in[];
out FF_VERTEX_BLOCK ff_out;

uniform sampler2D u_stipple_counters;  // per line of the draw: the counter at its start
uniform ivec2 u_line_stipple;          // factor, pattern
uniform vec4 u_stipple_xform;          // the native viewport's (rasterization.stipple_viewport)

// (ff_lerp_s/ff_lerp_v, ff_c_for_window, ff_w_for_rhw: window_pars.glsl)

// do_clip_line's result: the factors t0 (from v0) and t1 (from v1) where
// the clipper moved an end (ff_moved0/1: the end's clip mask was set).
float ff_t0, ff_t1;
bool ff_moved0, ff_moved1;

// generate_clipmask (as unfilled_clip.glsl ff_clip_mask): bit i set when
// the vertex is outside plane i, the user planes from bit 6.
int ff_line_clip_mask(vec4 p) {
    int m = ff_volume_clip_mask(p);
#ifdef FF_CLIP_PLANES
    m |= ff_user_clip_mask(p);
#endif
    return m;
}

// getclipdist: dot4 with the plane (one add for the volume's planes).
float ff_line_dist(vec4 p, int plane) {
    FF_EXACT float d;
    if (plane == 0) d = p.w - p.x;
    else if (plane == 1) d = p.x + p.w;
    else if (plane == 2) d = p.w - p.y;
    else if (plane == 3) d = p.y + p.w;
    else if (plane == 4) d = p.z + p.w;
    else if (plane == 5) d = p.w - p.z;
#ifdef FF_CLIP_PLANES
    else d = ff_clip_distance(p, u_clip_plane[plane - 6]);
#else
    else d = 0.0;
#endif
    return d;
}

// do_clip_line: false where the line is dropped (outside one plane
// wholly, a NaN or infinite distance, or t0 + t1 >= 1).
bool ff_clip_line(vec4 p0, vec4 p1) {
    int m0 = ff_line_clip_mask(p0), m1 = ff_line_clip_mask(p1);
    ff_t0 = 0.0;
    ff_t1 = 0.0;
    ff_moved0 = m0 != 0;
    ff_moved1 = m1 != 0;
    if ((m0 & m1) != 0)
        return false;
    int mask = m0 | m1;
    for (int plane = 0; plane < 14; ++plane) {
        if ((mask & (1 << plane)) == 0)
            continue;
        float dp0 = ff_line_dist(p0, plane), dp1 = ff_line_dist(p1, plane);
        if (ff_not_finite(dp0) || ff_not_finite(dp1))
            return false;
        if (dp1 < 0.0) {
            FF_EXACT float den = dp1 - dp0;
            FF_EXACT float t = dp1 / den;
            ff_t1 = max(ff_t1, t);
        }
        if (dp0 < 0.0) {
            FF_EXACT float den = dp0 - dp1;
            FF_EXACT float t = dp0 / den;
            ff_t0 = max(ff_t0, t);
        }
        FF_EXACT float sum = ff_t0 + ff_t1;
        if (sum >= 1.0)
            return false;
    }
    return true;
}

// LINTERP(t, out, in) = out + t * (in - out), each step rounded (interp).
vec4 ff_clip_lerp(float t, vec4 from, vec4 to) {
    FF_EXACT vec4 d = to - from;
    FF_EXACT vec4 m = t * d;
    FF_EXACT vec4 r = from + m;
    return r;
}

// An attribute at the clipped line's ends: the vertex's own, or the
// clipper's interpolation of it.
vec4 ff_end0(vec4 a0, vec4 a1) {
    return ff_moved0 ? ff_clip_lerp(ff_t0, a0, a1) : a0;
}
vec4 ff_end1(vec4 a0, vec4 a1) {
    return ff_moved1 ? ff_clip_lerp(ff_t1, a1, a0) : a1;
}

// The stipple's interpolation (screen_interp) of an attribute between the
// clipped line's ends.
vec4 ff_piece_v(float t, vec4 a0, vec4 a1) {
    return ff_lerp_v(t, ff_end0(a0, a1), ff_end1(a0, a1));
}
float ff_piece_s(float t, float a0, float a1) {
    return ff_piece_v(t, vec4(a0), vec4(a1)).x;
}

vec3 ff_win0, ff_win1;  // window x, y, z of the line's ends
float ff_rhw0, ff_rhw1; // their 1/w

// An interpolated value as the fragment stage is handed it: times the
// piece's 1/w (llvmpipe's perspective_coef), divided there (common.glsl).
#ifdef FF_MANUAL_PERSPECTIVE
float ff_piece_rhw;
vec4 ff_pre(vec4 v) {
    FF_EXACT vec4 r = v * ff_piece_rhw;
    return r;
}
float ff_pre(float v) {
    FF_EXACT float r = v * ff_piece_rhw;
    return r;
}
#else
#define ff_pre(v) (v)
#endif

void ff_stipple_vertex(float t) {
    int c = 1;  // (the provoking vertex under flat shading: the line's last)
    vec3 win = vec3(ff_lerp_s(t, ff_win0.x, ff_win1.x), ff_lerp_s(t, ff_win0.y, ff_win1.y),
                    ff_lerp_s(t, ff_win0.z, ff_win1.z));
    float rhw = ff_lerp_s(t, ff_rhw0, ff_rhw1);
    // (the w core GL divides by: one whose 1/w is the piece's where there
    // is one, which the smooth lines' coverage interpolates with; the
    // values themselves are divided by the piece's own 1/w, ff_pre)
#if defined(FF_MANUAL_PERSPECTIVE) && !defined(FF_LINE_RECTANGULAR)
    bool any_w = true;   // (the position's 1/w unused: ff_clip_for_window)
#else
    bool any_w = false;
#endif
#ifdef FF_MANUAL_PERSPECTIVE
    ff_piece_rhw = rhw;
    ff_out.rhw = rhw;
#endif
    // (an end the clipper put on the near or far plane can lie a rounding
    // error beyond it, which core GL would clip again: its depth is clamped
    // to the depth range, as llvmpipe clamps each fragment's)
    float zn = u_depth_xform.y - u_depth_xform.x, zf = u_depth_xform.y + u_depth_xform.x;
    win.z = clamp(win.z, min(zn, zf), max(zn, zf));
    gl_Position = ff_clip_for_window(win, rhw, u_stipple_xform, any_w);
#ifdef FF_FLAT
    ff_out.color = ff_in[c].color;
    ff_out.secondary = ff_in[c].secondary;
    ff_out.back_color = ff_in[c].back_color;
    ff_out.back_secondary = ff_in[c].back_secondary;
#else
#ifdef FF_COLOR_CURRENT
    ff_out.color = ff_in[c].color;
#else
    ff_out.color = ff_pre(ff_piece_v(t, ff_in[0].color, ff_in[1].color));
#endif
#ifdef FF_SECONDARY_CURRENT
    ff_out.secondary = ff_in[c].secondary;  // (flat: the current secondary color, colorsum.py)
    ff_out.back_secondary = ff_in[c].back_secondary;
#else
    ff_out.secondary = ff_pre(ff_piece_v(t, ff_in[0].secondary, ff_in[1].secondary));
    ff_out.back_secondary = ff_pre(ff_piece_v(t, ff_in[0].back_secondary,
                                              ff_in[1].back_secondary));
#endif
    ff_out.back_color = ff_pre(ff_piece_v(t, ff_in[0].back_color, ff_in[1].back_color));
#endif
#ifdef FF_PHONG
    for (int k = 0; k < FF_PHONG_VARYINGS; ++k)
        ff_out.phong[k] = ff_pre(ff_piece_v(t, ff_in[0].phong[k], ff_in[1].phong[k]));
#endif
#ifdef FF_TEXCOORDS
    for (int k = 0; k < FF_TEXCOORDS; ++k)
#ifdef FF_TEXCOORD_FLAT
        ff_out.texcoord[k] = ff_in[0].texcoord[k];
#else
        ff_out.texcoord[k] = ff_pre(ff_piece_v(t, ff_in[0].texcoord[k], ff_in[1].texcoord[k]));
#endif
#endif
#ifdef FF_TEXSLOTS
    ff_out.tex_slot = ff_in[0].tex_slot;
#endif
#ifdef FF_FOG
    ff_out.fogcoord = ff_pre(ff_piece_s(t, ff_in[0].fogcoord, ff_in[1].fogcoord));
#endif
    EmitVertex();
}

void main() {
    vec4 p0 = gl_in[0].gl_Position, p1 = gl_in[1].gl_Position;
    if (!ff_clip_line(p0, p1))
        return;
    // The ends' window positions: the post-vertex-shader stage's for the
    // line's own vertices (ff_window), the clipper's C arithmetic for the
    // ones it made (interp: pos * (1/w) * scale + translate).
    vec4 c0 = ff_end0(p0, p1), c1 = ff_end1(p0, p1);
    FF_EXACT float rhw0 = 1.0 / c0.w;
    FF_EXACT float rhw1 = 1.0 / c1.w;
    FF_EXACT float nz0 = c0.z * rhw0;
    FF_EXACT float nz1 = c1.z * rhw1;
    FF_EXACT float sz0 = nz0 * u_depth_xform.x;
    FF_EXACT float sz1 = nz1 * u_depth_xform.x;
    FF_EXACT float cz0 = sz0 + u_depth_xform.y;
    FF_EXACT float cz1 = sz1 + u_depth_xform.y;
    ff_win0 = ff_moved0 ? vec3(ff_window_clipped(c0), cz0)
                        : vec3(ff_window(c0), ff_fma(nz0, u_depth_xform.x, u_depth_xform.y));
    ff_win1 = ff_moved1 ? vec3(ff_window_clipped(c1), cz1)
                        : vec3(ff_window(c1), ff_fma(nz1, u_depth_xform.x, u_depth_xform.y));
    ff_rhw0 = rhw0;
    ff_rhw1 = rhw1;
    FF_EXACT float dx = ff_win1.x - ff_win0.x;
    FF_EXACT float dy = ff_win1.y - ff_win0.y;
#ifdef FF_LINE_RECTANGULAR
    FF_EXACT float length = sqrt(dx * dx + dy * dy);
#else
    FF_EXACT float length = max(abs(dx), abs(dy));
#endif
    int intlength = (isinf(length) || isnan(length)) ? 0 : int(ceil(length));
    int per_row = textureSize(u_stipple_counters, 0).x;
    int counter = int(texelFetch(u_stipple_counters,
                                 ivec2(gl_PrimitiveIDIn % per_row, gl_PrimitiveIDIn / per_row),
                                 0).r);
    int factor = u_line_stipple.x, pattern = u_line_stipple.y;
    // This invocation emits the pieces numbered [first, first + per) of the line.
    int per = FF_STIPPLE_MAX_VERTICES / 2;
    int first = gl_InvocationID * per;
    int piece = 0;
    bool on = false;
    float start = 0.0;
    for (int i = 0; i < intlength; ++i) {
        bool bit = ((pattern >> (((counter + i) / factor) & 15)) & 1) != 0;
        if (bit != on) {
            if (on) {
                if (piece >= first && piece < first + per) {
                    ff_stipple_vertex(start / length);
                    ff_stipple_vertex(float(i) / length);
                    EndPrimitive();
                }
                ++piece;
            } else {
                start = float(i);
            }
            on = bit;
        }
    }
    if (on && start < length && piece >= first && piece < first + per) {
        ff_stipple_vertex(start / length);
        ff_stipple_vertex(1.0);
        EndPrimitive();
    }
}
