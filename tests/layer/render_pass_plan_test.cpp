// The render-pass planner on command lists captured by the real layer code: a supported
// pass and what its plan holds (attachments, state snapshots of draws with state changed
// between them, state set before the pass), dynamic rendering, and one test per category
// of unsupported reason. The pipelines' tracked copies are checked along the way.
#include <cstdint>
#include <cstring>

#include "plan.frag.h"
#include "plan.vert.h"
#include "plan_test_fixture.h"

namespace pomtest {
namespace {

constexpr VkImageUsageFlags kColorUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
constexpr VkImageUsageFlags kDepthUsage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;

// Everything a pass of the tests binds: set 0 has one dynamic uniform buffer.
struct Bindings {
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkBuffer vertices0 = VK_NULL_HANDLE, vertices1 = VK_NULL_HANDLE, indices = VK_NULL_HANDLE;
};

class RenderPassPlan : public PlanFixture {
 protected:
  Bindings make_bindings() {
    Bindings b;
    b.set_layout = objects_->set_layout(VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, VK_SHADER_STAGE_VERTEX_BIT);
    b.layout = objects_->pipeline_layout(b.set_layout);
    VkBuffer uniforms = objects_->buffer(512, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    b.set = objects_->descriptor_set(b.set_layout, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, uniforms, 16);
    b.vertices0 = objects_->buffer(256, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    b.vertices1 = objects_->buffer(256, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    b.indices = objects_->buffer(256, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    return b;
  }

  // Binds what every draw needs: pipeline, viewport/scissor, vertex buffer 0, set 0.
  void bind_basics(VkCommandBuffer cb, VkPipeline pipeline, const Bindings& b) {
    vk().CmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    VkViewport viewport{0, 0, 64, 48, 0, 1};
    VkRect2D scissor{{0, 0}, {64, 48}};
    vk().CmdSetViewport(cb, 0, 1, &viewport);
    vk().CmdSetScissor(cb, 0, 1, &scissor);
    VkDeviceSize offset = 0;
    vk().CmdBindVertexBuffers(cb, 0, 1, &b.vertices0, &offset);
    uint32_t dynamic_offset = 0;
    vk().CmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, b.layout, 0, 1, &b.set, 1, &dynamic_offset);
  }

  // A 64 x 48 framebuffer of one RGBA8 colour attachment for `pass`.
  VkFramebuffer color_framebuffer(VkRenderPass pass) {
    return objects_->framebuffer(pass, {objects_->image(VK_FORMAT_R8G8B8A8_UNORM, 64, 48, kColorUsage).view}, 64, 48);
  }

  void begin_pass(VkCommandBuffer cb, VkRenderPass pass, VkFramebuffer fb, uint32_t clear_count,
                  VkSubpassContents contents = VK_SUBPASS_CONTENTS_INLINE) {
    VkClearValue clears[3]{};
    VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    info.renderPass = pass;
    info.framebuffer = fb;
    info.renderArea = {{0, 0}, {64, 48}};
    info.clearValueCount = clear_count;
    info.pClearValues = clears;
    vk().CmdBeginRenderPass(cb, &info, contents);
  }

  // The reason a one-draw pass with this render pass and pipeline gets.
  // The planner's reason for the pass, "" when it plans it.
  std::string reason_for(const RenderPassDesc& pass_desc, PipelineDesc pipe_desc,
                         VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT) {
    Bindings b = make_bindings();
    VkRenderPass pass = objects_->render_pass(pass_desc);
    std::vector<VkImageView> views;
    for (VkFormat f : pass_desc.colors) views.push_back(objects_->image(f, 64, 48, kColorUsage, samples).view);
    if (pass_desc.depth != VK_FORMAT_UNDEFINED)
      views.push_back(objects_->image(pass_desc.depth, 64, 48, kDepthUsage, samples).view);
    VkFramebuffer fb = objects_->framebuffer(pass, views, 64, 48);
    pipe_desc.layout = b.layout;
    pipe_desc.render_pass = pass;
    VkPipeline pipeline = objects_->pipeline(pipe_desc);
    VkCommandBuffer cb = objects_->command_buffer();
    begin(cb);
    bind_basics(cb, pipeline, b);
    begin_pass(cb, pass, fb, uint32_t(views.size()));
    vk().CmdDraw(cb, 3, 1, 0, 0);
    vk().CmdEndRenderPass(cb);
    POMTEST_VK(vk().EndCommandBuffer(cb));
    pom::RenderPassPlanResult result = plan(cb);
    EXPECT_EQ(result.supported(), result.unsupported_reason.empty());
    return result.unsupported_reason;
  }

  // A one-colour-attachment pass with a pipeline for it, and a command buffer recording
  // inside it (the basics bound, the pass begun with inline contents).
  struct SimplePass {
    Bindings bindings;
    VkRenderPass pass = VK_NULL_HANDLE;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VkCommandBuffer cb = VK_NULL_HANDLE;
  };
  SimplePass begin_simple_pass() {
    SimplePass p;
    p.bindings = make_bindings();
    p.pass = objects_->render_pass({});
    p.framebuffer = color_framebuffer(p.pass);
    PipelineDesc desc;
    desc.layout = p.bindings.layout;
    desc.render_pass = p.pass;
    p.pipeline = objects_->pipeline(desc);
    p.cb = objects_->command_buffer();
    begin(p.cb);
    bind_basics(p.cb, p.pipeline, p.bindings);
    begin_pass(p.cb, p.pass, p.framebuffer, 1);
    return p;
  }
  // Ends the pass and the command buffer, and plans the pass.
  pom::RenderPassPlanResult end_and_plan(const SimplePass& p) {
    vk().CmdEndRenderPass(p.cb);
    POMTEST_VK(vk().EndCommandBuffer(p.cb));
    return plan(p.cb);
  }
};

TEST_F(RenderPassPlan, SupportedPassSnapshotsTheStateOfEachDraw) {
  Bindings b = make_bindings();
  VkRenderPass pass = objects_->render_pass({{VK_FORMAT_R8G8B8A8_UNORM}, VK_FORMAT_D32_SFLOAT});
  AttachmentImage color = objects_->image(VK_FORMAT_R8G8B8A8_UNORM, 64, 48, kColorUsage);
  AttachmentImage depth = objects_->image(VK_FORMAT_D32_SFLOAT, 64, 48, kDepthUsage);
  VkFramebuffer fb = objects_->framebuffer(pass, {color.view, depth.view}, 64, 48);
  PipelineDesc dynamic_desc;
  dynamic_desc.layout = b.layout;
  dynamic_desc.render_pass = pass;
  dynamic_desc.depth = VK_FORMAT_D32_SFLOAT;
  VkPipeline dynamic_viewport = objects_->pipeline(dynamic_desc);
  PipelineDesc static_desc = dynamic_desc;
  static_desc.dynamic_viewport_scissor = false;
  static_desc.static_viewport = {1, 2, 30, 20, 0.25f, 0.75f};
  static_desc.static_scissor = {{3, 4}, {10, 11}};
  static_desc.alpha_blend = true;
  static_desc.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;
  VkPipeline static_viewport = objects_->pipeline(static_desc);

  VkCommandBuffer cb = objects_->command_buffer();
  begin(cb);
  // State set before the pass counts (commands 0-5).
  vk().CmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, dynamic_viewport);
  VkViewport viewport{0, 0, 64, 48, 0, 1};
  VkRect2D scissor{{5, 6}, {40, 30}};
  vk().CmdSetViewport(cb, 0, 1, &viewport);
  vk().CmdSetScissor(cb, 0, 1, &scissor);
  VkDeviceSize offset16 = 16;
  vk().CmdBindVertexBuffers(cb, 0, 1, &b.vertices0, &offset16);
  uint32_t dynamic_offset = 256;
  vk().CmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, b.layout, 0, 1, &b.set, 1, &dynamic_offset);
  const float push[4] = {1, 2, 3, 4};
  vk().CmdPushConstants(cb, b.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), push);

