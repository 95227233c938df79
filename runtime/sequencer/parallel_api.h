// The parallel API of the paper (section 2.2: barriers, semaphores P/V) resolved in
// software into hardware sequence points (section 4.2 and its footnote), the way the
// per-context submit threads do it: a V advances its context's sequence number and
// annotates the semaphore with (ctx, seq) -> AdvanceContext; the P that consumes that
// token awaits it -> AwaitContext. The first n-1 contexts at an n-context barrier advance
// and wait; the last awaits all of them, advances, and the others await it. Resolution
// guarantees the result can drain: a P is only resolved once its V has been, so a
// program that can never make progress is reported here, naming the contexts and the
// objects they wait on, instead of reaching the sequencer.
//
// The submit threads are simulated in round-robin order, deterministically. When several
// contexts P the same semaphore, which of them takes a token depends on that order, as it
// depends on thread timing in the paper's system; semaphores of the paper's applications
// link one producer to one consumer, where the order does not matter.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pom::seq {

// One operation of a context's command stream.
enum class OpKind : uint8_t {
  work,       // `blocks` blocks of primitives (distribution blocks)
  barrier,    // glBarrierExec(object)
  semaphore_p,
  semaphore_v,
};

struct ContextOp {
  OpKind kind = OpKind::work;
  uint32_t object = 0;  // barrier or semaphore index
  uint32_t blocks = 0;  // for work
};

struct ParallelProgram {
  std::vector<uint32_t> barrier_counts;      // contexts participating in each barrier
  std::vector<uint32_t> semaphore_initial;   // initial count of each semaphore
  std::vector<std::vector<ContextOp>> contexts;
};

// An item of a resolved context stream. Markers carry no work: they place the
// application's own operations in the stream so that a schedule can be checked against
// the API's semantics independently of how it was produced.
enum class ItemKind : uint8_t {
  work,     // one block; `value` = block index within the context
  advance,  // AdvanceContext(own context, seq = value)
  await,    // AwaitContext(ctx = other, seq = value)
  arrive,   // marker: the context reaches op `op` (all its earlier work is done)
  depart,   // marker: the context passes op `op`
};

struct SequenceItem {
  ItemKind kind = ItemKind::work;
  uint32_t other = 0;  // awaited context
  uint32_t value = 0;  // block index or sequence number
  uint32_t op = 0;     // index of the ContextOp for markers
};

// A context that can never make progress, as a deadlocked resolution leaves it.
struct BlockedContext {
  uint32_t context = 0;
  uint32_t op = 0;       // index of the ContextOp it is blocked in
  OpKind kind = OpKind::semaphore_p;  // semaphore_p or barrier
  uint32_t object = 0;   // the semaphore or barrier
  uint32_t arrived = 0;  // for a barrier: contexts that have reached it
};

struct Resolution {
  bool ok = false;
  std::string error;  // why resolution failed (deadlock, bad object index)
  std::vector<BlockedContext> blocked;  // for a deadlock: every blocked context
  std::vector<std::vector<SequenceItem>> contexts;
  uint32_t advances = 0;
  uint32_t awaits = 0;
};

Resolution resolve_parallel_api(const ParallelProgram& program);

}  // namespace pom::seq
