// Control-flow rewrites of fragment function bodies, so that a compute lane behaves as an
// llvmpipe fragment lane does (LAVAPIPE-EXACTNESS.md, "Fragment shading on quads"):
//   - discard (OpKill / OpTerminateInvocation, already preceded by a call that sets the
//     "discarded" flag) becomes a branch to the merge block of the innermost enclosing
//     construct, or a return outside any construct: the lane keeps running as a helper,
//     as llvmpipe's killed lanes do, so neighbours' derivatives see the same values;
//   - every loop's back edge leaves the loop for a helper lane (discarded, demoted or
//     uncovered) once no live lane of its quad is still iterating (pom_leave_loop): a
//     killed llvmpipe lane keeps iterating with its SIMD vector while live lanes loop, and
//     a loop that only ends through a discard still terminates;
//   - buffer/image stores and atomics are skipped by helper lanes (uncovered, discarded
//     or demoted): the block is split around the instruction.
// Both work on the module's function section (`functions`), handed over by the fragment
// rewriter before it reassembles the module; `helper_call` declares a wrapper helper
// returning bool ("pom_leave_loop", "pom_is_helper") and returns its function id.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "shader/spirv_module.h"

namespace pom::shader {

using HelperDeclarer = std::function<uint32_t(const std::string& name)>;

bool rewrite_discard_control_flow(SpirvModule& module, std::vector<Instruction>& functions,
                                  const HelperDeclarer& helper_call, std::string* message);

bool suppress_helper_side_effects(SpirvModule& module, std::vector<Instruction>& functions,
                                  const HelperDeclarer& helper_call, std::string* message);

}  // namespace pom::shader
