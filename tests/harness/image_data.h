// CPU-side copies of rendered images, as read back from the GPU: what scenes return and
// what the comparison and PNG writer consume.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pom::harness {

// A colour image as read back: tightly packed rows of texels in the attachment format's own
// memory layout (texel_bytes each). The 8-bit-per-channel formats (R8G8B8A8 / B8G8R8A8
// UNORM and SRGB, R8, R8G8) are compared channel by channel; the others (16- and 32-bit
// floats, R32_UINT, A2B10G10R10) texel by texel, exactly (image_compare.h).
struct ColorImage {
  std::string label;  // names the attachment in reports and artifact files ("color", "mrt1")
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t texel_bytes = 4;
  std::vector<uint8_t> texels;  // width * height * texel_bytes bytes

  const uint8_t* pixel(uint32_t x, uint32_t y) const { return &texels[(size_t(y) * width + x) * texel_bytes]; }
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
  // Numbers a scene reads back besides images (query results), compared exactly.
  std::vector<uint64_t> values;
};

}  // namespace pom::harness
