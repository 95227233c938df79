// Geometry throughput versus the number of graphics contexts (VK_POMEGRANATE_parallel_api,
// docs/parallel-api.md): triangles per second through the CPU geometry stage (assembly,
// clip test, culling, setup, subdivision, distribution) when the same frame of small
// triangles is split into N contexts' draws, N = 1, 2, 4, 8.
//
// Three columns, measured on the same data:
//  - "shared stage": every context's draws through one GeometryStage and one
//    Distributor, interleaved at draw granularity (round robin). This is what the layer
//    does for a parallel pass it cannot run by blocks (a vkCmdClearAttachments inside,
//    another POMEGRANATE_ARCH), and what it did for all of them before.
//  - "layer": what the layer does in pomegranate mode (docs/parallel-api.md): one
//    ContextGeometry unit per context on its own thread, fed each draw's vertices as a
//    copy (the layer copies them out of the vertex stage's buffer) by the submitting
//    thread; then the sequencer over the draws' real block counts and the blocks replayed
//    into the pass's one Distributor in its order (append_block). Vertex shading and the
//    machine are not measured (they are the same in every column).
//  - "stage per context": each context's own GeometryStage and Distributor in its own
//    thread, nothing copied and nothing merged: the ceiling the CPU offers, bounded by the
//    cores of the machine (printed).
//
// Each configuration is run for --seconds after a warm-up; the best iteration counts.
// usage: pom_contexts_geometry_bench [--rasterizers N] [--seconds S] [--triangles N] [--draws N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include "distribution/distributor.h"
#include "distribution/pomegranate_policy.h"
#include "geometry/context_geometry.h"
#include "geometry/geometry_stage.h"
#include "sequencer/sequencer.h"

namespace {

using namespace pom::geometry;
namespace rec = pom::records;

constexpr uint32_t kWidth = 1024, kHeight = 1024;

// Independent 2-pixel triangles at random places, one smooth vec4 varying.
std::vector<float> small_triangles(uint32_t count, const rec::VertexLayout& layout) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<float> px(0.0f, kWidth - 2.0f), py(0.0f, kHeight - 2.0f), u(0.0f, 1.0f);
  const uint32_t stride = layout.stride();
  std::vector<float> v(size_t(count) * 3 * stride, 0.0f);
  for (uint32_t t = 0; t < count; ++t) {
    const float x = px(rng), y = py(rng);
    const float corner[3][2] = {{x, y}, {x + 2.0f, y}, {x, y + 2.0f}};
    for (int k = 0; k < 3; ++k) {
      float* p = v.data() + (size_t(t) * 3 + k) * stride;
      p[0] = corner[k][0] / (0.5f * kWidth) - 1.0f;
      p[1] = corner[k][1] / (0.5f * kHeight) - 1.0f;
      p[2] = 0.5f;
      p[3] = 1.0f;
      p[rec::kVertexWordPointSize] = 1.0f;
      for (int c = 0; c < 4; ++c) p[layout.varyings_offset() + c] = u(rng);
    }
  }
  return v;
}

RasterState raster_state() {
  RasterState state;
  state.viewport = {0, 0, float(kWidth), float(kHeight), 0, 1};
  state.scissor_width = kWidth;
  state.scissor_height = kHeight;
  state.framebuffer_width = kWidth;
  state.framebuffer_height = kHeight;
  state.cull_mode = CullMode::none;
  return state;
}

struct Frame {
  rec::VertexLayout layout;
  std::vector<float> vertices;
  uint32_t draws = 0, triangles_per_draw = 0;
  DrawInput draw(uint32_t index) const {
    DrawInput d;
    d.vertices = vertices.data() + size_t(index) * triangles_per_draw * 3 * layout.stride();
    d.vertex_count = triangles_per_draw * 3;
    d.layout = layout;
    d.topology = Topology::triangle_list;
    return d;
  }
};

