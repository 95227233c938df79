// Large-primitive subdivision and the fragment estimate: stamps tile every box exactly
// once (random boxes of sizes that are not multiples of the stamp), pieces of a primitive
// carry identical setup, and the estimate never undercounts the brute-force coverage.
#include "geometry/subdivision.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "geometry/primitive_setup.h"
#include "test_support.h"

namespace {

using namespace pom::geometry;
using namespace pom::test;
namespace rec = pom::records;

TEST(Subdivision, StampsTileEveryBoxExactlyOnce) {
  std::mt19937 rng(81);
  for (uint32_t stamp : {64u, 2u, 10u, 48u, 128u}) {
    for (int trial = 0; trial < 300; ++trial) {
      PixelRect box;
      box.x0 = int32_t(rng() % 500);
      box.y0 = int32_t(rng() % 500);
      const int32_t sizes[] = {1, 2, 63, 64, 65, 127, 130, 257};
      box.x1 = box.x0 + (trial % 3 ? sizes[rng() % 8] : int32_t(rng() % 700)) - 1;
      box.y1 = box.y0 + (trial % 3 ? sizes[rng() % 8] : int32_t(rng() % 700)) - 1;
      const StampGrid g = make_stamp_grid(box, stamp);
      EXPECT_EQ(g.origin_x % 2, 0);
      EXPECT_EQ(g.origin_y % 2, 0);
      std::vector<uint8_t> hit(size_t(box.x1 - box.x0 + 1) * size_t(box.y1 - box.y0 + 1), 0);
      for (uint32_t i = 0; i < g.count(); ++i) {
        const PixelRect p = g.piece(i);
        ASSERT_FALSE(p.empty());
        EXPECT_LE(p.x1 - p.x0 + 1, int32_t(stamp));
        EXPECT_LE(p.y1 - p.y0 + 1, int32_t(stamp));
        // A piece never straddles the stamp grid.
        EXPECT_EQ((p.x0 - g.origin_x) / int32_t(stamp), (p.x1 - g.origin_x) / int32_t(stamp));
        for (int32_t y = p.y0; y <= p.y1; ++y)
          for (int32_t x = p.x0; x <= p.x1; ++x) {
            ASSERT_GE(x, box.x0);
            ASSERT_LE(x, box.x1);
            ASSERT_GE(y, box.y0);
            ASSERT_LE(y, box.y1);
            ++hit[size_t(y - box.y0) * size_t(box.x1 - box.x0 + 1) + size_t(x - box.x0)];
          }
      }
      for (uint8_t h : hit) ASSERT_EQ(h, 1);
      EXPECT_EQ(g.subdivided(), g.count() > 1);
    }
  }
}

TEST(Subdivision, SmallBoxesAreNotSubdivided) {
  PixelRect box{10, 20, 73, 83};  // 64 x 64 at an even origin
  EXPECT_EQ(make_stamp_grid(box, 64).count(), 1u);
  box = {11, 20, 74, 83};  // 64 wide at an odd origin: spills into a second stamp
  EXPECT_EQ(make_stamp_grid(box, 64).count(), 2u);
}

TEST(FragmentEstimate, NeverBelowTheCoveredPixelCount) {
  std::mt19937 rng(91);
  const uint32_t w = 300, h = 200;
  std::uniform_real_distribution<float> cx(0.0f, float(w)), cy(0.0f, float(h)), small(-4.0f, 4.0f);
  SetupContext ctx;
  ctx.draw_region = {0, 0, int32_t(w) - 1, int32_t(h) - 1};
  std::vector<uint32_t> packet(rec::pom_prim_packet_words(rec::kPrimKindTriangle, 0));
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    float win[3][4];
    const float ox = cx(rng), oy = cy(rng);
    for (auto& v : win) {
      const bool tiny = trial % 2 == 0;
      v[0] = tiny ? ox + small(rng) : cx(rng);
      v[1] = tiny ? oy + small(rng) : cy(rng);
      v[2] = 0.5f;
      v[3] = 1.0f;
    }
    const SetupVertex a{win[0], nullptr, 0}, b{win[1], nullptr, 1}, c{win[2], nullptr, 2};
    PreparedPrimitive p;
    if (prepare_triangle(ctx, a, b, c, &p) != SetupOutcome::drawn) continue;
    write_triangle_setup(ctx, p, packet.data());
    const uint32_t bound = fragment_bound(p.twice_area_fixed, p.extent_fixed);
    const StampGrid g = make_stamp_grid(p.box, 64);
    for (uint32_t i = 0; i < g.count(); ++i) {
      Packet piece;
      piece.words = packet.data();
      piece.box = g.piece(i);
      const uint64_t covered = packet_coverage(piece).size();
      const uint32_t estimate = piece_fragment_estimate(piece.box, bound);
      ASSERT_GE(estimate, covered) << "trial " << trial;
      ASSERT_LE(estimate, 4096u);
    }
    ++checked;
  }
  EXPECT_GT(checked, 1500);
}

