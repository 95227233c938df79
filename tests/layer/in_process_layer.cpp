// InProcessLayer (in_process_layer.h): the loader-side half of the layer interface,
// played by the test: it builds the chain structures, points them at the loader, and
// gives the layer's new dispatchable objects their loader dispatch pointer.
#include "in_process_layer.h"

#include <vulkan/vk_layer.h>

#include <cstring>

#include "entry_points.h"

// pom_layer_core is built with VK_NO_PROTOTYPES; the loader's entry point is declared here.
extern "C" VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkGetInstanceProcAddr(VkInstance instance, const char* name);
extern "C" VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkGetDeviceProcAddr(VkDevice device, const char* name);

namespace pomtest {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

// What the loader's callback does: a new dispatchable object of the device (the layer's
// internal command buffers) gets the device's dispatch pointer in its first word.
VKAPI_ATTR VkResult VKAPI_CALL set_device_loader_data(VkDevice device, void* object) {
  *static_cast<void**>(object) = *reinterpret_cast<void**>(device);
  return VK_SUCCESS;
}

}  // namespace

InProcessLayer::InProcessLayer() {
  create_instance();
  create_device();
}

void InProcessLayer::shutdown() {
  if (device_) vk_.DestroyDevice(device_, nullptr);
  if (messenger_) vk_.DestroyDebugUtilsMessengerEXT(instance_, messenger_, nullptr);
  if (instance_) vk_.DestroyInstance(instance_, nullptr);
  device_ = VK_NULL_HANDLE;
  messenger_ = VK_NULL_HANDLE;
  instance_ = VK_NULL_HANDLE;
}

void InProcessLayer::create_instance() {
  VkLayerInstanceLink link{};
  link.pfnNextGetInstanceProcAddr = &vkGetInstanceProcAddr;
  VkLayerInstanceCreateInfo chain{VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO};
  chain.function = VK_LAYER_LINK_INFO;
  chain.u.pLayerInfo = &link;

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "pom_render_pass_plan_tests";
  app.apiVersion = VK_API_VERSION_1_3;
  const char* layers[] = {kValidationLayer};
  const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pNext = &chain;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = 1;
  info.ppEnabledLayerNames = layers;
  info.enabledExtensionCount = 1;
  info.ppEnabledExtensionNames = extensions;
  POMTEST_VK(pom::layer_CreateInstance(&info, nullptr, &instance_));

#define POMTEST_LOAD(name) \
  vk_.name = reinterpret_cast<PFN_vk##name>(pom::layer_GetInstanceProcAddr(instance_, "vk" #name));
  POMTEST_INSTANCE_FUNCTIONS(POMTEST_LOAD)
#undef POMTEST_LOAD

  VkDebugUtilsMessengerCreateInfoEXT messenger{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
  messenger.pfnUserCallback = &InProcessLayer::on_message;
  messenger.pUserData = this;
  POMTEST_VK(vk_.CreateDebugUtilsMessengerEXT(instance_, &messenger, nullptr, &messenger_));

  uint32_t count = 0;
  POMTEST_VK(vk_.EnumeratePhysicalDevices(instance_, &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  POMTEST_VK(vk_.EnumeratePhysicalDevices(instance_, &count, devices.data()));
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties props{};
    vk_.GetPhysicalDeviceProperties(d, &props);
    if (std::strstr(props.deviceName, "llvmpipe")) physical_ = d;
  }
  if (!physical_) throw std::runtime_error("no lavapipe device (is VK_DRIVER_FILES set to lavapipe?)");
  vk_.GetPhysicalDeviceMemoryProperties(physical_, &memory_);
  uint32_t families = 0;
  vk_.GetPhysicalDeviceQueueFamilyProperties(physical_, &families, nullptr);
  std::vector<VkQueueFamilyProperties> props(families);
  vk_.GetPhysicalDeviceQueueFamilyProperties(physical_, &families, props.data());
  for (uint32_t i = families; i-- > 0;)
    if (props[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) family_ = i;
}

void InProcessLayer::create_device() {
  VkLayerDeviceLink link{};
  link.pfnNextGetInstanceProcAddr = &vkGetInstanceProcAddr;
  link.pfnNextGetDeviceProcAddr = &vkGetDeviceProcAddr;
  VkLayerDeviceCreateInfo loader_data{VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO};
  loader_data.function = VK_LOADER_DATA_CALLBACK;
  loader_data.u.pfnSetDeviceLoaderData = &set_device_loader_data;
  VkLayerDeviceCreateInfo chain{VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO};
  chain.pNext = &loader_data;
  chain.function = VK_LAYER_LINK_INFO;
  chain.u.pLayerInfo = &link;

  VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  features13.pNext = &chain;
  features13.dynamicRendering = VK_TRUE;
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = family_;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkPhysicalDeviceFeatures features{};
  features.fillModeNonSolid = VK_TRUE;  // lavapipe has it; the planner tests use polygon modes
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = &features13;
  info.pEnabledFeatures = &features;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  POMTEST_VK(vk_.CreateDevice(physical_, &info, nullptr, &device_));
#define POMTEST_LOAD(name) \
  vk_.name = reinterpret_cast<PFN_vk##name>(pom::layer_GetDeviceProcAddr(device_, "vk" #name));
  POMTEST_DEVICE_FUNCTIONS(POMTEST_LOAD)
#undef POMTEST_LOAD
#define POMTEST_CHECK_LOADED(name) \
  if (!vk_.name) throw std::runtime_error("vk" #name " not found through the layer");
  POMTEST_DEVICE_FUNCTIONS(POMTEST_CHECK_LOADED)
#undef POMTEST_CHECK_LOADED
}

PFN_vkVoidFunction InProcessLayer::loader_device_function(const char* name) const {
  return vkGetDeviceProcAddr(device_, name);
}

uint32_t InProcessLayer::memory_type(uint32_t type_bits, VkMemoryPropertyFlags required) const {
  for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & required) == required) return i;
  throw std::runtime_error("no suitable memory type");
}

VKAPI_ATTR VkBool32 VKAPI_CALL InProcessLayer::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                          VkDebugUtilsMessageTypeFlagsEXT,
                                                          const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                          void* self) {
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    auto* layer = static_cast<InProcessLayer*>(self);
    std::lock_guard<std::mutex> lock(layer->messages_mutex_);
    layer->errors_.push_back(data && data->pMessage ? data->pMessage : "(no message)");
  }
  return VK_FALSE;
}

size_t InProcessLayer::validation_errors() const {
  std::lock_guard<std::mutex> lock(messages_mutex_);
  return errors_.size();
}

std::string InProcessLayer::validation_messages() const {
  std::lock_guard<std::mutex> lock(messages_mutex_);
  std::string all;
  for (const std::string& m : errors_) all += m + "\n";
  return all;
}

}  // namespace pomtest
