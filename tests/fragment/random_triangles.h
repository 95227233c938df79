// Random overlapping triangles for the fragment-side tests (fixed seeds): sub-pixel,
// slivers, small, large (subdivided into 64x64 stamps, often clipped at the target's
// edge), and some at shared constant depths (w = 1) so that depth ties happen, with one
// colour per triangle (arbitrary floats, a few outside [0, 1] for clamping). Clip-space
// positions are built from window positions with -ffp-contract=off, so the tests know
// which window positions the geometry stage and lavapipe see.
#pragma once

#include <cstdint>
#include <vector>

namespace pom::fragment_test {

struct SceneData {
  std::vector<float> clip;    // 4 floats per vertex, 3 vertices per triangle
  std::vector<float> colors;  // 4 floats per triangle
};

SceneData random_scene(uint32_t seed, uint32_t width, uint32_t height, uint32_t count);

}  // namespace pom::fragment_test
