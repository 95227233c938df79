// Texture stage, part 3 of 3 (records/texture_records.h): invocation i is texture
// processor i, after the app's fragment shader has shaded its batch. On the first visit
// after shading (batch state kBatchGathered) it turns every quad of the batch into a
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
// Invocation 0 also sets the shader's indirect dispatch back to 0: the dispatch of this
// round has read it (a pipeline barrier separates the two), the gather of the next round
// raises it again.
//
// Bindings: 0 batches, 1 fragment rings (ring (i, f) at (i * units + f) * out_ring_words),
// 2 cursors, 3 wrapper output (pixel_words per pixel, pixel = 4 * slot + lane), 4 wrapper
// quad list, 5 indirect dispatch arguments.
#version 450
#extension GL_GOOGLE_include_directive : require

layout(local_size_x = 16) in;

layout(std430, binding = 0) buffer Batches { uint words[]; } batches;
layout(std430, binding = 1) buffer OutRings { uint words[]; } out_rings;
layout(std430, binding = 2) buffer Cursors { uint words[]; } cursors;
layout(std430, binding = 3) readonly buffer WrapperOutput { uint words[]; } shaded;
layout(std430, binding = 4) buffer WrapperQuads { uvec4 quads[]; } wrapper;
layout(std430, binding = 5) buffer Dispatch { uint words[]; } dispatch;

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
#include "loop_budget.glsl"

uint out_ring(uint i, uint f) { return (i * params.units + f) * params.out_ring_words; }
uint out_capacity(uint ring) { return out_rings.words[ring + kRingWordCapacity]; }
bool out_has_room(uint ring) {
  uint cap = out_capacity(ring);
  return pom_ring_occupancy(out_rings.words[ring + kRingWordWrite], out_rings.words[ring + kRingWordRead], cap) < cap;
}
uint out_entry(uint ring) {
  return ring + kRingWordEntries +
         pom_ring_slot(out_rings.words[ring + kRingWordWrite], out_capacity(ring)) * out_rings.words[ring + kRingWordEntryWords];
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

// Sends the shaded quad at batch entry `e` to its owner; false when that ring is full.
bool send_quad(uint i, uint cursor, uint e) {
  uint coverage = pom_quad_coverage(batches.words[e]);
  if (coverage == 0u) {
    cursors.words[cursor + kTexWordKilled] += 1u;
    return true;
  }
  uint position = batches.words[e + kShadedWordPosition];
  uint owner = pom_fragment_owner(pom_unpack_x(position) / 2u, pom_unpack_y(position) / 2u, params.units);
  uint ring = out_ring(i, owner);
  if (!out_has_room(ring)) return false;
  uint dst = out_entry(ring);
  uint size = pom_header_size(batches.words[e]);  // fits: the machine sizes the entries for it
  for (uint k = 0u; k < size; ++k) out_rings.words[dst + k] = batches.words[e + k];
  out_commit(ring);
  cursors.words[cursor + kTexWordRouted] += 1u;
  cursors.words[cursor + kTexWordRoutedFragments] += bitCount(coverage);
  return true;
}

// Broadcasts the record at batch entry `e` to every ring that has room and lacks it;
// true when every fragment processor has it.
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
    if (f < 32u) sent.x |= bit; else sent.y |= bit;
  }
  cursors.words[cursor + kTexWordSentLo] = all ? 0u : sent.x;
  cursors.words[cursor + kTexWordSentHi] = all ? 0u : sent.y;
  if (all) cursors.words[cursor + kTexWordBroadcasts] += 1u;
  return all;
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i == 0u) dispatch.words[0] = 0u;
  if (i >= params.units) return;
  uint cursor = i * kTextureCursorWords;
  uint state = cursors.words[cursor + kTexWordBatchState];
  if (state == kBatchEmpty) return;
  uint first_slot = i * params.batch_quads;
  uint count = cursors.words[cursor + kTexWordBatchCount];
  uint entry_words = out_rings.words[out_ring(i, 0u) + kRingWordEntryWords];
  // Loop budget (loop_budget.glsl): the shading of a batch is charged uniformly, for a
  // full batch, and fits half the budget (the machine keeps B <= kMaxBatchQuads); the
  // sends are charged per lane from what is left.
  uint blocks = attachment_count() + (params.src1_word != kRouteNoWord ? 1u : 0u);  // dual source: 1 + 1
  uint shade_iterations = params.batch_quads * (1u + 4u * (1u + blocks * 5u));
  pom_loop_spent = shade_iterations;
  uint send_budget = shade_iterations + (kLoopBudget - shade_iterations) / kLoopLanes;
  if (state == kBatchGathered) {
    for (uint k = 0u; k < count; ++k) {
      uint e = (first_slot + k) * kBatchEntryWords;
      if (pom_header_type(batches.words[e]) != kRecordQuad) continue;
      // An uncovered partner of a SIMD quad pair (texture_gather) was shaded only for its
      // neighbour's sake: it is sent nowhere and is no discarded quad either.
      if (pom_quad_coverage(batches.words[e]) == 0u) batches.words[e] = pom_make_header(kRecordPadding, 1u, 0u);
      else shade_in_place(e, first_slot + k);
      wrapper.quads[first_slot + k][kWrapperQuadCoverage] = 0u;
    }
    cursors.words[cursor + kTexWordBatchState] = kBatchShaded;
  }

  uint next = cursors.words[cursor + kTexWordBatchNext];
  while (next < count) {
    uint e = (first_slot + next) * kBatchEntryWords;
    uint header = batches.words[e];
    uint type = pom_header_type(header);
    uint size = pom_header_size(header);
    // A quad is copied once, anything else to every fragment processor.
    uint iterations = type == kRecordShadedQuad ? 1u + size
                    : type == kRecordPadding    ? 1u
                                                : 1u + params.units * (1u + size);
    if (!pom_loop_charge_within(iterations, send_budget)) {
      cursors.words[cursor + kTexWordBatchNext] = next;
      return;  // resumes in the next round
    }
    bool done;
    if (type == kRecordShadedQuad) {
      done = send_quad(i, cursor, e);
    } else if (type == kRecordPadding) {
      done = true;
    } else if (size >= 1u && size <= entry_words) {
      done = send_broadcast(i, cursor, e, size);
    } else {
      cursors.words[cursor + kTexWordDropped] += 1u;  // texture_gather only keeps records that fit
      done = true;
    }
    if (!done) {
      cursors.words[cursor + kTexWordBatchNext] = next;
      cursors.words[cursor + kTexWordStalls] += 1u;
      return;
    }
    next += 1u;
  }
  cursors.words[cursor + kTexWordBatchState] = kBatchEmpty;
  cursors.words[cursor + kTexWordBatchCount] = 0u;
  cursors.words[cursor + kTexWordBatchNext] = 0u;
}
