// llvmpipe's draw region (framebuffer ∩ scissor ∩ viewport rectangle) and the per-draw
// depth-bias parameters of setup (see primitive_setup.h). Sources: lvp_execute.c
// (scissor), lp_setup.c (draw regions, viewport rectangle), lp_state_setup.c (depth-bias
// key), u_format.c (minimum resolvable depth).
#include <cmath>

#include "geometry/fixed_point.h"
#include "geometry/primitive_setup.h"

namespace pom::geometry {

namespace {

// u_rect_possible_intersection(): the intersection, or the canonical empty rectangle.
void possible_intersection(const PixelRect& a, PixelRect& b) {
  if (rects_intersect(a, b)) {
    b = intersect_rects(a, b);
  } else {
    b.x0 = b.y0 = 0;
    b.x1 = b.y1 = -1;
  }
}

}  // namespace

PixelRect compute_draw_region(const RasterState& state, const ViewportTransform& viewport, uint32_t viewport_index) {
  PixelRect region;
  region.x0 = 0;
  region.y0 = 0;
  region.x1 = static_cast<int32_t>(state.framebuffer_width) - 1;
  region.y1 = static_cast<int32_t>(state.framebuffer_height) - 1;

  RasterState::Scissor s{state.scissor_x, state.scissor_y, state.scissor_width, state.scissor_height};
  if (viewport_index > 0 && viewport_index <= state.extra_scissors.size()) s = state.extra_scissors[viewport_index - 1];
  // pipe_scissor_state keeps 16-bit fields; lp_setup_set_scissors makes them inclusive.
  const uint32_t minx = static_cast<uint32_t>(s.x) & 0xffffu;
  const uint32_t miny = static_cast<uint32_t>(s.y) & 0xffffu;
  const uint32_t maxx = (static_cast<uint32_t>(s.x) + s.width) & 0xffffu;
  const uint32_t maxy = (static_cast<uint32_t>(s.y) + s.height) & 0xffffu;
  PixelRect scissor;
  scissor.x0 = static_cast<int32_t>(minx);
  scissor.x1 = static_cast<int32_t>(maxx) - 1;
  scissor.y0 = static_cast<int32_t>(miny);
  scissor.y1 = static_cast<int32_t>(maxy) - 1;
  possible_intersection(scissor, region);
  if (viewport_index > 0) return region;

  // The "fake viewport scissor" of lp_setup_set_viewports (point_tri_clip is set by
  // lavapipe, a single viewport is in use).
  const float half_height = std::fabs(viewport.scale[1]);
  const float x0 = viewport.translate[0] - viewport.scale[0];
  const float y0 = viewport.translate[1] - half_height;
  PixelRect vpwh;
  vpwh.x0 = convert_truncate(x0 + 0.499f);
  vpwh.x1 = convert_truncate(viewport.scale[0] * 2.0f + x0 - 0.501f);
  vpwh.y0 = convert_truncate(y0 + 0.499f);
  vpwh.y1 = convert_truncate(half_height * 2.0f + y0 - 0.501f);
  PixelRect framebuffer;
  framebuffer.x0 = 0;
  framebuffer.y0 = 0;
  framebuffer.x1 = static_cast<int32_t>(state.framebuffer_width) - 1;
  framebuffer.y1 = static_cast<int32_t>(state.framebuffer_height) - 1;
  const bool need_vp_scissoring = vpwh.x0 != framebuffer.x0 || vpwh.x1 != framebuffer.x1 ||
                                  vpwh.y0 != framebuffer.y0 || vpwh.y1 != framebuffer.y1;
  if (need_vp_scissoring) possible_intersection(vpwh, region);
  return region;
}

void set_depth_bias(SetupContext& ctx, const RasterState& state) {
  ctx.float_depth = state.depth_format == DepthFormat::float32;
  if (!state.depth_bias_enable) {
    ctx.depth_bias = false;
    ctx.bias_units = ctx.bias_slope = ctx.bias_clamp = 0;
    return;
  }
  // util_get_depth_format_mrd(): 1 / (2^bits - 1) for UNORM depth, D24 when none.
  double mrd = 1.0 / ((1 << 24) - 1);
  if (state.depth_format == DepthFormat::unorm16) mrd = 1.0 / ((1ull << 16) - 1);
  if (ctx.float_depth)
    ctx.bias_units = state.depth_bias_constant;
  else
    ctx.bias_units = static_cast<float>(double(state.depth_bias_constant) * mrd * 2);
  ctx.bias_slope = state.depth_bias_slope;
  ctx.bias_clamp = state.depth_bias_clamp;
  // The offset code is generated only when one of these is non-zero.
  ctx.depth_bias = ctx.bias_slope != 0.0f || ctx.bias_units != 0.0f;
}

}  // namespace pom::geometry
