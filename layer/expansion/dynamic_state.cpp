// Dynamic state of the graphics bind point and its resolution per draw (dynamic_state.h).
#include "expansion/dynamic_state.h"

#include <utility>

namespace pom {
namespace {

template <typename T>
T& grow_to(std::vector<T>& v, size_t index) {
  if (v.size() <= index) v.resize(index + 1);
  return v[index];
}

// Each face the mask names.
template <typename Set>
void for_faces(VkStencilFaceFlags mask, Set set) {
  if (mask & VK_STENCIL_FACE_FRONT_BIT) set(0);
  if (mask & VK_STENCIL_FACE_BACK_BIT) set(1);
}

void set_vertex_input(const CmdSetVertexInputEXT& c, DynamicState& s) {
  DynamicState::VertexInput input;
  for (uint32_t i = 0; i < c.vertexBindingDescriptionCount; ++i) {
    const VkVertexInputBindingDescription2EXT& b = c.pVertexBindingDescriptions[i];
    input.bindings.push_back({b.binding, b.stride, b.inputRate});
    input.divisors = input.divisors || b.divisor != 1;
    // The strides are the binding-stride state too (a later vkCmdBindVertexBuffers2 may
    // replace them).
    grow_to(s.vertex_strides, b.binding) = b.stride;
  }
  for (uint32_t i = 0; i < c.vertexAttributeDescriptionCount; ++i) {
    const VkVertexInputAttributeDescription2EXT& a = c.pVertexAttributeDescriptions[i];
    input.attributes.push_back({a.location, a.binding, a.format, a.offset});
  }
  s.vertex_input = std::move(input);
}

// The state value, or the reason it is missing: `dynamic` says whether the pipeline takes
// it from the command buffer.
template <typename T>
bool pick(bool dynamic, const std::optional<T>& set, const T& fixed, T* out) {
  if (!dynamic) {
    *out = fixed;
    return true;
  }
  if (!set) return false;
  *out = *set;
  return true;
}

bool is_constant_factor(VkBlendFactor f) {
  return f == VK_BLEND_FACTOR_CONSTANT_COLOR || f == VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_COLOR ||
         f == VK_BLEND_FACTOR_CONSTANT_ALPHA || f == VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_ALPHA;
}

std::string not_set(const char* what) { return std::string("a draw whose dynamic ") + what + " is not set"; }

std::string resolve_viewports(const GraphicsPipelineState& p, const DynamicState& d, DrawState* out) {
  const bool viewports_dynamic = p.is_dynamic(VK_DYNAMIC_STATE_VIEWPORT) || p.is_dynamic(VK_DYNAMIC_STATE_VIEWPORT_WITH_COUNT);
  const bool scissors_dynamic = p.is_dynamic(VK_DYNAMIC_STATE_SCISSOR) || p.is_dynamic(VK_DYNAMIC_STATE_SCISSOR_WITH_COUNT);
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_VIEWPORT_WITH_COUNT), d.viewport_count, p.viewport.viewport_count,
            &out->viewport_count))
    return not_set("viewport count");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_SCISSOR_WITH_COUNT), d.scissor_count, p.viewport.scissor_count,
            &out->scissor_count))
    return not_set("scissor count");
  if (out->viewport_count == 0 || out->scissor_count == 0) return "a draw without a viewport or scissor";
  // Every viewport and scissor up to the count must be set (a ViewportIndex output uses them).
  for (uint32_t i = 0; i < out->viewport_count; ++i) {
    const bool set = viewports_dynamic ? i < d.viewports.size() && d.viewports[i] : i < p.viewport.viewports.size();
    if (!set) return not_set("viewport");
  }
  for (uint32_t i = 0; i < out->scissor_count; ++i) {
    const bool set = scissors_dynamic ? i < d.scissors.size() && d.scissors[i] : i < p.viewport.scissors.size();
    if (!set) return not_set("scissor");
  }
  out->viewport = viewports_dynamic ? *d.viewports[0] : p.viewport.viewports[0];
  out->scissor = scissors_dynamic ? *d.scissors[0] : p.viewport.scissors[0];
  out->viewports.clear();
  out->scissors.clear();
  for (uint32_t i = 0; i < out->viewport_count; ++i)
    out->viewports.push_back(viewports_dynamic ? *d.viewports[i] : p.viewport.viewports[i]);
  for (uint32_t i = 0; i < out->scissor_count; ++i)
    out->scissors.push_back(scissors_dynamic ? *d.scissors[i] : p.viewport.scissors[i]);
  return "";
}

