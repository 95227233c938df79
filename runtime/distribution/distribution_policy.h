// The choice of which rasterizer receives each primitive, behind a small interface so
// that the comparison architectures of the paper's section 5.4 (sort-first tiled,
// sort-middle tiled, sort-middle interleaved, sort-last fragment) can be added next to
// Pomegranate's policy without touching the geometry stage or the stream writer.
//
// For every primitive piece the distributor calls route(); the policy answers with the
// set of destination rasterizers (a bit mask: n <= 64) and, before answering, may end the
// current block through RouteSink::end_block(), which emits the NextR ordering command.
// A piece sent to several rasterizers is chained by the distributor itself (a NextR from
// one destination to the next, in mask order), so that following NextR still visits
// every copy in API order. A policy that partitions the screen (tile_size() != 0) gets
// each copy cut to the tiles its destination owns (Distributor, "tile split"), so that no
// pixel is rasterized twice.
#pragma once

#include <cstdint>

#include "geometry/geometry_types.h"
#include "records/fragment_records.h"

namespace pom::distribution {

constexpr uint32_t kMaxRasterizers = 64;

// What a policy may look at to place a primitive piece.
struct PrimitiveSummary {
  uint32_t kind = 0;                 // records::kPrimKind*
  uint32_t estimated_fragments = 0;  // upper bound on the pixels it covers
  geometry::PixelRect box;           // its rasterization box
};

// Owner of screen tile (tx, ty) in the screen-partitioned policies: the fragment
// processors' quad interleave (records/fragment_records.h) applied to tiles, so that with
// 2x2 tiles a rasterizer owns exactly the quads of its pipeline's fragment processor.
inline uint32_t tile_owner(uint32_t tx, uint32_t ty, uint32_t n) { return records::pom_fragment_owner(tx, ty, n); }

class RouteSink {
 public:
  virtual ~RouteSink() = default;
  // Ends the block being sent to `from`: emits NextR(next) into `from`'s stream.
  virtual void end_block(uint32_t from, uint32_t next) = 0;
  // Traffic of a network stage before the geometry stage (sort-first): `vertices`
  // untransformed vertices sent to every pipeline in `mask`. Only counted.
  virtual void charge_pre_transform(uint64_t mask, uint32_t vertices) {
    (void)mask;
    (void)vertices;
  }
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
  // The rasterizer the policy's own block chain is at (where a reader starts the pass).
  virtual uint32_t current() const = 0;
  // End of a pass, before the final barrier: a policy flushes what it accumulates.
  virtual void end_pass(RouteSink& sink) { (void)sink; }
  // Edge of the square screen tiles (owned as tile_owner() says) that every copy of a
  // piece is cut to; 0: copies keep the piece's box.
  virtual uint32_t tile_size() const { return 0; }
};

}  // namespace pom::distribution
