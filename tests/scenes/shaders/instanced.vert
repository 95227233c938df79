// Scenes: per-vertex shape, per-instance offset and colour, plus gl_InstanceIndex.
#version 450
layout(location = 0) in vec2 in_position;
layout(location = 1) in vec2 in_instance_offset;
layout(location = 2) in vec4 in_instance_color;
layout(location = 0) out vec4 v_color;
void main() {
  float scale = 1.0 - 0.05 * float(gl_InstanceIndex);
  v_color = in_instance_color;
  gl_Position = vec4(in_position * scale + in_instance_offset, 0.0, 1.0);
}
