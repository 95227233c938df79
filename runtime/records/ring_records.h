// Layouts of the records that travel in the rings from the geometry stage (the CPU
// distribution processor) to the rasterizers: primitive packets carrying the complete
// triangle / line / point setup, NextR ordering commands, BarrierR / BarrierF, and state
// commands. This ONE header is valid both as C++17 and as GLSL 4.50, so the compute
// kernels read exactly what the CPU writes:
//   - only 32-bit `uint` / `int` / `float` members (64-bit values as lo/hi words);
//   - constants through POM_CONST, small helpers through POM_FN;
//   - C++-only parts (namespace, static_asserts) behind #ifdef __cplusplus.
// A ring is an array of 32-bit words; every record starts with a header word
//   bits 0-7 record type, bits 8-23 record size in words (header included), bits 24-31 flags
// so a reader can skip records it does not know.
//
// Accounting follows the paper (section 3.2, 4.1): 160-bit flits, a vertex packet is
// 2 flits, a NextR is 1 flit. Our ring records are larger than the paper's packets
// because they carry the finished setup (DESIGN.md section 5); the traffic statistics use
// the paper's sizes (pom_*_flits below), the ring sizes are counted separately.
#ifndef POM_RING_RECORDS_H
#define POM_RING_RECORDS_H

#include "dual_language.h"

