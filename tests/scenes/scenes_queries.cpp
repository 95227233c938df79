// Query scenes: occlusion queries (precise and not) and timestamps inside a render pass,
// which the layer answers from its fragment processors' counts, and an occlusion query
// active across a whole render pass, which makes the layer give that pass to the driver.
// The images and every query result (SceneOutput::values) must equal native ones.
#include "scene_common.h"

namespace pom::scenes {

namespace {

constexpr uint32_t kWidth = 83, kHeight = 61;  // not multiples of a quad or a tile

VkQueryPool create_query_pool(GpuContext& ctx, VkQueryType type, uint32_t count) {
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = type;
  info.queryCount = count;
  VkQueryPool pool = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateQueryPool(ctx.device(), &info, nullptr, &pool));
  return pool;
}

std::vector<uint64_t> read_queries(GpuContext& ctx, VkQueryPool pool, uint32_t count) {
  std::vector<uint64_t> results(count);
  POM_CHECK_VK(vkGetQueryPoolResults(ctx.device(), pool, 0, count, sizeof(uint64_t) * count, results.data(),
                                     sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  return results;
}

// Geometry shared by both scenes: a large far rectangle (vertices 0-5), a near one that
// hides part of it (6-11), one entirely behind the near one (12-17), a random triangle
// fan of small triangles (18-...).
struct QueryGeometry {
  std::vector<ColorVertex> vertices;
  uint32_t small_first = 0, small_count = 0;
};

QueryGeometry query_geometry() {
  QueryGeometry g;
  const float far_color[4] = {0.8f, 0.3f, 0.2f, 1};
  const float near_color[4] = {0.2f, 0.7f, 0.3f, 1};
  const float hidden_color[4] = {1, 1, 1, 1};
  add_rectangle(g.vertices, -0.9f, -0.8f, 0.85f, 0.9f, 0.7f, far_color);
  add_rectangle(g.vertices, -0.3f, -0.5f, 0.6f, 0.4f, 0.2f, near_color);
  add_rectangle(g.vertices, -0.2f, -0.4f, 0.5f, 0.3f, 0.5f, hidden_color);
  g.small_first = static_cast<uint32_t>(g.vertices.size());
  SceneRandom random(7);
  for (int triangle = 0; triangle < 40; ++triangle) {
    const float cx = random.next() * 2 - 1, cy = random.next() * 2 - 1, z = random.next();
    const float color[4] = {random.next(), random.next(), random.next(), 1};
    for (int corner = 0; corner < 3; ++corner)
      g.vertices.push_back({cx + 0.2f * (random.next() - 0.5f), cy + 0.2f * (random.next() - 0.5f), z, color[0],
                            color[1], color[2], color[3]});
  }
  g.small_count = static_cast<uint32_t>(g.vertices.size()) - g.small_first;
  return g;
}

// What both scenes draw with: the target (D32 depth), the geometry and a depth-LESS pipeline.
struct QuerySetup {
  RenderTarget target;
  QueryGeometry geometry;
  Buffer vertex_buffer;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline depth_less = VK_NULL_HANDLE;
};

QuerySetup query_setup(GpuContext& ctx) {
  QuerySetup q;
  q.target = create_render_target(ctx, kWidth, kHeight, VK_FORMAT_D32_SFLOAT);
  q.geometry = query_geometry();
  q.vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, q.geometry.vertices);
  q.layout = create_pipeline_layout(ctx, {});
  q.depth_less = color_vertex_pipeline(ctx, q.layout, kWidth, kHeight)
                     .depth(true, true, VK_COMPARE_OP_LESS)
                     .render_pass(q.target.render_pass)
                     .build(ctx);
  return q;
}

// Inside one render pass: query 0 (precise) around the far and near rectangles, query 1
// around the hidden rectangle (0 samples pass the depth test), query 2 (not precise,
// lavapipe counts anyway) around the small triangles after a pipeline change, query 3
// around no draw at all, and a timestamp between draws (its value is not comparable, only
// that it became available, which is checked).
SceneOutput render_occlusion_queries(GpuContext& ctx) {
  QuerySetup q = query_setup(ctx);
  const RenderTarget& target = q.target;
  const QueryGeometry& g = q.geometry;
  VkPipeline depth_less = q.depth_less;
  VkPipeline depth_always = color_vertex_pipeline(ctx, q.layout, kWidth, kHeight)
                                .depth(true, false, VK_COMPARE_OP_GREATER_OR_EQUAL)
                                .render_pass(target.render_pass)
                                .build(ctx);
  VkQueryPool occlusion = create_query_pool(ctx, VK_QUERY_TYPE_OCCLUSION, 4);
  VkQueryPool timestamps = create_query_pool(ctx, VK_QUERY_TYPE_TIMESTAMP, 1);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    vkCmdResetQueryPool(cmd, occlusion, 0, 4);
    vkCmdResetQueryPool(cmd, timestamps, 0, 1);
    ClearValues clear;
    clear.depth = 1.0f;
    begin_render_pass(cmd, target, clear);
    bind_vertex_buffer(cmd, q.vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depth_less);
    vkCmdBeginQuery(cmd, occlusion, 0, VK_QUERY_CONTROL_PRECISE_BIT);
    vkCmdDraw(cmd, 12, 1, 0, 0);
    vkCmdEndQuery(cmd, occlusion, 0);
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, timestamps, 0);
    vkCmdBeginQuery(cmd, occlusion, 1, VK_QUERY_CONTROL_PRECISE_BIT);
    vkCmdDraw(cmd, 6, 1, 12, 0);
    vkCmdEndQuery(cmd, occlusion, 1);
    vkCmdBeginQuery(cmd, occlusion, 2, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depth_always);
    vkCmdDraw(cmd, g.small_count, 1, g.small_first, 0);
    vkCmdEndQuery(cmd, occlusion, 2);
    vkCmdBeginQuery(cmd, occlusion, 3, VK_QUERY_CONTROL_PRECISE_BIT);
    vkCmdEndQuery(cmd, occlusion, 3);
    vkCmdEndRenderPass(cmd);
  });
  SceneOutput out = read_target(ctx, target);
  out.values = read_queries(ctx, occlusion, 4);
  uint64_t timestamp = 0;
  const VkResult available =
      vkGetQueryPoolResults(ctx.device(), timestamps, 0, 1, sizeof timestamp, &timestamp, sizeof timestamp,
                            VK_QUERY_RESULT_64_BIT);
  out.values.push_back(available == VK_SUCCESS ? 1 : 0);  // the timestamp was written
  vkDestroyQueryPool(ctx.device(), occlusion, nullptr);
  vkDestroyQueryPool(ctx.device(), timestamps, nullptr);
  return out;
}

