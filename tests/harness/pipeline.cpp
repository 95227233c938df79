// Builders for render passes, framebuffers, descriptor objects and graphics pipelines.
#include "pipeline.h"

#include "check.h"

#include <algorithm>

namespace pom::harness {

RenderPassBuilder& RenderPassBuilder::color(const AttachmentDesc& attachment) {
  colors_.push_back(attachment);
  return *this;
}

RenderPassBuilder& RenderPassBuilder::depth(const AttachmentDesc& attachment) {
  has_depth_ = true;
  depth_ = attachment;
  return *this;
}

VkRenderPass RenderPassBuilder::build(GpuContext& ctx) const {
  std::vector<VkAttachmentDescription> attachments;
  std::vector<VkAttachmentReference> color_refs;
  auto describe = [](const AttachmentDesc& a) {
    VkAttachmentDescription d{};
    d.format = a.format;
    d.samples = VK_SAMPLE_COUNT_1_BIT;
    d.loadOp = a.load_op;
    d.storeOp = a.store_op;
    d.stencilLoadOp = a.stencil_load_op;
    d.stencilStoreOp = a.stencil_store_op;
    d.initialLayout = a.initial_layout;
    d.finalLayout = a.final_layout;
    return d;
  };
  for (const AttachmentDesc& a : colors_) {
    color_refs.push_back({static_cast<uint32_t>(attachments.size()), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
    attachments.push_back(describe(a));
  }
  VkAttachmentReference depth_ref{static_cast<uint32_t>(attachments.size()),
                                  VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  if (has_depth_) attachments.push_back(describe(depth_));

  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = static_cast<uint32_t>(color_refs.size());
  subpass.pColorAttachments = color_refs.data();
  subpass.pDepthStencilAttachment = has_depth_ ? &depth_ref : nullptr;

  const VkPipelineStageFlags attachment_stages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                                 VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                                 VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  const VkAccessFlags attachment_writes =
      VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  const VkAccessFlags attachment_access = attachment_writes | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                                          VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
  VkSubpassDependency dependencies[2]{};
  dependencies[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  dependencies[0].dstSubpass = 0;
  dependencies[0].srcStageMask = attachment_stages | VK_PIPELINE_STAGE_TRANSFER_BIT;
  dependencies[0].srcAccessMask = attachment_writes | VK_ACCESS_TRANSFER_WRITE_BIT;
  dependencies[0].dstStageMask = attachment_stages;
  dependencies[0].dstAccessMask = attachment_access;
  dependencies[1].srcSubpass = 0;
  dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  dependencies[1].srcStageMask = attachment_stages;
  dependencies[1].srcAccessMask = attachment_writes;
  dependencies[1].dstStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
  dependencies[1].dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT;

  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = static_cast<uint32_t>(attachments.size());
  info.pAttachments = attachments.data();
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 2;
  info.pDependencies = dependencies;
  VkRenderPass render_pass = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateRenderPass(ctx.device(), &info, nullptr, &render_pass));
  VkDevice device = ctx.device();
  ctx.defer_destroy([device, render_pass] { vkDestroyRenderPass(device, render_pass, nullptr); });
  return render_pass;
}

VkFramebuffer create_framebuffer(GpuContext& ctx, VkRenderPass render_pass,
                                 const std::vector<VkImageView>& attachments, uint32_t width,
                                 uint32_t height) {
  VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  info.renderPass = render_pass;
  info.attachmentCount = static_cast<uint32_t>(attachments.size());
  info.pAttachments = attachments.data();
  info.width = width;
  info.height = height;
  info.layers = 1;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateFramebuffer(ctx.device(), &info, nullptr, &framebuffer));
  VkDevice device = ctx.device();
  ctx.defer_destroy([device, framebuffer] { vkDestroyFramebuffer(device, framebuffer, nullptr); });
  return framebuffer;
}

VkDescriptorSetLayout create_set_layout(GpuContext& ctx,
                                        const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                                        VkDescriptorSetLayoutCreateFlags flags) {
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.flags = flags;
  info.bindingCount = static_cast<uint32_t>(bindings.size());
  info.pBindings = bindings.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateDescriptorSetLayout(ctx.device(), &info, nullptr, &layout));
  VkDevice device = ctx.device();
  ctx.defer_destroy([device, layout] { vkDestroyDescriptorSetLayout(device, layout, nullptr); });
  return layout;
}

VkPipelineLayout create_pipeline_layout(GpuContext& ctx,
                                        const std::vector<VkDescriptorSetLayout>& set_layouts,
                                        const std::vector<VkPushConstantRange>& push_constants) {
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = static_cast<uint32_t>(set_layouts.size());
  info.pSetLayouts = set_layouts.data();
  info.pushConstantRangeCount = static_cast<uint32_t>(push_constants.size());
  info.pPushConstantRanges = push_constants.data();
  VkPipelineLayout layout = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreatePipelineLayout(ctx.device(), &info, nullptr, &layout));
  VkDevice device = ctx.device();
  ctx.defer_destroy([device, layout] { vkDestroyPipelineLayout(device, layout, nullptr); });
  return layout;
}

VkDescriptorPool create_descriptor_pool(GpuContext& ctx, const std::vector<VkDescriptorPoolSize>& sizes,
                                        uint32_t max_sets) {
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = max_sets;
  info.poolSizeCount = static_cast<uint32_t>(sizes.size());
  info.pPoolSizes = sizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateDescriptorPool(ctx.device(), &info, nullptr, &pool));
  VkDevice device = ctx.device();
  // Sets are freed with their pool.
  ctx.defer_destroy([device, pool] { vkDestroyDescriptorPool(device, pool, nullptr); });
  return pool;
}

