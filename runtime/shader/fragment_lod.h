// llvmpipe's (Mesa 22.3 gallivm) level-of-detail computation, reimplemented as GLSL helpers
// of the fragment wrapper, for the cases an explicit-gradient sample cannot reproduce:
//   - pom_lod_bias_d<N>(P, size, bias) -> float: the LOD of an implicit-LOD sample with a
//     shader bias (texture(s, P, bias)), which the rewriter then samples with explicit Lod.
//     Folding the bias into the gradients is not the same: llvmpipe adds the bias after
//     log2, and with a NEAREST mip filter an unbiased sample takes another rounding path;
//   - pom_query_lod_d<N>_s<k>(P, size, levels) -> vec2: OpImageQueryLod (textureQueryLod),
//     which needs the sampler's static state (options.samplers[k]);
//     pom_query_lod_cube_s<k>(P, size, levels) the same for a cube map, with the cube
//     map's per-pixel LOD (pom_lod_cube_bias without the bias);
//   - pom_lod_cube_bias(P, size, bias) -> float: the LOD of an implicit-LOD cube-map sample
//     with a shader bias (see "Cube maps" below), sampled with explicit Lod;
//   - pom_lod_aniso_bias_d2(P, size, bias) -> float: pom_lod_bias_d2 for a sampler that may
//     filter anisotropically (see "Anisotropic samplers" below).
//
// What llvmpipe does by default (no GALLIVM_PERF flags: rho_approx and brilinear off):
//   gradients: per quad, P[TR] - P[TL] and P[BL] - P[TL] (pom_gradx/pom_grady);
//   rho^2 (N >= 2): max(sum_i (dPi/dx * size_i)^2, sum_i (dPi/dy * size_i)^2), summed in
//     coordinate order, each multiply and add rounded on its own;
//   rho^2 (N == 1): (max(|ds/dx|, |ds/dy|) * width)^2;
//   sample LOD: fast_log2(rho^2) * 0.5 + shader bias, fast_log2(x) = (exponent(x) - 1) +
//     mantissa(x) (mantissa in [1, 2)), one fp32 add;
//   query LOD:  fast_log2(rho^2) * 0.5 + sampler bias (22.3 uses the same fast_log2 for
//     queries; later Mesa switched them to the polynomial lp_build_log2: measured, the
//     native answers are the piecewise-linear ones); x = that LOD clamped to [minLod,
//     maxLod] (where llvmpipe applies them), rounded to even for a NEAREST mip filter,
//     clamped to [0, levels - 1]; y = the unclamped LOD.
// The size is textureSize(s, 0) of the view (llvmpipe's first_level minification).
//
// Cube maps (lp_build_cube_lookup with need_derivs, then lp_build_rho with derivatives):
//   llvmpipe computes a cube map's LOD per pixel (even for implicit LOD), from the
//   direction P and its fine derivatives dP/dx, dP/dy (right - left, bottom - top of the
//   pixel's row / column): face selection as the sampler does it (x major if |x| > |y|,
//   z major if |z| >= max(|x|, |y|), else y), ma the major coordinate, the face's (sc, tc)
//   and their derivatives mirrored by sign bits, then
//     d(s)/dx = (d(sc)/dx - (d(ma)/dx * (1/ma)) * sc) * (0.5 * (1/ma))   (same for t and y),
//   rho^2 = max(sum_i (size_i * ds_i/dx)^2, sum_i (size_i * ds_i/dy)^2), every operation
//   rounded on its own, infinite or NaN rho^2 -> 0; Lod = fast_log2(rho^2) * 0.5 + bias.
//   Without a bias the rewriter needs none of this: an explicit-gradient sample with the
//   fine derivatives of P makes llvmpipe run exactly that computation itself (and keeps
//   its level rounding, which depends on the sampler's mip mode).
//
// Anisotropic samplers (lp_build_pmin, in place of lp_build_rho): the same per-quad sums
//   rx = sum_i (dPi/dx * size_i)^2 and ry = sum_i (dPi/dy * size_i)^2, but the smaller one
//   (lp_build_min) is the squared rho; the maxAnisotropy clamp there selects
//   max(rx, ry) / maxAniso^2 only when min > min * maxAniso^2, which never holds for
//   maxAniso >= 1, so the sampler's value does not enter. Lod = fast_log2(rho^2) * 0.5 +
//   bias as above.
//
// Header-only (inline): included by fragment_wrapper.cpp, the one user, so that the
// library's source list (runtime/CMakeLists.txt) needs no new entry.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "shader/fragment_wrapper.h"

