// The kernel cost benchmark's probe (kernel_cost_bench.cpp): one workgroup of 8 lanes
// (llvmpipe's vector) runs `iterations` steps of one kind of work, chosen by kMode, so the
// benchmark can print what each kind costs on this driver. Every step depends on the last,
// so nothing is hoisted or merged.
#version 450

layout(local_size_x = 8) in;

layout(std430, binding = 0) buffer Data { uint words[]; } data;

layout(push_constant) uniform Params {
  uint iterations;
  uint mask;  // data words - 1 (a power of two)
} params;

// 0: nothing but the loop; 1: a storage-buffer load in every lane; 2: the same load in
// lane 0 only (the other lanes masked off); 3: a storage-buffer store in every lane;
// 4: a shared-memory load in every lane; 5: integer arithmetic only; 6: a barrier.
layout(constant_id = 0) const uint kMode = 0u;

shared uint s_words[64];

void main() {
  uint lane = gl_LocalInvocationID.x;
  uint acc = lane;
  s_words[lane] = lane;
  barrier();
  for (uint i = 0u; i < params.iterations; ++i) {
    if (kMode == 1u) {
      acc += data.words[(acc + i) & params.mask];
    } else if (kMode == 2u) {
      if (lane == 0u) acc += data.words[(acc + i) & params.mask];
    } else if (kMode == 3u) {
      data.words[(acc + i) & params.mask] = acc;
      acc += 1u;
    } else if (kMode == 4u) {
      acc += s_words[(acc + i) & 63u];
    } else if (kMode == 5u) {
      acc = acc * 1664525u + 1013904223u;
    } else if (kMode == 6u) {
      barrier();
      acc += 1u;
    } else {
      acc += 1u;
    }
  }
  data.words[lane] = acc;  // keeps the loop alive
}
