// Texture stage, part 1 of 2 (records/texture_records.h), run by rasterizer.comp's
// workgroup i for texture processor i after rasterizing (the ring between them is theirs
// alone, so one dispatch does both). Every round it takes records from rasterizer i's
// output ring in order, as long as the fragment rings they go to have room, which is the
// order a serial texture processor would send them in (the paper's second sort):
//   - a quad gets the next entry of ring (i, f) of the fragment processor f that owns it
//     and a wrapper slot: the app's shader (the next dispatch) shades the slot and writes
//     the quad's shaded record into the entry (fragment_wrapper.h);
//   - a NextR / barrier / state record goes into every ring (i, *) at once. One that
//     finds some rings full goes to the others and remembers which have it
//     (kTexWordSentLo / Hi): waiting for all n rings at once can deadlock with small rings,
//     as a fragment processor may wait on a ring this unit has not filled yet;
//   - the first record that does not fit, and everything after it, waits in the ring for
//     the next round (kTexWordStalls).
// At most B = batch_quads quads a round (the wrapper's slots).
//
// With pair_quads (a shader that samples cube maps: FragmentOutputLayout::simd_quad_pairs)
// the rasterizer emits llvmpipe's SIMD quad pairs together (left quad at a pixel x that is
// a multiple of 4, then its partner); the pair goes to slots 2k and 2k + 1, whose 8 lanes
// are one SIMD vector of lavapipe's compute shader, as the pair's lanes are one vector of
// its fragment shader; an uncovered partner is shaded for its neighbour's sake and sent
// nowhere. A left quad that would land on an odd slot gets an empty slot before it, and a
// pair waits until both quads fit. Lane 0 places them alone (gather_pairs).
//
// A quad naming no packet of the pass would make the shader read outside the primitive
// table; it is dropped and counted (kTexWordBadPacket). The shader's indirect dispatch is
// raised (atomicMax) to cover the highest slot filled.
//
// The 8 lanes (one SIMD vector of llvmpipe, and one subgroup: the includer enables the
// basic, ballot, shuffle and arithmetic subgroup extensions) take 8 consecutive records
// at a time: each quad's place in its owner's ring is its rank among the window's earlier
// quads of that owner, and the window is cut at the first quad whose ring has no room.
//
// The includer declares the buffers `batches` (uvec4 v[]: the staged wrapper quads),
// `wrapper` (uvec4 quads[]), `dispatch`, `schedule` and `frag_rings` (uvec4 v[]: ring
// (i, f) at (i * POM_GATHER_UNITS + f) * POM_GATHER_FRAG_RING_WORDS), and defines
// POM_GATHER_RINGS (the raster output rings' words, ring i at i * POM_GATHER_RING_STRIDE),
// POM_GATHER_CURSORS (the texture cursors' words), POM_GATHER_BATCH_QUADS,
// POM_GATHER_PACKET_COUNT, POM_GATHER_PAIR_QUADS, POM_GATHER_UNITS,
// POM_GATHER_UNITS_RECIPROCAL (float bits of 1 / n: records/small_division.h) and
// POM_GATHER_FRAG_RING_WORDS.
#ifndef POM_TEXTURE_GATHER_GLSL
#define POM_TEXTURE_GATHER_GLSL

#include "records/ring_layout.h"
#include "records/quad_records.h"
#include "records/fragment_records.h"
#include "records/texture_records.h"
#include "records/schedule_records.h"
#include "ring_control.glsl"
#include "loop_budget.glsl"
#include "records/small_division.h"

const uint kGatherLanes = 8u;
const uint kGatherNoOwner = 0xffffffffu;
#define FRAG_WORD(w) frag_rings.v[(w) >> 2][(w) & 3u]

uint g_gather_stride;  // pom_fragment_interleave_stride, once (its loop counts against the budget)
uint gather_owner(uint position) {
  return pom_owner_by(pom_unpack_x(position) / 2u, pom_unpack_y(position) / 2u, g_gather_stride, POM_GATHER_UNITS,
                      uintBitsToFloat(POM_GATHER_UNITS_RECIPROCAL));
}
uint gather_frag_ring(uint i, uint f) { return (i * POM_GATHER_UNITS + f) * POM_GATHER_FRAG_RING_WORDS; }

