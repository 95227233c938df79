// The sample tests: each of pom_sample_march, pom_sample_nurbs and pom_sample_tex3d at a
// small size, rendered natively and through VK_LAYER_POMEGRANATE_sort_everywhere in
// pomegranate mode for n = 1, 4 and 16 pipelines. The PNGs must be identical, and the
// layer's statistics (POMEGRANATE_STATS) must show every render pass rendered by the layer
// with the sample's own triangle and fragment counts. Also: the samples' CPU fragment
// count agrees with a precise occlusion query, their options are checked, and window mode
// presents under a virtual X server.
// Artifacts (PNGs, logs, statistics) go to $POMEGRANATE_TEST_ARTIFACTS/samples.
#include "png_compare.h"
#include "sample_process.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace pom::sample_tests {
namespace {

struct SampleCase {
  std::string name;  // march, nurbs, tex3d
  std::string path;
  std::vector<std::string> small_args;  // a size that keeps the layered runs to a second or two
};

const std::vector<SampleCase>& samples() {
  static const std::vector<SampleCase> cases = {
      {"march", POM_SAMPLE_MARCH_PATH, {"--width", "96", "--height", "96", "--volume", "24"}},
      {"nurbs", POM_SAMPLE_NURBS_PATH,
       {"--width", "96", "--height", "96", "--ring", "8", "--tube", "4", "--tess", "4", "--passes", "2"}},
      {"tex3d", POM_SAMPLE_TEX3D_PATH, {"--width", "64", "--height", "64", "--volume", "16", "--slices", "8"}},
      // Fill-bound enough that at n = 16 one round hands a fragment processor more quads
      // than lavapipe lets a kernel loop over (compute_shaders/loop_budget.glsl): without
      // the loop budget its quads went to the wrong units and the pass fell back.
      {"tex3d_fill", POM_SAMPLE_TEX3D_PATH, {"--width", "384", "--height", "384", "--volume", "16", "--slices", "8"}},
  };
  return cases;
}

const SampleCase& sample(const std::string& name) {
  for (const SampleCase& c : samples())
    if (c.name == name) return c;
  throw std::runtime_error("no sample " + name);
}

std::string artifacts() {
  const char* root = std::getenv("POMEGRANATE_TEST_ARTIFACTS");
  const std::string dir = std::string(root && *root ? root : "/tmp") + "/samples";
  std::filesystem::create_directories(dir);
  return dir;
}

using Environment = std::map<std::string, std::optional<std::string>>;

// Native: no layer, whatever the calling environment enables.
Environment native_environment() {
  return {{"VK_INSTANCE_LAYERS", std::nullopt}, {"POMEGRANATE_MODE", std::nullopt},
          {"POMEGRANATE_PIPELINES", std::nullopt}, {"POMEGRANATE_STATS", std::nullopt}};
}

Environment layer_environment(unsigned pipelines, const std::string& stats) {
  return {{"VK_INSTANCE_LAYERS", "VK_LAYER_POMEGRANATE_sort_everywhere"},
          {"POMEGRANATE_MODE", "pomegranate"},
          {"POMEGRANATE_PIPELINES", std::to_string(pipelines)},
          {"POMEGRANATE_STATS", stats},
          {"POMEGRANATE_LOG", "info"}};
}

ProcessResult run_sample(const SampleCase& s, std::vector<std::string> extra, const Environment& env,
                         const std::string& stem) {
  std::vector<std::string> argv = {s.path};
  argv.insert(argv.end(), s.small_args.begin(), s.small_args.end());
  argv.insert(argv.end(), extra.begin(), extra.end());
  return run_process(argv, env, stem);
}

std::string describe(const ProcessResult& r) {
  return "exit status " + std::to_string(r.exit_status) + "\n--- stdout\n" + r.output + "--- stderr\n" + r.errors;
}

uint64_t sum(const nlohmann::json& units, const char* field) {
  uint64_t total = 0;
  for (const nlohmann::json& u : units) total += u.at(field).get<uint64_t>();
  return total;
}

// The CPU count rounds its transform differently from the vertex shader: allow a few
// fragments on triangle edges (in practice the counts have always been equal).
bool counts_agree(uint64_t cpu, uint64_t gpu) {
  const uint64_t diff = cpu > gpu ? cpu - gpu : gpu - cpu;
  return diff <= std::max<uint64_t>(2, cpu / 1000);
}

constexpr unsigned kLayerFrames = 2;

class LayerRun : public testing::TestWithParam<std::tuple<std::string, unsigned>> {};

TEST_P(LayerRun, IdenticalToNative) {
  const SampleCase& s = sample(std::get<0>(GetParam()));
  const unsigned n = std::get<1>(GetParam());
  const std::string stem = artifacts() + "/" + s.name + "-n" + std::to_string(n);
  const std::string native_png = stem + "-native.png", layer_png = stem + "-layer.png", stats = stem + "-stats.json";
  std::filesystem::remove(stats);

  const ProcessResult native = run_sample(s, {"--out", native_png}, native_environment(), stem + "-native");
  ASSERT_EQ(native.exit_status, 0) << "native run of " << s.name << ": " << describe(native);
  const ProcessResult layer = run_sample(s, {"--out", layer_png, "--frames", std::to_string(kLayerFrames)},
                                         layer_environment(n, stats), stem + "-layer");
  ASSERT_EQ(layer.exit_status, 0) << "layered run of " << s.name << " (n=" << n << "): " << describe(layer);
  std::printf("%s n=%u: native %.2f s, layer %.2f s (%u frames)\n", s.name.c_str(), n, native.seconds, layer.seconds,
              kLayerFrames);

  const std::string difference = compare_images(read_png(native_png), read_png(layer_png));
  EXPECT_TRUE(difference.empty()) << s.name << " n=" << n << ": " << difference << "\n(images: " << native_png
                                  << ", " << layer_png << ")";

  const std::optional<uint64_t> triangles = report_value(native.output, "triangles");
  const std::optional<uint64_t> fragments = report_value(native.output, "fragments");
  ASSERT_TRUE(triangles && fragments) << "no triangles/fragments in the report:\n" << native.output;
  EXPECT_EQ(report_value(layer.output, "triangles"), triangles);
  EXPECT_EQ(report_value(layer.output, "fragments"), fragments);

  std::ifstream file(stats);
  ASSERT_TRUE(file) << "the layer wrote no statistics to " << stats << "\n" << describe(layer);
  nlohmann::json doc;
  ASSERT_NO_THROW(doc = nlohmann::json::parse(file)) << "cannot parse " << stats;
  EXPECT_EQ(doc.at("pipelines").get<unsigned>(), n);
  const nlohmann::json& passes = doc.at("render_passes");
  ASSERT_EQ(passes.size(), kLayerFrames) << "one render pass per frame expected in " << stats;
  for (const nlohmann::json& pass : passes) {
    const std::string where = s.name + " n=" + std::to_string(n) + " render pass " + std::to_string(pass.at("index").get<int>());
    ASSERT_EQ(pass.at("rendered_by"), "layer")
        << where << " went to the driver: " << pass.value("fallback_reason", std::string("(no reason)"));
    EXPECT_EQ(pass.at("geometry").at("input_primitives").get<uint64_t>(), *triangles) << where;
    const uint64_t rasterized = sum(pass.at("rasterizers"), "fragments");
    EXPECT_TRUE(counts_agree(*fragments, rasterized))
        << where << ": the layer rasterized " << rasterized << " fragments, the sample counted " << *fragments;
    EXPECT_EQ(sum(pass.at("textures"), "fragments"), rasterized) << where;
  }
}

std::vector<std::tuple<std::string, unsigned>> layer_cases() {
  std::vector<std::tuple<std::string, unsigned>> cases;
  for (const SampleCase& s : samples()) {
    if (s.name == "tex3d_fill") {
      cases.emplace_back(s.name, 16u);
      continue;
    }
    for (unsigned n : {1u, 4u, 16u}) cases.emplace_back(s.name, n);
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Samples, LayerRun, testing::ValuesIn(layer_cases()),
                         [](const testing::TestParamInfo<std::tuple<std::string, unsigned>>& param) {
                           return std::get<0>(param.param) + "_n" + std::to_string(std::get<1>(param.param));
                         });

// The multi-threaded mode (--contexts N): N threads record N graphics contexts, submitted
// together with VK_POMEGRANATE_parallel_api, through the layer in capture mode (the merged
// list replayed to the driver) and in pomegranate mode at n = 4. The contexts' graphics
// semaphores chain every draw to the one before it in the serial order (a P before and a
// V after each subcube / patch, sample_runner.h), so the only interleaving the sequencer
// may choose is the serial order itself: the merged pass is the serial pass (each
// context's state re-recorded where the context changes), and the image must be the
// serial native one, bit for bit.
struct ContextsCase {
  std::string sample;
  unsigned contexts;
  std::string mode;  // capture, pomegranate
};

class ContextsRun : public testing::TestWithParam<ContextsCase> {};

TEST_P(ContextsRun, IdenticalToSerialNative) {
  const ContextsCase& c = GetParam();
  const SampleCase& s = sample(c.sample);
  constexpr unsigned n = 4;
  const std::string stem = artifacts() + "/" + s.name + "-contexts" + std::to_string(c.contexts) + "-" + c.mode;
  const std::string native_png = stem + "-native.png", layer_png = stem + "-layer.png", stats = stem + "-stats.json";
  std::filesystem::remove(stats);

  const ProcessResult native = run_sample(s, {"--out", native_png}, native_environment(), stem + "-native");
  ASSERT_EQ(native.exit_status, 0) << describe(native);
  EXPECT_EQ(report_value(native.output, "contexts"), 1u) << native.output;
  Environment env = layer_environment(n, stats);
  env["POMEGRANATE_MODE"] = c.mode;
  const ProcessResult layer =
      run_sample(s, {"--out", layer_png, "--frames", std::to_string(kLayerFrames), "--contexts", std::to_string(c.contexts)},
                 env, stem + "-layer");
  ASSERT_EQ(layer.exit_status, 0) << describe(layer);
  EXPECT_EQ(report_value(layer.output, "contexts"), c.contexts) << layer.output;
  EXPECT_EQ(report_value(layer.output, "triangles"), report_value(native.output, "triangles"));

  const std::string difference = compare_images(read_png(native_png), read_png(layer_png));
  EXPECT_TRUE(difference.empty()) << s.name << " --contexts " << c.contexts << " (" << c.mode << "): " << difference
                                  << "\n(images: " << native_png << ", " << layer_png << ")";
  if (c.mode != "pomegranate") return;
  std::ifstream file(stats);
  ASSERT_TRUE(file) << "the layer wrote no statistics to " << stats << "\n" << describe(layer);
  const nlohmann::json doc = nlohmann::json::parse(file);
  const nlohmann::json& passes = doc.at("render_passes");
  ASSERT_EQ(passes.size(), kLayerFrames) << "one merged render pass per frame expected in " << stats;
  for (const nlohmann::json& pass : passes) {
    ASSERT_EQ(pass.at("rendered_by"), "layer") << pass.value("fallback_reason", std::string("(no reason)"));
    const uint64_t draws = pass.at("geometry").at("draws").get<uint64_t>();
    const uint64_t triangles = pass.at("geometry").at("input_primitives").get<uint64_t>();
    EXPECT_EQ(triangles, *report_value(native.output, "triangles"));
    // Per-context work and sequencer traffic (docs/statistics.md, PARALLEL): context c
    // records items c, c + N, ... (round-robin), so its draw count is known exactly.
    ASSERT_TRUE(pass.contains("parallel")) << "no parallel statistics in " << stats;
    const nlohmann::json& parallel = pass.at("parallel");
    EXPECT_EQ(parallel.at("contexts").get<unsigned>(), c.contexts);
    const nlohmann::json& per_context = parallel.at("per_context");
    ASSERT_EQ(per_context.size(), c.contexts);
    uint64_t draw_sum = 0, triangle_sum = 0;
    for (unsigned k = 0; k < c.contexts; ++k) {
      const uint64_t expected = draws / c.contexts + (k < draws % c.contexts ? 1 : 0);
      EXPECT_EQ(per_context[k].at("draws").get<uint64_t>(), expected) << "context " << k;
      if (expected) {
        EXPECT_GT(per_context[k].at("triangles").get<uint64_t>(), 0u) << "context " << k;
      }
      draw_sum += per_context[k].at("draws").get<uint64_t>();
      triangle_sum += per_context[k].at("triangles").get<uint64_t>();
    }
    EXPECT_EQ(draw_sum, draws);
    EXPECT_EQ(triangle_sum, triangles);
    const nlohmann::json& sequencer = parallel.at("sequencer");
    const uint64_t start = sequencer.at("start").get<uint64_t>(), yield = sequencer.at("yield").get<uint64_t>(),
                   execute = sequencer.at("execute").get<uint64_t>();
    // A total order over more draws than contexts: every context runs, and yields at
    // least at every handover to the next context.
    EXPECT_GE(execute, uint64_t(c.contexts));
    EXPECT_GE(yield, uint64_t(c.contexts));
    EXPECT_GE(start, uint64_t(c.contexts));
    EXPECT_EQ(sequencer.at("flits").get<uint64_t>(), start + yield + execute);
    // The ring of semaphores: one V (AdvanceContext) per item, one AwaitContext per P that
    // a V released (every item but the first).
    EXPECT_EQ(sequencer.at("advance_context").get<uint64_t>(), draws);
    EXPECT_EQ(sequencer.at("await_context").get<uint64_t>(), draws - 1);
  }
}

std::vector<ContextsCase> contexts_cases() {
  std::vector<ContextsCase> cases;
  for (const char* name : {"march", "nurbs"})
    for (unsigned contexts : {2u, 4u})
      for (const char* mode : {"capture", "pomegranate"}) cases.push_back({name, contexts, mode});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Samples, ContextsRun, testing::ValuesIn(contexts_cases()),
                         [](const testing::TestParamInfo<ContextsCase>& param) {
                           return param.param.sample + "_contexts" + std::to_string(param.param.contexts) + "_" +
                                  param.param.mode;
                         });

// --contexts needs the extension: natively, and in passthrough mode (where the layer does
// not offer it), the sample says so and exits 1.
TEST(ContextsMode, WithoutTheExtensionIsAClearError) {
  const SampleCase& s = sample("nurbs");
  for (const char* mode : {"native", "passthrough"}) {
    Environment env = native_environment();
    if (std::string(mode) == "passthrough") {
      env = layer_environment(4, artifacts() + "/contexts-passthrough-stats.json");
      env["POMEGRANATE_MODE"] = "passthrough";
    }
    const std::string stem = artifacts() + "/contexts-" + mode;
    const ProcessResult r = run_sample(s, {"--contexts", "2", "--out", stem + ".png"}, env, stem);
    EXPECT_EQ(r.exit_status, 1) << mode << ": " << describe(r);
    EXPECT_NE(r.errors.find("VK_POMEGRANATE_parallel_api"), std::string::npos) << mode << ": " << r.errors;
  }
  const ProcessResult one = run_process({s.path, "--contexts", "1"}, native_environment(), artifacts() + "/contexts-1");
  EXPECT_EQ(one.exit_status, 1) << describe(one);  // N >= 2
}

// Window mode (--window): under a virtual X server (xvfb-run, scripts/install-deps.sh) the
// sample presents every frame through a swapchain, natively and through the layer; the
// layer renders the same render pass, so the PNGs must be identical, and the statistics
// show every frame's pass rendered by the layer.
TEST(WindowMode, PresentsEveryFrameAndMatchesNative) {
  const SampleCase& s = sample("tex3d");
  const std::string xvfb = "/usr/bin/xvfb-run";
  ASSERT_TRUE(std::filesystem::exists(xvfb)) << xvfb << " is missing (package xvfb, scripts/install-deps.sh)";
  const std::string stem = artifacts() + "/window";
  const std::string native_png = stem + "-native.png", layer_png = stem + "-layer.png", stats = stem + "-stats.json";
  std::filesystem::remove(stats);
  const auto windowed = [&](const std::string& png) {
    std::vector<std::string> argv = {xvfb, "-a", s.path};
    argv.insert(argv.end(), s.small_args.begin(), s.small_args.end());
    for (const char* a : {"--window", "--frames", "3", "--out"}) argv.push_back(a);
    argv.push_back(png);
    return argv;
  };
  const ProcessResult native = run_process(windowed(native_png), native_environment(), stem + "-native");
  ASSERT_EQ(native.exit_status, 0) << describe(native);
  EXPECT_NE(native.output.find("window     3 frames presented"), std::string::npos) << native.output;
  const ProcessResult layer = run_process(windowed(layer_png), layer_environment(4, stats), stem + "-layer");
  ASSERT_EQ(layer.exit_status, 0) << describe(layer);
  EXPECT_NE(layer.output.find("window     3 frames presented"), std::string::npos) << layer.output;
  const std::string difference = compare_images(read_png(native_png), read_png(layer_png));
  EXPECT_TRUE(difference.empty()) << difference;
  std::ifstream file(stats);
  ASSERT_TRUE(file) << "no statistics at " << stats << "\n" << describe(layer);
  const nlohmann::json doc = nlohmann::json::parse(file);
  EXPECT_EQ(doc.at("summary").at("rendered_by_layer").get<int>(), 3);
  EXPECT_EQ(doc.at("summary").at("rendered_by_driver").get<int>(), 0);
}

TEST(WindowMode, WithoutADisplayIsAClearError) {
  const SampleCase& s = sample("tex3d");
  Environment env = native_environment();
  env["DISPLAY"] = std::nullopt;
  const ProcessResult r = run_process({s.path, "--window", "--out", artifacts() + "/no-display.png"}, env,
                                      artifacts() + "/no-display");
  EXPECT_EQ(r.exit_status, 1) << describe(r);
  EXPECT_NE(r.errors.find("no display"), std::string::npos) << r.errors;
}

class NativeRun : public testing::TestWithParam<std::string> {};

TEST_P(NativeRun, CpuFragmentCountMatchesOcclusionQuery) {
  const SampleCase& s = sample(GetParam());
  const std::string stem = artifacts() + "/" + s.name + "-query";
  const ProcessResult r = run_sample(s, {"--out", stem + ".png", "--count", "query"}, native_environment(), stem);
  ASSERT_EQ(r.exit_status, 0) << describe(r);
  const std::optional<uint64_t> cpu = report_value(r.output, "fragments"), query = report_value(r.output, "query");
  ASSERT_TRUE(cpu && query) << r.output;
  EXPECT_TRUE(counts_agree(*cpu, *query)) << "CPU " << *cpu << ", occlusion query " << *query;
}

TEST_P(NativeRun, OptionsAreChecked) {
  const SampleCase& s = sample(GetParam());
  const std::string stem = artifacts() + "/" + s.name + "-options";
  const ProcessResult help = run_process({s.path, "--help"}, native_environment(), stem + "-help");
  EXPECT_EQ(help.exit_status, 0) << describe(help);
  EXPECT_NE(help.output.find("--frames"), std::string::npos) << help.output;
  const ProcessResult bad = run_process({s.path, "--no-such-option", "1"}, native_environment(), stem + "-bad");
  EXPECT_EQ(bad.exit_status, 1) << describe(bad);
  EXPECT_NE(bad.errors.find("unknown option '--no-such-option'"), std::string::npos) << bad.errors;
  const ProcessResult range = run_process({s.path, "--width", "0"}, native_environment(), stem + "-range");
  EXPECT_EQ(range.exit_status, 1) << describe(range);
}

INSTANTIATE_TEST_SUITE_P(Samples, NativeRun, testing::Values("march", "nurbs", "tex3d"),
                         [](const testing::TestParamInfo<std::string>& param) { return param.param; });

}  // namespace
}  // namespace pom::sample_tests
