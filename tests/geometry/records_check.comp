// Compiled by a CTest test: proves records/ring_records.h and records/vertex_layout.h are
// valid GLSL and that a kernel can decode a primitive packet with them.
#version 450
#extension GL_GOOGLE_include_directive : require

#include "records/ring_records.h"
#include "records/vertex_layout.h"

layout(local_size_x = 1) in;
layout(std430, binding = 0) readonly buffer Ring { uint words[]; } ring;
layout(std430, binding = 1) writeonly buffer Out { uint result[]; } result_buffer;

void main() {
  uint header = ring.words[0];
  uint size = pom_header_size(header);
  uint acc = 0u;
  if (pom_header_type(header) == kRecordPrimitive) {
    uint box = ring.words[kPrimWordBoxMin];
    acc += pom_unpack_x(box) + pom_unpack_y(box);
    for (uint p = 0u; p < kPrimPlaneCount; ++p) {
      uint base = kPrimWordPlanes + p * kPlaneWords;
      acc += ring.words[base] ^ uint(int(ring.words[base + 2u]));
    }
    acc += floatBitsToUint(uintBitsToFloat(ring.words[kPrimWordZPlane]));
    acc += pom_prim_packet_words(pom_header_flags(header) & kPrimKindMask, 1u);
  } else if (pom_header_type(header) == kRecordNextR) {
    acc = ring.words[1];
  }
  acc += pom_vertex_stride(2u, 1u, 3u) + kInterpNoPerspective + pom_state_command_flits(3u);
  result_buffer.result[0] = acc + size;
}
