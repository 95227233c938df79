// Primitive assembly against a reference written from the Vulkan specification (each
// restart-free run assembled with the spec's formulas), for every topology and index
// width, with primitive restart, plus input validation.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "geometry/primitive_assembly.h"

namespace {

using pom::geometry::AssembledPrimitive;
using pom::geometry::DrawInput;
using pom::geometry::IndexType;
using pom::geometry::kRestart;
using pom::geometry::StatusCode;
using pom::geometry::Topology;

// Vulkan spec, "Primitive Topologies", provoking vertex first (or last: the orders of
// VK_EXT_provoking_vertex's last-vertex mode, as llvmpipe gives them).
std::vector<AssembledPrimitive> reference(Topology t, const std::vector<uint32_t>& slots, bool last = false) {
  std::vector<AssembledPrimitive> out;
  uint32_t id = 0;
  std::vector<uint32_t> run;
  auto flush = [&]() {
    const size_t n = run.size();
    switch (t) {
      case Topology::point_list:
        for (size_t i = 0; i < n; ++i) out.push_back({id++, {run[i], kRestart, kRestart}});
        break;
      case Topology::line_list:
        for (size_t i = 0; i + 1 < n; i += 2) out.push_back({id++, {run[i], run[i + 1], kRestart}});
        break;
      case Topology::line_strip:
        for (size_t i = 0; i + 1 < n; ++i) out.push_back({id++, {run[i], run[i + 1], kRestart}});
        break;
      case Topology::triangle_list:
        for (size_t i = 0; i + 2 < n; i += 3)
          out.push_back({id++, {run[i], run[i + 1], run[i + 2]}});
        break;
      case Topology::triangle_strip:
        // v_i, v_{i+1+i%2}, v_{i+2-i%2}; last: v_{i+i%2}, v_{i+1-i%2}, v_{i+2}
        for (size_t i = 0; i + 2 < n; ++i)
          out.push_back(last ? AssembledPrimitive{id++, {run[i + i % 2], run[i + 1 - i % 2], run[i + 2]}}
                             : AssembledPrimitive{id++, {run[i], run[i + 1 + i % 2], run[i + 2 - i % 2]}});
        break;
      case Topology::triangle_fan:
        // v_{i+1}, v_{i+2}, v_0; last: v_0, v_{i+1}, v_{i+2}
        for (size_t i = 0; i + 2 < n; ++i)
          out.push_back(last ? AssembledPrimitive{id++, {run[0], run[i + 1], run[i + 2]}}
                             : AssembledPrimitive{id++, {run[i + 1], run[i + 2], run[0]}});
        break;
      default:
        break;
    }
    run.clear();
  };
  for (uint32_t s : slots) {
    if (s == kRestart)
      flush();
    else
      run.push_back(s);
  }
  flush();
  return out;
}

void expect_same(const std::vector<AssembledPrimitive>& a,
                 const std::vector<AssembledPrimitive>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id) << i;
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(a[i].v[k], b[i].v[k]) << "primitive " << i << " vertex " << k;
  }
}

const Topology kTopologies[] = {Topology::point_list,     Topology::line_list,
                                Topology::line_strip,     Topology::triangle_list,
                                Topology::triangle_strip, Topology::triangle_fan};

// Both provoking-vertex modes (the last-vertex orders of VK_EXT_provoking_vertex).
TEST(PrimitiveAssembly, NonIndexedMatchesTheSpecification) {
  for (bool last : {false, true})
    for (Topology t : kTopologies)
      for (uint32_t n : {0u, 1u, 2u, 3u, 4u, 5u, 7u, 17u, 100u}) {
        DrawInput d;
        d.topology = t;
        d.vertex_count = n;
        std::vector<uint32_t> slots(n);
        for (uint32_t i = 0; i < n; ++i) slots[i] = i;
        SCOPED_TRACE(std::string(pom::geometry::topology_name(t)) + (last ? ", last vertex provoking" : ""));
        expect_same(pom::geometry::assemble_all(d, last), reference(t, slots, last));
      }
}

template <typename Index>
void check_indexed_random(IndexType type, uint32_t seed) {
  std::mt19937 rng(seed);
  const Index restart = static_cast<Index>(~Index(0));
  for (Topology t : kTopologies)
    for (int trial = 0; trial < 40; ++trial) {
      const uint32_t count = rng() % 60;
      const uint32_t vertex_count = 1 + rng() % 50;
      const int64_t bias = int64_t(rng() % 3);
      const bool use_restart = rng() % 2;
      std::vector<Index> indices(count);
      std::vector<uint32_t> slots(count);
      for (uint32_t i = 0; i < count; ++i) {
        if (use_restart && rng() % 6 == 0) {
          indices[i] = restart;
          slots[i] = kRestart;
        } else {
          indices[i] = static_cast<Index>(rng() % vertex_count);  // raw index < 50
          slots[i] = uint32_t(int64_t(indices[i]) + bias);
        }
      }
      DrawInput d;
      d.topology = t;
      d.vertex_count = vertex_count + 2;
      d.index_type = type;
      d.indices = indices.data();
      d.index_count = count;
      d.index_bias = bias;
      d.primitive_restart = use_restart;
      static const float dummy[1] = {0};
      d.vertices = dummy;
      ASSERT_TRUE(pom::geometry::validate_draw_input(d).ok());
      SCOPED_TRACE(pom::geometry::topology_name(t));
      expect_same(pom::geometry::assemble_all(d), reference(t, slots));
      expect_same(pom::geometry::assemble_all(d, true), reference(t, slots, true));
    }
}

