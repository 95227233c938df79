#version 450
// Vertex texture fetch (explicit LOD, texelFetch, textureSize) with a combined sampler:
// a displacement map.
layout(set = 0, binding = 2) uniform sampler2D height_map;
layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 v_sample;
layout(location = 1) flat out ivec2 v_size;
void main() {
  vec4 h = textureLod(height_map, in_uv, 1.5);
  vec4 t = texelFetch(height_map, ivec2(abs(in_uv) * 7.0) & 7, 5);
  gl_Position = vec4(in_uv, h.x * 0.5, 1.0 + t.y);
  v_sample = h * 0.5 + t * 0.5;
  v_size = textureSize(height_map, 2);
}
