    // The materials of both faces, each property from where the generated
    // FF_<FACE>_<PROPERTY> define says (program._material_source).
    FFMaterial ff_front = FFMaterial(FF_FRONT_EMISSION, FF_FRONT_AMBIENT, FF_FRONT_DIFFUSE,
                                     FF_FRONT_SPECULAR, FF_FRONT_SHININESS);
    FFMaterial ff_back = FFMaterial(FF_BACK_EMISSION, FF_BACK_AMBIENT, FF_BACK_DIFFUSE,
                                    FF_BACK_SPECULAR, FF_BACK_SHININESS);
