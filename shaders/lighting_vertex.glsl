    // Flat and Gouraud shading: the lighting equation per vertex.
#include <lighting_materials>
    ff_lighting(ff_eye.xyz, ff_normal, ff_front, ff_back);
