// TestObjects (plan_test_objects.h).
#include "plan_test_objects.h"

#include <cstdint>

#include "plan.frag.h"
#include "plan.vert.h"

namespace pomtest {

TestObjects::~TestObjects() {
  for (auto it = destroys_.rbegin(); it != destroys_.rend(); ++it) (*it)();
}

VkDeviceMemory TestObjects::bind_memory(const VkMemoryRequirements& requirements) {
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = layer_.memory_type(requirements.memoryTypeBits, 0);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  POMTEST_VK(vk_.AllocateMemory(layer_.device(), &info, nullptr, &memory));
  VkDevice device = layer_.device();
  later([this, device, memory] { vk_.FreeMemory(device, memory, nullptr); });
  return memory;
}

VkBuffer TestObjects::buffer(VkDeviceSize size, VkBufferUsageFlags usage) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  VkBuffer buffer = VK_NULL_HANDLE;
  POMTEST_VK(vk_.CreateBuffer(layer_.device(), &info, nullptr, &buffer));
  VkMemoryRequirements requirements{};
  vk_.GetBufferMemoryRequirements(layer_.device(), buffer, &requirements);
  VkDeviceMemory memory = bind_memory(requirements);  // freed after the buffer is destroyed
  POMTEST_VK(vk_.BindBufferMemory(layer_.device(), buffer, memory, 0));
  later([this, buffer] { vk_.DestroyBuffer(layer_.device(), buffer, nullptr); });
  return buffer;
}

AttachmentImage TestObjects::image(VkFormat format, uint32_t width, uint32_t height, VkImageUsageFlags usage,
                                   VkSampleCountFlagBits samples) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  AttachmentImage out;
  POMTEST_VK(vk_.CreateImage(layer_.device(), &info, nullptr, &out.image));
  VkMemoryRequirements requirements{};
  vk_.GetImageMemoryRequirements(layer_.device(), out.image, &requirements);
  VkDeviceMemory memory = bind_memory(requirements);
  POMTEST_VK(vk_.BindImageMemory(layer_.device(), out.image, memory, 0));
  VkImage image = out.image;
  later([this, image] { vk_.DestroyImage(layer_.device(), image, nullptr); });

  const bool depth = usage & VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = out.image;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {VkImageAspectFlags(depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0, 1, 0,
                           1};
  POMTEST_VK(vk_.CreateImageView(layer_.device(), &view, nullptr, &out.view));
  VkImageView v = out.view;
  later([this, v] { vk_.DestroyImageView(layer_.device(), v, nullptr); });
  return out;
}

VkRenderPass TestObjects::render_pass(const RenderPassDesc& desc) {
  std::vector<VkAttachmentDescription> attachments;
  std::vector<VkAttachmentReference> colors;
  for (VkFormat f : desc.colors) {
    colors.push_back({uint32_t(attachments.size()), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
    attachments.push_back({0, f, desc.samples, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE,
                           VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                           VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL});
  }
  VkAttachmentReference depth{VK_ATTACHMENT_UNUSED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  if (desc.depth != VK_FORMAT_UNDEFINED) {
    depth.attachment = uint32_t(attachments.size());
    attachments.push_back({0, desc.depth, desc.samples, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                           VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                           VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL});
  }
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = uint32_t(colors.size());
  subpass.pColorAttachments = colors.data();
  subpass.pDepthStencilAttachment = desc.depth != VK_FORMAT_UNDEFINED ? &depth : nullptr;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = uint32_t(attachments.size());
  info.pAttachments = attachments.data();
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  VkRenderPass pass = VK_NULL_HANDLE;
  POMTEST_VK(vk_.CreateRenderPass(layer_.device(), &info, nullptr, &pass));
  later([this, pass] { vk_.DestroyRenderPass(layer_.device(), pass, nullptr); });
  return pass;
}

VkFramebuffer TestObjects::framebuffer(VkRenderPass pass, const std::vector<VkImageView>& views, uint32_t width,
                                       uint32_t height) {
  VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  info.renderPass = pass;
  info.attachmentCount = uint32_t(views.size());
  info.pAttachments = views.data();
  info.width = width;
  info.height = height;
  info.layers = 1;
  VkFramebuffer fb = VK_NULL_HANDLE;
  POMTEST_VK(vk_.CreateFramebuffer(layer_.device(), &info, nullptr, &fb));
  later([this, fb] { vk_.DestroyFramebuffer(layer_.device(), fb, nullptr); });
  return fb;
}

VkDescriptorSetLayout TestObjects::set_layout(VkDescriptorType type, VkShaderStageFlags stages) {
  VkDescriptorSetLayoutBinding binding{0, type, 1, stages, nullptr};
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.bindingCount = 1;
  info.pBindings = &binding;
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  POMTEST_VK(vk_.CreateDescriptorSetLayout(layer_.device(), &info, nullptr, &layout));
  later([this, layout] { vk_.DestroyDescriptorSetLayout(layer_.device(), layout, nullptr); });
  return layout;
}

VkPipelineLayout TestObjects::pipeline_layout(VkDescriptorSetLayout set_layout) {
  VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT, 0, 16};
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = 1;
  info.pSetLayouts = &set_layout;
  info.pushConstantRangeCount = 1;
  info.pPushConstantRanges = &range;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  POMTEST_VK(vk_.CreatePipelineLayout(layer_.device(), &info, nullptr, &layout));
  later([this, layout] { vk_.DestroyPipelineLayout(layer_.device(), layout, nullptr); });
  return layout;
}

VkDescriptorSet TestObjects::descriptor_set(VkDescriptorSetLayout layout, VkDescriptorType type, VkBuffer buffer,
                                            VkDeviceSize range) {
  if (!descriptor_pool_) {
    VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 8}, {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 8}};
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.maxSets = 8;
    info.poolSizeCount = 2;
    info.pPoolSizes = sizes;
    POMTEST_VK(vk_.CreateDescriptorPool(layer_.device(), &info, nullptr, &descriptor_pool_));
    later([this] { vk_.DestroyDescriptorPool(layer_.device(), descriptor_pool_, nullptr); });
  }
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = descriptor_pool_;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  POMTEST_VK(vk_.AllocateDescriptorSets(layer_.device(), &alloc, &set));
  VkDescriptorBufferInfo info{buffer, 0, range};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.descriptorCount = 1;
  write.descriptorType = type;
  write.pBufferInfo = &info;
  vk_.UpdateDescriptorSets(layer_.device(), 1, &write, 0, nullptr);
  return set;
}

