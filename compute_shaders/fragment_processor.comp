// The fragment processor kernel (issue 5 items 5-6, first slice; DESIGN.md sections 3 and
// 6; paper 4.1). Workgroup f is fragment processor f. It listens to one rasterizer's
// ring at a time, (r, f) of the network written by the routers (texture stage), starting
// with the pass's first rasterizer, and switches to rasterizer `next` when it consumes a
// NextR, which makes it follow the distribution processor's linked list of blocks: the
// quads it merges arrive in API order per pixel. A barrier met in the followed ring is
// completed by consuming its copy (same barrier_sequence) from every other ring, with only
// state records allowed before it; then the kernel resumes with rasterizer `resume`. It
// returns when the ring it needs is empty, or its loop budget is spent (loop_budget.glsl),
// and resumes in the next round from the cursor it keeps in device memory
// (records/fragment_records.h). No spinning. The last unit through a round ends the
// submit's rounds when none of the round's kernels moved a record (end_round,
// records/schedule_records.h).
//
// Per covered pixel of a shaded quad, in API order and as lavapipe does it: the window
// depth clamped to the viewport's depth range and converted to the depth format (D16:
// RNE(z*65535), D24: RNE(z*(2^24-1)), D32: fp32), the stencil test (front or back state
// by the quad's facing; compare on (reference & mask) vs (stored & mask)), the depth test
// (integers for UNORM formats, fp32 otherwise), the stencil fail / depth-fail / pass op
// with the write mask, the depth write, then every colour attachment's blend / logic op /
// write mask (fragment_color.glsl). The state buffer (records/fragment_state_records.h)
// holds the run's states and the framebuffer's memory layout; a kStateFragmentState
// command in the followed ring puts another of them in force (the copies met while a
// barrier's are collected repeat ones the followed ring carried before it).
// Framebuffer memory: unit f's slots, component-major per owned quad.
#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_shuffle : require
#extension GL_KHR_shader_subgroup_arithmetic : require

// Workgroup f is fragment processor f: lane 0 follows the rings (NextR, barriers, state)
// and its lanes merge up to 8 shaded quads at a time, one each (merge_batch): one SIMD
// vector of llvmpipe, where a kernel's memory access costs the same for 1 lane as for 8.
// The workgroup is one subgroup (the machine requires subgroupSize 8), so the lanes
// exchange values with subgroup operations, which llvmpipe runs as vector shuffles,
// instead of shared memory, every access of which is a loop over the lanes.
layout(local_size_x = 8) in;

// The (r, f) rings as uvec4s (word w: element w / 4, component w % 4): entries and their
// colour and depth blocks start at multiples of 4 words, so a block is one load.
layout(std430, binding = 0) buffer InRings { uvec4 v[]; } in_rings;
#define IN_WORD(w) in_rings.v[(w) >> 2][(w) & 3u]
// All units' framebuffer memory as uvec4s: a quad slot's blocks (4 pixels of an
// attachment's words, the depth's, the stencil's) start at multiples of 4 words
// (fragment_state_records.h), so the kernel moves a quad's block in one access.
layout(std430, binding = 1) buffer Memory { uvec4 v[]; } memory;
layout(std430, binding = 2) buffer Cursors { uint words[]; } cursors;   // kFragmentCursorWords each
// binding 3 (kFsStateBinding): the run's state, a uniform buffer (below).
layout(std430, binding = 4) coherent buffer Schedule { uint words[]; } schedule;  // records/schedule_records.h
// The shader's indirect dispatch (records/texture_records.h): set back to 0 here, after the
// round's shader dispatch has read it.
layout(std430, binding = 5) buffer Dispatch { uint words[]; } dispatch;
layout(std430, binding = 6) buffer Sources { uint words[]; } sources;  // kFragmentSourceWords per (f, r)

layout(push_constant) uniform Params {
  uint units;
  uint ring_words;
  uint width;
  uint height;
  uint states;  // the run's states (kStateFragmentState indices below it)
  uint units_reciprocal;  // float bits of 1 / units (records/small_division.h)
} params;

