// Rendering of one planned render pass on the Pomegranate machine (render_pass_executor.h).
#include "expansion/render_pass_executor.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <system_error>
#include <utility>

#include "capture/replay.h"
#include "common/log.h"
#include "common/settings.h"
#include "distribution/distributor.h"
#include "distribution/make_policy.h"
#include "distribution/pomegranate_policy.h"
#include "expansion/pomegranate_device.h"
#include "geometry/geometry_stage.h"
#include "stats/traffic_model.h"
#include "layer_state.h"
#include "parallel/merged_pass.h"
#include "geometry/context_geometry.h"
#include "expansion/draw_translation.h"
#include "expansion/parallel_draws.h"

namespace pom::expansion {
namespace {


// The attachment region the machine's image buffers mirror: the framebuffer from (0, 0),
// within the attachment's mip level.
VkBufferImageCopy attachment_region(const RenderPassPlan& plan, const PlannedAttachment& a, VkImageAspectFlags aspect,
                                    VkDeviceSize buffer_offset) {
  VkBufferImageCopy region{};
  region.bufferOffset = buffer_offset;
  region.bufferRowLength = plan.framebuffer_width;
  region.bufferImageHeight = plan.framebuffer_height;
  region.imageSubresource = {aspect, a.mip_level, a.base_array_layer, 1};
  region.imageExtent = {std::min(plan.framebuffer_width, a.mip_extent.width),
                        std::min(plan.framebuffer_height, a.mip_extent.height), 1};
  return region;
}

// A full barrier with a layout change: these are a few barriers per pass, so precision
// about stages buys nothing.
void record_layout_change(const gpu::DeviceContext& ctx, VkCommandBuffer cmd, const PlannedAttachment& a,
                          VkImageLayout from, VkImageLayout to) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = a.image;
  b.subresourceRange = {a.aspect, a.mip_level, 1, a.base_array_layer, 1};
  ctx.vk.CmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0,
                            nullptr, 0, nullptr, 1, &b);
}

// Between the load copy and the store copy an attachment waits in the layout the pass
// expects at its begin (so that a fallback can replay the pass through the driver), or in
// its final layout when the pass begins from UNDEFINED.
VkImageLayout waiting_layout(const PlannedAttachment& a) {
  return a.initial_layout != VK_IMAGE_LAYOUT_UNDEFINED ? a.initial_layout : a.final_layout;
}

// Every aspect of every attachment of the plan with the region of the machine's image
// buffer that mirrors it (depth and stencil are copied separately).
struct MirroredAttachment {
  const PlannedAttachment* attachment;
  VkImageAspectFlags aspect;
  VkDeviceSize offset;
};

std::vector<MirroredAttachment> mirrored(const RenderPassPlan& plan, const machine::FragmentMachine& m) {
  std::vector<MirroredAttachment> out;
  for (uint32_t c = 0; c < plan.color_attachments.size(); ++c)
    out.push_back({&plan.color_attachments[c], VK_IMAGE_ASPECT_COLOR_BIT, m.color_image(c).offset});
  if (plan.depth_attachment) {
    if (plan.depth_attachment->aspect & VK_IMAGE_ASPECT_DEPTH_BIT)
      out.push_back({&*plan.depth_attachment, VK_IMAGE_ASPECT_DEPTH_BIT, m.depth_image().offset});
    if (plan.depth_attachment->aspect & VK_IMAGE_ASPECT_STENCIL_BIT)
      out.push_back({&*plan.depth_attachment, VK_IMAGE_ASPECT_STENCIL_BIT, m.stencil_image().offset});
  }
  return out;
}

// The attachments into the machine: copied out of the images (which leave `from` and
// wait in waiting_layout()) into the image buffer, then loaded into fragment memory.
void record_attachments_to_machine(const gpu::DeviceContext& ctx, VkCommandBuffer cmd, const RenderPassPlan& plan,
                                   const std::vector<MirroredAttachment>& attachments, machine::FragmentMachine& m,
                                   bool from_final_layout) {
  // Aspects of one attachment are adjacent: one layout change around all of them.
  for (size_t i = 0; i < attachments.size(); ++i) {
    const MirroredAttachment& a = attachments[i];
    const VkImageLayout from = from_final_layout ? a.attachment->final_layout : waiting_layout(*a.attachment);
    if (i == 0 || attachments[i - 1].attachment != a.attachment)
      record_layout_change(ctx, cmd, *a.attachment, from, VK_IMAGE_LAYOUT_GENERAL);
    const VkBufferImageCopy region = attachment_region(plan, *a.attachment, a.aspect, a.offset);
    ctx.vk.CmdCopyImageToBuffer(cmd, a.attachment->image, VK_IMAGE_LAYOUT_GENERAL, m.image_buffer(), 1, &region);
    if (i + 1 == attachments.size() || attachments[i + 1].attachment != a.attachment)
      record_layout_change(ctx, cmd, *a.attachment, VK_IMAGE_LAYOUT_GENERAL, waiting_layout(*a.attachment));
  }
  m.record_load(cmd);
}

