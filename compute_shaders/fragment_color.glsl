// Colour formats and blending of the fragment processor (included by
// fragment_processor.comp, which defines fs_word(i) reading the state in force and
// fs_table_word(i) the table part of the state buffer of records/fragment_state_records.h,
// spec_color_format(a) and spec_flag(f) from its specialization constants, and
// state_enables(flag) / state_blends(a, word) for the paths they allow). Arithmetic as llvmpipe (Mesa 22.3.6)
// does it, read from lp_state_fs.c (generate_unswizzled_blend, convert_to/from_blend_type, scale_bits),
// lp_bld_blend_aos.c and lp_bld_blend.c, and measured against native lavapipe
// (tests/fragment/fragment_ops_test.cpp):
//   - UNORM8 targets (R8G8B8A8, B8G8R8A8, R8, R8G8) blend in 8-bit integers: the source
//     is clamp + round-to-nearest-even of x*255, each term a normalized multiply
//     `t = a*b; (t + (t >> 8) + 0x80) >> 8`, the ops saturate. A2B10G10R10 blends the same
//     way in 16 bits: its channels widen by bit replication, the source is RNE(x*65535),
//     and the result narrows by a plain shift (10 bits) or llvmpipe's rounded rescale
//     (2 bits of alpha). Blend constants convert like the source.
//   - sRGB and float targets blend in fp32; sRGB clamps source and constants to [0, 1],
//     encodes as llvmpipe does (lp_build_linear_to_srgb on the host CPU's rsqrtps, from a
//     table of it: linear_to_srgb8) and decodes destinations as llvmpipe does too
//     (lp_build_srgb_to_linear's cubic: srgb8_to_linear); destination-dependent factors
//     on sRGB are still refused (fragment_state.cpp, not measured with this decode);
//     R16G16B16A16_SFLOAT rounds to half toward zero.
//   - lp_build_blend's rewrites, which change the rounding, are taken when llvmpipe
//     takes them (the C++ side decides and passes the "path", fragment_state.cpp):
//     complementary factors with ADD become a lerp, float targets whose source and
//     destination factors are equal compute (s op d) * f.
//   - The write mask selects per channel between the result and the destination; a
//     logic op replaces blending on UNORM and UINT targets and passes float ones through.

#include "exact_fma.glsl"

// ---- Format conversions ------------------------------------------------------------------
bool format_is_unorm8(uint f) {
  return f == kColorFormatRGBA8 || f == kColorFormatBGRA8 || f == kColorFormatR8 || f == kColorFormatRG8;
}
bool format_is_srgb(uint f) { return f == kColorFormatRGBA8Srgb || f == kColorFormatBGRA8Srgb; }
bool format_is_bgra(uint f) { return f == kColorFormatBGRA8 || f == kColorFormatBGRA8Srgb; }
bool format_is_integer_blend(uint f) { return format_is_unorm8(f) || f == kColorFormatA2B10G10R10; }

// Clamp (NaN to 0) and round to nearest even, as lp_build_clamped_float_to_unsigned_norm's
// magic-number path computes it for up to 23 bits.
uint float_to_unorm(float v, uint bits) {
  float one = float((1u << bits) - 1u);
  precise float scaled = v * one;
  if (!(v > 0.0)) return 0u;
  if (v >= 1.0) return (1u << bits) - 1u;
  return uint(roundEven(scaled));
}

float half_bits_to_float(uint h) {
  uint sign = (h & 0x8000u) << 16;
  uint e = (h >> 10) & 31u, m = h & 0x3ffu;
  if (e == 0u) return uintBitsToFloat(sign | floatBitsToUint(float(m) * exp2(-24.0)));  // exact
  if (e == 31u) return uintBitsToFloat(sign | 0x7f800000u | (m << 13));
  return uintBitsToFloat(sign | ((e + 112u) << 23) | (m << 13));
}

