// build_parallel_program and the deadlock description (parallel_program.h).
#include "parallel/parallel_program.h"

#include <unordered_map>

#include "capture/command_kinds.h"
#include "capture/command_recorder.h"
#include "layer_state.h"

namespace pom {
namespace {

class ProgramBuilder {
 public:
  ProgramBuilder(const ParallelApiObjects& objects, size_t contexts) : objects_(objects) {
    out_.program.contexts.resize(contexts);
    out_.op_commands.resize(contexts);
    out_.work.resize(contexts);
    out_.sync_in_secondary.assign(contexts, false);
    out_.pass_ends.resize(contexts);
    pass_begin_.assign(contexts, nullptr);
  }

  void add_list(uint32_t context, const CommandRecorder& list, int depth) {
    for (const CommandHeader* c = list.first(); c; c = c->next) {
      if (depth == 0 && is_render_pass_begin(c->type)) pass_begin_[context] = c;
      if (depth == 0 && pass_begin_[context] && ends_render_pass_begun_by(pass_begin_[context]->type, c->type)) {
        out_.pass_ends[context].push_back({c, out_.program.contexts[context].size()});
        pass_begin_[context] = nullptr;
      }
      if (c->type == CmdType::CmdExecuteCommands) {
        const auto& execute = static_cast<const CmdExecuteCommands&>(*c);
        for (uint32_t i = 0; i < execute.commandBufferCount && depth == 0; ++i) {
          // A secondary that is not executable fails at replay, with its own log line.
          const CommandBufferState* secondary = find_command_buffer(execute.pCommandBuffers[i]);
          if (secondary && secondary->state == RecordingState::executable) add_list(context, secondary->recorder, 1);
        }
        continue;
      }
      if (is_draw_command(c->type) || c->type == CmdType::CmdClearAttachments) {
        add_op(context, {seq::OpKind::work, 0, 1}, c);
        out_.work[context].push_back(c);
      } else if (c->type == CmdType::CmdGraphicsBarrierPOM) {
        add_sync(context, seq::OpKind::barrier, barrier_index(static_cast<const CmdGraphicsBarrierPOM&>(*c).barrier),
                 c, depth);
      } else if (c->type == CmdType::CmdGraphicsSemaphorePPOM) {
        add_sync(context, seq::OpKind::semaphore_p,
                 semaphore_index(static_cast<const CmdGraphicsSemaphorePPOM&>(*c).semaphore), c, depth);
      } else if (c->type == CmdType::CmdGraphicsSemaphoreVPOM) {
        add_sync(context, seq::OpKind::semaphore_v,
                 semaphore_index(static_cast<const CmdGraphicsSemaphoreVPOM&>(*c).semaphore), c, depth);
      }
    }
  }

  ParallelProgramFromCommands take() { return std::move(out_); }

 private:
  static constexpr uint32_t kUnknown = UINT32_MAX;

  void add_op(uint32_t context, seq::ContextOp op, const CommandHeader* c) {
    out_.program.contexts[context].push_back(op);
    out_.op_commands[context].push_back(c);
  }

  void add_sync(uint32_t context, seq::OpKind kind, uint32_t object, const CommandHeader* c, int depth) {
    if (object == kUnknown) {
      if (out_.error.empty())
        out_.error = std::string(cmd_type_name(c->type)) + " in context " + std::to_string(context) +
                     " names an object that does not exist (destroyed, or never created)";
      return;
    }
    if (depth > 0) out_.sync_in_secondary[context] = true;
    add_op(context, {kind, object, 0}, c);
  }

  uint32_t barrier_index(VkGraphicsBarrierPOM handle) {
    auto it = barrier_indices_.find(handle);
    if (it != barrier_indices_.end()) return it->second;
    std::shared_ptr<const GraphicsSyncObjectState> state = objects_.barriers.find(handle);
    if (!state) return kUnknown;
    const uint32_t index = static_cast<uint32_t>(out_.barriers.size());
    out_.barriers.push_back(handle);
    out_.barrier_states.push_back(state);
    out_.program.barrier_counts.push_back(state->count);
    barrier_indices_[handle] = index;
    return index;
  }

