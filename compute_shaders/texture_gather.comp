// Texture stage, part 1 of 3 (records/texture_records.h): workgroup i is texture
// processor i. When its batch is empty it pops up to B records (B = batch_quads) from
// rasterizer i's output ring in order into the batch: quad records become wrapper quads
// at slot i * B + k for the app's fragment shader, NextR / barrier / state records keep
// their place in the batch so that texture_route sends everything in stream order. A
// non-empty batch (still being sent) is left alone: the unit takes new work only once the
// previous batch is out, which keeps the order of its output.
//
// With pair_quads (a shader that samples cube maps: FragmentOutputLayout::simd_quad_pairs)
// the rasterizer emits llvmpipe's SIMD quad pairs together (left quad at a pixel x that is
// a multiple of 4, then its partner); the pair goes to slots 2k and 2k + 1, whose 8 lanes
// are one SIMD vector of lavapipe's compute shader, as the pair's lanes are one vector of
// its fragment shader. A left quad that would land on an odd slot gets a kRecordPadding
// entry before it, and a pair that does not fit the batch (or the loop budget) waits.
//
// A quad naming no packet of the pass would make the shader read outside the primitive
// table; it is dropped and counted (kTexWordBadPacket). The shader's indirect dispatch is
// raised (atomicMax) to cover the highest slot filled.
//
// The 8 lanes (one SIMD vector of llvmpipe) copy 8 consecutive records at a time, each to
// its slot after the kept records before it (a prefix count); quad pairs are placed by
// lane 0 alone (gather_pairs), as they need the padding decisions in order.
//
// Bindings: 0 raster output rings (ring i at i * in_ring_words), 1 batches, 2 cursors
// (kTextureCursorWords per unit), 3 wrapper quad list, 4 indirect dispatch arguments,
// 5 the schedule (records/schedule_records.h: progress of the round).
#version 450
#extension GL_GOOGLE_include_directive : require

layout(local_size_x = 8) in;

layout(std430, binding = 0) buffer InRings { uint words[]; } in_rings;
layout(std430, binding = 1) buffer Batches { uint words[]; } batches;
layout(std430, binding = 2) buffer Cursors { uint words[]; } cursors;
layout(std430, binding = 3) buffer WrapperQuads { uvec4 quads[]; } wrapper;
layout(std430, binding = 4) buffer Dispatch { uint words[]; } dispatch;
layout(std430, binding = 5) buffer Schedule { uint words[]; } schedule;  // records/schedule_records.h

layout(push_constant) uniform Params {
  uint units;
  uint in_ring_words;
  uint batch_quads;   // B
  uint packet_count;  // packets of the pass (primitive-table entries)
  uint pair_quads;    // 1: place quad pairs at even slots (above)
} params;

#define POM_RING_WORDS in_rings.words
#include "ring_access.glsl"
#include "records/ring_records.h"
#include "records/quad_records.h"
#include "records/texture_records.h"
#include "records/schedule_records.h"
#include "loop_budget.glsl"

const uint kLanes = 8u;
shared uint s_kept[kLanes];  // lane L keeps its record in the batch
shared uint s_count;         // records in the batch
shared uint s_quads;         // covered quads in the batch
shared uint s_base;          // the batch's first wrapper slot

// Lane 0, pair_quads: one record at a time, padding a left quad onto an even entry (the
// batch's wrapper slots start at an even slot). Returns the records in the batch.
uint gather_pairs(uint i, uint cursor) {
  uint ring = i * params.in_ring_words;
  uint entry_words = min(in_rings.words[ring + kRingWordEntryWords], kBatchEntryWords);
  uint first = i * params.batch_quads;
  uint count = 0u;
  uint quads = 0u;
  uint fragments = 0u;
  while (count < params.batch_quads && pom_ring_used(ring) > 0u) {
    uint e = pom_ring_read_entry(ring);
    uint header = in_rings.words[e];
    uint type = pom_header_type(header);
    uint size = pom_header_size(header);
    if (type == kRecordQuad && (pom_unpack_x(in_rings.words[e + kQuadWordPosition]) & 2u) == 0u) {
      // A pair's left quad: its partner is the next entry (emitted together).
      uint pad = count & 1u;
      if (count + pad + 2u > params.batch_quads || pom_ring_used(ring) < 2u) break;
      if (!pom_loop_charge(2u * (1u + max(size, kQuadWords)) + pad)) break;
      if (pad != 0u) {
        batches.words[(first + count) * kBatchEntryWords] = pom_make_header(kRecordPadding, 1u, 0u);
        count += 1u;
      }
    } else if (!pom_loop_charge(1u + max(size, kQuadWords))) {
      break;  // the rest waits for the next batch
    }
    uint dst = (first + count) * kBatchEntryWords;
    if (type == kRecordQuad) {
      if (in_rings.words[e + kQuadWordSequence] >= params.packet_count) {
        cursors.words[cursor + kTexWordBadPacket] += 1u;
      } else {
        for (uint k = 0u; k < kQuadWords; ++k) batches.words[dst + k] = in_rings.words[e + k];
        uint coverage = pom_quad_coverage(header);
        if (coverage != 0u) quads += 1u;  // an uncovered pair partner is shaded, not counted
        fragments += uint(bitCount(coverage));
        count += 1u;
      }
    } else if ((type == kRecordNextR || type == kRecordBarrierR || type == kRecordBarrierF || type == kRecordState) &&
               size >= 1u && size <= entry_words) {
      for (uint k = 0u; k < size; ++k) batches.words[dst + k] = in_rings.words[e + k];
      count += 1u;
    } else {
      cursors.words[cursor + kTexWordDropped] += 1u;
    }
    pom_ring_commit_read(ring);
    schedule.words[kScheduleProgress] = 1u;  // a record moved (dropped ones too)
  }
  cursors.words[cursor + kTexWordQuads] += quads;
  cursors.words[cursor + kTexWordFragments] += fragments;
  s_quads = quads;
  return count;
}

