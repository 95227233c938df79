// Depth bias for triangles drawn with polygon mode LINE or POINT, as lavapipe applies it.
//
// llvmpipe leaves unfilled triangles to Mesa's draw module and then clears the offset
// from its own setup state (lp_state_rasterizer.c), so lines and points are set up with
// no offset of their own. The draw module's pipeline runs clip -> cull -> offset ->
// flatshade -> unfilled (draw_pipe_validate.c); its offset stage (draw_pipe_offset.c)
// computes one offset per triangle that survives the cull (each fan triangle of a clipped
// one) from the triangle's window positions and the determinant the cull stage computed,
// and adds it to copies of the three vertices' window z, clamped to [0, 1]. The edges or
// vertices the unfilled stage then draws carry that z. lavapipe enables the stage for
// every fill mode when depthBiasEnable is set (lvp_execute.c: offset_tri, offset_line and
// offset_point together).
//
// The units, slope factor and clamp are the ones llvmpipe's triangle setup uses
// (set_depth_bias: units scaled by 2 * mrd for UNORM depth, or by the float unit at the
// triangle's largest |z| for float depth). What differs from lp_do_offset_tri is the
// arithmetic: the edge vectors are v0 - v2 and v1 - v2, the inverse determinant is the
// float determinant's, and the maximum and clamp are C's MAX2 / MIN2, which pick
// differently when a value is NaN (a zero-area triangle, which LINE mode still draws).
#pragma once

#include "geometry/primitive_setup.h"

namespace pom::geometry {

// The offset the draw module adds to the window z of the triangle (w0, w1, w2), whose
// float determinant (draw_pipe_cull.c: (w0 - w2) x (w1 - w2), z component) is `det`.
float unfilled_triangle_depth_offset(const SetupContext& ctx, const float* w0, const float* w1, const float* w2,
                                     float det);

// A window position with the offset added to its z and the sum clamped to [0, 1]
// (SATURATE: a NaN stays NaN). x, y and 1/w are copied unchanged.
void offset_window_position(const float* window, float z_offset, float out[4]);

}  // namespace pom::geometry
