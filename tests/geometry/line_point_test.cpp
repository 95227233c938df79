// Line and point setup: coverage of rectangular lines and square points against
// brute-force references (pixel centre inside the snapped shape, top-left rule),
// attribute planes, point sizes and the point guard band.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "geometry/fixed_point.h"
#include "test_support.h"

namespace {

using namespace pom::geometry;
using namespace pom::test;

struct Pt {
  int64_t x, y;
};
int64_t orient(Pt a, Pt b, Pt p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); }

// Convex polygon, any orientation; top and left edges inclusive (y down).
bool ref_inside_convex(const std::vector<Pt>& v, int32_t px, int32_t py) {
  const Pt p{int64_t(px) * 256, int64_t(py) * 256};
  const size_t n = v.size();
  int64_t twice_area = 0;
  for (size_t i = 0; i < n; ++i)
    twice_area += v[i].x * v[(i + 1) % n].y - v[(i + 1) % n].x * v[i].y;
  if (twice_area == 0) return false;
  for (size_t i = 0; i < n; ++i) {
    const Pt a = v[i], b = v[(i + 1) % n];
    if (a.x == b.x && a.y == b.y) continue;
    const int64_t side = twice_area > 0 ? 1 : -1;  // interior is on this side of every edge
    const int64_t o = orient(a, b, p) * side;
    if (o > 0) continue;
    if (o < 0) return false;
    bool top_left;
    if (a.y == b.y) {
      // Interior below the edge?
      const int64_t below = orient(a, b, Pt{a.x, a.y + 1}) * side;
      top_left = below > 0;
    } else {
      const int64_t right = orient(a, b, Pt{a.x + 1, a.y}) * side;
      top_left = right > 0;
    }
    if (!top_left) return false;
  }
  return true;
}

int32_t ref_round_away(float f) { return f >= 0 ? int32_t(f + 0.5f) : int32_t(f - 0.5f); }

std::map<std::pair<int32_t, int32_t>, int> counts_of(const DrawResult& r) {
  std::map<std::pair<int32_t, int32_t>, int> counts;
  for (const Packet& p : r.walk.packets)
    for (const auto& px : packet_coverage(p)) ++counts[px];
  return counts;
}

TEST(LineSetup, HorizontalWidthOneLineCoversOneRow) {
  VertexBuffer vb(1);
  vb.add_window(10.5f, 20.5f, 0.5f, 1, 64, 64);
  vb.add_window(30.5f, 20.5f, 0.5f, 1, 64, 64);
  const DrawResult r = run_one_draw(vb.draw(Topology::line_list), full_state(64, 64));
  ASSERT_TRUE(r.status.ok());
  const auto counts = counts_of(r);
  EXPECT_EQ(counts.size(), 20u);
  for (int x = 10; x < 30; ++x) EXPECT_EQ(counts.count({x, 20}), 1u) << x;
  ASSERT_EQ(r.walk.packets.size(), 1u);
  EXPECT_TRUE(r.walk.packets[0].front);
  EXPECT_EQ(r.walk.packets[0].kind, pom::records::kPrimKindLine);
}

