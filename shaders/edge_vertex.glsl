    v_edge = a_edge;
