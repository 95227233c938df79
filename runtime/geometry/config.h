// Sizing constants of the geometry unit and distribution processor, named after the
// paper (section 3.2), together with the small struct that overrides them for
// experiments. Everything that depends on "how much work goes to one rasterizer before
// switching" reads these values from a GeometryConfig, never from a literal.
#pragma once

#include <cstdint>

namespace pom::geometry {

// A block sent to one rasterizer ends after this many primitives...
constexpr uint32_t kTriangleLimit = 16;
// ...or when the estimated fragments of the next primitive would exceed this count.
constexpr uint32_t kFragmentLimit = 4096;
// Primitives whose bounding box exceeds one stamp are subdivided into primitive-aligned
// stamps of this size (pixels), each sent as its own primitive with the same setup.
constexpr uint32_t kStampSize = 64;

struct GeometryConfig {
  uint32_t triangle_limit = kTriangleLimit;
  uint32_t fragment_limit = kFragmentLimit;
  uint32_t stamp_size = kStampSize;  // must be even and >= 2 (quads never straddle stamps)

  bool valid() const {
    return triangle_limit >= 1 && fragment_limit >= 1 && stamp_size >= 2 && stamp_size % 2 == 0 &&
           stamp_size <= 16384;
  }
};

}  // namespace pom::geometry
