// Scenes for the fixed-function state OpenGL on Vulkan (zink) sets with commands inside
// its render passes: VK_EXT_extended_dynamic_state3 (polygon mode, depth clamp and clip,
// blend enable / equation / write mask, logic op, samples, sample mask, alpha to coverage
// and one, line mode and stipple enable, provoking vertex, depth clip control),
// VK_EXT_line_rasterization's stipple and VK_EXT_color_write_enable; flat shading with
// the last vertex provoking.
#include "scene_common.h"

#include "flat_color.frag.h"

namespace pom::scenes {

namespace {

// The extension commands a scene calls (the loader exports none of them).
struct DynamicState3Commands {
  PFN_vkCmdSetPolygonModeEXT polygon_mode = nullptr;
  PFN_vkCmdSetDepthClampEnableEXT depth_clamp = nullptr;
  PFN_vkCmdSetDepthClipEnableEXT depth_clip = nullptr;
  PFN_vkCmdSetDepthClipNegativeOneToOneEXT negative_one_to_one = nullptr;
  PFN_vkCmdSetColorBlendEnableEXT blend_enable = nullptr;
  PFN_vkCmdSetColorBlendEquationEXT blend_equation = nullptr;
  PFN_vkCmdSetColorWriteMaskEXT write_mask = nullptr;
  PFN_vkCmdSetColorWriteEnableEXT write_enable = nullptr;
  PFN_vkCmdSetLogicOpEnableEXT logic_op_enable = nullptr;
  PFN_vkCmdSetLogicOpEXT logic_op = nullptr;
  PFN_vkCmdSetRasterizationSamplesEXT samples = nullptr;
  PFN_vkCmdSetSampleMaskEXT sample_mask = nullptr;
  PFN_vkCmdSetAlphaToCoverageEnableEXT alpha_to_coverage = nullptr;
  PFN_vkCmdSetAlphaToOneEnableEXT alpha_to_one = nullptr;
  PFN_vkCmdSetLineRasterizationModeEXT line_mode = nullptr;
  PFN_vkCmdSetLineStippleEnableEXT line_stipple_enable = nullptr;
  PFN_vkCmdSetLineStippleEXT line_stipple = nullptr;
  PFN_vkCmdSetProvokingVertexModeEXT provoking_vertex = nullptr;

