// The fuzzer's runs over seed ranges (fuzz_run.h).
#include "fuzz_run.h"

#include <cstdlib>

#include "layer_statistics.h"

namespace pom::fuzz {

bool parse_seed_range(const std::string& text, uint32_t* first, uint32_t* last) {
  const size_t dots = text.find("..");
  char* end = nullptr;
  const unsigned long a = std::strtoul(text.c_str(), &end, 10);
  if (end == text.c_str()) return false;
  unsigned long b = a;
  if (dots != std::string::npos) {
    if (end != text.c_str() + dots) return false;
    const char* rest = text.c_str() + dots + 2;
    b = std::strtoul(rest, &end, 10);
    if (end == rest) return false;
  }
  if (*end != '\0' || b < a || b > 0xffffffffUL) return false;
  *first = uint32_t(a);
  *last = uint32_t(b);
  return true;
}

FuzzRunResult run_fuzz(const FuzzRunOptions& options, std::ostream& log) {
  FuzzRunResult result;
  scenes::route_layer_statistics();
  const bool statistics = scenes::pomegranate_mode_run();
  for (uint64_t seed = options.first_seed; seed <= options.last_seed; ++seed) {
    const FuzzScene scene = generate_scene(uint32_t(seed), options.scene);
    std::string why;
    bool same = false;
    try {
      same = scene_matches(scene, &why);
    } catch (const std::exception& e) {
      why = std::string("the scene failed to render: ") + e.what();
    }
    ++result.seeds;
    if (statistics) {  // the layered run's passes, before a reduction renders more
      const scenes::LayerRunSummary s = scenes::read_layer_statistics();
      result.layer_passes += s.layer_passes;
      result.driver_passes += s.driver_passes;
      for (const std::string& reason : s.fallback_reasons) ++result.fallback_reasons[reason];
    }
    if (same) {
      ++result.exact;
    } else {
      FuzzFailure failure;
      failure.seed = uint32_t(seed);
      failure.difference = why;
      log << "seed " << seed << " differs: " << why << "reducing...\n" << std::flush;
      failure.reduced = describe(reduce_scene(scene, options.reduce_budget));
      log << "reduced scene:\n" << failure.reduced << std::flush;
      result.failures.push_back(failure);
    }
    if (options.progress && result.seeds % 25 == 0)
      log << "fuzz: " << result.seeds << " seeds, " << result.failures.size() << " differing\n" << std::flush;
  }
  return result;
}

void print_summary(const FuzzRunResult& result, std::ostream& out) {
  out << "fuzz: " << result.seeds << " seeds, " << result.exact << " exact, " << result.failures.size()
      << " differing";
  if (result.layer_passes + result.driver_passes > 0)
    out << "; render passes: " << result.layer_passes << " on the machine, " << result.driver_passes
        << " fell back to the driver";
  out << "\n";
  for (const auto& [reason, count] : result.fallback_reasons) out << "  fallback x" << count << ": " << reason << "\n";
  for (const FuzzFailure& f : result.failures) out << "  differing seed " << f.seed << "\n";
}

}  // namespace pom::fuzz
