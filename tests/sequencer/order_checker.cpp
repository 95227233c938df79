// The independent block-order checker (order_checker.h).
#include "order_checker.h"

#include <sstream>

namespace pomtest {
namespace {

using pom::seq::ContextOp;
using pom::seq::OpKind;
using pom::seq::ParallelProgram;

// The API's state while contexts run: where each context is, the semaphore counts and
// the barriers' current generations.
class Replay {
 public:
  explicit Replay(const ParallelProgram& p)
      : program_(p),
        contexts_(p.contexts.size()),
        counts_(p.semaphore_initial.begin(), p.semaphore_initial.end()),
        barriers_(p.barrier_counts.size()) {}

  // Passes every operation that can be passed, in every context, until nothing moves.
  // With `free_work`, work operations pass too (for the deadlock question).
  void settle(bool free_work) {
    for (bool moved = true; moved;) {
      moved = false;
      for (uint32_t c = 0; c < contexts_.size(); ++c) moved |= advance(c, free_work);
    }
  }

  bool finished(uint32_t c) const { return contexts_[c].pc >= program_.contexts[c].size(); }

  // Runs blocks of context c's current work operation; "" or the violation.
  std::string run(const BlockRun& r) {
    if (r.ctx >= contexts_.size()) return "no context " + std::to_string(r.ctx);
    Context& s = contexts_[r.ctx];
    const auto& ops = program_.contexts[r.ctx];
    std::ostringstream why;
    why << "context " << r.ctx << " draw " << r.work << " blocks " << r.first_block << ".."
        << r.first_block + r.blocks << ": ";
    if (r.blocks == 0) return why.str() + "an empty run";
    if (finished(r.ctx)) return why.str() + "the context has nothing left to run";
    const ContextOp& op = ops[s.pc];
    if (op.kind != OpKind::work) {
      why << "runs while the context has not passed its op " << s.pc << " ("
          << (op.kind == OpKind::barrier ? "barrier " : op.kind == OpKind::semaphore_p ? "P on semaphore " : "V on semaphore ")
          << op.object << ")";
      return why.str();
    }
    if (s.work != r.work) {
      why << "out of program order: the context is at draw " << s.work;
      return why.str();
    }
    if (s.blocks != r.first_block) {
      why << "out of order: block " << s.blocks << " is next";
      return why.str();
    }
    if (s.blocks + r.blocks > op.blocks) {
      why << "the draw has only " << op.blocks << " blocks";
      return why.str();
    }
    s.blocks += r.blocks;
    return "";
  }

  std::string describe(uint32_t c) const {
    const Context& s = contexts_[c];
    const ContextOp& op = program_.contexts[c][s.pc];
    std::ostringstream o;
    o << "context " << c << " stops at op " << s.pc << " ("
      << (op.kind == OpKind::work ? "work" : op.kind == OpKind::barrier ? "barrier" : "semaphore") << " " << op.object
      << ")";
    return o.str();
  }

 private:
  struct Context {
    size_t pc = 0;
    uint32_t work = 0;    // ordinal of the work op at or after pc
    uint32_t blocks = 0;  // blocks of the current work op that ran
    bool at_barrier = false;
    uint32_t generation = 0;  // the barrier generation it joined
  };
  struct Barrier {
    uint32_t generation = 0;
    uint32_t arrived = 0;  // in the current generation
  };

  bool advance(uint32_t c, bool free_work) {
    Context& s = contexts_[c];
    const auto& ops = program_.contexts[c];
    bool moved = false;
    while (s.pc < ops.size()) {
      const ContextOp& op = ops[s.pc];
      if (op.kind == OpKind::work) {
        if (!free_work && s.blocks < op.blocks) break;
        ++s.work;
        s.blocks = 0;
      } else if (op.kind == OpKind::semaphore_v) {
        ++counts_[op.object];
      } else if (op.kind == OpKind::semaphore_p) {
        if (counts_[op.object] == 0) break;
        --counts_[op.object];
      } else {
        Barrier& b = barriers_[op.object];
        if (!s.at_barrier) {
          s.at_barrier = true;
          s.generation = b.generation;
          moved = true;
          if (++b.arrived == program_.barrier_counts[op.object]) {
            ++b.generation;
            b.arrived = 0;
          }
        }
        if (b.generation == s.generation) break;  // its generation is not complete yet
        s.at_barrier = false;
      }
      ++s.pc;
      moved = true;
    }
    return moved;
  }

  const ParallelProgram& program_;
  std::vector<Context> contexts_;
  std::vector<uint64_t> counts_;
  std::vector<Barrier> barriers_;
};

bool objects_exist(const ParallelProgram& p) {
  for (const auto& ops : p.contexts)
    for (const ContextOp& op : ops) {
      if (op.kind == OpKind::barrier && (op.object >= p.barrier_counts.size() || p.barrier_counts[op.object] == 0))
        return false;
      if ((op.kind == OpKind::semaphore_p || op.kind == OpKind::semaphore_v) && op.object >= p.semaphore_initial.size())
        return false;
    }
  return true;
}

}  // namespace

std::string check_block_order(const ParallelProgram& program, const std::vector<BlockRun>& order) {
  if (!objects_exist(program)) return "the program names a barrier or semaphore that does not exist";
  Replay replay(program);
  replay.settle(false);
  for (size_t i = 0; i < order.size(); ++i) {
    std::string bad = replay.run(order[i]);
    if (!bad.empty()) return "at run " + std::to_string(i) + ": " + bad;
    replay.settle(false);
  }
  for (uint32_t c = 0; c < program.contexts.size(); ++c)
    if (!replay.finished(c)) return "after the last run: " + replay.describe(c);
  return "";
}

std::vector<uint32_t> stuck_contexts(const ParallelProgram& program) {
  std::vector<uint32_t> stuck;
  if (!objects_exist(program)) return stuck;
  Replay replay(program);
  replay.settle(true);
  for (uint32_t c = 0; c < program.contexts.size(); ++c)
    if (!replay.finished(c)) stuck.push_back(c);
  return stuck;
}

}  // namespace pomtest
