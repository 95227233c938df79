#version 450
// A flat varying (provoking vertex) next to a smooth one, each written unchanged.
layout(location = 0) in vec4 v_color;
layout(location = 1) flat in vec4 v_flat;
layout(location = 0) out vec4 out_color;
void main() { out_color = vec4(v_flat.r, v_color.g, v_flat.b, v_flat.a); }
