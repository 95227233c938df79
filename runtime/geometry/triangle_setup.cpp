// Triangle setup (see primitive_setup.h). Operation order follows llvmpipe line by line;
// this file is compiled with -ffp-contract=off because llvmpipe's setup builds separate
// LLVM fmul/fsub instructions (no contraction) and its C code runs on baseline x86-64.
#include <cmath>
#include <cstring>

#include "geometry/fixed_point.h"
#include "geometry/primitive_setup.h"
#include "records/ring_records.h"

namespace pom::geometry {

namespace rec = pom::records;

SetupOutcome prepare_triangle(const SetupContext& ctx, const SetupVertex& v0, const SetupVertex& v1,
                              const SetupVertex& v2, PreparedPrimitive* out) {
  PreparedPrimitive& p = *out;
  p.kind = rec::kPrimKindTriangle;
  // calc_fixed_position() (SSE path).
  p.x[0] = snap_triangle_coord(v0.window[0], ctx.pixel_offset);
  p.x[1] = snap_triangle_coord(v1.window[0], ctx.pixel_offset);
  p.x[2] = snap_triangle_coord(v2.window[0], ctx.pixel_offset);
  p.y[0] = snap_triangle_coord(v0.window[1], ctx.pixel_offset);
  p.y[1] = snap_triangle_coord(v1.window[1], ctx.pixel_offset);
  p.y[2] = snap_triangle_coord(v2.window[1], ctx.pixel_offset);
  p.dx01 = wrap_sub(p.x[0], p.x[1]);
  p.dy01 = wrap_sub(p.y[0], p.y[1]);
  p.dx20 = wrap_sub(p.x[2], p.x[0]);
  p.dy20 = wrap_sub(p.y[2], p.y[0]);
  const int64_t area = wrap_sub64(int64_t(p.dx01) * p.dy20, int64_t(p.dx20) * p.dy01);
  if (area == 0) return SetupOutcome::culled_zero_area;

  // triangle_ccw / triangle_cw / triangle_both chosen by lp_setup_choose_triangle().
  const bool ccw = area > 0;
  const bool front = ccw ? ctx.ccw_is_front : !ctx.ccw_is_front;
  switch (ctx.cull_mode) {
    case CullMode::none:
      break;
    case CullMode::back:
      if (!front) return SetupOutcome::culled_facing;
      break;
    case CullMode::front:
      if (front) return SetupOutcome::culled_facing;
      break;
    case CullMode::front_and_back:
      return SetupOutcome::culled_facing;
  }
  p.front_facing = front;
  p.v[0] = &v0;
  p.v[1] = &v1;
  p.v[2] = &v2;
  p.flat_source = ctx.provoking_last ? v2.varyings : v0.varyings;
  if (!ccw && ctx.provoking_last) {
    // rotate_fixed_position_01(): swap v0 and v1 so that v2 keeps provoking.
    int32_t t = p.x[0];
    p.x[0] = p.x[1];
    p.x[1] = t;
    t = p.y[0];
    p.y[0] = p.y[1];
    p.y[1] = t;
    p.dx01 = wrap_sub(0, p.dx01);
    p.dy01 = wrap_sub(0, p.dy01);
    p.dx20 = wrap_sub(p.x[2], p.x[0]);
    p.dy20 = wrap_sub(p.y[2], p.y[0]);
    p.v[0] = &v1;
    p.v[1] = &v0;
  } else if (!ccw) {
    // rotate_fixed_position_12(): swap v1 and v2 so that v0 keeps provoking.
    int32_t t = p.x[2];
    p.x[2] = p.x[1];
    p.x[1] = t;
    t = p.y[2];
    p.y[2] = p.y[1];
    p.y[1] = t;
    const int32_t dx01 = p.dx01, dy01 = p.dy01;
    p.dx01 = wrap_sub(0, p.dx20);
    p.dy01 = wrap_sub(0, p.dy20);
    p.dx20 = wrap_sub(0, dx01);
    p.dy20 = wrap_sub(0, dy01);
    p.v[1] = &v2;
    p.v[2] = &v1;
  }

  // Bounding box in pixels: inclusive x0, "exclusive" x1 rounding of do_triangle_ccw().
  auto min3 = [](int32_t a, int32_t b, int32_t c) {
    return a < b ? (a < c ? a : c) : (b < c ? b : c);
  };
  auto max3 = [](int32_t a, int32_t b, int32_t c) {
    return a > b ? (a > c ? a : c) : (b > c ? b : c);
  };
  const int32_t minx = min3(p.x[0], p.x[1], p.x[2]), maxx = max3(p.x[0], p.x[1], p.x[2]);
  const int32_t miny = min3(p.y[0], p.y[1], p.y[2]), maxy = max3(p.y[0], p.y[1], p.y[2]);
  PixelRect bbox;
  bbox.x0 = minx >> kFixedOrder;
  bbox.x1 = wrap_sub(maxx, 1) >> kFixedOrder;
  bbox.y0 = miny >> kFixedOrder;
  bbox.y1 = wrap_sub(maxy, 1) >> kFixedOrder;
  if (!rects_intersect(ctx.draw_region, bbox)) return SetupOutcome::culled_outside;
  bbox.x0 = bbox.x0 > 0 ? bbox.x0 : 0;
  bbox.y0 = bbox.y0 > 0 ? bbox.y0 : 0;
  p.box = intersect_rects(ctx.draw_region, bbox);

  p.twice_area_fixed = area > 0 ? uint64_t(area) : uint64_t(0) - uint64_t(area);
  p.extent_fixed = uint64_t(int64_t(maxx) - minx) + uint64_t(int64_t(maxy) - miny);
  return SetupOutcome::drawn;
}

float triangle_depth_offset(const SetupContext& ctx, const float dxyz01[3], const float dxyz20[3],
                            float ooa, float z0, float z1, float z2) {
  // res12 = cross(e, f).xy
  const float res1 = dxyz20[2] * dxyz01[1] - dxyz20[1] * dxyz01[2];
  const float res2 = dxyz20[0] * dxyz01[2] - dxyz20[2] * dxyz01[0];
  const float dzdx = std::fabs(res1 * ooa);
  const float dzdy = std::fabs(res2 * ooa);
  // LLVMRealUGT select: dzdx when greater or unordered.
  const float max_value = !(dzdx <= dzdy) ? dzdx : dzdy;
  const float mult = max_value * ctx.bias_slope;
  float zoffset;
  if (ctx.float_depth) {
    // bias = units * 2^(exponent(max |z|) - 23), maxss semantics (a > b ? a : b).
    const float a0 = std::fabs(z0), a1 = std::fabs(z1), a2 = std::fabs(z2);
    const float max01 = a0 > a1 ? a0 : a1;
    const float maxz = a2 > max01 ? a2 : max01;
    const float bias = float_depth_bias_unit(maxz) * ctx.bias_units;
    zoffset = bias + mult;
  } else {
    zoffset = ctx.bias_units + mult;
  }
  if (ctx.bias_clamp > 0) {
    zoffset = ctx.bias_clamp < zoffset ? ctx.bias_clamp : zoffset;  // minss(clamp, z)
  } else if (ctx.bias_clamp < 0) {
    zoffset = ctx.bias_clamp > zoffset ? ctx.bias_clamp : zoffset;  // maxss(clamp, z)
  }
  return zoffset;
}

namespace {

// Four fp32 lanes, as llvmpipe's setup computes a whole vec4 attribute at once. Lane-wise
// IEEE operations, so the result is the same as four scalar evaluations in this order.
typedef float f4 __attribute__((vector_size(16)));

inline f4 load4(const float* p) {
  f4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store4(float* p, f4 v) { std::memcpy(p, &v, sizeof v); }
inline f4 splat(float x) { return f4{x, x, x, x}; }

// The derived values of init_args(), broadcast.
struct PlaneSetup {
  f4 dy20_ooa, dy01_ooa, dx20_ooa, dx01_ooa;
  f4 x0_center, y0_center;
};

// calc_coef4().
inline void calc_coef4(const PlaneSetup& s, f4 a0, f4 a1, f4 a2, f4* out_a0, f4* out_dadx,
                       f4* out_dady) {
  const f4 da01 = a0 - a1;
  const f4 da20 = a2 - a0;
  const f4 dadx = da01 * s.dy20_ooa - da20 * s.dy01_ooa;
  const f4 dady = da20 * s.dx01_ooa - da01 * s.dx20_ooa;
  const f4 attr_v0 = dadx * s.x0_center + dady * s.y0_center;
  *out_a0 = a0 - attr_v0;
  *out_dadx = dadx;
  *out_dady = dady;
}

}  // namespace

void write_triangle_setup(const SetupContext& ctx, const PreparedPrimitive& p, uint32_t* packet) {
  // init_args(): position deltas and 1 / area from the unsnapped window positions. (The
  // division is started first so that the integer edge work below overlaps it.)
  const float* w0 = p.v[0]->window;
  const float* w1 = p.v[1]->window;
  const float* w2 = p.v[2]->window;
  const f4 pos0 = load4(w0), pos1 = load4(w1), pos2 = load4(w2);
  const f4 dxy01 = pos0 - pos1;
  const f4 dxy20 = pos2 - pos0;
  const float e = dxy01[0] * dxy20[1];
  const float f = dxy01[1] * dxy20[0];
  const float ooa = 1.0f / (e - f);

  // Edge functions (SSE path of do_triangle_ccw): plane i runs from vertex i to i+1.
  uint32_t* planes = packet + rec::kPrimWordPlanes;
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1;
    const int32_t dcdx = wrap_sub(p.y[i], p.y[j]);
    const int32_t dcdy = wrap_sub(p.x[i], p.x[j]);
    int64_t c = wrap_sub64(int64_t(dcdx) * p.x[i], int64_t(dcdy) * p.y[i]);
    // Top-left rule, y down: left edges and top edges are inside.
    if (dcdx < 0 || (dcdx == 0 && dcdy >= 0))
      c = static_cast<int64_t>(static_cast<uint64_t>(c) + 1);
    write_plane(planes + 4 * i, c, wrap_shl(dcdx, kFixedOrder), wrap_shl(dcdy, kFixedOrder));
  }
  write_plane(planes + 12, 1, 0, 0);  // 4th plane: always inside

