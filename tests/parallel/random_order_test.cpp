// Random constraint graphs as images (fixed seeds). Contexts draw small overlapping
// half-transparent triangles blended over each other (alpha "over" does not commute, so
// every pixel records the order of the triangles that cover it), ordered only by random
// barriers and semaphores (tests/sequencer/random_program.h). Through the layer in
// pomegranate mode the statistics report the order in which the rasterizers executed the
// contexts' blocks ("parallel"."order"); the independent checker
// (tests/sequencer/order_checker.h) must accept that order against the program, every
// block being the 16 triangles the distribution processor puts in one; and lavapipe,
// without the layer, drawing the triangles serially in that order (block by block) must
// give the identical image. Draws the constraints leave free may be interleaved in any
// way: the test holds the layer to the one it says it chose.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "order_checker.h"
#include "parallel_workload.h"
#include "random_program.h"

namespace {

using namespace pom::paralleltest;
using pom::seq::ContextOp;
using pom::seq::OpKind;
using pom::seq::ParallelProgram;

constexpr uint32_t kSize = 64;
constexpr uint32_t kBlockTriangles = 16;  // the distribution processor's triangle limit

// One context's draws: draw k is triangles [first[k], first[k] + count[k]) of its buffer.
struct ContextDraws {
  std::vector<ColorVertex> vertices;
  std::vector<uint32_t> first, count;
};

struct RandomScene {
  ParallelProgram program;  // work ops are the draws, with their expected block counts
  std::vector<ContextDraws> draws;
};

// Small triangles (at most 10x10 pixels, so 16 of them stay far below the 4096-fragment
// block limit and a draw of T triangles is exactly ceil(T / 16) blocks), never culled or
// clipped, half transparent, random colours.
void add_triangles(std::mt19937& rng, uint32_t count, std::vector<ColorVertex>* out) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const float pixel = 2.0f / kSize;
  for (uint32_t t = 0; t < count; ++t) {
    // Inside the viewport with a margin: a clipped triangle would become several.
    const float x = -0.9f + 1.4f * unit(rng), y = -0.9f + 1.4f * unit(rng);
    const float w = (4 + 6 * unit(rng)) * pixel, h = (4 + 6 * unit(rng)) * pixel;
    const float r = unit(rng), g = unit(rng), b = unit(rng);
    const float skew = (unit(rng) - 0.5f) * 2 * pixel;
    out->push_back({x, y, 0.5f, r, g, b, 0.5f});
    out->push_back({x + w, y + skew, 0.5f, r, g, b, 0.5f});
    out->push_back({x + skew, y + h, 0.5f, r, g, b, 0.5f});
  }
}

// The random program with each work op of b blocks (b > 0) turned into a draw of
// 16(b-1) + 1..16 triangles; work ops of no blocks are left out.
RandomScene make_scene(uint32_t seed, uint32_t contexts) {
  std::mt19937 rng(seed);
  const ParallelProgram generated = pomtest::random_program(rng, contexts);
  RandomScene scene;
  scene.program.barrier_counts = generated.barrier_counts;
  scene.program.semaphore_initial = generated.semaphore_initial;
  scene.program.contexts.resize(contexts);
  scene.draws.resize(contexts);
  for (uint32_t c = 0; c < contexts; ++c) {
    for (const ContextOp& op : generated.contexts[c]) {
      if (op.kind == OpKind::work && op.blocks == 0) continue;
      scene.program.contexts[c].push_back(op);
      if (op.kind != OpKind::work) continue;
      ContextDraws& d = scene.draws[c];
      const uint32_t triangles = kBlockTriangles * (op.blocks - 1) + 1 + rng() % kBlockTriangles;
      d.first.push_back(static_cast<uint32_t>(d.vertices.size() / 3));
      d.count.push_back(triangles);
      add_triangles(rng, triangles, &d.vertices);
    }
    if (scene.draws[c].vertices.empty()) add_triangles(rng, 1, &scene.draws[c].vertices);  // a buffer to bind
  }
  return scene;
}

struct SceneObjects {
  RenderTarget target;
  VkPipeline pipeline = VK_NULL_HANDLE;
  std::vector<Buffer> buffers;
};

SceneObjects create_objects(GpuContext& ctx, const RandomScene& scene) {
  SceneObjects o;
  o.target = create_render_target(ctx, kSize, kSize);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  o.pipeline = color_vertex_pipeline(ctx, layout, kSize, kSize)
                   .render_pass(o.target.render_pass)
                   .blend(alpha_over_blend())
                   .build(ctx);
  for (const ContextDraws& d : scene.draws)
    o.buffers.push_back(create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, d.vertices));
  return o;
}

void bind(VkCommandBuffer cmd, const SceneObjects& o, uint32_t context) {
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &o.buffers[context].buffer, &offset);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, o.pipeline);
}