std::string resolve_rasterization(const GraphicsPipelineState& p, const DynamicState& d, DrawState* out) {
  RasterizationState& r = out->rasterization;
  r = p.rasterization;
  bool ok = pick(p.is_dynamic(VK_DYNAMIC_STATE_RASTERIZER_DISCARD_ENABLE), d.rasterizer_discard,
                 p.rasterization.rasterizer_discard, &r.rasterizer_discard);
  if (!ok) return not_set("rasterizer discard");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_CULL_MODE), d.cull_mode, p.rasterization.cull_mode, &r.cull_mode))
    return not_set("cull mode");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_FRONT_FACE), d.front_face, p.rasterization.front_face, &r.front_face))
    return not_set("front face");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_DEPTH_BIAS_ENABLE), d.depth_bias_enable, p.rasterization.depth_bias,
            &r.depth_bias))
    return not_set("depth bias enable");
  const DynamicState::DepthBias fixed{p.rasterization.depth_bias_constant, p.rasterization.depth_bias_clamp,
                                      p.rasterization.depth_bias_slope};
  DynamicState::DepthBias bias;
  // The factors matter only while the bias is on.
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_DEPTH_BIAS) && r.depth_bias, d.depth_bias, fixed, &bias))
    return not_set("depth bias");
  r.depth_bias_constant = bias.constant;
  r.depth_bias_clamp = bias.clamp;
  r.depth_bias_slope = bias.slope;
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_LINE_WIDTH), d.line_width, p.rasterization.line_width, &r.line_width))
    return not_set("line width");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_DEPTH_CLAMP_ENABLE_EXT), d.depth_clamp, p.rasterization.depth_clamp,
            &r.depth_clamp))
    return not_set("depth clamp enable");
  // Without a depth-clip state the z planes clip exactly when depth clamp is off, the
  // dynamic clamp included.
  const bool fixed_clip = p.rasterization.depth_clip_explicit ? p.rasterization.depth_clip : !r.depth_clamp;
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_DEPTH_CLIP_ENABLE_EXT), d.depth_clip, fixed_clip, &r.depth_clip))
    return not_set("depth clip enable");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_POLYGON_MODE_EXT), d.polygon_mode, p.rasterization.polygon_mode,
            &r.polygon_mode))
    return not_set("polygon mode");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_PROVOKING_VERTEX_MODE_EXT), d.provoking_vertex_last,
            p.rasterization.provoking_vertex_last, &r.provoking_vertex_last))
    return not_set("provoking vertex mode");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_LINE_RASTERIZATION_MODE_EXT), d.line_mode, p.rasterization.line_mode,
            &r.line_mode))
    return not_set("line rasterization mode");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_LINE_STIPPLE_ENABLE_EXT), d.line_stipple_enable, p.rasterization.line_stipple,
            &r.line_stipple))
    return not_set("line stipple enable");
  // The factor and pattern matter only while stippling is on.
  const std::pair<uint32_t, uint16_t> fixed_stipple{p.rasterization.line_stipple_factor,
                                                    p.rasterization.line_stipple_pattern};
  std::pair<uint32_t, uint16_t> stipple;
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_LINE_STIPPLE_EXT) && r.line_stipple, d.line_stipple, fixed_stipple, &stipple))
    return not_set("line stipple");
  r.line_stipple_factor = stipple.first;
  r.line_stipple_pattern = stipple.second;
  return "";
}

std::string resolve_depth_stencil(const GraphicsPipelineState& p, const DynamicState& d, DrawState* out) {
  out->depth_stencil_present = p.depth_stencil.present;
  if (!p.depth_stencil.present) return "";  // no depth/stencil attachment: nothing to resolve
  VkPipelineDepthStencilStateCreateInfo& ds = out->depth_stencil;
  ds = p.depth_stencil.info;
  const VkPipelineDepthStencilStateCreateInfo& fixed = p.depth_stencil.info;
  bool value = false;
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_DEPTH_TEST_ENABLE), d.depth_test, bool(fixed.depthTestEnable), &value))
    return not_set("depth test enable");
  ds.depthTestEnable = value;
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_DEPTH_WRITE_ENABLE), d.depth_write, bool(fixed.depthWriteEnable), &value))
    return not_set("depth write enable");
  ds.depthWriteEnable = value;
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_DEPTH_BOUNDS_TEST_ENABLE), d.depth_bounds_test,
            bool(fixed.depthBoundsTestEnable), &value))
    return not_set("depth bounds test enable");
  ds.depthBoundsTestEnable = value;
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_STENCIL_TEST_ENABLE), d.stencil_test, bool(fixed.stencilTestEnable), &value))
    return not_set("stencil test enable");
  ds.stencilTestEnable = value;
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_DEPTH_COMPARE_OP), d.depth_compare, fixed.depthCompareOp, &ds.depthCompareOp))
    return not_set("depth compare op");
  // Without the stencil test no stencil op, value or mask is used, so one the application
  // never set (vkd3d leaves them unset) is no reason to refuse the draw.
  if (!ds.stencilTestEnable) return "";
  VkStencilOpState* faces[2] = {&ds.front, &ds.back};
  for (int face = 0; face < 2; ++face) {
    VkStencilOpState& f = *faces[face];
    const DynamicState::StencilOps fixed_ops{f.failOp, f.passOp, f.depthFailOp, f.compareOp};
    DynamicState::StencilOps ops;
    if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_STENCIL_OP), d.stencil_ops[face], fixed_ops, &ops))
      return not_set("stencil op");
    f.failOp = ops.fail;
    f.passOp = ops.pass;
    f.depthFailOp = ops.depth_fail;
    f.compareOp = ops.compare;
    if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_STENCIL_REFERENCE), d.stencil_reference[face], f.reference, &f.reference) ||
        !pick(p.is_dynamic(VK_DYNAMIC_STATE_STENCIL_COMPARE_MASK), d.stencil_compare_mask[face], f.compareMask,
              &f.compareMask) ||
        !pick(p.is_dynamic(VK_DYNAMIC_STATE_STENCIL_WRITE_MASK), d.stencil_write_mask[face], f.writeMask, &f.writeMask))
      return not_set("stencil value");
  }
  return "";
}

