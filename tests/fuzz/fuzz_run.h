// A run of the fuzzer over a range of seeds (fuzz_scene.h): each seed's scene natively and
// through the layer, the render passes that fell back (and why) counted from the layer's
// statistics, and every differing scene reduced and described.
#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "fuzz_scene.h"

namespace pom::fuzz {

struct FuzzRunOptions {
  uint32_t first_seed = 1, last_seed = 1;  // inclusive
  FuzzOptions scene;
  uint32_t reduce_budget = 40;  // renders of both sides per differing seed
  bool progress = true;         // a line every 25 seeds
};

struct FuzzFailure {
  uint32_t seed = 0;
  std::string difference;  // the comparison's report
  std::string reduced;     // describe() of the reduced scene
};

struct FuzzRunResult {
  uint32_t seeds = 0, exact = 0;
  uint32_t layer_passes = 0, driver_passes = 0;   // from the statistics (pomegranate mode)
  std::map<std::string, uint32_t> fallback_reasons;  // reason -> passes
  std::vector<FuzzFailure> failures;
};

// Seeds "A..B" or "A"; false for anything else.
bool parse_seed_range(const std::string& text, uint32_t* first, uint32_t* last);

FuzzRunResult run_fuzz(const FuzzRunOptions& options, std::ostream& log);
void print_summary(const FuzzRunResult& result, std::ostream& out);

}  // namespace pom::fuzz
