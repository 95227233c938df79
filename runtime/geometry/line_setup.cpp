// Rectangular line setup (see primitive_setup.h). C code in llvmpipe, so nothing is fused:
// this file is compiled with -ffp-contract=off.
#include <cmath>
#include <cstring>
#include <utility>

#include "geometry/fixed_point.h"
#include "geometry/primitive_setup.h"
#include "records/ring_records.h"

namespace pom::geometry {

namespace rec = pom::records;

namespace {

inline int32_t min4(const int32_t* v) {
  int32_t m = v[0];
  for (int i = 1; i < 4; ++i) m = v[i] < m ? v[i] : m;
  return m;
}
inline int32_t max4(const int32_t* v) {
  int32_t m = v[0];
  for (int i = 1; i < 4; ++i) m = v[i] > m ? v[i] : m;
  return m;
}

// Twice the absolute area of the (convex) quadrilateral x[], y[], fixed-point units.
uint64_t quad_twice_area(const int32_t* x, const int32_t* y) {
  int64_t twice = 0;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) & 3;
    twice += int64_t(x[i]) * y[j] - int64_t(x[j]) * y[i];
  }
  return twice >= 0 ? uint64_t(twice) : uint64_t(0) - uint64_t(twice);
}

inline bool sign_of(float x) { return x >= 0; }
inline float fracf(float f) { return f - std::floor(f); }

// try_setup_line's non-rectangular branch (the bottom edge rule off, as lavapipe has it):
// the ends shifted by the diamond-exit rule, the quad one integer width across the major
// axis. v1, v2 in the line's order; x[], y[] in fixed point.
void non_rectangular_corners(const SetupContext& ctx, const float* v1, const float* v2, int32_t* x, int32_t* y) {
  const float dx = v1[0] - v2[0];
  const float dy = v1[1] - v2[1];
  const float width = ctx.line_width > 1.0f ? ctx.line_width : 1.0f;
  const float pixel_offset = ctx.pixel_offset;
  float x_offset = 0, y_offset = 0, x_offset_end = 0, y_offset_end = 0;
  const float x1diff = v1[0] - std::floor(v1[0]) - 0.5f;
  float y1diff = v1[1] - std::floor(v1[1]) - 0.5f;
  float x2diff = v2[0] - std::floor(v2[0]) - 0.5f;
  float y2diff = v2[1] - std::floor(v2[1]) - 0.5f;
  const int32_t fixed_width = util_iround(width) * kFixedOne;
  bool draw_start, draw_end;
  if (std::fabs(dx) >= std::fabs(dy)) {
    const float dydx = dy / dx;  // x-major
    if (y2diff == -0.5f && dy < 0.0f) y2diff = 0.5f;
    if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f) {
      draw_start = true;
    } else if (sign_of(x1diff) == sign_of(-dx)) {
      draw_start = false;
    } else if (sign_of(-y1diff) != sign_of(dy)) {
      draw_start = true;
    } else {
      const float yintersect = fracf(v1[1]) + x1diff * dydx;
      draw_start = yintersect < 1.0f && yintersect > 0.0f;
    }
    if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f) {
      draw_end = false;
    } else if (sign_of(x2diff) != sign_of(-dx)) {
      draw_end = false;
    } else if (sign_of(-y2diff) == sign_of(dy)) {
      draw_end = true;
    } else {
      const float yintersect = fracf(v2[1]) + x2diff * dydx;
      draw_end = yintersect < 1.0f && yintersect > 0.0f;
    }
    if (dx < 0.0f) {
      std::swap(v1, v2);  // v2 is to the right of v1
      const bool will_draw_start = x1diff <= 0.f;
      if (will_draw_start != draw_start) {
        x_offset_end = -x1diff - 0.5f;
        y_offset_end = x_offset_end * dydx;
      }
      const bool will_draw_end = x2diff > 0.f;
      if (will_draw_end != draw_end) {
        x_offset = -x2diff - 0.5f;
        y_offset = x_offset * dydx;
      }
    } else {
      const bool will_draw_start = x1diff > 0.f;
      if (will_draw_start != draw_start) {
        x_offset = -x1diff + 0.5f;
        y_offset = x_offset * dydx;
      }
      const bool will_draw_end = x2diff <= 0.f;
      if (will_draw_end != draw_end) {
        x_offset_end = -x2diff + 0.5f;
        y_offset_end = x_offset_end * dydx;
      }
    }
    x[0] = snap_line_coord(v1[0] + x_offset - pixel_offset);
    x[1] = snap_line_coord(v2[0] + x_offset_end - pixel_offset);
    x[2] = snap_line_coord(v2[0] + x_offset_end - pixel_offset);
    x[3] = snap_line_coord(v1[0] + x_offset - pixel_offset);
    y[0] = wrap_sub(snap_line_coord(v1[1] + y_offset - pixel_offset), fixed_width / 2);
    y[1] = wrap_sub(snap_line_coord(v2[1] + y_offset_end - pixel_offset), fixed_width / 2);
    y[2] = wrap_add(snap_line_coord(v2[1] + y_offset_end - pixel_offset), fixed_width / 2);
    y[3] = wrap_add(snap_line_coord(v1[1] + y_offset - pixel_offset), fixed_width / 2);
  } else {
    const float dxdy = dx / dy;  // y-major
    if (x2diff == -0.5f && dx < 0.0f) x2diff = 0.5f;
    if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f) {
      draw_start = true;
    } else if (sign_of(-y1diff) == sign_of(dy)) {
      draw_start = false;
    } else if (sign_of(x1diff) != sign_of(-dx)) {
      draw_start = true;
    } else {
      const float xintersect = fracf(v1[0]) + y1diff * dxdy;
      draw_start = xintersect < 1.0f && xintersect > 0.0f;
    }
    if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f) {
      draw_end = false;
    } else if (sign_of(-y2diff) != sign_of(dy)) {
      draw_end = false;
    } else if (sign_of(x2diff) == sign_of(-dx)) {
      draw_end = true;
    } else {
      const float xintersect = fracf(v2[0]) + y2diff * dxdy;
      draw_end = xintersect < 1.0f && xintersect >= 0.0f;
    }
    if (dy > 0.0f) {
      std::swap(v1, v2);  // v2 is on top of v1
      const bool will_draw_start = y1diff > 0.f;
      const bool will_draw_end = y2diff <= 0.f;
      if (will_draw_start != draw_start) {
        y_offset_end = -y1diff + 0.5f;
        x_offset_end = y_offset_end * dxdy;
      }
      if (will_draw_end != draw_end) {
        y_offset = -y2diff + 0.5f;
        x_offset = y_offset * dxdy;
      }
    } else {
      const bool will_draw_start = y1diff <= 0.f;
      const bool will_draw_end = y2diff > 0.f;
      if (will_draw_start != draw_start) {
        y_offset = -y1diff - 0.5f;
        x_offset = y_offset * dxdy;
      }
      if (will_draw_end != draw_end) {
        y_offset_end = -y2diff - 0.5f;
        x_offset_end = y_offset_end * dxdy;
      }
    }
    x[0] = wrap_sub(snap_line_coord(v1[0] + x_offset - pixel_offset), fixed_width / 2);
    x[1] = wrap_sub(snap_line_coord(v2[0] + x_offset_end - pixel_offset), fixed_width / 2);
    x[2] = wrap_add(snap_line_coord(v2[0] + x_offset_end - pixel_offset), fixed_width / 2);
    x[3] = wrap_add(snap_line_coord(v1[0] + x_offset - pixel_offset), fixed_width / 2);
    y[0] = snap_line_coord(v1[1] + y_offset - pixel_offset);
    y[1] = snap_line_coord(v2[1] + y_offset_end - pixel_offset);
    y[2] = snap_line_coord(v2[1] + y_offset_end - pixel_offset);
    y[3] = snap_line_coord(v1[1] + y_offset - pixel_offset);
  }
}

}  // namespace

