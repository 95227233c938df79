// Statistics.CountsIndependentOfFifoSizes: the work counts and the traffic of a scene
// rendered in pomegranate mode must not depend on the ring sizes; only the rounds, the
// submits and the stalls (back-pressure) may. The test runs this executable twice more as
// child processes (the layer reads its settings once per process): one scene with the
// default FIFOs and with every FIFO at one entry, for Pomegranate and for a
// screen-partitioned architecture (tile split and chained copies), and compares the two
// statistics documents with those fields removed. It also checks the rings' high-water
// marks in both runs.
#include <unistd.h>

#include <gtest/gtest.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "layer_statistics.h"

namespace pom::scenes {
namespace {

// A scene with blending (ordering-sensitive), several draws and a state change.
constexpr const char* kScene = "alpha_blending";

std::string self_path() {
  char path[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof(path) - 1);
  return n > 0 ? std::string(path, size_t(n)) : std::string();
}

// Runs a scene's Capture test in a child with `environment`; returns its statistics.
nlohmann::json run_child(const std::string& environment, const std::string& stats_path,
                         const std::string& scene = kScene) {
  std::remove(stats_path.c_str());
  const std::string command = "env POMEGRANATE_MODE=pomegranate POMEGRANATE_STATS='" + stats_path + "' " +
                              environment + " '" + self_path() + "' --gtest_filter='Scenes/Capture.Identical/" +
                              scene + "' > '" + stats_path + ".log' 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command << " failed; output in " << stats_path << ".log";
  std::ifstream file(stats_path);
  if (!file) {
    ADD_FAILURE() << "no statistics at " << stats_path;
    return {};
  }
  return nlohmann::json::parse(file);
}

// Drops the fields that legitimately depend on the FIFO sizes (and the times, which differ
// from run to run).
void drop_fifo_dependent(nlohmann::json& j) {
  if (j.is_object()) {
    for (const char* key : {"rounds", "submits", "stalls", "rings", "time_ns"}) j.erase(key);
    for (auto& [key, value] : j.items()) drop_fifo_dependent(value);
  } else if (j.is_array()) {
    for (auto& value : j) drop_fifo_dependent(value);
  }
}

TEST(Statistics, CountsIndependentOfFifoSizes) {
  // Once per build: the children set their own mode, the pomegranate-mode registrations
  // would only repeat it.
  if (pomegranate_mode_run()) GTEST_SKIP() << "runs in the default registration only";
  const char* artifacts = std::getenv("POMEGRANATE_TEST_ARTIFACTS");
  const std::string dir = artifacts ? artifacts : "/tmp";
  std::error_code ignored;  // a missing directory shows up as the children's failure
  std::filesystem::create_directories(dir, ignored);
  for (const char* arch : {"pomegranate", "sort-middle-tiled"}) {
    SCOPED_TRACE(arch);
    const std::string base = dir + "/fifo-independence-" + std::to_string(getpid()) + "-" + arch;
    const std::string env = std::string("POMEGRANATE_ARCH=") + arch;
    nlohmann::json wide = run_child(env, base + "-default.json");
    nlohmann::json narrow = run_child(
        env + " POMEGRANATE_FIFO_PRIMITIVE=1 POMEGRANATE_FIFO_TEXTURE=1 POMEGRANATE_FIFO_FRAGMENT=1",
        base + "-min.json");
    ASSERT_FALSE(wide.is_null());
    ASSERT_FALSE(narrow.is_null());
    ASSERT_EQ(wide.at("architecture"), arch);
    ASSERT_GE(wide.at("summary").at("rendered_by_layer").get<int>(), 1);
    // The rings' high-water marks: the smallest rings that carried the scene were full, the
    // default ones have room to spare. The smallest texture ring holds one SIMD quad pair
    // (two entries, FragmentMachine::create), the others one entry.
    for (const nlohmann::json& pass : narrow.at("render_passes")) {
      if (pass.at("rendered_by") != "layer") continue;
      for (const char* network : {"primitive", "texture", "fragment"}) {
        const nlohmann::json& fill = pass.at("rings").at(network);
        const int smallest = std::string(network) == "texture" ? 2 : 1;
        EXPECT_EQ(fill.at("capacity").get<int>(), smallest) << network;
        EXPECT_EQ(fill.at("high_water").get<int>(), smallest) << network;
      }
    }
    for (const nlohmann::json& pass : wide.at("render_passes")) {
      if (pass.at("rendered_by") != "layer") continue;
      for (const char* network : {"primitive", "texture", "fragment"}) {
        const nlohmann::json& fill = pass.at("rings").at(network);
        EXPECT_GT(fill.at("capacity").get<int>(), 1) << network;
        EXPECT_GE(fill.at("high_water").get<int>(), 1) << network;
      }
    }
    drop_fifo_dependent(wide);
    drop_fifo_dependent(narrow);
    EXPECT_EQ(wide.dump(1), narrow.dump(1));
  }
}

// Texel requests by owning pipeline (paper 3.4): a textured scene makes some, spread over
// the pipelines, one block per pixel and sample at most (one sample per pixel here,
// helper lanes included: 4 per shaded quad); an untextured one makes none.
TEST(Statistics, TexelRequestsByOwningPipeline) {
  if (pomegranate_mode_run()) GTEST_SKIP() << "runs in the default registration only";
  const char* artifacts = std::getenv("POMEGRANATE_TEST_ARTIFACTS");
  const std::string base = std::string(artifacts ? artifacts : "/tmp") + "/texel-requests-" + std::to_string(getpid());
  std::error_code ignored;
  std::filesystem::create_directories(std::filesystem::path(base).parent_path(), ignored);
  const nlohmann::json textured = run_child("POMEGRANATE_PIPELINES=4", base + "-textured.json", "mipmapped_texture");
  const nlohmann::json plain = run_child("POMEGRANATE_PIPELINES=4", base + "-plain.json", "triangles");
  ASSERT_FALSE(textured.is_null());
  ASSERT_FALSE(plain.is_null());
  uint64_t requests = 0, quads = 0, owners = 0;
  for (const nlohmann::json& pass : textured.at("render_passes")) {
    ASSERT_EQ(pass.at("rendered_by"), "layer");
    for (const nlohmann::json& unit : pass.at("textures")) {
      const uint64_t r = unit.at("texel_requests").get<uint64_t>();
      requests += r;
      owners += r > 0 ? 1 : 0;
      quads += unit.at("quads").get<uint64_t>();
    }
  }
  EXPECT_GT(requests, 0u);
  EXPECT_LE(requests, 4 * quads);
  EXPECT_EQ(owners, 4u) << "every pipeline's texture memory should be asked for blocks";
  EXPECT_EQ(textured.at("summary").at("texel_requests").at("total").get<uint64_t>(), requests);
  EXPECT_EQ(plain.at("summary").at("texel_requests").at("total").get<uint64_t>(), 0u);
  EXPECT_EQ(plain.at("summary").at("traffic").at("texture_bytes").get<uint64_t>(), 0u);
}

}  // namespace
}  // namespace pom::scenes
