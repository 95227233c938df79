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

#include "shader/fragment_wrapper.h"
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

// The application's live samplers, and which of them filter anisotropically: llvmpipe
// filters those with its EWA path, which the translation must know of
// (shader::AnisotropicSamplers). Any sampler a submitted draw can use exists when the
// pass is planned.
class SamplerCensus {
 public:
  void created(VkSampler sampler, bool anisotropic) {
    std::unique_lock<std::shared_mutex> lock(mutex_);
    samplers_[sampler] = anisotropic;
    if (anisotropic) ++anisotropic_;
  }
  void destroyed(VkSampler sampler) {
    std::unique_lock<std::shared_mutex> lock(mutex_);
    auto it = samplers_.find(sampler);
    if (it == samplers_.end()) return;
    if (it->second) --anisotropic_;
    samplers_.erase(it);
  }
  shader::AnisotropicSamplers anisotropy() const {
    std::shared_lock<std::shared_mutex> lock(mutex_);
    if (anisotropic_ == 0) return shader::AnisotropicSamplers::none;
    return anisotropic_ == samplers_.size() ? shader::AnisotropicSamplers::all : shader::AnisotropicSamplers::some;
  }

 private:
  mutable std::shared_mutex mutex_;
  std::unordered_map<VkSampler, bool> samplers_;  // sampler -> anisotropyEnable
  size_t anisotropic_ = 0;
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
  SamplerCensus samplers;
};

}  // namespace pom
