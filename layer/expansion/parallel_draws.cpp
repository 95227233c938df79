// Block-granular scheduling of a merged pass (parallel_draws.h).
#include "expansion/parallel_draws.h"

#include <map>

namespace pom::expansion {

std::string block_granular_refusal(const RenderPassPlan& plan, const MergedPassInfo& info, const Settings& settings) {
  // Blocks are Pomegranate's distribution unit; the comparison architectures route
  // pieces by screen position, where a context's blocks do not exist.
  if (settings.architecture != distribution::Architecture::pomegranate)
    return "the architecture is not Pomegranate's";
  // A clear inside the pass is a work operation too, but runs on the machine's memory
  // between runs, not as blocks of primitives.
  if (!plan.clears.empty()) return "vkCmdClearAttachments inside the merged pass";
  // Queries count per draw range, which interleaved blocks do not have (the merged pass
  // refuses queries in contexts today; this keeps the block path honest if that changes).
  if (!plan.queries.empty()) return "queries inside the merged pass";
  if (plan.draws.empty()) return "no draws";
  if (info.program.contexts.size() != info.contexts) return "no program for the merged pass";
  for (const PlannedDraw& d : plan.draws) {
    const auto it = info.work_of_command.find(d.command_index);
    if (it == info.work_of_command.end()) return "a draw of the pass is not a context's work";
    const MergedPassInfo::WorkRef& w = it->second;
    if (w.ctx >= info.program.contexts.size() || w.op >= info.program.contexts[w.ctx].size() ||
        info.program.contexts[w.ctx][w.op].kind != seq::OpKind::work)
      return "a draw's work operation is not in the program";
  }
  return "";
}

std::vector<MergedPassInfo::WorkRef> work_of_draws(const RenderPassPlan& plan, const MergedPassInfo& info) {
  std::vector<MergedPassInfo::WorkRef> out;
  out.reserve(plan.draws.size());
  for (const PlannedDraw& d : plan.draws) out.push_back(info.work_of_command.at(d.command_index));
  return out;
}

BlockSchedule schedule_blocks(const MergedPassInfo& info, const std::vector<MergedPassInfo::WorkRef>& work,
                              const std::vector<uint32_t>& blocks_of_draw, uint32_t pipelines) {
  BlockSchedule out;
  seq::ParallelProgram program = info.program;
  for (auto& ops : program.contexts)
    for (seq::ContextOp& op : ops)
      if (op.kind == seq::OpKind::work) op.blocks = 0;
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> draw_of;  // (ctx, work ordinal) -> plan draw
  for (size_t k = 0; k < work.size(); ++k) {
    program.contexts[work[k].ctx][work[k].op].blocks = blocks_of_draw[k];
    draw_of[{work[k].ctx, work[k].work}] = static_cast<uint32_t>(k);
  }
  const seq::Resolution resolution = seq::resolve_parallel_api(program);
  if (!resolution.ok) {
    // The same program resolved at submit; block counts cannot make it deadlock.
    out.error = "the block-granular program did not resolve: " + resolution.error;
    return out;
  }
  const seq::Schedule schedule = seq::run_sequencer(resolution, {pipelines});
  if (!schedule.ok) {
    out.error = "the sequencer failed at block granularity: " + schedule.error;
    return out;
  }
  out.stats = schedule.stats;
  out.executed = seq::executed_blocks(program, resolution, schedule);
  for (const seq::ExecutedBlocks& e : out.executed) {
    const auto it = draw_of.find({e.ctx, e.work});
    if (it == draw_of.end()) {
      out.error = "the sequencer executed blocks of a work operation without a draw";
      return out;
    }
    out.draw_of_run.push_back(it->second);
  }
  return out;
}

}  // namespace pom::expansion
