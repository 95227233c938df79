// The render-pass plan: everything the Pomegranate executor needs to render one render
// pass (vkCmdBeginRenderPass / vkCmdBeginRenderPass2 / vkCmdBeginRendering up to its end
// command) of a captured primary command list without the driver's graphics pipeline,
// or the one-line reason why the pass must go to the driver instead (DESIGN.md section 2:
// "never a wrong image").
//
// The planner walks the list from the command buffer's beginning, applying the state
// commands as Vulkan does (bindings and dynamic state persist across draws, render
// passes and pipeline binds; vkCmdExecuteCommands leaves the state undefined), and
// snapshots the whole state at every draw of the pass. It only reads: the list, and the
// objects the layer tracks (tracking/object_tracker.h).
//
// Supported in this version (anything else is an unsupported reason):
// - one subpass (or dynamic rendering), 0 to 8 colour attachments of the fragment
//   machine's formats (R8G8B8A8 / B8G8R8A8 UNORM and SRGB, R8 / R8G8 UNORM,
//   R16G16B16A16_SFLOAT, R32 / R32G32 / R32G32B32A32 SFLOAT, R32_UINT,
//   A2B10G10R10_UNORM), optionally a D16 / D32 / D24S8 / D32S8 / S8 attachment (depth-
//   and stencil-only passes: no colour attachment, the depth/stencil one required), 1
//   sample, no resolve / input / preserve attachments, no multiview, one layer, a
//   framebuffer of at most 4096 x 4096, inline or secondary contents (the secondaries'
//   commands are planned as if inline, each secondary starting with undefined state);
// - inside the pass: vkCmdBindPipeline (graphics), every dynamic-state command of
//   dynamic_state.h (viewport / scissor, also with count; cull mode, front face,
//   topology, primitive restart, rasterizer discard, depth bias and its enable, line
//   width, depth test / write / compare / bounds-test enable, stencil test / ops /
//   masks / reference, blend constants, vkCmdSetVertexInputEXT),
//   vkCmdBindVertexBuffers(2) (with strides), vkCmdBindIndexBuffer,
//   vkCmdBindDescriptorSets, vkCmdPushDescriptorSetKHR (not with a template),
//   vkCmdPushConstants, vkCmdDraw, vkCmdDrawIndexed, vkCmdDraw(Indexed)Indirect and
//   vkCmdDraw(Indexed)IndirectCount (records and count read when the pass executes, the
//   count clamped to maxDrawCount), vkCmdDrawMulti(Indexed)EXT (gl_DrawID = the index
//   of the record or entry in all of these), vkCmdExecuteCommands, vkCmdClearAttachments,
//   vkCmdBeginQuery / vkCmdEndQuery on occlusion pools, vkCmdWriteTimestamp(2) (no query
//   may be active from before the pass: the driver's count would miss the machine's);
// - pipelines with a vertex stage and optionally a fragment stage (none: lavapipe's empty
//   one); a colour attachment the fragment shader has no output for must have write mask
//   0 (else undefined values: the pass falls back); per draw, after dynamic state
//   (DrawState): triangle list / strip / fan, line list / strip, point list, primitive
//   restart, polygon modes FILL, LINE and POINT (with or without depth bias; the rare POINT
//   cases the geometry stage does not reproduce fall back when the pass executes), depth
//   clamp, any number of viewports and scissors (without a ViewportIndex output only
//   viewport 0 and scissor 0 apply; with one, each primitive's, all of the same depth
//   range), depth bias, rasterizer discard, depth test with any compare op and write on
//   or off, the stencil test with any ops, no depth bounds test; any blend factor and op
//   per attachment (the dual-source ones with one colour attachment), any colour write
//   mask, logic ops; dynamic states: those of the commands above.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.gen.h"
#include "shader/fragment_wrapper.h"
#include "tracking/tracked_objects.h"

