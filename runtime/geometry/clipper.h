// Clipping against the view volume and the user clip distances, a port of lavapipe's
// draw module (Mesa 22.3.6 draw_pipe_clip.c): Sutherland-Hodgman in clip space, planes in
// clip-mask bit order, each intersection interpolated from the vertex closer to the plane
// (ties: from the inside vertex), new window coordinates computed unfused, noperspective
// attributes with a screen-space t, the result emitted as a fan around its first vertex.
// Lines are clipped by parameter (t0, t1); points only pass or fail.
//
// A clip vertex holds clip position, window position, distances and every varying
// component, so it can be interpolated as a whole. Only primitives that touch a plane
// come here; the fast path never copies vertex data.
#pragma once

#include <cstdint>

#include "geometry/vertex_transform.h"

namespace pom::geometry {

struct ClipVertex {
  static constexpr uint32_t kMaxFloats = 16 + 4 * records::kMaxVaryingSlots;
  // [0..3] clip position, [4..7] window position, [8..15] clip+cull distances,
  // [16..] varyings (4 per slot).
  float data[kMaxFloats];
  uint32_t id;  // post-transform vertex index, or a fresh id for vertices made here
  // The draw module's per-vertex edge flag: false for a vertex that starts an edge along
  // a view-volume plane (polygon modes LINE / POINT skip it), see clip_triangle().
  bool edge = true;

  const float* clip() const { return data; }
  const float* window() const { return data + 4; }
  const float* distances() const { return data + 8; }
  const float* varyings() const { return data + 16; }
};

class Clipper {
 public:
  static constexpr uint32_t kMaxPolygonVertices = 2 * (6 + 8) + 1;  // MAX_CLIPPED_VERTICES

  void configure(const records::VertexLayout& layout, const ViewportTransform& viewport,
                 bool depth_zero_to_one);

  // Another viewport for the window coordinates of new vertices (gl_ViewportIndex).
  void set_viewport(const ViewportTransform& viewport) { viewport_ = viewport; }

  // Copies a post-transform vertex (and its window position) into clip form.
  void load_vertex(ClipVertex& dst, const float* vertex, const TransformedVertex& transformed,
                   uint32_t id) const;

  // Clips triangle (v0, v1, v2) against the planes of `clipmask` (the OR of its vertices'
  // masks). Returns the number of polygon vertices written to `polygon` (0: nothing
  // left, or a NaN / infinite distance discarded it as lavapipe does). The polygon is
  // emitted as the fan (p[0], p[i-1], p[i]).
  // `edges` (may be null) receives do_clip_tri's edge-flag array: edges[i] for the
  // polygon edge from vertex i to vertex i + 1 (all set for the input triangle), which
  // emit_poly turns into the fan triangles' header flags.
  uint32_t clip_triangle(const ClipVertex* v0, const ClipVertex* v1, const ClipVertex* v2,
                         uint32_t clipmask, const ClipVertex** polygon, bool* edges = nullptr);

  // Clips line (v0, v1). Returns false when nothing is left; otherwise out[0], out[1]
  // are the (possibly new) end points.
  bool clip_line(const ClipVertex* v0, uint32_t mask0, const ClipVertex* v1, uint32_t mask1,
                 const ClipVertex** out);

  // Point clipping with lavapipe's guard band for points (single viewport): a point
  // outside only the x/y planes survives unless w <= 0 or x/y is not finite.
  static bool point_survives(const float* clip_position, uint32_t clipmask);

  // Distance of `v` to plane `plane_index` (0-5 frustum, 6+ clip distances).
  float plane_distance(const ClipVertex& v, uint32_t plane_index) const;

  // Ids of vertices made by clipping start here (post-transform indices are below).
  static constexpr uint32_t kFirstNewVertexId = 0x80000000u;

 private:
  void interpolate(ClipVertex& dst, float t, const ClipVertex& out, const ClipVertex& in) const;
  ClipVertex* new_vertex();

  float planes_[6][4] = {};
  ViewportTransform viewport_{};
  uint32_t varying_count_ = 0;
  uint32_t varyings_offset_ = 8;
  uint32_t distance_count_ = 0;
  uint32_t interp_[records::kMaxVaryingSlots] = {};
  bool any_noperspective_ = false;

  ClipVertex scratch_[kMaxPolygonVertices + 2];
  uint32_t scratch_used_ = 0;
  uint32_t next_id_ = kFirstNewVertexId;
};

}  // namespace pom::geometry
