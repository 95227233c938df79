// CPU-side copies of rendered images, as read back from the GPU: what scenes return and
// what the comparison and PNG writer consume.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pom::harness {

// An 8-bit, 4-channel colour image (R8G8B8A8 / B8G8R8A8, UNORM or SRGB), tightly packed
// rows, channels in the format's own memory order.
struct ColorImage {
  std::string label;  // names the attachment in reports and artifact files ("color", "mrt1")
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> texels;  // width * height * 4 bytes

  const uint8_t* pixel(uint32_t x, uint32_t y) const { return &texels[(size_t(y) * width + x) * 4]; }
};

// Depth and/or stencil aspects of a depth image.
struct DepthStencilImage {
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0;
  uint32_t height = 0;
  // Raw depth bits per pixel: the float's bits for D32, the 24-bit integer for D24, the
  // 16-bit integer for D16. Compared exactly. Empty when the format has no depth.
  std::vector<uint32_t> depth_bits;
  std::vector<float> depth;      // the same values as floats in [0,1], for pictures
  std::vector<uint8_t> stencil;  // empty when the format has no stencil
};

// Everything a scene rendered, read back: one entry per colour target it wants compared,
// plus optionally its depth/stencil image.
struct SceneOutput {
  std::vector<ColorImage> colors;
  std::optional<DepthStencilImage> depth_stencil;
};

}  // namespace pom::harness
