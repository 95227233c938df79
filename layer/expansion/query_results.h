// Query results of a render pass the layer rendered itself (render_pass_plan.h: queries
// inside the pass). The driver never saw the pass's draws, and Vulkan has no call that
// writes a query result, so the layer has the driver produce it:
//  - an occlusion query: the fragment processors count the samples that pass the depth
//    and stencil tests while it is active (FragmentWork::passed); after the pass the
//    driver begins the application's query, rasterizes exactly that many samples (pixel-
//    aligned rectangles in a render pass without attachments, no test, no write) and
//    ends it, so the pool holds the machine's count, precise or not, and becomes available
//    as the application expects;
//  - a timestamp: written by the driver at the same point of the layer's own submit order.
// The writes are recorded after the whole pass has been rendered, in the application's
// order, so a pass that falls back to the driver has written nothing.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace pom {
struct CommandHeader;
struct DeviceState;
}  // namespace pom

namespace pom::expansion {

// One query command of the pass with what the machine measured for it.
struct QueryAction {
  const CommandHeader* command = nullptr;  // CmdEndQuery (occlusion) or CmdWriteTimestamp(2)
  VkQueryControlFlags flags = 0;           // of the matching vkCmdBeginQuery
  uint64_t samples = 0;                    // occlusion: samples passed while active
};

class QueryResultWriter {
 public:
  static constexpr uint32_t kFramebuffers = 2;  // 256 and 4096 pixels square

  // Records every action into `cmd` (outside a render pass). Creates the writer's objects
  // on first use.
  VkResult record(DeviceState& device, VkCommandBuffer cmd, const std::vector<QueryAction>& actions);
  void destroy(DeviceState& device);

 private:
  VkResult create(DeviceState& device);
  void record_samples(DeviceState& device, VkCommandBuffer cmd, uint64_t samples) const;

  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  VkFramebuffer framebuffers_[kFramebuffers] = {};
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

}  // namespace pom::expansion
