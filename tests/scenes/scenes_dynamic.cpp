// Scenes for the Vulkan 1.3 paths: dynamic rendering (vkCmdBeginRendering, two instances with
// LOAD and a smaller render area), extended dynamic state (cull mode, front face, topology,
// depth state, viewport/scissor with count, vertex stride, primitive restart) and extended
// dynamic state 2 (stencil, depth bias, rasterizer discard), and synchronization2 barriers
// around blits and copies between rendered images.
#include "scene_common.h"

namespace pom::scenes {

namespace {

// Two vkCmdBeginRendering instances on colour + D32 depth: the first clears and draws, the
// second loads both, uses a smaller render area (and matching dynamic scissor) and draws more.
SceneOutput render_dynamic_rendering(GpuContext& ctx) {
  const uint32_t width = 90, height = 70;
  Image color = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height);
  Image depth = create_depth_target(ctx, VK_FORMAT_D32_SFLOAT, width, height);
  std::vector<ColorVertex> vertices = random_triangles(606, 12, 0.0f, 1.0f, 1.0f);
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height)
                            .depth(true, true, VK_COMPARE_OP_LESS)
                            .dynamic_state(VK_DYNAMIC_STATE_VIEWPORT)
                            .dynamic_state(VK_DYNAMIC_STATE_SCISSOR)
                            .dynamic_rendering({VK_FORMAT_R8G8B8A8_UNORM}, VK_FORMAT_D32_SFLOAT)
                            .build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    transition_image(cmd, color,
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT});
    transition_image(cmd, depth,
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
    VkClearValue color_clear{};
    color_clear.color = {{0.15f, 0.1f, 0.2f, 1.0f}};
    VkClearValue depth_clear{};
    depth_clear.depthStencil = {1.0f, 0};
    VkRenderingAttachmentInfo color_attachment = rendering_attachment(
        color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_CLEAR, color_clear);
    VkRenderingAttachmentInfo depth_attachment = rendering_attachment(
        depth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_CLEAR, depth_clear);
    begin_rendering(cmd, {{0, 0}, {width, height}}, {color_attachment}, &depth_attachment);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    set_viewport_and_scissor(cmd, width, height);
    vkCmdDraw(cmd, 18, 1, 0, 0);
    vkCmdEndRendering(cmd);

    attachment_writes_before_loads(cmd);  // the first instance's writes before the second's loads

    color_attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    depth_attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    const VkRect2D inner{{11, 9}, {61, 47}};
    begin_rendering(cmd, inner, {color_attachment}, &depth_attachment);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    const VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &inner);
    vkCmdDraw(cmd, 18, 1, 18, 0);
    vkCmdEndRendering(cmd);
  });
  SceneOutput output;
  output.colors.push_back(read_color(ctx, color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL));
  output.depth_stencil = read_depth_stencil(ctx, depth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  return output;
}

