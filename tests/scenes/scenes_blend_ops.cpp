// Output-merger scenes, one state per grid cell over a shared gradient background: every
// core blend factor, every blend op (on UNORM and float attachments), the dual-source
// factors (UNORM and float), every logic op, and every colour write
// mask with and without blending.
#include "scene_common.h"

#include "dual_source.frag.h"
#include "mrt.frag.h"
#include "wide_range_outputs.frag.h"

namespace pom::scenes {

namespace {

// The 15 core factors that need no second fragment output, in enum order.
constexpr VkBlendFactor kSingleSourceFactors[] = {
    VK_BLEND_FACTOR_ZERO,           VK_BLEND_FACTOR_ONE,
    VK_BLEND_FACTOR_SRC_COLOR,      VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR,
    VK_BLEND_FACTOR_DST_COLOR,      VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR,
    VK_BLEND_FACTOR_SRC_ALPHA,      VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
    VK_BLEND_FACTOR_DST_ALPHA,      VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA,
    VK_BLEND_FACTOR_CONSTANT_COLOR, VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_COLOR,
    VK_BLEND_FACTOR_CONSTANT_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_ALPHA,
    VK_BLEND_FACTOR_SRC_ALPHA_SATURATE,
};
constexpr uint32_t kSingleSourceFactorCount = sizeof(kSingleSourceFactors) / sizeof(kSingleSourceFactors[0]);

constexpr VkBlendOp kBlendOps[] = {VK_BLEND_OP_ADD, VK_BLEND_OP_SUBTRACT, VK_BLEND_OP_REVERSE_SUBTRACT,
                                   VK_BLEND_OP_MIN, VK_BLEND_OP_MAX};
constexpr uint32_t kBlendOpCount = sizeof(kBlendOps) / sizeof(kBlendOps[0]);

// A full-screen quad whose colour and alpha vary across it (vertices 0-5, so destination
// colour and alpha differ per pixel), then two overlapping translucent triangles per grid
// cell (6 vertices per cell), so every pixel of a cell's overlap is blended twice.
Buffer background_and_cell_triangles(GpuContext& ctx, uint32_t seed, uint32_t columns, uint32_t rows,
                                     uint32_t width, uint32_t height) {
  std::vector<ColorVertex> vertices = {
      {-1, -1, 0.5f, 0.9f, 0.1f, 0.2f, 0.1f}, {1, -1, 0.5f, 0.2f, 0.8f, 0.1f, 0.5f}, {1, 1, 0.5f, 0.1f, 0.3f, 0.9f, 0.95f},
      {-1, -1, 0.5f, 0.9f, 0.1f, 0.2f, 0.1f}, {1, 1, 0.5f, 0.1f, 0.3f, 0.9f, 0.95f}, {-1, 1, 0.5f, 0.7f, 0.7f, 0.6f, 0.6f},
  };
  SceneRandom random(seed);
  for (uint32_t cell = 0; cell < columns * rows; ++cell) {
    const ClipRect r = clip_rect_of(grid_cell(cell, columns, rows, width, height), width, height, 1.0f);
    const float triangles[2][3][2] = {{{r.x0, r.y0}, {r.x1, r.y0}, {r.x0, r.y1}}, {{r.x1, r.y1}, {r.x0, r.y1}, {r.x1, r.y0}}};
    for (const auto& triangle : triangles)
      for (const auto& corner : triangle)
        vertices.push_back({corner[0] + 0.15f * (r.x1 - r.x0) * (random.next() - 0.5f), corner[1], 0.5f, random.next(),
                            random.next(), random.next(), random.next()});
  }
  return create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
}

// Inside a begun pass: the background with `background`, then cell i with cells[i].
void draw_background_and_cells(VkCommandBuffer cmd, const Buffer& vertices, VkPipeline background,
                               const std::vector<VkPipeline>& cells) {
  bind_vertex_buffer(cmd, vertices);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, background);
  vkCmdDraw(cmd, 6, 1, 0, 0);
  for (uint32_t cell = 0; cell < cells.size(); ++cell) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, cells[cell]);
    vkCmdDraw(cmd, 6, 1, 6 + 6 * cell, 0);
  }
}