uint gather_ring_used(uint ring) {
  return pom_ring_occupancy(POM_GATHER_RINGS[ring + kRingWordWrite], POM_GATHER_RINGS[ring + kRingWordRead],
                            POM_GATHER_RINGS[ring + kRingWordCapacity]);
}

bool gather_broadcast_type(uint type) {
  return type == kRecordNextR || type == kRecordBarrierR || type == kRecordBarrierF || type == kRecordState;
}

// Lane 0: the record at raster-ring word `e` (`size` words) into every ring (i, f) that
// has room and lacks it; true when all n have it.
bool g_gather_broadcast_moved = false;
bool gather_broadcast(uint i, uint cursor, uint e, uint size) {
  uvec2 sent = uvec2(POM_GATHER_CURSORS[cursor + kTexWordSentLo], POM_GATHER_CURSORS[cursor + kTexWordSentHi]);
  bool all = true;
  for (uint f = 0u; f < POM_GATHER_UNITS; ++f) {
    uint bit = 1u << (f & 31u);
    if (((f < 32u ? sent.x : sent.y) & bit) != 0u) continue;
    uint ring = gather_frag_ring(i, f);
    RingControl control = pom_ring_control(frag_rings.v[pom_ring_control_element(ring)]);
    if (pom_ring_control_used(control) >= control.capacity) {
      all = false;
      continue;
    }
    uint dst = ring + pom_ring_entry_offset(control.write, control.capacity, control.entry_words);
    for (uint k = 0u; k < size; ++k) FRAG_WORD(dst + k) = POM_GATHER_RINGS[e + k];
    uint end = pom_ring_advance(control.write, control.capacity);
    FRAG_WORD(ring + kRingWordWrite) = end;
    FRAG_WORD(ring + kRingWordHighWater) =
        pom_ring_high_water(FRAG_WORD(ring + kRingWordHighWater), end, control.read, control.capacity);
    g_gather_broadcast_moved = true;
    if (f < 32u) sent.x |= bit; else sent.y |= bit;
  }
  POM_GATHER_CURSORS[cursor + kTexWordSentLo] = all ? 0u : sent.x;
  POM_GATHER_CURSORS[cursor + kTexWordSentHi] = all ? 0u : sent.y;
  if (all) POM_GATHER_CURSORS[cursor + kTexWordBroadcasts] += 1u;
  return all;
}

// Lane 0, pair_quads: the next free entry of ring (i, owner), taken (kGatherNoOwner: none);
// returns 1 + its word offset, or 0 without an owner.
uint gather_take_entry(uint i, uint owner) {
  if (owner == kGatherNoOwner) return 0u;
  uint ring = gather_frag_ring(i, owner);
  RingControl control = pom_ring_control(frag_rings.v[pom_ring_control_element(ring)]);
  uint dst = ring + pom_ring_entry_offset(control.write, control.capacity, control.entry_words);
  uint end = pom_ring_advance(control.write, control.capacity);
  FRAG_WORD(ring + kRingWordWrite) = end;
  FRAG_WORD(ring + kRingWordHighWater) =
      pom_ring_high_water(FRAG_WORD(ring + kRingWordHighWater), end, control.read, control.capacity);
  return 1u + dst;
}
uint gather_ring_room(uint i, uint owner) {
  if (owner == kGatherNoOwner) return 0xffffffffu;
  RingControl control = pom_ring_control(frag_rings.v[pom_ring_control_element(gather_frag_ring(i, owner))]);
  return control.capacity - pom_ring_control_used(control);
}

// The staged wrapper quad of a raster quad record at raster-ring word `e`.
uvec4 gather_wrapper_quad(uint e, uint entry) {
  uint header = POM_GATHER_RINGS[e];
  uvec4 q;
  q[kWrapperQuadPosition] = POM_GATHER_RINGS[e + kQuadWordPosition];
  q[kWrapperQuadSequence] = POM_GATHER_RINGS[e + kQuadWordSequence];
  q[kWrapperQuadFlags] = pom_header_flags(header) & (kQuadFlagCoverageMask | kQuadFlagFrontFacing);
  q[kWrapperQuadEntry] = entry;
  return q;
}

