// The parallel API resolution and the sequencer: the paper's Figure 4 pattern, random
// constraint programs (fixed seeds) whose every schedule is checked by an independent
// checker, deadlocks reported with the context and object, contexts outnumbering the
// pipelines, zero-work contexts, barriers with a count of 1.
#include <gtest/gtest.h>

#include <random>

#include "schedule_checker.h"
#include "sequencer/parallel_api.h"
#include "sequencer/sequencer.h"

namespace {

using namespace pom::seq;

ContextOp work(uint32_t blocks) { return {OpKind::work, 0, blocks}; }
ContextOp barrier(uint32_t b) { return {OpKind::barrier, b, 0}; }
ContextOp p(uint32_t s) { return {OpKind::semaphore_p, s, 0}; }
ContextOp v(uint32_t s) { return {OpKind::semaphore_v, s, 0}; }

void expect_valid(const ParallelProgram& program, uint32_t blocks_per_yield) {
  Resolution r = resolve_parallel_api(program);
  ASSERT_TRUE(r.ok) << r.error;
  Schedule s = run_sequencer(r, {blocks_per_yield});
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_EQ(pomtest::check_schedule(program, r, s), "");
  EXPECT_EQ(s.stats.advances, r.advances);
  EXPECT_EQ(s.stats.awaits, r.awaits);
  EXPECT_EQ(s.stats.executes, s.stats.yields);
}

// Figure 4: every context draws its opaque geometry, all meet at a barrier, then the
// transparent geometry is drawn in context order, passed on by a chain of semaphores.
ParallelProgram figure4(uint32_t contexts) {
  ParallelProgram prog;
  prog.barrier_counts = {contexts};
  prog.semaphore_initial.assign(contexts, 0);
  prog.contexts.resize(contexts);
  for (uint32_t c = 0; c < contexts; ++c) {
    auto& ops = prog.contexts[c];
    ops = {work(5 + c), barrier(0)};
    if (c > 0) ops.push_back(p(c));
    ops.push_back(work(3));
    if (c + 1 < contexts) ops.push_back(v(c + 1));
  }
  return prog;
}

class Figure4 : public ::testing::TestWithParam<std::tuple<uint32_t, uint32_t>> {};

TEST_P(Figure4, TransparentPassesRunInContextOrderAfterAllOpaque) {
  const auto [contexts, pipelines] = GetParam();
  ParallelProgram prog = figure4(contexts);
  Resolution r = resolve_parallel_api(prog);
  ASSERT_TRUE(r.ok) << r.error;
  Schedule s = run_sequencer(r, {pipelines});
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_EQ(pomtest::check_schedule(prog, r, s), "");
  // Direct statement of the figure's intent: all opaque blocks before any transparent
  // block, and transparent blocks grouped by context in context order.
  int last_opaque = -1, first_transparent = INT32_MAX;
  std::vector<uint32_t> transparent_contexts;
  for (size_t i = 0; i < s.order.size(); ++i) {
    const SequenceItem& item = r.contexts[s.order[i].ctx][s.order[i].item];
    if (item.kind != ItemKind::work) continue;
    bool opaque = item.value < 5 + s.order[i].ctx;
    if (opaque) last_opaque = static_cast<int>(i);
    else {
      first_transparent = std::min<int>(first_transparent, static_cast<int>(i));
      if (transparent_contexts.empty() || transparent_contexts.back() != s.order[i].ctx)
        transparent_contexts.push_back(s.order[i].ctx);
    }
  }
  EXPECT_LT(last_opaque, first_transparent);
  std::vector<uint32_t> expected(contexts);
  for (uint32_t c = 0; c < contexts; ++c) expected[c] = c;
  EXPECT_EQ(transparent_contexts, expected);
  // The barrier costs n AdvanceContexts and 2(n-1) AwaitContexts (the last context awaits
  // each of the others, which then await it: paper footnote 1); each of the n-1
  // semaphore pairs one more of each.
  EXPECT_EQ(r.advances, contexts + (contexts - 1));
  EXPECT_EQ(r.awaits, 2 * (contexts - 1) + (contexts - 1));
}

INSTANTIATE_TEST_SUITE_P(ContextsAndPipelines, Figure4,
                         ::testing::Combine(::testing::Values(2u, 4u, 8u), ::testing::Values(1u, 4u, 16u)));

// A random program built from a serial execution, so that at least one valid schedule
// exists: the generator picks a context per step and appends work, a V, a P that the
// serial order can satisfy, or a barrier that every participant enters at once. Each
// semaphore links one producer context to one consumer context, as the paper's
// applications use them: with several consumers, which P gets a token depends on the
// order the submit threads run in, and some orders can starve a context behind a
// barrier even though another order would not.
ParallelProgram random_program(std::mt19937& rng, uint32_t contexts) {
  ParallelProgram prog;
  const uint32_t semaphores = 1 + rng() % 4;
  std::vector<uint32_t> producer(semaphores), consumer(semaphores);
  for (uint32_t i = 0; i < semaphores; ++i) {
    producer[i] = rng() % contexts;
    consumer[i] = contexts > 1 ? (producer[i] + 1 + rng() % (contexts - 1)) % contexts : producer[i];
  }
  const uint32_t barrier_kinds = 1 + rng() % 3;
  prog.semaphore_initial.resize(semaphores);
  for (auto& init : prog.semaphore_initial) init = rng() % 2;
  std::vector<int> count(prog.semaphore_initial.begin(), prog.semaphore_initial.end());
  prog.contexts.resize(contexts);
  std::vector<uint32_t> participants(barrier_kinds);
  std::vector<std::vector<uint32_t>> members(barrier_kinds);
  for (uint32_t b = 0; b < barrier_kinds; ++b) {
    for (uint32_t c = 0; c < contexts; ++c)
      if (rng() % 3 != 0 || c == b % contexts) members[b].push_back(c);
    prog.barrier_counts.push_back(static_cast<uint32_t>(members[b].size()));
  }
  const uint32_t steps = 10 + rng() % 60;
  for (uint32_t i = 0; i < steps; ++i) {
    uint32_t c = rng() % contexts;
    uint32_t choice = rng() % 10;
    uint32_t s = rng() % semaphores;
    if (choice < 5) {
      prog.contexts[c].push_back(work(rng() % 7));  // zero-block work too
    } else if (choice < 7) {
      prog.contexts[producer[s]].push_back(v(s));
      ++count[s];
    } else if (choice < 9) {
      if (count[s] > 0) {
        prog.contexts[consumer[s]].push_back(p(s));
        --count[s];
      }
    } else {
      uint32_t b = rng() % barrier_kinds;
      for (uint32_t m : members[b]) prog.contexts[m].push_back(barrier(b));
    }
  }
  return prog;
}

TEST(Sequencer, RandomConstraintProgramsAlwaysGetValidSchedules) {
  for (uint32_t seed = 1; seed <= 300; ++seed) {
    std::mt19937 rng(seed);
    const uint32_t contexts = 1 + rng() % 12;
    ParallelProgram prog = random_program(rng, contexts);
    for (uint32_t pipelines : {1u, 2u, 4u, 16u, 64u}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(contexts) + " contexts, " +
                   std::to_string(pipelines) + " pipelines");
      expect_valid(prog, pipelines);
      if (HasFatalFailure()) return;
    }
  }
}

