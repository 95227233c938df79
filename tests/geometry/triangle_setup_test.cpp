// Triangle setup: snapping, coverage against a brute-force reference that evaluates an
// independently written point-in-triangle test with a geometric top-left rule at every
// pixel centre, watertightness of shared edges, facing and culling against the Vulkan
// area formula, bounding boxes, plane equations against the formulas of
// LAVAPIPE-EXACTNESS.md (bit for bit), depth bias and the draw region.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "geometry/fixed_point.h"
#include "geometry/primitive_setup.h"
#include "test_support.h"

namespace {

using namespace pom::geometry;
using namespace pom::test;

int32_t ref_snap(float window) {
  const float shifted = window - 0.5f;
  return static_cast<int32_t>(std::nearbyint(double(shifted * 256.0f)));
}

struct Pt {
  int64_t x, y;
};

int64_t orient(Pt a, Pt b, Pt p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); }

// Independent coverage reference on snapped coordinates (pixel centre of pixel (px, py)
// is (256 px, 256 py) after the half-pixel shift): strictly inside, or on a top edge
// (horizontal, interior below, y down) or a left edge (interior to its right).
bool ref_inside(const Pt v[3], int32_t px, int32_t py) {
  const Pt p{int64_t(px) * 256, int64_t(py) * 256};
  for (int i = 0; i < 3; ++i) {
    const Pt a = v[i], b = v[(i + 1) % 3], c = v[(i + 2) % 3];
    const int64_t side = orient(a, b, c);
    if (side == 0) return false;
    const int64_t o = orient(a, b, p);
    const int64_t s = side > 0 ? o : -o;
    if (s > 0) continue;
    if (s < 0) return false;
    bool top_left;
    if (a.y == b.y) {
      top_left = c.y > a.y;  // interior below a horizontal edge: top edge
    } else {
      const Pt right{a.x + 1, a.y};
      const int64_t r = orient(a, b, right);
      top_left = (r > 0) == (side > 0);  // interior to the right: left edge
    }
    if (!top_left) return false;
  }
  return true;
}

struct Scene {
  uint32_t width, height;
  VertexBuffer vb{1};
  std::vector<uint32_t> indices;
};

std::map<std::pair<int32_t, int32_t>, int> coverage_counts(const DrawResult& r) {
  std::map<std::pair<int32_t, int32_t>, int> counts;
  for (const Packet& p : r.walk.packets)
    for (const auto& px : packet_coverage(p)) ++counts[px];
  return counts;
}

DrawResult draw_triangles(const VertexBuffer& vb, uint32_t w, uint32_t h,
                          CullMode cull = CullMode::none,
                          FrontFace ff = FrontFace::counter_clockwise, uint32_t rasterizers = 3) {
  RasterState s = full_state(w, h);
  s.cull_mode = cull;
  s.front_face = ff;
  return run_one_draw(vb.draw(Topology::triangle_list), s, rasterizers);
}

TEST(TriangleSetup, SnappingRoundsHalfwayCasesToEven) {
  // (x - 0.5) * 256 = 2.5 and 3.5 exactly.
  EXPECT_EQ(snap_triangle_coord(0.5f + 2.5f / 256, 0.5f), 2);
  EXPECT_EQ(snap_triangle_coord(0.5f + 3.5f / 256, 0.5f), 4);
  EXPECT_EQ(snap_triangle_coord(0.5f - 2.5f / 256, 0.5f), -2);
  EXPECT_EQ(snap_triangle_coord(std::nanf(""), 0.5f), INT32_MIN);
  // Lines and points round half away from zero.
  EXPECT_EQ(snap_line_coord(2.5f / 256), 3);
  EXPECT_EQ(snap_line_coord(-2.5f / 256), -3);
}

