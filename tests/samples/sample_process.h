// Running a sample program from the sample tests: one child process with the test's
// environment plus overrides (set or removed variables), stdout and stderr captured into
// files, and the report lines ("triangles  N") read back.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pom::sample_tests {

struct ProcessResult {
  int exit_status = -1;  // -1: did not exit normally
  std::string output;    // stdout
  std::string errors;    // stderr
  double seconds = 0.0;
};

// Runs `argv` (argv[0]: the program's path). `environment`: NAME -> value to set, or
// NAME -> std::nullopt to remove from the inherited environment. `log_stem`: where the
// captured stdout / stderr go (<stem>.out, <stem>.err).
ProcessResult run_process(const std::vector<std::string>& argv,
                          const std::map<std::string, std::optional<std::string>>& environment,
                          const std::string& log_stem);

// The first whitespace-separated value after a report line's row name ("fragments  123 ...").
std::optional<uint64_t> report_value(const std::string& output, const std::string& row);

}  // namespace pom::sample_tests
