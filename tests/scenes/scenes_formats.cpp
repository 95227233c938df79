// Attachment-format scenes: each colour format the layer renders to that no other scene
// uses as a render target (R8G8B8A8 / B8G8R8A8 SRGB, R8, R8G8, R32 / R32G32 / R32G32B32A32
// SFLOAT, R32_UINT, A2B10G10R10), with opaque triangles and then blended (or, for the
// integer format, logic-op) ones over them. The read-back compares each format's own texels.
#include "scene_common.h"

#include <iterator>

#include "uint_output.frag.h"
#include "vertex_color.frag.h"
#include "wide_range_outputs.frag.h"

namespace pom::scenes {

namespace {

// What differs between the format scenes; the drawing is the same for all of them.
struct FormatPass {
  std::vector<VkFormat> formats;
  std::vector<VkClearValue> clears;  // one per attachment
  VkShaderModule fragment = VK_NULL_HANDLE;
  // Per attachment, for the second (translucent) half of the triangles; the first half is opaque.
  std::vector<VkPipelineColorBlendAttachmentState> second_blends;
  bool second_logic_op = false;  // with second_op: a logic op instead of blending
  VkLogicOp second_op = VK_LOGIC_OP_COPY;
  uint32_t seed = 0;
};

SceneOutput render_format_pass(GpuContext& ctx, const FormatPass& pass) {
  const uint32_t width = 64, height = 48;
  MultiRenderTarget target = create_multi_render_target(ctx, width, height, pass.formats);
  std::vector<ColorVertex> vertices = random_triangles(pass.seed, 6, 0.5f, 0.0f, 1.0f);
  const uint32_t opaque_count = static_cast<uint32_t>(vertices.size());
  for (float alpha : {0.3f, 0.75f}) {
    const std::vector<ColorVertex> translucent = random_triangles(pass.seed + uint32_t(alpha * 100), 4, 0.5f, 0.0f, alpha);
    vertices.insert(vertices.end(), translucent.begin(), translucent.end());
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  PipelineBuilder opaque_builder = color_vertex_pipeline(ctx, layout, width, height, pass.fragment);
  PipelineBuilder second_builder = color_vertex_pipeline(ctx, layout, width, height, pass.fragment);
  for (size_t i = 0; i < pass.formats.size(); ++i) {
    opaque_builder.blend(opaque_blend());
    second_builder.blend(pass.second_blends[i]);
  }
  second_builder.logic_op(pass.second_logic_op, pass.second_op).blend_constants(0.25f, 0.5f, 0.75f, 0.6f);
  VkPipeline opaque = opaque_builder.render_pass(target.render_pass).build(ctx);
  VkPipeline second = second_builder.render_pass(target.render_pass).build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target, pass.clears);
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, opaque);
    vkCmdDraw(cmd, opaque_count, 1, 0, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, second);
    vkCmdDraw(cmd, static_cast<uint32_t>(vertices.size()) - opaque_count, 1, opaque_count, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Blending with one op for colour and alpha.
VkPipelineColorBlendAttachmentState blend_with(VkBlendFactor src_color, VkBlendFactor dst_color, VkBlendFactor src_alpha,
                                               VkBlendFactor dst_alpha, VkBlendOp op = VK_BLEND_OP_ADD) {
  return blend_state(src_color, dst_color, op, src_alpha, dst_alpha, op);
}

// sRGB encode on store and decode for blending, on both channel orders; only source-side
// factors (the layer hands destination-dependent factors on sRGB to the driver).
SceneOutput render_format_srgb(GpuContext& ctx) {
  FormatPass pass;
  pass.formats = {VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_B8G8R8A8_SRGB};
  pass.clears = {clear_color(0.2f, 0.5f, 0.8f, 0.5f), clear_color(0.05f, 0.3f, 0.1f, 1.0f)};
  pass.fragment = create_shader(ctx, wide_range_outputs_frag_spv);
  pass.second_blends = {alpha_over_blend(), blend_with(VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_COLOR,
                                                       VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_ONE)};
  pass.seed = 7001;
  return render_format_pass(ctx, pass);
}

// Smooth colour ramps on sRGB targets, then a translucent ramp blended over them
// (SRC_ALPHA / ONE_MINUS_SRC_ALPHA): how vkmark draws into its B8G8R8A8_SRGB swapchain
// (vkmark_6scenes trace). Every encode input between 0 and 1 comes close to some
// rounding boundary of llvmpipe's lp_build_linear_to_srgb (a rational approximation on the
// CPU's rsqrtps; the rounded exact curve differed by 1 LSB in 15% of vkmark's pixels), and
// the blend decodes destination bytes with lp_build_srgb_to_linear's cubic.
SceneOutput render_format_srgb_ramps(GpuContext& ctx) {
  const uint32_t width = 128, height = 96;
  MultiRenderTarget target = create_multi_render_target(ctx, width, height, {VK_FORMAT_B8G8R8A8_SRGB});
  std::vector<ColorVertex> vertices = {
      {-1.0f, -1.0f, 0.5f, 0.0f, 0.0f, 0.02f, 1.0f}, {1.0f, -1.0f, 0.5f, 1.0f, 0.1f, 0.5f, 1.0f},
      {1.0f, 1.0f, 0.5f, 0.6f, 1.0f, 0.0f, 1.0f},   {-1.0f, -1.0f, 0.5f, 0.0f, 0.0f, 0.02f, 1.0f},
      {1.0f, 1.0f, 0.5f, 0.6f, 1.0f, 0.0f, 1.0f},   {-1.0f, 1.0f, 0.5f, 0.003f, 0.4f, 1.0f, 1.0f},
  };
  const uint32_t opaque_count = static_cast<uint32_t>(vertices.size());
  const ColorVertex over[] = {
      {-0.9f, -0.8f, 0.5f, 0.9f, 0.2f, 0.0f, 0.1f}, {0.8f, -0.6f, 0.5f, 0.0f, 0.7f, 0.3f, 0.9f},
      {0.1f, 0.95f, 0.5f, 0.4f, 0.0f, 1.0f, 0.5f},
  };
  vertices.insert(vertices.end(), std::begin(over), std::end(over));
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  PipelineBuilder opaque_builder = color_vertex_pipeline(ctx, layout, width, height);
  PipelineBuilder over_builder = color_vertex_pipeline(ctx, layout, width, height);
  opaque_builder.blend(opaque_blend());
  over_builder.blend(alpha_over_blend());
  VkPipeline opaque = opaque_builder.render_pass(target.render_pass).build(ctx);
  VkPipeline second = over_builder.render_pass(target.render_pass).build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target, {clear_color(0.5f, 0.5f, 0.5f, 1.0f)});
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, opaque);
    vkCmdDraw(cmd, opaque_count, 1, 0, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, second);
    vkCmdDraw(cmd, static_cast<uint32_t>(vertices.size()) - opaque_count, 1, opaque_count, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// One- and two-channel UNORM targets with destination-colour factors and REVERSE_SUBTRACT.
SceneOutput render_format_r8_r8g8(GpuContext& ctx) {
  FormatPass pass;
  pass.formats = {VK_FORMAT_R8_UNORM, VK_FORMAT_R8G8_UNORM};
  pass.clears = {clear_color(0.4f, 0, 0, 0), clear_color(0.7f, 0.2f, 0, 0)};
  pass.fragment = create_shader(ctx, wide_range_outputs_frag_spv);
  pass.second_blends = {blend_with(VK_BLEND_FACTOR_DST_COLOR, VK_BLEND_FACTOR_SRC_COLOR, VK_BLEND_FACTOR_ONE,
                                   VK_BLEND_FACTOR_ZERO),
                        blend_with(VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR, VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_ONE,
                                   VK_BLEND_FACTOR_ZERO, VK_BLEND_OP_REVERSE_SUBTRACT)};
  pass.seed = 7002;
  return render_format_pass(ctx, pass);
}

// The three 32-bit float formats and R16G16B16A16_SFLOAT at once, fed by the four outputs
// of wide_range_outputs.frag (values below 0 and above 1 stay), blended in fp32.
SceneOutput render_format_float(GpuContext& ctx) {
  FormatPass pass;
  pass.formats = {VK_FORMAT_R32_SFLOAT, VK_FORMAT_R32G32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT,
                  VK_FORMAT_R16G16B16A16_SFLOAT};
  pass.clears = {clear_color(-0.5f, 0, 0, 0), clear_color(1.5f, 0.25f, 0, 0), clear_color(0.1f, -2.0f, 3.0f, 0.5f),
                 clear_color(65504.0f, -1.0f, 0.001f, 0.5f)};
  pass.fragment = create_shader(ctx, wide_range_outputs_frag_spv);
  pass.second_blends = {blend_with(VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ONE),
                        alpha_over_blend(),
                        blend_with(VK_BLEND_FACTOR_DST_COLOR, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
                                   VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA, VK_BLEND_FACTOR_ONE, VK_BLEND_OP_SUBTRACT),
                        blend_with(VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_CONSTANT_COLOR, VK_BLEND_FACTOR_ONE,
                                   VK_BLEND_FACTOR_ONE, VK_BLEND_OP_MAX)};
  pass.seed = 7003;
  return render_format_pass(ctx, pass);
}

// An integer target written by an integer output (no blending on integer formats) beside
// an R8G8B8A8_UNORM one, then XOR logic ops over both.
SceneOutput render_format_r32_uint(GpuContext& ctx) {
  require_feature(device_features(ctx).logicOp, "logicOp");
  FormatPass pass;
  pass.formats = {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R32_UINT};
  VkClearValue integer_clear{};
  integer_clear.color.uint32[0] = 0xA5C3F00Fu;
  pass.clears = {clear_color(0.3f, 0.2f, 0.1f, 1.0f), integer_clear};
  pass.fragment = create_shader(ctx, uint_output_frag_spv);
  pass.second_blends = {opaque_blend(), opaque_blend()};
  pass.second_logic_op = true;
  pass.second_op = VK_LOGIC_OP_XOR;
  pass.seed = 7004;
  return render_format_pass(ctx, pass);
}

// 10-bit colour with 2-bit alpha: destination alpha takes only four values.
SceneOutput render_format_a2b10g10r10(GpuContext& ctx) {
  FormatPass pass;
  pass.formats = {VK_FORMAT_A2B10G10R10_UNORM_PACK32};
  pass.clears = {clear_color(0.3f, 0.6f, 0.9f, 0.4f)};
  pass.fragment = create_shader(ctx, wide_range_outputs_frag_spv);
  VkPipelineColorBlendAttachmentState blend = blend_with(VK_BLEND_FACTOR_DST_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
                                                         VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA);
  blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  pass.second_blends = {blend};
  pass.seed = 7005;
  return render_format_pass(ctx, pass);
}

// A lone B8G8R8A8_UNORM target without depth/stencil, opaque then alpha-over triangles:
// the framebuffer llvmpipe may draw on its linear path (issue 16 item 1: the fuzzer found
// whole regions differing), which the layer hands to the driver (kExpectedFallbacks).
SceneOutput render_format_b8g8r8a8_alone(GpuContext& ctx) {
  FormatPass pass;
  pass.formats = {VK_FORMAT_B8G8R8A8_UNORM};
  pass.clears = {clear_color(0.1f, 0.6f, 0.3f, 0.8f)};
  pass.fragment = create_shader(ctx, vertex_color_frag_spv);
  pass.second_blends = {alpha_over_blend()};
  pass.seed = 7089;
  return render_format_pass(ctx, pass);
}

}  // namespace

std::vector<Scene> format_scenes() {
  return {
      {"format_srgb", "R8G8B8A8_SRGB + B8G8R8A8_SRGB render targets, blending in linear space, independent blend",
       render_format_srgb},
      {"format_srgb_ramps", "smooth colour ramps on B8G8R8A8_SRGB, alpha-over blended ramps on top (vkmark)",
       render_format_srgb_ramps},
      {"format_r8_r8g8", "R8_UNORM + R8G8_UNORM render targets, destination-colour factors, REVERSE_SUBTRACT",
       render_format_r8_r8g8},
      {"format_float", "R32_SFLOAT, R32G32_SFLOAT, R32G32B32A32_SFLOAT, R16G16B16A16_SFLOAT render targets "
                       "(four outputs, values outside [0,1]), float blending",
       render_format_float},
      {"format_r32_uint", "R32_UINT render target (beside RGBA8) with an integer fragment output, XOR logic op",
       render_format_r32_uint},
      {"format_a2b10g10r10", "A2B10G10R10_UNORM_PACK32 render target, 2-bit destination alpha, write mask",
       render_format_a2b10g10r10},
      {"format_b8g8r8a8_alone", "a lone B8G8R8A8_UNORM target without depth/stencil, opaque and alpha-over "
                                "triangles (llvmpipe's linear path: goes to the driver)",
       render_format_b8g8r8a8_alone},
  };
}

}  // namespace pom::scenes
