// VK_POMEGRANATE_parallel_api through the real loader and the layer: the paper's Figure 4
// scene submitted as 2, 4 and 8 parallel contexts equals its serial rendering natively;
// deadlocks (a P without a V, serially and in parallel) fail the submit with a log line
// naming the context and the semaphore, execute nothing, and leave the device usable;
// contexts with no work, barriers of count 1, contexts in an unsupported shape; the
// extension's enumeration and enabling; the validation layer below ours stays silent.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "parallel_workload.h"

namespace {

using namespace pom::paralleltest;

bool passthrough_mode() {
  const char* mode = std::getenv("POMEGRANATE_MODE");
  return mode && std::string(mode) == "passthrough";
}

// Collects what the layer writes to stderr (its log) while alive.
class StderrCapture {
 public:
  StderrCapture() {
    std::fflush(stderr);
    saved_ = dup(STDERR_FILENO);
    file_ = std::tmpfile();
    dup2(fileno(file_), STDERR_FILENO);
  }
  ~StderrCapture() { restore(); }
  std::string text() {
    restore();
    std::rewind(file_);
    std::string out;
    char buffer[4096];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, file_)) > 0) out.append(buffer, n);
    std::fputs(out.c_str(), stderr);  // still shown in the test's output
    return out;
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    dup2(saved_, STDERR_FILENO);
    close(saved_);
    saved_ = -1;
  }
  int saved_ = -1;
  std::FILE* file_ = nullptr;
};

void expect_identical(const SceneOutput& native, const SceneOutput& layer, const std::string& name) {
  OutputComparison comparison = compare_outputs(native, layer, name);
  EXPECT_TRUE(comparison.identical()) << "layer differs from the native serial rendering; pictures in "
                                      << comparison.artifact_directory;
}

// Renders `workload` as parallel contexts through the layer and compares it with the
// native serial rendering.
void expect_parallel_equals_serial(const ParallelWorkload& workload, const std::string& name,
                                   SubmitCall call = SubmitCall::queue_submit) {
  const SceneOutput native = render_serial_reference(workload, ContextOptions{});
  GpuContext ctx(layer_with_parallel_api());
  WorkloadObjects objects = create_workload_objects(ctx, workload);
  ASSERT_EQ(submit_parallel(ctx, objects, workload, call), VK_SUCCESS);
  const SceneOutput layer = read_target(ctx, objects.target);
  ctx.shutdown();
  expect_identical(native, layer, name);
}

class Figure4 : public ::testing::TestWithParam<uint32_t> {};

