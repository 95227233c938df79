// records/small_division.h: the kernels' quotients by n as float multiplies must equal the
// integer ones for every operand below kSmallDivisionLimit and every n the machine takes
// (1..64), with the reciprocal rounded as the host rounds it (FragmentMachine). The C++
// and GLSL definitions are one, and both languages round binary32 to nearest.
#include <gtest/gtest.h>

#include <cstdint>

#include "records/small_division.h"

namespace {

namespace rec = pom::records;

TEST(SmallDivision, QuotientAndRemainderAreExactBelowTheLimitForEveryPipelineCount) {
  for (uint32_t n = 1; n <= 64; ++n) {
    const float reciprocal = 1.0f / static_cast<float>(n);
    uint32_t wrong = 0, first_wrong = 0;
    for (uint32_t a = 0; a < rec::kSmallDivisionLimit; ++a) {
      if (rec::pom_quotient(a, reciprocal) == a / n && rec::pom_remainder(a, n, reciprocal) == a % n) continue;
      if (wrong++ == 0) first_wrong = a;
    }
    EXPECT_EQ(wrong, 0u) << "n = " << n << ", first wrong operand " << first_wrong;
  }
}

TEST(SmallDivision, OwnerAndSlotMatchTheFragmentRecords) {
  for (uint32_t n : {1u, 2u, 3u, 4u, 7u, 16u, 64u}) {
    const float reciprocal = 1.0f / static_cast<float>(n);
    const uint32_t stride = rec::pom_fragment_interleave_stride(n);
    const uint32_t width = 16383, height = 16383;  // the machine's largest render area, odd
    const uint32_t slots = rec::pom_fragment_slots(width, height, n), per_row = rec::pom_fragment_slots_per_row(width, n);
    for (uint32_t qy = 0; qy < (height + 1) / 2; qy += 97)
      for (uint32_t qx = 0; qx < (width + 1) / 2; qx += 13) {
        const uint32_t owner = rec::pom_fragment_owner_strided(qx, qy, stride, n);
        ASSERT_EQ(rec::pom_owner_by(qx, qy, stride, n, reciprocal), owner) << "n " << n << " quad " << qx << "," << qy;
        ASSERT_EQ(rec::pom_slot_by(owner, qx, qy, slots, per_row, reciprocal),
                  rec::pom_fragment_slot_of(owner, qx, qy, slots, per_row, n));
      }
  }
}

}  // namespace