// Lane 0, pair_quads: one record at a time. Returns the slots staged (`quads`: the
// covered quads among them); *taken the raster records consumed, *stalled whether a
// record waits for room.
uint gather_pairs(uint i, uint cursor, out uint quads, out uint taken, out bool stalled) {
  uint ring = i * POM_GATHER_RING_STRIDE;
  uint first = i * POM_GATHER_BATCH_QUADS;
  uint count = 0u;
  quads = 0u;
  taken = 0u;
  stalled = false;
  uint fragments = 0u;
  uint used = gather_ring_used(ring);
  uint read = POM_GATHER_RINGS[ring + kRingWordRead];
  uint capacity = POM_GATHER_RINGS[ring + kRingWordCapacity];
  uint entry_words = POM_GATHER_RINGS[ring + kRingWordEntryWords];
  uint frag_entry_words = FRAG_WORD(gather_frag_ring(i, 0u) + kRingWordEntryWords);
  while (taken < used) {
    uint e = ring + pom_ring_entry_offset(pom_ring_advance_by(read, taken, capacity), capacity, entry_words);
    uint header = POM_GATHER_RINGS[e];
    uint type = pom_header_type(header);
    uint size = pom_header_size(header);
    // A pair, or one record's copy into every ring.
    if (!pom_loop_charge(type == kRecordQuad ? 4u : POM_GATHER_UNITS * (2u + min(size, entry_words)))) break;
    if (type == kRecordQuad && POM_GATHER_RINGS[e + kQuadWordSequence] < POM_GATHER_PACKET_COUNT) {
      bool left = (pom_unpack_x(POM_GATHER_RINGS[e + kQuadWordPosition]) & 2u) == 0u;
      uint n = left && taken + 1u < used ? 2u : 1u;  // a pair's left quad: its partner is the next entry
      if (left && n == 1u) break;                    // the partner is not in the ring yet
      uint e2 = ring + pom_ring_entry_offset(pom_ring_advance_by(read, taken + n - 1u, capacity), capacity, entry_words);
      uint pad = n == 2u ? (count & 1u) : 0u;
      if (count + pad + n > POM_GATHER_BATCH_QUADS) break;  // the rest waits for the next round
      uint c1 = pom_quad_coverage(header), c2 = pom_quad_coverage(POM_GATHER_RINGS[e2]);
      uint o1 = c1 != 0u ? gather_owner(POM_GATHER_RINGS[e + kQuadWordPosition]) : kGatherNoOwner;
      uint o2 = n == 2u && c2 != 0u ? gather_owner(POM_GATHER_RINGS[e2 + kQuadWordPosition]) : kGatherNoOwner;
      bool fits = o1 == o2 && o1 != kGatherNoOwner ? gather_ring_room(i, o1) >= 2u
                                                   : gather_ring_room(i, o1) >= 1u && gather_ring_room(i, o2) >= 1u;
      if (!fits) {
        stalled = true;
        break;
      }
      if (pad != 0u) {
        batches.v[first + count] = uvec4(0u);  // an empty slot: the pair starts on an even one
        count += 1u;
      }
      batches.v[first + count] = gather_wrapper_quad(e, gather_take_entry(i, o1));
      count += 1u;
      if (c1 != 0u) quads += 1u;
      fragments += uint(bitCount(c1));
      if (n == 2u) {
        if (pom_header_type(POM_GATHER_RINGS[e2]) == kRecordQuad) {
          batches.v[first + count] = gather_wrapper_quad(e2, gather_take_entry(i, o2));
          if (c2 != 0u) quads += 1u;
          fragments += uint(bitCount(c2));
        } else {
          batches.v[first + count] = uvec4(0u);  // not the partner the rasterizer promises
          POM_GATHER_CURSORS[cursor + kTexWordDropped] += 1u;
        }
        count += 1u;
      }
      taken += n;
    } else if (gather_broadcast_type(type) && size >= 1u && size <= frag_entry_words) {
      if (!gather_broadcast(i, cursor, e, size)) {
        stalled = true;
        break;
      }
      taken += 1u;
    } else {
      POM_GATHER_CURSORS[cursor + (type == kRecordQuad ? kTexWordBadPacket : kTexWordDropped)] += 1u;
      taken += 1u;
    }
  }
  POM_GATHER_CURSORS[cursor + kTexWordFragments] += fragments;
  return count;
}

