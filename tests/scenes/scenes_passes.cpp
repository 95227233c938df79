// Render-pass structure scenes: load, clear and store ops across a sequence of passes on the
// same images (render areas smaller than the image, a stencil cleared inside a loaded depth
// attachment, STORE_OP_NONE on an attachment the pass only reads, a scratch attachment that
// is neither loaded nor stored), dynamic rendering with three colour attachments of
// different formats plus separate depth and stencil attachments of one image, passes
// without colour attachments (a depth prepass, a stencil-only pass), and passes without
// draws.
#include "scene_common.h"

#include "mrt.frag.h"
#include "no_output.frag.h"
#include "wide_range_outputs.frag.h"

namespace pom::scenes {

namespace {

// `clears` must outlive the returned structure, which points into it.
VkRenderPassBeginInfo begin_info(VkRenderPass render_pass, VkFramebuffer framebuffer, VkRect2D area,
                                 const std::vector<VkClearValue>& clears) {
  VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  info.renderPass = render_pass;
  info.framebuffer = framebuffer;
  info.renderArea = area;
  info.clearValueCount = static_cast<uint32_t>(clears.size());
  info.pClearValues = clears.data();
  return info;
}

// Three passes on one colour image and one D32_SFLOAT_S8_UINT image:
//  1. everything cleared and stored over the whole image, plus a scratch colour attachment
//     with DONT_CARE load and store (never read back); triangles count into the stencil;
//  2. colour and depth loaded, stencil cleared to 5, inside a smaller render area;
//  3. colour cleared inside another render area overlapping the second, depth loaded, only
//     tested, and not stored (STORE_OP_NONE), stencil loaded and stored.
// Draws stay inside each render area through the dynamic scissor.
SceneOutput render_load_store_ops(GpuContext& ctx) {
  const uint32_t width = 72, height = 56;
  const VkFormat depth_format = VK_FORMAT_D32_SFLOAT_S8_UINT;
  Image color = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height);
  Image scratch = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height);
  Image depth = create_depth_target(ctx, depth_format, width, height);

  AttachmentDesc color_clear;
  AttachmentDesc scratch_desc;
  scratch_desc.load_op = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  scratch_desc.store_op = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  AttachmentDesc depth_clear;
  depth_clear.format = depth_format;
  depth_clear.stencil_load_op = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth_clear.stencil_store_op = VK_ATTACHMENT_STORE_OP_STORE;
  depth_clear.final_layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  VkRenderPass first_pass = RenderPassBuilder().color(color_clear).color(scratch_desc).depth(depth_clear).build(ctx);

  AttachmentDesc color_load = color_clear;
  color_load.load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
  color_load.initial_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  AttachmentDesc depth_load_stencil_clear = depth_clear;
  depth_load_stencil_clear.load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
  depth_load_stencil_clear.initial_layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  VkRenderPass second_pass = RenderPassBuilder().color(color_load).depth(depth_load_stencil_clear).build(ctx);

  AttachmentDesc color_clear_again = color_load;
  color_clear_again.load_op = VK_ATTACHMENT_LOAD_OP_CLEAR;
  AttachmentDesc depth_read_only = depth_load_stencil_clear;
  depth_read_only.store_op = VK_ATTACHMENT_STORE_OP_NONE;
  depth_read_only.stencil_load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
  VkRenderPass third_pass = RenderPassBuilder().color(color_clear_again).depth(depth_read_only).build(ctx);

  VkFramebuffer first_framebuffer =
      create_framebuffer(ctx, first_pass, {color.view, scratch.view, depth.view}, width, height);
  VkFramebuffer second_framebuffer = create_framebuffer(ctx, second_pass, {color.view, depth.view}, width, height);
  VkFramebuffer third_framebuffer = create_framebuffer(ctx, third_pass, {color.view, depth.view}, width, height);

