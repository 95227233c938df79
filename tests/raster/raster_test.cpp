// The rasterizer kernel (compute_shaders/rasterizer.comp) end to end from the CPU side:
// random triangles (fixed seeds; slivers to larger than a 64x64 stamp, both windings, some
// crossing the framebuffer edge so they are clipped) go through the CPU geometry stage
// and the distribution processor, are pushed into the primitive rings from the CPU, and
// the kernel is pumped in rounds with a test consumer draining its output rings. Checked:
//   - every rasterizer's output, in order, equals a brute-force CPU evaluation of its
//     packets' edge functions (quads in the kernel's tile order within each packet's box, NextR /
//     barriers / state passed on in place), whatever the ring capacities (back-pressure,
//     resuming mid-primitive);
//   - the covered pixels equal native lavapipe's: the same clip-space triangles drawn in
//     one draw with ONE + ONE blending of 1/255 into R8G8B8A8_UNORM, so every pixel holds
//     how many triangles covered it, compared with the kernel's per-pixel counts;
//   - ring canaries and fixed fields intact, the kernel's counters consistent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "check.h"
#include "clip_position.vert.h"
#include "commands.h"
#include "compute.h"
#include "count_coverage.frag.h"
#include "distribution/distributor.h"
#include "distribution/pomegranate_policy.h"
#include "geometry/geometry_stage.h"
#include "gpu_context.h"
#include "pipeline.h"
#include "quad_sink.comp.h"
#include "rasterizer.comp.h"
#include "records/quad_records.h"
#include "records/ring_records.h"
#include "records/schedule_records.h"
#include "resources.h"
#include "rings/ring_network.h"

