// The clipper against a reference clipper written here in double precision (plain
// Sutherland-Hodgman in homogeneous coordinates): polygon area in normalised device
// coordinates and attribute values at every output vertex, for triangles crossing each
// plane and for random triangles (fixed seeds); plus the exact interpolation rule of
// draw_pipe_clip.c (from the vertex closer to the plane), lines and points.
#include "geometry/clipper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {

using namespace pom::geometry;
namespace rec = pom::records;

struct Vec4d {
  double v[4];
};

// Reference: clip a homogeneous polygon against (a . p >= 0) for the frustum planes of
// zero-to-one depth and the given clip distances (linear in clip space, here given as
// plane vectors), in double.
std::vector<Vec4d> reference_clip(std::vector<Vec4d> poly, const std::vector<Vec4d>& user_planes) {
  std::vector<Vec4d> planes = {{{-1, 0, 0, 1}}, {{1, 0, 0, 1}}, {{0, -1, 0, 1}},
                               {{0, 1, 0, 1}},  {{0, 0, 1, 0}}, {{0, 0, -1, 1}}};
  for (const auto& u : user_planes) planes.push_back(u);
  for (const auto& pl : planes) {
    std::vector<Vec4d> out;
    const size_t n = poly.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec4d& a = poly[i];
      const Vec4d& b = poly[(i + 1) % n];
      auto dot = [&](const Vec4d& p) {
        return pl.v[0] * p.v[0] + pl.v[1] * p.v[1] + pl.v[2] * p.v[2] + pl.v[3] * p.v[3];
      };
      const double da = dot(a), db = dot(b);
      if (da >= 0) out.push_back(a);
      if ((da >= 0) != (db >= 0)) {
        const double t = da / (da - db);
        Vec4d c;
        for (int k = 0; k < 4; ++k) c.v[k] = a.v[k] + t * (b.v[k] - a.v[k]);
        out.push_back(c);
      }
    }
    poly = out;
    if (poly.size() < 3) return {};
  }
  return poly;
}

double ndc_area(const std::vector<Vec4d>& poly) {
  double twice = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec4d& a = poly[i];
    const Vec4d& b = poly[(i + 1) % poly.size()];
    twice += (a.v[0] / a.v[3]) * (b.v[1] / b.v[3]) - (b.v[0] / b.v[3]) * (a.v[1] / a.v[3]);
  }
  return std::fabs(twice) / 2;
}

// Three varying slots: smooth = clip position (linear in clip space, so clipping must
// reproduce it exactly up to rounding), noperspective = ndc x, y (linear in screen space),
// flat = a marker.
rec::VertexLayout test_layout(uint32_t clip_distances) {
  rec::VertexLayout l;
  l.clip_count = clip_distances;
  l.varying_count = 3;
  l.interpolation[0] = rec::kInterpSmooth;
  l.interpolation[1] = rec::kInterpNoPerspective;
  l.interpolation[2] = rec::kInterpFlat;
  return l;
}

struct ClipBench {
  rec::VertexLayout layout;
  ViewportTransform viewport = make_viewport_transform({0, 0, 640, 480, 0, 1}, true);
  ClipTestSettings settings;
  Clipper clipper;
  std::vector<Vec4d> user_planes;
  ClipVertex in[3];
  uint32_t masks[3] = {};

  explicit ClipBench(std::vector<Vec4d> planes = {}) : user_planes(std::move(planes)) {
    layout = test_layout(uint32_t(user_planes.size()));
    settings.clip_distance_count = uint32_t(user_planes.size());
    clipper.configure(layout, viewport, true);
  }
  void load(int i, const Vec4d& p, uint32_t id) {
    std::vector<float> v(layout.stride(), 0.0f);
    for (int k = 0; k < 4; ++k) v[k] = float(p.v[k]);
    for (size_t u = 0; u < user_planes.size(); ++u) {
      double d = 0;
      for (int k = 0; k < 4; ++k) d += user_planes[u].v[k] * double(v[k]);
      v[rec::kVertexWordDistances + u] = float(d);
    }
    float* s = v.data() + layout.varyings_offset();
    for (int k = 0; k < 4; ++k) s[k] = v[k];
    s[4] = v[0] / v[3];
    s[5] = v[1] / v[3];
    s[8] = 42.0f + float(id);
    const TransformedVertex t = transform_vertex(v.data(), layout, viewport, settings);
    masks[i] = t.clipmask;
    clipper.load_vertex(in[i], v.data(), t, id);
  }
};

