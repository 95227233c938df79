// Rasterization-state scenes: polygon modes LINE and POINT (lavapipe's draw-module
// unfilled stage: culling first, clipped edges, the triangle's facing for gl_FrontFacing,
// and its offset stage's depth bias), depth clamp, and several viewports without a
// ViewportIndex output. (Clipping, subdivision and culling scenes are in
// scenes_rasterization.cpp.)
#include "scene_common.h"

#include "facing_color.frag.h"
#include "points.vert.h"
#include "pos_color.vert.h"
#include "vertex_color.frag.h"
#include "viewport_index.vert.h"

namespace pom::scenes {

namespace {

// Triangles of both windings (inside the view volume, or with `clipped` also crossing its
// sides and near plane) and a degenerate one; drawn as lines (no culling, then front faces
// culled with a facing-dependent colour and a stencil that treats front and back faces
// differently), then (`with_points`) as points.
SceneOutput render_polygon_modes_in(GpuContext& ctx, bool clipped, bool with_points) {
  const uint32_t width = 96, height = 72;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D24_UNORM_S8_UINT);

  std::vector<ColorVertex> vertices;
  SceneRandom random(8080);
  for (int triangle = 0; triangle < 14; ++triangle) {
    const float color[4] = {0.3f + 0.7f * random.next(), 0.3f + 0.7f * random.next(), random.next(), 1.0f};
    for (int corner = 0; corner < 3; ++corner)
      if (clipped)
        vertices.push_back({random.next() * 2.6f - 1.3f, random.next() * 2.6f - 1.3f, random.next() * 1.2f - 0.1f,
                            color[0], color[1], color[2], color[3]});
      else
        vertices.push_back({random.next() * 1.9f - 0.95f, random.next() * 1.9f - 0.95f, 0.05f + 0.9f * random.next(),
                            color[0], color[1], color[2], color[3]});
  }
  vertices.push_back({-0.5f, 0.7f, 0.5f, 1, 1, 1, 1});  // degenerate: all on one line
  vertices.push_back({0.0f, 0.7f, 0.5f, 1, 1, 1, 1});
  vertices.push_back({0.5f, 0.7f, 0.5f, 1, 1, 1, 1});
  const uint32_t count = static_cast<uint32_t>(vertices.size());
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkStencilOpState count_front{};
  count_front.failOp = count_front.depthFailOp = VK_STENCIL_OP_KEEP;
  count_front.passOp = VK_STENCIL_OP_INCREMENT_AND_CLAMP;
  count_front.compareOp = VK_COMPARE_OP_ALWAYS;
  count_front.compareMask = count_front.writeMask = 0xFF;
  VkStencilOpState invert_back = count_front;
  invert_back.passOp = VK_STENCIL_OP_INVERT;

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline lines = color_vertex_pipeline(ctx, layout, width, height)
                         .polygon_mode(VK_POLYGON_MODE_LINE)
                         .depth(true, true, VK_COMPARE_OP_LESS_OR_EQUAL)
                         .render_pass(target.render_pass)
                         .build(ctx);
  VkPipeline culled_facing_lines = PipelineBuilder(layout, create_shader(ctx, pos_color_vert_spv),
                                                   create_shader(ctx, facing_color_frag_spv))
                                       .vertex_binding(0, sizeof(ColorVertex))
                                       .vertex_attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0)
                                       .vertex_attribute(1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 12)
                                       .viewport(width, height)
                                       .polygon_mode(VK_POLYGON_MODE_LINE)
                                       .cull(VK_CULL_MODE_FRONT_BIT, VK_FRONT_FACE_CLOCKWISE)
                                       .stencil(count_front, invert_back)
                                       .render_pass(target.render_pass)
                                       .build(ctx);
  VkPipeline points = color_vertex_pipeline(ctx, layout, width, height)
                          .polygon_mode(VK_POLYGON_MODE_POINT)
                          .stencil(count_front, invert_back)
                          .render_pass(target.render_pass)
                          .build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, lines);
    vkCmdDraw(cmd, count, 1, 0, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, culled_facing_lines);
    vkCmdDraw(cmd, 24, 1, 0, 0);
    if (with_points) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, points);
      vkCmdDraw(cmd, count, 1, 0, 0);
    }
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Depth bias on polygon modes LINE and POINT (lavapipe: the draw module's offset stage, one
// offset per triangle in its vertices' z): triangles drawn filled first, then the same
// triangles again as lines and points with bias, so that per pixel the bias (against the
// filled plane, which a line's z does not follow across its width) decides which wins and
// the depth buffer holds the biased z. Constant, slope and clamped bias, pulling and
// pushing; lines and points also on triangles crossing the side and near planes (each fan
// triangle offset on its own) and lines on two zero-area triangles, whose slope is
// infinite or NaN and whose offset the clamp decides.
SceneOutput render_polygon_mode_depth_bias(GpuContext& ctx, VkFormat depth_format) {
  VkPhysicalDeviceFeatures features{};
  vkGetPhysicalDeviceFeatures(ctx.physical_device(), &features);
  require_feature(features.depthBiasClamp, "depthBiasClamp");
  const uint32_t width = 96, height = 72;
  RenderTarget target = create_render_target(ctx, width, height, depth_format);

  SceneRandom random(5150);
  std::vector<ColorVertex> vertices;
  auto add_triangles = [&](int count, bool crossing) {
    for (int triangle = 0; triangle < count; ++triangle) {
      const float shade = 0.15f + 0.3f * random.next();
      for (int corner = 0; corner < 3; ++corner)
        if (crossing)
          vertices.push_back({random.next() * 2.8f - 1.4f, random.next() * 2.8f - 1.4f, random.next() * 1.25f - 0.15f,
                              shade, shade, shade + 0.1f, 1.0f});
        else
          vertices.push_back({random.next() * 1.9f - 0.95f, random.next() * 1.9f - 0.95f, 0.05f + 0.9f * random.next(),
                              shade, shade, shade + 0.1f, 1.0f});
    }
  };
  add_triangles(10, false);
  const uint32_t inside_count = static_cast<uint32_t>(vertices.size());
  add_triangles(8, true);
  const uint32_t crossing_count = static_cast<uint32_t>(vertices.size()) - inside_count;
  // Zero area: one at one depth (slope 0 / 0), one sloped in depth (slope x / 0).
  const float grey = 0.5f;
  vertices.push_back({-0.6f, 0.8f, 0.5f, grey, grey, grey, 1});
  vertices.push_back({0.0f, 0.8f, 0.5f, grey, grey, grey, 1});
  vertices.push_back({0.6f, 0.8f, 0.5f, grey, grey, grey, 1});
  vertices.push_back({-0.7f, -0.85f, 0.2f, grey, grey, grey, 1});
  vertices.push_back({0.1f, -0.85f, 0.45f, grey, grey, grey, 1});
  vertices.push_back({0.7f, -0.85f, 0.8f, grey, grey, grey, 1});
  const uint32_t filled_count = static_cast<uint32_t>(vertices.size());
  // The same geometry again in a colour per biased draw.
  auto recolored = [&](float r, float g, float b) {
    const uint32_t first = static_cast<uint32_t>(vertices.size());
    for (uint32_t k = 0; k < filled_count; ++k) {
      ColorVertex v = vertices[k];
      v.r = r, v.g = g, v.b = b;
      vertices.push_back(v);
    }
    return first;
  };
  const uint32_t pulled_first = recolored(1.0f, 0.8f, 0.2f);
  const uint32_t pushed_first = recolored(0.2f, 0.9f, 1.0f);
  const uint32_t clamped_first = recolored(1.0f, 0.3f, 0.6f);
  const uint32_t slope_first = recolored(0.4f, 1.0f, 0.3f);
  const uint32_t points_first = recolored(1.0f, 1.0f, 1.0f);
  const uint32_t pushed_points_first = recolored(0.6f, 0.4f, 1.0f);
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  auto build = [&](VkPolygonMode mode, float constant, float slope, float clamp, VkCompareOp compare) {
    return color_vertex_pipeline(ctx, layout, width, height)
        .polygon_mode(mode)
        .depth(true, true, compare)
        .depth_bias(constant, slope, clamp)
        .render_pass(target.render_pass)
        .build(ctx);
  };
  VkPipeline filled = color_vertex_pipeline(ctx, layout, width, height)
                          .depth(true, true, VK_COMPARE_OP_LESS_OR_EQUAL)
                          .render_pass(target.render_pass)
                          .build(ctx);
  VkPipeline pulled_lines = build(VK_POLYGON_MODE_LINE, -1.0f, -0.75f, 0.0f, VK_COMPARE_OP_LESS);
  VkPipeline pushed_lines = build(VK_POLYGON_MODE_LINE, 1.0f, 0.25f, 0.0f, VK_COMPARE_OP_LESS_OR_EQUAL);
  VkPipeline clamped_lines = build(VK_POLYGON_MODE_LINE, -6.0f, -3.0f, -0.002f, VK_COMPARE_OP_LESS);
  VkPipeline slope_lines = build(VK_POLYGON_MODE_LINE, 0.0f, -1.0f, 0.0f, VK_COMPARE_OP_LESS);
  VkPipeline pulled_points = build(VK_POLYGON_MODE_POINT, -2.0f, -1.0f, -0.001f, VK_COMPARE_OP_LESS);
  VkPipeline pushed_points = build(VK_POLYGON_MODE_POINT, 3.0f, 0.5f, 0.0005f, VK_COMPARE_OP_LESS_OR_EQUAL);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, filled);
    vkCmdDraw(cmd, filled_count, 1, 0, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pulled_lines);
    vkCmdDraw(cmd, inside_count, 1, pulled_first, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pushed_lines);
    vkCmdDraw(cmd, inside_count, 1, pushed_first, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, clamped_lines);
    vkCmdDraw(cmd, filled_count - inside_count, 1, clamped_first + inside_count, 0);  // crossing and zero area
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, slope_lines);
    vkCmdDraw(cmd, crossing_count, 1, slope_first + inside_count, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pulled_points);
    vkCmdDraw(cmd, inside_count + crossing_count, 1, points_first, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pushed_points);
    vkCmdDraw(cmd, inside_count, 1, pushed_points_first, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// Polygon mode POINT on triangles outside the viewport, with wide points (points.vert:
// sizes 1 to 7.5 by vertex index, chosen through the index buffer): lavapipe clips them
// against the near and far planes only (the vertices made there are drawn when the
// clipper's edge flags say so), never against x/y, so a vertex just outside the viewport
// shows the part of its point that overlaps, one far outside (beyond the 2w guard band of
// the C clip test too) is culled by setup, and a triangle with all vertices outside one
// plane is culled. Depth LESS with writes, so the order of overlapping points counts.
SceneOutput render_polygon_mode_points_clipped(GpuContext& ctx) {
  const uint32_t width = 96, height = 72;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D32_SFLOAT);
  // points.vert: size(i) = 1 + 0.5 (i % 14) + 0.125 (i % 3); i and i + 42 have one size.
  struct Corner {
    float x, y, z;
    uint32_t size_index;
  };
  const Corner triangles[][3] = {
      {{0.5f, -0.8f, 0.5f, 27}, {1.04f, -0.7f, 0.4f, 13}, {0.6f, -0.5f, 0.6f, 5}},    // just outside right
      {{0.5f, -0.2f, 0.5f, 27}, {2.5f, 0.0f, 0.5f, 9}, {1.06f, 0.2f, 0.3f, 26}},      // far and just outside
      {{-0.8f, 0.5f, 0.5f, 12}, {-0.7f, 1.05f, 0.5f, 27}, {-0.5f, 0.6f, 0.5f, 20}},   // just outside bottom
      {{-1.03f, -0.3f, 0.5f, 25}, {-0.6f, 0.2f, 0.5f, 3}, {-3.0f, -0.1f, 0.5f, 11}},  // left
      {{-0.2f, -1.04f, 0.5f, 13}, {0.1f, -2.0f, 0.5f, 27}, {0.3f, -0.5f, 0.5f, 7}},   // top
      {{1.04f, 0.6f, 0.5f, 27}, {1.6f, 0.5f, 0.5f, 27}, {1.3f, 0.9f, 0.5f, 27}},      // all right: culled
      // Crossing the near plane (and the right one): equal sizes, the clipper's vertices drawn.
      {{0.4f, 0.5f, -0.5f, 27}, {1.04f, 0.6f, 0.5f, 69}, {0.5f, 0.8f, 0.5f, 111}},
      {{-0.4f, -0.5f, 0.2f, 12}, {-0.1f, -0.6f, -0.6f, 54}, {-0.3f, -0.1f, 0.9f, 96}},
      // Crossing the far plane, with a vertex just outside the top.
      {{0.0f, -1.04f, 0.9f, 26}, {0.3f, -0.4f, 1.6f, 68}, {-0.2f, -0.3f, 0.7f, 110}},
  };
  std::vector<ColorVertex> vertices;
  std::vector<bool> used;
  std::vector<uint32_t> indices;
  SceneRandom random(7001);
  for (const auto& triangle : triangles) {
    const float color[3] = {0.3f + 0.7f * random.next(), 0.3f + 0.7f * random.next(), random.next()};
    for (const Corner& c : triangle) {
      // Each corner its own vertex, at the first free index with the size it asks for.
      uint32_t index = c.size_index;
      while (index < used.size() && used[index]) index += 42;
      if (index >= vertices.size()) {
        vertices.resize(index + 1, ColorVertex{0, 0, 0.5f, 0, 0, 0, 1});
        used.resize(index + 1, false);
      }
      used[index] = true;
      vertices[index] = ColorVertex{c.x, c.y, c.z, color[0], color[1], color[2], 1};
      indices.push_back(index);
    }
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  Buffer index_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, indices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline points =
      PipelineBuilder(layout, create_shader(ctx, points_vert_spv), create_shader(ctx, vertex_color_frag_spv))
          .vertex_binding(0, sizeof(ColorVertex))
          .vertex_attribute(0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0)
          .vertex_attribute(1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 3 * sizeof(float))
          .polygon_mode(VK_POLYGON_MODE_POINT)
          .depth(true, true, VK_COMPARE_OP_LESS)
          .viewport(width, height)
          .render_pass(target.render_pass)
          .build(ctx);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindIndexBuffer(cmd, index_buffer.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, points);
    vkCmdDrawIndexed(cmd, static_cast<uint32_t>(indices.size()), 1, 0, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

SceneOutput render_polygon_modes(GpuContext& ctx) { return render_polygon_modes_in(ctx, false, true); }
SceneOutput render_polygon_modes_clipped(GpuContext& ctx) { return render_polygon_modes_in(ctx, true, true); }
SceneOutput render_polygon_mode_lines_clipped(GpuContext& ctx) { return render_polygon_modes_in(ctx, true, false); }

// Triangles whose depth crosses the near and far planes, drawn with depth clamp (not
// clipped in z; depth clamped to the viewport's [0.25, 0.75]) and depth LESS, then the same
// without clamp in a second viewport depth range for comparison.
SceneOutput render_depth_clamp(GpuContext& ctx) {
  const uint32_t width = 80, height = 64;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D32_SFLOAT);
  std::vector<ColorVertex> vertices;
  SceneRandom random(1234);
  for (int triangle = 0; triangle < 12; ++triangle) {
    const float color[4] = {random.next(), random.next(), random.next(), 1.0f};
    for (int corner = 0; corner < 3; ++corner)
      vertices.push_back({random.next() * 2.2f - 1.1f, random.next() * 2.2f - 1.1f, random.next() * 2.4f - 0.7f,
                          color[0], color[1], color[2], color[3]});
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  auto pipeline = [&](bool clamp) {
    return color_vertex_pipeline(ctx, layout, width, height)
        .depth_clamp(clamp)
        .depth(true, true, VK_COMPARE_OP_LESS)
        .dynamic_state(VK_DYNAMIC_STATE_VIEWPORT)
        .dynamic_state(VK_DYNAMIC_STATE_SCISSOR)
        .render_pass(target.render_pass)
        .build(ctx);
  };
  VkPipeline clamped = pipeline(true);
  VkPipeline clipped = pipeline(false);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    const VkRect2D scissor{{0, 0}, {width, height}};
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    const VkViewport narrow{0.0f, 0.0f, float(width), float(height), 0.25f, 0.75f};
    vkCmdSetViewport(cmd, 0, 1, &narrow);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, clamped);
    vkCmdDraw(cmd, 24, 1, 0, 0);
    const VkViewport inverted{0.0f, 0.0f, float(width), float(height), 0.9f, 0.1f};
    vkCmdSetViewport(cmd, 0, 1, &inverted);
    vkCmdDraw(cmd, 6, 1, 24, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, clipped);
    vkCmdDraw(cmd, 6, 1, 30, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// A pipeline with three viewports and scissors and a vertex shader that writes no
// ViewportIndex: every primitive uses viewport 0 and scissor 0 (set with one command, then
// viewport 0 alone changed by a second).
SceneOutput render_several_viewports(GpuContext& ctx) {
  const uint32_t width = 88, height = 66;
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D32_SFLOAT);
  std::vector<ColorVertex> vertices;
  SceneRandom random(4321);
  for (int triangle = 0; triangle < 10; ++triangle) {
    const float color[4] = {random.next(), random.next(), random.next(), 1.0f};
    for (int corner = 0; corner < 3; ++corner)
      vertices.push_back({random.next() * 2.4f - 1.2f, random.next() * 2.4f - 1.2f, random.next(), color[0], color[1],
                          color[2], color[3]});
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height)
                            .depth(true, true, VK_COMPARE_OP_LESS)
                            .dynamic_state(VK_DYNAMIC_STATE_VIEWPORT)
                            .dynamic_state(VK_DYNAMIC_STATE_SCISSOR)
                            .viewport_count(3)
                            .render_pass(target.render_pass)
                            .build(ctx);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    const VkViewport viewports[3] = {{4.0f, 3.0f, 60.0f, 50.0f, 0.0f, 1.0f},
                                     {40.0f, 30.0f, 40.0f, 30.0f, 0.0f, 1.0f},
                                     {0.0f, 0.0f, float(width), float(height), 0.5f, 1.0f}};
    const VkRect2D scissors[3] = {{{2, 5}, {70, 50}}, {{0, 0}, {width, height}}, {{40, 30}, {10, 10}}};
    vkCmdSetViewport(cmd, 0, 3, viewports);
    vkCmdSetScissor(cmd, 0, 3, scissors);
    vkCmdDraw(cmd, 15, 1, 0, 0);
    const VkViewport moved{20.0f, 10.0f, 66.0f, 52.0f, 0.0f, 1.0f};
    vkCmdSetViewport(cmd, 0, 1, &moved);
    vkCmdDraw(cmd, 15, 1, 15, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// A vertex shader writing gl_ViewportIndex per triangle (viewport_index.vert: 0..3, then
// out-of-range 17 and -3, which mean viewport 0) over four viewports and scissors, one
// of them smaller than its viewport; `depth_ranges_differ` gives viewport 2 another depth
// range, which the layer hands to the driver (its fragment processors clamp depth to one
// range per run).
SceneOutput render_viewport_index(GpuContext& ctx, bool depth_ranges_differ) {
  const uint32_t width = 96, height = 72;
  VkPhysicalDeviceVulkan12Features features12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &features12;
  vkGetPhysicalDeviceFeatures2(ctx.physical_device(), &features);
  require_feature(features12.shaderOutputViewportIndex && features12.shaderOutputLayer,
                  "shaderOutputViewportIndex and shaderOutputLayer");
  require_feature(features.features.multiViewport, "multiViewport");
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_D32_SFLOAT);
  std::vector<ColorVertex> vertices = random_triangles(2718, 36, 0.0f, 1.0f, 1.0f);
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height, VK_NULL_HANDLE,
                                              create_shader(ctx, viewport_index_vert_spv))
                            .depth(true, true, VK_COMPARE_OP_LESS)
                            .dynamic_state(VK_DYNAMIC_STATE_VIEWPORT)
                            .dynamic_state(VK_DYNAMIC_STATE_SCISSOR)
                            .viewport_count(4)
                            .render_pass(target.render_pass)
                            .build(ctx);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    bind_vertex_buffer(cmd, vertex_buffer);
    const VkViewport viewports[4] = {{0.0f, 0.0f, 48.0f, 36.0f, 0.0f, 1.0f},
                                     {48.0f, 0.0f, 48.0f, 36.0f, 0.0f, 1.0f},
                                     {0.0f, 36.0f, 48.0f, 36.0f, depth_ranges_differ ? 0.25f : 0.0f, 1.0f},
                                     {40.0f, 30.0f, 56.0f, 42.0f, 0.0f, 1.0f}};
    const VkRect2D scissors[4] = {{{0, 0}, {width, height}}, {{52, 4}, {40, 28}}, {{0, 36}, {48, 36}},
                                  {{30, 20}, {66, 52}}};
    vkCmdSetViewport(cmd, 0, 4, viewports);
    vkCmdSetScissor(cmd, 0, 4, scissors);
    vkCmdDraw(cmd, static_cast<uint32_t>(vertices.size()), 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

}  // namespace

std::vector<Scene> rasterization_state_scenes() {
  return {
      {"polygon_modes", "polygon mode LINE (with and without culling, gl_FrontFacing, two-sided stencil) and "
                        "POINT on culled and degenerate triangles",
       render_polygon_modes},
      {"polygon_modes_clipped", "polygon modes LINE and POINT on triangles that need clipping",
       render_polygon_modes_clipped},
      {"polygon_mode_points_clipped", "polygon mode POINT with wide points on triangles outside the viewport and "
                                      "across the near and far planes: clipped in z only, never in x/y",
       render_polygon_mode_points_clipped},
      {"polygon_mode_depth_bias_d24", "depth bias (constant, slope, clamp; pulling and pushing) on polygon modes "
                                      "LINE (also clipped and zero-area triangles) and POINT over the filled "
                                      "triangles, on D24_UNORM_S8_UINT",
       [](GpuContext& ctx) { return render_polygon_mode_depth_bias(ctx, VK_FORMAT_D24_UNORM_S8_UINT); }},
      {"polygon_mode_depth_bias_d32", "depth bias (constant, slope, clamp; pulling and pushing) on polygon modes "
                                      "LINE (also clipped and zero-area triangles) and POINT over the filled "
                                      "triangles, on D32_SFLOAT",
       [](GpuContext& ctx) { return render_polygon_mode_depth_bias(ctx, VK_FORMAT_D32_SFLOAT); }},
      {"polygon_mode_lines_clipped", "polygon mode LINE on triangles that need clipping: the clipper's edge flags, "
                                     "no edges along the view volume",
       render_polygon_mode_lines_clipped},
      {"depth_clamp", "depthClampEnable: no near/far clipping, depth clamped to the viewport range (also an "
                      "inverted one)",
       render_depth_clamp},
      {"several_viewports", "viewportCount 3 without a ViewportIndex output: viewport 0 and scissor 0 apply",
       render_several_viewports},
      {"viewport_index", "gl_ViewportIndex written by the vertex shader: per-triangle viewport and scissor out of "
                         "four, out-of-range indices meaning viewport 0",
       [](GpuContext& ctx) { return render_viewport_index(ctx, false); }},
      {"viewport_index_depth_ranges", "gl_ViewportIndex over viewports of different depth ranges (goes to the driver)",
       [](GpuContext& ctx) { return render_viewport_index(ctx, true); }},
  };
}

}  // namespace pom::scenes
