// The fragment processors' state buffer and framebuffer formats (issue 5 items 5-6;
// DESIGN.md section 6), valid both as C++17 and as GLSL 4.50 like ring_records.h. The
// machine (runtime/machine/fragment_state.h) encodes each of a run's FragmentStates with
// the framebuffer's formats into kFsStateWords words; fragment_processor.comp reads them,
// and display.comp takes the per-image part of the layout from its region table.
//
// Framebuffer memory per owned quad slot (records/fragment_records.h has the slots):
// colour attachment c at word kFsWordAttachments + kFsAttachmentWords * c + kFsAttOffset,
// pom_color_format_words(format) words per pixel, pixel-major (pixel p of the quad at
// offset + p * words); then the depth (4 words), then the stencil (4 words), each present
// only when the framebuffer has it. The words of one pixel hold the attachment's bytes
// exactly as vkCmdCopyImageToBuffer lays them out (little-endian in the words), one
// aspect per component: D16 in the low 16 bits, the depth aspect of D24_UNORM_S8_UINT in
// the low 24 bits, D32_SFLOAT (also of D32_SFLOAT_S8_UINT) as fp32 bits, stencil in the
// low 8 bits of its own word.
#ifndef POM_FRAGMENT_STATE_RECORDS_H
#define POM_FRAGMENT_STATE_RECORDS_H

#include "dual_language.h"

