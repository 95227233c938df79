// Self-tests of the harness itself, so that a passing scene suite means something: the
// comparison must see a one-LSB difference (a one-bit one in formats without 8-bit
// channels), and the validation messenger must count errors,
// including those reported while the device is destroyed (leaks).
#include "check.h"
#include "commands.h"
#include "image_compare.h"
#include "scene.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace pom::harness {
namespace {

ColorImage flat_image(uint32_t width, uint32_t height, uint8_t value) {
  ColorImage image;
  image.label = "color";
  image.format = VK_FORMAT_R8G8B8A8_UNORM;
  image.width = width;
  image.height = height;
  image.texels.assign(size_t(width) * height * 4, value);
  return image;
}

TEST(Harness, ComparisonCountsDifferences) {
  const ColorImage native = flat_image(7, 5, 100);
  ColorImage layer = native;
  layer.texels[(2 * 7 + 3) * 4 + 1] = 101;  // one LSB in green
  layer.texels[(4 * 7 + 6) * 4 + 3] = 90;   // ten in alpha
  const ColorDifference difference = compare_images(native, layer);
  EXPECT_EQ(difference.pixel_count, 35u);
  EXPECT_EQ(difference.exact_pixels, 33u);
  EXPECT_EQ(difference.pixels_over_one_lsb, 1u);
  EXPECT_EQ(difference.max_channel_difference[1], 1);
  EXPECT_EQ(difference.max_channel_difference[3], 10);
  EXPECT_FALSE(difference.identical());
  EXPECT_TRUE(compare_images(native, native).identical());

  DepthStencilImage depth;
  depth.format = VK_FORMAT_D32_SFLOAT;
  depth.width = 2;
  depth.height = 1;
  depth.depth_bits = {0x3f000000u, 0x3f800000u};
  depth.depth = {0.5f, 1.0f};
  DepthStencilImage other = depth;
  other.depth_bits[1] = 0x3f7fffffu;  // one ulp below 1.0: an exact compare must see it
  EXPECT_EQ(compare_depth_stencil(depth, other).depth_differences, 1u);
}

// A mismatch writes native/layer/diff PNGs (and depth pictures) under the artifact root.
TEST(Harness, MismatchWritesArtifacts) {
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "pom_harness_self_test";
  std::filesystem::remove_all(root);
  const char* previous = std::getenv("POMEGRANATE_TEST_ARTIFACTS");
  const std::string saved = previous != nullptr ? previous : "";
  setenv("POMEGRANATE_TEST_ARTIFACTS", root.c_str(), 1);

  SceneOutput native;
  native.colors.push_back(flat_image(9, 4, 50));
  native.depth_stencil = DepthStencilImage{VK_FORMAT_D24_UNORM_S8_UINT, 2, 1, {1, 2}, {0.1f, 0.2f}, {0, 1}};
  SceneOutput layer = native;
  layer.colors[0].texels[5] = 51;
  layer.depth_stencil->stencil[1] = 2;
  const OutputComparison comparison = compare_outputs(native, layer, "Self/Test.Name");

  if (previous != nullptr) setenv("POMEGRANATE_TEST_ARTIFACTS", saved.c_str(), 1);
  else unsetenv("POMEGRANATE_TEST_ARTIFACTS");

  EXPECT_FALSE(comparison.identical());
  ASSERT_TRUE(comparison.depth_stencil.has_value());
  EXPECT_EQ(comparison.depth_stencil->stencil_differences, 1u);
  EXPECT_EQ(comparison.depth_stencil->depth_differences, 0u);
  const std::filesystem::path directory = root / "Self_Test.Name";
  EXPECT_EQ(comparison.artifact_directory, directory.string());
  for (const char* file : {"native.png", "layer.png", "diff.png", "native_depth.png", "layer_depth.png"})
    EXPECT_TRUE(std::filesystem::is_regular_file(directory / file)) << file;
  std::filesystem::remove_all(root);
}

// Float, integer and packed formats are compared texel by texel: the lowest mantissa bit of
// one R32G32B32A32_SFLOAT channel makes that texel differ, and counts as more than one LSB.
TEST(Harness, ComparisonSeesOneBitInWideTexels) {
  ColorImage native;
  native.label = "float";
  native.format = VK_FORMAT_R32G32B32A32_SFLOAT;
  native.width = 3;
  native.height = 1;
  native.texel_bytes = 16;
  native.texels.assign(3 * 16, 0x3f);
  ColorImage layer = native;
  layer.texels[16 + 8] ^= 1;  // texel 1, channel 2, lowest mantissa bit
  const ColorDifference difference = compare_images(native, layer);
  EXPECT_TRUE(difference.whole_texels);
  EXPECT_EQ(difference.pixel_count, 3u);
  EXPECT_EQ(difference.exact_pixels, 2u);
  EXPECT_EQ(difference.pixels_over_one_lsb, 1u);
  EXPECT_FALSE(difference.identical());
  EXPECT_TRUE(compare_images(native, native).identical());
  ColorImage other_size = native;
  other_size.texel_bytes = 8;
  other_size.format = VK_FORMAT_R16G16B16A16_SFLOAT;
  other_size.texels.resize(3 * 8);
  EXPECT_TRUE(compare_images(native, other_size).shape_mismatch);
}

// Native, and through the layer with validation below it: in the second case the messages
// must get past our layer too, or every Validation.NoErrors test would pass vacuously.
void expect_validation_counts_errors_and_leaks(bool through_layer) {
  ContextOptions options;
  options.through_layer = through_layer;
  options.validation = true;
  GpuContext ctx(options);
  // usage 0 is invalid (VUID-VkBufferCreateInfo-usage-requiredbitmask) but harmless to lavapipe.
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 64;
  info.usage = 0;
  VkBuffer invalid = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateBuffer(ctx.device(), &info, nullptr, &invalid));
  vkDestroyBuffer(ctx.device(), invalid, nullptr);
  const size_t after_invalid_call = ctx.validation_log().error_count;
  EXPECT_GE(after_invalid_call, 1u);

  // A fence that is never destroyed: reported when the device is destroyed.
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence leaked = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateFence(ctx.device(), &fence_info, nullptr, &leaked));
  ctx.shutdown();
  EXPECT_GT(ctx.validation_log().error_count, after_invalid_call) << ctx.validation_log().joined();
}

TEST(Harness, ValidationCountsErrorsAndLeaks) { expect_validation_counts_errors_and_leaks(false); }
TEST(Harness, ValidationBelowLayerCountsErrorsAndLeaks) { expect_validation_counts_errors_and_leaks(true); }

}  // namespace
}  // namespace pom::harness
