// Eye-space position and normal (GL 2.1 section 2.11.3), per matrix slot.
// u_normal[s] holds the inverse transpose of modelview s in its upper 3x3
// and GL_RESCALE_NORMAL's factor in [3][3].
in vec3 a_normal;
uniform mat4 u_modelview[FF_MATRIX_SLOTS];
uniform mat4 u_normal[FF_MATRIX_SLOTS];
