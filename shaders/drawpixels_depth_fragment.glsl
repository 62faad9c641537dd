// glDrawPixels(GL_DEPTH_COMPONENT) and glCopyPixels(GL_DEPTH) (pixelrect.py),
// as Mesa's drawpix z program: the depth from the image's texel, the colour
// the raster position's (its fragments skip texturing and the rest).
uniform sampler2D u_pixels;
uniform vec4 u_raster_color;
in vec2 v_uv;
out vec4 frag_color;

void main() {
    gl_FragDepth = texture(u_pixels, v_uv).r;
    frag_color = u_raster_color;
}
