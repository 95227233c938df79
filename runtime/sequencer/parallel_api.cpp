// Software resolution of barriers and semaphores into sequence points (parallel_api.h).
#include "sequencer/parallel_api.h"

#include <deque>
#include <sstream>

namespace pom::seq {
namespace {

struct SequencePoint {
  uint32_t ctx;
  uint32_t seq;
};

enum class Wait { none, semaphore, barrier, done };

struct ContextState {
  size_t pc = 0;
  uint32_t seq = 0;
  uint32_t blocks = 0;
  Wait wait = Wait::none;
  uint32_t barrier_generation = 0;  // generation it waits to see completed
  uint32_t waiting_op = 0;
};

struct BarrierState {
  uint32_t generation = 0;
  std::vector<SequencePoint> arrived;  // the first n-1 of the current generation
  std::vector<SequencePoint> released; // last arriver's point, per completed generation
};

struct SemaphoreState {
  uint32_t initial_left = 0;
  std::deque<SequencePoint> tokens;  // annotations left by V operations
};

class Resolver {
 public:
  explicit Resolver(const ParallelProgram& p) : program_(p) {}

  Resolution run() {
    if (!validate()) return std::move(out_);
    const size_t n = program_.contexts.size();
    contexts_.assign(n, ContextState{});
    out_.contexts.assign(n, {});
    barriers_.assign(program_.barrier_counts.size(), BarrierState{});
    semaphores_.resize(program_.semaphore_initial.size());
    for (size_t s = 0; s < semaphores_.size(); ++s) semaphores_[s].initial_left = program_.semaphore_initial[s];

    // Round robin over the submit threads until every one is done or none can move.
    for (;;) {
      bool progress = false;
      bool all_done = true;
      for (uint32_t c = 0; c < n; ++c) {
        progress |= step(c);
        all_done &= contexts_[c].wait == Wait::done;
      }
      if (all_done) break;
      if (!progress) {
        report_deadlock();
        return std::move(out_);
      }
    }
    out_.ok = true;
    return std::move(out_);
  }

 private:
  bool validate() {
    for (size_t c = 0; c < program_.contexts.size(); ++c) {
      for (size_t i = 0; i < program_.contexts[c].size(); ++i) {
        const ContextOp& op = program_.contexts[c][i];
        bool bad = (op.kind == OpKind::barrier && op.object >= program_.barrier_counts.size()) ||
                   ((op.kind == OpKind::semaphore_p || op.kind == OpKind::semaphore_v) &&
                    op.object >= program_.semaphore_initial.size());
        if (bad) {
          std::ostringstream msg;
          msg << "context " << c << " op " << i << " names " << (op.kind == OpKind::barrier ? "barrier " : "semaphore ")
              << op.object << ", which does not exist";
          out_.error = msg.str();
          return false;
        }
      }
    }
    for (size_t b = 0; b < program_.barrier_counts.size(); ++b) {
      if (program_.barrier_counts[b] == 0) {
        out_.error = "barrier " + std::to_string(b) + " has a count of 0";
        return false;
      }
    }
    return true;
  }

  void emit(uint32_t c, ItemKind kind, uint32_t other, uint32_t value, uint32_t op) {
    out_.contexts[c].push_back(SequenceItem{kind, other, value, op});
    if (kind == ItemKind::advance) ++out_.advances;
    if (kind == ItemKind::await) ++out_.awaits;
  }

  uint32_t advance(uint32_t c, uint32_t op) {
    ContextState& s = contexts_[c];
    ++s.seq;
    emit(c, ItemKind::advance, c, s.seq, op);
    return s.seq;
  }

