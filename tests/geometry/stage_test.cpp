// The geometry stage end to end: coverage of full-screen geometry for framebuffer sizes
// that are not multiples of any block size and every pipeline count, clip and cull
// distances, depth clipping and clamping, flat attributes after clipping, the draw
// module's float cull, and clear statuses (with nothing emitted) for bad or unsupported
// input.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <string>

#include "test_support.h"

namespace {

using namespace pom::geometry;
using namespace pom::test;
namespace rec = pom::records;

std::map<std::pair<int32_t, int32_t>, int> counts_of(const DrawResult& r) {
  std::map<std::pair<int32_t, int32_t>, int> counts;
  for (const Packet& p : r.walk.packets)
    for (const auto& px : packet_coverage(p)) ++counts[px];
  return counts;
}

VertexBuffer full_screen_quad(uint32_t varyings = 1, uint32_t clip = 0, uint32_t cull = 0) {
  VertexBuffer vb(varyings, clip, cull);
  vb.add(-1, -1, 0.5f, 1);
  vb.add(1, -1, 0.5f, 1);
  vb.add(-1, 1, 0.5f, 1);
  vb.add(1, -1, 0.5f, 1);
  vb.add(1, 1, 0.5f, 1);
  vb.add(-1, 1, 0.5f, 1);
  return vb;
}

// Polygon modes: an unclipped triangle becomes its three edges (v2-v0, v0-v1, v1-v2) or
// vertices, with the triangle's primitive id; one that needs clipping draws only the
// edges the clipper flags, none along the view volume's planes.
TEST(GeometryStage, UnfilledTrianglesBecomeLinesOrPoints) {
  VertexBuffer vb;
  vb.add(-0.5f, -0.5f, 0.5f, 1);
  vb.add(0.5f, -0.5f, 0.5f, 1);
  vb.add(0.0f, 0.5f, 0.5f, 1);
  RasterState s = full_state(32, 32);
  s.polygon_mode = PolygonMode::line;
  DrawResult r = run_one_draw(vb.draw(Topology::triangle_list), s, 1);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.walk.packets.size(), 3u);
  for (const Packet& p : r.walk.packets) {
    EXPECT_EQ(p.kind, rec::kPrimKindLine);
    EXPECT_EQ(p.primitive_id, 0u);
    EXPECT_TRUE(p.front);  // the fragment shader reads no gl_FrontFacing here
  }
  s.polygon_mode = PolygonMode::point;
  r = run_one_draw(vb.draw(Topology::triangle_list), s, 1);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.walk.packets.size(), 3u);
  for (const Packet& p : r.walk.packets) EXPECT_EQ(p.kind, rec::kPrimKindPoint);

  VertexBuffer clipped;
  clipped.add(-1.5f, -0.5f, 0.5f, 1);  // a triangle crossing the left plane: a quadrilateral,
  clipped.add(0.5f, 0.5f, 0.5f, 1);    // two fan triangles, four edges of which three are
  clipped.add(0.0f, -0.8f, 0.5f, 1);   // drawn (not the one along the plane)
  s.polygon_mode = PolygonMode::line;
  r = run_one_draw(clipped.draw(Topology::triangle_list), s, 1);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.walk.packets.size(), 3u);
  // As points it is not clipped in x/y (lavapipe's guard band for points): its own three
  // vertices, of which setup culls the one left of the viewport.
  s.polygon_mode = PolygonMode::point;
  r = run_one_draw(clipped.draw(Topology::triangle_list), s, 1);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.counters.clipped, 0u);
  EXPECT_EQ(r.walk.packets.size(), 2u);
}

