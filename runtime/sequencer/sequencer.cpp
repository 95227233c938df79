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

}  // namespace pom::seq
