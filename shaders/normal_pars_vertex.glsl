// Eye-space position and normal (GL 2.1 section 2.11.3), per matrix slot.
// u_normal[s] holds the inverse transpose of modelview s in its upper 3x3
// and GL_RESCALE_NORMAL's factor in [3][3].
in vec3 a_normal;
uniform mat4 u_modelview[FF_MATRIX_SLOTS];
uniform mat4 u_normal[FF_MATRIX_SLOTS];

// The eye-space normal, inv^T n, as Mesa's vertex program forms it: three
// dot products with the rows of inv^T (ffvertex_prog.c
// emit_matrix_transform_vec3), which llvmpipe rounds differently from a
// matrix-times-vector's multiply-adds.
vec3 ff_eye_normal(mat4 normal_matrix, vec3 n) {
    mat3 inv = transpose(mat3(normal_matrix));  // columns: the rows of inv^T
    return vec3(dot(n, inv[0]), dot(n, inv[1]), dot(n, inv[2]));
}