// Polygon mode POINT across the near plane: clipped in z; of the two vertices the clipper
// makes, the one where the polygon comes back inside is drawn (its edge flag is the
// outside vertex's), the other not. With differing point sizes that vertex's size would be
// interpolated, which is refused; so is a vertex outside x/y with w <= 0.
TEST(GeometryStage, PointModeClipsOnlyInDepth) {
  VertexBuffer near;
  near.add(-0.5f, -0.5f, 0.5f, 1);
  near.add(0.5f, -0.5f, -0.5f, 1);  // behind the near plane
  near.add(0.0f, 0.5f, 0.5f, 1);
  for (uint32_t k = 0; k < 3; ++k) near.vertex(k)[rec::kVertexWordPointSize] = 3.0f;
  RasterState s = full_state(32, 32);
  s.polygon_mode = PolygonMode::point;
  DrawResult r = run_one_draw(near.draw(Topology::triangle_list), s, 1);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.counters.clipped, 1u);
  EXPECT_EQ(r.walk.packets.size(), 3u);  // v0, the vertex coming back inside, v2
  for (const Packet& p : r.walk.packets) EXPECT_EQ(p.kind, rec::kPrimKindPoint);

  near.vertex(2)[rec::kVertexWordPointSize] = 4.0f;
  r = run_one_draw(near.draw(Topology::triangle_list), s, 1);
  EXPECT_EQ(r.status.code, StatusCode::unsupported) << r.status.message;

  VertexBuffer behind;
  behind.add(-0.5f, -0.5f, 0.0f, 1);
  behind.add(0.5f, -0.5f, 0.0f, 0.0f);  // w = 0, z = 0: outside x/y only
  behind.add(0.0f, 0.5f, 0.5f, 1);
  r = run_one_draw(behind.draw(Topology::triangle_list), s, 1);
  EXPECT_EQ(r.status.code, StatusCode::unsupported) << r.status.message;
}

class FullScreen : public ::testing::TestWithParam<std::tuple<uint32_t, uint32_t, uint32_t>> {};

TEST_P(FullScreen, QuadCoversEveryPixelExactlyOnce) {
  const auto [w, h, n] = GetParam();
  const VertexBuffer vb = full_screen_quad();
  const DrawResult r = run_one_draw(vb.draw(Topology::triangle_list), full_state(w, h), n);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_TRUE(r.walk.ok) << r.walk.error;
  const auto counts = counts_of(r);
  ASSERT_EQ(counts.size(), size_t(w) * h);
  for (const auto& [px, c] : counts) {
    ASSERT_EQ(c, 1);
    ASSERT_LT(px.first, int32_t(w));
    ASSERT_LT(px.second, int32_t(h));
  }
}

INSTANTIATE_TEST_SUITE_P(SizesAndPipelines, FullScreen,
                         ::testing::Combine(::testing::Values(1u, 7u, 100u, 257u),
                                            ::testing::Values(1u, 5u, 37u, 129u),
                                            ::testing::Values(1u, 2u, 3u, 4u, 16u, 64u)),
                         [](const ::testing::TestParamInfo<FullScreen::ParamType>& p) {
                           return std::to_string(std::get<0>(p.param)) + "x" +
                                  std::to_string(std::get<1>(p.param)) + "_n" +
                                  std::to_string(std::get<2>(p.param));
                         });

TEST(GeometryStage, OversizedTriangleIsClippedToTheViewport) {
  VertexBuffer vb(1);
  vb.add(-5, -5, 0.5f, 1);
  vb.add(9, -5, 0.5f, 1);
  vb.add(-5, 9, 0.5f, 1);
  const DrawResult r = run_one_draw(vb.draw(Topology::triangle_list), full_state(50, 30), 4);
  ASSERT_TRUE(r.walk.ok);
  EXPECT_EQ(r.counters.clipped, 1u);
  const auto counts = counts_of(r);
  EXPECT_EQ(counts.size(), 50u * 30u);
  for (const auto& [px, c] : counts) ASSERT_EQ(c, 1);
}

TEST(GeometryStage, ClipDistancesCutGeometry) {
  VertexBuffer vb = full_screen_quad(1, 1, 0);
  for (uint32_t i = 0; i < vb.count(); ++i) vb.distances(i)[0] = vb.vertex(i)[0];  // keep x >= 0
  const DrawResult r = run_one_draw(vb.draw(Topology::triangle_list), full_state(40, 20), 2);
  ASSERT_TRUE(r.walk.ok);
  const auto counts = counts_of(r);
  EXPECT_EQ(counts.size(), 20u * 20u);
  for (const auto& [px, c] : counts) EXPECT_GE(px.first, 20);
}

TEST(GeometryStage, CullDistancesDropWholePrimitives) {
  VertexBuffer vb = full_screen_quad(1, 0, 1);
  for (uint32_t i = 0; i < 3; ++i) vb.distances(i)[0] = -1.0f;  // first triangle all outside
  for (uint32_t i = 3; i < 6; ++i)
    vb.distances(i)[0] = i == 3 ? -1.0f : 1.0f;  // second: one vertex out
  const DrawResult r = run_one_draw(vb.draw(Topology::triangle_list), full_state(16, 16), 2);
  ASSERT_TRUE(r.walk.ok);
  EXPECT_EQ(r.counters.culled_cull_distance, 1u);
  EXPECT_EQ(r.counters.setup_primitives, 1u);
}

