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
#include <common>

layout(triangles) in;
#if FF_UNFILLED == FF_MODE_LINE
layout(line_strip, max_vertices = 6) out;
#else
layout(points, max_vertices = 3) out;
#include <point_pars_vertex>
#endif

in FF_VERTEX_BLOCK ff_in[];
in float v_edge[];
out FF_VERTEX_BLOCK ff_out;

uniform int u_face_mask;   // bit 0: draw front faces, bit 1: back faces
uniform int u_front_ccw;   // glFrontFace(GL_CCW)

bool ff_back_facing;

void ff_emit(int i, int provoking) {
#if FF_UNFILLED == FF_MODE_LINE
    gl_Position = gl_in[i].gl_Position;
#else
    // Points of polygons are not clipped in x and y: Mesa's clip stage lets
    // the polygon through its guard band whole, and its points after it.
    gl_Position = ff_snap_point(gl_in[i].gl_Position);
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
    EmitVertex();
}

void main() {
    float det = determinant(mat3(gl_in[0].gl_Position.xyw,
                                 gl_in[1].gl_Position.xyw,
                                 gl_in[2].gl_Position.xyw));
    bool ccw = det > 0.0;
    bool front = (ccw == (u_front_ccw != 0));
    if ((u_face_mask & (front ? 1 : 2)) == 0)
        return;
#ifdef FF_TWO_SIDE
    ff_back_facing = !front;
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
        EndPrimitive();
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
