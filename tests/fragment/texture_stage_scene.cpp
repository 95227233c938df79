// The texture-stage tests' shared scene, machine and native-render code
// (texture_stage_scene.h).
#include "texture_stage_scene.h"

#include <gtest/gtest.h>

#include <cstring>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "commands.h"
#include "discard_color.frag.h"
#include "distribution/pomegranate_policy.h"
#include "flat_varying.frag.h"
#include "frag_coord.frag.h"
#include "geometry/geometry_stage.h"
#include "pipeline.h"
#include "random_triangles.h"
#include "records/fragment_records.h"
#include "records/vertex_layout.h"
#include "resources.h"
#include "shader/translator.h"
#include "smooth_color.frag.h"
#include "tinted_color.frag.h"
#include "mrt_color.frag.h"
#include "uint_color.frag.h"
#include "varying_color.vert.h"

namespace pom::texture_test {

namespace rec = pom::records;
using namespace pom::harness;
using pom::fragment_test::random_scene;
using pom::fragment_test::SceneData;
using pom::machine::FragmentMachine;
using pom::machine::FragmentMachineConfig;
using pom::machine::FragmentRunStats;

namespace {

constexpr float kClearColor[4] = {0.2f, 0.4f, 0.6f, 0.8f};  // UNORM8 51, 102, 153, 204
constexpr float kClearDepth = 0.5f;
constexpr uint32_t kFloatsPerVertex = 12;  // position, colour, flat colour

uint32_t packed_clear(bool bgra) {
  return bgra ? 153u | (102u << 8) | (51u << 16) | (204u << 24) : 51u | (102u << 8) | (153u << 16) | (204u << 24);
}

std::vector<uint32_t> fragment_spirv(Shader s) {
  switch (s) {
    case Shader::smooth: return {std::begin(smooth_color_frag_spv), std::end(smooth_color_frag_spv)};
    case Shader::flat: return {std::begin(flat_varying_frag_spv), std::end(flat_varying_frag_spv)};
    case Shader::discard: return {std::begin(discard_color_frag_spv), std::end(discard_color_frag_spv)};
    case Shader::frag_coord: return {std::begin(frag_coord_frag_spv), std::end(frag_coord_frag_spv)};
    case Shader::mrt: return {std::begin(mrt_color_frag_spv), std::end(mrt_color_frag_spv)};
    case Shader::uint_color: return {std::begin(uint_color_frag_spv), std::end(uint_color_frag_spv)};
    default: return {std::begin(tinted_color_frag_spv), std::end(tinted_color_frag_spv)};
  }
}

// Per vertex: the scene's clip position, a colour varying (the triangle's colour moved
// per vertex, some components outside [0, 1]) and a flat colour that differs per vertex,
// so that taking it from the wrong vertex shows.
std::vector<float> vertex_data(const SceneData& scene, uint32_t seed) {
  std::mt19937 rng(seed * 7919u + 1u);
  auto uniform = [&rng](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
  const size_t vertex_count = scene.clip.size() / 4;
  std::vector<float> out;
  out.reserve(vertex_count * kFloatsPerVertex);
  for (size_t v = 0; v < vertex_count; ++v) {
    out.insert(out.end(), &scene.clip[v * 4], &scene.clip[v * 4] + 4);
    for (uint32_t c = 0; c < 4; ++c) out.push_back(scene.colors[(v / 3) * 4 + c] + uniform(-0.3f, 0.3f));
    for (uint32_t c = 0; c < 4; ++c) out.push_back(uniform(-0.1f, 1.1f));
  }
  return out;
}

uint32_t interp_of(pom::shader::Interpolation i) {
  switch (i) {
    case pom::shader::Interpolation::flat: return rec::kInterpFlat;
    case pom::shader::Interpolation::noperspective: return rec::kInterpNoPerspective;
    default: return rec::kInterpSmooth;
  }
}

}  // namespace

// Two draws (the vertex data split in half, one native draw), a BarrierR and a state
// broadcast between them.
void append_geometry(const std::vector<float>& data, const pom::shader::FragmentOutputLayout& out, uint32_t width,
                     uint32_t height, pom::distribution::Distributor& d) {
  rec::VertexLayout layout;
  layout.varying_count = out.input_slots;
  for (uint32_t s = 0; s < out.input_slots; ++s) layout.interpolation[s] = interp_of(out.interpolation[s]);
  ASSERT_LE(out.input_slots, 2u) << "the vertex shader writes two varyings";
  const uint32_t stride = layout.stride();
  const uint32_t vertex_count = static_cast<uint32_t>(data.size() / kFloatsPerVertex);
  std::vector<float> vertices(size_t(vertex_count) * stride, 0.0f);
  for (uint32_t v = 0; v < vertex_count; ++v) {
    float* dst = &vertices[size_t(v) * stride];
    const float* src = &data[size_t(v) * kFloatsPerVertex];
    std::memcpy(dst, src, 4 * sizeof(float));
    dst[rec::kVertexWordPointSize] = 1.0f;
    for (uint32_t s = 0; s < out.input_slots; ++s)
      std::memcpy(dst + layout.varyings_offset() + 4 * s, src + 4 + 4 * s, 4 * sizeof(float));
  }
  pom::geometry::RasterState state;
  state.viewport = {0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
  state.scissor_width = width;
  state.scissor_height = height;
  state.framebuffer_width = width;
  state.framebuffer_height = height;
  pom::geometry::GeometryStage stage;
  const uint32_t triangles = vertex_count / 3, split = triangles / 2;
  for (uint32_t half = 0; half < 2; ++half) {
    const uint32_t first = half ? split : 0, last = half ? triangles : split;
    if (half) {
      d.barrier(rec::kRecordBarrierR, rec::kBarrierActionNone);
      const uint32_t draw[3] = {1, 0, 1};
      EXPECT_TRUE(d.broadcast_state(rec::kStateDraw, draw, 3));
    }
    pom::geometry::DrawInput input;
    input.vertices = vertices.data() + size_t(first) * 3 * stride;
    input.vertex_count = (last - first) * 3;
    input.layout = layout;
    input.topology = pom::geometry::Topology::triangle_list;
    const pom::geometry::Status status = stage.run_draw(input, state, d);
    EXPECT_TRUE(status.ok()) << status.message;
  }
}

// append_geometry in a pass of its own; end_pass() adds BarrierF(EndOfPass).
void run_geometry(const std::vector<float>& data, const pom::shader::FragmentOutputLayout& out, uint32_t width,
                  uint32_t height, pom::distribution::Distributor& d) {
  d.begin_pass();
  append_geometry(data, out, width, height, d);
  d.end_pass();
}

pom::gpu::DeviceContext device_context(GpuContext& ctx) {
  pom::gpu::DeviceContext dc;
  dc.device = ctx.device();
  dc.queue = ctx.queue();
  dc.queue_family = ctx.queue_family();
  vkGetPhysicalDeviceMemoryProperties(ctx.physical_device(), &dc.memory);
  const char* missing = nullptr;
  if (!dc.vk.load(vkGetDeviceProcAddr, ctx.device(), &missing)) ADD_FAILURE() << "device function " << missing;
  return dc;
}

namespace {

bool quad_ops_in_compute(GpuContext& ctx) {
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  vkGetPhysicalDeviceProperties2(ctx.physical_device(), &props);
  return (subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) &&
         (subgroup.supportedOperations & VK_SUBGROUP_FEATURE_QUAD_BIT);
}

pom::shader::ShaderTranslator& translator() {
  static pom::shader::ShaderTranslator t;
  return t;
}

// Every pass in one native render pass (each its own pipeline).
// Every pipeline's layout has the app's set and push constants (bound for every draw).
void native_render(GpuContext& ctx, const std::vector<float>& vertices, const std::vector<Pass>& passes,
                   const AppResources& app, const TexCase& tc, std::vector<uint32_t>* color,
                   std::vector<uint32_t>* depth) {
  const VkFormat format = tc.bgra ? VK_FORMAT_B8G8R8A8_UNORM : VK_FORMAT_R8G8B8A8_UNORM;
  Image target = create_color_target(ctx, format, tc.width, tc.height);
  Image depth_target = create_depth_target(ctx, VK_FORMAT_D32_SFLOAT, tc.width, tc.height);
  AttachmentDesc color_desc;
  color_desc.format = format;
  AttachmentDesc depth_desc;
  depth_desc.format = VK_FORMAT_D32_SFLOAT;
  depth_desc.final_layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  VkRenderPass render_pass = RenderPassBuilder().color(color_desc).depth(depth_desc).build(ctx);
  VkFramebuffer framebuffer = create_framebuffer(ctx, render_pass, {target.view, depth_target.view}, tc.width, tc.height);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {app.set_layout}, {app.push});
  std::vector<VkPipeline> pipelines;
  for (const Pass& pass : passes) {
    VkPipelineColorBlendAttachmentState blend = opaque_blend();
    if (pass.state.blend) {
      blend.blendEnable = VK_TRUE;
      blend.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
      blend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
      blend.colorBlendOp = VK_BLEND_OP_ADD;
      blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
      blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
      blend.alphaBlendOp = VK_BLEND_OP_ADD;
    }
    const std::vector<uint32_t> frag = fragment_spirv(pass.shader);
    const uint32_t stride = kFloatsPerVertex * sizeof(float);
    pipelines.push_back(PipelineBuilder(layout, create_shader(ctx, varying_color_vert_spv),
                                        create_shader(ctx, frag.data(), frag.size() * 4))
                            .vertex_binding(0, stride)
                            .vertex_attribute(0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0)
                            .vertex_attribute(1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 4 * sizeof(float))
                            .vertex_attribute(2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 8 * sizeof(float))
                            .depth(pass.state.depth_test, pass.state.depth_write, pass.state.compare)
                            .blend(blend)
                            .viewport(tc.width, tc.height)
                            .render_pass(render_pass)
                            .build(ctx));
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    VkClearValue clears[2];
    std::memcpy(clears[0].color.float32, kClearColor, sizeof kClearColor);
    clears[1].depthStencil = {kClearDepth, 0};
    VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    info.renderPass = render_pass;
    info.framebuffer = framebuffer;
    info.renderArea = {{0, 0}, {tc.width, tc.height}};
    info.clearValueCount = 2;
    info.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &info, VK_SUBPASS_CONTENTS_INLINE);
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &offset);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &app.set, 0, nullptr);
    vkCmdPushConstants(cmd, layout, app.push.stageFlags, 0, app.push.size, app.push_values);
    for (size_t p = 0; p < passes.size(); ++p) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines[p]);
      vkCmdDraw(cmd, passes[p].vertex_count, 1, passes[p].first_vertex, 0);
    }
    vkCmdEndRenderPass(cmd);
  });
  const ColorImage image = read_color(ctx, target, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  const DepthStencilImage ds = read_depth_stencil(ctx, depth_target, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  color->assign(size_t(tc.width) * tc.height, 0u);
  std::memcpy(color->data(), image.texels.data(), std::min(image.texels.size(), color->size() * 4));
  *depth = ds.depth_bits;
}

std::string hex(uint32_t v) {
  std::ostringstream s;
  s << "0x" << std::hex << v;
  return s.str();
}

}  // namespace

