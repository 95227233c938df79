// Settings of the layer (DESIGN.md section 7). They come from environment variables, or
// from a `pomegranate.conf` file (lines `KEY = value`, '#' comments) in the directory of
// the application's executable; the environment wins. They are parsed once per process;
// an invalid value is rejected with a log line naming the variable, and the default is
// used instead.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/log.h"
#include "distribution/architecture.h"

namespace pom {

enum class Mode {
  pomegranate,  // render passes on the Pomegranate model (the end-to-end pipeline)
  capture,      // capture every command buffer, replay it to the driver at submit
  passthrough,  // forward every call untouched
};

enum class Visualisation { off, rasterizer, fragment, texture };

// POMEGRANATE_PROFILE: `kernels` times every machine kernel with timestamps between its
// dispatches (statistics' time_ns.kernels). Off by default: lavapipe flushes at each
// timestamp (about 50 us each, five a round), which slows the machine it measures.
enum class Profile { off, kernels };

// Paper Table 2: total FIFO entries of each kind, divided among the n sources; but the
// texture FIFO (rasterizer -> texture processor, one source) defaults to 4 times the
// paper's 256: the machine moves a texture processor's batch once a round, so with the
// paper's size every 256 quads of a rasterizer cost a round of five dispatches (stencil_s8
// at n = 4: 29 rounds, 11.7 ms; at 1024: 7.5 ms). POMEGRANATE_FIFO_TEXTURE=256 is the
// paper's (README, docs/statistics.md).
constexpr uint32_t kPaperTextureFifoEntries = 256;
constexpr uint32_t kPrimitiveFifoEntries = 4096;
constexpr uint32_t kTextureFifoEntries = 4 * kPaperTextureFifoEntries;
constexpr uint32_t kFragmentFifoEntries = 16384;
constexpr uint32_t kMaxPipelines = 64;

struct Settings {
  uint32_t pipelines = 4;
  Mode mode = Mode::pomegranate;  // the product: render passes on the machine
  std::string stats_path;  // empty: statistics off
  LogLevel log_level = LogLevel::warn;
  uint32_t fifo_primitive = kPrimitiveFifoEntries;
  uint32_t fifo_texture = kTextureFifoEntries;
  uint32_t fifo_fragment = kFragmentFifoEntries;
  Visualisation vis = Visualisation::off;
  // POMEGRANATE_ARCH: the architecture whose work distribution the machine models
  // (paper section 5.4; runtime/distribution/architecture.h).
  distribution::Architecture architecture = distribution::Architecture::pomegranate;
  Profile profile = Profile::off;
};

// Returns the value of a setting, or nullptr when it is not set.
using SettingLookup = std::function<const char*(const char* name)>;

// Parses settings from `lookup`; every rejected value is appended to `errors` (a
// message naming the variable, the value and the default taken) when non-null.
Settings parse_settings(const SettingLookup& lookup, std::vector<std::string>* errors);

// Parses `KEY = value` lines; malformed lines are reported in `errors`.
std::vector<std::pair<std::string, std::string>> parse_conf_file(const std::string& text,
                                                                 std::vector<std::string>* errors);

// The process-wide settings: environment over pomegranate.conf, parsed on first use,
// with errors logged once. Also sets the log level.
const Settings& settings();

const char* mode_name(Mode mode);

}  // namespace pom
