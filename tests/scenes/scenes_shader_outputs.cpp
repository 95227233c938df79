// Fragment-output scenes: pipelines without a fragment shader (a shadow-map pass without
// colour attachments, then a depth and stencil pass beside a colour attachment with write
// mask 0), fragment shaders without a colour output for some attachments (only location
// 1, only an integer output), blending and a logic op beside them,
// and a fragment shader writing gl_SampleMask (one sample: without bit 0 the fragment is
// dropped). An attachment without an output must have write mask 0 to be rendered by the
// layer (lavapipe writes undefined values into it otherwise). Also two fragment-shader
// modes of their own: early fragment tests, and interpolateAtCentroid.
#include "scene_common.h"

#include "centroid_color.frag.h"
#include "early_discard.frag.h"
#include "early_tests.frag.h"
#include "location1_only.frag.h"
#include "pos_color.vert.h"
#include "sample_mask.frag.h"
#include "uint_only.frag.h"

namespace pom::scenes {

namespace {

// ColorVertex data through pos_color.vert and no fragment shader.
PipelineBuilder vertex_only_pipeline(GpuContext& ctx, VkPipelineLayout layout, uint32_t width, uint32_t height) {
  PipelineBuilder builder(layout, create_shader(ctx, pos_color_vert_spv), VK_NULL_HANDLE);
  builder.vertex_binding(0, sizeof(ColorVertex))
      .vertex_attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(ColorVertex, x))
      .vertex_attribute(1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(ColorVertex, r))
      .viewport(width, height);
  return builder;
}

// One D24_UNORM_S8_UINT image through three dynamic-rendering passes:
//  1. a shadow-map pass: depth only, no colour attachment, no fragment shader;
//  2. no fragment shader beside an RGBA8 attachment (write mask 0): depth LESS_OR_EQUAL
//     tested and written, stencil counting the passing fragments;
//  3. the colour pass over the same triangles with an EQUAL depth test, painting where
//     the stencil count is 1.
// Depth and stencil are compared bit for bit, the colours show the counts.
SceneOutput render_no_fragment_shader(GpuContext& ctx) {
  const uint32_t width = 64, height = 64;
  const VkFormat ds_format = VK_FORMAT_D24_UNORM_S8_UINT;
  Image color = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height);
  Image depth = create_depth_target(ctx, ds_format, width, height);

