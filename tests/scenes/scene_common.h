// Shared building blocks for the scenes: vertex layouts matching the scene shaders, colour
// (+depth) render-pass targets with one or several attachments, small geometry and
// recording helpers, and the lists of scenes per topic file. Keeping these in one place lets each scene file show only what it tests.
#pragma once

#include "check.h"
#include "commands.h"
#include "gpu_context.h"
#include "pipeline.h"
#include "resources.h"
#include "scene.h"

#include <optional>
#include <string>
#include <vector>

namespace pom::scenes {

using namespace pom::harness;

// Matches pos_color.vert: location 0 = vec3 position, location 1 = vec4 colour.
struct ColorVertex {
  float x, y, z;
  float r, g, b, a;
};

// Matches textured.vert: location 0 = vec4 position, location 1 = vec2 uv.
struct TexturedVertex {
  float x, y, z, w;
  float u, v;
};

// Matches homogeneous_color.vert: location 0 = vec4 clip position (any w), location 1 = vec4 colour.
struct HomogeneousVertex {
  float x, y, z, w;
  float r, g, b, a;
};

// A pipeline builder for ColorVertex data drawn with pos_color.vert + vertex_color.frag (or
// the given fragment shader, which reads location 0 as the colour, and the given vertex
// shader, which takes pos_color.vert's inputs), sized to a width x height target; callers
// add the render pass or formats and what they test.
PipelineBuilder color_vertex_pipeline(GpuContext& ctx, VkPipelineLayout layout, uint32_t width, uint32_t height,
                                      VkShaderModule fragment = VK_NULL_HANDLE, VkShaderModule vertex = VK_NULL_HANDLE);
// Same for HomogeneousVertex with homogeneous_color.vert + vertex_color.frag.
PipelineBuilder homogeneous_pipeline(GpuContext& ctx, VkPipelineLayout layout, uint32_t width, uint32_t height);
// Same for TexturedVertex with textured.vert and the given fragment shader.
PipelineBuilder textured_pipeline(GpuContext& ctx, VkPipelineLayout layout, VkShaderModule fragment,
                                  uint32_t width, uint32_t height);

// A colour target (R8G8B8A8_UNORM unless stated) and optional depth target with a one-subpass
// render pass (clear on load, kept on store; stencil cleared and kept when the format has it)
// and a framebuffer. Final layouts: COLOR_ATTACHMENT_OPTIMAL / DEPTH_STENCIL_ATTACHMENT_OPTIMAL.
struct RenderTarget {
  uint32_t width = 0;
  uint32_t height = 0;
  Image color;
  std::optional<Image> depth;
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
};
RenderTarget create_render_target(GpuContext& ctx, uint32_t width, uint32_t height,
                                  VkFormat depth_format = VK_FORMAT_UNDEFINED,
                                  VkFormat color_format = VK_FORMAT_R8G8B8A8_UNORM);

// Several colour targets (one per format, in this order) and an optional depth/stencil
// target, with a one-subpass render pass as create_render_target makes it.
struct MultiRenderTarget {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<Image> colors;
  std::optional<Image> depth;
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
};
MultiRenderTarget create_multi_render_target(GpuContext& ctx, uint32_t width, uint32_t height,
                                             const std::vector<VkFormat>& color_formats,
                                             VkFormat depth_format = VK_FORMAT_UNDEFINED);
// Begins the pass over the whole target; `clears` holds one value per colour attachment,
// then the depth/stencil value if there is a depth target.
void begin_render_pass(VkCommandBuffer cmd, const MultiRenderTarget& target, const std::vector<VkClearValue>& clears);
// Reads every colour target (labelled "target<i>") and the depth/stencil target.
SceneOutput read_target(GpuContext& ctx, const MultiRenderTarget& target);

VkClearValue clear_color(float r, float g, float b, float a);
VkClearValue clear_depth_stencil(float depth, uint32_t stencil);

struct ClearValues {
  float color[4] = {0.1f, 0.1f, 0.15f, 1.0f};
  float depth = 1.0f;
  uint32_t stencil = 0;
};
void begin_render_pass(VkCommandBuffer cmd, const RenderTarget& target, const ClearValues& clear = {},
                       VkSubpassContents contents = VK_SUBPASS_CONTENTS_INLINE);

// Reads the target's colour (and depth/stencil, if any) in their final render-pass layouts.
SceneOutput read_target(GpuContext& ctx, const RenderTarget& target);

// Blending enabled with these factors and ops, writing RGBA.
VkPipelineColorBlendAttachmentState blend_state(VkBlendFactor src_color, VkBlendFactor dst_color, VkBlendOp color_op,
                                                VkBlendFactor src_alpha, VkBlendFactor dst_alpha, VkBlendOp alpha_op);

// The device's core features, and a HarnessError naming `feature` when it is not supported.
VkPhysicalDeviceFeatures device_features(GpuContext& ctx);
void require_feature(VkBool32 supported, const char* feature);

// Between two render passes or rendering instances on the same attachments: the first's
// colour and depth/stencil writes before the second's loads and writes.
void attachment_writes_before_loads(VkCommandBuffer cmd);

// Full-viewport dynamic viewport + scissor for pipelines that make them dynamic.
void set_viewport_and_scissor(VkCommandBuffer cmd, uint32_t width, uint32_t height);
void set_scissor(VkCommandBuffer cmd, int32_t x, int32_t y, uint32_t width, uint32_t height);

// Binds `buffer` at offset 0 as vertex binding 0.
void bind_vertex_buffer(VkCommandBuffer cmd, const Buffer& buffer);

// Cell `index` of a columns x rows grid over a width x height target, in pixels (row-major
// from the top left); clip_rect_of gives a pixel rectangle in clip space, shrunk by `inset`
// pixels on each side.
VkRect2D grid_cell(uint32_t index, uint32_t columns, uint32_t rows, uint32_t width, uint32_t height);
struct ClipRect {
  float x0, y0, x1, y1;
};
ClipRect clip_rect_of(const VkRect2D& cell, uint32_t width, uint32_t height, float inset = 0.0f);

// Appends the two triangles of an axis-aligned rectangle (clip space) in one colour.
void add_rectangle(std::vector<ColorVertex>& vertices, float x0, float y0, float x1, float y1, float z,
                   const float rgba[4]);

// One triangle in one colour.
void add_triangle(std::vector<ColorVertex>& vertices, const float corners[3][3], const float rgba[4]);

// `count` random triangles in one list, corners in [-1.2, 1.2]^2 (so some are clipped),
// depth in [z_min, z_min + z_range], one random colour per triangle with this alpha.
std::vector<ColorVertex> random_triangles(uint32_t seed, int count, float z_min, float z_range, float alpha);

// Deterministic pseudo-random numbers in [0,1) (a scene must record the same data on both runs).
class SceneRandom {
 public:
  explicit SceneRandom(uint32_t seed) : state_(seed) {}
  float next();