// Fragment memory back into the attachments, which end in `final_layout`s (the pass's
// end) or in waiting_layout() (a clear in the middle of the pass).
void record_machine_to_attachments(const gpu::DeviceContext& ctx, VkCommandBuffer cmd, const RenderPassPlan& plan,
                                   const std::vector<MirroredAttachment>& attachments, machine::FragmentMachine& m,
                                   bool to_final_layout) {
  m.record_store(cmd);
  for (size_t i = 0; i < attachments.size(); ++i) {
    const MirroredAttachment& a = attachments[i];
    const VkBufferImageCopy region = attachment_region(plan, *a.attachment, a.aspect, a.offset);
    if (i == 0 || attachments[i - 1].attachment != a.attachment)
      record_layout_change(ctx, cmd, *a.attachment, waiting_layout(*a.attachment), VK_IMAGE_LAYOUT_GENERAL);
    ctx.vk.CmdCopyBufferToImage(cmd, m.image_buffer(), a.attachment->image, VK_IMAGE_LAYOUT_GENERAL, 1, &region);
    if (i + 1 == attachments.size() || attachments[i + 1].attachment != a.attachment)
      record_layout_change(ctx, cmd, *a.attachment, VK_IMAGE_LAYOUT_GENERAL,
                           to_final_layout ? a.attachment->final_layout : waiting_layout(*a.attachment));
  }
}

// The objects of a driver render pass that only runs a vkCmdClearAttachments on the
// plan's attachments: LOAD / STORE, waiting_layout() before and after, GENERAL inside.
struct ClearPass {
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  void destroy(DeviceState& device) {
    if (framebuffer) device.dispatch.DestroyFramebuffer(device.handle, framebuffer, nullptr);
    if (render_pass) device.dispatch.DestroyRenderPass(device.handle, render_pass, nullptr);
    *this = {};
  }
};

