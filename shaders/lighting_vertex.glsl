    FFMaterial ff_front = FFMaterial(FF_FRONT_EMISSION, FF_FRONT_AMBIENT, FF_FRONT_DIFFUSE,
                                     FF_FRONT_SPECULAR, FF_FRONT_SHININESS);
    FFMaterial ff_back = FFMaterial(FF_BACK_EMISSION, FF_BACK_AMBIENT, FF_BACK_DIFFUSE,
                                    FF_BACK_SPECULAR, FF_BACK_SHININESS);
    ff_lighting(ff_eye.xyz, ff_normal, ff_front, ff_back);
