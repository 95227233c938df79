// Texture stage, part 1 of 3 (records/texture_records.h), run by rasterizer.comp's
// workgroup i for texture processor i after rasterizing (the ring between them is theirs
// alone, so one dispatch does both). When its batch is empty it pops up to B records
// (B = batch_quads) from rasterizer i's output ring in order into the batch: quad records
// become wrapper quads for the app's fragment shader at the batch's wrapper slots,
// NextR / barrier / state records keep their place in the batch so that texture_route
// sends everything in stream order. A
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
// The 8 lanes (one SIMD vector of llvmpipe, and one subgroup: the includer enables the
// basic, ballot and arithmetic subgroup extensions) copy 8 consecutive records at a time,
// each to its slot after the kept records before it (a subgroup prefix sum, where shared
// memory would cost a loop over the lanes per access); quad pairs are placed by lane 0
// alone (gather_pairs), as they need the padding decisions in order.
//
// The includer declares the buffers `batches`, `wrapper` (uvec4 quads[]), `dispatch` and
// `schedule`, and defines POM_GATHER_RINGS (the raster output rings' words, ring i at
// i * POM_GATHER_RING_STRIDE), POM_GATHER_CURSORS (the texture cursors' words),
// POM_GATHER_BATCH_QUADS, POM_GATHER_PACKET_COUNT and POM_GATHER_PAIR_QUADS.
#ifndef POM_TEXTURE_GATHER_GLSL
#define POM_TEXTURE_GATHER_GLSL

#include "records/ring_layout.h"
#include "records/quad_records.h"
#include "records/texture_records.h"
#include "records/schedule_records.h"
#include "loop_budget.glsl"

const uint kGatherLanes = 8u;

// The raster output ring's operations (ring_access.glsl serves the primitive rings).
uint gather_ring_used(uint ring) {
  return pom_ring_occupancy(POM_GATHER_RINGS[ring + kRingWordWrite], POM_GATHER_RINGS[ring + kRingWordRead],
                            POM_GATHER_RINGS[ring + kRingWordCapacity]);
}
uint gather_ring_read_entry(uint ring) {
  return ring + pom_ring_entry_offset(POM_GATHER_RINGS[ring + kRingWordRead], POM_GATHER_RINGS[ring + kRingWordCapacity],
                                     POM_GATHER_RINGS[ring + kRingWordEntryWords]);
}
void gather_ring_commit_read(uint ring) {
  POM_GATHER_RINGS[ring + kRingWordRead] =
      pom_ring_advance(POM_GATHER_RINGS[ring + kRingWordRead], POM_GATHER_RINGS[ring + kRingWordCapacity]);
}

// Lane 0, pair_quads: one record at a time, padding a left quad onto an even entry (the
// batch's wrapper slots start at an even slot). Returns the records in the batch, and in
// `quads` its covered quads.
uint gather_pairs(uint i, uint cursor, out uint quads) {
  uint ring = i * POM_GATHER_RING_STRIDE;
  uint entry_words = min(POM_GATHER_RINGS[ring + kRingWordEntryWords], kBatchEntryWords);
  uint first = i * POM_GATHER_BATCH_QUADS;
  uint count = 0u;
  quads = 0u;
  uint fragments = 0u;
  while (count < POM_GATHER_BATCH_QUADS && gather_ring_used(ring) > 0u) {
    uint e = gather_ring_read_entry(ring);
    uint header = POM_GATHER_RINGS[e];
    uint type = pom_header_type(header);
    uint size = pom_header_size(header);
    if (type == kRecordQuad && (pom_unpack_x(POM_GATHER_RINGS[e + kQuadWordPosition]) & 2u) == 0u) {
      // A pair's left quad: its partner is the next entry (emitted together).
      uint pad = count & 1u;
      if (count + pad + 2u > POM_GATHER_BATCH_QUADS || gather_ring_used(ring) < 2u) break;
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
      if (POM_GATHER_RINGS[e + kQuadWordSequence] >= POM_GATHER_PACKET_COUNT) {
        POM_GATHER_CURSORS[cursor + kTexWordBadPacket] += 1u;
      } else {
        for (uint k = 0u; k < kQuadWords; ++k) batches.words[dst + k] = POM_GATHER_RINGS[e + k];
        uint coverage = pom_quad_coverage(header);
        if (coverage != 0u) quads += 1u;  // an uncovered pair partner is shaded, not counted
        fragments += uint(bitCount(coverage));
        count += 1u;
      }
    } else if ((type == kRecordNextR || type == kRecordBarrierR || type == kRecordBarrierF || type == kRecordState) &&
               size >= 1u && size <= entry_words) {
      for (uint k = 0u; k < size; ++k) batches.words[dst + k] = POM_GATHER_RINGS[e + k];
      count += 1u;
    } else {
      POM_GATHER_CURSORS[cursor + kTexWordDropped] += 1u;
    }
    gather_ring_commit_read(ring);
    schedule.words[kScheduleProgress] = 1u;  // a record moved (dropped ones too)
  }
  POM_GATHER_CURSORS[cursor + kTexWordQuads] += quads;
  POM_GATHER_CURSORS[cursor + kTexWordFragments] += fragments;
  return count;
}