SetupOutcome prepare_line(const SetupContext& ctx, const SetupVertex& v1, const SetupVertex& v2,
                          PreparedPrimitive* out) {
  PreparedPrimitive& p = *out;
  p.kind = rec::kPrimKindLine;
  const float dx = v1.window[0] - v2.window[0];
  const float dy = v1.window[1] - v2.window[1];
  const float area = dx * dx + dy * dy;
  if (area == 0) return SetupOutcome::culled_zero_area;

  if (!ctx.rectangular_lines) {
    non_rectangular_corners(ctx, v1.window, v2.window, p.x, p.y);
  } else {
    const float pixel_offset = ctx.pixel_offset;
    const float scale = (ctx.line_width * 0.5f) / std::sqrt(area);
    const int32_t tx = snap_line_coord(-dy * scale);
    const int32_t ty = snap_line_coord(+dx * scale);
    const int32_t x1 = snap_line_coord(v1.window[0] - pixel_offset);
    const int32_t x2 = snap_line_coord(v2.window[0] - pixel_offset);
    const int32_t y1 = snap_line_coord(v1.window[1] - pixel_offset);
    const int32_t y2 = snap_line_coord(v2.window[1] - pixel_offset);
    p.x[0] = wrap_sub(x1, tx);
    p.x[1] = wrap_sub(x2, tx);
    p.x[2] = wrap_add(x2, tx);
    p.x[3] = wrap_add(x1, tx);
    p.y[0] = wrap_sub(y1, ty);
    p.y[1] = wrap_sub(y2, ty);
    p.y[2] = wrap_add(y2, ty);
    p.y[3] = wrap_add(y1, ty);
  }

  const int32_t minx = min4(p.x), maxx = max4(p.x), miny = min4(p.y), maxy = max4(p.y);
  PixelRect bbox;
  bbox.x0 = wrap_add(minx, kFixedOne - 1) >> kFixedOrder;
  bbox.x1 = (wrap_add(maxx, kFixedOne - 1) >> kFixedOrder) - 1;
  bbox.y0 = wrap_add(miny, kFixedOne - 1) >> kFixedOrder;
  bbox.y1 = (wrap_add(maxy, kFixedOne - 1) >> kFixedOrder) - 1;
  if (!rects_intersect(ctx.draw_region, bbox)) return SetupOutcome::culled_outside;
  bbox.x0 = bbox.x0 > 0 ? bbox.x0 : 0;
  bbox.y0 = bbox.y0 > 0 ? bbox.y0 : 0;
  p.box = intersect_rects(ctx.draw_region, bbox);

  p.v[0] = &v1;
  p.v[1] = &v2;
  p.v[2] = nullptr;
  p.flat_source = ctx.provoking_last ? v2.varyings : v1.varyings;  // try_setup_line's pv
  p.front_facing = true;
  p.twice_area_fixed = quad_twice_area(p.x, p.y);
  p.extent_fixed = uint64_t(int64_t(maxx) - minx) + uint64_t(int64_t(maxy) - miny);
  return SetupOutcome::drawn;
}

