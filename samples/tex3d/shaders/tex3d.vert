// Tex3D: a corner of a view-aligned slice, with its 3D texture coordinate.
#version 450

layout(set = 0, binding = 0) uniform Frame {
  mat4 view_proj;
  vec4 params;  // x: opacity scale for the slice spacing
} frame;

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_texcoord;
layout(location = 0) out vec3 out_texcoord;

void main() {
  gl_Position = frame.view_proj * vec4(in_position, 1.0);
  out_texcoord = in_texcoord;
}
