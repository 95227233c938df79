// Shared scene building blocks (see scene_common.h).
#include "scene_common.h"

#include "homogeneous_color.vert.h"
#include "pos_color.vert.h"
#include "textured.vert.h"
#include "vertex_color.frag.h"

#include <cstddef>

namespace pom::scenes {

PipelineBuilder color_vertex_pipeline(GpuContext& ctx, VkPipelineLayout layout, uint32_t width, uint32_t height,
                                      VkShaderModule fragment, VkShaderModule vertex) {
  if (fragment == VK_NULL_HANDLE) fragment = create_shader(ctx, vertex_color_frag_spv);
  if (vertex == VK_NULL_HANDLE) vertex = create_shader(ctx, pos_color_vert_spv);
  PipelineBuilder builder(layout, vertex, fragment);
  builder.vertex_binding(0, sizeof(ColorVertex))
      .vertex_attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(ColorVertex, x))
      .vertex_attribute(1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(ColorVertex, r))
      .viewport(width, height);
  return builder;
}

PipelineBuilder homogeneous_pipeline(GpuContext& ctx, VkPipelineLayout layout, uint32_t width, uint32_t height) {
  PipelineBuilder builder(layout, create_shader(ctx, homogeneous_color_vert_spv),
                          create_shader(ctx, vertex_color_frag_spv));
  builder.vertex_binding(0, sizeof(HomogeneousVertex))
      .vertex_attribute(0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(HomogeneousVertex, x))
      .vertex_attribute(1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(HomogeneousVertex, r))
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

MultiRenderTarget create_multi_render_target(GpuContext& ctx, uint32_t width, uint32_t height,
                                             const std::vector<VkFormat>& color_formats, VkFormat depth_format) {
  MultiRenderTarget target;
  target.width = width;
  target.height = height;
  RenderPassBuilder pass;
  std::vector<VkImageView> views;
  for (VkFormat format : color_formats) {
    target.colors.push_back(create_color_target(ctx, format, width, height));
    views.push_back(target.colors.back().view);
    AttachmentDesc color;
    color.format = format;
    pass.color(color);
  }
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

RenderTarget create_render_target(GpuContext& ctx, uint32_t width, uint32_t height, VkFormat depth_format,
                                  VkFormat color_format) {
  MultiRenderTarget multi = create_multi_render_target(ctx, width, height, {color_format}, depth_format);
  RenderTarget target;
  target.width = width;
  target.height = height;
  target.color = multi.colors[0];
  target.depth = multi.depth;
  target.render_pass = multi.render_pass;
  target.framebuffer = multi.framebuffer;
  return target;
}

void begin_render_pass(VkCommandBuffer cmd, const MultiRenderTarget& target, const std::vector<VkClearValue>& clears) {
  VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  info.renderPass = target.render_pass;
  info.framebuffer = target.framebuffer;
  info.renderArea = {{0, 0}, {target.width, target.height}};
  info.clearValueCount = static_cast<uint32_t>(clears.size());
  info.pClearValues = clears.data();
  vkCmdBeginRenderPass(cmd, &info, VK_SUBPASS_CONTENTS_INLINE);
}

SceneOutput read_target(GpuContext& ctx, const MultiRenderTarget& target) {
  SceneOutput output;
  for (size_t i = 0; i < target.colors.size(); ++i)
    output.colors.push_back(
        read_color(ctx, target.colors[i], VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, "target" + std::to_string(i)));
  if (target.depth)
    output.depth_stencil = read_depth_stencil(ctx, *target.depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  return output;
}

VkClearValue clear_color(float r, float g, float b, float a) {
  VkClearValue value{};
  value.color = {{r, g, b, a}};
  return value;
}

VkClearValue clear_depth_stencil(float depth, uint32_t stencil) {
  VkClearValue value{};
  value.depthStencil = {depth, stencil};
  return value;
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

VkPipelineColorBlendAttachmentState blend_state(VkBlendFactor src_color, VkBlendFactor dst_color, VkBlendOp color_op,
                                                VkBlendFactor src_alpha, VkBlendFactor dst_alpha, VkBlendOp alpha_op) {
  VkPipelineColorBlendAttachmentState state = opaque_blend();
  state.blendEnable = VK_TRUE;
  state.srcColorBlendFactor = src_color;
  state.dstColorBlendFactor = dst_color;
  state.colorBlendOp = color_op;
  state.srcAlphaBlendFactor = src_alpha;
  state.dstAlphaBlendFactor = dst_alpha;
  state.alphaBlendOp = alpha_op;
  return state;
}

VkPhysicalDeviceFeatures device_features(GpuContext& ctx) {
  VkPhysicalDeviceFeatures features{};
  vkGetPhysicalDeviceFeatures(ctx.physical_device(), &features);
  return features;
}

void require_feature(VkBool32 supported, const char* feature) {
  POM_CHECK(supported, std::string("the scene needs the ") + feature + " feature");
}

void attachment_writes_before_loads(VkCommandBuffer cmd) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
                          VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  const VkPipelineStageFlags stages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                      VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                      VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  vkCmdPipelineBarrier(cmd, stages, stages, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

void set_viewport_and_scissor(VkCommandBuffer cmd, uint32_t width, uint32_t height) {
  const VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, {width, height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void set_scissor(VkCommandBuffer cmd, int32_t x, int32_t y, uint32_t width, uint32_t height) {
  const VkRect2D scissor{{x, y}, {width, height}};
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void bind_vertex_buffer(VkCommandBuffer cmd, const Buffer& buffer) {
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &buffer.buffer, &zero);
}

VkRect2D grid_cell(uint32_t index, uint32_t columns, uint32_t rows, uint32_t width, uint32_t height) {
  const uint32_t column = index % columns, row = index / columns;
  const uint32_t x0 = width * column / columns, x1 = width * (column + 1) / columns;
  const uint32_t y0 = height * row / rows, y1 = height * (row + 1) / rows;
  return {{int32_t(x0), int32_t(y0)}, {x1 - x0, y1 - y0}};
}

ClipRect clip_rect_of(const VkRect2D& cell, uint32_t width, uint32_t height, float inset) {
  auto to_clip = [](float pixel, uint32_t size) { return 2.0f * pixel / float(size) - 1.0f; };
  return {to_clip(float(cell.offset.x) + inset, width), to_clip(float(cell.offset.y) + inset, height),
          to_clip(float(cell.offset.x + int32_t(cell.extent.width)) - inset, width),
          to_clip(float(cell.offset.y + int32_t(cell.extent.height)) - inset, height)};
}

void add_triangle(std::vector<ColorVertex>& vertices, const float corners[3][3], const float rgba[4]) {
  for (int corner = 0; corner < 3; ++corner)
    vertices.push_back({corners[corner][0], corners[corner][1], corners[corner][2], rgba[0], rgba[1], rgba[2], rgba[3]});
}

std::vector<ColorVertex> random_triangles(uint32_t seed, int count, float z_min, float z_range, float alpha) {
  std::vector<ColorVertex> vertices;
  SceneRandom random(seed);
  for (int triangle = 0; triangle < count; ++triangle) {
    const float color[4] = {random.next(), random.next(), random.next(), alpha};
    for (int corner = 0; corner < 3; ++corner)
      vertices.push_back({random.next() * 2.4f - 1.2f, random.next() * 2.4f - 1.2f, z_min + z_range * random.next(),
                          color[0], color[1], color[2], color[3]});
  }
  return vertices;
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
