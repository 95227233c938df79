// The sequencer's scheduling (sequencer.h): round robin over the contexts that can run.
#include "sequencer/sequencer.h"

#include <sstream>

namespace pom::seq {

Schedule run_sequencer(const Resolution& resolution, const SequencerConfig& config) {
  Schedule out;
  if (!resolution.ok) {
    out.error = "cannot sequence an unresolved program: " + resolution.error;
    return out;
  }
  const uint32_t n = static_cast<uint32_t>(resolution.contexts.size());
  const uint32_t budget = config.blocks_per_yield == 0 ? 1 : config.blocks_per_yield;
  std::vector<size_t> next(n, 0);
  std::vector<uint32_t> completed_seq(n, 0);

  auto done = [&](uint32_t c) { return next[c] >= resolution.contexts[c].size(); };
  auto runnable = [&](uint32_t c) {
    if (done(c)) return false;
    const SequenceItem& item = resolution.contexts[c][next[c]];
    return item.kind != ItemKind::await || completed_seq[item.other] >= item.value;
  };

  uint32_t cursor = 0;
  size_t remaining = 0;
  for (const auto& items : resolution.contexts) remaining += items.size();
  out.order.reserve(remaining);
  while (remaining > 0) {
    // The next context after the last one executed that can make progress.
    uint32_t chosen = n;
    for (uint32_t k = 0; k < n; ++k) {
      uint32_t c = (cursor + k) % n;
      if (runnable(c)) {
        chosen = c;
        break;
      }
    }
    if (chosen == n) {
      // Unreachable for a successful resolution: every await follows its advance.
      std::ostringstream msg;
      msg << "no context can run with " << remaining << " items left";
      out.error = msg.str();
      return out;
    }
    ++out.stats.starts;
    ++out.stats.executes;
    out.execute_sequence.push_back(chosen);
    out.execute_begin.push_back(out.order.size());
    uint32_t blocks = 0;
    while (runnable(chosen) && blocks < budget) {
      const SequenceItem& item = resolution.contexts[chosen][next[chosen]];
      if (item.kind == ItemKind::work) ++blocks;
      if (item.kind == ItemKind::advance) {
        completed_seq[chosen] = item.value;
        ++out.stats.advances;
      }
      if (item.kind == ItemKind::await) ++out.stats.awaits;
      out.order.push_back({chosen, static_cast<uint32_t>(next[chosen])});
      ++next[chosen];
      --remaining;
    }
    ++out.stats.yields;
    cursor = (chosen + 1) % n;
  }
  out.ok = true;
  return out;
}

std::vector<ExecutedBlocks> executed_blocks(const ParallelProgram& program, const Resolution& resolution,
                                            const Schedule& schedule) {
  // Per context: the work ordinal and first block index (in the context's block
  // numbering, which counts across its work operations) of each operation.
  std::vector<std::vector<uint32_t>> ordinal(program.contexts.size()), first(program.contexts.size());
  for (size_t c = 0; c < program.contexts.size(); ++c) {
    uint32_t works = 0, blocks = 0;
    for (const ContextOp& op : program.contexts[c]) {
      ordinal[c].push_back(works);
      first[c].push_back(blocks);
      if (op.kind == OpKind::work) {
        ++works;
        blocks += op.blocks;
      }
    }
  }
  std::vector<ExecutedBlocks> out;
  size_t next_execute = 0;
  bool run_open = false;  // the last entry can still grow
  for (size_t i = 0; i < schedule.order.size(); ++i) {
    if (next_execute < schedule.execute_begin.size() && schedule.execute_begin[next_execute] == i) {
      ++next_execute;
      run_open = false;  // a new Execute starts a new run
    }
    const ScheduledItem& s = schedule.order[i];
    const SequenceItem& item = resolution.contexts[s.ctx][s.item];
    if (item.kind != ItemKind::work) continue;
    const uint32_t block = item.value - first[s.ctx][item.op];
    if (run_open && out.back().ctx == s.ctx && out.back().op == item.op &&
        out.back().first_block + out.back().blocks == block) {
      ++out.back().blocks;
      continue;
    }
    out.push_back({s.ctx, ordinal[s.ctx][item.op], item.op, block, 1});
    run_open = true;
  }
  return out;
}

}  // namespace pom::seq
