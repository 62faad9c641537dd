// Mesa's clip stage for unfilled polygons (draw_pipe_clip.c, Mesa 22.3).
//
// llvmpipe's draw pipeline clips a triangle before its unfilled stage
// draws it (draw_pipe_validate.c: clip, cull, twoside, offset, flatshade,
// unfilled), so a polygon in glPolygonMode(GL_LINE / GL_POINT) that
// crosses the clip volume is outlined as the clipped polygon: its edges in
// the clipper's order, ending on the clip planes, with points at the
// vertices the clipper makes.  llvmpipe has no guard band for triangles
// (draw_set_driver_clipping(draw, FALSE, FALSE, FALSE, TRUE) in
// lp_context.c), so the x and y planes are the viewport's.
//
// This reproduces do_clip_tri to the bit: the clip mask of each vertex as
// draw_llvm.c generate_clipmask computes it, the planes in bit order
// (x <= w, -w <= x, y <= w, -w <= y, -w <= z, z <= w), the distance to
// each (dot4 with the plane: w - x, x + w, ...), Sutherland-Hodgman with
// the interpolation factor taken from the nearer end (t < 1/2,
// draw: improve numerical stability in clipper), LINTERP(t, out, in) =
// out + t * (in - out) on the clip position and each color, in float,
// without fused multiply-adds (`precise`).  Each corner keeps one flag:
// the edge that starts there is drawn (GL 2.1 section 2.6.2: the
// polygon's edge flag and the vertex's glEdgeFlag).  A vertex made where
// an edge leaves the volume starts the edge along the plane, which is
// never drawn (its vertex edge flag is FALSE); one made where it comes back
// takes the flag of the edge it cuts.
#include <window_pars>
// The user clip planes come after the six of the volume, as bits 6 + i of
// the mask (clip_pars.glsl); the edge a user plane cuts along is drawn
// (draw_pipe_clip.c: "we want to see an edge along the clip plane").
#ifdef FF_CLIP_PLANES
#include <clip_pars>
#define FF_CLIP_PLANE_COUNT 14
#else
#define FF_CLIP_PLANE_COUNT 6
#endif
// The vertex the user planes test: the clip-space position, or a user
// program's gl_ClipVertex (glsl.py: FF_CLIP_VERTEX, interpolated by the
// clipper as every output is).  FF_CLIP_VERTEX_IN(i) of the corner i,
// FF_CLIP_VERTEX(j) of the clipper's slot j.
#ifndef FF_CLIP_VERTEX
#define FF_CLIP_VERTEX_IN(i) gl_in[i].gl_Position
#define FF_CLIP_VERTEX(j) ff_clip_pos[j]
#endif

// A triangle gains at most one vertex per plane; the room beyond that is
// for what rounding can make of nearly degenerate polygons (Mesa allows 29).
#define FF_CLIP_MAX 16

vec4 ff_clip_pos[2 * FF_CLIP_MAX];
vec4 ff_clip_color[2 * FF_CLIP_MAX];
vec4 ff_clip_secondary[2 * FF_CLIP_MAX];
bool ff_clip_edge[2 * FF_CLIP_MAX];
bool ff_clip_new[2 * FF_CLIP_MAX];   // made by the clipper (see ff_emit_clipped)

// generate_clipmask: bit i set when the vertex is outside plane i.
int ff_clip_mask(vec4 p, vec4 cv) {
    int m = ff_volume_clip_mask(p);
#ifdef FF_CLIP_PLANES
    m |= ff_user_clip_mask(cv);
#endif
    return m;
}

// getclipdist: dot4(clip_pos, plane), which for these planes is one add.
float ff_plane_dist(vec4 p, vec4 cv, int plane) {
    FF_EXACT float d;
    if (plane == 0) d = p.w - p.x;
    else if (plane == 1) d = p.x + p.w;
    else if (plane == 2) d = p.w - p.y;
    else if (plane == 3) d = p.y + p.w;
    else if (plane == 4) d = p.z + p.w;
    else if (plane == 5) d = p.w - p.z;
#ifdef FF_CLIP_PLANES
    else d = ff_clip_distance(cv, u_clip_plane[plane - 6]);
#endif
    return d;
}

