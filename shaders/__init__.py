# GLSL chunks for fixedfunc, shipped inside the wheel as fixedfunc.shaders.
