// Scenes whose command buffer the layer must cut into segments: render passes it renders
// itself between passes that go to the driver, with state set once at the start of the
// command buffer and used after the cut (the frame structure of vkd3d's gears: a clear
// pass for colour, a clear pass for depth alone, then the draws with both loaded).
#include "scene_common.h"

#include <cmath>
#include "points.vert.h"
#include "vertex_color.frag.h"

namespace pom::scenes {
namespace {

SceneOutput render_segmented_clear_passes(GpuContext& ctx) {
  const uint32_t width = 83, height = 61;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D32_SFLOAT);

  // Pass A: colour only, cleared (no draw: the layer renders it).
  RenderPassBuilder color_clear;
  AttachmentDesc color;
  color.load_op = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color_clear.color(color);
  VkRenderPass pass_a = color_clear.build(ctx);
  VkFramebuffer framebuffer_a = create_framebuffer(ctx, pass_a, {target.color.view}, width, height);
  // Pass B: depth only, cleared (no colour attachment; the layer renders it too).
  RenderPassBuilder depth_clear;
  AttachmentDesc depth;
  depth.format = VK_FORMAT_D32_SFLOAT;
  depth.final_layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  depth_clear.depth(depth);
  VkRenderPass pass_b = depth_clear.build(ctx);
  VkFramebuffer framebuffer_b = create_framebuffer(ctx, pass_b, {target.depth->view}, width, height);
  // Pass C: both loaded, the draws.
  RenderPassBuilder draws;
  AttachmentDesc color_load = color, depth_load = depth;
  color_load.load_op = depth_load.load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
  color_load.initial_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  depth_load.initial_layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  draws.color(color_load).depth(depth_load);
  VkRenderPass pass_c = draws.build(ctx);
  VkFramebuffer framebuffer_c =
      create_framebuffer(ctx, pass_c, {target.color.view, target.depth->view}, width, height);

