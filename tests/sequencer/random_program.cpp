// The random program generator (random_program.h).
#include "random_program.h"

#include <vector>

namespace pomtest {
namespace {

using pom::seq::ContextOp;
using pom::seq::OpKind;

ContextOp work(uint32_t blocks) { return {OpKind::work, 0, blocks}; }
ContextOp barrier(uint32_t b) { return {OpKind::barrier, b, 0}; }
ContextOp p(uint32_t s) { return {OpKind::semaphore_p, s, 0}; }
ContextOp v(uint32_t s) { return {OpKind::semaphore_v, s, 0}; }

}  // namespace

pom::seq::ParallelProgram random_program(std::mt19937& rng, uint32_t contexts) {
  pom::seq::ParallelProgram prog;
  prog.contexts.resize(contexts);
  const uint32_t semaphores = 1 + rng() % 4;
  std::vector<uint32_t> consumer(semaphores);
  std::vector<std::vector<uint32_t>> producers(semaphores);
  std::vector<uint64_t> count(semaphores);
  for (uint32_t s = 0; s < semaphores; ++s) {
    consumer[s] = rng() % contexts;
    producers[s].push_back(rng() % contexts);
    if (rng() % 2) producers[s].push_back(rng() % contexts);
    prog.semaphore_initial.push_back(rng() % 3);
    count[s] = prog.semaphore_initial.back();
  }
  const uint32_t barriers = 1 + rng() % 3;
  std::vector<std::vector<uint32_t>> members(barriers);
  for (uint32_t b = 0; b < barriers; ++b) {
    for (uint32_t c = 0; c < contexts; ++c)
      if (rng() % 2 == 0) members[b].push_back(c);
    if (members[b].empty()) members[b].push_back(rng() % contexts);
    prog.barrier_counts.push_back(static_cast<uint32_t>(members[b].size()));
  }
  const uint32_t steps = 8 + rng() % 50;
  for (uint32_t i = 0; i < steps; ++i) {
    const uint32_t choice = rng() % 10;
    const uint32_t s = rng() % semaphores;
    if (choice < 4) {
      prog.contexts[rng() % contexts].push_back(work(rng() % 7));
    } else if (choice < 6) {
      prog.contexts[producers[s][rng() % producers[s].size()]].push_back(v(s));
      ++count[s];
    } else if (choice < 9) {
      if (count[s] > 0) {
        prog.contexts[consumer[s]].push_back(p(s));
        --count[s];
      }
    } else {
      const uint32_t b = rng() % barriers;
      for (uint32_t m : members[b]) prog.contexts[m].push_back(barrier(b));
    }
  }
  return prog;
}

}  // namespace pomtest