TEST_P(Figure4, ParallelContextsEqualTheSerialRendering) {
  if (passthrough_mode()) GTEST_SKIP() << "the extension is not offered in passthrough mode";
  expect_parallel_equals_serial(figure4_workload(GetParam()), "Figure4_" + std::to_string(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Contexts, Figure4, ::testing::Values(2u, 4u, 8u),
                         [](const auto& test) { return std::to_string(test.param) + "_contexts"; });

// Two render pass instances per context: the k-th instances of all contexts are merged
// in turn (the opaque draws, then the transparent ones in a pass that loads them).
class Figure4TwoPasses : public ::testing::TestWithParam<uint32_t> {};

TEST_P(Figure4TwoPasses, EachInstanceIsMergedInTurn) {
  if (passthrough_mode()) GTEST_SKIP() << "the extension is not offered in passthrough mode";
  expect_parallel_equals_serial(figure4_two_passes_workload(GetParam()),
                                "Figure4TwoPasses_" + std::to_string(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Contexts, Figure4TwoPasses, ::testing::Values(2u, 4u, 8u),
                         [](const auto& test) { return std::to_string(test.param) + "_contexts"; });

// Submits `w` as parallel contexts expecting VK_ERROR_FEATURE_NOT_PRESENT and a log line
// containing `reason`.
void expect_refused(const ParallelWorkload& w, const std::string& reason) {
  GpuContext ctx(layer_with_parallel_api());
  WorkloadObjects objects = create_workload_objects(ctx, w);
  StderrCapture log;
  EXPECT_EQ(submit_parallel(ctx, objects, w), VK_ERROR_FEATURE_NOT_PRESENT);
  const std::string text = log.text();
  EXPECT_NE(text.find(reason), std::string::npos) << text;
  ctx.shutdown();
}

TEST(ParallelApi, ContextsWithDifferentNumbersOfInstancesAreRefused) {
  if (passthrough_mode()) GTEST_SKIP();
  ParallelWorkload w = figure4_two_passes_workload(2);
  std::vector<Step>& steps = w.contexts[1].steps;
  steps.erase(std::find_if(steps.begin(), steps.end(), [](const Step& s) { return s.kind == Step::next_pass; }));
  expect_refused(w, "context 1 holds 1 render pass instances, context 0 2");
}

TEST(ParallelApi, AConstraintFromALaterInstanceToAnEarlierOneIsRefused) {
  if (passthrough_mode()) GTEST_SKIP();
  // Context 1 waits in its first instance for a V that context 0 gives in its second:
  // valid, but not as instances merged in turn.
  ParallelWorkload w;
  w.semaphore_initial = {0};
  w.contexts.resize(2);
  w.contexts[0].draws = {{false}, {false}};
  w.contexts[0].steps = {{Step::draw, 0}, {Step::next_pass, 0}, {Step::draw, 1}, {Step::semaphore_v, 0}};
  w.contexts[1].draws = {{false}, {false}};
  w.contexts[1].steps = {{Step::semaphore_p, 0}, {Step::draw, 0}, {Step::next_pass, 0}, {Step::draw, 1}};
  expect_refused(w, "orders work of a later render pass instance before work of an earlier one");
}

TEST(ParallelApi, QueueSubmit2TakesTheStructureToo) {
  if (passthrough_mode()) GTEST_SKIP();
  expect_parallel_equals_serial(figure4_workload(3), "Submit2", SubmitCall::queue_submit2);
}

TEST(ParallelApi, ContextsWithoutWork) {
  if (passthrough_mode()) GTEST_SKIP();
  ParallelWorkload w = figure4_workload(2);
  // A context with a render pass instance holding only barriers, and one with no render
  // pass instance at all: both take part in every barrier.
  w.barrier_counts = {4};
  ContextScript only_barriers;
  only_barriers.steps = {{Step::barrier, 0}, {Step::barrier, 0}, {Step::barrier, 0}};
  w.contexts.push_back(only_barriers);
  only_barriers.render_pass = false;
  w.contexts.push_back(only_barriers);
  expect_parallel_equals_serial(w, "ContextsWithoutWork");
}

TEST(ParallelApi, BarriersWithACountOfOne) {
  if (passthrough_mode()) GTEST_SKIP();
  // A barrier of count 1 orders nothing: each context passes it alone. The order comes
  // from one semaphore instead: every context but the last V's it after its opaque draws,
  // and the last one P's it once per other context before its transparent draws.
  constexpr uint32_t kContexts = 3;
  ParallelWorkload w;
  w.barrier_counts = {1};
  w.semaphore_initial = {0};
  w.contexts.resize(kContexts);
  for (uint32_t c = 0; c < kContexts; ++c) {
    ContextScript& s = w.contexts[c];
    s.draws = {{false}, {false}};
    s.steps = {{Step::barrier, 0}, {Step::draw, 0}, {Step::barrier, 0}, {Step::draw, 1}, {Step::barrier, 0}};
    for (uint32_t k = 0; k < 2; ++k) w.serial_order.push_back({c, k});
  }
  ContextScript& last = w.contexts[kContexts - 1];
  for (uint32_t c = 0; c + 1 < kContexts; ++c) {
    w.contexts[c].steps.push_back({Step::semaphore_v, 0});
    last.steps.push_back({Step::semaphore_p, 0});
  }
  for (uint32_t k = 2; k < 4; ++k) {
    last.draws.push_back({true});
    last.steps.push_back({Step::draw, k});
    w.serial_order.push_back({kContexts - 1, k});
  }
  expect_parallel_equals_serial(w, "BarriersWithACountOfOne");
}

TEST(ParallelApi, DeadlockFailsTheSubmitAndTheDeviceStaysUsable) {
  if (passthrough_mode()) GTEST_SKIP();
  ParallelWorkload w = figure4_workload(2);
  w.semaphore_initial = {0, 0};
  w.contexts[0].steps.insert(w.contexts[0].steps.begin() + 1, {Step::semaphore_p, 1});  // never V'd
  GpuContext ctx(layer_with_parallel_api());
  WorkloadObjects objects = create_workload_objects(ctx, w);
  VkResult fence_status = VK_SUCCESS;
  StderrCapture log;
  EXPECT_EQ(submit_parallel(ctx, objects, w, SubmitCall::queue_submit, &fence_status), VK_ERROR_UNKNOWN);
  const std::string text = log.text();
  EXPECT_EQ(fence_status, VK_NOT_READY) << "nothing may be submitted, the fence included";
  EXPECT_NE(text.find("context 0 (command buffer"), std::string::npos) << text;
  EXPECT_NE(text.find("waits in vkCmdGraphicsSemaphorePPOM on semaphore 0x"), std::string::npos) << text;
  EXPECT_NE(text.find("'sem1', which no V will release"), std::string::npos) << text;
  // The other context is stuck at the barrier the first never reaches.
  EXPECT_NE(text.find("context 1 (command buffer"), std::string::npos) << text;

  // A normal submit afterwards works and renders what it renders natively.
  ParallelWorkload serial = figure4_workload(2);
  submit_serial_reference(ctx, objects, serial);
  const SceneOutput layer = read_target(ctx, objects.target);
  ctx.shutdown();
  expect_identical(render_serial_reference(serial, ContextOptions{}), layer, "AfterDeadlock");
}

TEST(ParallelApi, SerialBatchIsResolvedInSubmitOrder) {
  if (passthrough_mode()) GTEST_SKIP();
  // Without the structure the command buffers run one after another; a P is fine after
  // the V that releases it, and a deadlock when nothing earlier in the batch V's it.
  GpuContext ctx(layer_with_parallel_api());
  ParallelWorkload w = figure4_workload(1);
  w.semaphore_initial = {0};
  WorkloadObjects objects = create_workload_objects(ctx, w);
  auto submit_with = [&](bool v_first) {
    VkCommandBuffer cmd = allocate_command_buffer(ctx);
    begin_command_buffer(cmd);
    if (v_first) objects.functions.cmd_v(cmd, objects.semaphores[0]);
    objects.functions.cmd_p(cmd, objects.semaphores[0]);
    end_command_buffer(cmd);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    VkResult r = vkQueueSubmit(ctx.queue(), 1, &submit, VK_NULL_HANDLE);
    if (r == VK_SUCCESS) POM_CHECK_VK(vkQueueWaitIdle(ctx.queue()));
    return r;
  };
  EXPECT_EQ(submit_with(true), VK_SUCCESS);
  StderrCapture log;
  EXPECT_EQ(submit_with(false), VK_ERROR_UNKNOWN);
  const std::string text = log.text();
  EXPECT_NE(text.find("the batch's serial order"), std::string::npos) << text;
  EXPECT_NE(text.find("'sem0'"), std::string::npos) << text;
  ctx.shutdown();
}

TEST(ParallelApi, UnsupportedShapeIsRefusedWithTheRule) {
  if (passthrough_mode()) GTEST_SKIP();
  // A parallel API command outside the render pass instance of a context that has one.
  ParallelWorkload w = figure4_workload(2);
  GpuContext ctx(layer_with_parallel_api());
  WorkloadObjects objects = create_workload_objects(ctx, w);
  std::vector<VkCommandBuffer> cbs;
  for (int c = 0; c < 2; ++c) {
    VkCommandBuffer cmd = allocate_command_buffer(ctx);
    begin_command_buffer(cmd);
    objects.functions.cmd_barrier(cmd, objects.barriers[0]);
    begin_render_pass(cmd, objects.target);
    vkCmdEndRenderPass(cmd);
    end_command_buffer(cmd);
    cbs.push_back(cmd);
  }
  VkParallelContextsSubmitInfoPOM parallel{VK_STRUCTURE_TYPE_PARALLEL_CONTEXTS_SUBMIT_INFO_POM};
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.pNext = &parallel;
  submit.commandBufferCount = 2;
  submit.pCommandBuffers = cbs.data();
  StderrCapture log;
  EXPECT_EQ(vkQueueSubmit(ctx.queue(), 1, &submit, VK_NULL_HANDLE), VK_ERROR_FEATURE_NOT_PRESENT);
  const std::string text = log.text();
  EXPECT_NE(text.find("context 0: a parallel API command outside the render pass instance"), std::string::npos)
      << text;
  ctx.shutdown();
}

TEST(ParallelApi, ValidationBelowTheLayerIsSilent) {
  if (passthrough_mode()) GTEST_SKIP();
  const ParallelWorkload w = figure4_workload(4);
  GpuContext ctx(layer_with_parallel_api(true));
  WorkloadObjects objects = create_workload_objects(ctx, w);
  ASSERT_EQ(submit_parallel(ctx, objects, w), VK_SUCCESS);
  ctx.shutdown();
  const ValidationLog log = ctx.validation_log();
  EXPECT_EQ(log.error_count, 0u) << log.joined();
}

bool lists_extension(VkPhysicalDevice device, const char* layer) {
  uint32_t count = 0;
  EXPECT_EQ(vkEnumerateDeviceExtensionProperties(device, layer, &count, nullptr), VK_SUCCESS);
  std::vector<VkExtensionProperties> properties(count);
  EXPECT_EQ(vkEnumerateDeviceExtensionProperties(device, layer, &count, properties.data()), VK_SUCCESS);
  for (const VkExtensionProperties& p : properties)
    if (std::strcmp(p.extensionName, VK_POMEGRANATE_PARALLEL_API_EXTENSION_NAME) == 0) return true;
  return false;
}

TEST(ParallelApi, ExtensionIsEnumeratedAndEnabledThroughTheLayerOnly) {
  {
    GpuContext native(ContextOptions{});
    EXPECT_FALSE(lists_extension(native.physical_device(), nullptr)) << "the driver must not know it";
  }
  ContextOptions plain;
  plain.through_layer = true;
  GpuContext layered(plain);
  if (passthrough_mode()) {
    EXPECT_FALSE(lists_extension(layered.physical_device(), nullptr));
    EXPECT_THROW(GpuContext{layer_with_parallel_api()}, HarnessError);  // vkCreateDevice refuses it
    return;
  }
  EXPECT_TRUE(lists_extension(layered.physical_device(), nullptr));
  EXPECT_TRUE(lists_extension(layered.physical_device(), kPomegranateLayerName));
  // A device that did not enable it has none of its functions; one that did has all.
  EXPECT_FALSE(ParallelApiFunctions::load(layered.device()).create_barrier);
  EXPECT_FALSE(ParallelApiFunctions::load(layered.device()).cmd_barrier);
  GpuContext enabled(layer_with_parallel_api());
  EXPECT_TRUE(ParallelApiFunctions::load(enabled.device()).complete());
}

}  // namespace
