// Phong shading through the unfilled pass (unfilled_geometry.glsl): each
// emitted vertex takes the Phong varyings of the corner it comes from, and
// in w of the eye position the side of the polygon (lines and points have
// no facing of their own for the fragment stage to see).
#define FF_PHONG_EMIT(c) \
    ff_out.phong = ff_in[c].phong; \
    ff_out.phong[0].w = ff_back_facing ? 1.0 : 0.0

// A polygon clipped by unfilled_clip.glsl: the clipper interpolates its
// colors, which Phong shading does not use, so they carry the barycentric
// weights of the corners instead, and the clipped vertices' varyings are
// the same weighted sums of the corners' (clip-space linear, as the
// clipper interpolates).
#define FF_PHONG_CLIP_LOAD(i) \
    ff_clip_color[i] = vec4(equal(ivec3(i), ivec3(0, 1, 2)), 0.0)

#define FF_PHONG_EMIT_CLIPPED(j) \
    for (int ff_k = 0; ff_k < FF_PHONG_VARYINGS; ++ff_k) \
        ff_out.phong[ff_k] = ff_clip_color[j].x * ff_in[0].phong[ff_k] \
                           + ff_clip_color[j].y * ff_in[1].phong[ff_k] \
                           + ff_clip_color[j].z * ff_in[2].phong[ff_k]; \
    ff_out.phong[0].w = ff_back_facing ? 1.0 : 0.0
