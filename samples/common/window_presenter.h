// The samples' window mode (--window): an X11 window (xcb) with a Vulkan swapchain that
// shows every frame. The scene still renders into the offscreen target, exactly the
// render pass of the headless mode (so the Pomegranate layer renders the same pass); each
// frame is then blitted from the target's colour image into the acquired swapchain image
// and presented. Closing the window ends the frame loop early.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <string>

namespace pom::samples {

class VulkanContext;

// The instance and device extensions window mode needs (VulkanContext enables them).
const char* const* window_instance_extensions(uint32_t* count);
const char* window_device_extension();

class WindowPresenter {
 public:
  // Opens the window on $DISPLAY; throws SampleError when there is no display or the
  // device cannot present to it.
  WindowPresenter(const VulkanContext& context, uint32_t width, uint32_t height, const std::string& title);
  ~WindowPresenter();
  WindowPresenter(const WindowPresenter&) = delete;
  WindowPresenter& operator=(const WindowPresenter&) = delete;

  // Shows `source` (width x height, in TRANSFER_SRC_OPTIMAL, every write to it finished)
  // and waits until the copy is done. False once the user has closed the window.
  bool present(VkImage source);
  uint32_t presented() const { return presented_; }
  std::string describe() const;  // swapchain size, format and present mode, for the report

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  uint32_t presented_ = 0;
};

}  // namespace pom::samples