TEST(GeometryStage, DepthClipAndDepthClamp) {
  VertexBuffer vb(1);
  vb.add(-0.5f, -0.5f, 1.5f, 1);  // beyond the far plane
  vb.add(0.5f, -0.5f, 1.5f, 1);
  vb.add(0.0f, 0.5f, 1.5f, 1);
  RasterState s = full_state(32, 32);
  DrawResult r = run_one_draw(vb.draw(Topology::triangle_list), s, 2);
  EXPECT_TRUE(r.walk.packets.empty());
  EXPECT_EQ(r.counters.culled_clip, 1u);
  s.depth_clip_enable = false;  // depthClampEnable: no z clipping, fragments clamp later
  s.depth_clamp_enable = true;
  r = run_one_draw(vb.draw(Topology::triangle_list), s, 2);
  EXPECT_EQ(r.walk.packets.size(), 1u);
}

TEST(GeometryStage, FlatAttributesAfterClippingComeFromTheProvokingVertex) {
  VertexBuffer vb(2);
  vb.layout.interpolation[1] = rec::kInterpFlat;
  vb.add(-3, -0.5f, 0.5f, 1);  // provoking, outside the left plane
  vb.add(0.8f, -0.5f, 0.5f, 1);
  vb.add(0.0f, 0.8f, 0.5f, 1);
  vb.varying(0, 1)[0] = 5.0f;
  vb.varying(1, 1)[0] = 6.0f;
  vb.varying(2, 1)[0] = 7.0f;
  const DrawResult r = run_one_draw(vb.draw(Topology::triangle_list), full_state(40, 40), 3);
  ASSERT_GE(r.walk.packets.size(), 2u);  // the clipped polygon becomes a fan
  for (const Packet& p : r.walk.packets) {
    EXPECT_EQ(packet_floats(p)[rec::kPrimWordVaryings + 12], 5.0f);
    EXPECT_EQ(p.primitive_id, 0u);
  }
}

// VK_EXT_provoking_vertex's last-vertex mode: the clipped polygon's fan triangles take the
// original last vertex's flat values, and (unclipped) a clockwise triangle keeps v2.
TEST(GeometryStage, FlatAttributesComeFromTheLastVertexInLastVertexMode) {
  VertexBuffer vb(2);
  vb.layout.interpolation[1] = rec::kInterpFlat;
  vb.add(-3, -0.5f, 0.5f, 1);  // outside the left plane
  vb.add(0.8f, -0.5f, 0.5f, 1);
  vb.add(0.0f, 0.8f, 0.5f, 1);  // provoking
  vb.add(-0.5f, -0.5f, 0.5f, 1);  // a clockwise (Vulkan area < 0) triangle inside
  vb.add(0.0f, 0.5f, 0.5f, 1);
  vb.add(0.5f, -0.5f, 0.5f, 1);  // provoking
  for (uint32_t v = 0; v < 6; ++v) vb.varying(v, 1)[0] = 5.0f + float(v);
  RasterState s = full_state(40, 40);
  s.provoking_vertex = ProvokingVertex::last;
  const DrawResult r = run_one_draw(vb.draw(Topology::triangle_list), s, 3);
  ASSERT_GE(r.walk.packets.size(), 3u);  // the clipped polygon's fan, then the second triangle
  for (const Packet& p : r.walk.packets)
    EXPECT_EQ(packet_floats(p)[rec::kPrimWordVaryings + 12], p.primitive_id == 0 ? 7.0f : 10.0f);
}

TEST(GeometryStage, DrawModuleCullsClippedBackFaces) {
  VertexBuffer vb(1);
  vb.add(-3, -0.5f, 0.5f, 1);  // clockwise (Vulkan area < 0) and clipped
  vb.add(0.8f, -0.5f, 0.5f, 1);
  vb.add(0.0f, 0.8f, 0.5f, 1);
  RasterState s = full_state(40, 40);
  s.cull_mode = CullMode::back;
  const DrawResult r = run_one_draw(vb.draw(Topology::triangle_list), s, 3);
  EXPECT_TRUE(r.walk.packets.empty());
  EXPECT_GT(r.counters.culled_draw_cull, 0u);
}

