// Nurbs: a tessellated patch vertex, placed by the pass's model matrix and lit.
#version 450

layout(set = 0, binding = 0) uniform Frame {
  mat4 view_proj;
  vec4 light_dir;  // xyz: towards the light, unit
} frame;

layout(push_constant) uniform Pass {
  mat4 model;
  vec4 color;
} pass;

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 0) out vec3 out_normal;
layout(location = 1) out vec3 out_color;

void main() {
  gl_Position = frame.view_proj * (pass.model * vec4(in_position, 1.0));
  out_normal = mat3(pass.model) * in_normal;
  float stripes = 0.75 + 0.25 * step(0.5, fract(in_uv.x * 2.0 + in_uv.y * 2.0));
  out_color = pass.color.rgb * stripes;
}
