// Test consumer of the rasterizers' output rings (stands in for the texture processors):
// one invocation per output ring pops every record it holds and appends the record's
// words to that rasterizer's log, so a test can pump many rounds in one submit and
// compare the logs with what the rasterizers must have produced, in order.
// Log of ring r at r * log_stride: word 0 words logged, word 1 overflow flag, then records.
#version 450
#extension GL_GOOGLE_include_directive : require

layout(local_size_x = 16) in;

layout(std430, binding = 0) buffer OutRings { uint words[]; } rings;
layout(std430, binding = 1) buffer Log { uint words[]; } log_buffer;

layout(push_constant) uniform Params {
  uint rings;
  uint ring_words;
  uint log_stride;
} params;

#define POM_RING_WORDS rings.words
#include "ring_access.glsl"
#include "records/ring_records.h"

void main() {
  uint r = gl_GlobalInvocationID.x;
  if (r >= params.rings) return;
  uint ring = r * params.ring_words;
  uint base = r * params.log_stride;
  uint entry_words = rings.words[ring + kRingWordEntryWords];
  while (pom_ring_used(ring) > 0u) {
    uint e = pom_ring_read_entry(ring);
    uint size = min(pom_header_size(rings.words[e]), entry_words);
    if (size == 0u) size = 1u;  // a damaged header still shows up in the log
    uint count = log_buffer.words[base];
    if (2u + count + size > params.log_stride) {
      log_buffer.words[base + 1u] = 1u;
    } else {
      for (uint k = 0u; k < size; ++k) log_buffer.words[base + 2u + count + k] = rings.words[e + k];
      log_buffer.words[base] = count + size;
    }
    pom_ring_commit_read(ring);
  }
}