// POMEGRANATE_VIS (specialized: spec_visualisation): 0 off; 1 the rasterizer (= texture
// processor: texture unit i shades rasterizer i's quads) whose stream the quad came in;
// 2 the fragment processor.
const uint kVisualiseOff = 0u;
const uint kVisualiseRasterizer = 1u;
const uint kVisualiseFragment = 2u;

// A colour per unit, hues spread by the golden ratio so neighbours differ.
vec3 unit_color(uint unit) {
  float h = fract(float(unit) * 0.618034);
  vec3 k = clamp(abs(fract(vec3(h) + vec3(0.0, 2.0 / 3.0, 1.0 / 3.0)) * 6.0 - 3.0) - 1.0, 0.0, 1.0);
  return mix(vec3(0.25), k, 0.85);
}

#include "loop_budget.glsl"
#include "ring_control.glsl"
#include "records/ring_records.h"
#include "records/quad_records.h"
#include "records/fragment_records.h"
#include "records/fragment_state_records.h"
#include "records/schedule_records.h"
#include "records/texture_records.h"
#include "records/small_division.h"

// The run's states (fragment_state_records.h) are a uniform buffer: llvmpipe loads a word
// the lanes read at one address once for the vector, where every storage-buffer access
// is a loop over the lanes.
layout(std140, binding = kFsStateBinding) uniform State { uvec4 words[kFsStateBufferVec4s]; } fs_state;

// The run's structure as specialization constants (fragment_state_records.h): paths the
// run cannot take are compiled out instead of masked off on every pixel.
layout(constant_id = kFsSpecColorCount) const uint kSpecColorCount = 0u;
layout(constant_id = kFsSpecFormats) const uint kSpecFormats = 0u;
layout(constant_id = kFsSpecBlend) const uint kSpecBlend = 0u;
layout(constant_id = kFsSpecFlags) const uint kSpecFlags = 0u;
uint spec_color_format(uint a) { return pom_fs_spec_format(kSpecFormats, a); }
bool spec_blends(uint a) { return ((kSpecBlend >> a) & 1u) != 0u; }
bool spec_flag(uint flag) { return (kSpecFlags & flag) != 0u; }
uint spec_depth_format() { return (kSpecFlags >> kFsSpecDepthFormatShift) & 3u; }
uint spec_visualisation() { return (kSpecFlags >> kFsSpecVisualisationShift) & 3u; }

// Word i of the state in force. One state: at a constant offset (one scalar load). Several
// (kFsSpecFlagStates): from the first word of the current one, which every lane holds in
// g_state_base (set per batch from lane 0's g_state); llvmpipe then gathers the word per
// lane, the cost of merging several draws' states in one run.
uint g_state = 0u;  // lane 0: the state in force (kFragWordState between dispatches)
uint g_state_base = kFsWordStates;
uint fs_word(uint i) {
  uint w = (spec_flag(kFsSpecFlagStates) ? g_state_base : kFsWordStates) + i;
  return fs_state.words[w >> 2][w & 3u];
}
// Word i of the buffer's table part (kFsWordRsqrt*).
uint fs_table_word(uint i) { return fs_state.words[i >> 2][i & 3u]; }
// Whether the state in force enables what a path of the specialization allows: always
// with one state (the specialization is its own), else by its flags or blend word.
bool state_enables(uint flag) { return !spec_flag(kFsSpecFlagStates) || (fs_word(kFsWordFlags) & flag) != 0u; }
bool state_blends(uint a, uint blend_word) {
  return spec_blends(a) && (!spec_flag(kFsSpecFlagStates) || (blend_word & kBlendEnable) != 0u);
}

#include "fragment_color.glsl"

uint in_ring(uint r, uint f) { return (r * params.units + f) * params.ring_words; }

// VkCompareOp on a (the incoming value) and b (the stored one), as floats or integers.
bool compare_passes(uint op, float a, float b) {
  switch (op) {
    case 0u: return false;      // NEVER
    case 1u: return a < b;      // LESS
    case 2u: return a == b;     // EQUAL
    case 3u: return a <= b;     // LESS_OR_EQUAL
    case 4u: return a > b;      // GREATER
    case 5u: return a != b;     // NOT_EQUAL
    case 6u: return a >= b;     // GREATER_OR_EQUAL
    default: return true;       // ALWAYS
  }
}
bool compare_passes_uint(uint op, uint a, uint b) {
  switch (op) {
    case 0u: return false;
    case 1u: return a < b;
    case 2u: return a == b;
    case 3u: return a <= b;
    case 4u: return a > b;
    case 5u: return a != b;
    case 6u: return a >= b;
    default: return true;
  }
}

