    if (ff_polygon_stipple_off())
        discard;
