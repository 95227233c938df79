#version 450
// A std140 uniform buffer (vec4, mat3 with padded columns, a float array indexed per
// pixel) combined with smooth varyings.
layout(set = 0, binding = 2) uniform Material {
  vec4 base;
  mat3 transform;
  float weights[4];
} material;
layout(location = 0) in vec4 v_color;
layout(location = 1) in vec3 v_position;
layout(location = 0) out vec4 color;
void main() {
  vec3 p = material.transform * v_position;
  float w = material.weights[int(gl_FragCoord.x) & 3];
  color = material.base * v_color + vec4(p, w);
}
