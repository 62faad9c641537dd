    // The texture environments of the units in order, on the primary color
    // (the color sum comes after them).
    FF_TEXENV