std::string resolve_vertex_input(const GraphicsPipelineState& p, const DynamicState& d, DrawState* out) {
  if (p.is_dynamic(VK_DYNAMIC_STATE_VERTEX_INPUT_EXT)) {
    if (!d.vertex_input) return not_set("vertex input");
    if (d.vertex_input->divisors) return "a vertex attribute divisor";
    out->vertex_bindings = d.vertex_input->bindings;
    out->vertex_attributes = d.vertex_input->attributes;
  } else {
    out->vertex_bindings = p.vertex_input.bindings;
    out->vertex_attributes = p.vertex_input.attributes;
  }
  const bool strides_dynamic =
      p.is_dynamic(VK_DYNAMIC_STATE_VERTEX_INPUT_BINDING_STRIDE) || p.is_dynamic(VK_DYNAMIC_STATE_VERTEX_INPUT_EXT);
  if (!strides_dynamic) return "";
  for (VkVertexInputBindingDescription& b : out->vertex_bindings) {
    if (b.binding >= d.vertex_strides.size() || !d.vertex_strides[b.binding]) return not_set("vertex binding stride");
    b.stride = *d.vertex_strides[b.binding];
  }
  return "";
}

bool set_to(VkBool32 v) { return v != VK_FALSE; }

// The commands of VK_EXT_extended_dynamic_state3, VK_EXT_line_rasterization's stipple,
// VK_EXT_color_write_enable and extended dynamic state 2's logic op.
void apply_dynamic_state3_command(const CommandHeader& cmd, DynamicState& s) {
  switch (cmd.type) {
    case CmdType::CmdSetLogicOpEXT: s.logic_op = static_cast<const CmdSetLogicOpEXT&>(cmd).logicOp; break;
    case CmdType::CmdSetDepthClampEnableEXT:
      s.depth_clamp = set_to(static_cast<const CmdSetDepthClampEnableEXT&>(cmd).depthClampEnable);
      break;
    case CmdType::CmdSetDepthClipEnableEXT:
      s.depth_clip = set_to(static_cast<const CmdSetDepthClipEnableEXT&>(cmd).depthClipEnable);
      break;
    case CmdType::CmdSetDepthClipNegativeOneToOneEXT:
      s.negative_one_to_one = set_to(static_cast<const CmdSetDepthClipNegativeOneToOneEXT&>(cmd).negativeOneToOne);
      break;
    case CmdType::CmdSetPolygonModeEXT: s.polygon_mode = static_cast<const CmdSetPolygonModeEXT&>(cmd).polygonMode; break;
    case CmdType::CmdSetProvokingVertexModeEXT:
      s.provoking_vertex_last = static_cast<const CmdSetProvokingVertexModeEXT&>(cmd).provokingVertexMode ==
                                VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT;
      break;
    case CmdType::CmdSetLineRasterizationModeEXT:
      s.line_mode = static_cast<const CmdSetLineRasterizationModeEXT&>(cmd).lineRasterizationMode;
      break;
    case CmdType::CmdSetLineStippleEnableEXT:
      s.line_stipple_enable = set_to(static_cast<const CmdSetLineStippleEnableEXT&>(cmd).stippledLineEnable);
      break;
    case CmdType::CmdSetLineStippleEXT: {
      auto& c = static_cast<const CmdSetLineStippleEXT&>(cmd);
      s.line_stipple = std::make_pair(c.lineStippleFactor, c.lineStipplePattern);
      break;
    }
    case CmdType::CmdSetRasterizationSamplesEXT:
      s.rasterization_samples = static_cast<const CmdSetRasterizationSamplesEXT&>(cmd).rasterizationSamples;
      break;
    case CmdType::CmdSetSampleMaskEXT: {
      auto& c = static_cast<const CmdSetSampleMaskEXT&>(cmd);
      const uint32_t words = (static_cast<uint32_t>(c.samples) + 31u) / 32u;
      s.sample_mask = std::vector<VkSampleMask>(c.pSampleMask, c.pSampleMask + words);
      break;
    }
    case CmdType::CmdSetAlphaToCoverageEnableEXT:
      s.alpha_to_coverage = set_to(static_cast<const CmdSetAlphaToCoverageEnableEXT&>(cmd).alphaToCoverageEnable);
      break;
    case CmdType::CmdSetAlphaToOneEnableEXT:
      s.alpha_to_one = set_to(static_cast<const CmdSetAlphaToOneEnableEXT&>(cmd).alphaToOneEnable);
      break;
    case CmdType::CmdSetLogicOpEnableEXT:
      s.logic_op_enable = set_to(static_cast<const CmdSetLogicOpEnableEXT&>(cmd).logicOpEnable);
      break;
    case CmdType::CmdSetColorBlendEnableEXT: {
      auto& c = static_cast<const CmdSetColorBlendEnableEXT&>(cmd);
      for (uint32_t i = 0; i < c.attachmentCount; ++i)
        grow_to(s.color_blend_enables, c.firstAttachment + i) = set_to(c.pColorBlendEnables[i]);
      break;
    }
    case CmdType::CmdSetColorBlendEquationEXT: {
      auto& c = static_cast<const CmdSetColorBlendEquationEXT&>(cmd);
      for (uint32_t i = 0; i < c.attachmentCount; ++i)
        grow_to(s.color_blend_equations, c.firstAttachment + i) = c.pColorBlendEquations[i];
      break;
    }
    case CmdType::CmdSetColorWriteMaskEXT: {
      auto& c = static_cast<const CmdSetColorWriteMaskEXT&>(cmd);
      for (uint32_t i = 0; i < c.attachmentCount; ++i)
        grow_to(s.color_write_masks, c.firstAttachment + i) = c.pColorWriteMasks[i];
      break;
    }
    case CmdType::CmdSetColorWriteEnableEXT: {
      auto& c = static_cast<const CmdSetColorWriteEnableEXT&>(cmd);
      uint32_t enables = ~0u;  // attachments beyond the count: as the spec's default
      for (uint32_t i = 0; i < c.attachmentCount && i < 32; ++i)
        if (!c.pColorWriteEnables[i]) enables &= ~(1u << i);
      s.color_write_enables = enables;
      break;
    }
    default: break;  // patch control points, tessellation domain origin: not kept
  }
}