  float depth_offset = 0.0f;
  if (ctx.depth_bias) {
    const float d01[3] = {dxy01[0], dxy01[1], dxy01[2]};
    const float d20[3] = {dxy20[0], dxy20[1], dxy20[2]};
    depth_offset = triangle_depth_offset(ctx, d01, d20, ooa, w0[2], w1[2], w2[2]);
  }

  PlaneSetup s;
  s.dy20_ooa = splat(dxy20[1] * ooa);
  s.dy01_ooa = splat(dxy01[1] * ooa);
  s.dx20_ooa = splat(dxy20[0] * ooa);
  s.dx01_ooa = splat(dxy01[0] * ooa);
  s.x0_center = splat(w0[0] - ctx.pixel_offset);
  s.y0_center = splat(w0[1] - ctx.pixel_offset);

  // The position coefficients (slot 0): z and w are what the fragment stage uses.
  f4 a0, dadx, dady;
  calc_coef4(s, pos0, pos1, pos2, &a0, &dadx, &dady);
  float* out = reinterpret_cast<float*>(packet);
  float* z = out + rec::kPrimWordZPlane;
  z[0] = a0[2];
  z[1] = dadx[2];
  z[2] = dady[2];
  float* w = out + rec::kPrimWordWPlane;
  w[0] = a0[3];
  w[1] = dadx[3];
  w[2] = dady[3];
  out[rec::kPrimWordDepthOffset] = depth_offset;

  float* slot = out + rec::kPrimWordVaryings;
  const f4 oow0 = splat(w0[3]), oow1 = splat(w1[3]), oow2 = splat(w2[3]);
  for (uint32_t i = 0; i < ctx.varying_count; ++i, slot += rec::kVaryingSlotWords) {
    const uint32_t interp = ctx.interpolation[i];
    if (interp == rec::kInterpFlat) {
      store4(slot, load4(p.flat_source + 4 * i));
      store4(slot + 4, splat(0.0f));
      store4(slot + 8, splat(0.0f));
      continue;
    }
    f4 b0 = load4(p.v[0]->varyings + 4 * i);
    f4 b1 = load4(p.v[1]->varyings + 4 * i);
    f4 b2 = load4(p.v[2]->varyings + 4 * i);
    if (interp == rec::kInterpSmooth) {
      // apply_perspective_corr(): premultiply by 1/w.
      b0 = b0 * oow0;
      b1 = b1 * oow1;
      b2 = b2 * oow2;
    }
    calc_coef4(s, b0, b1, b2, &a0, &dadx, &dady);
    store4(slot, a0);
    store4(slot + 4, dadx);
    store4(slot + 8, dady);
  }
}

}  // namespace pom::geometry