// fp32 to half rounded toward zero, as llvmpipe's lp_build_float_to_half does it (F16C
// vcvtps2ph with rounding mode 3; measured: round-to-nearest-even differs in the last bit
// of about half the channels), in integer arithmetic so that the device's packHalf2x16
// rounding plays no part. Finite values beyond the half range become the largest half.
uint float_to_half_bits(float v) {
  uint x = floatBitsToUint(v);
  uint sign = (x >> 16) & 0x8000u;
  uint e = (x >> 23) & 0xffu, m = x & 0x7fffffu;
  if (e == 255u) return sign | 0x7c00u | (m != 0u ? 0x200u | (m >> 13) : 0u);
  int exponent = int(e) - 112;  // half exponent field
  if (exponent >= 31) return sign | 0x7bffu;
  if (exponent <= 0) {
    if (exponent < -10) return sign;
    return sign | ((m | 0x800000u) >> uint(14 - exponent));
  }
  return sign | (uint(exponent) << 10) | (m >> 13);
}

// sRGB8 to linear as llvmpipe decodes a destination for blending (lp_build_srgb_to_linear,
// Mesa 22.3): on the integer value x, x * (1.0f / (12.6f * 255.0f)) up to 15, else the cubic
// 0.0023f + 0.0030f/255 x + 0.6935f/255^2 x^2 + 0.3012f/255^3 x^3 as lp_build_polynomial
// evaluates it (odd and even terms in x^2, every step an llvm.fmuladd, fused on this host).
float srgb8_to_linear(uint v) {
  float x = float(v);
  if (x <= 15.0) {
    precise float lin = x * uintBitsToFloat(0x39a32d56u);
    return lin;
  }
  precise float x2 = x * x;
  float odd = exact_fma(x2, uintBitsToFloat(0x329c092bu), uintBitsToFloat(0x37456107u));
  float even = exact_fma(x2, uintBitsToFloat(0x3732ee61u), uintBitsToFloat(0x3b16bb99u));
  return exact_fma(odd, x, even);
}

// The host CPU's rsqrtps of a positive normal float, from the state buffer's table
// (records/fragment_state_records.h, kFsWordRsqrtTable): x = m * 2^p * 4^k with m in [1, 2),
// p = 0 or 1, has the estimate of m * 2^p scaled by 2^-k.
float host_rsqrt(float x) {
  int bits = floatBitsToInt(x);
  int e = (bits >> 23) - 127;
  int p = e & 1;
  int k = (e - p) / 2;
  uint entry = uint(p) * 4096u + ((uint(bits) >> 11) & 0xfffu);
  return intBitsToFloat(int(fs_table_word(kFsWordRsqrtTable + entry)) - k * 8388608);
}

// Linear to sRGB8 as llvmpipe encodes a colour for an sRGB target (lp_build_linear_to_srgb,
// Mesa 22.3): clamp (maxps makes NaN 0), a linear part x * (12.92f * 255.0f) up to
// 0.0031308f, else the "rational polynomial" a * x^0.375 + (b * x^0.5 + c) with
// x^0.5 = x * rsqrt(x), x^0.375 = rsqrt(rsqrt(x^0.5 * x)) on rsqrtps without a Newton step,
// the b term an llvm.fmuladd (fused on this host), then round to nearest even
// (cvtps2dq). a = float(0.675f * 1.0622 * 255.0f) and b = float(0.325f * 1.0622 * 255.0f)
// are folded in double, c = -0.0620f * 255.0f in float. Without a verified table of the
// host's rsqrtps (kFsWordRsqrtValid 0) the exact curve rounded, within 1 LSB of it.
uint linear_to_srgb8(float x) {
  if (!(x > 0.0)) x = 0.0;
  x = min(x, 1.0);
  if (fs_table_word(kFsWordRsqrtValid) == 0u) {
    float y = x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
    return float_to_unorm(y, 8u);
  }
  precise float y;
  if (x <= uintBitsToFloat(0x3b4d2e1cu)) {  // 0.0031308f
    y = x * uintBitsToFloat(0x454de99au);    // 12.92f * 255.0f
  } else {
    precise float x05 = x * host_rsqrt(x);
    precise float x1 = x05 * x;
    float x0375 = host_rsqrt(host_rsqrt(x1));
    precise float a_term = uintBitsToFloat(0x4336d4c8u) * x0375;  // a = 182.831177
    float b_term = exact_fma(uintBitsToFloat(0x42b00f45u), x05, uintBitsToFloat(0xc17cf5c2u));  // b, c
    y = a_term + b_term;
  }
  return uint(clamp(roundEven(y), 0.0, 255.0));
}

