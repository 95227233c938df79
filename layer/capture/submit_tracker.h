// The layer's own command buffers, into which captured lists are replayed at submit: one
// command pool per queue family, a free list of command buffers, and the batches still in
// flight. A batch is tracked by a fence submitted right after the application's batch
// (an empty vkQueueSubmit signals its fence once all earlier work on the queue is done),
// so the application's own fence and semaphores are passed through untouched.
#pragma once

#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include <deque>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace pom {

struct DeviceDispatch;

class SubmitTracker {
 public:
  void init(VkDevice device, const DeviceDispatch* dispatch, PFN_vkSetDeviceLoaderData set_loader_data);

  // Serialises use of the internal pools (they are externally synchronised objects).
  std::mutex& mutex() { return mutex_; }

  // A command buffer of the layer for `family`, begun with ONE_TIME_SUBMIT. Caller holds mutex().
  VkResult begin_command_buffer(uint32_t family, VkCommandBuffer* out);
  // Gives back command buffers that were never submitted. Caller holds mutex().
  void release(uint32_t family, const std::vector<VkCommandBuffer>& cbs);
  // Tracks `cbs`, just submitted on `queue`, until the queue has executed them. Caller holds mutex().
  VkResult track(VkQueue queue, uint32_t family, std::vector<VkCommandBuffer> cbs);
  // Recycles the batches whose fence has signalled.
  void recycle() { recycle_where(VK_NULL_HANDLE, false); }
  // After vkQueueWaitIdle(queue) (or vkDeviceWaitIdle, queue null): that work is finished.
  void recycle_idle(VkQueue queue) { recycle_where(queue, true); }
  // Waits for the layer's own submits and frees everything (at vkDestroyDevice: the
  // application's work has completed, the layer's tracking submits behind it may not).
  void destroy();

  size_t pending_batches() const { return pending_.size(); }

 private:
  struct Family {
    VkCommandPool pool = VK_NULL_HANDLE;
    std::vector<VkCommandBuffer> free;
  };
  struct Batch {
    VkFence fence = VK_NULL_HANDLE;  // null: tracking failed, finished at the next idle
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t family = 0;
    std::vector<VkCommandBuffer> cbs;
  };
  void recycle_where(VkQueue idle_queue, bool idle);
  VkResult acquire_fence(VkFence* fence);

  VkDevice device_ = VK_NULL_HANDLE;
  const DeviceDispatch* dispatch_ = nullptr;
  PFN_vkSetDeviceLoaderData set_loader_data_ = nullptr;
  std::mutex mutex_;
  std::unordered_map<uint32_t, Family> families_;
  std::deque<Batch> pending_;
  std::vector<VkFence> free_fences_;
};

}  // namespace pom
