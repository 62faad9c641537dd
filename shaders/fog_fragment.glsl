    // Fog after texturing and the color sum, as ff_fragment_shader.cpp's
    // emit_fog_instructions: the factor (LINEAR one MAD, EXP and EXP2 an
    // exp2), saturated, then color * f + fog * (1 - f) on RGB, in Mesa's
    // operand order; alpha is left alone.
    {
#if FF_FOG == 1
        float ff_fog = ff_in.fogcoord * u_fog_params.x + u_fog_params.y;
#elif FF_FOG == 2
        float ff_fog = exp2(-(ff_in.fogcoord * u_fog_params.z));
#else
        float ff_fog_t = ff_in.fogcoord * u_fog_params.w;
        float ff_fog = exp2(-(ff_fog_t * ff_fog_t));
#endif
        ff_fog = clamp(ff_fog, 0.0, 1.0);
        primary.rgb = u_fog_color.rgb * (1.0 - ff_fog) + primary.rgb * ff_fog;
    }
