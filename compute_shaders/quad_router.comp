// The quad router: a stand-in for the texture stage (issue 5 item 4) that shades with a
// flat colour per primitive and performs the paper's second sort. Invocation i is texture
// processor i: it consumes rasterizer i's output ring (records/quad_records.h) in order;
// for each quad it computes the window depth of the 4 pixels from the primitive packet's
// z plane exactly as llvmpipe interpolates (fma(dady, y, fma(dadx, x, a0)), fused, x
// first, at pixel centres, LAVAPIPE-EXACTNESS.md), takes the primitive's colour from a
// colour table (gl_PrimitiveID + the draw's colour base), and writes a shaded-quad record
// (records/fragment_records.h) into the ring (i, f) of the fragment processor f that owns
// the quad. NextR, barrier and state records are broadcast to every fragment processor, so
// each can follow the NextR list (paper 4.1). It stops at a full ring and resumes in the
// next round; a broadcast stalled half-way remembers which rings already have the record
// (sending to the rings with room first keeps every fragment processor fed: waiting for all
// n rings at once can deadlock with small rings).
//
// The quad names its primitive by packet sequence; the packet itself may be gone from the
// primitive ring, so the packets of the pass are in a table: word k (k < packet_count) is
// the word offset of packet k in the same buffer.
//
// Fragment rings: the network of (router i, fragment f) pairs, ring (i, f) at word offset
// (i * n + f) * out_ring_words, entries of kFragmentInputEntryWords words.
#version 450
#extension GL_GOOGLE_include_directive : require

layout(local_size_x = 16) in;

layout(std430, binding = 0) buffer InRings { uint words[]; } in_rings;    // rasterizer outputs
layout(std430, binding = 1) buffer OutRings { uint words[]; } out_rings;  // fragment inputs
layout(std430, binding = 2) buffer Cursors { uint words[]; } cursors;     // kRouterCursorWords each
layout(std430, binding = 3) readonly buffer Packets { uint words[]; } packets;
layout(std430, binding = 4) readonly buffer Colors { vec4 colors[]; } colors;

layout(push_constant) uniform Params {
  uint units;  // n: rasterizers = routers = fragment processors
  uint in_ring_words;
  uint out_ring_words;
  uint packet_count;
  uint color_count;
} params;

#define POM_RING_WORDS in_rings.words
#include "ring_access.glsl"
#include "records/ring_records.h"
#include "records/quad_records.h"
#include "records/fragment_records.h"

#include "exact_fma.glsl"

uint out_ring(uint i, uint f) { return (i * params.units + f) * params.out_ring_words; }
uint out_capacity(uint ring) { return out_rings.words[ring + kRingWordCapacity]; }
bool out_has_room(uint ring) {
  uint cap = out_capacity(ring);
  return pom_ring_occupancy(out_rings.words[ring + kRingWordWrite], out_rings.words[ring + kRingWordRead], cap) < cap;
}
uint out_entry(uint ring) {
  return ring + pom_ring_entry_offset(out_rings.words[ring + kRingWordWrite], out_capacity(ring),
                                     out_rings.words[ring + kRingWordEntryWords]);
}
void out_commit(uint ring) {
  out_rings.words[ring + kRingWordWrite] = pom_ring_advance(out_rings.words[ring + kRingWordWrite], out_capacity(ring));
}

