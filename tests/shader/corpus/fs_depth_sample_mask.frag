#version 450
// gl_FragDepth and gl_SampleMask written by the shader, compared with native: the depth
// through a D32_SFLOAT target (fragment_compare.h; values kept inside [0, 1]), the mask
// through the pixels it drops (bit 0 clear = the single sample is not written).
layout(location = 0) in vec4 v_a;
layout(location = 0) out vec4 color;
void main() {
  color = v_a * 0.5 + gl_FragCoord.z;
  gl_FragDepth = fract(v_a.x * 3.7 + gl_FragCoord.z) * 0.9;
  gl_SampleMask[0] = (int(gl_FragCoord.x) + 2 * int(gl_FragCoord.y)) % 3 == 0 ? 0x6 : -1;
}
