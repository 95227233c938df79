// The rasterizer kernel (DESIGN.md sections 1-3; issue 5 item 3): workgroup i is
// rasterizer i. It consumes its input ring(s) of records from the geometry stage
// (records/ring_records.h, one record per ring entry) in order, scan-converts every
// primitive packet within its box into 2x2 quads aligned to even pixel coordinates with a
// 4-bit coverage mask (records/quad_records.h), and passes NextR, barriers and small state
// commands on unchanged into its output ring, so the records downstream keep the order of
// the input. It stops when the output ring is full and resumes in the next round from the
// cursor it keeps in device memory (mid-primitive included). No spinning: it returns when
// its input is empty, its output full or its loop budget spent (loop_budget.glsl).
//
// Coverage follows llvmpipe exactly because the packet carries llvmpipe's setup: a pixel
// (x, y) is covered when it lies in the packet's box (already the primitive's bounding
// box intersected with the draw region; clamped again to the framebuffer here as a guard)
// and all 4 edge functions c - dcdx*x + dcdy*y are > 0 in 64-bit arithmetic (the top-left
// rule is folded into c by setup). Triangles, lines and points are the same loop.
//
// Input rings: the network of (geometry source, rasterizer) pairs, ring (s, r) at word
// offset (s * rasterizers + r) * in_ring_words (runtime/rings/ring_network.h). Output
// rings: ring r at r * out_ring_words; entries of at least kRasterOutputMinEntryWords.
#version 450
#extension GL_GOOGLE_include_directive : require

// One SIMD vector of llvmpipe (8 lanes of 32 bits): a workgroup larger than its vector
// runs as several coroutines that switch at every barrier, which cost about 5 us a
// primitive at 64 lanes (tiny_triangles: 108 of 197 ms); the lanes take a chunk's quads
// in turns instead.
layout(local_size_x = 8) in;

layout(std430, binding = 0) buffer InRings { uint words[]; } in_rings;
layout(std430, binding = 1) buffer OutRings { uint words[]; } out_rings;
layout(std430, binding = 2) buffer Cursors { uint words[]; } cursors;  // kRasterCursorWords each
layout(std430, binding = 3) buffer Schedule { uint words[]; } schedule;  // records/schedule_records.h

layout(push_constant) uniform Params {
  uint rasterizers;
  uint sources;
  uint in_ring_words;
  uint out_ring_words;
  uint width;   // framebuffer, pixels
  uint height;
  uint pair_quads;  // 1: emit the quads of llvmpipe's SIMD pairs together (see emit)
} params;

#define POM_RING_WORDS in_rings.words
#include "ring_access.glsl"
#include "records/ring_records.h"
#include "records/quad_records.h"
#include "records/schedule_records.h"
#include "rasterizer_edge.glsl"
#include "loop_budget.glsl"

const uint kLanes = 8u;
const uint kQuadsPerLane = 8u;
const uint kChunk = kLanes * kQuadsPerLane;  // quads of a primitive evaluated per pass
const uint kActionStop = 0u;
const uint kActionChunk = 1u;   // evaluate quads [s_chunk, s_chunk + kChunk) of the current primitive
const uint kActionRecord = 2u;  // lane 0 handled a non-primitive record; look again

// Decisions of lane 0 and the current primitive, shared with the other lanes.
shared uint s_action;
shared uint s_chunk;
shared uint s_total;  // quads in the primitive's box
shared uint s_cols;   // quads per row
shared ivec2 s_quad0;  // top-left pixel of quad 0 (even)
shared ivec4 s_box;    // x0, y0, x1, y1 inclusive
shared uvec2 s_c[4];
shared ivec2 s_step[4];  // dcdx, dcdy
shared uint s_masks[kChunk];

// Output ring operations (ring_access.glsl serves the input buffer).
uint out_capacity(uint ring) { return out_rings.words[ring + kRingWordCapacity]; }
uint out_free(uint ring) {
  uint cap = out_capacity(ring);
  return cap - pom_ring_occupancy(out_rings.words[ring + kRingWordWrite], out_rings.words[ring + kRingWordRead], cap);
}
// Publishes the write position and raises the ring's high-water mark.
void out_publish(uint ring, uint position) {
  out_rings.words[ring + kRingWordWrite] = position;
  out_rings.words[ring + kRingWordHighWater] = pom_ring_high_water(
      out_rings.words[ring + kRingWordHighWater], position, out_rings.words[ring + kRingWordRead], out_capacity(ring));
}
uint out_entry(uint ring, uint position) {
  return ring + kRingWordEntries + pom_ring_slot(position, out_capacity(ring)) * out_rings.words[ring + kRingWordEntryWords];
}

uint in_ring_of(uint source, uint r) { return (source * params.rasterizers + r) * params.in_ring_words; }

