// Per-device maps from the application's handles to the tracked states of
// tracked_objects.h. Thread-safe: creation, destruction and lookups may come from any
// thread (Vulkan lets the application create objects of one device concurrently), so each
// map has its own reader/writer lock, and a lookup returns a shared_ptr that stays valid
// after the handle is destroyed.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <mutex>
#include <shared_mutex>
#include <unordered_map>
#include <unordered_set>

#include "tracking/tracked_objects.h"

namespace pom {

template <typename Handle, typename State>
class HandleMap {
 public:
  void insert(Handle handle, std::shared_ptr<const State> state) {
    if (handle == VK_NULL_HANDLE) return;
    std::unique_lock<std::shared_mutex> lock(mutex_);
    map_[handle] = std::move(state);
  }
  // Removes and returns the state (nullptr when unknown).
  std::shared_ptr<const State> erase(Handle handle) {
    std::unique_lock<std::shared_mutex> lock(mutex_);
    auto it = map_.find(handle);
    if (it == map_.end()) return nullptr;
    std::shared_ptr<const State> state = std::move(it->second);
    map_.erase(it);
    return state;
  }
  std::shared_ptr<const State> find(Handle handle) const {
    std::shared_lock<std::shared_mutex> lock(mutex_);
    auto it = map_.find(handle);
    return it == map_.end() ? nullptr : it->second;
  }
  size_t size() const {
    std::shared_lock<std::shared_mutex> lock(mutex_);
    return map_.size();
  }

 private:
  mutable std::shared_mutex mutex_;
  std::unordered_map<Handle, std::shared_ptr<const State>> map_;
};

// The application's samplers with anisotropic filtering. llvmpipe filters those with its
// EWA path, which the machine must run twice per sample (fragment_wrapper.h,
// anisotropic_samplers); a pass planned while none exists is translated without it. Any
// sampler a submitted draw can use exists when the pass is planned.
class AnisotropicSamplers {
 public:
  void created(VkSampler sampler) {
    std::unique_lock<std::shared_mutex> lock(mutex_);
    samplers_.insert(sampler);
  }
  void destroyed(VkSampler sampler) {
    std::unique_lock<std::shared_mutex> lock(mutex_);
    samplers_.erase(sampler);
  }
  bool any() const {
    std::shared_lock<std::shared_mutex> lock(mutex_);
    return !samplers_.empty();
  }

 private:
  mutable std::shared_mutex mutex_;
  std::unordered_set<VkSampler> samplers_;
};

struct ObjectTracker {
  HandleMap<VkShaderModule, ShaderModuleState> shader_modules;
  HandleMap<VkDescriptorSetLayout, DescriptorSetLayoutState> descriptor_set_layouts;
  HandleMap<VkPipelineLayout, PipelineLayoutState> pipeline_layouts;
  HandleMap<VkPipeline, GraphicsPipelineState> graphics_pipelines;
  HandleMap<VkRenderPass, RenderPassState> render_passes;
  HandleMap<VkFramebuffer, FramebufferState> framebuffers;
  HandleMap<VkImageView, ImageViewState> image_views;
  HandleMap<VkImage, ImageState> images;
  HandleMap<VkBuffer, BufferState> buffers;
  HandleMap<VkSwapchainKHR, SwapchainState> swapchains;
  HandleMap<VkQueryPool, QueryPoolState> query_pools;
  AnisotropicSamplers anisotropic_samplers;
};

}  // namespace pom
