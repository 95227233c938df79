// SubmitTracker implementation (see submit_tracker.h).
#include "capture/submit_tracker.h"

#include "common/log.h"
#include "dispatch/dispatch_tables.h"

namespace pom {

void SubmitTracker::init(VkDevice device, const DeviceDispatch* dispatch, PFN_vkSetDeviceLoaderData set_loader_data) {
  device_ = device;
  dispatch_ = dispatch;
  set_loader_data_ = set_loader_data;
}

VkResult SubmitTracker::begin_command_buffer(uint32_t family, VkCommandBuffer* out) {
  Family& f = families_[family];
  if (f.pool == VK_NULL_HANDLE) {
    VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT | VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    info.queueFamilyIndex = family;
    VkResult r = dispatch_->CreateCommandPool(device_, &info, nullptr, &f.pool);
    if (r != VK_SUCCESS) {
      POM_LOG_ERROR("vkCreateCommandPool for the layer's replay buffers failed (%d)", r);
      f.pool = VK_NULL_HANDLE;
      return r;
    }
  }
  VkCommandBuffer cb = VK_NULL_HANDLE;
  if (!f.free.empty()) {
    cb = f.free.back();
    f.free.pop_back();
  } else {
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = f.pool;
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VkResult r = dispatch_->AllocateCommandBuffers(device_, &info, &cb);
    if (r != VK_SUCCESS) {
      POM_LOG_ERROR("vkAllocateCommandBuffers for a replay buffer failed (%d)", r);
      return r;
    }
    // The loader did not create this handle: give it the device's dispatch pointer.
    r = set_loader_data_(device_, cb);
    if (r != VK_SUCCESS) {
      POM_LOG_ERROR("vkSetDeviceLoaderData for a replay buffer failed (%d)", r);
      dispatch_->FreeCommandBuffers(device_, f.pool, 1, &cb);
      return r;
    }
  }
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VkResult r = dispatch_->BeginCommandBuffer(cb, &begin);  // implicitly resets it
  if (r != VK_SUCCESS) {
    POM_LOG_ERROR("vkBeginCommandBuffer on a replay buffer failed (%d)", r);
    f.free.push_back(cb);
    return r;
  }
  *out = cb;
  return VK_SUCCESS;
}

void SubmitTracker::release(uint32_t family, const std::vector<VkCommandBuffer>& cbs) {
  Family& f = families_[family];
  f.free.insert(f.free.end(), cbs.begin(), cbs.end());
}

VkResult SubmitTracker::acquire_fence(VkFence* fence) {
  if (!free_fences_.empty()) {
    *fence = free_fences_.back();
    free_fences_.pop_back();
    return VK_SUCCESS;
  }
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  return dispatch_->CreateFence(device_, &info, nullptr, fence);
}

VkResult SubmitTracker::track(VkQueue queue, uint32_t family, std::vector<VkCommandBuffer> cbs) {
  if (cbs.empty()) return VK_SUCCESS;  // a submit of semaphores or a fence only
  Batch batch;
  batch.queue = queue;
  batch.family = family;
  batch.cbs = std::move(cbs);
  VkResult r = acquire_fence(&batch.fence);
  if (r == VK_SUCCESS) {
    r = dispatch_->QueueSubmit(queue, 0, nullptr, batch.fence);
    if (r != VK_SUCCESS) {
      free_fences_.push_back(batch.fence);
      batch.fence = VK_NULL_HANDLE;
    }
  }
  if (r != VK_SUCCESS) {
    POM_LOG_ERROR("could not track a submitted batch (%d); its buffers are kept until the device is idle", r);
  }
  pending_.push_back(std::move(batch));
  return r;
}

void SubmitTracker::recycle_where(VkQueue idle_queue, bool idle) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    bool done = idle && (idle_queue == VK_NULL_HANDLE || idle_queue == it->queue);
    if (!done && it->fence != VK_NULL_HANDLE) done = dispatch_->GetFenceStatus(device_, it->fence) == VK_SUCCESS;
    if (!done) {
      ++it;
      continue;
    }
    if (it->fence != VK_NULL_HANDLE) {
      if (dispatch_->ResetFences(device_, 1, &it->fence) == VK_SUCCESS) {
        free_fences_.push_back(it->fence);
      } else {
        dispatch_->DestroyFence(device_, it->fence, nullptr);
      }
    }
    release(it->family, it->cbs);
    it = pending_.erase(it);
  }
}

void SubmitTracker::destroy() {
  // The application waited for its own work, which may end before the layer's tracking
  // submits behind it: wait for those (a wait also tells validation below that they
  // completed), then destroy every fence without resetting it.
  std::vector<VkFence> pending;
  bool untracked = false;
  for (const Batch& b : pending_) {
    if (b.fence != VK_NULL_HANDLE) pending.push_back(b.fence);
    else untracked = true;
  }
  VkResult r = VK_SUCCESS;
  if (!pending.empty())
    r = dispatch_->WaitForFences(device_, static_cast<uint32_t>(pending.size()), pending.data(), VK_TRUE, UINT64_MAX);
  if (r != VK_SUCCESS || untracked) {
    if (r != VK_SUCCESS) POM_LOG_ERROR("waiting for the layer's submits at vkDestroyDevice failed (%d)", r);
    r = dispatch_->DeviceWaitIdle(device_);
    if (r != VK_SUCCESS) POM_LOG_ERROR("vkDeviceWaitIdle at vkDestroyDevice failed (%d)", r);
  }
  for (VkFence f : pending) dispatch_->DestroyFence(device_, f, nullptr);
  pending_.clear();
  for (VkFence f : free_fences_) dispatch_->DestroyFence(device_, f, nullptr);
  free_fences_.clear();
  for (auto& entry : families_) {
    if (entry.second.pool != VK_NULL_HANDLE) dispatch_->DestroyCommandPool(device_, entry.second.pool, nullptr);
  }
  families_.clear();
}

}  // namespace pom
