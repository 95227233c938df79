#version 450
// Interpolated varyings: smooth (perspective-correct), noperspective and flat.
layout(location = 0) in vec4 v_color;
layout(location = 1) noperspective in vec2 v_linear;
layout(location = 2) flat in vec3 v_flat;
layout(location = 0) out vec4 color;
void main() { color = v_color + vec4(v_linear, v_flat.x, v_flat.z); }
