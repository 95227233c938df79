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
// next round exactly as at a full ring, when the charge would pass the budget. The
// charge is uniform: every lane charges the same constant per pass of the record loop,
// the bound of one pass over all paths a pass can take in any lane (a group runs the
// paths its lanes take one after the other); the group's count is then at most one
// lane's (pom_loop_charge with kLoopBudget). A kernel running two stages in a row keeps
// part of the budget for the second (pom_loop_charge_within, rasterizer.comp).
// The bounds assume that no loop was unrolled.
#ifndef POM_LOOP_BUDGET_GLSL
#define POM_LOOP_BUDGET_GLSL

const uint kLavapipeLoopLimit = 65535u;
// What the record loop may spend; the margin covers the kernel's own set-up loops.
const uint kLoopBudget = kLavapipeLoopLimit - 1024u;

uint pom_loop_spent = 0u;

// Charges `iterations` and returns true, or returns false (charging nothing) when they
// would exceed `budget`: the caller stops where it is and resumes in the next round.
bool pom_loop_charge_within(uint iterations, uint budget) {
  if (iterations > budget - pom_loop_spent) return false;
  pom_loop_spent += iterations;
  return true;
}
bool pom_loop_charge(uint iterations) { return pom_loop_charge_within(iterations, kLoopBudget); }

#endif  // POM_LOOP_BUDGET_GLSL
