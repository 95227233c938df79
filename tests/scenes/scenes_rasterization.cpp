// Rasterization and geometry-stage scenes: clipping against each of the six clip planes (and
// behind the eye), giant triangles far outside the viewport that the geometry stage splits
// into 64x64 stamps, 20 000 tiny triangles, every cull mode with both front faces on lists,
// strips and fans (and a flipped viewport), viewports and scissors changing between draws,
// 50 draws switching among six pipelines, and discard in the fragment shader.
#include "scene_common.h"

#include "discard.frag.h"
#include "front_facing.frag.h"

#include <array>
#include <cmath>
#include <vector>

namespace pom::scenes {

namespace {

// A vertex given in normalised device coordinates and w: clip = (ndc * w, w).
HomogeneousVertex perspective_vertex(float x, float y, float z, float w, float r, float g, float b) {
  return {x * w, y * w, z * w, w, r, g, b, 1.0f};
}

// Triangles that each cross one clip plane (x = -w, x = w, y = -w, y = w, z = 0, z = w) with
// w varying per vertex, one across three planes at a corner, one with a vertex behind the
// eye (w < 0), and one across all six; depth tested and compared.
SceneOutput render_clip_planes(GpuContext& ctx) {
  const uint32_t width = 96, height = 96;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D32_SFLOAT);
  const std::vector<HomogeneousVertex> vertices = {
      // x = -w
      perspective_vertex(-1.8f, -0.5f, 0.4f, 1.0f, 1, 0.2f, 0.2f), perspective_vertex(-0.4f, -0.8f, 0.5f, 2.0f, 1, 0.6f, 0.2f),
      perspective_vertex(-0.6f, 0.3f, 0.6f, 0.5f, 1, 0.2f, 0.6f),
      // x = w
      perspective_vertex(1.7f, 0.4f, 0.3f, 1.5f, 0.2f, 1, 0.2f), perspective_vertex(0.3f, 0.7f, 0.5f, 1.0f, 0.6f, 1, 0.2f),
      perspective_vertex(0.5f, -0.2f, 0.4f, 3.0f, 0.2f, 1, 0.6f),
      // y = -w
      perspective_vertex(-0.3f, -1.9f, 0.5f, 1.0f, 0.2f, 0.2f, 1), perspective_vertex(0.4f, -0.3f, 0.5f, 2.0f, 0.6f, 0.2f, 1),
      perspective_vertex(-0.5f, -0.4f, 0.5f, 1.2f, 0.2f, 0.6f, 1),
      // y = w
      perspective_vertex(0.2f, 1.8f, 0.5f, 2.0f, 1, 1, 0.2f), perspective_vertex(0.6f, 0.2f, 0.3f, 1.0f, 1, 0.6f, 0.6f),
      perspective_vertex(-0.1f, 0.5f, 0.7f, 0.7f, 0.6f, 1, 0.6f),
      // z = 0 (near)
      perspective_vertex(-0.5f, 0.5f, -0.6f, 1.0f, 0.2f, 1, 1), perspective_vertex(0.5f, 0.6f, 0.5f, 1.0f, 0.6f, 0.6f, 1),
      perspective_vertex(0.0f, -0.1f, 0.6f, 1.5f, 0.2f, 0.6f, 0.6f),
      // z = w (far)
      perspective_vertex(-0.3f, -0.6f, 1.7f, 1.0f, 1, 0.2f, 1), perspective_vertex(0.6f, -0.5f, 0.2f, 2.0f, 1, 0.6f, 1),
      perspective_vertex(0.1f, 0.2f, 0.5f, 1.0f, 0.6f, 0.2f, 0.6f),
      // x = -w, y = -w and z = 0 at once
      perspective_vertex(-1.9f, -1.7f, -0.4f, 1.0f, 0.9f, 0.9f, 0.9f), perspective_vertex(0.2f, -0.1f, 0.5f, 1.0f, 0.5f, 0.5f, 0.5f),
      perspective_vertex(-0.1f, 0.3f, 0.3f, 2.0f, 0.3f, 0.3f, 0.3f),
      // one vertex behind the eye
      perspective_vertex(0.3f, 0.3f, 0.5f, 1.0f, 0.9f, 0.5f, 0.1f), perspective_vertex(0.8f, 0.1f, 0.5f, 1.0f, 0.1f, 0.5f, 0.9f),
      {0.5f, 0.9f, 0.2f, -1.0f, 0.5f, 0.9f, 0.1f, 1.0f},
      // all six planes
      {-3.0f, -3.0f, -1.0f, 1.0f, 0.8f, 0.3f, 0.1f, 1.0f}, {3.0f, -2.0f, 2.0f, 1.0f, 0.1f, 0.8f, 0.3f, 1.0f},
      {0.0f, 3.0f, 0.5f, 1.0f, 0.3f, 0.1f, 0.8f, 1.0f},
  };
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = homogeneous_pipeline(ctx, layout, width, height)
                            .depth(true, true, VK_COMPARE_OP_LESS)
                            .render_pass(target.render_pass)
                            .build(ctx);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdDraw(cmd, 3, 1, 24, 0);  // the all-planes triangle first, far behind the others in places
    vkCmdDraw(cmd, 24, 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Triangles tens to thousands of viewports wide (the guard band, and 64x64-stamp
// subdivision of whatever survives clipping), with colour and depth interpolated from
// far-away vertices; a perspective one, then translucent giant triangles over them.
SceneOutput render_giant_triangles(GpuContext& ctx) {
  const uint32_t width = 128, height = 96;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D32_SFLOAT);
  const std::vector<HomogeneousVertex> vertices = {
      // Covers the whole viewport from 40-70 viewports away.
      {-40.0f, -40.0f, 0.5f, 1.0f, 1, 0, 0, 1}, {60.0f, -30.0f, 0.2f, 1.0f, 0, 1, 0, 1}, {-20.0f, 70.0f, 0.9f, 1.0f, 0, 0, 1, 1},
      // Thousands of viewports away, crossing the viewport diagonally.
      {-9000.0f, 8000.0f, 0.1f, 1.0f, 1, 1, 0, 1}, {9500.0f, -8700.0f, 0.3f, 1.0f, 0, 1, 1, 1}, {9000.0f, 9000.0f, 0.2f, 1.0f, 1, 0, 1, 1},
      // Perspective: w from 0.25 to 4 across the viewport.
      {-3.0f, -3.0f, 0.0f, 0.25f, 0.9f, 0.6f, 0.1f, 1}, {12.0f, -1.0f, 0.5f, 4.0f, 0.1f, 0.6f, 0.9f, 1},
      {-2.0f, 8.0f, 1.0f, 4.0f, 0.6f, 0.1f, 0.9f, 1},
      // Translucent: 16 viewports wide but thin, and one enclosing everything.
      {-8.0f, -0.5f, 0.05f, 1.0f, 1, 1, 1, 0.5f}, {8.0f, -0.3f, 0.05f, 1.0f, 0, 0, 0, 0.5f}, {0.1f, 0.9f, 0.05f, 1.0f, 1, 0, 0, 0.5f},
      {-500.0f, -500.0f, 0.01f, 1.0f, 0.2f, 0.9f, 0.2f, 0.25f}, {500.0f, -500.0f, 0.01f, 1.0f, 0.9f, 0.2f, 0.2f, 0.25f},
      {0.0f, 500.0f, 0.01f, 1.0f, 0.2f, 0.2f, 0.9f, 0.25f},
  };
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline opaque = homogeneous_pipeline(ctx, layout, width, height)
                          .depth(true, true, VK_COMPARE_OP_LESS)
                          .render_pass(target.render_pass)
                          .build(ctx);
  VkPipeline translucent = homogeneous_pipeline(ctx, layout, width, height)
                               .depth(true, false, VK_COMPARE_OP_LESS_OR_EQUAL)
                               .blend(alpha_over_blend())
                               .render_pass(target.render_pass)
                               .build(ctx);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, opaque);
    vkCmdDraw(cmd, 9, 1, 0, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, translucent);
    vkCmdDraw(cmd, 6, 1, 9, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// 20 000 triangles a quarter of a pixel to 1.25 pixels across at random places and depths
// in one draw (many cover no pixel centre at all), depth tested on D16. (Larger ones make
// more quads, and with one-entry FIFOs every quad costs machine rounds: 0.3-3 pixels took
// 55 s in that registration, this size about 20 s.)
SceneOutput render_tiny_triangles(GpuContext& ctx) {
  const uint32_t width = 128, height = 128, triangle_count = 20000;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D16_UNORM);
  std::vector<ColorVertex> vertices;
  vertices.reserve(3 * triangle_count);
  SceneRandom random(20000);
  const float pixel = 2.0f / float(width);
  for (uint32_t t = 0; t < triangle_count; ++t) {
    const float cx = random.next() * 2.1f - 1.05f, cy = random.next() * 2.1f - 1.05f, z = random.next();
    const float size = pixel * (0.25f + 1.0f * random.next());
    const float r = random.next(), g = random.next(), b = random.next();
    for (int corner = 0; corner < 3; ++corner) {
      const float angle = 2.0943951f * float(corner) + 6.2831853f * random.next() * 0.2f;
      vertices.push_back({cx + size * std::cos(angle), cy + size * std::sin(angle), z, r, g, b, 1.0f});
    }
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height)
                            .depth(true, true, VK_COMPARE_OP_LESS)
                            .render_pass(target.render_pass)
                            .build(ctx);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdDraw(cmd, static_cast<uint32_t>(vertices.size()), 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Vertices of one shape for `topology` in a unit square, to be placed in half a cell.
std::vector<std::array<float, 2>> cull_shape(VkPrimitiveTopology topology) {
  switch (topology) {
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP:
      return {{0.1f, 0.1f}, {0.2f, 0.9f}, {0.5f, 0.15f}, {0.55f, 0.85f}, {0.9f, 0.2f}, {0.85f, 0.95f}};
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN: {
      std::vector<std::array<float, 2>> fan = {{0.5f, 0.5f}};
      for (int k = 0; k < 6; ++k)
        fan.push_back({0.5f + 0.42f * std::cos(1.0471976f * float(k)), 0.5f + 0.42f * std::sin(1.0471976f * float(k))});
      return fan;
    }
    default:  // two triangles of opposite winding
      return {{0.1f, 0.1f}, {0.9f, 0.2f}, {0.3f, 0.9f}, {0.2f, 0.5f}, {0.9f, 0.4f}, {0.8f, 0.95f}};
  }
}

// Eight cells, one pipeline each: cull mode NONE / FRONT / BACK / FRONT_AND_BACK times front
// face CCW / CW, on triangle lists, strips and fans in turn; each cell draws its shape and
// its mirror image (opposite winding). front_facing.frag colours back faces in the
// complement. The last two cells use a negative-height viewport, which flips the winding.
SceneOutput render_cull_and_front_face(GpuContext& ctx) {
  const uint32_t width = 128, height = 64, columns = 4, rows = 2;
  RenderTarget target = create_render_target(ctx, width, height);
  const VkCullModeFlags cull_modes[4] = {VK_CULL_MODE_NONE, VK_CULL_MODE_FRONT_BIT, VK_CULL_MODE_BACK_BIT,
                                         VK_CULL_MODE_FRONT_AND_BACK};
  const VkPrimitiveTopology topologies[3] = {VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP,
                                             VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN};
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkShaderModule fragment = create_shader(ctx, front_facing_frag_spv);

  struct CellDraw {
    VkPipeline pipeline;
    uint32_t first, count;  // each of the two halves has `count` vertices
  };
  std::vector<ColorVertex> vertices;
  std::vector<CellDraw> draws;
  for (uint32_t cell = 0; cell < columns * rows; ++cell) {
    const VkPrimitiveTopology topology = topologies[cell % 3];
    const VkFrontFace front_face = cell < 4 ? VK_FRONT_FACE_COUNTER_CLOCKWISE : VK_FRONT_FACE_CLOCKWISE;
    draws.push_back({color_vertex_pipeline(ctx, layout, width, height, fragment)
                         .topology(topology)
                         .cull(cull_modes[(cell + cell / 4) % 4], front_face)
                         .dynamic_state(VK_DYNAMIC_STATE_VIEWPORT)
                         .render_pass(target.render_pass)
                         .build(ctx),
                     static_cast<uint32_t>(vertices.size()), 0});
    const ClipRect r = clip_rect_of(grid_cell(cell, columns, rows, width, height), width, height, 1.0f);
    const float half_width = 0.5f * (r.x1 - r.x0);
    const std::vector<std::array<float, 2>> shape = cull_shape(topology);
    draws.back().count = static_cast<uint32_t>(shape.size());
    for (int mirrored = 0; mirrored < 2; ++mirrored)
      for (size_t i = 0; i < shape.size(); ++i) {
        const float x = mirrored ? r.x1 - shape[i][0] * half_width : r.x0 + shape[i][0] * half_width;
        const float shade = float(i) / float(shape.size());
        vertices.push_back({x, r.y0 + shape[i][1] * (r.y1 - r.y0), 0.5f, 0.9f, shade, 0.2f + 0.1f * float(cell), 1});
      }
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    bind_vertex_buffer(cmd, vertex_buffer);
    const VkViewport upright{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    const VkViewport flipped{0.0f, float(height), float(width), -float(height), 0.0f, 1.0f};
    for (uint32_t cell = 0; cell < draws.size(); ++cell) {
      vkCmdSetViewport(cmd, 0, 1, cell >= 6 ? &flipped : &upright);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draws[cell].pipeline);
      vkCmdDraw(cmd, draws[cell].count, 1, draws[cell].first, 0);
      vkCmdDraw(cmd, draws[cell].count, 1, draws[cell].first + draws[cell].count, 0);
    }
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// The same triangles drawn eight times under dynamic viewports (offset, fractional,
// partly outside the framebuffer, reversed and narrowed depth ranges) and scissors (inner
// rectangles, one reaching past the framebuffer), depth tested with LESS_OR_EQUAL.
SceneOutput render_viewport_scissor_changes(GpuContext& ctx) {
  const uint32_t width = 96, height = 64;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D32_SFLOAT);
  Buffer vertex_buffer =
      create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, random_triangles(3434, 6, 0.1f, 0.8f, 1.0f));
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height)
                            .depth(true, true, VK_COMPARE_OP_LESS_OR_EQUAL)
                            .dynamic_state(VK_DYNAMIC_STATE_VIEWPORT)
                            .dynamic_state(VK_DYNAMIC_STATE_SCISSOR)
                            .render_pass(target.render_pass)
                            .build(ctx);
  const VkViewport viewports[8] = {
      {0.0f, 0.0f, 96.0f, 64.0f, 0.0f, 1.0f},      {10.5f, 4.25f, 40.0f, 30.0f, 0.0f, 1.0f},
      {50.0f, 30.0f, 70.0f, 50.0f, 0.2f, 0.6f},    {-20.0f, -10.0f, 60.0f, 40.0f, 1.0f, 0.0f},
      {30.0f, 2.0f, 20.0f, 60.0f, 0.5f, 0.5f},     {0.0f, 40.0f, 96.0f, 24.0f, 0.0f, 0.3f},
      {60.75f, 0.5f, 33.5f, 27.25f, 0.9f, 0.1f},   {5.0f, 5.0f, 86.0f, 54.0f, 0.0f, 1.0f},
  };
  const VkRect2D scissors[8] = {
      {{0, 0}, {96, 64}},  {{12, 6}, {30, 20}}, {{40, 20}, {200, 200}}, {{0, 0}, {40, 30}},
      {{28, 0}, {10, 64}}, {{0, 44}, {96, 12}}, {{62, 2}, {30, 24}},    {{20, 10}, {1, 40}},
  };
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    for (int i = 0; i < 8; ++i) {
      vkCmdSetViewport(cmd, 0, 1, &viewports[i]);
      vkCmdSetScissor(cmd, 0, 1, &scissors[i]);
      vkCmdDraw(cmd, 18, 1, 0, 0);
    }
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// 50 draws, each of two small random triangles (or their edges as lines), switching in a
// fixed pseudo-random order among six pipelines: opaque with depth, alpha "over" without
// depth writes, additive, back-face culled, GREATER depth test, and a line list.
SceneOutput render_many_pipelines(GpuContext& ctx) {
  const uint32_t width = 96, height = 96, draw_count = 50;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D32_SFLOAT);
  std::vector<ColorVertex> vertices;
  SceneRandom random(5050);
  for (uint32_t draw = 0; draw < draw_count; ++draw) {
    const float cx = random.next() * 1.6f - 0.8f, cy = random.next() * 1.6f - 0.8f;
    for (int corner = 0; corner < 6; ++corner)
      vertices.push_back({cx + 0.5f * (random.next() - 0.5f), cy + 0.5f * (random.next() - 0.5f), random.next(),
                          random.next(), random.next(), random.next(), 0.3f + 0.6f * random.next()});
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  auto base = [&] { return color_vertex_pipeline(ctx, layout, width, height).render_pass(target.render_pass); };
  VkPipelineColorBlendAttachmentState additive = alpha_over_blend();
  additive.srcColorBlendFactor = additive.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
  const VkPipeline pipelines[6] = {
      base().depth(true, true, VK_COMPARE_OP_LESS).build(ctx),
      base().depth(true, false, VK_COMPARE_OP_LESS).blend(alpha_over_blend()).build(ctx),
      base().blend(additive).build(ctx),
      base().depth(true, true, VK_COMPARE_OP_LESS_OR_EQUAL).cull(VK_CULL_MODE_BACK_BIT).build(ctx),
      base().depth(true, true, VK_COMPARE_OP_GREATER).build(ctx),
      base().topology(VK_PRIMITIVE_TOPOLOGY_LINE_LIST).depth(true, false, VK_COMPARE_OP_ALWAYS).build(ctx),
  };
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    ClearValues clear;
    clear.depth = 0.7f;
    begin_render_pass(cmd, target, clear);
    bind_vertex_buffer(cmd, vertex_buffer);
    for (uint32_t draw = 0; draw < draw_count; ++draw) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines[(draw * 7 + draw / 6) % 6]);
      vkCmdDraw(cmd, 6, 1, 6 * draw, 0);
    }
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// discard.frag drops a stripe pattern and dark fragments while writing depth and stencil
// (REPLACE 1); a nearer full-screen rectangle then shows, through stencil EQUAL 0, every
// pixel no surviving fragment touched, and a farther one shows the depth left behind.
SceneOutput render_discard(GpuContext& ctx) {
  const uint32_t width = 80, height = 60;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D24_UNORM_S8_UINT);
  std::vector<ColorVertex> vertices = random_triangles(6006, 10, 0.2f, 0.5f, 1.0f);  // 0-29
  const float unmarked[4] = {0.1f, 0.2f, 0.6f, 1.0f};
  const float behind[4] = {0.9f, 0.9f, 0.9f, 1.0f};
  add_rectangle(vertices, -1, -1, 0.2f, 1, 0.1f, unmarked);  // 30-35: left part, nearest
  add_rectangle(vertices, 0.0f, -1, 1, 1, 0.6f, behind);     // 36-41: right part, behind some
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  const VkStencilOpState mark{VK_STENCIL_OP_KEEP, VK_STENCIL_OP_REPLACE, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_ALWAYS,
                              0xFF, 0xFF, 1};
  const VkStencilOpState unmarked_only{VK_STENCIL_OP_KEEP, VK_STENCIL_OP_INCREMENT_AND_CLAMP, VK_STENCIL_OP_KEEP,
                                       VK_COMPARE_OP_EQUAL, 0xFF, 0xFF, 0};
  VkPipeline discarding = color_vertex_pipeline(ctx, layout, width, height, create_shader(ctx, discard_frag_spv))
                              .depth(true, true, VK_COMPARE_OP_LESS)
                              .stencil(mark, mark)
                              .render_pass(target.render_pass)
                              .build(ctx);
  VkPipeline show_unmarked = color_vertex_pipeline(ctx, layout, width, height)
                                 .depth(true, true, VK_COMPARE_OP_LESS)
                                 .stencil(unmarked_only, unmarked_only)
                                 .render_pass(target.render_pass)
                                 .build(ctx);
  VkPipeline show_depth = color_vertex_pipeline(ctx, layout, width, height)
                              .depth(true, false, VK_COMPARE_OP_LESS)
                              .render_pass(target.render_pass)
                              .build(ctx);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, discarding);
    vkCmdDraw(cmd, 30, 1, 0, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, show_unmarked);
    vkCmdDraw(cmd, 6, 1, 30, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, show_depth);
    vkCmdDraw(cmd, 6, 1, 36, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

}  // namespace

std::vector<Scene> rasterization_scenes() {
  return {
      {"clip_planes", "triangles crossing each of the six clip planes with perspective w, three at once, all six, "
                      "a vertex behind the eye; depth compared",
       render_clip_planes},
      {"giant_triangles", "triangles 16 to 18 000 viewports wide: guard band, clipping, 64x64-stamp subdivision, "
                          "attribute interpolation from far vertices, perspective, blending over them",
       render_giant_triangles},
      {"tiny_triangles", "20 000 triangles of 0.25 to 1.25 pixels in one draw on 128x128, D16 depth test",
       render_tiny_triangles},
      {"cull_and_front_face", "cull NONE/FRONT/BACK/FRONT_AND_BACK x front face CCW/CW on lists, strips and fans, "
                              "gl_FrontFacing, negative-height viewport",
       render_cull_and_front_face},
      {"viewport_scissor_changes", "dynamic viewport and scissor changed between draws: offsets, fractional, "
                                   "outside the framebuffer, reversed and narrowed depth ranges",
       render_viewport_scissor_changes},
      {"many_pipelines", "50 draws switching among 6 pipelines (blend, depth compare, cull, line list)",
       render_many_pipelines},
      {"discard", "discard in the fragment shader with depth and stencil writes; what discarded fragments leave",
       render_discard},
  };
}

}  // namespace pom::scenes
