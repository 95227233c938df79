// Geometry scenes: plain triangle lists, indexed strips with primitive restart, instancing,
// indirect, indirect-count and multi-draws. Each renders into a small target and reads it
// back.
#include "scene_common.h"

#include "draw_id_color.vert.h"
#include "instanced.vert.h"
#include "vertex_color.frag.h"

#include <cstring>

namespace pom::scenes {

namespace {

// Random triangles (some partly off-screen, so clipped), a quad split along its diagonal
// (shared edge: the fill rule must not double-cover or leave gaps) and a thin sliver, drawn
// in two vkCmdDraw calls, the second from a vertex buffer bound at a non-zero offset.
SceneOutput render_triangles(GpuContext& ctx) {
  const uint32_t width = 67, height = 45;
  RenderTarget target = create_render_target(ctx, width, height);

  std::vector<ColorVertex> vertices(3, ColorVertex{0, 0, 0, 1, 0, 1, 1});  // skipped by the bind offset
  SceneRandom random(1234);
  for (int triangle = 0; triangle < 10; ++triangle) {
    const float color[4] = {random.next(), random.next(), random.next(), 1.0f};
    for (int corner = 0; corner < 3; ++corner)
      vertices.push_back({random.next() * 2.6f - 1.3f, random.next() * 2.6f - 1.3f, 0.5f, color[0], color[1],
                          color[2], color[3]});
  }
  const float quad_color[4] = {0.9f, 0.8f, 0.2f, 1.0f};
  add_rectangle(vertices, -0.37f, -0.61f, 0.29f, 0.13f, 0.5f, quad_color);
  vertices.push_back({-0.9f, 0.8f, 0.5f, 0.2f, 1.0f, 1.0f, 1.0f});
  vertices.push_back({0.95f, 0.83f, 0.5f, 1.0f, 0.2f, 1.0f, 1.0f});
  vertices.push_back({-0.7f, 0.86f, 0.5f, 1.0f, 1.0f, 1.0f, 1.0f});
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  const uint32_t drawn = static_cast<uint32_t>(vertices.size()) - 3;

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height).render_pass(target.render_pass).build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize offset = 3 * sizeof(ColorVertex);
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &offset);
    vkCmdDraw(cmd, 15, 1, 0, 0);
    vkCmdDraw(cmd, drawn - 15, 1, 15, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// A jittered grid drawn as triangle strips, one strip per row separated by the restart
// index: rows 0-1 with 16-bit indices, rows 2-3 with 32-bit indices and a vertexOffset.
SceneOutput render_indexed_strip_restart(GpuContext& ctx) {
  const uint32_t width = 129, height = 97;
  const uint32_t columns = 9, rows = 5;
  RenderTarget target = create_render_target(ctx, width, height);

  std::vector<ColorVertex> vertices;
  SceneRandom random(77);
  for (uint32_t r = 0; r < rows; ++r)
    for (uint32_t c = 0; c < columns; ++c) {
      const float u = float(c) / float(columns - 1), v = float(r) / float(rows - 1);
      vertices.push_back({-0.93f + 1.86f * u + (random.next() - 0.5f) * 0.08f,
                          -0.9f + 1.8f * v + (random.next() - 0.5f) * 0.08f, 0.5f, u, v, 1.0f - u * v,
                          1.0f});
    }
  std::vector<uint16_t> indices16;
  for (uint32_t r = 0; r < 2; ++r) {
    for (uint32_t c = 0; c < columns; ++c) {
      indices16.push_back(uint16_t(r * columns + c));
      indices16.push_back(uint16_t((r + 1) * columns + c));
    }
    indices16.push_back(0xFFFF);
  }
  // Rows 2-3 relative to vertexOffset = 2 * columns; skip every other column in row 3.
  std::vector<uint32_t> indices32;
  for (uint32_t r = 0; r < 2; ++r) {
    for (uint32_t c = 0; c < columns; ++c) {
      if (r == 1 && c % 4 == 2) {
        indices32.push_back(0xFFFFFFFFu);  // a restart in the middle of a row leaves a gap
        continue;
      }
      indices32.push_back(r * columns + c);
      indices32.push_back((r + 1) * columns + c);
    }
    indices32.push_back(0xFFFFFFFFu);
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  Buffer index16_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, indices16);
  Buffer index32_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, indices32);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height)
                            .topology(VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP, true)
                            .render_pass(target.render_pass)
                            .build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdBindIndexBuffer(cmd, index16_buffer.buffer, 0, VK_INDEX_TYPE_UINT16);
    vkCmdDrawIndexed(cmd, static_cast<uint32_t>(indices16.size()), 1, 0, 0, 0);
    vkCmdBindIndexBuffer(cmd, index32_buffer.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, static_cast<uint32_t>(indices32.size()), 1, 0, int32_t(2 * columns), 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// One triangle shape, per-instance offset and colour from a second (instance-rate) binding
// bound at an offset, and gl_InstanceIndex scaling; the second draw starts at firstInstance 10.
SceneOutput render_instancing(GpuContext& ctx) {
  const uint32_t width = 111, height = 83;
  RenderTarget target = create_render_target(ctx, width, height);

  struct Instance {
    float dx, dy;
    float r, g, b, a;
  };
  const std::vector<float> shape = {-0.18f, -0.15f, 0.2f, -0.1f, -0.02f, 0.21f};
  std::vector<Instance> instances(2, Instance{0, 0, 1, 0, 0, 1});  // skipped by the bind offset
  for (int i = 0; i < 16; ++i)
    instances.push_back({-0.72f + 0.48f * float(i % 4), -0.7f + 0.47f * float(i / 4), 0.25f + 0.05f * float(i),
                         float(i % 3) * 0.4f, 1.0f - 0.06f * float(i), 1.0f});
  Buffer shape_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, shape);
  Buffer instance_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, instances);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline =
      PipelineBuilder(layout, create_shader(ctx, instanced_vert_spv), create_shader(ctx, vertex_color_frag_spv))
          .vertex_binding(0, 2 * sizeof(float))
          .vertex_binding(1, sizeof(Instance), VK_VERTEX_INPUT_RATE_INSTANCE)
          .vertex_attribute(0, 0, VK_FORMAT_R32G32_SFLOAT, 0)
          .vertex_attribute(1, 1, VK_FORMAT_R32G32_SFLOAT, offsetof(Instance, dx))
          .vertex_attribute(2, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Instance, r))
          .viewport(width, height)
          .render_pass(target.render_pass)
          .build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkBuffer buffers[2] = {shape_buffer.buffer, instance_buffer.buffer};
    const VkDeviceSize offsets[2] = {0, 2 * sizeof(Instance)};
    vkCmdBindVertexBuffers(cmd, 0, 2, buffers, offsets);
    vkCmdDraw(cmd, 3, 10, 0, 0);
    vkCmdDraw(cmd, 3, 6, 0, 10);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// vkCmdDrawIndirect and vkCmdDrawIndexedIndirect, each with two commands read from a buffer