#ifdef __cplusplus
#include <cstddef>
namespace pom::records {
#endif

// ---- Record types ----------------------------------------------------------------
POM_CONST uint kRecordPrimitive = 1u;  // a primitive packet (triangle, line or point)
POM_CONST uint kRecordNextR = 2u;      // end of a block: listen to `next` from now on
POM_CONST uint kRecordBarrierR = 3u;   // all rasterizers synchronise here
POM_CONST uint kRecordBarrierF = 4u;   // all fragment processors synchronise here
POM_CONST uint kRecordState = 5u;      // a broadcast state command (last writer wins)

// ---- Header word -------------------------------------------------------------------
POM_CONST uint kHeaderTypeMask = 0xffu;
POM_CONST uint kHeaderSizeShift = 8u;
POM_CONST uint kHeaderSizeMask = 0xffffu;
POM_CONST uint kHeaderFlagsShift = 24u;

POM_FN uint pom_make_header(uint type, uint size_words, uint flags) {
  return (type & kHeaderTypeMask) | ((size_words & kHeaderSizeMask) << kHeaderSizeShift) |
         (flags << kHeaderFlagsShift);
}
POM_FN uint pom_header_type(uint header) { return header & kHeaderTypeMask; }
POM_FN uint pom_header_size(uint header) { return (header >> kHeaderSizeShift) & kHeaderSizeMask; }
POM_FN uint pom_header_flags(uint header) { return header >> kHeaderFlagsShift; }

// ---- Primitive packet ----------------------------------------------------------------
// Flags of a primitive packet header.
POM_CONST uint kPrimKindMask = 0x3u;
POM_CONST uint kPrimKindTriangle = 0u;
POM_CONST uint kPrimKindLine = 1u;
POM_CONST uint kPrimKindPoint = 2u;
POM_CONST uint kPrimFlagFrontFacing = 0x4u;

// Every primitive has exactly 4 edge planes (a triangle's 4th plane is "always inside":
// c = 1, dcdx = dcdy = 0), so the rasterizer runs one loop for all kinds.
POM_CONST uint kPrimPlaneCount = 4u;
POM_CONST uint kPlaneWords = 4u;

// Word offsets inside a primitive packet.
POM_CONST uint kPrimWordHeader = 0u;
POM_CONST uint kPrimWordPrimitiveId = 1u;   // gl_PrimitiveID (index of the primitive in its draw)
POM_CONST uint kPrimWordSequence = 2u;      // packet number in API order within the pass
POM_CONST uint kPrimWordBoxMin = 3u;        // x0 | y0 << 16, inclusive pixels
POM_CONST uint kPrimWordBoxMax = 4u;        // x1 | y1 << 16, inclusive pixels
POM_CONST uint kPrimWordPlanes = 5u;        // 4 x { c_lo, c_hi, dcdx, dcdy }
POM_CONST uint kPrimWordZPlane = 21u;       // { a0, dadx, dady } of window z
POM_CONST uint kPrimWordWPlane = 24u;       // { a0, dadx, dady } of window w (= 1/w_clip)
POM_CONST uint kPrimWordDepthOffset = 27u;  // polygon offset (depth bias), already clamped
POM_CONST uint kPrimWordVaryings = 28u;     // per slot { a0[4], dadx[4], dady[4] }
POM_CONST uint kPrimFixedWords = 28u;
POM_CONST uint kVaryingSlotWords = 12u;
// Points append { s.a0, s.dadx, s.dady, t.a0, t.dadx, t.dady } for gl_PointCoord
// (upper-left origin) after the varyings.
POM_CONST uint kPointCoordWords = 6u;

// Edge function of plane p at integer pixel (x, y) (the pixel centre, since positions
// were snapped after subtracting the half-pixel offset):
//   E = c - dcdx * x + dcdy * y   (64-bit), the pixel is inside when E > 0 for all planes.
// dcdx and dcdy are per-pixel steps (llvmpipe's fixed-point deltas already << 8).
struct PrimitivePlane {
  uint c_lo;
  uint c_hi;
  int dcdx;
  int dcdy;
};

// The fixed part of a primitive packet; varyings (and point coordinates) follow.
struct PrimitivePacketFixed {
  uint header;
  uint primitive_id;
  uint sequence;
  uint box_min;
  uint box_max;
  PrimitivePlane planes[4];
  float z_plane[3];
  float w_plane[3];
  float depth_offset;
};

POM_FN uint pom_prim_packet_words(uint kind, uint varying_slots) {
  return kPrimFixedWords + varying_slots * kVaryingSlotWords +
         (kind == kPrimKindPoint ? kPointCoordWords : 0u);
}
POM_FN uint pom_pack_xy(uint x, uint y) { return (x & 0xffffu) | (y << 16); }
POM_FN uint pom_unpack_x(uint xy) { return xy & 0xffffu; }
POM_FN uint pom_unpack_y(uint xy) { return xy >> 16; }

// ---- NextR ---------------------------------------------------------------------------
// Ends a block: the reader (and, forwarded, every fragment processor) continues with the
// stream of rasterizer `next`.
POM_CONST uint kNextRWords = 2u;
struct NextRRecord {
  uint header;
  uint next;
};

// ---- BarrierR / BarrierF ---------------------------------------------------------------
// Emitted to every rasterizer of the context at the same point of the command stream. A
// reader that meets a barrier in the stream it is following consumes the copy of the same
// barrier (same `barrier_sequence`) in every other stream (what lies before it there are
// only state commands it has already applied), performs `action` once, and goes on with
// the stream of rasterizer `resume`.
POM_CONST uint kBarrierWords = 6u;
POM_CONST uint kBarrierActionNone = 0u;
POM_CONST uint kBarrierActionEndOfPass = 1u;   // last record of a render pass
POM_CONST uint kBarrierActionClear = 2u;       // arg0: clear table index (vkCmdClearAttachments)
POM_CONST uint kBarrierActionQueryBegin = 3u;  // arg0: query pool slot
POM_CONST uint kBarrierActionQueryEnd = 4u;    // arg0: query pool slot
POM_CONST uint kBarrierActionUser = 16u;       // first value free for the layer
struct BarrierRecord {
  uint header;
  uint barrier_sequence;
  uint resume;
  uint action;
  uint arg0;
  uint arg1;
};

// ---- State command ---------------------------------------------------------------------
// Broadcast to every rasterizer; a reader applies each copy it meets (values only, so
// applying an older copy again before a newer one is harmless). Payload words follow the
// two fixed words; their meaning depends on `kind`.
POM_CONST uint kStateFixedWords = 2u;
POM_CONST uint kStateMaxPayloadWords = 32u;
POM_CONST uint kStatePipeline = 1u;       // payload: pipeline table index
POM_CONST uint kStateDescriptorSet = 2u;  // payload: set number, descriptor table index
POM_CONST uint kStatePushConstants = 3u;  // payload: push-constant table index
POM_CONST uint kStateDynamic = 4u;        // payload: dynamic-state table index
POM_CONST uint kStateDraw = 5u;           // payload: draw index, first instance, instance
POM_CONST uint kStateUser = 64u;          // first value free for the layer
struct StateRecordFixed {
  uint header;
  uint kind;
};

// ---- Paper accounting ------------------------------------------------------------------
POM_CONST uint kFlitBits = 160u;
POM_CONST uint kPacketHeaderBits = 24u;
POM_CONST uint kVertexPacketFlits = 2u;  // 228 bits of vertex + 60 bits of primitive/box
POM_CONST uint kNextRFlits = 1u;
POM_CONST uint kBarrierFlits = 1u;
POM_FN uint pom_state_command_flits(uint payload_words) {
  return (kPacketHeaderBits + 32u * (payload_words + 1u) + kFlitBits - 1u) / kFlitBits;
}

#ifdef __cplusplus
static_assert(sizeof(PrimitivePlane) == kPlaneWords * 4, "plane layout");
static_assert(sizeof(PrimitivePacketFixed) == kPrimFixedWords * 4, "packet layout");
static_assert(offsetof(PrimitivePacketFixed, primitive_id) == kPrimWordPrimitiveId * 4, "");
static_assert(offsetof(PrimitivePacketFixed, sequence) == kPrimWordSequence * 4, "");
static_assert(offsetof(PrimitivePacketFixed, box_min) == kPrimWordBoxMin * 4, "");
static_assert(offsetof(PrimitivePacketFixed, box_max) == kPrimWordBoxMax * 4, "");
static_assert(offsetof(PrimitivePacketFixed, planes) == kPrimWordPlanes * 4, "");
static_assert(offsetof(PrimitivePacketFixed, z_plane) == kPrimWordZPlane * 4, "");
static_assert(offsetof(PrimitivePacketFixed, w_plane) == kPrimWordWPlane * 4, "");
static_assert(offsetof(PrimitivePacketFixed, depth_offset) == kPrimWordDepthOffset * 4, "");
static_assert(kPrimWordPlanes + kPrimPlaneCount * kPlaneWords == kPrimWordZPlane, "");
static_assert(sizeof(NextRRecord) == kNextRWords * 4, "NextR layout");
static_assert(sizeof(BarrierRecord) == kBarrierWords * 4, "barrier layout");
static_assert(sizeof(StateRecordFixed) == kStateFixedWords * 4, "state layout");
static_assert(pom_state_command_flits(1) == 1 && pom_state_command_flits(4) == 2, "");
}  // namespace pom::records
#endif

#endif  // POM_RING_RECORDS_H