 private:
  uint32_t state_;
};

// ---- The scene lists, one function per topic file ----

std::vector<Scene> geometry_scenes();       // scenes_geometry.cpp
std::vector<Scene> depth_stencil_scenes();  // scenes_depth_stencil.cpp
std::vector<Scene> blending_scenes();       // scenes_blending.cpp
std::vector<Scene> texture_scenes();        // scenes_textures.cpp
std::vector<Scene> command_scenes();        // scenes_commands.cpp
std::vector<Scene> dynamic_scenes();        // scenes_dynamic.cpp
std::vector<Scene> dynamic_state3_scenes(); // scenes_dynamic_state3.cpp
std::vector<Scene> segment_scenes();        // scenes_segments.cpp
std::vector<Scene> blend_op_scenes();       // scenes_blend_ops.cpp
std::vector<Scene> depth_stencil_op_scenes();  // scenes_depth_stencil_ops.cpp
std::vector<Scene> format_scenes();         // scenes_formats.cpp
std::vector<Scene> rasterization_scenes();  // scenes_rasterization.cpp
std::vector<Scene> pass_scenes();           // scenes_passes.cpp
std::vector<Scene> rasterization_state_scenes();  // scenes_rasterization_state.cpp
std::vector<Scene> shader_output_scenes();  // scenes_shader_outputs.cpp
std::vector<Scene> query_scenes();          // scenes_queries.cpp

// Every scene, in a fixed order, built once (scene_tests.cpp).
const std::vector<Scene>& all_scenes();
// The scene with this name; throws HarnessError if there is none.
const Scene& scene_named(const std::string& name);

}  // namespace pom::scenes
