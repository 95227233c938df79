#version 450
// An integer output for R32_UINT targets: the bits of the smooth varying's red, so that
// neighbouring fragments differ in every bit position (logic ops see all 32 bits).
layout(location = 0) in vec4 v_color;
layout(location = 0) out uvec4 out_value;
void main() { out_value = uvec4(floatBitsToUint(v_color.r), floatBitsToUint(v_color.g), 0u, 0u); }
