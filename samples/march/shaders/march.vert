// March: an isosurface vertex, lit two-sided, tinted per 12^3 subcube, translucent.
#version 450

layout(set = 0, binding = 0) uniform Frame {
  mat4 view_proj;
  vec4 light_dir;  // xyz: towards the light, unit
  vec4 params;     // x: surface opacity
} frame;

layout(push_constant) uniform Subcube {
  vec4 tint;
} subcube;

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 0) out vec4 out_color;

void main() {
  gl_Position = frame.view_proj * vec4(in_position, 1.0);
  float diffuse = abs(dot(normalize(in_normal), frame.light_dir.xyz));
  vec3 base = mix(vec3(0.95, 0.55, 0.25), subcube.tint.rgb, 0.5) * (0.9 - 0.4 * in_position.y);
  out_color = vec4(base * (0.25 + 0.75 * diffuse), frame.params.x);
}
