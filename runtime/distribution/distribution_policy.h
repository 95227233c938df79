// The choice of which rasterizer receives each primitive, behind a small interface so
// that the comparison architectures of the paper's section 5.4 (sort-first tiled,
// sort-middle tiled, sort-middle interleaved, sort-last fragment) can be added next to
// Pomegranate's policy without touching the geometry stage or the stream writer.
//
// For every primitive piece the distributor calls route(); the policy answers with the
// set of destination rasterizers (a bit mask: n <= 64) and, before answering, may end the
// current block through RouteSink::end_block(), which emits the NextR ordering command.
#pragma once

#include <cstdint>

#include "geometry/geometry_types.h"

namespace pom::distribution {

constexpr uint32_t kMaxRasterizers = 64;

// What a policy may look at to place a primitive piece.
struct PrimitiveSummary {
  uint32_t kind = 0;                 // records::kPrimKind*
  uint32_t estimated_fragments = 0;  // upper bound on the pixels it covers
  geometry::PixelRect box;           // its rasterization box
};

class RouteSink {
 public:
  virtual ~RouteSink() = default;
  // Ends the block being sent to `from`: emits NextR(next) into `from`'s stream.
  virtual void end_block(uint32_t from, uint32_t next) = 0;
};

class DistributionPolicy {
 public:
  virtual ~DistributionPolicy() = default;
  virtual const char* name() const = 0;
  // A new context / pass over `rasterizer_count` rasterizers. Policies keep their
  // round-robin position across passes so that short passes still spread the work.
  virtual void begin_pass(uint32_t rasterizer_count) = 0;
  // Destination mask of the next primitive piece.
  virtual uint64_t route(const PrimitiveSummary& prim, RouteSink& sink) = 0;
  // The rasterizer whose stream the ordering chain is in now (where a reader that starts
  // the pass, or leaves a barrier, must listen).
  virtual uint32_t current() const = 0;
};

}  // namespace pom::distribution
