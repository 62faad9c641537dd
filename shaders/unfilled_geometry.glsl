// glPolygonMode(GL_LINE / GL_POINT), GL 2.1 section 3.5.4.
//
// Core GL only knows glPolygonMode(GL_FRONT_AND_BACK, ...) and has no edge
// flags, so polygons drawn in line or point mode come through here as
// de-indexed triangles, each corner carrying the flag of the edge it starts.
// The facing is decided as the rasterizer would (the sign of the
// homogeneous determinant of x, y, w, which stays right for triangles that
// cross w = 0); faces that are culled or that this pass does not draw
// are dropped; boundary edges become lines (or their first vertices points,
// snapped to the point grid here, after the facing is known).
// Under flat shading every edge takes the polygon's provoking vertex (the
// last corner), as Mesa's flatshade stage runs before its unfilled stage.
// A triangle that crosses the clip volume is clipped first, as Mesa clips
// it before its unfilled stage (unfilled_clip.glsl); the others are drawn
// as they are.
#include <common>

layout(triangles) in;
#include <window_pars>
#if FF_UNFILLED == FF_MODE_LINE
#include <unfilled_clip>
#ifdef FF_OUTLINE_STIPPLE
layout(line_strip, max_vertices = FF_STIPPLE_MAX_VERTICES) out;
#else
layout(line_strip, max_vertices = 32) out;
#endif
#else
#ifdef FF_UNFILLED_ATTEN
// The point's size per vertex (GL_POINT_DISTANCE_ATTENUATION: the vertex
// stage's, the clipper's interpolation of it for its vertices), rounded as
// llvmpipe rounds a legacy point's (point_atten_vertex.glsl).
float ff_gs_psize;
#define FF_POINT_SIZE ff_gs_psize
void ff_point_size(float s) {
#if defined(FF_UNFILLED_SPRITE) || defined(FF_UNFILLED_SMOOTH)
    ff_gs_psize = s;
#else
    ff_gs_psize = min(max(1.0, ceil(s - 0.5)), 255.0);
#endif
}
#define FF_SIZE_POINT(s) ff_point_size(s)
#define FF_EMIT_SIZE() gl_PointSize = ff_gs_psize
#else
#define FF_SIZE_POINT(s)
#define FF_EMIT_SIZE()
#endif
#include <point_pars_vertex>
#include <unfilled_clip>
#ifdef FF_UNFILLED_SMOOTH
layout(triangle_strip, max_vertices = 12) out;
#else
layout(points, max_vertices = 16) out;
#endif
#endif

#ifdef FF_POLYGON_OFFSET
#include <offset_pars_geometry>
#endif

in FF_VERTEX_BLOCK ff_in[];
in float v_edge[];
out FF_VERTEX_BLOCK ff_out;
#if defined(FF_UNFILLED_SMOOTH) && FF_UNFILLED == FF_MODE_POINT
#include <unfilled_aapoint>
#endif

// An outline's line vertex: emitted, or under the line stipple captured as
// an end of the edge, which FF_LINE_END then stipples.
#ifdef FF_OUTLINE_STIPPLE
#include <outline_stipple_geometry>
#define FF_LINE_VERTEX() ff_capture_end()
#define FF_LINE_END() ff_stipple_edge()
#else
#define FF_LINE_VERTEX() EmitVertex()
#define FF_LINE_END() EndPrimitive()
#endif

uniform int u_face_mask;   // bit 0: draw front faces, bit 1: back faces,
                           // bit 2: triangles of zero window area
uniform int u_front_ccw;   // glFrontFace(GL_CCW)

bool ff_back_facing;

// The window z Mesa's unfilled stage hands on to its stipple and aapoint
// stages for a vertex at clip position ``p``: the draw module's viewport
// transform (a multiply and an add for a vertex the clipper made, fused for
// the others), then SATURATE(z + the polygon offset) when offset is on.
float ff_unfilled_z(vec4 p, bool made_by_clipper) {
    FF_EXACT float rhw = 1.0 / p.w;
    FF_EXACT float nz = p.z * rhw;
    FF_EXACT float sz = nz * u_depth_xform.x;
    FF_EXACT float cz = sz + u_depth_xform.y;
    float z = made_by_clipper ? cz : ff_fma(nz, u_depth_xform.x, u_depth_xform.y);
#ifdef FF_POLYGON_OFFSET
    FF_EXACT float moved = z + ff_zoffset;
    z = clamp(moved, 0.0, 1.0);
#endif
    return z;
}