// 10 and 2 bit channels to 16 and back (scale_bits of lp_state_fs.c).
uint widen_to_16(uint v, uint bits) {
  if (bits == 10u) return (v << 6) | (v >> 4);
  uint r = v << 14;  // 2 bits: replicate
  for (uint n = 2u; n < 16u; n *= 2u) r |= r >> n;
  return r & 0xffffu;
}
uint narrow_from_16(uint v, uint bits) {
  if (bits == 10u) return v >> 6;  // "a single shift", llvmpipe's own rounding
  return ((v >> 2) * 3u + (1u << 13)) >> 14;
}

// Destination channels in the integer domain (RGBA order; absent channels 0, alpha one).
uvec4 decode_integer(uint f, uint w) {
  if (f == kColorFormatA2B10G10R10)
    return uvec4(widen_to_16(w & 0x3ffu, 10u), widen_to_16((w >> 10) & 0x3ffu, 10u),
                 widen_to_16((w >> 20) & 0x3ffu, 10u), widen_to_16(w >> 30, 2u));
  uvec4 b = uvec4(w & 0xffu, (w >> 8) & 0xffu, (w >> 16) & 0xffu, w >> 24);
  if (f == kColorFormatBGRA8) return b.bgra;
  if (f == kColorFormatR8) return uvec4(b.x, 0u, 0u, 255u);
  if (f == kColorFormatRG8) return uvec4(b.x, b.y, 0u, 255u);
  return b;
}
uint encode_integer(uint f, uvec4 c) {
  if (f == kColorFormatA2B10G10R10)
    return narrow_from_16(c.r, 10u) | (narrow_from_16(c.g, 10u) << 10) | (narrow_from_16(c.b, 10u) << 20) |
           (narrow_from_16(c.a, 2u) << 30);
  if (f == kColorFormatBGRA8) c = c.bgra;
  if (f == kColorFormatR8) return c.r;
  if (f == kColorFormatRG8) return c.r | (c.g << 8);
  return c.r | (c.g << 8) | (c.b << 16) | (c.a << 24);
}

// Destination in the float domain from the pixel's words (w0..w3).
vec4 decode_float(uint f, uvec4 w) {
  if (format_is_srgb(f)) {
    uvec4 b = uvec4(w.x & 0xffu, (w.x >> 8) & 0xffu, (w.x >> 16) & 0xffu, w.x >> 24);
    if (f == kColorFormatBGRA8Srgb) b = b.bgra;
    precise float alpha = float(b.a) * uintBitsToFloat(0x3b808081u);  // float(1.0 / 255), as UNORM8
    return vec4(srgb8_to_linear(b.r), srgb8_to_linear(b.g), srgb8_to_linear(b.b), alpha);
  }
  if (f == kColorFormatRGBA16F)
    return vec4(half_bits_to_float(w.x & 0xffffu), half_bits_to_float(w.x >> 16), half_bits_to_float(w.y & 0xffffu),
                half_bits_to_float(w.y >> 16));
  if (f == kColorFormatR32F) return vec4(uintBitsToFloat(w.x), 0.0, 0.0, 1.0);
  if (f == kColorFormatRG32F) return vec4(uintBitsToFloat(w.x), uintBitsToFloat(w.y), 0.0, 1.0);
  return uintBitsToFloat(w);
}
uvec4 encode_float(uint f, vec4 c) {
  if (format_is_srgb(f)) {
    uvec4 b = uvec4(linear_to_srgb8(c.r), linear_to_srgb8(c.g), linear_to_srgb8(c.b), float_to_unorm(c.a, 8u));
    if (f == kColorFormatBGRA8Srgb) b = b.bgra;
    return uvec4(b.r | (b.g << 8) | (b.b << 16) | (b.a << 24), 0u, 0u, 0u);
  }
  if (f == kColorFormatRGBA16F)
    return uvec4(float_to_half_bits(c.r) | (float_to_half_bits(c.g) << 16),
                 float_to_half_bits(c.b) | (float_to_half_bits(c.a) << 16), 0u, 0u);
  return floatBitsToUint(c);
}