TEST(Sequencer, TheCheckerRejectsASerialOrderThatIgnoresTheConstraints) {
  // Context 1 waits for context 0's V; running context 1 first violates it.
  ParallelProgram prog;
  prog.semaphore_initial = {0};
  prog.contexts = {{work(2), v(0)}, {p(0), work(2)}};
  Resolution r = resolve_parallel_api(prog);
  ASSERT_TRUE(r.ok);
  Schedule wrong;
  wrong.ok = true;
  for (uint32_t c : {1u, 0u})
    for (uint32_t i = 0; i < r.contexts[c].size(); ++i) wrong.order.push_back({c, i});
  EXPECT_NE(pomtest::check_schedule(prog, r, wrong), "");
}

TEST(Sequencer, DeadlockIsReportedWithTheContextAndTheSemaphore) {
  ParallelProgram prog;
  prog.semaphore_initial = {0, 0};
  prog.contexts = {{work(3), p(1), work(1)}, {work(2), v(0)}};
  Resolution r = resolve_parallel_api(prog);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("context 0 waits in P on semaphore 1"), std::string::npos) << r.error;
  // The same, structured, for callers that name the objects their own way (the layer).
  ASSERT_EQ(r.blocked.size(), 1u);
  EXPECT_EQ(r.blocked[0].context, 0u);
  EXPECT_EQ(r.blocked[0].op, 1u);
  EXPECT_EQ(r.blocked[0].kind, OpKind::semaphore_p);
  EXPECT_EQ(r.blocked[0].object, 1u);
  Schedule s = run_sequencer(r, {4});
  EXPECT_FALSE(s.ok);
}

