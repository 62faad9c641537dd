#include <common>
#include <transform_pars_vertex>
#include <color_pars_vertex>
#ifdef FF_LIGHTING
#include <normal_pars_vertex>
#include <material_pars_vertex>
#ifndef FF_PHONG
#include <lighting_pars>
#endif
#endif
#ifdef FF_UNFILLED
#include <edge_pars_vertex>
#endif
#if defined(FF_POINTS) && !defined(FF_UNFILLED)
#include <point_pars_vertex>
#endif

void main() {
#include <transform_vertex>
#ifdef FF_LIGHTING
#include <normal_vertex>
#ifdef FF_PHONG
#include <phong_vertex>
#else
#include <lighting_vertex>
#endif
#endif
#include <color_vertex>
#ifdef FF_UNFILLED
#include <edge_vertex>
#endif
#if defined(FF_POINTS) && !defined(FF_UNFILLED)
#include <point_vertex>
#endif
}