// VkStencilOp on an 8-bit stencil value.
uint stencil_op(uint op, uint stored, uint reference) {
  switch (op) {
    case 0u: return stored;                            // KEEP
    case 1u: return 0u;                                // ZERO
    case 2u: return reference;                         // REPLACE
    case 3u: return min(stored + 1u, 255u);            // INCREMENT_AND_CLAMP
    case 4u: return stored > 0u ? stored - 1u : 0u;    // DECREMENT_AND_CLAMP
    case 5u: return ~stored & 0xffu;                   // INVERT
    case 6u: return (stored + 1u) & 0xffu;             // INCREMENT_AND_WRAP
    default: return (stored + 255u) & 0xffu;           // DECREMENT_AND_WRAP
  }
}

// The window depth of a fragment in the depth format's words (after the viewport clamp).
uint depth_value(float z, uint format) {
  z = clamp(z, uintBitsToFloat(fs_word(kFsWordMinDepth)), uintBitsToFloat(fs_word(kFsWordMaxDepth)));
  if (format == kDepthFormatD16) return float_to_unorm(z, 16u);
  if (format == kDepthFormatD24) {
    precise float scaled = z * 16777215.0;
    return !(z > 0.0) ? 0u : z >= 1.0 ? 0xffffffu : uint(roundEven(scaled));
  }
  return floatBitsToUint(z);
}

// Depth and stencil of one covered pixel, its words in the memory `depth` and `stencil`
// (updated as the tests and ops write them); returns whether the fragment survives them.
bool depth_stencil(inout uint depth, inout uint stencil, float z, bool front, bool depth_test, bool stencil_test) {
  uint flags = fs_word(kFsWordFlags);
  uint format = spec_depth_format();
  uint ops = 0u, masks = 0u, stored_stencil = 0u;
  if (stencil_test) {
    ops = front ? fs_word(kFsWordStencilFront) : fs_word(kFsWordStencilBack);
    masks = front ? fs_word(kFsWordStencilFrontMasks) : fs_word(kFsWordStencilBackMasks);
    stored_stencil = stencil & 0xffu;
  }
  uint compare_mask = masks & 0xffu, write_mask = (masks >> 8) & 0xffu, reference = (masks >> 16) & 0xffu;
  uint stencil_result = stored_stencil;
  bool alive = true;
  if (stencil_test && !compare_passes_uint((ops >> 9) & 7u, reference & compare_mask, stored_stencil & compare_mask)) {
    stencil_result = stencil_op(ops & 7u, stored_stencil, reference);  // fail op
    alive = false;
  }
  if (alive && depth_test) {
    uint value = depth_value(z, format);
    uint stored = depth;
    uint op = (flags >> kFsDepthCompareShift) & 7u;
    bool passes = format == kDepthFormatD32F ? compare_passes(op, uintBitsToFloat(value), uintBitsToFloat(stored))
                                             : compare_passes_uint(op, value, stored);
    if (!passes) {
      if (stencil_test) stencil_result = stencil_op((ops >> 6) & 7u, stored_stencil, reference);  // depth fail
      alive = false;
    } else if ((flags & kFsFlagDepthWrite) != 0u) {
      depth = value;
    }
  }
  if (alive && stencil_test) stencil_result = stencil_op((ops >> 3) & 7u, stored_stencil, reference);  // pass
  if (stencil_test && stencil_result != stored_stencil)
    stencil = (stored_stencil & ~write_mask) | (stencil_result & write_mask);
  return alive;
}

