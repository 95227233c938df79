// The samples' headless render target: one R8G8B8A8_UNORM colour image and one D32_SFLOAT
// depth image, a single-subpass render pass that clears both (colour ends
// TRANSFER_SRC_OPTIMAL, depth is not stored), its framebuffer, and the readback of the
// colour image into tightly packed RGBA8 rows. This is exactly the attachment set the
// Pomegranate layer renders itself (layer/expansion/render_pass_plan.h).
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace pom::samples {

class GpuImage;
class VulkanContext;

class OffscreenTarget {
 public:
  static constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

  OffscreenTarget(const VulkanContext& context, uint32_t width, uint32_t height);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  VkRenderPass render_pass() const { return render_pass_; }
  VkImage color_image() const;  // in TRANSFER_SRC_OPTIMAL after a render pass

  // vkCmdBeginRenderPass with the clear values, then the full-target viewport and scissor.
  void begin(VkCommandBuffer cmd, const std::array<float, 4>& clear_color) const;
  void end(VkCommandBuffer cmd) const;

  // The colour image after the last render pass, width * height * 4 bytes, top row first.
  std::vector<uint8_t> read_back(const VulkanContext& context) const;

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  uint32_t width_ = 0, height_ = 0;
  std::unique_ptr<GpuImage> color_, depth_;
  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
};

}  // namespace pom::samples
