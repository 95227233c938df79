// GoogleTest suites over every scene:
//   Scenes/Capture.Identical/<scene>     native vs through-the-layer images must be identical
//                                        (exact-match fraction 1.0, no depth/stencil differences);
//   Scenes/Validation.NoErrors/<scene>   the scene through the layer with VK_LAYER_KHRONOS_validation
//                                        below it, and natively with validation, reports no errors.
// In pomegranate mode Capture.Identical also reads the layer's statistics: a scene must be
// rendered by the Pomegranate machine, or fall back to the driver for exactly the reason
// kExpectedFallbacks names, and the machine's counters must be consistent. A scene named in
// kInherentOneLsbWithoutRsqrtTable may differ by 1 LSB there on hosts the entry names, for
// the reason it gives, never more.
#include "check.h"
#include "layer_statistics.h"
#include "machine/host_rsqrt.h"
#include "scene_common.h"

#include <gtest/gtest.h>

#include <map>

namespace pom::scenes {

namespace {

// Scenes whose render passes the layer cannot render yet, with (part of) the reason it
// must log. Every other scene must be rendered by the Pomegranate machine.
const std::map<std::string, std::string> kExpectedFallbacks = {
    {"color_without_output", "has no fragment shader output and a non-zero write mask"},
    {"early_fragment_tests_discard", "discard or demote with EarlyFragmentTests"},
    {"viewport_index_depth_ranges", "a ViewportIndex output with viewports of different depth ranges"},
    {"occlusion_query_across_pass", "a query begun before the render pass is active in it"},
    {"biased_sample_mixed_samplers", "a biased 2D sample while the device has samplers with and without anisotropy"},
    {"format_b8g8r8a8_alone", "which llvmpipe may draw on its linear path"},
    {"line_stipple_wide", "wide stippled lines"},
};

// Scenes whose colours the machine can match only to 1 LSB in pomegranate mode on some
// hosts, with the reason the difference is inherent there; everywhere else, and every
// other check, stays exact (capture mode replays to the driver and must be identical).
// llvmpipe encodes linear to sRGB8 with a rational approximation on the CPU's approximate
// reciprocal square root (rsqrtps, lp_build_linear_to_srgb); the machine looks the host's
// rsqrtps up in a table (machine/host_rsqrt.h) and is then exact, but on a CPU whose
// rsqrtps it cannot tabulate it rounds the exact sRGB curve instead.
const std::map<std::string, std::string> kInherentOneLsbWithoutRsqrtTable = {
    {"format_srgb", "sRGB8 encode from the exact curve on a CPU whose rsqrtps the machine cannot tabulate"},
    {"format_srgb_ramps", "sRGB8 encode from the exact curve on a CPU whose rsqrtps the machine cannot tabulate"},
};

class LayerStatisticsEnvironment : public testing::Environment {
 public:
  void SetUp() override { route_layer_statistics(); }
};
testing::Environment* const kLayerStatistics = testing::AddGlobalTestEnvironment(new LayerStatisticsEnvironment);

void expect_rendering_path(const std::string& scene) {
  const LayerRunSummary stats = read_layer_statistics();
  ASSERT_TRUE(stats.read) << stats.error;
  for (const std::string& failure : stats.invariant_failures) ADD_FAILURE() << failure;
  auto expected = kExpectedFallbacks.find(scene);
  if (expected == kExpectedFallbacks.end()) {
    EXPECT_GE(stats.layer_passes, 1u) << "no render pass was rendered by the layer";
    for (const std::string& reason : stats.fallback_reasons) ADD_FAILURE() << "fell back to the driver: " << reason;
    return;
  }
  bool found = false;
  for (const std::string& reason : stats.fallback_reasons) found = found || reason.find(expected->second) != std::string::npos;
  EXPECT_TRUE(found) << "expected a fallback for '" << expected->second << "'; " << stats.driver_passes
                     << " passes fell back, " << stats.layer_passes << " were rendered by the layer";
}

std::vector<std::string> scene_names() {
  std::vector<std::string> names;
  for (const harness::Scene& scene : all_scenes()) names.push_back(scene.name);
  return names;
}

std::string current_test_name() {
  const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "." + info->name();
}

class Capture : public testing::TestWithParam<std::string> {};
class Validation : public testing::TestWithParam<std::string> {};

TEST_P(Capture, Identical) {
  const harness::Scene& scene = scene_named(GetParam());
  RecordProperty("covers", scene.covers);
  const auto one_lsb = kInherentOneLsbWithoutRsqrtTable.find(scene.name);
  const bool exact_colors = !pomegranate_mode_run() || machine::host_rsqrt_table().valid ||
                            one_lsb == kInherentOneLsbWithoutRsqrtTable.end();
  if (!exact_colors) RecordProperty("one_lsb", one_lsb->second);
  const harness::OutputComparison comparison = harness::render_native_and_layer(scene, current_test_name());
  EXPECT_TRUE(comparison.structure_error.empty()) << comparison.structure_error;
  for (const harness::ColorDifference& color : comparison.colors) {
    EXPECT_FALSE(color.shape_mismatch) << color.describe();
    if (exact_colors) {
      EXPECT_EQ(color.exact_fraction, 1.0) << color.describe();
    }
    EXPECT_EQ(color.pixels_over_one_lsb, 0u) << color.describe();
  }
  if (comparison.depth_stencil) {
    EXPECT_FALSE(comparison.depth_stencil->shape_mismatch) << comparison.depth_stencil->describe();
    EXPECT_EQ(comparison.depth_stencil->depth_differences, 0u) << comparison.depth_stencil->describe();
    EXPECT_EQ(comparison.depth_stencil->stencil_differences, 0u) << comparison.depth_stencil->describe();
  }
  if (exact_colors) {
    EXPECT_TRUE(comparison.identical()) << comparison.report();
  }
  if (pomegranate_mode_run()) expect_rendering_path(scene.name);
}

TEST_P(Validation, NoErrors) {
  const harness::Scene& scene = scene_named(GetParam());
  harness::ContextOptions layered;
  layered.through_layer = true;
  layered.validation = true;
  const harness::SceneRun layer_run = harness::render_scene(scene, layered);
  EXPECT_EQ(layer_run.validation.error_count, 0u)
      << "validation errors below the layer:\n" << layer_run.validation.joined();

  harness::ContextOptions native;
  native.validation = true;
  const harness::SceneRun native_run = harness::render_scene(scene, native);
  EXPECT_EQ(native_run.validation.error_count, 0u)
      << "validation errors in the scene itself (native run):\n" << native_run.validation.joined();
}

std::string parameter_name(const testing::TestParamInfo<std::string>& info) { return info.param; }

INSTANTIATE_TEST_SUITE_P(Scenes, Capture, testing::ValuesIn(scene_names()), parameter_name);
INSTANTIATE_TEST_SUITE_P(Scenes, Validation, testing::ValuesIn(scene_names()), parameter_name);

}  // namespace

}  // namespace pom::scenes
