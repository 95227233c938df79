// write_png_rgba (png_writer.h) with libpng's simplified write API.
#include "png_writer.h"

#include "vk_check.h"

#include <png.h>

#include <cstring>

namespace pom::samples {

void write_png_rgba(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba) {
  SAMPLE_CHECK(rgba.size() == size_t(width) * height * 4, "write_png_rgba: pixel data does not match the size");
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = width;
  image.height = height;
  image.format = PNG_FORMAT_RGBA;
  const int ok = png_image_write_to_file(&image, path.c_str(), 0, rgba.data(), 0, nullptr);
  const std::string message = image.message;
  png_image_free(&image);
  SAMPLE_CHECK(ok != 0, "cannot write PNG '" + path + "': " + message);
}

}  // namespace pom::samples
