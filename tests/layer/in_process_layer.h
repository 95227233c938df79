// The layer's own code (pom_layer_core) run inside the test process, on top of the
// Vulkan loader, so tests can look at what the layer captured and tracked: its device
// state, command lists and object maps. The instance and device are created by calling
// the layer's vkCreateInstance / vkCreateDevice with the loader-style chain structures a
// real loader would pass (VkLayerInstanceCreateInfo / VkLayerDeviceCreateInfo), whose
// "next" functions are the loader's: below the layer the loader then runs its own chain,
// here lavapipe with VK_LAYER_KHRONOS_validation, whose ERROR messages are counted.
// Every Vulkan function the tests call is fetched through the layer's
// vkGetInstanceProcAddr / vkGetDeviceProcAddr, as an application's would be.
#pragma once

#include <vulkan/vulkan.h>

#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace pomtest {

#define POMTEST_VK(call)                                                                             \
  do {                                                                                               \
    VkResult pomtest_vk_r = (call);                                                                  \
    if (pomtest_vk_r != VK_SUCCESS)                                                                  \
      throw std::runtime_error(std::string(#call) + " failed with " + std::to_string(pomtest_vk_r) + \
                               " at " __FILE__ ":" + std::to_string(__LINE__));                      \
  } while (0)

#define POMTEST_INSTANCE_FUNCTIONS(X)       \
  X(DestroyInstance)                        \
  X(EnumeratePhysicalDevices)               \
  X(GetPhysicalDeviceProperties)            \
  X(GetPhysicalDeviceMemoryProperties)      \
  X(GetPhysicalDeviceQueueFamilyProperties) \
  X(CreateDevice)                           \
  X(CreateDebugUtilsMessengerEXT)           \
  X(DestroyDebugUtilsMessengerEXT)

#define POMTEST_DEVICE_FUNCTIONS(X) \
  X(DestroyDevice)                  \
  X(DeviceWaitIdle)                 \
  X(GetDeviceQueue)                 \
  X(CreateCommandPool)              \
  X(DestroyCommandPool)             \
  X(AllocateCommandBuffers)         \
  X(FreeCommandBuffers)             \
  X(BeginCommandBuffer)             \
  X(EndCommandBuffer)               \
  X(CreateBuffer)                   \
  X(DestroyBuffer)                  \
  X(GetBufferMemoryRequirements)    \
  X(BindBufferMemory)               \
  X(CreateImage)                    \
  X(DestroyImage)                   \
  X(GetImageMemoryRequirements)     \
  X(BindImageMemory)                \
  X(AllocateMemory)                 \
  X(FreeMemory)                     \
  X(CreateImageView)                \
  X(DestroyImageView)               \
  X(CreateRenderPass)               \
  X(CreateRenderPass2)              \
  X(DestroyRenderPass)              \
  X(CreateFramebuffer)              \
  X(DestroyFramebuffer)             \
  X(CreateShaderModule)             \
  X(DestroyShaderModule)            \
  X(CreateDescriptorSetLayout)      \
  X(DestroyDescriptorSetLayout)     \
  X(CreatePipelineLayout)           \
  X(DestroyPipelineLayout)          \
  X(CreateGraphicsPipelines)        \
  X(DestroyPipeline)                \
  X(CreateDescriptorPool)           \
  X(DestroyDescriptorPool)          \
  X(AllocateDescriptorSets)         \
  X(UpdateDescriptorSets)           \
  X(CmdBindPipeline)                \
  X(CmdSetViewport)                 \
  X(CmdSetScissor)                  \
  X(CmdBindVertexBuffers)           \
  X(CmdBindIndexBuffer)             \
  X(CmdBindDescriptorSets)          \
  X(CmdPushConstants)               \
  X(CmdDraw)                        \
  X(CmdDrawIndexed)                 \
  X(CmdBeginRenderPass)             \
  X(CmdEndRenderPass)               \
  X(CmdBeginRenderPass2)            \
  X(CmdEndRenderPass2)              \
  X(CmdBeginRendering)              \
  X(CmdEndRendering)                \
  X(CmdExecuteCommands)             \
  X(CmdSetDeviceMask)               \
  X(CmdSetCullMode)                 \
  X(CmdSetPrimitiveTopology)        \
  X(CmdSetDepthBoundsTestEnable)    \
  X(CmdBindVertexBuffers2)          \
  X(CmdClearAttachments)

struct VulkanFunctions {
#define POMTEST_MEMBER(name) PFN_vk##name name = nullptr;
  POMTEST_INSTANCE_FUNCTIONS(POMTEST_MEMBER)
  POMTEST_DEVICE_FUNCTIONS(POMTEST_MEMBER)
#undef POMTEST_MEMBER
};

class InProcessLayer {
 public:
  InProcessLayer();  // instance, lavapipe device and queue; throws on failure
  ~InProcessLayer() { shutdown(); }
  // Destroys the device and the instance; the validation messages (leaks included)
  // stay readable.
  void shutdown();
  InProcessLayer(const InProcessLayer&) = delete;
  InProcessLayer& operator=(const InProcessLayer&) = delete;

  const VulkanFunctions& vk() const { return vk_; }
  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  uint32_t queue_family() const { return family_; }

  // The loader's own function (below the layer), to do something behind its back.
  PFN_vkVoidFunction loader_device_function(const char* name) const;

  uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags required) const;

  // ERROR messages from the validation layer so far, one per line.
  size_t validation_errors() const;
  std::string validation_messages() const;

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT types,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);
  void create_instance();
  void create_device();

  VulkanFunctions vk_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceMemoryProperties memory_{};
  VkDevice device_ = VK_NULL_HANDLE;
  uint32_t family_ = 0;

  mutable std::mutex messages_mutex_;
  std::vector<std::string> errors_;
};

}  // namespace pomtest
