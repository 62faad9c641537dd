// Material properties: uniforms, the current color (GL_COLOR_MATERIAL), or
// per-vertex attributes when glMaterial was called between glBegin and glEnd.
// The generated FF_<FACE>_<PROPERTY> defines say which, property by property.
#include <material_pars>
#ifdef FF_VERTEX_MATERIAL
in vec4 a_mat0; in vec4 a_mat1; in vec4 a_mat2; in vec4 a_mat3; in vec4 a_mat4;
in vec4 a_mat5; in vec4 a_mat6; in vec4 a_mat7; in vec4 a_mat8; in vec4 a_mat9;
#endif
