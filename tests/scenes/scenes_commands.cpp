// Command-recording and submission scenes: push constants shared by two stages, secondary
// command buffers executed inside a render pass, a command buffer submitted twice, reset,
// re-recorded and submitted again (so capture must not keep stale commands or lose
// resubmissions), and several command buffers per submission in a fixed order.
#include "scene_common.h"

#include "push_constants.frag.h"
#include "push_constants.vert.h"

#include <algorithm>
#include <iterator>

namespace pom::scenes {

namespace {

struct VertexPush {
  float scale_offset[4];
};
struct FragmentPush {
  float color[4];
  float stripe[4];
};

// One quad drawn six times, placed by vertex-stage push constants (bytes 0-15) and coloured
// by fragment-stage push constants (bytes 16-47); the last draws update only part of the
// block, and the host copies of the values are overwritten before the submit.
SceneOutput render_push_constants(GpuContext& ctx) {
  const uint32_t width = 75, height = 53;
  RenderTarget target = create_render_target(ctx, width, height);
  const std::vector<float> quad = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, quad);

  VkPipelineLayout layout = create_pipeline_layout(
      ctx, {}, {{VK_SHADER_STAGE_VERTEX_BIT, 0, 16}, {VK_SHADER_STAGE_FRAGMENT_BIT, 16, 32}});
  VkPipeline pipeline =
      PipelineBuilder(layout, create_shader(ctx, push_constants_vert_spv), create_shader(ctx, push_constants_frag_spv))
          .vertex_binding(0, 2 * sizeof(float))
          .vertex_attribute(0, 0, VK_FORMAT_R32G32_SFLOAT, 0)
          .viewport(width, height)
          .blend(alpha_over_blend())
          .render_pass(target.render_pass)
          .build(ctx);

  // The push data lives in heap arrays that are overwritten after recording and before the
  // submit: Vulkan copies push-constant values at record time, so a capture must too.
  std::vector<VertexPush> vertex_pushes;
  std::vector<FragmentPush> fragment_pushes;
  for (int i = 0; i < 4; ++i) {
    vertex_pushes.push_back({{0.3f + 0.08f * float(i), 0.25f + 0.05f * float(i), -0.6f + 0.4f * float(i),
                              -0.55f + 0.33f * float(i)}});
    fragment_pushes.push_back({{0.25f * float(i + 1), 1.0f - 0.2f * float(i), 0.5f, 0.6f + 0.1f * float(i)},
                               {1.5f + float(i), 0.3f, 0, 0}});
  }
  std::vector<float> new_color = {0.9f, 0.1f, 0.9f, 0.5f};
  std::vector<float> new_offset = {-0.7f, 0.65f};

  VkCommandBuffer cmd = allocate_command_buffer(ctx);
  begin_command_buffer(cmd);
  begin_render_pass(cmd, target);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
  for (size_t i = 0; i < vertex_pushes.size(); ++i) {
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(VertexPush), &vertex_pushes[i]);
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_FRAGMENT_BIT, 16, sizeof(FragmentPush), &fragment_pushes[i]);
    vkCmdDraw(cmd, 6, 1, 0, 0);
  }
  // Only the colour changes (bytes 16-31); transform and stripe stay from the last draw.
  vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_FRAGMENT_BIT, 16, 4 * sizeof(float), new_color.data());
  vkCmdDraw(cmd, 3, 1, 0, 0);
  // Only the offset moves (bytes 8-15).
  vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT, 8, 2 * sizeof(float), new_offset.data());
  vkCmdDraw(cmd, 6, 1, 0, 0);
  vkCmdEndRenderPass(cmd);
  end_command_buffer(cmd);

  for (VertexPush& push : vertex_pushes) std::fill(std::begin(push.scale_offset), std::end(push.scale_offset), 9.0f);
  for (FragmentPush& push : fragment_pushes) std::fill(std::begin(push.color), std::end(push.color), 0.0f);
  std::fill(new_color.begin(), new_color.end(), 0.0f);
  std::fill(new_offset.begin(), new_offset.end(), 9.0f);
  submit_and_wait(ctx, cmd);
  return read_target(ctx, target);
}