// The state of index `i` of a per-attachment dynamic array, if set.
template <typename T>
std::optional<T> at(const std::vector<std::optional<T>>& v, size_t i) {
  return i < v.size() ? v[i] : std::nullopt;
}

std::string resolve_multisample(const GraphicsPipelineState& p, const DynamicState& d, DrawState* out) {
  MultisampleState& m = out->multisample;
  m = p.multisample;
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_RASTERIZATION_SAMPLES_EXT), d.rasterization_samples, p.multisample.samples,
            &m.samples))
    return not_set("rasterization samples");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_SAMPLE_MASK_EXT), d.sample_mask, p.multisample.sample_mask, &m.sample_mask))
    return not_set("sample mask");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_ALPHA_TO_COVERAGE_ENABLE_EXT), d.alpha_to_coverage,
            p.multisample.alpha_to_coverage, &m.alpha_to_coverage))
    return not_set("alpha to coverage enable");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_ALPHA_TO_ONE_ENABLE_EXT), d.alpha_to_one, p.multisample.alpha_to_one,
            &m.alpha_to_one))
    return not_set("alpha to one enable");
  return "";
}

// The blend state with the dynamic enables, equations, write masks, colour write enables
// (an attachment not enabled is written as with write mask 0, as lavapipe does) and logic op.
std::string resolve_color_blend(const GraphicsPipelineState& p, const DynamicState& d, DrawState* out) {
  ColorBlendState& b = out->color_blend;
  b = p.color_blend;
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_LOGIC_OP_ENABLE_EXT), d.logic_op_enable, p.color_blend.logic_op_enable,
            &b.logic_op_enable))
    return not_set("logic op enable");
  // The op matters only while logic ops are on.
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_LOGIC_OP_EXT) && b.logic_op_enable, d.logic_op, p.color_blend.logic_op,
            &b.logic_op))
    return not_set("logic op");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_COLOR_WRITE_ENABLE_EXT), d.color_write_enables,
            p.color_blend.color_write_enables, &b.color_write_enables))
    return not_set("colour write enable");
  for (size_t c = 0; c < b.attachments.size(); ++c) {
    VkPipelineColorBlendAttachmentState& a = b.attachments[c];
    bool enable = a.blendEnable;
    if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_COLOR_BLEND_ENABLE_EXT), at(d.color_blend_enables, c), bool(enable), &enable))
      return not_set("colour blend enable");
    a.blendEnable = enable;
    const VkColorBlendEquationEXT fixed{a.srcColorBlendFactor, a.dstColorBlendFactor, a.colorBlendOp,
                                        a.srcAlphaBlendFactor, a.dstAlphaBlendFactor, a.alphaBlendOp};
    VkColorBlendEquationEXT equation;
    // The equation matters only while blending is on.
    if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_COLOR_BLEND_EQUATION_EXT) && a.blendEnable, at(d.color_blend_equations, c),
              fixed, &equation))
      return not_set("colour blend equation");
    a.srcColorBlendFactor = equation.srcColorBlendFactor;
    a.dstColorBlendFactor = equation.dstColorBlendFactor;
    a.colorBlendOp = equation.colorBlendOp;
    a.srcAlphaBlendFactor = equation.srcAlphaBlendFactor;
    a.dstAlphaBlendFactor = equation.dstAlphaBlendFactor;
    a.alphaBlendOp = equation.alphaBlendOp;
    if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_COLOR_WRITE_MASK_EXT), at(d.color_write_masks, c), a.colorWriteMask,
              &a.colorWriteMask))
      return not_set("colour write mask");
    if (c < 32 && (b.color_write_enables & (1u << c)) == 0) a.colorWriteMask = 0;
  }
  return "";
}

}  // namespace

