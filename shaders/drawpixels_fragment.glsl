// glDrawPixels' fragments (pixelrect.py): the colour is the image's texel
// (nearest), scaled and biased as GL_*_SCALE / GL_*_BIAS say (Mesa's
// nir_lower_drawpixels does the same multiply-add), then the fragment stage
// every primitive uses (ff_fragment: texturing, the color sum...).
uniform sampler2D u_pixels;
uniform vec4 u_pt_scale;
uniform vec4 u_pt_bias;
#ifdef FF_PIXEL_MAPS
uniform sampler2D u_pixelmap;  // GL_MAP_COLOR's maps, as st_atom_pixeltransfer.c packs them
#endif
#if defined(FF_PIXEL_MAP_TEX0_2D)
uniform sampler2D u_pixelmap_tex0;  // sampler 0's texture, sampled nearest and clamped
#elif defined(FF_PIXEL_MAP_TEX0_1D)
uniform sampler1D u_pixelmap_tex0;
#endif
in vec2 v_uv;

vec4 ff_draw_pixels_color() {
    vec4 texel = texture(u_pixels, v_uv);
#ifdef FF_PIXEL_SCALE_BIAS
    texel = texel * u_pt_scale + u_pt_bias;
#endif
#ifdef FF_PIXEL_MAPS
    // nir_lower_drawpixels: two lookups, (R, G) then (B, A), keeping the
    // first two channels of each.  Its second lookup names no texture, so
    // it reads texture slot 0 with the map's sampler: the image itself
    // without texturing (Mesa 22.3's B and A come from the image's R and G
    // at (B, A)), else the texture of the fixed-function program's sampler
    // 0, the highest enabled unit's (pixelrect._sampler0_unit).
    vec4 xy = texture(u_pixelmap, texel.rg);
#if defined(FF_PIXEL_MAP_TEX0_2D)
    vec4 zw = texture(u_pixelmap_tex0, texel.ba);
#elif defined(FF_PIXEL_MAP_TEX0_1D)
    vec4 zw = texture(u_pixelmap_tex0, texel.b);  // (a 1D view reads s only)
#else
    vec4 zw = texture(u_pixels, texel.ba);
#endif
    texel = vec4(xy.xy, zw.xy);
#endif
    return texel;
}
#define FF_DRAW_PIXELS 1
#include <ff_fragment>
