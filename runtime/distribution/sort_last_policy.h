// Sort-last fragment (paper section 5.4): each rasterizer rasterizes the primitives of its
// own geometry unit, whole, and the fragment processors (2x2 interleave) composite them.
// Our geometry stage stands for all the geometry units, so the geometry units' share of
// the application's primitives is modelled as round-robin blocks of `triangle_limit`
// pieces, with no fragment limit: what Pomegranate adds over sort-last is exactly the
// balancing of fragment work by the distribution processor. The geometry stage subdivides
// large primitives into stamps for every architecture (the setup packets are per piece);
// a piece counts as one primitive here, so one subdivided primitive larger than
// `triangle_limit` stamps spans several blocks (noted in docs/statistics.md).
// The difference in traffic (no geometry network) is in architecture.h's NetworkModel.
#pragma once

#include "distribution/distribution_policy.h"
#include "geometry/config.h"

namespace pom::distribution {

class SortLastPolicy final : public DistributionPolicy {
 public:
  explicit SortLastPolicy(const geometry::GeometryConfig& config = {}) : limit_(config.triangle_limit) {}

  const char* name() const override { return "sort-last"; }
  void begin_pass(uint32_t rasterizer_count) override {
    count_ = rasterizer_count == 0 ? 1 : rasterizer_count;
    if (current_ >= count_) current_ = 0;
    block_ = 0;
  }
  uint64_t route(const PrimitiveSummary& prim, RouteSink& sink) override {
    (void)prim;
    if (block_ > 0 && block_ >= limit_) {
      const uint32_t next = current_ + 1 == count_ ? 0 : current_ + 1;
      sink.end_block(current_, next);
      current_ = next;
      block_ = 0;
    }
    ++block_;
    return uint64_t(1) << current_;
  }
  uint32_t current() const override { return current_; }

 private:
  uint32_t limit_;
  uint32_t count_ = 1;
  uint32_t current_ = 0;
  uint32_t block_ = 0;
};

}  // namespace pom::distribution