  VkClearValue clears[2];
  clears[0].color = {{0.1f, 0.2f, 0.3f, 0.4f}};
  clears[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  info.renderPass = pass;
  info.framebuffer = fb;
  info.renderArea = {{2, 3}, {60, 40}};
  info.clearValueCount = 2;
  info.pClearValues = clears;
  vk().CmdBeginRenderPass(cb, &info, VK_SUBPASS_CONTENTS_INLINE);  // 6
  vk().CmdDraw(cb, 3, 1, 0, 0);                                     // 7
  const float nine = 9;
  vk().CmdPushConstants(cb, b.layout, VK_SHADER_STAGE_VERTEX_BIT, 4, sizeof(nine), &nine);  // 8
  VkDeviceSize offset0 = 0;
  vk().CmdBindVertexBuffers(cb, 0, 1, &b.vertices1, &offset0);                  // 9
  vk().CmdBindIndexBuffer(cb, b.indices, 8, VK_INDEX_TYPE_UINT16);              // 10
  vk().CmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, static_viewport);   // 11
  vk().CmdDrawIndexed(cb, 6, 2, 1, -1, 3);                                      // 12
  vk().CmdEndRenderPass(cb);                                                    // 13
  POMTEST_VK(vk().EndCommandBuffer(cb));

  pom::RenderPassPlanResult result = plan(cb);
  ASSERT_TRUE(result.supported()) << result.unsupported_reason;
  const pom::RenderPassPlan& p = *result.plan;
  EXPECT_EQ(p.begin_index, 6u);
  EXPECT_EQ(p.begin_command->type, pom::CmdType::CmdBeginRenderPass);
  EXPECT_EQ(p.end_index, 13u);
  EXPECT_EQ(p.end_command->type, pom::CmdType::CmdEndRenderPass);
  EXPECT_FALSE(p.dynamic_rendering);
  EXPECT_EQ(p.render_pass, pass);
  EXPECT_EQ(p.framebuffer, fb);
  EXPECT_EQ(p.render_area.offset.x, 2);
  EXPECT_EQ(p.render_area.extent.height, 40u);
  EXPECT_EQ(p.framebuffer_width, 64u);
  EXPECT_EQ(p.framebuffer_height, 48u);