  // Runs context c until it blocks or ends; true if it moved.
  bool step(uint32_t c) {
    ContextState& s = contexts_[c];
    if (s.wait == Wait::done) return false;
    bool moved = false;
    if (s.wait == Wait::barrier) {
      const BarrierState& b = barriers_[program_.contexts[c][s.waiting_op].object];
      if (b.generation <= s.barrier_generation) return false;
      const SequencePoint& last = b.released[s.barrier_generation];
      emit(c, ItemKind::await, last.ctx, last.seq, s.waiting_op);
      emit(c, ItemKind::depart, 0, 0, s.waiting_op);
      s.wait = Wait::none;
      ++s.pc;
      moved = true;
    }
    const auto& ops = program_.contexts[c];
    while (s.pc < ops.size()) {
      const uint32_t index = static_cast<uint32_t>(s.pc);
      const ContextOp& op = ops[s.pc];
      switch (op.kind) {
        case OpKind::work:
          for (uint32_t i = 0; i < op.blocks; ++i) emit(c, ItemKind::work, 0, s.blocks++, index);
          break;
        case OpKind::semaphore_v: {
          emit(c, ItemKind::arrive, 0, 0, index);
          uint32_t seq = advance(c, index);
          semaphores_[op.object].tokens.push_back({c, seq});
          emit(c, ItemKind::depart, 0, 0, index);
          break;
        }
        case OpKind::semaphore_p: {
          SemaphoreState& sem = semaphores_[op.object];
          if (sem.initial_left > 0) {
            --sem.initial_left;  // an initial token: nothing to wait for
            emit(c, ItemKind::arrive, 0, 0, index);
          } else if (!sem.tokens.empty()) {
            SequencePoint token = sem.tokens.front();
            sem.tokens.pop_front();
            emit(c, ItemKind::arrive, 0, 0, index);
            emit(c, ItemKind::await, token.ctx, token.seq, index);
          } else {
            s.wait = Wait::semaphore;
            s.waiting_op = index;
            return moved;
          }
          emit(c, ItemKind::depart, 0, 0, index);
          s.wait = Wait::none;
          break;
        }
        case OpKind::barrier: {
          BarrierState& b = barriers_[op.object];
          const uint32_t count = program_.barrier_counts[op.object];
          emit(c, ItemKind::arrive, 0, 0, index);
          if (b.arrived.size() + 1 < count) {
            uint32_t seq = advance(c, index);
            b.arrived.push_back({c, seq});
            s.wait = Wait::barrier;
            s.waiting_op = index;
            s.barrier_generation = b.generation;
            return true;
          }
          for (const SequencePoint& p : b.arrived) emit(c, ItemKind::await, p.ctx, p.seq, index);
          uint32_t seq = advance(c, index);
          b.released.push_back({c, seq});
          b.arrived.clear();
          ++b.generation;
          emit(c, ItemKind::depart, 0, 0, index);
          break;
        }
      }
      ++s.pc;
      moved = true;
    }
    s.wait = Wait::done;
    return true;
  }

  void report_deadlock() {
    std::ostringstream msg;
    msg << "the contexts can never make progress:";
    for (size_t c = 0; c < contexts_.size(); ++c) {
      const ContextState& s = contexts_[c];
      if (s.wait == Wait::semaphore) {
        uint32_t object = program_.contexts[c][s.waiting_op].object;
        msg << " context " << c << " waits in P on semaphore " << object << " (op " << s.waiting_op
            << "), which no pending V will release;";
        out_.blocked.push_back({static_cast<uint32_t>(c), s.waiting_op, OpKind::semaphore_p, object, 0});
      } else if (s.wait == Wait::barrier) {
        uint32_t object = program_.contexts[c][s.waiting_op].object;
        const uint32_t arrived = static_cast<uint32_t>(barriers_[object].arrived.size());
        msg << " context " << c << " waits at barrier " << object << " (op " << s.waiting_op << ", " << arrived
            << " of " << program_.barrier_counts[object] << " arrived);";
        out_.blocked.push_back({static_cast<uint32_t>(c), s.waiting_op, OpKind::barrier, object, arrived});
      }
    }
    out_.error = msg.str();
    out_.ok = false;
  }

  const ParallelProgram& program_;
  std::vector<ContextState> contexts_;
  std::vector<BarrierState> barriers_;
  std::vector<SemaphoreState> semaphores_;
  Resolution out_;
};

}  // namespace

Resolution resolve_parallel_api(const ParallelProgram& program) { return Resolver(program).run(); }

}  // namespace pom::seq
