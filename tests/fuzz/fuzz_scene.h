// The random-scene fuzzer's scenes (issue 16): a seed gives a render target (size, colour
// and depth/stencil format, clear values) and a few draws of random geometry and pipeline
// state, rendered by the scene harness natively and through the layer in one process and
// compared bit for bit. A scene that differs is reduced (draws, then primitives, dropped
// while it still differs) and printed with its seed.
//
// What a seed can produce: triangle lists, strips and fans, line lists and strips, point
// lists; cull modes, front faces, fill / line / point polygon modes; depth tests with every
// compare op, writes, bias; stencil tests and ops on D24S8; blending with random factors and
// ops per channel and blend constants, write masks, logic ops; viewports (fractional, partly
// or wholly off-screen, negative height, reversed and narrow depth ranges) and scissors;
// smooth, flat and noperspective colours, with values outside [0, 1] (for float targets up
// to 1e6, beyond the half-float range, and a shader scaling them to overflow).
// Classes with a known open divergence (FuzzOptions::include_open) are left out by default
// and named in the description when included. B8G8R8A8_UNORM without depth (llvmpipe's
// linear path) is in: the layer hands such passes to the driver, and they count as
// fallbacks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene_common.h"

namespace pom::fuzz {

struct FuzzOptions {
  // Include the class issue 16 still has open: depth bias (found by this fuzzer: 1-2 LSB
  // of D24 or ULP of D32 over part of a triangle whose vertices lie outside the viewport,
  // so that it is clipped: seeds 106, 113, 240, 333 with include_open).
  bool include_open = false;
};

// How the fragment shader turns the vertex colour into its output: interpolated smooth,
// flat or noperspective, or (float targets) smooth and scaled to overflow.
enum class Interpolation { smooth, flat, noperspective, overflow };

struct FuzzDraw {
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  std::vector<scenes::ColorVertex> vertices;
  VkCullModeFlags cull = VK_CULL_MODE_NONE;
  VkFrontFace front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  VkPolygonMode polygon_mode = VK_POLYGON_MODE_FILL;
  Interpolation interpolation = Interpolation::smooth;
  bool depth_test = false, depth_write = false;
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS;
  bool depth_bias = false;
  float bias_constant = 0, bias_slope = 0;
  bool stencil_test = false;
  VkStencilOpState stencil_front{}, stencil_back{};
  VkPipelineColorBlendAttachmentState blend{};
  float blend_constants[4] = {0, 0, 0, 0};
  bool logic_op = false;
  VkLogicOp logic = VK_LOGIC_OP_COPY;
  VkViewport viewport{};
  VkRect2D scissor{};
};

struct FuzzScene {
  uint32_t seed = 0;
  uint32_t width = 0, height = 0;
  VkFormat color_format = VK_FORMAT_R8G8B8A8_UNORM;
  VkFormat depth_format = VK_FORMAT_UNDEFINED;
  scenes::ClearValues clear;
  std::vector<FuzzDraw> draws;
};

FuzzScene generate_scene(uint32_t seed, const FuzzOptions& options);
std::string describe(const FuzzScene& scene);  // several lines, every draw's state and vertices

// The scene as the harness renders it (one render pass, the colour and depth/stencil read
// back); logic ops and non-solid fill only where the device has the features.
harness::SceneOutput render_fuzz_scene(harness::GpuContext& ctx, const FuzzScene& scene);

// Renders natively and through the layer and compares; `why` gets the difference.
bool scene_matches(const FuzzScene& scene, std::string* why);

// Drops draws, then primitives, while the scene still differs (at most `budget` renders of
// both sides), and returns the smallest one found.
FuzzScene reduce_scene(const FuzzScene& scene, uint32_t budget);

}  // namespace pom::fuzz
