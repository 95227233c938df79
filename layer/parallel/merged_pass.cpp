// merge_parallel_contexts (merged_pass.h): the shape rules, then the merged list.
#include "parallel/merged_pass.h"

#include <cstring>
#include <unordered_map>

#include "capture/command_kinds.h"
#include "capture/command_recorder.h"
#include "common/log.h"

namespace pom {
namespace {

struct ContextShape {
  // Its render pass instances, in order (none for a context without work).
  std::vector<const CommandHeader*> begins, ends;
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
    const bool inside = shape->begins.size() > shape->ends.size();
    if (inside) {
      if (ends_render_pass_begun_by(shape->begins.back()->type, c->type)) shape->ends.push_back(c);
      else if (!allowed_inside_pass(c->type)) return std::string(cmd_type_name(c->type)) + " inside the render pass instance";
      continue;
    }
    if (is_render_pass_begin(c->type)) {
      shape->begins.push_back(c);
    } else if (is_layer_only_command(c->type)) {
      sync_outside = true;
    } else if (!is_state_command(c->type)) {
      other_outside = true;
    }
  }
  if (shape->begins.size() > shape->ends.size()) return "a render pass instance that does not end in its command buffer";
  if (sync_outside && (!shape->begins.empty() || other_outside))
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
  const ContextShape* leader = nullptr;  // the first context with render pass instances
  size_t first_with_pass = 0;
  for (size_t c = 0; c < contexts.size(); ++c) {
    std::string rule = analyse_context(*contexts[c], built.sync_in_secondary[c], &shapes[c]);
    if (rule.empty() && leader && !shapes[c].begins.empty()) {
      if (shapes[c].begins.size() != leader->begins.size()) {
        rule = std::to_string(shapes[c].begins.size()) + " render pass instances, context " +
               std::to_string(first_with_pass) + " " + std::to_string(leader->begins.size());
      } else {
        for (size_t k = 0; k < leader->begins.size() && rule.empty(); ++k)
          if (!same_render_pass_instance(*leader->begins[k], *shapes[c].begins[k]))
            rule = "render pass instance " + std::to_string(k) + " other than context " +
                   std::to_string(first_with_pass) + "'s";
      }
    }
    if (!rule.empty()) {
      *broken_rule = "context " + std::to_string(c) + ": " + rule;
      return VK_ERROR_FEATURE_NOT_PRESENT;
    }
    if (!shapes[c].begins.empty() && !leader) {
      leader = &shapes[c];
      first_with_pass = c;
    }
  }
  // The instance each work command lies in (add_instance_boundaries() made the schedule
  // run every instance's work before the next instance's).
  std::unordered_map<const CommandHeader*, size_t> instance_of;
  for (size_t c = 0; c < contexts.size(); ++c) {
    size_t k = 0;
    for (const CommandHeader* cmd = contexts[c]->first(); cmd && k < shapes[c].ends.size(); cmd = cmd->next) {
      instance_of[cmd] = k;
      if (cmd == shapes[c].ends[k]) ++k;
    }
  }

  if (info) info->program = built.program;
  MergedListWriter writer(*out);
  const size_t instances = leader ? leader->begins.size() : 0;
  for (size_t c = 0; c < contexts.size(); ++c)
    writer.append_range(contexts[c]->first(), shapes[c].begins.empty() ? nullptr : shapes[c].begins[0]);
  for (size_t k = 0; k < instances; ++k) {
    if (k > 0) {
      // Between two instances each context's own commands, with its own state.
      for (size_t c = 0; c < contexts.size(); ++c) {
        if (shapes[c].begins.empty()) continue;
        writer.append_state_before(*contexts[c], shapes[c].ends[k - 1]);
        writer.append_range(shapes[c].ends[k - 1]->next, shapes[c].begins[k]);
      }
    }
    writer.append(*leader->begins[k]);
    size_t current = contexts.size();  // no context's state recorded in this instance yet
    const CommandHeader* last_work = nullptr;  // the current context's last work command
    std::string order;  // "context.draw" in merged order, for the debug log
    for (const seq::ScheduledItem& scheduled : schedule.order) {
      const seq::SequenceItem& item = resolution.contexts[scheduled.ctx][scheduled.item];
      if (item.kind != seq::ItemKind::work) continue;
      const CommandHeader* work = built.work[scheduled.ctx][item.value];
      const auto it = instance_of.find(work);
      if (it == instance_of.end() || it->second != k) continue;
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
    writer.append(*leader->ends[k]);
    POM_LOG_DEBUG("merged draw order of instance %zu (context.draw):%s", k, order.c_str());
  }
  for (size_t c = 0; c < contexts.size(); ++c) {
    if (shapes[c].ends.empty() || !shapes[c].ends.back()->next) continue;
    // What follows the pass expects the context's own state, not the last context's.
    writer.append_state_before(*contexts[c], shapes[c].ends.back());
    writer.append_range(shapes[c].ends.back()->next, nullptr);
  }
  return out->error();
}

}  // namespace pom