bool is_dynamic_state_command(CmdType type) {
  switch (type) {
    case CmdType::CmdSetViewport:
    case CmdType::CmdSetScissor:
    case CmdType::CmdSetViewportWithCount:
    case CmdType::CmdSetScissorWithCount:
    case CmdType::CmdSetPrimitiveTopology:
    case CmdType::CmdSetPrimitiveRestartEnable:
    case CmdType::CmdSetRasterizerDiscardEnable:
    case CmdType::CmdSetCullMode:
    case CmdType::CmdSetFrontFace:
    case CmdType::CmdSetDepthBiasEnable:
    case CmdType::CmdSetDepthBias:
    case CmdType::CmdSetLineWidth:
    case CmdType::CmdSetDepthTestEnable:
    case CmdType::CmdSetDepthWriteEnable:
    case CmdType::CmdSetDepthCompareOp:
    case CmdType::CmdSetDepthBoundsTestEnable:
    case CmdType::CmdSetDepthBounds:
    case CmdType::CmdSetStencilTestEnable:
    case CmdType::CmdSetStencilOp:
    case CmdType::CmdSetStencilReference:
    case CmdType::CmdSetStencilCompareMask:
    case CmdType::CmdSetStencilWriteMask:
    case CmdType::CmdSetBlendConstants:
    case CmdType::CmdSetVertexInputEXT:
    case CmdType::CmdSetLogicOpEXT:
    case CmdType::CmdSetDepthClampEnableEXT:
    case CmdType::CmdSetDepthClipEnableEXT:
    case CmdType::CmdSetDepthClipNegativeOneToOneEXT:
    case CmdType::CmdSetPolygonModeEXT:
    case CmdType::CmdSetProvokingVertexModeEXT:
    case CmdType::CmdSetLineRasterizationModeEXT:
    case CmdType::CmdSetLineStippleEnableEXT:
    case CmdType::CmdSetLineStippleEXT:
    case CmdType::CmdSetRasterizationSamplesEXT:
    case CmdType::CmdSetSampleMaskEXT:
    case CmdType::CmdSetAlphaToCoverageEnableEXT:
    case CmdType::CmdSetAlphaToOneEnableEXT:
    case CmdType::CmdSetLogicOpEnableEXT:
    case CmdType::CmdSetColorBlendEnableEXT:
    case CmdType::CmdSetColorBlendEquationEXT:
    case CmdType::CmdSetColorWriteMaskEXT:
    case CmdType::CmdSetColorWriteEnableEXT:
    case CmdType::CmdSetPatchControlPointsEXT:
    case CmdType::CmdSetTessellationDomainOriginEXT: return true;
    default: return false;
  }
}

