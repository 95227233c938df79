// Vocabulary of the CPU geometry stage: its own small enums for the pipeline state it
// needs (no Vulkan dependency: the layer translates Vk* values into these), the draw's
// rasterization state, the description of one draw's post-transform input, and the
// status every entry point returns.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "records/vertex_layout.h"

namespace pom::geometry {

enum class Topology : uint8_t {
  point_list,
  line_list,
  line_strip,
  triangle_list,
  triangle_strip,
  triangle_fan,
  // Recognised so that they can be refused with a clear status:
  line_list_with_adjacency,
  line_strip_with_adjacency,
  triangle_list_with_adjacency,
  triangle_strip_with_adjacency,
  patch_list,
};

enum class IndexType : uint8_t { none, uint8, uint16, uint32 };
enum class CullMode : uint8_t { none, front, back, front_and_back };
enum class FrontFace : uint8_t { counter_clockwise, clockwise };
enum class PolygonMode : uint8_t { fill, line, point };
enum class ProvokingVertex : uint8_t { first, last };
enum class LineMode : uint8_t { rectangular, bresenham, rectangular_smooth };
// What the depth attachment is, for the depth-bias units (lavapipe's "mrd").
enum class DepthFormat : uint8_t { none, unorm16, unorm24, float32 };

struct Viewport {
  float x = 0, y = 0, width = 0, height = 0;
  float min_depth = 0, max_depth = 1;
};

// Inclusive pixel rectangle, as llvmpipe keeps scissors and draw regions; empty when
// x1 < x0 or y1 < y0.
struct PixelRect {
  int32_t x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x1 < x0 || y1 < y0; }
  int64_t area() const { return empty() ? 0 : int64_t(x1 - x0 + 1) * (y1 - y0 + 1); }
};

struct RasterState {
  CullMode cull_mode = CullMode::none;
  FrontFace front_face = FrontFace::counter_clockwise;
  PolygonMode polygon_mode = PolygonMode::fill;
  // Lines and points of unfilled triangles: llvmpipe gives them the triangle's facing when
  // the fragment shader reads gl_FrontFacing (draw_will_inject_frontface and a face
  // slot), else they are front facing (for the stencil test too).
  bool unfilled_keeps_facing = false;
  ProvokingVertex provoking_vertex = ProvokingVertex::first;
  bool rasterizer_discard = false;

  bool depth_clip_enable = true;  // clip against z planes (Vulkan: !depthClampEnable)
  bool depth_clamp_enable =
      false;                      // not used here: fragments clamp z (the layer sends it as state)
  bool depth_zero_to_one = true;  // Vulkan depth range (0 <= z <= w); false: -w <= z
  bool depth_bias_enable = false;
  float depth_bias_constant = 0, depth_bias_slope = 0, depth_bias_clamp = 0;
  DepthFormat depth_format = DepthFormat::none;

  float line_width = 1.0f;
  LineMode line_mode = LineMode::rectangular;
  bool line_stipple_enable = false;
  uint32_t line_stipple_factor = 1;  // Vulkan's (1-256), not the draw module's factor - 1
  uint16_t line_stipple_pattern = 0xffff;

  Viewport viewport;
  // Scissor (offset and extent, as Vulkan gives it) and the framebuffer size lavapipe
  // renders into (render area offset + extent).
  int32_t scissor_x = 0, scissor_y = 0;
  uint32_t scissor_width = 0, scissor_height = 0;
  uint32_t framebuffer_width = 0, framebuffer_height = 0;

  // Viewports and scissors 1 .. n-1 (at [i - 1]; index 0 is `viewport` and scissor_*),
  // which a vertex shader writing gl_ViewportIndex selects per primitive.
  struct Scissor {
    int32_t x = 0, y = 0;
    uint32_t width = 0, height = 0;
  };
  std::vector<Viewport> extra_viewports;
  std::vector<Scissor> extra_scissors;  // as many as extra_viewports
};

// One draw (one instance) as vertex shading left it.
struct DrawInput {
  const float* vertices = nullptr;  // vertex_count * layout.stride() words
  uint32_t vertex_count = 0;
  records::VertexLayout layout;

  Topology topology = Topology::triangle_list;
  IndexType index_type = IndexType::none;
  const void* indices = nullptr;  // index_count indices of index_type
  uint32_t index_count = 0;
  // Vertex slot of an index: index + index_bias, checked against vertex_count (so the
  // caller may shade only the index range a draw touches).
  int64_t index_bias = 0;
  // Vertices were shaded per index position (vertex i belongs to the i-th index, as the
  // vertex wrapper of runtime/shader does): the indices only mark primitive restarts.
  bool index_positional = false;
  bool primitive_restart = false;
};

enum class StatusCode : uint8_t {
  ok,
  invalid_argument,    // malformed input: null buffers, bad layout, bad config
  index_out_of_range,  // an index (plus bias) names no shaded vertex
  unsupported,         // valid Vulkan the model does not implement (render pass must fall back)
  out_of_range,        // coordinates beyond what the fixed-point setup can hold
};

struct Status {
  StatusCode code = StatusCode::ok;
  std::string message;

  bool ok() const { return code == StatusCode::ok; }
  static Status success() { return {}; }
  static Status error(StatusCode c, std::string m) { return {c, std::move(m)}; }
};

const char* status_code_name(StatusCode code);
const char* topology_name(Topology topology);

}  // namespace pom::geometry