// Pixel p's words in a quad's block of an attachment with `wpp` words a pixel (1, 2 or 4;
// the block is wpp uvec4s b0..b3), the words past wpp 0; and the same written back.
uvec4 block_pixel(uint wpp, uint p, uvec4 b0, uvec4 b1, uvec4 b2, uvec4 b3) {
  if (wpp == 1u) return uvec4(b0[p], 0u, 0u, 0u);
  if (wpp == 2u) {
    uvec4 b = p < 2u ? b0 : b1;
    uint k = (p & 1u) * 2u;
    return uvec4(b[k], b[k + 1u], 0u, 0u);
  }
  return p == 0u ? b0 : p == 1u ? b1 : p == 2u ? b2 : b3;
}
void set_block_pixel(uint wpp, uint p, uvec4 w, inout uvec4 b0, inout uvec4 b1, inout uvec4 b2, inout uvec4 b3) {
  if (wpp == 1u) {
    b0[p] = w.x;
  } else if (wpp == 2u) {
    uint k = (p & 1u) * 2u;
    if (p < 2u) {
      b0[k] = w.x;
      b0[k + 1u] = w.y;
    } else {
      b1[k] = w.x;
      b1[k + 1u] = w.y;
    }
  } else if (p == 0u) {
    b0 = w;
  } else if (p == 1u) {
    b1 = w;
  } else if (p == 2u) {
    b2 = w;
  } else {
    b3 = w;
  }
}

// The uniform charge of one pass of main's loop (loop_budget.glsl): the pass itself, a
// batch (its search, 8 comparisons a lane, the lanes' merge_quad in step: per pixel
// per attachment merge_color, whose component loops and the widening loops of integer
// blending take at most 48 iterations, and lane 0's sums) and a collect_barrier call (one
// entry per ring at most), since a pass may take either path.
const uint kMergeColorIterations = 48u;
uint pass_iterations() {
  uint batch = 8u * (1u + 8u) + 8u;
  uint merge = 4u * (1u + kSpecColorCount * (1u + kMergeColorIterations));
  uint barrier = 2u * params.units;
  return 1u + batch + merge + barrier;
}

// pom_fragment_owner with the interleave stride computed once (its loop would otherwise
// run for every quad and count against the loop budget).
uint g_stride;
// pom_fragment_slots and pom_fragment_slots_per_row of the framebuffer, computed once
// (divisions are a scalar loop over the lanes).
uint g_slots, g_slots_per_row;
uint owner_of(uint qx, uint qy) {
  return pom_owner_by(qx, qy, g_stride, params.units, uintBitsToFloat(params.units_reciprocal));
}

