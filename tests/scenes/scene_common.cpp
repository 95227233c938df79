// Shared scene building blocks (see scene_common.h).
#include "scene_common.h"

#include "pos_color.vert.h"
#include "textured.vert.h"
#include "vertex_color.frag.h"

#include <cstddef>

namespace pom::scenes {

PipelineBuilder color_vertex_pipeline(GpuContext& ctx, VkPipelineLayout layout, uint32_t width, uint32_t height) {
  PipelineBuilder builder(layout, create_shader(ctx, pos_color_vert_spv), create_shader(ctx, vertex_color_frag_spv));
  builder.vertex_binding(0, sizeof(ColorVertex))
      .vertex_attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(ColorVertex, x))
      .vertex_attribute(1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(ColorVertex, r))
      .viewport(width, height);
  return builder;
}

PipelineBuilder textured_pipeline(GpuContext& ctx, VkPipelineLayout layout, VkShaderModule fragment,
                                  uint32_t width, uint32_t height) {
  PipelineBuilder builder(layout, create_shader(ctx, textured_vert_spv), fragment);
  builder.vertex_binding(0, sizeof(TexturedVertex))
      .vertex_attribute(0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(TexturedVertex, x))
      .vertex_attribute(1, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(TexturedVertex, u))
      .viewport(width, height);
  return builder;
}

RenderTarget create_render_target(GpuContext& ctx, uint32_t width, uint32_t height, VkFormat depth_format,
                                  VkFormat color_format) {
  RenderTarget target;
  target.width = width;
  target.height = height;
  target.color = create_color_target(ctx, color_format, width, height);
  RenderPassBuilder pass;
  AttachmentDesc color;
  color.format = color_format;
  pass.color(color);
  std::vector<VkImageView> views{target.color.view};
  if (depth_format != VK_FORMAT_UNDEFINED) {
    target.depth = create_depth_target(ctx, depth_format, width, height);
    AttachmentDesc depth;
    depth.format = depth_format;
    if (has_stencil(depth_format)) {
      depth.stencil_load_op = VK_ATTACHMENT_LOAD_OP_CLEAR;
      depth.stencil_store_op = VK_ATTACHMENT_STORE_OP_STORE;
    }
    depth.final_layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    pass.depth(depth);
    views.push_back(target.depth->view);
  }
  target.render_pass = pass.build(ctx);
  target.framebuffer = create_framebuffer(ctx, target.render_pass, views, width, height);
  return target;
}

void begin_render_pass(VkCommandBuffer cmd, const RenderTarget& target, const ClearValues& clear,
                       VkSubpassContents contents) {
  VkClearValue values[2]{};
  for (int i = 0; i < 4; ++i) values[0].color.float32[i] = clear.color[i];
  values[1].depthStencil = {clear.depth, clear.stencil};
  VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  info.renderPass = target.render_pass;
  info.framebuffer = target.framebuffer;
  info.renderArea = {{0, 0}, {target.width, target.height}};
  info.clearValueCount = target.depth ? 2 : 1;
  info.pClearValues = values;
  vkCmdBeginRenderPass(cmd, &info, contents);
}

SceneOutput read_target(GpuContext& ctx, const RenderTarget& target) {
  SceneOutput output;
  output.colors.push_back(read_color(ctx, target.color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL));
  if (target.depth)
    output.depth_stencil = read_depth_stencil(ctx, *target.depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  return output;
}

void set_viewport_and_scissor(VkCommandBuffer cmd, uint32_t width, uint32_t height) {
  const VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, {width, height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void add_rectangle(std::vector<ColorVertex>& vertices, float x0, float y0, float x1, float y1, float z,
                   const float rgba[4]) {
  const float corners[6][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}};
  for (const auto& corner : corners)
    vertices.push_back({corner[0], corner[1], z, rgba[0], rgba[1], rgba[2], rgba[3]});
}

float SceneRandom::next() {
  // xorshift32: tiny and identical everywhere.
  state_ ^= state_ << 13;
  state_ ^= state_ >> 17;
  state_ ^= state_ << 5;
  return float(state_ >> 8) * (1.0f / 16777216.0f);
}

}  // namespace pom::scenes