TEST(Sequencer, BarrierWithTooFewParticipantsIsADeadlock) {
  ParallelProgram prog;
  prog.barrier_counts = {3};
  prog.contexts = {{work(1), barrier(0)}, {barrier(0), work(1)}};
  Resolution r = resolve_parallel_api(prog);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("barrier 0"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("2 of 3 arrived"), std::string::npos) << r.error;
  ASSERT_EQ(r.blocked.size(), 2u);
  for (const BlockedContext& b : r.blocked) {
    EXPECT_EQ(b.kind, OpKind::barrier);
    EXPECT_EQ(b.arrived, 2u);
  }
}

TEST(Sequencer, UnknownObjectsAreRejected) {
  ParallelProgram prog;
  prog.contexts = {{p(4)}};
  Resolution r = resolve_parallel_api(prog);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("semaphore 4, which does not exist"), std::string::npos) << r.error;
}

TEST(Sequencer, MoreContextsThanPipelinesAndZeroWorkContexts) {
  ParallelProgram prog;
  prog.barrier_counts = {20};
  prog.contexts.resize(20);
  for (uint32_t c = 0; c < 20; ++c) {
    if (c % 3 == 0) prog.contexts[c] = {barrier(0)};  // no work at all
    else prog.contexts[c] = {work(c), barrier(0), work(2)};
  }
  prog.contexts.push_back({});  // a context with nothing in it
  expect_valid(prog, 2);
}

TEST(Sequencer, BarrierWithCountOneNeverWaits) {
  ParallelProgram prog;
  prog.barrier_counts = {1};
  prog.contexts = {{work(2), barrier(0), work(2), barrier(0)}, {work(3)}};
  Resolution r = resolve_parallel_api(prog);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.awaits, 0u);
  expect_valid(prog, 1);
}

TEST(Sequencer, ContextsYieldAfterOneNextRPerRasterizer) {
  ParallelProgram prog;
  prog.contexts = {{work(10)}, {work(10)}};
  Resolution r = resolve_parallel_api(prog);
  Schedule s = run_sequencer(r, {4});
  ASSERT_TRUE(s.ok);
  // 10 blocks in slices of at most 4, alternating between the two contexts.
  EXPECT_EQ(s.execute_sequence, (std::vector<uint32_t>{0, 1, 0, 1, 0, 1}));
}

TEST(Sequencer, SchedulesAreDeterministic) {
  std::mt19937 rng(99);
  ParallelProgram prog = random_program(rng, 7);
  Resolution r = resolve_parallel_api(prog);
  ASSERT_TRUE(r.ok);
  Schedule a = run_sequencer(r, {4});
  Schedule b = run_sequencer(r, {4});
  ASSERT_EQ(a.order.size(), b.order.size());
  for (size_t i = 0; i < a.order.size(); ++i) {
    EXPECT_EQ(a.order[i].ctx, b.order[i].ctx);
    EXPECT_EQ(a.order[i].item, b.order[i].item);
  }
}

}  // namespace
