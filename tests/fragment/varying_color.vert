#version 450
// Pass-through vertex shader of the texture-stage test: clip position and two colour
// varyings straight from the vertex buffer (no arithmetic, so the CPU geometry stage sees
// exactly the positions and varyings the native draw does). Location 1 is flat.
layout(location = 0) in vec4 in_position;
layout(location = 1) in vec4 in_color;
layout(location = 2) in vec4 in_flat;
layout(location = 0) out vec4 v_color;
layout(location = 1) flat out vec4 v_flat;
void main() {
  gl_Position = in_position;
  v_color = in_color;
  v_flat = in_flat;
}