namespace {

namespace rec = pom::records;
using namespace pom::harness;
using pom::rings::RingNetwork;

constexpr uint32_t kOutEntryWords = rec::kRasterOutputMinEntryWords;

// ---- Scenes --------------------------------------------------------------------------

// Clip-space positions, 4 floats per vertex, 3 vertices per triangle.
enum class Scene : uint8_t {
  random,   // arbitrary float positions, varied clip w
  lattice,  // vertices on the half-pixel lattice, w = 1: edges through pixel centres (top-left ties)
  mesh,     // a watertight mesh of lattice cells covering the target and beyond: shared edges
  lines,    // the random scene's vertices drawn as a line list (rectangular lines, width 1)
};

// Appends a window-space vertex as clip coordinates for a width x height viewport.
void add_vertex(std::vector<float>& out, float wx, float wy, float z, float w, uint32_t width, uint32_t height) {
  out.push_back((2.0f * wx / float(width) - 1.0f) * w);
  out.push_back((2.0f * wy / float(height) - 1.0f) * w);
  out.push_back(z * w);
  out.push_back(w);
}

// A grid of cells of random lattice sizes, each split into two triangles along a random
// diagonal, with random winding.
std::vector<float> mesh_triangles(uint32_t seed, uint32_t width, uint32_t height) {
  std::mt19937 rng(seed);
  auto cuts = [&rng](uint32_t extent) {
    std::vector<float> c{-1.5f};
    while (c.back() < float(extent) + 1.0f) c.push_back(c.back() + 0.5f * float(1 + rng() % 24));
    return c;
  };
  const std::vector<float> xs = cuts(width), ys = cuts(height);
  std::vector<float> out;
  for (size_t j = 0; j + 1 < ys.size(); ++j) {
    for (size_t i = 0; i + 1 < xs.size(); ++i) {
      const float x0 = xs[i], x1 = xs[i + 1], y0 = ys[j], y1 = ys[j + 1];
      float t[2][3][2];
      if (rng() & 1) {
        const float a[2][3][2] = {{{x0, y0}, {x1, y0}, {x1, y1}}, {{x0, y0}, {x1, y1}, {x0, y1}}};
        std::memcpy(t, a, sizeof t);
      } else {
        const float a[2][3][2] = {{{x0, y0}, {x1, y0}, {x0, y1}}, {{x1, y0}, {x1, y1}, {x0, y1}}};
        std::memcpy(t, a, sizeof t);
      }
      for (auto& tri : t) {
        const bool flip = rng() & 1;
        for (int v = 0; v < 3; ++v) {
          const int k = flip && v ? 3 - v : v;
          add_vertex(out, tri[k][0], tri[k][1], 0.5f, 1.0f, width, height);
        }
      }
    }
  }
  return out;
}

std::vector<float> random_triangles(uint32_t seed, uint32_t width, uint32_t height, uint32_t count,
                                    bool lattice) {
  std::mt19937 rng(seed);
  auto uniform = [&rng](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
  const float w_px = float(width), h_px = float(height);
  std::vector<float> out;
  for (uint32_t i = 0; i < count; ++i) {
    float wx[3], wy[3];
    const float cx = uniform(-0.1f * w_px, 1.1f * w_px);
    const float cy = uniform(-0.1f * h_px, 1.1f * h_px);
    switch (i % 5) {
      case 0: {  // sub-pixel triangle
        for (int v = 0; v < 3; ++v) {
          wx[v] = cx + uniform(-0.7f, 0.7f);
          wy[v] = cy + uniform(-0.7f, 0.7f);
        }
        break;
      }
      case 1: {  // long sliver, a fraction of a pixel thick
        const float a = uniform(0.0f, 6.2831853f), len = uniform(4.0f, 0.8f * w_px);
        const float dx = std::cos(a), dy = std::sin(a), thick = uniform(0.05f, 0.6f);
        wx[0] = cx;
        wy[0] = cy;
        wx[1] = cx + dx * len;
        wy[1] = cy + dy * len;
        wx[2] = cx + dx * len * 0.5f - dy * thick;
        wy[2] = cy + dy * len * 0.5f + dx * thick;
        break;
      }
      case 2:
      case 3: {  // small to medium
        const float size = i % 5 == 2 ? uniform(1.0f, 8.0f) : uniform(8.0f, 40.0f);
        for (int v = 0; v < 3; ++v) {
          wx[v] = cx + uniform(-size, size);
          wy[v] = cy + uniform(-size, size);
        }
        break;
      }
      default: {  // larger than a 64x64 stamp (and often than the target)
        const float size = uniform(40.0f, 1.2f * std::max(w_px, h_px));
        for (int v = 0; v < 3; ++v) {
          wx[v] = cx + uniform(-size, size);
          wy[v] = cy + uniform(-size, size);
        }
        break;
      }
    }
    for (int v = 0; v < 3; ++v) {
      const float w = lattice ? 1.0f : uniform(0.5f, 2.0f);
      const float z = uniform(0.1f, 0.9f);
      if (lattice) {
        wx[v] = std::round(2.0f * wx[v]) * 0.5f;
        wy[v] = std::round(2.0f * wy[v]) * 0.5f;
      }
      add_vertex(out, wx[v], wy[v], z, w, width, height);
    }
  }
  return out;
}

// ---- CPU geometry stage ------------------------------------------------------------------

using Record = std::vector<uint32_t>;

struct CpuPass {
  std::vector<std::vector<Record>> records;  // per rasterizer, in stream order
  uint32_t max_record_words = 0;
  uint32_t packets = 0;
};

CpuPass run_geometry(const std::vector<float>& clip, uint32_t width, uint32_t height, uint32_t rasterizers,
                     bool lines) {
  rec::VertexLayout layout;  // no varyings: stride 8 (position, point size, padding)
  const uint32_t stride = layout.stride();
  const uint32_t vertex_count = static_cast<uint32_t>(clip.size() / 4);
  std::vector<float> vertices(size_t(vertex_count) * stride, 0.0f);
  for (uint32_t v = 0; v < vertex_count; ++v) {
    std::memcpy(&vertices[size_t(v) * stride], &clip[size_t(v) * 4], 4 * sizeof(float));
    vertices[size_t(v) * stride + rec::kVertexWordPointSize] = 1.0f;
  }
  pom::geometry::DrawInput draw;
  draw.vertices = vertices.data();
  draw.vertex_count = vertex_count;
  draw.layout = layout;
  draw.topology = lines ? pom::geometry::Topology::line_list : pom::geometry::Topology::triangle_list;
  pom::geometry::RasterState state;
  state.viewport = {0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
  state.scissor_width = width;
  state.scissor_height = height;
  state.framebuffer_width = width;
  state.framebuffer_height = height;

  pom::geometry::GeometryConfig config;
  pom::distribution::Distributor d(rasterizers, std::make_unique<pom::distribution::PomegranatePolicy>(config));
  pom::geometry::GeometryStage stage(config);
  d.begin_pass();
  const uint32_t pipeline_id = 7;
  EXPECT_TRUE(d.broadcast_state(rec::kStatePipeline, &pipeline_id, 1));
  pom::geometry::Status status = stage.run_draw(draw, state, d);
  EXPECT_TRUE(status.ok()) << status.message;
  d.barrier(rec::kRecordBarrierF, rec::kBarrierActionClear, 3);
  d.end_pass();

  CpuPass pass;
  pass.records.resize(rasterizers);
  pass.packets = d.packets_in_pass();
  for (uint32_t r = 0; r < rasterizers; ++r) {
    const pom::distribution::CommandStream& s = d.stream(r);
    for (size_t at = 0; at < s.size();) {
      const uint32_t size = rec::pom_header_size(s.data()[at]);
      if (size == 0 || at + size > s.size()) {
        ADD_FAILURE() << "malformed stream " << r << " at word " << at;
        break;
      }
      pass.records[r].emplace_back(s.data() + at, s.data() + at + size);
      pass.max_record_words = std::max(pass.max_record_words, size);
      at += size;
    }
  }
  return pass;
}

// ---- Brute-force reference -------------------------------------------------------------

bool inside_packet(const Record& p, int32_t x, int32_t y) {
  for (uint32_t k = 0; k < rec::kPrimPlaneCount; ++k) {
    const uint32_t* plane = p.data() + rec::kPrimWordPlanes + k * rec::kPlaneWords;
    const int64_t c = int64_t(uint64_t(plane[0]) | (uint64_t(plane[1]) << 32));
    const int64_t dcdx = int32_t(plane[2]), dcdy = int32_t(plane[3]);
    if (!(c - dcdx * x + dcdy * y > 0)) return false;
  }
  return true;
}

bool in_box(const Record& p, uint32_t x, uint32_t y) {
  return x >= rec::pom_unpack_x(p[rec::kPrimWordBoxMin]) && x <= rec::pom_unpack_x(p[rec::kPrimWordBoxMax]) &&
         y >= rec::pom_unpack_y(p[rec::kPrimWordBoxMin]) && y <= rec::pom_unpack_y(p[rec::kPrimWordBoxMax]);
}

struct Expected {
  std::vector<std::vector<uint32_t>> words;  // per rasterizer: the output records, concatenated
  std::vector<uint32_t> quads, fragments, forwarded, dropped, primitives;
};

// The quads of a box in the kernel's order: tiles of 8x8 quads (16x16 pixels) in
// row-major order, each tile row by row.
std::vector<std::pair<int32_t, int32_t>> quads_in_kernel_order(int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
  constexpr int32_t kTilePixels = 16;
  std::vector<std::pair<int32_t, int32_t>> quads;
  for (int32_t ty = y0 & ~1; ty <= y1; ty += kTilePixels)
    for (int32_t tx = x0 & ~1; tx <= x1; tx += kTilePixels)
      for (int32_t qy = ty; qy < ty + kTilePixels && qy <= y1; qy += 2)
        for (int32_t qx = tx; qx < tx + kTilePixels && qx <= x1; qx += 2) quads.emplace_back(qx, qy);
  return quads;
}

Expected brute_force(const CpuPass& pass, uint32_t width, uint32_t height) {
  const size_t n = pass.records.size();
  Expected e;
  e.words.resize(n);
  e.quads.assign(n, 0);
  e.fragments.assign(n, 0);
  e.forwarded.assign(n, 0);
  e.dropped.assign(n, 0);
  e.primitives.assign(n, 0);
  for (size_t r = 0; r < n; ++r) {
    for (const Record& rec_words : pass.records[r]) {
      const uint32_t type = rec::pom_header_type(rec_words[0]);
      if (type != rec::kRecordPrimitive) {
        if (rec_words.size() <= kOutEntryWords) {
          e.words[r].insert(e.words[r].end(), rec_words.begin(), rec_words.end());
          ++e.forwarded[r];
        } else {
          ++e.dropped[r];
        }
        continue;
      }
      ++e.primitives[r];
      const int32_t x0 = int32_t(rec::pom_unpack_x(rec_words[rec::kPrimWordBoxMin]));
      const int32_t y0 = int32_t(rec::pom_unpack_y(rec_words[rec::kPrimWordBoxMin]));
      const int32_t x1 = std::min(int32_t(rec::pom_unpack_x(rec_words[rec::kPrimWordBoxMax])), int32_t(width) - 1);
      const int32_t y1 = std::min(int32_t(rec::pom_unpack_y(rec_words[rec::kPrimWordBoxMax])), int32_t(height) - 1);
      const bool front = (rec::pom_header_flags(rec_words[0]) & rec::kPrimFlagFrontFacing) != 0;
      for (const auto& [qx, qy] : quads_in_kernel_order(x0, y0, x1, y1)) {
        uint32_t mask = 0;
        for (uint32_t p = 0; p < 4; ++p) {
          const int32_t x = qx + int32_t(p & 1), y = qy + int32_t(p >> 1);
          if (x < x0 || x > x1 || y < y0 || y > y1) continue;
          if (inside_packet(rec_words, x, y)) mask |= 1u << p;
        }
        if (!mask) continue;
        const uint32_t quad[rec::kQuadWords] = {rec::pom_quad_header(mask, front), rec_words[rec::kPrimWordSequence],
                                                rec::pom_pack_xy(uint32_t(qx), uint32_t(qy)),
                                                rec_words[rec::kPrimWordPrimitiveId]};
        e.words[r].insert(e.words[r].end(), quad, quad + rec::kQuadWords);
        ++e.quads[r];
        e.fragments[r] += static_cast<uint32_t>(__builtin_popcount(mask));
      }
    }
  }
  return e;
}

// Per-pixel coverage counts of a concatenation of output records.
void add_coverage(const std::vector<uint32_t>& words, uint32_t width, uint32_t height, std::vector<uint32_t>* counts) {
  for (size_t at = 0; at < words.size();) {
    const uint32_t size = std::max(1u, rec::pom_header_size(words[at]));
    if (rec::pom_header_type(words[at]) == rec::kRecordQuad && at + rec::kQuadWords <= words.size()) {
      const uint32_t mask = rec::pom_quad_coverage(words[at]);
      const uint32_t qx = rec::pom_unpack_x(words[at + rec::kQuadWordPosition]);
      const uint32_t qy = rec::pom_unpack_y(words[at + rec::kQuadWordPosition]);
      for (uint32_t p = 0; p < 4; ++p) {
        const uint32_t x = qx + (p & 1), y = qy + (p >> 1);
        if (!(mask & (1u << p))) continue;
        if (x >= width || y >= height) {
          ADD_FAILURE() << "quad pixel (" << x << ", " << y << ") outside the framebuffer";
          continue;
        }
        ++(*counts)[size_t(y) * width + x];
      }
    }
    at += size;
  }
}

std::string describe_record(const uint32_t* w, size_t available) {
  std::ostringstream s;
  const uint32_t size = std::min<size_t>(rec::pom_header_size(w[0]), available);
  s << "type " << rec::pom_header_type(w[0]) << " [";
  for (uint32_t k = 0; k < size; ++k) s << (k ? " " : "") << "0x" << std::hex << w[k] << std::dec;
  return s.str() + "]";
}

// ---- GPU ---------------------------------------------------------------------------------

struct PumpResult {
  std::vector<std::vector<uint32_t>> logs;  // per rasterizer
  std::vector<bool> log_overflow;
  std::vector<uint32_t> cursors;            // kRasterCursorWords per rasterizer
  std::vector<std::string> in_canaries, out_canaries;
  uint32_t rounds = 0;
  bool drained = false;
};

// Pushes the streams into the primitive rings from the CPU and pumps rounds of
// (rasterizer, consumer) until everything is drained.
PumpResult pump(GpuContext& ctx, const CpuPass& pass, const Expected& expected, uint32_t width, uint32_t height,
                uint32_t in_fifo, uint32_t out_fifo) {
  const uint32_t n = static_cast<uint32_t>(pass.records.size());
  RingNetwork in_net, out_net;
  std::string error;
  EXPECT_TRUE(RingNetwork::create({1, n, in_fifo, pass.max_record_words}, &in_net, &error)) << error;
  EXPECT_TRUE(RingNetwork::create({1, n, out_fifo, kOutEntryWords}, &out_net, &error)) << error;

  size_t longest = 0;
  for (const auto& w : expected.words) longest = std::max(longest, w.size());
  const uint32_t log_stride = static_cast<uint32_t>(longest + 2 + 64);  // room to notice extra records

  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  Buffer in_rings = create_buffer(ctx, sizeof(uint32_t) * in_net.total_words(), usage);
  Buffer out_rings = create_buffer(ctx, sizeof(uint32_t) * out_net.total_words(), usage);
  Buffer cursors = create_buffer(ctx, sizeof(uint32_t) * n * rec::kRasterCursorWords, usage);
  Buffer log = create_buffer(ctx, sizeof(uint32_t) * n * log_stride, usage);
  // The machine's schedule (records/schedule_records.h): the kernel reports its progress
  // there; this test dispatches it directly.
  Buffer schedule = create_buffer(ctx, sizeof(uint32_t) * rec::kScheduleWords, usage);
  auto* in_words = static_cast<uint32_t*>(in_rings.mapped);
  auto* out_words = static_cast<uint32_t*>(out_rings.mapped);
  in_net.initialize(in_words);
  out_net.initialize(out_words);

  auto binding = [](uint32_t b) {
    return VkDescriptorSetLayoutBinding{b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  };
  // Bindings 4-8 are the texture gather's, which batch_quads = 0 leaves alone: this test
  // drains the output rings itself.
  Buffer no_gather = create_buffer(ctx, 64, usage);
  VkDescriptorSetLayout raster_set_layout = create_set_layout(
      ctx, {binding(0), binding(1), binding(2), binding(3), binding(4), binding(5), binding(6), binding(7), binding(8)});
  VkDescriptorSetLayout sink_set_layout = create_set_layout(ctx, {binding(0), binding(1)});
  VkPipelineLayout raster_layout =
      create_pipeline_layout(ctx, {raster_set_layout}, {{VK_SHADER_STAGE_COMPUTE_BIT, 0, 11 * sizeof(uint32_t)}});
  VkPipelineLayout sink_layout =
      create_pipeline_layout(ctx, {sink_set_layout}, {{VK_SHADER_STAGE_COMPUTE_BIT, 0, 3 * sizeof(uint32_t)}});
  VkPipeline raster = create_compute_pipeline(ctx, raster_layout, create_shader(ctx, rasterizer_comp_spv));
  VkPipeline sink = create_compute_pipeline(ctx, sink_layout, create_shader(ctx, quad_sink_comp_spv));
  VkDescriptorPool pool = create_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 11}}, 2);
  VkDescriptorSet raster_set = allocate_descriptor_set(ctx, pool, raster_set_layout);
  VkDescriptorSet sink_set = allocate_descriptor_set(ctx, pool, sink_set_layout);
  const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  write_buffer_descriptor(ctx, raster_set, 0, storage, in_rings.buffer, 0, VK_WHOLE_SIZE);
  write_buffer_descriptor(ctx, raster_set, 1, storage, out_rings.buffer, 0, VK_WHOLE_SIZE);
  write_buffer_descriptor(ctx, raster_set, 2, storage, cursors.buffer, 0, VK_WHOLE_SIZE);
  write_buffer_descriptor(ctx, raster_set, 3, storage, schedule.buffer, 0, VK_WHOLE_SIZE);
  for (uint32_t b = 4; b < 9; ++b) write_buffer_descriptor(ctx, raster_set, b, storage, no_gather.buffer, 0, VK_WHOLE_SIZE);
  write_buffer_descriptor(ctx, sink_set, 0, storage, out_rings.buffer, 0, VK_WHOLE_SIZE);
  write_buffer_descriptor(ctx, sink_set, 1, storage, log.buffer, 0, VK_WHOLE_SIZE);

  // No quad pairs, no gather.
  const uint32_t raster_params[11] = {n,     1,  in_net.ring_words(), out_net.ring_words(), width, height, 0u, 0u,
                                      0u,    0u, 0u};
  const uint32_t sink_params[3] = {n, out_net.ring_words(), log_stride};
  constexpr uint32_t kRoundsPerSubmit = 16;
  VkCommandBuffer cmd = allocate_command_buffer(ctx);

  PumpResult result;
  std::vector<size_t> next(n, 0);
  // Every submit moves at least one record or quad (the CPU refills the input rings only
  // between submits), so this bounds a correct run.
  size_t work = 0;
  for (uint32_t r = 0; r < n; ++r) work += pass.records[r].size() + expected.quads[r];
  const uint32_t max_submits = static_cast<uint32_t>(work + 16);
  for (uint32_t submit = 0; submit < max_submits; ++submit) {
    bool all_pushed = true;
    for (uint32_t r = 0; r < n; ++r) {
      while (next[r] < pass.records[r].size()) {
        const Record& rw = pass.records[r][next[r]];
        if (!in_net.push_record(in_words, 0, r, rw.data(), static_cast<uint32_t>(rw.size()))) break;  // full: next time
        ++next[r];
      }
      all_pushed = all_pushed && next[r] == pass.records[r].size();
    }
    bool idle = all_pushed;
    for (uint32_t r = 0; r < n && idle; ++r)
      idle = in_net.occupancy(in_words, 0, r) == 0 && out_net.occupancy(out_words, 0, r) == 0;
    if (idle) {
      result.drained = true;
      break;
    }
    begin_command_buffer(cmd);
    const VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT,
                                  VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};
    for (uint32_t round = 0; round < kRoundsPerSubmit; ++round) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, raster);
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, raster_layout, 0, 1, &raster_set, 0, nullptr);
      vkCmdPushConstants(cmd, raster_layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(raster_params), raster_params);
      vkCmdDispatch(cmd, n, 1, 1);
      vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1,
                           &barrier, 0, nullptr, 0, nullptr);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, sink);
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, sink_layout, 0, 1, &sink_set, 0, nullptr);
      vkCmdPushConstants(cmd, sink_layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(sink_params), sink_params);
      vkCmdDispatch(cmd, (n + 15) / 16, 1, 1);
      vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1,
                           &barrier, 0, nullptr, 0, nullptr);
    }
    // The CPU reads the rings and pushes more after the fence.
    const VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT,
                                  VK_ACCESS_HOST_READ_BIT | VK_ACCESS_HOST_WRITE_BIT};
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0,
                         nullptr, 0, nullptr);
    end_command_buffer(cmd);
    submit_and_wait(ctx, cmd);
    result.rounds += kRoundsPerSubmit;
  }

  const auto* log_words = static_cast<const uint32_t*>(log.mapped);
  for (uint32_t r = 0; r < n; ++r) {
    const uint32_t* base = log_words + size_t(r) * log_stride;
    result.logs.emplace_back(base + 2, base + 2 + std::min(base[0], log_stride - 2));
    result.log_overflow.push_back(base[1] != 0);
  }
  const auto* cursor_words = static_cast<const uint32_t*>(cursors.mapped);
  result.cursors.assign(cursor_words, cursor_words + n * rec::kRasterCursorWords);
  result.in_canaries = in_net.check(in_words);
  result.out_canaries = out_net.check(out_words);
  return result;
}

