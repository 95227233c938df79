// Depth and stencil operation scenes, one state per grid cell: every depth compare op on
// D16_UNORM (equal depths included), every stencil op in the fail, depth-fail and pass
// positions with every stencil compare op and front and back faces differing on
// D32_SFLOAT_S8_UINT, and stencil counting with dynamic masks on a stencil-only S8_UINT
// attachment. All return their depth/stencil image too.
#include "scene_common.h"

namespace pom::scenes {

namespace {

constexpr VkCompareOp kCompareOps[] = {VK_COMPARE_OP_NEVER,   VK_COMPARE_OP_LESS,          VK_COMPARE_OP_EQUAL,
                                       VK_COMPARE_OP_LESS_OR_EQUAL, VK_COMPARE_OP_GREATER, VK_COMPARE_OP_NOT_EQUAL,
                                       VK_COMPARE_OP_GREATER_OR_EQUAL, VK_COMPARE_OP_ALWAYS};
constexpr VkStencilOp kStencilOps[] = {VK_STENCIL_OP_KEEP,
                                       VK_STENCIL_OP_ZERO,
                                       VK_STENCIL_OP_REPLACE,
                                       VK_STENCIL_OP_INCREMENT_AND_CLAMP,
                                       VK_STENCIL_OP_DECREMENT_AND_CLAMP,
                                       VK_STENCIL_OP_INVERT,
                                       VK_STENCIL_OP_INCREMENT_AND_WRAP,
                                       VK_STENCIL_OP_DECREMENT_AND_WRAP};
constexpr uint32_t kOpCount = 8;

VkStencilOpState stencil_state(VkStencilOp fail, VkStencilOp pass, VkStencilOp depth_fail, VkCompareOp compare,
                               uint32_t compare_mask, uint32_t write_mask, uint32_t reference) {
  return {fail, pass, depth_fail, compare, compare_mask, write_mask, reference};
}

// Per cell k: the background drawn again with compare op k (the same vertices, so the
// same depths: EQUAL and the OR_EQUAL ops pass, LESS and GREATER fail), then a rectangle
// whose depth crosses the background's inside the cell. Depth is written throughout; a
// dynamic scissor keeps each redraw in its cell.
SceneOutput render_depth_compare_ops(GpuContext& ctx) {
  const uint32_t width = 128, height = 40, columns = kOpCount, rows = 1;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D16_UNORM);

