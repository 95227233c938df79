// NurbsSurface (nurbs_surface.h): the control net, rational patch evaluation, tessellation.
#include "nurbs_surface.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace pom::samples::nurbs {
namespace {

constexpr float kPi = 3.14159265358979f;

// Uniform cubic B-spline basis functions and their derivatives at t in [0, 1].
void basis(float t, float b[4], float d[4]) {
  const float s = 1.0f - t;
  b[0] = s * s * s / 6.0f;
  b[1] = (3.0f * t * t * t - 6.0f * t * t + 4.0f) / 6.0f;
  b[2] = (-3.0f * t * t * t + 3.0f * t * t + 3.0f * t + 1.0f) / 6.0f;
  b[3] = t * t * t / 6.0f;
  d[0] = -0.5f * s * s;
  d[1] = 1.5f * t * t - 2.0f * t;
  d[2] = -1.5f * t * t + t + 0.5f;
  d[3] = 0.5f * t * t;
}

}  // namespace

NurbsSurface::NurbsSurface(uint32_t ring, uint32_t tube) : ring_(ring), tube_(tube) {
  net_.resize(size_t(ring) * tube);
  for (uint32_t j = 0; j < tube; ++j) {
    for (uint32_t i = 0; i < ring; ++i) {
      const float a = 2.0f * kPi * float(i) / float(ring);  // around the ring (z axis)
      const float b = 2.0f * kPi * float(j) / float(tube);  // around the tube
      const float bump = 1.0f + 0.3f * std::sin(3.0f * a) * std::cos(2.0f * b);
      const float r = 0.3f * bump;
      const glm::vec3 p((1.0f + r * std::cos(b)) * std::cos(a), (1.0f + r * std::cos(b)) * std::sin(a), r * std::sin(b));
      const float w = ((i + j) % 2) ? 0.6f : 1.0f;
      net_[size_t(j) * ring + i] = glm::vec4(p * w, w);
    }
  }
}

void NurbsSurface::tessellate(uint32_t patch, uint32_t tess, std::vector<PatchVertex>* out) const {
  const uint32_t pi = patch % ring_, pj = patch / ring_;
  for (uint32_t y = 0; y <= tess; ++y) {
    for (uint32_t x = 0; x <= tess; ++x) {
      const float u = float(x) / float(tess), v = float(y) / float(tess);
      float bu[4], du[4], bv[4], dv[4];
      basis(u, bu, du);
      basis(v, bv, dv);
      glm::vec4 s(0.0f), su(0.0f), sv(0.0f);
      for (uint32_t l = 0; l < 4; ++l)
        for (uint32_t k = 0; k < 4; ++k) {
          const glm::vec4& c = control(pi + k, pj + l);
          s += c * (bu[k] * bv[l]);
          su += c * (du[k] * bv[l]);
          sv += c * (bu[k] * dv[l]);
        }
      // Rational surface S = A / W: dS = (dA - S dW) / W.
      const glm::vec3 position = glm::vec3(s) / s.w;
      const glm::vec3 tangent_u = (glm::vec3(su) - position * su.w) / s.w;
      const glm::vec3 tangent_v = (glm::vec3(sv) - position * sv.w) / s.w;
      glm::vec3 normal = glm::cross(tangent_u, tangent_v);
      const float length = glm::length(normal);
      normal = length > 0.0f ? normal / length : glm::vec3(0, 0, 1);
      out->push_back(PatchVertex{position, normal, glm::vec2(u, v)});
    }
  }
}

std::vector<uint16_t> grid_indices(uint32_t tess) {
  std::vector<uint16_t> indices;
  const uint32_t row = tess + 1;
  for (uint32_t y = 0; y < tess; ++y)
    for (uint32_t x = 0; x < tess; ++x) {
      const uint16_t a = uint16_t(y * row + x), b = uint16_t(a + 1), c = uint16_t(a + row), d = uint16_t(c + 1);
      indices.insert(indices.end(), {a, b, d, a, d, c});
    }
  return indices;
}

}  // namespace pom::samples::nurbs
