// pom_image_compare: the image tool of the application tests and `pomegranate compare`.
// Converts gfxreconstruct BMP screenshots (and the frame-dump layer's PNGs) to RGB PNGs
// with alpha dropped, and compares two images exactly, writing a diff image when they
// differ. Written here
// rather than relying on ImageMagick so that the comparison rule (exact RGB equality,
// alpha ignored) is ours and visible, and so CI needs only libpng.
//
// Usage:
//   pom_image_compare convert <in.bmp|in.png> <out.png>
//   pom_image_compare compare <a> <b> [<diff.png> [<max-channel-delta>]]
// Exit status: 0 identical (or within the given channel delta, which only a documented
// inherent difference may use) / converted, 1 images differ, 2 error (unreadable input,
// bad arguments).
#include <png.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// An 8-bit RGB image, rows top to bottom; alpha is dropped on load because the
// swapchain's alpha channel is not part of what an application shows.
struct RgbImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3
};

std::vector<uint8_t> ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

uint32_t ReadLe32(const std::vector<uint8_t>& data, size_t offset) {
  if (offset + 4 > data.size()) throw std::runtime_error("truncated BMP header");
  return uint32_t(data[offset]) | uint32_t(data[offset + 1]) << 8 | uint32_t(data[offset + 2]) << 16 |
         uint32_t(data[offset + 3]) << 24;
}

uint16_t ReadLe16(const std::vector<uint8_t>& data, size_t offset) {
  if (offset + 2 > data.size()) throw std::runtime_error("truncated BMP header");
  return uint16_t(data[offset] | data[offset + 1] << 8);
}

// Uncompressed 24- or 32-bit BMPs, as gfxrecon-replay writes them (BGRA, BI_RGB, usually
// bottom-up). BI_BITFIELDS is accepted only with the standard BGRA masks.
RgbImage DecodeBmp(const std::vector<uint8_t>& data, const std::string& path) {
  const uint32_t pixel_offset = ReadLe32(data, 10);
  const uint32_t header_size = ReadLe32(data, 14);
  if (header_size < 40) throw std::runtime_error(path + ": unsupported BMP header (OS/2 style)");
  const int32_t width = int32_t(ReadLe32(data, 18));
  const int32_t signed_height = int32_t(ReadLe32(data, 22));
  const uint16_t bits_per_pixel = ReadLe16(data, 28);
  const uint32_t compression = ReadLe32(data, 30);
  constexpr uint32_t kBiRgb = 0, kBiBitfields = 3;
  if (width <= 0 || signed_height == 0) throw std::runtime_error(path + ": bad BMP size");
  if (bits_per_pixel != 24 && bits_per_pixel != 32)
    throw std::runtime_error(path + ": unsupported BMP depth " + std::to_string(bits_per_pixel));
  if (compression == kBiBitfields) {
    const bool standard_masks = bits_per_pixel == 32 && ReadLe32(data, 54) == 0x00ff0000u &&
                                ReadLe32(data, 58) == 0x0000ff00u && ReadLe32(data, 62) == 0x000000ffu;
    if (!standard_masks) throw std::runtime_error(path + ": unsupported BMP bit fields");
  } else if (compression != kBiRgb) {
    throw std::runtime_error(path + ": compressed BMPs are not supported");
  }
  const bool bottom_up = signed_height > 0;
  const uint32_t height = uint32_t(bottom_up ? signed_height : -signed_height);
  const size_t bytes_per_pixel = bits_per_pixel / 8;
  const size_t row_stride = (size_t(width) * bytes_per_pixel + 3) & ~size_t(3);  // rows pad to 4 bytes
  if (size_t(pixel_offset) + row_stride * height > data.size())
    throw std::runtime_error(path + ": BMP pixel data is truncated");

  RgbImage image;
  image.width = uint32_t(width);
  image.height = height;
  image.rgb.resize(size_t(image.width) * height * 3);
  for (uint32_t y = 0; y < height; ++y) {
    const uint32_t source_row = bottom_up ? height - 1 - y : y;
    const uint8_t* src = data.data() + pixel_offset + row_stride * source_row;
    uint8_t* dst = image.rgb.data() + size_t(y) * image.width * 3;
    for (uint32_t x = 0; x < image.width; ++x, src += bytes_per_pixel, dst += 3) {
      dst[0] = src[2];
      dst[1] = src[1];
      dst[2] = src[0];
    }
  }
  return image;
}

