    gl_Position = ff_point_clipped(gl_Position) ? vec4(0.0, 0.0, 0.0, -1.0)
                                                : ff_snap_point(gl_Position);