  std::vector<ColorVertex> vertices;
  SceneRandom random(7);
  for (int triangle = 0; triangle < 12; ++triangle) {
    const float c[4] = {random.next(), random.next(), random.next(), 1.0f};
    for (int corner = 0; corner < 3; ++corner)
      vertices.push_back({random.next() * 2 - 1, random.next() * 2 - 1, random.next(), c[0], c[1], c[2], c[3]});
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height)
                            .depth(true, true, VK_COMPARE_OP_LESS)
                            .dynamic_state(VK_DYNAMIC_STATE_VIEWPORT)
                            .dynamic_state(VK_DYNAMIC_STATE_SCISSOR)
                            .render_pass(pass_c)
                            .build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    set_viewport_and_scissor(cmd, width, height);  // before every pass, used by the last
    const VkClearValue clears[2] = {{{{0.3f, 0.1f, 0.2f, 1.0f}}}, {}};
    VkClearValue depth_clear_value{};
    depth_clear_value.depthStencil = {0.9f, 0};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderArea = {{0, 0}, {width, height}};
    begin.clearValueCount = 1;
    begin.renderPass = pass_a;
    begin.framebuffer = framebuffer_a;
    begin.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdEndRenderPass(cmd);
    begin.renderPass = pass_b;
    begin.framebuffer = framebuffer_b;
    begin.pClearValues = &depth_clear_value;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdEndRenderPass(cmd);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    begin.renderPass = pass_c;
    begin.framebuffer = framebuffer_c;
    begin.clearValueCount = 0;
    begin.pClearValues = nullptr;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdDraw(cmd, static_cast<uint32_t>(vertices.size()), 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Lines: a list of random segments (some steep, some shallow, some sub-pixel) and a
// closed strip, with colours interpolated along them; width 1 (rectangular lines).
SceneOutput render_lines(GpuContext& ctx) {
  const uint32_t width = 77, height = 59;
  RenderTarget target = create_render_target(ctx, width, height);
  std::vector<ColorVertex> list;
  SceneRandom random(31);
  for (int segment = 0; segment < 24; ++segment)
    for (int end = 0; end < 2; ++end)
      list.push_back({random.next() * 2.2f - 1.1f, random.next() * 2.2f - 1.1f, 0.5f, random.next(), random.next(),
                      random.next(), 1.0f});
  std::vector<ColorVertex> strip;
  for (int k = 0; k <= 9; ++k) {
    const float a = 6.2831853f * float(k % 9) / 9.0f;
    strip.push_back({0.6f * std::cos(a), 0.5f * std::sin(a), 0.5f, 1.0f, float(k) / 9.0f, 0.2f, 1.0f});
  }
  Buffer list_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, list);
  Buffer strip_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, strip);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline lines = color_vertex_pipeline(ctx, layout, width, height)
                         .topology(VK_PRIMITIVE_TOPOLOGY_LINE_LIST)
                         .render_pass(target.render_pass)
                         .build(ctx);
  VkPipeline line_strip = color_vertex_pipeline(ctx, layout, width, height)
                              .topology(VK_PRIMITIVE_TOPOLOGY_LINE_STRIP)
                              .render_pass(target.render_pass)
                              .build(ctx);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    const VkDeviceSize zero = 0;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, lines);
    vkCmdBindVertexBuffers(cmd, 0, 1, &list_buffer.buffer, &zero);
    vkCmdDraw(cmd, static_cast<uint32_t>(list.size()), 1, 0, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, line_strip);
    vkCmdBindVertexBuffers(cmd, 0, 1, &strip_buffer.buffer, &zero);
    vkCmdDraw(cmd, static_cast<uint32_t>(strip.size()), 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Points of sizes 1 to 7.5 pixels (fractional too) at random positions, some partly
// outside the framebuffer.
SceneOutput render_points(GpuContext& ctx) {
  const uint32_t width = 71, height = 53;
  RenderTarget target = create_render_target(ctx, width, height);
  std::vector<ColorVertex> points;
  SceneRandom random(57);
  for (int k = 0; k < 60; ++k)
    points.push_back({random.next() * 2.1f - 1.05f, random.next() * 2.1f - 1.05f, 0.5f, random.next(), random.next(),
                      random.next(), 1.0f});
  Buffer buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, points);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline =
      PipelineBuilder(layout, create_shader(ctx, points_vert_spv), create_shader(ctx, vertex_color_frag_spv))
          .vertex_binding(0, sizeof(ColorVertex))
          .vertex_attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0)
          .vertex_attribute(1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 3 * sizeof(float))
          .topology(VK_PRIMITIVE_TOPOLOGY_POINT_LIST)
          .viewport(width, height)
          .render_pass(target.render_pass)
          .build(ctx);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    const VkDeviceSize zero = 0;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindVertexBuffers(cmd, 0, 1, &buffer.buffer, &zero);
    vkCmdDraw(cmd, static_cast<uint32_t>(points.size()), 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Depth bias: a floor drawn with depth LESS_OR_EQUAL, then coplanar decals drawn again
// with constant and slope-scaled bias so that only the bias decides which wins; on
// D32_SFLOAT and D16_UNORM (the bias units differ per format). (Bias clamps are in the
// polygon_mode_depth_bias scenes.)
SceneOutput render_depth_bias(GpuContext& ctx, VkFormat depth_format) {
  const uint32_t width = 69, height = 51;
  RenderTarget target = create_render_target(ctx, width, height, depth_format);
  std::vector<ColorVertex> vertices;
  const float floor_color[4] = {0.3f, 0.3f, 0.35f, 1};
  // A sloped floor (depth varies across it) as two triangles.
  vertices.push_back({-1, -1, 0.2f, floor_color[0], floor_color[1], floor_color[2], 1});
  vertices.push_back({1, -1, 0.6f, floor_color[0], floor_color[1], floor_color[2], 1});
  vertices.push_back({1, 1, 0.8f, floor_color[0], floor_color[1], floor_color[2], 1});
  vertices.push_back({-1, -1, 0.2f, floor_color[0], floor_color[1], floor_color[2], 1});
  vertices.push_back({1, 1, 0.8f, floor_color[0], floor_color[1], floor_color[2], 1});
  vertices.push_back({-1, 1, 0.4f, floor_color[0], floor_color[1], floor_color[2], 1});
  const uint32_t floor_count = static_cast<uint32_t>(vertices.size());
  // The same floor again in another colour: without bias it loses the LESS test.
  for (uint32_t k = 0; k < floor_count; ++k) {
    ColorVertex v = vertices[k];
    v.r = 0.9f, v.g = 0.6f, v.b = 0.1f;
    vertices.push_back(v);
  }
  Buffer buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline floor = color_vertex_pipeline(ctx, layout, width, height)
                         .depth(true, true, VK_COMPARE_OP_LESS_OR_EQUAL)
                         .render_pass(target.render_pass)
                         .build(ctx);
  VkPipeline pulled = color_vertex_pipeline(ctx, layout, width, height)
                          .depth(true, false, VK_COMPARE_OP_LESS)
                          .depth_bias(-2.0f, -1.5f)
                          .render_pass(target.render_pass)
                          .build(ctx);
  VkPipeline clamped = color_vertex_pipeline(ctx, layout, width, height)
                           .depth(true, false, VK_COMPARE_OP_LESS)
                           .depth_bias(-40.0f, -3.0f)
                           .render_pass(target.render_pass)
                           .build(ctx);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &buffer.buffer, &zero);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, floor);
    vkCmdDraw(cmd, floor_count, 1, 0, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pulled);
    vkCmdDraw(cmd, 3, 1, floor_count, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, clamped);
    vkCmdDraw(cmd, 3, 1, floor_count + 3, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

}  // namespace

std::vector<Scene> segment_scenes() {
  return {
      {"segmented_clear_passes",
       "colour clear pass, depth-only clear pass, then draws loading both; state set before the first pass",
       render_segmented_clear_passes},
      {"lines", "line list and line strip, width 1, colours interpolated along the lines", render_lines},
      {"points", "point list with gl_PointSize 1 to 7.5 (fractional), some across the edges", render_points},
      {"depth_bias_d32", "constant and slope depth bias on D32_SFLOAT",
       [](GpuContext& ctx) { return render_depth_bias(ctx, VK_FORMAT_D32_SFLOAT); }},
      {"depth_bias_d16", "constant and slope depth bias on D16_UNORM",
       [](GpuContext& ctx) { return render_depth_bias(ctx, VK_FORMAT_D16_UNORM); }},
      {"depth_bias_x8_d24", "constant and slope depth bias on X8_D24_UNORM_PACK32 (zink's OpenGL depth buffer)",
       [](GpuContext& ctx) { return render_depth_bias(ctx, VK_FORMAT_X8_D24_UNORM_PACK32); }},
  };
}

}  // namespace pom::scenes
