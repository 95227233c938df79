// The dynamic state of a command buffer's graphics bind point (vkCmdSet* and the strides
// of vkCmdBindVertexBuffers2), and its resolution into the state one draw executes with
// (DrawState, render_pass_plan.h): the bound pipeline's static state with every state the
// pipeline makes dynamic replaced by the value the command buffer set.
//
// Vulkan's rules, applied here: a value persists until a command sets it again; binding a
// pipeline that has a state static makes that state's dynamic value undefined (a later
// pipeline with it dynamic must see it set again); vkCmdExecuteCommands makes everything
// undefined (the caller starts a new DynamicState).
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "expansion/render_pass_plan.h"

namespace pom {

struct DynamicState {
  struct DepthBias {
    float constant = 0, clamp = 0, slope = 0;
  };
  struct StencilOps {
    VkStencilOp fail = VK_STENCIL_OP_KEEP, pass = VK_STENCIL_OP_KEEP, depth_fail = VK_STENCIL_OP_KEEP;
    VkCompareOp compare = VK_COMPARE_OP_ALWAYS;
  };
  struct VertexInput {  // vkCmdSetVertexInputEXT
    std::vector<VkVertexInputBindingDescription> bindings;
    std::vector<VkVertexInputAttributeDescription> attributes;
    bool divisors = false;  // a binding with a divisor other than 1
  };

  // By index; vkCmdSetViewport and vkCmdSetViewportWithCount write the same array.
  std::vector<std::optional<VkViewport>> viewports;
  std::vector<std::optional<VkRect2D>> scissors;
  std::optional<uint32_t> viewport_count, scissor_count;  // the *_WITH_COUNT commands

  std::optional<VkPrimitiveTopology> topology;
  std::optional<bool> primitive_restart;
  std::optional<bool> rasterizer_discard;
  std::optional<VkCullModeFlags> cull_mode;
  std::optional<VkFrontFace> front_face;
  std::optional<bool> depth_bias_enable;
  std::optional<DepthBias> depth_bias;
  std::optional<float> line_width;

  std::optional<bool> depth_test, depth_write, depth_bounds_test, stencil_test;
  std::optional<VkCompareOp> depth_compare;
  // Front and back faces: index 0 and 1.
  std::array<std::optional<StencilOps>, 2> stencil_ops;
  std::array<std::optional<uint32_t>, 2> stencil_reference, stencil_compare_mask, stencil_write_mask;
  std::optional<std::array<float, 4>> blend_constants;

  std::vector<std::optional<uint32_t>> vertex_strides;  // by binding number
  std::optional<VertexInput> vertex_input;

  // VK_EXT_extended_dynamic_state3 (with extended dynamic state 2's logic op). Patch
  // control points and the tessellation domain origin are not kept: they matter only to
  // tessellation, which the planner refuses.
  std::optional<bool> depth_clamp, depth_clip, negative_one_to_one;
  std::optional<VkPolygonMode> polygon_mode;
  std::optional<bool> provoking_vertex_last;
  std::optional<VkLineRasterizationModeEXT> line_mode;
  std::optional<bool> line_stipple_enable;
  std::optional<std::pair<uint32_t, uint16_t>> line_stipple;  // factor, pattern
  std::optional<VkSampleCountFlagBits> rasterization_samples;
  std::optional<std::vector<VkSampleMask>> sample_mask;
  std::optional<bool> alpha_to_coverage, alpha_to_one;
  std::optional<bool> logic_op_enable;
  std::optional<VkLogicOp> logic_op;
  // By colour attachment.
  std::vector<std::optional<bool>> color_blend_enables;
  std::vector<std::optional<VkColorBlendEquationEXT>> color_blend_equations;
  std::vector<std::optional<VkColorComponentFlags>> color_write_masks;
  std::optional<uint32_t> color_write_enables;  // VK_EXT_color_write_enable: bit per attachment
};

// Whether `type` is a command that sets dynamic state the planner represents (the
// commands applied by apply_dynamic_state_command).
bool is_dynamic_state_command(CmdType type);

// Applies a dynamic-state command (is_dynamic_state_command) to `state`.
void apply_dynamic_state_command(const CommandHeader& cmd, DynamicState& state);

// The strides of vkCmdBindVertexBuffers2 (pStrides may be null: nothing is set).
void set_vertex_strides(uint32_t first_binding, uint32_t count, const VkDeviceSize* strides, DynamicState& state);

// Binding `pipeline` (nullptr: one the layer did not track) makes its static states'
// dynamic values undefined.
void forget_static_states(const GraphicsPipelineState* pipeline, DynamicState& state);

// The state a draw with `pipeline` bound executes with; "" on success, else the reason
// (a state the pipeline makes dynamic that no command set).
std::string resolve_draw_state(const GraphicsPipelineState& pipeline, const DynamicState& dynamic, DrawState* out);

}  // namespace pom
