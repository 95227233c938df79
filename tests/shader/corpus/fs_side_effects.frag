#version 450
// Buffer stores and atomics from a fragment shader: helper and discarded lanes must not
// perform them (the counter equals the number of shaded, kept pixels).
layout(set = 0, binding = 1, std430) buffer Counters { uint count; uint last; uint hits[]; } counters;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
void main() {
  if (v_uv.x > 0.7) discard;
  uint slot = atomicAdd(counters.count, 1u);
  counters.hits[uint(gl_FragCoord.x) % 64u] = 1u;
  color = vec4(v_uv, float(slot > 100000u), dFdx(v_uv.y));
}