VkDescriptorSet allocate_descriptor_set(GpuContext& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout) {
  VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  info.descriptorPool = pool;
  info.descriptorSetCount = 1;
  info.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  POM_CHECK_VK(vkAllocateDescriptorSets(ctx.device(), &info, &set));
  return set;
}

void write_buffer_descriptor(GpuContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                             VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range) {
  VkDescriptorBufferInfo buffer_info{buffer, offset, range};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  write.pBufferInfo = &buffer_info;
  vkUpdateDescriptorSets(ctx.device(), 1, &write, 0, nullptr);
}

void write_image_descriptor(GpuContext& ctx, VkDescriptorSet set, uint32_t binding, VkImageView view,
                            VkSampler sampler, VkImageLayout layout) {
  VkDescriptorImageInfo image_info{sampler, view, layout};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &image_info;
  vkUpdateDescriptorSets(ctx.device(), 1, &write, 0, nullptr);
}

VkPipelineColorBlendAttachmentState opaque_blend() {
  VkPipelineColorBlendAttachmentState state{};
  state.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                         VK_COLOR_COMPONENT_A_BIT;
  return state;
}

VkPipelineColorBlendAttachmentState alpha_over_blend() {
  VkPipelineColorBlendAttachmentState state = opaque_blend();
  state.blendEnable = VK_TRUE;
  state.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
  state.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
  state.colorBlendOp = VK_BLEND_OP_ADD;
  state.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
  state.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
  state.alphaBlendOp = VK_BLEND_OP_ADD;
  return state;
}

PipelineBuilder::PipelineBuilder(VkPipelineLayout layout, VkShaderModule vertex, VkShaderModule fragment)
    : layout_(layout), vertex_(vertex), fragment_(fragment) {}

PipelineBuilder& PipelineBuilder::vertex_binding(uint32_t binding, uint32_t stride, VkVertexInputRate rate) {
  bindings_.push_back({binding, stride, rate});
  return *this;
}

PipelineBuilder& PipelineBuilder::vertex_attribute(uint32_t location, uint32_t binding, VkFormat format,
                                                   uint32_t offset) {
  attributes_.push_back({location, binding, format, offset});
  return *this;
}