AppResources make_app_resources(GpuContext& ctx) {
  AppResources app;
  const VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
  app.set_layout = create_set_layout(ctx, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr}});
  VkDescriptorPool pool = create_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}}, 1);
  app.set = allocate_descriptor_set(ctx, pool, app.set_layout);
  const Buffer tint =
      create_buffer_from(ctx, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, std::vector<float>{0.75f, 1.25f, 0.6f, 0.9f});
  write_buffer_descriptor(ctx, app.set, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, tint.buffer, 0, 16);
  app.push = {stages, 0, 16};
  return app;
}

std::vector<uint32_t> fragment_shader_spirv(Shader which) { return fragment_spirv(which); }

pom::machine::TextureShader make_shader(GpuContext& ctx, const pom::gpu::DeviceContext& dc,
                                        const FragmentMachine& machine, Shader which, const AppResources* app) {
  EXPECT_TRUE(which != Shader::tinted || app) << "the tinted shader reads the app's resources";
  const std::vector<uint32_t> spirv = fragment_spirv(which);
  pom::shader::FragmentRequest request;
  request.source.code = spirv.data();
  request.source.size_bytes = spirv.size() * 4;
  request.options.layer_set = app ? 1 : 0;
  request.options.quad_operations =
      quad_ops_in_compute(ctx) ? pom::shader::QuadOperations::subgroup : pom::shader::QuadOperations::shared_memory;
  const pom::shader::TranslationResult translation = translator().translate_fragment(request);
  EXPECT_TRUE(translation.ok) << translation.message;
  pom::machine::TextureShader shader;
  if (!translation.ok) return shader;
  if (app) {
    shader.layout = create_pipeline_layout(ctx, {app->set_layout, machine.fragment_layer_set_layout()}, {app->push});
    shader.bind_app_resources = [layout = shader.layout, app = *app](VkCommandBuffer cmd) {
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &app.set, 0, nullptr);
      vkCmdPushConstants(cmd, layout, app.push.stageFlags, 0, app.push.size, app.push_values);
    };
  } else {
    shader.layout = create_pipeline_layout(ctx, {machine.fragment_layer_set_layout()});
  }
  EXPECT_EQ(pom::gpu::create_compute_pipeline(dc, shader.layout, translation.spirv.data(),
                                              translation.spirv.size() * 4, &shader.pipeline),
            VK_SUCCESS);
  ctx.defer_destroy([device = ctx.device(), p = shader.pipeline] { vkDestroyPipeline(device, p, nullptr); });
  shader.layer_set = app ? 1 : 0;
  shader.output = translation.fragment_layout;
  return shader;
}

