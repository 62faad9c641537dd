    gl_Position = u_mvp * a_position;
