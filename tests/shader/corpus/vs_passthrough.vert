#version 450
// Thin path: one attribute to the position, one to a smooth varying.
layout(location = 0) in vec4 in_position;
layout(location = 1) in vec4 in_color;
layout(location = 0) out vec4 v_color;
void main() {
  gl_Position = in_position;
  v_color = in_color;
}
