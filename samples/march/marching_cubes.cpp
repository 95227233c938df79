// Volume and MarchingCubes (marching_cubes.h): the generated case table and extraction.
#include "marching_cubes.h"

#include <glm/geometric.hpp>

namespace pom::samples::march {
namespace {

// Corner c of a cell is at offset (c & 1, (c >> 1) & 1, (c >> 2) & 1).
struct Edge {
  uint8_t a, b;
};

std::array<Edge, 12> cell_edges() {
  std::array<Edge, 12> edges{};
  int n = 0;
  for (uint8_t a = 0; a < 8; ++a)
    for (uint8_t bit = 1; bit < 8; bit <<= 1)
      if (!(a & bit)) edges[n++] = Edge{a, uint8_t(a | bit)};
  return edges;
}

int edge_between(const std::array<Edge, 12>& edges, uint8_t p, uint8_t q) {
  for (int e = 0; e < 12; ++e)
    if ((edges[e].a == p && edges[e].b == q) || (edges[e].a == q && edges[e].b == p)) return e;
  return -1;
}

// The 6 faces, each as its 4 corners in cyclic order.
std::array<std::array<uint8_t, 4>, 6> cell_faces() {
  std::array<std::array<uint8_t, 4>, 6> faces{};
  int n = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const uint8_t fixed = uint8_t(1u << axis), u = uint8_t(1u << ((axis + 1) % 3)), w = uint8_t(1u << ((axis + 2) % 3));
    for (int side = 0; side < 2; ++side) {
      const uint8_t base = side ? fixed : 0;
      faces[n++] = {base, uint8_t(base | u), uint8_t(base | u | w), uint8_t(base | w)};
    }
  }
  return faces;
}

}  // namespace

Volume::Volume(uint32_t cells, const std::function<float(const glm::vec3&)>& field) : cells_(cells), field_(field) {
  const uint32_t n = cells + 1;
  values_.resize(size_t(n) * n * n);
  for (uint32_t z = 0; z < n; ++z)
    for (uint32_t y = 0; y < n; ++y)
      for (uint32_t x = 0; x < n; ++x) values_[(size_t(z) * n + y) * n + x] = field_(point(x, y, z));
}

glm::vec3 Volume::point(uint32_t x, uint32_t y, uint32_t z) const {
  const float scale = 2.0f / float(cells_);
  return glm::vec3(float(x) * scale - 1.0f, float(y) * scale - 1.0f, float(z) * scale - 1.0f);
}

glm::vec3 Volume::gradient(const glm::vec3& p) const {
  const float h = 1.0f / float(cells_);
  const glm::vec3 g(field_(p + glm::vec3(h, 0, 0)) - field_(p - glm::vec3(h, 0, 0)),
                    field_(p + glm::vec3(0, h, 0)) - field_(p - glm::vec3(0, h, 0)),
                    field_(p + glm::vec3(0, 0, h)) - field_(p - glm::vec3(0, 0, h)));
  const float length = glm::length(g);
  return length > 0.0f ? -g / length : glm::vec3(0, 0, 1);
}

MarchingCubes::MarchingCubes() {
  const std::array<Edge, 12> edges = cell_edges();
  const std::array<std::array<uint8_t, 4>, 6> faces = cell_faces();
  for (uint32_t pattern = 0; pattern < 256; ++pattern) {
    auto inside = [&](uint8_t corner) { return (pattern >> corner) & 1u; };
    // Each crossed edge ends up in two segments (one per face it borders).
    std::array<std::array<int, 2>, 12> links;
    for (auto& l : links) l = {-1, -1};
    auto link = [&](int e, int f) { links[e][links[e][0] < 0 ? 0 : 1] = f; };
    for (const auto& face : faces) {
      int crossed[4], count = 0;
      for (int j = 0; j < 4; ++j)
        if (inside(face[j]) != inside(face[(j + 1) % 4])) crossed[count++] = j;
      if (count == 2) {
        const int e0 = edge_between(edges, face[crossed[0]], face[(crossed[0] + 1) % 4]);
        const int e1 = edge_between(edges, face[crossed[1]], face[(crossed[1] + 1) % 4]);
        link(e0, e1);
        link(e1, e0);
      } else if (count == 4) {
        for (int j = 0; j < 4; ++j) {
          if (!inside(face[j])) continue;  // cut off each inside corner
          const int e0 = edge_between(edges, face[(j + 3) % 4], face[j]);
          const int e1 = edge_between(edges, face[j], face[(j + 1) % 4]);
          link(e0, e1);
          link(e1, e0);
        }
      }
    }
    std::array<bool, 12> used{};
    for (int start = 0; start < 12; ++start) {
      if (used[start] || links[start][0] < 0) continue;
      std::vector<uint8_t> loop;
      int previous = -1, current = start;
      while (!used[current]) {
        used[current] = true;
        loop.push_back(uint8_t(current));
        const int next = links[current][0] != previous ? links[current][0] : links[current][1];
        previous = current;
        current = next;
      }
      for (size_t i = 1; i + 1 < loop.size(); ++i) cases_[pattern].push_back({loop[0], loop[i], loop[i + 1]});
    }
  }
}

void MarchingCubes::extract(const Volume& volume, float iso, const std::array<uint32_t, 3>& begin,
                            const std::array<uint32_t, 3>& end, std::vector<SurfaceVertex>* out) const {
  static const std::array<Edge, 12> edges = cell_edges();
  for (uint32_t z = begin[2]; z < end[2]; ++z)
    for (uint32_t y = begin[1]; y < end[1]; ++y)
      for (uint32_t x = begin[0]; x < end[0]; ++x) {
        float values[8];
        uint32_t pattern = 0;
        for (uint32_t c = 0; c < 8; ++c) {
          values[c] = volume.value(x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1));
          pattern |= (values[c] > iso ? 1u : 0u) << c;
        }
        for (const std::array<uint8_t, 3>& triangle : cases_[pattern]) {
          for (uint8_t e : triangle) {
            const Edge& edge = edges[e];
            const glm::vec3 pa = volume.point(x + (edge.a & 1), y + ((edge.a >> 1) & 1), z + ((edge.a >> 2) & 1));
            const glm::vec3 pb = volume.point(x + (edge.b & 1), y + ((edge.b >> 1) & 1), z + ((edge.b >> 2) & 1));
            const float t = (iso - values[edge.a]) / (values[edge.b] - values[edge.a]);
            const glm::vec3 p = pa + (pb - pa) * t;
            out->push_back(SurfaceVertex{p, volume.gradient(p)});
          }
        }
      }
}

}  // namespace pom::samples::march
