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
// rule is folded into c by setup). Triangles, lines and points are the same code.
//
// Two ways through a primitive, both on the 8 lanes of one SIMD vector, which is one
// subgroup (the lanes' prefix sums and ballots are subgroup operations: vector shuffles
// on llvmpipe, where a shared-memory access is a loop over the lanes):
//   - small primitives (box within 2x2 quads), the common case of dense meshes: up to 8
//     consecutive ones at once, one per lane, their quads written at prefix-sum offsets so
//     the output keeps API order (rasterize_batch);
//   - larger ones tile by tile (8x8 quads), a tile row per lane, with whole rows accepted
//     or rejected per edge from their corners before any pixel is evaluated (row_masks);
//     a whole tile that fits the output ring is written by all lanes at once, a row each
//     at prefix-sum offsets (emit_rows), a tile resumed part-way or one that does not fit
//     by lane 0 quad by quad (emit).
//
// Then, with batch_quads > 0, the same workgroup runs texture processor i's gather from
// its output ring (texture_gather.glsl: the round's quads get wrapper slots and entries of
// the fragment rings, NextR / barrier / state records go into those rings): that ring
// joins rasterizer i to texture processor i alone, so the gather needs no dispatch of its
// own. batch_quads = 0 leaves the output ring to another consumer (tests/raster).
//
// Input rings: the network of (geometry source, rasterizer) pairs, ring (s, r) at word
// offset (s * rasterizers + r) * in_ring_words (runtime/rings/ring_network.h). Output
// rings: ring r at r * out_ring_words; entries of at least kRasterOutputMinEntryWords.
#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_shuffle : require

// One SIMD vector of llvmpipe (8 lanes of 32 bits): a workgroup larger than its vector
// runs as several coroutines that switch at every barrier, which cost about 5 us a
// primitive at 64 lanes (tiny_triangles: 108 of 197 ms).
layout(local_size_x = 8) in;

layout(std430, binding = 0) buffer InRings { uint words[]; } in_rings;
layout(std430, binding = 1) coherent buffer OutRings { uint words[]; } out_rings;  // read back by the gather
layout(std430, binding = 2) buffer Cursors { uint words[]; } cursors;  // kRasterCursorWords each
layout(std430, binding = 3) buffer Schedule { uint words[]; } schedule;  // records/schedule_records.h
layout(std430, binding = 4) buffer Batches { uvec4 v[]; } batches;       // texture_gather.glsl: staged wrapper quads
layout(std430, binding = 5) buffer TextureCursors { uint words[]; } texture_cursors;
layout(std430, binding = 6) buffer WrapperQuads { uvec4 quads[]; } wrapper;
layout(std430, binding = 7) buffer Dispatch { uint words[]; } dispatch;  // the shader's indirect dispatch
layout(std430, binding = 8) buffer FragmentRings { uvec4 v[]; } frag_rings;  // texture_gather.glsl

layout(push_constant) uniform Params {
  uint rasterizers;
  uint sources;
  uint in_ring_words;
  uint out_ring_words;
  uint width;   // framebuffer, pixels
  uint height;
  uint pair_quads;  // 1: emit the quads of llvmpipe's SIMD pairs together (see emit)
  uint batch_quads;   // B of texture_gather.glsl; 0: no gather
  uint packet_count;  // packets of the pass (primitive-table entries)
  uint frag_ring_words;  // words of a fragment ring (texture_gather.glsl)
  uint units_reciprocal;  // float bits of 1 / rasterizers (records/small_division.h)
} params;

#define POM_RING_WORDS in_rings.words
#include "ring_access.glsl"
#include "records/ring_records.h"
#include "records/quad_records.h"
#include "records/schedule_records.h"
#include "rasterizer_edge.glsl"
#include "loop_budget.glsl"

// What the gather may spend of the invocation group's loop budget after the rasterizer:
// a whole batch of quad pairs, one record at a time (texture_gather.glsl).
const uint kGatherLoopReserve = 12288u;
bool raster_loop_charge(uint iterations) { return pom_loop_charge_within(iterations, kLoopBudget - kGatherLoopReserve); }

