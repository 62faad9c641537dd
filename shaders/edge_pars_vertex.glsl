// Edge flag of the edge that starts at this corner (unfilled polygons only).
in float a_edge;
out float v_edge;
