// Fuzzer: pos_color.vert's inputs with a point size from the colour's alpha (1 to 6 px,
// fractional), so point lists have a defined size.
#version 450
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec4 in_color;
layout(location = 0) out vec4 v_color;
void main() {
  gl_Position = vec4(in_position, 1.0);
  gl_PointSize = 1.0 + 5.0 * clamp(in_color.a, 0.0, 1.0);
  v_color = in_color;
}