VkShaderModule TestObjects::shader(const uint32_t* words, size_t bytes) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = bytes;
  info.pCode = words;
  VkShaderModule module = VK_NULL_HANDLE;
  POMTEST_VK(vk_.CreateShaderModule(layer_.device(), &info, nullptr, &module));
  later([this, module] { vk_.DestroyShaderModule(layer_.device(), module, nullptr); });
  return module;
}

VkPipeline TestObjects::pipeline(const PipelineDesc& d) {
  if (!vertex_) {
    vertex_ = shader(plan_vert_spv, sizeof(plan_vert_spv));
    fragment_ = shader(plan_frag_spv, sizeof(plan_frag_spv));
  }
  VkSpecializationMapEntry entry{7, 0, sizeof(float)};
  VkSpecializationInfo specialization{1, &entry, sizeof(float), &d.specialized_scale};
  VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                               {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vertex_;
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fragment_;
  stages[1].pName = "main";
  stages[1].pSpecializationInfo = &specialization;

  VkVertexInputBindingDescription binding{0, 8, VK_VERTEX_INPUT_RATE_VERTEX};
  VkVertexInputAttributeDescription attribute{0, 0, VK_FORMAT_R32G32_SFLOAT, 0};
  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount = 1;
  vertex_input.pVertexBindingDescriptions = &binding;
  vertex_input.vertexAttributeDescriptionCount = 1;
  vertex_input.pVertexAttributeDescriptions = &attribute;
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = d.topology;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.pViewports = &d.static_viewport;
  viewport.scissorCount = 1;
  viewport.pScissors = &d.static_scissor;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = d.polygon_mode;
  raster.cullMode = VK_CULL_MODE_BACK_BIT;
  raster.frontFace = VK_FRONT_FACE_CLOCKWISE;
  raster.depthBiasEnable = d.depth_bias;
  raster.depthBiasConstantFactor = d.depth_bias ? 2.0f : 0.0f;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = d.samples;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = VK_TRUE;
  depth.depthCompareOp = d.depth_compare;
  depth.maxDepthBounds = 1.0f;
  std::vector<VkPipelineColorBlendAttachmentState> blends(d.colors.size());
  for (VkPipelineColorBlendAttachmentState& b : blends) {
    b.blendEnable = d.alpha_blend;
    b.srcColorBlendFactor = b.srcAlphaBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    b.dstColorBlendFactor = b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    b.colorBlendOp = b.alphaBlendOp = VK_BLEND_OP_ADD;
    b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                       VK_COLOR_COMPONENT_A_BIT;
  }
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = uint32_t(blends.size());
  blend.pAttachments = blends.data();
  std::vector<VkDynamicState> dynamic_states;
  if (d.dynamic_viewport_scissor) dynamic_states = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  dynamic_states.insert(dynamic_states.end(), d.more_dynamic_states.begin(), d.more_dynamic_states.end());
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = uint32_t(dynamic_states.size());
  dynamic.pDynamicStates = dynamic_states.data();
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = uint32_t(d.colors.size());
  rendering.pColorAttachmentFormats = d.colors.data();
  rendering.depthAttachmentFormat = d.depth;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = d.render_pass ? nullptr : &rendering;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = d.depth != VK_FORMAT_UNDEFINED ? &depth : nullptr;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = d.layout;
  info.renderPass = d.render_pass;
  VkPipeline pipeline = VK_NULL_HANDLE;
  POMTEST_VK(vk_.CreateGraphicsPipelines(layer_.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  later([this, pipeline] { vk_.DestroyPipeline(layer_.device(), pipeline, nullptr); });
  return pipeline;
}

VkCommandBuffer TestObjects::command_buffer(VkCommandBufferLevel level) {
  if (!pool_) {
    VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    info.queueFamilyIndex = layer_.queue_family();
    POMTEST_VK(vk_.CreateCommandPool(layer_.device(), &info, nullptr, &pool_));
    later([this] { vk_.DestroyCommandPool(layer_.device(), pool_, nullptr); });
  }
  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = pool_;
  info.level = level;
  info.commandBufferCount = 1;
  VkCommandBuffer cb = VK_NULL_HANDLE;
  POMTEST_VK(vk_.AllocateCommandBuffers(layer_.device(), &info, &cb));
  return cb;  // freed with the pool
}

}  // namespace pomtest
