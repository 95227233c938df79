// The samples' Vulkan bootstrap: one instance (no layers of its own: the Pomegranate layer
// is enabled from outside with VK_INSTANCE_LAYERS), the first physical device with a
// graphics queue (lavapipe on this project's machines), one device and queue, and a
// command pool. Also the one-shot command helper used for uploads and readbacks.
#pragma once

#include <vulkan/vulkan.h>

#include <functional>
#include <string>

namespace pom::samples {

class VulkanContext {
 public:
  // `presentable`: also enable the surface and swapchain extensions of window mode
  // (window_presenter.h). `parallel_api`: also enable VK_POMEGRANATE_parallel_api (the
  // --contexts mode); throws SampleError naming the extension when the device lacks it
  // (natively, or with the layer in passthrough mode).
  explicit VulkanContext(const std::string& application_name, bool presentable = false, bool parallel_api = false);
  ~VulkanContext();
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  VkCommandPool command_pool() const { return command_pool_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  bool precise_occlusion_queries() const { return precise_occlusion_; }

  // A memory type index with all of `required`; throws if there is none.
  uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags required) const;

  // Records `record` into a fresh primary command buffer, submits it and waits for it.
  void run_once(const std::function<void(VkCommandBuffer)>& record) const;

 private:
  void destroy();

  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  bool precise_occlusion_ = false;
};

}  // namespace pom::samples