// Runs `draws` (indices into the frame) through one stage; false on a geometry error.
bool run_draws(const Frame& f, const std::vector<uint32_t>& draws, GeometryStage& stage,
               pom::distribution::Distributor& d, const RasterState& state) {
  d.begin_pass();
  for (uint32_t k : draws) {
    const Status s = stage.run_draw(f.draw(k), state, d);
    if (!s.ok()) {
      std::fprintf(stderr, "geometry stage: %s\n", s.message.c_str());
      return false;
    }
  }
  d.end_pass();
  return true;
}

template <typename F>
double best_of(double seconds, F&& once) {
  once();  // warm-up: grows the streams to their working size
  once();
  double best = 1e30;
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const auto t0 = std::chrono::steady_clock::now();
    once();
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
    if (std::chrono::duration<double>(t1 - start).count() > seconds) break;
  }
  return best;
}

// Context c's draws: c, c + N, ... (the samples' round-robin); `merged`: all draws in the
// order a round-robin interleaving of the contexts gives (draw granularity).
std::vector<uint32_t> context_draws(uint32_t draws, uint32_t c, uint32_t contexts) {
  std::vector<uint32_t> out;
  for (uint32_t k = c; k < draws; k += contexts) out.push_back(k);
  return out;
}

// The layer's path for one frame: units per context, sequencing, replay into `merged`.
bool run_layer_path(const Frame& f, const std::vector<uint32_t>& merged, uint32_t contexts, uint32_t rasterizers,
                    const RasterState& state, pom::distribution::Distributor& out) {
  std::vector<DrawGeometry> results(f.draws);
  std::vector<uint32_t> context_of(f.draws), work_of(f.draws);
  std::vector<std::unique_ptr<ContextGeometry>> units;  // hold the blocks' words until the replay
  {
    for (uint32_t c = 0; c < contexts; ++c) units.push_back(std::make_unique<ContextGeometry>(rasterizers, GeometryConfig{}, &results));
    for (uint32_t k : merged) {
      const uint32_t c = k % contexts;  // context_draws(): draw k belongs to context k mod N
      GeometryCall call;
      call.vertices = units[c]->spare_vertices();  // as the layer does
      const DrawInput d = f.draw(k);
      call.vertices.assign(d.vertices, d.vertices + size_t(d.vertex_count) * d.layout.stride());
      call.instance_count = 1;
      call.input = d;
      call.raster = state;
      units[c]->add_call(k, std::move(call));
      units[c]->end_draw(k);
    }
    for (auto& u : units) u->finish();
  }
  pom::seq::ParallelProgram program;
  program.contexts.resize(contexts);
  for (uint32_t k = 0; k < f.draws; ++k) {
    if (!results[k].status.ok()) {
      std::fprintf(stderr, "geometry stage: %s\n", results[k].status.message.c_str());
      return false;
    }
    const uint32_t c = k % contexts;
    context_of[k] = c;
    work_of[k] = static_cast<uint32_t>(program.contexts[c].size());
    program.contexts[c].push_back({pom::seq::OpKind::work, 0, static_cast<uint32_t>(results[k].blocks.size())});
  }
  const pom::seq::Resolution r = pom::seq::resolve_parallel_api(program);
  const pom::seq::Schedule s = pom::seq::run_sequencer(r, {rasterizers});
  if (!s.ok) return false;
  // Context c's w-th draw is draw w * N + c (context_draws()).
  out.begin_pass();
  for (const pom::seq::ExecutedBlocks& e : pom::seq::executed_blocks(program, r, s)) {
    const DrawGeometry& g = results[e.work * contexts + e.ctx];
    for (uint32_t b = e.first_block; b < e.first_block + e.blocks; ++b)
      out.append_block(g.blocks[b].rasterizer, g.words.data(), g.packets.data() + g.blocks[b].first_packet,
                       g.blocks[b].packets);
  }
  out.end_pass();
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  uint32_t rasterizers = 4, triangles = 262144, draws = 256;
  double seconds = 0.5;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--rasterizers")) rasterizers = uint32_t(std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--triangles")) triangles = uint32_t(std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--draws")) draws = uint32_t(std::atoi(argv[i + 1]));
    else {
      std::fprintf(stderr, "usage: %s [--rasterizers N] [--seconds S] [--triangles N] [--draws N]\n", argv[0]);
      return 1;
    }
  }
  if (draws == 0 || rasterizers == 0 || triangles < draws) {
    std::fprintf(stderr, "%s: need --draws >= 1, --rasterizers >= 1 and --triangles >= --draws\n", argv[0]);
    return 1;
  }
  Frame f;
  f.layout.varying_count = 1;
  f.layout.interpolation[0] = rec::kInterpSmooth;
  f.draws = draws;
  f.triangles_per_draw = triangles / draws;
  f.vertices = small_triangles(f.draws * f.triangles_per_draw, f.layout);
  const uint64_t frame_triangles = uint64_t(f.draws) * f.triangles_per_draw;
  const RasterState state = raster_state();

  std::printf("pom_contexts_geometry_bench: %llu small (2 px) triangles in %u draws, %u rasterizers, %ux%u, "
              "%u hardware threads\n",
              static_cast<unsigned long long>(frame_triangles), f.draws, rasterizers, kWidth, kHeight,
              std::thread::hardware_concurrency());
  std::printf("shared stage: the contexts' draws through one geometry stage, interleaved by draw (the layer's "
              "draw-granular fallback)\n");
  std::printf("layer: a geometry unit per context on its own thread, vertices copied in, blocks sequenced and "
              "replayed into one distributor (pomegranate mode)\n");
  std::printf("stage per context: one thread and one stage per context, nothing copied or merged (the ceiling)\n\n");
  std::printf("%-9s %20s %14s %24s %15s\n", "contexts", "shared stage Mtri/s", "layer Mtri/s", "stage per context Mtri/s",
              "layer/shared");
  bool ok = true;
  for (uint32_t contexts : {1u, 2u, 4u, 8u}) {
    // Shared: the round-robin interleaving of the contexts' draws, through one stage.
    std::vector<uint32_t> merged;
    {
      std::vector<std::vector<uint32_t>> per(contexts);
      for (uint32_t c = 0; c < contexts; ++c) per[c] = context_draws(f.draws, c, contexts);
      for (size_t k = 0; merged.size() < f.draws; ++k)
        for (uint32_t c = 0; c < contexts; ++c)
          if (k < per[c].size()) merged.push_back(per[c][k]);
    }
    GeometryStage shared_stage;
    pom::distribution::Distributor shared_d(rasterizers, std::make_unique<pom::distribution::PomegranatePolicy>());
    const double shared = best_of(seconds, [&] { ok = run_draws(f, merged, shared_stage, shared_d, state) && ok; });

    // One stage per context, the contexts in parallel threads.
    std::vector<std::unique_ptr<GeometryStage>> stages;
    std::vector<std::unique_ptr<pom::distribution::Distributor>> ds;
    std::vector<std::vector<uint32_t>> per(contexts);
    for (uint32_t c = 0; c < contexts; ++c) {
      stages.push_back(std::make_unique<GeometryStage>());
      ds.push_back(std::make_unique<pom::distribution::Distributor>(
          rasterizers, std::make_unique<pom::distribution::PomegranatePolicy>()));
      per[c] = context_draws(f.draws, c, contexts);
    }
    std::vector<char> results(contexts, 1);
    const double own = best_of(seconds, [&] {
      std::vector<std::thread> threads;
      for (uint32_t c = 0; c < contexts; ++c)
        threads.emplace_back([&, c] { results[c] = run_draws(f, per[c], *stages[c], *ds[c], state); });
      for (std::thread& t : threads) t.join();
      for (char r : results) ok = ok && r;
    });
    pom::distribution::Distributor layer_d(rasterizers, std::make_unique<pom::distribution::PomegranatePolicy>());
    const double layer = best_of(seconds, [&] { ok = run_layer_path(f, merged, contexts, rasterizers, state, layer_d) && ok; });
    std::printf("%-9u %20.2f %14.2f %24.2f %14.2fx\n", contexts, frame_triangles / shared / 1e6,
                frame_triangles / layer / 1e6, frame_triangles / own / 1e6, shared / layer);
  }
  return ok ? 0 : 1;
}