void apply_dynamic_state_command(const CommandHeader& cmd, DynamicState& s) {
  switch (cmd.type) {
    case CmdType::CmdSetViewport: {
      auto& c = static_cast<const CmdSetViewport&>(cmd);
      for (uint32_t i = 0; i < c.viewportCount; ++i) grow_to(s.viewports, c.firstViewport + i) = c.pViewports[i];
      break;
    }
    case CmdType::CmdSetScissor: {
      auto& c = static_cast<const CmdSetScissor&>(cmd);
      for (uint32_t i = 0; i < c.scissorCount; ++i) grow_to(s.scissors, c.firstScissor + i) = c.pScissors[i];
      break;
    }
    case CmdType::CmdSetViewportWithCount: {
      auto& c = static_cast<const CmdSetViewportWithCount&>(cmd);
      s.viewport_count = c.viewportCount;
      for (uint32_t i = 0; i < c.viewportCount; ++i) grow_to(s.viewports, i) = c.pViewports[i];
      break;
    }
    case CmdType::CmdSetScissorWithCount: {
      auto& c = static_cast<const CmdSetScissorWithCount&>(cmd);
      s.scissor_count = c.scissorCount;
      for (uint32_t i = 0; i < c.scissorCount; ++i) grow_to(s.scissors, i) = c.pScissors[i];
      break;
    }
    case CmdType::CmdSetPrimitiveTopology:
      s.topology = static_cast<const CmdSetPrimitiveTopology&>(cmd).primitiveTopology;
      break;
    case CmdType::CmdSetPrimitiveRestartEnable:
      s.primitive_restart = static_cast<const CmdSetPrimitiveRestartEnable&>(cmd).primitiveRestartEnable != VK_FALSE;
      break;
    case CmdType::CmdSetRasterizerDiscardEnable:
      s.rasterizer_discard = static_cast<const CmdSetRasterizerDiscardEnable&>(cmd).rasterizerDiscardEnable != VK_FALSE;
      break;
    case CmdType::CmdSetCullMode: s.cull_mode = static_cast<const CmdSetCullMode&>(cmd).cullMode; break;
    case CmdType::CmdSetFrontFace: s.front_face = static_cast<const CmdSetFrontFace&>(cmd).frontFace; break;
    case CmdType::CmdSetDepthBiasEnable:
      s.depth_bias_enable = static_cast<const CmdSetDepthBiasEnable&>(cmd).depthBiasEnable != VK_FALSE;
      break;
    case CmdType::CmdSetDepthBias: {
      auto& c = static_cast<const CmdSetDepthBias&>(cmd);
      s.depth_bias = DynamicState::DepthBias{c.depthBiasConstantFactor, c.depthBiasClamp, c.depthBiasSlopeFactor};
      break;
    }
    case CmdType::CmdSetLineWidth: s.line_width = static_cast<const CmdSetLineWidth&>(cmd).lineWidth; break;
    case CmdType::CmdSetDepthTestEnable:
      s.depth_test = static_cast<const CmdSetDepthTestEnable&>(cmd).depthTestEnable != VK_FALSE;
      break;
    case CmdType::CmdSetDepthWriteEnable:
      s.depth_write = static_cast<const CmdSetDepthWriteEnable&>(cmd).depthWriteEnable != VK_FALSE;
      break;
    case CmdType::CmdSetDepthCompareOp:
      s.depth_compare = static_cast<const CmdSetDepthCompareOp&>(cmd).depthCompareOp;
      break;
    case CmdType::CmdSetDepthBoundsTestEnable:
      s.depth_bounds_test = static_cast<const CmdSetDepthBoundsTestEnable&>(cmd).depthBoundsTestEnable != VK_FALSE;
      break;
    case CmdType::CmdSetDepthBounds:
      // The bounds matter only to the depth bounds test, which lavapipe cannot enable
      // (no depthBounds feature; resolve_draw_state refuses it anyway).
      break;
    case CmdType::CmdSetStencilTestEnable:
      s.stencil_test = static_cast<const CmdSetStencilTestEnable&>(cmd).stencilTestEnable != VK_FALSE;
      break;
    case CmdType::CmdSetStencilOp: {
      auto& c = static_cast<const CmdSetStencilOp&>(cmd);
      for_faces(c.faceMask, [&](int face) {
        s.stencil_ops[face] = DynamicState::StencilOps{c.failOp, c.passOp, c.depthFailOp, c.compareOp};
      });
      break;
    }
    case CmdType::CmdSetStencilReference: {
      auto& c = static_cast<const CmdSetStencilReference&>(cmd);
      for_faces(c.faceMask, [&](int face) { s.stencil_reference[face] = c.reference; });
      break;
    }
    case CmdType::CmdSetStencilCompareMask: {
      auto& c = static_cast<const CmdSetStencilCompareMask&>(cmd);
      for_faces(c.faceMask, [&](int face) { s.stencil_compare_mask[face] = c.compareMask; });
      break;
    }
    case CmdType::CmdSetStencilWriteMask: {
      auto& c = static_cast<const CmdSetStencilWriteMask&>(cmd);
      for_faces(c.faceMask, [&](int face) { s.stencil_write_mask[face] = c.writeMask; });
      break;
    }
    case CmdType::CmdSetBlendConstants: {
      auto& c = static_cast<const CmdSetBlendConstants&>(cmd);
      s.blend_constants = std::array<float, 4>{c.blendConstants[0], c.blendConstants[1], c.blendConstants[2],
                                               c.blendConstants[3]};
      break;
    }
    case CmdType::CmdSetVertexInputEXT: set_vertex_input(static_cast<const CmdSetVertexInputEXT&>(cmd), s); break;
    default: apply_dynamic_state3_command(cmd, s); break;
  }
}