// ---- Logic ops (VkLogicOp) -----------------------------------------------------------------
uint logic_op(uint op, uint s, uint d) {
  switch (op) {
    case 0u: return 0u;            // CLEAR
    case 1u: return s & d;         // AND
    case 2u: return s & ~d;        // AND_REVERSE
    case 3u: return s;             // COPY
    case 4u: return ~s & d;        // AND_INVERTED
    case 5u: return d;             // NO_OP
    case 6u: return s ^ d;         // XOR
    case 7u: return s | d;         // OR
    case 8u: return ~(s | d);      // NOR
    case 9u: return ~(s ^ d);      // EQUIVALENT
    case 10u: return ~d;           // INVERT
    case 11u: return s | ~d;       // OR_REVERSE
    case 12u: return ~s;           // COPY_INVERTED
    case 13u: return ~s | d;       // OR_INVERTED
    case 14u: return ~(s & d);     // NAND
    default: return 0xffffffffu;   // SET
  }
}

// ---- Blending ------------------------------------------------------------------------------
// Paths (kFsAttWriteMask bits 8-10 for colour, 12-14 for alpha; fragment_state.cpp).
const uint kPathGeneral = 0u;    // s * sf op d * df
const uint kPathLerpSrc = 1u;    // ADD, complementary factors, source factor first: lerp(sf, d, s)
const uint kPathLerpDst = 2u;    // the same with the destination factor first: lerp(df, s, d)
const uint kPathComplSrc = 3u;   // float SUB / REVERSE_SUBTRACT, complementary, source factor first
const uint kPathComplDst = 4u;   // the same, destination factor first
const uint kPathSameFactor = 5u; // float, equal factors: (s op d) * sf

// Factor of one channel (VkBlendFactor); s1 is the second source of dual-source blending,
// converted like the source (lp_build_blend_aos takes both through the same path).
uint integer_factor(uint factor, uint k, uvec4 s, uvec4 s1, uvec4 d, uvec4 c, uint one) {
  switch (factor) {
    case 0u: return 0u;
    case 1u: return one;
    case 2u: return s[k];
    case 3u: return one - s[k];
    case 4u: return d[k];
    case 5u: return one - d[k];
    case 6u: return s.a;
    case 7u: return one - s.a;
    case 8u: return d.a;
    case 9u: return one - d.a;
    case 10u: return c[k];
    case 11u: return one - c[k];
    case 12u: return c.a;
    case 13u: return one - c.a;
    case 15u: return s1[k];
    case 16u: return one - s1[k];
    case 17u: return s1.a;
    case 18u: return one - s1.a;
    default: return k == 3u ? one : min(s.a, one - d.a);  // SRC_ALPHA_SATURATE
  }
}
float float_factor(uint factor, uint k, vec4 s, vec4 s1, vec4 d, vec4 c, bool has_dst_alpha) {
  switch (factor) {
    case 0u: return 0.0;
    case 1u: return 1.0;
    case 2u: return s[k];
    case 3u: return 1.0 - s[k];
    case 4u: return d[k];
    case 5u: return 1.0 - d[k];
    case 6u: return s.a;
    case 7u: return 1.0 - s.a;
    case 8u: return d.a;
    case 9u: return 1.0 - d.a;
    case 10u: return c[k];
    case 11u: return 1.0 - c[k];
    case 12u: return c.a;
    case 13u: return 1.0 - c.a;
    case 15u: return s1[k];
    case 16u: return 1.0 - s1[k];
    case 17u: return s1.a;
    case 18u: return 1.0 - s1.a;
    default: return k == 3u ? 1.0 : (has_dst_alpha ? min(s.a, 1.0 - d.a) : min(s.a, 0.0));
  }
}

// x * y / one rounded (lp_build_mul_norm), exact for one and zero factors.
uint mul_norm(uint x, uint y, uint bits) {
  uint t = x * y;
  return (t + (t >> bits) + (1u << (bits - 1u))) >> bits;
}
uint integer_op(uint op, uint a, uint b, uint one) {
  switch (op) {
    case 0u: return min(a + b, one);     // ADD, saturating
    case 1u: return a > b ? a - b : 0u;  // SUBTRACT
    case 2u: return b > a ? b - a : 0u;  // REVERSE_SUBTRACT
    case 3u: return min(a, b);
    default: return max(a, b);
  }
}
// lp_build_lerp of 8-bit normalized values in 16 bits on SSSE3/AVX2 hosts: the weight
// scaled to [0, 256] (w + (w >> 7)) and a pmulhrsw-rounded product,
// v0 + ((w' * (v1 - v0) + 128) >> 8) (measured on R8_UNORM; the truncating form differs
// by 1 in many pixels). Only one-channel UNORM8 targets (R8) take this path.
uint integer_lerp(uint w, uint v0, uint v1, uint bits) {
  int weight = int(w + (w >> (bits - 1u)));
  int delta = int(v1) - int(v0);
  return uint(int(v0) + ((weight * delta + (1 << (bits - 1u))) >> bits)) & ((1u << bits) - 1u);
}

