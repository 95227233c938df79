// The fragment processors' per-run state and the framebuffer formats of a FragmentMachine
// (fragment_machine.h), and their encoding into the kernels' state buffer
// (records/fragment_state_records.h). Vulkan enums throughout, so the layer maps
// VkPipelineColorBlendStateCreateInfo / VkPipelineDepthStencilStateCreateInfo field by
// field; the encoder applies lavapipe's own rewrites (lvp_execute.c: MIN / MAX use factor
// ONE; llvmpipe make_variant_key: destination-alpha factors of formats without alpha
// become ONE / ZERO and alpha follows colour) and picks lp_build_blend's arithmetic path.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "records/fragment_state_records.h"

namespace pom::machine {

// The attachments a machine's framebuffer memory holds (set_framebuffer()).
struct FramebufferFormats {
  // 0..8 colour attachments, in attachment order: R8G8B8A8 / B8G8R8A8 UNORM and SRGB,
  // R8 / R8G8 UNORM, R16G16B16A16_SFLOAT, R32 / R32G32 / R32G32B32A32 SFLOAT, R32_UINT,
  // A2B10G10R10_UNORM_PACK32.
  std::vector<VkFormat> colors{VK_FORMAT_R8G8B8A8_UNORM};
  // VK_FORMAT_UNDEFINED (none), D16_UNORM, D32_SFLOAT, D24_UNORM_S8_UINT,
  // D32_SFLOAT_S8_UINT or S8_UINT.
  VkFormat depth_stencil = VK_FORMAT_D32_SFLOAT;
  // Some run of the pass blends with a second source (dual-source blending, one colour
  // attachment): the fragment rings' entries then hold a second colour block.
  bool dual_source = false;
};

// Where each attachment lives in a quad slot of the memory (words), derived from formats.
struct FramebufferLayout {
  uint32_t color_count = 0;
  std::array<uint32_t, records::kMaxColorAttachments> color_format{};  // records::kColorFormat*
  std::array<uint32_t, records::kMaxColorAttachments> color_offset{};
  uint32_t depth_format = records::kDepthFormatNone;
  bool stencil = false;
  uint32_t depth_offset = 0, stencil_offset = 0;
  uint32_t slot_words = 0;
  bool dual_source = false;  // FramebufferFormats::dual_source
  // Colour blocks a shaded quad may carry (the attachments, plus the second source).
  uint32_t shaded_colors() const { return color_count + (dual_source ? 1u : 0u); }
};

// Fills `layout` from `formats`; false with `why` for an unsupported format or count.
bool framebuffer_layout(const FramebufferFormats& formats, FramebufferLayout* layout, std::string* why);

// One colour attachment's blend state, as VkPipelineColorBlendAttachmentState.
struct AttachmentBlend {
  bool enable = false;
  VkBlendFactor src_color = VK_BLEND_FACTOR_ONE, dst_color = VK_BLEND_FACTOR_ZERO;
  VkBlendOp color_op = VK_BLEND_OP_ADD;
  VkBlendFactor src_alpha = VK_BLEND_FACTOR_ONE, dst_alpha = VK_BLEND_FACTOR_ZERO;
  VkBlendOp alpha_op = VK_BLEND_OP_ADD;
  VkColorComponentFlags write_mask = 0xf;
};

// One face's stencil state, as VkStencilOpState (masks and reference use 8 bits).
struct StencilFace {
  VkStencilOp fail_op = VK_STENCIL_OP_KEEP, pass_op = VK_STENCIL_OP_KEEP, depth_fail_op = VK_STENCIL_OP_KEEP;
  VkCompareOp compare_op = VK_COMPARE_OP_ALWAYS;
  uint32_t compare_mask = 0xff, write_mask = 0xff, reference = 0;
};

// What the fragment processors do per fragment during one run().
struct FragmentState {
  bool depth_test = false, depth_write = false;  // ignored without a depth aspect
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS;
  bool stencil_test = false;  // ignored without a stencil aspect
  StencilFace front, back;    // by the primitive's facing
  // The viewport's depth range: fragment depth is clamped to [min, max] of the two.
  float min_depth = 0.0f, max_depth = 1.0f;
  std::array<AttachmentBlend, records::kMaxColorAttachments> attachments{};  // by colour attachment
  bool logic_op_enable = false;
  VkLogicOp logic_op = VK_LOGIC_OP_COPY;
  float blend_constants[4] = {0.0f, 0.0f, 0.0f, 0.0f};
};

// Why the machine cannot run `state` on `layout` ("" when it can): dual-source (SRC1)
// factors other than on the one attachment of a dual-source layout, destination-dependent
// factors on sRGB attachments (not within 1 LSB of llvmpipe), out-of-range enums.
std::string fragment_state_unsupported(const FragmentState& state, const FramebufferLayout& layout);

// True when `state` blends with a second source (SRC1 factors on an enabled attachment).
bool uses_dual_source(const FragmentState& state, uint32_t color_count);

// The kernels' state words (records::kFsStateWords) for a supported state.
std::vector<uint32_t> encode_fragment_state(const FragmentState& state, const FramebufferLayout& layout);

// fragment_processor.comp's specialization constants (records::kFsSpec*) for state words
// of encode_fragment_state and a POMEGRANATE_VIS code (0..2).
using FragmentSpecialization = std::array<uint32_t, records::kFsSpecWords>;
FragmentSpecialization fragment_specialization(const std::vector<uint32_t>& state_words, uint32_t visualisation);
// The same for a run of several states (of one framebuffer layout): every path one of
// them takes, and kFsSpecFlagStates when there is more than one.
FragmentSpecialization fragment_specialization(const std::vector<std::vector<uint32_t>>& states_words,
                                               uint32_t visualisation);

}  // namespace pom::machine