void set_vertex_strides(uint32_t first_binding, uint32_t count, const VkDeviceSize* strides, DynamicState& s) {
  if (!strides) return;
  for (uint32_t i = 0; i < count; ++i) grow_to(s.vertex_strides, first_binding + i) = static_cast<uint32_t>(strides[i]);
}

void forget_static_states(const GraphicsPipelineState* p, DynamicState& s) {
  auto dynamic = [p](VkDynamicState state) { return p && p->is_dynamic(state); };
  if (!dynamic(VK_DYNAMIC_STATE_VIEWPORT) && !dynamic(VK_DYNAMIC_STATE_VIEWPORT_WITH_COUNT)) s.viewports.clear();
  if (!dynamic(VK_DYNAMIC_STATE_SCISSOR) && !dynamic(VK_DYNAMIC_STATE_SCISSOR_WITH_COUNT)) s.scissors.clear();
  if (!dynamic(VK_DYNAMIC_STATE_VIEWPORT_WITH_COUNT)) s.viewport_count.reset();
  if (!dynamic(VK_DYNAMIC_STATE_SCISSOR_WITH_COUNT)) s.scissor_count.reset();
  if (!dynamic(VK_DYNAMIC_STATE_PRIMITIVE_TOPOLOGY)) s.topology.reset();
  if (!dynamic(VK_DYNAMIC_STATE_PRIMITIVE_RESTART_ENABLE)) s.primitive_restart.reset();
  if (!dynamic(VK_DYNAMIC_STATE_RASTERIZER_DISCARD_ENABLE)) s.rasterizer_discard.reset();
  if (!dynamic(VK_DYNAMIC_STATE_CULL_MODE)) s.cull_mode.reset();
  if (!dynamic(VK_DYNAMIC_STATE_FRONT_FACE)) s.front_face.reset();
  if (!dynamic(VK_DYNAMIC_STATE_DEPTH_BIAS_ENABLE)) s.depth_bias_enable.reset();
  if (!dynamic(VK_DYNAMIC_STATE_DEPTH_BIAS)) s.depth_bias.reset();
  if (!dynamic(VK_DYNAMIC_STATE_LINE_WIDTH)) s.line_width.reset();
  if (!dynamic(VK_DYNAMIC_STATE_DEPTH_TEST_ENABLE)) s.depth_test.reset();
  if (!dynamic(VK_DYNAMIC_STATE_DEPTH_WRITE_ENABLE)) s.depth_write.reset();
  if (!dynamic(VK_DYNAMIC_STATE_DEPTH_COMPARE_OP)) s.depth_compare.reset();
  if (!dynamic(VK_DYNAMIC_STATE_DEPTH_BOUNDS_TEST_ENABLE)) s.depth_bounds_test.reset();
  if (!dynamic(VK_DYNAMIC_STATE_STENCIL_TEST_ENABLE)) s.stencil_test.reset();
  for (int face = 0; face < 2; ++face) {
    if (!dynamic(VK_DYNAMIC_STATE_STENCIL_OP)) s.stencil_ops[face].reset();
    if (!dynamic(VK_DYNAMIC_STATE_STENCIL_REFERENCE)) s.stencil_reference[face].reset();
    if (!dynamic(VK_DYNAMIC_STATE_STENCIL_COMPARE_MASK)) s.stencil_compare_mask[face].reset();
    if (!dynamic(VK_DYNAMIC_STATE_STENCIL_WRITE_MASK)) s.stencil_write_mask[face].reset();
  }
  if (!dynamic(VK_DYNAMIC_STATE_BLEND_CONSTANTS)) s.blend_constants.reset();
  if (!dynamic(VK_DYNAMIC_STATE_VERTEX_INPUT_EXT)) s.vertex_input.reset();
  if (!dynamic(VK_DYNAMIC_STATE_VERTEX_INPUT_BINDING_STRIDE) && !dynamic(VK_DYNAMIC_STATE_VERTEX_INPUT_EXT))
    s.vertex_strides.clear();
  if (!dynamic(VK_DYNAMIC_STATE_DEPTH_CLAMP_ENABLE_EXT)) s.depth_clamp.reset();
  if (!dynamic(VK_DYNAMIC_STATE_DEPTH_CLIP_ENABLE_EXT)) s.depth_clip.reset();
  if (!dynamic(VK_DYNAMIC_STATE_DEPTH_CLIP_NEGATIVE_ONE_TO_ONE_EXT)) s.negative_one_to_one.reset();
  if (!dynamic(VK_DYNAMIC_STATE_POLYGON_MODE_EXT)) s.polygon_mode.reset();
  if (!dynamic(VK_DYNAMIC_STATE_PROVOKING_VERTEX_MODE_EXT)) s.provoking_vertex_last.reset();
  if (!dynamic(VK_DYNAMIC_STATE_LINE_RASTERIZATION_MODE_EXT)) s.line_mode.reset();
  if (!dynamic(VK_DYNAMIC_STATE_LINE_STIPPLE_ENABLE_EXT)) s.line_stipple_enable.reset();
  if (!dynamic(VK_DYNAMIC_STATE_LINE_STIPPLE_EXT)) s.line_stipple.reset();
  if (!dynamic(VK_DYNAMIC_STATE_RASTERIZATION_SAMPLES_EXT)) s.rasterization_samples.reset();
  if (!dynamic(VK_DYNAMIC_STATE_SAMPLE_MASK_EXT)) s.sample_mask.reset();
  if (!dynamic(VK_DYNAMIC_STATE_ALPHA_TO_COVERAGE_ENABLE_EXT)) s.alpha_to_coverage.reset();
  if (!dynamic(VK_DYNAMIC_STATE_ALPHA_TO_ONE_ENABLE_EXT)) s.alpha_to_one.reset();
  if (!dynamic(VK_DYNAMIC_STATE_LOGIC_OP_ENABLE_EXT)) s.logic_op_enable.reset();
  if (!dynamic(VK_DYNAMIC_STATE_LOGIC_OP_EXT)) s.logic_op.reset();
  if (!dynamic(VK_DYNAMIC_STATE_COLOR_BLEND_ENABLE_EXT)) s.color_blend_enables.clear();
  if (!dynamic(VK_DYNAMIC_STATE_COLOR_BLEND_EQUATION_EXT)) s.color_blend_equations.clear();
  if (!dynamic(VK_DYNAMIC_STATE_COLOR_WRITE_MASK_EXT)) s.color_write_masks.clear();
  if (!dynamic(VK_DYNAMIC_STATE_COLOR_WRITE_ENABLE_EXT)) s.color_write_enables.reset();
}

