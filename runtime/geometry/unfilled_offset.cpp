// The draw module's polygon offset for unfilled triangles (see unfilled_offset.h). Compiled
// with -ffp-contract=off: Mesa's C code runs on baseline x86-64, where nothing fuses.
#include "geometry/unfilled_offset.h"

#include <cmath>

namespace pom::geometry {

namespace {

// C's MAX2 / MIN2 (a > b ? a : b), kept literally because their NaN behaviour decides
// the offset of a zero-area triangle.
inline float max2(float a, float b) { return a > b ? a : b; }
inline float min2(float a, float b) { return a < b ? a : b; }

}  // namespace

float unfilled_triangle_depth_offset(const SetupContext& ctx, const float* w0, const float* w1, const float* w2,
                                     float det) {
  const float inv_det = 1.0f / det;
  const float ex = w0[0] - w2[0], ey = w0[1] - w2[1], ez = w0[2] - w2[2];
  const float fx = w1[0] - w2[0], fy = w1[1] - w2[1], fz = w1[2] - w2[2];
  // The plane's z gradient: (a, b) = cross(e, f).xy over the determinant.
  const float a = ey * fz - ez * fy;
  const float b = ez * fx - ex * fz;
  const float dzdx = std::fabs(a * inv_det);
  const float dzdy = std::fabs(b * inv_det);
  const float mult = max2(dzdx, dzdy) * ctx.bias_slope;

  float zoffset;
  if (ctx.float_depth) {
    const float max_abs_z = max2(max2(std::fabs(w0[2]), std::fabs(w1[2])), std::fabs(w2[2]));
    zoffset = ctx.bias_units * float_depth_bias_unit(max_abs_z) + mult;
  } else {
    zoffset = ctx.bias_units + mult;
  }
  // Any non-zero clamp (NaN included) applies, on the side its sign says.
  if (ctx.bias_clamp != 0.0f)
    zoffset = ctx.bias_clamp < 0.0f ? max2(zoffset, ctx.bias_clamp) : min2(zoffset, ctx.bias_clamp);
  return zoffset;
}

void offset_window_position(const float* window, float z_offset, float out[4]) {
  const float z = window[2] + z_offset;
  out[0] = window[0];
  out[1] = window[1];
  out[2] = z < 0.0f ? 0.0f : (z > 1.0f ? 1.0f : z);
  out[3] = window[3];
}

}  // namespace pom::geometry
