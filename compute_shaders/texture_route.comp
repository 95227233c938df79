// Texture stage, part 3 of 3 (records/texture_records.h): workgroup i is texture
// processor i (its lanes share the batch's work, below), after the app's fragment shader
// has shaded its batch. On the first visit after shading (batch state kBatchGathered) it turns every quad of the batch into a
// shaded-quad record in place (records/fragment_records.h): the colour of every
// attachment c from the shader's location c (zeros where the shader writes no such
// location) and depth from the wrapper's output words of the quad's slot, coverage = the quad's coverage
// AND, per lane, status bit 0 (covered and not discarded) AND bit 0 of gl_SampleMask when
// the shader writes it (one sample); with dual-source blending the second source follows
// the attachments' colours as one more colour block. Then it clears the batch's wrapper slots (coverage 0)
// so later dispatches shade nothing of it again.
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

layout(local_size_x = 16) in;  // kLanes

// coherent: the lanes of a workgroup read what the others wrote (shaded records, positions).
layout(std430, binding = 0) coherent buffer Batches { uint words[]; } batches;
layout(std430, binding = 1) coherent buffer OutRings { uint words[]; } out_rings;
layout(std430, binding = 2) coherent buffer Cursors { uint words[]; } cursors;
layout(std430, binding = 3) readonly buffer WrapperOutput { uint words[]; } shaded;
layout(std430, binding = 4) buffer WrapperQuads { uvec4 quads[]; } wrapper;
layout(std430, binding = 5) buffer Dispatch { uint words[]; } dispatch;
layout(std430, binding = 6) buffer Schedule { uint words[]; } schedule;

layout(push_constant) uniform Params {
  uint units;
  uint out_ring_words;
  uint batch_quads;       // B
  uint pixel_words;       // FragmentOutputLayout::pixel_words
  uint depth_word;        // ::depth_word
  uint status_word;       // ::status_word
  uint sample_mask_word;  // ::sample_mask_word, kRouteNoWord when the shader does not write it
  uint colors;            // pom_route_colors(attachments, shader locations)
  uint src1_word;         // ::src1_word when the run blends with the second source, else kRouteNoWord
} params;

#include "records/ring_records.h"
#include "records/ring_layout.h"
#include "records/quad_records.h"
#include "records/fragment_records.h"
#include "records/fragment_state_records.h"
#include "records/texture_records.h"
#include "records/schedule_records.h"
#include "loop_budget.glsl"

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
  uint capacity = out_capacity(ring);
  uint write = pom_ring_advance(out_rings.words[ring + kRingWordWrite], capacity);
  out_rings.words[ring + kRingWordWrite] = write;
  out_rings.words[ring + kRingWordHighWater] =
      pom_ring_high_water(out_rings.words[ring + kRingWordHighWater], write, out_rings.words[ring + kRingWordRead], capacity);
}

uint attachment_count() { return min(params.colors & 0xffu, kMaxColorAttachments); }

// Replaces the quad record at batch entry `e` (wrapper slot `slot`) by its shaded record.
void shade_in_place(uint e, uint slot) {
  uint attachments = attachment_count();
  uint locations = (params.colors >> 8) & 0xffu;
  uint header = batches.words[e];
  uint sequence = batches.words[e + kQuadWordSequence];
  uint position = batches.words[e + kQuadWordPosition];
  uint primitive_id = batches.words[e + kQuadWordPrimitiveId];
  uint coverage = pom_quad_coverage(header);
  uint facing = pom_header_flags(header) & kQuadFlagFrontFacing;
  for (uint p = 0u; p < 4u; ++p) {
    uint pixel = (slot * 4u + p) * params.pixel_words;
    bool alive = (shaded.words[pixel + params.status_word] & 1u) != 0u;
    if (params.sample_mask_word != kRouteNoWord) alive = alive && (shaded.words[pixel + params.sample_mask_word] & 1u) != 0u;
    if (!alive) coverage &= ~(1u << p);
    batches.words[e + kShadedWordDepth + p] = shaded.words[pixel + params.depth_word];
    for (uint a = 0u; a < attachments; ++a) {
      uint dst = e + kShadedWordColor + kShadedColorWords * a + 4u * p;
      for (uint k = 0u; k < 4u; ++k) batches.words[dst + k] = a < locations ? shaded.words[pixel + 4u * a + k] : 0u;
    }
    if (params.src1_word != kRouteNoWord) {
      uint dst = e + kShadedWordColor + kShadedColorWords * attachments + 4u * p;
      for (uint k = 0u; k < 4u; ++k) batches.words[dst + k] = shaded.words[pixel + params.src1_word + k];
    }
  }
  uint blocks = attachments + (params.src1_word != kRouteNoWord ? 1u : 0u);
  batches.words[e + kShadedWordHeader] = pom_shaded_quad_header_sized(coverage | facing, pom_shaded_quad_words(blocks));
  batches.words[e + kShadedWordSequence] = sequence;
  batches.words[e + kShadedWordPosition] = position;
  batches.words[e + kShadedWordPrimitiveId] = primitive_id;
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
    if (!out_has_room(ring)) {
      all = false;
      continue;
    }
    uint dst = out_entry(ring);
    for (uint k = 0u; k < size; ++k) out_rings.words[dst + k] = batches.words[e + k];
    out_commit(ring);
    g_broadcast_moved = true;
    if (f < 32u) sent.x |= bit; else sent.y |= bit;
  }
  cursors.words[cursor + kTexWordSentLo] = all ? 0u : sent.x;
  cursors.words[cursor + kTexWordSentHi] = all ? 0u : sent.y;
  if (all) cursors.words[cursor + kTexWordBroadcasts] += 1u;
  return all;
}