// An occlusion query begun before the render pass and ended after it counts every draw
// of the pass; the layer cannot add its own count to a query the driver began, so the
// pass goes to the driver (kExpectedFallbacks in scene_tests.cpp) and the result is the
// driver's.
SceneOutput render_occlusion_query_across_pass(GpuContext& ctx) {
  QuerySetup q = query_setup(ctx);
  const RenderTarget& target = q.target;
  const QueryGeometry& g = q.geometry;
  VkQueryPool occlusion = create_query_pool(ctx, VK_QUERY_TYPE_OCCLUSION, 1);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    vkCmdResetQueryPool(cmd, occlusion, 0, 1);
    vkCmdBeginQuery(cmd, occlusion, 0, VK_QUERY_CONTROL_PRECISE_BIT);
    ClearValues clear;
    clear.depth = 1.0f;
    begin_render_pass(cmd, target, clear);
    bind_vertex_buffer(cmd, q.vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, q.depth_less);
    vkCmdDraw(cmd, static_cast<uint32_t>(g.vertices.size()), 1, 0, 0);
    vkCmdEndRenderPass(cmd);
    vkCmdEndQuery(cmd, occlusion, 0);
  });
  SceneOutput out = read_target(ctx, target);
  out.values = read_queries(ctx, occlusion, 1);
  vkDestroyQueryPool(ctx.device(), occlusion, nullptr);
  return out;
}

// Counts too large for the query writer's small framebuffer (layer/expansion/
// query_results.cpp: 256 and 4096 pixels square): query 0 around one draw covering the
// 300x250 target (75 000 samples: whole rows and the rest of a row of the large one),
// query 1 around two such rectangles (the test ALWAYS, no depth writes: 150 000).
SceneOutput render_occlusion_queries_large(GpuContext& ctx) {
  constexpr uint32_t kLargeWidth = 300, kLargeHeight = 250;
  const RenderTarget target = create_render_target(ctx, kLargeWidth, kLargeHeight, VK_FORMAT_D32_SFLOAT);
  std::vector<ColorVertex> vertices;
  constexpr uint32_t kRectangles = 3;
  for (uint32_t i = 0; i < kRectangles; ++i) {
    const float color[4] = {0.3f * float(i), 1.0f - 0.3f * float(i), 0.5f, 1};
    add_rectangle(vertices, -1, -1, 1, 1, 0.9f - 0.2f * float(i), color);
  }
  const Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  const VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  const VkPipeline always = color_vertex_pipeline(ctx, layout, kLargeWidth, kLargeHeight)
                                .depth(true, false, VK_COMPARE_OP_ALWAYS)
                                .render_pass(target.render_pass)
                                .build(ctx);
  VkQueryPool occlusion = create_query_pool(ctx, VK_QUERY_TYPE_OCCLUSION, 2);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    vkCmdResetQueryPool(cmd, occlusion, 0, 2);
    ClearValues clear;
    clear.depth = 1.0f;
    begin_render_pass(cmd, target, clear);
    bind_vertex_buffer(cmd, vertex_buffer);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, always);
    vkCmdBeginQuery(cmd, occlusion, 0, VK_QUERY_CONTROL_PRECISE_BIT);
    vkCmdDraw(cmd, 6, 1, 0, 0);
    vkCmdEndQuery(cmd, occlusion, 0);
    vkCmdBeginQuery(cmd, occlusion, 1, VK_QUERY_CONTROL_PRECISE_BIT);
    vkCmdDraw(cmd, 6 * (kRectangles - 1), 1, 6, 0);
    vkCmdEndQuery(cmd, occlusion, 1);
    vkCmdEndRenderPass(cmd);
  });
  SceneOutput out = read_target(ctx, target);
  out.values = read_queries(ctx, occlusion, 2);
  vkDestroyQueryPool(ctx.device(), occlusion, nullptr);
  return out;
}

}  // namespace

std::vector<Scene> query_scenes() {
  return {
      {"occlusion_queries",
       "occlusion queries (precise and not, around draws, a hidden draw, no draw) and a timestamp inside a render "
       "pass, answered by the layer",
       render_occlusion_queries},
      {"occlusion_queries_large",
       "occlusion queries of 75 000 and 150 000 samples inside a render pass (the query writer's large "
       "framebuffer)",
       render_occlusion_queries_large},
      {"occlusion_query_across_pass", "an occlusion query active across a whole render pass (the driver renders it)",
       render_occlusion_query_across_pass},
  };
}

}  // namespace pom::scenes