void ff_emit(int i, int provoking) {
#if FF_UNFILLED == FF_MODE_LINE
    gl_Position = ff_emitted(gl_in[i].gl_Position);
#elif defined(FF_UNFILLED_SPRITE) || defined(FF_UNFILLED_SMOOTH)
    // (point sprites: core GL's points, at Mesa's window position)
    FF_SIZE_POINT(gl_in[i].gl_PointSize);
    gl_Position = ff_emitted(gl_in[i].gl_Position);
    FF_EMIT_SIZE();
#else
    FF_SIZE_POINT(gl_in[i].gl_PointSize);
    gl_Position = ff_snap_point(gl_in[i].gl_Position);
    FF_EMIT_SIZE();
#endif
#ifdef FF_POLYGON_OFFSET
    gl_Position = ff_offset_emitted(gl_in[i].gl_Position, gl_Position);
#endif
#ifdef FF_OUTLINE_STIPPLE
    {
        vec4 p = gl_in[i].gl_Position;
        float z = ff_unfilled_z(p, false);
        FF_EXACT float rhw = 1.0 / p.w;
        ff_end_window = vec4(ff_window(p), z, rhw);
    }
#endif
#ifdef FF_FLAT
    int c = provoking;
#else
    int c = i;
#endif
    // Lines and points have no facing of their own, so the polygon's side
    // picks its color here (two-sided lighting).
    ff_out.color = ff_back_facing ? ff_in[c].back_color : ff_in[c].color;
    ff_out.secondary = ff_back_facing ? ff_in[c].back_secondary : ff_in[c].secondary;
    ff_out.back_color = ff_out.color;
    ff_out.back_secondary = ff_out.secondary;
    FF_PHONG_EMIT(c);
    FF_USER_EMIT(i);
#if FF_UNFILLED == FF_MODE_LINE
    FF_LINE_VERTEX();
#elif defined(FF_UNFILLED_SMOOTH)
    {
        vec4 p = gl_in[i].gl_Position;
        float z = ff_unfilled_z(p, false);
        ff_aapoint(vec3(ff_window(p), z), p.w, FF_POINT_SIZE);
    }
#else
    EmitVertex();
#endif
}

// The window position Mesa computes for vertex j of the clipped polygon.
vec2 ff_clip_window(int j) {
    return ff_clip_new[j] ? ff_window_clipped(ff_clip_pos[j]) : ff_window(ff_clip_pos[j]);
}

#ifdef FF_POLYGON_OFFSET
// The window z Mesa computes for vertex j of the clipped polygon.
float ff_clip_window_z(int j) {
    return ff_clip_new[j] ? ff_window_z_clipped(ff_clip_pos[j]) : ff_window_z(ff_clip_pos[j]);
}
vec3 ff_clip_window3(int j) {
    return vec3(ff_clip_window(j), ff_clip_window_z(j));
}
#endif

// Whether this pass draws a triangle whose window-space determinant is
// ``det``: Mesa's cull stage, then its unfilled stage's choice of mode by
// the sign (see ff_window_det).
bool ff_pass_draws(float det) {
    // A zero area is back facing to the cull stage but clockwise to the
    // unfilled stage: the renderer works out which pass that puts it in.
    if (det == 0.0)
        return (u_face_mask & 4) != 0;
    bool ccw = !(det >= 0.0);
    bool front = (ccw == (u_front_ccw != 0));
    return (u_face_mask & (front ? 1 : 2)) != 0;
}

