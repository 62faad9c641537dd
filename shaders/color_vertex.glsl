    // Colors are clamped to [0, 1] before interpolation
    // (GL 2.1 section 2.14.6, GL_CLAMP_VERTEX_COLOR defaults to TRUE).
    ff_out.color = clamp(a_color, 0.0, 1.0);
