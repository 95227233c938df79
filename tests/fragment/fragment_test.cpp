// The fragment side of the Pomegranate pipeline end to end (issue 5 items 4-6, first
// slice): random overlapping triangles (fixed seeds; sub-pixel, slivers, small, large,
// some at shared constant depths for ties, some crossing the framebuffer edge so they are
// clipped) go through the CPU geometry stage and distribution processor into the
// primitive rings, then rounds of rasterizer.comp -> quad_router.comp (depth from the z
// plane, flat colour per primitive, routed to the owning fragment processor) ->
// fragment_processor.comp (NextR-ordered merge: depth test / write, optional blending)
// are pumped until everything is drained, and display.comp writes the fragment
// processors' memory into image-shaped buffers. Checked:
//   - colour and depth identical (bit for bit) to native lavapipe drawing the same
//     triangles in one draw with the same depth / blend state (flat varying colour,
//     D32_SFLOAT depth cleared to a fixed value, colour cleared to a fixed value);
//   - ring canaries of all three networks intact; the kernels' counters consistent (every
//     quad routed and merged once, every fragment processor followed every NextR and
//     completed every barrier, no ordering errors).
// Ring capacities go down to one entry per ring (back-pressure, stalled broadcasts,
// fragment processors waiting for the rasterizer NextR names).
// The pump here predates runtime/machine's FragmentMachine, which pumps the same kernels
// with the real texture stage (texture_stage_test.cpp). It is kept as the test of
// quad_router.comp: the machine's round has no hook for another texture stage, and adding
// one would expose its rings to outside kernels for a stand-in only this test uses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "check.h"
#include "commands.h"
#include "compute.h"
#include "display.comp.h"
#include "distribution/distributor.h"
#include "distribution/pomegranate_policy.h"
#include "flat_color.frag.h"
#include "flat_color.vert.h"
#include "fragment_processor.comp.h"
#include "machine/fragment_state.h"
#include "geometry/geometry_stage.h"
#include "gpu_context.h"
#include "pipeline.h"
#include "quad_router.comp.h"
#include "rasterizer.comp.h"
#include "records/fragment_records.h"
#include "records/texture_records.h"
#include "records/quad_records.h"
#include "records/ring_records.h"
#include "records/schedule_records.h"
#include "resources.h"
#include "random_triangles.h"
#include "rings/ring_network.h"

