// Polygon offset of the unfilled passes (GL_POLYGON_OFFSET_LINE / _POINT),
// as Mesa's draw module applies it before its unfilled stage
// (draw_pipe_offset.c do_offset_tri): from the triangle's window positions,
// e = v0 - v2, f = v1 - v2, the slopes |(e x f).xy / det| (det the cull
// stage's), zoffset = units * mrd * 2 + max(dzdx, dzdy) * factor, added to
// each vertex's window z and saturated; for a polygon the clipper cut,
// each triangle of the fan it emits is offset on its own (the offset stage
// follows the clip and cull stages), from its corners' window positions
// and its determinant.  The geometry stage then places
// each emitted vertex's clip z where core GL's viewport transform of
// emitted vertices (c * (1/w) * scale + translate) gives that depth.
uniform vec2 u_polygon_offset;  // factor, units * mrd * 2
float ff_zoffset = 0.0;

// A shaded vertex's window z (the post-vertex-shader stage, as ff_window).
float ff_window_z(vec4 clip) {
    FF_EXACT float inv_w = 1.0 / clip.w;
    FF_EXACT float n = clip.z * inv_w;
    return ff_fma(n, u_depth_xform.x, u_depth_xform.y);
}

// A vertex the clipper made: its window z (interp's C arithmetic).
float ff_window_z_clipped(vec4 clip) {
    FF_EXACT float inv_w = 1.0 / clip.w;
    FF_EXACT float n = clip.z * inv_w;
    FF_EXACT float m = n * u_depth_xform.x;
    FF_EXACT float z = m + u_depth_xform.y;
    return z;
}

float ff_offset_of(vec3 v0, vec3 v1, vec3 v2, float det) {
    FF_EXACT float inv_det = 1.0 / det;
    FF_EXACT vec3 e = v0 - v2;
    FF_EXACT vec3 f = v1 - v2;
    FF_EXACT float a = e.y * f.z - e.z * f.y;
    FF_EXACT float b = e.z * f.x - e.x * f.z;
    FF_EXACT float dzdx = abs(a * inv_det);
    FF_EXACT float dzdy = abs(b * inv_det);
    FF_EXACT float mult = max(dzdx, dzdy) * u_polygon_offset.x;
    FF_EXACT float z = u_polygon_offset.y + mult;
    return z;
}

float ff_polygon_offset(float det) {
    vec3 v0 = vec3(ff_window(gl_in[0].gl_Position), ff_window_z(gl_in[0].gl_Position));
    vec3 v1 = vec3(ff_window(gl_in[1].gl_Position), ff_window_z(gl_in[1].gl_Position));
    vec3 v2 = vec3(ff_window(gl_in[2].gl_Position), ff_window_z(gl_in[2].gl_Position));
    return ff_offset_of(v0, v1, v2, det);
}

// ``emitted`` with its z moved to where the viewport transform of emitted
// vertices puts SATURATE(``z`` + the offset).
vec4 ff_offset_to(float z, vec4 emitted) {
    FF_EXACT float moved = z + ff_zoffset;
    float target = clamp(moved, 0.0, 1.0);
    FF_EXACT float inv_w = 1.0 / emitted.w;
    float s = u_depth_xform.x, t = u_depth_xform.y;
    FF_EXACT float x = (target - t) / s * emitted.w;
    bool increasing = (inv_w > 0.0) == (s > 0.0);
    for (int k = 0; k < 16; ++k) {
        FF_EXACT float m = x * inv_w;
        FF_EXACT float ms = m * s;
        FF_EXACT float v = ms + t;
        if (v == target || ff_not_finite(v))
            break;
        x = ff_step_ulp(x, (v < target) == increasing);
    }
    emitted.z = x;
    return emitted;
}

// ``emitted`` with its z moved to where the viewport transform of emitted
// vertices puts SATURATE(window z of ``orig`` + the offset).
vec4 ff_offset_emitted(vec4 orig, vec4 emitted) {
    return ff_offset_to(ff_window_z(orig), emitted);
}
