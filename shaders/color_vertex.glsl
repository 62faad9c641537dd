#ifdef FF_PHONG
    // Lit per fragment (lighting_fragment.glsl): no vertex colors.
    ff_out.color = vec4(0.0);
    ff_out.secondary = vec4(0.0);
    ff_out.back_color = vec4(0.0);
    ff_out.back_secondary = vec4(0.0);
#elif defined(FF_LIGHTS)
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
#ifdef FF_COLOR_CURRENT
    // The current color as Mesa's state tracker clamps it on the CPU
    // (STATE_CURRENT_ATTRIB_MAYBE_VP_CLAMPED, SATURATE): a NaN becomes 0.0.
    ff_out.color = mix(vec4(0.0), clamp(a_color, 0.0, 1.0), greaterThan(a_color, vec4(0.0)));
#else
    ff_out.color = ff_clamp_color(a_color);
#endif
#if defined(FF_COLOR_SUM) && defined(FF_SECONDARY_CURRENT)
    // GL_COLOR_SUM with the current secondary color: clamped as the primary
    // color above (Mesa's fragment program reads it as that constant).
    ff_out.secondary = mix(vec4(0.0), clamp(a_secondary, 0.0, 1.0),
                           greaterThan(a_secondary, vec4(0.0)));
#elif defined(FF_COLOR_SUM)
    // GL_COLOR_SUM: ffvertex_prog.c passes the attribute through, clamped.
    ff_out.secondary = ff_clamp_color(a_secondary);
#else
    ff_out.secondary = vec4(0.0, 0.0, 0.0, 1.0);
#endif
    ff_out.back_color = ff_out.color;
    ff_out.back_secondary = ff_out.secondary;
#endif