// `check_noperspective`: lavapipe takes the screen-space t from x (y only when x is equal in
// clip space), which loses precision on nearly vertical screen edges; the random test only
// checks what is well conditioned there.
void check_against_reference(ClipBench& s, const Vec4d tri[3], const char* what,
                             bool check_noperspective = true) {
  SCOPED_TRACE(what);
  for (int i = 0; i < 3; ++i) s.load(i, tri[i], uint32_t(i));
  const uint32_t mask = s.masks[0] | s.masks[1] | s.masks[2];
  const std::vector<Vec4d> ref = reference_clip({tri[0], tri[1], tri[2]}, s.user_planes);
  const ClipVertex* poly[Clipper::kMaxPolygonVertices];
  uint32_t n = 0;
  if (s.masks[0] & s.masks[1] & s.masks[2]) {
    n = 0;  // trivially rejected by the stage before the clipper
  } else if (mask == 0) {
    n = 3;
    for (int i = 0; i < 3; ++i) poly[i] = &s.in[i];
  } else {
    n = s.clipper.clip_triangle(&s.in[0], &s.in[1], &s.in[2], mask, poly);
  }
  const double ref_area = ref.empty() ? 0.0 : ndc_area(ref);
  if (n < 3) {
    EXPECT_NEAR(ref_area, 0.0, 1e-5);
    return;
  }
  const bool all_in_front =
      check_noperspective && tri[0].v[3] > 0 && tri[1].v[3] > 0 && tri[2].v[3] > 0;
  std::vector<Vec4d> got;
  for (uint32_t i = 0; i < n; ++i) {
    Vec4d p;
    for (int k = 0; k < 4; ++k) p.v[k] = poly[i]->clip()[k];
    got.push_back(p);
    // Inside every plane (within rounding).
    const double w = p.v[3];
    const double tol = 1e-4 * std::max(1.0, std::fabs(w));
    EXPECT_LE(p.v[0], w + tol);
    EXPECT_GE(p.v[0], -w - tol);
    EXPECT_LE(p.v[1], w + tol);
    EXPECT_GE(p.v[1], -w - tol);
    EXPECT_GE(p.v[2], -tol);
    EXPECT_LE(p.v[2], w + tol);
    // Smooth attribute = clip position; noperspective = ndc of the vertex.
    const float* a = poly[i]->varyings();
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(a[k], p.v[k], 1e-4 * (1 + std::fabs(p.v[k])));
    // Screen-space interpolation is only meaningful when no edge crosses w = 0.
    if (all_in_front) {
      EXPECT_NEAR(a[4], p.v[0] / p.v[3], 2e-4);
      EXPECT_NEAR(a[5], p.v[1] / p.v[3], 2e-4);
    }
    // Window position of new vertices: unfused viewport transform of the clip position.
    if (poly[i]->id >= Clipper::kFirstNewVertexId) {
      const float* c = poly[i]->clip();
      const float oow = 1.0f / c[3];
      volatile float px = c[0] * oow * s.viewport.scale[0];
      EXPECT_EQ(poly[i]->window()[0], px + s.viewport.translate[0]);
      EXPECT_EQ(poly[i]->window()[3], oow);
    }
  }
  EXPECT_NEAR(ndc_area(got), ref_area, 1e-4 * std::max(1.0, ref_area));
}

