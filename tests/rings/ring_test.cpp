// Rings of the network: layout and capacities per the paper's Table 2 division, canary
// checks, CPU producer/consumer semantics, and the GPU kernels' ring operations pumped in
// rounds through tiny and default-sized rings (back-pressure, order, canaries intact).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "check.h"
#include "commands.h"
#include "compute.h"
#include "gpu_context.h"
#include "pipeline.h"
#include "resources.h"
#include "ring_pump.comp.h"
#include "rings/ring_network.h"

namespace {

using pom::rings::RingNetwork;
using pom::rings::RingNetworkSpec;

RingNetwork make(const RingNetworkSpec& spec) {
  RingNetwork net;
  std::string error;
  EXPECT_TRUE(RingNetwork::create(spec, &net, &error)) << error;
  return net;
}

class RingLayout : public ::testing::TestWithParam<uint32_t> {};

TEST_P(RingLayout, FifosAreDividedAmongSourcesAndRingsDoNotOverlap) {
  const uint32_t n = GetParam();
  for (uint32_t entries : {1u, 7u, 256u, 4096u, 16384u}) {
    RingNetwork net = make({n, n, entries, 5});
    EXPECT_EQ(net.capacity(), std::max(1u, entries / n));
    EXPECT_EQ(net.ring_words() % 4, 0u) << "rings start 16-byte aligned";
    EXPECT_GE(net.ring_words(), 8 + net.capacity() * 5 + 4);
    EXPECT_EQ(net.ring_offset(n - 1, n - 1) + net.ring_words(), net.total_words());
    std::vector<uint32_t> words(net.total_words());
    net.initialize(words.data());
    EXPECT_TRUE(net.check(words.data()).empty());
  }
}

INSTANTIATE_TEST_SUITE_P(PipelineCounts, RingLayout, ::testing::Values(1u, 2u, 3u, 4u, 16u, 64u));

TEST(RingNetwork, RejectsEmptyAndOversizedNetworks) {
  RingNetwork net;
  std::string error;
  EXPECT_FALSE(RingNetwork::create({0, 1, 1, 1}, &net, &error));
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(RingNetwork::create({64, 64, 1u << 20, 4096}, &net, &error));
  EXPECT_NE(error.find("32-bit"), std::string::npos) << error;
}

TEST(RingNetwork, CanaryDamageIsReportedPerRing) {
  RingNetwork net = make({3, 2, 12, 3});
  std::vector<uint32_t> words(net.total_words());
  net.initialize(words.data());
  words[net.ring_offset(1, 0) + 2] = 0;  // head canary of ring 1->0
  // One word past ring 2->1's last entry: its tail canary.
  words[net.ring_offset(2, 1) + pom::records::kRingWordEntries + net.capacity() * 3] = 7;
  std::vector<std::string> problems = net.check(words.data());
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("ring 1->0"), std::string::npos) << problems[0];
  EXPECT_NE(problems[0].find("head canary"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("ring 2->1"), std::string::npos) << problems[1];
  EXPECT_NE(problems[1].find("tail canary"), std::string::npos) << problems[1];
}

TEST(RingNetwork, CpuPushStopsWhenFullAndPopsInOrderAcrossManyWraps) {
  for (uint32_t capacity : {1u, 3u, 4u, 5u}) {
    RingNetwork net = make({1, 1, capacity, 2});
    std::vector<uint32_t> words(net.total_words());
    net.initialize(words.data());
    uint32_t next_push = 0, next_pop = 0;
    for (int round = 0; round < 50; ++round) {
      // Produce until full, then consume a varying number of entries.
      for (;;) {
        uint32_t entry[2] = {next_push, ~next_push};
        if (!net.push(words.data(), 0, 0, entry)) break;
        ++next_push;
      }
      EXPECT_EQ(net.occupancy(words.data(), 0, 0), capacity);
      uint32_t take = 1 + round % capacity;
      for (uint32_t i = 0; i < take; ++i) {
        uint32_t entry[2];
        ASSERT_TRUE(net.pop(words.data(), 0, 0, entry));
        EXPECT_EQ(entry[0], next_pop);
        EXPECT_EQ(entry[1], ~next_pop);
        ++next_pop;
      }
    }
    uint32_t entry[2];
    while (net.pop(words.data(), 0, 0, entry)) EXPECT_EQ(entry[0], next_pop++);
    EXPECT_EQ(next_pop, next_push);
    EXPECT_TRUE(net.check(words.data()).empty());
  }
}

TEST(RingNetwork, ShortRecordsArePaddedAndLongOnesRefused) {
  RingNetwork net = make({1, 1, 2, 4});
  std::vector<uint32_t> words(net.total_words());
  net.initialize(words.data());
  const uint32_t record[5] = {1, 2, 3, 4, 5};
  EXPECT_FALSE(net.push_record(words.data(), 0, 0, record, 5)) << "longer than an entry";
  ASSERT_TRUE(net.push_record(words.data(), 0, 0, record, 2));
  uint32_t entry[4] = {9, 9, 9, 9};
  ASSERT_TRUE(net.pop(words.data(), 0, 0, entry));
  EXPECT_EQ(std::vector<uint32_t>(entry, entry + 4), (std::vector<uint32_t>{1, 2, 0, 0}));
  EXPECT_TRUE(net.check(words.data()).empty());
}

// --- GPU ------------------------------------------------------------------------------

struct PumpCase {
  uint32_t pipelines;
  uint32_t fifo_entries;  // per destination
  uint32_t max_stream;    // entries per ring, varied per ring below
};

class RingPump : public ::testing::TestWithParam<PumpCase> {};

TEST_P(RingPump, KernelsDrainEveryStreamInOrderThroughBoundedRings) {
  using namespace pom::harness;
  const PumpCase pc = GetParam();
  GpuContext ctx(ContextOptions{});
  RingNetwork net = make({pc.pipelines, pc.pipelines, pc.fifo_entries, 3});
  const uint32_t pairs = pc.pipelines * pc.pipelines;
  std::vector<uint32_t> totals(pairs);
  for (uint32_t p = 0; p < pairs; ++p) totals[p] = (p * 37 + 11) % (pc.max_stream + 1);  // some empty streams
  const uint32_t longest = *std::max_element(totals.begin(), totals.end());
  const uint32_t log_stride = longest + 1;

  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  Buffer rings = create_buffer(ctx, sizeof(uint32_t) * net.total_words(), usage);
  net.initialize(static_cast<uint32_t*>(rings.mapped));
  Buffer sent = create_buffer(ctx, sizeof(uint32_t) * pairs, usage);
  Buffer total = create_buffer_from(ctx, usage, totals);
  Buffer log = create_buffer(ctx, sizeof(uint32_t) * pairs * log_stride, usage);

  VkDescriptorPool pool = create_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4}}, 1);
  StorageKernel pump = create_storage_kernel(ctx, pool, ring_pump_comp_spv,
                                             {rings.buffer, sent.buffer, total.buffer, log.buffer},
                                             {0, pairs, net.ring_words(), log_stride});

  // Every round moves at least one entry of every unfinished stream, at most a ring's
  // capacity: the stream needs ceil(length / capacity) rounds; one more must change nothing.
  const uint32_t rounds = (longest + net.capacity() - 1) / net.capacity() + 1;
  const uint32_t groups = (pairs + 63) / 64;
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT,
                            VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};
    for (uint32_t r = 0; r < rounds; ++r) {
      for (uint32_t mode = 0; mode < 2; ++mode) {
        pump.push[0] = mode;  // produce, then consume
        pump.record(cmd, groups);
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1,
                             &barrier, 0, nullptr, 0, nullptr);
      }
    }
  });

  EXPECT_EQ(net.check(static_cast<const uint32_t*>(rings.mapped)), std::vector<std::string>{});
  const auto* logged = static_cast<const uint32_t*>(log.mapped);
  const auto* sent_counts = static_cast<const uint32_t*>(sent.mapped);
  for (uint32_t p = 0; p < pairs; ++p) {
    ASSERT_EQ(sent_counts[p], totals[p]) << "ring " << p << " not fully produced";
    ASSERT_EQ(logged[p * log_stride], totals[p]) << "ring " << p << " not fully consumed";
    for (uint32_t k = 0; k < totals[p]; ++k)
      ASSERT_EQ(logged[p * log_stride + 1 + k], p * 100003u + k * 7u + 1u) << "ring " << p << " entry " << k;
    EXPECT_EQ(net.occupancy(static_cast<const uint32_t*>(rings.mapped), p / pc.pipelines, p % pc.pipelines), 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Sizes, RingPump,
    ::testing::Values(PumpCase{1, 1, 40}, PumpCase{2, 2, 45}, PumpCase{4, 12, 61}, PumpCase{4, 16, 200},
                      PumpCase{16, 16, 33}, PumpCase{16, 16384, 300}, PumpCase{64, 64, 9}),
    [](const ::testing::TestParamInfo<PumpCase>& param_info) {
      return "n" + std::to_string(param_info.param.pipelines) + "_fifo" + std::to_string(param_info.param.fifo_entries) +
             "_stream" + std::to_string(param_info.param.max_stream);
    });

}  // namespace
