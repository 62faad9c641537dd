// The line stipple on glPolygonMode(GL_LINE) outlines (unfilled_geometry.
// glsl), as Mesa's draw pipeline orders its stages: clip, cull, offset,
// unfilled, then stipple (draw_pipe_validate.c).  Each edge the unfilled
// stage draws is a line to the stipple stage (draw_pipe_stipple.c, as
// stipple_geometry.glsl): its ends are captured here where the unfilled
// pass would emit them (window x, y, z after the offset, and 1/w, as
// Mesa's vertices hold them), then cut into its stippled pieces.  The
// counter goes on from edge to edge in the unfilled stage's order; it
// restarts where the decomposed triangle carries DRAW_PIPE_RESET_STIPPLE
// (every triangle of GL_TRIANGLES, strips and fans, the first of each quad
// and of a polygon, the first the clipper emits of a clipped one), and a
// triangle drawn in another mode resets it (stipple_reset_tri/point): the
// counter at each triangle's start comes from the CPU (rasterization.py),
// by primitive number, 0 for a clipped triangle.
layout(invocations = 32) in;

uniform sampler2D u_stipple_counters;  // per triangle of the draw: the counter at its start
uniform ivec2 u_line_stipple;          // factor, pattern
uniform vec4 u_stipple_xform;          // the native viewport's (rasterization.stipple_viewport)
uniform int u_prim_base;               // the first triangle's number in the draw

vec4 ff_end_window;                    // the end being emitted: window x, y, z and 1/w
vec4 ff_e_win[2];
vec4 ff_e_color[2], ff_e_secondary[2];
#ifdef FF_PHONG
vec4 ff_e_phong[2 * FF_PHONG_VARYINGS];
#endif
#ifdef FF_TEXCOORDS
vec4 ff_e_tex[2 * FF_TEXCOORDS];
#endif
#ifdef FF_TEXSLOTS
int ff_e_slot;
#endif
#ifdef FF_FOG
float ff_e_fog[2];
#endif
int ff_e_count = 0;       // ends captured for the current edge
int ff_counter = 0;       // the stipple counter
int ff_piece = 0;         // pieces numbered so far in this triangle

void ff_capture_end() {
    int e = ff_e_count++;
    ff_e_win[e] = ff_end_window;
    ff_e_color[e] = ff_out.color;
    ff_e_secondary[e] = ff_out.secondary;
#ifdef FF_PHONG
    for (int k = 0; k < FF_PHONG_VARYINGS; ++k)
        ff_e_phong[e * FF_PHONG_VARYINGS + k] = ff_out.phong[k];
#endif
#ifdef FF_TEXCOORDS
    for (int k = 0; k < FF_TEXCOORDS; ++k)
        ff_e_tex[e * FF_TEXCOORDS + k] = ff_out.texcoord[k];
#endif
#ifdef FF_TEXSLOTS
    ff_e_slot = ff_out.tex_slot;
#endif
#ifdef FF_FOG
    ff_e_fog[e] = ff_out.fogcoord;
#endif
}




#ifdef FF_MANUAL_PERSPECTIVE
float ff_os_rhw;
vec4 ff_os_pre(vec4 v) {
    FF_EXACT vec4 r = v * ff_os_rhw;
    return r;
}
#else
#define ff_os_pre(v) (v)
#endif

