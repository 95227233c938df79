#version 450
// Implicit-LOD sampling (plain, bias, projective) of a mipmapped texture.
layout(set = 0, binding = 0) uniform sampler2D tex;
layout(location = 0) in vec2 v_uv;
layout(location = 1) in vec3 v_proj;
layout(location = 0) out vec4 color;
void main() {
  color = texture(tex, v_uv) * 0.5 + texture(tex, v_uv, 1.5) * 0.25 + textureProj(tex, v_proj) * 0.25;
}