// Every lane: records 8 at a time (header comment). Returns the slots staged and, in
// `quads`, the quads among them; *taken and *stalled as gather_pairs.
uint gather_records(uint i, uint cursor, uint lane, out uint quads, out uint taken, out bool stalled) {
  uint ring = i * POM_GATHER_RING_STRIDE;
  uint entry_words = POM_GATHER_RINGS[ring + kRingWordEntryWords];
  uint capacity = POM_GATHER_RINGS[ring + kRingWordCapacity];
  uint read = POM_GATHER_RINGS[ring + kRingWordRead];
  uint used = gather_ring_used(ring);
  uint frag_entry_words = FRAG_WORD(gather_frag_ring(i, 0u) + kRingWordEntryWords);
  uint first = i * POM_GATHER_BATCH_QUADS;
  uint count = 0u;  // slots staged
  taken = 0u;       // records consumed
  stalled = false;
  uint fragments = 0u;  // this lane's
  // Per window, uniformly: the window's loads, the rank and last-sender loops; or one
  // record's copy into every ring.
  uint window_iterations = 2u + 2u * kGatherLanes;
  while (taken < used) {
    uint room = POM_GATHER_BATCH_QUADS - count;
    uint e = ring + pom_ring_entry_offset(pom_ring_advance_by(read, taken + min(lane, kGatherLanes - 1u), capacity),
                                          capacity, entry_words);
    bool present = lane < used - taken;
    uint header = present ? POM_GATHER_RINGS[e] : 0u;
    uint type = pom_header_type(header);
    bool quad = present && type == kRecordQuad && POM_GATHER_RINGS[e + kQuadWordSequence] < POM_GATHER_PACKET_COUNT;
    uint not_quad = subgroupBallot(!quad).x;
    uint run = not_quad == 0u ? kGatherLanes : uint(findLSB(not_quad));  // quads from the first record on
    if (run != 0u && room == 0u) break;  // the round's slots are all taken: the rest waits
    uint window = min(run, room);
    uint first_size = min(subgroupBroadcast(pom_header_size(header), 0u), entry_words);
    if (!pom_loop_charge(window != 0u ? window_iterations : POM_GATHER_UNITS * (2u + first_size))) break;  // next round
    if (window == 0u) {
      // The first record is no quad: lane 0 broadcasts or drops it.
      bool done = true;
      if (lane == 0u) {
        uint size = pom_header_size(header);
        if (gather_broadcast_type(type) && size >= 1u && size <= frag_entry_words) {
          done = gather_broadcast(i, cursor, e, size);
        } else {
          POM_GATHER_CURSORS[cursor + (type == kRecordQuad ? kTexWordBadPacket : kTexWordDropped)] += 1u;
        }
      }
      if (subgroupBroadcast(done ? 1u : 0u, 0u) == 0u) {
        stalled = true;
        break;
      }
      taken += 1u;
      continue;
    }
    // Quads in lanes [0, window): ranks per owner, the cut at the first without room.
    uint owner = lane < window ? gather_owner(POM_GATHER_RINGS[e + kQuadWordPosition]) : kGatherNoOwner;
    uint rank = 0u;
    for (uint k = 0u; k < kGatherLanes - 1u; ++k) {
      uint other = subgroupShuffle(owner, k);
      if (k < lane && other == owner) rank += 1u;
    }
    uint fring = owner != kGatherNoOwner ? gather_frag_ring(i, owner) : 0u;
    RingControl control = RingControl(0u, 0u, 1u, 0u);
    if (owner != kGatherNoOwner) control = pom_ring_control(frag_rings.v[pom_ring_control_element(fring)]);
    bool no_room = owner != kGatherNoOwner && rank >= control.capacity - pom_ring_control_used(control);
    uint full = subgroupBallot(no_room).x;
    uint cut = full == 0u ? window : min(window, uint(findLSB(full)));
    if (lane < cut) {
      uint position = pom_ring_advance_by(control.write, rank, control.capacity);
      uint dst = fring + pom_ring_entry_offset(position, control.capacity, control.entry_words);
      batches.v[first + count + lane] = gather_wrapper_quad(e, 1u + dst);
      fragments += uint(bitCount(pom_quad_coverage(header)));
    }
    // The last taker of each ring publishes its new write position.
    bool last = lane < cut;
    for (uint k = 1u; k < kGatherLanes; ++k) {
      uint other = subgroupShuffle(owner, k);
      if (k > lane && k < cut && other == owner) last = false;
    }
    if (last) {
      uint end = pom_ring_advance_by(control.write, rank + 1u, control.capacity);
      FRAG_WORD(fring + kRingWordWrite) = end;
      FRAG_WORD(fring + kRingWordHighWater) =
          pom_ring_high_water(FRAG_WORD(fring + kRingWordHighWater), end, control.read, control.capacity);
    }
    // The next window reads the write positions these lanes published.
    memoryBarrierBuffer();
    barrier();
    count += cut;
    taken += cut;
    if (cut < window) {
      stalled = true;
      break;
    }
  }
  quads = count;  // the rasterizer sends covered quads only without pair_quads
  fragments = subgroupAdd(fragments);
  if (lane == 0u) POM_GATHER_CURSORS[cursor + kTexWordFragments] += fragments;
  return count;
}

