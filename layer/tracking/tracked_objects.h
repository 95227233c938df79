// What the layer remembers about the application's objects (pomegranate mode): deep,
// immutable copies of what the render-pass planner and executor need to render without
// the driver's graphics pipeline. Every state is held by shared_ptr<const ...>, so a plan
// made at submit keeps what it refers to alive even if the application destroys (and
// the driver reuses) the handle afterwards. The maps are in object_tracker.h.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pom {

using SpirvWords = std::vector<uint32_t>;

struct ShaderModuleState {
  std::shared_ptr<const SpirvWords> spirv;
};

struct DescriptorSetLayoutState {
  struct Binding {
    uint32_t binding = 0;
    VkDescriptorType type = VK_DESCRIPTOR_TYPE_SAMPLER;
    uint32_t count = 0;
    VkShaderStageFlags stages = 0;          // as the application gave them (before COMPUTE is added)
    std::vector<VkSampler> immutable_samplers;  // empty when none
    VkDescriptorBindingFlags flags = 0;     // from VkDescriptorSetLayoutBindingFlagsCreateInfo
  };
  VkDescriptorSetLayoutCreateFlags flags = 0;
  std::vector<Binding> bindings;
};

struct PipelineLayoutState {
  std::vector<VkDescriptorSetLayout> set_layouts;
  // Snapshots taken at creation: a set layout may be destroyed after the pipeline layout.
  // nullptr where the set layout was not tracked (or VK_NULL_HANDLE, as
  // graphics-pipeline-library layouts allow).
  std::vector<std::shared_ptr<const DescriptorSetLayoutState>> set_layout_states;
  std::vector<VkPushConstantRange> push_constant_ranges;  // the application's ranges
};

// One shader stage of a graphics pipeline.
struct ShaderStageState {
  VkShaderStageFlagBits stage = VK_SHADER_STAGE_VERTEX_BIT;
  VkPipelineShaderStageCreateFlags flags = 0;
  std::shared_ptr<const SpirvWords> spirv;
  std::string entry_point;
  std::vector<VkSpecializationMapEntry> specialization_entries;
  std::vector<uint8_t> specialization_data;
};

struct VertexInputState {
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  std::vector<VkVertexInputBindingDivisorDescriptionEXT> divisors;  // VK_EXT_vertex_attribute_divisor
};

struct InputAssemblyState {
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  bool primitive_restart = false;
};

struct RasterizationState {
  bool depth_clamp = false;
  // Clipping against the z planes: VkPipelineRasterizationDepthClipStateCreateInfoEXT's
  // depthClipEnable (depth_clip_explicit), else (Vulkan) !depthClampEnable, which follows
  // a dynamic depth clamp.
  bool depth_clip = true;
  bool depth_clip_explicit = false;
  bool rasterizer_discard = false;
  VkPolygonMode polygon_mode = VK_POLYGON_MODE_FILL;
  VkCullModeFlags cull_mode = VK_CULL_MODE_NONE;
  VkFrontFace front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  bool depth_bias = false;
  float depth_bias_constant = 0.0f;
  float depth_bias_clamp = 0.0f;
  float depth_bias_slope = 0.0f;
  float line_width = 1.0f;
  // VK_EXT_provoking_vertex: the last vertex of a primitive provides its flat values.
  bool provoking_vertex_last = false;
  // VK_EXT_line_rasterization.
  VkLineRasterizationModeEXT line_mode = VK_LINE_RASTERIZATION_MODE_DEFAULT_EXT;
  bool line_stipple = false;
  uint32_t line_stipple_factor = 1;
  uint16_t line_stipple_pattern = 0xffff;
  // Other pNext extensions the executor would have to honour (conservative
  // rasterization, rasterization stream, ...): a reason for the planner.
  bool has_extensions = false;
};

struct ViewportState {
  uint32_t viewport_count = 0;
  uint32_t scissor_count = 0;
  // VK_EXT_depth_clip_control: clip-space depth in [-1, 1] (OpenGL's) instead of [0, 1].
  bool negative_one_to_one = false;
  bool has_extensions = false;  // another pNext extension: a reason for the planner
  std::vector<VkViewport> viewports;  // static ones; empty when VIEWPORT is dynamic
  std::vector<VkRect2D> scissors;     // static ones; empty when SCISSOR is dynamic
};

struct MultisampleState {
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  bool sample_shading = false;
  float min_sample_shading = 0.0f;
  std::vector<VkSampleMask> sample_mask;  // empty: all samples
  bool alpha_to_coverage = false;
  bool alpha_to_one = false;
};

// The plain-value Vulkan structs below are copied with pNext cleared.
struct DepthStencilState {
  bool present = false;  // false when the pipeline had none (no depth/stencil attachment)
  VkPipelineDepthStencilStateCreateInfo info{};
};

struct ColorBlendState {
  bool present = false;  // false when the pipeline had none (no colour attachment)
  bool logic_op_enable = false;
  VkLogicOp logic_op = VK_LOGIC_OP_COPY;
  std::vector<VkPipelineColorBlendAttachmentState> attachments;
  float blend_constants[4] = {0, 0, 0, 0};
  // VK_EXT_color_write_enable: bit c clear, attachment c is not written (as a write mask
  // of 0).
  uint32_t color_write_enables = ~0u;
  bool has_extensions = false;  // advanced blend, ...: a reason
};

