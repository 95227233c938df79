// Integer quotient and remainder by a divisor fixed for a dispatch (n pipelines), as a
// float multiply, valid both as C++17 and as GLSL 4.50 like ring_records.h: llvmpipe runs
// an integer division as a scalar loop over the lanes, float arithmetic as one vector
// instruction. `reciprocal` is float(1 / d) rounded to nearest, computed on the host (a
// kernel's 1.0 / x may be an estimate). Exact for 0 <= a < 2^20 and d >= 1: with
// a = q d + r, 0 <= r < d, (a + 0.5) / d = q + (r + 0.5) / d lies at least 0.5 / d inside
// (q, q + 1), and the two roundings (of 1 / d and of the product) move it by at most
// (a / d) 2^-23 < 2^-3 / d (tests/unit/small_division_test.cpp checks every a below 2^20
// for d = 1..64).
#ifndef POM_SMALL_DIVISION_H
#define POM_SMALL_DIVISION_H

#include "dual_language.h"
#include "fragment_records.h"

#ifdef __cplusplus
namespace pom::records {
#endif

POM_CONST uint kSmallDivisionLimit = 1048576u;  // 2^20: the operands' bound

POM_FN uint pom_quotient(uint a, float reciprocal) {
  POM_PRECISE float x = (float(a) + 0.5f) * reciprocal;
  return uint(x);
}
POM_FN uint pom_remainder(uint a, uint d, float reciprocal) { return a - d * pom_quotient(a, reciprocal); }

// pom_fragment_owner_strided and pom_fragment_slot_of (fragment_records.h) with the
// quotients by n from `reciprocal` (quad coordinates are below 2^13, so the operands stay
// below 2^20 for n <= 64).
POM_FN uint pom_owner_by(uint qx, uint qy, uint stride, uint n, float reciprocal) {
  return pom_remainder(qx + stride * qy, n, reciprocal);
}
POM_FN uint pom_slot_by(uint owner, uint qx, uint qy, uint slots, uint slots_per_row, float reciprocal) {
  return owner * slots + qy * slots_per_row + pom_quotient(qx, reciprocal);
}

#ifdef __cplusplus
}  // namespace pom::records
#endif

#endif  // POM_SMALL_DIVISION_H