  std::vector<ColorVertex> vertices = random_triangles(9119, 8, 0.1f, 0.8f, 1.0f);  // 0-23
  const std::vector<ColorVertex> more = random_triangles(9229, 8, 0.0f, 1.0f, 0.6f);  // 24-47
  vertices.insert(vertices.end(), more.begin(), more.end());
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  const VkStencilOpState count{VK_STENCIL_OP_KEEP, VK_STENCIL_OP_INCREMENT_AND_CLAMP, VK_STENCIL_OP_DECREMENT_AND_WRAP,
                               VK_COMPARE_OP_ALWAYS, 0xFF, 0xFF, 0};
  const VkStencilOpState below_five{VK_STENCIL_OP_INVERT, VK_STENCIL_OP_INCREMENT_AND_WRAP, VK_STENCIL_OP_ZERO,
                                    VK_COMPARE_OP_GREATER, 0xFF, 0xFF, 5};
  VkPipeline first_pipeline = color_vertex_pipeline(ctx, layout, width, height, create_shader(ctx, mrt_frag_spv))
                                  .blend(opaque_blend())
                                  .blend(opaque_blend())
                                  .depth(true, true, VK_COMPARE_OP_LESS)
                                  .stencil(count, count)
                                  .dynamic_state(VK_DYNAMIC_STATE_SCISSOR)
                                  .render_pass(first_pass)
                                  .build(ctx);
  VkPipeline loaded_pipeline = color_vertex_pipeline(ctx, layout, width, height)
                                   .blend(alpha_over_blend())
                                   .depth(true, true, VK_COMPARE_OP_LESS)
                                   .stencil(count, count)
                                   .dynamic_state(VK_DYNAMIC_STATE_SCISSOR)
                                   .render_pass(second_pass)
                                   .build(ctx);
  VkPipeline read_only_pipeline = color_vertex_pipeline(ctx, layout, width, height)
                                      .depth(true, false, VK_COMPARE_OP_LESS)
                                      .stencil(below_five, below_five)
                                      .dynamic_state(VK_DYNAMIC_STATE_SCISSOR)
                                      .render_pass(third_pass)
                                      .build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    bind_vertex_buffer(cmd, vertex_buffer);
    const VkRect2D full{{0, 0}, {width, height}};
    const std::vector<VkClearValue> first_clears = {clear_color(0.2f, 0.1f, 0.3f, 1.0f), clear_color(0, 0, 0, 0),
                                                    clear_depth_stencil(0.8f, 2)};
    VkRenderPassBeginInfo begin = begin_info(first_pass, first_framebuffer, full, first_clears);
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, first_pipeline);
    vkCmdSetScissor(cmd, 0, 1, &full);
    vkCmdDraw(cmd, 24, 1, 0, 0);
    vkCmdEndRenderPass(cmd);

    const VkRect2D second_area{{10, 6}, {40, 30}};
    const std::vector<VkClearValue> second_clears = {clear_color(0, 0, 0, 0), clear_depth_stencil(0.0f, 5)};
    begin = begin_info(second_pass, second_framebuffer, second_area, second_clears);
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, loaded_pipeline);
    vkCmdSetScissor(cmd, 0, 1, &second_area);
    vkCmdDraw(cmd, 24, 1, 24, 0);
    vkCmdEndRenderPass(cmd);

    const VkRect2D third_area{{30, 20}, {38, 32}};
    const std::vector<VkClearValue> third_clears = {clear_color(0.7f, 0.75f, 0.2f, 1.0f), clear_depth_stencil(0.0f, 0)};
    begin = begin_info(third_pass, third_framebuffer, third_area, third_clears);
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, read_only_pipeline);
    vkCmdSetScissor(cmd, 0, 1, &third_area);
    vkCmdDraw(cmd, 48, 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  SceneOutput output;
  output.colors.push_back(read_color(ctx, color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL));
  output.depth_stencil = read_depth_stencil(ctx, depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  return output;
}

// Passes without draws, which are their begin and end alone (the driver's replay of them is
// the whole pass): 1. colour and D24S8 cleared over the whole image, nothing drawn; 2. both
// loaded, triangles drawn with a depth test; 3. colour cleared inside a smaller render
// area, depth and stencil loaded and stored, nothing drawn; 4. colour loaded, blended
// triangles over everything.
SceneOutput render_passes_without_draws(GpuContext& ctx) {
  const uint32_t width = 66, height = 50;
  const VkFormat depth_format = VK_FORMAT_D24_UNORM_S8_UINT;
  Image color = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height);
  Image depth = create_depth_target(ctx, depth_format, width, height);

  AttachmentDesc color_clear;
  AttachmentDesc depth_clear;
  depth_clear.format = depth_format;
  depth_clear.stencil_load_op = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth_clear.stencil_store_op = VK_ATTACHMENT_STORE_OP_STORE;
  depth_clear.final_layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  VkRenderPass clear_pass = RenderPassBuilder().color(color_clear).depth(depth_clear).build(ctx);
  AttachmentDesc color_load = color_clear;
  color_load.load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
  color_load.initial_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  AttachmentDesc depth_load = depth_clear;
  depth_load.load_op = depth_load.stencil_load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
  depth_load.initial_layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  VkRenderPass load_pass = RenderPassBuilder().color(color_load).depth(depth_load).build(ctx);
  AttachmentDesc color_clear_loaded = color_load;
  color_clear_loaded.load_op = VK_ATTACHMENT_LOAD_OP_CLEAR;
  VkRenderPass partial_clear_pass = RenderPassBuilder().color(color_clear_loaded).depth(depth_load).build(ctx);
  VkFramebuffer clear_framebuffer = create_framebuffer(ctx, clear_pass, {color.view, depth.view}, width, height);
  VkFramebuffer load_framebuffer = create_framebuffer(ctx, load_pass, {color.view, depth.view}, width, height);
  VkFramebuffer partial_framebuffer =
      create_framebuffer(ctx, partial_clear_pass, {color.view, depth.view}, width, height);

  std::vector<ColorVertex> vertices = random_triangles(9337, 8, 0.2f, 0.9f, 1.0f);  // 0-23
  const std::vector<ColorVertex> more = random_triangles(9441, 6, 0.0f, 1.0f, 0.5f);  // 24-41
  vertices.insert(vertices.end(), more.begin(), more.end());
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline depth_tested = color_vertex_pipeline(ctx, layout, width, height)
                                .depth(true, true, VK_COMPARE_OP_LESS)
                                .render_pass(load_pass)
                                .build(ctx);
  VkPipeline blended =
      color_vertex_pipeline(ctx, layout, width, height).blend(alpha_over_blend()).render_pass(load_pass).build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    bind_vertex_buffer(cmd, vertex_buffer);
    const VkRect2D full{{0, 0}, {width, height}};
    const std::vector<VkClearValue> clears = {clear_color(0.3f, 0.6f, 0.1f, 1.0f), clear_depth_stencil(0.7f, 9)};
    VkRenderPassBeginInfo begin = begin_info(clear_pass, clear_framebuffer, full, clears);
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdEndRenderPass(cmd);

    begin = begin_info(load_pass, load_framebuffer, full, clears);
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depth_tested);
    vkCmdDraw(cmd, 24, 1, 0, 0);
    vkCmdEndRenderPass(cmd);

    const std::vector<VkClearValue> partial_clears = {clear_color(0.9f, 0.1f, 0.5f, 1.0f), clear_depth_stencil(0, 0)};
    begin = begin_info(partial_clear_pass, partial_framebuffer, {{12, 8}, {30, 20}}, partial_clears);
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdEndRenderPass(cmd);

    begin = begin_info(load_pass, load_framebuffer, full, clears);
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, blended);
    vkCmdDraw(cmd, 18, 1, 24, 0);
    vkCmdEndRenderPass(cmd);
  });
  SceneOutput output;
  output.colors.push_back(read_color(ctx, color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL));
  output.depth_stencil = read_depth_stencil(ctx, depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  return output;
}

