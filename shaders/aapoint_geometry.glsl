// Smooth points (GL_POINT_SMOOTH, GL 2.1 section 3.4.2) as Mesa's draw
// module draws them (draw_pipe_aapoint.c): each point becomes a square of
// side glPointSize (clamped by the point parameters; 2 for sizes up to 2)
// around its window
// position, two triangles (v0, v1, v2), (v0, v2, v3), carrying a
// screen-linear coordinate from -1 to +1 across it and k = (1 - 1/r)^2;
// the fragment stage kills what lies outside the unit circle and scales
// alpha by the coverage (aapoint_fragment.glsl).  The corners are placed
// at Mesa's window positions under a zero-translation native viewport
// (rasterization.stipple_viewport), as the stipple's pieces are.
#include <common>
#ifdef FF_CLIP_PLANES
#include <clip_pars>
#endif

layout(points) in;
layout(triangle_strip, max_vertices = 6) out;
#include <window_pars>

in FF_VERTEX_BLOCK ff_in[];
out FF_VERTEX_BLOCK ff_out;
noperspective out vec2 ff_aa_coord;
flat out float ff_aa_k;

uniform vec4 u_stipple_xform;  // the native viewport's (rasterization.stipple_viewport)
uniform float u_aa_radius;     // half the point's size


vec3 ff_centre;
float ff_k;
float ff_radius;

void ff_corner(float sx, float sy) {
    vec4 p = gl_in[0].gl_Position;
    FF_EXACT float x = ff_centre.x + sx * ff_radius;
    FF_EXACT float y = ff_centre.y + sy * ff_radius;
    gl_Position = vec4(ff_c_for_window(x, p.w, u_stipple_xform.x, u_stipple_xform.y),
                       ff_c_for_window(y, p.w, u_stipple_xform.z, u_stipple_xform.w),
                       ff_c_for_window(ff_centre.z, p.w, u_depth_xform.x, u_depth_xform.y),
                       p.w);
    ff_out.color = ff_in[0].color;
    ff_out.secondary = ff_in[0].secondary;
    ff_out.back_color = ff_in[0].back_color;
    ff_out.back_secondary = ff_in[0].back_secondary;
#ifdef FF_PHONG
    for (int k = 0; k < FF_PHONG_VARYINGS; ++k)
        ff_out.phong[k] = ff_in[0].phong[k];
#endif
#ifdef FF_TEXCOORDS
    for (int k = 0; k < FF_TEXCOORDS; ++k)
        ff_out.texcoord[k] = ff_in[0].texcoord[k];
#endif
#ifdef FF_TEXSLOTS
    ff_out.tex_slot = ff_in[0].tex_slot;
#endif
#ifdef FF_FOG
    ff_out.fogcoord = ff_in[0].fogcoord;
#endif
    ff_aa_coord = vec2(sx, sy);
    ff_aa_k = ff_k;
    EmitVertex();
}

void main() {
    vec4 p = gl_in[0].gl_Position;
    // Mesa's clip test of a point, by its position (generate_clipmask)
    FF_EXACT float left = p.x + p.w;
    FF_EXACT float bottom = p.y + p.w;
    FF_EXACT float near = p.z + p.w;
    if (p.x > p.w || 0.0 > left || p.y > p.w || 0.0 > bottom || 0.0 > near || p.z > p.w)
        return;
#ifdef FF_CLIP_PLANES
    // (and by the user planes' bits of the same mask: culled whole)
    if (ff_user_clip_mask(p) != 0)
        return;
#endif
    FF_EXACT float inv_w = 1.0 / p.w;
    FF_EXACT float nz = p.z * inv_w;
    ff_centre = vec3(ff_window(p), ff_fma(nz, u_depth_xform.x, u_depth_xform.y));
#ifdef FF_POINT_ATTENUATION
    ff_radius = 0.5 * gl_in[0].gl_PointSize;  // (a per-vertex size: no minimum radius)
#else
    ff_radius = u_aa_radius;
#endif
    FF_EXACT float k = 1.0 / ff_radius;
    FF_EXACT float k2 = 1.0 - 2.0 * k + k * k;
    ff_k = k2;
    // (window y grows downwards here, as in Mesa's frame: v0 is -r, -r)
    ff_corner(-1.0, -1.0);
    ff_corner(1.0, -1.0);
    ff_corner(1.0, 1.0);
    EndPrimitive();
    ff_corner(-1.0, -1.0);
    ff_corner(1.0, 1.0);
    ff_corner(-1.0, 1.0);
    EndPrimitive();
}