vec4 ff_lerp(float t, vec4 from, vec4 to) {
    FF_EXACT vec4 d = to - from;
    FF_EXACT vec4 m = t * d;
    FF_EXACT vec4 r = from + m;
    return r;
}

// interp(): a new vertex at ``t`` from ``from`` towards ``to``.
void ff_clip_interp(int dst, float t, int from, int to) {
    ff_clip_pos[dst] = ff_lerp(t, ff_clip_pos[from], ff_clip_pos[to]);
    ff_clip_color[dst] = ff_lerp(t, ff_clip_color[from], ff_clip_color[to]);
    ff_clip_secondary[dst] = ff_lerp(t, ff_clip_secondary[from], ff_clip_secondary[to]);
    FF_USER_CLIP_INTERP(dst, t, from, to);  // (a user program's varyings, glsl.py)
    ff_clip_new[dst] = true;
}

// Clips the polygon held in slots [0, 3) against the planes of ``mask``;
// returns its vertex count (below 3: nothing left) and sets ``base`` to
// the first slot of the result.
int ff_clip_polygon(int mask, out int base) {
    int n = 3;
    int src = 0;
    for (int plane = 0; plane < FF_CLIP_PLANE_COUNT; ++plane) {
        if ((mask & (1 << plane)) == 0)
            continue;
        if (n < 3)
            break;
        int dst = FF_CLIP_MAX - src;
        int prev = src;
        float dp_prev = ff_plane_dist(ff_clip_pos[prev], FF_CLIP_VERTEX(prev), plane);
        if (ff_not_finite(dp_prev))
            return 0;
        int count = 0;
        for (int i = 1; i <= n; ++i) {
            int cur = src + (i == n ? 0 : i);
            float dp = ff_plane_dist(ff_clip_pos[cur], FF_CLIP_VERTEX(cur), plane);
            if (ff_not_finite(dp))
                return 0;
            bool different_sign;
            if (dp_prev >= 0.0) {
                if (count >= FF_CLIP_MAX)
                    return 0;
                int o = dst + count++;
                ff_clip_pos[o] = ff_clip_pos[prev];
                ff_clip_color[o] = ff_clip_color[prev];
                ff_clip_secondary[o] = ff_clip_secondary[prev];
                FF_USER_CLIP_COPY(o, prev);
                ff_clip_edge[o] = ff_clip_edge[prev];
                ff_clip_new[o] = ff_clip_new[prev];
                different_sign = dp < 0.0;
            } else {
                different_sign = !(dp < 0.0);
            }
            if (different_sign) {
                if (count >= FF_CLIP_MAX)
                    return 0;
                int o = dst + count++;
                FF_EXACT float denom = dp - dp_prev;
                if (dp < 0.0) {
                    // Going out.
                    if (-dp < dp_prev) {
                        FF_EXACT float t = dp / denom;
                        ff_clip_interp(o, t, cur, prev);
                    } else {
                        FF_EXACT float t = -dp_prev / denom;
                        ff_clip_interp(o, t, prev, cur);
                    }
                    ff_clip_edge[o] = plane >= 6;
                } else {
                    // Coming back in.
                    if (-dp_prev < dp) {
                        FF_EXACT float t = -dp_prev / denom;
                        ff_clip_interp(o, t, prev, cur);
                    } else {
                        FF_EXACT float t = dp / denom;
                        ff_clip_interp(o, t, cur, prev);
                    }
                    ff_clip_edge[o] = ff_clip_edge[prev];
                }
            }
            prev = cur;
            dp_prev = dp;
        }
        src = dst;
        n = count;
    }
    base = src;
    return n;
}
