// glDrawPixels(GL_STENCIL_INDEX) and glCopyPixels(GL_STENCIL) (pixelrect.py):
// core GL cannot export a stencil value from a shader, so the values go in
// one pass per bit: each pass keeps the fragments whose index has bit
// u_bit set (u_bit 0: every fragment, for the pass that clears them), and
// the stencil test, ALWAYS with REPLACE under a write mask of that bit,
// writes it -- what Mesa's drawpix stencil program writes in one pass.
uniform sampler2D u_pixels;   // the indices, as R8 (index / 255)
uniform int u_bit;
in vec2 v_uv;
out vec4 frag_color;

void main() {
    int index = int(texture(u_pixels, v_uv).r * 255.0 + 0.5);
    if (u_bit != 0 && (index & u_bit) == 0)
        discard;
    frag_color = vec4(0.0);
}
