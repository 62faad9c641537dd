    gl_Position = u_mvp[int(a_slot)] * a_position;
