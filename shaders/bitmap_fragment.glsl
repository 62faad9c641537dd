// glBitmap's fragments: a bit that is 0 makes no fragment; a bit that is 1
// goes through the fragment stage every primitive uses (ff_fragment), so
// what it gains (texturing, fog...) applies to bitmaps too.
uniform sampler2D u_bitmap;
in vec2 v_texel;
#define main ff_fragment_main
#include <ff_fragment>
#undef main

void main() {
    if (texelFetch(u_bitmap, ivec2(floor(v_texel)), 0).r < 0.5)
        discard;
    ff_fragment_main();
}
