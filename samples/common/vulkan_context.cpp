// VulkanContext (vulkan_context.h): instance, device and queue selection, memory types,
// one-shot submissions.
#include "vulkan_context.h"

#include "vk_check.h"
#include "window_presenter.h"

#include <vulkan/vk_pomegranate_parallel_api.h>

#include <cstring>
#include <vector>

namespace pom::samples {

VulkanContext::VulkanContext(const std::string& application_name, bool presentable, bool parallel_api) {
  try {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = application_name.c_str();
    app.pEngineName = "pomegranate-samples";
    app.apiVersion = VK_API_VERSION_1_1;
    VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    instance_info.pApplicationInfo = &app;
    if (presentable) instance_info.ppEnabledExtensionNames = window_instance_extensions(&instance_info.enabledExtensionCount);
    const VkResult created = vkCreateInstance(&instance_info, nullptr, &instance_);
    SAMPLE_CHECK(created != VK_ERROR_LAYER_NOT_PRESENT,
                 "vkCreateInstance: a layer in VK_INSTANCE_LAYERS was not found; is VK_ADD_LAYER_PATH "
                 "set to the build's icd_json directory?");
    SAMPLE_CHECK(created != VK_ERROR_INCOMPATIBLE_DRIVER,
                 "vkCreateInstance: no Vulkan driver; set VK_ICD_FILENAMES to lavapipe's ICD "
                 "(/usr/share/vulkan/icd.d/lvp_icd.x86_64.json)");
    SAMPLE_CHECK_VK(created);

    uint32_t device_count = 0;
    SAMPLE_CHECK_VK(vkEnumeratePhysicalDevices(instance_, &device_count, nullptr));
    std::vector<VkPhysicalDevice> devices(device_count);
    SAMPLE_CHECK_VK(vkEnumeratePhysicalDevices(instance_, &device_count, devices.data()));
    for (VkPhysicalDevice candidate : devices) {
      uint32_t family_count = 0;
      vkGetPhysicalDeviceQueueFamilyProperties(candidate, &family_count, nullptr);
      std::vector<VkQueueFamilyProperties> families(family_count);
      vkGetPhysicalDeviceQueueFamilyProperties(candidate, &family_count, families.data());
      for (uint32_t i = 0; i < family_count && physical_device_ == VK_NULL_HANDLE; ++i) {
        if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
          physical_device_ = candidate;
          queue_family_ = i;
        }
      }
      if (physical_device_ != VK_NULL_HANDLE) break;
    }
    SAMPLE_CHECK(physical_device_ != VK_NULL_HANDLE, "no Vulkan device with a graphics queue");
    vkGetPhysicalDeviceProperties(physical_device_, &properties_);
    vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_);

    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(physical_device_, &supported);
    VkPhysicalDeviceFeatures enabled{};
    enabled.occlusionQueryPrecise = supported.occlusionQueryPrecise;
    precise_occlusion_ = supported.occlusionQueryPrecise == VK_TRUE;

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue_info.queueFamilyIndex = queue_family_;
    queue_info.queueCount = 1;
    queue_info.pQueuePriorities = &priority;
    VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    device_info.queueCreateInfoCount = 1;
    device_info.pQueueCreateInfos = &queue_info;
    device_info.pEnabledFeatures = &enabled;
    std::vector<const char*> extensions;
    if (presentable) extensions.push_back(window_device_extension());
    if (parallel_api) {
      uint32_t count = 0;
      SAMPLE_CHECK_VK(vkEnumerateDeviceExtensionProperties(physical_device_, nullptr, &count, nullptr));
      std::vector<VkExtensionProperties> offered(count);
      SAMPLE_CHECK_VK(vkEnumerateDeviceExtensionProperties(physical_device_, nullptr, &count, offered.data()));
      bool found = false;
      for (const VkExtensionProperties& e : offered)
        found = found || std::strcmp(e.extensionName, VK_POMEGRANATE_PARALLEL_API_EXTENSION_NAME) == 0;
      SAMPLE_CHECK(found, std::string("--contexts needs the device extension " VK_POMEGRANATE_PARALLEL_API_EXTENSION_NAME
                                      ", which the device '") +
                              properties_.deviceName +
                              "' does not offer: run through the Pomegranate layer "
                              "(VK_INSTANCE_LAYERS=VK_LAYER_POMEGRANATE_sort_everywhere) in capture or pomegranate mode");
      extensions.push_back(VK_POMEGRANATE_PARALLEL_API_EXTENSION_NAME);
    }
    device_info.enabledExtensionCount = uint32_t(extensions.size());
    device_info.ppEnabledExtensionNames = extensions.data();
    SAMPLE_CHECK_VK(vkCreateDevice(physical_device_, &device_info, nullptr, &device_));
    vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool_info.queueFamilyIndex = queue_family_;
    SAMPLE_CHECK_VK(vkCreateCommandPool(device_, &pool_info, nullptr, &command_pool_));
  } catch (...) {
    destroy();
    throw;
  }
}

VulkanContext::~VulkanContext() { destroy(); }

void VulkanContext::destroy() {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);  // teardown: nothing useful to do with a failure here
    if (command_pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device_, command_pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
  command_pool_ = VK_NULL_HANDLE;
  device_ = VK_NULL_HANDLE;
  instance_ = VK_NULL_HANDLE;
}

uint32_t VulkanContext::memory_type(uint32_t type_bits, VkMemoryPropertyFlags required) const {
  for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & required) == required) return i;
  throw_sample_failure("no memory type with property flags " + std::to_string(required), __FILE__, __LINE__);
}

void VulkanContext::run_once(const std::function<void(VkCommandBuffer)>& record) const {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = command_pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  SAMPLE_CHECK_VK(vkAllocateCommandBuffers(device_, &alloc, &cmd));
  VkFence fence = VK_NULL_HANDLE;
  try {
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    SAMPLE_CHECK_VK(vkBeginCommandBuffer(cmd, &begin));
    record(cmd);
    SAMPLE_CHECK_VK(vkEndCommandBuffer(cmd));
    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    SAMPLE_CHECK_VK(vkCreateFence(device_, &fence_info, nullptr, &fence));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    SAMPLE_CHECK_VK(vkQueueSubmit(queue_, 1, &submit, fence));
    SAMPLE_CHECK_VK(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX));
  } catch (...) {
    vkDeviceWaitIdle(device_);
    if (fence != VK_NULL_HANDLE) vkDestroyFence(device_, fence, nullptr);
    vkFreeCommandBuffers(device_, command_pool_, 1, &cmd);
    throw;
  }
  vkDestroyFence(device_, fence, nullptr);
  vkFreeCommandBuffers(device_, command_pool_, 1, &cmd);
}

}  // namespace pom::samples
