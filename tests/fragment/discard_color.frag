#version 450
// Discards where the interpolated green is high: the quads' coverage shrinks per lane
// and some quads lose every pixel (they must not reach the fragment processors).
layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 out_color;
void main() {
  if (v_color.g > 0.55) discard;
  out_color = v_color;
}