// Every lane: records 8 at a time, each lane copying one to its entry after the kept
// records before it (a prefix count). Returns the records in the batch, and in `quads`
// the quads among them (the same in every lane).
uint gather_records(uint i, uint cursor, uint lane, out uint quads) {
  uint ring = i * POM_GATHER_RING_STRIDE;
  uint entry_words = min(POM_GATHER_RINGS[ring + kRingWordEntryWords], kBatchEntryWords);
  uint capacity = POM_GATHER_RINGS[ring + kRingWordCapacity];
  uint read = POM_GATHER_RINGS[ring + kRingWordRead];
  uint used = gather_ring_used(ring);
  uint first = i * POM_GATHER_BATCH_QUADS;
  uint count = 0u;  // records in the batch
  uint taken = 0u;  // records popped
  quads = 0u;  // this lane's, until the end
  uint fragments = 0u;
  // Per window, uniformly: the window, a record's copy and the prefix count.
  while (count < POM_GATHER_BATCH_QUADS && taken < used && pom_loop_charge(1u + entry_words + kGatherLanes)) {
    uint window = min(kGatherLanes, min(used - taken, POM_GATHER_BATCH_QUADS - count));  // each keeps at most one entry
    uint e = ring + pom_ring_entry_offset(pom_ring_advance_by(read, taken + min(lane, window - 1u), capacity), capacity,
                                          POM_GATHER_RINGS[ring + kRingWordEntryWords]);
    uint header = POM_GATHER_RINGS[e];
    uint type = pom_header_type(header);
    uint size = pom_header_size(header);
    bool quad = type == kRecordQuad;
    bool known = type == kRecordNextR || type == kRecordBarrierR || type == kRecordBarrierF || type == kRecordState;
    bool keep = lane < window &&
                (quad ? POM_GATHER_RINGS[e + kQuadWordSequence] < POM_GATHER_PACKET_COUNT : known && size >= 1u && size <= entry_words);
    uint before = subgroupExclusiveAdd(keep ? 1u : 0u);
    uint kept = subgroupAdd(keep ? 1u : 0u);
    if (keep) {
      uint dst = (first + count + before) * kBatchEntryWords;
      uint words = quad ? kQuadWords : size;
      for (uint k = 0u; k < words; ++k) batches.words[dst + k] = POM_GATHER_RINGS[e + k];
      if (quad) {
        quads += 1u;  // the rasterizer sends covered quads only without pair_quads
        fragments += uint(bitCount(pom_quad_coverage(header)));
      }
    } else if (lane < window) {
      atomicAdd(POM_GATHER_CURSORS[cursor + (quad ? kTexWordBadPacket : kTexWordDropped)], 1u);
    }
    count += kept;
    taken += window;
  }
  quads = subgroupAdd(quads);
  fragments = subgroupAdd(fragments);
  if (lane == 0u) {
    POM_GATHER_CURSORS[cursor + kTexWordQuads] += quads;
    POM_GATHER_CURSORS[cursor + kTexWordFragments] += fragments;
    if (taken != 0u) {
      POM_GATHER_RINGS[ring + kRingWordRead] = pom_ring_advance_by(read, taken, capacity);
      schedule.words[kScheduleProgress] = 1u;  // records moved (dropped ones too)
    }
  }
  return count;
}

// Every lane of workgroup i: texture processor i's gather, when its batch is empty.
void gather_unit(uint i, uint lane) {
  uint cursor = i * kTextureCursorWords;
  if (POM_GATHER_CURSORS[cursor + kTexWordBatchState] != kBatchEmpty) return;
  // The group's loop count so far is lane 0's (it charged for the rasterizer's lanes):
  // every lane charges the gather's loop from it, so they stop together.
  pom_loop_spent = subgroupBroadcast(pom_loop_spent, 0u);
  // The rasterizer's lanes wrote the ring entries the lanes read now.
  memoryBarrierBuffer();
  barrier();
  uint count = 0u, quads = 0u;
  if (POM_GATHER_PAIR_QUADS != 0u) {
    if (lane == 0u) count = gather_pairs(i, cursor, quads);
    count = subgroupBroadcast(count, 0u);
    quads = subgroupBroadcast(quads, 0u);
  } else {
    count = gather_records(i, cursor, lane, quads);
  }
  if (count == 0u) return;
  // The batch's wrapper slots, after those of the batches gathered before it this round
  // (an even number each, keeping quad pairs on one SIMD vector): the shader's dispatch
  // covers the quads gathered, not n whole batches.
  uint base = 0u;
  if (lane == 0u && quads != 0u) base = atomicAdd(dispatch.words[kDispatchWordSlots], (count + 1u) & ~1u);
  base = subgroupBroadcast(base, 0u);
  // Each lane reads entries other lanes wrote.
  memoryBarrierBuffer();
  barrier();
  uint first = i * POM_GATHER_BATCH_QUADS;
  if (quads != 0u)
    for (uint k = lane; k < count; k += kGatherLanes) {
      uint e = (first + k) * kBatchEntryWords;
      uint header = batches.words[e];
      if (pom_header_type(header) != kRecordQuad) continue;
      uint position = batches.words[e + kQuadWordPosition];
      wrapper.quads[base + k] =
          uvec4(pom_unpack_x(position), pom_unpack_y(position), batches.words[e + kQuadWordSequence], pom_quad_coverage(header));
    }
  if (lane != 0u) return;
  POM_GATHER_CURSORS[cursor + kTexWordBatchState] = kBatchGathered;
  POM_GATHER_CURSORS[cursor + kTexWordBatchCount] = count;
  POM_GATHER_CURSORS[cursor + kTexWordBatchNext] = 0u;
  POM_GATHER_CURSORS[cursor + kTexWordShadeBase] = base;
  POM_GATHER_CURSORS[cursor + kTexWordBatches] += 1u;
  if (quads != 0u) atomicMax(dispatch.words[0], pom_texture_groups(base + count));
}

#endif  // POM_TEXTURE_GATHER_GLSL
