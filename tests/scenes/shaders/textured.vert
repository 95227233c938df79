// Scenes: homogeneous position (xyzw, w != 1 gives perspective) and a texture coordinate.
#version 450
layout(location = 0) in vec4 in_position;
layout(location = 1) in vec2 in_uv;
layout(location = 0) out vec2 v_uv;
void main() {
  v_uv = in_uv;
  gl_Position = in_position;
}
