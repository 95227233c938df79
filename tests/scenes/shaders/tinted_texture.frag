// Scenes: texture times a tint from a uniform buffer (both bound by push descriptors).
#version 450
layout(set = 0, binding = 0) uniform Tint {
  vec4 multiply;
  vec4 add;
} u_tint;
layout(set = 0, binding = 1) uniform sampler2D u_texture;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 out_color;
void main() { out_color = texture(u_texture, v_uv) * u_tint.multiply + u_tint.add; }
