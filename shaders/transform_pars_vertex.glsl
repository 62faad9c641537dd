// Vertex transformation, GL 2.1 section 2.11: clip = P * M * object.
// One draw carries several matrix states (a glTranslate between two
// glBegin/glEnd pairs does not end a batch): u_mvp holds projection *
// modelview for each, formed on the CPU, and a_slot says which applies.
in vec4 a_position;
in float a_slot;
uniform mat4 u_mvp[FF_MATRIX_SLOTS];