std::vector<float> scene_vertices(const TexCase& tc) {
  return vertex_data(random_scene(tc.seed, tc.width, tc.height, tc.triangles), tc.seed);
}

namespace {

bool same_state(const NativeState& a, const NativeState& b) {
  return a.depth_test == b.depth_test && a.depth_write == b.depth_write && a.compare == b.compare && a.blend == b.blend;
}

pom::machine::FragmentState fragment_state(const NativeState& native) {
  pom::machine::FragmentState state;
  state.depth_test = native.depth_test;
  state.depth_write = native.depth_write;
  state.depth_compare = native.compare;
  pom::machine::AttachmentBlend& blend = state.attachments[0];
  blend.enable = native.blend;
  blend.src_color = blend.src_alpha = VK_BLEND_FACTOR_SRC_ALPHA;
  blend.dst_color = blend.dst_alpha = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
  return state;
}

}  // namespace

FragmentMachineConfig machine_config(const TexCase& tc) {
  FragmentMachineConfig config;
  config.pipelines = tc.n;
  config.width = tc.width;
  config.height = tc.height;
  config.primitive_fifo = tc.prim_fifo;
  config.raster_fifo = tc.raster_fifo;
  config.fragment_fifo = tc.frag_fifo;
  config.batch_quads = tc.batch;
  return config;
}

