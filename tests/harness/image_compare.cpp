// Image comparison and PNG artifacts for native-vs-layer scene runs.
#include "image_compare.h"

#include "check.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace pom::harness {

namespace {

bool is_bgra(VkFormat format) { return format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB; }

// Formats whose every byte is one 8-bit channel: compared and pictured channel by channel.
bool has_byte_channels(VkFormat format) {
  return format == VK_FORMAT_R8G8B8A8_UNORM || format == VK_FORMAT_R8G8B8A8_SRGB || is_bgra(format) ||
         format == VK_FORMAT_R8_UNORM || format == VK_FORMAT_R8G8_UNORM;
}

float half_to_float(uint16_t half) {
  const int exponent = (half >> 10) & 0x1F;
  const int mantissa = half & 0x3FF;
  const float sign = (half & 0x8000) ? -1.0f : 1.0f;
  if (exponent == 0) return sign * std::ldexp(float(mantissa), -24);
  if (exponent == 31) return mantissa ? NAN : sign * INFINITY;
  return sign * std::ldexp(float(mantissa | 0x400), exponent - 25);
}

uint8_t unit_to_byte(float value) {
  return std::isnan(value) ? 0 : uint8_t(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

// One texel as RGBA8 for a picture (not for comparison): 8-bit channels as stored (BGRA
// swizzled), floats clamped to [0,1], R32_UINT's three low bytes, A2B10G10R10's top eight
// bits per channel; missing channels are 0, missing alpha 255.
std::array<uint8_t, 4> picture_texel(const ColorImage& image, size_t index) {
  const uint8_t* texel = &image.texels[index * image.texel_bytes];
  std::array<uint8_t, 4> rgba{0, 0, 0, 255};
  uint32_t word = 0;
  std::memcpy(&word, texel, std::min<size_t>(4, image.texel_bytes));
  switch (image.format) {
    case VK_FORMAT_R16G16B16A16_SFLOAT:
      for (int c = 0; c < 4; ++c) {
        uint16_t half = 0;
        std::memcpy(&half, texel + 2 * c, 2);
        rgba[c] = unit_to_byte(half_to_float(half));
      }
      break;
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT:
    case VK_FORMAT_R32G32B32A32_SFLOAT:
      for (uint32_t c = 0; c < image.texel_bytes / 4; ++c) {
        float value = 0.0f;
        std::memcpy(&value, texel + 4 * c, 4);
        rgba[c] = unit_to_byte(value);
      }
      break;
    case VK_FORMAT_R32_UINT:
      for (int c = 0; c < 3; ++c) rgba[c] = uint8_t(word >> (8 * c));
      break;
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
      for (int c = 0; c < 3; ++c) rgba[c] = uint8_t(word >> (10 * c + 2));
      rgba[3] = uint8_t(((word >> 30) & 3u) * 85u);
      break;
    default:  // byte channels
      for (uint32_t c = 0; c < image.texel_bytes; ++c) rgba[c] = texel[c];
      if (is_bgra(image.format)) std::swap(rgba[0], rgba[2]);
      break;
  }
  return rgba;
}

// The image as RGBA bytes for a PNG.
std::vector<uint8_t> to_png_rgba(const ColorImage& image) {
  const size_t count = size_t(image.width) * image.height;
  std::vector<uint8_t> rgba(count * 4);
  for (size_t i = 0; i < count; ++i) {
    const std::array<uint8_t, 4> texel = picture_texel(image, i);
    std::copy(texel.begin(), texel.end(), &rgba[i * 4]);
  }
  return rgba;
}

// Per-channel |native - layer| times 32, opaque, so one-LSB differences are visible; a
// difference in alpha alone shows as magenta. Formats without byte channels show every
// differing texel in white.
std::vector<uint8_t> amplified_difference(const ColorImage& native, const ColorImage& layer) {
  const std::vector<uint8_t> a = to_png_rgba(native);
  const std::vector<uint8_t> b = to_png_rgba(layer);
  const bool byte_channels = has_byte_channels(native.format);
  std::vector<uint8_t> diff(a.size());
  for (size_t i = 0; i + 3 < a.size(); i += 4) {
    int channel[4];
    if (byte_channels) {
      for (int c = 0; c < 4; ++c) channel[c] = std::min(255, 32 * std::abs(int(a[i + c]) - int(b[i + c])));
    } else {
      const size_t texel = (i / 4) * native.texel_bytes;
      const bool same = std::memcmp(&native.texels[texel], &layer.texels[texel], native.texel_bytes) == 0;
      for (int& c : channel) c = same ? 0 : 255;
    }
    const bool alpha_only = channel[0] == 0 && channel[1] == 0 && channel[2] == 0 && channel[3] != 0;
    diff[i + 0] = uint8_t(alpha_only ? channel[3] : channel[0]);
    diff[i + 1] = uint8_t(alpha_only ? 0 : channel[1]);
    diff[i + 2] = uint8_t(alpha_only ? channel[3] : channel[2]);
    diff[i + 3] = 255;
  }
  return diff;
}

std::vector<uint8_t> depth_picture(const DepthStencilImage& image) {
  std::vector<uint8_t> rgba(size_t(image.width) * image.height * 4, 255);
  for (size_t i = 0; i < size_t(image.width) * image.height; ++i) {
    const float depth = image.depth.empty() ? 0.0f : image.depth[i];
    const uint8_t grey = uint8_t(std::lround(std::clamp(depth, 0.0f, 1.0f) * 255.0f));
    rgba[i * 4 + 0] = grey;
    rgba[i * 4 + 1] = image.stencil.empty() ? grey : image.stencil[i];  // stencil shows in green
    rgba[i * 4 + 2] = grey;
  }
  return rgba;
}

void write_artifacts(const std::string& directory, const SceneOutput& native, const SceneOutput& layer,
                     const OutputComparison& comparison) {
  std::filesystem::create_directories(directory);
  const bool single = comparison.colors.size() == 1;
  for (size_t i = 0; i < comparison.colors.size(); ++i) {
    const ColorImage& a = native.colors[i];
    const ColorImage& b = layer.colors[i];
    const std::string suffix = single ? "" : "_" + a.label;
    write_png_rgba(directory + "/native" + suffix + ".png", a.width, a.height, to_png_rgba(a));
    write_png_rgba(directory + "/layer" + suffix + ".png", b.width, b.height, to_png_rgba(b));
    if (!comparison.colors[i].shape_mismatch)
      write_png_rgba(directory + "/diff" + suffix + ".png", a.width, a.height, amplified_difference(a, b));
  }
  if (comparison.depth_stencil && !comparison.depth_stencil->identical() && native.depth_stencil &&
      layer.depth_stencil) {
    const DepthStencilImage& a = *native.depth_stencil;
    const DepthStencilImage& b = *layer.depth_stencil;
    write_png_rgba(directory + "/native_depth.png", a.width, a.height, depth_picture(a));
    write_png_rgba(directory + "/layer_depth.png", b.width, b.height, depth_picture(b));
  }
}

}  // namespace

std::string ColorDifference::describe() const {
  std::ostringstream text;
  text << "colour '" << label << "': ";
  if (shape_mismatch) return text.str() + "images differ in size or format";
  text << exact_pixels << "/" << pixel_count << " pixels exact (fraction " << exact_fraction << "), ";
  if (whole_texels) {
    text << "texels compared whole (no 8-bit channels)";
  } else {
    text << pixels_over_one_lsb << " differ by more than 1/255, max channel difference (" << max_channel_difference[0]
         << "," << max_channel_difference[1] << "," << max_channel_difference[2] << "," << max_channel_difference[3]
         << ")";
  }
  for (const std::string& d : first_differences) text << "; " << d;
  return text.str();
}

namespace {

// A texel's bytes as 32-bit words (the last one zero-padded), hex.
std::string texel_words(const uint8_t* texel, uint32_t bytes) {
  std::ostringstream text;
  for (uint32_t w = 0; w * 4 < bytes; ++w) {
    uint32_t word = 0;
    std::memcpy(&word, texel + 4 * w, std::min<uint32_t>(4, bytes - 4 * w));
    text << (w ? " " : "") << "0x" << std::hex << std::setw(8) << std::setfill('0') << word;
  }
  return text.str();
}

constexpr size_t kReportedDifferences = 4;

}  // namespace

ColorDifference compare_images(const ColorImage& native, const ColorImage& layer) {
  ColorDifference result;
  result.label = native.label;
  const size_t texel_count = size_t(native.width) * native.height;
  if (native.width != layer.width || native.height != layer.height || native.format != layer.format ||
      native.texel_bytes != layer.texel_bytes || native.texels.size() != layer.texels.size() ||
      native.texels.size() != texel_count * native.texel_bytes) {
    result.shape_mismatch = true;
    return result;
  }
  result.whole_texels = !has_byte_channels(native.format);
  result.pixel_count = texel_count;
  const uint32_t bytes = native.texel_bytes;
  for (size_t p = 0; p < result.pixel_count; ++p) {
    const uint8_t* a = &native.texels[p * bytes];
    const uint8_t* b = &layer.texels[p * bytes];
    bool exact = true;
    bool over_one = false;
    if (result.whole_texels) {
      // No 8-bit channels to measure in: any difference counts as more than one LSB.
      exact = std::memcmp(a, b, bytes) == 0;
      over_one = !exact;
    } else {
      for (uint32_t c = 0; c < bytes; ++c) {
        const int difference = std::abs(int(a[c]) - int(b[c]));
        exact = exact && difference == 0;
        over_one = over_one || difference > 1;
        result.max_channel_difference[c] = std::max(result.max_channel_difference[c], difference);
      }
    }
    result.exact_pixels += exact ? 1 : 0;
    result.pixels_over_one_lsb += over_one ? 1 : 0;
    if (!exact && result.first_differences.size() < kReportedDifferences)
      result.first_differences.push_back("(" + std::to_string(p % native.width) + ", " +
                                         std::to_string(p / native.width) + ") native " + texel_words(a, bytes) +
                                         " layer " + texel_words(b, bytes));
  }
  result.exact_fraction = result.pixel_count ? double(result.exact_pixels) / double(result.pixel_count) : 1.0;
  return result;
}

std::string DepthStencilDifference::describe() const {
  if (shape_mismatch) return "depth/stencil: images differ in size, format or aspects";
  std::ostringstream text;
  text << "depth/stencil: " << depth_differences << "/" << pixel_count << " depth values differ (max "
       << max_depth_difference << "), " << stencil_differences << " stencil values differ";
  return text.str();
}

DepthStencilDifference compare_depth_stencil(const DepthStencilImage& native, const DepthStencilImage& layer) {
  DepthStencilDifference result;
  if (native.width != layer.width || native.height != layer.height || native.format != layer.format ||
      native.depth_bits.size() != layer.depth_bits.size() || native.stencil.size() != layer.stencil.size()) {
    result.shape_mismatch = true;
    return result;
  }
  result.pixel_count = size_t(native.width) * native.height;
  for (size_t i = 0; i < native.depth_bits.size(); ++i) {
    if (native.depth_bits[i] == layer.depth_bits[i]) continue;
    ++result.depth_differences;
    result.max_depth_difference =
        std::max(result.max_depth_difference, std::fabs(double(native.depth[i]) - double(layer.depth[i])));
  }
  for (size_t i = 0; i < native.stencil.size(); ++i)
    result.stencil_differences += native.stencil[i] != layer.stencil[i] ? 1 : 0;
  return result;
}

bool OutputComparison::identical() const {
  if (!structure_error.empty() || !values_difference.empty()) return false;
  for (const ColorDifference& color : colors)
    if (!color.identical()) return false;
  return !depth_stencil || depth_stencil->identical();
}

std::string OutputComparison::report() const {
  std::string text;
  if (!structure_error.empty()) text += structure_error + "\n";
  if (!values_difference.empty()) text += values_difference + "\n";
  for (const ColorDifference& color : colors) text += color.describe() + "\n";
  if (depth_stencil) text += depth_stencil->describe() + "\n";
  if (!artifact_directory.empty()) text += "images written to " + artifact_directory + "\n";
  return text;
}

OutputComparison compare_outputs_only(const SceneOutput& native, const SceneOutput& layer) {
  OutputComparison result;
  if (native.colors.size() != layer.colors.size() ||
      native.depth_stencil.has_value() != layer.depth_stencil.has_value()) {
    result.structure_error = "the two runs returned different sets of images";
    return result;
  }
  if (native.values != layer.values) {
    auto list = [](const std::vector<uint64_t>& v) {
      std::string text;
      for (uint64_t x : v) text += (text.empty() ? "" : ", ") + std::to_string(x);
      return "[" + text + "]";
    };
    result.values_difference = "read-back values differ: native " + list(native.values) + ", layer " + list(layer.values);
  }
  for (size_t i = 0; i < native.colors.size(); ++i) result.colors.push_back(compare_images(native.colors[i], layer.colors[i]));
  if (native.depth_stencil) result.depth_stencil = compare_depth_stencil(*native.depth_stencil, *layer.depth_stencil);
  return result;
}

OutputComparison compare_outputs(const SceneOutput& native, const SceneOutput& layer, const std::string& test_name) {
  OutputComparison result = compare_outputs_only(native, layer);
  if (!result.structure_error.empty()) return result;
  // POM_HARNESS_ALWAYS_WRITE_IMAGES=1 (debugging aid) writes the pictures even when identical,
  // to look at what a scene draws.
  const char* always = std::getenv("POM_HARNESS_ALWAYS_WRITE_IMAGES");
  if (!result.identical() || (always != nullptr && always[0] != '\0' && always[0] != '0')) {
    result.artifact_directory = artifact_directory_for(test_name);
    write_artifacts(result.artifact_directory, native, layer, result);
  }
  return result;
}

std::string artifact_directory_for(const std::string& test_name) {
  const char* root = std::getenv("POMEGRANATE_TEST_ARTIFACTS");
  std::string name = test_name;
  std::replace(name.begin(), name.end(), '/', '_');
  return std::string(root != nullptr && root[0] != '\0' ? root : "build/test-artifacts") + "/" + name;
}

void write_png_rgba(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba) {
  POM_CHECK(rgba.size() == size_t(width) * height * 4, "PNG data size does not match its dimensions");
  FILE* file = std::fopen(path.c_str(), "wb");
  POM_CHECK(file != nullptr, "cannot open " + path + " for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    throw_harness_failure("libpng failed writing " + path, __FILE__, __LINE__);
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (uint32_t y = 0; y < height; ++y)
    png_write_row(png, const_cast<png_bytep>(&rgba[size_t(y) * width * 4]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
}

}  // namespace pom::harness
