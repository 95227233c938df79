// The CPU fragment count of a frame (paper Table 1's "fragments": every fragment the
// rasterizer generates, before any depth test, summed over all triangles and passes).
//
// lavapipe's pipeline-statistics query is not used: the Pomegranate layer renders only
// passes with nothing but state commands and draws inside, so a query inside the pass
// would send the pass to the driver. Instead each sample hands its triangles here in
// clip space, computed on the CPU with the matrices its vertex shader uses, and they are
// scan-converted like llvmpipe does for Vulkan: perspective divide, viewport transform,
// window coordinates minus the 0.5 pixel centre snapped to 1/256 pixel (round to nearest
// even), 64-bit edge functions, top-left fill rule, pixel centres inside the scissor (the
// whole target). The CPU's transform rounds differently from the vertex shader's, so a
// fragment on a triangle edge may fall the other way: expect agreement to a small fraction
// of a percent, not exactly (`--count query` checks it against the driver).
// Triangles that cross the near or far plane are not clipped here; they are counted
// in clipped_triangles() and their fragments are left out.
#pragma once

#include <glm/vec4.hpp>

#include <cstdint>

namespace pom::samples {

class FragmentCounter {
 public:
  FragmentCounter(uint32_t width, uint32_t height) : width_(width), height_(height) {}

  void add_triangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c);

  uint64_t fragments() const { return fragments_; }
  uint64_t triangles() const { return triangles_; }
  uint64_t clipped_triangles() const { return clipped_; }

 private:
  uint32_t width_, height_;
  uint64_t fragments_ = 0, triangles_ = 0, clipped_ = 0;
};

}  // namespace pom::samples
