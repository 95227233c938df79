// Rectangular line setup (see primitive_setup.h). C code in llvmpipe, so nothing is fused:
// this file is compiled with -ffp-contract=off.
#include <cmath>
#include <cstring>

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

}  // namespace

SetupOutcome prepare_line(const SetupContext& ctx, const SetupVertex& v1, const SetupVertex& v2,
                          PreparedPrimitive* out) {
  PreparedPrimitive& p = *out;
  p.kind = rec::kPrimKindLine;
  const float dx = v1.window[0] - v2.window[0];
  const float dy = v1.window[1] - v2.window[1];
  const float area = dx * dx + dy * dy;
  if (area == 0) return SetupOutcome::culled_zero_area;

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
  // struct lp_line_info of a rectangular line: dx, dy unchanged.
  const float dx = w1[0] - w2[0];
  const float dy = w1[1] - w2[1];
  const float oneoverarea = 1.0f / (dx * dx + dy * dy);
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
