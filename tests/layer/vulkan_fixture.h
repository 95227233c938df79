// A minimal Vulkan set-up for the layer's behaviour tests: an instance with or without
// the layer, a lavapipe device with one queue, host-visible buffers, and one-shot
// command buffers. These tests check what the layer does with the API (loader chain,
// capture and replay semantics) through transfer commands whose results are read back;
// image comparisons live in tests/scenes.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pomtest {

#define POMTEST_CHECK(call)                                                                     \
  do {                                                                                          \
    VkResult pomtest_r = (call);                                                                \
    if (pomtest_r != VK_SUCCESS)                                                                \
      throw std::runtime_error(std::string(#call) + " failed with " + std::to_string(pomtest_r) + \
                               " at " __FILE__ ":" + std::to_string(__LINE__));                 \
  } while (0)

constexpr const char* kLayerName = "VK_LAYER_POMEGRANATE_sort_everywhere";

VkInstance create_instance(bool with_layer, const std::vector<const char*>& extensions = {});

struct Device {
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t family = 0;
  VkPhysicalDeviceMemoryProperties memory{};
};

Device create_device(VkInstance instance, const std::vector<const char*>& extensions = {},
                     const void* features_chain = nullptr);
void destroy_device(Device& d);

struct HostBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize size = 0;
};

HostBuffer create_host_buffer(const Device& d, VkDeviceSize size);
void destroy_host_buffer(const Device& d, HostBuffer& b);
std::vector<uint32_t> read_words(const HostBuffer& b);

VkCommandPool create_pool(const Device& d, VkCommandPoolCreateFlags flags = 0);
VkCommandBuffer allocate(const Device& d, VkCommandPool pool,
                         VkCommandBufferLevel level = VK_COMMAND_BUFFER_LEVEL_PRIMARY);
void begin(VkCommandBuffer cb, VkCommandBufferUsageFlags flags = 0,
           const VkCommandBufferInheritanceInfo* inheritance = nullptr);
void submit_and_wait(const Device& d, const std::vector<VkCommandBuffer>& cbs);

}  // namespace pomtest
