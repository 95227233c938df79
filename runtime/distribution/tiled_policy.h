// The screen-partitioned comparison architectures of the paper's section 5.4:
//   sort-first               32x32 tiles; the routing stage sits before transform and
//                            lighting and moves blocks of 16 vertices to every pipeline
//                            whose tiles the block's screen box overlaps;
//   sort-middle tiled        32x32 tiles; a primitive goes only to the rasterizers whose
//                            tiles it overlaps;
//   sort-middle interleaved  2x2 tiles; every primitive reaches (nearly) every rasterizer.
// Tiles are owned statically (tile_owner(): the fragment interleave applied to tiles).
// route() answers the owners of the tiles the piece's box overlaps; the distributor then
// cuts each copy to its destination's tiles (tile_size()), so every pixel is rasterized
// by exactly one rasterizer, in API order within its stream, and images stay identical.
//
// Sort-first and sort-middle tiled therefore execute identically here: our geometry stage
// is one CPU unit either way. What differs is the traffic (architecture.h NetworkModel):
// sort-first charges its pre-transform vertex blocks (charge_pre_transform) instead of
// transformed vertices. A block is counted in vertices of the pieces routed (3, 2 or 1 per
// piece; a subdivided primitive's pieces each count theirs, since the policy cannot tell
// pieces of one primitive apart) and its box is the union of the pieces' boxes, the
// screen-space box of the block's vertices as far as it is rasterized.
#pragma once

#include <algorithm>

#include "distribution/architecture.h"
#include "distribution/distribution_policy.h"
#include "records/ring_records.h"

namespace pom::distribution {

class TiledPolicy final : public DistributionPolicy {
 public:
  static constexpr uint32_t kVertexBlock = 16;  // paper 5.4: blocks of 16 vertexes

  explicit TiledPolicy(Architecture architecture)
      : architecture_(architecture),
        tile_(architecture_tile_size(architecture) ? architecture_tile_size(architecture) : 32),
        vertex_blocks_(architecture == Architecture::sort_first) {}

  const char* name() const override { return architecture_name(architecture_); }
  void begin_pass(uint32_t rasterizer_count) override {
    count_ = rasterizer_count == 0 ? 1 : rasterizer_count;
    all_ = count_ >= 64 ? ~uint64_t(0) : (uint64_t(1) << count_) - 1;
    block_vertices_ = 0;
    block_box_ = geometry::PixelRect{};
  }

  uint64_t route(const PrimitiveSummary& prim, RouteSink& sink) override {
    if (vertex_blocks_) {
      const uint32_t vertices = prim.kind == records::kPrimKindTriangle ? 3u : prim.kind == records::kPrimKindLine ? 2u : 1u;
      block_box_ = block_vertices_ ? united(block_box_, prim.box) : prim.box;
      block_vertices_ += vertices;
      if (block_vertices_ >= kVertexBlock) flush_block(sink);
    }
    const uint64_t mask = owners(prim.box);
    // An empty box covers no pixel: send it where the chain is, cut to nothing useful.
    return mask ? mask : 1;
  }
  uint32_t current() const override { return 0; }
  void end_pass(RouteSink& sink) override {
    if (block_vertices_) flush_block(sink);
  }
  uint32_t tile_size() const override { return tile_; }

  // Owners of the tiles that `box` overlaps (0 for an empty box).
  uint64_t owners(const geometry::PixelRect& box) const {
    if (box.empty() || box.x1 < 0 || box.y1 < 0) return 0;
    const uint32_t tx0 = uint32_t(std::max(box.x0, 0)) / tile_, tx1 = uint32_t(box.x1) / tile_;
    const uint32_t ty0 = uint32_t(std::max(box.y0, 0)) / tile_, ty1 = uint32_t(box.y1) / tile_;
    uint64_t mask = 0;
    for (uint32_t ty = ty0; ty <= ty1; ++ty)
      for (uint32_t tx = tx0; tx <= tx1; ++tx) {
        mask |= uint64_t(1) << tile_owner(tx, ty, count_);
        if (mask == all_) return mask;  // a large box at fine tiles reaches everyone early
      }
    return mask;
  }

 private:
  static geometry::PixelRect united(const geometry::PixelRect& a, const geometry::PixelRect& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
  }
  void flush_block(RouteSink& sink) {
    const uint64_t mask = owners(block_box_);
    if (mask) sink.charge_pre_transform(mask, block_vertices_);
    block_vertices_ = 0;
    block_box_ = geometry::PixelRect{};
  }

  Architecture architecture_;
  uint32_t tile_;
  bool vertex_blocks_;
  uint32_t count_ = 1;
  uint64_t all_ = 1;
  uint32_t block_vertices_ = 0;
  geometry::PixelRect block_box_;
};

}  // namespace pom::distribution