const uint kLanes = 8u;
// A primitive's box is walked in tiles of 8x8 quads (16x16 pixels), lane L taking row L of
// a tile; the tiles in row-major order, each tile's quads row by row. (Quads of one
// primitive never overlap, so their order changes no pixel; a SIMD pair of pair_quads
// stays side by side in one row, tiles starting at even quad columns.)
const uint kTileQuads = 8u;
const uint kTileSlots = kTileQuads * kTileQuads;  // quad indices per tile in the cursor
const uint kActionStop = 0u;
const uint kActionTiles = 1u;   // rasterize tiles of the current primitive from s_next
const uint kActionRecord = 2u;  // lane 0 handled a non-primitive record; look again
const uint kActionBatch = 3u;   // the lanes rasterize up to 8 small primitives at once
// A small primitive: its box within 2x2 quads (a 4x4-pixel block), rasterized by one lane.
const uint kSmallQuads = 2u;
const uint kSmallEntries = kSmallQuads * kSmallQuads;  // output entries it may need

// Decisions of lane 0 and the current primitive, shared with the other lanes.
shared uint s_action;
shared uint s_next;     // tile * kTileSlots + quad of the tile: where emission goes on
shared uint s_slots;    // tiles * kTileSlots: the primitive is done when s_next reaches it
shared uint s_tiles_x;  // tiles per row of the box
shared uint s_rows;     // quad rows of the box
shared ivec2 s_quad0;   // top-left pixel of quad 0 (even)
shared ivec4 s_box;     // x0, y0, x1, y1 inclusive
shared uvec2 s_c[4];
shared ivec2 s_step[4];  // dcdx, dcdy
shared uint s_header;    // the primitive's header, sequence and primitive id, for emit
shared uint s_sequence;
shared uint s_primitive_id;
shared uint s_row_masks[kLanes];  // lane L: its tile row's 8 quad masks, 4 bits each
// A batch (kActionBatch): the input ring, its read position and the output's room.
shared uint s_in_ring;
shared uint s_in_read;
shared uint s_in_available;
shared uint s_out_free;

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

// Writes quad record (mask, position xy) of the current primitive at ring position `position`.
void write_quad(uint ring, uint position, uint capacity, uint entry_words, uint mask, bool front, uint sequence,
                ivec2 xy, uint primitive_id) {
  uint dst = ring + pom_ring_entry_offset(position, capacity, entry_words);
  out_rings.words[dst + kQuadWordHeader] = pom_quad_header(mask, front);
  out_rings.words[dst + kQuadWordSequence] = sequence;
  out_rings.words[dst + kQuadWordPosition] = pom_pack_xy(uint(xy.x), uint(xy.y));
  out_rings.words[dst + kQuadWordPrimitiveId] = primitive_id;
}

uint in_ring_of(uint source, uint r) { return (source * params.rasterizers + r) * params.in_ring_words; }

// This round moved a record (schedule_records.h).
void report_progress() { schedule.words[kScheduleProgress] = 1u; }

// Upper bounds of loop iterations in any lane's invocation group (loop_budget.glsl; the
// loops are uniform, lane 0 decides). decide: the search of the sources, the plane copy
// and a record copy. A tile: row_masks' plane loops (corners, then 16 columns of a
// partial plane, the 8 quads) and emit's loops (8 rows, at most kTileSlots quads in
// all, two at a time with pair_quads).
uint decide_iterations(uint out_ring) {
  return 1u + params.sources + kPrimPlaneCount + out_rings.words[out_ring + kRingWordEntryWords];
}
const uint kTileIterations = 1u + kPrimPlaneCount * (1u + 2u * kTileQuads) + 2u * kTileQuads + 2u * kTileSlots;

// The quad grid of a clamped, non-empty box: quad 0's top-left pixel, columns and rows.
// With pair_quads the columns start at a multiple of 4 pixels and come in pairs.
void quad_grid(ivec4 box, out ivec2 quad0, out uint cols, out uint rows) {
  quad0 = box.xy & ivec2(params.pair_quads != 0u ? ~3 : ~1, ~1);
  cols = uint((box.z - quad0.x) >> 1) + 1u;
  if (params.pair_quads != 0u) cols = (cols + 1u) & ~1u;
  rows = uint((box.w - quad0.y) >> 1) + 1u;
}