// Ring position `position` moved on by `k` (k <= capacity).
uint position_after(uint position, uint k, uint capacity) {
  uint p = position + k;
  return p >= 2u * capacity ? p - 2u * capacity : p;
}

// Every lane: records 8 at a time, each lane copying one to its entry after the kept
// records before it (a prefix count). Returns the records in the batch.
uint gather_records(uint i, uint cursor, uint lane) {
  uint ring = i * params.in_ring_words;
  uint entry_words = min(in_rings.words[ring + kRingWordEntryWords], kBatchEntryWords);
  uint capacity = pom_ring_capacity(ring);
  uint read = in_rings.words[ring + kRingWordRead];
  uint used = pom_ring_used(ring);
  uint first = i * params.batch_quads;
  uint count = 0u;  // records in the batch
  uint taken = 0u;  // records popped
  uint quads = 0u;  // this lane's
  uint fragments = 0u;
  // Per window, uniformly: the window, a record's copy and the prefix count.
  while (count < params.batch_quads && taken < used && pom_loop_charge(1u + kBatchEntryWords + kLanes)) {
    uint window = min(kLanes, min(used - taken, params.batch_quads - count));  // each keeps at most one entry
    uint e = ring + kRingWordEntries +
             pom_ring_slot(position_after(read, taken + min(lane, window - 1u), capacity), capacity) *
                 in_rings.words[ring + kRingWordEntryWords];
    uint header = in_rings.words[e];
    uint type = pom_header_type(header);
    uint size = pom_header_size(header);
    bool quad = type == kRecordQuad;
    bool known = type == kRecordNextR || type == kRecordBarrierR || type == kRecordBarrierF || type == kRecordState;
    bool keep = lane < window &&
                (quad ? in_rings.words[e + kQuadWordSequence] < params.packet_count : known && size >= 1u && size <= entry_words);
    s_kept[lane] = keep ? 1u : 0u;
    barrier();
    uint before = 0u, kept = 0u;
    for (uint k = 0u; k < kLanes; ++k) {
      if (k < lane) before += s_kept[k];
      kept += s_kept[k];
    }
    if (keep) {
      uint dst = (first + count + before) * kBatchEntryWords;
      uint words = quad ? kQuadWords : size;
      for (uint k = 0u; k < words; ++k) batches.words[dst + k] = in_rings.words[e + k];
      if (quad) {
        quads += 1u;  // the rasterizer sends covered quads only without pair_quads
        fragments += uint(bitCount(pom_quad_coverage(header)));
      }
    } else if (lane < window) {
      atomicAdd(cursors.words[cursor + (quad ? kTexWordBadPacket : kTexWordDropped)], 1u);
    }
    count += kept;
    taken += window;
    barrier();  // s_kept is written again by the next window
  }
  if (quads != 0u) {
    atomicAdd(cursors.words[cursor + kTexWordQuads], quads);
    atomicAdd(cursors.words[cursor + kTexWordFragments], fragments);
    atomicAdd(s_quads, quads);
  }
  if (lane == 0u && taken != 0u) {
    in_rings.words[ring + kRingWordRead] = position_after(read, taken, capacity);
    schedule.words[kScheduleProgress] = 1u;  // records moved (dropped ones too)
  }
  return count;
}

void main() {
  uint i = gl_WorkGroupID.x;
  if (i >= params.units) return;  // uniform across the workgroup
  uint lane = gl_LocalInvocationID.x;
  uint cursor = i * kTextureCursorWords;
  if (cursors.words[cursor + kTexWordBatchState] != kBatchEmpty) return;
  if (lane == 0u) s_quads = 0u;
  barrier();
  if (params.pair_quads != 0u) {
    if (lane == 0u) s_count = gather_pairs(i, cursor);
  } else {
    uint count = gather_records(i, cursor, lane);
    if (lane == 0u) s_count = count;
  }
  barrier();
  uint count = s_count;
  if (count == 0u) return;
  // The batch's wrapper slots, after those of the batches gathered before it this round
  // (an even number each, keeping quad pairs on one SIMD vector): the shader's dispatch
  // covers the quads gathered, not n whole batches.
  if (lane == 0u)
    s_base = s_quads == 0u ? 0u : atomicAdd(dispatch.words[kDispatchWordSlots], (count + 1u) & ~1u);
  barrier();
  uint base = s_base;
  uint first = i * params.batch_quads;
  if (s_quads != 0u)
    for (uint k = lane; k < count; k += kLanes) {
      uint e = (first + k) * kBatchEntryWords;
      uint header = batches.words[e];
      if (pom_header_type(header) != kRecordQuad) continue;
      uint position = batches.words[e + kQuadWordPosition];
      wrapper.quads[base + k] =
          uvec4(pom_unpack_x(position), pom_unpack_y(position), batches.words[e + kQuadWordSequence], pom_quad_coverage(header));
    }
  if (lane != 0u) return;
  cursors.words[cursor + kTexWordBatchState] = kBatchGathered;
  cursors.words[cursor + kTexWordBatchCount] = count;
  cursors.words[cursor + kTexWordBatchNext] = 0u;
  cursors.words[cursor + kTexWordShadeBase] = base;
  cursors.words[cursor + kTexWordBatches] += 1u;
  if (s_quads != 0u) atomicMax(dispatch.words[0], pom_texture_groups(base + count));
}