// One cell per factor: cell i blends colour with (F[i], F[i+7]) and alpha with (F[i+3],
// F[i+11]) (indices mod 15), so each of the 15 factors is a source and a destination factor
// for both colour and alpha; ADD throughout, blend constants set.
SceneOutput render_blend_factors(GpuContext& ctx) {
  const uint32_t width = 120, height = 72, columns = 5, rows = 3;
  RenderTarget target = create_render_target(ctx, width, height);
  Buffer vertices = background_and_cell_triangles(ctx, 1515, columns, rows, width, height);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  auto pipeline = [&](const VkPipelineColorBlendAttachmentState& blend) {
    return color_vertex_pipeline(ctx, layout, width, height)
        .blend(blend)
        .blend_constants(0.3f, 0.6f, 0.9f, 0.45f)
        .render_pass(target.render_pass)
        .build(ctx);
  };
  std::vector<VkPipeline> cells;
  for (uint32_t i = 0; i < kSingleSourceFactorCount; ++i) {
    auto factor = [&](uint32_t shift) { return kSingleSourceFactors[(i + shift) % kSingleSourceFactorCount]; };
    cells.push_back(pipeline(blend_state(factor(0), factor(7), VK_BLEND_OP_ADD, factor(3), factor(11), VK_BLEND_OP_ADD)));
  }
  VkPipeline background = pipeline(opaque_blend());
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    draw_background_and_cells(cmd, vertices, background, cells);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Every blend op as the colour op of a cell and (shifted) as its alpha op, with two factor
// sets, on an R8G8B8A8_UNORM and an R16G16B16A16_SFLOAT attachment at once: SUBTRACT goes
// negative and the second output exceeds [0,1], which only the float target keeps.
SceneOutput render_blend_ops(GpuContext& ctx) {
  const uint32_t width = 100, height = 48, columns = kBlendOpCount, rows = 2;
  MultiRenderTarget target =
      create_multi_render_target(ctx, width, height, {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R16G16B16A16_SFLOAT});
  Buffer vertices = background_and_cell_triangles(ctx, 5005, columns, rows, width, height);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkShaderModule fragment = create_shader(ctx, wide_range_outputs_frag_spv);
  auto pipeline = [&](const VkPipelineColorBlendAttachmentState& blend) {
    return color_vertex_pipeline(ctx, layout, width, height, fragment)
        .blend(blend)
        .blend(blend)
        .blend_constants(0.2f, 0.4f, 0.6f, 0.8f)
        .render_pass(target.render_pass)
        .build(ctx);
  };
  std::vector<VkPipeline> cells;
  for (uint32_t row = 0; row < rows; ++row)
    for (uint32_t i = 0; i < kBlendOpCount; ++i) {
      const VkBlendOp color_op = kBlendOps[i];
      const VkBlendOp alpha_op = kBlendOps[(i + 2 + 2 * row) % kBlendOpCount];
      cells.push_back(pipeline(
          row == 0 ? blend_state(VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR, color_op,
                                 VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_SRC_ALPHA, alpha_op)
                   : blend_state(VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ONE, color_op, VK_BLEND_FACTOR_DST_ALPHA,
                                 VK_BLEND_FACTOR_CONSTANT_ALPHA, alpha_op)));
    }
  VkPipeline background = pipeline(opaque_blend());
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target, {clear_color(0.1f, 0.2f, 0.3f, 0.5f), clear_color(0.5f, -0.25f, 2.0f, 0.5f)});
    draw_background_and_cells(cmd, vertices, background, cells);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// The four dual-source factors (SRC1_COLOR, ONE_MINUS_SRC1_COLOR, SRC1_ALPHA,
// ONE_MINUS_SRC1_ALPHA) in four cells: complementary pairs with ADD (llvmpipe's lerp
// path) and other pairings and ops (the general multiply-and-add path), on `format`
// (R8G8B8A8_UNORM blends in 8-bit integers, R16G16B16A16_SFLOAT in fp32).
SceneOutput render_dual_source_blending(GpuContext& ctx, VkFormat format) {
  require_feature(device_features(ctx).dualSrcBlend, "dualSrcBlend");
  const uint32_t width = 64, height = 64, columns = 2, rows = 2;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_UNDEFINED, format);
  Buffer vertices = background_and_cell_triangles(ctx, 2222, columns, rows, width, height);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkShaderModule fragment = create_shader(ctx, dual_source_frag_spv);
  auto pipeline = [&](const VkPipelineColorBlendAttachmentState& blend) {
    return color_vertex_pipeline(ctx, layout, width, height, fragment).blend(blend).render_pass(target.render_pass).build(ctx);
  };
  VkPipeline background = pipeline(opaque_blend());
  const std::vector<VkPipeline> cells = {
      pipeline(blend_state(VK_BLEND_FACTOR_SRC1_COLOR, VK_BLEND_FACTOR_ONE_MINUS_SRC1_COLOR, VK_BLEND_OP_ADD,
                           VK_BLEND_FACTOR_SRC1_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_SRC1_ALPHA, VK_BLEND_OP_ADD)),
      pipeline(blend_state(VK_BLEND_FACTOR_ONE_MINUS_SRC1_ALPHA, VK_BLEND_FACTOR_SRC1_ALPHA, VK_BLEND_OP_ADD,
                           VK_BLEND_FACTOR_ONE_MINUS_SRC1_COLOR, VK_BLEND_FACTOR_SRC1_COLOR, VK_BLEND_OP_ADD)),
      pipeline(blend_state(VK_BLEND_FACTOR_SRC1_COLOR, VK_BLEND_FACTOR_ONE, VK_BLEND_OP_ADD,
                           VK_BLEND_FACTOR_SRC1_ALPHA, VK_BLEND_FACTOR_ZERO, VK_BLEND_OP_ADD)),
      pipeline(blend_state(VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_SRC1_COLOR, VK_BLEND_OP_REVERSE_SUBTRACT,
                           VK_BLEND_FACTOR_ONE_MINUS_SRC1_ALPHA, VK_BLEND_FACTOR_SRC1_ALPHA, VK_BLEND_OP_SUBTRACT)),
  };
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    draw_background_and_cells(cmd, vertices, background, cells);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// All 16 logic ops, one per cell, over the gradient (drawn with logic ops off) on
// R8G8B8A8_UNORM.
SceneOutput render_logic_ops(GpuContext& ctx) {
  require_feature(device_features(ctx).logicOp, "logicOp");
  const uint32_t width = 64, height = 64, columns = 4, rows = 4;
  RenderTarget target = create_render_target(ctx, width, height);
  Buffer vertices = background_and_cell_triangles(ctx, 1616, columns, rows, width, height);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  auto pipeline = [&](bool enable, VkLogicOp op) {
    return color_vertex_pipeline(ctx, layout, width, height).logic_op(enable, op).render_pass(target.render_pass).build(ctx);
  };
  std::vector<VkPipeline> cells;
  for (uint32_t op = 0; op <= uint32_t(VK_LOGIC_OP_SET); ++op) cells.push_back(pipeline(true, VkLogicOp(op)));
  VkPipeline background = pipeline(false, VK_LOGIC_OP_COPY);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    draw_background_and_cells(cmd, vertices, background, cells);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// All 16 colour write masks on two attachments (R8G8B8A8_UNORM gets mask i, B8G8R8A8_UNORM
// mask 15 - i, so independent blend states), opaque in even cells and alpha-blended in odd
// ones; the clear's alpha shows where alpha was masked.
SceneOutput render_color_write_masks(GpuContext& ctx) {
  require_feature(device_features(ctx).independentBlend, "independentBlend");
  const uint32_t width = 64, height = 64, columns = 4, rows = 4;
  MultiRenderTarget target =
      create_multi_render_target(ctx, width, height, {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_UNORM});
  Buffer vertices = background_and_cell_triangles(ctx, 4096, columns, rows, width, height);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkShaderModule fragment = create_shader(ctx, mrt_frag_spv);
  auto pipeline = [&](bool blended, VkColorComponentFlags first_mask, VkColorComponentFlags second_mask) {
    VkPipelineColorBlendAttachmentState first = blended ? alpha_over_blend() : opaque_blend();
    VkPipelineColorBlendAttachmentState second = first;
    first.colorWriteMask = first_mask;
    second.colorWriteMask = second_mask;
    return color_vertex_pipeline(ctx, layout, width, height, fragment)
        .blend(first)
        .blend(second)
        .render_pass(target.render_pass)
        .build(ctx);
  };
  std::vector<VkPipeline> cells;
  for (uint32_t mask = 0; mask < 16; ++mask) cells.push_back(pipeline(mask % 2 == 1, mask, 15 - mask));
  VkPipeline background = pipeline(false, 0xF, 0x7);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target, {clear_color(0.2f, 0.4f, 0.6f, 0.3f), clear_color(0.9f, 0.5f, 0.1f, 0.7f)});
    draw_background_and_cells(cmd, vertices, background, cells);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

}  // namespace

std::vector<Scene> blend_op_scenes() {
  return {
      {"blend_factors", "all 15 single-source blend factors as colour and alpha source and destination factors, "
                        "blend constants, destination alpha varying",
       render_blend_factors},
      {"blend_ops", "ADD, SUBTRACT, REVERSE_SUBTRACT, MIN, MAX as colour and alpha ops on R8G8B8A8_UNORM and "
                    "R16G16B16A16_SFLOAT (negative and >1 results)",
       render_blend_ops},
      {"dual_source_blending", "SRC1_COLOR, ONE_MINUS_SRC1_COLOR, SRC1_ALPHA, ONE_MINUS_SRC1_ALPHA on R8G8B8A8_UNORM "
                               "(lerp and general paths, ADD, SUBTRACT, REVERSE_SUBTRACT)",
       [](GpuContext& ctx) { return render_dual_source_blending(ctx, VK_FORMAT_R8G8B8A8_UNORM); }},
      {"dual_source_blending_float", "the dual-source factors on R16G16B16A16_SFLOAT (fp32 blending)",
       [](GpuContext& ctx) { return render_dual_source_blending(ctx, VK_FORMAT_R16G16B16A16_SFLOAT); }},
      {"logic_ops", "all 16 logic ops on R8G8B8A8_UNORM", render_logic_ops},
      {"color_write_masks", "all 16 colour write masks on two attachments, independent blend, blending on and off",
       render_color_write_masks},
  };
}

}  // namespace pom::scenes
