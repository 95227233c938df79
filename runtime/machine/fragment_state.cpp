// Framebuffer layouts and the encoding of FragmentState into the fragment processors'
// state words (fragment_state.h).
#include "machine/fragment_state.h"

#include <algorithm>
#include <cstring>

namespace pom::machine {

namespace rec = pom::records;

namespace {

uint32_t color_code(VkFormat f) {
  switch (f) {
    case VK_FORMAT_R8G8B8A8_UNORM: return rec::kColorFormatRGBA8;
    case VK_FORMAT_B8G8R8A8_UNORM: return rec::kColorFormatBGRA8;
    case VK_FORMAT_R8G8B8A8_SRGB: return rec::kColorFormatRGBA8Srgb;
    case VK_FORMAT_B8G8R8A8_SRGB: return rec::kColorFormatBGRA8Srgb;
    case VK_FORMAT_R8_UNORM: return rec::kColorFormatR8;
    case VK_FORMAT_R8G8_UNORM: return rec::kColorFormatRG8;
    case VK_FORMAT_R16G16B16A16_SFLOAT: return rec::kColorFormatRGBA16F;
    case VK_FORMAT_R32_SFLOAT: return rec::kColorFormatR32F;
    case VK_FORMAT_R32G32_SFLOAT: return rec::kColorFormatRG32F;
    case VK_FORMAT_R32G32B32A32_SFLOAT: return rec::kColorFormatRGBA32F;
    case VK_FORMAT_R32_UINT: return rec::kColorFormatR32UI;
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32: return rec::kColorFormatA2B10G10R10;
    default: return rec::kColorFormatNone;
  }
}

bool is_float_blend(uint32_t f) {
  return f == rec::kColorFormatRGBA8Srgb || f == rec::kColorFormatBGRA8Srgb ||
         (f >= rec::kColorFormatRGBA16F && f <= rec::kColorFormatRGBA32F);
}

// Gallium's blend factor numbering (p_defines.h), which lp_build_blend's rewrites test:
// complementary factors differ by 0x10, and "source factor first" compares the codes.
uint32_t pipe_factor(uint32_t vk) {
  static constexpr uint32_t kPipe[19] = {0x11, 0x01, 0x02, 0x12, 0x05, 0x15, 0x03, 0x13, 0x04, 0x14,
                                         0x07, 0x17, 0x08, 0x18, 0x06, 0x09, 0x19, 0x0a, 0x1a};
  return vk < 19 ? kPipe[vk] : 0;
}

// VkBlendFactor equivalent when the destination has no alpha (llvmpipe force_dst_alpha_one;
// SRC_ALPHA_SATURATE becomes ZERO on UNORM targets, where min(As, 1 - 1) is 0).
uint32_t without_dst_alpha(uint32_t factor, bool unorm) {
  if (factor == VK_BLEND_FACTOR_DST_ALPHA) return VK_BLEND_FACTOR_ONE;
  if (factor == VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA) return VK_BLEND_FACTOR_ZERO;
  if (factor == VK_BLEND_FACTOR_SRC_ALPHA_SATURATE && unorm) return VK_BLEND_FACTOR_ZERO;
  return factor;
}

// lp_build_blend's choice for one blend (func, factors), `same` = its not_alpha_dependent
// argument (rgb_src == rgb_dst && alpha_src == alpha_dst as lp_build_blend_aos computes
// it, or a one-channel target).
uint32_t blend_path(uint32_t op, uint32_t src, uint32_t dst, bool same, bool floating) {
  if (!same) return 0;
  const uint32_t ps = pipe_factor(src), pd = pipe_factor(dst);
  if (pd == (ps ^ 0x10u)) {
    if (op == VK_BLEND_OP_ADD) return ps < pd ? 1u : 2u;
    if (floating && (op == VK_BLEND_OP_SUBTRACT || op == VK_BLEND_OP_REVERSE_SUBTRACT)) return ps < pd ? 3u : 4u;
  }
  if (floating && src == dst &&
      (op == VK_BLEND_OP_ADD || op == VK_BLEND_OP_SUBTRACT || op == VK_BLEND_OP_REVERSE_SUBTRACT))
    return 5u;
  return 0;
}

bool is_src1(VkBlendFactor f) { return f >= VK_BLEND_FACTOR_SRC1_COLOR && f <= VK_BLEND_FACTOR_ONE_MINUS_SRC1_ALPHA; }

uint32_t float_bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

}  // namespace

bool framebuffer_layout(const FramebufferFormats& formats, FramebufferLayout* layout, std::string* why) {
  FramebufferLayout l;
  if (formats.colors.size() > rec::kMaxColorAttachments) {
    *why = std::to_string(formats.colors.size()) + " colour attachments (at most 8)";
    return false;
  }
  uint32_t words = 0;
  for (size_t c = 0; c < formats.colors.size(); ++c) {
    const uint32_t code = color_code(formats.colors[c]);
    if (code == rec::kColorFormatNone) {
      *why = "colour attachment format " + std::to_string(formats.colors[c]) + " is not supported";
      return false;
    }
    l.color_format[c] = code;
    l.color_offset[c] = words;
    words += 4 * rec::pom_color_format_words(code);
  }
  l.color_count = static_cast<uint32_t>(formats.colors.size());
  if (formats.dual_source && l.color_count != 1) {
    *why = "dual-source blending with " + std::to_string(l.color_count) + " colour attachments (exactly one)";
    return false;
  }
  l.dual_source = formats.dual_source;
  switch (formats.depth_stencil) {
    case VK_FORMAT_UNDEFINED: break;
    case VK_FORMAT_D16_UNORM: l.depth_format = rec::kDepthFormatD16; break;
    case VK_FORMAT_D32_SFLOAT: l.depth_format = rec::kDepthFormatD32F; break;
    case VK_FORMAT_D24_UNORM_S8_UINT: l.depth_format = rec::kDepthFormatD24; l.stencil = true; break;
    case VK_FORMAT_X8_D24_UNORM_PACK32: l.depth_format = rec::kDepthFormatD24; break;  // zink's GL depth
    case VK_FORMAT_D32_SFLOAT_S8_UINT: l.depth_format = rec::kDepthFormatD32F; l.stencil = true; break;
    case VK_FORMAT_S8_UINT: l.stencil = true; break;
    default:
      *why = "depth/stencil format " + std::to_string(formats.depth_stencil) + " is not supported";
      return false;
  }
  if (l.depth_format != rec::kDepthFormatNone) {
    l.depth_offset = words;
    words += 4;
  }
  if (l.stencil) {
    l.stencil_offset = words;
    words += 4;
  }
  l.slot_words = words > 0 ? words : 1;  // a framebuffer without attachments still has slots
  *layout = l;
  return true;
}

static bool reads_destination(VkBlendFactor f) {
  return f == VK_BLEND_FACTOR_DST_COLOR || f == VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR || f == VK_BLEND_FACTOR_DST_ALPHA ||
         f == VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA || f == VK_BLEND_FACTOR_SRC_ALPHA_SATURATE;
}

std::string fragment_state_unsupported(const FragmentState& s, const FramebufferLayout& layout) {
  for (uint32_t c = 0; c < layout.color_count; ++c) {
    const AttachmentBlend& b = s.attachments[c];
    if (!b.enable) continue;
    const bool srgb = layout.color_format[c] == rec::kColorFormatRGBA8Srgb || layout.color_format[c] == rec::kColorFormatBGRA8Srgb;
    if (srgb && !s.logic_op_enable) {
      // llvmpipe's approximate sRGB decode, amplified by such a factor, is off by more than
      // the 1 LSB of its encode (tests/fragment/fragment_ops_test.cpp).
      for (VkBlendFactor f : {b.src_color, b.dst_color, b.src_alpha, b.dst_alpha})
        if (reads_destination(f)) return "a destination-dependent blend factor on an sRGB attachment";
    }
    for (VkBlendFactor f : {b.src_color, b.dst_color, b.src_alpha, b.dst_alpha}) {
      if (is_src1(f) && (!layout.dual_source || c != 0))
        return "dual-source blend factor " + std::to_string(f) + " outside a dual-source framebuffer layout";
      if (uint32_t(f) > VK_BLEND_FACTOR_ONE_MINUS_SRC1_ALPHA) return "blend factor " + std::to_string(f);
    }
    for (VkBlendOp op : {b.color_op, b.alpha_op})
      if (uint32_t(op) > VK_BLEND_OP_MAX) return "blend op " + std::to_string(op) + " (only the core ops)";
  }
  if (s.logic_op_enable && uint32_t(s.logic_op) > VK_LOGIC_OP_SET) return "logic op " + std::to_string(s.logic_op);
  for (const StencilFace* f : {&s.front, &s.back})
    for (uint32_t op : {uint32_t(f->fail_op), uint32_t(f->pass_op), uint32_t(f->depth_fail_op)})
      if (op > VK_STENCIL_OP_DECREMENT_AND_WRAP) return "stencil op " + std::to_string(op);
  for (VkCompareOp op : {s.depth_compare, s.front.compare_op, s.back.compare_op})
    if (uint32_t(op) > VK_COMPARE_OP_ALWAYS) return "compare op " + std::to_string(op);
  return "";
}

bool uses_dual_source(const FragmentState& s, uint32_t color_count) {
  for (uint32_t c = 0; c < color_count && c < s.attachments.size(); ++c) {
    const AttachmentBlend& b = s.attachments[c];
    if (b.enable)
      for (VkBlendFactor f : {b.src_color, b.dst_color, b.src_alpha, b.dst_alpha})
        if (is_src1(f)) return true;
  }
  return false;
}

std::vector<uint32_t> encode_fragment_state(const FragmentState& s, const FramebufferLayout& layout) {
  std::vector<uint32_t> w(rec::kFsStateWords, 0u);
  uint32_t flags = 0;
  if (layout.dual_source && uses_dual_source(s, layout.color_count)) flags |= rec::kFsFlagDualSource;
  if (s.depth_test) flags |= rec::kFsFlagDepthTest | (s.depth_write ? rec::kFsFlagDepthWrite : 0u);
  flags |= uint32_t(s.depth_compare) << rec::kFsDepthCompareShift;
  if (s.stencil_test) flags |= rec::kFsFlagStencilTest;
  if (s.logic_op_enable) flags |= rec::kFsFlagLogicOp | (uint32_t(s.logic_op) << rec::kFsLogicOpShift);
  w[rec::kFsWordFlags] = flags;
  w[rec::kFsWordColorCount] = layout.color_count;
  w[rec::kFsWordDepthFormat] = layout.depth_format;
  w[rec::kFsWordHasStencil] = layout.stencil ? 1u : 0u;
  w[rec::kFsWordSlotWords] = layout.slot_words;
  w[rec::kFsWordDepthOffset] = layout.depth_offset;
  w[rec::kFsWordStencilOffset] = layout.stencil_offset;
  w[rec::kFsWordMinDepth] = float_bits(std::min(s.min_depth, s.max_depth));
  w[rec::kFsWordMaxDepth] = float_bits(std::max(s.min_depth, s.max_depth));
  for (uint32_t k = 0; k < 4; ++k) w[rec::kFsWordBlendConstant + k] = float_bits(s.blend_constants[k]);
  const auto stencil = [&w](uint32_t ops_word, const StencilFace& f) {
    w[ops_word] = rec::pom_stencil_ops(f.fail_op, f.pass_op, f.depth_fail_op, f.compare_op);
    w[ops_word + 1] = rec::pom_stencil_masks(f.compare_mask, f.write_mask, f.reference);
  };
  stencil(rec::kFsWordStencilFront, s.front);
  stencil(rec::kFsWordStencilBack, s.back);
  for (uint32_t c = 0; c < layout.color_count; ++c) {
    const uint32_t format = layout.color_format[c];
    const AttachmentBlend& b = s.attachments[c];
    const uint32_t channels = rec::pom_color_format_channels(format);
    const uint32_t format_mask = channels == 1 ? 1u : channels == 2 ? 3u : 15u;
    const uint32_t base = rec::kFsWordAttachments + rec::kFsAttachmentWords * c;
    w[base + rec::kFsAttFormat] = format;
    w[base + rec::kFsAttOffset] = layout.color_offset[c];
    uint32_t mask_word = b.write_mask & format_mask;
    // llvmpipe disables blending on pure integer targets.
    if (b.enable && format != rec::kColorFormatR32UI) {
      uint32_t sc = b.src_color, dc = b.dst_color, co = b.color_op, sa = b.src_alpha, da = b.dst_alpha, ao = b.alpha_op;
      // lavapipe: llvmpipe applies the factors before MIN / MAX, so they become ONE.
      if (co == VK_BLEND_OP_MIN || co == VK_BLEND_OP_MAX) sc = dc = VK_BLEND_FACTOR_ONE;
      if (ao == VK_BLEND_OP_MIN || ao == VK_BLEND_OP_MAX) sa = da = VK_BLEND_FACTOR_ONE;
      const bool floating = is_float_blend(format);
      if (channels < 4) {  // make_variant_key: no destination alpha, alpha follows colour
        sc = without_dst_alpha(sc, !floating);
        dc = without_dst_alpha(dc, !floating);
        sa = sc;
        da = dc;
        ao = co;
      }
      // lp_build_blend_aos: not_alpha_dependent as it computes it, or a one-channel vector.
      const bool same = (sc == dc && sa == da) || channels == 1;
      const uint32_t color_path = blend_path(co, sc, dc, same, floating);
      const uint32_t alpha_path = ao != co ? blend_path(ao, sa, da, same, floating) : color_path;
      w[base + rec::kFsAttBlend] = rec::pom_blend_word(sc, dc, co, sa, da, ao);
      mask_word |= (color_path << 8) | (alpha_path << 12);
    }
    w[base + rec::kFsAttWriteMask] = mask_word;
  }
  return w;
}

FragmentSpecialization fragment_specialization(const std::vector<uint32_t>& w, uint32_t visualisation) {
  FragmentSpecialization spec{};
  const uint32_t colors = std::min(w[rec::kFsWordColorCount], rec::kMaxColorAttachments);
  spec[rec::kFsSpecColorCount] = colors;
  for (uint32_t c = 0; c < colors; ++c) {
    const uint32_t base = rec::kFsWordAttachments + rec::kFsAttachmentWords * c;
    spec[rec::kFsSpecFormats] |= (w[base + rec::kFsAttFormat] & 15u) << (4 * c);
    if (w[base + rec::kFsAttBlend] & rec::kBlendEnable) spec[rec::kFsSpecBlend] |= 1u << c;
  }
  const uint32_t flags = w[rec::kFsWordFlags];
  const uint32_t depth_format = w[rec::kFsWordDepthFormat];
  uint32_t f = 0;
  if (flags & rec::kFsFlagLogicOp) f |= rec::kFsSpecFlagLogicOp;
  if ((flags & rec::kFsFlagDepthTest) && depth_format != rec::kDepthFormatNone) f |= rec::kFsSpecFlagDepthTest;
  if ((flags & rec::kFsFlagStencilTest) && w[rec::kFsWordHasStencil]) f |= rec::kFsSpecFlagStencil;
  if (flags & rec::kFsFlagDualSource) f |= rec::kFsSpecFlagDualSource;
  f |= (depth_format & 3u) << rec::kFsSpecDepthFormatShift;
  f |= (visualisation & 3u) << rec::kFsSpecVisualisationShift;
  spec[rec::kFsSpecFlags] = f;
  return spec;
}

FragmentSpecialization fragment_specialization(const std::vector<std::vector<uint32_t>>& states_words,
                                               uint32_t visualisation) {
  FragmentSpecialization spec{};
  for (const std::vector<uint32_t>& words : states_words) {
    const FragmentSpecialization one = fragment_specialization(words, visualisation);
    // Counts, formats, the depth format and the visualisation are the framebuffer's and
    // the same in every state; the enables are a union.
    for (uint32_t k = 0; k < rec::kFsSpecWords; ++k) spec[k] |= one[k];
  }
  if (states_words.size() > 1) spec[rec::kFsSpecFlags] |= rec::kFsSpecFlagStates;
  return spec;
}

}  // namespace pom::machine
