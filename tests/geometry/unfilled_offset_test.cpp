// The draw module's polygon offset for unfilled triangles (geometry/unfilled_offset.h):
// the offset of a sloped triangle from its plane for UNORM and float depth, the clamp,
// the zero-area triangles LINE mode still draws (infinite or NaN slope: the clamp, or a
// NaN, is the offset), the [0, 1] clamp of the offset z; and through the geometry stage,
// that lines and points of an unfilled triangle carry its offset in their z planes while
// their depth-offset word stays 0.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geometry/unfilled_offset.h"
#include "test_support.h"

namespace {

using namespace pom::geometry;
using namespace pom::test;
namespace rec = pom::records;

SetupContext bias_context(DepthFormat format, float constant, float slope, float clamp) {
  RasterState s;
  s.depth_bias_enable = true;
  s.depth_bias_constant = constant;
  s.depth_bias_slope = slope;
  s.depth_bias_clamp = clamp;
  s.depth_format = format;
  SetupContext ctx;
  set_depth_bias(ctx, s);
  return ctx;
}

// The cull stage's determinant: (w0 - w2) x (w1 - w2), z component.
float determinant(const float* w0, const float* w1, const float* w2) {
  return (w0[0] - w2[0]) * (w1[1] - w2[1]) - (w0[1] - w2[1]) * (w1[0] - w2[0]);
}

// z = 0.3 + 0.0125 (x - 8) - 0.005 (y - 8) in window space: dz/dx dominates.
const float kW0[4] = {8, 8, 0.3f, 1};
const float kW1[4] = {24, 8, 0.5f, 1};
const float kW2[4] = {16, 24, 0.32f, 1};

TEST(UnfilledOffset, SlopeAndUnitsForUnormAndFloatDepth) {
  const float det = determinant(kW0, kW1, kW2);
  ASSERT_NE(det, 0.0f);
  SetupContext ctx = bias_context(DepthFormat::unorm24, 4.0f, 2.0f, 0.0f);
  const double units24 = 4.0 * 2.0 / ((1 << 24) - 1);
  EXPECT_NEAR(unfilled_triangle_depth_offset(ctx, kW0, kW1, kW2, det), units24 + 0.0125 * 2, 1e-7);
  ctx = bias_context(DepthFormat::unorm16, 4.0f, 0.0f, 0.0f);
  EXPECT_NEAR(unfilled_triangle_depth_offset(ctx, kW0, kW1, kW2, det), 4.0 * 2.0 / 65535, 1e-9);
  // Float depth: units of 2^(exponent(max |z| = 0.5) - 23) = 2^-24.
  ctx = bias_context(DepthFormat::float32, 4.0f, -1.0f, 0.0f);
  EXPECT_NEAR(unfilled_triangle_depth_offset(ctx, kW0, kW1, kW2, det), 4.0 * std::ldexp(1.0, -24) - 0.0125, 1e-8);
  // The winding does not change the offset (|dz/dx|, |dz/dy|).
  ctx = bias_context(DepthFormat::unorm24, 4.0f, 2.0f, 0.0f);
  EXPECT_EQ(unfilled_triangle_depth_offset(ctx, kW0, kW2, kW1, determinant(kW0, kW2, kW1)),
            unfilled_triangle_depth_offset(ctx, kW0, kW1, kW2, det));
}

TEST(UnfilledOffset, ClampTakesTheSideOfItsSign) {
  const float det = determinant(kW0, kW1, kW2);
  SetupContext ctx = bias_context(DepthFormat::unorm24, 4.0f, 2.0f, 0.001f);
  EXPECT_EQ(unfilled_triangle_depth_offset(ctx, kW0, kW1, kW2, det), 0.001f);
  ctx = bias_context(DepthFormat::unorm24, -4.0f, -2.0f, -0.001f);
  EXPECT_EQ(unfilled_triangle_depth_offset(ctx, kW0, kW1, kW2, det), -0.001f);
  ctx = bias_context(DepthFormat::unorm24, -4.0f, -2.0f, 0.001f);  // a clamp on the other side: no effect
  EXPECT_LT(unfilled_triangle_depth_offset(ctx, kW0, kW1, kW2, det), -0.02f);
}

// Zero area (det 0): 1/det is infinite, the slope infinite (z varies along the line) or
// NaN (it does not). MAX2 and MIN2 pick the clamp over a NaN.
TEST(UnfilledOffset, ZeroAreaTrianglesTakeTheClampOrNaN) {
  const float flat0[4] = {4, 10, 0.5f, 1}, flat1[4] = {12, 10, 0.5f, 1}, flat2[4] = {20, 10, 0.5f, 1};
  const float det = determinant(flat0, flat1, flat2);
  ASSERT_EQ(det, 0.0f);
  SetupContext ctx = bias_context(DepthFormat::unorm24, -2.0f, -1.0f, -0.002f);
  EXPECT_EQ(unfilled_triangle_depth_offset(ctx, flat0, flat1, flat2, det), -0.002f);
  ctx = bias_context(DepthFormat::unorm24, -2.0f, -1.0f, 0.002f);
  EXPECT_EQ(unfilled_triangle_depth_offset(ctx, flat0, flat1, flat2, det), 0.002f);
  ctx = bias_context(DepthFormat::unorm24, -2.0f, -1.0f, 0.0f);
  EXPECT_TRUE(std::isnan(unfilled_triangle_depth_offset(ctx, flat0, flat1, flat2, det)));

  const float ramp0[4] = {4, 10, 0.2f, 1}, ramp1[4] = {12, 10, 0.45f, 1}, ramp2[4] = {20, 10, 0.8f, 1};
  ctx = bias_context(DepthFormat::float32, -2.0f, -1.0f, 0.0f);
  const float ramp = unfilled_triangle_depth_offset(ctx, ramp0, ramp1, ramp2, determinant(ramp0, ramp1, ramp2));
  EXPECT_TRUE(std::isnan(ramp) || std::isinf(ramp)) << ramp;
  ctx = bias_context(DepthFormat::float32, -2.0f, -1.0f, -0.002f);
  EXPECT_EQ(unfilled_triangle_depth_offset(ctx, ramp0, ramp1, ramp2, determinant(ramp0, ramp1, ramp2)), -0.002f);
}

TEST(UnfilledOffset, OffsetZIsClampedToTheUnitRange) {
  float out[4];
  offset_window_position(kW1, 0.75f, out);
  EXPECT_EQ(out[2], 1.0f);
  EXPECT_EQ(out[0], kW1[0]);
  EXPECT_EQ(out[1], kW1[1]);
  EXPECT_EQ(out[3], kW1[3]);
  offset_window_position(kW0, -0.5f, out);
  EXPECT_EQ(out[2], 0.0f);
  offset_window_position(kW0, 0.125f, out);
  EXPECT_EQ(out[2], 0.3f + 0.125f);
  offset_window_position(kW0, std::numeric_limits<float>::quiet_NaN(), out);
  EXPECT_TRUE(std::isnan(out[2]));
}

// Through the stage: POINT mode puts saturate(z + offset) in each point's constant z;
// LINE mode shifts each line's z plane by the offset; neither uses the depth-offset word.
TEST(UnfilledOffset, LinesAndPointsCarryTheirTrianglesOffset) {
  VertexBuffer vb;
  vb.add(-0.5f, -0.5f, 0.3f, 1);  // window (8, 8), (24, 8), (16, 24) in a 32x32 viewport
  vb.add(0.5f, -0.5f, 0.5f, 1);
  vb.add(0.0f, 0.5f, 0.32f, 1);
  vb.add(-0.5f, -0.5f, 0.98f, 1);  // a second triangle, one of whose offset z passes 1
  vb.add(0.5f, -0.5f, 1.0f, 1);
  vb.add(0.0f, 0.5f, 0.7f, 1);
  RasterState s = full_state(32, 32);
  s.depth_format = DepthFormat::unorm24;
  s.polygon_mode = PolygonMode::point;
  const DrawResult plain_points = run_one_draw(vb.draw(Topology::triangle_list), s, 1);
  s.depth_bias_enable = true;
  s.depth_bias_constant = 4.0f;
  s.depth_bias_slope = 2.0f;
  const DrawResult points = run_one_draw(vb.draw(Topology::triangle_list), s, 1);
  ASSERT_TRUE(points.status.ok()) << points.status.message;
  ASSERT_EQ(points.walk.packets.size(), 6u);
  ASSERT_EQ(plain_points.walk.packets.size(), 6u);
  SetupContext ctx = bias_context(DepthFormat::unorm24, 4.0f, 2.0f, 0.0f);
  const float offset = unfilled_triangle_depth_offset(ctx, kW0, kW1, kW2, determinant(kW0, kW1, kW2));
  const float high0[4] = {8, 8, 0.98f, 1}, high1[4] = {24, 8, 1.0f, 1}, high2[4] = {16, 24, 0.7f, 1};
  const float high_offset = unfilled_triangle_depth_offset(ctx, high0, high1, high2, determinant(high0, high1, high2));
  ASSERT_GT(high_offset, 0.02f);
  // Points come out as v0, v1, v2 of each triangle.
  const float expected[6] = {0.3f + offset,        0.5f + offset, 0.32f + offset, 0.98f + high_offset, 1.0f,
                             0.7f + high_offset};
  for (size_t k = 0; k < 6; ++k) {
    const Packet& p = points.walk.packets[k];
    ASSERT_EQ(p.kind, rec::kPrimKindPoint);
    const float z = packet_floats(p)[rec::kPrimWordZPlane];
    EXPECT_EQ(z, expected[k] > 1.0f ? 1.0f : expected[k]) << "point " << k;
    if (k != 4) {  // the vertex at z = 1 stays there
      EXPECT_NE(z, packet_floats(plain_points.walk.packets[k])[rec::kPrimWordZPlane]) << "point " << k;
    }
    EXPECT_EQ(packet_floats(p)[rec::kPrimWordDepthOffset], 0.0f);
  }

  VertexBuffer one;
  for (uint32_t k = 0; k < 3; ++k) one.add(vb.vertex(k)[0], vb.vertex(k)[1], vb.vertex(k)[2], vb.vertex(k)[3]);
  s.polygon_mode = PolygonMode::line;
  s.depth_bias_enable = false;
  const DrawResult plain_lines = run_one_draw(one.draw(Topology::triangle_list), s, 1);
  s.depth_bias_enable = true;
  const DrawResult lines = run_one_draw(one.draw(Topology::triangle_list), s, 1);
  ASSERT_TRUE(lines.status.ok()) << lines.status.message;
  ASSERT_EQ(lines.walk.packets.size(), 3u);
  ASSERT_EQ(plain_lines.walk.packets.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    const float* z = packet_floats(lines.walk.packets[k]) + rec::kPrimWordZPlane;
    const float* plain = packet_floats(plain_lines.walk.packets[k]) + rec::kPrimWordZPlane;
    EXPECT_NEAR(z[0] - plain[0], offset, 1e-6) << "line " << k;
    EXPECT_NEAR(z[1], plain[1], 1e-6) << "line " << k;
    EXPECT_NEAR(z[2], plain[2], 1e-6) << "line " << k;
    EXPECT_EQ(packet_floats(lines.walk.packets[k])[rec::kPrimWordDepthOffset], 0.0f);
  }
}

}  // namespace
