    if (gl_FragCoord.y > u_point_scissor_end)
        discard;
