// glDrawPixels(GL_DEPTH_COMPONENT) and glCopyPixels(GL_DEPTH) (pixelrect.py),
// as Mesa's drawpix z program: the depth from the image's texel, the colour
// the raster position's (its fragments skip texturing and the rest), then
// the alpha test on that colour (llvmpipe's depth-stencil-alpha state).
uniform sampler2D u_pixels;
uniform vec4 u_raster_color;
#ifdef FF_ALPHA_TEST
uniform float u_alpha_ref;
#endif
in vec2 v_uv;
out vec4 frag_color;

void main() {
    gl_FragDepth = texture(u_pixels, v_uv).r;
    frag_color = u_raster_color;
#ifdef FF_ALPHA_TEST
#include <alpha_test_fragment>
#endif
}
