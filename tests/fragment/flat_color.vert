// Native reference for the fragment tests: clip-space positions pass through unchanged
// (so lavapipe rasterizes what the CPU geometry stage was given) with a flat colour per
// triangle (the same on its three vertices).
#version 450
layout(location = 0) in vec4 in_position;
layout(location = 1) in vec4 in_color;
layout(location = 0) flat out vec4 v_color;
void main() {
  gl_Position = in_position;
  v_color = in_color;
}
