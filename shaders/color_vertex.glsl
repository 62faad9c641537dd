#ifdef FF_LIGHTING
    ff_out.color = ff_clamp_color(ff_front_primary);
    ff_out.secondary = ff_clamp_color(ff_front_secondary);
#ifdef FF_TWO_SIDE
    ff_out.back_color = ff_clamp_color(ff_back_primary);
    ff_out.back_secondary = ff_clamp_color(ff_back_secondary);
#else
    ff_out.back_color = ff_out.color;
    ff_out.back_secondary = ff_out.secondary;
#endif
#else
    // Colors are clamped to [0, 1] before interpolation
    // (GL 2.1 section 2.14.6, GL_CLAMP_VERTEX_COLOR defaults to TRUE).
    ff_out.color = ff_clamp_color(a_color);
    ff_out.secondary = vec4(0.0, 0.0, 0.0, 1.0);
    ff_out.back_color = ff_out.color;
    ff_out.back_secondary = ff_out.secondary;
#endif
