// Integer quotient and remainder by a divisor fixed for the dispatch (n pipelines), as a
// float multiply: llvmpipe runs an integer division as a scalar loop over the lanes, float
// arithmetic as one vector instruction. `reciprocal` is float(1 / d) rounded to nearest
// (computed on the host: a kernel's 1.0 / x may be an estimate). Exact for 0 <= a < 2^20
// and d >= 1: with a = q d + r, 0 <= r < d, (a + 0.5) / d = q + (r + 0.5) / d lies at
// least 0.5 / d inside (q, q + 1), and the two roundings (of 1 / d and of the product)
// move it by at most (a / d) 2^-23 < 2^-3 / d.
#ifndef POM_SMALL_DIVISION_GLSL
#define POM_SMALL_DIVISION_GLSL

uint pom_quotient(uint a, float reciprocal) {
  precise float x = (float(a) + 0.5) * reciprocal;
  return uint(x);
}
uint pom_remainder(uint a, uint d, float reciprocal) { return a - d * pom_quotient(a, reciprocal); }

// pom_fragment_owner_strided and pom_fragment_slot_of (records/fragment_records.h) with
// the quotients by n from `reciprocal` (quad coordinates are below 2^13, so the operands
// stay below 2^20 for n <= 64).
uint pom_owner_by(uint qx, uint qy, uint stride, uint n, float reciprocal) {
  return pom_remainder(qx + stride * qy, n, reciprocal);
}
uint pom_slot_by(uint owner, uint qx, uint qy, uint slots, uint slots_per_row, float reciprocal) {
  return owner * slots + qy * slots_per_row + pom_quotient(qx, reciprocal);
}

#endif  // POM_SMALL_DIVISION_GLSL
