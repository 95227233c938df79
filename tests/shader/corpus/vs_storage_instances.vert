#version 450
// Per-instance data from a read-only storage buffer (indexed by gl_InstanceIndex), a
// dynamic uniform buffer and a uniform texel buffer; point size and cull distances.
struct Instance { vec4 offset; vec4 color; };
layout(set = 0, binding = 1, std430) readonly buffer Instances { Instance items[]; } instances;
layout(set = 0, binding = 3) uniform samplerBuffer palette;
layout(set = 0, binding = 4) uniform Dynamic { vec4 scale; vec4 rows[7]; } dyn;
layout(location = 0) in vec4 in_position;
layout(location = 1) in uvec2 in_ids;
layout(location = 0) out vec4 v_color;
layout(location = 1) flat out uvec2 v_ids;
out float gl_CullDistance[1];
void main() {
  Instance inst = instances.items[gl_InstanceIndex & 15];
  gl_Position = in_position * dyn.scale + inst.offset;
  v_color = inst.color + texelFetch(palette, int(in_ids.x & 63u)) * dyn.rows[in_ids.y % 7u];
  v_ids = in_ids * 3u + uvec2(gl_VertexIndex);
  gl_PointSize = 1.0 + inst.color.x * 4.0;
  gl_CullDistance[0] = in_position.x - dyn.rows[2].y;
}
