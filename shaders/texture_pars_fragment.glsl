// Texture application (GL 2.1 sections 3.8.13-3.8.15): the samplers of the
// enabled units (bound to the unit of their number) and their environment
// colors (GL_TEXTURE_ENV_COLOR, clamped by glTexEnv).  FF_TEXENV, generated
// per key (texture_program.py), looks the textures up and combines them as
// Mesa's fixed-function fragment shader does.
#ifndef FF_TEXCOORD
#define FF_TEXCOORD(i) ff_in.texcoord[i]  // (a point sprite's replaces it: sprite_pars_fragment)
#endif
FF_TEXTURE_SAMPLERS
uniform vec4 u_env_color[FF_TEXCOORDS];
FF_TEXTURE_HELPERS
