// The usage patches of usage_patches.h, and when they are left out: every added bit
// must keep the application's create info valid, or the layer would make a correct
// application fail validation.
#include "tracking/usage_patches.h"

#include "layer_state.h"
#include "tracking/pnext_chain.h"

namespace pom {
namespace {

constexpr VkImageUsageFlags kAttachmentUsage =
    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
constexpr VkImageUsageFlags kTransferUsage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;

// Whether the device can create an image of these parameters with `usage`.
bool image_usage_supported(const DeviceState& device, VkFormat format, VkImageType type, VkImageTiling tiling,
                           VkImageCreateFlags flags, VkImageUsageFlags usage, VkExtent3D extent, uint32_t mips,
                           uint32_t layers, VkSampleCountFlagBits samples) {
  const InstanceDispatch& instance = device.instance->dispatch;
  if (!instance.GetPhysicalDeviceImageFormatProperties) return false;
  VkImageFormatProperties props{};
  VkResult r = instance.GetPhysicalDeviceImageFormatProperties(device.physical_device, format, type, tiling, usage,
                                                               flags, &props);
  if (r != VK_SUCCESS) return false;
  return extent.width <= props.maxExtent.width && extent.height <= props.maxExtent.height &&
         extent.depth <= props.maxExtent.depth && mips <= props.maxMipLevels && layers <= props.maxArrayLayers &&
         (props.sampleCounts & samples) != 0;
}

}  // namespace

VkBufferUsageFlags patched_buffer_usage(const VkBufferCreateInfo& info) {
  constexpr VkBufferUsageFlags kPulled = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
  constexpr VkBufferUsageFlags kRead = VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
  if (!(info.usage & (kPulled | kRead))) return info.usage;
  // External buffers: the usage is part of what vkGetPhysicalDeviceExternalBufferProperties
  // approved; changing it could make the import or export invalid.
  if (find_in_chain<VkExternalMemoryBufferCreateInfo>(info.pNext, VK_STRUCTURE_TYPE_EXTERNAL_MEMORY_BUFFER_CREATE_INFO))
    return info.usage;
  // Vertex and index buffers are pulled as storage buffers; index and indirect buffers are
  // also copied to the host (primitive restart, indirect draws expanded at execution).
  VkBufferUsageFlags usage = info.usage;
  if (usage & kPulled) usage |= VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  if (usage & kRead) usage |= VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  return usage;
}

VkImageUsageFlags patched_image_usage(const DeviceState& device, const VkImageCreateInfo& info) {
  if (!(info.usage & kAttachmentUsage) || (info.usage & kTransferUsage) == kTransferUsage) return info.usage;
  // A transient attachment may have no usage but attachment ones.
  if (info.usage & VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT) return info.usage;
  // Those need vkGetPhysicalDeviceImageFormatProperties2 with their own structures.
  if (info.tiling == VK_IMAGE_TILING_DRM_FORMAT_MODIFIER_EXT) return info.usage;
  if (find_in_chain<VkExternalMemoryImageCreateInfo>(info.pNext, VK_STRUCTURE_TYPE_EXTERNAL_MEMORY_IMAGE_CREATE_INFO))
    return info.usage;
  // Sparse images: the application sizes its sparse bindings from requirements that the
  // layer does not patch.
  if (info.flags & (VK_IMAGE_CREATE_SPARSE_BINDING_BIT | VK_IMAGE_CREATE_SPARSE_RESIDENCY_BIT)) return info.usage;
  const VkImageUsageFlags usage = info.usage | kTransferUsage;
  if (!image_usage_supported(device, info.format, info.imageType, info.tiling, info.flags, usage, info.extent,
                             info.mipLevels, info.arrayLayers, info.samples))
    return info.usage;
  return usage;
}

VkImageUsageFlags patched_swapchain_usage(const DeviceState& device, const VkSwapchainCreateInfoKHR& info) {
  if (!(info.imageUsage & VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT) || (info.imageUsage & kTransferUsage) == kTransferUsage)
    return info.imageUsage;
  // Shared presentable images have their own supported usage, and swapchain flags imply
  // image create flags; neither is worth the extra queries yet.
  if (info.presentMode == VK_PRESENT_MODE_SHARED_DEMAND_REFRESH_KHR ||
      info.presentMode == VK_PRESENT_MODE_SHARED_CONTINUOUS_REFRESH_KHR || info.flags != 0)
    return info.imageUsage;
  const InstanceDispatch& instance = device.instance->dispatch;
  if (!instance.GetPhysicalDeviceSurfaceCapabilitiesKHR) return info.imageUsage;
  VkSurfaceCapabilitiesKHR caps{};
  if (instance.GetPhysicalDeviceSurfaceCapabilitiesKHR(device.physical_device, info.surface, &caps) != VK_SUCCESS)
    return info.imageUsage;
  if ((caps.supportedUsageFlags & kTransferUsage) != kTransferUsage) return info.imageUsage;
  const VkImageUsageFlags usage = info.imageUsage | kTransferUsage;
  const VkExtent3D extent{info.imageExtent.width, info.imageExtent.height, 1};
  if (!image_usage_supported(device, info.imageFormat, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_OPTIMAL, 0, usage, extent, 1,
                             info.imageArrayLayers, VK_SAMPLE_COUNT_1_BIT))
    return info.imageUsage;
  return usage;
}

}  // namespace pom