namespace {

// The clear: the image buffers hold the clear values and are loaded.
void load_clear(GpuContext& ctx, FragmentMachine& machine, bool bgra) {
  if (bgra) {
    pom::machine::FramebufferFormats formats;
    formats.colors = {VK_FORMAT_B8G8R8A8_UNORM};
    ASSERT_EQ(machine.set_framebuffer(formats), VK_SUCCESS);
  }
  const size_t pixels = size_t(machine.config().width) * machine.config().height;
  uint32_t clear_depth_bits;
  std::memcpy(&clear_depth_bits, &kClearDepth, 4);
  std::fill(machine.color_words(), machine.color_words() + pixels, packed_clear(bgra));
  std::fill(machine.depth_words(), machine.depth_words() + pixels, clear_depth_bits);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) { ASSERT_EQ(machine.record_load(cmd), VK_SUCCESS); });
}

// One pass through the machine; the counters checked (every quad shaded once; sent once
// unless discard left it empty; merged once; every NextR followed, every barrier done).
struct Totals {
  uint64_t packets = 0, raster_quads = 0, raster_fragments = 0, routed_fragments = 0, killed = 0, rounds = 0;
};
// The passes [first, last) as one machine run (their states switched by state commands),
// or the one pass `first` as its own run.
void run_passes(FragmentMachine& machine, const pom::machine::TextureShader& shader, const std::vector<float>& vertices,
                const std::vector<Pass>& passes, size_t first, size_t last, const TexCase& tc, Totals* totals) {
  pom::geometry::GeometryConfig geometry;
  pom::distribution::Distributor d(tc.n, std::make_unique<pom::distribution::PomegranatePolicy>(geometry));
  std::vector<pom::machine::FragmentState> states;
  std::vector<const NativeState*> natives;
  uint32_t current = 0;
  d.begin_pass();
  for (size_t k = first; k < last; ++k) {
    const Pass& pass = passes[k];
    uint32_t index = 0;
    while (index < natives.size() && !same_state(*natives[index], pass.state)) ++index;
    if (index == natives.size()) {
      natives.push_back(&pass.state);
      states.push_back(fragment_state(pass.state));
    }
    if (index != current) {
      EXPECT_TRUE(d.broadcast_state(rec::kStateFragmentState, &index, 1));
      current = index;
    }
    const std::vector<float> data(vertices.begin() + size_t(pass.first_vertex) * kFloatsPerVertex,
                                  vertices.begin() + size_t(pass.first_vertex + pass.vertex_count) * kFloatsPerVertex);
    append_geometry(data, shader.output, tc.width, tc.height, d);
  }
  d.end_pass();
  const Pass& pass = passes[first];
  FragmentRunStats stats;
  ASSERT_EQ(machine.run(d, shader, states, &stats), VK_SUCCESS);
  EXPECT_EQ(machine.check_rings(), std::vector<std::string>{});
  uint64_t shaded = 0, shaded_fragments = 0, routed = 0, routed_fragments = 0, killed = 0, merged = 0,
           merged_fragments = 0, raster_quads = 0, raster_fragments = 0;
  for (uint32_t u = 0; u < tc.n; ++u) {
    const pom::machine::UnitStats& s = stats.units[u];
    raster_quads += s.raster_quads;
    raster_fragments += s.raster_fragments;
    shaded += s.shaded_quads;
    shaded_fragments += s.shaded_fragments;
    routed += s.routed_quads;
    routed_fragments += s.routed_fragments;
    killed += s.killed_quads;
    merged += s.merged_quads;
    merged_fragments += s.merged_fragments;
    EXPECT_EQ(s.texture_broadcasts, s.raster_forwarded) << "texture processor " << u;
    EXPECT_EQ(s.next_r, stats.pass.next_r) << "fragment processor " << u;
    EXPECT_EQ(s.barriers, stats.pass.barriers) << "fragment processor " << u;
    EXPECT_EQ(s.states, stats.pass.state_copies) << "fragment processor " << u;
  }
  EXPECT_EQ(shaded, raster_quads);
  EXPECT_EQ(shaded_fragments, raster_fragments);
  EXPECT_EQ(routed + killed, shaded);
  EXPECT_EQ(merged, routed);
  EXPECT_EQ(merged_fragments, routed_fragments);
  if (pass.shader == Shader::discard) {
    EXPECT_LT(routed_fragments, raster_fragments) << "the shader should discard some pixels";
  } else {
    EXPECT_EQ(killed, 0u);
    EXPECT_EQ(routed_fragments, raster_fragments);
  }
  totals->packets += stats.pass.packets;
  totals->raster_quads += raster_quads;
  totals->raster_fragments += raster_fragments;
  totals->routed_fragments += routed_fragments;
  totals->killed += killed;
  totals->rounds += stats.rounds;
}
}  // namespace