TEST(PrimitiveAssembly, IndexedUint8WithRestartMatchesTheSpecification) {
  check_indexed_random<uint8_t>(IndexType::uint8, 81);
}
TEST(PrimitiveAssembly, IndexedUint16WithRestartMatchesTheSpecification) {
  check_indexed_random<uint16_t>(IndexType::uint16, 161);
}
TEST(PrimitiveAssembly, IndexedUint32WithRestartMatchesTheSpecification) {
  check_indexed_random<uint32_t>(IndexType::uint32, 321);
}

TEST(PrimitiveAssembly, RestartValueIsAnOrdinaryIndexWithoutRestart) {
  std::vector<uint8_t> indices = {0, 1, 255, 2};
  DrawInput d;
  static const float dummy[1] = {0};
  d.vertices = dummy;
  d.topology = Topology::point_list;
  d.vertex_count = 256;
  d.index_type = IndexType::uint8;
  d.indices = indices.data();
  d.index_count = 4;
  ASSERT_TRUE(pom::geometry::validate_draw_input(d).ok());
  EXPECT_EQ(pom::geometry::assemble_all(d).size(), 4u);
  d.primitive_restart = true;
  EXPECT_EQ(pom::geometry::assemble_all(d).size(), 3u);
}

TEST(PrimitiveAssembly, StripParityRestartsAfterPrimitiveRestart) {
  std::vector<uint16_t> indices = {0, 1, 2, 3, 0xffff, 4, 5, 6, 7};
  DrawInput d;
  static const float dummy[1] = {0};
  d.vertices = dummy;
  d.topology = Topology::triangle_strip;
  d.vertex_count = 8;
  d.index_type = IndexType::uint16;
  d.indices = indices.data();
  d.index_count = uint32_t(indices.size());
  d.primitive_restart = true;
  const auto prims = pom::geometry::assemble_all(d);
  ASSERT_EQ(prims.size(), 4u);
  EXPECT_EQ(prims[2].v[0], 4u);  // even again after the restart
  EXPECT_EQ(prims[2].v[1], 5u);
  EXPECT_EQ(prims[2].v[2], 6u);
  EXPECT_EQ(prims[3].v[1], 7u);  // odd: (k, k+2, k+1)
  EXPECT_EQ(prims[3].id, 3u);    // ids keep counting across restarts
}

TEST(PrimitiveAssembly, PositionalIndicesOnlyMarkRestarts) {
  // Vertex shading wrote one vertex per index position; index values are irrelevant.
  std::vector<uint16_t> indices = {70, 80, 90, 0xffff, 5, 6, 7, 8};
  DrawInput d;
  static const float dummy[1] = {0};
  d.vertices = dummy;
  d.topology = Topology::triangle_fan;
  d.vertex_count = 8;
  d.index_type = IndexType::uint16;
  d.indices = indices.data();
  d.index_count = 8;
  d.index_positional = true;
  d.primitive_restart = true;
  ASSERT_TRUE(pom::geometry::validate_draw_input(d).ok());
  std::vector<uint32_t> slots = {0, 1, 2, kRestart, 4, 5, 6, 7};
  expect_same(pom::geometry::assemble_all(d), reference(Topology::triangle_fan, slots));
  d.vertex_count = 7;  // fewer shaded vertices than positions
  EXPECT_EQ(pom::geometry::validate_draw_input(d).code, StatusCode::index_out_of_range);
}

TEST(PrimitiveAssembly, OutOfRangeIndexIsReportedWithItsPosition) {
  std::vector<uint32_t> indices = {0, 1, 2, 9};
  DrawInput d;
  static const float dummy[1] = {0};
  d.vertices = dummy;
  d.topology = Topology::triangle_list;
  d.vertex_count = 9;
  d.index_type = IndexType::uint32;
  d.indices = indices.data();
  d.index_count = 4;
  const auto s = pom::geometry::validate_draw_input(d);
  EXPECT_EQ(s.code, StatusCode::index_out_of_range);
  EXPECT_NE(s.message.find("position 3"), std::string::npos) << s.message;
  d.index_bias = -1;  // now 0 + (-1) is out of range
  EXPECT_EQ(pom::geometry::validate_draw_input(d).code, StatusCode::index_out_of_range);
  d.index_bias = -0;
  indices[3] = 8;
  EXPECT_TRUE(pom::geometry::validate_draw_input(d).ok());
}

TEST(PrimitiveAssembly, BadInputGetsClearStatuses) {
  DrawInput d;
  d.topology = Topology::triangle_list;
  d.vertex_count = 3;
  EXPECT_EQ(pom::geometry::validate_draw_input(d).code,
            StatusCode::invalid_argument);  // null vertices
  static const float dummy[1] = {0};
  d.vertices = dummy;
  d.index_type = IndexType::uint16;
  d.index_count = 3;
  EXPECT_EQ(pom::geometry::validate_draw_input(d).code,
            StatusCode::invalid_argument);  // null indices
  d.index_type = IndexType::none;
  for (Topology t : {Topology::line_list_with_adjacency, Topology::line_strip_with_adjacency,
                     Topology::triangle_list_with_adjacency,
                     Topology::triangle_strip_with_adjacency, Topology::patch_list}) {
    d.topology = t;
    EXPECT_EQ(pom::geometry::validate_draw_input(d).code, StatusCode::unsupported);
  }
}

}  // namespace
