// Control-flow rewrites of fragment function bodies, so that a compute lane behaves as an
// llvmpipe fragment lane does (LAVAPIPE-EXACTNESS.md, "Fragment shading on quads"):
//   - discard (OpKill / OpTerminateInvocation, already preceded by a call that sets the
//     "discarded" flag) becomes a branch to the merge block of the innermost enclosing
//     construct, or a return outside any construct: the lane keeps running as a helper,
//     as llvmpipe's killed lanes do, so neighbours' derivatives see the same values;
//   - loops stay as they are: a discarded, demoted or uncovered lane keeps iterating by
//     its own condition, as in llvmpipe 22.3 (its loops end when the exec mask of the
//     SIMD vector is empty, coverage not counted); a loop that a lane leaves only
//     through a discard runs into lavapipe's loop limit in both stages;
//   - buffer/image stores and atomics are skipped by helper lanes (uncovered, discarded
//     or demoted): the block is split around the instruction.
// Both work on the module's function section (`functions`), handed over by the fragment
// rewriter before it reassembles the module; `helper_call` declares a wrapper helper
// returning bool ("pom_is_helper") and returns its function id.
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
