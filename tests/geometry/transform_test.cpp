// Per-vertex clip test and viewport transform: the clip-mask bits (unordered comparisons,
// clip distances) and the fused viewport multiply-add lavapipe's JIT code performs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "geometry/vertex_transform.h"

namespace {

using namespace pom::geometry;
namespace rec = pom::records;

rec::VertexLayout layout_with(uint32_t clip) {
  rec::VertexLayout l;
  l.clip_count = clip;
  return l;
}

uint32_t mask_of(float x, float y, float z, float w, const ClipTestSettings& s = {}) {
  float v[16] = {x, y, z, w, 1};
  ViewportTransform vp = make_viewport_transform({0, 0, 100, 100, 0, 1}, true);
  return transform_vertex(v, layout_with(s.clip_distance_count), vp, s).clipmask;
}

TEST(ClipMask, EachFrustumPlaneHasItsBit) {
  EXPECT_EQ(mask_of(0, 0, 0.5f, 1), 0u);
  EXPECT_EQ(mask_of(2, 0, 0.5f, 1), kClipRight);
  EXPECT_EQ(mask_of(-2, 0, 0.5f, 1), kClipLeft);
  EXPECT_EQ(mask_of(0, 2, 0.5f, 1), kClipBottom);
  EXPECT_EQ(mask_of(0, -2, 0.5f, 1), kClipTop);
  EXPECT_EQ(mask_of(0, 0, -0.5f, 1), kClipNear);  // z < 0 with zero-to-one depth
  EXPECT_EQ(mask_of(0, 0, 2, 1), kClipFar);
  // Points on the planes are inside.
  EXPECT_EQ(mask_of(1, -1, 0, 1), 0u);
  EXPECT_EQ(mask_of(-1, 1, 1, 1), 0u);
}

TEST(ClipMask, MinusOneToOneDepthMovesTheNearPlane) {
  ClipTestSettings s;
  s.depth_zero_to_one = false;
  EXPECT_EQ(mask_of(0, 0, -0.5f, 1, s), 0u);
  EXPECT_EQ(mask_of(0, 0, -1.5f, 1, s), kClipNear);
}

TEST(ClipMask, DepthClipDisabledIgnoresZ) {
  ClipTestSettings s;
  s.clip_z = false;
  EXPECT_EQ(mask_of(0, 0, -5, 1, s), 0u);
  EXPECT_EQ(mask_of(0, 0, 5, 1, s), 0u);
}

TEST(ClipMask, NaNIsOutsideEveryPlane) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(mask_of(nan, 0, 0.5f, 1) & (kClipRight | kClipLeft), kClipRight | kClipLeft);
  EXPECT_EQ(mask_of(0, 0, 0.5f, nan), kClipFrustumMask & ~kClipNear);  // 0 > z is ordered-false
}

TEST(ClipMask, ClipDistancesNegativeOrNotFiniteAreOutside) {
  ClipTestSettings s;
  s.clip_distance_count = 3;
  float v[16] = {0, 0, 0.5f, 1, 1, 1.0f, -0.25f, std::numeric_limits<float>::infinity()};
  ViewportTransform vp = make_viewport_transform({0, 0, 100, 100, 0, 1}, true);
  const uint32_t m = transform_vertex(v, layout_with(3), vp, s).clipmask;
  EXPECT_EQ(m, (1u << (kClipFirstUserBit + 1)) | (1u << (kClipFirstUserBit + 2)));
  v[5] = 0.0f;  // zero distance is inside
  v[6] = 0.0f;
  v[7] = 0.0f;
  EXPECT_EQ(transform_vertex(v, layout_with(3), vp, s).clipmask, 0u);
}

TEST(ViewportTransform, MatchesLavapipesStateSetup) {
  const ViewportTransform t = make_viewport_transform({10, 20, 300, -200, 0.25f, 0.75f}, true);
  EXPECT_EQ(t.scale[0], 150.0f);
  EXPECT_EQ(t.translate[0], 160.0f);
  EXPECT_EQ(t.scale[1], -100.0f);
  EXPECT_EQ(t.translate[1], -80.0f);
  EXPECT_EQ(t.scale[2], 0.5f);
  EXPECT_EQ(t.translate[2], 0.25f);
  const ViewportTransform g = make_viewport_transform({0, 0, 2, 2, 0.25f, 0.75f}, false);
  EXPECT_EQ(g.scale[2], 0.25f);
  EXPECT_EQ(g.translate[2], 0.5f);
}

// The window position is fma(clip * (1/w), scale, translate) rounded once: find inputs
// where that differs from the unfused expression and check which one we produce.
TEST(ViewportTransform, WindowPositionUsesAFusedMultiplyAdd) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(-1.0f, 1.0f);
  const ViewportTransform vp = make_viewport_transform({0, 0, 1920, 1080, 0, 1}, true);
  int differing = 0;
  for (int i = 0; i < 20000; ++i) {
    const float w = 0.5f + std::fabs(coord(rng)) * 3;
    float v[8] = {coord(rng) * w, coord(rng) * w, std::fabs(coord(rng)) * w, w, 1};
    const TransformedVertex t = transform_vertex(v, rec::VertexLayout{}, vp, {});
    const float oow = 1.0f / w;
    const float fused = std::fma(v[0] * oow, vp.scale[0], vp.translate[0]);
    volatile float product = v[0] * oow * vp.scale[0];
    const float unfused = product + vp.translate[0];
    ASSERT_EQ(t.window[0], fused);
    ASSERT_EQ(t.window[1], std::fma(v[1] * oow, vp.scale[1], vp.translate[1]));
    ASSERT_EQ(t.window[2], std::fma(v[2] * oow, vp.scale[2], vp.translate[2]));
    ASSERT_EQ(t.window[3], oow);
    differing += fused != unfused;
  }
  EXPECT_GT(differing, 0) << "the test never saw fused and unfused disagree";
}

}  // namespace
