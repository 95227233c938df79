// The usage flags the layer adds to the application's resources in pomegranate mode, so
// the executor can use them in ways the application did not ask for:
// - vertex and index buffers get STORAGE_BUFFER: vertex pulling reads them as storage
//   buffers in the vertex-shading compute dispatch;
// - colour and depth/stencil attachment images (and swapchain images) get TRANSFER_SRC
//   and TRANSFER_DST: the load and display passes copy between them and fragment memory.
// An image usage is only added where the physical device supports it for the image's
// format and parameters; otherwise the image stays as it is and the executor falls back
// to the driver for passes that need it (ImageState::usage says what it got).
#pragma once

#include <vulkan/vulkan.h>

namespace pom {

struct DeviceState;

VkBufferUsageFlags patched_buffer_usage(const VkBufferCreateInfo& info);
VkImageUsageFlags patched_image_usage(const DeviceState& device, const VkImageCreateInfo& info);
VkImageUsageFlags patched_swapchain_usage(const DeviceState& device, const VkSwapchainCreateInfoKHR& info);

}  // namespace pom