// This round moved a record (schedule_records.h).
void report_progress() { schedule.words[kScheduleProgress] = 1u; }

// Upper bound of the loop iterations of one pass of main's loop in any lane's invocation
// group (loop_budget.glsl; the loop is uniform, lane 0 decides): decide's search of the
// sources, plane copy and record copy, quad_mask's loops, emit's loops over the chunk
// (at most kChunk passes of the outer one and kChunk of the inner one in all); quad_mask
// runs kQuadsPerLane times in each lane.
uint round_iterations(uint out_ring) {
  return 1u + params.sources + kPrimPlaneCount + out_rings.words[out_ring + kRingWordEntryWords] +
         kQuadsPerLane * (1u + 4u * (1u + kPrimPlaneCount)) + 2u * kChunk;
}

// Lane 0: look at the next input record and decide what the workgroup does.
uint decide(uint r, uint cursor, uint out_ring) {
  if (!pom_loop_charge(round_iterations(out_ring))) return kActionStop;  // resumes in the next round
  uint source = cursors.words[cursor + kCursorWordSource];
  uint ring = in_ring_of(source, r);
  if (pom_ring_used(ring) == 0u) {
    // Several geometry sources: take the next one with work, at a record boundary.
    bool found = false;
    for (uint k = 1u; k < params.sources; ++k) {
      uint s = (source + k) % params.sources;
      if (pom_ring_used(in_ring_of(s, r)) > 0u) {
        source = s;
        found = true;
        break;
      }
    }
    if (!found) return kActionStop;
    cursors.words[cursor + kCursorWordSource] = source;
    ring = in_ring_of(source, r);
  }
  if (out_free(out_ring) == 0u) {
    cursors.words[cursor + kCursorWordStalls] += 1u;
    return kActionStop;
  }

  uint entry = pom_ring_read_entry(ring);
  uint header = in_rings.words[entry];
  uint type = pom_header_type(header);
  uint size = pom_header_size(header);
  if (type == kRecordPrimitive) {
    uint bmin = in_rings.words[entry + kPrimWordBoxMin];
    uint bmax = in_rings.words[entry + kPrimWordBoxMax];
    ivec4 box = ivec4(int(pom_unpack_x(bmin)), int(pom_unpack_y(bmin)), int(pom_unpack_x(bmax)), int(pom_unpack_y(bmax)));
    box.z = min(box.z, int(params.width) - 1);
    box.w = min(box.w, int(params.height) - 1);
    uint chunk = cursors.words[cursor + kCursorWordQuad];
    if (box.z < box.x || box.w < box.y) {
      pom_ring_commit_read(ring);
      cursors.words[cursor + kCursorWordQuad] = 0u;
      cursors.words[cursor + kCursorWordPrimitives] += 1u;
      report_progress();
      return kActionRecord;
    }
    // With pair_quads the columns start at a multiple of 4 pixels and come in pairs.
    ivec2 quad0 = box.xy & ivec2(params.pair_quads != 0u ? ~3 : ~1, ~1);
    uint cols = uint((box.z - quad0.x) >> 1) + 1u;
    if (params.pair_quads != 0u) cols = (cols + 1u) & ~1u;
    uint rows = uint((box.w - quad0.y) >> 1) + 1u;
    s_box = box;
    s_quad0 = quad0;
    s_cols = cols;
    s_total = cols * rows;
    s_chunk = chunk;
    for (uint p = 0u; p < kPrimPlaneCount; ++p) {
      uint w = entry + kPrimWordPlanes + p * kPlaneWords;
      s_c[p] = uvec2(in_rings.words[w], in_rings.words[w + 1u]);
      s_step[p] = ivec2(int(in_rings.words[w + 2u]), int(in_rings.words[w + 3u]));
    }
    return kActionChunk;
  }

  // NextR, barriers, state and anything else: pass on what fits an output entry.
  uint entry_words = out_rings.words[out_ring + kRingWordEntryWords];
  bool known = type == kRecordNextR || type == kRecordBarrierR || type == kRecordBarrierF || type == kRecordState;
  if (known && size >= 1u && size <= entry_words) {
    uint position = out_rings.words[out_ring + kRingWordWrite];
    uint dst = out_entry(out_ring, position);
    for (uint k = 0u; k < size; ++k) out_rings.words[dst + k] = in_rings.words[entry + k];
    out_publish(out_ring, pom_ring_advance(position, out_capacity(out_ring)));
    cursors.words[cursor + kCursorWordForwarded] += 1u;
  } else {
    cursors.words[cursor + kCursorWordDropped] += 1u;
  }
  pom_ring_commit_read(ring);
  report_progress();
  return kActionRecord;
}

