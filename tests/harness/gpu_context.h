// GpuContext: one Vulkan instance + lavapipe device + graphics queue for a scene to render
// with, created either natively or through the Pomegranate layer (optionally with the
// Khronos validation layer below it). It also owns every object the harness helpers create,
// destroying them in reverse order when the context goes away, so scenes stay leak-free
// (the validation run reports leaks) without writing any teardown code themselves.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace pom::harness {

inline constexpr const char* kPomegranateLayerName = "VK_LAYER_POMEGRANATE_sort_everywhere";
inline constexpr const char* kValidationLayerName = "VK_LAYER_KHRONOS_validation";

struct ContextOptions {
  bool through_layer = false;  // enable VK_LAYER_POMEGRANATE_sort_everywhere
  bool validation = false;     // enable VK_LAYER_KHRONOS_validation (below our layer)
  // Device extensions enabled besides VK_KHR_push_descriptor (the layer's own, say).
  std::vector<std::string> device_extensions;
  // Short label used in error messages ("native", "layer+validation").
  std::string describe() const;
};

// ERROR-severity messages received by the debug-utils messenger.
struct ValidationLog {
  size_t error_count = 0;
  std::vector<std::string> messages;
  std::string joined() const;  // all messages, one per line, for test output
};

class GpuContext {
 public:
  explicit GpuContext(const ContextOptions& options);
  ~GpuContext();
  GpuContext(const GpuContext&) = delete;
  GpuContext& operator=(const GpuContext&) = delete;

  const ContextOptions& options() const { return options_; }
  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  // Command pool with RESET_COMMAND_BUFFER so scenes can re-record a command buffer.
  VkCommandPool command_pool() const { return command_pool_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }

  // Snapshot of the validation errors seen so far (thread-safe: the callback may run on
  // any thread the driver or a layer uses).
  ValidationLog validation_log() const;

  // VK_KHR_push_descriptor's command (the device is created with the extension enabled).
  PFN_vkCmdPushDescriptorSetKHR cmd_push_descriptor_set = nullptr;
  // VK_EXT_vertex_input_dynamic_state's and VK_EXT_multi_draw's (likewise enabled).
  PFN_vkCmdSetVertexInputEXT cmd_set_vertex_input = nullptr;
  PFN_vkCmdDrawMultiEXT cmd_draw_multi = nullptr;
  PFN_vkCmdDrawMultiIndexedEXT cmd_draw_multi_indexed = nullptr;

  // Memory type index with all of `required` properties among `type_bits`; throws if none.
  uint32_t find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required) const;

  // Registers a destructor for an object a helper created; run in reverse order at teardown.
  void defer_destroy(std::function<void()> destroy) { pending_destroys_.push_back(std::move(destroy)); }

  // Waits for the device, destroys every object, the device and the instance. Messages that
  // validation emits during teardown (leaks) still land in validation_log(), which stays
  // readable afterwards. The destructor does the same if this was not called.
  void shutdown();

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL debug_callback(
      VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
      const VkDebugUtilsMessengerCallbackDataEXT* data, void* user_data);
  void record_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* text);

  void create_instance();
  void pick_physical_device();
  void create_device();
  void teardown() noexcept;

  ContextOptions options_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  std::vector<std::function<void()>> pending_destroys_;

  mutable std::mutex log_mutex_;
  ValidationLog log_;
};

}  // namespace pom::harness
