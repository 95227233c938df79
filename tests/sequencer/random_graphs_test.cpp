// Random constraint graphs with fixed seeds, judged by the independent block-order
// checker (order_checker.h), which knows only the program and the blocks' order:
//  - programs that drain: resolution succeeds, and the order of blocks the sequencer
//    executes (executed_blocks) satisfies every barrier generation and semaphore token,
//    for contexts 1..8 and pipeline counts 1, 2, 4, 16, 64 (contexts outnumber pipelines);
//  - programs made to deadlock by removing a V or a barrier arrival: resolution fails
//    exactly when the checker finds contexts that can never finish, and names exactly
//    those contexts;
//  - the checker itself rejects orders that break each rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "order_checker.h"
#include "random_program.h"
#include "sequencer/parallel_api.h"
#include "sequencer/sequencer.h"

namespace {

using namespace pom::seq;
using pomtest::BlockRun;

ContextOp work(uint32_t blocks) { return {OpKind::work, 0, blocks}; }
ContextOp barrier(uint32_t b) { return {OpKind::barrier, b, 0}; }
ContextOp p(uint32_t s) { return {OpKind::semaphore_p, s, 0}; }
ContextOp v(uint32_t s) { return {OpKind::semaphore_v, s, 0}; }

// Removes one V or one member's barrier execution (chosen by `rng`), which usually
// leaves a P without its token or a barrier generation short of its count.
bool break_program(std::mt19937& rng, ParallelProgram* prog) {
  std::vector<std::pair<uint32_t, uint32_t>> candidates;
  for (uint32_t c = 0; c < prog->contexts.size(); ++c)
    for (uint32_t i = 0; i < prog->contexts[c].size(); ++i) {
      const OpKind k = prog->contexts[c][i].kind;
      if (k == OpKind::semaphore_v || (k == OpKind::barrier && prog->barrier_counts[prog->contexts[c][i].object] > 1))
        candidates.push_back({c, i});
    }
  if (candidates.empty()) return false;
  const auto [c, i] = candidates[rng() % candidates.size()];
  prog->contexts[c].erase(prog->contexts[c].begin() + i);
  return true;
}

std::vector<BlockRun> runs_of(const std::vector<ExecutedBlocks>& executed) {
  std::vector<BlockRun> runs;
  for (const ExecutedBlocks& e : executed) runs.push_back({e.ctx, e.work, e.first_block, e.blocks});
  return runs;
}

uint64_t total_blocks(const ParallelProgram& prog) {
  uint64_t n = 0;
  for (const auto& ops : prog.contexts)
    for (const ContextOp& op : ops) n += op.kind == OpKind::work ? op.blocks : 0;
  return n;
}

class RandomGraphs : public ::testing::TestWithParam<std::tuple<uint32_t, uint32_t>> {};

TEST_P(RandomGraphs, SequencerOrdersSatisfyEveryConstraint) {
  const auto [contexts, pipelines] = GetParam();
  uint32_t constrained = 0;  // programs where the checker had something to enforce
  for (uint32_t seed = 1; seed <= 60; ++seed) {
    std::mt19937 rng(seed * 1000 + contexts);
    const ParallelProgram prog = pomtest::random_program(rng, contexts);
    SCOPED_TRACE("seed " + std::to_string(seed));
    ASSERT_TRUE(pomtest::stuck_contexts(prog).empty()) << "the generator made a program that cannot drain";
    const Resolution r = resolve_parallel_api(prog);
    ASSERT_TRUE(r.ok) << r.error;
    const Schedule s = run_sequencer(r, {pipelines});
    ASSERT_TRUE(s.ok) << s.error;
    const std::vector<ExecutedBlocks> executed = executed_blocks(prog, r, s);
    EXPECT_EQ(pomtest::check_block_order(prog, runs_of(executed)), "");
    // Every block once, and no run longer than one NextR per rasterizer.
    uint64_t blocks = 0;
    for (const ExecutedBlocks& e : executed) {
      blocks += e.blocks;
      EXPECT_LE(e.blocks, pipelines);
    }
    EXPECT_EQ(blocks, total_blocks(prog));
    EXPECT_EQ(s.stats.executes, s.execute_sequence.size());
    EXPECT_EQ(s.stats.yields, s.stats.executes);
    EXPECT_EQ(s.stats.advances, r.advances);
    EXPECT_EQ(s.stats.awaits, r.awaits);
    constrained += r.advances > 0;
  }
  if (contexts > 1) {
    EXPECT_GT(constrained, 30u) << "the generator should constrain most programs";
  }
}

TEST_P(RandomGraphs, DeadlocksAreFoundAndNameTheStuckContexts) {
  const auto [contexts, pipelines] = GetParam();
  uint32_t deadlocks = 0;
  for (uint32_t seed = 1; seed <= 60; ++seed) {
    std::mt19937 rng(seed * 7919 + contexts);
    ParallelProgram prog = pomtest::random_program(rng, contexts);
    if (!break_program(rng, &prog)) continue;
    SCOPED_TRACE("seed " + std::to_string(seed));
    const std::vector<uint32_t> stuck = pomtest::stuck_contexts(prog);
    const Resolution r = resolve_parallel_api(prog);
    EXPECT_EQ(r.ok, stuck.empty()) << r.error;
    if (!r.ok) {
      ++deadlocks;
      std::vector<uint32_t> blocked;
      for (const BlockedContext& b : r.blocked) blocked.push_back(b.context);
      std::sort(blocked.begin(), blocked.end());
      EXPECT_EQ(blocked, stuck) << r.error;
      EXPECT_FALSE(run_sequencer(r, {pipelines}).ok);
    } else {
      // Still drains (the removed V was spare): the schedule must still be valid.
      const Schedule s = run_sequencer(r, {pipelines});
      ASSERT_TRUE(s.ok) << s.error;
      EXPECT_EQ(pomtest::check_block_order(prog, runs_of(executed_blocks(prog, r, s))), "");
    }
  }
  if (contexts > 1) {
    EXPECT_GT(deadlocks, 10u) << "most broken programs should deadlock";
  }
}

INSTANTIATE_TEST_SUITE_P(ContextsAndPipelines, RandomGraphs,
                         ::testing::Combine(::testing::Range(1u, 9u), ::testing::Values(1u, 2u, 4u, 16u, 64u)),
                         [](const auto& test) {
                           return std::to_string(std::get<0>(test.param)) + "contexts_" +
                                  std::to_string(std::get<1>(test.param)) + "pipelines";
                         });

// The checker on its own: each rule, broken once.
TEST(ParallelOrderChecker, RejectsABlockBeforeTheVItsPNeeds) {
  ParallelProgram prog;
  prog.semaphore_initial = {0};
  prog.contexts = {{work(2), v(0)}, {p(0), work(1)}};
  EXPECT_NE(pomtest::check_block_order(prog, {{1, 0, 0, 1}, {0, 0, 0, 2}}), "");
  EXPECT_EQ(pomtest::check_block_order(prog, {{0, 0, 0, 2}, {1, 0, 0, 1}}), "");
  // The V comes after all of context 0's blocks, so a partial run is not enough.
  EXPECT_NE(pomtest::check_block_order(prog, {{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 0, 1, 1}}), "");
}

TEST(ParallelOrderChecker, RejectsPassingABarrierBeforeEveryParticipantArrived) {
  ParallelProgram prog;
  prog.barrier_counts = {2};
  prog.contexts = {{work(1), barrier(0), work(1)}, {work(3), barrier(0)}};
  EXPECT_NE(pomtest::check_block_order(prog, {{0, 0, 0, 1}, {0, 1, 0, 1}, {1, 0, 0, 3}}), "");
  EXPECT_NE(pomtest::check_block_order(prog, {{0, 0, 0, 1}, {1, 0, 0, 2}, {0, 1, 0, 1}, {1, 0, 2, 1}}), "");
  EXPECT_EQ(pomtest::check_block_order(prog, {{1, 0, 0, 3}, {0, 0, 0, 1}, {0, 1, 0, 1}}), "");
}

TEST(ParallelOrderChecker, BarrierGenerationsAreFormedInArrivalOrder) {
  // Count 2, three contexts executing it once: the third arrival starts a generation
  // that nobody completes.
  ParallelProgram prog;
  prog.barrier_counts = {2};
  prog.contexts = {{barrier(0)}, {barrier(0)}, {barrier(0)}};
  EXPECT_EQ(pomtest::stuck_contexts(prog), std::vector<uint32_t>{2});
  EXPECT_FALSE(resolve_parallel_api(prog).ok);
  // Used twice by two contexts: the second generation waits for both second arrivals.
  prog.contexts = {{work(1), barrier(0), work(1), barrier(0), work(1)}, {barrier(0), work(2), barrier(0)}};
  EXPECT_TRUE(pomtest::stuck_contexts(prog).empty());
  EXPECT_NE(pomtest::check_block_order(prog, {{0, 0, 0, 1}, {0, 1, 0, 1}, {0, 2, 0, 1}, {1, 0, 0, 2}}), "");
  EXPECT_EQ(pomtest::check_block_order(prog, {{0, 0, 0, 1}, {0, 1, 0, 1}, {1, 0, 0, 2}, {0, 2, 0, 1}}), "");
}

TEST(ParallelOrderChecker, RejectsLostRepeatedAndReorderedBlocks) {
  ParallelProgram prog;
  prog.contexts = {{work(3), work(0), work(2)}};
  EXPECT_EQ(pomtest::check_block_order(prog, {{0, 0, 0, 2}, {0, 0, 2, 1}, {0, 2, 0, 2}}), "");
  EXPECT_NE(pomtest::check_block_order(prog, {{0, 0, 0, 3}}), "");                               // lost
  EXPECT_NE(pomtest::check_block_order(prog, {{0, 0, 0, 3}, {0, 0, 2, 1}, {0, 2, 0, 2}}), "");  // repeated
  EXPECT_NE(pomtest::check_block_order(prog, {{0, 2, 0, 2}, {0, 0, 0, 3}}), "");                // reordered
  EXPECT_NE(pomtest::check_block_order(prog, {{0, 0, 0, 4}, {0, 2, 0, 2}}), "");                // too many
}

TEST(ParallelOrderChecker, ABarrierOfCountOneOrdersNothing) {
  ParallelProgram prog;
  prog.barrier_counts = {1};
  prog.contexts = {{work(1), barrier(0), work(1)}, {work(1), barrier(0), work(1)}};
  EXPECT_EQ(pomtest::check_block_order(prog, {{0, 0, 0, 1}, {0, 1, 0, 1}, {1, 0, 0, 1}, {1, 1, 0, 1}}), "");
  EXPECT_EQ(pomtest::check_block_order(prog, {{1, 0, 0, 1}, {1, 1, 0, 1}, {0, 0, 0, 1}, {0, 1, 0, 1}}), "");
}

}  // namespace
