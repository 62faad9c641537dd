    // Each unit's coordinates: generated (ffvertex_prog.c's texgen), then
    // times its texture matrix.
    FF_TEXTURE_VERTEX
#ifdef FF_TEXSLOTS
    ff_out.tex_slot = u_slot_texture[FF_SLOT];
#endif
