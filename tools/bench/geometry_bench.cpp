// Geometry-stage throughput benchmark: triangles per second through primitive assembly,
// clip test and clipping, culling, setup, 64x64 subdivision and distribution (the CPU
// half of the Pomegranate geometry unit, issue 4) on one core, for small (2-pixel),
// medium and large triangles. The paper's geometry unit runs at 20 Mvert/s; our goal for
// small triangles is 20 Mtri/s per core.
//
// Vertex shading is not measured (it runs on the GPU): the post-transform buffers are
// built once. Each scene is run for a few hundred milliseconds after a warm-up, with the
// command streams reused between iterations (no allocation in the measured loop), and the
// best iteration is reported.
//
// usage: pom_geometry_bench [--rasterizers N] [--varyings N] [--seconds S] [--scene TEXT]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "distribution/distributor.h"
#include "distribution/pomegranate_policy.h"
#include "geometry/geometry_stage.h"

namespace {

using namespace pom::geometry;
namespace rec = pom::records;

constexpr uint32_t kWidth = 1920, kHeight = 1080;

struct Scene {
  std::string name;
  std::vector<float> vertices;
  std::vector<uint32_t> indices;  // empty: non-indexed triangle list
  rec::VertexLayout layout;
  uint32_t triangles = 0;
};

rec::VertexLayout make_layout(uint32_t varyings) {
  rec::VertexLayout l;
  l.varying_count = varyings;
  for (uint32_t i = 0; i < varyings; ++i) l.interpolation[i] = rec::kInterpSmooth;
  return l;
}

// Appends a vertex at window position (x, y) with clip w and varyings.
void add_vertex(Scene& s, float x, float y, float w, std::mt19937& rng) {
  const uint32_t stride = s.layout.stride();
  const size_t base = s.vertices.size();
  s.vertices.resize(base + stride, 0.0f);
  float* v = s.vertices.data() + base;
  v[0] = (x / (0.5f * kWidth) - 1.0f) * w;
  v[1] = (y / (0.5f * kHeight) - 1.0f) * w;
  v[2] = 0.5f * w;
  v[3] = w;
  v[rec::kVertexWordPointSize] = 1.0f;
  std::uniform_real_distribution<float> c(0.0f, 1.0f);
  for (uint32_t i = 0; i < s.layout.varying_count; ++i)
    for (int k = 0; k < 4; ++k) v[s.layout.varyings_offset() + 4 * i + k] = c(rng);
}

// Independent triangles (3 vertices each) of legs `size` at random places; a fraction
// `border` of them straddle the screen edge and need clipping.
Scene random_triangles(const char* name, uint32_t count, float size, float border,
                       uint32_t varyings) {
  Scene s;
  s.name = name;
  s.layout = make_layout(varyings);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> px(0.0f, kWidth - size), py(0.0f, kHeight - size),
      u(0.0f, 1.0f);
  for (uint32_t t = 0; t < count; ++t) {
    float x = px(rng), y = py(rng);
    if (u(rng) < border) x = -0.5f * size;  // crosses the left edge
    const float w = 1.0f + u(rng);
    add_vertex(s, x, y, w, rng);
    if (t & 1) {  // alternate orientation so both facing paths run
      add_vertex(s, x + size, y, w, rng);
      add_vertex(s, x, y + size, w, rng);
    } else {
      add_vertex(s, x, y + size, w, rng);
      add_vertex(s, x + size, y, w, rng);
    }
  }
  s.triangles = count;
  return s;
}

// An indexed grid mesh of cells `cell` pixels wide (two triangles per cell).
Scene grid_mesh(const char* name, uint32_t columns, uint32_t rows, float cell, uint32_t varyings) {
  Scene s;
  s.name = name;
  s.layout = make_layout(varyings);
  std::mt19937 rng(777);
  for (uint32_t y = 0; y <= rows; ++y)
    for (uint32_t x = 0; x <= columns; ++x)
      add_vertex(s, 8.0f + float(x) * cell, 8.0f + float(y % 400) * cell, 1.0f, rng);
  for (uint32_t y = 0; y < rows; ++y)
    for (uint32_t x = 0; x < columns; ++x) {
      const uint32_t a = y * (columns + 1) + x, b = a + 1, c = a + columns + 1, d = c + 1;
      s.indices.insert(s.indices.end(), {a, c, b, b, c, d});
    }
  s.triangles = columns * rows * 2;
  return s;
}

struct Result {
  double best_seconds = 1e30;
  uint64_t packets = 0;
  uint64_t words = 0;
  GeometryCounters counters;
};

Result run(const Scene& scene, uint32_t rasterizers, double seconds) {
  DrawInput draw;
  draw.vertices = scene.vertices.data();
  draw.vertex_count = uint32_t(scene.vertices.size() / scene.layout.stride());
  draw.layout = scene.layout;
  draw.topology = Topology::triangle_list;
  if (!scene.indices.empty()) {
    draw.index_type = IndexType::uint32;
    draw.indices = scene.indices.data();
    draw.index_count = uint32_t(scene.indices.size());
  }
  RasterState state;
  state.viewport = {0, 0, float(kWidth), float(kHeight), 0, 1};
  state.scissor_width = kWidth;
  state.scissor_height = kHeight;
  state.framebuffer_width = kWidth;
  state.framebuffer_height = kHeight;
  state.cull_mode = CullMode::none;

  pom::distribution::Distributor d(rasterizers,
                                   std::make_unique<pom::distribution::PomegranatePolicy>());
  GeometryStage stage;
  Result result;
  auto one = [&]() {
    stage.reset_counters();
    d.begin_pass();
    const Status s = stage.run_draw(draw, state, d);
    d.end_pass();
    if (!s.ok()) {
      std::fprintf(stderr, "%s: %s\n", scene.name.c_str(), s.message.c_str());
      std::exit(1);
    }
  };
  one();  // warm-up: grows the streams to their working size
  one();
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const auto t0 = std::chrono::steady_clock::now();
    one();
    const auto t1 = std::chrono::steady_clock::now();
    result.best_seconds =
        std::min(result.best_seconds, std::chrono::duration<double>(t1 - t0).count());
    if (std::chrono::duration<double>(t1 - start).count() > seconds) break;
  }
  result.counters = stage.counters();
  for (uint32_t r = 0; r < rasterizers; ++r) {
    result.packets += d.counters(r).primitives;
    result.words += d.counters(r).ring_words;
  }
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  uint32_t rasterizers = 4, varyings = 1;
  double seconds = 0.5;
  std::string only;  // run the scenes whose name contains this
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--rasterizers"))
      rasterizers = uint32_t(std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--varyings"))
      varyings = uint32_t(std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--seconds"))
      seconds = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--scene"))
      only = argv[i + 1];
  }
  std::vector<Scene> scenes;
  scenes.push_back(random_triangles("small (2 px), list", 300000, 2.0f, 0.0f, varyings));
  scenes.push_back(grid_mesh("small (2 px), indexed grid", 500, 300, 2.0f, varyings));
  scenes.push_back(random_triangles("small (2 px), 5% clipped", 300000, 2.0f, 0.05f, varyings));
  scenes.push_back(random_triangles("medium (50 px)", 200000, 10.0f, 0.0f, varyings));
  scenes.push_back(random_triangles("large (20000 px)", 5000, 200.0f, 0.0f, varyings));

  std::printf("pom_geometry_bench: one core, %u rasterizers, %u smooth vec4 varying(s), %ux%u\n",
              rasterizers, varyings, kWidth, kHeight);
  std::printf("%-28s %10s %9s %8s %11s %11s\n", "scene", "tris/iter", "Mtri/s", "ns/tri",
              "packets/tri", "ring GB/s");
  for (const Scene& s : scenes) {
    if (!only.empty() && s.name.find(only) == std::string::npos) continue;
    const Result r = run(s, rasterizers, seconds);
    const double tri_per_s = s.triangles / r.best_seconds;
    std::printf("%-28s %10u %9.2f %8.1f %11.2f %11.2f\n", s.name.c_str(), s.triangles,
                tri_per_s / 1e6, 1e9 / tri_per_s, double(r.packets) / s.triangles,
                double(r.words) * 4 / r.best_seconds / 1e9);
  }
  return 0;
}
