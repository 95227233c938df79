// Rendering of one planned render pass on the Pomegranate machine (render_pass_executor.h).
#include "expansion/render_pass_executor.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "capture/replay.h"
#include "common/clock.h"
#include "common/settings.h"
#include "distribution/architecture.h"
#include "expansion/draw_translation.h"
#include "expansion/pass_attachments.h"
#include "expansion/pass_draw_loop.h"
#include "expansion/pomegranate_device.h"
#include "layer_state.h"
#include "stats/traffic_model.h"

namespace pom::expansion {
namespace {

uint32_t max_primitive_words(PomegranateDevice& pd, const RenderPassPlan& plan) {
  uint32_t words = records::pom_prim_packet_words(records::kPrimKindTriangle, 0);
  for (const PlannedDraw& d : plan.draws) words = std::max(words, translated(pd, plan, d).max_primitive_words);
  return words;
}

}  // namespace

std::string prepare_render_pass(PomegranateDevice& pd, const RenderPassPlan& plan) {
  for (const PlannedDraw& d : plan.draws) {
    const TranslatedPipeline& t = translated(pd, plan, d);
    if (!t.unsupported_reason.empty()) return t.unsupported_reason;
    // A colour attachment without a fragment shader output gets undefined values unless
    // the draw's write mask for it is 0 (then it keeps its contents), and lavapipe's are
    // not the machine's (fragment_wrapper.h, color_declared).
    const shader::FragmentOutputLayout& fl = t.fragment_layout;
    const std::vector<VkPipelineColorBlendAttachmentState>& blend = d.state.color_blend.attachments;
    const bool discards = d.state.rasterization.rasterizer_discard;
    for (size_t c = 0; !discards && c < plan.color_attachments.size() && c < blend.size(); ++c)
      if ((fl.color_declared & (1u << c)) == 0 && blend[c].colorWriteMask != 0)
        return "colour attachment " + std::to_string(c) +
               " has no fragment shader output and a non-zero write mask (undefined values)";
    if (blends_with_second_source(d.state) && !fl.dual_source)
      return "a dual-source blend factor without a Location 0 Index 1 fragment output";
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

VkResult execute_render_pass(DeviceState& device, PomegranateDevice& pd, VkQueue queue, const RenderPassPlan& plan,
                             std::string* unsupported, const MergedPassInfo* merged_pass) {
  unsupported->clear();
  const uint64_t start_wall = wall_ns(), start_cpu = process_cpu_ns();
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
  // A pass without draws, clears or queries is its begin and end alone: the driver's
  // replay of them (load ops, store ops, layout transitions) is the whole pass, exactly
  // as natively, and nothing need move through the machine (a clear-only pass cost a
  // load and a display of every attachment).
  const bool begin_and_end_only = plan.draws.empty() && plan.clears.empty() && plan.queries.empty();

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
  if (!begin_and_end_only) r = record_attachments_to_machine(ctx, cmd, plan, attachments, *m, true, /*cleared=*/true);
  if (r == VK_SUCCESS) r = runner.submit_and_wait();
  if (r != VK_SUCCESS) return r;
  const uint64_t load_ns = wall_ns() - start_wall;

  // 2. The draws, each through vertex shading, the CPU geometry stage and the machine.
  PassDrawLoop draws(device, pd, plan, *m, attachments, merged_pass);
  r = draws.run(unsupported);
  if (r != VK_SUCCESS || !unsupported->empty()) return r;
  stats::RenderPassRecord& record = draws.record();
  record.traffic.display_flits +=
      stats::display_flits(plan.framebuffer_width, plan.framebuffer_height, m->framebuffer().slot_words);
  pd.statistics().set_architecture(distribution::architecture_name(settings().architecture));

  // 3. Display: the machine's memory back into the attachments.
  const uint64_t display_start = wall_ns();
  if (!begin_and_end_only) {
    r = runner.begin();
    if (r != VK_SUCCESS) return r;
    cmd = runner.cmd();
    r = record_machine_to_attachments(ctx, cmd, plan, attachments, *m, true);
    if (r != VK_SUCCESS) return r;
    r = pd.query_writer().record(device, cmd, draws.query_actions());
    if (r != VK_SUCCESS) return r;
    r = runner.submit_and_wait();
    if (r != VK_SUCCESS) return r;
  }
  record.time.planning_ns = plan.planning_ns;
  record.time.load_ns = load_ns;
  record.time.display_ns = wall_ns() - display_start;
  record.time.wall_ns = wall_ns() - start_wall;
  record.time.cpu_ns = process_cpu_ns() - start_cpu;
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
