// The scissor box's bottom edge for GL 1.x points.  Their squares are drawn
// as sprites (point_pars_vertex.glsl), and llvmpipe's sprites pass one row
// below the scissor box (Mesa's own point sprites do too), where its legacy
// points stop at the box: the fragments of that row are discarded here.
// The frame is drawn upside down, so the box's bottom edge is the frame
// row u_point_scissor_end (its height less the box's y).
uniform float u_point_scissor_end;
