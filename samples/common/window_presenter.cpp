// WindowPresenter (window_presenter.h): xcb window, surface, swapchain, and the per-frame
// acquire -> blit -> present.
#include "window_presenter.h"

#include "vk_check.h"
#include "vulkan_context.h"

#include <xcb/xcb.h>
#include <vulkan/vulkan_xcb.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace pom::samples {

const char* const* window_instance_extensions(uint32_t* count) {
  static const char* const names[] = {VK_KHR_SURFACE_EXTENSION_NAME, VK_KHR_XCB_SURFACE_EXTENSION_NAME};
  *count = 2;
  return names;
}

const char* window_device_extension() { return VK_KHR_SWAPCHAIN_EXTENSION_NAME; }

struct WindowPresenter::Impl {
  const VulkanContext& context;
  uint32_t width, height;
  xcb_connection_t* connection = nullptr;
  xcb_window_t window = 0;
  xcb_atom_t delete_atom = 0;
  bool closed = false;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  VkSurfaceFormatKHR format{};
  VkExtent2D extent{};
  std::vector<VkImage> images;
  VkSemaphore acquired = VK_NULL_HANDLE, copied = VK_NULL_HANDLE;
  VkFence done = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;

  Impl(const VulkanContext& c, uint32_t w, uint32_t h) : context(c), width(w), height(h) {}

  xcb_atom_t atom(const char* name) const {
    xcb_intern_atom_reply_t* reply =
        xcb_intern_atom_reply(connection, xcb_intern_atom(connection, 0, uint16_t(std::strlen(name)), name), nullptr);
    const xcb_atom_t a = reply ? reply->atom : 0;
    std::free(reply);
    return a;
  }

  void open_window(const std::string& title) {
    const char* display = std::getenv("DISPLAY");
    SAMPLE_CHECK(display && *display, "--window: no display (DISPLAY is not set); run headless without --window");
    int screen_index = 0;
    connection = xcb_connect(nullptr, &screen_index);
    SAMPLE_CHECK(connection && !xcb_connection_has_error(connection),
                 std::string("--window: cannot connect to the X display ") + display);
    xcb_screen_iterator_t it = xcb_setup_roots_iterator(xcb_get_setup(connection));
    for (int i = 0; i < screen_index; ++i) xcb_screen_next(&it);
    window = xcb_generate_id(connection);
    const uint32_t values[] = {it.data->black_pixel, XCB_EVENT_MASK_STRUCTURE_NOTIFY};
    xcb_create_window(connection, XCB_COPY_FROM_PARENT, window, it.data->root, 0, 0, uint16_t(width),
                      uint16_t(height), 0, XCB_WINDOW_CLASS_INPUT_OUTPUT, it.data->root_visual,
                      XCB_CW_BACK_PIXEL | XCB_CW_EVENT_MASK, values);
    xcb_change_property(connection, XCB_PROP_MODE_REPLACE, window, XCB_ATOM_WM_NAME, XCB_ATOM_STRING, 8,
                        uint32_t(title.size()), title.c_str());
    // Ask the window manager to tell us about a close instead of killing the connection.
    const xcb_atom_t protocols = atom("WM_PROTOCOLS");
    delete_atom = atom("WM_DELETE_WINDOW");
    if (protocols && delete_atom)
      xcb_change_property(connection, XCB_PROP_MODE_REPLACE, window, protocols, XCB_ATOM_ATOM, 32, 1, &delete_atom);
    xcb_map_window(connection, window);
    xcb_flush(connection);
  }

  void poll_events() {
    while (xcb_generic_event_t* event = xcb_poll_for_event(connection)) {
      if ((event->response_type & 0x7f) == XCB_CLIENT_MESSAGE &&
          reinterpret_cast<xcb_client_message_event_t*>(event)->data.data32[0] == delete_atom)
        closed = true;
      std::free(event);
    }
    if (xcb_connection_has_error(connection)) closed = true;
  }