void write_line_setup(const SetupContext& ctx, const PreparedPrimitive& p, uint32_t* packet) {
  uint32_t* planes = packet + rec::kPrimWordPlanes;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) & 3;
    const int32_t dcdy = wrap_sub(p.x[i], p.x[j]);
    const int32_t dcdx = wrap_sub(p.y[i], p.y[j]);
    int64_t c = wrap_sub64(int64_t(dcdx) * p.x[i], int64_t(dcdy) * p.y[i]);
    if (dcdx < 0 || (dcdx == 0 && dcdy > 0)) c = static_cast<int64_t>(static_cast<uint64_t>(c) + 1);
    write_plane(planes + 4 * i, c, wrap_shl(dcdx, kFixedOrder), wrap_shl(dcdy, kFixedOrder));
  }

  const float* w1 = p.v[0]->window;
  const float* w2 = p.v[1]->window;
  // struct lp_line_info: dx, dy unchanged for a rectangular line; a non-rectangular one
  // interpolates along its major axis only ("the preferred wide-lines formula").
  float dx = w1[0] - w2[0];
  float dy = w1[1] - w2[1];
  const float oneoverarea = 1.0f / (dx * dx + dy * dy);
  if (!ctx.rectangular_lines) {
    if (std::fabs(dx) >= std::fabs(dy)) {
      const float dydx = dy / dx;
      dx *= 1.0f + dydx * dydx;
      dy = 0.0f;
    } else {
      const float dxdy = dx / dy;
      dx = 0.0f;
      dy *= 1.0f + dxdy * dxdy;
    }
  }
  const float x_center = w1[0] - ctx.pixel_offset;
  const float y_center = w1[1] - ctx.pixel_offset;
  // linear_coef() / perspective_coef().
  auto coef = [&](float a1, float a2, float* a0, float* dadx_out, float* dady_out) {
    const float da21 = a1 - a2;
    const float dadx = da21 * dx * oneoverarea;
    const float dady = da21 * dy * oneoverarea;
    *dadx_out = dadx;
    *dady_out = dady;
    *a0 = a1 - (dadx * x_center + dady * y_center);
  };

  float* out = reinterpret_cast<float*>(packet);
  float* z = out + rec::kPrimWordZPlane;
  coef(w1[2], w2[2], &z[0], &z[1], &z[2]);
  float* w = out + rec::kPrimWordWPlane;
  coef(w1[3], w2[3], &w[0], &w[1], &w[2]);
  out[rec::kPrimWordDepthOffset] = 0.0f;

  float* slot = out + rec::kPrimWordVaryings;
  for (uint32_t i = 0; i < ctx.varying_count; ++i, slot += rec::kVaryingSlotWords) {
    const uint32_t interp = ctx.interpolation[i];
    if (interp == rec::kInterpFlat) {
      std::memcpy(slot, p.flat_source + 4 * i, 4 * sizeof(float));
      for (int k = 4; k < 12; ++k) slot[k] = 0.0f;
      continue;
    }
    const float* a1 = p.v[0]->varyings + 4 * i;
    const float* a2 = p.v[1]->varyings + 4 * i;
    for (int k = 0; k < 4; ++k) {
      if (interp == rec::kInterpSmooth)
        coef(a1[k] * w1[3], a2[k] * w2[3], &slot[k], &slot[4 + k], &slot[8 + k]);
      else
        coef(a1[k], a2[k], &slot[k], &slot[4 + k], &slot[8 + k]);
    }
  }
}

}  // namespace pom::geometry
