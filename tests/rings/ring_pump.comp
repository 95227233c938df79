// Test kernel for the rings: one invocation per (source, destination) ring. Mode 0
// produces: pushes its stream's next entries until the ring is full and remembers where
// it stopped; mode 1 consumes: pops everything available into the destination's log.
#version 450
#extension GL_GOOGLE_include_directive : require

layout(local_size_x = 64) in;

layout(std430, binding = 0) buffer Rings { uint words[]; } rings;
layout(std430, binding = 1) buffer Streams { uint sent[]; } streams;   // per ring: entries sent so far
layout(std430, binding = 2) readonly buffer Totals { uint total[]; } totals;  // per ring: stream length
layout(std430, binding = 3) buffer Log { uint words[]; } log_buffer;  // per ring: count, then values

layout(push_constant) uniform Params {
  uint mode;
  uint pairs;
  uint ring_words;
  uint log_stride;
} params;

#define POM_RING_WORDS rings.words
#include "ring_access.glsl"

uint stream_value(uint pair, uint k) { return pair * 100003u + k * 7u + 1u; }

void main() {
  uint pair = gl_GlobalInvocationID.x;
  if (pair >= params.pairs) return;
  uint ring = pair * params.ring_words;
  if (params.mode == 0u) {
    uint sent = streams.sent[pair];
    while (sent < totals.total[pair] && pom_ring_free(ring) > 0u) {
      uint e = pom_ring_write_entry(ring);
      rings.words[e] = stream_value(pair, sent);
      rings.words[e + 1u] = pair;
      rings.words[e + 2u] = sent;
      pom_ring_commit_write(ring);
      ++sent;
    }
    streams.sent[pair] = sent;
  } else {
    uint base = pair * params.log_stride;
    while (pom_ring_used(ring) > 0u) {
      uint e = pom_ring_read_entry(ring);
      uint count = log_buffer.words[base];
      // Entries must arrive in stream order, from their own ring.
      bool in_order = rings.words[e + 1u] == pair && rings.words[e + 2u] == count;
      log_buffer.words[base + 1u + count] = in_order ? rings.words[e] : 0xdeadbeefu;
      log_buffer.words[base] = count + 1u;
      pom_ring_commit_read(ring);
    }
  }
}