  explicit DynamicState3Commands(GpuContext& ctx) {
    auto get = [&](auto& f, const char* name) {
      f = reinterpret_cast<std::remove_reference_t<decltype(f)>>(vkGetDeviceProcAddr(ctx.device(), name));
      if (!f) throw harness::HarnessError(std::string(name) + " not found (extension not offered?)");
    };
    get(polygon_mode, "vkCmdSetPolygonModeEXT");
    get(depth_clamp, "vkCmdSetDepthClampEnableEXT");
    get(depth_clip, "vkCmdSetDepthClipEnableEXT");
    get(negative_one_to_one, "vkCmdSetDepthClipNegativeOneToOneEXT");
    get(blend_enable, "vkCmdSetColorBlendEnableEXT");
    get(blend_equation, "vkCmdSetColorBlendEquationEXT");
    get(write_mask, "vkCmdSetColorWriteMaskEXT");
    get(write_enable, "vkCmdSetColorWriteEnableEXT");
    get(logic_op_enable, "vkCmdSetLogicOpEnableEXT");
    get(logic_op, "vkCmdSetLogicOpEXT");
    get(samples, "vkCmdSetRasterizationSamplesEXT");
    get(sample_mask, "vkCmdSetSampleMaskEXT");
    get(alpha_to_coverage, "vkCmdSetAlphaToCoverageEnableEXT");
    get(alpha_to_one, "vkCmdSetAlphaToOneEnableEXT");
    get(line_mode, "vkCmdSetLineRasterizationModeEXT");
    get(line_stipple_enable, "vkCmdSetLineStippleEnableEXT");
    get(line_stipple, "vkCmdSetLineStippleEXT");
    get(provoking_vertex, "vkCmdSetProvokingVertexModeEXT");
  }
};

// Every state zink sets dynamically, as a pipeline's dynamic states.
const VkDynamicState kZinkDynamicStates[] = {
    VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_POLYGON_MODE_EXT,
    VK_DYNAMIC_STATE_DEPTH_CLAMP_ENABLE_EXT, VK_DYNAMIC_STATE_DEPTH_CLIP_ENABLE_EXT,
    VK_DYNAMIC_STATE_DEPTH_CLIP_NEGATIVE_ONE_TO_ONE_EXT, VK_DYNAMIC_STATE_COLOR_BLEND_ENABLE_EXT,
    VK_DYNAMIC_STATE_COLOR_BLEND_EQUATION_EXT, VK_DYNAMIC_STATE_COLOR_WRITE_MASK_EXT,
    VK_DYNAMIC_STATE_COLOR_WRITE_ENABLE_EXT, VK_DYNAMIC_STATE_LOGIC_OP_ENABLE_EXT, VK_DYNAMIC_STATE_LOGIC_OP_EXT,
    VK_DYNAMIC_STATE_RASTERIZATION_SAMPLES_EXT, VK_DYNAMIC_STATE_SAMPLE_MASK_EXT,
    VK_DYNAMIC_STATE_ALPHA_TO_COVERAGE_ENABLE_EXT, VK_DYNAMIC_STATE_ALPHA_TO_ONE_ENABLE_EXT,
    VK_DYNAMIC_STATE_LINE_RASTERIZATION_MODE_EXT, VK_DYNAMIC_STATE_LINE_STIPPLE_ENABLE_EXT,
    VK_DYNAMIC_STATE_LINE_STIPPLE_EXT, VK_DYNAMIC_STATE_PROVOKING_VERTEX_MODE_EXT,
};

VkPipeline zink_like_pipeline(GpuContext& ctx, VkPipelineLayout layout, const RenderTarget& target) {
  PipelineBuilder builder = color_vertex_pipeline(ctx, layout, target.width, target.height);
  builder.depth(true, true, VK_COMPARE_OP_LESS_OR_EQUAL);
  for (VkDynamicState state : kZinkDynamicStates) builder.dynamic_state(state);
  return builder.render_pass(target.render_pass).build(ctx);
}

// `count` vertices at random positions (some outside the view volume), depth 0.2-0.8,
// each its own colour, so that which vertex a value came from shows.
std::vector<ColorVertex> vertices_of_their_own_colour(uint32_t seed, int count) {
  std::vector<ColorVertex> vertices;
  SceneRandom random(seed);
  for (int i = 0; i < count; ++i)
    vertices.push_back({random.next() * 2.4f - 1.2f, random.next() * 2.4f - 1.2f, 0.2f + 0.6f * random.next(),
                        random.next(), random.next(), random.next(), 1.0f});
  return vertices;
}

// The values zink sets at the start of a pass, before its first draw: fill, no clamp,
// clip on, [0, 1] depth, no blending or logic op, RGBA written, one sample, every sample
// kept, rectangular lines without stipple (the pattern set regardless), first vertex.
void set_defaults(const DynamicState3Commands& c, VkCommandBuffer cmd, const RenderTarget& target) {
  set_viewport_and_scissor(cmd, target.width, target.height);
  c.polygon_mode(cmd, VK_POLYGON_MODE_FILL);
  c.depth_clamp(cmd, VK_FALSE);
  c.depth_clip(cmd, VK_TRUE);
  c.negative_one_to_one(cmd, VK_FALSE);
  const VkBool32 off = VK_FALSE, on = VK_TRUE;
  c.blend_enable(cmd, 0, 1, &off);
  const VkColorBlendEquationEXT replace{VK_BLEND_FACTOR_ONE,  VK_BLEND_FACTOR_ZERO, VK_BLEND_OP_ADD,
                                        VK_BLEND_FACTOR_ONE,  VK_BLEND_FACTOR_ZERO, VK_BLEND_OP_ADD};
  c.blend_equation(cmd, 0, 1, &replace);
  const VkColorComponentFlags rgba = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                                     VK_COLOR_COMPONENT_A_BIT;
  c.write_mask(cmd, 0, 1, &rgba);
  c.write_enable(cmd, 1, &on);
  c.logic_op_enable(cmd, VK_FALSE);
  c.logic_op(cmd, VK_LOGIC_OP_COPY);
  c.samples(cmd, VK_SAMPLE_COUNT_1_BIT);
  const VkSampleMask all = ~0u;
  c.sample_mask(cmd, VK_SAMPLE_COUNT_1_BIT, &all);
  c.alpha_to_coverage(cmd, VK_FALSE);
  c.alpha_to_one(cmd, VK_FALSE);
  c.line_mode(cmd, VK_LINE_RASTERIZATION_MODE_RECTANGULAR_EXT);
  c.line_stipple_enable(cmd, VK_FALSE);
  c.line_stipple(cmd, 2, 0x0f0f);
  c.provoking_vertex(cmd, VK_PROVOKING_VERTEX_MODE_FIRST_VERTEX_EXT);
}

// One pipeline with every state of kZinkDynamicStates dynamic, drawn with: fill; lines
// (rectangular and Bresenham) and points (polygon mode); blending over with a partial write mask; a logic op; depth clamp
// without depth clip (a rectangle beyond the far plane lands at depth 1); a colour write
// enable off (nothing lands), then on again.
SceneOutput render_extended_dynamic_state3(GpuContext& ctx) {
  const DynamicState3Commands c(ctx);
  RenderTarget target = create_render_target(ctx, 97, 75, VK_FORMAT_D32_SFLOAT);
  std::vector<ColorVertex> vertices = random_triangles(3303, 20, 0.1f, 0.8f, 0.6f);  // 0-59
  const float yellow[4] = {0.9f, 0.85f, 0.1f, 1.0f};
  const float blue[4] = {0.1f, 0.2f, 0.95f, 1.0f};
  add_rectangle(vertices, -0.9f, 0.3f, 0.2f, 0.95f, 1.4f, yellow);   // 60-65: beyond the far plane
  add_rectangle(vertices, -0.2f, -0.95f, 0.95f, 0.1f, 0.05f, blue);  // 66-71
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = zink_like_pipeline(ctx, layout, target);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    set_defaults(c, cmd, target);
    vkCmdDraw(cmd, 12, 1, 0, 0);

    c.polygon_mode(cmd, VK_POLYGON_MODE_LINE);
    vkCmdDraw(cmd, 12, 1, 12, 0);
    c.line_mode(cmd, VK_LINE_RASTERIZATION_MODE_BRESENHAM_EXT);  // llvmpipe's non-rectangular lines
    vkCmdDraw(cmd, 12, 1, 0, 0);
    c.line_mode(cmd, VK_LINE_RASTERIZATION_MODE_RECTANGULAR_EXT);
    c.polygon_mode(cmd, VK_POLYGON_MODE_POINT);
    vkCmdDraw(cmd, 6, 1, 24, 0);
    c.polygon_mode(cmd, VK_POLYGON_MODE_FILL);

    const VkBool32 on = VK_TRUE, off = VK_FALSE;
    c.blend_enable(cmd, 0, 1, &on);
    const VkColorBlendEquationEXT over{VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA, VK_BLEND_OP_ADD,
                                       VK_BLEND_FACTOR_ONE,       VK_BLEND_FACTOR_ZERO,                VK_BLEND_OP_ADD};
    c.blend_equation(cmd, 0, 1, &over);
    const VkColorComponentFlags red_green_alpha =
        VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_A_BIT;
    c.write_mask(cmd, 0, 1, &red_green_alpha);
    vkCmdDraw(cmd, 12, 1, 30, 0);

    c.blend_enable(cmd, 0, 1, &off);
    c.logic_op_enable(cmd, VK_TRUE);
    c.logic_op(cmd, VK_LOGIC_OP_XOR);
    vkCmdDraw(cmd, 9, 1, 42, 0);
    c.logic_op_enable(cmd, VK_FALSE);
    const VkColorComponentFlags rgba = red_green_alpha | VK_COLOR_COMPONENT_B_BIT;
    c.write_mask(cmd, 0, 1, &rgba);

    c.depth_clamp(cmd, VK_TRUE);
    c.depth_clip(cmd, VK_FALSE);
    vkCmdDraw(cmd, 6, 1, 60, 0);
    c.depth_clamp(cmd, VK_FALSE);
    c.depth_clip(cmd, VK_TRUE);

    c.write_enable(cmd, 1, &off);
    vkCmdDraw(cmd, 6, 1, 66, 0);  // lands nowhere: colour writes off, depth not passed yet
    c.write_enable(cmd, 1, &on);
    vkCmdDraw(cmd, 9, 1, 51, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Flat shading with the last vertex provoking, set dynamically, every vertex its own
// colour: triangle lists of both windings (a clockwise one is reordered (v1, v0, v2) by
// llvmpipe), strips and fans (their own vertex orders), triangles clipped by the view
// volume (the fan around the polygon's first vertex becomes (p[i-1], p[i], p0)), polygon
// mode LINE (edges flagged in the other order), line lists and strips (flat from the
// second vertex, also when clipped); then the same list with the first vertex provoking.
SceneOutput render_provoking_vertex_last(GpuContext& ctx) {
  const DynamicState3Commands c(ctx);
  RenderTarget target = create_render_target(ctx, 83, 67, VK_FORMAT_D32_SFLOAT);
  const std::vector<ColorVertex> vertices = vertices_of_their_own_colour(4404, 64);
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkShaderModule flat = create_shader(ctx, flat_color_frag_spv);
  auto pipeline_for = [&](VkPrimitiveTopology topology) {
    PipelineBuilder builder = color_vertex_pipeline(ctx, layout, target.width, target.height, flat);
    builder.depth(true, true, VK_COMPARE_OP_LESS_OR_EQUAL).topology(topology);
    for (VkDynamicState state : kZinkDynamicStates) builder.dynamic_state(state);
    builder.dynamic_state(VK_DYNAMIC_STATE_PRIMITIVE_TOPOLOGY);
    return builder.render_pass(target.render_pass).build(ctx);
  };
  VkPipeline triangles = pipeline_for(VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST);
  VkPipeline lines = pipeline_for(VK_PRIMITIVE_TOPOLOGY_LINE_LIST);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, triangles);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    set_defaults(c, cmd, target);
    c.provoking_vertex(cmd, VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST);
    vkCmdDraw(cmd, 18, 1, 0, 0);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP);
    vkCmdDraw(cmd, 10, 1, 18, 0);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN);
    vkCmdDraw(cmd, 8, 1, 28, 0);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST);
    c.polygon_mode(cmd, VK_POLYGON_MODE_LINE);
    vkCmdDraw(cmd, 12, 1, 36, 0);
    c.polygon_mode(cmd, VK_POLYGON_MODE_FILL);

    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, lines);
    set_defaults(c, cmd, target);
    c.provoking_vertex(cmd, VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_LINE_LIST);
    vkCmdDraw(cmd, 8, 1, 48, 0);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_LINE_STRIP);
    vkCmdDraw(cmd, 8, 1, 56, 0);
    c.line_mode(cmd, VK_LINE_RASTERIZATION_MODE_BRESENHAM_EXT);
    vkCmdDraw(cmd, 16, 1, 48, 0);

    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, triangles);
    set_defaults(c, cmd, target);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST);
    vkCmdDraw(cmd, 9, 1, 3, 0);  // first vertex provoking again
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Stippled lines (VK_EXT_line_rasterization, set dynamically as zink does for
// GL_LINE_STIPPLE): line lists (the pattern restarts at every line) and strips (it runs on
// along the strip, across a restart too), factors 1 to 3, rectangular and Bresenham, lines
// clipped by the view volume, every vertex its own colour (each dash's ends interpolated in
// screen space); with `wide`, a wide stippled strip too (the draw module's wide-line stage:
// the pass falls back).
SceneOutput render_line_stipple(GpuContext& ctx, bool wide) {
  const DynamicState3Commands c(ctx);
  RenderTarget target = create_render_target(ctx, 91, 73, VK_FORMAT_D32_SFLOAT);
  const std::vector<ColorVertex> vertices = vertices_of_their_own_colour(6606, 48);
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  const std::vector<uint16_t> strip_indices = {24, 25, 26, 27, 28, 0xFFFF, 29, 30, 31, 32};
  Buffer index_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, strip_indices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  PipelineBuilder builder = color_vertex_pipeline(ctx, layout, target.width, target.height);
  builder.depth(true, true, VK_COMPARE_OP_LESS_OR_EQUAL).topology(VK_PRIMITIVE_TOPOLOGY_LINE_LIST);
  for (VkDynamicState state : kZinkDynamicStates) builder.dynamic_state(state);
  builder.dynamic_state(VK_DYNAMIC_STATE_PRIMITIVE_TOPOLOGY).dynamic_state(VK_DYNAMIC_STATE_PRIMITIVE_RESTART_ENABLE);
  builder.dynamic_state(VK_DYNAMIC_STATE_LINE_WIDTH);
  VkPipeline pipeline = builder.render_pass(target.render_pass).build(ctx);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdBindIndexBuffer(cmd, index_buffer.buffer, 0, VK_INDEX_TYPE_UINT16);
    set_defaults(c, cmd, target);
    vkCmdSetLineWidth(cmd, 1.0f);
    vkCmdSetPrimitiveRestartEnable(cmd, VK_FALSE);
    c.line_stipple_enable(cmd, VK_TRUE);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_LINE_LIST);
    c.line_stipple(cmd, 1, 0x0f0f);
    vkCmdDraw(cmd, 12, 1, 0, 0);
    c.line_stipple(cmd, 3, 0xa5c3);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_LINE_STRIP);
    vkCmdDraw(cmd, 12, 1, 12, 0);
    vkCmdSetPrimitiveRestartEnable(cmd, VK_TRUE);
    c.line_stipple(cmd, 2, 0x33f1);
    vkCmdDrawIndexed(cmd, uint32_t(strip_indices.size()), 1, 0, 0, 0);
    vkCmdSetPrimitiveRestartEnable(cmd, VK_FALSE);
    c.line_mode(cmd, VK_LINE_RASTERIZATION_MODE_BRESENHAM_EXT);
    c.line_stipple(cmd, 2, 0x00ff);
    vkCmdDraw(cmd, 10, 1, 33, 0);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_LINE_LIST);
    c.line_stipple(cmd, 1, 0x5555);
    vkCmdDraw(cmd, 4, 1, 43, 0);
    if (wide) {
      c.line_mode(cmd, VK_LINE_RASTERIZATION_MODE_RECTANGULAR_EXT);
      vkCmdSetLineWidth(cmd, 3.0f);
      vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_LINE_STRIP);
      c.line_stipple(cmd, 2, 0x0ff0);
      vkCmdDraw(cmd, 8, 1, 0, 0);
    }
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// OpenGL's clip-space depth range [-1, 1] (VK_EXT_depth_clip_control), set dynamically,
// with triangles crossing both depth planes (z from -1.3 to 1.3, w = 1): the near plane
// is z = -w and depth is scaled by half the range.
SceneOutput render_depth_clip_negative_one_to_one(GpuContext& ctx) {
  const DynamicState3Commands c(ctx);
  RenderTarget target = create_render_target(ctx, 69, 61, VK_FORMAT_D32_SFLOAT);
  const std::vector<ColorVertex> vertices = random_triangles(5505, 8, -1.3f, 2.6f, 1.0f);
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = zink_like_pipeline(ctx, layout, target);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    set_defaults(c, cmd, target);
    c.negative_one_to_one(cmd, VK_TRUE);
    vkCmdDraw(cmd, 24, 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

}  // namespace

std::vector<Scene> dynamic_state3_scenes() {
  return {
      {"extended_dynamic_state3", "VK_EXT_extended_dynamic_state3 as zink sets it: polygon mode, depth clamp/clip, "
                                  "blend enable/equation/write mask, logic op, colour write enable, samples, sample "
                                  "mask, alpha to coverage/one, line mode and stipple, provoking vertex",
       render_extended_dynamic_state3},
      {"provoking_vertex_last", "flat shading with VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT set dynamically: lists of both "
                                "windings, strips, fans, clipped triangles, polygon mode LINE, lines and line strips",
       render_provoking_vertex_last},
      {"line_stipple", "stippled line lists and strips (with a restart), factors 1-3, rectangular and Bresenham, "
                       "clipped, set dynamically",
       [](GpuContext& ctx) { return render_line_stipple(ctx, false); }},
      {"line_stipple_wide", "the same and a stippled line of width 3 (falls back)",
       [](GpuContext& ctx) { return render_line_stipple(ctx, true); }},
      {"depth_clip_negative_one_to_one", "VK_EXT_depth_clip_control's [-1, 1] clip-space depth set dynamically, both depth planes crossed",
       render_depth_clip_negative_one_to_one},
  };
}

}  // namespace pom::scenes
