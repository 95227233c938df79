// The comparison architectures' distribution policies (paper section 5.4,
// runtime/distribution/architecture.h): for n = 1, 2, 4, 16 and 64 rasterizers and random
// draws of triangles, lines and points (small, large and subdivided),
//   - the NextR chain visits every packet once, in sequence (= API) order, ending at the
//     pass's BarrierF, also where one piece was sent to several rasterizers;
//   - every pixel is covered by the same primitives, in the same order and once each, as
//     under Pomegranate's policy: the tile split neither loses nor duplicates a pixel, which
//     is what keeps the images identical;
//   - routing masks: in the screen-partitioned architectures a packet lies inside one tile
//     its rasterizer owns (n > 1) and every owner of a piece's tiles received it; in
//     sort-last blocks are round-robin and hold at most triangle_limit pieces;
//   - the traffic counters: sort-first charges its pre-transform vertex blocks to the
//     owners of the blocks' tiles, and tile copies carry no vertex traffic.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <string>

#include "distribution/make_policy.h"
#include "test_support.h"

namespace {

using namespace pom::geometry;
using namespace pom::test;
using pom::distribution::Architecture;
using pom::distribution::Distributor;
namespace rec = pom::records;

constexpr uint32_t kWidth = 171, kHeight = 133;

// One random draw, the same for every architecture for a given seed.
VertexBuffer random_draw(uint32_t seed, Topology* topology) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-0.2f * kWidth, 1.2f * kWidth);
  std::uniform_real_distribution<float> jitter(-6.0f, 6.0f);
  const uint32_t kind = seed % 4;
  *topology = kind == 0 ? Topology::point_list : kind == 1 ? Topology::line_strip : Topology::triangle_list;
  VertexBuffer vb(1);
  float cx = pos(rng), cy = pos(rng);
  const uint32_t count = 30 + rng() % 120;
  for (uint32_t i = 0; i < count; ++i) {
    if (rng() % 6 == 0) {
      cx = pos(rng);
      cy = pos(rng);
    } else {
      cx += jitter(rng);
      cy += jitter(rng);
    }
    vb.add_window(cx, cy, 0.5f, 1.0f, kWidth, kHeight);
    vb.vertex(i)[rec::kVertexWordPointSize] = float(1 + rng() % 40);
  }
  return vb;
}

struct ArchRun {
  std::unique_ptr<Distributor> distributor;
  ChainWalk walk;
};

ArchRun run(Architecture a, uint32_t n, const VertexBuffer& vb, Topology topology) {
  GeometryConfig config;
  ArchRun r;
  r.distributor = std::make_unique<Distributor>(n, pom::distribution::make_policy(a, config));
  GeometryStage stage(config);
  RasterState s = full_state(kWidth, kHeight);
  s.line_width = 3.0f;
  r.distributor->begin_pass();
  EXPECT_TRUE(stage.run_draw(vb.draw(topology), s, *r.distributor).ok());
  r.distributor->end_pass();
  r.walk = follow_chain(*r.distributor);
  return r;
}

// Per pixel, the primitives covering it in chain order.
std::map<std::pair<int32_t, int32_t>, std::vector<uint32_t>> pixel_order(const ChainWalk& walk) {
  std::map<std::pair<int32_t, int32_t>, std::vector<uint32_t>> out;
  for (const Packet& p : walk.packets)
    for (const auto& xy : packet_coverage(p)) out[xy].push_back(p.primitive_id);
  return out;
}

class Architectures : public ::testing::TestWithParam<std::tuple<Architecture, uint32_t>> {};

