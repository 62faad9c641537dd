#include <common>
#ifdef FF_LIGHTS
#include <material_pars>
#include <lighting_pars>
#endif
#ifdef FF_TEXCOORDS
#include <texture_pars_fragment>
#endif
#ifdef FF_FOG
#include <fog_pars_fragment>
#endif
#ifdef FF_POLYGON_STIPPLE
#include <stipple_pars_fragment>
#endif
#ifdef FF_POINT_SCISSOR
#include <point_scissor_pars_fragment>
#endif

#ifdef FF_ALPHA_TEST
uniform float u_alpha_ref;  // (in 8 bits, as llvmpipe compares: fragment.py)
#endif

#ifdef FF_MANUAL_PERSPECTIVE
#ifndef FF_EXACT
#ifdef GL_ARB_gpu_shader5
#define FF_EXACT precise
#else
#define FF_EXACT
#endif
#endif
in FF_VERTEX_BLOCK ff_in_raw;
FFVertexValues ff_in;
// lp_bld_interp's perspective divide: a * (1 / the interpolated 1/w).
void ff_perspective_divide() {
    FF_EXACT float oow = 1.0 / ff_in_raw.rhw;
#if defined(FF_FLAT) || defined(FF_COLOR_CURRENT)
    ff_in.color = ff_in_raw.color;
#else
    FF_EXACT vec4 color = ff_in_raw.color * oow;
    ff_in.color = color;
#endif
#ifdef FF_FLAT
    ff_in.secondary = ff_in_raw.secondary;
    ff_in.back_color = ff_in_raw.back_color;
    ff_in.back_secondary = ff_in_raw.back_secondary;
#else
#ifdef FF_SECONDARY_CURRENT
    ff_in.secondary = ff_in_raw.secondary;  // (flat: colorsum.py)
    ff_in.back_secondary = ff_in_raw.back_secondary;
#else
    ff_in.secondary = ff_in_raw.secondary * oow;
    ff_in.back_secondary = ff_in_raw.back_secondary * oow;
#endif
    ff_in.back_color = ff_in_raw.back_color * oow;
#endif
#ifdef FF_PHONG
    for (int k = 0; k < FF_PHONG_VARYINGS; ++k)
        ff_in.phong[k] = ff_in_raw.phong[k] * oow;
#endif
#ifdef FF_TEXCOORDS
    for (int k = 0; k < FF_TEXCOORDS; ++k)
#ifdef FF_TEXCOORD_FLAT
        ff_in.texcoord[k] = ff_in_raw.texcoord[k];
#else
        ff_in.texcoord[k] = ff_in_raw.texcoord[k] * oow;
#endif
#endif
#ifdef FF_TEXSLOTS
    ff_in.tex_slot = ff_in_raw.tex_slot;
#endif
#ifdef FF_FOG
    ff_in.fogcoord = ff_in_raw.fogcoord * oow;
#endif
}
#else
in FF_VERTEX_BLOCK ff_in;
#endif
out vec4 frag_color;
#ifdef FF_COORD_REPLACE
#include <sprite_pars_fragment>
#endif
#ifdef FF_POINT_SMOOTH
#include <aapoint_pars_fragment>
#endif

void main() {
#ifdef FF_MANUAL_PERSPECTIVE
    ff_perspective_divide();
#endif
#ifdef FF_POLYGON_STIPPLE
#include <stipple_fragment>
#endif
#ifdef FF_POINT_SCISSOR
#include <point_scissor_fragment>
#endif
#ifdef FF_LIGHTS
#include <lighting_fragment>
#else
    vec4 primary = ff_in.color;
    vec4 secondary = ff_in.secondary;
#ifdef FF_TWO_SIDE
    // Each polygon shows the color of the side it faces (glFrontFace decides
    // which is which).  Points and lines count as front facing.
    if (!gl_FrontFacing) {
        primary = ff_in.back_color;
        secondary = ff_in.back_secondary;
    }
#endif
#endif
#ifdef FF_DRAW_PIXELS
    primary = ff_draw_pixels_color();  // glDrawPixels: the pixel's colour (drawpixels_fragment.glsl)
#endif
#ifdef FF_TEXCOORDS
#include <texture_fragment>
#endif
#if defined(FF_SEPARATE_SPECULAR) || defined(FF_COLOR_SUM)
    // The color sum (GL 2.1 section 3.9), after texturing and before fog:
    // the secondary color's RGB is added, its alpha ignored (Mesa's
    // fragment program adds (rgb, 0)); clamped at the end.
    primary.rgb += secondary.rgb;
#endif
#ifdef FF_FOG
#include <fog_fragment>
#endif
    frag_color = clamp(primary, 0.0, 1.0);
#ifdef FF_POINT_SMOOTH
    frag_color.a *= ff_aapoint_coverage();  // (before the alpha test, as Mesa's shader output)
#endif
#ifdef FF_ALPHA_TEST
#include <alpha_test_fragment>
#endif
}
