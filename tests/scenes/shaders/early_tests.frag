// Scenes: the interpolated vertex colour with the depth and stencil tests before the
// shader (OpExecutionMode EarlyFragmentTests). Its gl_FragDepth is then ignored: the
// tests and the depth write take the interpolated depth (Vulkan 28.4 "Early Fragment
// Tests"), so writing the mirror image of it changes nothing.
#version 450
layout(early_fragment_tests) in;
layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 out_color;
void main() {
  out_color = v_color;
  gl_FragDepth = 1.0 - gl_FragCoord.z;
}