  std::vector<ColorVertex> vertices;
  // Vertices 0-5: the background, sloping from depth 0.25 (top) to 0.75 (bottom) and across x.
  const float floor_corners[6][3] = {{-1, -1, 0.25f}, {1, -1, 0.35f}, {1, 1, 0.75f},
                                     {-1, -1, 0.25f}, {1, 1, 0.75f},  {-1, 1, 0.65f}};
  for (const auto& c : floor_corners) vertices.push_back({c[0], c[1], c[2], 0.35f, 0.35f, 0.4f, 1});
  // Vertices 6-11: the same background in a second colour, for the per-op redraws.
  for (const auto& c : floor_corners) vertices.push_back({c[0], c[1], c[2], 0.9f, 0.8f, 0.2f, 1});
  // Then per cell a rectangle sloping the other way (0.8 at the top, 0.2 at the bottom).
  for (uint32_t cell = 0; cell < columns * rows; ++cell) {
    const ClipRect r = clip_rect_of(grid_cell(cell, columns, rows, width, height), width, height, 2.0f);
    const float corners[6][3] = {{r.x0, r.y0, 0.8f}, {r.x1, r.y0, 0.7f}, {r.x1, r.y1, 0.2f},
                                 {r.x0, r.y0, 0.8f}, {r.x1, r.y1, 0.2f}, {r.x0, r.y1, 0.3f}};
    for (const auto& c : corners) vertices.push_back({c[0], c[1], c[2], 0.2f, 0.5f + 0.05f * float(cell), 0.9f, 1});
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  auto pipeline = [&](VkCompareOp op) {
    return color_vertex_pipeline(ctx, layout, width, height)
        .depth(true, true, op)
        .dynamic_state(VK_DYNAMIC_STATE_SCISSOR)
        .render_pass(target.render_pass)
        .build(ctx);
  };
  VkPipeline background = pipeline(VK_COMPARE_OP_LESS);
  std::vector<VkPipeline> cells;
  for (VkCompareOp op : kCompareOps) cells.push_back(pipeline(op));

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    ClearValues clear;
    clear.depth = 0.9f;
    begin_render_pass(cmd, target, clear);
    bind_vertex_buffer(cmd, vertex_buffer);
    set_scissor(cmd, 0, 0, width, height);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, background);
    vkCmdDraw(cmd, 6, 1, 0, 0);
    for (uint32_t cell = 0; cell < cells.size(); ++cell) {
      const VkRect2D scissor = grid_cell(cell, columns, rows, width, height);
      vkCmdSetScissor(cmd, 0, 1, &scissor);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, cells[cell]);
      vkCmdDraw(cmd, 6, 1, 6, 0);
      vkCmdDraw(cmd, 6, 1, 12 + 6 * cell, 0);
    }
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Random triangles first count their coverage into the stencil (INCREMENT_AND_WRAP on
// pass, INCREMENT_AND_CLAMP on depth fail) and write depth. Then per cell k one pipeline
// whose front face uses stencil ops k, k+3, k+5 (fail, pass, depth fail) and compare op k,
// and whose back face uses ops k+1, k+6, k+2 and compare op k+4 with other masks and
// references; each cell draws a front-facing and a back-facing triangle twice (the second
// time over the first one's stencil), depth-tested against the triangles without writing.
SceneOutput render_stencil_ops(GpuContext& ctx) {
  const uint32_t width = 96, height = 48, columns = 4, rows = 2;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D32_SFLOAT_S8_UINT);

  std::vector<ColorVertex> vertices = random_triangles(8080, 10, 0.2f, 0.6f, 1.0f);
  const uint32_t counted = static_cast<uint32_t>(vertices.size());
  for (uint32_t cell = 0; cell < columns * rows; ++cell) {
    const ClipRect r = clip_rect_of(grid_cell(cell, columns, rows, width, height), width, height, 1.0f);
    const float front_color[4] = {0.9f, 0.3f + 0.08f * float(cell), 0.2f, 1};
    const float back_color[4] = {0.2f, 0.4f, 0.3f + 0.08f * float(cell), 1};
    // Counter-clockwise in framebuffer space (y down) is the front face; depth slopes across.
    const float front[3][3] = {{r.x0, r.y0, 0.05f}, {r.x0, r.y1, 0.5f}, {r.x1, r.y0, 0.95f}};
    const float back[3][3] = {{r.x1, r.y1, 0.05f}, {r.x1, r.y0, 0.5f}, {r.x0, r.y1, 0.95f}};
    add_triangle(vertices, front, front_color);
    add_triangle(vertices, back, back_color);
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  auto pipeline = [&](const VkStencilOpState& front, const VkStencilOpState& back, bool depth_write) {
    return color_vertex_pipeline(ctx, layout, width, height)
        .depth(true, depth_write, VK_COMPARE_OP_LESS)
        .stencil(front, back)
        .render_pass(target.render_pass)
        .build(ctx);
  };
  const VkStencilOpState count = stencil_state(VK_STENCIL_OP_KEEP, VK_STENCIL_OP_INCREMENT_AND_WRAP,
                                               VK_STENCIL_OP_INCREMENT_AND_CLAMP, VK_COMPARE_OP_ALWAYS, 0xFF, 0xFF, 0);
  VkPipeline counting = pipeline(count, count, true);
  std::vector<VkPipeline> cells;
  for (uint32_t k = 0; k < kOpCount; ++k) {
    auto op = [&](uint32_t shift) { return kStencilOps[(k + shift) % kOpCount]; };
    const VkStencilOpState front = stencil_state(op(0), op(3), op(5), kCompareOps[k], 0xFF, 0xFF, k % 4);
    const VkStencilOpState back =
        stencil_state(op(1), op(6), op(2), kCompareOps[(k + 4) % kOpCount], 0x03, 0xF0 | k, 0x81 + k);
    cells.push_back(pipeline(front, back, false));
  }

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    ClearValues clear;
    clear.stencil = 1;
    begin_render_pass(cmd, target, clear);
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, counting);
    vkCmdDraw(cmd, counted, 1, 0, 0);
    for (uint32_t cell = 0; cell < cells.size(); ++cell) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, cells[cell]);
      vkCmdDraw(cmd, 6, 2, counted + 6 * cell, 0);  // two instances: the same triangles twice
    }
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// S8_UINT with a colour attachment: triangles count their overlaps with INCREMENT_AND_WRAP
// (colour writes off), a rectangle takes DECREMENT_AND_CLAMP and another
// DECREMENT_AND_WRAP (so 0 wraps to 255), then full-screen rectangles show the counts 1-3
// with EQUAL under a dynamic compare mask, and a last one ZEROes the low bits (dynamic
// write mask 0x03) where the count is odd.
SceneOutput render_stencil_s8(GpuContext& ctx) {
  const uint32_t width = 64, height = 48;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_S8_UINT);

  std::vector<ColorVertex> vertices = random_triangles(8888, 12, 0.5f, 0.0f, 1.0f);  // 0-35
  const float white[4] = {1, 1, 1, 1};
  add_rectangle(vertices, -0.8f, -0.9f, 0.1f, 0.2f, 0.5f, white);   // 36-41: decrement, clamped
  add_rectangle(vertices, -0.2f, -0.4f, 0.9f, 0.7f, 0.5f, white);   // 42-47: decrement, wrapping
  const float shown[4][4] = {{0.9f, 0.2f, 0.2f, 1}, {0.2f, 0.9f, 0.3f, 1}, {0.3f, 0.4f, 1, 1}, {0.1f, 0.1f, 0.1f, 1}};
  for (const auto& color : shown) add_rectangle(vertices, -1, -1, 1, 1, 0.5f, color);  // 48-71
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineColorBlendAttachmentState no_color = opaque_blend();
  no_color.colorWriteMask = 0;
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  auto pipeline = [&](VkCompareOp compare, VkStencilOp pass, const VkPipelineColorBlendAttachmentState& blend) {
    const VkStencilOpState state = stencil_state(VK_STENCIL_OP_KEEP, pass, VK_STENCIL_OP_KEEP, compare, 0xFF, 0xFF, 0);
    return color_vertex_pipeline(ctx, layout, width, height)
        .stencil(state, state)
        .blend(blend)
        .dynamic_state(VK_DYNAMIC_STATE_STENCIL_REFERENCE)
        .dynamic_state(VK_DYNAMIC_STATE_STENCIL_COMPARE_MASK)
        .dynamic_state(VK_DYNAMIC_STATE_STENCIL_WRITE_MASK)
        .render_pass(target.render_pass)
        .build(ctx);
  };
  VkPipeline count = pipeline(VK_COMPARE_OP_ALWAYS, VK_STENCIL_OP_INCREMENT_AND_WRAP, no_color);
  VkPipeline clamp_down = pipeline(VK_COMPARE_OP_ALWAYS, VK_STENCIL_OP_DECREMENT_AND_CLAMP, no_color);
  VkPipeline wrap_down = pipeline(VK_COMPARE_OP_ALWAYS, VK_STENCIL_OP_DECREMENT_AND_WRAP, no_color);
  VkPipeline show = pipeline(VK_COMPARE_OP_EQUAL, VK_STENCIL_OP_KEEP, opaque_blend());
  VkPipeline zero_odd = pipeline(VK_COMPARE_OP_EQUAL, VK_STENCIL_OP_ZERO, opaque_blend());

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    bind_vertex_buffer(cmd, vertex_buffer);
    const VkStencilFaceFlags both = VK_STENCIL_FACE_FRONT_AND_BACK;
    vkCmdSetStencilReference(cmd, both, 0);
    vkCmdSetStencilCompareMask(cmd, both, 0xFF);
    vkCmdSetStencilWriteMask(cmd, both, 0xFF);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, count);
    vkCmdDraw(cmd, 36, 1, 0, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, clamp_down);
    vkCmdDraw(cmd, 6, 1, 36, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, wrap_down);
    vkCmdDraw(cmd, 6, 1, 42, 0);
    // Counts 1-3 in the low two bits (the compare mask ignores the wrapped high bits).
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, show);
    vkCmdSetStencilCompareMask(cmd, both, 0x03);
    for (uint32_t value = 1; value <= 3; ++value) {
      vkCmdSetStencilReference(cmd, both, value);
      vkCmdDraw(cmd, 6, 1, 48 + 6 * (value - 1), 0);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, zero_odd);
    vkCmdSetStencilCompareMask(cmd, both, 0x01);
    vkCmdSetStencilReference(cmd, both, 1);
    vkCmdSetStencilWriteMask(cmd, both, 0x03);
    vkCmdDraw(cmd, 6, 1, 66, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

}  // namespace

std::vector<Scene> depth_stencil_op_scenes() {
  return {
      {"depth_compare_ops", "all 8 depth compare ops on D16_UNORM, equal depths from redrawn geometry, dynamic scissor",
       render_depth_compare_ops},
      {"stencil_ops", "all 8 stencil ops as fail/pass/depth-fail ops, all 8 stencil compare ops, front and back faces "
                      "differing (ops, masks, references) on D32_SFLOAT_S8_UINT",
       render_stencil_ops},
      {"stencil_s8", "S8_UINT stencil-only attachment: wrap/clamp increments and decrements, ZERO, dynamic "
                     "reference, compare mask and write mask",
       render_stencil_s8},
  };
}

}  // namespace pom::scenes
