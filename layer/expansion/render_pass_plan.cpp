// plan_render_pass (render_pass_plan.h): walks the command list from its beginning to the
// begin command applying state commands, resolves the attachments, then walks the pass
// to its end command, snapshotting the state at every draw.
#include "expansion/render_pass_plan.h"

#include "capture/command_recorder.h"
#include "expansion/graphics_state.h"
#include "expansion/plan_attachments.h"
#include "layer_state.h"
#include "tracking/object_tracker.h"

#include <set>
#include <utility>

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
bool is_query_command(CmdType t) {
  return t == CmdType::CmdBeginQuery || t == CmdType::CmdEndQuery || t == CmdType::CmdWriteTimestamp ||
         t == CmdType::CmdWriteTimestamp2;
}

// The pool and query index a query begin or end command names.
using QueryRef = std::pair<VkQueryPool, uint32_t>;
template <typename QueryCommand>
QueryRef query_of(const CommandHeader& cmd) {
  const auto& q = static_cast<const QueryCommand&>(cmd);
  return {q.queryPool, q.query};
}

// Empty when the executor answers the query command (an occlusion begin / end on a pool
// the layer tracks, or a timestamp), else the reason.
std::string query_unsupported_reason(const ObjectTracker& objects, const CommandHeader& cmd) {
  VkQueryPool pool = VK_NULL_HANDLE;
  if (cmd.type == CmdType::CmdBeginQuery) pool = query_of<CmdBeginQuery>(cmd).first;
  else if (cmd.type == CmdType::CmdEndQuery) pool = query_of<CmdEndQuery>(cmd).first;
  else return "";  // timestamps
  const auto state = objects.query_pools.find(pool);
  if (!state) return "a query pool the layer does not know inside the render pass";
  if (state->type != VK_QUERY_TYPE_OCCLUSION)
    return "a query of type " + std::to_string(state->type) + " inside the render pass";
  return "";
}