PipelineBuilder& PipelineBuilder::topology(VkPrimitiveTopology topology, bool primitive_restart) {
  topology_ = topology;
  primitive_restart_ = primitive_restart;
  return *this;
}

PipelineBuilder& PipelineBuilder::cull(VkCullModeFlags mode, VkFrontFace front_face) {
  cull_mode_ = mode;
  front_face_ = front_face;
  return *this;
}

PipelineBuilder& PipelineBuilder::polygon_mode(VkPolygonMode mode) {
  polygon_mode_ = mode;
  return *this;
}

PipelineBuilder& PipelineBuilder::depth_clamp(bool enable) {
  depth_clamp_ = enable;
  return *this;
}

PipelineBuilder& PipelineBuilder::viewport_count(uint32_t count) {
  viewport_count_ = count;
  return *this;
}

PipelineBuilder& PipelineBuilder::depth_bias(float constant, float slope, float clamp) {
  depth_bias_ = true;
  depth_bias_constant_ = constant;
  depth_bias_slope_ = slope;
  depth_bias_clamp_ = clamp;
  return *this;
}

PipelineBuilder& PipelineBuilder::depth(bool test, bool write, VkCompareOp compare) {
  depth_test_ = test;
  depth_write_ = write;
  depth_compare_ = compare;
  return *this;
}

PipelineBuilder& PipelineBuilder::stencil(const VkStencilOpState& front, const VkStencilOpState& back) {
  stencil_test_ = true;
  stencil_front_ = front;
  stencil_back_ = back;
  return *this;
}

PipelineBuilder& PipelineBuilder::blend(const VkPipelineColorBlendAttachmentState& attachment) {
  blends_.push_back(attachment);
  return *this;
}

PipelineBuilder& PipelineBuilder::logic_op(bool enable, VkLogicOp op) {
  logic_op_enable_ = enable;
  logic_op_ = op;
  return *this;
}

PipelineBuilder& PipelineBuilder::blend_constants(float r, float g, float b, float a) {
  blend_constants_[0] = r;
  blend_constants_[1] = g;
  blend_constants_[2] = b;
  blend_constants_[3] = a;
  return *this;
}

PipelineBuilder& PipelineBuilder::dynamic_state(VkDynamicState state) {
  dynamic_states_.push_back(state);
  return *this;
}

PipelineBuilder& PipelineBuilder::viewport(uint32_t width, uint32_t height) {
  width_ = width;
  height_ = height;
  return *this;
}

PipelineBuilder& PipelineBuilder::render_pass(VkRenderPass render_pass, uint32_t subpass) {
  render_pass_ = render_pass;
  subpass_ = subpass;
  dynamic_rendering_ = false;
  return *this;
}

PipelineBuilder& PipelineBuilder::dynamic_rendering(const std::vector<VkFormat>& color_formats,
                                                    VkFormat depth_format, VkFormat stencil_format) {
  dynamic_rendering_ = true;
  render_pass_ = VK_NULL_HANDLE;
  color_formats_ = color_formats;
  depth_format_ = depth_format;
  stencil_format_ = stencil_format;
  return *this;
}

