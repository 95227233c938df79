// Layouts of the texture stage (paper section 3.4; DESIGN.md sections 1 and 3) as the
// fragment machine runs it: texture processor i gathers a batch of records from
// rasterizer i's output ring (compute_shaders/texture_gather.glsl, run by the rasterizer
// kernel's workgroup i), the app's translated fragment shader shades the batch's quads
// (runtime/shader/fragment_wrapper.h), and texture_route.comp turns them into shaded-quad records (records/fragment_records.h) and
// sends them, in batch order, to the fragment processors. Valid both as C++17 and as GLSL
// 4.50, like ring_records.h.
//
// Batches: one per texture processor, `batch_quads` (B) entries of kBatchEntryWords words
// each; unit i's batch starts at word i * B * kBatchEntryWords. Entry k holds the k-th
// record gathered (a quad record, or a NextR / barrier / state record kept in its place),
// and after shading the shaded-quad record that replaces a quad in place. The batch's
// quads are shaded at the wrapper's quad slots base + k (one slot per entry; the slots of
// non-quad entries keep coverage 0, so their lanes run as helpers without side effects),
// base handed out to the round's batches one after another (kDispatchWordSlots, an even
// number of slots each) and kept in kTexWordShadeBase.
//
// Wrapper quad list (fragment_wrapper.h binding 1): uvec4 {x, y, packet sequence,
// coverage} per slot. Invariant between rounds: every slot of a batch that is not being
// shaded has coverage 0 (texture_route clears a batch's slots once it has read their
// results), so a dispatch over slots of other units shades nothing twice.
//
// Indirect dispatch of the shader: kDispatchWords words {groups_x, 1, 1, slots handed
// out}. The gather raises groups_x (atomicMax) to cover the highest slot it filled;
// texture_route sets it and the slots back to 0 after the dispatch has read it, so idle
// rounds dispatch nothing.
#ifndef POM_TEXTURE_RECORDS_H
#define POM_TEXTURE_RECORDS_H

#include "dual_language.h"
#include "fragment_records.h"
#include "quad_records.h"

#ifdef __cplusplus
namespace pom::records {
#endif

// A batch entry holds a raster-output record or the shaded quad that replaces it (up to
// eight colour attachments).
POM_CONST uint kBatchEntryWords = kShadedQuadMaxWords;

// One wrapper quad (uvec4) and the shader's invocations per workgroup
// (shader::kFragmentWrapperLocalSize; checked on the C++ side).
POM_CONST uint kWrapperQuadWords = 4u;
POM_CONST uint kWrapperQuadCoverage = 3u;  // word of the coverage mask in a wrapper quad
POM_CONST uint kTextureShaderLocalSize = 64u;
POM_CONST uint kDispatchWords = 4u;      // the shader's indirect dispatch: groups x, y, z and
POM_CONST uint kDispatchWordSlots = 3u;  // the wrapper slots handed out to this round's batches

// Workgroups of the shader dispatch that cover wrapper slots [0, slot_end).
POM_FN uint pom_texture_groups(uint slot_end) {
  return (slot_end * 4u + kTextureShaderLocalSize - 1u) / kTextureShaderLocalSize;
}

// A batch entry that only aligns the next quad pair to an even slot (texture_gather with
// pair_quads) or stands for a pair's uncovered partner after shading: sent nowhere.
POM_CONST uint kRecordPadding = 18u;

// Batch states.
POM_CONST uint kBatchEmpty = 0u;     // texture_gather may fill it
POM_CONST uint kBatchGathered = 1u;  // filled and shaded this round; route reads the results
POM_CONST uint kBatchShaded = 2u;    // shaded-quad records in place, being sent

// ---- Texture processor cursor: kTextureCursorWords per unit ----------------------------
POM_CONST uint kTextureCursorWords = 16u;
POM_CONST uint kTexWordBatchState = 0u;       // kBatch*
POM_CONST uint kTexWordBatchCount = 1u;       // records in the batch
POM_CONST uint kTexWordBatchNext = 2u;        // next record of the batch to send
POM_CONST uint kTexWordSentLo = 3u;           // fragment rings that already hold the record
POM_CONST uint kTexWordSentHi = 4u;           // being broadcast (bit f), while it is stalled
POM_CONST uint kTexWordQuads = 5u;            // quads gathered (each shaded exactly once)
POM_CONST uint kTexWordFragments = 6u;        // covered pixels gathered
POM_CONST uint kTexWordRouted = 7u;           // shaded quads sent to a fragment processor
POM_CONST uint kTexWordRoutedFragments = 8u;  // pixels sent (covered, not discarded)
POM_CONST uint kTexWordKilled = 9u;           // quads left without a pixel (discard), not sent
POM_CONST uint kTexWordBroadcasts = 10u;      // NextR / barrier / state records broadcast
POM_CONST uint kTexWordDropped = 11u;         // records of unknown type or too large
POM_CONST uint kTexWordBadPacket = 12u;       // quads naming no packet of the pass
POM_CONST uint kTexWordBatches = 13u;         // batches gathered
POM_CONST uint kTexWordStalls = 14u;          // rounds that ended on a full fragment ring
POM_CONST uint kTexWordShadeBase = 15u;      // the batch's first wrapper slot (texture_gather)

// texture_route's `colors` push constant: attachments in the shaded quad (bits 0-7) and
// colour locations the shader writes (bits 8-15; attachments beyond them get zeros).
POM_FN uint pom_route_colors(uint attachments, uint shader_locations) { return attachments | (shader_locations << 8); }
POM_CONST uint kRouteNoWord = 0xffffffffu;  // "the shader has no such output word"

#ifdef __cplusplus
static_assert(kBatchEntryWords >= kRasterOutputMinEntryWords, "a batch entry holds any raster-output record");
static_assert(pom_texture_groups(0) == 0 && pom_texture_groups(16) == 1 && pom_texture_groups(17) == 2, "");
}  // namespace pom::records
#endif

#endif  // POM_TEXTURE_RECORDS_H
