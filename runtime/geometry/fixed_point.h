// Float-to-fixed conversions exactly as llvmpipe performs them (LAVAPIPE-EXACTNESS.md,
// "Triangle setup and coverage"), and the wrapping integer helpers its setup relies on.
// Two different roundings exist in llvmpipe 22.3.6 and both are reproduced:
//   - triangles snap with SSE cvtps2dq: round to nearest even, NaN / out of range give
//     INT32_MIN (lp_setup_tri.c calc_fixed_position);
//   - lines and points snap with util_iround(): (int)(f + 0.5f) or (int)(f - 0.5f), the
//     addition rounded in float first (u_math.h on x86-64), truncation out of range gives
//     INT32_MIN as cvttss2si does.
#pragma once

#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pom::geometry {

constexpr int kFixedOrder = 8;  // subPixelPrecisionBits
constexpr int32_t kFixedOne = 1 << kFixedOrder;

// cvtss2si with the default rounding mode (round to nearest even).
inline int32_t convert_round_even(float v) {
#if defined(__SSE2__)
  return _mm_cvtss_si32(_mm_set_ss(v));
#else
  if (!(v >= -2147483648.0f && v < 2147483648.0f)) return INT32_MIN;
  return static_cast<int32_t>(std::nearbyint(v));
#endif
}

// cvttss2si: C's float-to-int cast as x86-64 executes it.
inline int32_t convert_truncate(float v) {
#if defined(__SSE2__)
  return _mm_cvttss_si32(_mm_set_ss(v));
#else
  if (!(v >= -2147483648.0f && v < 2147483648.0f)) return INT32_MIN;
  return static_cast<int32_t>(v);
#endif
}

// util_iround() of u_math.h on x86-64.
inline int32_t util_iround(float f) {
  return f >= 0.0f ? convert_truncate(f + 0.5f) : convert_truncate(f - 0.5f);
}

// Triangle vertex snap: round_to_nearest_even((x_win - pixel_offset) * 256), each step
// in fp32 as the SSE code does it.
inline int32_t snap_triangle_coord(float window_coord, float pixel_offset) {
  return convert_round_even((window_coord - pixel_offset) * static_cast<float>(kFixedOne));
}

// Line / point subpixel_snap(): util_iround(FIXED_ONE * a).
inline int32_t snap_line_coord(float a) { return util_iround(static_cast<float>(kFixedOne) * a); }

// Two's-complement wrapping arithmetic on int32 (llvmpipe's int math wraps; C++ signed
// overflow would be undefined).
inline int32_t wrap_sub(int32_t a, int32_t b) {
  return static_cast<int32_t>(static_cast<uint32_t>(a) - static_cast<uint32_t>(b));
}
inline int32_t wrap_add(int32_t a, int32_t b) {
  return static_cast<int32_t>(static_cast<uint32_t>(a) + static_cast<uint32_t>(b));
}
inline int32_t wrap_shl(int32_t a, int s) {
  return static_cast<int32_t>(static_cast<uint32_t>(a) << s);
}
inline int64_t wrap_sub64(int64_t a, int64_t b) {
  return static_cast<int64_t>(static_cast<uint64_t>(a) - static_cast<uint64_t>(b));
}

}  // namespace pom::geometry