ivec4 clamped_box(uint entry) {
  uint bmin = in_rings.words[entry + kPrimWordBoxMin];
  uint bmax = in_rings.words[entry + kPrimWordBoxMax];
  ivec4 box = ivec4(int(pom_unpack_x(bmin)), int(pom_unpack_y(bmin)), int(pom_unpack_x(bmax)), int(pom_unpack_y(bmax)));
  box.z = min(box.z, int(params.width) - 1);
  box.w = min(box.w, int(params.height) - 1);
  return box;
}

bool empty_box(ivec4 box) { return box.z < box.x || box.w < box.y; }

// Lane 0: look at the next input record and decide what the workgroup does.
uint decide(uint r, uint cursor, uint out_ring) {
  if (!raster_loop_charge(decide_iterations(out_ring) + kTileIterations)) return kActionStop;  // resumes next round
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
    ivec4 box = clamped_box(entry);
    if (empty_box(box)) {
      pom_ring_commit_read(ring);
      cursors.words[cursor + kCursorWordQuad] = 0u;
      cursors.words[cursor + kCursorWordPrimitives] += 1u;
      report_progress();
      return kActionRecord;
    }
    ivec2 quad0;
    uint cols, rows;
    quad_grid(box, quad0, cols, rows);
    uint free_entries = out_free(out_ring);
    if (cols <= kSmallQuads && rows <= kSmallQuads && cursors.words[cursor + kCursorWordQuad] == 0u &&
        free_entries >= kSmallEntries) {
      s_in_ring = ring;
      s_in_read = in_rings.words[ring + kRingWordRead];
      s_out_free = free_entries;
      s_in_available = min(pom_ring_used(ring), kLanes);  // records the batch may look at
      return kActionBatch;
    }
    uint tiles_x = (cols + kTileQuads - 1u) / kTileQuads;
    uint tiles_y = (rows + kTileQuads - 1u) / kTileQuads;
    s_box = box;
    s_quad0 = quad0;
    s_tiles_x = tiles_x;
    s_rows = rows;
    s_slots = tiles_x * tiles_y * kTileSlots;
    s_next = cursors.words[cursor + kCursorWordQuad];
    s_header = header;
    s_sequence = in_rings.words[entry + kPrimWordSequence];
    s_primitive_id = in_rings.words[entry + kPrimWordPrimitiveId];
    for (uint p = 0u; p < kPrimPlaneCount; ++p) {
      uint w = entry + kPrimWordPlanes + p * kPlaneWords;
      s_c[p] = uvec2(in_rings.words[w], in_rings.words[w + 1u]);
      s_step[p] = ivec2(int(in_rings.words[w + 2u]), int(in_rings.words[w + 3u]));
    }
    return kActionTiles;
  }

  // NextR, barriers, state and anything else: pass on what fits an output entry.
  uint entry_words = out_rings.words[out_ring + kRingWordEntryWords];
  bool known = type == kRecordNextR || type == kRecordBarrierR || type == kRecordBarrierF || type == kRecordState;
  if (known && size >= 1u && size <= entry_words) {
    uint position = out_rings.words[out_ring + kRingWordWrite];
    uint dst = out_ring + pom_ring_entry_offset(position, out_capacity(out_ring), entry_words);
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

// Every lane: the coverage of row `lane` of tile `tile` of the current primitive, 8 quads
// of 4 bits (bit 0 top-left, 1 top-right, 2 bottom-left, 3 bottom-right). A pixel is
// covered when it lies in the box and every plane's edge value there is > 0. The values
// are linear in x and y, so on the row's rectangle (clipped to the box) a plane positive
// at all 4 corners is positive everywhere and one positive at none is positive nowhere;
// only the planes in between are evaluated per pixel, stepping from the rectangle's
// first column by -dcdx (the same 64-bit sums as evaluating each pixel directly).
uint row_masks(uint tile, uint lane) {
  uint tile_y = tile / s_tiles_x;
  uint row = tile_y * kTileQuads + lane;
  if (row >= s_rows) return 0u;
  int x0 = s_quad0.x + 2 * int((tile - tile_y * s_tiles_x) * kTileQuads);  // pixels x0 .. x0 + 15
  int y0 = s_quad0.y + 2 * int(row);                                        // pixel rows y0, y0 + 1
  ivec4 box = s_box;
  int rx0 = max(x0, box.x);
  int rx1 = min(x0 + 2 * int(kTileQuads) - 1, box.z);
  int ry0 = max(y0, box.y);
  int ry1 = min(y0 + 1, box.w);
  if (rx0 > rx1 || ry0 > ry1) return 0u;
  // Pixel bitmap of the row: bit x - x0 for the top pixel row, bit 16 + x - x0 below.
  uint columns = (0xffffu >> uint(15 - (rx1 - x0))) & ~((1u << uint(rx0 - x0)) - 1u);
  uint inside = (ry0 == y0 ? columns : 0u) | (ry1 == y0 + 1 ? columns << 16 : 0u);
  for (uint p = 0u; p < kPrimPlaneCount; ++p) {
    uvec2 c = s_c[p];
    int dcdx = s_step[p].x;
    int dcdy = s_step[p].y;
    uint corners = (pom_edge_inside(c, dcdx, dcdy, rx0, ry0) ? 1u : 0u) | (pom_edge_inside(c, dcdx, dcdy, rx1, ry0) ? 2u : 0u) |
                   (pom_edge_inside(c, dcdx, dcdy, rx0, ry1) ? 4u : 0u) | (pom_edge_inside(c, dcdx, dcdy, rx1, ry1) ? 8u : 0u);
    if (corners == 0u) return 0u;
    if (corners == 15u) continue;
    uvec2 top = pom_add64(pom_sub64(c, pom_mul32x32(dcdx, x0)), pom_mul32x32(dcdy, y0));
    uvec2 bottom = pom_add64(top, pom_sign_extend(dcdy));
    uvec2 step = pom_sign_extend(dcdx);
    uint plane = 0u;
    for (uint x = 0u; x < 2u * kTileQuads; ++x) {
      if (pom_positive64(top)) plane |= 1u << x;
      if (pom_positive64(bottom)) plane |= 1u << (16u + x);
      top = pom_sub64(top, step);
      bottom = pom_sub64(bottom, step);
    }
    inside &= plane;
  }
  uint masks = 0u;
  for (uint q = 0u; q < kTileQuads; ++q)
    masks |= (((inside >> (2u * q)) & 3u) | (((inside >> (16u + 2u * q)) & 3u) << 2)) << (4u * q);
  return masks;
}

// Lane 0: write the tile's covered quads from s_next in order while the output has room;
// remember where it stopped, or go on to the next tile or finish the primitive. Returns
// whether the workgroup rasterizes another tile of the primitive now. With pair_quads,
// the two side-by-side quads of a 4x2 half of a 4-aligned 4x4 block (one 8-wide SIMD
// vector of llvmpipe) go out together when either is covered, the uncovered partner with
// coverage 0 (texture_gather shades them in one 8-lane group and sends the partner
// nowhere).
bool finish_tile(uint r, uint cursor, uint out_ring, uint start, uint position, uint tile, uint next, uint quads,
                 uint fragments);
bool emit(uint r, uint cursor, uint out_ring) {
  uint tile = s_next / kTileSlots;
  uint first = s_next - tile * kTileSlots;
  uint tile_y = tile / s_tiles_x;
  uint col0 = (tile - tile_y * s_tiles_x) * kTileQuads;
  uint row0 = tile_y * kTileQuads;
  bool front = (pom_header_flags(s_header) & kPrimFlagFrontFacing) != 0u;
  uint sequence = s_sequence;
  uint primitive_id = s_primitive_id;
  uint free_entries = out_free(out_ring);
  uint start = out_rings.words[out_ring + kRingWordWrite];
  uint position = start;
  uint capacity = out_capacity(out_ring);
  uint entry_words = out_rings.words[out_ring + kRingWordEntryWords];
  uint quads = 0u;
  uint fragments = 0u;
  uint next = (tile + 1u) * kTileSlots;
  bool pairs = params.pair_quads != 0u;
  for (uint row = first / kTileQuads; row < kTileQuads && next == (tile + 1u) * kTileSlots; ++row) {
    uint bits = s_row_masks[row];
    uint skip = row * kTileQuads < first ? first - row * kTileQuads : 0u;  // quads emitted last round
    bits &= skip >= kTileQuads ? 0u : ~0u << (4u * skip);
    while (bits != 0u) {
      uint j = uint(findLSB(bits)) >> 2;
      if (pairs) j &= ~1u;
      uint group = pairs ? 2u : 1u;
      if (free_entries < group) {
        next = tile * kTileSlots + row * kTileQuads + j;  // resume at this quad (pair) next round
        break;
      }
      for (uint k = 0u; k < group; ++k) {
        uint mask = (bits >> (4u * (j + k))) & 15u;
        ivec2 q = s_quad0 + 2 * ivec2(int(col0 + j + k), int(row0 + row));
        write_quad(out_ring, position, capacity, entry_words, mask, front, sequence, q, primitive_id);
        position = pom_ring_advance(position, capacity);
        --free_entries;
        if (mask != 0u) ++quads;  // a pair's uncovered partner is no work of the paper's
        fragments += uint(bitCount(mask));
      }
      bits &= group == 2u ? ~(0xffu << (4u * j)) : ~(0xfu << (4u * j));
    }
  }
  return finish_tile(r, cursor, out_ring, start, position, tile, next, quads, fragments);
}

// Lane 0, after a tile's quads from s_next are written at ring positions [start,
// position): publishes them and counts, then moves on to `next` (a resume point in the
// tile when the ring was full, else the next tile) or finishes the primitive. Returns
// whether the workgroup rasterizes another tile of the primitive now.
bool finish_tile(uint r, uint cursor, uint out_ring, uint start, uint position, uint tile, uint next, uint quads,
                 uint fragments) {
  if (position != start || next != s_next) report_progress();
  if (position != start) out_publish(out_ring, position);
  cursors.words[cursor + kCursorWordQuads] += quads;
  cursors.words[cursor + kCursorWordFragments] += fragments;
  if (next >= s_slots) {
    uint ring = in_ring_of(cursors.words[cursor + kCursorWordSource], r);
    pom_ring_commit_read(ring);
    cursors.words[cursor + kCursorWordQuad] = 0u;
    cursors.words[cursor + kCursorWordPrimitives] += 1u;
    return false;
  }
  cursors.words[cursor + kCursorWordQuad] = next;
  bool ring_full = next != (tile + 1u) * kTileSlots;
  s_next = next;
  return !ring_full && raster_loop_charge(kTileIterations);
}

// Every lane, for a whole tile (s_next at its first quad) whose covered quads all fit the
// output ring, without pair_quads: lane L writes the covered quads of the tile's row L
// (`masks`, row_masks) at their places in emit's order (row by row, left to right: a
// subgroup prefix sum of the rows' counts), all rows at once; lane 0 then finishes the
// tile as emit does. Returns emit's result in every lane.
bool emit_rows(uint r, uint cursor, uint out_ring, uint lane, uint masks, uint row_quads, uint start, uint total) {
  uint tile = s_next / kTileSlots;
  uint tile_y = tile / s_tiles_x;
  uint col0 = (tile - tile_y * s_tiles_x) * kTileQuads;
  uint row0 = tile_y * kTileQuads;
  bool front = (pom_header_flags(s_header) & kPrimFlagFrontFacing) != 0u;
  uint sequence = s_sequence;
  uint primitive_id = s_primitive_id;
  ivec2 quad0 = s_quad0;
  uint capacity = out_capacity(out_ring);
  uint entry_words = out_rings.words[out_ring + kRingWordEntryWords];
  uint position = pom_ring_advance_by(start, subgroupExclusiveAdd(row_quads), capacity);
  uint bits = masks;
  while (bits != 0u) {
    uint j = uint(findLSB(bits)) >> 2;
    uint mask = (bits >> (4u * j)) & 15u;
    ivec2 q = quad0 + 2 * ivec2(int(col0 + j), int(row0 + lane));
    write_quad(out_ring, position, capacity, entry_words, mask, front, sequence, q, primitive_id);
    position = pom_ring_advance(position, capacity);
    bits &= ~(0xfu << (4u * j));
  }
  uint fragments = subgroupAdd(uint(bitCount(masks)));
  memoryBarrierBuffer();
  barrier();  // every lane's quads are in the ring before lane 0 publishes them
  bool more = false;
  if (lane == 0u)
    more = finish_tile(r, cursor, out_ring, start, pom_ring_advance_by(start, total, capacity), tile,
                       (tile + 1u) * kTileSlots, total, fragments);
  return subgroupBroadcast(more, 0u);
}

// Covered quads of a tile row's masks (4 bits a quad).
uint covered_quads(uint masks) {
  uint any = (masks | (masks >> 1) | (masks >> 2) | (masks >> 3)) & 0x11111111u;
  return uint(bitCount(any));
}

// Every lane: the coverage of a small primitive (entry `entry`, box within 2x2 quads from
// quad0), 4 quads of 4 bits, quad (column c, row r) at bits 4 * (c + 2 r). Each plane is
// evaluated at quad0 and stepped from there (the same 64-bit sums as each pixel directly).
uint small_masks(uint entry, ivec4 box, ivec2 quad0) {
  uint inside = 0xffffu;  // pixel (i, j) of the 4x4 block at bit i + 4 j
  for (uint j = 0u; j < 4u; ++j)
    for (uint i = 0u; i < 4u; ++i) {
      ivec2 px = quad0 + ivec2(int(i), int(j));
      if (px.x < box.x || px.x > box.z || px.y < box.y || px.y > box.w) inside &= ~(1u << (i + 4u * j));
    }
  for (uint p = 0u; p < kPrimPlaneCount && inside != 0u; ++p) {
    uint w = entry + kPrimWordPlanes + p * kPlaneWords;
    uvec2 c = uvec2(in_rings.words[w], in_rings.words[w + 1u]);
    int dcdx = int(in_rings.words[w + 2u]);
    int dcdy = int(in_rings.words[w + 3u]);
    uvec2 row = pom_add64(pom_sub64(c, pom_mul32x32(dcdx, quad0.x)), pom_mul32x32(dcdy, quad0.y));
    uvec2 step_x = pom_sign_extend(dcdx);
    uvec2 step_y = pom_sign_extend(dcdy);
    uint plane = 0u;
    for (uint j = 0u; j < 4u; ++j) {
      uvec2 v = row;
      for (uint i = 0u; i < 4u; ++i) {
        if (pom_positive64(v)) plane |= 1u << (i + 4u * j);
        v = pom_sub64(v, step_x);
      }
      row = pom_add64(row, step_y);
    }
    inside &= plane;
  }
  uint masks = 0u;
  for (uint q = 0u; q < kSmallEntries; ++q) {
    uint shift = 2u * (q & 1u) + 8u * (q >> 1);  // the quad's top-left pixel in the block
    masks |= (((inside >> shift) & 3u) | (((inside >> (shift + 4u)) & 3u) << 2)) << (4u * q);
  }
  return masks;
}

// Every lane (kActionBatch): lane L takes the record L places after the read position, and
// the longest run of small primitives from the first one is rasterized at once, one per
// lane; lanes write their quads at their primitive's place in API order (prefix sums of
// the entries), as many whole primitives as the output has room for (at least the first:
// decide saw room for it). Lane 0 then moves the rings on.
void rasterize_batch(uint r, uint cursor, uint out_ring, uint lane) {
  uint in_ring = s_in_ring;
  uint in_capacity = pom_ring_capacity(in_ring);
  uint entry = 0u;
  ivec4 box = ivec4(0, 0, -1, -1);
  ivec2 quad0 = ivec2(0);
  bool small = false;
  if (lane < s_in_available) {
    entry = in_ring + pom_ring_entry_offset(pom_ring_advance_by(s_in_read, lane, in_capacity), in_capacity,
                                            in_rings.words[in_ring + kRingWordEntryWords]);
    if (pom_header_type(in_rings.words[entry]) == kRecordPrimitive) {
      box = clamped_box(entry);
      uint cols = 0u, rows = 0u;
      if (!empty_box(box)) quad_grid(box, quad0, cols, rows);
      small = cols <= kSmallQuads && rows <= kSmallQuads;
    }
  }
  // The batch: the lanes before the first whose record is no small primitive.
  uint not_small = subgroupBallot(!small).x;
  uint batch = not_small == 0u ? kLanes : uint(findLSB(not_small));
  uint masks = lane < batch && !empty_box(box) ? small_masks(entry, box, quad0) : 0u;
  // The quads that go out (bit q): the covered ones and, with pair_quads, their partners.
  bool pairs = params.pair_quads != 0u;
  uint sent = 0u;
  uint quads = 0u;
  for (uint q = 0u; q < kSmallEntries; ++q) {
    bool covered = ((masks >> (4u * q)) & 15u) != 0u;
    bool partner = ((masks >> (4u * (q ^ 1u))) & 15u) != 0u;
    if (covered) ++quads;
    if (covered || (pairs && partner)) sent |= 1u << q;
  }
  uint entries = lane < batch ? uint(bitCount(sent)) : 0u;
  // The primitives that fit (a prefix of the batch: the entries' running sum only grows),
  // and this lane's first entry, by subgroup prefix sums.
  uint through = subgroupInclusiveAdd(entries);
  uint offset = through - entries;
  uint fit = uint(bitCount(subgroupBallot(lane < batch && through <= s_out_free).x));
  bool fits = lane < fit;
  uint written = subgroupAdd(fits ? entries : 0u);
  uint quads_written = subgroupAdd(fits ? quads : 0u);
  uint fragments_written = subgroupAdd(fits ? uint(bitCount(masks)) : 0u);
  uint out_capacity_entries = out_capacity(out_ring);
  uint out_write = out_rings.words[out_ring + kRingWordWrite];
  if (lane < fit && entries != 0u) {
    uint entry_words = out_rings.words[out_ring + kRingWordEntryWords];
    uint header = in_rings.words[entry];
    bool front = (pom_header_flags(header) & kPrimFlagFrontFacing) != 0u;
    uint sequence = in_rings.words[entry + kPrimWordSequence];
    uint primitive_id = in_rings.words[entry + kPrimWordPrimitiveId];
    uint position = pom_ring_advance_by(out_write, offset, out_capacity_entries);
    for (uint q = 0u; q < kSmallEntries; ++q) {
      if ((sent & (1u << q)) == 0u) continue;
      ivec2 xy = quad0 + 2 * ivec2(int(q & 1u), int(q >> 1));
      write_quad(out_ring, position, out_capacity_entries, entry_words, (masks >> (4u * q)) & 15u, front, sequence, xy,
                 primitive_id);
      position = pom_ring_advance(position, out_capacity_entries);
    }
  }
  if (lane == 0u) {
    // The quads written above are read after the workgroup's barrier (the gather) or by
    // a later dispatch.
    if (written != 0u) out_publish(out_ring, pom_ring_advance_by(out_write, written, out_capacity_entries));
    in_rings.words[in_ring + kRingWordRead] = pom_ring_advance_by(s_in_read, fit, in_capacity);
    cursors.words[cursor + kCursorWordQuads] += quads_written;
    cursors.words[cursor + kCursorWordFragments] += fragments_written;
    cursors.words[cursor + kCursorWordPrimitives] += fit;
    report_progress();
  }
}

#define POM_GATHER_RINGS out_rings.words
#define POM_GATHER_RING_STRIDE params.out_ring_words
#define POM_GATHER_CURSORS texture_cursors.words
#define POM_GATHER_BATCH_QUADS params.batch_quads
#define POM_GATHER_PACKET_COUNT params.packet_count
#define POM_GATHER_PAIR_QUADS params.pair_quads
#define POM_GATHER_UNITS params.rasterizers
#define POM_GATHER_FRAG_RING_WORDS params.frag_ring_words
#define POM_GATHER_UNITS_RECIPROCAL params.units_reciprocal
#include "texture_gather.glsl"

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
    if (action == kActionBatch) rasterize_batch(r, cursor, out_ring, lane);
    while (action == kActionTiles) {
      uint masks = row_masks(s_next / kTileSlots, lane);
      // A whole tile that fits the ring goes out from every lane at once (emit_rows);
      // a tile resumed part-way, one that does not fit, and quad pairs from lane 0.
      uint row_quads = covered_quads(masks);
      uint total = subgroupAdd(row_quads);
      uint start = out_rings.words[out_ring + kRingWordWrite];
      bool whole = params.pair_quads == 0u && s_next % kTileSlots == 0u && total <= out_free(out_ring);
      if (whole) {
        action = emit_rows(r, cursor, out_ring, lane, masks, row_quads, start, total) ? kActionTiles : kActionRecord;
      } else {
        s_row_masks[lane] = masks;
        barrier();
        if (lane == 0u) s_action = emit(r, cursor, out_ring) ? kActionTiles : kActionRecord;
        barrier();
        action = s_action;
      }
      // Lane 0 writes s_next and s_action again only after the next barrier, and the
      // lanes read the write position it published.
      memoryBarrierBuffer();
      barrier();
    }
    // Lane 0's next decision must not overwrite what the others still read.
    barrier();
  }
  if (params.batch_quads == 0u) return;  // uniform
  memoryBarrierBuffer();
  gather_unit(r, lane);
}