// Merges one shaded quad (entry e) into unit f's memory; returns its pixels that passed.
uint merge_quad(uint f, uint cursor, uint e, uint header, uint position) {
  uint coverage = pom_quad_coverage(header);
  uint qx = pom_unpack_x(position) / 2u, qy = pom_unpack_y(position) / 2u;
  bool dual = spec_flag(kFsSpecFlagDualSource);
  if (owner_of(qx, qy) != f || 2u * qy >= params.height || 2u * qx >= params.width ||
      pom_header_size(header) < pom_shaded_quad_words(kSpecColorCount + (dual ? 1u : 0u))) {
    atomicAdd(cursors.words[cursor + kFragWordOrderErrors], 1u);  // routed to the wrong unit, or too few colours
    return 0u;
  }
  uint slot_words = fs_word(kFsWordSlotWords);
  uint base = pom_slot_by(f, qx, qy, g_slots, g_slots_per_row, uintBitsToFloat(params.units_reciprocal)) * slot_words;
  bool front = (pom_header_flags(header) & kQuadFlagFrontFacing) != 0u;
  uint colors = kSpecColorCount;
  uvec4 depths = in_rings.v[(e + kShadedWordDepth) >> 2];
  // The quad's depth and stencil blocks, one load each (and one store when changed).
  bool depth_test = spec_flag(kFsSpecFlagDepthTest) && state_enables(kFsFlagDepthTest);
  bool stencil_test = spec_flag(kFsSpecFlagStencil) && state_enables(kFsFlagStencilTest);
  uint depth_at = (base + fs_word(kFsWordDepthOffset)) >> 2;
  uint stencil_at = (base + fs_word(kFsWordStencilOffset)) >> 2;
  uvec4 stored_depth = depth_test ? memory.v[depth_at] : uvec4(0u);
  uvec4 stored_stencil = stencil_test ? memory.v[stencil_at] : uvec4(0u);
  uvec4 depth = stored_depth, stencil = stored_stencil;
  uint passed = 0u;  // bit p: pixel p passed the tests
  for (uint p = 0u; p < 4u; ++p) {
    if ((coverage & (1u << p)) != 0u) {
      uint d = depth[p], s = stencil[p];
      if (depth_stencil(d, s, uintBitsToFloat(depths[p]), front, depth_test, stencil_test)) passed |= 1u << p;
      depth[p] = d;
      stencil[p] = s;
    }
  }
  if (depth_test && any(notEqual(depth, stored_depth))) memory.v[depth_at] = depth;
  if (stencil_test && any(notEqual(stencil, stored_stencil))) memory.v[stencil_at] = stencil;
  if (passed == 0u) return 0u;
  // Every attachment's block: loaded, merged pixel by pixel, stored.
  for (uint a = 0u; a < colors; ++a) {
    uint at = kFsWordAttachments + kFsAttachmentWords * a;
    uint format = spec_color_format(a);
    uint wpp = pom_color_format_words(format);
    uint block = (base + fs_word(at + kFsAttOffset)) >> 2;
    uvec4 b0 = memory.v[block];
    uvec4 b1 = wpp > 1u ? memory.v[block + 1u] : uvec4(0u);
    uvec4 b2 = wpp > 2u ? memory.v[block + 2u] : uvec4(0u);
    uvec4 b3 = wpp > 2u ? memory.v[block + 3u] : uvec4(0u);
    for (uint p = 0u; p < 4u; ++p) {
      if ((passed & (1u << p)) == 0u) continue;
      uint src = e + kShadedWordColor + kShadedColorWords * a + 4u * p;
      uvec4 color = in_rings.v[src >> 2];
      if (spec_visualisation() != kVisualiseOff) {
        // The picture of the work distribution (not the app's image): the shaded colour,
        // as floats, mixed with the unit's colour; integer formats keep their values.
        uint unit = spec_visualisation() == kVisualiseFragment ? f : cursors.words[cursor + kFragWordListen];
        if (format != kColorFormatR32UI) {
          vec4 c = uintBitsToFloat(color);
          c.rgb = mix(clamp(c.rgb, 0.0, 1.0), unit_color(unit), 0.65);
          color = floatBitsToUint(c);
        }
      }
      uvec4 color1 = uvec4(0u);
      if (dual && a == 0u) {  // the second source: the colour block after the attachments'
        uint src1 = e + kShadedWordColor + kShadedColorWords * colors + 4u * p;
        color1 = in_rings.v[src1 >> 2];
      }
      uvec4 words = merge_color(a, block_pixel(wpp, p, b0, b1, b2, b3), color, color1);
      set_block_pixel(wpp, p, words, b0, b1, b2, b3);
    }
    // Unchanged pixels go back as they were read: only this lane touches this quad's
    // slot in this batch (merge_batch).
    memory.v[block] = b0;
    if (wpp > 1u) memory.v[block + 1u] = b1;
    if (wpp > 2u) {
      memory.v[block + 2u] = b2;
      memory.v[block + 3u] = b3;
    }
  }
  return uint(bitCount(passed));
}

