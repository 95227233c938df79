// Marching cubes (Lorensen and Cline 1987) on the CPU, as the paper's March application
// uses it: the isosurface of a scalar volume, extracted one subcube of cells at a time.
//
// The per-configuration triangulation (the classic 256-entry case table) is built at
// start-up instead of being typed in: for each of the 256 inside/outside patterns of a
// cell's corners, the surface crosses each face along one segment, or two on an ambiguous
// face, which always cut off the face's inside corners (a choice that depends on the face
// alone, so neighbouring cells agree and the surface has no holes); the segments link into
// closed loops around the cell and each loop becomes a triangle fan.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace pom::samples::march {

struct SurfaceVertex {
  glm::vec3 position;
  glm::vec3 normal;  // unit, pointing towards lower field values
};

// A sampled volume of (cells + 1)^3 values on the unit cube [-1, 1]^3.
class Volume {
 public:
  Volume(uint32_t cells, const std::function<float(const glm::vec3&)>& field);
  uint32_t cells() const { return cells_; }
  float value(uint32_t x, uint32_t y, uint32_t z) const { return values_[(size_t(z) * (cells_ + 1) + y) * (cells_ + 1) + x]; }
  glm::vec3 point(uint32_t x, uint32_t y, uint32_t z) const;
  glm::vec3 gradient(const glm::vec3& p) const;

 private:
  uint32_t cells_;
  std::function<float(const glm::vec3&)> field_;
  std::vector<float> values_;
};

class MarchingCubes {
 public:
  MarchingCubes();

  // Appends the triangles (3 vertices each) of the cells [begin, end) on each axis where
  // the field crosses `iso` (inside: value > iso).
  void extract(const Volume& volume, float iso, const std::array<uint32_t, 3>& begin,
               const std::array<uint32_t, 3>& end, std::vector<SurfaceVertex>* out) const;

  // Triangles of a corner pattern, each as three cell-edge numbers (0..11).
  const std::vector<std::array<uint8_t, 3>>& triangles(uint32_t pattern) const { return cases_[pattern]; }

 private:
  std::array<std::vector<std::array<uint8_t, 3>>, 256> cases_;
};

}  // namespace pom::samples::march