TEST(GeometryStage, RasterizerDiscardEmitsNothing) {
  const VertexBuffer vb = full_screen_quad();
  RasterState s = full_state(8, 8);
  s.rasterizer_discard = true;
  const DrawResult r = run_one_draw(vb.draw(Topology::triangle_list), s, 2);
  EXPECT_TRUE(r.status.ok());
  EXPECT_TRUE(r.walk.packets.empty());
}

void expect_rejected(const DrawInput& draw, const RasterState& s, StatusCode code,
                     const char* what) {
  auto d = make_distributor(3);
  GeometryStage stage;
  d->begin_pass();
  const Status st = stage.run_draw(draw, s, *d);
  EXPECT_EQ(st.code, code) << what << ": " << st.message;
  EXPECT_FALSE(st.message.empty()) << what;
  for (uint32_t r = 0; r < 3; ++r)
    EXPECT_EQ(d->stream(r).size(), 0u) << what << ": nothing may be emitted";
}

TEST(GeometryStage, BadAndUnsupportedInputGetClearStatuses) {
  VertexBuffer vb = full_screen_quad();
  const RasterState ok = full_state(16, 16);
  RasterState s = ok;
  s.line_mode = LineMode::rectangular_smooth;
  expect_rejected(vb.draw(Topology::line_list), s, StatusCode::unsupported, "smooth lines");
  s = ok;
  s.line_stipple_enable = true;
  s.line_width = 2.0f;
  expect_rejected(vb.draw(Topology::line_strip), s, StatusCode::unsupported, "wide stipple");
  expect_rejected(vb.draw(Topology::triangle_list_with_adjacency), ok, StatusCode::unsupported,
                  "adjacency");
  expect_rejected(vb.draw(Topology::patch_list), ok, StatusCode::unsupported, "patches");
  s = ok;
  s.framebuffer_width = 20000;
  expect_rejected(vb.draw(Topology::triangle_list), s, StatusCode::out_of_range, "framebuffer");
  s = ok;
  s.viewport.width = std::nanf("");
  expect_rejected(vb.draw(Topology::triangle_list), s, StatusCode::invalid_argument, "viewport");

  DrawInput d = vb.draw(Topology::triangle_list);
  const uint16_t indices[] = {0, 1, 2, 3, 4, 6};
  d.index_type = IndexType::uint16;
  d.indices = indices;
  d.index_count = 6;
  expect_rejected(d, ok, StatusCode::index_out_of_range, "index");
  d = vb.draw(Topology::triangle_list);
  d.layout.varying_count = 40;
  expect_rejected(d, ok, StatusCode::invalid_argument, "layout");
  d = vb.draw(Topology::triangle_list);
  d.vertices = nullptr;
  expect_rejected(d, ok, StatusCode::invalid_argument, "null vertices");
  GeometryConfig bad;
  bad.stamp_size = 63;
  auto dist = make_distributor(2);
  GeometryStage stage(bad);
  dist->begin_pass();
  EXPECT_EQ(stage.run_draw(vb.draw(Topology::triangle_list), ok, *dist).code,
            StatusCode::invalid_argument);
}

// Non-finite, huge and w = 0 positions: garbage in, but never a crash, a box outside the
// draw region, or a malformed stream.
TEST(GeometryStage, GarbageVerticesNeverCorruptTheStreams) {
  std::mt19937 rng(1234);
  const float specials[] = {std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(),
                            0.0f,
                            -0.0f,
                            1e30f,
                            -1e30f,
                            1e-30f,
                            3e9f,
                            -3e9f,
                            1.0f,
                            -1.0f,
                            0.5f};
  for (Topology t : {Topology::triangle_list, Topology::line_list, Topology::point_list}) {
    for (int trial = 0; trial < 20; ++trial) {
      VertexBuffer vb(2, 2, 1);
      vb.layout.interpolation[1] = rec::kInterpNoPerspective;
      for (int i = 0; i < 300; ++i) {
        auto pick = [&]() {
          return rng() % 3 ? float(int(rng() % 200) - 100) * 0.02f : specials[rng() % 13];
        };
        vb.add(pick(), pick(), pick(), pick());
        for (int k = 0; k < 3; ++k) vb.distances(uint32_t(i))[k] = pick();
        vb.vertex(uint32_t(i))[rec::kVertexWordPointSize] = pick() * 50;
      }
      RasterState s = full_state(61, 47);
      s.line_width = 3;
      s.depth_bias_enable = true;
      s.depth_bias_constant = 1;
      s.depth_bias_slope = 1;
      const DrawResult r = run_one_draw(vb.draw(t), s, 3);
      ASSERT_TRUE(r.status.ok());
      ASSERT_TRUE(r.walk.ok) << r.walk.error;
      for (const Packet& p : r.walk.packets) {
        ASSERT_GE(p.box.x0, 0);
        ASSERT_GE(p.box.y0, 0);
        ASSERT_LE(p.box.x1, 60);
        ASSERT_LE(p.box.y1, 46);
        ASSERT_LE(p.box.x0, p.box.x1);
        ASSERT_LE(p.box.y0, p.box.y1);
      }
    }
  }
}

