// Blending scenes: alpha "over", additive, constant-colour and MAX blending on a gradient
// background, and multiple render targets (two formats, independent blend and write masks).
#include "scene_common.h"

#include "mrt.frag.h"
#include "pos_color.vert.h"

namespace pom::scenes {

namespace {

// A full-screen gradient (clear alpha 0.5 underneath, so destination alpha matters), then
// translucent triangles with SRC_ALPHA / ONE_MINUS_SRC_ALPHA, additive ONE / ONE, a rectangle
// blended with the blend constants, and one triangle with VK_BLEND_OP_MAX.
SceneOutput render_alpha_blending(GpuContext& ctx) {
  const uint32_t width = 83, height = 61;
  RenderTarget target = create_render_target(ctx, width, height);

  std::vector<ColorVertex> vertices = {
      {-1, -1, 0.5f, 0.1f, 0.2f, 0.8f, 0.6f}, {1, -1, 0.5f, 0.9f, 0.2f, 0.1f, 0.9f}, {1, 1, 0.5f, 0.3f, 0.9f, 0.3f, 0.3f},
      {-1, -1, 0.5f, 0.1f, 0.2f, 0.8f, 0.6f}, {1, 1, 0.5f, 0.3f, 0.9f, 0.3f, 0.3f},  {-1, 1, 0.5f, 0.8f, 0.8f, 0.8f, 1.0f},
  };
  SceneRandom random(2024);
  for (int triangle = 0; triangle < 7; ++triangle)  // 5 "over", then 2 additive
    for (int corner = 0; corner < 3; ++corner)
      vertices.push_back({random.next() * 2.2f - 1.1f, random.next() * 2.2f - 1.1f, 0.5f, random.next(), random.next(),
                          random.next(), 0.15f + 0.7f * random.next()});
  const float constant_rect[4] = {0.9f, 0.1f, 0.6f, 0.7f};
  add_rectangle(vertices, -0.6f, -0.3f, 0.5f, 0.45f, 0.5f, constant_rect);
  vertices.push_back({-0.9f, 0.9f, 0.5f, 0.2f, 0.95f, 0.1f, 0.2f});
  vertices.push_back({0.2f, -0.9f, 0.5f, 0.7f, 0.1f, 0.95f, 0.9f});
  vertices.push_back({0.9f, 0.8f, 0.5f, 0.4f, 0.4f, 0.4f, 0.4f});
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineColorBlendAttachmentState additive = alpha_over_blend();
  additive.srcColorBlendFactor = additive.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
  additive.srcAlphaBlendFactor = additive.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
  VkPipelineColorBlendAttachmentState constant = alpha_over_blend();
  constant.srcColorBlendFactor = VK_BLEND_FACTOR_CONSTANT_COLOR;
  constant.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_COLOR;
  constant.srcAlphaBlendFactor = VK_BLEND_FACTOR_CONSTANT_ALPHA;
  constant.dstAlphaBlendFactor = VK_BLEND_FACTOR_DST_ALPHA;
  VkPipelineColorBlendAttachmentState maximum = alpha_over_blend();
  maximum.colorBlendOp = maximum.alphaBlendOp = VK_BLEND_OP_MAX;

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  auto blended = [&](const VkPipelineColorBlendAttachmentState& blend) {
    return color_vertex_pipeline(ctx, layout, width, height)
        .blend(blend)
        .blend_constants(0.25f, 0.5f, 0.75f, 0.4f)
        .render_pass(target.render_pass)
        .build(ctx);
  };
  VkPipeline background = blended(opaque_blend());
  VkPipeline over = blended(alpha_over_blend());
  VkPipeline add = blended(additive);
  VkPipeline with_constants = blended(constant);
  VkPipeline max_op = blended(maximum);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    ClearValues clear;
    clear.color[3] = 0.5f;
    begin_render_pass(cmd, target, clear);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, background);
    vkCmdDraw(cmd, 3, 1, 0, 0);  // only half the screen: the rest keeps the clear's alpha
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, over);
    vkCmdDraw(cmd, 15, 1, 6, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, add);
    vkCmdDraw(cmd, 6, 1, 21, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, with_constants);
    vkCmdDraw(cmd, 6, 1, 27, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, max_op);
    vkCmdDraw(cmd, 3, 1, 33, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Two colour attachments, R8G8B8A8_UNORM and B8G8R8A8_UNORM, written by one fragment shader:
// the first opaque with blue masked off, the second alpha-blended (independent blend).
SceneOutput render_multiple_render_targets(GpuContext& ctx) {
  const uint32_t width = 73, height = 51;
  Image first = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height);
  Image second = create_color_target(ctx, VK_FORMAT_B8G8R8A8_UNORM, width, height);
  AttachmentDesc first_desc;
  AttachmentDesc second_desc;
  second_desc.format = VK_FORMAT_B8G8R8A8_UNORM;
  VkRenderPass render_pass = RenderPassBuilder().color(first_desc).color(second_desc).build(ctx);
  VkFramebuffer framebuffer = create_framebuffer(ctx, render_pass, {first.view, second.view}, width, height);

  std::vector<ColorVertex> vertices;
  SceneRandom random(31337);
  for (int triangle = 0; triangle < 8; ++triangle) {
    const float color[4] = {random.next(), random.next(), random.next(), 0.3f + 0.6f * random.next()};
    for (int corner = 0; corner < 3; ++corner)
      vertices.push_back({random.next() * 2.4f - 1.2f, random.next() * 2.4f - 1.2f, 0.5f, color[0], color[1], color[2],
                          color[3]});
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineColorBlendAttachmentState first_blend = opaque_blend();
  first_blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  PipelineBuilder mrt_builder(layout, create_shader(ctx, pos_color_vert_spv), create_shader(ctx, mrt_frag_spv));
  VkPipeline mrt = mrt_builder.vertex_binding(0, sizeof(ColorVertex))
                       .vertex_attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(ColorVertex, x))
                       .vertex_attribute(1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(ColorVertex, r))
                       .viewport(width, height)
                       .blend(first_blend)
                       .blend(alpha_over_blend())
                       .render_pass(render_pass)
                       .build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    VkClearValue clears[2]{};
    clears[0].color = {{0.2f, 0.3f, 0.4f, 1.0f}};
    clears[1].color = {{0.6f, 0.5f, 0.1f, 0.5f}};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = render_pass;
    begin.framebuffer = framebuffer;
    begin.renderArea = {{0, 0}, {width, height}};
    begin.clearValueCount = 2;
    begin.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mrt);
    vkCmdDraw(cmd, static_cast<uint32_t>(vertices.size()), 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  SceneOutput output;
  output.colors.push_back(read_color(ctx, first, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, "target0_rgba"));
  output.colors.push_back(read_color(ctx, second, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, "target1_bgra"));
  return output;
}

}  // namespace

std::vector<Scene> blending_scenes() {
  return {
      {"alpha_blending", "SRC_ALPHA/ONE_MINUS_SRC_ALPHA, additive, constant-colour factors, DST_ALPHA, BLEND_OP_MAX",
       render_alpha_blending},
      {"multiple_render_targets", "two colour attachments (RGBA8 + BGRA8), independent blend, colour write mask",
       render_multiple_render_targets},
  };
}

}  // namespace pom::scenes