namespace pom {

class CommandRecorder;
struct ObjectTracker;

// One attachment of the pass, resolved down to the image subresource it renders to.
struct PlannedAttachment {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;      // the view's format
  VkImageAspectFlags aspect = 0;              // COLOR, or the depth/stencil format's aspects
  uint32_t mip_level = 0;
  uint32_t base_array_layer = 0;
  uint32_t layer_count = 1;                   // always 1 in this version
  VkExtent2D mip_extent{};                    // the image's extent at mip_level
  // The ops of the colour or depth aspect, and of the stencil aspect (an aspect the
  // attachment has but the pass does not attach, as with a depth-only attachment of
  // dynamic rendering on a depth/stencil image, is loaded and stored: it keeps its bits).
  VkAttachmentLoadOp load_op = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  VkAttachmentStoreOp store_op = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  VkAttachmentLoadOp stencil_load_op = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  VkAttachmentStoreOp stencil_store_op = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  VkClearValue clear_value{};                 // meaningful when a load op is CLEAR
  // The layout the image is in at the begin command: the render pass attachment's
  // initialLayout (may be UNDEFINED), or VkRenderingAttachmentInfo::imageLayout.
  VkImageLayout initial_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  // The layout the subpass uses (VkAttachmentReference::layout, or imageLayout).
  VkImageLayout subpass_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  // The layout after the end command: finalLayout, or imageLayout for dynamic rendering.
  VkImageLayout final_layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

// A descriptor set bound at the graphics bind point, by set number.
struct BoundDescriptorSet {
  VkDescriptorSet set = VK_NULL_HANDLE;  // VK_NULL_HANDLE: nothing bound at this number
  VkPipelineLayout layout = VK_NULL_HANDLE;  // the layout given to vkCmdBindDescriptorSets
  std::vector<uint32_t> dynamic_offsets;     // this set's share of pDynamicOffsets
};

// A range the application pushed with vkCmdPushConstants, with its own stage flags (the
// layer adds COMPUTE where compute_stage_layouts.h says so) and the layout of its last push.
struct PushedRange {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkShaderStageFlags stages = 0;
  uint32_t offset = 0;
  uint32_t size = 0;
};

struct PushConstantState {
  // The push-constant bytes after every push of the command buffer so far, by offset
  // (size: the furthest byte pushed). Bytes no push wrote are zero with written[i] == 0.
  std::vector<uint8_t> bytes;
  std::vector<uint8_t> written;
  // Each distinct (stages, offset, size) pushed so far, in order of first push: pushing
  // each with its slice of `bytes` reproduces the state exactly.
  std::vector<PushedRange> ranges;
};

struct BoundVertexBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;  // VK_NULL_HANDLE: not bound
  VkDeviceSize offset = 0;
  VkDeviceSize size = VK_WHOLE_SIZE;  // from vkCmdBindVertexBuffers2, else WHOLE_SIZE
};

struct BoundIndexBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;  // VK_NULL_HANDLE: not bound
  VkDeviceSize offset = 0;
  VkIndexType type = VK_INDEX_TYPE_UINT16;
};

struct DrawParameters {
  // vkCmdDraw(Indexed)Indirect(Count): the parameters are in `indirect_buffer` (read when
  // the pass executes: earlier commands may write them), `draw_count` records
  // `indirect_stride` apart; the fields below are then filled per record by the executor.
  bool indirect = false;
  VkBuffer indirect_buffer = VK_NULL_HANDLE;
  VkDeviceSize indirect_offset = 0;
  uint32_t draw_count = 0;  // the *IndirectCount commands: maxDrawCount
  uint32_t indirect_stride = 0;
  // vkCmdDraw(Indexed)IndirectCount: the draw count is the uint32 at `count_offset` of
  // `count_buffer` (read when the pass executes too), at most `draw_count`.
  VkBuffer count_buffer = VK_NULL_HANDLE;
  VkDeviceSize count_offset = 0;
  // vkCmdDrawMulti(Indexed)EXT: one draw call per entry, in order (gl_DrawID = its index),
  // each with the fields below filled from its VkMultiDraw(Indexed)InfoEXT and the
  // command's instance count, first instance and pVertexOffset.
  bool multi = false;
  std::vector<DrawParameters> multi_draws;

  bool indexed = false;
  uint32_t count = 0;  // vertexCount, or indexCount when indexed
  uint32_t instance_count = 0;
  uint32_t first = 0;  // firstVertex, or firstIndex when indexed
  int32_t vertex_offset = 0;  // indexed only
  uint32_t first_instance = 0;
};

// The fixed-function state one draw executes with: the bound pipeline's static state,
// with every state the pipeline makes dynamic replaced by the command buffer's value
// (dynamic_state.h). The executor reads these, never the pipeline's own copies.
struct DrawState {
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  bool primitive_restart = false;
  // Cull mode, front face, rasterizer discard, depth bias (enable and factors), line width,
  // polygon mode, depth clamp and clip, provoking vertex, line mode and stipple.
  RasterizationState rasterization;
  // Depth test/write/compare, depth bounds test, stencil test, ops, masks and references.
  bool depth_stencil_present = false;
  VkPipelineDepthStencilStateCreateInfo depth_stencil{};
  float blend_constants[4] = {0, 0, 0, 0};
  uint32_t viewport_count = 0, scissor_count = 0;
  // Viewport and scissor 0: the ones every primitive uses without a ViewportIndex output.
  VkViewport viewport{};
  VkRect2D scissor{};
  // All of them (viewport_count, scissor_count), for a vertex shader writing ViewportIndex.
  std::vector<VkViewport> viewports;
  std::vector<VkRect2D> scissors;
  // The vertex input: the pipeline's or vkCmdSetVertexInputEXT's, with dynamic strides in.
  std::vector<VkVertexInputBindingDescription> vertex_bindings;
  std::vector<VkVertexInputAttributeDescription> vertex_attributes;
  // Samples, sample mask, alpha to coverage / one; the blend state with the dynamic
  // enables, equations, write masks (colour write enables folded in as mask 0) and logic
  // op; clip-space depth in [-1, 1] (VK_EXT_depth_clip_control).
  MultisampleState multisample;
  ColorBlendState color_blend;
  bool negative_one_to_one = false;
};

