// glBitmap (GL 2.1 section 3.7): one quad per bitmap, in window
// coordinates, covering the pixels [x, x + width) x [y, y + height) with
// texel centers on pixel centers; the vertex carries the raster color and
// the raster z.  What ff_fragment reads comes out as for a point: the
// primary color on both faces, and the raster secondary color where the
// color sum adds it (FF_COLOR_SUM: colorsum.bitmap_defines).
#include <common>
in vec3 a_window;   // window x, y; the raster position's z (a depth in [0, 1])
in vec2 a_texel;    // the bitmap's place in the glyph atlas, in texels
in vec4 a_color;    // the raster color (clamped in the fragment stage, as Mesa does)
#ifdef FF_COLOR_SUM
in vec4 a_secondary;  // the raster secondary color (clamped as rastpos.c leaves it)
#endif
uniform vec2 u_frame;
#ifdef FF_TEXCOORDS
// The raster position's texture coordinates (textured bitmaps).
FF_BITMAP_TEXCOORD_INPUTS
#endif
out FF_VERTEX_BLOCK ff_out;
out vec2 v_texel;

void main() {
    gl_Position = vec4(a_window.xy / u_frame * 2.0 - 1.0, a_window.z * 2.0 - 1.0, 1.0);
    v_texel = a_texel;
    ff_out.color = a_color;
#ifdef FF_COLOR_SUM
    ff_out.secondary = clamp(a_secondary, 0.0, 1.0);
#else
    ff_out.secondary = vec4(0.0, 0.0, 0.0, 1.0);
#endif
    ff_out.back_color = ff_out.color;
    ff_out.back_secondary = ff_out.secondary;
#ifdef FF_TEXCOORDS
    FF_BITMAP_TEXCOORDS
#endif
#ifdef FF_FOG
    // Mesa's bitmap quad (st_cb_bitmap.c's passthrough vertex shader) has no
    // fog coordinate: its fragments are fogged as at distance 0.
    ff_out.fogcoord = 0.0;
#endif
}
