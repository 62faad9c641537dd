    int ff_slot = FF_SLOT;
    vec4 ff_eye = u_modelview[ff_slot] * a_position;
    // Without GL_NORMALIZE or GL_RESCALE_NORMAL the transformed normal is
    // used as it is, not unit length: a scaled modelview brightens or darkens.
    vec3 ff_normal = mat3(u_normal[ff_slot]) * a_normal;
#if FF_NORMALS == 2
    ff_normal = normalize(ff_normal);
#elif FF_NORMALS == 1
    ff_normal *= u_normal[ff_slot][3][3];
#endif
