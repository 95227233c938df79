#version 450
// Reads of a read-only storage buffer (runtime array) at indices computed per pixel and
// from a flat integer input; an unsigned output.
layout(set = 0, binding = 3, std430) readonly buffer Table { uint entries[]; } table;
layout(location = 0) in vec2 v_uv;
layout(location = 1) flat in ivec2 v_index;
layout(location = 0) out uvec4 result;
layout(location = 1) out vec4 color;
void main() {
  uint i = uint(gl_FragCoord.x) + 64u * (uint(gl_FragCoord.y) & 3u);
  uint a = table.entries[i & 255u];
  uint b = table.entries[uint(v_index.x + v_index.y) & 255u];
  result = uvec4(a, b, a ^ b, uint(gl_PrimitiveID));
  color = vec4(v_uv * float(a & 15u), float(b) / 4096.0, 1.0);
}