// The scene as parallel contexts through the layer.
SceneOutput render_parallel(const RandomScene& scene) {
  GpuContext ctx(layer_with_parallel_api());
  SceneObjects o = create_objects(ctx, scene);
  const ParallelApiFunctions f = ParallelApiFunctions::load(ctx.device());
  POM_CHECK(f.complete(), "VK_POMEGRANATE_parallel_api is enabled but its functions are missing");
  std::vector<VkGraphicsBarrierPOM> barriers;
  std::vector<VkGraphicsSemaphorePOM> semaphores;
  for (uint32_t count : scene.program.barrier_counts) {
    VkGraphicsBarrierCreateInfoPOM info{VK_STRUCTURE_TYPE_GRAPHICS_BARRIER_CREATE_INFO_POM};
    info.count = count;
    barriers.emplace_back();
    POM_CHECK_VK(f.create_barrier(ctx.device(), &info, nullptr, &barriers.back()));
  }
  for (uint32_t initial : scene.program.semaphore_initial) {
    VkGraphicsSemaphoreCreateInfoPOM info{VK_STRUCTURE_TYPE_GRAPHICS_SEMAPHORE_CREATE_INFO_POM};
    info.initialCount = initial;
    semaphores.emplace_back();
    POM_CHECK_VK(f.create_semaphore(ctx.device(), &info, nullptr, &semaphores.back()));
  }
  std::vector<VkCommandBuffer> cbs;
  for (uint32_t c = 0; c < scene.program.contexts.size(); ++c) {
    VkCommandBuffer cmd = allocate_command_buffer(ctx);
    begin_command_buffer(cmd);
    begin_render_pass(cmd, o.target);
    bind(cmd, o, c);
    uint32_t draw = 0;
    for (const ContextOp& op : scene.program.contexts[c]) {
      switch (op.kind) {
        case OpKind::work: {
          const ContextDraws& d = scene.draws[c];
          vkCmdDraw(cmd, 3 * d.count[draw], 1, 3 * d.first[draw], 0);
          ++draw;
          break;
        }
        case OpKind::barrier: f.cmd_barrier(cmd, barriers[op.object]); break;
        case OpKind::semaphore_p: f.cmd_p(cmd, semaphores[op.object]); break;
        case OpKind::semaphore_v: f.cmd_v(cmd, semaphores[op.object]); break;
      }
    }
    vkCmdEndRenderPass(cmd);
    end_command_buffer(cmd);
    cbs.push_back(cmd);
  }
  VkParallelContextsSubmitInfoPOM parallel{VK_STRUCTURE_TYPE_PARALLEL_CONTEXTS_SUBMIT_INFO_POM};
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.pNext = &parallel;
  submit.commandBufferCount = static_cast<uint32_t>(cbs.size());
  submit.pCommandBuffers = cbs.data();
  POM_CHECK_VK(vkQueueSubmit(ctx.queue(), 1, &submit, VK_NULL_HANDLE));
  POM_CHECK_VK(vkQueueWaitIdle(ctx.queue()));
  SceneOutput out = read_target(ctx, o.target);
  for (VkGraphicsBarrierPOM b : barriers) f.destroy_barrier(ctx.device(), b, nullptr);
  for (VkGraphicsSemaphorePOM s : semaphores) f.destroy_semaphore(ctx.device(), s, nullptr);
  ctx.shutdown();  // the layer writes its statistics
  return out;
}

// The triangles natively, serially, in the order of `runs`: each run is blocks
// [first, first + n) of a context's draw, 16 triangles a block.
SceneOutput render_serial(const RandomScene& scene, const std::vector<pomtest::BlockRun>& runs) {
  GpuContext ctx(ContextOptions{});
  SceneObjects o = create_objects(ctx, scene);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, o.target);
    for (const pomtest::BlockRun& r : runs) {
      const ContextDraws& d = scene.draws[r.ctx];
      const uint32_t first = r.first_block * kBlockTriangles;
      const uint32_t count = std::min(d.count[r.work] - first, r.blocks * kBlockTriangles);
      bind(cmd, o, r.ctx);
      vkCmdDraw(cmd, 3 * count, 1, 3 * (d.first[r.work] + first), 0);
    }
    vkCmdEndRenderPass(cmd);
  });
  SceneOutput out = read_target(ctx, o.target);
  ctx.shutdown();
  return out;
}

bool pomegranate_mode() {
  const char* mode = std::getenv("POMEGRANATE_MODE");
  return mode && std::string(mode) == "pomegranate";
}

// The statistics file of this process; set before the first layered instance, since the
// layer reads its settings once per process.
std::string statistics_path() {
  if (const char* p = std::getenv("POMEGRANATE_STATS")) return p;
  const char* artifacts = std::getenv("POMEGRANATE_TEST_ARTIFACTS");
  const std::string dir = artifacts ? artifacts : "/tmp";
  std::error_code ignored;
  std::filesystem::create_directories(dir, ignored);
  const std::string path = dir + "/parallel-order-" + std::to_string(getpid()) + ".json";
  setenv("POMEGRANATE_STATS", path.c_str(), 1);
  return path;
}

class RandomOrder : public ::testing::TestWithParam<uint32_t> {};