  ASSERT_EQ(p.color_attachments.size(), 1u);
  const pom::PlannedAttachment& c = p.color_attachments[0];
  EXPECT_EQ(c.image, color.image);
  EXPECT_EQ(c.view, color.view);
  EXPECT_EQ(c.format, VK_FORMAT_R8G8B8A8_UNORM);
  EXPECT_EQ(c.aspect, VkImageAspectFlags(VK_IMAGE_ASPECT_COLOR_BIT));
  EXPECT_EQ(c.mip_level, 0u);
  EXPECT_EQ(c.base_array_layer, 0u);
  EXPECT_EQ(c.layer_count, 1u);
  EXPECT_EQ(c.mip_extent.width, 64u);
  EXPECT_EQ(c.load_op, VK_ATTACHMENT_LOAD_OP_CLEAR);
  EXPECT_EQ(c.store_op, VK_ATTACHMENT_STORE_OP_STORE);
  EXPECT_FLOAT_EQ(c.clear_value.color.float32[2], 0.3f);
  EXPECT_EQ(c.initial_layout, VK_IMAGE_LAYOUT_UNDEFINED);
  EXPECT_EQ(c.subpass_layout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(c.final_layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  ASSERT_TRUE(p.depth_attachment.has_value());
  EXPECT_EQ(p.depth_attachment->image, depth.image);
  EXPECT_EQ(p.depth_attachment->format, VK_FORMAT_D32_SFLOAT);
  EXPECT_EQ(p.depth_attachment->aspect, VkImageAspectFlags(VK_IMAGE_ASPECT_DEPTH_BIT));
  EXPECT_FLOAT_EQ(p.depth_attachment->clear_value.depthStencil.depth, 1.0f);
  EXPECT_EQ(p.depth_attachment->final_layout, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);

  ASSERT_EQ(p.draws.size(), 2u);
  const pom::PlannedDraw& d0 = p.draws[0];
  EXPECT_EQ(d0.command_index, 7u);
  EXPECT_EQ(d0.pipeline_handle, dynamic_viewport);
  EXPECT_EQ(d0.pipeline_layout, b.layout);
  ASSERT_EQ(d0.descriptor_sets.size(), 1u);
  EXPECT_EQ(d0.descriptor_sets[0].set, b.set);
  EXPECT_EQ(d0.descriptor_sets[0].layout, b.layout);
  EXPECT_EQ(d0.descriptor_sets[0].dynamic_offsets, std::vector<uint32_t>{256});
  ASSERT_EQ(d0.push_constants.bytes.size(), 16u);
  EXPECT_EQ(std::memcmp(d0.push_constants.bytes.data(), push, 16), 0);
  ASSERT_EQ(d0.push_constants.ranges.size(), 1u);
  EXPECT_EQ(d0.push_constants.ranges[0].stages, VkShaderStageFlags(VK_SHADER_STAGE_VERTEX_BIT));
  ASSERT_EQ(d0.vertex_buffers.size(), 1u);
  EXPECT_EQ(d0.vertex_buffers[0].buffer, b.vertices0);
  EXPECT_EQ(d0.vertex_buffers[0].offset, 16u);
  EXPECT_EQ(d0.index_buffer.buffer, VkBuffer(VK_NULL_HANDLE));
  EXPECT_EQ(d0.state.viewport.width, 64.0f);
  EXPECT_EQ(d0.state.scissor.offset.x, 5);
  EXPECT_EQ(d0.state.scissor.extent.width, 40u);
  EXPECT_FALSE(d0.params.indexed);
  EXPECT_EQ(d0.params.count, 3u);
  EXPECT_EQ(d0.params.instance_count, 1u);

  const pom::PlannedDraw& d1 = p.draws[1];
  EXPECT_EQ(d1.command_index, 12u);
  EXPECT_EQ(d1.pipeline_handle, static_viewport);
  EXPECT_EQ(d1.descriptor_sets[0].set, b.set);  // still bound
  float pushed[4];
  std::memcpy(pushed, d1.push_constants.bytes.data(), 16);
  EXPECT_EQ(pushed[0], 1.0f);
  EXPECT_EQ(pushed[1], 9.0f);
  EXPECT_EQ(pushed[3], 4.0f);
  ASSERT_EQ(d1.push_constants.ranges.size(), 2u);
  EXPECT_EQ(d1.push_constants.ranges[1].offset, 4u);
  EXPECT_EQ(d1.push_constants.ranges[1].size, 4u);
  EXPECT_EQ(d1.vertex_buffers[0].buffer, b.vertices1);
  EXPECT_EQ(d1.vertex_buffers[0].offset, 0u);
  EXPECT_EQ(d1.index_buffer.buffer, b.indices);
  EXPECT_EQ(d1.index_buffer.offset, 8u);
  EXPECT_EQ(d1.index_buffer.type, VK_INDEX_TYPE_UINT16);
  // The static pipeline's viewport and scissor, not the dynamic ones set earlier.
  EXPECT_EQ(d1.state.viewport.x, 1.0f);
  EXPECT_EQ(d1.state.viewport.minDepth, 0.25f);
  EXPECT_EQ(d1.state.scissor.offset.y, 4);
  EXPECT_EQ(d1.state.scissor.extent.height, 11u);
  EXPECT_TRUE(d1.params.indexed);
  EXPECT_EQ(d1.params.count, 6u);
  EXPECT_EQ(d1.params.instance_count, 2u);
  EXPECT_EQ(d1.params.first, 1u);
  EXPECT_EQ(d1.params.vertex_offset, -1);
  EXPECT_EQ(d1.params.first_instance, 3u);
  EXPECT_EQ(p.state_commands.size(), 4u);

  // The tracked pipeline copies.
  const pom::GraphicsPipelineState& a = *d0.pipeline;
  ASSERT_EQ(a.stages.size(), 2u);
  const pom::ShaderStageState* vs = a.stage(VK_SHADER_STAGE_VERTEX_BIT);
  ASSERT_TRUE(vs && vs->spirv);
  ASSERT_EQ(vs->spirv->size() * 4, sizeof(plan_vert_spv));
  EXPECT_EQ(std::memcmp(vs->spirv->data(), plan_vert_spv, sizeof(plan_vert_spv)), 0);
  EXPECT_EQ(vs->entry_point, "main");
  const pom::ShaderStageState* fs = a.stage(VK_SHADER_STAGE_FRAGMENT_BIT);
  ASSERT_TRUE(fs && fs->spirv);
  EXPECT_EQ(fs->spirv->size() * 4, sizeof(plan_frag_spv));
  ASSERT_EQ(fs->specialization_entries.size(), 1u);
  EXPECT_EQ(fs->specialization_entries[0].constantID, 7u);
  ASSERT_EQ(fs->specialization_data.size(), sizeof(float));
  float scale;
  std::memcpy(&scale, fs->specialization_data.data(), sizeof(scale));
  EXPECT_EQ(scale, 0.5f);
  ASSERT_EQ(a.vertex_input.bindings.size(), 1u);
  EXPECT_EQ(a.vertex_input.bindings[0].stride, 8u);
  ASSERT_EQ(a.vertex_input.attributes.size(), 1u);
  EXPECT_EQ(a.vertex_input.attributes[0].format, VK_FORMAT_R32G32_SFLOAT);
  EXPECT_EQ(a.rasterization.cull_mode, VkCullModeFlags(VK_CULL_MODE_BACK_BIT));
  EXPECT_EQ(a.rasterization.front_face, VK_FRONT_FACE_CLOCKWISE);
  EXPECT_TRUE(a.is_dynamic(VK_DYNAMIC_STATE_VIEWPORT));
  EXPECT_TRUE(a.viewport.viewports.empty());  // dynamic: the pointer is not copied
  EXPECT_TRUE(a.depth_stencil.present);
  EXPECT_EQ(a.target.render_pass, pass);
  EXPECT_EQ(a.target.depth_format, VK_FORMAT_D32_SFLOAT);
  ASSERT_TRUE(a.layout_state);
  ASSERT_EQ(a.layout_state->push_constant_ranges.size(), 1u);  // the application's own range
  ASSERT_EQ(a.layout_state->set_layout_states.size(), 1u);
  EXPECT_EQ(a.layout_state->set_layout_states[0]->bindings.at(0).type, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC);
  const pom::GraphicsPipelineState& s = *d1.pipeline;
  EXPECT_TRUE(s.color_blend.attachments.at(0).blendEnable);
  EXPECT_EQ(s.depth_stencil.info.depthCompareOp, VK_COMPARE_OP_GREATER_OR_EQUAL);
  EXPECT_EQ(pom::pipeline_unsupported_reason(s), "");
}

TEST_F(RenderPassPlan, DynamicRenderingUsesTheImageLayoutThroughout) {
  Bindings b = make_bindings();
  AttachmentImage color = objects_->image(VK_FORMAT_B8G8R8A8_UNORM, 32, 16, kColorUsage);
  AttachmentImage depth = objects_->image(VK_FORMAT_D32_SFLOAT, 32, 16, kDepthUsage);
  PipelineDesc desc;
  desc.layout = b.layout;
  desc.colors = {VK_FORMAT_B8G8R8A8_UNORM};
  desc.depth = VK_FORMAT_D32_SFLOAT;
  VkPipeline pipeline = objects_->pipeline(desc);
  VkCommandBuffer cb = objects_->command_buffer();
  begin(cb);
  bind_basics(cb, pipeline, b);
  VkRenderingAttachmentInfo color_info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color_info.imageView = color.view;
  color_info.imageLayout = VK_IMAGE_LAYOUT_GENERAL;
  color_info.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  color_info.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  VkRenderingAttachmentInfo depth_info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth_info.imageView = depth.view;
  depth_info.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth_info.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth_info.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth_info.clearValue.depthStencil = {0.5f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {32, 16}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color_info;
  rendering.pDepthAttachment = &depth_info;
  vk().CmdBeginRendering(cb, &rendering);
  vk().CmdDraw(cb, 3, 1, 0, 0);
  vk().CmdEndRendering(cb);
  POMTEST_VK(vk().EndCommandBuffer(cb));

  pom::RenderPassPlanResult result = plan(cb);
  ASSERT_TRUE(result.supported()) << result.unsupported_reason;
  const pom::RenderPassPlan& p = *result.plan;
  EXPECT_TRUE(p.dynamic_rendering);
  EXPECT_EQ(p.end_command->type, pom::CmdType::CmdEndRendering);
  EXPECT_EQ(p.framebuffer_width, 32u);
  EXPECT_EQ(p.framebuffer_height, 16u);
  EXPECT_EQ(p.color_attachments.at(0).format, VK_FORMAT_B8G8R8A8_UNORM);
  EXPECT_EQ(p.color_attachments[0].load_op, VK_ATTACHMENT_LOAD_OP_LOAD);
  EXPECT_EQ(p.color_attachments[0].initial_layout, VK_IMAGE_LAYOUT_GENERAL);
  EXPECT_EQ(p.color_attachments[0].final_layout, VK_IMAGE_LAYOUT_GENERAL);
  ASSERT_TRUE(p.depth_attachment.has_value());
  EXPECT_EQ(p.depth_attachment->initial_layout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  EXPECT_FLOAT_EQ(p.depth_attachment->clear_value.depthStencil.depth, 0.5f);
  ASSERT_EQ(p.draws.size(), 1u);
  EXPECT_EQ(p.draws[0].pipeline->target.render_pass, VkRenderPass(VK_NULL_HANDLE));
}

TEST_F(RenderPassPlan, RenderPass2IsPlannedLikeRenderPass) {
  Bindings b = make_bindings();
  VkAttachmentDescription2 attachment{VK_STRUCTURE_TYPE_ATTACHMENT_DESCRIPTION_2};
  attachment.format = VK_FORMAT_R8G8B8A8_UNORM;
  attachment.samples = VK_SAMPLE_COUNT_1_BIT;
  attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachment.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  attachment.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  VkAttachmentReference2 ref{VK_STRUCTURE_TYPE_ATTACHMENT_REFERENCE_2};
  ref.attachment = 0;
  ref.layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkSubpassDescription2 subpass{VK_STRUCTURE_TYPE_SUBPASS_DESCRIPTION_2};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  VkRenderPassCreateInfo2 info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO_2};
  info.attachmentCount = 1;
  info.pAttachments = &attachment;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  VkRenderPass pass = VK_NULL_HANDLE;
  POMTEST_VK(vk().CreateRenderPass2(device(), &info, nullptr, &pass));
  AttachmentImage color = objects_->image(VK_FORMAT_R8G8B8A8_UNORM, 64, 48, kColorUsage);
  VkFramebuffer fb = objects_->framebuffer(pass, {color.view}, 64, 48);
  PipelineDesc desc;
  desc.layout = b.layout;
  desc.render_pass = pass;
  VkPipeline pipeline = objects_->pipeline(desc);

  VkCommandBuffer cb = objects_->command_buffer();
  begin(cb);
  bind_basics(cb, pipeline, b);
  VkRenderPassBeginInfo begin_info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin_info.renderPass = pass;
  begin_info.framebuffer = fb;
  begin_info.renderArea = {{0, 0}, {64, 48}};
  VkSubpassBeginInfo subpass_begin{VK_STRUCTURE_TYPE_SUBPASS_BEGIN_INFO};
  subpass_begin.contents = VK_SUBPASS_CONTENTS_INLINE;
  VkSubpassEndInfo subpass_end{VK_STRUCTURE_TYPE_SUBPASS_END_INFO};
  vk().CmdBeginRenderPass2(cb, &begin_info, &subpass_begin);
  vk().CmdDraw(cb, 3, 1, 0, 0);
  vk().CmdEndRenderPass2(cb, &subpass_end);
  POMTEST_VK(vk().EndCommandBuffer(cb));
  pom::RenderPassPlanResult result = plan(cb);
  ASSERT_TRUE(result.supported()) << result.unsupported_reason;
  EXPECT_EQ(result.plan->end_command->type, pom::CmdType::CmdEndRenderPass2);
  EXPECT_EQ(result.plan->color_attachments.at(0).load_op, VK_ATTACHMENT_LOAD_OP_LOAD);
  EXPECT_EQ(result.plan->color_attachments[0].initial_layout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(result.plan->color_attachments[0].final_layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
  EXPECT_EQ(result.plan->draws.size(), 1u);
  // A render pass may be destroyed while framebuffers and pipelines made with it live on.
  vk().DestroyRenderPass(device(), pass, nullptr);
  EXPECT_FALSE(tracked().render_passes.find(pass));
}

// Several colour attachments and depth/stencil formats are planned (the fragment machine
// has them); a colour format it has no converter for is a reason.
TEST_F(RenderPassPlan, TwoColourAttachmentsArePlanned) {
  PipelineDesc desc;
  desc.colors = {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM};
  EXPECT_EQ(reason_for({{VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM}}, desc), "");
}

TEST_F(RenderPassPlan, ColourFormatWithoutConverterIsUnsupported) {
  PipelineDesc desc;
  desc.colors = {VK_FORMAT_R16G16_UNORM};
  EXPECT_NE(reason_for({{VK_FORMAT_R16G16_UNORM}}, desc).find("colour attachment format"), std::string::npos);
}

TEST_F(RenderPassPlan, StencilFormatIsPlanned) {
  PipelineDesc desc;
  desc.depth = VK_FORMAT_D32_SFLOAT_S8_UINT;
  EXPECT_EQ(reason_for({{VK_FORMAT_R8G8B8A8_UNORM}, VK_FORMAT_D32_SFLOAT_S8_UINT}, desc), "");
}

TEST_F(RenderPassPlan, DepthBiasIsPlanned) {
  PipelineDesc desc;
  desc.depth_bias = true;
  EXPECT_EQ(reason_for({}, desc), "");
}

TEST_F(RenderPassPlan, PolygonModeLineIsPlanned) {
  PipelineDesc desc;
  desc.polygon_mode = VK_POLYGON_MODE_LINE;
  EXPECT_EQ(reason_for({}, desc), "");
}

// The geometry stage offsets unfilled triangles as lavapipe's draw module does.
TEST_F(RenderPassPlan, PolygonModeWithDepthBiasIsPlanned) {
  PipelineDesc desc;
  desc.depth_bias = true;
  for (VkPolygonMode mode : {VK_POLYGON_MODE_LINE, VK_POLYGON_MODE_POINT}) {
    desc.polygon_mode = mode;
    EXPECT_EQ(reason_for({}, desc), "") << "polygon mode " << mode;
  }
}

TEST_F(RenderPassPlan, MultisamplingIsUnsupported) {
  PipelineDesc desc;
  desc.samples = VK_SAMPLE_COUNT_4_BIT;
  RenderPassDesc pass;
  pass.samples = VK_SAMPLE_COUNT_4_BIT;
  EXPECT_EQ(reason_for(pass, desc, VK_SAMPLE_COUNT_4_BIT), "multisampled attachments");
}

TEST_F(RenderPassPlan, MultisampledPipelineIsUnsupported) {
  PipelineDesc desc;
  desc.samples = VK_SAMPLE_COUNT_4_BIT;
  Bindings b = make_bindings();
  RenderPassDesc pass_desc;
  pass_desc.samples = VK_SAMPLE_COUNT_4_BIT;
  desc.layout = b.layout;
  desc.render_pass = objects_->render_pass(pass_desc);
  VkPipeline pipeline = objects_->pipeline(desc);
  auto state = tracked().graphics_pipelines.find(pipeline);
  ASSERT_TRUE(state);
  EXPECT_EQ(state->multisample.samples, VK_SAMPLE_COUNT_4_BIT);
  EXPECT_EQ(pom::pipeline_unsupported_reason(*state), "multisampling");
}

// Secondaries are planned as if their commands were inline; each starts with undefined
// state, and what they may not contain is reported with where it was found.
TEST_F(RenderPassPlan, SecondaryCommandBuffersArePlannedInline) {
  Bindings b = make_bindings();
  VkRenderPass pass = objects_->render_pass({});
  VkFramebuffer fb = color_framebuffer(pass);
  PipelineDesc desc;
  desc.layout = b.layout;
  desc.render_pass = pass;
  VkPipeline pipeline = objects_->pipeline(desc);

  VkCommandBuffer secondary = objects_->command_buffer(VK_COMMAND_BUFFER_LEVEL_SECONDARY);
  VkCommandBufferInheritanceInfo inheritance{VK_STRUCTURE_TYPE_COMMAND_BUFFER_INHERITANCE_INFO};
  inheritance.renderPass = pass;
  inheritance.framebuffer = fb;
  VkCommandBufferBeginInfo secondary_begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  secondary_begin.flags = VK_COMMAND_BUFFER_USAGE_RENDER_PASS_CONTINUE_BIT;
  secondary_begin.pInheritanceInfo = &inheritance;
  POMTEST_VK(vk().BeginCommandBuffer(secondary, &secondary_begin));
  bind_basics(secondary, pipeline, b);
  vk().CmdDraw(secondary, 3, 1, 0, 0);
  POMTEST_VK(vk().EndCommandBuffer(secondary));
  VkCommandBuffer bad_secondary = objects_->command_buffer(VK_COMMAND_BUFFER_LEVEL_SECONDARY);
  POMTEST_VK(vk().BeginCommandBuffer(bad_secondary, &secondary_begin));
  bind_basics(bad_secondary, pipeline, b);
  vk().CmdSetDeviceMask(bad_secondary, 1);
  vk().CmdDraw(bad_secondary, 3, 1, 0, 0);
  POMTEST_VK(vk().EndCommandBuffer(bad_secondary));

  VkCommandBuffer cb = objects_->command_buffer();
  begin(cb);
  begin_pass(cb, pass, fb, 1, VK_SUBPASS_CONTENTS_SECONDARY_COMMAND_BUFFERS);
  vk().CmdExecuteCommands(cb, 1, &secondary);
  vk().CmdEndRenderPass(cb);
  POMTEST_VK(vk().EndCommandBuffer(cb));
  pom::RenderPassPlanResult result = plan(cb);
  ASSERT_TRUE(result.supported()) << result.unsupported_reason;
  ASSERT_EQ(result.plan->draws.size(), 1u);
  EXPECT_EQ(result.plan->draws[0].pipeline_handle, pipeline);
  EXPECT_EQ(result.plan->draws[0].params.count, 3u);

  VkCommandBuffer bad = objects_->command_buffer();
  begin(bad);
  begin_pass(bad, pass, fb, 1, VK_SUBPASS_CONTENTS_SECONDARY_COMMAND_BUFFERS);
  vk().CmdExecuteCommands(bad, 1, &bad_secondary);
  vk().CmdEndRenderPass(bad);
  POMTEST_VK(vk().EndCommandBuffer(bad));
  result = plan(bad);
  ASSERT_FALSE(result.supported());
  EXPECT_NE(result.unsupported_reason.find("(in a secondary command buffer)"), std::string::npos)
      << result.unsupported_reason;
}

// Extended dynamic state: the draw's resolved state takes the values set by commands
// (with dynamic strides in its vertex bindings) and the pipeline's for the rest.
TEST_F(RenderPassPlan, ExtendedDynamicStateIsResolvedPerDraw) {
  Bindings b = make_bindings();
  VkRenderPass pass = objects_->render_pass({});
  VkFramebuffer fb = color_framebuffer(pass);
  PipelineDesc desc;
  desc.layout = b.layout;
  desc.render_pass = pass;
  desc.more_dynamic_states = {VK_DYNAMIC_STATE_CULL_MODE, VK_DYNAMIC_STATE_PRIMITIVE_TOPOLOGY,
                              VK_DYNAMIC_STATE_VERTEX_INPUT_BINDING_STRIDE};
  VkPipeline pipeline = objects_->pipeline(desc);
  VkCommandBuffer cb = objects_->command_buffer();
  begin(cb);
  bind_basics(cb, pipeline, b);
  const VkDeviceSize offset = 4, stride = 24;
  vk().CmdBindVertexBuffers2(cb, 0, 1, &b.vertices1, &offset, nullptr, &stride);
  vk().CmdSetCullMode(cb, VK_CULL_MODE_FRONT_BIT);
  vk().CmdSetPrimitiveTopology(cb, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP);
  begin_pass(cb, pass, fb, 1);
  vk().CmdDraw(cb, 3, 1, 0, 0);
  vk().CmdSetCullMode(cb, VK_CULL_MODE_NONE);
  vk().CmdDraw(cb, 3, 1, 0, 0);
  vk().CmdEndRenderPass(cb);
  POMTEST_VK(vk().EndCommandBuffer(cb));
  pom::RenderPassPlanResult result = plan(cb);
  ASSERT_TRUE(result.supported()) << result.unsupported_reason;
  ASSERT_EQ(result.plan->draws.size(), 2u);
  const pom::DrawState& first = result.plan->draws[0].state;
  EXPECT_EQ(first.rasterization.cull_mode, VkCullModeFlags(VK_CULL_MODE_FRONT_BIT));
  EXPECT_EQ(first.rasterization.front_face, VK_FRONT_FACE_CLOCKWISE);  // the pipeline's
  EXPECT_EQ(first.topology, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP);
  ASSERT_EQ(first.vertex_bindings.size(), 1u);
  EXPECT_EQ(first.vertex_bindings[0].stride, 24u);
  EXPECT_EQ(result.plan->draws[0].vertex_buffers.at(0).offset, 4u);
  EXPECT_EQ(result.plan->draws[1].state.rasterization.cull_mode, VkCullModeFlags(VK_CULL_MODE_NONE));
}

// A state the pipeline makes dynamic must be set before the draw; binding a pipeline with
// the state static makes an earlier value undefined.
TEST_F(RenderPassPlan, DynamicStateNotSetIsAReason) {
  Bindings b = make_bindings();
  VkRenderPass pass = objects_->render_pass({});
  VkFramebuffer fb = color_framebuffer(pass);
  PipelineDesc desc;
  desc.layout = b.layout;
  desc.render_pass = pass;
  VkPipeline static_cull = objects_->pipeline(desc);
  desc.more_dynamic_states = {VK_DYNAMIC_STATE_CULL_MODE};
  VkPipeline dynamic_cull = objects_->pipeline(desc);
  VkCommandBuffer cb = objects_->command_buffer();
  begin(cb);
  bind_basics(cb, dynamic_cull, b);
  vk().CmdSetCullMode(cb, VK_CULL_MODE_FRONT_BIT);
  vk().CmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, static_cull);  // the cull mode is undefined now
  vk().CmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, dynamic_cull);
  begin_pass(cb, pass, fb, 1);
  vk().CmdDraw(cb, 3, 1, 0, 0);
  vk().CmdEndRenderPass(cb);
  POMTEST_VK(vk().EndCommandBuffer(cb));
  expect_clean_validation_ = false;  // drawing with an unset dynamic state is an application error
  EXPECT_EQ(plan(cb).unsupported_reason, "a draw whose dynamic cull mode is not set");
}

// Unset dynamic state that nothing reads is no reason (vkd3d leaves both unset): stencil
// values without the stencil test, blend constants without a constant blend factor.
TEST_F(RenderPassPlan, UnsetDynamicStateNothingReadsIsNoReason) {
  Bindings b = make_bindings();
  VkRenderPass pass = objects_->render_pass({});
  VkFramebuffer fb = color_framebuffer(pass);
  PipelineDesc desc;
  desc.layout = b.layout;
  desc.render_pass = pass;
  desc.alpha_blend = true;  // SRC_ALPHA / ONE_MINUS_SRC_ALPHA: no constant factor
  desc.more_dynamic_states = {VK_DYNAMIC_STATE_STENCIL_REFERENCE, VK_DYNAMIC_STATE_STENCIL_COMPARE_MASK,
                              VK_DYNAMIC_STATE_STENCIL_WRITE_MASK, VK_DYNAMIC_STATE_BLEND_CONSTANTS};
  VkPipeline pipeline = objects_->pipeline(desc);
  VkCommandBuffer cb = objects_->command_buffer();
  begin(cb);
  bind_basics(cb, pipeline, b);
  begin_pass(cb, pass, fb, 1);
  vk().CmdDraw(cb, 3, 1, 0, 0);
  vk().CmdEndRenderPass(cb);
  POMTEST_VK(vk().EndCommandBuffer(cb));
  expect_clean_validation_ = false;  // the validation layer asks for every dynamic state
  EXPECT_EQ(plan(cb).unsupported_reason, "");
}

// lavapipe has no depthBounds feature, so an enabled depth bounds test has nothing native
// to match (only a dynamic enable can reach a draw; it is an application error).
TEST_F(RenderPassPlan, DepthBoundsTestIsUnsupported) {
  Bindings b = make_bindings();
  RenderPassDesc pass_desc;
  pass_desc.depth = VK_FORMAT_D32_SFLOAT;
  VkRenderPass pass = objects_->render_pass(pass_desc);
  VkFramebuffer fb = objects_->framebuffer(pass,
                                           {objects_->image(VK_FORMAT_R8G8B8A8_UNORM, 64, 48, kColorUsage).view,
                                            objects_->image(VK_FORMAT_D32_SFLOAT, 64, 48, kDepthUsage).view},
                                           64, 48);
  PipelineDesc desc;
  desc.layout = b.layout;
  desc.render_pass = pass;
  desc.depth = VK_FORMAT_D32_SFLOAT;
  desc.more_dynamic_states = {VK_DYNAMIC_STATE_DEPTH_BOUNDS_TEST_ENABLE};
  VkPipeline pipeline = objects_->pipeline(desc);
  VkCommandBuffer cb = objects_->command_buffer();
  begin(cb);
  bind_basics(cb, pipeline, b);
  expect_clean_validation_ = false;
  vk().CmdSetDepthBoundsTestEnable(cb, VK_TRUE);
  begin_pass(cb, pass, fb, 2);
  vk().CmdDraw(cb, 3, 1, 0, 0);
  vk().CmdEndRenderPass(cb);
  POMTEST_VK(vk().EndCommandBuffer(cb));
  EXPECT_EQ(plan(cb).unsupported_reason, "the depth bounds test");
}

TEST_F(RenderPassPlan, UnsupportedCommandInsideThePass) {
  SimplePass p = begin_simple_pass();
  vk().CmdDraw(p.cb, 3, 1, 0, 0);
  vk().CmdSetDeviceMask(p.cb, 1);
  pom::RenderPassPlanResult result = end_and_plan(p);
  ASSERT_FALSE(result.supported());
  EXPECT_EQ(result.unsupported_reason, "vkCmdSetDeviceMask inside the render pass");
}

// A clear inside the pass is planned at its place between the draws.
TEST_F(RenderPassPlan, ClearAttachmentsArePlannedBetweenDraws) {
  SimplePass p = begin_simple_pass();
  vk().CmdDraw(p.cb, 3, 1, 0, 0);
  VkClearAttachment clear{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
  VkClearRect rect{{{0, 0}, {8, 8}}, 0, 1};
  vk().CmdClearAttachments(p.cb, 1, &clear, 1, &rect);
  vk().CmdDraw(p.cb, 3, 1, 0, 0);
  pom::RenderPassPlanResult result = end_and_plan(p);
  ASSERT_TRUE(result.supported()) << result.unsupported_reason;
  ASSERT_EQ(result.plan->draws.size(), 2u);
  ASSERT_EQ(result.plan->clears.size(), 1u);
  EXPECT_EQ(result.plan->clears[0].before_draw, 1u);
  EXPECT_EQ(result.plan->clears[0].command->rectCount, 1u);
}

TEST_F(RenderPassPlan, StateAfterExecuteCommandsIsUndefined) {
  Bindings b = make_bindings();
  VkRenderPass pass = objects_->render_pass({});
  VkFramebuffer fb = color_framebuffer(pass);
  PipelineDesc desc;
  desc.layout = b.layout;
  desc.render_pass = pass;
  VkPipeline pipeline = objects_->pipeline(desc);
  VkCommandBuffer secondary = objects_->command_buffer(VK_COMMAND_BUFFER_LEVEL_SECONDARY);
  VkCommandBufferInheritanceInfo inheritance{VK_STRUCTURE_TYPE_COMMAND_BUFFER_INHERITANCE_INFO};
  VkCommandBufferBeginInfo secondary_begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  secondary_begin.pInheritanceInfo = &inheritance;
  POMTEST_VK(vk().BeginCommandBuffer(secondary, &secondary_begin));
  POMTEST_VK(vk().EndCommandBuffer(secondary));

  VkCommandBuffer cb = objects_->command_buffer();
  begin(cb);
  bind_basics(cb, pipeline, b);
  vk().CmdExecuteCommands(cb, 1, &secondary);  // the pipeline bound above is now undefined
  begin_pass(cb, pass, fb, 1);
  vk().CmdDraw(cb, 3, 1, 0, 0);
  vk().CmdEndRenderPass(cb);
  POMTEST_VK(vk().EndCommandBuffer(cb));
  pom::RenderPassPlanResult result = plan(cb);
  ASSERT_FALSE(result.supported());
  EXPECT_EQ(result.unsupported_reason, "a draw without a graphics pipeline bound");
}

}  // namespace
}  // namespace pomtest