RgbImage DecodePng(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw std::runtime_error(path + ": " + png.message);
  // Reading as RGB composites any alpha onto black; the PNGs we compare are written
  // opaque, so this only matters for foreign inputs.
  png.format = PNG_FORMAT_RGB;
  RgbImage image;
  image.width = png.width;
  image.height = png.height;
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    std::string message = png.message;
    png_image_free(&png);
    throw std::runtime_error(path + ": " + message);
  }
  return image;
}

RgbImage LoadImage(const std::string& path) {
  const std::vector<uint8_t> data = ReadWholeFile(path);
  static const uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (data.size() >= 8 && std::memcmp(data.data(), kPngSignature, 8) == 0) return DecodePng(path);
  if (data.size() >= 54 && data[0] == 'B' && data[1] == 'M') return DecodeBmp(data, path);
  throw std::runtime_error(path + ": neither a PNG nor a BMP file");
}

void WritePng(const RgbImage& image, const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = image.width;
  png.height = image.height;
  png.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), 0, nullptr))
    throw std::runtime_error(path + ": " + png.message);
}

// Differing pixels in red over a dimmed grey copy of the first image, so the location of
// a mismatch is obvious at a glance.
RgbImage MakeDiffImage(const RgbImage& a, const RgbImage& b) {
  RgbImage diff = a;
  for (size_t i = 0; i < diff.rgb.size(); i += 3) {
    const bool differs = a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
    if (differs) {
      diff.rgb[i] = 255;
      diff.rgb[i + 1] = 0;
      diff.rgb[i + 2] = 0;
    } else {
      const uint8_t grey = uint8_t((a.rgb[i] * 3 + a.rgb[i + 1] * 6 + a.rgb[i + 2]) / 10 / 4);
      diff.rgb[i] = diff.rgb[i + 1] = diff.rgb[i + 2] = grey;
    }
  }
  return diff;
}

// Exit status 0 when every channel of every pixel is within `max_delta` (0: identical).
int Compare(const std::string& path_a, const std::string& path_b, const std::string& diff_path, int max_delta) {
  const RgbImage a = LoadImage(path_a);
  const RgbImage b = LoadImage(path_b);
  if (a.width != b.width || a.height != b.height) {
    std::printf("DIFFERENT SIZE: %s is %ux%u, %s is %ux%u\n", path_a.c_str(), a.width, a.height, path_b.c_str(),
                b.width, b.height);
    return 1;
  }
  uint64_t differing_pixels = 0;
  int max_channel_delta = 0;
  uint32_t first_x = 0, first_y = 0;
  for (size_t pixel = 0; pixel < size_t(a.width) * a.height; ++pixel) {
    int delta = 0;
    for (int c = 0; c < 3; ++c) delta = std::max(delta, std::abs(int(a.rgb[pixel * 3 + c]) - int(b.rgb[pixel * 3 + c])));
    if (delta == 0) continue;
    if (differing_pixels == 0) {
      first_x = uint32_t(pixel % a.width);
      first_y = uint32_t(pixel / a.width);
    }
    ++differing_pixels;
    max_channel_delta = std::max(max_channel_delta, delta);
  }
  if (differing_pixels == 0) {
    std::printf("identical (%ux%u)\n", a.width, a.height);
    return 0;
  }
  const bool within = max_channel_delta <= max_delta;
  std::printf("%s: %llu of %llu pixels differ, max channel delta %d (allowed %d), first at (%u,%u)\n",
              within ? "WITHIN TOLERANCE" : "DIFFERENT", static_cast<unsigned long long>(differing_pixels),
              static_cast<unsigned long long>(uint64_t(a.width) * a.height), max_channel_delta, max_delta, first_x,
              first_y);
  if (!diff_path.empty()) WritePng(MakeDiffImage(a, b), diff_path);
  return within ? 0 : 1;
}

void PrintUsage() {
  std::fprintf(stderr,
               "usage: pom_image_compare convert <in.bmp|in.png> <out.png>\n"
               "       pom_image_compare compare <a> <b> [<diff.png> [<max-channel-delta>]]\n");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string command = argc > 1 ? argv[1] : "";
    if (command == "convert" && argc == 4) {
      WritePng(LoadImage(argv[2]), argv[3]);
      return 0;
    }
    if (command == "compare" && argc >= 4 && argc <= 6)
      return Compare(argv[2], argv[3], argc >= 5 ? argv[4] : "", argc == 6 ? std::stoi(argv[5]) : 0);
    PrintUsage();
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "pom_image_compare: error: %s\n", error.what());
    return 2;
  }
}
