#version 450
// Point sprites as particle systems draw them (Sascha Willems' computeparticles): a 2D
// position at the far plane (z = w = 1), a constant colour, a gradient coordinate, size 8.
layout(location = 0) in vec2 in_position;
layout(location = 1) in vec4 in_gradient;
layout(location = 0) out vec4 out_color;
layout(location = 1) out float out_gradient;

void main() {
  gl_PointSize = 8.0;
  out_color = vec4(0.035);
  out_gradient = in_gradient.x;
  gl_Position = vec4(in_position, 1.0, 1.0);
}
