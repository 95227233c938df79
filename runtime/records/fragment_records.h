// Records and memory layouts of the fragment side of the network (paper sections 3.4-3.5,
// 4.1; DESIGN.md sections 3 and 6), valid both as C++17 and as GLSL 4.50 like
// ring_records.h (whose header word format is used here too):
//   - the shaded-quad record that a texture processor sends to the fragment processor
//     owning the quad, through the ring of that (texture/rasterizer i, fragment f) pair;
//     NextR, barrier and state records travel in the same rings unchanged (broadcast);
//   - the fixed 2D interleave that says which fragment processor owns quad (qx, qy);
//   - the framebuffer memory of a fragment processor: one block per owned quad,
//     component-major (all colours of the quad, then all depths), as in paper 3.5;
//   - the cursor words that the router (texture stand-in) and fragment kernels keep in
//     device memory between rounds.
// A shaded quad carries 1..8 colour attachments (RGBA, the shader's 32-bit words); the
// memory's per-slot layout depends on the framebuffer's formats (fragment_state_records.h).
#ifndef POM_FRAGMENT_RECORDS_H
#define POM_FRAGMENT_RECORDS_H

#include "dual_language.h"

#ifdef __cplusplus
namespace pom::records {
#endif

// Away from ring_records.h (1..5) and quad_records.h (16) so one reader decodes all.
POM_CONST uint kRecordShadedQuad = 17u;

// ---- Shaded quad ---------------------------------------------------------------------
// Header flags: the coverage mask and facing exactly as in a quad record
// (kQuadFlagCoverageMask, kQuadFlagFrontFacing of quad_records.h): bit p = pixel
// (x + (p & 1), y + (p >> 1)), p = 0 TL, 1 TR, 2 BL, 3 BR.
POM_CONST uint kShadedWordHeader = 0u;
POM_CONST uint kShadedWordSequence = 1u;     // packet sequence (API order) of the primitive
POM_CONST uint kShadedWordPosition = 2u;     // x | y << 16 of the top-left pixel, both even
POM_CONST uint kShadedWordPrimitiveId = 3u;  // gl_PrimitiveID
POM_CONST uint kShadedWordDepth = 4u;        // 4 x fp32 window depth, pixel order
// Colour of attachment c, pixel p, channel k at kShadedWordColor + 16 c + 4 p + k: the
// shader's output words for that location (fp32 bits, or the integer for UINT targets).
POM_CONST uint kShadedWordColor = 8u;
POM_CONST uint kShadedColorWords = 16u;      // per attachment: 4 pixels x RGBA
POM_FN uint pom_shaded_quad_words(uint color_count) { return kShadedWordColor + kShadedColorWords * color_count; }
POM_CONST uint kShadedQuadWords = 24u;       // the record with one colour attachment
POM_CONST uint kShadedQuadMaxWords = 136u;   // with eight

// Fragment input ring entries hold a shaded quad of the framebuffer's attachment count
// and never fewer than kFragmentInputEntryWords words, so that NextR, barriers and small
// state commands fit too (state records larger than an entry are dropped and counted).
POM_CONST uint kFragmentInputEntryWords = kShadedQuadWords;

POM_FN uint pom_shaded_quad_header_sized(uint coverage_and_facing, uint words) {
  return (kRecordShadedQuad & 0xffu) | ((words & 0xffu) << 8) | ((coverage_and_facing & 0xffu) << 24);
}
POM_FN uint pom_shaded_quad_header(uint coverage_and_facing) {
  return pom_shaded_quad_header_sized(coverage_and_facing, kShadedQuadWords);
}

// ---- Ownership: a fixed 2D interleave of quads over n fragment processors --------------
// Quad (qx, qy) (pixel (2qx, 2qy) is its top-left) belongs to
//   f = (qx + s * qy) mod n,   s = floor(sqrt(n)),
// so along a row n consecutive quads go to n different units, and the rows are shifted
// by s: a s x (n / s) block of neighbouring quads meets every unit once when s divides n
// (n = 4: 2x2 blocks, n = 16: 4x4 blocks), spreading small primitives over all units.
POM_FN uint pom_fragment_interleave_stride(uint n) {
  uint s = 1u;
  while ((s + 1u) * (s + 1u) <= n) s = s + 1u;
  return s;
}
// The owner for a stride computed once (kernels: the stride's loop counts against their
// loop budget, loop_budget.glsl).
POM_FN uint pom_fragment_owner_strided(uint qx, uint qy, uint stride, uint n) { return (qx + stride * qy) % n; }
POM_FN uint pom_fragment_owner(uint qx, uint qy, uint n) {
  return pom_fragment_owner_strided(qx, qy, pom_fragment_interleave_stride(n), n);
}

// ---- Fragment-processor memory ----------------------------------------------------------
// Every unit has the same number of quad slots, `pom_fragment_slots`; unit f's memory
// starts at word f * slots * kFragmentQuadWords of one buffer. Quad (qx, qy) of its owner
// is slot qy * ceil(quads_per_row / n) + qx / n: the quads one unit owns in a row are n
// apart, so qx / n tells them apart. A slot has `slot_words` words, component-major (all
// colour attachments, then depth, then stencil: fragment_state_records.h). The default
// framebuffer (one R8G8B8A8_UNORM attachment and D32_SFLOAT depth) has 8 words per slot:
//   words 0..3  colour of the 4 pixels (pixel order), packed R | G << 8 | B << 16 | A << 24
//   words 4..7  depth of the 4 pixels, fp32 bits
// Slots of pixels outside the framebuffer (odd sizes) exist and are never displayed.
POM_CONST uint kFragmentQuadWords = 8u;  // slot words of the default framebuffer
POM_CONST uint kFragmentWordColor = 0u;
POM_CONST uint kFragmentWordDepth = 4u;

POM_FN uint pom_quads_per_row(uint width) { return (width + 1u) / 2u; }
POM_FN uint pom_fragment_slots_per_row(uint width, uint n) { return (pom_quads_per_row(width) + n - 1u) / n; }
POM_FN uint pom_fragment_slots(uint width, uint height, uint n) {
  return pom_fragment_slots_per_row(width, n) * ((height + 1u) / 2u);
}
// Quad (qx, qy)'s slot in its owner's memory, and among all units' slots (owner by owner),
// from the framebuffer's pom_fragment_slots_per_row and pom_fragment_slots: a kernel
// computes those once, as an integer division is a scalar loop over the lanes on llvmpipe.
POM_FN uint pom_fragment_owner_slot(uint qx, uint qy, uint slots_per_row, uint n) { return qy * slots_per_row + qx / n; }
POM_FN uint pom_fragment_slot_of(uint owner, uint qx, uint qy, uint slots, uint slots_per_row, uint n) {
  return owner * slots + pom_fragment_owner_slot(qx, qy, slots_per_row, n);
}
POM_FN uint pom_fragment_slot(uint qx, uint qy, uint width, uint n) {
  return pom_fragment_owner_slot(qx, qy, pom_fragment_slots_per_row(width, n), n);
}
// First word of pixel (x, y)'s component that starts at word `component` of a slot of
// `slot_words` words and has `words_per_pixel` words per pixel, in slot `slot` (the
// pixel's quad's, pom_fragment_slot_of) of the buffer of all units' memories.
POM_FN uint pom_fragment_slot_component_word(uint slot, uint x, uint y, uint slot_words, uint component,
                                             uint words_per_pixel) {
  return slot * slot_words + component + ((x & 1u) + 2u * (y & 1u)) * words_per_pixel;
}
// The same from the framebuffer's size alone.
POM_FN uint pom_fragment_component_word(uint x, uint y, uint width, uint height, uint n, uint slot_words,
                                        uint component, uint words_per_pixel) {
  uint slot = pom_fragment_slot_of(pom_fragment_owner(x / 2u, y / 2u, n), x / 2u, y / 2u,
                                   pom_fragment_slots(width, height, n), pom_fragment_slots_per_row(width, n), n);
  return pom_fragment_slot_component_word(slot, x, y, slot_words, component, words_per_pixel);
}
// The same for the default framebuffer (kFragmentQuadWords, one word per pixel).
POM_FN uint pom_fragment_pixel_word(uint x, uint y, uint width, uint height, uint n, uint component) {
  return pom_fragment_component_word(x, y, width, height, n, kFragmentQuadWords, component, 1u);
}

// ---- Router (texture stand-in) cursor: kRouterCursorWords per unit ------------------------
POM_CONST uint kRouterCursorWords = 12u;
POM_CONST uint kRouterWordSentLo = 0u;     // fragment rings that already hold the record being
POM_CONST uint kRouterWordSentHi = 1u;     // broadcast (bit f), while a broadcast is stalled
POM_CONST uint kRouterWordQuads = 2u;      // shaded quads routed
POM_CONST uint kRouterWordFragments = 3u;  // covered pixels routed
POM_CONST uint kRouterWordBroadcasts = 4u; // NextR / barrier / state records broadcast
POM_CONST uint kRouterWordDropped = 5u;    // records too large for an entry, or unknown
POM_CONST uint kRouterWordStalls = 6u;     // rounds that ended on a full fragment ring
POM_CONST uint kRouterWordBadPacket = 7u;  // quads naming no packet of the packet table
POM_CONST uint kRouterWordColorBase = 8u;  // current kStateColorBase value (starts at 0)

// The router's own state command (ring_records.h kStateUser range): payload word 0 is
// added to gl_PrimitiveID to index the colour table (the draw's first colour).
POM_CONST uint kStateColorBase = 65u;

// ---- Fragment processor cursor: kFragmentCursorWords per unit -----------------------------
POM_CONST uint kFragmentCursorWords = 20u;
POM_CONST uint kFragWordListen = 0u;          // rasterizer whose ring is being followed
POM_CONST uint kFragWordBarrier = 1u;         // 1 + action while collecting a barrier's copies, else 0
POM_CONST uint kFragWordBarrierLo = 2u;       // rings whose copy was consumed (bit r)
POM_CONST uint kFragWordBarrierHi = 3u;
POM_CONST uint kFragWordBarrierSeq = 4u;      // barrier_sequence being collected
POM_CONST uint kFragWordBarrierResume = 5u;   // rasterizer to follow after it
POM_CONST uint kFragWordQuads = 6u;           // shaded quads merged
POM_CONST uint kFragWordFragments = 7u;       // covered pixels merged
POM_CONST uint kFragWordPassed = 8u;          // pixels that passed the depth test
POM_CONST uint kFragWordNextR = 9u;           // NextR followed
POM_CONST uint kFragWordBarriers = 10u;       // barriers completed
POM_CONST uint kFragWordStates = 11u;         // state records seen
POM_CONST uint kFragWordDropped = 12u;        // unknown records
POM_CONST uint kFragWordEndOfPass = 13u;      // barriers with kBarrierActionEndOfPass completed
POM_CONST uint kFragWordStalls = 14u;         // rounds that ended on an empty ring
POM_CONST uint kFragWordOrderErrors = 15u;    // records that break the ordering protocol
POM_CONST uint kFragWordState = 16u;          // the run's state in force (kStateFragmentState)

// ---- What a fragment processor received from each texture processor --------------------
// kFragmentSourceWords per (f, r), at (f * n + r) * kFragmentSourceWords: shaded quads of
// texture processor r merged by fragment processor f, their covered pixels, and the quads
// r shaded that lost every pixel (discard, sample mask), which arrive with coverage 0 and
// are only counted (texture_records.h). Summed over f they are r's routed and killed quads.
POM_CONST uint kFragmentSourceWords = 4u;
POM_CONST uint kFragSourceQuads = 0u;
POM_CONST uint kFragSourceFragments = 1u;
POM_CONST uint kFragSourceKilled = 2u;

// ---- The display pass (display.comp) ------------------------------------------------------
// One dispatch moves one image region (an aspect of an attachment): workgroups (x, y)
// cover quad columns [64 x, 64 x + 64) of quad rows [8 y, 8 y + 8). The regions are a
// uniform buffer at kDisplayRegionBinding, kDisplayRegionVec4s uvec4s a region:
// (component, first image word (a multiple of 4), bytes per pixel, value mask), (image
// words, 0, 0, 0). The dispatch's pipeline is specialized (constant ids kDisplaySpec*)
// for its direction, its texel size and whether it fills: on a load, the region holds one
// texel, loaded into every pixel (an image the driver cleared whole).
// Binding 1 and binding 3 are the same image buffer, as words and as uvec4s.
POM_CONST uint kDisplayRegionBinding = 2u;
POM_CONST uint kDisplayMaxRegions = 10u;  // 8 colour attachments (kMaxColorAttachments), depth, stencil
POM_CONST uint kDisplayRegionVec4s = 2u;
POM_CONST uint kDisplayGroupQuads = 64u;  // display.comp's local size: one quad (column) an invocation
POM_CONST uint kDisplayGroupRows = 8u;    // quad rows a workgroup moves
POM_CONST uint kDisplaySpecLoad = 0u;        // 0 display (memory -> image), 1 load
POM_CONST uint kDisplaySpecTexelWords = 1u;  // 1, 2 or 4 words a texel; 0: 1 or 2-byte texels
POM_CONST uint kDisplaySpecFill = 2u;        // 1: a load of one texel into every pixel

#ifdef __cplusplus
static_assert(pom_shaded_quad_words(1) == kShadedQuadWords && pom_shaded_quad_words(8) == kShadedQuadMaxWords,
              "shaded quad layout");
static_assert(pom_fragment_interleave_stride(1) == 1 && pom_fragment_interleave_stride(4) == 2 &&
                  pom_fragment_interleave_stride(16) == 4 && pom_fragment_interleave_stride(64) == 8,
              "");
static_assert(pom_fragment_owner(1, 0, 4) == 1 && pom_fragment_owner(0, 1, 4) == 2 && pom_fragment_owner(1, 1, 4) == 3,
              "n = 4: 2x2 blocks");
static_assert(pom_fragment_slots(67, 45, 16) == 3 * 23, "");
}  // namespace pom::records
#endif

#endif  // POM_FRAGMENT_RECORDS_H