uvec4 blend_integer(uint word, uint paths, uvec4 s, uvec4 s1, uvec4 d, uvec4 c, uint bits) {
  uint one = (1u << bits) - 1u;
  uvec4 r;
  for (uint k = 0u; k < 4u; ++k) {
    bool alpha = k == 3u;
    uint sf_code = alpha ? pom_blend_src_alpha(word) : pom_blend_src_color(word);
    uint df_code = alpha ? pom_blend_dst_alpha(word) : pom_blend_dst_color(word);
    uint op = alpha ? pom_blend_alpha_op(word) : pom_blend_color_op(word);
    uint path = alpha ? (paths >> 12) & 7u : (paths >> 8) & 7u;
    uint sf = integer_factor(sf_code, k, s, s1, d, c, one), df = integer_factor(df_code, k, s, s1, d, c, one);
    if (path == kPathLerpSrc) r[k] = integer_lerp(sf, d[k], s[k], bits);
    else if (path == kPathLerpDst) r[k] = integer_lerp(df, s[k], d[k], bits);
    else r[k] = integer_op(op, mul_norm(s[k], sf, bits), mul_norm(d[k], df, bits), one);
  }
  return r;
}

// lp_build_mul with its shortcuts. lavapipe blends a pixel's channels as one vector
// (lp_bld_blend_aos.c): a factor vector is the constant zero, whose products lp_build_mul
// and lp_build_add / sub skip, only when the colour and the alpha factor are both ZERO
// (or the format has no alpha channel); a ZERO colour factor beside another alpha factor
// is a vector like any other, and x * 0 is computed: NaN for an infinite x, -0 for a
// negative one (the fuzzer's seed 489). A factor ONE is exact either way (x * 1 = x).
float term(float x, float f, uint code, bool zero_vector) { return zero_vector ? 0.0 : code == 1u ? x : x * f; }
float float_op(uint op, float a, float b, bool a_zero, bool b_zero) {
  switch (op) {
    case 0u: return a_zero ? b : b_zero ? a : a + b;
    case 1u: return b_zero ? a : a - b;
    case 2u: return a_zero ? b : b - a;
    case 3u: return min(a, b);
    default: return max(a, b);
  }
}

// lp_build_lerp in fp32: v0 + w * (v1 - v0) with a fused multiply-add (LLVM's fmuladd
// on FMA hosts; measured on R32_SFLOAT; exact_fma.glsl, as lavapipe splits GLSL fma()).
float fused_lerp(float w, float v0, float v1) {
  precise float delta = v1 - v0;
  return exact_fma(w, delta, v0);
}

vec4 blend_float(uint word, uint paths, vec4 s, vec4 s1, vec4 d, vec4 c, bool has_dst_alpha) {
  vec4 r;
  bool src_zero = pom_blend_src_color(word) == 0u && (!has_dst_alpha || pom_blend_src_alpha(word) == 0u);
  bool dst_zero = pom_blend_dst_color(word) == 0u && (!has_dst_alpha || pom_blend_dst_alpha(word) == 0u);
  for (uint k = 0u; k < 4u; ++k) {
    bool alpha = k == 3u;
    uint sf_code = alpha ? pom_blend_src_alpha(word) : pom_blend_src_color(word);
    uint df_code = alpha ? pom_blend_dst_alpha(word) : pom_blend_dst_color(word);
    uint op = alpha ? pom_blend_alpha_op(word) : pom_blend_color_op(word);
    uint path = alpha ? (paths >> 12) & 7u : (paths >> 8) & 7u;
    float sf = float_factor(sf_code, k, s, s1, d, c, has_dst_alpha);
    float df = float_factor(df_code, k, s, s1, d, c, has_dst_alpha);
    precise float v;
    if (path == kPathLerpSrc) {
      v = fused_lerp(sf, d[k], s[k]);
    } else if (path == kPathLerpDst) {
      v = fused_lerp(df, s[k], d[k]);
    } else if (path == kPathComplSrc) {
      precise float sum = s[k] + d[k];
      v = op == 1u ? sum * sf - d[k] : d[k] - sum * sf;
    } else if (path == kPathComplDst) {
      precise float sum = s[k] + d[k];
      v = op == 1u ? s[k] - sum * df : sum * df - s[k];
    } else if (path == kPathSameFactor) {
      precise float combined = float_op(op, s[k], d[k], false, false);
      v = term(combined, sf, sf_code, src_zero);
    } else {
      precise float src_term = term(s[k], sf, sf_code, src_zero);
      precise float dst_term = term(d[k], df, df_code, dst_zero);
      v = float_op(op, src_term, dst_term, src_zero, dst_zero);
    }
    r[k] = v;
  }
  return r;
}