// at a non-zero offset and with a stride larger than the command structure.
SceneOutput render_indirect_draw(GpuContext& ctx) {
  const uint32_t width = 95, height = 71;
  VkPhysicalDeviceFeatures features{};
  vkGetPhysicalDeviceFeatures(ctx.physical_device(), &features);
  POM_CHECK(features.multiDrawIndirect, "the indirect scene needs multiDrawIndirect");
  RenderTarget target = create_render_target(ctx, width, height);

  std::vector<ColorVertex> vertices;
  const float colors[4][4] = {{1, 0.3f, 0.2f, 1}, {0.2f, 0.9f, 0.3f, 1}, {0.3f, 0.4f, 1, 1}, {1, 1, 0.3f, 1}};
  add_rectangle(vertices, -0.9f, -0.85f, -0.1f, -0.05f, 0.5f, colors[0]);  // vertices 0-5
  add_rectangle(vertices, 0.05f, -0.8f, 0.88f, -0.1f, 0.5f, colors[1]);    // vertices 6-11
  add_rectangle(vertices, -0.8f, 0.1f, -0.05f, 0.9f, 0.5f, colors[2]);     // vertices 12-17
  add_rectangle(vertices, 0.1f, 0.05f, 0.93f, 0.77f, 0.5f, colors[3]);     // vertices 18-23
  // Indexed draws use one triangle of each rectangle, the other diagonal's corners.
  const std::vector<uint16_t> indices = {1, 2, 5, 2, 5, 0};

  std::vector<uint32_t> words(64, 0);
  // Draw commands at byte 16, stride 32: rectangles 0 and 2.
  const VkDrawIndirectCommand draws[2] = {{6, 1, 0, 0}, {6, 1, 12, 0}};
  // Indexed commands at byte 128, stride 24: part of rectangles 1 and 3 (vertexOffset picks them).
  const VkDrawIndexedIndirectCommand indexed[2] = {{3, 1, 0, 6, 0}, {6, 1, 0, 18, 0}};
  std::memcpy(&words[4], &draws[0], sizeof(VkDrawIndirectCommand));
  std::memcpy(&words[12], &draws[1], sizeof(VkDrawIndirectCommand));
  std::memcpy(&words[32], &indexed[0], sizeof(VkDrawIndexedIndirectCommand));
  std::memcpy(&words[38], &indexed[1], sizeof(VkDrawIndexedIndirectCommand));

  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  Buffer index_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, indices);
  Buffer indirect_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, words);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height).render_pass(target.render_pass).build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdBindIndexBuffer(cmd, index_buffer.buffer, 0, VK_INDEX_TYPE_UINT16);
    vkCmdDrawIndirect(cmd, indirect_buffer.buffer, 16, 2, 32);
    vkCmdDrawIndexedIndirect(cmd, indirect_buffer.buffer, 128, 2, 24);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}