TEST_P(RandomOrder, ExecutedBlockOrderIsValidAndIsThePicture) {
  if (!pomegranate_mode()) GTEST_SKIP() << "the block order exists where the layer renders the pass";
  const std::string stats = statistics_path();
  const uint32_t seed = GetParam();
  const uint32_t contexts = 2 + seed % 5;
  const RandomScene scene = make_scene(seed, contexts);
  ASSERT_TRUE(pomtest::stuck_contexts(scene.program).empty());

  const SceneOutput layered = render_parallel(scene);
  std::ifstream file(stats);
  ASSERT_TRUE(file) << "no statistics at " << stats;
  const nlohmann::json doc = nlohmann::json::parse(file);
  const nlohmann::json* parallel = nullptr;
  for (const nlohmann::json& pass : doc.at("render_passes"))
    if (pass.contains("parallel")) {
      ASSERT_EQ(pass.at("rendered_by"), "layer") << pass.dump();
      parallel = &pass.at("parallel");
    }
  ASSERT_NE(parallel, nullptr) << "no parallel pass in the statistics";
  ASSERT_EQ(parallel->at("granularity"), "block");
  std::vector<pomtest::BlockRun> runs;
  const char* pipelines_text = std::getenv("POMEGRANATE_PIPELINES");
  const uint32_t pipelines = pipelines_text ? static_cast<uint32_t>(std::atoi(pipelines_text)) : 4;
  uint64_t split_draws = 0;  // runs that are a strict part of their draw
  for (const nlohmann::json& r : parallel->at("order")) {
    runs.push_back({r.at(0).get<uint32_t>(), r.at(1).get<uint32_t>(), r.at(2).get<uint32_t>(), r.at(3).get<uint32_t>()});
    EXPECT_LE(runs.back().blocks, pipelines) << "a context ran past one NextR per rasterizer";
    const ContextDraws& d = scene.draws.at(runs.back().ctx);
    ASSERT_LT(runs.back().work, d.count.size());
    split_draws += runs.back().blocks * kBlockTriangles < d.count[runs.back().work];
  }
  EXPECT_EQ(pomtest::check_block_order(scene.program, runs), "");
  if (pipelines == 1) {
    EXPECT_GT(split_draws, 0u) << "with one pipeline every multi-block draw yields between blocks";
  }
  EXPECT_EQ(parallel->at("sequencer").at("execute").get<uint64_t>(), parallel->at("sequencer").at("yield").get<uint64_t>());

  const SceneOutput serial = render_serial(scene, runs);
  const OutputComparison comparison = compare_outputs(serial, layered, "RandomOrder_" + std::to_string(seed));
  EXPECT_TRUE(comparison.identical()) << "the layer's picture is not the serial rendering of its own block order; "
                                      << "pictures in " << comparison.artifact_directory;
}

// Two render pass instances per context are two merged passes, the k-th instances of all
// contexts in the k-th: the statistics must show the opaque draws (0-2 of each context)
// in the first and the transparent ones (3-4) in the second, each pass rendered by the
// layer at block granularity. (The picture alone cannot tell: the second pass loads the
// first's.)
TEST(ParallelInstances, TheKthInstancesFormTheKthMergedPass) {
  if (!pomegranate_mode()) GTEST_SKIP() << "the statistics exist where the layer renders the pass";
  const std::string stats = statistics_path();
  constexpr uint32_t kContexts = 4;
  const ParallelWorkload w = figure4_two_passes_workload(kContexts);
  {
    GpuContext ctx(layer_with_parallel_api());
    WorkloadObjects objects = create_workload_objects(ctx, w);
    ASSERT_EQ(submit_parallel(ctx, objects, w), VK_SUCCESS);
    ctx.shutdown();
  }
  std::ifstream file(stats);
  ASSERT_TRUE(file) << "no statistics at " << stats;
  const nlohmann::json doc = nlohmann::json::parse(file);
  std::vector<const nlohmann::json*> passes;
  for (const nlohmann::json& pass : doc.at("render_passes"))
    if (pass.contains("parallel")) {
      EXPECT_EQ(pass.at("rendered_by"), "layer");
      EXPECT_EQ(pass.at("parallel").at("granularity"), "block");
      passes.push_back(&pass.at("parallel"));
    }
  ASSERT_EQ(passes.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const uint32_t first = k == 0 ? 0 : 3, count = k == 0 ? 3 : 2;
    std::vector<std::vector<uint32_t>> draws(kContexts);
    for (const nlohmann::json& r : passes[k]->at("order")) draws.at(r.at(0).get<uint32_t>()).push_back(r.at(1).get<uint32_t>());
    for (uint32_t c = 0; c < kContexts; ++c) {
      std::vector<uint32_t> expected;
      for (uint32_t d = first; d < first + count; ++d) expected.push_back(d);
      EXPECT_EQ(draws[c], expected) << "instance " << k << ", context " << c;
      EXPECT_EQ(passes[k]->at("per_context").at(c).at("draws").get<uint32_t>(), count);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomOrder, ::testing::Values(11u, 12u, 13u, 14u, 15u),
                         [](const auto& test) { return "seed" + std::to_string(test.param); });

}  // namespace
