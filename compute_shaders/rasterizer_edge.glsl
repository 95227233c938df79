// 64-bit edge-function evaluation for the rasterizer kernel, in 32-bit integer
// arithmetic: llvmpipe evaluates its edge functions in 64 bits, and emulating them with
// carries keeps the kernel free of shaderInt64 (a feature the device need not enable).
// A 64-bit value is a uvec2 (x = low word, y = high word, two's complement).
//
// Edge function of a primitive plane (records/ring_records.h) at integer pixel (x, y):
//   E = c - dcdx * x + dcdy * y; the pixel centre is inside the plane when E > 0.
#ifndef POM_RASTERIZER_EDGE_GLSL
#define POM_RASTERIZER_EDGE_GLSL

uvec2 pom_add64(uvec2 a, uvec2 b) {
  uint carry;
  uint lo = uaddCarry(a.x, b.x, carry);
  return uvec2(lo, a.y + b.y + carry);
}

uvec2 pom_sub64(uvec2 a, uvec2 b) {
  uint borrow;
  uint lo = usubBorrow(a.x, b.x, borrow);
  return uvec2(lo, a.y - b.y - borrow);
}

// The exact signed 64-bit product of two 32-bit integers.
uvec2 pom_mul32x32(int a, int b) {
  int msb;
  int lsb;
  imulExtended(a, b, msb, lsb);
  return uvec2(uint(lsb), uint(msb));
}

// A 32-bit step as 64 bits: a plane's value one pixel to the right (- dcdx) or one down
// (+ dcdy) of another.
uvec2 pom_sign_extend(int v) { return uvec2(uint(v), v < 0 ? ~0u : 0u); }

bool pom_positive64(uvec2 v) {
  int hi = int(v.y);
  return hi > 0 || (hi == 0 && v.x != 0u);
}

// c = (c_lo, c_hi) as stored in the packet.
bool pom_edge_inside(uvec2 c, int dcdx, int dcdy, int x, int y) {
  return pom_positive64(pom_add64(pom_sub64(c, pom_mul32x32(dcdx, x)), pom_mul32x32(dcdy, y)));
}

#endif  // POM_RASTERIZER_EDGE_GLSL
