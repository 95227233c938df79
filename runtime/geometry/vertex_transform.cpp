// Clip test and viewport transform of post-transform vertices (see vertex_transform.h).
// Compiled with -ffp-contract=off: the only fused operation is the explicit std::fma.
#include "geometry/vertex_transform.h"

#include <cmath>

namespace pom::geometry {

namespace {

// LLVM's unordered "a > b": true when a > b or either is NaN.
inline bool unordered_greater(float a, float b) { return !(a <= b); }

inline bool is_inf_or_nan(float v) { return !std::isfinite(v); }

}  // namespace

ViewportTransform make_viewport_transform(const Viewport& viewport, bool depth_zero_to_one) {
  ViewportTransform t{};
  const float half_width = 0.5f * viewport.width;
  const float half_height = 0.5f * viewport.height;
  t.scale[0] = half_width;
  t.translate[0] = half_width + viewport.x;
  t.scale[1] = half_height;
  t.translate[1] = half_height + viewport.y;
  // lavapipe computes the depth terms in double from the float depth range.
  const double n = viewport.min_depth;
  const double f = viewport.max_depth;
  if (depth_zero_to_one) {
    t.scale[2] = static_cast<float>(f - n);
    t.translate[2] = static_cast<float>(n);
  } else {
    t.scale[2] = static_cast<float>(0.5 * (f - n));
    t.translate[2] = static_cast<float>(0.5 * (n + f));
  }
  return t;
}

namespace {

// The body shared by the generic and the FMA-instruction builds of the loop; inlined into
// both, so std::fma becomes one instruction where the CPU has it (and stays an exactly
// rounded library call otherwise: same result, slower).
inline __attribute__((always_inline)) TransformedVertex transform_one(
    const float* vertex, const ViewportTransform& viewport, const ClipTestSettings& clip) {
  const float x = vertex[0], y = vertex[1], z = vertex[2], w = vertex[3];
  uint32_t mask = 0;
  // generate_clipmask(): planes 1-4 (xy), then 5-6 (z), then the clip distances.
  if (unordered_greater(x, w)) mask |= kClipRight;
  if (unordered_greater(0.0f, x + w)) mask |= kClipLeft;
  if (unordered_greater(y, w)) mask |= kClipBottom;
  if (unordered_greater(0.0f, y + w)) mask |= kClipTop;
  if (clip.clip_z) {
    if (clip.depth_zero_to_one) {
      if (unordered_greater(0.0f, z)) mask |= kClipNear;
    } else {
      if (unordered_greater(0.0f, z + w)) mask |= kClipNear;
    }
    if (unordered_greater(z, w)) mask |= kClipFar;
  }
  const float* distances = vertex + records::kVertexWordDistances;
  for (uint32_t i = 0; i < clip.clip_distance_count; ++i) {
    const float d = distances[i];
    if (unordered_greater(0.0f, d) || is_inf_or_nan(d)) mask |= 1u << (kClipFirstUserBit + i);
  }

  TransformedVertex out;
  const float oow = 1.0f / w;  // exact division, as generate_viewport() does
  // Fused, like llvm.fmuladd on an FMA-capable host (LAVAPIPE-EXACTNESS.md).
  out.window[0] = std::fma(x * oow, viewport.scale[0], viewport.translate[0]);
  out.window[1] = std::fma(y * oow, viewport.scale[1], viewport.translate[1]);
  out.window[2] = std::fma(z * oow, viewport.scale[2], viewport.translate[2]);
  out.window[3] = oow;
  out.clipmask = mask;
  return out;
}

void transform_loop(const float* vertices, uint32_t count, uint32_t stride,
                    const ViewportTransform& viewport, const ClipTestSettings& clip,
                    TransformedVertex* out) {
  for (uint32_t i = 0; i < count; ++i)
    out[i] = transform_one(vertices + size_t(i) * stride, viewport, clip);
}

#if defined(__x86_64__) && defined(__GNUC__)
#define POM_HAVE_FMA_CLONE 1
__attribute__((target("fma"))) void transform_loop_fma(const float* vertices, uint32_t count,
                                                       uint32_t stride,
                                                       const ViewportTransform& viewport,
                                                       const ClipTestSettings& clip,
                                                       TransformedVertex* out) {
  for (uint32_t i = 0; i < count; ++i)
    out[i] = transform_one(vertices + size_t(i) * stride, viewport, clip);
}
#endif

}  // namespace

TransformedVertex transform_vertex(const float* vertex, const records::VertexLayout& layout,
                                   const ViewportTransform& viewport,
                                   const ClipTestSettings& clip) {
  (void)layout;
  return transform_one(vertex, viewport, clip);
}

TransformedVertex transform_vertex_in_c(const float* vertex, const ViewportTransform& viewport,
                                        const ClipTestSettings& clip) {
  TransformedVertex out = transform_one(vertex, viewport, clip);
  // draw_cliptest_tmp.h: position * (1/w) * scale + translate, each operation rounded
  // (this file is compiled without contraction).
  const float oow = out.window[3];
  for (int k = 0; k < 3; ++k) {
    const float scaled = vertex[k] * oow * viewport.scale[k];
    out.window[k] = scaled + viewport.translate[k];
  }
  return out;
}

void transform_vertices(const float* vertices, uint32_t count, const records::VertexLayout& layout,
                        const ViewportTransform& viewport, const ClipTestSettings& clip,
                        TransformedVertex* out) {
  const uint32_t stride = layout.stride();
#ifdef POM_HAVE_FMA_CLONE
  static const bool has_fma = __builtin_cpu_supports("fma");
  if (has_fma) {
    transform_loop_fma(vertices, count, stride, viewport, clip, out);
    return;
  }
#endif
  transform_loop(vertices, count, stride, viewport, clip, out);
}

}  // namespace pom::geometry
