// Fuzzer: the colour scaled far beyond the half-float range (products of such values
// overflow fp32 to infinity in blending), for float targets.
#version 450
layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 out_color;
void main() { out_color = v_color * vec4(1e30, 1e20, 1e5, 1.0); }
