// PNG output of the frame-dump layer: which swapchain formats it can write, and
// writing one frame as opaque RGB.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

namespace pom_frame_dump {

// Byte order of the 4-byte formats we can write; anything else is not dumped.
enum class PixelOrder { kUnsupported, kRgba, kBgra };

PixelOrder PixelOrderOf(VkFormat format);

// Writes opaque RGB (alpha dropped: presentation ignores it and it is not part of what
// the application shows), through a temporary name so a reader never sees half a file.
// On failure returns false with the reason in *error.
bool WritePng(const std::string& path, const uint8_t* pixels, VkExtent2D extent, PixelOrder order,
              std::string* error);

}  // namespace pom_frame_dump
