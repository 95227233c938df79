// Fragment-only rewrites of the app's function bodies, applied after the interface
// rewrite, for the operations a compute shader does not have:
//   - OpDPdx/OpDPdy/OpFwidth (all Fine/Coarse variants) -> calls of the wrapper's quad
//     helpers (fine per-row / per-column differences, as llvmpipe computes all of them);
//   - implicit-LOD samples (plain, Dref, Proj, ProjDref) -> explicit-gradient samples with
//     llvmpipe's top-left quad gradients (P[TR]-P[TL], P[BL]-P[TL]); Proj takes the
//     gradients of P.xy * (1/q); with a Bias operand the sample takes explicit Lod instead,
//     computed as llvmpipe computes an implicit LOD plus bias (fragment_lod.h); cube maps
//     take the fine (per-pixel) derivatives of the direction instead, as llvmpipe's
//     per-pixel cube LOD does, or with a bias explicit Lod = llvmpipe's per-pixel cube LOD
//     plus bias (fragment_lod.h);
//   - OpKill / OpTerminateInvocation -> "discarded" flag (pom_demote) then a return from
//     the current function, so the lane finishes as a helper; demote -> the flag only;
//     OpIsHelperInvocationEXT -> pom_is_helper().
//   - subpassLoad (OpImageRead of subpass data) -> OpImageFetch of the layer's image for
//     that input attachment at the pixel (fragment_input_attachments.h);
//   - OpImageQueryLod (1D/2D/3D) -> pom_query_lod_* with the view's size and level count,
//     given the sampler's state in options.samplers (fragment_lod.h).
// Refused (unsupported): OpImageQueryLod without the sampler state or on cube maps,
// MinLod with a bias, sparse implicit-LOD samples.
#pragma once

#include <string>

#include "shader/fragment_wrapper.h"
#include "shader/spirv_module.h"

namespace pom::shader {

bool rewrite_fragment_operations(SpirvModule& module, const FragmentWrapperOptions& options, FragmentHelperUse* helpers,
                                 std::string* message);

}  // namespace pom::shader