  std::vector<ColorVertex> vertices = random_triangles(4711, 12, 0.0f, 1.0f, 1.0f);  // 0-35
  const std::vector<ColorVertex> second = random_triangles(815, 8, 0.0f, 1.0f, 1.0f);  // 36-59
  vertices.insert(vertices.end(), second.begin(), second.end());
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline shadow = vertex_only_pipeline(ctx, layout, width, height)
                          .depth(true, true, VK_COMPARE_OP_LESS)
                          .dynamic_rendering({}, ds_format, ds_format)
                          .build(ctx);
  const VkStencilOpState count{VK_STENCIL_OP_KEEP, VK_STENCIL_OP_INCREMENT_AND_WRAP, VK_STENCIL_OP_KEEP,
                               VK_COMPARE_OP_ALWAYS, 0xFF, 0xFF, 0};
  VkPipelineColorBlendAttachmentState no_color = opaque_blend();
  no_color.colorWriteMask = 0;
  VkPipeline counting = vertex_only_pipeline(ctx, layout, width, height)
                            .depth(true, true, VK_COMPARE_OP_LESS_OR_EQUAL)
                            .stencil(count, count)
                            .blend(no_color)
                            .dynamic_rendering({VK_FORMAT_R8G8B8A8_UNORM}, ds_format, ds_format)
                            .build(ctx);
  const VkStencilOpState once{VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_EQUAL,
                              0xFF, 0, 1};
  VkPipeline shade = color_vertex_pipeline(ctx, layout, width, height)
                         .depth(true, false, VK_COMPARE_OP_EQUAL)
                         .stencil(once, once)
                         .dynamic_rendering({VK_FORMAT_R8G8B8A8_UNORM}, ds_format, ds_format)
                         .build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    transition_image(cmd, color,
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT});
    transition_image(cmd, depth,
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
    const VkRect2D full{{0, 0}, {width, height}};
    bind_vertex_buffer(cmd, vertex_buffer);

    VkRenderingAttachmentInfo ds = rendering_attachment(depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                                                        VK_ATTACHMENT_LOAD_OP_CLEAR, clear_depth_stencil(0.9f, 0));
    begin_rendering(cmd, full, {}, &ds, &ds);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, shadow);
    vkCmdDraw(cmd, 36, 1, 0, 0);
    vkCmdEndRendering(cmd);
    attachment_writes_before_loads(cmd);

    VkRenderingAttachmentInfo color_attachment = rendering_attachment(
        color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_CLEAR, clear_color(0.1f, 0.2f, 0.3f, 1));
    ds.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    begin_rendering(cmd, full, {color_attachment}, &ds, &ds);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, counting);
    vkCmdDraw(cmd, 60, 1, 0, 0);
    vkCmdEndRendering(cmd);
    attachment_writes_before_loads(cmd);

    color_attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    begin_rendering(cmd, full, {color_attachment}, &ds, &ds);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, shade);
    vkCmdDraw(cmd, 60, 1, 0, 0);
    vkCmdEndRendering(cmd);
  });
  SceneOutput output;
  output.colors.push_back(read_color(ctx, color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL));
  output.depth_stencil = read_depth_stencil(ctx, depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  return output;
}

// Attachments R32_UINT, RGBA8, RGBA8 in one render pass; an attachment the shader has no
// output for has write mask 0 (lavapipe writes undefined values otherwise: scene
// color_without_output):
//  1. only location 1 written, opaque: attachments 0 and 2 keep their clears;
//  2. the same shader with attachment 1 blended "over";
//  3. only an integer output at location 0: attachments 1 and 2 keep their colours;
//  4. the integer shader with logic op OR (on the attachment it writes).
SceneOutput render_partial_color_outputs(GpuContext& ctx) {
  require_feature(device_features(ctx).logicOp, "logicOp");
  const uint32_t width = 64, height = 48;
  const std::vector<VkFormat> formats = {VK_FORMAT_R32_UINT, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM};
  MultiRenderTarget target = create_multi_render_target(ctx, width, height, formats);
  std::vector<ColorVertex> vertices = random_triangles(9001, 6, 0.5f, 0.0f, 1.0f);  // 0-17
  for (uint32_t seed : {9002u, 9003u, 9004u}) {                                      // 18-29, 30-41, 42-53
    const std::vector<ColorVertex> more = random_triangles(seed, 4, 0.5f, 0.0f, 0.6f);
    vertices.insert(vertices.end(), more.begin(), more.end());
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkShaderModule location1 = create_shader(ctx, location1_only_frag_spv);
  VkShaderModule uint_only = create_shader(ctx, uint_only_frag_spv);
  VkPipelineColorBlendAttachmentState masked = opaque_blend();
  masked.colorWriteMask = 0;
  auto pipeline = [&](VkShaderModule fragment, std::vector<VkPipelineColorBlendAttachmentState> blends,
                      bool logic_op) {
    PipelineBuilder builder = color_vertex_pipeline(ctx, layout, width, height, fragment);
    for (const VkPipelineColorBlendAttachmentState& b : blends) builder.blend(b);
    builder.logic_op(logic_op, VK_LOGIC_OP_OR);
    return builder.render_pass(target.render_pass).build(ctx);
  };
  VkPipeline opaque = pipeline(location1, {masked, opaque_blend(), masked}, false);
  VkPipeline blended = pipeline(location1, {masked, alpha_over_blend(), masked}, false);
  VkPipeline integer = pipeline(uint_only, {opaque_blend(), masked, masked}, false);
  VkPipeline integer_or = pipeline(uint_only, {opaque_blend(), masked, masked}, true);

  VkClearValue integer_clear{};
  integer_clear.color.uint32[0] = 0x0F0F5AA5u;
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target,
                      {integer_clear, clear_color(0.3f, 0.2f, 0.1f, 1.0f), clear_color(0.8f, 0.6f, 0.4f, 1.0f)});
    bind_vertex_buffer(cmd, vertex_buffer);
    const VkPipeline order[4] = {opaque, blended, integer, integer_or};
    const uint32_t first[4] = {0, 18, 30, 42}, count[4] = {18, 12, 12, 12};
    for (int k = 0; k < 4; ++k) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, order[k]);
      vkCmdDraw(cmd, count[k], 1, first[k], 0);
    }
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// A colour attachment without a fragment shader output and write mask RGBA: lavapipe
// writes undefined values there, which the layer cannot know, so the pass goes to the
// driver (kExpectedFallbacks). Only attachment 0 (the output) is compared.
SceneOutput render_color_without_output(GpuContext& ctx) {
  const uint32_t width = 48, height = 32;
  MultiRenderTarget target =
      create_multi_render_target(ctx, width, height, {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM});
  std::vector<ColorVertex> vertices = random_triangles(9100, 6, 0.5f, 0.0f, 1.0f);
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height, create_shader(ctx, location1_only_frag_spv))
                            .blend(opaque_blend())
                            .blend(opaque_blend())
                            .render_pass(target.render_pass)
                            .build(ctx);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target, {clear_color(0.3f, 0.2f, 0.1f, 1.0f), clear_color(0.8f, 0.6f, 0.4f, 1.0f)});
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdDraw(cmd, static_cast<uint32_t>(vertices.size()), 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  SceneOutput all = read_target(ctx, target);
  SceneOutput output;
  output.colors.push_back(all.colors[1]);
  return output;
}

