// User clip planes (GL 2.1 section 2.12) as llvmpipe's draw module uses
// them (see fixedfunc/clip.py): the clip-space planes of the enabled ones
// (FF_CLIP_PLANES, the mask), each a uniform, tested against the clip-space
// position.  Shared by the vertex stage and the unfilled pass's clipper.
#ifndef FF_CLIP_PARS
#define FF_CLIP_PARS 1
#include <window_pars>

uniform vec4 u_clip_plane[8];

// The distance draw_pipe_clip.c's getclipdist takes (dot4 in C: x*a + y*b,
// then + z*c, then + w*d, each product and sum rounded).
float ff_clip_distance(vec4 p, vec4 plane) {
    FF_EXACT float x = p.x * plane.x;
    FF_EXACT float y = p.y * plane.y;
    FF_EXACT float z = p.z * plane.z;
    FF_EXACT float w = p.w * plane.w;
    FF_EXACT float xy = x + y;
    FF_EXACT float xyz = xy + z;
    FF_EXACT float d = xyz + w;
    return d;
}

// The clip mask's sum (draw_llvm.c generate_clipmask): plane.x * x, then a
// fused multiply-add for each of y, z and w.
float ff_clip_mask_sum(vec4 p, vec4 plane) {
    FF_EXACT float s = plane.x * p.x;
    s = ff_fma(plane.y, p.y, s);
    s = ff_fma(plane.z, p.z, s);
    s = ff_fma(plane.w, p.w, s);
    return s;
}

// The clip mask's bits 6 + i: outside where 0 > sum (an unordered compare:
// a NaN is outside).
int ff_user_clip_mask(vec4 p) {
    int m = 0;
    for (int i = 0; i < 8; ++i) {
        if ((FF_CLIP_PLANES & (1 << i)) != 0 && !(ff_clip_mask_sum(p, u_clip_plane[i]) >= 0.0))
            m |= 1 << (6 + i);
    }
    return m;
}
#endif