TEST(GeometryStage, IndexedStripsWithRestartDrawLikeSeparateStrips) {
  VertexBuffer vb(1);
  for (int i = 0; i < 8; ++i)
    vb.add_window(4 + float(i / 2) * 6, 4 + float(i % 2) * 6, 0.5f, 1, 40, 20);
  const uint32_t joined[] = {0, 1, 2, 3, 0xffffffffu, 4, 5, 6, 7};
  DrawInput d = vb.draw(Topology::triangle_strip);
  d.index_type = IndexType::uint32;
  d.indices = joined;
  d.index_count = 9;
  d.primitive_restart = true;
  const DrawResult a = run_one_draw(d, full_state(40, 20), 2);
  ASSERT_TRUE(a.status.ok());
  EXPECT_EQ(a.counters.input_primitives, 4u);
  const uint8_t first[] = {0, 1, 2, 3};
  d.index_type = IndexType::uint8;
  d.indices = first;
  d.index_count = 4;
  d.primitive_restart = false;
  const DrawResult b = run_one_draw(d, full_state(40, 20), 2);
  EXPECT_EQ(b.counters.input_primitives, 2u);
  const auto ca = counts_of(a), cb = counts_of(b);
  for (const auto& [px, c] : cb) EXPECT_EQ(ca.count(px), 1u);
}

}  // namespace

namespace {

// A vertex buffer with a gl_ViewportIndex word: one triangle over the whole clip space per
// entry of `indices`.
VertexBuffer viewport_index_triangles(std::initializer_list<uint32_t> indices) {
  VertexBuffer vb;
  vb.layout.viewport_index = 1;
  const float corners[3][2] = {{-1, -1}, {1, -1}, {-1, 1}};
  for (uint32_t index : indices)
    for (const auto& c : corners) {
      const uint32_t v = vb.add(c[0], c[1], 0.5f, 1);
      std::memcpy(vb.vertex(v) + vb.layout.viewport_index_word(), &index, sizeof index);
    }
  return vb;
}

// Whether every covered pixel lies in [x0, x1] x [y0, y1] and some pixel is covered.
bool covers_only(const DrawResult& r, int x0, int y0, int x1, int y1) {
  const auto counts = counts_of(r);
  for (const auto& [px, c] : counts)
    if (px.first < x0 || px.first > x1 || px.second < y0 || px.second > y1) return false;
  return !counts.empty();
}

// gl_ViewportIndex (layout.viewport_index): each primitive takes its provoking vertex's
// viewport and scissor; indices from 16 mean viewport 0 (lavapipe clamps them); an index
// from the viewport count to 15 (undefined state in Vulkan) is refused.
TEST(GeometryStage, ViewportIndexSelectsViewportAndScissorPerPrimitive) {
  RasterState s = full_state(32, 32);
  s.viewport = {0, 0, 16, 16, 0, 1};                    // viewport 0: the top-left quarter
  s.extra_viewports.push_back({16, 16, 16, 16, 0, 1});  // viewport 1: the bottom-right one
  s.extra_scissors.push_back({20, 16, 12, 16});         // scissor 1 cuts its left 4 columns
  for (const auto& [index, x0, y0, x1, y1] :
       {std::array<int, 5>{0, 0, 0, 15, 15}, {1, 20, 16, 31, 31}, {17, 0, 0, 15, 15}}) {
    const VertexBuffer vb = viewport_index_triangles({uint32_t(index)});
    const DrawResult r = run_one_draw(vb.draw(Topology::triangle_list), s, 2);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_TRUE(covers_only(r, x0, y0, x1, y1)) << "viewport index " << index;
  }
  const VertexBuffer undefined = viewport_index_triangles({0, 5});  // 5: beyond two viewports, below 16
  EXPECT_EQ(run_one_draw(undefined.draw(Topology::triangle_list), s, 2).status.code, StatusCode::unsupported);
}

}  // namespace