// One draw of random opaque triangles (random_triangles(seed, count, ...), depth in
// [0, 1]) with depth tested by `op` and written.
struct DepthTestedDraw {
  uint32_t seed;
  int count;
  VkCompareOp op = VK_COMPARE_OP_LESS;
};

// The draws in order through `fragment`, each with its own pipeline, with `stencil` (both
// faces) when given: the scenes below differ only in their fragment shader, target and
// draws.
SceneOutput render_depth_tested_draws(GpuContext& ctx, uint32_t width, uint32_t height, VkFormat depth_format,
                                      VkShaderModule fragment, const std::vector<DepthTestedDraw>& draws,
                                      const VkStencilOpState* stencil = nullptr) {
  RenderTarget target = create_render_target(ctx, width, height, depth_format);
  std::vector<ColorVertex> vertices;
  std::vector<uint32_t> first;
  for (const DepthTestedDraw& d : draws) {
    first.push_back(static_cast<uint32_t>(vertices.size()));
    const std::vector<ColorVertex> more = random_triangles(d.seed, d.count, 0.0f, 1.0f, 1.0f);
    vertices.insert(vertices.end(), more.begin(), more.end());
  }
  first.push_back(static_cast<uint32_t>(vertices.size()));
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  std::vector<VkPipeline> pipelines;
  for (const DepthTestedDraw& d : draws) {
    PipelineBuilder builder = color_vertex_pipeline(ctx, layout, width, height, fragment);
    builder.depth(true, true, d.op);
    if (stencil) builder.stencil(*stencil, *stencil);
    pipelines.push_back(builder.render_pass(target.render_pass).build(ctx));
  }
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    bind_vertex_buffer(cmd, vertex_buffer);
    for (size_t k = 0; k < draws.size(); ++k) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines[k]);
      vkCmdDraw(cmd, first[k + 1] - first[k], 1, first[k], 0);
    }
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// gl_SampleMask written without bit 0 on a pattern of pixels, over a D32 depth test:
// those fragments leave colour and depth as they were.
SceneOutput render_sample_mask_output(GpuContext& ctx) {
  return render_depth_tested_draws(ctx, 64, 48, VK_FORMAT_D32_SFLOAT, create_shader(ctx, sample_mask_frag_spv),
                                   {{6061, 14}});
}

