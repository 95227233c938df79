// The fragment tests' random scenes (random_triangles.h).
#include "random_triangles.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace pom::fragment_test {

namespace {

void add_vertex(std::vector<float>& out, float wx, float wy, float z, float w, uint32_t width, uint32_t height) {
  out.push_back((2.0f * wx / float(width) - 1.0f) * w);
  out.push_back((2.0f * wy / float(height) - 1.0f) * w);
  out.push_back(z * w);
  out.push_back(w);
}

}  // namespace

SceneData random_scene(uint32_t seed, uint32_t width, uint32_t height, uint32_t count) {
  std::mt19937 rng(seed);
  auto uniform = [&rng](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
  const float w_px = float(width), h_px = float(height);
  SceneData s;
  for (uint32_t i = 0; i < count; ++i) {
    float wx[3], wy[3];
    const float cx = uniform(-0.1f * w_px, 1.1f * w_px);
    const float cy = uniform(-0.1f * h_px, 1.1f * h_px);
    const uint32_t kind = i % 6;
    switch (kind) {
      case 0:  // sub-pixel
        for (int v = 0; v < 3; ++v) {
          wx[v] = cx + uniform(-0.8f, 0.8f);
          wy[v] = cy + uniform(-0.8f, 0.8f);
        }
        break;
      case 1: {  // sliver
        const float a = uniform(0.0f, 6.2831853f), len = uniform(4.0f, 0.8f * w_px);
        const float dx = std::cos(a), dy = std::sin(a), thick = uniform(0.1f, 1.5f);
        wx[0] = cx;
        wy[0] = cy;
        wx[1] = cx + dx * len;
        wy[1] = cy + dy * len;
        wx[2] = cx + dx * len * 0.5f - dy * thick;
        wy[2] = cy + dy * len * 0.5f + dx * thick;
        break;
      }
      case 4: {  // larger than a 64x64 stamp (subdivided), often than the target (clipped)
        const float size = uniform(40.0f, 1.2f * std::max(w_px, h_px));
        for (int v = 0; v < 3; ++v) {
          wx[v] = cx + uniform(-size, size);
          wy[v] = cy + uniform(-size, size);
        }
        break;
      }
      default: {  // small to medium; kind 5 at a shared constant depth
        const float size = kind == 2 ? uniform(1.0f, 8.0f) : uniform(6.0f, 30.0f);
        for (int v = 0; v < 3; ++v) {
          wx[v] = cx + uniform(-size, size);
          wy[v] = cy + uniform(-size, size);
        }
        break;
      }
    }
    // Constant-depth triangles (w = 1, so window z is exactly z) tie with each other and,
    // at 0.5, with the clear value: EQUAL / LESS_OR_EQUAL / ... differ from their strict
    // siblings there.
    const bool flat_z = kind == 5;
    const float flat_value = 0.25f * float(1 + rng() % 3);
    for (int v = 0; v < 3; ++v) {
      const float w = flat_z ? 1.0f : uniform(0.5f, 2.0f);
      const float z = flat_z ? flat_value : uniform(0.1f, 0.9f);
      add_vertex(s.clip, wx[v], wy[v], z, w, width, height);
    }
    // Arbitrary floats (rounding to UNORM8 matters), a few outside [0, 1] (clamping).
    float c[4] = {uniform(0.0f, 1.0f), uniform(0.0f, 1.0f), uniform(0.0f, 1.0f), uniform(0.0f, 1.0f)};
    if (i % 7 == 3) {
      c[0] = 1.25f;
      c[1] = -0.5f;
    }
    if (i % 11 == 5) c[3] = i % 2 ? 1.5f : -0.25f;
    s.colors.insert(s.colors.end(), c, c + 4);
  }
  return s;
}

}  // namespace pom::fragment_test