VkPipeline PipelineBuilder::build(GpuContext& ctx) const {
  POM_CHECK(dynamic_rendering_ || render_pass_ != VK_NULL_HANDLE,
            "a pipeline needs a render pass or dynamic-rendering formats");
  VkPipelineShaderStageCreateInfo stages[2]{};
  stages[0].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vertex_;
  stages[0].pName = "main";
  stages[1].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fragment_;
  stages[1].pName = "main";

  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount = static_cast<uint32_t>(bindings_.size());
  vertex_input.pVertexBindingDescriptions = bindings_.data();
  vertex_input.vertexAttributeDescriptionCount = static_cast<uint32_t>(attributes_.size());
  vertex_input.pVertexAttributeDescriptions = attributes_.data();

  VkPipelineInputAssemblyStateCreateInfo input_assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  input_assembly.topology = topology_;
  input_assembly.primitiveRestartEnable = primitive_restart_ ? VK_TRUE : VK_FALSE;

  auto is_dynamic = [this](VkDynamicState state) {
    return std::find(dynamic_states_.begin(), dynamic_states_.end(), state) != dynamic_states_.end();
  };
  const VkViewport viewport{0.0f, 0.0f, float(width_), float(height_), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, {width_, height_}};
  VkPipelineViewportStateCreateInfo viewport_state{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  // With the *_WITH_COUNT dynamic states the count itself is dynamic and must be 0 here.
  POM_CHECK(viewport_count_ == 1 || (is_dynamic(VK_DYNAMIC_STATE_VIEWPORT) && is_dynamic(VK_DYNAMIC_STATE_SCISSOR)),
            "several viewports need dynamic viewports and scissors");
  viewport_state.viewportCount = is_dynamic(VK_DYNAMIC_STATE_VIEWPORT_WITH_COUNT) ? 0 : viewport_count_;
  viewport_state.pViewports = &viewport;
  viewport_state.scissorCount = is_dynamic(VK_DYNAMIC_STATE_SCISSOR_WITH_COUNT) ? 0 : viewport_count_;
  viewport_state.pScissors = &scissor;

  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = polygon_mode_;
  raster.depthClampEnable = depth_clamp_ ? VK_TRUE : VK_FALSE;
  raster.cullMode = cull_mode_;
  raster.frontFace = front_face_;
  raster.lineWidth = 1.0f;
  raster.depthBiasEnable = depth_bias_ ? VK_TRUE : VK_FALSE;
  raster.depthBiasConstantFactor = depth_bias_constant_;
  raster.depthBiasSlopeFactor = depth_bias_slope_;
  raster.depthBiasClamp = depth_bias_clamp_;

  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

  VkPipelineDepthStencilStateCreateInfo depth_stencil{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth_stencil.depthTestEnable = depth_test_ ? VK_TRUE : VK_FALSE;
  depth_stencil.depthWriteEnable = depth_write_ ? VK_TRUE : VK_FALSE;
  depth_stencil.depthCompareOp = depth_compare_;
  depth_stencil.stencilTestEnable = stencil_test_ ? VK_TRUE : VK_FALSE;
  depth_stencil.front = stencil_front_;
  depth_stencil.back = stencil_back_;
  depth_stencil.maxDepthBounds = 1.0f;

  std::vector<VkPipelineColorBlendAttachmentState> blends = blends_;
  const size_t color_count = dynamic_rendering_ ? color_formats_.size() : 1;
  if (blends.empty()) blends.assign(color_count, opaque_blend());
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = static_cast<uint32_t>(blends.size());
  blend.pAttachments = blends.data();
  blend.logicOpEnable = logic_op_enable_ ? VK_TRUE : VK_FALSE;
  blend.logicOp = logic_op_;
  std::copy(std::begin(blend_constants_), std::end(blend_constants_), blend.blendConstants);

  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = static_cast<uint32_t>(dynamic_states_.size());
  dynamic.pDynamicStates = dynamic_states_.data();

  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = static_cast<uint32_t>(color_formats_.size());
  rendering.pColorAttachmentFormats = color_formats_.data();
  rendering.depthAttachmentFormat = depth_format_;
  rendering.stencilAttachmentFormat = stencil_format_;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = dynamic_rendering_ ? &rendering : nullptr;
  info.stageCount = fragment_ != VK_NULL_HANDLE ? 2 : 1;  // no fragment shader: depth/stencil only
  info.pStages = stages;
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &input_assembly;
  info.pViewportState = &viewport_state;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth_stencil;
  info.pColorBlendState = &blend;
  info.pDynamicState = dynamic_states_.empty() ? nullptr : &dynamic;
  info.layout = layout_;
  info.renderPass = render_pass_;
  info.subpass = subpass_;
  VkPipeline pipeline = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  VkDevice device = ctx.device();
  ctx.defer_destroy([device, pipeline] { vkDestroyPipeline(device, pipeline, nullptr); });
  return pipeline;
}

}  // namespace pom::harness