VkResult create_clear_pass(DeviceState& device, const RenderPassPlan& plan, ClearPass* out) {
  std::vector<const PlannedAttachment*> all;
  for (const PlannedAttachment& c : plan.color_attachments) all.push_back(&c);
  if (plan.depth_attachment) all.push_back(&*plan.depth_attachment);
  std::vector<VkAttachmentDescription> descriptions;
  std::vector<VkImageView> views;
  for (const PlannedAttachment* a : all) {
    VkAttachmentDescription d{};
    d.format = a->format;
    d.samples = VK_SAMPLE_COUNT_1_BIT;
    d.loadOp = d.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    d.storeOp = d.stencilStoreOp = VK_ATTACHMENT_STORE_OP_STORE;
    d.initialLayout = d.finalLayout = waiting_layout(*a);
    descriptions.push_back(d);
    views.push_back(a->view);
  }
  std::vector<VkAttachmentReference> colors;
  for (uint32_t c = 0; c < plan.color_attachments.size(); ++c) colors.push_back({c, VK_IMAGE_LAYOUT_GENERAL});
  VkAttachmentReference depth{static_cast<uint32_t>(colors.size()), VK_IMAGE_LAYOUT_GENERAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = static_cast<uint32_t>(colors.size());
  subpass.pColorAttachments = colors.data();
  subpass.pDepthStencilAttachment = plan.depth_attachment ? &depth : nullptr;
  // The copies before and after are separated from the pass by the barriers around them;
  // these dependencies order the pass's attachment access against them too.
  VkSubpassDependency dependencies[2]{};
  dependencies[0] = {VK_SUBPASS_EXTERNAL, 0, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT,
                     VK_ACCESS_MEMORY_WRITE_BIT, VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT, 0};
  dependencies[1] = {0, VK_SUBPASS_EXTERNAL, VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                     VK_ACCESS_MEMORY_WRITE_BIT, VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT, 0};
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = static_cast<uint32_t>(descriptions.size());
  info.pAttachments = descriptions.data();
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 2;
  info.pDependencies = dependencies;
  VkResult r = device.dispatch.CreateRenderPass(device.handle, &info, nullptr, &out->render_pass);
  if (r != VK_SUCCESS) return r;
  VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fb.renderPass = out->render_pass;
  fb.attachmentCount = static_cast<uint32_t>(views.size());
  fb.pAttachments = views.data();
  fb.width = plan.framebuffer_width;
  fb.height = plan.framebuffer_height;
  fb.layers = 1;
  return device.dispatch.CreateFramebuffer(device.handle, &fb, nullptr, &out->framebuffer);
}

// vkCmdClearAttachments in the middle of a layer-rendered pass: the driver clears the
// attachments themselves (its arithmetic, exactly), between a store of fragment memory
// into them and a load back.
VkResult run_clear(DeviceState& device, PomegranateDevice& pd, const RenderPassPlan& plan,
                   const std::vector<MirroredAttachment>& attachments, machine::FragmentMachine& m,
                   const CmdClearAttachments& clear) {
  gpu::DeviceContext& ctx = pd.context();
  ClearPass pass;
  VkResult r = create_clear_pass(device, plan, &pass);
  if (r == VK_SUCCESS) r = pd.runner().begin();
  if (r != VK_SUCCESS) {
    pass.destroy(device);
    return r;
  }
  VkCommandBuffer cmd = pd.runner().cmd();
  record_machine_to_attachments(ctx, cmd, plan, attachments, m, false);
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = pass.render_pass;
  begin.framebuffer = pass.framebuffer;
  begin.renderArea = plan.render_area;
  device.dispatch.commands.CmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  device.dispatch.commands.CmdClearAttachments(cmd, clear.attachmentCount, clear.pAttachments, clear.rectCount,
                                               clear.pRects);
  device.dispatch.commands.CmdEndRenderPass(cmd);
  record_attachments_to_machine(ctx, cmd, plan, attachments, m, false);
  r = pd.runner().submit_and_wait();
  pass.destroy(device);
  return r;
}

// The draw's pipeline translated for its vertex input.
const TranslatedPipeline& translated(PomegranateDevice& pd, const PlannedDraw& d) {
  return pd.translate(d.pipeline, shader::VertexInputState{d.state.vertex_bindings, d.state.vertex_attributes});
}

uint32_t max_primitive_words(PomegranateDevice& pd, const RenderPassPlan& plan) {
  uint32_t words = records::pom_prim_packet_words(records::kPrimKindTriangle, 0);
  for (const PlannedDraw& d : plan.draws) words = std::max(words, translated(pd, d).max_primitive_words);
  return words;
}

// Adds one machine run (one draw) to the pass's record.
void add_run(const machine::FragmentRunStats& run, stats::RenderPassRecord* record) {
  for (size_t i = 0; i < run.units.size() && i < record->rasterizers.size(); ++i) {
    const machine::UnitStats& u = run.units[i];
    stats::RasterizerWork& r = record->rasterizers[i];
    r.primitives += u.primitives;
    r.quads += u.raster_quads;
    r.fragments += u.raster_fragments;
    r.stalls += u.raster_stalls;
    stats::TextureWork& t = record->textures[i];
    t.quads += u.shaded_quads;
    t.fragments += u.shaded_fragments;
    t.killed_quads += u.killed_quads;
    t.stalls += u.texture_stalls;
    t.texel_requests += u.texel_requests;
    stats::FragmentWork& f = record->fragments[i];
    f.quads += u.merged_quads;
    f.fragments += u.merged_fragments;
    f.passed += u.passed_fragments;
    f.stalls += u.fragment_stalls;
  }
  record->next_r += run.pass.next_r;
  record->barriers += run.pass.barriers;
  record->state_copies += run.pass.state_copies;
  record->rounds += run.rounds;
  record->submits += run.submits;
  const auto fuller = [](const machine::RingFill& fill, stats::RingFillWork* work) {
    work->rings = fill.rings;
    work->capacity = fill.capacity;
    work->high_water = std::max<uint64_t>(work->high_water, fill.high_water);
    work->mean_high_water = std::max(work->mean_high_water, fill.mean_high_water);
  };
  fuller(run.primitive_rings, &record->primitive_rings);
  fuller(run.texture_rings, &record->texture_rings);
  fuller(run.fragment_rings, &record->fragment_rings);
}

// Adds one distributor pass (one draw) to the pass's ordering counts and network traffic
// in the paper's flits (stats/traffic_model.h, docs/statistics.md).
void add_traffic(const distribution::Distributor& d, const machine::FragmentRunStats& run,
                 const distribution::NetworkModel& network, stats::RenderPassRecord* record) {
  const uint32_t n = d.rasterizer_count();
  stats::TrafficWork& t = record->traffic;
  uint64_t next_r = 0;
  for (uint32_t r = 0; r < n; ++r) {
    const distribution::RasterizerCounters& c = d.counters(r);
    // Vertices stay in the pipeline where the architecture has no geometry network;
    // ordering and state commands reach the other pipelines' rasterizers in every one.
    t.geometry_flits += (network.geometry_to_rasterizer ? c.vertex_flits : 0) + c.next_r_flits + c.state_flits +
                        c.barrier_flits + (network.pre_transform_vertices ? c.pre_transform_flits : 0);
    t.geometry_ring_words += c.ring_words;
    next_r += c.next_r;
    record->chain_next_r += c.chain_next_r;
    record->tile_copies += c.tile_copies;
  }
  t.sequencer_flits += stats::sequencer_flits(next_r, n);
  for (const machine::UnitStats& u : run.units) {
    if (network.texture_to_fragment) t.fragment_flits += uint64_t(u.routed_quads) * stats::kQuadPacketFlits;
    // Ordering and state records a texture processor broadcasts reach all n fragment processors.
    t.fragment_flits += uint64_t(u.texture_broadcasts) * n * stats::kOrderingPacketFlits;
    // Every texel-block request is a request and a 16-texel reply (paper 3.4).
    t.texture_flits += uint64_t(u.texel_requests) * (stats::kTextureRequestFlits + stats::kTextureReplyFlits);
  }
  record->barrier_r += d.barriers_r();
  record->barrier_f += d.barriers_f();
}

}  // namespace

