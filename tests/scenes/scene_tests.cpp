// GoogleTest suites over every scene:
//   Scenes/Capture.Identical/<scene>     native vs through-the-layer images must be identical
//                                        (exact-match fraction 1.0, no depth/stencil differences);
//   Scenes/Validation.NoErrors/<scene>   the scene through the layer with VK_LAYER_KHRONOS_validation
//                                        below it, and natively with validation, reports no errors.
#include "check.h"
#include "scene_common.h"

#include <gtest/gtest.h>

namespace pom::scenes {

const std::vector<harness::Scene>& all_scenes() {
  static const std::vector<harness::Scene> scenes = [] {
    std::vector<harness::Scene> list;
    for (auto group : {geometry_scenes, depth_stencil_scenes, blending_scenes, texture_scenes, command_scenes,
                       dynamic_scenes}) {
      std::vector<harness::Scene> more = group();
      list.insert(list.end(), more.begin(), more.end());
    }
    return list;
  }();
  return scenes;
}

const harness::Scene& scene_named(const std::string& name) {
  for (const harness::Scene& scene : all_scenes())
    if (scene.name == name) return scene;
  throw harness::HarnessError("no scene named " + name);
}

namespace {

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
  const harness::OutputComparison comparison = harness::render_native_and_layer(scene, current_test_name());
  EXPECT_TRUE(comparison.structure_error.empty()) << comparison.structure_error;
  for (const harness::ColorDifference& color : comparison.colors) {
    EXPECT_FALSE(color.shape_mismatch) << color.describe();
    EXPECT_EQ(color.exact_fraction, 1.0) << color.describe();
    EXPECT_EQ(color.pixels_over_one_lsb, 0u) << color.describe();
  }
  if (comparison.depth_stencil) {
    EXPECT_FALSE(comparison.depth_stencil->shape_mismatch) << comparison.depth_stencil->describe();
    EXPECT_EQ(comparison.depth_stencil->depth_differences, 0u) << comparison.depth_stencil->describe();
    EXPECT_EQ(comparison.depth_stencil->stencil_differences, 0u) << comparison.depth_stencil->describe();
  }
  EXPECT_TRUE(comparison.identical()) << comparison.report();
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
