// The polygon stipple (GL 2.1 section 3.5.2), as Mesa's pstipple does it:
// a fragment of a filled polygon is discarded where the 32x32 pattern,
// aligned with the window's origin, has a 0 bit.  The frame is drawn upside
// down (renderer.py), so the window row of a fragment is the frame's height
// less its row from the top; Mesa's state tracker inverts the pattern for
// its y-down window the same way (st_atom_stipple.c invert_stipple).
uniform uint u_polygon_stipple[32];  // row y: bit 31 - x is pixel (x, y mod 32)
uniform float u_raster_frame;        // the frame's height

bool ff_polygon_stipple_off() {
    int x = int(gl_FragCoord.x) & 31;
    int y = int(u_raster_frame - gl_FragCoord.y) & 31;
    return ((u_polygon_stipple[y] >> uint(31 - x)) & 1u) == 0u;
}
