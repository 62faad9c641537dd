// User clip planes in the vertex stage (clip_pars.glsl).  A point the clip
// mask puts outside a plane is culled whole (draw_pipe_clip.c
// clip_point_guard_xy); lines and filled polygons give the core clipper
// their distances (FF_CLIP_DISTANCES: gl_ClipDistance[i] for each enabled
// plane i, whose GL_CLIP_DISTANCEi the renderer enables).  The unfilled
// pass clips in its geometry stage (unfilled_clip.glsl).
#if defined(FF_POINTS) && !defined(FF_UNFILLED)
    if (ff_user_clip_mask(gl_Position) != 0)
        gl_Position = vec4(0.0, 0.0, 0.0, -1.0);
#elif defined(FF_CLIP_DISTANCES)
    FF_CLIP_DISTANCES
#endif
