// Vertex transformation, GL 2.1 section 2.11: clip = P * M * object.
// One draw can carry several matrix states (a glTranslate between two
// glBegin/glEnd pairs does not end a batch): u_mvp holds projection *
// modelview for each, formed on the CPU, and a_slot says which applies.
// A draw with one matrix state reads slot 0 and needs no a_slot.
in vec4 a_position;
#if defined(FF_INSTANCED)
// An instanced draw of display-list calls: instance i is slot i (one index
// for the whole instance, which llvmpipe keeps scalar, not per vertex).
#define FF_SLOT gl_InstanceID
#elif defined(FF_PALETTE)
in float a_slot;
#define FF_SLOT int(a_slot)
#else
#define FF_SLOT 0
#endif
uniform mat4 u_mvp[FF_MATRIX_SLOTS];
