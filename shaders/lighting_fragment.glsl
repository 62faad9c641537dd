    // Phong shading (GL_WIN_phong_shading): the lighting equation of
    // lighting_pars.glsl per fragment, on the interpolated eye position,
    // normal, color and per-vertex material (phong_vertex.glsl).
    //
    // The interpolated normal is renormalized to the interpolated length of
    // the vertices' normals: unit length under GL_NORMALIZE, and as scaled
    // as Mesa's per-vertex normals are under GL_RESCALE_NORMAL or neither
    // (a surface of equal-length normals lights as Gouraud shading would at
    // its vertices).
    vec3 ff_n = ff_in.phong[1].xyz;
    float ff_n_length = length(ff_n);
    if (ff_n_length > 0.0)
        ff_n *= ff_in.phong[1].w / ff_n_length;
#include <lighting_materials>
    ff_lighting(ff_in.phong[0].xyz, ff_n, ff_front, ff_back);
    // Clamped as the vertex colors of Gouraud shading are (color_vertex.glsl).
    vec4 primary = ff_clamp_color(ff_front_primary);
    vec4 secondary = ff_clamp_color(ff_front_secondary);
#ifdef FF_TWO_SIDE
    // The side this fragment shows: gl_FrontFacing for polygons drawn
    // filled; for their outlines and corners (lines and points have no
    // facing) the polygon's, as the unfilled pass's geometry stage found it.
#ifdef FF_UNFILLED
    bool ff_back_facing = ff_in.phong[0].w > 0.5;
#else
    bool ff_back_facing = !gl_FrontFacing;
#endif
    if (ff_back_facing) {
        primary = ff_clamp_color(ff_back_primary);
        secondary = ff_clamp_color(ff_back_secondary);
    }
#endif
