// Nurbs: per-pixel two-sided diffuse + ambient lighting, opaque.
#version 450

layout(set = 0, binding = 0) uniform Frame {
  mat4 view_proj;
  vec4 light_dir;
} frame;

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_color;
layout(location = 0) out vec4 out_color;

void main() {
  float diffuse = abs(dot(normalize(in_normal), frame.light_dir.xyz));
  out_color = vec4(in_color * (0.2 + 0.8 * diffuse), 1.0);
}
