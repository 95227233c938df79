// The CPU geometry stage of one context: takes a draw's post-transform vertices (what
// vertex shading wrote, records/vertex_layout.h) and its rasterization state, and runs
// primitive assembly, cull distances, clipping, the draw module's float culling where
// lavapipe runs it, setup (triangles, rectangular lines, square points), 64x64 stamp
// subdivision, and hands every primitive piece to the distribution processor, which
// writes the per-rasterizer command streams.
//
// Polygon modes LINE and POINT follow the draw module too (draw_pipe_unfilled.c), which
// lavapipe runs for every triangle of such a draw: the float-determinant cull, then the
// triangle's edges as lines (v2-v0, v0-v1, v1-v2) or its vertices as points (v0, v1, v2),
// set up as llvmpipe sets up lines and points, with the triangle's flat attributes and
// primitive id; with depth bias, each triangle's offset in its lines' or points' z
// (unfilled_offset.h). A triangle that needs clipping is clipped first and each fan triangle
// drawn by the clipper's edge flags (process_clipped_unfilled_triangle); as points it is
// clipped against the z and user planes only, never x/y (lavapipe's guard band for
// points). run_draw() returns `unsupported` for a point the clipper makes on a triangle of
// differing point sizes, and for a POINT-mode vertex outside x/y with w <= 0 or a
// non-finite position.
//
// Where lavapipe runs its draw-module pipeline (the float-determinant cull of
// draw_pipe_cull.c in front of llvmpipe's fixed-point one): for every primitive that needs
// clipping, and for every primitive of a draw that writes cull distances. lavapipe also
// runs it for the unclipped primitives of a vertex chunk (up to 4096 vertices, size
// dependent) that contains a clipped vertex; we do not reproduce chunk boundaries, which
// only matters for triangles whose float and fixed-point areas disagree in sign.
//
// A vertex shader writing gl_ViewportIndex: each primitive takes the viewport, scissor and
// draw region of its provoking (first or last) vertex's index, as llvmpipe's setup and the draw
// module's clipper do; each vertex is transformed to window coordinates by its own index
// (the draw module transforms per vertex, by the index of the first vertex of each group
// of three in the vertex buffer: identical when the vertices of a primitive agree, which
// is what a shader choosing the viewport per primitive writes). Indices below 0 or from
// 16 (PIPE_MAX_VIEWPORTS) mean viewport 0 (draw_clamp_viewport_idx); an index from
// viewportCount to 15 selects undefined state in Vulkan and lavapipe keeps whatever it
// last had there, so run_draw() returns `unsupported` for it.
#pragma once

#include <cstdint>
#include <vector>

#include "distribution/distributor.h"
#include "geometry/clipper.h"
#include "geometry/config.h"
#include "geometry/geometry_types.h"
#include "geometry/primitive_setup.h"

namespace pom::geometry {

struct GeometryCounters {
  uint64_t input_primitives = 0;
  uint64_t culled_cull_distance = 0;  // gl_CullDistance
  uint64_t clipped = 0;               // primitives that went through the clipper
  uint64_t culled_clip = 0;           // nothing left after clipping (or trivially outside)
  uint64_t culled_draw_cull = 0;      // float-determinant cull of the draw module
  uint64_t culled_zero_area = 0;
  uint64_t culled_facing = 0;
  uint64_t culled_outside = 0;    // bounding box misses the draw region
  uint64_t setup_primitives = 0;  // primitives set up (after clipping)
  uint64_t subdivided = 0;        // of which split into several stamps
  uint64_t pieces = 0;            // primitive packets sent
};

class GeometryStage {
 public:
  explicit GeometryStage(const GeometryConfig& config = {});

  // Processes one draw (one instance) into `out`, which must be inside a pass. Returns a
  // clear status for bad input (nothing is emitted then) or unsupported state.
  Status run_draw(const DrawInput& draw, const RasterState& state, distribution::Distributor& out);

  const GeometryCounters& counters() const { return counters_; }
  void reset_counters() { counters_ = {}; }
  const GeometryConfig& config() const { return config_; }