// vkCmdDrawMultiEXT and vkCmdDrawMultiIndexedEXT (strides larger than the info structure,
// own vertex offsets and pVertexOffset), vkCmdDrawIndirectCount and
// vkCmdDrawIndexedIndirectCount (a count below maxDrawCount, one above it, and a zero
// count) over a 4 x 4 grid of overlapping rectangles: each draw paints its own cells, a
// draw that must not happen paints a cell no other draw touches, later draws cover parts
// of earlier ones (API order), and the vertex shader darkens each by its gl_DrawID.
SceneOutput render_multi_draw_and_indirect_count(GpuContext& ctx) {
  const uint32_t width = 64, height = 64;
  RenderTarget target = create_render_target(ctx, width, height);

  std::vector<ColorVertex> vertices;  // rectangle k: vertices 6k .. 6k+5
  for (int k = 0; k < 16; ++k) {
    const float x0 = -1.0f + 0.5f * float(k % 4) - 0.04f, y0 = -1.0f + 0.5f * float(k / 4) - 0.04f;
    const float rgba[4] = {0.15f + 0.05f * float(k), float(k % 3) * 0.4f, 1.0f - 0.06f * float(k), 1.0f};
    add_rectangle(vertices, x0, y0, x0 + 0.58f, y0 + 0.58f, 0.5f, rgba);
  }
  const auto first_of = [](int rectangle) { return uint32_t(6 * rectangle); };
  // A whole rectangle (indices 0-5) and one triangle on the other diagonal (6-8).
  const std::vector<uint16_t> indices = {0, 1, 2, 3, 4, 5, 1, 2, 5};

  // Entries with padding after them: strides of 16 and 20 bytes.
  struct PaddedDraw {
    VkMultiDrawInfoEXT info;
    uint32_t pad[2];
  };
  struct PaddedIndexedDraw {
    VkMultiDrawIndexedInfoEXT info;
    uint32_t pad[2];
  };
  const PaddedDraw multi[3] = {{{first_of(0), 6}, {}}, {{first_of(5), 3}, {}}, {{first_of(2), 6}, {}}};
  const PaddedIndexedDraw multi_indexed[3] = {{{0, 6, int32_t(first_of(1))}, {}},
                                              {{6, 3, int32_t(first_of(4))}, {}},
                                              {{0, 6, int32_t(first_of(6))}, {}}};
  // Packed (stride 12), every draw moved to rectangle 9 by pVertexOffset: their own
  // vertexOffset (rectangle 15) must be ignored.
  const VkMultiDrawIndexedInfoEXT shared_offset[2] = {{6, 3, int32_t(first_of(15))}, {0, 6, int32_t(first_of(15))}};
  const int32_t rectangle_9 = int32_t(first_of(9));

  std::vector<uint32_t> words(96, 0);
  words[1] = 2;  // count at byte 4: 2 of at most 3 records
  words[2] = 5;  // count at byte 8: 5, clamped to maxDrawCount 2
  words[3] = 0;  // count at byte 12: nothing drawn
  // Non-indexed records at byte 16, stride 20; the third is beyond the count.
  const VkDrawIndirectCommand draws[3] = {{6, 1, first_of(3), 0}, {6, 1, first_of(7), 0}, {6, 1, first_of(15), 0}};
  for (int i = 0; i < 3; ++i) std::memcpy(&words[4 + 5 * i], &draws[i], sizeof(VkDrawIndirectCommand));
  // Indexed records at byte 128, stride 24; the third is beyond maxDrawCount.
  const VkDrawIndexedIndirectCommand indexed[3] = {
      {6, 1, 0, int32_t(first_of(8)), 0}, {3, 1, 6, int32_t(first_of(10)), 0}, {6, 1, 0, int32_t(first_of(15)), 0}};
  for (int i = 0; i < 3; ++i) std::memcpy(&words[32 + 6 * i], &indexed[i], sizeof(VkDrawIndexedIndirectCommand));
  // A record for the zero count at byte 256.
  std::memcpy(&words[64], &draws[2], sizeof(VkDrawIndirectCommand));

  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  Buffer index_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, indices);
  Buffer indirect_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, words);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  // The colours show each draw's gl_DrawID.
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height, VK_NULL_HANDLE,
                                              create_shader(ctx, draw_id_color_vert_spv))
                            .render_pass(target.render_pass)
                            .build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdBindIndexBuffer(cmd, index_buffer.buffer, 0, VK_INDEX_TYPE_UINT16);
    ctx.cmd_draw_multi(cmd, 3, &multi[0].info, 1, 0, sizeof(PaddedDraw));
    ctx.cmd_draw_multi_indexed(cmd, 3, &multi_indexed[0].info, 1, 0, sizeof(PaddedIndexedDraw), nullptr);
    ctx.cmd_draw_multi_indexed(cmd, 2, shared_offset, 1, 0, sizeof(VkMultiDrawIndexedInfoEXT), &rectangle_9);
    vkCmdDrawIndirectCount(cmd, indirect_buffer.buffer, 16, indirect_buffer.buffer, 4, 3, 20);
    vkCmdDrawIndexedIndirectCount(cmd, indirect_buffer.buffer, 128, indirect_buffer.buffer, 8, 2, 24);
    vkCmdDrawIndirectCount(cmd, indirect_buffer.buffer, 256, indirect_buffer.buffer, 12, 1, 16);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

}  // namespace

std::vector<Scene> geometry_scenes() {
  return {
      {"triangles", "vkCmdDraw with firstVertex, vertex buffer bind offset, clipping, shared edges", render_triangles},
      {"indexed_strip_restart", "indexed triangle strips, primitive restart with 16- and 32-bit indices, vertexOffset",
       render_indexed_strip_restart},
      {"instancing", "instance-rate vertex binding, gl_InstanceIndex, firstInstance", render_instancing},
      {"indirect_draw", "vkCmdDrawIndirect / vkCmdDrawIndexedIndirect with drawCount 2, offsets and strides",
       render_indirect_draw},
      {"multi_draw_and_indirect_count",
       "vkCmdDrawMulti(Indexed)EXT with strides and pVertexOffset, vkCmdDraw(Indexed)IndirectCount with counts "
       "below, above and at zero of maxDrawCount",
       render_multi_draw_and_indirect_count},
  };
}

}  // namespace pom::scenes