// Writes the quad at in-ring entry `e` to its owner; false when that ring is full.
bool route_quad(uint i, uint cursor, uint e) {
  uint header = in_rings.words[e];
  uint position = in_rings.words[e + kQuadWordPosition];
  uint qx = pom_unpack_x(position), qy = pom_unpack_y(position);
  uint ring = out_ring(i, pom_fragment_owner(qx / 2u, qy / 2u, params.units));
  if (!out_has_room(ring)) return false;

  uint sequence = in_rings.words[e + kQuadWordSequence];
  uint primitive_id = in_rings.words[e + kQuadWordPrimitiveId];
  if (sequence >= params.packet_count) {
    cursors.words[cursor + kRouterWordBadPacket] += 1u;
    return true;  // consumed, nothing sent
  }
  uint packet = packets.words[sequence];
  float a0 = uintBitsToFloat(packets.words[packet + kPrimWordZPlane]);
  float dadx = uintBitsToFloat(packets.words[packet + kPrimWordZPlane + 1u]);
  float dady = uintBitsToFloat(packets.words[packet + kPrimWordZPlane + 2u]);
  float offset = uintBitsToFloat(packets.words[packet + kPrimWordDepthOffset]);
  // Depth bias moves the plane's constant (untested in this slice); an offset of 0 leaves
  // a0's bits alone (-0 + 0 would be +0).
  if (offset != 0.0) {
    precise float biased = a0 + offset;
    a0 = biased;
  }
  uint color_index = cursors.words[cursor + kRouterWordColorBase] + primitive_id;
  vec4 color = color_index < params.color_count ? colors.colors[color_index] : vec4(0.0);

  uint dst = out_entry(ring);
  uint coverage = pom_quad_coverage(header);
  out_rings.words[dst + kShadedWordHeader] = pom_shaded_quad_header(pom_header_flags(header));
  out_rings.words[dst + kShadedWordSequence] = sequence;
  out_rings.words[dst + kShadedWordPosition] = position;
  out_rings.words[dst + kShadedWordPrimitiveId] = primitive_id;
  for (uint p = 0u; p < 4u; ++p) {
    float x = float(qx + (p & 1u)), y = float(qy + (p >> 1u));
    float z = exact_fma(dady, y, exact_fma(dadx, x, a0));
    out_rings.words[dst + kShadedWordDepth + p] = floatBitsToUint(z);
    for (uint c = 0u; c < 4u; ++c) out_rings.words[dst + kShadedWordColor + 4u * p + c] = floatBitsToUint(color[c]);
  }
  out_commit(ring);
  cursors.words[cursor + kRouterWordQuads] += 1u;
  cursors.words[cursor + kRouterWordFragments] += bitCount(coverage);
  return true;
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.units) return;
  uint in_ring = i * params.in_ring_words;
  uint cursor = i * kRouterCursorWords;
  uint entry_words = out_rings.words[out_ring(i, 0u) + kRingWordEntryWords];
  while (pom_ring_used(in_ring) > 0u) {
    uint e = pom_ring_read_entry(in_ring);
    uint header = in_rings.words[e];
    uint type = pom_header_type(header);
    uint size = pom_header_size(header);
    if (type == kRecordQuad) {
      if (!route_quad(i, cursor, e)) {
        cursors.words[cursor + kRouterWordStalls] += 1u;
        return;
      }
    } else if ((type == kRecordNextR || type == kRecordBarrierR || type == kRecordBarrierF || type == kRecordState) &&
               size >= 1u && size <= entry_words) {
      if (type == kRecordState && size > kStateFixedWords && in_rings.words[e + 1u] == kStateColorBase &&
          cursors.words[cursor + kRouterWordSentLo] == 0u && cursors.words[cursor + kRouterWordSentHi] == 0u) {
        // Our own state: applied here, in stream order, and passed on like any state.
        cursors.words[cursor + kRouterWordColorBase] = in_rings.words[e + kStateFixedWords];
      }
      // Broadcast: every ring that has room now, the rest in a later round.
      uvec2 sent = uvec2(cursors.words[cursor + kRouterWordSentLo], cursors.words[cursor + kRouterWordSentHi]);
      bool all = true;
      for (uint f = 0u; f < params.units; ++f) {
        uint bit = 1u << (f & 31u);
        if (((f < 32u ? sent.x : sent.y) & bit) != 0u) continue;
        uint ring = out_ring(i, f);
        if (!out_has_room(ring)) {
          all = false;
          continue;
        }
        uint dst = out_entry(ring);
        for (uint k = 0u; k < size; ++k) out_rings.words[dst + k] = in_rings.words[e + k];
        out_commit(ring);
        if (f < 32u) sent.x |= bit; else sent.y |= bit;
      }
      if (!all) {
        cursors.words[cursor + kRouterWordSentLo] = sent.x;
        cursors.words[cursor + kRouterWordSentHi] = sent.y;
        cursors.words[cursor + kRouterWordStalls] += 1u;
        return;
      }
      cursors.words[cursor + kRouterWordSentLo] = 0u;
      cursors.words[cursor + kRouterWordSentHi] = 0u;
      cursors.words[cursor + kRouterWordBroadcasts] += 1u;
    } else {
      cursors.words[cursor + kRouterWordDropped] += 1u;
    }
    pom_ring_commit_read(in_ring);
  }
}
