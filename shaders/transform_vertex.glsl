    gl_Position = u_mvp[FF_SLOT] * a_position;
