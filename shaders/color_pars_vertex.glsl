// The current color, as glColor* set it for this vertex.
in vec4 a_color;
#ifdef FF_COLOR_SUM
// The secondary color, as glSecondaryColor* set it (GL_COLOR_SUM, unlit).
in vec4 a_secondary;
#endif
out FF_VERTEX_BLOCK ff_out;
