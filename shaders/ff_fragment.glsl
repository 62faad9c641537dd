#include <common>

in FF_VERTEX_BLOCK ff_in;
out vec4 frag_color;

void main() {
    frag_color = ff_in.color;
}