TEST_P(Architectures, ChainOrderAndPixelsMatchPomegranate) {
  const Architecture a = std::get<0>(GetParam());
  const uint32_t n = std::get<1>(GetParam());
  const uint32_t tile = pom::distribution::architecture_tile_size(a);
  for (uint32_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Topology topology;
    const VertexBuffer vb = random_draw(seed * 31 + n, &topology);
    const ArchRun reference = run(Architecture::pomegranate, n, vb, topology);
    const ArchRun r = run(a, n, vb, topology);
    ASSERT_TRUE(reference.walk.ok) << reference.walk.error;
    ASSERT_TRUE(r.walk.ok) << r.walk.error;
    const Distributor& d = *r.distributor;
    // Chain: every packet once, in sequence order.
    uint64_t in_streams = 0, copies = 0, chain_next_r = 0, next_r = 0;
    for (uint32_t s = 0; s < n; ++s) {
      for (const Record& record : decode_stream(d.stream(s))) in_streams += record.type == rec::kRecordPrimitive;
      copies += d.counters(s).tile_copies;
      chain_next_r += d.counters(s).chain_next_r;
      next_r += d.counters(s).next_r;
      EXPECT_EQ(d.counters(s).primitives + d.counters(s).tile_copies,
                [&] {
                  uint64_t k = 0;
                  for (const Record& record : decode_stream(d.stream(s))) k += record.type == rec::kRecordPrimitive;
                  return k;
                }());
    }
    ASSERT_EQ(r.walk.packets.size(), in_streams);
    ASSERT_EQ(r.walk.packets.size(), d.packets_in_pass());
    for (size_t i = 0; i < r.walk.packets.size(); ++i) ASSERT_EQ(r.walk.packets[i].sequence, i);
    EXPECT_LE(chain_next_r, next_r);
    // Pixels: the same primitives per pixel, in the same order, each once.
    ASSERT_EQ(pixel_order(r.walk), pixel_order(reference.walk));
    if (tile && n > 1) {
      // Each packet lies inside one tile owned by its rasterizer.
      for (const Packet& p : r.walk.packets) {
        if (p.box.empty()) continue;
        const uint32_t tx = uint32_t(p.box.x0) / tile, ty = uint32_t(p.box.y0) / tile;
        EXPECT_EQ(uint32_t(p.box.x1) / tile, tx);
        EXPECT_EQ(uint32_t(p.box.y1) / tile, ty);
        EXPECT_EQ(pom::distribution::tile_owner(tx, ty, n), p.rasterizer);
      }
      // Each reference piece reached every owner of its tiles.
      pom::distribution::TiledPolicy owners(a);
      owners.begin_pass(n);
      std::map<uint32_t, std::set<uint32_t>> got;
      for (const Packet& p : r.walk.packets) got[p.primitive_id].insert(p.rasterizer);
      std::map<uint32_t, uint64_t> want;
      for (const Packet& p : reference.walk.packets) want[p.primitive_id] |= owners.owners(p.box);
      for (const auto& [id, mask] : want) {
        std::set<uint32_t> expected;
        for (uint32_t s = 0; s < n; ++s)
          if (mask >> s & 1) expected.insert(s);
        EXPECT_EQ(got[id], expected) << "primitive " << id;
      }
    } else {
      EXPECT_EQ(copies, 0u);
    }
    if (a == Architecture::sort_last) {
      EXPECT_EQ(chain_next_r, 0u);
      for (uint32_t b : r.walk.blocks_primitives) EXPECT_LE(b, kTriangleLimit);
      for (uint32_t s = 0; s < n; ++s)
        for (const Record& record : decode_stream(d.stream(s))) {
          if (record.type == rec::kRecordNextR) {
            EXPECT_EQ(record.words[1], (s + 1) % n);
          }
        }
    }
    // Traffic: only sort-first has pre-transform vertices; every vertex of the pass reaches
    // at least one pipeline, and a pipeline never receives more than all of them.
    uint64_t pre = 0, pieces = 0, max_pre = 0;
    for (uint32_t s = 0; s < n; ++s) {
      pre += d.counters(s).pre_transform_vertices;
      max_pre = std::max<uint64_t>(max_pre, d.counters(s).pre_transform_vertices);
      pieces += d.counters(s).primitives;
    }
    const uint32_t per_piece = topology == Topology::point_list ? 1 : topology == Topology::line_strip ? 2 : 3;
    if (a == Architecture::sort_first) {
      if (pieces) {
        EXPECT_GE(pre, pieces * per_piece);
        EXPECT_LE(max_pre, pieces * per_piece);
      }
    } else {
      EXPECT_EQ(pre, 0u);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Policies, Architectures,
    ::testing::Combine(::testing::Values(Architecture::sort_first, Architecture::sort_middle_tiled,
                                         Architecture::sort_middle_interleaved, Architecture::sort_last),
                       ::testing::Values(1u, 2u, 4u, 16u, 64u)),
    [](const ::testing::TestParamInfo<Architectures::ParamType>& p) {
      std::string name = pom::distribution::architecture_name(std::get<0>(p.param));
      for (char& c : name)
        if (c == '-') c = '_';
      return name + "_n" + std::to_string(std::get<1>(p.param));
    });

// The masks of the screen-partitioned policies on hand-placed boxes.
TEST(ArchitectureRouting, TiledMasks) {
  using pom::distribution::TiledPolicy;
  TiledPolicy tiled(Architecture::sort_middle_tiled);
  tiled.begin_pass(4);
  // n = 4: tiles (tx, ty) -> tx + 2 ty mod 4.
  EXPECT_EQ(tiled.owners({0, 0, 31, 31}), 1u << 0);
  EXPECT_EQ(tiled.owners({30, 0, 33, 31}), (1u << 0) | (1u << 1));
  EXPECT_EQ(tiled.owners({0, 30, 31, 33}), (1u << 0) | (1u << 2));
  EXPECT_EQ(tiled.owners({31, 31, 32, 32}), 0xfu);
  EXPECT_EQ(tiled.owners({5, 5, 4, 4}), 0u);  // empty
  TiledPolicy interleaved(Architecture::sort_middle_interleaved);
  interleaved.begin_pass(4);
  EXPECT_EQ(interleaved.owners({0, 0, 1, 1}), 1u << 0);
  EXPECT_EQ(interleaved.owners({2, 0, 3, 1}), 1u << 1);
  EXPECT_EQ(interleaved.owners({0, 0, 3, 3}), 0xfu);
  interleaved.begin_pass(64);
  EXPECT_EQ(interleaved.owners({0, 0, 255, 255}), ~uint64_t(0));
}

// A large triangle over a 2-rasterizer sort-middle-tiled machine: the chain hops through
// the destinations of each piece in mask order, a stamp holding two tiles of one
// rasterizer (a checkerboard of tiles) is split in two, and barriers resume where the chain is.
TEST(ArchitectureRouting, BroadcastPiecesAreChainedAndBarriersResumeThere) {
  GeometryConfig config;
  Distributor d(2, pom::distribution::make_policy(Architecture::sort_middle_tiled, config));
  GeometryStage stage(config);
  VertexBuffer vb(1);
  vb.add_window(1, 1, 0.5f, 1, 100, 100);
  vb.add_window(99, 2, 0.5f, 1, 100, 100);
  vb.add_window(3, 99, 0.5f, 1, 100, 100);
  d.begin_pass();
  ASSERT_TRUE(stage.run_draw(vb.draw(Topology::triangle_list), full_state(100, 100), d).ok());
  d.barrier(rec::kRecordBarrierR, rec::kBarrierActionUser);
  ASSERT_TRUE(stage.run_draw(vb.draw(Topology::triangle_list), full_state(100, 100), d).ok());
  d.end_pass();
  const ChainWalk walk = follow_chain(d);
  ASSERT_TRUE(walk.ok) << walk.error;
  for (size_t i = 0; i < walk.packets.size(); ++i) ASSERT_EQ(walk.packets[i].sequence, i);
  EXPECT_EQ(d.barriers_r(), 1u);
  EXPECT_EQ(d.barriers_f(), 1u);
  uint64_t chain = 0, vertex_packets = 0;
  for (uint32_t r = 0; r < 2; ++r) {
    chain += d.counters(r).chain_next_r;
    vertex_packets += d.counters(r).vertex_packets;
    EXPECT_GT(d.counters(r).primitives, 0u) << "rasterizer " << r;
  }
  EXPECT_GT(chain, 0u);
  // Tile copies carry no vertex traffic: at most 3 vertex packets per piece copy routed.
  uint64_t routed = 0;
  for (uint32_t r = 0; r < 2; ++r) routed += d.counters(r).primitives;
  EXPECT_LE(vertex_packets, 3 * routed);
  EXPECT_LT(routed, walk.packets.size());  // the split made copies
  // The barrier's resume field names the stream the chain was in.
  for (uint32_t r = 0; r < 2; ++r)
    for (const Record& record : decode_stream(d.stream(r))) {
      if (record.type == rec::kRecordBarrierR) {
        EXPECT_LT(record.words[2], 2u);
      }
    }
}

}  // namespace
