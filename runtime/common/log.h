// Logging for the layer and runtime: every line goes to stderr prefixed "pomegranate:",
// filtered by the level from POMEGRANATE_LOG. log_once() keys messages so that a
// recurring condition (an unsupported command, say) is reported a single time.
#pragma once

#include <cstdarg>
#include <string>

namespace pom {

enum class LogLevel { error = 0, warn = 1, info = 2, debug = 3 };

void set_log_level(LogLevel level);
LogLevel log_level();
bool log_enabled(LogLevel level);

void log(LogLevel level, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
// Logs only the first time `key` is seen in this process.
void log_once(LogLevel level, const std::string& key, const char* fmt, ...)
    __attribute__((format(printf, 3, 4)));

// Redirects output (tests capture log lines). nullptr restores stderr.
using LogSink = void (*)(const std::string& line);
void set_log_sink(LogSink sink);

}  // namespace pom

#define POM_LOG_ERROR(...) ::pom::log(::pom::LogLevel::error, __VA_ARGS__)
#define POM_LOG_WARN(...) ::pom::log(::pom::LogLevel::warn, __VA_ARGS__)
#define POM_LOG_INFO(...) ::pom::log(::pom::LogLevel::info, __VA_ARGS__)
#define POM_LOG_DEBUG(...)                                                        \
  do {                                                                            \
    if (::pom::log_enabled(::pom::LogLevel::debug)) ::pom::log(::pom::LogLevel::debug, __VA_ARGS__); \
  } while (0)
