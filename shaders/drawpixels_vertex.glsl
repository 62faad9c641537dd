// glDrawPixels / glCopyPixels (GL 2.1 sections 3.6.4, 4.3.3), drawn as Mesa's
// state tracker draws them (st_cb_drawpixels.c): one quad over the zoomed
// rectangle in window coordinates at the raster position's z, its texture
// coordinates spanning the image.  What ff_fragment reads comes out as for
// a point: the colour is replaced by the pixel's (drawpixels_fragment.glsl).
#include <common>
in vec3 a_clip;     // clip x, y, z, formed on the CPU in GLfloat as Mesa's draw_textured_quad
in vec2 a_uv;       // the image's texture coordinates, 0 to 1
#ifdef FF_TEXCOORDS
FF_BITMAP_TEXCOORD_INPUTS
#endif
out FF_VERTEX_BLOCK ff_out;
out vec2 v_uv;

void main() {
    gl_Position = vec4(a_clip, 1.0);
    v_uv = a_uv;
    ff_out.color = vec4(0.0, 0.0, 0.0, 1.0);
    ff_out.secondary = vec4(0.0, 0.0, 0.0, 1.0);
    ff_out.back_color = ff_out.color;
    ff_out.back_secondary = ff_out.secondary;
#ifdef FF_TEXCOORDS
    FF_BITMAP_TEXCOORDS
#endif
#ifdef FF_FOG
    // Mesa's pass-through vertex shader writes no fog coordinate: fogged as
    // at distance 0, as bitmaps are.
    ff_out.fogcoord = 0.0;
#endif
}
