// The current color, as glColor* set it for this vertex.
in vec4 a_color;
out FF_VERTEX_BLOCK ff_out;
