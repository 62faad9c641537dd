// Non-antialiased GL 1.x points (GL 2.1 section 3.4.1).  Core GL rasterizes
// every point as a sprite: the pixels whose centres fall in a square around
// the exact position.  Legacy points instead cover an integer-sized square
// whose centre snaps to a pixel centre (odd sizes) or a pixel corner (even
// sizes).  Snapping the position here and drawing a sprite of the integer
// size gives exactly the legacy coverage.
uniform vec4 u_viewport;     // glViewport x, y, width, height
uniform float u_point_size;  // the integer size the renderer also set natively

vec4 ff_snap_point(vec4 clip) {
    vec2 win = (clip.xy / clip.w * 0.5 + 0.5) * u_viewport.zw + u_viewport.xy;
    vec2 centre = (mod(u_point_size, 2.0) == 1.0) ? floor(win) + 0.5 : floor(win + 0.5);
    clip.xy = ((centre - u_viewport.xy) / u_viewport.zw * 2.0 - 1.0) * clip.w;
    return clip;
}
