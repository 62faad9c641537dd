    // Each unit's coordinates: generated (ffvertex_prog.c's texgen), then
    // times its texture matrix.
    FF_TEXTURE_VERTEX