TEST(LineSetup, RandomWideLinesMatchTheReferenceRectangle) {
  std::mt19937 rng(61);
  const uint32_t w = 80, h = 60;
  std::uniform_real_distribution<float> cx(1.0f, float(w) - 1), cy(1.0f, float(h) - 1),
      width(1.0f, 6.0f);
  for (int trial = 0; trial < 250; ++trial) {
    VertexBuffer vb(1);
    float wx[2], wy[2];
    for (int k = 0; k < 2; ++k) {
      wx[k] = cx(rng);
      wy[k] = cy(rng);
      vb.add_window(wx[k], wy[k], 0.5f, 1, w, h);
    }
    RasterState s = full_state(w, h);
    s.line_width = width(rng);
    const DrawResult r = run_one_draw(vb.draw(Topology::line_list), s, 2);
    ASSERT_TRUE(r.walk.ok);
    // Reference corners from the (fused) window positions, as lp_setup_line.c builds them.
    const auto vp = make_viewport_transform(s.viewport, true);
    float px[2], py[2];
    for (int k = 0; k < 2; ++k) {
      const TransformedVertex t = transform_vertex(vb.vertex(k), vb.layout, vp, {});
      px[k] = t.window[0];
      py[k] = t.window[1];
    }
    const float dx = px[0] - px[1], dy = py[0] - py[1];
    const float scale = (s.line_width * 0.5f) / std::sqrt(dx * dx + dy * dy);
    const int64_t tx = ref_round_away(256.0f * (-dy * scale));
    const int64_t ty = ref_round_away(256.0f * (dx * scale));
    const int64_t x1 = ref_round_away(256.0f * (px[0] - 0.5f)),
                  y1 = ref_round_away(256.0f * (py[0] - 0.5f));
    const int64_t x2 = ref_round_away(256.0f * (px[1] - 0.5f)),
                  y2 = ref_round_away(256.0f * (py[1] - 0.5f));
    const std::vector<Pt> quad = {
        {x1 - tx, y1 - ty}, {x2 - tx, y2 - ty}, {x2 + tx, y2 + ty}, {x1 + tx, y1 + ty}};
    const auto counts = counts_of(r);
    for (int32_t yy = 0; yy < int32_t(h); ++yy)
      for (int32_t xx = 0; xx < int32_t(w); ++xx) {
        const bool expect = ref_inside_convex(quad, xx, yy);
        const auto it = counts.find({xx, yy});
        ASSERT_EQ(it == counts.end() ? 0 : it->second, expect ? 1 : 0)
            << "pixel " << xx << "," << yy << " trial " << trial;
      }
  }
}

TEST(LineSetup, AttributesVaryAlongTheLineOnly) {
  VertexBuffer vb(2);
  vb.layout.interpolation[1] = pom::records::kInterpFlat;
  vb.add_window(5.3f, 7.1f, 0.2f, 2, 64, 64);
  vb.add_window(40.7f, 29.9f, 0.8f, 1, 64, 64);
  vb.varying(0, 1)[0] = 11.0f;
  vb.varying(1, 1)[0] = 22.0f;
  const DrawResult r = run_one_draw(vb.draw(Topology::line_strip), full_state(64, 64));
  ASSERT_EQ(r.walk.packets.size(), 1u);
  const float* f = packet_floats(r.walk.packets[0]);
  const float* z = f + pom::records::kPrimWordZPlane;
  const float ldx = 40.7f - 5.3f, ldy = 29.9f - 7.1f;
  // Gradient parallel to the line: dadx / dady == dx / dy.
  EXPECT_NEAR(z[1] * ldy, z[2] * ldx, 1e-6);
  const float* flat = f + pom::records::kPrimWordVaryings + 12;
  EXPECT_EQ(flat[0], 11.0f);
  EXPECT_EQ(flat[4], 0.0f);
}

TEST(LineSetup, ClippedLineStaysInTheViewport) {
  VertexBuffer vb(1);
  vb.add(-3.0f, 0.1f, 0.5f, 1.0f);
  vb.add(0.5f, 0.2f, 0.5f, 1.0f);
  const DrawResult r = run_one_draw(vb.draw(Topology::line_list), full_state(50, 50));
  ASSERT_TRUE(r.walk.ok);
  EXPECT_EQ(r.counters.clipped, 1u);
  ASSERT_FALSE(r.walk.packets.empty());
  const auto counts = counts_of(r);
  EXPECT_EQ(counts.begin()->first.first, 0);  // starts at the left edge
  for (const auto& [p, c] : counts) {
    EXPECT_GE(p.first, 0);
    EXPECT_LE(p.first, 38);
  }
}

TEST(PointSetup, SizesRoundToSquaresOfWholeAndFractionalPixels) {
  struct Case {
    float size;
    uint32_t expect;
  } cases[] = {{1.0f, 1}, {0.2f, 1}, {2.0f, 4}, {3.0f, 9}, {4.0f, 16}};
  for (const Case& c : cases) {
    VertexBuffer vb(1);
    vb.add_window(10.5f, 20.5f, 0.5f, 1, 64, 64);
    vb.vertex(0)[pom::records::kVertexWordPointSize] = c.size;
    const DrawResult r = run_one_draw(vb.draw(Topology::point_list), full_state(64, 64));
    ASSERT_TRUE(r.status.ok());
    EXPECT_EQ(counts_of(r).size(), c.expect) << c.size;
  }
}