namespace pom::shader {
namespace lod_detail {

// The exact fp32 value of a constant, written as its bits: decimal literals would go
// through glslang's own rounding.
inline std::string float_bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  std::ostringstream s;
  s << "uintBitsToFloat(0x" << std::hex << u << "u)";
  return s.str();
}

inline const char* vec_type(uint32_t n) {
  static const char* names[] = {"float", "vec2", "vec3", "vec4"};
  return names[n - 1];
}
inline const char* ivec_type(uint32_t n) {
  static const char* names[] = {"int", "ivec2", "ivec3", "ivec4"};
  return names[n - 1];
}

inline void emit_rho(std::ostringstream& g, uint32_t n) {
  const std::string suffix = n == 1 ? "f1" : "v" + std::to_string(n);
  g << "float pom_lp_rho2_d" << n << "(" << vec_type(n) << " p, " << ivec_type(n) << " size) {\n"
    << "  " << vec_type(n) << " dx = pom_gradx_" << suffix << "(p), dy = pom_grady_" << suffix << "(p);\n"
    << "  " << vec_type(n) << " s = " << vec_type(n) << "(size);\n";
  if (n == 1) {
    // rho_approx off only matters from two dimensions on: 1D takes max(|dx|, |dy|) * size.
    g << "  precise float rho = max(abs(dx), abs(dy)) * s;\n"
         "  precise float rho2 = rho * rho;\n"
         "  return rho2;\n";
  } else {
    g << "  precise " << vec_type(n) << " ax = dx * s;\n"
      << "  precise " << vec_type(n) << " ay = dy * s;\n"
      << "  precise " << vec_type(n) << " ax2 = ax * ax;\n"
      << "  precise " << vec_type(n) << " ay2 = ay * ay;\n"
      << "  precise float rx = ax2.x + ax2.y;\n"
      << "  precise float ry = ay2.x + ay2.y;\n";
    if (n == 3) g << "  rx = rx + ax2.z;\n  ry = ry + ay2.z;\n";
    // lp_build_max: x > y ? x : y (SSE maxps with y second).
    g << "  return rx > ry ? rx : ry;\n";
  }
  g << "}\n";
}

// The squared rho of an anisotropic 2D sample (lp_build_pmin, see the header comment).
inline void emit_aniso_rho(std::ostringstream& g) {
  g << "float pom_lp_pmin2_d2(vec2 p, ivec2 size) {\n"
       "  vec2 dx = pom_gradx_v2(p), dy = pom_grady_v2(p);\n"
       "  vec2 s = vec2(size);\n"
       "  precise vec2 ax = dx * s;\n"
       "  precise vec2 ay = dy * s;\n"
       "  precise vec2 ax2 = ax * ax;\n"
       "  precise vec2 ay2 = ay * ay;\n"
       "  precise float rx = ax2.x + ax2.y;\n"
       "  precise float ry = ay2.x + ay2.y;\n"
       // lp_build_min: x < y ? x : y.
       "  return rx < ry ? rx : ry;\n"
       "}\n";
}

// rho^2 of a cube-map sample at direction p with derivatives dx, dy (see the header comment).
inline void emit_cube_rho(std::ostringstream& g) {
  g << "float pom_lp_cube_rho2(vec3 p, vec3 dx, vec3 dy, ivec2 size) {\n"
       "  vec3 a = abs(p);\n"
       "  bool x_major = a.x > a.y;\n"
       "  float max_xy = a.x > a.y ? a.x : a.y;\n"  // lp_build_max
       "  bool z_major = a.z >= max_xy;\n"
       "  float ma = z_major ? p.z : (x_major ? p.x : p.y);\n"
       "  float madx = z_major ? dx.z : (x_major ? dx.x : dx.y);\n"
       "  float mady = z_major ? dy.z : (x_major ? dy.x : dy.y);\n"
       // The mirrorings are sign-bit flips (xor), as llvmpipe does them on the integers.
       "  uint sgn = floatBitsToUint(ma) & 0x80000000u;\n"
       "  uint neg = 0x80000000u;\n"
       "  uvec3 fs = z_major ? uvec3(floatBitsToUint(p.x), floatBitsToUint(dx.x), floatBitsToUint(dy.x)) ^ sgn\n"
       "           : x_major ? uvec3(floatBitsToUint(p.z), floatBitsToUint(dx.z), floatBitsToUint(dy.z)) ^ (sgn ^ neg)\n"
       "                     : uvec3(floatBitsToUint(p.x), floatBitsToUint(dx.x), floatBitsToUint(dy.x));\n"
       "  uvec3 ft = (z_major || x_major) ? uvec3(floatBitsToUint(p.y), floatBitsToUint(dx.y), floatBitsToUint(dy.y)) ^ neg\n"
       "                                  : uvec3(floatBitsToUint(p.z), floatBitsToUint(dx.z), floatBitsToUint(dy.z)) ^ sgn;\n"
       "  vec3 s = uintBitsToFloat(fs), t = uintBitsToFloat(ft);\n"
       "  precise float ima = 1.0 / ma;\n"
       "  precise float imahalf = 0.5 * ima;\n"
       "  precise float mdx = madx * ima;\n"
       "  precise float mdy = mady * ima;\n"
       "  precise float sdx = (s.y - mdx * s.x) * imahalf;\n"
       "  precise float tdx = (t.y - mdx * t.x) * imahalf;\n"
       "  precise float sdy = (s.z - mdy * s.x) * imahalf;\n"
       "  precise float tdy = (t.z - mdy * t.x) * imahalf;\n"
       "  vec2 fsize = vec2(size);\n"
       "  precise float ax = fsize.x * sdx, bx = fsize.y * tdx;\n"
       "  precise float ay = fsize.x * sdy, by = fsize.y * tdy;\n"
       "  precise float rx = ax * ax + bx * bx;\n"
       "  precise float ry = ay * ay + by * by;\n"
       "  float rho = rx > ry ? rx : ry;\n"
       // Infinite or NaN (exponent all ones) -> 0; on the bits, which no optimiser folds.
       "  return (floatBitsToUint(rho) & 0x7f800000u) == 0x7f800000u ? 0.0 : rho;\n"
       "}\n";
}

}  // namespace lod_detail

