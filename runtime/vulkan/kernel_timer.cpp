// Timestamps between dispatches (kernel_timer.h).
#include "vulkan/kernel_timer.h"

namespace pom::gpu {

VkResult KernelTimer::create(const DeviceContext& ctx, uint32_t marks, float period_ns) {
  destroy();
  ctx_ = &ctx;
  capacity_ = 2 * (marks + 1);  // each mark's query and the one that settles it
  period_ns_ = period_ns > 0 ? period_ns : 1.0f;
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = capacity_;
  return ctx.vk.CreateQueryPool(ctx.device, &info, nullptr, &pool_);
}

void KernelTimer::destroy() {
  if (ctx_ && pool_) ctx_->vk.DestroyQueryPool(ctx_->device, pool_, nullptr);
  pool_ = VK_NULL_HANDLE;
  kernels_.clear();
}

void KernelTimer::begin(VkCommandBuffer cmd) {
  kernels_.clear();
  if (!pool_) return;
  ctx_->vk.CmdResetQueryPool(cmd, pool_, 0, capacity_);
  write_pair(cmd, 0);
}

// lavapipe takes a timestamp's value when its queue next flushes, which the next
// timestamp written at a stage other than TOP_OF_PIPE does first thing: the second query
// of a pair pins the first one's value to this point of the command buffer, where a
// single query per mark would take the time at the end of the next kernel (measured:
// every kernel's time charged to the one before it). Drivers that take the value at the
// query itself simply see two equal values.
void KernelTimer::write_pair(VkCommandBuffer cmd, uint32_t mark) {
  ctx_->vk.CmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_, 2 * mark);
  ctx_->vk.CmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_, 2 * mark + 1);
}

void KernelTimer::mark(VkCommandBuffer cmd, uint32_t kernel) {
  if (!pool_ || 2 * (kernels_.size() + 2) > capacity_) return;
  kernels_.push_back(kernel);
  write_pair(cmd, static_cast<uint32_t>(kernels_.size()));
}

VkResult KernelTimer::collect(std::vector<uint64_t>* ns) {
  if (!pool_ || kernels_.empty()) return VK_SUCCESS;
  const uint32_t count = 2 * (static_cast<uint32_t>(kernels_.size()) + 1);
  ticks_.assign(count, 0);
  const VkResult r = ctx_->vk.GetQueryPoolResults(ctx_->device, pool_, 0, count, count * sizeof(uint64_t), ticks_.data(),
                                                  sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
  if (r != VK_SUCCESS) return r;
  for (uint32_t i = 0; i < kernels_.size(); ++i) {
    const uint32_t k = kernels_[i];
    if (ns->size() <= k) ns->resize(k + 1, 0);
    const uint64_t a = ticks_[2 * i], b = ticks_[2 * (i + 1)];
    if (b > a) (*ns)[k] += static_cast<uint64_t>(double(b - a) * period_ns_);
  }
  kernels_.clear();
  return VK_SUCCESS;
}

}  // namespace pom::gpu
