// plan_render_pass (render_pass_plan.h): walks the command list from its beginning to the
// begin command applying state commands, resolves the attachments, then walks the pass
// to its end command, snapshotting the state at every draw.
#include "expansion/render_pass_plan.h"

#include "capture/command_recorder.h"
#include "expansion/graphics_state.h"
#include "expansion/plan_attachments.h"
#include "tracking/object_tracker.h"

namespace pom {
namespace {

RenderPassPlanResult unsupported(std::string reason) {
  RenderPassPlanResult r;
  r.unsupported_reason = std::move(reason);
  return r;
}

bool is_begin(CmdType t) {
  return t == CmdType::CmdBeginRenderPass || t == CmdType::CmdBeginRenderPass2 || t == CmdType::CmdBeginRendering;
}

bool ends(const RenderPassPlan& plan, CmdType t) {
  if (plan.dynamic_rendering) return t == CmdType::CmdEndRendering;
  return t == CmdType::CmdEndRenderPass || t == CmdType::CmdEndRenderPass2;
}

// The state commands the executor handles inside a pass (render_pass_plan.h).
bool allowed_in_pass(CmdType t) {
  switch (t) {
    case CmdType::CmdBindPipeline:
    case CmdType::CmdSetViewport:
    case CmdType::CmdSetScissor:
    case CmdType::CmdBindVertexBuffers:
    case CmdType::CmdBindIndexBuffer:
    case CmdType::CmdBindDescriptorSets:
    case CmdType::CmdPushConstants: return true;
    default: return false;
  }
}

// The pipeline's attachments must be the pass's: a valid application guarantees it, so
// a mismatch means the tracking is wrong, and the pass is better left to the driver.
std::string target_mismatch(const GraphicsPipelineState& p, const RenderPassPlan& plan) {
  const PipelineRenderingTarget& t = p.target;
  if (plan.dynamic_rendering != (t.render_pass == VK_NULL_HANDLE))
    return "a pipeline made for a render pass used with dynamic rendering, or the reverse";
  if (t.color_formats.size() != 1 || t.color_formats[0] != plan.color_attachments[0].format)
    return "a pipeline whose colour formats differ from the pass's";
  const VkFormat pass_depth = plan.depth_attachment ? plan.depth_attachment->format : VK_FORMAT_UNDEFINED;
  if (t.depth_format != pass_depth) return "a pipeline whose depth format differs from the pass's";
  if (t.stencil_format != VK_FORMAT_UNDEFINED) return "a pipeline with a stencil attachment format";
  if (!plan.dynamic_rendering && t.subpass != 0) return "a pipeline for another subpass";
  return "";
}

// The state of one draw, or the reason it cannot be rendered.
std::string snapshot_draw(const GraphicsState& s, const RenderPassPlan& plan, PlannedDraw& draw) {
  if (!s.unrepresentable.empty()) return s.unrepresentable;
  if (s.pipeline_handle == VK_NULL_HANDLE) return "a draw without a graphics pipeline bound";
  if (!s.pipeline) return "a graphics pipeline the layer did not see created";
  const GraphicsPipelineState& p = *s.pipeline;
  std::string reason = pipeline_unsupported_reason(p);
  if (reason.empty()) reason = target_mismatch(p, plan);
  if (!reason.empty()) return reason;
  for (bool pushed : s.pushed_descriptor_sets)
    if (pushed) return "push descriptors";

  if (p.is_dynamic(VK_DYNAMIC_STATE_VIEWPORT)) {
    if (!s.viewport) return "a draw with a dynamic viewport that is not set";
    draw.viewport = *s.viewport;
  } else {
    draw.viewport = p.viewport.viewports.at(0);
  }
  if (p.is_dynamic(VK_DYNAMIC_STATE_SCISSOR)) {
    if (!s.scissor) return "a draw with a dynamic scissor that is not set";
    draw.scissor = *s.scissor;
  } else {
    draw.scissor = p.viewport.scissors.at(0);
  }
  for (const VkVertexInputBindingDescription& b : p.vertex_input.bindings) {
    if (b.binding >= s.vertex_buffers.size() || s.vertex_buffers[b.binding].buffer == VK_NULL_HANDLE)
      return "a draw with vertex binding " + std::to_string(b.binding) + " not bound";
  }
  if (draw.params.indexed && s.index_buffer.buffer == VK_NULL_HANDLE) return "an indexed draw without an index buffer";

  draw.pipeline_handle = s.pipeline_handle;
  draw.pipeline = s.pipeline;
  draw.pipeline_layout = p.layout;
  draw.descriptor_sets = s.descriptor_sets;
  draw.push_constants = s.push_constants;
  draw.vertex_buffers = s.vertex_buffers;
  draw.index_buffer = s.index_buffer;
  return "";
}

DrawParameters draw_parameters(const CommandHeader& cmd) {
  DrawParameters d;
  if (cmd.type == CmdType::CmdDraw) {
    auto& c = static_cast<const CmdDraw&>(cmd);
    d.count = c.vertexCount;
    d.instance_count = c.instanceCount;
    d.first = c.firstVertex;
    d.first_instance = c.firstInstance;
  } else {
    auto& c = static_cast<const CmdDrawIndexed&>(cmd);
    d.indexed = true;
    d.count = c.indexCount;
    d.instance_count = c.instanceCount;
    d.first = c.firstIndex;
    d.vertex_offset = c.vertexOffset;
    d.first_instance = c.firstInstance;
  }
  return d;
}

}  // namespace

RenderPassPlanResult plan_render_pass(const ObjectTracker& objects, const CommandRecorder& list,
                                      const CommandHeader* begin) {
  if (!begin || !is_begin(begin->type)) return unsupported("not a render pass begin command");

  // State set earlier in the command buffer, also inside earlier passes, still holds.
  GraphicsState state;
  size_t index = 0;
  const CommandHeader* cmd = list.first();
  for (; cmd && cmd != begin; cmd = cmd->next, ++index) {
    if (cmd->type == CmdType::CmdExecuteCommands) state = GraphicsState{};  // undefined afterwards
    else apply_state_command(objects, *cmd, state);
  }
  if (!cmd) return unsupported("the begin command is not in the command list");

  RenderPassPlan plan;
  plan.begin_command = begin;
  plan.begin_index = index;
  std::string reason = plan_attachments(objects, plan);
  if (!reason.empty()) return unsupported(reason);

  for (cmd = begin->next, ++index; cmd; cmd = cmd->next, ++index) {
    if (ends(plan, cmd->type)) break;
    if (cmd->type == CmdType::CmdDraw || cmd->type == CmdType::CmdDrawIndexed) {
      PlannedDraw draw;
      draw.command = cmd;
      draw.command_index = index;
      draw.params = draw_parameters(*cmd);
      reason = snapshot_draw(state, plan, draw);
      if (!reason.empty()) return unsupported(reason);
      plan.draws.push_back(std::move(draw));
      continue;
    }
    if (cmd->type == CmdType::CmdExecuteCommands) return unsupported("secondary command buffers (vkCmdExecuteCommands)");
    if (!allowed_in_pass(cmd->type)) return unsupported(std::string(cmd_type_name(cmd->type)) + " inside the render pass");
    if (apply_state_command(objects, *cmd, state) != StateCommandKind::graphics)
      return unsupported(std::string(cmd_type_name(cmd->type)) + " for another bind point inside the render pass");
    plan.state_commands.push_back(cmd);
  }
  if (!cmd) return unsupported("a render pass that does not end in this command buffer");
  plan.end_command = cmd;
  plan.end_index = index;

  RenderPassPlanResult result;
  result.plan = std::move(plan);
  return result;
}

}  // namespace pom
