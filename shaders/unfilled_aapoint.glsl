// GL_POINT_SMOOTH on glPolygonMode(GL_POINT) polygons: Mesa's unfilled
// stage hands its points to the aapoint stage (draw_pipe_validate.c), which
// draws each as aapoint_geometry.glsl does: a square of side 2r around the
// point's window position, two triangles carrying the coverage coordinate.
// The unfilled pass sets a point's outputs as for any point, then
// ff_aapoint emits the square from them; each invocation draws the points
// numbered [2 * id, 2 * id + 2) of the triangle.
layout(invocations = 8) in;
noperspective out vec2 ff_aa_coord;
flat out float ff_aa_k;
uniform vec4 u_stipple_xform;  // the native viewport's (rasterization.stipple_viewport)
uniform float u_aa_radius;     // half the point's size

vec4 ff_ap_color, ff_ap_secondary;
#ifdef FF_PHONG
vec4 ff_ap_phong[FF_PHONG_VARYINGS];
#endif
#ifdef FF_TEXCOORDS
vec4 ff_ap_tex[FF_TEXCOORDS];
#endif
#ifdef FF_TEXSLOTS
int ff_ap_slot;
#endif
#ifdef FF_FOG
float ff_ap_fog;
#endif
int ff_ap_count = 0;


void ff_ap_corner(vec3 centre, float w, float radius, float k2, float sx, float sy) {
    FF_EXACT float x = centre.x + sx * radius;
    FF_EXACT float y = centre.y + sy * radius;
    gl_Position = vec4(ff_c_for_window(x, w, u_stipple_xform.x, u_stipple_xform.y),
                       ff_c_for_window(y, w, u_stipple_xform.z, u_stipple_xform.w),
                       ff_c_for_window(centre.z, w, u_depth_xform.x, u_depth_xform.y), w);
    ff_out.color = ff_ap_color;
    ff_out.secondary = ff_ap_secondary;
    ff_out.back_color = ff_ap_color;
    ff_out.back_secondary = ff_ap_secondary;
#ifdef FF_PHONG
    for (int k = 0; k < FF_PHONG_VARYINGS; ++k)
        ff_out.phong[k] = ff_ap_phong[k];
#endif
#ifdef FF_TEXCOORDS
    for (int k = 0; k < FF_TEXCOORDS; ++k)
        ff_out.texcoord[k] = ff_ap_tex[k];
#endif
#ifdef FF_TEXSLOTS
    ff_out.tex_slot = ff_ap_slot;
#endif
#ifdef FF_FOG
    ff_out.fogcoord = ff_ap_fog;
#endif
    ff_aa_coord = vec2(sx, sy);
    ff_aa_k = k2;
    EmitVertex();
}

// The point at window ``centre`` (x, y, z), clip w ``w``, of size ``size``
// (per vertex under attenuation), with the outputs ff_out now holds.
void ff_aapoint(vec3 centre, float w, float size) {
    int n = ff_ap_count++;
    if (n / 2 != gl_InvocationID)
        return;
    ff_ap_color = ff_out.color;
    ff_ap_secondary = ff_out.secondary;
#ifdef FF_PHONG
    for (int k = 0; k < FF_PHONG_VARYINGS; ++k)
        ff_ap_phong[k] = ff_out.phong[k];
#endif
#ifdef FF_TEXCOORDS
    for (int k = 0; k < FF_TEXCOORDS; ++k)
        ff_ap_tex[k] = ff_out.texcoord[k];
#endif
#ifdef FF_TEXSLOTS
    ff_ap_slot = ff_out.tex_slot;
#endif
#ifdef FF_FOG
    ff_ap_fog = ff_out.fogcoord;
#endif
#ifdef FF_UNFILLED_ATTEN
    float radius = 0.5 * size;  // (a per-vertex size: no minimum radius)
#else
    float radius = u_aa_radius;
#endif
    FF_EXACT float k = 1.0 / radius;
    FF_EXACT float k2 = 1.0 - 2.0 * k + k * k;
    // (window y grows downwards here, as in Mesa's frame: v0 is -r, -r)
    ff_ap_corner(centre, w, radius, k2, -1.0, -1.0);
    ff_ap_corner(centre, w, radius, k2, 1.0, -1.0);
    ff_ap_corner(centre, w, radius, k2, 1.0, 1.0);
    EndPrimitive();
    ff_ap_corner(centre, w, radius, k2, -1.0, -1.0);
    ff_ap_corner(centre, w, radius, k2, 1.0, 1.0);
    ff_ap_corner(centre, w, radius, k2, -1.0, 1.0);
    EndPrimitive();
}
