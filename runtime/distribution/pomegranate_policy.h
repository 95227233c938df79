// Pomegranate's distribution policy (paper section 3.2): send blocks of primitives to one
// rasterizer until the block holds `triangle_limit` primitives or the next primitive's
// estimated fragments would take the block past `fragment_limit`; then emit NextR and
// move to the next rasterizer round-robin. A block always holds at least one primitive,
// so a single piece estimated above the fragment limit (possible only when the stamp size
// is configured larger than sqrt(fragment_limit)) forms a block of its own.
#pragma once

#include "distribution/distribution_policy.h"
#include "geometry/config.h"

namespace pom::distribution {

class PomegranatePolicy final : public DistributionPolicy {
 public:
  explicit PomegranatePolicy(const geometry::GeometryConfig& config = {})
      : triangle_limit_(config.triangle_limit), fragment_limit_(config.fragment_limit) {}

  const char* name() const override { return "pomegranate"; }
  void begin_pass(uint32_t rasterizer_count) override {
    count_ = rasterizer_count == 0 ? 1 : rasterizer_count;
    if (current_ >= count_) current_ = 0;
    block_primitives_ = 0;
    block_fragments_ = 0;
  }

  uint64_t route(const PrimitiveSummary& prim, RouteSink& sink) override {
    if (block_primitives_ > 0 && (block_primitives_ >= triangle_limit_ ||
                                  block_fragments_ + prim.estimated_fragments > fragment_limit_)) {
      const uint32_t next = next_rasterizer();
      sink.end_block(current_, next);
      current_ = next;
      block_primitives_ = 0;
      block_fragments_ = 0;
    }
    ++block_primitives_;
    block_fragments_ += prim.estimated_fragments;
    return uint64_t(1) << current_;
  }
  uint32_t current() const override { return current_; }

  uint32_t block_primitives() const { return block_primitives_; }
  uint64_t block_fragments() const { return block_fragments_; }

 private:
  uint32_t next_rasterizer() const { return current_ + 1 == count_ ? 0 : current_ + 1; }

  uint32_t triangle_limit_;
  uint32_t fragment_limit_;
  uint32_t count_ = 1;
  uint32_t current_ = 0;
  uint32_t block_primitives_ = 0;
  uint64_t block_fragments_ = 0;
};

}  // namespace pom::distribution
