// Fog's values (fog.py): gl_FogParamsOptimizedMESA, formed on the CPU as
// prog_statevars.c forms it (-1/(end-start), end/(end-start),
// density/ln(2), density/sqrt(ln 2)), and the fog color, clamped.
uniform vec4 u_fog_params;
uniform vec4 u_fog_color;