// Native lavapipe: per-pixel coverage counts of the same triangles.
std::vector<uint32_t> native_coverage(GpuContext& ctx, const std::vector<float>& clip, uint32_t width,
                                      uint32_t height, bool lines) {
  Image target = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height);
  AttachmentDesc color;
  color.format = VK_FORMAT_R8G8B8A8_UNORM;
  VkRenderPass render_pass = RenderPassBuilder().color(color).build(ctx);
  VkFramebuffer framebuffer = create_framebuffer(ctx, render_pass, {target.view}, width, height);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipelineColorBlendAttachmentState add = opaque_blend();
  add.blendEnable = VK_TRUE;
  add.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
  add.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
  add.colorBlendOp = VK_BLEND_OP_ADD;
  add.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
  add.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
  add.alphaBlendOp = VK_BLEND_OP_ADD;
  VkPipeline pipeline = PipelineBuilder(layout, create_shader(ctx, clip_position_vert_spv),
                                        create_shader(ctx, count_coverage_frag_spv))
                            .vertex_binding(0, 4 * sizeof(float))
                            .vertex_attribute(0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0)
                            .blend(add)
                            .topology(lines ? VK_PRIMITIVE_TOPOLOGY_LINE_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST)
                            .viewport(width, height)
                            .render_pass(render_pass)
                            .build(ctx);
  Buffer vertices = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, clip);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    VkClearValue clear{};
    VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    info.renderPass = render_pass;
    info.framebuffer = framebuffer;
    info.renderArea = {{0, 0}, {width, height}};
    info.clearValueCount = 1;
    info.pClearValues = &clear;
    vkCmdBeginRenderPass(cmd, &info, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices.buffer, &offset);
    vkCmdDraw(cmd, static_cast<uint32_t>(clip.size() / 4), 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  ColorImage image = read_color(ctx, target, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  std::vector<uint32_t> counts(size_t(width) * height);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) counts[size_t(y) * width + x] = image.pixel(x, y)[0];
  return counts;
}

