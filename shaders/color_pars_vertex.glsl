// The current color, as glColor* set it for this vertex.
in vec4 a_color;
out FF_VERTEX_BLOCK ff_out;

// GL_CLAMP_VERTEX_COLOR's clamp to [0, 1] as Mesa's llvmpipe does it: a NaN
// component becomes 1.0 (GLSL's clamp() on llvmpipe makes it 0.0).  A NaN
// color comes from the lighting equation, e.g. an overflowing specular
// power (+inf) times a zero specular product, or from glColor itself.
vec4 ff_clamp_color(vec4 c) {
    return mix(clamp(c, 0.0, 1.0), vec4(1.0), isnan(c));
}