TEST(PointSetup, RandomPointsMatchTheReferenceSquare) {
  std::mt19937 rng(71);
  std::uniform_real_distribution<float> pos(-3.0f, 67.0f), size(0.5f, 300.0f);
  for (int trial = 0; trial < 300; ++trial) {
    VertexBuffer vb(1);
    const float wx = pos(rng), wy = pos(rng);
    vb.add_window(wx, wy, 0.5f, 1, 64, 64);
    const float sz = trial % 4 == 0 ? size(rng) : size(rng) * 0.03f;
    vb.vertex(0)[pom::records::kVertexWordPointSize] = sz;
    const DrawResult r = run_one_draw(vb.draw(Topology::point_list), full_state(64, 64), 3);
    ASSERT_TRUE(r.walk.ok);
    const auto vp = make_viewport_transform({0, 0, 64, 64, 0, 1}, true);
    const TransformedVertex t = transform_vertex(vb.vertex(0), vb.layout, vp, {});
    const float clamped = sz > 255.0f ? 255.0f : sz;
    const int64_t fw = std::max<int64_t>(256, ref_round_away(256.0f * clamped));
    const int64_t x0 = ref_round_away(256.0f * (t.window[0] - 0.5f)) - fw / 2;
    const int64_t y0 = ref_round_away(256.0f * (t.window[1] - 0.5f)) - fw / 2;
    const auto counts = counts_of(r);
    for (int32_t yy = 0; yy < 64; ++yy)
      for (int32_t xx = 0; xx < 64; ++xx) {
        const bool expect =
            256 * xx >= x0 && 256 * xx < x0 + fw && 256 * yy >= y0 && 256 * yy < y0 + fw;
        const auto it = counts.find({xx, yy});
        ASSERT_EQ(it == counts.end() ? 0 : it->second, expect ? 1 : 0)
            << "pixel " << xx << "," << yy << " size " << sz << " at " << wx << "," << wy;
      }
  }
}

TEST(PointSetup, PointCoordinatesRunFromZeroToOneAcrossThePoint) {
  VertexBuffer vb(1);
  vb.add_window(20.0f, 30.0f, 0.5f, 2.0f, 64, 64);  // square edges between pixel centres
  vb.vertex(0)[pom::records::kVertexWordPointSize] = 8.0f;
  const DrawResult r = run_one_draw(vb.draw(Topology::point_list), full_state(64, 64));
  ASSERT_EQ(r.walk.packets.size(), 1u);
  const Packet& p = r.walk.packets[0];
  const float* f = packet_floats(p);
  const float* pc = f + pom::records::kPrimWordVaryings + 12;
  const float w = f[pom::records::kPrimWordWPlane];
  double smin = 1, smax = 0;
  for (const auto& [x, y] : packet_coverage(p)) {
    const double s = plane_at(pc, x, y) / w;
    const double t = plane_at(pc + 3, x, y) / w;
    EXPECT_GT(s, 0.0);
    EXPECT_LT(s, 1.0);
    EXPECT_GT(t, 0.0);
    EXPECT_LT(t, 1.0);
    smin = std::min(smin, s);
    smax = std::max(smax, s);
  }
  EXPECT_NEAR(smin, 1.0 / 16, 1e-6);  // pixel centres of an 8-pixel point
  EXPECT_NEAR(smax, 15.0 / 16, 1e-6);
}

TEST(PointSetup, GuardBandKeepsPointsJustOutsideTheViewport) {
  VertexBuffer vb(1);
  vb.add_window(-0.6f, 10.5f, 0.5f, 1, 64, 64);  // centre left of the viewport
  vb.vertex(0)[pom::records::kVertexWordPointSize] = 4.0f;
  vb.add(0.0f, 0.0f, 0.5f, -1.0f);  // behind the eye
  const DrawResult r = run_one_draw(vb.draw(Topology::point_list), full_state(64, 64));
  ASSERT_TRUE(r.walk.ok);
  EXPECT_EQ(r.walk.packets.size(), 1u);
  EXPECT_EQ(r.counters.culled_clip, 1u);
  const auto counts = counts_of(r);
  EXPECT_EQ(counts.size(), 4u);  // column 0 of rows 8..11 is inside the framebuffer
}

}  // namespace
