// The fuzzer's fixed CI budget (tests/fuzz/CMakeLists.txt registers it per pipeline count):
// every seed of POM_FUZZ_SEEDS (default 1..60) must render exactly as native lavapipe, and
// in pomegranate mode no pass may fall back for a reason the machine should handle (the
// reasons are printed; the known ones are listed in kExplainedFallbacks).
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <sstream>

#include "fuzz_run.h"
#include "fuzz_scene.h"

namespace {

// Fallbacks a random scene may take, each for a reason the layer documents (README,
// docs/end-to-end.md): sRGB blending with destination-dependent factors is not measured;
// a lone B8G8R8A8_UNORM target without depth is llvmpipe's linear path (issue 16 item 1).
const char* const kExplainedFallbacks[] = {"destination-dependent", "linear path"};

// One seed through the fuzzer, quietly (the regressions below).
pom::fuzz::FuzzRunResult run_seed(uint32_t seed) {
  pom::fuzz::FuzzRunOptions options;
  options.first_seed = options.last_seed = seed;
  options.progress = false;
  return pom::fuzz::run_fuzz(options, std::cerr);
}

TEST(Fuzz, RandomScenesMatchNative) {
  pom::fuzz::FuzzRunOptions options;
  const char* range = std::getenv("POM_FUZZ_SEEDS");
  ASSERT_TRUE(pom::fuzz::parse_seed_range(range ? range : "1..60", &options.first_seed, &options.last_seed))
      << "POM_FUZZ_SEEDS='" << range << "' (expected A..B)";
  options.progress = false;
  const pom::fuzz::FuzzRunResult result = pom::fuzz::run_fuzz(options, std::cerr);
  std::ostringstream summary;
  pom::fuzz::print_summary(result, summary);
  std::cout << summary.str();
  EXPECT_EQ(result.exact, result.seeds) << summary.str();
  // Pomegranate mode (as registered): most passes must have reached the machine.
  EXPECT_GT(result.layer_passes, result.driver_passes) << summary.str();
  for (const pom::fuzz::FuzzFailure& f : result.failures)
    ADD_FAILURE() << "seed " << f.seed << ": " << f.difference << "reduced:\n" << f.reduced;
  for (const auto& [reason, count] : result.fallback_reasons) {
    bool explained = false;
    for (const char* known : kExplainedFallbacks) explained = explained || reason.find(known) != std::string::npos;
    EXPECT_TRUE(explained) << count << " passes fell back: " << reason;
  }
}

// Issue 16 item 1: seed 89 (reduced: one blended triangle at the right edge of a 69x63
// B8G8R8A8_UNORM target without depth) differed in a pixel by up to 151 when the machine
// drew it, since llvmpipe takes its linear path there. The pass must go to the driver,
// with the reason logged, and match. (The generator is seeded: should it change, the
// first assertion notices that seed 89 is no longer such a scene.)
TEST(FuzzRegressions, LinearPathFramebufferGoesToTheDriver) {
  const pom::fuzz::FuzzScene scene = pom::fuzz::generate_scene(89, {});
  ASSERT_EQ(scene.color_format, VK_FORMAT_B8G8R8A8_UNORM) << pom::fuzz::describe(scene);
  ASSERT_EQ(scene.depth_format, VK_FORMAT_UNDEFINED) << pom::fuzz::describe(scene);
  const pom::fuzz::FuzzRunResult result = run_seed(89);
  EXPECT_EQ(result.exact, 1u);
  bool linear = false;
  for (const auto& [reason, count] : result.fallback_reasons) linear = linear || reason.find("linear path") != std::string::npos;
  EXPECT_TRUE(linear) << "the pass was not handed to the driver for llvmpipe's linear path";
}

// Issue 16: seed 489 (an RGBA32F target, one triangle in polygon mode LINE whose colour
// the shader scales far beyond fp32's reach, blended REVERSE_SUBTRACT with SRC_COLOR /
// ZERO for colour and another alpha factor) differed in R and G along the lines: natively
// -NaN where pixels were drawn twice, through the machine -inf. lavapipe blends the
// channels as one vector, so a ZERO colour factor beside another alpha factor is a
// product computed like any other (-inf * 0 = NaN), not the ZERO shortcut
// (fragment_color.glsl term()). It must render on the machine and match.
TEST(FuzzRegressions, ZeroColourFactorBesideAnotherAlphaFactorIsAProduct) {
  const pom::fuzz::FuzzScene scene = pom::fuzz::generate_scene(489, {});
  ASSERT_EQ(scene.color_format, VK_FORMAT_R32G32B32A32_SFLOAT) << pom::fuzz::describe(scene);
  const pom::fuzz::FuzzRunResult result = run_seed(489);
  EXPECT_EQ(result.exact, 1u);
  EXPECT_EQ(result.driver_passes, 0u) << "the pass must reach the machine";
  for (const pom::fuzz::FuzzFailure& f : result.failures)
    ADD_FAILURE() << "seed " << f.seed << ": " << f.difference << "reduced:\n" << f.reduced;
}

}  // namespace
