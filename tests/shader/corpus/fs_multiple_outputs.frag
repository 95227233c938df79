#version 450
// Three colour locations of float, signed and unsigned type; partial components and a
// value computed from gl_FragCoord.zw.
layout(location = 0) in vec4 v_a;
layout(location = 1) flat in uvec2 v_ids;
layout(location = 0) out vec4 out_float;
layout(location = 1) out ivec4 out_int;
layout(location = 2) out uvec4 out_uint;
void main() {
  out_float = vec4(v_a.xy * gl_FragCoord.w, gl_FragCoord.z, v_a.w);
  out_int = ivec4(int(v_a.x * 100.0), -int(v_a.y * 50.0), int(gl_FrontFacing), gl_PrimitiveID);
  out_uint = uvec4(v_ids, v_ids.x * 3u + uint(gl_FragCoord.x), 0xdeadbeefu);
}
