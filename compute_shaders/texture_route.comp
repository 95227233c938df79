// Texture stage, part 3 of 3 (records/texture_records.h): workgroup i is texture
// processor i (its lanes share the batch's work, below), after the app's fragment shader
// has shaded its batch. A quad's shaded-quad record (records/fragment_records.h) holds the
// colour of every attachment c from the shader's location c (zeros where the shader
// writes no such location) and depth from the wrapper's output words of the quad's slot,
// coverage = the quad's coverage AND, per lane, status bit 0 (covered and not discarded)
// AND bit 0 of gl_SampleMask when the shader writes it (one sample); with dual-source
// blending the second source follows the attachments' colours as one more colour block.
// In the round that shaded the batch (batch state kBatchGathered) the lanes build those
// records straight into the ring entries they send them to; what does not go out that
// round is turned into records in place in the batch (the next round's shader reuses the
// output slots), and the batch's wrapper slots are cleared (coverage 0) so later
// dispatches shade nothing of it again.
//
// Then, like quad_router.comp (the paper's second sort), it sends the batch in order: a
// shaded quad to the ring (i, f) of the fragment processor f that owns it, NextR /
// barrier / state records to every fragment processor. A quad left without a pixel is not
// sent (kTexWordKilled). It stops at a full ring and resumes in the next round; a
// broadcast stalled half-way remembers which rings already have the record (sending to
// the rings with room first keeps every fragment processor fed: waiting for all n rings
// at once can deadlock with small rings). When the whole batch is out the batch is empty
// again and texture_gather refills it.
//
// The workgroup is one subgroup of 8 lanes (llvmpipe's vector; the machine requires
// subgroupSize 8): the lanes rank their quads by owner with subgroup shuffles, and
// records move as uvec4s (every record and ring entry starts at a multiple of 4 words, and
// the wrapper's pixels hold their colours, then depth / sample mask / status, in whole
// uvec4s: FragmentOutputLayout), since every storage access costs a loop over the lanes.
//
// Invocation 0 of workgroup 0 also sets the shader's indirect dispatch back to 0: the
// dispatch of this round has read it (a pipeline barrier separates the two), the gather of the next round
// raises it again.
//
// Bindings: 0 batches, 1 fragment rings (ring (i, f) at (i * units + f) * out_ring_words),
// 2 cursors, 3 wrapper output (pixel_words per pixel, pixel = 4 * slot + lane), 4 wrapper
// quad list, 5 indirect dispatch arguments, 6 the schedule (records/schedule_records.h:
// progress of the round).
#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_shuffle : require
#extension GL_KHR_shader_subgroup_arithmetic : require

layout(local_size_x = 8) in;  // kLanes

// Word w of a uvec4 buffer is element w / 4, component w % 4.
layout(std430, binding = 0) buffer Batches { uvec4 v[]; } batches;
layout(std430, binding = 1) buffer OutRings { uvec4 v[]; } out_rings;
layout(std430, binding = 2) buffer Cursors { uint words[]; } cursors;
layout(std430, binding = 3) readonly buffer WrapperOutput { uvec4 v[]; } shaded;
layout(std430, binding = 4) buffer WrapperQuads { uvec4 quads[]; } wrapper;
layout(std430, binding = 5) buffer Dispatch { uint words[]; } dispatch;
layout(std430, binding = 6) buffer Schedule { uint words[]; } schedule;
#define BATCH_WORD(w) batches.v[(w) >> 2][(w) & 3u]
#define RING_WORD(w) out_rings.v[(w) >> 2][(w) & 3u]

layout(push_constant) uniform Params {
  uint units;
  uint out_ring_words;
  uint batch_quads;       // B
  uint pixel_words;       // FragmentOutputLayout::pixel_words (a multiple of 4)
  uint depth_word;        // ::depth_word (a multiple of 4; sample mask and status follow it)
  uint status_word;       // ::status_word (depth_word + 2)
  uint sample_mask_word;  // ::sample_mask_word (depth_word + 1), kRouteNoWord when the shader does not write it
  uint colors;            // pom_route_colors(attachments, shader locations)
  uint src1_word;         // ::src1_word (a multiple of 4) when the run blends with the second source, else kRouteNoWord
} params;