TEST(Clipper, TrianglesCrossingEachPlaneMatchTheReference) {
  ClipBench s;
  const Vec4d cases[][3] = {
      {{{-0.5, -0.5, 0.5, 1}}, {{1.8, 0.0, 0.5, 1}}, {{-0.5, 0.6, 0.5, 1}}},   // right
      {{{0.5, -0.5, 0.5, 1}}, {{-1.8, 0.0, 0.5, 1}}, {{0.5, 0.6, 0.5, 1}}},    // left
      {{{-0.5, -0.5, 0.5, 1}}, {{0.5, -0.5, 0.5, 1}}, {{0.0, 2.5, 0.5, 1}}},   // bottom
      {{{-0.5, 0.5, 0.5, 1}}, {{0.5, 0.5, 0.5, 1}}, {{0.0, -2.5, 0.5, 1}}},    // top
      {{{-0.5, -0.5, 0.5, 1}}, {{0.5, -0.5, -0.7, 1}}, {{0.0, 0.5, 0.5, 1}}},  // near
      {{{-0.5, -0.5, 0.5, 1}}, {{0.5, -0.5, 1.9, 1}}, {{0.0, 0.5, 0.5, 1}}},   // far
      {{{-3, -3, 0.5, 1}}, {{3, -3, 0.5, 1}}, {{0, 3, 0.5, 1}}},               // four planes
      {{{-0.5, -0.5, 0.5, 2}}, {{0.5, -0.2, 0.3, -1}}, {{0.1, 0.5, 0.5, 1}}},  // w crosses 0
  };
  const char* names[] = {"right", "left", "bottom", "top", "near", "far", "four", "w<0"};
  for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); ++i)
    check_against_reference(s, cases[i], names[i]);
}

TEST(Clipper, ClipDistancesClipLikePlanes) {
  ClipBench s(std::vector<Vec4d>{{{1, 0.5, 0, 0.2}}, {{-0.3, 1, 0, 0.5}}});
  const Vec4d tri[3] = {{{-0.9, -0.9, 0.5, 1}}, {{0.9, -0.8, 0.4, 1}}, {{0.0, 0.9, 0.6, 1}}};
  check_against_reference(s, tri, "two distances");
}

TEST(Clipper, RandomTrianglesMatchTheReference) {
  int clipped = 0;
  for (uint32_t seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> c(-2.5, 2.5), w(-0.5, 3.0);
    ClipBench s(std::vector<Vec4d>{{{0.4, -0.2, 0.1, 0.3}}});
    for (int trial = 0; trial < 400; ++trial) {
      Vec4d tri[3];
      for (auto& v : tri) {
        const double ww = w(rng);
        v = {{c(rng), c(rng), std::fabs(c(rng)) * 0.6, ww}};
      }
      check_against_reference(s, tri, "random", false);
      for (const auto& v : tri) clipped += v.v[3] < 0 || std::fabs(v.v[0]) > v.v[3];
    }
  }
  EXPECT_GT(clipped, 1000);
}

TEST(Clipper, TrianglesBehindTheEyeVanish) {
  ClipBench s;
  const Vec4d tri[3] = {{{0.1, 0.1, -0.5, -1}}, {{0.3, -0.2, -0.5, -1}}, {{-0.2, 0.1, -0.4, -2}}};
  for (int i = 0; i < 3; ++i) s.load(i, tri[i], uint32_t(i));
  const uint32_t mask = s.masks[0] | s.masks[1] | s.masks[2];
  ASSERT_NE(mask, 0u);
  const ClipVertex* poly[Clipper::kMaxPolygonVertices];
  const bool trivially_rejected = (s.masks[0] & s.masks[1] & s.masks[2]) != 0;
  EXPECT_TRUE(trivially_rejected ||
              s.clipper.clip_triangle(&s.in[0], &s.in[1], &s.in[2], mask, poly) == 0);
}

