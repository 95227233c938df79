// Scenes: a homogeneous clip position (any w, so perspective, clipping against every plane
// and the guard band) and an RGBA colour per vertex.
#version 450
layout(location = 0) in vec4 in_position;
layout(location = 1) in vec4 in_color;
layout(location = 0) out vec4 v_color;
void main() {
  v_color = in_color;
  gl_Position = in_position;
}