#include "records/ring_records.h"
#include "ring_control.glsl"
#include "records/quad_records.h"
#include "records/fragment_records.h"
#include "records/fragment_state_records.h"
#include "records/texture_records.h"
#include "records/schedule_records.h"
#include "loop_budget.glsl"

const uint kLanes = 8u;

uint out_ring(uint i, uint f) { return (i * params.units + f) * params.out_ring_words; }

uint attachment_count() { return min(params.colors & 0xffu, kMaxColorAttachments); }

// Replaces the quad record at batch entry `e` (wrapper slot `slot`) by its shaded record.
void shade_in_place(uint e, uint slot) {
  uint attachments = attachment_count();
  uint locations = (params.colors >> 8) & 0xffu;
  uvec4 quad = batches.v[e >> 2];  // header, sequence, position, primitive id
  uint coverage = pom_quad_coverage(quad.x);
  uint facing = pom_header_flags(quad.x) & kQuadFlagFrontFacing;
  bool dual = params.src1_word != kRouteNoWord;
  uvec4 depth = uvec4(0u);
  for (uint p = 0u; p < 4u; ++p) {
    uint pixel = ((slot * 4u + p) * params.pixel_words) >> 2;  // in uvec4s
    uvec4 tail = shaded.v[pixel + (params.depth_word >> 2)];   // depth, sample mask, status
    bool alive = (tail.z & 1u) != 0u;
    if (params.sample_mask_word != kRouteNoWord) alive = alive && (tail.y & 1u) != 0u;
    if (!alive) coverage &= ~(1u << p);
    depth[p] = tail.x;
    uint dst = (e + kShadedWordColor) >> 2;  // in uvec4s: a colour block is kShadedColorWords / 4, a pixel's one
    for (uint a = 0u; a < attachments; ++a)
      batches.v[dst + (kShadedColorWords / 4u) * a + p] = a < locations ? shaded.v[pixel + a] : uvec4(0u);
    if (dual) batches.v[dst + (kShadedColorWords / 4u) * attachments + p] = shaded.v[pixel + (params.src1_word >> 2)];
  }
  uint blocks = attachments + (dual ? 1u : 0u);
  batches.v[(e + kShadedWordDepth) >> 2] = depth;
  batches.v[e >> 2] =
      uvec4(pom_shaded_quad_header_sized(coverage | facing, pom_shaded_quad_words(blocks)), quad.y, quad.z, quad.w);
}

// Copies `size` words from batch entry `e` to ring entry `dst` in whole uvec4s (both hold
// at least that many: entries are multiples of 4 words).
void copy_record(uint dst, uint e, uint size) {
  for (uint k = 0u; k < (size + 3u) / 4u; ++k) out_rings.v[(dst >> 2) + k] = batches.v[(e >> 2) + k];
}

