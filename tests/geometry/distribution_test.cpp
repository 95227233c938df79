// The distribution processor: following the NextR chain from the first block visits
// every primitive packet exactly once and in API order, for n = 1, 2, 3, 4, 16, 64
// rasterizers and random draws (fixed seeds) mixing small, large, clipped and culled
// triangles, lines and points, with state broadcasts and barriers between draws; block
// limits are never exceeded; NextR goes round-robin; traffic is counted in the paper's
// units.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "test_support.h"

namespace {

using namespace pom::geometry;
using namespace pom::test;
using pom::distribution::Distributor;
using pom::distribution::PomegranatePolicy;
using pom::distribution::PrimitiveSummary;
using pom::distribution::RouteSink;
namespace rec = pom::records;

// Wraps Pomegranate's policy and records the blocks it forms.
class RecordingPolicy final : public pom::distribution::DistributionPolicy, private RouteSink {
 public:
  explicit RecordingPolicy(const GeometryConfig& config) : inner_(config) {}
  const char* name() const override { return "recording"; }
  void begin_pass(uint32_t n) override {
    inner_.begin_pass(n);
    blocks.assign(1, {});
  }
  uint64_t route(const PrimitiveSummary& prim, RouteSink& sink) override {
    outer_ = &sink;
    const uint64_t mask = inner_.route(prim, *this);
    blocks.back().push_back(prim.estimated_fragments);
    return mask;
  }
  uint32_t current() const override { return inner_.current(); }
  std::vector<std::vector<uint32_t>> blocks;  // estimated fragments of each block's pieces