// The colour of one covered pixel that passed the tests into attachment `a`: `stored` is
// the pixel's words in the framebuffer memory (pom_color_format_words of them, the rest
// 0), `src` the shader's output (32-bit words), `src1` its second source (zeros without
// dual-source blending); returns the pixel's new words.
uvec4 merge_color(uint a, uvec4 stored, uvec4 src, uvec4 src1) {
  uint base = kFsWordAttachments + kFsAttachmentWords * a;
  uint f = spec_color_format(a);
  uint word = fs_word(base + kFsAttBlend);
  uint paths = fs_word(base + kFsAttWriteMask);
  uint mask = paths & 15u;
  if (mask == 0u) return stored;
  bool logic = spec_flag(kFsSpecFlagLogicOp) && state_enables(kFsFlagLogicOp);
  uint op = (fs_word(kFsWordFlags) >> kFsLogicOpShift) & 15u;
  if (f == kColorFormatR32UI) return uvec4(logic ? logic_op(op, src.x, stored.x) : src.x, 0u, 0u, 0u);
  vec4 constant = vec4(uintBitsToFloat(fs_word(kFsWordBlendConstant)), uintBitsToFloat(fs_word(kFsWordBlendConstant + 1u)),
                       uintBitsToFloat(fs_word(kFsWordBlendConstant + 2u)),
                       uintBitsToFloat(fs_word(kFsWordBlendConstant + 3u)));
  vec4 color = uintBitsToFloat(src);
  vec4 color1 = uintBitsToFloat(src1);
  if (format_is_integer_blend(f)) {
    uint bits = f == kColorFormatA2B10G10R10 ? 16u : 8u;
    uvec4 s = uvec4(float_to_unorm(color.r, bits), float_to_unorm(color.g, bits), float_to_unorm(color.b, bits),
                    float_to_unorm(color.a, bits));
    uvec4 d = decode_integer(f, stored.x);
    uvec4 r = s;
    if (logic) {
      uint one = (1u << bits) - 1u;
      for (uint k = 0u; k < 4u; ++k) r[k] = logic_op(op, s[k], d[k]) & one;
    } else if (state_blends(a, word)) {
      uvec4 c = uvec4(float_to_unorm(constant.r, bits), float_to_unorm(constant.g, bits),
                      float_to_unorm(constant.b, bits), float_to_unorm(constant.a, bits));
      uvec4 s1 = uvec4(float_to_unorm(color1.r, bits), float_to_unorm(color1.g, bits), float_to_unorm(color1.b, bits),
                       float_to_unorm(color1.a, bits));
      r = blend_integer(word, paths, s, s1, d, c, bits);
    }
    for (uint k = 0u; k < 4u; ++k)
      if ((mask & (1u << k)) == 0u) r[k] = d[k];
    return uvec4(encode_integer(f, r), 0u, 0u, 0u);
  }
  vec4 d = decode_float(f, stored);
  vec4 s = color, s1 = color1;
  if (format_is_srgb(f)) {
    s = clamp(s, 0.0, 1.0);
    s1 = clamp(s1, 0.0, 1.0);
    constant = clamp(constant, 0.0, 1.0);
  }
  vec4 r = s;
  if (!logic && state_blends(a, word))
    r = blend_float(word, paths, s, s1, d, constant, pom_color_format_channels(f) == 4u);
  for (uint k = 0u; k < 4u; ++k)
    if ((mask & (1u << k)) == 0u) r[k] = d[k];
  uvec4 packed = encode_float(f, r);
  for (uint k = pom_color_format_words(f); k < 4u; ++k) packed[k] = 0u;
  return packed;
}
