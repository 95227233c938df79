// Scenes (discard): drops fragments of a diagonal stripe pattern and those whose colour is
// dark, so discarded fragments must leave colour, depth and stencil untouched.
#version 450
layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 out_color;
void main() {
  if (mod(gl_FragCoord.x + gl_FragCoord.y, 7.0) < 2.0) discard;
  if (v_color.r + v_color.g < 0.6) discard;
  out_color = v_color;
}