// A fragment shader with EarlyFragmentTests (issue 16 item 3) over depth compare ops
// GREATER, LESS and NOT_EQUAL with depth writes, and a stencil count beside them: the
// tests and writes happen before the shader, whose colour every surviving fragment writes.
SceneOutput render_early_fragment_tests(GpuContext& ctx) {
  const VkStencilOpState count{VK_STENCIL_OP_KEEP, VK_STENCIL_OP_INCREMENT_AND_CLAMP, VK_STENCIL_OP_KEEP,
                               VK_COMPARE_OP_ALWAYS, 0xFF, 0xFF, 0};
  return render_depth_tested_draws(
      ctx, 61, 45, VK_FORMAT_D24_UNORM_S8_UINT, create_shader(ctx, early_tests_frag_spv),
      {{7301, 10, VK_COMPARE_OP_GREATER}, {7302, 10, VK_COMPARE_OP_LESS}, {7303, 10, VK_COMPARE_OP_NOT_EQUAL}}, &count);
}

// EarlyFragmentTests with a discard: lavapipe has written depth and stencil of the
// discarded fragments before the shader ran; the machine tests after shading, so the pass
// goes to the driver (kExpectedFallbacks).
SceneOutput render_early_fragment_tests_discard(GpuContext& ctx) {
  return render_depth_tested_draws(ctx, 48, 40, VK_FORMAT_D24_UNORM_S8_UINT,
                                   create_shader(ctx, early_discard_frag_spv), {{7311, 12}});
}

// interpolateAtCentroid in the fragment shader (issue 16 item 4; one sample: the
// centroid is the pixel centre), on triangles partly covering pixels, with a depth test.
SceneOutput render_interpolate_at_centroid(GpuContext& ctx) {
  require_feature(device_features(ctx).sampleRateShading, "sampleRateShading");  // InterpolationFunction
  return render_depth_tested_draws(ctx, 53, 39, VK_FORMAT_D32_SFLOAT, create_shader(ctx, centroid_color_frag_spv),
                                   {{7401, 16}});
}

}  // namespace

std::vector<Scene> shader_output_scenes() {
  return {
      {"no_fragment_shader", "pipelines without a fragment shader: a D24S8 shadow-map pass without colour "
                             "attachments, a depth and stencil pass beside a colour attachment with write mask 0, "
                             "then a colour pass testing the result",
       render_no_fragment_shader},
      {"partial_color_outputs", "fragment shaders without an output for some attachments (only location 1, only "
                                "an integer output at location 0), blending and a logic op on those attachments",
       render_partial_color_outputs},
      {"color_without_output", "a colour attachment without a fragment shader output and a non-zero write mask "
                               "(undefined values: goes to the driver)",
       render_color_without_output},
      {"sample_mask_output", "a fragment shader writing gl_SampleMask without bit 0 on a pixel pattern (one sample): "
                             "those fragments leave colour and depth",
       render_sample_mask_output},
      {"early_fragment_tests", "a fragment shader with EarlyFragmentTests over depth GREATER, LESS and NOT_EQUAL "
                               "with writes and a stencil count (D24S8)",
       render_early_fragment_tests},
      {"early_fragment_tests_discard", "EarlyFragmentTests with a discard on a pixel pattern (depth and stencil "
                                       "written before the shader: goes to the driver)",
       render_early_fragment_tests_discard},
      {"interpolate_at_centroid", "a fragment shader calling interpolateAtCentroid (one sample) over a depth test",
       render_interpolate_at_centroid},
  };
}

}  // namespace pom::scenes
