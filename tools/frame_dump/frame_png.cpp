// PNG output of the frame-dump layer (see frame_png.h).
#include "frame_png.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace pom_frame_dump {

PixelOrder PixelOrderOf(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_A8B8G8R8_UNORM_PACK32:
    case VK_FORMAT_A8B8G8R8_SRGB_PACK32:
      return PixelOrder::kRgba;
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
      return PixelOrder::kBgra;
    default:
      return PixelOrder::kUnsupported;
  }
}

bool WritePng(const std::string& path, const uint8_t* pixels, VkExtent2D extent, PixelOrder order,
              std::string* error) {
  std::vector<uint8_t> rgb(size_t(extent.width) * extent.height * 3);
  const size_t pixel_count = size_t(extent.width) * extent.height;
  const bool swap_red_blue = order == PixelOrder::kBgra;
  for (size_t i = 0; i < pixel_count; ++i) {
    rgb[i * 3 + 0] = pixels[i * 4 + (swap_red_blue ? 2 : 0)];
    rgb[i * 3 + 1] = pixels[i * 4 + 1];
    rgb[i * 3 + 2] = pixels[i * 4 + (swap_red_blue ? 0 : 2)];
  }
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  image.width = extent.width;
  image.height = extent.height;
  image.format = PNG_FORMAT_RGB;
  const std::string temporary_path = path + ".tmp";
  if (!png_image_write_to_file(&image, temporary_path.c_str(), 0, rgb.data(), 0, nullptr)) {
    *error = "cannot write " + temporary_path + ": " + image.message;
    return false;
  }
  if (std::rename(temporary_path.c_str(), path.c_str()) != 0) {
    *error = "cannot rename " + temporary_path + " to " + path + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace pom_frame_dump
