// merge_parallel_contexts (merged_pass.h): the shape rules, then the merged list.
#include "parallel/merged_pass.h"

#include <cstring>

#include "capture/command_kinds.h"
#include "capture/command_recorder.h"
#include "common/log.h"

namespace pom {
namespace {

struct ContextShape {
  const CommandHeader* begin = nullptr;  // its render pass instance, or nullptr
  const CommandHeader* end = nullptr;
};

bool allowed_inside_pass(CmdType type) {
  return is_state_command(type) || is_draw_command(type) || type == CmdType::CmdClearAttachments ||
         is_layer_only_command(type);
}

// Rules 1-3 for one context; the broken rule, or "".
std::string analyse_context(const CommandRecorder& list, bool sync_in_secondary, ContextShape* shape) {
  if (sync_in_secondary) return "a parallel API command inside a secondary command buffer";
  bool sync_outside = false, other_outside = false;
  for (const CommandHeader* c = list.first(); c; c = c->next) {
    const bool inside = shape->begin && !shape->end;
    if (inside) {
      if (ends_render_pass_begun_by(shape->begin->type, c->type)) shape->end = c;
      else if (!allowed_inside_pass(c->type)) return std::string(cmd_type_name(c->type)) + " inside the render pass instance";
      continue;
    }
    if (is_render_pass_begin(c->type)) {
      if (shape->begin) return "more than one render pass instance in a context";
      shape->begin = c;
    } else if (is_layer_only_command(c->type)) {
      sync_outside = true;
    } else if (!is_state_command(c->type)) {
      other_outside = true;
    }
  }
  if (shape->begin && !shape->end) return "a render pass instance that does not end in its command buffer";
  if (sync_outside && (shape->begin || other_outside))
    return "a parallel API command outside the render pass instance";
  return "";
}

bool same_rect(const VkRect2D& a, const VkRect2D& b) {
  return a.offset.x == b.offset.x && a.offset.y == b.offset.y && a.extent.width == b.extent.width &&
         a.extent.height == b.extent.height;
}

bool same_pass_begin(const VkRenderPassBeginInfo& a, const VkRenderPassBeginInfo& b) {
  return a.renderPass == b.renderPass && a.framebuffer == b.framebuffer && same_rect(a.renderArea, b.renderArea);
}

bool same_attachment(const VkRenderingAttachmentInfo* a, const VkRenderingAttachmentInfo* b) {
  if (!a || !b) return !a && !b;
  return a->imageView == b->imageView && a->imageLayout == b->imageLayout;
}

bool same_rendering(const VkRenderingInfo& a, const VkRenderingInfo& b) {
  if (!same_rect(a.renderArea, b.renderArea) || a.layerCount != b.layerCount || a.viewMask != b.viewMask ||
      a.colorAttachmentCount != b.colorAttachmentCount)
    return false;
  for (uint32_t i = 0; i < a.colorAttachmentCount; ++i)
    if (!same_attachment(&a.pColorAttachments[i], &b.pColorAttachments[i])) return false;
  return same_attachment(a.pDepthAttachment, b.pDepthAttachment) &&
         same_attachment(a.pStencilAttachment, b.pStencilAttachment);
}

// Rule 4.
bool same_render_pass_instance(const CommandHeader& a, const CommandHeader& b) {
  if (a.type != b.type) return false;
  switch (a.type) {
    case CmdType::CmdBeginRenderPass:
      return same_pass_begin(*static_cast<const CmdBeginRenderPass&>(a).pRenderPassBegin,
                             *static_cast<const CmdBeginRenderPass&>(b).pRenderPassBegin);
    case CmdType::CmdBeginRenderPass2:
      return same_pass_begin(*static_cast<const CmdBeginRenderPass2&>(a).pRenderPassBegin,
                             *static_cast<const CmdBeginRenderPass2&>(b).pRenderPassBegin);
    case CmdType::CmdBeginRendering:
      return same_rendering(*static_cast<const CmdBeginRendering&>(a).pRenderingInfo,
                            *static_cast<const CmdBeginRendering&>(b).pRenderingInfo);
    default: return false;
  }
}

class MergedListWriter {
 public:
  explicit MergedListWriter(CommandRecorder& out) : out_(out) {}

