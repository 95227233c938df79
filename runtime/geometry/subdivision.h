// Large-primitive subdivision (paper section 3.2) and the fragment estimate the
// distribution processor balances with.
//
// A primitive whose rasterization box does not fit in one stamp is sent as several
// primitives with the same setup and different rasterization boxes: the box is cut by a
// grid of stamp_size x stamp_size stamps whose origin is the box's top-left corner
// rounded down to even coordinates ("primitive-aligned", and even so that no 2x2 quad is
// split between two rasterizers). Pieces come in row-major order and tile the box exactly.
//
// The fragment estimate of a piece is an upper bound on the pixels it can cover:
//   min(pixels of the piece's box, floor(A + W + H + 1))
// where A is the area of the snapped primitive and W + H its bounding-box extent in
// pixels. Covered pixel centres are lattice points of the closed snapped convex shape; a
// convex set holds at most A + P/2 + 1 lattice points (the classical bound, Pick's theorem
// for lattice polygons), and P <= 2(W + H). The property test checks the estimate against
// brute-force coverage.
#pragma once

#include <cstdint>

#include "geometry/geometry_types.h"

namespace pom::geometry {

struct StampGrid {
  PixelRect box;
  int32_t origin_x = 0, origin_y = 0;
  uint32_t stamp = 64;
  uint32_t columns = 1, rows = 1;

  uint32_t count() const { return columns * rows; }
  bool subdivided() const { return count() > 1; }
  // Piece `index` (row-major) of the box.
  PixelRect piece(uint32_t index) const;
};

// The bound floor(A + W + H + 1) for the whole primitive, computed exactly from twice its
// area (1/65536 pixel^2 units) and its extent W + H (1/256 pixel units).
inline uint32_t fragment_bound(uint64_t twice_area_fixed, uint64_t extent_fixed) {
  // (2A * 65536 + (W + H) * 256 * 512) / 131072 = A + W + H
  const uint64_t sum = twice_area_fixed + (extent_fixed << 9);
  const uint64_t bound = (sum >> 17) + 1;
  return bound > 0xffffffffull ? 0xffffffffu : static_cast<uint32_t>(bound);
}

// Estimate of a piece: min(box pixels, whole-primitive bound).
inline uint32_t piece_fragment_estimate(const PixelRect& piece, uint32_t primitive_bound) {
  const int64_t pixels = piece.area();
  return pixels < int64_t(primitive_bound) ? static_cast<uint32_t>(pixels) : primitive_bound;
}

inline StampGrid make_stamp_grid(const PixelRect& box, uint32_t stamp_size) {
  StampGrid g;
  g.box = box;
  g.stamp = stamp_size;
  // Round the origin down to even (two's complement & ~1 floors negative values too).
  g.origin_x = box.x0 & ~1;
  g.origin_y = box.y0 & ~1;
  if (box.empty()) {
    g.columns = g.rows = 0;
    return g;
  }
  const int64_t width = int64_t(box.x1) - g.origin_x + 1;
  const int64_t height = int64_t(box.y1) - g.origin_y + 1;
  if (width <= int64_t(stamp_size) && height <= int64_t(stamp_size)) return g;  // one stamp
  g.columns = static_cast<uint32_t>((width + stamp_size - 1) / stamp_size);
  g.rows = static_cast<uint32_t>((height + stamp_size - 1) / stamp_size);
  return g;
}

inline PixelRect StampGrid::piece(uint32_t index) const {
  const uint32_t row = index / columns;
  const uint32_t column = index % columns;
  const int64_t sx = int64_t(origin_x) + int64_t(column) * stamp;
  const int64_t sy = int64_t(origin_y) + int64_t(row) * stamp;
  PixelRect r;
  r.x0 = static_cast<int32_t>(sx > box.x0 ? sx : box.x0);
  r.y0 = static_cast<int32_t>(sy > box.y0 ? sy : box.y0);
  const int64_t ex = sx + stamp - 1, ey = sy + stamp - 1;
  r.x1 = static_cast<int32_t>(ex < box.x1 ? ex : box.x1);
  r.y1 = static_cast<int32_t>(ey < box.y1 ? ey : box.y1);
  return r;
}

}  // namespace pom::geometry
