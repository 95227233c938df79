// Where the machine's device time goes, per kernel (issue 15 item 6): timestamps written
// between the dispatches of a command buffer, read back after it completed, and the
// differences charged to the kernel that ran between each pair. lavapipe executes a
// command buffer's dispatches one after the other on its queue thread, so a difference
// is that dispatch's wall time (its barrier included); 1 tick is timestampPeriod ns.
//
// Use per command buffer: begin(cmd) once, mark(cmd, k) after each kernel k's dispatch,
// and after the submit completed collect(ns) adds the times into ns[k]. A command buffer
// with more marks than the pool holds stops timing at the pool's end (the totals then
// miss the rest, never more).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "vulkan/device_context.h"

namespace pom::gpu {

class KernelTimer {
 public:
  KernelTimer() = default;
  ~KernelTimer() { destroy(); }
  KernelTimer(const KernelTimer&) = delete;
  KernelTimer& operator=(const KernelTimer&) = delete;

  // `marks`: the most marks one command buffer records; `period_ns`: timestampPeriod.
  VkResult create(const DeviceContext& ctx, uint32_t marks, float period_ns);
  void destroy();

  void begin(VkCommandBuffer cmd);
  void mark(VkCommandBuffer cmd, uint32_t kernel);
  // Adds each interval to (*ns)[kernel] (resized as needed); VK_NOT_READY never happens
  // here since the caller waited for the submit.
  VkResult collect(std::vector<uint64_t>* ns);

 private:
  void write_pair(VkCommandBuffer cmd, uint32_t mark);
  const DeviceContext* ctx_ = nullptr;
  VkQueryPool pool_ = VK_NULL_HANDLE;
  uint32_t capacity_ = 0;  // queries
  float period_ns_ = 1.0f;
  std::vector<uint32_t> kernels_;  // kernel of query i + 1, per mark of this command buffer
  std::vector<uint64_t> ticks_;
};

}  // namespace pom::gpu
