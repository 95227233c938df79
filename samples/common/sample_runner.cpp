// run_sample (sample_runner.h): the shared frame loop, the occlusion-query count and the
// report.
#include "sample_runner.h"

#include "frame_timing.h"
#include "offscreen_target.h"
#include "png_writer.h"
#include "vk_check.h"
#include "vulkan_context.h"
#include "window_presenter.h"

#include <vulkan/vk_pomegranate_parallel_api.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <thread>
#include <vector>

namespace pom::samples {
namespace {

class CommandBuffer {
 public:
  explicit CommandBuffer(const VulkanContext& context) : context_(context) {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = context.command_pool();
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    SAMPLE_CHECK_VK(vkAllocateCommandBuffers(context.device(), &alloc, &cmd_));
    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    const VkResult made = vkCreateFence(context.device(), &fence_info, nullptr, &fence_);
    if (made != VK_SUCCESS) vkFreeCommandBuffers(context.device(), context.command_pool(), 1, &cmd_);
    SAMPLE_CHECK_VK(made);
  }
  ~CommandBuffer() {
    vkDeviceWaitIdle(context_.device());
    vkDestroyFence(context_.device(), fence_, nullptr);
    vkFreeCommandBuffers(context_.device(), context_.command_pool(), 1, &cmd_);
  }
  VkCommandBuffer get() const { return cmd_; }

  void submit_and_wait() const {
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd_;
    SAMPLE_CHECK_VK(vkResetFences(context_.device(), 1, &fence_));
    SAMPLE_CHECK_VK(vkQueueSubmit(context_.queue(), 1, &submit, fence_));
    SAMPLE_CHECK_VK(vkWaitForFences(context_.device(), 1, &fence_, VK_TRUE, UINT64_MAX));
  }

 private:
  const VulkanContext& context_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
};

// The --contexts mode (sample_runner.h): N graphics contexts, each a command buffer that
// its own thread records from its own command pool, ordered by a ring of N graphics
// semaphores into the serial order, submitted together with VkParallelContextsSubmitInfoPOM.
class ParallelFrame {
 public:
  ParallelFrame(const VulkanContext& context, const OffscreenTarget& target, const Scene& scene, uint32_t contexts)
      : context_(context) {
    const VkDevice device = context.device();
    load(device);
    try {
      VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
      SAMPLE_CHECK_VK(vkCreateFence(device, &fence_info, nullptr, &fence_));
      semaphores_.resize(contexts, VK_NULL_HANDLE);
      names_.resize(contexts);
      for (uint32_t c = 0; c < contexts; ++c) {
        names_[c] = "context " + std::to_string(c) + "'s turn";
        VkGraphicsSemaphoreCreateInfoPOM info{VK_STRUCTURE_TYPE_GRAPHICS_SEMAPHORE_CREATE_INFO_POM};
        info.initialCount = c == 0 ? 1 : 0;
        info.pName = names_[c].c_str();
        SAMPLE_CHECK_VK(create_semaphore_(device, &info, nullptr, &semaphores_[c]));
      }
      pools_.resize(contexts, VK_NULL_HANDLE);
      commands_.resize(contexts, VK_NULL_HANDLE);
      std::vector<std::exception_ptr> failures(contexts);
      std::vector<std::thread> threads;
      const auto start = std::chrono::steady_clock::now();
      for (uint32_t c = 0; c < contexts; ++c)
        threads.emplace_back([&, c] {
          try {
            record(target, scene, c, contexts);
          } catch (...) {
            failures[c] = std::current_exception();
          }
        });
      for (std::thread& t : threads) t.join();
      record_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      for (const std::exception_ptr& failure : failures)
        if (failure) std::rethrow_exception(failure);
    } catch (...) {
      destroy();
      throw;
    }
  }
  ~ParallelFrame() { destroy(); }
  ParallelFrame(const ParallelFrame&) = delete;
  ParallelFrame& operator=(const ParallelFrame&) = delete;

  double record_ms() const { return record_ms_; }

  void submit_and_wait() const {
    VkParallelContextsSubmitInfoPOM parallel{VK_STRUCTURE_TYPE_PARALLEL_CONTEXTS_SUBMIT_INFO_POM};
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.pNext = &parallel;
    submit.commandBufferCount = uint32_t(commands_.size());
    submit.pCommandBuffers = commands_.data();
    SAMPLE_CHECK_VK(vkResetFences(context_.device(), 1, &fence_));
    SAMPLE_CHECK_VK(vkQueueSubmit(context_.queue(), 1, &submit, fence_));
    SAMPLE_CHECK_VK(vkWaitForFences(context_.device(), 1, &fence_, VK_TRUE, UINT64_MAX));
  }

