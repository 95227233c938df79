// Fragment-only rewrites of the app's function bodies, applied after the interface
// rewrite, for the operations a compute shader does not have:
//   - OpDPdx/OpDPdy/OpFwidth (all Fine/Coarse variants) -> calls of the wrapper's quad
//     helpers (fine per-row / per-column differences, as llvmpipe computes all of them);
//   - implicit-LOD samples (plain, Dref, Proj, ProjDref) -> explicit-gradient samples with
//     llvmpipe's top-left quad gradients (P[TR]-P[TL], P[BL]-P[TL]); a Bias operand is
//     folded in as gradients * exp2(bias); Proj takes the gradients of P.xy * (1/q);
//   - OpKill / OpTerminateInvocation -> "discarded" flag (pom_demote) then a return from
//     the current function, so the lane finishes as a helper; demote -> the flag only;
//     OpIsHelperInvocationEXT -> pom_is_helper().
// Refused (unsupported): OpImageQueryLod, implicit LOD on cube maps, sparse implicit-LOD
// samples.
#pragma once

#include <string>

#include "shader/fragment_wrapper.h"
#include "shader/spirv_module.h"

namespace pom::shader {

bool rewrite_fragment_operations(SpirvModule& module, FragmentHelperUse* helpers, std::string* message);

}  // namespace pom::shader
