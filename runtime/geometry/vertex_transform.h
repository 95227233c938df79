// Per-vertex work of the geometry stage, done once per post-transform vertex: the view
// volume / clip-distance test that gives each vertex its clip mask, and the viewport
// transform to window coordinates. Both follow what draw_llvm.c generates for lavapipe:
//   - clip mask bits as generate_clipmask() sets them, with unordered comparisons (a NaN
//     coordinate is outside every plane);
//   - window x,y,z = fma(clip * (1/w), scale, translate), the multiply-add FUSED because
//     llvm.fmuladd becomes an FMA instruction on the host CPU; window w = 1/w, an exact
//     division.
#pragma once

#include <cstdint>

#include "geometry/geometry_types.h"

namespace pom::geometry {

// Clip-mask bits, in the order the clipper processes the planes (lowest bit first).
constexpr uint32_t kClipRight = 1u << 0;   // x > w
constexpr uint32_t kClipLeft = 1u << 1;    // x < -w
constexpr uint32_t kClipBottom = 1u << 2;  // y > w
constexpr uint32_t kClipTop = 1u << 3;     // y < -w
constexpr uint32_t kClipNear = 1u << 4;    // z < 0 (or z < -w without zero-to-one depth)
constexpr uint32_t kClipFar = 1u << 5;     // z > w
constexpr uint32_t kClipFrustumPlanes = 6;
constexpr uint32_t kClipFirstUserBit = 6;  // clip distance i is bit 6 + i
constexpr uint32_t kClipFrustumMask = 0x3fu;
constexpr uint32_t kClipXyMask = kClipRight | kClipLeft | kClipBottom | kClipTop;

// pipe_viewport_state as lavapipe fills it (lvp_execute.c get_viewport_xform and
// set_viewport_depth_xform).
struct ViewportTransform {
  float scale[3];
  float translate[3];
};
ViewportTransform make_viewport_transform(const Viewport& viewport, bool depth_zero_to_one);

struct TransformedVertex {
  float window[4];  // x, y, z, 1/w
  uint32_t clipmask;
};

struct ClipTestSettings {
  bool clip_z = true;             // depth clipping enabled
  bool depth_zero_to_one = true;  // near plane z >= 0 instead of z >= -w
  uint32_t clip_distance_count = 0;
};

// Transforms `count` vertices of `layout` (stride words each) into `out`.
void transform_vertices(const float* vertices, uint32_t count, const records::VertexLayout& layout,
                        const ViewportTransform& viewport, const ClipTestSettings& clip,
                        TransformedVertex* out);

// One vertex, for tests and for the rare paths.
TransformedVertex transform_vertex(const float* vertex, const records::VertexLayout& layout,
                                   const ViewportTransform& viewport, const ClipTestSettings& clip);

// The draw module's C viewport transform, which lavapipe runs instead of the generated
// one when the vertex shader writes gl_ViewportIndex (draw_llvm bypasses the viewport
// then; draw_pt_post_vs.c applies each vertex's viewport): the clip mask as above, the
// window coordinates unfused.
TransformedVertex transform_vertex_in_c(const float* vertex, const ViewportTransform& viewport,
                                        const ClipTestSettings& clip);

}  // namespace pom::geometry