std::string resolve_draw_state(const GraphicsPipelineState& p, const DynamicState& d, DrawState* out) {
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_PRIMITIVE_TOPOLOGY), d.topology, p.input_assembly.topology, &out->topology))
    return not_set("primitive topology");
  if (!pick(p.is_dynamic(VK_DYNAMIC_STATE_PRIMITIVE_RESTART_ENABLE), d.primitive_restart,
            p.input_assembly.primitive_restart, &out->primitive_restart))
    return not_set("primitive restart enable");
  std::string reason = resolve_rasterization(p, d, out);
  // Without rasterization nothing below is used (and a pipeline with static discard need
  // not have it).
  if (reason.empty() && out->rasterization.rasterizer_discard) return resolve_vertex_input(p, d, out);
  if (reason.empty()) reason = resolve_viewports(p, d, out);
  if (reason.empty()) reason = resolve_depth_stencil(p, d, out);
  if (reason.empty()) reason = resolve_multisample(p, d, out);
  if (reason.empty()) reason = resolve_color_blend(p, d, out);
  if (reason.empty() && !pick(p.is_dynamic(VK_DYNAMIC_STATE_DEPTH_CLIP_NEGATIVE_ONE_TO_ONE_EXT), d.negative_one_to_one,
                              p.viewport.negative_one_to_one, &out->negative_one_to_one))
    reason = not_set("depth clip negative one to one");
  if (!reason.empty()) return reason;
  std::array<float, 4> constants;
  const std::array<float, 4> fixed{p.color_blend.blend_constants[0], p.color_blend.blend_constants[1],
                                   p.color_blend.blend_constants[2], p.color_blend.blend_constants[3]};
  if (pick(p.is_dynamic(VK_DYNAMIC_STATE_BLEND_CONSTANTS), d.blend_constants, fixed, &constants)) {
    for (int k = 0; k < 4; ++k) out->blend_constants[k] = constants[k];
  } else if (blends_with_factor(out->color_blend, is_constant_factor)) {
    return not_set("blend constants");  // unset constants that no blend factor reads are no reason
  }
  return resolve_vertex_input(p, d, out);
}

}  // namespace pom
