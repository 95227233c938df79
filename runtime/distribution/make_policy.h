// The distribution policy of each architecture (architecture.h): what the layer's
// executor creates a Distributor with for POMEGRANATE_ARCH.
#pragma once

#include <memory>

#include "distribution/architecture.h"
#include "distribution/pomegranate_policy.h"
#include "distribution/sort_last_policy.h"
#include "distribution/tiled_policy.h"

namespace pom::distribution {

inline std::unique_ptr<DistributionPolicy> make_policy(Architecture architecture,
                                                       const geometry::GeometryConfig& config) {
  switch (architecture) {
    case Architecture::sort_first:
    case Architecture::sort_middle_tiled:
    case Architecture::sort_middle_interleaved:
      return std::make_unique<TiledPolicy>(architecture);
    case Architecture::sort_last:
      return std::make_unique<SortLastPolicy>(config);
    case Architecture::pomegranate:
      break;
  }
  return std::make_unique<PomegranatePolicy>(config);
}

}  // namespace pom::distribution
