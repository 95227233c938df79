// The interface of primitive setup, exactly as llvmpipe 22.3.6 does it, for triangles
// (triangle_setup.cpp), rectangular lines (line_setup.cpp) and square points
// (point_setup.cpp), in two phases:
//   prepare_*()  the cheap part: snapping, area, facing, culling, bounding box ∩ draw
//                region; it decides culling, subdivision and routing before any plane
//                equation is computed;
//   write_*()    edge functions, plane equations and depth bias into a ring packet.
// Also here: the per-draw setup context (facing, culling, draw region, interpolation
// modes, depth bias) and llvmpipe's draw region (draw_region.cpp).
#pragma once

#include <cstdint>

#include "geometry/geometry_types.h"
#include "geometry/vertex_transform.h"

namespace pom::geometry {

// Per-draw constants of setup.
struct SetupContext {
  float pixel_offset = 0.5f;  // half_pixel_center, single sample
  bool ccw_is_front = true;
  CullMode cull_mode = CullMode::none;
  PixelRect draw_region;  // scissor ∩ framebuffer ∩ viewport rectangle (inclusive)
  uint32_t varying_count = 0;
  uint32_t interpolation[records::kMaxVaryingSlots] = {};

  // Depth bias as lp_state_setup.c sees it: `units` already scaled by 2 * mrd for UNORM
  // depth; for float depth it is multiplied by 2^(exponent(max |z|) - 23) per triangle.
  bool depth_bias = false;
  bool float_depth = false;
  float bias_units = 0, bias_slope = 0, bias_clamp = 0;

