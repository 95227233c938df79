// The shared record and vertex layouts: header packing, packet sizes, the paper's flit
// accounting, and the post-transform vertex layout offsets.
#include <gtest/gtest.h>

#include "records/ring_records.h"
#include "records/vertex_layout.h"

namespace rec = pom::records;

TEST(RingRecords, HeaderRoundTrips) {
  const uint32_t h = rec::pom_make_header(rec::kRecordPrimitive, 1234, 0x5a);
  EXPECT_EQ(rec::pom_header_type(h), rec::kRecordPrimitive);
  EXPECT_EQ(rec::pom_header_size(h), 1234u);
  EXPECT_EQ(rec::pom_header_flags(h), 0x5au);
}

TEST(RingRecords, PacketSizesGrowWithVaryingsAndPointCoordinates) {
  EXPECT_EQ(rec::pom_prim_packet_words(rec::kPrimKindTriangle, 0), rec::kPrimFixedWords);
  EXPECT_EQ(rec::pom_prim_packet_words(rec::kPrimKindTriangle, 3), rec::kPrimFixedWords + 36);
  EXPECT_EQ(rec::pom_prim_packet_words(rec::kPrimKindLine, 1), rec::kPrimFixedWords + 12);
  EXPECT_EQ(rec::pom_prim_packet_words(rec::kPrimKindPoint, 1), rec::kPrimFixedWords + 12 + 6);
  // The largest packet still fits the 16-bit size field.
  EXPECT_LT(rec::pom_prim_packet_words(rec::kPrimKindPoint, rec::kMaxVaryingSlots), 0xffffu);
}

TEST(RingRecords, FlitAccountingFollowsThePaper) {
  EXPECT_EQ(rec::kFlitBits, 160u);
  EXPECT_EQ(rec::kVertexPacketFlits, 2u);  // 320-bit vertex packet
  EXPECT_EQ(rec::kNextRFlits, 1u);
  // A state command with a 24-bit header and kind + payload words.
  EXPECT_EQ(rec::pom_state_command_flits(0), 1u);
  EXPECT_EQ(rec::pom_state_command_flits(3), 1u);  // 24 + 128 bits
  EXPECT_EQ(rec::pom_state_command_flits(4), 2u);  // 24 + 160 bits
}

TEST(RingRecords, BoxPacking) {
  const uint32_t xy = rec::pom_pack_xy(16383, 77);
  EXPECT_EQ(rec::pom_unpack_x(xy), 16383u);
  EXPECT_EQ(rec::pom_unpack_y(xy), 77u);
}

TEST(VertexLayout, OffsetsAndStride) {
  rec::VertexLayout l;
  EXPECT_EQ(l.varyings_offset(), 8u);
  EXPECT_EQ(l.stride(), 8u);
  l.clip_count = 2;
  l.cull_count = 2;
  l.varying_count = 3;
  EXPECT_EQ(l.cull_offset(), 7u);
  EXPECT_EQ(l.varyings_offset(), 12u);
  EXPECT_EQ(l.stride(), 24u);
  EXPECT_EQ(l.stride() % 4, 0u);
  EXPECT_TRUE(l.valid());
  l.clip_count = 5;
  l.cull_count = 4;
  EXPECT_FALSE(l.valid());
  l.clip_count = 1;
  l.interpolation[1] = 7;
  EXPECT_FALSE(l.valid());
}

TEST(VertexLayout, EveryDistanceCountKeepsVaryingsAligned) {
  for (uint32_t clip = 0; clip <= 8; ++clip)
    for (uint32_t cull = 0; clip + cull <= 8; ++cull) {
      const uint32_t off = rec::pom_vertex_varyings_offset(clip, cull);
      EXPECT_EQ(off % 4, 0u);
      EXPECT_GE(off, rec::kVertexWordDistances + clip + cull);
      EXPECT_LT(off, rec::kVertexWordDistances + clip + cull + 4);
    }
}
