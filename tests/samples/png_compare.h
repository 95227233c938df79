// Exact comparison of two RGBA8 PNG files (the samples' output), with the first differing
// pixel and the number of differing pixels for the failure message.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pom::sample_tests {

struct PngImage {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
  std::string error;  // why the file could not be read
};

PngImage read_png(const std::string& path);

// Empty when identical; otherwise a one-line description of the difference.
std::string compare_images(const PngImage& expected, const PngImage& actual);

}  // namespace pom::sample_tests