TEST(FragmentEstimate, LinesAndPointsToo) {
  std::mt19937 rng(92);
  std::uniform_real_distribution<float> c(0.0f, 200.0f), width(0.5f, 9.0f), size(0.5f, 80.0f);
  SetupContext ctx;
  ctx.draw_region = {0, 0, 199, 199};
  std::vector<uint32_t> packet(rec::pom_prim_packet_words(rec::kPrimKindPoint, 0));
  for (int trial = 0; trial < 1000; ++trial) {
    float a[4] = {c(rng), c(rng), 0.5f, 1.0f}, b[4] = {c(rng), c(rng), 0.5f, 1.0f};
    if (trial % 2) {
      b[0] = a[0] + (b[0] - a[0]) * 0.05f;  // short lines too
      b[1] = a[1] + (b[1] - a[1]) * 0.05f;
    }
    const SetupVertex va{a, nullptr, 0}, vb{b, nullptr, 1};
    PreparedPrimitive p;
    ctx.line_width = width(rng);
    const bool line = trial % 3 != 0;
    const SetupOutcome o =
        line ? prepare_line(ctx, va, vb, &p) : prepare_point(ctx, va, size(rng), &p);
    if (o != SetupOutcome::drawn) continue;
    if (line)
      write_line_setup(ctx, p, packet.data());
    else
      write_point_setup(ctx, p, packet.data());
    const uint32_t bound = fragment_bound(p.twice_area_fixed, p.extent_fixed);
    const StampGrid g = make_stamp_grid(p.box, 64);
    for (uint32_t i = 0; i < g.count(); ++i) {
      Packet piece;
      piece.words = packet.data();
      piece.box = g.piece(i);
      ASSERT_GE(piece_fragment_estimate(piece.box, bound), packet_coverage(piece).size()) << trial;
    }
  }
}

TEST(Subdivision, LargeTriangleIsSentAsStampsWithIdenticalSetup) {
  VertexBuffer vb(2);
  const uint32_t w = 301, h = 203;
  vb.add_window(-0.0f, 0.0f, 0.1f, 1, w, h);
  vb.add_window(float(w), 0.0f, 0.3f, 1, w, h);
  vb.add_window(0.0f, float(h), 0.7f, 1, w, h);
  const DrawResult r = run_one_draw(vb.draw(Topology::triangle_list), full_state(w, h), 4);
  ASSERT_TRUE(r.walk.ok) << r.walk.error;
  EXPECT_EQ(r.counters.subdivided, 1u);
  ASSERT_GT(r.walk.packets.size(), 4u);
  std::map<std::pair<int32_t, int32_t>, int> counts;
  const Packet& first = r.walk.packets[0];
  std::vector<uint32_t> rasterizers_used(4, 0);
  for (const Packet& p : r.walk.packets) {
    ++rasterizers_used[p.rasterizer];
    ASSERT_EQ(p.size, first.size);
    for (uint32_t k = rec::kPrimWordPlanes; k < p.size; ++k)
      ASSERT_EQ(p.words[k], first.words[k]) << "setup word " << k << " differs between pieces";
    EXPECT_LE(p.box.x1 - p.box.x0 + 1, 64);
    EXPECT_LE(p.box.y1 - p.box.y0 + 1, 64);
    for (const auto& px : packet_coverage(p)) ++counts[px];
  }
  for (uint32_t used : rasterizers_used)
    EXPECT_GT(used, 0u) << "the work should spread over all rasterizers";
  for (const auto& [px, c] : counts) ASSERT_EQ(c, 1);
  // The triangle covers about half the framebuffer.
  EXPECT_NEAR(double(counts.size()), w * h / 2.0, (w + h) * 1.0);
}

}  // namespace