TEST(TriangleSetup, CoverageMatchesBruteForceReference) {
  int checked = 0;
  uint64_t covered = 0;
  for (uint32_t seed : {11u, 12u, 13u, 14u}) {
    std::mt19937 rng(seed);
    const uint32_t w = 97, h = 61;  // not multiples of any block size
    std::uniform_real_distribution<float> cx(0.0f, float(w)), cy(0.0f, float(h));
    std::uniform_real_distribution<float> small(-3.0f, 3.0f);
    for (int trial = 0; trial < 150; ++trial) {
      VertexBuffer vb(1);
      const bool tiny = trial % 3 == 0;
      const float ox = cx(rng), oy = cy(rng);
      for (int k = 0; k < 3; ++k) {
        const float x = tiny ? ox + small(rng) : cx(rng);
        const float y = tiny ? oy + small(rng) : cy(rng);
        vb.add_window(x, y, 0.5f, 1.0f, w, h);
      }
      const DrawResult r = draw_triangles(vb, w, h);
      ASSERT_TRUE(r.status.ok());
      ASSERT_TRUE(r.walk.ok) << r.walk.error;
      // Reference, over the whole framebuffer (a wholly visible triangle: no clipping).
      const auto vp = make_viewport_transform({0, 0, float(w), float(h), 0, 1}, true);
      Pt v[3];
      bool clipped = false;
      for (int k = 0; k < 3; ++k) {
        const TransformedVertex t = transform_vertex(vb.vertex(k), vb.layout, vp, {});
        clipped |= t.clipmask != 0;
        v[k] = {ref_snap(t.window[0]), ref_snap(t.window[1])};
      }
      if (clipped) continue;  // clipped triangles are checked elsewhere
      const auto counts = coverage_counts(r);
      for (int32_t py = 0; py < int32_t(h); ++py)
        for (int32_t px = 0; px < int32_t(w); ++px) {
          const bool expect = ref_inside(v, px, py);
          const auto it = counts.find({px, py});
          const int got = it == counts.end() ? 0 : it->second;
          ASSERT_EQ(got, expect ? 1 : 0)
              << "pixel " << px << "," << py << " seed " << seed << " trial " << trial;
          covered += got;
        }
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
  EXPECT_GT(covered, 100000u);
}

TEST(TriangleSetup, SharedEdgesAreWatertight) {
  std::mt19937 rng(21);
  const uint32_t w = 70, h = 45;
  std::uniform_real_distribution<float> cx(1.0f, float(w) - 1), cy(1.0f, float(h) - 1);
  for (int trial = 0; trial < 200; ++trial) {
    // A fan of 5 triangles around a centre: every interior pixel exactly once.
    VertexBuffer vb(1);
    const float mx = cx(rng), my = cy(rng);
    std::vector<std::pair<float, float>> ring;
    for (int k = 0; k < 5; ++k) {
      const float a = float(k) * 2 * 3.14159265f / 5 + float(rng() % 100) * 0.002f;
      const float rad = 8 + float(rng() % 150) * 0.1f;
      ring.push_back({mx + rad * std::cos(a), my + rad * std::sin(a)});
    }
    for (int k = 0; k < 5; ++k) {
      vb.add_window(mx, my, 0.5f, 1, w, h);
      vb.add_window(ring[k].first, ring[k].second, 0.5f, 1, w, h);
      vb.add_window(ring[(k + 1) % 5].first, ring[(k + 1) % 5].second, 0.5f, 1, w, h);
    }
    const DrawResult r = draw_triangles(vb, w, h);
    ASSERT_TRUE(r.walk.ok);
    for (const auto& [pixel, count] : coverage_counts(r))
      ASSERT_EQ(count, 1) << "pixel covered twice: " << pixel.first << "," << pixel.second;
  }
}

TEST(TriangleSetup, FacingAndCullingMatchTheVulkanAreaFormula) {
  std::mt19937 rng(31);
  const uint32_t w = 64, h = 64;
  std::uniform_real_distribution<float> c(2.0f, 62.0f);
  const CullMode modes[] = {CullMode::none, CullMode::front, CullMode::back,
                            CullMode::front_and_back};
  for (int trial = 0; trial < 300; ++trial) {
    VertexBuffer vb(1);
    float wx[3], wy[3];
    for (int k = 0; k < 3; ++k) {
      wx[k] = c(rng);
      wy[k] = c(rng);
      if (trial % 10 == 0 && k == 2) {  // some degenerate (collinear) ones
        wx[2] = wx[0];
        wy[2] = wy[0];
      }
      vb.add_window(wx[k], wy[k], 0.5f, 1, w, h);
    }
    const auto vp = make_viewport_transform({0, 0, float(w), float(h), 0, 1}, true);
    double xs[3], ys[3];
    for (int k = 0; k < 3; ++k) {
      const TransformedVertex t = transform_vertex(vb.vertex(k), vb.layout, vp, {});
      xs[k] = ref_snap(t.window[0]);
      ys[k] = ref_snap(t.window[1]);
    }
    // Vulkan: a = -1/2 sum(x_i y_{i+1} - x_{i+1} y_i); counter-clockwise when a > 0.
    double a = 0;
    for (int k = 0; k < 3; ++k) a += xs[k] * ys[(k + 1) % 3] - xs[(k + 1) % 3] * ys[k];
    a *= -0.5;
    for (FrontFace ff : {FrontFace::counter_clockwise, FrontFace::clockwise}) {
      for (CullMode mode : modes) {
        const DrawResult r = draw_triangles(vb, w, h, mode, ff);
        ASSERT_TRUE(r.walk.ok);
        const bool front = ff == FrontFace::counter_clockwise ? a > 0 : a < 0;
        bool drawn = a != 0;
        if (mode == CullMode::front && front) drawn = false;
        if (mode == CullMode::back && !front) drawn = false;
        if (mode == CullMode::front_and_back) drawn = false;
        ASSERT_EQ(!r.walk.packets.empty(), drawn) << "trial " << trial;
        if (drawn) {
          EXPECT_EQ(r.walk.packets[0].front, front);
        }
        if (a == 0) {
          EXPECT_EQ(r.counters.culled_zero_area, 1u);
        }
      }
    }
  }
}

TEST(TriangleSetup, BoundingBoxFollowsLlvmpipeRounding) {
  int checked = 0;
  std::mt19937 rng(41);
  const uint32_t w = 90, h = 50;
  std::uniform_real_distribution<float> cx(0.0f, float(w)), cy(0.0f, float(h));
  for (int trial = 0; trial < 300; ++trial) {
    VertexBuffer vb(1);
    for (int k = 0; k < 3; ++k)
      vb.add_window(cx(rng) * 0.5f + 10, cy(rng) * 0.5f + 5, 0.5f, 1, w, h);
    const DrawResult r = draw_triangles(vb, w, h);
    if (r.walk.packets.size() != 1) continue;
    const Packet& p = r.walk.packets[0];
    const auto vp = make_viewport_transform({0, 0, float(w), float(h), 0, 1}, true);
    int64_t minx = INT64_MAX, maxx = INT64_MIN, miny = INT64_MAX, maxy = INT64_MIN;
    for (int k = 0; k < 3; ++k) {
      const TransformedVertex t = transform_vertex(vb.vertex(k), vb.layout, vp, {});
      minx = std::min<int64_t>(minx, ref_snap(t.window[0]));
      maxx = std::max<int64_t>(maxx, ref_snap(t.window[0]));
      miny = std::min<int64_t>(miny, ref_snap(t.window[1]));
      maxy = std::max<int64_t>(maxy, ref_snap(t.window[1]));
    }
    EXPECT_EQ(p.box.x0, int32_t(std::floor(minx / 256.0)));
    EXPECT_EQ(p.box.x1, int32_t(std::ceil(maxx / 256.0)) - 1);
    EXPECT_EQ(p.box.y0, int32_t(std::floor(miny / 256.0)));
    EXPECT_EQ(p.box.y1, int32_t(std::ceil(maxy / 256.0)) - 1);
    ++checked;
  }
  EXPECT_GT(checked, 250);
}

// Reference plane equations, transcribed from LAVAPIPE-EXACTNESS.md "Interpolation".
struct RefPlane {
  float a0, dadx, dady;
};
RefPlane ref_plane(const float* p0, const float* p1, const float* p2, float a0v, float a1v,
                   float a2v) {
  const float dx01 = p0[0] - p1[0], dy01 = p0[1] - p1[1];
  const float dx20 = p2[0] - p0[0], dy20 = p2[1] - p0[1];
  const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
  const float da01 = a0v - a1v, da20 = a2v - a0v;
  RefPlane r;
  r.dadx = da01 * (dy20 * ooa) - da20 * (dy01 * ooa);
  r.dady = da20 * (dx01 * ooa) - da01 * (dx20 * ooa);
  r.a0 = a0v - (r.dadx * (p0[0] - 0.5f) + r.dady * (p0[1] - 0.5f));
  return r;
}

TEST(TriangleSetup, PlaneEquationsAreBitExactToTheLavapipeFormulas) {
  std::mt19937 rng(51);
  const uint32_t w = 128, h = 96;
  std::uniform_real_distribution<float> cx(2.0f, float(w) - 2), cy(2.0f, float(h) - 2),
      u(0.1f, 2.0f);
  int checked = 0, reordered = 0;
  for (int trial = 0; trial < 400; ++trial) {
    VertexBuffer vb(3);
    vb.layout.interpolation[1] = pom::records::kInterpNoPerspective;
    vb.layout.interpolation[2] = pom::records::kInterpFlat;
    for (int k = 0; k < 3; ++k) {
      const float cw = u(rng);
      vb.add_window(cx(rng), cy(rng), u(rng) * 0.4f, cw, w, h);
      for (uint32_t s = 0; s < 3; ++s)
        for (int c = 0; c < 4; ++c) vb.varying(k, s)[c] = u(rng) * float(c + 1) - 1.0f;
    }
    const DrawResult r = draw_triangles(vb, w, h);
    if (r.walk.packets.empty()) continue;
    const Packet& p = r.walk.packets[0];
    const auto vp = make_viewport_transform({0, 0, float(w), float(h), 0, 1}, true);
    TransformedVertex t[3];
    for (int k = 0; k < 3; ++k) t[k] = transform_vertex(vb.vertex(k), vb.layout, vp, {});
    // CW triangles are set up as (v0, v2, v1).
    const double area2 =
        double(t[1].window[0] - t[0].window[0]) * (t[2].window[1] - t[0].window[1]) -
        double(t[1].window[1] - t[0].window[1]) * (t[2].window[0] - t[0].window[0]);
    int order[3] = {0, 1, 2};
    const int32_t sx[3] = {ref_snap(t[0].window[0]), ref_snap(t[1].window[0]),
                           ref_snap(t[2].window[0])};
    const int32_t sy[3] = {ref_snap(t[0].window[1]), ref_snap(t[1].window[1]),
                           ref_snap(t[2].window[1])};
    const int64_t fixed_area =
        int64_t(sx[0] - sx[1]) * (sy[2] - sy[0]) - int64_t(sx[2] - sx[0]) * (sy[0] - sy[1]);
    (void)area2;
    if (fixed_area < 0) {
      order[1] = 2;
      order[2] = 1;
      ++reordered;
    }
    const float* q0 = t[order[0]].window;
    const float* q1 = t[order[1]].window;
    const float* q2 = t[order[2]].window;
    const float* f = packet_floats(p);
    auto expect_plane = [&](const float* got, const RefPlane& want, const char* what) {
      EXPECT_EQ(got[0], want.a0) << what;
      EXPECT_EQ(got[1], want.dadx) << what;
      EXPECT_EQ(got[2], want.dady) << what;
    };
    expect_plane(f + pom::records::kPrimWordZPlane, ref_plane(q0, q1, q2, q0[2], q1[2], q2[2]),
                 "z");
    expect_plane(f + pom::records::kPrimWordWPlane, ref_plane(q0, q1, q2, q0[3], q1[3], q2[3]),
                 "w");
    for (int c = 0; c < 4; ++c) {
      const float* slot0 = f + pom::records::kPrimWordVaryings;
      const float a0 = vb.varying(order[0], 0)[c] * q0[3];
      const float a1 = vb.varying(order[1], 0)[c] * q1[3];
      const float a2 = vb.varying(order[2], 0)[c] * q2[3];
      const RefPlane smooth = ref_plane(q0, q1, q2, a0, a1, a2);
      const float got_s[3] = {slot0[c], slot0[4 + c], slot0[8 + c]};
      expect_plane(got_s, smooth, "smooth");
      const float* slot1 = slot0 + 12;
      const RefPlane linear = ref_plane(q0, q1, q2, vb.varying(order[0], 1)[c],
                                        vb.varying(order[1], 1)[c], vb.varying(order[2], 1)[c]);
      const float got_l[3] = {slot1[c], slot1[4 + c], slot1[8 + c]};
      expect_plane(got_l, linear, "noperspective");
      const float* slot2 = slot1 + 12;
      EXPECT_EQ(slot2[c], vb.varying(0, 2)[c]) << "flat comes from the first vertex";
      EXPECT_EQ(slot2[4 + c], 0.0f);
      EXPECT_EQ(slot2[8 + c], 0.0f);
    }
    // Sanity: the z plane reproduces each vertex's z at its (unsnapped) position.
    for (int k = 0; k < 3; ++k) {
      const float* z = f + pom::records::kPrimWordZPlane;
      const double at = z[0] + z[1] * (t[k].window[0] - 0.5) + z[2] * (t[k].window[1] - 0.5);
      EXPECT_NEAR(at, t[k].window[2], 1e-3);
    }
    ++checked;
  }
  EXPECT_GT(checked, 300);
  EXPECT_GT(reordered, 50);
}

TEST(TriangleSetup, DepthBiasForUnormAndFloatDepth) {
  SetupContext ctx;
  RasterState s;
  s.depth_bias_enable = true;
  s.depth_bias_constant = 3.0f;
  s.depth_bias_slope = 2.0f;
  s.depth_bias_clamp = 0.0f;
  s.depth_format = DepthFormat::unorm24;
  set_depth_bias(ctx, s);
  EXPECT_EQ(ctx.bias_units, float(3.0 * (1.0 / ((1 << 24) - 1)) * 2));
  // z = 0.25 + 0.01 x + 0.002 y: dxyz = position deltas (x, y, z).
  const float d01[3] = {-4.0f, 0.0f, -0.04f};  // v0 - v1
  const float d20[3] = {0.0f, 5.0f, 0.01f};    // v2 - v0
  const float ooa = 1.0f / (d01[0] * d20[1] - d01[1] * d20[0]);
  const float off = triangle_depth_offset(ctx, d01, d20, ooa, 0.25f, 0.29f, 0.26f);
  EXPECT_NEAR(off, ctx.bias_units + 0.01f * 2.0f, 1e-7);

  s.depth_format = DepthFormat::unorm16;
  set_depth_bias(ctx, s);
  EXPECT_EQ(ctx.bias_units, float(3.0 * (1.0 / 65535) * 2));

  s.depth_format = DepthFormat::float32;
  set_depth_bias(ctx, s);
  EXPECT_EQ(ctx.bias_units, 3.0f);
  // max |z| = 0.29 has exponent -2: bias = 3 * 2^(-2 - 23).
  const float offf = triangle_depth_offset(ctx, d01, d20, ooa, 0.25f, 0.29f, 0.26f);
  EXPECT_FLOAT_EQ(offf, 3.0f * std::ldexp(1.0f, -25) + 0.02f);

  s.depth_bias_clamp = 0.001f;  // positive clamp: min
  set_depth_bias(ctx, s);
  EXPECT_EQ(triangle_depth_offset(ctx, d01, d20, ooa, 0.25f, 0.29f, 0.26f), 0.001f);
  s.depth_bias_constant = -3.0f;
  s.depth_bias_slope = -1.0f;
  s.depth_bias_clamp = -0.001f;  // negative clamp: max
  set_depth_bias(ctx, s);
  EXPECT_EQ(triangle_depth_offset(ctx, d01, d20, ooa, 0.25f, 0.29f, 0.26f), -0.001f);
  s.depth_bias_enable = false;
  set_depth_bias(ctx, s);
  EXPECT_FALSE(ctx.depth_bias);
}

TEST(TriangleSetup, DrawRegionIsScissorFramebufferAndViewportRectangle) {
  RasterState s = full_state(100, 80);
  ViewportTransform vp = make_viewport_transform(s.viewport, true);
  PixelRect r = compute_draw_region(s, vp);
  EXPECT_EQ(r.x0, 0);
  EXPECT_EQ(r.y0, 0);
  EXPECT_EQ(r.x1, 99);
  EXPECT_EQ(r.y1, 79);
  s.scissor_x = 10;
  s.scissor_y = 5;
  s.scissor_width = 30;
  s.scissor_height = 200;
  r = compute_draw_region(s, vp);
  EXPECT_EQ(r.x0, 10);
  EXPECT_EQ(r.x1, 39);
  EXPECT_EQ(r.y0, 5);
  EXPECT_EQ(r.y1, 79);
  // A viewport smaller than the framebuffer limits the region (lp_setup "vpwh").
  s = full_state(100, 80);
  s.viewport = {20.25f, 10.0f, 50.0f, 30.5f, 0, 1};
  vp = make_viewport_transform(s.viewport, true);
  r = compute_draw_region(s, vp);
  EXPECT_EQ(r.x0, 20);
  EXPECT_EQ(r.x1, 69);
  EXPECT_EQ(r.y0, 10);
  EXPECT_EQ(r.y1, 39);
  // Disjoint scissor: empty region, nothing drawn.
  s = full_state(100, 80);
  s.scissor_x = 200;
  s.scissor_width = 10;
  vp = make_viewport_transform(s.viewport, true);
  EXPECT_TRUE(compute_draw_region(s, vp).empty());
}

}  // namespace
