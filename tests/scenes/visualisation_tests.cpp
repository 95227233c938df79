// POMEGRANATE_VIS: the layer tints every pixel by the unit that processed it (the picture
// of the paper's work distribution), so the image is no longer the app's. The layer reads
// the setting once per process, so Visualisation.TintsPixelsByUnit runs
// VisualisationProbe.RendersScene in child processes (off and fragment, n = 4) and
// compares their images: they must differ, and over the most common plain colour of the
// pixels fragments reached, the tinted one must show at least n distinct colours (one per
// fragment processor).
#include <unistd.h>

#include <gtest/gtest.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "layer_statistics.h"
#include "scene_common.h"

namespace pom::scenes {
namespace {

constexpr const char* kScene = "depth_test";  // large flat-coloured areas

std::string self_path() {
  char path[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof(path) - 1);
  return n > 0 ? std::string(path, size_t(n)) : std::string();
}

// Child: renders kScene through the layer and writes its colour texels to the file named
// by POM_VIS_PROBE_OUT (skipped when that is not set).
TEST(VisualisationProbe, RendersScene) {
  const char* out = std::getenv("POM_VIS_PROBE_OUT");
  if (!out) GTEST_SKIP() << "only run as Visualisation.TintsPixelsByUnit's child";
  harness::ContextOptions layered;
  layered.through_layer = true;
  const harness::SceneRun run = harness::render_scene(scene_named(kScene), layered);
  ASSERT_FALSE(run.output.colors.empty());
  std::ofstream file(out, std::ios::binary);
  const harness::ColorImage& image = run.output.colors[0];
  file.write(reinterpret_cast<const char*>(image.texels.data()), std::streamsize(image.texels.size()));
}

std::vector<uint8_t> run_probe(const std::string& vis, const std::string& out) {
  std::remove(out.c_str());
  const std::string command = "env POMEGRANATE_MODE=pomegranate POMEGRANATE_PIPELINES=4 POMEGRANATE_VIS=" + vis +
                              " POM_VIS_PROBE_OUT='" + out + "' '" + self_path() +
                              "' --gtest_filter=VisualisationProbe.RendersScene > '" + out + ".log' 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command << " failed; output in " << out << ".log";
  std::ifstream file(out, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

TEST(Visualisation, TintsPixelsByUnit) {
  if (pomegranate_mode_run()) GTEST_SKIP() << "runs in the default registration only";
  const char* artifacts = std::getenv("POMEGRANATE_TEST_ARTIFACTS");
  const std::string dir = artifacts ? artifacts : "/tmp";
  std::error_code ignored;
  std::filesystem::create_directories(dir, ignored);
  const std::string base = dir + "/visualisation-" + std::to_string(getpid());
  const std::vector<uint8_t> plain = run_probe("off", base + "-off.rgba");
  const std::vector<uint8_t> tinted = run_probe("fragment", base + "-fragment.rgba");
  ASSERT_FALSE(plain.empty());
  ASSERT_EQ(plain.size(), tinted.size());
  EXPECT_NE(plain, tinted) << "POMEGRANATE_VIS=fragment changed no pixel";
  // Over the most frequent plain colour among the tinted pixels (the clear colour stays:
  // no fragment touched it), the tinted image must show each fragment processor's tint.
  std::map<uint32_t, size_t> counts;
  auto colour = [](const std::vector<uint8_t>& v, size_t i) {
    return uint32_t(v[i]) | uint32_t(v[i + 1]) << 8 | uint32_t(v[i + 2]) << 16 | uint32_t(v[i + 3]) << 24;
  };
  for (size_t i = 0; i + 3 < plain.size(); i += 4)
    if (colour(plain, i) != colour(tinted, i)) ++counts[colour(plain, i)];
  uint32_t common = 0;
  size_t best = 0;
  for (const auto& [c, n] : counts)
    if (n > best) best = n, common = c;
  std::set<uint32_t> tints;
  for (size_t i = 0; i + 3 < plain.size(); i += 4)
    if (colour(plain, i) == common) tints.insert(colour(tinted, i));
  EXPECT_GE(tints.size(), 4u) << "expected one tint per fragment processor over " << best << " pixels";
}

}  // namespace
}  // namespace pom::scenes