 private:
  void end_block(uint32_t from, uint32_t next) override {
    outer_->end_block(from, next);
    blocks.emplace_back();
  }
  PomegranatePolicy inner_;
  RouteSink* outer_ = nullptr;
};

struct RandomPass {
  std::vector<VertexBuffer> buffers;
  uint32_t draws = 0;
};

// Builds and runs a random pass of several draws; returns the distributor.
void run_random_pass(std::mt19937& rng, Distributor& d, GeometryStage& stage, uint32_t width,
                     uint32_t height, uint32_t* draws_out) {
  std::uniform_real_distribution<float> pos(-0.2f * width, 1.2f * width);
  std::uniform_real_distribution<float> jitter(-3.0f, 3.0f);
  d.begin_pass();
  const uint32_t draws = 2 + rng() % 5;
  for (uint32_t di = 0; di < draws; ++di) {
    const uint32_t state_payload[2] = {di, 7};
    ASSERT_TRUE(d.broadcast_state(rec::kStatePipeline, state_payload, 2));
    if (rng() % 3 == 0) d.barrier(rec::kRecordBarrierF, rec::kBarrierActionClear, di);
    if (rng() % 4 == 0) d.barrier(rec::kRecordBarrierR, rec::kBarrierActionUser, di);
    const uint32_t kind = rng() % 4;
    VertexBuffer vb(1 + rng() % 3);
    const Topology topology = kind == 0   ? Topology::point_list
                              : kind == 1 ? Topology::line_strip
                              : kind == 2 ? Topology::triangle_strip
                                          : Topology::triangle_list;
    const uint32_t count = 3 + rng() % 200;
    float cx = pos(rng), cy = pos(rng);
    for (uint32_t i = 0; i < count; ++i) {
      const bool big = rng() % 10 == 0;
      if (big) {
        cx = pos(rng);
        cy = pos(rng);
      } else {
        cx += jitter(rng);
        cy += jitter(rng);
      }
      vb.add_window(cx, cy, 0.5f, 1.0f + float(rng() % 3), width, height);
      vb.vertex(i)[rec::kVertexWordPointSize] = float(1 + rng() % 90);
    }
    RasterState s = full_state(width, height);
    s.cull_mode = rng() % 2 ? CullMode::back : CullMode::none;
    s.line_width = float(1 + rng() % 4);
    const Status st = stage.run_draw(vb.draw(topology), s, d);
    ASSERT_TRUE(st.ok()) << st.message;
  }
  d.end_pass();
  *draws_out = draws;
}

class NextRChain : public ::testing::TestWithParam<std::tuple<uint32_t, uint32_t>> {};

TEST_P(NextRChain, VisitsEveryPrimitiveOnceInApiOrder) {
  const uint32_t n = std::get<0>(GetParam());
  const uint32_t seed = std::get<1>(GetParam());
  std::mt19937 rng(seed * 7919 + n);
  GeometryConfig config;
  auto policy = std::make_unique<RecordingPolicy>(config);
  RecordingPolicy* recording = policy.get();
  Distributor d(n, std::move(policy));
  GeometryStage stage(config);
  for (int pass = 0; pass < 3; ++pass) {
    uint32_t draws = 0;
    run_random_pass(rng, d, stage, 157 + rng() % 200, 93 + rng() % 150, &draws);
    if (HasFatalFailure()) return;
    const ChainWalk walk = follow_chain(d);
    ASSERT_TRUE(walk.ok) << walk.error;
    // Every packet in the streams is visited, exactly once, in sequence (= API) order.
    uint64_t in_streams = 0;
    for (uint32_t r = 0; r < n; ++r)
      for (const Record& rec : decode_stream(d.stream(r)))
        in_streams += rec.type == rec::kRecordPrimitive;
    ASSERT_EQ(walk.packets.size(), in_streams);
    ASSERT_EQ(walk.packets.size(), d.packets_in_pass());
    for (size_t i = 0; i < walk.packets.size(); ++i) ASSERT_EQ(walk.packets[i].sequence, i);
    // Each copy of a state broadcast reaches every stream.
    for (uint32_t r = 0; r < n; ++r) EXPECT_EQ(d.counters(r).state_commands, draws);
    // Blocks: the chain's blocks are the policy's blocks, and the limits hold.
    ASSERT_EQ(walk.blocks_primitives.size(), recording->blocks.size());
    for (size_t b = 0; b < recording->blocks.size(); ++b) {
      const auto& block = recording->blocks[b];
      EXPECT_EQ(walk.blocks_primitives[b], block.size());
      EXPECT_LE(block.size(), kTriangleLimit);
      uint64_t fragments = 0;
      for (uint32_t f : block) fragments += f;
      EXPECT_LE(fragments, kFragmentLimit);
      if (b + 1 < recording->blocks.size()) {
        EXPECT_GE(block.size(), 1u);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Pipelines, NextRChain,
                         ::testing::Combine(::testing::Values(1u, 2u, 3u, 4u, 16u, 64u),
                                            ::testing::Values(1u, 2u, 3u)),
                         [](const ::testing::TestParamInfo<NextRChain::ParamType>& p) {
                           return "n" + std::to_string(std::get<0>(p.param)) + "_seed" +
                                  std::to_string(std::get<1>(p.param));
                         });

TEST(Distribution, NextRGoesRoundRobin) {
  for (uint32_t n : {1u, 3u, 16u}) {
    VertexBuffer vb(1);
    for (int i = 0; i < 500; ++i)
      vb.add_window(10 + float(i % 50), 10 + float(i / 50), 0.5f, 1, 100, 100);
    const DrawResult r = run_one_draw(vb.draw(Topology::triangle_strip), full_state(100, 100), n);
    ASSERT_TRUE(r.walk.ok);
    for (uint32_t s = 0; s < n; ++s)
      for (const Record& rec : decode_stream(r.distributor->stream(s)))
        if (rec.type == rec::kRecordNextR) {
          EXPECT_EQ(rec.words[1], (s + 1) % n);
        }
  }
}

TEST(Distribution, LimitsAreConfigurable) {
  GeometryConfig config;
  config.triangle_limit = 3;
  config.fragment_limit = 50;
  auto policy = std::make_unique<RecordingPolicy>(config);
  RecordingPolicy* recording = policy.get();
  Distributor d(5, std::move(policy));
  GeometryStage stage(config);
  d.begin_pass();
  VertexBuffer vb(1);
  std::mt19937 rng(5);
  for (int i = 0; i < 300; ++i)
    vb.add_window(float(rng() % 120), float(rng() % 80), 0.5f, 1, 120, 80);
  ASSERT_TRUE(stage.run_draw(vb.draw(Topology::triangle_list), full_state(120, 80), d).ok());
  d.end_pass();
  ASSERT_TRUE(follow_chain(d).ok);
  size_t blocks_with_big_piece = 0;
  for (const auto& block : recording->blocks) {
    EXPECT_LE(block.size(), 3u);
    uint64_t f = 0;
    for (uint32_t e : block) f += e;
    if (block.size() == 1 && f > 50) {
      ++blocks_with_big_piece;  // a lone piece may exceed
    } else {
      EXPECT_LE(f, 50u);
    }
  }
  EXPECT_GT(recording->blocks.size(), 50u);
  (void)blocks_with_big_piece;
}

TEST(Distribution, VertexPacketsReuseMeshVerticesInsideABlock) {
  // A strip of 40 small triangles to one rasterizer: blocks of 16; the first triangle of
  // a block sends 3 vertex packets, the others 1 (the two shared vertices were sent).
  VertexBuffer vb(1);
  for (int i = 0; i < 42; ++i)
    vb.add_window(5 + float(i) * 0.7f, 5 + float(i % 2) * 0.8f, 0.5f, 1, 64, 64);
  const DrawResult r = run_one_draw(vb.draw(Topology::triangle_strip), full_state(64, 64), 1);
  ASSERT_TRUE(r.walk.ok);
  const auto& c = r.distributor->counters(0);
  ASSERT_EQ(c.primitives, 40u);
  // 40 primitives in blocks of 16, 16, 8 (fragment limit not reached).
  EXPECT_EQ(c.next_r, 2u);
  EXPECT_EQ(c.vertex_packets, 3u * 3 + 37u * 1);
  EXPECT_EQ(c.vertex_flits, 2 * c.vertex_packets);
  EXPECT_EQ(c.next_r_flits, c.next_r);
  EXPECT_EQ(c.barrier_flits, 1u);  // the end of the pass
  uint64_t words = 0;
  for (const Record& rec : decode_stream(r.distributor->stream(0))) words += rec.size;
  EXPECT_EQ(c.ring_words, words);
}

TEST(Distribution, BarriersAndStatesReachEveryStream) {
  auto d = make_distributor(4);
  d->begin_pass();
  const uint32_t payload[3] = {1, 2, 3};
  EXPECT_TRUE(d->broadcast_state(rec::kStateDynamic, payload, 3));
  EXPECT_FALSE(d->broadcast_state(rec::kStateDynamic, payload, rec::kStateMaxPayloadWords + 1));
  d->barrier(rec::kRecordBarrierF, rec::kBarrierActionQueryBegin, 9);
  d->end_pass();
  for (uint32_t r = 0; r < 4; ++r) {
    const auto records = decode_stream(d->stream(r));
    ASSERT_EQ(records.size(), 3u);
    EXPECT_EQ(records[0].type, rec::kRecordState);
    EXPECT_EQ(records[0].words[1], rec::kStateDynamic);
    EXPECT_EQ(records[0].words[4], 3u);
    EXPECT_EQ(records[1].type, rec::kRecordBarrierF);
    EXPECT_EQ(records[1].words[3], rec::kBarrierActionQueryBegin);
    EXPECT_EQ(records[1].words[4], 9u);
    EXPECT_EQ(records[1].words[2], d->first_rasterizer());  // resume where the chain is
    EXPECT_EQ(records[2].words[3], rec::kBarrierActionEndOfPass);
    EXPECT_EQ(d->counters(r).state_flits, rec::pom_state_command_flits(3));
  }
  const ChainWalk walk = follow_chain(*d);
  EXPECT_TRUE(walk.ok) << walk.error;
  EXPECT_EQ(walk.barriers, 2u);
}

TEST(Distribution, StateCanBeBracketedByBarriers) {
  auto d = make_distributor(3);
  GeometryStage stage;
  VertexBuffer vb(1);
  for (int i = 0; i < 90; ++i)
    vb.add_window(3 + float(i % 30), 3 + float(i / 30) * 3, 0.5f, 1, 40, 20);
  d->begin_pass();
  ASSERT_TRUE(stage.run_draw(vb.draw(Topology::triangle_strip), full_state(40, 20), *d).ok());
  const uint32_t payload = 5;
  EXPECT_FALSE(d->broadcast_state(rec::kStateUser, &payload, 1, rec::kRecordNextR));
  EXPECT_TRUE(d->broadcast_state(rec::kStateUser, &payload, 1, rec::kRecordBarrierR));
  ASSERT_TRUE(stage.run_draw(vb.draw(Topology::triangle_strip), full_state(40, 20), *d).ok());
  d->end_pass();
  for (uint32_t r = 0; r < 3; ++r) {
    const auto records = decode_stream(d->stream(r));
    size_t state_at = 0;
    for (size_t i = 0; i < records.size(); ++i)
      if (records[i].type == rec::kRecordState) state_at = i;
    ASSERT_GT(state_at, 0u);
    EXPECT_EQ(records[state_at - 1].type, rec::kRecordBarrierR);
    EXPECT_EQ(records[state_at + 1].type, rec::kRecordBarrierR);
  }
  const ChainWalk walk = follow_chain(*d);
  ASSERT_TRUE(walk.ok) << walk.error;
  EXPECT_EQ(walk.barriers, 3u);
  for (size_t i = 0; i < walk.packets.size(); ++i) ASSERT_EQ(walk.packets[i].sequence, i);
}

TEST(Distribution, RoundRobinPositionCarriesAcrossPasses) {
  auto d = make_distributor(4);
  GeometryStage stage;
  VertexBuffer vb(1);
  for (int i = 0; i < 60; ++i)
    vb.add_window(3 + float(i % 20), 3 + float(i / 20) * 3, 0.5f, 1, 32, 32);
  d->begin_pass();
  ASSERT_TRUE(stage.run_draw(vb.draw(Topology::triangle_strip), full_state(32, 32), *d).ok());
  d->end_pass();
  const uint32_t last = d->policy().current();
  d->begin_pass();
  EXPECT_EQ(d->first_rasterizer(), last);
  d->end_pass();
  EXPECT_TRUE(follow_chain(*d).ok);
}

}  // namespace
