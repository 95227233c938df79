// The sequencer (paper section 4.2): chooses the interleaving of the contexts' resolved
// streams and broadcasts it to the rasterizers as Execute(context) commands. A context
// announces work with Start and runs until it Yields: after one NextR per rasterizer
// (`blocks_per_yield` = n blocks), at an AwaitContext that is not yet satisfied, or at
// its end. Contexts are virtualised: any number of them shares the n pipelines.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sequencer/parallel_api.h"

namespace pom::seq {

struct SequencerConfig {
  uint32_t blocks_per_yield = 4;  // one NextR per rasterizer: the pipeline count
};

// One executed item: context and index into its resolved stream.
struct ScheduledItem {
  uint32_t ctx = 0;
  uint32_t item = 0;
};

struct SequencerStats {
  uint32_t starts = 0;    // Start commands from the distribution processors
  uint32_t executes = 0;  // Execute(ctx) commands broadcast to the rasterizers
  uint32_t yields = 0;    // Yield commands broadcast by the distribution processors
  uint32_t advances = 0;
  uint32_t awaits = 0;
};

struct Schedule {
  bool ok = false;
  std::string error;
  std::vector<ScheduledItem> order;         // every item of every context, once
  std::vector<uint32_t> execute_sequence;   // the context of each Execute, in order
  std::vector<size_t> execute_begin;        // where each Execute's items start in `order`
  SequencerStats stats;
};

Schedule run_sequencer(const Resolution& resolution, const SequencerConfig& config);

// The blocks a schedule executes, as the rasterizers see them: one entry per run of
// consecutive blocks of one work operation within one Execute, in schedule order.
// `work` is the ordinal of the work operation among its context's work operations (the
// context's k-th draw), `op` its index among all of the context's operations.
struct ExecutedBlocks {
  uint32_t ctx = 0;
  uint32_t work = 0;
  uint32_t op = 0;
  uint32_t first_block = 0;  // within the work operation
  uint32_t blocks = 0;
};

std::vector<ExecutedBlocks> executed_blocks(const ParallelProgram& program, const Resolution& resolution,
                                            const Schedule& schedule);

}  // namespace pom::seq
