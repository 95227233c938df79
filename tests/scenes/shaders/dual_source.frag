// Scenes (dual-source blending): the colour and, as the second source (index 1), per-channel
// blend weights.
#version 450
layout(location = 0) in vec4 v_color;
layout(location = 0, index = 0) out vec4 out_color;
layout(location = 0, index = 1) out vec4 out_weights;
void main() {
  out_color = v_color;
  out_weights = vec4(v_color.gbr, 1.0 - v_color.a);
}
