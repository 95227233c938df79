// Scenes: EarlyFragmentTests with a discard on a pixel pattern: the discarded fragments
// have written depth and stencil before the shader ran, only their colour is dropped.
#version 450
layout(early_fragment_tests) in;
layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 out_color;
void main() {
  if (((uint(gl_FragCoord.x) ^ uint(gl_FragCoord.y)) & 2u) != 0u) discard;
  out_color = v_color;
}
