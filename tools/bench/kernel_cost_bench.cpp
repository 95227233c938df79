// Kernel cost benchmark (not a test): what one step of each kind of work costs a workgroup
// of 8 lanes on this driver (lavapipe / llvmpipe), so the stage kernels can be written for
// the machine they run on. Prints nanoseconds per step, the median of several timed
// submits each, the bare loop subtracted. The figures behind docs/end-to-end.md's notes on
// writing kernels for llvmpipe (every storage-buffer or shared-memory access is a loop over
// the vector's 8 lanes, whether one lane is active or all 8).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "commands.h"
#include "compute.h"
#include "gpu_context.h"
#include "kernel_cost.comp.h"
#include "pipeline.h"
#include "resources.h"

namespace {

using namespace pom::harness;

constexpr uint32_t kDataWords = 1u << 16;
constexpr uint32_t kIterations = 50000;  // below lavapipe's 65 535-iteration loop limit
constexpr int kRepeats = 7;

struct Probe {
  uint32_t mode;
  const char* what;
};

constexpr Probe kProbes[] = {
    {1, "storage-buffer load, all 8 lanes"},
    {2, "storage-buffer load, lane 0 only"},
    {3, "storage-buffer store, all 8 lanes"},
    {4, "shared-memory load, all 8 lanes"},
    {5, "integer multiply-add, all 8 lanes"},
    {6, "barrier (one 8-lane workgroup)"},
};

// Median time of a submit holding `dispatches` dispatches of `groups` workgroups each
// (a compute barrier between them, as the machine records its rounds).
double median_ms(GpuContext& ctx, const StorageKernel& kernel, uint32_t iterations, uint32_t dispatches = 1,
                 uint32_t groups = 1) {
  std::vector<double> times;
  const VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT,
                                VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};
  for (int r = 0; r < kRepeats; ++r) {
    StorageKernel k = kernel;
    k.push = {iterations, kDataWords - 1};
    VkCommandBuffer cmd = allocate_command_buffer(ctx);
    begin_command_buffer(cmd);
    for (uint32_t d = 0; d < dispatches; ++d) {
      k.record(cmd, groups);
      vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1,
                           &barrier, 0, nullptr, 0, nullptr);
    }
    end_command_buffer(cmd);
    const auto start = std::chrono::steady_clock::now();
    submit_and_wait(ctx, cmd);
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

}  // namespace

int main() {
  GpuContext ctx(ContextOptions{});
  Buffer data = create_buffer(ctx, 4 * kDataWords, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  VkDescriptorPool pool = create_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 16}}, 16);
  std::printf("lavapipe cost per step of one 8-lane workgroup (median of %d submits, %u steps, bare loop subtracted)\n\n",
              kRepeats, kIterations);
  std::printf("| step | ns |\n|---|---|\n");
  const StorageKernel bare = create_storage_kernel(ctx, pool, kernel_cost_comp_spv, {data.buffer}, {0u, 0u}, {0u});
  const double bare_ms = median_ms(ctx, bare, kIterations);
  const double empty_ms = median_ms(ctx, bare, 0);
  std::printf("| bare loop step | %.2f |\n", 1e6 * (bare_ms - empty_ms) / kIterations);
  for (const Probe& p : kProbes) {
    const StorageKernel k = create_storage_kernel(ctx, pool, kernel_cost_comp_spv, {data.buffer}, {0u, 0u}, {p.mode});
    median_ms(ctx, k, kIterations);  // warm-up
    const double ms = median_ms(ctx, k, kIterations);
    std::printf("| %s | %.2f |\n", p.what, 1e6 * (ms - bare_ms) / kIterations);
  }
  std::printf("\n| submit + fence wait holding | us |\n|---|---|\n");
  for (uint32_t dispatches : {0u, 1u, 4u, 16u})
    for (uint32_t groups : {1u, 4u}) {
      if (dispatches == 0 && groups > 1) continue;
      const double ms = median_ms(ctx, bare, 0, dispatches, groups);
      std::printf("| %u dispatches of %u empty workgroups | %.1f |\n", dispatches, groups, 1e3 * ms);
    }
  return 0;
}
