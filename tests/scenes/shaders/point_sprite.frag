#version 450
// Point sprites: a sprite texture sampled at gl_PointCoord, tinted by a gradient ramp
// looked up at a per-point coordinate (both implicit LOD).
layout(set = 0, binding = 0) uniform sampler2D u_sprite;
layout(set = 0, binding = 1) uniform sampler2D u_gradient;
layout(location = 0) in vec4 in_color;
layout(location = 1) in float in_gradient;
layout(location = 0) out vec4 out_color;

void main() {
  vec3 tint = texture(u_gradient, vec2(in_gradient, 0.0)).rgb;
  out_color = vec4(texture(u_sprite, gl_PointCoord).rgb * tint + in_color.rgb * 0.0, 1.0);
}
