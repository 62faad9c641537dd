#include <common>
#include <transform_pars_vertex>
#include <color_pars_vertex>
#ifdef FF_NORMALS
#include <normal_pars_vertex>
#endif
#ifdef FF_TEXCOORDS
#include <texture_pars_vertex>
#endif
#ifdef FF_LIGHTING
#include <material_pars_vertex>
#endif
#ifdef FF_LIGHTS
#include <lighting_pars>
#endif
#ifdef FF_UNFILLED
#include <edge_pars_vertex>
#endif
#ifdef FF_POINT_ATTENUATION
#include <point_atten_pars_vertex>
#endif
#if defined(FF_POINTS) && !defined(FF_UNFILLED)
#include <point_pars_vertex>
#endif
#ifdef FF_CLIP_PLANES
#include <clip_pars>
#endif
#ifdef FF_FOG
#include <fog_pars_vertex>
#endif

void main() {
#include <transform_vertex>
#ifdef FF_CLIP_PLANES
#include <clip_vertex>
#endif
#ifdef FF_NORMALS
#include <normal_vertex>
#endif
#ifdef FF_LIGHTS
#include <lighting_vertex>
#endif
#ifdef FF_PHONG
#include <phong_vertex>
#endif
#include <color_vertex>
#ifdef FF_FOG
#include <fog_vertex>
#endif
#ifdef FF_TEXCOORDS
#include <texture_vertex>
#endif
#ifdef FF_UNFILLED
#include <edge_vertex>
#endif
#ifdef FF_POINT_ATTENUATION
#include <point_atten_vertex>
#endif
#if defined(FF_POINTS) && !defined(FF_UNFILLED)
#include <point_vertex>
#endif
}