// A render pass begun with VK_SUBPASS_CONTENTS_SECONDARY_COMMAND_BUFFERS whose draws come from
// three secondary command buffers (each binds its own pipeline and buffers), executed as a
// batch of two and then one.
SceneOutput render_secondary_command_buffers(GpuContext& ctx) {
  const uint32_t width = 97, height = 67;
  RenderTarget target = create_render_target(ctx, width, height);

  std::vector<ColorVertex> vertices;
  SceneRandom random(4242);
  for (int triangle = 0; triangle < 9; ++triangle) {
    const float color[4] = {random.next(), random.next(), random.next(), 0.4f + 0.6f * random.next()};
    for (int corner = 0; corner < 3; ++corner)
      vertices.push_back({random.next() * 2.2f - 1.1f, random.next() * 2.2f - 1.1f, 0.5f, color[0], color[1],
                          color[2], color[3]});
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline opaque = color_vertex_pipeline(ctx, layout, width, height).render_pass(target.render_pass).build(ctx);
  VkPipeline blended =
      color_vertex_pipeline(ctx, layout, width, height).blend(alpha_over_blend()).render_pass(target.render_pass).build(ctx);

  VkCommandBuffer secondaries[3];
  for (uint32_t i = 0; i < 3; ++i) {
    secondaries[i] = allocate_command_buffer(ctx, VK_COMMAND_BUFFER_LEVEL_SECONDARY);
    VkCommandBufferInheritanceInfo inheritance{VK_STRUCTURE_TYPE_COMMAND_BUFFER_INHERITANCE_INFO};
    inheritance.renderPass = target.render_pass;
    inheritance.subpass = 0;
    inheritance.framebuffer = target.framebuffer;
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_RENDER_PASS_CONTINUE_BIT | VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    begin.pInheritanceInfo = &inheritance;
    POM_CHECK_VK(vkBeginCommandBuffer(secondaries[i], &begin));
    vkCmdBindPipeline(secondaries[i], VK_PIPELINE_BIND_POINT_GRAPHICS, i == 1 ? blended : opaque);
    const VkDeviceSize offset = 9 * sizeof(ColorVertex) * i;
    vkCmdBindVertexBuffers(secondaries[i], 0, 1, &vertex_buffer.buffer, &offset);
    vkCmdDraw(secondaries[i], 9, 1, 0, 0);
    end_command_buffer(secondaries[i]);
  }

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target, {}, VK_SUBPASS_CONTENTS_SECONDARY_COMMAND_BUFFERS);
    vkCmdExecuteCommands(cmd, 2, secondaries);
    vkCmdExecuteCommands(cmd, 1, &secondaries[2]);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// A render pass that loads the image, so every execution accumulates (additive blending):
// buffer recorded once and submitted twice, then vkResetCommandBuffer and re-recorded with a
// different triangle and submitted once, then implicitly reset by vkBeginCommandBuffer and
// submitted twice more, with the vertex buffer's contents changed between those two.
SceneOutput render_rerecorded_command_buffer(GpuContext& ctx) {
  const uint32_t width = 69, height = 47;
  Image color = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height);
  AttachmentDesc load_desc;
  load_desc.load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
  load_desc.initial_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkRenderPass render_pass = RenderPassBuilder().color(load_desc).build(ctx);
  VkFramebuffer framebuffer = create_framebuffer(ctx, render_pass, {color.view}, width, height);

  const std::vector<ColorVertex> vertices = {
      {-0.9f, -0.8f, 0.5f, 0.2f, 0.1f, 0.05f, 0.1f}, {0.7f, -0.6f, 0.5f, 0.1f, 0.05f, 0.2f, 0.1f},
      {-0.2f, 0.9f, 0.5f, 0.05f, 0.2f, 0.1f, 0.1f},  {0.9f, 0.9f, 0.5f, 0.0f, 0.15f, 0.2f, 0.1f},
      {-0.6f, 0.4f, 0.5f, 0.25f, 0.1f, 0.0f, 0.1f},  {0.5f, -0.95f, 0.5f, 0.1f, 0.1f, 0.1f, 0.1f},
      {-1.0f, -0.1f, 0.5f, 0.0f, 0.0f, 0.3f, 0.2f},  {1.0f, -0.3f, 0.5f, 0.3f, 0.0f, 0.0f, 0.2f},
      {0.1f, 0.7f, 0.5f, 0.0f, 0.3f, 0.0f, 0.2f},
  };
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineColorBlendAttachmentState additive = alpha_over_blend();
  additive.srcColorBlendFactor = additive.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
  additive.srcAlphaBlendFactor = additive.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline =
      color_vertex_pipeline(ctx, layout, width, height).blend(additive).render_pass(render_pass).build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    transition_image(cmd, color,
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT});
    const VkClearColorValue clear{{0.05f, 0.05f, 0.1f, 1.0f}};
    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, color.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1, &range);
    transition_image(cmd, color,
                     {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT});
  });

  VkCommandBuffer cmd = allocate_command_buffer(ctx);
  auto record = [&](uint32_t first_vertex) {
    begin_command_buffer(cmd, 0);  // reusable: no ONE_TIME_SUBMIT
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = render_pass;
    begin.framebuffer = framebuffer;
    begin.renderArea = {{0, 0}, {width, height}};
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdDraw(cmd, 3, 1, first_vertex, 0);
    vkCmdEndRenderPass(cmd);
    end_command_buffer(cmd);
  };
  record(0);
  submit_and_wait(ctx, cmd);
  submit_and_wait(ctx, cmd);
  POM_CHECK_VK(vkResetCommandBuffer(cmd, 0));
  record(3);
  submit_and_wait(ctx, cmd);
  record(6);  // vkBeginCommandBuffer resets implicitly (pool has RESET_COMMAND_BUFFER_BIT)
  submit_and_wait(ctx, cmd);
  // Vertex data is read when the GPU executes, not when commands are recorded: mirror the last
  // triangle in the (coherent, host-visible) vertex buffer before submitting the same commands
  // again.
  ColorVertex* mapped = static_cast<ColorVertex*>(vertex_buffer.mapped);
  for (int i = 6; i < 9; ++i) mapped[i].x = -mapped[i].x * 0.8f;
  submit_and_wait(ctx, cmd);

  SceneOutput output;
  output.colors.push_back(read_color(ctx, color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL));
  return output;
}

