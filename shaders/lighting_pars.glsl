// The lighting equation, GL 2.1 section 2.14.1 (equation 2.5), evaluated the
// way Mesa's fixed-function program generator (ffvertex_prog.c) does, so
// that results match it to the last bit where the arithmetic is the same.
// Written for any stage: the vertex stage calls it for flat and Gouraud
// shading (lighting_vertex.glsl), the fragment stage for Phong shading
// (lighting_fragment.glsl); the lighting defines go to that stage only
// (program.stage_defines).
//
// ff_lighting loops over the lights as Mesa's build_lighting does; the
// generated FF_LIGHTS* defines are bit masks (bit i: GL_LIGHTi) of the
// enabled lights and of those that are directional, spots and attenuated,
// so with the loop's constant bounds the compiler unrolls it into only the
// code each enabled light needs.

struct FFMaterial {
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
};

uniform vec4 u_scene_ambient;             // GL_LIGHT_MODEL_AMBIENT
uniform vec4 u_light_ambient[8];
uniform vec4 u_light_diffuse[8];
uniform vec4 u_light_specular[8];
uniform vec4 u_light_position[8];         // eye space; xyz unit length when w == 0
uniform vec4 u_light_half[8];             // directional lights: normalize(VP + (0,0,1))
uniform vec4 u_light_spot[8];             // unit eye-space spot direction, cos(cutoff)
uniform vec4 u_light_attenuation[8];      // constant, linear, quadratic, spot exponent

#ifdef FF_OBJECT_SPACE
// Mesa's lighting in object space (ffvertex_prog.c without need_eye_coords,
// light.c compute_light_positions): with directional lights only, no spot,
// no local viewer and no separate specular, and a length-preserving
// modelview, Mesa leaves the normal untransformed and brings the lights to
// object space instead, on the CPU, in GLfloat: the direction is the
// inverse modelview times the eye-space position (TRANSFORM_POINT),
// normalized (NORMALIZE_3FV), the half vector normalize(that + the eye's
// z axis in object space).  The same products and sums, in C's order,
// here: they round alike (no fused multiply-adds on llvmpipe).
bool ff_object_space;                     // this vertex's slot lights in object space
mat3 ff_object_inverse;                   // the upper 3x3 of the inverse modelview
vec3 ff_object_eye_z;                     // TRANSFORM_NORMAL((0, 0, 1), modelview)
#ifdef FF_OBJECT_LIGHTS
// One matrix slot: the renderer computes what the per-vertex functions
// below would, once a draw (uniforms.object_lights): the same values.
uniform vec4 u_light_object[16];          // directions 0-7, half vectors 8-15
#define ff_light_direction(i) u_light_object[i].xyz
#define ff_light_half(i) u_light_object[8 + (i)].xyz
#else
uniform vec4 u_light_eye[8];              // eye-space positions as glLight stored them

vec3 ff_normalize3fv(vec3 v) {
    float len = v.x * v.x + v.y * v.y + v.z * v.z;
    if (len != 0.0)
        v *= 1.0 / sqrt(len);
    return v;
}

vec3 ff_light_direction(int i) {
    if (!ff_object_space)
        return u_light_position[i].xyz;
    return ff_normalize3fv(ff_object_inverse * u_light_eye[i].xyz);
}

vec3 ff_light_half(int i) {
    if (!ff_object_space)
        return u_light_half[i].xyz;
    return ff_normalize3fv(ff_light_direction(i) + ff_object_eye_z);
}
#endif
#else
#define ff_light_direction(i) u_light_position[i].xyz
#define ff_light_half(i) u_light_half[i].xyz
#endif

vec4 ff_front_primary;
vec4 ff_front_secondary;
vec4 ff_back_primary;
vec4 ff_back_secondary;

// Mesa's LIT: (1, max(n.l, 0), n.l > 0 ? max(n.h, 0)^clamp(s, -128, 128) : 0),
// the exponent clamped by the caller where it can be out of that range (a
// material's shininess is in [0, 128]: glMaterial refuses others).
vec3 ff_lit(float n_dot_l, float n_dot_h, float exponent) {
    float specular = n_dot_l > 0.0 ? pow(max(n_dot_h, 0.0), exponent) : 0.0;
    return vec3(1.0, max(n_dot_l, 0.0), specular);
}

// The light's color times the material's, per face and term (ambient,
// diffuse, specular), as Mesa's STATE_LIGHTPROD: formed once on the CPU
// (uniforms.light_products, the same GLfloat product) where the material
// property is a uniform (FF_PRODUCTS, program.defines), else here.
uniform vec4 u_light_product[48];         // (face * 3 + term) * 8 + light
const bool ff_products[6] = bool[6](FF_PRODUCTS);

vec3 ff_product(int face, int term, int i, vec3 light, vec3 material) {
    return ff_products[face * 3 + term] ? u_light_product[(face * 3 + term) * 8 + i].rgb
                                        : light * material;
}

#ifdef FF_SHININESS_ZERO
// No specular exponent: Mesa skips the half vector.  Attenuated lights
// still go through LIT, with n.l standing in for n.h and the exponent.
vec3 ff_half(int i, bool directional, vec3 VP, vec3 eye) {
    return vec3(0.0);
}

