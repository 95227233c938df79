// llvmpipe setup and coverage on the CPU (see fragment_reference.h). Compiled with
// -ffp-contract=off: every float operation here is one rounded IEEE operation, fused
// only where llvmpipe fuses (std::fma).
#include "fragment_reference.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace pom::shader_test {
namespace {

using pom::shader::FragmentOutputLayout;
using pom::shader::Interpolation;
using pom::shader::kFragmentPrimitiveHeaderWords;

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
float from_bits(uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// llvmpipe shades a 4x4 block in two 8-wide SIMD vectors, its upper and lower 4x2 halves,
// each two horizontally adjacent quads; a vector with no covered pixel is skipped. Some of
// its results depend on the whole vector (the seamless cube filter's corner branch, loop
// exits of helper lanes), so the quads go out in the same pairs, as the two quads of one
// 8-lane subgroup (fragment_wrapper.h): both quads of a half with any coverage, the other
// one with an empty mask if need be.
void emit_quad_pair(RasterWork* work, int64_t qx, int64_t qy, uint32_t primitive_index, const uint32_t mask[2]) {
  if ((mask[0] | mask[1]) == 0) return;
  for (uint32_t half = 0; half < 2; ++half)
    work->quads.insert(work->quads.end(), {uint32_t(qx + 2 * half), uint32_t(qy), primitive_index, mask[half]});
}

// Post-viewport vertex as llvmpipe's draw module leaves it: window x, y, z and 1/w.
struct WindowVertex {
  float x, y, z, oow;
  const SceneVertex* source;
};

WindowVertex to_window(const SceneVertex& v, const Scene& scene) {
  const float oow = 1.0f / v.clip[3];  // exact divide
  const float half_w = float(scene.width) * 0.5f, half_h = float(scene.height) * 0.5f;
  WindowVertex w;
  w.x = std::fma(v.clip[0] * oow, half_w, half_w);  // fused, as draw's viewport code
  w.y = std::fma(v.clip[1] * oow, half_h, half_h);
  w.z = std::fma(v.clip[2] * oow, 1.0f, 0.0f);
  w.oow = oow;
  w.source = &v;
  return w;
}

// Round to nearest even into 1/256 pixel after moving the pixel centre to the origin.
int64_t snap(float window) { return int64_t(std::nearbyint((window - 0.5f) * 256.0f)); }

// One attribute's plane (lp_state_setup's emit_coef4), from the unsnapped positions.
struct SetupFactors {
  float dy20_ooa, dy01_ooa, dx20_ooa, dx01_ooa, x0_center, y0_center;
};

void plane(const SetupFactors& f, float a0, float a1, float a2, uint32_t* out) {
  const float da01 = a0 - a1;
  const float da20 = a2 - a0;
  const float dadx = da01 * f.dy20_ooa - da20 * f.dy01_ooa;
  const float dady = da20 * f.dx01_ooa - da01 * f.dx20_ooa;
  const float origin = a0 - (dadx * f.x0_center + dady * f.y0_center);
  out[0] = bits(origin);
  out[1] = bits(dadx);
  out[2] = bits(dady);
}

struct Edge {
  int64_t c, dcdx, dcdy;
};

Edge edge(int64_t xi, int64_t yi, int64_t dcdx, int64_t dcdy) {
  Edge e{dcdx * xi - dcdy * yi, dcdx, dcdy};
  if (dcdx < 0 || (dcdx == 0 && dcdy > 0)) e.c += 1;  // top-left rule, y down
  return e;
}

// util_iround: round half away from zero.
int64_t iround(float f) { return int64_t(f >= 0.0f ? f + 0.5f : f - 0.5f); }

void rasterize_points(const Scene& scene, const FragmentOutputLayout& layout, RasterWork* work) {
  const uint32_t words = layout.primitive_words();
  const int64_t width = std::max<int64_t>(256, iround(256.0f * scene.point_size));
  for (size_t p = 0; p < scene.vertices.size(); ++p) {
    const WindowVertex v = to_window(scene.vertices[p], scene);
    const int64_t x0 = iround(256.0f * (v.x - 0.5f)) - width / 2, y0 = iround(256.0f * (v.y - 0.5f)) - width / 2;
    std::vector<uint32_t> record(words, 0u);
    record[0] = 1u;  // points are front facing
    record[1] = uint32_t(p);
    record[4] = bits(v.z);
    record[8] = bits(v.oow);
    for (uint32_t s = 0; s < layout.input_slots && s < kReferenceSlots; ++s)
      for (uint32_t c = 0; c < 4; ++c) {
        const uint32_t b = v.source->slots[s][c];
        record[kFragmentPrimitiveHeaderWords + 16 * s + 4 * c] =
            layout.interpolation[s] == Interpolation::smooth ? bits(from_bits(b) * v.oow) : b;
      }
    if (layout.point_coord) {
      // texcoord_coef: 0.5 - (dadx * x0 + dady * y0), the subtraction in double.
      const float step = 256.0f / float(width);
      const float sx = v.x - 0.5f, sy = v.y - 0.5f;
      uint32_t* pc = &record[layout.point_coord_word()];
      pc[0] = bits(float(0.5 - double(step * sx + 0.0f * sy)));
      pc[1] = bits(step);
      pc[2] = bits(0.0f);
      pc[3] = bits(float(0.5 - double(0.0f * sx + step * sy)));
      pc[4] = bits(0.0f);
      pc[5] = bits(step);
    }
    const uint32_t primitive_index = uint32_t(work->primitives.size() / words);
    work->primitives.insert(work->primitives.end(), record.begin(), record.end());
    auto inside = [&](int64_t px, int64_t py) {
      return px >= 0 && py >= 0 && px < int64_t(scene.width) && py < int64_t(scene.height) && x0 <= 256 * px &&
             256 * px < x0 + width && y0 <= 256 * py && 256 * py < y0 + width;
    };
    const int64_t min_x = std::max<int64_t>(0, x0 >> 8), min_y = std::max<int64_t>(0, y0 >> 8);
    const int64_t max_x = std::min<int64_t>(scene.width - 1, (x0 + width) >> 8);
    const int64_t max_y = std::min<int64_t>(scene.height - 1, (y0 + width) >> 8);
    for (int64_t qy = min_y & ~int64_t(1); qy <= max_y; qy += 2)
      for (int64_t qx = min_x & ~int64_t(3); qx <= max_x; qx += 4) {
        uint32_t mask[2] = {0, 0};
        for (uint32_t half = 0; half < 2; ++half)
          for (uint32_t lane = 0; lane < 4; ++lane)
            if (inside(qx + 2 * half + (lane & 1), qy + (lane >> 1))) mask[half] |= 1u << lane;
        emit_quad_pair(work, qx, qy, primitive_index, mask);
      }
  }
}

}  // namespace

RasterWork rasterize_reference(const Scene& scene, const FragmentOutputLayout& layout) {
  RasterWork work;
  if (scene.point_size > 0.0f) {
    rasterize_points(scene, layout, &work);
    return work;
  }
  const uint32_t words = layout.primitive_words();
  for (size_t t = 0; t + 2 < scene.vertices.size(); t += 3) {
    WindowVertex v[3] = {to_window(scene.vertices[t], scene), to_window(scene.vertices[t + 1], scene),
                         to_window(scene.vertices[t + 2], scene)};
    int64_t x[3], y[3];
    for (int i = 0; i < 3; ++i) {
      x[i] = snap(v[i].x);
      y[i] = snap(v[i].y);
    }
    int64_t area = (x[0] - x[1]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[0] - y[1]);
    if (area == 0) continue;
    const bool front = area > 0;
    if (area < 0) {  // clockwise: v1 and v2 swap (first vertex provokes)
      std::swap(v[1], v[2]);
      std::swap(x[1], x[2]);
      std::swap(y[1], y[2]);
    }
    const Edge edges[3] = {edge(x[0], y[0], y[0] - y[1], x[0] - x[1]), edge(x[1], y[1], y[1] - y[2], x[1] - x[2]),
                           edge(x[2], y[2], y[2] - y[0], x[2] - x[0])};
    auto inside = [&](int64_t px, int64_t py) {
      for (const Edge& e : edges)
        if (e.c - e.dcdx * (px * 256) + e.dcdy * (py * 256) <= 0) return false;
      return true;
    };

    // Planes in fp32 from the unsnapped window positions.
    const float dx01 = v[0].x - v[1].x, dy01 = v[0].y - v[1].y;
    const float dx20 = v[2].x - v[0].x, dy20 = v[2].y - v[0].y;
    const float ooa = 1.0f / (dx01 * dy20 - dx20 * dy01);
    const SetupFactors f{dy20 * ooa, dy01 * ooa, dx20 * ooa, dx01 * ooa, v[0].x - 0.5f, v[0].y - 0.5f};
    const uint32_t primitive_index = uint32_t(work.primitives.size() / words);
    std::vector<uint32_t> record(words, 0u);
    record[0] = front ? 1u : 0u;
    record[1] = uint32_t(t / 3);
    plane(f, v[0].z, v[1].z, v[2].z, &record[4]);
    plane(f, v[0].oow, v[1].oow, v[2].oow, &record[8]);
    for (uint32_t s = 0; s < layout.input_slots && s < kReferenceSlots; ++s) {
      for (uint32_t c = 0; c < 4; ++c) {
        uint32_t* out = &record[kFragmentPrimitiveHeaderWords + 16 * s + 4 * c];
        const uint32_t b0 = v[0].source->slots[s][c], b1 = v[1].source->slots[s][c], b2 = v[2].source->slots[s][c];
        switch (layout.interpolation[s]) {
          case Interpolation::flat: out[0] = b0; break;
          case Interpolation::noperspective: plane(f, from_bits(b0), from_bits(b1), from_bits(b2), out); break;
          case Interpolation::smooth:  // llvmpipe interpolates a/w
            plane(f, from_bits(b0) * v[0].oow, from_bits(b1) * v[1].oow, from_bits(b2) * v[2].oow, out);
            break;
        }
      }
    }
    work.primitives.insert(work.primitives.end(), record.begin(), record.end());

    // Quads aligned to even pixels over the bounding box, clipped to the framebuffer.
    const int64_t min_x = std::max<int64_t>(0, std::min({x[0], x[1], x[2]}) >> 8);
    const int64_t min_y = std::max<int64_t>(0, std::min({y[0], y[1], y[2]}) >> 8);
    const int64_t max_x = std::min<int64_t>(scene.width - 1, (std::max({x[0], x[1], x[2]}) - 1) >> 8);
    const int64_t max_y = std::min<int64_t>(scene.height - 1, (std::max({y[0], y[1], y[2]}) - 1) >> 8);
    for (int64_t qy = min_y & ~int64_t(1); qy <= max_y; qy += 2) {
      for (int64_t qx = min_x & ~int64_t(3); qx <= max_x; qx += 4) {
        uint32_t mask[2] = {0, 0};
        for (uint32_t half = 0; half < 2; ++half)
          for (uint32_t lane = 0; lane < 4; ++lane) {
            int64_t px = qx + 2 * half + (lane & 1), py = qy + (lane >> 1);
            if (px < int64_t(scene.width) && py < int64_t(scene.height) && inside(px, py)) mask[half] |= 1u << lane;
          }
        emit_quad_pair(&work, qx, qy, primitive_index, mask);
      }
    }
  }
  return work;
}

Scene make_point_scene(uint32_t seed, float size, float lo, float hi) {
  Scene scene = make_scene(seed, lo, hi);
  scene.point_size = size;
  uint32_t state = seed * 747796405u + 2891336453u;
  auto next = [&]() {
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / float(1u << 24);
  };
  // Reuse the scene's varyings; new positions: centres inside the view volume (a point
  // outside is clipped whole), squares partly outside the framebuffer; w in [1, 3].
  for (SceneVertex& v : scene.vertices) {
    const float w = 1.0f + 2.0f * next();
    v.clip[0] = (next() * 1.96f - 0.98f) * w;
    v.clip[1] = (next() * 1.96f - 0.98f) * w;
    v.clip[2] = next() * w;
    v.clip[3] = w;
  }
  return scene;
}

Scene make_scene(uint32_t seed, float lo, float hi, uint32_t integer_components) {
  Scene scene;
  uint32_t state = seed * 2654435761u + 12345u;
  auto next = [&]() {
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / float(1u << 24);
  };
  // ndc x, y, depth z in [0, 1], w: clip = (x w, y w, z w, w).
  auto vertex = [&](float nx, float ny, float z, float w) {
    SceneVertex v;
    v.clip[0] = nx * w;
    v.clip[1] = ny * w;
    v.clip[2] = z * w;
    v.clip[3] = w;
    for (uint32_t s = 0; s < kReferenceSlots; ++s)
      for (uint32_t c = 0; c < 4; ++c) {
        float value = lo + (hi - lo) * next();
        v.slots[s][c] = (integer_components >> (4 * s + c)) & 1u ? uint32_t(int32_t(next() * 100.0f)) : bits(value);
      }
    return v;
  };
  auto add = [&](SceneVertex a, SceneVertex b, SceneVertex c) { scene.vertices.insert(scene.vertices.end(), {a, b, c}); };
  // A floor in strong perspective (w from 1 to 12), counter-clockwise.
  add(vertex(-0.95f, 0.95f, 0.2f, 1.0f), vertex(0.97f, 0.9f, 0.3f, 1.5f), vertex(0.1f, -0.93f, 0.9f, 12.0f));
  // Clockwise, overlapping.
  add(vertex(-0.6f, -0.7f, 0.5f, 2.0f), vertex(-0.1f, 0.4f, 0.4f, 1.0f), vertex(0.7f, -0.2f, 0.6f, 3.0f));
  // A sliver and random small triangles.
  add(vertex(-0.9f, -0.1f, 0.5f, 1.0f), vertex(0.9f, 0.02f, 0.5f, 1.0f), vertex(0.9f, -0.05f, 0.5f, 1.0f));
  for (int i = 0; i < 10; ++i) {
    float cx = next() * 1.6f - 0.8f, cy = next() * 1.6f - 0.8f;
    SceneVertex a = vertex(cx + next() * 0.3f - 0.15f, cy + next() * 0.3f - 0.15f, next(), 1.0f + next() * 3.0f);
    SceneVertex b = vertex(cx + next() * 0.3f - 0.15f, cy + next() * 0.3f - 0.15f, next(), 1.0f + next() * 3.0f);
    SceneVertex c = vertex(cx + next() * 0.3f - 0.15f, cy + next() * 0.3f - 0.15f, next(), 1.0f + next() * 3.0f);
    add(a, b, c);
  }
  return scene;
}

}  // namespace pom::shader_test
