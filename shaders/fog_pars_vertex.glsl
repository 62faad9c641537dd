// Fog (GL 2.1 section 3.10): where the vertex stage takes the fog coordinate
// from (FF_FOG_SOURCE, ffvertex_prog.c's fog distance modes): 0 the eye
// distance (GL_EYE_RADIAL_NV), 1 the eye z (GL_EYE_PLANE), 2 its absolute
// value (GL_FRAGMENT_DEPTH's default), 3 glFogCoord's attribute.
#if FF_FOG_SOURCE == 3
in float a_fogcoord;
#elif FF_FOG_SOURCE == 0
uniform mat4 u_fog_modelview[FF_MATRIX_SLOTS];
#else
// Each slot's modelview's third row: the eye z is its DP4 with the position.
uniform vec4 u_fog_eye_z[FF_MATRIX_SLOTS];
#endif