// Every lane: the coverage mask of quad `index` of the current primitive.
uint quad_mask(uint index) {
  if (index >= s_total) return 0u;
  ivec2 q = s_quad0 + 2 * ivec2(int(index % s_cols), int(index / s_cols));
  uint mask = 0u;
  for (uint p = 0u; p < 4u; ++p) {
    ivec2 px = q + ivec2(int(p & 1u), int(p >> 1));
    if (px.x < s_box.x || px.x > s_box.z || px.y < s_box.y || px.y > s_box.w) continue;
    bool inside = true;
    for (uint k = 0u; k < kPrimPlaneCount; ++k)
      inside = inside && pom_edge_inside(s_c[k], s_step[k].x, s_step[k].y, px.x, px.y);
    if (inside) mask |= 1u << p;
  }
  return mask;
}

// Lane 0: write the chunk's covered quads in order while the output has room; remember
// where it stopped, or finish the primitive. With pair_quads, the two side-by-side quads
// of a 4x2 half of a 4-aligned 4x4 block (one 8-wide SIMD vector of llvmpipe) go out
// together when either is covered, the uncovered partner with coverage 0 (texture_gather
// shades them in one 8-lane group; texture_route sends the partner nowhere). Columns come
// in pairs and a chunk is an even number of quads, so a pair never straddles two chunks.
void emit(uint r, uint cursor, uint out_ring) {
  uint ring = in_ring_of(cursors.words[cursor + kCursorWordSource], r);
  uint entry = pom_ring_read_entry(ring);
  uint header = in_rings.words[entry];
  bool front = (pom_header_flags(header) & kPrimFlagFrontFacing) != 0u;
  uint sequence = in_rings.words[entry + kPrimWordSequence];
  uint primitive_id = in_rings.words[entry + kPrimWordPrimitiveId];
  uint free_entries = out_free(out_ring);
  uint position = out_rings.words[out_ring + kRingWordWrite];
  uint capacity = out_capacity(out_ring);
  uint quads = 0u;
  uint fragments = 0u;
  uint next = s_chunk + kChunk;
  uint group = params.pair_quads != 0u ? 2u : 1u;
  uint chunk = min(kChunk, s_total - s_chunk);  // the masks quad_mask wrote this pass
  for (uint k = 0u; k < chunk; k += group) {
    uint masks = s_masks[k] | (group == 2u ? s_masks[k + 1u] : 0u);
    if (masks == 0u) continue;
    if (free_entries < group) {
      next = s_chunk + k;  // resume at this quad (pair) next round
      break;
    }
    for (uint j = 0u; j < group; ++j) {
      uint mask = s_masks[k + j];
      uint index = s_chunk + k + j;
      ivec2 q = s_quad0 + 2 * ivec2(int(index % s_cols), int(index / s_cols));
      uint dst = out_entry(out_ring, position);
      out_rings.words[dst + kQuadWordHeader] = pom_quad_header(mask, front);
      out_rings.words[dst + kQuadWordSequence] = sequence;
      out_rings.words[dst + kQuadWordPosition] = pom_pack_xy(uint(q.x), uint(q.y));
      out_rings.words[dst + kQuadWordPrimitiveId] = primitive_id;
      position = pom_ring_advance(position, capacity);
      --free_entries;
      if (mask != 0u) ++quads;  // a pair's uncovered partner is no work of the paper's
      fragments += bitCount(mask);
    }
  }
  if (position != out_rings.words[out_ring + kRingWordWrite] || next != s_chunk) report_progress();
  out_publish(out_ring, position);
  cursors.words[cursor + kCursorWordQuads] += quads;
  cursors.words[cursor + kCursorWordFragments] += fragments;
  if (next >= s_total) {
    pom_ring_commit_read(ring);
    cursors.words[cursor + kCursorWordQuad] = 0u;
    cursors.words[cursor + kCursorWordPrimitives] += 1u;
  } else {
    cursors.words[cursor + kCursorWordQuad] = next;
  }
}

void main() {
  uint r = gl_WorkGroupID.x;
  if (r >= params.rasterizers) return;  // uniform across the workgroup
  uint lane = gl_LocalInvocationID.x;
  uint cursor = r * kRasterCursorWords;
  uint out_ring = r * params.out_ring_words;
  for (;;) {
    if (lane == 0u) s_action = decide(r, cursor, out_ring);
    barrier();
    uint action = s_action;
    if (action == kActionStop) break;
    if (action == kActionChunk) {
      // Lanes take the chunk's quads in turn, for as many turns as the primitive's box
      // needs (a small primitive's chunk is one turn, not kQuadsPerLane).
      uint turns = min(kQuadsPerLane, (s_total - s_chunk + kLanes - 1u) / kLanes);
      for (uint j = 0u; j < turns; ++j) s_masks[j * kLanes + lane] = quad_mask(s_chunk + j * kLanes + lane);
      barrier();
      if (lane == 0u) emit(r, cursor, out_ring);
    }
    // Lane 0's next decision must not overwrite what the others still read.
    barrier();
  }
}