  void append(const CommandHeader& cmd) {
    CommandHeader* copy = clone_command(out_.arena(), cmd);
    if (!copy) {
      out_.fail(VK_ERROR_OUT_OF_HOST_MEMORY);
      return;
    }
    out_.commit(copy);
  }
  // The commands [first, end) except the parallel API's (already resolved).
  void append_range(const CommandHeader* first, const CommandHeader* end) {
    for (const CommandHeader* c = first; c && c != end; c = c->next)
      if (!is_layer_only_command(c->type)) append(*c);
  }
  // The state commands of `list` before `until`: the state its next command expects.
  void append_state_before(const CommandRecorder& list, const CommandHeader* until) {
    append_state_between(list.first(), until);
  }
  // The state commands in [first, until).
  void append_state_between(const CommandHeader* first, const CommandHeader* until) {
    for (const CommandHeader* c = first; c && c != until; c = c->next)
      if (is_state_command(c->type)) append(*c);
  }

 private:
  CommandRecorder& out_;
};

}  // namespace

VkResult merge_parallel_contexts(const std::vector<const CommandRecorder*>& contexts,
                                 const ParallelProgramFromCommands& built, const seq::Resolution& resolution,
                                 const seq::Schedule& schedule, CommandRecorder* out, std::string* broken_rule,
                                 MergedPassInfo* info) {
  std::vector<ContextShape> shapes(contexts.size());
  const CommandHeader* pass_begin = nullptr;  // the first context's with a pass
  const CommandHeader* pass_end = nullptr;
  size_t first_with_pass = 0;
  for (size_t c = 0; c < contexts.size(); ++c) {
    std::string rule = analyse_context(*contexts[c], built.sync_in_secondary[c], &shapes[c]);
    if (rule.empty() && shapes[c].begin && pass_begin && !same_render_pass_instance(*pass_begin, *shapes[c].begin))
      rule = "a render pass instance other than context " + std::to_string(first_with_pass) + "'s";
    if (!rule.empty()) {
      *broken_rule = "context " + std::to_string(c) + ": " + rule;
      return VK_ERROR_FEATURE_NOT_PRESENT;
    }
    if (shapes[c].begin && !pass_begin) {
      pass_begin = shapes[c].begin;
      pass_end = shapes[c].end;
      first_with_pass = c;
    }
  }

  if (info) info->program = built.program;
  MergedListWriter writer(*out);
  for (size_t c = 0; c < contexts.size(); ++c) writer.append_range(contexts[c]->first(), shapes[c].begin);
  if (pass_begin) {
    writer.append(*pass_begin);
    size_t current = contexts.size();  // no context's state recorded yet
    const CommandHeader* last_work = nullptr;  // the current context's last work command
    std::string order;  // "context.draw" in merged order, for the debug log
    for (const seq::ScheduledItem& scheduled : schedule.order) {
      const seq::SequenceItem& item = resolution.contexts[scheduled.ctx][scheduled.item];
      if (item.kind != seq::ItemKind::work) continue;
      const CommandHeader* work = built.work[scheduled.ctx][item.value];
      if (log_enabled(LogLevel::debug)) order += " " + std::to_string(scheduled.ctx) + "." + std::to_string(item.value);
      // A new context needs all of its state; the same one only what it set since.
      if (scheduled.ctx != current) writer.append_state_before(*contexts[scheduled.ctx], work);
      else writer.append_state_between(last_work->next, work);
      current = scheduled.ctx;
      last_work = work;
      if (info) {
        info->context_of_command[out->count()] = scheduled.ctx;  // the index `work` gets
        info->work_of_command[out->count()] = {scheduled.ctx, item.value, item.op};
      }
      writer.append(*work);
    }
    writer.append(*pass_end);
    POM_LOG_DEBUG("merged draw order (context.draw):%s", order.c_str());
  }
  for (size_t c = 0; c < contexts.size(); ++c) {
    if (!shapes[c].end || !shapes[c].end->next) continue;
    // What follows the pass expects the context's own state, not the last context's.
    writer.append_state_before(*contexts[c], shapes[c].end);
    writer.append_range(shapes[c].end->next, nullptr);
  }
  return out->error();
}

}  // namespace pom
