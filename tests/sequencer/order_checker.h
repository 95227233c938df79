// An independent checker of executed block orders against the parallel API's semantics
// (docs/parallel-api.md), written from those semantics alone: it reads the application's
// program (work, barriers, semaphores) and the order in which blocks ran, and never looks
// at the resolver's sequence points or markers, so a resolver or sequencer bug cannot
// hide behind a checker that shares its reasoning.
//
// The checker replays the contexts as the API defines them. A context passes a V at once
// (raising the count), a P when the count is above zero (lowering it), a barrier when the
// generation it arrived in is complete: the arrivals form generations of `count` in
// arrival order. A block of context c may run only when every operation of c before it has
// been passed and c's earlier blocks have run. Passing happens as early as the blocks seen
// so far allow, which is exact for barriers and for semaphores whose P operations all lie
// in one context (the paper's producer-consumer use): passing early never delays another
// context then. With several consuming contexts the checker gives tokens in context order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sequencer/parallel_api.h"

namespace pomtest {

// Blocks [first_block, first_block + blocks) of the `work`-th work operation (draw) of
// context `ctx` ran, after every run before it in the order.
struct BlockRun {
  uint32_t ctx = 0;
  uint32_t work = 0;
  uint32_t first_block = 0;
  uint32_t blocks = 0;
};

// Empty when `order` runs every block of `program` exactly once and satisfies every
// barrier and semaphore; else the first violation, in words.
std::string check_block_order(const pom::seq::ParallelProgram& program, const std::vector<BlockRun>& order);

// The contexts that can never finish (the program deadlocks), in increasing order; empty
// when the program drains. Found by the same replay with every block free to run.
std::vector<uint32_t> stuck_contexts(const pom::seq::ParallelProgram& program);

}  // namespace pomtest