 private:
  template <typename F>
  static F proc(VkDevice device, const char* name) {
    const PFN_vkVoidFunction f = vkGetDeviceProcAddr(device, name);
    SAMPLE_CHECK(f != nullptr, std::string("vkGetDeviceProcAddr returned no ") + name);
    return reinterpret_cast<F>(f);
  }
  void load(VkDevice device) {
    create_semaphore_ = proc<PFN_vkCreateGraphicsSemaphorePOM>(device, "vkCreateGraphicsSemaphorePOM");
    destroy_semaphore_ = proc<PFN_vkDestroyGraphicsSemaphorePOM>(device, "vkDestroyGraphicsSemaphorePOM");
    cmd_p_ = proc<PFN_vkCmdGraphicsSemaphorePPOM>(device, "vkCmdGraphicsSemaphorePPOM");
    cmd_v_ = proc<PFN_vkCmdGraphicsSemaphoreVPOM>(device, "vkCmdGraphicsSemaphoreVPOM");
  }

  // One application thread: context c's pool, command buffer and items c, c + N, ...
  void record(const OffscreenTarget& target, const Scene& scene, uint32_t c, uint32_t contexts) {
    const VkDevice device = context_.device();
    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.queueFamilyIndex = context_.queue_family();
    SAMPLE_CHECK_VK(vkCreateCommandPool(device, &pool_info, nullptr, &pools_[c]));
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pools_[c];
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    SAMPLE_CHECK_VK(vkAllocateCommandBuffers(device, &alloc, &commands_[c]));
    const VkCommandBuffer cmd = commands_[c];
    VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    SAMPLE_CHECK_VK(vkBeginCommandBuffer(cmd, &info));
    target.begin(cmd, scene.clear_color());  // the first context's begin clears; the others' are dropped
    scene.record_context_state(cmd);
    for (size_t item = c; item < scene.parallel_items(); item += contexts) {
      cmd_p_(cmd, semaphores_[c]);  // wait for item - 1 (context c - 1's V)
      scene.record_item(cmd, item);
      cmd_v_(cmd, semaphores_[(c + 1) % contexts]);  // release item + 1
    }
    target.end(cmd);
    SAMPLE_CHECK_VK(vkEndCommandBuffer(cmd));
  }

  void destroy() {
    const VkDevice device = context_.device();
    vkDeviceWaitIdle(device);
    for (VkCommandPool pool : pools_)
      if (pool != VK_NULL_HANDLE) vkDestroyCommandPool(device, pool, nullptr);  // frees its command buffer
    for (VkGraphicsSemaphorePOM semaphore : semaphores_)
      if (semaphore != VK_NULL_HANDLE) destroy_semaphore_(device, semaphore, nullptr);
    if (fence_ != VK_NULL_HANDLE) vkDestroyFence(device, fence_, nullptr);
    pools_.clear();
    commands_.clear();
    semaphores_.clear();
    fence_ = VK_NULL_HANDLE;
  }

