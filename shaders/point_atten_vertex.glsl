    {
        float ff_d = abs(dot(a_position, u_point_eye_z[FF_SLOT]));
        float ff_f = ff_fma(ff_d, u_point_atten.z, u_point_atten.y);
        ff_f = ff_fma(ff_d, ff_f, u_point_atten.x);
        FF_EXACT float ff_s = inversesqrt(ff_f) * u_point_clamped.x;
        ff_s = min(max(ff_s, u_point_clamped.y), u_point_clamped.z);
#if defined(FF_POINTS) && !defined(FF_UNFILLED)
        ff_psize = min(max(1.0, ceil(ff_s - 0.5)), 255.0);  // (lp_setup_point's rounding)
#else
        ff_psize = ff_s;
#endif
        gl_PointSize = ff_psize;
    }
