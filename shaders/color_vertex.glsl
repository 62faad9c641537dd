#ifdef FF_LIGHTING
    ff_out.color = clamp(ff_front_primary, 0.0, 1.0);
    ff_out.secondary = clamp(ff_front_secondary, 0.0, 1.0);
#ifdef FF_TWO_SIDE
    ff_out.back_color = clamp(ff_back_primary, 0.0, 1.0);
    ff_out.back_secondary = clamp(ff_back_secondary, 0.0, 1.0);
#else
    ff_out.back_color = ff_out.color;
    ff_out.back_secondary = ff_out.secondary;
#endif
#else
    // Colors are clamped to [0, 1] before interpolation
    // (GL 2.1 section 2.14.6, GL_CLAMP_VERTEX_COLOR defaults to TRUE).
    ff_out.color = clamp(a_color, 0.0, 1.0);
    ff_out.secondary = vec4(0.0, 0.0, 0.0, 1.0);
    ff_out.back_color = ff_out.color;
    ff_out.back_secondary = ff_out.secondary;
#endif