  const VulkanContext& context_;
  PFN_vkCreateGraphicsSemaphorePOM create_semaphore_ = nullptr;
  PFN_vkDestroyGraphicsSemaphorePOM destroy_semaphore_ = nullptr;
  PFN_vkCmdGraphicsSemaphorePPOM cmd_p_ = nullptr;
  PFN_vkCmdGraphicsSemaphoreVPOM cmd_v_ = nullptr;
  std::vector<std::string> names_;
  std::vector<VkGraphicsSemaphorePOM> semaphores_;
  std::vector<VkCommandPool> pools_;
  std::vector<VkCommandBuffer> commands_;
  VkFence fence_ = VK_NULL_HANDLE;
  double record_ms_ = 0;
};

void begin(VkCommandBuffer cmd) {
  VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  SAMPLE_CHECK_VK(vkBeginCommandBuffer(cmd, &info));
}

// One more frame with a precise occlusion query around the draws (no depth test in
// counting mode, so every rasterized fragment passes). The query sits inside the render
// pass: through the Pomegranate layer this pass goes to the driver.
uint64_t count_with_query(const VulkanContext& context, const OffscreenTarget& target, const Scene& scene) {
  SAMPLE_CHECK(context.precise_occlusion_queries(), "--count query: the device has no occlusionQueryPrecise");
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_OCCLUSION;
  info.queryCount = 1;
  VkQueryPool pool = VK_NULL_HANDLE;
  SAMPLE_CHECK_VK(vkCreateQueryPool(context.device(), &info, nullptr, &pool));
  uint64_t samples = 0;
  try {
    CommandBuffer cmd(context);
    begin(cmd.get());
    vkCmdResetQueryPool(cmd.get(), pool, 0, 1);
    target.begin(cmd.get(), scene.clear_color());
    vkCmdBeginQuery(cmd.get(), pool, 0, VK_QUERY_CONTROL_PRECISE_BIT);
    scene.record(cmd.get(), true);
    vkCmdEndQuery(cmd.get(), pool, 0);
    target.end(cmd.get());
    SAMPLE_CHECK_VK(vkEndCommandBuffer(cmd.get()));
    cmd.submit_and_wait();
    SAMPLE_CHECK_VK(vkGetQueryPoolResults(context.device(), pool, 0, 1, sizeof samples, &samples, sizeof samples,
                                          VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  } catch (...) {
    vkDestroyQueryPool(context.device(), pool, nullptr);
    throw;
  }
  vkDestroyQueryPool(context.device(), pool, nullptr);
  return samples;
}

void report(const SceneFigures& f, const CommonOptions& options, const VulkanContext& context, const FrameTimes& times,
            const uint64_t* query_fragments, double record_ms) {
  const char* layers = std::getenv("VK_INSTANCE_LAYERS");
  std::printf("scene      %s\n", f.scene.c_str());
  std::printf("input      %s\n", f.input.c_str());
  std::printf("output     %u x %u\n", options.width, options.height);
  std::printf("triangles  %llu\n", static_cast<unsigned long long>(f.triangles));
  std::printf("fragments  %llu  (CPU scan conversion, per frame)\n", static_cast<unsigned long long>(f.fragments));
  if (query_fragments)
    std::printf("query      %llu  (precise occlusion query, depth test off)\n",
                static_cast<unsigned long long>(*query_fragments));
  std::printf("frame      %.2f ms  (median of %zu; first %.2f ms, min %.2f ms)\n", times.median(), times.count(),
              times.first(), times.min());
  std::printf("contexts   %u\n", options.contexts);
  if (options.contexts > 1)
    std::printf("record     %.2f ms  (%u threads, one command pool each; VK_POMEGRANATE_parallel_api)\n", record_ms,
                options.contexts);
  std::printf("device     %s%s%s\n", context.properties().deviceName, layers && *layers ? ", layers " : "",
              layers && *layers ? layers : "");
  std::printf("image      %s\n", options.out.c_str());
  if (f.clipped_triangles)
    std::printf("note       %llu triangles cross the near/far plane: the CPU count leaves them out\n",
                static_cast<unsigned long long>(f.clipped_triangles));
}

}  // namespace

int run_sample(int argc, char** argv, OptionParser& parser, const SceneFactory& make_scene) {
  try {
    CommonOptions options;
    if (!parser.parse(argc, argv, &options)) return 0;
    const bool parallel = options.contexts > 1;
    VulkanContext context(argv[0], options.window, parallel);
    OffscreenTarget target(context, options.width, options.height);
    const std::unique_ptr<Scene> scene = make_scene(context, target, options);
    SAMPLE_CHECK(!parallel || scene->parallel_items() > 0, "--contexts: this scene has no multi-threaded mode");
    std::unique_ptr<WindowPresenter> window;
    if (options.window)
      window = std::make_unique<WindowPresenter>(context, options.width, options.height, scene->figures().scene);

    FrameTimes times;
    double record_ms = 0;
    if (parallel) {
      const ParallelFrame frame(context, target, *scene, options.contexts);
      record_ms = frame.record_ms();
      for (uint32_t i = 0; i < options.frames; ++i) {
        const FrameTimes::Clock::time_point start = FrameTimes::Clock::now();
        frame.submit_and_wait();
        times.add(start, FrameTimes::Clock::now());
        if (window && !window->present(target.color_image())) break;  // the window was closed
      }
    } else {
      CommandBuffer frame(context);
      begin(frame.get());
      target.begin(frame.get(), scene->clear_color());
      scene->record(frame.get(), false);
      target.end(frame.get());
      SAMPLE_CHECK_VK(vkEndCommandBuffer(frame.get()));
      for (uint32_t i = 0; i < options.frames; ++i) {
        const FrameTimes::Clock::time_point start = FrameTimes::Clock::now();
        frame.submit_and_wait();
        times.add(start, FrameTimes::Clock::now());
        if (window && !window->present(target.color_image())) break;  // the window was closed
      }
    }
    write_png_rgba(options.out, options.width, options.height, target.read_back(context));

    uint64_t query_fragments = 0;
    if (options.count == FragmentCount::Query) query_fragments = count_with_query(context, target, *scene);
    report(scene->figures(), options, context, times, options.count == FragmentCount::Query ? &query_fragments : nullptr,
           record_ms);
    if (window) std::printf("window     %s\n", window->describe().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
}

}  // namespace pom::samples
