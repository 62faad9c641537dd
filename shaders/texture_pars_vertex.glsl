// Texture coordinates (GL 2.1 section 2.11.4): per enabled unit its input
// coordinates (FF_TEXCOORD_INPUTS: only the units whose coordinates are not
// all generated), the texgen planes (u_texgen[8 * unit + j]: the object
// planes S, T, R, Q, then the eye planes, as glTexGen stored them: an eye
// plane already times the inverse modelview of its call) and the texture
// matrices.  FF_TEXTURE_VERTEX is generated per key (texture_program.py).
FF_TEXCOORD_INPUTS
uniform mat4 u_texmat[FF_TEXCOORDS];
uniform vec4 u_texgen[FF_TEXCOORDS * 8];
#ifdef FF_TEXSLOTS
uniform int u_slot_texture[FF_MATRIX_SLOTS];  // each matrix slot's texture slot
#endif