// Emits the LOD helpers among `functions` (link names the rewriter imported). Needs the
// wrapper's pom_gradx_*/pom_grady_* and pom_fma to be emitted before.
inline void emit_lod_helpers(std::ostringstream& g, const std::vector<std::string>& functions,
                      const FragmentWrapperOptions& options) {
  std::set<uint32_t> rho_dims;
  bool fast_log2 = false;
  struct Query {
    std::string name;
    uint32_t dims, sampler;  // dims 0: a cube map
  };
  std::vector<std::pair<std::string, uint32_t>> bias_helpers;
  std::vector<Query> queries;
  std::vector<std::string> cube_helpers;
  bool aniso_bias = false;
  for (const std::string& f : functions) {
    unsigned dims = 0, sampler = 0;
    if (std::sscanf(f.c_str(), "pom_query_lod_d%u_s%u", &dims, &sampler) == 2) {
      queries.push_back({f, dims, sampler});
      rho_dims.insert(dims);
      fast_log2 = true;
    } else if (std::sscanf(f.c_str(), "pom_query_lod_cube_s%u", &sampler) == 1) {
      queries.push_back({f, 0, sampler});
      cube_helpers.push_back(f);
      fast_log2 = true;
    } else if (std::sscanf(f.c_str(), "pom_lod_bias_d%u", &dims) == 1) {
      bias_helpers.push_back({f, dims});
      rho_dims.insert(dims);
      fast_log2 = true;
    } else if (f == "pom_lod_cube_bias") {
      cube_helpers.push_back(f);
      fast_log2 = true;
    } else if (f == "pom_lod_aniso_bias_d2") {
      aniso_bias = true;
      fast_log2 = true;
    }
  }
  using namespace lod_detail;
  for (uint32_t n : rho_dims) emit_rho(g, n);
  if (!cube_helpers.empty()) emit_cube_rho(g);
  if (fast_log2) {
    // lp_build_fast_log2: float(exponent - 1) + mantissa, one rounded add.
    g << "float pom_lp_fast_log2(float x) {\n"
         "  uint b = floatBitsToUint(x);\n"
         "  float e = float(int((b >> 23u) & 255u) - 128);\n"
         "  float m = uintBitsToFloat((b & 0x7fffffu) | 0x3f800000u);\n"
         "  precise float r = e + m;\n"
         "  return r;\n"
         "}\n";
  }
  if (aniso_bias) {
    emit_aniso_rho(g);
    g << "float pom_lod_aniso_bias_d2(vec2 p, ivec2 size, float bias) {\n"
         "  precise float lod = pom_lp_fast_log2(pom_lp_pmin2_d2(p, size)) * 0.5;\n"
         "  precise float biased = lod + bias;\n"
         "  return biased;\n"
         "}\n";
  }
  for (const auto& [name, n] : bias_helpers) {
    g << "float " << name << "(" << vec_type(n) << " p, " << ivec_type(n) << " size, float bias) {\n"
      << "  precise float lod = pom_lp_fast_log2(pom_lp_rho2_d" << n << "(p, size)) * 0.5;\n"
      << "  precise float biased = lod + bias;\n"
      << "  return biased;\n"
      << "}\n";
  }
  if (!cube_helpers.empty()) {
    // Per pixel: the pixel's own direction and fine derivatives.
    g << "float pom_lod_cube_bias(vec3 p, ivec2 size, float bias) {\n"
         "  float rho = pom_lp_cube_rho2(p, pom_dpdx_v3(p), pom_dpdy_v3(p), size);\n"
         "  precise float lod = pom_lp_fast_log2(rho) * 0.5;\n"
         "  precise float biased = lod + bias;\n"
         "  return biased;\n"
         "}\n";
  }
  for (const Query& q : queries) {
    const SamplerState& s = options.samplers[q.sampler];
    if (q.dims == 0)  // a cube map: per pixel, as its samples (pom_lod_cube_bias)
      g << "vec2 " << q.name << "(vec3 p, ivec2 size, int levels) {\n"
        << "  precise float lod = pom_lp_fast_log2(pom_lp_cube_rho2(p, pom_dpdx_v3(p), pom_dpdy_v3(p), size)) * 0.5;\n";
    else
      g << "vec2 " << q.name << "(" << vec_type(q.dims) << " p, " << ivec_type(q.dims) << " size, int levels) {\n"
        << "  precise float lod = pom_lp_fast_log2(pom_lp_rho2_d" << q.dims << "(p, size)) * 0.5;\n";
    // The sampler bias is added only when non-zero (lod_bias_non_zero); min/max LOD clamp
    // only where llvmpipe applies them (not at all when they are equal).
    if (s.mip_lod_bias != 0.0f) g << "  lod = lod + " << float_bits(s.mip_lod_bias) << ";\n";
    g << "  float x = lod;\n";
    if (s.min_lod != s.max_lod) {
      if (s.max_lod < 14.0f) g << "  x = min(x, " << float_bits(s.max_lod) << ");\n";
      if (s.min_lod > 0.0f) g << "  x = max(x, " << float_bits(s.min_lod) << ");\n";
    }
    if (s.mip_nearest) g << "  x = roundEven(x);\n";
    g << "  x = min(max(x, 0.0), float(levels - 1));\n"
      << "  return vec2(x, lod);\n"
      << "}\n";
  }
}

}  // namespace pom::shader