  void create_swapchain() {
    VkSurfaceCapabilitiesKHR caps{};
    SAMPLE_CHECK_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context.physical_device(), surface, &caps));
    SAMPLE_CHECK(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                 "--window: the surface's images cannot be blitted to (no TRANSFER_DST usage)");
    extent = caps.currentExtent.width != 0xffffffffu ? caps.currentExtent : VkExtent2D{width, height};
    uint32_t count = 0;
    SAMPLE_CHECK_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), surface, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    SAMPLE_CHECK_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), surface, &count, formats.data()));
    SAMPLE_CHECK(count > 0, "--window: the surface offers no format");
    format = formats[0];
    for (const VkSurfaceFormatKHR& f : formats)  // the target's UNORM values, shown as they are
      if (f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) format = f;

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface;
    info.minImageCount = std::max(caps.minImageCount, 2u);
    if (caps.maxImageCount) info.minImageCount = std::min(info.minImageCount, caps.maxImageCount);
    info.imageFormat = format.format;
    info.imageColorSpace = format.colorSpace;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always supported
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain;
    VkSwapchainKHR created = VK_NULL_HANDLE;
    SAMPLE_CHECK_VK(vkCreateSwapchainKHR(context.device(), &info, nullptr, &created));
    if (swapchain) vkDestroySwapchainKHR(context.device(), swapchain, nullptr);
    swapchain = created;
    SAMPLE_CHECK_VK(vkGetSwapchainImagesKHR(context.device(), swapchain, &count, nullptr));
    images.resize(count);
    SAMPLE_CHECK_VK(vkGetSwapchainImagesKHR(context.device(), swapchain, &count, images.data()));
  }

  void record_blit(VkImage source, VkImage target) const {
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    SAMPLE_CHECK_VK(vkBeginCommandBuffer(cmd, &begin));
    VkImageMemoryBarrier to_dst{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    to_dst.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    to_dst.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    to_dst.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    to_dst.srcQueueFamilyIndex = to_dst.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_dst.image = target;
    to_dst.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                         nullptr, 1, &to_dst);
    VkImageBlit blit{};
    blit.srcSubresource = blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    blit.srcOffsets[1] = {int32_t(width), int32_t(height), 1};
    blit.dstOffsets[1] = {int32_t(extent.width), int32_t(extent.height), 1};
    vkCmdBlitImage(cmd, source, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                   &blit, VK_FILTER_NEAREST);
    VkImageMemoryBarrier to_present = to_dst;
    to_present.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    to_present.dstAccessMask = 0;
    to_present.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    to_present.newLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0, 0, nullptr, 0,
                         nullptr, 1, &to_present);
    SAMPLE_CHECK_VK(vkEndCommandBuffer(cmd));
  }

  void destroy() {
    const VkDevice device = context.device();
    if (device) vkDeviceWaitIdle(device);
    if (cmd) vkFreeCommandBuffers(device, context.command_pool(), 1, &cmd);
    if (done) vkDestroyFence(device, done, nullptr);
    if (acquired) vkDestroySemaphore(device, acquired, nullptr);
    if (copied) vkDestroySemaphore(device, copied, nullptr);
    if (swapchain) vkDestroySwapchainKHR(device, swapchain, nullptr);
    if (surface) vkDestroySurfaceKHR(context.instance(), surface, nullptr);
    if (connection) xcb_disconnect(connection);
  }
};

WindowPresenter::WindowPresenter(const VulkanContext& context, uint32_t width, uint32_t height,
                                 const std::string& title)
    : impl_(std::make_unique<Impl>(context, width, height)) {
  Impl& w = *impl_;
  try {
    w.open_window(title);
    VkXcbSurfaceCreateInfoKHR surface_info{VK_STRUCTURE_TYPE_XCB_SURFACE_CREATE_INFO_KHR};
    surface_info.connection = w.connection;
    surface_info.window = w.window;
    SAMPLE_CHECK_VK(vkCreateXcbSurfaceKHR(context.instance(), &surface_info, nullptr, &w.surface));
    VkBool32 supported = VK_FALSE;
    SAMPLE_CHECK_VK(
        vkGetPhysicalDeviceSurfaceSupportKHR(context.physical_device(), context.queue_family(), w.surface, &supported));
    SAMPLE_CHECK(supported, "--window: the device's graphics queue cannot present to this window");
    w.create_swapchain();
    VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    SAMPLE_CHECK_VK(vkCreateSemaphore(context.device(), &semaphore, nullptr, &w.acquired));
    SAMPLE_CHECK_VK(vkCreateSemaphore(context.device(), &semaphore, nullptr, &w.copied));
    VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    SAMPLE_CHECK_VK(vkCreateFence(context.device(), &fence, nullptr, &w.done));
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = context.command_pool();
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    SAMPLE_CHECK_VK(vkAllocateCommandBuffers(context.device(), &alloc, &w.cmd));
  } catch (...) {
    w.destroy();
    throw;
  }
}

WindowPresenter::~WindowPresenter() { impl_->destroy(); }

bool WindowPresenter::present(VkImage source) {
  Impl& w = *impl_;
  w.poll_events();
  if (w.closed) return false;
  const VkDevice device = w.context.device();
  uint32_t index = 0;
  VkResult acquired = vkAcquireNextImageKHR(device, w.swapchain, UINT64_MAX, w.acquired, VK_NULL_HANDLE, &index);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {  // the window changed size: a new swapchain
    SAMPLE_CHECK_VK(vkDeviceWaitIdle(device));
    w.create_swapchain();
    acquired = vkAcquireNextImageKHR(device, w.swapchain, UINT64_MAX, w.acquired, VK_NULL_HANDLE, &index);
  }
  if (acquired != VK_SUBOPTIMAL_KHR) SAMPLE_CHECK_VK(acquired);
  w.record_blit(source, w.images[index]);
  const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &w.acquired;
  submit.pWaitDstStageMask = &wait_stage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &w.cmd;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &w.copied;
  SAMPLE_CHECK_VK(vkResetFences(device, 1, &w.done));
  SAMPLE_CHECK_VK(vkQueueSubmit(w.context.queue(), 1, &submit, w.done));
  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &w.copied;
  present.swapchainCount = 1;
  present.pSwapchains = &w.swapchain;
  present.pImageIndices = &index;
  const VkResult shown = vkQueuePresentKHR(w.context.queue(), &present);
  if (shown != VK_SUBOPTIMAL_KHR && shown != VK_ERROR_OUT_OF_DATE_KHR) SAMPLE_CHECK_VK(shown);
  // The next frame re-records the command buffer and reuses the semaphores: wait for this one.
  SAMPLE_CHECK_VK(vkWaitForFences(device, 1, &w.done, VK_TRUE, UINT64_MAX));
  ++presented_;
  return true;
}

std::string WindowPresenter::describe() const {
  const Impl& w = *impl_;
  return std::to_string(presented_) + " frames presented in an X11 window (swapchain " +
         std::to_string(w.extent.width) + " x " + std::to_string(w.extent.height) + ", format " +
         std::to_string(int(w.format.format)) + ", FIFO)";
}

}  // namespace pom::samples
