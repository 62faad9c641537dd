    // The alpha test (GL 2.1 section 4.1.4) as llvmpipe does it: the output
    // alpha in the color buffer's 8 bits against the reference's 8 bits
    // (fragment.py); the fragment is discarded unless the function passes.
#ifndef FF_ALPHA_VALUE
#define FF_ALPHA_VALUE frag_color.a
#endif
    if (!FF_ALPHA_PASSES)
        discard;