// The attachments a pipeline renders to: a render pass and subpass, or dynamic rendering.
struct PipelineRenderingTarget {
  VkRenderPass render_pass = VK_NULL_HANDLE;  // VK_NULL_HANDLE: dynamic rendering
  uint32_t subpass = 0;
  uint32_t view_mask = 0;  // dynamic rendering only
  std::vector<VkFormat> color_formats;
  VkFormat depth_format = VK_FORMAT_UNDEFINED;
  VkFormat stencil_format = VK_FORMAT_UNDEFINED;
};

struct GraphicsPipelineState {
  VkPipelineCreateFlags flags = 0;
  // Non-empty: the layer could not (or chose not to) copy this pipeline fully; the
  // sections below may then be incomplete, and every pass using it goes to the driver.
  std::string unsupported_reason;

  std::vector<ShaderStageState> stages;
  bool has_tessellation = false;
  bool has_geometry = false;
  bool has_mesh = false;  // task or mesh stage

  VertexInputState vertex_input;
  InputAssemblyState input_assembly;
  uint32_t tessellation_patch_control_points = 0;
  RasterizationState rasterization;
  ViewportState viewport;
  MultisampleState multisample;
  DepthStencilState depth_stencil;
  ColorBlendState color_blend;
  std::vector<VkDynamicState> dynamic_states;

  VkPipelineLayout layout = VK_NULL_HANDLE;
  std::shared_ptr<const PipelineLayoutState> layout_state;  // nullptr when not tracked
  PipelineRenderingTarget target;

  bool is_dynamic(VkDynamicState state) const;
  const ShaderStageState* stage(VkShaderStageFlagBits which) const;
};

// Attachment descriptions and subpasses of vkCreateRenderPass and vkCreateRenderPass2,
// both stored in the form of the second (VkAttachmentDescription2 minus pNext).
struct RenderPassState {
  struct Attachment {
    VkAttachmentDescriptionFlags flags = 0;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    VkAttachmentLoadOp load_op = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    VkAttachmentStoreOp store_op = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    VkAttachmentLoadOp stencil_load_op = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    VkAttachmentStoreOp stencil_store_op = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    VkImageLayout initial_layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout final_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  };
  struct Reference {
    uint32_t attachment = VK_ATTACHMENT_UNUSED;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageAspectFlags aspect = 0;  // vkCreateRenderPass2 input attachments only
  };
  struct Subpass {
    VkSubpassDescriptionFlags flags = 0;
    VkPipelineBindPoint bind_point = VK_PIPELINE_BIND_POINT_GRAPHICS;
    uint32_t view_mask = 0;
    std::vector<Reference> inputs;
    std::vector<Reference> colors;
    std::vector<Reference> resolves;  // empty, or one per colour reference
    Reference depth_stencil;          // attachment VK_ATTACHMENT_UNUSED when none
    std::vector<uint32_t> preserves;
    // A pNext extension of the subpass (depth/stencil resolve, fragment shading rate
    // attachment, ...) that the planner does not interpret.
    bool has_extensions = false;
  };
  VkRenderPassCreateFlags flags = 0;
  std::vector<Attachment> attachments;
  std::vector<Subpass> subpasses;
  uint32_t dependency_count = 0;
  bool multiview = false;  // any non-zero view mask (VkRenderPassMultiviewCreateInfo or v2)
  bool has_extensions = false;  // input attachment aspects, fragment density map, ...
};

struct FramebufferState {
  VkRenderPass render_pass = VK_NULL_HANDLE;
  bool imageless = false;  // the views then come with vkCmdBeginRenderPass
  std::vector<VkImageView> attachments;  // empty when imageless
  uint32_t width = 0, height = 0, layers = 0;
};

// A query pool: the executor answers occlusion queries and timestamps inside the render
// passes it renders (render_pass_plan.h) and refuses the other types.
struct QueryPoolState {
  VkQueryType type = VK_QUERY_TYPE_OCCLUSION;
  uint32_t count = 0;
};

struct ImageViewState {
  VkImage image = VK_NULL_HANDLE;
  VkImageViewType view_type = VK_IMAGE_VIEW_TYPE_2D;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkComponentMapping components{};
  VkImageSubresourceRange range{};  // REMAINING counts resolved from the image when known
};

struct ImageState {
  VkImageCreateFlags flags = 0;
  VkImageType type = VK_IMAGE_TYPE_2D;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent3D extent{};
  uint32_t mip_levels = 1;
  uint32_t array_layers = 1;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkImageTiling tiling = VK_IMAGE_TILING_OPTIMAL;
  VkImageUsageFlags usage = 0;           // what the image was created with (after the layer's patch)
  VkImageUsageFlags application_usage = 0;  // what the application asked for
  bool swapchain_image = false;
};

struct BufferState {
  VkDeviceSize size = 0;
  VkBufferUsageFlags usage = 0;              // after the layer's patch
  VkBufferUsageFlags application_usage = 0;  // what the application asked for
};

struct SwapchainState {
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
  uint32_t array_layers = 1;
  VkImageUsageFlags usage = 0;
  VkImageUsageFlags application_usage = 0;
  VkSwapchainCreateFlagsKHR flags = 0;
  std::vector<VkImage> images;  // as returned by vkGetSwapchainImagesKHR
};

}  // namespace pom
