// exact_fma(a, b, c): an exactly rounded fp32 fused multiply-add for the kernels that
// must match llvmpipe's fused fixed-function arithmetic (LAVAPIPE-EXACTNESS.md).
// Included by quad_router.comp and fragment_color.glsl.
// Exactly rounded fp32 fma(a, b, c): lavapipe turns GLSL fma() into a multiply and an
// add, but llvmpipe's interpolation and blend lerps fuse. The double product is exact (24 + 24 bits); the
// double sum is made round-to-odd from its exact TwoSum error, after which rounding to
// float cannot double-round.
float exact_fma(float a, float b, float c) {
  precise double p = double(a) * double(b);
  precise double dc = double(c);
  precise double s = p + dc;
  precise double v = s - p;
  precise double err = (p - (s - v)) + (dc - v);
  uvec2 bits = unpackDouble2x32(s);
  if (err != 0.0lf && (bits.x & 1u) == 0u) {
    // s is even: the odd neighbour on err's side. Away from zero when err has s's sign.
    bool up = (err > 0.0lf) == (s > 0.0lf);
    uint lo = up ? bits.x + 1u : bits.x - 1u;
    uint hi = bits.y;
    if (up && lo == 0u) hi += 1u;
    if (!up && bits.x == 0u) hi -= 1u;
    s = packDouble2x32(uvec2(lo, hi));
  }
  return float(s);
}

