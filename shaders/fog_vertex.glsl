    // The fog coordinate as Mesa's build_fog forms it.  Where the lighting
    // has the eye position already (FF_FOG_EYE: a positional light, a local
    // viewer) its z is taken; otherwise one DP4 with the modelview's third row.
#if FF_FOG_SOURCE == 3
    ff_out.fogcoord = abs(a_fogcoord);
#elif FF_FOG_SOURCE == 0
#ifdef FF_FOG_EYE
    vec4 ff_fog_eye = ff_eye;
#else
    vec4 ff_fog_eye = u_fog_modelview[FF_SLOT] * a_position;
#endif
    ff_out.fogcoord = 1.0 / inversesqrt(dot(ff_fog_eye.xyz, ff_fog_eye.xyz));
#else
#ifdef FF_FOG_EYE
    float ff_fog_z = ff_eye.z;
#else
    float ff_fog_z = dot(a_position, u_fog_eye_z[FF_SLOT]);
#endif
#if FF_FOG_SOURCE == 2
    ff_out.fogcoord = abs(ff_fog_z);
#else
    ff_out.fogcoord = ff_fog_z;
#endif
#endif