// One end of a piece, at ``t`` along the captured edge (screen_interp).
void ff_os_vertex(float t) {
    vec4 win = ff_lerp_v(t, ff_e_win[0], ff_e_win[1]);
    float zn = u_depth_xform.y - u_depth_xform.x, zf = u_depth_xform.y + u_depth_xform.x;
#if defined(FF_MANUAL_PERSPECTIVE) && !defined(FF_LINE_RECTANGULAR)
    bool any_w = true;   // (the position's 1/w unused: ff_clip_for_window)
#else
    bool any_w = false;
#endif
    gl_Position = ff_clip_for_window(vec3(win.xy, clamp(win.z, min(zn, zf), max(zn, zf))), win.w,
                                     u_stipple_xform, any_w);
#ifdef FF_MANUAL_PERSPECTIVE
    ff_os_rhw = win.w;
    ff_out.rhw = win.w;
#endif
#ifdef FF_FLAT
    ff_out.color = ff_e_color[1];
    ff_out.secondary = ff_e_secondary[1];
#else
#ifdef FF_COLOR_CURRENT
    ff_out.color = ff_e_color[1];
#else
    ff_out.color = ff_os_pre(ff_lerp_v(t, ff_e_color[0], ff_e_color[1]));
#endif
    ff_out.secondary = ff_os_pre(ff_lerp_v(t, ff_e_secondary[0], ff_e_secondary[1]));
#endif
    ff_out.back_color = ff_out.color;
    ff_out.back_secondary = ff_out.secondary;
#ifdef FF_PHONG
    for (int k = 0; k < FF_PHONG_VARYINGS; ++k)
        ff_out.phong[k] = ff_os_pre(ff_lerp_v(t, ff_e_phong[k],
                                                ff_e_phong[FF_PHONG_VARYINGS + k]));
#endif
#ifdef FF_TEXCOORDS
    for (int k = 0; k < FF_TEXCOORDS; ++k)
#ifdef FF_TEXCOORD_FLAT
        ff_out.texcoord[k] = ff_e_tex[k];
#else
        ff_out.texcoord[k] = ff_os_pre(ff_lerp_v(t, ff_e_tex[k], ff_e_tex[FF_TEXCOORDS + k]));
#endif
#endif
#ifdef FF_TEXSLOTS
    ff_out.tex_slot = ff_e_slot;
#endif
#ifdef FF_FOG
    ff_out.fogcoord = ff_os_pre(vec4(ff_lerp_s(t, ff_e_fog[0], ff_e_fog[1]))).x;
#endif
    EmitVertex();
}

// The captured edge, stippled (stipple_line): this invocation emits the
// pieces numbered [first, first + per) of the triangle.
void ff_stipple_edge() {
    ff_e_count = 0;
    FF_EXACT float dx = ff_e_win[1].x - ff_e_win[0].x;
    FF_EXACT float dy = ff_e_win[1].y - ff_e_win[0].y;
#ifdef FF_LINE_RECTANGULAR
    FF_EXACT float length = sqrt(dx * dx + dy * dy);
#else
    FF_EXACT float length = max(abs(dx), abs(dy));
#endif
    int intlength = (isinf(length) || isnan(length)) ? 0 : int(ceil(length));
    int factor = u_line_stipple.x, pattern = u_line_stipple.y;
    int per = FF_STIPPLE_MAX_VERTICES / 2;
    int first = gl_InvocationID * per;
    bool on = false;
    float start = 0.0;
    for (int i = 0; i < intlength; ++i) {
        bool bit = ((pattern >> (((ff_counter + i) / factor) & 15)) & 1) != 0;
        if (bit != on) {
            if (on) {
                if (ff_piece >= first && ff_piece < first + per) {
                    ff_os_vertex(start / length);
                    ff_os_vertex(float(i) / length);
                    EndPrimitive();
                }
                ++ff_piece;
            } else {
                start = float(i);
            }
            on = bit;
        }
    }
    if (on && start < length) {
        if (ff_piece >= first && ff_piece < first + per) {
            ff_os_vertex(start / length);
            ff_os_vertex(1.0);
            EndPrimitive();
        }
        ++ff_piece;
    }
    ff_counter += intlength;
}

int ff_triangle_counter() {
    int id = gl_PrimitiveIDIn + u_prim_base;
    int per_row = textureSize(u_stipple_counters, 0).x;
    return int(texelFetch(u_stipple_counters, ivec2(id % per_row, id / per_row), 0).r);
}