bool allowed_in_pass(CmdType t) {
  if (is_dynamic_state_command(t)) return true;
  switch (t) {
    case CmdType::CmdBindPipeline:
    case CmdType::CmdBindVertexBuffers:
    case CmdType::CmdBindVertexBuffers2:
    case CmdType::CmdPushDescriptorSetKHR:
    case CmdType::CmdPushDescriptorSetWithTemplateKHR:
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
  if (t.color_formats.size() != plan.color_attachments.size())
    return "a pipeline whose colour formats differ from the pass's";
  for (size_t c = 0; c < t.color_formats.size(); ++c)
    if (t.color_formats[c] != plan.color_attachments[c].format) return "a pipeline whose colour formats differ from the pass's";
  // The depth/stencil attachment's format stands for both aspects; the pipeline names it
  // per aspect it uses (a render pass pipeline both, dynamic rendering either).
  const VkFormat pass_ds = plan.depth_attachment ? plan.depth_attachment->format : VK_FORMAT_UNDEFINED;
  if (t.depth_format != VK_FORMAT_UNDEFINED && t.depth_format != pass_ds)
    return "a pipeline whose depth format differs from the pass's";
  if (t.stencil_format != VK_FORMAT_UNDEFINED && t.stencil_format != pass_ds)
    return "a pipeline whose stencil format differs from the pass's";
  if (t.depth_format == VK_FORMAT_UNDEFINED && t.stencil_format == VK_FORMAT_UNDEFINED && pass_ds != VK_FORMAT_UNDEFINED)
    return "a pipeline without the pass's depth/stencil attachment";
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
  if (s.template_push_descriptors)
    return "push descriptors with an update template for another bind point or of acceleration structures";

  reason = resolve_draw_state(p, s.dynamic, &draw.state);
  if (reason.empty()) reason = draw_state_unsupported_reason(draw.state, plan.color_attachments.size());
  if (reason.empty()) reason = draw_pass_unsupported_reason(draw.state, plan);
  if (!reason.empty()) return reason;
  for (const VkVertexInputBindingDescription& b : draw.state.vertex_bindings) {
    if (b.binding >= s.vertex_buffers.size() || s.vertex_buffers[b.binding].buffer == VK_NULL_HANDLE)
      return "a draw with vertex binding " + std::to_string(b.binding) + " not bound";
  }
  if (draw.params.indexed && s.index_buffer.buffer == VK_NULL_HANDLE) return "an indexed draw without an index buffer";

  draw.pipeline_handle = s.pipeline_handle;
  draw.pipeline = s.pipeline;
  draw.pipeline_layout = p.layout;
  draw.descriptor_sets = s.descriptor_sets;
  for (const std::vector<const CmdPushDescriptorSetKHR*>& pushes : s.push_descriptor_commands)
    draw.push_descriptors.insert(draw.push_descriptors.end(), pushes.begin(), pushes.end());
  draw.push_constants = s.push_constants;
  draw.vertex_buffers = s.vertex_buffers;
  draw.index_buffer = s.index_buffer;
  return "";
}

bool is_draw(CmdType t) {
  switch (t) {
    case CmdType::CmdDraw:
    case CmdType::CmdDrawIndexed:
    case CmdType::CmdDrawIndirect:
    case CmdType::CmdDrawIndexedIndirect:
    case CmdType::CmdDrawIndirectCount:
    case CmdType::CmdDrawIndexedIndirectCount:
    case CmdType::CmdDrawMultiEXT:
    case CmdType::CmdDrawMultiIndexedEXT: return true;
    default: return false;
  }
}

template <typename IndirectCommand>
DrawParameters indirect_parameters(const IndirectCommand& c, bool indexed) {
  DrawParameters d;
  d.indirect = true;
  d.indexed = indexed;
  d.indirect_buffer = c.buffer;
  d.indirect_offset = c.offset;
  d.draw_count = c.drawCount;
  d.indirect_stride = c.stride;
  return d;
}

template <typename IndirectCountCommand>
DrawParameters indirect_count_parameters(const IndirectCountCommand& c, bool indexed) {
  DrawParameters d;
  d.indirect = true;
  d.indexed = indexed;
  d.indirect_buffer = c.buffer;
  d.indirect_offset = c.offset;
  d.draw_count = c.maxDrawCount;
  d.indirect_stride = c.stride;
  d.count_buffer = c.countBuffer;
  d.count_offset = c.countBufferOffset;
  return d;
}

// The capture packs pVertexInfo / pIndexInfo (stride = the struct's size).
DrawParameters multi_parameters(const CmdDrawMultiEXT& c) {
  DrawParameters d;
  d.multi = true;
  for (uint32_t i = 0; i < c.drawCount; ++i) {
    DrawParameters call;
    call.count = c.pVertexInfo[i].vertexCount;
    call.first = c.pVertexInfo[i].firstVertex;
    call.instance_count = c.instanceCount;
    call.first_instance = c.firstInstance;
    d.multi_draws.push_back(call);
  }
  return d;
}

DrawParameters multi_indexed_parameters(const CmdDrawMultiIndexedEXT& c) {
  DrawParameters d;
  d.multi = true;
  d.indexed = true;
  for (uint32_t i = 0; i < c.drawCount; ++i) {
    DrawParameters call;
    call.indexed = true;
    call.count = c.pIndexInfo[i].indexCount;
    call.first = c.pIndexInfo[i].firstIndex;
    call.vertex_offset = c.pVertexOffset ? *c.pVertexOffset : c.pIndexInfo[i].vertexOffset;
    call.instance_count = c.instanceCount;
    call.first_instance = c.firstInstance;
    d.multi_draws.push_back(call);
  }
  return d;
}

DrawParameters draw_parameters(const CommandHeader& cmd) {
  switch (cmd.type) {
    case CmdType::CmdDrawIndirect: return indirect_parameters(static_cast<const CmdDrawIndirect&>(cmd), false);
    case CmdType::CmdDrawIndexedIndirect:
      return indirect_parameters(static_cast<const CmdDrawIndexedIndirect&>(cmd), true);
    case CmdType::CmdDrawIndirectCount:
      return indirect_count_parameters(static_cast<const CmdDrawIndirectCount&>(cmd), false);
    case CmdType::CmdDrawIndexedIndirectCount:
      return indirect_count_parameters(static_cast<const CmdDrawIndexedIndirectCount&>(cmd), true);
    case CmdType::CmdDrawMultiEXT: return multi_parameters(static_cast<const CmdDrawMultiEXT&>(cmd));
    case CmdType::CmdDrawMultiIndexedEXT: return multi_indexed_parameters(static_cast<const CmdDrawMultiIndexedEXT&>(cmd));
    default: break;
  }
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

// One command inside the pass (a draw or a state command): applied to `state`, draws
// snapshotted into the plan. Returns the reason the pass cannot be planned, or "".
std::string plan_pass_command(const ObjectTracker& objects, const CommandHeader& cmd, size_t index,
                              GraphicsState& state, RenderPassPlan& plan) {
  // Parallel API commands were resolved at submit (layer/parallel); they draw nothing.
  if (is_layer_only_command(cmd.type)) return "";
  if (is_draw(cmd.type)) {
    PlannedDraw draw;
    draw.command = &cmd;
    draw.command_index = index;
    draw.params = draw_parameters(cmd);
    std::string reason = snapshot_draw(state, plan, draw);
    if (!reason.empty()) return reason;
    plan.draws.push_back(std::move(draw));
    return "";
  }
  if (cmd.type == CmdType::CmdClearAttachments) {
    plan.clears.push_back({static_cast<const CmdClearAttachments*>(&cmd), plan.draws.size()});
    return "";
  }
  if (is_query_command(cmd.type)) {
    std::string reason = query_unsupported_reason(objects, cmd);
    if (reason.empty()) plan.queries.push_back({&cmd, plan.draws.size()});
    return reason;
  }
  if (!allowed_in_pass(cmd.type)) return std::string(cmd_type_name(cmd.type)) + " inside the render pass";
  if (apply_state_command(objects, cmd, state) != StateCommandKind::graphics)
    return std::string(cmd_type_name(cmd.type)) + " for another bind point inside the render pass";
  return "";
}

// The secondaries of a vkCmdExecuteCommands inside the pass, walked as if their commands
// were inline: each starts with undefined state (nothing is inherited) and its draws take
// the position `index` of the vkCmdExecuteCommands in the primary list.
std::string plan_secondaries(const ObjectTracker& objects, const CmdExecuteCommands& execute, size_t index,
                             RenderPassPlan& plan) {
  for (uint32_t i = 0; i < execute.commandBufferCount; ++i) {
    const CommandBufferState* secondary = find_command_buffer(execute.pCommandBuffers[i]);
    if (!secondary || secondary->state != RecordingState::executable)
      return "a secondary command buffer that is not executable";
    GraphicsState state;
    for (const CommandHeader* c = secondary->recorder.first(); c; c = c->next) {
      if (c->type == CmdType::CmdExecuteCommands) return "vkCmdExecuteCommands inside a secondary command buffer";
      std::string reason = plan_pass_command(objects, *c, index, state, plan);
      if (!reason.empty()) return reason + " (in a secondary command buffer)";
    }
  }
  return "";
}

}  // namespace

RenderPassPlanResult plan_render_pass(const ObjectTracker& objects, const CommandRecorder& list,
                                      const CommandHeader* begin) {
  if (!begin || !is_begin(begin->type)) return unsupported("not a render pass begin command");

  // State set earlier in the command buffer, also inside earlier passes, still holds.
  GraphicsState state;
  size_t index = 0;
  const CommandHeader* cmd = list.first();
  // Queries begun and not yet ended (a query begins and ends in one command buffer).
  std::set<QueryRef> active_queries;
  for (; cmd && cmd != begin; cmd = cmd->next, ++index) {
    switch (cmd->type) {
      case CmdType::CmdExecuteCommands: state = GraphicsState{}; break;  // undefined afterwards
      case CmdType::CmdBeginQuery: active_queries.insert(query_of<CmdBeginQuery>(*cmd)); break;
      case CmdType::CmdBeginQueryIndexedEXT: active_queries.insert(query_of<CmdBeginQueryIndexedEXT>(*cmd)); break;
      case CmdType::CmdEndQuery: active_queries.erase(query_of<CmdEndQuery>(*cmd)); break;
      case CmdType::CmdEndQueryIndexedEXT: active_queries.erase(query_of<CmdEndQueryIndexedEXT>(*cmd)); break;
      default: apply_state_command(objects, *cmd, state);
    }
  }
  if (!cmd) return unsupported("the begin command is not in the command list");
  // The driver counts for a query it began only what it renders itself.
  if (!active_queries.empty()) return unsupported("a query begun before the render pass is active in it");

  RenderPassPlan plan;
  plan.begin_command = begin;
  plan.begin_index = index;
  plan.anisotropic_samplers = objects.samplers.anisotropy();
  std::string reason = plan_attachments(objects, plan);
  if (!reason.empty()) return unsupported(reason);

  for (cmd = begin->next, ++index; cmd; cmd = cmd->next, ++index) {
    if (ends(plan, cmd->type)) break;
    if (cmd->type == CmdType::CmdExecuteCommands) {
      reason = plan_secondaries(objects, static_cast<const CmdExecuteCommands&>(*cmd), index, plan);
      if (!reason.empty()) return unsupported(reason);
      state = GraphicsState{};  // the primary's state is undefined after vkCmdExecuteCommands
      continue;
    }
    reason = plan_pass_command(objects, *cmd, index, state, plan);
    if (!reason.empty()) return unsupported(reason);
    if (!is_draw(cmd->type) && cmd->type != CmdType::CmdClearAttachments && !is_layer_only_command(cmd->type) &&
        !is_query_command(cmd->type))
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