 private:
  Status check_state(const DrawInput& draw, const RasterState& state) const;
  template <typename Fetch>
  void run_assembly(const DrawInput& draw, const Fetch& fetch);

  void process_triangle(uint32_t prim_id, uint32_t a, uint32_t b, uint32_t c);
  void process_clipped_triangle(uint32_t prim_id, uint32_t a, uint32_t b, uint32_t c,
                                uint32_t mask);
  void process_unfilled_triangle(uint32_t prim_id, uint32_t a, uint32_t b, uint32_t c);
  void process_clipped_unfilled_triangle(uint32_t prim_id, uint32_t a, uint32_t b, uint32_t c, uint32_t mask,
                                         const float point_sizes[3]);
  bool all_finite_in_front(uint32_t slot) const;
  void emit_unfilled(uint32_t prim_id, const SetupVertex* v, const float point_sizes[3], float det,
                     uint32_t edge_mask, const float* flat_source);
  void process_line(uint32_t prim_id, uint32_t a, uint32_t b, bool first_of_strip);
  void emit_line(uint32_t prim_id, const SetupVertex& v0, const SetupVertex& v1, const float* flat_override);
  void emit_stippled_line(uint32_t prim_id, const SetupVertex& v0, const SetupVertex& v1);
  void process_point(uint32_t prim_id, uint32_t a);
  bool cull_distance_rejects(const uint32_t* slots, uint32_t count) const;
  bool draw_module_culls(const float* w0, const float* w1, const float* w2) const;
  void setup_triangle(uint32_t prim_id, const SetupVertex& v0, const SetupVertex& v1,
                      const SetupVertex& v2, const float* flat_override);
  void emit(uint32_t prim_id, PreparedPrimitive& prim);
  void write_setup(const PreparedPrimitive& prim, uint32_t* packet) const;
  SetupVertex vertex(uint32_t slot) const;
  void transform_by_viewport_index(const DrawInput& draw, const RasterState& state, const ClipTestSettings& clip);
  void select_viewport(uint32_t provoking_slot);

  GeometryConfig config_;
  GeometryCounters counters_;

  // Per draw.
  distribution::Distributor* out_ = nullptr;
  const float* vertices_ = nullptr;
  uint32_t stride_ = 0;
  uint32_t varyings_offset_ = 0;
  uint32_t cull_offset_ = 0;
  uint32_t cull_count_ = 0;
  bool pipeline_for_all_ = false;  // cull distances written: every primitive takes draw's path
  CullMode draw_cull_mode_ = CullMode::none;
  bool front_ccw_ = true;
  PolygonMode polygon_mode_ = PolygonMode::fill;
  bool unfilled_keeps_facing_ = false;
  bool offset_unfilled_ = false;  // depth bias on an unfilled draw: the draw module's offset stage
  bool provoking_last_ = false;   // VK_EXT_provoking_vertex's last-vertex mode (!flatshade_first)
  // Line stipple (the draw module's stipple stage): the pattern's position along a strip.
  bool stipple_ = false;
  uint32_t stipple_factor_ = 1, stipple_counter_ = 0;
  uint16_t stipple_pattern_ = 0xffff;
  std::vector<float> stipple_varyings_[2];  // a dash's new ends
  Status deferred_status_;  // found during assembly (the pass must go to the driver)
  SetupContext ctx_;
  std::vector<TransformedVertex> transformed_;
  // gl_ViewportIndex written (layout.viewport_index): per viewport its transform and draw
  // region; each primitive selects by its provoking vertex's index (select_viewport).
  uint32_t viewport_index_word_ = 0;  // 0: one viewport for the whole draw
  bool depth_zero_to_one_ = true;
  uint32_t current_viewport_ = 0;
  std::vector<ViewportTransform> viewport_transforms_;
  std::vector<PixelRect> draw_regions_;
  Clipper clipper_;
  ClipVertex loaded_[3];
  std::vector<uint32_t> scratch_packet_;
};

}  // namespace pom::geometry