// Every lane of workgroup i: texture processor i's round.
void gather_unit(uint i, uint lane) {
  uint cursor = i * kTextureCursorWords;
  // The group's loop count so far is lane 0's (it charged for the rasterizer's lanes):
  // every lane charges the gather's loop from it, so they stop together.
  pom_loop_spent = subgroupBroadcast(pom_loop_spent, 0u);
  g_gather_stride = pom_fragment_interleave_stride(POM_GATHER_UNITS);
  // The rasterizer's lanes wrote the ring entries the lanes read now.
  memoryBarrierBuffer();
  barrier();
  uint count = 0u, quads = 0u, taken = 0u;
  bool stalled = false;
  if (POM_GATHER_PAIR_QUADS != 0u) {
    if (lane == 0u) count = gather_pairs(i, cursor, quads, taken, stalled);
    count = subgroupBroadcast(count, 0u);
    quads = subgroupBroadcast(quads, 0u);
  } else {
    count = gather_records(i, cursor, lane, quads, taken, stalled);
  }
  if (lane == 0u) {
    uint ring = i * POM_GATHER_RING_STRIDE;
    if (taken != 0u) {
      POM_GATHER_RINGS[ring + kRingWordRead] =
          pom_ring_advance_by(POM_GATHER_RINGS[ring + kRingWordRead], taken, POM_GATHER_RINGS[ring + kRingWordCapacity]);
    }
    if (taken != 0u || g_gather_broadcast_moved) schedule.words[kScheduleProgress] = 1u;  // records moved
    if (stalled) POM_GATHER_CURSORS[cursor + kTexWordStalls] += 1u;
    POM_GATHER_CURSORS[cursor + kTexWordQuads] += quads;
    if (taken != 0u) POM_GATHER_CURSORS[cursor + kTexWordBatches] += 1u;
  }
  if (count == 0u) return;
  // The round's wrapper slots, after those of the texture processors before it (an even
  // number each, keeping quad pairs on one SIMD vector): the shader's dispatch covers the
  // quads gathered, not n whole batches.
  uint slots = (count + 1u) & ~1u;
  uint base = 0u;
  if (lane == 0u) base = atomicAdd(dispatch.words[kDispatchWordSlots], slots);
  base = subgroupBroadcast(base, 0u);
  // Each lane reads the staged quads other lanes wrote.
  memoryBarrierBuffer();
  barrier();
  uint first = i * POM_GATHER_BATCH_QUADS;
  for (uint k = lane; k < slots; k += kGatherLanes) wrapper.quads[base + k] = k < count ? batches.v[first + k] : uvec4(0u);
  if (lane == 0u) atomicMax(dispatch.words[0], pom_texture_groups(base + slots));
}

#endif  // POM_TEXTURE_GATHER_GLSL