// The full state one draw executes with.
struct PlannedDraw {
  const CommandHeader* command = nullptr;  // the draw command in the list (any of is_draw)
  size_t command_index = 0;                // its position in the list (0 = first command)
  VkPipeline pipeline_handle = VK_NULL_HANDLE;
  std::shared_ptr<const GraphicsPipelineState> pipeline;
  VkPipelineLayout pipeline_layout = VK_NULL_HANDLE;  // the pipeline's layout
  std::vector<BoundDescriptorSet> descriptor_sets;    // index = set number
  // The vkCmdPushDescriptorSetKHR commands that define the sets given push descriptors
  // (in recording order; the executor pushes them again at the compute bind point).
  std::vector<const CmdPushDescriptorSetKHR*> push_descriptors;
  PushConstantState push_constants;
  std::vector<BoundVertexBuffer> vertex_buffers;      // index = binding number
  BoundIndexBuffer index_buffer;
  DrawState state;
  DrawParameters params;
};

struct RenderPassPlan {
  uint64_t planning_ns = 0;  // host wall time the planner took (statistics' time_ns.planning)
  // The begin command itself (CmdBeginRenderPass, CmdBeginRenderPass2 or
  // CmdBeginRendering): the executor can replay it with the end command, with no draw in
  // between, so the driver does loadOp / clears / storeOp and the layout transitions.
  const CommandHeader* begin_command = nullptr;
  size_t begin_index = 0;
  const CommandHeader* end_command = nullptr;  // CmdEndRenderPass(2) / CmdEndRendering
  size_t end_index = 0;

  bool dynamic_rendering = false;
  VkRenderPass render_pass = VK_NULL_HANDLE;   // VK_NULL_HANDLE for dynamic rendering
  VkFramebuffer framebuffer = VK_NULL_HANDLE;  // likewise
  VkRect2D render_area{};
  uint32_t framebuffer_width = 0;   // framebuffer extent; for dynamic rendering the
  uint32_t framebuffer_height = 0;  // smallest attachment mip extent

  std::vector<PlannedAttachment> color_attachments;  // 0 to 8, in subpass order
  std::optional<PlannedAttachment> depth_attachment;  // always set when there is no colour

  std::vector<PlannedDraw> draws;  // in recording order
  // Which of the device's samplers filtered anisotropically when the pass was planned (at
  // submit: every sampler a draw can bind exists then).
  shader::AnisotropicSamplers anisotropic_samplers = shader::AnisotropicSamplers::some;

  // vkCmdClearAttachments inside the pass, each before draws[before_draw] (== draws.size():
  // after the last draw).
  struct PlannedClear {
    const CmdClearAttachments* command = nullptr;
    size_t before_draw = 0;
  };
  std::vector<PlannedClear> clears;

  // Query commands inside the pass, each before draws[before_draw]: vkCmdBeginQuery /
  // vkCmdEndQuery on an occlusion pool (the executor counts the samples its fragment
  // processors pass between them) and vkCmdWriteTimestamp(2) (written by the driver
  // after the pass's work before it). Queries of other types make the pass fall back.
  struct PlannedQuery {
    const CommandHeader* command = nullptr;
    size_t before_draw = 0;
  };
  std::vector<PlannedQuery> queries;

  // The state commands inside the pass (binds, viewport/scissor, push constants), in
  // order. Draws carry their own snapshots, so these are not needed to render; but state
  // set inside a pass persists after it, so the executor replays them after the end
  // command (all are valid outside a render pass) for the commands that follow.
  std::vector<const CommandHeader*> state_commands;
};

struct RenderPassPlanResult {
  std::optional<RenderPassPlan> plan;
  std::string unsupported_reason;  // one line; set exactly when plan is empty
  bool supported() const { return plan.has_value(); }
};

// Plans the render pass begun by `begin` (a command of `list`, a primary command
// buffer's captured list). Thread-safe with respect to the tracker.
RenderPassPlanResult plan_render_pass(const ObjectTracker& objects, const CommandRecorder& list,
                                      const CommandHeader* begin);

// Whether the plan can render a pipeline; empty when it can, else the reason. Cheap, so
// the executor may also call it once per pipeline to log.
std::string pipeline_unsupported_reason(const GraphicsPipelineState& pipeline);
// Whether the executor can render a draw's resolved state (topology, polygon mode, depth
// bounds, multisampling, blending, line and depth-clip extensions) in a pass with
// `color_attachments` colour attachments; empty when it can, else the reason.
std::string draw_state_unsupported_reason(const DrawState& state, size_t color_attachments);
// What the pass's attachments add to a draw's resolved blend state (e.g. sRGB blending
// limits); empty when it can.
std::string draw_pass_unsupported_reason(const DrawState& state, const RenderPassPlan& plan);
// Whether an attachment with blending enabled has a factor that `matches`.
bool blends_with_factor(const ColorBlendState& blend, bool (*matches)(VkBlendFactor));
// Whether a draw's resolved blend state blends with a second source (a SRC1 factor on an
// enabled attachment).
bool blends_with_second_source(const DrawState& state);

}  // namespace pom
