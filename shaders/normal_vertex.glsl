    int ff_slot = FF_SLOT;
    vec4 ff_eye = u_modelview[ff_slot] * a_position;
    // Without GL_NORMALIZE or GL_RESCALE_NORMAL the transformed normal is
    // used as it is, not unit length: a scaled modelview brightens or darkens.
#ifdef FF_OBJECT_SPACE
    // Mesa lights in object space here when the slot's modelview is
    // length-preserving (lighting_pars.glsl): the normal as given, with no
    // rescaling (its factor would be 1).
    ff_object_space = u_normal[ff_slot][3][0] != 0.0;
    vec3 ff_normal = ff_object_space ? a_normal : ff_eye_normal(u_normal[ff_slot], a_normal);
    if (ff_object_space) {
        ff_object_inverse = transpose(mat3(u_normal[ff_slot]));
        ff_object_eye_z = vec3(u_modelview[ff_slot][0][2], u_modelview[ff_slot][1][2],
                               u_modelview[ff_slot][2][2]);
    }
#else
    vec3 ff_normal = ff_eye_normal(u_normal[ff_slot], a_normal);
#endif
#if FF_NORMALS == 2
    ff_normal = normalize(ff_normal);
#elif FF_NORMALS == 1
#ifdef FF_OBJECT_SPACE
    if (!ff_object_space)
#endif
    ff_normal *= u_normal[ff_slot][3][3];
#endif
