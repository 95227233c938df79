// Records that the rasterizers write into their output rings (rasterizer i -> texture
// processor i, paper section 3.3): 2x2 fragment quads with a coverage mask, plus the
// ordering and barrier records of records/ring_records.h passed on unchanged (NextR,
// BarrierR / BarrierF, and state commands small enough for an output entry). Valid both as
// C++17 and as GLSL 4.50, like ring_records.h, whose header word format is used here too.
//
// A quad record refers to its primitive by packet sequence number (unique within a
// pass, records/ring_records.h kPrimWordSequence): the setup (plane equations) stays
// with the primitive packet, which a later stage looks up by that number, rather than
// being copied into every quad.
#ifndef POM_QUAD_RECORDS_H
#define POM_QUAD_RECORDS_H

#include "dual_language.h"

#ifdef __cplusplus
namespace pom::records {
#endif

// Chosen away from ring_records.h's types (1..5) so one reader can decode both.
POM_CONST uint kRecordQuad = 16u;

// Header flags (bits 24-31 of the header word) of a quad record.
POM_CONST uint kQuadFlagCoverageMask = 0xfu;  // bit 0 TL, 1 TR, 2 BL, 3 BR (x + 2 * y)
POM_CONST uint kQuadFlagFrontFacing = 0x10u;  // from the primitive packet

// Word offsets inside a quad record.
POM_CONST uint kQuadWordHeader = 0u;
POM_CONST uint kQuadWordSequence = 1u;     // packet sequence of the primitive
POM_CONST uint kQuadWordPosition = 2u;     // x | y << 16 of the top-left pixel, both even
POM_CONST uint kQuadWordPrimitiveId = 3u;  // gl_PrimitiveID
POM_CONST uint kQuadWords = 4u;

// Output ring entries must hold a quad and the forwarded NextR and barrier records.
POM_CONST uint kRasterOutputMinEntryWords = 6u;

struct QuadRecord {
  uint header;
  uint sequence;
  uint position;
  uint primitive_id;
};

POM_FN uint pom_quad_header(uint coverage, bool front_facing) {
  return (kRecordQuad & 0xffu) | (kQuadWords << 8) |
         ((coverage | (front_facing ? kQuadFlagFrontFacing : 0u)) << 24);
}
POM_FN uint pom_quad_coverage(uint header) { return (header >> 24) & kQuadFlagCoverageMask; }

// Per-rasterizer state that the rasterizer kernel keeps in device memory between rounds
// (a rasterizer stopped by a full output ring resumes from here in the next round), and
// its work counters. One block of kRasterCursorWords words per rasterizer.
POM_CONST uint kRasterCursorWords = 8u;
POM_CONST uint kCursorWordQuad = 0u;        // next quad index of the current primitive
POM_CONST uint kCursorWordSource = 1u;      // input ring (geometry source) being read
POM_CONST uint kCursorWordPrimitives = 2u;  // primitive packets finished
POM_CONST uint kCursorWordQuads = 3u;       // quad records written
POM_CONST uint kCursorWordFragments = 4u;   // covered pixels written
POM_CONST uint kCursorWordForwarded = 5u;   // records passed on (NextR, barriers, state)
POM_CONST uint kCursorWordDropped = 6u;     // records too large for an output entry, or unknown
POM_CONST uint kCursorWordStalls = 7u;      // rounds that ended on a full output ring

#ifdef __cplusplus
static_assert(sizeof(QuadRecord) == kQuadWords * 4, "quad layout");
static_assert(pom_quad_coverage(pom_quad_header(0xb, true)) == 0xb, "");
}  // namespace pom::records
#endif

#endif  // POM_QUAD_RECORDS_H