#ifdef __cplusplus
namespace pom::records {
#endif

POM_CONST uint kMaxColorAttachments = 8u;

// ---- Colour formats (the kernels' codes; VkFormat mapping in fragment_state.cpp) ----------
POM_CONST uint kColorFormatNone = 0u;
POM_CONST uint kColorFormatRGBA8 = 1u;       // R8G8B8A8_UNORM
POM_CONST uint kColorFormatBGRA8 = 2u;       // B8G8R8A8_UNORM
POM_CONST uint kColorFormatRGBA8Srgb = 3u;   // R8G8B8A8_SRGB
POM_CONST uint kColorFormatBGRA8Srgb = 4u;   // B8G8R8A8_SRGB
POM_CONST uint kColorFormatR8 = 5u;          // R8_UNORM
POM_CONST uint kColorFormatRG8 = 6u;         // R8G8_UNORM
POM_CONST uint kColorFormatRGBA16F = 7u;     // R16G16B16A16_SFLOAT
POM_CONST uint kColorFormatR32F = 8u;        // R32_SFLOAT
POM_CONST uint kColorFormatRG32F = 9u;       // R32G32_SFLOAT
POM_CONST uint kColorFormatRGBA32F = 10u;    // R32G32B32A32_SFLOAT
POM_CONST uint kColorFormatR32UI = 11u;      // R32_UINT
POM_CONST uint kColorFormatA2B10G10R10 = 12u;  // A2B10G10R10_UNORM_PACK32
POM_CONST uint kColorFormatCount = 13u;

// Bytes per texel in a copied image.
POM_FN uint pom_color_format_bytes(uint f) {
  return f == kColorFormatR8 ? 1u
         : f == kColorFormatRG8 ? 2u
         : (f == kColorFormatRGBA16F || f == kColorFormatRG32F) ? 8u
         : f == kColorFormatRGBA32F ? 16u
         : 4u;
}
// Framebuffer memory words per pixel.
POM_FN uint pom_color_format_words(uint f) { return (pom_color_format_bytes(f) + 3u) / 4u; }
// Channels the format stores (R, RG or RGBA).
POM_FN uint pom_color_format_channels(uint f) {
  return (f == kColorFormatR8 || f == kColorFormatR32F || f == kColorFormatR32UI) ? 1u
         : (f == kColorFormatRG8 || f == kColorFormatRG32F) ? 2u
         : 4u;
}

// ---- Depth / stencil formats ---------------------------------------------------------------
POM_CONST uint kDepthFormatNone = 0u;
POM_CONST uint kDepthFormatD16 = 1u;  // D16_UNORM
POM_CONST uint kDepthFormatD24 = 2u;  // the depth aspect of D24_UNORM_S8_UINT (X8_D24 words)
POM_CONST uint kDepthFormatD32F = 3u; // D32_SFLOAT, or the depth aspect of D32_SFLOAT_S8_UINT
POM_FN uint pom_depth_format_bytes(uint f) { return f == kDepthFormatD16 ? 2u : f == kDepthFormatNone ? 0u : 4u; }

// ---- State buffer words ----------------------------------------------------------------------
POM_CONST uint kFsWordFlags = 0u;          // kFsFlag*, depth compare and logic op fields
POM_CONST uint kFsWordColorCount = 1u;     // colour attachments (0..8)
POM_CONST uint kFsWordDepthFormat = 2u;    // kDepthFormat*
POM_CONST uint kFsWordHasStencil = 3u;     // 1 when the framebuffer has a stencil aspect
POM_CONST uint kFsWordSlotWords = 4u;      // memory words per quad slot
POM_CONST uint kFsWordDepthOffset = 5u;    // word of the depth component in a slot
POM_CONST uint kFsWordStencilOffset = 6u;  // word of the stencil component in a slot
POM_CONST uint kFsWordMinDepth = 7u;       // fp32: min(viewport minDepth, maxDepth)
POM_CONST uint kFsWordMaxDepth = 8u;       // fp32: max(viewport minDepth, maxDepth)
POM_CONST uint kFsWordBlendConstant = 9u;  // 4 x fp32, RGBA
POM_CONST uint kFsWordStencilFront = 13u;  // ops and compare (pom_stencil_ops)
POM_CONST uint kFsWordStencilFrontMasks = 14u;  // masks and reference (pom_stencil_masks)
POM_CONST uint kFsWordStencilBack = 15u;
POM_CONST uint kFsWordStencilBackMasks = 16u;
POM_CONST uint kFsWordAttachments = 20u;   // kFsAttachmentWords per colour attachment
POM_CONST uint kFsAttachmentWords = 4u;
POM_CONST uint kFsAttFormat = 0u;     // kColorFormat*
POM_CONST uint kFsAttBlend = 1u;      // pom_blend_word, 0 when blending is off
POM_CONST uint kFsAttWriteMask = 2u;  // VkColorComponentFlags (R 1, G 2, B 4, A 8), of the format's channels
POM_CONST uint kFsAttOffset = 3u;     // word of the attachment in a slot
POM_CONST uint kFsStateWords = kFsWordAttachments + kFsAttachmentWords * kMaxColorAttachments;

// The state buffer: first, written once when the machine is created, the host CPU's
// approximate reciprocal square root (rsqrtps) as a table, for llvmpipe's linear-to-sRGB8
// encode (lp_build_linear_to_srgb: three lp_build_fast_rsqrt, i.e. rsqrtps without a
// Newton step; lavapipe runs on the host CPU, so the host's instruction is its result).
// Entry p * 4096 + h holds the float bits of rsqrtps(x) for x = (1 + h / 4096) * 2^p,
// p = 0, 1; kFsWordRsqrtValid is 1 when the host's rsqrtps was verified to depend on the
// exponent's parity and the upper 12 mantissa bits only and to scale exactly with the
// exponent, else 0 (the kernel then rounds the exact sRGB curve, 1 LSB off llvmpipe).
// Then the run's states: state s (0 .. kFsMaxRunStates - 1) at kFsWordStates +
// s * kFsStateStride, kFsStateWords words each (the kFsWord* indices above are relative to
// it). A run of several states switches between them with the state command
// kStateFragmentState, whose payload word 0 is the index: the fragment processors apply
// each from the ring they follow, so a quad merges with the last state its own stream
// carried before it (the distributor broadcasts state to every stream in API order).
POM_CONST uint kFsWordRsqrtValid = 0u;
POM_CONST uint kFsWordRsqrtTable = 1u;
POM_CONST uint kFsRsqrtEntries = 8192u;
POM_CONST uint kFsStateStride = (kFsStateWords + 3u) & ~3u;  // whole vec4s
POM_CONST uint kFsWordStates = (kFsWordRsqrtTable + kFsRsqrtEntries + 3u) & ~3u;
// 64 states keep the buffer within a 64 KiB maxUniformBufferRange (lavapipe's).
POM_CONST uint kFsMaxRunStates = 64u;
POM_CONST uint kFsStateBufferWords = kFsWordStates + kFsMaxRunStates * kFsStateStride;
// The state is fragment_processor.comp's uniform buffer at kFsStateBinding (std140, so
// uvec4 elements: word i is element i / 4, component i % 4), rounded up to whole vec4s.
POM_CONST uint kFsStateBinding = 3u;
POM_CONST uint kFsStateBufferVec4s = (kFsStateBufferWords + 3u) / 4u;
// The state command that selects the run's state for the quads after it in a stream
// (ring_records.h kStateUser range; payload word 0: the state index).
POM_CONST uint kStateFragmentState = 66u;

POM_CONST uint kFsFlagDepthTest = 1u;    // depth test enabled (else: no test, no write)
POM_CONST uint kFsFlagDepthWrite = 2u;   // depth writes enabled
POM_CONST uint kFsFlagStencilTest = 4u;  // stencil test enabled (needs a stencil aspect)
POM_CONST uint kFsFlagLogicOp = 8u;      // logic op enabled (UNORM and UINT formats)
// Dual-source blending: shaded quads carry the second source as colour block
// kFsWordColorCount (after the attachments'), which attachment 0's SRC1 factors read.
POM_CONST uint kFsFlagDualSource = 4096u;
POM_CONST uint kFsDepthCompareShift = 4u;  // VkCompareOp in bits 4-6
POM_CONST uint kFsLogicOpShift = 8u;       // VkLogicOp in bits 8-11

// Blend word: VkBlendFactor (0..18) and VkBlendOp (0..4) values of one attachment.
POM_CONST uint kBlendEnable = 1u;
POM_FN uint pom_blend_word(uint src_color, uint dst_color, uint color_op, uint src_alpha, uint dst_alpha,
                           uint alpha_op) {
  return kBlendEnable | (src_color << 1) | (dst_color << 6) | (color_op << 11) | (src_alpha << 14) |
         (dst_alpha << 19) | (alpha_op << 24);
}
POM_FN uint pom_blend_src_color(uint w) { return (w >> 1) & 31u; }
POM_FN uint pom_blend_dst_color(uint w) { return (w >> 6) & 31u; }
POM_FN uint pom_blend_color_op(uint w) { return (w >> 11) & 7u; }
POM_FN uint pom_blend_src_alpha(uint w) { return (w >> 14) & 31u; }
POM_FN uint pom_blend_dst_alpha(uint w) { return (w >> 19) & 31u; }
POM_FN uint pom_blend_alpha_op(uint w) { return (w >> 24) & 7u; }

// Stencil words: VkStencilOp (0..7) x 3 and VkCompareOp; 8-bit masks and reference.
POM_FN uint pom_stencil_ops(uint fail_op, uint pass_op, uint depth_fail_op, uint compare_op) {
  return fail_op | (pass_op << 3) | (depth_fail_op << 6) | (compare_op << 9);
}
POM_FN uint pom_stencil_masks(uint compare_mask, uint write_mask, uint reference) {
  return (compare_mask & 0xffu) | ((write_mask & 0xffu) << 8) | ((reference & 0xffu) << 16);
}

// ---- Specialization of fragment_processor.comp (its constant_id values) ------------------
// The kernel is compiled per run for the state's structure: llvmpipe runs every path of
// a kernel with lanes masked off rather than branching, so a kernel that reads formats,
// blend enables and tests from the state buffer pays for all of them on every pixel
// (tiny_triangles: the fragment processors twice as slow). Factors, ops, compare ops,
// masks and references stay in the state buffer; these words must agree with it
// (pom_fs_spec_* of the same encoding, fragment_state.cpp).
POM_CONST uint kFsSpecColorCount = 0u;  // = kFsWordColorCount
POM_CONST uint kFsSpecFormats = 1u;     // attachment a's kColorFormat* in bits 4a..4a+3
POM_CONST uint kFsSpecBlend = 2u;       // bit a: attachment a blends (kBlendEnable)
POM_CONST uint kFsSpecFlags = 3u;       // kFsSpecFlag*, the depth format and visualisation
POM_CONST uint kFsSpecWords = 4u;
POM_CONST uint kFsSpecFlagLogicOp = 1u;     // kFsFlagLogicOp
POM_CONST uint kFsSpecFlagDepthTest = 2u;   // kFsFlagDepthTest and a depth aspect
POM_CONST uint kFsSpecFlagStencil = 4u;     // kFsFlagStencilTest and a stencil aspect
POM_CONST uint kFsSpecFlagDualSource = 8u;  // kFsFlagDualSource
POM_CONST uint kFsSpecDepthFormatShift = 4u;     // kDepthFormat* in bits 4-5
POM_CONST uint kFsSpecVisualisationShift = 8u;   // POMEGRANATE_VIS code in bits 8-9
// Several states in the run (kStateFragmentState): the others are then the union of the
// states' (a path any of them takes), and the kernel checks the current state's words
// for the enables (blend word, kFsFlag*) on the paths they allow.
POM_CONST uint kFsSpecFlagStates = 4096u;
POM_FN uint pom_fs_spec_format(uint formats, uint a) { return (formats >> (4u * a)) & 15u; }

#ifdef __cplusplus
static_assert(kFsWordStencilBackMasks < kFsWordAttachments, "state words overlap");
static_assert(kFsStateBufferWords * 4 <= 65536, "the state buffer exceeds lavapipe's maxUniformBufferRange");
static_assert(pom_color_format_words(kColorFormatRGBA32F) == 4 && pom_color_format_words(kColorFormatR8) == 1, "");
static_assert(kColorFormatCount <= 16 && kMaxColorAttachments * 4 <= 32, "formats fit kFsSpecFormats");
}  // namespace pom::records
#endif

#endif  // POM_FRAGMENT_STATE_RECORDS_H