// A vertex of the clipped polygon.  Its color is the corner's (or, flat,
// the provoking vertex's: the clipper copies it to the polygon's first
// vertex and the flatshade stage to the rest).
void ff_emit_clipped(int j) {
    vec4 p = ff_clip_pos[j];
    // A vertex the clipper put on the near or far plane may lie a rounding
    // error outside it; Mesa draws it as it is, but core GL would clip the
    // point (or cut the line) again.  Depth moves by an ulp at most.
    FF_EXACT float near = p.z + p.w;
    if (0.0 > near)
        p.z = -p.w;
    if (p.z > p.w)
        p.z = p.w;
#if FF_UNFILLED == FF_MODE_LINE
    // Core GL's viewport transform of the clipped lines is the clipper's
    // (draw_pt_post_vs.c and interp(): x * (1/w) * scale + translate) for
    // the vertices the clipper made; the triangle's own corners keep the
    // window positions Mesa's shading gave them (ff_emitted).
    gl_Position = ff_clip_new[j] ? p : ff_emitted(p);
#elif defined(FF_UNFILLED_SPRITE) || defined(FF_UNFILLED_SMOOTH)
    FF_SIZE_POINT(ff_clip_psize[j].x);
    gl_Position = ff_clip_new[j] ? p : ff_emitted(p);
    FF_EMIT_SIZE();
#else
    FF_SIZE_POINT(ff_clip_psize[j].x);
    gl_Position = ff_snap_window(p, ff_clip_window(j));
    FF_EMIT_SIZE();
#endif
#ifdef FF_POLYGON_OFFSET
    gl_Position = ff_offset_to(ff_clip_window_z(j), gl_Position);
#endif
#ifdef FF_OUTLINE_STIPPLE
    {
        vec4 q = ff_clip_pos[j];
        float z = ff_unfilled_z(q, ff_clip_new[j]);
        FF_EXACT float rhw = 1.0 / q.w;
        ff_end_window = vec4(ff_clip_window(j), z, rhw);
    }
#endif
#ifdef FF_FLAT
    ff_out.color = ff_back_facing ? ff_in[2].back_color : ff_in[2].color;
    ff_out.secondary = ff_back_facing ? ff_in[2].back_secondary : ff_in[2].secondary;
#else
    ff_out.color = ff_clip_color[j];
    ff_out.secondary = ff_clip_secondary[j];
#endif
    ff_out.back_color = ff_out.color;
    ff_out.back_secondary = ff_out.secondary;
    FF_PHONG_EMIT_CLIPPED(j);
    FF_USER_EMIT_CLIPPED(j);
#if FF_UNFILLED == FF_MODE_LINE
    FF_LINE_VERTEX();
#elif defined(FF_UNFILLED_SMOOTH)
    {
        vec4 q = ff_clip_pos[j];
        float z = ff_unfilled_z(q, ff_clip_new[j]);
        ff_aapoint(vec3(ff_clip_window(j), z), q.w, FF_POINT_SIZE);
    }
#else
    EmitVertex();
#endif
}

// Whether this pass draws the fan triangle that outlines the edge from
// (or the point at) vertex k of the clipped polygon.  The clipper emits
// triangles (v[i-1], v[i], v[0]) for i = 2 .. n-1 (draw_pipe_clip.c
// emit_poly), and Mesa's cull and unfilled stages, which come after it,
// face each one by its own window-space determinant: v[0] and v[1] and the
// edges from them belong to the first, v[k] to the (k+1)-th, the last
// vertex to the last.
bool ff_fan_draws(int base, int n, int k) {
    int i = clamp(k + 1, 2, n - 1);
    float det = ff_window_det(ff_clip_window(base + i - 1), ff_clip_window(base + i),
                              ff_clip_window(base));
#ifdef FF_POLYGON_OFFSET
    // (that triangle's offset, as the offset stage after the cull stage
    // computes it, for the vertices drawn next)
    ff_zoffset = ff_offset_of(ff_clip_window3(base + i - 1), ff_clip_window3(base + i),
                              ff_clip_window3(base), det);
#endif
    return ff_pass_draws(det);
}