// vkCmdBeginRendering with R8G8B8A8_UNORM, R16G16B16A16_SFLOAT and R8G8_UNORM colour
// attachments and one D24_UNORM_S8_UINT image as both the depth and the stencil attachment:
// the first instance clears everything and draws (stencil REPLACE), the second loads
// everything over a smaller render area and blends where the stencil EQUALs 1.
SceneOutput render_dynamic_rendering_mrt(GpuContext& ctx) {
  const uint32_t width = 64, height = 48;
  const std::vector<VkFormat> color_formats = {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R16G16B16A16_SFLOAT,
                                               VK_FORMAT_R8G8_UNORM};
  const VkFormat depth_format = VK_FORMAT_D24_UNORM_S8_UINT;
  std::vector<Image> colors;
  for (VkFormat format : color_formats) colors.push_back(create_color_target(ctx, format, width, height));
  Image depth = create_depth_target(ctx, depth_format, width, height);

  std::vector<ColorVertex> vertices = random_triangles(4321, 8, 0.0f, 1.0f, 1.0f);  // 0-23
  const std::vector<ColorVertex> blended = random_triangles(1234, 6, 0.0f, 0.5f, 0.5f);  // 24-41
  vertices.insert(vertices.end(), blended.begin(), blended.end());
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkShaderModule fragment = create_shader(ctx, wide_range_outputs_frag_spv);
  auto pipeline = [&](const VkPipelineColorBlendAttachmentState& blend, const VkStencilOpState& stencil) {
    PipelineBuilder builder = color_vertex_pipeline(ctx, layout, width, height, fragment);
    for (size_t i = 0; i < color_formats.size(); ++i) builder.blend(blend);
    return builder.depth(true, true, VK_COMPARE_OP_LESS_OR_EQUAL)
        .stencil(stencil, stencil)
        .dynamic_state(VK_DYNAMIC_STATE_SCISSOR)
        .dynamic_rendering(color_formats, depth_format, depth_format)
        .build(ctx);
  };
  const VkStencilOpState mark{VK_STENCIL_OP_KEEP, VK_STENCIL_OP_REPLACE, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_ALWAYS,
                              0xFF, 0xFF, 1};
  const VkStencilOpState marked_only{VK_STENCIL_OP_KEEP, VK_STENCIL_OP_INCREMENT_AND_CLAMP, VK_STENCIL_OP_KEEP,
                                     VK_COMPARE_OP_EQUAL, 0xFF, 0xFF, 1};
  VkPipeline first = pipeline(opaque_blend(), mark);
  VkPipeline second = pipeline(alpha_over_blend(), marked_only);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    for (const Image& image : colors)
      transition_image(cmd, image,
                       {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                        VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT});
    transition_image(cmd, depth,
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
    const VkClearValue color_clears[3] = {clear_color(0.1f, 0.2f, 0.3f, 1.0f), clear_color(-1.0f, 0.5f, 2.5f, 0.25f),
                                          clear_color(0.6f, 0.4f, 0, 0)};
    std::vector<VkRenderingAttachmentInfo> color_attachments;
    for (size_t i = 0; i < colors.size(); ++i)
      color_attachments.push_back(rendering_attachment(colors[i], VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                                       VK_ATTACHMENT_LOAD_OP_CLEAR, color_clears[i]));
    VkRenderingAttachmentInfo depth_stencil = rendering_attachment(
        depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_CLEAR, clear_depth_stencil(1.0f, 0));
    const VkRect2D full{{0, 0}, {width, height}};
    begin_rendering(cmd, full, color_attachments, &depth_stencil, &depth_stencil);
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, first);
    vkCmdSetScissor(cmd, 0, 1, &full);
    vkCmdDraw(cmd, 24, 1, 0, 0);
    vkCmdEndRendering(cmd);

    attachment_writes_before_loads(cmd);  // the first instance's writes before the second's loads

    for (VkRenderingAttachmentInfo& attachment : color_attachments) attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    depth_stencil.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    const VkRect2D inner{{7, 5}, {45, 33}};
    begin_rendering(cmd, inner, color_attachments, &depth_stencil, &depth_stencil);
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, second);
    vkCmdSetScissor(cmd, 0, 1, &inner);
    vkCmdDraw(cmd, 18, 1, 24, 0);
    vkCmdEndRendering(cmd);
  });
  SceneOutput output;
  for (size_t i = 0; i < colors.size(); ++i)
    output.colors.push_back(
        read_color(ctx, colors[i], VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, "target" + std::to_string(i)));
  output.depth_stencil = read_depth_stencil(ctx, depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  return output;
}