// Collects the copies of the pending barrier from the rings that have not delivered
// theirs, taking at most one entry from each ring per call (the loop budget).
const uint kBarrierComplete = 0u;  // the kernel goes on after the barrier
const uint kBarrierProgress = 1u;  // entries were taken: call again
const uint kBarrierWaiting = 2u;   // nothing to take: stop this round
bool g_moved = false;  // this unit consumed a record this round (schedule_records.h)
uint collect_barrier(uint f, uint cursor) {
  uvec2 mask = uvec2(cursors.words[cursor + kFragWordBarrierLo], cursors.words[cursor + kFragWordBarrierHi]);
  uint sequence = cursors.words[cursor + kFragWordBarrierSeq];
  bool complete = true;
  bool took = false;
  for (uint r = 0u; r < params.units; ++r) {
    uint bit = 1u << (r & 31u);
    if (((r < 32u ? mask.x : mask.y) & bit) != 0u) continue;
    uint ring = in_ring(r, f);
    bool found = false;
    RingControl control = pom_ring_control(in_rings.v[pom_ring_control_element(ring)]);
    if (pom_ring_control_used(control) > 0u) {
      took = true;
      uint e = ring + pom_ring_entry_offset(control.read, control.capacity, control.entry_words);
      uint header = IN_WORD(e);
      uint type = pom_header_type(header);
      if (type == kRecordState) {
        cursors.words[cursor + kFragWordStates] += 1u;
      } else if ((type == kRecordBarrierR || type == kRecordBarrierF) && IN_WORD(e + 1u) == sequence) {
        found = true;
      } else {
        // Only state may precede a barrier's copy in the streams not being followed.
        cursors.words[cursor + kFragWordOrderErrors] += 1u;
      }
      IN_WORD(ring + kRingWordRead) = pom_ring_advance(control.read, control.capacity);
      g_moved = true;
    }
    if (found) {
      if (r < 32u) mask.x |= bit; else mask.y |= bit;
    } else {
      complete = false;
    }
  }
  cursors.words[cursor + kFragWordBarrierLo] = mask.x;
  cursors.words[cursor + kFragWordBarrierHi] = mask.y;
  if (!complete) return took ? kBarrierProgress : kBarrierWaiting;
  uint action = cursors.words[cursor + kFragWordBarrier] - 1u;
  g_moved = true;
  cursors.words[cursor + kFragWordBarrier] = 0u;
  cursors.words[cursor + kFragWordBarriers] += 1u;
  // Actions take effect once every copy is in; end of pass is the only one of this slice.
  if (action == kBarrierActionEndOfPass) cursors.words[cursor + kFragWordEndOfPass] += 1u;
  uint resume = cursors.words[cursor + kFragWordBarrierResume];
  if (resume < params.units) cursors.words[cursor + kFragWordListen] = resume;
  else cursors.words[cursor + kFragWordOrderErrors] += 1u;
  return kBarrierComplete;
}

const uint kLanes = 8u;
const uint kActionStop = 0u;   // nothing more this round
const uint kActionAgain = 1u;  // lane 0 handled a record; look again
const uint kActionMerge = 2u;  // merge_batch from g_read of g_ring
const uint kNoPosition = 0xffffffffu;

// Lane 0's view of the ring it follows, in registers: no other kernel runs during this
// dispatch, so the ring's write position and size stay as read; the read position goes
// back to the ring (flush_followed) before the kernel returns or another ring is read.
// Storage accesses are what a kernel pays for on llvmpipe (a loop over the lanes each).
const uint kNoRing = 0xffffffffu;
uint g_ring = kNoRing;
uint g_read = 0u, g_write = 0u, g_capacity = 1u, g_entry_words = 0u;
uint g_available = 0u;  // kActionMerge: records from g_read the batch may look at
// Lane 0's counts this dispatch, added to the cursor at the end (count_into_cursor).
uint g_quads = 0u, g_fragments = 0u, g_passed = 0u, g_next_r = 0u, g_states = 0u, g_stalls = 0u;
// Lane 0's counts of what the followed ring brought (kFragmentSourceWords), added to
// sources when another ring is followed or the kernel returns.
uint g_unit = 0u, g_source = 0u;
uint g_source_quads = 0u, g_source_fragments = 0u, g_source_killed = 0u;

void follow_ring(uint ring, uint source) {
  g_ring = ring;
  g_source = source;
  RingControl control = pom_ring_control(in_rings.v[pom_ring_control_element(ring)]);
  g_write = control.write;
  g_read = control.read;
  g_capacity = control.capacity;
  g_entry_words = control.entry_words;
}
void flush_followed() {
  if (g_ring != kNoRing) {
    IN_WORD(g_ring + kRingWordRead) = g_read;
    if (g_source_quads + g_source_killed != 0u) {
      uint at = (g_unit * params.units + g_source) * kFragmentSourceWords;
      sources.words[at + kFragSourceQuads] += g_source_quads;
      sources.words[at + kFragSourceFragments] += g_source_fragments;
      sources.words[at + kFragSourceKilled] += g_source_killed;
    }
  }
  g_source_quads = g_source_fragments = g_source_killed = 0u;
  g_ring = kNoRing;
}
void count_into_cursor(uint cursor) {
  cursors.words[cursor + kFragWordQuads] += g_quads;
  cursors.words[cursor + kFragWordFragments] += g_fragments;
  cursors.words[cursor + kFragWordPassed] += g_passed;
  cursors.words[cursor + kFragWordNextR] += g_next_r;
  cursors.words[cursor + kFragWordStates] += g_states;
  cursors.words[cursor + kFragWordStalls] += g_stalls;
}

