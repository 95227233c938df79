// Layouts of the texture stage (paper section 3.4; DESIGN.md sections 1 and 3) as the
// fragment machine runs it: per round, texture processor i takes records from rasterizer
// i's output ring in order (compute_shaders/texture_gather.glsl, run by the rasterizer
// kernel's workgroup i) as long as the fragment rings they go to have room: a quad gets an
// entry of ring (i, f) of the fragment processor f that owns it and a wrapper slot, a
// NextR / barrier / state record goes straight into every ring (i, *). Then the app's
// translated fragment shader (runtime/shader/fragment_wrapper.h) shades the round's slots
// and writes each quad's shaded-quad record (records/fragment_records.h) into its entry;
// a quad left without a pixel (discard, sample mask) still fills its entry, with coverage
// 0, and the fragment processor counts it as killed. Valid both as C++17 and as GLSL
// 4.50, like ring_records.h.
//
// Wrapper quad list (fragment_wrapper.h binding 1): uvec4 {position (x | y << 16 of the
// top-left pixel), packet sequence, flags (coverage in bits 0-3, kQuadFlagFrontFacing),
// 1 + the word offset of its fragment-ring entry (0: none, the slot shades nothing)} per
// slot. The round's slots are handed out to the texture processors one after another
// (kDispatchWordSlots, an even number each, keeping llvmpipe's SIMD quad pairs in one
// 8-lane vector). Invariant between rounds: every slot has entry 0 (the gather writes the
// slots it hands out, the shader clears a slot's entry once it has written the record),
// so the tail of the shader's last workgroup shades nothing.
//
// Indirect dispatch of the shader: kDispatchWords words {groups_x, 1, 1, slots handed
// out}. The gather raises groups_x (atomicMax) to cover the highest slot it filled; the
// fragment processor sets it and the slots back to 0 after the dispatch has read it, so
// idle rounds dispatch nothing.
#ifndef POM_TEXTURE_RECORDS_H
#define POM_TEXTURE_RECORDS_H

#include "dual_language.h"
#include "fragment_records.h"
#include "quad_records.h"

#ifdef __cplusplus
namespace pom::records {
#endif

// The gather stages a round's wrapper quads (one uvec4 each, B per texture processor)
// before it knows where its slots start.
POM_CONST uint kWrapperQuadWords = 4u;
POM_CONST uint kWrapperQuadPosition = 0u;  // words of a wrapper quad (above)
POM_CONST uint kWrapperQuadSequence = 1u;
POM_CONST uint kWrapperQuadFlags = 2u;
POM_CONST uint kWrapperQuadEntry = 3u;
POM_CONST uint kTextureShaderLocalSize = 64u;
POM_CONST uint kDispatchWords = 4u;      // the shader's indirect dispatch: groups x, y, z and
POM_CONST uint kDispatchWordSlots = 3u;  // the wrapper slots handed out to this round's batches

// Workgroups of the shader dispatch that cover wrapper slots [0, slot_end).
POM_FN uint pom_texture_groups(uint slot_end) {
  return (slot_end * 4u + kTextureShaderLocalSize - 1u) / kTextureShaderLocalSize;
}

// ---- Texture processor cursor: kTextureCursorWords per unit ----------------------------
POM_CONST uint kTextureCursorWords = 16u;
POM_CONST uint kTexWordSentLo = 3u;           // fragment rings that already hold the record
POM_CONST uint kTexWordSentHi = 4u;           // being broadcast (bit f), while it is stalled
POM_CONST uint kTexWordQuads = 5u;            // quads gathered (each shaded exactly once)
POM_CONST uint kTexWordFragments = 6u;        // covered pixels gathered
POM_CONST uint kTexWordBroadcasts = 10u;      // NextR / barrier / state records broadcast
POM_CONST uint kTexWordDropped = 11u;         // records of unknown type or too large
POM_CONST uint kTexWordBadPacket = 12u;       // quads naming no packet of the pass
POM_CONST uint kTexWordBatches = 13u;         // rounds that gathered a record (batches)
POM_CONST uint kTexWordStalls = 14u;          // rounds that ended on a full fragment ring

// The wrapper's parameters (fragment_wrapper.h binding 0): the slots, n, the shaded
// record's colour blocks, then a texel-request counter per pipeline.
POM_CONST uint kParamsQuadCount = 0u;     // wrapper slots the buffers hold
POM_CONST uint kParamsPipelines = 1u;     // n
POM_CONST uint kParamsAttachments = 2u;   // the framebuffer's colour attachments (colour blocks)
POM_CONST uint kParamsSecondSource = 3u;  // 1: the run blends with the second source (one more block)
POM_CONST uint kParamsTexelRequests = 4u;

#ifdef __cplusplus
static_assert(pom_texture_groups(0) == 0 && pom_texture_groups(16) == 1 && pom_texture_groups(17) == 2, "");
}  // namespace pom::records
#endif

#endif  // POM_TEXTURE_RECORDS_H
