// glDrawPixels' fragments (pixelrect.py): the colour is the image's texel
// (nearest), scaled and biased as GL_*_SCALE / GL_*_BIAS say (Mesa's
// nir_lower_drawpixels does the same multiply-add), then the fragment stage
// every primitive uses (ff_fragment: texturing, the color sum...).
uniform sampler2D u_pixels;
uniform vec4 u_pt_scale;
uniform vec4 u_pt_bias;
in vec2 v_uv;

vec4 ff_draw_pixels_color() {
    vec4 texel = texture(u_pixels, v_uv);
#ifdef FF_PIXEL_SCALE_BIAS
    texel = texel * u_pt_scale + u_pt_bias;
#endif
    return texel;
}
#define FF_DRAW_PIXELS 1
#include <ff_fragment>
