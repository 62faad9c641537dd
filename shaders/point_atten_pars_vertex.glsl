// Point size attenuation (GL_POINT_DISTANCE_ATTENUATION, GL 2.1 section
// 3.4) as Mesa's fixed-function vertex program computes it
// (ffvertex_prog.c build_atten_pointsize): d = |eye z| (one DP4 with the
// modelview's third row), size * rsq(a + d * (b + d * c)) (two MADs, fused
// as llvmpipe fuses them), clamped to [max(min, 1), min(max, 255)]
// (STATE_POINT_SIZE_CLAMPED).  A legacy point then rounds that size as
// llvmpipe rounds a per-vertex one; a sprite keeps it.  Mesa has no fade
// (GL_POINT_FADE_THRESHOLD_SIZE changes nothing there).
#include <window_pars>
uniform vec4 u_point_eye_z[FF_MATRIX_SLOTS];  // each slot's modelview's third row
uniform vec4 u_point_atten;                   // a, b, c of the attenuation
uniform vec3 u_point_clamped;                 // size, min, max (STATE_POINT_SIZE_CLAMPED)
float ff_psize;
#define FF_POINT_SIZE ff_psize
