// The loop budget of the stage kernels.
//
// lavapipe (gallivm) counts the iterations of all the loops of one SIMD invocation group
// together and, once 65535 of them have run (LP_MAX_TGSI_LOOP_ITERATIONS), ends every
// loop after its current pass, silently. A kernel that consumes ring records in a loop
// would then stop in the middle of a record, or go on with an inner loop cut short: it
// showed as shaded quads that reached a fragment processor other than their owner (the
// loop of the interleave stride had been cut) once one round gave a fragment processor
// about 16 000 quads (Tex3D at 384 x 384 and larger).
//
// So a kernel that loops over records charges, before it starts on one, an upper bound
// of the loop iterations that pass of its loop can take, and returns, to resume in the
// next round exactly as at a full ring, when the charge would pass the budget. Two ways
// of charging are sound for a group of lanes executing together:
//  - uniform: every lane charges the same constant per pass of the record loop, the
//    bound of one pass over all paths a pass can take in any lane (a group runs the
//    paths its lanes take one after the other); the group's count is then at most one
//    lane's (pom_loop_charge with kLoopBudget);
//  - per lane: each lane charges what its own record costs and has the budget divided by
//    the lanes that may share a group (a group's count is at most the sum of its lanes'):
//    pom_loop_charge_lane with kLoopLaneBudget, for local size kLoopLanes.
// The bounds assume that no loop was unrolled.
#ifndef POM_LOOP_BUDGET_GLSL
#define POM_LOOP_BUDGET_GLSL

const uint kLavapipeLoopLimit = 65535u;
// What the record loop may spend; the margin covers the kernel's own set-up loops.
const uint kLoopBudget = kLavapipeLoopLimit - 1024u;
// Lanes that may share a group: the kernels' local size of 16 (a group of 8 lanes with
// 256-bit vectors, or the whole workgroup if a driver ran it as one).
const uint kLoopLanes = 16u;
const uint kLoopLaneBudget = kLoopBudget / kLoopLanes;

uint pom_loop_spent = 0u;

// Charges `iterations` and returns true, or returns false (charging nothing) when they
// would exceed `budget`: the caller stops where it is and resumes in the next round.
bool pom_loop_charge_within(uint iterations, uint budget) {
  if (iterations > budget - pom_loop_spent) return false;
  pom_loop_spent += iterations;
  return true;
}
bool pom_loop_charge(uint iterations) { return pom_loop_charge_within(iterations, kLoopBudget); }
bool pom_loop_charge_lane(uint iterations) { return pom_loop_charge_within(iterations, kLoopLaneBudget); }

#endif  // POM_LOOP_BUDGET_GLSL