namespace {

// Float bits, for kernels' push constants.
uint32_t float_bits(float f) {
  uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}

namespace rec = pom::records;
using namespace pom::harness;
using pom::rings::RingNetwork;
using pom::fragment_test::random_scene;
using pom::fragment_test::SceneData;

// Clear values: colours that convert to UNORM8 without a rounding question (x * 255 far
// from .5), depth in the middle so every compare op keeps and rejects fragments.
constexpr float kClearColor[4] = {0.2f, 0.4f, 0.6f, 0.8f};
constexpr uint32_t kClearColorPacked = 51u | (102u << 8) | (153u << 16) | (204u << 24);
constexpr float kClearDepth = 0.5f;

// ---- CPU geometry stage ------------------------------------------------------------------

using Record = std::vector<uint32_t>;

struct CpuPass {
  std::vector<std::vector<Record>> records;  // per rasterizer, in stream order
  std::vector<uint32_t> packet_table;        // offsets (packets_in_pass words), then packets
  uint32_t packets = 0;
  uint32_t max_record_words = 0;
  uint32_t first_rasterizer = 0;
  uint32_t next_r = 0;    // NextR records over all streams
  uint32_t barriers = 0;  // barriers (each in every stream)
  uint32_t states = 0;    // state broadcasts (each in every stream)
};

// Two draws (the scene split in half, as one native draw), each preceded by our colour
// base state command, with a BarrierR between them; end_pass() adds BarrierF(EndOfPass).
CpuPass run_geometry(const SceneData& scene, uint32_t width, uint32_t height, uint32_t rasterizers) {
  rec::VertexLayout layout;  // no varyings: the colour comes from the colour table
  const uint32_t stride = layout.stride();
  const uint32_t vertex_count = static_cast<uint32_t>(scene.clip.size() / 4);
  std::vector<float> vertices(size_t(vertex_count) * stride, 0.0f);
  for (uint32_t v = 0; v < vertex_count; ++v) {
    std::memcpy(&vertices[size_t(v) * stride], &scene.clip[size_t(v) * 4], 4 * sizeof(float));
    vertices[size_t(v) * stride + rec::kVertexWordPointSize] = 1.0f;
  }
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
  const uint32_t triangles = vertex_count / 3;
  const uint32_t split = triangles / 2;
  CpuPass pass;
  for (uint32_t half = 0; half < 2; ++half) {
    const uint32_t first = half ? split : 0, last = half ? triangles : split;
    if (half) {
      d.barrier(rec::kRecordBarrierR, rec::kBarrierActionNone);
      ++pass.barriers;
    }
    EXPECT_TRUE(d.broadcast_state(rec::kStateColorBase, &first, 1));
    ++pass.states;
    pom::geometry::DrawInput draw;
    draw.vertices = vertices.data() + size_t(first) * 3 * stride;
    draw.vertex_count = (last - first) * 3;
    draw.layout = layout;
    draw.topology = pom::geometry::Topology::triangle_list;
    const pom::geometry::Status status = stage.run_draw(draw, state, d);
    EXPECT_TRUE(status.ok()) << status.message;
  }
  d.end_pass();
  ++pass.barriers;

  pass.records.resize(rasterizers);
  pass.packets = d.packets_in_pass();
  pass.first_rasterizer = d.first_rasterizer();
  pass.packet_table.assign(pass.packets, 0u);
  for (uint32_t r = 0; r < rasterizers; ++r) {
    const pom::distribution::CommandStream& s = d.stream(r);
    for (size_t at = 0; at < s.size();) {
      const uint32_t size = rec::pom_header_size(s.data()[at]);
      if (size == 0 || at + size > s.size()) {
        ADD_FAILURE() << "malformed stream " << r << " at word " << at;
        break;
      }
      const uint32_t* w = s.data() + at;
      pass.records[r].emplace_back(w, w + size);
      pass.max_record_words = std::max(pass.max_record_words, size);
      const uint32_t type = rec::pom_header_type(w[0]);
      if (type == rec::kRecordNextR) ++pass.next_r;
      if (type == rec::kRecordPrimitive) {
        const uint32_t sequence = w[rec::kPrimWordSequence];
        if (sequence < pass.packets) {
          pass.packet_table[sequence] = static_cast<uint32_t>(pass.packet_table.size());
          pass.packet_table.insert(pass.packet_table.end(), w, w + size);
        } else {
          ADD_FAILURE() << "packet sequence " << sequence << " beyond " << pass.packets;
        }
      }
      at += size;
    }
  }
  return pass;
}

// ---- GPU pipeline ---------------------------------------------------------------------------

using pom::machine::FragmentState;

struct PumpResult {
  std::vector<uint32_t> color, depth;  // width * height, displayed
  std::vector<uint32_t> raster_cursors, router_cursors, fragment_cursors;
  std::vector<std::string> canaries;
  uint32_t rounds = 0;
  bool drained = false;
  bool stuck = false;  // a whole submit moved nothing
};

PumpResult pump(GpuContext& ctx, const CpuPass& pass, const SceneData& scene, uint32_t width, uint32_t height,
                uint32_t prim_fifo, uint32_t raster_fifo, uint32_t frag_fifo, const FragmentState& fs) {
  const uint32_t n = static_cast<uint32_t>(pass.records.size());
  RingNetwork prim_net, raster_net, frag_net;
  std::string error;
  EXPECT_TRUE(RingNetwork::create({1, n, prim_fifo, pass.max_record_words}, &prim_net, &error)) << error;
  EXPECT_TRUE(RingNetwork::create({1, n, raster_fifo, rec::kRasterOutputMinEntryWords}, &raster_net, &error)) << error;
  EXPECT_TRUE(RingNetwork::create({n, n, frag_fifo, rec::kFragmentInputEntryWords}, &frag_net, &error)) << error;

  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  const uint32_t pixels = width * height;
  const uint32_t memory_words = n * rec::pom_fragment_slots(width, height, n) * rec::kFragmentQuadWords;
  Buffer prim_rings = create_buffer(ctx, 4ull * prim_net.total_words(), usage);
  Buffer raster_rings = create_buffer(ctx, 4ull * raster_net.total_words(), usage);
  Buffer frag_rings = create_buffer(ctx, 4ull * frag_net.total_words(), usage);
  Buffer raster_cursors = create_buffer(ctx, 4ull * n * rec::kRasterCursorWords, usage);
  Buffer router_cursors = create_buffer(ctx, 4ull * n * rec::kRouterCursorWords, usage);
  Buffer fragment_cursors = create_buffer(ctx, 4ull * n * rec::kFragmentCursorWords, usage);
  std::vector<uint32_t> table = pass.packet_table;
  if (table.empty()) table.push_back(0);  // a buffer may not be empty
  Buffer packets = create_buffer_from(ctx, usage, table);
  Buffer colors = create_buffer_from(ctx, usage, scene.colors);
  Buffer memory = create_buffer(ctx, 4ull * memory_words, usage);
  // The machine's schedule (records/schedule_records.h): the kernels report their progress
  // there; this test dispatches them directly, every round in full.
  Buffer schedule = create_buffer(ctx, 4ull * rec::kScheduleWords, usage);
  // The image regions display.comp moves: colour words at 0, depth words after them.
  Buffer images = create_buffer(ctx, 8ull * pixels, usage);
  pom::machine::FramebufferLayout layout;
  std::string layout_error;
  EXPECT_TRUE(pom::machine::framebuffer_layout(pom::machine::FramebufferFormats{}, &layout, &layout_error));
  const std::vector<uint32_t> state_words = pom::machine::encode_fragment_state(fs, layout);
  // The kernel's uniform block is the whole state buffer, one state at kFsWordStates (no
  // sRGB table here: its valid word stays 0).
  std::vector<uint32_t> state_block(4 * rec::kFsStateBufferVec4s, 0u);
  std::copy(state_words.begin(), state_words.end(), state_block.begin() + rec::kFsWordStates);
  Buffer state = create_buffer_from(ctx, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, state_block);
  const pom::machine::FragmentSpecialization spec = pom::machine::fragment_specialization(state_words, 0);
  auto* prim_words = static_cast<uint32_t*>(prim_rings.mapped);
  auto* raster_words = static_cast<uint32_t*>(raster_rings.mapped);
  auto* frag_words = static_cast<uint32_t*>(frag_rings.mapped);
  auto* fragment_cursor_words = static_cast<uint32_t*>(fragment_cursors.mapped);
  prim_net.initialize(prim_words);
  raster_net.initialize(raster_words);
  frag_net.initialize(frag_words);
  for (uint32_t f = 0; f < n; ++f)
    fragment_cursor_words[f * rec::kFragmentCursorWords + rec::kFragWordListen] = pass.first_rasterizer;
  // The clear: image-shaped buffers holding the clear values, loaded by the display kernel.
  auto* color_words = static_cast<uint32_t*>(images.mapped);
  uint32_t* depth_words = color_words + pixels;
  uint32_t clear_depth_bits;
  std::memcpy(&clear_depth_bits, &kClearDepth, 4);
  std::fill(color_words, color_words + pixels, kClearColorPacked);
  std::fill(depth_words, depth_words + pixels, clear_depth_bits);

  VkDescriptorPool pool = create_descriptor_pool(
      ctx, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 40}, {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 4}}, 8);
  // No quad pairs, no gather (bindings 4-8 unused): quad_router drains the raster rings.
  const Buffer no_gather = create_buffer(ctx, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  const StorageKernel raster = create_storage_kernel(
      ctx, pool, rasterizer_comp_spv,
      {prim_rings.buffer, raster_rings.buffer, raster_cursors.buffer, schedule.buffer, no_gather.buffer,
       no_gather.buffer, no_gather.buffer, no_gather.buffer, no_gather.buffer},
      {n, 1, prim_net.ring_words(), raster_net.ring_words(), width, height, 0u, 0u, 0u, 0u, 0u});
  const StorageKernel router = create_storage_kernel(
      ctx, pool, quad_router_comp_spv,
      {raster_rings.buffer, frag_rings.buffer, router_cursors.buffer, packets.buffer, colors.buffer},
      {n, raster_net.ring_words(), frag_net.ring_words(), pass.packets, uint32_t(scene.colors.size() / 4)});
  // The fragment processors' other outputs: the shader dispatch they reset (no shader
  // here) and their counts per source.
  const Buffer fragment_dispatch = create_buffer(ctx, 4ull * rec::kDispatchWords, usage);
  const Buffer fragment_sources = create_buffer(ctx, 4ull * n * n * rec::kFragmentSourceWords, usage);
  const StorageKernel fragment = create_storage_kernel(ctx, pool, fragment_processor_comp_spv,
                                      {frag_rings.buffer, memory.buffer, fragment_cursors.buffer, state.buffer,
                                       schedule.buffer, fragment_dispatch.buffer, fragment_sources.buffer},
                                      {n, frag_net.ring_words(), width, height, 1u, float_bits(1.0f / float(n))},
                                      {spec.begin(), spec.end()},
                                      1u << rec::kFsStateBinding);
  // The display moves each region in a dispatch of its own, with a pipeline specialized
  // for the direction and the texel size (display.comp): the table of
  // records/fragment_records.h, colour words at 0 and depth words after them.
  std::vector<uint32_t> region_table(4 * rec::kDisplayRegionVec4s * rec::kDisplayMaxRegions, 0u);
  const uint32_t region_words[2][5] = {{rec::kFragmentWordColor, 0u, 4u, 0xffffffffu, pixels},
                                       {rec::kFragmentWordDepth, pixels, 4u, 0xffffffffu, pixels}};
  for (uint32_t i = 0; i < 2; ++i)
    std::copy(region_words[i], region_words[i] + 5, region_table.begin() + 4 * rec::kDisplayRegionVec4s * i);
  Buffer regions = create_buffer_from(ctx, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, region_table);
  // Push constants: {units, width, height, slot words, region, 1 / units, slots, slots a row};
  // specialization: {load, words a texel, fill}.
  const auto display_kernel = [&](uint32_t load) {
    return create_storage_kernel(ctx, pool, display_comp_spv,
                                 {memory.buffer, images.buffer, regions.buffer, images.buffer},
                                 {n, width, height, rec::kFragmentQuadWords, 0u, float_bits(1.0f / float(n)),
                                  rec::pom_fragment_slots(width, height, n), rec::pom_fragment_slots_per_row(width, n)},
                                 {load, 1u, 0u}, 1u << rec::kDisplayRegionBinding);
  };
  StorageKernel load_kernel = display_kernel(1u);
  StorageKernel store_kernel = display_kernel(0u);
  // Workgroups: 64 quad columns each, kDisplayGroupRows quad rows (display.comp).
  const uint32_t display_groups_x = (pom::records::pom_quads_per_row(width) + rec::kDisplayGroupQuads - 1) /
                                    rec::kDisplayGroupQuads;
  const uint32_t display_groups_y = ((height + 1) / 2 + rec::kDisplayGroupRows - 1) / rec::kDisplayGroupRows;
  const auto display = [display_groups_x, display_groups_y](VkCommandBuffer c, StorageKernel& kernel) {
    vkCmdBindPipeline(c, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.pipeline);
    vkCmdBindDescriptorSets(c, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.layout, 0, 1, &kernel.set, 0, nullptr);
    for (uint32_t region = 0; region < 2; ++region) {
      kernel.push[4] = region;
      vkCmdPushConstants(c, kernel.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, uint32_t(kernel.push.size() * 4),
                         kernel.push.data());
      vkCmdDispatch(c, display_groups_x, display_groups_y, 1);
    }
  };
  const uint32_t unit_groups = (n + 15) / 16;

  const VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT,
                                VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};
  const VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT,
                                VK_ACCESS_HOST_READ_BIT | VK_ACCESS_HOST_WRITE_BIT};
  auto shader_barrier = [&barrier](VkCommandBuffer cmd) {
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1,
                         &barrier, 0, nullptr, 0, nullptr);
  };
  VkCommandBuffer cmd = allocate_command_buffer(ctx);

  // Load (clear) the fragment memory.
  begin_command_buffer(cmd);
  display(cmd, load_kernel);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0,
                       nullptr, 0, nullptr);
  end_command_buffer(cmd);
  submit_and_wait(ctx, cmd);

  PumpResult result;
  auto* fc = fragment_cursor_words;
  auto snapshot = [&]() {
    std::vector<uint32_t> s;
    // The rings only: a stage changes its cursor without moving a record only to count a
    // stall, so unchanged rings over a whole submit mean no progress (deadlock).
    for (const Buffer* b : {&prim_rings, &raster_rings, &frag_rings}) {
      const auto* w = static_cast<const uint32_t*>(b->mapped);
      s.insert(s.end(), w, w + b->size / 4);
    }
    return s;
  };
  constexpr uint32_t kRoundsPerSubmit = 16;
  std::vector<size_t> next(n, 0);
  std::vector<uint32_t> before;
  for (uint32_t submit = 0; submit < 20000; ++submit) {
    bool all_pushed = true;
    for (uint32_t r = 0; r < n; ++r) {
      while (next[r] < pass.records[r].size()) {
        const Record& rw = pass.records[r][next[r]];
        if (!prim_net.push_record(prim_words, 0, r, rw.data(), static_cast<uint32_t>(rw.size()))) break;  // full: next time
        ++next[r];
      }
      all_pushed = all_pushed && next[r] == pass.records[r].size();
    }
    bool idle = all_pushed;
    for (uint32_t r = 0; r < n && idle; ++r) {
      idle = prim_net.occupancy(prim_words, 0, r) == 0 && raster_net.occupancy(raster_words, 0, r) == 0;
      for (uint32_t f = 0; f < n && idle; ++f) idle = frag_net.occupancy(frag_words, r, f) == 0;
    }
    for (uint32_t f = 0; f < n && idle; ++f)
      idle = fc[f * rec::kFragmentCursorWords + rec::kFragWordBarrier] == 0 &&
             fc[f * rec::kFragmentCursorWords + rec::kFragWordEndOfPass] == 1;
    if (idle) {
      result.drained = true;
      break;
    }
    std::vector<uint32_t> now = snapshot();
    if (submit > 0 && now == before) {
      result.stuck = true;
      break;
    }
    before = std::move(now);
    begin_command_buffer(cmd);
    for (uint32_t round = 0; round < kRoundsPerSubmit; ++round) {
      raster.record(cmd, n);  // one workgroup per rasterizer
      shader_barrier(cmd);
      router.record(cmd, unit_groups);
      shader_barrier(cmd);
      fragment.record(cmd, n);  // one workgroup per fragment processor
      shader_barrier(cmd);
    }
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0,
                         nullptr, 0, nullptr);
    end_command_buffer(cmd);
    submit_and_wait(ctx, cmd);
    result.rounds += kRoundsPerSubmit;
  }

  // Display.
  begin_command_buffer(cmd);
  display(cmd, store_kernel);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0,
                       nullptr, 0, nullptr);
  end_command_buffer(cmd);
  submit_and_wait(ctx, cmd);

  result.color.assign(color_words, color_words + pixels);
  result.depth.assign(depth_words, depth_words + pixels);
  auto copy = [](const Buffer& b) {
    const auto* w = static_cast<const uint32_t*>(b.mapped);
    return std::vector<uint32_t>(w, w + b.size / 4);
  };
  result.raster_cursors = copy(raster_cursors);
  result.router_cursors = copy(router_cursors);
  result.fragment_cursors = copy(fragment_cursors);
  for (const auto* net : {&prim_net, &raster_net, &frag_net}) {
    const Buffer& b = net == &prim_net ? prim_rings : net == &raster_net ? raster_rings : frag_rings;
    for (const std::string& line : net->check(static_cast<const uint32_t*>(b.mapped))) result.canaries.push_back(line);
  }
  return result;
}

