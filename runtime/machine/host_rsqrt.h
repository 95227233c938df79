// The host CPU's approximate reciprocal square root (rsqrtps) as the fragment processors'
// table (records/fragment_state_records.h, kFsWordRsqrtTable). llvmpipe encodes linear
// colours to sRGB8 with a rational approximation built on rsqrtps without a Newton step
// (lp_build_linear_to_srgb, Mesa 22.3); lavapipe runs on the host CPU, so the host's
// instruction gives its result, and the kernel looks it up here.
#ifndef POM_MACHINE_HOST_RSQRT_H
#define POM_MACHINE_HOST_RSQRT_H

#include <cstdint>
#include <vector>

namespace pom::machine {

struct HostRsqrtTable {
  // True when the host's rsqrtps was verified to depend only on the exponent's parity and
  // the upper 12 mantissa bits and to scale exactly by 2^-k for 4^k times its input (every
  // table entry checked); false on hosts without SSE or where the check fails.
  bool valid = false;
  std::vector<uint32_t> entries;  // records::kFsRsqrtEntries float bits (zeros when !valid)
};

// Measured once per process.
const HostRsqrtTable& host_rsqrt_table();

// How the layer's log says that the table is not valid (tests look for it: on such a
// host the machine's sRGB encode may differ from lavapipe's by 1 LSB).
constexpr const char* kHostRsqrtUntabulated = "this CPU's rsqrtps cannot be tabulated";

}  // namespace pom::machine

#endif  // POM_MACHINE_HOST_RSQRT_H
