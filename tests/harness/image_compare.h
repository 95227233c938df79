// Native-vs-layer image comparison: exact-match statistics per colour image, exact depth
// and stencil difference counts, and PNG artifacts (native, layer, amplified diff) written
// under $POMEGRANATE_TEST_ARTIFACTS/<test name>/ when anything differs.
#pragma once

#include "image_data.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace pom::harness {

struct ColorDifference {
  std::string label;
  bool shape_mismatch = false;  // different size or format: nothing else is meaningful
  size_t pixel_count = 0;
  size_t exact_pixels = 0;          // all four channels equal
  double exact_fraction = 0.0;      // exact_pixels / pixel_count
  size_t pixels_over_one_lsb = 0;   // some channel differs by more than 1/255
  std::array<int, 4> max_channel_difference{};  // in 8-bit units, memory channel order
  // A format without 8-bit channels (floats, R32_UINT, A2B10G10R10): texels are equal or
  // not, a differing one counts as over one LSB, and max_channel_difference stays 0.
  bool whole_texels = false;
  // The first few differing texels, "(x, y) native <words> layer <words>" (hex, 32-bit
  // words of the texel in memory order), so a report says what differs, not only where.
  std::vector<std::string> first_differences;
  bool identical() const { return !shape_mismatch && exact_pixels == pixel_count; }
  std::string describe() const;
};

ColorDifference compare_images(const ColorImage& native, const ColorImage& layer);

struct DepthStencilDifference {
  bool shape_mismatch = false;
  size_t pixel_count = 0;
  size_t depth_differences = 0;    // raw depth bits differ
  size_t stencil_differences = 0;  // stencil values differ
  double max_depth_difference = 0.0;
  bool identical() const { return !shape_mismatch && depth_differences == 0 && stencil_differences == 0; }
  std::string describe() const;
};

DepthStencilDifference compare_depth_stencil(const DepthStencilImage& native, const DepthStencilImage& layer);

struct OutputComparison {
  std::string structure_error;  // e.g. different numbers of colour images
  std::vector<ColorDifference> colors;
  std::optional<DepthStencilDifference> depth_stencil;
  std::string values_difference;  // SceneOutput::values that differ, described; empty when equal
  std::string artifact_directory;  // where PNGs were written; empty when identical
  bool identical() const;
  std::string report() const;  // one line per image, plus where the artifacts are
};

// Compares everything two runs of a scene produced; on any difference writes PNGs into
// artifact_directory_for(test_name).
OutputComparison compare_outputs(const SceneOutput& native, const SceneOutput& layer,
                                 const std::string& test_name);
// The same comparison without artifacts (for callers that compare many candidates, such
// as the fuzzer's reduction).
OutputComparison compare_outputs_only(const SceneOutput& native, const SceneOutput& layer);

// $POMEGRANATE_TEST_ARTIFACTS (default build/test-artifacts) / test name with '/' -> '_'.
std::string artifact_directory_for(const std::string& test_name);

// 8-bit RGBA PNG writer (throws HarnessError on I/O failure).
void write_png_rgba(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba);

}  // namespace pom::harness