// ---- The sends, spread over the workgroup's lanes -----------------------------------------
// The batch goes out in windows: a broadcast record alone (lane 0, as it may stall half
// way), or up to kLanes consecutive shaded quads and paddings. Lane k takes entry
// next + k; its place in its owner's ring is its rank among the window's earlier quads
// with the same owner, and the window is cut at the first quad whose ring has no room for
// it, which is where a one-by-one send in batch order would have stopped. So every ring
// receives exactly the records, in exactly the order, of a serial send.
const uint kLanes = 16u;
const uint kNoOwner = 0xffffffffu;
shared uint s_owner[kLanes];  // owner of window entry k, kNoOwner for nothing to send
shared uint s_kind;           // what the window is (below)
shared uint s_window;         // entries in the window
shared uint s_cut;            // entries of the window sent
const uint kWindowQuads = 0u, kWindowBroadcast = 1u;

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
  uint entry_words = out_rings.words[out_ring(i, 0u) + kRingWordEntryWords];
  // Loop budget (loop_budget.glsl), charged uniformly: the shading of a whole batch (each
  // lane's entries, at most ceil(B / kLanes) passes of one entry's loops), then per window
  // the rank loop and one record's copy, or one broadcast.
  uint blocks = attachment_count() + (params.src1_word != kRouteNoWord ? 1u : 0u);  // dual source: 1 + 1
  uint shade_iterations = ((params.batch_quads + kLanes - 1u) / kLanes) * (1u + 4u * (1u + blocks * 5u));
  pom_loop_spent = shade_iterations;
  if (state == kBatchGathered) {
    for (uint k = lane; k < count; k += kLanes) {
      uint e = (first_slot + k) * kBatchEntryWords;
      if (pom_header_type(batches.words[e]) != kRecordQuad) continue;
      // An uncovered partner of a SIMD quad pair (texture_gather) was shaded only for its
      // neighbour's sake: it is sent nowhere and is no discarded quad either.
      if (pom_quad_coverage(batches.words[e]) == 0u) batches.words[e] = pom_make_header(kRecordPadding, 1u, 0u);
      else shade_in_place(e, shade_base + k);
      wrapper.quads[shade_base + k][kWrapperQuadCoverage] = 0u;
    }
    memoryBarrierBuffer();
    barrier();
    if (lane == 0u) cursors.words[cursor + kTexWordBatchState] = kBatchShaded;
  }

  uint next = cursors.words[cursor + kTexWordBatchNext];
  uint first_next = next;
  // Per window, uniformly: lane 0's search, the rank and last-sender loops, one record's copy.
  uint window_iterations = 2u + 3u * kLanes + kBatchEntryWords;
  uint broadcast_iterations = 2u + kLanes + params.units * (1u + entry_words);
  uint routed = 0u, routed_fragments = 0u, killed = 0u;  // this lane's
  bool stalled = false;
  while (next < count) {
    if (lane == 0u) {
      uint e = (first_slot + next) * kBatchEntryWords;
      uint type = pom_header_type(batches.words[e]);
      bool quadlike = type == kRecordShadedQuad || type == kRecordPadding;
      uint window = 1u;
      if (quadlike)
        while (window < kLanes && next + window < count) {
          uint t = pom_header_type(batches.words[(first_slot + next + window) * kBatchEntryWords]);
          if (t != kRecordShadedQuad && t != kRecordPadding) break;
          window += 1u;
        }
      s_kind = quadlike ? kWindowQuads : kWindowBroadcast;
      s_window = window;
      s_cut = window;
    }
    barrier();
    uint kind = s_kind;
    uint window = s_window;
    // The same charge in every lane (they all spent the same so far): a uniform decision.
    if (!pom_loop_charge(kind == kWindowQuads ? window_iterations : broadcast_iterations)) break;  // next round
    if (kind == kWindowBroadcast) {
      if (lane == 0u) {
        uint e = (first_slot + next) * kBatchEntryWords;
        uint size = pom_header_size(batches.words[e]);
        bool done = true;
        if (size >= 1u && size <= entry_words) done = send_broadcast(i, cursor, e, size);
        else cursors.words[cursor + kTexWordDropped] += 1u;  // texture_gather only keeps records that fit
        s_cut = done ? 1u : 0u;
      }
    } else {
      uint e = (first_slot + next + lane) * kBatchEntryWords;
      uint owner = kNoOwner;
      bool quad = lane < window && pom_header_type(batches.words[e]) == kRecordShadedQuad;
      if (quad && pom_quad_coverage(batches.words[e]) != 0u) owner = owner_of_position(batches.words[e + kShadedWordPosition]);
      s_owner[lane] = owner;
      barrier();
      uint rank = 0u;
      for (uint k = 0u; k < kLanes; ++k)
        if (k < lane && s_owner[k] == owner) rank += 1u;
      uint ring = owner != kNoOwner ? out_ring(i, owner) : 0u;
      uint cap = owner != kNoOwner ? out_capacity(ring) : 1u;
      uint write = owner != kNoOwner ? out_rings.words[ring + kRingWordWrite] : 0u;
      if (owner != kNoOwner &&
          rank >= cap - pom_ring_occupancy(write, out_rings.words[ring + kRingWordRead], cap))
        atomicMin(s_cut, lane);
      barrier();
      uint cut = s_cut;
      if (lane < cut && owner != kNoOwner) {
        uint position = (write + rank) % (2u * cap);
        uint dst = ring + pom_ring_entry_offset(position, cap, out_rings.words[ring + kRingWordEntryWords]);
        uint size = pom_header_size(batches.words[e]);  // fits: the machine sizes the entries for it
        for (uint k = 0u; k < size; ++k) out_rings.words[dst + k] = batches.words[e + k];
        routed += 1u;
        routed_fragments += bitCount(pom_quad_coverage(batches.words[e]));
      } else if (lane < cut && quad) {
        killed += 1u;  // left without a pixel (discard): not sent
      }
      // Every lane has read the write positions above: the last sender of each ring publishes.
      barrier();
      bool last = lane < cut && owner != kNoOwner;
      for (uint k = 0u; k < kLanes; ++k)
        if (k > lane && k < cut && s_owner[k] == owner) last = false;
      if (last) {
        uint end = (write + rank + 1u) % (2u * cap);
        out_rings.words[ring + kRingWordWrite] = end;
        out_rings.words[ring + kRingWordHighWater] = pom_ring_high_water(
            out_rings.words[ring + kRingWordHighWater], end, out_rings.words[ring + kRingWordRead], cap);
      }
    }
    memoryBarrierBuffer();
    barrier();
    uint cut = s_cut;
    next += cut;
    if (cut < window) {
      stalled = true;
      break;
    }
    barrier();  // s_kind, s_cut and s_owner are written again by the next window
  }
  if (routed != 0u) {
    atomicAdd(cursors.words[cursor + kTexWordRouted], routed);
    atomicAdd(cursors.words[cursor + kTexWordRoutedFragments], routed_fragments);
  }
  if (killed != 0u) atomicAdd(cursors.words[cursor + kTexWordKilled], killed);
  if (lane != 0u) return;
  // Progress of the round (schedule_records.h): shaded, sent, or a broadcast part-sent.
  if (state == kBatchGathered || next != first_next || g_broadcast_moved) schedule.words[kScheduleProgress] = 1u;
  if (next < count) {
    cursors.words[cursor + kTexWordBatchNext] = next;
    if (stalled) cursors.words[cursor + kTexWordStalls] += 1u;
    return;
  }
  cursors.words[cursor + kTexWordBatchState] = kBatchEmpty;
  cursors.words[cursor + kTexWordBatchCount] = 0u;
  cursors.words[cursor + kTexWordBatchNext] = 0u;
}