// Lane 0: one step of following the rings; kActionMerge leaves shaded quads to the lanes.
// `listen` and `collecting` (a barrier's copies are being collected) are the cursor's
// kFragWordListen and kFragWordBarrier, kept in registers between calls.
uint follow(uint f, uint cursor, inout uint listen, inout bool collecting) {
  if (!pom_loop_charge(pass_iterations())) return kActionStop;  // resumes in the next round
  if (collecting) {
    flush_followed();  // collect_barrier reads and moves the rings in memory
    cursors.words[cursor + kFragWordListen] = listen;
    uint result = collect_barrier(f, cursor);
    if (result == kBarrierComplete) {
      collecting = false;
      listen = cursors.words[cursor + kFragWordListen];
    }
    return result == kBarrierWaiting ? kActionStop : kActionAgain;
  }
  uint ring = in_ring(listen, f);
  if (ring != g_ring) {
    flush_followed();
    follow_ring(ring, listen);
  }
  uint used = pom_ring_occupancy(g_write, g_read, g_capacity);
  if (used == 0u) {
    g_stalls += 1u;
    return kActionStop;
  }
  uint e = ring + pom_ring_entry_offset(g_read, g_capacity, g_entry_words);
  uint header = IN_WORD(e);
  uint type = pom_header_type(header);
  if (type == kRecordShadedQuad) {
    g_available = min(used, kLanes);
    return kActionMerge;
  }
  if (type == kRecordNextR) {
    uint next = IN_WORD(e + 1u);
    if (next < params.units) {
      listen = next;
      g_next_r += 1u;
    } else {
      cursors.words[cursor + kFragWordOrderErrors] += 1u;
    }
  } else if (type == kRecordBarrierR || type == kRecordBarrierF) {
    cursors.words[cursor + kFragWordBarrier] = 1u + IN_WORD(e + 3u);  // 1 + action
    cursors.words[cursor + kFragWordBarrierLo] = listen < 32u ? 1u << listen : 0u;
    cursors.words[cursor + kFragWordBarrierHi] = listen < 32u ? 0u : 1u << (listen - 32u);
    cursors.words[cursor + kFragWordBarrierSeq] = IN_WORD(e + 1u);
    cursors.words[cursor + kFragWordBarrierResume] = IN_WORD(e + 2u);
    collecting = true;
  } else if (type == kRecordState) {
    g_states += 1u;
    if (IN_WORD(e + 1u) == kStateFragmentState) {
      uint state = pom_header_size(header) > kStateFixedWords ? IN_WORD(e + 2u) : params.states;
      if (state < params.states) g_state = state;
      else cursors.words[cursor + kFragWordOrderErrors] += 1u;  // the run has no such state
    }
  } else {
    cursors.words[cursor + kFragWordDropped] += 1u;
  }
  g_read = pom_ring_advance(g_read, g_capacity);
  g_moved = true;
  return kActionAgain;
}