  float line_width = 1.0f;
  // VK_EXT_provoking_vertex's last-vertex mode (llvmpipe's !flatshade_first): flat values
  // from a triangle's v2 and a line's second vertex; a clockwise triangle reordered
  // (v1, v0, v2) instead of (v0, v2, v1), keeping v2 last.
  bool provoking_last = false;
  // VK_EXT_line_rasterization: false for Bresenham lines, llvmpipe's non-rectangular line
  // setup (diamond-exit ends, an integer width across the major axis).
  bool rectangular_lines = true;
};

// A vertex as setup reads it.
struct SetupVertex {
  const float* window;    // x, y, z, 1/w
  const float* varyings;  // 4 floats per slot
  uint32_t id;            // for vertex-packet accounting
};

enum class SetupOutcome : uint8_t {
  drawn,
  culled_zero_area,
  culled_facing,
  culled_outside,  // bounding box misses the draw region (or is empty)
};

// First phase of setup: everything needed to cull, subdivide and route. Filled by the
// prepare_* functions (no default initialisers: it is built once per primitive on the hot
// path).
struct PreparedPrimitive {
  uint32_t kind;             // records::kPrimKind*
  int32_t x[4], y[4];        // snapped corners (triangles use 3) in setup order
  const SetupVertex* v[3];   // vertices in setup order (triangles: after CW->CCW)
  const float* flat_source;  // varyings of the provoking vertex
  bool front_facing;
  PixelRect box;  // bounding box ∩ draw region, inclusive pixels
  // For the fragment bound, in fixed point (1/256 pixel): twice the area of the snapped
  // shape (1/65536 pixel^2 units) and its bounding-box width + height.
  uint64_t twice_area_fixed;
  uint64_t extent_fixed;
  // Triangles: fixed-point deltas after reordering (llvmpipe's struct fixed_position).
  int32_t dx01, dy01, dx20, dy20;
  // Points: the clamped fixed-point width.
  int32_t point_width;
};

// llvmpipe's draw region for viewport 0 (lp_setup.c try_update_scene_state with
// point_tri_clip, which lavapipe sets): framebuffer ∩ scissor ∩ the viewport rectangle
// rounded as lp_setup_set_viewports() does.
// With several viewports (a gl_ViewportIndex output), viewport i > 0 takes scissor i and
// no viewport rectangle: llvmpipe computes that one from viewport 0 and applies it to draw
// region 0 only.
PixelRect compute_draw_region(const RasterState& state, const ViewportTransform& viewport,
                              uint32_t viewport_index = 0);

// Fills the depth-bias members of `ctx` from the state (lp_make_setup_variant_key).
void set_depth_bias(SetupContext& ctx, const RasterState& state);

// u_rect helpers with llvmpipe's semantics (u_rect_test_intersection also fails when either
// rectangle is empty).
inline bool rects_intersect(const PixelRect& a, const PixelRect& b) {
  return !(a.x1 < b.x0 || b.x1 < a.x0 || a.y1 < b.y0 || b.y1 < a.y0 || a.x1 < a.x0 || a.y1 < a.y0 ||
           b.x1 < b.x0 || b.y1 < b.y0);
}
inline PixelRect intersect_rects(const PixelRect& a, const PixelRect& b) {
  PixelRect r;
  r.x0 = a.x0 > b.x0 ? a.x0 : b.x0;
  r.y0 = a.y0 > b.y0 ? a.y0 : b.y0;
  r.x1 = a.x1 < b.x1 ? a.x1 : b.x1;
  r.y1 = a.y1 < b.y1 ? a.y1 : b.y1;
  return r;
}

// ---- Triangles (lp_setup_tri.c, lp_state_setup.c) ----------------------------------
// prepare: snap to 1/256 (round to nearest even after subtracting the pixel centre),
// fixed-point area, zero-area rejection, facing, culling, CW -> CCW reordering (v1 and v2
// swapped: the first vertex provokes), bounding box min >> 8 / (max - 1) >> 8.
// write: three edge functions with the top-left rule (64-bit constants), plane equations
// of z, 1/w and every varying in fp32 from the unsnapped window positions with
// llvmpipe's operation order (nothing fused), and the depth bias.
SetupOutcome prepare_triangle(const SetupContext& ctx, const SetupVertex& v0, const SetupVertex& v1,
                              const SetupVertex& v2, PreparedPrimitive* out);
void write_triangle_setup(const SetupContext& ctx, const PreparedPrimitive& prim, uint32_t* packet);
// The polygon offset of lp_do_offset_tri() for a triangle with the given position deltas
// (x, y, z of v0 - v1 and of v2 - v0), inverse determinant and vertex depths.
float triangle_depth_offset(const SetupContext& ctx, const float dxyz01[3], const float dxyz20[3],
                            float ooa, float z0, float z1, float z2);

// ---- Lines (lp_setup_line.c, Vulkan's default rectangular lines) ---------------------
// A parallelogram offset by +-snap(perpendicular * width / 2) around the snapped end
// points (util_iround snapping), four edge functions with the top-left rule, a bounding
// box (min + 255) >> 8 .. ((max + 255) >> 8) - 1, plane equations that vary along the
// line direction only (d/dx = da * dx / len^2), flat attributes from the first vertex,
// always front facing, no depth bias.
SetupOutcome prepare_line(const SetupContext& ctx, const SetupVertex& v1, const SetupVertex& v2,
                          PreparedPrimitive* out);
void write_line_setup(const SetupContext& ctx, const PreparedPrimitive& prim, uint32_t* packet);

// ---- Points (lp_setup_point.c, point_quad_rasterization) ------------------------------
// A square of side max(1, round(size * 256) / 256) pixels (size clamped to 255) centred
// on the util_iround-snapped position, four axis-aligned edge functions with the top-left
// rule, constant attributes (smooth ones premultiplied by 1/w, as the fragment shader
// divides by w), constant z and w, and gl_PointCoord planes (upper-left origin) after the
// varyings.
constexpr float kMaxPointSize = 255.0f;  // LP_MAX_POINT_WIDTH
SetupOutcome prepare_point(const SetupContext& ctx, const SetupVertex& v, float point_size,
                           PreparedPrimitive* out);
void write_point_setup(const SetupContext& ctx, const PreparedPrimitive& prim, uint32_t* packet);

// Writes a 64-bit edge constant and per-pixel steps into a packet plane.
// (Two 64-bit stores: c_lo/c_hi, then dcdx/dcdy; the layout is little endian.)
inline void write_plane(uint32_t* plane, int64_t c, int32_t dcdx, int32_t dcdy) {
  const uint64_t steps = uint64_t(uint32_t(dcdx)) | (uint64_t(uint32_t(dcdy)) << 32);
  __builtin_memcpy(plane, &c, 8);
  __builtin_memcpy(plane + 2, &steps, 8);
}

inline uint32_t float_bits(float f) {
  uint32_t u;
  __builtin_memcpy(&u, &f, 4);
  return u;
}
inline float bits_float(uint32_t u) {
  float f;
  __builtin_memcpy(&f, &u, 4);
  return f;
}

// The depth-bias unit of a float depth buffer at a primitive whose largest |z| is
// `max_abs_z`: 2^(exponent(max_abs_z) - 23), computed on the float's bits and zero below
// 2^-103 rather than a denormal. llvmpipe's triangle setup (lp_do_offset_tri) and the
// draw module's offset stage (draw_pipe_offset.c) agree on this part of the offset; they
// differ in how they pick the maximum (see their callers).
inline float float_depth_bias_unit(float max_abs_z) {
  int32_t e = static_cast<int32_t>(float_bits(max_abs_z) & (0xffu << 23));
  e = static_cast<int32_t>(static_cast<uint32_t>(e) - (23u << 23));
  if (e < 0) e = 0;
  return bits_float(static_cast<uint32_t>(e));
}

}  // namespace pom::geometry
