// Parsing of the layer's settings (see settings.h).
#include "common/settings.h"

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace pom {
namespace {

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

void reject(std::vector<std::string>* errors, const char* name, const char* value,
            const std::string& expected, const std::string& default_text) {
  if (!errors) return;
  errors->push_back(std::string(name) + "='" + value + "' is invalid (expected " + expected +
                    "); using the default " + default_text);
}

void parse_uint(const SettingLookup& lookup, const char* name, uint32_t lo, uint32_t hi,
                uint32_t* out, std::vector<std::string>* errors) {
  const char* v = lookup(name);
  if (!v) return;
  errno = 0;
  char* end = nullptr;
  unsigned long long n = strtoull(v, &end, 10);
  bool ok = *v != '\0' && *v != '-' && errno == 0 && end && trim(end).empty() && n >= lo && n <= hi;
  if (!ok) {
    reject(errors, name, v, "an integer from " + std::to_string(lo) + " to " + std::to_string(hi),
           std::to_string(*out));
    return;
  }
  *out = static_cast<uint32_t>(n);
}

template <typename T, size_t N>
void parse_enum(const SettingLookup& lookup, const char* name, const std::pair<const char*, T> (&names)[N],
                T* out, std::vector<std::string>* errors) {
  const char* v = lookup(name);
  if (!v) return;
  std::string value = trim(v);
  std::string expected;
  std::string default_text;
  for (const auto& entry : names) {
    if (value == entry.first) {
      *out = entry.second;
      return;
    }
    if (entry.second == *out && default_text.empty()) default_text = entry.first;
    expected += (expected.empty() ? "" : " | ") + std::string(entry.first);
  }
  reject(errors, name, v, expected, default_text);
}

const std::pair<const char*, Mode> kModeNames[] = {
    {"pomegranate", Mode::pomegranate}, {"capture", Mode::capture}, {"passthrough", Mode::passthrough}};
const std::pair<const char*, LogLevel> kLogNames[] = {
    {"error", LogLevel::error}, {"warn", LogLevel::warn}, {"info", LogLevel::info}, {"debug", LogLevel::debug}};
const std::pair<const char*, Visualisation> kVisNames[] = {{"off", Visualisation::off},
                                                           {"rasterizer", Visualisation::rasterizer},
                                                           {"fragment", Visualisation::fragment},
                                                           {"texture", Visualisation::texture}};

const std::pair<const char*, Profile> kProfileNames[] = {{"off", Profile::off}, {"kernels", Profile::kernels}};

using distribution::Architecture;
const std::pair<const char*, Architecture> kArchitectureNames[] = {
    {"pomegranate", Architecture::pomegranate},
    {"sort-first", Architecture::sort_first},
    {"sort-middle-tiled", Architecture::sort_middle_tiled},
    {"sort-middle-interleaved", Architecture::sort_middle_interleaved},
    {"sort-last", Architecture::sort_last}};

std::string executable_dir() {
  char path[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", path, sizeof(path) - 1);
  if (n <= 0) return "";
  std::string p(path, static_cast<size_t>(n));
  size_t slash = p.rfind('/');
  return slash == std::string::npos ? "" : p.substr(0, slash);
}

}  // namespace

const char* mode_name(Mode mode) {
  for (const auto& entry : kModeNames)
    if (entry.second == mode) return entry.first;
  return "?";
}

Settings parse_settings(const SettingLookup& lookup, std::vector<std::string>* errors) {
  Settings s;
  parse_enum(lookup, "POMEGRANATE_LOG", kLogNames, &s.log_level, errors);
  parse_uint(lookup, "POMEGRANATE_PIPELINES", 1, kMaxPipelines, &s.pipelines, errors);
  parse_enum(lookup, "POMEGRANATE_MODE", kModeNames, &s.mode, errors);
  if (const char* stats = lookup("POMEGRANATE_STATS")) s.stats_path = trim(stats);
  // A ring needs at least one entry per source; the upper bound keeps one ring of the
  // largest record type far below maxStorageBufferRange.
  parse_uint(lookup, "POMEGRANATE_FIFO_PRIMITIVE", 1, 1u << 20, &s.fifo_primitive, errors);
  parse_uint(lookup, "POMEGRANATE_FIFO_TEXTURE", 1, 1u << 20, &s.fifo_texture, errors);
  parse_uint(lookup, "POMEGRANATE_FIFO_FRAGMENT", 1, 1u << 20, &s.fifo_fragment, errors);
  parse_enum(lookup, "POMEGRANATE_VIS", kVisNames, &s.vis, errors);
  parse_enum(lookup, "POMEGRANATE_ARCH", kArchitectureNames, &s.architecture, errors);
  parse_enum(lookup, "POMEGRANATE_PROFILE", kProfileNames, &s.profile, errors);
  return s;
}

std::vector<std::pair<std::string, std::string>> parse_conf_file(const std::string& text,
                                                                 std::vector<std::string>* errors) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    line = trim(line);
    if (line.empty()) continue;
    size_t eq = line.find('=');
    std::string key = eq == std::string::npos ? "" : trim(line.substr(0, eq));
    if (key.empty()) {
      if (errors) errors->push_back("pomegranate.conf line " + std::to_string(number) + ": expected KEY = value");
      continue;
    }
    out.emplace_back(key, trim(line.substr(eq + 1)));
  }
  return out;
}

const Settings& settings() {
  static const Settings* parsed = [] {
    std::vector<std::string> errors;
    std::vector<std::pair<std::string, std::string>> conf;
    std::string dir = executable_dir();
    if (!dir.empty()) {
      std::ifstream file(dir + "/pomegranate.conf");
      if (file) {
        std::stringstream text;
        text << file.rdbuf();
        conf = parse_conf_file(text.str(), &errors);
      }
    }
    auto lookup = [&conf](const char* name) -> const char* {
      if (const char* v = getenv(name)) return v;
      for (const auto& kv : conf)
        if (kv.first == name) return kv.second.c_str();
      return nullptr;
    };
    auto* s = new Settings(parse_settings(lookup, &errors));
    set_log_level(s->log_level);
    for (const std::string& e : errors) log(LogLevel::error, "%s", e.c_str());
    return s;
  }();
  return *parsed;
}

}  // namespace pom