  uint32_t semaphore_index(VkGraphicsSemaphorePOM handle) {
    auto it = semaphore_indices_.find(handle);
    if (it != semaphore_indices_.end()) return it->second;
    std::shared_ptr<const GraphicsSyncObjectState> state = objects_.semaphores.find(handle);
    if (!state) return kUnknown;
    const uint32_t index = static_cast<uint32_t>(out_.semaphores.size());
    out_.semaphores.push_back(handle);
    out_.semaphore_states.push_back(state);
    out_.program.semaphore_initial.push_back(state->count);
    semaphore_indices_[handle] = index;
    return index;
  }

  const ParallelApiObjects& objects_;
  ParallelProgramFromCommands out_;
  std::vector<const CommandHeader*> pass_begin_;  // per context: the open instance's begin
  std::unordered_map<VkGraphicsBarrierPOM, uint32_t> barrier_indices_;
  std::unordered_map<VkGraphicsSemaphorePOM, uint32_t> semaphore_indices_;
};

}  // namespace

ParallelProgramFromCommands build_parallel_program(const ParallelApiObjects& objects,
                                                   const std::vector<std::vector<const CommandRecorder*>>& contexts) {
  ProgramBuilder builder(objects, contexts.size());
  for (uint32_t c = 0; c < contexts.size(); ++c)
    for (const CommandRecorder* list : contexts[c]) builder.add_list(c, *list, 0);
  return builder.take();
}

std::string add_instance_boundaries(ParallelProgramFromCommands* built) {
  size_t instances = 0, participants = 0, first = 0;
  for (size_t c = 0; c < built->pass_ends.size(); ++c) {
    const size_t k = built->pass_ends[c].size();
    if (k == 0) continue;  // a context without work takes no part
    if (participants == 0) {
      instances = k;
      first = c;
    } else if (k != instances) {
      return "context " + std::to_string(c) + " holds " + std::to_string(k) + " render pass instances, context " +
             std::to_string(first) + " " + std::to_string(instances);
    }
    ++participants;
  }
  for (size_t k = 0; k + 1 < instances; ++k) {
    const uint32_t barrier = static_cast<uint32_t>(built->program.barrier_counts.size());
    built->program.barrier_counts.push_back(static_cast<uint32_t>(participants));
    built->barriers.push_back(VK_NULL_HANDLE);
    built->barrier_states.push_back(nullptr);
    ++built->instance_barriers;
    for (size_t c = 0; c < built->pass_ends.size(); ++c) {
      if (built->pass_ends[c].empty()) continue;
      // Earlier insertions moved this end by k operations.
      const ParallelProgramFromCommands::PassEnd& end = built->pass_ends[c][k];
      const size_t at = end.ops_before + k;
      built->program.contexts[c].insert(built->program.contexts[c].begin() + at, {seq::OpKind::barrier, barrier, 0});
      built->op_commands[c].insert(built->op_commands[c].begin() + at, end.command);
    }
  }
  return "";
}

bool has_no_synchronisation(const ParallelProgramFromCommands& built) {
  for (const std::vector<seq::ContextOp>& ops : built.program.contexts)
    for (const seq::ContextOp& op : ops)
      if (op.kind != seq::OpKind::work) return false;
  return true;
}

std::string describe_resolution_failure(const ParallelProgramFromCommands& built, const seq::Resolution& resolution,
                                        const std::vector<std::string>& context_names) {
  if (resolution.blocked.empty()) return resolution.error;  // not a deadlock: the resolver's own words
  std::string text = "the contexts can never make progress:";
  for (const seq::BlockedContext& b : resolution.blocked) {
    const CommandHeader* command = built.op_commands[b.context][b.op];
    text += " " + context_names[b.context] + " waits in " + cmd_type_name(command->type) + " on ";
    if (b.kind == seq::OpKind::barrier) {
      text += describe_graphics_barrier(built.barriers[b.object], built.barrier_states[b.object].get()) + " (" +
              std::to_string(b.arrived) + " of " + std::to_string(built.program.barrier_counts[b.object]) +
              " contexts arrived);";
    } else {
      text += describe_graphics_semaphore(built.semaphores[b.object], built.semaphore_states[b.object].get()) +
              ", which no V will release;";
    }
  }
  return text;
}

}  // namespace pom
