    // Phong shading (GL_WIN_phong_shading): what the fragment stage lights
    // with, interpolated across the primitive (lighting_fragment.glsl).
    // The normal is transformed, and normalized or rescaled, per vertex as
    // for Gouraud shading (normal_vertex.glsl); its length rides in w so
    // that the fragment stage can give the interpolated normal that length
    // again.  The eye position's w is the facing the unfilled pass's
    // geometry stage decides (phong_pars_geometry.glsl), 0 otherwise.
    ff_out.phong[0] = vec4(ff_eye.xyz, 0.0);
    ff_out.phong[1] = vec4(ff_normal, length(ff_normal));
    ff_out.phong[2] = a_color;  // GL_COLOR_MATERIAL's color, as given
    FF_PHONG_MATERIALS          // glMaterial between glBegin and glEnd
