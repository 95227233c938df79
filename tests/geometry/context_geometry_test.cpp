// The contexts' geometry units (geometry/context_geometry.h) and the replay of their
// blocks into one distributor (Distributor::append_block): each unit, on its own thread,
// cuts every draw into exactly the blocks a fresh serial stage would (16 primitives /
// 4096 fragments, a new block at each draw), with the same packets; and the blocks of
// several contexts, replayed interleaved, form one NextR chain that visits every packet
// once, in replay order, each block on the rasterizer its context chose.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "geometry/context_geometry.h"
#include "test_support.h"

namespace pom::test {
namespace {

using namespace pom::geometry;

constexpr uint32_t kSize = 256;

// Triangles of 1-40 pixels a side, some large enough to fill blocks by fragments.
VertexBuffer random_triangles(std::mt19937& rng, uint32_t count) {
  VertexBuffer vb;
  std::uniform_real_distribution<float> pos(2.0f, kSize - 44.0f), side(1.0f, 40.0f);
  for (uint32_t t = 0; t < count; ++t) {
    const float x = pos(rng), y = pos(rng);
    vb.add_window(x, y, 0.5f, 1.0f, kSize, kSize);
    vb.add_window(x + side(rng), y + 0.5f, 0.5f, 1.0f, kSize, kSize);
    vb.add_window(x + 0.3f, y + side(rng), 0.5f, 1.0f, kSize, kSize);
  }
  return vb;
}

std::vector<uint32_t> payload(const uint32_t* words, uint32_t size) {
  std::vector<uint32_t> out(words, words + size);
  out[rec::kPrimWordSequence] = 0;  // renumbered by the replaying distributor
  return out;
}

TEST(ContextGeometry, BlocksMatchTheSerialStageAndReplayAsOneChain) {
  constexpr uint32_t kContexts = 3, kDraws = 4, kRasterizers = 4;
  std::mt19937 rng(7);
  std::vector<VertexBuffer> buffers;  // context c's draw k is buffers[c * kDraws + k]
  for (uint32_t i = 0; i < kContexts * kDraws; ++i) buffers.push_back(random_triangles(rng, 1 + rng() % 90));
  const RasterState state = full_state(kSize, kSize);

  std::vector<DrawGeometry> results(buffers.size());
  std::vector<std::unique_ptr<ContextGeometry>> units;  // they hold the blocks' words
  {
    for (uint32_t c = 0; c < kContexts; ++c)
      units.push_back(std::make_unique<ContextGeometry>(kRasterizers, GeometryConfig{}, &results));
    for (uint32_t k = 0; k < kDraws; ++k)
      for (uint32_t c = 0; c < kContexts; ++c) {
        const uint32_t slot = c * kDraws + k;
        GeometryCall call;
        call.vertices = buffers[slot].words;
        call.instance_count = 1;
        call.input = buffers[slot].draw(Topology::triangle_list);
        call.raster = state;
        units[c]->add_call(slot, std::move(call));
        units[c]->end_draw(slot);
      }
    for (auto& u : units) u->finish();
  }

  // Each draw against a fresh serial stage and distributor.
  uint32_t multi_block_draws = 0, fragment_limited_blocks = 0;
  for (uint32_t slot = 0; slot < buffers.size(); ++slot) {
    SCOPED_TRACE("draw slot " + std::to_string(slot));
    const DrawResult serial = run_one_draw(buffers[slot].draw(Topology::triangle_list), state, kRasterizers);
    ASSERT_TRUE(serial.status.ok() && results[slot].status.ok());
    ASSERT_TRUE(serial.walk.ok) << serial.walk.error;
    const DrawGeometry& g = results[slot];
    ASSERT_EQ(g.blocks.size(), serial.walk.blocks_primitives.size());
    for (size_t b = 0; b < g.blocks.size(); ++b) {
      EXPECT_EQ(g.blocks[b].packets, serial.walk.blocks_primitives[b]);
      fragment_limited_blocks += b + 1 < g.blocks.size() && g.blocks[b].packets < 16;
    }
    multi_block_draws += g.blocks.size() > 1;
    ASSERT_EQ(g.packets.size(), serial.walk.packets.size());
    for (size_t i = 0; i < g.packets.size(); ++i)
      EXPECT_EQ(payload(g.words.data() + g.packets[i].offset, g.packets[i].words),
                payload(serial.walk.packets[i].words, serial.walk.packets[i].size));
    EXPECT_EQ(g.input_primitives, serial.counters.input_primitives);
  }

  EXPECT_GT(multi_block_draws, 3u);
  EXPECT_GT(fragment_limited_blocks, 0u) << "some blocks should end at the 4096-fragment limit";

  // Replay one block at a time, round robin over the contexts (as the sequencer does at
  // n = 1), and follow the chain.
  struct Replayed {
    uint32_t slot, block;
  };
  std::vector<Replayed> order;
  std::vector<uint32_t> next_draw(kContexts, 0), next_block(kContexts, 0);
  for (bool more = true; more;) {
    more = false;
    for (uint32_t c = 0; c < kContexts; ++c) {
      while (next_draw[c] < kDraws && next_block[c] == results[c * kDraws + next_draw[c]].blocks.size()) {
        ++next_draw[c];
        next_block[c] = 0;
      }
      if (next_draw[c] == kDraws) continue;
      order.push_back({c * kDraws + next_draw[c], next_block[c]++});
      more = true;
    }
  }
  auto merged = make_distributor(kRasterizers);
  merged->begin_pass();
  std::vector<std::vector<uint32_t>> expected;
  std::vector<uint32_t> expected_rasterizer;
  for (const Replayed& r : order) {
    const DrawGeometry& g = results[r.slot];
    const GeometryBlock& block = g.blocks[r.block];
    merged->append_block(block.rasterizer, g.words.data(), g.packets.data() + block.first_packet, block.packets);
    for (uint32_t i = 0; i < block.packets; ++i) {
      const distribution::LoggedPacket& p = g.packets[block.first_packet + i];
      expected.push_back(payload(g.words.data() + p.offset, p.words));
      expected_rasterizer.push_back(block.rasterizer);
    }
  }
  merged->end_pass();
  const ChainWalk walk = follow_chain(*merged);
  ASSERT_TRUE(walk.ok) << walk.error;
  ASSERT_EQ(walk.packets.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(payload(walk.packets[i].words, walk.packets[i].size), expected[i]) << "packet " << i;
    EXPECT_EQ(walk.packets[i].rasterizer, expected_rasterizer[i]) << "packet " << i;
    EXPECT_EQ(walk.packets[i].sequence, i) << "sequence numbers follow the chain";
  }
  EXPECT_EQ(walk.blocks_primitives.size(), order.size()) << "one block per replayed block";
  uint64_t primitives = 0;
  for (uint32_t r = 0; r < kRasterizers; ++r) primitives += merged->counters(r).primitives;
  EXPECT_EQ(primitives, expected.size());
}

}  // namespace
}  // namespace pom::test
