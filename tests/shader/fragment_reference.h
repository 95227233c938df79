// CPU reference of llvmpipe's (Mesa 22.3) triangle setup and coverage, written for the
// fragment translation tests: from clip-space triangles it computes what the rasterizer
// of the end-to-end issue will hand the fragment wrapper — the 2x2 quads each triangle
// covers (coverage from snapped fixed-point edge functions with the top-left rule) and
// the per-primitive plane equations, following LAVAPIPE-EXACTNESS.md step by step.
// Viewport: the whole framebuffer, depth range [0, 1]; no clipping (the scenes stay
// inside the view volume), first vertex provokes, front face counter-clockwise.
#pragma once

#include <cstdint>
#include <vector>

#include "shader/fragment_wrapper.h"

namespace pom::shader_test {

inline constexpr uint32_t kReferenceSlots = 4;  // varying locations a scene vertex carries

struct SceneVertex {
  float clip[4] = {0, 0, 0, 1};
  uint32_t slots[kReferenceSlots][4] = {};  // bits of each varying component
};

struct Scene {
  uint32_t width = 64, height = 64;
  std::vector<SceneVertex> vertices;  // triangle list, or point list when point_size > 0
  float point_size = 0.0f;            // gl_PointSize of every point
};

// What the fragment wrapper reads (see fragment_wrapper.h for the record layouts).
struct RasterWork {
  std::vector<uint32_t> quads;       // 4 words per quad
  std::vector<uint32_t> primitives;  // layout.primitive_words() per triangle
  uint32_t quad_count() const { return uint32_t(quads.size() / 4); }
};

// Points (scene.point_size > 0) follow llvmpipe's lp_setup_point: a square of snapped
// width W = max(256, iround(256 * size)) from x0 = iround(256 * (x - 0.5)) - W / 2 (same in
// y), pixel centres with x0 <= 256 px < x0 + W covered; constant planes (smooth ones a/w,
// as llvmpipe pre-multiplies), and the sprite planes of gl_PointCoord (fragment_wrapper.h).
RasterWork rasterize_reference(const Scene& scene, const pom::shader::FragmentOutputLayout& layout);

// A deterministic scene: one large, strongly perspective triangle, a clockwise one,
// slivers and smaller triangles of random depth, all inside the view volume. Varying
// components get values in [lo, hi] (floats), integers 0..99 where `integer_slot` bits
// (bit 4 * slot + component) are set.
Scene make_scene(uint32_t seed, float lo, float hi, uint32_t integer_components = 0);

// Points of size `size` at random positions and depths, w in [1, 3], some overlapping and
// some partly outside the framebuffer; varyings as make_scene.
Scene make_point_scene(uint32_t seed, float size, float lo, float hi);

}  // namespace pom::shader_test
