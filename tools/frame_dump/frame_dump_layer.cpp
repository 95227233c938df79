// VK_LAYER_POMEGRANATE_frame_dump: a Vulkan layer that writes chosen presented frames to
// PNG files, for applications that have no screenshot option of their own (vkcube). The
// application tests and `pomegranate compare` place it below the layer under test, so
// what it dumps is exactly what reaches the driver's present.
//
// Configuration (environment):
//   POM_FRAME_DUMP_FRAMES  frames to dump, 1-based present count: "10,30" or "1-3,50"
//   POM_FRAME_DUMP_DIR     directory for the PNGs (default "."); files are named
//                          frame_<N>.png, or frame_<N>_swapchain<i>.png when one present
//                          shows several swapchains.
//
// How a dump works: swapchains are created with TRANSFER_SRC usage added; at a dumped
// present, the layer submits a copy of the presented image to a host buffer on the
// present queue, waiting on the present's wait semaphores and signalling a semaphore
// of its own, which the present then waits on instead. The image goes
// PRESENT_SRC -> TRANSFER_SRC -> PRESENT_SRC around the copy.
#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include <atomic>
#include <cerrno>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "frame_png.h"

#define POM_EXPORT extern "C" __attribute__((visibility("default")))

namespace {

using pom_frame_dump::PixelOrder;
using pom_frame_dump::PixelOrderOf;
using pom_frame_dump::WritePng;

constexpr const char* kLayerName = "VK_LAYER_POMEGRANATE_frame_dump";

void Log(const char* format, ...) __attribute__((format(printf, 1, 2)));
void Log(const char* format, ...) {
  char message[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(message, sizeof(message), format, args);
  va_end(args);
  std::fprintf(stderr, "pom_frame_dump: %s\n", message);
}

// ---------------------------------------------------------------------------------------
// Configuration, read once per process.

struct Config {
  std::set<uint64_t> frames;
  std::string directory = ".";
};

// Parses "10,30" or "1-3,50"; malformed items are reported and skipped, never fatal,
// because a layer must not take the application down over its own settings.
std::set<uint64_t> ParseFrameList(const char* text) {
  std::set<uint64_t> frames;
  std::string list = text ? text : "";
  size_t start = 0;
  while (start <= list.size()) {
    size_t end = list.find(',', start);
    if (end == std::string::npos) end = list.size();
    const std::string item = list.substr(start, end - start);
    start = end + 1;
    if (item.empty()) continue;
    char* rest = nullptr;
    errno = 0;
    const unsigned long long first = std::strtoull(item.c_str(), &rest, 10);
    unsigned long long last = first;
    if (errno == 0 && *rest == '-') last = std::strtoull(rest + 1, &rest, 10);
    if (errno != 0 || *rest != '\0' || first == 0 || last < first || last - first > 100000) {
      Log("ignoring malformed frame list item '%s' in POM_FRAME_DUMP_FRAMES", item.c_str());
      continue;
    }
    for (unsigned long long frame = first; frame <= last; ++frame) frames.insert(frame);
  }
  return frames;
}

const Config& GetConfig() {
  static const Config config = [] {
    Config parsed;
    parsed.frames = ParseFrameList(std::getenv("POM_FRAME_DUMP_FRAMES"));
    if (const char* directory = std::getenv("POM_FRAME_DUMP_DIR"); directory && *directory)
      parsed.directory = directory;
    Log("loaded; dumping %zu frame(s) to %s", parsed.frames.size(), parsed.directory.c_str());
    return parsed;
  }();
  return config;
}

// ---------------------------------------------------------------------------------------
// Per-instance and per-device state, found by dispatch key (the loader's dispatch table
// pointer stored in the first word of every dispatchable handle).

using DispatchKey = void*;
template <typename Handle>
DispatchKey GetKey(Handle handle) {
  return *reinterpret_cast<DispatchKey*>(handle);
}

struct InstanceData {
  VkInstance instance = VK_NULL_HANDLE;
  PFN_vkGetInstanceProcAddr next_get_instance_proc_addr = nullptr;
  PFN_vkDestroyInstance DestroyInstance = nullptr;
  PFN_vkGetPhysicalDeviceMemoryProperties GetPhysicalDeviceMemoryProperties = nullptr;
  PFN_vkGetPhysicalDeviceQueueFamilyProperties GetPhysicalDeviceQueueFamilyProperties = nullptr;
  // Null when the application did not enable VK_KHR_surface.
  PFN_vkGetPhysicalDeviceSurfaceCapabilitiesKHR GetPhysicalDeviceSurfaceCapabilitiesKHR = nullptr;
};

struct SwapchainData {
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent = {};
  bool copyable = false;  // TRANSFER_SRC was added and the format is one we can write
  std::vector<VkImage> images;
};

// The next layer's device functions this layer calls or intercepts.
#define POM_DEVICE_FUNCTIONS(X)  \
  X(DestroyDevice)               \
  X(GetDeviceQueue)              \
  X(GetDeviceQueue2)             \
  X(CreateSwapchainKHR)          \
  X(DestroySwapchainKHR)         \
  X(GetSwapchainImagesKHR)       \
  X(QueuePresentKHR)             \
  X(DeviceWaitIdle)              \
  X(CreateCommandPool)           \
  X(DestroyCommandPool)          \
  X(AllocateCommandBuffers)      \
  X(FreeCommandBuffers)          \
  X(BeginCommandBuffer)          \
  X(EndCommandBuffer)            \
  X(CmdPipelineBarrier)          \
  X(CmdCopyImageToBuffer)        \
  X(CreateBuffer)                \
  X(DestroyBuffer)               \
  X(GetBufferMemoryRequirements) \
  X(AllocateMemory)              \
  X(FreeMemory)                  \
  X(BindBufferMemory)            \
  X(MapMemory)                   \
  X(UnmapMemory)                 \
  X(InvalidateMappedMemoryRanges) \
  X(QueueSubmit)                 \
  X(CreateSemaphore)             \
  X(DestroySemaphore)            \
  X(CreateFence)                 \
  X(DestroyFence)                \
  X(WaitForFences)

struct DeviceDispatch {
#define POM_DECLARE_MEMBER(name) PFN_vk##name name = nullptr;
  POM_DEVICE_FUNCTIONS(POM_DECLARE_MEMBER)
#undef POM_DECLARE_MEMBER
};

struct DeviceData {
  VkDevice device = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  InstanceData* instance = nullptr;
  PFN_vkGetDeviceProcAddr next_get_device_proc_addr = nullptr;
  PFN_vkSetDeviceLoaderData set_device_loader_data = nullptr;
  DeviceDispatch next;
  VkPhysicalDeviceMemoryProperties memory_properties = {};
  std::vector<VkQueueFamilyProperties> queue_families;

  std::mutex mutex;  // guards everything below
  std::unordered_map<VkQueue, uint32_t> queue_family_of;
  std::unordered_map<VkSwapchainKHR, SwapchainData> swapchains;
  std::unordered_map<uint32_t, VkCommandPool> command_pool_of_family;
  // Semaphores handed to presents. There is no way to learn when a present has finished
  // waiting on one, so they are only destroyed with the device (dumps are few).
  std::vector<VkSemaphore> present_semaphores;
};

std::mutex g_maps_mutex;
std::unordered_map<DispatchKey, std::unique_ptr<InstanceData>> g_instances;
std::unordered_map<DispatchKey, std::unique_ptr<DeviceData>> g_devices;
std::atomic<uint64_t> g_present_count{0};

template <typename Handle>
InstanceData* FindInstance(Handle handle) {
  std::lock_guard<std::mutex> lock(g_maps_mutex);
  auto it = g_instances.find(GetKey(handle));
  return it == g_instances.end() ? nullptr : it->second.get();
}

template <typename Handle>
DeviceData* FindDevice(Handle handle) {
  std::lock_guard<std::mutex> lock(g_maps_mutex);
  auto it = g_devices.find(GetKey(handle));
  return it == g_devices.end() ? nullptr : it->second.get();
}

// ---------------------------------------------------------------------------------------
// Dumping a presented image.

bool FindHostVisibleMemoryType(const VkPhysicalDeviceMemoryProperties& properties, uint32_t allowed_types,
                               uint32_t* type_index, bool* coherent) {
  // Prefer cached memory: the CPU reads the whole image back.
  const VkMemoryPropertyFlags preferences[] = {
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_CACHED_BIT,
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
  };
  for (VkMemoryPropertyFlags wanted : preferences) {
    for (uint32_t i = 0; i < properties.memoryTypeCount; ++i) {
      const VkMemoryPropertyFlags flags = properties.memoryTypes[i].propertyFlags;
      if ((allowed_types & (1u << i)) && (flags & wanted) == wanted) {
        *type_index = i;
        *coherent = (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
        return true;
      }
    }
  }
  return false;
}

// One image being copied back for a dump.
struct Readback {
  std::string path;
  VkExtent2D extent = {};
  PixelOrder order = PixelOrder::kUnsupported;
  VkImage image = VK_NULL_HANDLE;
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  bool coherent = true;
};

void DestroyReadback(DeviceData* device, Readback* readback) {
  if (readback->buffer) device->next.DestroyBuffer(device->device, readback->buffer, nullptr);
  if (readback->memory) device->next.FreeMemory(device->device, readback->memory, nullptr);
  readback->buffer = VK_NULL_HANDLE;
  readback->memory = VK_NULL_HANDLE;
}

#define POM_CHECK(call)                                                   \
  do {                                                                    \
    const VkResult pom_result = (call);                                   \
    if (pom_result != VK_SUCCESS) {                                       \
      Log("%s failed: VkResult %d", #call, static_cast<int>(pom_result)); \
      return pom_result;                                                  \
    }                                                                     \
  } while (0)

VkResult CreateReadbackBuffer(DeviceData* device, Readback* readback) {
  readback->size = VkDeviceSize(readback->extent.width) * readback->extent.height * 4;
  VkBufferCreateInfo buffer_info = {VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  buffer_info.size = readback->size;
  buffer_info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  buffer_info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  POM_CHECK(device->next.CreateBuffer(device->device, &buffer_info, nullptr, &readback->buffer));
  VkMemoryRequirements requirements;
  device->next.GetBufferMemoryRequirements(device->device, readback->buffer, &requirements);
  VkMemoryAllocateInfo allocate_info = {VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  allocate_info.allocationSize = requirements.size;
  if (!FindHostVisibleMemoryType(device->memory_properties, requirements.memoryTypeBits,
                                 &allocate_info.memoryTypeIndex, &readback->coherent)) {
    Log("no host-visible memory type for the readback buffer");
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  POM_CHECK(device->next.AllocateMemory(device->device, &allocate_info, nullptr, &readback->memory));
  POM_CHECK(device->next.BindBufferMemory(device->device, readback->buffer, readback->memory, 0));
  return VK_SUCCESS;
}

void RecordReadbackCommands(DeviceData* device, VkCommandBuffer command_buffer, const Readback& readback) {
  const VkImageSubresourceRange color_layer0 = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  VkImageMemoryBarrier to_transfer = {VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  // The wait semaphores already order the application's rendering before this; the
  // write access mask also covers a present that waited on nothing (same-queue order).
  to_transfer.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  to_transfer.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  to_transfer.oldLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  to_transfer.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  to_transfer.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_transfer.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_transfer.image = readback.image;
  to_transfer.subresourceRange = color_layer0;
  device->next.CmdPipelineBarrier(command_buffer, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                                  0, 0, nullptr, 0, nullptr, 1, &to_transfer);

  VkBufferImageCopy region = {};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {readback.extent.width, readback.extent.height, 1};
  device->next.CmdCopyImageToBuffer(command_buffer, readback.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                    readback.buffer, 1, &region);

  VkImageMemoryBarrier back_to_present = to_transfer;
  back_to_present.srcAccessMask = 0;  // a read needs no availability operation
  back_to_present.dstAccessMask = 0;  // the semaphore signal orders the present
  back_to_present.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  back_to_present.newLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  VkBufferMemoryBarrier to_host = {VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
  to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  to_host.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_host.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_host.buffer = readback.buffer;
  to_host.size = VK_WHOLE_SIZE;
  device->next.CmdPipelineBarrier(command_buffer, VK_PIPELINE_STAGE_TRANSFER_BIT,
                                  VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT | VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1,
                                  &to_host, 1, &back_to_present);
}

VkResult GetCommandPool(DeviceData* device, uint32_t queue_family, VkCommandPool* pool) {
  auto it = device->command_pool_of_family.find(queue_family);
  if (it != device->command_pool_of_family.end()) {
    *pool = it->second;
    return VK_SUCCESS;
  }
  VkCommandPoolCreateInfo pool_info = {VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pool_info.queueFamilyIndex = queue_family;
  POM_CHECK(device->next.CreateCommandPool(device->device, &pool_info, nullptr, pool));
  device->command_pool_of_family[queue_family] = *pool;
  return VK_SUCCESS;
}

// Everything one dumped present needs besides the readbacks themselves.
struct DumpSubmission {
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer command_buffer = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  VkSemaphore present_semaphore = VK_NULL_HANDLE;
  bool submitted = false;
};

// Records and submits the copies of every dumpable image in this present. On success
// the present must wait on submission->present_semaphore instead of its own semaphores
// (the submission consumed those).
VkResult SubmitReadbacks(DeviceData* device, VkQueue queue, const VkPresentInfoKHR* present_info, uint64_t frame,
                         std::vector<Readback>* readbacks, DumpSubmission* submission) {
  uint32_t queue_family = 0;
  {
    auto it = device->queue_family_of.find(queue);
    if (it == device->queue_family_of.end()) {
      Log("frame %llu: present on a queue this layer did not see created; not dumped",
          static_cast<unsigned long long>(frame));
      return VK_ERROR_INITIALIZATION_FAILED;
    }
    queue_family = it->second;
  }
  const VkQueueFlags transfer_capable = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT | VK_QUEUE_TRANSFER_BIT;
  if (queue_family >= device->queue_families.size() ||
      !(device->queue_families[queue_family].queueFlags & transfer_capable)) {
    Log("frame %llu: present queue family %u cannot copy; not dumped", static_cast<unsigned long long>(frame),
        queue_family);
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }

  for (uint32_t i = 0; i < present_info->swapchainCount; ++i) {
    auto it = device->swapchains.find(present_info->pSwapchains[i]);
    if (it == device->swapchains.end() || !it->second.copyable) {
      Log("frame %llu: swapchain %u is not copyable (unknown, no TRANSFER_SRC, or unsupported format); not dumped",
          static_cast<unsigned long long>(frame), i);
      continue;
    }
    const SwapchainData& swapchain = it->second;
    const uint32_t image_index = present_info->pImageIndices[i];
    if (image_index >= swapchain.images.size()) {
      Log("frame %llu: image index %u out of range", static_cast<unsigned long long>(frame), image_index);
      continue;
    }
    Readback readback;
    readback.path = GetConfig().directory + "/frame_" + std::to_string(frame) +
                    (present_info->swapchainCount > 1 ? "_swapchain" + std::to_string(i) : "") + ".png";
    readback.extent = swapchain.extent;
    readback.order = PixelOrderOf(swapchain.format);
    readback.image = swapchain.images[image_index];
    readbacks->push_back(readback);
    POM_CHECK(CreateReadbackBuffer(device, &readbacks->back()));
  }
  if (readbacks->empty()) return VK_ERROR_FEATURE_NOT_PRESENT;

  POM_CHECK(GetCommandPool(device, queue_family, &submission->pool));
  VkCommandBufferAllocateInfo allocate_info = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate_info.commandPool = submission->pool;
  allocate_info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocate_info.commandBufferCount = 1;
  POM_CHECK(device->next.AllocateCommandBuffers(device->device, &allocate_info, &submission->command_buffer));
  // A command buffer made by a layer has no loader dispatch pointer until we set one.
  POM_CHECK(device->set_device_loader_data(device->device, submission->command_buffer));

  VkCommandBufferBeginInfo begin_info = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin_info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  POM_CHECK(device->next.BeginCommandBuffer(submission->command_buffer, &begin_info));
  for (const Readback& readback : *readbacks) RecordReadbackCommands(device, submission->command_buffer, readback);
  POM_CHECK(device->next.EndCommandBuffer(submission->command_buffer));

  VkFenceCreateInfo fence_info = {VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  POM_CHECK(device->next.CreateFence(device->device, &fence_info, nullptr, &submission->fence));
  VkSemaphoreCreateInfo semaphore_info = {VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  POM_CHECK(device->next.CreateSemaphore(device->device, &semaphore_info, nullptr, &submission->present_semaphore));
  device->present_semaphores.push_back(submission->present_semaphore);

  const std::vector<VkPipelineStageFlags> wait_stages(present_info->waitSemaphoreCount,
                                                      VK_PIPELINE_STAGE_ALL_COMMANDS_BIT);
  VkSubmitInfo submit_info = {VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit_info.waitSemaphoreCount = present_info->waitSemaphoreCount;
  submit_info.pWaitSemaphores = present_info->pWaitSemaphores;
  submit_info.pWaitDstStageMask = wait_stages.data();
  submit_info.commandBufferCount = 1;
  submit_info.pCommandBuffers = &submission->command_buffer;
  submit_info.signalSemaphoreCount = 1;
  submit_info.pSignalSemaphores = &submission->present_semaphore;
  POM_CHECK(device->next.QueueSubmit(queue, 1, &submit_info, submission->fence));
  submission->submitted = true;
  return VK_SUCCESS;
}

// Waits for the copies, writes the PNGs and frees what the dump allocated.
void FinishReadbacks(DeviceData* device, uint64_t frame, std::vector<Readback>* readbacks,
                     DumpSubmission* submission) {
  bool copies_done = false;
  if (submission->submitted) {
    constexpr uint64_t kFenceTimeoutNs = 60ull * 1000 * 1000 * 1000;
    const VkResult wait_result =
        device->next.WaitForFences(device->device, 1, &submission->fence, VK_TRUE, kFenceTimeoutNs);
    if (wait_result == VK_SUCCESS) {
      copies_done = true;
    } else {
      // Freeing resources the GPU may still use would be worse than leaking them.
      Log("frame %llu: waiting for the copy failed (VkResult %d); leaking its resources",
          static_cast<unsigned long long>(frame), static_cast<int>(wait_result));
      return;
    }
  }
  for (Readback& readback : *readbacks) {
    if (copies_done && readback.memory) {
      void* mapped = nullptr;
      const VkResult map_result = device->next.MapMemory(device->device, readback.memory, 0, VK_WHOLE_SIZE, 0, &mapped);
      if (map_result != VK_SUCCESS) {
        Log("frame %llu: vkMapMemory failed: VkResult %d", static_cast<unsigned long long>(frame),
            static_cast<int>(map_result));
      } else {
        VkResult invalidate_result = VK_SUCCESS;
        if (!readback.coherent) {
          VkMappedMemoryRange range = {VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
          range.memory = readback.memory;
          range.size = VK_WHOLE_SIZE;
          invalidate_result = device->next.InvalidateMappedMemoryRanges(device->device, 1, &range);
        }
        if (invalidate_result != VK_SUCCESS) {
          Log("frame %llu: vkInvalidateMappedMemoryRanges failed: VkResult %d",
              static_cast<unsigned long long>(frame), static_cast<int>(invalidate_result));
        } else if (std::string error; WritePng(readback.path, static_cast<const uint8_t*>(mapped), readback.extent,
                                                readback.order, &error)) {
          Log("frame %llu: wrote %s (%ux%u)", static_cast<unsigned long long>(frame), readback.path.c_str(),
              readback.extent.width, readback.extent.height);
        } else {
          Log("frame %llu: %s", static_cast<unsigned long long>(frame), error.c_str());
        }
        device->next.UnmapMemory(device->device, readback.memory);
      }
    }
    DestroyReadback(device, &readback);
  }
  if (submission->command_buffer)
    device->next.FreeCommandBuffers(device->device, submission->pool, 1, &submission->command_buffer);
  if (submission->fence) device->next.DestroyFence(device->device, submission->fence, nullptr);
}

// ---------------------------------------------------------------------------------------
// Intercepted functions.

VKAPI_ATTR VkResult VKAPI_CALL FrameDump_QueuePresentKHR(VkQueue queue, const VkPresentInfoKHR* present_info) {
  DeviceData* device = FindDevice(queue);
  if (!device) {
    Log("vkQueuePresentKHR on a queue of an unknown device");
    return VK_ERROR_DEVICE_LOST;
  }
  const uint64_t frame = ++g_present_count;
  if (!GetConfig().frames.count(frame)) return device->next.QueuePresentKHR(queue, present_info);

  std::lock_guard<std::mutex> lock(device->mutex);
  std::vector<Readback> readbacks;
  DumpSubmission submission;
  const VkResult submit_result = SubmitReadbacks(device, queue, present_info, frame, &readbacks, &submission);
  VkResult present_result;
  if (submission.submitted) {
    VkPresentInfoKHR patched = *present_info;
    patched.waitSemaphoreCount = 1;
    patched.pWaitSemaphores = &submission.present_semaphore;
    present_result = device->next.QueuePresentKHR(queue, &patched);
  } else {
    // Nothing was submitted, so the application's semaphores are still pending: present
    // as the application asked.
    Log("frame %llu: not dumped (VkResult %d)", static_cast<unsigned long long>(frame),
        static_cast<int>(submit_result));
    present_result = device->next.QueuePresentKHR(queue, present_info);
  }
  FinishReadbacks(device, frame, &readbacks, &submission);
  return present_result;
}

VKAPI_ATTR VkResult VKAPI_CALL FrameDump_CreateSwapchainKHR(VkDevice device_handle,
                                                            const VkSwapchainCreateInfoKHR* create_info,
                                                            const VkAllocationCallbacks* allocator,
                                                            VkSwapchainKHR* swapchain) {
  DeviceData* device = FindDevice(device_handle);
  VkSwapchainCreateInfoKHR patched = *create_info;
  bool transfer_src_supported = false;
  if (device->instance->GetPhysicalDeviceSurfaceCapabilitiesKHR) {
    VkSurfaceCapabilitiesKHR capabilities;
    const VkResult caps_result = device->instance->GetPhysicalDeviceSurfaceCapabilitiesKHR(
        device->physical_device, create_info->surface, &capabilities);
    if (caps_result != VK_SUCCESS) {
      Log("vkGetPhysicalDeviceSurfaceCapabilitiesKHR failed: VkResult %d", static_cast<int>(caps_result));
    } else {
      transfer_src_supported = (capabilities.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
    }
  }
  if (transfer_src_supported) {
    patched.imageUsage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  } else {
    Log("surface does not support TRANSFER_SRC swapchain images; frames of this swapchain cannot be dumped");
  }
  const VkResult result = device->next.CreateSwapchainKHR(device_handle, &patched, allocator, swapchain);
  if (result != VK_SUCCESS) return result;

  SwapchainData data;
  data.format = create_info->imageFormat;
  data.extent = create_info->imageExtent;
  data.copyable = transfer_src_supported && PixelOrderOf(data.format) != PixelOrder::kUnsupported;
  if (transfer_src_supported && !data.copyable)
    Log("swapchain format %d is not supported for dumping", static_cast<int>(data.format));
  uint32_t image_count = 0;
  VkResult images_result = device->next.GetSwapchainImagesKHR(device_handle, *swapchain, &image_count, nullptr);
  if (images_result == VK_SUCCESS) {
    data.images.resize(image_count);
    images_result = device->next.GetSwapchainImagesKHR(device_handle, *swapchain, &image_count, data.images.data());
  }
  if (images_result != VK_SUCCESS) {
    Log("vkGetSwapchainImagesKHR failed: VkResult %d; frames of this swapchain cannot be dumped",
        static_cast<int>(images_result));
    data.copyable = false;
  }
  std::lock_guard<std::mutex> lock(device->mutex);
  device->swapchains[*swapchain] = std::move(data);
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL FrameDump_DestroySwapchainKHR(VkDevice device_handle, VkSwapchainKHR swapchain,
                                                         const VkAllocationCallbacks* allocator) {
  DeviceData* device = FindDevice(device_handle);
  {
    std::lock_guard<std::mutex> lock(device->mutex);
    device->swapchains.erase(swapchain);
  }
  device->next.DestroySwapchainKHR(device_handle, swapchain, allocator);
}

VKAPI_ATTR void VKAPI_CALL FrameDump_GetDeviceQueue(VkDevice device_handle, uint32_t queue_family, uint32_t index,
                                                    VkQueue* queue) {
  DeviceData* device = FindDevice(device_handle);
  device->next.GetDeviceQueue(device_handle, queue_family, index, queue);
  if (*queue) {
    std::lock_guard<std::mutex> lock(device->mutex);
    device->queue_family_of[*queue] = queue_family;
  }
}

VKAPI_ATTR void VKAPI_CALL FrameDump_GetDeviceQueue2(VkDevice device_handle, const VkDeviceQueueInfo2* queue_info,
                                                     VkQueue* queue) {
  DeviceData* device = FindDevice(device_handle);
  device->next.GetDeviceQueue2(device_handle, queue_info, queue);
  if (*queue) {
    std::lock_guard<std::mutex> lock(device->mutex);
    device->queue_family_of[*queue] = queue_info->queueFamilyIndex;
  }
}

VKAPI_ATTR void VKAPI_CALL FrameDump_DestroyDevice(VkDevice device_handle, const VkAllocationCallbacks* allocator) {
  if (!device_handle) return;
  std::unique_ptr<DeviceData> device;
  {
    std::lock_guard<std::mutex> lock(g_maps_mutex);
    auto it = g_devices.find(GetKey(device_handle));
    if (it == g_devices.end()) return;
    device = std::move(it->second);
    g_devices.erase(it);
  }
  // Our semaphores may still be waited on by presents; idle the device before freeing.
  const VkResult idle_result = device->next.DeviceWaitIdle(device_handle);
  if (idle_result != VK_SUCCESS) Log("vkDeviceWaitIdle failed: VkResult %d", static_cast<int>(idle_result));
  for (VkSemaphore semaphore : device->present_semaphores)
    device->next.DestroySemaphore(device_handle, semaphore, nullptr);
  for (const auto& family_and_pool : device->command_pool_of_family)
    device->next.DestroyCommandPool(device_handle, family_and_pool.second, nullptr);
  device->next.DestroyDevice(device_handle, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL FrameDump_CreateDevice(VkPhysicalDevice physical_device,
                                                      const VkDeviceCreateInfo* create_info,
                                                      const VkAllocationCallbacks* allocator, VkDevice* device_handle) {
  InstanceData* instance = FindInstance(physical_device);
  // The loader passes the next layer's entry points and its loader-data callback in the
  // pNext chain; the link must be advanced before calling down.
  VkLayerDeviceCreateInfo* link_info = nullptr;
  VkLayerDeviceCreateInfo* callback_info = nullptr;
  for (auto* item = static_cast<const VkBaseInStructure*>(create_info->pNext); item; item = item->pNext) {
    if (item->sType != VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO) continue;
    auto* layer_info = const_cast<VkLayerDeviceCreateInfo*>(reinterpret_cast<const VkLayerDeviceCreateInfo*>(item));
    if (layer_info->function == VK_LAYER_LINK_INFO && !link_info) link_info = layer_info;
    if (layer_info->function == VK_LOADER_DATA_CALLBACK && !callback_info) callback_info = layer_info;
  }
  if (!instance || !link_info || !link_info->u.pLayerInfo || !callback_info) {
    Log("vkCreateDevice: missing loader chain information");
    return VK_ERROR_INITIALIZATION_FAILED;
  }
  PFN_vkGetInstanceProcAddr next_gipa = link_info->u.pLayerInfo->pfnNextGetInstanceProcAddr;
  PFN_vkGetDeviceProcAddr next_gdpa = link_info->u.pLayerInfo->pfnNextGetDeviceProcAddr;
  link_info->u.pLayerInfo = link_info->u.pLayerInfo->pNext;
  auto next_create_device = reinterpret_cast<PFN_vkCreateDevice>(next_gipa(instance->instance, "vkCreateDevice"));
  if (!next_create_device) return VK_ERROR_INITIALIZATION_FAILED;
  const VkResult result = next_create_device(physical_device, create_info, allocator, device_handle);
  if (result != VK_SUCCESS) return result;

  auto device = std::make_unique<DeviceData>();
  device->device = *device_handle;
  device->physical_device = physical_device;
  device->instance = instance;
  device->next_get_device_proc_addr = next_gdpa;
  device->set_device_loader_data = callback_info->u.pfnSetDeviceLoaderData;
#define POM_LOAD_DEVICE_FUNCTION(name) \
  device->next.name = reinterpret_cast<PFN_vk##name>(next_gdpa(*device_handle, "vk" #name));
  POM_DEVICE_FUNCTIONS(POM_LOAD_DEVICE_FUNCTION)
#undef POM_LOAD_DEVICE_FUNCTION
  instance->GetPhysicalDeviceMemoryProperties(physical_device, &device->memory_properties);
  uint32_t family_count = 0;
  instance->GetPhysicalDeviceQueueFamilyProperties(physical_device, &family_count, nullptr);
  device->queue_families.resize(family_count);
  instance->GetPhysicalDeviceQueueFamilyProperties(physical_device, &family_count, device->queue_families.data());

  std::lock_guard<std::mutex> lock(g_maps_mutex);
  g_devices[GetKey(*device_handle)] = std::move(device);
  return VK_SUCCESS;
}

VKAPI_ATTR VkResult VKAPI_CALL FrameDump_CreateInstance(const VkInstanceCreateInfo* create_info,
                                                        const VkAllocationCallbacks* allocator, VkInstance* instance) {
  VkLayerInstanceCreateInfo* link_info = nullptr;
  for (auto* item = static_cast<const VkBaseInStructure*>(create_info->pNext); item; item = item->pNext) {
    if (item->sType != VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO) continue;
    auto* layer_info =
        const_cast<VkLayerInstanceCreateInfo*>(reinterpret_cast<const VkLayerInstanceCreateInfo*>(item));
    if (layer_info->function == VK_LAYER_LINK_INFO) {
      link_info = layer_info;
      break;
    }
  }
  if (!link_info || !link_info->u.pLayerInfo) {
    Log("vkCreateInstance: missing loader chain information");
    return VK_ERROR_INITIALIZATION_FAILED;
  }
  PFN_vkGetInstanceProcAddr next_gipa = link_info->u.pLayerInfo->pfnNextGetInstanceProcAddr;
  link_info->u.pLayerInfo = link_info->u.pLayerInfo->pNext;
  auto next_create_instance = reinterpret_cast<PFN_vkCreateInstance>(next_gipa(VK_NULL_HANDLE, "vkCreateInstance"));
  if (!next_create_instance) return VK_ERROR_INITIALIZATION_FAILED;
  const VkResult result = next_create_instance(create_info, allocator, instance);
  if (result != VK_SUCCESS) return result;

  GetConfig();  // parse and report the settings once, at startup
  auto data = std::make_unique<InstanceData>();
  data->instance = *instance;
  data->next_get_instance_proc_addr = next_gipa;
  data->DestroyInstance = reinterpret_cast<PFN_vkDestroyInstance>(next_gipa(*instance, "vkDestroyInstance"));
  data->GetPhysicalDeviceMemoryProperties = reinterpret_cast<PFN_vkGetPhysicalDeviceMemoryProperties>(
      next_gipa(*instance, "vkGetPhysicalDeviceMemoryProperties"));
  data->GetPhysicalDeviceQueueFamilyProperties = reinterpret_cast<PFN_vkGetPhysicalDeviceQueueFamilyProperties>(
      next_gipa(*instance, "vkGetPhysicalDeviceQueueFamilyProperties"));
  data->GetPhysicalDeviceSurfaceCapabilitiesKHR = reinterpret_cast<PFN_vkGetPhysicalDeviceSurfaceCapabilitiesKHR>(
      next_gipa(*instance, "vkGetPhysicalDeviceSurfaceCapabilitiesKHR"));
  std::lock_guard<std::mutex> lock(g_maps_mutex);
  g_instances[GetKey(*instance)] = std::move(data);
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL FrameDump_DestroyInstance(VkInstance instance, const VkAllocationCallbacks* allocator) {
  if (!instance) return;
  std::unique_ptr<InstanceData> data;
  {
    std::lock_guard<std::mutex> lock(g_maps_mutex);
    auto it = g_instances.find(GetKey(instance));
    if (it == g_instances.end()) return;
    data = std::move(it->second);
    g_instances.erase(it);
  }
  data->DestroyInstance(instance, allocator);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL FrameDump_GetDeviceProcAddr(VkDevice device, const char* name);

// Device-level functions this layer intercepts. Each is returned only when the next
// layer provides it, so an application probing for a disabled extension still gets null.
PFN_vkVoidFunction FindDeviceIntercept(const char* name) {
  struct Intercept {
    const char* name;
    PFN_vkVoidFunction function;
  };
  static const Intercept kIntercepts[] = {
      {"vkGetDeviceProcAddr", reinterpret_cast<PFN_vkVoidFunction>(FrameDump_GetDeviceProcAddr)},
      {"vkDestroyDevice", reinterpret_cast<PFN_vkVoidFunction>(FrameDump_DestroyDevice)},
      {"vkGetDeviceQueue", reinterpret_cast<PFN_vkVoidFunction>(FrameDump_GetDeviceQueue)},
      {"vkGetDeviceQueue2", reinterpret_cast<PFN_vkVoidFunction>(FrameDump_GetDeviceQueue2)},
      {"vkCreateSwapchainKHR", reinterpret_cast<PFN_vkVoidFunction>(FrameDump_CreateSwapchainKHR)},
      {"vkDestroySwapchainKHR", reinterpret_cast<PFN_vkVoidFunction>(FrameDump_DestroySwapchainKHR)},
      {"vkQueuePresentKHR", reinterpret_cast<PFN_vkVoidFunction>(FrameDump_QueuePresentKHR)},
  };
  for (const Intercept& intercept : kIntercepts)
    if (std::strcmp(name, intercept.name) == 0) return intercept.function;
  return nullptr;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL FrameDump_GetDeviceProcAddr(VkDevice device_handle, const char* name) {
  DeviceData* device = FindDevice(device_handle);
  if (!device) return nullptr;
  PFN_vkVoidFunction next_function = device->next_get_device_proc_addr(device_handle, name);
  PFN_vkVoidFunction intercept = FindDeviceIntercept(name);
  return intercept && next_function ? intercept : next_function;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL FrameDump_GetInstanceProcAddr(VkInstance instance_handle, const char* name) {
  if (std::strcmp(name, "vkGetInstanceProcAddr") == 0)
    return reinterpret_cast<PFN_vkVoidFunction>(FrameDump_GetInstanceProcAddr);
  if (std::strcmp(name, "vkCreateInstance") == 0)
    return reinterpret_cast<PFN_vkVoidFunction>(FrameDump_CreateInstance);
  if (std::strcmp(name, "vkDestroyInstance") == 0)
    return reinterpret_cast<PFN_vkVoidFunction>(FrameDump_DestroyInstance);
  if (std::strcmp(name, "vkCreateDevice") == 0) return reinterpret_cast<PFN_vkVoidFunction>(FrameDump_CreateDevice);
  if (!instance_handle) return nullptr;
  InstanceData* instance = FindInstance(instance_handle);
  if (!instance) return nullptr;
  PFN_vkVoidFunction next_function = instance->next_get_instance_proc_addr(instance_handle, name);
  PFN_vkVoidFunction intercept = FindDeviceIntercept(name);
  return intercept && next_function ? intercept : next_function;
}

}  // namespace

POM_EXPORT VKAPI_ATTR VkResult VKAPI_CALL vkNegotiateLoaderLayerInterfaceVersion(VkNegotiateLayerInterface* version) {
  if (!version || version->sType != LAYER_NEGOTIATE_INTERFACE_STRUCT) return VK_ERROR_INITIALIZATION_FAILED;
  // Version 2 is the one with GIPA/GDPA passed here; we need nothing newer.
  if (version->loaderLayerInterfaceVersion > 2) version->loaderLayerInterfaceVersion = 2;
  if (version->loaderLayerInterfaceVersion < 2) {
    std::fprintf(stderr, "pom_frame_dump: %s needs loader-layer interface version 2\n", kLayerName);
    return VK_ERROR_INITIALIZATION_FAILED;
  }
  version->pfnGetInstanceProcAddr = FrameDump_GetInstanceProcAddr;
  version->pfnGetDeviceProcAddr = FrameDump_GetDeviceProcAddr;
  version->pfnGetPhysicalDeviceProcAddr = nullptr;
  return VK_SUCCESS;
}
