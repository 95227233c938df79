// What the layer's statistics (POMEGRANATE_STATS, docs/statistics.md) say about a scene's
// layered run in pomegranate mode: which path rendered each render pass, and the
// invariants that every layer-rendered pass must satisfy. Lets the scene tests prove that
// a scene went through the Pomegranate machine (or fell back for the reason it should)
// instead of only comparing pixels.
#pragma once

#include <string>
#include <vector>

namespace pom::scenes {

// Points POMEGRANATE_STATS at a file of this process (unless already set) when the tests
// run in pomegranate mode; call before the first layered context of the process.
void route_layer_statistics();
bool pomegranate_mode_run();

struct LayerRunSummary {
  bool read = false;
  std::string error;  // why the file could not be read or parsed
  unsigned layer_passes = 0, driver_passes = 0;
  std::vector<std::string> fallback_reasons;
  std::vector<std::string> invariant_failures;  // one line each
};

// Reads the statistics the layer wrote when the last layered device was destroyed.
LayerRunSummary read_layer_statistics();

}  // namespace pom::scenes
