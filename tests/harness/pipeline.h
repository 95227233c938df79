// Render pass, framebuffer, descriptor and graphics-pipeline builders for scenes. Builders
// start from the plainest valid state (one opaque colour attachment, no depth, fill, no
// culling) so a scene only states what it tests. Everything built is owned by the context.
#pragma once

#include "gpu_context.h"

#include <vector>

namespace pom::harness {

// ---- Render passes and framebuffers ----

struct AttachmentDesc {
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkAttachmentLoadOp load_op = VK_ATTACHMENT_LOAD_OP_CLEAR;
  VkAttachmentStoreOp store_op = VK_ATTACHMENT_STORE_OP_STORE;
  VkAttachmentLoadOp stencil_load_op = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  VkAttachmentStoreOp stencil_store_op = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  VkImageLayout initial_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout final_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
};

// One subpass using every colour attachment (in order) and the depth attachment if set.
// External dependencies cover attachment writes before and after the pass, and fragment
// shader reads after it (for a pass whose output is sampled next).
class RenderPassBuilder {
 public:
  RenderPassBuilder& color(const AttachmentDesc& attachment);
  RenderPassBuilder& depth(const AttachmentDesc& attachment);
  VkRenderPass build(GpuContext& ctx) const;

 private:
  std::vector<AttachmentDesc> colors_;
  bool has_depth_ = false;
  AttachmentDesc depth_;
};

VkFramebuffer create_framebuffer(GpuContext& ctx, VkRenderPass render_pass,
                                 const std::vector<VkImageView>& attachments, uint32_t width,
                                 uint32_t height);

// ---- Descriptors and layouts ----

VkDescriptorSetLayout create_set_layout(GpuContext& ctx,
                                        const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                                        VkDescriptorSetLayoutCreateFlags flags = 0);
VkPipelineLayout create_pipeline_layout(GpuContext& ctx,
                                        const std::vector<VkDescriptorSetLayout>& set_layouts,
                                        const std::vector<VkPushConstantRange>& push_constants = {});
VkDescriptorPool create_descriptor_pool(GpuContext& ctx, const std::vector<VkDescriptorPoolSize>& sizes,
                                        uint32_t max_sets);
VkDescriptorSet allocate_descriptor_set(GpuContext& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout);
void write_buffer_descriptor(GpuContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                             VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range);
void write_image_descriptor(GpuContext& ctx, VkDescriptorSet set, uint32_t binding, VkImageView view,
                            VkSampler sampler,
                            VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);

// ---- Graphics pipelines ----

// Opaque blending state (writes RGBA, blending off) and the classic "over" operator.
VkPipelineColorBlendAttachmentState opaque_blend();
VkPipelineColorBlendAttachmentState alpha_over_blend();

class PipelineBuilder {
 public:
  // `fragment` VK_NULL_HANDLE: a pipeline without a fragment shader.
  PipelineBuilder(VkPipelineLayout layout, VkShaderModule vertex, VkShaderModule fragment);

  PipelineBuilder& vertex_binding(uint32_t binding, uint32_t stride,
                                  VkVertexInputRate rate = VK_VERTEX_INPUT_RATE_VERTEX);
  PipelineBuilder& vertex_attribute(uint32_t location, uint32_t binding, VkFormat format, uint32_t offset);
  PipelineBuilder& topology(VkPrimitiveTopology topology, bool primitive_restart = false);
  PipelineBuilder& cull(VkCullModeFlags mode, VkFrontFace front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE);
  PipelineBuilder& polygon_mode(VkPolygonMode mode);
  PipelineBuilder& depth_clamp(bool enable);
  // viewportCount = scissorCount = count; more than one needs VIEWPORT and SCISSOR dynamic.
  PipelineBuilder& viewport_count(uint32_t count);
  // Static depth bias (depthBiasEnable with these factors).
  PipelineBuilder& depth_bias(float constant, float slope, float clamp = 0.0f);
  PipelineBuilder& depth(bool test, bool write, VkCompareOp compare = VK_COMPARE_OP_LESS);
  PipelineBuilder& stencil(const VkStencilOpState& front, const VkStencilOpState& back);
  // Blend state per colour attachment; the number of calls sets the attachment count
  // (default: one opaque attachment).
  PipelineBuilder& blend(const VkPipelineColorBlendAttachmentState& attachment);
  PipelineBuilder& blend_constants(float r, float g, float b, float a);
  PipelineBuilder& logic_op(bool enable, VkLogicOp op);  // default: off
  PipelineBuilder& dynamic_state(VkDynamicState state);
  // Static viewport and scissor covering the target (ignored when they are dynamic).
  PipelineBuilder& viewport(uint32_t width, uint32_t height);
  PipelineBuilder& render_pass(VkRenderPass render_pass, uint32_t subpass = 0);
  // For vkCmdBeginRendering: attachment formats instead of a render pass.
  PipelineBuilder& dynamic_rendering(const std::vector<VkFormat>& color_formats,
                                     VkFormat depth_format = VK_FORMAT_UNDEFINED,
                                     VkFormat stencil_format = VK_FORMAT_UNDEFINED);

  VkPipeline build(GpuContext& ctx) const;

 private:
  VkPipelineLayout layout_;
  VkShaderModule vertex_;
  VkShaderModule fragment_;
  std::vector<VkVertexInputBindingDescription> bindings_;
  std::vector<VkVertexInputAttributeDescription> attributes_;
  VkPrimitiveTopology topology_ = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  bool primitive_restart_ = false;
  VkCullModeFlags cull_mode_ = VK_CULL_MODE_NONE;
  VkFrontFace front_face_ = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  VkPolygonMode polygon_mode_ = VK_POLYGON_MODE_FILL;
  bool depth_clamp_ = false;
  uint32_t viewport_count_ = 1;
  bool depth_bias_ = false;
  float depth_bias_constant_ = 0.0f, depth_bias_slope_ = 0.0f, depth_bias_clamp_ = 0.0f;
  bool depth_test_ = false;
  bool depth_write_ = false;
  VkCompareOp depth_compare_ = VK_COMPARE_OP_LESS;
  bool stencil_test_ = false;
  VkStencilOpState stencil_front_{};
  VkStencilOpState stencil_back_{};
  std::vector<VkPipelineColorBlendAttachmentState> blends_;
  float blend_constants_[4] = {0, 0, 0, 0};
  bool logic_op_enable_ = false;
  VkLogicOp logic_op_ = VK_LOGIC_OP_COPY;
  std::vector<VkDynamicState> dynamic_states_;
  uint32_t width_ = 1;
  uint32_t height_ = 1;
  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  uint32_t subpass_ = 0;
  bool dynamic_rendering_ = false;
  std::vector<VkFormat> color_formats_;
  VkFormat depth_format_ = VK_FORMAT_UNDEFINED;
  VkFormat stencil_format_ = VK_FORMAT_UNDEFINED;
};

}  // namespace pom::harness