// ---- The test ------------------------------------------------------------------------------

struct RasterCase {
  Scene scene;
  uint32_t rasterizers;
  uint32_t width, height;
  uint32_t triangles;
  uint32_t seed;
  uint32_t in_fifo;   // primitive ring entries per rasterizer
  uint32_t out_fifo;  // output ring entries per rasterizer
  bool validation = false;  // VK_LAYER_KHRONOS_validation on the context: no errors allowed
};

class Rasterizer : public ::testing::TestWithParam<RasterCase> {};

TEST_P(Rasterizer, MatchesBruteForceAndNativeLavapipe) {
  const RasterCase rc = GetParam();
  const std::vector<float> clip = rc.scene == Scene::mesh
                                      ? mesh_triangles(rc.seed, rc.width, rc.height)
                                      : random_triangles(rc.seed, rc.width, rc.height, rc.triangles,
                                                         rc.scene == Scene::lattice);
  const uint32_t triangles = static_cast<uint32_t>(clip.size() / (rc.scene == Scene::lines ? 8 : 12));
  const bool lines = rc.scene == Scene::lines;
  const CpuPass pass = run_geometry(clip, rc.width, rc.height, rc.rasterizers, lines);
  ASSERT_GT(pass.packets, triangles / 2) << "the scene should draw most of its triangles";
  const Expected expected = brute_force(pass, rc.width, rc.height);
  std::vector<uint32_t> reference(size_t(rc.width) * rc.height, 0);
  for (const auto& words : expected.words) add_coverage(words, rc.width, rc.height, &reference);
  ASSERT_LE(*std::max_element(reference.begin(), reference.end()), 255u)
      << "coverage counts must fit the 8-bit native target";

  ContextOptions options;
  options.validation = rc.validation;
  GpuContext ctx(options);
  const PumpResult got = pump(ctx, pass, expected, rc.width, rc.height, rc.in_fifo, rc.out_fifo);
  ASSERT_TRUE(got.drained) << "rings not drained after " << got.rounds << " rounds";
  EXPECT_EQ(got.in_canaries, std::vector<std::string>{});
  EXPECT_EQ(got.out_canaries, std::vector<std::string>{});

  // (a) Each rasterizer's output, record by record, against the brute force.
  for (uint32_t r = 0; r < rc.rasterizers; ++r) {
    EXPECT_FALSE(got.log_overflow[r]) << "rasterizer " << r << " wrote more than expected";
    const std::vector<uint32_t>& want = expected.words[r];
    const std::vector<uint32_t>& have = got.logs[r];
    const auto mismatch = std::mismatch(want.begin(), want.end(), have.begin(), have.end());
    if (mismatch.first != want.end() || mismatch.second != have.end()) {
      const size_t at = size_t(mismatch.first - want.begin());
      // Report from the start of the record holding the first difference.
      size_t record = 0;
      for (size_t k = 0; k < want.size() && k <= at;) {
        record = k;
        k += std::max(1u, rec::pom_header_size(want[k]));
      }
      ADD_FAILURE() << "rasterizer " << r << ": output differs at word " << at << " (expected " << want.size()
                    << " words, got " << have.size() << ")\n  expected "
                    << (record < want.size() ? describe_record(&want[record], want.size() - record) : "end")
                    << "\n  got      "
                    << (record < have.size() ? describe_record(&have[record], have.size() - record) : "end");
    }
    const uint32_t* c = &got.cursors[r * rec::kRasterCursorWords];
    EXPECT_EQ(c[rec::kCursorWordQuad], 0u) << "rasterizer " << r << " stopped mid-primitive";
    EXPECT_EQ(c[rec::kCursorWordPrimitives], expected.primitives[r]) << "rasterizer " << r;
    EXPECT_EQ(c[rec::kCursorWordQuads], expected.quads[r]) << "rasterizer " << r;
    EXPECT_EQ(c[rec::kCursorWordFragments], expected.fragments[r]) << "rasterizer " << r;
    EXPECT_EQ(c[rec::kCursorWordForwarded], expected.forwarded[r]) << "rasterizer " << r;
    EXPECT_EQ(c[rec::kCursorWordDropped], expected.dropped[r]) << "rasterizer " << r;
  }

  // (b) Covered pixels against native lavapipe.
  std::vector<uint32_t> ours(size_t(rc.width) * rc.height, 0);
  for (const auto& words : got.logs) add_coverage(words, rc.width, rc.height, &ours);
  const std::vector<uint32_t> native = native_coverage(ctx, clip, rc.width, rc.height, lines);
  uint32_t differing = 0, covered = 0;
  std::ostringstream report;
  for (uint32_t y = 0; y < rc.height; ++y) {
    for (uint32_t x = 0; x < rc.width; ++x) {
      const size_t i = size_t(y) * rc.width + x;
      covered += native[i] != 0;
      if (ours[i] == native[i]) continue;
      if (++differing <= 8) {
        report << "\n  pixel (" << x << ", " << y << "): native " << native[i] << " primitives, kernel " << ours[i]
               << "; packets covering it:";
        for (const auto& records : pass.records)
          for (const Record& p : records)
            if (rec::pom_header_type(p[0]) == rec::kRecordPrimitive && in_box(p, x, y) &&
                inside_packet(p, int32_t(x), int32_t(y)))
              report << " #" << p[rec::kPrimWordSequence] << " (prim " << p[rec::kPrimWordPrimitiveId] << ")";
      }
    }
  }
  EXPECT_EQ(differing, 0u) << "pixels whose coverage count differs from native lavapipe:" << report.str();
  EXPECT_GT(covered, rc.width * rc.height / (lines ? 16 : 4)) << "the scene should cover a good part of the target";
 if (rc.validation) {
    ctx.shutdown();
    EXPECT_EQ(ctx.validation_log().error_count, 0u) << ctx.validation_log().joined();
  }
  std::cout << "[ raster   ] " << pass.packets << " packets, " << covered << " covered pixels, " << got.rounds
            << " rounds\n";
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, Rasterizer,
    ::testing::Values(
        // Default-sized rings.
        RasterCase{Scene::random, 1, 67, 45, 120, 11, 64, 256}, RasterCase{Scene::random, 2, 67, 45, 120, 11, 64, 256},
        RasterCase{Scene::random, 4, 67, 45, 120, 11, 64, 256}, RasterCase{Scene::random, 16, 67, 45, 120, 11, 64, 256},
        RasterCase{Scene::random, 1, 129, 97, 160, 23, 64, 256},
        RasterCase{Scene::random, 2, 129, 97, 160, 23, 64, 256},
        RasterCase{Scene::random, 4, 129, 97, 160, 23, 64, 256},
        RasterCase{Scene::random, 16, 129, 97, 160, 23, 64, 256},
        RasterCase{Scene::lattice, 1, 67, 45, 150, 31, 64, 256}, RasterCase{Scene::lattice, 4, 67, 45, 150, 31, 64, 256},
        RasterCase{Scene::lattice, 2, 129, 97, 150, 37, 64, 256},
        RasterCase{Scene::lattice, 16, 129, 97, 150, 37, 64, 256},
        RasterCase{Scene::mesh, 1, 67, 45, 0, 41, 64, 256}, RasterCase{Scene::mesh, 4, 67, 45, 0, 41, 64, 256},
        RasterCase{Scene::mesh, 16, 129, 97, 0, 43, 64, 256},
        // Tiny rings: back-pressure on both sides, resuming mid-primitive.
        RasterCase{Scene::random, 1, 67, 45, 40, 5, 1, 1}, RasterCase{Scene::random, 2, 67, 45, 40, 5, 1, 2},
        RasterCase{Scene::random, 4, 67, 45, 40, 5, 2, 3}, RasterCase{Scene::random, 16, 67, 45, 40, 5, 1, 1},
        RasterCase{Scene::random, 4, 129, 97, 30, 7, 1, 4}, RasterCase{Scene::lattice, 2, 67, 45, 40, 53, 1, 1},
        RasterCase{Scene::mesh, 16, 67, 45, 0, 59, 1, 2},
        // Lines (the packets carry them with the same four-plane setup).
        RasterCase{Scene::lines, 1, 67, 45, 120, 61, 64, 256}, RasterCase{Scene::lines, 4, 129, 97, 160, 67, 2, 3},
        // Our own Vulkan usage (rings, kernel, consumer, native draw) under validation.
        RasterCase{Scene::random, 4, 67, 45, 40, 5, 2, 3, true}),
    [](const ::testing::TestParamInfo<RasterCase>& param_info) {
      const RasterCase& c = param_info.param;
      const char* scene = c.scene == Scene::random    ? "random"
                          : c.scene == Scene::lattice ? "lattice"
                          : c.scene == Scene::mesh    ? "mesh"
                                                      : "lines";
      return std::string(scene) + "_n" + std::to_string(c.rasterizers) + "_" + std::to_string(c.width) + "x" + std::to_string(c.height) +
             "_s" + std::to_string(c.seed) + "_in" + std::to_string(c.in_fifo) + "_out" + std::to_string(c.out_fifo) +
             (c.validation ? "_validation" : "");
    });

}  // namespace