vec3 ff_face_lit(float n_dot_l, float n_dot_h, bool has_att, FFMaterial m) {
    if (has_att)
        return ff_lit(n_dot_l, n_dot_l, clamp(n_dot_l, -128.0, 128.0));
    return vec3(1.0, max(n_dot_l, 0.0), n_dot_l > 0.0 ? 1.0 : 0.0);
}
#else
// The half vector: towards the eye at the vertex with a local viewer, else
// towards +z (the directional lights' formed on the CPU).
vec3 ff_half(int i, bool directional, vec3 VP, vec3 eye) {
#ifdef FF_LOCAL_VIEWER
    return normalize(VP - normalize(eye));
#else
    return directional ? ff_light_half(i) : normalize(VP + vec3(0.0, 0.0, 1.0));
#endif
}

vec3 ff_face_lit(float n_dot_l, float n_dot_h, bool has_att, FFMaterial m) {
    return ff_lit(n_dot_l, n_dot_h, m.shininess);
}
#endif

// One face's terms of one light, summed into its colors in Mesa's order,
// one rounding per operation (llvmpipe fuses no multiply-add): the ambient
// term into the primary color, then the diffuse term, then the specular
// term into the secondary color (GL_SEPARATE_SPECULAR_COLOR) or the primary.
void ff_face(int face, FFMaterial m, int i, float n_dot_l, float n_dot_h, bool has_att,
             float att, inout vec4 primary, inout vec4 secondary) {
    vec3 lit = ff_face_lit(n_dot_l, n_dot_h, has_att, m);
    vec3 ambient = ff_product(face, 0, i, u_light_ambient[i].rgb, m.ambient.rgb);
    if (has_att) {
        lit *= att;
        primary.rgb = lit.x * ambient + primary.rgb;
    } else {
        primary.rgb = ambient + primary.rgb;
    }
    primary.rgb = lit.y * ff_product(face, 1, i, u_light_diffuse[i].rgb, m.diffuse.rgb)
                  + primary.rgb;
    vec3 specular = lit.z * ff_product(face, 2, i, u_light_specular[i].rgb, m.specular.rgb);
#ifdef FF_SEPARATE_SPECULAR
    secondary.rgb += specular;
#else
    primary.rgb += specular;
#endif
}

// Whether bit i of a light mask is set.
#define FF_LIGHT_BIT(mask, i) ((((mask) >> (i)) & 1) != 0)

void ff_light(int i, vec3 eye, vec3 n, FFMaterial front, FFMaterial back) {
    bool directional = FF_LIGHT_BIT(FF_LIGHTS_DIRECTIONAL, i);
    bool spot = FF_LIGHT_BIT(FF_LIGHTS_SPOT, i);
    bool attenuated = FF_LIGHT_BIT(FF_LIGHTS_ATTENUATED, i);
    vec3 VP;
    float dist_rsq = 0.0;
    if (directional) {
        VP = ff_light_direction(i);
    } else {
        VP = u_light_position[i].xyz - eye;
        dist_rsq = inversesqrt(dot(VP, VP));
        VP *= dist_rsq;
    }
    // Spot and distance attenuation (Mesa: calculate_light_attenuation).
    bool has_att = spot || (attenuated && !directional);
    float att = 1.0;
    if (spot) {
        float d = dot(-VP, u_light_spot[i].xyz);
        att = (u_light_spot[i].w < d ? 1.0 : 0.0) * pow(abs(d), u_light_attenuation[i].w);
    }
    if (attenuated && !directional) {
        float dist = 1.0 / dist_rsq;
        float k = dot(u_light_attenuation[i].xyz, vec3(dist_rsq * dist, dist, dist * dist));
        att = spot ? att * (1.0 / k) : 1.0 / k;
    }
    vec3 h = ff_half(i, directional, VP, eye);
    float n_dot_l = dot(n, VP);
    float n_dot_h = dot(n, h);
    ff_face(0, front, i, n_dot_l, n_dot_h, has_att, att, ff_front_primary, ff_front_secondary);
#ifdef FF_TWO_SIDE
    // The back face: the back material and the negated normal.
    ff_face(1, back, i, -n_dot_l, -n_dot_h, has_att, att, ff_back_primary, ff_back_secondary);
#endif
}

// e + a * a_cs, the color with no lights at all (Mesa's scene color): formed
// once on the CPU (uniforms.scene_colors, STATE_LIGHTMODEL_SCENECOLOR's
// GLfloat arithmetic) where the face's emission and ambient are uniforms
// (FF_SCENE_COLORS, program.defines), else here.
uniform vec4 u_scene_color[2];
const bool ff_scene_colors[2] = bool[2](FF_SCENE_COLORS);

vec3 ff_scene_color(int face, FFMaterial m) {
    return ff_scene_colors[face] ? u_scene_color[face].rgb
                                 : m.emission.rgb + u_scene_ambient.rgb * m.ambient.rgb;
}

void ff_lighting(vec3 eye, vec3 n, FFMaterial front, FFMaterial back) {
    // The scene color, with the diffuse alpha.
    ff_front_primary = vec4(ff_scene_color(0, front), front.diffuse.a);
    ff_front_secondary = vec4(0.0, 0.0, 0.0, 1.0);
    ff_back_primary = vec4(ff_scene_color(1, back), back.diffuse.a);
    ff_back_secondary = vec4(0.0, 0.0, 0.0, 1.0);
    // Each enabled light in GL's order (the sums round in that order).
    for (int i = 0; i < 8; ++i) {
        if (FF_LIGHT_BIT(FF_LIGHTS, i))
            ff_light(i, eye, n, front, back);
    }
}
