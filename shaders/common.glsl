// Shared declarations for every stage.
//
// FF_INTERP is `flat` under glShadeModel(GL_FLAT) and empty otherwise.
// Provoking vertices come out right because primitives.py orders every
// decomposed primitive so the GL 2.1 provoking vertex is emitted last.
#ifdef FF_FLAT
#define FF_INTERP flat
#elif defined(FF_MANUAL_PERSPECTIVE)
#define FF_INTERP noperspective
#else
#define FF_INTERP
#endif
// FF_MANUAL_PERSPECTIVE (the line stipple's pieces, stipple_geometry.glsl):
// the geometry stage emits each interpolated value times the 1/w Mesa's
// piece has (FF_SMOOTH_VALUES), and that 1/w (rhw), under a w of 1; the
// fragment stage divides (ff_perspective_divide), as llvmpipe's
// perspective_coef and lp_bld_interp do: a core w whose reciprocal is
// that 1/w does not always exist.
#ifdef FF_MANUAL_PERSPECTIVE
#define FF_SMOOTH noperspective
#define FF_RHW_BLOCK noperspective float rhw;
#else
#define FF_SMOOTH
#define FF_RHW_BLOCK
#endif

// FF_COLOR_INTERP is the primary color's: `flat` also when the color is the
// current color (FF_COLOR_CURRENT, see program.make_key).  Mesa's
// fixed-function fragment program then reads it as a constant, with no
// interpolation; every vertex carries the same color, so the flat value is
// that constant, where a perspective-correct interpolation of it could be
// off by an ulp (0.5 is 127 or 128 then).
#if defined(FF_FLAT) || defined(FF_COLOR_CURRENT)
#define FF_COLOR_INTERP flat
#else
#define FF_COLOR_INTERP FF_SMOOTH
#endif

// Under Phong shading (FF_PHONG) a vertex carries what the fragment stage
// lights with instead (phong_vertex.glsl): FF_PHONG_VARYINGS vec4s,
// interpolated across the primitive.
#ifdef FF_PHONG
#define FF_PHONG_BLOCK FF_SMOOTH vec4 phong[FF_PHONG_VARYINGS];
#else
#define FF_PHONG_BLOCK
#endif

// What one vertex carries from stage to stage (matched by block name): the
// primary and secondary colors of the front face and of the back face
// (GL 2.1 section 2.14.1; the back ones only matter with two-sided lighting,
// the secondary ones only with GL_SEPARATE_SPECULAR_COLOR or GL_COLOR_SUM).
// Texture coordinates (FF_TEXCOORDS units) are interpolated whatever the
// shade model, unless they are all the current value (FF_TEXCOORD_FLAT, see
// renderer._texcoords_constant): the same at every vertex then, and Mesa
// reads them as a constant.
#if defined(FF_TEXCOORD_FLAT)
#define FF_TEXCOORD_BLOCK flat vec4 texcoord[FF_TEXCOORDS];
#elif defined(FF_TEXCOORDS)
#define FF_TEXCOORD_BLOCK FF_SMOOTH vec4 texcoord[FF_TEXCOORDS];
#else
#define FF_TEXCOORD_BLOCK
#endif
// The texture slot of a batch drawn across glBindTexture calls (renderer.
// texture_rebound): which of unit 0's textures the primitive samples.
#ifdef FF_TEXSLOTS
#define FF_TEXSLOT_BLOCK flat int tex_slot;
#else
#define FF_TEXSLOT_BLOCK
#endif
// The fog coordinate (fog_vertex.glsl): interpolated whatever the shade model.
#ifdef FF_FOG
#define FF_FOG_BLOCK FF_SMOOTH float fogcoord;
#else
#define FF_FOG_BLOCK
#endif
// The secondary color's (colorsum.py): `flat` also when GL_COLOR_SUM reads
// the current secondary color, a constant in Mesa, as the primary color's.
#if defined(FF_FLAT) || defined(FF_SECONDARY_CURRENT)
#define FF_SECONDARY_INTERP flat
#else
#define FF_SECONDARY_INTERP FF_INTERP
#endif
#define FF_VERTEX_BLOCK FFVertex { \
    FF_COLOR_INTERP vec4 color; FF_SECONDARY_INTERP vec4 secondary; \
    FF_INTERP vec4 back_color; FF_SECONDARY_INTERP vec4 back_secondary; FF_PHONG_BLOCK \
    FF_TEXCOORD_BLOCK FF_TEXSLOT_BLOCK FF_FOG_BLOCK FF_RHW_BLOCK }

#ifdef FF_MANUAL_PERSPECTIVE
// What the fragment stage reads as ff_in: the block's values divided.
struct FFVertexValues {
    vec4 color; vec4 secondary; vec4 back_color; vec4 back_secondary;
#ifdef FF_PHONG
    vec4 phong[FF_PHONG_VARYINGS];
#endif
#ifdef FF_TEXCOORDS
    vec4 texcoord[FF_TEXCOORDS];
#endif
#ifdef FF_TEXSLOTS
    int tex_slot;
#endif
#ifdef FF_FOG
    float fogcoord;
#endif
};
#endif

// The unfilled pass's geometry stage hands the Phong varyings on
// (phong_pars_geometry.glsl); these hooks are empty otherwise.
#if defined(FF_PHONG) && defined(FF_UNFILLED)
#include <phong_pars_geometry>
#else
#define FF_PHONG_EMIT(c)
#define FF_PHONG_CLIP_LOAD(i)
#define FF_PHONG_EMIT_CLIPPED(j)
#endif
// A user program's varyings through the same pass (glsl.py defines these
// hooks with FF_USER_VARYINGS: each emitted vertex takes its corner's, and
// the clipper interpolates them as it does the colors).
#ifndef FF_USER_VARYINGS
#define FF_USER_EMIT(i)
#define FF_USER_CLIP_LOAD(i)
#define FF_USER_CLIP_INTERP(dst, t, from, to)
#define FF_USER_CLIP_COPY(dst, from)
#define FF_USER_EMIT_CLIPPED(j)
#endif

// GL_CLAMP_VERTEX_COLOR's clamp to [0, 1] as Mesa's llvmpipe does it: a NaN
// component becomes 1.0 (GLSL's clamp() on llvmpipe makes it 0.0).  A NaN
// color comes from the lighting equation, e.g. an overflowing specular
// power (+inf) times a zero specular product, or from glColor itself.
// Phong shading clamps its per-fragment colors the same way.
// max(min(c, 1), 0) is that clamp on llvmpipe (its min() returns the other
// operand for a NaN), in 8 operations where picking out the NaNs takes 16;
// `precise` keeps the compiler from folding it into a saturate, which makes
// a NaN 0.0.  FF_PRECISE is `precise` where the stage enables
// GL_ARB_gpu_shader5 (program.compose; a user's shader may not).
#ifdef FF_PRECISE
vec4 ff_clamp_color(vec4 c) {
    FF_PRECISE vec4 clamped = max(min(c, 1.0), 0.0);
    return clamped;
}
#else
vec4 ff_clamp_color(vec4 c) {
    return mix(clamp(c, 0.0, 1.0), vec4(1.0), isnan(c));
}
#endif