std::string prepare_render_pass(PomegranateDevice& pd, const RenderPassPlan& plan) {
  for (const PlannedDraw& d : plan.draws) {
    const TranslatedPipeline& t = translated(pd, d);
    if (!t.unsupported_reason.empty()) return t.unsupported_reason;
    // The fragment processors clamp depth to one range per run; llvmpipe clamps to the
    // primitive's viewport's.
    if (t.vertex_layout.viewport_index)
      for (const VkViewport& v : d.state.viewports)
        if (v.minDepth != d.state.viewport.minDepth || v.maxDepth != d.state.viewport.maxDepth)
          return "a ViewportIndex output with viewports of different depth ranges";
    if (!d.push_descriptors.empty() && !pd.context().vk.CmdPushDescriptorSetKHR)
      return "push descriptors without vkCmdPushDescriptorSetKHR";
  }
  return {};
}

namespace {

// Attributes one draw of a parallel submit's merged pass to its context (statistics):
// the draw, and the primitives the geometry stage assembled while the scope lived.
class ContextWorkScope {
 public:
  ContextWorkScope(const MergedPassInfo* info, size_t command_index, const geometry::GeometryStage& stage,
                   stats::ParallelWork* work)
      : stage_(stage) {
    if (!info) return;
    const auto it = info->context_of_command.find(command_index);
    if (it == info->context_of_command.end() || it->second >= work->per_context.size()) return;
    context_ = &work->per_context[it->second];
    before_ = stage.counters().input_primitives;
  }
  ~ContextWorkScope() {
    if (!context_) return;
    ++context_->draws;
    context_->triangles += stage_.counters().input_primitives - before_;
  }
  ContextWorkScope(const ContextWorkScope&) = delete;
  ContextWorkScope& operator=(const ContextWorkScope&) = delete;

 private:
  const geometry::GeometryStage& stage_;
  stats::ContextWork* context_ = nullptr;
  uint64_t before_ = 0;
};

}  // namespace