// The triangle crosses the planes of ``mask``: clip it, then draw what the
// unfilled stage draws of the fan of triangles (v[i-1], v[i], v[0]) the
// clipper emits.
void ff_draw_clipped(int mask) {
    for (int i = 0; i < 3; ++i) {
        if (ff_not_finite(gl_in[i].gl_Position.x) || ff_not_finite(gl_in[i].gl_Position.y)
                || ff_not_finite(gl_in[i].gl_Position.z)
                || ff_not_finite(gl_in[i].gl_Position.w))
            return;  // every distance to a plane is NaN: Mesa drops it
        ff_clip_pos[i] = gl_in[i].gl_Position;
        ff_clip_color[i] = ff_back_facing ? ff_in[i].back_color : ff_in[i].color;
        FF_PHONG_CLIP_LOAD(i);
        FF_USER_CLIP_LOAD(i);
        ff_clip_secondary[i] = ff_back_facing ? ff_in[i].back_secondary
                                              : ff_in[i].secondary;
        ff_clip_edge[i] = v_edge[i] >= 0.5;
        ff_clip_new[i] = false;
    }
    int base;
    int n = ff_clip_polygon(mask, base);
    if (n < 3)
        return;
#if FF_UNFILLED == FF_MODE_LINE
    // Lines (v2, v0), (v0, v1), (v1, v2) of each fan triangle where flagged:
    // the polygon's edges in order, each from its first corner.
    for (int k = 0; k < n; ++k) {
        if (!ff_clip_edge[base + k] || !ff_fan_draws(base, n, k))
            continue;
        ff_emit_clipped(base + k);
        ff_emit_clipped(base + (k + 1 == n ? 0 : k + 1));
        FF_LINE_END();
    }
#else
    // Points v0, v1, v2 of each fan triangle where flagged: corners 1, 2, 0
    // of a triangle; 1, 0, 2, 3, ... of a larger polygon.
    for (int j = 0; j < n; ++j) {
        int k = n == 3 ? (j + 1) % 3 : (j == 0 ? 1 : j == 1 ? 0 : j);
        if (!ff_clip_edge[base + k] || !ff_fan_draws(base, n, k))
            continue;
        ff_emit_clipped(base + k);
        EndPrimitive();
    }
#endif
}

void main() {
    // Mesa's clip test; a triangle wholly outside one plane is dropped.
    int m0 = ff_clip_mask(gl_in[0].gl_Position, FF_CLIP_VERTEX_IN(0));
    int m1 = ff_clip_mask(gl_in[1].gl_Position, FF_CLIP_VERTEX_IN(1));
    int m2 = ff_clip_mask(gl_in[2].gl_Position, FF_CLIP_VERTEX_IN(2));
    if ((m0 | m1 | m2) != 0) {
        if ((m0 & m1 & m2) != 0)
            return;
        // The clipper runs first and each triangle it emits is faced on its
        // own (ff_fan_draws).  The colors of two-sided lighting are those of
        // the whole triangle's side: the sign of the homogeneous determinant
        // of x, y, w, which stays right for triangles crossing w = 0.
        float det = determinant(mat3(gl_in[0].gl_Position.xyw,
                                     gl_in[1].gl_Position.xyw,
                                     gl_in[2].gl_Position.xyw));
#ifdef FF_TWO_SIDE
        ff_back_facing = (det > 0.0) != (u_front_ccw != 0);
#else
        ff_back_facing = false;
#endif
#ifdef FF_OUTLINE_STIPPLE
        ff_counter = 0;  // (emit_poly's first triangle: DRAW_PIPE_RESET_STIPPLE)
#endif
        ff_draw_clipped(m0 | m1 | m2);
        return;
    }
#ifdef FF_OUTLINE_STIPPLE
    ff_counter = ff_triangle_counter();
#endif
    // Inside the volume: the facing Mesa's cull and unfilled stages give it,
    // from the window positions of the corners (ff_window_det).
    float det = ff_window_det(ff_window(gl_in[0].gl_Position), ff_window(gl_in[1].gl_Position),
                              ff_window(gl_in[2].gl_Position));
    if (!ff_pass_draws(det))
        return;
#ifdef FF_POLYGON_OFFSET
    ff_zoffset = ff_polygon_offset(det);
#endif
#ifdef FF_TWO_SIDE
    // The twoside stage (draw_pipe_twoside.c): back facing when det > 0 for
    // GL_CCW, det < 0 for GL_CW; a zero area or a NaN is front facing.
    ff_back_facing = u_front_ccw != 0 ? det > 0.0 : det < 0.0;
#else
    ff_back_facing = false;
#endif
#if FF_UNFILLED == FF_MODE_LINE
    // Mesa's unfilled stage draws edge 2-0 first, then 0-1 and 1-2; the
    // order and direction decide which line wins where lines overlap.
    for (int k = 0; k < 3; ++k) {
        int i = (k + 2) % 3;
        if (v_edge[i] < 0.5)
            continue;
        ff_emit(i, 2);
        ff_emit((i + 1) % 3, 2);
        FF_LINE_END();
    }
#else
    for (int i = 0; i < 3; ++i) {
        if (v_edge[i] < 0.5)
            continue;
        ff_emit(i, 2);
        EndPrimitive();
    }
#endif
}
