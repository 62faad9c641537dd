// Smooth points' coverage, as Mesa 22.3's fragment program computes it
// (nir_draw_helpers.c nir_lower_aapoint_fs): d = s^2 + t^2 of the point's
// coordinate; outside the unit circle the fragment is killed; alpha is
// scaled by (1 - d) / (1 - k) where k >= d, by 1 elsewhere.  (The select is
// the reverse of the TGSI version's comment, so the factor is 1 or more:
// Mesa's smooth points are discs with hard edges, and so are these.)
#ifndef FF_EXACT
#ifdef GL_ARB_gpu_shader5
#define FF_EXACT precise
#else
#define FF_EXACT
#endif
#endif
noperspective in vec2 ff_aa_coord;
flat in float ff_aa_k;

float ff_aapoint_coverage() {
    FF_EXACT vec2 sq = ff_aa_coord * ff_aa_coord;
    FF_EXACT float d = sq.x + sq.y;
    if (d > 1.0)
        discard;
    FF_EXACT float m = 1.0 - ff_aa_k;
    FF_EXACT float rm = 1.0 / m;
    FF_EXACT float dd = 1.0 - d;
    FF_EXACT float coverage = dd * rm;
    return ff_aa_k >= d ? coverage : 1.0;
}