VkResult execute_render_pass(DeviceState& device, PomegranateDevice& pd, VkQueue queue, const RenderPassPlan& plan,
                             std::string* unsupported, const MergedPassInfo* merged_pass) {
  unsupported->clear();
  gpu::DeviceContext& ctx = pd.context();
  ctx.queue = queue;
  gpu::CommandRunner& runner = pd.runner();
  machine::FragmentMachine* m = nullptr;
  VkResult r = pd.machine_for(plan.framebuffer_width, plan.framebuffer_height, max_primitive_words(pd, plan), &m);
  if (r != VK_SUCCESS) {
    *unsupported = "no fragment machine for a " + std::to_string(plan.framebuffer_width) + "x" +
                   std::to_string(plan.framebuffer_height) + " pass (" + std::to_string(r) + ")";
    return VK_SUCCESS;
  }
  r = m->set_framebuffer(framebuffer_formats_of(plan));
  if (r != VK_SUCCESS) {
    *unsupported = "the fragment machine cannot hold the pass's attachments (" + std::to_string(r) + ")";
    return VK_SUCCESS;
  }
  const std::vector<MirroredAttachment> attachments = mirrored(plan, *m);

  // 1. The driver's load / clear / layout transitions, then the attachments into the machine.
  r = runner.begin();
  if (r != VK_SUCCESS) return r;
  VkCommandBuffer cmd = runner.cmd();
  {
    ReplayContext replay(device, cmd);
    replay_command(*plan.begin_command, replay);
    replay_command(*plan.end_command, replay);
    if (replay.result() != VK_SUCCESS) return replay.result();
  }
  record_attachments_to_machine(ctx, cmd, plan, attachments, *m, true);
  r = runner.submit_and_wait();
  if (r != VK_SUCCESS) return r;

  // 2. The draws, each through vertex shading, the CPU geometry stage and the machine.
  const Settings& settings_now = settings();
  geometry::GeometryConfig config;
  geometry::GeometryStage stage(config);
  distribution::Distributor distributor(settings_now.pipelines,
                                        distribution::make_policy(settings_now.architecture, config));
  const distribution::NetworkModel network = distribution::network_model(settings_now.architecture);
  stats::RenderPassRecord record;
  if (merged_pass) {
    record.parallel.contexts = merged_pass->contexts;
    record.parallel.per_context.resize(merged_pass->contexts);
    record.parallel.starts = merged_pass->sequencer.starts;
    record.parallel.yields = merged_pass->sequencer.yields;
    record.parallel.executes = merged_pass->sequencer.executes;
    record.parallel.advances = merged_pass->sequencer.advances;
    record.parallel.awaits = merged_pass->sequencer.awaits;
  }
  record.rasterizers.resize(settings_now.pipelines);
  record.textures.resize(settings_now.pipelines);
  record.fragments.resize(settings_now.pipelines);

  // Consecutive draw calls with the same pipeline, resources and fragment state share one
  // distributor pass and one machine run (the paper's geometry stream does not stop
  // between draws; the NextR chain keeps them in order).
  struct PendingRun {
    const TranslatedPipeline* pipeline = nullptr;
    AppResources app;
    machine::FragmentState fragment_state;
    std::vector<uint32_t> fragment_words;  // the encoded state, to compare
    uint32_t draws = 0;
  } pending;
  uint32_t run_index = 0;
  auto flush = [&]() -> VkResult {
    if (pending.draws == 0) return VK_SUCCESS;
    distributor.end_pass();
    machine::TextureShader shader;
    const TranslatedPipeline& t = *pending.pipeline;
    shader.pipeline = t.fragment.pipeline;
    shader.layout = t.fragment.layout;
    shader.layer_set = t.fragment.layer_set;
    shader.output = t.fragment_layout;
    const gpu::DeviceContext* ctx_ptr = &ctx;
    const ComputeStage* fragment_stage = &t.fragment;
    const AppResources* app = &pending.app;
    shader.bind_app_resources = [ctx_ptr, fragment_stage, app](VkCommandBuffer c) {
      record_bind_app_resources(*ctx_ptr, c, *fragment_stage, *app);
    };
    machine::FragmentRunStats stats;
    VkResult run_result = m->run(distributor, shader, pending.fragment_state, &stats);
    if (run_result != VK_SUCCESS) {
      *unsupported = "the fragment machine failed (" + std::to_string(run_result) + ", see the log above)";
      return VK_SUCCESS;
    }
    add_run(stats, &record);
    add_traffic(distributor, stats, network, &record);
    POM_LOG_DEBUG("machine run %u: %u draws, %u primitives set up so far, %u rounds in %u submits", run_index,
                  pending.draws, static_cast<unsigned>(stage.counters().setup_primitives), stats.rounds,
                  stats.submits);
    ++run_index;
    pending.draws = 0;
    return VK_SUCCESS;
  };

  // Clears recorded before draw k: the pending run goes first (API order), then the clear.
  size_t next_clear = 0;
  bool attachments_written = false;  // a mid-pass clear stored into them: no fallback now
  auto clears_before = [&](size_t k) -> VkResult {
    for (; next_clear < plan.clears.size() && plan.clears[next_clear].before_draw <= k; ++next_clear) {
      VkResult clear_result = flush();
      if (clear_result != VK_SUCCESS || !unsupported->empty()) return clear_result;
      clear_result = run_clear(device, pd, plan, attachments, *m, *plan.clears[next_clear].command);
      if (clear_result != VK_SUCCESS) return clear_result;
      attachments_written = true;
    }
    return VK_SUCCESS;
  };

  // Query commands recorded before draw k: the pending run goes first, so that an
  // occlusion query counts exactly the samples passed between its begin and its end.
  // The results are written after the pass (query_results.h).
  std::vector<QueryAction> query_actions;
  std::map<std::pair<VkQueryPool, uint32_t>, QueryAction> active_queries;  // samples: the count at the begin
  size_t next_query = 0;
  auto queries_before = [&](size_t k) -> VkResult {
    for (; next_query < plan.queries.size() && plan.queries[next_query].before_draw <= k; ++next_query) {
      VkResult query_result = flush();
      if (query_result != VK_SUCCESS || !unsupported->empty()) return query_result;
      const CommandHeader& c = *plan.queries[next_query].command;
      uint64_t passed = 0;
      for (const stats::FragmentWork& f : record.fragments) passed += f.passed;
      if (c.type == CmdType::CmdBeginQuery) {
        const auto& begin = static_cast<const CmdBeginQuery&>(c);
        active_queries[{begin.queryPool, begin.query}] = {&c, begin.flags, passed};
      } else if (c.type == CmdType::CmdEndQuery) {
        const auto& end = static_cast<const CmdEndQuery&>(c);
        const auto it = active_queries.find({end.queryPool, end.query});
        if (it == active_queries.end()) {
          *unsupported = "vkCmdEndQuery of a query not begun in the render pass";
          return VK_SUCCESS;
        }
        query_actions.push_back({&c, it->second.flags, passed - it->second.samples});
        active_queries.erase(it);
      } else {
        query_actions.push_back({&c, 0, 0});  // a timestamp
      }
    }
    return VK_SUCCESS;
  };

  // Makes draw `d` part of the pending machine run: the same run while the pipeline,
  // resources and fragment state stay the same, else the pending run is flushed and a
  // new one begins. Returns with *unsupported set when the flush failed.
  auto join_run = [&](const PlannedDraw& d, const TranslatedPipeline& t, AppResources app) -> VkResult {
    const machine::FragmentState fragment_state = fragment_state_of(plan, d);
    std::vector<uint32_t> fragment_words = machine::encode_fragment_state(fragment_state, m->framebuffer());
    if (pending.draws && !(pending.pipeline == &t && pending.app == app && pending.fragment_words == fragment_words)) {
      const VkResult flushed = flush();
      if (flushed != VK_SUCCESS || !unsupported->empty()) return flushed;
    }
    if (pending.draws == 0) {
      distributor.begin_pass();
      pending.pipeline = &t;
      pending.app = std::move(app);
      pending.fragment_state = fragment_state;
      pending.fragment_words = std::move(fragment_words);
    }
    ++pending.draws;
    return VK_SUCCESS;
  };

  // Returns with *unsupported set when the pass must go to the driver.
  auto run_draws = [&]() -> VkResult {
    for (size_t k = 0; k < plan.draws.size(); ++k) {
      const PlannedDraw& d = plan.draws[k];
      r = clears_before(k);
      if (r != VK_SUCCESS || !unsupported->empty()) return r;
      r = queries_before(k);
      if (r != VK_SUCCESS || !unsupported->empty()) return r;
      // A parallel submit's pass: the draw's context gets its draw and its primitives.
      ContextWorkScope context_work(merged_pass, d.command_index, stage, &record.parallel);
      std::vector<DrawParameters> calls;
      r = resolve_draw_calls(pd, d.params, &calls);
      if (r != VK_SUCCESS) return r;
      for (uint32_t call = 0; call < calls.size(); ++call) {
        const TranslatedPipeline& t = translated(pd, d);
        AppResources app = app_resources_of(d);
        VertexDraw vdraw = vertex_draw_of(d, calls[call], app);
        vdraw.draw_index = call;  // gl_DrawID of indirect and multi-draws
        r = t.vertex->shade(runner, vdraw);
        if (r != VK_SUCCESS) return r;
        r = join_run(d, t, std::move(app));
        if (r != VK_SUCCESS || !unsupported->empty()) return r;

        const geometry::RasterState raster = raster_state_of(plan, d, t);
        for (uint32_t instance = 0; instance < vdraw.instance_count && vdraw.count; ++instance) {
          geometry::DrawInput input;
          input.vertices = t.vertex->vertices() + size_t(instance) * vdraw.count * t.vertex_layout.stride();
          input.vertex_count = vdraw.count;
          input.layout = t.vertex_layout;
          input.topology = topology_of(d.state.topology);
          if (vdraw.indexed) {
            input.index_type = index_type_of(vdraw.index_type);
            input.indices = t.vertex->indices();
            input.index_count = vdraw.count;
            input.index_positional = true;
            input.primitive_restart = vdraw.primitive_restart;
          }
          const geometry::Status status = stage.run_draw(input, raster, distributor);
          if (!status.ok()) {
            *unsupported = std::string("geometry stage: ") + geometry::status_code_name(status.code) + ": " + status.message;
            return VK_SUCCESS;
          }
        }
        record.geometry.vertices += uint64_t(vdraw.count) * vdraw.instance_count;
      }
    }
    return VK_SUCCESS;
  };
  // A parallel submit's pass: each context's geometry on its own thread, then the
  // contexts' blocks in the order the sequencer chooses at block granularity
  // (context_geometry.h, parallel_draws.h). The per-context counters replace the stage's.
  geometry::GeometryCounters context_counters;
  bool by_blocks = false;  // set below; cleared again if the units cannot be started
  auto run_draws_by_blocks = [&]() -> VkResult {
    const std::vector<MergedPassInfo::WorkRef> work = work_of_draws(plan, *merged_pass);
    // Declared before the units: they write into it until they are finished.
    std::vector<geometry::DrawGeometry> geometry_of(plan.draws.size());
    std::vector<std::unique_ptr<geometry::ContextGeometry>> units(merged_pass->contexts);
    try {
      for (auto& unit : units) unit = std::make_unique<geometry::ContextGeometry>(settings_now.pipelines, config, &geometry_of);
    } catch (const std::system_error& e) {
      // No thread for a unit: nothing is shaded yet, so the pass can still run serially.
      POM_LOG_WARN("parallel pass: no geometry thread per context (%s); the draws run at draw granularity", e.what());
      units.clear();
      by_blocks = false;
      return run_draws();
    }
    // Vertex shading stays on this thread, in list order; each shaded call goes to its
    // context's unit, which runs its geometry meanwhile.
    for (size_t k = 0; k < plan.draws.size(); ++k) {
      const PlannedDraw& d = plan.draws[k];
      geometry::ContextGeometry& unit = *units[work[k].ctx];
      std::vector<DrawParameters> calls;
      r = resolve_draw_calls(pd, d.params, &calls);
      if (r != VK_SUCCESS) return r;
      const TranslatedPipeline& t = translated(pd, d);
      const AppResources app = app_resources_of(d);
      for (uint32_t call = 0; call < calls.size(); ++call) {
        VertexDraw vdraw = vertex_draw_of(d, calls[call], app);
        vdraw.draw_index = call;  // gl_DrawID of indirect and multi-draws
        r = t.vertex->shade(runner, vdraw);
        if (r != VK_SUCCESS) return r;
        record.geometry.vertices += uint64_t(vdraw.count) * vdraw.instance_count;
        if (vdraw.count == 0 || vdraw.instance_count == 0) continue;
        geometry::GeometryCall g;
        g.vertices = unit.spare_vertices();
        const float* shaded = t.vertex->vertices();
        g.vertices.assign(shaded, shaded + size_t(vdraw.instance_count) * vdraw.count * t.vertex_layout.stride());
        g.instance_count = vdraw.instance_count;
        g.input.vertex_count = vdraw.count;
        g.input.layout = t.vertex_layout;
        g.input.topology = topology_of(d.state.topology);
        if (vdraw.indexed) {
          const size_t index_bytes = vdraw.index_type == VK_INDEX_TYPE_UINT32   ? 4
                                     : vdraw.index_type == VK_INDEX_TYPE_UINT8_EXT ? 1
                                                                                   : 2;
          const uint8_t* indices = static_cast<const uint8_t*>(t.vertex->indices());
          g.indices.assign(indices, indices + index_bytes * vdraw.count);
          g.input.index_type = index_type_of(vdraw.index_type);
          g.input.index_count = vdraw.count;
          g.input.index_positional = true;
          g.input.primitive_restart = vdraw.primitive_restart;
        }
        g.raster = raster_state_of(plan, d, t);
        unit.add_call(static_cast<uint32_t>(k), std::move(g));
      }
      unit.end_draw(static_cast<uint32_t>(k));
    }
    std::vector<uint32_t> blocks_of_draw(plan.draws.size());
    for (auto& unit : units) {
      unit->finish();
      const geometry::GeometryCounters& c = unit->counters();
      context_counters.input_primitives += c.input_primitives;
      context_counters.clipped += c.clipped;
      context_counters.culled_cull_distance += c.culled_cull_distance;
      context_counters.culled_clip += c.culled_clip;
      context_counters.culled_draw_cull += c.culled_draw_cull;
      context_counters.culled_zero_area += c.culled_zero_area;
      context_counters.culled_facing += c.culled_facing;
      context_counters.culled_outside += c.culled_outside;
      context_counters.setup_primitives += c.setup_primitives;
      context_counters.subdivided += c.subdivided;
      context_counters.pieces += c.pieces;
    }
    for (size_t k = 0; k < plan.draws.size(); ++k) {
      const geometry::Status& status = geometry_of[k].status;
      if (!status.ok()) {
        *unsupported = std::string("geometry stage: ") + geometry::status_code_name(status.code) + ": " + status.message;
        return VK_SUCCESS;
      }
      blocks_of_draw[k] = static_cast<uint32_t>(geometry_of[k].blocks.size());
      stats::ContextWork& w = record.parallel.per_context[work[k].ctx];
      ++w.draws;
      w.triangles += geometry_of[k].input_primitives;
    }

    const BlockSchedule schedule = schedule_blocks(*merged_pass, work, blocks_of_draw, settings_now.pipelines);
    if (!schedule.error.empty()) {
      POM_LOG_ERROR("parallel pass: %s", schedule.error.c_str());
      return VK_ERROR_UNKNOWN;
    }
    record.parallel.block_granular = true;
    record.parallel.starts = schedule.stats.starts;
    record.parallel.yields = schedule.stats.yields;
    record.parallel.executes = schedule.stats.executes;
    record.parallel.advances = schedule.stats.advances;
    record.parallel.awaits = schedule.stats.awaits;

    // The blocks into the pass's distributor in the sequencer's order; a run of blocks
    // whose pipeline, resources or fragment state differ from the pending run's starts a
    // new machine run, as consecutive draws do in the serial loop.
    for (size_t i = 0; i < schedule.executed.size(); ++i) {
      const seq::ExecutedBlocks& e = schedule.executed[i];
      const uint32_t k = schedule.draw_of_run[i];
      const PlannedDraw& d = plan.draws[k];
      record.parallel.order.push_back({e.ctx, e.work, e.first_block, e.blocks});
      r = join_run(d, translated(pd, d), app_resources_of(d));
      if (r != VK_SUCCESS || !unsupported->empty()) return r;
      const geometry::DrawGeometry& g = geometry_of[k];
      for (uint32_t b = e.first_block; b < e.first_block + e.blocks; ++b) {
        const geometry::GeometryBlock& block = g.blocks[b];
        distributor.append_block(block.rasterizer, g.words.data(), g.packets.data() + block.first_packet,
                                 block.packets);
      }
    }
    return VK_SUCCESS;
  };

  std::string serial_reason = "not a parallel submit's pass";
  if (merged_pass) serial_reason = block_granular_refusal(plan, *merged_pass, settings_now);
  by_blocks = serial_reason.empty();
  if (merged_pass && !by_blocks)
    POM_LOG_INFO("parallel pass at draw granularity through one geometry stage: %s", serial_reason.c_str());
  r = by_blocks ? run_draws_by_blocks() : run_draws();
  if (r == VK_SUCCESS && unsupported->empty()) r = flush();
  if (r == VK_SUCCESS && unsupported->empty()) r = clears_before(plan.draws.size());
  if (r == VK_SUCCESS && unsupported->empty()) r = queries_before(plan.draws.size());
  if (r == VK_SUCCESS && unsupported->empty() && !active_queries.empty())
    *unsupported = "a query begun in the render pass is not ended in it";
  if (r == VK_SUCCESS && !unsupported->empty() && attachments_written) {
    // The attachments hold part of the pass already: replaying it through the driver
    // would apply that part twice.
    POM_LOG_ERROR("render pass cannot be finished after a mid-pass clear: %s", unsupported->c_str());
    unsupported->clear();
    return VK_ERROR_UNKNOWN;
  }
  if (r != VK_SUCCESS || !unsupported->empty()) return r;

  const geometry::GeometryCounters& g = by_blocks ? context_counters : stage.counters();
  record.geometry.draws = plan.draws.size();
  record.geometry.input_primitives = g.input_primitives;
  record.geometry.clipped = g.clipped;
  record.geometry.culled = g.culled_cull_distance + g.culled_clip + g.culled_draw_cull + g.culled_zero_area +
                           g.culled_facing + g.culled_outside;
  record.geometry.setup_primitives = g.setup_primitives;
  record.geometry.subdivided = g.subdivided;
  record.geometry.pieces = g.pieces;
  record.traffic.display_flits +=
      stats::display_flits(plan.framebuffer_width, plan.framebuffer_height, m->framebuffer().slot_words);
  pd.statistics().set_architecture(distribution::architecture_name(settings_now.architecture));

  // 3. Display: the machine's memory back into the attachments.
  r = runner.begin();
  if (r != VK_SUCCESS) return r;
  cmd = runner.cmd();
  record_machine_to_attachments(ctx, cmd, plan, attachments, *m, true);
  r = pd.query_writer().record(device, cmd, query_actions);
  if (r != VK_SUCCESS) return r;
  r = runner.submit_and_wait();
  if (r != VK_SUCCESS) return r;
  stats::RenderPassRecord& kept = pd.statistics().begin_pass(plan.framebuffer_width, plan.framebuffer_height);
  record.index = kept.index;
  record.frame = kept.frame;
  record.width = kept.width;
  record.height = kept.height;
  record.rendered_by_layer = true;
  kept = std::move(record);
  return VK_SUCCESS;
}

}  // namespace pom::expansion
