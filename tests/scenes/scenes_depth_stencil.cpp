// Depth and stencil scenes: depth testing with interpenetrating and z-clipped triangles,
// stencil marking/counting/testing on D24_UNORM_S8_UINT, and vkCmdClearAttachments on colour
// and depth in the middle of a render pass. All return their depth/stencil image too.
#include "scene_common.h"

namespace pom::scenes {

namespace {

// Interpenetrating triangles (depth varies across each), random triangles, a triangle that
// crosses the near and far planes (clipped in z), then a rectangle with test GREATER and no
// depth write that only shows behind what is already there.
SceneOutput render_depth_test(GpuContext& ctx) {
  const uint32_t width = 101, height = 77;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D32_SFLOAT);

  std::vector<ColorVertex> vertices = {
      {-0.9f, -0.6f, 0.1f, 1, 0.2f, 0.2f, 1}, {0.9f, -0.3f, 0.9f, 1, 0.6f, 0.2f, 1}, {-0.5f, 0.8f, 0.5f, 1, 0.2f, 0.6f, 1},
      {-0.8f, -0.2f, 0.9f, 0.2f, 1, 0.3f, 1}, {0.85f, -0.75f, 0.1f, 0.2f, 0.6f, 1, 1}, {0.6f, 0.9f, 0.4f, 0.5f, 1, 1, 1},
      {-0.95f, 0.9f, -0.4f, 1, 1, 0.2f, 1},   {0.2f, -0.95f, 1.4f, 0.3f, 0.3f, 0.3f, 1}, {0.95f, 0.6f, 0.45f, 1, 1, 1, 1},
  };
  SceneRandom random(99);
  for (int triangle = 0; triangle < 8; ++triangle) {
    const float color[4] = {random.next(), random.next(), random.next(), 1.0f};
    for (int corner = 0; corner < 3; ++corner)
      vertices.push_back({random.next() * 2.0f - 1.0f, random.next() * 2.0f - 1.0f, random.next(), color[0], color[1],
                          color[2], color[3]});
  }
  const uint32_t depth_tested_count = static_cast<uint32_t>(vertices.size());
  const float behind_color[4] = {0.1f, 0.9f, 0.9f, 1.0f};
  add_rectangle(vertices, -0.7f, -0.7f, 0.7f, 0.6f, 0.3f, behind_color);
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline less_write = color_vertex_pipeline(ctx, layout, width, height)
                              .depth(true, true, VK_COMPARE_OP_LESS)
                              .render_pass(target.render_pass)
                              .build(ctx);
  VkPipeline greater_no_write = color_vertex_pipeline(ctx, layout, width, height)
                                    .depth(true, false, VK_COMPARE_OP_GREATER)
                                    .render_pass(target.render_pass)
                                    .build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    ClearValues clear;
    clear.depth = 0.95f;
    begin_render_pass(cmd, target, clear);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, less_write);
    vkCmdDraw(cmd, depth_tested_count, 1, 0, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, greater_no_write);
    vkCmdDraw(cmd, 6, 1, depth_tested_count, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

VkStencilOpState stencil_op(VkCompareOp compare, VkStencilOp pass, uint32_t write_mask) {
  VkStencilOpState state{};
  state.failOp = VK_STENCIL_OP_KEEP;
  state.passOp = pass;
  state.depthFailOp = VK_STENCIL_OP_KEEP;
  state.compareOp = compare;
  state.compareMask = 0xFF;
  state.writeMask = write_mask;
  return state;
}

// Marks two shapes with stencil REPLACE (references 1 and 2, colour writes off), adds one with
// INCREMENT_AND_CLAMP, then shows each stencil value with EQUAL tests in its own colour, and
// finally draws a NOT_EQUAL-0 rectangle that inverts the low stencil bits it covers. Depth is
// tested and written throughout; the reference is dynamic state.
SceneOutput render_stencil(GpuContext& ctx) {
  const uint32_t width = 79, height = 59;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D24_UNORM_S8_UINT);

  std::vector<ColorVertex> vertices = {
      {-0.9f, -0.9f, 0.5f, 1, 1, 1, 1}, {0.6f, -0.7f, 0.5f, 1, 1, 1, 1}, {-0.3f, 0.8f, 0.5f, 1, 1, 1, 1},   // mark 1
      {0.95f, 0.9f, 0.5f, 1, 1, 1, 1},  {-0.2f, 0.7f, 0.5f, 1, 1, 1, 1}, {0.4f, -0.85f, 0.5f, 1, 1, 1, 1},  // mark 2
  };
  const float white[4] = {1, 1, 1, 1};
  add_rectangle(vertices, -0.55f, -0.35f, 0.45f, 0.3f, 0.5f, white);  // increment, vertices 6-11
  const float shown_colors[4][4] = {{0.2f, 0.2f, 0.3f, 1}, {0.9f, 0.2f, 0.2f, 1}, {0.2f, 0.9f, 0.3f, 1}, {0.3f, 0.4f, 1, 1}};
  // Vertices 12-17: the NOT_EQUAL rectangle (left part, nearest); 18-35: full-screen
  // rectangles for stencil values 1-3, each nearer than the marks (depth 0.5) and the last.
  add_rectangle(vertices, -1.0f, -0.2f, 0.1f, 1.0f, 0.3f, shown_colors[0]);
  for (int value = 1; value < 4; ++value)
    add_rectangle(vertices, -1.0f, -1.0f, 1.0f, 1.0f, 0.5f - 0.05f * float(value), shown_colors[value]);
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineColorBlendAttachmentState no_color = opaque_blend();
  no_color.colorWriteMask = 0;
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  auto stencil_pipeline = [&](const VkStencilOpState& op, const VkPipelineColorBlendAttachmentState& blend) {
    return color_vertex_pipeline(ctx, layout, width, height)
        .stencil(op, op)
        .depth(true, true, VK_COMPARE_OP_LESS_OR_EQUAL)
        .blend(blend)
        .dynamic_state(VK_DYNAMIC_STATE_STENCIL_REFERENCE)
        .render_pass(target.render_pass)
        .build(ctx);
  };
  VkPipeline mark = stencil_pipeline(stencil_op(VK_COMPARE_OP_ALWAYS, VK_STENCIL_OP_REPLACE, 0xFF), no_color);
  VkPipeline count = stencil_pipeline(stencil_op(VK_COMPARE_OP_ALWAYS, VK_STENCIL_OP_INCREMENT_AND_CLAMP, 0xFF), no_color);
  VkPipeline show_equal = stencil_pipeline(stencil_op(VK_COMPARE_OP_EQUAL, VK_STENCIL_OP_KEEP, 0), opaque_blend());
  // With reference 0 this draws only where something was marked, and inverts the low four
  // stencil bits there (write mask 0x0F).
  VkPipeline show_not_equal =
      stencil_pipeline(stencil_op(VK_COMPARE_OP_NOT_EQUAL, VK_STENCIL_OP_INVERT, 0x0F), opaque_blend());

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    ClearValues clear;
    clear.stencil = 0;
    begin_render_pass(cmd, target, clear);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mark);
    vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, 1);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, 2);
    vkCmdDraw(cmd, 3, 1, 3, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, count);
    vkCmdDraw(cmd, 6, 1, 6, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, show_equal);
    for (uint32_t value = 0; value < 3; ++value) {
      vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, value + 1);
      vkCmdDraw(cmd, 6, 1, 12 + 6 * (value + 1), 0);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, show_not_equal);
    vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, 0);
    vkCmdDraw(cmd, 6, 1, 12, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Draws triangles with depth, clears two colour rectangles and one depth rectangle with
// vkCmdClearAttachments, clears colour+depth together in a third, then draws a full-screen
// rectangle with depth LESS that appears only where depth was cleared back to 1.
SceneOutput render_clear_attachments(GpuContext& ctx) {
  const uint32_t width = 87, height = 63;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D32_SFLOAT);

  std::vector<ColorVertex> vertices;
  SceneRandom random(5);
  for (int triangle = 0; triangle < 6; ++triangle) {
    const float color[4] = {random.next(), random.next(), random.next(), 1.0f};
    for (int corner = 0; corner < 3; ++corner)
      vertices.push_back({random.next() * 2.4f - 1.2f, random.next() * 2.4f - 1.2f, 0.2f + 0.3f * random.next(),
                          color[0], color[1], color[2], color[3]});
  }
  const float overlay[4] = {0.95f, 0.95f, 0.4f, 1.0f};
  add_rectangle(vertices, -0.1f, -1.0f, 1.0f, 1.0f, 0.6f, overlay);  // right part only
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height)
                            .depth(true, true, VK_COMPARE_OP_LESS)
                            .render_pass(target.render_pass)
                            .build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdDraw(cmd, 18, 1, 0, 0);

    VkClearAttachment color_clear{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
    color_clear.clearValue.color = {{0.3f, 0.1f, 0.6f, 1.0f}};
    const VkClearRect color_rects[2] = {{{{5, 7}, {20, 15}}, 0, 1}, {{{40, 30}, {31, 22}}, 0, 1}};
    vkCmdClearAttachments(cmd, 1, &color_clear, 2, color_rects);

    VkClearAttachment depth_clear{VK_IMAGE_ASPECT_DEPTH_BIT, 0, {}};
    depth_clear.clearValue.depthStencil = {1.0f, 0};
    const VkClearRect depth_rect{{{30, 3}, {41, 40}}, 0, 1};
    vkCmdClearAttachments(cmd, 1, &depth_clear, 1, &depth_rect);

    VkClearAttachment both[2] = {color_clear, depth_clear};
    both[0].clearValue.color = {{0.0f, 0.5f, 0.25f, 1.0f}};
    both[1].clearValue.depthStencil = {0.4f, 0};
    const VkClearRect both_rect{{{61, 45}, {19, 13}}, 0, 1};
    vkCmdClearAttachments(cmd, 2, both, 1, &both_rect);

    vkCmdDraw(cmd, 6, 1, 18, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

}  // namespace

std::vector<Scene> depth_stencil_scenes() {
  return {
      {"depth_test", "D32_SFLOAT depth LESS with writes, GREATER without writes, near/far clipping", render_depth_test},
      {"stencil", "D24_UNORM_S8_UINT: REPLACE, INCREMENT_AND_CLAMP, INVERT with write mask, EQUAL/NOT_EQUAL, "
                  "dynamic reference, colour write mask 0",
       render_stencil},
      {"clear_attachments", "vkCmdClearAttachments on colour, depth, and both, inside a render pass",
       render_clear_attachments},
  };
}

}  // namespace pom::scenes