// Renders `passes` of the case's scene on the machine (cleared, loaded, one run() per
// pass, stored) and natively, and compares colour and depth bit for bit.
void render_and_compare(const TexCase& tc, const std::vector<Pass>& passes, bool one_run) {
  ContextOptions options;
  options.validation = tc.validation;
  GpuContext ctx{options};
  const pom::gpu::DeviceContext dc = device_context(ctx);
  const std::vector<float> vertices = scene_vertices(tc);
  FragmentMachine machine;
  ASSERT_EQ(machine.create(dc, machine_config(tc)), VK_SUCCESS);
  load_clear(ctx, machine, tc.bgra);
  Totals totals;
  const AppResources app = make_app_resources(ctx);
  for (size_t k = 0; k < passes.size();) {
    const Pass& pass = passes[k];
    size_t last = k + 1;
    while (one_run && last < passes.size() && passes[last].shader == pass.shader) ++last;
    const pom::machine::TextureShader shader =
        make_shader(ctx, dc, machine, pass.shader, pass.shader == Shader::tinted ? &app : nullptr);
    ASSERT_NE(shader.pipeline, VK_NULL_HANDLE);
    run_passes(machine, shader, vertices, passes, k, last, tc, &totals);
    if (::testing::Test::HasFatalFailure()) return;
    k = last;
  }
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) { ASSERT_EQ(machine.record_store(cmd), VK_SUCCESS); });
  const uint32_t pixels = tc.width * tc.height;
  const std::vector<uint32_t> got_color(machine.color_words(), machine.color_words() + pixels);
  const std::vector<uint32_t> got_depth(machine.depth_words(), machine.depth_words() + pixels);
  EXPECT_GT(totals.packets, tc.triangles / 2) << "the scene should draw most of its triangles";

  std::vector<uint32_t> native_color, native_depth;
  native_render(ctx, vertices, passes, app, tc, &native_color, &native_depth);
  ASSERT_EQ(native_depth.size(), got_depth.size());
  uint32_t color_diffs = 0, depth_diffs = 0, changed = 0;
  std::ostringstream report;
  for (uint32_t y = 0; y < tc.height; ++y) {
    for (uint32_t x = 0; x < tc.width; ++x) {
      const size_t i = size_t(y) * tc.width + x;
      changed += native_color[i] != packed_clear(tc.bgra);
      const bool c = native_color[i] != got_color[i], dd = native_depth[i] != got_depth[i];
      color_diffs += c;
      depth_diffs += dd;
      if ((c || dd) && color_diffs + depth_diffs <= 8)
        report << "\n  pixel (" << x << ", " << y << "): colour native " << hex(native_color[i]) << " ours "
               << hex(got_color[i]) << ", depth native " << hex(native_depth[i]) << " ours " << hex(got_depth[i]);
    }
  }
  EXPECT_EQ(color_diffs, 0u) << "colour pixels differing from native lavapipe" << report.str();
  EXPECT_EQ(depth_diffs, 0u) << "depth pixels differing from native lavapipe" << report.str();
  EXPECT_GT(changed, pixels / 8) << "the scene should change a good part of the target";
  if (tc.validation) {
    EXPECT_EQ(ctx.validation_log().error_count, 0u) << ctx.validation_log().joined();
  }
  std::cout << "[ texture ] " << totals.packets << " packets, " << totals.raster_quads << " quads, " << totals.killed
            << " discarded whole, " << changed << " pixels changed, " << totals.rounds << " rounds\n";
}

}  // namespace pom::texture_test
