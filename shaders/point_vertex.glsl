    gl_Position = ff_snap_point(gl_Position);
