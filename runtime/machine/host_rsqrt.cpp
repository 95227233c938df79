#include "machine/host_rsqrt.h"

#include <cstring>

#include "records/fragment_state_records.h"

#if defined(__x86_64__) || defined(_M_X64) || defined(__SSE__)
#include <xmmintrin.h>
#define POM_HAVE_RSQRTSS 1
#endif

namespace pom::machine {

namespace {

#ifdef POM_HAVE_RSQRTSS
// rsqrtss of the float with bits x, as bits (the scalar form of rsqrtps, same estimate).
uint32_t host_rsqrt(uint32_t x) {
  float f;
  std::memcpy(&f, &x, 4);
  const float r = _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(f)));
  uint32_t u;
  std::memcpy(&u, &r, 4);
  return u;
}

bool fill(std::vector<uint32_t>* entries) {
  // Low mantissa patterns and exponent offsets checked per entry: llvmpipe's encode feeds
  // rsqrtps values from about 2^-13 to 2^7 (lp_build_linear_to_srgb), checked well beyond.
  const uint32_t low_patterns[] = {0x7ffu, 0x400u, 0x555u, 0x2aau, 0x001u, 0x7feu};
  for (uint32_t p = 0; p < 2; ++p) {
    for (uint32_t h = 0; h < 4096; ++h) {
      const uint32_t x = ((127u + p) << 23) | (h << 11);
      const uint32_t r = host_rsqrt(x);
      for (uint32_t lo : low_patterns)
        if (host_rsqrt(x | lo) != r) return false;
      for (int32_t k = -24; k <= 24; ++k) {
        const uint32_t y = uint32_t(int32_t(x) + k * (2 << 23));
        if (host_rsqrt(y) != uint32_t(int32_t(r) - k * (1 << 23))) return false;
      }
      (*entries)[p * 4096 + h] = r;
    }
  }
  return true;
}
#else
bool fill(std::vector<uint32_t>*) { return false; }
#endif

HostRsqrtTable measure() {
  HostRsqrtTable t;
  t.entries.assign(records::kFsRsqrtEntries, 0u);
  t.valid = fill(&t.entries);
  if (!t.valid) t.entries.assign(records::kFsRsqrtEntries, 0u);
  return t;
}

}  // namespace

const HostRsqrtTable& host_rsqrt_table() {
  static const HostRsqrtTable table = measure();
  return table;
}

}  // namespace pom::machine
