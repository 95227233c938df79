// read_png and compare_images (png_compare.h) with libpng's simplified read API.
#include "png_compare.h"

#include <png.h>

#include <cstdlib>
#include <cstring>
#include <sstream>

namespace pom::sample_tests {

PngImage read_png(const std::string& path) {
  PngImage result;
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    result.error = "cannot read '" + path + "': " + image.message;
    return result;
  }
  image.format = PNG_FORMAT_RGBA;
  result.width = image.width;
  result.height = image.height;
  result.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, result.rgba.data(), 0, nullptr)) {
    result.error = "cannot decode '" + path + "': " + image.message;
    result.rgba.clear();
  }
  png_image_free(&image);
  return result;
}

std::string compare_images(const PngImage& expected, const PngImage& actual) {
  if (!expected.error.empty()) return expected.error;
  if (!actual.error.empty()) return actual.error;
  if (expected.width != actual.width || expected.height != actual.height) {
    std::ostringstream o;
    o << "size differs: " << expected.width << "x" << expected.height << " vs " << actual.width << "x" << actual.height;
    return o.str();
  }
  uint64_t differing = 0;
  int max_delta = 0;
  size_t first = SIZE_MAX;
  for (size_t p = 0; p < size_t(expected.width) * expected.height; ++p) {
    bool differs = false;
    for (int c = 0; c < 4; ++c) {
      const int delta = std::abs(int(expected.rgba[p * 4 + c]) - int(actual.rgba[p * 4 + c]));
      if (delta) differs = true;
      if (delta > max_delta) max_delta = delta;
    }
    if (differs) {
      ++differing;
      if (first == SIZE_MAX) first = p;
    }
  }
  if (!differing) return "";
  auto rgba = [](const PngImage& image, size_t p) {
    std::ostringstream o;
    o << "(" << int(image.rgba[p * 4]) << ", " << int(image.rgba[p * 4 + 1]) << ", " << int(image.rgba[p * 4 + 2])
      << ", " << int(image.rgba[p * 4 + 3]) << ")";
    return o.str();
  };
  std::ostringstream o;
  o << differing << " pixel(s) differ (largest channel difference " << max_delta << "); first at x=" << first % expected.width
    << " y=" << first / expected.width << ": native " << rgba(expected, first) << ", layer " << rgba(actual, first);
  return o.str();
}

}  // namespace pom::sample_tests
