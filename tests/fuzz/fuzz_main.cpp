// pom_fuzz: the random-scene fuzzer over any range of seeds (scripts/fuzz.sh runs it per
// pipeline count). Exit status 0 when every seed matched native lavapipe, 1 when one
// differed, 2 for bad arguments.
//   pom_fuzz --seeds A..B [--include-open] [--reduce-budget N]
#include <cstdlib>
#include <iostream>
#include <string>

#include "fuzz_run.h"

int main(int argc, char** argv) {
  pom::fuzz::FuzzRunOptions options;
  bool seeds = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc) {
      seeds = pom::fuzz::parse_seed_range(argv[++i], &options.first_seed, &options.last_seed);
      if (!seeds) break;
    } else if (a == "--include-open") {
      options.scene.include_open = true;
    } else if (a == "--reduce-budget" && i + 1 < argc) {
      options.reduce_budget = uint32_t(std::strtoul(argv[++i], nullptr, 10));
    } else {
      seeds = false;
      break;
    }
  }
  if (!seeds) {
    std::cerr << "usage: pom_fuzz --seeds A..B [--include-open] [--reduce-budget N]\n"
                 "  (POMEGRANATE_PIPELINES and the layer's other settings come from the environment)\n";
    return 2;
  }
  const pom::fuzz::FuzzRunResult result = pom::fuzz::run_fuzz(options, std::cerr);
  pom::fuzz::print_summary(result, std::cout);
  return result.failures.empty() ? 0 : 1;
}
