// Shared building blocks for the scenes: vertex layouts matching the scene shaders, a
// colour(+depth) render-pass target, small geometry helpers, and the lists of scenes per
// topic file. Keeping these in one place lets each scene file show only what it tests.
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

// A pipeline builder for ColorVertex data drawn with pos_color.vert + vertex_color.frag,
// sized to a width x height target; callers add the render pass or formats and what they test.
PipelineBuilder color_vertex_pipeline(GpuContext& ctx, VkPipelineLayout layout, uint32_t width, uint32_t height);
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

struct ClearValues {
  float color[4] = {0.1f, 0.1f, 0.15f, 1.0f};
  float depth = 1.0f;
  uint32_t stencil = 0;
};
void begin_render_pass(VkCommandBuffer cmd, const RenderTarget& target, const ClearValues& clear = {},
                       VkSubpassContents contents = VK_SUBPASS_CONTENTS_INLINE);

// Reads the target's colour (and depth/stencil, if any) in their final render-pass layouts.
SceneOutput read_target(GpuContext& ctx, const RenderTarget& target);

// Full-viewport dynamic viewport + scissor for pipelines that make them dynamic.
void set_viewport_and_scissor(VkCommandBuffer cmd, uint32_t width, uint32_t height);

// Appends the two triangles of an axis-aligned rectangle (clip space) in one colour.
void add_rectangle(std::vector<ColorVertex>& vertices, float x0, float y0, float x1, float y1, float z,
                   const float rgba[4]);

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
std::vector<Scene> segment_scenes();        // scenes_segments.cpp
std::vector<Scene> rasterization_scenes();  // scenes_rasterization.cpp

// Every scene, in a fixed order, built once (scene_tests.cpp).
const std::vector<Scene>& all_scenes();
// The scene with this name; throws HarnessError if there is none.
const Scene& scene_named(const std::string& name);

}  // namespace pom::scenes
