// pipeline_unsupported_reason and draw_state_unsupported_reason (render_pass_plan.h):
// which tracked graphics pipelines, and which of the states a draw resolves them to, the
// executor can render. Each check names the one thing the executor does not do yet, so
// the log line tells what to implement next.
#include <string>

#include "expansion/render_pass_plan.h"

namespace pom {
namespace {

std::string number(uint64_t v) { return std::to_string(v); }

std::string stages_reason(const GraphicsPipelineState& p) {
  if (p.has_tessellation) return "tessellation shaders";
  if (p.has_geometry) return "a geometry shader";
  if (p.has_mesh) return "task or mesh shaders";
  for (const ShaderStageState& s : p.stages) {
    if (s.stage != VK_SHADER_STAGE_VERTEX_BIT && s.stage != VK_SHADER_STAGE_FRAGMENT_BIT)
      return "shader stage " + number(s.stage);
    if (!s.spirv || s.spirv->empty()) return "a shader stage without SPIR-V";
  }
  if (!p.stage(VK_SHADER_STAGE_VERTEX_BIT)) return "no vertex shader";
  // Without a fragment shader the executor runs an empty one, as lavapipe does.
  return "";
}

// The dynamic states resolve_draw_state (dynamic_state.h) resolves.
bool dynamic_state_resolved(VkDynamicState d) {
  switch (d) {
    case VK_DYNAMIC_STATE_VIEWPORT:
    case VK_DYNAMIC_STATE_SCISSOR:
    case VK_DYNAMIC_STATE_LINE_WIDTH:
    case VK_DYNAMIC_STATE_DEPTH_BIAS:
    case VK_DYNAMIC_STATE_BLEND_CONSTANTS:
    case VK_DYNAMIC_STATE_DEPTH_BOUNDS:
    case VK_DYNAMIC_STATE_STENCIL_COMPARE_MASK:
    case VK_DYNAMIC_STATE_STENCIL_WRITE_MASK:
    case VK_DYNAMIC_STATE_STENCIL_REFERENCE:
    case VK_DYNAMIC_STATE_CULL_MODE:
    case VK_DYNAMIC_STATE_FRONT_FACE:
    case VK_DYNAMIC_STATE_PRIMITIVE_TOPOLOGY:
    case VK_DYNAMIC_STATE_VIEWPORT_WITH_COUNT:
    case VK_DYNAMIC_STATE_SCISSOR_WITH_COUNT:
    case VK_DYNAMIC_STATE_VERTEX_INPUT_BINDING_STRIDE:
    case VK_DYNAMIC_STATE_DEPTH_TEST_ENABLE:
    case VK_DYNAMIC_STATE_DEPTH_WRITE_ENABLE:
    case VK_DYNAMIC_STATE_DEPTH_COMPARE_OP:
    case VK_DYNAMIC_STATE_DEPTH_BOUNDS_TEST_ENABLE:
    case VK_DYNAMIC_STATE_STENCIL_TEST_ENABLE:
    case VK_DYNAMIC_STATE_STENCIL_OP:
    case VK_DYNAMIC_STATE_RASTERIZER_DISCARD_ENABLE:
    case VK_DYNAMIC_STATE_DEPTH_BIAS_ENABLE:
    case VK_DYNAMIC_STATE_PRIMITIVE_RESTART_ENABLE:
    case VK_DYNAMIC_STATE_VERTEX_INPUT_EXT:
    case VK_DYNAMIC_STATE_LOGIC_OP_EXT:
    case VK_DYNAMIC_STATE_DEPTH_CLAMP_ENABLE_EXT:
    case VK_DYNAMIC_STATE_DEPTH_CLIP_ENABLE_EXT:
    case VK_DYNAMIC_STATE_DEPTH_CLIP_NEGATIVE_ONE_TO_ONE_EXT:
    case VK_DYNAMIC_STATE_POLYGON_MODE_EXT:
    case VK_DYNAMIC_STATE_PROVOKING_VERTEX_MODE_EXT:
    case VK_DYNAMIC_STATE_LINE_RASTERIZATION_MODE_EXT:
    case VK_DYNAMIC_STATE_LINE_STIPPLE_ENABLE_EXT:
    case VK_DYNAMIC_STATE_LINE_STIPPLE_EXT:
    case VK_DYNAMIC_STATE_RASTERIZATION_SAMPLES_EXT:
    case VK_DYNAMIC_STATE_SAMPLE_MASK_EXT:
    case VK_DYNAMIC_STATE_ALPHA_TO_COVERAGE_ENABLE_EXT:
    case VK_DYNAMIC_STATE_ALPHA_TO_ONE_ENABLE_EXT:
    case VK_DYNAMIC_STATE_LOGIC_OP_ENABLE_EXT:
    case VK_DYNAMIC_STATE_COLOR_BLEND_ENABLE_EXT:
    case VK_DYNAMIC_STATE_COLOR_BLEND_EQUATION_EXT:
    case VK_DYNAMIC_STATE_COLOR_WRITE_MASK_EXT:
    case VK_DYNAMIC_STATE_COLOR_WRITE_ENABLE_EXT:
    // Tessellation only, which stages_reason refuses.
    case VK_DYNAMIC_STATE_PATCH_CONTROL_POINTS_EXT:
    case VK_DYNAMIC_STATE_TESSELLATION_DOMAIN_ORIGIN_EXT: return true;
    default: return false;
  }
}

// What the pipeline fixes that no dynamic state changes (the values that dynamic state may
// replace are checked per draw, draw_state_unsupported_reason).
std::string fixed_function_reason(const GraphicsPipelineState& p) {
  for (VkDynamicState d : p.dynamic_states)
    if (!dynamic_state_resolved(d)) return "dynamic state " + number(d);
  for (const VkVertexInputBindingDivisorDescriptionEXT& d : p.vertex_input.divisors)
    if (d.divisor != 1) return "a vertex attribute divisor";
  if (p.rasterization.has_extensions) return "a rasterization state extension";
  // With static rasterizer discard the remaining state is ignored (and was not copied).
  if (p.rasterization.rasterizer_discard && !p.is_dynamic(VK_DYNAMIC_STATE_RASTERIZER_DISCARD_ENABLE)) return "";
  if (p.viewport.has_extensions) return "a viewport state extension";
  // Samples, sample mask and alpha to coverage / one may be dynamic: checked per draw
  // (multisample_reason), static samples here already.
  if (p.multisample.sample_shading) return "sample shading";
  if (!p.is_dynamic(VK_DYNAMIC_STATE_RASTERIZATION_SAMPLES_EXT) && p.multisample.samples != VK_SAMPLE_COUNT_1_BIT)
    return "multisampling";
  return "";
}

// The machine draws one sample per pixel; a sample mask with sample 0 keeps every
// fragment, one without it drops them all (fragment_wrapper.cpp).
std::string multisample_reason(const MultisampleState& m) {
  if (m.samples != VK_SAMPLE_COUNT_1_BIT) return "multisampling";
  if (m.alpha_to_coverage || m.alpha_to_one) return "alpha to coverage/one";
  if (!m.sample_mask.empty() && (m.sample_mask[0] & 1u) == 0) return "a sample mask without sample 0";
  return "";
}

bool draws_lines(const DrawState& s) {
  switch (s.topology) {
    case VK_PRIMITIVE_TOPOLOGY_LINE_LIST:
    case VK_PRIMITIVE_TOPOLOGY_LINE_STRIP: return true;
    case VK_PRIMITIVE_TOPOLOGY_POINT_LIST: return false;
    default: return s.rasterization.polygon_mode == VK_POLYGON_MODE_LINE;
  }
}

// llvmpipe's lines are rectangular unless a pipeline asks for Bresenham ones (its
// non-rectangular setup, which the geometry stage reproduces) or smooth ones (the draw
// module's antialiased-line stage, not reproduced), and stippled in the draw module (as
// the geometry stage does).
std::string line_reason(const DrawState& s) {
  if (!draws_lines(s)) return "";
  const RasterizationState& r = s.rasterization;
  if (r.line_mode == VK_LINE_RASTERIZATION_MODE_RECTANGULAR_SMOOTH_EXT) return "smooth (antialiased) lines";
  // Stippled line lists and strips: the geometry stage's stipple stage (flat varyings
  // refused there, as it interpolates them); polygon-mode lines are stippled across a
  // triangle's edges, which it does not do.
  if (r.line_stipple && s.topology != VK_PRIMITIVE_TOPOLOGY_LINE_LIST && s.topology != VK_PRIMITIVE_TOPOLOGY_LINE_STRIP)
    return "stippled polygon-mode lines";
  // A stippled line goes through the draw module's pipeline, whose wide-line stage draws
  // wide ones as two triangles (draw_pipe_wide_line.c), not reproduced.
  if (r.line_stipple && r.line_width > 1.0f) return "wide stippled lines";
  return "";
}

// The fragment machine blends every core factor and op per attachment, with write masks,
// blend constants and logic ops (machine/fragment_state.h), and the dual-source factors
// on the one attachment of a dual-source pass (lavapipe's maxFragmentDualSrcAttachments
// is 1). A pipeline without colour attachments (depth or stencil only) has no blend state
// to apply.
std::string blend_reason(const ColorBlendState& b, size_t color_attachments) {
  if (color_attachments == 0) return "";
  if (!b.present || b.attachments.empty() || b.attachments.size() > 8)
    return "no colour blend state for 1 to 8 attachments";
  if (b.has_extensions) return "a colour blend state extension (advanced blend)";
  for (const VkPipelineColorBlendAttachmentState& a : b.attachments) {
    if (!a.blendEnable) continue;
    for (VkBlendFactor f : {a.srcColorBlendFactor, a.dstColorBlendFactor, a.srcAlphaBlendFactor, a.dstAlphaBlendFactor}) {
      if (f > VK_BLEND_FACTOR_ONE_MINUS_SRC1_ALPHA) return "blend factor " + number(f);
      if (f >= VK_BLEND_FACTOR_SRC1_COLOR && color_attachments != 1)
        return "a dual-source blend factor with more than one colour attachment";
    }
    if (a.colorBlendOp > VK_BLEND_OP_MAX || a.alphaBlendOp > VK_BLEND_OP_MAX)
      return "an advanced blend op (only ADD, SUBTRACT, REVERSE_SUBTRACT, MIN, MAX)";
  }
  return "";
}

std::string depth_stencil_reason(const DepthStencilState& d) {
  if (!d.present) return "";
  if (d.info.flags != 0) return "depth/stencil state flags (rasterization order attachment access)";
  return "";
}

}  // namespace

std::string draw_pass_unsupported_reason(const DrawState& state, const RenderPassPlan& plan) {
  // The fragment machine's own limits that depend on the attachments (machine/fragment_state.h).
  const ColorBlendState& b = state.color_blend;
  for (size_t c = 0; c < b.attachments.size() && c < plan.color_attachments.size(); ++c) {
    const VkPipelineColorBlendAttachmentState& a = b.attachments[c];
    const VkFormat f = plan.color_attachments[c].format;
    if (!a.blendEnable || b.logic_op_enable || (f != VK_FORMAT_R8G8B8A8_SRGB && f != VK_FORMAT_B8G8R8A8_SRGB)) continue;
    for (VkBlendFactor factor : {a.srcColorBlendFactor, a.dstColorBlendFactor, a.srcAlphaBlendFactor, a.dstAlphaBlendFactor})
      if (factor == VK_BLEND_FACTOR_DST_COLOR || factor == VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR ||
          factor == VK_BLEND_FACTOR_DST_ALPHA || factor == VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA ||
          factor == VK_BLEND_FACTOR_SRC_ALPHA_SATURATE)
        return "a destination-dependent blend factor on an sRGB attachment";
  }
  return "";
}

bool blends_with_factor(const ColorBlendState& blend, bool (*matches)(VkBlendFactor)) {
  for (const VkPipelineColorBlendAttachmentState& a : blend.attachments) {
    if (!a.blendEnable) continue;
    for (VkBlendFactor f : {a.srcColorBlendFactor, a.dstColorBlendFactor, a.srcAlphaBlendFactor, a.dstAlphaBlendFactor})
      if (matches(f)) return true;
  }
  return false;
}

bool blends_with_second_source(const DrawState& s) {
  if (s.rasterization.rasterizer_discard) return false;
  return blends_with_factor(s.color_blend, [](VkBlendFactor f) {
    return f >= VK_BLEND_FACTOR_SRC1_COLOR && f <= VK_BLEND_FACTOR_ONE_MINUS_SRC1_ALPHA;
  });
}

std::string pipeline_unsupported_reason(const GraphicsPipelineState& p) {
  if (!p.unsupported_reason.empty()) return p.unsupported_reason;
  std::string reason = stages_reason(p);
  if (reason.empty()) reason = fixed_function_reason(p);
  const bool static_discard =
      p.rasterization.rasterizer_discard && !p.is_dynamic(VK_DYNAMIC_STATE_RASTERIZER_DISCARD_ENABLE);
  if (reason.empty() && !static_discard) reason = depth_stencil_reason(p.depth_stencil);
  return reason;
}

std::string draw_state_unsupported_reason(const DrawState& s, size_t color_attachments) {
  switch (s.topology) {
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST:
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP:
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN:
    case VK_PRIMITIVE_TOPOLOGY_LINE_LIST:
    case VK_PRIMITIVE_TOPOLOGY_LINE_STRIP:
    case VK_PRIMITIVE_TOPOLOGY_POINT_LIST: break;
    default: return "primitive topology " + number(s.topology) + " (adjacency, patches)";
  }
  const RasterizationState& r = s.rasterization;
  if (r.rasterizer_discard) return "";  // nothing is rasterized: the rest does not matter
  if (r.polygon_mode != VK_POLYGON_MODE_FILL && r.polygon_mode != VK_POLYGON_MODE_LINE &&
      r.polygon_mode != VK_POLYGON_MODE_POINT)
    return "polygon mode " + number(r.polygon_mode);
  // Depth bias with polygon mode LINE or POINT: the geometry stage offsets each triangle's
  // vertices as lavapipe's draw module does (runtime/geometry/unfilled_offset.h).
  // Depth clamp: the geometry stage then clips no z plane, and the fragment processors
  // clamp depth to the viewport's range as they always do. Several viewports: without a
  // ViewportIndex output every primitive uses viewport 0 and scissor 0; with one, its own
  // (the geometry stage; prepare_render_pass refuses differing depth ranges).
  // lavapipe 22.3 has no depthBounds feature, so nothing native to match.
  if (s.depth_stencil_present && s.depth_stencil.depthBoundsTestEnable) return "the depth bounds test";
  std::string reason = line_reason(s);
  if (reason.empty()) reason = multisample_reason(s.multisample);
  if (reason.empty()) reason = blend_reason(s.color_blend, color_attachments);
  return reason;
}

}  // namespace pom
