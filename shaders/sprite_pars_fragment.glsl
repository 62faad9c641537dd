// Point sprites (GL 2.1 section 3.4): with GL_COORD_REPLACE on a unit, its
// texture coordinates are (s, t, 0, 1) across the point, s left to right,
// t from GL_POINT_SPRITE_COORD_ORIGIN's corner, as llvmpipe's sprite setup
// makes them (lp_setup_point.c).  FF_TEXCOORD(i) is what the texture
// lookups read (texture_program.py).
uniform int u_sprite_lower_left;  // GL_POINT_SPRITE_COORD_ORIGIN is GL_LOWER_LEFT

vec4 ff_sprite_texcoord(int i) {
    if (((FF_COORD_REPLACE >> i) & 1) == 0)
        return ff_in.texcoord[i];
    // (core GL's gl_PointCoord in this frame has its origin at the lower left:
    // Mesa's FBO orientation, Y_0_BOTTOM, with the default origin)
    float t = u_sprite_lower_left != 0 ? gl_PointCoord.y : 1.0 - gl_PointCoord.y;
    return vec4(gl_PointCoord.x, t, 0.0, 1.0);
}
