// Segmenting and synchronous execution of command buffers (submit_expansion.h).
#include "expansion/submit_expansion.h"

#include <string>

#include "capture/command_kinds.h"
#include "capture/replay.h"
#include "common/clock.h"
#include "common/log.h"
#include "expansion/pomegranate_device.h"
#include "expansion/render_pass_executor.h"
#include "layer_state.h"

namespace pom::expansion {
namespace {

void replay_range(ReplayContext& ctx, const CommandHeader* first, const CommandHeader* end) {
  for (const CommandHeader* c = first; c && c != end; c = c->next) replay_command(*c, ctx);
}

// Re-records the state commands before `until` (the state a native segment starts with).
void replay_state_before(ReplayContext& ctx, const CommandHeader* list_first, const CommandHeader* until) {
  for (const CommandHeader* c = list_first; c && c != until; c = c->next)
    if (is_state_command(c->type)) replay_command(*c, ctx);
}

VkResult run_native(DeviceState& device, PomegranateDevice& pd, const CommandHeader* list_first,
                    const CommandHeader* first, const CommandHeader* end) {
  gpu::CommandRunner& runner = pd.runner();
  VkResult r = runner.begin();
  if (r != VK_SUCCESS) return r;
  ReplayContext ctx(device, runner.cmd());
  if (first != list_first) replay_state_before(ctx, list_first, first);
  replay_range(ctx, first, end);
  if (ctx.result() != VK_SUCCESS) return ctx.result();
  return runner.submit_and_wait();
}

}  // namespace

PomegranateDevice* pomegranate_device(DeviceState& device) {
  std::lock_guard<std::mutex> lock(device.pomegranate_mutex);
  if (device.pomegranate) return device.pomegranate.get();
  if (device.pomegranate_failed) return nullptr;
  auto pd = std::make_shared<PomegranateDevice>();
  VkResult r = pd->init(device);
  if (r != VK_SUCCESS) {
    POM_LOG_ERROR("the Pomegranate machine could not be created (%d); every render pass goes to the driver", r);
    device.pomegranate_failed = true;
    return nullptr;
  }
  device.pomegranate = std::move(pd);
  return device.pomegranate.get();
}

void segment_command_buffer(DeviceState& device, PomegranateDevice& pd, const CommandBufferState& cb,
                            SegmentedCommandBuffer* out) {
  out->state = &cb;
  out->segments.clear();
  out->has_layer_passes = false;
  const CommandHeader* native_first = cb.recorder.first();
  for (const CommandHeader* c = cb.recorder.first(); c; c = c->next) {
    if (!is_render_pass_begin(c->type)) continue;
    const uint64_t planning_start = wall_ns();
    RenderPassPlanResult planned = plan_render_pass(device.objects, cb.recorder, c);
    std::string reason = planned.supported() ? prepare_render_pass(pd, *planned.plan) : planned.unsupported_reason;
    if (planned.supported()) planned.plan->planning_ns = wall_ns() - planning_start;
    if (!reason.empty()) {
      log_once(LogLevel::warn, "fallback:" + reason, "render pass goes to the driver: %s", reason.c_str());
      pd.statistics().record_fallback(0, 0, reason);
      continue;
    }
    auto plan = std::make_shared<const RenderPassPlan>(std::move(*planned.plan));
    if (native_first != c) out->segments.push_back({native_first, c, nullptr});
    out->segments.push_back({plan->begin_command, plan->end_command->next, plan});
    out->has_layer_passes = true;
    native_first = plan->end_command->next;
    c = plan->end_command;
  }
  if (native_first) out->segments.push_back({native_first, nullptr, nullptr});
  if (out->has_layer_passes) {
    for (const Segment& seg : out->segments) {
      size_t count = 0;
      for (const CommandHeader* c = seg.first; c && c != seg.end; c = c->next) ++count;
      POM_LOG_DEBUG("segment: %s, %zu commands from %s", seg.plan ? "layer render pass" : "driver", count,
                    cmd_type_name(seg.first->type));
    }
  }
}

VkResult execute_segments(DeviceState& device, PomegranateDevice& pd, VkQueue queue, const SegmentedCommandBuffer& cb) {
  pd.context().queue = queue;
  const CommandHeader* list_first = cb.state->recorder.first();
  for (const Segment& s : cb.segments) {
    VkResult r = VK_SUCCESS;
    if (s.plan) {
      std::string unsupported;
      r = execute_render_pass(device, pd, queue, *s.plan, &unsupported, cb.state->merged_pass.get());
      if (r == VK_SUCCESS && !unsupported.empty()) {
        log_once(LogLevel::warn, "fallback:" + unsupported, "render pass goes to the driver: %s", unsupported.c_str());
        pd.statistics().record_fallback(s.plan->framebuffer_width, s.plan->framebuffer_height, unsupported);
        r = run_native(device, pd, list_first, s.first, s.end);
      }
    } else {
      r = run_native(device, pd, list_first, s.first, s.end);
    }
    if (r != VK_SUCCESS) return r;
  }
  return VK_SUCCESS;
}

}  // namespace pom::expansion