// Every lane: lane L takes the record L places after the read position; the longest run
// of shaded quads at distinct positions from the first is merged at once, one quad per
// lane (quads at different positions touch different memory, so their order is free; a
// position met again waits for the next batch, keeping API order per pixel). Returns the
// records merged; lane 0 counts them.
uint merge_batch(uint f, uint cursor, uint lane, uint ring, uint read, uint capacity, uint entry_words,
                 uint available) {
  uint e = 0u, header = 0u;
  uint position = kNoPosition;
  if (lane < available) {
    e = ring + pom_ring_entry_offset(pom_ring_advance_by(read, lane, capacity), capacity, entry_words);
    uvec4 head = in_rings.v[e >> 2];  // header, sequence, position, primitive id
    header = head.x;
    if (pom_header_type(header) == kRecordShadedQuad) position = head[kShadedWordPosition];
  }
  // The batch ends before the first lane whose record is no quad or whose position an
  // earlier lane has.
  bool ends = position == kNoPosition;
  for (uint j = 0u; j < kLanes - 1u; ++j) {
    bool same = subgroupShuffle(position, j) == position;
    ends = ends || (j < lane && same);
  }
  uint ends_mask = subgroupBallot(ends).x;
  uint batch = ends_mask == 0u ? kLanes : uint(findLSB(ends_mask));
  uint merged = 0u, killed = 0u, fragments = 0u, passed = 0u;
  if (lane < batch) {
    uint coverage = pom_quad_coverage(header);
    if (coverage == 0u) {
      killed = 1u;  // every pixel discarded after shading: only counted (texture_records.h)
    } else {
      merged = 1u;
      fragments = uint(bitCount(coverage));
      passed = merge_quad(f, cursor, e, header, position);
    }
  }
  merged = subgroupAdd(merged);
  killed = subgroupAdd(killed);
  fragments = subgroupAdd(fragments);
  passed = subgroupAdd(passed);
  if (lane == 0u) {
    g_quads += merged;
    g_fragments += fragments;
    g_passed += passed;
    g_source_quads += merged;
    g_source_fragments += fragments;
    g_source_killed += killed;
    g_moved = true;
  }
  return batch;
}

// The last unit through the round ends the submit's rounds when none moved a record
// (schedule_records.h): the later rounds' dispatches get 0 groups.
void end_round() {
  if (g_moved) atomicOr(schedule.words[kScheduleProgress], 1u);
  memoryBarrierBuffer();
  if (atomicAdd(schedule.words[kScheduleFinished], 1u) != params.units - 1u) return;
  memoryBarrierBuffer();
  schedule.words[kScheduleFinished] = 0u;
  schedule.words[kScheduleRoundsRun] += 1u;
  if (atomicExchange(schedule.words[kScheduleProgress], 0u) != 0u) return;
  for (uint k = 0u; k < kScheduleDispatches; ++k) schedule.words[3u * k] = 0u;
}

void main() {
  uint f = gl_WorkGroupID.x;
  if (f >= params.units) return;  // uniform across the workgroup
  uint lane = gl_LocalInvocationID.x;
  uint cursor = f * kFragmentCursorWords;
  g_unit = f;
  if (f == 0u && lane == 0u) {
    dispatch.words[0] = 0u;
    dispatch.words[kDispatchWordSlots] = 0u;
  }
  g_stride = pom_fragment_interleave_stride(params.units);
  g_slots = pom_fragment_slots(params.width, params.height, params.units);
  g_slots_per_row = pom_fragment_slots_per_row(params.width, params.units);
  uint listen = 0u;
  bool collecting = false;
  if (lane == 0u) {
    listen = cursors.words[cursor + kFragWordListen];
    collecting = cursors.words[cursor + kFragWordBarrier] != 0u;
    g_state = cursors.words[cursor + kFragWordState];
  }
  for (;;) {
    uint action = kActionStop;
    if (lane == 0u) action = follow(f, cursor, listen, collecting);
    action = subgroupBroadcast(action, 0u);
    if (action == kActionStop) break;
    if (action == kActionMerge) {
      if (spec_flag(kFsSpecFlagStates)) g_state_base = kFsWordStates + kFsStateStride * subgroupBroadcast(g_state, 0u);
      uint merged = merge_batch(f, cursor, lane, subgroupBroadcast(g_ring, 0u), subgroupBroadcast(g_read, 0u),
                                subgroupBroadcast(g_capacity, 0u), subgroupBroadcast(g_entry_words, 0u),
                                subgroupBroadcast(g_available, 0u));
      if (lane == 0u) g_read = pom_ring_advance_by(g_read, merged, g_capacity);
    }
    // The lanes' merges are visible to the next batch's (a position merged again there
    // may fall to another lane).
    memoryBarrierBuffer();
    barrier();
  }
  if (lane == 0u) {
    flush_followed();
    cursors.words[cursor + kFragWordListen] = listen;
    cursors.words[cursor + kFragWordState] = g_state;
    count_into_cursor(cursor);
    end_round();
  }
}