// ---- Native lavapipe --------------------------------------------------------------------

struct NativeCase {
  bool depth_test = false, depth_write = false;
  VkCompareOp compare = VK_COMPARE_OP_ALWAYS;
  bool blend = false;
};

void native_render(GpuContext& ctx, const SceneData& scene, uint32_t width, uint32_t height, const NativeCase& nc,
                   std::vector<uint32_t>* color, std::vector<uint32_t>* depth) {
  Image target = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height);
  Image depth_target = create_depth_target(ctx, VK_FORMAT_D32_SFLOAT, width, height);
  AttachmentDesc color_desc;
  color_desc.format = VK_FORMAT_R8G8B8A8_UNORM;
  AttachmentDesc depth_desc;
  depth_desc.format = VK_FORMAT_D32_SFLOAT;
  depth_desc.final_layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  VkRenderPass render_pass = RenderPassBuilder().color(color_desc).depth(depth_desc).build(ctx);
  VkFramebuffer framebuffer = create_framebuffer(ctx, render_pass, {target.view, depth_target.view}, width, height);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipelineColorBlendAttachmentState blend = opaque_blend();
  if (nc.blend) {
    blend.blendEnable = VK_TRUE;
    blend.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    blend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend.colorBlendOp = VK_BLEND_OP_ADD;
    blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend.alphaBlendOp = VK_BLEND_OP_ADD;
  }
  VkPipeline pipeline = PipelineBuilder(layout, create_shader(ctx, flat_color_vert_spv),
                                        create_shader(ctx, flat_color_frag_spv))
                            .vertex_binding(0, 8 * sizeof(float))
                            .vertex_attribute(0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0)
                            .vertex_attribute(1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 4 * sizeof(float))
                            .depth(nc.depth_test, nc.depth_write, nc.compare)
                            .blend(blend)
                            .viewport(width, height)
                            .render_pass(render_pass)
                            .build(ctx);
  std::vector<float> vertices;
  const size_t vertex_count = scene.clip.size() / 4;
  for (size_t v = 0; v < vertex_count; ++v) {
    vertices.insert(vertices.end(), &scene.clip[v * 4], &scene.clip[v * 4] + 4);
    vertices.insert(vertices.end(), &scene.colors[(v / 3) * 4], &scene.colors[(v / 3) * 4] + 4);
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    VkClearValue clears[2];
    std::memcpy(clears[0].color.float32, kClearColor, sizeof kClearColor);
    clears[1].depthStencil = {kClearDepth, 0};
    VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    info.renderPass = render_pass;
    info.framebuffer = framebuffer;
    info.renderArea = {{0, 0}, {width, height}};
    info.clearValueCount = 2;
    info.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &info, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &offset);
    vkCmdDraw(cmd, static_cast<uint32_t>(vertex_count), 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  const ColorImage image = read_color(ctx, target, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  const DepthStencilImage ds =
      read_depth_stencil(ctx, depth_target, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  color->assign(size_t(width) * height, 0u);
  std::memcpy(color->data(), image.texels.data(), std::min(image.texels.size(), color->size() * 4));
  *depth = ds.depth_bits;
}

// ---- The test ------------------------------------------------------------------------------

struct FragCase {
  uint32_t n;
  uint32_t width, height;
  uint32_t triangles;
  uint32_t seed;
  NativeCase state;
  uint32_t prim_fifo = 64, raster_fifo = 256, frag_fifo = 64;  // entries per destination
  const char* name = "";
};

std::string hex(uint32_t v) {
  std::ostringstream s;
  s << "0x" << std::hex << v;
  return s.str();
}

float as_float(uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

class FragmentPipeline : public ::testing::TestWithParam<FragCase> {};

TEST_P(FragmentPipeline, MatchesNativeLavapipe) {
  const FragCase fc = GetParam();
  const SceneData scene = random_scene(fc.seed, fc.width, fc.height, fc.triangles);
  const CpuPass pass = run_geometry(scene, fc.width, fc.height, fc.n);
  ASSERT_GT(pass.packets, fc.triangles / 2) << "the scene should draw most of its triangles";

  FragmentState fs;
  fs.depth_test = fc.state.depth_test;
  fs.depth_write = fc.state.depth_write;
  fs.depth_compare = fc.state.compare;
  pom::machine::AttachmentBlend& blend = fs.attachments[0];
  blend.enable = fc.state.blend;
  blend.src_color = blend.src_alpha = VK_BLEND_FACTOR_SRC_ALPHA;
  blend.dst_color = blend.dst_alpha = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;

  GpuContext ctx{ContextOptions{}};
  const PumpResult got = pump(ctx, pass, scene, fc.width, fc.height, fc.prim_fifo, fc.raster_fifo, fc.frag_fifo, fs);
  ASSERT_FALSE(got.stuck) << "no progress in a whole submit after " << got.rounds << " rounds (deadlock)";
  ASSERT_TRUE(got.drained) << "rings not drained after " << got.rounds << " rounds";
  EXPECT_EQ(got.canaries, std::vector<std::string>{});

  // Counters: every quad the rasterizers made was routed once and merged once; every
  // fragment processor followed the whole NextR list and completed every barrier.
  uint64_t raster_quads = 0, raster_fragments = 0, routed = 0, routed_fragments = 0, merged = 0, merged_fragments = 0;
  for (uint32_t i = 0; i < fc.n; ++i) {
    const uint32_t* rc = &got.raster_cursors[i * rec::kRasterCursorWords];
    const uint32_t* ro = &got.router_cursors[i * rec::kRouterCursorWords];
    const uint32_t* fp = &got.fragment_cursors[i * rec::kFragmentCursorWords];
    raster_quads += rc[rec::kCursorWordQuads];
    raster_fragments += rc[rec::kCursorWordFragments];
    EXPECT_EQ(rc[rec::kCursorWordDropped], 0u) << "rasterizer " << i;
    routed += ro[rec::kRouterWordQuads];
    routed_fragments += ro[rec::kRouterWordFragments];
    EXPECT_EQ(ro[rec::kRouterWordDropped], 0u) << "router " << i;
    EXPECT_EQ(ro[rec::kRouterWordBadPacket], 0u) << "router " << i;
    EXPECT_EQ(ro[rec::kRouterWordBroadcasts], rc[rec::kCursorWordForwarded]) << "router " << i;
    merged += fp[rec::kFragWordQuads];
    merged_fragments += fp[rec::kFragWordFragments];
    EXPECT_EQ(fp[rec::kFragWordNextR], pass.next_r) << "fragment processor " << i;
    EXPECT_EQ(fp[rec::kFragWordBarriers], pass.barriers) << "fragment processor " << i;
    EXPECT_EQ(fp[rec::kFragWordStates], pass.states * fc.n) << "fragment processor " << i;
    EXPECT_EQ(fp[rec::kFragWordDropped], 0u) << "fragment processor " << i;
    EXPECT_EQ(fp[rec::kFragWordOrderErrors], 0u) << "fragment processor " << i;
  }
  EXPECT_EQ(routed, raster_quads);
  EXPECT_EQ(routed_fragments, raster_fragments);
  EXPECT_EQ(merged, raster_quads);
  EXPECT_EQ(merged_fragments, raster_fragments);

  std::vector<uint32_t> native_color, native_depth;
  native_render(ctx, scene, fc.width, fc.height, fc.state, &native_color, &native_depth);
  ASSERT_EQ(native_depth.size(), got.depth.size());
  uint32_t color_diffs = 0, depth_diffs = 0, changed = 0;
  std::ostringstream report;
  for (uint32_t y = 0; y < fc.height; ++y) {
    for (uint32_t x = 0; x < fc.width; ++x) {
      const size_t i = size_t(y) * fc.width + x;
      changed += native_color[i] != kClearColorPacked;
      const bool c = native_color[i] != got.color[i], d = native_depth[i] != got.depth[i];
      color_diffs += c;
      depth_diffs += d;
      if ((c || d) && color_diffs + depth_diffs <= 8) {
        report << "\n  pixel (" << x << ", " << y << "): colour native " << hex(native_color[i]) << " ours "
               << hex(got.color[i]) << ", depth native " << as_float(native_depth[i]) << " (" << hex(native_depth[i])
               << ") ours " << as_float(got.depth[i]) << " (" << hex(got.depth[i]) << ")";
      }
    }
  }
  EXPECT_EQ(color_diffs, 0u) << "colour pixels differing from native lavapipe" << report.str();
  EXPECT_EQ(depth_diffs, 0u) << "depth pixels differing from native lavapipe" << report.str();
  // EQUAL keeps only the constant-depth triangles at the clear depth and what ties them.
  if (fc.state.compare != VK_COMPARE_OP_NEVER) {
    const uint32_t share = fc.state.depth_test && fc.state.compare == VK_COMPARE_OP_EQUAL ? 32 : 8;
    EXPECT_GT(changed, fc.width * fc.height / share) << "the scene should change a good part of the target";
  }
  std::cout << "[ fragment ] " << pass.packets << " packets, " << raster_quads << " quads, " << changed
            << " pixels changed, " << got.rounds << " rounds\n";
}

NativeCase depth_case(VkCompareOp op, bool write = true) { return NativeCase{true, write, op, false}; }
NativeCase blend_case(bool depth) { return NativeCase{depth, depth, VK_COMPARE_OP_LESS, true}; }

FragCase tiny(FragCase c, uint32_t prim, uint32_t raster, uint32_t frag, const char* name) {
  c.prim_fifo = prim;
  c.raster_fifo = raster;
  c.frag_fifo = frag;
  c.name = name;
  return c;
}

std::string case_name(const ::testing::TestParamInfo<FragCase>& param_info) {
  const FragCase& c = param_info.param;
  static const char* const ops[] = {"never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always"};
  std::string state;
  if (c.state.blend) state = "blend";
  if (c.state.depth_test) {
    state += (state.empty() ? "" : "_") + std::string(ops[c.state.compare & 7]);
    if (!c.state.depth_write) state += "_nowrite";
  }
  return state + "_n" + std::to_string(c.n) + "_" + std::to_string(c.width) + "x" + std::to_string(c.height) + "_s" +
         std::to_string(c.seed) + (c.name[0] ? "_" + std::string(c.name) : "") + "_p" + std::to_string(c.prim_fifo) +
         "_r" + std::to_string(c.raster_fifo) + "_f" + std::to_string(c.frag_fifo);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, FragmentPipeline,
    ::testing::Values(
        // Depth: every compare op, and n = 1, 2, 4, 16 on both targets.
        FragCase{1, 67, 45, 90, 11, depth_case(VK_COMPARE_OP_LESS)},
        FragCase{2, 67, 45, 90, 11, depth_case(VK_COMPARE_OP_LESS)},
        FragCase{4, 67, 45, 90, 11, depth_case(VK_COMPARE_OP_LESS)},
        FragCase{16, 67, 45, 90, 11, depth_case(VK_COMPARE_OP_LESS)},
        FragCase{1, 129, 97, 120, 23, depth_case(VK_COMPARE_OP_GREATER)},
        FragCase{4, 129, 97, 120, 23, depth_case(VK_COMPARE_OP_GREATER)},
        FragCase{16, 129, 97, 120, 23, depth_case(VK_COMPARE_OP_GREATER)},
        FragCase{4, 67, 45, 90, 13, depth_case(VK_COMPARE_OP_ALWAYS)},
        FragCase{16, 129, 97, 120, 29, depth_case(VK_COMPARE_OP_ALWAYS)},
        FragCase{2, 67, 45, 120, 17, depth_case(VK_COMPARE_OP_EQUAL)},
        FragCase{16, 129, 97, 160, 19, depth_case(VK_COMPARE_OP_EQUAL)},
        FragCase{4, 67, 45, 90, 31, depth_case(VK_COMPARE_OP_LESS_OR_EQUAL)},
        FragCase{4, 67, 45, 90, 31, depth_case(VK_COMPARE_OP_GREATER_OR_EQUAL)},
        FragCase{4, 67, 45, 90, 31, depth_case(VK_COMPARE_OP_NOT_EQUAL)},
        FragCase{2, 67, 45, 60, 37, depth_case(VK_COMPARE_OP_NEVER)},
        FragCase{4, 67, 45, 90, 41, depth_case(VK_COMPARE_OP_LESS, false)},
        // Alpha blending (order-dependent), with and without the depth test.
        FragCase{1, 67, 45, 90, 43, blend_case(false)},
        FragCase{2, 67, 45, 90, 43, blend_case(false)},
        FragCase{4, 67, 45, 90, 43, blend_case(false)},
        FragCase{16, 67, 45, 90, 43, blend_case(false)},
        FragCase{4, 129, 97, 120, 47, blend_case(false)},
        FragCase{16, 129, 97, 120, 47, blend_case(true)},
        FragCase{2, 67, 45, 90, 53, blend_case(true)},
        // Tiny rings: back-pressure everywhere, NextR ordering under stress.
        tiny(FragCase{2, 67, 45, 40, 59, blend_case(false)}, 1, 1, 1, "tiny"),
        tiny(FragCase{4, 67, 45, 40, 61, blend_case(false)}, 1, 2, 4, "tiny"),
        tiny(FragCase{4, 67, 45, 40, 67, depth_case(VK_COMPARE_OP_ALWAYS)}, 2, 1, 1, "tiny"),
        tiny(FragCase{16, 67, 45, 40, 71, blend_case(true)}, 1, 1, 16, "tiny"),
        tiny(FragCase{16, 129, 97, 30, 73, depth_case(VK_COMPARE_OP_LESS_OR_EQUAL)}, 1, 3, 1, "tiny")),
    case_name);

// The interleave and slot mapping (CPU side of records/fragment_records.h): every quad has
// exactly one owner, slots of one unit never collide and stay below pom_fragment_slots,
// and neighbouring quads spread over the units.
TEST(FragmentLayout, InterleaveOwnsEveryQuadOnceAndSlotsAreDistinct) {
  for (uint32_t n = 1; n <= 64; ++n) {
    for (const auto& size : {std::pair<uint32_t, uint32_t>{67, 45}, {129, 97}, {1, 1}, {2, 3}, {200, 9}}) {
      const uint32_t width = size.first, height = size.second;
      const uint32_t slots = rec::pom_fragment_slots(width, height, n);
      std::vector<uint8_t> used(size_t(n) * slots, 0);
      for (uint32_t qy = 0; qy < (height + 1) / 2; ++qy) {
        for (uint32_t qx = 0; qx < rec::pom_quads_per_row(width); ++qx) {
          const uint32_t f = rec::pom_fragment_owner(qx, qy, n);
          ASSERT_LT(f, n);
          const uint32_t slot = rec::pom_fragment_slot(qx, qy, width, n);
          ASSERT_LT(slot, slots) << "n " << n << " quad " << qx << "," << qy;
          ASSERT_EQ(used[size_t(f) * slots + slot]++, 0) << "n " << n << " quad " << qx << "," << qy;
        }
      }
    }
    // n consecutive quads of a row meet every unit.
    std::vector<bool> seen(n, false);
    for (uint32_t qx = 0; qx < n; ++qx) seen[rec::pom_fragment_owner(qx + 5, 7, n)] = true;
    EXPECT_EQ(std::count(seen.begin(), seen.end(), true), int(n));
  }
}

}  // namespace
