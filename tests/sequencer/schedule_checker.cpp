// The independent schedule checker (schedule_checker.h).
#include "schedule_checker.h"

#include <map>
#include <sstream>
#include <vector>

namespace pomtest {

using namespace pom::seq;

std::string check_schedule(const ParallelProgram& program, const Resolution& resolution, const Schedule& schedule) {
  const size_t n = program.contexts.size();
  std::vector<uint32_t> next(n, 0);
  std::vector<uint32_t> blocks_seen(n, 0);
  std::vector<int64_t> semaphore(program.semaphore_initial.begin(), program.semaphore_initial.end());
  // Barrier generations: the g-th execution of barrier b by a context belongs to generation g.
  std::vector<std::vector<uint32_t>> barrier_execs(n, std::vector<uint32_t>(program.barrier_counts.size(), 0));
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> arrivals;  // (barrier, generation) -> count
  std::vector<std::map<uint32_t, uint32_t>> op_generation(n);  // context -> op -> generation

  for (size_t pos = 0; pos < schedule.order.size(); ++pos) {
    const ScheduledItem& s = schedule.order[pos];
    std::ostringstream where;
    where << "at schedule position " << pos << " (context " << s.ctx << ", item " << s.item << "): ";
    if (s.ctx >= n) return where.str() + "no such context";
    if (s.item != next[s.ctx]) return where.str() + "out of program order";
    ++next[s.ctx];
    const SequenceItem& item = resolution.contexts[s.ctx][s.item];
    const bool marker = item.kind == ItemKind::arrive || item.kind == ItemKind::depart;
    const ContextOp* op = marker ? &program.contexts[s.ctx][item.op] : nullptr;
    if (item.kind == ItemKind::work) {
      if (item.value != blocks_seen[s.ctx]++) return where.str() + "block out of order";
    } else if (op && op->kind == OpKind::semaphore_v && item.kind == ItemKind::arrive) {
      ++semaphore[op->object];
    } else if (op && op->kind == OpKind::semaphore_p && item.kind == ItemKind::depart) {
      if (semaphore[op->object] <= 0) return where.str() + "P passes semaphore " + std::to_string(op->object) + " at count 0";
      --semaphore[op->object];
    } else if (op && op->kind == OpKind::barrier && item.kind == ItemKind::arrive) {
      uint32_t g = barrier_execs[s.ctx][op->object]++;
      op_generation[s.ctx][item.op] = g;
      ++arrivals[{op->object, g}];
    } else if (op && op->kind == OpKind::barrier && item.kind == ItemKind::depart) {
      uint32_t g = op_generation[s.ctx][item.op];
      if (arrivals[{op->object, g}] < program.barrier_counts[op->object]) {
        return where.str() + "passes barrier " + std::to_string(op->object) + " generation " + std::to_string(g) +
               " before all " + std::to_string(program.barrier_counts[op->object]) + " contexts arrived";
      }
    }
  }
  for (size_t c = 0; c < n; ++c) {
    if (next[c] != resolution.contexts[c].size()) return "context " + std::to_string(c) + " not fully scheduled";
    uint32_t expected_blocks = 0;
    for (const ContextOp& op : program.contexts[c])
      if (op.kind == OpKind::work) expected_blocks += op.blocks;
    if (blocks_seen[c] != expected_blocks) return "context " + std::to_string(c) + " lost blocks";
  }
  return "";
}

}  // namespace pomtest