// Broadcasts the record at batch entry `e` to every ring that has room and lacks it;
// true when every fragment processor has it.
bool g_broadcast_moved = false;  // lane 0: a broadcast reached a ring this dispatch
bool send_broadcast(uint i, uint cursor, uint e, uint size) {
  uvec2 sent = uvec2(cursors.words[cursor + kTexWordSentLo], cursors.words[cursor + kTexWordSentHi]);
  bool all = true;
  for (uint f = 0u; f < params.units; ++f) {
    uint bit = 1u << (f & 31u);
    if (((f < 32u ? sent.x : sent.y) & bit) != 0u) continue;
    uint ring = out_ring(i, f);
    RingControl control = pom_ring_control(out_rings.v[pom_ring_control_element(ring)]);
    if (pom_ring_control_used(control) >= control.capacity) {
      all = false;
      continue;
    }
    copy_record(ring + pom_ring_entry_offset(control.write, control.capacity, control.entry_words), e, size);
    uint end = pom_ring_advance(control.write, control.capacity);
    RING_WORD(ring + kRingWordWrite) = end;
    RING_WORD(ring + kRingWordHighWater) =
        pom_ring_high_water(RING_WORD(ring + kRingWordHighWater), end, control.read, control.capacity);
    g_broadcast_moved = true;
    if (f < 32u) sent.x |= bit; else sent.y |= bit;
  }
  cursors.words[cursor + kTexWordSentLo] = all ? 0u : sent.x;
  cursors.words[cursor + kTexWordSentHi] = all ? 0u : sent.y;
  if (all) cursors.words[cursor + kTexWordBroadcasts] += 1u;
  return all;
}

// ---- The sends, spread over the lanes -------------------------------------------------------
// The batch goes out in windows: a broadcast record alone (lane 0, as it may stall half
// way), or up to kLanes consecutive shaded quads and paddings. Lane k takes entry
// next + k; its place in its owner's ring is its rank among the window's earlier quads
// with the same owner, and the window is cut at the first quad whose ring has no room for
// it, which is where a one-by-one send in batch order would have stopped. So every ring
// receives exactly the records, in exactly the order, of a serial send.
const uint kNoOwner = 0xffffffffu;

uint g_stride;  // pom_fragment_interleave_stride, computed once (its loop counts against the budget)
uint owner_of_position(uint position) {
  return pom_fragment_owner_strided(pom_unpack_x(position) / 2u, pom_unpack_y(position) / 2u, g_stride, params.units);
}