// Several command buffers per submission, in a fixed order that matters (each blends over
// the last): one vkQueueSubmit with two VkSubmitInfos (two buffers, then one that waits on a
// semaphore the first signals), then one vkQueueSubmit2 with two buffers.
SceneOutput render_submit_batches(GpuContext& ctx) {
  const uint32_t width = 77, height = 55;
  Image color = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height);
  AttachmentDesc load_desc;
  load_desc.load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
  load_desc.initial_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkRenderPass render_pass = RenderPassBuilder().color(load_desc).build(ctx);
  VkFramebuffer framebuffer = create_framebuffer(ctx, render_pass, {color.view}, width, height);

  std::vector<ColorVertex> vertices;
  SceneRandom random(1999);
  for (int i = 0; i < 4; ++i) {  // overlapping rectangles, one per command buffer
    const float rgba[4] = {random.next(), random.next(), random.next(), 0.6f};
    add_rectangle(vertices, -0.9f + 0.3f * float(i), -0.85f + 0.25f * float(i), -0.1f + 0.3f * float(i),
                  0.15f + 0.25f * float(i), 0.5f, rgba);
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline =
      color_vertex_pipeline(ctx, layout, width, height).blend(alpha_over_blend()).render_pass(render_pass).build(ctx);

  VkCommandBuffer clear_cmd = allocate_command_buffer(ctx);
  begin_command_buffer(clear_cmd);
  transition_image(clear_cmd, color,
                   {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0,
                    VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT});
  const VkClearColorValue clear{{0.2f, 0.25f, 0.3f, 1.0f}};
  const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdClearColorImage(clear_cmd, color.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1, &range);
  transition_image(clear_cmd, color,
                   {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                    VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT});
  end_command_buffer(clear_cmd);

  VkCommandBuffer draws[4];
  for (uint32_t i = 0; i < 4; ++i) {
    draws[i] = allocate_command_buffer(ctx);
    begin_command_buffer(draws[i]);
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = render_pass;
    begin.framebuffer = framebuffer;
    begin.renderArea = {{0, 0}, {width, height}};
    vkCmdBeginRenderPass(draws[i], &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(draws[i], VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(draws[i], 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdDraw(draws[i], 6, 1, 6 * i, 0);
    vkCmdEndRenderPass(draws[i]);
    end_command_buffer(draws[i]);
  }

  VkDevice device = ctx.device();
  VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore first_done = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateSemaphore(device, &semaphore_info, nullptr, &first_done));
  ctx.defer_destroy([device, first_done] { vkDestroySemaphore(device, first_done, nullptr); });
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateFence(device, &fence_info, nullptr, &fence));
  ctx.defer_destroy([device, fence] { vkDestroyFence(device, fence, nullptr); });

  const VkCommandBuffer first_batch[2] = {clear_cmd, draws[0]};
  const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSubmitInfo submits[2]{};
  submits[0].sType = submits[1].sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submits[0].commandBufferCount = 2;
  submits[0].pCommandBuffers = first_batch;
  submits[0].signalSemaphoreCount = 1;
  submits[0].pSignalSemaphores = &first_done;
  submits[1].waitSemaphoreCount = 1;
  submits[1].pWaitSemaphores = &first_done;
  submits[1].pWaitDstStageMask = &wait_stage;
  submits[1].commandBufferCount = 1;
  submits[1].pCommandBuffers = &draws[1];
  POM_CHECK_VK(vkQueueSubmit(ctx.queue(), 2, submits, fence));
  POM_CHECK_VK(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));
  POM_CHECK_VK(vkResetFences(device, 1, &fence));

  VkCommandBufferSubmitInfo second_batch[2]{};
  for (int i = 0; i < 2; ++i) {
    second_batch[i].sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO;
    second_batch[i].commandBuffer = draws[2 + i];
  }
  VkSubmitInfo2 submit2{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit2.commandBufferInfoCount = 2;
  submit2.pCommandBufferInfos = second_batch;
  POM_CHECK_VK(vkQueueSubmit2(ctx.queue(), 1, &submit2, fence));
  POM_CHECK_VK(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));

  SceneOutput output;
  output.colors.push_back(read_color(ctx, color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL));
  return output;
}

}  // namespace

std::vector<Scene> command_scenes() {
  return {
      {"push_constants", "vertex + fragment push-constant ranges, partial updates between draws", render_push_constants},
      {"secondary_command_buffers", "VK_SUBPASS_CONTENTS_SECONDARY_COMMAND_BUFFERS, vkCmdExecuteCommands of 2 and 1",
       render_secondary_command_buffers},
      {"rerecorded_command_buffer", "submit twice, vkResetCommandBuffer, re-record, implicit reset, LOAD_OP_LOAD",
       render_rerecorded_command_buffer},
      {"submit_batches", "vkQueueSubmit with two VkSubmitInfos and a semaphore, vkQueueSubmit2, order across buffers",
       render_submit_batches},
  };
}

}  // namespace pom::scenes
