// Nurbs' model: a closed rational bicubic B-spline surface (uniform knots, periodic in both
// directions) over a bumpy torus-shaped control net with alternating weights, split into
// its bicubic patches (one per control-net cell, each over a 4 x 4 window of control
// points), and each patch tessellated on the CPU into a regular grid of triangles.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace pom::samples::nurbs {

struct PatchVertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;  // the patch's own parameters, 0..1
};

class NurbsSurface {
 public:
  // `ring` x `tube` control points around the torus' two circles (each at least 4).
  NurbsSurface(uint32_t ring, uint32_t tube);

  uint32_t patch_count() const { return ring_ * tube_; }

  // Patch p's (tess + 1)^2 vertices, row by row (v outer, u inner).
  void tessellate(uint32_t patch, uint32_t tess, std::vector<PatchVertex>* out) const;

 private:
  const glm::vec4& control(uint32_t i, uint32_t j) const { return net_[(j % tube_) * ring_ + (i % ring_)]; }

  uint32_t ring_, tube_;
  std::vector<glm::vec4> net_;  // homogeneous: (w x, w y, w z, w)
};

// Indices of a tess x tess grid of quads over (tess + 1)^2 row-major vertices, two
// triangles per quad (the same for every patch: draws use vertexOffset).
std::vector<uint16_t> grid_indices(uint32_t tess);

}  // namespace pom::samples::nurbs