void main() {
  uint i = gl_WorkGroupID.x;
  uint lane = gl_LocalInvocationID.x;
  if (i == 0u && lane == 0u) {
    dispatch.words[0] = 0u;
    dispatch.words[kDispatchWordSlots] = 0u;
  }
  if (i >= params.units) return;  // uniform across the workgroup
  uint cursor = i * kTextureCursorWords;
  uint state = cursors.words[cursor + kTexWordBatchState];
  if (state == kBatchEmpty) return;
  g_stride = pom_fragment_interleave_stride(params.units);
  uint first_slot = i * params.batch_quads;  // the batch's entries
  uint shade_base = cursors.words[cursor + kTexWordShadeBase];  // its wrapper slots (texture_gather)
  uint count = cursors.words[cursor + kTexWordBatchCount];
  uint entry_words = RING_WORD(out_ring(i, 0u) + kRingWordEntryWords);
  // Loop budget (loop_budget.glsl), charged uniformly: the shading of a whole batch (each
  // lane's entries, at most ceil(B / kLanes) passes of one entry's loops), then per window
  // the rank and last-sender loops and one record's copy, or one broadcast.
  uint blocks = attachment_count() + (params.src1_word != kRouteNoWord ? 1u : 0u);  // dual source: 1 + 1
  uint shade_iterations = ((params.batch_quads + kLanes - 1u) / kLanes) * (1u + 4u * (1u + blocks));
  pom_loop_spent = shade_iterations;
  // The round that shaded the batch sends it straight from the wrapper's output (direct):
  // a lane builds its quad's shaded record into the ring entry, one read of the outputs
  // and one write of the record. Whatever waits for a later round is turned into shaded
  // records in place first (the next round's shader reuses the output slots).
  bool direct = state == kBatchGathered;
  uint next = cursors.words[cursor + kTexWordBatchNext];
  uint first_next = next;
  // Per window, uniformly: the rank and last-sender loops, one record's copy (direct: its
  // pixels' reads and writes as in shade_in_place).
  uint window_iterations = 2u * kLanes + kBatchEntryWords / 4u + (direct ? 4u * (1u + blocks) : 0u);
  uint broadcast_iterations = params.units * (1u + entry_words / 4u);
  uint routed = 0u, routed_fragments = 0u, killed = 0u;  // this lane's
  bool stalled = false;
  uint attachments = attachment_count();
  uint locations = (params.colors >> 8) & 0xffu;
  bool dual = params.src1_word != kRouteNoWord;
  while (next < count) {
    uint e = (first_slot + next + lane) * kBatchEntryWords;
    uvec4 head = next + lane < count ? batches.v[e >> 2] : uvec4(0u);  // header, sequence, position, primitive id
    uint header = head.x;
    uint type = pom_header_type(header);
    bool raw = type == kRecordQuad;  // direct: shaded this round, its record not made yet
    bool quadlike = next + lane < count && (type == kRecordShadedQuad || type == kRecordPadding || raw);
    uint not_quadlike = subgroupBallot(!quadlike).x;
    uint window = not_quadlike == 0u ? kLanes : uint(findLSB(not_quadlike));  // 0: a broadcast record first
    // The same charge in every lane (they all spent the same so far): a uniform decision.
    if (!pom_loop_charge(window != 0u ? window_iterations : broadcast_iterations)) break;  // next round
    uint cut;
    if (window == 0u) {
      bool done = true;
      if (lane == 0u) {
        uint size = pom_header_size(header);
        if (size >= 1u && size <= entry_words) done = send_broadcast(i, cursor, e, size);
        else cursors.words[cursor + kTexWordDropped] += 1u;  // texture_gather only keeps records that fit
      }
      cut = subgroupBroadcast(done ? 1u : 0u, 0u);
      window = 1u;
    } else {
      // The lane's record as it would be sent: a raw quad's coverage and depth from its
      // pixels' status and depth words (shade_in_place's rules).
      uint coverage = 0u;
      uvec4 depth = uvec4(0u);
      uint slot = shade_base + next + lane;
      bool quad = lane < window && (type == kRecordShadedQuad || raw);
      // An uncovered partner of a SIMD quad pair (texture_gather) was shaded only for its
      // neighbour's sake: it is sent nowhere and is no discarded quad either.
      if (raw && pom_quad_coverage(header) == 0u) quad = false;
      if (quad && raw) {
        coverage = pom_quad_coverage(header);
        for (uint p = 0u; p < 4u; ++p) {
          uvec4 tail = shaded.v[(((slot * 4u + p) * params.pixel_words) >> 2) + (params.depth_word >> 2)];
          bool alive = (tail.z & 1u) != 0u;
          if (params.sample_mask_word != kRouteNoWord) alive = alive && (tail.y & 1u) != 0u;
          if (!alive) coverage &= ~(1u << p);
          depth[p] = tail.x;
        }
      } else if (quad) {
        coverage = pom_quad_coverage(header);
      }
      uint owner = kNoOwner;
      if (quad && coverage != 0u) owner = owner_of_position(head.z);
      uint rank = 0u;
      for (uint k = 0u; k < kLanes - 1u; ++k) {
        uint other = subgroupShuffle(owner, k);
        if (k < lane && other == owner) rank += 1u;
      }
      uint ring = owner != kNoOwner ? out_ring(i, owner) : 0u;
      RingControl control = RingControl(0u, 0u, 1u, 0u);  // nothing to send: no ring
      if (owner != kNoOwner) control = pom_ring_control(out_rings.v[pom_ring_control_element(ring)]);
      uint write = control.write, read = control.read, cap = control.capacity;
      bool no_room = owner != kNoOwner && rank >= cap - pom_ring_control_used(control);
      uint full = subgroupBallot(no_room).x;
      cut = full == 0u ? window : min(window, uint(findLSB(full)));
      if (lane < cut && owner != kNoOwner) {
        uint position = pom_ring_advance_by(write, rank, cap);
        uint dst = ring + pom_ring_entry_offset(position, cap, control.entry_words);  // fits: entries are sized for it
        if (raw) {
          uint colors = (dst + kShadedWordColor) >> 2;  // in uvec4s: a colour block is kShadedColorWords / 4
          for (uint p = 0u; p < 4u; ++p) {
            uint pixel = ((slot * 4u + p) * params.pixel_words) >> 2;
            for (uint a = 0u; a < attachments; ++a)
              out_rings.v[colors + (kShadedColorWords / 4u) * a + p] = a < locations ? shaded.v[pixel + a] : uvec4(0u);
            if (dual) out_rings.v[colors + (kShadedColorWords / 4u) * attachments + p] = shaded.v[pixel + (params.src1_word >> 2)];
          }
          uint facing = pom_header_flags(header) & kQuadFlagFrontFacing;
          out_rings.v[(dst + kShadedWordDepth) >> 2] = depth;
          out_rings.v[dst >> 2] = uvec4(pom_shaded_quad_header_sized(coverage | facing, pom_shaded_quad_words(attachments + (dual ? 1u : 0u))),
                                        head.y, head.z, head.w);
        } else {
          copy_record(dst, e, pom_header_size(header));
        }
        routed += 1u;
        routed_fragments += bitCount(coverage);
      } else if (lane < cut && quad) {
        killed += 1u;  // left without a pixel (discard): not sent
      }
      // The last sender of each ring publishes its new write position.
      bool last = lane < cut && owner != kNoOwner;
      for (uint k = 1u; k < kLanes; ++k) {
        uint other = subgroupShuffle(owner, k);
        if (k > lane && k < cut && other == owner) last = false;
      }
      if (last) {
        uint end = pom_ring_advance_by(write, rank + 1u, cap);
        RING_WORD(ring + kRingWordWrite) = end;
        RING_WORD(ring + kRingWordHighWater) =
            pom_ring_high_water(RING_WORD(ring + kRingWordHighWater), end, read, cap);
      }
    }
    memoryBarrierBuffer();
    barrier();
    next += cut;
    if (cut < window) {
      stalled = true;
      break;
    }
  }
  if (direct) {
    // The rest of the batch waits for a later round: its shaded records in place, from
    // the outputs this round's shader wrote. Every slot of the batch is cleared (the
    // invariant of records/texture_records.h).
    for (uint k = lane; k < count; k += kLanes) {
      uint e = (first_slot + k) * kBatchEntryWords;
      if (k >= next) {
        uint header = BATCH_WORD(e);
        if (pom_header_type(header) == kRecordQuad) {
          if (pom_quad_coverage(header) == 0u) BATCH_WORD(e) = pom_make_header(kRecordPadding, 1u, 0u);
          else shade_in_place(e, shade_base + k);
        }
      }
      wrapper.quads[shade_base + k][kWrapperQuadCoverage] = 0u;
    }
    memoryBarrierBuffer();
    barrier();
  }
  routed = subgroupAdd(routed);
  routed_fragments = subgroupAdd(routed_fragments);
  killed = subgroupAdd(killed);
  if (lane != 0u) return;
  cursors.words[cursor + kTexWordRouted] += routed;
  cursors.words[cursor + kTexWordRoutedFragments] += routed_fragments;
  cursors.words[cursor + kTexWordKilled] += killed;
  // Progress of the round (schedule_records.h): shaded, sent, or a broadcast part-sent.
  if (direct || next != first_next || g_broadcast_moved) schedule.words[kScheduleProgress] = 1u;
  if (next < count) {
    cursors.words[cursor + kTexWordBatchState] = kBatchShaded;
    cursors.words[cursor + kTexWordBatchNext] = next;
    if (stalled) cursors.words[cursor + kTexWordStalls] += 1u;
    return;
  }
  cursors.words[cursor + kTexWordBatchState] = kBatchEmpty;
  cursors.words[cursor + kTexWordBatchCount] = 0u;
  cursors.words[cursor + kTexWordBatchNext] = 0u;
}