// One pipeline whose cull mode, front face, topology, primitive restart, depth test/write/
// compare, viewport/scissor (with count) and vertex stride are all set by commands between draws.
SceneOutput render_extended_dynamic_state(GpuContext& ctx) {
  const uint32_t width = 103, height = 73;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D32_SFLOAT);

  std::vector<ColorVertex> vertices = random_triangles(1717, 10, 0.1f, 0.8f, 1.0f);  // 0-29
  // 30-35: a strip across the middle; 36-41: a rectangle at mid depth.
  for (int i = 0; i < 6; ++i)
    vertices.push_back({-0.9f + 0.36f * float(i), (i % 2 == 0) ? -0.15f : 0.2f, 0.3f, 0.9f, 0.2f * float(i), 0.4f, 1});
  const float mid[4] = {0.95f, 0.95f, 0.95f, 1.0f};
  add_rectangle(vertices, -0.5f, -0.8f, 0.6f, 0.7f, 0.5f, mid);
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  PipelineBuilder builder = color_vertex_pipeline(ctx, layout, width, height);
  for (VkDynamicState state :
       {VK_DYNAMIC_STATE_CULL_MODE, VK_DYNAMIC_STATE_FRONT_FACE, VK_DYNAMIC_STATE_PRIMITIVE_TOPOLOGY,
        VK_DYNAMIC_STATE_PRIMITIVE_RESTART_ENABLE, VK_DYNAMIC_STATE_DEPTH_TEST_ENABLE,
        VK_DYNAMIC_STATE_DEPTH_WRITE_ENABLE, VK_DYNAMIC_STATE_DEPTH_COMPARE_OP, VK_DYNAMIC_STATE_VIEWPORT_WITH_COUNT,
        VK_DYNAMIC_STATE_SCISSOR_WITH_COUNT, VK_DYNAMIC_STATE_VERTEX_INPUT_BINDING_STRIDE})
    builder.dynamic_state(state);
  VkPipeline pipeline = builder.render_pass(target.render_pass).build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    const VkDeviceSize stride = sizeof(ColorVertex);
    vkCmdBindVertexBuffers2(cmd, 0, 1, &vertex_buffer.buffer, &zero, nullptr, &stride);
    const VkViewport full{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    const VkRect2D full_scissor{{0, 0}, {width, height}};
    vkCmdSetViewportWithCount(cmd, 1, &full);
    vkCmdSetScissorWithCount(cmd, 1, &full_scissor);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST);
    vkCmdSetPrimitiveRestartEnable(cmd, VK_FALSE);
    vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
    vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
    vkCmdSetDepthTestEnable(cmd, VK_TRUE);
    vkCmdSetDepthWriteEnable(cmd, VK_TRUE);
    vkCmdSetDepthCompareOp(cmd, VK_COMPARE_OP_LESS);
    vkCmdDraw(cmd, 12, 1, 0, 0);

    vkCmdSetCullMode(cmd, VK_CULL_MODE_BACK_BIT);  // random windings: about half are culled
    vkCmdSetFrontFace(cmd, VK_FRONT_FACE_CLOCKWISE);
    vkCmdDraw(cmd, 9, 1, 12, 0);
    vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
    vkCmdDraw(cmd, 9, 1, 21, 0);

    vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP);
    vkCmdDraw(cmd, 6, 1, 30, 0);

    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST);
    vkCmdSetDepthCompareOp(cmd, VK_COMPARE_OP_GREATER);
    vkCmdSetDepthWriteEnable(cmd, VK_FALSE);
    vkCmdDraw(cmd, 6, 1, 36, 0);

    // A smaller viewport and scissor, depth off, and every other vertex (double stride).
    const VkViewport corner{51.0f, 3.0f, 49.0f, 37.0f, 0.0f, 1.0f};
    const VkRect2D corner_scissor{{55, 5}, {40, 30}};
    vkCmdSetViewportWithCount(cmd, 1, &corner);
    vkCmdSetScissorWithCount(cmd, 1, &corner_scissor);
    vkCmdSetDepthTestEnable(cmd, VK_FALSE);
    const VkDeviceSize double_stride = 2 * sizeof(ColorVertex);
    vkCmdBindVertexBuffers2(cmd, 0, 1, &vertex_buffer.buffer, &zero, nullptr, &double_stride);
    vkCmdDraw(cmd, 9, 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// One pipeline on D24_UNORM_S8_UINT whose stencil test and ops, depth bias (enable and
// factors), rasterizer discard, primitive restart, depth bounds test (off: lavapipe has no
// depthBounds feature) and depth state are set by commands between draws.
SceneOutput render_extended_dynamic_state2(GpuContext& ctx) {
  const uint32_t width = 96, height = 80;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D24_UNORM_S8_UINT);

  std::vector<ColorVertex> vertices = random_triangles(4242, 8, 0.3f, 0.4f, 1.0f);  // 0-23: marked
  const float grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  const float red[4] = {0.9f, 0.1f, 0.1f, 1.0f};
  const float cyan[4] = {0.1f, 0.8f, 0.9f, 1.0f};
  add_rectangle(vertices, -1.0f, -1.0f, 1.0f, 1.0f, 0.05f, red);     // 24-29: discarded
  add_rectangle(vertices, -0.8f, -0.2f, 0.7f, 0.6f, 0.6f, grey);     // 30-35: no bias
  add_rectangle(vertices, -0.8f, -0.2f, 0.7f, 0.6f, 0.6f, cyan);     // 36-41: biased toward the viewer
  add_rectangle(vertices, -1.0f, -1.0f, 1.0f, 1.0f, 0.02f, grey);    // 42-47: only where marked
  // 48-55: a strip of two quads cut by a restart index.
  for (int i = 0; i < 8; ++i)
    vertices.push_back({-0.9f + 0.25f * float(i % 4) + (i >= 4 ? 1.0f : 0.0f), (i % 2 == 0) ? -0.9f : -0.5f, 0.01f,
                        0.2f, 0.9f, 0.1f * float(i), 1});
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  const std::vector<uint16_t> strip_indices = {48, 49, 50, 51, 0xFFFF, 52, 53, 54, 55};
  Buffer index_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, strip_indices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  PipelineBuilder builder = color_vertex_pipeline(ctx, layout, width, height);
  for (VkDynamicState state :
       {VK_DYNAMIC_STATE_STENCIL_TEST_ENABLE, VK_DYNAMIC_STATE_STENCIL_OP, VK_DYNAMIC_STATE_STENCIL_REFERENCE,
        VK_DYNAMIC_STATE_DEPTH_BIAS_ENABLE, VK_DYNAMIC_STATE_DEPTH_BIAS, VK_DYNAMIC_STATE_RASTERIZER_DISCARD_ENABLE,
        VK_DYNAMIC_STATE_PRIMITIVE_RESTART_ENABLE, VK_DYNAMIC_STATE_PRIMITIVE_TOPOLOGY,
        VK_DYNAMIC_STATE_DEPTH_BOUNDS_TEST_ENABLE, VK_DYNAMIC_STATE_DEPTH_TEST_ENABLE,
        VK_DYNAMIC_STATE_DEPTH_WRITE_ENABLE, VK_DYNAMIC_STATE_DEPTH_COMPARE_OP})
    builder.dynamic_state(state);
  VkPipeline pipeline = builder.render_pass(target.render_pass).build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdBindIndexBuffer(cmd, index_buffer.buffer, 0, VK_INDEX_TYPE_UINT16);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST);
    vkCmdSetPrimitiveRestartEnable(cmd, VK_FALSE);
    vkCmdSetRasterizerDiscardEnable(cmd, VK_FALSE);
    vkCmdSetDepthBoundsTestEnable(cmd, VK_FALSE);
    vkCmdSetDepthBiasEnable(cmd, VK_FALSE);
    vkCmdSetDepthTestEnable(cmd, VK_TRUE);
    vkCmdSetDepthWriteEnable(cmd, VK_TRUE);
    vkCmdSetDepthCompareOp(cmd, VK_COMPARE_OP_LESS);
    // Mark what the random triangles cover with stencil 1.
    vkCmdSetStencilTestEnable(cmd, VK_TRUE);
    vkCmdSetStencilOp(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, VK_STENCIL_OP_KEEP, VK_STENCIL_OP_REPLACE,
                      VK_STENCIL_OP_KEEP, VK_COMPARE_OP_ALWAYS);
    vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, 1);
    vkCmdDraw(cmd, 24, 1, 0, 0);

    vkCmdSetRasterizerDiscardEnable(cmd, VK_TRUE);  // nothing of the red rectangle lands
    vkCmdDraw(cmd, 6, 1, 24, 0);
    vkCmdSetRasterizerDiscardEnable(cmd, VK_FALSE);

    // The same rectangle twice at the same depth: the second passes LESS only by its bias.
    vkCmdSetStencilTestEnable(cmd, VK_FALSE);
    vkCmdDraw(cmd, 6, 1, 30, 0);
    vkCmdSetDepthBiasEnable(cmd, VK_TRUE);
    vkCmdSetDepthBias(cmd, -3.0f, 0.0f, -0.5f);
    vkCmdDraw(cmd, 6, 1, 36, 0);
    vkCmdSetDepthBiasEnable(cmd, VK_FALSE);

    // Where stencil is 1 (EQUAL), with the back face failing to INVERT.
    vkCmdSetStencilTestEnable(cmd, VK_TRUE);
    vkCmdSetStencilOp(cmd, VK_STENCIL_FACE_FRONT_BIT, VK_STENCIL_OP_INVERT, VK_STENCIL_OP_INCREMENT_AND_CLAMP,
                      VK_STENCIL_OP_KEEP, VK_COMPARE_OP_EQUAL);
    vkCmdSetStencilOp(cmd, VK_STENCIL_FACE_BACK_BIT, VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP,
                      VK_COMPARE_OP_NEVER);
    vkCmdSetDepthCompareOp(cmd, VK_COMPARE_OP_ALWAYS);
    vkCmdSetDepthWriteEnable(cmd, VK_FALSE);
    vkCmdDraw(cmd, 6, 1, 42, 0);

    // An indexed strip with a restart index.
    vkCmdSetStencilTestEnable(cmd, VK_FALSE);
    vkCmdSetDepthTestEnable(cmd, VK_FALSE);
    vkCmdSetPrimitiveTopology(cmd, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP);
    vkCmdSetPrimitiveRestartEnable(cmd, VK_TRUE);
    vkCmdDrawIndexed(cmd, uint32_t(strip_indices.size()), 1, 0, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// One pipeline with VK_DYNAMIC_STATE_VERTEX_INPUT_EXT drawn with three vertex-input states
// set by vkCmdSetVertexInputEXT: the interleaved ColorVertex layout; positions and UNORM8
// colours in two bindings; and a per-instance colour with a per-vertex position.
SceneOutput render_vertex_input_dynamic_state(GpuContext& ctx) {
  const uint32_t width = 84, height = 68;
  RenderTarget target = create_render_target(ctx, width, height);

  const std::vector<ColorVertex> interleaved = random_triangles(5150, 6, 0.5f, 0.0f, 1.0f);
  std::vector<float> positions;
  std::vector<uint8_t> colors;
  SceneRandom random(77);
  for (int i = 0; i < 12; ++i) {
    positions.push_back(random.next() * 2.0f - 1.0f);
    positions.push_back(random.next() * 2.0f - 1.0f);
    positions.push_back(0.5f);
    for (int c = 0; c < 4; ++c) colors.push_back(uint8_t(random.next() * 255.0f));
  }
  Buffer interleaved_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, interleaved);
  Buffer position_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, positions);
  Buffer color_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, colors);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height)
                            .dynamic_state(VK_DYNAMIC_STATE_VERTEX_INPUT_EXT)
                            .render_pass(target.render_pass)
                            .build(ctx);

  auto binding = [](uint32_t number, uint32_t stride, VkVertexInputRate rate) {
    VkVertexInputBindingDescription2EXT b{VK_STRUCTURE_TYPE_VERTEX_INPUT_BINDING_DESCRIPTION_2_EXT};
    b.binding = number;
    b.stride = stride;
    b.inputRate = rate;
    b.divisor = 1;
    return b;
  };
  auto attribute = [](uint32_t location, uint32_t binding_number, VkFormat format, uint32_t offset) {
    VkVertexInputAttributeDescription2EXT a{VK_STRUCTURE_TYPE_VERTEX_INPUT_ATTRIBUTE_DESCRIPTION_2_EXT};
    a.location = location;
    a.binding = binding_number;
    a.format = format;
    a.offset = offset;
    return a;
  };

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    const VkVertexInputBindingDescription2EXT one_binding = binding(0, sizeof(ColorVertex), VK_VERTEX_INPUT_RATE_VERTEX);
    const VkVertexInputAttributeDescription2EXT interleaved_attributes[2] = {
        attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0), attribute(1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 12)};
    ctx.cmd_set_vertex_input(cmd, 1, &one_binding, 2, interleaved_attributes);
    vkCmdBindVertexBuffers(cmd, 0, 1, &interleaved_buffer.buffer, &zero);
    vkCmdDraw(cmd, 18, 1, 0, 0);

    const VkVertexInputBindingDescription2EXT two_bindings[2] = {
        binding(0, 12, VK_VERTEX_INPUT_RATE_VERTEX), binding(1, 4, VK_VERTEX_INPUT_RATE_VERTEX)};
    const VkVertexInputAttributeDescription2EXT split_attributes[2] = {
        attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0), attribute(1, 1, VK_FORMAT_R8G8B8A8_UNORM, 0)};
    ctx.cmd_set_vertex_input(cmd, 2, two_bindings, 2, split_attributes);
    const VkBuffer split[2] = {position_buffer.buffer, color_buffer.buffer};
    const VkDeviceSize offsets[2] = {0, 0};
    vkCmdBindVertexBuffers(cmd, 0, 2, split, offsets);
    vkCmdDraw(cmd, 6, 1, 0, 0);

    // Two instances of triangles 2-3, coloured per instance (colours 8 and 9 at offset 4).
    VkVertexInputBindingDescription2EXT per_instance[2] = {
        binding(0, 12, VK_VERTEX_INPUT_RATE_VERTEX), binding(1, 4, VK_VERTEX_INPUT_RATE_INSTANCE)};
    const VkVertexInputAttributeDescription2EXT instance_attributes[2] = {
        attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0), attribute(1, 1, VK_FORMAT_R8G8B8A8_UNORM, 4)};
    ctx.cmd_set_vertex_input(cmd, 2, per_instance, 2, instance_attributes);
    vkCmdDraw(cmd, 6, 2, 6, 7);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Rendering into image A, then synchronization2 barriers (vkCmdPipelineBarrier2 with image and
// global memory barriers) around vkCmdBlitImage2 (mirrored) and vkCmdCopyImage2 from A into B,
// and more rendering into B on top of the copied pixels. Both images are compared.
SceneOutput render_synchronization2(GpuContext& ctx) {
  const uint32_t width = 71, height = 57;
  Image first = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height);
  Image second = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height);
  std::vector<ColorVertex> vertices = random_triangles(2718, 6, 0.5f, 0.0f, 1.0f);
  const std::vector<ColorVertex> translucent = random_triangles(3141, 4, 0.5f, 0.0f, 0.5f);
  vertices.insert(vertices.end(), translucent.begin(), translucent.end());
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height)
                            .blend(alpha_over_blend())
                            .dynamic_rendering({VK_FORMAT_R8G8B8A8_UNORM})
                            .build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    transition_image2(cmd, first,
                      {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                       VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    VkClearValue clear{};
    clear.color = {{0.8f, 0.75f, 0.6f, 1.0f}};
    VkRenderingAttachmentInfo attachment =
        rendering_attachment(first, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_CLEAR, clear);
    begin_rendering(cmd, {{0, 0}, {width, height}}, {attachment});
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdDraw(cmd, 18, 1, 0, 0);
    vkCmdEndRendering(cmd);

    // Both images change layout in one dependency, plus a global barrier for the vertex
    // buffer (host writes, read again by the later draw).
    VkImageMemoryBarrier2 images[2]{};
    for (auto& image_barrier : images) {
      image_barrier.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2;
      image_barrier.srcQueueFamilyIndex = image_barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      image_barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    }
    images[0].image = first.image;
    images[0].srcStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    images[0].srcAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    images[0].dstStageMask = VK_PIPELINE_STAGE_2_BLIT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT;
    images[0].dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
    images[0].oldLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    images[0].newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    images[1].image = second.image;
    images[1].srcStageMask = VK_PIPELINE_STAGE_2_NONE;
    images[1].dstStageMask = VK_PIPELINE_STAGE_2_BLIT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT;
    images[1].dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    images[1].oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    images[1].newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    VkMemoryBarrier2 memory{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    memory.srcStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    memory.srcAccessMask = VK_ACCESS_2_HOST_WRITE_BIT;
    memory.dstStageMask = VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT;
    memory.dstAccessMask = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.memoryBarrierCount = 1;
    dependency.pMemoryBarriers = &memory;
    dependency.imageMemoryBarrierCount = 2;
    dependency.pImageMemoryBarriers = images;
    vkCmdPipelineBarrier2(cmd, &dependency);

    // Mirror A into B horizontally, then copy a block of A over part of B unmirrored.
    VkImageBlit2 blit{VK_STRUCTURE_TYPE_IMAGE_BLIT_2};
    blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    blit.srcOffsets[0] = {0, 0, 0};
    blit.srcOffsets[1] = {int32_t(width), int32_t(height), 1};
    blit.dstSubresource = blit.srcSubresource;
    blit.dstOffsets[0] = {int32_t(width), 0, 0};
    blit.dstOffsets[1] = {0, int32_t(height), 1};
    VkBlitImageInfo2 blit_info{VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2};
    blit_info.srcImage = first.image;
    blit_info.srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    blit_info.dstImage = second.image;
    blit_info.dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    blit_info.regionCount = 1;
    blit_info.pRegions = &blit;
    blit_info.filter = VK_FILTER_NEAREST;
    vkCmdBlitImage2(cmd, &blit_info);

    // Copy after blit to the same image: a transfer-write to transfer-write dependency.
    transition_image2(cmd, second,
                      {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT});
    VkImageCopy2 copy{VK_STRUCTURE_TYPE_IMAGE_COPY_2};
    copy.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.srcOffset = {3, 5, 0};
    copy.dstSubresource = copy.srcSubresource;
    copy.dstOffset = {37, 29, 0};
    copy.extent = {29, 23, 1};
    VkCopyImageInfo2 copy_info{VK_STRUCTURE_TYPE_COPY_IMAGE_INFO_2};
    copy_info.srcImage = first.image;
    copy_info.srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    copy_info.dstImage = second.image;
    copy_info.dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    copy_info.regionCount = 1;
    copy_info.pRegions = &copy;
    vkCmdCopyImage2(cmd, &copy_info);

    transition_image2(cmd, second,
                      {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_PIPELINE_STAGE_2_BLIT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    VkRenderingAttachmentInfo load_second =
        rendering_attachment(second, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_LOAD, {});
    begin_rendering(cmd, {{0, 0}, {width, height}}, {load_second});
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdDraw(cmd, 12, 1, 18, 0);
    vkCmdEndRendering(cmd);
  });
  SceneOutput output;
  output.colors.push_back(read_color(ctx, second, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, "blitted_and_drawn"));
  output.colors.push_back(read_color(ctx, first, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, "first_pass"));
  return output;
}

}  // namespace

std::vector<Scene> dynamic_scenes() {
  return {
      {"dynamic_rendering", "vkCmdBeginRendering with colour + depth, CLEAR then LOAD, smaller render area, "
                            "dynamic viewport/scissor",
       render_dynamic_rendering},
      {"extended_dynamic_state", "cull mode, front face, topology, primitive restart, depth test/write/compare, "
                                 "viewport/scissor with count, vertex binding stride as dynamic state",
       render_extended_dynamic_state},
      {"extended_dynamic_state2", "stencil test enable and ops, depth bias enable and factors, rasterizer "
                                  "discard, primitive restart, depth bounds test enable as dynamic state",
       render_extended_dynamic_state2},
      {"vertex_input_dynamic_state", "vkCmdSetVertexInputEXT: interleaved, two bindings with UNORM8 colours, "
                                     "per-instance attributes",
       render_vertex_input_dynamic_state},
      {"synchronization2", "vkCmdPipelineBarrier2 (image + global barriers), vkCmdBlitImage2, vkCmdCopyImage2",
       render_synchronization2},
  };
}

}  // namespace pom::scenes
