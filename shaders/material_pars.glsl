// Material properties held in uniforms (glMaterial outside glBegin/glEnd),
// for whichever stage evaluates the lighting equation.
uniform vec4 u_mat_emission[2];
uniform vec4 u_mat_ambient[2];
uniform vec4 u_mat_diffuse[2];
uniform vec4 u_mat_specular[2];
uniform vec2 u_mat_shininess;
