// Implementation of the behaviour tests' Vulkan set-up (see vulkan_fixture.h).
#include "vulkan_fixture.h"

#include <cstring>

namespace pomtest {

VkInstance create_instance(bool with_layer, const std::vector<const char*>& extensions) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "pomegranate-layer-tests";
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  if (with_layer) {
    info.enabledLayerCount = 1;
    info.ppEnabledLayerNames = &kLayerName;
  }
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkInstance instance = VK_NULL_HANDLE;
  POMTEST_CHECK(vkCreateInstance(&info, nullptr, &instance));
  return instance;
}

Device create_device(VkInstance instance, const std::vector<const char*>& extensions, const void* features_chain) {
  Device d;
  uint32_t count = 0;
  POMTEST_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  POMTEST_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
  for (VkPhysicalDevice pd : devices) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(pd, &props);
    if (props.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU) d.physical = pd;
  }
  if (!d.physical) throw std::runtime_error("no lavapipe (CPU) physical device");
  uint32_t families = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(d.physical, &families, nullptr);
  std::vector<VkQueueFamilyProperties> props(families);
  vkGetPhysicalDeviceQueueFamilyProperties(d.physical, &families, props.data());
  for (uint32_t i = 0; i < families; ++i) {
    if (props[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
      d.family = i;
      break;
    }
  }
  float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = d.family;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = features_chain;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  POMTEST_CHECK(vkCreateDevice(d.physical, &info, nullptr, &d.device));
  vkGetDeviceQueue(d.device, d.family, 0, &d.queue);
  vkGetPhysicalDeviceMemoryProperties(d.physical, &d.memory);
  return d;
}

void destroy_device(Device& d) {
  if (d.device) vkDestroyDevice(d.device, nullptr);
  d.device = VK_NULL_HANDLE;
}

HostBuffer create_host_buffer(const Device& d, VkDeviceSize size) {
  HostBuffer b;
  b.size = size;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  POMTEST_CHECK(vkCreateBuffer(d.device, &info, nullptr, &b.buffer));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(d.device, b.buffer, &req);
  uint32_t type = UINT32_MAX;
  const VkMemoryPropertyFlags want = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  for (uint32_t i = 0; i < d.memory.memoryTypeCount; ++i) {
    if ((req.memoryTypeBits & (1u << i)) && (d.memory.memoryTypes[i].propertyFlags & want) == want) {
      type = i;
      break;
    }
  }
  if (type == UINT32_MAX) throw std::runtime_error("no host-visible coherent memory type");
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = type;
  POMTEST_CHECK(vkAllocateMemory(d.device, &alloc, nullptr, &b.memory));
  POMTEST_CHECK(vkBindBufferMemory(d.device, b.buffer, b.memory, 0));
  POMTEST_CHECK(vkMapMemory(d.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
  std::memset(b.mapped, 0, size);
  return b;
}

void destroy_host_buffer(const Device& d, HostBuffer& b) {
  if (b.buffer) vkDestroyBuffer(d.device, b.buffer, nullptr);
  if (b.memory) vkFreeMemory(d.device, b.memory, nullptr);
  b = HostBuffer{};
}

std::vector<uint32_t> read_words(const HostBuffer& b) {
  const auto* words = static_cast<const uint32_t*>(b.mapped);
  return std::vector<uint32_t>(words, words + b.size / 4);
}

VkCommandPool create_pool(const Device& d, VkCommandPoolCreateFlags flags) {
  VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  info.flags = flags;
  info.queueFamilyIndex = d.family;
  VkCommandPool pool = VK_NULL_HANDLE;
  POMTEST_CHECK(vkCreateCommandPool(d.device, &info, nullptr, &pool));
  return pool;
}

VkCommandBuffer allocate(const Device& d, VkCommandPool pool, VkCommandBufferLevel level) {
  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = pool;
  info.level = level;
  info.commandBufferCount = 1;
  VkCommandBuffer cb = VK_NULL_HANDLE;
  POMTEST_CHECK(vkAllocateCommandBuffers(d.device, &info, &cb));
  return cb;
}

void begin(VkCommandBuffer cb, VkCommandBufferUsageFlags flags, const VkCommandBufferInheritanceInfo* inheritance) {
  VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  info.flags = flags;
  info.pInheritanceInfo = inheritance;
  POMTEST_CHECK(vkBeginCommandBuffer(cb, &info));
}

void submit_and_wait(const Device& d, const std::vector<VkCommandBuffer>& cbs) {
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = static_cast<uint32_t>(cbs.size());
  submit.pCommandBuffers = cbs.data();
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  POMTEST_CHECK(vkCreateFence(d.device, &fence_info, nullptr, &fence));
  VkResult r = vkQueueSubmit(d.queue, 1, &submit, fence);
  if (r == VK_SUCCESS) r = vkWaitForFences(d.device, 1, &fence, VK_TRUE, UINT64_MAX);
  vkDestroyFence(d.device, fence, nullptr);
  POMTEST_CHECK(r);
}

}  // namespace pomtest