// Passes without colour attachments: a depth prepass into D32_SFLOAT (a fragment shader
// without outputs), then a colour pass over the same triangles with an EQUAL depth test and
// no depth writes; a stencil-only pass into S8_UINT counting overlaps (a fragment shader
// whose colour output goes nowhere), then a colour pass painting where the count is 1 and
// where it is 2. The stencil counts show in the colours, the prepass in the depth image.
SceneOutput render_depth_only_pass(GpuContext& ctx) {
  const uint32_t width = 64, height = 64;
  Image color = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height);
  Image depth = create_depth_target(ctx, VK_FORMAT_D32_SFLOAT, width, height);
  Image stencil = create_depth_target(ctx, VK_FORMAT_S8_UINT, width, height);

  std::vector<ColorVertex> vertices = random_triangles(2024, 10, 0.0f, 1.0f, 1.0f);  // 0-29
  const std::vector<ColorVertex> counted = random_triangles(77, 5, 0.0f, 1.0f, 1.0f);  // 30-44
  vertices.insert(vertices.end(), counted.begin(), counted.end());
  const float once[4] = {0.9f, 0.8f, 0.2f, 1.0f}, twice[4] = {0.2f, 0.9f, 0.9f, 1.0f};
  add_rectangle(vertices, -1, -1, 1, 1, 0.5f, once);   // 45-50
  add_rectangle(vertices, -1, -1, 1, 1, 0.5f, twice);  // 51-56
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkShaderModule no_output = create_shader(ctx, no_output_frag_spv);
  VkPipeline prepass = color_vertex_pipeline(ctx, layout, width, height, no_output)
                           .depth(true, true, VK_COMPARE_OP_LESS)
                           .dynamic_rendering({}, VK_FORMAT_D32_SFLOAT)
                           .build(ctx);
  VkPipeline shade_equal = color_vertex_pipeline(ctx, layout, width, height)
                               .depth(true, false, VK_COMPARE_OP_EQUAL)
                               .dynamic_rendering({VK_FORMAT_R8G8B8A8_UNORM}, VK_FORMAT_D32_SFLOAT)
                               .build(ctx);
  const VkStencilOpState count{VK_STENCIL_OP_KEEP, VK_STENCIL_OP_INCREMENT_AND_WRAP, VK_STENCIL_OP_KEEP,
                               VK_COMPARE_OP_ALWAYS, 0xFF, 0xFF, 0};
  VkPipeline count_overlaps = color_vertex_pipeline(ctx, layout, width, height)
                                  .stencil(count, count)
                                  .dynamic_rendering({}, VK_FORMAT_UNDEFINED, VK_FORMAT_S8_UINT)
                                  .build(ctx);
  auto paint_where = [&](uint32_t reference) {
    const VkStencilOpState equal{VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_EQUAL,
                                 0xFF, 0, reference};
    return color_vertex_pipeline(ctx, layout, width, height)
        .stencil(equal, equal)
        .dynamic_rendering({VK_FORMAT_R8G8B8A8_UNORM}, VK_FORMAT_UNDEFINED, VK_FORMAT_S8_UINT)
        .build(ctx);
  };
  VkPipeline paint_once = paint_where(1), paint_twice = paint_where(2);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    transition_image(cmd, color,
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT});
    for (const Image* image : {&depth, &stencil})
      transition_image(cmd, *image,
                       {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                        VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT,
                        VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
    const VkRect2D full{{0, 0}, {width, height}};
    bind_vertex_buffer(cmd, vertex_buffer);

    VkRenderingAttachmentInfo depth_attachment = rendering_attachment(
        depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_CLEAR, clear_depth_stencil(0.8f, 0));
    begin_rendering(cmd, full, {}, &depth_attachment);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, prepass);
    vkCmdDraw(cmd, 30, 1, 0, 0);
    vkCmdEndRendering(cmd);
    attachment_writes_before_loads(cmd);

    VkRenderingAttachmentInfo color_attachment = rendering_attachment(
        color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_CLEAR, clear_color(0.1f, 0.1f, 0.2f, 1));
    depth_attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    begin_rendering(cmd, full, {color_attachment}, &depth_attachment);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, shade_equal);
    vkCmdDraw(cmd, 30, 1, 0, 0);
    vkCmdEndRendering(cmd);

    VkRenderingAttachmentInfo stencil_attachment = rendering_attachment(
        stencil, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_CLEAR, clear_depth_stencil(0, 0));
    begin_rendering(cmd, full, {}, nullptr, &stencil_attachment);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, count_overlaps);
    vkCmdDraw(cmd, 15, 1, 30, 0);
    vkCmdEndRendering(cmd);
    attachment_writes_before_loads(cmd);

    color_attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    stencil_attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    begin_rendering(cmd, full, {color_attachment}, nullptr, &stencil_attachment);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, paint_once);
    vkCmdDraw(cmd, 6, 1, 45, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, paint_twice);
    vkCmdDraw(cmd, 6, 1, 51, 0);
    vkCmdEndRendering(cmd);
  });
  SceneOutput output;
  output.colors.push_back(read_color(ctx, color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL));
  output.depth_stencil = read_depth_stencil(ctx, depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  return output;
}

}  // namespace

std::vector<Scene> pass_scenes() {
  return {
      {"load_store_ops", "CLEAR/LOAD/STORE per aspect across three passes, render areas smaller than the image, "
                         "stencil cleared inside a loaded depth image, STORE_OP_NONE, a DONT_CARE scratch attachment",
       render_load_store_ops},
      {"dynamic_rendering_mrt", "vkCmdBeginRendering with RGBA8, RGBA16F and RG8 colour attachments and one D24S8 "
                                "image as depth and stencil attachment, CLEAR then LOAD over a smaller area",
       render_dynamic_rendering_mrt},
      {"depth_only_pass", "a D32 depth prepass without colour attachments then a colour pass with an EQUAL depth "
                          "test; an S8 stencil-only pass counting overlaps then a colour pass testing the counts",
       render_depth_only_pass},
      {"passes_without_draws", "passes of a begin and an end alone (a whole clear, a clear inside a smaller area of "
                               "loaded D24S8) between passes that draw",
       render_passes_without_draws},
  };
}

}  // namespace pom::scenes
