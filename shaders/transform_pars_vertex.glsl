// Vertex transformation, GL 2.1 section 2.11: clip = P * M * object.
// u_mvp is projection * modelview, formed once per change on the CPU.
in vec4 a_position;
uniform mat4 u_mvp;
