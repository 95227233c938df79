// FragmentCounter (fragment_counter.h): llvmpipe-style snapped scan conversion.
#include "fragment_counter.h"

#include <algorithm>
#include <cmath>

namespace pom::samples {
namespace {

struct Fixed {
  int64_t x, y;  // window coordinates minus 0.5, in 1/256 pixel
};

bool outside_depth_range(const glm::vec4& v) { return !(v.w > 0.0f) || v.z < 0.0f || v.z > v.w; }

Fixed snap(const glm::vec4& clip, uint32_t width, uint32_t height) {
  const float inv_w = 1.0f / clip.w;
  const float half_w = 0.5f * float(width), half_h = 0.5f * float(height);
  const float x = clip.x * inv_w * half_w + half_w;
  const float y = clip.y * inv_w * half_h + half_h;
  return Fixed{std::llrint(double(x - 0.5f) * 256.0), std::llrint(double(y - 0.5f) * 256.0)};
}

// Edge a->b of a triangle wound so that its interior is where every edge function is >= 0
// (y down): a top edge runs exactly horizontally to the right, a left edge runs upwards.
bool top_left(const Fixed& a, const Fixed& b) {
  const int64_t dx = b.x - a.x, dy = b.y - a.y;
  return (dy == 0 && dx > 0) || dy < 0;
}

}  // namespace

void FragmentCounter::add_triangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c) {
  ++triangles_;
  if (outside_depth_range(a) || outside_depth_range(b) || outside_depth_range(c)) {
    ++clipped_;
    return;
  }
  Fixed v[3] = {snap(a, width_, height_), snap(b, width_, height_), snap(c, width_, height_)};
  const int64_t area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
  if (area == 0) return;
  if (area < 0) std::swap(v[1], v[2]);

  // Pixel (px, py) has its centre at fixed point (256 px, 256 py).
  const int64_t min_x = std::min({v[0].x, v[1].x, v[2].x}), max_x = std::max({v[0].x, v[1].x, v[2].x});
  const int64_t min_y = std::min({v[0].y, v[1].y, v[2].y}), max_y = std::max({v[0].y, v[1].y, v[2].y});
  const int64_t x0 = std::max<int64_t>(0, (min_x + 255) >> 8), x1 = std::min<int64_t>(width_ - 1, max_x >> 8);
  const int64_t y0 = std::max<int64_t>(0, (min_y + 255) >> 8), y1 = std::min<int64_t>(height_ - 1, max_y >> 8);
  if (x0 > x1 || y0 > y1) return;

  int64_t dx[3], dy[3], bias[3];
  for (int e = 0; e < 3; ++e) {
    const Fixed& p = v[e];
    const Fixed& q = v[(e + 1) % 3];
    dx[e] = q.x - p.x;
    dy[e] = q.y - p.y;
    bias[e] = top_left(p, q) ? 0 : -1;  // a pixel exactly on a non-top-left edge is out
  }
  for (int64_t py = y0; py <= y1; ++py) {
    for (int64_t px = x0; px <= x1; ++px) {
      bool inside = true;
      for (int e = 0; e < 3 && inside; ++e) {
        const Fixed& p = v[e];
        const int64_t f = dx[e] * (py * 256 - p.y) - dy[e] * (px * 256 - p.x);
        inside = f + bias[e] >= 0;
      }
      fragments_ += inside ? 1 : 0;
    }
  }
}

}  // namespace pom::samples