TEST(Clipper, NaNDistanceDiscardsTheTriangle) {
  ClipBench s;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Vec4d tri[3] = {{{0.1, 0.1, 0.5, 1}}, {{3, 0.1, 0.5, 1}}, {{0.1, nan, 0.5, 1}}};
  for (int i = 0; i < 3; ++i) s.load(i, tri[i], uint32_t(i));
  const ClipVertex* poly[Clipper::kMaxPolygonVertices];
  EXPECT_EQ(s.clipper.clip_triangle(&s.in[0], &s.in[1], &s.in[2],
                                    s.masks[0] | s.masks[1] | s.masks[2], poly),
            0u);
}

// draw_pipe_clip.c interpolates from the end closer to the plane; check bit for bit.
TEST(Clipper, IntersectionIsInterpolatedFromTheVertexCloserToThePlane) {
  for (double far_x : {1.05, 9.0}) {
    ClipBench s;
    const Vec4d tri[3] = {{{0.2, 0.1, 0.5, 1}}, {{far_x, 0.3, 0.5, 1}}, {{0.2, 0.7, 0.5, 1}}};
    for (int i = 0; i < 3; ++i) s.load(i, tri[i], uint32_t(i));
    const ClipVertex* poly[Clipper::kMaxPolygonVertices];
    const uint32_t n = s.clipper.clip_triangle(&s.in[0], &s.in[1], &s.in[2], kClipRight, poly);
    ASSERT_EQ(n, 4u);
    // Going out on edge v0 -> v1 (v0 inside): the new vertex is poly[1].
    const float dp_prev = -s.in[0].clip()[0] + s.in[0].clip()[3];
    const float dp = -s.in[1].clip()[0] + s.in[1].clip()[3];
    const float denom = dp - dp_prev;
    const ClipVertex& in = s.in[0];
    const ClipVertex& out = s.in[1];
    float expect_y;
    if (-dp < dp_prev) {  // outside end closer: base = outside vertex
      const float t = dp / denom;
      expect_y = out.clip()[1] + t * (in.clip()[1] - out.clip()[1]);
    } else {
      const float t = -dp_prev / denom;
      expect_y = in.clip()[1] + t * (out.clip()[1] - in.clip()[1]);
    }
    EXPECT_EQ(poly[1]->clip()[1], expect_y) << far_x;
  }
}

TEST(Clipper, LinesAreClippedByParameter) {
  ClipBench s;
  s.load(0, {{-3, 0, 0.5, 1}}, 0);
  s.load(1, {{0.5, 0.25, 0.5, 1}}, 1);
  const ClipVertex* ends[2];
  ASSERT_TRUE(s.clipper.clip_line(&s.in[0], s.masks[0], &s.in[1], s.masks[1], ends));
  EXPECT_NEAR(ends[0]->clip()[0], -1.0, 1e-6);
  EXPECT_NEAR(ends[0]->clip()[1], 0.25 * (2.0 / 3.5), 1e-6);
  EXPECT_EQ(ends[1], &s.in[1]);  // unclipped end untouched
  // Entirely outside on opposite sides of two planes -> nothing.
  s.load(0, {{-3, 0.9, 0.5, 1}}, 0);
  s.load(1, {{0.9, 3, 0.5, 1}}, 1);
  EXPECT_FALSE(s.clipper.clip_line(&s.in[0], s.masks[0], &s.in[1], s.masks[1], ends));
}

TEST(Clipper, PointsUseTheGuardBandForXYOnly) {
  const float inside[4] = {0, 0, 0.5f, 1};
  const float right[4] = {5, 0, 0.5f, 1};
  const float behind[4] = {5, 0, 0.5f, -1};
  EXPECT_TRUE(Clipper::point_survives(inside, 0));
  EXPECT_TRUE(Clipper::point_survives(right, kClipRight));
  EXPECT_FALSE(Clipper::point_survives(behind, kClipRight | kClipLeft));
  EXPECT_FALSE(Clipper::point_survives(inside, kClipNear));
  EXPECT_FALSE(Clipper::point_survives(inside, 1u << kClipFirstUserBit));
}

}  // namespace
