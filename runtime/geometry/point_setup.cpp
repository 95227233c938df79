// Point setup (see primitive_setup.h). llvmpipe's point code is C; this file is compiled with
// -ffp-contract=off.
#include <cstring>

#include "geometry/fixed_point.h"
#include "geometry/primitive_setup.h"
#include "records/ring_records.h"

namespace pom::geometry {

namespace rec = pom::records;

SetupOutcome prepare_point(const SetupContext& ctx, const SetupVertex& v, float point_size,
                           PreparedPrimitive* out) {
  PreparedPrimitive& p = *out;
  p.kind = rec::kPrimKindPoint;
  float size = point_size;
  if (size > kMaxPointSize) size = kMaxPointSize;
  const int32_t snapped_size = snap_line_coord(size);
  const int32_t fixed_width = kFixedOne > snapped_size ? kFixedOne : snapped_size;
  const int32_t x0 = wrap_sub(snap_line_coord(v.window[0] - ctx.pixel_offset), fixed_width / 2);
  const int32_t y0 = wrap_sub(snap_line_coord(v.window[1] - ctx.pixel_offset), fixed_width / 2);
  p.x[0] = x0;
  p.x[1] = wrap_add(x0, fixed_width);
  p.y[0] = y0;
  p.y[1] = wrap_add(y0, fixed_width);
  PixelRect bbox;
  bbox.x0 = p.x[0] >> kFixedOrder;
  bbox.x1 = (wrap_add(p.x[1], kFixedOne - 1) >> kFixedOrder) - 1;
  bbox.y0 = p.y[0] >> kFixedOrder;
  bbox.y1 = (wrap_add(p.y[1], kFixedOne - 1) >> kFixedOrder) - 1;
  if (!rects_intersect(ctx.draw_region, bbox)) return SetupOutcome::culled_outside;
  p.box = intersect_rects(ctx.draw_region, bbox);
  p.point_width = fixed_width;
  p.v[0] = &v;
  p.v[1] = p.v[2] = nullptr;
  p.flat_source = v.varyings;
  p.front_facing = true;
  p.twice_area_fixed = 2 * uint64_t(fixed_width) * uint64_t(fixed_width);
  p.extent_fixed = 2 * uint64_t(fixed_width);
  return SetupOutcome::drawn;
}

void write_point_setup(const SetupContext& ctx, const PreparedPrimitive& p, uint32_t* packet) {
  // The planes are cut to the (draw-region trimmed) box as try_setup_point() does.
  const PixelRect& b = p.box;
  uint32_t* planes = packet + rec::kPrimWordPlanes;
  const int32_t left = p.x[0] > wrap_shl(b.x0, 8) ? p.x[0] : wrap_shl(b.x0, 8);
  const int32_t right = p.x[1] < wrap_shl(b.x1 + 1, 8) ? p.x[1] : wrap_shl(b.x1 + 1, 8);
  const int32_t top = p.y[0] > wrap_shl(b.y0, 8) ? p.y[0] : wrap_shl(b.y0, 8);
  const int32_t bottom = p.y[1] < wrap_shl(b.y1 + 1, 8) ? p.y[1] : wrap_shl(b.y1 + 1, 8);
  // +1 on the left and top planes: the top-left fill rule.
  write_plane(planes + 0, int64_t(wrap_sub(0, left)) + 1, -kFixedOne, 0);
  write_plane(planes + 4, right, kFixedOne, 0);
  write_plane(planes + 8, int64_t(wrap_sub(0, top)) + 1, 0, kFixedOne);
  write_plane(planes + 12, bottom, 0, -kFixedOne);

  const float* w = p.v[0]->window;
  float* out = reinterpret_cast<float*>(packet);
  float* zp = out + rec::kPrimWordZPlane;
  zp[0] = w[2];
  zp[1] = zp[2] = 0.0f;
  float* wp = out + rec::kPrimWordWPlane;
  wp[0] = w[3];
  wp[1] = wp[2] = 0.0f;
  out[rec::kPrimWordDepthOffset] = 0.0f;

  float* slot = out + rec::kPrimWordVaryings;
  for (uint32_t i = 0; i < ctx.varying_count; ++i, slot += rec::kVaryingSlotWords) {
    // Flat slots from the provoking vertex (another one for the points of unfilled triangles).
    const float* a = (ctx.interpolation[i] == rec::kInterpFlat ? p.flat_source : p.v[0]->varyings) + 4 * i;
    for (int k = 0; k < 4; ++k)
      slot[k] = ctx.interpolation[i] == rec::kInterpSmooth ? a[k] * w[3] : a[k];
    for (int k = 4; k < 12; ++k) slot[k] = 0.0f;
  }

  // texcoord_coef() for gl_PointCoord, perspective form (premultiplied by w like a smooth
  // input); the 0.5 - (...) is evaluated in double as the C code does.
  const float w0 = w[3];
  const float step = static_cast<float>(kFixedOne) / static_cast<float>(p.point_width);
  const float x0 = w[0] - ctx.pixel_offset;
  const float y0 = w[1] - ctx.pixel_offset;
  float s_dadx = step, s_dady = 0.0f;
  float s_a0 = static_cast<float>(0.5 - double(s_dadx * x0 + s_dady * y0));
  float t_dadx = 0.0f, t_dady = step;
  float t_a0 = static_cast<float>(0.5 - double(t_dadx * x0 + t_dady * y0));
  s_dadx *= w0;
  s_dady *= w0;
  s_a0 *= w0;
  t_dadx *= w0;
  t_dady *= w0;
  t_a0 *= w0;
  float* pc = slot;
  pc[0] = s_a0;
  pc[1] = s_dadx;
  pc[2] = s_dady;
  pc[3] = t_a0;
  pc[4] = t_dadx;
  pc[5] = t_dady;
}

}  // namespace pom::geometry
